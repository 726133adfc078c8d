"""The measures of a run after its lead-in (ROADS.md 4-5): comfort per axis, tires, travel,
angles, and all of them at once (:func:`run_measures`).
"""
from __future__ import annotations

import math

from .. import comfort
from ._common import _statics, lead_in_mask, sample_rate, wheel_statics
from .seat import seat_accelerations, seat_axes
from .signals import dynamic_load_coefficient, liftoff_fraction, rms, travel_statistics

#: The translational axes' multiplying factors for the vector total (ROADS.md 4).
VECTOR_FACTORS = {"lateral": 1.4, "vertical": 1.0}


# --------------------------------------------------------------------------------------------
# measures of a run
# --------------------------------------------------------------------------------------------

def _none_if_nan(value):
    return None if value is None or not math.isfinite(value) else float(value)


def comfort_axes(result, vehicle, lead_in_s, seat_offset=None, exact=None):
    """ISO 2631-1 measures of a run at the seat (ROADS.md 4), after the lead-in.

    Parameters
    ----------
    result : SimulationResult
        A completed run (uniform output sampling, >= 1 s after the lead-in).
    vehicle : Vehicle or FullVehicle
        The vehicle of the run.
    lead_in_s : float
        Time discarded at the start [s].
    seat_offset : tuple of float, optional
        From the default seat (:func:`default_seat_point`) [m].
    exact : bool, optional
        Chassis kinematics (default: from the run's preset).

    Returns
    -------
    dict
        ``a_w_vertical_m_s2``, ``a_w_lateral_m_s2``, ``a_w_roll_rad_s2`` (weighted RMS),
        ``mtvv_vertical_m_s2`` ..., ``vdv_vertical_m_s1_75``, ``vdv_lateral_m_s1_75``,
        ``vdv_roll_rad_s1_75``, ``crest_factor_vertical`` ... (None for an identically zero
        signal), ``a_w_total_m_s2`` (vector total), ``comfort_reaction`` and
        ``evaluated_duration_s``; the full vehicle adds the same for ``longitudinal`` [m/s^2]
        and ``pitch`` [rad/s^2] (:data:`SEAT_AXES`) and counts ``longitudinal`` in the vector
        total.
    """
    fs = sample_rate(result)
    lead_in_mask(result, lead_in_s)  # validates the remaining duration
    signals = seat_accelerations(result, vehicle, seat_offset, exact)
    out = {}
    duration = None
    for axis, (weighting, unit) in seat_axes(vehicle).items():
        m = comfort.comfort_measures(weighting, signals[axis], fs, lead_in_s)
        out[f"a_w_{axis}_{unit}_s2"] = m["rms"]
        out[f"mtvv_{axis}_{unit}_s2"] = m["mtvv"]
        out[f"vdv_{axis}_{unit}_s1_75"] = m["vdv"]
        out[f"crest_factor_{axis}"] = _none_if_nan(m["crest_factor"])
        duration = m["duration_s"]
    out["a_w_total_m_s2"] = comfort.vector_total(out.get("a_w_longitudinal_m_s2", 0.0),
                                                 out["a_w_lateral_m_s2"],
                                                 out["a_w_vertical_m_s2"],
                                                 kx=VECTOR_FACTORS["lateral"],
                                                 ky=VECTOR_FACTORS["lateral"],
                                                 kz=VECTOR_FACTORS["vertical"])
    out["comfort_reaction"] = comfort.comfort_reaction(out["a_w_total_m_s2"])
    out["evaluated_duration_s"] = duration
    return out


def tire_measures(result, vehicle, lead_in_s, statics=None):
    """DLC and lift-off fraction per wheel after the lead-in (ROADS.md 5).

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle or FullVehicle
        The vehicle of the run (static tire loads from its model's ``static_equilibrium``).
    lead_in_s : float
        Time discarded at the start [s].
    statics : StaticEquilibrium or tuple of them, optional
        Precomputed statics of ``vehicle`` (saves time in sweeps).

    Returns
    -------
    dict
        Per wheel ``c`` (:func:`wheel_statics`: ``L``, ``R`` or ``FL`` ... ``RR``): ``dlc_c`` [-],
        ``liftoff_fraction_c`` [-], ``static_tire_load_c_N``.
    """
    mask = lead_in_mask(result, lead_in_s)
    out = {}
    for c, static, _, _ in wheel_statics(vehicle, statics):
        out[f"dlc_{c}"] = dynamic_load_coefficient(result[f"F_t{c}"][mask], static)
        out[f"liftoff_fraction_{c}"] = liftoff_fraction(result[f"contact_{c}"][mask])
        out[f"static_tire_load_{c}_N"] = static
    return out


