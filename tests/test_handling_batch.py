"""A batch of handling runs prepares what its cases share once (``solve.prepare``'s cache).

Regression tests of a restructuring: a run prepared within a batch (the vector without dampers
built once and each case's dampers written into a copy, ``set_dampers``; the steering inputs
built once per set of options) is bit for bit the run prepared on its own, and so are the
batch's results.
"""
from __future__ import annotations

import numpy as np
import pytest

import rollplane
from rollplane import solve
from rollplane.inputs import RoundedPulse
from rollplane.models import handling
from rollplane.steering import StepSteer

STEP = dict(input="step-steer", steer=20.0, speed=20.0, duration=1.0)
CASES = [dict(STEP, damper="bilinear", zeta_c=0.2, rho=2.0),
         dict(STEP, damper="bilinear", zeta_c=0.4, rho=1.0, preset="paper"),
         dict(STEP, damper="linear"),
         dict(STEP, damper="bilinear", zeta_c=0.2, rho=2.0, tire_damping=False),
         dict(STEP),
         dict(STEP, steer=-20.0, damper="bilinear", zeta_c=0.3, rho=3.0),
         dict(input="sine-dwell", steer=40.0, speed=20.0, duration=1.0, damper="linear"),
         dict(STEP, road=RoundedPulse(amplitude=0.02, length=0.4, wheel="front"),
              damper="bilinear", zeta_c=0.2, rho=2.0),
         dict(steering=StepSteer(steer=15.0, speed=20.0), duration=1.0, damper="bilinear",
              zeta_c=0.25, rho=2.5)]


@pytest.fixture(scope="module")
def full():
    return rollplane.load_vehicle(model="full")


def test_a_batch_prepares_each_run_as_it_is_prepared_alone(full):
    statics = handling.static_equilibrium(full)
    cache = {}
    for case in CASES:
        batch = solve.prepare(full, statics=statics, cache=cache, **case)
        alone = solve.prepare(full, **case)
        assert np.array_equal(batch.params, alone.params)
        assert np.array_equal(batch.lateral_table, alone.lateral_table)
        assert np.array_equal(batch.road_table, alone.road_table)
        assert np.array_equal(batch.initial_state, alone.initial_state)
        assert batch.metadata == alone.metadata
    # the damper is in the vector: two designs of the same vehicle differ there
    a = solve.prepare(full, cache=cache, **CASES[0]).params
    b = solve.prepare(full, cache=cache, **CASES[5]).params
    assert not np.array_equal(a, b)


def test_set_dampers_writes_what_the_parameter_vector_holds(full):
    statics = handling.static_equilibrium(full)
    bare = handling.parameter_vector(full, statics=statics)
    for zeta_c, rho in ((0.1, 1.0), (0.5, 5.0)):
        vehicle = solve.resolve_damper(full, "bilinear", zeta_c, rho)
        expected = handling.parameter_vector(vehicle, statics=statics)
        assert not np.array_equal(bare, expected)
        assert np.array_equal(handling.set_dampers(bare.copy(), vehicle), expected)


def test_a_batchs_results_are_the_single_runs(full):
    cases = [dict(STEP, damper="bilinear", zeta_c=z, rho=r) for z, r in ((0.1, 1.0), (0.4, 4.0))]
    batch = rollplane.simulate_many(cases, full)
    for case, result in zip(cases, batch):
        single = rollplane.simulate(full, **case)
        assert np.array_equal(result.series, single.series)
        assert result.metadata == single.metadata
