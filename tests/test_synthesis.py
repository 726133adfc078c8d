"""Damper synthesis (SYNTHESIS.md): Pareto filter, objectives, store/resume, search, CLI.

Everything here evaluates in process (``scheduler="inprocess"``) on tiny grids and short cases;
the Dask paths are in test_synthesis_dask.py.
"""
from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time

import tomllib

import numpy as np
import pandas as pd
import pytest
from figcheck import assert_figure

import rollplane
from rollplane import comfort
from rollplane.cli import main
from rollplane.synthesis import synthesize
from rollplane.synthesis import pareto
from rollplane.synthesis.cases import (CaseError, CaseSet, Constraints, lateral_case, load_cases,
                                       pulse_case, road_case)
from rollplane.synthesis.evaluate import design_setup
from rollplane.synthesis.objectives import constraint_values, liftoff_speed
from rollplane.synthesis.search import grid_designs
from rollplane.synthesis.evaluate import Problem
from rollplane.synthesis.space import DesignSpace, DesignSpaceError
from rollplane.vehicle import default_vehicle_text
from conftest import SUBPROCESS_HANG_GUARD_S

QUICK = CaseSet((pulse_case("bump", 3.0, duration=1.2), pulse_case("pothole", 6.0, duration=1.2),
                 lateral_case(duration=1.5)))
QUICK_OBJECTIVES = "ride_peak,roll_peak,camber_peak"


def _brute_front(points):
    """Non-dominated rows by the definition, one pair at a time."""
    keep = []
    for i, p in enumerate(points):
        dominated = False
        for j, q in enumerate(points):
            if j != i and all(a <= b for a, b in zip(q, p)) and any(a < b for a, b in zip(q, p)):
                dominated = True
                break
        keep.append(not dominated)
    return np.array(keep)


# --- Pareto filter, ranks, knee ------------------------------------------------------------

@pytest.mark.parametrize("n, m, integer", [(200, 2, False), (300, 3, True), (150, 4, True)])
def test_pareto_mask_matches_brute_force(rng, n, m, integer):
    points = rng.integers(0, 6, size=(n, m)).astype(float) if integer else rng.random((n, m))
    assert np.array_equal(pareto.pareto_mask(points, block=37), _brute_front(points.tolist()))


def test_pareto_ranks_peel_fronts_like_brute_force(rng):
    points = rng.integers(0, 5, size=(80, 3)).astype(float)
    ranks = pareto.pareto_ranks(points)
    remaining = list(range(len(points)))
    rank = 1
    while remaining:
        front = _brute_front(points[remaining].tolist())
        assert all(ranks[remaining[k]] == rank for k in np.flatnonzero(front))
        remaining = [r for r, f in zip(remaining, front) if not f]
        rank += 1
    # duplicates share a rank and do not dominate each other
    assert pareto.pareto_mask([[1.0, 2.0], [1.0, 2.0], [2.0, 3.0]]).tolist() == [True, True, False]


def test_knee_is_closest_to_utopia_after_normalising():
    # front (0, 10), (1, 4), (4, 1), (10, 0): normalised distances 1, 0.447, 0.447, 1 -> tie, first
    front = [[0.0, 10.0], [1.0, 4.0], [4.0, 1.0], [10.0, 0.0]]
    assert pareto.knee_index(front) == 1
    # scaling an objective does not move the knee (normalisation)
    scaled = [[a * 1000.0, b] for a, b in [[0.0, 10.0], [3.0, 3.0], [1.0, 6.0], [10.0, 0.0]]]
    assert pareto.knee_index(scaled) == 1
    with pytest.raises(ValueError, match="finite"):
        pareto.pareto_mask([[1.0, np.nan]])


# --- design space, cases, objectives ------------------------------------------------------

