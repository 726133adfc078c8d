"""Performance benchmarks of the compiled kernel (docs/performance.md).

Run ``python benchmarks/run.py`` (a few minutes) or ``python benchmarks/run.py --quick`` (smaller
sizes, under a minute). In one process and one run it measures:

1. one 3-s bump run at 3 m/s, ``exact`` preset, as a user gets it (``rollplane.simulate``, every
   measure at 1 kHz), versus the plain SciPy path: ``simulate(..., method="scipy")`` in a
   subprocess with ``NUMBA_DISABLE_JIT=1`` (SciPy's ``solve_ivp`` on the same model functions
   running as plain Python), same tolerances; the right-hand-side evaluations and their cost;
   and, as a control, the same run with the ``paper`` preset (linearized kinematics);
2. the paper's sweep (STUDIES.md: 3 dampers x bump/pothole x 25 speeds of 3 s, plus the three
   4-s lateral runs) through ``rollplane.simulate_many(..., series=False)``, warm; and
   ``rollplane.studies.reproduce.reproduce()`` if it exists; and the full vehicle's study
   ``rollplane.studies.reproduce_full.reproduce_full()`` (``rollplane reproduce --model full``
   without writing files: 156 runs, the time histories, tables, summary and modes), warm;
3. a batch of 10,000 bump runs over a (zeta_c, rho, speed) grid, peaks only, on one core and on
   all cores (``simulate_many`` as a user calls it, and the kernel ``integrate_batch`` alone);
4. cold start: a fresh process running one simulation, with an empty compile cache
   (``ROLLPLANE_CACHE_DIR`` pointed at a temporary folder) and then with that cache warm;
5. the full vehicle (``benchmarks/bench_fullcar.py``): one run against the half-car's, the cost
   of an evaluation, a batch;
5b. the handling model (``benchmarks/bench_handling.py``): a 5-s step steer against the full
   vehicle's bump run, the cost of an evaluation with the Magic Formula, a batch; and the
   handling study warm (``benchmarks/bench_handling_suite.py``);
6. optionally CyRK's ``nbsolve_ivp`` on the same right-hand side (skipped if CyRK is missing,
   with ``--no-cyrk``, and in the quick run);
   and measured data (``benchmarks/bench_measured.py``): reading a 10-minute, 100-channel MDF4
   file through a channel map, a three-parameter full-vehicle calibration;
7. the multibody cross-check (``benchmarks/bench_multibody.py``: one 3-s Exudyn run per case;
   skipped without Exudyn or with ``--no-multibody``);
8. the explorer (``rollplane explore``) in a headless Chromium: slider release to redrawn plot
   over 20 changes (``--only explore`` runs just this and merges it into the results file).

It prints one line per figure, writes ``benchmarks/results.json`` and, when
``benchmarks/bench_synthesis.py`` has ``run(quick)``, merges that dict in. The machine may be
shared: every time is the best of several repetitions (the cleanest measurement of the code), and
the load average at the start is recorded with the figures.
"""
from __future__ import annotations

import argparse
import importlib
import importlib.util
import itertools
import json
import math
import os
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results.json"

# the figures of the task (docs/performance.md), checked at the end (reported, never asserted)
TARGETS = (
    ("single_run_speedup", ">=", 500.0, "fast path vs plain SciPy, one 3-s bump run"),
    ("single_run_max_rel_diff", "<=", 1e-6, "fast vs SciPy series, per measure (default tol.)"),
    ("rhs_eval_ns", "<", 1000.0, "cost per right-hand-side evaluation [ns]"),
    ("reproduce_warm_s", "<", 2.0, "paper sweep, warm [s]"),
    ("first_result_warm_cache_s", "<", 3.0, "fresh process, warm compile cache [s]"),
    ("batch_scaling", ">=", 1.7, "batch throughput, all cores / one core"),
    ("batch_runs_per_min_all_cores", ">=", 20000.0, "bump runs per minute, all cores"),
    ("fullcar_over_halfcar", "<=", 2.5, "full-vehicle 3-s bump run / the half-car's"),
    ("fullcar_rhs_eval_ns", "<", 1000.0, "full-vehicle right-hand-side evaluation [ns]"),
    ("fullcar_runs_per_min_all_cores", ">=", 15000.0, "full-vehicle runs per minute, all cores"),
    ("fullcar_reproduce_warm_s", "<", 5.0, "reproduce --model full, warm [s]"),
    ("handling_over_fullcar", "<=", 3.0, "handling 5-s step steer / full-vehicle 3-s bump run"),
    ("handling_rhs_eval_ns", "<", 2000.0, "handling right-hand side, Magic Formula [ns]"),
    ("handling_runs_per_min_all_cores", ">=", 8000.0, "5-s handling runs per minute, all cores"),
    ("explore_update_ms_median", "<", 300.0, "explorer: slider release to redrawn plot [ms]"),
    ("handling_suite_warm_s", "<", 20.0, "rollplane handling study, warm [s]"),
    ("measured_mdf_read_s", "<", 5.0, "read a 10-min, 100-channel, 1 kHz MDF4, map 8 [s]"),
    ("calibrate_fullcar_s", "<", 60.0, "3-parameter full-vehicle calibration, 3.5-s rig [s]"),
)


