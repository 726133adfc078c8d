"""The paper's analyses on the whole vehicle, plus pitch: ``rollplane reproduce --model full``.

The half-car study (:mod:`rollplane.studies.reproduce`, STUDIES.md) run on the full vehicle
(FULLCAR.md), with the runs and the measures the roll-plane model cannot have:

- road: the rounded pulse (Eq. 19; +50 mm bump, -50 mm pothole, x_d = 0.4 m) under the FRONT
  RIGHT wheel; the rear right wheel meets it ``L / V`` later (wheelbase delay, FULLCAR.md 5); 3 s
  per run, over the speed sweep (peaks) and at 3 m/s (time histories);
- lateral: the 6 m/s^2 rounded step (Eq. 20) for 4 s;
- braking: a rounded step of longitudinal acceleration ``a_x = -6 m/s^2`` (FULLCAR.md 5, the Eq. 20
  form, sigma as the lateral step's) for 4 s: peak and steady pitch, pitch rate and the dive of each
  axle;
- the bounce (heave) and pitch modes of the linearized vehicle with their nodes
  (:func:`bounce_pitch_modes`, FULLCAR.md 7.5);

each with the three damper pairs of STUDIES.md (``linear``, ``bilinear_0.2_2``, ``bilinear_0.1_5``,
built on each axle's own critical damping), one damper on all four struts.

Measures as the half-car's (peak: the signed sample of largest magnitude; lift-off speed: the
lowest speed at which the peak NLT reaches 1, here per axle, ``nlt_front``/``nlt_rear``;
jacking and steady values: means over the last 0.5 s), plus: pitch ``pitch_deg`` positive nose
DOWN (FULLCAR.md 1); the dive of an axle, ``dive = -z_axle`` [mm], positive when the body goes
down at that axle (``z_front``/``z_rear``: the roll-centre heave at the axle station).
"""
from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from importlib import import_module
from types import MappingProxyType

import numpy as np
import pandas as pd

from ..results import UNITS, write_atomic, write_json
from ..solve import (DEFAULT_ATOL, DEFAULT_MAX_STEP, DEFAULT_OUTPUT_RATE, DEFAULT_RTOL)
from .reproduce_report import figure_section
# the half-car study's module (the package exports its function under the same name)
base = import_module(".reproduce", __package__)

ROAD_WHEEL = "FR"                 # the excited wheel; the rear right one meets its pulse L/V later
AXLES = ("front", "rear")
CORNERS = ("FL", "FR", "RL", "RR")
PEAK_MEASURES = ("z_s_ddot", "roll_deg", "pitch_deg", *(f"camber_{c}_deg" for c in CORNERS),
                 "nlt_front", "nlt_rear")
LAYOUT = base.SummaryLayout(PEAK_MEASURES,
                            ("roll_rate_deg_s", "pitch_deg",
                             *(f"camber_{c}_deg" for c in CORNERS)),
                            {axle: f"nlt_{axle}" for axle in AXLES})
PRESET_CHOICES = ("paper", "exact")
BRAKING_DURATION = 4.0            # [s], as the lateral run
BODY_MODES = ("heave", "pitch")   # the bounce-pitch pair of linear.modes (bounce = heave)
FIGURES = ("fig3", "fig4", "rear_wheel", "fig5", "fig6", "fig7", "fig8", "fig9",
           "braking_pitch", "braking_dive", "modes")
MODE_SHAPE_POINTS = 41            # samples of a mode's body line along x


@dataclass(frozen=True)
class FullReproduction:
    """Everything :func:`reproduce_full` computed.

    Attributes
    ----------
    vehicle : FullVehicle
    preset : str
        ``paper`` or ``exact`` (MODEL.md 5, FULLCAR.md 2-3).
    results : PresetResults
        The runs: ``sweep`` (one row per road run of the speed sweep: ``peak_<signal>``,
        ``jacking_m``) and ``histories`` ``{(input, damper): SimulationResult}`` for ``bump``,
        ``pothole`` (at the history speed), ``lateral`` and ``braking``.
    modes : mapping damper -> {"heave": Mode, "pitch": Mode}
        The bounce-pitch modes of the linearized vehicle with that damper pair
        (:func:`bounce_pitch_modes`); empty when the study ran with ``modes=False``.
    dampers : mapping str -> str
        Damper name -> legend label, in plotting order.
    tables : mapping str -> pandas.DataFrame
        The data of every figure (:data:`FIGURES`), tidy: one row per sample, speed or point.
    summary : dict
        The content of ``summary.json`` (docs/studies.md, "Full vehicle").
    settings : dict
        Speeds, durations, inputs and solver options used.
    """

    vehicle: object
    preset: str
    results: base.PresetResults
    modes: MappingProxyType
    dampers: MappingProxyType
    tables: MappingProxyType
    summary: dict
    settings: dict = field(default_factory=dict)

    def to_pandas(self):
        """The road sweep: one row per (input, damper, speed) run, ``peak_<signal>`` columns."""
        return self.results.sweep.copy()

    def write(self, out, *, progress=False):
        """Write the files into folder ``out`` (see :func:`write_full_reproduction`)."""
        return write_full_reproduction(self, out, progress=progress)


# --- running ---------------------------------------------------------------------------------

