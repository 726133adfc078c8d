"""The seat point: a chassis (body) point's motion and what a seat accelerometer reads.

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
``Ra(x) = Rc_r0 + (x + b) / L (Rc_f0 - Rc_r0)`` (``Ra(0)`` is :func:`rollplane.models.fullcar.roll_axis`)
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
"""
from __future__ import annotations

import numpy as np

from ..kinematics import chassis_point, chassis_point_path
from ._common import _check_result, _exact, _is_full, _offset, _real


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
        from ..models.fullcar import roll_axis_at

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
        from ..models.fullcar import roll_axis_at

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
