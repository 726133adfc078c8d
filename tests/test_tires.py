"""rollplane.tires: the Magic Formula against an independent transcription of the published
equations (HANDLING.md 6.6), the compiled interface, physical invariants, the .tir reader's
units and errors, and ``rollplane tire``."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from rollplane.cli import main
from rollplane.tires import (DEFAULT_TIR, LinearTire, TireFileError, read_tir, tire_by_name)
from rollplane.tires.compiled import (N_TIRE_BLOCK, TB_KIND, TB_MIRROR, cornering_stiffness,
                                      tire_forces)

from reference import mf_reference as ref

DATA = Path(__file__).parent / "data"
PAC2002_FILE = DATA / "pac2002_all_terms.tir"
MF61_FILE = DATA / "mf61_all_terms.tir"

# a grid of load [N], slip angle [deg], longitudinal slip [-], inclination [deg] inside the
# test files' ranges (both signs, zero, small and large slip)
GRID_FZ = [300.0, 1500.0, 4000.0, 6500.0, 9000.0]
GRID_ALPHA_DEG = [-15.0, -6.0, -1.0, -0.2, 0.0, 0.3, 2.0, 8.0, 20.0]
GRID_KAPPA = [-0.6, -0.1, -0.01, 0.0, 0.005, 0.08, 0.4]
GRID_GAMMA_DEG = [-5.5, -1.5, 0.0, 2.0, 5.5]


def _grid():
    fz, alpha, kappa, gamma = np.meshgrid(GRID_FZ, np.radians(GRID_ALPHA_DEG), GRID_KAPPA,
                                          np.radians(GRID_GAMMA_DEG), indexing="ij")
    return fz, alpha, kappa, gamma


def _assert_equal_to_reference(result, expected, fz):
    for key, value in zip(("fx", "fy", "mz"), expected):
        # both are double-precision evaluations of the same closed-form expressions
        scale = fz * (1.0 if key != "mz" else 0.3)
        np.testing.assert_allclose(result[key], value, rtol=1e-9, atol=1e-9 * scale.max(),
                                   err_msg=key)


@pytest.mark.parametrize("path, transcription", [(PAC2002_FILE, ref.pac2002),
                                                 (DEFAULT_TIR, ref.pac2002),
                                                 (MF61_FILE, ref.mf61)],
                         ids=["pac2002_all_terms", "packaged_pac2002", "mf61_all_terms"])
def test_magic_formula_equals_the_published_equations(path, transcription):
    """HANDLING.md 6.6: the tire function equals the MF equations written out independently."""
    tire = read_tir(path)
    fz, alpha, kappa, gamma = _grid()
    result = tire.forces(fz=fz, alpha=alpha, kappa=kappa, gamma=gamma)
    assert not result["clip_flags"].any()     # the grid is inside every range
    expected = transcription(ref.read_simple_tir(path), fz, kappa, alpha, gamma)
    _assert_equal_to_reference(result, expected, fz)
    # the grid exercises every term: the forces are far from trivial
    assert np.abs(expected[0]).max() > 0.5 * max(GRID_FZ)
    assert np.abs(expected[1]).max() > 0.5 * max(GRID_FZ)


def test_mf61_pressure_terms_follow_the_inflation_pressure():
    tire = read_tir(MF61_FILE)
    assert tire.pressure == pytest.approx(250000.0)         # INFLPRES of the file
    fz, alpha, kappa, gamma = _grid()
    for pressure in (180000.0, 220000.0, 300000.0):
        other = read_tir(MF61_FILE, pressure=pressure)
        result = other.forces(fz=fz, alpha=alpha, kappa=kappa, gamma=gamma)
        expected = ref.mf61(ref.read_simple_tir(MF61_FILE), fz, kappa, alpha, gamma,
                            pressure=pressure)
        _assert_equal_to_reference(result, expected, fz)
    low = read_tir(MF61_FILE, pressure=180000.0).cornering_stiffness(4000.0)
    high = read_tir(MF61_FILE, pressure=300000.0).cornering_stiffness(4000.0)
    assert low != pytest.approx(high, rel=1e-3)
    with pytest.raises(ValueError, match="pressure"):
        read_tir(DEFAULT_TIR, pressure=2e5)


@pytest.mark.parametrize("path", [DEFAULT_TIR, MF61_FILE])
def test_compiled_scalar_function_equals_the_vectorised_api(path):
    tire = read_tir(path)
    # the block at an offset inside a longer parameter vector, as the kernel holds it
    off = 7
    block = np.concatenate([np.full(off, np.nan), tire.parameter_block(tire.tyreside),
                            np.full(5, np.nan)])
    rng = np.random.default_rng(1)
    for _ in range(40):
        fz = rng.uniform(50.0, 11000.0)
        alpha, kappa, gamma = rng.uniform(-0.4, 0.4), rng.uniform(-0.5, 0.5), rng.uniform(-0.1, 0.1)
        vx = rng.choice([rng.uniform(0.5, 40.0), math.inf])
        fx, fy, mz, flags = tire_forces(block, off, fz, kappa, alpha, gamma, vx)
        api = tire.forces(fz=fz, alpha=alpha, kappa=kappa, gamma=gamma,
                          vx=None if math.isinf(vx) else vx)
        assert (fx, fy, mz, flags) == (float(api["fx"]), float(api["fy"]), float(api["mz"]),
                                       int(api["clip_flags"]))
        assert cornering_stiffness(block, off, fz, gamma) == float(
            tire.cornering_stiffness(fz, gamma))


def test_speed_enters_only_the_aligning_moment_through_cos_alpha():
    tire = read_tir(MF61_FILE)
    args = dict(fz=4000.0, alpha=0.08, kappa=0.03, gamma=0.02)
    fast = tire.forces(vx=1e6, **args)
    limit = tire.forces(**args)
    for key in ("fx", "fy", "mz"):
        assert float(fast[key]) == pytest.approx(float(limit[key]), rel=1e-9)
    slow = tire.forces(vx=0.5, **args)
    assert float(slow["fy"]) == float(limit["fy"])
    # cos'(alpha) = V_cx / sqrt(V_c^2 + eps_V) (4.E6) -> cos(alpha) well above eps_V
    assert float(slow["mz"]) == pytest.approx(float(limit["mz"]), rel=1e-5)
    standstill = tire.forces(vx=0.0, **args)
    # at V_cx = 0: no trail, no residual moment (sgn V_cx = 0), only the moment arm of F_x
    s = (tire.unloaded_radius * (0.01 + 0.02 * float(standstill["fy"]) / (1.05 * 4000.0)
                                 + (0.3 - 0.1 * (4000.0 / 4200.0 - 1)) * math.sin(0.02)) * 0.95)
    assert float(standstill["mz"]) == pytest.approx(s * float(standstill["fx"]), rel=1e-9)


def _symmetric_copy(tmp_path):
    """The packaged file without its offsets (ply steer, conicity): a left-right symmetric tire."""
    text = DEFAULT_TIR.read_text()
    for key in ("PHY1", "PVY1"):
        text = "\n".join(f"{key:<25s}=0.0" if line.startswith(key + " ") else line
                         for line in text.splitlines())
    path = tmp_path / "symmetric.tir"
    path.write_text(text)
    return read_tir(path)


def test_fy_and_mz_odd_in_alpha_for_a_symmetric_tire(tmp_path):
    tire = _symmetric_copy(tmp_path)
    alpha = np.radians(np.linspace(-18, 18, 73))
    for fz in (1000.0, 4200.0, 8000.0):
        for kappa in (0.0, 0.1, -0.2):
            r = tire.forces(fz=fz, alpha=alpha, kappa=kappa)
            np.testing.assert_allclose(r["fy"], -r["fy"][::-1], atol=1e-9 * fz)
            np.testing.assert_allclose(r["mz"], -r["mz"][::-1], atol=1e-9 * fz)
            np.testing.assert_allclose(r["fx"], r["fx"][::-1], atol=1e-9 * fz)
        # camber: Fy(alpha, gamma) = -Fy(-alpha, -gamma) too
        pos = tire.forces(fz=fz, alpha=alpha, gamma=0.05)["fy"]
        neg = tire.forces(fz=fz, alpha=-alpha, gamma=-0.05)["fy"]
        np.testing.assert_allclose(pos, -neg, atol=1e-9 * fz)


def test_signs_of_a_typical_file_as_documented():
    tire = tire_by_name("rollplane_205_55R16")
    r = tire.forces(fz=4200.0, alpha=np.radians(2.0))
    assert float(r["fy"]) < 0 and float(r["mz"]) > 0          # alpha > 0: Fy < 0, Mz > 0
    assert float(tire.forces(fz=4200.0, alpha=0.0, gamma=0.05)["fy"]) < float(
        tire.forces(fz=4200.0, alpha=0.0)["fy"])               # thrust toward the lean (-y)
    assert float(tire.forces(fz=4200.0, alpha=0.0, kappa=0.05)["fx"]) > 0
    c = float(tire.cornering_stiffness(4200.0))
    assert -20 * 4200 < c < -15 * 4200                         # 15-20 FNOMIN per rad


def test_fy_saturates_at_mu_fz():
    tire = read_tir(DEFAULT_TIR)
    alpha = np.radians(np.linspace(0.0, 20.0, 4001))
    for fz in (2100.0, 4200.0, 6300.0):
        dfz = fz / tire.fnomin - 1.0
        mu = 1.05 - 0.08 * dfz                                  # PDY1 + PDY2 dfz (file values)
        peak = np.abs(tire.forces(fz=fz, alpha=alpha)["fy"]).max()
        # the sine's peak -D_y = -mu F_z (alpha > 0), shifted by the conicity S_Vy = +0.005 F_z
        assert peak == pytest.approx(mu * fz - 0.005 * fz, rel=1e-4)


@pytest.mark.parametrize("path", [DEFAULT_TIR, MF61_FILE, PAC2002_FILE])
def test_combined_slip_reduces_the_side_force(path):
    tire = read_tir(path)
    kappa = np.linspace(0.0, 0.8, 81)
    for alpha_deg in (2.0, 6.0, 12.0):
        for sign in (1.0, -1.0):
            fy = np.abs(tire.forces(fz=4000.0, alpha=np.radians(alpha_deg),
                                    kappa=sign * kappa)["fy"])
            # from the pure-slip value down, monotonically, to a fraction of it
            assert np.all(np.diff(fy[5:]) < 0), (alpha_deg, sign)
            assert fy[-1] < 0.6 * fy[0]


@pytest.mark.parametrize("path", [DEFAULT_TIR, MF61_FILE, PAC2002_FILE])
def test_cornering_stiffness_equals_a_finite_difference(path):
    tire = read_tir(path)
    h = 1e-6
    for side in ("left", "right"):
        for fz in (500.0, 3000.0, 4200.0, 7000.0):
            for gamma in (-0.05, 0.0, 0.03):
                up = float(tire.forces(fz=fz, alpha=h, gamma=gamma, side=side)["fy"])
                down = float(tire.forces(fz=fz, alpha=-h, gamma=gamma, side=side)["fy"])
                assert float(tire.cornering_stiffness(fz, gamma, side=side)) == pytest.approx(
                    (up - down) / (2 * h), rel=1e-6)


def test_tyreside_mirroring():
    tire = read_tir(PAC2002_FILE)                   # a RIGHT tire with asymmetric terms
    assert tire.tyreside == "right"
    assert tire.parameter_block("right")[TB_MIRROR] == 0.0
    assert tire.parameter_block("left")[TB_MIRROR] == 1.0
    fz, alpha, kappa, gamma = _grid()
    own = tire.forces(fz=fz, alpha=-alpha, kappa=kappa, gamma=-gamma, side="right")
    mirrored = tire.forces(fz=fz, alpha=alpha, kappa=kappa, gamma=gamma, side="left")
    np.testing.assert_array_equal(mirrored["fx"], own["fx"])
    np.testing.assert_array_equal(mirrored["fy"], -own["fy"])
    np.testing.assert_array_equal(mirrored["mz"], -own["mz"])
    # the mirrored tire differs from the unmirrored one (the file is asymmetric)
    plain = tire.forces(fz=fz, alpha=alpha, kappa=kappa, gamma=gamma, side="right")
    assert np.abs(plain["fy"] - mirrored["fy"]).max() > 10.0
    # left and right ply steer/conicity: the free-rolling side force changes sign
    assert float(tire.forces(fz=4000.0, alpha=0.0, side="left")["fy"]) == pytest.approx(
        -float(tire.forces(fz=4000.0, alpha=0.0, side="right")["fy"]))
    with pytest.raises(ValueError, match="side"):
        tire.parameter_block("middle")


def _rewrite(text, changes):
    out = []
    for line in text.splitlines():
        key = line.split("=")[0].strip()
        out.append(changes[key] if key in changes else line)
    return "\n".join(out) + "\n"


def test_units_mm_kn_deg_give_the_same_forces(tmp_path):
    text = DEFAULT_TIR.read_text()
    changes = {
        "LENGTH": "LENGTH                   ='mm'", "FORCE": "FORCE                    ='kN'",
        "ANGLE": "ANGLE                    ='deg'",
        "UNLOADED_RADIUS": "UNLOADED_RADIUS          =316.0 $ mm",
        "WIDTH": "WIDTH                    =205.0", "RIM_RADIUS": "RIM_RADIUS =203.2",
        "RIM_WIDTH": "RIM_WIDTH =165.1", "FNOMIN": "FNOMIN = 4.2 $ kN",
        "VERTICAL_STIFFNESS": "VERTICAL_STIFFNESS = 0.22 $ kN/mm",
        "FZMIN": "FZMIN = 0.2", "FZMAX": "FZMAX = 10.0",
        "ALPMIN": f"ALPMIN = {math.degrees(-0.35)!r}", "ALPMAX": f"ALPMAX = {math.degrees(0.35)!r}",
        "CAMMIN": f"CAMMIN = {math.degrees(-0.105)!r}", "CAMMAX": f"CAMMAX = {math.degrees(0.105)!r}",
        "LONGVL": "LONGVL = 16700.0 $ mm/s",
    }
    path = tmp_path / "mm_kn_deg.tir"
    path.write_text(_rewrite(text, changes))
    si, other = read_tir(DEFAULT_TIR), read_tir(path)
    for key in ("FNOMIN", "UNLOADED_RADIUS", "FZMIN", "FZMAX", "ALPMIN", "ALPMAX", "CAMMIN",
                "CAMMAX"):
        assert other.coefficients[key] == pytest.approx(si.coefficients[key], rel=1e-12), key
    assert other.values["VERTICAL_STIFFNESS"] == pytest.approx(220000.0)
    assert other.values["LONGVL"] == pytest.approx(16.7)
    fz, alpha, kappa, gamma = _grid()
    a = si.forces(fz=fz, alpha=alpha, kappa=kappa, gamma=gamma)
    b = other.forces(fz=fz, alpha=alpha, kappa=kappa, gamma=gamma)
    for key in ("fx", "fy", "mz", "clip_flags"):
        np.testing.assert_allclose(b[key], a[key], rtol=1e-11, atol=1e-9, err_msg=key)


def test_range_clipping_as_documented():
    tire = read_tir(DEFAULT_TIR)    # FZ 200..10000 N, ALP +-0.35, CAM +-0.105, KPU +-1
    at = tire.forces
    assert int(at(fz=4000.0, alpha=0.5)["clip_flags"]) == 2
    assert float(at(fz=4000.0, alpha=0.5)["fy"]) == float(at(fz=4000.0, alpha=0.35)["fy"])
    assert int(at(fz=4000.0, alpha=0.0, gamma=-0.2)["clip_flags"]) == 4
    assert float(at(fz=4000.0, alpha=0.01, gamma=-0.2)["fy"]) == float(
        at(fz=4000.0, alpha=0.01, gamma=-0.105)["fy"])
    assert int(at(fz=4000.0, alpha=0.0, kappa=-1.5)["clip_flags"]) == 8
    assert int(at(fz=12000.0, alpha=0.1)["clip_flags"]) == 1
    assert float(at(fz=12000.0, alpha=0.1)["fy"]) == float(at(fz=10000.0, alpha=0.1)["fy"])
    # below FZMIN: the forces at FZMIN scaled down with the load
    low = at(fz=50.0, alpha=0.1, kappa=0.02)
    at_min = at(fz=200.0, alpha=0.1, kappa=0.02)
    assert int(low["clip_flags"]) == 1
    for key in ("fx", "fy", "mz"):
        assert float(low[key]) == pytest.approx(0.25 * float(at_min[key]), rel=1e-12)
    assert int(at(fz=12000.0, alpha=0.5, gamma=0.2, kappa=2.0)["clip_flags"]) == 15
    # a lifted wheel carries nothing
    for fz in (0.0, -100.0):
        r = at(fz=fz, alpha=0.1, kappa=0.1, gamma=0.05)
        assert (float(r["fx"]), float(r["fy"]), float(r["mz"])) == (0.0, 0.0, 0.0)


def test_linear_tire_hand_formulas():
    tire = LinearTire(C_alpha=80000.0, C_gamma=4000.0, mu=0.9, sigma_y=0.4,
                      load_sensitive=False, fz_nominal=4000.0)
    r = tire.forces(fz=4000.0, alpha=0.01, gamma=0.02)
    assert float(r["fy"]) == pytest.approx(-(80000.0 * 0.01 + 4000.0 * 0.02))
    assert float(r["fx"]) == 0.0 and float(r["mz"]) == 0.0     # no C_kappa: no Fx
    big = tire.forces(fz=3000.0, alpha=0.3)
    assert float(big["fy"]) == pytest.approx(-0.9 * 3000.0)   # friction circle
    assert float(tire.cornering_stiffness(2000.0)) == -80000.0
    sensitive = LinearTire(C_alpha=80000.0, C_gamma=0.0, mu=1.0, sigma_y=0.4,
                           load_sensitive=True, fz_nominal=4000.0, C_kappa=100000.0)
    assert float(sensitive.cornering_stiffness(2000.0)) == -40000.0
    r = sensitive.forces(fz=2000.0, alpha=0.02, kappa=0.01)
    # 2000 N: stiffness halved; (Fx, Fy) = (500, -800) lies inside the circle of 2000 N
    assert (float(r["fx"]), float(r["fy"])) == pytest.approx((500.0, -800.0))
    r = sensitive.forces(fz=2000.0, alpha=0.1, kappa=0.05)
    fx, fy = 0.5 * 100000.0 * 0.05, -0.5 * 80000.0 * 0.1
    assert math.hypot(float(r["fx"]), float(r["fy"])) == pytest.approx(2000.0)
    assert float(r["fy"]) / float(r["fx"]) == pytest.approx(fy / fx)   # direction kept
    block = sensitive.parameter_block("right")
    assert block.shape == (N_TIRE_BLOCK,) and block[TB_KIND] == 0.0
    assert tire_forces(block, 0, 2000.0, 0.01, 0.02, 0.0, 10.0)[:2] == pytest.approx(
        (500.0, -800.0))
    with pytest.raises(ValueError, match="C_alpha"):
        LinearTire(C_alpha=-1.0, C_gamma=0.0, mu=1.0, sigma_y=0.4, load_sensitive=False,
                   fz_nominal=4000.0)


def _one_line(message):
    assert "\n" not in message
    return message


def test_missing_coefficient_is_named(tmp_path):
    text = DEFAULT_TIR.read_text()
    path = tmp_path / "no_pky1.tir"
    path.write_text("\n".join(line for line in text.splitlines() if not line.startswith("PKY1")))
    with pytest.raises(TireFileError, match="PKY1") as info:
        read_tir(path)
    _one_line(str(info.value))
    path = tmp_path / "no_pky4.tir"
    path.write_text("\n".join(line for line in MF61_FILE.read_text().splitlines()
                              if not line.startswith("PKY4")))
    with pytest.raises(TireFileError, match="PKY4"):
        read_tir(path)


def test_unknown_fittyp_and_missing_file(tmp_path):
    path = tmp_path / "fittyp7.tir"
    path.write_text(_rewrite(DEFAULT_TIR.read_text(), {"FITTYP": "FITTYP = 7"}))
    with pytest.raises(TireFileError, match="FITTYP = 7") as info:
        read_tir(path)
    _one_line(str(info.value))
    missing = tmp_path / "nowhere.tir"
    with pytest.raises(TireFileError, match="nowhere.tir") as info:
        read_tir(missing)
    _one_line(str(info.value))
    assert issubclass(TireFileError, ValueError)
    path = tmp_path / "furlong.tir"
    path.write_text(_rewrite(DEFAULT_TIR.read_text(), {"LENGTH": "LENGTH = 'furlong'"}))
    with pytest.raises(TireFileError, match="LENGTH"):
        read_tir(path)
    with pytest.raises(TireFileError, match="no packaged tire"):
        tire_by_name("no_such_tire")


def test_format_detection(tmp_path):
    assert read_tir(DEFAULT_TIR).format == "PAC2002"
    assert read_tir(MF61_FILE).format == "MF6.1"
    text = DEFAULT_TIR.read_text()
    path = tmp_path / "by_property_file_format.tir"      # no FITTYP: the format's name decides
    path.write_text("\n".join(line for line in text.splitlines()
                              if not line.startswith("FITTYP")))
    assert read_tir(path).format == "PAC2002"
    path = tmp_path / "fittyp21.tir"
    path.write_text(_rewrite(text, {"FITTYP": "FITTYP = 21 ! MF 5.2"}))
    assert read_tir(path).format == "PAC2002"


def test_cli_writes_curves_and_nothing_on_a_bad_file(tmp_path, capsys):
    out = tmp_path / "tire"
    assert main(["tire", "--file", str(MF61_FILE), "--out", str(out)]) == 0
    for name in ("lateral", "longitudinal", "combined_lateral", "combined_longitudinal",
                 "stiffness"):
        for suffix in (".csv", ".png", ".svg"):
            assert (out / f"{name}{suffix}").stat().st_size > 0
    assert (out / "tire_summary.json").is_file()
    import pandas as pd
    lateral = pd.read_csv(out / "lateral.csv")
    assert set(lateral["gamma_deg"]) == {-3.0, 0.0, 3.0}
    assert set(lateral["fz_N"]) == {2000.0, 4000.0, 6000.0}
    assert "FNOMIN" in capsys.readouterr().out
    bad = tmp_path / "bad.tir"
    bad.write_text(_rewrite(DEFAULT_TIR.read_text(), {"FITTYP": "FITTYP = 99"}))
    for path in (bad, tmp_path / "missing.tir"):
        target = tmp_path / f"out_{path.stem}"
        assert main(["tire", "--file", str(path), "--out", str(target)]) == 1
        err = capsys.readouterr().err.strip()
        assert err.startswith("rollplane tire: error:") and "\n" not in err
        assert not target.exists()


def test_curves_of_a_linear_tire_are_its_hand_values():
    from rollplane.tires import curves

    tire = LinearTire(C_alpha=70000.0, C_gamma=3000.0, mu=1.0, sigma_y=0.5,
                      load_sensitive=True, fz_nominal=4000.0)
    result = curves(tire, alpha_max_deg=12.0, points=241)
    stiffness = result.tables["stiffness"]
    np.testing.assert_allclose(stiffness["cornering_stiffness_N_per_rad"],
                               -70000.0 * stiffness["fz_N"] / 4000.0)
    np.testing.assert_allclose(stiffness["camber_stiffness_N_per_rad"],
                               -3000.0 * stiffness["fz_N"] / 4000.0, rtol=1e-6)
    lateral = result.tables["lateral"]
    assert set(lateral["fz_N"]) == {2000.0, 4000.0, 6000.0}
    for fz, rows in lateral.groupby("fz_N"):
        assert rows["fy_N"].abs().max() == pytest.approx(fz)          # mu = 1 friction circle
    assert result.summary["peak_fx_at_nominal_N"] == 0.0               # no C_kappa
    assert set(result.to_pandas()) == {"lateral", "longitudinal", "combined_lateral",
                                       "combined_longitudinal", "stiffness"}


def test_pressure_units_and_the_inertia_section(tmp_path):
    text = MF61_FILE.read_text()
    changes = {"TIME": "TIME                     ='second'\nPRESSURE = 'kPa'",
               "INFLPRES": "INFLPRES = 250.0 $ kPa", "NOMPRES": "NOMPRES = 220.0 $ kPa"}
    path = tmp_path / "kpa.tir"
    path.write_text(_rewrite(text, changes) + "[INERTIA]\nMASS = 9.3\n")
    tire, si = read_tir(path), read_tir(MF61_FILE)
    assert tire.pressure == pytest.approx(250000.0)
    assert tire.coefficients["NOMPRES"] == pytest.approx(220000.0)
    assert tire.values["MASS"] == 9.3                 # [INERTIA] MASS, not [UNITS] MASS = 'kg'
    fz, alpha, kappa, gamma = _grid()
    a = si.forces(fz=fz, alpha=alpha, kappa=kappa, gamma=gamma)
    b = tire.forces(fz=fz, alpha=alpha, kappa=kappa, gamma=gamma)
    for key in ("fx", "fy", "mz"):
        np.testing.assert_allclose(b[key], a[key], rtol=1e-11, atol=1e-9, err_msg=key)
    # without the PRESSURE entry the same numbers would be FORCE/LENGTH^2 = Pa: told apart
    path.write_text(_rewrite(text, {"INFLPRES": "INFLPRES = 250.0", "NOMPRES": "NOMPRES = 220.0"}))
    assert read_tir(path).pressure == pytest.approx(250.0)
