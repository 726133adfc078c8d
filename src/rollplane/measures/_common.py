"""Shared by the measure modules: argument checks, static wheel values, sampling and lead-in.

:func:`wheel_statics` (static tire load [N], strut deflection [m] and suffix per wheel),
:func:`static_strut_deflection` [m], :func:`sample_rate` [Hz] of a run and :func:`lead_in_mask`
(the samples after the lead-in [s]).
"""
from __future__ import annotations

import math
from numbers import Real

import numpy as np


# --------------------------------------------------------------------------------------------
# validation helpers
# --------------------------------------------------------------------------------------------

def _real(name, value, minimum=None, strict=False):
    if isinstance(value, bool) or not isinstance(value, (Real, np.floating, np.integer)):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if minimum is not None and (value <= minimum if strict else value < minimum):
        raise ValueError(f"{name} must be {'>' if strict else '>='} {minimum}, got {value!r}")
    return value


def _signal(name, value):
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be an array of real numbers: {exc}") from None
    if arr.ndim != 1 or arr.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D array, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite everywhere")
    return arr


def _check_result(result):
    from ..results import SimulationResult

    if not isinstance(result, SimulationResult):
        raise ValueError(f"result must be a SimulationResult, got {type(result).__name__}")
    if not result.ok:
        raise ValueError(f"result: the run did not complete ({result.message}); "
                         "its measures would be meaningless")
    if result.series.shape[0] < 3:
        raise ValueError(f"result has {result.series.shape[0]} samples; at least 3 are needed")
    return result


def _exact(result, exact):
    """Exact kinematics unless the run used the ``paper`` preset (or ``exact`` says otherwise)."""
    if exact is not None:
        return bool(exact)
    preset = result.metadata.get("preset", "exact")
    if preset not in ("exact", "paper"):
        raise ValueError(f"result.metadata['preset'] must be 'exact' or 'paper', got {preset!r}")
    return preset == "exact"


def _is_full(vehicle):
    return getattr(vehicle, "model", "half") == "full"


def _offset(seat_offset, full=False):
    names = ("dx", "dy", "dz") if full else ("dy", "dz")
    if seat_offset is None:
        return (0.0,) * len(names)
    try:
        values = tuple(seat_offset)
    except TypeError:
        values = ()
    if len(values) != len(names):
        raise ValueError(f"seat_offset must be ({', '.join(names)}) [m], got {seat_offset!r}")
    return tuple(_real(f"seat_offset[{i}] ({name})", v)
                 for i, (name, v) in enumerate(zip(names, values)))


def _statics(vehicle, statics):
    from ..models import model_of

    return statics if statics is not None else model_of(vehicle).static_equilibrium(vehicle)


def wheel_statics(vehicle, statics=None):
    """Per wheel: ``(suffix, static tire load [N], static strut deflection [m], corner)``.

    Suffixes ``L``, ``R`` (half-car) or ``FL``, ``FR``, ``RL``, ``RR`` (full vehicle, FULLCAR.md 6);
    the deflection is :func:`static_strut_deflection`.
    """
    statics = _statics(vehicle, statics)
    if _is_full(vehicle):
        groups = [(axle.name[0].upper(), s, axle) for axle, s in zip(vehicle.axles, statics)]
    else:
        groups = [("", statics, vehicle)]
    out = []
    for prefix, s, gear in groups:
        deflection = static_strut_deflection(s)
        for k, (letter, side) in enumerate((("L", "left"), ("R", "right"))):
            out.append((prefix + letter, float(s.tire_load[k]), deflection[k], gear.corner(side)))
    return out


# --------------------------------------------------------------------------------------------
# sampling and lead-in
# --------------------------------------------------------------------------------------------

def sample_rate(result):
    """Sampling rate of a run's output [Hz] (the samples must be uniform to 1e-6).

    Parameters
    ----------
    result : SimulationResult
        A completed run.

    Returns
    -------
    float
        ``1 / dt`` [Hz].
    """
    t = _check_result(result).time
    dt = np.diff(t)
    step = float(np.mean(dt))
    if not step > 0.0 or np.max(np.abs(dt - step)) > 1e-6 * step:
        raise ValueError("result: the output samples are not uniformly spaced in time")
    return 1.0 / step


def lead_in_mask(result, lead_in_s):
    """Boolean mask of the samples after the lead-in, ``t >= lead_in_s``.

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    lead_in_s : float
        Time spent on the road's fade-in [s] (lead-in length / speed), >= 0.

    Returns
    -------
    ndarray of bool
        At least one second of samples must remain.
    """
    lead_in_s = _real("lead_in_s", lead_in_s, 0.0)
    t = _check_result(result).time
    mask = t >= lead_in_s - 1e-9
    if t[-1] - lead_in_s < 1.0 - 1e-9:
        raise ValueError(f"lead_in_s = {lead_in_s} s leaves less than 1 s of the run "
                         f"(it lasts {t[-1]:.3f} s)")
    return mask


def static_strut_deflection(statics):
    """Static strut deflection ``dl_static = l_free - l_0`` per side ``(left, right)`` [m].

    The model's ``dl`` column is the spring's compression from its free length (MODEL.md 4.3),
    so at rest it holds the preload compression ``l_free - l_0``, not 0; suspension travel is
    measured from there.

    Parameters
    ----------
    statics : StaticEquilibrium
        From :func:`rollplane.models.halfcar.static_equilibrium`.

    Returns
    -------
    tuple of float
        ``(left, right)`` [m].
    """
    return tuple(float(statics.spring_free_length[k] - statics.strut_length[k])
                 for k in range(2))
