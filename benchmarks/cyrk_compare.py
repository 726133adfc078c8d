"""CyRK's ``nbsolve_ivp`` on rollplane's right-hand side, for ``benchmarks/run.py``.

The question (docs/performance.md): should rollplane keep its own compiled DOPRI5
(``rollplane.solve.integrate``) or call CyRK's njit-safe ``nbsolve_ivp`` (RK45, the same
Dormand-Prince pair)? Both are run on the same model function (``rollplane.models.halfcar.evaluate``
wrapped in the ``diffeq(t, y, *args) -> dy`` form CyRK wants), the same tolerances and largest
step, producing every measure at 1 kHz; accuracy is judged against a tight-tolerance reference,
and the batch form (CyRK inside a ``prange`` loop, peaks of every measure) against
``integrate_batch``.
"""
from __future__ import annotations

import math
import time

import numpy as np
from numba import njit, prange

from rollplane import solve

from rollplane.models import halfcar as model

try:   # optional: the section is skipped without CyRK
    from CyRK import nbsolve_ivp
except ImportError:   # pragma: no cover - depends on the environment
    nbsolve_ivp = None

RK45 = 1   # CyRK's rk_method code of the Dormand-Prince 5(4) pair


if nbsolve_ivp is not None:
    @njit(cache=True)
    def _diffeq(t, y, p, road, lateral):
        """rollplane's state derivative in CyRK's form (a new array per call, as CyRK wants)."""
        dy = np.empty(8)
        work = np.empty(24)
        model.evaluate(t, y, p, road, lateral, dy, work, work[:0])
        return dy

    @njit
    def _cyrk_run(p, road, lateral, x0, t_end, t_eval, rtol, atol, max_step, series):
        """One run with CyRK; every measure at ``t_eval`` into ``series`` (like the SciPy path,
        the measures are evaluated at CyRK's output states). Returns CyRK's success flag."""
        result = nbsolve_ivp(_diffeq, (0.0, t_end), x0, args=(p, road, lateral), rtol=rtol,
                             atol=atol, max_step=max_step, first_step=min(1e-4, max_step),
                             rk_method=RK45, t_eval=t_eval, warnings=False)
        dy = np.empty(8)
        work = np.empty(24)
        y = np.empty(8)
        for k in range(t_eval.shape[0]):
            for i in range(8):
                y[i] = result.y[i, k]
            model.evaluate(t_eval[k], y, p, road, lateral, dy, work, series[k])
        return result.success

    @njit(parallel=True)
    def _cyrk_batch(params, road, lateral, x0, t_end, t_eval, rtol, atol, max_step, peaks):
        """Many runs with CyRK in a ``prange`` loop; the signed peak of every measure."""
        n_runs = params.shape[0]
        ok = np.zeros(n_runs, dtype=np.bool_)
        for r in prange(n_runs):
            series = np.empty((t_eval.shape[0], model.N_OUTPUTS))
            ok[r] = _cyrk_run(params[r], road, lateral, x0[r], t_end, t_eval, rtol, atol,
                              max_step, series)
            for j in range(model.N_OUTPUTS):
                best = 0.0
                for k in range(t_eval.shape[0]):
                    if abs(series[k, j]) > abs(best):
                        best = series[k, j]
                peaks[r, j] = best
        return ok


def _best(fn, repeat):
    best = math.inf
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def _error(series, reference):
    scale = np.abs(reference).max(axis=0)
    scale[scale == 0.0] = 1.0
    return float((np.abs(series - reference) / scale).max())


