"""Steering runs of the handling model measured and calibrated (docs/calibration.md, steering).

The "measurement" is a steering run of the default full vehicle with known cornering
stiffnesses (front and rear differ from the file's), a step and a sine of the steering wheel at
a held speed, with white noise added to the measured yaw rate and lateral acceleration, written
to a CSV with a logger's names and non-SI units (km/h, g). ``calibrate`` must find the two
``C_alpha`` inside their 95 % intervals starting from the file's values.
"""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

import rollplane
from rollplane.calibrate import calibrate, fitted_vehicle_data, load_vehicle_data
from rollplane.cli import main
from rollplane.measured import MeasuredRunError, compare, read_measured
from rollplane.steering import SteerTable
from rollplane.vehicle import any_vehicle_from_dict

G0 = 9.80665                  # standard gravity [m/s^2]
DURATION = 4.0                # [s]
RATE = 100.0                  # [Hz] of the logger
SPEED = 20.0                  # [m/s] held
NOISE_FRACTION = 0.02         # noise standard deviation / channel range
# the file's linear tires: 34700 N/rad front, 46000 N/rad rear
TRUTH = {"front.tire_forces.C_alpha": 52000.0, "rear.tire_forces.C_alpha": 61000.0}
PARAMS = "front.tire_forces.C_alpha=25000:90000,rear.tire_forces.C_alpha=25000:90000"
MAP = """
[run]
kind = "steering"

[inputs]
delta_sw_deg = "SWA"
u = "Speed"

[outputs]
r_deg_s = "YawRate"
a_y = "AccY"
"""


def _steer_deg(t):
    """Steering-wheel angle [deg]: a 30 deg step at 0.5 s (0.1 s ramp), back at 1.8 s, then a
    40 deg sine at 0.8 Hz."""
    step = 30.0 * (np.clip((t - 0.5) / 0.1, 0, 1) - np.clip((t - 1.8) / 0.1, 0, 1))
    sine = np.where(t > 2.2, 40.0 * np.sin(2 * np.pi * 0.8 * (t - 2.2)), 0.0)
    return step + sine


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    data, _ = load_vehicle_data(model="full")
    vehicle = any_vehicle_from_dict(fitted_vehicle_data(data, TRUTH), "truth")
    t = np.arange(int(round(DURATION * RATE)) + 1) / RATE
    table = SteerTable(time=t, steer=_steer_deg(t), speed=SPEED,
                       speed_column=np.full(t.size, SPEED))
    result = rollplane.simulate(vehicle, input="steer-table", steering=table,
                                duration=DURATION + 0.01, rtol=1e-9)
    assert result.ok, result.message
    rng = np.random.default_rng(3)
    measured = {name: np.interp(t, result.time, result[name]) for name in ("r_deg_s", "a_y")}
    noisy = {k: v + NOISE_FRACTION * np.ptp(v) * rng.standard_normal(v.size)
             for k, v in measured.items()}
    folder = tmp_path_factory.mktemp("steering")
    frame = pd.DataFrame({"t [s]": t, "SWA [deg]": _steer_deg(t),
                          "Speed [km/h]": np.interp(t, result.time, result["u"]) * 3.6,
                          "YawRate [deg/s]": noisy["r_deg_s"], "AccY [g]": noisy["a_y"] / G0})
    frame.to_csv(folder / "steer.csv", index=False, float_format="%.17g")
    (folder / "map.toml").write_text(MAP)
    return {"csv": folder / "steer.csv", "map": folder / "map.toml", "folder": folder,
            "result": result}


def test_steering_run_reads_as_a_handling_run_of_the_full_vehicle(files):
    run = read_measured(files["csv"], channels=files["map"], model="full")
    assert (run.model, run.kind) == ("full", "steering")
    assert set(run.inputs) == {"delta_sw_deg", "u"}
    # km/h and g converted to the model's m/s and m/s^2
    assert run.inputs["u"][0] == pytest.approx(files["result"]["u"][0], rel=1e-9)
    assert run.unit("a_y") == "m/s^2" and run.unit("r_deg_s") == "deg/s"
    options = run.simulate_options()
    assert options["input"] == "steer-table"
    assert options["steering"].speed_mode == "hold"


