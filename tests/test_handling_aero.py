"""Aerodynamic drag and lift in the handling model (HANDLING.md 1; docs/handling.md,
"Aerodynamics").

The references are written here by hand: the closed-form speed of a body coasting against a
quadratic drag, ``u(t) = u_0 / (1 + k u_0 t / M)`` with ``k = 1/2 rho C_d A``; the whole car's
vertical and pitch balance of a steady straight run (the lift off the weight, the axle loads by
the lever rule of the lift areas and the drag's moment about the ground); and the invariant that
downforce raises the friction-limited lateral acceleration of a ramp steer.
"""
from __future__ import annotations

import re

import numpy as np
import pytest

import rollplane
from rollplane.cli import main
from rollplane.models import handling
from rollplane.steering import SteerTable
from rollplane.vehicle import (Aero, VehicleError, default_full_vehicle_text, load_vehicle,
                               validate_handling)

from cli_errors import one_error_line
from by_hand import static_axle_loads

G = 9.81
RHO = 1.2
CORNERS = ("FL", "FR", "RL", "RR")


@pytest.fixture(scope="module")
def full():
    return load_vehicle(model="full")


def _aero(drag=0.0, front=0.0, rear=0.0, rho=RHO, height=None):
    return Aero(drag_area=drag, lift_area_front=front, lift_area_rear=rear, air_density=rho,
                drag_height=height)


def _straight(speed, coast=False):
    """No steering: a table of zeros, the speed held, or coasting (an a_x demand of zero: no
    longitudinal tire force)."""
    return SteerTable(time=np.array([0.0, 100.0]), steer=np.zeros(2), speed=speed,
                      a_x_column=np.zeros(2) if coast else None)


def _static_axle_loads(vehicle):
    return static_axle_loads(vehicle, G)


def _tire_loads(row):
    return (row["F_zFL"] + row["F_zFR"], row["F_zRL"] + row["F_zRR"])


# --- drag ------------------------------------------------------------------------------------

def test_coasting_decelerates_by_the_drag(full):
    """A car coasting on a straight slows as ``M u_dot = -1/2 rho C_d A u^2`` (no rolling
    resistance in the model): the closed-form ``u(t)`` to 1e-6, ``a_x`` to 1 % at every
    sample."""
    drag_area, u0 = 0.7, 30.0
    car = full.replace(aero=_aero(drag=drag_area))
    result = rollplane.simulate(car, steering=_straight(u0, coast=True), duration=5.0,
                                output_rate=50)
    assert result.ok, result.message
    df = result.to_pandas()
    k = 0.5 * RHO * drag_area
    M = full.total_mass
    expected = u0 / (1.0 + k * u0 * df["t"].to_numpy() / M)
    assert df["u"].to_numpy() == pytest.approx(expected, rel=1e-6)
    assert df["u"].iloc[-1] < u0 - 0.9      # it does slow down: about 1 m/s in 5 s
    assert df["a_x"].to_numpy() == pytest.approx(-k * df["u"].to_numpy() ** 2 / M, rel=0.01)
    # coasting: no tire drives or brakes
    for c in CORNERS:
        assert np.all(df[f"F_x{c}"] == 0.0)


def test_held_speed_drive_overcomes_the_drag(full):
    """At a held speed the driven axle's longitudinal force equals the drag."""
    drag_area, speed = 0.7, 30.0
    car = full.replace(aero=_aero(drag=drag_area))
    result = rollplane.simulate(car, steering=_straight(speed), duration=4.0, output_rate=20)
    assert result.ok, result.message
    last = result.to_pandas().iloc[-1]
    assert last["u"] == pytest.approx(speed, rel=1e-9)
    drag = 0.5 * RHO * drag_area * last["u"] ** 2
    driven, other = (("FL", "FR"), ("RL", "RR"))[::1 if full.longitudinal.driven_axle == "front"
                                                     else -1]
    assert last[f"F_x{driven[0]}"] + last[f"F_x{driven[1]}"] == pytest.approx(drag, rel=1e-6)
    assert last[f"F_x{other[0]}"] == 0.0 and last[f"F_x{other[1]}"] == 0.0


# --- lift ------------------------------------------------------------------------------------

def test_lift_takes_its_share_off_each_axle(full):
    """A steady straight run at speed: the tires carry the weight less the lift (1e-6), each
    axle its static load less its own lift (1e-6 of the weight)."""
    lift_front, lift_rear, speed = 0.10, -0.30, 30.0      # a front lift, a rear downforce
    car = full.replace(aero=_aero(front=lift_front, rear=lift_rear))
    result = rollplane.simulate(car, steering=_straight(speed), duration=10.0, output_rate=10)
    assert result.ok, result.message
    last = result.to_pandas().iloc[-1]
    q = 0.5 * RHO * last["u"] ** 2
    weight = full.total_mass * G
    front, rear = _tire_loads(last)
    assert front + rear == pytest.approx(weight - q * (lift_front + lift_rear), rel=1e-6)
    static_front, static_rear = _static_axle_loads(full)
    assert front == pytest.approx(static_front - q * lift_front, abs=1e-6 * weight)
    assert rear == pytest.approx(static_rear - q * lift_rear, abs=1e-6 * weight)
    # the lift is worth checking: tens of newtons at 30 m/s
    assert abs(q * lift_rear) > 100.0


