"""Figures of the handling study (:mod:`rollplane.studies.handling`): the ramp steer against
a_y, the step steer, the frequency response, the sine with dwell (histories and the amplitude
series against FMVSS 126's limits), the fishhook, the lane change's path seen from above and the
tilt table. Tables in (:mod:`rollplane.studies.handling_tables`), Figure out; no physics.
"""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .reproduce import PANEL_LETTERS, _colour, _legend, _style

G = 9.80665
CORNERS = ("FL", "FR", "RL", "RR")
CORNER_STYLES = {"FL": "-", "FR": "--", "RL": "-.", "RR": ":"}


def _grid(n, title, ncols=None, height=3.3, width=5.2):
    ncols = ncols or min(n, 3)
    nrows = -(-n // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(width * ncols, height * nrows + 0.9),
                             squeeze=False, constrained_layout=True)
    fig.suptitle(title, fontsize=12.5)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, axes


def _lines(axes, table, dampers, x, panels, xlabel, **select):
    for j, (column, ylabel, text) in enumerate(panels):
        ax = axes.flat[j]
        for name, label in dampers.items():
            rows = table[table["damper"] == name]
            for key, value in select.items():
                rows = rows[rows[key] == value]
            if rows.empty:
                continue
            ax.plot(rows[x], rows[column], color=_colour(dampers, name), lw=1.5, label=label)
        _style(ax, xlabel, ylabel, f"({PANEL_LETTERS[j]}) {text}")


def ramp_steer_figure(table, dampers, speed, a_deg, rate):
    """Steering-wheel angle, roll and sideslip against |a_y| in the ramp steer (ISO 4138)."""
    table = table.assign(a_y_g=table["a_y"] / G)
    fig, axes = _grid(3, f"ISO 4138 ramp steer, {rate:g} deg/s at {speed * 3.6:.0f} km/h: steer, "
                         "roll and sideslip against lateral acceleration (FMVSS 126's A = "
                         f"{a_deg:.3g} deg)")
    _lines(axes, table, dampers, "a_y_g", (
        ("delta_sw_deg", "steering-wheel angle [deg]", "steering-wheel angle"),
        ("roll_deg", "roll angle [deg]", "roll (negative: out of the right turn)"),
        ("beta_deg", "sideslip at the CG [deg]", "sideslip angle")),
        "lateral acceleration a_y [g]")
    axes.flat[0].axvline(0.3, color="0.4", ls=":", lw=1.0)
    _legend(fig, axes)
    return fig


def step_steer_figure(table, dampers, speed, steer):
    """Steer, yaw rate, a_y and roll against time in the step steer (ISO 7401)."""
    fig, axes = _grid(4, f"ISO 7401 step steer to {steer:.3g} deg at {speed * 3.6:.0f} km/h",
                      ncols=2)
    _lines(axes, table, dampers, "t", (
        ("delta_sw_deg", "steering-wheel angle [deg]", "steering-wheel angle"),
        ("r_deg_s", "yaw rate [deg/s]", "yaw rate"),
        ("a_y", "lateral acceleration [m/s\u00b2]", "lateral acceleration"),
        ("roll_deg", "roll angle [deg]", "roll")), "time [s]")
    _legend(fig, axes)
    return fig


def frequency_response_figure(table, dampers, speed):
    """Yaw-rate and roll gain and phase against steer frequency (ISO 7401, swept sine)."""
    fig, axes = _grid(4, f"Frequency response to the steer at {speed * 3.6:.0f} km/h (swept sine "
                         "0.1-3 Hz, cross-spectral estimate)", ncols=2)
    _lines(axes, table, dampers, "frequency_Hz", (
        ("yaw_rate_gain", "yaw-rate gain [(deg/s)/deg]", "yaw-rate gain"),
        ("yaw_rate_phase_deg", "phase [deg]", "yaw-rate phase"),
        ("roll_gain", "roll gain [deg/deg]", "roll gain (out of the turn)"),
        ("roll_phase_deg", "phase [deg]", "roll phase")), "steer frequency [Hz]")
    for ax in axes.flat:
        ax.set_xscale("log")
    for ax in (axes.flat[1], axes.flat[3]):
        ax.axvline(1.0, color="0.4", ls=":", lw=1.0)
    _legend(fig, axes)
    return fig


