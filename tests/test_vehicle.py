"""Vehicle files: the default vehicle, MODEL.md 3.2 check values, units, validation, mirroring."""
from __future__ import annotations

import dataclasses

import math
import re
import tomllib

import numpy as np
import pytest

import rollplane
from rollplane import kinematics as kin
from rollplane.models import halfcar as model
from rollplane.vehicle import VehicleError, default_vehicle_text, load_vehicle, vehicle_from_dict


def _data():
    return tomllib.loads(default_vehicle_text())


def _load(data, tmp_path, name="v.toml"):
    """Write a parsed structure back as TOML (small writer for the shapes used here) and load it."""
    path = tmp_path / name
    path.write_text(_to_toml(data))
    return load_vehicle(path)


def _to_toml(data, prefix=""):
    lines, tables = [], []
    for key, value in data.items():
        qkey = f'"{key}"' if not re.fullmatch(r"[A-Za-z0-9_]+", key) else key
        if isinstance(value, dict):
            tables.append((f"{prefix}{qkey}", value))
        else:
            lines.append(f"{qkey} = {_value(value)}")
    out = "\n".join(lines) + "\n"
    for name, table in tables:
        out += f"\n[{name}]\n" + _to_toml(table, prefix=f"{name}.")
    return out


def _value(value):
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and math.isnan(value):
        return "nan"
    if isinstance(value, float) and math.isinf(value):
        return "inf" if value > 0 else "-inf"
    if isinstance(value, list):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    return repr(value)


# --- MODEL.md 3.2 check values (exact kinematics, chassis at rest) ---------------------------

def test_check_values_geometry(vehicle):
    data = model.derived_data(vehicle)
    assert data["roll_centre_height_m"] == pytest.approx(0.0532, rel=1e-3)
    assert data["l_MN_m"] == pytest.approx(0.26077, rel=1e-4)
    assert data["l_OP_m"] == pytest.approx(0.41512, rel=1e-4)
    assert data["motion_ratio"] == pytest.approx(0.738, rel=1e-3)


@pytest.mark.parametrize("travel, camber_deg, shift_mm", [(0.05, -1.011, -4.76), (-0.05, 0.497, -2.72)])
def test_check_values_camber_and_scrub(vehicle, travel, camber_deg, shift_mm):
    geo_right = model.side_geometries(vehicle)[1]
    out = kin.side_kinematics(geo_right, 0.0, 0.0, travel, 0.0, 0.0, 0.0, True)
    assert out[0] == kin.OK
    assert math.degrees(out[2]) == pytest.approx(camber_deg, rel=1e-3)
    assert (out[1] - geo_right[kin.GEO_C0Y]) * 1e3 == pytest.approx(shift_mm, rel=1e-3)


def test_static_equilibrium_check(vehicle):
    statics = model.static_equilibrium(vehicle)
    g = vehicle.gravity
    for side in (0, 1):
        corner = (vehicle.left, vehicle.right)[side]
        load = corner.tire.vertical_stiffness * statics.tire_deflection[side]
        assert load == pytest.approx((vehicle.sprung.mass / 2 + corner.unsprung_mass) * g,
                                     rel=1e-12)
    assert statics.tire_deflection[1] == pytest.approx(0.0236, abs=5e-5)


@pytest.mark.parametrize("preset", ["exact", "paper"])
def test_static_residual_below_1e_9_of_weight(vehicle, preset):
    mass, force, conv = model.system_matrices(vehicle, preset, np.zeros(8))
    weight = (vehicle.sprung.mass + vehicle.left.unsprung_mass + vehicle.right.unsprung_mass) \
        * vehicle.gravity
    assert np.max(np.abs(force - conv)) < 1e-9 * weight


def test_spring_free_length_is_derived_not_typed(vehicle):
    # free length = design length + preload / K_s, with preload from the equilibrium
    statics = model.static_equilibrium(vehicle)
    mr = statics.motion_ratio[1]
    preload = vehicle.sprung.mass * vehicle.gravity / 2 / mr  # hand formula for a symmetric car
    assert statics.spring_preload[1] == pytest.approx(preload, rel=1e-9)
    assert "free" not in default_vehicle_text().lower().replace("free length", "")


# --- loading, units, mirroring -------------------------------------------------------------

def test_default_vehicle_data_matches_table_1(vehicle):
    assert vehicle.sprung.mass == 878.76
    assert vehicle.right.tire.vertical_stiffness == 200e3
    assert vehicle.anti_roll_bar.stiffness == 560.0
    assert vehicle.dampers["linear"].parameters["coefficient"] == 3593.4
    assert vehicle.left.hard_points.wheel_centre == (-0.75, 0.35)


def test_units_are_converted(tmp_path):
    data = _data()
    data["corners"]["right"]["tire"]["vertical_stiffness"] = "200 N/mm"
    data["corners"]["right"]["hard_points"]["wheel_centre"] = ["750 mm", "350 mm"]
    v = _load(data, tmp_path)
    assert v.right.tire.vertical_stiffness == pytest.approx(200e3)
    assert v.right.hard_points.wheel_centre == pytest.approx((0.75, 0.35))


def test_left_side_given_makes_an_asymmetric_vehicle(tmp_path, vehicle):
    data = _data()
    left = {k: (dict(v) if isinstance(v, dict) else v) for k, v in data["corners"]["right"].items()}
    left["hard_points"] = {k: ([-v[0], v[1]] if isinstance(v, list) else v)
                           for k, v in left["hard_points"].items()}
    left["spring_rate"] = "45000 N/m"
    data["corners"]["left"] = left
    v = _load(data, tmp_path)
    assert v.left.spring_rate == 45000.0 and v.right.spring_rate == 38404.0
    statics = model.static_equilibrium(v)
    assert statics.spring_preload[0] == pytest.approx(statics.spring_preload[1], rel=1e-9)
    assert statics.spring_free_length[0] < statics.spring_free_length[1]  # stiffer: less sag


