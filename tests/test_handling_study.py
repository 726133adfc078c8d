"""The handling study (rollplane.studies.handling) wired through a stand-in model whose answers
are known in closed form (tests/handling_standin.py: the linear bicycle model by hand)."""
import math

import numpy as np
import pytest

import rollplane
from rollplane.studies import handling as study

from handling_standin import (G, ROLL_ZETA, standin_simulate, understeer_gradient_deg_per_g,
                              vehicle_numbers)

REQUIRED = ("ramp_steer.understeer_gradient_deg_per_g", "ramp_steer.roll_gradient_deg_per_g",
            "ramp_steer.steer_at_0_3g_deg", "step_steer.yaw_rate_response_time_s",
            "step_steer.yaw_rate_overshoot_pct", "rollover.ssf", "rollover.tilt_table_ratio")


@pytest.fixture(scope="module")
def vehicle():
    return rollplane.load_vehicle(model="full")


@pytest.fixture(scope="module")
def result(vehicle):
    return study.handling_study(vehicle, runner=standin_simulate)


def test_required_keys_present_and_finite(result):
    assert set(result.metrics) == set(study.TESTS)
    for damper in result.dampers:
        flat = result.metrics_of(damper)
        for key in REQUIRED:
            assert key in flat and math.isfinite(flat[key]), key


def test_ramp_steer_gives_the_bicycle_models_understeer_gradient(result, vehicle):
    K = understeer_gradient_deg_per_g(vehicle)
    for d in result.dampers:
        assert result.metrics["ramp_steer"]["understeer_gradient_deg_per_g"][d] == \
            pytest.approx(K, rel=0.02)
        # roll follows a_y with the stand-in's gradient (quasi-static ramp)
        assert result.metrics["ramp_steer"]["roll_gradient_deg_per_g"][d] == \
            pytest.approx(-4.0, rel=0.02)


def test_step_steer_steady_yaw_gain_is_the_bicycle_models(result, vehicle):
    m, a, b, L, _, _ = vehicle_numbers(vehicle)
    u = study.TEST_SPEED
    K = math.radians(understeer_gradient_deg_per_g(vehicle))           # [rad/g]
    gain = (u / L) / (1 + K * u ** 2 / (G * L)) / vehicle.steering.ratio   # [1/s]: deg/s per deg
    for d in result.dampers:
        s = result.metrics["step_steer"]
        assert s["yaw_rate_gain_deg_s_per_deg"][d] == pytest.approx(gain, rel=0.01)
        assert 0.0 < s["yaw_rate_response_time_s"][d] < 1.0


def test_more_roll_damping_gives_less_roll_overshoot(result):
    over = result.metrics["step_steer"]["roll_overshoot_pct"]
    assert ROLL_ZETA["bilinear_0.1_5"] > ROLL_ZETA["linear"]
    assert over["bilinear_0.1_5"] < over["linear"]
    # the same steering for both: A from the first pair
    assert result.settings["A_from"] == "linear"


def test_tilt_table_of_a_rigid_vehicle_is_its_ssf(result, vehicle):
    _, _, _, _, T, h = vehicle_numbers(vehicle)
    r = result.metrics["rollover"]
    assert r["ssf"] == pytest.approx(T / (2 * h), rel=1e-9)
    assert r["tilt_table_ratio"] == pytest.approx(T / (2 * h), rel=1e-3)


def test_sine_with_dwell_and_fishhook_series(result):
    swd = result.metrics["sine_with_dwell"]
    for d in result.dampers:
        rows = swd["runs"][d]
        assert [r["scale_A"] for r in rows] == list(study.SWD_SCALES)
        assert all(r["yaw_ratio_1_75"] is not None for r in rows)
        assert swd["pass"][d] in (True, False)
        hook = result.metrics["fishhook"]
        assert len(hook["runs"][d]) == len(study.FISHHOOK_SPEEDS_MPH)
        assert hook["min_tire_load_N"][d] >= 0.0


def test_lane_change_highest_clean_speed(result, vehicle):
    # the stand-in's driver follows the centreline exactly: the outline (axle to axle, the
    # vehicle's width) stays inside every lane at every speed
    for d in result.dampers:
        assert result.metrics["lane_change"]["highest_clean_speed_m_s"][d] == \
            pytest.approx(max(study.LANE_SPEEDS_KMH) / 3.6)
        assert all(row["cone_hits"] == 0 for row in result.metrics["lane_change"]["runs"][d])
    # the course is ISO 3888-2's for the vehicle file's width
    from rollplane.steering import LaneChange
    assert result.settings["lane_change"]["lanes"] == [list(x) for x in
                                                       LaneChange.for_vehicle(vehicle).lanes()]


def test_frequency_response_low_gain_matches_the_steady_gain(result):
    f = result.metrics["frequency_response"]
    s = result.metrics["step_steer"]
    for d in result.dampers:
        assert f["yaw_rate_gain_low_deg_s_per_deg"][d] == pytest.approx(
            s["yaw_rate_gain_deg_s_per_deg"][d], rel=0.05)
        assert f["yaw_rate_phase_lag_1Hz_deg"][d] > 0.0


def test_to_pandas_and_tables(result):
    frame = result.to_pandas()
    assert {"test", "metric", "damper", "value"} <= set(frame.columns)
    assert frame.attrs["units"]["understeer_gradient_deg_per_g"] == "deg/g"
    from rollplane.studies.handling_tables import FIGURES
    assert set(result.tables) == set(FIGURES)
    for name, table in result.tables.items():
        assert len(table) > 0 and "damper" in table.columns, name


def test_bad_options(vehicle):
    with pytest.raises(ValueError, match="dampers"):
        study.handling_study(vehicle, dampers=("nope",), runner=standin_simulate)
    with pytest.raises(ValueError, match="full vehicle"):
        study.handling_study(rollplane.load_vehicle(), runner=standin_simulate)
    with pytest.raises(ValueError, match="unknown option"):
        study.handling_study(vehicle, runner=standin_simulate, rtoll=1e-6)
    with pytest.raises(ValueError, match="tests"):
        study.handling_study(vehicle, runner=standin_simulate, tests=("skidpad",))
    with pytest.raises(ValueError, match="width"):
        study.handling_study(vehicle.replace(width=None), runner=standin_simulate)
    with pytest.raises(ValueError, match="vehicle_width"):
        study.handling_study(vehicle, runner=standin_simulate, vehicle_width=-1.0)


def test_a_selection_of_tests(vehicle):
    only = study.handling_study(vehicle, runner=standin_simulate, tests=("step_steer",))
    assert only.metrics["fishhook"] == {} and only.metrics["rollover"] == {}
    assert set(only.tables) == {"ramp_steer", "step_steer"}
    assert math.isfinite(only.metrics["step_steer"]["yaw_rate_overshoot_pct"]["linear"])
