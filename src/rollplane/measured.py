"""Measured runs: a rig or road test as time series, read and checked against the model's outputs.

A measured run is a CSV file laid out like the ``timeseries.csv`` of ``rollplane simulate``
(docs/calibration.md): a time column ``t`` [s], the input the vehicle saw -- the road elevation
under each wheel ``z_0L``, ``z_0R`` [m] and/or the lateral acceleration ``a_y`` [m/s^2] -- and any
subset of the model's output columns (:data:`rollplane.models.halfcar.OUTPUT_COLUMNS`) by their names and
in their units (MODEL.md 8). Samples need not be uniform. An input column that is absent is zero
(a flat road under that wheel, no lateral acceleration); the run starts at rest in static
equilibrium at its first sample, which is the model's ``t = 0``.

Everything that would make a comparison meaningless is refused with a :class:`MeasuredRunError`
whose one-line message names the file, the column and the row: no time column, a time that does
not increase, an empty, non-numeric or non-finite value, a column the model does not know, a
column given twice, no input column, no output column, fewer than :data:`MIN_SAMPLES` samples.
"""
from __future__ import annotations

import csv
import difflib
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .inputs import LateralProfile, RoadProfile
from .results import COLUMNS, UNITS, signed_peak

TIME_COLUMN = "t"
INPUT_COLUMNS = ("z_0L", "z_0R", "a_y")
MIN_SAMPLES = 10
# A road table over distance read at this speed is a table over time: x = V t with V = 1 m/s
# (inputs.RoadProfile; the model reads the road rate as V dz/dx = dz/dt).
TIME_TABLE_SPEED = 1.0   # [m/s]
DEFAULT_RTOL = 1e-9      # integrator tolerance of model runs against measurements


class MeasuredRunError(ValueError):
    """An unusable measured run; the message names the file, column and row."""


@dataclass(frozen=True)
class MeasuredRun:
    """One measured run: its sample times, the inputs the vehicle saw and the measured outputs.

    Build one with :func:`read_measured` (a CSV file) or :func:`measured_run` (arrays).

    Attributes
    ----------
    name : str
        Label of the run (the file name without extension).
    time : ndarray
        Sample times as given [s], strictly increasing.
    inputs : dict of str to ndarray
        The input columns present (``z_0L``, ``z_0R`` [m], ``a_y`` [m/s^2]).
    channels : dict of str to ndarray
        The measured output columns, in the units of :data:`rollplane.results.UNITS`.
    source : str
        Where the data came from (file path or ``"arrays"``).
    """

    name: str
    time: np.ndarray
    inputs: dict
    channels: dict
    source: str = "arrays"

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

    def input(self, name):
        """An input column [SI], zero when the file has none."""
        if name not in INPUT_COLUMNS:
            raise KeyError(f"{name!r} is not an input column ({', '.join(INPUT_COLUMNS)})")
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

    def road(self):
        """The road under both wheels as a :class:`~rollplane.inputs.RoadProfile` over time.

        Positions are times [s] read at :data:`TIME_TABLE_SPEED` (1 m/s), so the road is given
        in time (:meth:`input_grid`); None when the file has no road column.
        """
        if not ({"z_0L", "z_0R"} & set(self.inputs)):
            return None
        grid = self.input_grid()
        return RoadProfile(x=grid, z_left=np.interp(grid, self.model_time, self.input("z_0L")),
                           z_right=np.interp(grid, self.model_time, self.input("z_0R")))

    def lateral(self):
        """The lateral acceleration as a :class:`~rollplane.inputs.LateralProfile` (or None)."""
        if "a_y" not in self.inputs:
            return None
        grid = self.input_grid()
        return LateralProfile(t=grid, a_y=np.interp(grid, self.model_time, self.inputs["a_y"]))

    def simulate_options(self):
        """Keyword arguments of :func:`rollplane.simulate` that drive the model with this run's
        inputs for its duration (``input``, ``road``, ``lateral``, ``speed``, ``duration``)."""
        road, lateral = self.road(), self.lateral()
        return {"input": "road" if road is not None else "lateral", "road": road,
                "lateral": lateral, "speed": TIME_TABLE_SPEED, "duration": self.duration}

    def to_pandas(self):
        """A DataFrame with ``t``, the inputs and the channels (units in ``attrs['units']``)."""
        import pandas as pd

        data = {TIME_COLUMN: self.time, **self.inputs, **self.channels}
        frame = pd.DataFrame(data)
        frame.attrs["units"] = {name: UNITS[name] for name in data}
        frame.attrs["source"] = self.source
        return frame


