"""Evaluation of designs: the compiled batch kernel inside Dask tasks (SYNTHESIS.md 3-4).

A :class:`Problem` holds everything a worker needs (the vehicle file's data, the design space, the
load cases, the solver settings); it is plain picklable data, so the same work goes to a local
cluster or to any Dask scheduler. Designs are sent in *chunks*: one task evaluates a chunk of
designs on every load case through :func:`rollplane.simulate_many`, which runs all the chunk's
runs of one kind in one call of the compiled batch kernel (``numba.prange``).

Threads: in a Dask worker process the kernel runs with ``numba_threads`` threads (default 1) and
Dask provides the parallelism with one single-threaded worker process per core; the other layout,
one worker whose kernel uses every core, is selected with ``n_workers=1, numba_threads=2``.
``benchmarks/bench_synthesis.py`` measures both (docs/synthesis.md has the numbers).

A full vehicle (FULLCAR.md) is evaluated the same way; its design's dampers are per axle
(:meth:`DesignSpace.axle_dampers`), so each design is its own vehicle (one
:func:`~rollplane.simulate_many` call per design and kind of run). Its store keys hash the model
too, so a full-vehicle design never shares a key with a half-car one.

The steering cases (``step-steer``, ``sine-dwell``, ``fishhook``) run the handling model of the
full vehicle through the same :func:`~rollplane.simulate_many` batch kernel, one batch per case
(each case has its own steering table); the fishhook is the two-pass run of
:func:`rollplane.simulate` (HANDLING.md 3): a first batch holds the first steer, each run's roll
rate gives its dwell, a second batch countersteers after it.

Every result goes to the :class:`~rollplane.synthesis.store.ResultStore` as soon as its chunk
completes; designs already stored are never sent again. Results do not depend on how designs are
chunked, on which worker ran them or on a lost worker's tasks being run again: each run is
integrated on its own from the same inputs, so the numbers are identical bit for bit.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import time
from dataclasses import dataclass, field
from functools import cached_property

from .. import _jit
from .. import solve
from ..models import model_of
from ..vehicle import VehicleError
from ..vehicle import any_vehicle_from_dict as vehicle_from_dict
from .cases import CaseSet, road_spec_kwargs
from .objectives import MEASURES_VERSION, case_measures
from .space import DesignSpace, apply_vehicle_values, resolved_data


def static_equilibrium(vehicle):
    """The static equilibrium of either model (a full vehicle's: the axles' pair)."""
    return model_of(vehicle).static_equilibrium(vehicle)

# the three dampers compared throughout the paper (STUDIES.md): label -> (kind, zeta_c, rho);
# the vehicle file's damper of the same name is used when it has one
PAPER_DAMPERS = {"linear": ("linear", 0.1, 5.0), "bilinear_0.2_2": ("bilinear", 0.2, 2.0),
                 "bilinear_0.1_5": ("bilinear", 0.1, 5.0)}
SERIES_CHUNK = 16          # runs per kernel call when samples are kept (bounds the memory)
ROAD_CHUNK = 4


def _sha(text):
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:20]


@dataclass(frozen=True)
class Problem:
    """Everything needed to evaluate a design (picklable, sent to the workers).

    Attributes
    ----------
    vehicle_data : dict
        The parsed vehicle file (TOML), SI numbers or unit strings.
    vehicle_source : str
        Where it came from (file path or ``default``).
    space : DesignSpace
    case_set : CaseSet
        The load cases actually run (those the objectives and constraints need).
    keep_pulse_samples : bool
        Keep the samples of bump/pothole runs (for travel measures); otherwise only peaks.
    solver : dict
        ``output_rate`` [Hz], ``rtol``, ``atol``, ``max_step`` [s] of every run (``max_step``
        None: each run's model default, :func:`rollplane.solve.max_step_of`).
    """

    vehicle_data: dict = field(hash=False)
    vehicle_source: str
    space: DesignSpace
    case_set: CaseSet
    keep_pulse_samples: bool
    solver: dict = field(hash=False, default_factory=lambda: {
        "output_rate": solve.DEFAULT_OUTPUT_RATE, "rtol": solve.DEFAULT_RTOL,
        "atol": solve.DEFAULT_ATOL, "max_step": None})

    @cached_property
    def cases_hash(self):
        """Hash of what the measures of a design depend on besides the design."""
        return _sha(json.dumps({"cases": self.case_set.to_dict(), "solver": self.solver,
                                "pulse_samples": self.keep_pulse_samples,
                                "measures": MEASURES_VERSION, "model": _jit.source_hash()},
                               sort_keys=True))

    @cached_property
    def vehicle_hash(self):
        return _sha(json.dumps(self.vehicle_data, sort_keys=True, default=str))

    def design_record(self, design, damper_label=None):
        """``(key, design_hash, design JSON data)`` of a design (or a paper damper)."""
        if damper_label is None:
            data = self.space.assignment(design)
        else:
            data = {"damper": damper_label}
        identity = {"vehicle": self.vehicle_hash, "design": data,
                    "family": self.space.damper_family}
        if self.space.model != "half":   # (half-car keys as before: their stores stay valid)
            identity["model"] = self.space.model
        design_hash = _sha(json.dumps(identity, sort_keys=True))
        return f"{design_hash}:{self.cases_hash}", design_hash, data


# --- worker side ---------------------------------------------------------------------------

_CONTEXTS = {}


class _Context:
    """Per-process caches of one problem: vehicles, static equilibria, road profiles."""

    def __init__(self, problem):
        self.problem = problem
        self.vehicles = {}
        self.roads = {}

    def vehicle(self, values):
        key = json.dumps(values, sort_keys=True)
        if key not in self.vehicles:
            try:
                data = apply_vehicle_values(self.problem.vehicle_data, values)
                vehicle = vehicle_from_dict(data, self.problem.vehicle_source)
                self.vehicles[key] = (vehicle, static_equilibrium(vehicle), None)
            except (VehicleError, ValueError) as exc:
                self.vehicles[key] = (None, None, str(exc))
        return self.vehicles[key]

    def road(self, case, vehicle):
        from ..ride import track_width
        from ..roads import RoadSpec, generate_road

        track = track_width(vehicle)
        key = (case.name, track)
        if key not in self.roads:
            spec = RoadSpec(**road_spec_kwargs(case.road, track))
            self.roads[key] = generate_road(spec).to_input(case.road["dx"])
        return self.roads[key]


def _context(problem):
    key = (problem.cases_hash, problem.vehicle_hash, json.dumps(problem.space.to_dict()))
    if key not in _CONTEXTS:
        _CONTEXTS.clear()
        _CONTEXTS[key] = _Context(problem)
    return _CONTEXTS[key]


def paper_damper(vehicle, label):
    """One of the three dampers of STUDIES.md on ``vehicle`` (its own of that name if any); on a
    full vehicle ``{"front": Damper, "rear": Damper}``, each axle's own or built on its
    critical damping."""
    if vehicle.model == "full":
        return {axle.name: _paper_axle_damper(axle, label) for axle in vehicle.axles}
    if label in vehicle.dampers:
        return vehicle.dampers[label]
    kind, zeta_c, rho = PAPER_DAMPERS[label]
    return solve.resolve_damper(vehicle, kind, zeta_c, rho).corner_damper("right")


def _paper_axle_damper(axle, label):
    from .. import damper as damper_mod

    if label in axle.dampers:
        return axle.dampers[label]
    kind, zeta_c, rho = PAPER_DAMPERS[label]
    if kind == "bilinear":
        return damper_mod.bilinear(zeta_c, rho, axle.critical_damping)
    return damper_mod.linear(damper_mod.equivalent_linear_coefficient(zeta_c, rho,
                                                                      axle.critical_damping),
                             label=label)


def _design_damper(space, vehicle, design, label):
    """The design's damper (half-car), or the per-axle dict (full vehicle), or None."""
    if label is not None:
        return paper_damper(vehicle, label)
    if vehicle.model == "full":
        return space.axle_dampers(design, vehicle)
    return space.damper(design, vehicle.critical_damping)


def with_axle_dampers(vehicle, dampers):
    """A full vehicle with ``{"front": Damper, "rear": Damper}`` on its axles."""
    for name, damper in dampers.items():
        vehicle = vehicle.with_damper(damper, axle=name)
    return vehicle


def _peaks_of_row(row):
    return {name[5:]: float(value) for name, value in row.items() if name.startswith("peak_")}


def evaluate_chunk(problem, items, numba_threads=None):
    """Evaluate designs on every load case of ``problem`` (one Dask task).

    Parameters
    ----------
    problem : Problem
    items : list of (dict, str or None)
        ``(design, paper_damper_label)``: a design of the space, or ``({}, label)`` for one of
        the paper's dampers on the base vehicle.
    numba_threads : int, optional
        Threads of the compiled kernel in this call (1 inside a Dask worker process).

    Returns
    -------
    list of dict
        One store record per item (see :class:`~rollplane.synthesis.store.ResultStore`).
    """
    import numba

    previous = numba.get_num_threads()
    if numba_threads:
        numba.set_num_threads(max(1, min(int(numba_threads), numba.config.NUMBA_NUM_THREADS)))
    try:
        return _evaluate_chunk(problem, items)
    finally:
        numba.set_num_threads(previous)


def _evaluate_chunk(problem, items):
    start = time.perf_counter()
    ctx = _context(problem)
    space = problem.space
    records = []
    groups = {}          # vehicle key -> list of (record index, damper)
    for design, label in items:
        key, design_hash, data = problem.design_record(design, label)
        record = {"key": key, "design_hash": design_hash, "cases_hash": problem.cases_hash,
                  "design": data, "measures": None, "status": "ok", "message": "ok"}
        records.append(record)
        values = {} if label is not None else space.vehicle_values(design)
        vehicle, statics, error = ctx.vehicle(values)
        if error is not None:
            record.update(status="failed", message=f"vehicle: {error}")
            continue
        try:
            damper = _design_damper(space, vehicle, design, label)
            group = json.dumps(values, sort_keys=True)
            if isinstance(damper, dict):   # full vehicle: per-axle dampers, a vehicle each
                vehicle, damper, group = with_axle_dampers(vehicle, damper), None, key
        except ValueError as exc:
            record.update(status="failed", message=f"damper: {exc}")
            continue
        groups.setdefault(group, (vehicle, statics, []))[2].append((len(records) - 1, damper))
        record["measures"] = {}
    for vehicle, statics, members in groups.values():
        _run_group(problem, ctx, vehicle, statics, members, records)
    seconds = (time.perf_counter() - start) / max(1, len(records))
    for record in records:
        record["seconds"] = seconds
        if record["status"] != "ok":
            record["measures"] = None
    return records


def _run_group(problem, ctx, vehicle, statics, members, records):
    """All runs of the designs sharing one vehicle, batched by kind of run."""
    case_set = problem.case_set
    preset = case_set.preset
    solver = problem.solver
    batches = []    # (cases, series, chunk_size, road)
    pulses = case_set.by_input("bump", "pothole")
    if pulses:
        batches.append((pulses, problem.keep_pulse_samples, SERIES_CHUNK, None))
    lateral = case_set.by_input("lateral")
    if lateral:
        batches.append((lateral, True, SERIES_CHUNK, None))
    braking = case_set.by_input("braking")
    if braking:
        batches.append((braking, problem.keep_pulse_samples, SERIES_CHUNK, None))
    for case in case_set.by_input("road"):
        batches.append(((case,), True, ROAD_CHUNK, ctx.road(case, vehicle)))
    for case in case_set.by_input("step-steer", "sine-dwell", "fishhook"):
        batches.append(((case,), True, SERIES_CHUNK, None))   # a steering table per case
    for cases, series, chunk, road in batches:
        runs = []
        for index, damper in members:
            for case in cases:
                kwargs = dict(case.simulate_kwargs(vehicle.model), preset=preset, damper=damper)
                if road is not None:
                    kwargs["road"] = road
                runs.append((index, case, kwargs))
        if cases[0].input == "fishhook":
            output = fishhook_many([kw for _, _, kw in runs], vehicle, solver)
        else:
            output = solve.simulate_many([kw for _, _, kw in runs], vehicle, series=series,
                                         chunk_size=chunk if series else 256, **solver)
        if series:
            for (index, case, _), result in zip(runs, output):
                _store_case(records[index], case, result.ok, result.message,
                            lambda r=result: r.peaks(), result, vehicle, statics)
        else:
            for (index, case, _), row in zip(runs, output.to_dict("records")):
                _store_case(records[index], case, row["status"] == "ok", row["message"],
                            lambda r=row: _peaks_of_row(r), None, vehicle, statics)


def fishhook_many(kwargs, vehicle, solver):
    """NHTSA fishhook runs (``input="fishhook"`` keyword sets of :func:`rollplane.simulate`) by
    the two-pass run of :func:`rollplane.simulate` on the batch kernel: the first batch holds the
    first steer (``Fishhook(dwell=None)``), its roll rate gives each run's dwell, the second
    batch countersteers after it (one call per run: each has its own steering table). A first
    pass that ends early (the vehicle rolled over during the first steer) is the answer, as in
    :func:`rollplane.simulate`.

    Returns
    -------
    list of SimulationResult
    """
    import numpy as np

    from .. import steering as steering_mod
    from ..results import SimulationResult

    firsts = solve.simulate_many(kwargs, vehicle, series=True, chunk_size=SERIES_CHUNK, **solver)
    out = []
    for options, first in zip(kwargs, firsts):
        if first.status != "ok" or first.metadata.get("status") is not None:
            out.append(first)
            continue
        steering = steering_mod.steering_input("fishhook", steer=options["steer"],
                                               speed=options["speed"])
        steering = steering.with_dwell_from(first["t"], np.radians(first["roll_rate_deg_s"]))
        rest = {k: v for k, v in options.items() if k not in ("input", "steer", "speed")}
        second, = solve.simulate_many([dict(rest, input=None, steering=steering)], vehicle,
                                      series=True, **solver)
        out.append(SimulationResult(second.series, second.status, second.message,
                                    dict(second.metadata, input="fishhook",
                                         fishhook_dwell_s=steering.dwell, steer_deg=steering.A),
                                    second.stats, second.output_columns))
    return out


def _store_case(record, case, ok, message, peaks, result, vehicle, statics):
    if record["status"] != "ok":
        return
    # a fishhook that rolls over is measured (its lifted wheels carry no load); any other run
    # that ends early has no metric
    stopped = case.input == "fishhook" and result is not None and result.status in (
        "rolled over", "spun out")
    if not ok and not stopped:
        record.update(status="failed", message=f"case {case.name}: {message}")
        return
    measures = case_measures(case, peaks(), result, vehicle, statics)
    undefined = sorted(k for k, v in measures.items() if v is None)
    if undefined:
        record.update(status="failed", message=f"case {case.name}: {', '.join(undefined)} "
                      f"undefined by this run ({message})")
        return
    record["measures"][case.name] = measures


# --- client side ---------------------------------------------------------------------------

class InProcessExecutor:
    """Evaluate chunks in this process, one after the other (the kernel uses every core)."""

    name = "inprocess"

    def __init__(self, numba_threads=None):
        self.numba_threads = numba_threads
        self.n_workers = 1

    def run(self, problem, chunks):
        for chunk in chunks:
            yield evaluate_chunk(problem, chunk, self.numba_threads)

    def describe(self):
        import numba

        return {"scheduler": "inprocess", "workers": 1,
                "numba_threads": self.numba_threads or numba.get_num_threads()}


class DaskExecutor:
    """Evaluate chunks as Dask tasks (a lost worker's tasks are run again by Dask)."""

    name = "dask"

    def __init__(self, client, numba_threads=1):
        self.client = client
        self.numba_threads = numba_threads

    @property
    def n_workers(self):
        return max(1, len(self.client.scheduler_info().get("workers", {})))

    def run(self, problem, chunks):
        from distributed import as_completed

        futures = []
        for chunk in chunks:
            token = _sha(json.dumps([problem.design_record(d, lab)[0] for d, lab in chunk]))
            futures.append(self.client.submit(evaluate_chunk, problem, chunk, self.numba_threads,
                                              key=f"rollplane-synthesis-{token}", pure=False))
        try:
            for future in as_completed(futures):
                result = future.result()
                future.release()
                yield result
        finally:
            self.client.cancel([f for f in futures if not f.done()])

    def describe(self):
        info = self.client.scheduler_info()
        workers = info.get("workers", {})
        return {"scheduler": info.get("address", "?"), "workers": len(workers),
                "threads_per_worker": sorted({w.get("nthreads", 0) for w in workers.values()}),
                "numba_threads": self.numba_threads}


class _LocalCluster:
    """A Dask LocalCluster of worker processes and its client, closed together."""

    def __init__(self, n_workers, numba_threads):
        import logging

        from distributed import Client, LocalCluster

        self.cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                                    dashboard_address=None, silence_logs=logging.ERROR)
        self.client = Client(self.cluster)
        self.executor = DaskExecutor(self.client, numba_threads)

    def close(self):
        self.client.close()
        self.cluster.close()


