"""Tests of ``rollplane reproduce --model full`` (studies.reproduce_full, plots.reproduce_full).

A reduced study (speeds 3:15:6, the STUDIES.md durations) runs once through the Python API
(without the modes) and once end to end through the command line (with the bounce-pitch modes of
``rollplane.linear.modes``); its numbers are checked against direct :func:`rollplane.simulate`
runs of the same cases, against hand formulas (rigid-body pitch kinematics, the static pitch and
dive under braking, the classical bounce-pitch model), and its files for completeness.
"""
from __future__ import annotations

import base64
import importlib
import json
import math
import re

import matplotlib.image
import numpy as np
import pandas as pd
import pytest

import rollplane
from rollplane import linear
from rollplane.cli import main

full = importlib.import_module("rollplane.studies.reproduce_full")
half = importlib.import_module("rollplane.writers.reproduce")

SPEEDS = (3.0, 9.0, 15.0)          # the reduced sweep 3:15:6 [m/s]
DAMPERS = ("linear", "bilinear_0.2_2", "bilinear_0.1_5")
INPUTS = ("bump", "pothole")
HALF_CAR_KEYS = ("generator", "vehicle", "vehicle_source", "preset", "speeds", "peaks_3ms",
                 "liftoff_speed", "lateral", "jacking_mm", "sweep", "dampers", "units",
                 "definitions", "settings")
PITCH_KEYS = ("peak_pitch_deg", "steady_pitch_deg", "peak_pitch_rate_deg_s", "dive_front_mm",
              "dive_rear_mm")
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def vehicle():
    return rollplane.load_vehicle(model="full")


@pytest.fixture(scope="module")
def study():
    """The reduced study through the Python API, without the modes."""
    return full.reproduce_full(speeds=SPEEDS, modes=False)


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """The reduced study end to end by the command line (with the bounce-pitch modes)."""
    out = tmp_path_factory.mktemp("reproduce_full") / "full"
    assert main(["reproduce", "--model", "full", "--speeds", "3:15:6", "--out", str(out),
                 "--quiet"]) == 0
    return out


@pytest.fixture(scope="module")
def summary(written):
    return json.loads((written / "summary.json").read_text())


def _direct(input, damper, speed=3.0, **options):
    duration = 3.0 if input in INPUTS else 4.0     # STUDIES.md; braking as the lateral run
    if input in INPUTS:
        options["wheel"] = "FR"
    result = rollplane.simulate(rollplane.load_vehicle(model="full"), preset="paper",
                                input=input, damper=damper, speed=speed, duration=duration,
                                **options)
    assert result.ok, result.message
    return result


def _tail(result, name, window=0.5):
    """Mean of a signal over the last ``window`` seconds, from the samples themselves."""
    t = result.time
    return float(np.mean(np.asarray(result[name])[t >= t[-1] - window - 1e-12]))


def _numbers(value):
    if isinstance(value, dict):
        for v in value.values():
            yield from _numbers(v)
    elif isinstance(value, list):
        for v in value:
            yield from _numbers(v)
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        yield value


def _ride_rates(vehicle):
    """Per-wheel ride rate of each axle by hand: spring through its motion ratio squared in
    series with the tire (the lateral tire spring's scrub term left out) [N/m]."""
    from rollplane.models.fullcar import derived_data

    corners = derived_data(vehicle)["corners"]
    rates = {}
    for axle, code in ((vehicle.front, "FR"), (vehicle.rear, "RR")):
        wheel = axle.right.spring_rate * corners[code]["motion_ratio"] ** 2
        tire = axle.right.tire.vertical_stiffness
        rates[axle.name] = (wheel, tire)
    return rates


# --- files and keys --------------------------------------------------------------------------

def test_every_file_is_written_and_readable(written):
    for name in full.FIGURES:
        image = matplotlib.image.imread(written / f"{name}.png")
        assert image.ndim == 3 and image.shape[0] >= 400 and image.shape[1] >= 600
        assert "<svg" in (written / f"{name}.svg").read_text()[:2000]
        table = pd.read_csv(written / f"{name}.csv")
        numeric = table.select_dtypes("number")
        assert len(table) > 0 and numeric.shape[1] >= 2
        assert np.all(np.isfinite(numeric.to_numpy()))
    for name in ("summary.json", "summary.md", "report.html", half.MARKER_FILE):
        assert (written / name).stat().st_size > 0


