"""Figures 3-9 of the paper (STUDIES.md, "Figures of the paper") and the preset comparison.

Every function takes the tidy tables built by :mod:`rollplane.studies.reproduce` (one row per
sample or per speed, with ``input`` and ``damper`` columns) and returns a matplotlib Figure; no
physics here. ``dampers`` is an ordered mapping ``name -> legend label`` (see :func:`damper_label`);
colours come from :func:`rollplane.plots.damper_colour`, so a damper has the same colour in every
figure. ``inputs`` maps an input name (``bump``, ``pothole``) to its title text.
"""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from . import DAMPER_LABELS, axis_label, damper_colour, damper_label  # noqa: F401

# legend labels of the three dampers of STUDIES.md (names are those of the vehicle file)
SIGNAL_TEXT = {
    "z_s_ddot": "sprung-mass vertical acceleration",
    "roll_deg": "roll angle",
    "roll_rate_deg_s": "roll rate",
    "camber_L_deg": "camber, left wheel",
    "camber_R_deg": "camber, right wheel",
    "nlt": "normalized load transfer",
    "a_y": "lateral acceleration",
    # the full vehicle's (FULLCAR.md 6; figures of rollplane.plots.reproduce_full)
    "pitch_deg": "pitch angle",
    "pitch_rate_deg_s": "pitch rate",
    "a_x": "longitudinal acceleration",
    "nlt_front": "normalized load transfer, front axle",
    "nlt_rear": "normalized load transfer, rear axle",
    "dive_front_mm": "dive, front axle",
    "dive_rear_mm": "dive, rear axle",
    **{f"camber_{c}_deg": f"camber, {w} wheel" for c, w in (
        ("FL", "front-left"), ("FR", "front-right"), ("RL", "rear-left"), ("RR", "rear-right"))},
    **{f"F_t{c}": f"tire force, {w} wheel" for c, w in (
        ("FL", "front-left"), ("FR", "front-right"), ("RL", "rear-left"), ("RR", "rear-right"))},
}
# units of the study's derived columns (the model's columns have theirs in results.UNITS)
DERIVED_UNITS = {"dive_front_mm": "mm", "dive_rear_mm": "mm"}
SHORT_TEXT = {"z_s_ddot": "vertical acceleration", "roll_deg": "roll",
              "roll_rate_deg_s": "roll rate", "camber_L_deg": "camber left",
              "camber_R_deg": "camber right", "nlt": "NLT"}
PRESET_STYLES = {"paper": "-", "exact": "--"}
PANEL_LETTERS = "abcdefgh"
SIGNED_PEAK_NOTE = ("\npeak = the sample of largest magnitude, with its sign; a line breaks "
                    "where the largest excursion changes direction")


def _axis_label(signal, text):
    if signal in DERIVED_UNITS:
        return f"{text} [{DERIVED_UNITS[signal]}]"
    return axis_label(signal, text)


def _colour(dampers, name):
    return damper_colour(name, list(dampers).index(name))


def _style(ax, xlabel, ylabel, title):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10.5)
    ax.grid(True, alpha=0.3)
    ax.axhline(0.0, color="0.6", lw=0.6, zorder=0)


def _legend(fig, axes, extra=()):
    handles, labels = axes.flat[0].get_legend_handles_labels()
    handles, labels = list(handles) + [h for h, _ in extra], list(labels) + [t for _, t in extra]
    fig.legend(handles, labels, loc="outside lower center", ncol=min(len(labels), 4),
               frameon=False)


def _rows_figure(table, x, columns, dampers, row_keys, row_titles, title, xlabel, ylabels,
                 row_column="input", figsize=None, marker=None, break_sign=False):
    """Grid: one row per ``row_keys`` value, one column per signal, one line per damper.

    ``break_sign``: do not join points of opposite sign (a signed peak jumps from one lobe of the
    response to the other there; a joining line would suggest values in between).
    """
    n_rows, n_cols = len(row_keys), len(columns)
    fig, axes = plt.subplots(n_rows, n_cols, figsize=figsize or (5.6 * n_cols, 3.6 * n_rows + 0.9),
                             squeeze=False, constrained_layout=True, sharex=True)
    for i, key in enumerate(row_keys):
        rows = table[table[row_column] == key] if row_column else table
        for j, column in enumerate(columns):
            ax = axes[i, j]
            for name, label in dampers.items():
                data = rows[rows["damper"] == name]
                xs, ys = np.asarray(data[x], float), np.asarray(data[column], float)
                if break_sign:
                    xs, ys = _break_at_sign_change(xs, ys)
                ax.plot(xs, ys, color=_colour(dampers, name), lw=1.5, label=label,
                        marker=marker, markersize=3)
            _style(ax, xlabel if i == n_rows - 1 else "", ylabels[j],
                   f"({PANEL_LETTERS[j]}) {SIGNAL_TEXT.get(_signal(column), column)}"
                   + (f" \u2014 {row_titles[key]}" if row_titles.get(key) else ""))
    fig.suptitle(title, fontsize=12.5)
    _legend(fig, axes)
    return fig


