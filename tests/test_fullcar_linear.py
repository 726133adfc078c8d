"""Linear analysis of the full vehicle (FULLCAR.md 7.5): ride rates, seven modes with the
bounce-pitch nodes, frequency responses with the wheelbase delay, the CLI.

References are independent of rollplane.linear: the spec's numbers (FULLCAR.md 4, MODEL.md 3.1),
a hand-built 4-DOF bounce-pitch model, finite differences of the nonlinear model's forces, the
linkage's own kinematics, the half-car, and nonlinear simulations.
"""
from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest
import scipy.linalg

import rollplane
from rollplane import linear
from rollplane.models import fullcar
from rollplane import kinematics as kin
from rollplane.models import halfcar as half_model
from rollplane.cli import main
from rollplane.inputs import RoadProfile
from rollplane.vehicle import AntiRollBar, full_from_half, load_vehicle

# FULLCAR.md 4 and MODEL.md 3.1 (typed from the spec, not read from the vehicle data)
M_S, I_Y, A, B = 1757.5, 2700.0, 1.25, 1.45
M_U, K_T = 42.27, 200e3
K_S = {"front": 41000.0, "rear": 47000.0}
SEVEN = {"heave", "pitch", "roll", "hop_front_in_phase", "hop_front_anti_phase",
         "hop_rear_in_phase", "hop_rear_anti_phase"}


@pytest.fixture(scope="module")
def full():
    return load_vehicle(model="full")


@pytest.fixture(scope="module")
def undamped_modes(full):
    return {mode.name: mode for mode in linear.modes(full, damping=False)}


@pytest.fixture(scope="module")
def rides(full):
    return linear.ride_rates(full)


def test_default_full_vehicle_matches_the_spec(full):
    # the reference numbers below are the spec's; make sure the data says the same
    assert full.sprung.mass == M_S and full.sprung.pitch_inertia == I_Y
    assert (full.sprung.a, full.sprung.b) == (A, B)
    for axle in (full.front, full.rear):
        assert axle.corner("left").unsprung_mass == M_U
        assert axle.corner("left").tire.vertical_stiffness == K_T
        assert axle.corner("left").spring_rate == K_S[axle.name]


# --- ride rates ----------------------------------------------------------------------------

def _fd_ride_rate(vehicle, axle_index, h=1e-5):
    """Ride rate per wheel by central differences of the nonlinear model's generalized forces:
    the body held at design, both wheels of one axle raised by +-h, the tires' K_t removed."""
    p = fullcar.parameter_vector(vehicle, "exact")
    wheels = (3 + 2 * axle_index, 4 + 2 * axle_index)

    def wheel_forces(dz):
        x = np.zeros(fullcar.N_STATE)
        x[list(wheels)] = dz
        _, force, _ = fullcar.system_matrices(vehicle, "exact", x, p=p)
        return force[wheels[0]] + force[wheels[1]]

    heave = -(wheel_forces(h) - wheel_forces(-h)) / (2.0 * h)
    return 0.5 * heave - K_T


def test_ride_rate_matches_finite_differences_of_the_nonlinear_forces(full, rides):
    for index, name in enumerate(("front", "rear")):
        assert rides[name].ride_rate == pytest.approx(_fd_ride_rate(full, index), rel=1e-6)
        assert rides[name].tire_rate == pytest.approx(K_T, rel=1e-9)


def test_ride_rate_matches_the_hand_estimate(full, rides):
    # K_r = K_s MR^2 (strut through its motion ratio) + K_tl (ds/dz_u)^2 (lateral tire spring
    # through the scrub) - F_preload d2l/dz_u2 (the preloaded strut's geometric stiffness), from
    # the corner's own kinematics at design
    for axle, statics in zip((full.front, full.rear), fullcar.static_equilibrium(full)):
        geometry = half_model.side_geometries(axle)[1]
        h = 1e-4
        design, up, down = (kin.side_kinematics(geometry, 0.0, 0.0, dz, 0.0, 0.0, 0.0, True)
                            for dz in (0.0, h, -h))
        motion_ratio, scrub = -design[12], design[20]
        curvature = (up[9] - 2.0 * design[9] + down[9]) / h ** 2
        corner = axle.corner("right")
        strut = K_S[axle.name] * motion_ratio ** 2
        hand = (strut + corner.tire.lateral_stiffness * scrub ** 2
                - statics.spring_preload[1] * curvature)
        assert motion_ratio == pytest.approx(0.738, rel=1e-3)     # MODEL.md 3.2
        assert rides[axle.name].ride_rate == pytest.approx(hand, rel=1e-6)
        # the strut term is most of it (the scrub and preload terms add ~4 %)
        assert rides[axle.name].ride_rate == pytest.approx(strut, rel=0.06)