def test_grid_has_the_requested_levels_and_bounds():
    data = {"anti_roll_bar": {"stiffness": 560.0}}
    space = DesignSpace.from_spec("zeta_c=0.1:0.5,rho=1:4", data)
    designs = grid_designs(space, 16)
    assert len(designs) == 16
    assert sorted({d["zeta_c"] for d in designs}) == pytest.approx([0.1, 0.1 + 0.4 / 3,
                                                                    0.1 + 0.8 / 3, 0.5])
    space = DesignSpace.from_spec("zeta_c=0.1:0.5:3,rho=1:4,anti_roll_bar.stiffness=0:1000", data)
    designs = grid_designs(space, 27)
    assert len(designs) == 27 and len({d["zeta_c"] for d in designs}) == 3


@pytest.mark.parametrize("spec, text", [
    ("zeta_c=0.1:0.5", "rho"),                          # a damper family needs all its variables
    ("zeta_c=0.1:0.5,rho=1:4,compression_low=1000", "combined"),
    ("zeta_c=0.5:0.1,rho=2", "lower < upper"),
    ("zeta_c=0.1:0.5,rho=2,anti_roll_bar.stifness=0:10", "stifness"),
    ("zeta_c=0.1:0.5,rho=2,foo=1:2", "unknown"),
    ("zeta_c=0.2,rho=2", "searched"),
])
def test_bad_variables_are_named(spec, text):
    with pytest.raises(DesignSpaceError, match=text):
        DesignSpace.from_spec(spec, tomllib.loads(default_vehicle_text()))


def test_corner_path_is_applied_to_both_corners():
    data = tomllib.loads(default_vehicle_text())
    # an explicit left corner (the mirror of the right one) must follow the right one's field
    left = json.loads(json.dumps(data["corners"]["right"]))
    left["hard_points"] = {k: ([-v[0], v[1]] if isinstance(v, list) else v)
                           for k, v in left["hard_points"].items()}
    for source in (data, {**data, "corners": {"right": data["corners"]["right"], "left": left}}):
        space = DesignSpace.from_spec("corners.right.spring_rate=30000:50000,zeta_c=0.2,rho=2",
                                      source)
        problem = Problem(source, "test", space, QUICK, False)
        v, damper = design_setup(problem, {"corners.right.spring_rate": 45000.0})
        assert v.left.spring_rate == v.right.spring_rate == 45000.0
        assert damper.origin_slopes() == pytest.approx((0.2 * v.critical_damping,
                                                        0.4 * v.critical_damping))


def test_case_file_roundtrip_and_errors(tmp_path):
    path = tmp_path / "cases.toml"
    path.write_text("""
preset = "paper"
travel_limit = 0.09
[[case]]
input = "bump"
speeds = [3, 9]
duration = 2.0
[[case]]
input = "lateral"
a_max = 4.0
[[case]]
input = "road"
road_class = "B"
speed = 10
length = 100
seed = 7
[constraints]
min_liftoff_speed = 6
""")
    cs = load_cases(path)
    assert [c.name for c in cs.cases] == ["bump_3", "bump_9", "lateral", "road_B_10"]
    assert cs.preset == "paper" and cs.travel_limit == 0.09
    assert cs.cases[1].speed == 9.0 and cs.cases[1].amplitude == 0.05 and cs.cases[1].x_d == 0.4
    assert cs.cases[2].a_max == 4.0 and cs.cases[2].duration == 4.0
    assert cs.cases[3].duration == pytest.approx(10.0) and cs.cases[3].lead_in_s == 1.0
    assert cs.constraints.min_liftoff_speed == 6.0
    path.write_text('[[case]]\ninput = "bump"\nspeed = 3\nheight = 0.1\n')
    with pytest.raises(CaseError, match="height"):
        load_cases(path)
    with pytest.raises(CaseError, match="past the end"):
        road_case(speed=20.0, length=100.0, duration=6.0)


