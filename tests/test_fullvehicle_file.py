"""Full-vehicle files (FULLCAR.md 4): the default full vehicle, ``same_as`` axles, validation with
field names, ``full_from_half`` and ``rollplane init --model full``.

Expected values are FULLCAR.md 4 and MODEL.md 3.1-3.3 numbers, written here independently of the
packaged file.
"""
from __future__ import annotations

import copy
import dataclasses
import re
import tomllib

import pytest

import rollplane.vehicle
from rollplane import damper as damper_mod
from rollplane.cli import main
from rollplane.vehicle import (Axle, FullSprung, FullVehicle, Vehicle, VehicleError,
                               default_full_vehicle_text, default_vehicle_text, full_from_half,
                               full_vehicle_from_dict, full_vehicle_to_toml, load_full_vehicle,
                               load_vehicle)

from cli_errors import one_error_line

# MODEL.md 3.2, right side [y, z] m
HARD_POINTS = {"wheel_centre": (0.750, 0.350), "upper_ball_joint": (0.680, 0.560),
               "lower_ball_joint": (0.715, 0.180), "upper_arm_pivot": (0.420, 0.540),
               "lower_arm_pivot": (0.300, 0.190), "strut_upper_mount": (0.560, 0.700),
               "arb_chassis_mount": (0.450, 0.300)}


@pytest.fixture(scope="module")
def full():
    return load_vehicle(model="full")


@pytest.fixture(scope="module")
def half():
    return load_vehicle()


def _text_without_rear_same_as():
    """The default full file with the rear axle written out as a copy of the front tables (its
    spring and tire stiffnesses its own)."""
    data = tomllib.loads(default_full_vehicle_text())
    rear = copy.deepcopy(data["axles"]["front"])
    rear["corners"]["right"]["spring_rate"] = "47 kN/m"
    rear["tire_forces"].update(C_alpha="46000 N/rad", C_gamma="4600 N/rad")
    data["axles"]["rear"] = rear
    return data


# --- the default full vehicle (FULLCAR.md 4) -------------------------------------------------

def test_default_full_vehicle_values(full):
    assert isinstance(full, FullVehicle) and full.model == "full" and FullVehicle.model == "full"
    assert Vehicle.model == "half" and load_vehicle().model == "half"
    assert load_full_vehicle() == full
    s = full.sprung
    assert isinstance(s, FullSprung)
    assert (s.mass, s.roll_inertia, s.pitch_inertia) == pytest.approx((1757.5, 494.0, 2700.0))
    assert (s.a, s.b, s.wheelbase, full.wheelbase) == pytest.approx((1.25, 1.45, 2.70, 2.70))
    assert s.cg == pytest.approx((0.0, 0.520))
    assert full.gravity == pytest.approx(9.81)
    assert full.axles == (full.front, full.rear)
    assert (full.axle("front"), full.axle("rear")) == (full.front, full.rear)
    assert (full.front.x, full.rear.x) == pytest.approx((1.25, -1.45))
    assert full.total_mass == pytest.approx(1757.5 + 4 * 42.27)
    for axle, spring_rate in ((full.front, 41000.0), (full.rear, 47000.0)):
        assert isinstance(axle, Axle)
        assert axle.critical_damping == pytest.approx(12800.0)
        assert axle.anti_roll_bar.stiffness == pytest.approx(560.0)
        assert axle.anti_roll_bar.lever_length == pytest.approx(0.15)
        assert axle.damper == "linear" and axle.roll_centre_override is None
        for side, sign in (("left", -1.0), ("right", 1.0)):
            corner = axle.corner(side)
            assert corner.spring_rate == pytest.approx(spring_rate)
            assert (corner.unsprung_mass, corner.unsprung_roll_inertia) == \
                pytest.approx((42.27, 1.86))
            tire = corner.tire
            assert (tire.vertical_stiffness, tire.vertical_damping, tire.lateral_stiffness,
                    tire.radius) == pytest.approx((200e3, 352.27, 100e3, 0.35))
            for name, (y, z) in HARD_POINTS.items():
                assert getattr(corner.hard_points, name) == pytest.approx((sign * y, z))
            assert corner.hard_points.strut_lower_mount_ratio == pytest.approx(0.75)
            assert corner.hard_points.arb_link_ratio == pytest.approx(0.60)
        # MODEL.md 3.3 with this axle's C_crit: linear 0.3 C_crit; bilinear C_c = zeta_c C_crit
        assert axle.corner_damper("right").force_at(1.0) == pytest.approx(0.3 * 12800.0)
        assert axle.dampers["linear"].force_at(-1.0) == pytest.approx(-3840.0)
        for name, zeta_c, rho in (("bilinear_0.2_2", 0.2, 2.0), ("bilinear_0.1_5", 0.1, 5.0)):
            curve = axle.dampers[name]
            assert curve.force_at(1.0) == pytest.approx(zeta_c * 12800.0)
            assert curve.force_at(-1.0) == pytest.approx(-rho * zeta_c * 12800.0)
            assert curve.equivalent_linear() == pytest.approx(3840.0)
        # the kinematic roll centre of the MODEL.md 3.2 geometry (check value 0.0532 m)
        assert axle.roll_centre[1] == pytest.approx(0.0532, rel=1e-3)
        assert axle.half_track == pytest.approx(0.75)


