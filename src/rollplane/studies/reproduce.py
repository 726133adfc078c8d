"""The paper's analyses in one call: Figs. 3-9, their data, the headline numbers and a report.

STUDIES.md ("Figures of the paper") lists what the paper shows; :func:`reproduce` runs all of it
on one vehicle and returns the data (:class:`Reproduction`); :func:`write_reproduction` (or
``Reproduction.write``) writes the figures, their CSV tables, ``summary.json``, ``summary.md`` and a
self-contained ``report.html`` into one folder, replacing an earlier result atomically.

The runs (STUDIES.md):

- road: a rounded pulse (Eq. 19; +50 mm bump, -50 mm pothole, x_d = 0.4 m, right wheel) for 3 s,
  at every speed of the sweep (peaks only, Figs. 5-7) and at V = 3 m/s with time histories
  (Figs. 3-4);
- lateral: a 6 m/s^2 rounded step (Eq. 20, sigma = 10 1/s) for 4 s, time histories (Figs. 8-9);
- each with the three dampers of STUDIES.md (names of the vehicle file: ``linear``,
  ``bilinear_0.2_2``, ``bilinear_0.1_5``), from static equilibrium, the input starting at t = 0.

Measures: "peak" is the sample of largest magnitude, signed (MODEL.md 8,
:func:`rollplane.results.signed_peak`); the lift-off speed is the lowest speed of the grid at
which the peak normalized load transfer reaches 1 (MODEL.md 8); "jacking" is the mean roll-centre
vertical displacement ``z_s`` over the last 0.5 s of a run (STUDIES.md); the steady roll of the
lateral run is the mean roll angle over the same window.
"""
from __future__ import annotations

import ctypes
import math
import os
import secrets
import shutil
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import pandas as pd

from ..model import derived_data
from ..results import UNITS, SimulationError, write_atomic, write_json
from ..solve import (DEFAULT_ATOL, DEFAULT_MAX_STEP, DEFAULT_OUTPUT_RATE, DEFAULT_RTOL,
                     JACKING_WINDOW, simulate_many)
from ..vehicle import Vehicle, load_vehicle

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
MARKER_FILE = ".rollplane-reproduce"   # marks a folder this module may replace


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


@dataclass(frozen=True)
class Reproduction:
    """Everything :func:`reproduce` computed.

    Attributes
    ----------
    vehicle : Vehicle
    preset : str
        The preset of Figs. 3-9 and of the top-level summary keys.
    presets : mapping str -> PresetResults
        One entry per preset run (two with ``preset="both"``).
    dampers : mapping str -> str
        Damper name (vehicle file) -> legend label, in plotting order.
    tables : mapping str -> pandas.DataFrame
        The data of every figure (``fig3`` ... ``fig9``; ``presets_sweep`` and
        ``presets_lateral`` when two presets were run), tidy: one row per sample or speed.
    summary : dict
        The content of ``summary.json``.
    settings : dict
        Speeds, durations, inputs and solver options used.
    """

    vehicle: Vehicle
    preset: str
    presets: MappingProxyType
    dampers: MappingProxyType
    tables: MappingProxyType
    summary: dict
    settings: dict = field(default_factory=dict)

    def write(self, out, *, progress=False):
        """Write the files into folder ``out`` (see :func:`write_reproduction`)."""
        return write_reproduction(self, out, progress=progress)


# --- running ---------------------------------------------------------------------------------

