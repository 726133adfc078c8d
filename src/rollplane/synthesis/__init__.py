"""Damper synthesis: the Pareto trade-off of ride, roll, camber and tire load (SYNTHESIS.md).

The paper's conclusion asks for a performance index over ride, roll, camber and load transfer and
its minimisation over the damper parameters. One number hides the trade-off, so
:func:`synthesize` evaluates many designs on a set of load cases (:mod:`.cases`), computes two or
more objectives (:mod:`.objectives`), and finds the non-dominated designs (:mod:`.pareto`), by a
regular grid or by NSGA-II (:mod:`.search`), on Dask (:mod:`.evaluate`), storing every evaluated
design (:mod:`.store`) so that an interrupted or repeated run evaluates nothing twice.

Example::

    from rollplane.synthesis import synthesize
    result = synthesize("out/synthesis", variables="zeta_c=0.05:0.6,rho=1:8", n=144,
                        objectives="ride_peak,roll_peak,camber_peak,tire_load")
    result.summary["knee"], result.pareto.head()
"""
from __future__ import annotations

import time
import tomllib
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pandas as pd

from ..results import write_result
from ..vehicle import (VehicleError, any_vehicle_from_dict, default_full_vehicle_text,
                       default_vehicle_text, file_model)
from . import pareto as pareto_mod
from .cases import CaseError, CaseSet, Constraints, default_cases, load_cases, parse_constraints
from .evaluate import PAPER_DAMPERS, Problem, evaluate, open_executor
from .objectives import (DEFAULT_OBJECTIVES, OBJECTIVES, ObjectiveError, constraint_values,
                         needs_samples, parse_objectives, required_inputs)
from .search import DEFAULT_POP_SIZE, METHODS, grid_designs, nsga2_search
from .space import DEFAULT_VARIABLES, DesignSpace, DesignSpaceError
from .store import STORE_NAME, ResultStore

__all__ = ["synthesize", "SynthesisResult", "SynthesisError", "CaseError", "ObjectiveError",
           "DesignSpaceError", "DEFAULT_OBJECTIVES", "DEFAULT_VARIABLES", "OBJECTIVES", "METHODS",
           "PAPER_DAMPERS", "load_cases", "default_cases"]


class SynthesisError(ValueError):
    """A synthesis that cannot be run as asked (the message says why)."""


@dataclass(frozen=True)
class SynthesisResult:
    """What :func:`synthesize` found.

    Attributes
    ----------
    all : pandas.DataFrame
        Every design of the run: ``design_id``, the variables, the objectives, the constraint
        values ``g_*``, ``feasible``, ``rank`` (1 = front), ``pareto``, ``status``, ``message``,
        ``key``.
    pareto : pandas.DataFrame
        The non-dominated feasible designs (rows of :attr:`all`).
    paper : pandas.DataFrame
        The three dampers of STUDIES.md evaluated on the same cases.
    summary : dict
        The content of ``summary.json``.
    out : Path or None
        The output folder.
    problem : Problem
        The evaluated problem (vehicle data, space, cases).
    """

    all: pd.DataFrame
    pareto: pd.DataFrame
    paper: pd.DataFrame
    summary: dict
    out: Path | None
    problem: Problem

    def to_pandas(self):
        """Every design of the run (:attr:`all`, a copy)."""
        return self.all.copy()

    def write(self, out=None, *, figures=True):
        """Write the tables, summary, figures and report into ``out`` (default :attr:`out`)
        (:func:`rollplane.writers.write_synthesis`)."""
        return write_result(self, self.out if out is None else out, figures=figures)


def _vehicle_data(vehicle, model=None):
    """``(parsed TOML dict, source)`` of the vehicle argument (validated); ``model`` picks the
    default vehicle (``half`` or ``full``) or, with a file, the model it must be."""
    if model not in (None, "half", "full"):
        raise SynthesisError(f"model must be 'half' or 'full', got {model!r}")
    if vehicle is None:
        text = default_full_vehicle_text() if model == "full" else default_vehicle_text()
        data, source = tomllib.loads(text), "default" if model != "full" else "default full"
    elif isinstance(vehicle, dict):
        data, source = vehicle, "dict"
    elif isinstance(vehicle, (str, Path)):
        source = str(vehicle)
        try:
            data = tomllib.loads(Path(vehicle).read_text("utf-8"))
        except OSError as exc:
            raise VehicleError(f"vehicle file {source}: cannot read it ({exc.strerror})") from None
        except tomllib.TOMLDecodeError as exc:
            raise VehicleError(f"vehicle file {source}: not valid TOML ({exc})") from None
    else:
        raise SynthesisError("vehicle must be a vehicle file path, its parsed TOML dict or None "
                             f"(a synthesis rebuilds the vehicle from its file data), got "
                             f"{type(vehicle).__name__}")
    try:
        any_vehicle_from_dict(data, source)
    except VehicleError as exc:
        raise VehicleError(f"vehicle file {source}: {exc}") from None
    if model is not None and file_model(data) != model:
        raise VehicleError(f"model: the vehicle file {source} describes a {file_model(data)} "
                           f"vehicle, expected {model}")
    return data, source


