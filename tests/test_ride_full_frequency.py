"""The frequency-domain ride analysis of the full vehicle (ROADS.md 6, FULLCAR.md 5-6): it agrees
with the time domain for the linear damper, the road's wheelbase delay filters bounce and pitch
as a ride engineer expects, correlated tracks give no roll, the linearised seat terms."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from rollplane import comfort, linear, measures, ride, roads
from rollplane.cli import main
from rollplane.vehicle import load_vehicle

CORNERS = ("FL", "FR", "RL", "RR")
# the driver's seat (0.3 m behind the front axle, 0.35 m left) and a rear passenger's (0.3 m
# ahead of the rear axle), both at G's height (docs/roads.md 5)
FRONT_SEAT = (0.95, -0.35, 0.0)
REAR_SEAT = (-1.15, -0.35, 0.0)


@pytest.fixture(scope="module")
def full():
    return load_vehicle(model="full")


@pytest.fixture(scope="module")
def long_class_c(full):
    """Class C at 20 m/s, 4 km (200 s), the half-car's agreement test's seed. The pitch and roll
    angle RMS are ~1 Hz body-mode measures: on 2 km one realisation scatters by up to ~5-7 %
    about the spectral value, on 4 km by ~3 % (on 10 km ~1 %)."""
    spec = ride.road_spec("C", vehicle=full, length_m=4000.0, seed=3)
    return ride.ride_analysis(full, road=spec, speed=20.0, damper="linear", method="both",
                              seat_offset=FRONT_SEAT)


def test_time_and_frequency_domain_agree_for_the_linear_damper(full, long_class_c):
    analysis = long_class_c
    time, freq = analysis.measures["time"], analysis.measures["frequency"]
    # the rear seat from the same run and the same road spectrum
    lead_in = analysis.road.lead_in_s(20.0)
    rear_time = measures.comfort_axes(analysis.result, full, lead_in, REAR_SEAT)
    rear_freq = ride.frequency_domain_measures(full, analysis.road, 20.0, seat_offset=REAR_SEAT)
    for seat, (t, f) in {"front": (time, freq), "rear": (rear_time, rear_freq)}.items():
        for key in ("a_w_vertical_m_s2", "a_w_lateral_m_s2", "a_w_longitudinal_m_s2",
                    "a_w_roll_rad_s2", "a_w_pitch_rad_s2", "a_w_total_m_s2"):
            assert t[key] == pytest.approx(f[key], rel=0.05), (seat, key)
    # the rear seat rides worse than the front one, in both domains
    assert rear_time["a_w_vertical_m_s2"] > 1.1 * time["a_w_vertical_m_s2"]
    assert rear_freq["a_w_vertical_m_s2"] > 1.1 * freq["a_w_vertical_m_s2"]
    assert time["a_w_vertical_m_s2"] > 0.3  # class C at 20 m/s is a real excitation
    for c in CORNERS:
        assert time[f"dlc_{c}"] == pytest.approx(freq[f"dlc_{c}"], rel=0.10), c
        assert time[f"travel_rms_{c}_m"] == pytest.approx(freq[f"travel_rms_{c}_m"], rel=0.10), c
    # the rear tires see the front road again L / V later: the rear DLC is its own number
    assert freq["dlc_RR"] != pytest.approx(freq["dlc_FR"], rel=0.02)
    assert time["pitch_rms_deg"] == pytest.approx(freq["pitch_rms_deg"], rel=0.05)
    assert time["roll_rms_deg"] == pytest.approx(freq["roll_rms_deg"], rel=0.05)
    assert freq["evaluated_duration_s"] == pytest.approx(199.5)
    summary = analysis.summary()
    assert summary["method"] == "both"
    diff = summary["time_vs_frequency_percent"]
    assert {"a_w_pitch_rad_s2", "dlc_RR", "pitch_rms_deg", "llt_rms"} <= set(diff)
    assert diff["a_w_pitch_rad_s2"] == pytest.approx(
        100.0 * (time["a_w_pitch_rad_s2"] / freq["a_w_pitch_rad_s2"] - 1.0))
    assert summary["settings"]["linear_model"]["wheelbase_delay_s"] == pytest.approx(
        full.sprung.wheelbase / 20.0)
    json.dumps(summary, allow_nan=False)


def test_track_transfers_are_the_four_wheel_cross_spectrum(full):
    # ROADS.md 6 with the 4x4 matrix of the wheels built from the 2x2 track matrix and the delay
    # exp(-j w L / V) by hand, against the code's track transfers through the 2x2 formula
    speed = 12.0
    model = linear.linearize(full, outputs=("pitch_deg", "z_s_ddot", "F_tRR"))
    spec = ride.road_spec("C", vehicle=full, length_m=500.0)
    f = np.geomspace(0.3, 30.0, 60)
    wheels = np.stack([model.transfer(f, tuple(float(i == k) for i in range(4)))
                       for k in range(4)], axis=-1)                  # (n_f, n_y, 4), no delay
    track = roads.road_cross_spectrum(spec, f, speed)                 # (n_f, 2, 2)
    delay = np.exp(-2j * math.pi * f * full.sprung.wheelbase / speed)
    e = np.zeros((f.size, 4, 2), complex)
    e[:, 0, 0] = e[:, 1, 1] = 1.0
    e[:, 2, 0] = e[:, 3, 1] = delay
    s4 = e @ track @ np.conj(np.transpose(e, (0, 2, 1)))
    by_hand = np.real(np.einsum("fyi,fij,fyj->fy", wheels, s4, np.conj(wheels)))
    code = ride.output_psd(spec, speed, f, *ride.road_transfers(model, f, speed))
    np.testing.assert_allclose(code, by_hand, rtol=1e-9, atol=1e-12 * np.max(by_hand))
    with pytest.raises(ValueError, match="speed"):
        ride.road_transfers(model, f)


def test_correlated_tracks_give_no_roll_in_the_frequency_domain(full):
    spec = ride.road_spec("C", vehicle=full, length_m=500.0, coherence="correlated")
    out = ride.frequency_domain_measures(full, spec, 20.0, seat_offset=FRONT_SEAT)
    independent = ride.frequency_domain_measures(
        full, ride.road_spec("C", vehicle=full, length_m=500.0, coherence="independent"), 20.0,
        seat_offset=FRONT_SEAT)
    for key in ("a_w_roll_rad_s2", "a_w_lateral_m_s2", "roll_rms_deg", "nlt_rms_front",
                "nlt_rms_rear"):
        assert independent[key] > 0.0, key
        assert out[key] < 1e-6 * independent[key], key
    assert out["a_w_vertical_m_s2"] > 0.3 and out["a_w_pitch_rad_s2"] > 0.1
    assert out["dlc_FL"] == pytest.approx(out["dlc_FR"], rel=1e-9)
    assert out["camber_rms_RL_deg"] == pytest.approx(out["camber_rms_RR_deg"], rel=1e-9)


def test_the_wheelbase_filters_bounce_and_pitch(full):
    # Rear wheels meet the front wheels' road tau = L / V later. At the body's bounce frequency
    # f_b, tau = 1 / (2 f_b) puts the rear input in antiphase with the front one: the axles push
    # the body in opposite senses, pitch is excited and bounce cancels; tau = 1 / f_b puts them in
    # phase: bounce is excited and pitch cancels (up to the front/rear asymmetry). To compare
    # only the delay, both speeds get the same road *in time*: G_d(n0) ~ 1 / V and the spatial
    # band scaled with 1 / V give the same temporal PSD S(f) = G_d(f / V) / V over the same
    # 0.3-15 Hz, and with the same seed the same front-wheel signal; correlated tracks (no roll,
    # and the coherence's spatial-frequency dependence out of the way).
    wheelbase = full.sprung.wheelbase
    f_b = next(m for m in linear.modes(full) if m.name == "heave").natural_frequency
    speeds = {"antiphase": 2.0 * f_b * wheelbase, "inphase": f_b * wheelbase}
    out = {}
    for name, speed in speeds.items():
        spec = ride.road_spec(gd_n0=roads.gd_n0_of("C") * 20.0 / speed, vehicle=full,
                              coherence="correlated", n_min=0.3 / speed, n_max=15.0 / speed,
                              length_m=60.0 * speed)
        analysis = ride.ride_analysis(full, road=spec, speed=speed, damper="linear",
                                      method="both")
        spectra = analysis.spectra["frequency"]
        at_fb = {axis: float(np.interp(f_b, spectra["f"], spectra[axis]))
                 for axis in ("pitch", "vertical")}   # default seat: at the CG, z_s_ddot
        out[name] = dict(analysis.measures, at_fb=at_fb)
    anti, inph = out["antiphase"], out["inphase"]
    # the pitch acceleration PSD at f_b: |H_front - H_rear|^2 against |H_front + H_rear|^2
    assert anti["at_fb"]["pitch"] > 10.0 * inph["at_fb"]["pitch"]
    assert inph["at_fb"]["vertical"] > 10.0 * anti["at_fb"]["vertical"]
    # and over the whole band, in both domains
    for method in ("time", "frequency"):
        assert anti[method]["a_w_pitch_rad_s2"] > 1.2 * inph[method]["a_w_pitch_rad_s2"], method


def test_linear_seat_coefficients_of_a_body_point(full):
    from rollplane.models.fullcar import roll_axis_at

    x, y, dz = REAR_SEAT[0], 0.4, 0.1
    coefficients = measures.linear_seat_coefficients(full, (x, y, dz))
    ray, raz = roll_axis_at(full, x)
    h0 = full.sprung.cg[1] + dz - raz
    g = full.gravity
    # small angles: z_s_ddot - x theta_ddot - (y - Ra_y) phi_ddot; f_y = h0 phi_ddot - g phi;
    # f_x = h0 theta_ddot - g theta (docs/roads.md 5)
    assert coefficients["vertical"] == pytest.approx(
        {"z_s_ddot": 1.0, "theta_s_ddot": -x, "phi_s_ddot": -(y - ray)})
    assert coefficients["lateral"] == pytest.approx({"phi_s_ddot": h0, "phi_s": -g})
    assert coefficients["longitudinal"] == pytest.approx({"theta_s_ddot": h0, "theta_s": -g})
    assert coefficients["pitch"] == {"theta_s_ddot": 1.0}
    assert coefficients["roll"] == {"phi_s_ddot": 1.0}
    assert set(coefficients) == set(measures.seat_axes(full))


def test_ride_cli_both_methods_on_the_full_vehicle(tmp_path, capsys):
    out = tmp_path / "ride"
    assert main(["ride", "--model", "full", "--class", "C", "--speed", "20", "--length", "200",
                 "--method", "both", "--seat-offset", "0.95", "-0.35", "0",
                 "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "time:" in printed and "frequency:" in printed
    summary = json.loads((out / "ride.json").read_text())
    assert summary["method"] == "both" and set(summary["measures"]) == {"time", "frequency"}
    freq = summary["measures"]["frequency"]
    assert freq["mtvv_pitch_rad_s2"] is None and freq["a_w_pitch_rad_s2"] > 0
    assert "dlc_RR" in summary["time_vs_frequency_percent"]
    assert (out / "ride_spectra.png").exists() and (out / "timeseries.csv").exists()
    out = tmp_path / "ride_freq"
    assert main(["ride", "--model", "full", "--class", "C", "--speed", "20", "--length", "200",
                 "--method", "frequency", "--out", str(out)]) == 0
    summary = json.loads((out / "ride.json").read_text())
    assert summary["primary_method"] == "frequency" and summary["dlc_RL"] > 0
    assert not (out / "timeseries.csv").exists()
    # the weighted pitch of the ride.json is that of the linear model's We-weighted PSD
    assert summary["a_w_pitch_rad_s2"] == pytest.approx(
        ride.frequency_domain_measures(load_vehicle(model="full"),
                                       ride.road_spec("C", vehicle=load_vehicle(model="full"),
                                                      length_m=200.0), 20.0)
        ["a_w_pitch_rad_s2"], rel=1e-12)
    assert comfort.comfort_reaction(summary["a_w_total_m_s2"]) == summary["comfort_reaction"]
