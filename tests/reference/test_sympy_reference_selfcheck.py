"""Self-checks of the independent SymPy reference of the paper preset.

Everything here must hold in the reference derivation itself (MODEL.md alone),
independently of the main implementation.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

try:  # package-relative import (tests/reference is a package)
    from .sympy_paper import build_paper_reference, instant_centre_roll_centre
except ImportError:  # pragma: no cover - fallback for other import modes
    import os
    import sys

    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from sympy_paper import build_paper_reference, instant_centre_roll_centre


# MODEL.md 3.2 geometry (right side at design; left mirrors)
POINTS = {
    "C": (0.750, 0.350),
    "N": (0.680, 0.560),
    "P": (0.715, 0.180),
    "M": (0.420, 0.540),
    "O": (0.300, 0.190),
    "B": (0.560, 0.700),
    "Tc": (0.450, 0.300),
    "G": (0.000, 0.520),
}
C_CRIT = 11978.0


def make_data(C_c=0.2 * C_CRIT, rho=2.0):
    """Table 1 of MODEL.md 3.1, damper (b) of 3.3, geometry of 3.2."""
    return {
        "m_s": 878.76, "I_x": 247.00, "m_u": 42.27, "I_ux": 1.86,
        "K_s": 38404.0, "K_t": 200e3, "C_t": 352.27, "K_tl": 100e3,
        "R": 0.35, "K_tb": 560.0, "g": 9.81, "C_c": C_c, "rho": rho,
        "ratio_OA": 0.75, "ratio_OTs": 0.60, "L_T": 0.15,
        "Rc0": instant_centre_roll_centre(POINTS),
        "points": dict(POINTS),
    }


@pytest.fixture(scope="module")
def data():
    return make_data()


@pytest.fixture(scope="module")
def ref(data):
    return build_paper_reference(data)


def weight(d):
    return (d["m_s"] + 2 * d["m_u"]) * d["g"]


def mirror_q(q):
    q = np.asarray(q, dtype=float)
    return np.array([q[0], -q[1], q[3], q[2]])


def random_state(rng, amp_z=0.05, amp_phi=0.06, amp_v=0.5):
    q = np.array([rng.uniform(-amp_z, amp_z), rng.uniform(-amp_phi, amp_phi),
                  rng.uniform(-amp_z, amp_z), rng.uniform(-amp_z, amp_z)])
    qd = np.array([rng.uniform(-amp_v, amp_v), rng.uniform(-5 * amp_v, 5 * amp_v),
                   rng.uniform(-amp_v, amp_v), rng.uniform(-amp_v, amp_v)])
    return q, qd


# --- exact kinematics of one right spindle with the chassis at rest (test-only) ---
def _rot(a):
    return np.array([[math.cos(a), math.sin(a)], [-math.sin(a), math.cos(a)]])


def exact_right_spindle(z_u, pts=POINTS, z_s=0.0, phi_s=0.0, rc0=None):
    """Newton solve of |N-M| = l_MN, |P-O| = l_OP for (C_y, phi) with the exact
    rotation R(a) = [[cos a, sin a], [-sin a, cos a]] (MODEL.md 2, 4.1, 4.2)."""
    C0, N0, P0, M0, O0 = (np.array(pts[k], dtype=float) for k in "CNPMO")
    l_MN = np.linalg.norm(N0 - M0)
    l_OP = np.linalg.norm(P0 - O0)
    rc0 = np.array(instant_centre_roll_centre(pts) if rc0 is None else rc0, dtype=float)
    M0 = rc0 + np.array([0.0, z_s]) + _rot(phi_s) @ (M0 - rc0)
    O0 = rc0 + np.array([0.0, z_s]) + _rot(phi_s) @ (O0 - rc0)
    rot = _rot

    def resid(x):
        C = np.array([x[0], C0[1] + z_u])
        N = C + rot(x[1]) @ (N0 - C0)
        P = C + rot(x[1]) @ (P0 - C0)
        return np.array([np.linalg.norm(N - M0) - l_MN, np.linalg.norm(P - O0) - l_OP]), P

    x = np.array([C0[0], 0.0])
    for _ in range(50):
        r, _ = resid(x)
        if np.max(np.abs(r)) < 1e-14:
            break
        J = np.empty((2, 2))
        h = 1e-7
        for j in range(2):
            dx = np.zeros(2)
            dx[j] = h
            J[:, j] = (resid(x + dx)[0] - resid(x - dx)[0]) / (2 * h)
        x = x - np.linalg.solve(J, r)
    r, P = resid(x)
    assert np.max(np.abs(r)) < 1e-12
    return x[0] - C0[0], x[1], P


# ---------------------------------------------------------------------------
def test_build_gives_finite_matrices(data):
    # (its build time is not a test condition; the fixture `ref` builds it once per module)
    ref = build_paper_reference(data)
    q, qd = np.array([0.01, 0.02, -0.01, 0.015]), np.array([0.1, -0.2, 0.3, -0.1])
    assert np.all(np.isfinite(ref.mass_matrix(q))) and ref.mass_matrix(q).shape == (4, 4)
    assert np.all(np.isfinite(ref.generalized_forces(q, qd)))


def test_roll_centre_check_value(data):
    rc = data["Rc0"]
    assert rc[0] == 0.0
    assert rc[1] == pytest.approx(0.0532, rel=1e-3)


def test_arm_length_check_values():
    p = {k: np.array(v) for k, v in POINTS.items()}
    assert np.linalg.norm(p["N"] - p["M"]) == pytest.approx(0.26077, rel=1e-4)
    assert np.linalg.norm(p["P"] - p["O"]) == pytest.approx(0.41512, rel=1e-4)


def test_exact_solver_reproduces_check_values():
    """Validates the test's own exact solver against MODEL.md 3.2."""
    yu_p, ph_p, _ = exact_right_spindle(+0.05)
    yu_m, ph_m, _ = exact_right_spindle(-0.05)
    assert math.degrees(ph_p) == pytest.approx(-1.011, rel=1e-3)
    assert math.degrees(ph_m) == pytest.approx(0.497, rel=1e-3)
    assert yu_p * 1e3 == pytest.approx(-4.76, rel=2e-3)
    assert yu_m * 1e3 == pytest.approx(-2.72, rel=2e-3)