def test_liftoff_speed_and_constraint_signs():
    cs = CaseSet(tuple(pulse_case(k, s) for k in ("bump", "pothole") for s in (3.0, 6.0, 9.0)),
                 constraints=Constraints(min_liftoff_speed=6.0, max_damper_force=1000.0))
    nlt = {"bump_3": 0.2, "bump_6": 0.5, "bump_9": 1.0, "pothole_3": 0.3, "pothole_6": 0.8,
           "pothole_9": 1.0}
    m = {name: {"nlt": v, "damper_force": 500.0 + 100 * k} for k, (name, v) in
         enumerate(nlt.items())}
    assert liftoff_speed(cs, m) == 9.0
    g = constraint_values(cs.constraints, cs, m)
    assert g["g_min_liftoff_speed"] < 0            # no lift-off at or below 6 m/s
    assert g["g_max_damper_force"] == pytest.approx(1000.0 / 1000.0 - 1.0)
    m["pothole_6"]["nlt"] = 1.0                     # now a wheel lifts at 6 m/s
    assert liftoff_speed(cs, m) == 6.0
    assert constraint_values(cs.constraints, cs, m)["g_min_liftoff_speed"] > 0
    for name in m:
        m[name]["nlt"] = 0.5
    assert liftoff_speed(cs, m) == 12.0            # censored: top speed + last step


# --- objectives of stored designs against direct runs --------------------------------------

def test_stored_objectives_equal_direct_simulations(tmp_path, vehicle):
    cases = CaseSet(QUICK.cases + (road_case(speed=20.0, length=40.0, seed=3),))
    result = synthesize(tmp_path / "s", variables="zeta_c=0.1:0.4:2,rho=1.5:4:2",
                        objectives="ride_peak,roll_peak,camber_peak,tire_load,ride_rms_wk,"
                                   "roll_overshoot",
                        cases=cases, scheduler="inprocess", progress=False, figures=False)
    table = pd.read_csv(tmp_path / "s" / "all.csv")
    assert len(table) == 4 and (table["status"] == "ok").all()
    row = table.iloc[3]
    design = {"damper": "bilinear", "zeta_c": float(row["zeta_c"]), "rho": float(row["rho"])}
    bump = rollplane.simulate(vehicle, input="bump", speed=3.0, duration=1.2, **design).peaks()
    pothole = rollplane.simulate(vehicle, input="pothole", speed=6.0, duration=1.2,
                                 **design).peaks()
    lateral = rollplane.simulate(vehicle, input="lateral", duration=1.5, **design)
    assert row["ride_peak"] == pytest.approx(max(abs(bump["z_s_ddot"]),
                                                 abs(pothole["z_s_ddot"])), rel=1e-12)
    assert row["camber_peak"] == pytest.approx(max(abs(p[k]) for p in (bump, pothole)
                                                   for k in ("camber_L_deg", "camber_R_deg")),
                                               rel=1e-12)
    roll = lateral["roll_deg"]
    assert row["roll_peak"] == pytest.approx(np.max(np.abs(roll)), rel=1e-12)
    tail = roll[lateral.time >= lateral.time[-1] - 0.5 - 1e-9]
    assert row["roll_overshoot"] == pytest.approx(np.max(np.abs(roll)) / abs(tail.mean()),
                                                  rel=1e-12)
    # road: same realisation, DLC from the hand statics K_t delta_u = (m_s/2 + m_u) g (MODEL.md 6)
    from rollplane import roads

    spec = roads.RoadSpec(road_class="C", length_m=40.0, track_width_m=2 * vehicle.half_track,
                          seed=3)
    road = roads.generate_road(spec).to_input(0.05)
    run = rollplane.simulate(vehicle, input="road", road=road, speed=20.0, duration=2.0,
                             **design)
    after = run.time >= 10.0 / 20.0 - 1e-9
    static = (vehicle.sprung.mass / 2 + vehicle.right.unsprung_mass) * vehicle.gravity
    dlc = max(np.std(run[f"F_t{s}"][after]) / static for s in "LR")
    assert row["tire_load"] == pytest.approx(dlc, rel=1e-6)
    # the seat of ROADS.md 4 is the centreline at G's height: G itself for this vehicle
    a_w = comfort.weight_signal("Wk", run["z_G_ddot"], 1000.0)[after]
    assert row["ride_rms_wk"] == pytest.approx(np.sqrt(np.mean(a_w ** 2)), rel=1e-6)
    # the store holds every design once and the paper's dampers
    with sqlite3.connect(tmp_path / "s" / "store.sqlite") as db:
        assert db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0] == 4 + 3
    summary = json.loads((tmp_path / "s" / "summary.json").read_text())
    assert set(summary["paper_dampers"]) == {"linear", "bilinear_0.2_2", "bilinear_0.1_5"}
    paper = summary["paper_dampers"]["bilinear_0.1_5"]["objectives"]
    direct = rollplane.simulate(vehicle, input="lateral", duration=1.5, damper="bilinear_0.1_5")
    assert paper["roll_peak"] == pytest.approx(abs(direct.peaks()["roll_deg"]), rel=1e-12)