def test_a_run_at_speed_starts_in_the_aerodynamic_equilibrium(full):
    """The start is trimmed under the lift at the initial speed: from the first sample the tires
    carry the weight less the lift (1e-6) and the body does not move; the same run from the
    static equilibrium at rest (an explicit initial state) bounces."""
    lift_front, lift_rear, speed = 0.3, -1.3, 30.0
    car = full.replace(aero=_aero(drag=0.7, front=lift_front, rear=lift_rear))
    result = rollplane.simulate(car, steering=_straight(speed), duration=2.0, output_rate=50)
    assert result.ok, result.message
    df = result.to_pandas()
    q = 0.5 * RHO * df["u"].to_numpy() ** 2
    loads = sum(df[f"F_z{c}"].to_numpy() for c in CORNERS)
    weight = full.total_mass * G
    assert loads == pytest.approx(weight - q * (lift_front + lift_rear), rel=1e-6)
    assert np.ptp(df["z_s"]) < 1e-9 and np.ptp(df["pitch_deg"]) < 1e-7
    assert df["z_s"].iloc[0] < -1e-3      # the net downforce lowers the body by millimetres
    at_rest = np.zeros(handling.N_STATE)   # the static equilibrium at rest, rolling at speed
    at_rest[handling.X_U] = speed
    bounced = rollplane.simulate(car, steering=_straight(speed), duration=2.0, output_rate=50,
                                 initial_state=at_rest).to_pandas()
    assert np.ptp(bounced["z_s"]) > 1e-3


def test_drag_moment_about_the_ground_moves_load_to_the_rear(full):
    """Held speed with drag and lift: the drive at the ground balances the drag at its height
    ``h``, a nose-up moment ``D h`` about the ground that moves ``D h / L`` from the front axle
    to the rear (h: the drag point's height at rest; the body's few millimetres of heave and
    pitch at speed change it by well under 0.5 N)."""
    drag_area, lift, height, speed = 0.7, 0.05, 0.9, 30.0
    car = full.replace(aero=_aero(drag=drag_area, front=lift, rear=lift, height=height))
    result = rollplane.simulate(car, steering=_straight(speed), duration=10.0, output_rate=10)
    assert result.ok, result.message
    last = result.to_pandas().iloc[-1]
    q = 0.5 * RHO * last["u"] ** 2
    shift = q * drag_area * height / full.wheelbase
    static_front, static_rear = _static_axle_loads(full)
    front, rear = _tire_loads(last)
    assert front + rear == pytest.approx(full.total_mass * G - 2 * q * lift, rel=1e-6)
    assert front == pytest.approx(static_front - q * lift - shift, abs=0.5)
    assert rear == pytest.approx(static_rear - q * lift + shift, abs=0.5)
    assert shift > 100.0
    # the default drag height is the sprung CG's: a lower point, a smaller shift
    low = rollplane.simulate(full.replace(aero=_aero(drag=drag_area, front=lift, rear=lift)),
                             steering=_straight(speed), duration=10.0, output_rate=10)
    low_front = _tire_loads(low.to_pandas().iloc[-1])[0]
    assert low_front == pytest.approx(
        static_front - q * lift - q * drag_area * full.sprung.cg[1] / full.wheelbase, abs=0.5)


def test_downforce_raises_the_lateral_limit(full):
    """Ramp steer past the limit at a held speed: a downforce loads the tires and raises the
    friction-limited ``a_y`` (invariant), by about the downforce over the weight (a friction
    circle ``mu F_z``: within half to one and a half of it)."""
    lift_front, lift_rear, speed = -1.0, -1.2, 22.2

    def peak(aero):
        result = rollplane.simulate(full.replace(aero=aero), input="ramp-steer", steer_rate=4.0,
                                    speed=speed, duration=40.0, output_rate=50)
        a_y = np.abs(result.to_pandas()["a_y"].to_numpy())
        # the ramp reached the limit: it spun out, or its a_y peaked before the last 5 s (the
        # understeering default car ploughs on at the front tires' limit)
        assert "spun out" in result.message or np.argmax(a_y) < a_y.size - 250
        return float(a_y.max())

    plain = peak(None)
    loaded = peak(_aero(front=lift_front, rear=lift_rear))
    assert loaded > plain
    downforce = -0.5 * RHO * (lift_front + lift_rear) * speed ** 2
    gain = loaded / plain - 1.0
    share = downforce / (full.total_mass * G)
    assert 0.5 * share < gain < 1.5 * share


