"""Figures of a damper synthesis (SYNTHESIS.md 5): the front, the design space, the knee's runs.

Every function takes tables (pandas DataFrames of :func:`rollplane.synthesis.synthesize`) or
simulation results and returns a matplotlib Figure; nothing here computes physics. The three
dampers of STUDIES.md keep their colours of every other figure
(:func:`rollplane.plots.damper_colour`); the knee design is a black-edged gold star everywhere.
"""
from __future__ import annotations

import numpy as np

from . import axis_label, damper_colour, plt

KNEE_STYLE = {"marker": "*", "s": 260, "facecolor": "#ffbf00", "edgecolor": "black",
              "linewidth": 1.0, "zorder": 6}
PAPER_MARKERS = {"linear": "s", "bilinear_0.2_2": "D", "bilinear_0.1_5": "^"}
FRONT_COLOUR = "#ff7f0e"
OTHER_COLOUR = "#c7c7c7"
RESPONSE_SIGNALS = (("z_s_ddot", "sprung vertical acceleration"), ("roll_deg", "roll angle"),
                    ("camber_L_deg", "camber left"), ("camber_R_deg", "camber right"))
FULL_RESPONSE_SIGNALS = (("z_s_ddot", "sprung vertical acceleration"), ("roll_deg", "roll angle"),
                         ("pitch_deg", "pitch angle"), ("camber_FR_deg", "camber front right"),
                         ("camber_RR_deg", "camber rear right"))


def _paper_style(label, index):
    return {"marker": PAPER_MARKERS.get(label, "o"), "s": 80, "color": damper_colour(label, index),
            "edgecolor": "black", "linewidth": 0.8, "zorder": 5}


def pareto_matrix_figure(table, objectives, labels, paper=None, knee_id=None, title=None):
    """Scatter matrix of the objectives: all feasible designs, the front, paper dampers, knee.

    Parameters
    ----------
    table : pandas.DataFrame
        ``all`` table (columns: the objectives, ``feasible``, ``pareto``, ``design_id``).
    objectives : sequence of str
        Objective columns, in order.
    labels : dict
        Objective name -> axis label with unit.
    paper : pandas.DataFrame, optional
        Paper dampers (``damper`` column and the objectives).
    knee_id : int, optional
        ``design_id`` of the knee.
    title : str, optional
    """
    names = list(objectives)
    m = len(names)
    size = max(1, m - 1)
    fig, axes = plt.subplots(size, size, figsize=(3.6 * size + 1.5, 3.3 * size + 0.8),
                             squeeze=False, constrained_layout=True)
    feasible = table[table["feasible"]]
    front = feasible[feasible["pareto"]]
    others = feasible[~feasible["pareto"]]
    knee = table[table["design_id"] == knee_id] if knee_id is not None else table.iloc[0:0]
    handles = {}
    for row in range(size):
        for col in range(size):
            ax = axes[row, col]
            i, j = row + 1, col          # y objective i, x objective j (lower triangle)
            if j >= i:
                ax.axis("off")
                continue
            x, y = names[j], names[i]
            handles["other designs"] = ax.scatter(others[x], others[y], s=8, color=OTHER_COLOUR,
                                                  lw=0, zorder=1)
            order = np.argsort(front[x].to_numpy())
            handles["Pareto front"] = ax.scatter(front[x].to_numpy()[order],
                                                 front[y].to_numpy()[order], s=16,
                                                 color=FRONT_COLOUR, edgecolor="#8c3c00",
                                                 linewidth=0.3, zorder=3)
            if paper is not None:
                for k, (_, prow) in enumerate(paper.iterrows()):
                    if np.isfinite(prow[x]) and np.isfinite(prow[y]):
                        handles[f"paper: {prow['damper']}"] = ax.scatter(
                            prow[x], prow[y], **_paper_style(prow["damper"], k))
            if len(knee):
                handles["knee"] = ax.scatter(knee[x], knee[y], **KNEE_STYLE)
            ax.grid(True, alpha=0.3)
            if row == size - 1:
                ax.set_xlabel(labels[x])
            if col == 0:
                ax.set_ylabel(labels[y])
    legend_ax = axes[0, size - 1] if size > 1 else axes[0, 0]
    if size > 1:
        legend_ax.legend(list(handles.values()), list(handles.keys()), loc="upper right",
                         frameon=True, fontsize=9)
    else:
        legend_ax.legend(list(handles.values()), list(handles.keys()), fontsize=8)
    fig.suptitle(title or f"Pareto front: {len(front)} of {len(table)} designs non-dominated")
    return fig