def _break_at_sign_change(x, y):
    """Insert a gap (NaN) between neighbouring samples of opposite sign."""
    flips = np.flatnonzero(np.sign(y[:-1]) * np.sign(y[1:]) < 0) + 1
    return np.insert(x, flips, np.nan), np.insert(y, flips, np.nan)


def _signal(column):
    return column[5:] if column.startswith("peak_") else column


def _peak_label(signal):
    return axis_label(signal, f"peak {SIGNAL_TEXT[signal]}")


def time_histories_figure(table, signals, dampers, inputs, title):
    """Time histories ``table[signals]`` against ``t``: rows = inputs, columns = signals."""
    return _rows_figure(table, "t", list(signals), dampers, list(inputs), dict(inputs), title,
                        "time [s]", [_axis_label(s, SIGNAL_TEXT[s]) for s in signals])


def sweep_figure(table, signals, dampers, inputs, title):
    """Peaks ``table[peak_<signal>]`` against ``speed_m_s``: rows = inputs, columns = signals."""
    return _rows_figure(table, "speed_m_s", [f"peak_{s}" for s in signals], dampers,
                        list(inputs), dict(inputs), title + SIGNED_PEAK_NOTE,
                        "forward speed V [m/s]", [_peak_label(s) for s in signals], marker="o",
                        break_sign=True)


def figure_3(table, dampers, inputs, speed):
    """Fig. 3: (a) sprung-mass vertical acceleration and (b) roll angle at ``speed`` [m/s]."""
    return time_histories_figure(
        table, ("z_s_ddot", "roll_deg"), dampers, inputs,
        f"Fig. 3 \u2014 sprung-mass vertical acceleration and roll, V = {speed:g} m/s")


def figure_4(table, dampers, inputs, speed):
    """Fig. 4: camber variation of (a) the left (unexcited) and (b) the right (excited) wheel."""
    return time_histories_figure(
        table, ("camber_L_deg", "camber_R_deg"), dampers, inputs,
        f"Fig. 4 \u2014 camber variation of the left (unexcited) and right (excited) wheel, "
        f"V = {speed:g} m/s")


def figure_5(table, dampers, inputs):
    """Fig. 5: peak sprung-mass vertical acceleration (a) and peak roll (b) versus speed."""
    return sweep_figure(table, ("z_s_ddot", "roll_deg"), dampers, inputs,
                        "Fig. 5 \u2014 peak vertical acceleration and peak roll versus speed")


def figure_6(table, dampers, inputs):
    """Fig. 6: peak camber variation of the left (a) and right (b) wheel versus speed."""
    return sweep_figure(table, ("camber_L_deg", "camber_R_deg"), dampers, inputs,
                        "Fig. 6 \u2014 peak camber variation versus speed")


def figure_7(table, dampers, inputs, liftoff):
    """Fig. 7: peak normalized load transfer versus speed, with each lift-off speed marked.

    ``liftoff[input][damper]`` is the lift-off speed [m/s] or None.
    """
    panels = [[(key, "peak_nlt", liftoff[key], inputs[key]) for key in inputs]]
    return nlt_figure(table, dampers, panels,
                      "Fig. 7 \u2014 peak normalized load transfer |F_tR \u2212 F_tL| / "
                      "(F_tR + F_tL) versus speed")