def test_calibration_recovers_both_cornering_stiffnesses(files):
    run = read_measured(files["csv"], channels=files["map"], model="full")
    fit = calibrate(run, PARAMS, output_rate=RATE)
    assert fit.converged, fit.message
    for name, truth in TRUTH.items():
        p = fit[name]
        assert p.identifiable, (name, p.note)
        # one fixed noise draw: a 95 % interval misses the truth one time in twenty by design,
        # so the check is the 99.7 % one (three standard errors)
        assert abs(p.value - truth) <= 3.0 * p.std, (name, p.value, p.std)
        assert abs(p.value - truth) < 0.05 * truth, (name, p.value)
    # the file's value moved off (the start is the default's 34700 N/rad front)
    assert fit["front.tire_forces.C_alpha"].start == pytest.approx(34700.0)
    # the fitted file: each axle its own tire table with the fitted stiffness
    axles = fit.vehicle_data["axles"]
    assert axles["rear"]["tire_forces"]["C_alpha"] == pytest.approx(
        fit["rear.tire_forces.C_alpha"].value)


def test_compare_a_steering_run(files):
    run = read_measured(files["csv"], channels=files["map"], model="full")
    comparison = compare(run, output_rate=RATE)
    channels = {row["channel"] for row in comparison.metrics}
    assert channels == {"r_deg_s", "a_y"}
    # the file's softer tires: the model is off, but follows the run (same steering)
    for row in comparison.metrics:
        assert row["correlation"] > 0.9, row


def test_cli_compare_of_a_steering_run(files, tmp_path, capsys):
    assert main(["compare", "--model", "full", "--measured", str(files["csv"]),
                 "--channels", str(files["map"]), "--output-rate", str(RATE),
                 "--out", str(tmp_path / "cmp")]) == 0
    assert "r_deg_s" in capsys.readouterr().out