def test_anti_roll_bar_does_not_change_the_ride_rate(full, rides):
    stiff = dataclasses.replace(full.front, anti_roll_bar=AntiRollBar(
        stiffness=20.0 * full.front.anti_roll_bar.stiffness,
        lever_length=full.front.anti_roll_bar.lever_length))
    stiffer = linear.ride_rates(full.replace(front=stiff))
    assert stiffer["front"].ride_rate == pytest.approx(rides["front"].ride_rate, rel=1e-7)
    # ... while the anti-phase hop, which twists the bar, stiffens
    before = {m.name: m for m in linear.modes(full, damping=False)}
    after = {m.name: m for m in linear.modes(full.replace(front=stiff), damping=False)}
    assert after["hop_front_anti_phase"].natural_frequency > \
        1.05 * before["hop_front_anti_phase"].natural_frequency


def test_ride_frequency_is_the_quarter_car_formula(rides):
    for name, share in (("front", B), ("rear", A)):
        ride = rides[name]
        mass = 0.5 * M_S * share / (A + B)                     # lever rule, FULLCAR.md 3
        series = ride.ride_rate * K_T / (ride.ride_rate + K_T)
        assert ride.sprung_mass_per_wheel == pytest.approx(mass, rel=1e-12)
        assert ride.ride_frequency == pytest.approx(
            math.sqrt(series / mass) / (2 * math.pi), rel=1e-12)
    # FULLCAR.md 4: the rear ride frequency about 15 % above the front (Olley)
    ratio = rides["rear"].ride_frequency / rides["front"].ride_frequency
    assert 1.10 < ratio < 1.20


# --- modes ---------------------------------------------------------------------------------

def _bounce_pitch(m_s, i_y, a, b, m_u, k_front, k_rear, kt_front, kt_rear):
    """The classical 4-DOF bounce-pitch model (body heave z at the CG, pitch theta nose down,
    one unsprung mass per axle): undamped (frequency [Hz], node x = z / theta [m]) of its two
    body modes. The body moves by z - x theta at the station x (front axle x = +a)."""
    mass = np.diag([m_s, i_y, m_u[0], m_u[1]])
    front = np.array([1.0, -a, -1.0, 0.0])      # strut deflection at the front axle
    rear = np.array([1.0, b, 0.0, -1.0])
    stiffness = (k_front * np.outer(front, front) + k_rear * np.outer(rear, rear)
                 + np.diag([0.0, 0.0, kt_front, kt_rear]))
    omega2, vectors = scipy.linalg.eigh(stiffness, mass)
    body = [(math.sqrt(omega2[k]) / (2 * math.pi), vectors[0, k] / vectors[1, k])
            for k in range(2)]
    # heave: the mode whose node lies farther from the CG
    heave, pitch = sorted(body, key=lambda item: -abs(item[1]))
    return heave, pitch


def _hand_model(rides, m_s, i_y, a, b):
    return _bounce_pitch(
        m_s, i_y, a, b, (2 * M_U, 2 * M_U), 2 * rides["front"].ride_rate,
        2 * rides["rear"].ride_rate, 2 * K_T, 2 * K_T)


def test_seven_named_modes(full):
    found = linear.modes(full)
    assert {mode.name for mode in found} == SEVEN
    for mode in found:
        assert (mode.node_x_m is not None) == (mode.name in ("heave", "pitch"))
        assert 0 < mode.damping_ratio < 1


