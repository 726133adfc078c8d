"""Kinematic curves of the double-wishbone suspension: bump/rebound and roll sweeps.

Chassis engineers judge a suspension by its kinematic curves before any dynamics. This study
evaluates them from the same functions the dynamic model uses (:mod:`rollplane.kinematics`,
MODEL.md 4; :func:`rollplane.models.halfcar.side_geometries`), with exact and linearized (the ``paper``
preset, MODEL.md 4.2 Eq. 4) kinematics side by side:

- bump/rebound sweep of one wheel, chassis fixed (``q = [0, 0, 0, z_u]`` for the right wheel):
  camber (SAE), wheel-centre and contact-patch lateral shift, strut length and motion ratio
  ``-dl/dz_u``, anti-roll-bar lever rotation (MODEL.md 4.4), kingpin inclination and scrub radius;
  and, as a heave sweep (chassis lowered by the travel, both wheels at design), the kinematic roll
  centre height;
- roll sweep, chassis rolled about the design roll centre with both wheel centres at design height
  (``q = [0, phi, 0, 0]``): camber of both wheels to the ground and to the body, the kinematic roll
  centre (instant-centre method, MODEL.md 3.2) and the anti-roll-bar twist;
- the design-point values (:func:`design_summary`), and the positions of every hard point at a
  pose, for drawings (:func:`linkage_points`, :func:`axle_pose`).

Conventions (MODEL.md 2): rear view, ``y`` toward the right wheel, ``z`` up; roll positive right
side down; camber SAE (top of the wheel outward positive). Lateral shifts are in the vehicle frame
(``y_u = C_y - C0_y``, positive toward +y, i.e. outward for the right wheel). Kingpin axis (front
view): the line through the ball joints N and P; kingpin inclination is its angle from the vertical,
positive with the top inboard. Scrub radius: lateral distance, on the wheel's ground plane, from the
point where the kingpin axis meets the ground to the contact-patch centre, positive (SAE) when the
axis meets the ground inboard of the patch. Contact-patch centre: ``(C_y - R sin(phi), C_z - R)``
(exact) or ``(C_y - R phi, C_z - R)`` (linearized), the lateral position of MODEL.md 4.2 on the
ground under that wheel.

All functions take SI inputs (m, rad) unless a name says otherwise; tables have their unit in each
column name (``_mm``, ``_deg``, ``_m``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from .. import kinematics as kin
from ..models.corner import side_geometries

SIDES = ("left", "right")
SIDE_SUFFIX = {"left": "L", "right": "R"}
# outward direction of each side in y (the right wheel is on +y, MODEL.md 2)
OUTWARD = {"left": -1.0, "right": 1.0}
MODES = (("exact", True), ("linear", False))
# central-difference step for the design-point roll-centre migration rates [rad] and [m]
_ROLL_STEP = 1e-4
_HEAVE_STEP = 1e-4
_BISECTION_STEPS = 40


class AssemblyError(ValueError):
    """The linkage cannot assemble at a requested pose (the message names the pose)."""


@dataclass(frozen=True)
class KinematicCurves:
    """Everything ``rollplane kinematics`` writes.

    Attributes
    ----------
    bump : pandas.DataFrame
        Bump/rebound sweep of the right wheel (:func:`bump_sweep`).
    roll : pandas.DataFrame
        Roll sweep (:func:`roll_sweep`).
    summary : dict
        Design-point values (:func:`design_summary`).
    poses : dict
        Hard-point positions for the drawings: ``"corner"`` maps ``"rebound"``, ``"design"``,
        ``"bump"`` to :func:`linkage_points` of the right corner (chassis fixed) and ``"axle"``
        maps ``"design"`` and ``"rolled"`` to :func:`axle_pose`.
    """

    bump: pd.DataFrame
    roll: pd.DataFrame
    summary: dict
    poses: dict = field(repr=False)

    def to_pandas(self):
        """The two sweeps, ``{"bump": DataFrame, "roll": DataFrame}`` (copies; units in each
        column name and in ``attrs['units']``)."""
        return {"bump": _with_units(self.bump), "roll": _with_units(self.roll)}


# the unit of a sweep column, by the end of its name
_UNIT_SUFFIXES = (("_mm", "mm"), ("_deg", "deg"), ("_m", "m"), ("_rad", "rad"))


def _with_units(frame):
    frame = frame.copy()
    frame.attrs["units"] = {name: next((unit for end, unit in _UNIT_SUFFIXES
                                        if name.endswith(end)), "-") for name in frame.columns}
    return frame


# --- poses ------------------------------------------------------------------------------------

def _geometries(vehicle):
    left, right = side_geometries(vehicle)
    return {"left": left, "right": right}


def _pose_text(z_s, phi_s, z_u):
    return (f"z_s = {z_s * 1e3:+.1f} mm, roll = {math.degrees(phi_s):+.2f} deg, "
            f"wheel travel = {z_u * 1e3:+.1f} mm")


def linkage_points(geo, z_s=0.0, phi_s=0.0, z_u=0.0, exact=True):
    """Positions of every hard point of one corner at a pose.

    The spindle joints N, P and chassis pivots M, O come from :func:`rollplane.kinematics.spindle_pose`
    (Eq. 2/4 of the paper), the other chassis points from
    :func:`rollplane.kinematics.chassis_point` (Eq. 1/3); the points on the lower arm follow
    MODEL.md 3.2 (``A = O + r_OA (P - O)``, ``Ts = O + r_OTs (P - O)``).

    Parameters
    ----------
    geo : ndarray
        One side's geometry array (:func:`rollplane.kinematics.side_geometry`).
    z_s : float
        Roll-centre vertical displacement [m].
    phi_s : float
        Chassis roll [rad], positive right side down.
    z_u : float
        This wheel centre's vertical displacement from design [m].
    exact : bool
        Exact (True) or linearized (False, the ``paper`` preset) kinematics.

    Returns
    -------
    dict
        ``(y, z)`` tuples [m] for ``C`` (wheel centre), ``N``, ``P`` (upper, lower ball joints),
        ``M``, ``O`` (upper, lower arm chassis pivots), ``B`` (strut upper mount), ``A`` (strut
        lower mount), ``Tc`` (anti-roll-bar chassis mount), ``Ts`` (anti-roll-bar link point),
        ``Rc`` (the model's roll-centre point), ``patch`` (contact-patch centre on the wheel's
        ground plane, see the module notes); and ``phi`` [rad], the spindle angle, and
        ``radius`` [m], the tire radius.

    Raises
    ------
    AssemblyError
        Where the linkage cannot assemble.
    """
    out = kin.spindle_pose(geo, z_s, phi_s, z_u, exact)
    if out[0] != kin.OK:
        raise AssemblyError(f"the linkage cannot assemble at {_pose_text(z_s, phi_s, z_u)} "
                            f"({'exact' if exact else 'linearized'} kinematics)")
    c_y, phi, n_y, n_z, p_y, p_z, m_y, m_z, o_y, o_z = out[1:11]
    rc = (geo[kin.GEO_RC0Y], geo[kin.GEO_RC0Z])
    b_y, b_z = kin.chassis_point(geo[kin.GEO_B0Y], geo[kin.GEO_B0Z], rc[0], rc[1], z_s, phi_s,
                                 exact)[:2]
    tc_y, tc_z = kin.chassis_point(geo[kin.GEO_TC0Y], geo[kin.GEO_TC0Z], rc[0], rc[1], z_s, phi_s,
                                   exact)[:2]
    r_oa = geo[kin.GEO_RATIO_OA]
    r_ots = geo[kin.GEO_RATIO_OTS]
    radius = geo[kin.GEO_TIRE_RADIUS]
    c_z = geo[kin.GEO_C0Z] + z_u
    # the contact-patch lateral position of MODEL.md 4.2, on the ground under this wheel
    patch_y = c_y - radius * (math.sin(phi) if exact else phi)
    return {
        "C": (c_y, c_z), "N": (n_y, n_z), "P": (p_y, p_z), "M": (m_y, m_z), "O": (o_y, o_z),
        "B": (b_y, b_z), "Tc": (tc_y, tc_z),
        "A": (o_y + r_oa * (p_y - o_y), o_z + r_oa * (p_z - o_z)),
        "Ts": (o_y + r_ots * (p_y - o_y), o_z + r_ots * (p_z - o_z)),
        "Rc": (rc[0], rc[1] + z_s),
        "patch": (patch_y, c_z - radius),
        "phi": phi, "radius": radius,
    }


def kingpin_geometry(points, side):
    """Kingpin inclination and scrub radius of one corner from its pose.

    Parameters
    ----------
    points : dict
        :func:`linkage_points` of the corner.
    side : {"left", "right"}
        Which corner (sets the outward direction).

    Returns
    -------
    kingpin_inclination : float
        Angle of the line N-P from the vertical [rad], positive with the top inboard.
    scrub_radius : float
        Lateral distance on the wheel's ground plane from where the kingpin axis meets it to the
        contact-patch centre [m], positive (SAE) when the axis meets the ground inboard of the
        patch.
    """
    outward = OUTWARD[side]
    n_y, n_z = points["N"]
    p_y, p_z = points["P"]
    patch_y, ground_z = points["patch"]
    inclination = math.atan2(outward * (p_y - n_y), n_z - p_z)
    # the line N-P extended down to the ground plane z = ground_z
    axis_y = p_y + (p_y - n_y) * (p_z - ground_z) / (n_z - p_z)
    return inclination, outward * (patch_y - axis_y)


def axle_pose(vehicle, z_s=0.0, phi_s=0.0, z_u_left=0.0, z_u_right=0.0, exact=True):
    """Both corners, the instant centres and the kinematic roll centre at a pose ``q``.

    Parameters
    ----------
    vehicle : Vehicle
    z_s, phi_s, z_u_left, z_u_right : float
        The generalized coordinates ``q`` of MODEL.md 1 [m, rad, m, m].
    exact : bool
        Exact (True) or linearized (False) kinematics.

    Returns
    -------
    dict
        ``"left"``, ``"right"``: :func:`linkage_points`; ``"instant_centres"``: ``{"left": (y, z),
        "right": (y, z)}`` [m] (None where the arms are parallel); ``"roll_centre"``: the kinematic
        roll centre ``(y, z)`` [m] (:func:`rollplane.kinematics.kinematic_roll_centre`);
        ``"cg"``: the sprung-mass centre of gravity ``(y, z)`` [m]; ``"q"``: the pose.
    """
    geos = _geometries(vehicle)
    pose = {"q": (z_s, phi_s, z_u_left, z_u_right)}
    centres = {}
    for side, z_u in (("left", z_u_left), ("right", z_u_right)):
        pose[side] = linkage_points(geos[side], z_s, phi_s, z_u, exact)
        try:
            centres[side] = kin.instant_centre(geos[side], z_s, phi_s, z_u, exact)
        except ValueError:
            centres[side] = None  # parallel arms: the instant centre is at infinity
    pose["instant_centres"] = centres
    pose["roll_centre"] = _roll_centre(geos, z_s, phi_s, z_u_left, z_u_right, exact)
    rc0 = vehicle.roll_centre
    pose["cg"] = kin.chassis_point(vehicle.sprung.cg[0], vehicle.sprung.cg[1], rc0[0], rc0[1],
                                   z_s, phi_s, exact)[:2]
    return pose


def _roll_centre(geos, z_s, phi_s, z_u_left, z_u_right, exact):
    try:
        return kin.kinematic_roll_centre(geos["left"], geos["right"], z_s, phi_s, z_u_left,
                                         z_u_right, exact)
    except ValueError as exc:
        raise AssemblyError(f"no kinematic roll centre at {_pose_text(z_s, phi_s, 0.0)}: "
                            f"{exc}") from None


# --- one corner at one pose ---------------------------------------------------------------------

def corner_state(geo, side, z_s, phi_s, z_u, exact):
    """The kinematic quantities of one corner at a pose (SI units).

    Parameters
    ----------
    geo : ndarray
        The side's geometry array.
    side : {"left", "right"}
        Which corner (sets the SAE camber sign, MODEL.md 2).
    z_s, phi_s, z_u : float
        Roll-centre heave [m], chassis roll [rad], wheel travel [m].
    exact : bool
        Exact or linearized kinematics.

    Returns
    -------
    dict
        ``spindle_angle`` [rad], ``camber`` (SAE, to the ground) [rad], ``wheel_centre_shift``
        ``y_u`` [m], ``contact_patch_shift`` ``s`` [m], ``strut_length`` [m], ``motion_ratio``
        ``-dl/dz_u`` [-], ``arb_lever_height`` ``Ts_z - Tc_z`` [m], ``kingpin_inclination`` [rad],
        ``scrub_radius`` [m], and the derivatives ``dphi_dzu`` [rad/m], ``dphi_dphis`` [-],
        ``dCy_dzu``, ``ds_dzu`` [-], ``dl_dzu`` [-], ``dhT_dzu`` [-].

    Raises
    ------
    AssemblyError
        Where the linkage cannot assemble.
    """
    out = kin.side_kinematics(geo, z_s, phi_s, z_u, 0.0, 0.0, 0.0, exact)
    if out[0] != kin.OK:
        raise AssemblyError(f"the {side} linkage cannot assemble at "
                            f"{_pose_text(z_s, phi_s, z_u)} "
                            f"({'exact' if exact else 'linearized'} kinematics)")
    (_, c_y, phi, _, _, dcy_dzu, _, dphi_dphis, dphi_dzu, length, _, _, dl_dzu, h_t, _, _,
     dht_dzu, s, _, _, ds_dzu) = out[:21]
    points = linkage_points(geo, z_s, phi_s, z_u, exact)
    inclination, scrub = kingpin_geometry(points, side)
    sae = OUTWARD[side]  # camber_R = phi_R, camber_L = -phi_L
    return {
        "spindle_angle": phi, "camber": sae * phi,
        "wheel_centre_shift": c_y - geo[kin.GEO_C0Y], "contact_patch_shift": s,
        "strut_length": length, "motion_ratio": -dl_dzu, "arb_lever_height": h_t,
        "kingpin_inclination": inclination, "scrub_radius": scrub,
        "dphi_dzu": dphi_dzu, "dphi_dphis": dphi_dphis, "dCy_dzu": dcy_dzu, "ds_dzu": ds_dzu,
        "dl_dzu": dl_dzu, "dhT_dzu": dht_dzu,
    }


def _assembles(geo, z_s, phi_s, z_u, exact):
    return kin.spindle_pose(geo, z_s, phi_s, z_u, exact)[0] == kin.OK


def _check_assembly(geo, values, pose_of, exact, what, unit, scale, where):
    """Raise :class:`AssemblyError` naming the value closest to design where assembly fails.

    ``values`` are the sweep values (travel [m] or roll [rad]); ``pose_of(value)`` gives
    ``(z_s, phi_s, z_u)``. The limit between the last assembling value (toward design, where the
    linkage always assembles) and the failing one is found by bisection, for the message.
    """
    values = np.asarray(values, dtype=float)
    failing = [v for v in values if not _assembles(geo, *pose_of(v), exact)]
    if not failing:
        return
    first = min(failing, key=abs)
    good = 0.0
    same_side = [v for v in values if v * first > 0 and abs(v) < abs(first)]
    if same_side:
        good = max(same_side, key=abs)
    bad = first
    for _ in range(_BISECTION_STEPS):
        middle = 0.5 * (good + bad)
        if _assembles(geo, *pose_of(middle), exact):
            good = middle
        else:
            bad = middle
    mode = "exact" if exact else "linearized"
    # the limit is printed truncated toward design, so that the printed value still assembles
    good = math.copysign(math.floor(abs(good) * scale * 10.0) / 10.0, good) / scale
    raise AssemblyError(
        f"{where}: the linkage cannot assemble at a {what} of {first * scale:+.1f} {unit} "
        f"({mode} kinematics; it assembles up to about {good * scale:+.1f} {unit}): the arms "
        f"cannot reach that pose; reduce the requested {what} range")


# --- sweeps --------------------------------------------------------------------------------------

def _as_sweep(values, name):
    values = np.asarray(values, dtype=float).reshape(-1)
    if values.size < 2:
        raise ValueError(f"{name}: need at least two values, got {values.size}")
    if not np.all(np.isfinite(values)):
        raise ValueError(f"{name}: values must be finite")
    if np.any(np.diff(values) <= 0):
        raise ValueError(f"{name}: values must be strictly increasing")
    return values


def bump_sweep(vehicle, travel, side="right"):
    """Bump/rebound sweep of one wheel with the chassis fixed, exact and linearized.

    Pose ``q`` with ``z_s = phi_s = 0``, the other wheel at design and this wheel's centre at
    ``z_u = travel`` (positive up: bump). The roll-centre column is a heave sweep instead: the
    chassis lowered by ``travel`` with both wheels at design (``q = [-travel, 0, 0, 0]``), i.e. both
    wheels moved up by ``travel`` relative to the body, with the ground under the tires.

    Parameters
    ----------
    vehicle : Vehicle
    travel : array_like
        Wheel travel values [m], strictly increasing (positive: bump).
    side : {"left", "right"}
        The wheel swept (default the right one, as in MODEL.md 3.2's check values).

    Returns
    -------
    pandas.DataFrame
        Columns ``travel_mm`` and, for ``exact`` and ``linear``: ``camber_<mode>_deg`` (SAE),
        ``wheel_centre_shift_<mode>_mm``, ``contact_patch_shift_<mode>_mm``,
        ``strut_length_<mode>_m``, ``motion_ratio_<mode>`` (``-dl/dz_u``),
        ``arb_lever_rotation_<mode>_deg`` (lever height change / ``L_T``, MODEL.md 4.4),
        ``kingpin_inclination_<mode>_deg``, ``scrub_radius_<mode>_mm``; and
        ``roll_centre_height_heave_exact_m``, ``roll_centre_y_heave_exact_m``.

    Raises
    ------
    AssemblyError
        Naming the travel where the linkage cannot assemble.
    """
    if side not in SIDES:
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    travel = _as_sweep(travel, "travel")
    geos = _geometries(vehicle)
    geo = geos[side]
    lever = vehicle.anti_roll_bar.lever_length
    where = f"{side} wheel bump/rebound sweep (chassis fixed)"
    for _, exact in MODES:
        _check_assembly(geo, travel, lambda t: (0.0, 0.0, t), exact, "wheel travel", "mm", 1e3,
                        where)
    # heave: the chassis moves down by the travel, both wheels on the ground at design
    for side_name in SIDES:
        _check_assembly(geos[side_name], travel, lambda t: (-t, 0.0, 0.0), True, "heave travel",
                        "mm", 1e3, f"{side_name} linkage in heave (both wheels)")
    columns = {"travel_mm": travel * 1e3}
    for mode, exact in MODES:
        design = corner_state(geo, side, 0.0, 0.0, 0.0, exact)
        states = [corner_state(geo, side, 0.0, 0.0, t, exact) for t in travel]
        columns[f"camber_{mode}_deg"] = np.degrees([s["camber"] for s in states])
        columns[f"wheel_centre_shift_{mode}_mm"] = 1e3 * np.array(
            [s["wheel_centre_shift"] for s in states])
        columns[f"contact_patch_shift_{mode}_mm"] = 1e3 * np.array(
            [s["contact_patch_shift"] for s in states])
        columns[f"strut_length_{mode}_m"] = np.array([s["strut_length"] for s in states])
        columns[f"motion_ratio_{mode}"] = np.array([s["motion_ratio"] for s in states])
        # MODEL.md 4.4: the lever rotates by its height change over its length
        columns[f"arb_lever_rotation_{mode}_deg"] = np.degrees(
            [(s["arb_lever_height"] - design["arb_lever_height"]) / lever for s in states])
        columns[f"kingpin_inclination_{mode}_deg"] = np.degrees(
            [s["kingpin_inclination"] for s in states])
        columns[f"scrub_radius_{mode}_mm"] = 1e3 * np.array([s["scrub_radius"] for s in states])
    centres = [_roll_centre(geos, -t, 0.0, 0.0, 0.0, True) for t in travel]
    columns["roll_centre_height_heave_exact_m"] = np.array([c[1] for c in centres])
    columns["roll_centre_y_heave_exact_m"] = np.array([c[0] for c in centres])
    # exact and linearized side by side
    quantities = ("camber_{}_deg", "wheel_centre_shift_{}_mm", "contact_patch_shift_{}_mm",
                  "strut_length_{}_m", "motion_ratio_{}", "arb_lever_rotation_{}_deg",
                  "kingpin_inclination_{}_deg", "scrub_radius_{}_mm")
    order = (["travel_mm"] + [q.format(mode) for q in quantities for mode, _ in MODES]
             + ["roll_centre_height_heave_exact_m", "roll_centre_y_heave_exact_m"])
    return _finite_frame({name: columns[name] for name in order}, where)


def roll_sweep(vehicle, roll_deg):
    """Roll sweep: chassis rolled about the design roll centre, both wheel centres at design height.

    Pose ``q = [0, phi, 0, 0]`` (MODEL.md 1), ``phi`` positive right side down.

    Parameters
    ----------
    vehicle : Vehicle
    roll_deg : array_like
        Chassis roll angles [deg], strictly increasing.

    Returns
    -------
    pandas.DataFrame
        Columns ``roll_deg``; ``camber_L_<mode>_deg``, ``camber_R_<mode>_deg`` (SAE, to the
        ground) for ``exact`` and ``linear``; ``camber_L_body_exact_deg``,
        ``camber_R_body_exact_deg`` (SAE, relative to the rolled body); ``roll_centre_height_m``,
        ``roll_centre_y_m`` (kinematic roll centre, exact) and ``roll_centre_height_linear_m``,
        ``roll_centre_y_linear_m``; ``contact_patch_shift_L_exact_mm``,
        ``contact_patch_shift_R_exact_mm``; ``arb_twist_exact_deg`` (``theta_T``, MODEL.md 4.4).

    Raises
    ------
    AssemblyError
        Naming the roll angle where a linkage cannot assemble.
    """
    roll_deg = _as_sweep(roll_deg, "roll")
    roll = np.radians(roll_deg)
    geos = _geometries(vehicle)
    lever = vehicle.anti_roll_bar.lever_length
    for side in SIDES:
        for _, exact in MODES:
            _check_assembly(geos[side], roll, lambda a: (0.0, a, 0.0), exact, "roll angle",
                            "deg", 180.0 / math.pi, f"{side} linkage in the roll sweep")
    columns = {"roll_deg": roll_deg}
    for mode, exact in MODES:
        states = {side: [corner_state(geos[side], side, 0.0, a, 0.0, exact) for a in roll]
                  for side in SIDES}
        for side in SIDES:
            k = SIDE_SUFFIX[side]
            columns[f"camber_{k}_{mode}_deg"] = np.degrees([s["camber"] for s in states[side]])
        if exact:
            for side in SIDES:
                k = SIDE_SUFFIX[side]
                # the body's top moves outward on the right (inward on the left) with phi_s > 0
                columns[f"camber_{k}_body_exact_deg"] = np.degrees(
                    [s["camber"] - OUTWARD[side] * a for s, a in zip(states[side], roll)])
                columns[f"contact_patch_shift_{k}_exact_mm"] = 1e3 * np.array(
                    [s["contact_patch_shift"] for s in states[side]])
            design = {side: corner_state(geos[side], side, 0.0, 0.0, 0.0, True)
                      for side in SIDES}
            # MODEL.md 4.4: theta_T = [(h_TR - h_TR0) - (h_TL - h_TL0)] / L_T
            columns["arb_twist_exact_deg"] = np.degrees([
                ((r["arb_lever_height"] - design["right"]["arb_lever_height"])
                 - (l["arb_lever_height"] - design["left"]["arb_lever_height"])) / lever
                for l, r in zip(states["left"], states["right"])])
        centres = [_roll_centre(geos, 0.0, a, 0.0, 0.0, exact) for a in roll]
        suffix = "" if exact else "_linear"
        columns[f"roll_centre_height{suffix}_m"] = np.array([c[1] for c in centres])
        columns[f"roll_centre_y{suffix}_m"] = np.array([c[0] for c in centres])
    order = ["roll_deg", "camber_L_exact_deg", "camber_R_exact_deg", "camber_L_linear_deg",
             "camber_R_linear_deg", "camber_L_body_exact_deg", "camber_R_body_exact_deg",
             "roll_centre_height_m", "roll_centre_y_m", "roll_centre_height_linear_m",
             "roll_centre_y_linear_m", "contact_patch_shift_L_exact_mm",
             "contact_patch_shift_R_exact_mm", "arb_twist_exact_deg"]
    return _finite_frame({name: columns[name] for name in order}, "roll sweep")


def _finite_frame(columns, where):
    frame = pd.DataFrame(columns)
    bad = [name for name in frame.columns if not np.all(np.isfinite(frame[name].to_numpy()))]
    if bad:
        raise AssemblyError(f"{where}: non-finite values in {', '.join(bad)}")
    return frame


# --- design point ------------------------------------------------------------------------------

def design_summary(vehicle, comparison_travel=0.05):
    """Design-point kinematic values of the right corner, and exact versus linearized.

    Parameters
    ----------
    vehicle : Vehicle
    comparison_travel : float
        Wheel travel [m] at which the linearized kinematics are compared with the exact ones, in
        bump and rebound (default 0.05 m, the paper's 50 mm bump).

    Returns
    -------
    dict
        SI values with the unit in the key: ``camber_gain_deg_per_mm`` (SAE camber change of the
        right wheel per mm of bump), ``roll_camber_coefficient_deg_per_deg`` (right-wheel SAE
        camber to the ground per degree of roll at ``q = [0, phi, 0, 0]``), ``motion_ratio``
        (``-dl/dz_u``), ``roll_centre_height_m``, ``roll_centre_y_m`` (kinematic, design),
        ``scrub_radius_m``, ``kingpin_inclination_deg``, gradients of the lateral shifts, the
        anti-roll-bar lever and the roll centre, arm and strut lengths, the model's roll centre,
        and ``linear_minus_exact`` (the differences at ``-comparison_travel`` and
        ``+comparison_travel``).
    """
    if not (math.isfinite(comparison_travel) and comparison_travel > 0):
        raise ValueError(f"comparison_travel must be a finite length > 0 [m], "
                         f"got {comparison_travel!r}")
    geos = _geometries(vehicle)
    geo = geos["right"]
    lever = vehicle.anti_roll_bar.lever_length
    design = corner_state(geo, "right", 0.0, 0.0, 0.0, True)
    rc_y, rc_z = _roll_centre(geos, 0.0, 0.0, 0.0, 0.0, True)
    # roll-centre migration rates by central differences of the instant-centre construction
    rc_roll_plus = _roll_centre(geos, 0.0, _ROLL_STEP, 0.0, 0.0, True)
    rc_roll_minus = _roll_centre(geos, 0.0, -_ROLL_STEP, 0.0, 0.0, True)
    rc_heave_plus = _roll_centre(geos, -_HEAVE_STEP, 0.0, 0.0, 0.0, True)
    rc_heave_minus = _roll_centre(geos, _HEAVE_STEP, 0.0, 0.0, 0.0, True)
    per_deg = math.pi / 180.0
    hp = vehicle.right.hard_points

    travels = (-comparison_travel, comparison_travel)
    for _, exact in MODES:
        _check_assembly(geo, np.array(travels), lambda t: (0.0, 0.0, t), exact, "wheel travel",
                        "mm", 1e3, "right wheel, comparison of exact and linearized kinematics")
    exact_states = [corner_state(geo, "right", 0.0, 0.0, t, True) for t in travels]
    linear_states = [corner_state(geo, "right", 0.0, 0.0, t, False) for t in travels]

    def difference(key, scale):
        return [scale * (lin[key] - ex[key]) for lin, ex in zip(linear_states, exact_states)]

    return {
        "vehicle": vehicle.name,
        "source": vehicle.source,
        "side": "right",
        "camber_gain_deg_per_mm": math.degrees(design["dphi_dzu"]) * 1e-3,
        "roll_camber_coefficient_deg_per_deg": design["dphi_dphis"],
        "motion_ratio": design["motion_ratio"],
        "roll_centre_height_m": rc_z,
        "roll_centre_y_m": rc_y,
        "scrub_radius_m": design["scrub_radius"],
        "kingpin_inclination_deg": math.degrees(design["kingpin_inclination"]),
        "wheel_centre_shift_gradient_mm_per_mm": design["dCy_dzu"],
        "contact_patch_shift_gradient_mm_per_mm": design["ds_dzu"],
        "arb_lever_rotation_gradient_deg_per_mm": math.degrees(design["dhT_dzu"] / lever) * 1e-3,
        "roll_centre_lateral_migration_m_per_deg":
            (rc_roll_plus[0] - rc_roll_minus[0]) / (2.0 * _ROLL_STEP) * per_deg,
        # both wheels up relative to the body (the body lowered on its tires), mm per mm
        "roll_centre_height_gradient_mm_per_mm_heave":
            (rc_heave_plus[1] - rc_heave_minus[1]) / (2.0 * _HEAVE_STEP),
        "strut_length_m": design["strut_length"],
        "upper_arm_length_m": hp.upper_arm_length,
        "lower_arm_length_m": hp.lower_arm_length,
        "anti_roll_bar_lever_length_m": lever,
        "model_roll_centre_m": list(vehicle.roll_centre),
        "roll_centre_overridden": vehicle.sprung.roll_centre is not None,
        "linear_minus_exact": {
            "travel_mm": [1e3 * t for t in travels],
            "camber_deg": difference("camber", 180.0 / math.pi),
            "wheel_centre_shift_mm": difference("wheel_centre_shift", 1e3),
            "contact_patch_shift_mm": difference("contact_patch_shift", 1e3),
            "strut_length_mm": difference("strut_length", 1e3),
            "motion_ratio": difference("motion_ratio", 1.0),
        },
        "conventions": {
            "frame": "rear view, y toward the right wheel, z up (MODEL.md 2)",
            "roll": "positive right side down",
            "camber": "SAE: top of the wheel outward positive",
            "lateral_shift": "vehicle frame: positive toward +y (outward for the right wheel)",
            "kingpin_inclination": "line through the ball joints N-P, from vertical, top inboard "
                                   "positive",
            "scrub_radius": "on the wheel's ground plane, positive (SAE) when the kingpin axis "
                            "meets the ground inboard of the contact-patch centre",
            "motion_ratio": "-dl/dz_u (strut shortening per unit wheel travel)",
            "arb_lever_rotation": "lever height change (Ts_z - Tc_z) over L_T (MODEL.md 4.4)",
        },
    }


# --- the whole study -------------------------------------------------------------------------------

DEFAULT_TRAVEL = np.linspace(-0.08, 0.08, 161)   # [m], 1 mm steps (``rollplane kinematics``)
DEFAULT_ROLL_DEG = np.linspace(-6.0, 6.0, 121)   # [deg], 0.1 deg steps


def kinematic_curves(vehicle=None, travel=None, roll_deg=None, comparison_travel=0.05):
    """Bump and roll sweeps, design summary and drawing poses of a vehicle.

    Parameters
    ----------
    vehicle : Vehicle, optional
        Default: the built-in vehicle (:func:`rollplane.vehicle.load_vehicle`).
    travel : array_like, optional
        Wheel travel values of the bump sweep [m], strictly increasing (default -80 to +80 mm
        in 1 mm steps).
    roll_deg : array_like, optional
        Roll angles of the roll sweep [deg], strictly increasing (default -6 to +6 deg in
        0.1 deg steps).
    comparison_travel : float
        Travel [m] of the exact-versus-linearized comparison in the summary.

    Returns
    -------
    KinematicCurves

    Examples
    --------
    >>> from rollplane.studies.kinematic_curves import kinematic_curves
    >>> curves = kinematic_curves()
    >>> round(curves.summary["motion_ratio"], 3)
    0.738
    """
    if vehicle is None:
        from ..vehicle import load_vehicle
        vehicle = load_vehicle()
    travel = DEFAULT_TRAVEL if travel is None else travel
    roll_deg = DEFAULT_ROLL_DEG if roll_deg is None else roll_deg
    bump = bump_sweep(vehicle, travel)
    roll = roll_sweep(vehicle, roll_deg)
    summary = design_summary(vehicle, comparison_travel)
    travel = np.asarray(travel, dtype=float)
    summary["sweep"] = {"travel_mm": [1e3 * travel.min(), 1e3 * travel.max()],
                        "roll_deg": [float(np.min(roll_deg)), float(np.max(roll_deg))]}
    geo = _geometries(vehicle)["right"]
    corner = {"rebound": linkage_points(geo, 0.0, 0.0, float(travel.min())),
              "design": linkage_points(geo),
              "bump": linkage_points(geo, 0.0, 0.0, float(travel.max()))}
    # draw the axle at the largest roll of the sweep (right side down when the range is symmetric)
    roll_deg = np.asarray(roll_deg, dtype=float)
    rolled = float(roll_deg.max() if roll_deg.max() >= -roll_deg.min() else roll_deg.min())
    axle = {"design": axle_pose(vehicle), "rolled": axle_pose(vehicle, phi_s=math.radians(rolled))}
    return KinematicCurves(bump, roll, summary, {"corner": corner, "axle": axle})