def travel_measures(result, vehicle, lead_in_s, travel_limit_m=None, statics=None):
    """Strut travel per wheel and overall after the lead-in (ROADS.md 5).

    Travel is the strut deflection relative to its static value, ``dl - dl_static``
    (:func:`static_strut_deflection`), compression (bump) positive.

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle or FullVehicle
        The vehicle of the run (its static equilibrium).
    lead_in_s : float
        Time discarded at the start [s].
    travel_limit_m : float, optional
        Available travel from the static position (bump-stop clearance) [m], > 0. Default: the
        vehicle's ``bump_stop_clearance`` (the smallest of the corners') if it has one.
    statics : StaticEquilibrium or tuple of them, optional
        Precomputed statics of ``vehicle``.

    Returns
    -------
    dict
        Per wheel ``c`` (``L``, ``R`` or ``FL`` ... ``RR``) ``travel_rms_c_m``, ``travel_max_c_m``,
        ``travel_compression_max_c_m``, ``travel_rebound_max_c_m``; overall ``travel_rms_m``
        (the largest wheel RMS) and ``travel_max_m`` (the largest wheel maximum). With a limit
        also ``travel_limit_m``, ``travel_max_over_limit`` and ``travel_exceedance_fraction_c``.
    """
    mask = lead_in_mask(result, lead_in_s)
    wheels = wheel_statics(vehicle, statics)
    if travel_limit_m is None:
        clearances = [corner.bump_stop_clearance for _, _, _, corner in wheels
                      if corner.bump_stop_clearance is not None]
        travel_limit_m = min(clearances) if clearances else None
    out = {}
    stats = {}
    for c, _, static, _ in wheels:
        st = travel_statistics(result[f"dl_{c}"][mask] - static, travel_limit_m)
        stats[c] = st
        out[f"travel_rms_{c}_m"] = st["rms_m"]
        out[f"travel_max_{c}_m"] = st["max_m"]
        out[f"travel_compression_max_{c}_m"] = st["compression_max_m"]
        out[f"travel_rebound_max_{c}_m"] = st["rebound_max_m"]
    out["travel_rms_m"] = max(st["rms_m"] for st in stats.values())
    out["travel_max_m"] = max(st["max_m"] for st in stats.values())
    if travel_limit_m is not None:
        limit = next(iter(stats.values()))["limit_m"]
        out["travel_limit_m"] = limit
        out["travel_max_over_limit"] = out["travel_max_m"] / limit
        for c, st in stats.items():
            out[f"travel_exceedance_fraction_{c}"] = st["exceedance_fraction"]
    return out


def angle_measures(result, lead_in_s):
    """RMS camber variation per wheel, RMS roll angle and RMS NLT after the lead-in (ROADS.md 5).

    Parameters
    ----------
    result : SimulationResult
        A completed run (of either model: the wheels and axles follow its columns).
    lead_in_s : float
        Time discarded at the start [s].

    Returns
    -------
    dict
        ``camber_rms_c_deg`` per wheel ``c`` [deg], ``roll_rms_deg`` [deg] and ``nlt_rms`` [-]
        (half-car); the full vehicle has ``pitch_rms_deg`` [deg], ``nlt_rms_front``,
        ``nlt_rms_rear`` and ``llt_rms`` [-] instead of ``nlt_rms``.
    """
    mask = lead_in_mask(result, lead_in_s)
    full = "theta_s" in result.columns
    wheels = ("FL", "FR", "RL", "RR") if full else ("L", "R")
    out = {f"camber_rms_{c}_deg": rms(result[f"camber_{c}_deg"][mask]) for c in wheels}
    out["roll_rms_deg"] = rms(result["roll_deg"][mask])
    if full:
        out["pitch_rms_deg"] = rms(result["pitch_deg"][mask])
        for axle in ("front", "rear"):
            out[f"nlt_rms_{axle}"] = rms(result[f"nlt_{axle}"][mask])
        out["llt_rms"] = rms(result["llt"][mask])
    else:
        out["nlt_rms"] = rms(result["nlt"][mask])
    return out


def run_measures(result, vehicle, lead_in_s, *, seat_offset=None, travel_limit_m=None,
                 statics=None, exact=None):
    """All the measures of ROADS.md 4-5 of one run, after the lead-in.

    Parameters
    ----------
    result : SimulationResult
        A completed run (uniform output sampling).
    vehicle : Vehicle
        The vehicle of the run.
    lead_in_s : float
        Time discarded at the start [s] (road lead-in length / speed).
    seat_offset : tuple of float, optional
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) of the seat from the
        default seat, the centreline at G's height at the CG station.
    travel_limit_m : float, optional
        Available strut travel (bump-stop clearance) [m].
    statics : StaticEquilibrium or tuple of them, optional
        Precomputed statics of ``vehicle``.
    exact : bool, optional
        Chassis kinematics of the seat point (default: from the run's preset).

    Returns
    -------
    dict
        The union of :func:`comfort_axes`, :func:`tire_measures`, :func:`travel_measures` and
        :func:`angle_measures`.
    """
    statics = _statics(vehicle, statics)
    out = comfort_axes(result, vehicle, lead_in_s, seat_offset, exact)
    out.update(tire_measures(result, vehicle, lead_in_s, statics))
    out.update(travel_measures(result, vehicle, lead_in_s, travel_limit_m, statics))
    out.update(angle_measures(result, lead_in_s))
    return out
