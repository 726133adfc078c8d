"""Readers of measured files: ASAM MDF4 (asammdf), CSV and Parquet, as named channels with units.

A :class:`Recording` lists a file's channels and reads one by name as ``(time [s], values,
unit)``: the unit as the file gives it (the MDF channel's unit, a CSV or Parquet header's
brackets ``name [unit]``, a Parquet field's ``unit`` metadata), ``None`` where it gives none.
Converting to the model's units is :mod:`.channels`' business. An MDF file's channel groups
each have their own master (time) channel and rate; a table has one time column, ``t`` unless
the channel map names another (its unit from its header, seconds without one).

Every failure is a :class:`~rollplane.measured.MeasuredRunError` naming the file and the
channel or row: a file that is missing, truncated or not MDF at all, a header without a name or
with a name twice, a value that is not a number, a time that does not increase.
"""
from __future__ import annotations

import csv
import gc
import re
import sys
from pathlib import Path

import numpy as np

from .run import TIME_COLUMN, MeasuredRunError

MDF_SUFFIXES = (".mf4", ".mdf", ".dat")
TABLE_SUFFIXES = (".csv", ".txt", ".parquet", ".pq")
_HEADER = re.compile(r"^(?P<name>.*?)\s*\[(?P<unit>[^\]]*)\]\s*$")


def split_header(text):
    """``("AccZ_CG", "g")`` for ``"AccZ_CG [g]"``; ``(name, None)`` without brackets."""
    text = text.strip()
    match = _HEADER.match(text)
    if match:
        return match["name"].strip(), match["unit"].strip()
    return text, None


class Recording:
    """The channels of a measured file (:func:`open_recording`).

    Attributes
    ----------
    path : Path
    format : {"mdf", "csv", "parquet"}
    names : tuple of str
        Every channel of the file (time channels excluded), in file order.
    """

    def __init__(self, path, fmt, names):
        self.path = Path(path)
        self.format = fmt
        self.names = tuple(names)

    @property
    def where(self):
        return f"measured run {self.path}"

    def unit(self, name):
        """The unit the file gives channel ``name`` (None if none)."""
        raise NotImplementedError

    def read(self, name):
        """``(time [s], values)`` of channel ``name`` (float arrays)."""
        raise NotImplementedError

    @property
    def line_offset(self):
        """File line of the first sample for the messages (a CSV: 2), else None."""
        return None

    def close(self):
        pass


def open_recording(path, time_channel=None):
    """Open a measured file by its suffix (``.mf4``/``.mdf``: MDF; ``.csv``; ``.parquet``).

    Parameters
    ----------
    path : str or Path
    time_channel : str, optional
        A table's time column (default ``t``); not used for MDF (each group's master).
    """
    path = Path(path)
    where = f"measured run {path}"
    if not path.is_file():
        raise MeasuredRunError(f"{where}: cannot read it (no such file)")
    suffix = path.suffix.lower()
    if suffix in MDF_SUFFIXES:
        return MdfRecording(path)
    if suffix in (".parquet", ".pq"):
        return _table_recording(path, "parquet", _read_parquet(path), time_channel, None)
    if suffix in (".csv", ".txt") or not suffix:
        header, columns = _read_csv(path)
        return _table_recording(path, "csv", (header, columns), time_channel, 2)
    raise MeasuredRunError(f"{where}: unknown file type {suffix!r} (MDF4: .mf4, .mdf; tables: "
                           ".csv, .parquet)")


# --- MDF --------------------------------------------------------------------------------------

class _QuietUnraisable:
    """asammdf's destructor of a half-opened file raises in ``__del__``; keep that noise (a
    second, multi-line message) off the terminal while a bad file is opened."""

    def __enter__(self):
        self._hook = sys.unraisablehook
        sys.unraisablehook = lambda *args: None

    def __exit__(self, *exc):
        gc.collect()
        sys.unraisablehook = self._hook
        return False


class MdfRecording(Recording):
    """An ASAM MDF file read through asammdf (only the channels asked for are read)."""

    def __init__(self, path):
        from asammdf import MDF

        where = f"measured run {path}"
        with open(path, "rb") as handle:
            magic = handle.read(8)
        if not magic.startswith(b"MDF"):
            raise MeasuredRunError(f"{where}: not an MDF file (its first bytes are "
                                   f"{magic[:8]!r}, an MDF file starts with 'MDF')")
        error = None
        with _QuietUnraisable():
            try:
                self.mdf = MDF(str(path))
            except Exception as exc:   # asammdf raises many kinds on a damaged file
                error = _first_line(exc)
            # the exception is gone here: its half-built file object is collected quietly
        if error is not None:
            raise MeasuredRunError(f"{where}: not a readable MDF file (truncated or damaged: "
                                   f"{error})")
        masters = set()
        names = []
        for name, entries in self.mdf.channels_db.items():
            for group, index in entries:
                if self.mdf.masters_db.get(group) == index:
                    masters.add(name)
        for name in self.mdf.channels_db:
            if name not in masters and name not in names:
                names.append(name)
        super().__init__(path, "mdf", names)
        self._signals = {}

    def _signal(self, name):
        if name not in self._signals:
            group, index = self.mdf.channels_db[name][0]
            error = None
            with _QuietUnraisable():
                try:
                    signal = self.mdf.get(group=group, index=index, raw=False)
                    time = np.asarray(signal.timestamps, dtype=float)
                    values = np.asarray(signal.samples, dtype=float)
                except Exception as exc:
                    error = _first_line(exc)
            if error is not None:
                raise MeasuredRunError(f"{self.where}: channel {name!r} cannot be read (the "
                                       f"file is truncated or damaged: {error})")
            if values.ndim != 1 or values.shape != time.shape:
                raise MeasuredRunError(f"{self.where}: channel {name!r} is not a scalar "
                                       "signal over time")
            _check_time(time, f"{self.where}: channel {name!r}, master (time) of channel group "
                              f"{group}", None)
            self._signals[name] = (time, values, signal.unit or None)
        return self._signals[name]

    def unit(self, name):
        return self._signal(name)[2]

    def read(self, name):
        time, values, _ = self._signal(name)
        return time, values

    def close(self):
        self.mdf.close()