class open_executor:
    """Context manager giving an executor for ``scheduler``.

    Parameters
    ----------
    scheduler : None, str or distributed.Client
        None or ``"local"``: a new LocalCluster, one single-threaded worker process per core
        (``n_workers`` to change); ``"inprocess"``: no Dask, this process; a scheduler address
        (``tcp://host:8786``): an existing cluster; a ``distributed.Client``: that client.
    n_workers : int, optional
        Worker processes of a new LocalCluster (default: one per core).
    numba_threads : int, optional
        Threads of the compiled kernel per task (default 1 with Dask; all cores in process).
    """

    def __init__(self, scheduler=None, *, n_workers=None, numba_threads=None):
        self.scheduler = scheduler
        self.n_workers = n_workers
        self.numba_threads = numba_threads
        self._owned = None
        self._client = None

    def __enter__(self):
        scheduler = self.scheduler
        if scheduler == "inprocess":
            return InProcessExecutor(self.numba_threads)
        threads = self.numba_threads or 1
        if scheduler is None or scheduler == "local":
            workers = self.n_workers or os.cpu_count() or 1
            self._owned = _LocalCluster(workers, threads)
            return self._owned.executor
        if isinstance(scheduler, str):
            from distributed import Client

            try:
                self._client = Client(scheduler, timeout="20s")
            except OSError as exc:
                raise ValueError(f"--scheduler {scheduler}: cannot connect ({exc})") from None
            return DaskExecutor(self._client, threads)
        return DaskExecutor(scheduler, threads)

    def __exit__(self, *exc):
        if self._owned is not None:
            self._owned.close()
        if self._client is not None:
            self._client.close()