def reproduce_full(vehicle=None, *, preset="paper", speeds=base.DEFAULT_SPEEDS,
                   dampers=base.DEFAULT_DAMPERS, history_speed=base.HISTORY_SPEED,
                   amplitude=None, x_d=None, a_max=None, sigma=None, a_x=None,
                   road_duration=base.ROAD_DURATION, lateral_duration=base.LATERAL_DURATION,
                   braking_duration=BRAKING_DURATION, output_rate=DEFAULT_OUTPUT_RATE,
                   rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, max_step=DEFAULT_MAX_STEP, modes=True,
                   progress=False, out=None):
    """Run the paper's analyses and the pitch analyses on a full vehicle and return their data.

    Parameters
    ----------
    vehicle : FullVehicle or str or Path, optional
        The full vehicle, or its vehicle file (``model = "full"``); default: the built-in full
        vehicle (FULLCAR.md 4).
    preset : {"paper", "exact"}
        Model preset (MODEL.md 5).
    speeds : sequence of float
        Forward speeds of the road sweep [m/s]; default 3 to 15 by 0.5.
    dampers : sequence of str
        Damper names present on both axles (default the three of STUDIES.md); each is put on all
        four struts.
    history_speed : float
        Speed of the road time histories and of ``peaks_3ms`` [m/s]; STUDIES.md: 3.
    amplitude, x_d : float, optional
        Pulse height / depth [m] and length [m]; defaults of :func:`rollplane.simulate`
        (0.05, 0.4).
    a_max : float, optional
        Lateral step [m/s^2]; default 6.
    sigma : float, optional
        Rate parameter of the lateral and the braking step [1/s]; default 10.
    a_x : float, optional
        Longitudinal acceleration of the braking step [m/s^2] (negative: braking); default -6.
    road_duration, lateral_duration, braking_duration : float
        Length of the runs [s]; defaults 3, 4, 4.
    output_rate : float
        Output samples per second [Hz].
    rtol, atol, max_step : float
        Integrator tolerances and largest step [s].
    modes : bool
        Compute the bounce-pitch modes (:func:`bounce_pitch_modes`, one linearization per damper);
        False leaves out ``summary["pitch"]["modes"]`` and the ``modes`` figure.
    progress : bool
        Show progress bars.
    out : str or Path, optional
        Also write the files into this folder (:func:`write_full_reproduction`).

    Returns
    -------
    FullReproduction

    Raises
    ------
    ValueError
        For a bad option (the message names it).
    SimulationError
        If a run fails.
    """
    from ..vehicle import FullVehicle, load_vehicle

    if preset not in PRESET_CHOICES:
        raise ValueError(f"preset must be one of {PRESET_CHOICES} for the full vehicle, got "
                         f"{preset!r}")
    if vehicle is None:
        vehicle = load_vehicle(model="full")
    elif isinstance(vehicle, (str, os.PathLike)):
        vehicle = load_vehicle(vehicle)
    if not isinstance(vehicle, FullVehicle):
        raise TypeError("vehicle must be a full vehicle (FullVehicle or a file with model = "
                        f"\"full\"), got {type(vehicle).__name__}; the half-car's study is "
                        "rollplane.studies.reproduce")
    speeds = base._check_speeds(speeds)
    damper_names = base._check_dampers(dampers, vehicle, available_dampers(vehicle))
    for name, value in (("history_speed", history_speed), ("road_duration", road_duration),
                        ("lateral_duration", lateral_duration),
                        ("braking_duration", braking_duration)):
        base._positive(name, value)
        if name.endswith("duration") and value <= base.STEADY_WINDOW:
            raise ValueError(f"{name} must exceed the {base.STEADY_WINDOW:g} s averaging window "
                             f"of jacking and steady values, got {value!r} s")
    if out is not None:
        base.check_output_folder(out)
    pulse = {"amplitude": amplitude, "x_d": x_d, "wheel": ROAD_WHEEL}
    step = {"a_max": a_max, "sigma": sigma}
    braking = {"input": "braking", "a_x": a_x, "sigma": sigma, "duration": braking_duration}
    solver = {"output_rate": output_rate, "rtol": rtol, "atol": atol, "max_step": max_step}
    results = base.run_study(vehicle, (preset,), damper_names, speeds,
                             history_speed=history_speed, road_duration=road_duration,
                             lateral_duration=lateral_duration, pulse=pulse, step=step,
                             solver=solver, progress=progress, layout=LAYOUT,
                             extra_histories=(("braking", braking),))[preset]
    found = ({d: bounce_pitch_modes(vehicle, preset=preset, damper=d) for d in damper_names}
             if modes else {})
    labels = base._damper_labels(vehicle, damper_names, vehicle.front.dampers)
    first = damper_names[0]
    settings = {
        "model": "full", "presets": [preset], "speeds_m_s": list(speeds),
        "history_speed_m_s": history_speed, "road_duration_s": road_duration,
        "lateral_duration_s": lateral_duration, "braking_duration_s": braking_duration,
        "averaging_window_s": base.STEADY_WINDOW,
        "road": {inp: results.histories[(inp, first)].metadata["road"]
                 for inp in base.ROAD_INPUTS},
        "lateral": results.histories[("lateral", first)].metadata["lateral"],
        "braking": results.histories[("braking", first)].metadata["longitudinal"],
        "wheelbase_m": vehicle.wheelbase, "wheelbase_delay_s": vehicle.wheelbase / history_speed,
        "x_front_axle_m": vehicle.front.x, "x_rear_axle_m": vehicle.rear.x,
        **solver,
    }
    summary = _summary(vehicle, preset, results, found, labels, settings)
    tables = _tables(results, damper_names, found, vehicle)
    reproduction = FullReproduction(vehicle, preset, results, MappingProxyType(found),
                                    MappingProxyType(labels), MappingProxyType(tables), summary,
                                    settings)
    if out is not None:
        write_full_reproduction(reproduction, out, progress=progress)
    return reproduction


