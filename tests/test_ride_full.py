"""Ride on the full vehicle (FULLCAR.md 5-6, ROADS.md 4-5): body-point accelerations, measures,
the ``ride`` command on a full vehicle."""
from __future__ import annotations

import json
import tomllib

import numpy as np
import pytest

import rollplane
from rollplane import measures, ride
from rollplane.models import fullcar
from rollplane.cli import main
from rollplane.vehicle import default_full_vehicle_text, full_vehicle_from_dict, load_vehicle


@pytest.fixture(scope="module")
def full():
    return load_vehicle(model="full")


@pytest.fixture(scope="module")
def bump_run(full):
    """A front-right bump (the rear right wheel meets it L / V later): heave, pitch and roll."""
    return {preset: rollplane.simulate(full, preset=preset, input="bump", speed=6.0,
                                       wheel="right", duration=1.5)
            for preset in ("paper", "exact")}


@pytest.fixture(scope="module")
def short_road(full):
    return ride.random_road_input(ride.road_spec("C", vehicle=full, length_m=200.0))


def _hand(result, x, y, h):
    """Small-angle body point accelerations from the q, q_ddot columns (independent of the
    chassis-point code): vertical z_s_ddot - x theta_ddot - y phi_ddot; lateral specific force
    h phi_ddot - g phi; longitudinal a_x + h theta_ddot - g theta (h: height above the roll
    axis)."""
    g = 9.81
    return {"vertical": result["z_s_ddot"] - x * result["theta_s_ddot"]
            - y * result["phi_s_ddot"],
            "lateral": h * result["phi_s_ddot"] - g * result["phi_s"],
            "longitudinal": result["a_x"] + h * result["theta_s_ddot"] - g * result["theta_s"]}


def test_roll_axis_at_the_axles_is_their_roll_centre(full):
    assert fullcar.roll_axis_at(full, full.sprung.a) == pytest.approx(full.front.roll_centre)
    assert fullcar.roll_axis_at(full, -full.sprung.b) == pytest.approx(full.rear.roll_centre)
    assert fullcar.roll_axis_at(full, 0.0) == pytest.approx(fullcar.roll_axis(full))


def test_seat_vertical_acceleration_matches_the_hand_formula(full, bump_run):
    x, y, dz = 0.95, -0.35, 0.05
    h = full.sprung.cg[1] + dz - fullcar.roll_axis_at(full, x)[1]
    # paper preset: the small-angle chassis makes the vertical formula exact
    result = bump_run["paper"]
    seat = measures.seat_accelerations(result, full, (x, y, dz))
    hand = _hand(result, x, y, h)
    assert np.max(np.abs(result["theta_s_ddot"])) > 0.5
    assert np.max(np.abs(result["phi_s_ddot"])) > 0.5
    np.testing.assert_allclose(seat["vertical"], hand["vertical"], rtol=0, atol=1e-9)
    # exact preset: the hand formula holds to the small-angle error
    result = bump_run["exact"]
    seat = measures.seat_accelerations(result, full, (x, y, dz))
    hand = _hand(result, x, y, h)
    for axis in ("vertical", "lateral", "longitudinal"):
        scale = np.max(np.abs(hand[axis]))
        assert scale > 0.05
        assert np.max(np.abs(seat[axis] - hand[axis])) < 0.02 * scale, axis
    np.testing.assert_array_equal(seat["pitch"], result["theta_s_ddot"])
    np.testing.assert_array_equal(seat["roll"], result["phi_s_ddot"])


