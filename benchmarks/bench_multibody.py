"""Timing of the multibody cross-check (docs/validation.md): one 3-s run of the Exudyn half-car
and of the Exudyn full vehicle per case.

``run(quick)`` returns the figures (merged into ``benchmarks/results.json`` by ``run.py``); run it
alone with ``python benchmarks/bench_multibody.py [--quick]``. Times are the best of a few
repetitions (wall and CPU of the process), the multibody engine at its default steps; the
agreement with the exact preset (rtol 1e-10) is recorded with them.
"""
from __future__ import annotations

import sys
import time

CASES = (
    ("bump", {"input": "bump", "speed": 3.0}),
    ("lateral", {"input": "lateral"}),
    ("liftoff", {"input": "pothole", "speed": 10.0, "damper": "bilinear_0.1_5", "step": 2.5e-5}),
)
FULL_CASES = (
    ("full_bump_FR", {"input": "bump", "wheel": "FR", "speed": 3.0}),
    ("full_braking", {"input": "braking"}),
)
MEASURES = ("z_s", "z_s_ddot", "roll_deg", "z_uL", "z_uR", "camber_L_deg", "camber_R_deg",
            "y_uL", "y_uR", "s_L", "s_R", "dl_L", "dl_R", "f_damper_L", "f_damper_R",
            "theta_T", "F_tL", "F_tR")


def run(quick=False):
    """Best wall and CPU time [s] of a 3-s multibody run per case, and its agreement."""
    import numpy as np

    import rollplane
    from rollplane.multibody import simulate_multibody
    from rollplane.validate import FULL_MEASURES

    repeat = 1 if quick else 3
    simulate_multibody(input="bump", duration=0.01)   # compile the force element first
    half, full = rollplane.load_vehicle(), rollplane.load_vehicle(model="full")
    out = {}
    runs = [(half, MEASURES, case) for case in CASES] + [(full, FULL_MEASURES, case)
                                                         for case in FULL_CASES]
    for vehicle, measures, (name, options) in runs:
        wall, cpu = [], []
        for _ in range(repeat):
            w, c = time.perf_counter(), time.process_time()
            result = simulate_multibody(vehicle, duration=3.0, **options).raise_for_status()
            wall.append(time.perf_counter() - w)
            cpu.append(time.process_time() - c)
        options = {k: v for k, v in options.items() if k != "step"}
        exact = rollplane.simulate(vehicle, duration=3.0, rtol=1e-10, atol=1e-13, **options)
        worst = max(float(np.max(np.abs(result[m] - exact[m])) / np.ptp(result[m]))
                    for m in measures if np.ptp(result[m]) > 1e-9)
        out[f"multibody_{name}_3s_wall_s"] = min(wall)
        out[f"multibody_{name}_3s_cpu_s"] = min(cpu)
        out[f"multibody_{name}_max_rel_diff_exact"] = worst
    return out


if __name__ == "__main__":
    figures = run(quick="--quick" in sys.argv[1:])
    for key, value in figures.items():
        print(f"{key}: {value:.4g}")
