"""Tests of rollplane.comfort against ROADS.md section 4 (ISO 2631-1:1997)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from rollplane import comfort
from rollplane.comfort import (comfort_reaction, crest_factor, running_rms_max, vdv,
                               vector_total, weight_signal, weighted_rms,
                               weighted_rms_from_psd, weighting_filter, weighting_magnitude,
                               weighting_response)

# ROADS.md section 4: |Wk| at the one-third-octave centre frequencies
WK_CHECK = {
    1.0: 0.482, 1.25: 0.484, 1.6: 0.494, 2.0: 0.531, 2.5: 0.631, 3.15: 0.804, 4.0: 0.967,
    5.0: 1.039, 6.3: 1.054, 8.0: 1.036, 10.0: 0.988, 12.5: 0.902, 16.0: 0.768, 20.0: 0.636,
    25.0: 0.513, 31.5: 0.405, 40.0: 0.314, 50.0: 0.246, 63.0: 0.186, 80.0: 0.132,
}

# ISO 2631-1:1997 one-third-octave weighting factors (x 1000, the standard's rounding): Wd from
# Table 3 (principal weightings), We from Table 4 (additional weightings), as tabulated also in
# public open-source ISO 2631-1 analysis code ("exact frequency weightings from ISO 2631-1 Tables 3
# and 4"). That transcription reads 212 for Wd at 10 Hz, a slip: the standard's dB column gives
# -13.90 dB = 0.202, and its neighbours follow the 1/f slope (8 Hz: 253, 12.5 Hz: 161).
ISO_BANDS = (0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5,
             3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0)
WD_TABLE_3 = (62.4, 97.3, 158, 243, 365, 530, 713, 853, 944, 992, 1011, 1008, 968, 890, 776,
              642, 512, 409, 323, 253, 202, 161, 125, 100, 80.0, 63.2, 49.4, 38.8, 29.5, 21.1)
WE_TABLE_4 = (62.5, 97.5, 159, 245, 368, 536, 723, 862, 939, 941, 880, 772, 632, 512, 409,
              323, 253, 202, 160, 125, 100, 80.1, 62.5, 50.0, 39.9, 31.6, 24.7, 19.4, 14.8, 10.5)


# ---------------------------------------------------------------------------------------------
# weightings: analogue prototypes
# ---------------------------------------------------------------------------------------------

def test_wk_check_values_within_half_a_percent():
    f = np.array(list(WK_CHECK))
    ref = np.array(list(WK_CHECK.values()))
    assert np.max(np.abs(weighting_magnitude("Wk", f) / ref - 1.0)) < 0.005


@pytest.mark.parametrize("name, table", [("Wd", WD_TABLE_3), ("We", WE_TABLE_4)])
def test_wd_we_match_the_standards_tables_within_half_a_percent(name, table):
    f = np.array(ISO_BANDS)
    ref = np.array(table) / 1000.0
    deviation = weighting_magnitude(name, f) / ref - 1.0
    assert np.max(np.abs(deviation)) < 0.005, dict(zip(ISO_BANDS, np.round(100 * deviation, 2)))


def _butterworth_hp(f, fc):
    x = f / fc
    return x ** 2 / math.sqrt(1.0 + x ** 4)


def _butterworth_lp(f, fc):
    return 1.0 / math.sqrt(1.0 + (f / fc) ** 4)


def _transition(f, f3, f4, q4):
    r = f / f4
    return math.hypot(1.0, f / f3) / math.hypot(1.0 - r * r, r / q4)


@pytest.mark.parametrize("name, f3", [("Wd", 2.0), ("We", 1.0)])
def test_wd_we_at_their_corner_frequencies(name, f3):
    # hand-evaluated magnitudes: |HP| |LP| |transition|, Q1 = 1/sqrt(2) (Butterworth sections)
    for f in (0.4, f3, 100.0):
        hand = _butterworth_hp(f, 0.4) * _butterworth_lp(f, 100.0) * _transition(f, f3, f3, 0.63)
        assert weighting_magnitude(name, f) == pytest.approx(hand, rel=1e-12)
    # at f = f3 = f4 the transition is sqrt(2) Q4 = 0.890955; the band limits barely matter
    expected = {"Wd": 0.63 * math.sqrt(2) * 25 / math.sqrt(626) / math.sqrt(1 + 0.02 ** 4),
                "We": 0.63 * math.sqrt(2) * 6.25 / math.sqrt(1 + 2.5 ** 4)
                / math.sqrt(1 + 0.01 ** 4)}[name]
    assert weighting_magnitude(name, f3) == pytest.approx(expected, rel=1e-12)
    assert weighting_magnitude(name, f3) == pytest.approx({"Wd": 0.890244, "We": 0.879765}[name],
                                                          abs=2e-6)
    # at the band-limit corners each Butterworth section gives 1/sqrt(2)
    assert weighting_magnitude(name, 0.4) == pytest.approx(
        _transition(0.4, f3, f3, 0.63) * _butterworth_lp(0.4, 100.0) / math.sqrt(2), rel=1e-12)


def test_wk_at_its_corner_frequencies_by_hand():
    for f in (0.4, 2.37, 3.35, 12.5, 100.0):
        # (s^2 + s w5/Q5 + w5^2)/(s^2 + s w6/Q6 + w6^2): unity at high f, (f5/f6)^2 at DC
        step = ((2.37 / 3.35) ** 2 * math.hypot(1 - (f / 2.37) ** 2, f / (0.91 * 2.37))
                / math.hypot(1 - (f / 3.35) ** 2, f / (0.91 * 3.35)))
        hand = (_butterworth_hp(f, 0.4) * _butterworth_lp(f, 100.0)
                * _transition(f, 12.5, 12.5, 0.63) * step)
        assert weighting_magnitude("Wk", f) == pytest.approx(hand, rel=1e-12)


def test_response_properties_and_zpk():
    f = np.array([-3.0, 0.0, 0.7, 7.0, 70.0])
    for name in ("Wk", "Wd", "We", "wk"):
        h = weighting_response(name, f)
        assert np.iscomplexobj(h) and h.shape == f.shape
        assert h[1] == 0.0
        assert h[0] == pytest.approx(np.conj(weighting_response(name, 3.0)))
        z, p, k = comfort.weighting_zpk(name)
        s = 2j * np.pi * f
        hz = k * np.prod(s[:, None] - z, axis=1) / np.prod(s[:, None] - p, axis=1)
        assert np.allclose(hz, h, rtol=1e-10, atol=1e-15)
        assert np.all(p.real < 0)  # stable
    with pytest.raises(ValueError, match="name"):
        weighting_magnitude("Wz", 1.0)
    with pytest.raises(ValueError, match="f must be finite"):
        weighting_magnitude("Wk", [1.0, np.nan])


# ---------------------------------------------------------------------------------------------
# weightings: digital filters
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["Wk", "Wd", "We"])
@pytest.mark.parametrize("fs", [200.0, 500.0, 1000.0])
def test_digital_filter_matches_analogue(name, fs):
    sos = weighting_filter(name, fs)
    assert sos.ndim == 2 and sos.shape[1] == 6
    f = np.linspace(0.1, fs / 4, 3000)
    _, hd = signal.sosfreqz(sos, f, fs=fs)
    # bilinear transform: exactly the analogue response at the warped frequency
    fa = fs / np.pi * np.tan(np.pi * f / fs)
    assert np.allclose(hd, weighting_response(name, fa), rtol=1e-8, atol=1e-12)
    err = np.abs(np.abs(hd) / weighting_magnitude(name, f) - 1.0)
    assert np.max(err[f <= fs / 20]) < 0.01
    assert np.max(err[f <= fs / 15]) < 0.02
    # the documented warping error at fs/10 (3-7 % for these fs) and fs/4 (below 52 %)
    assert 0.02 < np.max(err[f <= fs / 10]) < 0.07
    assert np.max(err) < 0.52


def test_digital_filter_accurate_over_iso_band_at_2khz():
    for name in ("Wk", "Wd", "We"):
        f = np.linspace(0.5, 80.0, 2000)
        _, hd = signal.sosfreqz(weighting_filter(name, 2000.0), f, fs=2000.0)
        assert np.max(np.abs(np.abs(hd) / weighting_magnitude(name, f) - 1)) < 0.01


def test_weight_signal_sine_steady_state():
    fs, f0, amp = 1000.0, 5.0, 2.0
    t = np.arange(int(20 * fs)) / fs
    out = weight_signal("Wk", amp * np.sin(2 * np.pi * f0 * t), fs)
    steady = out[int(10 * fs):]
    assert weighted_rms(steady) == pytest.approx(amp * weighting_magnitude("Wk", f0) / math.sqrt(2),
                                                 rel=2e-3)
    with pytest.raises(ValueError, match="fs"):
        weighting_filter("Wk", 0.0)
    with pytest.raises(ValueError, match="signal"):
        weight_signal("Wk", [[1.0, 2.0]], fs)


# ---------------------------------------------------------------------------------------------
# measures
# ---------------------------------------------------------------------------------------------

def test_rms_vdv_mtvv_crest_of_a_sine():
    fs, f0, amp, duration = 400.0, 2.0, 1.7, 10.0  # whole periods, samples on the peaks
    t = np.arange(int(duration * fs)) / fs
    a = amp * np.sin(2 * np.pi * f0 * t)
    assert weighted_rms(a) == pytest.approx(amp / math.sqrt(2), rel=1e-12)
    # VDV = (int A^4 sin^4 dt)^(1/4) = A (3 T / 8)^(1/4)
    assert vdv(a, fs) == pytest.approx(amp * (3 * duration / 8) ** 0.25, rel=1e-12)
    assert running_rms_max(a, fs) == pytest.approx(amp / math.sqrt(2), rel=1e-12)
    assert crest_factor(a) == pytest.approx(math.sqrt(2), rel=1e-12)
    assert comfort.estimated_vdv(amp / math.sqrt(2), duration) == pytest.approx(
        1.4 * amp / math.sqrt(2) * duration ** 0.25)


def test_mtvv_sees_a_transient_that_rms_averages_out():
    fs = 100.0
    a = np.zeros(int(60 * fs))
    burst = slice(int(30 * fs), int(31 * fs))
    a[burst] = 3.0 * np.sin(2 * np.pi * 4.0 * np.arange(100) / fs)
    assert running_rms_max(a, fs) == pytest.approx(3.0 / math.sqrt(2), rel=1e-9)
    assert weighted_rms(a) == pytest.approx(3.0 / math.sqrt(2) / math.sqrt(60), rel=1e-9)
    assert running_rms_max(a, fs, window_s=0.5) == pytest.approx(3.0 / math.sqrt(2), rel=1e-3)
    with pytest.raises(ValueError, match="window_s"):
        running_rms_max(a[:50], fs)
    with pytest.raises(ValueError, match="window_s"):
        running_rms_max(a, fs, window_s=-1.0)


def test_vector_total():
    assert vector_total(0.3, 0.4, 0.5) == pytest.approx(math.sqrt((1.4 * 0.3) ** 2
                                                                  + (1.4 * 0.4) ** 2 + 0.25))
    assert vector_total(0.3, 0.4, 0.0, kx=1.0, ky=1.0) == pytest.approx(0.5)
    np.testing.assert_allclose(vector_total([0.0, 1.0], 0.0, [1.0, 0.0]), [1.0, 1.4])
    with pytest.raises(ValueError, match="a_wy"):
        vector_total(0.1, -0.1, 0.1)
    with pytest.raises(ValueError, match="kz"):
        vector_total(0.1, 0.1, 0.1, kz=-1.0)


@pytest.mark.parametrize("a_w, reaction", [
    (0.0, "not uncomfortable"), (0.3149, "not uncomfortable"),
    (0.315, "a little uncomfortable"), (0.5, "a little uncomfortable"),
    (0.63, "fairly uncomfortable"), (0.99, "fairly uncomfortable"),
    (1.0, "uncomfortable"), (1.59, "uncomfortable"),
    (1.6, "very uncomfortable"), (2.49, "very uncomfortable"),
    (2.5, "extremely uncomfortable"), (10.0, "extremely uncomfortable"),
])
def test_comfort_reaction(a_w, reaction):
    assert comfort_reaction(a_w) == reaction


def test_measure_validation():
    for bad in ([], [1.0, np.inf], [[1.0]]):
        with pytest.raises(ValueError, match="a_w"):
            weighted_rms(bad)
    with pytest.raises(ValueError, match="fs"):
        vdv([1.0, 2.0], -1.0)
    with pytest.raises(ValueError, match="identically zero"):
        crest_factor(np.zeros(10))
    with pytest.raises(ValueError, match="a_w"):
        comfort_reaction(-0.1)
    with pytest.raises(ValueError, match="a_w"):
        comfort_reaction(float("nan"))


# ---------------------------------------------------------------------------------------------
# frequency-domain equivalents
# ---------------------------------------------------------------------------------------------

def test_weighted_rms_from_psd_matches_time_domain():
    # white noise of variance sigma^2 at fs has a one-sided PSD sigma^2 / (fs / 2)
    fs, sigma = 2000.0, 1.3
    rng = np.random.default_rng(0)
    x = sigma * rng.standard_normal(int(200 * fs))
    f = np.linspace(0.0, 80.0 * 4, 64001)  # the weighting is negligible far above 100 Hz
    f = np.concatenate([f, np.linspace(f[-1] + 0.1, fs / 2, 2000)])
    psd = np.full_like(f, sigma ** 2 / (fs / 2))
    assert comfort.rms_from_psd(f, psd) == pytest.approx(sigma, rel=1e-9)
    for name in ("Wk", "Wd", "We"):
        freq_domain = weighted_rms_from_psd(f, psd, name)
        time_domain = weighted_rms(weight_signal(name, x, fs)[int(10 * fs):])
        assert time_domain == pytest.approx(freq_domain, rel=0.02)


def test_weighted_rms_from_psd_narrow_band():
    # a narrow band around f0 of power P gives |W(f0)| sqrt(P)
    f = np.linspace(4.9, 5.1, 2001)
    psd = np.full_like(f, 0.5 / 0.2)
    assert weighted_rms_from_psd(f, psd, "Wk") == pytest.approx(
        weighting_magnitude("Wk", 5.0) * math.sqrt(0.5), rel=1e-4)
    with pytest.raises(ValueError, match="strictly increasing"):
        weighted_rms_from_psd(f[::-1], psd, "Wk")
    with pytest.raises(ValueError, match="psd must be >= 0"):
        weighted_rms_from_psd(f, -psd, "Wk")
    with pytest.raises(ValueError, match="shape"):
        weighted_rms_from_psd(f, psd[:-1], "Wk")


def test_comfort_measures_bundle():
    fs = 1000.0
    t = np.arange(int(12 * fs)) / fs
    x = np.sin(2 * np.pi * 6.3 * t)
    m = comfort.comfort_measures("Wk", x, fs, discard_s=4.0)
    assert set(m) == {"rms", "mtvv", "vdv", "crest_factor", "duration_s"}
    assert m["duration_s"] == pytest.approx(8.0)
    assert m["rms"] == pytest.approx(weighting_magnitude("Wk", 6.3) / math.sqrt(2), rel=3e-3)
    assert m["mtvv"] >= m["rms"]
    with pytest.raises(ValueError, match="discard_s"):
        comfort.comfort_measures("Wk", x, fs, discard_s=11.5)