def test_report_is_self_contained(written):
    text = (written / "report.html").read_text()
    images = re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', text)
    assert len(images) == len(full.FIGURES)
    assert all(base64.b64decode(data).startswith(PNG) for data in images)
    assert not re.search(r'src="(?!data:)', text)
    for heading in ("Dampers compared", "Headline numbers", "Vehicle data", "braking",
                    "Bounce and pitch modes"):
        assert heading in text


def test_summary_keys(summary):
    for key in HALF_CAR_KEYS + ("pitch", "model"):
        assert key in summary, key
    assert summary["model"] == "full" and summary["speeds"] == list(SPEEDS)
    for inp in INPUTS:
        for d in DAMPERS:
            assert set(summary["peaks_3ms"][inp][d]) == set(full.PEAK_MEASURES)
            assert set(summary["liftoff_speed"][inp][d]) == {"front", "rear"}
            for m in full.PEAK_MEASURES + ("jacking_mm",):
                assert len(summary["sweep"][inp][d][m]) == len(SPEEDS)
    for d in DAMPERS:
        assert {"peak_roll_deg", "steady_roll_deg", "peak_camber_FR_deg"} <= set(
            summary["lateral"][d])
        block = summary["pitch"]["braking"][d]
        assert set(PITCH_KEYS) <= set(block)
        for axle in ("front", "rear"):
            assert set(block[f"dive_{axle}_mm"]) == {"peak", "steady"}
        assert set(summary["dampers"][d]) == {"label", "front", "rear"}
        modes = summary["pitch"]["modes"][d]
        for name in ("heave", "pitch"):
            assert set(modes[name]) == {"f_n_Hz", "zeta", "f_damped_Hz", "node_x_m"}
    numbers = list(_numbers(summary))
    assert len(numbers) > 300 and all(math.isfinite(x) for x in numbers)


def test_python_result_matches_files(study, summary):
    # the command line and the Python API compute the same study (the API run without modes)
    expected = json.loads(json.dumps(summary))
    expected["pitch"].pop("modes")
    assert json.loads(json.dumps(study.summary)) == expected
    assert "modes" not in study.tables and "modes" in full.FIGURES
    frame = study.to_pandas()
    assert len(frame) == len(INPUTS) * len(DAMPERS) * len(SPEEDS)
    fig7 = study.tables["fig7"]
    rows = fig7[(fig7["input"] == "pothole") & (fig7["damper"] == "linear")]
    assert list(rows["peak_nlt_rear"]) == summary["sweep"]["pothole"]["linear"]["nlt_rear"]


# --- consistency with direct simulate runs ---------------------------------------------------

@pytest.mark.parametrize("inp, damper", [("bump", "bilinear_0.1_5"), ("pothole", "linear")])
def test_sweep_and_3ms_peaks_equal_direct_runs(study, inp, damper):
    s = study.summary
    k = SPEEDS.index(9.0)
    for speed, peaks_of in ((9.0, lambda m: s["sweep"][inp][damper][m][k]),
                            (3.0, lambda m: s["peaks_3ms"][inp][damper][m])):
        result = _direct(inp, damper, speed)
        peaks = result.peaks()
        for m in full.PEAK_MEASURES:
            assert peaks_of(m) == pytest.approx(peaks[m], rel=1e-12, abs=1e-15), (speed, m)
    assert s["jacking_mm"][inp][damper] == pytest.approx(1e3 * _tail(result, "z_s"), rel=1e-9)


def test_liftoff_per_axle_follows_the_sweep(study):
    s = study.summary
    for inp in INPUTS:
        for d in DAMPERS:
            for axle in ("front", "rear"):
                nlt = s["sweep"][inp][d][f"nlt_{axle}"]
                lifted = [v for v, x in zip(SPEEDS, nlt) if x >= 1.0 - 1e-9]
                assert s["liftoff_speed"][inp][d][axle] == (min(lifted) if lifted else None)