def reproduce(vehicle=None, *, preset="paper", speeds=DEFAULT_SPEEDS, dampers=DEFAULT_DAMPERS,
              history_speed=HISTORY_SPEED, amplitude=None, x_d=None, a_max=None, sigma=None,
              road_duration=ROAD_DURATION, lateral_duration=LATERAL_DURATION,
              output_rate=DEFAULT_OUTPUT_RATE, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL,
              max_step=DEFAULT_MAX_STEP, progress=False, out=None):
    """Run the paper's analyses (STUDIES.md, Figs. 3-9) and return their data.

    Parameters
    ----------
    vehicle : Vehicle or str or Path, optional
        The vehicle, or a vehicle file; default: the built-in vehicle.
    preset : {"paper", "exact", "both"}
        Model preset (MODEL.md 5). ``both`` runs the two; Figs. 3-9 and the top-level summary use
        ``paper``, and comparison figures and ``summary["presets"]`` are added.
    speeds : sequence of float
        Forward speeds of the sweep [m/s] (Figs. 5-7); default 3 to 15 by 0.5.
    dampers : sequence of str
        Damper names of the vehicle file to compare (default the three of STUDIES.md).
    history_speed : float
        Speed of the road time histories (Figs. 3-4, ``peaks_3ms``) [m/s]; STUDIES.md: 3.
    amplitude : float, optional
        Pulse height / depth ``z_0max`` [m] (bump +, pothole -); default of
        :func:`rollplane.simulate` (0.05, MODEL.md 7).
    x_d : float, optional
        Pulse length [m]; default of :func:`rollplane.simulate` (0.4).
    a_max : float, optional
        Lateral step ``A_max`` [m/s^2]; default of :func:`rollplane.simulate` (6).
    sigma : float, optional
        Lateral step rate parameter [1/s]; default of :func:`rollplane.simulate` (10).
    road_duration, lateral_duration : float
        Length of the road and lateral runs [s]; STUDIES.md: 3 and 4.
    output_rate : float
        Output samples per second [Hz] (peaks are taken over these samples).
    rtol, atol, max_step : float
        Integrator tolerances and largest step [s] (see :func:`rollplane.simulate`).
    progress : bool
        Show progress bars (the sweep, and the files when writing).
    out : str or Path, optional
        Also write the files into this folder (:func:`write_reproduction`).

    Returns
    -------
    Reproduction

    Raises
    ------
    ValueError
        For a bad option (the message names it).
    SimulationError
        If a run fails (the message names the case, the time and the cause).
    """
    if preset not in PRESET_CHOICES:
        raise ValueError(f"preset must be one of {PRESET_CHOICES}, got {preset!r}")
    if vehicle is None or isinstance(vehicle, (str, os.PathLike)):
        vehicle = load_vehicle(vehicle)
    elif not isinstance(vehicle, Vehicle):
        raise TypeError("vehicle must be a Vehicle or a vehicle file, got "
                        f"{type(vehicle).__name__}")
    speeds = _check_speeds(speeds)
    damper_names = _check_dampers(dampers, vehicle)
    for name, value in (("history_speed", history_speed), ("road_duration", road_duration),
                        ("lateral_duration", lateral_duration)):
        _positive(name, value)
    for name, value in (("road_duration", road_duration), ("lateral_duration", lateral_duration)):
        if value <= STEADY_WINDOW:
            raise ValueError(f"{name} must exceed the {STEADY_WINDOW:g} s averaging window of "
                             f"jacking and steady roll, got {value!r} s")
    if out is not None:
        check_output_folder(out)   # fail before the runs, not after
    presets = PRESETS if preset == "both" else (preset,)
    main = presets[0]
    pulse = {"amplitude": amplitude, "x_d": x_d}
    step = {"a_max": a_max, "sigma": sigma}
    solver = {"output_rate": output_rate, "rtol": rtol, "atol": atol, "max_step": max_step}

    results = run_study(vehicle, presets, damper_names, speeds, history_speed=history_speed,
                        road_duration=road_duration, lateral_duration=lateral_duration,
                        pulse=pulse, step=step, solver=solver, progress=progress,
                        layout=HALF_CAR_LAYOUT)
    labels = _damper_labels(vehicle, damper_names)
    lateral_meta = results[main].histories[("lateral", damper_names[0])].metadata["lateral"]
    road_meta = {inp: results[main].histories[(inp, damper_names[0])].metadata["road"]
                 for inp in ROAD_INPUTS}
    settings = {
        "presets": list(presets), "speeds_m_s": list(speeds), "history_speed_m_s": history_speed,
        "road_duration_s": road_duration, "lateral_duration_s": lateral_duration,
        "averaging_window_s": STEADY_WINDOW, "road": road_meta, "lateral": lateral_meta,
        **solver,
    }
    summary = _summary(vehicle, main, results, labels, settings)
    tables = _tables(results, main, damper_names)
    reproduction = Reproduction(vehicle, main, MappingProxyType(results),
                                MappingProxyType(labels), MappingProxyType(tables), summary,
                                settings)
    if out is not None:
        write_reproduction(reproduction, out, progress=progress)
    return reproduction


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
    from ..plots import damper_label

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


def _summary(vehicle, main, results, labels, settings):
    from .. import __version__

    summary = {
        "generator": f"rollplane {__version__} reproduce",
        "vehicle": vehicle.name,
        "vehicle_source": vehicle.source,
        **results[main].summary,
        "dampers": {name: _damper_row(vehicle, name, label) for name, label in labels.items()},
        "units": {**{m: UNITS[m] for m in PEAK_MEASURES}, "jacking_mm": "mm",
                  "liftoff_speed": "m/s", "speeds": "m/s", "peak_roll_deg": "deg",
                  "steady_roll_deg": "deg", "peak_roll_rate_deg_s": "deg/s",
                  "peak_camber_L_deg": "deg", "peak_camber_R_deg": "deg"},
        "definitions": {
            "peak": "sample of largest magnitude, signed (MODEL.md 8)",
            "peaks_3ms": f"peaks of the road runs at V = {settings['history_speed_m_s']:g} m/s",
            "liftoff_speed": "lowest speed of 'speeds' at which the peak NLT reaches 1; null: "
                             "no lift-off at these speeds",
            "jacking_mm": f"mean z_s over the last {STEADY_WINDOW:g} s of a run (road runs at "
                          f"{settings['history_speed_m_s']:g} m/s; lateral run)",
            "steady_roll_deg": f"mean roll angle over the last {STEADY_WINDOW:g} s of the "
                               "lateral run",
        },
        "settings": settings,
    }
    if len(results) > 1:
        summary["presets"] = {p: r.summary for p, r in results.items()}
    return summary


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


