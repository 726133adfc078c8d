"""Damper synthesis on the full vehicle (SYNTHESIS.md on FULLCAR.md): per-axle design variables,
the braking case, ``pitch_peak`` and the front/rear seat ride objectives."""
from __future__ import annotations

import tomllib

import numpy as np
import pandas as pd
import pytest

import rollplane
from rollplane import comfort, damper, measures
from rollplane.cli import main
from rollplane.roads import RoadSpec, generate_road
from rollplane.synthesis import synthesize
from rollplane.synthesis.cases import (CaseError, CaseSet, braking_case, default_cases,
                                       pulse_case, road_case)
from rollplane.synthesis.evaluate import Problem, open_executor
from rollplane.synthesis.space import DesignSpace, DesignSpaceError, apply_vehicle_values
from rollplane.vehicle import (default_full_vehicle_text, default_vehicle_text,
                               full_vehicle_from_dict, load_vehicle)

RHO = 2.0
CASES = CaseSet((pulse_case("bump", 6.0, duration=1.5), braking_case(duration=2.0),
                 road_case(speed=20.0, length=60.0)))
OPTIONS = dict(model="full", variables=f"front.zeta_c=0.1:0.5:2,rear.zeta_c=0.1:0.5:2,rho={RHO}",
               objectives="pitch_peak,ride_rms_wk_front,ride_rms_wk_rear,ride_peak,tire_load",
               cases=CASES, progress=False, figures=False)


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    out = tmp_path_factory.mktemp("full_grid")
    result = synthesize(out, scheduler="inprocess", **OPTIONS)
    return result, out


def _full_data():
    return tomllib.loads(default_full_vehicle_text())


def _row(table, front, rear):
    row = table[np.isclose(table["front.zeta_c"], front) & np.isclose(table["rear.zeta_c"], rear)]
    assert len(row) == 1
    return row.iloc[0]


def test_stored_objectives_equal_direct_runs(grid):
    # an independent path: the vehicle's own API, rollplane.simulate and the measures
    result, _ = grid
    row = _row(result.all, 0.5, 0.1)
    vehicle = load_vehicle(model="full")
    for axle, zeta in (("front", 0.5), ("rear", 0.1)):
        c_crit = vehicle.axle(axle).critical_damping
        vehicle = vehicle.with_damper(damper.bilinear(zeta, RHO, c_crit), axle=axle)
    braking = rollplane.simulate(vehicle, input="braking", a_x=-6.0, duration=2.0)
    assert row["pitch_peak"] == pytest.approx(np.max(np.abs(braking["pitch_deg"])), rel=1e-12)
    bump = rollplane.simulate(vehicle, input="bump", speed=6.0, wheel="right", duration=1.5)
    assert row["ride_peak"] == pytest.approx(np.max(np.abs(bump["z_s_ddot"])), rel=1e-12)
    spec = RoadSpec(road_class="C", length_m=60.0, seed=1, coherence="class",
                    track_width_m=2.0 * vehicle.front.half_track, lead_in_m=10.0)
    road = rollplane.simulate(vehicle, input="road", road=generate_road(spec).to_input(0.05),
                              speed=20.0, duration=3.0)
    fs = measures.sample_rate(road)
    a, b = vehicle.sprung.a, vehicle.sprung.b
    for key, station in (("ride_rms_wk_front", a - 0.3), ("ride_rms_wk_rear", -b + 0.3)):
        vertical = measures.seat_accelerations(road, vehicle, (station, -0.35, 0.0))["vertical"]
        expected = comfort.comfort_measures("Wk", vertical, fs, 0.5)["rms"]
        assert row[key] == pytest.approx(expected, rel=1e-12), key
    tires = measures.tire_measures(road, vehicle, 0.5)
    assert row["tire_load"] == pytest.approx(max(tires[f"dlc_{c}"] for c in
                                                 ("FL", "FR", "RL", "RR")), rel=1e-12)


def test_pitch_peak_falls_as_damping_rises(grid):
    table = grid[0].all
    assert (table["status"] == "ok").all()
    for rear in (0.1, 0.5):
        assert _row(table, 0.5, rear)["pitch_peak"] < _row(table, 0.1, rear)["pitch_peak"]
    for front in (0.1, 0.5):
        assert _row(table, front, 0.5)["pitch_peak"] < _row(table, front, 0.1)["pitch_peak"]
    # each axle's damper acts on its own end first: the front seat feels the front damper
    soft, front_firm = _row(table, 0.1, 0.1), _row(table, 0.5, 0.1)
    assert (front_firm["ride_rms_wk_front"] / soft["ride_rms_wk_front"]
            > front_firm["ride_rms_wk_rear"] / soft["ride_rms_wk_rear"])


def test_resume_evaluates_nothing_and_the_paper_dampers_are_per_axle(grid):
    result, out = grid
    again = synthesize(out, scheduler="inprocess", resume=True, **OPTIONS)
    assert again.summary["n_new_evaluations"] == 0
    pd.testing.assert_frame_equal(again.all, result.all)
    assert set(result.paper["damper"]) == {"linear", "bilinear_0.2_2", "bilinear_0.1_5"}
    assert (result.paper["status"] == "ok").all()


