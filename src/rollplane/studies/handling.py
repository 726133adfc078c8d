"""The standard handling and rollover tests on the full vehicle: ``rollplane handling``.

HANDLING.md 5, for two damper pairs side by side (each pair on all four struts): every test run
through :func:`rollplane.simulate` (``input="ramp-steer"``, ``"step-steer"``, ...), every metric
computed by the pure functions of :mod:`rollplane.measures.handling` from the run's columns
(HANDLING.md 4). This module computes data only: a :class:`HandlingStudy` with the runs, the
``metrics`` dict (the content of ``handling.json``), the figures' tables and the settings; the
figures are :mod:`rollplane.plots.handling`'s, the folder is written by
:mod:`rollplane.writers.handling`.

The runs (speeds in m/s; 80 km/h = 22.2 m/s):

- ``ramp_steer``: two ramps at 80 km/h, held: FMVSS 126 S7.6's slowly increasing steer at
  13.5 deg/s gives ``A``, the steering-wheel angle at 0.3 g, that scales the sine with dwell, the
  fishhook and the step (``A`` of the FIRST damper pair, so that both pairs see the same
  steering); a quasi-steady ramp at 2 deg/s gives ISO 4138's gradients (constant speed, slowly
  increasing steer), the maximum a_y and the quasi-static first wheel lift (at 13.5 deg/s the
  response of a soft-rolling car lags the steer by a transient that biases the slopes);
- ``step_steer`` (ISO 7401 clause 10): 80 km/h, to the angle of 4 m/s^2 steady (read off the
  quasi-steady ramp of the first damper pair: ``A`` lags, and scaled linearly it overshoots the
  level) at 400 deg/s;
- ``frequency_response`` (ISO 7401 clause 12): a swept sine 0.1-3 Hz at 80 km/h, amplitude half the
  step's (the linear range);
- ``sine_with_dwell`` (FMVSS 126 S5.2): coasting from 80 km/h, 0.7 Hz, 500 ms dwell, amplitudes
  :data:`SWD_SCALES` x ``A`` (multiples of 0.5 A from 1.5 A, as S7.9 steps them, fewer of them),
  each capped at 300 deg;
- ``fishhook`` (NHTSA roll-rate-feedback fishhook): 6.5 A at 720 deg/s, coasting from 35, 40, 45,
  50 mph;
- ``lane_change`` (ISO 3888-2): the model's driver on the driving line through the course at
  :data:`LANE_SPEEDS_KMH`;
- ``rollover``: SSF ``T / 2h`` from the vehicle data, the tilt table (``input="tilt-table"``), the
  ramp steer's ``a_y`` at the first wheel lift.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np
import pandas as pd

from ..measures import handling as hm

KMH = 1.0 / 3.6                    # [m/s per km/h]
MPH = 0.44704                      # [m/s per mph]
TEST_SPEED = 80.0 * KMH            # [m/s] ISO 4138/7401, FMVSS 126
RAMP_RATE_DEG_S = 13.5             # [deg/s] FMVSS 126 S7.6 (A), HANDLING.md 3
RAMP_DURATION_S = 12.0             # [s]: 162 deg of steering wheel, beyond the linear range
# ISO 4138's gradients need a quasi-steady ramp: on a soft-rolling car 13.5 deg/s is not (its
# slopes come out biased by the transient, K about 2.5x on the default vehicle), 2 deg/s is
SLOW_RAMP_RATE_DEG_S = 2.0         # [deg/s]
SLOW_RAMP_DURATION_S = 45.0        # [s]: 89 deg, past the limit of a road-going tire
STEP_RATE_DEG_S = 400.0            # [deg/s] ISO 7401, HANDLING.md 3
STEP_TARGET_M_S2 = 4.0             # [m/s^2] ISO 7401: the steady lateral acceleration of the step
STEP_DURATION_S = 5.0
STEADY_WINDOW_S = 1.0              # [s] the step's steady values: means over the last second
SWEEP_DURATION_S = 20.0            # [s] the chirp 0.1-3 Hz
SWEEP_SEGMENT_S = 10.0             # [s] Welch segments: 0.1 Hz resolution
SWD_SCALES = (1.5, 3.0, 4.5, 5.0, 6.0, 6.5)   # x A
SWD_CAP_DEG = 300.0                # [deg] FMVSS 126 S7.9: no amplitude above 300 deg
SWD_DURATION_S = 5.0
FISHHOOK_SCALE = 6.5               # x A
FISHHOOK_RATE_DEG_S = 720.0
FISHHOOK_SPEEDS_MPH = (35.0, 40.0, 45.0, 50.0)
FISHHOOK_DURATION_S = 6.0
# from a speed every car drives cleanly up past the limit of the default one (clean to 55 km/h,
# at its limit at 60: docs/handling.md, "Where the default car fails"), in 5 km/h steps
LANE_SPEEDS_KMH = (40.0, 45.0, 50.0, 55.0, 60.0, 70.0, 80.0)
TILT_RATE_DEG_S = 2.5              # [deg/s]: slow against the 1-2 Hz body modes
TILT_DURATION_S = 24.0             # [s]: up to 60 deg
DEFAULT_DAMPERS = ("linear", "bilinear_0.1_5")
TESTS = ("ramp_steer", "step_steer", "frequency_response", "sine_with_dwell", "fishhook",
         "lane_change", "rollover")
CORNERS = ("FL", "FR", "RL", "RR")


@dataclass(frozen=True)
class HandlingStudy:
    """Everything :func:`handling_study` computed.

    Attributes
    ----------
    vehicle : FullVehicle
    dampers : mapping name -> label
        The damper pairs compared, in order.
    runs : mapping (test, damper, case) -> SimulationResult
        Every run; ``case`` is ``None`` for a single run, the amplitude scale (sine with dwell) or
        the speed [m/s] (fishhook, lane change).
    metrics : dict
        ``handling.json``: one block per test of :data:`TESTS`; a per-damper metric is a mapping
        ``{damper: value}``, a vehicle property (``rollover.ssf``) a number.
    tables : mapping name -> DataFrame
        The data of every figure.
    settings : dict
        Speeds, amplitudes, durations.
    """

    vehicle: object
    dampers: MappingProxyType
    runs: MappingProxyType
    metrics: dict
    tables: MappingProxyType
    settings: dict = field(default_factory=dict)

    def to_pandas(self):
        """The metrics as a tidy DataFrame: ``test, metric, damper, value`` (one row per number;
        ``damper`` empty for a vehicle property), units in ``attrs["units"]``."""
        rows = []
        for test in TESTS:
            for key, value in self.metrics[test].items():
                if key in ("runs", "notes"):
                    continue
                if isinstance(value, dict):
                    rows += [{"test": test, "metric": key, "damper": d, "value": v}
                             for d, v in value.items()]
                else:
                    rows.append({"test": test, "metric": key, "damper": "", "value": value})
        frame = pd.DataFrame(rows)
        frame.attrs["units"] = {r["metric"]: unit_of(r["metric"]) for r in rows}
        return frame

    def write(self, out):
        """Write the folder of ``rollplane handling`` into ``out``
        (:func:`rollplane.writers.write_handling`)."""
        from ..results import write_result

        return write_result(self, out)

    def metrics_of(self, damper):
        """The flat metrics of one damper pair: ``"test.metric" -> value`` (vehicle properties
        included), e.g. ``"step_steer.yaw_rate_response_time_s"``."""
        flat = {}
        for test in TESTS:
            for key, value in self.metrics[test].items():
                if key in ("runs", "notes"):
                    continue
                flat[f"{test}.{key}"] = value[damper] if isinstance(value, dict) else value
        return flat


def unit_of(metric):
    """The unit of a metric from its name's suffix."""
    for suffix, unit in (("_deg_per_g", "deg/g"), ("_deg_s_per_deg", "(deg/s)/deg"),
                         ("_deg_per_deg", "deg/deg"),
                         ("_m_s2_per_deg", "(m/s^2)/deg"), ("_pct", "%"), ("_deg_s", "deg/s"),
                         ("_m_s2", "m/s^2"), ("_m_s", "m/s"), ("_deg", "deg"), ("_Hz", "Hz"),
                         ("_N", "N"), ("_m", "m"), ("_s", "s")):
        if metric.endswith(suffix):
            return unit
    return "-"


