"""Compiled probes of the kernel for ``benchmarks/run.py``: the cost of one right-hand-side
evaluation on its own, and the batch kernel without the Python preparation of the runs."""
from __future__ import annotations

import math
import time
import types

import numpy as np
from numba import njit

from rollplane import solve

from rollplane.models import halfcar as model

STATE_COLUMNS = ("z_s", "phi_s", "z_uL", "z_uR", "z_s_dot", "phi_s_dot", "z_uL_dot", "z_uR_dot")

if hasattr(solve, "_unowned"):
    _unowned = solve._unowned
else:   # an older kernel (the "before" figures of docs/performance.md): plain arrays
    @njit
    def _unowned(array):
        return array


def _probe_template(times, states, p, road, lateral, repeat):
    """:func:`_evaluate_states` for any model: ``evaluate`` and ``N_STATE`` are bound as globals
    by :func:`_make_probe`, as ``rollplane.integrator.build`` binds them for the integrator."""
    xdot = np.empty(N_STATE)
    work = np.empty(WORK_SIZE)  # noqa: F821
    p_view = _unowned(p)
    road_view = _unowned(road)
    lateral_view = _unowned(lateral)
    xdot_view = _unowned(xdot)
    work_view = _unowned(work)
    states_view = _unowned(states)
    checksum = 0.0
    for _ in range(repeat):
        for k in range(times.shape[0]):
            evaluate(times[k], states_view[k], p_view, road_view, lateral_view, xdot_view,  # noqa: F821
                     work_view, work_view[:0])
            checksum += xdot_view[N_STATE - 1]  # noqa: F821
    return checksum + xdot[0] + work[0] * 0.0


def _make_probe(evaluate, n_state, work_size=24):
    namespace = dict(globals(), evaluate=evaluate, N_STATE=n_state, WORK_SIZE=work_size)
    return njit(types.FunctionType(_probe_template.__code__, namespace, "probe"))


# the half-car's probe: evaluate the right-hand side (no output row) at every state, ``repeat``
# times, the arrays reaching ``model.evaluate`` as the integrator hands them (views without owner)
_evaluate_states = _make_probe(model.evaluate, model.N_STATE)


def evaluate_cost_ns(spec, result, repeat=20, rounds=5, model_module=None):
    """Nanoseconds per ``evaluate`` call at the states of ``result`` (best of ``rounds``); the
    half-car's ``model.evaluate`` unless ``model_module`` (e.g. ``rollplane.models.fullcar``) is given."""
    if model_module is None:
        probe, names = _evaluate_states, STATE_COLUMNS
    else:
        probe = _make_probe(model_module.evaluate, model_module.N_STATE)
        names = model_module.STATE_NAMES + tuple(f"{n}_dot" for n in model_module.STATE_NAMES)
    times = np.ascontiguousarray(result["t"])
    states = np.ascontiguousarray(np.column_stack([result[name] for name in names]))
    return probe_cost_ns(probe, times, states, spec, repeat, rounds)


def probe_cost_ns(probe, times, states, spec, repeat, rounds):
    """Nanoseconds per ``evaluate`` call of a probe (:func:`_make_probe`) over ``states`` at
    ``times`` with the run ``spec``'s tables: warmed on two states, then best of ``rounds``."""
    probe(times[:2], states[:2], spec.params, spec.road_table, spec.lateral_table, 1)
    best = math.inf
    for _ in range(rounds):
        start = time.perf_counter()
        probe(times, states, spec.params, spec.road_table, spec.lateral_table, repeat)
        best = min(best, time.perf_counter() - start)
    return best / (repeat * times.shape[0]) * 1e9


def kernel_batch_seconds(specs, repeat=1, output_rate=solve.DEFAULT_OUTPUT_RATE):
    """Best wall time [s] of ``solve.integrate_batch`` over prepared runs (peaks only), with the
    default tolerances, on the current number of Numba threads."""
    n = len(specs)
    params = np.ascontiguousarray(np.stack([s.params for s in specs]))
    x0 = np.ascontiguousarray(np.stack([s.initial_state for s in specs]))
    durations = np.array([s.duration for s in specs])
    series = np.zeros((n, 0, model.N_OUTPUTS))
    peaks = np.zeros((n, model.N_OUTPUTS))
    tails = np.zeros((n, model.N_OUTPUTS))
    stats = np.zeros((n, solve.N_STATS))
    status = np.zeros(n, dtype=np.int64)
    best = math.inf
    for _ in range(repeat):
        start = time.perf_counter()
        solve.integrate_batch(params, specs[0].road_table, specs[0].lateral_table, x0, durations,
                              1.0 / output_rate, solve.DEFAULT_RTOL, solve.DEFAULT_ATOL,
                              solve.DEFAULT_MAX_STEP, solve.JACKING_WINDOW, series, peaks,
                              tails, stats, status)
        best = min(best, time.perf_counter() - start)
    if np.any(status != solve.STATUS_OK):
        raise RuntimeError("a run of the kernel batch failed")
    return best
