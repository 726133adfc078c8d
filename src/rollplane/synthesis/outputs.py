"""Files of a synthesis (SYNTHESIS.md 5): tables, summary, figures and the HTML report.

``DIR/all.csv``          every design of the run (variables, objectives, constraint values,
                         feasibility, rank, status), in evaluation order
``DIR/pareto.csv``       the non-dominated feasible designs
``DIR/paper_dampers.csv`` the three dampers of STUDIES.md on the same cases
``DIR/summary.json``     counts, the knee, the paper dampers and how the front improves on them
``DIR/figures/``         ``pareto_matrix``, ``design_space``, ``knee_responses`` (PNG and SVG)
                         and ``knee_responses.csv``
``DIR/report.html``      one self-contained page (:mod:`rollplane.report`)
``DIR/store.sqlite``     the results store (:mod:`rollplane.synthesis.store`)

Every file is written atomically (:func:`rollplane.results.write_atomic`).
"""
from __future__ import annotations

import pandas as pd

from .. import solve
from ..results import write_atomic, write_json
from .cases import lateral_case, pulse_case
from .evaluate import PAPER_DAMPERS, design_setup, paper_coordinates
from .objectives import OBJECTIVES

KNEE_LABEL = "knee"


def _write_csv(path, frame):
    write_atomic(path, lambda handle: frame.to_csv(handle, index=False))


def response_cases(case_set):
    """The runs shown beside the knee: the slowest bump and pothole, the lateral step (and a
    full vehicle's braking step, when the case set has one).

    Taken from the case set when it has them, otherwise the defaults of SYNTHESIS.md 2 at 3 m/s.
    """
    cases = []
    for kind in ("bump", "pothole"):
        of_kind = case_set.by_input(kind)
        cases.append(min(of_kind, key=lambda c: c.speed) if of_kind else pulse_case(kind, 3.0))
    lateral = case_set.by_input("lateral")
    cases.append(lateral[0] if lateral else lateral_case())
    cases.extend(case_set.by_input("braking")[:1])   # full vehicle: the brake dive
    return cases


def knee_responses(problem, knee_design):
    """Full runs of the knee design and of the paper's dampers on :func:`response_cases`.

    Returns
    -------
    dict
        ``{label: {case label: SimulationResult}}`` (paper dampers first, then ``knee``).
    """
    cases = response_cases(problem.case_set)
    setups = {label: design_setup(problem, {}, label) for label in PAPER_DAMPERS}
    if knee_design is not None:
        setups[KNEE_LABEL] = design_setup(problem, knee_design)
    out = {}
    for label, (vehicle, damper) in setups.items():
        out[label] = {}
        for case in cases:
            result = solve.simulate(vehicle, preset=problem.case_set.preset, damper=damper,
                                    **case.simulate_kwargs(vehicle.model), **problem.solver)
            result.raise_for_status()
            speed = f" {case.speed:g} m/s" if case.speed is not None else ""
            out[label][f"{case.input}{speed}"] = result
    return out


def _responses_table(responses):
    frames = []
    for label, runs in responses.items():
        for case_label, result in runs.items():
            full = "pitch_deg" in result.columns
            frame = result.to_pandas()[
                ["t", "z_s_ddot", "roll_deg", "pitch_deg", "camber_FL_deg", "camber_FR_deg",
                 "camber_RL_deg", "camber_RR_deg", "nlt_front", "nlt_rear"] if full else
                ["t", "z_s_ddot", "roll_deg", "camber_L_deg", "camber_R_deg", "nlt"]]
            frame.insert(0, "case", case_label)
            frame.insert(0, "design", label)
            frames.append(frame)
    return pd.concat(frames, ignore_index=True)


def _labels(problem, objectives):
    labels = {n: OBJECTIVES[n].axis_label for n in objectives}
    labels.update({v.name: f"{v.name} [{v.unit}]" for v in problem.space.variables})
    return labels


def write_outputs(result, figures=True):
    """Write every file of a :class:`~rollplane.synthesis.SynthesisResult` into its folder."""
    out = result.out
    problem = result.problem
    objectives = list(result.summary["objectives"])
    _write_csv(out / "all.csv", result.all)
    _write_csv(out / "pareto.csv", result.pareto)
    _write_csv(out / "paper_dampers.csv", result.paper)
    write_json(out / "summary.json", result.summary)
    if not figures:
        return
    from .. import plots
    from ..plots import synthesis as splots

    labels = _labels(problem, objectives)
    knee = result.summary["knee"]
    knee_id = None if knee is None else knee["design_id"]
    fig_dir = out / "figures"
    plots.save_figure(splots.pareto_matrix_figure(result.all, objectives, labels, result.paper,
                                                  knee_id), fig_dir / "pareto_matrix")
    coords = paper_coordinates(problem)
    plots.save_figure(splots.design_space_figure(result.all, problem.space.names, labels, coords,
                                                 knee_id), fig_dir / "design_space")
    responses = knee_responses(problem, None if knee is None else knee["variables"])
    _write_csv(fig_dir / "knee_responses.csv", _responses_table(responses))
    legend = {}
    if knee is not None:
        legend[KNEE_LABEL] = "knee (" + ", ".join(f"{k} {v:.3g}" for k, v in
                                                   knee["variables"].items()) + ")"
    plots.save_figure(splots.responses_figure(responses, legend_labels=legend),
                      fig_dir / "knee_responses")
    write_report(result, fig_dir)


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


def write_report(result, fig_dir):
    """The HTML report (:mod:`rollplane.report`) next to the tables."""
    from .. import report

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
    report.write_html(result.out / "report.html", page)