def test_default_full_file_shows_same_as():
    data = tomllib.loads(default_full_vehicle_text())
    assert data["model"] == "full"
    assert data["axles"]["rear"] == {"same_as": "front",
                                     "tire_forces": {"C_alpha": "46000 N/rad",
                                                     "C_gamma": "4600 N/rad"},
                                     "corners": {"right": {"spring_rate": "47000 N/m"}}}


def test_same_as_override_and_explicit_rear_table_agree(full):
    front, rear = full.front, full.rear
    as_front = dataclasses.replace(
        rear, name="front", x=front.x,
        left=dataclasses.replace(rear.left, spring_rate=41000.0),
        right=dataclasses.replace(rear.right, spring_rate=41000.0),
        tire_forces=front.tire_forces)
    # everything but the spring rate, the tires' stiffnesses (and station) as the front
    assert as_front == front
    explicit = full_vehicle_from_dict(_text_without_rear_same_as(), "explicit")
    assert explicit == full
    assert explicit.rear.dampers == full.rear.dampers


def test_same_as_deep_merge(tmp_path, full):
    text = default_full_vehicle_text() + """
[axles.rear.corners.right.tire]
vertical_stiffness = "250 kN/m"

[axles.rear.anti_roll_bar]
stiffness = "0 N m/rad"

[axles.rear.dampers.linear]
type = "linear"
coefficient = "4000 N s/m"
"""
    text = text.replace('[axles.rear]\nsame_as = "front"',
                        '[axles.rear]\nsame_as = "front"\nroll_centre = [0.0, 0.10]\n'
                        'critical_damping = "14000 N s/m"')
    path = tmp_path / "merged.toml"
    path.write_text(text)
    rear = load_vehicle(path).rear
    front = full.front
    assert rear.right.tire.vertical_stiffness == pytest.approx(250e3)
    assert rear.right.tire.radius == front.right.tire.radius      # merged, not replaced
    assert rear.right.tire.lateral_stiffness == front.right.tire.lateral_stiffness
    assert rear.right.hard_points == front.right.hard_points
    assert rear.anti_roll_bar.stiffness == 0.0
    assert rear.anti_roll_bar.lever_length == front.anti_roll_bar.lever_length
    assert rear.dampers["linear"].force_at(1.0) == pytest.approx(4000.0)
    assert set(rear.dampers) == set(front.dampers)
    assert rear.roll_centre == pytest.approx((0.0, 0.10))
    # bilinear dampers are rebuilt with the rear axle's own C_crit
    assert rear.critical_damping == pytest.approx(14000.0)
    assert rear.dampers["bilinear_0.1_5"].force_at(1.0) == pytest.approx(0.1 * 14000.0)
    assert front.dampers["bilinear_0.1_5"].force_at(1.0) == pytest.approx(0.1 * 12800.0)


