"""Damper synthesis with the steering tests (issue 18 item 6): step steer, sine with dwell and
fishhook cases on the full vehicle's handling model, and their objectives.

The references are independent of the synthesis path: ``rollplane.simulate`` on a vehicle built
by its own API and the pure metric functions of :mod:`rollplane.measures.handling` called here
(or the samples themselves: the fishhook's smallest tire load is ``min F_z`` of the columns)."""
from __future__ import annotations

import numpy as np
import pytest

import rollplane
from rollplane import damper
from rollplane.measures import handling as hm
from rollplane.synthesis import synthesize
from rollplane.synthesis.cases import (CaseError, CaseSet, case_set_from_dict, default_cases,
                                       load_cases, steering_case)
from rollplane.synthesis.objectives import ObjectiveError, required_inputs
from rollplane.vehicle import load_vehicle

STEP = steering_case("step-steer", duration=3.0)
SWD = steering_case("sine-dwell", duration=4.5)
FISHHOOK = steering_case("fishhook", duration=5.0)
CASES = CaseSet((STEP, SWD, FISHHOOK))
OBJECTIVES = ("yaw_rate_response_time,roll_overshoot,swd_yaw_rate_ratio_175,"
              "fishhook_min_tire_load")
CORNERS = ("FL", "FR", "RL", "RR")


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    out = tmp_path_factory.mktemp("handling_grid")
    return synthesize(out, model="full", variables="zeta_c=0.1:0.5:2,rho=1:4:2",
                      objectives=OBJECTIVES, cases=CASES, scheduler="inprocess",
                      progress=False, figures=False)


def _row(table, zeta_c, rho):
    row = table[np.isclose(table["zeta_c"], zeta_c) & np.isclose(table["rho"], rho)]
    assert len(row) == 1
    return row.iloc[0]


def _vehicle(zeta_c, rho):
    vehicle = load_vehicle(model="full")
    for axle in ("front", "rear"):
        c_crit = vehicle.axle(axle).critical_damping
        vehicle = vehicle.with_damper(damper.bilinear(zeta_c, rho, c_crit), axle=axle)
    return vehicle


def test_every_design_is_evaluated(grid):
    table = grid.all
    assert len(table) == 4
    assert (table["status"] == "ok").all(), table["message"].tolist()


def test_stored_objectives_equal_direct_runs_and_metric_functions(grid):
    row = _row(grid.all, 0.1, 4.0)
    vehicle = _vehicle(0.1, 4.0)
    step = rollplane.simulate(vehicle, input="step-steer", steer=STEP.steer,
                              steer_rate=STEP.steer_rate, speed=STEP.speed, duration=3.0)
    assert step.ok
    yaw = hm.step_response(step.time, step["delta_sw_deg"], step["r_deg_s"], steady_window=1.0)
    assert row["yaw_rate_response_time"] == pytest.approx(yaw["response_time_s"], rel=1e-12)
    assert 0.05 < yaw["response_time_s"] < 1.0        # a car's, not a number from nowhere
    roll = hm.step_response(step.time, step["delta_sw_deg"], step["roll_deg"], steady_window=1.0)
    assert row["roll_overshoot"] == pytest.approx(roll["peak"] / roll["steady"], rel=1e-12)

    swd = rollplane.simulate(vehicle, input="sine-dwell", steer=SWD.steer, speed=SWD.speed,
                             duration=4.5)
    assert swd.ok
    steer = swd["delta_sw_deg"]
    first_move = int(np.nonzero(steer != 0.0)[0][0])
    m = hm.sine_with_dwell_metrics(swd.time, steer, swd["r_deg_s"], swd["a_y"],
                                   zero_period_end=float(swd.time[first_move - 1]))
    assert row["swd_yaw_rate_ratio_175"] == pytest.approx(m["yaw_ratio_1_75"], rel=1e-12)

    fish = rollplane.simulate(vehicle, input="fishhook", steer=FISHHOOK.steer,
                              speed=FISHHOOK.speed, duration=5.0)
    smallest = min(np.min(fish[f"F_z{c}"]) for c in CORNERS)
    # maximised load, minimised objective: the column holds minus the smallest load
    assert row["fishhook_min_tire_load"] == pytest.approx(-smallest, rel=1e-12)
    assert 0.0 <= smallest < 0.5 * min(np.max(fish[f"F_z{c}"]) for c in CORNERS)


