"""Simulation: invariants (mirror symmetry, no roll under equal profiles, damper power), wheel
lift-off, convergence under a tightened tolerance, inputs as arrays, errors and the result object."""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

import rollplane
from rollplane import damper as damper_mod
from rollplane.inputs import LateralProfile, RoadProfile, rounded_pulse, rounded_step

ISSUE_COLUMNS = ("t, z_s, phi_s, z_uL, z_uR, z_s_dot, phi_s_dot, z_uL_dot, z_uR_dot, z_s_ddot, "
                 "roll_deg, roll_rate_deg_s, camber_L_deg, camber_R_deg, y_uL, y_uR, s_L, s_R, "
                 "dl_L, dl_R, dl_dot_L, dl_dot_R, f_spring_L, f_spring_R, f_damper_L, f_damper_R, "
                 "theta_T, F_tL, F_tR, contact_L, contact_R, nlt, z_0L, z_0R, a_y").split(", ")
MIRROR_PAIRS = [("z_uL", "z_uR", 1), ("camber_L_deg", "camber_R_deg", 1), ("F_tL", "F_tR", 1),
                ("dl_L", "dl_R", 1), ("y_uL", "y_uR", -1), ("s_L", "s_R", -1),
                ("z_0L", "z_0R", 1), ("f_damper_L", "f_damper_R", 1)]


def test_columns_as_specified():
    r = rollplane.simulate(input="bump", speed=3.0, duration=0.05)
    assert list(r.columns[:len(ISSUE_COLUMNS)]) == ISSUE_COLUMNS
    df = r.to_pandas()
    assert list(df.columns) == list(r.columns)
    assert df.attrs["units"]["roll_deg"] == "deg"
    assert np.allclose(np.diff(r.time), 1e-3)


@pytest.mark.parametrize("preset", ["exact", "paper"])
def test_mirror_symmetry_of_the_equations(vehicle, preset, rng):
    """Mirrored state (phi -> -phi, left <-> right) gives the mirrored state derivative."""
    from rollplane.models import halfcar as model

    p = model.parameter_vector(vehicle.with_damper("bilinear_0.1_5"), preset)
    road, lateral = model.input_tables()
    swap = np.array([0, 1, 3, 2, 4, 5, 7, 6])
    sign = np.array([1, -1, 1, 1, 1, -1, 1, 1])
    work = np.zeros(24)
    for _ in range(20):
        x = rng.uniform(-1, 1, 8) * np.array([0.03, 0.05, 0.04, 0.04, 0.5, 0.5, 1, 1])
        dx, dx_mirror = np.zeros(8), np.zeros(8)
        model.evaluate(0.0, x, p, road, lateral, dx, work, np.zeros(0))
        model.evaluate(0.0, (sign * x)[swap], p, road, lateral, dx_mirror, work, np.zeros(0))
        np.testing.assert_allclose(dx_mirror, (sign * dx)[swap], rtol=1e-10,
                                   atol=1e-10 * np.abs(dx).max())


@pytest.mark.parametrize("preset", ["exact", "paper"])
def test_mirror_symmetry_left_and_right_bump(vehicle, preset):
    # at a tight tolerance, so that the two step sequences' errors are far below the check
    kwargs = dict(preset=preset, input="bump", speed=5.0, duration=1.5, damper="bilinear_0.1_5",
                  rtol=1e-10, atol=1e-13)
    right = rollplane.simulate(vehicle, wheel="right", **kwargs)
    left = rollplane.simulate(vehicle, wheel="left", **kwargs)
    tol = 1e-7
    for name, sign in (("z_s", 1), ("z_s_ddot", 1), ("nlt", 1), ("theta_T", -1), ("roll_deg", -1)):
        np.testing.assert_allclose(left[name], sign * right[name],
                                   atol=tol * np.abs(right[name]).max())
    for a, b, sign in MIRROR_PAIRS:
        np.testing.assert_allclose(left[a], sign * right[b], atol=tol * np.abs(right[b]).max())


@pytest.mark.parametrize("preset", ["exact", "paper"])
def test_equal_profiles_give_no_roll(vehicle, preset):
    r = rollplane.simulate(vehicle, preset=preset, input="pothole", wheel="both", speed=8.0,
                           duration=1.0, damper="bilinear_0.1_5")
    assert np.abs(r["z_s"]).max() > 1e-3  # it did move
    assert np.abs(r["roll_deg"]).max() < 1e-10
    np.testing.assert_allclose(r["camber_L_deg"], r["camber_R_deg"], atol=1e-10)


