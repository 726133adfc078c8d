"""Ride, handling and structure measures of one run (ROADS.md sections 4 and 5).

Pure functions over a :class:`~rollplane.results.SimulationResult` (its columns are those of
:data:`rollplane.model.OUTPUT_COLUMNS`) and the :class:`~rollplane.vehicle.Vehicle` it was run
with. Every measure is taken *after the lead-in* (``lead_in_s`` [s], the time the vehicle needs to
cover the road's fade-in, ROADS.md 3): samples with ``t < lead_in_s`` are dropped (the frequency
weightings are applied to the whole run first, from rest, as an instrument would).

Seat point
----------
The seat is a chassis point ``X`` (ROADS.md 4); by default the centreline at the height of the
sprung-mass CG, ``X0 = (0, G0_z)``, moved by a ``seat_offset`` ``(dy, dz)`` [m] (a driver's seat:
e.g. ``(-0.35, 0.05)``). Its position follows MODEL.md 4.1 (:func:`rollplane.kinematics.chassis_point`):
``X = Rc + R(phi_s) (X0 - Rc0)``, ``Rc = Rc0 + (0, z_s)``. Differentiating twice in time:

    X_dot  = Rc_dot + dX/dphi phi_dot,
    X_ddot = Rc_ddot + dX/dphi phi_ddot + d2X/dphi2 phi_dot^2,

with ``Rc_ddot = (0, z_s_ddot)`` and, for exact kinematics, ``d2X/dphi2 = -(X - Rc)`` (a rotation
matrix's second derivative is minus itself), so

    X_ddot = Rc_ddot + dX/dphi phi_ddot - (X - Rc) phi_dot^2          (exact preset);

with the small-angle chassis of the ``paper`` preset (MODEL.md 4.1, Eq. 3) ``dX/dphi`` is
constant and the last term vanishes. This is :func:`chassis_point_motion`, the one place in the
package outside the compiled core where it is written (the core uses the same formula for the CG
columns ``z_G_ddot``, ``y_G_ddot``). ``q``, ``q_dot`` and ``q_ddot`` come from the run's columns
``z_s, phi_s, z_s_dot, phi_s_dot, z_s_ddot, phi_s_ddot``.

Lateral specific force
----------------------
What a seat accelerometer reads along the body's lateral axis (ROADS.md 4): the body's y axis is
``R(phi_s) (1, 0) = (cos phi_s, -sin phi_s)`` in the ground frame, the specific force is the
acceleration minus gravity ``(y_ddot, z_ddot + g)``, hence

    f_y = y_ddot cos(phi_s) - (z_ddot + g) sin(phi_s)

(linearised for a seat at height ``h`` above the roll centre: ``f_y = h phi_s_ddot - g phi_s``).
The accelerations are those of the seat point in the ground frame. When the run has a lateral
acceleration input ``a_y`` (the d'Alembert load ``m_s a_y`` of MODEL.md 5), the roll-plane frame
itself accelerates by ``-a_y`` along y, which is added to ``y_ddot``; on a straight road
``a_y = 0``.

Measures
--------
* comfort (ROADS.md 4, :mod:`rollplane.comfort`): per axis the weighted RMS ``a_w``, MTVV (1 s),
  VDV and crest factor, for vertical (Wk on the seat's vertical acceleration), lateral (Wd on
  ``f_y``) and roll (We on ``phi_s_ddot``); the vector total with the factors 1.4 (lateral; the
  longitudinal axis is not in a roll-plane model and counts as 0) and 1.0 (vertical); the comfort
  reaction for the vector total.
* handling and structure (ROADS.md 5): dynamic tire load coefficient
  ``DLC_k = std(F_tk) / F_tk,static`` (static loads from :func:`rollplane.model.static_equilibrium`),
  lift-off fraction of time per wheel, strut travel (deflection ``dl_k`` relative to its static
  value ``l_free - l_0``, the preload compression; compression positive) RMS and extremes, optionally against a travel limit
  (bump-stop clearance [m]), RMS camber variation per wheel, RMS roll angle, RMS NLT.

RMS values are root mean squares about zero (the static design position), not standard
deviations: a mean offset (e.g. the jacking of an asymmetric damper) counts. ``DLC`` is a standard
deviation by its definition.
"""
from __future__ import annotations