def test_bounce_pitch_matches_the_hand_4dof_model(full, rides, undamped_modes):
    # FULLCAR.md 7.5: frequencies and nodes to 1 %, for the default vehicle to 0.1 %
    heave, pitch = _hand_model(rides, M_S, I_Y, A, B)
    for name, (frequency, node) in (("heave", heave), ("pitch", pitch)):
        mode = undamped_modes[name]
        assert mode.natural_frequency == pytest.approx(frequency, rel=1e-3), name
        assert mode.node_x_m == pytest.approx(node, rel=1e-3), name
    # the heave node lies behind the rear axle, the pitch node just ahead of the CG, and their
    # product is -k_y^2 (orthogonality of the two body modes)
    assert undamped_modes["heave"].node_x_m < -B < 0 < undamped_modes["pitch"].node_x_m < A
    assert undamped_modes["heave"].node_x_m * undamped_modes["pitch"].node_x_m == \
        pytest.approx(-I_Y / M_S, rel=0.01)


def test_bounce_pitch_matches_the_hand_model_on_another_vehicle():
    # a different vehicle: the paper's axle twice, CG well forward, a smaller pitch inertia
    half = load_vehicle()
    wheelbase, a, i_y = 2.6, 1.0, 1900.0
    vehicle = full_from_half(half, wheelbase=wheelbase, a=a, pitch_inertia=i_y)
    rides = linear.ride_rates(vehicle)
    heave, pitch = _hand_model(rides, 2 * half.sprung.mass, i_y, a, wheelbase - a)
    found = {m.name: m for m in linear.modes(vehicle, damping=False)}
    for name, (frequency, node) in (("heave", heave), ("pitch", pitch)):
        assert found[name].natural_frequency == pytest.approx(frequency, rel=0.01), name
        assert found[name].node_x_m == pytest.approx(node, rel=0.01), name


def test_symmetric_vehicle_decouples_roll_from_bounce_pitch(full):
    for mode in linear.modes(full):
        share = mode.energy_share
        if mode.name == "roll" or mode.name.endswith("anti_phase"):
            assert share["z_s"] + share["theta_s"] < 1e-9, mode.name
        else:
            assert share["phi_s"] < 1e-9, mode.name
        if mode.name == "roll":
            assert share["phi_s"] > 0.99


def test_reduction_to_the_half_car_modes():
    # FULLCAR.md 7.1: two copies of the half-car's axle, CG at mid-wheelbase, m_s and I_x doubled:
    # the roll mode and the heave mode (all four wheels in phase) are the half-car's; the
    # half-car's hop frequencies are among the full vehicle's
    half = load_vehicle()
    vehicle = full_from_half(half, wheelbase=2.7, a=1.35, pitch_inertia=2700.0)
    half_modes = {m.name: m for m in linear.modes(half)}
    full_modes = linear.modes(vehicle)
    by_name = {m.name: m for m in full_modes}
    for name in ("roll", "heave"):
        assert by_name[name].natural_frequency == pytest.approx(
            half_modes[name].natural_frequency, rel=1e-6), name
        assert by_name[name].damping_ratio == pytest.approx(
            half_modes[name].damping_ratio, rel=1e-6), name
    # pure heave: no pitch, so no finite node
    assert by_name["heave"].node_x_m is None or abs(by_name["heave"].node_x_m) > 1e3
    hops = np.array([m.natural_frequency for m in full_modes if m.name.startswith("hop")])
    for name in ("hop_in_phase", "hop_anti_phase"):
        closest = np.min(np.abs(hops / half_modes[name].natural_frequency - 1.0))
        assert closest < 1e-6, name


def test_half_car_modes_have_no_node():
    for mode in linear.modes(load_vehicle()):
        assert mode.node_x_m is None
        assert mode.to_dict()["node_x_m"] is None


def test_free_pitch_response_matches_nonlinear_simulation(full):
    lm = linear.linearize(full, outputs=["pitch_deg", "z_s_ddot", "F_tFL", "F_tRR"])
    deviation = lm.state_vector(theta_s_dot=0.005)
    run = rollplane.simulate(full, input="none", initial_state=deviation, duration=2.0,
                             output_rate=500.0, rtol=1e-10, atol=1e-14)
    assert run.ok
    response = lm.free_response(deviation, run.time)
    for name in ("z_s", "theta_s", "z_uFL", "z_uRR", "pitch_deg", "z_s_ddot"):
        error = np.max(np.abs(response[name] - run[name])) / np.max(np.abs(run[name]))
        assert error < 0.01, (name, error)
    for name in ("F_tFL", "F_tRR"):
        static = run[name][0]
        error = (np.max(np.abs(response[name] - run[name]))
                 / np.max(np.abs(run[name] - static)))
        assert error < 0.01, (name, error)


