"""The handling model: the full vehicle steered on a flat road, with slip tires (HANDLING.md 1-2).

The model as the solver sees it (:mod:`rollplane.models`): its kernel, parameter vector, inputs,
statics and derived data. The layout, output columns and compiled equations are
:mod:`rollplane.models.handling_core` (docs/handling.md derives them); the names of the model
interface are imported here from there.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import integrator
from ..tires.compiled import N_TIRE_BLOCK
from . import fullcar
from .corner import PRESETS  # noqa: F401 (the model's interface)
from .corner import ROAD_NONE, S_ROAD_KIND
from .handling_core import (COLUMN_INDEX, COL_CLIP, CORNERS, H_ACKERMANN, H_AERO_DRAG,
                            H_AERO_LIFT, H_ASSEMBLE_ONLY, H_BRAKE_FRONT, H_BUMP_STEER,
                            H_DRAG_HEIGHT, H_DRIVEN_REAR, H_FZ_STATIC, H_I_XZ,
                            H_I_Z, H_LAG_D, H_LAG_E, H_LIFT_LIMIT, H_MASS, H_MU, H_PREVIEW,
                            H_RATIO, H_ROLL_LIMIT,
                            H_ROLL_STEER, H_SIGMA, H_SIGMA_RULE, H_SPEED_GAIN, H_SPEED_MODE,
                            H_SPIN_BETA, H_SPIN_YAW, H_STEER_KIND, H_TILT_MAX, H_TILT_RATE,
                            H_TRACK, H_UNDERSTEER, H_YAW_A, H_YAW_B, K_B0,
                            K_B1, K_B2, K_D, K_E, K_RHS, K_X, NAME, N_OUTPUTS, N_PARAMS, N_Q,
                            N_STATE, N_WHEEL_WORK, OUTPUT_COLUMNS, RATE_NAMES, SPEED_AX,
                            SPEED_COAST, SPEED_HOLD, STATE_NAMES, STATUS_OK, STEER_DRIVER,
                            STEER_TABLE, STOP_MESSAGES, TABLE_ROWS, TIRE_OFFSET, TIRE_STATE_NAMES,
                            WHEELS, WORK_SIZE, W_SYSTEM, W_WHEEL, X_PSI, X_Q, X_QDOT, X_R, X_TIRE,
                            X_U, X_V, X_X, X_Y, evaluate)  # noqa: F401 (the model's interface)


# --- the model as the solver sees it ------------------------------------------------------------

KERNEL = integrator.build("handling", evaluate, N_STATE, N_OUTPUTS, fullcar.next_input_change,
                          work_size=WORK_SIZE)


# --- Python layer ---------------------------------------------------------------------------------

static_equilibrium = fullcar.static_equilibrium
apply_damper = fullcar.apply_damper
set_dampers = fullcar.set_dampers      # the damper slots are the full vehicle's
damper_names = fullcar.damper_names
without_damping = fullcar.without_damping
DEFAULT_SPEED_GAIN = 2.0        # [1/s]: the speed controller's bandwidth (hold mode)
DEFAULT_SPIN_BETA_DEG = 30.0    # [deg]
DEFAULT_ROLL_LIMIT_DEG = 45.0   # [deg]
DEFAULT_LIFT_LIMIT = 0.25       # [m]
# a spin-out: the yaw rate beyond three times what friction allows a steady turn, |r| u > 3 mu g.
# On the default car the controlled runs' transients stay below 2.3 mu g (the sine with dwell at
# 4.5-6.5 A, that recovers or spins only later by its sideslip), a spinning car passes 3.8, so
# the factor needs no time held (docs/handling.md, "runs that end early")
DEFAULT_SPIN_YAW_FACTOR = 3.0   # [-]
# the driver's error loop runs at a quarter of the car's yaw natural frequency: slow enough
# that the car follows its steering at any speed (a loop within a factor 2-3 of the car's yaw
# mode oscillates on the default car at 25 m/s), the path's curvature feedforward doing the
# tracking (docs/handling.md, "the driver")
DEFAULT_PREVIEW_RATIO = 4.0     # [-]
SPEED_MODES = {"coast": SPEED_COAST, "hold": SPEED_HOLD, "a_x": SPEED_AX}
# The largest step of a steering run on a flat road [s]. The project's 10 ms
# (rollplane.solve.DEFAULT_MAX_STEP) keeps the stages from stepping over a short road event; a run
# with no road input has none (its steering, speed and path tables change over tenths of a second
# and the error control follows them), and 20 ms takes 15 % fewer evaluations of a 5-s step steer
# for a deviation from a tight reference of a few 1e-6 of each measure's peak (docs/handling.md,
# "Solver"). A run with a road input keeps the project's bound.
DEFAULT_MAX_STEP = 2e-2


@dataclass(frozen=True)
class HandlingInput:
    """What drives one run of the handling model (built by :mod:`rollplane.models.steer_inputs`).

    Attributes
    ----------
    steer : ndarray or None
        ``2 x n`` ``[t [s], delta_sw [rad]]`` (steering-wheel angle, positive right), or None
        (no steering, or the path-following driver of ``path``).
    path : ndarray or None
        ``2 x n`` ``[X [m], Y_path [m]]`` (Y positive right): a centreline the preview driver
        follows (ISO 3888-2), or None.
    speed_mode : str
        ``"hold"`` (a speed controller's force on the driven axle), ``"coast"`` (no longitudinal
        force) or ``"a_x"`` (a longitudinal acceleration demand, ``demand``).
    demand : ndarray or None
        ``2 x n`` ``[t, speed [m/s]]`` (hold) or ``[t, a_x [m/s^2]]`` (a_x); None: hold the
        initial speed.
    tilt_rate : float
        Tilt-table rate [rad/s] (0: no tilt); the gravity vector turns in the roll plane, the right
        side going down.
    tilt_max : float
        Largest tilt [rad].
    preview_ratio : float
        The car's yaw natural frequency over the driver's error loop's [-] (> 1): sets the
        preview distance.
    initial_x : float
        The frame origin's ground position ``X`` at the start [m] (the lane change starts its
        run-in before the course's origin).
    """

    steer: np.ndarray | None = None
    path: np.ndarray | None = None
    speed_mode: str = "hold"
    demand: np.ndarray | None = None
    tilt_rate: float = 0.0
    tilt_max: float = 0.0
    preview_ratio: float = DEFAULT_PREVIEW_RATIO
    initial_x: float = 0.0


def _friction(tire_forces, tire, load):
    """The tire's friction coefficient for the longitudinal limit [-]: the linear tire's ``mu``,
    or the Magic Formula's pure-slip peak ``|F_y| / F_z`` at the static load."""
    if tire_forces.model == "linear":
        return float(tire_forces.mu)
    alpha = np.radians(np.linspace(0.5, 25.0, 50))
    forces = tire.forces(fz=np.full_like(alpha, load), alpha=alpha)
    return float(np.max(np.abs(forces["fy"])) / load)