def default_chunk_size(n_pending, executor):
    """Designs per task: about four tasks per worker, at most 16 designs (a few seconds)."""
    if executor.name == "inprocess":
        return 32
    return max(1, min(16, math.ceil(n_pending / (4 * executor.n_workers))))


def evaluate(problem, items, store, executor, *, chunk_size=None, progress=True,
             callback=None):
    """Evaluate designs not in the store yet, store them, and return every item's record.

    Parameters
    ----------
    problem : Problem
    items : list of (dict, str or None)
        Designs (and paper dampers), see :func:`evaluate_chunk`.
    store : ResultStore
    executor : InProcessExecutor or DaskExecutor
    chunk_size : int, optional
        Designs per task (default :func:`default_chunk_size`).
    progress : bool
        Show a progress bar (designs evaluated).
    callback : callable, optional
        ``callback(n_done, n_pending)`` after each stored chunk.

    Returns
    -------
    records : list of dict
        In the order of ``items`` (from the store, so fresh and stored designs are alike).
    n_new : int
        Designs evaluated by this call.
    """
    from tqdm.auto import tqdm

    keys = [problem.design_record(d, lab)[0] for d, lab in items]
    stored = set(store.get_many(keys))
    pending, seen = [], set()
    for key, item in zip(keys, items):
        if key not in stored and key not in seen:
            seen.add(key)
            pending.append(item)
    if pending:
        size = chunk_size or default_chunk_size(len(pending), executor)
        chunks = [pending[i:i + size] for i in range(0, len(pending), size)]
        done = 0
        with tqdm(total=len(pending), disable=not progress, unit="design",
                  desc="evaluating", leave=False) as bar:
            for records in executor.run(problem, chunks):
                store.put_many(records)
                done += len(records)
                bar.update(len(records))
                if callback is not None:
                    callback(done, len(pending))
    found = store.get_many(keys)
    return [found[k] for k in keys], len(pending)


