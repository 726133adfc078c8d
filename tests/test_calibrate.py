"""Calibration and comparison against measured runs (docs/calibration.md).

The "measurements" are made by the independent multibody engine (Exudyn,
:func:`rollplane.multibody.simulate_multibody`) on a vehicle whose roll inertia and damper differ
from the vehicle file's, with white noise of a known level added (fixed seed). The calibration
starts from the vehicle file and must find the engine's values inside its own confidence
intervals; a parameter the data cannot determine must be reported as such.
"""
from __future__ import annotations

import dataclasses
import json
import tomllib

import numpy as np
import pandas as pd
import pytest

import rollplane
from rollplane.calibrate import (CORRELATION_LIMIT, CalibrationError, calibrate,
                                 channel_sigmas, fitted_vehicle_data, load_vehicle_data,
                                 parse_parameters, vehicle_toml)
from rollplane.cli import main
from rollplane.measured import MeasuredRunError, measured_run, read_measured

TRUTH = {"zeta_c": 0.2, "rho": 2.0, "sprung.roll_inertia": 300.0}   # the file: 0.3, 1, 247
PARAMS = "zeta_c=0.05:0.6,rho=1:6,sprung.roll_inertia=150:400"
NOISE_FRACTION = 0.02          # noise standard deviation / channel range
DURATION = 2.0                 # [s]
BUMP_INPUTS, BUMP_CHANNELS = ("z_0L", "z_0R"), ("z_s_ddot", "roll_deg", "dl_L", "dl_R")
LATERAL_INPUTS, LATERAL_CHANNELS = ("a_y",), ("roll_deg", "dl_L", "dl_R", "z_s")


@pytest.fixture(scope="module")
def truth_vehicle():
    v = rollplane.load_vehicle()
    return v.replace(sprung=dataclasses.replace(v.sprung,
                                                roll_inertia=TRUTH["sprung.roll_inertia"]))


@pytest.fixture(scope="module")
def engine_runs(truth_vehicle):
    """A right-wheel bump at 3 m/s and a 6 m/s^2 lateral step from the multibody engine."""
    from rollplane.multibody import simulate_multibody

    damper = dict(damper="bilinear", zeta_c=TRUTH["zeta_c"], rho=TRUTH["rho"])
    bump = simulate_multibody(truth_vehicle, input="bump", speed=3.0, duration=DURATION,
                              **damper).raise_for_status()
    lateral = simulate_multibody(truth_vehicle, input="lateral", duration=DURATION,
                                 **damper).raise_for_status()
    return bump, lateral


def _noisy(result, inputs, channels, name, rng, keep=None):
    """A measured run from an engine result with white noise; returns (run, true sigmas)."""
    idx = np.arange(result.time.size) if keep is None else keep
    sigmas = {c: NOISE_FRACTION * float(np.ptp(result[c])) for c in channels}
    noisy = {c: result[c][idx] + sigmas[c] * rng.standard_normal(idx.size) for c in channels}
    run = measured_run(result.time[idx], {k: result[k][idx] for k in inputs}, noisy, name=name)
    return run, sigmas


@pytest.fixture(scope="module")
def measured(engine_runs):
    """The two measured runs (the bump one sampled non-uniformly) and their true noise."""
    bump, lateral = engine_runs
    rng = np.random.default_rng(20261215)
    n = bump.time.size
    keep = np.sort(np.concatenate([[0, n - 1], rng.choice(np.arange(1, n - 1),
                                                          size=int(0.75 * n), replace=False)]))
    bump_run, bump_sigma = _noisy(bump, BUMP_INPUTS, BUMP_CHANNELS, "bump", rng, keep)
    lateral_run, lateral_sigma = _noisy(lateral, LATERAL_INPUTS, LATERAL_CHANNELS, "lateral",
                                        rng)
    return (bump_run, lateral_run), {"bump": bump_sigma, "lateral": lateral_sigma}


@pytest.fixture(scope="module")
def fit(measured):
    return calibrate(measured[0], PARAMS)


