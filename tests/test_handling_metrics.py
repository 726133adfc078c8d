"""The handling metrics (rollplane.measures.handling) on signals whose answers are known in
closed form: a first-order lag's 90 % time, a second-order step's overshoot, a linear steer-a_y
relation, an analytic sine-with-dwell-like trace, sinusoids of known gain and phase."""
import math

import numpy as np
import pytest
from scipy import signal

from rollplane.measures import handling as hm

G = hm.G


def test_first_order_lag_response_time_is_tau_ln10():
    tau, ts, dt = 0.15, 1.0, 1e-3
    t = np.arange(0.0, 4.0 + dt / 2, dt)
    steer = np.where(t < ts, 0.0, 1.0)
    steer[np.isclose(t, ts)] = 0.5            # the 50 % steer point falls on a sample
    r = np.where(t < ts, 0.0, 1.0 - np.exp(-(t - ts) / tau))
    m = hm.step_response(t, 40.0 * steer, 12.0 * r, steady_window=0.5)
    assert m["t_50_s"] == pytest.approx(ts, abs=1e-12)
    assert m["response_time_s"] == pytest.approx(tau * math.log(10.0), rel=1e-5)
    assert m["overshoot_pct"] == pytest.approx(0.0, abs=1e-4)
    assert m["gain"] == pytest.approx(12.0 / 40.0, rel=1e-6)


@pytest.mark.parametrize("zeta", [0.2, 0.45, 0.7])
def test_second_order_step_overshoot_and_peak_time(zeta):
    wn, ts, dt = 2 * math.pi * 1.2, 0.5, 5e-4
    t = np.arange(0.0, 12.0, dt)
    wd = wn * math.sqrt(1 - zeta ** 2)
    tau = np.clip(t - ts, 0.0, None)
    y = 1.0 - np.exp(-zeta * wn * tau) / math.sqrt(1 - zeta ** 2) * np.sin(wd * tau
                                                                              + math.acos(zeta))
    y[t < ts] = 0.0
    steer = np.where(t < ts, 0.0, 1.0)
    steer[np.isclose(t, ts)] = 0.5
    m = hm.step_response(t, steer, -3.0 * y, steady_window=1.0)   # negative: a left step
    expected = 100.0 * math.exp(-math.pi * zeta / math.sqrt(1 - zeta ** 2))
    assert m["overshoot_pct"] == pytest.approx(expected, rel=1e-4, abs=1e-4)
    assert m["peak_response_time_s"] == pytest.approx(math.pi / wd, abs=dt)
    assert m["steady"] == pytest.approx(-3.0, rel=1e-5)
    # 90 % time: the first crossing of 0.9 of the analytic step response
    fine = np.linspace(0, math.pi / wd, 200001)
    yf = 1.0 - np.exp(-zeta * wn * fine) / math.sqrt(1 - zeta ** 2) * np.sin(
        wd * fine + math.acos(zeta))
    assert m["response_time_s"] == pytest.approx(fine[np.argmax(yf >= 0.9)], abs=2 * dt)


def test_linear_steer_relation_gives_the_understeer_gradient():
    K, ratio, L, u = 2.4, 16.0, 2.7, 80 / 3.6                # [deg/g], [-], [m], [m/s]
    a_y = np.linspace(0.0, 7.0, 3001)
    ackermann = math.degrees(L * G / u ** 2)                   # [deg/g]
    delta_sw = ratio * (K + ackermann) * a_y / G               # [deg]
    assert hm.understeer_gradient(a_y, delta_sw, ratio=ratio, wheelbase=L, speed=u) == \
        pytest.approx(K, rel=1e-9)
    # a left ramp (both signs flipped) gives the same gradient
    assert hm.understeer_gradient(-a_y, -delta_sw, ratio=ratio, wheelbase=L, speed=u) == \
        pytest.approx(K, rel=1e-9)
    roll = -4.1 * a_y / G                                      # rolls out of a right turn
    assert hm.gradient(a_y, roll) == pytest.approx(-4.1, rel=1e-9)
    A = hm.steer_at_lateral_acceleration(a_y, delta_sw)
    assert A == pytest.approx(ratio * (K + ackermann) * 0.3, rel=1e-9)
    assert hm.steer_at_lateral_acceleration(-a_y, -delta_sw) == pytest.approx(-A, rel=1e-9)
    assert hm.max_lateral_acceleration(-a_y) == pytest.approx(-7.0)