@pytest.mark.parametrize("damper", ["bilinear_0.1_5", "bilinear_0.2_2", "linear"])
def test_damper_power_never_positive(vehicle, damper):
    for input in ("bump", "pothole"):
        r = rollplane.simulate(vehicle, input=input, speed=9.0, duration=1.5, damper=damper)
        for side in ("L", "R"):
            power_absorbed = r[f"f_damper_{side}"] * r[f"dl_dot_{side}"]
            assert power_absorbed.min() >= 0.0


def test_bilinear_damper_force_sign_and_slopes(vehicle):
    d = vehicle.dampers["bilinear_0.1_5"]
    c_crit = vehicle.critical_damping
    v = np.array([-0.5, -0.1, 0.0, 0.1, 0.5])
    f = d.force_at(v)
    np.testing.assert_allclose(f[v > 0], 0.1 * c_crit * v[v > 0], rtol=1e-14)
    np.testing.assert_allclose(f[v < 0], 5 * 0.1 * c_crit * v[v < 0], rtol=1e-14)
    assert f[2] == 0.0
    assert np.all(np.sign(f) == np.sign(v))


@pytest.mark.parametrize("zeta_c, rho", [(0.1, 5.0), (0.2, 2.0)])
def test_equivalent_linear_coefficient_of_the_paper_dampers(vehicle, zeta_c, rho):
    c = damper_mod.equivalent_linear_coefficient(zeta_c, rho, vehicle.critical_damping)
    assert c == pytest.approx(3593.4, rel=1e-12)
    assert vehicle.dampers[f"bilinear_{zeta_c:g}_{rho:g}"].equivalent_linear() == \
        pytest.approx(3593.4, rel=1e-12)


def test_multistage_and_tabulated_dampers():
    d = damper_mod.multistage(2000.0, 0.1, 500.0, 6000.0, 0.2, 1000.0)
    assert d.force_at(0.05) == pytest.approx(100.0)
    assert d.force_at(0.3) == pytest.approx(2000 * 0.1 + 500 * 0.2)        # blow-off slope
    assert d.force_at(-0.3) == pytest.approx(-(6000 * 0.2 + 1000 * 0.1))
    t = damper_mod.tabulated([-1.0, -0.2, 0.2, 1.0], [-4000.0, -1200.0, 500.0, 1500.0])
    assert t.force_at(0.0) == 0.0 and t.force_at(0.6) == pytest.approx(1000.0)
    with pytest.raises(ValueError, match="decrease"):
        damper_mod.tabulated([-1.0, 0.5, 1.0], [-1.0, 5.0, 3.0])
    with pytest.raises(ValueError, match="origin"):
        damper_mod.Damper("offset", "tabulated", (-1.0, 1.0), (-900.0, 1100.0))


@pytest.mark.parametrize("case", [dict(input="pothole", speed=10.0),
                                  dict(input="bump", amplitude=0.15, speed=10.0)])
def test_wheel_lift_off_run_completes(vehicle, case):
    r = rollplane.simulate(vehicle, duration=2.0, **case)
    assert r.ok, r.message
    airborne = r["contact_R"] == 0.0
    assert airborne.any()
    assert np.all(r["F_tR"][airborne] == 0.0)
    assert np.all(r["F_yR"][airborne] == 0.0)
    np.testing.assert_allclose(r["nlt"][airborne], 1.0)
    assert np.all(np.isfinite(r.series))


def _peaks(result, names=("z_s_ddot", "roll_deg", "camber_L_deg", "camber_R_deg", "nlt")):
    p = result.peaks()
    return np.array([p[n] for n in names])


CONVERGENCE_CASES = [dict(input="bump", speed=3.0), dict(input="pothole", speed=9.0),
                     dict(input="bump", speed=15.0), dict(input="pothole", speed=12.0),
                     dict(input="lateral", duration=4.0)]


@pytest.mark.parametrize("preset", ["exact", "paper"])
@pytest.mark.parametrize("case", CONVERGENCE_CASES, ids=lambda c: f"{c['input']}{c.get('speed', '')}")
def test_peaks_converge_when_tolerance_tightened_100x(vehicle, preset, case):
    case = dict(dict(duration=3.0, damper="bilinear_0.1_5"), **case)
    coarse = rollplane.simulate(vehicle, preset=preset, **case)
    fine = rollplane.simulate(vehicle, preset=preset, rtol=coarse.metadata["rtol"] / 100,
                              atol=coarse.metadata["atol"] / 100, **case)
    a, b = _peaks(coarse), _peaks(fine)
    assert np.all(np.abs(a - b) <= 0.005 * np.abs(b) + 1e-9), (a, b)


