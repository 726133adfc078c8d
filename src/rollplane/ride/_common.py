"""Settings and argument checks shared by the ride modules (ROADS.md 6).

The defaults of a ride run (road length, seed, table spacing, lead-in), the dampers and methods
compared, the headline measure keys of ``ride.json`` and of the maps, and the small validators
(speed > 0 [m/s], vehicle, method, statics, damper names) every part of :mod:`rollplane.ride`
uses.
"""
from __future__ import annotations

import math
from numbers import Real

import numpy as np

#: Default road length [m] of a ride run (ROADS.md does not fix one).
DEFAULT_LENGTH_M = 500.0
#: Default seed of the road realisation.
DEFAULT_SEED = 1
#: Spacing of the road table the model interpolates [m]: 17 samples per shortest wavelength of
#: the default band (1/2.83 m), with the analytic slopes (cubic Hermite).
DEFAULT_DX_M = 0.05
#: Fade-in length applied to a measured profile [m] (that of a generated road, ROADS.md 3).
DEFAULT_LEAD_IN_M = 10.0
#: The three dampers compared throughout (STUDIES.md).
STUDY_DAMPERS = ("linear", "bilinear_0.2_2", "bilinear_0.1_5")
#: The ways to the answer (ROADS.md 6).
METHODS = ("time", "frequency", "both")

#: The headline measures written to ride.json (and mapped by :func:`ride_map`).
SUMMARY_KEYS = (
    "a_w_vertical_m_s2", "a_w_lateral_m_s2", "a_w_roll_rad_s2", "a_w_total_m_s2",
    "vdv_vertical_m_s1_75", "crest_factor_vertical", "dlc_L", "dlc_R", "liftoff_fraction_L",
    "liftoff_fraction_R", "travel_rms_m", "travel_max_m", "camber_rms_L_deg", "camber_rms_R_deg",
    "roll_rms_deg", "nlt_rms", "comfort_reaction",
)
#: The headline measures of a full vehicle (FULLCAR.md 6 names: per corner FL, FR, RL, RR).
FULL_SUMMARY_KEYS = (
    "a_w_vertical_m_s2", "a_w_lateral_m_s2", "a_w_longitudinal_m_s2", "a_w_roll_rad_s2",
    "a_w_pitch_rad_s2", "a_w_total_m_s2", "vdv_vertical_m_s1_75", "crest_factor_vertical",
) + tuple(f"{m}_{c}" for m in ("dlc", "liftoff_fraction") for c in ("FL", "FR", "RL", "RR")) + (
    "travel_rms_m", "travel_max_m",
) + tuple(f"camber_rms_{c}_deg" for c in ("FL", "FR", "RL", "RR")) + (
    "roll_rms_deg", "pitch_rms_deg", "nlt_rms_front", "nlt_rms_rear", "llt_rms",
    "comfort_reaction",
)
#: The numeric measures a ride map plots: key -> (label, unit).
MAP_MEASURES = {
    "a_w_vertical_m_s2": ("weighted vertical acceleration a_w (Wk)", "m/s^2"),
    "a_w_lateral_m_s2": ("weighted lateral specific force a_w (Wd)", "m/s^2"),
    "a_w_roll_rad_s2": ("weighted roll acceleration a_w (We)", "rad/s^2"),
    "a_w_total_m_s2": ("vector total a_v", "m/s^2"),
    "vdv_vertical_m_s1_75": ("vertical VDV", "m/s^1.75"),
    "dlc_R": ("dynamic load coefficient, right wheel", "-"),
    "liftoff_fraction_R": ("lift-off fraction of time, right wheel", "-"),
    "travel_rms_m": ("strut travel RMS", "m"),
    "travel_max_m": ("strut travel maximum", "m"),
    "camber_rms_R_deg": ("camber RMS, right wheel", "deg"),
    "roll_rms_deg": ("roll angle RMS", "deg"),
    "nlt_rms": ("normalized load transfer RMS", "-"),
    # full vehicle (FULLCAR.md 6)
    "a_w_pitch_rad_s2": ("weighted pitch acceleration a_w (We)", "rad/s^2"),
    "dlc_FR": ("dynamic load coefficient, front-right wheel", "-"),
    "dlc_RR": ("dynamic load coefficient, rear-right wheel", "-"),
    "camber_rms_FR_deg": ("camber RMS, front-right wheel", "deg"),
    "pitch_rms_deg": ("pitch angle RMS", "deg"),
}


# --------------------------------------------------------------------------------------------
# validation helpers
# --------------------------------------------------------------------------------------------

def _positive(name, value):
    if isinstance(value, bool) or not isinstance(value, (Real, np.floating, np.integer)):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    value = float(value)
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return value


def _vehicle(vehicle):
    from ..vehicle import FullVehicle, Vehicle, load_vehicle

    if vehicle is None:
        return load_vehicle()
    if not isinstance(vehicle, (Vehicle, FullVehicle)):
        raise ValueError(f"vehicle must be a Vehicle (see rollplane.load_vehicle), "
                         f"got {type(vehicle).__name__}")
    return vehicle


def _method(method):
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    return method


def _statics(vehicle):
    from ..models import model_of

    return model_of(vehicle).static_equilibrium(vehicle)


def _damper_name(vehicle):
    from ..models import model_of

    return model_of(vehicle).damper_names(vehicle)