def available_dampers(vehicle):
    """Damper names defined on both axles of a full vehicle, in the front axle's order."""
    return {name: damper for name, damper in vehicle.front.dampers.items()
            if name in vehicle.rear.dampers}


def bounce_pitch_modes(vehicle, *, preset="paper", damper=None):
    """The bounce (heave) and pitch modes of the linearized full vehicle (FULLCAR.md 7.5).

    Parameters
    ----------
    vehicle : FullVehicle
    preset : {"paper", "exact"}
        Model preset of the linearization.
    damper : str, optional
        Damper name on all four struts (each replaced by its linear equivalent); default: the
        vehicle's own.

    Returns
    -------
    dict
        ``{"heave": Mode, "pitch": Mode}`` (:class:`rollplane.linear.Mode`, with the natural
        frequency [Hz], damping ratio [-] and ``node_x_m``, the station of the mode's centre of
        oscillation, x forward from the CG [m]).

    Raises
    ------
    ValueError
        If the linear model has no heave or no pitch mode.
    """
    from .. import linear

    options = {"preset": preset} if damper is None else {"preset": preset, "damper": damper}
    found = {mode.name: mode for mode in linear.modes(vehicle, **options)}
    missing = [name for name in BODY_MODES if name not in found]
    if missing:
        raise ValueError(f"modes: the linearized vehicle has no {' and no '.join(missing)} mode "
                         f"(modes found: {', '.join(found)})")
    return {name: found[name] for name in BODY_MODES}


def dive_mm(z_axle):
    """Dive of an axle [mm] from its roll-centre heave ``z_axle`` [m]: positive when the body goes
    down at that axle (``dive = -z_axle``)."""
    return -1e3 * np.asarray(z_axle, dtype=float)


# --- the numbers -----------------------------------------------------------------------------

def _pitch_summary(result):
    """Braking run -> the ``pitch`` numbers of one damper (docs/studies.md)."""
    peaks = result.peaks()
    window = base.STEADY_WINDOW
    block = {"peak_pitch_deg": peaks["pitch_deg"],
             "steady_pitch_deg": result.tail_mean("pitch_deg", window),
             "peak_pitch_rate_deg_s": peaks["pitch_rate_deg_s"]}
    for axle in AXLES:
        # the signed peak of -z is minus the signed peak of z
        block[f"dive_{axle}_mm"] = {
            "peak": float(dive_mm(peaks[f"z_{axle}"])),
            "steady": float(dive_mm(result.tail_mean(f"z_{axle}", window)))}
    block["peak_llt"] = peaks["llt"]
    block["steady_llt"] = result.tail_mean("llt", window)
    return block


def _mode_summary(pair):
    rows = {name: {"f_n_Hz": mode.natural_frequency, "zeta": mode.damping_ratio,
                   "f_damped_Hz": mode.damped_frequency, "node_x_m": mode.node_x_m}
            for name, mode in pair.items()}
    rows["pitch_to_heave_frequency_ratio"] = (pair["pitch"].natural_frequency
                                              / pair["heave"].natural_frequency)
    return rows


