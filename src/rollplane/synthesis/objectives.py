"""Measures of each load case, the objectives and the constraints of a synthesis (SYNTHESIS.md 2).

Every objective is minimised; its name is its column name in ``all.csv`` / ``pareto.csv``.

======================  =======  ==========================================================
objective               unit     how it is computed
======================  =======  ==========================================================
``ride_peak``           m/s^2    largest |peak sprung-mass vertical acceleration z_s_ddot|
                                 over the bump/pothole cases (the paper's ride measure,
                                 Figs. 3a and 5a)
``ride_rms_wk``         m/s^2    ISO 2631-1 Wk-weighted RMS vertical acceleration at the seat
                                 (the centreline at the CG height, ROADS.md 4,
                                 :func:`rollplane.measures.seat_accelerations`) after the
                                 road's lead-in; the largest over the road cases
``roll_peak``           deg      largest |peak roll angle| over the lateral cases (Fig. 8a)
``roll_overshoot``      -        largest |peak roll| / |steady roll| over the lateral and
                                 step-steer cases; lateral: steady roll = mean roll over the
                                 last 0.5 s of the run; step steer: ISO 7401's peak / steady
                                 of :func:`rollplane.measures.handling.step_response` (steady =
                                 mean over the last 1 s), i.e. 1 + overshoot [%] / 100
``camber_peak``         deg      largest |camber variation| of either wheel over the
                                 bump/pothole cases (Figs. 4 and 6)
``tire_load``           -        largest dynamic load coefficient
                                 DLC = std(F_t) / F_t,static of either wheel over the road
                                 cases, after the lead-in (ROADS.md 5,
                                 :func:`rollplane.measures.tire_measures`)
``liftoff``             m/s      minus the lift-off speed: the lowest bump/pothole case speed
                                 at which NLT reaches 1 (MODEL.md 8, Fig. 7); a later lift-off
                                 is better. A design that lifts off in no case scores minus
                                 (the top case speed + the last speed step): a lower bound,
                                 the sweep cannot say more
``jacking``             mm       largest |mean roll-centre height offset z_s| after the lead-in
                                 over the road cases
``travel``              -        largest strut travel from the static position (|dl - dl_static|,
                                 either strut) over all cases, divided by the travel limit
``pitch_peak``          deg      full vehicle: largest |peak pitch angle| over the braking
                                 cases (brake dive, FULLCAR.md 5)
``ride_rms_wk_front``   m/s^2    full vehicle: as ``ride_rms_wk`` at the front seat
                                 (:data:`FRONT_SEAT`: the driver, 0.3 m behind the front axle)
``ride_rms_wk_rear``    m/s^2    full vehicle: as ``ride_rms_wk`` at the rear seat
                                 (:data:`REAR_SEAT`: 0.3 m ahead of the rear axle)
``yaw_rate_response_``  s        full vehicle: largest ISO 7401 yaw-rate response time (from
``time``                         the 50 % steer point to 90 % of the steady yaw rate) over
                                 the step-steer cases
``yaw_rate_overshoot``  %        full vehicle: largest ISO 7401 yaw-rate overshoot
                                 100 (peak - steady) / steady over the step-steer cases
``swd_yaw_rate_``       -        full vehicle: largest FMVSS 126 S5.2.2 yaw-rate ratio
``ratio_175``                    r(COS + 1.75 s) / r_peak over the sine-dwell cases (the
                                 limit is 0.20; S7.11's 6 Hz filter and zeroing applied)
``swd_yaw_rate_``       -        the same 1.00 s after completion of steer (S5.2.1, <= 0.35)
``ratio_100``
``fishhook_min_``       N        full vehicle: MINUS the smallest vertical tire load F_z of
``tire_load``                    any wheel in the fishhook cases (maximised load: a wheel that
                                 lifts scores 0, a firmer hold on the road more negative)
======================  =======  ==========================================================

The steering objectives run the handling model (HANDLING.md) and take their metrics from the
SAME functions as ``rollplane handling`` (:func:`rollplane.studies.handling.step_steer_metrics`,
:func:`rollplane.measures.handling.sine_with_dwell_metrics` with the study's zero period,
:func:`rollplane.studies.handling.fishhook_series`). A maximised quantity is minimised as its
negative (``liftoff``, ``fishhook_min_tire_load``): the column holds the negative value. A step
steer or sine with dwell that spins out or rolls over has no response time or yaw-rate ratio:
the design is stored as failed, with the case and the status; a fishhook that rolls over is
measured (its lifted wheels score 0 N).

On the full vehicle every per-wheel measure runs over its four wheels (FL, FR, RL, RR) and the NLT
over both axles (``nlt_front``, ``nlt_rear``); ``ride_rms_wk`` is taken at the default seat (the
centreline at G's height at the CG station), the seats of ``ride_rms_wk_front``/``_rear`` are
where the front and rear passengers sit (:data:`FRONT_SEAT`, :data:`REAR_SEAT`).

``ride_peak``, ``camber_peak`` and ``liftoff`` need bump/pothole cases; ``roll_peak`` and
``roll_overshoot`` a lateral case; ``ride_rms_wk``, ``tire_load`` and ``jacking`` a road case;
``pitch_peak`` a braking case; the steering objectives a step-steer, sine-dwell or fishhook case.
Only the cases some objective or constraint needs are run (the ``road`` cases are the slow ones);
``travel`` and the ``max_travel`` and ``max_damper_force`` constraints are taken over all cases
of the set, so they run every case. ``travel`` needs the case set's travel limit.

Constraints (all optional; a design violating one is *infeasible*, kept in ``all.csv`` but never
on the front): ``min_liftoff_speed`` (no NLT = 1 in any bump/pothole case at or below it),
``max_travel`` [m] and ``max_damper_force`` [N] over all cases. Each has a value ``g`` with
``g <= 0`` when satisfied (pymoo's convention): ``g = NLT_max - 1 + 1e-9`` (lift-off gives exactly
NLT = 1), ``g = travel / max_travel - 1``, ``g = force / max_damper_force - 1``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .cases import PULSE_INPUTS

#: The full vehicle's seats of ``ride_rms_wk_front`` and ``ride_rms_wk_rear``: a seat is
#: ``(axle, distance from that axle toward the CG [m], y [m], height above G's [m])``. The front
#: seat is the driver's (a left-hand-drive car: y = -0.35 m, left of the centreline; hip point
#: 0.3 m behind the front axle line), the rear one the passenger behind the driver, 0.3 m ahead
#: of the rear axle; both at G's height (a saloon's hip points sit about 0.5 m above the road).
FRONT_SEAT = ("front", 0.3, -0.35, 0.0)
REAR_SEAT = ("rear", 0.3, -0.35, 0.0)

NLT_LIFTOFF = 1.0 - 1e-9      # NLT at or above this: a wheel has lifted off (F_t = 0 gives 1)
STEADY_WINDOW = 0.5           # [s], the "last 0.5 s" of STUDIES.md
DEFAULT_OBJECTIVES = ("ride_peak", "roll_peak", "camber_peak", "tire_load")
MEASURES_VERSION = 1          # bump when the per-case measures change (part of the store key)
FULL_WHEELS = ("FL", "FR", "RL", "RR")


class ObjectiveError(ValueError):
    """An objective or constraint that the case set cannot provide."""


# --- per-case measures ---------------------------------------------------------------------

def seat_offset(vehicle, seat):
    """The :func:`rollplane.measures.default_seat_point` offset ``(dx, dy, dz)`` [m] of a full
    vehicle's seat (:data:`FRONT_SEAT`, :data:`REAR_SEAT`)."""
    axle, inboard, y, dz = seat
    station = vehicle.sprung.a - inboard if axle == "front" else -vehicle.sprung.b + inboard
    return (station, y, dz)