def test_lateral_numbers_equal_direct_run(study):
    result = _direct("lateral", "bilinear_0.2_2")
    peaks = result.peaks()
    lateral = study.summary["lateral"]["bilinear_0.2_2"]
    for name in ("roll_rate_deg_s", "pitch_deg", "camber_FL_deg", "camber_FR_deg"):
        assert lateral[f"peak_{name}"] == pytest.approx(peaks[name], rel=1e-12)
    assert lateral["steady_roll_deg"] == pytest.approx(_tail(result, "roll_deg"), rel=1e-12)


@pytest.mark.parametrize("damper", ["linear", "bilinear_0.1_5"])
def test_braking_numbers_equal_direct_runs(study, damper):
    result = _direct("braking", damper, a_x=-6.0)
    block = study.summary["pitch"]["braking"][damper]
    pitch = np.asarray(result["pitch_deg"])
    assert block["peak_pitch_deg"] == pytest.approx(pitch[np.argmax(np.abs(pitch))], rel=1e-12)
    assert block["steady_pitch_deg"] == pytest.approx(_tail(result, "pitch_deg"), rel=1e-12)
    rate = np.asarray(result["pitch_rate_deg_s"])
    assert block["peak_pitch_rate_deg_s"] == pytest.approx(rate[np.argmax(np.abs(rate))],
                                                           rel=1e-12)
    for axle in ("front", "rear"):
        z = np.asarray(result[f"z_{axle}"])
        dive = block[f"dive_{axle}_mm"]
        assert dive["steady"] == pytest.approx(-1e3 * _tail(result, f"z_{axle}"), rel=1e-12)
        assert dive["peak"] == pytest.approx(-1e3 * z[np.argmax(np.abs(z))], rel=1e-12)


# --- physics ---------------------------------------------------------------------------------

def test_rear_right_wheel_meets_the_pulse_a_wheelbase_later(study, vehicle):
    table = study.tables["rear_wheel"]
    delay = vehicle.wheelbase / 3.0                    # L / V at the history speed
    for inp in INPUTS:
        rows = table[(table["input"] == inp) & (table["damper"] == "linear")]
        t = rows["t"].to_numpy()
        front_on = t[np.flatnonzero(rows["z_0FR"].to_numpy() != 0.0)[0]]
        rear_on = t[np.flatnonzero(rows["z_0RR"].to_numpy() != 0.0)[0]]
        assert rear_on - front_on == pytest.approx(delay, abs=1.5e-3)   # one output sample
        # the tire forces answer in turn: the largest excursion of each wheel's force
        static_fr, static_rr = rows["F_tFR"].iloc[0], rows["F_tRR"].iloc[0]
        hit_fr = t[np.argmax(np.abs(rows["F_tFR"].to_numpy() - static_fr))]
        hit_rr = t[np.argmax(np.abs(rows["F_tRR"].to_numpy() - static_rr))]
        assert hit_rr - hit_fr == pytest.approx(delay, abs=0.05)


def test_braking_pitches_nose_down_and_the_front_dives(study):
    for d in DAMPERS:
        block = study.summary["pitch"]["braking"][d]
        assert block["steady_pitch_deg"] > 0.0 and block["peak_pitch_deg"] > 0.0   # nose down
        assert block["dive_front_mm"]["steady"] > 0.0 and block["dive_front_mm"]["peak"] > 0.0
        assert block["dive_rear_mm"]["steady"] < 0.0                             # rear rises


def test_braking_pitch_is_the_rigid_body_angle_of_the_axle_dives(study, vehicle):
    # paper preset: z_a = z_s - x_a theta (FULLCAR.md 2), so theta = (dive_f - dive_r) / L
    for d in DAMPERS:
        block = study.summary["pitch"]["braking"][d]
        dives = block["dive_front_mm"]["steady"] - block["dive_rear_mm"]["steady"]
        assert block["steady_pitch_deg"] == pytest.approx(
            math.degrees(1e-3 * dives / vehicle.wheelbase), rel=1e-9)


