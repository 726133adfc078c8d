"""The folder of a synthesis (SYNTHESIS.md 5): tables, summary, figures and the HTML report.

``DIR/all.csv``          every design of the run (variables, objectives, constraint values,
                         feasibility, rank, status), in evaluation order
``DIR/pareto.csv``       the non-dominated feasible designs
``DIR/paper_dampers.csv`` the three dampers of STUDIES.md on the same cases
``DIR/summary.json``     counts, the knee, the paper dampers and how the front improves on them
``DIR/figures/``         ``pareto_matrix``, ``design_space``, ``knee_responses`` (PNG and SVG)
                         and ``knee_responses.csv``
``DIR/report.html``      one self-contained page (:mod:`rollplane.report`)

The results store ``DIR/store.sqlite`` is the study's own (:mod:`rollplane.synthesis.store`);
this face writes the rest from a :class:`~rollplane.synthesis.SynthesisResult`, the figures drawn
by :mod:`rollplane.plots.synthesis`, the knee's runs computed by
:func:`rollplane.synthesis.responses.knee_responses`. Every file is written atomically
(:func:`rollplane.results.write_atomic`).
"""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from .. import plots, report
from ..plots import synthesis as splots
from ..results import write_atomic, write_json
from ..synthesis.evaluate import paper_coordinates
from ..synthesis.responses import KNEE_LABEL, axis_labels, knee_responses, responses_table


def _write_csv(path, frame):
    write_atomic(path, lambda handle: frame.to_csv(handle, index=False))


def write_synthesis(result, out=None, *, figures=True):
    """Write the files of a synthesis into its folder.

    Parameters
    ----------
    result : rollplane.synthesis.SynthesisResult
    out : str or Path, optional
        The folder; default the result's own (``result.out``, where its results store is).
    figures : bool
        Also the figures (``figures/``) and ``report.html``; False: the tables and the summary
        only.

    Returns
    -------
    Path
        The folder.
    """
    out = result.out if out is None else out
    if out is None:
        raise ValueError("out: the synthesis has no folder (it ran without out); give one")
    out = Path(out)
    problem = result.problem
    objectives = list(result.summary["objectives"])
    _write_csv(out / "all.csv", result.all)
    _write_csv(out / "pareto.csv", result.pareto)
    _write_csv(out / "paper_dampers.csv", result.paper)
    write_json(out / "summary.json", result.summary)
    if not figures:
        return out
    labels = axis_labels(problem, objectives)
    knee = result.summary["knee"]
    knee_id = None if knee is None else knee["design_id"]
    fig_dir = out / "figures"
    plots.save_figure(splots.pareto_matrix_figure(result.all, objectives, labels, result.paper,
                                                  knee_id), fig_dir / "pareto_matrix")
    coords = paper_coordinates(problem)
    plots.save_figure(splots.design_space_figure(result.all, problem.space.names, labels, coords,
                                                 knee_id), fig_dir / "design_space")
    responses = knee_responses(problem, None if knee is None else knee["variables"])
    _write_csv(fig_dir / "knee_responses.csv", responses_table(responses))
    legend = {}
    if knee is not None:
        legend[KNEE_LABEL] = "knee (" + ", ".join(f"{k} {v:.3g}" for k, v in
                                                   knee["variables"].items()) + ")"
    plots.save_figure(splots.responses_figure(responses, legend_labels=legend),
                      fig_dir / "knee_responses")
    write_report(result, fig_dir, out)
    return out


def _objective_frame(summary):
    rows = []
    for name, meta in summary["objectives"].items():
        rows.append({"objective": name, "unit": meta["unit"], "how it is computed":
                     meta["description"]})
    return pd.DataFrame(rows)


