"""Tests of rollplane.studies.kinematic_curves and ``rollplane kinematics``.

References: MODEL.md 3.2 (geometry and its check values), MODEL.md 4 (kinematics), the independent
instant-centre construction of tests/reference/sympy_paper.py, and a hand construction of the
rolled pose written here from MODEL.md alone (SciPy root finding on the two arm constraints).
"""
from __future__ import annotations

import json
import math
import re

import numpy as np
import pandas as pd
import pytest
from figcheck import assert_figure
from scipy import optimize

from reference.sympy_paper import instant_centre_roll_centre, mirror_point
from rollplane import kinematics as kin
from rollplane.cli import main
from rollplane.models.halfcar import side_geometries
from rollplane.studies import kinematic_curves as kc
from rollplane.vehicle import default_vehicle_text, load_vehicle

# MODEL.md 3.2, right side at design [m]; the left side mirrors it
POINTS = {"C": (0.750, 0.350), "N": (0.680, 0.560), "P": (0.715, 0.180), "M": (0.420, 0.540),
          "O": (0.300, 0.190), "B": (0.560, 0.700), "Tc": (0.450, 0.300)}
TIRE_RADIUS = 0.35          # [m], Table 1
RATIO_OTS = 0.60            # l_OTs / l_OP, MODEL.md 3.2
LEVER_LENGTH = 0.15         # L_T [m], MODEL.md 3.2
L_MN = math.dist(POINTS["N"], POINTS["M"])
L_OP = math.dist(POINTS["P"], POINTS["O"])
TRAVEL = np.linspace(-0.08, 0.08, 161)   # the CLI's default sweep [m]
ROLL_DEG = np.linspace(-6.0, 6.0, 121)   # [deg]


@pytest.fixture(scope="module")
def bump(vehicle):
    return kc.bump_sweep(vehicle, TRAVEL)


@pytest.fixture(scope="module")
def roll(vehicle):
    return kc.roll_sweep(vehicle, ROLL_DEG)


@pytest.fixture(scope="module")
def summary(vehicle):
    return kc.design_summary(vehicle)


def _at(frame, column, key, value):
    row = frame.index[np.isclose(frame[key], value, atol=1e-9)]
    assert len(row) == 1
    return float(frame.loc[row[0], column])


# --- MODEL.md 3.2 check values through the API -----------------------------------------------------

def test_model_check_values(vehicle, summary):
    sweep = kc.bump_sweep(vehicle, [-0.05, 0.0, 0.05])
    rel = 1e-3
    assert summary["roll_centre_height_m"] == pytest.approx(0.0532, rel=rel)
    assert summary["upper_arm_length_m"] == pytest.approx(0.26077, rel=rel)
    assert summary["lower_arm_length_m"] == pytest.approx(0.41512, rel=rel)
    assert summary["motion_ratio"] == pytest.approx(0.738, rel=rel)
    assert _at(sweep, "motion_ratio_exact", "travel_mm", 0.0) == pytest.approx(0.738, rel=rel)
    assert _at(sweep, "camber_exact_deg", "travel_mm", 50.0) == pytest.approx(-1.011, rel=rel)
    assert _at(sweep, "camber_exact_deg", "travel_mm", -50.0) == pytest.approx(0.497, rel=rel)
    assert _at(sweep, "wheel_centre_shift_exact_mm", "travel_mm", 50.0) == pytest.approx(
        -4.76, rel=rel)
    assert _at(sweep, "wheel_centre_shift_exact_mm", "travel_mm", -50.0) == pytest.approx(
        -2.72, rel=rel)


def test_required_columns_and_summary_keys(bump, roll, summary):
    for name in ("travel_mm", "camber_exact_deg", "camber_linear_deg",
                 "wheel_centre_shift_exact_mm", "wheel_centre_shift_linear_mm",
                 "contact_patch_shift_exact_mm", "strut_length_exact_m", "motion_ratio_exact",
                 "arb_lever_rotation_exact_deg"):
        assert name in bump.columns
    for name in ("roll_deg", "camber_L_exact_deg", "camber_R_exact_deg", "roll_centre_height_m",
                 "roll_centre_y_m"):
        assert name in roll.columns
    for name in ("camber_gain_deg_per_mm", "roll_camber_coefficient_deg_per_deg",
                 "motion_ratio", "roll_centre_height_m", "scrub_radius_m",
                 "kingpin_inclination_deg"):
        assert math.isfinite(summary[name])