# --- frequency responses -------------------------------------------------------------------

@pytest.fixture(scope="module")
def road_model(full):
    return linear.linearize(full, outputs=["z_s", "pitch_deg", "roll_deg", "F_tFL", "F_tRL"])


def test_front_axle_road_lifts_the_body_by_the_lever_rule(road_model):
    # a slow road under the front wheels only: the loads cannot change (the body is statically
    # determinate on two axles), so the body follows the road at the front axle and stays at
    # the rear: z(+a) = z_0, z(-b) = 0 -> z_s = b/L z_0, theta = -z_0/L (nose up)
    response = linear.frequency_response(road_model, [1e-3], excitations=["front", "rear"])
    wheelbase = A + B
    assert response.response("z_s", "front")[0] == pytest.approx(B / wheelbase, rel=1e-4)
    assert response.response("pitch_deg", "front")[0] == pytest.approx(
        -math.degrees(1.0 / wheelbase), rel=1e-4)
    assert response.response("z_s", "rear")[0] == pytest.approx(A / wheelbase, rel=1e-4)
    assert response.response("pitch_deg", "rear")[0] == pytest.approx(
        math.degrees(1.0 / wheelbase), rel=1e-4)
    # the tire loads do not change (relative to K_t z_0)
    assert abs(response.response("F_tFL", "front")[0]) < 1e-3 * K_T
    assert abs(response.response("roll_deg", "front")[0]) < 1e-6


