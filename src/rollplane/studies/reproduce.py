"""The paper's analyses in one call: Figs. 3-9, their data, the headline numbers and a report.

STUDIES.md ("Figures of the paper") lists what the paper shows; :func:`reproduce` runs all of it
on one vehicle and returns the data (:class:`Reproduction`: the figures' tables, the summary);
the folder of ``rollplane reproduce`` (figures, their CSV tables, ``summary.json``, ``summary.md``,
a self-contained ``report.html``) is written by :func:`rollplane.writers.write_reproduction` (or
``Reproduction.write``), which draws the figures from these data.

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

The module's parts: :mod:`rollplane.studies.paper_study` (the runs and numbers, shared with the
full vehicle's study, every name of it importable from here) and this module, the half-car's
study (:func:`reproduce`, :class:`Reproduction`, its summary and figure tables). The words and
pages (headline tables, figure texts, the report) are the writer's,
:mod:`rollplane.writers.reproduce_report`.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from types import MappingProxyType

import pandas as pd

from ..results import UNITS, write_result
from ..solve import DEFAULT_ATOL, DEFAULT_MAX_STEP, DEFAULT_OUTPUT_RATE, DEFAULT_RTOL
from ..vehicle import Vehicle, load_vehicle
from .paper_study import (COMPARISON_FIGURES, DEFAULT_DAMPERS, DEFAULT_SPEEDS,  # noqa: F401
                          FIGURES, HALF_CAR_LAYOUT, HISTORY_SIGNALS, HISTORY_SPEED,
                          LATERAL_DURATION, LATERAL_MEASURES, LIFTOFF_NLT, PEAK_MEASURES,
                          PRESET_CHOICES, PRESETS, ROAD_DURATION, ROAD_INPUTS, STEADY_WINDOW,
                          PresetResults, SummaryLayout, _check_dampers, _check_speeds,
                          _damper_labels, _damper_row, _history_frame, _liftoff, _positive,
                          _preset_summary, _raise_for_failures, _sweep_frame, damper_row,
                          liftoff_speed, run_study)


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

    def to_pandas(self):
        """The road sweep of the main preset: one row per (input, damper, speed) run,
        ``peak_<signal>`` and ``jacking_m`` columns (a copy)."""
        return self.presets[self.preset].sweep.copy()

    def write(self, out, *, progress=False):
        """Write the folder of ``rollplane reproduce`` into ``out``
        (:func:`rollplane.writers.write_reproduction`)."""
        return write_result(self, out, progress=progress)


# --- running ---------------------------------------------------------------------------------

def reproduce(vehicle=None, *, preset="paper", speeds=DEFAULT_SPEEDS, dampers=DEFAULT_DAMPERS,
              history_speed=HISTORY_SPEED, amplitude=None, x_d=None, a_max=None, sigma=None,
              road_duration=ROAD_DURATION, lateral_duration=LATERAL_DURATION,
              output_rate=DEFAULT_OUTPUT_RATE, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL,
              max_step=DEFAULT_MAX_STEP, progress=False):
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
        Show progress bars of the sweep.

    Returns
    -------
    Reproduction
        Its folder is written by :func:`rollplane.writers.write_reproduction`
        (``Reproduction.write``).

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
    return reproduction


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


# --- the figures' tables ---------------------------------------------------------------------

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
