"""The explorer without a browser: field validation, export texts, rear-view poses, the page's
logic on a session object, and the server's listening address.

References: the exported files are checked by running them through the public API and the
command line (``rollplane simulate``) and comparing with the page's own run; poses against the
vehicle file's hard points (arm lengths, tire radius) and the model's output columns; the
listening socket through the operating system (psutil).
"""
from __future__ import annotations

import dataclasses
import json
import math
import shlex

import numpy as np
import pytest

import rollplane
from rollplane import cli
from rollplane.explore import case as cs
from rollplane.explore import export, poses

pn = pytest.importorskip("panel")


@pytest.fixture(scope="module")
def vehicle():
    return rollplane.load_vehicle()


# --- fields -------------------------------------------------------------------------------------

def test_parse_field_accepts_in_range_and_converts_to_si():
    assert cs.parse_field(cs.CASE_FIELDS["speed"], "12.5") == 12.5
    assert cs.parse_field(cs.CASE_FIELDS["amplitude"], " 80 ") == pytest.approx(0.08)
    assert cs.parse_field(cs.CASE_FIELDS["amplitude"], "1") == pytest.approx(1e-3)
    assert cs.parse_field(cs.DAMPER_FIELDS["bilinear"]["zeta_c"], "0,25") == 0.25


@pytest.mark.parametrize("name, text, fragment", [
    ("speed", "-3", "speed [m/s]: must be between 0.5 and 40, got -3"),
    ("speed", "0", "between 0.5 and 40"),
    ("speed", "abc", "is not a number"),
    ("speed", "nan", "finite"),
    ("speed", "inf", "finite"),
    ("amplitude", "501", "pulse height/depth [mm]"),
    ("road_seed", "1.5", "whole number"),
])
def test_parse_field_refuses_bad_values_naming_the_field(name, text, fragment):
    with pytest.raises(cs.FieldError, match=None) as info:
        cs.parse_field(cs.CASE_FIELDS[name], text)
    assert fragment in str(info.value)


def test_damper_fields_refuse_out_of_range():
    with pytest.raises(cs.FieldError, match="zeta_c"):
        cs.parse_field(cs.DAMPER_FIELDS["bilinear"]["zeta_c"], "2")
    with pytest.raises(cs.FieldError, match="rho"):
        cs.check_damper({"kind": "bilinear", "zeta_c": 0.1, "rho": 0.0})
    with pytest.raises(cs.FieldError, match="damper type"):
        cs.check_damper({"kind": "magic"})


def test_check_case_refuses_bad_choices():
    with pytest.raises(cs.FieldError, match="preset"):
        cs.check_case(cs.Case(preset="fast"))
    with pytest.raises(cs.FieldError, match="speed"):
        cs.Case().with_(speed=-1.0)


# --- runs ---------------------------------------------------------------------------------------

def test_run_case_equals_the_api_with_the_named_builders(vehicle):
    case = cs.Case(speed=6.0, amplitude=0.07, wheel="left")
    damper = cs.build_damper({"kind": "bilinear", "zeta_c": 0.15, "rho": 3.0}, vehicle, "x")
    page = cs.run_case(case, damper, vehicle)
    api = rollplane.simulate(vehicle, input="bump", speed=6.0, amplitude=0.07, wheel="left",
                             damper="bilinear", zeta_c=0.15, rho=3.0, duration=3.0)
    assert page.ok and api.ok
    np.testing.assert_array_equal(page.series, api.series)


def test_measures_from_static_start_at_zero(vehicle):
    damper = cs.build_damper({"kind": "linear", "coefficient": 3000.0}, vehicle, "x")
    result = cs.run_case(cs.Case(), damper, vehicle)
    travel = cs.measure_values(result, "dl_R")
    assert travel[0] == 0.0
    # the column counts from the spring's free length; the travel is its change (mm)
    assert travel[-1] == pytest.approx((result["dl_R"][-1] - result["dl_R"][0]) * 1e3)
    peaks = cs.measure_peaks(result)
    assert peaks["z_s_ddot"] == result.peaks()["z_s_ddot"]


def test_sweep_peaks_match_single_runs(vehicle):
    damper = cs.build_damper({"kind": "bilinear", "zeta_c": 0.1, "rho": 5.0}, vehicle, "x")
    case = cs.Case(input="pothole")
    sweep = cs.sweep(case, damper, vehicle)
    cases = [dict(c, damper=None) for c in sweep.cases[::12]]
    frame = cs.run_sweep_chunk(cases, vehicle.with_damper(damper))
    curve = cs.sweep_peaks(frame, "roll_deg")
    for speed, value in zip(sweep.values[::12], curve):
        single = cs.run_case(case.with_(speed=speed), damper, vehicle)
        assert value == pytest.approx(abs(single.peaks()["roll_deg"]), rel=1e-12)
    lateral = cs.sweep(cs.Case(input="lateral", duration=4.0), damper, vehicle)
    assert lateral.variable == "a_max" and all(c["a_max"] == a for c, a in
                                               zip(lateral.cases, lateral.values))


def test_failed_run_has_a_message_not_nan(vehicle):
    damper = cs.build_damper({"kind": "bilinear", "zeta_c": 0.1, "rho": 5.0}, vehicle, "x")
    result = cs.run_case(cs.Case(speed=10.0, amplitude=0.5), damper, vehicle)
    assert not result.ok and "cannot assemble" in result.message
    assert np.all(np.isfinite(result.series))


