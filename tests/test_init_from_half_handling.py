"""``rollplane init --model full --from-half`` writes the handling tables (HANDLING.md 2-3): the
default full vehicle's tire forces, steering and longitudinal tables with the packaged file's
comments, the commented [aero] table, and a yaw inertia, so that the written file runs a step
steer."""
from __future__ import annotations

import tomllib

import pytest

from rollplane.cli import main
from rollplane.vehicle import (VehicleError, default_full_vehicle_text, default_vehicle_text,
                               full_from_half, full_vehicle_from_dict, load_vehicle,
                               require_handling_data)

from cli_errors import one_error_line

OPTIONS = ["--wheelbase", "2.7", "--a", "1.25", "--pitch-inertia", "2700"]


@pytest.fixture()
def half_file(tmp_path):
    path = tmp_path / "half.toml"
    path.write_text(default_vehicle_text())
    return path




def test_from_half_writes_the_tables_and_runs_a_step_steer(tmp_path, capsys, half_file):
    out = tmp_path / "full.toml"
    assert main(["init", "--model", "full", "--from-half", str(half_file), *OPTIONS,
                 str(out)]) == 0
    text = out.read_text()
    for table in ("[axles.front.tire_forces]", "[axles.rear.tire_forces]", "[steering]",
                  "[longitudinal]", "# [aero]", "# drag_height", "yaw_inertia = ",
                  '# width = "1.80 m"'):
        assert table in text, table
    # the tables' explanations are the packaged template's, word for word (one source)
    template = default_full_vehicle_text()
    for words in ("# The tires' slip forces (HANDLING.md 2;", "C_alpha/K_tl", "Gillespie",
                  "# Steering (HANDLING.md 3; handling data).", "positive to\n# the RIGHT",
                  "# Braking and driving forces", "# Aerodynamic forces: optional"):
        assert words in template and words in text, words
    vehicle = load_vehicle(out)
    require_handling_data(vehicle)
    default = load_vehicle(model="full")
    assert vehicle.steering == default.steering
    assert vehicle.longitudinal == default.longitudinal
    assert vehicle.front.tire_forces == default.front.tire_forces
    assert vehicle.rear.tire_forces == default.rear.tire_forces
    assert vehicle.aero is None
    # the yaw inertia: the perpendicular-axis value I_x + I_y (494 + 2700 kg m^2)
    assert vehicle.sprung.yaw_inertia == pytest.approx(494.0 + 2700.0)
    capsys.readouterr()
    run = tmp_path / "run"
    assert main(["simulate", "--vehicle", str(out), "--model", "full", "--input", "step-steer",
                 "--steer", "30", "--speed", "22", "--duration", "2", "--output-rate", "100",
                 "--out", str(run)]) == 0
    assert (run / "timeseries.csv").exists()
    header = (run / "timeseries.csv").read_text().splitlines()
    assert any("r_deg_s" in line for line in header[:40])
    # uncommenting the [aero] block gives a file that loads with aerodynamics
    lines = text.splitlines()
    start = lines.index("# [aero]")
    for i in range(start, start + 5):
        lines[i] = lines[i][2:]
    aero = full_vehicle_from_dict(tomllib.loads("\n".join(lines)))
    assert aero.aero.drag_area == pytest.approx(0.70) and aero.aero.drag_height is None
    # and the width (the ISO 3888-2 lane change needs it) likewise
    width = full_vehicle_from_dict(tomllib.loads(text.replace("# width = ", "width = ", 1)))
    assert width.width == pytest.approx(1.80) and vehicle.width is None


def test_from_half_yaw_inertia_option(tmp_path, capsys, half_file):
    out = tmp_path / "full.toml"
    assert main(["init", "--model", "full", "--from-half", str(half_file), *OPTIONS,
                 "--yaw-inertia", "2900 kg m^2", str(out)]) == 0
    assert load_vehicle(out).sprung.yaw_inertia == 2900.0
    bad = tmp_path / "bad.toml"
    for value in ("-3", "3 kg"):
        assert main(["init", "--model", "full", "--from-half", str(half_file), *OPTIONS,
                     "--yaw-inertia", value, str(bad)]) == 1
        assert "--yaw-inertia" in one_error_line(capsys) and not bad.exists()
    assert main(["init", "--model", "full", "--yaw-inertia", "3000", str(bad)]) == 1
    assert "--yaw-inertia" in one_error_line(capsys) and not bad.exists()


def test_full_from_half_handling_keyword(half_file):
    half = load_vehicle(half_file)
    # the default: a ride-only full vehicle, as a half-car has no handling data
    ride_only = full_from_half(half, wheelbase=2.7, a=1.25, pitch_inertia=2700.0)
    assert ride_only == full_from_half(half, wheelbase=2.7, a=1.25, pitch_inertia=2700.0,
                                       handling=None)
    assert ride_only.steering is None and ride_only.front.tire_forces is None
    assert ride_only.sprung.yaw_inertia is None
    with pytest.raises(VehicleError, match="tire_forces: missing"):
        require_handling_data(ride_only)
    built = full_from_half(half, wheelbase=2.7, a=1.25, pitch_inertia=2700.0, handling="default",
                           yaw_inertia=2800.0)
    require_handling_data(built)
    assert built.sprung.yaw_inertia == 2800.0
    # handling data need a yaw inertia: no silent default
    with pytest.raises(VehicleError, match="^yaw_inertia:"):
        full_from_half(half, wheelbase=2.7, a=1.25, pitch_inertia=2700.0, handling="default")
    # the linear tires' static load is this vehicle's (a different CG station: other loads)
    other = full_from_half(half, wheelbase=2.7, a=1.0, pitch_inertia=2700.0, handling="default",
                           yaw_inertia=2800.0)
    assert other.front.tire_forces.fz_nominal > built.front.tire_forces.fz_nominal
    with pytest.raises(VehicleError, match="^yaw_inertia:"):
        full_from_half(half, wheelbase=2.7, a=1.25, pitch_inertia=2700.0, handling="default",
                       yaw_inertia=-1.0)
    with pytest.raises(VehicleError, match="^handling:"):
        full_from_half(half, wheelbase=2.7, a=1.25, pitch_inertia=2700.0, handling="mine")
