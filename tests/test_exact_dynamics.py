"""The `exact` preset: M and h against finite differences of the kinetic energy, Q against the
potential energy, and conservation of T + U without damping (MODEL.md 5, 9)."""
from __future__ import annotations

import numpy as np
import pytest

from rollplane import kinematics as kin
from rollplane import solve
from rollplane.models import halfcar as model


@pytest.fixture(scope="module")
def params(vehicle):
    return model.parameter_vector(vehicle, "exact")


def _positions(p, q):
    """Body positions and angles at q from the kinematics alone: G, C_L, C_R, phi_s, phi_L, phi_R."""
    G = kin.chassis_point(p[model.P_G0Y], p[model.P_G0Z], p[model.P_RC0Y], p[model.P_RC0Z], q[0],
                          q[1], True)[:2]
    out = [G[0], G[1]]
    angles = [q[1]]
    for side in (0, 1):
        off = model.SIDE_OFFSET[side]
        pose = kin.spindle_pose(p[off:off + kin.N_GEO], q[0], q[1], q[2 + side], True)
        assert pose[0] == kin.OK
        out += [pose[1], p[off + kin.GEO_C0Z] + q[2 + side]]
        angles.append(pose[2])
    return np.array(out), np.array(angles)


def _kinetic_energy_fd(p, q, q_dot, eps=1e-6):
    """T from body velocities obtained by central differences of the positions along q_dot."""
    xp, ap = _positions(p, q + eps * q_dot)
    xm, am = _positions(p, q - eps * q_dot)
    v = (xp - xm) / (2 * eps)
    w = (ap - am) / (2 * eps)
    m_s, i_x = p[model.P_M_S], p[model.P_I_X]
    masses = [m_s, m_s] + [p[off + model.S_M_U] for off in model.SIDE_OFFSET for _ in (0, 1)]
    inertias = [i_x] + [p[off + model.S_I_UX] for off in model.SIDE_OFFSET]
    return 0.5 * np.dot(masses, v ** 2) + 0.5 * np.dot(inertias, w ** 2)


def _matrices(p, q, q_dot):
    road, lateral = model.input_tables()
    mass, force, conv = np.zeros((4, 4)), np.zeros(4), np.zeros(4)
    status = model.equations_of_motion(0.0, np.concatenate([q, q_dot]), p, road, lateral, mass,
                                       force, conv, np.zeros(0))
    assert status == model.STATUS_OK
    return mass, force, conv


STATES = [np.array(s) for s in ([0.0, 0.0, 0.0, 0.0], [0.02, 0.05, -0.03, 0.04],
                                [-0.03, -0.08, 0.05, -0.02], [0.01, 0.1, 0.06, 0.06])]


@pytest.mark.parametrize("q", STATES)
def test_mass_matrix_from_kinetic_energy(params, q):
    mass, _, _ = _matrices(params, q, np.zeros(4))
    eye = np.eye(4)
    expected = np.zeros((4, 4))
    for i in range(4):
        expected[i, i] = 2 * _kinetic_energy_fd(params, q, eye[i])
    for i in range(4):
        for j in range(i + 1, 4):
            tij = _kinetic_energy_fd(params, q, eye[i] + eye[j])
            expected[i, j] = expected[j, i] = tij - 0.5 * (expected[i, i] + expected[j, j])
    np.testing.assert_allclose(mass, expected, rtol=1e-6, atol=1e-6 * np.abs(mass).max())


@pytest.mark.parametrize("q", STATES[1:])
def test_convective_terms_from_kinetic_energy(params, q):
    """h_i = sum_j d2T/(dq_dot_i dq_j) q_dot_j - dT/dq_i with T = q_dot^T M(q) q_dot / 2."""
    q_dot = np.array([0.3, -0.8, 1.2, -0.9])
    _, _, conv = _matrices(params, q, q_dot)
    eps = 1e-6
    dmass = []
    for j in range(4):
        dq = np.zeros(4)
        dq[j] = eps
        dmass.append((_matrices(params, q + dq, q_dot)[0] - _matrices(params, q - dq, q_dot)[0])
                     / (2 * eps))
    mdot = sum(dmass[j] * q_dot[j] for j in range(4))
    expected = mdot @ q_dot - 0.5 * np.array([q_dot @ dmass[i] @ q_dot for i in range(4)])
    np.testing.assert_allclose(conv, expected, rtol=1e-6, atol=1e-6 * np.abs(expected).max())


@pytest.mark.parametrize("preset", ["exact", "paper"])
@pytest.mark.parametrize("q", STATES[1:])
def test_conservative_forces_are_minus_grad_potential(vehicle, preset, q):
    p = model.without_damping(model.parameter_vector(vehicle, preset))
    road, _ = model.input_tables()
    _, force, _ = _matrices(p, q, np.zeros(4))
    eps = 1e-7
    grad = np.zeros(4)
    for j in range(4):
        dq = np.zeros(4)
        dq[j] = eps
        up = model.energies(0.0, np.concatenate([q + dq, np.zeros(4)]), p, road)[1]
        down = model.energies(0.0, np.concatenate([q - dq, np.zeros(4)]), p, road)[1]
        grad[j] = (up - down) / (2 * eps)
    np.testing.assert_allclose(force, -grad, rtol=1e-5, atol=1e-5 * np.abs(grad).max())


def _energy_drift(vehicle, preset, duration=5.0):
    p = model.without_damping(model.parameter_vector(vehicle, preset))
    road, lateral = model.input_tables()
    x0 = np.array([0.0, 0.0, 0.0, 0.0, 0.05, 0.3, -0.2, 0.2])
    n = int(duration / 1e-3) + 1
    series = np.zeros((n, model.N_OUTPUTS))
    status = solve.integrate(p, road, lateral, x0, duration, 1e-3, 1e-10, 1e-12, 1e-3, 0.5,
                             series, np.zeros(model.N_OUTPUTS), np.zeros(model.N_OUTPUTS),
                             np.zeros(solve.N_STATS))
    assert status == solve.STATUS_OK
    state_cols = [model.COLUMN_INDEX[c] for c in ("z_s", "phi_s", "z_uL", "z_uR", "z_s_dot",
                                                   "phi_s_dot", "z_uL_dot", "z_uR_dot")]
    assert series[:, model.COLUMN_INDEX["contact_L"]].min() == 1.0  # stays in contact
    energy = np.array([sum(model.energies(0.0, row[state_cols], p, road)) for row in series])
    kinetic0 = model.energies(0.0, x0, p, road)[0]
    return np.max(np.abs(energy - energy[0])) / kinetic0


def test_energy_is_conserved_exact_preset(vehicle):
    assert _energy_drift(vehicle, "exact") < 1e-6


def test_energy_drifts_without_convective_terms_paper_preset(vehicle):
    # the paper preset drops h, so it is not conservative: its drift is far above the exact one
    assert _energy_drift(vehicle, "paper") > 1e-4
