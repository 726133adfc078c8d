"""A measured run as arrays: its times, the inputs the vehicle saw and the measured outputs.

Which inputs and outputs a run may have comes from its model's module (:mod:`rollplane.models`):
``MEASURED_INPUTS`` (the half-car's ``z_0L``, ``z_0R``, ``a_y``; the full vehicle's ``z_0FL`` ...
``z_0RR``, ``a_y``, ``a_x``), ``RUN_KINDS`` (how the inputs drive it: the half-car's ``road``;
the full vehicle's four-post ``rig`` and ``road`` run) and ``OUTPUT_COLUMNS``; the module's
``measured_inputs`` turns the measured inputs into the inputs of :func:`rollplane.simulate`. A
new model brings its own three, and nothing here changes. A run's kind may be another model's
(:func:`rollplane.models.run_model`): a full vehicle's ``steering`` run is driven by the
handling model, and its signals are that model's.
"""
from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, field

import numpy as np

from .. import models
from ..results import UNITS

TIME_COLUMN = "t"
MIN_SAMPLES = 10
DEFAULT_RTOL = 1e-9      # integrator tolerance of model runs against measurements
ACCELEROMETER_PREFIX = "a_z@"   # a body-point accelerometer's channel: a_z@LABEL [m/s^2]


class MeasuredRunError(ValueError):
    """An unusable measured run; the message names the file, channel, unit or row."""


def model_module(model, kind=None):
    """The model module that drives a run of kind ``kind`` of a ``model`` vehicle (``"half"``,
    ``"full"``; a full vehicle's ``steering`` run: the handling model, :func:`models.run_model`)."""
    return models.module(models.run_model(model, kind))


def input_names(model="half", kind=None):
    """The input signals a measured run of ``model`` may give (the module's MEASURED_INPUTS)."""
    return tuple(model_module(model, kind).MEASURED_INPUTS)


def output_names(model="half", kind=None):
    """The model's output columns (its OUTPUT_COLUMNS), less time and the measured inputs."""
    inputs = set(input_names(model, kind))
    return tuple(name for name, _, _ in model_module(model, kind).OUTPUT_COLUMNS
                 if name != TIME_COLUMN and name not in inputs)


def signal_unit(name, model="half", kind=None):
    """The SI unit of a model signal or a body-point accelerometer channel."""
    if name.startswith(ACCELEROMETER_PREFIX):
        return "m/s^2"
    units = {n: u for n, u, _ in model_module(model, kind).OUTPUT_COLUMNS}
    return units[name]


def default_kind(model):
    """The run kind of a run that does not name one: the first of the module's RUN_KINDS."""
    return next(iter(model_module(model).RUN_KINDS))


# the half-car's inputs, under their historical name
INPUT_COLUMNS = input_names("half")


