"""Tests of rollplane.measures (ROADS.md 4-5): hand-made signals, the seat-point kinematics
against finite differences of the chassis-point position, and physical invariants."""
from __future__ import annotations

import math

import numpy as np
import pytest

import rollplane
from rollplane import comfort, measures
from rollplane.kinematics import chassis_point
from rollplane.models.halfcar import static_equilibrium
from rollplane.results import COLUMNS, SimulationResult

FS = 1000.0  # [Hz]


def synthetic_result(duration, signals, fs=FS, preset="exact"):
    """A completed run whose columns are zero except ``signals`` (name -> function of t)."""
    t = np.arange(int(round(duration * fs)) + 1) / fs
    series = np.zeros((t.size, len(COLUMNS)))
    series[:, COLUMNS.index("t")] = t
    series[:, COLUMNS.index("contact_L")] = 1.0
    series[:, COLUMNS.index("contact_R")] = 1.0
    for name, fun in signals.items():
        series[:, COLUMNS.index(name)] = fun(t)
    return SimulationResult(series, "ok", "ok", {"preset": preset})


# ---------------------------------------------------------------------------------------------
# plain signals
# ---------------------------------------------------------------------------------------------

def test_dlc_of_a_sine_is_amplitude_over_root_two_static():
    static, amplitude = 4725.0, 600.0
    t = np.arange(4000) / 1000.0                # 4 s = 20 whole periods of 5 Hz
    force = static + amplitude * np.sin(2 * np.pi * 5.0 * t)
    assert measures.dynamic_load_coefficient(force, static) == pytest.approx(
        amplitude / math.sqrt(2) / static, rel=1e-12)
    # an offset does not change it (standard deviation, ROADS.md 5)
    assert measures.dynamic_load_coefficient(force + 100.0, static) == pytest.approx(
        amplitude / math.sqrt(2) / static, rel=1e-12)
    with pytest.raises(ValueError, match="static_load"):
        measures.dynamic_load_coefficient(force, 0.0)


def test_liftoff_fraction_counts_lifted_samples():
    contact = np.ones(1000)
    contact[100:137] = 0.0
    contact[900:913] = 0.0
    assert measures.liftoff_fraction(contact) == pytest.approx(50 / 1000, abs=0)
    assert measures.liftoff_fraction(np.ones(10)) == 0.0
    with pytest.raises(ValueError, match="contact must hold only 0"):
        measures.liftoff_fraction([1.0, 0.5])


def test_travel_statistics_of_a_sine_with_a_limit():
    amplitude, limit = 0.03, 0.02
    t = np.arange(200_000) / 200_000.0          # 1 s, 10 whole periods, fine sampling
    travel = amplitude * np.sin(2 * np.pi * 10.0 * t)
    out = measures.travel_statistics(travel, limit)
    assert out["rms_m"] == pytest.approx(amplitude / math.sqrt(2), rel=1e-9)
    assert out["max_m"] == pytest.approx(amplitude, rel=1e-6)
    assert out["compression_max_m"] == pytest.approx(amplitude, rel=1e-6)
    assert out["rebound_max_m"] == pytest.approx(amplitude, rel=1e-6)
    assert out["max_over_limit"] == pytest.approx(amplitude / limit, rel=1e-6)
    # fraction of a period with |sin| > l/A: 1 - (2/pi) asin(l/A)
    assert out["exceedance_fraction"] == pytest.approx(
        1.0 - 2.0 / math.pi * math.asin(limit / amplitude), abs=1e-4)
    one_sided = measures.travel_statistics(np.abs(travel))
    assert one_sided["rebound_max_m"] == 0.0 and "limit_m" not in one_sided
    with pytest.raises(ValueError, match="travel_limit_m"):
        measures.travel_statistics(travel, -0.01)