import math
from numbers import Real

import numpy as np

from . import comfort
from .kinematics import chassis_point, chassis_point_path

__all__ = [
    "default_seat_point",
    "sample_rate",
    "lead_in_mask",
    "chassis_point_motion",
    "seat_accelerations",
    "linear_seat_coefficients",
    "lateral_specific_force",
    "rms",
    "dynamic_load_coefficient",
    "liftoff_fraction",
    "travel_statistics",
    "static_strut_deflection",
    "comfort_axes",
    "tire_measures",
    "travel_measures",
    "angle_measures",
    "run_measures",
]

#: The translational axes' multiplying factors for the vector total (ROADS.md 4).
VECTOR_FACTORS = {"lateral": 1.4, "vertical": 1.0}


# --------------------------------------------------------------------------------------------
# validation helpers
# --------------------------------------------------------------------------------------------

def _real(name, value, minimum=None, strict=False):
    if isinstance(value, bool) or not isinstance(value, (Real, np.floating, np.integer)):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if minimum is not None and (value <= minimum if strict else value < minimum):
        raise ValueError(f"{name} must be {'>' if strict else '>='} {minimum}, got {value!r}")
    return value


def _signal(name, value):
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be an array of real numbers: {exc}") from None
    if arr.ndim != 1 or arr.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D array, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite everywhere")
    return arr


def _check_result(result):
    from .results import SimulationResult

    if not isinstance(result, SimulationResult):
        raise ValueError(f"result must be a SimulationResult, got {type(result).__name__}")
    if not result.ok:
        raise ValueError(f"result: the run did not complete ({result.message}); "
                         "its measures would be meaningless")
    if result.series.shape[0] < 3:
        raise ValueError(f"result has {result.series.shape[0]} samples; at least 3 are needed")
    return result


def _exact(result, exact):
    """Exact kinematics unless the run used the ``paper`` preset (or ``exact`` says otherwise)."""
    if exact is not None:
        return bool(exact)
    preset = result.metadata.get("preset", "exact")
    if preset not in ("exact", "paper"):
        raise ValueError(f"result.metadata['preset'] must be 'exact' or 'paper', got {preset!r}")
    return preset == "exact"


def _offset(seat_offset):
    try:
        dy, dz = seat_offset
    except (TypeError, ValueError):
        raise ValueError(f"seat_offset must be a pair (dy, dz) [m], got {seat_offset!r}") from None
    return _real("seat_offset[0] (dy)", dy), _real("seat_offset[1] (dz)", dz)


# --------------------------------------------------------------------------------------------
# sampling and lead-in
# --------------------------------------------------------------------------------------------

def sample_rate(result):
    """Sampling rate of a run's output [Hz] (the samples must be uniform to 1e-6).

    Parameters
    ----------
    result : SimulationResult
        A completed run.

    Returns
    -------
    float
        ``1 / dt`` [Hz].
    """
    t = _check_result(result).time
    dt = np.diff(t)
    step = float(np.mean(dt))
    if not step > 0.0 or np.max(np.abs(dt - step)) > 1e-6 * step:
        raise ValueError("result: the output samples are not uniformly spaced in time")
    return 1.0 / step


