"""Figures of the validation study (:mod:`rollplane.validate`): overlays of the multibody engine
and both presets, their differences over time, and the worst difference per case."""
from __future__ import annotations

import numpy as np

from . import axis_label, plt

OVERLAY_SIGNALS = (("z_s_ddot", "sprung vertical acceleration"), ("roll_deg", "roll angle"),
                   ("camber_R_deg", "camber right"), ("dl_R", "strut deflection right"),
                   ("F_tL", "tire force left"), ("F_tR", "tire force right"))
FULL_OVERLAY_SIGNALS = (("z_s_ddot", "sprung vertical acceleration"), ("pitch_deg", "pitch angle"),
                        ("roll_deg", "roll angle"), ("dl_FR", "strut deflection front right"),
                        ("F_tFR", "tire force front right"), ("F_tRR", "tire force rear right"))
ENGINE_STYLE = {"multibody": {"color": "0.55", "lw": 3.0, "label": "multibody (Exudyn)"},
                "exact": {"color": "#1f77b4", "lw": 1.2, "ls": "--", "label": "exact preset"},
                "paper": {"color": "#d62728", "lw": 1.0, "ls": ":", "label": "paper preset"}}


def overlay_signals(run):
    """The six signals drawn for a run: the half-car's or the full vehicle's."""
    return FULL_OVERLAY_SIGNALS if "pitch_deg" in run.columns else OVERLAY_SIGNALS


def overlay_figure(case_result):
    """Main signals of one case: multibody engine, exact and paper presets on one axis each."""
    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True, constrained_layout=True)
    runs = {"multibody": case_result.multibody, "exact": case_result.exact,
            "paper": case_result.paper}
    for ax, (name, text) in zip(axes.flat, overlay_signals(case_result.multibody)):
        for label, run in runs.items():
            ax.plot(run.time, run[name], **ENGINE_STYLE[label])
        ax.set_ylabel(axis_label(name, text))
        ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    axes.flat[0].legend(loc="best", fontsize=8)
    fig.suptitle(f"{case_result.case.name}: {case_result.case.description}")
    return fig


def difference_figure(case_result):
    """``|preset - multibody| / range`` over time for the overlay signals, both presets."""
    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True, constrained_layout=True)
    reference = case_result.multibody
    floor = 1e-12   # a log axis cannot show exact agreement (zero); plotted at this floor
    for ax, (name, text) in zip(axes.flat, overlay_signals(reference)):
        span = float(np.ptp(reference[name]))
        for label in ("exact", "paper"):
            run = getattr(case_result, label)
            if span > 0.0:
                relative = np.abs(run[name] - reference[name]) / span
                ax.semilogy(run.time, np.maximum(relative, floor), color=ENGINE_STYLE[label]
                            ["color"], lw=1.0, label=ENGINE_STYLE[label]["label"])
        ax.axhline(1e-4, color="k", lw=0.8, ls="--", label="tolerance 1e-4")
        ax.set_ylabel(f"{text}\n|diff| / range [-]")
        ax.set_ylim(floor, 10.0)
        ax.grid(True, which="major", alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    axes.flat[0].legend(loc="best", fontsize=8)
    fig.suptitle(f"{case_result.case.name}: differences against the multibody engine")
    return fig


def summary_figure(summary):
    """Worst relative difference of each case (over all measures), exact and paper presets."""
    cases = summary["cases"]
    names = [c["name"] for c in cases]
    x = np.arange(len(names))
    fig, ax = plt.subplots(figsize=(max(6.0, 1.3 * len(names) + 2.0), 4.5),
                           constrained_layout=True)
    for offset, label in ((-0.2, "exact"), (0.2, "paper")):
        values = [max(c[f"{label}_max_rel_diff"], 1e-12) for c in cases]
        ax.bar(x + offset, values, width=0.4, color=ENGINE_STYLE[label]["color"],
               label=ENGINE_STYLE[label]["label"])
    ax.axhline(summary["tolerance"], color="k", lw=0.8, ls="--",
               label=f"tolerance {summary['tolerance']:.0e}")
    ax.set_yscale("log")
    ax.set_xticks(x, [n + (" (lift-off)" if c["lift_off"] else "") for n, c in zip(names, cases)],
                  rotation=20, ha="right")
    ax.set_ylabel("max |preset - multibody| / range [-]")
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{summary['vehicle']}: worst difference over {len(summary['measures'])} "
                 "measures")
    return fig