def test_selfcheck_by_construction_static_residual(ref, data):
    # holds by construction: delta_u and l_free are solved from this same residual; it checks
    # only that the solve converged and that Q(0, 0) is that residual
    Q0 = ref.generalized_forces(np.zeros(4), np.zeros(4))
    assert np.max(np.abs(Q0)) < 1e-9 * weight(data)
    assert np.max(np.abs(ref.static_residual)) < 1e-9 * weight(data)


def test_static_tire_deflection(ref, data):
    expected = (data["m_s"] / 2 + data["m_u"]) * data["g"]
    assert data["K_t"] * ref.delta_u == pytest.approx(expected, rel=1e-9)
    assert ref.delta_u == pytest.approx(0.0236, rel=2e-3)


def test_spring_preload_and_free_length(ref, data):
    l0 = ref.kinematics(np.zeros(4))["l_R"]
    assert ref.l0[0] == pytest.approx(l0, rel=1e-14)
    assert ref.spring_preload == pytest.approx(data["K_s"] * (ref.l_free - l0), rel=1e-12)
    # z_s equation: 2 * preload * dl/dz_s = m_s g
    J = ref.jacobians(np.zeros(4))
    assert 2 * ref.spring_preload * J["l_R"][0] == pytest.approx(data["m_s"] * data["g"], rel=1e-9)
    assert ref.l_free > l0  # compressed spring at rest


def test_motion_ratio_check_value(ref):
    J = ref.jacobians(np.zeros(4))
    assert -J["l_R"][3] == pytest.approx(0.738, rel=1e-3)
    assert -J["l_L"][2] == pytest.approx(0.738, rel=1e-3)
    assert J["l_R"][2] == 0.0 and J["l_L"][3] == 0.0


