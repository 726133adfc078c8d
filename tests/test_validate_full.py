"""The full vehicle (FULLCAR.md) against the independent Exudyn multibody full vehicle
(issue 13: "... and for the full vehicle once it exists").

Tier: independent reference (a multibody engine: one body free in heave, pitch and roll, each
axle's linkage on a massless frame tied to it, built from the vehicle data only). Measured
(docs/validation.md): the exact preset agrees to 3e-6 of every measure's range at the multibody
step 1e-4 s, and the difference shrinks by 4 per halving of the step (second order), so it is
the multibody discretization; the bound 3e-5 leaves a factor 10 for platforms, while a real
modelling difference (the paper preset's sin(theta) -> theta, its linear arm constraint) is
1e-2 to 1 of a range.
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
from rollplane.multibody import simulate_multibody
from rollplane.validate import FULL_MEASURES, difference_table, worst_difference

TIGHT = {"rtol": 1e-10, "atol": 1e-13}
TOLERANCE = 3e-5   # exact preset vs multibody at step 1e-4 s, relative to each measure's range


@pytest.fixture(scope="module")
def full():
    return rollplane.load_vehicle(model="full")


def compare(vehicle, options, duration):
    multibody = simulate_multibody(vehicle, duration=duration, **options).raise_for_status()
    exact = rollplane.simulate(vehicle, preset="exact", duration=duration, **TIGHT, **options)
    paper = rollplane.simulate(vehicle, preset="paper", duration=duration, **TIGHT, **options)
    table = difference_table(multibody, {"exact": exact, "paper": paper}, FULL_MEASURES)
    return multibody, exact, table


def test_bump_at_front_right_with_the_rear_hit_agrees_with_the_exact_preset(full):
    # FULLCAR.md 5 and 7.6: the rear-right wheel meets the pulse L / V = 0.9 s after the front
    options = {"input": "bump", "wheel": "FR", "speed": 3.0}
    multibody, exact, table = compare(full, options, duration=1.2)
    worst_exact, measure_exact = worst_difference(table, "exact")
    worst_paper, measure_paper = worst_difference(table, "paper")
    print(f"\nbump FR: exact {worst_exact:.2e} ({measure_exact}), paper {worst_paper:.2e} "
          f"({measure_paper})")
    assert worst_exact < TOLERANCE, table
    assert worst_paper > 1e-3 and worst_paper > 100.0 * worst_exact
    # the multibody engine's own road timing: the rear tire's load peak follows the front's by
    # L / V, and the left wheels (no input) move far less
    t = multibody.time
    delay = full.wheelbase / options["speed"]
    peak_front = t[np.argmax(multibody["d_tFR"])]
    peak_rear = t[np.argmax(multibody["d_tRR"])]
    assert peak_rear - peak_front == pytest.approx(delay, abs=0.02)
    assert np.ptp(multibody["z_0RR"]) == pytest.approx(0.05, rel=1e-4)
    assert np.max(np.abs(multibody["z_0RR"][t < delay])) == 0.0
    assert np.ptp(multibody["z_uRL"]) < 0.2 * np.ptp(multibody["z_uRR"])
    # every column of the full vehicle is filled, finite, in rollplane's order
    assert multibody.columns == exact.columns
    assert np.all(np.isfinite(multibody.series))
    # numerics: twice the multibody step, four times the difference (generalized-alpha is
    # second order), so what is left is discretization, not a difference of the models
    coarse = simulate_multibody(full, duration=1.2, step=2e-4, **options).raise_for_status()
    worst_coarse = worst_difference(difference_table(coarse, {"exact": exact}, FULL_MEASURES),
                                    "exact")[0]
    assert 3.5 < worst_coarse / worst_exact < 4.5, (worst_coarse, worst_exact)


def test_braking_step_agrees_with_the_exact_preset(full):
    # the braking couple -m_s a_x z_G (FULLCAR.md 5) pitches the nose down in both engines
    options = {"input": "braking", "a_x": -6.0}
    multibody, exact, table = compare(full, options, duration=1.0)
    worst_exact, measure_exact = worst_difference(table, "exact")
    worst_paper, measure_paper = worst_difference(table, "paper")
    print(f"\nbraking: exact {worst_exact:.2e} ({measure_exact}), paper {worst_paper:.2e} "
          f"({measure_paper})")
    assert worst_exact < TOLERANCE, table
    assert worst_paper > 100.0 * worst_exact
    assert multibody["pitch_deg"][-1] > 0.5 and multibody["z_front"][-1] < 0.0
    assert multibody["llt"][-1] > 0.0


def test_asymmetric_user_full_vehicle_agrees(full):
    # CG off the centreline, a heavier, stiffer rear-left corner with moved hard points and its
    # own damper; the rear roll centre given on the centreline (docs/validation.md: with a roll
    # centre off it, the two engines split the static roll moment between the axles differently)
    rear = full.rear
    hp = dataclasses.replace(rear.left.hard_points, strut_upper_mount=(-0.57, 0.71),
                             upper_arm_pivot=(-0.43, 0.545))
    left = dataclasses.replace(rear.left, spring_rate=52000.0, unsprung_mass=45.0,
                               hard_points=hp, damper="bilinear_0.2_2")
    rear = dataclasses.replace(rear, left=left, roll_centre_override=(0.0, rear.roll_centre[1]))
    user = full.replace(rear=rear, sprung=dataclasses.replace(full.sprung, cg=(0.03, 0.52)),
                        name="asymmetric full test vehicle")
    options = {"input": "bump", "wheel": "left", "speed": 5.0, "duration": 0.7}
    multibody = simulate_multibody(user, **options).raise_for_status()
    exact = rollplane.simulate(user, **TIGHT, **options)
    preloads = multibody.metadata["spring_preload_N"]
    assert preloads["RL"] != pytest.approx(preloads["RR"], rel=1e-3)
    for corner, preload in preloads.items():
        assert exact[f"f_spring_{corner}"][0] == pytest.approx(preload, rel=1e-9), corner
    table = difference_table(multibody, {"exact": exact}, FULL_MEASURES)
    assert worst_difference(table, "exact")[0] < TOLERANCE, table


@pytest.mark.parametrize("wheel", ["FL", "FR", "RL", "RR", "left", "right", "front", "rear",
                                   "all"])
@pytest.mark.parametrize("delay", [True, False], ids=["delay", "at-once"])
def test_every_wheel_option_puts_the_road_where_simulate_does(full, wheel, delay):
    # FULLCAR.md 5, written independently in multibody.full_run: which wheels meet the pulse and
    # when (a coarse step: the road columns are the inputs at the sample times)
    options = {"input": "pothole", "wheel": wheel, "wheelbase_delay": delay, "speed": 10.0,
               "duration": 0.45}
    multibody = simulate_multibody(full, step=1e-3, **options).raise_for_status()
    exact = rollplane.simulate(full, **options)
    for corner in ("FL", "FR", "RL", "RR"):
        np.testing.assert_allclose(multibody[f"z_0{corner}"], exact[f"z_0{corner}"], rtol=0,
                                   atol=1e-12, err_msg=corner)


def test_full_vehicle_options_follow_simulate(full):
    half = rollplane.load_vehicle()
    with pytest.raises(ValueError, match="wheel"):
        simulate_multibody(full, input="bump", wheel="right-rear", duration=0.01)
    with pytest.raises(ValueError, match="a_x"):
        simulate_multibody(full, input="bump", a_x=-3.0, duration=0.01)
    with pytest.raises(ValueError, match="full vehicle"):
        simulate_multibody(half, input="braking", duration=0.01)
    with pytest.raises(ValueError, match="wheel"):
        simulate_multibody(half, input="bump", wheel="RR", duration=0.01)


def test_validate_command_runs_the_full_vehicle_cases_for_a_user_file(tmp_path, capsys):
    text = vehicle_mod.default_full_vehicle_text().replace("cg = [0.000, 0.520]",
                                                           "cg = [0.020, 0.520]")
    assert "cg = [0.020, 0.520]" in text
    path = tmp_path / "offset_full.toml"
    path.write_text(text)
    out = tmp_path / "validation"
    assert main(["validate", "--vehicle", str(path), "--cases", "braking_asymmetric",
                 "--duration", "0.2", "--out", str(out)]) == 0
    assert "braking_asymmetric" in capsys.readouterr().out
    summary = json.loads((out / "validation.json").read_text())
    assert summary["vehicle_source"] == str(path)
    assert summary["model"] == "full" and summary["measures"] == list(FULL_MEASURES)
    (case,) = summary["cases"]
    assert set(case["measures"]) == set(FULL_MEASURES)
    assert case["damper"] == "bilinear_0.1_5"
    assert case["exact_max_rel_diff"] < TOLERANCE < case["paper_max_rel_diff"]
    assert "full-vehicle" in (out / "report.html").read_text()
    for name in ("differences.png", "differences.csv", "braking_asymmetric_overlay.svg",
                 "braking_asymmetric_differences.png"):
        assert (out / name).is_file(), name


def test_validate_refuses_a_half_car_case_for_the_full_vehicle(tmp_path, capsys):
    out = tmp_path / "validation"
    assert main(["validate", "--model", "full", "--cases", "bump_linear", "--out",
                 str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--cases" in err and "bump_FR_linear" in err, err
    assert list(tmp_path.iterdir()) == []
    assert main(["validate", "--vehicle", str(path_of_half(tmp_path)), "--model", "full",
                 "--out", str(out)]) == 1
    assert "--model full" in capsys.readouterr().err
    assert not out.exists()


def path_of_half(folder):
    path = folder / "half.toml"
    path.write_text(vehicle_mod.default_vehicle_text())
    return path
