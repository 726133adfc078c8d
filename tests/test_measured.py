"""Measured data where it lives: MDF4, CSV with unit headers and Parquet, channel maps, units,
and the calibration of the full vehicle on a four-post rig (docs/calibration.md).

The "measurement" is a full-vehicle rig run of known parameters with white noise added, written
by asammdf as a logger would: its own channel names, non-SI units (mm, g, kN, rad), the posts and
the body channels in two channel groups at different rates, and a channel nobody asked for.
"""
from __future__ import annotations

import json
import math
import tomllib

import numpy as np
import pandas as pd
import pytest

import rollplane
from rollplane.calibrate import calibrate, fitted_vehicle_data, load_vehicle_data
from rollplane.cli import main
from rollplane.inputs import WheelProfiles
from rollplane.measured import MeasuredRunError, compare, measured_run, read_measured, to_si
from rollplane.vehicle import any_vehicle_from_dict

G0 = 9.80665                  # standard gravity [m/s^2]
DURATION = 3.5                # [s]
POST_RATE, BODY_RATE = 1000.0, 200.0   # [Hz]: the two channel groups of the logger
NOISE_FRACTION = 0.02         # noise standard deviation / channel range
TRUTH = {"front.zeta_c": 0.22, "axles.rear.dampers.linear.coefficient": 3000.0,
         "sprung.pitch_inertia": 3000.0}    # the file: 0.3 (3840 N s/m), 3840 N s/m, 2700
PARAMS = ("front.zeta_c=0.1:0.6,axles.rear.dampers.linear.coefficient=1000:8000,"
          "sprung.pitch_inertia=1500:4500")
MAP = """
[run]
kind = "rig"

[inputs]
z_0FL = "Post_FL_Disp"
z_0FR = "Post_FR_Disp"
z_0RL = "Post_RL_Disp"
z_0RR = "Post_RR_Disp"

[outputs]
pitch_deg = "Body_Pitch"                       # the file says rad
z_s_ddot = {channel = "AccZ_CG", unit = "g"}  # the file's unit is missing
F_tRR = "WFT_RR_Fz"
"""
POSTS = {"z_0FL": "Post_FL_Disp", "z_0FR": "Post_FR_Disp", "z_0RL": "Post_RL_Disp",
         "z_0RR": "Post_RR_Disp"}


def _pulse(t, t0, amplitude, rate=15.0):
    """A rounded pulse of Eq. 19's shape from ``t0`` [s] (a post's stroke [m])."""
    tau = np.clip(t - t0, 0.0, None) * rate
    return amplitude * math.e ** 2 / 4 * tau ** 2 * np.exp(-tau)


def _posts(t):
    """Post strokes [m]: heave, pitch and roll content (each post its own record)."""
    return {"z_0FL": _pulse(t, 0.2, 0.02) + _pulse(t, 1.6, -0.01),
            "z_0FR": _pulse(t, 0.2, 0.02) + _pulse(t, 2.2, 0.012),
            "z_0RL": _pulse(t, 0.9, 0.015),
            "z_0RR": _pulse(t, 0.9, 0.015) + _pulse(t, 2.6, -0.01)}


@pytest.fixture(scope="module")
def truth_run():
    """The rig run of the vehicle with the TRUTH values (1 kHz model output)."""
    data, _ = load_vehicle_data(model="full")
    vehicle = any_vehicle_from_dict(fitted_vehicle_data(data, {
        **TRUTH, "front.rho": 1.0}), "truth")
    t = np.arange(int(round(DURATION * POST_RATE)) + 1) / POST_RATE
    posts = _posts(t)
    # the rig's table at the rate the fit reads it (the posts resampled onto the body channels'
    # times): the "measurement" and the model see the same input
    tb = np.arange(int(round(DURATION * BODY_RATE)) + 1) / BODY_RATE
    table = WheelProfiles(tb, *_posts(tb).values())
    result = rollplane.simulate(vehicle, input="road", road=table, duration=DURATION + 0.01,
                                rtol=1e-10)
    assert result.ok
    return t, posts, result


