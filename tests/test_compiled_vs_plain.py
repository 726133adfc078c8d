"""The fast compiled path against plain references (numerics tier; docs/performance.md).

(a) ``simulate(method="compiled")`` (rollplane's DOPRI5) against ``method="scipy"`` (SciPy's
    ``solve_ivp`` RK45 on the same model functions): two independent integrators agree at a tight
    tolerance;
(b) the compiled integrator against the same integrator run as plain Python
    (``NUMBA_DISABLE_JIT=1``, in a subprocess) - what the compilation and its optimizations
    (views without reference counting, inlining) must not change;
(c) ``model.evaluate`` compiled against its ``py_func`` and, in the subprocess, against the whole
    model as plain Python, at random states;
(d) the parallel batch (``prange`` threads sharing the input tables) against single runs.

No timing is asserted here; ``benchmarks/run.py`` measures the speed.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import rollplane
from rollplane import solve
from rollplane.models import halfcar as model
from conftest import SUBPROCESS_HANG_GUARD_S

PRESETS = ("exact", "paper")


def _scale(series):
    """Each measure's largest magnitude over the run (1 where a measure stays zero)."""
    scale = np.abs(series).max(axis=0)
    scale[scale == 0.0] = 1.0
    return scale


def _relative(a, b):
    return np.abs(a - b) / _scale(b)


def _random_states(rng, n):
    """Assemblable states around the design position: heave, roll, wheel travel and rates."""
    q = rng.uniform([-0.03, -0.05, -0.04, -0.04], [0.03, 0.05, 0.04, 0.04], size=(n, 4))
    q_dot = rng.uniform(-0.5, 0.5, size=(n, 4))
    return np.ascontiguousarray(np.hstack([q, q_dot]))


def _evaluate_all(spec, times, states):
    xdot = np.empty((len(states), 8))
    rows = np.empty((len(states), model.N_OUTPUTS))
    work = np.empty(24)
    for k, (t, x) in enumerate(zip(times, states)):
        status = model.evaluate(float(t), x, spec.params, spec.road_table, spec.lateral_table,
                                xdot[k], work, rows[k])
        assert status == model.STATUS_OK
    return xdot, rows


# --- (a) two integrators ----------------------------------------------------------------------

@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("case", [dict(input="bump", speed=9.0, damper="bilinear_0.1_5"),
                                  dict(input="lateral", damper="bilinear_0.2_2")])
def test_compiled_and_scipy_integrators_agree(vehicle, preset, case):
    options = dict(case, preset=preset, duration=1.0, rtol=1e-10, atol=1e-12)
    fast = rollplane.simulate(vehicle, **options)
    plain = rollplane.simulate(vehicle, **options, method="scipy")
    assert fast.ok and plain.ok
    assert fast.series.shape == plain.series.shape
    assert np.max(_relative(fast.series, plain.series)) < 1e-6
    fast_peaks, plain_peaks = fast.peaks(), plain.peaks()
    scale = dict(zip(fast.columns, _scale(plain.series)))
    for name, value in plain_peaks.items():
        assert abs(fast_peaks[name] - value) <= 1e-6 * scale[name], name


# --- (b), (c) the same code, compiled and as plain Python ---------------------------------------

_PLAIN_CHILD = textwrap.dedent("""
    import json, sys
    import numpy as np
    import numba
    assert numba.config.DISABLE_JIT
    from rollplane import solve
    from rollplane.models import halfcar as model
    job = json.loads(sys.argv[1])
    out = {}
    for preset in job["presets"]:
        spec = solve.prepare(preset=preset, input="bump", speed=3.0, duration=job["duration"])
        result = solve.run(spec)
        assert result.ok, result.message
        np.save(f"{job['folder']}/series_{preset}.npy", result.series)
        states = np.load(f"{job['folder']}/states.npy")
        times = np.load(f"{job['folder']}/times.npy")
        xdot = np.empty((len(states), 8))
        rows = np.empty((len(states), model.N_OUTPUTS))
        work = np.empty(24)
        for k in range(len(states)):
            assert model.evaluate(float(times[k]), states[k], spec.params, spec.road_table,
                                  spec.lateral_table, xdot[k], work, rows[k]) == 0
        np.save(f"{job['folder']}/xdot_{preset}.npy", xdot)
        np.save(f"{job['folder']}/rows_{preset}.npy", rows)
        out[preset] = result.stats
    print(json.dumps(out))
""")

