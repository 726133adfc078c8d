"""Tests of rollplane.ride (ROADS.md 3-6): time and frequency domain agree for the linear damper,
a sine road gives the RMS its frequency response predicts, the road-spectrum algebra, the map and
the command line."""
from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest
from figcheck import assert_figure

from rollplane import comfort, linear, measures, ride, roads
from rollplane.cli import main
from rollplane.models.halfcar import static_equilibrium

HEADLINE = ("a_w_vertical_m_s2", "a_w_lateral_m_s2", "a_w_roll_rad_s2", "vdv_vertical_m_s1_75",
            "crest_factor_vertical", "dlc_L", "dlc_R", "liftoff_fraction_L", "liftoff_fraction_R",
            "travel_rms_m", "travel_max_m", "camber_rms_L_deg", "camber_rms_R_deg",
            "roll_rms_deg", "comfort_reaction")


# ---------------------------------------------------------------------------------------------
# ROADS.md 6: the two ways agree for the linear damper
# ---------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def long_class_c(vehicle):
    spec = ride.road_spec("C", vehicle=vehicle, length_m=2000.0, seed=3)
    return ride.ride_analysis(vehicle, road=spec, speed=20.0, damper="linear", method="both")


def test_time_and_frequency_domain_agree_for_the_linear_damper(long_class_c):
    time, freq = long_class_c.measures["time"], long_class_c.measures["frequency"]
    for key in ("a_w_vertical_m_s2", "a_w_lateral_m_s2", "a_w_roll_rad_s2", "dlc_L", "dlc_R"):
        assert time[key] == pytest.approx(freq[key], rel=0.05), key
    assert time["a_w_vertical_m_s2"] > 0.3  # class C at 20 m/s is a real excitation
    # the measured part is 1990 m at 20 m/s, after the 10 m lead-in
    assert time["evaluated_duration_s"] == pytest.approx(99.5, abs=2e-3)
    assert freq["evaluated_duration_s"] == pytest.approx(99.5)
    summary = long_class_c.summary()
    assert summary["method"] == "both"
    assert abs(summary["time_vs_frequency_percent"]["a_w_vertical_m_s2"]) < 5.0
    json.dumps(summary, allow_nan=False)


def test_sine_road_gives_the_rms_the_frf_predicts(vehicle):
    # one harmonic on the left track only (heave and roll together), with the usual lead-in
    speed, amplitude = 10.0, 0.003
    linear_model = linear.linearize(vehicle, damper="linear", outputs=ride.LINEAR_OUTPUTS)
    seat = measures.linear_seat_coefficients(vehicle)
    statics = static_equilibrium(vehicle)
    for frequency in (1.5, 9.0):
        empty = np.zeros(0)
        road = roads.RandomRoad(left_freq=np.array([frequency / speed]),
                                left_amp=np.array([amplitude]), left_phase=np.array([0.3]),
                                right_freq=empty, right_amp=empty, right_phase=empty,
                                lead_in_m=10.0, length_m=170.0)
        result = ride.simulate_ride(vehicle, ride.random_road_input(road), speed,
                                    damper="linear").raise_for_status()
        settle = 7.0  # [s]: lead-in and transients over; then 10 s = whole periods
        mask = result.time >= settle - 1e-9
        h_left, h_right = ride.road_transfers(linear_model, [frequency])
        predicted = {name: abs(h_left[0, linear_model.output_index(name)]) * amplitude
                     / math.sqrt(2) for name in ("z_s_ddot", "phi_s_ddot", "roll_deg", "F_tL",
                                                 "F_tR", "dl_L", "camber_L_deg")}
        measured = {name: measures.rms(result[name][mask]) for name in ("z_s_ddot", "phi_s_ddot",
                                                                        "roll_deg")}
        measured["F_tL"] = measures.rms(result["F_tL"][mask] - statics.tire_load[0])
        measured["F_tR"] = measures.rms(result["F_tR"][mask] - statics.tire_load[1])
        measured["dl_L"] = measures.rms(result["dl_L"][mask]
                                        - measures.static_strut_deflection(statics)[0])
        measured["camber_L_deg"] = measures.rms(result["camber_L_deg"][mask])
        for name, value in predicted.items():
            assert measured[name] == pytest.approx(value, rel=2e-3), (frequency, name)
        # the weighted seat signals: |W(f)| |H_seat(f)| A / sqrt(2)
        comfort_out = measures.comfort_axes(result, vehicle, settle)
        for axis, weighting, unit in (("vertical", "Wk", "m"), ("lateral", "Wd", "m"),
                                      ("roll", "We", "rad")):
            g_left, _ = ride.combined_transfer(linear_model, (h_left, h_right), seat[axis])
            expected = (comfort.weighting_magnitude(weighting, frequency) * abs(g_left[0])
                        * amplitude / math.sqrt(2))
            assert comfort_out[f"a_w_{axis}_{unit}_s2"] == pytest.approx(expected, rel=2e-3), \
                (frequency, axis)
        # a sine's crest factor (after the weighting filter has settled)
        assert comfort_out["crest_factor_vertical"] == pytest.approx(math.sqrt(2), rel=0.01)


