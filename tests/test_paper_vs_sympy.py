"""Tier 1: the `paper` preset's M(q) and Q(q, q_dot) against an independent SymPy derivation.

The reference (tests/reference/sympy_paper.py) was derived from MODEL.md alone, by Lagrange from the
energies, without looking at the implementation; its data come from MODEL.md's tables, so the
packaged vehicle file is checked too.
"""
from __future__ import annotations

import numpy as np
import pytest

from rollplane.models import halfcar as model
from reference.sympy_paper import build_paper_reference, default_data

ZETA_C, RHO = 0.2, 2.0


@pytest.fixture(scope="module")
def reference():
    return build_paper_reference(default_data(C_c=ZETA_C * 11978.0, rho=RHO))


@pytest.fixture(scope="module")
def params(vehicle):
    v = vehicle.with_damper("bilinear_0.2_2")
    return model.parameter_vector(v, "paper")


def _ours(params, q, q_dot, z0=(0.0, 0.0), z0_dot=(0.0, 0.0), a_y=0.0):
    p = model.set_steady_inputs(params.copy(), z0=z0, z0_dot=z0_dot, a_y=a_y)
    road, lateral = model.input_tables()
    mass, force, conv = np.zeros((4, 4)), np.zeros(4), np.zeros(4)
    x = np.concatenate([q, q_dot])
    assert model.equations_of_motion(0.0, x, p, road, lateral, mass, force, conv,
                                     np.zeros(0)) == model.STATUS_OK
    return mass, force, conv


def test_statics_match_reference(vehicle, reference):
    statics = model.static_equilibrium(vehicle)
    assert statics.spring_free_length[1] == pytest.approx(reference.l_free, rel=1e-12)
    assert statics.tire_deflection[1] == pytest.approx(reference.delta_u, rel=1e-12)
    assert statics.spring_preload[1] == pytest.approx(reference.spring_preload, rel=1e-10)
    assert vehicle.roll_centre[1] == pytest.approx(reference.data["Rc0"][1], rel=1e-12)


def _random_state(rng, scale=1.0):
    q = rng.uniform(-1, 1, 4) * np.array([0.04, 0.05, 0.05, 0.05]) * scale
    q_dot = rng.uniform(-1, 1, 4) * np.array([0.5, 0.5, 1.0, 1.0])
    return q, q_dot


def test_mass_matrix_matches_sympy(params, reference, rng):
    for _ in range(25):
        q, q_dot = _random_state(rng)
        mass, _, conv = _ours(params, q, q_dot)
        expected = reference.mass_matrix(q)
        np.testing.assert_allclose(mass, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
        assert np.all(conv == 0.0)  # the paper preset drops h


def test_generalized_forces_match_sympy(params, reference, rng):
    for _ in range(40):
        q, q_dot = _random_state(rng)
        z0 = tuple(rng.uniform(-0.06, 0.06, 2))
        z0_dot = tuple(rng.uniform(-1.0, 1.0, 2))
        a_y = float(rng.uniform(-6, 6))
        _, force, _ = _ours(params, q, q_dot, z0, z0_dot, a_y)
        expected = reference.generalized_forces(q, q_dot, z0=z0, z0_dot=z0_dot, a_y=a_y)
        scale = np.abs(expected).max()
        np.testing.assert_allclose(force, expected, rtol=1e-9, atol=1e-9 * scale)


def test_lifted_wheel_forces_match_sympy(params, reference, rng):
    # right wheel lifted off (z_uR above delta_u + z0R), left in contact, and both lifted
    for z_u in ((0.0, 0.04), (0.05, 0.045)):
        q = np.array([0.01, 0.02, z_u[0], z_u[1]])
        q_dot = rng.uniform(-0.5, 0.5, 4)
        _, force, _ = _ours(params, q, q_dot)
        expected = reference.generalized_forces(q, q_dot)
        np.testing.assert_allclose(force, expected, rtol=1e-9,
                                   atol=1e-9 * np.abs(expected).max())


def test_kinematics_match_sympy(params, reference, rng):
    from rollplane import kinematics as kin

    for _ in range(10):
        q, _ = _random_state(rng)
        expected = reference.kinematics(q)
        for side, name in ((0, "L"), (1, "R")):
            off = model.SIDE_OFFSET[side]
            out = kin.side_kinematics(params[off:off + kin.N_GEO], q[0], q[1], q[2 + side], 0, 0,
                                      0, False)
            assert out[1] - params[off + kin.GEO_C0Y] == pytest.approx(expected[f"y_u{name}"],
                                                                       abs=1e-12)
            assert out[2] == pytest.approx(expected[f"phi_{name}"], abs=1e-12)
            assert out[9] == pytest.approx(expected[f"l_{name}"], abs=1e-12)
            assert out[17] == pytest.approx(expected[f"s_{name}"], abs=1e-12)