PLAIN_DURATION = 0.3   # [s]: the plain-Python run takes well under a second


@pytest.fixture(scope="module")
def plain_python(tmp_path_factory):
    """The bump run and random-state evaluations with ``NUMBA_DISABLE_JIT=1`` (subprocess)."""
    folder = tmp_path_factory.mktemp("plain")
    rng = np.random.default_rng(4)
    states = _random_states(rng, 40)
    times = rng.uniform(0.0, 0.5, size=len(states))
    np.save(folder / "states.npy", states)
    np.save(folder / "times.npy", times)
    job = {"presets": list(PRESETS), "duration": PLAIN_DURATION, "folder": str(folder)}
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    proc = subprocess.run([sys.executable, "-c", _PLAIN_CHILD, json.dumps(job)], env=env,
                          capture_output=True, text=True, timeout=SUBPROCESS_HANG_GUARD_S)
    assert proc.returncode == 0, proc.stderr[-2000:]
    stats = json.loads(proc.stdout.strip().splitlines()[-1])
    return folder, states, times, stats


@pytest.mark.parametrize("preset", PRESETS)
def test_same_integrator_compiled_and_plain_python_agree(plain_python, preset):
    folder, _, _, stats = plain_python
    spec = solve.prepare(preset=preset, input="bump", speed=3.0, duration=PLAIN_DURATION)
    compiled = solve.run(spec)
    plain = np.load(folder / f"series_{preset}.npy")
    assert compiled.ok
    # the same steps (identical step control to rounding), hence the same samples
    assert compiled.stats["steps"] == stats[preset]["steps"]
    assert compiled.series.shape == plain.shape
    assert np.max(_relative(compiled.series, plain)) < 1e-9


@pytest.mark.parametrize("preset", PRESETS)
def test_evaluate_compiled_and_plain_python_agree_at_random_states(plain_python, preset):
    folder, states, times, _ = plain_python
    spec = solve.prepare(preset=preset, input="bump", speed=3.0, duration=PLAIN_DURATION)
    xdot, rows = _evaluate_all(spec, times, states)
    for name, compiled in (("xdot", xdot), ("rows", rows)):
        plain = np.load(folder / f"{name}_{preset}.npy")
        scale = np.abs(plain).max(axis=0) + 1e-300
        np.testing.assert_allclose(compiled / scale, plain / scale, rtol=0.0, atol=1e-12,
                                   err_msg=name)


@pytest.mark.parametrize("preset", PRESETS)
def test_evaluate_compiled_and_py_func_agree_at_random_states(vehicle, preset, rng):
    spec = solve.prepare(vehicle, preset=preset, input="bump", speed=9.0, duration=1.0)
    states = _random_states(rng, 50)
    times = rng.uniform(0.0, 0.3, size=len(states))
    work = np.empty(24)
    for t, x in zip(times, states):
        results = []
        for evaluate in (model.evaluate, model.evaluate.py_func):
            xdot = np.empty(8)
            row = np.empty(model.N_OUTPUTS)
            assert evaluate(float(t), x, spec.params, spec.road_table, spec.lateral_table, xdot,
                            work, row) == model.STATUS_OK
            results.append((xdot, row))
        (xdot_c, row_c), (xdot_p, row_p) = results
        np.testing.assert_allclose(xdot_c, xdot_p, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(row_c, row_p, rtol=1e-12, atol=1e-12)
    # the state derivative without the output row is the same derivative
    xdot_no_row = np.empty(8)
    model.evaluate(float(times[-1]), states[-1], spec.params, spec.road_table,
                   spec.lateral_table, xdot_no_row, work, np.empty(0))
    np.testing.assert_array_equal(xdot_no_row, xdot_c)


# --- (d) parallel batch ---------------------------------------------------------------------

def test_parallel_batch_equals_single_runs(vehicle):
    cases = [dict(input=inp, damper=d, speed=v, duration=0.8)
             for inp in ("bump", "pothole") for d in ("linear", "bilinear_0.1_5")
             for v in (3.0, 12.0)]
    frame = rollplane.simulate_many(cases, vehicle, series=False, chunk_size=4)
    assert (frame["status"] == "ok").all()
    for case, (_, row) in zip(cases, frame.iterrows()):
        single = rollplane.simulate(vehicle, **case)
        for name, value in single.peaks().items():
            if name != "t":
                assert row[f"peak_{name}"] == value, (case, name)