@pytest.fixture(scope="module")
def logger_data(truth_run):
    """The logger's channels: ``{name: (time, values in the file's unit, unit)}``."""
    t, posts, result = truth_run
    # a fixed noise realization: each parameter lies in its 95 % interval with probability
    # 0.95, so a seed is a draw that may miss (the noise-free data give the truth exactly)
    rng = np.random.default_rng(2)
    tb = np.arange(int(round(DURATION * BODY_RATE)) + 1) / BODY_RATE
    body = {"pitch_deg": np.interp(tb, result.time, result["pitch_deg"]),
            "z_s_ddot": np.interp(tb, result.time, result["z_s_ddot"]),
            "F_tRR": np.interp(tb, result.time, result["F_tRR"])}
    noisy = {k: v + NOISE_FRACTION * np.ptp(v) * rng.standard_normal(v.size)
             for k, v in body.items()}
    channels = {name: (t, 1e3 * posts[signal], "mm") for signal, name in POSTS.items()}
    channels["Body_Pitch"] = (tb, np.radians(noisy["pitch_deg"]), "rad")
    channels["AccZ_CG"] = (tb, noisy["z_s_ddot"] / G0, "")
    channels["WFT_RR_Fz"] = (tb, noisy["F_tRR"] / 1e3, "kN")
    channels["Oil_Temp"] = (tb, 80.0 + 0.1 * rng.standard_normal(tb.size), "degC")
    return channels


def _write_mdf(path, channels):
    from asammdf import MDF, Signal

    mdf = MDF(version="4.10")
    posts = [Signal(v, t, name=n, unit=u) for n, (t, v, u) in channels.items()
             if n.startswith("Post")]
    body = [Signal(v, t, name=n, unit=u) for n, (t, v, u) in channels.items()
            if not n.startswith("Post")]
    mdf.append(posts, comment="posts")
    mdf.append(body, comment="body")
    mdf.save(path, overwrite=True)
    mdf.close()
    return path


def _table(channels):
    """The same data as one table at the body rate: columns ``name [unit]``."""
    tb = channels["Body_Pitch"][0]
    columns = {"Time [s]": tb}
    for name, (t, v, unit) in channels.items():
        columns[f"{name} [{unit}]" if unit else name] = np.interp(tb, t, v)
    return pd.DataFrame(columns)


@pytest.fixture(scope="module")
def files(logger_data, tmp_path_factory):
    folder = tmp_path_factory.mktemp("logger")
    (folder / "map.toml").write_text(MAP)
    (folder / "map_table.toml").write_text(MAP.replace('kind = "rig"',
                                                       'kind = "rig"\ntime = "Time"'))
    mdf = _write_mdf(folder / "rig.mf4", logger_data)
    frame = _table(logger_data)
    frame.to_csv(folder / "rig.csv", index=False, float_format="%.17g")
    frame.to_parquet(folder / "rig.parquet", index=False)
    return {"folder": folder, "mdf": mdf, "csv": folder / "rig.csv",
            "parquet": folder / "rig.parquet", "map": folder / "map.toml",
            "map_table": folder / "map_table.toml"}


@pytest.fixture(scope="module")
def mdf_fit(files):
    run = read_measured(files["mdf"], channels=files["map"], model="full", rate=BODY_RATE)
    return run, calibrate(run, PARAMS)


# --- reading -------------------------------------------------------------------------------