def _line(text):
    print(text, flush=True)


def _best(fn, repeat):
    """Best wall time [s] of ``repeat`` calls of ``fn`` and its last return value."""
    best, value = math.inf, None
    for _ in range(repeat):
        start = time.perf_counter()
        value = fn()
        best = min(best, time.perf_counter() - start)
    return best, value


def _relative_difference(a, b):
    """Largest difference of two series, each measure relative to its largest magnitude."""
    scale = np.abs(b).max(axis=0)
    scale[scale == 0.0] = 1.0
    return float((np.abs(a - b) / scale).max())


# --- 1. one run: fast path versus plain SciPy -----------------------------------------------

SINGLE_RUN = {"preset": "exact", "input": "bump", "speed": 3.0, "duration": 3.0}

_SCIPY_CHILD = textwrap.dedent("""
    import json, sys, time
    import numpy as np
    import rollplane
    from rollplane import solve
    case, repeat, out = json.loads(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    vehicle = rollplane.load_vehicle()
    solve.simulate(vehicle, **dict(case, duration=0.01), method="scipy")   # imports SciPy's
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        result = solve.simulate(vehicle, **case, method="scipy")
        best = min(best, time.perf_counter() - start)
    np.save(out, result.series)
    print(json.dumps({"seconds": best, "nfev": result.stats["rhs_evaluations"],
                      "samples": int(result.series.shape[0]), "ok": result.ok}))
""")


def _scipy_baseline(case, repeat):
    """Time ``simulate(method="scipy")`` as plain Python (subprocess, ``NUMBA_DISABLE_JIT=1``)."""
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "series.npy")
        env = dict(os.environ, NUMBA_DISABLE_JIT="1")
        proc = subprocess.run([sys.executable, "-c", _SCIPY_CHILD, json.dumps(case), str(repeat),
                               out], env=env, capture_output=True, text=True, check=True)
        info = json.loads(proc.stdout.strip().splitlines()[-1])
        info["series"] = np.load(out)
    return info


def _fast_repeats(quick):
    return 50 if quick else 300    # spread over a second or so: the machine may be shared


def _fast_and_plain(vehicle, case, quick):
    """One case through ``rollplane.simulate`` (best of many, kernel loaded first) and through
    the plain SciPy path; returns ``(fast seconds, fast result, plain info)``."""
    import rollplane

    rollplane.simulate(vehicle, **case)                                 # load the kernel
    fast_s, result = _best(lambda: rollplane.simulate(vehicle, **case), _fast_repeats(quick))
    scipy = _scipy_baseline(case, 1 if quick else 3)
    if not (result.ok and scipy["ok"]):
        raise RuntimeError(f"the single run {case} failed")
    return fast_s, result, scipy