def bench_cyrk(quick, line):
    """Time and check CyRK against rollplane's integrator; returns the figures (``cyrk_*``)."""
    if nbsolve_ivp is None:
        line("CyRK comparison skipped: CyRK is not installed (pip install cyrk)")
        return {"cyrk": "not installed"}
    import numba

    import rollplane

    case = {"preset": "exact", "input": "bump", "speed": 3.0, "duration": 3.0}
    spec = solve.prepare(**case)
    step = 1.0 / solve.DEFAULT_OUTPUT_RATE
    n_samples = int(math.floor(spec.duration / step + 1e-9)) + 1
    t_eval = np.arange(n_samples) * step
    series = np.zeros((n_samples, model.N_OUTPUTS))
    rtol, atol = solve.DEFAULT_RTOL, solve.DEFAULT_ATOL

    def cyrk(max_step):
        ok = _cyrk_run(spec.params, spec.road_table, spec.lateral_table, spec.initial_state,
                       spec.duration, t_eval, rtol, atol, max_step, series)
        if not ok:
            raise RuntimeError("CyRK's run failed")

    start = time.perf_counter()
    cyrk(solve.DEFAULT_MAX_STEP)
    compile_s = time.perf_counter() - start
    repeat = 3 if quick else 20
    reference = rollplane.simulate(**case, rtol=1e-11, atol=1e-14, max_step=1e-3).series
    ours = rollplane.simulate(**case)
    ours_s = _best(lambda: solve.run(spec), repeat)
    out = {"cyrk_compile_s": compile_s, "rollplane_single_s": ours_s,
           "rollplane_single_error": _error(ours.series, reference)}
    for label, max_step in (("", solve.DEFAULT_MAX_STEP), ("_max_step_1ms", 1e-3)):
        out[f"cyrk_single{label}_s"] = _best(lambda: cyrk(max_step), repeat)
        out[f"cyrk_single{label}_error"] = _error(series, reference)
    line(f"CyRK nbsolve_ivp, one 3-s bump run (same model function, tolerances and largest "
         f"step {solve.DEFAULT_MAX_STEP * 1e3:g} ms, every measure at 1 kHz): "
         f"{out['cyrk_single_s'] * 1e3:.2f} ms, error {out['cyrk_single_error']:.1e}; with a "
         f"1 ms largest step {out['cyrk_single_max_step_1ms_s'] * 1e3:.2f} ms, error "
         f"{out['cyrk_single_max_step_1ms_error']:.1e}; rollplane's integrate "
         f"{ours_s * 1e3:.2f} ms, error {out['rollplane_single_error']:.1e} (errors: largest "
         f"difference from a tight-tolerance run, per measure; compiling CyRK's path took "
         f"{compile_s:.0f} s)")

    if quick:   # compiling CyRK's batch takes another ~10 s
        line("CyRK nbsolve_ivp in a prange batch: not in a quick run")
        return out

    from run import batch_cases   # the grid of the batch benchmark, fewer runs
    from _kernel_probe import kernel_batch_seconds

    cases = batch_cases(True)[:1000]
    vehicle = rollplane.load_vehicle()
    statics = model.static_equilibrium(vehicle)
    specs = [solve.prepare(vehicle, statics=statics, **c) for c in cases]
    params = np.ascontiguousarray(np.stack([s.params for s in specs]))
    x0 = np.ascontiguousarray(np.stack([s.initial_state for s in specs]))
    peaks = np.zeros((len(specs), model.N_OUTPUTS))

    def cyrk_batch():
        ok = _cyrk_batch(params, specs[0].road_table, specs[0].lateral_table, x0, 3.0, t_eval,
                         rtol, atol, solve.DEFAULT_MAX_STEP, peaks)
        if not ok.all():
            raise RuntimeError("a CyRK batch run failed")

    _cyrk_batch(params[:2], specs[0].road_table, specs[0].lateral_table, x0[:2], 3.0, t_eval,
                rtol, atol, solve.DEFAULT_MAX_STEP, peaks[:2])   # compile
    threads = numba.get_num_threads()
    try:
        for label, n in (("1core", 1), ("all_cores", threads)):
            numba.set_num_threads(n)
            out[f"cyrk_batch_runs_per_s_{label}"] = len(specs) / _best(cyrk_batch, 1)
            out[f"rollplane_batch_runs_per_s_{label}"] = (len(specs)
                                                          / kernel_batch_seconds(specs))
    finally:
        numba.set_num_threads(threads)
    line(f"CyRK nbsolve_ivp in a prange batch ({len(specs)} bump runs, peaks): "
         f"{out['cyrk_batch_runs_per_s_1core']:.0f} runs/s on 1 core, "
         f"{out['cyrk_batch_runs_per_s_all_cores']:.0f} on {threads}; rollplane's "
         f"integrate_batch {out['rollplane_batch_runs_per_s_1core']:.0f} and "
         f"{out['rollplane_batch_runs_per_s_all_cores']:.0f}")
    return out