# --- running ---------------------------------------------------------------------------------

def handling_study(vehicle=None, *, dampers=DEFAULT_DAMPERS, tests=TESTS, vehicle_width=None,
                   runner=None, progress=False, **solver):
    """Run the handling and rollover tests of HANDLING.md 5 for two damper pairs.

    Parameters
    ----------
    vehicle : FullVehicle or str or Path, optional
        A full vehicle with ``tire_forces`` and ``[steering]`` (or its file); default the
        built-in full vehicle.
    dampers : sequence of str or dict
        The damper pairs compared (one on all four struts each): names of the vehicle's dampers,
        or dicts of :func:`rollplane.simulate`'s damper options (``{"damper": "bilinear",
        "zeta_c": 0.3, "rho": 1.5}``); default ``linear`` and ``bilinear_0.1_5``.
    tests : sequence of str
        The tests to run, of :data:`TESTS` (default all); the ramp steer always runs (its
        ``A`` scales the others). A test left out has an empty block in ``metrics``.
    vehicle_width : float, optional
        The width [m] the ISO 3888-2 course is built from and the outline judged against its
        cone lines; default the vehicle file's overall ``width``.
    runner : callable, optional
        ``runner(vehicle, **case) -> SimulationResult``; default :func:`rollplane.simulate`.
    progress : bool
        Show a progress bar.
    **solver
        ``output_rate``, ``rtol``, ``atol``, ``max_step`` passed to every run.

    Returns
    -------
    HandlingStudy

    Raises
    ------
    ValueError
        For a bad option (the message names it), or a vehicle without tire forces or steering.
    """
    from tqdm.auto import tqdm

    vehicle = _full_vehicle(vehicle)
    cases = _damper_cases(vehicle, dampers)
    width = getattr(vehicle, "width", None) if vehicle_width is None else hm._real(
        "vehicle_width", vehicle_width, 0.0, strict=True)
    if width is None and "lane_change" in _selected(tests):
        raise ValueError("width: the vehicle has no overall width (the file's top-level width), "
                         "needed for the ISO 3888-2 course; give vehicle_width=")
    if runner is None:
        from ..solve import simulate as runner
    bad = set(solver) - {"output_rate", "rtol", "atol", "max_step"}
    if bad:
        raise ValueError(f"unknown option(s) {', '.join(sorted(bad))}")
    runs = {}
    selected = _selected(tests)
    bar = tqdm(total=len(TESTS), desc="handling", unit="test", disable=not progress)

    def run(test, damper, case=None, **options):
        result = runner(vehicle, **cases[damper], **solver, **options)
        runs[(test, damper, case)] = result
        return result

    metrics = {test: {} for test in TESTS}
    names = list(cases)
    # the ramp steers first: the FMVSS 126 one's A scales the other tests (the first pair's A
    # for both); the slow one gives ISO 4138's gradients and the quasi-static first lift
    sis = {d: run("ramp_steer_sis", d, input="ramp-steer", steer_rate=RAMP_RATE_DEG_S,
                  speed=TEST_SPEED, duration=RAMP_DURATION_S) for d in names}
    ramps = {d: run("ramp_steer", d, input="ramp-steer", steer_rate=SLOW_RAMP_RATE_DEG_S,
                    speed=TEST_SPEED, duration=SLOW_RAMP_DURATION_S) for d in names}
    bar.update(1)
    ramp_metrics = {d: {**ramp_steer_metrics(ramps[d], vehicle, TEST_SPEED),
                        "steer_at_0_3g_deg": _try(lambda d=d: hm.steer_at_lateral_acceleration(
                            _column(sis[d], "a_y"), _column(sis[d], "delta_sw_deg"))),
                        "steer_at_0_3g_slow_ramp_deg": ramp_steer_metrics(
                            ramps[d], vehicle, TEST_SPEED)["steer_at_0_3g_deg"]}
                    for d in names}
    a_deg = ramp_metrics[names[0]]["steer_at_0_3g_deg"]
    if a_deg is None or not math.isfinite(a_deg) or a_deg == 0.0:
        raise ValueError("ramp steer: the run did not reach 0.3 g, so A (the steering-wheel angle "
                         "at 0.3 g) is not defined")
    a_deg = abs(a_deg)
    step_deg = hm.steer_at_first_crossing(_column(ramps[names[0]], "a_y"),
                                          _column(ramps[names[0]], "delta_sw_deg"),
                                          STEP_TARGET_M_S2)
    if step_deg is None:
        raise ValueError(f"ramp steer: the run did not reach {STEP_TARGET_M_S2:g} m/s^2, so the "
                         "step steer's angle (ISO 7401: that of the steady level) is not defined")
    settings = {"A_deg": a_deg, "A_from": names[0], "test_speed_m_s": TEST_SPEED,
                "ramp": {"steer_rate_deg_s": SLOW_RAMP_RATE_DEG_S,
                         "duration_s": SLOW_RAMP_DURATION_S},
                "ramp_sis": {"steer_rate_deg_s": RAMP_RATE_DEG_S, "duration_s": RAMP_DURATION_S},
                "step": {"steer_deg": step_deg, "steer_rate_deg_s": STEP_RATE_DEG_S,
                         "duration_s": STEP_DURATION_S, "steady_window_s": STEADY_WINDOW_S},
                "sweep": {"steer_deg": 0.5 * step_deg, "duration_s": SWEEP_DURATION_S,
                          "segment_s": SWEEP_SEGMENT_S},
                "sine_with_dwell": {"scales": list(SWD_SCALES), "cap_deg": SWD_CAP_DEG,
                                    "duration_s": SWD_DURATION_S},
                "fishhook": {"steer_deg": FISHHOOK_SCALE * a_deg,
                             "steer_rate_deg_s": FISHHOOK_RATE_DEG_S,
                             "speeds_m_s": [v * MPH for v in FISHHOOK_SPEEDS_MPH],
                             "duration_s": FISHHOOK_DURATION_S},
                "lane_change": {"speeds_m_s": [v * KMH for v in LANE_SPEEDS_KMH],
                                "vehicle_width_m": width},
                "tilt_table": {"tilt_rate_deg_s": TILT_RATE_DEG_S,
                               "duration_s": TILT_DURATION_S}, **solver}
    for key in ramp_metrics[names[0]]:
        metrics["ramp_steer"][key] = {d: ramp_metrics[d][key] for d in names}

    curves = {}

    def step_steer():
        steps = {d: run("step_steer", d, input="step-steer", steer=step_deg,
                        steer_rate=STEP_RATE_DEG_S, speed=TEST_SPEED, duration=STEP_DURATION_S)
                 for d in names}
        _merge(metrics["step_steer"], {d: step_steer_metrics(steps[d]) for d in names})

    def frequency_response():
        sweeps = {d: run("frequency_response", d, input="sweep-steer", steer=0.5 * step_deg,
                         speed=TEST_SPEED, duration=SWEEP_DURATION_S) for d in names}
        curves.update({d: frequency_curves(sweeps[d]) for d in names})
        _merge(metrics["frequency_response"],
               {d: {**frequency_metrics(curves[d]), "status": sweeps[d].status} for d in names})

    def sine_with_dwell():
        series = {d: [] for d in names}
        for d in names:
            for scale in SWD_SCALES:
                amplitude = min(scale * a_deg, SWD_CAP_DEG)
                result = run("sine_with_dwell", d, scale, input="sine-dwell", steer=amplitude,
                             speed=TEST_SPEED, duration=SWD_DURATION_S)
                series[d].append((scale, amplitude, result))
        _merge(metrics["sine_with_dwell"], {d: sine_with_dwell_series(series[d])
                                            for d in names})

    def fishhook():
        hooks = {d: [(v, run_fishhook(run, d, v, a_deg)) for v in settings["fishhook"]
                      ["speeds_m_s"]] for d in names}
        _merge(metrics["fishhook"], {d: fishhook_series(hooks[d]) for d in names})

    def lane_change():
        from ..steering import LaneChange

        course = {v: LaneChange(width=width, speed=v)
                  for v in settings["lane_change"]["speeds_m_s"]}
        # through the course and 10 m beyond, from the driver's run-in
        lanes = {d: [(v, run("lane_change", d, v, input="lane-change", steering=course[v],
                             duration=(c.length - c.initial_x + 10.0) / v))
                     for v, c in course.items()] for d in names}
        outline = {"length_front": vehicle.front.x, "length_rear": -vehicle.rear.x,
                   "half_width": 0.5 * width}
        the_lanes = next(iter(course.values())).lanes()
        settings["lane_change"].update(lanes=[list(lane) for lane in the_lanes],
                                       outline=outline)
        _merge(metrics["lane_change"], {d: lane_change_series(lanes[d], the_lanes, outline)
                                        for d in names})

    def rollover():
        # quasi-static: the dampers do not matter, one run (the first pair's)
        tilt = run("rollover", names[0], "tilt", input="tilt-table",
                   tilt_rate=TILT_RATE_DEG_S, duration=TILT_DURATION_S)
        metrics["rollover"] = rollover_metrics(vehicle, tilt, ramps)

    for name, body in (("step_steer", step_steer), ("frequency_response", frequency_response),
                       ("sine_with_dwell", sine_with_dwell), ("fishhook", fishhook),
                       ("lane_change", lane_change), ("rollover", rollover)):
        if name in selected:
            body()
        bar.update(1)
    bar.close()
    labels = {d: _label(vehicle, d, cases[d]) for d in names}
    from .handling_tables import figure_tables

    tables = figure_tables(runs, names, curves, metrics)
    return HandlingStudy(vehicle, MappingProxyType(labels), MappingProxyType(runs), metrics,
                         MappingProxyType(tables), settings)


