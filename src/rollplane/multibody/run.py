"""Running the Exudyn half-car: integration, output signals, and :func:`simulate_multibody`.

The options of :func:`simulate_multibody` mean what they mean for :func:`rollplane.simulate`
(turned into input objects and dampers by the same resolvers, ``solve.resolve_inputs`` and
``solve.resolve_damper``); the result is a :class:`~rollplane.results.SimulationResult` with every
column of :data:`rollplane.models.halfcar.OUTPUT_COLUMNS`, computed from the Exudyn solution
(docs/validation.md).
"""
from __future__ import annotations

import math

import numpy as np

from .exudyn_model import (SIDES, _sub, build_half_car, console_output, corner_data,
                           import_exudyn, lateral_function, quiet_settings, static_preloads)

NEWTON_TOLERANCE = 1e-10   # relative Newton tolerance of Exudyn's implicit solver [-]
DEFAULT_STEP = 1e-4        # [s]; docs/validation.md: the step convergence study (second order;
                           # 1e-4 s agrees with the exact preset to ~6e-6 of each measure's range)


def run_half_car(vehicle, *, road=None, lateral=None, speed=3.0, duration=3.0,
                 output_rate=1000.0, step=DEFAULT_STEP, tire_damping=True):
    """Integrate the Exudyn half-car of ``vehicle`` from its static equilibrium.

    Parameters
    ----------
    vehicle : Vehicle
        With the dampers to use already on its corners.
    road, lateral : input objects, optional
        Road and lateral inputs (as for :func:`rollplane.simulate`).
    speed : float
        Forward speed [m/s].
    duration : float
        Simulated time [s].
    output_rate : float
        Output samples per second [Hz]; the step must divide the output period.
    step : float
        Fixed step of Exudyn's generalized-alpha integrator [s].
    tire_damping : bool
        Include the tire's vertical damping.

    Returns
    -------
    dict
        ``t`` [s] and the node coordinates, velocities and accelerations of the chassis and the
        spindles (``"q"``, ``"qd"``, ``"qdd"``: arrays (n, 9)), the corners used, the half-car and
        the wall time of the integration [s] (``"seconds"``); ``"status"``/``"message"``.
    """
    exu = import_exudyn()
    corners = static_preloads(vehicle, tuple(corner_data(vehicle, side, tire_damping=tire_damping)
                                             for side in SIDES))
    car = build_half_car(vehicle, corners, road=road, lateral=lateral, speed=speed)
    t, q, qd, qdd, seconds, ok, message = integrate_nodes(
        exu, car.mbs, (car.chassis_node, *car.axle.spindle_nodes), duration=duration,
        output_rate=output_rate, step=step, absolute_tolerance=1e-10)
    return {"t": t, "q": q, "qd": qd, "qdd": qdd,
            "corners": corners, "car": car, "seconds": seconds, "status": "ok" if ok else "failed",
            "message": message, "road": road, "lateral": lateral}


def integrate_nodes(exu, mbs, nodes, *, duration, output_rate, step, absolute_tolerance):
    """Integrate an assembled-to-be Exudyn system with generalized-alpha at a fixed ``step`` [s]
    and read the coordinates, rates and accelerations of ``nodes`` at ``output_rate`` [Hz].

    Shared by the half-car and the full vehicle. ``step`` must divide the output period.

    Returns
    -------
    tuple
        ``(t, q, qd, qdd, seconds, ok, message)``: the sample times [s], the nodes' coordinates,
        rates and accelerations side by side (arrays (n, ...)), the integration wall time [s],
        whether the run completed and what happened (a failure names the last complete sample).
    """
    import time

    from exudyn.itemInterface import SensorNode

    period = 1.0 / output_rate
    per_sample = period / step
    if abs(per_sample - round(per_sample)) > 1e-6 or round(per_sample) < 1:
        raise ValueError(f"step ({step:g} s) must divide the output period ({period:g} s)")
    n_samples = int(math.floor(duration * output_rate + 1e-9)) + 1
    end_time = (n_samples - 1) * period
    kinds = (exu.OutputVariableType.Coordinates, exu.OutputVariableType.Coordinates_t,
             exu.OutputVariableType.Coordinates_tt)
    sensors = [[mbs.AddSensor(SensorNode(nodeNumber=node, storeInternal=True, writeToFile=False,
                                         outputVariableType=kind)) for node in nodes]
               for kind in kinds]
    mbs.Assemble()
    settings = exu.SimulationSettings()
    integration = settings.timeIntegration
    # at least one step (a run shorter than one output period keeps only its first sample)
    integration.numberOfSteps = max(1, int(round(end_time / step)))
    integration.endTime = max(end_time, step)
    integration.verboseMode = 0
    integration.adaptiveStep = False
    integration.newton.useModifiedNewton = True
    integration.newton.relativeTolerance = NEWTON_TOLERANCE
    integration.newton.absoluteTolerance = absolute_tolerance
    integration.generalizedAlpha.spectralRadius = 0.9
    quiet_settings(settings, sensor_period=period)
    started = time.perf_counter()
    # Exudyn prints its progress and a note on the user functions' memory allocations
    console_output(exu, False)
    try:
        ok = mbs.SolveDynamic(settings, solverType=exu.DynamicSolverType.GeneralizedAlpha)
        message = "ok" if ok else "Exudyn's solver did not complete"
    except Exception as exc:   # Exudyn raises a plain RuntimeError/ValueError from C++
        text = str(exc).strip().splitlines()
        ok, message = False, f"Exudyn's solver stopped: {text[0] if text else type(exc).__name__}"
    finally:
        console_output(exu, True)
    seconds = time.perf_counter() - started
    data = [[np.asarray(mbs.GetSensorStoredData(s)) for s in row] for row in sensors]
    if any(block.ndim != 2 or block.shape[0] == 0 for row in data for block in row):
        width = sum(1 for _ in nodes)
        empty = np.zeros((0, width))
        return (np.zeros(0), empty, empty, empty, seconds, False,
                f"the run stopped at the start: {message}")
    n = min(min(block.shape[0] for row in data for block in row), n_samples)
    t = data[0][0][:n, 0]
    arrays = [np.hstack([block[:n, 1:] for block in row]) for row in data]
    finite = np.all(np.isfinite(np.hstack(arrays)), axis=1)
    if not np.all(finite):
        n = int(np.argmin(finite))
        ok = False
        message = f"the state became non-finite at t = {t[n]:.6f} s (the run diverged)"
    elif n < n_samples and ok:
        ok = False
        message = f"Exudyn stopped at t = {t[-1] if n else 0.0:.6f} s"
    if not ok and "t =" not in message:
        message = (f"run failed after t = {t[n - 1] if n else 0.0:.6f} s (the last complete "
                   f"sample): {message}")
    return t[:n], arrays[0][:n], arrays[1][:n], arrays[2][:n], seconds, ok, message


