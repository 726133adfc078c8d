"""The largest step a run takes when the caller gives none (docs/handling.md, "Solver").

A steering run of the handling model on a flat road takes the model's own bound
(``handling.DEFAULT_MAX_STEP``, 20 ms); a road input keeps the project's 10 ms
(``solve.DEFAULT_MAX_STEP``), as do the full vehicle's and the half-car's ride runs; an explicit
``max_step=`` always wins. Each check compares a default run with explicit runs at both bounds,
so it tests the step the integrator took, not only what the metadata says.
"""
from __future__ import annotations

import numpy as np
import pytest

import rollplane
from rollplane import solve
from rollplane.inputs import RoundedPulse
from rollplane.models import handling

STEP = dict(input="step-steer", steer=30.0, speed=22.0, duration=1.5)
BUMP = RoundedPulse(amplitude=0.03, length=0.4, wheel="front")


@pytest.fixture(scope="module")
def full():
    return rollplane.load_vehicle(model="full")


def _same(a, b):
    return a.series.shape == b.series.shape and np.array_equal(a.series, b.series)


def test_the_two_bounds_differ():
    # the premise of every check below: the flat-road default is not the project's
    assert handling.DEFAULT_MAX_STEP > solve.DEFAULT_MAX_STEP


def test_a_flat_road_steering_run_takes_the_models_bound(full):
    default = rollplane.simulate(full, **STEP)
    wide = rollplane.simulate(full, **STEP, max_step=handling.DEFAULT_MAX_STEP)
    narrow = rollplane.simulate(full, **STEP, max_step=solve.DEFAULT_MAX_STEP)
    assert default.metadata["max_step_s"] == handling.DEFAULT_MAX_STEP
    assert _same(default, wide)
    assert not _same(default, narrow)     # the bound is active on this run
    assert default.stats["steps"] < narrow.stats["steps"]


def test_a_road_input_keeps_the_projects_bound(full):
    default = rollplane.simulate(full, **STEP, road=BUMP)
    narrow = rollplane.simulate(full, **STEP, road=BUMP, max_step=solve.DEFAULT_MAX_STEP)
    wide = rollplane.simulate(full, **STEP, road=BUMP, max_step=handling.DEFAULT_MAX_STEP)
    assert default.metadata["max_step_s"] == solve.DEFAULT_MAX_STEP
    assert _same(default, narrow)
    assert not _same(default, wide)


def test_an_explicit_bound_wins(full):
    result = rollplane.simulate(full, **STEP, max_step=5e-3)
    assert result.metadata["max_step_s"] == 5e-3
    assert _same(result, rollplane.simulate(full, **STEP, max_step=5e-3))
    with pytest.raises(ValueError, match="max_step"):
        rollplane.simulate(full, **STEP, max_step=0.0)


@pytest.mark.parametrize("model", ["half", "full"])
def test_ride_runs_keep_the_projects_bound(model):
    vehicle = rollplane.load_vehicle(model=model)
    default = rollplane.simulate(vehicle, input="bump", speed=5.0, duration=1.0)
    narrow = rollplane.simulate(vehicle, input="bump", speed=5.0, duration=1.0,
                                max_step=solve.DEFAULT_MAX_STEP)
    assert default.metadata["max_step_s"] == solve.DEFAULT_MAX_STEP
    assert _same(default, narrow)


def test_a_batch_runs_each_case_at_its_own_bound(full):
    # a flat-road and a bumpy case in one batch: each as its single run (the batch splits the
    # parallel calls by bound), in the order given
    cases = [dict(STEP, road=BUMP), dict(STEP), dict(STEP, road=BUMP, damper="linear")]
    batch = rollplane.simulate_many(cases, full)
    for case, result in zip(cases, batch):
        single = rollplane.simulate(full, **case)
        assert result.metadata["max_step_s"] == single.metadata["max_step_s"]
        assert _same(result, single)
    assert [r.metadata["max_step_s"] for r in batch] == [
        solve.DEFAULT_MAX_STEP, handling.DEFAULT_MAX_STEP, solve.DEFAULT_MAX_STEP]
    frame = rollplane.simulate_many(cases, full, series=False)
    assert list(frame["max_step_s"]) == [r.metadata["max_step_s"] for r in batch]
    for i, case in enumerate(cases):
        alone = rollplane.simulate_many([case], full, series=False)
        assert frame["peak_a_y"][i] == alone["peak_a_y"][0]
        assert frame["rhs_evaluations"][i] == batch[i].stats["rhs_evaluations"]
    explicit = rollplane.simulate_many(cases, full, series=False, max_step=5e-3)
    assert list(explicit["max_step_s"]) == [5e-3] * 3


def test_the_cli_takes_the_models_bound_unless_given(tmp_path, capsys):
    from rollplane.cli import main

    seen = []
    real = solve.simulate

    def recording(*args, **kwargs):
        result = real(*args, **kwargs)
        seen.append(result.metadata["max_step_s"])
        return result

    run = ["simulate", "--model", "full", "--input", "step-steer", "--steer", "10",
           "--duration", "0.3"]
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(solve, "simulate", recording)
        assert main(run + ["--out", str(tmp_path / "a")]) == 0
        assert main(run + ["--max-step", "0.005", "--out", str(tmp_path / "b")]) == 0
    assert seen == [handling.DEFAULT_MAX_STEP, 5e-3]
    capsys.readouterr()
    assert main(run + ["--max-step", "0", "--out", str(tmp_path / "c")]) == 1
    err = capsys.readouterr().err.strip()
    assert "max_step" in err and len(err.splitlines()) == 1
    assert not (tmp_path / "c").exists()