def _case_set(cases, preset, travel_limit, constraints, model="half"):
    if cases is None:
        case_set = default_cases(model=model)
    elif isinstance(cases, CaseSet):
        case_set = cases
    else:
        case_set = load_cases(cases)
    changes = {}
    if preset is not None:
        changes["preset"] = preset
    if travel_limit is not None:
        changes["travel_limit"] = travel_limit
    if constraints is not None:
        given = parse_constraints(constraints).active()
        changes["constraints"] = Constraints(**{**case_set.constraints.active(), **given})
    return replace(case_set, **changes) if changes else case_set


def _values(problem, objectives, record):
    """Objectives and constraint values of a stored record (None if it failed)."""
    if record["status"] != "ok":
        return None, None
    measures = record["measures"]
    f = {name: OBJECTIVES[name].value(problem.case_set, measures) for name in objectives}
    g = constraint_values(problem.case_set.constraints, problem.case_set, measures)
    return f, g


def _table(problem, objectives, designs, records, extra=None):
    """The ``all`` table: one row per unique design, first occurrence kept, in order."""
    rows, seen = [], set()
    constraint_names = [f"g_{n}" for n in problem.case_set.constraints.active()]
    for i, (design, record) in enumerate(zip(designs, records)):
        if record["key"] in seen:
            continue
        seen.add(record["key"])
        f, g = _values(problem, objectives, record)
        row = {"design_id": len(rows)}
        row.update({name: design[name] for name in problem.space.names})
        if extra is not None:
            row.update(extra[i])
        row.update({name: (np.nan if f is None else f[name]) for name in objectives})
        row.update({name: (np.nan if g is None else g[name]) for name in constraint_names})
        row["feasible"] = bool(f is not None and all(v <= 0.0 for v in g.values()))
        row["status"] = record["status"]
        row["message"] = record["message"]
        row["key"] = record["key"]
        rows.append(row)
    table = pd.DataFrame(rows)
    ok = table["feasible"].to_numpy()
    ranks = pd.array([pd.NA] * len(table), dtype="Int64")
    if ok.any():
        ranks[np.flatnonzero(ok)] = pareto_mod.pareto_ranks(
            table.loc[ok, list(objectives)].to_numpy())
    table.insert(table.columns.get_loc("feasible") + 1, "rank", ranks)
    table.insert(table.columns.get_loc("rank") + 1, "pareto", (table["rank"] == 1).fillna(False)
                 .astype(bool))
    return table


def _paper_table(problem, objectives, records):
    rows = []
    for label, record in zip(PAPER_DAMPERS, records):
        f, g = _values(problem, objectives, record)
        row = {"damper": label}
        row.update({name: (np.nan if f is None else f[name]) for name in objectives})
        row.update(g or {})
        row["feasible"] = bool(f is not None and all(v <= 0.0 for v in g.values()))
        row["status"], row["message"] = record["status"], record["message"]
        rows.append(row)
    return pd.DataFrame(rows)


def _improvement(reference, candidate):
    """Per-objective improvement of ``candidate`` over ``reference`` [%] (positive = better)."""
    return {k: 100.0 * (reference[k] - candidate[k]) / abs(reference[k]) if reference[k] else 0.0
            for k in reference}


def _gain_order(gain):
    """Sort key of a design's gains: the smallest one, then (for ties) the mean one."""
    values = list(gain.values())
    return min(values), float(np.mean(values))