@pytest.fixture(scope="module")
def measured_files(measured, tmp_path_factory):
    folder = tmp_path_factory.mktemp("measured")
    paths = []
    for run in measured[0]:
        path = folder / f"{run.name}.csv"
        run.to_pandas().to_csv(path, index=False, float_format="%.12g")
        paths.append(path)
    return paths


# --- identification ---------------------------------------------------------------------------

def test_calibration_recovers_the_engine_parameters_within_the_intervals(fit):
    assert fit.converged
    assert fit.cost < 0.05 * fit.start_cost
    for name, truth in TRUTH.items():
        p = fit[name]
        assert p.ci_low < truth < p.ci_high, (name, p.value, p.ci_low, p.ci_high)
        assert p.identifiable and not p.at_bound, (name, p.note)
        half = 0.5 * (p.ci_high - p.ci_low)
        assert 0 < half < 0.05 * truth   # informative, not trivially wide
        assert abs(p.start - truth) > 10 * half   # the fit had to move
    corr = fit.correlation
    assert np.allclose(corr, corr.T) and np.allclose(np.diag(corr), 1.0)
    assert np.all(np.abs(corr[~np.eye(len(TRUTH), dtype=bool)]) < CORRELATION_LIMIT)


def test_residuals_at_the_solution_are_the_added_noise(fit, measured):
    # at the solution only the added white noise remains (the engine's own difference from the
    # model is about 1e-6 of each range): per channel, its RMS is the noise's sigma, and the
    # residual variance s^2 is the weighted noise variance
    residuals = fit.residuals_frame()
    expected = 0.0
    for (run, channel), rows in residuals.groupby(["run", "channel"]):
        true_sigma = measured[1][run][channel]
        assert rows["residual"].std() == pytest.approx(true_sigma, rel=0.1), (run, channel)
        expected += len(rows) * (true_sigma / fit.sigmas[(run, channel)]) ** 2
    assert fit.residual_std ** 2 == pytest.approx(expected / fit.dof, rel=0.05)


def test_noise_weighting_estimates_the_added_noise(measured):
    runs, truth = measured
    sigmas, excluded = channel_sigmas(runs, weighting="noise")
    assert not excluded and len(sigmas) == len(BUMP_CHANNELS) + len(LATERAL_CHANNELS)
    for (run, channel), sigma in sigmas.items():
        assert sigma == pytest.approx(truth[run][channel], rel=0.15), (run, channel)
    given, _ = channel_sigmas(runs, weighting="noise", noise={"roll_deg": 0.5})
    assert given[("bump", "roll_deg")] == given[("lateral", "roll_deg")] == 0.5


def test_a_parameter_the_data_cannot_separate_is_reported_not_silently_fitted(measured):
    # the spindle's roll inertia (1.86 kg m^2) adds to the chassis roll inertia through the
    # linkage: these runs cannot tell the two apart
    result = calibrate(measured[0], PARAMS + ",corners.right.unsprung_roll_inertia=0.5:10")
    spindle, chassis = result["corners.right.unsprung_roll_inertia"], result["sprung.roll_inertia"]
    names = list(result.names)
    r = result.correlation[names.index(spindle.name), names.index(chassis.name)]
    assert abs(r) > CORRELATION_LIMIT
    assert not spindle.identifiable and not chassis.identifiable and not result.identifiable
    assert "cannot separate" in spindle.note and "sprung.roll_inertia" in spindle.note
    assert (spindle.ci_high - spindle.ci_low) / spindle.value > 0.5   # wide interval
    assert spindle.ci_low < 1.86 < spindle.ci_high
    for name in ("zeta_c", "rho"):   # the damper is still determined
        assert result[name].identifiable
        assert result[name].ci_low < TRUTH[name] < result[name].ci_high


def test_compression_and_rebound_damping_cannot_be_separated_from_roll_alone(
        engine_runs, truth_vehicle, tmp_path):
    # a lateral step measured by the roll angle only sees the sum of the two struts' damping,
    # C_c (1 + rho): zeta_c and rho are strongly (negatively) correlated
    data, _ = load_vehicle_data()
    data["sprung"]["roll_inertia"] = TRUTH["sprung.roll_inertia"]
    path = tmp_path / "truth_inertia.toml"
    path.write_text(vehicle_toml(data))
    run, _ = _noisy(engine_runs[1], LATERAL_INPUTS, ("roll_deg",), "roll_only",
                    np.random.default_rng(7))
    result = calibrate(run, "zeta_c=0.05:0.6,rho=1:6", path)
    assert result.correlation[0, 1] < -CORRELATION_LIMIT
    assert not result["zeta_c"].identifiable and not result["rho"].identifiable
    assert "cannot separate" in result["rho"].note