def _fails(argv, capsys, text, out):
    assert main([*argv, "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and text in err, err


def test_steering_run_on_a_half_car_is_one_line_error(files, tmp_path, capsys):
    _fails(["compare", "--measured", str(files["csv"]), "--channels", str(files["map"])],
           capsys, "[run] kind 'steering' is not a run of the half model", tmp_path / "out")


def test_map_key_that_is_not_a_handling_signal_is_one_line_error(files, tmp_path, capsys):
    path = tmp_path / "map.toml"
    path.write_text(MAP.replace('r_deg_s = "YawRate"', 'yaw_rate = "YawRate"'))
    _fails(["compare", "--model", "full", "--measured", str(files["csv"]), "--channels",
            str(path)], capsys,
           "[outputs] key 'yaw_rate' is not a model output signal of the handling model",
           tmp_path / "out")


def test_steering_run_without_the_steering_wheel_angle_is_refused(files, tmp_path):
    path = tmp_path / "map.toml"
    path.write_text(MAP.replace('delta_sw_deg = "SWA"\n', ''))
    with pytest.raises(MeasuredRunError, match="needs the steering-wheel angle delta_sw_deg"):
        read_measured(files["csv"], channels=path, model="full")


# --- a Magic Formula tire's .tir scaling factor ------------------------------------------

def _magic_formula_data(**front):
    """The default full vehicle on the packaged .tir tire (the rear ``same_as`` the front)."""
    data, _ = load_vehicle_data(model="full")
    data["axles"]["front"]["tire_forces"] = {"model": "magic-formula",
                                             "file": "rollplane_205_55R16",
                                             "sigma_y": "C_alpha/K_tl", **front}
    data["axles"]["rear"].pop("tire_forces", None)    # the default's own rear stiffnesses
    return data


def test_scaling_table_overrides_the_tir_factor_and_is_written_back(tmp_path):
    from rollplane.vehicle.writing import full_vehicle_to_toml

    vehicle = any_vehicle_from_dict(_magic_formula_data(scaling={"LMUY": 0.9}), "mf")
    assert vehicle.front.tire_forces.tire.coefficients["LMUY"] == 0.9
    plain = any_vehicle_from_dict(_magic_formula_data(), "mf")
    # the .tir file's own factor otherwise (1 in the packaged file, checked against its text)
    assert plain.front.tire_forces.tire.coefficients["LMUY"] == 1.0
    # the compiled block carries it: the peak side force scales with LMUY (Pacejka 4.E17)
    alpha = np.radians(12.0)
    ratio = (vehicle.front.tire_forces.tire.forces(4000.0, alpha)["fy"]
             / plain.front.tire_forces.tire.forces(4000.0, alpha)["fy"])
    assert 0.85 < float(ratio) < 0.95
    path = tmp_path / "mf.toml"
    path.write_text(full_vehicle_to_toml(vehicle))
    assert rollplane.load_vehicle(path).front.tire_forces == vehicle.front.tire_forces


def test_unknown_scaling_factor_is_one_line_error(tmp_path, capsys):
    from rollplane.calibration_params import vehicle_toml

    path = tmp_path / "mf.toml"
    path.write_text(vehicle_toml(_magic_formula_data(scaling={"LMUQ": 0.9})))
    _fails(["compare", "--model", "full", "--vehicle", str(path), "--measured", "x.csv"],
           capsys, "axles.front.tire_forces.scaling: 'LMUQ' is not a scaling factor",
           tmp_path / "out")


def test_calibration_recovers_a_tir_scaling_factor(tmp_path):
    from rollplane.calibration_params import vehicle_toml
    from rollplane.measured import measured_run

    truth = 0.85
    data = _magic_formula_data()
    vehicle = any_vehicle_from_dict(fitted_vehicle_data(data, {"front.tire_forces.LMUY": truth}),
                                    "truth")
    t = np.arange(301) / RATE
    steer = 50.0 * np.clip((t - 0.5) / 0.2, 0, 1)      # 0.63 g: the front near its limit
    result = rollplane.simulate(vehicle, input="steer-table", duration=3.01,
                                steering=SteerTable(time=t, steer=steer, speed=SPEED))
    assert result.ok, result.message
    rng = np.random.default_rng(1)
    channels = {k: np.interp(t, result.time, result[k]) for k in ("r_deg_s", "a_y")}
    channels = {k: v + NOISE_FRACTION * np.ptp(v) * rng.standard_normal(t.size)
                for k, v in channels.items()}
    run = measured_run(t, {"delta_sw_deg": steer}, channels, model="full", kind="steering",
                       speed=SPEED)
    path = tmp_path / "mf.toml"
    path.write_text(vehicle_toml(data))
    fit = calibrate(run, "front.tire_forces.LMUY=0.5:1.5", path, output_rate=RATE)
    p = fit["front.tire_forces.LMUY"]
    assert p.start == 1.0 and p.identifiable
    assert p.ci_low <= truth <= p.ci_high, (p.value, p.ci_low, p.ci_high)
    assert fit.vehicle_data["axles"]["front"]["tire_forces"]["scaling"]["LMUY"] == p.value


def test_scaling_factor_of_a_linear_tire_is_refused(files):
    from rollplane.calibration_params import CalibrationError

    run = read_measured(files["csv"], channels=files["map"], model="full")
    with pytest.raises(CalibrationError, match="the front axle has a linear tire"):
        calibrate(run, "front.tire_forces.LMUY=0.5:1.5")


def test_kind_option_makes_a_map_without_kind_a_steering_run(files, tmp_path):
    path = tmp_path / "map.toml"
    path.write_text(MAP.replace('[run]\nkind = "steering"\n', ''))
    run = read_measured(files["csv"], channels=path, model="full", kind="steering")
    assert run.kind == "steering" and "r_deg_s" in run.channels
    # without the kind the map's handling signals are not the full vehicle's ride signals
    with pytest.raises(MeasuredRunError, match="not a model input signal of the full model"):
        read_measured(files["csv"], channels=path, model="full")


def test_start_trim_keeps_the_measured_speed(files, tmp_path):
    frame = pd.read_csv(files["csv"])
    frame["t [s]"] += 10.0          # a logger's clock
    frame["SWA [deg]"] += 2.0       # the wheel's zero offset, removed by the trim
    path = tmp_path / "steer.csv"
    frame.to_csv(path, index=False, float_format="%.17g")
    run = read_measured(path, channels=files["map"], model="full", start="auto")
    # the steering leaves rest at 10.5 s (the step); the speed (20 m/s throughout) is no motion
    assert run.info["start_s"] == pytest.approx(10.5 - 0.1, abs=0.011)
    assert run.inputs["u"] == pytest.approx(SPEED, rel=1e-3)
    assert run.inputs["delta_sw_deg"][0] == 0.0
