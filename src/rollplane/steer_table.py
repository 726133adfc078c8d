"""A measured or designed steering input from a CSV file (HANDLING.md 3, ``--input steer-table``).

The file has a header row and one row per sample:

- a time column: ``t``, ``time`` or ``time_s`` [s], strictly increasing;
- a steering-wheel angle column: ``delta_sw_deg``, ``steer_deg``, ``steering_wheel_angle_deg``
  or ``steer`` [deg], positive steering to the RIGHT;
- optionally a speed column (``speed``, ``speed_m_s``, ``u``) [m/s, > 0], or a longitudinal
  acceleration column (``a_x``, ``a_x_m_s2``) [m/s^2] (not both).

With a speed column the speed is held to it (``speed_mode = "hold"``, its first value the
initial speed); with an ``a_x`` column the run starts at the given ``speed`` and follows the
acceleration (``speed_mode = "a_x"``); with neither it holds the given ``speed``.
``demand_table(duration)`` gives the column's history. Every error is one line naming the row or
column.
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

import numpy as np

from .steering import _SteeringInput, _duration, _speed

TIME_COLUMNS = ("t", "time", "time_s")
STEER_COLUMNS = ("delta_sw_deg", "steer_deg", "steering_wheel_angle_deg", "steer")
SPEED_COLUMNS = ("speed", "speed_m_s", "u")
A_X_COLUMNS = ("a_x", "a_x_m_s2")


@dataclass(frozen=True, eq=False)
class SteerTable(_SteeringInput):
    """A tabulated steering-wheel angle, with an optional speed or ``a_x`` history.

    Parameters
    ----------
    time : array
        [s], strictly increasing, at least two samples, starting at or after 0.
    steer : array
        Steering-wheel angle [deg], positive right.
    speed : float
        Initial (and, without a column, held) speed [m/s] (> 0).
    speed_column : array or None
        Speed [m/s] per sample (> 0): the held speed's reference (``speed_mode = "hold"``).
    a_x_column : array or None
        Longitudinal acceleration [m/s^2] per sample: ``speed_mode = "a_x"``.
    source : str
        Where the table came from (for messages).
    """

    kind: ClassVar[str] = "steer-table"
    time: np.ndarray
    steer: np.ndarray
    speed: float
    speed_column: np.ndarray | None = None
    a_x_column: np.ndarray | None = None
    source: str = "table"
    speed_mode: str = field(default="hold", init=False)

    def __post_init__(self):
        t = np.asarray(self.time, dtype=float)
        d = np.asarray(self.steer, dtype=float)
        if t.ndim != 1 or t.size < 2 or d.shape != t.shape:
            raise ValueError("steer: expected time and steer arrays of the same length (>= 2)")
        if not np.all(np.isfinite(t)) or not np.all(np.isfinite(d)):
            raise ValueError("time/steer: must be finite")
        if t[0] < 0:
            raise ValueError(f"time: must start at or after 0, got {t[0]!r}")
        if np.any(np.diff(t) <= 0):
            i = int(np.flatnonzero(np.diff(t) <= 0)[0]) + 1
            raise ValueError(f"time: not increasing at sample {i + 1} ({t[i]!r} after "
                             f"{t[i - 1]!r})")
        object.__setattr__(self, "time", t)
        object.__setattr__(self, "steer", d)
        _speed(self.speed)
        if self.speed_column is not None and self.a_x_column is not None:
            raise ValueError("speed_column/a_x_column: give one of them, not both")
        for name in ("speed_column", "a_x_column"):
            column = getattr(self, name)
            if column is None:
                continue
            column = np.asarray(column, dtype=float)
            if column.shape != t.shape or not np.all(np.isfinite(column)):
                raise ValueError(f"{name}: expected finite values, one per sample")
            if name == "speed_column" and np.any(column <= 0):
                raise ValueError("speed_column: must be > 0 for a steering input")
            object.__setattr__(self, name, column)
        mode = "a_x" if self.a_x_column is not None else "hold"
        object.__setattr__(self, "speed_mode", mode)

    def _extend(self, values, duration):
        """``[t, values]`` over ``[0, duration]``: the first value before the table, the last
        after it, linear between."""
        t, v = self.time, values
        grid = np.concatenate((t[t < duration], [duration]))
        out = np.interp(grid, t, v)
        if grid[0] > 0.0:
            grid, out = np.concatenate(([0.0], grid)), np.concatenate(([v[0]], out))
        return np.ascontiguousarray(np.vstack((grid, out)))

    def steer_table(self, duration):
        table = self._extend(self.steer, _duration(duration))
        table[1] = np.radians(table[1])
        return table

    def speed_table(self, duration):
        """``[t, speed [m/s]]`` of the speed column."""
        if self.speed_column is None:
            raise ValueError(f"{self.source}: has no speed column")
        return self._extend(self.speed_column, _duration(duration))

    def a_x_table(self, duration):
        """``[t, a_x [m/s^2]]`` of the ``a_x`` column."""
        if self.a_x_column is None:
            raise ValueError(f"{self.source}: has no a_x column")
        return self._extend(self.a_x_column, _duration(duration))

    def demand_table(self, duration):
        """``[t, speed [m/s]]`` (a speed column), ``[t, a_x [m/s^2]]`` (an ``a_x`` column) or
        None (the speed held at ``speed``)."""
        if self.speed_column is not None:
            return self.speed_table(duration)
        if self.a_x_column is not None:
            return self.a_x_table(duration)
        return None

    def __eq__(self, other):
        if not isinstance(other, SteerTable):
            return NotImplemented
        same = lambda a, b: (a is None and b is None) or (  # noqa: E731
            a is not None and b is not None and np.array_equal(a, b))
        return (same(self.time, other.time) and same(self.steer, other.steer)
                and self.speed == other.speed and same(self.speed_column, other.speed_column)
                and same(self.a_x_column, other.a_x_column))

    __hash__ = None


def _column(header, names, what, path, required):
    found = [i for i, name in enumerate(header) if name in names]
    if len(found) > 1:
        raise ValueError(f"{path}: more than one {what} column "
                         f"({', '.join(header[i] for i in found)})")
    if not found:
        if required:
            raise ValueError(f"{path}: no {what} column (header must name one of: "
                             f"{', '.join(names)}; got {', '.join(header) or 'nothing'})")
        return None
    return found[0]


def read_steer_table(path, speed=None):
    """Read a steering-input CSV (module docstring) into a :class:`SteerTable`.

    Parameters
    ----------
    path : str or Path
    speed : float, optional
        Initial speed [m/s]; required without a speed column (then named ``speed`` in the
        error), ignored with one (its first value is the initial speed).

    Raises
    ------
    ValueError
        One line naming the file and the row or column: no such file, no header, a missing or
        doubled column, a cell that is not a number or NaN, times not increasing, a speed
        <= 0, both speed and a_x columns.
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"steer table {path}: no such file")
    try:
        with path.open(newline="", encoding="utf-8-sig") as handle:
            rows = [row for row in csv.reader(handle) if row and any(cell.strip() for cell in row)
                    and not row[0].lstrip().startswith("#")]
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"steer table {path}: cannot read it ({exc})") from None
    where = f"steer table {path}"
    if not rows:
        raise ValueError(f"{where}: empty (expected a header row and samples)")
    header = [cell.strip().lower() for cell in rows[0]]
    columns = {"time": _column(header, TIME_COLUMNS, "time", where, True),
               "steer": _column(header, STEER_COLUMNS, "steering-wheel angle", where, True),
               "speed": _column(header, SPEED_COLUMNS, "speed", where, False),
               "a_x": _column(header, A_X_COLUMNS, "a_x", where, False)}
    if columns["speed"] is not None and columns["a_x"] is not None:
        raise ValueError(f"{where}: both a speed and an a_x column (give one)")
    data = {key: [] for key, index in columns.items() if index is not None}
    for line, row in enumerate(rows[1:], start=2):
        for key in data:
            index = columns[key]
            name = header[index]
            if index >= len(row):
                raise ValueError(f"{where}: row {line}: column {name!r} missing")
            try:
                value = float(row[index])
            except ValueError:
                raise ValueError(f"{where}: row {line}, column {name!r}: {row[index]!r} is not a "
                                 "number") from None
            if not math.isfinite(value):
                raise ValueError(f"{where}: row {line}, column {name!r}: must be finite, got "
                                 f"{row[index].strip()!r}")
            data[key].append(value)
    if len(data["time"]) < 2:
        raise ValueError(f"{where}: needs at least two samples")
    t = np.array(data["time"])
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise ValueError(f"{where}: row {i + 2}, column {header[columns['time']]!r}: times not "
                         f"increasing ({t[i]:g} s after {t[i - 1]:g} s)")
    if t[0] < 0:
        raise ValueError(f"{where}: row 2, column {header[columns['time']]!r}: times must start "
                         f"at or after 0, got {t[0]:g}")
    speed_column = np.array(data["speed"]) if "speed" in data else None
    if speed_column is not None:
        bad = np.flatnonzero(speed_column <= 0)
        if bad.size:
            raise ValueError(f"{where}: row {int(bad[0]) + 2}, column "
                             f"{header[columns['speed']]!r}: speed must be > 0 for a steering "
                             f"input, got {speed_column[bad[0]]:g}")
        initial = float(speed_column[0])
    else:
        if speed is None:
            raise ValueError(f"speed: required with {where} (it has no speed column)")
        initial = speed
    return SteerTable(time=t, steer=np.array(data["steer"]), speed=initial,
                      speed_column=speed_column,
                      a_x_column=np.array(data["a_x"]) if "a_x" in data else None,
                      source=where)