def case_measures(case, peaks, result=None, vehicle=None, statics=None):
    """The measures of one run of one design (stored; the objectives are built from them).

    Parameters
    ----------
    case : LoadCase
    peaks : dict
        Signed peak of every output signal (``{signal: value}``, MODEL.md 8), from the batch
        kernel or :meth:`SimulationResult.peaks`.
    result : SimulationResult, optional
        The run's samples (needed for travel, the lateral steady roll and the road measures).
    vehicle : Vehicle or FullVehicle, optional
        The run's vehicle (road measures).
    statics : StaticEquilibrium (or a full vehicle's pair), optional
        Its static equilibrium (travel, DLC).

    Returns
    -------
    dict
        ``ride`` [m/s^2], ``roll`` [deg], ``camber`` [deg], ``nlt`` [-], ``damper_force`` [N];
        with samples also ``travel`` [m]; lateral: ``roll_steady`` [deg]; road:
        ``ride_rms_wk`` [m/s^2], ``dlc_L``, ``dlc_R`` [-], ``jacking_mm`` [mm]. A full vehicle's
        (peaks with ``pitch_deg``) adds ``pitch`` [deg], takes ``camber``, ``damper_force``
        over its four wheels and ``nlt`` over both axles, and has ``dlc_FL`` ... ``dlc_RR`` and
        ``ride_rms_wk_front``, ``ride_rms_wk_rear`` [m/s^2] on a road.
    """
    full = "pitch_deg" in peaks
    wheels = FULL_WHEELS if full else ("L", "R")
    out = {
        "ride": abs(peaks["z_s_ddot"]),
        "roll": abs(peaks["roll_deg"]),
        "camber": max(abs(peaks[f"camber_{c}_deg"]) for c in wheels),
        "nlt": (max(peaks["nlt_front"], peaks["nlt_rear"]) if full else float(peaks["nlt"])),
        "damper_force": max(abs(peaks[f"f_damper_{c}"]) for c in wheels),
    }
    if full:
        out["pitch"] = abs(peaks["pitch_deg"])
    if result is None:
        return {k: float(v) for k, v in out.items()} if full else out
    from .. import measures   # imports SciPy's signal module: only where samples are measured

    out["travel"] = max(measures.travel_statistics(result[f"dl_{c}"] - static)["max_m"]
                        for c, _, static, _ in measures.wheel_statics(vehicle, statics))
    if case.input == "lateral":
        out["roll_steady"] = abs(result.tail_mean("roll_deg", STEADY_WINDOW))
    elif case.is_steering:
        out.update(steering_measures(case, result))
        return {k: (None if v is None else float(v)) for k, v in out.items()}
    elif case.input == "road":
        from .. import comfort

        lead_in = case.lead_in_s
        fs = measures.sample_rate(result)

        def wk(offset=None):
            vertical = measures.seat_accelerations(result, vehicle, offset)["vertical"]
            return comfort.comfort_measures("Wk", vertical, fs, lead_in)["rms"]

        out["ride_rms_wk"] = wk()
        if full:
            out["ride_rms_wk_front"] = wk(seat_offset(vehicle, FRONT_SEAT))
            out["ride_rms_wk_rear"] = wk(seat_offset(vehicle, REAR_SEAT))
        tires = measures.tire_measures(result, vehicle, lead_in, statics)
        for c in wheels:
            out[f"dlc_{c}"] = tires[f"dlc_{c}"]
        mask = measures.lead_in_mask(result, lead_in)
        out["jacking_mm"] = abs(float(np.mean(result["z_s"][mask]))) * 1e3
    return {k: float(v) for k, v in out.items()}