# ---------------------------------------------------------------------------------------------
# the spectral algebra and invariants
# ---------------------------------------------------------------------------------------------

def test_output_psd_of_unit_responses_integrates_to_the_road_variance():
    from scipy.integrate import trapezoid

    spec = ride.road_spec("C", track_width_m=1.5, length_m=500.0, seed=1)
    speed = 15.0
    f = np.geomspace(speed * spec.n_min, speed * spec.n_max, 20001)
    ones, zeros = np.ones(f.size, complex), np.zeros(f.size, complex)
    # one wheel: the track variance of ROADS.md 1 (sigma = 15.2 mm for class C)
    assert trapezoid(ride.output_psd(spec, speed, f, ones, zeros), f) == pytest.approx(
        roads.class_variance("C"), rel=1e-6)
    # difference of the tracks: 2 int G_d (1 - gamma) dn, in spatial frequency
    n = np.geomspace(spec.n_min, spec.n_max, 20001)
    expected = trapezoid(2.0 * spec.psd(n) * (1.0 - np.sqrt(spec.coherence_at(2 * np.pi * n))), n)
    assert trapezoid(ride.output_psd(spec, speed, f, ones, -ones), f) == pytest.approx(
        expected, rel=1e-4)


def test_correlated_road_gives_no_roll_in_either_domain(vehicle):
    spec = ride.road_spec("C", vehicle=vehicle, length_m=300.0, seed=2, coherence="correlated")
    out = ride.ride_analysis(vehicle, road=spec, speed=15.0, damper="bilinear_0.1_5",
                             method="both").measures
    independent = ride.frequency_domain_measures(
        vehicle, ride.road_spec("C", vehicle=vehicle, length_m=300.0, seed=2,
                                coherence="independent"), 15.0)
    for method in ("time", "frequency"):
        assert out[method]["roll_rms_deg"] < 1e-6 * independent["roll_rms_deg"], method
        assert out[method]["a_w_roll_rad_s2"] < 1e-6 * independent["a_w_roll_rad_s2"], method
        assert out[method]["a_w_vertical_m_s2"] > 0.3


def test_gaussian_peak_factor_grows_with_duration():
    f = np.linspace(0.5, 20.0, 400)
    psd = np.ones_like(f)
    short, long = (ride.gaussian_peak_factor(f, psd, t) for t in (10.0, 1000.0))
    assert 2.5 < short < long < 5.0
    assert ride.gaussian_peak_factor(f, np.zeros_like(f), 10.0) is None


BAND_HZ, RECORD_S = (0.5, 3.0), 100.0   # an ideal band-limited Gaussian process, its records


def test_gaussian_peak_factor_is_the_closed_form_of_a_band_limited_spectrum():
    # flat one-sided PSD on [f1, f2]: m0 = S (f2 - f1), m2 = S (f2^3 - f1^3) / 3, so the
    # zero up-crossing rate is nu0 = sqrt(m2 / m0); Davenport with the 2 nu0 T peaks of |x|
    f1, f2 = BAND_HZ
    f = np.linspace(0.0, 10.0, 20001)
    psd = np.where((f >= f1) & (f <= f2), 1.0, 0.0)
    nu0 = math.sqrt((f2 ** 3 - f1 ** 3) / (3.0 * (f2 - f1)))
    k = math.sqrt(2.0 * math.log(2.0 * nu0 * RECORD_S))
    assert ride.gaussian_peak_factor(f, psd, RECORD_S) == pytest.approx(k + 0.5772 / k, rel=1e-4)


