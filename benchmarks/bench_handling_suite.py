"""The handling study warm (issue 18): called by ``benchmarks/run.py`` (``run(quick, line)``).

``rollplane.studies.handling.handling_study()`` on the built-in full vehicle with its two default
damper pairs (every test of HANDLING.md 5, its metrics and the figures' tables, no files written),
once to load the kernels, then timed (best of 1 quick / 2 full): ``handling_suite_warm_s``
(target < 20 s), ``handling_suite_runs``.
"""
from __future__ import annotations

import math
import time


def run(quick, line=print):
    from rollplane.studies.handling import handling_study

    study = handling_study()                      # compiles / loads the kernels
    seconds = math.inf
    for _ in range(1 if quick else 2):
        start = time.perf_counter()
        study = handling_study()
        seconds = min(seconds, time.perf_counter() - start)
    failed = [key for key, result in study.runs.items() if not result.ok]
    out = {"handling_suite_warm_s": seconds, "handling_suite_runs": len(study.runs),
           "handling_suite_runs_ended_early": len(failed)}
    line(f"handling study ({len(study.runs)} runs: ramp, step, sweep, sine with dwell, fishhook, "
         f"lane change, tilt table, two damper pairs; {len(failed)} ended early by spin-out or "
         f"rollover), warm: {seconds:.2f} s")
    return out
