"""Measured runs: a rig or road test read from where it lives, checked, compared with the model.

A measured run is a file -- ASAM MDF4 (``.mf4``/``.mdf``, read through asammdf), CSV or Parquet --
and, when its channels are not named like the model's signals, a channel map (a TOML file,
:mod:`.channels`) that says which channel is which input and output of the model and, where the
file's unit is missing or wrong, in which unit. Units are converted by pint; channels at
different rates are resampled onto one uniform grid at the model's output rate; channels not in
the map are ignored and listed (``run.info["ignored_channels"]``). Without a map a channel whose
name is a model signal is taken as it is: every column of a table must then be one (a typo is
refused with a suggestion), while an MDF file's other channels are ignored and listed.

The run's inputs are the model's ``MEASURED_INPUTS`` (the half-car's ``z_0L``, ``z_0R``,
``a_y``; the full vehicle's ``z_0FL`` ... ``z_0RR``, ``a_y``, ``a_x``), its outputs the model's
output columns in their units (MODEL.md 8, FULLCAR.md 6), and body-point accelerometers
``a_z@LABEL``. A run starts at rest in static equilibrium at its first sample (or at ``start``),
which is the model's ``t = 0``. How the inputs drive the model is the run's kind, from the model
module's ``RUN_KINDS``: the half-car's ``road``; the full vehicle's four-post ``rig`` (each wheel
its own post, no wheelbase delay) and ``road`` (the road under the front wheels, the rear
following by ``L / V``).

Everything that would make a comparison meaningless is refused with a :class:`MeasuredRunError`
whose one-line message names the file, the channel, the unit or the row (docs/calibration.md).

Modules: :mod:`.run` (the run as arrays and its checks), :mod:`.readers` (MDF, CSV, Parquet),
:mod:`.channels` (channel maps, units), :mod:`.signals` (resampling, filters, start trim, time
offset), :mod:`.compare` (the model against the runs).
"""
from __future__ import annotations

from pathlib import Path

from .. import models

from .channels import (ChannelMap, ChannelMapError, SignalSpec, channel_map, identity_map,
                       read_channel_map, read_signal, to_si)
from .compare import (Comparison, channel_metrics, check_model, compare, load_runs,
                      predictions_at, run_delay, simulate_runs)
from .readers import Recording, open_recording, split_header
from .run import (ACCELEROMETER_PREFIX, DEFAULT_RTOL, INPUT_COLUMNS, MIN_SAMPLES, TIME_COLUMN,
                  MeasuredRun, MeasuredRunError, check_names, checked_run, input_names,
                  measured_run, output_names, run_summary, signal_unit)
from .signals import (FILTER_ORDER, common_time, estimate_delay, lowpass, rest_start,
                      sample_rate, trim_start)

# A road table over distance read at this speed is a table over time: x = V t with V = 1 m/s
# (the half-car's measured road, rollplane.models.halfcar.measured_inputs).
TIME_TABLE_SPEED = 1.0   # [m/s]
DEFAULT_RATE = 1000.0    # [Hz]: the grid of channels at different rates (the model's output rate)


