"""Modes of the handling model about straight running (issue 18 item 6): ``rollplane.linear.
modes(vehicle, model="handling", speed=V)`` and ``rollplane modes --model full --speed V``.

References: the 2-DOF linear bicycle model written out here by hand (total mass, yaw inertia,
axle cornering stiffnesses, a, b, u), and the full vehicle's own modes (``rollplane.linear.
modes`` of the 7-DOF model, whose tires are lateral springs)."""
from __future__ import annotations

import json
import math
import tomllib

import numpy as np
import pytest

from rollplane.linear import handling_modes, linearize_handling, modes
from rollplane.vehicle import default_full_vehicle_text, full_vehicle_from_dict, load_vehicle

C_ALPHA = 43000.0       # [N/rad] per tire, the default vehicle's
SIGMA = 0.01            # [m] a short relaxation length: the tires' lag far above the yaw mode


def _bicycle_vehicle():
    """The default full vehicle with no camber force, short relaxation lengths and roll made
    stiff (a stiff bar and stiff tires put the roll mode near 17 Hz, far above the yaw mode),
    so that the planar motion is the bicycle model's."""
    data = tomllib.loads(default_full_vehicle_text())
    front = data["axles"]["front"]              # the rear axle is "same_as" the front
    front["tire_forces"].update(C_alpha=f"{C_ALPHA} N/rad", C_gamma="0 N/rad",
                                sigma_y=f"{SIGMA} m", load_sensitive=False)
    data["axles"]["rear"].pop("tire_forces", None)   # the rear's own C_alpha: the front's here
    front["anti_roll_bar"]["stiffness"] = "2e6 N m/rad"
    front["corners"]["right"]["tire"]["vertical_stiffness"] = "5000 kN/m"
    return full_vehicle_from_dict(data)


def _bicycle(vehicle, u):
    """Natural frequency [Hz] and damping ratio of the linear bicycle model at speed u [m/s]:
    m (v_dot + u r) = -(C_f + C_r) v / u - (a C_f - b C_r) r / u,
    I_z r_dot = -(a C_f - b C_r) v / u - (a^2 C_f + b^2 C_r) r / u, about the whole vehicle's CG
    (the unsprung masses at their axles and wheel centres)."""
    points = [(c.unsprung_mass, axle.x, c.hard_points.wheel_centre[0])
              for axle in vehicle.axles for c in (axle.corner("left"), axle.corner("right"))]
    m = vehicle.sprung.mass + sum(p[0] for p in points)
    x_g = sum(mu * x for mu, x, _ in points) / m
    i_z = (vehicle.sprung.yaw_inertia + sum(mu * (x * x + y * y) for mu, x, y in points)
           - m * x_g ** 2)
    a = vehicle.sprung.a - x_g
    b = vehicle.sprung.b + x_g
    c_f = c_r = 2.0 * C_ALPHA
    A = np.array([[-(c_f + c_r) / (m * u), -(a * c_f - b * c_r) / (m * u) - u],
                  [-(a * c_f - b * c_r) / (i_z * u), -(a * a * c_f + b * b * c_r) / (i_z * u)]])
    det, trace = np.linalg.det(A), np.trace(A)
    return math.sqrt(det) / (2 * math.pi), -trace / (2 * math.sqrt(det))


@pytest.fixture(scope="module")
def bicycle_vehicle():
    return _bicycle_vehicle()


@pytest.mark.parametrize("speed", [10.0, 25.0])
def test_yaw_sideslip_pair_is_the_bicycle_models(bicycle_vehicle, speed):
    found = {m.name: m for m in modes(bicycle_vehicle, model="handling", speed=speed)}
    yaw = found["yaw_sideslip"]
    f_n, zeta = _bicycle(bicycle_vehicle, speed)
    assert yaw.natural_frequency == pytest.approx(f_n, rel=0.03)
    assert yaw.damping_ratio == pytest.approx(zeta, rel=0.03)
    assert found["roll"].natural_frequency > 10 * yaw.natural_frequency   # roll made stiff


def test_tire_lags_are_speed_over_relaxation_length(bicycle_vehicle):
    speed = 25.0
    lags = [m for m in modes(bicycle_vehicle, model="handling", speed=speed)
            if m.kind == "first_order"]
    assert len(lags) == 4 and all(m.name.startswith("tire_lag_") for m in lags)
    for mode in lags:
        assert -mode.eigenvalue.real == pytest.approx(speed / SIGMA, rel=0.05)


def test_body_modes_are_the_full_vehicles():
    vehicle = load_vehicle(model="full")
    handling = {m.name: m for m in modes(vehicle, model="handling", speed=20.0)}
    full = {m.name: m for m in modes(vehicle)}
    for name in ("heave", "pitch", "hop_front_in_phase", "hop_rear_in_phase",
                 "hop_front_anti_phase", "hop_rear_anti_phase"):
        assert handling[name].natural_frequency == pytest.approx(full[name].natural_frequency,
                                                                 rel=0.02), name
    # roll is not: the full vehicle's tires hold the body laterally (springs at the contact
    # patches), the handling model's let it move sideways with v, so the body rolls about an
    # axis nearer its own CG, with less inertia: a higher frequency
    assert handling["roll"].natural_frequency > full["roll"].natural_frequency
    assert handling["roll"].energy_share["v"] > 0.05


def test_ignorable_states_are_dropped_and_the_speed_decouples():
    model = linearize_handling(load_vehicle(model="full"), speed=20.0)
    assert model.A.shape == (20, 20)
    assert not {"X", "Y", "psi", "u"} & set(model.state_names)
    # no zero eigenvalue is left (the ignorable coordinates' would be), and the held speed's
    # equation has no entry from the kept states
    assert np.min(np.abs(np.linalg.eigvals(model.A))) > 0.5
    assert model.u_coupling < 1e-9
    assert model.residual < 1e-6
    assert handling_modes(model)[0].natural_frequency > 0


def test_speed_is_required_and_positive():
    vehicle = load_vehicle(model="full")
    with pytest.raises(ValueError, match="speed"):
        modes(vehicle, model="handling")
    with pytest.raises(ValueError, match="speed"):
        modes(vehicle, model="handling", speed=0.0)
    with pytest.raises(ValueError, match="full vehicle"):
        modes(load_vehicle(), model="handling", speed=20.0)


def test_cli_modes_of_the_handling_model(capsys):
    from rollplane.cli import main

    assert main(["modes", "--model", "full", "--speed", "20", "--json"]) in (0, None)
    document = json.loads(capsys.readouterr().out)
    assert document["model"] == "handling" and document["speed_m_s"] == 20.0
    names = [m["name"] for m in document["modes"]]
    assert "yaw_sideslip" in names and "heave" in names and "roll" in names
    assert main(["modes", "--speed", "20"]) == 1
    err = capsys.readouterr().err.strip()
    assert "--speed" in err and "\n" not in err