def output_series(run):
    """Every signal of :data:`rollplane.models.halfcar.OUTPUT_COLUMNS` from an Exudyn run.

    Computed from the node coordinates, velocities and accelerations (Exudyn's) and the force
    elements (:class:`~rollplane.multibody.exudyn_model.AxleForce`) at each sample, with
    rollplane's names, units and signs (MODEL.md 2; Exudyn's angles are minus rollplane's).

    Returns
    -------
    ndarray (n_samples, n_columns)
    """
    from ..models.halfcar import COLUMN_INDEX, N_OUTPUTS

    car = run["car"]
    t = run["t"]
    q, qd, qdd = run["q"], run["qd"], run["qdd"]
    series = np.zeros((t.size, N_OUTPUTS))

    def put(name, values):
        series[:, COLUMN_INDEX[name]] = values

    a_y = lateral_function(run["lateral"])
    cg = car.chassis_ref
    r0 = _sub(car.roll_centre, cg)
    th, w, alpha = q[:, 2], qd[:, 2], qdd[:, 2]
    rx = np.cos(th) * r0[0] - np.sin(th) * r0[1]
    ry = np.sin(th) * r0[0] + np.cos(th) * r0[1]
    put("t", t)
    put("z_s", cg[1] + q[:, 1] + ry - car.roll_centre[1])
    put("z_s_dot", qd[:, 1] + w * rx)
    put("z_s_ddot", qdd[:, 1] + alpha * rx - w * w * ry)
    put("phi_s", -th)
    put("phi_s_dot", -w)
    put("phi_s_ddot", -alpha)
    put("roll_deg", np.degrees(-th))
    put("roll_rate_deg_s", np.degrees(-w))
    put("z_G_ddot", qdd[:, 1])
    put("y_G_ddot", qdd[:, 0])
    for k, suffix in enumerate(("L", "R")):
        b = 3 * (1 + k)
        put(f"z_u{suffix}", q[:, b + 1])
        put(f"z_u{suffix}_dot", qd[:, b + 1])
        put(f"z_u{suffix}_ddot", qdd[:, b + 1])
        put(f"y_u{suffix}", q[:, b])
        put(f"phi_{suffix}", -q[:, b + 2])
        put(f"camber_{suffix}_deg", np.degrees(q[:, b + 2] if k == 0 else -q[:, b + 2]))
    names = ("dl_L", "dl_R", "dl_dot_L", "dl_dot_R", "f_spring_L", "f_spring_R", "f_damper_L",
             "f_damper_R", "theta_T", "F_tL", "F_tR", "contact_L", "contact_R", "z_0L", "z_0R",
             "s_L", "s_R", "F_yL", "F_yR", "d_tL", "d_tR")
    for i in range(t.size):
        _, measures = car.axle.force.evaluate(float(t[i]), q[i], qd[i])
        for name in names:
            series[i, COLUMN_INDEX[name]] = measures[name]
        series[i, COLUMN_INDEX["a_y"]] = a_y(float(t[i]))
    total = series[:, COLUMN_INDEX["F_tL"]] + series[:, COLUMN_INDEX["F_tR"]]
    difference = np.abs(series[:, COLUMN_INDEX["F_tR"]] - series[:, COLUMN_INDEX["F_tL"]])
    put("nlt", np.divide(difference, total, out=np.ones_like(total), where=total > 0.0))
    return series


