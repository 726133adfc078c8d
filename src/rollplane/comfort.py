"""Ride comfort after ISO 2631-1:1997: frequency weightings and the measures of a run.

ROADS.md section 4. The frequency weightings Wk (vertical, seat), Wd (lateral, seat) and We
(rotational) are products of the analogue prototypes of ISO 2631-1:1997 (Annex A), with
``s = j 2 pi f`` and ``omega_i = 2 pi f_i``:

* band limiting: high pass ``s^2 / (s^2 + s omega_1 / Q_1 + omega_1^2)`` times low pass
  ``omega_2^2 / (s^2 + s omega_2 / Q_1 + omega_2^2)``, ``Q_1 = 1/sqrt(2)``;
* acceleration-velocity transition ``(1 + s/omega_3) / (1 + s/(Q_4 omega_4) + s^2/omega_4^2)``;
* upward step (Wk only) ``(s^2 + s omega_5/Q_5 + omega_5^2) / (s^2 + s omega_6/Q_6 + omega_6^2)``.

The analogue responses are exact (:func:`weighting_response`); the digital filters
(:func:`weighting_filter`) are their bilinear transforms, whose accuracy is documented there.

Measures of a frequency-weighted time signal ``a_w(t)`` sampled at ``fs``: RMS
(:func:`weighted_rms`), maximum transient vibration value MTVV (:func:`running_rms_max`, 1 s
linear running RMS), vibration dose value VDV (:func:`vdv`), crest factor (:func:`crest_factor`),
the vector total (:func:`vector_total`) and the comfort reaction (:func:`comfort_reaction`);
frequency-domain equivalents from a one-sided PSD (:func:`weighted_rms_from_psd`,
:func:`rms_from_psd`) and the estimated VDV (:func:`estimated_vdv`).

All functions are pure; bad input raises ``ValueError`` naming the argument. Units: frequencies
[Hz], sampling rate [Hz], translational accelerations [m/s^2] (rotational ones [rad/s^2] with
We, the measures then carry rad instead of m).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Real

import numpy as np
from scipy import signal as _signal
from scipy.integrate import trapezoid as _trapezoid

__all__ = [
    "WeightingParameters",
    "WEIGHTINGS",
    "COMFORT_THRESHOLDS",
    "weighting_response",
    "weighting_magnitude",
    "weighting_zpk",
    "weighting_filter",
    "weight_signal",
    "weighted_rms",
    "running_rms_max",
    "vdv",
    "crest_factor",
    "vector_total",
    "comfort_reaction",
    "rms_from_psd",
    "weighted_rms_from_psd",
    "estimated_vdv",
    "comfort_measures",
]

Q1 = 1.0 / math.sqrt(2.0)


@dataclass(frozen=True)
class WeightingParameters:
    """Parameters of one ISO 2631-1:1997 frequency weighting (ROADS.md section 4).

    Attributes
    ----------
    f1, f2 : float
        Band-limiting high-pass and low-pass corner frequencies [Hz].
    f3, f4 : float
        Acceleration-velocity transition frequencies [Hz].
    q4 : float
        Quality factor of the transition's denominator [-].
    f5, f6 : float or None
        Upward-step numerator and denominator frequencies [Hz] (None: no step).
    q5, q6 : float or None
        Upward-step quality factors [-].
    """

    f1: float
    f2: float
    f3: float
    f4: float
    q4: float
    f5: float | None = None
    q5: float | None = None
    f6: float | None = None
    q6: float | None = None


#: The weightings of ROADS.md section 4 (ISO 2631-1:1997, Annex A).
WEIGHTINGS: dict[str, WeightingParameters] = {
    "Wk": WeightingParameters(0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
    "Wd": WeightingParameters(0.4, 100.0, 2.0, 2.0, 0.63),
    "We": WeightingParameters(0.4, 100.0, 1.0, 1.0, 0.63),
}

#: Lower limits of the comfort reactions [m/s^2] (ROADS.md section 4, made non-overlapping).
COMFORT_THRESHOLDS: tuple[tuple[float, str], ...] = (
    (0.0, "not uncomfortable"),
    (0.315, "a little uncomfortable"),
    (0.63, "fairly uncomfortable"),
    (1.0, "uncomfortable"),
    (1.6, "very uncomfortable"),
    (2.5, "extremely uncomfortable"),
)


# --------------------------------------------------------------------------------------------
# validation helpers
# --------------------------------------------------------------------------------------------

def _params(name):
    if isinstance(name, str):
        for key, value in WEIGHTINGS.items():
            if key.lower() == name.strip().lower():
                return value
    raise ValueError(f"name must be one of {list(WEIGHTINGS)}, got {name!r}")


def _scalar(argname, value, minimum=None, strict=False):
    if isinstance(value, bool) or not isinstance(value, (Real, np.floating, np.integer)):
        raise ValueError(f"{argname} must be a finite real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{argname} must be finite, got {value!r}")
    if minimum is not None:
        if strict and value <= minimum:
            raise ValueError(f"{argname} must be > {minimum}, got {value!r}")
        if not strict and value < minimum:
            raise ValueError(f"{argname} must be >= {minimum}, got {value!r}")
    return value


def _array(argname, value):
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{argname} must be an array of real numbers: {exc}") from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{argname} must be finite everywhere")
    return arr


def _series(argname, value):
    arr = _array(argname, value)
    if arr.ndim != 1 or arr.size == 0:
        raise ValueError(f"{argname} must be a non-empty 1-D array, got shape {arr.shape}")
    return arr


def _fs(fs):
    return _scalar("fs", fs, 0.0, strict=True)


# --------------------------------------------------------------------------------------------
# weightings
# --------------------------------------------------------------------------------------------

def weighting_response(name, f):
    """Complex frequency response of an ISO 2631-1 weighting, analogue prototype [-].

    ROADS.md section 4 / ISO 2631-1:1997 Annex A: the product of band limiting, the
    acceleration-velocity transition and (Wk) the upward step, at ``s = j 2 pi f``.

    Parameters
    ----------
    name : str
        ``'Wk'``, ``'Wd'`` or ``'We'`` (case-insensitive).
    f : array_like
        Frequency [Hz] (negative values give the complex conjugate; 0 gives 0).

    Returns
    -------
    ndarray of complex
        ``W(j 2 pi f)``, the shape of ``f``.
    """
    p = _params(name)
    f = _array("f", f)
    s = 2j * np.pi * f
    w1, w2, w3, w4 = (2.0 * np.pi * x for x in (p.f1, p.f2, p.f3, p.f4))
    h = s ** 2 / (s ** 2 + s * w1 / Q1 + w1 ** 2)
    h = h * w2 ** 2 / (s ** 2 + s * w2 / Q1 + w2 ** 2)
    h = h * (1.0 + s / w3) / (1.0 + s / (p.q4 * w4) + s ** 2 / w4 ** 2)
    if p.f5 is not None:
        w5, w6 = 2.0 * np.pi * p.f5, 2.0 * np.pi * p.f6
        h = h * (s ** 2 + s * w5 / p.q5 + w5 ** 2) / (s ** 2 + s * w6 / p.q6 + w6 ** 2)
    return h


def weighting_magnitude(name, f):
    """Magnitude ``|W(f)|`` of an ISO 2631-1 weighting, analogue prototype [-].

    ROADS.md section 4; e.g. ``|Wk(5 Hz)| = 1.039`` (the standard's one-third-octave values
    are reproduced to 0.5 % from 1 to 80 Hz).

    Parameters
    ----------
    name : str
        ``'Wk'``, ``'Wd'`` or ``'We'``.
    f : array_like
        Frequency [Hz].

    Returns
    -------
    ndarray
        ``|W|``, the shape of ``f``.
    """
    return np.abs(weighting_response(name, f))


def weighting_zpk(name):
    """Analogue zeros, poles and gain of a weighting in ``s`` [rad/s] (ROADS.md section 4).

    Parameters
    ----------
    name : str
        ``'Wk'``, ``'Wd'`` or ``'We'``.

    Returns
    -------
    z, p : ndarray of complex
        Zeros and poles [rad/s].
    k : float
        Gain, such that ``W(s) = k prod(s - z) / prod(s - p)``.
    """
    par = _params(name)
    w1, w2, w3, w4 = (2.0 * np.pi * x for x in (par.f1, par.f2, par.f3, par.f4))
    zeros = [0.0, 0.0, -w3]
    poles = list(np.roots([1.0, w1 / Q1, w1 ** 2]))
    poles += list(np.roots([1.0, w2 / Q1, w2 ** 2]))
    poles += list(np.roots([1.0, w4 / par.q4, w4 ** 2]))
    gain = w2 ** 2 * w4 ** 2 / w3
    if par.f5 is not None:
        w5, w6 = 2.0 * np.pi * par.f5, 2.0 * np.pi * par.f6
        zeros += list(np.roots([1.0, w5 / par.q5, w5 ** 2]))
        poles += list(np.roots([1.0, w6 / par.q6, w6 ** 2]))
    return np.asarray(zeros, dtype=complex), np.asarray(poles, dtype=complex), float(gain)


def weighting_filter(name, fs):
    """Digital ISO 2631-1 weighting filter: bilinear transform of the analogue prototype.

    ROADS.md section 4. The analogue zeros/poles (:func:`weighting_zpk`) are mapped by the
    bilinear transform ``s = 2 fs (z - 1)/(z + 1)`` without pre-warping, so the filter is exact
    at DC and its response at digital frequency ``f`` equals the analogue one at
    ``f_a = (fs/pi) tan(pi f / fs)`` (exactly, to rounding). The magnitude error is therefore
    about ``(tan(pi f/fs) / (pi f/fs))^m - 1`` with ``m = d ln|W| / d ln f`` the local log-log
    slope (about -1 above the transition, -2 to -3 around and above ``f2 = 100 Hz``).

    Largest relative deviation of ``|H_d|`` from ``|W|`` over ``0.1 Hz <= f <= f_max`` [%], Wk
    (Wd and We agree with these to 0.1 %, except at fs = 200 Hz: 0.8 / 1.5 / 3.3 / 25):

    ========  =======  =======  =======  =======  =============
    fs [Hz]   fs/20    fs/15    fs/10    fs/4     f_max = 80 Hz
    ========  =======  =======  =======  =======  =============
    200       0.25     0.9      3.1      25       (88, > fs/4)
    500       0.8      1.5      3.8      47       14
    1000      0.9      2.0      6.6      51       3.4
    2000      1.7      3.7      9.3      52       0.8
    4000      2.4      4.3      9.6      52       0.2
    ========  =======  =======  =======  =======  =============

    i.e. within 1 % up to about fs/20 (for fs <= 1 kHz; above, fs/20 reaches the 100 Hz band
    limit where the slope is steeper), 2 % up to about fs/15, but 3-10 % at fs/10 and 25-52 % at
    fs/4: frequency warping, which no bilinear design avoids (pre-warping would only move the
    error). For the ISO band up to 80 Hz within 1 % sample at ``fs >= 2 kHz``, or compute
    frequency-domain measures with :func:`weighted_rms_from_psd`, which uses the exact analogue
    response. (Vehicle accelerations have little content above ~30 Hz, where fs = 1 kHz is
    already within 1 %.)

    Parameters
    ----------
    name : str
        ``'Wk'``, ``'Wd'`` or ``'We'``.
    fs : float
        Sampling rate [Hz], > 0.

    Returns
    -------
    ndarray
        Second-order sections, shape ``(n_sections, 6)``, for ``scipy.signal.sosfilt``.
    """
    fs = _fs(fs)
    z, p, k = weighting_zpk(name)
    zd, pd, kd = _signal.bilinear_zpk(z, p, k, fs)
    return _signal.zpk2sos(zd, pd, kd)


def weight_signal(name, signal, fs):
    """Frequency-weight a sampled signal with an ISO 2631-1 weighting (ROADS.md section 4).

    Causal filtering (:func:`weighting_filter`, ``scipy.signal.sosfilt``) from rest, as a
    measuring instrument would: the output lags like the analogue filter's. Start the signal
    from equilibrium (or discard the first seconds: the 0.4 Hz high pass settles in ~3 s).

    Parameters
    ----------
    name : str
        ``'Wk'``, ``'Wd'`` or ``'We'``.
    signal : array_like
        1-D acceleration [m/s^2] (rotational [rad/s^2] for We), uniformly sampled.
    fs : float
        Sampling rate [Hz], > 0.

    Returns
    -------
    ndarray
        Weighted signal ``a_w`` [m/s^2] (or [rad/s^2]), same length.
    """
    x = _series("signal", signal)
    return _signal.sosfilt(weighting_filter(name, fs), x)


# --------------------------------------------------------------------------------------------
# measures of a (weighted) time signal
# --------------------------------------------------------------------------------------------

def weighted_rms(a_w):
    """RMS of a frequency-weighted acceleration, ``a_w = [(1/T) int a_w^2 dt]^(1/2)``.

    ISO 2631-1:1997 clause 6.1 (basic evaluation method), ROADS.md section 4.

    Parameters
    ----------
    a_w : array_like
        1-D weighted acceleration [m/s^2] (uniform sampling; the mean over samples is used).

    Returns
    -------
    float
        Weighted RMS [m/s^2].
    """
    a = _series("a_w", a_w)
    return float(np.sqrt(np.mean(a * a)))


def running_rms_max(a_w, fs, window_s=1.0):
    """Maximum transient vibration value MTVV: the largest running RMS [m/s^2].

    ISO 2631-1:1997 clause 6.3.1, ROADS.md section 4: linear integration over the window
    ``tau`` (1 s by the standard), ``a_w(t0) = [(1/tau) int_{t0-tau}^{t0} a_w^2 dt]^(1/2)``,
    evaluated at every sample once a full window is available; MTVV is its maximum.

    Parameters
    ----------
    a_w : array_like
        1-D weighted acceleration [m/s^2], at least one window long.
    fs : float
        Sampling rate [Hz], > 0.
    window_s : float
        Integration time ``tau`` [s] (1 s for the MTVV of ISO 2631-1), > 0; rounded to a whole
        number of samples (at least 1).

    Returns
    -------
    float
        MTVV [m/s^2].
    """
    a = _series("a_w", a_w)
    fs = _fs(fs)
    window_s = _scalar("window_s", window_s, 0.0, strict=True)
    n = max(1, int(round(window_s * fs)))
    if a.size < n:
        raise ValueError(f"a_w has {a.size} samples, fewer than one window_s = {window_s} s "
                         f"({n} samples at fs = {fs} Hz)")
    c = np.concatenate(([0.0], np.cumsum(a * a)))
    mean_sq = (c[n:] - c[:-n]) / n
    return float(np.sqrt(max(0.0, float(np.max(mean_sq)))))


def vdv(a_w, fs):
    """Vibration dose value ``VDV = [int a_w^4 dt]^(1/4)`` [m/s^1.75].

    ISO 2631-1:1997 clause 6.3.2, ROADS.md section 4; the integral is the sum of ``a_w^4 / fs``
    over the samples (duration ``T = N / fs``).

    Parameters
    ----------
    a_w : array_like
        1-D weighted acceleration [m/s^2].
    fs : float
        Sampling rate [Hz], > 0.

    Returns
    -------
    float
        VDV [m/s^1.75].
    """
    a = _series("a_w", a_w)
    fs = _fs(fs)
    a2 = a * a
    return float((np.sum(a2 * a2) / fs) ** 0.25)


def crest_factor(a_w):
    """Crest factor: peak ``|a_w|`` over RMS ``a_w`` [-] (ISO 2631-1:1997 clause 6.2).

    Parameters
    ----------
    a_w : array_like
        1-D weighted acceleration [m/s^2], not identically zero.

    Returns
    -------
    float
        Crest factor [-] (``sqrt(2)`` for a sine sampled at its peaks).
    """
    a = _series("a_w", a_w)
    rms = float(np.sqrt(np.mean(a * a)))
    if rms == 0.0:
        raise ValueError("a_w is identically zero: crest factor undefined")
    return float(np.max(np.abs(a)) / rms)


def vector_total(a_wx, a_wy, a_wz, kx=1.4, ky=1.4, kz=1.0):
    """Vibration total value ``a_v = (kx^2 a_wx^2 + ky^2 a_wy^2 + kz^2 a_wz^2)^(1/2)``.

    ISO 2631-1:1997 clause 6.5, ROADS.md section 4. The default factors are those ROADS.md
    names (1.4 for the horizontal axes at the seat, 1.0 vertical), which are the standard's
    factors for the health evaluation (clause 7.2); its comfort evaluation (clause 8.2) uses
    1.0 for all three translational seat axes - pass ``kx=ky=1.0`` for that. The rotational axes
    are reported separately (ROADS.md section 4), not included here.

    Parameters
    ----------
    a_wx, a_wy, a_wz : float or array_like
        Weighted RMS (or other like measures) per axis [m/s^2], >= 0 (broadcast together).
    kx, ky, kz : float
        Multiplying factors [-], >= 0.

    Returns
    -------
    float or ndarray
        Vector total [m/s^2].
    """
    values = []
    for argname, v in (("a_wx", a_wx), ("a_wy", a_wy), ("a_wz", a_wz)):
        arr = _array(argname, v)
        if np.any(arr < 0.0):
            raise ValueError(f"{argname} must be >= 0 (an RMS value) [m/s^2]")
        values.append(arr)
    factors = [_scalar(n, k, 0.0) for n, k in (("kx", kx), ("ky", ky), ("kz", kz))]
    total = np.sqrt(sum((k * v) ** 2 for k, v in zip(factors, values)))
    return float(total) if total.ndim == 0 else total


def comfort_reaction(a_w):
    """Likely comfort reaction to an overall weighted acceleration (ROADS.md section 4).

    ISO 2631-1:1997 Annex C gives overlapping bands (< 0.315 not uncomfortable, 0.315-0.63 a
    little, 0.5-1 fairly, 0.8-1.6 uncomfortable, 1.25-2.5 very, > 2 extremely uncomfortable).
    To return one answer this function uses the non-overlapping lower limits 0.315, 0.63, 1.0,
    1.6 and 2.5 m/s^2 (:data:`COMFORT_THRESHOLDS`), each value belonging to the band it starts:

    ======================  ==========================
    ``a_w`` [m/s^2]         reaction
    ======================  ==========================
    < 0.315                 not uncomfortable
    0.315 to < 0.63         a little uncomfortable
    0.63 to < 1.0           fairly uncomfortable
    1.0 to < 1.6            uncomfortable
    1.6 to < 2.5            very uncomfortable
    >= 2.5                  extremely uncomfortable
    ======================  ==========================

    Parameters
    ----------
    a_w : float
        Overall weighted acceleration (e.g. the vector total) [m/s^2], >= 0.

    Returns
    -------
    str
        The reaction.
    """
    a = _scalar("a_w", a_w, 0.0)
    reaction = COMFORT_THRESHOLDS[0][1]
    for limit, label in COMFORT_THRESHOLDS:
        if a >= limit:
            reaction = label
    return reaction


# --------------------------------------------------------------------------------------------
# frequency-domain equivalents
# --------------------------------------------------------------------------------------------

def _psd_pair(f, psd):
    f = _series("f", f)
    psd = _series("psd", psd)
    if psd.shape != f.shape:
        raise ValueError(f"psd must have the shape of f {f.shape}, got {psd.shape}")
    if f.size < 2:
        raise ValueError("f must have at least 2 frequencies")
    if np.any(f < 0.0):
        raise ValueError("f must be >= 0 [Hz]")
    if np.any(np.diff(f) <= 0.0):
        raise ValueError("f must be strictly increasing [Hz]")
    if np.any(psd < 0.0):
        raise ValueError("psd must be >= 0 (a one-sided PSD)")
    return f, psd


def rms_from_psd(f, psd):
    """RMS from a one-sided PSD: ``(int S(f) df)^(1/2)`` (trapezoidal rule).

    ROADS.md section 6 (the frequency-domain route).

    Parameters
    ----------
    f : array_like
        Frequencies [Hz], >= 0, strictly increasing.
    psd : array_like
        One-sided PSD at ``f`` [(m/s^2)^2/Hz] (any unit^2/Hz).

    Returns
    -------
    float
        RMS [m/s^2] (the unit of the PSD's square root times Hz^(1/2)).
    """
    f, psd = _psd_pair(f, psd)
    return float(np.sqrt(_trapezoid(psd, f)))


def weighted_rms_from_psd(f, psd, name):
    """Weighted RMS from a one-sided acceleration PSD: ``(int |W(f)|^2 S(f) df)^(1/2)``.

    ISO 2631-1:1997 weighting applied in the frequency domain (ROADS.md sections 4 and 6), with
    the exact analogue magnitude (:func:`weighting_magnitude`); trapezoidal rule over ``f``.

    Parameters
    ----------
    f : array_like
        Frequencies [Hz], >= 0, strictly increasing (resolve the weighting and the response:
        e.g. 0.1-100 Hz at <= 0.05 Hz spacing).
    psd : array_like
        One-sided acceleration PSD at ``f`` [(m/s^2)^2/Hz] ([(rad/s^2)^2/Hz] for We).
    name : str
        ``'Wk'``, ``'Wd'`` or ``'We'``.

    Returns
    -------
    float
        Weighted RMS [m/s^2] (or [rad/s^2]).
    """
    f, psd = _psd_pair(f, psd)
    w2 = weighting_magnitude(name, f) ** 2
    return float(np.sqrt(_trapezoid(w2 * psd, f)))


def estimated_vdv(a_w, duration_s):
    """Estimated vibration dose value ``eVDV = 1.4 a_w T^(1/4)`` [m/s^1.75].

    ISO 2631-1:1997 (the estimated VDV; meaningful for crest factors below about 6), useful with
    :func:`weighted_rms_from_psd` for the frequency-domain route.

    Parameters
    ----------
    a_w : float
        Weighted RMS [m/s^2], >= 0.
    duration_s : float
        Exposure duration ``T`` [s], > 0.

    Returns
    -------
    float
        eVDV [m/s^1.75].
    """
    a = _scalar("a_w", a_w, 0.0)
    t = _scalar("duration_s", duration_s, 0.0, strict=True)
    return 1.4 * a * t ** 0.25


def comfort_measures(name, signal, fs, discard_s):
    """Weight a signal and return its ISO 2631-1 measures (ROADS.md section 4).

    The whole signal is filtered (:func:`weight_signal`); the first ``discard_s`` seconds (e.g.
    the road's lead-in) are then dropped before the measures are taken.

    Parameters
    ----------
    name : str
        ``'Wk'``, ``'Wd'`` or ``'We'``.
    signal : array_like
        1-D unweighted acceleration [m/s^2] ([rad/s^2] for We).
    fs : float
        Sampling rate [Hz], > 0.
    discard_s : float
        Time dropped at the start [s], >= 0; at least 1 s of signal must remain.

    Returns
    -------
    dict
        ``rms`` [m/s^2], ``mtvv`` [m/s^2], ``vdv`` [m/s^1.75], ``crest_factor`` [-] (NaN for a
        zero signal), ``duration_s`` [s] of the evaluated part.
    """
    x = _series("signal", signal)
    fs = _fs(fs)
    discard_s = _scalar("discard_s", discard_s, 0.0)
    a_w = weight_signal(name, x, fs)[int(round(discard_s * fs)):]
    if a_w.size < max(1, int(round(fs))):
        raise ValueError(f"signal: less than 1 s remains after discard_s = {discard_s} s")
    rms = weighted_rms(a_w)
    return {
        "rms": rms,
        "mtvv": running_rms_max(a_w, fs),
        "vdv": vdv(a_w, fs),
        "crest_factor": crest_factor(a_w) if rms > 0.0 else float("nan"),
        "duration_s": a_w.size / fs,
    }