def steering_measures(case, result):
    """The handling metrics of one steering run, by the handling study's functions.

    Returns
    -------
    dict
        step-steer: ``yaw_rate_response_time`` [s], ``yaw_rate_overshoot`` [%],
        ``roll_overshoot_ratio`` [-] (peak / steady roll); sine-dwell: ``swd_yaw_ratio_1_00``,
        ``swd_yaw_ratio_1_75`` [-]; fishhook: ``fishhook_min_tire_load`` [N] (the smallest
        ``F_z`` of any wheel). A value is None where the run does not define it.
    """
    from ..measures import handling as hm
    from ..studies import handling as study

    if case.input == "step-steer":
        m = study.step_steer_metrics(result)
        over = m["roll_overshoot_pct"]
        return {"yaw_rate_response_time": m["yaw_rate_response_time_s"],
                "yaw_rate_overshoot": m["yaw_rate_overshoot_pct"],
                "roll_overshoot_ratio": None if over is None else 1.0 + over / 100.0}
    if case.input == "sine-dwell":
        try:
            m = hm.sine_with_dwell_metrics(result.time, result["delta_sw_deg"],
                                           result["r_deg_s"], result["a_y"],
                                           zero_period_end=study._zero_period_end(result))
        except ValueError:
            m = {}
        return {"swd_yaw_ratio_1_00": m.get("yaw_ratio_1_00"),
                "swd_yaw_ratio_1_75": m.get("yaw_ratio_1_75")}
    if case.input == "fishhook":
        return {"fishhook_min_tire_load":
                study.fishhook_series([(case.speed, result)])["min_tire_load_N"]}
    raise ValueError(f"case {case.name}: {case.input!r} is not a steering input")