def parameter_vector(vehicle, preset="exact", *, road=None, run=None, speed=0.0,
                     tire_damping=True, dampers=None, statics=None):
    """The compiled handling model's parameter vector for one run of a full vehicle.

    Parameters
    ----------
    vehicle : FullVehicle
        With its handling data (``rollplane.vehicle.require_handling_data``).
    preset : {"exact", "paper"}
    road : RoundedPulse or RoadProfile or None
        A road input, as the full vehicle's (:func:`rollplane.models.fullcar.set_road`).
    run : HandlingInput or None
    speed : float
        Initial (and nominal) forward speed [m/s].
    tire_damping, dampers, statics
        As :func:`rollplane.models.fullcar.parameter_vector`.

    Returns
    -------
    ndarray (N_PARAMS,)
    """
    from ..vehicle import require_handling_data

    require_handling_data(vehicle)
    ratio = vehicle.steering.ratio
    if not (isinstance(ratio, (int, float)) and math.isfinite(ratio) and ratio > 0):
        raise ValueError(f"steering.ratio: must be > 0, got {ratio!r}")
    statics = statics or static_equilibrium(vehicle)
    base = fullcar.parameter_vector(vehicle, preset, speed=speed, tire_damping=tire_damping,
                                    dampers=dampers, statics=statics)
    p = np.zeros(N_PARAMS)
    p[:fullcar.N_PARAMS] = base
    sprung = vehicle.sprung
    steering = vehicle.steering
    p[H_I_Z] = sprung.yaw_inertia
    p[H_I_XZ] = sprung.roll_yaw_product
    p[H_MASS] = vehicle.total_mass
    p[H_RATIO] = steering.ratio
    p[H_ACKERMANN] = steering.ackermann
    p[H_BUMP_STEER] = steering.bump_steer_front
    p[H_BUMP_STEER + 1] = steering.bump_steer_rear
    p[H_ROLL_STEER] = steering.roll_steer_front
    p[H_ROLL_STEER + 1] = steering.roll_steer_rear
    p[H_SPEED_GAIN] = DEFAULT_SPEED_GAIN
    p[H_BRAKE_FRONT] = vehicle.longitudinal.brake_balance_front
    p[H_DRIVEN_REAR] = 1.0 if vehicle.longitudinal.driven_axle == "rear" else 0.0
    p[H_SPIN_BETA] = math.radians(DEFAULT_SPIN_BETA_DEG)
    p[H_SPIN_YAW] = DEFAULT_SPIN_YAW_FACTOR
    p[H_ROLL_LIMIT] = math.radians(DEFAULT_ROLL_LIMIT_DEG)
    p[H_LIFT_LIMIT] = DEFAULT_LIFT_LIMIT
    p[H_TRACK] = 2.0 * vehicle.front.half_track
    rule = [axle.tire_forces.sigma_y is None for axle in vehicle.axles]
    if rule[0] != rule[1]:
        raise ValueError("axles.*.tire_forces.sigma_y: give both axles a length or both the "
                         "rule C_alpha/K_tl")
    # the rule at the current load changes nothing for a tire whose stiffness does not depend
    # on the load (a linear tire that is not load-sensitive): its constant length is exact
    varies = [axle.tire_forces.model != "linear" or bool(axle.tire_forces.load_sensitive)
              for axle in vehicle.axles]
    p[H_SIGMA_RULE] = 1.0 if rule[0] and any(varies) else 0.0
    for a, axle in enumerate(vehicle.axles):
        data = axle.tire_forces
        tire = data.tire
        for side, name in enumerate(("left", "right")):
            k = 2 * a + side
            load = statics[a].tire_load[side]
            p[H_FZ_STATIC + k] = load
            p[TIRE_OFFSET[k]:TIRE_OFFSET[k] + N_TIRE_BLOCK] = tire.parameter_block(name)
            stiffness = abs(float(np.asarray(tire.cornering_stiffness(load))))
            p[H_SIGMA + k] = data.relaxation_length(stiffness,
                                                    axle.corner(name).tire.lateral_stiffness)
        p[H_MU + a] = _friction(data, tire, statics[a].tire_load[0])
    p[H_UNDERSTEER] = understeer_gradient(vehicle, statics)
    p[H_YAW_A], p[H_YAW_B] = yaw_frequency_terms(vehicle, statics)
    p[H_LAG_D], p[H_LAG_E] = steer_lag_terms(vehicle, statics)
    aero = vehicle.aero
    # no [aero] table: no aerodynamic force (HANDLING.md 1); the drag point's height is then unused
    p[H_DRAG_HEIGHT] = sprung.cg[1]
    if aero is not None:
        half_rho = 0.5 * aero.air_density
        p[H_AERO_DRAG] = half_rho * aero.drag_area
        p[H_AERO_LIFT] = half_rho * aero.lift_area_front
        p[H_AERO_LIFT + 1] = half_rho * aero.lift_area_rear
        if aero.drag_height is not None:
            p[H_DRAG_HEIGHT] = aero.drag_height
    return set_inputs(p, road=road, run=run, speed=speed)