@dataclass(frozen=True)
class MeasuredRun:
    """One measured run: its sample times, the inputs the vehicle saw and the measured outputs.

    Build one with :func:`rollplane.measured.read_measured` (a file) or :func:`measured_run`
    (arrays).

    Attributes
    ----------
    name : str
        Label of the run (the file name without extension).
    time : ndarray
        Sample times [s], strictly increasing.
    inputs : dict of str to ndarray
        The measured inputs (the model's ``MEASURED_INPUTS``, SI units).
    channels : dict of str to ndarray
        The measured outputs by their model column names (SI units of the model's output), and
        body-point accelerometers ``a_z@LABEL`` [m/s^2].
    source : str
        Where the data came from (file path or ``"arrays"``).
    model : str
        The model the run is of (``"half"``, ``"full"``).
    kind : str
        How the inputs drive the model (a key of the module's ``RUN_KINDS``).
    speed : float or None
        Forward speed of a road run of the full vehicle [m/s].
    points : dict
        ``{channel: point}``: where an accelerometer sits on the body, ``(x, y, z)`` [m] (full
        vehicle: x forward of the CG, y toward the right wheel, z up from the ground, at design)
        or ``(y, z)`` (half-car); a ``z_s_ddot`` without a point is the model's own column.
    info : dict
        Provenance: the file's channel names and units, channels ignored, filters, start trim.
    """

    name: str
    time: np.ndarray
    inputs: dict
    channels: dict
    source: str = "arrays"
    model: str = "half"
    kind: str = "road"
    speed: float | None = None
    points: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)

    @property
    def duration(self):
        """Time from the first to the last sample [s]."""
        return float(self.time[-1] - self.time[0])

    @property
    def model_time(self):
        """Sample times on the model's clock: ``t - t[0]`` [s] (the run starts at ``t = 0``)."""
        return self.time - self.time[0]

    @property
    def channel_names(self):
        """Names of the measured outputs, in file order."""
        return tuple(self.channels)

    def unit(self, channel):
        """The SI unit of a channel or input of this run."""
        return signal_unit(channel, self.model, self.kind)

    def input(self, name):
        """An input [SI], zero when the run has none."""
        names = input_names(self.model, self.kind)
        if name not in names:
            raise KeyError(f"{name!r} is not an input ({', '.join(names)})")
        return self.inputs.get(name, np.zeros_like(self.time))

    def input_grid(self):
        """Uniform times of the input tables [s, model clock]: the median sample spacing.

        For uniform samples these are the sample times; between irregular ones the inputs are
        interpolated linearly (a few very close samples do not blow up the table, as the
        smallest spacing would).
        """
        step = float(np.median(np.diff(self.time)))
        n = max(int(round(self.duration / step)), 1) + 1
        return np.linspace(0.0, self.duration, n)

    def simulate_options(self):
        """Keyword arguments of :func:`rollplane.simulate` that drive the model with this run's
        inputs for its duration (the model module's ``measured_inputs``)."""
        grid = self.input_grid()
        signals = {k: np.interp(grid, self.model_time, v) for k, v in self.inputs.items()}
        try:
            options = model_module(self.model, self.kind).measured_inputs(
                self.kind, grid, signals, self.speed)
        except ValueError as exc:
            raise MeasuredRunError(f"measured run {self.source}: {exc}") from None
        return {**options, "duration": self.duration}

    def road(self):
        """The road input of :meth:`simulate_options` (None without a measured road)."""
        return self.simulate_options()["road"]

    def lateral(self):
        """The lateral input of :meth:`simulate_options` (None without one)."""
        return self.simulate_options()["lateral"]

    def with_changes(self, **changes):
        """A copy with fields replaced (unchecked: the caller keeps the arrays consistent)."""
        import dataclasses

        return dataclasses.replace(self, **changes)

    def to_pandas(self):
        """A DataFrame with ``t``, the inputs and the channels (units in ``attrs['units']``)."""
        import pandas as pd

        data = {TIME_COLUMN: self.time, **self.inputs, **self.channels}
        frame = pd.DataFrame(data)
        frame.attrs["units"] = {name: ("s" if name == TIME_COLUMN else self.unit(name))
                                for name in data}
        frame.attrs["source"] = self.source
        return frame


def measured_run(time, inputs, channels, name="run", source="arrays", *, model="half",
                 kind=None, speed=None, points=None, info=None):
    """A checked :class:`MeasuredRun` from arrays.

    Parameters
    ----------
    time : array
        Sample times [s], strictly increasing.
    inputs : dict of str to array
        Measured inputs by the model's names (``MEASURED_INPUTS``; SI units).
    channels : dict of str to array
        Measured model outputs by their column names (SI units of the model's output), and
        accelerometers ``a_z@LABEL`` [m/s^2] with their ``points``.
    name, source : str
    model : {"half", "full"}
    kind : str, optional
        A key of the model's ``RUN_KINDS`` (default: its first, ``road`` / ``rig``).
    speed : float, optional
        Forward speed of a road run of the full vehicle [m/s].
    points : dict, optional
        ``{channel: (x, y, z)}`` body points of accelerometers [m].
    """
    where = f"measured run {source}"
    known_inputs = input_names(model, kind)
    for key in inputs:
        if key not in known_inputs:
            raise MeasuredRunError(f"{where}: {key!r} is not an input column "
                                   f"({', '.join(known_inputs)})")
    for key in channels:
        if key in known_inputs or key == TIME_COLUMN:
            raise MeasuredRunError(f"{where}: {key!r} is not a measured output (give it as "
                                   "an input or as the time)")
    columns = {TIME_COLUMN: time, **dict(inputs), **dict(channels)}
    return checked_run(columns, name, source, None, model=model, kind=kind, speed=speed,
                       points=points, info=info)


