"""The full vehicle (FULLCAR.md): the checks of its section 7 that the time domain answers.

Every expected number comes from an independent reference: the half-car model run on its own
(MODEL.md), the lever rule, hand formulas of FULLCAR.md 3 and 5, or the kinetic and potential
energies built here from the kinematics alone. Section 7.5 (linear modes against a hand-built
bounce-pitch model) is in test_fullcar_linear.py.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import rollplane
from rollplane.models import fullcar
from rollplane import kinematics as kin
from rollplane.vehicle import full_from_half, load_vehicle

TIGHT = dict(rtol=1e-10, atol=1e-12)
WHEELBASE = 2.7


@pytest.fixture(scope="module")
def full():
    """The built-in full vehicle (FULLCAR.md 4)."""
    return load_vehicle(model="full")


@pytest.fixture(scope="module")
def twin(vehicle):
    """Two copies of the paper's half-car axle, CG at mid-wheelbase (FULLCAR.md 7.1)."""
    return full_from_half(vehicle, wheelbase=WHEELBASE, a=WHEELBASE / 2, pitch_inertia=1900.0)


def _range(values):
    return float(np.max(values) - np.min(values))


# --- 7.1: reduction to the half-car -------------------------------------------------------------

@pytest.mark.parametrize("preset", ["exact", "paper"])
def test_lateral_step_reduces_to_the_half_car(vehicle, twin, preset):
    half = rollplane.simulate(vehicle, preset=preset, input="lateral", duration=4.0, **TIGHT)
    whole = rollplane.simulate(twin, preset=preset, input="lateral", duration=4.0, **TIGHT)
    assert half.ok and whole.ok
    assert np.max(np.abs(whole["pitch_deg"])) < 1e-9
    pairs = [("roll_deg", "roll_deg"), ("camber_L_deg", "camber_FL_deg"),
             ("camber_R_deg", "camber_RR_deg"), ("F_tL", "F_tFL"), ("F_tR", "F_tFR"),
             ("F_tL", "F_tRL"), ("F_tR", "F_tRR"), ("z_s", "z_s")]
    for h_name, f_name in pairs:
        scale = _range(half[h_name])
        np.testing.assert_allclose(whole[f_name], half[h_name], rtol=0,
                                   atol=1e-6 * scale, err_msg=f"{f_name} vs {h_name}")


def test_bump_on_both_right_wheels_at_once_reduces_to_the_half_car(vehicle, twin):
    half = rollplane.simulate(vehicle, input="bump", speed=6.0, **TIGHT)
    whole = rollplane.simulate(twin, input="bump", wheel="right", wheelbase_delay=False,
                               speed=6.0, **TIGHT)
    assert np.max(np.abs(whole["pitch_deg"])) < 1e-9
    for h_name, f_name in [("z_s_ddot", "z_s_ddot"), ("roll_deg", "roll_deg"),
                           ("camber_R_deg", "camber_FR_deg"), ("camber_L_deg", "camber_RL_deg"),
                           ("F_tR", "F_tRR"), ("dl_R", "dl_FR"), ("nlt", "nlt_front")]:
        np.testing.assert_allclose(whole[f_name], half[h_name], rtol=0,
                                   atol=1e-6 * _range(half[h_name]), err_msg=f_name)


# --- 7.2: symmetry --------------------------------------------------------------------------------

@pytest.mark.parametrize("wheel", ["front", "rear", "all"])
def test_left_right_symmetric_inputs_produce_no_roll(full, wheel):
    result = rollplane.simulate(full, input="bump", wheel=wheel, speed=5.0, **TIGHT)
    assert result.ok
    assert np.max(np.abs(result["roll_deg"])) < 1e-9
    np.testing.assert_allclose(result["F_tFL"], result["F_tFR"], rtol=0, atol=1e-6)
    np.testing.assert_allclose(result["camber_RL_deg"], result["camber_RR_deg"], rtol=0,
                               atol=1e-9)
    # ... while the heave and (for one axle) the pitch respond
    assert np.max(np.abs(result["z_s"])) > 1e-3


def test_front_rear_symmetric_vehicle_and_input_produce_no_pitch(twin):
    result = rollplane.simulate(twin, input="bump", wheel="all", wheelbase_delay=False, speed=5.0,
                                **TIGHT)
    assert np.max(np.abs(result["pitch_deg"])) < 1e-9
    assert np.max(np.abs(result["roll_deg"])) < 1e-9
    np.testing.assert_allclose(result["F_tFL"], result["F_tRR"], rtol=0, atol=1e-6)