def test_wheelbase_and_one_station(tmp_path, full):
    for stations in ('wheelbase = "2700 mm"\nx_to_front_axle = "1.25 m"',
                     'wheelbase = 2.7\nx_to_rear_axle = 1.45',
                     'wheelbase = 2.7\nx_to_front_axle = 1.25\nx_to_rear_axle = 1.45'):
        path = tmp_path / "stations.toml"
        path.write_text(_replace_stations(stations))
        vehicle = load_vehicle(path)
        assert (vehicle.sprung.a, vehicle.sprung.b) == pytest.approx((1.25, 1.45), abs=1e-12)


def _replace_stations(stations):
    text = default_full_vehicle_text()
    return re.sub(r'x_to_front_axle = "1.25 m".*\nx_to_rear_axle = "1.45 m".*\n', stations + "\n",
                  text)


def test_half_car_model_key(tmp_path, half):
    path = tmp_path / "half.toml"
    path.write_text('model = "half"\n' + default_vehicle_text())
    assert load_vehicle(path).replace(source="default") == half
    assert load_vehicle(path, model="half").replace(source="default") == half
    with pytest.raises(VehicleError, match=r"model: the file describes a half vehicle"):
        load_vehicle(path, model="full")
    with pytest.raises(VehicleError, match=r"^model:"):
        load_vehicle(model="quarter")


def test_with_damper_and_replace(full):
    both = full.with_damper("bilinear_0.1_5")
    assert both.front.damper == both.rear.damper == "bilinear_0.1_5"
    rear_only = full.with_damper(damper_mod.linear(5000.0, label="c5000"), axle="rear")
    assert rear_only.front == full.front
    assert rear_only.rear.corner_damper("left").force_at(1.0) == pytest.approx(5000.0)
    with pytest.raises(VehicleError, match=r"axles\.front\.damper"):
        full.with_damper("nope")
    with pytest.raises(VehicleError, match=r"sprung\.pitch_inertia"):
        full.replace(sprung=dataclasses.replace(full.sprung, pitch_inertia=-1.0))
    with pytest.raises(VehicleError, match=r"axles\.rear\.x"):
        full.replace(sprung=dataclasses.replace(full.sprung, b=1.0))


# --- full_from_half -------------------------------------------------------------------------

def test_full_from_half_doubles_mass_and_keeps_the_axle(half):
    override = half.replace(sprung=dataclasses.replace(half.sprung, roll_centre=(0.0, 0.08)))
    for source in (half, override.with_damper("bilinear_0.2_2")):
        built = full_from_half(source, wheelbase=2.7, a=1.25, pitch_inertia=2700.0)
        assert built.sprung.mass == pytest.approx(2 * 878.76)
        assert built.sprung.roll_inertia == pytest.approx(2 * 247.0)
        assert built.sprung.pitch_inertia == pytest.approx(2700.0)
        assert built.sprung.cg == source.sprung.cg
        assert (built.sprung.a, built.sprung.b) == pytest.approx((1.25, 1.45))
        assert (built.front.x, built.rear.x) == pytest.approx((1.25, -1.45))
        for axle in built.axles:
            assert (axle.left, axle.right) == (source.left, source.right)
            assert axle.anti_roll_bar == source.anti_roll_bar
            assert axle.critical_damping == source.critical_damping
            assert axle.damper == source.damper
            assert dict(axle.dampers) == dict(source.dampers)
            assert axle.roll_centre_override == source.sprung.roll_centre
            assert axle.roll_centre == pytest.approx(source.roll_centre)
    mid = full_from_half(half, wheelbase=3.0, a=1.5, pitch_inertia=1.0)   # FULLCAR.md 7.1 setup
    assert mid.sprung.a == mid.sprung.b == 1.5
    for a in (0.0, 2.7, 3.0, -1.0):
        with pytest.raises(VehicleError, match=r"^a:"):
            full_from_half(half, wheelbase=2.7, a=a, pitch_inertia=2700.0)
    with pytest.raises(VehicleError, match=r"^pitch_inertia:"):
        full_from_half(half, wheelbase=2.7, a=1.0, pitch_inertia=-5.0)