def _tables(results, main, dampers):
    m = results[main]
    road = [(inp, d) for inp in ROAD_INPUTS for d in dampers]
    lateral = [("lateral", d) for d in dampers]
    nlt = _sweep_frame(m, ("nlt",))
    nlt["lifted_off"] = nlt["peak_nlt"] >= LIFTOFF_NLT
    tables = {
        "fig3": _history_frame(m, road, ("z_s_ddot", "roll_deg", "z_0R")),
        "fig4": _history_frame(m, road, ("camber_L_deg", "camber_R_deg", "z_0R")),
        "fig5": _sweep_frame(m, ("z_s_ddot", "roll_deg")),
        "fig6": _sweep_frame(m, ("camber_L_deg", "camber_R_deg")),
        "fig7": nlt,
        "fig8": _history_frame(m, lateral, ("a_y", "roll_deg", "roll_rate_deg_s")),
        "fig9": _history_frame(m, lateral, ("a_y", "camber_L_deg", "camber_R_deg")),
    }
    for frame in ("fig8", "fig9"):
        tables[frame] = tables[frame].drop(columns="input")
    if len(results) > 1:
        tables["presets_sweep"] = pd.concat(
            [_sweep_frame(r, PEAK_MEASURES, ("jacking_m",)) for r in results.values()],
            ignore_index=True)
        tables["presets_lateral"] = pd.concat(
            [_history_frame(r, lateral, ("a_y", "roll_deg", "roll_rate_deg_s", "camber_L_deg",
                                         "camber_R_deg", "z_s")) for r in results.values()],
            ignore_index=True).drop(columns="input")
    return tables


# --- headline tables (summary.md, report.html, CLI) ------------------------------------------

def headline_tables(reproduction, preset=None):
    """The headline numbers of one preset as DataFrames (column names carry the units).

    Returns
    -------
    dict
        ``peaks`` (road runs at the history speed, with jacking), ``liftoff`` (lift-off speeds),
        ``lateral`` (the lateral run).
    """
    preset = preset or reproduction.preset
    s = reproduction.presets[preset].summary
    labels = reproduction.dampers
    speed = reproduction.settings["history_speed_m_s"]
    peaks = pd.DataFrame([{
        "input": inp, "damper": labels[d],
        "z_s_ddot [m/s^2]": s["peaks_3ms"][inp][d]["z_s_ddot"],
        "roll [deg]": s["peaks_3ms"][inp][d]["roll_deg"],
        "camber L [deg]": s["peaks_3ms"][inp][d]["camber_L_deg"],
        "camber R [deg]": s["peaks_3ms"][inp][d]["camber_R_deg"],
        "NLT [-]": s["peaks_3ms"][inp][d]["nlt"],
        "jacking [mm]": s["jacking_mm"][inp][d]} for inp in ROAD_INPUTS for d in labels])
    top = max(s["speeds"])
    liftoff = pd.DataFrame([{
        "damper": labels[d],
        **{f"{inp} [m/s]": (f"{v:g}" if (v := s["liftoff_speed"][inp][d]) is not None
                            else f"none up to {top:g}") for inp in ROAD_INPUTS}}
        for d in labels])
    lateral = pd.DataFrame([{
        "damper": labels[d],
        "peak roll [deg]": s["lateral"][d]["peak_roll_deg"],
        "steady roll [deg]": s["lateral"][d]["steady_roll_deg"],
        "peak roll rate [deg/s]": s["lateral"][d]["peak_roll_rate_deg_s"],
        "peak camber L [deg]": s["lateral"][d]["peak_camber_L_deg"],
        "peak camber R [deg]": s["lateral"][d]["peak_camber_R_deg"],
        "jacking [mm]": s["jacking_mm"]["lateral"][d]} for d in labels])
    return {"peaks": peaks, "liftoff": liftoff, "lateral": lateral,
            "_captions": {
                "peaks": f"Peaks (signed) of the road runs at V = {speed:g} m/s and the jacking "
                         f"(mean z_s over the last {STEADY_WINDOW:g} s), {preset} preset",
                "liftoff": "Lift-off speed: lowest speed of the sweep at which a wheel lifts "
                           f"off (peak NLT = 1), {preset} preset",
                "lateral": f"Lateral run: peaks, steady roll (mean over the last "
                           f"{STEADY_WINDOW:g} s) and jacking, {preset} preset"}}


def presets_comparison_table(reproduction):
    """Headline numbers of the two presets side by side, with the exact-paper difference."""
    first, second = list(reproduction.presets)[:2]
    a = reproduction.presets[first].summary
    b = reproduction.presets[second].summary
    speed = reproduction.settings["history_speed_m_s"]
    rows = []

    def add(quantity, damper, x, y):
        diff = None if x is None or y is None else y - x
        rel = None if diff is None or x == 0 else 100.0 * diff / abs(x)
        rows.append({"quantity": quantity, "damper": reproduction.dampers[damper], first: x,
                     second: y, f"{second} - {first}": diff, "difference [%]": rel})

    quantities = []
    for inp in ROAD_INPUTS:
        for m, text in (("z_s_ddot", "peak z_s_ddot [m/s^2]"), ("roll_deg", "peak roll [deg]"),
                        ("camber_L_deg", "peak camber L [deg]"),
                        ("camber_R_deg", "peak camber R [deg]"), ("nlt", "peak NLT [-]")):
            quantities.append((f"{inp} {speed:g} m/s: {text}",
                               lambda s, d, inp=inp, m=m: s["peaks_3ms"][inp][d][m]))
        quantities.append((f"{inp}: lift-off speed [m/s]",
                           lambda s, d, inp=inp: s["liftoff_speed"][inp][d]))
    for m, text in (("peak_roll_deg", "peak roll [deg]"), ("steady_roll_deg", "steady roll [deg]"),
                    ("peak_camber_L_deg", "peak camber L [deg]"),
                    ("peak_camber_R_deg", "peak camber R [deg]")):
        quantities.append((f"lateral: {text}", lambda s, d, m=m: s["lateral"][d][m]))
    quantities.append(("lateral: jacking [mm]", lambda s, d: s["jacking_mm"]["lateral"][d]))
    for quantity, value in quantities:
        for d in reproduction.dampers:
            add(quantity, d, value(a, d), value(b, d))
    return pd.DataFrame(rows)