# --- objectives ----------------------------------------------------------------------------

def _largest(case_set, case_measures_by_name, inputs, key):
    values = [case_measures_by_name[c.name][key] for c in case_set.cases if c.input in inputs]
    return max(values)


def liftoff_speed(case_set, case_measures_by_name):
    """Lift-off speed of the bump/pothole sweep [m/s] (MODEL.md 8), censored if none lifts off.

    The lowest case speed at which NLT reaches 1; without lift-off, the top speed plus the last
    speed step (a lower bound: the sweep cannot resolve more).
    """
    pulses = case_set.by_input(*PULSE_INPUTS)
    lifted = [c.speed for c in pulses if case_measures_by_name[c.name]["nlt"] >= NLT_LIFTOFF]
    if lifted:
        return min(lifted)
    speeds = sorted({c.speed for c in pulses})
    step = speeds[-1] - speeds[-2] if len(speeds) > 1 else speeds[-1]
    return speeds[-1] + step


def _ride_peak(cs, m):
    return _largest(cs, m, PULSE_INPUTS, "ride")


def _ride_rms_wk(cs, m):
    return _largest(cs, m, ("road",), "ride_rms_wk")


def _roll_peak(cs, m):
    return _largest(cs, m, ("lateral",), "roll")


def _roll_overshoot(cs, m):
    lateral = [m[c.name]["roll"] / m[c.name]["roll_steady"] for c in cs.by_input("lateral")]
    step = [m[c.name]["roll_overshoot_ratio"] for c in cs.by_input("step-steer")]
    return max(lateral + step)


def _yaw_rate_response_time(cs, m):
    return _largest(cs, m, ("step-steer",), "yaw_rate_response_time")


def _yaw_rate_overshoot(cs, m):
    return _largest(cs, m, ("step-steer",), "yaw_rate_overshoot")


def _swd_ratio_175(cs, m):
    return _largest(cs, m, ("sine-dwell",), "swd_yaw_ratio_1_75")


def _swd_ratio_100(cs, m):
    return _largest(cs, m, ("sine-dwell",), "swd_yaw_ratio_1_00")


def _fishhook_min_tire_load(cs, m):
    return -min(m[c.name]["fishhook_min_tire_load"] for c in cs.by_input("fishhook"))


def _camber_peak(cs, m):
    return _largest(cs, m, PULSE_INPUTS, "camber")


def _tire_load(cs, m):
    return max(max(v for k, v in m[c.name].items() if k.startswith("dlc_"))
               for c in cs.by_input("road"))


def _liftoff(cs, m):
    return -liftoff_speed(cs, m)


def _jacking(cs, m):
    return _largest(cs, m, ("road",), "jacking_mm")


def _pitch_peak(cs, m):
    return _largest(cs, m, ("braking",), "pitch")


def _ride_rms_wk_front(cs, m):
    return _largest(cs, m, ("road",), "ride_rms_wk_front")


def _ride_rms_wk_rear(cs, m):
    return _largest(cs, m, ("road",), "ride_rms_wk_rear")


def _travel(cs, m):
    return max(m[c.name]["travel"] for c in cs.cases) / cs.travel_limit