def test_no_information_gives_no_interval():
    # a road input under both wheels and no lateral load: no roll, so the roll inertia does not
    # enter the measured heave at all (a zero column of the Jacobian)
    truth = rollplane.simulate(input="bump", wheel="both", duration=1.0, rtol=1e-10)
    rng = np.random.default_rng(3)
    run = measured_run(truth.time, {"z_0L": truth["z_0L"], "z_0R": truth["z_0R"]},
                       {"z_s": truth["z_s"] + 1e-4 * rng.standard_normal(truth.time.size)},
                       name="heave")
    result = calibrate(run, "sprung.roll_inertia=150:400,corners.right.spring_rate=2e4:6e4")
    inertia = result["sprung.roll_inertia"]
    assert not inertia.identifiable and "no information" in inertia.note
    # no interval at all, or one wider than the bounds (what is left is integrator round-off)
    assert inertia.ci_low is None or inertia.ci_high - inertia.ci_low > 250.0
    spring = result["corners.right.spring_rate"]
    assert spring.identifiable and spring.ci_low < 38404 < spring.ci_high


# --- CLI outputs ------------------------------------------------------------------------------

def test_cli_calibrate_writes_the_fitted_vehicle_and_the_intervals(measured_files, tmp_path,
                                                                  capsys):
    out = tmp_path / "cal"
    args = ["calibrate", *sum((["--measured", str(p)] for p in measured_files), []),
            "--params", PARAMS, "--out", str(out)]
    assert main(args) == 0
    assert "sprung.roll_inertia" in capsys.readouterr().out
    data = json.loads((out / "calibration.json").read_text())
    for key in ("parameters", "correlation", "cost"):
        assert key in data
    for name, truth in TRUTH.items():
        entry = data["parameters"][name]
        assert set(entry) >= {"value", "start", "ci_low", "ci_high"}
        assert entry["ci_low"] < truth < entry["ci_high"]
    assert data["correlation"]["names"] == list(TRUTH)
    fitted = rollplane.load_vehicle(out / "vehicle_fitted.toml")
    assert fitted.sprung.roll_inertia == data["parameters"]["sprung.roll_inertia"]["value"]
    damper = fitted.corner_damper("left")
    assert damper.kind == "bilinear" and fitted.corner_damper("right") is damper
    assert damper.parameters["zeta_c"] == data["parameters"]["zeta_c"]["value"]
    assert damper.parameters["rho"] == data["parameters"]["rho"]["value"]
    residuals = pd.read_csv(out / "residuals.csv")
    assert set(residuals["channel"]) == set(BUMP_CHANNELS) | set(LATERAL_CHANNELS)
    assert {"measured", "model_start", "model_fitted", "residual"} <= set(residuals.columns)
    for name in ("parameters.csv", "correlation.csv", "metrics.csv", "overlay_bump.png",
                 "overlay_lateral.svg", "correlation.png"):
        assert (out / name).stat().st_size > 0, name
    html = (out / "report.html").read_text()
    assert "Fitted parameters" in html and "data:image/png;base64" in html


def test_cli_compare_measures_the_error_of_the_true_vehicle(measured, measured_files,
                                                             truth_vehicle, tmp_path, capsys):
    # the engine's vehicle against its own noisy measurement: the RMS error is the added noise
    data = fitted_vehicle_data(load_vehicle_data()[0], TRUTH)
    vehicle_file = tmp_path / "truth.toml"
    vehicle_file.write_text(vehicle_toml(data))
    out = tmp_path / "cmp"
    assert main(["compare", "--measured", str(measured_files[0]), "--measured",
                 str(measured_files[1]), "--vehicle", str(vehicle_file), "--out", str(out)]) == 0
    capsys.readouterr()
    metrics = pd.read_csv(out / "metrics.csv")
    assert len(metrics) == len(BUMP_CHANNELS) + len(LATERAL_CHANNELS)
    for row in metrics.itertuples():
        assert row.rms_error == pytest.approx(measured[1][row.run][row.channel], rel=0.1)
        assert row.correlation > 0.99
        assert abs(row.peak_error) > row.rms_error
    assert json.loads((out / "metrics.json").read_text())["metrics"][0]["channel"] == "z_s_ddot"
    assert (out / "overlay_bump.png").exists() and (out / "report.html").exists()


