"""The multibody cross-check (issue 13): the vehicle rebuilt in Exudyn, independently of
rollplane's kinematics and equations, against the exact and paper presets; and the ``validate``
study and command.

Tier: independent reference (a multibody engine). The 1e-4 bound is relative to each measure's
range over the run (docs/validation.md).
"""
from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

import rollplane
from rollplane import vehicle as vehicle_mod
from rollplane.cli import main

# exudyn is in the test extra (CI installs it): a missing engine fails here, it is not skipped
from rollplane.multibody import corner_data, roll_centre, simulate_multibody, static_preloads

# the measures compared (MODEL.md 8): motions, angles, strut, bar and tire forces, acceleration
MEASURES = ("z_s", "z_s_ddot", "roll_deg", "roll_rate_deg_s", "z_uL", "z_uR", "camber_L_deg",
            "camber_R_deg", "y_uL", "y_uR", "s_L", "s_R", "dl_L", "dl_R", "f_damper_L",
            "f_damper_R", "theta_T", "F_tL", "F_tR")
TIGHT = {"rtol": 1e-10, "atol": 1e-13}


def relative_differences(result, reference):
    """max |result - reference| / range(reference) per measure."""
    out = {}
    for name in MEASURES:
        span = float(np.ptp(reference[name]))
        assert span > 0.0, name
        out[name] = float(np.max(np.abs(result[name] - reference[name]))) / span
    return out


@pytest.fixture(scope="module")
def vehicle():
    return rollplane.load_vehicle()


@pytest.mark.parametrize("options", [
    {"input": "bump", "speed": 3.0},
    {"input": "lateral"},
], ids=["bump", "lateral"])
def test_multibody_engine_agrees_with_the_exact_preset(vehicle, options):
    multibody = simulate_multibody(vehicle, duration=3.0, **options).raise_for_status()
    exact = rollplane.simulate(vehicle, preset="exact", duration=3.0, **TIGHT, **options)
    paper = rollplane.simulate(vehicle, preset="paper", duration=3.0, **TIGHT, **options)
    assert np.allclose(multibody.time, exact.time, rtol=0, atol=1e-12)
    exact_diff = relative_differences(exact, multibody)
    paper_diff = relative_differences(paper, multibody)
    worst_exact = max(exact_diff.values())
    worst_paper = max(paper_diff.values())
    print(f"\n{options['input']}: exact {worst_exact:.2e} "
          f"({max(exact_diff, key=exact_diff.get)}), paper {worst_paper:.2e} "
          f"({max(paper_diff, key=paper_diff.get)})")
    assert worst_exact < 1e-4, exact_diff
    # the paper's linearization costs visibly more than the multibody engine's discretization
    assert worst_paper > 1e-3
    assert worst_paper > 100.0 * worst_exact


def test_the_remaining_difference_is_the_multibody_step_second_order(vehicle):
    # numerics: halving Exudyn's step quarters the difference to the exact preset (generalized-
    # alpha is second order), so what is left is discretization, not a difference of the models
    exact = rollplane.simulate(vehicle, input="bump", duration=0.6, **TIGHT)
    worst = [max(relative_differences(exact, simulate_multibody(
        vehicle, input="bump", duration=0.6, step=step)).values()) for step in (2e-4, 1e-4)]
    assert 3.5 < worst[0] / worst[1] < 4.5, worst


def test_statics_are_found_independently(vehicle):
    # MODEL.md 3.2 and 6 check values: roll-centre height, K_t delta_u = (m_s/2 + m_u) g
    assert roll_centre(vehicle)[1] == pytest.approx(0.0532, abs=5e-5)
    corners = static_preloads(vehicle, tuple(corner_data(vehicle, s) for s in ("left", "right")))
    weight = (vehicle.sprung.mass / 2 + vehicle.right.unsprung_mass) * vehicle.gravity
    for corner in corners:
        assert corner.tire_load == pytest.approx(weight, rel=1e-10)
        assert corner.static_deflection == pytest.approx(0.0236, abs=1e-4)


def test_at_rest_the_multibody_vehicle_stays_at_rest(vehicle):
    result = simulate_multibody(vehicle, input="none", duration=0.2).raise_for_status()
    for name in ("z_s", "z_uL", "z_uR", "y_uL", "y_uR", "theta_T", "F_yL", "F_yR"):
        assert np.max(np.abs(result[name])) < 1e-10, name
    assert np.max(np.abs(result["roll_deg"])) < 1e-8
    # the springs carry their static preload, the tires their share of the weight
    preloads = result.metadata["spring_preload_N"]
    for k, side in enumerate("LR"):
        np.testing.assert_allclose(result[f"f_spring_{side}"], preloads[k], rtol=1e-9)
    np.testing.assert_allclose(result["F_tL"] + result["F_tR"],
                               (vehicle.sprung.mass + 2 * vehicle.right.unsprung_mass)
                               * vehicle.gravity, rtol=1e-9)


