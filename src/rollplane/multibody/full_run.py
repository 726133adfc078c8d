"""Running the Exudyn full vehicle (FULLCAR.md) like :func:`rollplane.simulate` runs rollplane's.

:func:`simulate_full_vehicle` takes a :class:`~rollplane.vehicle.FullVehicle` and the options of
:func:`rollplane.simulate` for it (``wheel`` FL/FR/RL/RR/left/right/front/rear/all with the
wheelbase delay, the lateral step, the braking step ``a_x``) and returns a
:class:`~rollplane.results.SimulationResult` with every column of
:data:`rollplane.models.fullcar.OUTPUT_COLUMNS`, computed from Exudyn's node coordinates, velocities,
accelerations and the axles' force elements (docs/validation.md). Only the vehicle *data* and the
input definitions (Eq. 19, 20, FULLCAR.md 5) are shared with rollplane; the body, its axle frames,
the linkages and the statics are :mod:`rollplane.multibody.full_car`'s.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from ..inputs import RoadProfile, RoundedPulse, rounded_pulse
from .exudyn_model import _sub, import_exudyn, lateral_function, road_functions
from .full_car import (AXLES, CORNER_NAMES, Body, axle_corners, build_full_car,
                       longitudinal_function)
from .run import DEFAULT_STEP, integrate_nodes

NEWTON_ABSOLUTE_TOLERANCE = 1e-10   # [-] of Exudyn's Newton iteration (as the half-car's run)

CORNERS = ("FL", "FR", "RL", "RR")
# FULLCAR.md 5: the wheels a pulse "under" a wheel name reaches at t = 0 and, with the wheelbase
# delay, the rear wheels of the same tracks L / V later (a rear wheel's pulse: that wheel only)
_FIRST = {"FL": ("FL",), "FR": ("FR",), "RL": ("RL",), "RR": ("RR",), "left": ("FL",),
          "right": ("FR",), "front": ("FL", "FR"), "rear": ("RL", "RR"), "all": ("FL", "FR")}
_AT_ONCE = {"FL": ("FL",), "FR": ("FR",), "RL": ("RL",), "RR": ("RR",), "left": ("FL", "RL"),
            "right": ("FR", "RR"), "front": ("FL", "FR"), "rear": ("RL", "RR"), "all": CORNERS}
_TRACK_REAR = {"FL": "RL", "FR": "RR"}


def vehicle_parts(vehicle):
    """The :class:`~rollplane.multibody.full_car.Body` and per axle a half-car vehicle of a
    :class:`~rollplane.vehicle.FullVehicle` (data only; the roll centre is the file's override
    or, if none, found by :func:`rollplane.multibody.roll_centre` from the hard points).

    Returns
    -------
    (Body, dict)
        ``{"front": Vehicle, "rear": Vehicle}``.
    """
    from ..vehicle.fullcar import axle_half_car

    s = vehicle.sprung
    body = Body(mass=s.mass, roll_inertia=s.roll_inertia, pitch_inertia=s.pitch_inertia,
                cg=tuple(s.cg), a=s.a, b=s.b)
    axles = {}
    for name in AXLES:
        half = axle_half_car(vehicle, name)
        override = vehicle.axle(name).roll_centre_override
        axles[name] = dataclasses.replace(
            half, sprung=dataclasses.replace(half.sprung, roll_centre=override))
    return body, axles


def road_inputs(road, speed, wheelbase):
    """``{"FL": callable, ...}``: road elevation and rate ``t -> (z_0 [m], z_0_dot [m/s])`` per
    corner for a road input object (FULLCAR.md 5; missing corners: flat road)."""
    if road is None:
        return {}
    delay = wheelbase / speed
    if isinstance(road, RoundedPulse):
        if road.wheel not in _FIRST:
            raise ValueError(f"wheel {road.wheel!r} is not a wheel of a full vehicle (one of "
                             f"{', '.join(_FIRST)})")

        def pulse(start):
            return lambda t: rounded_pulse(t - start, road.amplitude, road.length, speed)
        if not road.wheelbase_delay:
            return {c: pulse(0.0) for c in _AT_ONCE[road.wheel]}
        first = _FIRST[road.wheel]
        out = {c: pulse(0.0) for c in first}
        out.update({_TRACK_REAR[c]: pulse(delay) for c in first if c in _TRACK_REAR})
        return out
    if isinstance(road, RoadProfile):
        left, right = road_functions(road, speed)

        def later(track):
            return lambda t: track(t - delay) if t > delay else (0.0, 0.0)
        return {"FL": left, "FR": right, "RL": later(left), "RR": later(right)}
    raise TypeError(f"road must be a RoundedPulse or RoadProfile, got {type(road).__name__}")


def run_full_car(vehicle, *, road=None, lateral=None, longitudinal=None, speed=3.0,
                 duration=3.0, output_rate=1000.0, step=DEFAULT_STEP):
    """Integrate the Exudyn full vehicle of ``vehicle`` (a FullVehicle with its dampers set)
    from its static equilibrium.

    Returns
    -------
    dict
        ``t`` [s]; ``"q"``, ``"qd"``, ``"qdd"``: arrays (n, 22) of the body node's
        ``(y_G, z_G, roll, pitch)`` and per axle (front, rear) the frame's and the two spindles'
        ``(x, y, angle)`` displacements, rates and accelerations (Exudyn's plane and signs);
        ``"car"``, the inputs, ``"seconds"`` (integration wall time), ``"status"``, ``"message"``.
    """
    exu = import_exudyn()
    body, axles = vehicle_parts(vehicle)
    corners = {name: axle_corners(axles[name], body.shares[name], body) for name in AXLES}
    roads = road_inputs(road, speed, body.a + body.b)
    a_x = None if longitudinal is None else longitudinal_function(longitudinal)
    car = build_full_car(body, axles, roads=roads, lateral=lateral, longitudinal=a_x,
                         corners=corners)
    nodes = [car.body_node] + [n for axle in AXLES
                               for n in (car.frames[axle], *car.axles[axle].spindle_nodes)]
    t, q, qd, qdd, seconds, ok, message = integrate_nodes(
        exu, car.mbs, nodes, duration=duration, output_rate=output_rate, step=step,
        absolute_tolerance=NEWTON_ABSOLUTE_TOLERANCE)
    return {"t": t, "q": q, "qd": qd, "qdd": qdd, "car": car, "corners": corners,
            "seconds": seconds, "status": "ok" if ok else "failed", "message": message,
            "lateral": lateral, "longitudinal": a_x}


def output_series(run):
    """Every signal of :data:`rollplane.models.fullcar.OUTPUT_COLUMNS` from an Exudyn full-vehicle run,
    with rollplane's names, units and signs (FULLCAR.md 1, 6; Exudyn's angles are minus
    rollplane's roll and spindle angles, its pitch coordinate is rollplane's ``theta_s``).

    Returns
    -------
    ndarray (n_samples, n_columns)
    """
    from ..models.fullcar import COLUMN_INDEX, N_OUTPUTS

    car = run["car"]
    t = run["t"]
    q, qd, qdd = run["q"], run["qd"], run["qdd"]
    series = np.zeros((t.size, N_OUTPUTS))

    def put(name, values):
        series[:, COLUMN_INDEX[name]] = values

    # the roll axis at the CG station (x = 0): z_s, as for the half-car's roll centre
    dx, dz = _sub(car.axis_point, car.body.cg)
    th, w, alpha = q[:, 2], qd[:, 2], qdd[:, 2]
    rx = np.cos(th) * dx - np.sin(th) * dz
    ry = np.sin(th) * dx + np.cos(th) * dz
    put("t", t)
    put("z_s", q[:, 1] + ry - dz)
    put("z_s_dot", qd[:, 1] + w * rx)
    put("z_s_ddot", qdd[:, 1] + alpha * rx - w * w * ry)
    put("theta_s", q[:, 3])
    put("theta_s_dot", qd[:, 3])
    put("theta_s_ddot", qdd[:, 3])
    put("phi_s", -th)
    put("phi_s_dot", -w)
    put("phi_s_ddot", -alpha)
    put("pitch_deg", np.degrees(q[:, 3]))
    put("pitch_rate_deg_s", np.degrees(qd[:, 3]))
    put("roll_deg", np.degrees(-th))
    put("roll_rate_deg_s", np.degrees(-w))
    put("z_G_ddot", qdd[:, 1])
    put("y_G_ddot", qdd[:, 0])
    a_y = lateral_function(run["lateral"])
    a_x = run["longitudinal"] or (lambda time_: 0.0)
    put("a_y", [a_y(float(x)) for x in t])
    put("a_x", [a_x(float(x)) for x in t])
    per_corner = ("dl_{}", "dl_dot_{}", "f_spring_{}", "f_damper_{}", "F_t{}", "contact_{}",
                  "z_0{}", "s_{}", "F_y{}", "d_t{}")
    axle_load = {}
    for a, axle in enumerate(AXLES):
        base = 4 + 9 * a     # the axle's frame, then its left and right spindle nodes
        put(f"z_{axle}", q[:, base + 1])
        for k, name in enumerate(CORNER_NAMES[axle]):
            b = base + 3 * (1 + k)
            put(f"z_u{name}", q[:, b + 1])
            put(f"z_u{name}_dot", qd[:, b + 1])
            put(f"z_u{name}_ddot", qdd[:, b + 1])
            put(f"y_u{name}", q[:, b])
            put(f"phi_{name}", -q[:, b + 2])
            put(f"camber_{name}_deg", np.degrees(q[:, b + 2] if k == 0 else -q[:, b + 2]))
        force = car.axles[axle].force
        block = slice(base, base + 9)
        for i in range(t.size):
            _, measures = force.evaluate(float(t[i]), q[i, block], qd[i, block])
            for name, side in zip(CORNER_NAMES[axle], "LR"):
                for key in per_corner:
                    series[i, COLUMN_INDEX[key.format(name)]] = measures[key.format(side)]
            series[i, COLUMN_INDEX[f"theta_T_{axle}"]] = measures["theta_T"]
        left, right = (series[:, COLUMN_INDEX[f"F_t{name}"]] for name in CORNER_NAMES[axle])
        total = left + right
        put(f"nlt_{axle}", np.divide(np.abs(right - left), total, out=np.ones_like(total),
                                     where=total > 0.0))
        axle_load[axle] = total
    static = {axle: sum(c.tire_load for c in run["corners"][axle]) for axle in AXLES}
    llt0 = (static["front"] - static["rear"]) / (static["front"] + static["rear"])
    total = axle_load["front"] + axle_load["rear"]
    share = np.divide(axle_load["front"] - axle_load["rear"], total, out=np.zeros_like(total),
                      where=total > 0.0)
    put("llt", share - llt0)
    return series


def simulate_full_vehicle(vehicle, *, input="bump", speed=3.0, amplitude=None, wheel=None,
                          x_d=None, a_max=None, sigma=None, a_x=None, wheelbase_delay=None,
                          damper=None, zeta_c=None, rho=None, duration=3.0, output_rate=1000.0,
                          step=None):
    """One run of a full vehicle as an Exudyn multibody system (:func:`simulate_multibody`
    calls this for a FullVehicle; the options are those of :func:`rollplane.simulate`).

    Returns
    -------
    SimulationResult
        Every column of :data:`rollplane.models.fullcar.OUTPUT_COLUMNS`.
    """
    from ..models import fullcar
    from ..results import SimulationResult
    from ..solve import resolve_damper, resolve_inputs

    if input == "road":
        raise ValueError("input='road' is not available in the multibody engine (use bump, "
                         "pothole, lateral, braking or none)")
    road, lateral, longitudinal = resolve_inputs(
        input, amplitude=amplitude, wheel=wheel, x_d=x_d, a_max=a_max, sigma=sigma, a_x=a_x,
        wheelbase_delay=wheelbase_delay)
    vehicle = resolve_damper(vehicle, damper, zeta_c, rho)
    run = run_full_car(vehicle, road=road, lateral=lateral, longitudinal=longitudinal,
                       speed=float(speed), duration=float(duration),
                       output_rate=float(output_rate), step=float(step))
    series = output_series(run)
    metadata = {"vehicle": vehicle.name, "engine": "exudyn", "preset": "multibody",
                "model": "full", "input": input, "speed_m_s": float(speed),
                "damper": fullcar.damper_names(vehicle), "duration_s": float(duration),
                "step_s": float(step), "output_rate_Hz": float(output_rate),
                "spring_preload_N": {name: c.preload for axle in AXLES for name, c in
                                     zip(CORNER_NAMES[axle], run["corners"][axle])},
                "tire_load_N": {name: c.tire_load for axle in AXLES for name, c in
                                zip(CORNER_NAMES[axle], run["corners"][axle])}}
    stats = {"seconds": run["seconds"],
             "steps": int(round(run["t"][-1] / step)) if run["t"].size else 0}
    return SimulationResult(series, run["status"], run["message"], metadata, stats,
                            output_columns=fullcar.OUTPUT_COLUMNS)
