"""Handling-model benchmarks (issue 18): called by ``benchmarks/run.py`` (``run(quick, line)``).

1. one 5-s step steer (ISO 7401: 30 deg at 400 deg/s, 80 km/h held), every measure at 1 kHz,
   as a user gets it (``rollplane.simulate``), against the full vehicle's 3-s bump run timed in
   the same process (interleaved rounds, best of each): ``handling_single_run_s``,
   ``handling_over_fullcar``;
2. the cost of one right-hand-side evaluation of the handling model with the packaged Magic
   Formula tire, at the states of its step steer: ``handling_rhs_eval_ns`` (and the linear tire's,
   ``handling_rhs_eval_linear_ns``);
3. a batch of 5-s step steers over a (zeta_c, rho) grid, peaks only, on all cores:
   ``handling_runs_per_min_all_cores``, with the processor time it got over its wall time
   (``handling_batch_cpu_utilisation``: well below the core count, the machine was shared) and
   the runs per processor-minute (``handling_runs_per_cpu_min``: the rate per core the code
   allows, whatever else ran).
"""
from __future__ import annotations

import dataclasses
import itertools
import math
import time

import numpy as np

from bench_fullcar import FULL_RUN, _best_interleaved

STEP_RUN = {"input": "step-steer", "steer": 30.0, "speed": 80 / 3.6, "duration": 5.0}


def magic_formula_vehicle(vehicle):
    """The vehicle on the packaged .tir tire, both axles."""
    from rollplane.tires import DEFAULT_TIR, read_tir
    from rollplane.vehicle import TireForces

    forces = TireForces(model="magic-formula", sigma_y=None, file=DEFAULT_TIR,
                        magic_formula_tire=read_tir(DEFAULT_TIR))
    return vehicle.replace(front=dataclasses.replace(vehicle.front, tire_forces=forces),
                           rear=dataclasses.replace(vehicle.rear, tire_forces=forces))


def handling_states(result):
    """The handling model's states ``x`` (24) at the samples of a result."""
    from rollplane.models import fullcar, handling

    q = [result[name] for name in fullcar.STATE_NAMES]
    planar = [result["X"], result["Y"], np.radians(result["psi_deg"])]
    rates = [result[f"{name}_dot"] for name in fullcar.STATE_NAMES]
    velocity = [result["u"], result["v"], np.radians(result["r_deg_s"])]
    tires = [result[f"v_tire_{c}"] for c in handling.CORNERS]
    return np.ascontiguousarray(np.column_stack(q + planar + rates + velocity + tires))


def rhs_cost_ns(vehicle, repeat=20, rounds=5):
    """Nanoseconds per handling ``evaluate`` at the states of a step steer of ``vehicle``."""
    import rollplane
    from rollplane import solve
    from rollplane.models import handling

    from _kernel_probe import _make_probe, probe_cost_ns

    result = rollplane.simulate(vehicle, **STEP_RUN)
    spec = solve.prepare(vehicle, **STEP_RUN)
    probe = _make_probe(handling.evaluate, handling.N_STATE, handling.WORK_SIZE)
    return probe_cost_ns(probe, np.ascontiguousarray(result["t"]), handling_states(result), spec,
                         repeat, rounds)


def run(quick, line=print):
    import rollplane
    from rollplane.vehicle import load_vehicle

    full = load_vehicle(model="full")
    step = rollplane.simulate(full, **STEP_RUN)                # load both kernels
    rollplane.simulate(full, **FULL_RUN)
    if not step.ok:
        raise RuntimeError(f"the step steer failed: {step.message}")
    step_s, full_s = _best_interleaved(
        [lambda: rollplane.simulate(full, **STEP_RUN), lambda: rollplane.simulate(full, **FULL_RUN)],
        repeat=5 if quick else 20, rounds=3 if quick else 5)
    mf = magic_formula_vehicle(full)
    out = {"handling_single_run_s": step_s, "handling_fullcar_single_run_s": full_s,
           "handling_over_fullcar": step_s / full_s,
           "handling_rhs_eval_ns": rhs_cost_ns(mf),
           "handling_rhs_eval_linear_ns": rhs_cost_ns(full),
           "handling_rhs_evaluations": step.stats["rhs_evaluations"],
           "handling_steps": step.stats["steps"]}
    line(f"handling model, one 5-s step steer (30 deg, 80 km/h), every measure at 1 kHz: "
         f"{step_s * 1e3:.2f} ms, {out['handling_over_fullcar']:.2f}x the full vehicle's 3-s "
         f"bump run ({full_s * 1e3:.2f} ms) in the same process; "
         f"{out['handling_rhs_eval_ns']:.0f} ns per evaluation with the Magic Formula "
         f"({out['handling_rhs_eval_linear_ns']:.0f} ns linear tire; "
         f"{out['handling_rhs_evaluations']} evaluations, {out['handling_steps']} steps)")
    # one batch shares its input tables: the same step steer, dampers over a (zeta_c, rho) grid
    n_zeta, n_rho = (8, 8) if quick else (16, 16)
    cases = [dict(STEP_RUN, damper="bilinear", zeta_c=float(z), rho=float(r))
             for z, r in itertools.product(np.linspace(0.1, 0.5, n_zeta),
                                           np.linspace(1.0, 5.0, n_rho))]
    rollplane.simulate_many(cases[:4], full, series=False)
    seconds = math.inf
    for _ in range(1 if quick else 2):
        cpu, start = time.process_time(), time.perf_counter()
        frame = rollplane.simulate_many(cases, full, series=False)
        wall = time.perf_counter() - start
        if wall < seconds:
            seconds = wall
            cpu_s = time.process_time() - cpu
    if not (frame["status"] == "ok").all():
        raise RuntimeError("a run of the handling batch failed")
    out["handling_batch_runs"] = len(cases)
    out["handling_runs_per_min_all_cores"] = 60.0 * len(cases) / seconds
    out["handling_batch_cpu_utilisation"] = cpu_s / seconds
    out["handling_runs_per_cpu_min"] = 60.0 * len(cases) / cpu_s
    line(f"handling model, batch of {len(cases)} 5-s step steers (peaks only) on all cores: "
         f"{out['handling_runs_per_min_all_cores']:.0f} runs per minute "
         f"({out['handling_batch_cpu_utilisation']:.2f} cores busy; "
         f"{out['handling_runs_per_cpu_min']:.0f} runs per processor-minute)")
    return out


if __name__ == "__main__":
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    print(run(quick="--quick" in sys.argv))