def _summary(problem, objectives, table, paper, method, seed, n_new, elapsed, executor_info):
    front = table[table["pareto"]]
    summary = {
        "n_evaluated": int(len(table)),
        "n_new_evaluations": int(n_new),
        "n_from_store": int(len(table) + len(paper) - n_new),
        "n_failed": int((table["status"] != "ok").sum()),
        "n_infeasible": int(((table["status"] == "ok") & ~table["feasible"]).sum()),
        "n_pareto": int(len(front)),
        "method": method,
        "seed": seed,
        "objectives": {n: {"unit": OBJECTIVES[n].unit, "description": OBJECTIVES[n].description}
                       for n in objectives},
        "space": problem.space.to_dict(),
        "cases": [c.to_dict() for c in problem.case_set.cases],
        "preset": problem.case_set.preset,
        "constraints": problem.case_set.constraints.active(),
        "travel_limit_m": problem.case_set.travel_limit,
        "vehicle": problem.vehicle_source,
        "cases_hash": problem.cases_hash,
        "evaluation": executor_info,
        "elapsed_s": elapsed,
    }
    names = list(objectives)
    knee = None
    if len(front):
        k = pareto_mod.knee_index(front[names].to_numpy())
        row = front.iloc[k]
        knee = {"design_id": int(row["design_id"]),
                "variables": {n: float(row[n]) for n in problem.space.names},
                "objectives": {n: float(row[n]) for n in names}}
    summary["knee"] = knee
    papers = {}
    for _, prow in paper.iterrows():
        entry = {"status": prow["status"], "message": prow["message"],
                 "feasible": bool(prow["feasible"])}
        if prow["status"] == "ok":
            ref = {n: float(prow[n]) for n in names}
            entry["objectives"] = ref
            dominating = front[[pareto_mod.dominates(r, list(ref.values()))
                                for r in front[names].to_numpy()]] if len(front) else front
            entry["dominated_by_n_pareto"] = int(len(dominating))
            if knee is not None:
                entry["knee_improvement_percent"] = _improvement(ref, knee["objectives"])
            if len(dominating):
                gains = [_improvement(ref, {n: float(r[n]) for n in names})
                         for _, r in dominating.iterrows()]
                best = max(range(len(gains)), key=lambda k: _gain_order(gains[k]))
                brow = dominating.iloc[best]
                entry["best_dominating"] = {
                    "design_id": int(brow["design_id"]),
                    "variables": {n: float(brow[n]) for n in problem.space.names},
                    "objectives": {n: float(brow[n]) for n in names},
                    "improvement_percent": gains[best]}
        papers[prow["damper"]] = entry
    summary["paper_dampers"] = papers
    return summary