def lead_in_mask(result, lead_in_s):
    """Boolean mask of the samples after the lead-in, ``t >= lead_in_s``.

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    lead_in_s : float
        Time spent on the road's fade-in [s] (lead-in length / speed), >= 0.

    Returns
    -------
    ndarray of bool
        At least one second of samples must remain.
    """
    lead_in_s = _real("lead_in_s", lead_in_s, 0.0)
    t = _check_result(result).time
    mask = t >= lead_in_s - 1e-9
    if t[-1] - lead_in_s < 1.0 - 1e-9:
        raise ValueError(f"lead_in_s = {lead_in_s} s leaves less than 1 s of the run "
                         f"(it lasts {t[-1]:.3f} s)")
    return mask


# --------------------------------------------------------------------------------------------
# chassis-point kinematics (one place, see the module docstring)
# --------------------------------------------------------------------------------------------

def default_seat_point(vehicle, seat_offset=(0.0, 0.0)):
    """Design position of the seat point: the centreline at G's height plus an offset [m].

    ROADS.md 4: "the seat is a chassis point (default: the centreline at G's height; a driver's
    seat offset is a parameter)".

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (its sprung-mass CG height ``G0_z``).
    seat_offset : tuple of float
        ``(dy, dz)`` [m] added to ``(0, G0_z)`` (y toward the right wheel, z up).

    Returns
    -------
    tuple of float
        ``(y, z)`` [m] at the static design position.
    """
    dy, dz = _offset(seat_offset)
    return (dy, float(vehicle.sprung.cg[1]) + dz)


def chassis_point_motion(result, vehicle, point, exact=None):
    """Ground-frame position, velocity and acceleration of a chassis point over a run.

    MODEL.md 4.1 / Eq. 1 (or Eq. 3) for the position; its time derivatives as derived in the
    module docstring: ``X_ddot = Rc_ddot + dX/dphi phi_ddot - (X - Rc) phi_dot^2`` (exact) or
    ``Rc_ddot + dX/dphi phi_ddot`` (small-angle chassis).

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle
        The vehicle of the run (its roll centre ``Rc0``).
    point : tuple of float
        The chassis point at design ``(y, z)`` [m].
    exact : bool, optional
        Exact rotation (True) or the small-angle form (False); default: from the run's preset
        (``paper`` -> small-angle).

    Returns
    -------
    dict of ndarray
        ``y, z`` [m], ``y_dot, z_dot`` [m/s], ``y_ddot, z_ddot`` [m/s^2], ``dy_dphi, dz_dphi``
        [m/rad], one value per sample.
    """
    _check_result(result)
    x0y = _real("point[0]", point[0])
    x0z = _real("point[1]", point[1])
    exact = _exact(result, exact)
    rcy, rcz = (float(c) for c in vehicle.roll_centre)
    z_s = result["z_s"]
    phi = result["phi_s"]
    pos = chassis_point_path(x0y, x0z, rcy, rcz, np.ascontiguousarray(z_s, dtype=float),
                             np.ascontiguousarray(phi, dtype=float), bool(exact))
    y, z, dy_dphi, dz_dphi = pos.T
    phi_dot = result["phi_s_dot"]
    phi_ddot = result["phi_s_ddot"]
    w2 = phi_dot * phi_dot if exact else np.zeros_like(phi_dot)
    return {
        "y": y,
        "z": z,
        "y_dot": dy_dphi * phi_dot,
        "z_dot": result["z_s_dot"] + dz_dphi * phi_dot,
        "y_ddot": dy_dphi * phi_ddot - (y - rcy) * w2,
        "z_ddot": result["z_s_ddot"] + dz_dphi * phi_ddot - (z - rcz - z_s) * w2,
        "dy_dphi": dy_dphi,
        "dz_dphi": dz_dphi,
    }