def test_understeer_window_outside_the_run_is_refused():
    a_y = np.linspace(0.0, 0.5, 50)
    with pytest.raises(ValueError, match="window"):
        hm.understeer_gradient(a_y, a_y, ratio=16, wheelbase=2.7, speed=20.0)
    with pytest.raises(ValueError, match="ratio"):
        hm.understeer_gradient(a_y, a_y, ratio=0.0, wheelbase=2.7, speed=20.0)


def _sine_with_dwell(t, amplitude, t0, f=0.7, dwell=0.5):
    """FMVSS 126's steering profile: a 0.7 Hz sine, a dwell at the second peak."""
    w = 2 * math.pi * f
    s = t - t0
    d = np.zeros_like(t)
    first = (s >= 0) & (s < 0.75 / f)
    d[first] = amplitude * np.sin(w * s[first])
    hold = (s >= 0.75 / f) & (s < 0.75 / f + dwell)
    d[hold] = -amplitude
    last = (s >= 0.75 / f + dwell) & (s < 1 / f + dwell)
    d[last] = amplitude * np.sin(w * (s[last] - dwell))
    return d


def test_sine_with_dwell_analytic_trace():
    dt, t0, f, amp = 1e-3, 1.0, 0.7, 120.0
    t = np.arange(0.0, 6.0, dt)
    delta = _sine_with_dwell(t, amp, t0)
    bos = t0 + math.asin(5.0 / amp) / (2 * math.pi * f)
    cos = t0 + 1 / f + 0.5
    # yaw: a positive lobe while the steer is positive, then the peak toward the dwell's side
    tp, width, r1, r2 = t0 + 1.6, 1.2, 20.0, 30.0
    r = r1 * np.exp(-((t - (t0 + 0.45)) / 0.25) ** 6) - r2 * np.exp(-((t - tp) / width) ** 2)
    a_y = np.where(t >= bos, 2.0 * (t - bos), 0.0)            # [m/s^2], a ramp toward the right
    m = hm.sine_with_dwell_metrics(t, delta, r, a_y, filter_signals=False)
    assert m["bos_s"] == pytest.approx(bos, abs=1e-5)
    assert m["cos_s"] == pytest.approx(cos, abs=dt)   # the profile ends between samples
    assert m["r_peak_deg_s"] == pytest.approx(-r2, rel=1e-4)
    for when, key in ((1.0, "yaw_ratio_1_00"), (1.75, "yaw_ratio_1_75")):
        expected = math.exp(-((m["cos_s"] + when - tp) / width) ** 2)
        assert m[key] == pytest.approx(expected, rel=1e-4, abs=1e-9)
    assert m["lateral_displacement_m"] == pytest.approx(2.0 * 1.07 ** 3 / 6, rel=1e-5)
    assert m["stable"] is (m["yaw_ratio_1_00"] <= 0.35 and m["yaw_ratio_1_75"] <= 0.20)
    # the mirrored run (a left sine with dwell) gives the same ratios and displacement
    mm = hm.sine_with_dwell_metrics(t, -delta, -r, -a_y, filter_signals=False)
    assert mm["yaw_ratio_1_00"] == pytest.approx(m["yaw_ratio_1_00"], rel=1e-12)
    assert mm["lateral_displacement_m"] == pytest.approx(m["lateral_displacement_m"])


def test_sine_with_dwell_verdict():
    good = {"stable": True, "lateral_displacement_m": 2.1}
    slow = {"stable": True, "lateral_displacement_m": 1.5}
    spun = {"stable": False, "lateral_displacement_m": 2.5}
    assert hm.sine_with_dwell_verdict([(4.0, slow), (5.0, good)])["pass"] is True
    assert hm.sine_with_dwell_verdict([(5.0, slow)])["responsiveness_pass"] is False
    assert hm.sine_with_dwell_verdict([(3.0, good)])["responsiveness_pass"] is None
    assert hm.sine_with_dwell_verdict([(5.0, good), (6.0, spun)])["pass"] is False