# --- parameters and measured files --------------------------------------------------------------

def test_parameter_paths_start_from_the_vehicle_file():
    data, _ = load_vehicle_data()
    vehicle = rollplane.load_vehicle()
    params, fixed = parse_parameters(
        "zeta_c=0.05:0.6,sprung.cg.z=0.4:0.6,corners.right.tire.vertical_damping=0:2000:500,"
        "rho=1.5", data, vehicle)
    by_name = {p.name: p for p in params}
    assert by_name["zeta_c"].start == pytest.approx(3593.4 / 11978)   # the linear damper
    assert by_name["sprung.cg.z"].start == 0.52 and by_name["sprung.cg.z"].unit == "m"
    assert by_name["corners.right.tire.vertical_damping"].start == 500.0
    assert fixed == {"rho": 1.5}
    changed = fitted_vehicle_data(data, {"sprung.cg.z": 0.45, "zeta_c": 0.25, "rho": 1.5})
    v = rollplane.vehicle.vehicle_from_dict(changed)
    assert v.sprung.cg == (0.0, 0.45)
    assert v.corner_damper("right").parameters == pytest.approx(
        {"zeta_c": 0.25, "rho": 1.5, "C_c": 0.25 * 11978, "C_r": 1.5 * 0.25 * 11978})


def test_a_complete_simulate_timeseries_is_a_measured_run(tmp_path):
    # the layout of the measured file is that of `rollplane simulate`: its whole output file
    # (every column) can be used; constant channels (the contact flags) are left out, reported
    out = tmp_path / "sim"
    assert main(["simulate", "--input", "bump", "--duration", "1.5", "--rtol", "1e-10",
                 "--out", str(out)]) == 0
    run = read_measured(out / "timeseries.csv")
    assert set(run.inputs) == {"z_0L", "z_0R", "a_y"} and "z_s_ddot" in run.channels
    result = calibrate(run, "dampers.linear.coefficient=1000:8000:2000")
    p = result["dampers.linear.coefficient"]
    assert p.value == pytest.approx(3593.4, rel=1e-5) and p.ci_low < 3593.4 < p.ci_high
    assert set(result.excluded) == {("timeseries", "contact_L"), ("timeseries", "contact_R")}
    assert "contact_L" not in set(result.residuals_frame()["channel"])


def test_measured_road_over_time_drives_the_model_like_the_pulse():
    # the road columns of a measured run become a table over time (x = V t at 1 m/s)
    direct = rollplane.simulate(input="bump", duration=1.0, rtol=1e-10)
    run = measured_run(direct.time, {"z_0R": direct["z_0R"]}, {"dl_R": direct["dl_R"]})
    replay = rollplane.simulate(rtol=1e-10, output_rate=1000.0, **run.simulate_options())
    assert np.max(np.abs(replay["z_0R"][:direct.time.size] - direct["z_0R"])) < 1e-12
    assert np.max(np.abs(replay["dl_R"][:direct.time.size] - direct["dl_R"])) < \
        1e-3 * np.ptp(direct["dl_R"])


def _write_csv(path, header, rows):
    path.write_text(",".join(header) + "\n" + "".join(",".join(map(str, r)) + "\n" for r in rows))
    return path


def _good_rows(n=20):
    return [[0.001 * i, 0.0, 0.01 * np.sin(i), 0.1 * i] for i in range(n)]


GOOD_HEADER = ["t", "z_0L", "z_0R", "roll_deg"]