# --- export -------------------------------------------------------------------------------------

DAMPERS = {"A": {"kind": "bilinear", "zeta_c": 0.137, "rho": 4.2},
           "B": {"kind": "multistage", "compression_low": 3500.0, "compression_knee": 0.12,
                 "compression_high": 900.0, "rebound_low": 9000.0, "rebound_knee": 0.08,
                 "rebound_high": 2500.5}}


def test_exported_vehicle_and_command_line_reproduce_the_page(tmp_path, vehicle, monkeypatch):
    """Run the exported script's commands (rollplane simulate) on the exported vehicle file:
    their peaks are the page's peaks, bit for bit."""
    text = export.vehicle_toml(rollplane.vehicle.default_vehicle_text(), DAMPERS)
    (tmp_path / export.VEHICLE_FILE).write_text(text)
    case = cs.Case(input="pothole", speed=7.5, amplitude=0.065, x_d=0.5, wheel="both")
    script = export.script(case, DAMPERS, rollplane.vehicle.default_vehicle_text(), vehicle.name)
    commands = [line for line in script.splitlines() if line.startswith("rollplane ")]
    assert len(commands) == 2
    monkeypatch.chdir(tmp_path)
    for label, command in zip("AB", commands):
        args = shlex.split(command)
        assert cli.main(args[1:]) == 0
        out = args[args.index("--out") + 1]
        peaks = json.loads((tmp_path / out / "peaks.json").read_text())
        page = cs.run_case(case, cs.build_damper(DAMPERS[label], vehicle, "x"), vehicle).peaks()
        for name in ("z_s_ddot", "roll_deg", "camber_R_deg", "nlt"):
            assert peaks[name] == page[name], (label, name)
    # the file selects damper A and loads as a vehicle
    loaded = rollplane.load_vehicle(tmp_path / export.VEHICLE_FILE)
    assert loaded.damper == "explore_A"
    assert loaded.dampers["explore_B"].kind == "multistage"


def test_exported_vehicle_comments_out_corner_dampers(tmp_path):
    source = rollplane.vehicle.default_vehicle_text().replace(
        '# damper = "linear"                    # optional', 'damper = "bilinear_0.2_2"  # x')
    assert rollplane.vehicle.vehicle_from_dict(__import__("tomllib").loads(source)).right.damper
    text = export.vehicle_toml(source, DAMPERS)
    (tmp_path / "v.toml").write_text(text)
    loaded = rollplane.load_vehicle(tmp_path / "v.toml")
    assert loaded.right.damper is None and loaded.corner_damper("right").label == "explore_A"


def test_exported_names_avoid_existing_dampers():
    source = rollplane.vehicle.default_vehicle_text() + (
        '\n[dampers.explore_A]\ntype = "linear"\ncoefficient = 1000.0\n')
    names = export.damper_names(source)
    assert names == {"A": "explore_A_2", "B": "explore_B"}
    assert '[dampers."explore_A_2"]' in export.vehicle_toml(source, DAMPERS)


def test_command_line_of_a_random_road_is_a_ride_run():
    case = cs.Case(input="road", road_class="D", road_length=120.0, road_seed=7, speed=15.0)
    line = export.command_line(case, "explore_A")
    assert line.startswith("rollplane ride --vehicle rollplane_explore_vehicle.toml")
    for part in ("--class D", "--length 120", "--seed 7", "--speed 15", "--damper explore_A"):
        assert part in line
    args = cli.build_parser().parse_args(shlex.split(line)[1:])
    assert args.road_class == "D" and args.length == 120.0 and args.seed == 7


def test_exact_numbers_in_the_command_line():
    case = cs.Case(speed=0.1 + 0.2 + 2.7, amplitude=0.0123456789)
    line = export.command_line(case, "d")
    args = cli.build_parser().parse_args(shlex.split(line)[1:])
    assert args.speed == case.speed and args.amplitude == case.amplitude