def measured_run(time, inputs, channels, name="run", source="arrays"):
    """A checked :class:`MeasuredRun` from arrays.

    Parameters
    ----------
    time : array
        Sample times [s], strictly increasing.
    inputs : dict of str to array
        Some of ``z_0L``, ``z_0R`` [m] and ``a_y`` [m/s^2].
    channels : dict of str to array
        Measured model outputs by their column names (SI units of the model's output).
    name, source : str
    """
    where = f"measured run {source}"
    for key in inputs:
        if key not in INPUT_COLUMNS:
            raise MeasuredRunError(f"{where}: {key!r} is not an input column "
                                   f"({', '.join(INPUT_COLUMNS)})")
    for key in channels:
        if key in INPUT_COLUMNS or key == TIME_COLUMN:
            raise MeasuredRunError(f"{where}: {key!r} is not a measured output (give it as "
                                   "an input or as the time)")
    columns = {TIME_COLUMN: time, **dict(inputs), **dict(channels)}
    return _checked(columns, name, source, line_offset=None)


def read_measured(path, name=None):
    """Read and check a measured-run CSV file (module docstring, docs/calibration.md).

    Parameters
    ----------
    path : str or Path
    name : str, optional
        Label of the run (default: the file name without extension).

    Returns
    -------
    MeasuredRun

    Raises
    ------
    MeasuredRunError
        One line naming the file and the offending column or row.
    """
    path = Path(path)
    where = f"measured run {path}"
    try:
        with path.open(newline="", encoding="utf-8") as handle:
            rows = list(csv.reader(handle))
    except OSError as exc:
        raise MeasuredRunError(f"{where}: cannot read it ({exc.strerror})") from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise MeasuredRunError(f"{where}: not a readable CSV file ({exc})") from None
    if not rows:
        raise MeasuredRunError(f"{where}: empty file (expected a header line of column names)")
    header = [cell.strip() for cell in rows[0]]
    body = rows[1:]
    for i, name_ in enumerate(header):
        if not name_:
            raise MeasuredRunError(f"{where}: column {i + 1} of the header has no name")
        if name_ in header[:i]:
            raise MeasuredRunError(f"{where}: column {name_!r} appears twice in the header")
    _check_names(header, where)
    columns = {name_: np.empty(len(body)) for name_ in header}
    for r, row in enumerate(body):
        line = r + 2
        if len(row) != len(header):
            raise MeasuredRunError(f"{where}: row {r + 1} (line {line}) has {len(row)} values, "
                                   f"the header {len(header)}")
        for name_, cell in zip(header, row):
            text = cell.strip()
            try:
                value = float(text)
            except ValueError:
                what = "is empty" if not text else f"is not a number ({text!r})"
                raise MeasuredRunError(f"{where}: column {name_!r}, row {r + 1} (line {line}) "
                                       f"{what}") from None
            columns[name_][r] = value
    return _checked(columns, name or path.stem, str(path), line_offset=2)