def read_measured(path, name=None, *, channels=None, model="half", kind=None, speed=None,
                  rate=DEFAULT_RATE, filters=None, start=None):
    """Read and check a measured run from a file (module docstring, docs/calibration.md).

    Parameters
    ----------
    path : str or Path
        ``.mf4``/``.mdf`` (ASAM MDF), ``.csv`` (headers ``name`` or ``name [unit]``) or
        ``.parquet``.
    name : str, optional
        Label of the run (default: the file name without extension).
    channels : str, Path, dict or ChannelMap, optional
        The channel map (a TOML file, its data, or parsed); None: channels by their model
        names.
    model : {"half", "full"}
        The model the run is of (its inputs, outputs and run kinds).
    kind : str, optional
        How the inputs drive the model (the model's ``RUN_KINDS``; wins over the map's).
    speed : float, optional
        Forward speed of a road run [m/s] (wins over the map's).
    rate : float
        The uniform grid [Hz] of channels that do not share their sample times.
    filters : dict, optional
        ``{signal: cut-off [Hz]}``: zero-phase Butterworth low-pass per channel (wins over the
        map's).
    start : float or "auto", optional
        Trim the run's start [s of file time] (wins over the map's).

    Returns
    -------
    MeasuredRun

    Raises
    ------
    MeasuredRunError
        One line naming the file and the offending channel, unit or row.
    """
    path = Path(path)
    where = f"measured run {path}"
    if not (isinstance(rate, (int, float)) and rate > 0 and rate < float("inf")):
        raise MeasuredRunError(f"{where}: the resampling rate must be a number > 0 [Hz], got "
                               f"{rate!r}")
    cmap = _as_map(channels, model, kind)
    kind = kind if kind is not None or cmap is None else cmap.kind
    if kind is not None and kind not in models.run_kinds(model):
        raise MeasuredRunError(f"{where}: run kind {kind!r} is not one of the {model} model's "
                               f"({', '.join(models.run_kinds(model))})")
    # the signals of the model that drives the run (a full vehicle's steering run: handling)
    signal_model = models.run_model(model, kind)
    recording = open_recording(path, cmap.time if cmap is not None else None)
    try:
        ignored = []
        if cmap is None:
            if recording.format != "mdf":
                # a table without a map: every column must be a model signal (typos refused)
                check_names([TIME_COLUMN, *recording.names], where, signal_model)
            cmap, ignored = identity_map(recording, signal_model)
        else:
            mapped = set(cmap.channels)
            ignored = [c for c in recording.names if c not in mapped]
        series, units = {}, {}
        for spec in cmap.signals:
            time, values, unit = read_signal(recording, spec, signal_model)
            series[spec.signal] = (time, values)
            units[spec.signal] = {"channel": spec.channel, "unit": unit}
        if not series:
            raise MeasuredRunError(f"{where}: no channel is a model signal of the "
                                   f"{signal_model} model (give a channel map; channels: "
                                   f"{', '.join(recording.names[:12])}"
                                   f"{' ...' if len(recording.names) > 12 else ''})")
        time, values, resampled = common_time(series, rate, where)
        line_offset = None if resampled else recording.line_offset
    finally:
        recording.close()
    signals = {spec.signal: spec for spec in cmap.signals}
    inputs = {k: v for k, v in values.items() if signals[k].role == "input"}
    outputs = {k: v for k, v in values.items() if signals[k].role == "output"}
    start = cmap.start if start is None else start
    if start is not None:
        levels = models.module(signal_model).LEVEL_INPUTS
        time, inputs, outputs, start = trim_start(time, inputs, outputs, start, where, levels)
        line_offset = None
    cutoffs = {k: s.filter_hz for k, s in signals.items() if s.filter_hz is not None}
    for key, cutoff in (filters or {}).items():
        if key not in signals:
            raise MeasuredRunError(f"{where}: --filter {key}: not a signal of this run "
                                   f"({', '.join(signals)})")
        cutoffs[key] = float(cutoff)
    if cutoffs:
        fs = sample_rate(time, where)
        for key, cutoff in cutoffs.items():
            target = inputs if key in inputs else outputs
            target[key] = lowpass(target[key], cutoff, fs, f"{where}: {key}")
    info = {"format": recording.format, "channel_map": cmap.source,
            "channels_read": units, "ignored_channels": ignored,
            "resampled_Hz": rate if resampled else None,
            **({"start_s": start} if start is not None else {}),
            **({"filters_Hz": cutoffs} if cutoffs else {})}
    columns = {TIME_COLUMN: time, **inputs, **outputs}
    points = {s.signal: s.point for s in cmap.signals if s.point is not None}
    return checked_run(columns, name or path.stem, str(path), line_offset, model=model,
                       kind=kind,
                       speed=speed if speed is not None else cmap.speed, points=points,
                       info=info)


def _as_map(channels, model, kind=None):
    if channels is None or isinstance(channels, ChannelMap):
        return channels
    if isinstance(channels, dict):
        return channel_map(channels, model, kind=kind)
    return read_channel_map(channels, model, kind)


__all__ = [
    "ACCELEROMETER_PREFIX", "ChannelMap", "ChannelMapError", "Comparison", "DEFAULT_RATE",
    "DEFAULT_RTOL", "FILTER_ORDER", "INPUT_COLUMNS", "MIN_SAMPLES", "MeasuredRun",
    "MeasuredRunError", "Recording", "SignalSpec", "TIME_COLUMN", "TIME_TABLE_SPEED",
    "channel_map", "channel_metrics", "check_model", "check_names", "checked_run", "common_time",
    "compare", "estimate_delay", "identity_map", "input_names", "load_runs", "lowpass",
    "measured_run", "open_recording", "output_names", "predictions_at", "read_channel_map",
    "read_measured", "read_signal", "rest_start", "run_delay", "run_summary", "sample_rate",
    "signal_unit", "simulate_runs", "split_header", "to_si", "trim_start",
]
