"""Simulation results: named signals with units, status and message, tables and files.

Modelled on python-control's ``TimeResponseData``: a result carries its signals and metadata, and
converts to a pandas DataFrame; plotting lives in :mod:`rollplane.plots`.
"""
from __future__ import annotations

import json
import math
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .models.halfcar import OUTPUT_COLUMNS

from .models.fullcar import OUTPUT_COLUMNS as FULL_OUTPUT_COLUMNS  # noqa: E402

COLUMNS = tuple(name for name, _, _ in OUTPUT_COLUMNS)   # the half-car's, the default model
# units and descriptions of every model's columns (a name means the same thing in each)
UNITS = {name: unit for name, unit, _ in FULL_OUTPUT_COLUMNS + OUTPUT_COLUMNS}
DESCRIPTIONS = {name: text for name, _, text in FULL_OUTPUT_COLUMNS + OUTPUT_COLUMNS}


class SimulationError(RuntimeError):
    """A run did not complete (the message says when and why)."""


@dataclass(frozen=True)
class SimulationResult:
    """The response of one run.

    Attributes
    ----------
    series : ndarray (n_samples, n_columns)
        Every measure at every output sample, in the order of :data:`COLUMNS`.
    status : str
        ``"ok"`` or ``"failed"``.
    message : str
        What happened (for a failed run: the time and the cause).
    metadata : dict
        The run's settings (vehicle, preset, input, damper, speed, tolerances, ...).
    stats : dict
        Integrator statistics (right-hand-side evaluations, steps).
    output_columns : tuple
        ``(name, unit, description)`` of each column: the model's ``OUTPUT_COLUMNS`` (default:
        the half-car's, :data:`COLUMNS`).
    """

    series: np.ndarray
    status: str
    message: str
    metadata: dict = field(default_factory=dict)
    stats: dict = field(default_factory=dict)
    output_columns: tuple = field(default=OUTPUT_COLUMNS, repr=False)

    @property
    def ok(self):
        """True when the run completed."""
        return self.status == "ok"

    @property
    def columns(self):
        """Signal names, in column order."""
        return tuple(name for name, _, _ in self.output_columns)

    @property
    def units(self):
        """Signal name -> unit."""
        return {name: unit for name, unit, _ in self.output_columns}

    @property
    def descriptions(self):
        """Signal name -> description."""
        return {name: text for name, _, text in self.output_columns}

    @property
    def time(self):
        """Sample times [s]."""
        return self["t"]

    def __getitem__(self, name):
        columns = self.columns
        try:
            return self.series[:, columns.index(name)]
        except ValueError:
            raise KeyError(f"no signal {name!r}; signals: {', '.join(columns)}") from None

    def raise_for_status(self):
        """Raise :class:`SimulationError` if the run failed; return the result otherwise."""
        if not self.ok:
            raise SimulationError(self.message)
        return self

    def peaks(self):
        """Signed peak (the sample of largest magnitude) of every signal (MODEL.md 8)."""
        return {name: signed_peak(self.series[:, i]) for i, name in enumerate(self.columns)}

    def tail_mean(self, name, window=0.5):
        """Mean of a signal over the last ``window`` seconds (e.g. jacking of ``z_s``)."""
        t = self.time
        mask = t >= t[-1] - window - 1e-12
        return float(np.mean(self[name][mask]))

    def to_pandas(self):
        """A DataFrame with one column per signal (units in ``df.attrs['units']``)."""
        import pandas as pd

        frame = pd.DataFrame(self.series, columns=list(self.columns))
        frame.attrs["units"] = self.units
        frame.attrs["status"] = self.status
        frame.attrs["message"] = self.message
        frame.attrs["metadata"] = dict(self.metadata)
        return frame

    def to_csv(self, path):
        """Write the signals as CSV (atomically: written to a temporary name, then renamed)."""
        frame = self.to_pandas()
        write_atomic(path, lambda handle: frame.to_csv(handle, index=False, float_format="%.10g"))


def signed_peak(values):
    """The sample of largest magnitude, with its sign (0 for an empty signal)."""
    values = np.asarray(values)
    if values.size == 0:
        return 0.0
    return float(values[int(np.argmax(np.abs(values)))])


def write_atomic(path, write, mode="w"):
    """Write a file through ``write(handle)`` to a temporary name in the same folder, flush it to
    disk, then rename it over ``path``.

    An interrupted or failed write leaves no partial file under ``path``, and a crash after the
    rename does not leave an empty one.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    # mkstemp creates mode 0600; results handed to colleagues get the usual 0666 less the umask
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    try:
        with os.fdopen(fd, mode, **({"newline": ""} if "b" not in mode else {})) as handle:
            write(handle)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def write_json(path, data):
    """Write JSON atomically (non-finite floats are refused, never written as NaN)."""
    text = json.dumps(_jsonable(data), indent=2, allow_nan=False)
    write_atomic(path, lambda handle: handle.write(text + "\n"))


def _jsonable(value):
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return [_jsonable(v) for v in value.tolist()]
    if isinstance(value, (np.floating, float)):
        value = float(value)
        if not math.isfinite(value):
            raise ValueError("refusing to write a non-finite number to JSON")
        return value
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


# the faces that write a study's result object into a folder (docs/architecture.md)
WRITERS_MODULE = "rollplane.writers"


def write_result(result, out, **options):
    """Write a study's result object into folder ``out`` with its writer from the faces.

    A study's result has a ``write(out)`` method for convenience; it comes here, and the writer is
    found by name in :mod:`rollplane.writers` when called (as pandas' ``DataFrame.plot`` finds
    its plotting backend), so that no study imports the figures and a user of the data alone
    never loads matplotlib.

    Parameters
    ----------
    result : object
        A result object with a writer (:func:`rollplane.writers.write`).
    out : str or Path
        The folder.
    **options
        The writer's options (e.g. ``progress``).

    Returns
    -------
    Path or list of Path
        What the writer returns.
    """
    import importlib

    return importlib.import_module(WRITERS_MODULE).write(result, out, **options)