def _summary(vehicle, preset, results, modes, labels, settings):
    from .. import __version__

    s = results.summary
    jacking = dict(s["jacking_mm"])
    jacking["braking"] = {d: 1e3 * results.histories[("braking", d)].tail_mean(
        "z_s", base.STEADY_WINDOW) for d in labels}
    pitch = {"braking": {d: _pitch_summary(results.histories[("braking", d)]) for d in labels}}
    if modes:
        pitch["modes"] = {d: _mode_summary(pair) for d, pair in modes.items()}
    window = base.STEADY_WINDOW
    speed = settings["history_speed_m_s"]
    return {
        "generator": f"rollplane {__version__} reproduce --model full",
        "model": "full",
        "vehicle": vehicle.name,
        "vehicle_source": vehicle.source,
        **s,
        "jacking_mm": jacking,
        "pitch": pitch,
        "dampers": {name: {"label": label,
                           **{axle.name: base.damper_row(axle.dampers[name],
                                                         axle.critical_damping, label)
                              for axle in (vehicle.front, vehicle.rear)}}
                    for name, label in labels.items()},
        "units": {**{m: UNITS[m] for m in PEAK_MEASURES}, "jacking_mm": "mm",
                  "liftoff_speed": "m/s", "speeds": "m/s",
                  **{f"peak_{m}": UNITS[m] for m in ("roll_deg", *LAYOUT.lateral_signals)},
                  "steady_roll_deg": "deg", "peak_pitch_deg": "deg", "steady_pitch_deg": "deg",
                  "peak_pitch_rate_deg_s": "deg/s", "dive_front_mm": "mm",
                  "dive_rear_mm": "mm", "peak_llt": "-", "steady_llt": "-", "f_n_Hz": "Hz",
                  "f_damped_Hz": "Hz", "zeta": "-", "node_x_m": "m"},
        "definitions": {
            "peak": "sample of largest magnitude, signed (MODEL.md 8)",
            "peaks_3ms": f"peaks of the road runs at V = {speed:g} m/s (pulse under the "
                         f"{ROAD_WHEEL} wheel; the RR wheel meets it L/V later)",
            "liftoff_speed": "per axle: lowest speed of 'speeds' at which the peak NLT of that "
                             "axle reaches 1; null: no lift-off at these speeds",
            "jacking_mm": f"mean z_s (body heave at the CG station) over the last {window:g} s "
                          "of a run",
            "steady_roll_deg": f"mean roll angle over the last {window:g} s of the lateral run",
            "pitch_deg": "pitch angle, positive nose down (FULLCAR.md 1)",
            "steady_pitch_deg": f"mean pitch over the last {window:g} s of the braking run",
            "dive_front_mm": "dive of the front axle = -z_front: positive when the body goes "
                             "down there; peak (signed) and steady (mean over the last "
                             f"{window:g} s) of the braking run",
            "dive_rear_mm": "dive of the rear axle = -z_rear (negative: the rear rises)",
            "llt": "longitudinal load transfer less its static value (FULLCAR.md 6)",
            "modes": "bounce (heave) and pitch modes of the model linearized about static "
                     "equilibrium, each damper replaced by its energy-equivalent linear one; "
                     "node_x_m: station of the mode's centre of oscillation, x forward from the "
                     "CG (front axle at +a, rear at -b)",
        },
        "settings": settings,
    }


# --- the figures' tables ---------------------------------------------------------------------

def _tables(results, dampers, modes, vehicle):
    road = [(inp, d) for inp in base.ROAD_INPUTS for d in dampers]
    lateral = [("lateral", d) for d in dampers]
    braking = [("braking", d) for d in dampers]
    nlt = base._sweep_frame(results, ("nlt_front", "nlt_rear"))
    for axle in AXLES:
        nlt[f"lifted_off_{axle}"] = nlt[f"peak_nlt_{axle}"] >= base.LIFTOFF_NLT
    dive = base._history_frame(results, braking, ("a_x", "z_front", "z_rear"))
    for axle in AXLES:
        dive[f"dive_{axle}_mm"] = dive_mm(dive[f"z_{axle}"])
    tables = {
        "fig3": base._history_frame(results, road, ("z_s_ddot", "roll_deg", "pitch_deg",
                                                    "z_0FR")),
        "fig4": base._history_frame(results, road, ("camber_FL_deg", "camber_FR_deg", "z_0FR")),
        "rear_wheel": base._history_frame(results, road, ("F_tFR", "F_tRR", "camber_RR_deg",
                                                          "z_0FR", "z_0RR")),
        "fig5": base._sweep_frame(results, ("z_s_ddot", "roll_deg", "pitch_deg")),
        "fig6": base._sweep_frame(results, ("camber_FL_deg", "camber_FR_deg")),
        "fig7": nlt,
        "fig8": base._history_frame(results, lateral, ("a_y", "roll_deg", "roll_rate_deg_s")),
        "fig9": base._history_frame(results, lateral, ("a_y", "camber_FL_deg",
                                                       "camber_FR_deg")),
        "braking_pitch": base._history_frame(results, braking, ("a_x", "pitch_deg",
                                                                "pitch_rate_deg_s")),
        "braking_dive": dive,
    }
    for name in ("fig8", "fig9", "braking_pitch", "braking_dive"):
        tables[name] = tables[name].drop(columns="input")
    if modes:
        tables["modes"] = _modes_frame(modes, vehicle)
    return tables


def _modes_frame(modes, vehicle):
    """The bounce-pitch modes' body lines: relative vertical displacement along x.

    A rigid body's vertical displacement is linear in x and zero at the node, so a mode's line is
    ``(x - node) / (x_front - node)`` (1 at the front axle), scaled to a largest magnitude of 1
    over the wheelbase; a node at infinity (pure heave) gives 1 everywhere.
    """
    x_front, x_rear = vehicle.front.x, vehicle.rear.x
    margin = 0.15 * (x_front - x_rear)
    x = np.linspace(x_rear - margin, x_front + margin, MODE_SHAPE_POINTS)
    span = (x >= x_rear - 1e-12) & (x <= x_front + 1e-12)
    rows = []
    for damper, pair in modes.items():
        for name, mode in pair.items():
            node = mode.node_x_m
            if node is None or not math.isfinite(node):
                line = np.ones_like(x)
            else:
                line = (x - node) / ((x_front - node) or 1.0)
                line = line / np.max(np.abs(line[span]))
            rows.append(pd.DataFrame({
                "damper": damper, "mode": name, "f_n_Hz": mode.natural_frequency,
                "zeta": mode.damping_ratio, "node_x_m": node, "x_m": x,
                "relative_displacement": line}))
    return pd.concat(rows, ignore_index=True)


# --- headline tables (summary.md, report.html, CLI) ------------------------------------------