@dataclass(frozen=True)
class Objective:
    """A minimised objective.

    Attributes
    ----------
    name : str
        Column name.
    unit : str
    label : str
        Short text for axis labels.
    description : str
        How it is computed.
    inputs : tuple of str or None
        Case inputs it needs (None: taken over every case of the set).
    function : callable
        ``function(case_set, {case name: measures})`` -> value in :attr:`unit`.
    needs_samples : bool
        Needs the samples of the bump/pothole runs, not only their peaks.
    full_only : bool
        Defined for the full vehicle only.
    """

    name: str
    unit: str
    label: str
    description: str
    inputs: tuple | None
    function: object
    needs_samples: bool = False
    full_only: bool = False

    def value(self, case_set, case_measures_by_name):
        """The objective of one design from its per-case measures."""
        return float(self.function(case_set, case_measures_by_name))

    @property
    def axis_label(self):
        """``label [unit]`` for figures."""
        return f"{self.label} [{self.unit}]"


OBJECTIVES = {o.name: o for o in (
    Objective("ride_peak", "m/s^2", "peak ride acceleration",
              "largest |peak z_s_ddot| over the bump/pothole cases", PULSE_INPUTS, _ride_peak),
    Objective("ride_rms_wk", "m/s^2", "Wk-weighted RMS acceleration",
              "ISO 2631-1 Wk-weighted RMS seat vertical acceleration after the lead-in, largest "
              "over the road cases", ("road",), _ride_rms_wk),
    Objective("roll_peak", "deg", "peak roll", "largest |peak roll| over the lateral cases",
              ("lateral",), _roll_peak),
    Objective("roll_overshoot", "-", "roll overshoot",
              "largest |peak roll| / |steady roll| over the lateral (steady: mean over the last "
              "0.5 s) and step-steer cases (ISO 7401 peak / steady, steady over the last 1 s)",
              ("lateral", "step-steer"), _roll_overshoot),
    Objective("camber_peak", "deg", "peak camber variation",
              "largest |camber variation| of either wheel over the bump/pothole cases",
              PULSE_INPUTS, _camber_peak),
    Objective("tire_load", "-", "tire DLC",
              "largest dynamic load coefficient std(F_t)/F_t,static of either wheel over the "
              "road cases (after the lead-in)", ("road",), _tire_load),
    Objective("liftoff", "m/s", "minus lift-off speed",
              "minus the lowest bump/pothole case speed at which NLT reaches 1 (censored: top "
              "speed + last step if none)", PULSE_INPUTS, _liftoff),
    Objective("jacking", "mm", "jacking",
              "largest |mean z_s| after the lead-in over the road cases", ("road",), _jacking),
    Objective("travel", "-", "travel / limit",
              "largest strut travel from the static position over all cases / travel limit",
              None, _travel, needs_samples=True),
    Objective("pitch_peak", "deg", "peak pitch (brake dive)",
              "largest |peak pitch| over the braking cases (full vehicle)", ("braking",),
              _pitch_peak, full_only=True),
    Objective("ride_rms_wk_front", "m/s^2", "Wk-weighted RMS, front seat",
              "ISO 2631-1 Wk-weighted RMS vertical acceleration at the driver's seat (0.3 m "
              "behind the front axle, 0.35 m left) after the lead-in, largest over the road "
              "cases (full vehicle)", ("road",), _ride_rms_wk_front, full_only=True),
    Objective("ride_rms_wk_rear", "m/s^2", "Wk-weighted RMS, rear seat",
              "ISO 2631-1 Wk-weighted RMS vertical acceleration at the rear seat (0.3 m ahead "
              "of the rear axle, 0.35 m left) after the lead-in, largest over the road cases "
              "(full vehicle)", ("road",), _ride_rms_wk_rear, full_only=True),
    Objective("yaw_rate_response_time", "s", "yaw-rate response time",
              "largest ISO 7401 yaw-rate response time (50 % steer to 90 % of the steady yaw "
              "rate) over the step-steer cases (full vehicle)", ("step-steer",),
              _yaw_rate_response_time, full_only=True),
    Objective("yaw_rate_overshoot", "%", "yaw-rate overshoot",
              "largest ISO 7401 yaw-rate overshoot over the step-steer cases (full vehicle)",
              ("step-steer",), _yaw_rate_overshoot, full_only=True),
    Objective("swd_yaw_rate_ratio_175", "-", "SWD yaw-rate ratio at 1.75 s",
              "largest FMVSS 126 S5.2.2 yaw-rate ratio 1.75 s after completion of steer over "
              "the sine-dwell cases (full vehicle)", ("sine-dwell",), _swd_ratio_175,
              full_only=True),
    Objective("swd_yaw_rate_ratio_100", "-", "SWD yaw-rate ratio at 1.00 s",
              "largest FMVSS 126 S5.2.1 yaw-rate ratio 1.00 s after completion of steer over "
              "the sine-dwell cases (full vehicle)", ("sine-dwell",), _swd_ratio_100,
              full_only=True),
    Objective("fishhook_min_tire_load", "N", "minus smallest fishhook tire load",
              "minus the smallest vertical tire load of any wheel over the fishhook cases "
              "(maximised; full vehicle)", ("fishhook",), _fishhook_min_tire_load,
              full_only=True),
)}