# --- rollplane init --model full ------------------------------------------------------------

def test_init_full_writes_the_commented_default(tmp_path, capsys, full):
    path = tmp_path / "full.toml"
    assert main(["init", "--model", "full", str(path)]) == 0
    assert path.read_text() == default_full_vehicle_text()
    assert "# I_y" in path.read_text()
    assert load_vehicle(path) == full


def _asymmetric_half_file(tmp_path):
    """A half-car exercising the writer: left corner given, corner damper, bump stop, roll-centre
    override, multistage and tabulated dampers, values with units."""
    text = default_vehicle_text()
    right = text[text.index("[corners.right]"):text.index("# Dampers that")]
    left = right.replace("corners.right", "corners.left")
    left = re.sub(r"\[(0\.\d+), ", r"[-\1, ", left).replace('"38404 N/m"', '"39 kN/m"')
    text = text.replace("# Dampers that", left + "\n# Dampers that")
    text = text.replace("# roll_centre = [0.0, 0.0532]", "roll_centre = [0.0, 0.06]")
    text = text.replace('# bump_stop_clearance = "80 mm"', 'bump_stop_clearance = "80 mm"', 1)
    text = text.replace('# damper = "linear"', 'damper = "bilinear_0.1_5"', 1)
    text += """
[dampers.blowoff]
type = "multistage"
compression_low = 3000
compression_knee = "0.13 m/s"
compression_high = 800
rebound_low = 6000
rebound_knee = 0.2
rebound_high = 1500

[dampers.measured]
type = "tabulated"
velocity = [-0.5, -0.1, 0.1, 0.5]
force = [-2500, -700, 300, 1100]
"""
    path = tmp_path / "asym_half.toml"
    path.write_text(text)
    return path


def test_init_from_half_round_trip(tmp_path, capsys, half):
    for half_path in (tmp_path / "half.toml", _asymmetric_half_file(tmp_path)):
        if not half_path.exists():
            half_path.write_text(default_vehicle_text())
        source = load_vehicle(half_path)
        out = tmp_path / f"full_of_{half_path.stem}.toml"
        assert main(["init", "--model", "full", "--from-half", str(half_path), "--wheelbase", "2.7",
                     "--a", "1250 mm", "--pitch-inertia", "2700", str(out)]) == 0
        written = load_vehicle(out)
        # init takes the default car's handling tables and I_x + I_y as the yaw inertia
        assert written == full_from_half(source, wheelbase=2.7, a=1.25, pitch_inertia=2700.0,
                                         handling="default",
                                         yaw_inertia=2 * source.sprung.roll_inertia + 2700.0)
        assert written.rear.left == source.left and written.front.right == source.right
        assert dict(written.rear.dampers) == dict(source.dampers)
        assert written.sprung.mass == pytest.approx(2 * 878.76)
    asym = load_vehicle(out)
    assert asym.front.left.spring_rate == pytest.approx(39e3)
    assert asym.front.right.damper == "bilinear_0.1_5"
    assert asym.front.right.bump_stop_clearance == pytest.approx(0.080)
    assert asym.rear.roll_centre == pytest.approx((0.0, 0.06))
    # the writer itself: the default full vehicle reads back equal
    assert full_vehicle_from_dict(tomllib.loads(full_vehicle_to_toml(load_full_vehicle()))) == \
        load_full_vehicle()


# --- bad input: one line naming the field or option, exit 1, nothing written -----------------