def test_one_axle_input_pitches_the_body_the_right_way(twin):
    """A bump under the front axle alone lifts the nose first: pitch (nose down positive) goes
    negative before anything else."""
    result = rollplane.simulate(twin, input="bump", wheel="front", wheelbase_delay=False,
                                speed=5.0)
    pitch = result["pitch_deg"]
    first = pitch[np.argmax(np.abs(pitch) > 1e-3)]
    assert first < 0.0


# --- 7.3: energy --------------------------------------------------------------------------------

def _energy_drift(vehicle, preset, duration=5.0):
    p = fullcar.without_damping(fullcar.parameter_vector(vehicle, preset))
    road, accel = fullcar.input_tables()
    x0 = np.zeros(fullcar.N_STATE)
    x0[7:] = [0.05, -0.15, 0.3, -0.2, 0.2, 0.15, -0.1]
    n = int(duration / 1e-3) + 1
    series = np.zeros((n, fullcar.N_OUTPUTS))
    status = fullcar.KERNEL.integrate(p, road, accel, x0, duration, 1e-3, 1e-10, 1e-12, 1e-3, 0.5,
                                      series, np.zeros(fullcar.N_OUTPUTS),
                                      np.zeros(fullcar.N_OUTPUTS), np.zeros(5))
    assert status == 0
    columns = [fullcar.COLUMN_INDEX[name] for name in fullcar.STATE_NAMES] + [
        fullcar.COLUMN_INDEX[f"{name}_dot"] for name in fullcar.STATE_NAMES]
    for corner in fullcar.CORNERS:
        assert series[:, fullcar.COLUMN_INDEX[f"contact_{corner}"]].min() == 1.0
    energy = np.array([sum(fullcar.energies(0.0, row[columns], p, road)) for row in series])
    kinetic0 = fullcar.energies(0.0, x0, p, road)[0]
    return np.max(np.abs(energy - energy[0])) / kinetic0


def test_energy_is_conserved_exact_preset(full):
    assert _energy_drift(full, "exact") < 1e-6


def test_energy_drifts_without_convective_terms_paper_preset(full):
    assert _energy_drift(full, "paper") > 1e-4


# --- M, h and Q against the kinetic and potential energy built from the kinematics alone -------

def _positions(vehicle, p, q):
    """Positions and angles of every body at q from the kinematics functions alone: the sprung
    CG (y, z), then per corner the wheel centre (y, z); angles phi_s, theta_s, spindle angles."""
    z_s, theta, phi = q[0], q[1], q[2]
    ray, raz = fullcar.roll_axis(vehicle)
    gy, gz = vehicle.sprung.cg
    G = kin.chassis_point(gy, gz, ray, raz, z_s, phi, True)[:2]
    positions = [G[0], G[1]]
    angles = [phi, theta]
    for k, corner in enumerate(fullcar.CORNERS):
        axle = vehicle.front if corner[0] == "F" else vehicle.rear
        z_a = z_s - axle.x * math.sin(theta)
        off = fullcar.CORNER_OFFSET[k]
        pose = kin.spindle_pose(p[off:off + kin.N_GEO], z_a, phi, q[3 + k], True)
        assert pose[0] == kin.OK
        positions += [pose[1], p[off + kin.GEO_C0Z] + q[3 + k]]
        angles.append(pose[2])
    return np.array(positions), np.array(angles)


def _kinetic_energy(vehicle, p, q, q_dot, eps=1e-6):
    xp, ap = _positions(vehicle, p, q + eps * q_dot)
    xm, am = _positions(vehicle, p, q - eps * q_dot)
    v = (xp - xm) / (2 * eps)
    w = (ap - am) / (2 * eps)
    s = vehicle.sprung
    corners = [axle.corner(side) for axle in (vehicle.front, vehicle.rear)
               for side in ("left", "right")]
    masses = [s.mass, s.mass] + [c.unsprung_mass for c in corners for _ in (0, 1)]
    inertias = [s.roll_inertia, s.pitch_inertia] + [c.unsprung_roll_inertia for c in corners]
    return 0.5 * np.dot(masses, v ** 2) + 0.5 * np.dot(inertias, w ** 2)


STATES = [np.zeros(7), np.array([0.02, 0.03, 0.05, -0.03, 0.04, 0.01, -0.02]),
          np.array([-0.03, -0.04, -0.08, 0.05, -0.02, -0.04, 0.03])]


