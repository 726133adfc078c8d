"""The handling study's folder (handling.json, figures with CSV, summary.md, report.html) and the
``rollplane handling`` command, run through the bicycle-model stand-in (tests/handling_standin.py);
bad options end with one line, exit 1 and nothing written."""
import json

import pytest

from rollplane import solve
from rollplane.cli import main
from rollplane.writers.handling import MARKER_FILE
from rollplane.studies.handling_tables import FIGURES

from handling_standin import standin_simulate

KEYS = ("ramp_steer", "step_steer", "frequency_response", "sine_with_dwell", "fishhook",
        "lane_change", "rollover")


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """One ``rollplane handling`` run of the CLI through the stand-in model."""
    out = tmp_path_factory.mktemp("handling") / "out"
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(solve, "simulate", standin_simulate)
        assert main(["handling", "--out", str(out), "--quiet"]) == 0
    return out


def test_cli_writes_every_file(written):
    out = written
    for name in FIGURES:
        for suffix in (".png", ".svg", ".csv"):
            assert (out / f"{name}{suffix}").stat().st_size > 0, name + suffix
    data = json.loads((out / "handling.json").read_text())
    for key in KEYS:
        assert key in data
    assert isinstance(data["ramp_steer"]["understeer_gradient_deg_per_g"]["linear"], float)
    assert isinstance(data["rollover"]["ssf"], float)
    assert data["units"]["yaw_rate_response_time_s"] == "s"
    html = (out / "report.html").read_text()
    assert "data:image/png;base64," in html and 'src="http' not in html
    summary = (out / "summary.md").read_text()
    assert "understeer_gradient_deg_per_g" in summary
    assert (out / MARKER_FILE).is_file()


@pytest.fixture
def standin(monkeypatch):
    monkeypatch.setattr(solve, "simulate", standin_simulate)


@pytest.mark.parametrize("argv, word", [
    (["--dampers", "nope"], "nope"),
    (["--dampers", "bilinear:x:1"], "--dampers"),
    (["--dampers", "linear,linear"], "twice"),
    (["--model", "half"], "--model"),
    (["--tests", "skidpad"], "--tests"),
])
def test_cli_bad_options(standin, tmp_path, capsys, argv, word):
    out = tmp_path / "bad"
    assert main(["handling", *argv, "--out", str(out), "--quiet"]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and word in err
    assert not out.exists()
    assert not any(p.name.startswith(".bad") for p in tmp_path.iterdir())


def test_cli_refuses_a_foreign_folder(standin, tmp_path, capsys):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("keep")
    assert main(["handling", "--out", str(out), "--quiet"]) == 1
    assert "out" in capsys.readouterr().err
    assert (out / "notes.txt").read_text() == "keep"


def test_cli_a_selection_of_tests(standin, tmp_path):
    out = tmp_path / "some"
    assert main(["handling", "--tests", "step_steer", "--out", str(out), "--quiet"]) == 0
    data = json.loads((out / "handling.json").read_text())
    assert data["fishhook"] == {} and "yaw_rate_overshoot_pct" in data["step_steer"]
    assert (out / "step_steer.csv").is_file() and not (out / "fishhook.csv").exists()