def understeer_gradient(vehicle, statics):
    """The linear understeer gradient ``K = F_zf / C_f - F_zr / C_r`` [rad per g] (HANDLING.md
    6.1): axle static loads [N] over axle cornering stiffnesses [N/rad] at those loads (two
    tires each), the steady yaw gain ``(u/L) / (1 + K u^2/(g L))`` the driver inverts."""
    K = 0.0
    for a, axle in enumerate(vehicle.axles):
        loads = statics[a].tire_load
        tire = axle.tire_forces.tire
        stiffness = sum(abs(float(np.asarray(tire.cornering_stiffness(load)))) for load in loads)
        K += (1.0 if a == 0 else -1.0) * sum(loads) / stiffness
    return K


def yaw_frequency_terms(vehicle, statics):
    """``(A [m^2/s^4], B [1/s^2])`` of the linear bicycle model's yaw natural frequency
    ``omega^2 = A / u^2 + B`` (two-DOF bicycle, HANDLING.md 6.2): ``A = C_f C_r L^2 / (M I_z)``,
    ``B = (b C_r - a C_f) / I_z``, axle cornering stiffnesses ``C`` [N/rad] at the static loads,
    ``a, b`` the frame origin to the axles [m], ``M`` the total mass, ``I_z`` the whole vehicle's
    yaw inertia about the frame origin (the unsprung masses as points at their axles)."""
    stiff = _axle_cornering_stiffnesses(vehicle, statics)
    front, rear = vehicle.front.x, -vehicle.rear.x
    wheelbase = front + rear
    inertia = _yaw_inertia(vehicle)
    A = stiff[0] * stiff[1] * wheelbase ** 2 / (vehicle.total_mass * inertia)
    return A, (rear * stiff[1] - front * stiff[0]) / inertia