def test_rms_and_validation():
    assert measures.rms([3.0, -3.0, 3.0, -3.0]) == 3.0
    with pytest.raises(ValueError, match="finite"):
        measures.rms([1.0, float("nan")])
    with pytest.raises(ValueError, match="non-empty 1-D"):
        measures.rms([])


# ---------------------------------------------------------------------------------------------
# run measures on hand-made runs
# ---------------------------------------------------------------------------------------------

def test_tire_travel_and_angle_measures_of_a_synthetic_run(vehicle):
    statics = static_equilibrium(vehicle)
    static_dl = measures.static_strut_deflection(statics)
    lead_in = 2.0
    f0 = 2.0  # [Hz]; 10 whole periods after the lead-in

    def after(t, values):
        # garbage during the lead-in, which must not count
        return np.where(t < lead_in, 1e3, values)

    result = synthetic_result(7.0 - 1.0 / FS, {
        "F_tL": lambda t: after(t, statics.tire_load[0] + 500.0 * np.sin(2 * np.pi * f0 * t)),
        "F_tR": lambda t: after(t, statics.tire_load[1] + 800.0 * np.cos(2 * np.pi * f0 * t)),
        "contact_R": lambda t: np.where((t >= 3.0) & (t < 3.25), 0.0, 1.0),
        "dl_L": lambda t: after(t, static_dl[0] + 0.01 * np.sin(2 * np.pi * f0 * t)),
        "dl_R": lambda t: after(t, static_dl[1] + 0.004),
        "camber_L_deg": lambda t: after(t, 0.5 * np.sin(2 * np.pi * f0 * t)),
        "camber_R_deg": lambda t: after(t, np.full_like(t, -0.2)),
        "roll_deg": lambda t: after(t, 0.3 * np.sin(2 * np.pi * f0 * t)),
        "nlt": lambda t: after(t, np.full_like(t, 0.1)),
    })
    tires = measures.tire_measures(result, vehicle, lead_in)
    assert tires["dlc_L"] == pytest.approx(500 / math.sqrt(2) / statics.tire_load[0], rel=1e-9)
    assert tires["dlc_R"] == pytest.approx(800 / math.sqrt(2) / statics.tire_load[1], rel=1e-9)
    assert tires["liftoff_fraction_L"] == 0.0
    assert tires["liftoff_fraction_R"] == pytest.approx(0.25 / 5.0, abs=1e-12)
    travel = measures.travel_measures(result, vehicle, lead_in, travel_limit_m=0.008)
    assert travel["travel_rms_L_m"] == pytest.approx(0.01 / math.sqrt(2), rel=1e-9)
    assert travel["travel_rms_R_m"] == pytest.approx(0.004, rel=1e-9)
    assert travel["travel_max_m"] == pytest.approx(0.01, rel=1e-6)
    assert travel["travel_rms_m"] == travel["travel_rms_L_m"]
    assert travel["travel_rebound_max_R_m"] == 0.0
    assert travel["travel_exceedance_fraction_R"] == 0.0
    angles = measures.angle_measures(result, lead_in)
    assert angles["camber_rms_L_deg"] == pytest.approx(0.5 / math.sqrt(2), rel=1e-9)
    assert angles["camber_rms_R_deg"] == pytest.approx(0.2, rel=1e-12)
    assert angles["roll_rms_deg"] == pytest.approx(0.3 / math.sqrt(2), rel=1e-9)
    assert angles["nlt_rms"] == pytest.approx(0.1, rel=1e-12)