def synthesize(out=None, *, vehicle=None, variables=DEFAULT_VARIABLES,
               objectives=DEFAULT_OBJECTIVES, method="grid", n=2000, seed=1, scheduler=None,
               resume=False, cases=None, constraints=None, preset=None, travel_limit=None,
               pop_size=DEFAULT_POP_SIZE, chunk_size=None, n_workers=None, numba_threads=None,
               progress=True, callback=None, figures=True, model=None):
    """Find the Pareto set of damper (and vehicle) designs over two or more objectives.

    Parameters
    ----------
    out : str or Path, optional
        Output folder (``all.csv``, ``pareto.csv``, ``paper_dampers.csv``, ``summary.json``,
        ``store.sqlite``, ``figures/``, ``report.html``); None: nothing written, the store in
        memory.
    vehicle : str, Path or dict, optional
        Vehicle file (or its parsed TOML), a half-car or a full vehicle (FULLCAR.md; per-axle
        damper variables, the braking case, ``pitch_peak``, ``ride_rms_wk_front``/``_rear``);
        default the built-in vehicle of ``model``.
    variables : str or dict
        Design variables (:mod:`rollplane.synthesis.space`), e.g. ``"zeta_c=0.05:0.6,rho=1:8"``.
    objectives : str or sequence of str
        Two or more of :data:`OBJECTIVES` (:mod:`rollplane.synthesis.objectives`).
    method : {"grid", "nsga2"}
    n : int
        Design budget: grid points (about), or NSGA-II evaluations (about, whole generations).
    seed : int
        NSGA-II seed (the grid does not use it).
    scheduler : None, str or distributed.Client
        None: a Dask LocalCluster (one single-threaded worker process per core); a scheduler
        address; ``"inprocess"`` to evaluate in this process without Dask.
    resume : bool
        Continue with the store in ``out`` (required when one exists there).
    cases : str, Path or CaseSet, optional
        A case file (TOML, :mod:`rollplane.synthesis.cases`); default SYNTHESIS.md 2. Only the
        cases some objective or constraint needs are run.
    constraints : str, dict or Constraints, optional
        E.g. ``"min_liftoff_speed=6,max_damper_force=4000"`` (SI); merged over the case file's.
    preset : {"exact", "paper"}, optional
        Model preset (default: the case set's, ``exact``).
    travel_limit : float, optional
        Strut travel available from the static position [m] (``travel`` objective).
    pop_size : int
        NSGA-II population.
    chunk_size : int, optional
        Designs per Dask task (default: about four tasks per worker, at most 16).
    n_workers : int, optional
        Worker processes of the LocalCluster (default one per core).
    numba_threads : int, optional
        Threads of the compiled kernel per task (default 1 with Dask).
    progress : bool
        Progress bars.
    callback : callable, optional
        ``callback(n_done, n_pending)`` after each stored chunk.
    figures : bool
        Write the figures and the HTML report (with ``out``).
    model : {"half", "full"}, optional
        Without ``vehicle``: the built-in half-car (default) or full vehicle; with it, the model
        the file must describe.

    Returns
    -------
    SynthesisResult
    """
    started = time.perf_counter()
    if method not in METHODS:
        raise SynthesisError(f"method must be one of {METHODS}, got {method!r}")
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise SynthesisError(f"n must be a positive integer, got {n!r}")
    n = int(n)
    objectives = parse_objectives(objectives)
    vehicle_data, source = _vehicle_data(vehicle, model)
    model = file_model(vehicle_data)
    case_set = _case_set(cases, preset, travel_limit, constraints, model).check_model(model)
    inputs = required_inputs(objectives, case_set.constraints, case_set, model)
    active = case_set.select(inputs)
    space = DesignSpace.from_spec(variables, vehicle_data)
    problem = Problem(vehicle_data, source, space, active,
                      needs_samples(objectives, case_set.constraints))
    out = None if out is None else Path(out)
    store_path = None if out is None else out / STORE_NAME
    if store_path is not None and store_path.exists() and not resume:
        raise SynthesisError(f"{out} already holds a results store ({STORE_NAME}): pass "
                             "--resume (resume=True) to continue it, or choose another --out")
    store = ResultStore(store_path)
    names = list(objectives)
    n_constraints = len(active.constraints.active())
    try:
        with open_executor(scheduler, n_workers=n_workers, numba_threads=numba_threads) as ex:
            options = {"chunk_size": chunk_size, "progress": progress, "callback": callback}
            paper_items = [({}, label) for label in PAPER_DAMPERS]
            if method == "grid":
                designs = grid_designs(space, n)
                items = [(d, None) for d in designs] + paper_items
                records, n_new = evaluate(problem, items, store, ex, **options)
                extra = None
                design_records, paper_records = records[:len(designs)], records[len(designs):]
            else:
                designs, design_records, extra = [], [], []
                paper_records, n_new = evaluate(problem, paper_items, store, ex, **options)
                generations = [0]

                def batch(batch_designs):
                    nonlocal n_new
                    recs, new = evaluate(problem, [(d, None) for d in batch_designs], store, ex,
                                         **options)
                    n_new += new
                    designs.extend(batch_designs)
                    design_records.extend(recs)
                    extra.extend({"generation": generations[0]} for _ in recs)
                    generations[0] += 1
                    return _objective_arrays(problem, objectives, recs, n_constraints)

                nsga2_search(space, batch, len(names), n, seed, pop_size, n_constraints)
            info = ex.describe()
    finally:
        store.close()
    table = _table(problem, objectives, designs, design_records, extra)
    front = table[table["pareto"]].reset_index(drop=True)
    paper = _paper_table(problem, objectives, paper_records)
    summary = _summary(problem, objectives, table, paper, method, seed, n_new,
                       time.perf_counter() - started, info)
    result = SynthesisResult(table, front, paper, summary, out, problem)
    if out is not None:
        # the tables, figures and report: the writer in the faces (rollplane.writers.synthesis)
        write_result(result, out, figures=figures)
    return result


def _objective_arrays(problem, objectives, records, n_constraints):
    """pymoo's ``F`` and ``G`` of a batch (failed designs: worst objectives + 1, g = 1)."""
    f_rows, g_rows, failed = [], [], []
    for record in records:
        f, g = _values(problem, objectives, record)
        failed.append(f is None)
        f_rows.append([np.nan] * len(objectives) if f is None else [f[n] for n in objectives])
        g_rows.append([1.0] * n_constraints if g is None else list(g.values()))
    f = np.array(f_rows, dtype=float)
    if any(failed):
        ok = ~np.array(failed)
        worst = np.nanmax(f[ok], axis=0) + 1.0 if ok.any() else np.ones(len(objectives))
        f[np.array(failed)] = worst
    g = np.array(g_rows, dtype=float).reshape(len(records), n_constraints) if n_constraints \
        else None
    return f, g