# --- exact kinematics: invariants ----------------------------------------------------------------

def test_exact_kinematics_preserve_arm_lengths_and_the_rigid_spindle(vehicle):
    geos = dict(zip(("left", "right"), side_geometries(vehicle)))
    spindle = {pair: math.dist(POINTS[pair[0]], POINTS[pair[1]])
               for pair in (("N", "P"), ("C", "N"), ("C", "P"))}
    poses = [("right", 0.0, 0.0, t) for t in TRAVEL]
    poses += [(side, 0.0, math.radians(a), 0.0) for side in ("left", "right") for a in ROLL_DEG]
    worst_arm = worst_spindle = 0.0
    for side, z_s, phi_s, z_u in poses:
        p = kc.linkage_points(geos[side], z_s, phi_s, z_u, exact=True)
        worst_arm = max(worst_arm, abs(math.dist(p["N"], p["M"]) - L_MN),
                        abs(math.dist(p["P"], p["O"]) - L_OP))
        worst_spindle = max(worst_spindle, *(abs(math.dist(p[a], p[b]) - length)
                                             for (a, b), length in spindle.items()))
    assert worst_arm < 1e-12
    assert worst_spindle < 1e-12


def test_motion_ratio_is_minus_the_strut_length_slope(bump):
    # MODEL.md 3.2: motion ratio = -dl/dz_u; central differences on the 1 mm grid (O(h^2))
    slope = np.gradient(bump["strut_length_exact_m"].to_numpy(), TRAVEL)
    inner = slice(1, -1)
    assert np.max(np.abs(-slope[inner] - bump["motion_ratio_exact"].to_numpy()[inner])) < 1e-5


def test_strut_and_anti_roll_bar_from_the_drawn_points(vehicle, bump):
    # the points used for the drawings reproduce the model's strut length (Eq. 5) and, with the
    # chassis fixed, the lever rotation r_OTs dP_z / L_T of MODEL.md 4.4
    geo = side_geometries(vehicle)[1]
    for travel in (-0.08, -0.03, 0.04, 0.08):
        p = kc.linkage_points(geo, 0.0, 0.0, travel)
        assert math.dist(p["A"], p["B"]) == pytest.approx(
            _at(bump, "strut_length_exact_m", "travel_mm", travel * 1e3), abs=1e-12)
        rotation = RATIO_OTS * (p["P"][1] - POINTS["P"][1]) / LEVER_LENGTH
        assert math.degrees(rotation) == pytest.approx(
            _at(bump, "arb_lever_rotation_exact_deg", "travel_mm", travel * 1e3), abs=1e-9)


def test_kingpin_inclination_and_scrub_radius_by_hand(summary, bump):
    # the line N-P of MODEL.md 3.2: top 35 mm inboard over 380 mm; meets the ground at
    # y = P_y + 0.035 * 0.18 / 0.38, inboard of the patch at C_y = 0.75 m (positive scrub)
    n, p = POINTS["N"], POINTS["P"]
    inclination = math.degrees(math.atan((p[0] - n[0]) / (n[1] - p[1])))
    axis_at_ground = p[0] + (p[0] - n[0]) * p[1] / (n[1] - p[1])
    assert summary["kingpin_inclination_deg"] == pytest.approx(inclination, abs=1e-12)
    assert summary["scrub_radius_m"] == pytest.approx(POINTS["C"][0] - axis_at_ground, abs=1e-12)
    assert summary["scrub_radius_m"] > 0
    assert _at(bump, "scrub_radius_exact_mm", "travel_mm", 0.0) == pytest.approx(
        1e3 * summary["scrub_radius_m"], abs=1e-9)


def test_roll_sweep_is_mirror_symmetric(roll):
    # a symmetric vehicle: rolling the other way swaps the wheels
    flipped = roll.iloc[::-1].reset_index(drop=True)
    np.testing.assert_allclose(roll["camber_L_exact_deg"], flipped["camber_R_exact_deg"],
                               atol=1e-10)
    np.testing.assert_allclose(roll["roll_centre_height_m"], flipped["roll_centre_height_m"],
                               atol=1e-12)
    np.testing.assert_allclose(roll["roll_centre_y_m"], -flipped["roll_centre_y_m"], atol=1e-12)
    np.testing.assert_allclose(roll["arb_twist_exact_deg"], -flipped["arb_twist_exact_deg"],
                               atol=1e-10)