def test_envelope_keeps_every_extreme_of_a_long_signal():
    from rollplane.explore.widgets import envelope

    t = np.linspace(0.0, 10.0, 100_001)
    values = np.sin(37.0 * t) * np.exp(-0.2 * t)
    values[54_321] = 3.0   # a spike between samples of any stride
    t_out, v_out = envelope(t, values, limit=1000)
    assert len(t_out) == len(v_out) <= 1000
    assert v_out.max() == 3.0 and v_out.min() == values[:len(values) // 500 * 500].min()
    assert np.all(np.diff(t_out) >= 0) and set(v_out) <= set(values)
    short = values[:500]
    assert envelope(t[:500], short, limit=1000)[1] is short   # short signals drawn as they are


# --- poses --------------------------------------------------------------------------------------

def test_design_pose_stands_on_the_road(vehicle):
    geos = poses.geometries(vehicle)
    pose = poses.sample_pose(geos, (0.0, 0.0, 0.0, 0.0), (0.0, 0.0))
    drawing = poses.drawing(pose)
    radius = vehicle.right.tire.radius
    for side, k in (("left", 0), ("right", 1)):
        assert pose[side]["C"] == pytest.approx(vehicle.corner(side).hard_points.wheel_centre)
        assert min(drawing["tires"]["zs"][k]) == pytest.approx(0.0, abs=1e-12)
        assert max(drawing["tires"]["zs"][k]) == pytest.approx(2 * radius)
    assert max(drawing["road"]["z"]) == 0.0


def test_design_pose_has_the_vehicle_cg_and_roll_centre(vehicle):
    pose = poses.sample_pose(poses.geometries(vehicle), (0.0, 0.0, 0.0, 0.0), (0.0, 0.0))
    assert pose["cg"] == pytest.approx(vehicle.sprung.cg)
    # the default vehicle has no roll-centre override: its roll centre is the kinematic one
    assert vehicle.sprung.roll_centre is None
    assert pose["roll_centre"] == pytest.approx(vehicle.roll_centre, abs=1e-12)
    heaved = poses.sample_pose(poses.geometries(vehicle), (0.02, 0.0, 0.0, 0.0), (0.0, 0.0))
    assert heaved["cg"][1] == pytest.approx(vehicle.sprung.cg[1] + 0.02)


def test_rolled_pose_keeps_arm_lengths_and_rotates_the_chassis(vehicle):
    geos = poses.geometries(vehicle)
    phi = math.radians(3.0)
    pose = poses.sample_pose(geos, (0.01, phi, 0.03, -0.02), (0.0, 0.0))
    for side in ("left", "right"):
        hp = vehicle.corner(side).hard_points
        p = pose[side]
        assert math.dist(p["M"], p["N"]) == pytest.approx(hp.upper_arm_length, rel=1e-10)
        assert math.dist(p["O"], p["P"]) == pytest.approx(hp.lower_arm_length, rel=1e-10)
    chassis = poses.drawing(pose)["chassis"]
    # the strut mounts B of both sides: the line between them turned by the roll angle
    (yl, yr), (zl, zr) = chassis["y"][2:4], chassis["z"][2:4]
    assert math.atan2(zl - zr, yr - yl) == pytest.approx(phi, rel=1e-12)


def test_exaggeration_multiplies_the_motion(vehicle):
    geos = poses.geometries(vehicle)
    q = (0.002, 0.004, 0.005, -0.003)
    big = poses.sample_pose(geos, q, (0.01, 0.0), exaggeration=5.0)
    scaled = poses.sample_pose(geos, tuple(5 * x for x in q), (0.05, 0.0))
    assert big["right"]["N"] == scaled["right"]["N"] and big["road"] == (0.05, 0.0)
    with pytest.raises(ValueError, match="exaggeration"):
        poses.sample_pose(geos, q, (0.0, 0.0), exaggeration=0.5)


def test_result_pose_matches_the_model_outputs(vehicle):
    """The drawn wheel of a sample sits where the model's output columns put it."""
    damper = cs.build_damper({"kind": "bilinear", "zeta_c": 0.1, "rho": 5.0}, vehicle, "x")
    result = cs.run_case(cs.Case(speed=5.0), damper, vehicle)
    k = int(np.argmax(np.abs(result["camber_R_deg"])))
    pose = poses.result_pose(result, k, poses.geometries(vehicle))
    c0 = vehicle.right.hard_points.wheel_centre
    assert pose["right"]["C"][0] - c0[0] == pytest.approx(result["y_uR"][k], abs=1e-12)
    assert pose["right"]["C"][1] - c0[1] == pytest.approx(result["z_uR"][k], abs=1e-12)
    assert abs(math.degrees(pose["right"]["phi"])) == pytest.approx(
        abs(result["camber_R_deg"][k]), rel=1e-9)
    assert pose["road"][1] == result["z_0R"][k]


# --- the page's logic on a session object (no browser) -------------------------------------------

@pytest.fixture(scope="module")
def explorer():
    from rollplane.explore.app import AppContext, Explorer

    context = AppContext(rollplane.load_vehicle(), rollplane.vehicle.default_vehicle_text())
    context.warm_up()
    page = Explorer(context)
    yield page
    page.close()


def test_typed_bad_value_is_refused_and_not_run(explorer):
    runs, speed = explorer.run_count, explorer.case.speed
    explorer.fields["speed"].text.value = "-3"
    assert explorer.run_count == runs and explorer.case.speed == speed
    assert explorer.message.visible and "speed [m/s]" in explorer.message.text
    assert "rp-invalid" in explorer.fields["speed"].text.css_classes
    explorer.fields["speed"].text.value = "4"
    assert explorer.run_count == runs + 1 and explorer.case.speed == 4.0
    assert not explorer.message.visible


def test_failed_run_keeps_the_last_good_figures(explorer):
    explorer.fields["speed"].text.value = "10"
    runs = explorer.run_count
    good = explorer.results["A"]
    table = explorer._peaks_table
    explorer.fields["amplitude"].text.value = "500"
    assert explorer.run_count == runs and explorer.results["A"] is good
    assert explorer.peaks.text.startswith(table) and "failed" in explorer.peaks.text
    assert "cannot assemble" in explorer.message.text
    explorer.fields["amplitude"].text.value = "50"
    assert explorer.run_count == runs + 1 and not explorer.message.visible


def test_damper_kind_switch_runs_the_new_damper(explorer):
    explorer.damper_kind["B"].value = "multistage"
    assert explorer.damper_values["B"]["kind"] == "multistage"
    assert explorer.dampers["B"].kind == "multistage"
    assert "compression_knee" in explorer.damper_fields["B"]


def test_other_inputs_run_and_sweep_their_variable(explorer):
    explorer.input.value = "lateral"
    assert explorer.case.input == "lateral" and explorer.results["A"].ok
    assert max(abs(explorer.results["A"]["a_y"])) == pytest.approx(explorer.case.a_max,
                                                                   rel=1e-3)
    assert not explorer.fields["amplitude"].panel.visible
    explorer.input.value = "road"
    result = explorer.results["A"]
    road = cs.road_input(explorer.case, explorer.vehicle)
    assert result.ok and result.time[-1] == pytest.approx(road.duration(explorer.case.speed),
                                                          abs=2e-3)
    explorer.command_card.collapsed = False
    assert "rollplane ride" in explorer.command.text
    explorer.input.value = "bump"


def test_a_vehicle_file_is_the_page_vehicle(tmp_path):
    from rollplane.explore.app import AppContext, Explorer

    text = rollplane.vehicle.default_vehicle_text().replace(
        'spring_rate = "38404 N/m"', 'spring_rate = "45000 N/m"')
    path = tmp_path / "stiff.toml"
    path.write_text(text)
    vehicle = rollplane.load_vehicle(path)
    page = Explorer(AppContext(vehicle, text))
    try:
        expected = rollplane.simulate(vehicle, input="bump", damper="bilinear", zeta_c=0.1,
                                      rho=5.0).peaks()["roll_deg"]
        assert page.results["A"].peaks()["roll_deg"] == expected
        assert expected != rollplane.simulate(input="bump", damper="bilinear", zeta_c=0.1,
                                              rho=5.0).peaks()["roll_deg"]
        exported = export.vehicle_toml(page.ctx.source_text, page.damper_values)
        assert 'spring_rate = "45000 N/m"' in exported
    finally:
        page.close()


def test_loading_screen_until_the_kernel_is_ready():
    from rollplane.explore.app import AppContext, create_app

    context = AppContext(rollplane.load_vehicle(), rollplane.vehicle.default_vehicle_text())
    page = create_app(context)   # not warmed up
    assert "Compiling the model kernel" in page.objects[0].object
    context.warm_error = "RuntimeError: no kernel"
    context.warm.set()
    assert "no kernel" in create_app(context).object


# --- server -------------------------------------------------------------------------------------

def test_server_listens_on_the_loopback_only():
    psutil = pytest.importorskip("psutil")
    from rollplane.explore.browser import ServerProcess

    server = ServerProcess()
    try:
        sockets = [c for c in psutil.Process(server.pid).net_connections(kind="inet")
                   if c.status == psutil.CONN_LISTEN]
        assert sockets, "no listening socket"
        assert {c.laddr.ip for c in sockets} == {"127.0.0.1"}
        assert server.url.startswith(f"http://127.0.0.1:{sockets[0].laddr.port}/")
    finally:
        server.stop()


def test_cli_refuses_a_bad_port(capsys):
    assert cli.main(["explore", "--port", "70000", "--no-browser"]) == 1
    assert "--port" in capsys.readouterr().err


def test_without_chromium_the_browser_tests_say_how_to_install_it(monkeypatch):
    from rollplane.explore import browser

    monkeypatch.delenv("ROLLPLANE_CHROMIUM", raising=False)
    monkeypatch.setattr(browser.shutil, "which", lambda name: None)
    monkeypatch.setattr(browser.os.path, "isfile", lambda path: False)
    assert browser.find_chromium() is None
    assert "apt-get install chromium" in browser.INSTALL_HINT


# --- the full vehicle (FULLCAR.md) ---------------------------------------------------------------

@pytest.fixture(scope="module")
def full():
    return rollplane.load_vehicle(model="full")


def test_full_vehicle_offers_its_wheels_and_braking(full, vehicle):
    from rollplane.models import fullcar

    assert tuple(cs.wheel_choices(full)) == fullcar.WHEELS
    assert tuple(cs.wheel_choices(vehicle)) == ("right", "left", "both")
    assert "braking" in cs.input_choices(full) and "braking" not in cs.input_choices(vehicle)
    assert cs.default_case(full).wheel == "FR"
    # a wheel or input of the other model is refused, naming it
    with pytest.raises(cs.FieldError, match="wheel must be one of FL, FR"):
        cs.check_case(cs.Case(wheel="both"), full)
    with pytest.raises(cs.FieldError, match="input must be one of"):
        cs.check_case(cs.Case(input="braking"), vehicle)
    # the measures are the full vehicle's columns
    columns = set(rollplane.simulate(full, duration=0.01).columns)
    assert set(cs.measures_of(full)) <= columns
    assert {"pitch_deg", "camber_FL_deg", "F_tRR", "nlt_front", "nlt_rear", "z_front",
            "llt"} <= set(cs.measures_of(full))
    # the first time histories follow the excited wheel and the rear wheel of its track
    assert cs.default_measures(full, cs.Case(wheel="FL")) == (
        "z_s_ddot", "pitch_deg", "roll_deg", "camber_FL_deg", "F_tFL", "F_tRL")


@pytest.mark.parametrize("text, fragment", [
    ("-13", "between -12 and 6, got -13"), ("6.5", "between -12 and 6"), ("x", "not a number")])
def test_a_x_bounds_refuse_bad_values(text, fragment):
    with pytest.raises(cs.FieldError) as info:
        cs.parse_field(cs.CASE_FIELDS["a_x"], text)
    assert "longitudinal acceleration A_x [m/s^2]" in str(info.value)
    assert fragment in str(info.value)
    assert cs.parse_field(cs.CASE_FIELDS["a_x"], "-8.5") == -8.5
    with pytest.raises(cs.FieldError, match="A_x"):
        cs.Case(input="braking").with_(a_x=-20.0)


def test_full_braking_case_equals_the_api_on_both_axles(full):
    values = {"kind": "bilinear", "zeta_c": 0.15, "rho": 3.0}
    # a rear axle with its own C_crit: the bilinear damper is built on each axle's own
    rear = dataclasses.replace(full.rear, critical_damping=15000.0)
    vehicle = dataclasses.replace(full, rear=rear)
    damped = cs.damped_vehicle(values, vehicle, "explore_A")
    assert damped.rear.dampers["explore_A"].parameters["C_c"] == pytest.approx(0.15 * 15000.0)
    assert damped.front.dampers["explore_A"].parameters["C_c"] == pytest.approx(0.15 * 12800.0)
    case = cs.Case(input="braking", a_x=-8.0, sigma=12.0, duration=2.0, wheel="FR")
    page = cs.run_case(case, None, damped)
    api = rollplane.simulate(vehicle, input="braking", a_x=-8.0, sigma=12.0, duration=2.0,
                             damper="bilinear", zeta_c=0.15, rho=3.0)
    assert page.ok and api.ok
    np.testing.assert_array_equal(page.series, api.series)
    peaks = cs.measure_peaks(page)
    assert set(peaks) == set(cs.FULL_MEASURES) and peaks["pitch_deg"] > 0.5   # nose down
    sweep = cs.sweep(case, None, vehicle)
    assert sweep.variable == "a_x" and sweep.values[0] == -0.5 and min(sweep.values) == -12.0
    assert all(c["a_x"] == a for c, a in zip(sweep.cases, sweep.values))


def test_full_vehicle_export_reproduces_the_page(tmp_path, full, monkeypatch):
    """The exported full-vehicle file and command lines, run through ``rollplane simulate``,
    give the page's peaks bit for bit (damper A: braking; B: a pothole under the rear left)."""
    source = rollplane.vehicle.default_full_vehicle_text()
    text = export.vehicle_file(full, source, DAMPERS)
    (tmp_path / export.VEHICLE_FILE).write_text(text)
    loaded = rollplane.load_vehicle(tmp_path / export.VEHICLE_FILE)
    assert loaded.model == "full"
    for axle in loaded.axles:   # both dampers on both axles, A selected
        assert axle.damper == "explore_A" and axle.dampers["explore_B"].kind == "multistage"
    monkeypatch.chdir(tmp_path)
    for label, case in (("A", cs.Case(input="braking", a_x=-7.25, duration=2.0, wheel="FR")),
                        ("B", cs.Case(input="pothole", wheel="RL", speed=8.0, amplitude=0.04,
                                      duration=1.5))):
        script = export.script(case, DAMPERS, source, full.name)
        command = [line for line in script.splitlines() if line.startswith("rollplane ")][
            "AB".index(label)]
        assert "--vehicle rollplane_explore_vehicle.toml" in command
        args = shlex.split(command)
        assert cli.main(args[1:]) == 0
        peaks = json.loads((tmp_path / args[args.index("--out") + 1] / "peaks.json").read_text())
        page = cs.run_case(case, None, cs.damped_vehicle(DAMPERS[label], full, "x")).peaks()
        for name in ("z_s_ddot", "pitch_deg", "roll_deg", "camber_FR_deg", "F_tRL", "llt"):
            assert peaks[name] == page[name], (label, name)


def test_rear_axle_pose_matches_the_rear_columns(full):
    damped = cs.damped_vehicle({"kind": "linear", "coefficient": 3000.0}, full, "x")
    result = cs.run_case(cs.Case(input="bump", wheel="FR", speed=5.0), None, damped)
    k = int(np.argmax(result["z_0RR"]))   # the rear right wheel on the bump, L/V later
    assert result.time[k] > full.wheelbase / 5.0
    geos = poses.geometries(full, "rear")
    pose = poses.result_pose(result, k, geos)
    c0 = full.rear.right.hard_points.wheel_centre
    assert pose["right"]["C"][0] - c0[0] == pytest.approx(result["y_uRR"][k], abs=1e-12)
    assert pose["right"]["C"][1] - c0[1] == pytest.approx(result["z_uRR"][k], abs=1e-12)
    assert abs(math.degrees(pose["right"]["phi"])) == pytest.approx(
        abs(result["camber_RR_deg"][k]), rel=1e-9)
    assert pose["road"] == (result["z_0RL"][k], result["z_0RR"][k]) and pose["road"][1] > 0.04
    # design pose: the CG where the vehicle file puts it
    design = poses.sample_pose(geos, (0.0, 0.0, 0.0, 0.0), (0.0, 0.0), z_cg=0.0)
    assert design["cg"] == pytest.approx(full.sprung.cg)


def test_full_vehicle_page_session(full):
    from rollplane.explore.app import AppContext, Explorer

    page = Explorer(AppContext(full, rollplane.vehicle.default_full_vehicle_text()))
    try:
        assert tuple(page.wheel.options.values()) == tuple(cs.wheel_choices(full))
        assert page.axle_view.visible and "pitch" in page.readout.text
        assert "FR" in page.measures.value[3]
        page.wheel.value = "RL"   # the default time histories follow the wheel
        assert page.measures.value == list(cs.default_measures(full, page.case))
        page.input.value = "braking"
        assert page.fields["a_x"].panel.visible and not page.fields["amplitude"].panel.visible
        page.fields["a_x"].text.value = "-15"   # refused, not run
        assert "A_x" in page.message.text and page.case.a_x == -6.0
        page.fields["a_x"].text.value = "-9"
        api = rollplane.simulate(full, input="braking", a_x=-9.0, sigma=10.0, duration=3.0,
                                 damper="bilinear", zeta_c=0.1, rho=5.0)
        assert page.results["A"].peaks()["pitch_deg"] == api.peaks()["pitch_deg"]
        assert "data-peak='pitch_deg'" in page.peaks.text
        page.axle_view.value = "rear"
        assert "rear axle" in page.pose_label.text
        page.command_card.collapsed = False
        assert "--input braking" in page.command.text and "--a-x -9 " in page.command.text
        assert 'model = "full"' in page._vehicle_file().read()
    finally:
        page.close()


# --- the steering tests of the full vehicle (HANDLING.md; issue 18 item 6) -----------------------

def _page_cells(text, attribute, key, damper):
    """The data-value of the page's cell ``[attribute=key][data-damper=damper]``."""
    import re

    match = re.search(rf"data-{attribute}='{key}' data-damper='{damper}' data-value='([^']*)'",
                      text)
    assert match, (attribute, key, damper)
    return float(match.group(1)) if match.group(1) else None


@pytest.mark.parametrize("name, text, fragment", [
    ("steer", "400", "between -360 and 360, got 400"),
    ("steer", "x", "is not a number"),
    ("steer_rate", "5", "steering-wheel rate (step) [deg/s]: must be between 10 and 2000"),
    ("test_speed", "0", "test speed (steering tests) [km/h]: must be between 10 and 160"),
    ("test_speed", "inf", "finite"),
])
def test_steering_fields_refuse_bad_values(name, text, fragment):
    with pytest.raises(cs.FieldError) as info:
        cs.parse_field(cs.CASE_FIELDS[name], text)
    assert fragment in str(info.value)
    assert cs.parse_field(cs.CASE_FIELDS["test_speed"], "80") == pytest.approx(80.0 / 3.6)


def test_steering_inputs_are_the_full_vehicles_and_refuse_a_zero_steer(full, vehicle):
    assert {"step-steer", "sine-dwell"} <= set(cs.input_choices(full))
    assert "step-steer" not in cs.input_choices(vehicle)
    with pytest.raises(cs.FieldError, match="input must be one of"):
        cs.check_case(cs.Case(input="sine-dwell"), vehicle)
    with pytest.raises(cs.FieldError, match=r"steering-wheel angle .*must not be 0"):
        cs.check_case(cs.Case(input="step-steer", wheel="FR", steer=0.0), full)
    with pytest.raises(cs.FieldError, match="steering-wheel rate"):
        cs.Case(input="step-steer", wheel="FR").with_(steer_rate=1e4)
    # the measures of a steering case are the handling model's columns
    result = rollplane.simulate(full, input="step-steer", steer=10.0, speed=15.0, duration=0.02)
    assert result.metadata["model"] == "handling"
    steering = cs.Case(input="step-steer", wheel="FR")
    assert set(cs.measures_of(full, steering)) <= set(result.columns)
    assert set(cs.measures_of(full)) < set(cs.measures_of(full, steering))
    assert set(cs.measure_peaks(result)) == set(cs.HANDLING_MEASURES)


@pytest.fixture(scope="module")
def full_page(full):
    from rollplane.explore.app import AppContext, Explorer

    context = AppContext(full, rollplane.vehicle.default_full_vehicle_text())
    context.warm_up()
    assert context.warm_error is None, context.warm_error
    page = Explorer(context)
    yield page
    page.close()


def _page_api_run(page, full, input_name):
    """``rollplane.simulate`` of the case read from the page's fields (damper A bilinear)."""
    def value(key):
        return float(page.fields[key].text.value)

    kind = page.damper_kind["A"].value
    assert kind == "bilinear"
    steer = dict(steer=value("steer"))
    if input_name == "step-steer":
        steer["steer_rate"] = value("steer_rate")
    return rollplane.simulate(
        full, input=input_name, **steer, speed=value("test_speed") / 3.6,
        duration=value("duration"), preset=page.preset.value, damper="bilinear",
        zeta_c=float(page.damper_fields["A"]["zeta_c"].text.value),
        rho=float(page.damper_fields["A"]["rho"].text.value))


def test_step_steer_page_shows_the_apis_peaks_and_iso7401_metrics(full_page, full):
    from rollplane.measures import handling as hm

    page = full_page
    page.input.value = "step-steer"
    assert page.top_box.visible and not page.fields["speed"].panel.visible
    assert page.fields["steer_rate"].panel.visible and page.case.duration >= 5.0
    assert page.measures.value[:3] == ["r_deg_s", "a_y", "roll_deg"]
    runs = page.run_count
    page.fields["steer"].text.value = "30"
    page.fields["steer_rate"].text.value = "600"
    page.fields["test_speed"].text.value = "90"
    assert page.run_count == runs + 3 and not page.message.visible
    api = _page_api_run(page, full, "step-steer")
    assert api.ok and api.metadata["steer_rate_deg_s"] == 600.0
    peaks = api.peaks()
    text = page.peaks.text
    for key, column in (("peak_yaw_rate", "r_deg_s"), ("peak_a_y", "a_y"),
                        ("peak_roll", "roll_deg")):
        assert _page_cells(text, "metric", key, "A") == peaks[column]
        assert _page_cells(text, "peak", column, "A") == peaks[column]
    assert peaks["r_deg_s"] > 5.0 and peaks["roll_deg"] < -1.0   # a right turn, left side down
    # ISO 7401 clause 10 by the measures module on the API's run (steady: the last second)
    reference = hm.step_response(api.time, api["delta_sw_deg"], api["r_deg_s"],
                                 steady_window=1.0)
    assert _page_cells(text, "metric", "yaw_rate_response_time_s", "A") == pytest.approx(
        reference["response_time_s"], rel=1e-12)
    assert _page_cells(text, "metric", "yaw_rate_overshoot_pct", "A") == pytest.approx(
        reference["overshoot_pct"], rel=1e-12)
    # the top view: the CG path is the API's X, Y; the outline at the player's time is a
    # wheelbase-long, vehicle-wide rectangle around the CG, turned by the yaw angle
    top = page.top_view
    assert top.path_src["A"].data["x"][-1] == api["X"][-1]
    assert top.path_src["A"].data["y"][-1] == api["Y"][-1]
    page.player.value = page.player.end
    i = min(page.player.value * page._stride(), len(api.time) - 1)
    xs, ys = (np.array(top.body_src["A"].data[c]) for c in ("x", "y"))
    sides = np.hypot(np.diff(np.r_[xs, xs[0]]), np.diff(np.r_[ys, ys[0]]))
    assert sides == pytest.approx([full.width, full.wheelbase, full.width, full.wheelbase])
    assert (xs.mean(), ys.mean()) != pytest.approx((0.0, 0.0))
    psi = math.radians(api["psi_deg"][i])
    centre = np.array([api["X"][i], api["Y"][i]]) + 0.5 * (full.front.x + full.rear.x) * \
        np.array([math.cos(psi), math.sin(psi)])
    assert (xs.mean(), ys.mean()) == pytest.approx(tuple(centre), abs=1e-9)
    front = np.array(top.nose_src["A"].data["x"]), np.array(top.nose_src["A"].data["y"])
    assert math.atan2(front[1][1] - front[1][0], front[0][1] - front[0][0]) == pytest.approx(psi)
    assert f"A {api['psi_deg'][i]:+.1f}" in top.label.text
    assert "data-yaw='A'" in page.readout.text


def test_sine_with_dwell_page_shows_fmvss126_metrics_and_a_spin_out(full_page, full):
    from rollplane.measures import handling as hm

    page = full_page
    page.input.value = "sine-dwell"
    assert not page.fields["steer_rate"].panel.visible
    page.fields["test_speed"].text.value = "80"
    page.fields["steer"].text.value = "60"
    assert not page.message.visible
    api = _page_api_run(page, full, "sine-dwell")
    assert api.ok
    text = page.peaks.text
    assert _page_cells(text, "metric", "peak_yaw_rate", "A") == api.peaks()["r_deg_s"]
    # FMVSS 126 S7.11 processing by the measures module; the zeroing period ends where the
    # steer begins (0.5 s, HANDLING.md 3)
    reference = hm.sine_with_dwell_metrics(api.time, api["delta_sw_deg"], api["r_deg_s"],
                                           api["a_y"], zero_period_end=0.5)
    for key in ("yaw_ratio_1_00", "yaw_ratio_1_75", "lateral_displacement_m"):
        assert _page_cells(text, "metric", key, "A") == pytest.approx(reference[key],
                                                                      rel=1e-9, abs=1e-12)
    assert reference["lateral_displacement_m"] > 1.0
    # a run that spins out is a result: shown to its end with its status, not refused
    runs = page.run_count
    page.fields["steer"].text.value = "120"
    assert page.run_count == runs + 1
    result = page.results["A"]
    assert result.status == "spun out" and result.time[-1] < 5.0
    assert "spun out" in page.message.text
    assert _page_cells(page.peaks.text, "metric", "peak_yaw_rate", "A") == result.peaks()[
        "r_deg_s"]
    page.fields["steer"].text.value = "60"
    assert not page.message.visible


def test_steering_export_reproduces_the_page(full_page, full, tmp_path, monkeypatch):
    """The exported command line of a step steer, run through ``rollplane simulate``, gives the
    page's peaks bit for bit."""
    page = full_page
    page.input.value = "step-steer"
    page.fields["steer"].text.value = "-35"     # to the left
    source = rollplane.vehicle.default_full_vehicle_text()
    (tmp_path / export.VEHICLE_FILE).write_text(page._vehicle_file().read())
    monkeypatch.chdir(tmp_path)
    command = [line for line in page._script_file().read().splitlines()
               if line.startswith("rollplane ")][0]
    assert "--input step-steer" in command and "--steer -35 " in command
    args = shlex.split(command)
    assert cli.main(args[1:]) == 0
    peaks = json.loads((tmp_path / args[args.index("--out") + 1] / "peaks.json").read_text())
    assert peaks["r_deg_s"] == page.results["A"].peaks()["r_deg_s"] < 0.0
    assert source   # the page's source text is the built-in full vehicle's


def test_back_from_a_steering_test_to_a_bump(full_page, full):
    page = full_page
    page.input.value = "step-steer"
    page.input.value = "bump"
    assert not page.top_box.visible and page.fields["speed"].panel.visible
    assert page.measures.value == list(cs.default_measures(full, page.case))
    assert page.results["A"].metadata["model"] == "full"
    assert "data-metric" not in page.peaks.text and "data-yaw" not in page.readout.text


def test_steering_peak_curve_over_the_test_speed_matches_single_runs(full):
    """The peak curve of a step steer runs 40-120 km/h; its points are |peak| of
    ``rollplane.simulate`` at those speeds (a spin-out is a gap)."""
    case = cs.Case(input="step-steer", wheel="FR", steer=30.0, duration=5.0)
    damped = cs.damped_vehicle({"kind": "bilinear", "zeta_c": 0.1, "rho": 5.0}, full, "x")
    sweep = cs.sweep(case, None, full)
    assert sweep.variable == "test_speed"
    assert [round(v * 3.6, 9) for v in sweep.values] == list(range(40, 121, 10))
    picked = [0, 4, 8]
    frame = cs.run_sweep_chunk([sweep.cases[i] for i in picked], damped)
    curve = cs.sweep_peaks(frame, "r_deg_s")
    for i, value in zip(picked, curve):
        single = rollplane.simulate(full, input="step-steer", steer=30.0, steer_rate=400.0,
                                    speed=sweep.values[i], duration=5.0, damper="bilinear",
                                    zeta_c=0.1, rho=5.0)
        if single.ok:
            assert value == abs(single.peaks()["r_deg_s"])
        else:
            assert value is None and frame["status"][picked.index(i)] == single.status


def test_a_full_vehicle_without_handling_data_opens_without_the_steering_tests(tmp_path):
    """A full-vehicle file without its tire-force tables runs every ride input; the page offers
    no steering test (the handling model would refuse it) and starts."""
    from rollplane.explore.app import AppContext, Explorer

    text = rollplane.vehicle.default_full_vehicle_text()
    kept, skip = [], False
    for line in text.splitlines():
        if line.startswith("["):
            skip = line.startswith(("[axles.front.tire_forces]", "[axles.rear.tire_forces]",
                                    "[steering]"))
        if not skip:
            kept.append(line)
    path = tmp_path / "no_handling.toml"
    path.write_text("\n".join(kept) + "\n")
    vehicle = rollplane.load_vehicle(path)
    assert vehicle.model == "full"
    with pytest.raises(ValueError, match="tire_forces"):
        rollplane.simulate(vehicle, input="step-steer", steer=10.0, speed=20.0, duration=0.05)
    assert not cs.can_steer(vehicle) and cs.can_steer(rollplane.load_vehicle(model="full"))
    assert "step-steer" not in cs.input_choices(vehicle) and "braking" in cs.input_choices(vehicle)
    with pytest.raises(cs.FieldError, match="input must be one of"):
        cs.check_case(cs.Case(input="step-steer", wheel="FR"), vehicle)
    context = AppContext(vehicle, path.read_text())
    context.warm_up()
    assert context.warm_error is None
    page = Explorer(context)
    try:
        assert "step-steer" not in page.input.options.values() and page.results["A"].ok
    finally:
        page.close()


def test_the_animation_runs_to_the_end_of_the_longer_run(full_page):
    """A sine with dwell that spins out with both dampers at different times: the player steps
    through the longer run; the shorter one holds its last sample (top view and rear view)."""
    page = full_page
    page.input.value = "sine-dwell"
    page.fields["test_speed"].text.value = "80"
    # 130 deg: past where the default car spins (120 deg since issue 18's handling data; 100
    # before)
    page.fields["steer"].text.value = "130"
    a, b = page.results["A"], page.results["B"]
    assert a.status in cs.ENDED_STATUSES and b.status in cs.ENDED_STATUSES
    longer, shorter = (a, b) if len(a.time) > len(b.time) else (b, a)
    assert len(longer.time) != len(shorter.time)
    page.player.value = page.player.end
    index = page.player.value * page._stride()
    assert index <= len(longer.time) - 1 < index + page._stride()
    assert f"t = {longer.time[index]:.3f} s" in page.top_view.label.text
    label = "A" if shorter is a else "B"
    body = page.top_view.cg_src[label].data
    assert (body["x"][0], body["y"][0]) == (shorter["X"][-1], shorter["Y"][-1])
    page.fields["steer"].text.value = "60"