def check_names(names, where, model="half", kind=None):
    """Refuse a set of column names that is not a measured run of ``model`` (module docstring)."""
    inputs = input_names(model, kind)
    outputs = output_names(model, kind)
    known = (TIME_COLUMN,) + inputs + outputs
    if TIME_COLUMN not in names:
        raise MeasuredRunError(f"{where}: no time column {TIME_COLUMN!r} (columns: "
                               f"{', '.join(names)})")
    for name in names:
        if name not in known and not name.startswith(ACCELEROMETER_PREFIX):
            close = difflib.get_close_matches(name, known, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            module = model_module(model, kind).__name__.split('.')[-1]
            raise MeasuredRunError(f"{where}: column {name!r} is not an output of the model "
                                   f"(see rollplane.{module}.OUTPUT_COLUMNS{hint})")
    if not set(inputs) & set(names):
        raise MeasuredRunError(f"{where}: no input column: give the input the vehicle saw, "
                               f"{', '.join(inputs)} (one or more)")
    if not set(names) - set(inputs) - {TIME_COLUMN}:
        raise MeasuredRunError(f"{where}: no measured output column besides "
                               f"{', '.join(n for n in names)} (give e.g. roll_deg, z_s_ddot)")


def checked_run(columns, name, source, line_offset, *, model="half", kind=None, speed=None,
                points=None, info=None):
    """A :class:`MeasuredRun` from ``{column: values}`` with ``t``, after every check.

    ``line_offset``: the file line of the first sample (a CSV: 2), for the messages; None for
    arrays.
    """
    where = f"measured run {source}"
    kind = default_kind(model) if kind is None else kind
    kinds = models.run_kinds(model)
    if kind not in kinds:
        raise MeasuredRunError(f"{where}: run kind {kind!r} is not one of the {model} model's "
                               f"({', '.join(kinds)})")
    check_names(list(columns), where, model, kind)

    def row_text(i):
        return f"row {i + 1}" + (f" (line {i + line_offset})" if line_offset else "")

    arrays = {}
    n = None
    for col, values in columns.items():
        arr = np.asarray(values, dtype=float)
        if arr.ndim != 1:
            raise MeasuredRunError(f"{where}: column {col!r} must be one-dimensional")
        if n is None:
            n = arr.size
        elif arr.size != n:
            raise MeasuredRunError(f"{where}: column {col!r} has {arr.size} samples, "
                                   f"{TIME_COLUMN!r} {n}")
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            i = int(bad[0])
            what = "NaN" if math.isnan(arr[i]) else "infinite"
            raise MeasuredRunError(f"{where}: column {col!r}, {row_text(i)} is {what}")
        arrays[col] = arr
    if n < MIN_SAMPLES:
        raise MeasuredRunError(f"{where}: {n} samples; at least {MIN_SAMPLES} are needed")
    t = arrays.pop(TIME_COLUMN)
    steps = np.diff(t)
    bad = np.flatnonzero(steps <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise MeasuredRunError(f"{where}: column {TIME_COLUMN!r}, {row_text(i)}: time "
                               f"{t[i]:.9g} s does not increase (previous {t[i - 1]:.9g} s)")
    known_inputs = input_names(model, kind)
    inputs = {k: v for k, v in arrays.items() if k in known_inputs}
    channels = {k: v for k, v in arrays.items() if k not in known_inputs}
    points = dict(points or {})
    for channel in points:
        if channel not in channels:
            raise MeasuredRunError(f"{where}: accelerometer point for {channel!r}, which is not "
                                   "a measured channel")
    for channel in channels:
        if channel.startswith(ACCELEROMETER_PREFIX) and channel not in points:
            raise MeasuredRunError(f"{where}: accelerometer {channel!r} has no point (x, y, z)")
    run = MeasuredRun(name, t, inputs, channels, source, model, kind,
                      None if speed is None else float(speed), points, dict(info or {}))
    run.simulate_options()   # the model module accepts these inputs (or says why not)
    return run


def run_summary(run):
    """Plain data describing a run (name, source, samples, inputs, channels, provenance)."""
    return {"name": run.name, "source": run.source, "model": run.model, "kind": run.kind,
            **({"speed_m_s": run.speed} if run.speed is not None else {}),
            "samples": int(run.time.size), "duration_s": run.duration,
            "inputs": {name: ("measured" if name in run.inputs else "zero (not in the file)")
                       for name in input_names(run.model, run.kind)},
            # the model starts at rest on a level road: inputs should start at zero
            "first_inputs": {name: float(values[0]) for name, values in run.inputs.items()},
            "channels": list(run.channel_names),
            **({"points": {k: list(v) for k, v in run.points.items()}} if run.points else {}),
            **run.info}


__all__ = ["ACCELEROMETER_PREFIX", "DEFAULT_RTOL", "INPUT_COLUMNS", "MIN_SAMPLES",
           "MeasuredRun", "MeasuredRunError", "TIME_COLUMN", "UNITS", "check_names",
           "checked_run", "default_kind", "input_names", "measured_run", "model_module",
           "output_names", "run_summary", "signal_unit"]