def simulate_multibody(vehicle=None, *, input="bump", speed=3.0, amplitude=None, wheel=None,
                       x_d=None, a_max=None, sigma=None, a_x=None, wheelbase_delay=None,
                       damper=None, zeta_c=None, rho=None, duration=3.0, output_rate=1000.0,
                       step=None):
    """Simulate one run of the vehicle as an Exudyn multibody system (the independent reference).

    The options are those of :func:`rollplane.simulate` (same names, defaults and meaning).

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in half-car. A full vehicle runs the multibody full vehicle
        (:mod:`rollplane.multibody.full_car`, :func:`~rollplane.multibody.full_run.
        simulate_full_vehicle`) and returns the columns of :data:`rollplane.models.fullcar.
        OUTPUT_COLUMNS`.
    input : {"bump", "pothole", "lateral", "braking", "none"}
        ``bump``/``pothole``: the rounded pulse of Eq. 19 (``amplitude`` [m], default 0.05;
        ``x_d`` [m], default 0.4; ``wheel`` right/left/both, default right; a full vehicle:
        FL/FR/RL/RR/left/right/front/rear/all with ``wheelbase_delay``, default True);
        ``lateral``: the rounded step of Eq. 20 (``a_max`` [m/s^2], default 6; ``sigma`` [1/s],
        default 10); ``braking`` (full vehicle): the rounded step of ``a_x`` [m/s^2] (default
        -6); ``none``: stays at rest.
    speed : float
        Forward speed [m/s].
    damper : str or Damper, optional
        A damper name of the vehicle, a Damper, or ``"bilinear"``/``"linear"`` with ``zeta_c`` [-]
        and ``rho`` [-].
    duration : float
        Simulated time [s].
    output_rate : float
        Output samples per second [Hz].
    step : float, optional
        Fixed integration step [s] (default :data:`DEFAULT_STEP`); it must divide the output
        period.

    Returns
    -------
    SimulationResult
        Every column of the vehicle model's ``OUTPUT_COLUMNS``; ``stats`` has the wall time of
        the integration (``seconds``) and the number of steps; ``status`` ``"failed"`` with the
        time and cause in ``message`` if Exudyn could not complete the run (the signals then stop
        at the last valid sample).
    """
    from ..results import SimulationResult
    from ..solve import resolve_damper, resolve_inputs
    from ..vehicle import FullVehicle, Vehicle, load_vehicle

    if vehicle is None:
        vehicle = load_vehicle()
    elif not isinstance(vehicle, (Vehicle, FullVehicle)):
        raise TypeError("vehicle must be a Vehicle or FullVehicle (see load_vehicle), "
                        f"got {type(vehicle).__name__}")
    if input == "road":
        raise ValueError("input='road' is not available in the multibody engine (use bump, "
                         "pothole, lateral or none)")
    for name, value in (("duration", duration), ("speed", speed), ("output_rate", output_rate)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    step = DEFAULT_STEP if step is None else step
    if not (isinstance(step, (int, float)) and math.isfinite(step) and step > 0):
        raise ValueError(f"step must be a finite number of seconds > 0, got {step!r}")
    if isinstance(vehicle, FullVehicle):
        from .full_run import simulate_full_vehicle

        return simulate_full_vehicle(
            vehicle, input=input, speed=speed, amplitude=amplitude, wheel=wheel, x_d=x_d,
            a_max=a_max, sigma=sigma, a_x=a_x, wheelbase_delay=wheelbase_delay, damper=damper,
            zeta_c=zeta_c, rho=rho, duration=duration, output_rate=output_rate, step=step)
    for name, value in (("a_x", a_x), ("wheelbase_delay", wheelbase_delay)):
        if value is not None:
            raise ValueError(f"{name} applies to a full vehicle only")
    if input == "braking":
        raise ValueError("input='braking' applies to a full vehicle only")
    if wheel is not None and wheel not in ("left", "right", "both"):
        raise ValueError(f"wheel must be left, right or both for a half-car, got {wheel!r}")
    road, lateral, _ = resolve_inputs(input, amplitude=amplitude, wheel=wheel, x_d=x_d,
                                      a_max=a_max, sigma=sigma)
    vehicle = resolve_damper(vehicle, damper, zeta_c, rho)
    run = run_half_car(vehicle, road=road, lateral=lateral, speed=float(speed),
                       duration=float(duration), output_rate=float(output_rate), step=float(step))
    series = output_series(run)
    metadata = {"vehicle": vehicle.name, "engine": "exudyn", "preset": "multibody",
                "input": input, "speed_m_s": float(speed), "damper": vehicle.damper,
                "duration_s": float(duration), "step_s": float(step),
                "output_rate_Hz": float(output_rate),
                "spring_preload_N": [c.preload for c in run["corners"]],
                "tire_load_N": [c.tire_load for c in run["corners"]]}
    stats = {"seconds": run["seconds"], "steps": int(round(run["t"][-1] / step)) if run["t"].size
             else 0}
    return SimulationResult(series, run["status"], run["message"], metadata, stats)