def _selected(tests):
    names = (tests,) if isinstance(tests, str) else tuple(tests)
    unknown = [name for name in names if name not in TESTS]
    if unknown:
        raise ValueError(f"tests: unknown test(s) {', '.join(map(repr, unknown))} (the tests: "
                         f"{', '.join(TESTS)})")
    return set(names) | {"ramp_steer"}


def _merge(block, per_damper):
    """``{damper: {key: value}}`` into ``block[key][damper]`` (runs kept under ``runs``)."""
    for d, values in per_damper.items():
        for key, value in values.items():
            block.setdefault(key, {})[d] = value


def _full_vehicle(vehicle):
    from ..vehicle import FullVehicle, load_vehicle

    if vehicle is None:
        vehicle = load_vehicle(model="full")
    elif isinstance(vehicle, (str, os.PathLike)):
        vehicle = load_vehicle(vehicle)
    if not isinstance(vehicle, FullVehicle):
        raise ValueError("vehicle: the handling tests need a full vehicle (model = \"full\"), "
                         f"got a {type(vehicle).__name__}")
    return vehicle


def _damper_cases(vehicle, dampers):
    """Damper name -> the damper options of :func:`rollplane.simulate`."""
    specs = (dampers,) if isinstance(dampers, (str, dict)) else tuple(dampers)
    if len(specs) < 1:
        raise ValueError("dampers: give at least one damper pair")
    available = {n for n in vehicle.front.dampers if n in vehicle.rear.dampers}
    cases = {}
    for spec in specs:
        if isinstance(spec, str):
            if spec not in available:
                raise ValueError(f"dampers: the vehicle has no damper {spec!r} on both axles "
                                 f"(it has: {', '.join(sorted(available))})")
            name, case = spec, {"damper": spec}
        elif isinstance(spec, dict) and "damper" in spec:
            bad = set(spec) - {"damper", "zeta_c", "rho"}
            if bad:
                raise ValueError(f"dampers: unknown damper option(s) {', '.join(sorted(bad))}")
            case = dict(spec)
            name = ("{damper} {zeta_c:g}/{rho:g}".format(**case) if "zeta_c" in case
                    and "rho" in case else case["damper"])
        else:
            raise ValueError(f"dampers: each entry is a damper name or a dict with 'damper', "
                             f"got {spec!r}")
        if name in cases:
            raise ValueError(f"dampers: {name!r} is given twice")
        cases[name] = case
    return cases


