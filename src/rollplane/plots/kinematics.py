"""Figures of the kinematic curves, the linkage drawings and the damper force-velocity curves.

Data come from :mod:`rollplane.studies.kinematic_curves` and
:mod:`rollplane.studies.damper_curves`; nothing here computes physics, it only draws tables and
point positions. Every function returns a matplotlib Figure (save it with
:func:`rollplane.plots.save_figure`).
"""
from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Polygon

from . import damper_colour

EXACT_STYLE = {"color": "black", "ls": "-", "lw": 1.6}
LINEAR_STYLE = {"color": "#ff7f0e", "ls": "--", "lw": 1.6}
SIDE_COLOURS = {"L": "#1f77b4", "R": "#d62728"}
POSE_COLOURS = {"rebound": "#1f77b4", "design": "black", "bump": "#d62728",
                "rolled": "black"}
CHASSIS_POINTS = ("M", "O", "B", "Tc")
SPINDLE_POINTS = ("C", "N", "P")
ARM_POINTS = ("A", "Ts")
POINT_NAMES = {"C": "C wheel centre", "N": "N upper ball joint", "P": "P lower ball joint",
               "M": "M upper-arm pivot", "O": "O lower-arm pivot", "B": "B strut top",
               "A": "A strut bottom", "Tc": "Tc ARB mount", "Ts": "Ts ARB link"}
# label placement of the hard points [points], for the right corner (mirrored on the left)
LABEL_OFFSETS = {"C": (8, 0), "N": (7, 6), "P": (7, -9), "M": (-7, 8), "O": (-5, -9),
                 "B": (7, 3), "A": (3, -14), "Tc": (-7, 6), "Ts": (-7, 9)}
# the tire's width is not part of the roll-plane model: the wheel is drawn with this width only
DRAWN_TIRE_WIDTH = 0.20  # [m], drawing only


# --- kinematic curves ---------------------------------------------------------------------------

BUMP_PANELS = (
    ("camber", "camber (SAE) [deg]", "camber_{}_deg"),
    ("wheel-centre lateral shift", "wheel-centre shift y_u [mm]", "wheel_centre_shift_{}_mm"),
    ("contact-patch lateral shift (scrub)", "contact-patch shift s [mm]",
     "contact_patch_shift_{}_mm"),
    ("strut length", "strut length l [m]", "strut_length_{}_m"),
    ("motion ratio -dl/dz_u", "motion ratio [-]", "motion_ratio_{}"),
    ("anti-roll-bar lever rotation", "lever rotation [deg]", "arb_lever_rotation_{}_deg"),
    ("kingpin inclination (N-P)", "kingpin inclination [deg]", "kingpin_inclination_{}_deg"),
    ("scrub radius (SAE, + inboard axis)", "scrub radius [mm]", "scrub_radius_{}_mm"),
)


def bump_curves_figure(bump, summary):
    """Bump/rebound curves of the right wheel versus wheel travel, exact and linearized.

    Parameters
    ----------
    bump : pandas.DataFrame
        :func:`rollplane.studies.kinematic_curves.bump_sweep`.
    summary : dict
        :func:`rollplane.studies.kinematic_curves.design_summary` (for the title).
    """
    fig, axes = plt.subplots(3, 3, figsize=(13, 10.5), sharex=True, constrained_layout=True)
    travel = bump["travel_mm"]
    for ax, (title, ylabel, pattern) in zip(axes.flat, BUMP_PANELS):
        ax.plot(travel, bump[pattern.format("exact")], label="exact", **EXACT_STYLE)
        ax.plot(travel, bump[pattern.format("linear")], label="linearized (paper)",
                **LINEAR_STYLE)
        ax.set_title(title)
        ax.set_ylabel(ylabel)
    ax = axes.flat[-1]
    ax.plot(travel, bump["roll_centre_height_heave_exact_m"] * 1e3, **EXACT_STYLE,
            label="exact")
    ax.set_title("roll-centre height in heave (body lowered by the travel)")
    ax.set_ylabel("roll-centre height [mm]")
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
        ax.axvline(0.0, color="grey", lw=0.6)
    for ax in axes[-1]:
        ax.set_xlabel("wheel travel z_u [mm] (+ bump)")
    axes.flat[0].legend(loc="best")
    fig.suptitle(
        f"Right-wheel bump/rebound, chassis fixed (q = [0, 0, 0, z_u])\ncamber gain "
        f"{summary['camber_gain_deg_per_mm']:+.4f} deg/mm, motion ratio "
        f"{summary['motion_ratio']:.3f}, KPI {summary['kingpin_inclination_deg']:.2f} deg, "
        f"scrub {summary['scrub_radius_m'] * 1e3:+.1f} mm")
    return fig