def test_mdf_channels_are_mapped_converted_and_resampled(files, logger_data, truth_run):
    run = read_measured(files["mdf"], channels=files["map"], model="full", rate=BODY_RATE)
    t, posts, result = truth_run
    assert run.model == "full" and run.kind == "rig"
    assert run.info["ignored_channels"] == ["Oil_Temp"]
    assert run.info["resampled_Hz"] == BODY_RATE
    assert np.allclose(np.diff(run.time), 1.0 / BODY_RATE)
    # mm -> m on the posts, at the body channels' times
    assert np.allclose(run.inputs["z_0FR"], np.interp(run.time, t, posts["z_0FR"]), atol=1e-15)
    # rad -> deg, g -> m/s^2 (the map's unit where the file has none), kN -> N
    raw = {n: v for n, (_, v, _) in logger_data.items()}
    assert np.allclose(run.channels["pitch_deg"], raw["Body_Pitch"] * 180.0 / math.pi)
    assert np.allclose(run.channels["z_s_ddot"], raw["AccZ_CG"] * G0)
    assert np.allclose(run.channels["F_tRR"], raw["WFT_RR_Fz"] * 1e3)
    # the wheel load carries the static load of the rear-right corner (hand lever rule)
    vehicle = rollplane.load_vehicle(model="full")
    m_u = vehicle.rear.right.unsprung_mass
    static = (vehicle.sprung.mass * vehicle.gravity * vehicle.sprung.a / vehicle.wheelbase / 2
              + m_u * vehicle.gravity)
    assert abs(np.median(run.channels["F_tRR"][:20]) - static) < 0.05 * np.ptp(
        run.channels["F_tRR"]) + 0.01 * static


def test_units_by_pint_and_g_as_standard_gravity():
    assert to_si(np.array([1.0]), "g", "m/s^2", "x")[0] == pytest.approx(G0)
    assert to_si(np.array([250.0]), "mm", "m", "x")[0] == pytest.approx(0.25)
    assert to_si(np.array([2.0]), "kN", "N", "x")[0] == pytest.approx(2000.0)
    assert to_si(np.array([math.pi]), "rad", "deg", "x")[0] == pytest.approx(180.0)
    assert to_si(np.array([36.0]), "km/h", "m/s", "x")[0] == pytest.approx(10.0)


# --- calibration of the full vehicle on the rig ---------------------------------------------

def test_calibration_recovers_the_parameters_within_their_intervals(mdf_fit):
    run, fit = mdf_fit
    assert fit.converged, fit.message
    for name, truth in TRUTH.items():
        p = fit[name]
        assert p.identifiable, (name, p.note)
        assert p.ci_low <= truth <= p.ci_high, (name, p.value, p.ci_low, p.ci_high)
        assert abs(p.value - truth) < 0.05 * truth
    # the residuals are the added noise: s ~ NOISE_FRACTION / RANGE_FRACTION with range weights
    assert 1.6 < fit.residual_std < 2.4
    # the fitted file: the front gets the calibrated damper, the rear (same_as front) its own
    # linear coefficient, the front's linear damper keeps its value
    axles = fit.vehicle_data["axles"]
    assert axles["front"]["damper"] == "calibrated"
    assert axles["rear"]["dampers"]["linear"]["coefficient"] == pytest.approx(
        fit["axles.rear.dampers.linear.coefficient"].value)
    assert axles["front"]["dampers"]["linear"]["coefficient"] == "3840 N s/m"


def test_csv_with_unit_headers_and_parquet_give_the_same_fit(files, mdf_fit):
    _, reference = mdf_fit
    for key in ("csv", "parquet"):
        run = read_measured(files[key], channels=files["map_table"], model="full")
        assert run.info["ignored_channels"] == ["Oil_Temp"]
        fit = calibrate(run, PARAMS)
        for p in reference.parameters:
            assert fit[p.name].value == pytest.approx(p.value, rel=1e-6), (key, p.name)
            assert fit[p.name].std == pytest.approx(p.std, rel=1e-4), (key, p.name)