def sine_with_dwell_figure(table, dampers, amplitude):
    """Steer, yaw rate and a_y of the sine with dwell at the largest amplitude (FMVSS 126)."""
    fig, axes = _grid(3, f"FMVSS 126 sine with dwell, {amplitude:.3g} deg (the largest "
                         "amplitude of the series)")
    _lines(axes, table, dampers, "t", (
        ("delta_sw_deg", "steering-wheel angle [deg]", "steering-wheel angle"),
        ("r_deg_s", "yaw rate [deg/s]", "yaw rate"),
        ("a_y", "lateral acceleration [m/s\u00b2]", "lateral acceleration")), "time [s]")
    _legend(fig, axes)
    return fig


def sine_with_dwell_series_figure(table, dampers):
    """Yaw-rate ratios (1.00 s, 1.75 s after COS) and lateral displacement against amplitude,
    with the limits of FMVSS 126 S5.2."""
    fig, axes = _grid(3, "FMVSS 126 S5.2 against the steering amplitude (multiples of A)")
    panels = (("yaw_ratio_1_00", "yaw-rate ratio [-]", "yaw rate 1.00 s after COS / peak",
               0.35), ("yaw_ratio_1_75", "yaw-rate ratio [-]",
                       "yaw rate 1.75 s after COS / peak", 0.20),
              ("lateral_displacement_m", "lateral displacement [m]",
               "lateral displacement 1.07 s after BOS", 1.83))
    ended = False
    for j, (column, ylabel, text, limit) in enumerate(panels):
        ax = axes.flat[j]
        for k, (name, label) in enumerate(dampers.items()):
            rows = table[table["damper"] == name]
            colour = _colour(dampers, name)
            ax.plot(rows["scale_A"], rows[column].astype(float), marker="o", color=colour,
                    lw=1.5, label=label)
            # a run that spun out or rolled over: a cross at the top of the panel
            early = rows[rows["status"] != "ok"]
            if len(early) and j < 2:
                ended = True
                # side by side (the pairs often end at the same amplitudes)
                shift = 0.08 * (k - 0.5 * (len(dampers) - 1))
                ax.plot(early["scale_A"] + shift, np.full(len(early), 0.96), ls="none", marker="x",
                        ms=9, mew=2, color=colour, transform=ax.get_xaxis_transform())
        ax.axhline(limit, color="k", ls="--", lw=1.0)
        _style(ax, "steering amplitude [A]", ylabel, f"({PANEL_LETTERS[j]}) {text}")
    if ended:
        fig.text(0.01, 0.01, "x: the run spun out or rolled over (no ratio; it fails S5.2)",
                 fontsize=8.5, color="0.3")
    _legend(fig, axes)
    return fig


def fishhook_figure(table, dampers, speed):
    """Steer, roll, the wheels' lift and the tire loads in the fishhook at ``speed`` [m/s]."""
    fig, axes = _grid(4, f"NHTSA fishhook from {speed / 0.44704:.0f} mph", ncols=2)
    _lines(axes, table, dampers, "t", (
        ("delta_sw_deg", "steering-wheel angle [deg]", "steering-wheel angle"),
        ("roll_deg", "roll angle [deg]", "roll")), "time [s]")
    for j, (stem, ylabel, text, scale) in enumerate(
            (("lift_{c}_m", "lift [mm]", "wheel lift (2 in = 50.8 mm dashed)", 1e3),
             ("F_z{c}", "tire load [N]", "vertical tire loads", 1.0)), start=2):
        ax = axes.flat[j]
        for name, label in dampers.items():
            rows = table[table["damper"] == name]
            for c in CORNERS:
                ax.plot(rows["t"], scale * rows[stem.format(c=c)], color=_colour(dampers, name),
                        ls=CORNER_STYLES[c], lw=1.2, label=f"{label} {c}")
        if j == 2:
            ax.axhline(50.8, color="k", ls="--", lw=1.0)
        _style(ax, "time [s]", ylabel, f"({PANEL_LETTERS[j]}) {text}")
        ax.legend(fontsize=7, ncol=2)
    _legend(fig, axes)
    return fig