BAD_FILES = [
    ("cg_behind_rear_axle", ('x_to_front_axle = "1.25 m"', 'x_to_front_axle = "-0.10 m"'),
     "sprung.x_to_front_axle"),
    ("cg_ahead_of_front_axle", ('x_to_rear_axle = "1.45 m"', 'x_to_rear_axle = "-1.45 m"'),
     "sprung.x_to_rear_axle"),
    ("negative_pitch_inertia", ('pitch_inertia = "2700 kg m^2"', 'pitch_inertia = "-2700 kg m^2"'),
     "sprung.pitch_inertia"),
    ("pitch_inertia_wrong_unit", ('pitch_inertia = "2700 kg m^2"', 'pitch_inertia = "2700 kg"'),
     "sprung.pitch_inertia"),
    ("same_as_nothing", ('same_as = "front"', 'same_as = "middle"'), "axles.rear.same_as"),
    ("same_as_itself", ('same_as = "front"', 'same_as = "rear"'), "axles.rear.same_as"),
    ("unknown_model", ('model = "full"', 'model = "quarter"'), "model"),
    ("rear_spring_negative", ('spring_rate = "47000 N/m"', 'spring_rate = "-47000 N/m"'),
     "axles.rear.corners.right.spring_rate"),
    ("rear_unknown_key", ('same_as = "front"', 'same_as = "front"\nspring = 1'), "axles.rear"),
    ("front_unknown_damper", ('damper = "linear"                      # damper of both',
                              'damper = "soft"  # damper of both'), "axles.front.damper"),
    ("front_hard_point", ("wheel_centre = [0.750, 0.350]", "wheel_centre = [0.750, 0.300]"),
     "axles.front.corners.right.hard_points.wheel_centre"),
    ("cg_below_roll_centre", ("cg = [0.000, 0.520]", "cg = [0.000, 0.040]"),
     "axles.front.roll_centre"),
    ("cg_outside_track", ("cg = [0.000, 0.520]", "cg = [0.900, 0.520]"), "sprung.cg"),
]




@pytest.mark.parametrize("name, change, field", BAD_FILES, ids=[case[0] for case in BAD_FILES])
def test_bad_full_vehicle_file(tmp_path, capsys, name, change, field):
    text = default_full_vehicle_text()
    assert change[0] in text
    path = tmp_path / f"{name}.toml"
    path.write_text(text.replace(change[0], change[1], 1))
    assert main(["info", "--vehicle", str(path)]) == 1
    line = one_error_line(capsys)
    assert re.search(rf"{re.escape(str(path))}: {re.escape(field)}(:| \()", line), line
    out = tmp_path / "from_bad.toml"   # the same file as the half of --from-half: nothing written
    assert main(["init", "--model", "full", "--from-half", str(path), "--wheelbase", "2.7", "--a",
                 "1.25", "--pitch-inertia", "2700", str(out)]) == 1
    assert "--from-half" in one_error_line(capsys) and not out.exists()


@pytest.mark.parametrize("stations, field", [
    ('wheelbase = "2.7 m"\nx_to_front_axle = "3.0 m"', "sprung.wheelbase"),
    ('wheelbase = "2.7 m"\nx_to_front_axle = 1.25\nx_to_rear_axle = 1.5', "sprung.wheelbase"),
    ('wheelbase = "-2.7 m"\nx_to_rear_axle = 1.0', "sprung.wheelbase"),
    ('x_to_front_axle = 1.25', "sprung"),
])
def test_bad_stations(tmp_path, capsys, stations, field):
    path = tmp_path / "stations.toml"
    path.write_text(_replace_stations(stations))
    assert main(["info", "--vehicle", str(path)]) == 1
    assert f"{path}: {field}:" in one_error_line(capsys)


def test_missing_rear_axle(tmp_path, capsys):
    text = default_full_vehicle_text()
    path = tmp_path / "no_rear.toml"
    path.write_text(text[:text.index("[axles.rear]")])
    assert main(["info", "--vehicle", str(path)]) == 1
    assert f"{path}: axles.rear:" in one_error_line(capsys)