def test_body_camber_is_ground_camber_minus_roll(roll):
    # SAE: a right-side-down roll tilts the body's top toward +y, outward on the right
    np.testing.assert_allclose(roll["camber_R_body_exact_deg"],
                               roll["camber_R_exact_deg"] - roll["roll_deg"], atol=1e-10)
    np.testing.assert_allclose(roll["camber_L_body_exact_deg"],
                               roll["camber_L_exact_deg"] + roll["roll_deg"], atol=1e-10)


# --- linearized versus exact ---------------------------------------------------------------------

def test_linearized_and_exact_agree_to_first_order_at_design(vehicle, summary):
    h = 1e-5
    sweep = kc.bump_sweep(vehicle, [-h, 0.0, h])
    scales = {"camber_{}_deg": math.pi / 180.0, "wheel_centre_shift_{}_mm": 1e-3,
              "contact_patch_shift_{}_mm": 1e-3, "strut_length_{}_m": 1.0,
              "arb_lever_rotation_{}_deg": math.pi / 180.0}
    for pattern, scale in scales.items():
        slopes = {}
        for mode in ("exact", "linear"):
            values = sweep[pattern.format(mode)].to_numpy() * scale
            slopes[mode] = (values[2] - values[0]) / (2 * h)   # SI per m of travel
        assert abs(slopes["exact"] - slopes["linear"]) < 1e-6, pattern
        if pattern == "camber_{}_deg":
            assert math.degrees(slopes["exact"]) * 1e-3 == pytest.approx(
                summary["camber_gain_deg_per_mm"], rel=1e-6)
    # roll: the same at q = [0, phi, 0, 0]
    step = math.degrees(1e-5)
    rolled = kc.roll_sweep(vehicle, [-step, 0.0, step])
    for column in ("camber_R", "camber_L"):
        exact = np.diff(rolled[f"{column}_exact_deg"].to_numpy()[[0, 2]])[0] / (2 * step)
        linear = np.diff(rolled[f"{column}_linear_deg"].to_numpy()[[0, 2]])[0] / (2 * step)
        assert abs(exact - linear) < 1e-6
    exact_r = (rolled["camber_R_exact_deg"].iloc[2] - rolled["camber_R_exact_deg"].iloc[0]) / (
        2 * step)
    assert exact_r == pytest.approx(summary["roll_camber_coefficient_deg_per_deg"], rel=1e-6)


def test_difference_at_50_mm_is_reported_and_second_order(vehicle, summary):
    diff = summary["linear_minus_exact"]
    assert diff["travel_mm"] == [-50.0, 50.0]
    sweep = kc.bump_sweep(vehicle, [-0.05, -0.025, 0.0, 0.025, 0.05])
    for key, pattern in (("camber_deg", "camber_{}_deg"),
                         ("wheel_centre_shift_mm", "wheel_centre_shift_{}_mm"),
                         ("contact_patch_shift_mm", "contact_patch_shift_{}_mm")):
        d = (sweep[pattern.format("linear")] - sweep[pattern.format("exact")]).to_numpy()
        np.testing.assert_allclose(diff[key], d[[0, 4]], atol=1e-12)
        # the linearization error is quadratic in the travel: halving it quarters the error
        assert 3.5 < d[0] / d[1] < 4.5 and 3.5 < d[4] / d[3] < 4.5, key
        assert min(abs(d[0]), abs(d[4])) > 1e-3  # visible at 50 mm (MODEL.md 5, presets)


# --- roll centre --------------------------------------------------------------------------------

def test_roll_centre_matches_the_independent_instant_centre_construction(summary, roll):
    reference = instant_centre_roll_centre(POINTS)
    assert summary["roll_centre_height_m"] == pytest.approx(reference[1], abs=1e-12)
    assert summary["roll_centre_y_m"] == pytest.approx(reference[0], abs=1e-12)
    assert _at(roll, "roll_centre_height_m", "roll_deg", 0.0) == pytest.approx(reference[1],
                                                                               abs=1e-12)


