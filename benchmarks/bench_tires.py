"""Cost of one compiled tire evaluation (``rollplane.tires.compiled.tire_forces``), in ns.

Run: ``python benchmarks/bench_tires.py`` (CPU time of this thread, best of several rounds, so that other processes on the machine inflate it less than wall time). The
handling model's right-hand side budget is < 2 us for four tires (issue 18). Prints one line per
case: the packaged PAC2002 file and the MF 6.1 test file in pure cornering (kappa = 0) and
combined slip, and the linear tire.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from numba import njit

from rollplane.tires import LinearTire, read_tir, DEFAULT_TIR
from rollplane.tires.compiled import N_TIRE_BLOCK, tire_forces

MF61_FILE = Path(__file__).parents[1] / "tests" / "data" / "mf61_all_terms.tir"


@njit(cache=False)
def _four_tires(p, inputs, repeat):
    """Four tires per right-hand side, at the inputs' rows (so nothing is constant-folded)."""
    checksum = 0.0
    for _ in range(repeat):
        for k in range(inputs.shape[0]):
            for j in range(4):
                fx, fy, mz, flags = tire_forces(p, j * N_TIRE_BLOCK, inputs[k, 0], inputs[k, 1],
                                                inputs[k, 2], inputs[k, 3], inputs[k, 4])
                checksum += fx + fy + mz + flags
    return checksum


def cost_ns(tire, kappa, rounds=7, rows=2000, repeat=50):
    block = np.concatenate([tire.parameter_block(side) for side in ("left", "right") * 2])
    rng = np.random.default_rng(0)
    inputs = np.column_stack([rng.uniform(2000, 6000, rows),
                              rng.uniform(-0.1, 0.1, rows) if kappa else np.zeros(rows),
                              rng.uniform(-0.1, 0.1, rows), rng.uniform(-0.05, 0.05, rows),
                              rng.uniform(10, 40, rows)])
    _four_tires(block, inputs[:2], 1)
    best = np.inf
    for _ in range(rounds):
        start = time.thread_time()
        _four_tires(block, inputs, repeat)
        best = min(best, time.thread_time() - start)
    return best / (rows * repeat) * 1e9      # per four tires


def main():
    linear = LinearTire(C_alpha=70000.0, C_gamma=3000.0, mu=1.0, sigma_y=0.5,
                        load_sensitive=True, fz_nominal=4000.0, C_kappa=80000.0)
    cases = [("PAC2002 (packaged), kappa = 0", read_tir(DEFAULT_TIR), False),
             ("PAC2002 (packaged), combined", read_tir(DEFAULT_TIR), True),
             ("MF 6.1 (test file), kappa = 0", read_tir(MF61_FILE), False),
             ("MF 6.1 (test file), combined", read_tir(MF61_FILE), True),
             ("linear", linear, True)]
    for label, tire, kappa in cases:
        four = cost_ns(tire, kappa)
        print(f"{label:<32s} {four / 4:7.0f} ns per tire, {four:7.0f} ns per four tires")


if __name__ == "__main__":
    main()
