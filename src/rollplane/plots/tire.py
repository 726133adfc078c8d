"""Figures of a tire's characteristic curves (``rollplane tire``).

Drawn from the tables of :func:`rollplane.tires.curves` only (no tire evaluation here). Signs
are the tire's TYDEX W-axis (y left): a typical tire has ``F_y < 0`` at ``alpha > 0``. Every
function returns a matplotlib Figure (save it with :func:`rollplane.plots.save_figure`).
"""
from __future__ import annotations

import matplotlib.pyplot as plt

CAMBER_STYLES = {0.0: "-", -3.0: "--", 3.0: ":"}
LOAD_COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b")


def _style(camber):
    return CAMBER_STYLES.get(float(camber), "-.")


def _grid(ax):
    ax.grid(True, alpha=0.3)
    ax.axhline(0.0, color="black", lw=0.6)
    ax.axvline(0.0, color="black", lw=0.6)


def lateral_figure(table, name=""):
    """``F_y`` and ``M_z`` against slip angle, one colour per load, one line style per camber."""
    fig, (ax_fy, ax_mz) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    for i, (fz, by_load) in enumerate(table.groupby("fz_N", sort=True)):
        for camber, curve in by_load.groupby("gamma_deg", sort=True):
            label = f"F_z {fz:.0f} N, gamma {camber:+g} deg"
            kw = {"color": LOAD_COLOURS[i % len(LOAD_COLOURS)], "ls": _style(camber), "lw": 1.4}
            ax_fy.plot(curve["alpha_deg"], curve["fy_N"], label=label, **kw)
            ax_mz.plot(curve["alpha_deg"], curve["mz_Nm"], **kw)
    ax_fy.set(xlabel="slip angle alpha [deg]", ylabel="lateral force F_y [N]",
              title="pure lateral slip")
    ax_mz.set(xlabel="slip angle alpha [deg]", ylabel="aligning moment M_z [N m]",
              title="aligning moment")
    for ax in (ax_fy, ax_mz):
        _grid(ax)
    ax_fy.legend(fontsize=7, ncol=1)
    fig.suptitle(f"{name}: lateral characteristics (TYDEX W-axis, y left)")
    return fig


def _family_figure(table, by, x, y, label, xlabel, ylabel, title):
    """One line of ``y`` against ``x`` per value of the column ``by`` (``label`` formats it)."""
    fig, ax = plt.subplots(figsize=(6.5, 4.5), constrained_layout=True)
    for i, (value, curve) in enumerate(table.groupby(by, sort=True)):
        ax.plot(curve[x], curve[y], color=LOAD_COLOURS[i % len(LOAD_COLOURS)], lw=1.4,
                label=label(value))
    ax.set(xlabel=xlabel, ylabel=ylabel, title=title)
    _grid(ax)
    ax.legend(fontsize=8)
    return fig


def longitudinal_figure(table, name=""):
    """``F_x`` against longitudinal slip, one line per load."""
    return _family_figure(table, "fz_N", "kappa", "fx_N", lambda fz: f"F_z {fz:.0f} N",
                          "longitudinal slip kappa [-]", "longitudinal force F_x [N]",
                          f"{name}: pure longitudinal slip")


def combined_lateral_figure(table, name=""):
    """``F_y`` against slip angle at several longitudinal slips (nominal load)."""
    return _family_figure(table, "kappa", "alpha_deg", "fy_N", lambda kappa: f"kappa {kappa:g}",
                          "slip angle alpha [deg]", "lateral force F_y [N]",
                          f"{name}: combined slip, nominal load")


def combined_longitudinal_figure(table, name=""):
    """``F_x`` against longitudinal slip at several slip angles, and the force envelope."""
    fig, (ax, ax_env) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    for i, (alpha, curve) in enumerate(table.groupby("alpha_deg", sort=True)):
        colour = LOAD_COLOURS[i % len(LOAD_COLOURS)]
        ax.plot(curve["kappa"], curve["fx_N"], color=colour, lw=1.4, label=f"alpha {alpha:g} deg")
        ax_env.plot(curve["fx_N"], curve["fy_N"], color=colour, lw=1.4)
    ax.set(xlabel="longitudinal slip kappa [-]", ylabel="longitudinal force F_x [N]",
           title="combined slip, nominal load")
    ax_env.set(xlabel="F_x [N]", ylabel="F_y [N]", title="F_x against F_y")
    ax_env.set_aspect("equal", adjustable="datalim")
    for a in (ax, ax_env):
        _grid(a)
    ax.legend(fontsize=8)
    fig.suptitle(name)
    return fig


def stiffness_figure(table, name=""):
    """Cornering and camber stiffness against load (signed, W-axis)."""
    fig, (ax_c, ax_g) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    ax_c.plot(table["fz_N"], table["cornering_stiffness_N_per_rad"] / 1e3, color="black", lw=1.6)
    ax_g.plot(table["fz_N"], table["camber_stiffness_N_per_rad"] / 1e3, color="#d62728", lw=1.6)
    ax_c.set(xlabel="vertical load F_z [N]", ylabel="dF_y/dalpha at alpha = 0 [kN/rad]",
             title="cornering stiffness")
    ax_g.set(xlabel="vertical load F_z [N]", ylabel="dF_y/dgamma at alpha = 0 [kN/rad]",
             title="camber stiffness")
    for ax in (ax_c, ax_g):
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"{name}: stiffness against load")
    return fig


FIGURES = {"lateral": lateral_figure, "longitudinal": longitudinal_figure,
           "combined_lateral": combined_lateral_figure,
           "combined_longitudinal": combined_longitudinal_figure, "stiffness": stiffness_figure}