def _rotate(angle, vector):
    """R(a) of MODEL.md 2 on (y, z)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * vector[0] + s * vector[1], -s * vector[0] + c * vector[1]])


def _intersect(a1, a2, b1, b2):
    d1, d2 = np.subtract(a2, a1), np.subtract(b2, b1)
    t = np.linalg.solve(np.column_stack([d1, -d2]), np.subtract(b1, a1))[0]
    return np.asarray(a1) + t * d1


def _hand_rolled_pose(phi_s):
    """Rolled pose q = [0, phi_s, 0, 0] built from MODEL.md 3.2 and 4.1-4.2 only.

    Returns the spindle angles and the kinematic roll centre (instant-centre method).
    """
    rc0 = np.array(instant_centre_roll_centre(POINTS))
    sides = {"right": POINTS, "left": {k: mirror_point(v) for k, v in POINTS.items()}}
    angles, lines = {}, []
    for side, pts in sides.items():
        c0, n0, p0 = (np.array(pts[k]) for k in ("C", "N", "P"))
        m = rc0 + _rotate(phi_s, np.subtract(pts["M"], rc0))
        o = rc0 + _rotate(phi_s, np.subtract(pts["O"], rc0))

        def residual(u, c0=c0, n0=n0, p0=p0, m=m, o=o):
            c = np.array([u[0], c0[1]])
            n = c + _rotate(u[1], n0 - c0)
            p = c + _rotate(u[1], p0 - c0)
            return [np.linalg.norm(n - m) - L_MN, np.linalg.norm(p - o) - L_OP]

        solution = optimize.root(residual, [c0[0], 0.0], method="lm",
                                 options={"xtol": 1e-15, "ftol": 1e-15})
        cy, phi = solution.x
        assert np.max(np.abs(residual([cy, phi]))) < 1e-12
        c = np.array([cy, c0[1]])
        n = c + _rotate(phi, n0 - c0)
        p = c + _rotate(phi, p0 - c0)
        centre = _intersect(o, p, m, n)
        patch = np.array([cy - TIRE_RADIUS * math.sin(phi), 0.0])
        lines.append((patch, centre))
        angles[side] = phi
    return angles, _intersect(lines[0][0], lines[0][1], lines[1][0], lines[1][1])


@pytest.mark.parametrize("roll_deg", [-5.0, 3.0])
def test_rolled_pose_matches_a_hand_construction(vehicle, roll_deg):
    angles, centre = _hand_rolled_pose(math.radians(roll_deg))
    sweep = kc.roll_sweep(vehicle, [0.0, roll_deg] if roll_deg > 0 else [roll_deg, 0.0])
    row = sweep[np.isclose(sweep["roll_deg"], roll_deg)].iloc[0]
    assert row["roll_centre_height_m"] == pytest.approx(centre[1], abs=1e-9)
    assert row["roll_centre_y_m"] == pytest.approx(centre[0], abs=1e-9)
    # SAE camber (MODEL.md 2): camber_R = phi_R, camber_L = -phi_L
    assert row["camber_R_exact_deg"] == pytest.approx(math.degrees(angles["right"]), abs=1e-9)
    assert row["camber_L_exact_deg"] == pytest.approx(-math.degrees(angles["left"]), abs=1e-9)
    # the roll centre migrates toward the raised side (a physical expectation for this SLA)
    assert np.sign(row["roll_centre_y_m"]) == -np.sign(roll_deg)


def test_roll_camber_coefficient_matches_the_hand_construction(summary):
    h = 1e-4
    plus, _ = _hand_rolled_pose(h)
    minus, _ = _hand_rolled_pose(-h)
    coefficient = (plus["right"] - minus["right"]) / (2 * h)
    assert summary["roll_camber_coefficient_deg_per_deg"] == pytest.approx(coefficient, rel=1e-6)


def test_heave_roll_centre_stays_on_the_centreline(bump):
    assert np.max(np.abs(bump["roll_centre_y_heave_exact_m"])) < 1e-12
    assert _at(bump, "roll_centre_height_heave_exact_m", "travel_mm", 0.0) == pytest.approx(
        instant_centre_roll_centre(POINTS)[1], abs=1e-12)


# --- errors --------------------------------------------------------------------------------------

def _reported_travels(message):
    numbers = re.findall(r"([+-]\d+\.\d) mm", message)
    assert len(numbers) == 2, message
    return float(numbers[0]) * 1e-3, float(numbers[1]) * 1e-3


def test_unreachable_travel_names_the_travel(vehicle):
    with pytest.raises(kc.AssemblyError, match="wheel travel of") as info:
        kc.bump_sweep(vehicle, np.linspace(-0.08, 0.40, 49))
    failing, limit = _reported_travels(str(info.value))
    geo = side_geometries(vehicle)[1]
    assert 0.05 < limit < failing <= 0.40
    assert kin.spindle_pose(geo, 0.0, 0.0, failing, True)[0] != kin.OK
    assert kin.spindle_pose(geo, 0.0, 0.0, limit, True)[0] == kin.OK
    rate = [abs(kin.side_kinematics(geo, 0.0, 0.0, t, 0.0, 0.0, 0.0, True)[8]) for t in (0, limit)]
    assert rate[1] > 20.0 * rate[0]  # a toggle of the linkage, as in the test below


def test_short_upper_arm_cannot_reach_the_requested_bump(tmp_path):
    # a geometry of its own: a 100 mm upper arm, level at design, which cannot follow the
    # default +/-80 mm of travel far beyond one arm length
    text = default_vehicle_text().replace("upper_arm_pivot = [0.420, 0.540]",
                                          "upper_arm_pivot = [0.580, 0.560]")
    path = tmp_path / "short_arm.toml"
    path.write_text(text)
    vehicle = load_vehicle(path)
    arm = vehicle.right.hard_points.upper_arm_length
    assert arm == pytest.approx(0.1)
    with pytest.raises(kc.AssemblyError, match="wheel travel") as info:
        kc.bump_sweep(vehicle, np.linspace(-0.05, 0.2, 26))
    failing, limit = _reported_travels(str(info.value))
    assert 0.05 < limit < failing <= 0.2
    # a true end of travel is a toggle of the four-bar: the spindle rotation per unit travel
    # grows without bound as the limit is approached (not a solver giving up early)
    geo = side_geometries(vehicle)[1]
    rate = [abs(kin.side_kinematics(geo, 0.0, 0.0, t, 0.0, 0.0, 0.0, True)[8]) for t in (0, limit)]
    assert rate[1] > 20.0 * rate[0]
    with pytest.raises(kc.AssemblyError, match=r"wheel travel of -\d"):
        kc.bump_sweep(vehicle, np.linspace(-0.2, 0.05, 26))


def test_cli_reports_unreachable_travel_in_one_line(tmp_path, capsys):
    status = main(["kinematics", "--travel", "-0.08:0.4", "--out", str(tmp_path / "k")])
    err = capsys.readouterr().err
    assert status == 1
    assert "cannot assemble at a wheel travel of +" in err
    assert len(err.strip().splitlines()) == 1
    assert not (tmp_path / "k" / "kinematics.csv").exists()


def test_bad_sweep_values_are_rejected(vehicle):
    with pytest.raises(ValueError, match="travel"):
        kc.bump_sweep(vehicle, [0.02, 0.01])
    with pytest.raises(ValueError, match="roll"):
        kc.roll_sweep(vehicle, [0.0, float("nan")])


# --- the command ---------------------------------------------------------------------------------

def test_cli_writes_tables_summary_and_figures(tmp_path, capsys):
    out = tmp_path / "kin"
    status = main(["kinematics", "--travel", "-0.05:0.05:0.01", "--roll", "-2:2:1",
                   "--out", str(out)])
    assert status == 0
    assert "camber gain" in capsys.readouterr().out
    bump = pd.read_csv(out / "kinematics.csv")
    roll = pd.read_csv(out / "roll.csv")
    np.testing.assert_allclose(bump["travel_mm"], np.arange(-50, 51, 10), atol=1e-9)
    np.testing.assert_allclose(roll["roll_deg"], [-2, -1, 0, 1, 2], atol=1e-12)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["motion_ratio"] == pytest.approx(0.738, rel=1e-3)
    assert summary["camber_gain_deg_per_mm"] < 0   # bump -> negative camber (MODEL.md 3.2)
    for stem in ("bump_curves", "roll_curves", "linkage_bump", "linkage_roll"):
        for ext in ("png", "svg"):
            assert (out / f"{stem}.{ext}").exists()
        assert_figure(out / f"{stem}.png", n_axes=1)
    assert not list(out.glob("*.part"))