def test_steady_braking_matches_the_hand_load_transfer(study, vehicle):
    # the inertial load m_s a_x at the CG height moves m_s |a_x| h / L from the rear axle to the
    # front (no anti-dive); each axle's two wheels take it on their ride rates
    rates = _ride_rates(vehicle)
    sprung = vehicle.sprung
    transfer = sprung.mass * 6.0 * sprung.cg[1] / vehicle.wheelbase          # [N] per axle
    ride = {axle: 1.0 / (1.0 / wheel + 1.0 / tire) for axle, (wheel, tire) in rates.items()}
    # z_axle is the body's heave at the axle over the ground: suspension and tire in series
    total = {axle: transfer / (2.0 * ride[axle]) for axle in ride}
    block = study.summary["pitch"]["braking"]["linear"]
    assert block["dive_front_mm"]["steady"] == pytest.approx(1e3 * total["front"], rel=0.05)
    assert block["dive_rear_mm"]["steady"] == pytest.approx(-1e3 * total["rear"], rel=0.05)
    pitch = math.degrees((total["front"] + total["rear"]) / vehicle.wheelbase)
    assert block["steady_pitch_deg"] == pytest.approx(pitch, rel=0.05)
    # the damper sets the overshoot, not the steady state
    steady = [study.summary["pitch"]["braking"][d]["steady_pitch_deg"] for d in DAMPERS]
    assert max(steady) - min(steady) < 1e-3 * max(steady)


# --- the bounce-pitch modes (rollplane.linear.modes on the full vehicle) ----------------------

def _classical_bounce_pitch(vehicle):
    """Undamped 4-DOF bounce-pitch model by hand: body heave z and pitch theta (nose down),
    one unsprung mass per axle; front body point z - a theta, rear z + b theta.

    Returns {"heave": (f_Hz, node_x_m), "pitch": (f_Hz, node_x_m)}.
    """
    rates = _ride_rates(vehicle)
    a, b = vehicle.sprung.a, vehicle.sprung.b
    k_f, k_tf = (2.0 * k for k in rates["front"])
    k_r, k_tr = (2.0 * k for k in rates["rear"])
    m_uf = vehicle.front.left.unsprung_mass + vehicle.front.right.unsprung_mass
    m_ur = vehicle.rear.left.unsprung_mass + vehicle.rear.right.unsprung_mass
    mass = np.diag([vehicle.sprung.mass, vehicle.sprung.pitch_inertia, m_uf, m_ur])
    # potential 1/2 k_f (z - a th - z_uf)^2 + 1/2 k_r (z + b th - z_ur)^2 + tires
    stiffness = np.array([
        [k_f + k_r, -a * k_f + b * k_r, -k_f, -k_r],
        [-a * k_f + b * k_r, a * a * k_f + b * b * k_r, a * k_f, -b * k_r],
        [-k_f, a * k_f, k_f + k_tf, 0.0],
        [-k_r, -b * k_r, 0.0, k_r + k_tr]])
    from scipy.linalg import eigh

    values, vectors = eigh(stiffness, mass)
    body = []
    for value, vector in zip(values, vectors.T):
        z, theta = vector[0], vector[1]
        energy_body = mass[0, 0] * z * z + mass[1, 1] * theta * theta
        if energy_body > mass[2, 2] * vector[2] ** 2 + mass[3, 3] * vector[3] ** 2:
            name = "heave" if mass[0, 0] * z * z >= mass[1, 1] * theta * theta else "pitch"
            body.append((name, math.sqrt(value) / (2.0 * math.pi), z / theta))
    return {name: (f, node) for name, f, node in body}


def test_bounce_pitch_modes_against_the_classical_model(vehicle):
    modes = full.bounce_pitch_modes(vehicle, preset="paper", damper="linear")
    hand = _classical_bounce_pitch(vehicle)
    assert set(modes) == {"heave", "pitch"} == set(hand)
    for name in ("heave", "pitch"):
        assert modes[name].natural_frequency == pytest.approx(hand[name][0], rel=0.05)
        assert 0.0 < modes[name].damping_ratio < 1.0
    # the pitch mode's node lies inside the wheelbase, close to the hand model's
    assert vehicle.rear.x < modes["pitch"].node_x_m < vehicle.front.x
    assert modes["pitch"].node_x_m == pytest.approx(hand["pitch"][1],
                                                    abs=0.15 * vehicle.wheelbase)
    # the bounce node lies outside it, on the same side as the hand model's
    heave_node = modes["heave"].node_x_m
    assert not (vehicle.rear.x <= heave_node <= vehicle.front.x)
    assert math.copysign(1.0, heave_node) == math.copysign(1.0, hand["heave"][1])


