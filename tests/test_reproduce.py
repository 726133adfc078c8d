"""Tests of ``rollplane reproduce`` (studies.reproduce, plots.reproduce, report, cli.reproduce).

A reduced study (speeds 3:15:6, the STUDIES.md durations) is run end to end once through the
command line and once through the Python API; its numbers are checked against direct
:func:`rollplane.simulate` runs of the same cases, its files for completeness, and the output
folder for atomic replacement (those tests draw the figures but skip rendering them to files).
"""
from __future__ import annotations

import base64
import hashlib
import importlib
import json
import math
import re
import struct
import zlib

import numpy as np
import pandas as pd
import pytest
from figcheck import assert_figure

import rollplane
from rollplane import report
from rollplane.cli import main
from rollplane.writers.reproduce import reproduce, write_reproduction

study = importlib.import_module("rollplane.writers.reproduce")   # the module, not the function
figures = importlib.import_module("rollplane.plots.reproduce")

SPEEDS = (3.0, 9.0, 15.0)          # the reduced sweep 3:15:6 [m/s]
DAMPERS = ("linear", "bilinear_0.2_2", "bilinear_0.1_5")
INPUTS = ("bump", "pothole")
MEASURES = ("z_s_ddot", "roll_deg", "camber_L_deg", "camber_R_deg", "nlt")
LATERAL = ("peak_roll_deg", "steady_roll_deg", "peak_roll_rate_deg_s", "peak_camber_L_deg",
           "peak_camber_R_deg")
FIGURE_NAMES = tuple(f"fig{k}" for k in range(3, 10))
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def repro():
    return reproduce(speeds=SPEEDS)


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """The reduced study run end to end by the command line."""
    out = tmp_path_factory.mktemp("reproduce") / "paper"
    assert main(["reproduce", "--speeds", "3:15:6", "--out", str(out), "--quiet"]) == 0
    return out


def _tiny_png():
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (PNG + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\x00\x00")) + chunk(b"IEND", b""))


@pytest.fixture
def quick_files(monkeypatch):
    """Build every figure (so that a failing plot step still fails) but write a 1-pixel PNG."""
    def write_figure(reproduction, name, folder, figures_module, save_figure):
        figures_module.plt.close(study._figure(reproduction, name, figures_module))
        (folder / f"{name}.png").write_bytes(_tiny_png())
        reproduction.tables[name].to_csv(folder / f"{name}.csv", index=False)

    monkeypatch.setattr(study, "_write_figure", write_figure)


@pytest.fixture(scope="module")
def summary(written):
    return json.loads((written / "summary.json").read_text())


def _numbers(value):
    """Every number in a nested JSON value."""
    if isinstance(value, dict):
        for v in value.values():
            yield from _numbers(v)
    elif isinstance(value, list):
        for v in value:
            yield from _numbers(v)
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        yield value


def _direct(preset, input, damper, speed):
    duration = 4.0 if input == "lateral" else 3.0   # STUDIES.md
    result = rollplane.simulate(preset=preset, input=input, damper=damper, speed=speed,
                                duration=duration)
    assert result.ok, result.message
    return result


def _snapshot(folder):
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in folder.iterdir()}


# --- files and keys --------------------------------------------------------------------------

def test_every_file_is_written_and_readable(written):
    for name in FIGURE_NAMES:
        assert (written / f"{name}.png").read_bytes().startswith(PNG)
        assert "<svg" in (written / f"{name}.svg").read_text()[:2000]
        assert_figure(written / f"{name}.png", n_axes=1)
        table = pd.read_csv(written / f"{name}.csv")
        assert len(table) > 0
        numeric = table.select_dtypes("number")
        assert numeric.shape[1] >= 2 and np.all(np.isfinite(numeric.to_numpy()))
    for name in ("summary.json", "summary.md", "report.html"):
        assert (written / name).stat().st_size > 0
    assert not (written / "presets_sweep.png").exists()   # only with preset="both"