def fishhook_series_figure(table, dampers):
    """Peak roll and the smallest tire load against the fishhook's entry speed."""
    fig, axes = _grid(2, "NHTSA fishhook against entry speed")
    table = table.assign(speed_mph=table["speed_m_s"] / 0.44704,
                         peak_roll_abs=table["peak_roll_deg"].abs())
    for j, (column, ylabel, text) in enumerate((
            ("peak_roll_abs", "|peak roll| [deg]", "peak roll"),
            ("min_tire_load_N", "smallest tire load [N]", "smallest tire load (0: lifted)"))):
        ax = axes.flat[j]
        for name, label in dampers.items():
            rows = table[table["damper"] == name]
            ax.plot(rows["speed_mph"], rows[column], marker="o", color=_colour(dampers, name),
                    lw=1.5, label=label)
            lifted = rows[rows["two_wheel_lift"].astype(bool)]
            ax.plot(lifted["speed_mph"], lifted[column], ls="none", marker="x", ms=10,
                    color="k")
        _style(ax, "entry speed [mph]", ylabel, f"({PANEL_LETTERS[j]}) {text}")
    _legend(fig, axes)
    return fig


def lane_change_figure(table, dampers, lanes=None):
    """The path (Y against X, seen from above: +Y to the right is down the page) of each lane
    change run, one panel per damper, one line per speed; the lanes' cone lines when known."""
    fig, axes = _grid(len(dampers), "ISO 3888-2 double lane change: the path seen from above",
                      ncols=1, height=2.8, width=11.0)
    for j, (name, label) in enumerate(dampers.items()):
        ax = axes.flat[j]
        rows = table[table["damper"] == name]
        speeds = sorted(rows["speed_m_s"].unique())
        for k, v in enumerate(speeds):
            run = rows[rows["speed_m_s"] == v]
            ax.plot(run["X"], run["Y"], lw=1.3, color=plt.cm.viridis(k / max(len(speeds) - 1, 1)),
                    label=f"{v * 3.6:.0f} km/h")
        for x0, x1, y_left, y_right in lanes or ():
            ax.plot([x0, x1], [y_left, y_left], color="#d62728", lw=2)
            ax.plot([x0, x1], [y_right, y_right], color="#d62728", lw=2)
        ax.invert_yaxis()
        _style(ax, "X [m]", "Y [m] (right)", f"({PANEL_LETTERS[j]}) {label}")
        ax.legend(fontsize=8, ncol=len(speeds))
    return fig


def tilt_table_figure(table, threshold_deg):
    """Tire loads against the tilt angle, the first lift marked."""
    fig, axes = _grid(1, "Tilt table: tire loads as gravity tilts in the roll plane")
    ax = axes.flat[0]
    for c in CORNERS:
        ax.plot(table["tilt_deg"], table[f"F_z{c}"], ls=CORNER_STYLES[c], lw=1.5, label=c)
    if threshold_deg is not None and np.isfinite(threshold_deg):
        ax.axvline(threshold_deg, color="k", ls="--", lw=1.0,
                   label=f"first lift {threshold_deg:.3g} deg")
    _style(ax, "tilt angle [deg]", "tire load [N]", "(a) vertical tire loads")
    ax.legend(fontsize=8)
    return fig