def roll_curves_figure(roll, summary):
    """Camber and kinematic roll centre versus chassis roll at ``q = [0, phi, 0, 0]``.

    Parameters
    ----------
    roll : pandas.DataFrame
        :func:`rollplane.studies.kinematic_curves.roll_sweep`.
    summary : dict
        :func:`rollplane.studies.kinematic_curves.design_summary` (for the title).
    """
    fig, axes = plt.subplots(2, 2, figsize=(12, 9), sharex=True, constrained_layout=True)
    phi = roll["roll_deg"]
    ax = axes[0, 0]
    for k, name in (("L", "left"), ("R", "right")):
        ax.plot(phi, roll[f"camber_{k}_exact_deg"], color=SIDE_COLOURS[k], lw=1.6,
                label=f"{name}, exact")
        ax.plot(phi, roll[f"camber_{k}_linear_deg"], color=SIDE_COLOURS[k], lw=1.4, ls="--",
                label=f"{name}, linearized")
    ax.set_title("camber to the ground")
    ax.set_ylabel("camber (SAE) [deg]")
    ax.legend(loc="best")
    ax = axes[0, 1]
    for k, name in (("L", "left"), ("R", "right")):
        ax.plot(phi, roll[f"camber_{k}_body_exact_deg"], color=SIDE_COLOURS[k], lw=1.6,
                label=f"{name}, exact")
    ax.set_title("camber relative to the body")
    ax.set_ylabel("camber to body (SAE) [deg]")
    ax.legend(loc="best")
    ax = axes[1, 0]
    ax.plot(phi, roll["roll_centre_height_m"] * 1e3, label="exact", **EXACT_STYLE)
    ax.plot(phi, roll["roll_centre_height_linear_m"] * 1e3, label="linearized (paper)",
            **LINEAR_STYLE)
    ax.set_title("kinematic roll-centre height")
    ax.set_ylabel("roll-centre height [mm]")
    ax.legend(loc="best")
    ax = axes[1, 1]
    ax.plot(phi, roll["roll_centre_y_m"] * 1e3, label="exact", **EXACT_STYLE)
    ax.plot(phi, roll["roll_centre_y_linear_m"] * 1e3, label="linearized (paper)",
            **LINEAR_STYLE)
    ax.set_title("kinematic roll-centre lateral position (+ toward the right wheel)")
    ax.set_ylabel("roll-centre y [mm]")
    ax.legend(loc="best")
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
        ax.axvline(0.0, color="grey", lw=0.6)
    for ax in (axes[0, 0], axes[0, 1], axes[1, 1]):
        ax.axhline(0.0, color="grey", lw=0.6)
    for ax in axes[-1]:
        ax.set_xlabel("chassis roll phi_s [deg] (+ right side down)")
    fig.suptitle(
        "Roll about the design roll centre, both wheel centres at design height "
        "(q = [0, phi, 0, 0])\nroll camber "
        f"{summary['roll_camber_coefficient_deg_per_deg']:+.3f} deg/deg (right wheel), roll centre "
        f"{summary['roll_centre_height_m'] * 1e3:.1f} mm, migration "
        f"{summary['roll_centre_lateral_migration_m_per_deg'] * 1e3:+.1f} mm/deg")
    return fig


# --- linkage drawings ----------------------------------------------------------------------------