def _label(vehicle, name, case):
    from ..labels import damper_label

    if case["damper"] == name and name in vehicle.front.dampers:
        return damper_label(name, vehicle.front.dampers[name])
    return name


# --- the metrics of each test ----------------------------------------------------------------

def _failed(result):
    return None if result.ok else result.message


def _column(result, name):
    return np.asarray(result[name], dtype=float)


def ramp_steer_metrics(result, vehicle, speed):
    """ISO 4138 metrics of a ramp steer (:mod:`rollplane.measures.handling`): understeer, roll
    and sideslip gradients [deg/g] over |a_y| in 0.1-0.4 g, ``A`` (the steering-wheel angle at
    0.3 g) [deg] and the maximum a_y [m/s^2] (its a_y at the first wheel lift is under
    ``rollover``)."""
    a_y = _column(result, "a_y")
    steer = _column(result, "delta_sw_deg")
    ratio = vehicle.steering.ratio
    return {
        "understeer_gradient_deg_per_g": _try(lambda: hm.understeer_gradient(
            a_y, steer, ratio=ratio, wheelbase=vehicle.wheelbase, speed=speed)),
        "roll_gradient_deg_per_g": _try(lambda: hm.gradient(a_y, _column(result, "roll_deg"))),
        "sideslip_gradient_deg_per_g": _try(lambda: hm.gradient(a_y,
                                                               _column(result, "beta_deg"))),
        "steer_at_0_3g_deg": _try(lambda: hm.steer_at_lateral_acceleration(a_y, steer)),
        "max_lateral_acceleration_m_s2": hm.max_lateral_acceleration(a_y),
        "status": result.status,
    }