def test_weighted_vertical_of_a_synthetic_sine_is_the_weighting_times_amplitude(vehicle):
    f0, amplitude = 6.3, 1.2
    result = synthetic_result(12.0, {"z_s_ddot": lambda t: amplitude * np.sin(2 * np.pi * f0 * t)})
    out = measures.comfort_axes(result, vehicle, lead_in_s=4.0)
    expected = comfort.weighting_magnitude("Wk", f0) * amplitude / math.sqrt(2)
    assert out["a_w_vertical_m_s2"] == pytest.approx(expected, rel=3e-3)
    assert out["a_w_lateral_m_s2"] == 0.0 and out["crest_factor_lateral"] is None
    assert out["a_w_total_m_s2"] == pytest.approx(out["a_w_vertical_m_s2"], rel=1e-12)
    assert out["evaluated_duration_s"] == pytest.approx(8.0 + 1 / FS)
    assert out["comfort_reaction"] == comfort.comfort_reaction(out["a_w_total_m_s2"])


def test_vector_total_uses_the_seat_factors(vehicle):
    # a pure roll about the roll centre: at the seat both a lateral and a vertical signal
    result = synthetic_result(10.0, {
        "phi_s": lambda t: 0.01 * np.sin(2 * np.pi * 1.5 * t),
        "phi_s_dot": lambda t: 0.01 * 2 * np.pi * 1.5 * np.cos(2 * np.pi * 1.5 * t),
        "phi_s_ddot": lambda t: -0.01 * (2 * np.pi * 1.5) ** 2 * np.sin(2 * np.pi * 1.5 * t)})
    out = measures.comfort_axes(result, vehicle, 3.0, seat_offset=(-0.4, 0.0))
    assert out["a_w_total_m_s2"] == pytest.approx(
        math.hypot(1.4 * out["a_w_lateral_m_s2"], out["a_w_vertical_m_s2"]), rel=1e-12)
    assert out["a_w_vertical_m_s2"] > 0.0 and out["a_w_lateral_m_s2"] > 0.0


def test_run_validation(vehicle):
    result = synthetic_result(3.0, {})
    with pytest.raises(ValueError, match="leaves less than 1 s"):
        measures.tire_measures(result, vehicle, 2.5)
    with pytest.raises(ValueError, match="lead_in_s"):
        measures.angle_measures(result, -1.0)
    failed = SimulationResult(result.series, "failed", "run failed at t = 1 s: diverged", {})
    with pytest.raises(ValueError, match="did not complete"):
        measures.run_measures(failed, vehicle, 0.0)
    uneven = result.series.copy()
    uneven[5, COLUMNS.index("t")] += 3e-4
    with pytest.raises(ValueError, match="not uniformly spaced"):
        measures.sample_rate(SimulationResult(uneven, "ok", "ok", {}))
    with pytest.raises(ValueError, match="seat_offset"):
        measures.default_seat_point(vehicle, (0.1,))


# ---------------------------------------------------------------------------------------------
# seat-point kinematics
# ---------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def lateral_run(vehicle):
    # rounded-step lateral acceleration: several degrees of roll and a large roll rate, so that
    # the centripetal term phi_dot^2 (X - Rc) matters
    return {preset: rollplane.simulate(vehicle, preset=preset, input="lateral", duration=1.2,
                                       output_rate=4000.0, rtol=1e-10, atol=1e-12)
            for preset in ("exact", "paper")}


@pytest.mark.parametrize("preset", ["exact", "paper"])
def test_seat_acceleration_is_the_second_derivative_of_the_position(vehicle, lateral_run, preset):
    result = lateral_run[preset]
    seat = measures.default_seat_point(vehicle, (-0.35, 0.1))
    motion = measures.chassis_point_motion(result, vehicle, seat)
    # the position from Eq. 1 / Eq. 3 directly, then central differences
    rc = vehicle.roll_centre
    pos = np.array([chassis_point(seat[0], seat[1], rc[0], rc[1], a, b, preset == "exact")[:2]
                    for a, b in zip(result["z_s"], result["phi_s"])])
    dt = 1.0 / 4000.0
    for k, axis in enumerate("yz"):
        x = pos[:, k]
        velocity_fd = (x[2:] - x[:-2]) / (2 * dt)
        acceleration_fd = (x[2:] - 2 * x[1:-1] + x[:-2]) / dt ** 2
        scale_v = np.max(np.abs(motion[f"{axis}_dot"]))
        scale_a = np.max(np.abs(motion[f"{axis}_ddot"]))
        assert np.max(np.abs(velocity_fd - motion[f"{axis}_dot"][1:-1])) < 1e-5 * scale_v
        assert np.max(np.abs(acceleration_fd - motion[f"{axis}_ddot"][1:-1])) < 1e-4 * scale_a
    if preset == "exact":
        # the centripetal term is resolved by the check: it is far above the tolerance
        w2 = result["phi_s_dot"] ** 2
        centripetal = np.max(np.abs((motion["y"] - rc[0]) * w2))
        assert centripetal > 30 * 1e-4 * np.max(np.abs(motion["y_ddot"]))


