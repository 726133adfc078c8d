"""Figures of the full-vehicle study (:mod:`rollplane.studies.reproduce_full`).

The half-car's Figs. 3-9 (:mod:`rollplane.plots.reproduce`, whose layouts these reuse) for the
front-right (excited) and front-left corners, the rear-right corner meeting the pulse a wheelbase
later, the load transfer of each axle, and the pitch figures: the braking step (pitch, pitch rate,
axle dive) and the bounce-pitch mode lines with their nodes. Tables in, Figure out; no physics.
"""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from . import reproduce as half
from .reproduce import (PANEL_LETTERS, _colour, _legend, _style, input_step_figure,  # noqa: F401
                        nlt_figure, sweep_figure, time_histories_figure)

AXLE_TEXT = {"front": "front axle", "rear": "rear axle"}


def figure_3(table, dampers, inputs, speed):
    """Fig. 3, full vehicle: vertical acceleration (a), roll (b) and pitch (c) at ``speed``."""
    return time_histories_figure(
        table, ("z_s_ddot", "roll_deg", "pitch_deg"), dampers, inputs,
        f"Fig. 3, full vehicle \u2014 vertical acceleration, roll and pitch, V = {speed:g} m/s")


def figure_4(table, dampers, inputs, speed):
    """Fig. 4, full vehicle: camber of the front-left (unexcited) and front-right wheel."""
    return time_histories_figure(
        table, ("camber_FL_deg", "camber_FR_deg"), dampers, inputs,
        "Fig. 4, full vehicle \u2014 camber of the front-left (unexcited) and front-right "
        f"(excited) wheel, V = {speed:g} m/s")


def rear_wheel_figure(table, dampers, inputs, speed, delay):
    """Tire forces FR (a) and RR (b), rear-right camber (c): the rear hit ``delay`` [s] later."""
    fig = time_histories_figure(
        table, ("F_tFR", "F_tRR", "camber_RR_deg"), dampers, inputs,
        f"The rear right wheel meets the pulse L/V = {delay:.3g} s after the front right one, "
        f"V = {speed:g} m/s")
    for ax in fig.axes:
        ax.axvline(delay, color="0.35", lw=1.0, ls=":", zorder=1)
    return fig


def figure_5(table, dampers, inputs):
    """Fig. 5, full vehicle: peak vertical acceleration, roll and pitch versus speed."""
    return sweep_figure(table, ("z_s_ddot", "roll_deg", "pitch_deg"), dampers, inputs,
                        "Fig. 5, full vehicle \u2014 peak vertical acceleration, roll and pitch "
                        "versus speed")


def figure_6(table, dampers, inputs):
    """Fig. 6, full vehicle: peak camber of the front-left and front-right wheel versus speed."""
    return sweep_figure(table, ("camber_FL_deg", "camber_FR_deg"), dampers, inputs,
                        "Fig. 6, full vehicle \u2014 peak front camber versus speed")


def figure_7(table, dampers, inputs, liftoff):
    """Fig. 7, full vehicle: peak NLT of each axle (rows) versus speed per input (columns).

    ``liftoff[input][damper][axle]`` is the lift-off speed [m/s] or None.
    """
    panels = [[(key, f"peak_nlt_{axle}", {d: liftoff[key][d][axle] for d in dampers},
                f"{AXLE_TEXT[axle]} \u2014 {inputs[key]}") for key in inputs]
              for axle in AXLE_TEXT]
    return nlt_figure(table, dampers, panels,
                      "Fig. 7, full vehicle \u2014 peak normalized load transfer of each axle "
                      "versus speed")


def figure_8(table, dampers, a_max):
    """Fig. 8, full vehicle: roll angle and roll rate under the lateral step."""
    return half.figure_8(table, dampers, a_max)


def figure_9(table, dampers, a_max, inner):
    """Fig. 9, full vehicle: camber of the front wheels under the lateral step."""
    left = "inner" if inner == "left" else "outer"
    right = "outer" if inner == "left" else "inner"
    return input_step_figure(table, ("camber_FL_deg", "camber_FR_deg"), dampers,
                             f"Fig. 9, full vehicle \u2014 front camber under a {a_max:g} "
                             "m/s\u00b2 rounded-step lateral acceleration",
                             (f"camber, front-left ({left}) wheel",
                              f"camber, front-right ({right}) wheel"),
                             "a_y", "lateral acceleration")