def _first_line(exc):
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


# --- tables --------------------------------------------------------------------------------------

class TableRecording(Recording):
    """A CSV or Parquet table: one time column, the other columns on its samples."""

    def __init__(self, path, fmt, names, units, columns, time, time_name, line_offset):
        super().__init__(path, fmt, names)
        self._units = units
        self._columns = columns
        self.time = time
        self.time_name = time_name
        self._line_offset = line_offset

    @property
    def line_offset(self):
        return self._line_offset

    def unit(self, name):
        return self._units[name]

    def read(self, name):
        return self.time, self._columns[name]


def _table_recording(path, fmt, table, time_channel, line_offset):
    from .channels import to_si

    header, columns = table
    where = f"measured run {path}"
    names, units = [], {}
    for i, text in enumerate(header):
        name, unit = split_header(text)
        if not name:
            raise MeasuredRunError(f"{where}: column {i + 1} of the header has no name")
        if name in names:
            raise MeasuredRunError(f"{where}: column {name!r} appears twice in the header")
        names.append(name)
        units[name] = unit
    time_name = TIME_COLUMN if time_channel is None else time_channel
    if time_name not in names:
        raise MeasuredRunError(f"{where}: no time column {time_name!r} (columns: "
                               f"{', '.join(names)})")
    values = dict(zip(names, columns))
    time = values.pop(time_name)
    time_unit = units.pop(time_name)
    if time_unit:
        time = to_si(time, time_unit, "s", f"{where}: time column {time_name!r}")
    bad = np.flatnonzero(~np.isfinite(time))
    if bad.size:
        i = int(bad[0])
        raise MeasuredRunError(f"{where}: column {time_name!r}, {_row(i, line_offset)} is not "
                               "a finite time")
    _check_time(time, f"{where}: column {time_name!r}", line_offset)
    names.remove(time_name)
    return TableRecording(path, fmt, names, units, values, time, time_name, line_offset)


def _row(i, line_offset):
    return f"row {i + 1}" + (f" (line {i + line_offset})" if line_offset else "")


def _check_time(time, what, line_offset):
    bad = np.flatnonzero(np.diff(time) <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise MeasuredRunError(f"{what}, {_row(i, line_offset)}: time {time[i]:.9g} s does not "
                               f"increase (previous {time[i - 1]:.9g} s)")


def _read_csv(path):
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
    for r, row in enumerate(body):
        if len(row) != len(header):
            raise MeasuredRunError(f"{where}: row {r + 1} (line {r + 2}) has {len(row)} values, "
                                   f"the header {len(header)}")
    try:
        data = np.array(body, dtype=float).reshape(len(body), len(header))
    except ValueError:
        data = None
    if data is None:   # find the cell that is not a number, for the message
        names = [split_header(h)[0] for h in header]
        for r, row in enumerate(body):
            for name, cell in zip(names, row):
                text = cell.strip()
                try:
                    float(text)
                except ValueError:
                    what = "is empty" if not text else f"is not a number ({text!r})"
                    raise MeasuredRunError(f"{where}: column {name!r}, row {r + 1} (line "
                                           f"{r + 2}) {what}") from None
    return header, [np.ascontiguousarray(data[:, j]) for j in range(len(header))]


def _read_parquet(path):
    import pyarrow.parquet as pq

    where = f"measured run {path}"
    try:
        table = pq.read_table(path)
    except Exception as exc:
        raise MeasuredRunError(f"{where}: not a readable Parquet file ({_first_line(exc)})") \
            from None
    header, columns = [], []
    for field, column in zip(table.schema, table.columns):
        name = field.name
        meta = field.metadata or {}
        unit = meta.get(b"unit")
        if unit is not None and split_header(name)[1] is None:
            name = f"{name} [{unit.decode()}]"
        try:
            values = np.asarray(column.to_numpy(zero_copy_only=False), dtype=float)
        except (TypeError, ValueError):
            raise MeasuredRunError(f"{where}: column {split_header(name)[0]!r} is not numeric "
                                   f"({field.type})") from None
        header.append(name)
        columns.append(values)
    return header, columns