def test_seat_at_the_cg_matches_the_model_cg_columns(vehicle, lateral_run):
    # the seat's default point is the centreline at G's height = G for this vehicle
    assert measures.default_seat_point(vehicle) == tuple(vehicle.sprung.cg)
    for preset, result in lateral_run.items():
        motion = measures.chassis_point_motion(result, vehicle, vehicle.sprung.cg)
        np.testing.assert_allclose(motion["z_ddot"], result["z_G_ddot"], rtol=0, atol=1e-10)
        np.testing.assert_allclose(motion["y_ddot"], result["y_G_ddot"], rtol=0, atol=1e-10)


def test_lateral_specific_force_hand_values():
    g = 9.81
    # at rest, rolled right side down by phi: the accelerometer reads -g sin(phi)
    assert measures.lateral_specific_force(0.0, 0.0, 0.05, g) == pytest.approx(-g * math.sin(0.05))
    # a steady left-hand turn (a_y > 0 toward the right wheel), level body: the seat pushes the
    # occupant toward the turn centre (-y)
    assert measures.lateral_specific_force(0.0, 0.0, 0.0, g, a_y=6.0) == pytest.approx(-6.0)
    with pytest.raises(ValueError, match="gravity"):
        measures.lateral_specific_force(0.0, 0.0, 0.0, 0.0)


def test_lateral_specific_force_linearises_to_h_phi_ddot_minus_g_phi(vehicle):
    # small anti-phase road input: ROADS.md 4's linearised f_y = h phi_ddot - g phi
    result = rollplane.simulate(vehicle, input="bump", amplitude=0.002, wheel="right", speed=5.0,
                                duration=1.5)
    seat = measures.seat_accelerations(result, vehicle)
    h = vehicle.sprung.cg[1] - vehicle.roll_centre[1]
    linear = h * result["phi_s_ddot"] - vehicle.gravity * result["phi_s"]
    assert np.max(np.abs(seat["lateral"] - linear)) < 1e-3 * np.max(np.abs(linear))
    coefficients = measures.linear_seat_coefficients(vehicle)
    assert coefficients["lateral"]["phi_s_ddot"] == pytest.approx(h, rel=1e-12)
    assert coefficients["lateral"]["phi_s"] == -vehicle.gravity
    assert coefficients["vertical"] == {"z_s_ddot": 1.0, "phi_s_ddot": pytest.approx(0.0, abs=1e-15)}


def test_static_travel_is_zero_at_rest(vehicle):
    statics = static_equilibrium(vehicle)
    at_rest = rollplane.simulate(vehicle, input="none", duration=1.5)
    static_dl = measures.static_strut_deflection(statics)
    assert at_rest["dl_L"][0] == pytest.approx(static_dl[0], abs=1e-12)
    travel = measures.travel_measures(at_rest, vehicle, 0.0)
    assert travel["travel_max_m"] < 1e-9
    out = measures.run_measures(at_rest, vehicle, 0.0)
    assert out["dlc_L"] < 1e-9 and out["liftoff_fraction_R"] == 0.0
    assert out["a_w_vertical_m_s2"] < 1e-9