def _try(compute):
    """The metric, or None where the run does not hold the range it needs."""
    try:
        return compute()
    except ValueError:
        return None


def step_steer_metrics(result):
    """ISO 7401 clause 10 metrics of a step steer: yaw-rate, a_y and roll response times [s] (90 %
    of steady from the 50 % steer point), the yaw rate's peak response time [s], overshoots [%],
    steady gains."""
    t = result.time
    steer = _column(result, "delta_sw_deg")
    out = {}
    for key, column in (("yaw_rate", "r_deg_s"), ("lateral_acceleration", "a_y"),
                        ("roll", "roll_deg")):
        m = _try(lambda column=column: hm.step_response(t, steer, _column(result, column),
                                                        steady_window=STEADY_WINDOW_S))
        m = m or {}
        out[f"{key}_response_time_s"] = m.get("response_time_s")
        out[f"{key}_peak_response_time_s"] = m.get("peak_response_time_s")
        out[f"{key}_overshoot_pct"] = m.get("overshoot_pct")
        out[f"{key}_steady"] = m.get("steady")
        out[f"{key}_gain"] = m.get("gain")
    rename = {"yaw_rate_gain": "yaw_rate_gain_deg_s_per_deg",
              "lateral_acceleration_gain": "lateral_acceleration_gain_m_s2_per_deg",
              "roll_gain": "roll_gain_deg_per_deg", "yaw_rate_steady": "yaw_rate_steady_deg_s",
              "lateral_acceleration_steady": "lateral_acceleration_steady_m_s2",
              "roll_steady": "roll_steady_deg"}
    out = {rename.get(k, k): v for k, v in out.items()}
    a = out["lateral_acceleration_steady_m_s2"]
    out["roll_per_lateral_acceleration_deg_per_g"] = (
        None if not a or out["roll_steady_deg"] is None else out["roll_steady_deg"] / (a / hm.G))
    out["status"] = result.status
    return out


