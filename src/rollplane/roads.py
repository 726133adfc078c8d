"""Random road roughness after ISO 8608 and its two-track realisations (ROADS.md sections 1-3).

PSD form used throughout
------------------------
The code works with the **one-sided displacement PSD in spatial frequency** ``n`` [cycles/m]:

    G_d(n) = G_d(n0) (n / n0)^(-w)      [m^3],   n0 = 0.1 cycles/m, waviness w = 2 by default,

restricted to the band ``n_min <= n <= n_max`` (default 0.011..2.83 cycles/m, nothing outside it).
One-sided means that the variance of one track is the integral of ``G_d`` over the band
(ROADS.md section 1); for class C, w = 2, the default band gives ``sigma = 15.2 mm``.

Equivalent forms, for users who need them (not used internally):

* angular spatial frequency ``Omega = 2 pi n`` [rad/m]: ``Phi(Omega) = G_d(n) / (2 pi)`` [m^3/rad];
* temporal frequency ``f = V n`` [Hz] at speed ``V`` [m/s]: ``S(f) = G_d(f / V) / V`` [m^2/Hz]
  (see :func:`road_cross_spectrum`).

The left/right coherence (ROADS.md section 2) is a function of ``Omega`` [rad/m].

Realisations (ROADS.md section 3)
---------------------------------
:func:`generate_road` uses harmonic superposition. The band is cut into ``n_harmonics``
sub-bands of equal frequency ratio (logarithmic spacing); in each sub-band ``i`` one harmonic of
amplitude ``A_i = sqrt(2 P_i)``, with ``P_i`` the exact integral of ``G_d`` over the sub-band, is
placed at a frequency drawn uniformly inside the sub-band, with a uniform random phase. Hence the
variance of a track, ``sum A_i^2 / 2``, equals the band integral of ``G_d`` exactly.

The left track is ``z_L = sum_i A_i cos(2 pi n_i x + phi_i)``. The right track re-uses the left
track's phases for a coherent part and adds an incoherent part with independent phases (and its
own frequencies, drawn independently in the same sub-bands):

    z_R = sum_i A_i gamma_i cos(2 pi n_i x + phi_i) + sum_i A_i sqrt(1 - gamma_i^2) cos(2 pi n'_i x + psi_i),

with ``gamma_i^2`` the coherence model at ``Omega_i = 2 pi n_i``. The right track's power in each
sub-band is ``A_i^2 / 2`` again (it has the class PSD), its cross-spectrum with the left one is
``gamma_i G_d``, so the magnitude-squared coherence is ``gamma_i^2``. Giving the incoherent part its
own frequencies (rather than the left one's) lets a Welch estimate from one long realisation find
the model coherence even where a frequency bin holds only a harmonic or two: two sinusoids of one
frequency are always fully coherent. All random numbers come from
``numpy.random.default_rng(seed)`` in a fixed order (left frequencies, left phases, right
frequencies, right phases), always drawn whatever the coherence option, so the same seed gives the
same left track for every coherence option and the same profile bit for bit.

The profile fades in over the lead-in length ``L_in`` (10 m by default) with the C2 "smoother
step" window ``w(t) = t^3 (10 - 15 t + 6 t^2)``, ``t = x / L_in`` clipped to [0, 1]: elevation,
slope and slope rate are all zero at ``x = 0`` (the run starts from equilibrium on a level road)
and the window joins the full profile smoothly at ``x = L_in``. Before ``x = 0`` the road is level
(zero). The slope includes the window's derivative.

Measured profiles are read and written as CSV with the columns ``x_m, z_L_m, z_R_m``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from numbers import Integral, Real
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits
import pandas as pd

from .results import write_atomic

__all__ = [
    "ISO8608_CLASSES",
    "ISO8608_N0",
    "DEFAULT_BAND",
    "COHERENCE_PRESETS",
    "PROFILE_COLUMNS",
    "gd_n0_of",
    "classify_gd_n0",
    "displacement_psd",
    "band_power",
    "class_variance",
    "coherence",
    "road_cross_spectrum",
    "RoadSpec",
    "RandomRoad",
    "generate_road",
    "read_profile_csv",
    "write_profile_csv",
]

#: ISO 8608 road classes: geometric mean of ``G_d(n0)`` [m^3] (ROADS.md section 1).
ISO8608_CLASSES: dict[str, float] = {
    "A": 16e-6,
    "B": 64e-6,
    "C": 256e-6,
    "D": 1024e-6,
    "E": 4096e-6,
    "F": 16384e-6,
    "G": 65536e-6,
    "H": 262144e-6,
}

#: Reference spatial frequency ``n0`` [cycles/m] (ROADS.md section 1).
ISO8608_N0 = 0.1

#: Default band ``(n_min, n_max)`` [cycles/m] (ROADS.md section 1).
DEFAULT_BAND = (0.011, 2.83)

#: Coherence presets ``(Omega_p [rad/m], p [-], a [-])`` per class (ROADS.md section 2);
#: classes F-H use E's.
COHERENCE_PRESETS: dict[str, tuple[float, float, float]] = {
    "A": (8.5, 3.5, 1.0),
    "B": (5.3, 2.2, 1.0),
    "C": (3.0, 1.3, 1.0),
    "D": (1.6, 0.8, 1.0),
    "E": (0.8, 0.5, 1.0),
    "F": (0.8, 0.5, 1.0),
    "G": (0.8, 0.5, 1.0),
    "H": (0.8, 0.5, 1.0),
}

#: Column names of a profile table / CSV file: position, left and right elevation [m].
PROFILE_COLUMNS = ("x_m", "z_L_m", "z_R_m")

_SPECIAL_COHERENCE = ("correlated", "independent")

# Size of the (points x harmonics) blocks evaluated at once [elements].
_BLOCK_ELEMENTS = 1 << 21


# --------------------------------------------------------------------------------------------
# validation helpers
# --------------------------------------------------------------------------------------------

def _real(name, value):
    """A finite real scalar as float, or ValueError naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, (Real, np.floating, np.integer)):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return value