def braking_pitch_figure(table, dampers, a_x):
    """Pitch angle (a) and pitch rate (b) under the braking step (the input a_x dashed)."""
    return input_step_figure(table, ("pitch_deg", "pitch_rate_deg_s"), dampers,
                             f"Pitch under a {a_x:g} m/s\u00b2 rounded-step longitudinal "
                             "acceleration (braking; pitch positive nose down)",
                             ("pitch angle", "pitch rate"), "a_x", "longitudinal acceleration")


def braking_dive_figure(table, dampers, a_x):
    """Dive of the front (a) and rear (b) axle under the braking step [mm]."""
    return input_step_figure(table, ("dive_front_mm", "dive_rear_mm"), dampers,
                             f"Axle dive under a {a_x:g} m/s\u00b2 braking step (dive = "
                             "\u2212z_axle: positive when the body goes down there)",
                             ("dive, front axle", "dive, rear axle"), "a_x",
                             "longitudinal acceleration")


def modes_figure(table, dampers, x_front, x_rear):
    """The bounce (a) and pitch (b) mode lines along the wheelbase, nodes and axles marked.

    ``table``: rows ``damper, mode, f_n_Hz, node_x_m, x_m, relative_displacement``;
    ``x_front``, ``x_rear``: the axle stations [m] (x forward from the CG).
    """
    names = list(dict.fromkeys(table["mode"]))
    fig, axes = plt.subplots(1, len(names), figsize=(5.8 * len(names), 4.2), squeeze=False,
                             constrained_layout=True, sharey=True)
    for j, mode in enumerate(names):
        ax = axes[0, j]
        rows = table[table["mode"] == mode]
        notes = []
        for name, label in dampers.items():
            data = rows[rows["damper"] == name]
            if data.empty:
                continue
            colour = _colour(dampers, name)
            ax.plot(data["x_m"], data["relative_displacement"], color=colour, lw=1.6,
                    label=label)
            node = float(data["node_x_m"].iloc[0])
            if np.isfinite(node) and data["x_m"].min() <= node <= data["x_m"].max():
                ax.plot([node], [0.0], marker="o", markersize=7, color=colour,
                        markeredgecolor="k", zorder=5)
            notes.append(f"{label}: {data['f_n_Hz'].iloc[0]:.3g} Hz, node x = {node:+.3g} m")
        for x, text in ((x_front, "front axle"), (x_rear, "rear axle")):
            ax.axvline(x, color="0.4", lw=1.0, ls="--", zorder=1)
            ax.text(x, 0.98, text, ha="center", va="top", fontsize=8.5, color="0.3",
                    transform=ax.get_xaxis_transform())
        ax.axvline(0.0, color="0.7", lw=0.8, ls=":", zorder=0)
        # the notes in the lower corner the line leaves free (it rises toward one end)
        ends = rows.sort_values("x_m")["relative_displacement"]
        rising = float(ends.iloc[-1]) >= float(ends.iloc[0])
        ax.text(0.97 if rising else 0.03, 0.04, "\n".join(notes), transform=ax.transAxes,
                va="bottom", ha="right" if rising else "left", fontsize=8.5,
                bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "0.8"})
        top = 1.1 * max(1.0, float(np.abs(rows["relative_displacement"]).max()))
        ax.set_ylim(-top, top + 0.15)
        title = "bounce (heave) mode" if mode == "heave" else f"{mode} mode"
        _style(ax, "station x forward from the CG [m]",
               "body vertical displacement (relative) [-]" if j == 0 else "",
               f"({PANEL_LETTERS[j]}) {title}")
    fig.suptitle("Bounce-pitch modes: the body's vertical displacement along the wheelbase "
                 "(node = centre of oscillation, dot)", fontsize=12.5)
    _legend(fig, axes)
    return fig
