"""Linkage poses of a run, for the explorer's animated rear view.

Every point comes from the project's kinematics: the hard points of each corner at the simulated
generalized coordinates ``q = (z_s, phi_s, z_uL, z_uR)`` of a sample are
:func:`rollplane.studies.kinematic_curves.linkage_points` (spindle pose by
:func:`rollplane.kinematics.spindle_pose`, chassis points by
:func:`rollplane.kinematics.chassis_point`, MODEL.md 4); this module only arranges them into
shapes (chassis, arms, spindles, struts, tires, anti-roll-bar levers, road) drawn to scale in the
rear view of MODEL.md 2 (``y`` toward the right wheel, ``z`` up, metres).

An exaggeration factor ``k`` multiplies the motion from the static design pose (``q`` and the
road heights) before the linkage is assembled: at ``k = 1`` (the default) the drawing is the
simulated pose itself.

A full vehicle (FULLCAR.md 2) is drawn one axle at a time: each axle is the half-car's axle in its
own transverse plane, at the heave ``z_a`` of its roll centre (the result's ``z_front`` or
``z_rear``) and the body roll ``phi_s``, with the corners' columns of that axle (``z_uFL``, ...);
the CG, projected on the rear view, turns about the roll axis at its own station.
"""
from __future__ import annotations

import math

from .. import kinematics as kin
from ..models.halfcar import side_geometries
from ..plots.kinematics import DRAWN_TIRE_WIDTH
from ..studies.kinematic_curves import AssemblyError, linkage_points

SIDES = ("left", "right")
ROAD_HALF_WIDTH = 1.3      # [m], how far the road is drawn from the centreline
ROAD_DEPTH = 0.12          # [m], thickness of the drawn road band below the lowest point
GROUND_FLAT = 0.25         # [m], flat road drawn on each side of a contact patch


AXLE_PREFIX = {"front": "F", "rear": "R"}


def geometries(vehicle, axle=None):
    """``{"left": geo, "right": geo, "cg": (y, z), "cg_pivot": (y, z), ...}`` of a vehicle: the
    corners' geometry arrays (:func:`rollplane.models.halfcar.side_geometries`), the sprung-mass CG at
    design and the point it turns about (the half-car's roll centre; a full vehicle's roll axis
    at the CG station, :func:`rollplane.models.fullcar.roll_axis`) [m].

    ``axle`` (``"front"``, ``"rear"``; default front) chooses the axle of a full vehicle; the
    entry ``"columns"`` names the result columns of the drawn axle.
    """
    if vehicle.model == "full":
        from ..models.fullcar import roll_axis

        axle = axle or "front"
        left, right = side_geometries(vehicle.axle(axle))
        k = AXLE_PREFIX[axle]
        columns = (f"z_{axle}", "phi_s", f"z_u{k}L", f"z_u{k}R", f"z_0{k}L", f"z_0{k}R")
        pivot = tuple(float(v) for v in roll_axis(vehicle))
    else:
        if axle is not None:
            raise ValueError(f"axle {axle!r}: a half-car has one axle")
        left, right = side_geometries(vehicle)
        columns = ("z_s", "phi_s", "z_uL", "z_uR", "z_0L", "z_0R")
        pivot = (float(left[kin.GEO_RC0Y]), float(left[kin.GEO_RC0Z]))
    return {"left": left, "right": right, "cg": tuple(vehicle.sprung.cg), "cg_pivot": pivot,
            "columns": columns}


def sample_pose(geos, q, road_heights, exact=True, exaggeration=1.0, z_cg=None):
    """Both corners at one sample.

    Parameters
    ----------
    geos : dict
        :func:`geometries`.
    q : tuple of float
        ``(z_s, phi_s, z_uL, z_uR)`` [m, rad, m, m] (the result columns of the same names).
    road_heights : tuple of float
        Road elevation under the left and right wheel ``(z_0L, z_0R)`` [m].
    exact : bool
        Exact (``exact`` preset) or linearized (``paper`` preset) kinematics.
    exaggeration : float
        Factor on the motion from the design pose [-], >= 1.
    z_cg : float, optional
        Heave of the CG's pivot [m] where it is not the drawn axle's (a full vehicle's ``z_s``);
        default ``q[0]``.

    Returns
    -------
    dict
        ``"left"``, ``"right"``: :func:`~rollplane.studies.kinematic_curves.linkage_points`;
        ``"road"``: ``(z_0L, z_0R)`` [m] (exaggerated like the motion); ``"cg"``: the
        sprung-mass CG (Eq. 1/3, a chassis point); ``"roll_centre"``: the kinematic roll centre
        (instant-centre method, MODEL.md 3.2), None where it does not exist (parallel force
        lines) [m].

    Raises
    ------
    AssemblyError
        Where the (exaggerated) pose cannot assemble.
    """
    if not (math.isfinite(exaggeration) and exaggeration >= 1.0):
        raise ValueError(f"exaggeration must be a finite number >= 1, got {exaggeration!r}")
    z_s, phi_s, z_ul, z_ur = (exaggeration * float(x) for x in q)
    pose = {"left": linkage_points(geos["left"], z_s, phi_s, z_ul, exact),
            "right": linkage_points(geos["right"], z_s, phi_s, z_ur, exact)}
    pose["road"] = tuple(exaggeration * float(z) for z in road_heights)
    z_g = z_s if z_cg is None else exaggeration * float(z_cg)
    pivot = geos.get("cg_pivot") or (geos["left"][kin.GEO_RC0Y], geos["left"][kin.GEO_RC0Z])
    pose["cg"] = kin.chassis_point(geos["cg"][0], geos["cg"][1], pivot[0], pivot[1], z_g, phi_s,
                                   exact)[:2]
    try:
        pose["roll_centre"] = kin.kinematic_roll_centre(geos["left"], geos["right"], z_s, phi_s,
                                                        z_ul, z_ur, exact)
    except ValueError:   # parallel arms or force lines: no finite roll centre to draw
        pose["roll_centre"] = None
    return pose