def _rotated(points, phi):
    """``R(phi)`` of MODEL.md 2 applied to offsets ``(y, z)`` (drawing the wheel outline)."""
    c, s = math.cos(phi), math.sin(phi)
    return [(c * y + s * z, -s * y + c * z) for y, z in points]


def draw_corner(ax, points, colour="black", alpha=1.0, label=None, annotate=False,
                outward=1.0):
    """Draw one corner (wheel, spindle, arms, strut, anti-roll-bar lever) from its points.

    Parameters
    ----------
    ax : matplotlib Axes
    points : dict
        :func:`rollplane.studies.kinematic_curves.linkage_points`.
    colour : str
        Line colour.
    alpha : float
        Opacity [-].
    label : str, optional
        Legend label (given to the upper arm's line).
    annotate : bool
        Write the hard-point names next to them.
    outward : float
        +1 for the right corner, -1 for the left (places the labels).
    """
    p = points
    line = {"color": colour, "alpha": alpha}
    c_y, c_z = p["C"]
    half_width = DRAWN_TIRE_WIDTH / 2.0
    radius = p["radius"]
    outline = _rotated([(-half_width, -radius), (half_width, -radius), (half_width, radius),
                        (-half_width, radius)], p["phi"])
    ax.add_patch(Polygon([(c_y + y, c_z + z) for y, z in outline], closed=True, fill=True,
                         facecolor=colour, edgecolor="none", alpha=0.05 * alpha))
    ax.add_patch(Polygon([(c_y + y, c_z + z) for y, z in outline], closed=True, fill=False,
                         edgecolor=colour, alpha=alpha, lw=1.0))
    # wheel plane through the centre, from the top of the tire to the contact patch
    top, bottom = _rotated([(0.0, radius), (0.0, -radius)], p["phi"])
    ax.plot([c_y + top[0], c_y + bottom[0]], [c_z + top[1], c_z + bottom[1]], lw=0.8, ls=":",
            **line)
    # spindle (upright): a rigid triangle N-P-C
    ax.add_patch(Polygon([p["N"], p["P"], p["C"]], closed=True, fill=True, facecolor=colour,
                         alpha=0.25 * alpha, edgecolor=colour, lw=1.5))
    ax.plot(*zip(p["M"], p["N"]), lw=2.6, label=label, **line)
    ax.plot(*zip(p["O"], p["P"]), lw=2.6, **line)
    ax.plot(*zip(p["B"], p["A"]), lw=5.0, solid_capstyle="butt", **{**line,
                                                                    "alpha": 0.45 * alpha})
    ax.plot(*zip(p["Tc"], p["Ts"]), lw=1.2, ls="-.", **line)
    # kingpin axis N-P extended to the ground plane of this wheel
    n_y, n_z = p["N"]
    p_y, p_z = p["P"]
    ground_z = p["patch"][1]
    axis_y = p_y + (p_y - n_y) * (p_z - ground_z) / (n_z - p_z)
    ax.plot([n_y, axis_y], [n_z, ground_z], lw=0.8, ls="--", **line)
    # this wheel's ground plane (the road moves with the wheel in a chassis-fixed sweep)
    ax.plot([p["patch"][0] - 0.15, p["patch"][0] + 0.15], [ground_z, ground_z],
            color=colour, alpha=0.5 * alpha, lw=0.8)
    ax.plot(*p["patch"], marker="v", ms=6, **line)
    for name in CHASSIS_POINTS:
        ax.plot(*p[name], marker="s", ms=5, mfc="white", **line)
    for name in SPINDLE_POINTS + ARM_POINTS:
        ax.plot(*p[name], marker="o", ms=4, **line)
    if annotate:
        for name in CHASSIS_POINTS + SPINDLE_POINTS + ARM_POINTS:
            dy, dz = LABEL_OFFSETS[name]
            ax.annotate(POINT_NAMES[name], p[name], textcoords="offset points",
                        xytext=(dy * outward, dz), ha="left" if dy * outward > 0 else "right",
                        va="center", fontsize=7, color="dimgray")