def lateral_specific_force(y_ddot, z_ddot, roll, gravity, a_y=0.0):
    """Lateral specific force along the body's y axis ``f_y`` [m/s^2] (ROADS.md 4).

    ``f_y = (y_ddot - a_y) cos(phi_s) - (z_ddot + g) sin(phi_s)``: what a seat accelerometer
    reads. ``-a_y`` is the acceleration of the roll-plane frame (zero on a straight road).

    Parameters
    ----------
    y_ddot, z_ddot : array_like
        The point's accelerations in the roll-plane frame [m/s^2].
    roll : array_like
        Chassis roll ``phi_s`` [rad].
    gravity : float
        ``g`` [m/s^2], > 0.
    a_y : array_like or float
        The run's lateral acceleration input [m/s^2] (the model's ``a_y`` column).

    Returns
    -------
    ndarray
        ``f_y`` [m/s^2].
    """
    g = _real("gravity", gravity, 0.0, strict=True)
    y_ddot = np.asarray(y_ddot, dtype=float)
    roll = np.asarray(roll, dtype=float)
    return (y_ddot - np.asarray(a_y, dtype=float)) * np.cos(roll) - (
        np.asarray(z_ddot, dtype=float) + g) * np.sin(roll)


def seat_accelerations(result, vehicle, seat_offset=(0.0, 0.0), exact=None):
    """The three ride signals at the seat, before frequency weighting (ROADS.md 4).

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle
        The vehicle of the run.
    seat_offset : tuple of float
        ``(dy, dz)`` [m] from the centreline at G's height (:func:`default_seat_point`).
    exact : bool, optional
        Chassis kinematics (default: from the run's preset).

    Returns
    -------
    dict of ndarray
        ``vertical`` (the seat point's vertical acceleration [m/s^2]), ``lateral`` (the lateral
        specific force ``f_y`` [m/s^2]), ``roll`` (roll acceleration ``phi_s_ddot`` [rad/s^2]).
    """
    motion = chassis_point_motion(result, vehicle, default_seat_point(vehicle, seat_offset),
                                  exact)
    return {
        "vertical": motion["z_ddot"],
        "lateral": lateral_specific_force(motion["y_ddot"], motion["z_ddot"], result["phi_s"],
                                          vehicle.gravity, result["a_y"]),
        "roll": result["phi_s_ddot"].copy(),
    }


def linear_seat_coefficients(vehicle, seat_offset=(0.0, 0.0), exact=True):
    """The seat signals linearised about the static position, as sums over model outputs.

    First-order forms of :func:`seat_accelerations` at ``q = 0`` (the static equilibrium,
    MODEL.md 6): the ``phi_dot^2`` term and the products with ``phi_s`` drop out, leaving

    * vertical: ``z_ddot = z_s_ddot + (dX_z/dphi) phi_s_ddot``;
    * lateral: ``f_y = (dX_y/dphi) phi_s_ddot - g phi_s`` (``dX_y/dphi = h``, the seat's height
      above the roll centre: ROADS.md 4's ``f_y = h phi_s_ddot - g phi_s``);
    * roll: ``phi_s_ddot``.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (roll centre, CG height, gravity).
    seat_offset : tuple of float
        ``(dy, dz)`` [m] from the centreline at G's height.
    exact : bool
        Exact (True) or small-angle chassis kinematics (identical at ``q = 0``).

    Returns
    -------
    dict
        Axis (``vertical``, ``lateral``, ``roll``) -> ``{output column: coefficient}`` with the
        coefficients in [m/rad] for ``phi_s_ddot`` (vertical, lateral), [m/s^2/rad] for
        ``phi_s`` and [-] otherwise.
    """
    x0y, x0z = default_seat_point(vehicle, seat_offset)
    rcy, rcz = (float(c) for c in vehicle.roll_centre)
    _, _, dy_dphi, dz_dphi = chassis_point(x0y, x0z, rcy, rcz, 0.0, 0.0, bool(exact))
    return {
        "vertical": {"z_s_ddot": 1.0, "phi_s_ddot": float(dz_dphi)},
        "lateral": {"phi_s_ddot": float(dy_dphi), "phi_s": -float(vehicle.gravity)},
        "roll": {"phi_s_ddot": 1.0},
    }


