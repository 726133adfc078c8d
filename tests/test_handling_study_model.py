"""The handling study on the handling model itself (rollplane.simulate's steering inputs): every
metric key present and finite, and the two damper pairs differing as mechanics says (more roll
damping: less roll overshoot in the step, less roll gain and more roll phase lag at 1 Hz).
The numbers' references are in test_handling_metrics.py (closed forms) and
test_handling_study.py (the bicycle model by hand); here the wiring to the real model."""
import json
import math

import pytest

import rollplane
from rollplane.cli import main
from rollplane.studies import handling as study

SOFT = {"damper": "bilinear", "zeta_c": 0.05, "rho": 1.0}
FIRM = {"damper": "bilinear", "zeta_c": 0.6, "rho": 1.0}


@pytest.fixture(scope="module")
def result():
    return study.handling_study(dampers=(SOFT, FIRM),
                                tests=("step_steer", "frequency_response", "sine_with_dwell",
                                       "fishhook", "lane_change"))


def _finite(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def test_keys_present_and_finite(result):
    soft, firm = result.dampers
    for damper in (soft, firm):
        flat = result.metrics_of(damper)
        for key in ("ramp_steer.understeer_gradient_deg_per_g",
                    "ramp_steer.roll_gradient_deg_per_g", "ramp_steer.steer_at_0_3g_deg",
                    "ramp_steer.sideslip_gradient_deg_per_g",
                    "ramp_steer.max_lateral_acceleration_m_s2",
                    "step_steer.yaw_rate_response_time_s", "step_steer.yaw_rate_overshoot_pct",
                    "step_steer.lateral_acceleration_response_time_s",
                    "step_steer.roll_overshoot_pct", "step_steer.yaw_rate_gain_deg_s_per_deg",
                    "frequency_response.yaw_rate_phase_lag_1Hz_deg",
                    "frequency_response.yaw_rate_bandwidth_Hz",
                    "fishhook.peak_roll_deg", "fishhook.min_tire_load_N"):
            assert _finite(flat[key]), (damper, key, flat[key])
        assert flat["sine_with_dwell.pass"] in (True, False)
        assert len(result.metrics["sine_with_dwell"]["runs"][damper]) == len(study.SWD_SCALES)
        assert len(result.metrics["lane_change"]["runs"][damper]) == len(study.LANE_SPEEDS_KMH)


def test_signs_of_a_right_turn(result):
    for damper in result.dampers:
        flat = result.metrics_of(damper)
        # a right steer: a_y and yaw rate positive, the body rolls out of the turn (negative)
        assert flat["step_steer.yaw_rate_gain_deg_s_per_deg"] > 0
        assert flat["ramp_steer.roll_gradient_deg_per_g"] < 0
        assert flat["ramp_steer.steer_at_0_3g_deg"] > 0


def test_step_steer_reaches_iso_7401s_steady_level(result):
    """ISO 7401 clause 10: the step's angle is that of 4 m/s^2 steady, read off the quasi-steady
    ramp; the step then settles there (the first pair's angle for both; a transient step at
    80 km/h settles within a few per cent of the quasi-static level)."""
    first, _ = result.dampers
    steady = result.metrics_of(first)["step_steer.lateral_acceleration_steady_m_s2"]
    assert steady == pytest.approx(study.STEP_TARGET_M_S2, rel=0.05)


def test_more_roll_damping_less_roll_overshoot(result):
    soft, firm = result.dampers
    step = result.metrics["step_steer"]
    assert step["roll_overshoot_pct"][firm] < step["roll_overshoot_pct"][soft]
    fr = result.metrics["frequency_response"]
    assert fr["roll_gain_1Hz_deg_per_deg"][firm] < fr["roll_gain_1Hz_deg_per_deg"][soft]
    assert fr["roll_phase_lag_1Hz_deg"][firm] > fr["roll_phase_lag_1Hz_deg"][soft]
    # the steady state does not depend on the dampers
    assert step["yaw_rate_gain_deg_s_per_deg"][firm] == pytest.approx(
        step["yaw_rate_gain_deg_s_per_deg"][soft], rel=1e-3)


def test_ssf_from_the_vehicle_data():
    v = rollplane.load_vehicle(model="full")
    ssf, track, height = study.vehicle_ssf(v)
    m_u = sum(c.unsprung_mass for a in v.axles for c in (a.left, a.right))
    h = (v.sprung.mass * v.sprung.cg[1] + m_u * v.front.left.hard_points.wheel_centre[1]) \
        / v.total_mass
    assert ssf == pytest.approx(2 * v.front.half_track / (2 * h), rel=1e-12)


def test_cli_on_the_model(tmp_path):
    out = tmp_path / "handling"
    assert main(["handling", "--out", str(out), "--quiet"]) == 0
    data = json.loads((out / "handling.json").read_text())
    for key in study.TESTS:
        assert key in data
    for damper in data["dampers"]:
        for test, key in (("ramp_steer", "understeer_gradient_deg_per_g"),
                          ("ramp_steer", "roll_gradient_deg_per_g"),
                          ("ramp_steer", "steer_at_0_3g_deg"),
                          ("step_steer", "yaw_rate_response_time_s"),
                          ("step_steer", "yaw_rate_overshoot_pct")):
            assert _finite(data[test][key][damper]), (test, key, damper)
    rollover = data["rollover"]
    assert _finite(rollover["ssf"]) and _finite(rollover["tilt_table_ratio"])
    # the suspension's and the tires' compliance: the tilt table lifts a wheel below SSF
    assert 0.5 * rollover["ssf"] < rollover["tilt_table_ratio"] < rollover["ssf"]
    assert rollover["tilt_table_ratio"] == pytest.approx(
        math.tan(math.radians(rollover["tilt_table_angle_deg"])), rel=1e-12)