def parse_objectives(spec):
    """A tuple of objective names from ``"ride_peak,roll_peak"`` or a sequence (2 or more)."""
    names = [s.strip() for s in spec.split(",") if s.strip()] if isinstance(spec, str) \
        else [str(s) for s in spec]
    unknown = [n for n in names if n not in OBJECTIVES]
    if unknown:
        raise ObjectiveError(f"objectives: unknown {', '.join(unknown)} "
                             f"(known: {', '.join(OBJECTIVES)})")
    if len(set(names)) != len(names):
        raise ObjectiveError("objectives: an objective is named twice")
    if len(names) < 2:
        raise ObjectiveError("objectives: choose 2 or more (a single number hides the trade-off)")
    return tuple(names)


# --- constraints ---------------------------------------------------------------------------

def constraint_values(constraints, case_set, case_measures_by_name):
    """``{g_<name>: g}`` with ``g <= 0`` when the constraint is satisfied (module docstring)."""
    m = case_measures_by_name
    out = {}
    for name, limit in constraints.active().items():
        if name == "min_liftoff_speed":
            cases = [c for c in case_set.by_input(*PULSE_INPUTS) if c.speed <= limit + 1e-12]
            out[f"g_{name}"] = max(m[c.name]["nlt"] for c in cases) - NLT_LIFTOFF
        elif name == "max_travel":
            out[f"g_{name}"] = max(m[c.name]["travel"] for c in case_set.cases) / limit - 1.0
        elif name == "max_damper_force":
            out[f"g_{name}"] = (max(m[c.name]["damper_force"] for c in case_set.cases) / limit
                                - 1.0)
    return out


def required_inputs(objective_names, constraints, case_set, model="half"):
    """The case inputs that must be run for these objectives and constraints.

    ``model``: the vehicle's (``half`` or ``full``); full-vehicle objectives need ``full``.

    Raises
    ------
    ObjectiveError
        If an objective or constraint needs a case the set does not have, or a travel limit
        that is not given.
    """
    present = {c.input for c in case_set.cases}
    needed = set()
    everything = False     # a measure over all cases (travel, damper force) runs every case
    for name in objective_names:
        objective = OBJECTIVES[name]
        if objective.full_only and model != "full":
            raise ObjectiveError(f"objective {name} needs a full vehicle (a vehicle file with "
                                 "model = \"full\", or --model full)")
        if objective.inputs is None:
            everything = True
            continue
        if not present & set(objective.inputs):
            raise ObjectiveError(f"objective {name} needs a {' or '.join(objective.inputs)} "
                                 "case; the case set has none")
        needed |= present & set(objective.inputs)
    active = constraints.active()
    if "min_liftoff_speed" in active:
        pulses = case_set.by_input(*PULSE_INPUTS)
        if not any(c.speed <= active["min_liftoff_speed"] + 1e-12 for c in pulses):
            raise ObjectiveError("constraint min_liftoff_speed needs a bump/pothole case at or "
                                 f"below {active['min_liftoff_speed']:g} m/s")
        needed |= {c.input for c in pulses}
    if "travel" in objective_names and case_set.travel_limit is None:
        raise ObjectiveError("objective travel needs a travel limit (--travel-limit, or "
                             "travel_limit in the case file) [m]")
    if everything or active.keys() & {"max_travel", "max_damper_force"}:
        needed = present
    return needed


def needs_samples(objective_names, constraints):
    """True if the bump/pothole runs must keep their samples (travel measures)."""
    return (any(OBJECTIVES[n].needs_samples for n in objective_names)
            or constraints.max_travel is not None)