def test_dask_evaluation_is_identical_to_in_process(tmp_path, grid):
    with open_executor(None, n_workers=2) as executor:
        synthesize(tmp_path, scheduler=executor.client, chunk_size=2, **OPTIONS)
    assert (tmp_path / "all.csv").read_text() == (grid[1] / "all.csv").read_text()


def test_full_and_half_designs_never_share_a_store_key():
    half_data = tomllib.loads(default_vehicle_text())
    full_data = _full_data()
    cases = CaseSet((pulse_case("bump", 3.0),))
    design = {"zeta_c": 0.2, "rho": 2.0}
    keys = set()
    for data in (half_data, full_data):
        space = DesignSpace.from_spec("zeta_c=0.05:0.6,rho=1:8", data)
        keys.add(Problem(data, "x", space, cases, False).design_record(design)[0])
    # the same vehicle file data relabelled: the model alone must separate the keys
    space = DesignSpace.from_spec("zeta_c=0.05:0.6,rho=1:8", full_data)
    relabelled = Problem(full_data, "x", DesignSpace(space.variables, space.fixed,
                                                     space.damper_family, "half"), cases, False)
    keys.add(relabelled.design_record(design)[0])
    assert len(keys) == 3
    # per-axle values are part of the key
    space = DesignSpace.from_spec("front.zeta_c=0.1:0.5,rear.zeta_c=0.1:0.5,rho=2", full_data)
    problem = Problem(full_data, "x", space, cases, False)
    assert (problem.design_record({"front.zeta_c": 0.2, "rear.zeta_c": 0.3})[0]
            != problem.design_record({"front.zeta_c": 0.3, "rear.zeta_c": 0.2})[0])


def test_axle_variables_and_their_defaults():
    data = _full_data()
    vehicle = full_vehicle_from_dict(data)
    space = DesignSpace.from_spec("zeta_c=0.1:0.5,rho=1:8,rear.rho=3", data)
    design = {"zeta_c": 0.2, "rho": 4.0}
    assert space.axle_values(design, "front") == {"zeta_c": 0.2, "rho": 4.0}
    assert space.axle_values(design, "rear") == {"zeta_c": 0.2, "rho": 3.0}
    dampers = space.axle_dampers(design, vehicle)
    for axle, rho in (("front", 4.0), ("rear", 3.0)):
        c_crit = vehicle.axle(axle).critical_damping
        assert dampers[axle].origin_slopes() == pytest.approx((0.2 * c_crit, 0.2 * rho * c_crit))
    with pytest.raises(DesignSpaceError, match="rear.rho"):
        DesignSpace.from_spec("front.zeta_c=0.1:0.5,rear.zeta_c=0.1:0.5,front.rho=2", data)


def test_vehicle_paths_of_a_full_file_change_their_axle_only():
    data = _full_data()
    assert data["axles"]["rear"].get("same_as") == "front"
    space = DesignSpace.from_spec("axles.front.corners.right.spring_rate=30000:50000,"
                                  "axles.rear.anti_roll_bar.stiffness=400:900", data)
    values = space.vehicle_values({"axles.front.corners.right.spring_rate": 33000.0,
                                   "axles.rear.anti_roll_bar.stiffness": 800.0})
    vehicle = full_vehicle_from_dict(apply_vehicle_values(data, values))
    base = full_vehicle_from_dict(data)
    assert vehicle.front.left.spring_rate == vehicle.front.right.spring_rate == 33000.0
    assert vehicle.rear.right.spring_rate == base.rear.right.spring_rate
    assert vehicle.rear.anti_roll_bar.stiffness == 800.0
    assert vehicle.front.anti_roll_bar.stiffness == base.front.anti_roll_bar.stiffness


def test_full_vehicle_cases_and_objectives_are_refused_on_a_half_car():
    assert "braking" in [c.input for c in default_cases(model="full").cases]
    assert "braking" not in [c.input for c in default_cases().cases]
    with pytest.raises(CaseError, match="braking"):
        synthesize(None, cases=CaseSet((braking_case(),)), objectives="ride_peak,roll_peak",
                   scheduler="inprocess")
    with pytest.raises(ValueError, match="pitch_peak"):
        synthesize(None, objectives="pitch_peak,ride_peak", scheduler="inprocess")


@pytest.mark.parametrize("argv, option", [
    (["--vars", "front.zeta_c=0.1:0.5,rear.zeta_c=0.1:0.5,rho=2"], "--vars"),
    (["--vars", "zeta_c=0.1:0.5,rear.rho=2,rho=3"], "--vars"),
    (["--objectives", "ride_rms_wk_front,ride_peak"], "--model full"),
])
def test_cli_per_axle_variables_on_a_half_car(tmp_path, capsys, argv, option):
    out = tmp_path / "syn"
    assert main(["synthesize", "--scheduler", "inprocess", "--out", str(out)] + argv) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and option in err
    assert not out.exists()
