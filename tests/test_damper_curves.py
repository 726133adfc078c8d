"""Tests of rollplane.studies.damper_curves and ``rollplane damper``.

References: MODEL.md 3.3 (bilinear damper, Eq. 18 of the paper, and its energy-equivalent linear
coefficient), the damper table of STUDIES.md, and hand-written piecewise-linear formulas.
"""
from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from figcheck import assert_figure
from scipy import integrate

from rollplane import damper as damper_mod
from rollplane.cli import main
from rollplane.studies import damper_curves as dc
from rollplane.vehicle import VehicleError

C_CRIT = 11978.0   # N s/m, MODEL.md 3.1
# STUDIES.md: label -> (C_c, C_r) [N s/m]
STUDIES_DAMPERS = {"linear": (3593.4, 3593.4), "bilinear_0.2_2": (2395.6, 4791.2),
                   "bilinear_0.1_5": (1197.8, 5989.0)}


def test_default_selection_is_the_three_dampers_of_studies(vehicle):
    dampers = dc.select_dampers(vehicle)
    assert [d.label for d in dampers] == list(STUDIES_DAMPERS)


def test_curves_follow_the_hand_formulas_of_studies_md(vehicle):
    curves = dc.damper_curves(dc.select_dampers(vehicle), v_max=1.0)
    v = curves["velocity_m_s"].to_numpy()
    assert v[0] == -1.0 and v[-1] == 1.0 and 0.0 in v
    for label, (c_comp, c_reb) in STUDIES_DAMPERS.items():
        # Eq. 18: C_c v in compression (v >= 0), C_r v in rebound
        expected = np.where(v >= 0.0, c_comp * v, c_reb * v)
        np.testing.assert_allclose(curves[label], expected, rtol=1e-12, atol=1e-9)


def test_equivalent_linear_coefficient_and_equal_dissipation(vehicle):
    dampers = dc.select_dampers(vehicle)
    table = dc.damper_table(dampers, vehicle.critical_damping)
    for row in table:
        # MODEL.md 3.3: C_s = zeta_c C_crit (1 + rho) / 2 = 0.3 C_crit = 3593.4 N s/m for all three
        assert row["equivalent_linear_N_s_m"] == pytest.approx(0.3 * C_CRIT, rel=1e-12)
        assert row["equivalent_damping_ratio"] == pytest.approx(0.3, rel=1e-12)
    # "energy-equivalent": over a harmonic strut velocity v = V sin(w t) each damper dissipates
    # what its equivalent linear damper does, C_eq V^2 T / 2 per period T
    speed = 0.4
    t = np.linspace(0.0, 1.0, 20001)   # one period, w = 2 pi
    v = speed * np.sin(2.0 * np.pi * t)
    for damper, row in zip(dampers, table):
        energy = integrate.trapezoid(damper.force_at(v) * v, t)
        assert energy == pytest.approx(row["equivalent_linear_N_s_m"] * speed ** 2 / 2.0,
                                       rel=1e-6)


def test_multistage_and_tabulated_curves(vehicle):
    blowoff = damper_mod.multistage(4000.0, 0.1, 1000.0, 8000.0, 0.15, 2000.0, label="blowoff")
    measured = damper_mod.tabulated([-1.0, -0.1, 0.1, 1.0], [-5000.0, -1200.0, 500.0, 2200.0],
                                    label="measured")
    curves = dc.damper_curves([blowoff, measured], v_max=1.2, n_points=121)
    v = curves["velocity_m_s"].to_numpy()
    # knees are on the grid, so the drawn polyline is the curve itself
    for knee in (-0.15, 0.1, -1.0, -0.1, 1.0):
        assert np.any(np.isclose(v, knee, atol=1e-15))
    hand = np.where(v >= 0.1, 400.0 + 1000.0 * (v - 0.1),
                    np.where(v >= 0.0, 4000.0 * v,
                             np.where(v >= -0.15, 8000.0 * v, -1200.0 + 2000.0 * (v + 0.15))))
    np.testing.assert_allclose(curves["blowoff"], hand, atol=1e-9)
    # tabulated: through its points, linear in between and beyond (end slopes extended)
    table_v = np.array([-1.2, -1.0, -0.1, 0.0, 0.1, 1.0, 1.2])
    table_f = np.array([-5000.0 - 0.2 * 3800.0 / 0.9, -5000.0, -1200.0, 0.0, 500.0, 2200.0,
                        2200.0 + 0.2 * 1700.0 / 0.9])
    np.testing.assert_allclose(curves["measured"], np.interp(v, table_v, table_f), atol=1e-9)
    for label in ("blowoff", "measured"):
        force = curves[label].to_numpy()
        assert np.all(np.diff(force) >= 0)          # a damper resists more when pushed faster
        assert np.all(force * v >= 0)               # and never delivers power (MODEL.md 3.3)