def frequency_curves(result):
    """Yaw-rate and roll responses to the steer of a swept-sine run: DataFrame ``frequency_Hz,
    yaw_rate_gain [(deg/s)/deg], yaw_rate_phase_deg, roll_gain [deg/deg], roll_phase_deg,
    coherence_yaw, coherence_roll`` over 0.1-3 Hz; the roll is the roll out of the turn
    (``-roll_deg``: positive for a right steer), so its gain is positive and its phase a lag
    from 0."""
    t = result.time
    steer = _column(result, "delta_sw_deg")
    try:
        yaw = hm.frequency_response(t, steer, _column(result, "r_deg_s"),
                                    segment_s=SWEEP_SEGMENT_S)
        # roll out of the turn (-roll_deg, HANDLING.md 1): its phase starts near 0, not 180
        roll = hm.frequency_response(t, steer, -_column(result, "roll_deg"),
                                     segment_s=SWEEP_SEGMENT_S)
    except ValueError:        # a run that ended within its first samples
        empty = np.zeros(0)
        yaw = roll = {"frequency_Hz": empty, "gain": empty, "phase_deg": empty,
                      "coherence": empty}
    f = yaw["frequency_Hz"]
    keep = (f >= 0.1 - 1e-9) & (f <= 3.0 + 1e-9)
    return pd.DataFrame({"frequency_Hz": f[keep], "yaw_rate_gain": yaw["gain"][keep],
                         "yaw_rate_phase_deg": yaw["phase_deg"][keep],
                         "roll_gain": roll["gain"][keep], "roll_phase_deg": roll["phase_deg"][keep],
                         "coherence_yaw": yaw["coherence"][keep],
                         "coherence_roll": roll["coherence"][keep]})


