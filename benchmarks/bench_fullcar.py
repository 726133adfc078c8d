"""Full-vehicle benchmarks (issue 12): called by ``benchmarks/run.py`` (``run(quick, line)``).

1. one 3-s bump run at 3 m/s under the front-right wheel (the rear right wheel meets it L/V
   later), exact preset, every measure at 1 kHz, as a user gets it (``rollplane.simulate``),
   against the half-car's 3-s bump run timed in the same process (interleaved rounds, best of
   each): ``fullcar_single_run_s``, ``fullcar_over_halfcar``;
2. the cost of one right-hand-side evaluation of the full model alone, at the states of that run:
   ``fullcar_rhs_eval_ns``;
3. a batch of bump runs over a (zeta_c, rho, speed) grid, peaks only, on all cores:
   ``fullcar_runs_per_min_all_cores``.
"""
from __future__ import annotations

import itertools
import math
import time

import numpy as np

FULL_RUN = {"preset": "exact", "input": "bump", "wheel": "FR", "speed": 3.0, "duration": 3.0}
HALF_RUN = {"preset": "exact", "input": "bump", "speed": 3.0, "duration": 3.0}


def _best_interleaved(functions, repeat, rounds):
    """Best wall time of each function over ``rounds`` interleaved rounds of ``repeat`` calls."""
    best = [math.inf] * len(functions)
    for _ in range(rounds):
        for i, fn in enumerate(functions):
            for _ in range(repeat):
                start = time.perf_counter()
                fn()
                best[i] = min(best[i], time.perf_counter() - start)
    return best


def run(quick, line=print):
    import rollplane
    from rollplane import solve
    from rollplane.models import fullcar
    from rollplane.vehicle import load_vehicle

    from _kernel_probe import evaluate_cost_ns

    half = load_vehicle()
    full = load_vehicle(model="full")
    full_result = rollplane.simulate(full, **FULL_RUN)        # load both kernels
    rollplane.simulate(half, **HALF_RUN)
    if not full_result.ok:
        raise RuntimeError(f"the full-vehicle run failed: {full_result.message}")
    full_s, half_s = _best_interleaved(
        [lambda: rollplane.simulate(full, **FULL_RUN), lambda: rollplane.simulate(half, **HALF_RUN)],
        repeat=20 if quick else 50, rounds=3 if quick else 6)
    eval_ns = evaluate_cost_ns(solve.prepare(full, **FULL_RUN), full_result,
                               model_module=fullcar)
    out = {"fullcar_single_run_s": full_s, "fullcar_halfcar_single_run_s": half_s,
           "fullcar_over_halfcar": full_s / half_s, "fullcar_rhs_eval_ns": eval_ns,
           "fullcar_rhs_evaluations": full_result.stats["rhs_evaluations"],
           "fullcar_steps": full_result.stats["steps"]}
    line(f"full vehicle, one 3-s bump run (front right, the rear meets it L/V later), every "
         f"measure at 1 kHz: {full_s * 1e3:.2f} ms, {out['fullcar_over_halfcar']:.2f}x the "
         f"half-car's {half_s * 1e3:.2f} ms in the same process; {eval_ns:.0f} ns per "
         f"evaluation alone ({out['fullcar_rhs_evaluations']} evaluations, "
         f"{out['fullcar_steps']} steps)")
    n_zeta, n_rho, n_speed = (6, 6, 5) if quick else (12, 12, 15)
    cases = [dict(input="bump", wheel="FR", damper="bilinear", zeta_c=float(z), rho=float(r),
                  speed=float(v), duration=3.0)
             for z, r, v in itertools.product(np.linspace(0.05, 0.5, n_zeta),
                                              np.linspace(1.0, 6.0, n_rho),
                                              np.linspace(3.0, 15.0, n_speed))]
    rollplane.simulate_many(cases[:4], full, series=False)
    seconds = math.inf
    for _ in range(1 if quick else 2):
        start = time.perf_counter()
        frame = rollplane.simulate_many(cases, full, series=False)
        seconds = min(seconds, time.perf_counter() - start)
    if not (frame["status"] == "ok").all():
        raise RuntimeError("a run of the full-vehicle batch failed")
    out["fullcar_batch_runs"] = len(cases)
    out["fullcar_runs_per_min_all_cores"] = 60.0 * len(cases) / seconds
    line(f"full vehicle, batch of {len(cases)} bump runs (3 s, peaks only) on all cores: "
         f"{out['fullcar_runs_per_min_all_cores']:.0f} runs per minute")
    return out