def nlt_figure(table, dampers, panels, title):
    """Peak NLT against speed with the lift-off speeds marked, a grid of panels.

    ``panels`` is a list of rows, each a list of ``(input, column, liftoff, title)``: the rows of
    ``table`` with that ``input``, the peak-NLT ``column``, ``liftoff[damper]`` the lift-off
    speed [m/s] or None, and the panel title.
    """
    n_rows, n_cols = len(panels), len(panels[0])
    fig, axes = plt.subplots(n_rows, n_cols, figsize=(5.8 * n_cols, 4.6 * n_rows),
                             squeeze=False, constrained_layout=True, sharey=True)
    for i, row in enumerate(panels):
        for j, (key, column, liftoff, panel_title) in enumerate(row):
            ax = axes[i, j]
            rows = table[table["input"] == key]
            ax.axhline(1.0, color="0.3", lw=1.0, ls=":", zorder=1)
            ax.text(rows["speed_m_s"].min(), 1.0, "NLT = 1: a wheel lifts off", va="bottom",
                    fontsize=8.5, color="0.3")
            notes = []
            # lift-off markers from large to small, so that equal speeds stay visible
            sizes = np.linspace(14, 7, max(len(dampers), 2))
            for k, (name, label) in enumerate(dampers.items()):
                data = rows[rows["damper"] == name]
                colour = _colour(dampers, name)
                ax.plot(data["speed_m_s"], data[column], color=colour, lw=1.5, marker="o",
                        markersize=3, label=label)
                speed = liftoff[name]
                if speed is not None:
                    ax.plot([speed], [1.0], marker="v", markersize=sizes[k], color=colour,
                            markeredgecolor="k", zorder=5 + k)
                    notes.append(f"{label}: {speed:g} m/s")
                else:
                    notes.append(f"{label}: none")
            ax.text(0.97, 0.04, "lift-off speed\n" + "\n".join(notes), transform=ax.transAxes,
                    va="bottom", ha="right", fontsize=8.5,
                    bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "0.8"})
            ax.set_ylim(0.0, 1.12)
            _style(ax, "forward speed V [m/s]" if i == n_rows - 1 else "",
                   _peak_label(column[5:]) if j == 0 else "",
                   f"({PANEL_LETTERS[i * n_cols + j]}) {panel_title}")
    fig.suptitle(title, fontsize=12.5)
    marker = plt.Line2D([], [], ls="", marker="v", markersize=9, color="0.5",
                        markeredgecolor="k")
    _legend(fig, axes, extra=((marker, "lift-off speed (lowest speed with NLT = 1)"),))
    return fig


def _lateral_figure(table, signals, dampers, title, panel_titles, input_column="a_y",
                    input_text="lateral acceleration"):
    """One panel per signal against time; the input (grey, right axis) in the first."""
    return input_step_figure(table, signals, dampers, title, panel_titles, input_column,
                             input_text)


def input_step_figure(table, signals, dampers, title, panel_titles, input_column, input_text):
    """Time histories of a step-input run: one panel per signal, one line per damper, the input
    ``table[input_column]`` (grey dashed, right axis) in the first panel."""
    fig, axes = plt.subplots(1, len(signals), figsize=(5.8 * len(signals), 4.4), squeeze=False,
                             constrained_layout=True, sharex=True)
    for j, signal in enumerate(signals):
        ax = axes[0, j]
        for name, label in dampers.items():
            data = table[table["damper"] == name]
            ax.plot(data["t"], data[signal], color=_colour(dampers, name), lw=1.5, label=label)
        _style(ax, "time [s]", _axis_label(signal, SIGNAL_TEXT[signal]),
               f"({PANEL_LETTERS[j]}) {panel_titles[j]}")
    extra = ()
    if input_column in table:
        first = table[table["damper"] == next(iter(dampers))]
        values = first[input_column]
        twin = axes[0, 0].twinx()
        (line,) = twin.plot(first["t"], values, color="0.55", lw=1.1, ls="--")
        twin.set_ylabel(axis_label(input_column, f"{input_text} (input)"), color="0.4")
        twin.tick_params(axis="y", colors="0.4")
        low, high = min(0.0, float(values.min())), max(0.0, float(values.max()))
        # the input's curve above (or, for a negative step, below) the responses
        if high > -low:
            twin.set_ylim(low - 0.05 * (high - low), high + 0.6 * (high - low))
        else:
            twin.set_ylim(low - 0.6 * (high - low), high + 0.05 * (high - low))
        extra = ((line, f"{input_text} {input_column} (input, right axis)"),)
    fig.suptitle(title, fontsize=12.5)
    _legend(fig, axes, extra=extra)
    return fig


