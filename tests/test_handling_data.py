"""Handling data (HANDLING.md 2-3): the vehicle file's tire-force, steering, longitudinal and aero
tables, and the steering inputs of rollplane.steering against the standards' numbers.

Expected values are written here from the standards and the spec (FMVSS 126 S7.9 and S5.2,
NHTSA's fishhook, ISO 3888-2 Table 1, ISO 7401, ISO 4138) and hand formulas, independently of the
code under test.
"""
from __future__ import annotations

import math
import re
import shutil
import tomllib
from pathlib import Path

import numpy as np
import pytest

from rollplane import steering
from rollplane.cli import main
from rollplane.vehicle import (Longitudinal, Steering, TireForces, VehicleError,
                               default_full_vehicle_text, full_vehicle_from_dict,
                               full_vehicle_to_toml, load_vehicle, require_handling_data)

from cli_errors import one_error_line

DATA = Path(__file__).parent / "data"
PAC2002 = DATA / "pac2002_all_terms.tir"
G, M_S, M_U, A, B = 9.81, 1757.5, 42.27, 1.25, 1.45   # FULLCAR.md 4


@pytest.fixture(scope="module")
def full():
    return load_vehicle(model="full")


def _write(tmp_path, text, name="car.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


# the default file's rear tire table: its own stiffnesses over the front's (same_as)
REAR_TIRES = ('[axles.rear.tire_forces]\n'
              'C_alpha = "46000 N/rad"                # cornering stiffness per tire at its '
              'static load\n'
              'C_gamma = "4600 N/rad"                 # camber stiffness per tire\n')


def _edit(old, new, text=None):
    text = default_full_vehicle_text() if text is None else text
    assert old in text, old
    return text.replace(old, new, 1)


# --- the default full vehicle's handling data -------------------------------------------------

def test_default_handling_data(full):
    tf = full.front.tire_forces
    assert isinstance(tf, TireForces) and tf.model == "linear"
    assert (tf.C_alpha, tf.C_gamma, tf.mu, tf.load_sensitive) == (34700.0, 3470.0, 1.05, True)
    assert tf.sigma_y is None and tf.file is None
    # C_alpha at the static load: the lever rule, FULLCAR.md 3
    assert tf.fz_nominal == pytest.approx((0.5 * M_S * B / (A + B) + M_U) * G, rel=1e-12)
    assert full.rear.tire_forces.fz_nominal == pytest.approx((0.5 * M_S * A / (A + B) + M_U) * G)
    rear = full.rear.tire_forces                  # same_as: the front's table, its own stiffness
    assert (rear.model, rear.C_alpha, rear.C_gamma, rear.mu, rear.load_sensitive) == \
        ("linear", 46000.0, 4600.0, 1.05, True)
    # the paper's lateral spring at standstill: sigma_y = C_alpha / K_tl = 34700 / 100e3
    assert tf.relaxation_length(34700.0, 100e3) == pytest.approx(0.347)
    assert tf.tire.sigma_y == pytest.approx(0.347) and tf.tire.C_alpha == 34700.0
    assert tf.tire.fz_nominal == pytest.approx(tf.fz_nominal)
    assert full.steering == Steering(ratio=16.0, ackermann=0.0)
    assert full.longitudinal == Longitudinal(brake_balance_front=0.65, driven_axle="front")
    assert full.aero is None
    assert full.sprung.yaw_inertia == 3000.0 and full.sprung.roll_yaw_product == 0.0
    assert full.width == 1.80
    assert steering.LaneChange.for_vehicle(full).lanes()[0][3] == pytest.approx(
        (1.1 * 1.80 + 0.25) / 2)
    require_handling_data(full)   # complete


def test_replace_keeps_the_static_load_of_the_tires(full):
    import dataclasses

    heavier = full.replace(sprung=dataclasses.replace(full.sprung, mass=2000.0))
    expected = (0.5 * 2000.0 * B / (A + B) + M_U) * G
    assert heavier.front.tire_forces.fz_nominal == pytest.approx(expected)
    assert heavier.front.tire_forces.tire.fz_nominal == pytest.approx(expected)
    assert heavier.front.tire_forces == full.front.tire_forces   # the same file data


def test_cornering_coefficient_is_a_radial_tires(full):
    # Gillespie (1992): radial passenger tires 0.11-0.19 per degree of load, about 0.15
    for axle in full.axles:
        coefficient = axle.tire_forces.C_alpha * math.pi / 180.0 / axle.tire_forces.fz_nominal
        assert 0.11 <= coefficient <= 0.19


def test_round_trip_load_write_load(tmp_path, full):
    text = full_vehicle_to_toml(full)
    again = full_vehicle_from_dict(tomllib.loads(text))
    assert again == full
    assert again.front.tire_forces == full.front.tire_forces
    assert (again.steering, again.longitudinal, again.sprung) == \
        (full.steering, full.longitudinal, full.sprung)
    # every table given, a Magic Formula tire relative to the file, units converted
    shutil.copy(PAC2002, tmp_path / "front.tir")
    text = (_edit(
        "# [aero]\n# drag_area = \"0.70 m^2\"               # C_d A, drag\n"
        "# lift_area_front = \"0.05 m^2\"         # C_l A on the front axle, positive up\n"
        "# lift_area_rear = \"0.10 m^2\"          # C_l A on the rear axle, positive up\n"
        "# air_density = \"1.2 kg/m^3\"           # rho",
        '[aero]\ndrag_area = "0.7 m^2"\nlift_area_front = 0.05\nlift_area_rear = "0.1 m^2"\n'
        'air_density = "1.2 kg/m^3"'))
    text = _edit("# bump_steer_front = \"0 deg/m\"         # optional",
                 'bump_steer_front = "1.5 deg/m"', text)
    text = _edit("# roll_steer_rear = 0.0                # optional [deg/deg]",
                 'roll_steer_rear = "-0.05 deg/deg"', text)
    text = _edit('roll_yaw_product = "0 kg m^2"', 'roll_yaw_product = "-40 kg m^2"', text)
    text = _edit(REAR_TIRES, '[axles.rear.tire_forces]\nmodel = "magic-formula"\n'
                 'file = "front.tir"\nsigma_y = "0.5 m"\n', text)
    path = _write(tmp_path, text)
    vehicle = load_vehicle(path)
    rear = vehicle.rear.tire_forces
    assert rear.model == "magic-formula" and rear.file == (tmp_path / "front.tir").resolve()
    assert rear.sigma_y == 0.5 and rear.C_alpha is None and rear.tire is not None
    assert vehicle.front.tire_forces.model == "linear"
    assert vehicle.steering.bump_steer_front == pytest.approx(math.radians(1.5))
    assert vehicle.steering.roll_steer_rear == pytest.approx(-0.05)
    assert vehicle.sprung.roll_yaw_product == -40.0
    assert (vehicle.aero.drag_area, vehicle.aero.lift_area_front, vehicle.aero.lift_area_rear,
            vehicle.aero.air_density) == (0.7, 0.05, 0.1, 1.2)
    written = tmp_path / "out" / "written.toml"
    written.parent.mkdir()
    for relative_to in (None, written.parent):
        text = full_vehicle_to_toml(vehicle, relative_to=relative_to)
        # relative to the written file's folder, it still names the same tire file
        assert ('file = "../front.tir"' in text) == (relative_to is not None)
        written.write_text(text)
        again = load_vehicle(written)
        assert again == vehicle
        assert again.rear.tire_forces.file == (tmp_path / "front.tir").resolve()
        assert again.front == vehicle.front and again.steering == vehicle.steering
        assert again.aero == vehicle.aero and again.sprung == vehicle.sprung


def test_packaged_tire_by_name(tmp_path):
    from rollplane.tires import packaged_tires

    name = packaged_tires()[0]
    text = _edit('model = "linear"                       # "linear" or "magic-formula"\n'
                 'C_alpha = "34700 N/rad"                # cornering stiffness per tire at its '
                 'static load\n'
                 'C_gamma = "3470 N/rad"                 # camber stiffness per tire\n'
                 'mu = 1.05                              # friction coefficient (friction circle '
                 'mu F_z)\n',
                 f'model = "magic-formula"\nfile = "{name}"\n')
    text = _edit('load_sensitive = true                  # true: stiffnesses proportional to F_z '
                 '/ static F_z\n', "", text)
    text = _edit(REAR_TIRES, "", text)          # the rear inherits the front's table
    vehicle = load_vehicle(_write(tmp_path, text))
    for axle in vehicle.axles:
        assert axle.tire_forces.packaged == name and axle.tire_forces.file is None
        assert axle.tire_forces.sigma_y is None
    again = full_vehicle_from_dict(tomllib.loads(full_vehicle_to_toml(vehicle)))
    assert again == vehicle


def test_same_as_on_tire_forces(tmp_path, full):
    # one key overridden: the rest inherited
    path = _write(tmp_path, _edit(REAR_TIRES, "[axles.rear.tire_forces]\nmu = 0.8\n"))
    rear = load_vehicle(path).rear.tire_forces
    assert rear.mu == 0.8
    assert (rear.C_alpha, rear.C_gamma, rear.sigma_y, rear.load_sensitive) == (34700.0, 3470.0,
                                                                               None, True)
    # another model: the rear's table replaces the front's (no linear key left over)
    shutil.copy(PAC2002, tmp_path / "rear.tir")
    path = _write(tmp_path, _edit(REAR_TIRES, '[axles.rear.tire_forces]\n'
                                  'model = "magic-formula"\nfile = "rear.tir"\n'
                                  'sigma_y = "C_alpha/K_tl"\n'))
    vehicle = load_vehicle(path)
    assert vehicle.rear.tire_forces.model == "magic-formula"
    assert vehicle.front.tire_forces == full.front.tire_forces


def test_ride_only_file_loads_and_is_refused_for_steering(tmp_path, full):
    data = tomllib.loads(default_full_vehicle_text())
    for key in ("steering", "longitudinal"):
        del data[key]
    del data["axles"]["front"]["tire_forces"]
    del data["axles"]["rear"]["tire_forces"]
    del data["sprung"]["yaw_inertia"]
    vehicle = full_vehicle_from_dict(data)
    assert vehicle.front.tire_forces is None and vehicle.steering is None
    assert vehicle.front.right == full.front.right     # the ride data untouched
    with pytest.raises(VehicleError, match=r"^axles\.front\.tire_forces: missing"):
        require_handling_data(vehicle, "--input step-steer")
    with pytest.raises(VehicleError, match="needs a full vehicle"):
        require_handling_data(load_vehicle(), "--input step-steer")
    # one table at a time
    data["axles"]["front"]["tire_forces"] = tomllib.loads(default_full_vehicle_text())[
        "axles"]["front"]["tire_forces"]
    with pytest.raises(VehicleError, match=r"^steering: missing"):
        require_handling_data(full_vehicle_from_dict(data))
    data["steering"] = {"ratio": 16, "ackermann": 0}
    with pytest.raises(VehicleError, match=r"^sprung\.yaw_inertia: missing"):
        require_handling_data(full_vehicle_from_dict(data))
    data["sprung"]["yaw_inertia"] = 3000
    with pytest.raises(VehicleError, match=r"^longitudinal: missing"):
        require_handling_data(full_vehicle_from_dict(data))


def test_tire_forces_on_one_axle_only(tmp_path):
    data = tomllib.loads(default_full_vehicle_text())
    rear = dict(data["axles"]["front"])
    del rear["tire_forces"]
    rear["corners"] = {"right": dict(rear["corners"]["right"], spring_rate="47000 N/m")}
    data["axles"]["rear"] = rear
    with pytest.raises(VehicleError, match=r"^axles\.rear\.tire_forces: missing"):
        full_vehicle_from_dict(data)


BAD = [
    ("ratio_zero", ("ratio = 16.0", "ratio = 0"), "steering.ratio"),
    ("ratio_negative", ("ratio = 16.0", "ratio = -16"), "steering.ratio"),
    ("ackermann_above_one", ("ackermann = 0.0", "ackermann = 1.5"), "steering.ackermann"),
    ("steering_unknown_key", ("ratio = 16.0", "ratio = 16.0\ngain = 2"), "steering"),
    ("bump_steer_wrong_unit", ("# bump_steer_front = \"0 deg/m\"", 'bump_steer_front = "1 deg"'),
     "steering.bump_steer_front"),
    ("c_alpha_zero", ('C_alpha = "34700 N/rad"', 'C_alpha = "0 N/rad"'),
     "axles.front.tire_forces.C_alpha"),
    ("c_alpha_negative", ('C_alpha = "34700 N/rad"', "C_alpha = -34700"),
     "axles.front.tire_forces.C_alpha"),
    ("c_alpha_wrong_unit", ('C_alpha = "34700 N/rad"', 'C_alpha = "34700 N/m"'),
     "axles.front.tire_forces.C_alpha"),
    ("c_gamma_negative", ('C_gamma = "3470 N/rad"', "C_gamma = -1"),
     "axles.front.tire_forces.C_gamma"),
    ("mu_zero", ("mu = 1.05 ", "mu = 0.0 "), "axles.front.tire_forces.mu"),
    ("sigma_negative", ('sigma_y = "C_alpha/K_tl"', 'sigma_y = "-0.4 m"'),
     "axles.front.tire_forces.sigma_y"),
    ("sigma_other_rule", ('sigma_y = "C_alpha/K_tl"', 'sigma_y = "C_alpha/K_t"'),
     "axles.front.tire_forces.sigma_y"),
    ("load_sensitive_text", ("load_sensitive = true", 'load_sensitive = "no"'),
     "axles.front.tire_forces.load_sensitive"),
    ("tire_unknown_key", ("load_sensitive = true", "load_sensitive = true\nC_kappa = 1e5"),
     "axles.front.tire_forces"),
    ("tire_missing_key", ('C_gamma = "3470 N/rad"', ""), "axles.front.tire_forces"),
    ("tire_unknown_model", ('model = "linear"   ', 'model = "brush"    '),
     "axles.front.tire_forces.model"),
    # a Magic Formula tire with the linear tire's keys: the unknown keys named with the table
    ("linear_keys_on_magic_formula",
     ('model = "linear"                       # "linear" or "magic-formula"\n'
      'C_alpha = "34700 N/rad"',
      'model = "magic-formula"\nfile = "nowhere.tir"\nC_alpha = "34700 N/rad"'),
     "axles.front.tire_forces: unknown key(s) C_alpha,"),
    ("brake_balance", ("brake_balance_front = 0.65", "brake_balance_front = 1.65"),
     "longitudinal.brake_balance_front"),
    ("driven_axle", ('driven_axle = "front"', 'driven_axle = "middle"'),
     "longitudinal.driven_axle"),
    ("yaw_inertia", ('yaw_inertia = "3000 kg m^2"', 'yaw_inertia = "-3000 kg m^2"'),
     "sprung.yaw_inertia"),
    ("roll_yaw_product", ('roll_yaw_product = "0 kg m^2"', 'roll_yaw_product = "1300 kg m^2"'),
     "sprung.roll_yaw_product"),
    ("width_below_track", ('width = "1.80 m"', 'width = "1.2 m"'), "width"),
    ("top_unknown_table", ("[longitudinal]", "[handling]\nx = 1\n\n[longitudinal]"), "top level"),
]




@pytest.mark.parametrize("name, change, field", BAD, ids=[case[0] for case in BAD])
def test_bad_handling_tables(tmp_path, capsys, name, change, field):
    path = _write(tmp_path, _edit(*change), f"{name}.toml")
    with pytest.raises(VehicleError) as info:
        load_vehicle(path)
    message = str(info.value)
    assert "\n" not in message
    assert re.search(rf"{re.escape(str(path))}: {re.escape(field)}(:| \(|\.| )", message), message
    assert main(["info", "--vehicle", str(path)]) == 1
    assert field in one_error_line(capsys)


def test_magic_formula_file_errors(tmp_path):
    base = _edit('model = "linear"                       # "linear" or "magic-formula"\n'
                 'C_alpha = "34700 N/rad"                # cornering stiffness per tire at its '
                 'static load\n'
                 'C_gamma = "3470 N/rad"                 # camber stiffness per tire\n'
                 'mu = 1.05                              # friction coefficient (friction circle '
                 'mu F_z)\n', 'model = "magic-formula"\nfile = "FILE"\n')
    base = _edit('load_sensitive = true                  # true: stiffnesses proportional to F_z '
                 '/ static F_z\n', "", base)
    base = _edit(REAR_TIRES, "", base)          # the rear inherits the front's table
    # a path that does not exist
    path = _write(tmp_path, base.replace("FILE", "tires/missing.tir"))
    with pytest.raises(VehicleError, match=r"axles\.front\.tire_forces\.file: no such file"):
        load_vehicle(path)
    # a bare name that is neither a file nor a packaged tire
    path = _write(tmp_path, base.replace("FILE", "no_such_tire"))
    with pytest.raises(VehicleError, match=r"axles\.front\.tire_forces\.file: .*packaged"):
        load_vehicle(path)
    # a tire file the tire module refuses: missing a coefficient the formula needs
    text = PAC2002.read_text()
    broken = "\n".join(line for line in text.splitlines()
                       if not line.strip().upper().startswith("PCY1"))
    (tmp_path / "broken.tir").write_text(broken)
    path = _write(tmp_path, base.replace("FILE", "broken.tir"))
    with pytest.raises(VehicleError) as info:
        load_vehicle(path)
    assert "axles.front.tire_forces.file: " in str(info.value)
    assert "PCY1" in str(info.value) and "\n" not in str(info.value)


def test_init_full_writes_the_tables(tmp_path, capsys):
    out = tmp_path / "car.toml"
    assert main(["init", "--model", "full", str(out)]) == 0
    text = out.read_text()
    for table in ("[axles.front.tire_forces]", "[steering]", "[longitudinal]", "# [aero]"):
        assert table in text
    for words in ("C_alpha/K_tl", "N/rad", "Gillespie", "positive to\n# the RIGHT"):
        assert words in text
    vehicle = load_vehicle(out)
    require_handling_data(vehicle)
    assert vehicle.front.tire_forces.C_alpha == 34700.0 and vehicle.steering.ratio == 16.0


def test_info_prints_the_handling_data(tmp_path, capsys):
    import json

    assert main(["info", "--model", "full", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)["handling"]
    front = data["tire_forces"]["front"]
    static_front = (0.5 * M_S * B / (A + B) + M_U) * G
    assert front["static_tire_load_N"] == pytest.approx(static_front)
    assert front["cornering_coefficient_per_deg"] == pytest.approx(
        34700.0 * math.pi / 180.0 / static_front)
    assert data["steering"]["ratio"] == 16.0 and data["longitudinal"]["driven_axle"] == "front"
    assert data["yaw_inertia_kg_m2"] == 3000.0 and data["aero"] is None
    assert data["width_m"] == 1.80
    # a ride-only file: the tables shown as missing
    text = default_full_vehicle_text()
    text = text[:text.index("# Steering (HANDLING.md 3")]
    text = _edit('yaw_inertia = "3000 kg m^2"', "", text)
    text = _edit('width = "1.80 m"', "", text)
    start = text.index("[axles.front.tire_forces]")
    text = text[:start] + text[text.index("[axles.front.anti_roll_bar]"):]
    text = _edit(REAR_TIRES, "", text)
    path = _write(tmp_path, text)
    assert main(["info", "--vehicle", str(path)]) == 0
    out = capsys.readouterr().out
    assert "front tires: - (no tire_forces table" in out and "steering: -" in out
    assert "yaw inertia I_z -" in out
    with pytest.raises(ValueError, match="^width: the vehicle has no overall width"):
        steering.LaneChange.for_vehicle(load_vehicle(path))


def test_ride_data_unchanged_by_the_new_tables(full):
    # the new tables are data the ride model does not read: removing them changes nothing else
    data = tomllib.loads(default_full_vehicle_text())
    for key in ("steering", "longitudinal"):
        del data[key]
    del data["axles"]["front"]["tire_forces"]
    del data["axles"]["rear"]["tire_forces"]
    for key in ("yaw_inertia", "roll_yaw_product"):
        del data["sprung"][key]
    ride = full_vehicle_from_dict(data)
    for a, b in zip(ride.axles, full.axles):
        assert (a.left, a.right, a.anti_roll_bar, a.dampers, a.roll_centre) == \
            (b.left, b.right, b.anti_roll_bar, b.dampers, b.roll_centre)
    assert (ride.sprung.mass, ride.sprung.roll_inertia, ride.sprung.pitch_inertia,
            ride.sprung.cg, ride.sprung.a, ride.sprung.b) == \
        (full.sprung.mass, full.sprung.roll_inertia, full.sprung.pitch_inertia, full.sprung.cg,
         full.sprung.a, full.sprung.b)


# --- steering inputs ---------------------------------------------------------------------------

def _at(table, t):
    """The table's steering-wheel angle [deg] at ``t`` (linear interpolation, as the model)."""
    return math.degrees(float(np.interp(t, table[0], table[1])))


def _check_table(table, duration):
    assert table.dtype == np.float64 and table.shape[0] == 2
    assert table[0, 0] == 0.0 and table[0, -1] == pytest.approx(duration)
    assert np.all(np.diff(table[0]) > 0)


def test_ramp_steer():
    ramp = steering.RampSteer()
    assert ramp.steer_rate == 13.5 and ramp.speed == pytest.approx(80 / 3.6)
    assert ramp.speed_mode == "hold"
    table = ramp.steer_table(10.0)
    _check_table(table, 10.0)
    assert _at(table, 0.4) == 0.0
    assert _at(table, 0.5 + 4.0) == pytest.approx(13.5 * 4.0)
    stop = steering.RampSteer(steer_rate=-13.5, final_steer=-27.0)
    table = stop.steer_table(10.0)
    assert _at(table, 0.5 + 2.0) == pytest.approx(-27.0) and _at(table, 9.0) == pytest.approx(-27)


def test_step_steer_rate_and_amplitude():
    step = steering.StepSteer(steer=40.0)
    assert step.steer_rate == 400.0 and step.speed == pytest.approx(80 / 3.6)
    table = step.steer_table(3.0)
    _check_table(table, 3.0)
    assert _at(table, 0.5) == 0.0
    assert _at(table, 0.55) == pytest.approx(400.0 * 0.05)        # 400 deg/s
    assert _at(table, 0.6) == pytest.approx(40.0) and _at(table, 3.0) == pytest.approx(40.0)
    # ISO 7401: 10 %-90 % of the step within 0.15 s
    assert 0.8 * 40.0 / 400.0 <= 0.15
    assert steering.StepSteer(steer=-20.0).steer_table(2.0)[1, -1] == pytest.approx(
        math.radians(-20.0))


def test_sine_and_sweep():
    sine = steering.SineSteer(steer=10.0, frequency=0.5, cycles=2)
    table = sine.steer_table(8.0)
    _check_table(table, 8.0)
    for tau in (0.25, 0.5, 1.3, 3.0):
        assert _at(table, 0.5 + tau) == pytest.approx(10.0 * math.sin(math.pi * tau), abs=1e-3)
    assert _at(table, 0.5 + 4.0 + 0.7) == pytest.approx(0.0, abs=1e-9)   # after two cycles
    sweep = steering.SweepSteer(steer=5.0)
    assert (sweep.f_start, sweep.f_end) == (0.1, 3.0)
    for spacing in ("linear", "logarithmic"):
        s = sweep.replace(spacing=spacing)
        tau = np.linspace(0.0, s.sweep_time, 30001)
        f = np.gradient(s.phase(tau), tau) / (2 * np.pi)
        assert f[0] == pytest.approx(0.1, rel=1e-3) and f[-1] == pytest.approx(3.0, rel=1e-3)
        assert np.allclose(f[1:-1], s.frequency_at(tau[1:-1]), rtol=1e-4)
        table = s.steer_table(s.end_time + 2.0)
        _check_table(table, s.end_time + 2.0)
        assert np.max(np.abs(table[1])) == pytest.approx(math.radians(5.0), rel=1e-3)
        assert _at(table, s.end_time + 1.0) == 0.0
        # no jump at the end of the sweep: the last half-wave finishes at f_end
        step = np.max(np.abs(np.diff(table[1])))
        assert step <= 2 * np.pi * 3.0 * math.radians(5.0) * (1 / (3.0 * 200)) * 1.01


def test_sine_with_dwell_timing():
    swd = steering.SineWithDwell(steer=-120.0)     # counterclockwise (left) first, FMVSS 126
    assert swd.speed == pytest.approx(80 / 3.6) and swd.speed_mode == "coast"
    bos = swd.beginning_of_steer
    period = 1 / 0.7
    # FMVSS 126 S7.9: second peak at 3/4 of the period, 500 ms dwell, COS at one period + 0.5 s
    assert swd.dwell_start - bos == pytest.approx(0.75 * period) == pytest.approx(1.0714, abs=1e-4)
    assert swd.completion_of_steer - bos == pytest.approx(period + 0.5)
    assert swd.completion_of_steer - bos == pytest.approx(1.9286, abs=1e-4)
    assert swd.yaw_ratio_times == pytest.approx((swd.completion_of_steer + 1.0,
                                                 swd.completion_of_steer + 1.75))
    assert swd.displacement_time == pytest.approx(bos + 1.07)
    table = swd.steer_table(5.0)
    _check_table(table, 5.0)
    assert _at(table, bos + 0.25 * period) == pytest.approx(-120.0, abs=1e-2)   # first peak
    assert _at(table, bos + 0.5 * period) == pytest.approx(0.0, abs=0.1)
    for t in np.linspace(swd.dwell_start, swd.dwell_start + 0.5, 7):            # the dwell
        assert _at(table, t) == pytest.approx(120.0)
    tau = 0.1   # the last quarter: A sin(2 pi f (t - 0.5 s)) from the second peak to zero
    assert _at(table, swd.dwell_start + 0.5 + tau) == pytest.approx(
        -120.0 * math.sin(2 * math.pi * 0.7 * (0.75 * period + tau)),
        abs=120.0 * (math.pi / steering.SAMPLES_PER_CYCLE) ** 2 / 2)   # the sampling's bound
    assert _at(table, swd.completion_of_steer) == 0.0 and _at(table, 4.9) == 0.0


@pytest.mark.parametrize("A, expected_final, expected_count", [
    (20.0, 270.0, 25),     # 6.5 A = 130 < 270: 0.5 A steps up to 270 deg
    (40.0, 270.0, 12),     # 6.5 A = 260 < 270
    (44.0, 286.0, 11),     # 270 < 6.5 A <= 300: the last run at 6.5 A
    (50.0, 300.0, 10),     # 6.5 A = 325 > 300: the last run at 300 deg
])
def test_sine_with_dwell_amplitude_series(A, expected_final, expected_count):
    series = steering.SineWithDwell.amplitude_series(A)
    assert series[0] == pytest.approx(1.5 * A)
    assert series[-1] == pytest.approx(expected_final) and len(series) == expected_count
    assert np.allclose(np.diff(series[:-1]), 0.5 * A)
    assert series[-1] - series[-2] <= 0.5 * A + 1e-9


def test_fishhook_rates_amplitude_and_dwell():
    hook = steering.Fishhook(A=30.0)            # right first
    assert hook.speed == pytest.approx(50 * 0.44704) and hook.speed_mode == "coast"
    assert [round(v / 0.44704, 6) for v in np.array(
        steering.FISHHOOK_SPEEDS)] == [35, 40, 45, 50]
    assert hook.amplitude == pytest.approx(6.5 * 30.0)
    first = hook.steer_table(6.0)      # the first pass: the first steer held
    _check_table(first, 6.0)
    assert _at(first, 0.5 + 0.1) == pytest.approx(72.0)        # 720 deg/s
    assert hook.first_steer_end == pytest.approx(0.5 + 195.0 / 720.0)
    assert _at(first, 5.9) == pytest.approx(195.0)
    # a first-pass roll rate of known shape: right steer -> negative roll rate, peak 20 deg/s at
    # 0.4 s after BOS, r(tau) = -R (tau/tp) exp(1 - tau/tp)
    t = np.linspace(0.0, 6.0, 6001)
    tau = np.clip(t - 0.5, 0.0, None)
    peak, tp = math.radians(20.0), 0.4
    roll_rate = -peak * (tau / tp) * np.exp(1.0 - tau / tp)
    from scipy.optimize import brentq
    crossing = brentq(lambda x: peak * (x / tp) * math.exp(1 - x / tp) - math.radians(1.5),
                      tp, 10.0)
    dwell = hook.dwell_from_roll_rate(t, roll_rate)
    assert dwell == pytest.approx(0.5 + crossing - hook.first_steer_end, abs=1e-4)
    second = hook.with_dwell_from(t, roll_rate)
    assert second.dwell == dwell
    table = second.steer_table(12.0)
    counter = hook.first_steer_end + dwell
    assert _at(table, counter) == pytest.approx(195.0)
    assert _at(table, counter + 0.1) == pytest.approx(195.0 - 72.0)       # 720 deg/s back
    reached = counter + 390.0 / 720.0
    assert _at(table, reached) == pytest.approx(-195.0)
    assert _at(table, reached + 3.0) == pytest.approx(-195.0)             # held 3 s
    assert _at(table, 11.9) == pytest.approx(0.0)
    # a left fishhook reads the positive roll rate; no peak: an error naming roll_rate
    assert steering.Fishhook(A=-30.0).dwell_from_roll_rate(t, -roll_rate) == pytest.approx(dwell)
    with pytest.raises(ValueError, match="^roll_rate: no peak"):
        hook.dwell_from_roll_rate(t, -roll_rate)


@pytest.mark.parametrize("width", [1.8, 2.2])
def test_iso_3888_2_course(width):
    course = steering.LaneChange(width=width)
    assert course.speed_mode == "hold" and course.direction == "left"
    xs = course.section_starts
    assert np.allclose(np.diff(xs), [12.0, 13.5, 11.0, 12.5, 12.0]) and course.length == 61.0
    entry, side, exit_ = course.lanes()
    assert entry[3] - entry[2] == pytest.approx(1.1 * width + 0.25)
    assert side[3] - side[2] == pytest.approx(width + 1.0)
    assert exit_[3] - exit_[2] == pytest.approx(max(1.3 * width + 0.25, 3.0))
    assert (entry[0], entry[1], side[0], side[1], exit_[0], exit_[1]) == (0, 12, 25.5, 36.5, 49, 61)
    # the side lane 1 m to the left of the entry lane (Y positive right), the exit lane on the
    # entry lane's right edge
    assert entry[2] - side[3] == pytest.approx(1.0)
    assert exit_[3] == pytest.approx(entry[3])
    path = course.path_table()
    assert path.shape[0] == 2 and np.all(np.diff(path[0]) > 0)
    for (x0, x1, y0, y1), centre in zip(course.lanes(), course.lane_centres()):
        inside = (path[0] >= x0) & (path[0] <= x1)
        assert np.allclose(path[1][inside], centre) and centre == pytest.approx(0.5 * (y0 + y1))
    assert np.max(np.abs(np.diff(path[1]) / np.diff(path[0]))) < 0.6   # smooth, no jump
    mirrored = course.replace(direction="right")
    assert np.allclose(mirrored.path_table()[1], -path[1])
    cones = course.cones()
    assert cones.shape == (18, 2)
    assert np.allclose(course.steer_table(5.0), [[0.0, 5.0], [0.0, 0.0]])


@pytest.mark.parametrize("build, option", [
    (lambda: steering.StepSteer(steer=10.0, speed=0.0), "speed"),
    (lambda: steering.StepSteer(steer=0.0), "steer"),
    (lambda: steering.StepSteer(steer=10.0, steer_rate=-400.0), "steer_rate"),
    (lambda: steering.SineSteer(steer=10.0, frequency=0.0), "frequency"),
    (lambda: steering.SineSteer(steer=float("nan"), frequency=1.0), "steer"),
    (lambda: steering.SweepSteer(steer=5.0, f_start=3.0, f_end=1.0), "f_end"),
    (lambda: steering.SweepSteer(steer=5.0, spacing="octave"), "spacing"),
    (lambda: steering.SineWithDwell(steer=100.0, speed=-1.0), "speed"),
    (lambda: steering.Fishhook(A=30.0, speed=0.0), "speed"),
    (lambda: steering.Fishhook(A=30.0, dwell=-0.1), "dwell"),
    (lambda: steering.LaneChange(width=0.0), "width"),
    (lambda: steering.LaneChange(width=1.8, direction="up"), "direction"),
    (lambda: steering.RampSteer(steer_rate=13.5, final_steer=-10.0), "final_steer"),
    (lambda: steering.StepSteer(steer=10.0).steer_table(0.0), "duration"),
    (lambda: steering.steering_input("step-steer"), "steer"),
    (lambda: steering.steering_input("sine-steer", steer=5.0), "frequency"),
    (lambda: steering.steering_input("step-steer", steer=5.0, speed=0.0), "speed"),
    (lambda: steering.steering_input("step-steer", steer=5.0, frequency=1.0), "frequency"),
    (lambda: steering.steering_input("slalom"), "input"),
])
def test_bad_steering_arguments(build, option):
    with pytest.raises(ValueError) as info:
        build()
    assert str(info.value).startswith(f"{option}:") and "\n" not in str(info.value)


def test_steering_input_from_options():
    assert steering.steering_input("step-steer", steer=30.0, steer_rate=200.0, speed=20.0) == \
        steering.StepSteer(steer=30.0, steer_rate=200.0, speed=20.0)
    assert steering.steering_input("fishhook", steer=25.0) == steering.Fishhook(A=25.0)
    assert steering.steering_input("sine-dwell", steer=90.0).speed_mode == "coast"
    ramp = steering.steering_input("ramp-steer", steer=-60.0)
    assert ramp.steer_rate == -13.5 and ramp.final_steer == -60.0
    assert set(steering.INPUTS) == {"ramp-steer", "step-steer", "sine-steer", "sweep-steer",
                                    "sine-dwell", "fishhook", "lane-change", "steer-table"}


# --- steer tables (CSV) ---------------------------------------------------------------------------

def test_read_steer_table(tmp_path):
    path = tmp_path / "steer.csv"
    path.write_text("# a measured run\ntime_s,delta_sw_deg,speed_m_s\n0,0,20\n1,10,19.5\n"
                    "2.5,-5,19\n")
    table = steering.read_steer_table(path)
    assert table.speed_mode == "hold" and table.speed == 20.0
    out = table.steer_table(4.0)
    _check_table(out, 4.0)
    assert _at(out, 0.5) == pytest.approx(5.0) and _at(out, 3.5) == pytest.approx(-5.0)
    assert np.allclose(table.speed_table(4.0)[1], [20.0, 19.5, 19.0, 19.0])
    assert np.array_equal(table.demand_table(4.0), table.speed_table(4.0))
    held = tmp_path / "held.csv"
    held.write_text("t,steer_deg\n0.5,0\n1.0,20\n")
    table = steering.steering_input("steer-table", table=held, speed=25.0)
    assert table.speed_mode == "hold" and table.speed == 25.0
    assert table.demand_table(2.0) is None
    assert _at(table.steer_table(2.0), 0.2) == 0.0
    ax = tmp_path / "ax.csv"
    ax.write_text("t,steer,a_x\n0,0,0\n1,5,-3\n")
    table = steering.read_steer_table(ax, speed=20.0)
    assert table.speed_mode == "a_x"
    assert np.allclose(table.demand_table(1.0), [[0.0, 1.0], [0.0, -3.0]])
    assert steering.StepSteer(steer=10.0).demand_table(2.0) is None


@pytest.mark.parametrize("text, speed, match", [
    ("t,steer_deg\n0,0\n1,5\n1,6\n", 20.0, r"row 4, column 't': times not increasing"),
    ("t,steer_deg\n0,0\n2,5\n1,6\n", 20.0, r"row 4, column 't': times not increasing"),
    ("t,steer_deg\n0,0\n1,nan\n", 20.0, r"row 3, column 'steer_deg': must be finite"),
    ("t,steer_deg\n0,0\n1,abc\n", 20.0, r"row 3, column 'steer_deg': 'abc' is not a number"),
    ("t,angle\n0,0\n1,5\n", 20.0, r"no steering-wheel angle column"),
    ("steer_deg\n0\n5\n", 20.0, r"no time column"),
    ("t,steer_deg\n0,0\n1\n", 20.0, r"row 3: column 'steer_deg' missing"),
    ("t,steer_deg,speed,a_x\n0,0,20,0\n1,5,20,0\n", None, r"both a speed and an a_x column"),
    ("t,steer_deg,speed\n0,0,20\n1,5,0\n", None, r"row 3, column 'speed': speed must be > 0"),
    ("t,steer_deg\n0,0\n1,5\n", None, r"^speed: required"),
    ("t,steer_deg\n0,0\n", 20.0, r"at least two samples"),
    ("", 20.0, r"empty"),
])
def test_steer_table_errors(tmp_path, text, speed, match):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=match) as info:
        steering.read_steer_table(path, speed=speed)
    assert "\n" not in str(info.value)
    with pytest.raises(ValueError, match="no such file"):
        steering.read_steer_table(tmp_path / "missing.csv", speed=20.0)
