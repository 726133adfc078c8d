"""Throughput of the damper synthesis (SYNTHESIS.md 4): designs per minute, Dask overhead.

The work: bilinear designs on a grid over (zeta_c, rho), each evaluated on the default bump,
pothole and lateral cases of SYNTHESIS.md 2 (10 pulse runs of 3 s and one 4 s lateral run per
design; the road case is left out, as it is out of the default objectives of a quick look). With
``road=True`` the ISO class C road case (20 s) is added.

Layouts measured, each on a fresh in-memory store (nothing is taken from a cache):

* ``serial``: in this process, the compiled kernel on one thread (no Dask);
* ``inprocess``: in this process, the kernel's ``prange`` over every core (no Dask);
* ``cluster``: the default, a Dask LocalCluster with one single-threaded worker process per
  core and the kernel on one thread in each;
* ``cluster_1x2``: one Dask worker process whose kernel uses every core (``numba_threads``).

Cluster start-up (processes, imports, loading the compiled kernel) is timed separately and the
workers are warmed up with one small chunk before the throughput is measured. The machine's
cores may be shared with other work: each throughput is the best of ``repeat`` measurements
(3, or 1 with ``quick``) on distinct designs.
``synthesis_overhead_per_task_ms`` is the wall time per task of empty tasks submitted together
(scheduling, serialisation and the round trip, no computation).

Run ``python benchmarks/bench_synthesis.py [--quick]``; ``run(quick)`` returns the numbers.
"""
from __future__ import annotations

import argparse
import json
import os
import time


def _problem(road=False):
    from rollplane.synthesis import _vehicle_data
    from rollplane.synthesis.cases import default_cases
    from rollplane.synthesis.evaluate import Problem
    from rollplane.synthesis.space import DesignSpace

    data, source = _vehicle_data(None)
    inputs = ("bump", "pothole", "lateral") + (("road",) if road else ())
    cases = default_cases().select(inputs)
    space = DesignSpace.from_spec("zeta_c=0.05:0.6,rho=1:8", data)
    return Problem(data, source, space, cases, False)


def _designs(problem, count, offset=0.0):
    from rollplane.synthesis.search import grid_designs

    designs = grid_designs(problem.space, count)
    # shift the grid so that no two measurements share a design (a fresh store anyway)
    return [({"zeta_c": d["zeta_c"] * (1 + 1e-3 * offset), "rho": d["rho"]}, None)
            for d in designs]


def _throughput(problem, executor, items, chunk_size=None):
    from rollplane.synthesis.evaluate import evaluate
    from rollplane.synthesis.store import ResultStore

    store = ResultStore(None)
    start = time.perf_counter()
    _, n_new = evaluate(problem, items, store, executor, chunk_size=chunk_size, progress=False)
    seconds = time.perf_counter() - start
    store.close()
    return 60.0 * n_new / seconds


def _best(problem, executor, count, offset, repeat, chunk_size=None):
    """The best of ``repeat`` measurements on distinct designs (the least disturbed one: the
    machine's cores are shared)."""
    return max(_throughput(problem, executor, _designs(problem, count, offset + 0.1 * k),
                           chunk_size) for k in range(repeat))


def _task_overhead_ms(executor, problem, n_tasks):
    from rollplane.synthesis.evaluate import evaluate_chunk

    client = executor.client
    start = time.perf_counter()
    futures = [client.submit(evaluate_chunk, problem, [], 1, pure=False) for _ in range(n_tasks)]
    client.gather(futures)
    return 1e3 * (time.perf_counter() - start) / n_tasks


def run(quick: bool = False, road: bool = False) -> dict:
    """Measure the synthesis throughput.

    Parameters
    ----------
    quick : bool
        Fewer designs (a few seconds per layout) instead of a few tens of seconds.
    road : bool
        Add the 20 s ISO class C road case to every design.

    Returns
    -------
    dict
        ``synthesis_designs_per_min_serial``, ``..._inprocess``, ``..._cluster``,
        ``..._cluster_1x2`` [designs/min], ``synthesis_overhead_per_task_ms`` [ms],
        ``synthesis_cluster_startup_s`` [s], ``synthesis_runs_per_design`` [-],
        ``synthesis_cores`` [-].
    """
    from rollplane.synthesis.evaluate import InProcessExecutor, evaluate_chunk, open_executor

    cores = os.cpu_count() or 1
    problem = _problem(road)
    count = 16 if quick else 64
    repeat = 1 if quick else 3
    out = {"synthesis_cores": cores,
           "synthesis_runs_per_design": len(problem.case_set.cases)}
    evaluate_chunk(problem, _designs(problem, 4, offset=9)[:2])   # compile/load the kernel here
    out["synthesis_designs_per_min_serial"] = _best(
        problem, InProcessExecutor(numba_threads=1), count, 1, repeat)
    out["synthesis_designs_per_min_inprocess"] = _best(problem, InProcessExecutor(), count, 2,
                                                       repeat)
    for key, workers, threads in (("cluster", cores, 1), ("cluster_1x2", 1, cores)):
        start = time.perf_counter()
        with open_executor(None, n_workers=workers, numba_threads=threads) as ex:
            ex.client.wait_for_workers(workers)
            warm = _designs(problem, 4, offset=10 + workers)
            _throughput(problem, ex, warm * 1, chunk_size=1)        # every worker warm
            out[f"synthesis_cluster_startup_s_{key}"] = time.perf_counter() - start
            out[f"synthesis_designs_per_min_{key}"] = _best(problem, ex, count, 3 + workers,
                                                            repeat)
            if key == "cluster":
                out["synthesis_overhead_per_task_ms"] = _task_overhead_ms(
                    ex, problem, 50 if quick else 200)
    out["synthesis_cluster_startup_s"] = out["synthesis_cluster_startup_s_cluster"]
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer designs")
    parser.add_argument("--road", action="store_true", help="add the 20 s random-road case")
    args = parser.parse_args(argv)
    results = run(quick=args.quick, road=args.road)
    print(json.dumps({k: round(v, 3) if isinstance(v, float) else v
                      for k, v in results.items()}, indent=2))


if __name__ == "__main__":
    main()
