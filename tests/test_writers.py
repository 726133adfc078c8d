"""Tests of the study results as data and of their writers (rollplane.writers).

A study returns data (a result object with ``to_pandas()``, units in ``attrs['units']``); a writer
turns it into the command's folder, the same files whoever calls it (the command line, the
writer function, the result's ``write`` method).
"""
from __future__ import annotations

import json

import numpy as np
import pytest

from rollplane import writers
from rollplane.cli import main
from rollplane.results import write_result
from rollplane.studies import damper_curves as dc
from rollplane.studies import kinematic_curves as kc
from rollplane.synthesis import synthesize
from rollplane.synthesis.cases import CaseSet, lateral_case, pulse_case

DAMPER_FILES = ("damper.csv", "damper_summary.json", "damper.png", "damper.svg")


def test_damper_data_are_the_bilinear_law_with_units(vehicle):
    result = dc.damper_characteristics(vehicle, dc.select_dampers(vehicle), v_max=0.8,
                                       n_points=81)
    frame = result.to_pandas()
    assert frame.attrs["units"]["velocity_m_s"] == "m/s"
    assert {frame.attrs["units"][d.label] for d in vehicle.dampers.values()} == {"N"}
    v = frame["velocity_m_s"].to_numpy()
    c_crit = vehicle.critical_damping
    # MODEL.md 3.3, Eq. 18: C_c = zeta_c C_crit in compression (v > 0), C_r = rho C_c in rebound
    c_c, c_r = 0.2 * c_crit, 2.0 * 0.2 * c_crit
    np.testing.assert_allclose(frame["bilinear_0.2_2"], np.where(v > 0, c_c * v, c_r * v),
                               rtol=1e-12, atol=1e-9)
    assert result.critical_damping == c_crit and result.summary()["v_max_m_s"] == 0.8
    frame["velocity_m_s"] = 0.0                       # a copy: the result is unchanged
    assert result.curves["velocity_m_s"].iloc[-1] == pytest.approx(0.8)


def test_every_kinematic_column_has_its_unit(vehicle):
    curves = kc.kinematic_curves(vehicle, travel=np.linspace(-0.02, 0.02, 5),
                                 roll_deg=np.linspace(-1.0, 1.0, 5))
    tables = curves.to_pandas()
    assert set(tables) == {"bump", "roll"}
    bump, roll = tables["bump"], tables["roll"]
    assert bump.attrs["units"]["travel_mm"] == "mm"
    assert bump.attrs["units"]["strut_length_exact_m"] == "m"
    assert bump.attrs["units"]["motion_ratio_exact"] == "-"
    assert roll.attrs["units"]["roll_deg"] == "deg"
    assert set(bump.attrs["units"]) == set(bump.columns)
    assert set(roll.attrs["units"]) == set(roll.columns)


def test_the_damper_writer_writes_what_the_command_writes(vehicle, tmp_path):
    assert main(["damper", "--vmax", "0.8", "--points", "81", "--out",
                 str(tmp_path / "cli")]) == 0
    result = dc.damper_characteristics(vehicle, dc.select_dampers(vehicle), v_max=0.8,
                                       n_points=81)
    written = writers.write_damper_curves(result, tmp_path / "api")
    assert sorted(p.name for p in written) == sorted(DAMPER_FILES)
    assert sorted(p.name for p in (tmp_path / "api").iterdir()) == sorted(DAMPER_FILES)
    for name in ("damper.csv", "damper_summary.json"):
        assert (tmp_path / "api" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    summary = json.loads((tmp_path / "api" / "damper_summary.json").read_text())
    assert summary["critical_damping_N_s_m"] == pytest.approx(vehicle.critical_damping)
    # the generic entry point dispatches on the result's type
    write_result(result, tmp_path / "generic")
    assert (tmp_path / "generic" / "damper.csv").read_bytes() == \
        (tmp_path / "cli" / "damper.csv").read_bytes()


def test_an_object_without_a_writer_is_refused(tmp_path):
    with pytest.raises(TypeError, match="no writer for a dict .*Reproduction"):
        writers.write({}, tmp_path / "x")
    assert not (tmp_path / "x").exists()


def test_a_synthesis_writes_its_tables_again_elsewhere(tmp_path):
    cases = CaseSet((pulse_case("bump", 3.0, duration=1.0), lateral_case(duration=1.2)))
    result = synthesize(tmp_path / "s", variables="zeta_c=0.1:0.4:2,rho=2", cases=cases,
                        objectives="ride_peak,roll_peak", scheduler="inprocess",
                        progress=False, figures=False)
    assert not (tmp_path / "s" / "figures").exists()
    result.write(tmp_path / "copy", figures=False)
    for name in ("all.csv", "pareto.csv", "paper_dampers.csv", "summary.json"):
        assert (tmp_path / "copy" / name).read_bytes() == (tmp_path / "s" / name).read_bytes()
    assert len(result.to_pandas()) == 2
    in_memory = synthesize(variables="zeta_c=0.1:0.4:2,rho=2", cases=cases,
                           objectives="ride_peak,roll_peak", scheduler="inprocess",
                           progress=False, figures=False)
    with pytest.raises(ValueError, match="out"):
        in_memory.write()
