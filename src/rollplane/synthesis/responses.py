"""The knee design's responses beside the paper's dampers, and the axis labels of a synthesis.

Data for the figures and the report of a synthesis (SYNTHESIS.md 5), which
:mod:`rollplane.writers.synthesis` draws and writes: :func:`knee_responses` (full runs of the knee
design and of the three dampers of STUDIES.md on :func:`response_cases`), :func:`responses_table`
(their tidy table, ``figures/knee_responses.csv``) and :func:`axis_labels`.
"""
from __future__ import annotations

import pandas as pd

from .. import solve
from .cases import lateral_case, pulse_case
from .evaluate import PAPER_DAMPERS, design_setup
from .objectives import OBJECTIVES

KNEE_LABEL = "knee"


def response_cases(case_set):
    """The runs shown beside the knee: the slowest bump and pothole, the lateral step (and a
    full vehicle's braking step and step steer, when the case set has them).

    Taken from the case set when it has them, otherwise the defaults of SYNTHESIS.md 2 at 3 m/s.
    """
    cases = []
    for kind in ("bump", "pothole"):
        of_kind = case_set.by_input(kind)
        cases.append(min(of_kind, key=lambda c: c.speed) if of_kind else pulse_case(kind, 3.0))
    lateral = case_set.by_input("lateral")
    cases.append(lateral[0] if lateral else lateral_case())
    cases.extend(case_set.by_input("braking")[:1])   # full vehicle: the brake dive
    cases.extend(case_set.by_input("step-steer")[:1])   # and its roll in a step steer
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
            if not case.is_steering:   # a steering run that spins out is shown up to its end
                result.raise_for_status()
            speed = f" {case.speed:g} m/s" if case.speed is not None else ""
            out[label][f"{case.input}{speed}"] = result
    return out


def responses_table(responses):
    """:func:`knee_responses` as one tidy table: ``design``, ``case``, then the time ``t`` [s]
    and the main signals (their units: :data:`rollplane.results.UNITS`)."""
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


def axis_labels(problem, objectives):
    """``name -> "name [unit]"`` of the objectives and the design variables (figure axes)."""
    labels = {n: OBJECTIVES[n].axis_label for n in objectives}
    labels.update({v.name: f"{v.name} [{v.unit}]" for v in problem.space.variables})
    return labels