def frequency_metrics(curves):
    """Bandwidth (-3 dB, against the gain at the lowest frequency) [Hz], the phase lags at 1 Hz
    [deg] and the gains at the lowest frequency and at 1 Hz of the yaw rate and the roll."""
    f = curves["frequency_Hz"].to_numpy()
    out = {}
    if f.size < 2 or f[0] > 1.0 or f[-1] < 1.0:   # the run ended before the sweep reached 1 Hz
        return {key: None for key in ("yaw_rate_gain_low_deg_s_per_deg",
                                      "yaw_rate_gain_1Hz_deg_s_per_deg",
                                      "yaw_rate_phase_lag_1Hz_deg", "roll_gain_low_deg_per_deg",
                                      "roll_gain_1Hz_deg_per_deg", "roll_phase_lag_1Hz_deg",
                                      "yaw_rate_bandwidth_Hz", "roll_bandwidth_Hz")}
    for key in ("yaw_rate", "roll"):
        gain = curves[f"{key}_gain"].to_numpy()
        phase = curves[f"{key}_phase_deg"].to_numpy()
        unit = "deg_s_per_deg" if key == "yaw_rate" else "deg_per_deg"
        out[f"{key}_gain_low_{unit}"] = float(gain[0])
        out[f"{key}_gain_1Hz_{unit}"] = float(np.interp(1.0, f, gain))
        out[f"{key}_phase_lag_1Hz_deg"] = -hm.phase_at(f, phase, 1.0)
    out["yaw_rate_bandwidth_Hz"] = hm.bandwidth_3db(f, curves["yaw_rate_gain"].to_numpy())
    out["roll_bandwidth_Hz"] = hm.bandwidth_3db(f, curves["roll_gain"].to_numpy())
    return out


def _zero_period_end(result):
    steer = _column(result, "delta_sw_deg")
    moving = np.nonzero(np.abs(steer) > 0.0)[0]
    t = result.time
    return float(t[moving[0] - 1]) if moving.size and moving[0] > 0 else None


def sine_with_dwell_series(runs):
    """FMVSS 126 S5.2 over the amplitude series: per run the ratios, the lateral displacement and
    whether it spun out; the worst ratios, the smallest displacement at >= 5 A, the verdict."""
    rows = []
    for scale, amplitude, result in runs:
        m = _try(lambda result=result: hm.sine_with_dwell_metrics(
            result.time, _column(result, "delta_sw_deg"), _column(result, "r_deg_s"),
            _column(result, "a_y"), zero_period_end=_zero_period_end(result)))
        m = m or {"yaw_ratio_1_00": None, "yaw_ratio_1_75": None,
                  "lateral_displacement_m": None, "stable": False}
        if not result.ok:
            m["stable"] = False
        rows.append({"scale_A": scale, "amplitude_deg": amplitude,
                     "yaw_ratio_1_00": m["yaw_ratio_1_00"], "yaw_ratio_1_75": m["yaw_ratio_1_75"],
                     "lateral_displacement_m": m["lateral_displacement_m"],
                     "stable": bool(m["stable"]), "status": result.status})
    verdict = hm.sine_with_dwell_verdict([(r["scale_A"], r) for r in rows])
    ratios = lambda key: [r[key] for r in rows if r[key] is not None]  # noqa: E731
    judged = [r["lateral_displacement_m"] for r in rows
              if r["scale_A"] >= hm.DISPLACEMENT_MIN_SCALE and r["lateral_displacement_m"]
              is not None]
    return {"yaw_ratio_1_00_max": max(ratios("yaw_ratio_1_00"), default=None),
            "yaw_ratio_1_75_max": max(ratios("yaw_ratio_1_75"), default=None),
            "lateral_displacement_min_m": min(judged, default=None),
            "stability_pass": verdict["stability_pass"],
            "responsiveness_pass": verdict["responsiveness_pass"], "pass": verdict["pass"],
            "runs": rows}


def fishhook_series(runs):
    """The fishhook per entry speed: two-wheel lift, peak roll [deg], smallest tire load [N]."""
    rows = []
    for speed, result in runs:
        if isinstance(result, str):   # no dwell could be found: nothing to measure
            rows.append({"speed_m_s": speed, "two_wheel_lift": None,
                         "two_wheel_lift_side": None, "peak_roll_deg": None,
                         "min_tire_load_N": None, "status": result})
            continue
        m = hm.fishhook_metrics(result.time, _column(result, "roll_deg"),
                                {c: _column(result, f"lift_{c}_m") for c in CORNERS},
                                {c: _column(result, f"F_z{c}") for c in CORNERS})
        rows.append({"speed_m_s": speed, "two_wheel_lift": m["two_wheel_lift"],
                     "two_wheel_lift_side": m["two_wheel_lift_side"],
                     "peak_roll_deg": m["peak_roll_deg"],
                     "min_tire_load_N": m["min_tire_load_any_N"],
                     **{f"min_F_z{c}_N": m["min_tire_load_N"][c] for c in CORNERS},
                     "status": result.status})
    lifted = [r["speed_m_s"] for r in rows if r["two_wheel_lift"]]
    measured = [r for r in rows if r["peak_roll_deg"] is not None]
    return {"two_wheel_lift": bool(lifted),
            "two_wheel_lift_lowest_speed_m_s": min(lifted, default=None),
            "peak_roll_deg": max((r["peak_roll_deg"] for r in measured), key=abs, default=None),
            "min_tire_load_N": min((r["min_tire_load_N"] for r in measured), default=None),
            "runs": rows}