@pytest.mark.parametrize("header, mutate, text", [
    (["time", "z_0L", "z_0R", "roll_deg"], None, "no time column 't'"),
    (GOOD_HEADER, lambda rows: rows[5].__setitem__(0, 0.003), "column 't', row 6 (line 7)"),
    (GOOD_HEADER, lambda rows: rows[8].__setitem__(3, "nan"),
     "column 'roll_deg', row 9 (line 10) is NaN"),
    (GOOD_HEADER, lambda rows: rows[2].__setitem__(2, ""), "column 'z_0R', row 3 (line 4) is empty"),
    (GOOD_HEADER, lambda rows: rows[4].__setitem__(3, "1.2.3"), "column 'roll_deg', row 5"),
    (["t", "z_0L", "z_0R", "rol_deg"], None, "column 'rol_deg' is not an output of the model"),
    (["t", "roll_deg", "z_s", "dl_R"], None, "no input column"),
    (["t", "z_0L", "z_0R", "t"], None, "column 't' appears twice"),
])
def test_bad_measured_file_is_one_line_error_nothing_written(tmp_path, capsys, header, mutate,
                                                              text):
    rows = _good_rows()
    if mutate is not None:
        mutate(rows)
    path = _write_csv(tmp_path / "run.csv", header, rows)
    with pytest.raises(MeasuredRunError, match=text.replace("(", r"\(").replace(")", r"\)")):
        read_measured(path)
    for command in (["calibrate", "--params", "zeta_c=0.05:0.6"], ["compare"]):
        out = tmp_path / "out"
        assert main([*command, "--measured", str(path), "--out", str(out)]) == 1
        err = capsys.readouterr().err
        assert text in err and err.count("\n") == 1 and str(path) in err
        assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["run.csv"]


@pytest.mark.parametrize("params, text", [
    ("sprung.roll_inertias=100:400", "'roll_inertias' under sprung"),
    ("sprung.cg=0.3:0.6", "sprung.cg.y or sprung.cg.z"),
    ("stiffness=1:2", "parameter 'stiffness' does not exist"),
    ("sprung.roll_inertia=300:400", "start value 247 (from the vehicle) lies outside the bounds"),
    ("sprung.roll_inertia=100:200:250", "parameter 'sprung.roll_inertia': start 250.0 lies "
                                        "outside the bounds"),
    ("sprung.roll_inertia=400:100", "lower < upper"),
    ("rho=1:6,dampers.linear.coefficient=1000:5000", "dampers.linear.coefficient"),
    ("sprung.cg.z=-0.2:0.6", "the vehicle is invalid at the lower bound"),
    ("compression_low=100:2000", "synthesis variable"),
])
def test_bad_parameter_is_one_line_error_nothing_written(tmp_path, capsys, params, text):
    path = _write_csv(tmp_path / "run.csv", GOOD_HEADER, _good_rows())
    out = tmp_path / "out"
    assert main(["calibrate", "--measured", str(path), "--params", params, "--out",
                 str(out)]) == 1
    err = capsys.readouterr().err
    assert text in err and err.count("\n") == 1
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["run.csv"]
    with pytest.raises(CalibrationError):
        calibrate(path, params)


def test_unknown_noise_channel_and_foreign_output_folder_are_refused(tmp_path, capsys):
    path = _write_csv(tmp_path / "run.csv", GOOD_HEADER, _good_rows())
    out = tmp_path / "out"
    assert main(["calibrate", "--measured", str(path), "--params", "zeta_c=0.05:0.6",
                 "--noise", "z_s=0.1", "--out", str(out)]) == 1
    assert "--noise: 'z_s' is not a measured channel" in capsys.readouterr().err
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep")
    assert main(["compare", "--measured", str(path), "--out", str(foreign)]) == 1
    assert "not written by rollplane compare" in capsys.readouterr().err
    assert sorted(p.name for p in foreign.iterdir()) == ["notes.txt"]


def test_fitted_vehicle_toml_reads_back_as_the_same_data():
    data, _ = load_vehicle_data()
    data = fitted_vehicle_data(data, {"zeta_c": 0.123456789012345, "rho": 2.5,
                                      "sprung.cg.z": 0.5012345678901234})
    text = vehicle_toml(data, "a header")
    assert text.startswith("# a header\n") and "cg = [0.0, 0.5012345678901234]" in text
    assert tomllib.loads(text) == data