def test_selection_by_names_and_parameters(vehicle):
    dampers = dc.select_dampers(vehicle, ["bilinear_0.1_5,linear", "bilinear_0.1_5"])
    assert [d.label for d in dampers] == ["bilinear_0.1_5", "linear"]
    custom = dc.select_dampers(vehicle, ["bilinear"], zeta_c=0.3, rho=3.0)
    assert [d.label for d in custom] == ["bilinear_0.3_3"]
    c_comp, c_reb = custom[0].origin_slopes()
    assert c_comp == pytest.approx(0.3 * C_CRIT) and c_reb == pytest.approx(0.9 * C_CRIT)


def test_bad_selections_name_the_problem(vehicle):
    with pytest.raises(VehicleError, match="'nope'"):
        dc.select_dampers(vehicle, ["linear,nope"])
    with pytest.raises(ValueError, match="rho"):
        dc.select_dampers(vehicle, ["bilinear"], zeta_c=0.2)
    with pytest.raises(ValueError, match="bilinear"):
        dc.select_dampers(vehicle, ["bilinear_0.1_5"], zeta_c=0.2, rho=2.0)
    with pytest.raises(ValueError, match="v_max"):
        dc.damper_curves(dc.select_dampers(vehicle), v_max=-1.0)


def test_cli_default_writes_the_three_columns(tmp_path, capsys):
    out = tmp_path / "damper"
    assert main(["damper", "--vmax", "0.5", "--out", str(out)]) == 0
    capsys.readouterr()
    curves = pd.read_csv(out / "damper.csv")
    assert list(curves.columns) == ["velocity_m_s", *STUDIES_DAMPERS]
    assert curves["velocity_m_s"].min() == -0.5 and curves["velocity_m_s"].max() == 0.5
    row = curves[np.isclose(curves["velocity_m_s"], -0.5)].iloc[0]
    for label, (_, c_reb) in STUDIES_DAMPERS.items():
        assert row[label] == pytest.approx(-0.5 * c_reb, rel=1e-9)
    summary = json.loads((out / "damper_summary.json").read_text())
    assert summary["critical_damping_N_s_m"] == pytest.approx(C_CRIT)
    for ext in ("png", "svg"):
        assert (out / f"damper.{ext}").exists()
    assert_figure(out / "damper.png", n_axes=1)


def test_cli_parametric_and_unknown_dampers(tmp_path, capsys):
    out = tmp_path / "custom"
    assert main(["damper", "--damper", "linear", "--damper", "bilinear", "--zeta-c", "0.25",
                 "--rho", "3", "--out", str(out)]) == 0
    capsys.readouterr()
    curves = pd.read_csv(out / "damper.csv")
    # with --zeta-c/--rho, 'linear' is the energy-equivalent linear damper (as for simulate)
    assert list(curves.columns) == ["velocity_m_s", "linear_0.25_3", "bilinear_0.25_3"]
    assert main(["damper", "--damper", "nope", "--out", str(tmp_path / "bad")]) == 1
    err = capsys.readouterr().err
    assert "unknown damper 'nope'" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "bad" / "damper.csv").exists()