# --- writing ---------------------------------------------------------------------------------

def check_output_folder(out, marker=MARKER_FILE, command="reproduce"):
    """Refuse an output folder that would lose someone's files when replaced.

    ``out`` may be missing, empty, or an earlier result of ``rollplane command`` (it holds the
    file ``marker``, default :data:`MARKER_FILE`); anything else raises ValueError naming it.
    """
    out = Path(out)
    if out.exists() or out.is_symlink():
        if not out.is_dir():
            raise ValueError(f"out: {out} exists and is not a folder")
        if any(out.iterdir()) and not (out / marker).is_file():
            raise ValueError(f"out: {out} is not empty and was not written by rollplane "
                             f"{command} (no {marker} file); choose a new or empty folder")


def write_reproduction(reproduction, out, *, progress=False):
    """Write the figures, tables, summaries and report of ``reproduction`` into folder ``out``.

    Files: ``fig3.png|svg|csv`` ... ``fig9``, (two presets) ``presets_sweep`` and
    ``presets_lateral``, ``summary.json``, ``summary.md``, ``report.html``. Everything is built
    in a hidden temporary folder next to ``out`` and then swapped into place, so ``out`` always
    holds either the complete earlier result or the complete new one; a failure or interruption
    removes the temporary folder and leaves ``out`` as it was.

    Parameters
    ----------
    reproduction : Reproduction
    out : str or Path
        Output folder (created; an earlier result there is replaced, other content refused, see
        :func:`check_output_folder`).
    progress : bool
        Show a progress bar over the files.

    Returns
    -------
    Path
        ``out``.
    """
    return write_folder(out, lambda folder: _write_files(reproduction, folder, progress))


def write_folder(out, write_files, marker=MARKER_FILE, command="reproduce"):
    """Build a command's output folder with ``write_files(folder)`` and swap it into ``out``.

    The files are written into a hidden temporary folder next to ``out``, then put in place
    atomically (an earlier result of ``rollplane command`` is replaced, other content refused,
    see :func:`check_output_folder`); a failure or interruption removes the temporary folder and
    leaves ``out`` as it was. ``write_files`` must also write the file ``marker`` (default
    :data:`MARKER_FILE`). Every command that writes a folder (reproduce, validate, compare,
    calibrate) goes through here.

    Returns
    -------
    Path
        ``out`` (absolute).
    """
    out = Path(out).absolute()
    check_output_folder(out, marker, command)
    out.parent.mkdir(parents=True, exist_ok=True)
    staging = out.parent / f".{out.name}.partial-{secrets.token_hex(4)}"
    staging.mkdir()
    try:
        write_files(staging)
        _swap_into_place(staging, out)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return out


def _write_files(reproduction, folder, progress):
    from tqdm.auto import tqdm

    from ..plots import reproduce as figures
    from ..plots import save_figure

    names = list(FIGURES) + [n for n in COMPARISON_FIGURES if n in reproduction.tables]
    steps = [(name, lambda name=name: _write_figure(reproduction, name, folder, figures,
                                                    save_figure)) for name in names]
    steps += [("summary.json", lambda: write_json(folder / "summary.json", reproduction.summary)),
              ("summary.md", lambda: _write_markdown(reproduction, folder)),
              ("report.html", lambda: _write_html(reproduction, folder, names)),
              (MARKER_FILE, lambda: write_atomic(folder / MARKER_FILE, lambda h: h.write(
                  f"{reproduction.summary['generator']}\n")))]
    with tqdm(steps, desc="writing", unit="file", disable=not progress, leave=False) as bar:
        for name, step in bar:
            bar.set_postfix_str(name)
            step()


def _input_titles(reproduction):
    road = reproduction.settings["road"]
    titles = {}
    for inp in ROAD_INPUTS:
        amp_mm = 1e3 * road[inp]["amplitude_m"]
        titles[inp] = f"{inp} {amp_mm:+g} mm, {road[inp]['wheel']} wheel"
    return titles


def _lateral_a_max(reproduction):
    return reproduction.settings["lateral"]["a_max_m_s2"]


def _inner_wheel(reproduction):
    # a_y > 0 pushes the sprung mass toward +y (right): a left-hand turn, the left wheel is the
    # inner one (MODEL.md 2)
    return "left" if _lateral_a_max(reproduction) > 0 else "right"