def test_travel_objective_is_the_strut_travel_from_rest(vehicle):
    result = synthesize(variables="zeta_c=0.1:0.3:2,rho=2", objectives="ride_peak,travel",
                        cases=QUICK, travel_limit=0.08, constraints="max_travel=0.03",
                        scheduler="inprocess", progress=False)
    row = result.all.iloc[1]
    travel = 0.0
    for case in QUICK.cases:
        run = rollplane.simulate(vehicle, damper="bilinear", zeta_c=0.3, rho=2.0,
                                 **case.simulate_kwargs())
        for side in "LR":   # the run starts at rest: dl(0) is the static deflection
            dl = run[f"dl_{side}"]
            travel = max(travel, np.max(np.abs(dl - dl[0])))
    assert row["travel"] == pytest.approx(travel / 0.08, rel=1e-9)
    assert row["g_max_travel"] == pytest.approx(travel / 0.03 - 1.0, rel=1e-9)
    assert row["feasible"] == (travel <= 0.03)


def test_multistage_without_knee_equals_the_bilinear_damper(vehicle):
    c_c = 0.2 * vehicle.critical_damping
    bilinear = synthesize(variables="zeta_c=0.2:0.3:2,rho=3", objectives=QUICK_OBJECTIVES,
                          cases=QUICK, scheduler="inprocess", progress=False)
    multistage = synthesize(
        variables=f"compression_low={c_c}:{1.5 * c_c}:2,rebound_low={3 * c_c}:{4.5 * c_c}:2,"
                  "compression_knee=0.1,rebound_knee=0.1,compression_high_ratio=1,"
                  "rebound_high_ratio=1",
        objectives=QUICK_OBJECTIVES, cases=QUICK, scheduler="inprocess", progress=False)
    a = bilinear.all.set_index("design_id")
    b = multistage.all.set_index("design_id").loc[[0, 3]]   # (c, 3c) and (1.5c, 4.5c)
    for name in QUICK_OBJECTIVES.split(","):
        assert b[name].to_numpy() == pytest.approx(a[name].to_numpy(), rel=1e-6)


def test_stiffer_anti_roll_bar_rolls_less_and_bad_vehicles_fail_cleanly():
    result = synthesize(variables="anti_roll_bar.stiffness=0:20000:3,zeta_c=0.2,rho=2",
                        objectives="roll_peak,camber_peak", cases=QUICK, scheduler="inprocess",
                        progress=False)
    roll = result.all.sort_values("anti_roll_bar.stiffness")["roll_peak"].to_numpy()
    assert roll[0] > roll[1] > roll[2]
    failed = synthesize(variables="corners.right.tire.radius=0.30:0.32:2,zeta_c=0.2,rho=2",
                        objectives="roll_peak,camber_peak", cases=QUICK, scheduler="inprocess",
                        progress=False)
    assert (failed.all["status"] == "failed").all() and failed.summary["n_pareto"] == 0
    assert failed.all["message"].str.contains("wheel_centre").all()
    assert failed.summary["knee"] is None and not failed.all["feasible"].any()


def test_constraint_makes_designs_infeasible():
    result = synthesize(variables="zeta_c=0.1:0.6:3,rho=1:5:2", objectives=QUICK_OBJECTIVES,
                        cases=QUICK, constraints="max_damper_force=1500", scheduler="inprocess",
                        progress=False)
    table = result.all
    assert ((table["g_max_damper_force"] <= 0) == table["feasible"]).all()
    assert table["feasible"].any() and not table["feasible"].all()
    assert table.loc[~table["feasible"], "rank"].isna().all()
    assert table.loc[table["pareto"], "feasible"].all()