def test_wheelbase_delay(road_model):
    # at f = V/L the rear wheels are one whole period behind: in-phase road = all four at once;
    # at f = V/(2L) half a period: the rear wheels see -z_0
    speed = 15.0
    tau = (A + B) / speed
    frequencies = [1.0 / tau, 0.5 / tau]
    delayed = road_model.transfer(frequencies, "inphase", speed=speed)
    together = road_model.transfer(frequencies[:1], (1.0, 1.0, 1.0, 1.0))
    opposite = road_model.transfer(frequencies[1:], (1.0, 1.0, -1.0, -1.0))
    np.testing.assert_allclose(delayed[0], together[0], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(delayed[1], opposite[0], rtol=1e-9, atol=1e-12)
    # the default speed is 20 m/s
    np.testing.assert_allclose(road_model.transfer(frequencies, "left"),
                               road_model.transfer(frequencies, "left", speed=20.0))
    with pytest.raises(ValueError, match="speed"):
        road_model.transfer(frequencies, "left", speed=0.0)
    with pytest.raises(ValueError, match="wheelbase later"):
        road_model.road_input_matrices("inphase")


@pytest.mark.parametrize("frequency", [1.2, 3.0])
def test_delayed_road_response_matches_sinusoidal_nonlinear_simulation(full, frequency):
    # a 1 mm sine on the left track: the nonlinear model runs the rear-left wheel on it L / V
    # later by its own road tables (FULLCAR.md 5); fit the steady state of the run
    speed, amplitude, duration = 10.0, 1e-3, 6.0
    wavelength = speed / frequency
    x = np.arange(0.0, speed * duration + 1.0, wavelength / 200.0)
    k = 2.0 * math.pi / wavelength
    profile = RoadProfile(x=x, z_left=amplitude * np.sin(k * x), z_right=np.zeros_like(x),
                          slope_left=amplitude * k * np.cos(k * x), slope_right=np.zeros_like(x))
    run = rollplane.simulate(full, input="road", road=profile, speed=speed, duration=duration,
                             rtol=1e-9, atol=1e-12, output_rate=500.0)
    assert run.ok
    lm = linear.linearize(full, outputs=["z_s_ddot", "pitch_deg", "roll_deg"])
    response = linear.frequency_response(lm, [frequency], excitations=["left"], speed=speed)
    tail = run.time >= duration - 2.0
    t = run.time[tail]
    omega = 2.0 * math.pi * frequency
    basis = np.column_stack((np.sin(omega * t), np.cos(omega * t), np.ones_like(t)))
    for name in ("z_s_ddot", "pitch_deg", "roll_deg"):
        (a_sin, a_cos, _), *_ = np.linalg.lstsq(basis, run[name][tail], rcond=None)
        measured = complex(a_sin, a_cos) / amplitude     # input is amplitude * sin(w t)
        predicted = response.response(name, "left")[0]
        assert abs(measured) == pytest.approx(abs(predicted), rel=0.01), name
        assert abs(math.degrees(np.angle(measured / predicted))) < 1.0, name


def test_left_and_right_road_mirror(road_model):
    response = linear.frequency_response(road_model, linear.frequency_grid(0.5, 20, 25),
                                         excitations=["left", "right"], speed=10.0)
    np.testing.assert_allclose(response.response("pitch_deg", "left"),
                               response.response("pitch_deg", "right"), rtol=1e-6)
    np.testing.assert_allclose(response.response("roll_deg", "left"),
                               -response.response("roll_deg", "right"), rtol=1e-6)
    assert response.speed == 10.0


def test_half_car_frequency_response_refuses_a_speed():
    with pytest.raises(ValueError, match="speed"):
        linear.frequency_response(load_vehicle(), [1.0], speed=20.0)


def test_bad_inputs_name_the_field(full):
    with pytest.raises(ValueError, match="road_elevation must be four numbers"):
        linear.operating_point(full, road_elevation=(0.0, 0.0))
    with pytest.raises(ValueError, match="a_x"):
        linear.linearize(load_vehicle(), a_x=-3.0)
    with pytest.raises(ValueError, match="outputs: unknown"):
        linear.linearize(full, outputs=["camber_L_deg"])


def test_braking_operating_point_pitches_nose_down(full):
    point = linear.operating_point(full, a_x=-3.0)
    assert point.state["theta_s"] > 0.0               # FULLCAR.md 1: nose down positive
    assert point.outputs["F_tFL"] > point.outputs["F_tRL"]


# --- CLI -----------------------------------------------------------------------------------

def test_cli_modes_full_json(capsys):
    assert main(["modes", "--model", "full", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["model"] == "full"
    assert {mode["name"] for mode in document["modes"]} == SEVEN
    nodes = {mode["name"]: mode["node_x_m"] for mode in document["modes"]}
    assert nodes["heave"] < -B and 0 < nodes["pitch"] < A and nodes["roll"] is None
    assert main(["modes", "--model", "full"]) == 0
    text = capsys.readouterr().out
    assert "hop_rear_anti_phase" in text and "node x [m]" in text


def test_cli_frf_full(tmp_path, capsys):
    out = tmp_path / "frf"
    assert main(["frf", "--model", "full", "--out", str(out), "--points", "12", "--speed", "15",
                 "--output", "z_s_ddot,pitch_deg,nlt_rear"]) == 0
    import pandas as pd

    frame = pd.read_csv(out / "frf.csv")
    assert "pitch_deg_front_mag" in frame and "nlt_rear_rear_phase_deg" in frame
    assert json.loads((out / "modes.json").read_text())["speed_m_s"] == 15.0
    assert (out / "frf.png").exists()
    assert "ms behind the front at 15 m/s" in capsys.readouterr().out


@pytest.mark.parametrize("argv, message", [
    (["frf", "--speed", "20"], "--speed"),
    (["frf", "--model", "full", "--speed", "-1"], "--speed"),
    (["modes", "--a-x", "-3"], "--a-x"),
])
def test_cli_bad_options(tmp_path, capsys, argv, message):
    out = tmp_path / "never"
    if argv[0] == "frf":
        argv = argv + ["--out", str(out)]
    assert main(argv) == 1
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_cli_info_full_has_ride_rates(capsys, rides):
    assert main(["info", "--model", "full", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    for name in ("front", "rear"):
        assert data["axles"][name]["ride"]["ride_rate_N_m"] == pytest.approx(
            rides[name].ride_rate, rel=1e-12)
    # per-corner statics of the full model (FULLCAR.md 3)
    g = 9.81
    assert data["corners"]["RR"]["static_tire_load_N"] == pytest.approx(
        0.5 * M_S * g * A / (A + B) + M_U * g, rel=1e-9)
    assert main(["info", "--model", "full"]) == 0
    assert "ride frequency" in capsys.readouterr().out