def steer_lag_terms(vehicle, statics):
    """``(D [m/s^2], E [m])`` of the driver's feedforward lag ``T(u) = D u / (A + B u^2) - E / u``
    [s] (``A, B`` of :func:`yaw_frequency_terms`): the low-frequency lag of the two-DOF bicycle
    model's lateral acceleration behind its steer (HANDLING.md 6.2), ``a_1 - b_1`` of
    ``a_y / delta = G (1 + b_1 s + b_2 s^2) / (1 + a_1 s + a_2 s^2)``: ``a_1 = 2 zeta / omega =
    D u / (A + B u^2)``, ``D = (C_f + C_r) / M + (a^2 C_f + b^2 C_r) / I_z``, ``b_1 = b / u`` (the
    single-track model's equations solved for ``a_y / delta``; checked against them in
    ``tests/test_handling_balance.py``), plus the front tires' first-order relaxation
    ``sigma_f / u`` (HANDLING.md 2): ``E = b - sigma_f``. Stiffnesses, mass and inertia as :func:`yaw_frequency_terms`; ``sigma_f``
    the front tires' relaxation length at their static load [m]."""
    stiff = _axle_cornering_stiffnesses(vehicle, statics)
    front, rear = vehicle.front.x, -vehicle.rear.x
    inertia = _yaw_inertia(vehicle)
    damping = ((stiff[0] + stiff[1]) / vehicle.total_mass
               + (front ** 2 * stiff[0] + rear ** 2 * stiff[1]) / inertia)
    axle = vehicle.front
    load = statics[0].tire_load[1]
    sigma = axle.tire_forces.relaxation_length(
        abs(float(np.asarray(axle.tire_forces.tire.cornering_stiffness(load)))),
        axle.corner("right").tire.lateral_stiffness)
    return damping, rear - sigma


def _axle_cornering_stiffnesses(vehicle, statics):
    """``[C_f, C_r]`` [N/rad]: each axle's two tires' ``|dF_y/dalpha|`` at their static loads."""
    return [sum(abs(float(np.asarray(axle.tire_forces.tire.cornering_stiffness(load))))
                for load in statics[a].tire_load) for a, axle in enumerate(vehicle.axles)]


def _yaw_inertia(vehicle):
    """The whole vehicle's yaw inertia about the frame origin [kg m^2] (the unsprung masses as
    points at their axles)."""
    return vehicle.sprung.yaw_inertia + sum(
        (axle.left.unsprung_mass + axle.right.unsprung_mass) * axle.x ** 2
        for axle in vehicle.axles)