def result_pose(result, index, geos, exact=True, exaggeration=1.0):
    """:func:`sample_pose` at sample ``index`` of a
    :class:`~rollplane.results.SimulationResult` (the axle of ``geos``: :func:`geometries`)."""
    names = geos.get("columns") or ("z_s", "phi_s", "z_uL", "z_uR", "z_0L", "z_0R")
    q = tuple(result[name][index] for name in names[:4])
    road = (result[names[4]][index], result[names[5]][index])
    z_cg = result["z_s"][index] if names[0] != "z_s" else None
    return sample_pose(geos, q, road, exact, exaggeration, z_cg=z_cg)


def _tire_outline(points, width=DRAWN_TIRE_WIDTH):
    """Corners of the tire's rear-view rectangle (radius ``R``, schematic width), turned by the
    spindle angle ``phi`` with ``R(phi)`` of MODEL.md 2."""
    c_y, c_z = points["C"]
    radius, phi = points["radius"], points["phi"]
    c, s = math.cos(phi), math.sin(phi)
    half = width / 2.0
    corners = ((-half, -radius), (half, -radius), (half, radius), (-half, radius))
    return ([c_y + c * y + s * z for y, z in corners], [c_z - s * y + c * z for y, z in corners])


def drawing(pose):
    """The shapes of a pose as column data for the rear-view plot.

    Parameters
    ----------
    pose : dict
        :func:`sample_pose`.

    Returns
    -------
    dict
        name -> columns: ``chassis`` (``y``, ``z``: one polygon O-M-B of both sides),
        ``tires``, ``spindles`` (``ys``, ``zs``: one polygon per side), ``arms`` (upper M-N and
        lower O-P of each side), ``struts`` (B-A), ``arb`` (anti-roll-bar levers Tc-Ts),
        ``joints`` (``y``, ``z`` of every hard point), ``road`` (``y``, ``z``: the road band in
        cross-section), ``wheel_planes`` (centre line of each wheel), ``cg`` and
        ``roll_centre`` (one point each; none where there is no roll centre) [m].
    """
    left, right = pose["left"], pose["right"]
    chassis = [left["O"], left["M"], left["B"], right["B"], right["M"], right["O"]]
    tires = [_tire_outline(p) for p in (left, right)]

    def lines(pairs):
        return {"ys": [[p[a][0], p[b][0]] for p in (left, right) for a, b in pairs],
                "zs": [[p[a][1], p[b][1]] for p in (left, right) for a, b in pairs]}

    planes = {"ys": [], "zs": []}
    for p in (left, right):
        c_y, c_z = p["C"]
        r, phi = p["radius"], p["phi"]
        planes["ys"].append([c_y + r * math.sin(phi), c_y - r * math.sin(phi)])
        planes["zs"].append([c_z + r * math.cos(phi), c_z - r * math.cos(phi)])
    z_left, z_right = pose["road"]
    y_left, y_right = left["patch"][0], right["patch"][0]
    bottom = min(z_left, z_right, 0.0) - ROAD_DEPTH
    road_y = [-ROAD_HALF_WIDTH, y_left + GROUND_FLAT, y_right - GROUND_FLAT, ROAD_HALF_WIDTH,
              ROAD_HALF_WIDTH, -ROAD_HALF_WIDTH]
    road_z = [z_left, z_left, z_right, z_right, bottom, bottom]
    names = ("C", "N", "P", "M", "O", "B", "A", "Tc", "Ts")
    return {
        "chassis": {"y": [pt[0] for pt in chassis], "z": [pt[1] for pt in chassis]},
        "tires": {"ys": [t[0] for t in tires], "zs": [t[1] for t in tires]},
        "spindles": {"ys": [[p["N"][0], p["P"][0], p["C"][0]] for p in (left, right)],
                     "zs": [[p["N"][1], p["P"][1], p["C"][1]] for p in (left, right)]},
        "arms": lines((("M", "N"), ("O", "P"))),
        "struts": lines((("B", "A"),)),
        "arb": lines((("Tc", "Ts"),)),
        "joints": {"y": [p[n][0] for p in (left, right) for n in names],
                   "z": [p[n][1] for p in (left, right) for n in names]},
        "road": {"y": road_y, "z": road_z},
        "wheel_planes": planes,
        "cg": {"y": [pose["cg"][0]], "z": [pose["cg"][1]]},
        "roll_centre": ({"y": [pose["roll_centre"][0]], "z": [pose["roll_centre"][1]]}
                        if pose["roll_centre"] is not None else {"y": [], "z": []}),
    }


__all__ = ["AssemblyError", "geometries", "sample_pose", "result_pose", "drawing", "SIDES"]