def run_fishhook(run, damper, speed, a_deg):
    """NHTSA's roll-rate-feedback fishhook from ``speed`` [m/s] with ``A`` [deg]: one
    ``rollplane.simulate(input="fishhook", steer=A)``, which makes the two-pass run of HANDLING.md 3
    (the first pass's roll rate gives the dwell). A first pass whose roll rate never peaks or falls
    back gives no dwell: that message instead of a result."""
    try:
        return run("fishhook", damper, speed, input="fishhook", steer=a_deg, speed=speed,
                   duration=FISHHOOK_DURATION_S)
    except ValueError as exc:
        return str(exc).splitlines()[0]


def lane_change_series(runs, lanes, outline):
    """ISO 3888-2 per speed: cone hits of the vehicle's outline (the rectangle from the rear to
    the front axle, the vehicle's width wide, about the frame origin) against the course's
    ``lanes`` ``(x_start, x_end, y_min, y_max)`` [m]; a run that ends early (spin-out) is not
    clean; the highest clean speed [m/s]."""
    rows = []
    for speed, result in runs:
        X, Y = hm.vehicle_outline(_column(result, "X"), _column(result, "Y"),
                                  np.radians(_column(result, "psi_deg")), **outline)
        hits = hm.cone_hits(X, Y, lanes)
        reached = float(np.max(_column(result, "X"))) >= lanes[-1][1]
        rows.append({"speed_m_s": speed, "cone_hits": hits["hits"],
                     "clean": bool(hits["clean"] and result.ok and reached),
                     "first_hit_x_m": hits["first_hit_x_m"], "status": result.status})
    return {"highest_clean_speed_m_s": hm.highest_clean_speed(
                [r["speed_m_s"] for r in rows], [r["clean"] for r in rows]), "runs": rows}


def vehicle_ssf(vehicle):
    """``SSF = T / 2h`` [-]: ``T`` the static-load-weighted mean track [m], ``h`` the CG height of
    the whole vehicle (sprung mass at its CG, each unsprung mass at its wheel centre) [m]."""
    from ..models.fullcar import derived_data

    data = derived_data(vehicle)
    loads = {a: data["axles"][a]["static_load_N"] for a in ("front", "rear")}
    track = sum(loads[a] * data["axles"][a]["track_m"] for a in loads) / sum(loads.values())
    moment = vehicle.sprung.mass * vehicle.sprung.cg[1]
    for axle in (vehicle.front, vehicle.rear):
        for corner in (axle.left, axle.right):
            moment += corner.unsprung_mass * corner.hard_points.wheel_centre[1]
    height = moment / vehicle.total_mass
    return hm.static_stability_factor(track, height), track, height


def rollover_metrics(vehicle, tilt, ramps):
    """SSF, the tilt-table threshold (angle [deg] and tan at the first lift, one quasi-static run)
    and each damper pair's ramp-steer a_y at the first lift [m/s^2]."""
    ssf, track, height = vehicle_ssf(vehicle)
    found = hm.tilt_table_threshold(_column(tilt, "tilt_deg"),
                                    {c: _column(tilt, f"F_z{c}") for c in CORNERS})
    lifts = {d: hm.first_lift(_column(r, "a_y"), {c: _column(r, f"F_z{c}") for c in CORNERS})
             for d, r in ramps.items()}
    return {"ssf": ssf, "track_m": track, "cg_height_m": height,
            # "rolled over" is the tilt table's usual end, after the first lift
            "tilt_table_status": tilt.status,
            "tilt_table_angle_deg": None if found is None else found["angle_deg"],
            "tilt_table_ratio": None if found is None else found["tilt_table_ratio"],
            "tilt_table_first_lift_corner": None if found is None else str(found["corner"]),
            "ramp_steer_a_y_at_first_lift_m_s2": {d: None if m is None else m["value"]
                                                  for d, m in lifts.items()}}
