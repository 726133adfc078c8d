"""Tests of rollplane.roads against ROADS.md sections 1-3."""
from __future__ import annotations

import dataclasses
import math
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from scipy import integrate, signal

from rollplane import roads
from rollplane.roads import (COHERENCE_PRESETS, ISO8608_CLASSES, RoadSpec, class_variance,
                             coherence, displacement_psd, generate_road, read_profile_csv,
                             write_profile_csv)

TRACK = 1.5  # [m], MODEL.md track width
DX = 0.15    # [m], Nyquist 3.33 cycles/m > n_max = 2.83


def _octave_bands(n_min=0.011, n_max=2.83):
    lo = n_min
    while lo * 2.0 <= n_max * 1.0001:
        yield lo, min(2.0 * lo, n_max)
        lo *= 2.0


# ---------------------------------------------------------------------------------------------
# section 1: PSD and variance
# ---------------------------------------------------------------------------------------------

def test_class_table_is_iso8608():
    assert list(ISO8608_CLASSES) == list("ABCDEFGH")
    for i, letter in enumerate("ABCDEFGH"):
        assert ISO8608_CLASSES[letter] == pytest.approx(16e-6 * 4 ** i, rel=1e-15)


def test_displacement_psd_power_law():
    n = np.array([0.011, 0.05, 0.1, 1.0, 2.83])
    g = displacement_psd(n, "C")
    assert g[2] == pytest.approx(256e-6, rel=1e-14)
    assert np.allclose(g, 256e-6 * (n / 0.1) ** -2.0, rtol=1e-14, atol=0)
    g3 = displacement_psd(n, 1e-5, waviness=3.0, n0=0.2)
    assert np.allclose(g3, 1e-5 * (n / 0.2) ** -3.0, rtol=1e-14, atol=0)
    # band-limited form: nothing outside the band, including n = 0
    gb = displacement_psd([0.0, 0.005, 0.011, 1.0, 2.83, 3.0], "A", band=(0.011, 2.83))
    assert gb[0] == gb[1] == gb[5] == 0.0
    assert gb[3] == pytest.approx(16e-6 * 0.01, rel=1e-14)


def test_angular_form_class_a_is_about_1e6():
    # ROADS.md section 1: Phi(Omega0 = 1 rad/m) = G_d(n = 1/(2 pi)) / (2 pi) ~ 1.0e-6 m^3
    phi = displacement_psd(1.0 / (2 * np.pi), "A") / (2 * np.pi)
    assert phi == pytest.approx(1.0e-6, rel=0.02)


def test_class_variance_check_value():
    var = class_variance("C")
    assert var == pytest.approx(256e-6 * 0.1 ** 2 * (1 / 0.011 - 1 / 2.83), rel=1e-13)
    assert round(math.sqrt(var) * 1e3, 1) == 15.2  # sigma = 15.2 mm


@pytest.mark.parametrize("w", [1.0, 1.5, 2.0, 2.5, 3.0])
def test_class_variance_is_the_band_integral(w):
    expected, _ = integrate.quad(lambda n: float(displacement_psd(n, 64e-6, w)), 0.02, 2.0,
                                 limit=200, epsrel=1e-12)
    assert class_variance(64e-6, w, 0.02, 2.0) == pytest.approx(expected, rel=1e-9)