@pytest.mark.parametrize("options, option", [
    (["--wheelbase", "2.7"], "--wheelbase"),
    (["--from-half", "HALF"], "--from-half"),
    (["--model", "full", "--wheelbase", "2.7"], "--wheelbase"),
    (["--model", "full", "--from-half", "HALF", "--wheelbase", "2.7", "--a", "1.25"],
     "--pitch-inertia"),
    (["--model", "full", "--from-half", "HALF", "--wheelbase", "2.7", "--a", "2.7",
      "--pitch-inertia", "2700"], "--a"),
    (["--model", "full", "--from-half", "HALF", "--wheelbase", "2.7", "--a", "1.25",
      "--pitch-inertia", "-2700"], "--pitch-inertia"),
    (["--model", "full", "--from-half", "HALF", "--wheelbase", "2.7 kg", "--a", "1.25",
      "--pitch-inertia", "2700"], "--wheelbase"),
    (["--model", "full", "--from-half", "FULL", "--wheelbase", "2.7", "--a", "1.25",
      "--pitch-inertia", "2700"], "--from-half"),
    (["--model", "quarter"], "--model"),
])
def test_init_bad_options(tmp_path, capsys, options, option):
    half_path, full_path = tmp_path / "half.toml", tmp_path / "full.toml"
    half_path.write_text(default_vehicle_text())
    full_path.write_text(default_full_vehicle_text())
    options = [str(half_path) if o == "HALF" else str(full_path) if o == "FULL" else o
               for o in options]
    out = tmp_path / "out.toml"
    assert main(["init", *options, str(out)]) == 1
    assert one_error_line(capsys).startswith(f"rollplane init: error: {option}:")
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["full.toml", "half.toml"]


def test_package_keeps_the_old_module_names():
    # the split of vehicle.py into a package keeps every name other modules use
    for name in ("Vehicle", "VehicleError", "load_vehicle", "default_vehicle_text",
                 "vehicle_from_dict", "read_toml", "kinematic_roll_centre", "validate", "Corner",
                 "Tire", "HardPoints", "Sprung", "AntiRollBar", "ASSEMBLY_CHECK_TRAVEL"):
        assert hasattr(rollplane.vehicle, name), name


def test_info_full_vehicle_static_loads(tmp_path, capsys):
    # FULLCAR.md 3: F_t = (m_s g b / L) / 2 + m_u g per front wheel, a/L for the rear
    import json

    path = tmp_path / "full.toml"
    path.write_text(default_full_vehicle_text())
    assert main(["info", "--vehicle", str(path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    g, m_s, m_u, a, b = 9.81, 1757.5, 42.27, 1.25, 1.45
    assert data["model"] == "full"
    assert data["total_mass_kg"] == pytest.approx(m_s + 4 * m_u)
    assert data["wheelbase_m"] == pytest.approx(2.70)
    for name, share in (("front", b), ("rear", a)):
        axle = data["axles"][name]
        expected = 0.5 * m_s * g * share / (a + b) + m_u * g
        assert axle["static_tire_load_N"] == pytest.approx(expected, rel=1e-9)
        assert axle["left"]["static_tire_load_N"] == pytest.approx(expected, rel=1e-9)
        assert axle["roll_centre_height_m"] == pytest.approx(0.0532, rel=1e-3)
        assert axle["motion_ratio"] == pytest.approx(0.738, rel=1e-3)
    # the stiffer rear spring carries less preload over a shorter free length (same strut length)
    front, rear = data["axles"]["front"], data["axles"]["rear"]
    assert rear["spring_free_length_m"] - rear["strut_length_design_m"] == pytest.approx(
        rear["spring_preload_N"] / 47000.0, rel=1e-9)
    assert front["spring_free_length_m"] - front["strut_length_design_m"] == pytest.approx(
        front["spring_preload_N"] / 41000.0, rel=1e-9)
    assert main(["info", "--vehicle", str(path)]) == 0
    text = capsys.readouterr().out
    assert "pitch inertia I_y" in text and "rear axle (x = -1.450 m" in text