def headline_tables(reproduction):
    """The headline numbers as DataFrames (column names carry the units).

    Returns
    -------
    dict
        ``peaks`` (road runs at the history speed), ``liftoff`` (per axle), ``lateral``,
        ``braking`` (pitch and dive), ``modes`` (when computed), and ``_captions``.
    """
    s = reproduction.summary
    labels = reproduction.dampers
    speed = reproduction.settings["history_speed_m_s"]
    window = base.STEADY_WINDOW
    top = max(s["speeds"])
    peaks = pd.DataFrame([{
        "input": inp, "damper": labels[d],
        "z_s_ddot [m/s^2]": p["z_s_ddot"], "roll [deg]": p["roll_deg"],
        "pitch [deg]": p["pitch_deg"], "camber FL [deg]": p["camber_FL_deg"],
        "camber FR [deg]": p["camber_FR_deg"], "camber RR [deg]": p["camber_RR_deg"],
        "NLT front [-]": p["nlt_front"], "NLT rear [-]": p["nlt_rear"],
        "jacking [mm]": s["jacking_mm"][inp][d]}
        for inp in base.ROAD_INPUTS for d in labels
        for p in (s["peaks_3ms"][inp][d],)])
    liftoff = pd.DataFrame([{
        "damper": labels[d],
        **{f"{inp}, {axle} [m/s]": (f"{v:g}" if (v := s["liftoff_speed"][inp][d][axle])
                                    is not None else f"none up to {top:g}")
           for inp in base.ROAD_INPUTS for axle in AXLES}} for d in labels])
    lateral = pd.DataFrame([{
        "damper": labels[d], "peak roll [deg]": q["peak_roll_deg"],
        "steady roll [deg]": q["steady_roll_deg"],
        "peak roll rate [deg/s]": q["peak_roll_rate_deg_s"],
        "peak pitch [deg]": q["peak_pitch_deg"],
        "peak camber FL [deg]": q["peak_camber_FL_deg"],
        "peak camber FR [deg]": q["peak_camber_FR_deg"],
        "jacking [mm]": s["jacking_mm"]["lateral"][d]}
        for d in labels for q in (s["lateral"][d],)])
    braking = pd.DataFrame([{
        "damper": labels[d], "peak pitch [deg]": b["peak_pitch_deg"],
        "steady pitch [deg]": b["steady_pitch_deg"],
        "peak pitch rate [deg/s]": b["peak_pitch_rate_deg_s"],
        "front dive peak [mm]": b["dive_front_mm"]["peak"],
        "front dive steady [mm]": b["dive_front_mm"]["steady"],
        "rear dive peak [mm]": b["dive_rear_mm"]["peak"],
        "rear dive steady [mm]": b["dive_rear_mm"]["steady"]}
        for d in labels for b in (s["pitch"]["braking"][d],)])
    a_x = reproduction.settings["braking"]["a_max_m_s2"]
    tables = {"peaks": peaks, "liftoff": liftoff, "lateral": lateral, "braking": braking}
    captions = {
        "peaks": f"Peaks (signed) of the road runs at V = {speed:g} m/s (pulse under the front "
                 f"right wheel) and the jacking (mean z_s over the last {window:g} s)",
        "liftoff": "Lift-off speed per axle: lowest speed of the sweep at which a wheel of that "
                   "axle lifts off (peak NLT of the axle = 1)",
        "lateral": f"Lateral run: peaks, steady roll (mean over the last {window:g} s) and "
                   "jacking",
        "braking": f"Braking run (a_x = {a_x:g} m/s\u00b2): pitch (positive nose down), "
                   "pitch rate and dive of each axle (positive: the body goes down there); "
                   f"steady = mean over the last {window:g} s"}
    if "modes" in s["pitch"]:
        tables["modes"] = pd.DataFrame([{
            "damper": labels[d], "mode": "bounce (heave)" if name == "heave" else name,
            "f_n [Hz]": m[name]["f_n_Hz"], "zeta [-]": m[name]["zeta"],
            "node x [m]": m[name]["node_x_m"]}
            for d, m in s["pitch"]["modes"].items() for name in BODY_MODES])
        captions["modes"] = ("Bounce-pitch modes of the linearized vehicle: natural frequency, "
                             "damping ratio and node (centre of oscillation, x forward from "
                             f"the CG; front axle at {reproduction.vehicle.front.x:+g} m, rear "
                             f"at {reproduction.vehicle.rear.x:+g} m)")
    tables["_captions"] = captions
    return tables


# --- writing ---------------------------------------------------------------------------------

def write_full_reproduction(reproduction, out, *, progress=False):
    """Write the figures, tables, summaries and report of ``reproduction`` into folder ``out``.

    Files: ``<figure>.png|svg|csv`` for each of :data:`FIGURES` (``modes`` only when computed),
    ``summary.json``, ``summary.md``, ``report.html``; the folder is replaced as a whole,
    atomically, as the half-car's (:func:`rollplane.studies.reproduce.write_folder`).

    Returns
    -------
    Path
        ``out``.
    """
    return base.write_folder(out, lambda folder: _write_files(reproduction, folder, progress))


def figure_names(reproduction):
    """The figures of this study, in report order."""
    return [name for name in FIGURES if name in reproduction.tables]