def test_off_centre_cg_loads_that_side(tmp_path):
    data = _data()
    data["sprung"]["cg"] = [0.05, 0.52]
    v = _load(data, tmp_path)
    statics = model.static_equilibrium(v)
    assert statics.tire_load[1] > statics.tire_load[0]
    total = sum(statics.tire_load)
    assert total == pytest.approx((v.sprung.mass + 2 * v.right.unsprung_mass) * v.gravity,
                                  rel=1e-12)
    _, force, conv = model.system_matrices(v, "exact", np.zeros(8))
    assert np.max(np.abs(force - conv)) < 1e-9 * total


# --- rejected input, each naming the field ------------------------------------------------------

def _mutate(path, value):
    data = _data()
    node = data
    for key in path[:-1]:
        node = node[key]
    if value is KeyError:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return data


BAD = [
    (("sprung", "masss"), 1.0, "masss"),                                    # unknown key
    (("sprung", "mass"), KeyError, "mass"),                                 # missing key
    (("sprung", "mass"), -878.0, "sprung.mass"),                            # non-positive
    (("sprung", "mass"), "878 m", "sprung.mass"),                           # wrong unit
    (("corners", "right", "spring_rate"), 0.0, "corners.right.spring_rate"),
    (("corners", "right", "tire", "vertical_stiffness"), float("nan"),
     "corners.right.tire.vertical_stiffness"),                              # NaN
    (("corners", "right", "tire", "radius"), float("inf"), "corners.right.tire.radius"),
    (("corners", "right", "unsprung_mass"), "42 kg m^2", "corners.right.unsprung_mass"),
    (("sprung", "cg"), [0.0, -0.1], "sprung.cg"),                           # CG underground
    (("sprung", "cg"), [0.9, 0.52], "sprung.cg"),                           # CG outside track
    (("sprung", "roll_centre"), [0.0, 0.7], "sprung.roll_centre"),          # Rc above CG
    (("corners", "right", "hard_points", "upper_arm_pivot"), [0.68, 0.5605],
     "corners.right.hard_points"),                                          # arm of no length
    (("corners", "right", "hard_points", "strut_lower_mount_ratio"), 1.5,
     "strut_lower_mount_ratio"),
    (("corners", "right", "hard_points", "wheel_centre"), [0.75, 0.30], "wheel_centre"),
    (("dampers", "linear", "type"), "magic", "dampers.linear.type"),
    (("dampers", "bilinear_0.1_5", "rho"), -5.0, "dampers.bilinear_0.1_5.rho"),
    (("damper",), "nonexistent", "damper"),
]


@pytest.mark.parametrize("path, value, field", BAD, ids=[b[2] + str(i) for i, b in enumerate(BAD)])
def test_bad_vehicle_is_rejected_naming_the_field(tmp_path, path, value, field):
    with pytest.raises(VehicleError, match=re.escape(field)):
        _load(_mutate(path, value), tmp_path)


def test_linkage_that_cannot_assemble_is_rejected(tmp_path):
    # a very short upper arm that reaches a dead point within the required +/-50 mm of travel
    data = _mutate(("corners", "right", "hard_points", "upper_arm_pivot"), [0.66, 0.53])
    with pytest.raises(VehicleError, match=r"corners\.right\.hard_points.*cannot assemble.*mm"):
        _load(data, tmp_path)


def test_unreadable_and_invalid_toml(tmp_path):
    with pytest.raises(VehicleError, match="cannot read"):
        load_vehicle(tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("name = \n")
    with pytest.raises(VehicleError, match="not valid TOML"):
        load_vehicle(bad)


def test_vehicle_is_frozen(vehicle):
    with pytest.raises(dataclasses.FrozenInstanceError):
        vehicle.gravity = 1.0


def test_with_damper_by_name_and_object(vehicle):
    assert vehicle.with_damper("bilinear_0.1_5").corner_damper("left").label == "bilinear_0.1_5"
    with pytest.raises(VehicleError, match="unknown damper"):
        vehicle.with_damper("nope")
    d = rollplane.damper.bilinear(0.3, 3.0, vehicle.critical_damping)
    assert vehicle.with_damper(d).corner_damper("right") is d


def test_dict_loading_rejects_unknown_top_level_key():
    data = _data()
    data["colour"] = "red"
    with pytest.raises(VehicleError, match="colour"):
        vehicle_from_dict(data)


def test_bump_stop_clearance_is_optional_and_sets_the_travel_limit(tmp_path):
    from rollplane import measures

    data = _data()
    data["corners"]["right"]["bump_stop_clearance"] = "60 mm"
    v = _load(data, tmp_path)
    assert v.right.bump_stop_clearance == pytest.approx(0.06)
    assert v.left.bump_stop_clearance == pytest.approx(0.06)  # mirrored
    r = rollplane.simulate(v, input="bump", speed=5.0, duration=1.0)
    travel = measures.travel_measures(r, v, lead_in_s=0.0)
    assert travel["travel_limit_m"] == pytest.approx(0.06)
    assert travel["travel_max_over_limit"] == pytest.approx(travel["travel_max_m"] / 0.06)
    data["corners"]["right"]["bump_stop_clearance"] = -0.01
    with pytest.raises(VehicleError, match="bump_stop_clearance"):
        _load(data, tmp_path, "bad.toml")