# --------------------------------------------------------------------------------------------
# measures of plain signals
# --------------------------------------------------------------------------------------------

def rms(values):
    """Root mean square about zero, ``sqrt(mean(x^2))`` (same unit as ``values``).

    Parameters
    ----------
    values : array_like
        1-D signal, uniformly sampled.
    """
    x = _signal("values", values)
    return float(np.sqrt(np.mean(x * x)))


def dynamic_load_coefficient(tire_force, static_load):
    """Dynamic tire load coefficient ``DLC = std(F_t) / F_t,static`` [-] (ROADS.md 5).

    Parameters
    ----------
    tire_force : array_like
        Tire vertical force over time [N] (1-D, uniform sampling).
    static_load : float
        Static tire load [N], > 0.

    Returns
    -------
    float
        DLC [-] (population standard deviation, ``ddof = 0``).
    """
    f = _signal("tire_force", tire_force)
    static = _real("static_load", static_load, 0.0, strict=True)
    return float(np.std(f) / static)


def liftoff_fraction(contact):
    """Fraction of time a tire is off the ground [-] (ROADS.md 5).

    Parameters
    ----------
    contact : array_like
        Contact flag per sample (1 in contact, 0 lifted; the model's ``contact_L/R`` columns).

    Returns
    -------
    float
        Fraction of the samples with the tire lifted, in [0, 1].
    """
    c = _signal("contact", contact)
    if np.any((c != 0.0) & (c != 1.0)):
        raise ValueError("contact must hold only 0 (lifted) and 1 (in contact)")
    return float(np.mean(c == 0.0))


def travel_statistics(deflection, travel_limit_m=None):
    """Suspension travel statistics of a strut deflection signal (ROADS.md 5).

    The deflection is relative to its static value (0 at rest), compression positive
    (MODEL.md 2).

    Parameters
    ----------
    deflection : array_like
        Strut travel ``dl - dl_static`` [m] over time.
    travel_limit_m : float, optional
        Available travel (bump-stop clearance) [m], > 0.

    Returns
    -------
    dict
        ``rms_m`` (RMS about 0), ``max_m`` (largest ``|dl|``), ``compression_max_m`` (largest
        ``dl``, 0 if never compressed), ``rebound_max_m`` (largest ``-dl``, 0 if never extended);
        with a limit also ``limit_m``, ``max_over_limit`` (``max_m / limit``) and
        ``exceedance_fraction`` (fraction of samples with ``|dl| > limit``).
    """
    dl = _signal("deflection", deflection)
    out = {
        "rms_m": float(np.sqrt(np.mean(dl * dl))),
        "max_m": float(np.max(np.abs(dl))),
        "compression_max_m": float(max(0.0, np.max(dl))),
        "rebound_max_m": float(max(0.0, -np.min(dl))),
    }
    if travel_limit_m is not None:
        limit = _real("travel_limit_m", travel_limit_m, 0.0, strict=True)
        out["limit_m"] = limit
        out["max_over_limit"] = out["max_m"] / limit
        out["exceedance_fraction"] = float(np.mean(np.abs(dl) > limit))
    return out


# --------------------------------------------------------------------------------------------
# measures of a run
# --------------------------------------------------------------------------------------------

def _none_if_nan(value):
    return None if value is None or not math.isfinite(value) else float(value)