def test_report_is_self_contained(written, summary):
    text = (written / "report.html").read_text()
    images = re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', text)
    assert len(images) == len(FIGURE_NAMES)
    assert all(base64.b64decode(data).startswith(PNG) for data in images)
    assert not re.search(r'src="(?!data:)', text)          # no external image or script
    for label in ("linear (equivalent)", "bilinear 0.2/2", "bilinear 0.1/5"):
        assert label in text
    for heading in ("Dampers compared", "Headline numbers", "Vehicle data", "Fig. 7"):
        assert heading in text
    # the vehicle data of model.derived_data is shown
    derived = rollplane.models.halfcar.derived_data(rollplane.load_vehicle())
    assert "spring_preload" in text and f"{derived['spring_preload_N']:.2f}" in text


def test_summary_keys_and_finite_numbers(summary):
    assert summary["speeds"] == list(SPEEDS)
    for inp in INPUTS:
        for d in DAMPERS:
            assert set(summary["peaks_3ms"][inp][d]) == set(MEASURES)
            speed = summary["liftoff_speed"][inp][d]
            assert speed is None or speed in SPEEDS
            assert math.isfinite(summary["jacking_mm"][inp][d])
            for m in MEASURES + ("jacking_mm",):
                assert len(summary["sweep"][inp][d][m]) == len(SPEEDS)
    for d in DAMPERS:
        assert set(summary["lateral"][d]) == set(LATERAL)
    assert "presets" not in summary
    numbers = list(_numbers(summary))
    assert len(numbers) > 200 and all(math.isfinite(x) for x in numbers)


def test_python_result_matches_files(repro, summary):
    # the command line and the Python API compute the same study
    assert json.loads(json.dumps(repro.summary)) == summary
    assert set(repro.tables) == set(FIGURE_NAMES)
    fig5 = repro.tables["fig5"]
    row = fig5[(fig5["input"] == "pothole") & (fig5["damper"] == "bilinear_0.1_5")]
    assert list(row["peak_roll_deg"]) == summary["sweep"]["pothole"]["bilinear_0.1_5"]["roll_deg"]


# --- consistency with direct simulate runs ---------------------------------------------------