def test_road_profile_arrays_reproduce_the_analytic_pulse(vehicle):
    speed, duration = 4.0, 1.5
    x = np.arange(0.0, speed * duration + 1.0, 0.002)
    z, z_dot = np.vectorize(rounded_pulse)(x / speed, 0.05, 0.4, speed)
    road = RoadProfile(x, np.zeros_like(x), z, np.zeros_like(x), z_dot / speed)
    from_arrays = rollplane.simulate(vehicle, input="road", road=road, speed=speed,
                                     duration=duration)
    analytic = rollplane.simulate(vehicle, input="bump", speed=speed, duration=duration)
    np.testing.assert_allclose(from_arrays["z_0R"], analytic["z_0R"], atol=1e-8)
    np.testing.assert_allclose(_peaks(from_arrays), _peaks(analytic), rtol=2e-3)


def test_lateral_profile_arrays_reproduce_the_rounded_step(vehicle):
    t = np.arange(0.0, 4.001, 0.001)
    a_y = np.vectorize(rounded_step)(t, 6.0, 10.0)
    from_arrays = rollplane.simulate(vehicle, input="lateral", lateral=LateralProfile(t, a_y),
                                     duration=4.0)
    analytic = rollplane.simulate(vehicle, input="lateral", duration=4.0)
    np.testing.assert_allclose(_peaks(from_arrays), _peaks(analytic), rtol=1e-3)


def test_lateral_step_rolls_right_side_down_and_outer_wheel_loaded(vehicle):
    r = rollplane.simulate(vehicle, input="lateral", duration=4.0)
    assert r.tail_mean("roll_deg") > 0  # a_y > 0 pushes right: right side down (MODEL.md 2)
    assert r.tail_mean("F_tR") > r.tail_mean("F_tL")


def test_run_beyond_the_linkage_fails_with_time_and_cause(vehicle):
    r = rollplane.simulate(vehicle, input="bump", amplitude=0.6, speed=3.0, duration=1.0)
    assert r.status == "failed"
    assert re.search(r"t = \d+\.\d+ s", r.message) and "assemble" in r.message
    assert np.all(np.isfinite(r.series)) and r.series.shape[0] < 1001
    with pytest.raises(rollplane.SimulationError):
        r.raise_for_status()


def test_unknown_and_inapplicable_options_are_rejected(vehicle):
    with pytest.raises(TypeError):
        rollplane.simulate(vehicle, input="bump", speeed=3.0)
    with pytest.raises(ValueError, match="a_max"):
        rollplane.simulate(vehicle, input="bump", a_max=3.0)
    with pytest.raises(ValueError, match="amplitude"):
        rollplane.simulate(vehicle, input="lateral", amplitude=0.05)
    with pytest.raises(ValueError, match="zeta_c"):
        rollplane.simulate(vehicle, input="bump", zeta_c=0.1)
    with pytest.raises(ValueError, match="input"):
        rollplane.simulate(vehicle, input="bumpy")
    with pytest.raises(ValueError, match="speed"):
        rollplane.simulate(vehicle, input="bump", speed=float("nan"))
    with pytest.raises(ValueError, match="preset"):
        rollplane.simulate(vehicle, preset="approximate")


def test_bilinear_by_parameters_equals_named_damper(vehicle):
    named = rollplane.simulate(vehicle, input="bump", duration=1.0, damper="bilinear_0.1_5")
    params = rollplane.simulate(vehicle, input="bump", duration=1.0, damper="bilinear",
                                zeta_c=0.1, rho=5.0)
    np.testing.assert_array_equal(named.series, params.series)


def test_batch_equals_single_runs(vehicle):
    cases = [dict(input=i, speed=s, damper=d, duration=1.0)
             for i in ("bump", "pothole") for s in (3.0, 11.0) for d in ("linear", "bilinear_0.1_5")]
    batch = rollplane.simulate_many(cases, vehicle)
    peaks = rollplane.simulate_many(cases, vehicle, series=False)
    for case, result, (_, row) in zip(cases, batch, peaks.iterrows()):
        single = rollplane.simulate(vehicle, **case)
        np.testing.assert_array_equal(result.series, single.series)
        assert row["peak_roll_deg"] == single.peaks()["roll_deg"]
        assert row["jacking_m"] == pytest.approx(single.tail_mean("z_s"), rel=1e-12, abs=1e-15)


def test_result_csv_round_trip(tmp_path):
    import pandas as pd

    r = rollplane.simulate(input="pothole", speed=5.0, duration=0.5)
    r.to_csv(tmp_path / "ts.csv")
    df = pd.read_csv(tmp_path / "ts.csv")
    np.testing.assert_allclose(df.to_numpy(), r.series, rtol=1e-9, atol=1e-12)
    assert not list(tmp_path.glob(".*part"))