def _write_files(reproduction, folder, progress):
    from tqdm.auto import tqdm

    from ..plots import save_figure

    names = figure_names(reproduction)
    steps = [(name, lambda name=name: base.write_table_and_figure(
        reproduction.tables[name], lambda: build_figure(reproduction, name), folder / name,
        save_figure)) for name in names]
    steps += [("summary.json", lambda: write_json(folder / "summary.json", reproduction.summary)),
              ("summary.md", lambda: _write_markdown(reproduction, folder, names)),
              ("report.html", lambda: _write_html(reproduction, folder, names)),
              (base.MARKER_FILE, lambda: write_atomic(folder / base.MARKER_FILE, lambda h: h.write(
                  f"{reproduction.summary['generator']}\n")))]
    with tqdm(steps, desc="writing", unit="file", disable=not progress, leave=False) as bar:
        for name, step in bar:
            bar.set_postfix_str(name)
            step()


def _input_titles(reproduction):
    road = reproduction.settings["road"]
    return {inp: f"{inp} {1e3 * road[inp]['amplitude_m']:+g} mm, {road[inp]['wheel']} wheel"
            for inp in base.ROAD_INPUTS}


def build_figure(reproduction, name):
    """The matplotlib Figure ``name`` (one of :func:`figure_names`)."""
    from ..plots import reproduce_full as figures

    table = reproduction.tables[name]
    dampers = dict(reproduction.dampers)
    inputs = _input_titles(reproduction)
    st = reproduction.settings
    speed = st["history_speed_m_s"]
    a_max = st["lateral"]["a_max_m_s2"]
    a_x = st["braking"]["a_max_m_s2"]
    inner = "left" if a_max > 0 else "right"
    builders = {
        "fig3": lambda: figures.figure_3(table, dampers, inputs, speed),
        "fig4": lambda: figures.figure_4(table, dampers, inputs, speed),
        "rear_wheel": lambda: figures.rear_wheel_figure(table, dampers, inputs, speed,
                                                        st["wheelbase_delay_s"]),
        "fig5": lambda: figures.figure_5(table, dampers, inputs),
        "fig6": lambda: figures.figure_6(table, dampers, inputs),
        "fig7": lambda: figures.figure_7(table, dampers, inputs,
                                         reproduction.summary["liftoff_speed"]),
        "fig8": lambda: figures.figure_8(table, dampers, a_max),
        "fig9": lambda: figures.figure_9(table, dampers, a_max, inner),
        "braking_pitch": lambda: figures.braking_pitch_figure(table, dampers, a_x),
        "braking_dive": lambda: figures.braking_dive_figure(table, dampers, a_x),
        "modes": lambda: figures.modes_figure(table, dampers, st["x_front_axle_m"],
                                              st["x_rear_axle_m"]),
    }
    return builders[name]()


# --- report ----------------------------------------------------------------------------------