def test_gaussian_peak_factor_matches_the_largest_peaks_of_gaussian_records():
    """Mean of max |x| / sigma over 400 records of a band-limited Gaussian process (random
    Fourier coefficients, 50 Hz sampling) against the estimate: within 2 % (the ensemble's
    standard error is 0.5 %; dropping the Euler-constant term or halving the rate moves the
    estimate by 5 %)."""
    f1, f2 = BAND_HZ
    fs, n_records = 50.0, 400
    n = int(RECORD_S * fs)
    rng = np.random.default_rng(20261215)
    freqs = np.fft.rfftfreq(n, 1.0 / fs)
    band = (freqs >= f1) & (freqs <= f2)
    coefficients = (rng.standard_normal((n_records, freqs.size))
                    + 1j * rng.standard_normal((n_records, freqs.size))) * band
    records = np.fft.irfft(coefficients, n=n, axis=1)
    sigma = np.sqrt(np.mean(records ** 2))
    observed = float(np.mean(np.abs(records).max(axis=1) / sigma))
    f = np.linspace(0.0, 10.0, 20001)
    psd = np.where((f >= f1) & (f <= f2), 1.0, 0.0)
    assert ride.gaussian_peak_factor(f, psd, RECORD_S) == pytest.approx(observed, rel=0.02)


# ---------------------------------------------------------------------------------------------
# roads as inputs
# ---------------------------------------------------------------------------------------------

def test_measured_profile_runs_like_the_random_road_it_came_from(vehicle, tmp_path):
    spec = ride.road_spec("C", vehicle=vehicle, length_m=300.0, seed=4)
    random_road = ride.random_road_input(spec)
    roads.write_profile_csv(random_road.table(), tmp_path / "road.csv")
    measured = ride.measured_road_input(tmp_path / "road.csv")
    assert measured.spec is None and measured.length_m == pytest.approx(300.0)
    a = ride.ride_analysis(vehicle, road=random_road, speed=15.0, damper="linear").measures["time"]
    b = ride.ride_analysis(vehicle, road=measured, speed=15.0, damper="linear").measures["time"]
    for key in ("a_w_vertical_m_s2", "a_w_lateral_m_s2", "dlc_R", "travel_rms_m"):
        assert b[key] == pytest.approx(a[key], rel=0.02), key
    with pytest.raises(ValueError, match="measured profile"):
        ride.ride_analysis(vehicle, road=measured, speed=15.0, method="frequency")


def test_measured_profile_is_faded_in(tmp_path):
    x = np.linspace(0.0, 50.0, 501)
    table = pd.DataFrame({"x_m": x, "z_L_m": np.full_like(x, 0.02), "z_R_m": np.zeros_like(x)})
    road = ride.measured_road_input(table, lead_in_m=10.0)
    z = np.asarray(road.profile.z_left)
    assert z[0] == 0.0 and z[x >= 10.0] == pytest.approx(0.02)
    with pytest.raises(ValueError, match="lead_in_m"):
        ride.measured_road_input(table, lead_in_m=60.0)


def test_road_spectra_follow_the_models(vehicle):
    spec = ride.road_spec("C", vehicle=vehicle, length_m=2000.0, seed=1)
    spectra = ride.road_spectra(ride.random_road_input(spec))
    n = spectra["n"]
    band = (n > 0.05) & (n < 2.0)
    ratio = spectra["psd_L"][band].mean() / spectra["psd_model"][band].mean()
    assert ratio == pytest.approx(1.0, abs=0.15)
    coh_band = (spectra["n_coherence"] > 0.05) & (spectra["n_coherence"] < 2.0)
    error = spectra["coherence"][coh_band] - spectra["coherence_model"][coh_band]
    assert np.mean(np.abs(error)) < 0.08


# ---------------------------------------------------------------------------------------------
# ride map and API
# ---------------------------------------------------------------------------------------------

def test_ride_map_batches_agree_with_single_runs(vehicle):
    frame = ride.ride_map(vehicle, speeds=[10.0, 25.0], classes=["B"], method="both",
                          length_m=200.0, progress=False)
    assert len(frame) == 2 * 3 * 2 and set(frame["status"]) == {"ok"}
    freq = frame[frame["method"] == "frequency"]
    # the energy-equivalent linear damper is the same for the three dampers (STUDIES.md)
    for speed, group in freq.groupby("speed_m_s"):
        assert np.ptp(group["a_w_vertical_m_s2"].to_numpy()) < 1e-12
    row = frame[(frame["method"] == "time") & (frame["damper"] == "bilinear_0.2_2")
                & (frame["speed_m_s"] == 25.0)].iloc[0]
    single = ride.ride_measures(vehicle, road=ride.road_spec("B", vehicle=vehicle,
                                                             length_m=200.0, seed=1),
                                speed=25.0, damper="bilinear_0.2_2")
    for key in ("a_w_vertical_m_s2", "dlc_L", "travel_max_m", "roll_rms_deg"):
        assert row[key] == pytest.approx(single[key], rel=1e-9), key
    for key in HEADLINE:
        assert single[key] is not None, key