def set_inputs(p, *, road=None, run=None, speed=0.0, **unused):
    """Write a run's road, steering and speed inputs into ``p`` (in place; returns it)."""
    run = HandlingInput() if run is None else run
    p[fullcar.P_SPEED] = speed
    fullcar.set_road(p, road, speed)
    fullcar.set_accelerations(p, None, None)
    p[H_STEER_KIND] = STEER_DRIVER if run.path is not None else STEER_TABLE
    if run.speed_mode not in SPEED_MODES:
        raise ValueError(f"speed_mode must be one of {', '.join(SPEED_MODES)}, got "
                         f"{run.speed_mode!r}")
    p[H_SPEED_MODE] = SPEED_MODES[run.speed_mode]
    p[H_TILT_RATE] = run.tilt_rate
    p[H_TILT_MAX] = run.tilt_max
    p[H_PREVIEW] = run.preview_ratio
    return p


def _uniform(table, n, end=None):
    """Resample a ``2 x m`` table (increasing abscissa) on ``n`` uniform points up to ``end``."""
    x = np.asarray(table[0], dtype=float)
    y = np.asarray(table[1], dtype=float)
    stop = x[-1] if end is None else max(end, x[-1])
    grid = np.linspace(x[0], stop if stop > x[0] else x[0] + 1.0, n)
    return grid, np.interp(grid, x, y)


TABLE_STEP = 1e-3     # [s] the steering table's resampling step (a 720 deg/s ramp: 0.7 deg)


def input_tables(road=None, run=None, speed=0.0, duration=1.0):
    """The road table (as the full vehicle's) and the ``TABLE_ROWS x n`` input table
    ``[t, delta_sw, speed or a_x demand, X, Y_path]`` (each abscissa uniform) of a run."""
    road_table, _ = fullcar.input_tables(road=road)
    run = HandlingInput() if run is None else run
    n = max(2, int(math.ceil(duration / TABLE_STEP)) + 1)
    table = np.zeros((TABLE_ROWS, n))
    table[0] = np.linspace(0.0, duration, n)
    if run.steer is not None:
        steer = np.asarray(run.steer, dtype=float)
        table[1] = np.interp(table[0], steer[0], steer[1])
    if run.demand is not None:
        demand = np.asarray(run.demand, dtype=float)
        table[2] = np.interp(table[0], demand[0], demand[1])
    else:
        table[2] = speed if run.speed_mode == "hold" else 0.0
    if run.path is not None:
        table[3], table[4] = _uniform(run.path, n)
    else:
        table[3] = np.linspace(0.0, 1.0, n)
    return road_table, table


def initial_state(state=None, speed=0.0, initial_x=0.0):
    """The run's initial state (default: the static equilibrium rolling straight at ``speed``
    [m/s] from ``X = initial_x`` [m])."""
    if state is None:
        x0 = np.zeros(N_STATE)
        x0[X_U] = speed
        x0[X_X] = initial_x
        return x0
    x0 = np.asarray(state, dtype=float)
    if x0.shape != (N_STATE,) or not np.all(np.isfinite(x0)):
        names = STATE_NAMES + RATE_NAMES + TIRE_STATE_NAMES
        raise ValueError(f"initial_state must be {N_STATE} finite values [{', '.join(names)}]")
    return x0


def has_aero(p):
    """Whether the parameter vector ``p`` carries aerodynamic forces (an ``[aero]`` table with a
    non-zero area)."""
    return bool(p[H_AERO_DRAG] != 0.0 or p[H_AERO_LIFT] != 0.0 or p[H_AERO_LIFT + 1] != 0.0)