def figure_descriptions(reproduction):
    """What each figure shows, with its key numbers: name -> (title, text)."""
    s = reproduction.summary
    st = reproduction.settings
    speed = st["history_speed_m_s"]
    speeds = s["speeds"]
    span = f"{min(speeds):g} to {max(speeds):g} m/s ({len(speeds)} speeds)"
    inputs = _input_titles(reproduction)
    road = f"a {inputs['bump']} (top row) and a {inputs['pothole']} (bottom row)"
    p3, lat, brk = s["peaks_3ms"], s["lateral"], s["pitch"]["braking"]
    a_max, a_x = st["lateral"]["a_max_m_s2"], st["braking"]["a_max_m_s2"]
    sigma = st["lateral"]["sigma_1_s"]
    delay = st["wheelbase_delay_s"]
    by = lambda getter, unit: base._by_damper(reproduction, getter, unit)  # noqa: E731
    liftoff = {inp: "; ".join(
        f"{label} front {_speed(s['liftoff_speed'][inp][d]['front'])}, rear "
        f"{_speed(s['liftoff_speed'][inp][d]['rear'])}"
        for d, label in reproduction.dampers.items()) for inp in base.ROAD_INPUTS}
    texts = {
        "fig3": (f"Fig. 3 (full vehicle) \u2014 vertical acceleration, roll and pitch at "
                 f"{speed:g} m/s",
                 f"Time histories at V = {speed:g} m/s of (a) the body's vertical acceleration "
                 "at the CG station, (b) roll (positive right side down) and (c) pitch "
                 f"(positive nose down) under {road}. Peak roll, bump: "
                 + by(lambda d: p3["bump"][d]["roll_deg"], "deg") + "; peak pitch, bump: "
                 + by(lambda d: p3["bump"][d]["pitch_deg"], "deg") + "."),
        "fig4": (f"Fig. 4 (full vehicle) \u2014 front camber at {speed:g} m/s",
                 "Camber variation (SAE) of (a) the front-left, unexcited wheel and (b) the "
                 "front-right, excited wheel, same runs as Fig. 3. Peak front-right camber, "
                 "bump: " + by(lambda d: p3["bump"][d]["camber_FR_deg"], "deg") + "; pothole: "
                 + by(lambda d: p3["pothole"][d]["camber_FR_deg"], "deg") + "."),
        "rear_wheel": (f"The rear right wheel meets the pulse L/V = {delay:.3g} s later",
                       f"Tire forces of (a) the front-right and (b) the rear-right wheel and "
                       f"(c) the rear-right camber, same runs as Fig. 3: the rear wheel runs "
                       f"over the front wheel's track and meets the pulse a wheelbase later, "
                       f"L/V = {st['wheelbase_m']:g} m / {speed:g} m/s = {delay:.3g} s "
                       "(dotted line)."),
        "fig5": ("Fig. 5 (full vehicle) \u2014 peaks versus speed",
                 f"Peak (signed) vertical acceleration (a), roll (b) and pitch (c) of each road "
                 f"run versus speed, {span}; top row bump, bottom row pothole."),
        "fig6": ("Fig. 6 (full vehicle) \u2014 peak front camber versus speed",
                 f"Peak camber variation of the front-left (a) and front-right (b) wheel versus "
                 f"speed, {span}."),
        "fig7": ("Fig. 7 (full vehicle) \u2014 peak load transfer per axle and lift-off speeds",
                 "Peak normalized load transfer of the front axle (top row) and the rear axle "
                 f"(bottom row) versus speed, {span}; NLT = 1: a wheel of that axle has left "
                 "the ground. Lift-off speeds, bump: " + liftoff["bump"] + ". Pothole: "
                 + liftoff["pothole"] + "."),
        "fig8": (f"Fig. 8 (full vehicle) \u2014 roll under a {a_max:g} m/s\u00b2 lateral step",
                 f"(a) Roll angle and (b) roll rate under the rounded-step lateral acceleration "
                 f"(Eq. 20, A_max = {a_max:g} m/s\u00b2, sigma = {sigma:g} 1/s). Peak roll: "
                 + by(lambda d: lat[d]["peak_roll_deg"], "deg") + ". Steady roll: "
                 + by(lambda d: lat[d]["steady_roll_deg"], "deg") + "."),
        "fig9": (f"Fig. 9 (full vehicle) \u2014 front camber under a {a_max:g} m/s\u00b2 "
                 "lateral step",
                 "Camber variation of the front-left and front-right wheel in the run of "
                 "Fig. 8. Peak front-right camber: "
                 + by(lambda d: lat[d]["peak_camber_FR_deg"], "deg") + "."),
        "braking_pitch": (f"Pitch under a {a_x:g} m/s\u00b2 braking step",
                          "(a) Pitch angle (positive nose down) and (b) pitch rate under a "
                          f"rounded step of longitudinal acceleration a_x = {a_x:g} m/s\u00b2 "
                          "(the inertial load at the CG, no anti-dive, FULLCAR.md 5). Peak "
                          "pitch: " + by(lambda d: brk[d]["peak_pitch_deg"], "deg")
                          + ". Steady pitch: " + by(lambda d: brk[d]["steady_pitch_deg"], "deg")
                          + ". Peak pitch rate: "
                          + by(lambda d: brk[d]["peak_pitch_rate_deg_s"], "deg/s") + "."),
        "braking_dive": ("Axle dive under braking",
                         "Dive of (a) the front and (b) the rear axle (the body's downward "
                         "displacement at the axle's roll centre, -z_axle; negative: the body "
                         "rises there), same runs. Steady front dive: "
                         + by(lambda d: brk[d]["dive_front_mm"]["steady"], "mm")
                         + ". Steady rear dive: "
                         + by(lambda d: brk[d]["dive_rear_mm"]["steady"], "mm") + "."),
    }
    if "modes" in s["pitch"]:
        m = s["pitch"]["modes"]
        texts["modes"] = (
            "Bounce and pitch modes and their nodes",
            "The body's vertical displacement along the wheelbase in the bounce (heave) and "
            "the pitch mode of the linearized vehicle (each damper by its energy-equivalent "
            "linear one), scaled to 1; the node (centre of oscillation, marked) is where the "
            "line crosses zero, Olley's flat-ride quantity. Bounce: "
            + by(lambda d: m[d]["heave"]["f_n_Hz"], "Hz") + ", node at "
            + by(lambda d: m[d]["heave"]["node_x_m"], "m") + ". Pitch: "
            + by(lambda d: m[d]["pitch"]["f_n_Hz"], "Hz") + ", node at "
            + by(lambda d: m[d]["pitch"]["node_x_m"], "m") + ".")
    return texts


def _speed(value):
    return "none" if value is None else f"{value:g} m/s"


def _dampers_table(reproduction):
    rows = []
    for name, entry in reproduction.summary["dampers"].items():
        for axle in AXLES:
            row = entry[axle]
            rows.append({"name (vehicle file)": name, "label": entry["label"], "axle": axle,
                         "kind": row["kind"], "zeta_c [-]": row["zeta_c"], "rho [-]": row["rho"],
                         "C_c [N s/m]": row["C_c_N_s_m"], "C_r [N s/m]": row["C_r_N_s_m"],
                         "equivalent linear [N s/m]": row["equivalent_linear_N_s_m"]})
    return pd.DataFrame(rows)