def bench_single_run(quick):
    import rollplane
    from rollplane import solve

    from _kernel_probe import evaluate_cost_ns

    # as in the quick start: the vehicle loaded once, then simulate (without a vehicle,
    # simulate reads and checks the vehicle file on every call: timed separately)
    vehicle = rollplane.load_vehicle()
    fast_s, result, scipy = _fast_and_plain(vehicle, SINGLE_RUN, quick)
    repeat = _fast_repeats(quick)
    default_vehicle_s, _ = _best(lambda: rollplane.simulate(**SINGLE_RUN), repeat // 5)
    spec = solve.prepare(vehicle, **SINGLE_RUN)
    kernel_s, _ = _best(lambda: solve.run(spec), repeat)
    n_rhs = result.stats["rhs_evaluations"]
    out = {
        "single_run_fast_s": fast_s,
        "single_run_kernel_s": kernel_s,
        "single_run_fast_default_vehicle_s": default_vehicle_s,
        "single_run_scipy_s": scipy["seconds"],
        "single_run_speedup": scipy["seconds"] / fast_s,
        "single_run_max_rel_diff": _relative_difference(result.series, scipy["series"]),
        "single_run_samples": int(result.series.shape[0]),
        "rhs_evaluations": n_rhs,
        "rhs_evaluations_steps": n_rhs - int(result.series.shape[0]),
        "rhs_eval_ns": kernel_s / n_rhs * 1e9,
        "rhs_eval_isolated_ns": evaluate_cost_ns(spec, result),
        "scipy_rhs_evaluations": scipy["nfev"] + scipy["samples"],
        "scipy_rhs_eval_us": scipy["seconds"] / (scipy["nfev"] + scipy["samples"]) * 1e6,
        "steps": result.stats["steps"],
    }
    _line(f"single run (3-s bump at 3 m/s, exact, 1 kHz, all measures): fast path "
          f"{fast_s * 1e3:.2f} ms (kernel {kernel_s * 1e3:.2f} ms; "
          f"{default_vehicle_s * 1e3:.2f} ms when simulate also loads the vehicle file), "
          f"plain SciPy "
          f"{scipy['seconds']:.3f} s, speedup {out['single_run_speedup']:.0f}x, "
          f"largest difference {out['single_run_max_rel_diff']:.1e}")
    _line(f"right-hand-side evaluations: {n_rhs} ({out['rhs_evaluations_steps']} integrator "
          f"stages + {out['single_run_samples']} output samples), {out['rhs_eval_ns']:.0f} ns "
          f"each in the integrator, {out['rhs_eval_isolated_ns']:.0f} ns alone; plain SciPy "
          f"{out['scipy_rhs_evaluations']} at {out['scipy_rhs_eval_us']:.0f} us")
    out.update(_single_run_control(vehicle, quick))
    return out


def _single_run_control(vehicle, quick):
    """The same run with the ``paper`` preset (linearized kinematics: about half the compiled
    work per evaluation), both paths: a control for what the single-run ratio measures.

    If the ratio were limited by the work the compiled path does, the cheaper preset would show
    a larger one; it shows about the same (docs/performance.md, "Why the single-run ratio is about
    200x"), because the plain path saves the same share of its time.
    """
    from rollplane import solve

    from _kernel_probe import evaluate_cost_ns

    case = dict(SINGLE_RUN, preset="paper")
    fast_s, result, scipy = _fast_and_plain(vehicle, case, quick)
    out = {
        "single_run_paper_fast_s": fast_s,
        "single_run_paper_scipy_s": scipy["seconds"],
        "single_run_paper_speedup": scipy["seconds"] / fast_s,
        "single_run_paper_max_rel_diff": _relative_difference(result.series, scipy["series"]),
        "rhs_eval_isolated_paper_ns": evaluate_cost_ns(solve.prepare(vehicle, **case), result),
    }
    _line(f"control, the same run with the paper preset (linearized kinematics): fast path "
          f"{fast_s * 1e3:.2f} ms ({out['rhs_eval_isolated_paper_ns']:.0f} ns per evaluation "
          f"alone), plain SciPy {scipy['seconds']:.3f} s, speedup "
          f"{out['single_run_paper_speedup']:.0f}x, largest difference "
          f"{out['single_run_paper_max_rel_diff']:.1e}")
    return out


# --- 2. the paper's sweep ------------------------------------------------------------------

def sweep_cases(preset="exact"):
    """The runs of STUDIES.md: 3 dampers x bump/pothole x 25 speeds (3 s) + 3 lateral (4 s)."""
    dampers = ("linear", "bilinear_0.2_2", "bilinear_0.1_5")
    speeds = [3.0 + 0.5 * k for k in range(25)]
    road = [dict(preset=preset, input=inp, damper=d, speed=v, duration=3.0)
            for inp in ("bump", "pothole") for d in dampers for v in speeds]
    lateral = [dict(preset=preset, input="lateral", damper=d, duration=4.0) for d in dampers]
    return road + lateral


def bench_reproduce(quick, cores):
    import rollplane

    cases = sweep_cases()
    rollplane.simulate_many(cases[:4], series=False)                    # load the kernel
    seconds, frame = _best(lambda: rollplane.simulate_many(cases, series=False),
                           2 if quick else 3)
    if not (frame["status"] == "ok").all():
        raise RuntimeError("a run of the sweep failed")
    out = {"reproduce_warm_s": seconds, "reproduce_runs": len(cases),
           "reproduce_runs_per_s_per_core": len(cases) / seconds / cores}
    _line(f"paper sweep ({len(cases)} runs, exact preset, peaks): {seconds:.3f} s warm, "
          f"{out['reproduce_runs_per_s_per_core']:.0f} runs/s per core")
    if importlib.util.find_spec("rollplane.studies.reproduce") is not None:
        study = importlib.import_module("rollplane.studies.reproduce")
        if hasattr(study, "reproduce"):
            study.reproduce()                                           # warm
            seconds, _ = _best(study.reproduce, 1 if quick else 2)
            out["reproduce_function_s"] = seconds
            _line(f"rollplane.studies.reproduce.reproduce() (its defaults, with the time "
                  f"histories and tables, no files): {seconds:.3f} s warm")
    return out


def bench_fullcar_reproduce(quick, modes=True):
    """``reproduce --model full``'s study (its defaults, no files), warm: best wall time [s].

    ``modes=False`` leaves out the bounce-pitch linearizations (only for a build whose
    ``linear.modes`` cannot take a full vehicle yet; the figure of record has them).
    """
    from rollplane.studies.reproduce_full import reproduce_full

    reproduce_full(speeds=(3.0,), modes=modes)                          # load the kernel
    seconds, study = _best(lambda: reproduce_full(modes=modes), 1 if quick else 2)
    key = "fullcar_reproduce_warm_s" if modes else "fullcar_reproduce_without_modes_warm_s"
    out = {key: seconds, "fullcar_reproduce_runs": len(study.results.sweep)
           + len(study.results.histories)}
    _line(f"full-vehicle reproduce study ({out['fullcar_reproduce_runs']} runs, paper preset, "
          f"{'with' if modes else 'without'} the modes, no files): {seconds:.3f} s warm")
    return out


# --- 3. batch throughput -------------------------------------------------------------------

def batch_cases(quick):
    """Bump runs on a (zeta_c, rho, speed) grid: 20 x 20 x 25 = 10,000 (quick: 10 x 10 x 10)."""
    n_zeta, n_rho, n_speed = (10, 10, 10) if quick else (20, 20, 25)
    return [dict(input="bump", damper="bilinear", zeta_c=float(z), rho=float(r), speed=float(v),
                 duration=3.0)
            for z, r, v in itertools.product(np.linspace(0.05, 0.5, n_zeta),
                                             np.linspace(1.0, 6.0, n_rho),
                                             np.linspace(3.0, 15.0, n_speed))]


def bench_batch(quick, cores):
    import numba

    import rollplane
    from rollplane import solve
    from rollplane.models import halfcar as model

    from _kernel_probe import kernel_batch_seconds

    cases = batch_cases(quick)
    vehicle = rollplane.load_vehicle()
    rollplane.simulate_many(cases[:8], vehicle, series=False)          # load the kernel
    statics = model.static_equilibrium(vehicle)
    prepare_s, specs = _best(lambda: [solve.prepare(vehicle, statics=statics, **c)
                                      for c in cases], 1)
    out = {"batch_runs": len(cases), "batch_prepare_s": prepare_s}
    threads = numba.get_num_threads()
    try:
        for label, n in (("1core", 1), ("all_cores", threads)):
            numba.set_num_threads(n)
            seconds = math.inf
            for _ in range(2 if (n > 1 and not quick) else 1):   # most hurt by other work
                cpu, start = time.process_time(), time.perf_counter()
                frame = rollplane.simulate_many(cases, vehicle, series=False)
                wall = time.perf_counter() - start
                if not (frame["status"] == "ok").all():
                    raise RuntimeError("a run of the batch failed")
                if wall < seconds:
                    # processor time over wall time: how many cores the batch really had
                    seconds = wall
                    out[f"batch_cpu_utilisation_{label}"] = (time.process_time() - cpu) / wall
            kernel_s = kernel_batch_seconds(specs, 2 if quick else 1)
            out[f"batch_runs_per_s_{label}"] = len(cases) / seconds
            out[f"batch_kernel_runs_per_s_{label}"] = len(cases) / kernel_s
    finally:
        numba.set_num_threads(threads)
    out["batch_runs_per_min_all_cores"] = 60.0 * out["batch_runs_per_s_all_cores"]
    out["batch_scaling"] = out["batch_runs_per_s_all_cores"] / out["batch_runs_per_s_1core"]
    out["batch_kernel_scaling"] = (out["batch_kernel_runs_per_s_all_cores"]
                                   / out["batch_kernel_runs_per_s_1core"])
    _line(f"batch of {len(cases)} bump runs (3 s, peaks only), simulate_many: "
          f"{out['batch_runs_per_s_1core']:.0f} runs/s on 1 core, "
          f"{out['batch_runs_per_s_all_cores']:.0f} runs/s on {threads} cores "
          f"({out['batch_runs_per_min_all_cores']:.0f} per minute), scaling "
          f"{out['batch_scaling']:.2f}x; the Python preparation of the runs takes "
          f"{prepare_s:.2f} s of it; cores in use {out['batch_cpu_utilisation_1core']:.2f} and "
          f"{out['batch_cpu_utilisation_all_cores']:.2f}")
    _line(f"batch, the kernel alone (integrate_batch): "
          f"{out['batch_kernel_runs_per_s_1core']:.0f} runs/s on 1 core, "
          f"{out['batch_kernel_runs_per_s_all_cores']:.0f} runs/s on {threads} cores, scaling "
          f"{out['batch_kernel_scaling']:.2f}x")
    return out


# --- 4. cold start -------------------------------------------------------------------------

_COLD_CHILD = textwrap.dedent("""
    import json, time
    import rollplane
    result = rollplane.simulate(input="bump", speed=3.0)
    print(json.dumps({"done": time.time(), "ok": result.ok}))
""")


def _first_result(cache_dir):
    env = dict(os.environ, ROLLPLANE_CACHE_DIR=str(cache_dir))
    env.pop("NUMBA_DISABLE_JIT", None)
    start = time.time()
    proc = subprocess.run([sys.executable, "-c", _COLD_CHILD], env=env, capture_output=True,
                          text=True, check=True)
    info = json.loads(proc.stdout.strip().splitlines()[-1])
    if not info["ok"]:
        raise RuntimeError("the cold-start run failed")
    return info["done"] - start


def bench_cold_start():
    with tempfile.TemporaryDirectory() as folder:
        cold = _first_result(folder)
        warm = _first_result(folder)
    _line(f"first result in a fresh process: {cold:.1f} s with an empty compile cache, "
          f"{warm:.2f} s with the cache warm")
    return {"first_result_cold_s": cold, "first_result_warm_cache_s": warm}


# --- main ----------------------------------------------------------------------------------

# --- 6. the explorer: slider release to redrawn plot in a headless Chromium -------------------

EXPLORE_CHANGES = 20


def bench_explore(changes=EXPLORE_CHANGES):
    """Time from slider release to the redrawn plot of ``rollplane explore`` [ms].

    The measurement of the browser test (``rollplane.explore.browser.measure_update_latency``):
    a server subprocess, Debian's Chromium driven by Playwright, damper A's zeta_c slider dragged
    to ``changes`` new values after two unrecorded ones; release = the page's ``pointerup``,
    redraw = two animation frames after the new data reached BokehJS. Skipped (reported) without
    Playwright or a Chromium.
    """
    try:
        from playwright.sync_api import sync_playwright

        from rollplane.explore import browser
    except ModuleNotFoundError as exc:
        _line(f"explore: skipped ({exc.name} missing: pip install '.[test]')")
        return {}
    executable = browser.find_chromium()
    if executable is None:
        _line(f"explore: skipped ({browser.INSTALL_HINT})")
        return {}
    load = os.getloadavg()[0]
    server = browser.ServerProcess()
    try:
        with sync_playwright() as playwright:
            chromium = browser.launch(playwright, executable)
            page = browser.open_page(chromium, server.url)
            browser.measure_update_latency(page, changes=2)   # warm the page's code paths
            times = browser.measure_update_latency(page, changes=changes)
            chromium.close()
    finally:
        server.stop()
    results = {"explore_update_ms_median": float(np.median(times)),
               "explore_update_ms_p95": float(np.percentile(times, 95)),
               "explore_update_ms_max": float(np.max(times)),
               "explore_update_changes": len(times),
               "explore_load_average_1min": load}
    _line(f"explore: slider release to redrawn plot over {len(times)} changes: median "
          f"{results['explore_update_ms_median']:.0f} ms, p95 "
          f"{results['explore_update_ms_p95']:.0f} ms (load average {load:.2f})")
    return results


def _check_targets(results):
    for key, op, bound, what in TARGETS:
        if key not in results:
            continue
        value = results[key]
        ok = {"<": value < bound, "<=": value <= bound, ">=": value >= bound}[op]
        _line(f"target {what}: {value:.4g} {op} {bound:g}: {'met' if ok else 'NOT MET'}")


def run(quick=False, cyrk=True, synthesis=True, multibody=True):
    """Run every benchmark and return the figures (see the module docstring)."""
    sys.path.insert(0, str(HERE))
    cores = os.cpu_count() or 1
    results = {"cores": cores, "quick": quick, "load_average_1min": os.getloadavg()[0],
               "python": sys.version.split()[0]}
    import numba

    import rollplane
    from rollplane import solve

    results.update({"numba": numba.__version__, "rollplane": rollplane.__version__,
                    "default_max_step_s": solve.DEFAULT_MAX_STEP,
                    "default_rtol": solve.DEFAULT_RTOL, "default_atol": solve.DEFAULT_ATOL})
    _line(f"rollplane benchmarks on {cores} cores (numba {numba.__version__}, threading layer "
          f"{numba.config.THREADING_LAYER}, load average {results['load_average_1min']:.2f})")
    results.update(bench_single_run(quick))
    results.update(bench_reproduce(quick, cores))
    results.update(bench_fullcar_reproduce(quick))
    results.update(bench_batch(quick, cores))
    results.update(bench_cold_start())
    from bench_fullcar import run as bench_fullcar

    results.update(bench_fullcar(quick, _line))
    from bench_handling import run as bench_handling

    results.update(bench_handling(quick, _line))
    from bench_handling_suite import run as bench_handling_suite

    results.update(bench_handling_suite(quick, _line))
    from bench_measured import run as bench_measured

    results.update(bench_measured(quick, _line))
    results.update(bench_explore())
    if cyrk and quick:   # its compile alone is ~10 s of the minute
        _line("CyRK comparison: in the full run only (python benchmarks/run.py)")
    elif cyrk:
        from cyrk_compare import bench_cyrk

        results.update(bench_cyrk(quick, _line))
    if synthesis and (HERE / "bench_synthesis.py").exists():
        spec = importlib.util.spec_from_file_location("bench_synthesis",
                                                      HERE / "bench_synthesis.py")
        module = importlib.util.module_from_spec(spec)
        try:
            spec.loader.exec_module(module)
            extra = module.run(quick)
            results.update(extra)
            _line("synthesis (benchmarks/bench_synthesis.py): "
                  + ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}"
                              for k, v in extra.items()))
        except Exception as exc:   # another engineer's benchmark: report, do not lose ours
            results["synthesis_error"] = f"{type(exc).__name__}: {exc}"
            _line(f"synthesis benchmark failed: {results['synthesis_error']}")
    if multibody and importlib.util.find_spec("exudyn") is not None:
        from bench_multibody import run as bench_multibody

        results.update(bench_multibody(quick))
        _line("multibody (Exudyn, docs/validation.md): "
              + ", ".join(f"{k} {v:.3g}" for k, v in results.items() if k.startswith("multibody")))
    _check_targets(results)
    return results


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help="smaller sizes, no CyRK section (under a minute)")
    parser.add_argument("--no-cyrk", action="store_true", help="skip the CyRK comparison")
    parser.add_argument("--no-synthesis", action="store_true",
                        help="skip benchmarks/bench_synthesis.py")
    parser.add_argument("--no-multibody", action="store_true",
                        help="skip benchmarks/bench_multibody.py (the Exudyn cross-check)")
    parser.add_argument("--out", default=str(RESULTS), help="results file (JSON)")
    parser.add_argument("--only", choices=("explore",), default=None,
                        help="run one benchmark and merge its figures into the results file "
                             "(the other keys are kept)")
    args = parser.parse_args(argv)
    if args.only == "explore":
        results = json.loads(Path(args.out).read_text()) if Path(args.out).exists() else {}
        results.update(bench_explore())
        _check_targets({k: v for k, v in results.items() if k.startswith("explore_")})
    else:
        results = run(quick=args.quick, cyrk=not args.no_cyrk, synthesis=not args.no_synthesis,
                      multibody=not args.no_multibody)
    from rollplane.results import write_json

    write_json(args.out, results)
    _line(f"wrote {args.out}")


if __name__ == "__main__":
    main()