@pytest.mark.parametrize("call, match", [
    (lambda: displacement_psd([0.0, 1.0], "C"), "n must be > 0"),
    (lambda: displacement_psd([0.1], "Z"), "road_class"),
    (lambda: displacement_psd([0.1], -1e-6), "gd_n0"),
    (lambda: displacement_psd([0.1], "C", waviness=-2.0), "waviness"),
    (lambda: displacement_psd([np.nan], "C"), "n must be finite"),
    (lambda: class_variance("C", n_min=2.0, n_max=1.0), "n_min < n_max"),
    (lambda: class_variance("C", n_min=-0.01), "n_min"),
])
def test_psd_validation(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_classify_gd_n0():
    assert [roads.classify_gd_n0(v) for v in ISO8608_CLASSES.values()] == list("ABCDEFGH")
    assert roads.classify_gd_n0(31.9e-6) == "A"
    assert roads.classify_gd_n0(32.0e-6) == "B"
    assert roads.classify_gd_n0(1.0) == "H"


# ---------------------------------------------------------------------------------------------
# section 2: coherence model
# ---------------------------------------------------------------------------------------------

def test_coherence_model_and_presets():
    om = np.array([0.0, 0.5, 1.0, 3.0, 10.0])
    for letter, (om_p, p, a) in COHERENCE_PRESETS.items():
        expected = (1.0 + (om * TRACK ** a / om_p) ** 2.0) ** (-p)
        assert np.allclose(coherence(om, TRACK, letter), expected, rtol=1e-14, atol=0)
    for letter in "FGH":
        assert COHERENCE_PRESETS[letter] == COHERENCE_PRESETS["E"]
    assert np.all(coherence(om, TRACK, "correlated") == 1.0)
    assert np.all(coherence(om, TRACK, "independent") == 0.0)
    user = coherence(om, 2.0, (2.0, 1.0, 0.5), waviness=2.5)
    assert np.allclose(user, (1.0 + (om * 2.0 ** 0.5 / 2.0) ** 2.5) ** -1.0, rtol=1e-14)
    assert coherence(0.0, TRACK, "E") == 1.0
    # smoother roads are more coherent at a given Omega
    vals = [float(coherence(2.0, TRACK, c)) for c in "ABCDE"]
    assert vals == sorted(vals, reverse=True)


# ROADS.md section 2, written out here (not read from the code's table): (Omega_p [rad/m], p, a)
ROADS_MD_COHERENCE = {"A": (8.5, 3.5, 1.0), "B": (5.3, 2.2, 1.0), "C": (3.0, 1.3, 1.0),
                      "D": (1.6, 0.8, 1.0), "E": (0.8, 0.5, 1.0), "F": (0.8, 0.5, 1.0),
                      "G": (0.8, 0.5, 1.0), "H": (0.8, 0.5, 1.0)}


@pytest.mark.parametrize("letter", list(ROADS_MD_COHERENCE))
def test_coherence_presets_are_the_numbers_of_roads_md(letter):
    omega_p, p, a = ROADS_MD_COHERENCE[letter]
    assert COHERENCE_PRESETS[letter] == (omega_p, p, a)
    assert RoadSpec(road_class=letter, length_m=100, track_width_m=TRACK,
                    seed=1).coherence_option == (omega_p, p, a)
    om = np.array([0.0, 0.3, 1.0, 2.0, 5.0, 20.0])
    expected = (1.0 + (om * TRACK ** a / omega_p) ** 2.0) ** (-p)
    np.testing.assert_allclose(coherence(om, TRACK, letter), expected, rtol=1e-14, atol=0)
    np.testing.assert_allclose(coherence(om, TRACK, letter.lower()), expected, rtol=1e-14, atol=0)


@pytest.mark.parametrize("args, match", [
    (([1.0], -1.0, "C"), "track_width"),
    (([-1.0], 1.5, "C"), "omega"),
    (([1.0], 1.5, "Q"), "coherence"),
    (([1.0], 1.5, (1.0, 2.0)), "coherence parameters"),
    (([1.0], 1.5, (0.0, 2.0, 1.0)), "Omega_p"),
    (([1.0], 1.5, (1.0, -2.0, 1.0)), "coherence p"),
])
def test_coherence_validation(args, match):
    with pytest.raises(ValueError, match=match):
        coherence(*args)


# ---------------------------------------------------------------------------------------------
# RoadSpec validation
# ---------------------------------------------------------------------------------------------

BASE = dict(road_class="C", length_m=200.0, track_width_m=TRACK, seed=1)


@pytest.mark.parametrize("changes, match", [
    (dict(road_class="Z"), "road_class"),
    (dict(road_class=None), "exactly one of road_class and gd_n0"),
    (dict(gd_n0=1e-4), "exactly one of road_class and gd_n0"),
    (dict(length_m=-5.0), "length_m"),
    (dict(length_m=5.0), "lead_in_m"),
    (dict(lead_in_m=-1.0), "lead_in_m"),
    (dict(n_min=3.0), "n_min < n_max"),
    (dict(n_min=0.0), "n_min"),
    (dict(waviness=0.0), "waviness"),
    (dict(track_width_m=0.0), "track_width_m"),
    (dict(seed=-1), "seed"),
    (dict(seed=1.5), "seed"),
    (dict(n_harmonics=0), "n_harmonics"),
    (dict(coherence="sometimes"), "coherence"),
    (dict(coherence=(1.0, 1.0)), "coherence parameters"),
    (dict(length_m=float("inf")), "length_m"),
])
def test_roadspec_validation(changes, match):
    kwargs = {**BASE, **changes}
    with pytest.raises(ValueError, match=match):
        RoadSpec(**kwargs)


def test_roadspec_normalises_and_resolves():
    spec = RoadSpec(road_class="c", length_m=100, track_width_m=TRACK, seed=3)
    assert spec.road_class == "C" and spec.gd_n0_value == 256e-6
    assert spec.coherence_option == COHERENCE_PRESETS["C"]
    spec = RoadSpec(gd_n0=1000e-6, length_m=100, track_width_m=TRACK, seed=3)
    assert spec.iso_class == "D" and spec.coherence_option == COHERENCE_PRESETS["D"]
    spec = RoadSpec(road_class="B", length_m=100, track_width_m=TRACK, seed=3,
                    coherence=[2.0, 1.0, 1.0])
    assert spec.coherence == (2.0, 1.0, 1.0)
    hash(spec)  # frozen, hashable
    with pytest.raises(dataclasses.FrozenInstanceError):
        spec.seed = 4  # frozen


# ---------------------------------------------------------------------------------------------
# section 3: realisations
# ---------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def class_c_runs():
    """Three long class C realisations (4 km each), sampled after the lead-in."""
    out = []
    for seed in (11, 12, 13):
        spec = RoadSpec(road_class="C", length_m=4000.0, track_width_m=TRACK, seed=seed)
        profile = generate_road(spec)
        df = profile.sample(DX)
        keep = df["x_m"].to_numpy() >= spec.lead_in_m
        out.append((spec, profile, df["z_L_m"].to_numpy()[keep], df["z_R_m"].to_numpy()[keep]))
    return out


def test_generated_psd_follows_class_line_in_octaves(class_c_runs):
    psd_l, psd_r = [], []
    for _, _, zl, zr in class_c_runs:
        f, pl = signal.welch(zl, fs=1.0 / DX, nperseg=4096)
        _, pr = signal.welch(zr, fs=1.0 / DX, nperseg=4096)
        psd_l.append(pl)
        psd_r.append(pr)
    psd_l, psd_r = np.mean(psd_l, axis=0), np.mean(psd_r, axis=0)
    line = class_c_runs[0][0].psd(f)
    df = f[1] - f[0]
    bands = list(_octave_bands())
    assert len(bands) == 8
    for lo, hi in bands:
        # skip the Welch bins whose window main lobe reaches across the band's outer edge
        sel = (f >= max(lo, 0.011 + 2 * df)) & (f < hi) & (f <= 2.83 - 2 * df)
        assert sel.sum() >= 4
        for est in (psd_l, psd_r):
            ratio = est[sel].mean() / line[sel].mean()
            assert abs(ratio - 1.0) < 0.10, (lo, hi, ratio)
    # and nothing outside the band
    out = f > 2.83 + 3 * df
    assert np.all(psd_l[out] < 1e-6 * line[(f > 2.7) & (f < 2.83)].mean())


def test_generated_variance_equals_band_integral(class_c_runs):
    target = class_variance("C")
    for spec, profile, zl, zr in class_c_runs:
        # exact: the sum of A^2/2 over the harmonics, for both tracks
        assert 0.5 * np.sum(profile.left_amp ** 2) == pytest.approx(target, rel=1e-12)
        assert 0.5 * np.sum(profile.right_amp ** 2) == pytest.approx(target, rel=1e-12)
        assert spec.variance() == pytest.approx(target, rel=1e-15)
    # empirical, over the realisations
    var_l = np.mean([np.var(zl) for *_, zl, _ in class_c_runs])
    var_r = np.mean([np.var(zr) for *_, zr in class_c_runs])
    assert var_l == pytest.approx(target, rel=0.06)
    assert var_r == pytest.approx(target, rel=0.06)
    assert round(math.sqrt(target) * 1e3, 1) == 15.2


@pytest.mark.parametrize("road_class", ["A", "C", "E"])
def test_generated_coherence_matches_model(road_class):
    nper = 256
    estimates = []
    for seed in range(8):
        spec = RoadSpec(road_class=road_class, length_m=4000.0, track_width_m=TRACK, seed=seed)
        df = generate_road(spec).sample(DX)
        keep = df["x_m"].to_numpy() >= spec.lead_in_m
        f, c = signal.coherence(df["z_L_m"].to_numpy()[keep], df["z_R_m"].to_numpy()[keep],
                                fs=1.0 / DX, nperseg=nper)
        estimates.append(c)
    est = np.mean(estimates, axis=0)
    model = spec.coherence_at(2 * np.pi * f)
    bin_width = f[1] - f[0]
    sel = (f >= 0.011 + bin_width) & (f <= 2.83 - bin_width)
    assert np.max(np.abs(est[sel] - model[sel])) < 0.05
    assert model[sel].max() - model[sel].min() > 0.8  # the test spans most of the model


def test_correlated_and_independent_tracks():
    kw = dict(road_class="C", length_m=2000.0, track_width_m=TRACK, seed=5)
    same = generate_road(RoadSpec(coherence="correlated", **kw))
    df = same.sample(0.5)
    assert np.array_equal(df["z_L_m"].to_numpy(), df["z_R_m"].to_numpy())
    x = np.linspace(0, 100, 77)
    zl, zr = same.elevation(x)
    assert np.array_equal(zl, zr)
    indep = generate_road(RoadSpec(coherence="independent", **kw))
    assert not np.intersect1d(indep.left_phase, indep.right_phase).size
    df = indep.sample(DX)
    f, c = signal.coherence(df["z_L_m"].to_numpy(), df["z_R_m"].to_numpy(), fs=1 / DX,
                            nperseg=256)
    assert np.mean(c[(f > 0.05) & (f < 2.8)]) < 0.05


def test_same_seed_same_profile_bit_for_bit_different_seed_different():
    spec = RoadSpec(road_class="D", length_m=500.0, track_width_m=TRACK, seed=42)
    a, b = generate_road(spec), generate_road(replace(spec))
    for name in ("left_freq", "left_amp", "left_phase", "right_freq", "right_amp", "right_phase"):
        assert np.array_equal(getattr(a, name), getattr(b, name))
    da, db = a.sample(0.05, include_slope=True), b.sample(0.05, include_slope=True)
    assert da.equals(db)
    x = np.linspace(-5.0, 500.0, 1001)
    for u, v in zip(a.elevation(x) + a.slope(x), b.elevation(x) + b.slope(x)):
        assert np.array_equal(u, v)
    c = generate_road(replace(spec, seed=43))
    assert not np.array_equal(a.left_phase, c.left_phase)
    assert not np.allclose(da["z_L_m"], c.sample(0.05)["z_L_m"])
    # the left track does not depend on the coherence option (fixed order of random draws)
    d = generate_road(replace(spec, coherence="independent"))
    assert np.array_equal(a.left_phase, d.left_phase)
    assert np.array_equal(a.elevation(x)[0], d.elevation(x)[0])


def test_slope_is_the_derivative_of_elevation():
    spec = RoadSpec(road_class="E", length_m=300.0, track_width_m=TRACK, seed=7)
    profile = generate_road(spec)
    x = np.linspace(0.0, 60.0, 601)  # through the lead-in and beyond
    h = 1e-4
    for k in range(2):
        fd = (profile.elevation(x + h)[k] - profile.elevation(x - h)[k]) / (2 * h)
        an = profile.slope(x)[k]
        assert np.max(np.abs(fd - an)) < 1e-6 * np.max(np.abs(an))
    # vectorised over any shape
    xx = x[:600].reshape(20, 30)
    assert profile.slope(xx)[0].shape == (20, 30)
    assert np.array_equal(profile.slope(xx)[1].ravel(), profile.slope(x[:600])[1])


def test_lead_in_starts_from_equilibrium():
    spec = RoadSpec(road_class="E", length_m=300.0, track_width_m=TRACK, seed=8)
    profile = generate_road(spec)
    for values in profile.elevation([-3.0, 0.0]) + profile.slope([-3.0, 0.0]):
        assert np.all(values == 0.0)
    w, dw = profile.window(np.array([0.0, 5.0, 10.0, 20.0]))
    assert np.allclose(w, [0.0, 0.5, 1.0, 1.0]) and dw[0] == 0.0 and dw[2] == 0.0
    # after the lead-in the profile is the plain sum of cosines
    x = np.array([10.0, 55.5, 299.0])
    raw = np.sum(profile.left_amp * np.cos(2 * np.pi * np.outer(x, profile.left_freq)
                                           + profile.left_phase), axis=1)
    assert np.allclose(profile.elevation(x)[0], raw, rtol=0, atol=1e-13)
    # the fade grows smoothly: small near 0, full amplitude after 10 m
    z = profile.sample(0.01)["z_L_m"].to_numpy()
    assert np.max(np.abs(z[:50])) < 1e-3 * np.max(np.abs(z))
    no_fade = generate_road(replace(spec, lead_in_m=0.0))
    assert no_fade.elevation(0.0)[0] == pytest.approx(np.sum(no_fade.left_amp
                                                             * np.cos(no_fade.left_phase)))


def test_sample_table_matches_elevation_and_slope():
    spec = RoadSpec(road_class="B", length_m=123.4, track_width_m=TRACK, seed=9)
    profile = generate_road(spec)
    df = profile.sample(0.1, include_slope=True)
    assert list(df.columns) == ["x_m", "z_L_m", "z_R_m", "dzdx_L", "dzdx_R"]
    assert list(profile.sample(0.1).columns) == ["x_m", "z_L_m", "z_R_m"]
    x = df["x_m"].to_numpy()
    assert x[0] == 0.0 and x[-1] == pytest.approx(123.4) and len(x) == 1235
    assert np.allclose(np.diff(x), 0.1, rtol=0, atol=1e-12)
    zl, zr = profile.elevation(x)
    sl, sr = profile.slope(x)
    scale = math.sqrt(class_variance("B"))
    assert np.max(np.abs(df["z_L_m"] - zl)) < 1e-12 * scale
    assert np.max(np.abs(df["z_R_m"] - zr)) < 1e-12 * scale
    assert np.max(np.abs(df["dzdx_L"] - sl)) < 1e-11 * np.max(np.abs(sl))
    assert np.max(np.abs(df["dzdx_R"] - sr)) < 1e-11 * np.max(np.abs(sr))
    with pytest.raises(ValueError, match="dx"):
        profile.sample(0.0)


def test_time_input_uses_x_equal_v_t():
    profile = generate_road(RoadSpec(road_class="C", length_m=200.0, track_width_m=TRACK,
                                     seed=2))
    t = np.linspace(0.0, 5.0, 11)
    zl, zr, vl, vr = profile.time_input(t, 20.0)
    assert np.array_equal(zl, profile.elevation(20.0 * t)[0])
    assert np.allclose(vr, 20.0 * profile.slope(20.0 * t)[1], rtol=1e-15, atol=0)
    with pytest.raises(ValueError, match="speed_m_s"):
        profile.time_input(t, 0.0)


def test_road_cross_spectrum():
    spec = RoadSpec(road_class="C", length_m=200.0, track_width_m=TRACK, seed=2)
    f = np.array([0.1, 1.0, 10.0, 100.0])
    s = roads.road_cross_spectrum(spec, f, 20.0)
    assert s.shape == (4, 2, 2)
    n = f / 20.0
    assert np.allclose(s[:, 0, 0], displacement_psd(n, "C", band=(0.011, 2.83)) / 20.0)
    assert s[0, 0, 0] == 0.0 and s[3, 1, 1] == 0.0  # n = 0.005 and 5 are outside the band
    gamma2 = coherence(2 * np.pi * n, TRACK, "C")
    assert np.allclose(s[:, 0, 1] ** 2, gamma2 * s[:, 0, 0] * s[:, 1, 1])
    # its integral over f is the track variance
    ff = np.geomspace(0.011 * 20, 2.83 * 20, 20001)
    var = integrate.trapezoid(roads.road_cross_spectrum(spec, ff, 20.0)[:, 0, 0], ff)
    assert var == pytest.approx(class_variance("C"), rel=1e-4)


# ---------------------------------------------------------------------------------------------
# measured profiles (CSV)
# ---------------------------------------------------------------------------------------------

def _table(n=20):
    x = np.linspace(0.0, 1.9, n) * 1.1
    return pd.DataFrame({"x_m": x, "z_L_m": np.sin(x) * 1e-3 / 3, "z_R_m": np.cos(x) * 1e-3 / 7})


def test_csv_round_trip_exact(tmp_path):
    df = _table()
    path = write_profile_csv(df, tmp_path / "road.csv")
    back = read_profile_csv(path)
    assert list(back.columns) == ["x_m", "z_L_m", "z_R_m"]
    for c in back.columns:
        assert np.array_equal(back[c].to_numpy(), df[c].to_numpy())
    assert [p.name for p in tmp_path.iterdir()] == ["road.csv"]  # no temporary left
    # a generated road written and read back
    prof = generate_road(RoadSpec(road_class="C", length_m=50.0, track_width_m=TRACK, seed=1))
    sample = prof.sample(0.25)
    write_profile_csv(sample, tmp_path / "gen.csv")
    assert read_profile_csv(tmp_path / "gen.csv").equals(sample)


def test_csv_extra_columns_order_and_spaces(tmp_path):
    path = tmp_path / "m.csv"
    path.write_text("z_R_m, x_m, note, z_L_m\n0.1, 0.0, a, 0.2\n0.3, 0.5, b, 0.4\n")
    df = read_profile_csv(path)
    assert list(df.columns) == ["x_m", "z_L_m", "z_R_m"]
    assert df["z_L_m"].tolist() == [0.2, 0.4] and df["x_m"].tolist() == [0.0, 0.5]


@pytest.mark.parametrize("text, match", [
    ("x_m,z_L_m\n0,0\n1,0\n", r"missing column\(s\) \['z_R_m'\]"),
    ("x_m,z_L_m,z_R_m\n0,0,0\n1,abc,0\n", r"column 'z_L_m', data row 1 \(file line 3\)"),
    ("x_m,z_L_m,z_R_m\n0,0,0\n1,0,inf\n", r"column 'z_R_m', data row 1"),
    ("x_m,z_L_m,z_R_m\n0,0,0\n1,0,\n", r"column 'z_R_m', data row 1"),
    ("x_m,z_L_m,z_R_m\n0,0,0\n1,0,0\n1,0,0\n", r"'x_m' must be strictly increasing; data row 2"),
    ("x_m,z_L_m,z_R_m\n0,0,0\n", "at least 2 rows"),
    ("", "empty file"),
])
def test_csv_read_errors(tmp_path, text, match):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=match):
        read_profile_csv(path)