def build_figure(reproduction, name):
    """The matplotlib Figure ``name`` (``fig3`` ... ``fig9``, ``presets_sweep``, ...)."""
    from ..plots import reproduce as figures

    return _figure(reproduction, name, figures)


def _figure(reproduction, name, figures):
    table = reproduction.tables[name]
    dampers = dict(reproduction.dampers)
    inputs = _input_titles(reproduction)
    speed = reproduction.settings["history_speed_m_s"]
    a_max = _lateral_a_max(reproduction)
    liftoff = reproduction.summary["liftoff_speed"]
    builders = {
        "fig3": lambda: figures.figure_3(table, dampers, inputs, speed),
        "fig4": lambda: figures.figure_4(table, dampers, inputs, speed),
        "fig5": lambda: figures.figure_5(table, dampers, inputs),
        "fig6": lambda: figures.figure_6(table, dampers, inputs),
        "fig7": lambda: figures.figure_7(table, dampers, inputs, liftoff),
        "fig8": lambda: figures.figure_8(table, dampers, a_max),
        "fig9": lambda: figures.figure_9(table, dampers, a_max, _inner_wheel(reproduction)),
        "presets_sweep": lambda: figures.presets_sweep_figure(table, dampers, inputs),
        "presets_lateral": lambda: figures.presets_lateral_figure(table, dampers, a_max),
    }
    return builders[name]()


def _write_figure(reproduction, name, folder, figures, save_figure):
    write_table_and_figure(reproduction.tables[name], lambda: _figure(reproduction, name, figures),
                           folder / name, save_figure)


def write_table_and_figure(table, build, stem, save_figure):
    """``stem.csv`` from the DataFrame ``table``, then ``stem.png``/``.svg`` of ``build()``."""
    write_atomic(stem.with_suffix(".csv"),
                 lambda handle: table.to_csv(handle, index=False, float_format="%.10g"))
    save_figure(build(), stem)


def _swap_into_place(staging, out):
    """Put the finished folder ``staging`` at ``out``, replacing an earlier one atomically."""
    if not (out.exists() or out.is_symlink()):
        os.rename(staging, out)
        return
    if _exchange(staging, out):
        shutil.rmtree(staging, ignore_errors=True)   # now holds the earlier result
        return
    # no atomic exchange on this system: two renames, undone if the second fails
    old = out.parent / f".{out.name}.old-{secrets.token_hex(4)}"
    os.rename(out, old)
    try:
        os.rename(staging, out)
    except BaseException:
        os.rename(old, out)
        raise
    shutil.rmtree(old, ignore_errors=True)