@pytest.mark.parametrize("q", STATES)
def test_mass_matrix_from_kinetic_energy(full, q):
    p = fullcar.parameter_vector(full, "exact")
    mass, _, _ = fullcar.system_matrices(full, "exact", np.concatenate([q, np.zeros(7)]), p=p)
    eye = np.eye(7)
    expected = np.zeros((7, 7))
    for i in range(7):
        expected[i, i] = 2 * _kinetic_energy(full, p, q, eye[i])
    for i in range(7):
        for j in range(i + 1, 7):
            tij = _kinetic_energy(full, p, q, eye[i] + eye[j])
            expected[i, j] = expected[j, i] = tij - 0.5 * (expected[i, i] + expected[j, j])
    np.testing.assert_allclose(mass, expected, rtol=1e-6, atol=1e-6 * np.abs(mass).max())


@pytest.mark.parametrize("q", STATES[1:])
def test_convective_terms_from_kinetic_energy(full, q):
    """h_i = sum_j d2T/(dq_dot_i dq_j) q_dot_j - dT/dq_i with T = q_dot^T M(q) q_dot / 2."""
    p = fullcar.parameter_vector(full, "exact")
    q_dot = np.array([0.3, -0.4, -0.8, 1.2, -0.9, 0.7, 0.5])

    def mass_at(qq):
        return fullcar.system_matrices(full, "exact", np.concatenate([qq, q_dot]), p=p)[0]

    conv = fullcar.system_matrices(full, "exact", np.concatenate([q, q_dot]), p=p)[2]
    eps = 1e-6
    dmass = []
    for j in range(7):
        dq = np.zeros(7)
        dq[j] = eps
        dmass.append((mass_at(q + dq) - mass_at(q - dq)) / (2 * eps))
    mdot = sum(dmass[j] * q_dot[j] for j in range(7))
    expected = mdot @ q_dot - 0.5 * np.array([q_dot @ dmass[i] @ q_dot for i in range(7)])
    np.testing.assert_allclose(conv, expected, rtol=1e-6, atol=1e-6 * np.abs(expected).max())


@pytest.mark.parametrize("preset", ["exact", "paper"])
@pytest.mark.parametrize("q", STATES[1:])
def test_conservative_forces_are_minus_grad_potential(full, preset, q):
    p = fullcar.without_damping(fullcar.parameter_vector(full, preset))
    road, _ = fullcar.input_tables()
    _, force, _ = fullcar.system_matrices(full, preset, np.concatenate([q, np.zeros(7)]), p=p)
    eps = 1e-7
    grad = np.zeros(7)
    for j in range(7):
        dq = np.zeros(7)
        dq[j] = eps
        up = fullcar.energies(0.0, np.concatenate([q + dq, np.zeros(7)]), p, road)[1]
        down = fullcar.energies(0.0, np.concatenate([q - dq, np.zeros(7)]), p, road)[1]
        grad[j] = (up - down) / (2 * eps)
    np.testing.assert_allclose(force, -grad, rtol=1e-5, atol=1e-5 * np.abs(grad).max())


# --- 7.4: static equilibrium and tire loads --------------------------------------------------

@pytest.mark.parametrize("preset", ["exact", "paper"])
def test_static_equilibrium_residual(full, preset):
    mass, force, conv = fullcar.system_matrices(full, preset, np.zeros(14))
    weight = (full.sprung.mass + 4 * full.front.left.unsprung_mass) * full.gravity
    assert np.max(np.abs(force - conv)) < 1e-9 * weight


def test_static_tire_loads_follow_the_lever_rule(full):
    """FULLCAR.md 3: F_t,front = (m_s g b / L) / 2 + m_u g per front wheel, likewise rear."""
    m_s, g = 1757.5, 9.81                       # FULLCAR.md 4
    a, b = 1.25, 1.45
    m_u = 42.27
    expected_front = m_s * g * b / (a + b) / 2 + m_u * g
    expected_rear = m_s * g * a / (a + b) / 2 + m_u * g
    front, rear = fullcar.static_equilibrium(full)
    np.testing.assert_allclose(front.tire_load, (expected_front,) * 2, rtol=1e-12)
    np.testing.assert_allclose(rear.tire_load, (expected_rear,) * 2, rtol=1e-12)
    result = rollplane.simulate(full, input="none", duration=0.5)
    np.testing.assert_allclose(result["F_tFL"], expected_front, rtol=1e-9)
    np.testing.assert_allclose(result["F_tRR"], expected_rear, rtol=1e-9)
    np.testing.assert_allclose(result["llt"], 0.0, atol=1e-12)