# --- search -------------------------------------------------------------------------------

def test_nsga2_is_seeded_and_resumes_from_the_store(tmp_path):
    options = dict(variables="zeta_c=0.05:0.6,rho=1:8", objectives="ride_peak,roll_peak",
                   cases=CaseSet((pulse_case("bump", 6.0, duration=0.8),
                                  lateral_case(duration=1.0))),
                   method="nsga2", n=24, pop_size=8, scheduler="inprocess", progress=False,
                   figures=False)
    first = synthesize(tmp_path / "a", seed=3, **options)
    again = synthesize(tmp_path / "b", seed=3, **options)
    other = synthesize(seed=4, **options)
    assert len(first.all) >= 20 and "generation" in first.all.columns
    assert (tmp_path / "a" / "all.csv").read_text() == (tmp_path / "b" / "all.csv").read_text()
    assert not first.all[["zeta_c", "rho"]].equals(other.all[["zeta_c", "rho"]])
    resumed = synthesize(tmp_path / "a", seed=3, resume=True, **options)
    assert resumed.summary["n_new_evaluations"] == 0
    assert (tmp_path / "a" / "all.csv").read_text() == (tmp_path / "b" / "all.csv").read_text()


def test_resume_reevaluates_after_a_case_change_and_reuses_same_cases(tmp_path):
    """The store key holds the load cases: a resume with other cases must not reuse results."""
    cases = CaseSet((pulse_case("bump", 3.0, duration=0.6),))
    changed = CaseSet((pulse_case("bump", 9.0, duration=0.6),))   # same designs, faster bump
    options = dict(variables="zeta_c=0.1:0.4:2,rho=1.5:4:2", objectives="ride_peak,camber_peak",
                   scheduler="inprocess", progress=False, figures=False)
    n_designs = 4 + 3   # the grid and the paper's dampers
    first = synthesize(tmp_path / "s", cases=cases, **options)
    assert first.summary["n_new_evaluations"] == n_designs
    same = synthesize(tmp_path / "s", cases=cases, resume=True, **options)
    assert same.summary["n_new_evaluations"] == 0
    assert same.summary["n_from_store"] == n_designs
    pd.testing.assert_frame_equal(same.all, first.all)
    other = synthesize(tmp_path / "s", cases=changed, resume=True, **options)
    assert other.summary["n_new_evaluations"] == n_designs
    assert other.summary["n_from_store"] == 0
    # and its numbers are those of the new cases, not the stored ones
    fresh = synthesize(cases=changed, **options)
    np.testing.assert_array_equal(other.all["ride_peak"], fresh.all["ride_peak"])
    assert not np.allclose(other.all["ride_peak"], first.all["ride_peak"])
    with sqlite3.connect(tmp_path / "s" / "store.sqlite") as db:
        assert db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0] == 2 * n_designs


# --- CLI, kill and resume -----------------------------------------------------------------

