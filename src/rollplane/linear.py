"""Linear analysis of the roll-plane model: operating points, state-space models, modes, FRFs.

The nonlinear model (MODEL.md 5) is linearized about a steady operating point (static equilibrium
by default, or the steady state under a constant lateral acceleration and/or steady road
elevations) by central finite differences of the model's own compiled equations
(:func:`rollplane.model.evaluate`), with Richardson extrapolation over two step sizes::

    x_dot = A dx + B du,        y = y_op + C dx + D du

States ``x = [z_s, phi_s, z_uL, z_uR, z_s_dot, phi_s_dot, z_uL_dot, z_uR_dot]`` (MODEL.md 1);
inputs ``u = [z_0L, z_0R, z_0L_dot, z_0R_dot, a_y]`` (road elevation under each wheel [m], its rate
[m/s], lateral acceleration [m/s^2]; MODEL.md 7); outputs are any columns of
:data:`rollplane.model.OUTPUT_COLUMNS` (SI or the column's own unit, e.g. ``roll_deg`` in degrees).
The road rate is a separate input because the tire damper sees it (MODEL.md 5): a road
*displacement* input ``z_0`` drives the model through ``B_z z_0 + B_zdot z_0_dot`` with
``z_0_dot = j omega z_0`` in the frequency domain.

Two outputs need a word:

- ``nlt``: the model's column is ``|F_tR - F_tL| / (F_tR + F_tL)`` (MODEL.md 8), which has a kink
  at zero. Here ``nlt`` is the *signed* normalized load transfer ``(F_tR - F_tL) / (F_tR + F_tL)``
  (positive: load moves to the right wheel), linearized; its magnitude is the model's NLT.
- the accelerations (``z_s_ddot``, ...) depend on the inputs directly, so their ``D`` rows are not
  zero.

Asymmetric dampers are not linearized at their kink (the derivative does not exist there): every
strut damper is first replaced explicitly by a linear damper, the energy-equivalent one of
MODEL.md 3.3 (``C_s = (C_c + C_r) / 2``, :meth:`rollplane.damper.Damper.equivalent_linear`) or, when
a strut velocity amplitude is given, the describing-function (first-harmonic) coefficient at that
amplitude (:func:`describing_function_coefficient`), which for a multi-stage damper falls with the
amplitude as the high-speed stage takes over. For a bilinear damper (kink at the origin) the two
coincide at every amplitude.

Modes are the eigenvalues of ``A`` with their eigenvectors, named by the coordinates that dominate
their kinetic energy (:func:`modes`). Frequency responses from the road inputs (in phase, anti
phase, left, right) are :func:`frequency_response`.

References
----------
MODEL.md sections 1, 3.3, 5, 6, 7, 8 (the paper's Eq. 10-18).
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from . import damper as damper_mod
from . import model

# --- names and units ---------------------------------------------------------------------------

_UNITS = {name: unit for name, unit, _ in model.OUTPUT_COLUMNS}
_DESCRIPTIONS = {name: text for name, _, text in model.OUTPUT_COLUMNS}

COORDINATE_NAMES = ("z_s", "phi_s", "z_uL", "z_uR")      # q, MODEL.md 1
_Z_S, _PHI_S, _Z_UL, _Z_UR = (COORDINATE_NAMES.index(n) for n in ("z_s", "phi_s", "z_uL", "z_uR"))
STATE_NAMES = COORDINATE_NAMES + tuple(f"{name}_dot" for name in COORDINATE_NAMES)
STATE_UNITS = tuple(_UNITS[name] for name in STATE_NAMES)
INPUT_NAMES = ("z_0L", "z_0R", "z_0L_dot", "z_0R_dot", "a_y")
INPUT_UNITS = ("m", "m", "m/s", "m/s", "m/s^2")
ROAD_INPUTS = {"left": ("z_0L", "z_0L_dot"), "right": ("z_0R", "z_0R_dot")}

# outputs that cannot be linearized (time, on/off flags) are refused
_NOT_LINEARIZABLE = ("t", "contact_L", "contact_R")
OUTPUT_NAMES = tuple(name for name, _, _ in model.OUTPUT_COLUMNS if name not in _NOT_LINEARIZABLE)
SIGNED_NLT_DESCRIPTION = ("signed normalized load transfer (F_tR - F_tL) / (F_tR + F_tL), "
                          "positive toward the right wheel (its magnitude is the model's nlt)")
DEFAULT_OUTPUTS = ("z_s_ddot", "roll_deg", "camber_L_deg", "nlt")

# road excitations of a frequency response: (left, right) road amplitude per unit input [m/m].
# "antiphase" lifts the left road and lowers the right one: the body rolls right side down
# (positive roll) at low frequency.
EXCITATIONS = {"inphase": (1.0, 1.0), "antiphase": (1.0, -1.0), "left": (1.0, 0.0),
               "right": (0.0, 1.0)}
EXCITATION_NAMES = tuple(EXCITATIONS)

# --- finite-difference steps (central differences, Richardson over h and h/2) ------------------
# The truncation error of one central difference at 1e-4 m is ~1e-7 relative (the nonlinearity's
# length scale is the arm length, ~0.4 m); Richardson removes its h^2 term, and the round-off
# (~eps |force| / h, with the kinematics' Newton converged to ~1e-16 m) stays near 1e-10.
DISPLACEMENT_STEP = 1e-4    # [m] and [rad]
RATE_STEP = 1e-3            # [m/s] and [rad/s] (the model is linear in the rates but for h)
ROAD_STEP = 1e-4            # [m]
ROAD_RATE_STEP = 1e-3       # [m/s]
LATERAL_STEP = 1e-2         # [m/s^2]
STATE_STEPS = (DISPLACEMENT_STEP,) * 4 + (RATE_STEP,) * 4
INPUT_STEPS = (ROAD_STEP, ROAD_STEP, ROAD_RATE_STEP, ROAD_RATE_STEP, LATERAL_STEP)
# smallest tire deflection at an operating point, in multiples of the largest step (the tire
# force has a kink at lift-off, MODEL.md 5 / Appendix II)
LIFT_OFF_MARGIN = 20.0

# operating-point Newton iteration
NEWTON_TOLERANCE = 1e-12    # [m, rad]: largest coordinate update at convergence
NEWTON_MAX_ITERATIONS = 50
NEWTON_MAX_UPDATE = 0.02    # [m, rad]: largest coordinate change per iteration

# mode naming: a pair of wheel modes is "in/anti phase" when that pattern carries at least this
# share of the wheels' kinetic energy; below, each is named by its dominant wheel (hop_L, hop_R)
PHASE_PATTERN_SHARE = 0.9

# a frequency response below this fraction of the output's largest response is zero by symmetry
# (e.g. roll under in-phase excitation of a symmetric vehicle) and is written as exactly 0
ZERO_RESPONSE = 1e-9


# --- damper linearization ------------------------------------------------------------------------

def describing_function_coefficient(damper, velocity_amplitude, nodes=24):
    """First-harmonic (describing-function) linear coefficient of a damper [N s/m].

    For a sinusoidal strut velocity ``v = V sin(theta)`` the fundamental of the damper force is
    ``C(V) v`` with ``C(V) = 1/(pi V) int_0^2pi f(V sin theta) sin theta d theta``; for sinusoidal
    motion this is also the linear damper that dissipates the same energy per cycle. The integral
    is evaluated with Gauss-Legendre quadrature between the angles at which ``V sin theta`` crosses
    the curve's breakpoints (the integrand is smooth there), so it is exact to round-off for the
    piecewise-linear curves of :mod:`rollplane.damper`.

    Parameters
    ----------
    damper : Damper
        Any damper (its force-velocity table).
    velocity_amplitude : float
        Strut deflection-rate amplitude ``V`` [m/s], > 0.
    nodes : int
        Gauss-Legendre nodes per smooth piece.

    Returns
    -------
    float
        ``C(V)`` [N s/m]. For a bilinear damper ``(C_c + C_r)/2`` at every ``V`` (MODEL.md 3.3).
    """
    if not (isinstance(velocity_amplitude, (int, float)) and math.isfinite(velocity_amplitude)
            and velocity_amplitude > 0):
        raise ValueError(f"velocity_amplitude must be a finite strut velocity > 0 [m/s], "
                         f"got {velocity_amplitude!r}")
    amplitude = float(velocity_amplitude)
    table_v, _ = damper.table()
    # the integral over [0, 2 pi] is twice the one over [-pi/2, pi/2] (sin(pi - t) = sin t)
    inner = table_v[np.abs(table_v) < amplitude]
    edges = np.unique(np.concatenate(([-0.5 * math.pi, 0.5 * math.pi],
                                      np.arcsin(inner / amplitude))))
    x, w = np.polynomial.legendre.leggauss(nodes)
    total = 0.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        theta = 0.5 * (hi - lo) * x + 0.5 * (hi + lo)
        sines = np.sin(theta)
        total += 0.5 * (hi - lo) * float(np.sum(w * damper.force_at(amplitude * sines) * sines))
    return 2.0 * total / (math.pi * amplitude)


def linear_damper(damper, velocity_amplitude=None):
    """The linear damper that replaces ``damper`` in a linearization.

    Parameters
    ----------
    damper : Damper
    velocity_amplitude : float, optional
        Strut velocity amplitude [m/s]. None: the energy-equivalent linear damper of MODEL.md 3.3
        (the small-amplitude limit: the mean of the compression and rebound slopes at ``v = 0``,
        :meth:`~rollplane.damper.Damper.equivalent_linear`). A value: the describing-function
        coefficient at that amplitude (:func:`describing_function_coefficient`).

    Returns
    -------
    Damper
        A linear damper; a linear damper is returned unchanged when no amplitude is given.
    """
    if velocity_amplitude is None:
        compression, rebound = damper.origin_slopes()
        if damper.kind == "linear" and compression == rebound:
            return damper
        coefficient = damper.equivalent_linear()
        label = f"{damper.label} (energy-equivalent)"
    else:
        coefficient = describing_function_coefficient(damper, velocity_amplitude)
        label = f"{damper.label} (describing function at {velocity_amplitude:g} m/s)"
    if not coefficient > 0:
        raise ValueError(f"damper '{damper.label}': its linear equivalent is not positive "
                         f"({coefficient:g} N s/m)")
    return damper_mod.linear(coefficient, label=label)


# --- the model as a function of (state, inputs) ------------------------------------------------

class _ModelFunction:
    """``x_dot(x, u)`` and the output row of the compiled model for one parameter vector."""

    def __init__(self, params):
        self.params = params.copy()
        self.road_table, self.lateral_table = model.input_tables()
        self.work = np.zeros(24)

    def __call__(self, state, inputs):
        """``(x_dot, row)`` at a state [SI] and inputs ``[z_0L, z_0R, z_0L_dot, z_0R_dot, a_y]``."""
        z_0L, z_0R, z_0L_dot, z_0R_dot, a_y = (float(v) for v in inputs)
        model.set_steady_inputs(self.params, z0=(z_0L, z_0R), z0_dot=(z_0L_dot, z_0R_dot),
                                a_y=a_y)
        x_dot = np.zeros(8)
        row = np.zeros(model.N_OUTPUTS)
        status = model.evaluate(0.0, np.ascontiguousarray(state, dtype=float), self.params,
                                self.road_table, self.lateral_table, x_dot, self.work, row)
        if status != model.STATUS_OK:
            raise ValueError("the suspension linkage cannot assemble at the state "
                             + ", ".join(f"{n} = {v:.6g}" for n, v in zip(STATE_NAMES, state)))
        if not np.all(np.isfinite(x_dot)):
            raise ValueError("the model is not finite at the state "
                             + ", ".join(f"{n} = {v:.6g}" for n, v in zip(STATE_NAMES, state)))
        return x_dot, row


def _output_values(row, names):
    """Selected output measures of a model row; ``nlt`` signed (see the module docstring)."""
    values = np.empty(len(names))
    for i, name in enumerate(names):
        if name == "nlt":
            left = row[model.COLUMN_INDEX["F_tL"]]
            right = row[model.COLUMN_INDEX["F_tR"]]
            values[i] = (right - left) / (right + left)
        else:
            values[i] = row[model.COLUMN_INDEX[name]]
    return values


def _check_outputs(outputs):
    names = tuple(outputs)
    if not names:
        raise ValueError("outputs: give at least one output name")
    unknown = [name for name in names if name not in OUTPUT_NAMES]
    if unknown:
        raise ValueError(f"outputs: unknown or non-linearizable output(s) {', '.join(unknown)} "
                         f"(choose from: {', '.join(OUTPUT_NAMES)})")
    if len(set(names)) != len(names):
        raise ValueError("outputs: each output may appear once")
    return names


def _central_jacobian(fun, point, steps):
    """Jacobian of ``fun`` at ``point`` by central differences, Richardson over h and h/2.

    Returns the extrapolated Jacobian and the estimated error of the h/2 difference
    ``|D(h/2) - D(h)| / 3`` (per entry), which bounds the extrapolated one's.
    """
    point = np.asarray(point, dtype=float)
    columns, errors = [], []
    for j, step in enumerate(steps):
        estimates = []
        for h in (step, 0.5 * step):
            offset = np.zeros(point.size)
            offset[j] = h
            estimates.append((fun(point + offset) - fun(point - offset)) / (2.0 * h))
        coarse, fine = estimates
        columns.append((4.0 * fine - coarse) / 3.0)
        errors.append(np.abs(fine - coarse) / 3.0)
    return np.column_stack(columns), np.column_stack(errors)


# --- operating point ---------------------------------------------------------------------------

@dataclass(frozen=True)
class OperatingPoint:
    """A steady state of the model under constant inputs (``q_dot = 0``, ``q_ddot = 0``).

    Attributes
    ----------
    state : dict
        State name -> value [m, rad, m/s, rad/s] (the rates are zero).
    inputs : dict
        Input name -> value (``z_0L``, ``z_0R`` [m], their rates [m/s] = 0, ``a_y`` [m/s^2]).
    outputs : dict
        Every model output column at that state (``nlt`` is the model's magnitude here).
    iterations : int
        Newton iterations used.
    residual : float
        Largest remaining coordinate acceleration ``|q_ddot|`` [m/s^2, rad/s^2].
    """

    state: dict
    inputs: dict
    outputs: dict
    iterations: int
    residual: float

    def state_vector(self):
        """The state as an array in the order of :data:`STATE_NAMES`."""
        return np.array([self.state[name] for name in STATE_NAMES])

    def input_vector(self):
        """The inputs as an array in the order of :data:`INPUT_NAMES`."""
        return np.array([self.inputs[name] for name in INPUT_NAMES])


def _steady_inputs(a_y, road_elevation):
    if not (isinstance(a_y, (int, float)) and math.isfinite(a_y)):
        raise ValueError(f"a_y must be a finite number [m/s^2], got {a_y!r}")
    try:
        z_left, z_right = (float(v) for v in road_elevation)
    except (TypeError, ValueError):
        raise ValueError("road_elevation must be two numbers (left, right) [m], "
                         f"got {road_elevation!r}") from None
    if not (math.isfinite(z_left) and math.isfinite(z_right)):
        raise ValueError(f"road_elevation must be finite [m], got {road_elevation!r}")
    return np.array([z_left, z_right, 0.0, 0.0, float(a_y)])


def _solve_operating_point(fun, inputs):
    """Newton on ``q_ddot(q) = 0`` at ``q_dot = 0`` (MODEL.md 6 generalized to steady inputs)."""
    n_q = len(COORDINATE_NAMES)
    coordinates = np.zeros(n_q)

    def accelerations(q):
        return fun(np.concatenate((q, np.zeros(n_q))), inputs)[0][n_q:]

    where = (f"operating point under a_y = {inputs[-1]:g} m/s^2, road elevation "
             f"({inputs[0]:g}, {inputs[1]:g}) m")
    residual = accelerations(coordinates)
    for iteration in range(1, NEWTON_MAX_ITERATIONS + 1):
        jacobian, _ = _central_jacobian(accelerations, coordinates, STATE_STEPS[:n_q])
        update = np.linalg.solve(jacobian, -residual)
        # damped Newton: no more than NEWTON_MAX_UPDATE per iteration (stays near the linkage's
        # assembled range; a full step from far away can leave it)
        largest = float(np.max(np.abs(update)))
        if largest > NEWTON_MAX_UPDATE:
            update *= NEWTON_MAX_UPDATE / largest
        coordinates = coordinates + update
        state = np.concatenate((coordinates, np.zeros(n_q)))
        try:
            x_dot, row = fun(state, inputs)
        except ValueError as exc:
            raise ValueError(f"{where}: no steady state found ({exc})") from None
        for side, wheel in (("L", "left"), ("R", "right")):
            if not row[model.COLUMN_INDEX[f"d_t{side}"]] > 0.0:
                raise ValueError(f"{where}: no steady state with both wheels on the ground (the "
                                 f"{wheel} wheel lifts off)")
        residual = x_dot[n_q:]
        if largest < NEWTON_TOLERANCE:
            return coordinates, iteration, float(np.max(np.abs(residual)))
    raise ValueError(f"{where}: Newton did not converge in {NEWTON_MAX_ITERATIONS} iterations "
                     f"(last update {largest:.3g}); the vehicle may have no steady state there")


def _check_contact(row, largest_step, where):
    for side in ("L", "R"):
        deflection = row[model.COLUMN_INDEX[f"d_t{side}"]]
        force = row[model.COLUMN_INDEX[f"F_t{side}"]]
        if not (deflection > LIFT_OFF_MARGIN * largest_step and force > 0.0):
            wheel = "left" if side == "L" else "right"
            raise ValueError(f"{where}: the {wheel} tire is (nearly) off the ground (deflection "
                             f"{deflection * 1e3:.3f} mm, force {force:.1f} N); the model has a kink"
                             " at lift-off and cannot be linearized there")


def _resolve_vehicle(vehicle, damper, zeta_c, rho):
    from .solve import resolve_damper
    from .vehicle import Vehicle, load_vehicle

    if vehicle is None:
        vehicle = load_vehicle()
    elif not isinstance(vehicle, Vehicle):
        raise TypeError(f"vehicle must be a Vehicle (see load_vehicle), got {type(vehicle).__name__}")
    return resolve_damper(vehicle, damper, zeta_c, rho)


def operating_point(vehicle=None, *, preset="exact", a_y=0.0, road_elevation=(0.0, 0.0)):
    """Steady state under a constant lateral acceleration and road elevation.

    Solves ``q_ddot(q, q_dot = 0) = 0`` by Newton's method on the model's own equations, starting
    from the static design position (MODEL.md 6). The dampers do not matter (the rates are zero).

    Parameters
    ----------
    vehicle : Vehicle, optional
        Default: the built-in vehicle.
    preset : {"exact", "paper"}
        Model preset (MODEL.md 5).
    a_y : float
        Steady lateral acceleration [m/s^2] (positive toward the right wheel, a left-hand turn).
    road_elevation : (float, float)
        Steady road elevation under the left and right wheel [m].

    Returns
    -------
    OperatingPoint

    Raises
    ------
    ValueError
        If Newton does not converge, the linkage cannot assemble, or a wheel lifts off.
    """
    vehicle = _resolve_vehicle(vehicle, None, None, None)
    inputs = _steady_inputs(a_y, road_elevation)
    fun = _ModelFunction(model.parameter_vector(vehicle, preset))
    return _operating_point(fun, inputs, "operating point")


def _operating_point(fun, inputs, where):
    coordinates, iterations, residual = _solve_operating_point(fun, inputs)
    state = np.concatenate((coordinates, np.zeros(len(COORDINATE_NAMES))))
    _, row = fun(state, inputs)
    _check_contact(row, max(STATE_STEPS[:4]), where)
    return OperatingPoint(
        state={name: float(v) for name, v in zip(STATE_NAMES, state)},
        inputs={name: float(v) for name, v in zip(INPUT_NAMES, inputs)},
        outputs={name: float(row[i]) for i, (name, _, _) in enumerate(model.OUTPUT_COLUMNS)},
        iterations=iterations, residual=residual)


# --- the linear model --------------------------------------------------------------------------

@dataclass(frozen=True)
class LinearModel:
    """A linear state-space model of the roll-plane half-car about an operating point.

    ``x_dot = A dx + B du``, ``y = y_op + C dx + D du`` with ``dx = x - x_op``, ``du = u - u_op``.

    Attributes
    ----------
    A, B, C, D : ndarray
        State (8 x 8) [1/s, 1/s^2], input (8 x 5), output (n_y x 8) and feedthrough (n_y x 5)
        matrices, in the units of the named states, inputs and outputs.
    state_names, input_names, output_names : tuple of str
    state_units, input_units, output_units : tuple of str
    output_descriptions : tuple of str
    operating_point : OperatingPoint
    output_values : ndarray
        ``y_op``, the outputs at the operating point (``nlt`` signed).
    mass_matrix : ndarray (4, 4)
        ``M(q)`` at the operating point [kg, kg m, kg m^2] (for kinetic-energy mode measures).
    preset : str
    vehicle_name : str
    dampers : dict
        Per side: the original damper's label and kind and the linear coefficient used [N s/m].
    tire_damping, damping : bool
        Tire damping included; any damping included (False: undamped model).
    fd_error : dict
        Estimated finite-difference error of each matrix, relative to its largest entry.
    half_track : float
        Half the track width [m] (for mode-shape displays).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    state_names: tuple
    input_names: tuple
    output_names: tuple
    state_units: tuple
    input_units: tuple
    output_units: tuple
    output_descriptions: tuple
    operating_point: OperatingPoint
    output_values: np.ndarray
    mass_matrix: np.ndarray
    preset: str
    vehicle_name: str
    dampers: dict
    tire_damping: bool
    damping: bool
    fd_error: dict = field(default_factory=dict)
    half_track: float = 0.0

    def state_index(self, name):
        """Row/column of a state name in ``A``."""
        return _index(self.state_names, name, "state")

    def input_index(self, name):
        """Column of an input name in ``B`` and ``D``."""
        return _index(self.input_names, name, "input")

    def output_index(self, name):
        """Row of an output name in ``C`` and ``D``."""
        return _index(self.output_names, name, "output")

    def select_outputs(self, names):
        """A copy with only the outputs ``names`` (in that order)."""
        rows = [self.output_index(name) for name in _check_outputs(names)]
        return dataclasses.replace(
            self, C=self.C[rows], D=self.D[rows],
            output_names=tuple(self.output_names[i] for i in rows),
            output_units=tuple(self.output_units[i] for i in rows),
            output_descriptions=tuple(self.output_descriptions[i] for i in rows),
            output_values=self.output_values[rows])

    def state_vector(self, **values):
        """A state deviation array from named values (unnamed states are 0), e.g.
        ``state_vector(z_s=1e-3, phi_s=1e-4)``."""
        x = np.zeros(len(self.state_names))
        for name, value in values.items():
            x[self.state_index(name)] = value
        return x

    def road_input_matrices(self, excitation):
        """``(b_z, b_zdot, d_z, d_zdot)``: the columns through which a road displacement pattern
        enters (``excitation`` a name of :data:`EXCITATIONS` or a ``(left, right)`` pair [m/m])."""
        left, right = _excitation_vector(excitation)
        columns = {}
        for part, side_index in (("z", 0), ("zdot", 1)):
            i_left = self.input_index(ROAD_INPUTS["left"][side_index])
            i_right = self.input_index(ROAD_INPUTS["right"][side_index])
            columns[part] = (left * self.B[:, i_left] + right * self.B[:, i_right],
                             left * self.D[:, i_left] + right * self.D[:, i_right])
        return columns["z"][0], columns["zdot"][0], columns["z"][1], columns["zdot"][1]

    def transfer(self, frequency, excitation):
        """Complex response of every output to a unit road displacement pattern [unit/m].

        Parameters
        ----------
        frequency : array
            Frequencies [Hz], >= 0.
        excitation : str or (float, float)
            A name of :data:`EXCITATIONS` or road amplitudes ``(left, right)`` per unit input.

        Returns
        -------
        ndarray (n_f, n_y), complex
            ``C (j w I - A)^-1 (b_z + j w b_zdot) + d_z + j w d_zdot``.
        """
        b_z, b_zdot, d_z, d_zdot = self.road_input_matrices(excitation)
        f = np.atleast_1d(np.asarray(frequency, dtype=float))
        if not np.all(np.isfinite(f)) or np.any(f < 0):
            raise ValueError("frequencies must be finite and >= 0 [Hz]")
        identity = np.eye(self.A.shape[0])
        out = np.empty((f.size, len(self.output_names)), dtype=complex)
        for k, freq in enumerate(f):
            jw = 2j * math.pi * freq
            state = np.linalg.solve(jw * identity - self.A, b_z + jw * b_zdot)
            out[k] = self.C @ state + d_z + jw * d_zdot
        return out

    def free_response(self, initial_deviation, times):
        """Free response ``dx(t) = expm(A t) dx(0)`` and the outputs ``y_op + C dx``.

        Parameters
        ----------
        initial_deviation : array (8,)
            ``dx(0)`` in the order of ``state_names`` (see :meth:`state_vector`).
        times : array
            Times [s], >= 0.

        Returns
        -------
        dict
            State name and output name -> array over ``times`` (absolute values: the operating
            point is added back).
        """
        from scipy.linalg import expm

        x0 = np.asarray(initial_deviation, dtype=float)
        if x0.shape != (len(self.state_names),):
            raise ValueError(f"initial_deviation must have {len(self.state_names)} entries")
        t = np.asarray(times, dtype=float)
        states = np.array([expm(self.A * tk) @ x0 for tk in t])
        return self._signals(states, np.zeros((t.size, len(self.input_names))))

    def forced_response(self, times, inputs, initial_deviation=None):
        """Response to input deviations over time (``scipy.signal.lsim``, inputs linear between
        samples).

        Parameters
        ----------
        times : array
            Uniformly spaced times [s].
        inputs : dict
            Input name -> array over ``times`` (deviations from the operating point; missing
            inputs are 0). A road input needs its rate too (``z_0R`` and ``z_0R_dot``).
        initial_deviation : array (8,), optional

        Returns
        -------
        dict
            State and output name -> array (absolute values).
        """
        from scipy import signal

        t = np.asarray(times, dtype=float)
        u = np.zeros((t.size, len(self.input_names)))
        for name, values in inputs.items():
            u[:, self.input_index(name)] = values
        n_x = len(self.state_names)
        system = signal.StateSpace(self.A, self.B, np.eye(n_x), np.zeros((n_x, u.shape[1])))
        x0 = np.zeros(n_x) if initial_deviation is None else np.asarray(initial_deviation, float)
        _, _, states = signal.lsim(system, u, t, X0=x0)
        return self._signals(np.atleast_2d(states), u)

    def _signals(self, states, inputs):
        outputs = states @ self.C.T + inputs @ self.D.T + self.output_values
        x_op = self.operating_point.state_vector()
        signals = {name: states[:, i] + x_op[i] for i, name in enumerate(self.state_names)}
        signals.update({name: outputs[:, i] for i, name in enumerate(self.output_names)})
        return signals

    def to_dict(self):
        """Everything as plain lists and numbers (for JSON)."""
        return {
            "vehicle": self.vehicle_name, "preset": self.preset,
            "dampers": self.dampers, "tire_damping": self.tire_damping, "damping": self.damping,
            "states": [{"name": n, "unit": u} for n, u in zip(self.state_names, self.state_units)],
            "inputs": [{"name": n, "unit": u} for n, u in zip(self.input_names, self.input_units)],
            "outputs": [{"name": n, "unit": u, "description": d} for n, u, d in
                        zip(self.output_names, self.output_units, self.output_descriptions)],
            "operating_point": {"state": self.operating_point.state,
                                "inputs": self.operating_point.inputs,
                                "outputs": dict(zip(self.output_names,
                                                    self.output_values.tolist()))},
            "A": self.A.tolist(), "B": self.B.tolist(), "C": self.C.tolist(), "D": self.D.tolist(),
            "mass_matrix": self.mass_matrix.tolist(),
            "fd_error_relative": self.fd_error,
        }


def _index(names, name, kind):
    try:
        return names.index(name)
    except ValueError:
        raise KeyError(f"no {kind} {name!r}; {kind}s: {', '.join(names)}") from None


def _excitation_vector(excitation):
    if isinstance(excitation, str):
        if excitation not in EXCITATIONS:
            raise ValueError(f"excitation must be one of {', '.join(EXCITATIONS)} or a "
                             f"(left, right) pair, got {excitation!r}")
        return EXCITATIONS[excitation]
    try:
        left, right = (float(v) for v in excitation)
    except (TypeError, ValueError):
        raise ValueError(f"excitation must be a name or a (left, right) pair, "
                         f"got {excitation!r}") from None
    return left, right


def linearize(vehicle=None, *, preset="exact", damper=None, zeta_c=None, rho=None, a_y=0.0,
              road_elevation=(0.0, 0.0), outputs=DEFAULT_OUTPUTS, tire_damping=True,
              damping=True, velocity_amplitude=None, step_scale=1.0):
    """Linearize the model about its steady operating point.

    Parameters
    ----------
    vehicle : Vehicle, optional
        Default: the built-in vehicle.
    preset : {"exact", "paper"}
        Model preset (MODEL.md 5).
    damper : str or Damper, optional
        As in :func:`rollplane.simulate` (a damper name, a Damper, or ``"bilinear"``/``"linear"``
        with ``zeta_c`` [-] and ``rho`` [-]); default: the vehicle's. Each strut's damper is
        replaced by its linear equivalent (:func:`linear_damper`).
    a_y : float
        Steady lateral acceleration of the operating point [m/s^2].
    road_elevation : (float, float)
        Steady road elevation under the left and right wheel [m].
    outputs : sequence of str
        Output names (columns of :data:`rollplane.model.OUTPUT_COLUMNS`; ``nlt`` is signed).
    tire_damping : bool
        Include the tire vertical damping ``C_t``.
    damping : bool
        False removes every damper (struts and tires): the undamped model.
    velocity_amplitude : float, optional
        Strut velocity amplitude [m/s] for a describing-function damper (None: energy-equivalent).
    step_scale : float
        Multiplies every finite-difference step (for convergence checks).

    Returns
    -------
    LinearModel
    """
    names = _check_outputs(outputs)
    if not (isinstance(step_scale, (int, float)) and math.isfinite(step_scale) and step_scale > 0):
        raise ValueError(f"step_scale must be a finite number > 0, got {step_scale!r}")
    vehicle = _resolve_vehicle(vehicle, damper, zeta_c, rho)
    inputs = _steady_inputs(a_y, road_elevation)
    originals = {side: vehicle.corner_damper(side) for side in ("left", "right")}
    linear_dampers = {side: linear_damper(d, velocity_amplitude) for side, d in originals.items()}
    params = model.parameter_vector(vehicle, preset, tire_damping=tire_damping,
                                    dampers=(linear_dampers["left"], linear_dampers["right"]))
    if not damping:
        params = model.without_damping(params)
    fun = _ModelFunction(params)
    point = _operating_point(fun, inputs, "linearization")
    x_op = point.state_vector()
    n_x = x_op.size

    def stacked(z):
        x_dot, row = fun(z[:n_x], z[n_x:])
        return np.concatenate((x_dot, _output_values(row, names)))

    steps = np.array(STATE_STEPS + INPUT_STEPS) * step_scale
    _check_contact(fun(x_op, inputs)[1], step_scale * max(DISPLACEMENT_STEP, ROAD_STEP),
                   "linearization")
    jacobian, error = _central_jacobian(stacked, np.concatenate((x_op, inputs)), steps)
    blocks = {"A": (slice(0, n_x), slice(0, n_x)), "B": (slice(0, n_x), slice(n_x, None)),
              "C": (slice(n_x, None), slice(0, n_x)), "D": (slice(n_x, None), slice(n_x, None))}
    matrices = {key: jacobian[rows, cols] for key, (rows, cols) in blocks.items()}
    # the kinematic rows of A are exact: dq/dt = q_dot
    n_q = len(COORDINATE_NAMES)
    matrices["A"][:n_q] = np.hstack((np.zeros((n_q, n_q)), np.eye(n_q)))
    matrices["B"][:n_q] = 0.0
    fd_error = {}
    for key, (rows, cols) in blocks.items():
        scale = float(np.max(np.abs(matrices[key]))) or 1.0
        fd_error[key] = float(np.max(error[rows, cols])) / scale

    y_op = _output_values(fun(x_op, inputs)[1], names)    # (also resets the held inputs)
    mass, _, _ = model.system_matrices(vehicle, preset, x_op, p=fun.params)
    units = tuple("-" if name == "nlt" else _UNITS[name] for name in names)
    descriptions = tuple(SIGNED_NLT_DESCRIPTION if name == "nlt" else _DESCRIPTIONS[name]
                         for name in names)
    dampers = {side: {"damper": originals[side].label, "kind": originals[side].kind,
                      "linear_coefficient_N_s_m": 0.0 if not damping else
                      float(linear_dampers[side].origin_slopes()[0]),
                      "method": ("undamped" if not damping else
                                 "linear" if linear_dampers[side] is originals[side] else
                                 "energy-equivalent" if velocity_amplitude is None
                                 else f"describing function at {velocity_amplitude:g} m/s")}
               for side in ("left", "right")}
    return LinearModel(
        A=matrices["A"], B=matrices["B"], C=matrices["C"], D=matrices["D"],
        state_names=STATE_NAMES, input_names=INPUT_NAMES, output_names=names,
        state_units=STATE_UNITS, input_units=INPUT_UNITS, output_units=units,
        output_descriptions=descriptions, operating_point=point, output_values=y_op,
        mass_matrix=mass, preset=preset, vehicle_name=vehicle.name, dampers=dampers,
        tire_damping=bool(tire_damping and damping), damping=bool(damping), fd_error=fd_error,
        half_track=vehicle.half_track)


def _as_linear_model(system, options):
    from .vehicle import Vehicle

    if isinstance(system, LinearModel):
        if options:
            raise ValueError(f"{', '.join(options)}: options of linearize() do not apply to an "
                             "already linearized model")
        return system
    if system is None or isinstance(system, Vehicle):
        return linearize(system, **options)
    raise TypeError(f"expected a LinearModel or a Vehicle, got {type(system).__name__}")


# --- modes -------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Mode:
    """One mode of the linear model.

    Attributes
    ----------
    name : str
        ``heave``, ``roll``, ``hop_in_phase``, ``hop_anti_phase`` (symmetric vehicle) or
        ``hop_L`` / ``hop_R`` (one wheel dominates).
    eigenvalue : complex
        ``lambda`` [1/s] (the one with positive imaginary part; for an overdamped mode the slower
        of its two real eigenvalues, whose eigenvector gives the shape and the name).
    natural_frequency : float
        ``f_n = |lambda| / (2 pi)`` [Hz] (overdamped: ``sqrt(lambda_1 lambda_2) / (2 pi)``).
    damping_ratio : float
        ``zeta = -Re(lambda) / |lambda|`` [-] (overdamped: ``-(l1 + l2) / (2 sqrt(l1 l2))``).
    damped_frequency : float
        ``f_d = |Im(lambda)| / (2 pi)`` [Hz] (0 when overdamped).
    shape : dict
        Coordinate name -> complex amplitude, scaled so that the dominant coordinate (largest
        kinetic-energy share) is 1 with zero phase; in m for ``z_s``, ``z_uL``, ``z_uR`` and rad
        for ``phi_s`` per unit of the dominant coordinate.
    energy_share : dict
        Coordinate name -> share of the modal kinetic energy ``M_ii |v_i|^2 / sum_j M_jj |v_j|^2``.
    kind : str
        ``oscillatory`` or ``overdamped``.
    """

    name: str
    eigenvalue: complex
    natural_frequency: float
    damping_ratio: float
    damped_frequency: float
    shape: dict
    energy_share: dict
    kind: str = "oscillatory"

    def to_dict(self):
        """JSON-ready: ``name``, ``f_n_Hz``, ``zeta``, ``f_damped_Hz``, ``shape``, ..."""
        return {
            "name": self.name, "f_n_Hz": self.natural_frequency, "zeta": self.damping_ratio,
            "f_damped_Hz": self.damped_frequency, "kind": self.kind,
            "eigenvalue": {"real": self.eigenvalue.real, "imag": self.eigenvalue.imag},
            "shape": {name: {"amplitude": abs(v),
                             "phase_deg": math.degrees(math.atan2(v.imag, v.real)),
                             "unit": _UNITS[name]} for name, v in self.shape.items()},
            "energy_share": dict(self.energy_share),
        }


def modes(system=None, **options):
    """Modes of the linearized model: natural frequency, damping ratio, name and shape.

    Parameters
    ----------
    system : LinearModel or Vehicle, optional
        A linear model, or a vehicle (default: the built-in one) to linearize with ``options``
        (those of :func:`linearize`, e.g. ``preset``, ``damper``, ``a_y``).

    Returns
    -------
    list of Mode
        Sorted by natural frequency.

    Notes
    -----
    Each eigenvector's coordinate part ``v`` is weighted by the diagonal of the mass matrix at the
    operating point (kinetic-energy shares). A mode is a body mode when ``z_s`` and ``phi_s`` hold
    most of its energy, then ``heave`` if ``z_s`` dominates, else ``roll``; otherwise a wheel mode,
    ``hop_in_phase`` / ``hop_anti_phase`` when the in-phase ``(z_uL + z_uR)`` or anti-phase
    ``(z_uL - z_uR)`` pattern carries at least :data:`PHASE_PATTERN_SHARE` of the wheels' energy,
    else ``hop_L`` / ``hop_R`` by the dominant wheel. A repeated name gets a suffix ``_2``.
    """
    linear_model = _as_linear_model(system, options)
    eigenvalues, vectors = np.linalg.eig(linear_model.A)
    n_q = len(COORDINATE_NAMES)
    weights = np.real(np.diag(linear_model.mass_matrix))
    scale = float(np.max(np.abs(eigenvalues))) or 1.0
    oscillatory, real = [], []
    for k, value in enumerate(eigenvalues):
        if value.imag > 1e-9 * scale:
            oscillatory.append((value, vectors[:n_q, k]))
        elif abs(value.imag) <= 1e-9 * scale:
            real.append((value.real, np.real(vectors[:n_q, k])))
    found = []
    for value, shape in oscillatory:
        found.append(_make_mode(value, None, shape, weights))
    # overdamped modes: real eigenvalues come in pairs (8 eigenvalues, complex ones in conjugate
    # pairs); pair those whose vectors have the closest mirror symmetry (exact on a symmetric
    # vehicle: the slow and fast root of one symmetric or antisymmetric motion)
    real.sort(key=lambda item: (_mirror_symmetry(item[1], weights), -item[0]))
    for first, second in zip(real[0::2], real[1::2]):
        slow, fast = (first, second) if abs(first[0]) <= abs(second[0]) else (second, first)
        found.append(_make_mode(slow[0], fast[0], slow[1], weights))
    found.sort(key=lambda mode: mode.natural_frequency)
    seen = {}
    named = []
    for mode in found:
        count = seen.get(mode.name, 0) + 1
        seen[mode.name] = count
        if count > 1:
            mode = dataclasses.replace(mode, name=f"{mode.name}_{count}")
        named.append(mode)
    return named


def _energy(shape, weights):
    return weights * np.abs(shape) ** 2


def _mirror_symmetry(shape, weights):
    """Share of a mode's (mass-weighted) motion that is mirror symmetric (y -> -y): 1 for heave-
    like, 0 for roll-like motion."""
    scaled = np.sqrt(weights) * shape
    image = np.empty_like(scaled)
    image[_Z_S], image[_PHI_S] = scaled[_Z_S], -scaled[_PHI_S]
    image[_Z_UL], image[_Z_UR] = scaled[_Z_UR], scaled[_Z_UL]
    symmetric = float(np.sum(np.abs(scaled + image) ** 2))
    antisymmetric = float(np.sum(np.abs(scaled - image) ** 2))
    return symmetric / (symmetric + antisymmetric)


def _classify(shape, weights):
    """Mode name from a coordinate-space eigenvector (see :func:`modes`)."""
    energy = _energy(shape, weights)
    if energy[_Z_S] + energy[_PHI_S] >= energy[_Z_UL] + energy[_Z_UR]:
        return "heave" if energy[_Z_S] >= energy[_PHI_S] else "roll"
    left = math.sqrt(weights[_Z_UL]) * shape[_Z_UL]
    right = math.sqrt(weights[_Z_UR]) * shape[_Z_UR]
    in_phase = abs(left + right) ** 2
    anti_phase = abs(left - right) ** 2
    share = in_phase / (in_phase + anti_phase)
    if share >= PHASE_PATTERN_SHARE:
        return "hop_in_phase"
    if share <= 1.0 - PHASE_PATTERN_SHARE:
        return "hop_anti_phase"
    return "hop_L" if energy[_Z_UL] >= energy[_Z_UR] else "hop_R"


def _make_mode(value, second_real, shape, weights):
    energy = _energy(shape, weights)
    dominant = int(np.argmax(energy))
    normalized = shape / shape[dominant]
    share = energy / float(np.sum(energy))
    if second_real is None:
        magnitude = abs(value)
        natural = magnitude / (2.0 * math.pi)
        zeta = -value.real / magnitude
        damped = abs(value.imag) / (2.0 * math.pi)
        eigenvalue, kind = complex(value), "oscillatory"
    else:
        first, other = float(np.real(value)), float(second_real)
        product = first * other
        natural = math.sqrt(abs(product)) / (2.0 * math.pi)
        zeta = -(first + other) / (2.0 * math.sqrt(abs(product)))
        damped = 0.0
        eigenvalue, kind = complex(first), "overdamped"
    return Mode(name=_classify(shape, weights), eigenvalue=eigenvalue,
                natural_frequency=float(natural), damping_ratio=float(zeta),
                damped_frequency=float(damped),
                shape={n: complex(v) for n, v in zip(COORDINATE_NAMES, normalized)},
                energy_share={n: float(v) for n, v in zip(COORDINATE_NAMES, share)}, kind=kind)


# --- frequency response ------------------------------------------------------------------------

@dataclass(frozen=True)
class FrequencyResponse:
    """Frequency responses of outputs to road displacement patterns.

    Attributes
    ----------
    frequency : ndarray
        Frequencies [Hz].
    values : ndarray (n_f, n_outputs, n_excitations), complex
        Output per unit road displacement [output unit / m]; responses below
        :data:`ZERO_RESPONSE` of the output's largest one are exactly 0 (zero by symmetry).
    output_names, output_units : tuple of str
    excitations : tuple of str
        Names of :data:`EXCITATIONS`.
    """

    frequency: np.ndarray
    values: np.ndarray
    output_names: tuple
    output_units: tuple
    excitations: tuple

    def response(self, output, excitation):
        """Complex response of one output to one excitation over frequency."""
        return self.values[:, _index(self.output_names, output, "output"),
                           _index(self.excitations, excitation, "excitation")]

    def magnitude(self, output, excitation):
        """``|H|`` [output unit / m]."""
        return np.abs(self.response(output, excitation))

    def phase_deg(self, output, excitation):
        """Phase [deg], unwrapped along frequency and shifted by whole turns so that its value at
        the lowest frequency lies in (-180, 180]; 0 where the response is zero."""
        value = self.response(output, excitation)
        if not np.any(value != 0):
            return np.zeros(value.size)
        phase = np.unwrap(np.angle(value))
        phase -= 2.0 * math.pi * math.ceil((phase[0] - math.pi) / (2.0 * math.pi))
        return np.degrees(np.where(value != 0, phase, 0.0))

    def is_zero(self, output, excitation):
        """True when the response is zero at every frequency (e.g. by symmetry)."""
        return not np.any(self.response(output, excitation) != 0)

    def to_frame(self):
        """A DataFrame: ``f_Hz``, then ``<output>_<excitation>_mag`` and ``..._phase_deg``."""
        import pandas as pd

        columns = {"f_Hz": self.frequency}
        for output in self.output_names:
            for excitation in self.excitations:
                columns[f"{output}_{excitation}_mag"] = self.magnitude(output, excitation)
                columns[f"{output}_{excitation}_phase_deg"] = self.phase_deg(output, excitation)
        frame = pd.DataFrame(columns)
        frame.attrs["units"] = {f"{o}_{e}_mag": f"{u}/m" for o, u in
                                zip(self.output_names, self.output_units)
                                for e in self.excitations}
        return frame

    def to_csv(self, path):
        """Write :meth:`to_frame` as CSV (atomically)."""
        from .results import write_atomic

        frame = self.to_frame()
        write_atomic(path, lambda handle: frame.to_csv(handle, index=False, float_format="%.10g"))


def frequency_grid(fmin=0.1, fmax=30.0, points=400):
    """Logarithmically spaced frequencies [Hz] from ``fmin`` to ``fmax`` (both > 0)."""
    for name, value in (("fmin", fmin), ("fmax", fmax)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a finite frequency > 0 [Hz], got {value!r}")
    if not fmax > fmin:
        raise ValueError(f"fmax ({fmax} Hz) must be above fmin ({fmin} Hz)")
    if not (isinstance(points, int) and points >= 2):
        raise ValueError(f"points must be an integer >= 2, got {points!r}")
    return np.geomspace(fmin, fmax, points)


def frequency_response(system=None, frequencies=None, *, excitations=EXCITATION_NAMES,
                       **options):
    """Frequency responses from the road inputs to the model's outputs.

    Parameters
    ----------
    system : LinearModel or Vehicle, optional
        A linear model, or a vehicle (default: the built-in one) linearized with ``options``
        (those of :func:`linearize`, e.g. ``preset``, ``damper``, ``outputs``).
    frequencies : array, optional
        Frequencies [Hz] (default: :func:`frequency_grid` ``(0.1, 30, 400)``).
    excitations : sequence of str
        Names of :data:`EXCITATIONS`: ``inphase`` (both roads ``z_0``), ``antiphase`` (left
        ``+z_0``, right ``-z_0``), ``left``, ``right`` (one road ``z_0``, the other still).

    Returns
    -------
    FrequencyResponse
        Outputs per metre of road displacement amplitude, e.g. ``z_s_ddot`` in (m/s^2)/m. The
        road rate enters with the displacement: ``u = [z_0, j omega z_0]``.
    """
    linear_model = _as_linear_model(system, options)
    f = frequency_grid() if frequencies is None else np.asarray(frequencies, dtype=float)
    names = tuple(excitations)
    if not names:
        raise ValueError("excitations: give at least one")
    for name in names:
        _excitation_vector(name)
    values = np.stack([linear_model.transfer(f, name) for name in names], axis=-1)
    largest = np.max(np.abs(values), axis=(0, 2), keepdims=True)
    values = np.where(np.abs(values) <= ZERO_RESPONSE * largest, 0.0, values)
    return FrequencyResponse(frequency=f, values=values, output_names=linear_model.output_names,
                             output_units=linear_model.output_units, excitations=names)
