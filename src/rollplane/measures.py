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

Body point of the full vehicle (FULLCAR.md 2, 6)
------------------------------------------------
A body point at station ``x`` (forward of the CG), design ``(y0, z0)`` in the rear view. The roll
axis runs through the axles' roll centres, so at station ``x`` it lies at
``Ra(x) = Rc_r0 + (x + b) / L (Rc_f0 - Rc_r0)`` (``Ra(0)`` is :func:`rollplane.fullcar.roll_axis`)
and heaves by ``z_a(x) = z_s - x sin(theta_s)`` (paper preset ``z_s - x theta_s``), exactly as an
axle's roll centre does; the point rotates about it: ``(y, z) = Ra(x) + (0, z_a) + R(phi_s)(P0 -
Ra(x))``. That is the half-car's chassis point with ``z_s -> z_a(x)`` and ``Rc0 -> Ra(x)``, so the
same formula and compiled path serve both, with

    z_a_dot  = z_s_dot - x cos(theta_s) theta_s_dot,
    z_a_ddot = z_s_ddot - x cos(theta_s) theta_s_ddot + x sin(theta_s) theta_s_dot^2

(paper preset: ``z_s_dot - x theta_s_dot``, ``z_s_ddot - x theta_s_ddot``). For small angles the
vertical acceleration of a centreline point is ``z_s_ddot - x theta_s_ddot``. The body has no
longitudinal degree of freedom (FULLCAR.md 1): a point ``h0 = z0 - Ra_z(x)`` above the roll axis
moves forward by ``h0 sin(theta_s)`` as the body pitches nose down about that axis, so
``x_ddot = h0 (cos(theta_s) theta_s_ddot - sin(theta_s) theta_s_dot^2)`` (paper:
``h0 theta_s_ddot``) relative to the vehicle, whose own acceleration is the input ``a_x`` (the
d'Alembert load ``-m_s a_x`` of FULLCAR.md 5: braking ``a_x < 0``).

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

Longitudinal specific force (full vehicle)
------------------------------------------
Likewise along the body's x axis, which nose-down pitch turns to ``(cos theta_s, -sin theta_s)``
in ``(x, z)``: ``f_x = (x_ddot + a_x) cos(theta_s) - (z_ddot + g) sin(theta_s)`` (linearised
``f_x = a_x + h0 theta_s_ddot - g theta_s``): a braking car's seat reads ``a_x`` plus the tilt of
gravity into the dived body.

Measures
--------
* comfort (ROADS.md 4, :mod:`rollplane.comfort`): per axis the weighted RMS ``a_w``, MTVV (1 s),
  VDV and crest factor, for vertical (Wk on the seat's vertical acceleration), lateral (Wd on
  ``f_y``) and roll (We on ``phi_s_ddot``); the full vehicle adds longitudinal (Wd on ``f_x``)
  and pitch (We on ``theta_s_ddot``; ISO 2631-1 reports the rotational axes separately); the
  vector total with the factors 1.4 (horizontal axes; the longitudinal axis is not in a
  roll-plane model and counts as 0 there) and 1.0 (vertical); the comfort reaction for the vector
  total.
* handling and structure (ROADS.md 5): dynamic tire load coefficient
  ``DLC_k = std(F_tk) / F_tk,static`` (static loads from :func:`rollplane.model.static_equilibrium`),
  lift-off fraction of time per wheel, strut travel (deflection ``dl_k`` relative to its static
  value ``l_free - l_0``, the preload compression; compression positive) RMS and extremes, optionally against a travel limit
  (bump-stop clearance [m]), RMS camber variation per wheel, RMS roll angle, RMS NLT.
  Per-wheel keys end in the wheel's suffix: ``L``, ``R`` on the half-car, ``FL``, ``FR``, ``RL``,
  ``RR`` on the full vehicle (FULLCAR.md 6), which also has ``pitch_rms_deg``,
  ``nlt_rms_front``, ``nlt_rms_rear`` and ``llt_rms`` (instead of ``nlt_rms``).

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
    "seat_axes",
    "longitudinal_specific_force",
    "wheel_statics",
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


def _is_full(vehicle):
    return getattr(vehicle, "model", "half") == "full"


def _offset(seat_offset, full=False):
    names = ("dx", "dy", "dz") if full else ("dy", "dz")
    if seat_offset is None:
        return (0.0,) * len(names)
    try:
        values = tuple(seat_offset)
    except TypeError:
        values = ()
    if len(values) != len(names):
        raise ValueError(f"seat_offset must be ({', '.join(names)}) [m], got {seat_offset!r}")
    return tuple(_real(f"seat_offset[{i}] ({name})", v)
                 for i, (name, v) in enumerate(zip(names, values)))


def _statics(vehicle, statics):
    from .models import model_of

    return statics if statics is not None else model_of(vehicle).static_equilibrium(vehicle)


def wheel_statics(vehicle, statics=None):
    """Per wheel: ``(suffix, static tire load [N], static strut deflection [m], corner)``.

    Suffixes ``L``, ``R`` (half-car) or ``FL``, ``FR``, ``RL``, ``RR`` (full vehicle, FULLCAR.md 6);
    the deflection is :func:`static_strut_deflection`.
    """
    statics = _statics(vehicle, statics)
    if _is_full(vehicle):
        groups = [(axle.name[0].upper(), s, axle) for axle, s in zip(vehicle.axles, statics)]
    else:
        groups = [("", statics, vehicle)]
    out = []
    for prefix, s, gear in groups:
        deflection = static_strut_deflection(s)
        for k, (letter, side) in enumerate((("L", "left"), ("R", "right"))):
            out.append((prefix + letter, float(s.tire_load[k]), deflection[k], gear.corner(side)))
    return out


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

def default_seat_point(vehicle, seat_offset=None):
    """Design position of the seat point: the centreline at G's height plus an offset [m].

    ROADS.md 4: "the seat is a chassis point (default: the centreline at G's height; a driver's
    seat offset is a parameter)".

    The full vehicle's default seat is the same point at the CG station, ``(0, 0, G0_z)``.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle
        The vehicle (its sprung-mass CG height ``G0_z``).
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle; x forward of the CG)
        added to the default (y toward the right wheel, z up).

    Returns
    -------
    tuple of float
        ``(y, z)`` or ``(x, y, z)`` [m] at the static design position.
    """
    if _is_full(vehicle):
        dx, dy, dz = _offset(seat_offset, True)
        return (dx, dy, float(vehicle.sprung.cg[1]) + dz)
    dy, dz = _offset(seat_offset)
    return (dy, float(vehicle.sprung.cg[1]) + dz)


def chassis_point_motion(result, vehicle, point, exact=None):
    """Ground-frame position, velocity and acceleration of a chassis (body) point over a run.

    MODEL.md 4.1 / Eq. 1 (or Eq. 3) for the position; its time derivatives as derived in the
    module docstring: ``X_ddot = Rc_ddot + dX/dphi phi_ddot - (X - Rc) phi_dot^2`` (exact) or
    ``Rc_ddot + dX/dphi phi_ddot`` (small-angle chassis). On the full vehicle the point is a body
    point at a station and the roll centre is the roll axis there, heaving with pitch (module
    docstring, "Body point of the full vehicle").

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle or FullVehicle
        The vehicle of the run (its roll centre ``Rc0``, or the axles' roll centres).
    point : tuple of float
        The point at design: ``(y, z)`` [m] (half-car) or ``(x, y, z)`` [m] (full vehicle, x
        forward of the CG).
    exact : bool, optional
        Exact rotation (True) or the small-angle form (False); default: from the run's preset
        (``paper`` -> small-angle).

    Returns
    -------
    dict of ndarray
        ``y, z`` [m], ``y_dot, z_dot`` [m/s], ``y_ddot, z_ddot`` [m/s^2], ``dy_dphi, dz_dphi``
        [m/rad], one value per sample; the full vehicle adds ``x`` (displacement from the
        station [m]), ``x_dot`` [m/s] and ``x_ddot`` [m/s^2] relative to the vehicle.
    """
    _check_result(result)
    full = _is_full(vehicle)
    if full != ("theta_s" in result.columns):
        raise ValueError("result and vehicle: the run is not of this vehicle's model")
    if full:
        from .fullcar import roll_axis_at

        if len(point) != 3:
            raise ValueError(f"point must be (x, y, z) [m] on a full vehicle, got {point!r}")
        station = _real("point[0] (x)", point[0])
        point = point[1:]
        rcy, rcz = roll_axis_at(vehicle, station)
    elif len(point) != 2:
        raise ValueError(f"point must be (y, z) [m] on a half-car, got {point!r}")
    else:
        rcy, rcz = (float(c) for c in vehicle.roll_centre)
    x0y = _real("point (y)", point[0])
    x0z = _real("point (z)", point[1])
    exact = _exact(result, exact)
    heave, heave_dot, heave_ddot = result["z_s"], result["z_s_dot"], result["z_s_ddot"]
    if full:
        theta, theta_dot, theta_ddot = (result[n] for n in ("theta_s", "theta_s_dot",
                                                             "theta_s_ddot"))
        cos_t, sin_t = (np.cos(theta), np.sin(theta)) if exact else (1.0, theta)
        conv = sin_t * theta_dot * theta_dot if exact else 0.0
        heave = heave - station * sin_t
        heave_dot = heave_dot - station * cos_t * theta_dot
        heave_ddot = heave_ddot - station * (cos_t * theta_ddot - conv)
    pos = chassis_point_path(x0y, x0z, rcy, rcz, np.ascontiguousarray(heave, dtype=float),
                             np.ascontiguousarray(result["phi_s"], dtype=float), bool(exact))
    y, z, dy_dphi, dz_dphi = pos.T
    phi_dot = result["phi_s_dot"]
    phi_ddot = result["phi_s_ddot"]
    w2 = phi_dot * phi_dot if exact else np.zeros_like(phi_dot)
    out = {
        "y": y,
        "z": z,
        "y_dot": dy_dphi * phi_dot,
        "z_dot": heave_dot + dz_dphi * phi_dot,
        "y_ddot": dy_dphi * phi_ddot - (y - rcy) * w2,
        "z_ddot": heave_ddot + dz_dphi * phi_ddot - (z - rcz - heave) * w2,
        "dy_dphi": dy_dphi,
        "dz_dphi": dz_dphi,
    }
    if full:
        # pitch about the roll axis moves a point h0 above it forward by h0 sin(theta_s)
        h0 = x0z - rcz
        out["x"] = h0 * sin_t
        out["x_dot"] = h0 * cos_t * theta_dot
        out["x_ddot"] = h0 * (cos_t * theta_ddot - conv)
    return out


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


def longitudinal_specific_force(x_ddot, z_ddot, pitch, gravity, a_x=0.0):
    """Longitudinal specific force along the body's x axis ``f_x`` [m/s^2] (full vehicle).

    ``f_x = (x_ddot + a_x) cos(theta_s) - (z_ddot + g) sin(theta_s)`` (module docstring): the
    point's acceleration relative to the vehicle plus the vehicle's own ``a_x``, minus gravity,
    along the nose-down-pitched x axis.

    Parameters
    ----------
    x_ddot, z_ddot : array_like
        The point's longitudinal (relative to the vehicle) and vertical accelerations [m/s^2].
    pitch : array_like
        Pitch ``theta_s`` [rad], nose down positive.
    gravity : float
        ``g`` [m/s^2], > 0.
    a_x : array_like or float
        The run's longitudinal acceleration input [m/s^2] (the model's ``a_x`` column).
    """
    g = _real("gravity", gravity, 0.0, strict=True)
    pitch = np.asarray(pitch, dtype=float)
    return (np.asarray(x_ddot, dtype=float) + np.asarray(a_x, dtype=float)) * np.cos(pitch) - (
        np.asarray(z_ddot, dtype=float) + g) * np.sin(pitch)


#: The seat axes of each model: axis -> (ISO 2631-1 weighting, unit of the key names).
SEAT_AXES = {"half": {"vertical": ("Wk", "m"), "lateral": ("Wd", "m"), "roll": ("We", "rad")},
             "full": {"vertical": ("Wk", "m"), "lateral": ("Wd", "m"),
                      "longitudinal": ("Wd", "m"), "roll": ("We", "rad"),
                      "pitch": ("We", "rad")}}


def seat_axes(vehicle):
    """The seat axes of the vehicle's model: ``{axis: (weighting, unit)}`` (:data:`SEAT_AXES`)."""
    return SEAT_AXES["full" if _is_full(vehicle) else "half"]


def seat_accelerations(result, vehicle, seat_offset=None, exact=None):
    """The ride signals at the seat, before frequency weighting (ROADS.md 4).

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle or FullVehicle
        The vehicle of the run.
    seat_offset : tuple of float, optional
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) from the default seat
        (:func:`default_seat_point`); default none.
    exact : bool, optional
        Chassis kinematics (default: from the run's preset).

    Returns
    -------
    dict of ndarray
        ``vertical`` (the seat point's vertical acceleration [m/s^2]), ``lateral`` (the lateral
        specific force ``f_y`` [m/s^2]), ``roll`` (roll acceleration ``phi_s_ddot`` [rad/s^2]);
        the full vehicle adds ``longitudinal`` (``f_x`` [m/s^2]) and ``pitch``
        (``theta_s_ddot`` [rad/s^2]).
    """
    motion = chassis_point_motion(result, vehicle, default_seat_point(vehicle, seat_offset),
                                  exact)
    out = {
        "vertical": motion["z_ddot"],
        "lateral": lateral_specific_force(motion["y_ddot"], motion["z_ddot"], result["phi_s"],
                                          vehicle.gravity, result["a_y"]),
        "roll": result["phi_s_ddot"].copy(),
    }
    if _is_full(vehicle):
        out["longitudinal"] = longitudinal_specific_force(
            motion["x_ddot"], motion["z_ddot"], result["theta_s"], vehicle.gravity,
            result["a_x"])
        out["pitch"] = result["theta_s_ddot"].copy()
    return out


def linear_seat_coefficients(vehicle, seat_offset=None, exact=True):
    """The seat signals linearised about the static position, as sums over model outputs.

    First-order forms of :func:`seat_accelerations` at ``q = 0`` (the static equilibrium,
    MODEL.md 6): the ``phi_dot^2`` term and the products with ``phi_s`` drop out, leaving

    * vertical: ``z_ddot = z_s_ddot + (dX_z/dphi) phi_s_ddot``;
    * lateral: ``f_y = (dX_y/dphi) phi_s_ddot - g phi_s`` (``dX_y/dphi = h``, the seat's height
      above the roll centre: ROADS.md 4's ``f_y = h phi_s_ddot - g phi_s``);
    * roll: ``phi_s_ddot``.

    On the full vehicle (module docstring, "Body point of the full vehicle") the point at station
    ``x`` heaves with the roll axis there, ``z_a_ddot = z_s_ddot - x theta_s_ddot`` to first
    order, and rotates about ``Ra(x)`` in roll, so

    * vertical: ``z_ddot = z_s_ddot - x theta_s_ddot + (dX_z/dphi) phi_s_ddot`` (for a point
      ``y`` off the roll axis ``dX_z/dphi = -y``: ``z_s_ddot - x theta_s_ddot - y phi_s_ddot``);
    * lateral: as above with the roll axis at ``x``;
    * longitudinal: ``f_x = h0 theta_s_ddot - g theta_s`` (``h0`` the height above the roll axis;
      the input ``a_x`` is zero on a straight road at constant speed);
    * roll: ``phi_s_ddot``; pitch: ``theta_s_ddot``.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle
        The vehicle (roll centre or roll axis, CG height, gravity).
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) from the default seat
        (:func:`default_seat_point`).
    exact : bool
        Exact (True) or small-angle chassis kinematics (identical at ``q = 0``).

    Returns
    -------
    dict
        Axis (``vertical``, ``lateral``, ``roll``; full vehicle also ``longitudinal``,
        ``pitch``: :func:`seat_axes`) -> ``{output column: coefficient}`` with the coefficients
        in [m/rad] for ``phi_s_ddot``, ``theta_s_ddot`` (vertical, lateral, longitudinal),
        [m/s^2/rad] for ``phi_s``, ``theta_s`` and [-] otherwise.
    """
    point = default_seat_point(vehicle, seat_offset)
    full = _is_full(vehicle)
    if full:
        from .fullcar import roll_axis_at

        station, x0y, x0z = point
        rcy, rcz = roll_axis_at(vehicle, station)
    else:
        x0y, x0z = point
        rcy, rcz = (float(c) for c in vehicle.roll_centre)
    _, _, dy_dphi, dz_dphi = chassis_point(x0y, x0z, rcy, rcz, 0.0, 0.0, bool(exact))
    g = float(vehicle.gravity)
    out = {
        "vertical": {"z_s_ddot": 1.0, "phi_s_ddot": float(dz_dphi)},
        "lateral": {"phi_s_ddot": float(dy_dphi), "phi_s": -g},
        "roll": {"phi_s_ddot": 1.0},
    }
    if full:
        out["vertical"]["theta_s_ddot"] = -float(station)
        out["longitudinal"] = {"theta_s_ddot": float(x0z - rcz), "theta_s": -g}
        out["pitch"] = {"theta_s_ddot": 1.0}
    return out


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