def comfort_axes(result, vehicle, lead_in_s, seat_offset=(0.0, 0.0), exact=None):
    """ISO 2631-1 measures of a run at the seat (ROADS.md 4), after the lead-in.

    Parameters
    ----------
    result : SimulationResult
        A completed run (uniform output sampling, >= 1 s after the lead-in).
    vehicle : Vehicle
        The vehicle of the run.
    lead_in_s : float
        Time discarded at the start [s].
    seat_offset : tuple of float
        ``(dy, dz)`` [m] from the centreline at G's height.
    exact : bool, optional
        Chassis kinematics (default: from the run's preset).

    Returns
    -------
    dict
        ``a_w_vertical_m_s2``, ``a_w_lateral_m_s2``, ``a_w_roll_rad_s2`` (weighted RMS),
        ``mtvv_vertical_m_s2`` ..., ``vdv_vertical_m_s1_75``, ``vdv_lateral_m_s1_75``,
        ``vdv_roll_rad_s1_75``, ``crest_factor_vertical`` ... (None for an identically zero
        signal), ``a_w_total_m_s2`` (vector total), ``comfort_reaction`` and
        ``evaluated_duration_s``.
    """
    fs = sample_rate(result)
    lead_in_mask(result, lead_in_s)  # validates the remaining duration
    signals = seat_accelerations(result, vehicle, seat_offset, exact)
    out = {}
    axes = (("vertical", "Wk", "m"), ("lateral", "Wd", "m"), ("roll", "We", "rad"))
    duration = None
    for axis, weighting, unit in axes:
        m = comfort.comfort_measures(weighting, signals[axis], fs, lead_in_s)
        out[f"a_w_{axis}_{unit}_s2"] = m["rms"]
        out[f"mtvv_{axis}_{unit}_s2"] = m["mtvv"]
        out[f"vdv_{axis}_{unit}_s1_75"] = m["vdv"]
        out[f"crest_factor_{axis}"] = _none_if_nan(m["crest_factor"])
        duration = m["duration_s"]
    out["a_w_total_m_s2"] = comfort.vector_total(0.0, out["a_w_lateral_m_s2"],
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
    vehicle : Vehicle
        The vehicle of the run (static tire loads from
        :func:`rollplane.model.static_equilibrium`).
    lead_in_s : float
        Time discarded at the start [s].
    statics : StaticEquilibrium, optional
        Precomputed statics of ``vehicle`` (saves time in sweeps).

    Returns
    -------
    dict
        ``dlc_L``, ``dlc_R`` [-], ``liftoff_fraction_L``, ``liftoff_fraction_R`` [-],
        ``static_tire_load_L_N``, ``static_tire_load_R_N``.
    """
    from .model import static_equilibrium

    mask = lead_in_mask(result, lead_in_s)
    statics = statics or static_equilibrium(vehicle)
    out = {}
    for k, side in enumerate("LR"):
        static = statics.tire_load[k]
        out[f"dlc_{side}"] = dynamic_load_coefficient(result[f"F_t{side}"][mask], static)
        out[f"liftoff_fraction_{side}"] = liftoff_fraction(result[f"contact_{side}"][mask])
        out[f"static_tire_load_{side}_N"] = float(static)
    return out


def static_strut_deflection(statics):
    """Static strut deflection ``dl_static = l_free - l_0`` per side ``(left, right)`` [m].

    The model's ``dl`` column is the spring's compression from its free length (MODEL.md 4.3),
    so at rest it holds the preload compression ``l_free - l_0``, not 0; suspension travel is
    measured from there.

    Parameters
    ----------
    statics : StaticEquilibrium
        From :func:`rollplane.model.static_equilibrium`.

    Returns
    -------
    tuple of float
        ``(left, right)`` [m].
    """
    return tuple(float(statics.spring_free_length[k] - statics.strut_length[k])
                 for k in range(2))


def travel_measures(result, vehicle, lead_in_s, travel_limit_m=None, statics=None):
    """Strut travel per side and overall after the lead-in (ROADS.md 5).

    Travel is the strut deflection relative to its static value, ``dl - dl_static``
    (:func:`static_strut_deflection`), compression (bump) positive.

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle
        The vehicle of the run (its static equilibrium).
    lead_in_s : float
        Time discarded at the start [s].
    travel_limit_m : float, optional
        Available travel from the static position (bump-stop clearance) [m], > 0. Default: the
        vehicle's ``bump_stop_clearance`` (the smaller of the two corners') if it has one.
    statics : StaticEquilibrium, optional
        Precomputed statics of ``vehicle``.

    Returns
    -------
    dict
        Per side ``travel_rms_L_m``, ``travel_max_L_m``, ``travel_compression_max_L_m``,
        ``travel_rebound_max_L_m`` (and ``_R_``); overall ``travel_rms_m`` (the larger side RMS)
        and ``travel_max_m`` (the larger side maximum). With a limit also ``travel_limit_m``,
        ``travel_max_over_limit`` and ``travel_exceedance_fraction_L/R``.
    """
    from .model import static_equilibrium

    mask = lead_in_mask(result, lead_in_s)
    statics = statics or static_equilibrium(vehicle)
    static = static_strut_deflection(statics)
    if travel_limit_m is None:
        clearances = [c.bump_stop_clearance for c in (vehicle.left, vehicle.right)
                      if c.bump_stop_clearance is not None]
        travel_limit_m = min(clearances) if clearances else None
    out = {}
    stats = {}
    for k, side in enumerate("LR"):
        s = travel_statistics(result[f"dl_{side}"][mask] - static[k], travel_limit_m)
        stats[side] = s
        out[f"travel_rms_{side}_m"] = s["rms_m"]
        out[f"travel_max_{side}_m"] = s["max_m"]
        out[f"travel_compression_max_{side}_m"] = s["compression_max_m"]
        out[f"travel_rebound_max_{side}_m"] = s["rebound_max_m"]
    out["travel_rms_m"] = max(stats["L"]["rms_m"], stats["R"]["rms_m"])
    out["travel_max_m"] = max(stats["L"]["max_m"], stats["R"]["max_m"])
    if travel_limit_m is not None:
        out["travel_limit_m"] = stats["L"]["limit_m"]
        out["travel_max_over_limit"] = out["travel_max_m"] / stats["L"]["limit_m"]
        for side in "LR":
            out[f"travel_exceedance_fraction_{side}"] = stats[side]["exceedance_fraction"]
    return out


def angle_measures(result, lead_in_s):
    """RMS camber variation per wheel, RMS roll angle and RMS NLT after the lead-in (ROADS.md 5).

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    lead_in_s : float
        Time discarded at the start [s].

    Returns
    -------
    dict
        ``camber_rms_L_deg``, ``camber_rms_R_deg``, ``roll_rms_deg`` [deg], ``nlt_rms`` [-].
    """
    mask = lead_in_mask(result, lead_in_s)
    return {
        "camber_rms_L_deg": rms(result["camber_L_deg"][mask]),
        "camber_rms_R_deg": rms(result["camber_R_deg"][mask]),
        "roll_rms_deg": rms(result["roll_deg"][mask]),
        "nlt_rms": rms(result["nlt"][mask]),
    }


def run_measures(result, vehicle, lead_in_s, *, seat_offset=(0.0, 0.0), travel_limit_m=None,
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
    seat_offset : tuple of float
        ``(dy, dz)`` [m] of the seat from the centreline at G's height.
    travel_limit_m : float, optional
        Available strut travel (bump-stop clearance) [m].
    statics : StaticEquilibrium, optional
        Precomputed statics of ``vehicle``.
    exact : bool, optional
        Chassis kinematics of the seat point (default: from the run's preset).

    Returns
    -------
    dict
        The union of :func:`comfort_axes`, :func:`tire_measures`, :func:`travel_measures` and
        :func:`angle_measures`.
    """
    from .model import static_equilibrium

    statics = statics or static_equilibrium(vehicle)
    out = comfort_axes(result, vehicle, lead_in_s, seat_offset, exact)
    out.update(tire_measures(result, vehicle, lead_in_s, statics))
    out.update(travel_measures(result, vehicle, lead_in_s, travel_limit_m, statics))
    out.update(angle_measures(result, lead_in_s))
    return out
