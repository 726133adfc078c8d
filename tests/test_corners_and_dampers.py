"""Per-corner data and non-linear dampers inside a simulation, against independent references.

Multi-stage and tabulated dampers are loaded from a vehicle file written here and checked sample by
sample against their force law written out by hand (MODEL.md 3.3); per-corner geometry and dampers
are checked by the direction (and, where a hand estimate exists, the size) that mechanics demands;
the jacking of an asymmetric damper (STUDIES.md) against the mean-force balance of a harmonic run.
"""
from __future__ import annotations

import re

import numpy as np
import pytest

import rollplane
from rollplane.inputs import RoadProfile
from rollplane.vehicle import default_vehicle_text, load_vehicle

# A two-stage damper (MODEL.md 3.3) and its law written out by hand: slopes [N s/m], knees [m/s]
C_LOW, C_KNEE, C_HIGH = 3000.0, 0.15, 800.0     # compression
R_LOW, R_KNEE, R_HIGH = 9000.0, 0.10, 1500.0    # rebound (knee at -R_KNEE)


def two_stage_law(v):
    """Force [N] of the two-stage damper above at strut rates ``v`` [m/s], compression positive."""
    v = np.asarray(v, dtype=float)
    compression = np.where(v <= C_KNEE, C_LOW * v, C_LOW * C_KNEE + C_HIGH * (v - C_KNEE))
    rebound = np.where(v >= -R_KNEE, R_LOW * v, -R_LOW * R_KNEE + R_HIGH * (v + R_KNEE))
    return np.where(v >= 0.0, compression, rebound)


# the same law as a measured table, with breakpoints of its own (collinear extra points, ends far
# out), in mm/s and kN to exercise the units
TABLE_V = (-3.0, -1.0, -R_KNEE, -0.05, 0.0, 0.1, C_KNEE, 0.5, 3.0)
DAMPERS_TOML = f"""
[dampers.two_stage]
type = "multistage"
compression_low = "{C_LOW / 1e3} kN s/m"
compression_knee = "{C_KNEE * 1e3} mm/s"
compression_high = {C_HIGH}
rebound_low = "{R_LOW} N s/m"
rebound_knee = "{R_KNEE * 1e3} mm/s"
rebound_high = {R_HIGH}

[dampers.two_stage_table]
type = "tabulated"
velocity = [{", ".join(f'"{v * 1e3:g} mm/s"' for v in TABLE_V)}]
force = [{", ".join(f'"{float(f) / 1e3!r} kN"' for f in two_stage_law(TABLE_V))}]

[dampers.stiff]
type = "linear"
coefficient = "9000 N s/m"
"""
LINEAR_C = 3593.4     # the default file's `linear` damper [N s/m]


def _right_corner_text(text):
    """The ``[corners.right...]`` tables of a vehicle file."""
    start = text.index("[corners.right]")
    end = text.index("# Dampers that can be selected")
    return text[start:end]


def _mirrored_left_text(right):
    """An explicit left corner: the right tables with every y coordinate negated."""
    left = right.replace("[corners.right", "[corners.left")
    return re.sub(r"\[(\d\.\d+), ", r"[-\1, ", left)


def write_vehicle(tmp_path, name="v.toml", left=None, right_damper=None, left_damper=None):
    """A vehicle file: the default one plus the dampers above and the given corner changes."""
    text = default_vehicle_text()
    right = _right_corner_text(text)
    new_right = right
    if right_damper is not None:
        new_right = right.replace('# damper = "linear"', f'damper = "{right_damper}"')
        assert new_right != right
    text = text.replace(right, new_right)
    if left is not None or left_damper is not None:
        left_text = left(_mirrored_left_text(right)) if left else _mirrored_left_text(right)
        if left_damper is not None:
            left_text = left_text.replace('# damper = "linear"', f'damper = "{left_damper}"')
        text = text.replace(new_right, new_right + left_text)
    path = tmp_path / name
    path.write_text(text + DAMPERS_TOML)
    return load_vehicle(path)