def figure_8(table, dampers, a_max):
    """Fig. 8: (a) roll angle and (b) roll rate under the rounded-step lateral acceleration."""
    return _lateral_figure(table, ("roll_deg", "roll_rate_deg_s"), dampers,
                           f"Fig. 8 \u2014 roll response to a {a_max:g} m/s\u00b2 rounded-step "
                           "lateral acceleration", ("roll angle", "roll rate"))


def figure_9(table, dampers, a_max, inner):
    """Fig. 9: camber of the left and right wheel in the lateral run (``inner``: 'left'/'right')."""
    left = "inner" if inner == "left" else "outer"
    right = "outer" if inner == "left" else "inner"
    return _lateral_figure(table, ("camber_L_deg", "camber_R_deg"), dampers,
                           f"Fig. 9 \u2014 camber variation under a {a_max:g} m/s\u00b2 "
                           "rounded-step lateral acceleration",
                           (f"camber, left ({left}) wheel", f"camber, right ({right}) wheel"))


def _preset_legend(fig, axes, dampers, presets):
    handles = [plt.Line2D([], [], color=_colour(dampers, name), lw=1.8) for name in dampers]
    labels = list(dampers.values())
    handles += [plt.Line2D([], [], color="0.3", lw=1.5, ls=PRESET_STYLES.get(p, ":"))
                for p in presets]
    labels += [f"{p} preset" for p in presets]
    fig.legend(handles, labels, loc="outside lower center", ncol=min(len(labels), 5),
               frameon=False)


def presets_sweep_figure(table, dampers, inputs, signals=("z_s_ddot", "roll_deg",
                                                           "camber_R_deg", "nlt")):
    """Peaks versus speed of two presets (line style) for each damper (colour)."""
    presets = list(dict.fromkeys(table["preset"]))
    keys = list(inputs)
    fig, axes = plt.subplots(len(keys), len(signals), squeeze=False, sharex=True,
                             figsize=(4.1 * len(signals), 3.4 * len(keys) + 1.1),
                             constrained_layout=True)
    for i, key in enumerate(keys):
        for j, signal in enumerate(signals):
            ax = axes[i, j]
            for preset in presets:
                for name in dampers:
                    data = table[(table["input"] == key) & (table["damper"] == name)
                                 & (table["preset"] == preset)]
                    xs, ys = _break_at_sign_change(np.asarray(data["speed_m_s"], float),
                                                   np.asarray(data[f"peak_{signal}"], float))
                    ax.plot(xs, ys, lw=1.4, color=_colour(dampers, name),
                            ls=PRESET_STYLES.get(preset, ":"))
            _style(ax, "forward speed V [m/s]" if i == len(keys) - 1 else "",
                   axis_label(signal, f"peak {SHORT_TEXT[signal]}"),
                   f"({PANEL_LETTERS[j]}) {SHORT_TEXT[signal]} \u2014 {inputs[key].split(',')[0]}")
    fig.suptitle(f"Kinematics presets compared: {' vs '.join(presets)} \u2014 peaks versus speed"
                 + SIGNED_PEAK_NOTE, fontsize=12.5)
    _preset_legend(fig, axes, dampers, presets)
    return fig


def presets_lateral_figure(table, dampers, a_max,
                           signals=("roll_deg", "roll_rate_deg_s", "camber_L_deg",
                                    "camber_R_deg")):
    """Lateral-run time histories of two presets (line style) for each damper (colour)."""
    presets = list(dict.fromkeys(table["preset"]))
    n_cols = 2
    n_rows = (len(signals) + 1) // 2
    fig, axes = plt.subplots(n_rows, n_cols, squeeze=False, sharex=True,
                             figsize=(11.5, 3.6 * n_rows + 0.9), constrained_layout=True)
    for k, signal in enumerate(signals):
        ax = axes.flat[k]
        for preset in presets:
            for name in dampers:
                data = table[(table["damper"] == name) & (table["preset"] == preset)]
                ax.plot(data["t"], data[signal], lw=1.4, color=_colour(dampers, name),
                        ls=PRESET_STYLES.get(preset, ":"))
        _style(ax, "time [s]" if k >= len(signals) - n_cols else "",
               axis_label(signal, SIGNAL_TEXT[signal]),
               f"({PANEL_LETTERS[k]}) {SIGNAL_TEXT[signal]}")
    fig.suptitle(f"Kinematics presets compared: {' vs '.join(presets)} \u2014 {a_max:g} m/s\u00b2 "
                 "rounded-step lateral acceleration", fontsize=12.5)
    _preset_legend(fig, axes, dampers, presets)
    return fig