def test_api_validation(vehicle):
    spec = ride.road_spec("C", vehicle=vehicle, length_m=200.0, seed=1)
    with pytest.raises(ValueError, match="method"):
        ride.ride_analysis(vehicle, road=spec, speed=10.0, method="fast")
    with pytest.raises(ValueError, match="speed"):
        ride.ride_analysis(vehicle, road=spec, speed=-1.0)
    with pytest.raises(ValueError, match="road must be"):
        ride.ride_analysis(vehicle, road=42, speed=10.0)
    with pytest.raises(ValueError, match="unknown damper"):
        ride.ride_map(vehicle, speeds=[10.0], classes=["A"], dampers=["nope"], progress=False)


# ---------------------------------------------------------------------------------------------
# command line
# ---------------------------------------------------------------------------------------------

def test_cli_road_writes_csv_json_and_figure(tmp_path):
    out = tmp_path / "road"
    assert main(["road", "--class", "D", "--length", "300", "--coherence", "independent",
                 "--seed", "7", "--out", str(out)]) == 0
    table = roads.read_profile_csv(out / "road.csv")
    assert list(table.columns) == ["x_m", "z_L_m", "z_R_m"]
    assert table["x_m"].iloc[-1] == pytest.approx(300.0)
    info = json.loads((out / "road.json").read_text())
    assert info["iso_class"] == "D" and info["coherence"] == "independent"
    assert abs(info["correlation_LR"]) < 0.2
    assert (out / "road.svg").exists()
    assert_figure(out / "road.png", n_axes=3)


def test_cli_ride_single_run_and_profile(tmp_path):
    out = tmp_path / "ride"
    assert main(["ride", "--class", "C", "--speed", "20", "--length", "200", "--method", "both",
                 "--damper", "bilinear_0.2_2", "--travel-limit", "0.08", "--out", str(out)]) == 0
    data = json.loads((out / "ride.json").read_text())
    for key in HEADLINE:
        assert key in data, key
    assert data["settings"]["damper"] == "bilinear_0.2_2"
    assert set(data["measures"]) == {"time", "frequency"}
    assert data["measures"]["time"]["travel_limit_m"] == 0.08
    series = pd.read_csv(out / "timeseries.csv")
    assert {"t", "seat_z_ddot", "a_w_vertical", "travel_L"} <= set(series.columns)
    for name in ("ride_spectra", "ride_timeseries"):
        assert_figure(out / f"{name}.png", n_axes={"ride_spectra": 3, "ride_timeseries": 8}[name])
    # a measured profile (here the road of `rollplane road`) in the time domain
    assert main(["road", "--class", "C", "--length", "200", "--out", str(tmp_path / "r")]) == 0
    assert main(["ride", "--profile", str(tmp_path / "r" / "road.csv"), "--speed", "20",
                 "--out", str(tmp_path / "p")]) == 0
    profile = json.loads((tmp_path / "p" / "ride.json").read_text())
    assert profile["a_w_vertical_m_s2"] == pytest.approx(data["measures"]["time"][
        "a_w_vertical_m_s2"], rel=0.1)


def test_cli_ride_map(tmp_path, capsys):
    out = tmp_path / "map"
    assert main(["ride", "--speeds", "10:20:10", "--classes", "A:B", "--length", "150",
                 "--no-progress", "--out", str(out)]) == 0
    frame = pd.read_csv(out / "ride_map.csv")
    assert len(frame) == 2 * 2 * 3
    assert_figure(out / "ride_map_a_w_vertical_m_s2.png", n_axes=1)
    assert "weighted vertical acceleration" in capsys.readouterr().out


@pytest.mark.parametrize("argv, message", [
    (["ride", "--speed", "20"], "give the road"),
    (["ride", "--class", "Z"], "road_class"),
    (["ride", "--classes", "E:A"], "upward"),
    (["ride", "--profile", "missing.csv"], "missing.csv"),
    (["road", "--class", "C", "--length", "5"], "lead_in_m"),
])
def test_cli_errors_are_one_line(tmp_path, capsys, argv, message):
    assert main(argv + ["--out", str(tmp_path / "x")]) == 1
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()   # no output folder at all, not even a partial one


def test_cli_profile_error_prints_the_value_plainly(tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("x_m,z_L_m,z_R_m\n0,0,0\n1,nan,0\n2,0,0\n")
    assert main(["ride", "--profile", str(bad), "--speed", "20", "--out", str(tmp_path / "x")]) == 1
    err = capsys.readouterr().err
    assert "column 'z_L_m', data row 1 (file line 3): value nan is not a finite number" in err
    assert "np." not in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()
