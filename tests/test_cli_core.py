"""CLI of the core model: simulate, info, init; errors are one line, exit non-zero, no partial files."""
from __future__ import annotations

import json
import subprocess
import sys

import pandas as pd
import pytest
from figcheck import assert_figure

import rollplane
from rollplane.cli import main
from conftest import SUBPROCESS_HANG_GUARD_S

INFO_KEYS = ("roll_centre_height_m", "l_MN_m", "l_OP_m", "motion_ratio", "spring_free_length_m",
             "spring_preload_N", "static_tire_deflection_m")


def test_simulate_writes_csv_peaks_and_figure(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["simulate", "--input", "pothole", "--speed", "6", "--damper", "bilinear",
                 "--zeta-c", "0.1", "--rho", "5", "--duration", "1.0", "--out", str(out)]) == 0
    df = pd.read_csv(out / "timeseries.csv")
    peaks = json.loads((out / "peaks.json").read_text())
    assert set(peaks) == set(df.columns)
    direct = rollplane.simulate(input="pothole", speed=6.0, damper="bilinear", zeta_c=0.1, rho=5.0,
                                duration=1.0).peaks()
    for name in ("z_s_ddot", "roll_deg", "camber_R_deg", "nlt"):
        assert peaks[name] == pytest.approx(direct[name], rel=1e-9)
        assert peaks[name] == pytest.approx(df[name][df[name].abs().idxmax()], rel=1e-9)
    assert (out / "timeseries.svg").exists()
    assert_figure(out / "timeseries.png", n_axes=8)
    assert "peak" in capsys.readouterr().out


def test_info_json_keys(capsys):
    assert main(["info", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    for key in INFO_KEYS:
        assert isinstance(data[key], float)
    assert data["motion_ratio"] == pytest.approx(0.738, rel=1e-3)


def test_init_writes_a_commented_vehicle_that_loads(tmp_path, capsys):
    path = tmp_path / "car.toml"
    assert main(["init", str(path)]) == 0
    text = path.read_text()
    assert "# m_s, sprung mass" in text and "N/m" in text
    v = rollplane.load_vehicle(path)
    assert v.sprung.mass == rollplane.load_vehicle().sprung.mass
    assert main(["init", str(path)]) == 1  # refuses to overwrite
    assert "exists" in capsys.readouterr().err


def _run_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "rollplane", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=SUBPROCESS_HANG_GUARD_S)


@pytest.mark.parametrize("args, text", [
    (["simulate", "--input", "bump", "--a-max", "3"], "a_max"),
    (["simulate", "--input", "bump", "--damper", "nope"], "unknown damper"),
    (["simulate", "--input", "bump", "--amplitude", "0.8"], "assemble"),
    (["simulate", "--input", "bump", "--vehicle", "missing.toml"], "cannot read"),
    (["simulate", "--input", "bump", "--speed", "-3"], "speed"),
])
def test_bad_input_one_line_error_no_output(tmp_path, args, text):
    out = tmp_path / "out"
    proc = _run_cli(*args, "--out", str(out), cwd=tmp_path)
    assert proc.returncode != 0
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and text in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr
    assert not out.exists() or not any(out.iterdir())


def test_bad_vehicle_file_names_the_field(tmp_path):
    path = tmp_path / "car.toml"
    path.write_text(rollplane.vehicle.default_vehicle_text().replace('"878.76 kg"', '"878.76 kN"'))
    proc = _run_cli("info", "--vehicle", str(path))
    assert proc.returncode == 1
    assert "sprung.mass" in proc.stderr and "Traceback" not in proc.stderr
