"""Channel maps and units: which file channel is which model signal, in which unit.

A channel map is a TOML file (docs/calibration.md, "Channel maps")::

    [run]                       # optional
    kind = "rig"                # a key of the model's RUN_KINDS (full vehicle: rig, road)
    speed = "80 km/h"           # a road run's forward speed (a number: m/s)
    time = "Time"               # a CSV/Parquet table's time column (default: t)
    start = 1.5                 # [s] of file time, or "auto": trim the start to rest

    [inputs]                    # model input signal = file channel
    z_0FL = "Post_FL_Disp"
    [outputs]                   # model output column = file channel
    F_tRR = "WFT_RR_Fz"
    pitch_deg = {channel = "Body_Pitch", unit = "rad"}       # the unit overrides the file's
    z_s_ddot = {channel = "AccZ_CG", unit = "g", filter = 30} # filter: Butterworth [Hz]
    [accelerometers]            # vertical accelerometers on the body, a_z@LABEL [m/s^2]
    front_left = {channel = "AccZ_FL", unit = "g", point = [1.1, -0.6, 0.55]}

Units are converted by pint; a unit ``g`` (or ``G``) of an acceleration is standard gravity
(9.80665 m/s^2), never a gram; ``-`` is dimensionless; a channel without a unit is taken in the
model's unit.
"""
from __future__ import annotations

import difflib
import functools
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import models
from .run import ACCELEROMETER_PREFIX, MeasuredRunError, input_names, output_names, signal_unit

MAP_TABLES = ("run", "inputs", "outputs", "accelerometers")
RUN_KEYS = ("kind", "speed", "time", "start")
SIGNAL_KEYS = ("channel", "unit", "filter", "point")
_ALIASES = {"-": "dimensionless", "": "dimensionless", "1": "dimensionless"}
_GRAVITY = ("g", "G", "gn", "g_n")


class ChannelMapError(MeasuredRunError):
    """An invalid channel map; the message names the map and the key."""


@functools.lru_cache(maxsize=1)
def registry():
    """The pint unit registry of the readers (one per process)."""
    import pint

    return pint.UnitRegistry()


def _model_unit(unit):
    return _ALIASES.get(unit, unit)


def parse_unit(text, target, what):
    """The pint unit of a file's unit text for a signal in ``target`` (its SI unit)."""
    import pint

    ureg = registry()
    text = text.strip()
    target_units = ureg.Unit(_model_unit(target))
    if text in _GRAVITY and target_units.dimensionality == ureg.Unit("m/s^2").dimensionality:
        text = "standard_gravity"   # a logger's g on an accelerometer is standard gravity
    text = _ALIASES.get(text, text).replace("°", "deg")
    try:
        unit = ureg.Unit(text)
    except (pint.UndefinedUnitError, pint.errors.DefinitionSyntaxError, AssertionError,
            AttributeError, TypeError, ValueError) as exc:
        raise MeasuredRunError(f"{what}: unit {text!r} is not a unit pint knows "
                               f"({type(exc).__name__})") from None
    if unit.dimensionality != target_units.dimensionality:
        raise MeasuredRunError(
            f"{what}: unit {text!r} is of the wrong kind ({_kind(unit.dimensionality)}); "
            f"it needs {target} ({_kind(target_units.dimensionality)})")
    return unit


def _kind(dimensionality):
    text = str(dimensionality)
    return "dimensionless" if text == "dimensionless" else text.replace("[", "").replace("]", "")


def to_si(values, unit_text, target, what):
    """``values`` in ``unit_text`` converted to ``target`` (an SI unit of the model)."""
    ureg = registry()
    unit = parse_unit(unit_text, target, what)
    quantity = ureg.Quantity(np.asarray(values, dtype=float), unit)
    try:
        return np.asarray(quantity.to(_model_unit(target)).magnitude, dtype=float)
    except Exception as exc:   # offset units (a temperature) cannot be scaled
        raise MeasuredRunError(f"{what}: unit {unit_text!r} cannot be converted to {target} "
                               f"({type(exc).__name__})") from None