def test_fmvss126_filter_is_phaseless_with_half_amplitude_at_cutoff():
    dt = 1e-3
    t = np.arange(0.0, 20.0, dt)
    slow = np.sin(2 * math.pi * 0.5 * t)
    out = hm.fmvss126_filter(t, slow)
    mid = slice(5000, 15000)
    assert np.max(np.abs(out[mid] - slow[mid])) < 2e-3      # no lag, unit gain at 0.5 Hz
    gain, phase = hm.sine_response(t[mid], np.sin(2 * math.pi * 6 * t)[mid],
                                   hm.fmvss126_filter(t, np.sin(2 * math.pi * 6 * t))[mid], 6.0)
    assert gain == pytest.approx(0.5, rel=1e-3)              # (1/sqrt 2)^2, forward and back
    assert phase == pytest.approx(0.0, abs=0.05)


def test_sine_pair_gain_and_phase():
    t = np.arange(0.0, 10.0, 2e-3)
    f, gain, phase = 1.3, 0.42, -57.0
    steer = 30.0 * np.sin(2 * math.pi * f * t)
    out = 30.0 * gain * np.sin(2 * math.pi * f * t + math.radians(phase)) + 0.7
    g, p = hm.sine_response(t, steer, out, f)
    assert g == pytest.approx(gain, rel=1e-9)
    assert p == pytest.approx(phase, abs=1e-7)


def test_cross_spectral_response_of_a_first_order_system():
    tau, k = 0.08, 0.35
    dt = 2e-3
    t = np.arange(0.0, 40.0, dt)
    steer = signal.chirp(t, 0.1, t[-1], 3.0, method="logarithmic") * 20.0
    _, out, _ = signal.lsim(([k], [tau, 1.0]), steer, t)
    fr = hm.frequency_response(t, steer, out, segment_s=8.0)
    f = fr["frequency_Hz"]
    band = (f >= 0.3) & (f <= 2.5)
    exact = k / np.sqrt(1 + (2 * math.pi * f * tau) ** 2)
    assert np.allclose(fr["gain"][band], exact[band], rtol=0.03)
    assert np.allclose(fr["phase_deg"][band], -np.degrees(np.arctan(2 * math.pi * f[band] * tau)),
                       atol=2.0)
    # the -3 dB point of the exact curve is the corner frequency 1 / (2 pi tau)
    fine = np.linspace(0.05, 10.0, 20001)
    exact = k / np.sqrt(1 + (2 * math.pi * fine * tau) ** 2)
    assert hm.bandwidth_3db(fine, exact, reference_gain=k) == pytest.approx(
        1 / (2 * math.pi * tau), rel=1e-5)
    phase = -np.degrees(np.arctan(2 * math.pi * fine * tau))
    assert -hm.phase_at(fine, phase, 1.0) == pytest.approx(math.degrees(math.atan(
        2 * math.pi * tau)), rel=1e-6)


def test_two_wheel_lift_needs_both_wheels_of_a_side_at_once():
    t = np.linspace(0.0, 1.0, 101)
    front = np.where((t > 0.2) & (t < 0.5), 0.06, 0.0)
    rear_late = np.where(t > 0.6, 0.06, 0.0)
    rear_overlap = np.where(t > 0.4, 0.06, 0.0)
    assert hm.two_wheel_lift(t, front, rear_late) is None
    assert hm.two_wheel_lift(t, front, rear_overlap) == pytest.approx(t[t > 0.4][0])
    assert hm.two_wheel_lift(t, front, np.where(t > 0.4, 0.05, 0.0)) is None   # < 2 in
    zero = np.zeros_like(t)
    m = hm.fishhook_metrics(t, -5 * np.sin(3 * t), {"FL": zero, "RL": zero, "FR": front,
                                                    "RR": rear_overlap},
                            {c: 4000.0 - 100 * i * t for i, c in enumerate(("FL", "FR", "RL",
                                                                            "RR"))})
    assert m["two_wheel_lift"] and m["two_wheel_lift_side"] == "right"
    assert m["peak_roll_deg"] == pytest.approx(-5.0, abs=1e-3)   # sin(3 t) peaks at t = pi/6
    assert m["min_tire_load_N"]["RR"] == pytest.approx(3700.0)
    assert m["min_tire_load_any_N"] == pytest.approx(3700.0)


