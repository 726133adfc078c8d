"""Linear equivalents of the strut dampers (energy-equivalent, describing function; MODEL.md
3.3)."""
from __future__ import annotations

import math

import numpy as np

from .. import damper as damper_mod


def describing_function_coefficient(damper, velocity_amplitude, nodes=24):
    """First-harmonic (describing-function) linear coefficient of a damper [N s/m].

    For a sinusoidal strut velocity ``v = V sin(theta)`` the fundamental of the damper force is
    ``C(V) v`` with ``C(V) = 1/(pi V) int_0^2pi f(V sin theta) sin theta d theta``; for sinusoidal
    motion this is also the linear damper that dissipates the same energy per cycle. The integral
    is evaluated with Gauss-Legendre quadrature between the angles at which ``V sin theta`` crosses
    the curve's breakpoints (the integrand is smooth there), so it is exact to round-off for the
    piecewise-linear curves of :mod:`rollplane.damper`.

    Parameters
    ----------
    damper : Damper
        Any damper (its force-velocity table).
    velocity_amplitude : float
        Strut deflection-rate amplitude ``V`` [m/s], > 0.
    nodes : int
        Gauss-Legendre nodes per smooth piece.

    Returns
    -------
    float
        ``C(V)`` [N s/m]. For a bilinear damper ``(C_c + C_r)/2`` at every ``V`` (MODEL.md 3.3).
    """
    if not (isinstance(velocity_amplitude, (int, float)) and math.isfinite(velocity_amplitude)
            and velocity_amplitude > 0):
        raise ValueError(f"velocity_amplitude must be a finite strut velocity > 0 [m/s], "
                         f"got {velocity_amplitude!r}")
    amplitude = float(velocity_amplitude)
    table_v, _ = damper.table()
    # the integral over [0, 2 pi] is twice the one over [-pi/2, pi/2] (sin(pi - t) = sin t)
    inner = table_v[np.abs(table_v) < amplitude]
    edges = np.unique(np.concatenate(([-0.5 * math.pi, 0.5 * math.pi],
                                      np.arcsin(inner / amplitude))))
    x, w = np.polynomial.legendre.leggauss(nodes)
    total = 0.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        theta = 0.5 * (hi - lo) * x + 0.5 * (hi + lo)
        sines = np.sin(theta)
        total += 0.5 * (hi - lo) * float(np.sum(w * damper.force_at(amplitude * sines) * sines))
    return 2.0 * total / (math.pi * amplitude)


def linear_damper(damper, velocity_amplitude=None):
    """The linear damper that replaces ``damper`` in a linearization.

    Parameters
    ----------
    damper : Damper
    velocity_amplitude : float, optional
        Strut velocity amplitude [m/s]. None: the energy-equivalent linear damper of MODEL.md 3.3
        (the small-amplitude limit: the mean of the compression and rebound slopes at ``v = 0``,
        :meth:`~rollplane.damper.Damper.equivalent_linear`). A value: the describing-function
        coefficient at that amplitude (:func:`describing_function_coefficient`).

    Returns
    -------
    Damper
        A linear damper; a linear damper is returned unchanged when no amplitude is given.
    """
    if velocity_amplitude is None:
        compression, rebound = damper.origin_slopes()
        if damper.kind == "linear" and compression == rebound:
            return damper
        coefficient = damper.equivalent_linear()
        label = f"{damper.label} (energy-equivalent)"
    else:
        coefficient = describing_function_coefficient(damper, velocity_amplitude)
        label = f"{damper.label} (describing function at {velocity_amplitude:g} m/s)"
    if not coefficient > 0:
        raise ValueError(f"damper '{damper.label}': its linear equivalent is not positive "
                         f"({coefficient:g} N s/m)")
    return damper_mod.linear(coefficient, label=label)