def aero_trim(x0, p, road_table, table):
    """The initial state ``x0`` with the body and wheels in their equilibrium under the
    aerodynamic forces at the initial speed (docs/handling.md, "Aerodynamics"): the seven
    coordinates ``q`` for which their accelerations vanish at rest in ``q`` (``q_dot = 0``) and
    the planar state of ``x0``. The static equilibrium the run starts from otherwise holds at
    rest only: at speed the lift (and the drag's pitch moment) would set the body moving at the
    start. A coasting run is trimmed at its initial deceleration.

    Returns ``x0`` unchanged without aerodynamic forces, or at rest.

    Parameters
    ----------
    x0 : ndarray (N_STATE,)
    p : ndarray
        The run's parameter vector (:func:`parameter_vector`, its inputs set).
    road_table, table : ndarray
        The run's tables (:func:`input_tables`).
    """
    from scipy.optimize import root

    x0 = np.asarray(x0, dtype=float)
    if not has_aero(p) or x0[X_U] == 0.0 and x0[X_V] == 0.0:
        return x0
    work = np.zeros(WORK_SIZE)
    xdot = np.zeros(N_STATE)
    start = table[0, 0]

    def accelerations(q):
        x = x0.copy()
        x[X_Q:X_Q + 7] = q
        x[X_QDOT:X_QDOT + 7] = 0.0
        status = evaluate(start, x, p, road_table, table, xdot, work, np.empty(0))
        if status != STATUS_OK:
            return np.full(7, 1e6)
        return xdot[X_QDOT:X_QDOT + 7].copy()

    # judged by the residual: near the answer the step test can stall at rounding level
    solution = root(accelerations, x0[X_Q:X_Q + 7], method="hybr", tol=1e-12)
    if not np.all(np.abs(accelerations(solution.x)) < 1e-9):
        raise ValueError(f"no equilibrium of the body under the aerodynamic forces at "
                         f"{x0[X_U]:g} m/s ({solution.message})")
    trimmed = x0.copy()
    trimmed[X_Q:X_Q + 7] = solution.x
    trimmed[X_QDOT:X_QDOT + 7] = 0.0
    return trimmed


def derived_data(vehicle):
    """The full vehicle's derived data (:func:`rollplane.models.fullcar.derived_data`) and the
    handling model's: total mass, yaw inertia of the whole vehicle about the CG station, the
    static axle loads and relaxation lengths."""
    data = fullcar.derived_data(vehicle)
    p = parameter_vector(vehicle)
    data["model"] = NAME
    data["yaw_inertia_total_kg_m2"] = whole_vehicle_yaw_inertia(vehicle)
    data["relaxation_length_m"] = {c: float(p[H_SIGMA + k]) for k, c in enumerate(CORNERS)}
    data["steering_ratio"] = vehicle.steering.ratio
    return data


def whole_vehicle_yaw_inertia(vehicle):
    """Yaw inertia of the whole vehicle about the vertical through the CG station at rest
    [kg m^2]: the sprung mass's ``I_z`` plus the unsprung masses at their wheel centres."""
    total = vehicle.sprung.yaw_inertia
    for axle in vehicle.axles:
        for side in ("left", "right"):
            c = axle.corner(side)
            total += c.unsprung_mass * (axle.x ** 2 + c.hard_points.wheel_centre[0] ** 2)
    return total


def default_max_step(p):
    """The largest step [s] of a run with parameter vector ``p`` when the caller gives none:
    :data:`DEFAULT_MAX_STEP` on a flat road (no road input under any wheel), the project's
    :data:`rollplane.solve.DEFAULT_MAX_STEP` with a road input."""
    from ..solve import DEFAULT_MAX_STEP as ROAD_MAX_STEP

    flat = all(p[fullcar.CORNER_OFFSET[k] + S_ROAD_KIND] == ROAD_NONE for k in range(4))
    return DEFAULT_MAX_STEP if flat else ROAD_MAX_STEP


def stop_message(status):
    """The message of a run this model ended on purpose, or None."""
    return STOP_MESSAGES.get(int(status))


CLIP_NAMES = ((1, "F_z"), (2, "alpha"), (4, "gamma"), (8, "kappa"))


def run_summary(series):
    """What a run's metadata reports of the tires: the inputs the tire file's ranges clipped, per
    corner (``{"FL": ["alpha"], ...}``; empty when nothing was clipped)."""
    clipped = {}
    if len(series):
        for k, c in enumerate(CORNERS):
            flags = int(np.bitwise_or.reduce(series[:, COL_CLIP + k].astype(np.int64)))
            names = [name for bit, name in CLIP_NAMES if flags & bit]
            if names:
                clipped[c] = names
    return {"tire_range_clipping": clipped}