# --- single designs (reports) --------------------------------------------------------------

def design_setup(problem, design, label=None):
    """``(vehicle, damper)`` of a design, or of a paper damper (``label``) on the base vehicle.

    ``damper`` is None when the design keeps the vehicle's own damper, and for a full vehicle,
    whose returned vehicle carries the design's per-axle dampers.
    """
    values = {} if label is not None else problem.space.vehicle_values(design)
    vehicle = vehicle_from_dict(apply_vehicle_values(problem.vehicle_data, values),
                                problem.vehicle_source)
    damper = _design_damper(problem.space, vehicle, design, label)
    if isinstance(damper, dict):
        return with_axle_dampers(vehicle, damper), None
    return vehicle, damper


def paper_coordinates(problem):
    """Where the paper's dampers sit in the design space: ``{label: {variable: value}}``.

    Bilinear space: ``zeta_c = C_c / C_crit`` and ``rho = C_r / C_c`` of the damper's low-speed
    slopes (the equivalent linear damper is ``rho = 1``); multi-stage space: its low-speed
    slopes; vehicle variables: the vehicle file's value when it is a plain number. Variables
    without a meaningful value are left out. On a full vehicle an axle's variable is read from
    that axle's damper and ``C_crit`` (a variable for both axles: from the front).
    """
    from .space import _lookup

    from .space import _split_axle

    vehicle = vehicle_from_dict(problem.vehicle_data, problem.vehicle_source)
    data = resolved_data(problem.vehicle_data)
    out = {}
    for label in PAPER_DAMPERS:
        dampers = paper_damper(vehicle, label)
        coords = {}
        for variable in problem.space.variables:
            axle, name = _split_axle(variable.name)
            if variable.family == "vehicle":
                value = _lookup(data, variable.name)
                if isinstance(value, (int, float)):
                    coords[variable.name] = float(value)
                continue
            gear = vehicle.axle(axle or "front") if vehicle.model == "full" else vehicle
            damper = dampers[gear.name] if isinstance(dampers, dict) else dampers
            c_comp, c_reb = damper.origin_slopes()
            if name == "zeta_c":
                coords[variable.name] = c_comp / gear.critical_damping
            elif name == "rho":
                coords[variable.name] = c_reb / c_comp
            elif name == "compression_low":
                coords[variable.name] = c_comp
            elif name == "rebound_low":
                coords[variable.name] = c_reb
        out[label] = coords
    return out
