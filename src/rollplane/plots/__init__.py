"""Figures (matplotlib, Agg): time histories, sweeps; saved as PNG and SVG with labelled axes.

Plotting is kept out of the model and the results: every function takes results or tables and
returns a Figure; :func:`save_figure` writes it atomically.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ..labels import DAMPER_LABELS, damper_label  # noqa: E402,F401  (shared with the studies)
from ..results import UNITS, write_atomic  # noqa: E402

# the same colour for the same damper in every figure
DAMPER_COLOURS = {"linear": "#1f77b4", "bilinear_0.2_2": "#d62728", "bilinear_0.1_5": "#2ca02c"}
_FALLBACK = ("#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf")


def damper_colour(label, index=0):
    """Colour of a damper label (fixed for the three dampers of STUDIES.md)."""
    return DAMPER_COLOURS.get(label, _FALLBACK[index % len(_FALLBACK)])


def axis_label(name, text=None):
    """``text [unit]`` for a signal name."""
    return f"{text or name} [{UNITS.get(name, '-')}]"


MAIN_SIGNALS = (("z_s_ddot", "sprung vertical acceleration"), ("roll_deg", "roll angle"),
                ("camber_L_deg", "camber left"), ("camber_R_deg", "camber right"),
                ("F_tL", "tire force left"), ("F_tR", "tire force right"),
                ("dl_L", "strut deflection left"), ("dl_R", "strut deflection right"))
# the full vehicle's (FULLCAR.md 6): body motions, then one panel per quantity with all corners
FULL_BODY_SIGNALS = (("z_s_ddot", "sprung vertical acceleration"), ("pitch_deg", "pitch angle"),
                     ("roll_deg", "roll angle"))
FULL_CORNER_SIGNALS = (("camber_{c}_deg", "camber"), ("F_t{c}", "tire force"),
                       ("dl_{c}", "strut deflection"))
CORNER_NAMES = ("FL", "FR", "RL", "RR")


def timeseries_figure(result, title=None):
    """The main signals of one run against time (a full vehicle's: body, then every corner)."""
    t = result.time
    if "pitch_deg" in result.columns:
        fig, axes = plt.subplots(3, 2, figsize=(11, 9), sharex=True, constrained_layout=True)
        panels = [((name,), text, name) for name, text in FULL_BODY_SIGNALS] + [
            (tuple(name.format(c=c) for c in CORNER_NAMES), text, name.format(c="FL"))
            for name, text in FULL_CORNER_SIGNALS]
        for ax, (names, text, unit_of) in zip(axes.flat, panels):
            for name in names:
                ax.plot(t, result[name], lw=1.2, label=name if len(names) > 1 else None)
            ax.set_ylabel(axis_label(unit_of, text))
            if len(names) > 1:
                ax.legend(fontsize=8, ncol=2)
            ax.grid(True, alpha=0.3)
    else:
        fig, axes = plt.subplots(4, 2, figsize=(11, 10), sharex=True, constrained_layout=True)
        for ax, (name, text) in zip(axes.flat, MAIN_SIGNALS):
            ax.plot(t, result[name], lw=1.2)
            ax.set_ylabel(axis_label(name, text))
            ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    meta = result.metadata
    fig.suptitle(title or f"{meta.get('input')} at {meta.get('speed_m_s', 0):g} m/s, "
                          f"damper {meta.get('damper')}, {meta.get('preset')} preset")
    return fig


def save_figure(fig, stem, formats=("png", "svg")):
    """Save ``fig`` as ``stem.png`` and ``stem.svg`` (atomically) and close it."""
    stem = Path(stem)
    try:
        for fmt in formats:
            write_atomic(stem.with_suffix(f".{fmt}"),
                         lambda handle, fmt=fmt: fig.savefig(handle, format=fmt, dpi=120),
                         mode="wb")
    finally:
        plt.close(fig)