@pytest.fixture(scope="module")
def file_vehicle(tmp_path_factory):
    return write_vehicle(tmp_path_factory.mktemp("vehicle"))


# ---------------------------------------------------------------------------------------------
# multi-stage and tabulated dampers in a run (issue item 1)
# ---------------------------------------------------------------------------------------------

FAST_BUMP = dict(input="bump", speed=10.0, duration=1.5)
# two runs of one force law given by different breakpoints differ by rounding only, which the
# adaptive step sequence amplifies to the integration error: compare them at a tight tolerance
TIGHT = dict(rtol=1e-10, atol=1e-13)


def test_dampers_load_from_a_vehicle_file_with_units(file_vehicle):
    two_stage = file_vehicle.dampers["two_stage"]
    assert two_stage.kind == "multistage"
    assert two_stage.parameters == pytest.approx(dict(
        compression_low=C_LOW, compression_knee=C_KNEE, compression_high=C_HIGH,
        rebound_low=R_LOW, rebound_knee=R_KNEE, rebound_high=R_HIGH), rel=1e-12)
    table = file_vehicle.dampers["two_stage_table"]
    assert table.kind == "tabulated"
    np.testing.assert_allclose(table.velocity, TABLE_V, rtol=1e-12)
    v = np.linspace(-4.0, 4.0, 801)
    np.testing.assert_allclose(two_stage.force_at(v), two_stage_law(v), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(table.force_at(v), two_stage_law(v), rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("damper", ["two_stage", "two_stage_table"])
def test_damper_force_in_the_run_is_the_hand_law_sample_by_sample(file_vehicle, damper):
    run = rollplane.simulate(file_vehicle, damper=damper, **FAST_BUMP)
    assert run.ok, run.message
    rate = run["dl_dot_R"]
    # the run crosses both knees well into the high-speed stages
    assert rate.max() > 4 * C_KNEE and rate.min() < -4 * R_KNEE
    for side in ("L", "R"):
        np.testing.assert_allclose(run[f"f_damper_{side}"], two_stage_law(run[f"dl_dot_{side}"]),
                                   rtol=1e-9, atol=1e-9)
    # the peak force is the law at the peak rate (high-speed slope beyond the knee)
    k = int(np.argmax(rate))
    assert run["f_damper_R"][k] == pytest.approx(
        C_LOW * C_KNEE + C_HIGH * (rate[k] - C_KNEE), rel=1e-9)


def test_tabulated_law_runs_like_the_multistage_damper(file_vehicle):
    table_run = rollplane.simulate(file_vehicle, damper="two_stage_table", **FAST_BUMP, **TIGHT)
    law_run = rollplane.simulate(file_vehicle, damper="two_stage", **FAST_BUMP, **TIGHT)
    for name in ("z_s", "roll_deg", "dl_R", "dl_dot_R", "f_damper_R", "f_damper_L", "F_tR"):
        scale = np.abs(law_run[name]).max()
        np.testing.assert_allclose(table_run[name], law_run[name], rtol=0, atol=1e-7 * scale)


def test_multistage_equals_bilinear_below_its_knees_and_is_softer_beyond(file_vehicle, tmp_path):
    c_c = 0.1 * file_vehicle.critical_damping     # the paper's damper (a): zeta_c 0.1, rho 5
    extra = f"""
[dampers.far_knees]       # knees far beyond the rates reached: the bilinear damper in effect
type = "multistage"
compression_low = {c_c!r}
compression_knee = 50.0
compression_high = 10.0
rebound_low = {5 * c_c!r}
rebound_knee = 50.0
rebound_high = 10.0

[dampers.blow_off]        # the same low-speed slopes, blowing off at 0.2 m/s to softer slopes
type = "multistage"
compression_low = {c_c!r}
compression_knee = 0.2
compression_high = {0.3 * c_c!r}
rebound_low = {5 * c_c!r}
rebound_knee = 0.2
rebound_high = {1.5 * c_c!r}
"""
    path = tmp_path / "knees.toml"
    path.write_text(default_vehicle_text() + extra)
    vehicle = load_vehicle(path)
    bilinear = rollplane.simulate(vehicle, damper="bilinear_0.1_5", **FAST_BUMP, **TIGHT)
    far = rollplane.simulate(vehicle, damper="far_knees", **FAST_BUMP, **TIGHT)
    blow_off = rollplane.simulate(vehicle, damper="blow_off", **FAST_BUMP)
    assert np.abs(bilinear["dl_dot_R"]).max() < 50.0
    for name in ("z_s", "roll_deg", "dl_R", "dl_dot_R", "f_damper_R", "f_damper_L", "F_tR"):
        scale = np.abs(bilinear[name]).max()
        np.testing.assert_allclose(far[name], bilinear[name], rtol=0, atol=1e-7 * scale)
    bilinear = rollplane.simulate(vehicle, damper="bilinear_0.1_5", **FAST_BUMP)
    # beyond the knees: lower peak damper forces both ways, more strut travel, a softer ride
    assert blow_off["dl_dot_R"].max() > 0.2 and blow_off["dl_dot_R"].min() < -0.2
    assert blow_off["f_damper_R"].max() < 0.8 * bilinear["f_damper_R"].max()
    assert blow_off["f_damper_R"].min() > 0.8 * bilinear["f_damper_R"].min()
    assert blow_off["dl_R"].max() > bilinear["dl_R"].max()
    assert np.abs(blow_off["z_s_ddot"]).max() < np.abs(bilinear["z_s_ddot"]).max()


# ---------------------------------------------------------------------------------------------
# per-corner data in the time domain (issue item 2)
# ---------------------------------------------------------------------------------------------

def test_explicit_mirrored_left_corner_runs_like_the_default(tmp_path, vehicle):
    mirrored = write_vehicle(tmp_path, left=lambda text: text)
    assert "[corners.left]" in (tmp_path / "v.toml").read_text()
    assert mirrored.left == vehicle.left and mirrored.right == vehicle.right
    for wheel in ("left", "right"):
        a = rollplane.simulate(mirrored, input="bump", wheel=wheel, speed=8.0, duration=1.0)
        b = rollplane.simulate(vehicle, input="bump", wheel=wheel, speed=8.0, duration=1.0)
        np.testing.assert_array_equal(a.series, b.series)


def _hand_motion_ratio(hp):
    """Strut motion ratio of a corner from its hard points, by hand (MODEL.md 3.2, 4).

    The lower arm turns about O; the strut's lower mount A = O + r (P - O) moves along the normal
    of O->P, so per unit arm rotation the strut shortens by ``r |perp(P - O) . u|`` with ``u``
    the strut's unit vector. The wheel travel per unit arm rotation does not depend on ``r``, so
    only ratios between corners of the same linkage are formed from this.
    """
    o, p, b = (np.array(x, dtype=float) for x in (hp.lower_arm_pivot, hp.lower_ball_joint,
                                                   hp.strut_upper_mount))
    r = hp.strut_lower_mount_ratio
    a = o + r * (p - o)
    u = (a - b) / np.linalg.norm(a - b)
    normal = np.array([-(p - o)[1], (p - o)[0]])
    return r * abs(normal @ u)


@pytest.fixture(scope="module")
def soft_left(tmp_path_factory):
    """The left strut mounted nearer the lower-arm pivot (ratio 0.60 instead of 0.75) and its top
    mount B 110 mm further inboard: a lower motion ratio, so a softer left wheel rate
    ``K_s MR^2``; the linkage (hence the roll centre) unchanged."""
    def soften(text):
        changed = text.replace("strut_lower_mount_ratio = 0.75", "strut_lower_mount_ratio = 0.60")
        changed = changed.replace("strut_upper_mount = [-0.560, 0.700]",
                                  "strut_upper_mount = [-0.450, 0.700]")
        assert "ratio = 0.60" in changed and "[-0.450, 0.700]" in changed   # both edits made
        return changed
    return write_vehicle(tmp_path_factory.mktemp("soft_left"), left=soften)


def _travel(run, side):
    """Largest strut compression from rest [m]."""
    return float((run[f"dl_{side}"] - run[f"dl_{side}"][0]).max())


def test_left_geometry_is_the_left_corners_own(soft_left, vehicle):
    from rollplane.models import halfcar as model

    assert soft_left.left.hard_points.strut_lower_mount_ratio == 0.60
    assert soft_left.left.hard_points.strut_upper_mount == (-0.45, 0.70)
    assert soft_left.roll_centre == pytest.approx(vehicle.roll_centre, abs=1e-12)
    hand = (_hand_motion_ratio(soft_left.left.hard_points.mirrored())
            / _hand_motion_ratio(vehicle.right.hard_points))
    ratios = model.static_equilibrium(soft_left).motion_ratio
    assert ratios[0] / ratios[1] == pytest.approx(hand, rel=2e-3)
    assert ratios[1] == pytest.approx(0.738, rel=1e-3)     # MODEL.md check value, right unchanged
    assert hand < 0.85


def test_softer_left_corner_changes_the_left_side_of_the_runs(soft_left, vehicle):
    runs = {}
    for name, v in (("soft", soft_left), ("sym", vehicle)):
        for wheel in ("left", "right"):
            runs[name, wheel] = rollplane.simulate(v, input="bump", wheel=wheel, speed=10.0,
                                                   duration=1.5)
        runs[name, "lateral"] = rollplane.simulate(v, input="lateral", duration=4.0)
    soft, sym = (lambda w: runs["soft", w]), (lambda w: runs["sym", w])
    # a left bump: the lower-ratio left strut travels less and the softer corner passes less
    # force into the body, so it rolls less; the right strut hardly notices
    assert _travel(soft("left"), "L") < 0.97 * _travel(sym("left"), "L")
    assert abs(soft("left").peaks()["roll_deg"]) < 0.95 * abs(sym("left").peaks()["roll_deg"])
    # a right bump: the right strut's own travel is unchanged (its corner is the same) while the
    # softer left side resists the roll less
    assert _travel(soft("right"), "R") == pytest.approx(_travel(sym("right"), "R"), rel=2e-3)
    assert abs(soft("right").peaks()["roll_deg"]) > abs(sym("right").peaks()["roll_deg"])
    # a steady lateral step (right side down): less roll stiffness, more steady roll
    assert soft("lateral").tail_mean("roll_deg") > 1.05 * sym("lateral").tail_mean("roll_deg") > 0


@pytest.mark.parametrize("stiff_side", ["right", "left"])
def test_each_corner_uses_its_own_damper(tmp_path, vehicle, stiff_side):
    # an explicit left table (a mirrored right corner would carry the right's damper key along)
    asym = write_vehicle(tmp_path, left=lambda text: text, **{f"{stiff_side}_damper": "stiff"})
    other = "left" if stiff_side == "right" else "right"
    assert asym.corner_damper(stiff_side).label == "stiff"
    assert asym.corner_damper(other).label == "linear"
    coefficient = {stiff_side[0].upper(): 9000.0, other[0].upper(): LINEAR_C}
    bump = dict(input="bump", speed=6.0, duration=1.5)
    for wheel in ("left", "right"):
        run = rollplane.simulate(asym, wheel=wheel, **bump)
        for side in "LR":     # each strut's force is its own damper's law, sample by sample
            np.testing.assert_allclose(run[f"f_damper_{side}"],
                                       coefficient[side] * run[f"dl_dot_{side}"],
                                       rtol=1e-12, atol=1e-9)
        # the stiffer damper lets its own strut travel less under its own wheel's bump
        if wheel == stiff_side:
            base = rollplane.simulate(vehicle, wheel=wheel, damper="linear", **bump)
            side = stiff_side[0].upper()
            assert _travel(run, side) < 0.9 * _travel(base, side)


# ---------------------------------------------------------------------------------------------
# jacking of an asymmetric damper (issue item 6; STUDIES.md headline number)
# ---------------------------------------------------------------------------------------------

HARMONIC_HZ, HARMONIC_SPEED, HARMONIC_AMPLITUDE = 2.0, 10.0, 0.01   # [Hz], [m/s], [m]
HARMONIC_DURATION = 10.0   # [s]; the jacking window (last 0.5 s) is one whole cycle at 2 Hz


def _harmonic_heave_road():
    """Equal sine profiles under both wheels (pure heave), faded in over two wavelengths."""
    wavelength = HARMONIC_SPEED / HARMONIC_HZ
    x = np.arange(0.0, HARMONIC_SPEED * HARMONIC_DURATION + 5.0, 0.01)
    z = HARMONIC_AMPLITUDE * np.sin(2 * np.pi * x / wavelength) * np.clip(x / (2 * wavelength),
                                                                         0.0, 1.0)
    return RoadProfile(x, z, z)


@pytest.mark.parametrize("zeta_c, rho", [(0.1, 5.0), (0.3, 0.5), (0.15, 1.0)])
def test_jacking_equals_the_mean_damper_force_over_the_spring(vehicle, zeta_c, rho):
    """Independent estimate: in a periodic steady state the mean accelerations vanish, so the mean
    strut force equals the static preload: the mean damper force ``<f_d>`` (the hand-written
    bilinear law at the run's strut rates) is carried by an extra mean spring compression
    ``-<f_d>/K_s``, i.e. a mean ride-height change ``<f_d>/(K_s MR)`` with MR = 0.738 (MODEL.md
    3.2; a chassis heave moves the strut like an opposite wheel travel). Rebound stronger than
    compression (rho > 1) pulls the body down, weaker (rho < 1) pushes it up, rho = 1 none."""
    from rollplane.solve import JACKING_WINDOW

    case = dict(input="road", road=_harmonic_heave_road(), speed=HARMONIC_SPEED,
                duration=HARMONIC_DURATION, damper="bilinear", zeta_c=zeta_c, rho=rho)
    run = rollplane.simulate(vehicle, **case)
    headline = rollplane.simulate_many([case], vehicle, series=False).iloc[0]["jacking_m"]
    assert JACKING_WINDOW * HARMONIC_HZ == pytest.approx(round(JACKING_WINDOW * HARMONIC_HZ))
    cycle = run.time > run.time[-1] - JACKING_WINDOW + 1e-9          # one whole cycle of samples
    assert cycle.sum() == round(JACKING_WINDOW * run.metadata["output_rate_Hz"])
    c_c = zeta_c * vehicle.critical_damping
    rate = run["dl_dot_R"][cycle]
    mean_force = np.mean(np.where(rate > 0.0, c_c * rate, rho * c_c * rate))
    k_s = vehicle.right.spring_rate
    estimate = mean_force / (k_s * 0.738)
    jacking = run["z_s"][cycle].mean()
    assert headline == pytest.approx(run.tail_mean("z_s", JACKING_WINDOW), rel=1e-9, abs=1e-12)
    assert abs(rate).max() > 0.05          # a real oscillation (some 0.1 m/s)
    if rho == 1.0:
        # a symmetric damper: no jacking beyond the kinematic second-order offset
        assert abs(jacking) < 3e-4 and abs(headline) < 3e-4
        return
    expected_sign = -1.0 if rho > 1.0 else 1.0
    assert np.sign(jacking) == expected_sign == np.sign(headline)
    assert abs(estimate) > 2e-3            # millimetres: well above the kinematic offset
    assert jacking == pytest.approx(estimate, rel=0.08)
    assert headline == pytest.approx(estimate, rel=0.08)
    # the balance itself: extra mean spring force = minus the mean damper force (to the varying
    # lever arms and the lateral tire forces, 10 %)
    extra_spring = run["f_spring_R"][cycle].mean() - run["f_spring_R"][0]
    assert extra_spring == pytest.approx(-mean_force, rel=0.1)