# --- off: the run as without aerodynamics ------------------------------------------------------

def test_zero_areas_are_no_aero_bit_for_bit(full):
    """No [aero] table and a table of zero areas give the same run (array_equal); a small drag
    does not (the comparison can fail)."""
    kwargs = dict(input="step-steer", steer=30.0, speed=22.2, duration=2.0, output_rate=200)
    none = rollplane.simulate(full, **kwargs).to_pandas()
    zero = rollplane.simulate(full.replace(aero=_aero()), **kwargs).to_pandas()
    assert np.array_equal(none.to_numpy(), zero.to_numpy())
    some = rollplane.simulate(full.replace(aero=_aero(drag=0.01)), **kwargs).to_pandas()
    assert not np.array_equal(none.to_numpy(), some.to_numpy())


# --- bad input: one line naming the field -----------------------------------------------------

AERO_TABLE = ('[aero]\ndrag_area = "0.7 m^2"\nlift_area_front = "0.05 m^2"\n'
              'lift_area_rear = "0.1 m^2"\nair_density = "1.2 kg/m^3"\n')
BAD = [
    ("negative_density", ('air_density = "1.2 kg/m^3"', 'air_density = "-1.2 kg/m^3"'),
     "aero.air_density"),
    ("zero_density", ('air_density = "1.2 kg/m^3"', "air_density = 0"), "aero.air_density"),
    ("density_wrong_unit", ('air_density = "1.2 kg/m^3"', 'air_density = "1.2 kg"'),
     "aero.air_density"),
    ("negative_drag", ('drag_area = "0.7 m^2"', 'drag_area = "-0.7 m^2"'), "aero.drag_area"),
    ("drag_wrong_unit", ('drag_area = "0.7 m^2"', 'drag_area = "0.7 m"'), "aero.drag_area"),
    ("lift_text", ('lift_area_front = "0.05 m^2"', 'lift_area_front = "a lot"'),
     "aero.lift_area_front"),
    ("lift_rear_missing", ('lift_area_rear = "0.1 m^2"\n', ""), "aero"),
    ("drag_height_zero", ('air_density = "1.2 kg/m^3"',
                          'air_density = "1.2 kg/m^3"\ndrag_height = 0'), "aero.drag_height"),
    ("drag_height_negative", ('air_density = "1.2 kg/m^3"',
                              'air_density = "1.2 kg/m^3"\ndrag_height = "-5 cm"'),
     "aero.drag_height"),
    ("unknown_key", ('air_density = "1.2 kg/m^3"', 'air_density = "1.2 kg/m^3"\nC_y = 1'),
     "aero"),
]




@pytest.mark.parametrize("name, change, field", BAD, ids=[case[0] for case in BAD])
def test_bad_aero_table(tmp_path, capsys, name, change, field):
    old, new = change
    assert old in AERO_TABLE
    path = tmp_path / f"{name}.toml"
    path.write_text(default_full_vehicle_text() + "\n" + AERO_TABLE.replace(old, new, 1))
    with pytest.raises(VehicleError) as info:
        load_vehicle(path)
    message = str(info.value)
    assert "\n" not in message
    assert re.search(rf"{re.escape(str(path))}: {re.escape(field)}(:| \(|\.| )", message), message
    assert main(["simulate", "--vehicle", str(path), "--model", "full", "--input", "step-steer",
                 "--out", str(tmp_path / "out")]) == 1
    assert field in one_error_line(capsys)
    assert not (tmp_path / "out").exists()


def test_drag_height_reads_and_writes_back(tmp_path, full):
    from rollplane.vehicle import full_vehicle_to_toml

    path = tmp_path / "car.toml"
    path.write_text(default_full_vehicle_text() + "\n" + AERO_TABLE + 'drag_height = "600 mm"\n')
    car = load_vehicle(path)
    assert car.aero == _aero(drag=0.7, front=0.05, rear=0.1, height=0.6)
    again = tmp_path / "again.toml"
    again.write_text(full_vehicle_to_toml(car))
    assert load_vehicle(again).aero == car.aero
    # the packaged file documents it, commented
    assert '# drag_height = "0.52 m"' in default_full_vehicle_text()


@pytest.mark.parametrize("field, value", [("air_density", -1.0), ("drag_area", -0.1),
                                          ("lift_area_rear", float("nan")),
                                          ("drag_height", 0.0)])
def test_bad_aero_in_python(full, field, value):
    values = dict(drag_area=0.7, lift_area_front=0.0, lift_area_rear=0.0, air_density=RHO)
    values[field] = value
    with pytest.raises(VehicleError, match=rf"^aero\.{field}: "):
        validate_handling(full.replace(aero=Aero(**values)))