def test_summary_modes_equal_direct_linear_modes(summary, vehicle):
    for d in DAMPERS:
        direct = {m.name: m for m in linear.modes(vehicle, preset="paper", damper=d)}
        for name in ("heave", "pitch"):
            row = summary["pitch"]["modes"][d][name]
            assert row["f_n_Hz"] == pytest.approx(direct[name].natural_frequency, rel=1e-12)
            assert row["zeta"] == pytest.approx(direct[name].damping_ratio, rel=1e-12)
            assert row["node_x_m"] == pytest.approx(direct[name].node_x_m, rel=1e-12)
        assert summary["pitch"]["modes"][d]["pitch_to_heave_frequency_ratio"] == pytest.approx(
            direct["pitch"].natural_frequency / direct["heave"].natural_frequency, rel=1e-12)


# --- writing and bad input -------------------------------------------------------------------

def _tiny_files(monkeypatch, fail_on=None):
    """Build every figure (so a failing plot step still fails) but write a CSV and a stub PNG."""
    def write(table, build, stem, save_figure):
        if stem.name == fail_on:
            raise RuntimeError(f"{fail_on} failed")
        import matplotlib.pyplot as plt

        plt.close(build())
        table.to_csv(stem.with_suffix(".csv"), index=False)
        stem.with_suffix(".png").write_bytes(_STUB_PNG)

    monkeypatch.setattr(half, "write_table_and_figure", write)


def _stub_png():
    import io

    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(0.2, 0.2))
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=10)
    plt.close(fig)
    return buffer.getvalue()


_STUB_PNG = _stub_png()


def test_failed_write_leaves_nothing(study, tmp_path, monkeypatch):
    _tiny_files(monkeypatch, fail_on="fig7")
    with pytest.raises(RuntimeError, match="fig7"):
        study.write(tmp_path / "results")
    assert list(tmp_path.iterdir()) == []


def test_rewrite_replaces_an_earlier_result(study, tmp_path, monkeypatch):
    _tiny_files(monkeypatch)
    out = tmp_path / "results"
    study.write(out)
    (out / "stale.txt").write_text("from an earlier run")
    study.write(out)
    assert not (out / "stale.txt").exists() and (out / "braking_pitch.csv").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results"]


@pytest.mark.parametrize("kwargs, error, text", [
    ({"preset": "both"}, ValueError, "preset"),
    ({"dampers": ["nope"]}, ValueError, "dampers"),
    ({"braking_duration": 0.3}, ValueError, "braking_duration"),
    ({"speeds": []}, ValueError, "speeds"),
])
def test_bad_options_name_the_parameter(kwargs, error, text):
    with pytest.raises(error, match=text):
        full.reproduce_full(**kwargs)


def test_a_half_car_is_refused():
    with pytest.raises(TypeError, match="full vehicle"):
        full.reproduce_full(rollplane.load_vehicle())


@pytest.mark.parametrize("argv, text", [
    (["--model", "full", "--preset", "both"], "--preset"),
    (["--a-x", "-4"], "--a-x"),
    (["--model", "full", "--dampers", "nope"], "dampers"),
])
def test_cli_errors_are_one_line(tmp_path, capsys, argv, text):
    assert main(["reproduce", *argv, "--speeds", "3:9:6", "--out", str(tmp_path / "x")]) == 1
    err = capsys.readouterr().err
    assert text in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()


def test_cli_checks_the_model_of_a_vehicle_file(tmp_path, capsys):
    path = tmp_path / "car.toml"
    assert main(["init", "--model", "full", str(path)]) == 0
    capsys.readouterr()
    assert main(["reproduce", "--vehicle", str(path), "--model", "half", "--out",
                 str(tmp_path / "x")]) == 1
    err = capsys.readouterr().err
    assert "--model half" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()