def corner_drawing_figure(poses, summary):
    """Front (rear) view of the right corner at full rebound, design and full bump.

    Parameters
    ----------
    poses : dict
        ``"rebound"``, ``"design"``, ``"bump"``:
        :func:`rollplane.studies.kinematic_curves.linkage_points` (chassis fixed).
    summary : dict
        For the title (the sweep range).
    """
    fig, ax = plt.subplots(figsize=(9, 8.5), constrained_layout=True)
    for name in ("rebound", "bump", "design"):
        travel = poses[name]["C"][1] - poses["design"]["C"][1]
        draw_corner(ax, poses[name], colour=POSE_COLOURS[name],
                    alpha=1.0 if name == "design" else 0.75,
                    label=f"{name} ({travel * 1e3:+.0f} mm)", annotate=name == "design")
    ax.set_aspect("equal")
    ax.set_xlabel("y [m] (+ toward the right wheel)")
    ax.set_ylabel("z [m] (up; ground at design z = 0)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", title="upper arm / pose")
    ax.set_title(
        "Right corner, rear view, chassis fixed: rebound, design and bump\n"
        "arms thick, strut grey band, ARB lever dash-dot, kingpin axis dashed, "
        "patch ▼ (tire width schematic)", fontsize=10)
    return fig


def _extended(a, b, extent):
    """The line through a and b, clipped to the box ``extent = (y0, y1, z0, z1)``."""
    (ay, az), (by, bz) = a, b
    dy, dz = by - ay, bz - az
    ts = []
    for lo, hi, start, step in ((extent[0], extent[1], ay, dy), (extent[2], extent[3], az, dz)):
        if abs(step) > 1e-15:
            ts += [(lo - start) / step, (hi - start) / step]
    inside = [t for t in ts if extent[0] - 1e-9 <= ay + t * dy <= extent[1] + 1e-9
              and extent[2] - 1e-9 <= az + t * dz <= extent[3] + 1e-9]
    if len(inside) < 2:
        return None
    t0, t1 = min(inside), max(inside)
    return [ay + t0 * dy, ay + t1 * dy], [az + t0 * dz, az + t1 * dz]


