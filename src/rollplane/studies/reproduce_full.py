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

The study returns data (:class:`FullReproduction`); its folder is written by
:func:`rollplane.writers.write_full_reproduction`, the headline tables and the report are
:mod:`rollplane.writers.reproduce_full`'s.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from importlib import import_module
from types import MappingProxyType

import numpy as np
import pandas as pd

from ..results import UNITS, write_result
from ..solve import (DEFAULT_ATOL, DEFAULT_MAX_STEP, DEFAULT_OUTPUT_RATE, DEFAULT_RTOL)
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
        """Write the folder of ``rollplane reproduce --model full`` into ``out``
        (:func:`rollplane.writers.write_full_reproduction`)."""
        return write_result(self, out, progress=progress)


# --- running ---------------------------------------------------------------------------------

def reproduce_full(vehicle=None, *, preset="paper", speeds=base.DEFAULT_SPEEDS,
                   dampers=base.DEFAULT_DAMPERS, history_speed=base.HISTORY_SPEED,
                   amplitude=None, x_d=None, a_max=None, sigma=None, a_x=None,
                   road_duration=base.ROAD_DURATION, lateral_duration=base.LATERAL_DURATION,
                   braking_duration=BRAKING_DURATION, output_rate=DEFAULT_OUTPUT_RATE,
                   rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, max_step=DEFAULT_MAX_STEP, modes=True,
                   progress=False):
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

    Returns
    -------
    FullReproduction
        Its folder is written by :func:`rollplane.writers.write_full_reproduction`
        (``FullReproduction.write``).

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