def design_space_figure(table, variables, labels, paper_coords=None, knee_id=None, title=None,
                        max_rank=10):
    """The design space, every design coloured by its non-dominated rank.

    Parameters
    ----------
    table : pandas.DataFrame
        ``all`` table (the variables, ``rank``, ``feasible``, ``design_id``).
    variables : sequence of str
        Variable columns.
    labels : dict
        Variable name -> axis label with unit.
    paper_coords : dict, optional
        ``{damper label: {variable: value}}`` (only the variables it has are plotted).
    knee_id : int, optional
    max_rank : int
        Ranks above this share the last colour.
    """
    names = list(variables)
    pairs = [(names[a], names[b]) for a in range(len(names)) for b in range(a + 1, len(names))]
    single = not pairs
    if single:
        pairs = [(names[0], "rank")]
    n = len(pairs)
    cols = min(3, n)
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols + 1.2, 4.4 * rows),
                             squeeze=False, constrained_layout=True)
    ranked = table[table["feasible"]]
    unranked = table[~table["feasible"]]
    cmap = plt.get_cmap("viridis_r", max_rank)
    scatter = None
    for ax, (x, y) in zip(axes.flat, pairs):
        ranks = ranked["rank"].astype(float).clip(upper=max_rank).to_numpy()
        scatter = ax.scatter(ranked[x], ranked[y] if not single else ranked["rank"], c=ranks,
                             cmap=cmap, vmin=0.5, vmax=max_rank + 0.5, s=22, lw=0, zorder=2)
        front = ranked[ranked["rank"] == 1]
        ax.scatter(front[x], front[y] if not single else front["rank"], s=34, facecolor="none",
                   edgecolor="black", linewidth=0.7, zorder=3, label="Pareto front (rank 1)")
        if len(unranked):
            ax.scatter(unranked[x], unranked[y] if not single else np.zeros(len(unranked)),
                       marker="x", s=20, color="#7f7f7f", zorder=2, label="infeasible or failed")
        if paper_coords:
            for k, (label, coords) in enumerate(paper_coords.items()):
                if x in coords and (single or y in coords):
                    ax.scatter(coords[x], coords[y] if not single else 0.0,
                               label=f"paper: {label}", **_paper_style(label, k))
        knee = table[table["design_id"] == knee_id] if knee_id is not None else table.iloc[0:0]
        if len(knee):
            ax.scatter(knee[x], knee[y] if not single else knee["rank"].astype(float),
                       label="knee", **KNEE_STYLE)
        ax.set_xlabel(labels[x])
        ax.set_ylabel(labels[y] if not single else "non-dominated rank [-]")
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    handles, names_ = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, names_, loc="outside lower center", ncol=min(3, len(handles)),
               fontsize=8, frameon=False)
    if scatter is not None:
        bar = fig.colorbar(scatter, ax=axes.ravel().tolist(), ticks=range(1, max_rank + 1),
                           shrink=0.9)
        bar.set_label(f"non-dominated rank [-] ({max_rank} = {max_rank} or more)")
    fig.suptitle(title or "Design space coloured by non-dominated rank (1 = Pareto front)")
    return fig


def responses_figure(responses, title=None, legend_labels=None):
    """Time histories of the knee design beside the paper's dampers.

    Parameters
    ----------
    responses : dict
        ``{design label: {case label: SimulationResult}}``; the paper's dampers by their
        STUDIES.md labels, the knee under any other label (drawn black).
    legend_labels : dict, optional
        Design label -> text in the legend.
    """
    legend_labels = legend_labels or {}
    case_labels = list(next(iter(responses.values())).keys())
    first = next(iter(next(iter(responses.values())).values()))
    signals = FULL_RESPONSE_SIGNALS if "pitch_deg" in first.columns else RESPONSE_SIGNALS
    fig, axes = plt.subplots(len(case_labels), len(signals),
                             figsize=(4.0 * len(signals), 2.9 * len(case_labels)),
                             squeeze=False, constrained_layout=True)
    for k, (label, runs) in enumerate(responses.items()):
        paper = label in PAPER_MARKERS
        style = ({"color": damper_colour(label, k), "lw": 1.2} if paper
                 else {"color": "black", "lw": 1.8, "ls": "-"})
        for r, case_label in enumerate(case_labels):
            result = runs[case_label]
            for c, (signal, text) in enumerate(signals):
                ax = axes[r, c]
                ax.plot(result.time, result[signal], label=legend_labels.get(label, label),
                        **style)
                if r == 0:
                    ax.set_title(text)
                if c == 0:
                    ax.set_ylabel(f"{case_label}\n{axis_label(signal, text)}")
                else:
                    ax.set_ylabel(axis_label(signal, text))
                ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(title or "Knee design beside the paper's dampers")
    return fig