def test_cone_hits_from_the_outline_and_the_lanes():
    x = np.linspace(0.0, 60.0, 601)
    lanes = [(0.0, 20.0, -1.2, 1.2), (30.0, 45.0, -3.0, 0.0)]   # second lane to the LEFT
    straight = hm.vehicle_outline(x, np.zeros_like(x), np.zeros_like(x), length_front=3.0,
                                  length_rear=1.5, half_width=0.9)
    result = hm.cone_hits(*straight, lanes)
    assert result["hits"] == 1 and not result["clean"]
    assert result["first_hit_x_m"] == pytest.approx(30.0, abs=0.11)
    shifted = hm.vehicle_outline(x, np.where(x > 22, -1.5, 0.0), np.zeros_like(x),
                                 length_front=0.0, length_rear=0.0, half_width=0.9)
    assert hm.cone_hits(*shifted, lanes)["clean"]
    assert hm.highest_clean_speed([16, 17, 18, 19], [True, True, False, True]) == 17.0
    assert hm.highest_clean_speed([16, 17], [False, True]) is None


def test_yawed_outline_corners():
    X, Y = hm.vehicle_outline([0.0], [0.0], [math.pi / 2], length_front=2.0, length_rear=1.0,
                              half_width=0.5)
    # yawed 90 deg to the right (toward +y): the front points at +y, its left corner at +x
    assert X[0, 0] == pytest.approx(0.5) and Y[0, 0] == pytest.approx(2.0)
    assert X[0, 3] == pytest.approx(-0.5) and Y[0, 3] == pytest.approx(-1.0)


def test_steer_at_first_crossing_of_a_ramp():
    """A ramp by hand: a_y = 0.2 m/s^2 per deg of steer, sampled every 0.5 deg: 4 m/s^2 at
    20 deg exactly, between samples at 4.1 m/s^2 (20.5 deg); a left ramp keeps its sign; a run
    that never gets there has no angle."""
    steer = np.arange(0.0, 40.0, 0.5)
    assert hm.steer_at_first_crossing(0.2 * steer, steer, 4.0) == pytest.approx(20.0)
    assert hm.steer_at_first_crossing(0.2 * steer, steer, 4.1) == pytest.approx(20.5)
    assert hm.steer_at_first_crossing(-0.2 * steer, -steer, 4.1) == pytest.approx(-20.5)
    # the FIRST crossing: a car past its limit falls back below the level
    rising_falling = np.concatenate([0.2 * steer, 0.2 * steer[::-1]])
    doubled = np.concatenate([steer, steer + 40.0])
    assert hm.steer_at_first_crossing(rising_falling, doubled, 4.0) == pytest.approx(20.0)
    assert hm.steer_at_first_crossing(0.05 * steer, steer, 4.0) is None
    with pytest.raises(ValueError, match="level"):
        hm.steer_at_first_crossing(0.2 * steer, steer, 0.0)


def test_rollover_ssf_and_first_lift():
    assert hm.static_stability_factor(1.5, 0.55) == pytest.approx(1.5 / 1.1)
    angle = np.linspace(0.0, 60.0, 61)                        # [deg], 1 deg steps
    loads = {"FL": 4000 - 80.0 * angle, "RL": 3000 - 59.0 * angle, "FR": 4000 + 80 * angle,
             "RR": 3000 + 59 * angle}
    found = hm.tilt_table_threshold(angle, loads)
    assert found["angle_deg"] == pytest.approx(50.0, rel=1e-12)   # FL reaches zero at 50 deg
    assert found["corner"] == "FL"
    assert found["tilt_table_ratio"] == pytest.approx(math.tan(math.radians(50.0)))
    a_y = np.linspace(0.0, 9.0, 91)
    lift = hm.first_lift(a_y, [5000 - 600 * a_y, 5000 + 600 * a_y])
    assert lift["value"] == pytest.approx(5000 / 600, rel=1e-12)
    assert hm.first_lift(a_y, [5000 + 0 * a_y]) is None