def test_linearized_kinematics_first_order_exact(ref):
    """At design the linearized spindle kinematics must have the slopes of the
    exact kinematics (the neglected terms are second order)."""
    h = 1e-4
    yu_p, ph_p, _ = exact_right_spindle(+h)
    yu_m, ph_m, _ = exact_right_spindle(-h)
    J = ref.jacobians(np.zeros(4))
    assert J["C_Ry"][3] == pytest.approx((yu_p - yu_m) / (2 * h), rel=1e-5, abs=1e-9)
    assert J["phi_R"][3] == pytest.approx((ph_p - ph_m) / (2 * h), rel=1e-5)
    # chassis heave and roll slopes
    for i, kw in ((0, "z_s"), (1, "phi_s")):
        yu_p, ph_p, _ = exact_right_spindle(0.0, **{kw: +h})
        yu_m, ph_m, _ = exact_right_spindle(0.0, **{kw: -h})
        assert J["C_Ry"][i] == pytest.approx((yu_p - yu_m) / (2 * h), rel=1e-5, abs=1e-9)
        assert J["phi_R"][i] == pytest.approx((ph_p - ph_m) / (2 * h), rel=1e-5, abs=1e-9)
    # with the chassis at rest the paper preset is linear in z_u
    k = ref.kinematics([0, 0, 0, 0.05])
    assert k["phi_R"] == pytest.approx(0.05 * J["phi_R"][3], rel=1e-9)
    # and close to the exact values at 50 mm (order of the camber check values)
    _, ph_exact, _ = exact_right_spindle(0.05)
    assert abs(k["phi_R"] - ph_exact) < math.radians(0.5)


def test_mass_matrix_symmetric_positive_definite(ref):
    rng = np.random.default_rng(1)
    for _ in range(25):
        q, _ = random_state(rng)
        M = ref.mass_matrix(q)
        assert np.allclose(M, M.T, rtol=0, atol=1e-12 * np.max(np.abs(M)))
        assert np.min(np.linalg.eigvalsh(0.5 * (M + M.T))) > 0.0


def test_selfcheck_by_construction_mass_matrix_is_hessian_of_T(ref):
    # holds by construction (the reference builds M as the Hessian of T); it guards only the
    # lambdified functions against a mix-up of q and q_dot
    rng = np.random.default_rng(2)
    for _ in range(5):
        q, qd = random_state(rng)
        M = ref.mass_matrix(q)
        assert ref.kinetic_energy(q, qd) == pytest.approx(0.5 * qd @ M @ qd, rel=1e-12)


def test_mass_matrix_mirror(ref):
    rng = np.random.default_rng(3)
    S = np.array([[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 0, 1], [0, 0, 1, 0]], dtype=float)
    for _ in range(10):
        q, _ = random_state(rng)
        assert np.allclose(ref.mass_matrix(mirror_q(q)), S @ ref.mass_matrix(q) @ S,
                           rtol=1e-12, atol=1e-10)


def test_Q_mirror_symmetry(ref):
    rng = np.random.default_rng(4)
    for _ in range(30):
        q, qd = random_state(rng)
        z0 = rng.uniform(-0.03, 0.03, 2)
        z0d = rng.uniform(-0.5, 0.5, 2)
        a_y = rng.uniform(-6, 6)
        Q = ref.generalized_forces(q, qd, z0=tuple(z0), z0_dot=tuple(z0d), a_y=a_y)
        Qm = ref.generalized_forces(mirror_q(q), mirror_q(qd), z0=(z0[1], z0[0]),
                                    z0_dot=(z0d[1], z0d[0]), a_y=-a_y)
        scale = max(1.0, np.max(np.abs(Q)))
        assert np.allclose(Qm, mirror_q(Q), rtol=0, atol=1e-10 * scale)
    # a_y = 0, velocities zero: mirror too
    q = np.array([0.01, 0.02, -0.01, 0.015])
    assert np.allclose(ref.generalized_forces(mirror_q(q), np.zeros(4)),
                       mirror_q(ref.generalized_forces(q, np.zeros(4))), atol=1e-8)