def test_more_rebound_damping_less_roll_overshoot(grid):
    # at light compression damping (zeta_c = 0.1) the rebound slope (rho = 1 -> 4) damps the
    # body's roll out of the turn: the step steer's roll overshoots less
    table = grid.all
    assert _row(table, 0.1, 4.0)["roll_overshoot"] < _row(table, 0.1, 1.0)["roll_overshoot"]
    # the overshoot of a step steer is small (a few per cent): peak / steady just above 1
    assert (table["roll_overshoot"] > 1.0).all() and (table["roll_overshoot"] < 1.2).all()


def test_steering_case_fields_are_validated():
    good = {"case": [{"input": "step-steer", "steer": 20.0, "speed": 20.0}]}
    cases = case_set_from_dict(good)
    (case,) = cases.cases
    assert (case.steer, case.steer_rate, case.speed, case.duration) == (20.0, 400.0, 20.0, 5.0)
    assert case.name == "step_steer_72kmh"
    bad = [({"input": "step-steer", "speed": 0.0}, "case[0].speed"),
           ({"input": "step-steer", "steer": 0.0}, "step-steer.steer"),
           ({"input": "step-steer", "steer": "big"}, "step-steer.steer"),
           ({"input": "sine-dwell", "steer_rate": 400.0}, "unknown key(s) steer_rate"),
           ({"input": "fishhook", "duration": -1.0}, "fishhook.duration"),
           ({"input": "fishhook", "amplitude": 0.05}, "amplitude")]
    for table, field in bad:
        with pytest.raises(CaseError) as info:
            case_set_from_dict({"case": [table]})
        message = str(info.value)
        assert field in message and "\n" not in message, message


def test_case_file_error_names_the_file_and_field(tmp_path):
    path = tmp_path / "cases.toml"
    path.write_text('[[case]]\ninput = "sine-dwell"\nsteer = 80.0\nspeed = -3.0\n')
    with pytest.raises(CaseError, match=r"cases\.toml.*case\[0\]\.speed"):
        load_cases(path)


def test_cli_bad_case_field_is_one_line_exit_1(tmp_path, capsys):
    from rollplane.cli import main

    path = tmp_path / "cases.toml"
    path.write_text('[[case]]\ninput = "step-steer"\nsteer = 0.0\n')
    out = tmp_path / "out"
    assert main(["synthesize", "--model", "full", "--cases", str(path), "--objectives",
                 "yaw_rate_response_time,roll_overshoot", "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert "step-steer.steer" in err and "\n" not in err
    assert not out.exists()


def test_steering_cases_and_objectives_need_a_full_vehicle():
    with pytest.raises(CaseError, match="step-steer.*full vehicle"):
        CaseSet((STEP,)).check_model("half")
    with pytest.raises(ObjectiveError, match="yaw_rate_response_time needs a full vehicle"):
        required_inputs(("yaw_rate_response_time", "roll_peak"), CASES.constraints,
                        default_cases(model="half"), model="half")


def test_default_full_set_runs_only_the_steering_case_an_objective_needs():
    full = default_cases(model="full")
    assert {"step-steer", "sine-dwell", "fishhook"} <= {c.input for c in full.cases}
    assert "step-steer" not in {c.input for c in default_cases().cases}
    needed = required_inputs(("yaw_rate_response_time", "fishhook_min_tire_load"),
                             full.constraints, full, model="full")
    assert needed == {"step-steer", "fishhook"}
    # roll overshoot: the lateral step and the step steer alike
    assert required_inputs(("roll_overshoot", "roll_peak"), full.constraints, full,
                           model="full") == {"lateral", "step-steer"}