def test_cli_calibrate_full_vehicle_from_mdf(files, tmp_path, capsys):
    out = tmp_path / "cal"
    assert main(["calibrate", "--model", "full", "--measured", str(files["mdf"]),
                 "--channels", str(files["map"]), "--params",
                 "front.zeta_c=0.1:0.6,rear.zeta_c=0.1:0.6", "--max-nfev", "30",
                 "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "front.zeta_c" in text and "rear.zeta_c" in text
    fitted = tomllib.loads((out / "vehicle_fitted.toml").read_text())
    assert fitted["axles"]["rear"]["damper"] == "calibrated"
    assert rollplane.load_vehicle(out / "vehicle_fitted.toml").model == "full"


# --- other run kinds and signals -----------------------------------------------------------

def test_road_run_rear_wheels_follow_by_the_wheelbase_delay():
    vehicle = rollplane.load_vehicle(model="full")
    speed = 10.0
    t = np.arange(0, 1.5, 0.001)
    z = _pulse(t, 0.05, 0.02, rate=25.0)
    run = measured_run(t, {"z_0FL": z, "z_0FR": 0.5 * z}, {"pitch_deg": np.zeros_like(t)},
                       model="full", kind="road", speed=speed)
    result = rollplane.simulate(vehicle, rtol=1e-9, **run.simulate_options())
    delay = vehicle.wheelbase / speed
    later = t + delay < 1.4
    assert np.allclose(np.interp(t[later] + delay, result.time, result["z_0RL"]), z[later],
                       atol=2e-6 * 0.02)
    assert np.allclose(np.interp(t, result.time, result["z_0FR"]), 0.5 * z, atol=1e-9)


def test_accelerometer_at_the_cg_is_the_cg_acceleration(truth_run):
    t, posts, result = truth_run
    vehicle = rollplane.load_vehicle(model="full")
    gy, gz = vehicle.sprung.cg
    cg = np.interp(t, result.time, result["z_G_ddot"])
    run = measured_run(t, posts, {"a_z@cg": cg}, model="full", points={"a_z@cg": (0.0, gy, gz)})
    truth = rollplane.simulate(vehicle, rtol=1e-10, **run.simulate_options())
    comparison = compare(run, vehicle, rtol=1e-10)
    expected = np.interp(t, truth.time, truth["z_G_ddot"])
    assert np.allclose(comparison.predictions()[0]["a_z@cg"], expected, atol=1e-6 * np.ptp(cg))


def test_output_delay_is_estimated_and_fitted(truth_run):
    t, posts, result = truth_run
    lag = 0.025
    vehicle = rollplane.load_vehicle(model="full")
    base = rollplane.simulate(vehicle, input="road", road=WheelProfiles(t, *posts.values()),
                              duration=DURATION + 0.01, rtol=1e-10)
    late = {c: np.interp(t - lag, base.time, base[c]) for c in ("pitch_deg", "roll_deg")}
    run = measured_run(t, posts, late, model="full")
    comparison = compare(run, vehicle)
    assert comparison.settings["estimated_delays_s"][run.name] == pytest.approx(lag, abs=1e-3)
    fit = calibrate(run, "sprung.pitch_inertia=2000:3500", fit_delay=True)
    assert fit["delay"].value == pytest.approx(lag, abs=1e-4)
    assert fit["sprung.pitch_inertia"].value == pytest.approx(2700.0, rel=1e-3)


def test_filter_applies_to_measurement_and_prediction_alike(truth_run, tmp_path):
    t, posts, result = truth_run
    # a 30 Hz vibration on the pitch: a 4th-order 5 Hz Butterworth forward and backward passes
    # |H(30 Hz)|^2 = 1 / (1 + 6^8) of it, about 6e-7 (hand formula of the Butterworth gain)
    vibration = 0.05 * np.sin(2 * np.pi * 30.0 * t)
    frame = pd.DataFrame({"t": t, **posts,
                          "pitch_deg": np.interp(t, result.time, result["pitch_deg"])
                          + vibration})
    path = tmp_path / "run.csv"
    frame.to_csv(path, index=False, float_format="%.17g")
    run = read_measured(path, model="full", filters={"pitch_deg": 5.0})
    assert run.info["filters_Hz"] == {"pitch_deg": 5.0}
    data, _ = load_vehicle_data(model="full")
    truth = any_vehicle_from_dict(fitted_vehicle_data(data, {**TRUTH, "front.rho": 1.0}), "t")
    comparison = compare(run, truth, rtol=1e-10)
    # the vibration is gone (unfiltered it is an RMS error of 0.05 / sqrt(2) over a range of
    # 0.9 deg, 4e-2; what remains is the model's input table at 200 Hz against the 1 kHz posts
    # here, and the filter's end transients) and the filter delays nothing
    assert comparison.metrics[0]["nrms_error"] < 2e-3
    assert abs(comparison.metrics[0]["lag_s"]) < 1e-4


# --- bad input: one line naming the channel, unit or row; exit 1; nothing written ---------------

def _cli_fails(tmp_path, capsys, measured, channel_map, text, model="full"):
    out = tmp_path / "out"
    argv = ["--model", model, "--measured", str(measured)]
    if channel_map is not None:
        argv += ["--channels", str(channel_map)]
    for command in (["calibrate", "--params", "front.zeta_c=0.1:0.6"], ["compare"]):
        assert main([*command, *argv, "--out", str(out)]) == 1
        err = capsys.readouterr().err
        assert text in err and err.count("\n") == 1, err
        assert not out.exists()


@pytest.mark.parametrize("change, text", [
    (('"WFT_RR_Fz"', '"WFT_RR_Fzz"'), "has no channel 'WFT_RR_Fzz' (mapped to F_tRR)"),
    (('F_tRR = "WFT_RR_Fz"', 'pitch_deg = "Oil_Temp"'), None),
    (('F_tRR = "WFT_RR_Fz"', 'roll_deg = {channel = "Oil_Temp"}'),
     "channel 'Oil_Temp' (mapped to roll_deg): unit 'degC' is of the wrong kind"),
    (('unit = "g"', 'unit = "furlongz"'), "unit 'furlongz' is not a unit pint knows"),
    (('F_tRR = "WFT_RR_Fz"', 'F_tRRR = "WFT_RR_Fz"'),
     "[outputs] key 'F_tRRR' is not a model output signal of the full model"),
    (('z_0RR = "Post_RR_Disp"', 'z_0R = "Post_RR_Disp"'),
     "[inputs] key 'z_0R' is not a model input signal of the full model"),
])
def test_bad_channel_map_is_one_line_error(files, tmp_path, capsys, change, text):
    if text is None:   # the same key twice is TOML's own error; map the temperature elsewhere
        change = ('F_tRR = "WFT_RR_Fz"', 'F_tRR = {channel = "Oil_Temp"}')
        text = "channel 'Oil_Temp' (mapped to F_tRR): unit 'degC' is of the wrong kind"
    path = tmp_path / "map.toml"
    path.write_text(MAP.replace(*change))
    _cli_fails(tmp_path, capsys, files["mdf"], path, text)


def test_temperature_mapped_to_pitch_is_refused(files, tmp_path, capsys):
    path = tmp_path / "map.toml"
    path.write_text(MAP.replace('pitch_deg = "Body_Pitch"', 'pitch_deg = "Oil_Temp"'))
    _cli_fails(tmp_path, capsys, files["mdf"], path,
               "channel 'Oil_Temp' (mapped to pitch_deg): unit 'degC' is of the wrong kind "
               "(temperature); it needs deg")


def test_time_that_does_not_increase_is_refused_naming_the_row(files, tmp_path, capsys):
    frame = pd.read_csv(files["csv"])
    frame.loc[7, "Time [s]"] = frame.loc[5, "Time [s]"]
    path = tmp_path / "rig.csv"
    frame.to_csv(path, index=False)
    _cli_fails(tmp_path, capsys, path, files["map_table"],
               "column 'Time', row 8 (line 9): time")


def test_truncated_and_foreign_mdf_files_are_refused(files, tmp_path, capsys):
    data = files["mdf"].read_bytes()
    truncated = tmp_path / "truncated.mf4"
    truncated.write_bytes(data[:len(data) // 3])
    with pytest.raises(MeasuredRunError, match="truncated"):
        read_measured(truncated, channels=files["map"], model="full")
    _cli_fails(tmp_path, capsys, truncated, files["map"], str(truncated))
    foreign = tmp_path / "foreign.mf4"
    foreign.write_text("Time,Post_FL_Disp\n0,0\n")
    _cli_fails(tmp_path, capsys, foreign, files["map"], "not an MDF file")


# --- start trim, robust loss, compare on the command line -------------------------------------

def _truth_vehicle_file(folder):
    from rollplane.calibrate import vehicle_toml

    data, _ = load_vehicle_data(model="full")
    path = folder / "truth.toml"
    path.write_text(vehicle_toml(fitted_vehicle_data(data, {**TRUTH, "front.rho": 1.0})))
    return path


def test_start_auto_trims_a_logger_preroll_to_rest(truth_run, tmp_path, capsys):
    """A logger starts 1 s early, on its own clock (t = 10 s), with the posts at a 5 mm offset:
    ``start = auto`` finds the rest before the posts move and takes the inputs from there."""
    t, posts, result = truth_run
    rest = np.arange(1000) / POST_RATE
    clock = 10.0 + np.concatenate([rest, 1.0 + t])
    columns = {"t": clock}
    for name, z in posts.items():
        columns[name] = 0.005 + np.concatenate([np.zeros(rest.size), z])
    for name in ("pitch_deg", "roll_deg"):
        values = np.interp(t, result.time, result[name])
        columns[name] = np.concatenate([np.full(rest.size, values[0]), values])
    path = tmp_path / "preroll.csv"
    pd.DataFrame(columns).to_csv(path, index=False, float_format="%.17g")
    run = read_measured(path, model="full", start="auto")
    first_move = 11.2   # the first pulse starts at 0.2 s of the run, 1 s after the logger
    assert first_move - 0.1 - 1e-9 <= run.info["start_s"] <= first_move + 0.05 - 0.1
    assert run.inputs["z_0FL"][0] == 0.0 and run.inputs["z_0RR"][0] == 0.0
    vehicle_file = _truth_vehicle_file(tmp_path)
    comparison = compare(run, rollplane.load_vehicle(vehicle_file), rtol=1e-10)
    assert max(row["nrms_error"] for row in comparison.metrics) < 2e-3
    # the command: the same trim, and without it the offset posts are a step at t = 0
    out = tmp_path / "cmp"
    assert main(["compare", "--vehicle", str(vehicle_file), "--measured", str(path),
                 "--start", "auto", "--out", str(out)]) == 0
    metrics = pd.read_csv(out / "metrics.csv")
    assert metrics["nrms_error"].max() < 2e-3
    assert main(["compare", "--vehicle", str(vehicle_file), "--measured", str(path),
                 "--out", str(out)]) == 0
    assert pd.read_csv(out / "metrics.csv")["nrms_error"].max() > 1e-2
    capsys.readouterr()


def test_soft_l1_loss_resists_spikes(truth_run, tmp_path):
    t, posts, result = truth_run
    rng = np.random.default_rng(7)
    pitch = np.interp(t, result.time, result["pitch_deg"])
    sigma = 0.002 * np.ptp(pitch)
    measured = pitch + sigma * rng.standard_normal(t.size)
    spikes = rng.choice(t.size, size=t.size // 50, replace=False)
    measured[spikes] += 0.3 * np.ptp(pitch) * rng.choice([-1.0, 1.0], size=spikes.size)
    run = measured_run(t, posts, {"pitch_deg": measured}, model="full")
    vehicle_file = _truth_vehicle_file(tmp_path)
    fits = {loss: calibrate(run, "sprung.pitch_inertia=1500:4500:2500", vehicle_file,
                            noise={"pitch_deg": sigma}, loss=loss)
            for loss in ("linear", "soft_l1")}
    errors = {k: abs(f["sprung.pitch_inertia"].value - 3000.0) for k, f in fits.items()}
    assert errors["soft_l1"] < 0.2 * errors["linear"]
    assert errors["soft_l1"] < 0.002 * 3000.0
    assert fits["soft_l1"].settings["loss"] == "soft_l1"


def test_cli_compare_of_a_road_run_needs_its_speed(tmp_path, capsys):
    vehicle = rollplane.load_vehicle(model="full")
    speed = 12.0
    t = np.arange(0, 1.2, 0.001)
    z = _pulse(t, 0.05, 0.02, rate=25.0)
    road = rollplane.inputs.RoadProfile(x=speed * t, z_left=z, z_right=0.5 * z)
    result = rollplane.simulate(vehicle, input="road", road=road, speed=speed, duration=1.2,
                                rtol=1e-10)
    frame = pd.DataFrame({"Zeit [ms]": 1e3 * t, "Road_L [mm]": 1e3 * z,
                          "Road_R [mm]": 500.0 * z,
                          "Pitch [rad]": np.radians(np.interp(t, result.time,
                                                              result["pitch_deg"])),
                          "Fz_RL [kN]": 1e-3 * np.interp(t, result.time, result["F_tRL"])})
    path = tmp_path / "road.csv"
    frame.to_csv(path, index=False, float_format="%.17g")
    cmap = tmp_path / "map.toml"
    cmap.write_text('[run]\nkind = "road"\ntime = "Zeit"\n[inputs]\nz_0FL = "Road_L"\n'
                    'z_0FR = "Road_R"\n[outputs]\npitch_deg = "Pitch"\nF_tRL = "Fz_RL"\n')
    out = tmp_path / "cmp"
    argv = ["compare", "--model", "full", "--measured", str(path), "--channels", str(cmap),
            "--out", str(out)]
    assert main(argv) == 1
    assert "a road run needs its forward speed" in capsys.readouterr().err
    assert not out.exists()
    assert main([*argv, "--speed", str(speed)]) == 0
    metrics = pd.read_csv(out / "metrics.csv")
    assert metrics["nrms_error"].max() < 1e-3
    summary = json.loads((out / "metrics.json").read_text())["settings"]["runs"][0]
    assert summary["kind"] == "road" and summary["speed_m_s"] == speed


def test_half_car_csv_with_unit_headers_is_converted(tmp_path):
    t = np.arange(40) * 0.002
    rows = {"t [ms]": 1e3 * t, "z_0R [mm]": 10.0 * np.sin(t), "roll_deg [rad]": 0.01 * t,
            "F_tR [kN]": 3.0 + t}
    path = tmp_path / "half.csv"
    pd.DataFrame(rows).to_csv(path, index=False, float_format="%.17g")
    run = read_measured(path)
    assert np.allclose(run.time, t)
    assert np.allclose(run.inputs["z_0R"], 0.01 * np.sin(t))
    assert np.allclose(run.channels["roll_deg"], np.degrees(0.01 * t))
    assert np.allclose(run.channels["F_tR"], 3000.0 + 1000.0 * t)
    assert run.info["channels_read"]["F_tR"] == {"channel": "F_tR", "unit": "kN"}


def test_mdf_master_that_does_not_increase_is_refused(logger_data, files, tmp_path, capsys):
    channels = dict(logger_data)
    t, values, unit = channels["WFT_RR_Fz"]
    for name in ("Body_Pitch", "AccZ_CG", "WFT_RR_Fz", "Oil_Temp"):
        tb, v, u = channels[name]
        tb = tb.copy()
        tb[11] = tb[9]          # the body group's master repeats an earlier time
        channels[name] = (tb, v, u)
    path = _write_mdf(tmp_path / "clock.mf4", channels)
    _cli_fails(tmp_path, capsys, path, files["map"],
               "master (time) of channel group 1, row 12: time 0.045 s does not increase")