def test_off_centre_cg_is_balanced_at_rest(full):
    import dataclasses
    shifted = full.replace(sprung=dataclasses.replace(full.sprung, cg=(0.05, 0.52)))
    result = rollplane.simulate(shifted, input="none", duration=1.0)
    assert result.ok
    assert np.max(np.abs(result["roll_deg"])) < 1e-9
    assert result["F_tFR"][0] > result["F_tFL"][0]        # the CG is right of the centreline


# --- 7.6 and FULLCAR.md 5: inputs ------------------------------------------------------------

@pytest.mark.parametrize("speed", [4.0, 10.0])
def test_front_bump_reaches_the_rear_wheel_a_wheelbase_later(full, speed):
    delay = full.sprung.a + full.sprung.b
    result = rollplane.simulate(full, input="bump", wheel="FR", speed=speed, duration=2.0)
    t = result["t"]
    np.testing.assert_allclose(result["z_0RR"], np.interp(t - delay / speed, t, result["z_0FR"],
                                                          left=0.0), atol=1e-9)
    assert np.all(result["z_0RL"] == 0.0) and np.all(result["z_0FL"] == 0.0)
    # the rear tire's load peak follows the front one's by about L / V
    lag = t[np.argmax(result["F_tRR"])] - t[np.argmax(result["F_tFR"])]
    assert lag == pytest.approx(delay / speed, abs=0.03)


def test_rear_wheel_pulse_is_met_by_that_wheel_only(full):
    result = rollplane.simulate(full, input="pothole", wheel="RL", speed=5.0, duration=1.5)
    assert np.min(result["z_0RL"]) == pytest.approx(-0.05, rel=1e-6)
    for corner in ("FL", "FR", "RR"):
        assert np.all(result[f"z_0{corner}"] == 0.0)


def test_braking_pitches_the_nose_down_and_transfers_load_forward(full):
    """FULLCAR.md 5: Q_theta = -m_s a_x z_G; with no anti-dive the steady pitch is the moment
    m_s |a_x| h_G over the pitch stiffness, and the tire load transfer is m_s |a_x| h_G / L."""
    a_x = -6.0
    result = rollplane.simulate(full, input="braking", a_x=a_x, duration=4.0)
    assert result.ok
    assert result.peaks()["pitch_deg"] > 0.5                    # nose down
    assert result["z_front"][-1] < 0.0 < result["z_rear"][-1]   # the front dives, the rear lifts
    # steady state: total load transfer from the moment balance about the ground contact
    m_s = full.sprung.mass
    h_g = full.sprung.cg[1] + result["z_s"][-1]                 # CG height at the end
    wheelbase = full.sprung.a + full.sprung.b
    transfer = (result["F_tFL"][-1] + result["F_tFR"][-1]) - sum(
        fullcar.static_equilibrium(full)[0].tire_load)
    assert transfer == pytest.approx(m_s * -a_x * h_g / wheelbase, rel=0.02)
    assert np.max(np.abs(result["roll_deg"])) < 1e-9


def test_combined_table_drives_both_accelerations(full):
    from rollplane.inputs import AccelerationProfile
    t = np.linspace(0.0, 3.0, 301)
    ramp = np.clip(t / 0.5, 0.0, 1.0)
    table = AccelerationProfile(t, a_y=4.0 * ramp, a_x=-3.0 * ramp)
    result = rollplane.simulate(full, input="none", lateral=table, longitudinal=table,
                                duration=3.0)
    assert result["a_y"][-1] == pytest.approx(4.0) and result["a_x"][-1] == pytest.approx(-3.0)
    assert result["roll_deg"][-1] > 0.5 and result["pitch_deg"][-1] > 0.2


# --- bad input --------------------------------------------------------------------------------

def test_half_car_refuses_full_vehicle_inputs(vehicle):
    with pytest.raises(ValueError, match="wheel 'RR'"):
        rollplane.simulate(vehicle, input="bump", wheel="RR")
    with pytest.raises(ValueError, match="a_x"):
        rollplane.simulate(vehicle, input="braking")


def test_full_vehicle_refuses_half_car_wheel_both(full):
    with pytest.raises(ValueError, match="wheel 'both'"):
        rollplane.simulate(full, input="bump", wheel="both")


@pytest.mark.parametrize("rtol", [1.0, 2.0])
def test_tolerance_of_one_or_more_is_refused(rtol):
    with pytest.raises(ValueError, match="rtol must be < 1"):
        rollplane.simulate(rtol=rtol)