@dataclass(frozen=True)
class SignalSpec:
    """One mapped signal: the model signal, the file's channel and how to read it.

    Attributes
    ----------
    signal : str
        Model signal (input or output column) or ``a_z@LABEL`` (an accelerometer).
    channel : str
        The file's channel name.
    unit : str or None
        A unit that overrides the file's (None: the file's).
    filter_hz : float or None
        Cut-off of the zero-phase Butterworth filter of this signal [Hz].
    point : tuple or None
        Where an accelerometer sits on the body [m].
    role : {"input", "output"}
    """

    signal: str
    channel: str
    unit: str | None = None
    filter_hz: float | None = None
    point: tuple | None = None
    role: str = "output"


@dataclass(frozen=True)
class ChannelMap:
    """A parsed channel map (module docstring): the run's settings and the mapped signals."""

    signals: tuple
    kind: str | None = None
    speed: float | None = None
    time: str | None = None
    start: object = None
    source: str = "map"
    extra: dict = field(default_factory=dict)

    @property
    def channels(self):
        """The file channels the map reads."""
        return tuple(s.channel for s in self.signals)


def read_channel_map(path, model="half", kind=None):
    """Read and check a channel map TOML file for ``model`` (ChannelMapError naming the key)."""
    path = Path(path)
    try:
        with path.open("rb") as handle:
            data = tomllib.load(handle)
    except OSError as exc:
        raise ChannelMapError(f"channel map {path}: cannot read it ({exc.strerror})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ChannelMapError(f"channel map {path}: not valid TOML ({exc})") from None
    return channel_map(data, model, str(path), kind)


def channel_map(data, model="half", source="map", kind=None):
    """A :class:`ChannelMap` from its TOML data (a dict) for ``model``.

    ``kind`` (the caller's, e.g. ``--kind``) wins over the map's ``[run] kind``: the run's kind
    says which model's signals the map names (a full vehicle's ``steering`` run: the handling
    model's, :func:`rollplane.models.run_model`).
    """
    where = f"channel map {source}"
    for key in data:
        if key not in MAP_TABLES:
            raise ChannelMapError(f"{where}: unknown table [{key}] (tables: "
                                  f"{', '.join(MAP_TABLES)})")
    run = data.get("run", {})
    for key in run:
        if key not in RUN_KEYS:
            raise ChannelMapError(f"{where}: [run] has no key {key!r} (keys: "
                                  f"{', '.join(RUN_KEYS)})")
    override, kind = kind, run.get("kind")
    kinds = models.run_kinds(model)
    if kind is not None and kind not in kinds:
        raise ChannelMapError(f"{where}: [run] kind {kind!r} is not a run of the {model} model "
                              f"({', '.join(kinds)})")
    # the signals are those of the model that drives the run
    model = models.run_model(model, override if override is not None else kind)
    speed = run.get("speed")
    if speed is not None:
        speed = _speed(speed, f"{where}: [run] speed")
    start = run.get("start")
    if start is not None and start != "auto" and not _is_number(start):
        raise ChannelMapError(f"{where}: [run] start must be a time [s] or \"auto\", got "
                              f"{start!r}")
    signals = []
    inputs, outputs = input_names(model), output_names(model)
    for table, role, known in (("inputs", "input", inputs), ("outputs", "output", outputs)):
        for key, value in data.get(table, {}).items():
            if key not in known:
                close = difflib.get_close_matches(key, inputs + outputs, n=1)
                other = ("an input" if key in inputs else "an output" if key in outputs
                         else None)
                hint = (f"; it is {other}: map it under [{'inputs' if other == 'an input' else 'outputs'}]"
                        if other else f"; did you mean {close[0]!r}?" if close else "")
                raise ChannelMapError(f"{where}: [{table}] key {key!r} is not a model "
                                      f"{role} signal of the {model} model{hint}")
            signals.append(_signal_spec(key, value, role, f"{where}: [{table}] {key}", model))
    for label, value in data.get("accelerometers", {}).items():
        spec = _signal_spec(ACCELEROMETER_PREFIX + label, value, "output",
                            f"{where}: [accelerometers] {label}", model)
        if spec.point is None:
            raise ChannelMapError(f"{where}: [accelerometers] {label}: needs point = [x, y, z] "
                                  "[m]")
        signals.append(spec)
    for spec in signals:
        if spec.point is not None and spec.signal != "z_s_ddot" \
                and not spec.signal.startswith(ACCELEROMETER_PREFIX):
            raise ChannelMapError(f"{where}: {spec.signal}: a point applies to z_s_ddot and "
                                  "[accelerometers] only")
    if not signals:
        raise ChannelMapError(f"{where}: maps no channel ([inputs] and [outputs] are empty)")
    return ChannelMap(tuple(signals), kind, speed, run.get("time"), start, source)


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) \
        and math.isfinite(value)