def test_default_seat_is_the_cg_columns_of_the_core(full, bump_run):
    # the core's z_G_ddot, y_G_ddot: the same point at the CG station
    result = bump_run["exact"]
    motion = measures.chassis_point_motion(result, full, measures.default_seat_point(full))
    np.testing.assert_allclose(motion["z_ddot"], result["z_G_ddot"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(motion["y_ddot"], result["y_G_ddot"], rtol=0, atol=1e-9)


def test_pitch_free_response_accelerations_are_the_derivatives_of_the_position(full):
    # released pitched (and a little rolled) from rest: differentiate the sampled seat position
    x0 = np.zeros(fullcar.N_STATE)
    x0[1], x0[2] = 0.04, 0.01
    result = rollplane.simulate(full, input="none", duration=1.0, initial_state=x0,
                                output_rate=8000.0, rtol=1e-10, atol=1e-12)
    assert np.max(np.abs(result["theta_s"])) == pytest.approx(0.04, rel=1e-6)
    motion = measures.chassis_point_motion(result, full, (-1.15, 0.4, 0.8))
    dt = result.time[1] - result.time[0]
    for axis in ("x", "y", "z"):
        fd = np.gradient(np.gradient(motion[axis], dt), dt)
        inner = slice(5, -5)
        scale = np.max(np.abs(motion[f"{axis}_ddot"]))
        assert scale > 0.01
        # finite differences: ~2e-5 of the scale; the convective terms (e.g. the heave's
        # x sin(theta) theta_dot^2) are ~4e-4 of it, so a wrong one shows
        assert np.max(np.abs(fd[inner] - motion[f"{axis}_ddot"][inner])) < 1.5e-4 * scale, axis
    # and the position itself: the roll axis at the station heaves by z_s - x sin(theta)
    ray, raz = fullcar.roll_axis_at(full, -1.15)
    heave = result["z_s"] + 1.15 * np.sin(result["theta_s"])   # z_s - x sin(theta), x = -1.15
    phi = result["phi_s"]
    z_hand = raz + heave - np.sin(phi) * (0.4 - ray) + np.cos(phi) * (0.8 - raz)
    np.testing.assert_allclose(motion["z"], z_hand, rtol=0, atol=1e-12)


def test_correlated_tracks_give_no_roll_measures(full):
    spec = ride.road_spec("C", vehicle=full, length_m=150.0, coherence="correlated")
    out = ride.ride_analysis(full, road=spec, speed=20.0).measures["time"]
    assert out["a_w_vertical_m_s2"] > 0.1 and out["a_w_pitch_rad_s2"] > 0.01
    for key in ("a_w_roll_rad_s2", "a_w_lateral_m_s2", "roll_rms_deg", "nlt_rms_front",
                "nlt_rms_rear"):
        assert out[key] < 1e-9, key
    assert out["dlc_FL"] == pytest.approx(out["dlc_FR"], rel=1e-9)
    assert out["camber_rms_RL_deg"] == pytest.approx(out["camber_rms_RR_deg"], rel=1e-9)


def _with_rear_spring(rate):
    data = tomllib.loads(default_full_vehicle_text())
    data["axles"]["rear"]["corners"]["right"]["spring_rate"] = rate
    return full_vehicle_from_dict(data)


def test_a_stiffer_rear_spring_shakes_the_rear_seat_more_than_the_front(short_road):
    # the rear spring sets the rear of the body's ride: stiffening it raises the Wk RMS at a
    # seat over the rear axle, and by more than at a seat over the front axle
    front_seat, rear_seat = (0.95, 0.0, 0.0), (-1.15, 0.0, 0.0)
    values = {}
    for rate in (30000.0, 70000.0):
        vehicle = _with_rear_spring(rate)
        values[rate] = [ride.ride_analysis(vehicle, road=short_road, speed=20.0,
                                           seat_offset=seat).measures["time"]
                        ["a_w_vertical_m_s2"] for seat in (front_seat, rear_seat)]
    front_change = values[70000.0][0] / values[30000.0][0] - 1.0
    rear_change = values[70000.0][1] / values[30000.0][1] - 1.0
    assert rear_change > 0.05
    assert rear_change > 3.0 * abs(front_change)


def test_full_vehicle_measures_have_the_fullcar_names(full, short_road):
    analysis = ride.ride_analysis(full, road=short_road, speed=20.0, seat_offset=(0.95, -0.35, 0))
    out = analysis.measures["time"]
    for c in ("FL", "FR", "RL", "RR"):
        for key in (f"dlc_{c}", f"liftoff_fraction_{c}", f"travel_rms_{c}_m",
                    f"camber_rms_{c}_deg"):
            assert np.isfinite(out[key]), key
    assert out["travel_rms_m"] == max(out[f"travel_rms_{c}_m"] for c in ("FL", "FR", "RL", "RR"))
    assert out["pitch_rms_deg"] > 0 and out["llt_rms"] > 0
    # the vector total counts the longitudinal axis with the horizontal factor 1.4
    total = np.sqrt(1.4 ** 2 * (out["a_w_longitudinal_m_s2"] ** 2 + out["a_w_lateral_m_s2"] ** 2)
                    + out["a_w_vertical_m_s2"] ** 2)
    assert out["a_w_total_m_s2"] == pytest.approx(total, rel=1e-12)
    summary = analysis.summary()
    assert summary["settings"]["model"] == "full"
    assert summary["a_w_pitch_rad_s2"] == out["a_w_pitch_rad_s2"]
    assert summary["settings"]["seat_point_m"] == pytest.approx([0.95, -0.35, full.sprung.cg[1]])


def test_measured_profile_runs_in_the_time_domain_only(full, short_road):
    with pytest.raises(ValueError, match="measured profile"):
        ride.ride_analysis(full, road=short_road.table(), speed=20.0, method="both")
    with pytest.raises(ValueError, match="seat_offset"):
        measures.seat_accelerations(rollplane.simulate(full, duration=0.05), full, (0.1, 0.2))


def test_ride_cli_on_the_full_vehicle(tmp_path):
    out = tmp_path / "ride"
    assert main(["ride", "--model", "full", "--class", "C", "--speed", "20", "--length", "120",
                 "--seat-offset", "0.95", "-0.35", "0", "--out", str(out)]) == 0
    summary = json.loads((out / "ride.json").read_text())
    assert summary["settings"]["model"] == "full"
    assert summary["dlc_RR"] > 0 and summary["a_w_pitch_rad_s2"] > 0
    header = (out / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert {"seat_f_x", "a_w_pitch", "travel_RR", "pitch_deg"} <= set(header)


@pytest.mark.parametrize("argv, option", [
    (["--model", "full", "--seat-offset", "0.9", "x", "0"], "--seat-offset"),
    (["--model", "full", "--seat-offset", "0.9", "0"], "--seat-offset"),
    (["--seat-offset", "abc", "0"], "--seat-offset"),
    (["--model", "full", "--method", "both", "--seat-offset", "0", "0"], "--seat-offset"),
])
def test_ride_cli_bad_input(tmp_path, capsys, argv, option):
    out = tmp_path / "bad"
    assert main(["ride", "--class", "C", "--out", str(out)] + argv) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and option in err
    assert not out.exists()