def test_symmetric_state_has_no_roll_moment(ref):
    Q = ref.generalized_forces([0.01, 0.0, -0.02, -0.02], [0.1, 0.0, 0.3, 0.3],
                               z0=(0.01, 0.01), z0_dot=(0.2, 0.2))
    assert abs(Q[1]) < 1e-9 * np.max(np.abs(Q))
    assert Q[2] == pytest.approx(Q[3], rel=1e-12)
    assert ref.kinematics([0.03, 0.0, 0.01, 0.01])["theta_T"] == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("q", [[0.01, 0.03, 0.02, -0.01],       # both tires in contact
                               [-0.02, -0.04, 0.005, 0.03]])    # right wheel lifted
def test_conservative_Q_is_minus_grad_U(ref, q):
    q = np.asarray(q, dtype=float)
    Q = ref.generalized_forces(q, np.zeros(4))
    h = 1e-7
    grad = np.empty(4)
    for i in range(4):
        dq = np.zeros(4)
        dq[i] = h
        grad[i] = (ref.potential_energy(q + dq) - ref.potential_energy(q - dq)) / (2 * h)
    assert np.allclose(Q, -grad, rtol=1e-6, atol=1e-3)


def test_lift_off(ref, data):
    q = np.array([0.0, 0.0, 0.0, ref.delta_u + 0.01])  # right wheel 10 mm above contact
    (F_L, F_R), (in_L, in_R) = ref.tire_forces(q, np.zeros(4))
    assert in_L and not in_R and F_R == 0.0 and F_L > 0.0
    # tire damper can only push: contact but separating fast -> zero force
    (F_L, _), (in_L, _) = ref.tire_forces(np.zeros(4), [0, 0, 20.0, 0])
    assert in_L and F_L == 0.0
    # lifted wheel: Q[3] has no tire force and no lateral-spring part
    k = ref.kinematics(q)
    J = ref.jacobians(q)
    Q = ref.generalized_forces(q, np.zeros(4))
    dl_R = ref.l_free - k["l_R"]
    expected = data["K_s"] * dl_R * J["l_R"][3] - data["m_u"] * data["g"]
    expected -= data["K_tb"] * k["theta_T"] * J["theta_T"][3]
    assert Q[3] == pytest.approx(expected, rel=1e-12)


def test_bilinear_damper(ref, data):
    J = ref.jacobians(np.zeros(4))
    a = J["l_R"][3]  # dl/dz_uR (< 0)
    v = 0.3
    Q0 = ref.generalized_forces(np.zeros(4), np.zeros(4))
    Qb = ref.generalized_forces(np.zeros(4), [0, 0, 0, v])    # bump: compression
    Qr = ref.generalized_forces(np.zeros(4), [0, 0, 0, -v])   # rebound
    tire = data["C_t"] * v
    assert Qb[3] - Q0[3] == pytest.approx(-data["C_c"] * a * a * v - tire, rel=1e-12)
    assert Qr[3] - Q0[3] == pytest.approx(data["rho"] * data["C_c"] * a * a * v + tire, rel=1e-12)


def test_lateral_load_and_roll_direction(ref, data):
    # a_y > 0 pushes the body right: generalized force on phi_s is m_s a_y (G0z - Rc0z) > 0,
    # i.e. right side down (outer wheel in a left-hand turn)
    Q0 = ref.generalized_forces(np.zeros(4), np.zeros(4))
    Q = ref.generalized_forces(np.zeros(4), np.zeros(4), a_y=6.0)
    arm = data["points"]["G"][1] - data["Rc0"][1]
    assert Q[1] - Q0[1] == pytest.approx(data["m_s"] * 6.0 * arm, rel=1e-12)
    # positive roll is resisted (restoring moment)
    assert ref.generalized_forces([0, 0.02, 0, 0], np.zeros(4))[1] < 0
