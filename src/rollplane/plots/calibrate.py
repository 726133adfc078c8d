"""Figures of a comparison or calibration against measured runs (docs/calibration.md).

* :func:`overlay_figure`: per measured channel, the measurement and one or more model curves
  (start and fitted, or the model of a comparison) against time, with the residuals
  (model minus measurement) beside each;
* :func:`correlation_figure`: the correlation matrix of the fitted parameters.
"""
from __future__ import annotations

import numpy as np

from . import axis_label, plt

MEASURED_STYLE = {"color": "0.45", "lw": 0.8, "label": "measured"}
MODEL_STYLES = ({"color": "#1f77b4", "lw": 1.3, "ls": "--"},
                {"color": "#d62728", "lw": 1.3, "ls": "-"})


MAX_CHANNELS_PER_FIGURE = 8


def overlay_figure(run, curves, title=None, channels=None):
    """Measured channels of one run against model curves, with their residuals.

    Parameters
    ----------
    run : rollplane.measured.MeasuredRun
    curves : dict of str to dict
        ``{label: {channel: model values at the measured times}}``, e.g.
        ``{"start": ..., "fitted": ...}`` (at most two).
    title : str, optional
    channels : sequence of str, optional
        The channels shown (default: all of the run's).

    Returns
    -------
    matplotlib.figure.Figure
    """
    names = tuple(run.channel_names if channels is None else channels)
    height = 2.3 * len(names) + 0.8
    fig, axes = plt.subplots(len(names), 2, figsize=(12, height), squeeze=False, sharex=True,
                             gridspec_kw={"width_ratios": (2.2, 1)})
    # fixed margins: a layout engine would redraw these dense noisy lines several times
    fig.subplots_adjust(left=0.08, right=0.985, bottom=0.5 / height, top=1 - 0.55 / height,
                        hspace=0.12, wspace=0.22)
    t = run.time
    for row, name in zip(axes, names):
        signal_ax, residual_ax = row
        signal_ax.plot(t, run.channels[name], **MEASURED_STYLE)
        # one curve (a comparison) is drawn solid, two as start (dashed) and fitted (solid)
        for (label, values), style in zip(curves.items(), MODEL_STYLES[-len(curves):]):
            signal_ax.plot(t, values[name], label=label if label.startswith("model")
                           else f"model, {label}", **style)
            residual_ax.plot(t, values[name] - run.channels[name], label=label,
                             **dict(style, lw=0.9))
        signal_ax.set_ylabel(axis_label(name))
        residual_ax.axhline(0.0, color="0.6", lw=0.6)
        residual_ax.set_ylabel(f"model - measured [{axis_label(name).split('[')[-1]}")
        for ax in row:
            ax.grid(True, alpha=0.3)
    axes[0, 0].legend(loc="best", fontsize=8)
    axes[0, 1].set_title("residual", fontsize=10)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title or f"run {run.name}")
    return fig


def correlation_figure(names, correlation, limit=None):
    """The correlation matrix of fitted parameters as a labelled colour map.

    Parameters
    ----------
    names : sequence of str
    correlation : ndarray (n, n)
        NaN where a parameter is undetermined (shown blank).
    limit : float, optional
        Magnitude above which a cell is marked as "cannot separate" (bold text).
    """
    corr = np.asarray(correlation, dtype=float)
    n = len(names)
    size = 1.1 * n + 2.5
    fig, ax = plt.subplots(figsize=(size + 1.2, size), constrained_layout=True)
    image = ax.imshow(np.ma.masked_invalid(corr), vmin=-1.0, vmax=1.0, cmap="RdBu_r")
    ax.set_xticks(range(n), labels=names, rotation=35, ha="right")
    ax.set_yticks(range(n), labels=names)
    for i in range(n):
        for j in range(n):
            value = corr[i, j]
            text = "n/a" if not np.isfinite(value) else f"{value:+.2f}"
            strong = limit is not None and i != j and np.isfinite(value) and abs(value) > limit
            ax.text(j, i, text, ha="center", va="center", fontsize=9,
                    fontweight="bold" if strong else "normal",
                    color="white" if np.isfinite(value) and abs(value) > 0.6 else "black")
    fig.colorbar(image, ax=ax, label="correlation [-]", shrink=0.8)
    ax.set_title("correlation of the estimates")
    return fig