def _positive(name, value):
    value = _real(name, value)
    if value <= 0.0:
        raise ValueError(f"{name} must be > 0, got {value!r}")
    return value


def _non_negative(name, value):
    value = _real(name, value)
    if value < 0.0:
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    return value


def _finite_array(name, value):
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be an array of real numbers: {exc}") from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite everywhere")
    return arr


def _band(n_min, n_max):
    n_min = _positive("n_min", n_min)
    n_max = _positive("n_max", n_max)
    if not n_min < n_max:
        raise ValueError(f"band must have n_min < n_max, got n_min={n_min!r}, n_max={n_max!r}")
    return n_min, n_max


def _waviness(value):
    return _positive("waviness", value)


# --------------------------------------------------------------------------------------------
# ISO 8608 PSD (ROADS.md section 1)
# --------------------------------------------------------------------------------------------

def gd_n0_of(road_class_or_gd):
    """``G_d(n0)`` [m^3] of an ISO 8608 class letter, or a value passed through (validated).

    Parameters
    ----------
    road_class_or_gd : str or float
        Class letter ``'A'``..``'H'`` (case-insensitive), or ``G_d(n0)`` itself [m^3], > 0.

    Returns
    -------
    float
        ``G_d(n0)`` [m^3] (ROADS.md section 1).
    """
    if isinstance(road_class_or_gd, str):
        key = road_class_or_gd.strip().upper()
        if key not in ISO8608_CLASSES:
            raise ValueError(f"road_class must be one of {sorted(ISO8608_CLASSES)}, "
                             f"got {road_class_or_gd!r}")
        return ISO8608_CLASSES[key]
    return _positive("gd_n0", road_class_or_gd)


def classify_gd_n0(gd_n0):
    """ISO 8608 class letter of a ``G_d(n0)`` value.

    Class limits are the geometric means of neighbouring class values (a factor 2 around each
    class value): A below 32e-6 m^3, B in [32e-6, 128e-6), ..., H from 131072e-6 m^3 up.

    Parameters
    ----------
    gd_n0 : float
        ``G_d(n0)`` [m^3], > 0.

    Returns
    -------
    str
        The class letter (ROADS.md section 1).
    """
    gd_n0 = _positive("gd_n0", gd_n0)
    letters = list(ISO8608_CLASSES)
    for letter in letters[:-1]:
        if gd_n0 < 2.0 * ISO8608_CLASSES[letter]:
            return letter
    return letters[-1]


def displacement_psd(n, gd_n0, waviness=2.0, n0=ISO8608_N0, *, band=None):
    """One-sided ISO 8608 displacement PSD ``G_d(n) = G_d(n0) (n/n0)^(-w)`` [m^3].

    ROADS.md section 1. One-sided in spatial frequency ``n`` [cycles/m]: the variance of the
    profile is the integral of ``G_d`` over ``n``.

    Parameters
    ----------
    n : array_like
        Spatial frequency [cycles/m]. Must be > 0 unless ``band`` is given (then the PSD is 0
        outside the band, including at ``n <= 0``).
    gd_n0 : float or str
        ``G_d(n0)`` [m^3], or an ISO 8608 class letter ``'A'``..``'H'``.
    waviness : float
        Waviness ``w`` [-], > 0 (2 by default, ISO 8608).
    n0 : float
        Reference spatial frequency [cycles/m] (0.1 by default, ISO 8608).
    band : tuple of float, optional
        ``(n_min, n_max)`` [cycles/m]; if given, ``G_d = 0`` outside ``n_min <= n <= n_max``.

    Returns
    -------
    ndarray
        ``G_d(n)`` [m^3], the shape of ``n``.
    """
    n = _finite_array("n", n)
    gd = gd_n0_of(gd_n0)
    w = _waviness(waviness)
    n0 = _positive("n0", n0)
    if band is None:
        if np.any(n <= 0.0):
            raise ValueError("n must be > 0 [cycles/m] (or give band= to zero the PSD outside it)")
        return gd * (n / n0) ** (-w)
    n_min, n_max = _band(*band)
    inside = (n >= n_min) & (n <= n_max)
    out = np.zeros_like(n)
    out[inside] = gd * (n[inside] / n0) ** (-w)
    return out