def _speed(value, what):
    if isinstance(value, str):
        number, _, unit = value.strip().partition(" ")
        try:
            number = float(number)
        except ValueError:
            raise ChannelMapError(f"{what}: expected a number with a unit, got {value!r}") \
                from None
        value = float(to_si(np.array([number]), unit or "m/s", "m/s", what)[0])
    if not _is_number(value) or value <= 0:
        raise ChannelMapError(f"{what}: must be > 0 [m/s], got {value!r}")
    return float(value)


def _signal_spec(signal, value, role, what, model):
    if isinstance(value, str):
        return SignalSpec(signal, value, role=role)
    if not isinstance(value, dict):
        raise ChannelMapError(f"{what}: expected a channel name or {{channel = ..., unit = "
                              f"...}}, got {value!r}")
    for key in value:
        if key not in SIGNAL_KEYS:
            raise ChannelMapError(f"{what}: unknown key {key!r} (keys: "
                                  f"{', '.join(SIGNAL_KEYS)})")
    channel = value.get("channel")
    if not isinstance(channel, str) or not channel:
        raise ChannelMapError(f"{what}: needs channel = \"NAME\" (the file's channel)")
    unit = value.get("unit")
    if unit is not None:
        if not isinstance(unit, str):
            raise ChannelMapError(f"{what}: unit must be a string, got {unit!r}")
        parse_unit(unit, signal_unit(signal, model), f"{what}: channel {channel!r}")
    cut = value.get("filter")
    if cut is not None and (not _is_number(cut) or cut <= 0):
        raise ChannelMapError(f"{what}: filter must be a cut-off > 0 [Hz], got {cut!r}")
    point = value.get("point")
    if point is not None:
        size = 3 if model != "half" else 2
        if (not isinstance(point, list) or len(point) != size
                or not all(_is_number(c) for c in point)):
            form = "[x, y, z]" if size == 3 else "[y, z]"
            raise ChannelMapError(f"{what}: point must be {form} [m], got {point!r}")
        point = tuple(float(c) for c in point)
    return SignalSpec(signal, channel, unit, None if cut is None else float(cut), point, role)


def identity_map(recording, model):
    """The map of a file without one: each channel whose name is a model signal, as it is.

    Returns ``(ChannelMap, ignored channel names)``.
    """
    inputs, outputs = input_names(model), output_names(model)
    signals, ignored = [], []
    for name in recording.names:
        if name in inputs:
            signals.append(SignalSpec(name, name, role="input"))
        elif name in outputs:
            signals.append(SignalSpec(name, name, role="output"))
        else:
            ignored.append(name)
    return ChannelMap(tuple(signals), source="(none: channels by their model names)"), ignored


def read_signal(recording, spec, model):
    """``(time [s], values in the model's unit, unit used)`` of one mapped signal."""
    where = recording.where
    if spec.channel not in recording.names:
        close = difflib.get_close_matches(spec.channel, recording.names, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise MeasuredRunError(f"{where}: has no channel {spec.channel!r} (mapped to "
                               f"{spec.signal}){hint}")
    time, values = recording.read(spec.channel)
    target = signal_unit(spec.signal, model)
    unit = spec.unit if spec.unit is not None else recording.unit(spec.channel)
    what = f"{where}: channel {spec.channel!r} (mapped to {spec.signal})"
    if unit is None or unit.strip() == "" and _model_unit(target) != "dimensionless":
        return time, np.asarray(values, dtype=float), None
    return time, to_si(values, unit, target, what), unit