@pytest.mark.parametrize("inp", INPUTS)
def test_sweep_peaks_equal_direct_runs(summary, inp):
    k = SPEEDS.index(9.0)
    for d in DAMPERS:
        result = _direct("paper", inp, d, 9.0)
        peaks = result.peaks()
        for m in MEASURES:
            assert summary["sweep"][inp][d][m][k] == pytest.approx(peaks[m], rel=1e-12, abs=1e-15)
        assert summary["sweep"][inp][d]["jacking_mm"][k] == pytest.approx(
            1e3 * result.tail_mean("z_s", 0.5), rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("inp", INPUTS)
def test_peaks_3ms_equal_direct_runs(summary, inp):
    for d in DAMPERS:
        result = _direct("paper", inp, d, 3.0)
        peaks = result.peaks()
        for m in MEASURES:
            assert summary["peaks_3ms"][inp][d][m] == pytest.approx(peaks[m], rel=1e-12,
                                                                    abs=1e-15)
            # the time-history run and the sweep run at 3 m/s are the same case
            assert summary["sweep"][inp][d][m][0] == pytest.approx(peaks[m], rel=1e-12,
                                                                   abs=1e-15)
        assert summary["jacking_mm"][inp][d] == pytest.approx(1e3 * result.tail_mean("z_s"),
                                                              rel=1e-12, abs=1e-15)


def test_lateral_numbers_equal_direct_runs(summary):
    for d in DAMPERS:
        result = _direct("paper", "lateral", d, 3.0)
        peaks = result.peaks()
        lateral = summary["lateral"][d]
        assert lateral["peak_roll_deg"] == pytest.approx(peaks["roll_deg"], rel=1e-12)
        assert lateral["peak_roll_rate_deg_s"] == pytest.approx(peaks["roll_rate_deg_s"],
                                                                rel=1e-12)
        assert lateral["peak_camber_L_deg"] == pytest.approx(peaks["camber_L_deg"], rel=1e-12)
        assert lateral["peak_camber_R_deg"] == pytest.approx(peaks["camber_R_deg"], rel=1e-12)
        # steady roll: mean over the last 0.5 s, computed here from the samples themselves
        t, roll = result.time, result["roll_deg"]
        assert lateral["steady_roll_deg"] == pytest.approx(np.mean(roll[t >= 3.5 - 1e-12]),
                                                           rel=1e-12)


def test_time_history_csv_equals_direct_run(written):
    table = pd.read_csv(written / "fig3.csv")
    rows = table[(table["input"] == "bump") & (table["damper"] == "bilinear_0.1_5")]
    result = _direct("paper", "bump", "bilinear_0.1_5", 3.0)
    np.testing.assert_allclose(rows["t"], result.time, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rows["roll_deg"], result["roll_deg"], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(rows["z_s_ddot"], result["z_s_ddot"], rtol=1e-9, atol=1e-12)
    assert rows["t"].iloc[-1] == pytest.approx(3.0)      # road runs last 3 s
    lateral = pd.read_csv(written / "fig8.csv")
    assert lateral["t"].max() == pytest.approx(4.0)      # lateral runs last 4 s


def test_liftoff_speed_definition():
    # MODEL.md 8: the LOWEST speed at which NLT reaches 1, whatever happens above it
    assert study.liftoff_speed([3.0, 4.0, 5.0, 6.0], [0.4, 0.9, 1.0, 1.0]) == 5.0
    assert study.liftoff_speed([3.0, 4.0, 5.0], [0.4, 1.0, 0.97]) == 4.0
    assert study.liftoff_speed([3.0, 4.0], [0.4, 0.999]) is None


def test_liftoff_in_summary_follows_its_sweep(summary):
    for inp in INPUTS:
        for d in DAMPERS:
            nlt = summary["sweep"][inp][d]["nlt"]
            lifted = [v for v, x in zip(SPEEDS, nlt) if x == 1.0]
            assert summary["liftoff_speed"][inp][d] == (min(lifted) if lifted else None)


# --- physical invariants ---------------------------------------------------------------------

def test_steady_roll_does_not_depend_on_the_damper(summary):
    # at steady state the strut rates, hence the damper forces, vanish
    steady = [summary["lateral"][d]["steady_roll_deg"] for d in DAMPERS]
    assert min(steady) > 0.0          # a_y > 0 pushes the body right: right side down (MODEL.md 2)
    assert max(steady) - min(steady) < 1e-3 * max(steady)


def test_bump_and_pothole_roll_the_body_opposite_ways(summary):
    # a bump lifts the right side (roll < 0), a pothole drops it (roll > 0), MODEL.md 2
    for d in DAMPERS:
        assert summary["peaks_3ms"]["bump"][d]["roll_deg"] < 0.0
        assert summary["peaks_3ms"]["pothole"][d]["roll_deg"] > 0.0


# --- both presets ----------------------------------------------------------------------------

def test_both_presets(tmp_path):
    both = reproduce(preset="both", speeds=(3.0, 9.0))
    s = both.summary
    assert set(s["presets"]) == {"paper", "exact"}
    for key in ("speeds", "peaks_3ms", "liftoff_speed", "lateral", "jacking_mm", "sweep"):
        assert s[key] == s["presets"]["paper"][key]
    exact = _direct("exact", "pothole", "bilinear_0.2_2", 3.0).peaks()
    for m in MEASURES:
        assert s["presets"]["exact"]["peaks_3ms"]["pothole"]["bilinear_0.2_2"][m] == \
            pytest.approx(exact[m], rel=1e-12, abs=1e-15)
    assert set(both.tables["presets_sweep"]["preset"]) == {"paper", "exact"}
    comparison = study.presets_comparison_table(both)
    assert {"paper", "exact", "difference [%]"} <= set(comparison.columns)
    # the comparison figures render (writing them all is covered by the CLI run of the docs)
    for name in ("presets_sweep", "presets_lateral"):
        fig = study.build_figure(both, name)
        assert len(fig.axes) >= 4
        figures.plt.close(fig)


# --- atomic replacement ----------------------------------------------------------------------

def test_rerun_replaces_the_folder(repro, quick_files, tmp_path):
    out = tmp_path / "results"
    write_reproduction(repro, out)
    (out / "stale.txt").write_text("from an earlier run")
    small = reproduce(speeds=(3.0,), dampers=("linear",))
    write_reproduction(small, out)
    assert not (out / "stale.txt").exists()
    assert list(json.loads((out / "summary.json").read_text())["lateral"]) == ["linear"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results"]


@pytest.mark.parametrize("failure", [RuntimeError("a plot failed"), KeyboardInterrupt()])
def test_interrupted_rerun_keeps_the_old_results(repro, quick_files, tmp_path, monkeypatch,
                                                failure):
    out = tmp_path / "results"
    write_reproduction(repro, out)
    before = _snapshot(out)

    def fail(*args, **kwargs):
        raise failure

    # fig3-fig6 are already written into the temporary folder when fig7 fails
    monkeypatch.setattr(figures, "figure_7", fail)
    with pytest.raises(type(failure)):
        write_reproduction(repro, out)
    assert _snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results"]   # no partial folder


def test_interrupted_first_run_leaves_nothing(repro, quick_files, tmp_path, monkeypatch):
    def fail(*args, **kwargs):
        raise RuntimeError("the report failed")

    monkeypatch.setattr(report, "write_html", fail)
    with pytest.raises(RuntimeError):
        write_reproduction(repro, tmp_path / "results")
    assert list(tmp_path.iterdir()) == []


def test_replacement_without_atomic_exchange(repro, quick_files, tmp_path, monkeypatch):
    # systems without renameat2(RENAME_EXCHANGE) use two renames
    monkeypatch.setattr(study, "_exchange", lambda a, b: False)
    out = tmp_path / "results"
    write_reproduction(repro, out)
    (out / "stale.txt").write_text("old")
    write_reproduction(repro, out)
    assert not (out / "stale.txt").exists() and (out / "report.html").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results"]


def test_refuses_a_folder_it_did_not_write(repro, tmp_path):
    out = tmp_path / "my_files"
    out.mkdir()
    (out / "notes.txt").write_text("keep me")
    with pytest.raises(ValueError, match="out"):
        write_reproduction(repro, out)
    assert (out / "notes.txt").read_text() == "keep me"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["my_files"]


# --- bad input -------------------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, name", [
    ({"preset": "linearized"}, "preset"),
    ({"speeds": []}, "speeds"),
    ({"speeds": [3.0, -1.0]}, "speeds"),
    ({"speeds": [3.0, 3.0]}, "speeds"),
    ({"dampers": ["nope"]}, "dampers"),
    ({"dampers": []}, "dampers"),
    ({"road_duration": 0.2}, "road_duration"),
])
def test_bad_options_name_the_parameter(kwargs, name):
    with pytest.raises(ValueError, match=name):
        reproduce(**kwargs)


# --- command line ----------------------------------------------------------------------------

def test_cli_prints_the_headline_numbers(tmp_path, capsys, repro, quick_files):
    out = tmp_path / "cli"
    assert main(["reproduce", "--speeds", "3:15:6", "--dampers", "linear,bilinear_0.1_5",
                 "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "lift-off speed" in printed and "bilinear 0.1/5" in printed
    assert "bilinear 0.2/2" not in printed
    summary = json.loads((out / "summary.json").read_text())
    assert list(summary["lateral"]) == ["linear", "bilinear_0.1_5"]
    assert summary["lateral"]["linear"] == repro.summary["lateral"]["linear"]


@pytest.mark.parametrize("argv, text", [
    (["--speeds", "15:3:1"], "--speeds"),
    (["--speeds", "3:x"], "--speeds"),
    (["--dampers", "nope"], "dampers"),
])
def test_cli_errors_are_one_line(tmp_path, capsys, argv, text):
    assert main(["reproduce", *argv, "--out", str(tmp_path / "x")]) == 1
    err = capsys.readouterr().err
    assert text in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()


# --- report helpers (general) ----------------------------------------------------------------

def test_report_helpers_escape_and_format():
    frame = pd.DataFrame({"name": ["a<b"], "value [m]": [0.000123456], "none": [None]})
    page = report.Report("T & t", (report.Section("S", (report.Text("x < y\n\nsecond"),
                                                        report.Table(frame))),))
    text = report.render_html(page)
    assert "T &amp; t" in text and "a&lt;b" in text and "x &lt; y" in text
    assert text.count("<p>") == 2 and "0.0001235" in text and "\u2014" in text
    assert report.split_unit("critical_damping_N_s_m") == ("critical_damping", "N s/m")
    assert report.split_unit("motion_ratio") == ("motion_ratio", "-")
    md = report.markdown_table(frame)
    assert md.splitlines()[1] == "|---|---:|---:|"
    with pytest.raises(ValueError):
        report.Figure(b"not a png")