def _exchange(a, b):
    """Swap two paths atomically (Linux ``renameat2(RENAME_EXCHANGE)``); False if unsupported."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        renameat2 = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    renameat2.argtypes = (ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                          ctypes.c_uint)
    renameat2.restype = ctypes.c_int
    at_fdcwd, rename_exchange = -100, 2
    return renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0


# --- report ----------------------------------------------------------------------------------

def _fmt(value, unit="", digits=3):
    from ..report import format_value

    return "none" if value is None else f"{format_value(value, digits)}{' ' + unit if unit else ''}"


def _by_damper(reproduction, getter, unit, digits=3):
    def text(value):
        if unit == "m/s" and value is not None:   # a speed of the grid, as given
            return f"{value:g} m/s"
        return _fmt(value, unit, digits)

    return "; ".join(f"{label} {text(getter(name))}"
                     for name, label in reproduction.dampers.items())


def figure_descriptions(reproduction):
    """What each figure shows, with its key numbers (for the report): name -> (title, text)."""
    s = reproduction.summary
    inputs = _input_titles(reproduction)
    speed = reproduction.settings["history_speed_m_s"]
    speeds = s["speeds"]
    span = f"{min(speeds):g} to {max(speeds):g} m/s ({len(speeds)} speeds)"
    a_max = _lateral_a_max(reproduction)
    sigma = reproduction.settings["lateral"]["sigma_1_s"]
    inner = _inner_wheel(reproduction)
    outer = "right" if inner == "left" else "left"
    role = {inner: "inner", outer: "outer"}
    p3 = s["peaks_3ms"]
    lat = s["lateral"]
    road = f"a {inputs['bump']} (top row) and a {inputs['pothole']} (bottom row)"
    texts = {
        "fig3": ("Fig. 3 \u2014 vertical acceleration and roll at "
                 f"{speed:g} m/s",
                 f"Time histories at V = {speed:g} m/s of (a) the sprung-mass (roll-centre) "
                 f"vertical acceleration and (b) the roll angle (positive: right side down), "
                 f"under {road}, for each damper. Peak vertical acceleration, bump: "
                 + _by_damper(reproduction, lambda d: p3["bump"][d]["z_s_ddot"], "m/s\u00b2")
                 + ". Peak roll, bump: "
                 + _by_damper(reproduction, lambda d: p3["bump"][d]["roll_deg"], "deg")
                 + "; pothole: "
                 + _by_damper(reproduction, lambda d: p3["pothole"][d]["roll_deg"], "deg") + "."),
        "fig4": (f"Fig. 4 \u2014 camber variation at {speed:g} m/s",
                 "Camber variation (SAE: top of the wheel outward positive) of (a) the left, "
                 f"unexcited wheel and (b) the right, excited wheel, same runs as Fig. 3. "
                 "Peak right-wheel camber, bump: "
                 + _by_damper(reproduction, lambda d: p3["bump"][d]["camber_R_deg"], "deg")
                 + "; pothole: "
                 + _by_damper(reproduction, lambda d: p3["pothole"][d]["camber_R_deg"], "deg")
                 + "."),
        "fig5": ("Fig. 5 \u2014 peak vertical acceleration and peak roll versus speed",
                 f"Peak (signed: the sample of largest magnitude) sprung-mass vertical "
                 f"acceleration (a) and roll angle (b) of each road run versus forward speed, "
                 f"{span}; top row bump, bottom row pothole."),
        "fig6": ("Fig. 6 \u2014 peak camber variation versus speed",
                 f"Peak camber variation of the left (a) and right (b) wheel versus speed, "
                 f"{span}, same runs as Fig. 5."),
        "fig7": ("Fig. 7 \u2014 peak normalized load transfer and lift-off speeds",
                 "Peak normalized load transfer NLT = |F_tR \u2212 F_tL| / (F_tR + F_tL) versus "
                 f"speed, {span}; NLT = 1 means a wheel has left the ground. The lift-off speed "
                 "(triangles) is the lowest speed of the sweep at which NLT reaches 1, so it is "
                 f"known to the grid spacing. Bump: "
                 + _by_damper(reproduction, lambda d: s["liftoff_speed"]["bump"][d], "m/s")
                 + ". Pothole: "
                 + _by_damper(reproduction, lambda d: s["liftoff_speed"]["pothole"][d], "m/s")
                 + "."),
        "fig8": (f"Fig. 8 \u2014 roll under a {a_max:g} m/s\u00b2 lateral step",
                 f"(a) Roll angle and (b) roll rate under a rounded-step lateral acceleration "
                 f"(Eq. 20, A_max = {a_max:g} m/s\u00b2, sigma = {sigma:g} 1/s) starting at "
                 f"t = 0. Peak roll: "
                 + _by_damper(reproduction, lambda d: lat[d]["peak_roll_deg"], "deg")
                 + ". Steady roll (mean over the last "
                 f"{STEADY_WINDOW:g} s): "
                 + _by_damper(reproduction, lambda d: lat[d]["steady_roll_deg"], "deg")
                 + ". Peak roll rate: "
                 + _by_damper(reproduction, lambda d: lat[d]["peak_roll_rate_deg_s"], "deg/s")
                 + "."),
        "fig9": (f"Fig. 9 \u2014 camber under a {a_max:g} m/s\u00b2 lateral step",
                 f"Camber variation (SAE) of (a) the left ({role['left']}) and (b) the right "
                 f"({role['right']}) wheel in the run of Fig. 8; the {inner} wheel is the inner "
                 f"one since a_y pushes the body toward the {outer}. "
                 "Peak left camber: "
                 + _by_damper(reproduction, lambda d: lat[d]["peak_camber_L_deg"], "deg")
                 + ". Peak right camber: "
                 + _by_damper(reproduction, lambda d: lat[d]["peak_camber_R_deg"], "deg") + "."),
        "presets_sweep": ("Paper versus exact kinematics: peaks versus speed",
                          "Peaks of the road runs versus speed with the paper preset (solid: "
                          "small-angle chassis, linearized spindle kinematics, no convective "
                          "terms) and the exact preset (dashed), for each damper."),
        "presets_lateral": ("Paper versus exact kinematics: the lateral run",
                            "Roll, roll rate and camber of the lateral run with the two presets "
                            "(solid: paper, dashed: exact). MODEL.md 5 expects the largest "
                            "differences here: the paper's linearized linkage constraint drops "
                            "a term that grows with the chassis roll."),
    }
    return texts


def findings(reproduction, preset=None):
    """Each damper against the first one (the reference, e.g. the linear damper), in words."""
    s = reproduction.presets[preset or reproduction.preset].summary
    names = list(reproduction.dampers)
    ref, labels = names[0], reproduction.dampers
    speed = reproduction.settings["history_speed_m_s"]
    top = max(s["speeds"])

    def change(x, x_ref):
        if x_ref == 0:
            return f"{x:+.3g}"
        return f"{100.0 * (abs(x) - abs(x_ref)) / abs(x_ref):+.0f} %"

    def speed_text(v):
        return f"{v:g} m/s" if v is not None else f"none up to {top:g} m/s"

    lines = []
    for d in names[1:]:
        p, q = s["peaks_3ms"], s["lateral"]
        lines.append(
            f"{labels[d]} against {labels[ref]} (magnitudes of the peaks at {speed:g} m/s): "
            f"vertical acceleration {change(p['bump'][d]['z_s_ddot'], p['bump'][ref]['z_s_ddot'])}"
            f" on the bump, {change(p['pothole'][d]['z_s_ddot'], p['pothole'][ref]['z_s_ddot'])}"
            f" in the pothole; roll {change(p['bump'][d]['roll_deg'], p['bump'][ref]['roll_deg'])}"
            f" / {change(p['pothole'][d]['roll_deg'], p['pothole'][ref]['roll_deg'])}; "
            f"lift-off speed {speed_text(s['liftoff_speed']['bump'][d])} (bump) and "
            f"{speed_text(s['liftoff_speed']['pothole'][d])} (pothole), against "
            f"{speed_text(s['liftoff_speed']['bump'][ref])} and "
            f"{speed_text(s['liftoff_speed']['pothole'][ref])}; lateral step: peak roll "
            f"{change(q[d]['peak_roll_deg'], q[ref]['peak_roll_deg'])}, peak roll rate "
            f"{change(q[d]['peak_roll_rate_deg_s'], q[ref]['peak_roll_rate_deg_s'])}, steady "
            f"roll {q[d]['steady_roll_deg']:.3g} deg against {q[ref]['steady_roll_deg']:.3g} deg.")
    return tuple(lines)


def _headline_blocks(reproduction, report, preset=None):
    tables = headline_tables(reproduction, preset)
    captions = tables.pop("_captions")
    blocks = [report.Table(frame, caption=captions[key]) for key, frame in tables.items()]
    if len(reproduction.dampers) > 1:
        blocks.insert(0, report.Bullets(findings(reproduction, preset)))
    return blocks


def _dampers_table(reproduction):
    rows = []
    for name, row in reproduction.summary["dampers"].items():
        rows.append({"name (vehicle file)": name, "label": row["label"], "kind": row["kind"],
                     "zeta_c [-]": row["zeta_c"], "rho [-]": row["rho"],
                     "C_c [N s/m]": row["C_c_N_s_m"], "C_r [N s/m]": row["C_r_N_s_m"],
                     "equivalent linear [N s/m]": row["equivalent_linear_N_s_m"]})
    return pd.DataFrame(rows)


def _vehicle_parameters(vehicle):
    """Two tables: the vehicle-wide parameters and those of each corner."""
    body = pd.DataFrame([
        ("sprung mass", "m_s", vehicle.sprung.mass, "kg"),
        ("roll inertia about the CG", "I_x", vehicle.sprung.roll_inertia, "kg m^2"),
        ("CG height", "G_z", vehicle.sprung.cg[1], "m"),
        ("anti-roll bar rate", "K_tb", vehicle.anti_roll_bar.stiffness, "N m/rad"),
        ("anti-roll bar lever", "L_T", vehicle.anti_roll_bar.lever_length, "m"),
        ("critical damping", "C_crit", vehicle.critical_damping, "N s/m"),
        ("gravity", "g", vehicle.gravity, "m/s^2")],
        columns=["quantity", "symbol", "value", "unit"])
    corners = pd.DataFrame([
        (text, symbol, get(vehicle.left), get(vehicle.right), unit)
        for text, symbol, get, unit in (
            ("unsprung mass", "m_u", lambda c: c.unsprung_mass, "kg"),
            ("unsprung roll inertia", "I_ux", lambda c: c.unsprung_roll_inertia, "kg m^2"),
            ("spring rate (along the strut)", "K_s", lambda c: c.spring_rate, "N/m"),
            ("tire vertical stiffness", "K_t", lambda c: c.tire.vertical_stiffness, "N/m"),
            ("tire vertical damping", "C_t", lambda c: c.tire.vertical_damping, "N s/m"),
            ("tire lateral stiffness", "K_tl", lambda c: c.tire.lateral_stiffness, "N/m"),
            ("tire radius", "R", lambda c: c.tire.radius, "m"))],
        columns=["quantity", "symbol", "left", "right", "unit"])
    return body, corners


def _settings_text(reproduction):
    st = reproduction.settings
    s = reproduction.summary
    speeds = s["speeds"]
    road = st["road"]["bump"]
    return (
        f"Preset of Figs. 3-9: {reproduction.preset} (MODEL.md 5). Road runs: rounded pulse "
        f"(Eq. 19), z_0max = \u00b1{1e3 * abs(road['amplitude_m']):g} mm, x_d = "
        f"{road['x_d_m']:g} m, {road['wheel']} wheel, {st['road_duration_s']:g} s each, at "
        f"{len(speeds)} speeds from {min(speeds):g} to {max(speeds):g} m/s (peaks) and at "
        f"{st['history_speed_m_s']:g} m/s (time histories). Lateral runs: rounded step (Eq. 20), "
        f"A_max = {st['lateral']['a_max_m_s2']:g} m/s\u00b2, sigma = "
        f"{st['lateral']['sigma_1_s']:g} 1/s, {st['lateral_duration_s']:g} s. Every run starts "
        "from static equilibrium with the input at t = 0. Integration: compiled DOPRI5, rtol "
        f"{st['rtol']:g}, atol {st['atol']:g}, largest step {st['max_step']:g} s; peaks over the "
        f"output samples at {st['output_rate']:g} Hz.")


def _report(reproduction, names, report, folder):
    from .. import __version__

    s = reproduction.summary
    descriptions = figure_descriptions(reproduction)
    sections = [
        report.Section("The study", (
            report.Text(
                "The roll-plane kineto-dynamic half-car of Balike, Rakheja & Stiharu, run "
                "through the analyses of the paper (STUDIES.md): how the compression damping "
                "and the rebound/compression asymmetry of the strut damper change ride "
                "(sprung-mass vertical acceleration), roll, camber and load transfer, compared "
                "with the energy-equivalent linear damper, under a bump and a pothole at the "
                "right wheel and under a lateral-acceleration step."),
            report.Text(_settings_text(reproduction)),
            report.Bullets((
                "peak: the sample of largest magnitude over the run, with its sign",
                "roll: positive right side down; camber: SAE, top of the wheel outward positive",
                "NLT: normalized load transfer |F_tR \u2212 F_tL| / (F_tR + F_tL); 1 = a "
                "wheel has lifted off",
                f"jacking: mean roll-centre vertical displacement z_s over the last "
                f"{STEADY_WINDOW:g} s of a run (negative: the body sits lower)",
                "every figure's data is in the CSV file of the same name; all numbers are in "
                "summary.json")))),
        report.Section("Dampers compared", (
            report.Text("Both struts carry the damper; C_c and C_r are the compression and "
                        "rebound coefficients, rho = C_r / C_c, zeta_c = C_c / C_crit "
                        f"(C_crit = {reproduction.vehicle.critical_damping:g} N s/m). The "
                        "equivalent linear coefficient is (C_c + C_r) / 2 (MODEL.md 3.3)."),
            report.Table(_dampers_table(reproduction), digits=5))),
        report.Section("Headline numbers", tuple(_headline_blocks(reproduction, report))),
    ]
    for name in names:
        title, text = descriptions[name]
        if name == "presets_sweep":
            sections.append(report.Section(
                "Paper versus exact kinematics",
                (report.Text("The same runs with both presets. Differences below are exact "
                             "minus paper; percentages relative to the paper preset."),
                 report.Table(presets_comparison_table(reproduction), digits=4))))
        sections.append(report.Section(title, (
            report.Text(text),
            report.Figure.from_file(folder / f"{name}.png", caption=title,
                                    links=(("data, CSV", f"{name}.csv"),
                                           ("vector image, SVG", f"{name}.svg")))),
            anchor=name))
    if len(reproduction.presets) > 1:
        for p in list(reproduction.presets)[1:]:
            sections.append(report.Section(f"Headline numbers, {p} preset",
                                           tuple(_headline_blocks(reproduction, report, p))))
    sections.append(report.Section("Vehicle data", (
        report.Text(f"{s['vehicle']} (source: {s['vehicle_source']}): its parameters and the "
                    "data derived from them (rollplane.model.derived_data: roll centre, arm "
                    "lengths, motion ratio, static equilibrium), SI units."),
        report.Table(_vehicle_parameters(reproduction.vehicle)[0], digits=6,
                     caption="Vehicle parameters (for the default vehicle: Table 1 of the paper)"),
        report.Table(_vehicle_parameters(reproduction.vehicle)[1], digits=6,
                     caption="Corner parameters"),
        report.Table(report.key_value_table(derived_data(reproduction.vehicle),
                                            exclude=("dampers", "damper", "name", "source")),
                     digits=6, zero_below=1e-12, caption="Derived data"))))
    facts = (("vehicle", s["vehicle"]), ("preset", ", ".join(reproduction.presets)),
             ("dampers", ", ".join(reproduction.dampers.values())),
             ("generated", time.strftime("%Y-%m-%d %H:%M:%S %Z")),
             ("software", f"rollplane {__version__}"))
    return report.Report("Asymmetric strut dampers on the roll-plane half-car: the paper's "
                         "analyses", tuple(sections),
                         subtitle="Figs. 3-9 of Balike, Rakheja & Stiharu, reproduced by "
                                  "'rollplane reproduce'", facts=facts)


def _write_html(reproduction, folder, names):
    from .. import report

    report.write_html(folder / "report.html", _report(reproduction, names, report, folder))


def _write_markdown(reproduction, folder):
    from .. import report

    s = reproduction.summary
    sections = [report.Section("Run", (report.Text(_settings_text(reproduction)),)),
                report.Section("Dampers compared",
                               (report.Table(_dampers_table(reproduction), digits=5),)),
                report.Section(f"Headline numbers ({reproduction.preset} preset)",
                               tuple(_headline_blocks(reproduction, report)))]
    if len(reproduction.presets) > 1:
        for p in list(reproduction.presets)[1:]:
            sections.append(report.Section(f"Headline numbers ({p} preset)",
                                           tuple(_headline_blocks(reproduction, report, p))))
        sections.append(report.Section("Paper versus exact kinematics", (
            report.Text("Exact minus paper; percentages relative to the paper preset."),
            report.Table(presets_comparison_table(reproduction)))))
    names = list(FIGURES) + [n for n in COMPARISON_FIGURES if n in reproduction.tables]
    descriptions = figure_descriptions(reproduction)
    sections.append(report.Section("Figures", (report.Bullets(tuple(
        f"{descriptions[n][0]}: {n}.png / {n}.svg, data {n}.csv" for n in names)),)))
    page = report.Report(f"rollplane reproduce: {s['vehicle']}", tuple(sections),
                         subtitle="Full report with figures: report.html; all numbers: "
                                  "summary.json.")
    report.write_markdown(folder / "summary.md", page)