@pytest.mark.parametrize("text, shown", [
    ("x_m,z_L_m,z_R_m\n0,0,0\n1,nan,0\n", "value nan is not a finite number"),
    ("x_m,z_L_m,z_R_m\n0,0,0\n1,0,inf\n", "value inf is not a finite number"),
    ("x_m,z_L_m,z_R_m\n0,0,0\n1,0,\n", "value nan is not a finite number"),
    ("x_m,z_L_m,z_R_m\n0,0,0\n1,abc,0\n", "value 'abc' is not a finite number"),
    ("x_m,z_L_m,z_R_m\n0,0,0\n1.5,0,0\n1.5,0,0\n", "has x_m = 1.5 after 1.5"),
])
def test_csv_errors_print_values_plainly(tmp_path, text, shown):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ValueError) as info:
        read_profile_csv(path)
    message = str(info.value)
    assert shown in message and "np." not in message and "float64" not in message


def test_csv_write_is_atomic(tmp_path, monkeypatch):
    path = tmp_path / "road.csv"
    write_profile_csv(_table(), path)
    before = path.read_bytes()
    bad = _table()
    bad.loc[3, "x_m"] = bad.loc[2, "x_m"]
    with pytest.raises(ValueError, match="x_m"):
        write_profile_csv(bad, path)

    def explode(self, *args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(pd.DataFrame, "to_csv", explode)
    with pytest.raises(OSError, match="disk full"):
        write_profile_csv(_table(30), path)
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["road.csv"]
    with pytest.raises(ValueError, match="directory"):
        write_profile_csv(_table(), tmp_path / "nope" / "r.csv")