def system_matrices(spec, x, t=0.0):
    """The handling model's coupled system at state ``x`` of a prepared run (analysis and tests):
    ``(mass, rhs)``, the 10 x 10 matrix and right-hand side of ``mass @ [q_ddot, u_dot, v_dot,
    r_dot] = rhs`` (unknowns in the order ``STATE_NAMES``' rates and ``u, v, r``) as the compiled
    model assembles it, before it eliminates the wheels.

    Parameters
    ----------
    spec : rollplane.solve.RunSpec
        A prepared handling run (``rollplane.solve.prepare``).
    x : array (24,)
        State.
    t : float
        Time [s].
    """
    p = spec.params.copy()
    p[H_ASSEMBLE_ONLY] = 1.0
    work = np.zeros(WORK_SIZE)
    status = evaluate(t, np.asarray(x, dtype=float), p, spec.road_table, spec.lateral_table,
                      np.zeros(N_STATE), work, np.empty(0))
    if status != STATUS_OK:
        raise ValueError(f"the model cannot evaluate state {list(x)} (status {status})")
    a = work[W_SYSTEM:W_SYSTEM + 42].reshape(6, 7)
    # the 6 unknowns of ``a``: z_s, theta_s, phi_s, u, v, r; the full order: q (7), u, v, r
    index = (0, 1, 2, 7, 8, 9)
    mass = np.zeros((10, 10))
    rhs = np.zeros(10)
    for i, row in enumerate(index):
        rhs[row] = a[i, 6]
        for j, col in enumerate(index):
            mass[row, col] = a[i, j]
    for k in range(4):
        w = W_WHEEL + k * N_WHEEL_WORK
        coupling = (work[w + K_B0], work[w + K_B1], work[w + K_B2], 0.0, work[w + K_E],
                    work[w + K_X] * work[w + K_E])
        for i, row in enumerate(index):
            mass[row, 3 + k] = coupling[i]
            mass[3 + k, row] = coupling[i]
        mass[3 + k, 3 + k] = work[w + K_D]
        rhs[3 + k] = work[w + K_RHS]
    return mass, rhs


# --- measured runs (rollplane.measured) ----------------------------------------------------------

# a steering run: the driver's steering-wheel angle and the forward speed (HANDLING.md 3)
MEASURED_INPUTS = ("delta_sw_deg", "u")
# a start trim keeps the speed as measured (a level, not a displacement from rest)
LEVEL_INPUTS = ("u",)
RUN_KINDS = {
    "steering": "a steering run on a flat road: the steering-wheel angle delta_sw_deg drives the "
                "steering, the measured speed u is the held speed's reference (or [run] speed "
                "held without a u channel)",
}


def measured_inputs(kind, t, signals, speed=None):
    """Keyword arguments of :func:`rollplane.simulate` that drive the handling model with a
    measured steering run: a :class:`~rollplane.steering.SteerTable` of the steering-wheel
    angle, the speed held to the measured ``u`` (its first sample the initial speed), or held
    at ``speed`` without one (HANDLING.md 3, ``steer-table``).

    Parameters
    ----------
    kind : str
        A key of :data:`RUN_KINDS`.
    t : ndarray
        Uniform times from 0 [s].
    signals : dict of str to ndarray
        ``delta_sw_deg`` [deg] (positive right) and optionally ``u`` [m/s] on ``t``.
    speed : float, optional
        The held forward speed [m/s] of a run without a ``u`` channel.
    """
    from ..steering import SteerTable

    if kind not in RUN_KINDS:
        raise ValueError(f"run kind {kind!r}: a handling run is one of {', '.join(RUN_KINDS)}")
    if "delta_sw_deg" not in signals:
        raise ValueError("a steering run needs the steering-wheel angle delta_sw_deg as an input")
    measured_speed = signals.get("u")
    if measured_speed is not None:
        if np.any(measured_speed <= 0):
            i = int(np.flatnonzero(measured_speed <= 0)[0])
            raise ValueError(f"input u: the speed must stay > 0 m/s in a steering run, got "
                             f"{measured_speed[i]:.6g} m/s at t = {t[i]:.6g} s")
        initial = float(measured_speed[0])
    else:
        if not (isinstance(speed, (int, float)) and math.isfinite(speed) and speed > 0):
            raise ValueError(f"a steering run without a measured speed u needs its held speed "
                             f"> 0 [m/s] ([run] speed or --speed), got {speed!r}")
        initial = float(speed)
    table = SteerTable(time=t, steer=signals["delta_sw_deg"], speed=initial,
                       speed_column=measured_speed, source="measured run")
    return {"input": "steer-table", "steering": table}