def asymmetric_vehicle(base):
    """CG off the centreline, a stiffer and heavier left corner with moved hard points, its
    own damper (a user vehicle unlike the default in every corner)."""
    left = base.left
    hp = dataclasses.replace(left.hard_points, strut_upper_mount=(-0.57, 0.71),
                             upper_arm_pivot=(-0.43, 0.545))
    left = dataclasses.replace(left, spring_rate=42000.0, unsprung_mass=45.0, hard_points=hp,
                               damper="bilinear_0.2_2")
    sprung = dataclasses.replace(base.sprung, cg=(0.03, 0.52))
    return base.replace(left=left, sprung=sprung, name="asymmetric test vehicle")


def test_asymmetric_user_vehicle_agrees(vehicle):
    user = asymmetric_vehicle(vehicle)
    options = {"input": "bump", "speed": 5.0, "wheel": "left", "duration": 0.8}
    multibody = simulate_multibody(user, **options).raise_for_status()
    exact = rollplane.simulate(user, **TIGHT, **options)
    assert multibody.metadata["spring_preload_N"][0] != pytest.approx(
        multibody.metadata["spring_preload_N"][1], rel=1e-3)
    diff = relative_differences(exact, multibody)
    assert max(diff.values()) < 1e-4, diff


def test_lift_off_happens_at_the_same_samples_in_both_engines(vehicle):
    # pothole at 10 m/s with the soft-compression damper: the right wheel leaves the ground
    options = {"input": "pothole", "speed": 10.0, "damper": "bilinear_0.1_5", "duration": 0.6}
    multibody = simulate_multibody(vehicle, **options).raise_for_status()
    exact = rollplane.simulate(vehicle, **TIGHT, **options)
    assert exact["contact_R"].min() == 0.0
    np.testing.assert_array_equal(multibody["contact_R"], exact["contact_R"])
    # event timing inside a fixed step bounds the agreement here (docs/validation.md)
    assert max(relative_differences(exact, multibody).values()) < 1e-3


def test_multibody_options_follow_simulate(vehicle):
    with pytest.raises(ValueError, match="a_max"):
        simulate_multibody(vehicle, input="bump", a_max=3.0, duration=0.1)
    with pytest.raises(ValueError, match="step"):
        simulate_multibody(vehicle, input="bump", duration=0.1, step=3e-4)
    with pytest.raises(vehicle_mod.VehicleError, match="damper"):
        simulate_multibody(vehicle, input="bump", damper="no-such-damper", duration=0.1)


# --- the validate study and command --------------------------------------------------------

