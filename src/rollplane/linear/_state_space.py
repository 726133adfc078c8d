"""The linear state-space model: the compiled model as a function of (state, inputs), operating
points, the Jacobian, :class:`LinearModel` and :func:`linearize`."""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from ..models import halfcar as model
from ._dampers import linear_damper
from ._tables import (DEFAULT_SPEED, DISPLACEMENT_STEP, LIFT_OFF_MARGIN, MODEL_TABLES,
                      NEWTON_MAX_ITERATIONS, NEWTON_MAX_UPDATE, NEWTON_TOLERANCE, RATE_STEP,
                      ROAD_STEP, SIGNED_NLT_DESCRIPTION, _check_outputs, _index, _model,
                      _units, model_table)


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
    from ..solve import resolve_damper
    from ..vehicle import FullVehicle, Vehicle, load_vehicle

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
    from ..vehicle import FullVehicle, Vehicle

    if isinstance(system, LinearModel):
        if options:
            raise ValueError(f"{', '.join(options)}: options of linearize() do not apply to an "
                             "already linearized model")
        return system
    if system is None or isinstance(system, (Vehicle, FullVehicle)):
        return linearize(system, **options)
    raise TypeError(f"expected a LinearModel or a Vehicle, got {type(system).__name__}")