def _draw_axle(ax, pose, title):
    extent = (-1.05, 1.05, -0.12, 1.02)
    for side, outward in (("left", -1.0), ("right", 1.0)):
        draw_corner(ax, pose[side], colour="black", outward=outward)
        # arm lines toward the (far) instant centre
        for a, b in (("O", "P"), ("M", "N")):
            seg = _extended(pose[side][a], pose[side][b], extent)
            if seg:
                ax.plot(*seg, color="grey", lw=0.6, ls=":")
    left, right = pose["left"], pose["right"]
    chassis = [left["O"], left["M"], left["B"], right["B"], right["M"], right["O"]]
    ax.add_patch(Polygon(chassis, closed=True, fill=True, facecolor="#bbbbbb", alpha=0.25,
                         edgecolor="grey", lw=1.0, label="chassis (schematic)"))
    # rounded so that a lateral position of -1e-16 m is printed as 0
    rc = tuple(round(float(x), 9) + 0.0 for x in pose["roll_centre"])
    for side in ("left", "right"):
        seg = _extended(pose[side]["patch"], rc, extent)
        if seg:
            ax.plot(*seg, color="#2ca02c", lw=1.0, ls="--")
    ax.plot([], [], color="#2ca02c", lw=1.0, ls="--", label="force line: patch - instant centre")
    ax.plot(*rc, marker="*", ms=13, color="#2ca02c", ls="none",
            label=f"kinematic roll centre ({rc[0] * 1e3:+.0f}, {rc[1] * 1e3:.1f}) mm")
    ax.plot(*left["Rc"], marker="x", ms=8, color="purple", ls="none",
            label="model roll-centre point (rotation axis)")
    ax.plot(*pose["cg"], marker="o", ms=9, mfc="white", color="black", ls="none", label="CG")
    ax.axhline(0.0, color="saddlebrown", lw=1.0)
    text = "\n".join(
        f"IC {side}: " + ("at infinity" if pose["instant_centres"][side] is None else
                          "({:+.2f}, {:+.2f}) m".format(*pose["instant_centres"][side]))
        for side in ("left", "right"))
    ax.text(0.02, 0.02, text, transform=ax.transAxes, fontsize=8, va="bottom",
            bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none"})
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_xlabel("y [m] (+ toward the right wheel)")
    ax.set_ylabel("z [m]")
    ax.grid(True, alpha=0.3)
    ax.set_title(title, fontsize=10)
    ax.legend(loc="upper center", fontsize=7, ncol=3)


def axle_drawing_figure(poses, summary):
    """Rear view of the whole axle at design and rolled, with the roll-centre construction.

    Parameters
    ----------
    poses : dict
        ``"design"`` and ``"rolled"``: :func:`rollplane.studies.kinematic_curves.axle_pose`.
    summary : dict
        Design-point values (for the title).
    """
    fig, axes = plt.subplots(2, 1, figsize=(11, 11), constrained_layout=True)
    _draw_axle(axes[0], poses["design"], "design position (q = 0)")
    phi = math.degrees(poses["rolled"]["q"][1])
    _draw_axle(axes[1], poses["rolled"],
               f"chassis rolled {phi:+.1f} deg about the model roll centre, wheels at design "
               f"height (q = [0, phi, 0, 0])")
    fig.suptitle("Axle rear view: linkage and kinematic roll centre (instant-centre method, "
                 "MODEL.md 3.2)\narm lines dotted toward the instant centres; tire width "
                 "schematic")
    return fig


# --- dampers ------------------------------------------------------------------------------------

def damper_curves_figure(curves, dampers, critical_damping):
    """Force-velocity curves of dampers with their equivalent linear and the critical line.

    Parameters
    ----------
    curves : pandas.DataFrame
        :func:`rollplane.studies.damper_curves.damper_curves` (``velocity_m_s`` and one force
        column [N] per damper label).
    dampers : list of dict
        :func:`rollplane.studies.damper_curves.damper_table` rows (label,
        ``equivalent_linear_N_s_m``).
    critical_damping : float
        ``C_crit`` [N s/m] (reference line ``f = C_crit v``).
    """
    v = curves["velocity_m_s"].to_numpy()
    v_max = float(np.max(np.abs(v)))
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.8), constrained_layout=True)
    for ax, limit, title in ((axes[0], v_max, "full range"),
                             (axes[1], v_max / 5.0, "low speed (zoom)")):
        mask = np.abs(v) <= limit + 1e-12
        ax.plot(v[mask], critical_damping * v[mask], color="grey", lw=1.0, ls=":",
                label=f"critical C_crit = {critical_damping:.0f} N s/m")
        # one dashed line per distinct equivalent coefficient (the paper's dampers share one),
        # drawn first so that the curves stay visible on top of it
        groups = {}
        for index, row in enumerate(dampers):
            key = float(f"{row['equivalent_linear_N_s_m']:.9g}")
            groups.setdefault(key, []).append((index, row["label"]))
        for coefficient, members in groups.items():
            colour = (damper_colour(members[0][1], members[0][0]) if len(members) == 1
                      else "black")
            names = ", ".join(label for _, label in members)
            ax.plot(v[mask], coefficient * v[mask], color=colour, lw=1.0, ls="--",
                    label=f"equivalent linear {coefficient:.1f} N s/m ({names})")
        for index, row in enumerate(dampers):
            label = row["label"]
            ax.plot(v[mask], curves[label].to_numpy()[mask], color=damper_colour(label, index),
                    lw=2.2, alpha=0.85, label=f"{label} ({row['kind']})")
        ax.axhline(0.0, color="black", lw=0.6)
        ax.axvline(0.0, color="black", lw=0.6)
        ax.set_xlim(-limit, limit)
        ax.grid(True, alpha=0.3)
        ax.set_xlabel("strut deflection rate dl_dot [m/s] (+ compression / bump)")
        ax.set_ylabel("damper force along the strut [N] (+ resists compression)")
        ax.set_title(title)
    axes[0].legend(loc="upper left", fontsize=7)
    fig.suptitle("Damper force-velocity curves (compression positive); dashed: energy-equivalent "
                 "linear (MODEL.md 3.3)")
    return fig