def _powerlaw_integral(a, b, w, n0):
    """Integral of ``(n/n0)^(-w)`` over ``[a, b]`` [cycles/m], stable near ``w = 1``."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    u = 1.0 - w
    log_ratio = np.log(b / a)
    if u == 0.0:
        factor = log_ratio
    else:
        factor = np.expm1(u * log_ratio) / u
    return n0 ** w * a ** u * factor


def band_power(n_lo, n_hi, gd_n0, waviness=2.0, n0=ISO8608_N0):
    """Integral of ``G_d`` over ``[n_lo, n_hi]`` [m^2] (exact, closed form).

    ROADS.md section 1: with the one-sided convention this is the variance of the profile's
    content in that band.

    Parameters
    ----------
    n_lo, n_hi : array_like
        Band limits [cycles/m], ``0 < n_lo <= n_hi`` (broadcast together).
    gd_n0 : float or str
        ``G_d(n0)`` [m^3] or an ISO 8608 class letter.
    waviness : float
        Waviness ``w`` [-], > 0.
    n0 : float
        Reference spatial frequency [cycles/m].

    Returns
    -------
    ndarray or float
        Band power [m^2].
    """
    n_lo = _finite_array("n_lo", n_lo)
    n_hi = _finite_array("n_hi", n_hi)
    if np.any(n_lo <= 0.0):
        raise ValueError("n_lo must be > 0 [cycles/m]")
    if np.any(n_hi < n_lo):
        raise ValueError("n_hi must be >= n_lo [cycles/m]")
    gd = gd_n0_of(gd_n0)
    w = _waviness(waviness)
    n0 = _positive("n0", n0)
    out = gd * _powerlaw_integral(n_lo, n_hi, w, n0)
    return float(out) if out.ndim == 0 else out


def class_variance(gd_n0, waviness=2.0, n_min=DEFAULT_BAND[0], n_max=DEFAULT_BAND[1],
                   n0=ISO8608_N0):
    """Variance of one track: the integral of ``G_d`` over the band [m^2].

    ROADS.md section 1. For ``w = 2``: ``sigma^2 = G_d(n0) n0^2 (1/n_min - 1/n_max)``; class C over
    the default band gives ``sigma = 15.2 mm``.

    Parameters
    ----------
    gd_n0 : float or str
        ``G_d(n0)`` [m^3] or an ISO 8608 class letter ``'A'``..``'H'``.
    waviness : float
        Waviness ``w`` [-], > 0.
    n_min, n_max : float
        Band [cycles/m], ``0 < n_min < n_max``.
    n0 : float
        Reference spatial frequency [cycles/m].

    Returns
    -------
    float
        Variance [m^2].
    """
    n_min, n_max = _band(n_min, n_max)
    return float(band_power(n_min, n_max, gd_n0, waviness, n0))


# --------------------------------------------------------------------------------------------
# coherence (ROADS.md section 2)
# --------------------------------------------------------------------------------------------

def _coherence_params(preset_or_params):
    """Normalise a coherence option to ``'correlated'``, ``'independent'`` or a float triple."""
    if isinstance(preset_or_params, str):
        key = preset_or_params.strip()
        if key.lower() in _SPECIAL_COHERENCE:
            return key.lower()
        if key.upper() in COHERENCE_PRESETS:
            return COHERENCE_PRESETS[key.upper()]
        raise ValueError(
            "coherence must be a class letter 'A'..'H', 'correlated', 'independent' or a "
            f"tuple (Omega_p [rad/m], p, a), got {preset_or_params!r}")
    try:
        values = tuple(preset_or_params)
    except TypeError:
        raise ValueError(
            "coherence must be a class letter 'A'..'H', 'correlated', 'independent' or a "
            f"tuple (Omega_p [rad/m], p, a), got {preset_or_params!r}") from None
    if len(values) != 3:
        raise ValueError(f"coherence parameters must be (Omega_p, p, a), got {preset_or_params!r}")
    omega_p = _positive("coherence Omega_p", values[0])
    p = _non_negative("coherence p", values[1])
    a = _real("coherence a", values[2])
    return (omega_p, p, a)


def coherence(omega, track_width, preset_or_params, waviness=2.0):
    """Magnitude-squared coherence of the left and right tracks [-] (ROADS.md section 2).

    ``gamma^2(Omega) = [1 + (Omega b^a / Omega_p)^w]^(-p)``, with ``w`` the road's waviness.

    Parameters
    ----------
    omega : array_like
        Angular spatial frequency ``Omega = 2 pi n`` [rad/m], >= 0.
    track_width : float
        Track width ``b`` [m], > 0.
    preset_or_params : str or tuple
        ``'A'``..``'E'`` (class presets of ROADS.md section 2; ``'F'``..``'H'`` use E's),
        ``'correlated'`` (``gamma^2 = 1``: identical tracks, pure heave input), ``'independent'``
        (``gamma^2 = 0``), or a user's ``(Omega_p [rad/m] > 0, p [-] >= 0, a [-])``.
    waviness : float
        The exponent ``w`` [-] of the formula, the road's waviness (2 by default), > 0.

    Returns
    -------
    ndarray
        ``gamma^2`` in [0, 1], the shape of ``omega``.
    """
    omega = _finite_array("omega", omega)
    if np.any(omega < 0.0):
        raise ValueError("omega must be >= 0 [rad/m]")
    b = _positive("track_width", track_width)
    w = _waviness(waviness)
    params = _coherence_params(preset_or_params)
    if params == "correlated":
        return np.ones_like(omega)
    if params == "independent":
        return np.zeros_like(omega)
    omega_p, p, a = params
    return (1.0 + (omega * b ** a / omega_p) ** w) ** (-p)


# --------------------------------------------------------------------------------------------
# road specification and realisation (ROADS.md section 3)
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True, kw_only=True)
class RoadSpec:
    """Everything that defines one random two-track road (ROADS.md sections 1-3).

    All fields are keyword-only. Give exactly one of ``road_class`` and ``gd_n0``.

    Attributes
    ----------
    road_class : str, optional
        ISO 8608 class ``'A'``..``'H'`` (stored upper-case).
    gd_n0 : float, optional
        ``G_d(n0)`` [m^3], instead of a class.
    length_m : float
        Length of the road [m], > ``lead_in_m``; the profile is meant for ``0 <= x <= length_m``
        (it is defined beyond, see :class:`RandomRoad`).
    track_width_m : float
        Track width ``b`` [m] used in the coherence model, > 0.
    seed : int
        Seed of ``numpy.random.default_rng`` (>= 0); same seed, same profile bit for bit.
    waviness : float
        Waviness ``w`` [-] (default 2), > 0.
    n_min, n_max : float
        Band [cycles/m] (default 0.011, 2.83); no content outside it.
    coherence : str or tuple
        ``'class'`` (default: the preset of ``road_class``, or of the class that ``gd_n0`` falls
        in, see :func:`classify_gd_n0`), a class letter, ``'correlated'``, ``'independent'``, or a
        user's ``(Omega_p [rad/m], p, a)`` (see :func:`coherence`; its exponent ``w`` is this
        road's ``waviness``).
    lead_in_m : float
        Fade-in length [m] (default 10), >= 0; 0 disables the fade.
    n_harmonics : int
        Number of sub-bands / harmonics per track (default 1000), >= 1. The right track holds up
        to twice as many (coherent and incoherent parts). The frequency spacing at ``n`` is about
        ``n ln(n_max/n_min) / n_harmonics``; runs much longer than its inverse add no new
        statistical information at that frequency.
    """

    road_class: str | None = None
    gd_n0: float | None = None
    length_m: float
    track_width_m: float
    seed: int
    waviness: float = 2.0
    n_min: float = DEFAULT_BAND[0]
    n_max: float = DEFAULT_BAND[1]
    coherence: str | tuple = "class"
    lead_in_m: float = 10.0
    n_harmonics: int = 1000

    def __post_init__(self):
        if (self.road_class is None) == (self.gd_n0 is None):
            raise ValueError("give exactly one of road_class and gd_n0 "
                             f"(got road_class={self.road_class!r}, gd_n0={self.gd_n0!r})")
        if self.road_class is not None:
            if not isinstance(self.road_class, str):
                raise ValueError(f"road_class must be a letter 'A'..'H', got {self.road_class!r}")
            gd_n0_of(self.road_class)  # validates
            object.__setattr__(self, "road_class", self.road_class.strip().upper())
        else:
            object.__setattr__(self, "gd_n0", _positive("gd_n0", self.gd_n0))
        object.__setattr__(self, "waviness", _waviness(self.waviness))
        n_min, n_max = _band(self.n_min, self.n_max)
        object.__setattr__(self, "n_min", n_min)
        object.__setattr__(self, "n_max", n_max)
        length = _positive("length_m", self.length_m)
        object.__setattr__(self, "length_m", length)
        object.__setattr__(self, "track_width_m", _positive("track_width_m", self.track_width_m))
        lead_in = _non_negative("lead_in_m", self.lead_in_m)
        if lead_in >= length:
            raise ValueError(f"lead_in_m ({lead_in!r}) must be shorter than length_m ({length!r})")
        object.__setattr__(self, "lead_in_m", lead_in)
        if isinstance(self.seed, bool) or not isinstance(self.seed, Integral) or self.seed < 0:
            raise ValueError(f"seed must be an integer >= 0, got {self.seed!r}")
        object.__setattr__(self, "seed", int(self.seed))
        if (isinstance(self.n_harmonics, bool) or not isinstance(self.n_harmonics, Integral)
                or self.n_harmonics < 1):
            raise ValueError(f"n_harmonics must be an integer >= 1, got {self.n_harmonics!r}")
        object.__setattr__(self, "n_harmonics", int(self.n_harmonics))
        coh = self.coherence
        if isinstance(coh, str):
            key = coh.strip()
            if key.lower() == "class":
                coh = "class"
            else:
                _coherence_params(key)  # validates
                coh = key.lower() if key.lower() in _SPECIAL_COHERENCE else key.upper()
        else:
            coh = _coherence_params(coh)
        object.__setattr__(self, "coherence", coh)

    @property
    def gd_n0_value(self):
        """``G_d(n0)`` [m^3] of this road (from the class if one was given)."""
        return ISO8608_CLASSES[self.road_class] if self.road_class is not None else self.gd_n0

    @property
    def iso_class(self):
        """The ISO 8608 class letter (given, or the one ``gd_n0`` falls in)."""
        return self.road_class if self.road_class is not None else classify_gd_n0(self.gd_n0)

    @property
    def coherence_option(self):
        """The coherence option resolved: ``'correlated'``, ``'independent'`` or a float triple."""
        if self.coherence == "class":
            return COHERENCE_PRESETS[self.iso_class]
        return _coherence_params(self.coherence)

    def psd(self, n):
        """Band-limited ``G_d(n)`` [m^3] of this road at spatial frequency ``n`` [cycles/m]."""
        return displacement_psd(n, self.gd_n0_value, self.waviness, band=(self.n_min, self.n_max))

    def coherence_at(self, omega):
        """``gamma^2`` [-] of this road at angular spatial frequency ``omega`` [rad/m]."""
        return coherence(omega, self.track_width_m, self.coherence_option, self.waviness)

    def variance(self):
        """Variance of one track [m^2]: the band integral of ``G_d`` (ROADS.md section 1)."""
        return class_variance(self.gd_n0_value, self.waviness, self.n_min, self.n_max)


def road_cross_spectrum(spec, f, speed_m_s):
    """2x2 one-sided cross-spectral matrix of the road inputs in time [m^2/Hz].

    ROADS.md section 6 (built from sections 1-2): at speed ``V`` both wheels see the profile at
    ``x = V t``, so ``S_kk(f) = G_d(f/V) / V`` and ``S_LR(f) = S_RL(f) = gamma(Omega) G_d(f/V) / V``
    with ``Omega = 2 pi f / V`` and ``gamma = sqrt(gamma^2)`` (real: the tracks are compared at the
    same ``x``, the coherence model carries no phase). Zero outside the band ``V n_min..V n_max``.

    Parameters
    ----------
    spec : RoadSpec
        The road.
    f : array_like
        Temporal frequency [Hz], >= 0.
    speed_m_s : float
        Forward speed ``V`` [m/s], > 0.

    Returns
    -------
    ndarray
        Shape ``f.shape + (2, 2)``, index order (L, R) [m^2/Hz].
    """
    if not isinstance(spec, RoadSpec):
        raise ValueError(f"spec must be a RoadSpec, got {type(spec).__name__}")
    f = _finite_array("f", f)
    if np.any(f < 0.0):
        raise ValueError("f must be >= 0 [Hz]")
    v = _positive("speed_m_s", speed_m_s)
    n = f / v
    g = spec.psd(n) / v
    gamma = np.sqrt(spec.coherence_at(2.0 * np.pi * n))
    out = np.empty(f.shape + (2, 2))
    out[..., 0, 0] = g
    out[..., 1, 1] = g
    out[..., 0, 1] = gamma * g
    out[..., 1, 0] = gamma * g
    return out


def _readonly(arr):
    arr = np.ascontiguousarray(arr, dtype=float)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class RandomRoad:
    """A realised two-track road: sums of cosines with a lead-in fade (ROADS.md section 3).

    ``z_k(x) = W(x) sum_i amp_k[i] cos(2 pi freq_k[i] x + phase_k[i])`` for ``k = L, R``, with
    ``W`` the lead-in window (see the module docstring). Made by :func:`generate_road`; the arrays
    are read-only.

    Attributes
    ----------
    left_freq, right_freq : ndarray
        Harmonic spatial frequencies [cycles/m].
    left_amp, right_amp : ndarray
        Harmonic amplitudes [m].
    left_phase, right_phase : ndarray
        Harmonic phases [rad].
    lead_in_m : float
        Fade-in length [m] (0: no fade).
    length_m : float
        Nominal length [m] (the range sampled by :meth:`sample`).
    spec : RoadSpec or None
        The specification it was generated from.
    """

    left_freq: np.ndarray
    left_amp: np.ndarray
    left_phase: np.ndarray
    right_freq: np.ndarray
    right_amp: np.ndarray
    right_phase: np.ndarray
    lead_in_m: float
    length_m: float
    spec: RoadSpec | None = None
    _k: tuple = field(init=False, repr=False)

    def __repr__(self):
        return (f"RandomRoad({self.left_freq.size} left / {self.right_freq.size} right harmonics, "
                f"length_m={self.length_m!r}, lead_in_m={self.lead_in_m!r}, spec={self.spec!r})")

    def __post_init__(self):
        for side in ("left", "right"):
            arrays = [np.asarray(getattr(self, f"{side}_{name}"), dtype=float)
                      for name in ("freq", "amp", "phase")]
            if any(a.ndim != 1 for a in arrays) or len({a.shape for a in arrays}) != 1:
                raise ValueError(f"{side}_freq, {side}_amp and {side}_phase must be 1-D arrays "
                                 "of one length")
            for name, a in zip(("freq", "amp", "phase"), arrays):
                if not np.all(np.isfinite(a)):
                    raise ValueError(f"{side}_{name} must be finite")
                object.__setattr__(self, f"{side}_{name}", _readonly(a))
        lead_in = _non_negative("lead_in_m", self.lead_in_m)
        object.__setattr__(self, "lead_in_m", lead_in)
        object.__setattr__(self, "length_m", _positive("length_m", self.length_m))
        object.__setattr__(self, "_k", (_readonly(2.0 * np.pi * self.left_freq),
                                        _readonly(2.0 * np.pi * self.right_freq)))

    # -- lead-in window ------------------------------------------------------------------------
    def window(self, x):
        """Lead-in window ``W(x)`` [-] and its derivative ``dW/dx`` [1/m].

        ``W = t^3 (10 - 15 t + 6 t^2)``, ``t = clip(x / lead_in_m, 0, 1)``; ``W = 1`` everywhere
        if ``lead_in_m = 0``.

        Parameters
        ----------
        x : array_like
            Position along the road [m].
        """
        x = _finite_array("x", x)
        if self.lead_in_m == 0.0:
            return np.ones_like(x), np.zeros_like(x)
        t = np.clip(x / self.lead_in_m, 0.0, 1.0)
        w = t ** 3 * (10.0 + t * (-15.0 + 6.0 * t))
        dw = 30.0 * t ** 2 * (1.0 - t) ** 2 / self.lead_in_m
        return w, dw

    # -- evaluation ----------------------------------------------------------------------------
    @staticmethod
    def _sum(x, k, amp, phase, derivative):
        """``sum amp cos(k x + phase)`` (or its x-derivative) at the points of 1-D ``x``."""
        out = np.empty(x.shape)
        if k.size == 0:
            out[:] = 0.0
            return out
        weights = -amp * k if derivative else amp
        trig = np.sin if derivative else np.cos
        step = max(1, _BLOCK_ELEMENTS // k.size)
        for start in range(0, x.size, step):
            arg = np.multiply.outer(x[start:start + step], k)
            arg += phase
            trig(arg, out=arg)
            out[start:start + step] = arg @ weights
        return out

    def _raw(self, x, derivative):
        kl, kr = self._k
        return (self._sum(x, kl, self.left_amp, self.left_phase, derivative),
                self._sum(x, kr, self.right_amp, self.right_phase, derivative))

    def elevation(self, x):
        """Elevation of the left and right tracks at positions ``x``.

        Parameters
        ----------
        x : array_like
            Position along the road [m] (any shape; before 0 the road is level if there is a
            lead-in).

        Returns
        -------
        z_L, z_R : ndarray
            Elevations [m], the shape of ``x``.
        """
        x = _finite_array("x", x)
        flat = x.ravel()
        w, _ = self.window(flat)
        zl, zr = self._raw(flat, derivative=False)
        return (w * zl).reshape(x.shape), (w * zr).reshape(x.shape)

    def slope(self, x):
        """Slope ``dz/dx`` [-] of the left and right tracks at ``x`` (analytic).

        ``d(W S)/dx = W' S + W S'`` with ``S`` the sum of cosines and ``W`` the lead-in window.

        Parameters
        ----------
        x : array_like
            Position along the road [m] (any shape).

        Returns
        -------
        dz_L, dz_R : ndarray
            Slopes [-], the shape of ``x``.
        """
        x = _finite_array("x", x)
        flat = x.ravel()
        w, dw = self.window(flat)
        zl, zr = self._raw(flat, derivative=False) if self.lead_in_m > 0 else (0.0, 0.0)
        sl, sr = self._raw(flat, derivative=True)
        return (dw * zl + w * sl).reshape(x.shape), (dw * zr + w * sr).reshape(x.shape)

    def time_input(self, t, speed_m_s):
        """Road inputs under the wheels at times ``t`` for a constant speed (ROADS.md section 3).

        Both wheels of the axle see the profile at the same ``x = V t``.

        Parameters
        ----------
        t : array_like
            Time [s].
        speed_m_s : float
            Forward speed ``V`` [m/s], > 0.

        Returns
        -------
        z_L, z_R, zdot_L, zdot_R : ndarray
            Elevations [m] and their time derivatives ``V dz/dx`` [m/s], the shape of ``t``.
        """
        v = _positive("speed_m_s", speed_m_s)
        x = v * _finite_array("t", t)
        zl, zr = self.elevation(x)
        sl, sr = self.slope(x)
        return zl, zr, v * sl, v * sr

    def to_input(self, dx=0.05):
        """This road as the model's arbitrary-profile input (:class:`rollplane.inputs.RoadProfile`).

        Sampled every ``dx`` [m] with the analytic slopes, which the model interpolates by cubic
        Hermite (so the tire damper sees a continuous road velocity).
        """
        from .inputs import RoadProfile

        table = self.sample(dx, include_slope=True)
        return RoadProfile(table["x_m"].to_numpy(), table["z_L_m"].to_numpy(),
                           table["z_R_m"].to_numpy(), table["dzdx_L"].to_numpy(),
                           table["dzdx_R"].to_numpy())

    def sample(self, dx, include_slope=False):
        """The profile on the grid ``x = 0, dx, 2 dx, ... <= length_m`` as a table.

        The sums of cosines are evaluated blockwise as ``Re[sum_i c_i e^{i k_i x0} e^{i k_i j dx}]``
        (two small exact complex-exponential tables and one matrix product): much faster than
        :meth:`elevation` on long grids, equal to it to rounding (~1e-13 of the amplitude).

        Parameters
        ----------
        dx : float
            Sample spacing [m], > 0 and <= length_m.
        include_slope : bool
            Also return the slopes as columns ``dzdx_L, dzdx_R`` [-].

        Returns
        -------
        pandas.DataFrame
            Columns ``x_m, z_L_m, z_R_m`` [m] (and ``dzdx_L, dzdx_R`` [-]).
        """
        dx = _positive("dx", dx)
        if dx > self.length_m:
            raise ValueError(f"dx ({dx!r}) must be <= length_m ({self.length_m!r})")
        count = int(math.floor(self.length_m / dx * (1.0 + 1e-12))) + 1
        x = dx * np.arange(count)
        w, dw = self.window(x)
        kl, kr = self._k
        zl, sl = _grid_sum(count, dx, kl, self.left_amp, self.left_phase, include_slope)
        zr, sr = _grid_sum(count, dx, kr, self.right_amp, self.right_phase, include_slope)
        data = {"x_m": x, "z_L_m": w * zl, "z_R_m": w * zr}
        if include_slope:
            data["dzdx_L"] = dw * zl + w * sl
            data["dzdx_R"] = dw * zr + w * sr
        return pd.DataFrame(data)


def _grid_sum(count, dx, k, amp, phase, with_derivative):
    """``sum amp cos(k x + phase)`` (and derivative) on ``x = j dx``, ``j = 0..count-1``."""
    value = np.zeros(count)
    deriv = np.zeros(count) if with_derivative else None
    if k.size == 0:
        return value, deriv
    block = int(math.ceil(math.sqrt(count)))
    block = max(1, min(block, max(1, _BLOCK_ELEMENTS // k.size)))
    inner = np.exp(1j * np.multiply.outer(dx * np.arange(block), k))  # (block, N)
    n_blocks = -(-count // block)
    group = max(1, _BLOCK_ELEMENTS // k.size)
    coef = amp * np.exp(1j * phase)
    # one BLAS thread: a threaded complex matrix product rounds differently with the thread count,
    # and the road must be the same bit for bit in every process (a Dask worker runs one thread)
    with threadpool_limits(limits=1, user_api="blas"):
        _grid_blocks(value, deriv, inner, coef, k, dx, block, n_blocks, group, count,
                     with_derivative)
    return value, deriv


def _grid_blocks(value, deriv, inner, coef, k, dx, block, n_blocks, group, count,
                 with_derivative):
    """The block products of :func:`_grid_sum`, written into ``value`` / ``deriv``."""
    for g0 in range(0, n_blocks, group):
        starts = dx * block * np.arange(g0, min(n_blocks, g0 + group))
        outer = coef[:, None] * np.exp(1j * np.multiply.outer(k, starts))  # (N, nb)
        z = inner @ outer  # (block, nb): column b holds x = starts[b] + j dx
        i0 = g0 * block
        seg = z.T.ravel()[: max(0, min(count - i0, z.size))]
        value[i0:i0 + seg.size] = seg.real
        if with_derivative:
            d = (inner @ (outer * (1j * k)[:, None])).T.ravel()[: seg.size]
            deriv[i0:i0 + seg.size] = d.real


def generate_road(spec):
    """A seeded two-track realisation of ``spec`` by harmonic superposition (ROADS.md section 3).

    See the module docstring for the construction: logarithmic sub-bands with exact band power,
    random frequencies within them and random phases, the right track built from the left one's
    phases (coherent part, weight ``gamma``) and independent phases (incoherent part, weight
    ``sqrt(1 - gamma^2)``). Harmonics of zero amplitude are dropped, so with ``'correlated'``
    coherence the two tracks are identical and with ``'independent'`` they share nothing.

    Parameters
    ----------
    spec : RoadSpec
        The road.

    Returns
    -------
    RandomRoad
        Reproducible bit for bit for the same ``spec`` (same seed).
    """
    if not isinstance(spec, RoadSpec):
        raise ValueError(f"spec must be a RoadSpec, got {type(spec).__name__}")
    count = spec.n_harmonics
    rng = np.random.default_rng(spec.seed)
    u_left = rng.random(count)
    phi = rng.uniform(0.0, 2.0 * np.pi, count)
    u_right = rng.random(count)
    psi = rng.uniform(0.0, 2.0 * np.pi, count)

    edges = np.geomspace(spec.n_min, spec.n_max, count + 1)
    edges[0], edges[-1] = spec.n_min, spec.n_max
    width = np.diff(edges)
    n_left = edges[:-1] + u_left * width
    n_right = edges[:-1] + u_right * width
    power = band_power(edges[:-1], edges[1:], spec.gd_n0_value, spec.waviness)
    amp = np.sqrt(2.0 * np.atleast_1d(power))

    gamma2 = np.clip(spec.coherence_at(2.0 * np.pi * n_left), 0.0, 1.0)
    amp_coherent = amp * np.sqrt(gamma2)
    amp_incoherent = amp * np.sqrt(1.0 - gamma2)
    keep_c = amp_coherent > 0.0
    keep_i = amp_incoherent > 0.0
    return RandomRoad(
        left_freq=n_left,
        left_amp=amp,
        left_phase=phi,
        right_freq=np.concatenate([n_left[keep_c], n_right[keep_i]]),
        right_amp=np.concatenate([amp_coherent[keep_c], amp_incoherent[keep_i]]),
        right_phase=np.concatenate([phi[keep_c], psi[keep_i]]),
        lead_in_m=spec.lead_in_m,
        length_m=spec.length_m,
        spec=spec,
    )


# --------------------------------------------------------------------------------------------
# measured profiles (ROADS.md section 3)
# --------------------------------------------------------------------------------------------

def validate_profile_frame(df, source):
    """Check and normalise a profile table; ``source`` names it in error messages."""
    if not isinstance(df, pd.DataFrame):
        raise ValueError(f"{source}: a pandas DataFrame is required, got {type(df).__name__}")
    columns = {str(c).strip(): c for c in df.columns}
    missing = [c for c in PROFILE_COLUMNS if c not in columns]
    if missing:
        raise ValueError(f"{source}: missing column(s) {missing}; "
                         f"required {list(PROFILE_COLUMNS)}, found {list(columns)}")
    if len(df) < 2:
        raise ValueError(f"{source}: at least 2 rows are required, got {len(df)}")
    out = {}
    for name in PROFILE_COLUMNS:
        raw = df[columns[name]]
        values = pd.to_numeric(raw, errors="coerce").to_numpy(dtype=float)
        bad = np.flatnonzero(~np.isfinite(values))
        if bad.size:
            row = int(bad[0])
            raise ValueError(f"{source}: column {name!r}, data row {row} (file line {row + 2}): "
                             f"value {_plain(raw.iloc[row])} is not a finite number")
        out[name] = values
    step = np.diff(out["x_m"])
    bad = np.flatnonzero(step <= 0.0)
    if bad.size:
        row = int(bad[0]) + 1
        raise ValueError(f"{source}: column 'x_m' must be strictly increasing; data row {row} "
                         f"(file line {row + 2}) has x_m = {_plain(out['x_m'][row])} after "
                         f"{_plain(out['x_m'][row - 1])}")
    return pd.DataFrame(out)


def _plain(value):
    """A cell value as a user reads it: ``nan``, ``1.5`` or ``'abc'`` (not ``np.float64(nan)``)."""
    if isinstance(value, (int, float, np.number)) and not isinstance(value, bool):
        return repr(float(value))
    return repr(value.item() if isinstance(value, np.generic) else value)


def read_profile_csv(path):
    """Read a measured two-track profile from CSV (ROADS.md section 3).

    The file has a header row with the columns ``x_m, z_L_m, z_R_m`` (position, left and right
    elevation [m]; any order, other columns ignored), at least 2 data rows, finite numbers and
    strictly increasing ``x_m``.

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file.

    Returns
    -------
    pandas.DataFrame
        Columns ``x_m, z_L_m, z_R_m`` (float) [m].

    Raises
    ------
    ValueError
        Naming the column and the row (0-based data row and 1-based file line) at fault.
    """
    path = Path(path)
    try:
        df = pd.read_csv(path, skipinitialspace=True)
    except pd.errors.EmptyDataError:
        raise ValueError(f"{path}: empty file; required columns {list(PROFILE_COLUMNS)}") from None
    except pd.errors.ParserError as exc:
        raise ValueError(f"{path}: not a readable CSV table: {exc}") from None
    return validate_profile_frame(df, str(path))


def write_profile_csv(df, path):
    """Write a two-track profile to CSV atomically (ROADS.md section 3).

    The table is validated as :func:`read_profile_csv` would, written to a temporary file in the
    target directory, flushed to disk and renamed over ``path``: readers never see a half-written
    file. Floats are written with full round-trip precision.

    Parameters
    ----------
    df : pandas.DataFrame
        Columns ``x_m, z_L_m, z_R_m`` [m] (other columns are not written).
    path : str or os.PathLike
        Target file; its directory must exist.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    path = Path(path)
    table = validate_profile_frame(df, "df")
    directory = path.parent if str(path.parent) else Path(".")
    if not directory.is_dir():
        raise ValueError(f"path: directory {str(directory)!r} does not exist")
    # shortest round-trip repr of each float
    write_atomic(path, lambda handle: table.to_csv(handle, index=False))
    return path
