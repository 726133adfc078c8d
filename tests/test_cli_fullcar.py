"""CLI on the full vehicle: ``simulate --model full`` (wheels, braking), and the options that a
half-car refuses; errors are one line naming the option, exit status 1, no partial files."""
from __future__ import annotations

import json
import subprocess
import sys

import pandas as pd
import pytest

import rollplane
from rollplane.cli import main
from rollplane.vehicle import load_vehicle
from conftest import SUBPROCESS_HANG_GUARD_S


def _run_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "rollplane", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=SUBPROCESS_HANG_GUARD_S)


def test_simulate_full_vehicle_bump_at_one_wheel(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["simulate", "--model", "full", "--input", "bump", "--wheel", "RL", "--speed",
                 "5", "--duration", "1.5", "--out", str(out)]) == 0
    df = pd.read_csv(out / "timeseries.csv")
    for name in ("pitch_deg", "camber_RL_deg", "F_tRL", "nlt_rear", "llt", "z_front"):
        assert name in df.columns
    assert df["z_0RL"].max() == pytest.approx(0.05, rel=1e-4)
    assert (df[["z_0FL", "z_0FR", "z_0RR"]] == 0.0).all().all()
    direct = rollplane.simulate(load_vehicle(model="full"), input="bump", wheel="RL", speed=5.0,
                                duration=1.5).peaks()
    peaks = json.loads((out / "peaks.json").read_text())
    for name in ("pitch_deg", "roll_deg", "F_tRL"):
        assert peaks[name] == pytest.approx(direct[name], rel=1e-9)
    assert "pitch" in capsys.readouterr().out


def test_simulate_braking_through_a_full_vehicle_file(tmp_path):
    path = tmp_path / "car.toml"
    assert main(["init", "--model", "full", str(path)]) == 0
    out = tmp_path / "brake"
    assert main(["simulate", "--vehicle", str(path), "--input", "braking", "--a-x", "-4",
                 "--out", str(out)]) == 0
    df = pd.read_csv(out / "timeseries.csv")
    assert df["a_x"].iloc[-1] == pytest.approx(-4.0, rel=1e-3)
    assert df["pitch_deg"].iloc[-1] > 0.0                  # nose down under braking


@pytest.mark.parametrize("args, text", [
    (["--input", "bump", "--wheel", "RR"], "--wheel RR"),
    (["--input", "braking"], "--input braking"),
    (["--input", "bump", "--a-x", "-6"], "--a-x"),
    (["--input", "bump", "--no-wheelbase-delay"], "--no-wheelbase-delay"),
    (["--input", "bump", "--rtol", "2"], "rtol"),
    (["--input", "bump", "--rtol", "1"], "rtol"),
    (["--model", "full", "--input", "bump", "--wheel", "both"], "--wheel both"),
    (["--model", "full", "--input", "lateral", "--a-x", "-3"], "a_x"),
])
def test_bad_options_one_line_error_no_output(tmp_path, args, text):
    out = tmp_path / "out"
    proc = _run_cli("simulate", *args, "--out", str(out), cwd=tmp_path)
    assert proc.returncode == 1, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and text in lines[0], proc.stderr
    assert not out.exists()


def test_model_option_must_match_the_vehicle_file(tmp_path):
    path = tmp_path / "half.toml"
    assert main(["init", str(path)]) == 0
    proc = _run_cli("simulate", "--vehicle", str(path), "--model", "full", "--input", "bump",
                    "--out", str(tmp_path / "out"))
    assert proc.returncode == 1
    assert "--model full" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1


def test_kinematics_and_damper_curves_per_axle(tmp_path):
    """A full vehicle's linkage and damper curves are its axles': out/front and out/rear."""
    out = tmp_path / "kin"
    assert main(["kinematics", "--model", "full", "--out", str(out)]) == 0
    for axle in ("front", "rear"):
        summary = json.loads((out / axle / "summary.json").read_text())
        assert summary["motion_ratio"] == pytest.approx(0.738, rel=1e-3)   # MODEL.md 3.2
    out = tmp_path / "damp"
    assert main(["damper", "--model", "full", "--out", str(out)]) == 0
    for axle in ("front", "rear"):
        table = pd.read_csv(out / axle / "damper.csv")
        v = table["velocity_m_s"].to_numpy()
        i = int((abs(v - 0.5)).argmin())
        # FULLCAR.md 4: linear 0.3 C_crit = 3840 N s/m; bilinear 0.1/5 in compression 0.1 C_crit
        assert table["linear"][i] == pytest.approx(3840.0 * v[i], rel=1e-9)
        assert table["bilinear_0.1_5"][i] == pytest.approx(1280.0 * v[i], rel=1e-9)


@pytest.mark.parametrize("command", ["compare", "calibrate"])
def test_measured_run_commands_take_the_full_vehicle_and_name_a_missing_file(tmp_path, command):
    """Issue 19 made compare and calibrate run the full vehicle (they refused it before): a
    missing measured file is a one-line error naming it, exit 1, nothing written."""
    out = tmp_path / "out"
    extra = ["--params", "front.zeta_c=0.1:0.5"] if command == "calibrate" else []
    proc = _run_cli(command, "--model", "full", "--measured", str(tmp_path / "m.csv"), *extra,
                    "--out", str(out))
    assert proc.returncode == 1
    assert "m.csv" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert not out.exists()
