"""Strut dampers: linear, bilinear (asymmetric), multi-stage (blow-off) and tabulated.

MODEL.md section 3.3; the bilinear damper is the paper's Eq. 18 (after Verros et al. 2000).
Sign convention (MODEL.md 2): the strut deflection rate ``v = dl_dot`` is positive in compression
(bump); the damper force along the strut is positive when it resists compression, so
``f_d(v) v >= 0`` always (a damper never delivers power).

Every damper is reduced to one representation for the compiled model: a monotone piecewise-linear
force-velocity table (breakpoints ``velocity`` [m/s] and ``force`` [N], linear extrapolation with
the end slopes). Linear and bilinear dampers are exact in that form, a multi-stage damper is its
definition, and a tabulated curve is interpolated linearly (which keeps it monotone).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit

MAX_TABLE_POINTS = 64


@njit(cache=True)
def damper_force(v, table_v, table_f, n):
    """Damper force of a piecewise-linear force-velocity table.

    Parameters
    ----------
    v : float
        Strut deflection rate ``dl_dot`` [m/s], positive in compression.
    table_v, table_f : ndarray
        Breakpoint velocities [m/s] (strictly increasing) and forces [N].
    n : int
        Number of breakpoints in use (>= 2).

    Returns
    -------
    float
        Force along the strut [N], positive resisting compression. Outside the table the end
        segments are extended.
    """
    i = 0
    while i < n - 2 and v > table_v[i + 1]:
        i += 1
    v0 = table_v[i]
    v1 = table_v[i + 1]
    f0 = table_f[i]
    return f0 + (table_f[i + 1] - f0) * (v - v0) / (v1 - v0)


def equivalent_linear_coefficient(zeta_c, rho, critical_damping):
    """Energy-equivalent linear damping of a bilinear damper (MODEL.md 3.3).

    ``C_s = zeta_c C_crit (1 + rho) / 2``.

    Parameters
    ----------
    zeta_c : float
        Compression damping ratio ``C_c / C_crit`` [-].
    rho : float
        Asymmetry ratio ``C_r / C_c`` (rebound over compression) [-].
    critical_damping : float
        ``C_crit`` [N s/m].

    Returns
    -------
    float
        Equivalent linear coefficient [N s/m].
    """
    return zeta_c * critical_damping * (1.0 + rho) / 2.0


@dataclass(frozen=True)
class Damper:
    """A strut damper as a monotone piecewise-linear force-velocity curve.

    Build one with :func:`linear`, :func:`bilinear`, :func:`multistage` or :func:`tabulated`.

    Attributes
    ----------
    label : str
        Name used in tables and legends.
    kind : str
        ``linear``, ``bilinear``, ``multistage`` or ``tabulated``.
    velocity : tuple of float
        Breakpoint velocities [m/s], strictly increasing, compression positive.
    force : tuple of float
        Forces at the breakpoints [N], non-decreasing, ``force * velocity >= 0``.
    parameters : dict
        The defining parameters (for reports), e.g. ``{"zeta_c": 0.1, "rho": 5.0}``.
    """

    label: str
    kind: str
    velocity: tuple
    force: tuple
    parameters: dict = field(default_factory=dict, compare=False)

    def __post_init__(self):
        v = np.asarray(self.velocity, dtype=float)
        f = np.asarray(self.force, dtype=float)
        name = f"damper '{self.label}'"
        if v.ndim != 1 or v.shape != f.shape or v.size < 2:
            raise ValueError(f"{name}: velocity and force must be 1-D of equal length >= 2")
        if v.size > MAX_TABLE_POINTS:
            raise ValueError(f"{name}: at most {MAX_TABLE_POINTS} table points, got {v.size}")
        if not (np.all(np.isfinite(v)) and np.all(np.isfinite(f))):
            raise ValueError(f"{name}: velocity and force must be finite")
        if np.any(np.diff(v) <= 0):
            raise ValueError(f"{name}: velocities must be strictly increasing")
        if np.any(np.diff(f) < 0):
            raise ValueError(f"{name}: force must not decrease with velocity (a damper resists)")
        if np.any(f * v < 0) or not np.any((v == 0.0) & (f == 0.0)):
            raise ValueError(f"{name}: the curve must pass through the origin and have "
                             "force * velocity >= 0 (a damper never delivers power)")
        slopes = np.diff(f) / np.diff(v)
        if slopes[0] < 0 or slopes[-1] < 0:
            raise ValueError(f"{name}: end slopes must be non-negative")

    def force_at(self, velocity):
        """Force [N] at strut deflection rates ``velocity`` [m/s] (compression positive)."""
        v = np.asarray(velocity, dtype=float)
        tv, tf = self.table()
        out = np.empty(v.shape)
        flat = out.reshape(-1)
        for i, x in enumerate(v.reshape(-1)):
            flat[i] = damper_force(float(x), tv, tf, tv.size)
        return out

    def table(self):
        """Breakpoints as arrays ``(velocity [m/s], force [N])``."""
        return np.asarray(self.velocity, dtype=float), np.asarray(self.force, dtype=float)

    def equivalent_linear(self, critical_damping=None):
        """Energy-equivalent linear coefficient [N s/m].

        For a bilinear damper the closed form of MODEL.md 3.3; for other curves the mean of the
        compression and rebound slopes at the origin (the same rule applied to the low-speed
        slopes). ``critical_damping`` is unused and kept for symmetry of the call.
        """
        c_comp, c_reb = self.origin_slopes()
        return 0.5 * (c_comp + c_reb)

    def origin_slopes(self):
        """Low-speed compression and rebound slopes at ``v = 0`` [N s/m]."""
        v, f = self.table()
        k = int(np.flatnonzero(v == 0.0)[0])
        slopes = np.diff(f) / np.diff(v)
        c_comp = float(slopes[k]) if k < v.size - 1 else float(slopes[-1])
        c_reb = float(slopes[k - 1]) if k > 0 else float(slopes[0])
        return c_comp, c_reb


def linear(coefficient, label="linear"):
    """Linear damper ``f = C_s v`` [N]; ``coefficient`` in N s/m."""
    _positive("coefficient", coefficient, label)
    return Damper(label, "linear", (-1.0, 0.0, 1.0), (-coefficient, 0.0, coefficient),
                  {"coefficient": coefficient})


def bilinear(zeta_c, rho, critical_damping, label=None):
    """Bilinear asymmetric damper (Eq. 18 of the paper; MODEL.md 3.3).

    ``f = C_c v`` in compression (``v >= 0``) and ``rho C_c v`` in rebound, ``C_c = zeta_c C_crit``.

    Parameters
    ----------
    zeta_c : float
        Compression damping ratio [-].
    rho : float
        Rebound-to-compression ratio [-].
    critical_damping : float
        ``C_crit`` [N s/m].
    label : str, optional
        Defaults to ``bilinear_<zeta_c>_<rho>`` (e.g. ``bilinear_0.1_5``).
    """
    label = label or f"bilinear_{_fmt(zeta_c)}_{_fmt(rho)}"
    _positive("zeta_c", zeta_c, label)
    _positive("rho", rho, label)
    _positive("critical_damping", critical_damping, label)
    c_c = zeta_c * critical_damping
    return Damper(label, "bilinear", (-1.0, 0.0, 1.0), (-rho * c_c, 0.0, c_c),
                  {"zeta_c": zeta_c, "rho": rho, "C_c": c_c, "C_r": rho * c_c})


def multistage(compression_low, compression_knee, compression_high, rebound_low, rebound_knee,
               rebound_high, label="multistage"):
    """Two-stage (blow-off) damper in compression and rebound (MODEL.md 3.3).

    Parameters
    ----------
    compression_low, compression_high : float
        Low- and high-speed compression slopes [N s/m].
    compression_knee : float
        Compression knee (blow-off) velocity [m/s], > 0.
    rebound_low, rebound_high : float
        Low- and high-speed rebound slopes [N s/m].
    rebound_knee : float
        Rebound knee velocity as a positive speed [m/s] (the knee is at ``-rebound_knee``).
    """
    for name, value in (("compression_low", compression_low), ("compression_knee", compression_knee),
                        ("rebound_low", rebound_low), ("rebound_knee", rebound_knee)):
        _positive(name, value, label)
    for name, value in (("compression_high", compression_high), ("rebound_high", rebound_high)):
        if not (math.isfinite(value) and value >= 0):
            raise ValueError(f"damper '{label}': {name} must be finite and >= 0, got {value}")
    f_ck = compression_low * compression_knee
    f_rk = -rebound_low * rebound_knee
    v = (-rebound_knee - 1.0, -rebound_knee, 0.0, compression_knee, compression_knee + 1.0)
    f = (f_rk - rebound_high, f_rk, 0.0, f_ck, f_ck + compression_high)
    return Damper(label, "multistage", v, f, {
        "compression_low": compression_low, "compression_knee": compression_knee,
        "compression_high": compression_high, "rebound_low": rebound_low,
        "rebound_knee": rebound_knee, "rebound_high": rebound_high})


def tabulated(velocity, force, label="tabulated"):
    """Damper from a measured force-velocity table (monotone; interpolated linearly).

    ``velocity`` [m/s] strictly increasing, compression positive; ``force`` [N]. If the table does
    not contain ``v = 0`` a breakpoint at the origin is inserted.
    """
    v = [float(x) for x in velocity]
    f = [float(x) for x in force]
    if len(v) != len(f):
        raise ValueError(f"damper '{label}': velocity and force must have the same length")
    if 0.0 not in v and v and v[0] < 0.0 < v[-1] and all(
            a < b for a, b in zip(v, v[1:])):
        k = int(np.searchsorted(v, 0.0))
        v.insert(k, 0.0)
        f.insert(k, 0.0)
    return Damper(label, "tabulated", tuple(v), tuple(f), {})


def _fmt(x):
    return f"{x:g}"


def _positive(name, value, label):
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise ValueError(f"damper '{label}': {name} must be a finite number > 0, got {value!r}")