def _check_names(names, where):
    if TIME_COLUMN not in names:
        raise MeasuredRunError(f"{where}: no time column {TIME_COLUMN!r} (columns: "
                               f"{', '.join(names)})")
    for name in names:
        if name not in COLUMNS:
            close = difflib.get_close_matches(name, COLUMNS, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise MeasuredRunError(f"{where}: column {name!r} is not an output of the model "
                                   f"(see rollplane.models.halfcar.OUTPUT_COLUMNS{hint})")
    if not set(INPUT_COLUMNS) & set(names):
        raise MeasuredRunError(f"{where}: no input column: give the input the vehicle saw, "
                               f"{', '.join(INPUT_COLUMNS)} (one or more)")
    if not set(names) - set(INPUT_COLUMNS) - {TIME_COLUMN}:
        raise MeasuredRunError(f"{where}: no measured output column besides "
                               f"{', '.join(n for n in names)} (give e.g. roll_deg, z_s_ddot)")


def _checked(columns, name, source, line_offset):
    where = f"measured run {source}"
    _check_names(list(columns), where)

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
    inputs = {k: v for k, v in arrays.items() if k in INPUT_COLUMNS}
    channels = {k: v for k, v in arrays.items() if k not in INPUT_COLUMNS}
    return MeasuredRun(name, t, inputs, channels, source)


def predictions_at(run, result):
    """The model outputs of ``result`` at the sample times of ``run``, per measured channel."""
    t = result.time
    return {name: np.interp(run.model_time, t, result[name]) for name in run.channel_names}


def channel_metrics(run, predicted):
    """Error metrics of each measured channel of ``run`` against ``predicted`` (same times).

    Returns a list of dicts: ``run``, ``channel``, ``unit``, ``rms_error`` (model minus
    measurement), ``peak_error`` (largest magnitude of the difference, signed), ``nrms_error``
    (RMS error over the measured range), ``correlation`` (Pearson; None for a constant
    signal), ``measured_peak``, ``model_peak`` (signed peaks), ``n_samples``.
    """
    rows = []
    for name, measured in run.channels.items():
        model_values = predicted[name]
        error = model_values - measured
        span = float(np.ptp(measured))
        if np.std(measured) > 0 and np.std(model_values) > 0:
            correlation = float(np.corrcoef(measured, model_values)[0, 1])
        else:
            correlation = None
        rows.append({"run": run.name, "channel": name, "unit": UNITS[name],
                     "rms_error": float(np.sqrt(np.mean(error ** 2))),
                     "peak_error": signed_peak(error),
                     "nrms_error": float(np.sqrt(np.mean(error ** 2))) / span if span > 0
                     else None,
                     "correlation": correlation, "measured_peak": signed_peak(measured),
                     "model_peak": signed_peak(model_values), "n_samples": int(measured.size)})
    return rows


# --- comparison with the model -------------------------------------------------------------------------------

@dataclass(frozen=True)
class Comparison:
    """The model against measured runs (:func:`compare`).

    Attributes
    ----------
    runs : tuple of MeasuredRun
    results : tuple of SimulationResult
        The model runs driven by each run's inputs.
    metrics : list of dict
        Per run and channel (:func:`channel_metrics`).
    settings : dict
    """

    runs: tuple
    results: tuple
    metrics: list
    settings: dict = field(default_factory=dict)

    def predictions(self):
        """``[{channel: model at the measured times}]`` per run."""
        return [predictions_at(r, s) for r, s in zip(self.runs, self.results)]

    def to_pandas(self):
        """The metrics as a DataFrame (one row per run and channel)."""
        import pandas as pd

        return pd.DataFrame(self.metrics)


def load_runs(measured):
    """A tuple of :class:`MeasuredRun` from a run, a path, or a sequence of them (unique names)."""
    items = [measured] if isinstance(measured, (str, MeasuredRun)) or hasattr(measured,
                                                                              "__fspath__") \
        else list(measured)
    if not items:
        raise MeasuredRunError("no measured run given")
    runs = [item if isinstance(item, MeasuredRun) else read_measured(item) for item in items]
    names = [run.name for run in runs]
    out = []
    for i, run in enumerate(runs):
        if names.count(run.name) > 1:
            run = MeasuredRun(f"{run.name}_{i + 1}", run.time, run.inputs, run.channels,
                              run.source)
        out.append(run)
    return tuple(out)


def simulate_runs(runs, vehicle, *, preset="exact", rtol=DEFAULT_RTOL, output_rate=1000.0):
    """The model driven by the inputs of each run: one :class:`SimulationResult` per run.

    Parameters
    ----------
    runs : sequence of MeasuredRun
    vehicle : Vehicle
    preset : {"exact", "paper"}
    rtol : float
        Integrator relative tolerance.
    output_rate : float
        Model output rate [Hz] (interpolated linearly onto the measured times).

    Raises
    ------
    SimulationError
        A run that does not complete, naming the run, the time and the cause.
    """
    from .results import SimulationError
    from .solve import simulate

    results = []
    for run in runs:
        options = run.simulate_options()
        # one output step past the last sample so that every measured time is covered
        options["duration"] += 1.0 / output_rate
        result = simulate(vehicle, preset=preset, rtol=rtol, output_rate=output_rate, **options)
        if not result.ok:
            raise SimulationError(f"run {run.name}: {result.message}")
        results.append(result)
    return results


def compare(measured, vehicle=None, *, preset="exact", rtol=DEFAULT_RTOL, output_rate=1000.0):
    """Drive the model with the inputs of measured runs and measure its error per channel.

    Parameters
    ----------
    measured : MeasuredRun, path, or a sequence of them
    vehicle : Vehicle, str or Path, optional
        The vehicle or its file (default: the built-in vehicle).
    preset : {"exact", "paper"}
    rtol : float
        Integrator relative tolerance.
    output_rate : float
        Model output rate [Hz] (interpolated linearly onto the measured times).

    Returns
    -------
    Comparison
    """
    from .vehicle import Vehicle, load_vehicle

    runs = load_runs(measured)
    if not isinstance(vehicle, Vehicle):
        vehicle = load_vehicle(vehicle)
    results = simulate_runs(runs, vehicle, preset=preset, rtol=rtol, output_rate=output_rate)
    metrics = [row for run, result in zip(runs, results)
               for row in channel_metrics(run, predictions_at(run, result))]
    settings = {"vehicle": vehicle.source, "vehicle_name": vehicle.name, "preset": preset,
                "damper": vehicle.damper, "rtol": rtol, "output_rate_Hz": output_rate,
                "runs": [run_summary(r) for r in runs]}
    return Comparison(runs, tuple(results), metrics, settings)


def run_summary(run):
    """Plain data describing a run (name, source, samples, inputs, channels)."""
    return {"name": run.name, "source": run.source, "samples": int(run.time.size),
            "duration_s": run.duration,
            "inputs": {name: ("measured" if name in run.inputs else "zero (not in the file)")
                       for name in INPUT_COLUMNS},
            # the model starts at rest on a level road: inputs should start at zero
            "first_inputs": {name: float(values[0]) for name, values in run.inputs.items()},
            "channels": list(run.channel_names)}
