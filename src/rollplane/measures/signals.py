"""Measures of plain signals (ROADS.md 5): RMS, dynamic load coefficient, lift-off fraction,
strut travel statistics.
"""
from __future__ import annotations

import numpy as np

from ._common import _real, _signal


# --------------------------------------------------------------------------------------------
# measures of plain signals
# --------------------------------------------------------------------------------------------

def rms(values):
    """Root mean square about zero, ``sqrt(mean(x^2))`` (same unit as ``values``).

    Parameters
    ----------
    values : array_like
        1-D signal, uniformly sampled.
    """
    x = _signal("values", values)
    return float(np.sqrt(np.mean(x * x)))


def dynamic_load_coefficient(tire_force, static_load):
    """Dynamic tire load coefficient ``DLC = std(F_t) / F_t,static`` [-] (ROADS.md 5).

    Parameters
    ----------
    tire_force : array_like
        Tire vertical force over time [N] (1-D, uniform sampling).
    static_load : float
        Static tire load [N], > 0.

    Returns
    -------
    float
        DLC [-] (population standard deviation, ``ddof = 0``).
    """
    f = _signal("tire_force", tire_force)
    static = _real("static_load", static_load, 0.0, strict=True)
    return float(np.std(f) / static)


def liftoff_fraction(contact):
    """Fraction of time a tire is off the ground [-] (ROADS.md 5).

    Parameters
    ----------
    contact : array_like
        Contact flag per sample (1 in contact, 0 lifted; the model's ``contact_L/R`` columns).

    Returns
    -------
    float
        Fraction of the samples with the tire lifted, in [0, 1].
    """
    c = _signal("contact", contact)
    if np.any((c != 0.0) & (c != 1.0)):
        raise ValueError("contact must hold only 0 (lifted) and 1 (in contact)")
    return float(np.mean(c == 0.0))


def travel_statistics(deflection, travel_limit_m=None):
    """Suspension travel statistics of a strut deflection signal (ROADS.md 5).

    The deflection is relative to its static value (0 at rest), compression positive
    (MODEL.md 2).

    Parameters
    ----------
    deflection : array_like
        Strut travel ``dl - dl_static`` [m] over time.
    travel_limit_m : float, optional
        Available travel (bump-stop clearance) [m], > 0.

    Returns
    -------
    dict
        ``rms_m`` (RMS about 0), ``max_m`` (largest ``|dl|``), ``compression_max_m`` (largest
        ``dl``, 0 if never compressed), ``rebound_max_m`` (largest ``-dl``, 0 if never extended);
        with a limit also ``limit_m``, ``max_over_limit`` (``max_m / limit``) and
        ``exceedance_fraction`` (fraction of samples with ``|dl| > limit``).
    """
    dl = _signal("deflection", deflection)
    out = {
        "rms_m": float(np.sqrt(np.mean(dl * dl))),
        "max_m": float(np.max(np.abs(dl))),
        "compression_max_m": float(max(0.0, np.max(dl))),
        "rebound_max_m": float(max(0.0, -np.min(dl))),
    }
    if travel_limit_m is not None:
        limit = _real("travel_limit_m", travel_limit_m, 0.0, strict=True)
        out["limit_m"] = limit
        out["max_over_limit"] = out["max_m"] / limit
        out["exceedance_fraction"] = float(np.mean(np.abs(dl) > limit))
    return out