def _cli(*args):
    return subprocess.Popen([sys.executable, "-m", "rollplane", "synthesize", *args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _stored(path):
    try:
        with sqlite3.connect(path, timeout=60) as db:
            return db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]
    except sqlite3.Error:
        return 0


def test_killed_run_resumes_to_the_same_tables(tmp_path):
    cases = tmp_path / "cases.toml"
    cases.write_text('[[case]]\ninput = "bump"\nspeeds = [3, 9]\nduration = 2.0\n'
                     '[[case]]\ninput = "lateral"\nduration = 2.0\n')
    args = ["--vars", "zeta_c=0.05:0.6,rho=1:8", "--objectives", QUICK_OBJECTIVES, "--n", "36",
            "--cases", str(cases), "--scheduler", "inprocess", "--numba-threads", "1",
            "--chunk-size", "1", "--quiet", "--no-figures"]
    total = 36 + 3
    killed = tmp_path / "killed"
    proc = _cli(*args, "--out", str(killed))
    # poll until a few designs are stored (the loop also ends if the run finishes first: then
    # the count check below fails, not a clock)
    while _stored(killed / "store.sqlite") < 4 and proc.poll() is None:
        time.sleep(0.005)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    before = _stored(killed / "store.sqlite")
    assert 4 <= before < total, f"the run was not killed part-way ({before} of {total} stored)"
    assert not (killed / "all.csv").exists()
    # without --resume the store is not silently reused
    refused = _cli(*args, "--out", str(killed))
    _, err = refused.communicate(timeout=SUBPROCESS_HANG_GUARD_S)
    assert refused.returncode == 1 and "--resume" in err and err.count("\n") == 1
    resumed = _cli(*args, "--out", str(killed), "--resume")
    out, err = resumed.communicate(timeout=SUBPROCESS_HANG_GUARD_S)
    assert resumed.returncode == 0, err
    summary = json.loads((killed / "summary.json").read_text())
    assert summary["n_new_evaluations"] == total - before
    assert summary["n_from_store"] == before
    assert _stored(killed / "store.sqlite") == total
    whole = tmp_path / "whole"     # uninterrupted, in this process (and all threads)
    k = args.index("--numba-threads")
    in_process = args[:k] + args[k + 2:]
    assert main(["synthesize", *in_process, "--out", str(whole)]) == 0
    assert (killed / "all.csv").read_text() == (whole / "all.csv").read_text()
    assert (killed / "pareto.csv").read_text() == (whole / "pareto.csv").read_text()


@pytest.mark.parametrize("args, text", [
    (["--vars", "zeta_c=0.1:0.5"], "rho"),
    (["--objectives", "ride_peak,speed"], "unknown"),
    (["--objectives", "ride_peak"], "2 or more"),
    (["--objectives", "ride_peak,travel"], "travel limit"),
    (["--method", "grid", "--n", "0"], "--n"),
    (["--constraints", "min_liftoff_speed=2"], "min_liftoff_speed"),
])
def test_cli_errors_are_one_line(tmp_path, capsys, args, text):
    assert main(["synthesize", *args, "--scheduler", "inprocess", "--out",
                 str(tmp_path / "x")]) == 1
    err = capsys.readouterr().err
    assert text in err and err.count("\n") == 1
    assert not (tmp_path / "x" / "all.csv").exists()


def test_cli_writes_figures_and_report(tmp_path, capsys):
    cases = tmp_path / "cases.toml"
    cases.write_text('[[case]]\ninput = "bump"\nspeed = 3\nduration = 1.2\n'
                     '[[case]]\ninput = "pothole"\nspeed = 6\nduration = 1.2\n'
                     '[[case]]\ninput = "lateral"\nduration = 1.5\n')
    out = tmp_path / "run"
    assert main(["synthesize", "--vars", "zeta_c=0.05:0.6:3,rho=1:8:3", "--objectives",
                 QUICK_OBJECTIVES, "--cases", str(cases), "--scheduler", "inprocess", "--quiet",
                 "--out", str(out)]) == 0
    assert "knee:" in capsys.readouterr().out
    for name in ("pareto_matrix", "design_space", "knee_responses"):
        assert (out / "figures" / f"{name}.svg").exists()
        expected_axes = {"pareto_matrix": 4, "design_space": 2, "knee_responses": 12}[name]
        assert_figure(out / "figures" / f"{name}.png", n_axes=expected_axes)
    html = (out / "report.html").read_text()
    assert html.count("data:image/png;base64") == 3 and "bilinear_0.1_5" in html
    summary = json.loads((out / "summary.json").read_text())
    front = pd.read_csv(out / "pareto.csv")
    assert summary["n_pareto"] == len(front) and summary["n_evaluated"] == 9
    assert summary["knee"]["design_id"] in front["design_id"].tolist()
    # every front design is non-dominated among all feasible designs (independent check)
    table = pd.read_csv(out / "all.csv")
    names = QUICK_OBJECTIVES.split(",")
    mask = _brute_front(table[names].to_numpy().tolist())
    assert sorted(table.loc[mask, "design_id"]) == sorted(front["design_id"])
    knee = pd.read_csv(out / "figures" / "knee_responses.csv")
    assert set(knee["design"]) == {"linear", "bilinear_0.2_2", "bilinear_0.1_5", "knee"}
