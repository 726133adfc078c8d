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

The same functions take a full vehicle (FULLCAR.md, ``model = "full"``): the model module of the
vehicle (:func:`rollplane.models.model_of`) supplies the equations, and the small per-model table
:data:`MODEL_TABLES` says what differs (coordinates, which of them are wheels, the inputs
``[z_0FL, z_0FR, z_0RL, z_0RR, their rates, a_y, a_x]``, the signed load transfers, the road
excitations with their wheelbase delay, the mode names). The full vehicle's seven modes carry the
node of the bounce-pitch pair (:attr:`Mode.node_x_m`, FULLCAR.md 7.5); :func:`ride_rates` reads
each axle's ride rate and ride frequency from the linearized model.

References
----------
MODEL.md sections 1, 3.3, 5, 6, 7, 8 (the paper's Eq. 10-18); FULLCAR.md 1, 5, 7.5.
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

# default forward speed of a full vehicle's frequency response [m/s]: the rear wheels meet the
# front wheels' road L / V later (FULLCAR.md 5); the CLI's ``frf --speed`` default
DEFAULT_SPEED = 20.0


# --- what differs between the models (keyed by the vehicle's ``model``) -----------------------

@dataclass(frozen=True)
class ModelTable:
    """The linear analysis' description of one vehicle model (see :data:`MODEL_TABLES`).

    Attributes
    ----------
    name : str
        The model's name (``"half"``, ``"full"``; :mod:`rollplane.models`).
    coordinates : tuple of str
        ``q`` (the model module's ``STATE_NAMES``).
    body : tuple of str
        The sprung mass' coordinates; the others are wheel-centre heaves ``z_u<corner>``.
    corners : tuple of str
        Corner suffixes, in the order of the wheel coordinates (``L, R``; ``FL, FR, RL, RR``).
    axles : dict
        Axle name -> its (left, right) corners.
    accelerations : tuple of str
        The acceleration inputs after the road inputs (``a_y``; ``a_y, a_x``).
    load_transfers : dict
        Signed load-transfer output -> (left, right) tire-force columns.
    excitations : dict
        Road excitation name -> ``(immediate, delayed)`` per-corner road amplitudes [m/m];
        ``delayed`` (or None) reaches its corners a wheelbase later, ``L / V``.
    default_outputs : tuple of str
    mirror : tuple of (int, float)
        Per coordinate: the coordinate of its mirror image (y -> -y) and the sign.
    wheel_words : dict
        Corner -> its name in messages.
    """

    name: str
    coordinates: tuple
    body: tuple
    corners: tuple
    axles: dict
    accelerations: tuple
    load_transfers: dict
    excitations: dict
    default_outputs: tuple
    mirror: tuple
    wheel_words: dict

    @property
    def wheels(self):
        """The wheel coordinates ``z_u<corner>``."""
        return tuple(f"z_u{c}" for c in self.corners)

    @property
    def input_names(self):
        """``[z_0<corner>..., z_0<corner>_dot..., accelerations...]``."""
        return (tuple(f"z_0{c}" for c in self.corners)
                + tuple(f"z_0{c}_dot" for c in self.corners) + self.accelerations)

    @property
    def input_units(self):
        n = len(self.corners)
        return ("m",) * n + ("m/s",) * n + ("m/s^2",) * len(self.accelerations)

    @property
    def input_steps(self):
        """Finite-difference step of each input."""
        n = len(self.corners)
        return (ROAD_STEP,) * n + (ROAD_RATE_STEP,) * n + (LATERAL_STEP,) * len(self.accelerations)


_FULL_CORNERS = ("FL", "FR", "RL", "RR")
MODEL_TABLES = {
    "half": ModelTable(
        name="half", coordinates=COORDINATE_NAMES, body=("z_s", "phi_s"), corners=("L", "R"),
        axles={"axle": ("L", "R")}, accelerations=("a_y",),
        load_transfers={"nlt": ("F_tL", "F_tR")},
        excitations={name: (pattern, None) for name, pattern in EXCITATIONS.items()},
        default_outputs=DEFAULT_OUTPUTS,
        mirror=((0, 1.0), (1, -1.0), (3, 1.0), (2, 1.0)),
        wheel_words={"L": "left", "R": "right"}),
    # FULLCAR.md 1, 5: a front wheel's road reaches the rear wheel of its track L / V later;
    # "front" and "rear" excite one axle only (no delay)
    "full": ModelTable(
        name="full", coordinates=("z_s", "theta_s", "phi_s") + tuple(f"z_u{c}" for c in
                                                                   _FULL_CORNERS),
        body=("z_s", "theta_s", "phi_s"), corners=_FULL_CORNERS,
        axles={"front": ("FL", "FR"), "rear": ("RL", "RR")}, accelerations=("a_y", "a_x"),
        load_transfers={"nlt_front": ("F_tFL", "F_tFR"), "nlt_rear": ("F_tRL", "F_tRR")},
        excitations={"inphase": ((1.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 1.0)),
                     "antiphase": ((1.0, -1.0, 0.0, 0.0), (0.0, 0.0, 1.0, -1.0)),
                     "left": ((1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0)),
                     "right": ((0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)),
                     "front": ((1.0, 1.0, 0.0, 0.0), None),
                     "rear": ((0.0, 0.0, 1.0, 1.0), None)},
        default_outputs=("z_s_ddot", "pitch_deg", "roll_deg", "camber_FL_deg", "nlt_front"),
        mirror=((0, 1.0), (1, 1.0), (2, -1.0), (4, 1.0), (3, 1.0), (6, 1.0), (5, 1.0)),
        wheel_words={"FL": "front-left", "FR": "front-right", "RL": "rear-left",
                     "RR": "rear-right"}),
}


def model_table(model_name):
    """The :class:`ModelTable` of a model name (``"half"``, ``"full"``)."""
    try:
        return MODEL_TABLES[model_name]
    except KeyError:
        raise ValueError(f"model must be one of {', '.join(MODEL_TABLES)}, "
                         f"got {model_name!r}") from None


def _model(model_name):
    """``(module, table)`` of a model, checked against each other."""
    from . import models

    module = models.module(model_name)
    table = model_table(model_name)
    if tuple(module.STATE_NAMES) != table.coordinates:
        raise RuntimeError(f"linear.MODEL_TABLES[{model_name!r}] does not match "
                           f"{module.__name__}.STATE_NAMES")
    return module, table


def output_names(model_name="half"):
    """The outputs a linear model of ``model_name`` can have (every column but time and the
    contact flags; load transfers signed)."""
    module, table = _model(model_name)
    return tuple(name for name, _, _ in module.OUTPUT_COLUMNS
                 if name != "t" and not name.startswith("contact_"))


def _units(model_name):
    module, _ = _model(model_name)
    return {name: unit for name, unit, _ in module.OUTPUT_COLUMNS}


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

    def __init__(self, params, model_name="half"):
        self.params = params.copy()
        self.module, self.table = _model(model_name)
        self.road_table, self.lateral_table = self.module.input_tables()
        self.work = np.zeros(24)
        self.n_corners = len(self.table.corners)

    def __call__(self, state, inputs):
        """``(x_dot, row)`` at a state [SI] and inputs (the table's ``input_names``: the road
        under each wheel, its rate, the accelerations)."""
        values = [float(v) for v in inputs]
        n = self.n_corners
        self.module.set_steady_inputs(self.params, z0=tuple(values[:n]),
                                      z0_dot=tuple(values[n:2 * n]),
                                      **dict(zip(self.table.accelerations, values[2 * n:])))
        x_dot = np.zeros(2 * len(self.table.coordinates))
        row = np.zeros(self.module.N_OUTPUTS)
        status = self.module.evaluate(0.0, np.ascontiguousarray(state, dtype=float),
                                      self.params, self.road_table, self.lateral_table, x_dot,
                                      self.work, row)
        names = self.table.coordinates + tuple(f"{n}_dot" for n in self.table.coordinates)
        if status != model.STATUS_OK:
            raise ValueError("the suspension linkage cannot assemble at the state "
                             + ", ".join(f"{n} = {v:.6g}" for n, v in zip(names, state)))
        if not np.all(np.isfinite(x_dot)):
            raise ValueError("the model is not finite at the state "
                             + ", ".join(f"{n} = {v:.6g}" for n, v in zip(names, state)))
        return x_dot, row


def _output_values(row, names, model_name="half"):
    """Selected output measures of a model row; load transfers signed (module docstring)."""
    module, table = _model(model_name)
    values = np.empty(len(names))
    for i, name in enumerate(names):
        if name in table.load_transfers:
            left_name, right_name = table.load_transfers[name]
            left = row[module.COLUMN_INDEX[left_name]]
            right = row[module.COLUMN_INDEX[right_name]]
            values[i] = (right - left) / (right + left)
        else:
            values[i] = row[module.COLUMN_INDEX[name]]
    return values


def _check_outputs(outputs, model_name="half"):
    names = tuple(outputs)
    allowed = OUTPUT_NAMES if model_name == "half" else output_names(model_name)
    if not names:
        raise ValueError("outputs: give at least one output name")
    unknown = [name for name in names if name not in allowed]
    if unknown:
        raise ValueError(f"outputs: unknown or non-linearizable output(s) {', '.join(unknown)} "
                         f"(choose from: {', '.join(allowed)})")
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
        """The state as an array in the order of the model's states (:data:`STATE_NAMES` for
        the half-car)."""
        return np.array(list(self.state.values()))

    def input_vector(self):
        """The inputs as an array in the order of the model's inputs (:data:`INPUT_NAMES` for
        the half-car)."""
        return np.array(list(self.inputs.values()))


def _finite(value, name, unit):
    if not (isinstance(value, (int, float)) and math.isfinite(value)):
        raise ValueError(f"{name} must be a finite number [{unit}], got {value!r}")
    return float(value)


def _steady_inputs(a_y, road_elevation, table=None, a_x=0.0):
    """The steady input vector of a model (the table's ``input_names``)."""
    table = table or MODEL_TABLES["half"]
    a_y = _finite(a_y, "a_y", "m/s^2")
    a_x = _finite(a_x, "a_x", "m/s^2")
    if "a_x" not in table.accelerations and a_x != 0.0:
        raise ValueError("a_x (steady longitudinal acceleration) applies only to a full vehicle "
                         "(model = \"full\")")
    n = len(table.corners)
    if road_elevation is None:
        road_elevation = (0.0,) * n
    wheels = ", ".join(table.wheel_words[c] for c in table.corners)
    count = {2: "two", 4: "four"}.get(n, str(n))
    try:
        elevations = tuple(float(v) for v in road_elevation)
    except (TypeError, ValueError):
        raise ValueError(f"road_elevation must be {count} numbers ({wheels}) [m], "
                         f"got {road_elevation!r}") from None
    if len(elevations) != n:
        raise ValueError(f"road_elevation must be {count} numbers ({wheels}) [m], "
                         f"got {road_elevation!r}")
    if not all(math.isfinite(v) for v in elevations):
        raise ValueError(f"road_elevation must be finite [m], got {road_elevation!r}")
    accelerations = {"a_y": a_y, "a_x": a_x}
    return np.array(elevations + (0.0,) * n
                    + tuple(accelerations[name] for name in table.accelerations))


def _describe_inputs(table, inputs):
    n = len(table.corners)
    accelerations = ", ".join(f"{name} = {value:g}" for name, value in
                              zip(table.accelerations, inputs[2 * n:]))
    road = ", ".join(f"{v:g}" for v in inputs[:n])
    return f"{accelerations} m/s^2, road elevation ({road}) m"


def _solve_operating_point(fun, inputs):
    """Newton on ``q_ddot(q) = 0`` at ``q_dot = 0`` (MODEL.md 6 generalized to steady inputs)."""
    table = fun.table
    n_q = len(table.coordinates)
    coordinates = np.zeros(n_q)

    def accelerations(q):
        return fun(np.concatenate((q, np.zeros(n_q))), inputs)[0][n_q:]

    where = f"operating point under {_describe_inputs(table, inputs)}"
    residual = accelerations(coordinates)
    for iteration in range(1, NEWTON_MAX_ITERATIONS + 1):
        jacobian, _ = _central_jacobian(accelerations, coordinates, (DISPLACEMENT_STEP,) * n_q)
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
        for corner in table.corners:
            if not row[fun.module.COLUMN_INDEX[f"d_t{corner}"]] > 0.0:
                raise ValueError(f"{where}: no steady state with "
                                 f"{'both' if len(table.corners) == 2 else 'all'} wheels on the "
                                 f"ground (the {table.wheel_words[corner]} wheel lifts off)")
        residual = x_dot[n_q:]
        if largest < NEWTON_TOLERANCE:
            return coordinates, iteration, float(np.max(np.abs(residual)))
    raise ValueError(f"{where}: Newton did not converge in {NEWTON_MAX_ITERATIONS} iterations "
                     f"(last update {largest:.3g}); the vehicle may have no steady state there")


def _check_contact(row, largest_step, where, model_name="half"):
    module, table = _model(model_name)
    for corner in table.corners:
        deflection = row[module.COLUMN_INDEX[f"d_t{corner}"]]
        force = row[module.COLUMN_INDEX[f"F_t{corner}"]]
        if not (deflection > LIFT_OFF_MARGIN * largest_step and force > 0.0):
            wheel = table.wheel_words[corner]
            raise ValueError(f"{where}: the {wheel} tire is (nearly) off the ground (deflection "
                             f"{deflection * 1e3:.3f} mm, force {force:.1f} N); the model has a kink"
                             " at lift-off and cannot be linearized there")


def _resolve_vehicle(vehicle, damper, zeta_c, rho):
    from .solve import resolve_damper
    from .vehicle import FullVehicle, Vehicle, load_vehicle

    if vehicle is None:
        vehicle = load_vehicle()
    elif not isinstance(vehicle, (Vehicle, FullVehicle)):
        raise TypeError(f"vehicle must be a Vehicle or FullVehicle (see load_vehicle), "
                        f"got {type(vehicle).__name__}")
    return resolve_damper(vehicle, damper, zeta_c, rho)


def operating_point(vehicle=None, *, preset="exact", a_y=0.0, road_elevation=None, a_x=0.0):
    """Steady state under constant accelerations and road elevations.

    Solves ``q_ddot(q, q_dot = 0) = 0`` by Newton's method on the model's own equations, starting
    from the static design position (MODEL.md 6). The dampers do not matter (the rates are zero).

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in half-car.
    preset : {"exact", "paper"}
        Model preset (MODEL.md 5).
    a_y : float
        Steady lateral acceleration [m/s^2] (positive toward the right wheel, a left-hand turn).
    road_elevation : sequence of float, optional
        Steady road elevation under each wheel [m]: (left, right) for the half-car, (FL, FR, RL,
        RR) for a full vehicle; default 0.
    a_x : float
        Steady longitudinal acceleration [m/s^2] (full vehicle only; braking < 0, FULLCAR.md 5).

    Returns
    -------
    OperatingPoint

    Raises
    ------
    ValueError
        If Newton does not converge, the linkage cannot assemble, or a wheel lifts off.
    """
    vehicle = _resolve_vehicle(vehicle, None, None, None)
    module, table = _model(vehicle.model)
    inputs = _steady_inputs(a_y, road_elevation, table, a_x)
    fun = _ModelFunction(module.parameter_vector(vehicle, preset), vehicle.model)
    return _operating_point(fun, inputs, "operating point")


def _operating_point(fun, inputs, where):
    table = fun.table
    coordinates, iterations, residual = _solve_operating_point(fun, inputs)
    state = np.concatenate((coordinates, np.zeros(len(table.coordinates))))
    _, row = fun(state, inputs)
    _check_contact(row, DISPLACEMENT_STEP, where, table.name)
    state_names = table.coordinates + tuple(f"{n}_dot" for n in table.coordinates)
    return OperatingPoint(
        state={name: float(v) for name, v in zip(state_names, state)},
        inputs={name: float(v) for name, v in zip(table.input_names, inputs)},
        outputs={name: float(row[i]) for i, (name, _, _) in enumerate(fun.module.OUTPUT_COLUMNS)},
        iterations=iterations, residual=residual)


# --- the linear model --------------------------------------------------------------------------

@dataclass(frozen=True)
class LinearModel:
    """A linear state-space model of a vehicle (half-car or full) about an operating point.

    ``x_dot = A dx + B du``, ``y = y_op + C dx + D du`` with ``dx = x - x_op``, ``du = u - u_op``.

    Attributes
    ----------
    A, B, C, D : ndarray
        State (8 x 8) [1/s, 1/s^2], input (8 x 5), output (n_y x 8) and feedthrough (n_y x 5)
        matrices of the half-car (full vehicle: 14 states, 10 inputs), in the units of the named
        states, inputs and outputs.
    state_names, input_names, output_names : tuple of str
    state_units, input_units, output_units : tuple of str
    output_descriptions : tuple of str
    operating_point : OperatingPoint
    output_values : ndarray
        ``y_op``, the outputs at the operating point (load transfers ``nlt...`` signed).
    mass_matrix : ndarray (4, 4) or (7, 7)
        ``M(q)`` at the operating point [kg, kg m, kg m^2] (for kinetic-energy mode measures).
    preset : str
    vehicle_name : str
    dampers : dict
        Per side (``left``, ``right``; full vehicle: per corner ``FL`` ... ``RR``): the original
        damper's label and kind and the linear coefficient used [N s/m].
    tire_damping, damping : bool
        Tire damping included; any damping included (False: undamped model).
    fd_error : dict
        Estimated finite-difference error of each matrix, relative to its largest entry.
    half_track : float
        Half the track width [m] (for mode-shape displays; the front axle's on a full vehicle).
    model : str
        The vehicle model, ``"half"`` or ``"full"`` (:data:`MODEL_TABLES`).
    wheelbase : float
        ``L`` [m] (full vehicle; 0 for the half-car): the road's delay to the rear wheels is
        ``L / V``.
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
    model: str = "half"
    wheelbase: float = 0.0

    @property
    def table(self):
        """The model's :class:`ModelTable`."""
        return model_table(self.model)

    @property
    def coordinate_names(self):
        """The coordinates ``q`` (the first half of ``state_names``)."""
        return self.state_names[:len(self.state_names) // 2]

    @property
    def excitation_names(self):
        """The named road excitations of this model (:data:`MODEL_TABLES`)."""
        return tuple(self.table.excitations)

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
        rows = [self.output_index(name) for name in _check_outputs(names, self.model)]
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
        enters, all at once (``excitation`` a per-wheel amplitude tuple [m/m]: ``(left, right)``
        for the half-car, ``(FL, FR, RL, RR)`` for a full vehicle; or for the half-car a name of
        :data:`EXCITATIONS`). A full vehicle's named excitations have a delayed part: see
        :meth:`transfer`."""
        immediate, delayed = self._excitation_patterns(excitation)
        if delayed is not None:
            raise ValueError(f"excitation {excitation!r} reaches the rear wheels a wheelbase "
                             "later; use transfer() (or give per-wheel amplitudes)")
        return self._road_columns(immediate)

    def _excitation_patterns(self, excitation):
        """``(immediate, delayed or None)`` per-wheel road amplitudes of an excitation."""
        table = self.table
        n = len(table.corners)
        wheels = ", ".join(table.corners) if n > 2 else "left, right"
        if isinstance(excitation, str):
            if excitation not in table.excitations:
                raise ValueError(f"excitation must be one of {', '.join(table.excitations)} or a "
                                 f"({wheels}) {'pair' if n == 2 else 'tuple'}, "
                                 f"got {excitation!r}")
            return table.excitations[excitation]
        try:
            amplitudes = tuple(float(v) for v in excitation)
        except (TypeError, ValueError):
            amplitudes = ()
        if len(amplitudes) != n:
            raise ValueError(f"excitation must be a name or a ({wheels}) "
                             f"{'pair' if n == 2 else 'tuple'}, got {excitation!r}")
        return amplitudes, None

    def _road_columns(self, amplitudes):
        columns = {}
        for part, names in (("z", [f"z_0{c}" for c in self.table.corners]),
                            ("zdot", [f"z_0{c}_dot" for c in self.table.corners])):
            index = [self.input_index(name) for name in names]
            b = amplitudes[0] * self.B[:, index[0]]
            d = amplitudes[0] * self.D[:, index[0]]
            for weight, i in zip(amplitudes[1:], index[1:]):
                b = b + weight * self.B[:, i]
                d = d + weight * self.D[:, i]
            columns[part] = (b, d)
        return columns["z"][0], columns["zdot"][0], columns["z"][1], columns["zdot"][1]

    def delay(self, speed):
        """The road's delay from the front to the rear wheels, ``L / V`` [s] (full vehicle)."""
        if not (isinstance(speed, (int, float)) and math.isfinite(speed) and speed > 0):
            raise ValueError(f"speed must be a finite forward speed > 0 [m/s], got {speed!r}")
        return self.wheelbase / float(speed)

    def transfer(self, frequency, excitation, speed=None):
        """Complex response of every output to a unit road displacement pattern [unit/m].

        Parameters
        ----------
        frequency : array
            Frequencies [Hz], >= 0.
        excitation : str or tuple of float
            A name of the model's excitations (:data:`EXCITATIONS`; a full vehicle's add
            ``front`` and ``rear``, :data:`MODEL_TABLES`) or per-wheel road amplitudes
            (``(left, right)``; ``(FL, FR, RL, RR)``), all at once.
        speed : float, optional
            Forward speed [m/s] of a full vehicle (default :data:`DEFAULT_SPEED`): the rear wheels
            meet the front wheels' road ``tau = L / V`` later (FULLCAR.md 5).

        Returns
        -------
        ndarray (n_f, n_y), complex
            ``C (j w I - A)^-1 (b_z + j w b_zdot) + d_z + j w d_zdot`` with the road columns of
            the excitation; a delayed part adds ``exp(-j w tau)`` times its own columns
            (``H = H_front + H_rear exp(-j w L / V)``).
        """
        immediate, delayed = self._excitation_patterns(excitation)
        b_z, b_zdot, d_z, d_zdot = self._road_columns(immediate)
        f = np.atleast_1d(np.asarray(frequency, dtype=float))
        if not np.all(np.isfinite(f)) or np.any(f < 0):
            raise ValueError("frequencies must be finite and >= 0 [Hz]")
        if delayed is not None:
            tau = self.delay(DEFAULT_SPEED if speed is None else speed)
            late = self._road_columns(delayed)
        identity = np.eye(self.A.shape[0])
        out = np.empty((f.size, len(self.output_names)), dtype=complex)
        for k, freq in enumerate(f):
            jw = 2j * math.pi * freq
            if delayed is None:
                state = np.linalg.solve(jw * identity - self.A, b_z + jw * b_zdot)
                out[k] = self.C @ state + d_z + jw * d_zdot
                continue
            shift = np.exp(-jw * tau)
            rhs = b_z + jw * b_zdot + shift * (late[0] + jw * late[1])
            state = np.linalg.solve(jw * identity - self.A, rhs)
            out[k] = (self.C @ state + d_z + jw * d_zdot
                      + shift * (late[2] + jw * late[3]))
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
            "vehicle": self.vehicle_name, "model": self.model, "preset": self.preset,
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


def _signed_load_transfer_description(name, left, right):
    if name == "nlt":
        return SIGNED_NLT_DESCRIPTION
    return (f"signed normalized load transfer ({right} - {left}) / ({right} + {left}), positive "
            f"toward the right wheel (its magnitude is the model's {name})")


def _corner_dampers(vehicle):
    """The strut dampers per corner: ``{left, right}`` (half-car) or ``{FL, FR, RL, RR}``."""
    if vehicle.model == "half":
        return {side: vehicle.corner_damper(side) for side in ("left", "right")}
    return {axle.name[0].upper() + side[0].upper(): axle.corner_damper(side)
            for axle in (vehicle.front, vehicle.rear) for side in ("left", "right")}


def linearize(vehicle=None, *, preset="exact", damper=None, zeta_c=None, rho=None, a_y=0.0,
              road_elevation=None, outputs=None, tire_damping=True, damping=True,
              velocity_amplitude=None, step_scale=1.0, a_x=0.0):
    """Linearize the model about its steady operating point.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in half-car. A full vehicle (FULLCAR.md) is linearized by its own
        model (:func:`rollplane.models.model_of`).
    preset : {"exact", "paper"}
        Model preset (MODEL.md 5).
    damper : str or Damper, optional
        As in :func:`rollplane.simulate` (a damper name, a Damper, or ``"bilinear"``/``"linear"``
        with ``zeta_c`` [-] and ``rho`` [-]); default: the vehicle's. Each strut's damper is
        replaced by its linear equivalent (:func:`linear_damper`).
    a_y : float
        Steady lateral acceleration of the operating point [m/s^2].
    road_elevation : sequence of float, optional
        Steady road elevation under each wheel [m]: (left, right); (FL, FR, RL, RR) for a full
        vehicle. Default 0.
    outputs : sequence of str, optional
        Output names (columns of the model's ``OUTPUT_COLUMNS``; the load transfers ``nlt``,
        ``nlt_front``, ``nlt_rear`` are signed). Default: :data:`DEFAULT_OUTPUTS` (half-car), the
        full table's ``default_outputs`` (``z_s_ddot, pitch_deg, roll_deg, camber_FL_deg,
        nlt_front``).
    tire_damping : bool
        Include the tire vertical damping ``C_t``.
    damping : bool
        False removes every damper (struts and tires): the undamped model.
    velocity_amplitude : float, optional
        Strut velocity amplitude [m/s] for a describing-function damper (None: energy-equivalent).
    step_scale : float
        Multiplies every finite-difference step (for convergence checks).
    a_x : float
        Steady longitudinal acceleration of the operating point [m/s^2] (full vehicle only).

    Returns
    -------
    LinearModel
    """
    model_name = getattr(vehicle, "model", "half") if vehicle is not None else "half"
    module, table = _model(model_name)
    names = _check_outputs(table.default_outputs if outputs is None else outputs, model_name)
    if not (isinstance(step_scale, (int, float)) and math.isfinite(step_scale) and step_scale > 0):
        raise ValueError(f"step_scale must be a finite number > 0, got {step_scale!r}")
    vehicle = _resolve_vehicle(vehicle, damper, zeta_c, rho)
    inputs = _steady_inputs(a_y, road_elevation, table, a_x)
    originals = _corner_dampers(vehicle)
    linear_dampers = {side: linear_damper(d, velocity_amplitude) for side, d in originals.items()}
    params = module.parameter_vector(vehicle, preset, tire_damping=tire_damping,
                                     dampers=tuple(linear_dampers.values()))
    if not damping:
        params = module.without_damping(params)
    fun = _ModelFunction(params, model_name)
    point = _operating_point(fun, inputs, "linearization")
    x_op = point.state_vector()
    n_x = x_op.size
    n_q = n_x // 2

    def stacked(z):
        x_dot, row = fun(z[:n_x], z[n_x:])
        return np.concatenate((x_dot, _output_values(row, names, model_name)))

    steps = np.array((DISPLACEMENT_STEP,) * n_q + (RATE_STEP,) * n_q + table.input_steps)
    steps = steps * step_scale
    _check_contact(fun(x_op, inputs)[1], step_scale * max(DISPLACEMENT_STEP, ROAD_STEP),
                   "linearization", model_name)
    jacobian, error = _central_jacobian(stacked, np.concatenate((x_op, inputs)), steps)
    blocks = {"A": (slice(0, n_x), slice(0, n_x)), "B": (slice(0, n_x), slice(n_x, None)),
              "C": (slice(n_x, None), slice(0, n_x)), "D": (slice(n_x, None), slice(n_x, None))}
    matrices = {key: jacobian[rows, cols] for key, (rows, cols) in blocks.items()}
    # the kinematic rows of A are exact: dq/dt = q_dot
    matrices["A"][:n_q] = np.hstack((np.zeros((n_q, n_q)), np.eye(n_q)))
    matrices["B"][:n_q] = 0.0
    fd_error = {}
    for key, (rows, cols) in blocks.items():
        scale = float(np.max(np.abs(matrices[key]))) or 1.0
        fd_error[key] = float(np.max(error[rows, cols])) / scale

    # (evaluating at the operating point also resets the held inputs)
    y_op = _output_values(fun(x_op, inputs)[1], names, model_name)
    mass, _, _ = module.system_matrices(vehicle, preset, x_op, p=fun.params)
    column_units = _units(model_name)
    column_text = {name: text for name, _, text in module.OUTPUT_COLUMNS}
    units = tuple("-" if name in table.load_transfers else column_units[name] for name in names)
    descriptions = tuple(_signed_load_transfer_description(name, *table.load_transfers[name])
                         if name in table.load_transfers else column_text[name]
                         for name in names)
    dampers = {side: {"damper": originals[side].label, "kind": originals[side].kind,
                      "linear_coefficient_N_s_m": 0.0 if not damping else
                      float(linear_dampers[side].origin_slopes()[0]),
                      "method": ("undamped" if not damping else
                                 "linear" if linear_dampers[side] is originals[side] else
                                 "energy-equivalent" if velocity_amplitude is None
                                 else f"describing function at {velocity_amplitude:g} m/s")}
               for side in originals}
    state_names = table.coordinates + tuple(f"{name}_dot" for name in table.coordinates)
    full = model_name == "full"
    return LinearModel(
        A=matrices["A"], B=matrices["B"], C=matrices["C"], D=matrices["D"],
        state_names=state_names, input_names=table.input_names, output_names=names,
        state_units=tuple(column_units[name] for name in state_names),
        input_units=table.input_units, output_units=units,
        output_descriptions=descriptions, operating_point=point, output_values=y_op,
        mass_matrix=mass, preset=preset, vehicle_name=vehicle.name, dampers=dampers,
        tire_damping=bool(tire_damping and damping), damping=bool(damping), fd_error=fd_error,
        half_track=vehicle.front.half_track if full else vehicle.half_track,
        model=model_name, wheelbase=vehicle.sprung.wheelbase if full else 0.0)


def _as_linear_model(system, options):
    from .vehicle import FullVehicle, Vehicle

    if isinstance(system, LinearModel):
        if options:
            raise ValueError(f"{', '.join(options)}: options of linearize() do not apply to an "
                             "already linearized model")
        return system
    if system is None or isinstance(system, (Vehicle, FullVehicle)):
        return linearize(system, **options)
    raise TypeError(f"expected a LinearModel or a Vehicle, got {type(system).__name__}")


# --- modes -------------------------------------------------------------------------------------

# the bounce-pitch pair of a full vehicle: the modes whose node (centre of oscillation) is given
BOUNCE_PITCH = ("heave", "pitch")


@dataclass(frozen=True)
class Mode:
    """One mode of the linear model.

    Attributes
    ----------
    name : str
        Half-car: ``heave``, ``roll``, ``hop_in_phase``, ``hop_anti_phase`` (symmetric vehicle) or
        ``hop_L`` / ``hop_R`` (one wheel dominates). Full vehicle: ``heave``, ``pitch``, ``roll``,
        ``hop_front_in_phase``, ``hop_front_anti_phase``, ``hop_rear_in_phase``,
        ``hop_rear_anti_phase`` (or ``hop_FL`` ... ``hop_RR`` when one wheel dominates).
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
        kinetic-energy share) is 1 with zero phase; in m for ``z_s`` and the wheels ``z_u...``
        and rad for ``phi_s`` (and ``theta_s``) per unit of the dominant coordinate.
    energy_share : dict
        Coordinate name -> share of the modal kinetic energy ``M_ii |v_i|^2 / sum_j M_jj |v_j|^2``.
    kind : str
        ``oscillatory`` or ``overdamped``.
    node_x_m : float or None
        Full vehicle, ``heave`` and ``pitch`` (the bounce-pitch pair, FULLCAR.md 7.5): the node or
        centre of oscillation, the station ``x`` [m, forward from the CG] where the body's vertical
        motion ``z(x) = z_s - x theta_s`` vanishes, ``x = Re(z_s / theta_s)`` (the least-squares
        node when damping makes the ratio complex); the quantity of Olley's flat-ride rules.
        None for the other modes, the half-car's, and a mode without pitch (node at infinity).
    """

    name: str
    eigenvalue: complex
    natural_frequency: float
    damping_ratio: float
    damped_frequency: float
    shape: dict
    energy_share: dict
    kind: str = "oscillatory"
    node_x_m: float | None = None

    def to_dict(self):
        """JSON-ready: ``name``, ``f_n_Hz``, ``zeta``, ``f_damped_Hz``, ``shape``, ...,
        ``node_x_m``."""
        return {
            "name": self.name, "f_n_Hz": self.natural_frequency, "zeta": self.damping_ratio,
            "f_damped_Hz": self.damped_frequency, "kind": self.kind,
            "eigenvalue": {"real": self.eigenvalue.real, "imag": self.eigenvalue.imag},
            "shape": {name: {"amplitude": abs(v),
                             "phase_deg": math.degrees(math.atan2(v.imag, v.real)),
                             "unit": coordinate_unit(name)} for name, v in self.shape.items()},
            "energy_share": dict(self.energy_share),
            "node_x_m": self.node_x_m,
        }


def coordinate_unit(name):
    """Unit of a coordinate (rad for the angles, m for the displacements)."""
    return _UNITS.get(name) or ("rad" if name in ("theta_s", "phi_s") else "m")


def modes(system=None, **options):
    """Modes of the linearized model: natural frequency, damping ratio, name and shape.

    Parameters
    ----------
    system : LinearModel or Vehicle or FullVehicle, optional
        A linear model, or a vehicle (default: the built-in half-car) to linearize with
        ``options`` (those of :func:`linearize`, e.g. ``preset``, ``damper``, ``a_y``).

    Returns
    -------
    list of Mode
        Sorted by natural frequency.

    Notes
    -----
    Each eigenvector's coordinate part ``v`` is weighted by the diagonal of the mass matrix at the
    operating point (kinetic-energy shares). A mode is a body mode when the body coordinates hold
    most of its energy, otherwise a wheel mode.

    Half-car: a body mode is ``heave`` if ``z_s`` dominates, else ``roll``; a wheel mode is
    ``hop_in_phase`` / ``hop_anti_phase`` when the in-phase ``(z_uL + z_uR)`` or anti-phase
    ``(z_uL - z_uR)`` pattern carries at least :data:`PHASE_PATTERN_SHARE` of the wheels' energy,
    else ``hop_L`` / ``hop_R`` by the dominant wheel.

    Full vehicle (FULLCAR.md 7.5): a body mode is ``roll`` if ``phi_s`` holds more energy than
    ``z_s`` and ``theta_s`` together, else ``heave`` or ``pitch`` by which of ``z_s`` and
    ``theta_s`` dominates (of two bounce-pitch modes with the same name, the one with the larger
    ``z_s`` share is ``heave``); both get :attr:`Mode.node_x_m`. A wheel mode belongs to the axle
    whose wheels hold more of its energy and is ``hop_<axle>_in_phase`` / ``_anti_phase`` by the
    same pattern rule on that axle's wheels, else ``hop_<corner>``. A repeated name gets a suffix
    ``_2``.
    """
    linear_model = _as_linear_model(system, options)
    table = linear_model.table
    eigenvalues, vectors = np.linalg.eig(linear_model.A)
    n_q = len(table.coordinates)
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
        found.append(_make_mode(value, None, shape, weights, table))
    # overdamped modes: real eigenvalues come in pairs (complex ones in conjugate pairs); pair
    # those whose vectors have the closest mirror symmetry (exact on a symmetric vehicle: the
    # slow and fast root of one symmetric or antisymmetric motion)
    real.sort(key=lambda item: (_mirror_symmetry(item[1], weights, table), -item[0]))
    for first, second in zip(real[0::2], real[1::2]):
        slow, fast = (first, second) if abs(first[0]) <= abs(second[0]) else (second, first)
        found.append(_make_mode(slow[0], fast[0], slow[1], weights, table))
    found.sort(key=lambda mode: mode.natural_frequency)
    if table.name == "full":
        found = _name_bounce_pitch_pair(found)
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


def _mirror_symmetry(shape, weights, table=None):
    """Share of a mode's (mass-weighted) motion that is mirror symmetric (y -> -y): 1 for heave-
    like, 0 for roll-like motion."""
    table = table or MODEL_TABLES["half"]
    scaled = np.sqrt(weights) * shape
    image = np.empty_like(scaled)
    for i, (j, sign) in enumerate(table.mirror):
        image[i] = sign * scaled[j] if sign < 0 else scaled[j]
    symmetric = float(np.sum(np.abs(scaled + image) ** 2))
    antisymmetric = float(np.sum(np.abs(scaled - image) ** 2))
    return symmetric / (symmetric + antisymmetric)


def _phase_pattern(shape, weights, left, right):
    """``in_phase``, ``anti_phase`` or None: the pattern of two wheels' (mass-weighted) motion
    that carries at least :data:`PHASE_PATTERN_SHARE` of their energy."""
    a = math.sqrt(weights[left]) * shape[left]
    b = math.sqrt(weights[right]) * shape[right]
    in_phase = abs(a + b) ** 2
    anti_phase = abs(a - b) ** 2
    share = in_phase / (in_phase + anti_phase)
    if share >= PHASE_PATTERN_SHARE:
        return "in_phase"
    if share <= 1.0 - PHASE_PATTERN_SHARE:
        return "anti_phase"
    return None


def _classify(shape, weights):
    """Mode name from a half-car coordinate-space eigenvector (see :func:`modes`)."""
    energy = _energy(shape, weights)
    if energy[_Z_S] + energy[_PHI_S] >= energy[_Z_UL] + energy[_Z_UR]:
        return "heave" if energy[_Z_S] >= energy[_PHI_S] else "roll"
    pattern = _phase_pattern(shape, weights, _Z_UL, _Z_UR)
    if pattern is not None:
        return f"hop_{pattern}"
    return "hop_L" if energy[_Z_UL] >= energy[_Z_UR] else "hop_R"


def _classify_full(shape, weights, table):
    """Mode name from a full-vehicle coordinate-space eigenvector (see :func:`modes`)."""
    energy = _energy(shape, weights)
    index = {name: i for i, name in enumerate(table.coordinates)}
    z_s, theta_s, phi_s = (energy[index[name]] for name in ("z_s", "theta_s", "phi_s"))
    wheels = {c: index[f"z_u{c}"] for c in table.corners}
    if z_s + theta_s + phi_s >= sum(energy[i] for i in wheels.values()):
        if phi_s >= z_s + theta_s:
            return "roll"
        return "heave" if z_s >= theta_s else "pitch"
    axle, (left, right) = max(table.axles.items(),
                              key=lambda item: energy[wheels[item[1][0]]]
                              + energy[wheels[item[1][1]]])
    pattern = _phase_pattern(shape, weights, wheels[left], wheels[right])
    if pattern is not None:
        return f"hop_{axle}_{pattern}"
    return f"hop_{left if energy[wheels[left]] >= energy[wheels[right]] else right}"


def _node(shape, table):
    """The node ``x = Re(z_s / theta_s)`` [m] of a bounce-pitch mode (None without pitch)."""
    z_s = shape[table.coordinates.index("z_s")]
    theta_s = shape[table.coordinates.index("theta_s")]
    if abs(theta_s) <= 1e-12 * abs(z_s):
        return None
    return float((z_s / theta_s).real)


def _name_bounce_pitch_pair(found):
    """Two bounce-pitch modes with the same name: the one with the larger ``z_s`` share of the
    body's heave-pitch energy is ``heave``, the other ``pitch``."""
    pair = [mode for mode in found if mode.name in BOUNCE_PITCH]
    if len(pair) != 2 or pair[0].name != pair[1].name:
        return found

    def heave_share(mode):
        z_s, theta_s = mode.energy_share["z_s"], mode.energy_share["theta_s"]
        return z_s / (z_s + theta_s)

    heave = max(pair, key=heave_share)
    return [dataclasses.replace(mode, name="heave" if mode is heave else "pitch")
            if mode in pair else mode for mode in found]


def _make_mode(value, second_real, shape, weights, table=None):
    table = table or MODEL_TABLES["half"]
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
    if table.name == "half":
        name, node = _classify(shape, weights), None
    else:
        name = _classify_full(shape, weights, table)
        node = _node(normalized, table) if name in BOUNCE_PITCH else None
    return Mode(name=name, eigenvalue=eigenvalue,
                natural_frequency=float(natural), damping_ratio=float(zeta),
                damped_frequency=float(damped),
                shape={n: complex(v) for n, v in zip(table.coordinates, normalized)},
                energy_share={n: float(v) for n, v in zip(table.coordinates, share)}, kind=kind,
                node_x_m=node)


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
        Names of the model's excitations (:data:`EXCITATIONS`; a full vehicle's in
        :data:`MODEL_TABLES`).
    speed : float or None
        Forward speed [m/s] of a full vehicle's wheelbase delay (None for the half-car).
    """

    frequency: np.ndarray
    values: np.ndarray
    output_names: tuple
    output_units: tuple
    excitations: tuple
    speed: float | None = None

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


def frequency_response(system=None, frequencies=None, *, excitations=None, speed=None,
                       **options):
    """Frequency responses from the road inputs to the model's outputs.

    Parameters
    ----------
    system : LinearModel or Vehicle or FullVehicle, optional
        A linear model, or a vehicle (default: the built-in half-car) linearized with
        ``options`` (those of :func:`linearize`, e.g. ``preset``, ``damper``, ``outputs``).
    frequencies : array, optional
        Frequencies [Hz] (default: :func:`frequency_grid` ``(0.1, 30, 400)``).
    excitations : sequence of str, optional
        Names of the model's excitations (default: all). Half-car (:data:`EXCITATIONS`):
        ``inphase`` (both roads ``z_0``), ``antiphase`` (left ``+z_0``, right ``-z_0``),
        ``left``, ``right`` (one road ``z_0``, the other still). Full vehicle: the same patterns
        under the front wheels, reaching the rear wheels of the same tracks ``L / V`` later, and
        ``front``, ``rear`` (both wheels of one axle, the other axle still).
    speed : float, optional
        Full vehicle: the forward speed [m/s] of the wheelbase delay (default
        :data:`DEFAULT_SPEED` = 20 m/s). Not for the half-car.

    Returns
    -------
    FrequencyResponse
        Outputs per metre of road displacement amplitude, e.g. ``z_s_ddot`` in (m/s^2)/m. The
        road rate enters with the displacement: ``u = [z_0, j omega z_0]``.
    """
    linear_model = _as_linear_model(system, options)
    f = frequency_grid() if frequencies is None else np.asarray(frequencies, dtype=float)
    names = linear_model.excitation_names if excitations is None else tuple(excitations)
    if not names:
        raise ValueError("excitations: give at least one")
    if linear_model.model == "half":
        if speed is not None:
            raise ValueError("speed applies to a full vehicle's wheelbase delay; the half-car "
                             "has one axle")
    else:
        speed = DEFAULT_SPEED if speed is None else speed
        linear_model.delay(speed)
    for name in names:
        if not isinstance(name, str):
            raise ValueError(f"excitations: names of {', '.join(linear_model.excitation_names)}, "
                             f"got {name!r}")
        linear_model._excitation_patterns(name)
    values = np.stack([linear_model.transfer(f, name, speed=speed) for name in names], axis=-1)
    largest = np.max(np.abs(values), axis=(0, 2), keepdims=True)
    values = np.where(np.abs(values) <= ZERO_RESPONSE * largest, 0.0, values)
    return FrequencyResponse(frequency=f, values=values, output_names=linear_model.output_names,
                             output_units=linear_model.output_units, excitations=names,
                             speed=None if speed is None else float(speed))


# --- ride rates (FULLCAR.md 7.5) -----------------------------------------------------------------

@dataclass(frozen=True)
class AxleRide:
    """The ride rate and ride frequency of one axle, per wheel (FULLCAR.md 7.5).

    Attributes
    ----------
    axle : str
        ``front``, ``rear`` (full vehicle) or ``axle`` (half-car).
    ride_rate : float
        ``K_r`` [N/m per wheel]: half the static heave stiffness of the axle between the body and
        the wheel centres with both wheels moving together, read from the linearized model (the
        anti-roll bar does not count; the strut through its motion ratio, the spring preload
        through the linkage's curvature and the lateral tire spring through the scrub do).
    tire_rate : float
        ``K_t`` [N/m per wheel]: the tire's vertical stiffness, read from the same model (the
        road input's force on the wheel).
    equivalent_rate : float
        ``K_r K_t / (K_r + K_t)`` [N/m per wheel]: ride rate and tire in series.
    sprung_mass_per_wheel : float
        The sprung mass one wheel carries at rest [kg]: the axle's lever-rule share, halved
        (FULLCAR.md 3; the half-car: ``m_s / 2``).
    ride_frequency : float
        ``sqrt(equivalent_rate / sprung_mass_per_wheel) / (2 pi)`` [Hz], the classical
        quarter-car ride frequency of the axle.
    """

    axle: str
    ride_rate: float
    tire_rate: float
    equivalent_rate: float
    sprung_mass_per_wheel: float
    ride_frequency: float

    def to_dict(self):
        """JSON-ready, keys with units."""
        return {"ride_rate_N_m": self.ride_rate, "tire_rate_N_m": self.tire_rate,
                "equivalent_rate_N_m": self.equivalent_rate,
                "sprung_mass_per_wheel_kg": self.sprung_mass_per_wheel,
                "ride_frequency_Hz": self.ride_frequency}


def stiffness_matrix(linear_model):
    """The static stiffness ``K = -dQ/dq = -M A_qq`` [N/m, N, N m/rad] at the operating point.

    At a steady state ``Q - h = 0``, so the coordinate block of ``A`` (``d q_ddot / d q``) is
    ``M^-1 dQ/dq`` exactly and ``K = -M A_qq``.
    """
    n_q = len(linear_model.coordinate_names)
    return -linear_model.mass_matrix @ linear_model.A[n_q:, :n_q]


def ride_rates(vehicle=None, *, preset="exact"):
    """Ride rate, tire rate and ride frequency of each axle (FULLCAR.md 7.5).

    The model is linearized at static equilibrium (undamped: the dampers do not load a static
    deflection) and its stiffness matrix ``K`` (:func:`stiffness_matrix`) is read with the body
    held still and both wheels of an axle moved up together, ``e`` = 1 on the two wheel
    coordinates: ``e^T K e`` is the axle's heave stiffness to ground (suspension and tires), the
    tires' part is ``K_tL + K_tR`` (the road input's force on each wheel, ``M B``), and the ride
    rate per wheel is ``K_r = (e^T K e - K_tL - K_tR) / 2``. Because both wheels move together
    the anti-roll bar does not twist and adds nothing.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in half-car.
    preset : {"exact", "paper"}

    Returns
    -------
    dict
        Axle name (``front``, ``rear``; the half-car's ``axle``) -> :class:`AxleRide`.
    """
    from .vehicle import load_vehicle

    vehicle = load_vehicle() if vehicle is None else vehicle
    linear_model = linearize(vehicle, preset=preset, damping=False, outputs=("z_s_ddot",))
    table = linear_model.table
    n_q = len(table.coordinates)
    stiffness = stiffness_matrix(linear_model)
    road_forces = linear_model.mass_matrix @ linear_model.B[n_q:]
    if table.name == "full":
        from .fullcar import axle_loads
        masses = {name: load / vehicle.gravity / 2.0
                  for name, load in zip(("front", "rear"), axle_loads(vehicle))}
    else:
        masses = {"axle": vehicle.sprung.mass / 2.0}
    result = {}
    for axle, corners in table.axles.items():
        wheels = [table.coordinates.index(f"z_u{c}") for c in corners]
        roads = [linear_model.input_index(f"z_0{c}") for c in corners]
        heave = float(sum(stiffness[i, j] for i in wheels for j in wheels))
        tires = [float(road_forces[i, r]) for i, r in zip(wheels, roads)]
        ride = 0.5 * (heave - sum(tires))
        tire = 0.5 * sum(tires)
        equivalent = ride * tire / (ride + tire)
        mass = masses[axle]
        result[axle] = AxleRide(axle=axle, ride_rate=ride, tire_rate=tire,
                                equivalent_rate=equivalent, sprung_mass_per_wheel=mass,
                                ride_frequency=math.sqrt(equivalent / mass) / (2.0 * math.pi))
    return result
