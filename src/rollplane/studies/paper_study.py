"""The runs and numbers of the paper's study (STUDIES.md) on any model.

Shared by the half-car's :mod:`rollplane.studies.reproduce` and the full vehicle's
:mod:`rollplane.studies.reproduce_full` (which reach these names through the former): the
study's settings (dampers, inputs, speeds [m/s], durations [s], the averaging window [s]), the
argument checks, :func:`run_study` (the road sweep and the time histories over all cores),
:class:`SummaryLayout` and :class:`PresetResults`, the per-preset ``summary.json`` numbers
(:func:`liftoff_speed`, jacking, lateral peaks), a damper's summary row (:func:`damper_row`) and
the tidy frames of the figures.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

import pandas as pd

from ..labels import damper_label
from ..results import SimulationError
from ..solve import JACKING_WINDOW, simulate_many

# --- the study of STUDIES.md -----------------------------------------------------------------
DEFAULT_DAMPERS = ("linear", "bilinear_0.2_2", "bilinear_0.1_5")   # names of the vehicle file
ROAD_INPUTS = ("bump", "pothole")
PRESETS = ("paper", "exact")
PRESET_CHOICES = ("paper", "exact", "both")
DEFAULT_SPEEDS = tuple(3.0 + 0.5 * k for k in range(25))          # [m/s], 3 to 15 by 0.5
HISTORY_SPEED = 3.0        # [m/s], Figs. 3-4
ROAD_DURATION = 3.0        # [s]
LATERAL_DURATION = 4.0     # [s]
STEADY_WINDOW = JACKING_WINDOW   # [s], last 0.5 s: jacking and steady roll
PEAK_MEASURES = ("z_s_ddot", "roll_deg", "camber_L_deg", "camber_R_deg", "nlt")
LATERAL_MEASURES = ("peak_roll_deg", "steady_roll_deg", "peak_roll_rate_deg_s",
                    "peak_camber_L_deg", "peak_camber_R_deg")
HISTORY_SIGNALS = ("z_s", "z_s_ddot", "roll_deg", "roll_rate_deg_s", "camber_L_deg",
                   "camber_R_deg", "nlt", "F_tL", "F_tR", "z_0R", "a_y")
# NLT = |F_tR - F_tL| / (F_tR + F_tL) is exactly 1 once a tire force is zero; the tolerance only
# guards against rounding in the division
LIFTOFF_NLT = 1.0 - 1e-9
FIGURES = ("fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "fig9")
COMPARISON_FIGURES = ("presets_sweep", "presets_lateral")


@dataclass(frozen=True)
class SummaryLayout:
    """The signals a model's study summarizes (the keys of ``summary.json``, docs/studies.md).

    Attributes
    ----------
    peak_measures : tuple of str
        Output columns whose signed peaks go into ``peaks_3ms`` and ``sweep``.
    lateral_signals : tuple of str
        Output columns whose peaks go into ``lateral`` as ``peak_<signal>`` (after
        ``peak_roll_deg`` and ``steady_roll_deg``).
    liftoff_columns : str or mapping
        The NLT measure of the lift-off speed: one column (a number per input and damper), or
        ``key -> column`` (e.g. per axle: a mapping per input and damper).
    """

    peak_measures: tuple
    lateral_signals: tuple
    liftoff_columns: object


HALF_CAR_LAYOUT = SummaryLayout(PEAK_MEASURES, ("roll_rate_deg_s", "camber_L_deg",
                                                "camber_R_deg"), "nlt")


@dataclass(frozen=True)
class PresetResults:
    """The runs of one model preset.

    Attributes
    ----------
    preset : str
        ``paper`` or ``exact`` (MODEL.md 5).
    sweep : pandas.DataFrame
        One row per (input, damper, speed) of the speed sweep: the frame of
        :func:`rollplane.simulate_many` with ``series=False`` (``peak_<signal>``, ``jacking_m``).
    histories : mapping (input, damper) -> SimulationResult
        The time histories: ``("bump" | "pothole", damper)`` at the history speed and
        ``("lateral", damper)``.
    summary : dict
        The headline numbers of this preset: ``preset``, ``speeds``, ``peaks_3ms``,
        ``liftoff_speed``, ``lateral``, ``jacking_mm``, ``sweep`` (as in ``summary.json``, see
        docs/studies.md).
    """

    preset: str
    sweep: pd.DataFrame
    histories: MappingProxyType
    summary: dict


def run_study(vehicle, presets, damper_names, speeds, *, history_speed, road_duration,
              lateral_duration, pulse, step, solver, progress, layout, extra_histories=()):
    """The runs of the paper's study on any model: the road sweep and the time histories.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle
    presets, damper_names, speeds : sequences
        Presets, damper names and sweep speeds [m/s] (checked by the caller).
    history_speed, road_duration, lateral_duration : float
        [m/s], [s], [s] (STUDIES.md).
    pulse, step : dict
        Extra keyword arguments of the road cases (amplitude, x_d, wheel) and of the lateral
        cases (a_max, sigma), as of :func:`rollplane.simulate`.
    solver : dict
        ``output_rate``, ``rtol``, ``atol``, ``max_step``.
    progress : bool
    layout : SummaryLayout
        The measures of the preset summaries.
    extra_histories : sequence of (str, dict)
        More time-history runs per preset and damper: ``(input name, case options)``, e.g.
        ``("braking", {"input": "braking", "a_x": -6.0, "duration": 4.0})``.

    Returns
    -------
    dict
        preset -> :class:`PresetResults` (histories keyed ``(input, damper)``).
    """
    sweep_cases = [dict(preset=p, input=inp, damper=d, speed=v, duration=road_duration, **pulse)
                   for p in presets for inp in ROAD_INPUTS for d in damper_names for v in speeds]
    history_cases = (
        [dict(preset=p, input=inp, damper=d, speed=history_speed, duration=road_duration,
              **pulse) for p in presets for inp in ROAD_INPUTS for d in damper_names]
        + [dict(preset=p, input="lateral", damper=d, speed=history_speed,
                duration=lateral_duration, **step) for p in presets for d in damper_names]
        + [dict(preset=p, damper=d, speed=history_speed, **options)
           for _, options in extra_histories for p in presets for d in damper_names])
    keys = ([(inp, d) for p in presets for inp in ROAD_INPUTS for d in damper_names]
            + [("lateral", d) for p in presets for d in damper_names]
            + [(name, d) for name, _ in extra_histories for p in presets for d in damper_names])
    # the sweep in batches over all cores, a progress bar advancing per batch
    sweep = simulate_many(sweep_cases, vehicle, series=False, progress=progress,
                          chunk_size=max(8, math.ceil(len(sweep_cases) / 25)), **solver)
    _raise_for_failures(sweep)
    histories = simulate_many(history_cases, vehicle, series=True, progress=progress, **solver)
    for case, result in zip(history_cases, histories):
        if not result.ok:
            raise SimulationError(f"{case['preset']} preset, {case['input']} at "
                                  f"{case['speed']:g} m/s, damper {case['damper']}: "
                                  f"{result.message}")

    results = {}
    for p in presets:
        rows = sweep[sweep["preset"] == p].sort_values(["input", "damper", "speed_m_s"])
        own = {key: r for key, c, r in zip(keys, history_cases, histories) if c["preset"] == p}
        results[p] = PresetResults(p, rows.reset_index(drop=True), MappingProxyType(own),
                                   _preset_summary(p, rows, own, speeds, damper_names, layout))
    return results


def _positive(name, value):
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")


def _check_speeds(speeds):
    try:
        values = [float(v) for v in speeds]
    except (TypeError, ValueError):
        raise ValueError(f"speeds must be a sequence of numbers [m/s], got {speeds!r}") from None
    if not values:
        raise ValueError("speeds must contain at least one speed [m/s]")
    if not all(math.isfinite(v) and v > 0 for v in values):
        raise ValueError(f"speeds must be finite and > 0 [m/s], got {values}")
    values = sorted(values)
    if any(b == a for a, b in zip(values, values[1:])):
        raise ValueError(f"speeds must not repeat, got {values}")
    return tuple(values)


def _check_dampers(dampers, vehicle, available=None):
    """The damper names, each one of ``available`` (default: the vehicle's dampers)."""
    available = vehicle.dampers if available is None else available
    names = (dampers,) if isinstance(dampers, str) else tuple(dampers)
    if not names:
        raise ValueError("dampers must name at least one damper of the vehicle")
    if len(set(names)) != len(names):
        raise ValueError(f"dampers must not repeat, got {list(names)}")
    for name in names:
        if name not in available:
            raise ValueError(f"dampers: the vehicle has no damper {name!r} "
                             f"(it has: {', '.join(available)})")
    return names


def _damper_labels(vehicle, names, dampers=None):
    dampers = vehicle.dampers if dampers is None else dampers
    return {name: damper_label(name, dampers[name]) for name in names}


def _raise_for_failures(frame):
    failed = frame[frame["status"] != "ok"]
    if len(failed):
        row = failed.iloc[0]
        raise SimulationError(f"{len(failed)} run(s) of the sweep failed, e.g. {row['preset']} "
                              f"preset, {row['input']} at {row['speed_m_s']:g} m/s, damper "
                              f"{row['damper']}: {row['message']}")


# --- the numbers -----------------------------------------------------------------------------

def liftoff_speed(speeds, peak_nlt):
    """Lowest speed at which the peak normalized load transfer reaches 1 (MODEL.md 8).

    Parameters
    ----------
    speeds : sequence of float
        Speeds [m/s].
    peak_nlt : sequence of float
        Peak NLT [-] at those speeds.

    Returns
    -------
    float or None
        The speed [m/s], or None if no wheel lifts off at any of the speeds.
    """
    lifted = [v for v, nlt in zip(speeds, peak_nlt) if nlt >= LIFTOFF_NLT]
    return float(min(lifted)) if lifted else None


def _liftoff(speeds, sweep_of_damper, columns):
    if isinstance(columns, str):
        return liftoff_speed(speeds, sweep_of_damper[columns])
    return {key: liftoff_speed(speeds, sweep_of_damper[column]) for key, column in columns.items()}


def _preset_summary(preset, sweep, histories, speeds, dampers, layout=HALF_CAR_LAYOUT):
    """The ``summary.json`` keys of one preset (see docs/studies.md)."""
    peaks_3ms, liftoff, sweeps, jacking, lateral = {}, {}, {}, {}, {}
    for inp in ROAD_INPUTS:
        peaks_3ms[inp], liftoff[inp], sweeps[inp], jacking[inp] = {}, {}, {}, {}
        for d in dampers:
            result = histories[(inp, d)]
            peaks = result.peaks()
            peaks_3ms[inp][d] = {m: peaks[m] for m in layout.peak_measures}
            jacking[inp][d] = 1e3 * result.tail_mean("z_s", STEADY_WINDOW)
            rows = sweep[(sweep["input"] == inp) & (sweep["damper"] == d)]
            rows = rows.set_index("speed_m_s").loc[list(speeds)]
            sweeps[inp][d] = {m: rows[f"peak_{m}"].tolist() for m in layout.peak_measures}
            sweeps[inp][d]["jacking_mm"] = (1e3 * rows["jacking_m"]).tolist()
            liftoff[inp][d] = _liftoff(speeds, sweeps[inp][d], layout.liftoff_columns)
    jacking["lateral"] = {}
    for d in dampers:
        result = histories[("lateral", d)]
        peaks = result.peaks()
        lateral[d] = {"peak_roll_deg": peaks["roll_deg"],
                      "steady_roll_deg": result.tail_mean("roll_deg", STEADY_WINDOW),
                      **{f"peak_{signal}": peaks[signal] for signal in layout.lateral_signals}}
        jacking["lateral"][d] = 1e3 * result.tail_mean("z_s", STEADY_WINDOW)
    return {"preset": preset, "speeds": list(speeds), "peaks_3ms": peaks_3ms,
            "liftoff_speed": liftoff, "lateral": lateral, "jacking_mm": jacking,
            "sweep": sweeps}


def _damper_row(vehicle, name, label):
    return damper_row(vehicle.dampers[name], vehicle.critical_damping, label)


def damper_row(damper, critical_damping, label):
    """A damper's ``summary.json`` entry: label, kind, zeta_c, rho, C_c, C_r [N s/m], equivalent
    linear coefficient [N s/m] (MODEL.md 3.3); ``critical_damping`` [N s/m] is C_crit."""
    c_comp, c_reb = damper.origin_slopes()
    return {"label": label, "kind": damper.kind,
            "zeta_c": damper.parameters.get("zeta_c", c_comp / critical_damping),
            "rho": c_reb / c_comp if c_comp > 0 else None,
            "C_c_N_s_m": c_comp, "C_r_N_s_m": c_reb,
            "equivalent_linear_N_s_m": damper.equivalent_linear()}


# --- the figures' tables ---------------------------------------------------------------------

def _history_frame(preset_results, keys, signals):
    frames = []
    for inp, d in keys:
        result = preset_results.histories[(inp, d)]
        frame = pd.DataFrame({"t": result.time, **{s: result[s] for s in signals}})
        frame.insert(0, "damper", d)
        frame.insert(0, "input", inp)
        frame.insert(0, "preset", preset_results.preset)
        frames.append(frame)
    return pd.concat(frames, ignore_index=True)


def _sweep_frame(preset_results, signals, extra=()):
    columns = ["preset", "input", "damper", "speed_m_s"] + [f"peak_{s}" for s in signals]
    return preset_results.sweep[columns + list(extra)].reset_index(drop=True)