def test_validate_command_writes_the_study_for_a_user_vehicle(tmp_path, capsys):
    text = vehicle_mod.default_vehicle_text().replace("cg = [0.000, 0.520]", "cg = [0.030, 0.520]")
    assert "cg = [0.030, 0.520]" in text
    path = tmp_path / "offset_cg.toml"
    path.write_text(text)
    out = tmp_path / "validation"
    assert main(["validate", "--vehicle", str(path), "--cases", "bump_linear,lateral_asymmetric",
                 "--duration", "0.4", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "bump_linear" in printed and "lateral_asymmetric" in printed
    summary = json.loads((out / "validation.json").read_text())
    assert summary["vehicle_source"] == str(path)
    for key in ("exact_max_rel_diff", "paper_max_rel_diff", "tolerance", "cases"):
        assert key in summary
    assert [c["name"] for c in summary["cases"]] == ["bump_linear", "lateral_asymmetric"]
    assert summary["cases"][1]["damper"] == "bilinear_0.1_5"
    for case in summary["cases"]:
        assert set(case["measures"]) == set(MEASURES)
        assert case["exact_max_rel_diff"] < 1e-4 < case["paper_max_rel_diff"]
    assert summary["exact_max_rel_diff"] == max(c["exact_max_rel_diff"] for c in summary["cases"])
    html = (out / "report.html").read_text()
    assert "Case lateral_asymmetric" in html and "data:image/png;base64" in html
    for name in ("differences.png", "differences.csv", "bump_linear_overlay.svg",
                 "lateral_asymmetric_differences.png"):
        assert (out / name).is_file(), name


@pytest.mark.parametrize("argv, field", [
    (["--engine", "adams"], "--engine"),
    (["--cases", "bump_linear,no_such_case"], "--cases"),
    (["--duration", "-1"], "--duration"),
    (["--vehicle", "/no/such/vehicle.toml"], "vehicle"),
])
def test_validate_bad_input_is_one_line_and_writes_nothing(tmp_path, capsys, argv, field):
    out = tmp_path / "validation"
    assert main(["validate", *argv, "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and field in err, err
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []


def test_validate_refuses_a_folder_it_did_not_write(tmp_path, capsys):
    (tmp_path / "notes.txt").write_text("keep me")
    assert main(["validate", "--cases", "bump_linear", "--out", str(tmp_path)]) == 1
    assert "not empty" in capsys.readouterr().err
    assert [p.name for p in tmp_path.iterdir()] == ["notes.txt"]


# --- the full vehicle's multibody builder (FULLCAR.md; its rollplane model is not merged yet) --

def test_full_vehicle_of_two_copies_of_the_half_car_moves_like_it(vehicle):
    # FULLCAR.md: the same axle front and rear, a = b, twice the sprung mass and roll inertia, the
    # same pulse under both right wheels at once: by symmetry no pitch, each axle the half-car
    from rollplane.inputs import rounded_pulse
    from rollplane.multibody import full_car

    body = full_car.Body(mass=2 * vehicle.sprung.mass, roll_inertia=2 * vehicle.sprung.roll_inertia,
                         pitch_inertia=2700.0, cg=vehicle.sprung.cg, a=1.35, b=1.35)
    pulse = lambda t: rounded_pulse(t, 0.05, 0.4, 3.0)   # noqa: E731
    full = full_car.simulate_full_multibody(body, {"front": vehicle, "rear": vehicle},
                                            roads={"FR": pulse, "RR": pulse}, duration=0.4)
    assert full.attrs["status"] == "ok", full.attrs["message"]
    half = simulate_multibody(vehicle, input="bump", duration=0.4).raise_for_status()
    assert np.max(np.abs(full["theta_s"])) < 1e-10
    for ours, theirs in (("z_s", "z_s"), ("roll_deg", "roll_deg"), ("z_uFR", "z_uR"),
                         ("z_uRL", "z_uL"), ("camber_RR_deg", "camber_R_deg"), ("dl_FR", "dl_R"),
                         ("F_tRL", "F_tL")):
        span = np.ptp(half[theirs])
        assert np.max(np.abs(full[ours].to_numpy() - half[theirs])) < 1e-7 * span, ours


def test_full_vehicle_statics_and_pitch_follow_the_lever_rule(vehicle):
    # FULLCAR.md 3 check value: F_t = (m_s g b / L) / 2 + m_u g per front wheel, a/L at the rear.
    # With I_y = m_s a b the rear axle is the centre of percussion of a vertical load at the front
    # axle: a bump under both front wheels leaves the rear axle at rest (to second order), moves the
    # front like a half-car carrying m_s b / L, and pitches the nose up (theta_s < 0)
    import dataclasses

    from rollplane.inputs import rounded_pulse
    from rollplane.multibody import full_car

    m_s, a, b = 2 * vehicle.sprung.mass, 1.25, 1.45
    wheelbase = a + b
    body = full_car.Body(mass=m_s, roll_inertia=2 * vehicle.sprung.roll_inertia,
                         pitch_inertia=m_s * a * b, cg=vehicle.sprung.cg, a=a, b=b)
    pulse = lambda t: rounded_pulse(t, 0.05, 0.4, 3.0)   # noqa: E731
    full = full_car.simulate_full_multibody(body, {"front": vehicle, "rear": vehicle},
                                            roads={"FL": pulse, "FR": pulse}, duration=0.4)
    assert full.attrs["status"] == "ok", full.attrs["message"]
    g, m_u = vehicle.gravity, vehicle.right.unsprung_mass
    loads = full.attrs["tire_load_N"]
    assert loads["FL"] == pytest.approx(m_s * g * b / wheelbase / 2 + m_u * g, rel=1e-10)
    assert loads["RR"] == pytest.approx(m_s * g * a / wheelbase / 2 + m_u * g, rel=1e-10)
    front = vehicle.replace(sprung=dataclasses.replace(
        vehicle.sprung, mass=m_s * b / wheelbase,
        roll_inertia=2 * vehicle.sprung.roll_inertia * b / wheelbase))
    half = simulate_multibody(front, input="bump", wheel="both", duration=0.4).raise_for_status()
    theta = full["theta_s"].to_numpy()
    front_heave = full["z_s"].to_numpy() - a * np.sin(theta)
    rear_heave = full["z_s"].to_numpy() + b * np.sin(theta)
    span = np.ptp(half["z_s"])
    assert np.max(np.abs(front_heave - half["z_s"])) < 1e-3 * span
    assert np.max(np.abs(rear_heave)) < 1e-3 * span
    assert theta.min() < -np.radians(0.5) and theta.max() < 1e-9
    assert np.max(np.abs(full["roll_deg"])) < 1e-9