def _comparison_frame(summary):
    names = list(summary["objectives"])
    rows = []
    knee = summary["knee"]
    if knee is not None:
        rows.append({"design": "knee", **{n: knee["objectives"][n] for n in names}})
    for label, entry in summary["paper_dampers"].items():
        if "objectives" in entry:
            rows.append({"design": f"paper {label}", **entry["objectives"]})
        if "best_dominating" in entry:
            best = entry["best_dominating"]
            rows.append({"design": f"best design dominating {label} (id {best['design_id']})",
                         **best["objectives"]})
    frame = pd.DataFrame(rows)
    units = {n: summary["objectives"][n]["unit"] for n in names}
    return frame.rename(columns={n: f"{n} [{units[n]}]" for n in names})


def _improvement_frame(summary):
    rows = []
    for label, entry in summary["paper_dampers"].items():
        if "knee_improvement_percent" in entry:
            rows.append({"compared with": label, "design": "knee",
                         **{f"{k} [%]": v for k, v in entry["knee_improvement_percent"].items()}})
        if "best_dominating" in entry:
            best = entry["best_dominating"]
            rows.append({"compared with": label, "design": f"id {best['design_id']}",
                         **{f"{k} [%]": v for k, v in best["improvement_percent"].items()}})
    return pd.DataFrame(rows)


def write_report(result, fig_dir, out):
    """The HTML report ``out/report.html`` (:mod:`rollplane.report`) next to the tables."""
    summary = result.summary
    problem = result.problem
    knee = summary["knee"]
    variables = ", ".join(f"{v.name} [{v.unit}] in [{v.lower:g}, {v.upper:g}]"
                          for v in problem.space.variables)
    facts = (("vehicle", summary["vehicle"]), ("method", summary["method"]),
             ("design variables", variables),
             ("designs evaluated", summary["n_evaluated"]), ("on the front", summary["n_pareto"]),
             ("failed / infeasible", f"{summary['n_failed']} / {summary['n_infeasible']}"),
             ("preset", summary["preset"]), ("cases hash", summary["cases_hash"]))
    knee_text = "No feasible design: no front and no knee." if knee is None else (
        "The knee (the front design closest to the utopia point once every objective is "
        "normalised to [0, 1] over the front) is design "
        f"{knee['design_id']}: " + ", ".join(f"{k} = {v:.4g}" for k, v in knee["variables"].items())
        + ".")
    cases = pd.DataFrame([c.to_dict() for c in problem.case_set.cases]).drop(
        columns=["road"], errors="ignore")
    front = result.pareto.drop(columns=["key", "message", "status"], errors="ignore")
    sections = [
        report.Section("Objectives", (report.Text("All objectives are minimised."),
                                      report.Table(_objective_frame(summary)))),
        report.Section("Knee and paper dampers", (
            report.Text(knee_text),
            report.Table(_comparison_frame(summary), caption="Objectives"),
            report.Table(_improvement_frame(summary),
                         caption="Improvement over the paper's dampers [%] (positive = better)"),
        )),
        report.Section("Pareto front", (
            report.Figure.from_file(fig_dir / "pareto_matrix.png",
                                    caption="Objectives pairwise: the front, the other feasible "
                                            "designs, the paper's dampers and the knee",
                                    links=(("pareto.csv", "pareto.csv"),
                                           ("all.csv", "all.csv"))),
            report.Table(front.head(60), caption=f"Front ({len(front)} designs; first 60)"),
        )),
        report.Section("Design space", (
            report.Figure.from_file(fig_dir / "design_space.png",
                                    caption="Every design coloured by its non-dominated rank"),
        )),
        report.Section("Knee responses", (
            report.Figure.from_file(fig_dir / "knee_responses.png",
                                    caption="The knee design beside the paper's dampers",
                                    links=(("data (CSV)", "figures/knee_responses.csv"),)),
        )),
        report.Section("Load cases", (report.Table(cases),)),
    ]
    page = report.Report("Damper synthesis", sections=tuple(sections),
                         subtitle="Pareto trade-off of the asymmetric damper (SYNTHESIS.md)",
                         facts=facts)
    report.write_html(Path(out) / "report.html", page)