def _settings_text(reproduction):
    st = reproduction.settings
    speeds = reproduction.summary["speeds"]
    road = st["road"]["bump"]
    return (
        f"Preset: {reproduction.preset} (MODEL.md 5). Road runs: rounded pulse (Eq. 19), "
        f"z_0max = \u00b1{1e3 * abs(road['amplitude_m']):g} mm, x_d = {road['x_d_m']:g} m, under "
        f"the {road['wheel']} wheel (the rear right wheel meets it L/V later), "
        f"{st['road_duration_s']:g} s each, at {len(speeds)} speeds from {min(speeds):g} to "
        f"{max(speeds):g} m/s (peaks) and at {st['history_speed_m_s']:g} m/s (time histories). "
        f"Lateral runs: rounded step (Eq. 20), A_max = {st['lateral']['a_max_m_s2']:g} "
        f"m/s\u00b2, {st['lateral_duration_s']:g} s. Braking runs: rounded step of "
        f"a_x = {st['braking']['a_max_m_s2']:g} m/s\u00b2, {st['braking_duration_s']:g} s. "
        "Every run starts from static equilibrium with the input at t = 0. Integration: "
        f"compiled DOPRI5, rtol {st['rtol']:g}, atol {st['atol']:g}, largest step "
        f"{st['max_step']:g} s; peaks over the output samples at {st['output_rate']:g} Hz.")


def _headline_blocks(reproduction, report):
    tables = headline_tables(reproduction)
    captions = tables.pop("_captions")
    return [report.Table(frame, caption=captions[key]) for key, frame in tables.items()]


def _vehicle_blocks(reproduction, report):
    from ..models.fullcar import derived_data

    s = reproduction.summary
    return (report.Text(f"{s['vehicle']} (source: {s['vehicle_source']}): the data derived "
                        "from its parameters (rollplane.models.fullcar.derived_data: axle loads, roll "
                        "centres, motion ratios, static equilibrium), SI units."),
            report.Table(report.key_value_table(derived_data(reproduction.vehicle),
                                                exclude=("name", "source", "model")),
                         digits=6, zero_below=1e-12, caption="Vehicle data"))


def _report(reproduction, names, report, folder):
    from .. import __version__

    s = reproduction.summary
    descriptions = figure_descriptions(reproduction)
    window = base.STEADY_WINDOW
    sections = [
        report.Section("The study", (
            report.Text(
                "The paper's analyses of asymmetric strut dampers (Balike, Rakheja & Stiharu; "
                "STUDIES.md) run on the full-vehicle kineto-dynamic model (FULLCAR.md: body "
                "heave, pitch and roll on two double-wishbone axles), with the pitch analyses "
                "the roll-plane model cannot give: the braking step and the bounce-pitch "
                "modes. One damper pair on all four struts, built on each axle's critical "
                "damping."),
            report.Text(_settings_text(reproduction)),
            report.Bullets((
                "peak: the sample of largest magnitude over the run, with its sign",
                "roll: positive right side down; pitch: positive nose down; camber: SAE",
                "NLT per axle: |F_tR \u2212 F_tL| / (F_tR + F_tL) of that axle; 1 = a wheel "
                "has lifted off",
                "dive of an axle: \u2212z_axle, positive when the body goes down there",
                f"jacking and steady values: means over the last {window:g} s of a run",
                "every figure's data is in the CSV file of the same name; all numbers are in "
                "summary.json")))),
        report.Section("Dampers compared", (
            report.Text("C_c and C_r are the compression and rebound coefficients of each "
                        "axle's struts, rho = C_r / C_c, zeta_c = C_c / C_crit of that axle."),
            report.Table(_dampers_table(reproduction), digits=5))),
        report.Section("Headline numbers", tuple(_headline_blocks(reproduction, report))),
    ]
    if "modes" not in s["pitch"]:
        sections[-1] = report.Section("Headline numbers", (
            *_headline_blocks(reproduction, report),
            report.Text("The bounce-pitch modes were not computed (modes=False).")))
    for name in names:
        title, text = descriptions[name]
        sections.append(figure_section(report, folder, name, title, text))
    sections.append(report.Section("Vehicle data", _vehicle_blocks(reproduction, report)))
    facts = (("vehicle", s["vehicle"]), ("model", "full vehicle"),
             ("preset", reproduction.preset),
             ("dampers", ", ".join(reproduction.dampers.values())),
             ("generated", time.strftime("%Y-%m-%d %H:%M:%S %Z")),
             ("software", f"rollplane {__version__}"))
    return report.Report("Asymmetric strut dampers on the full vehicle: the paper's analyses "
                         "and pitch", tuple(sections),
                         subtitle="Figs. 3-9 of Balike, Rakheja & Stiharu on the whole vehicle, "
                                  "with braking and bounce-pitch, by 'rollplane reproduce "
                                  "--model full'", facts=facts)


def _write_html(reproduction, folder, names):
    from .. import report

    report.write_html(folder / "report.html", _report(reproduction, names, report, folder))


def _write_markdown(reproduction, folder, names):
    from .. import report

    s = reproduction.summary
    descriptions = figure_descriptions(reproduction)
    sections = [report.Section("Run", (report.Text(_settings_text(reproduction)),)),
                report.Section("Dampers compared",
                               (report.Table(_dampers_table(reproduction), digits=5),)),
                report.Section("Headline numbers",
                               tuple(_headline_blocks(reproduction, report))),
                report.Section("Figures", (report.Bullets(tuple(
                    f"{descriptions[n][0]}: {n}.png / {n}.svg, data {n}.csv" for n in names)),))]
    page = report.Report(f"rollplane reproduce --model full: {s['vehicle']}", tuple(sections),
                         subtitle="Full report with figures: report.html; all numbers: "
                                  "summary.json.")
    report.write_markdown(folder / "summary.md", page)
