"""The ISO 3888-2:2011 obstacle-avoidance lane change: the course from the vehicle's width.

Five sections (ISO 3888-2:2011, Table 1), lengths and lane widths for a vehicle of width ``w``:

| section | length | lane width |
|---|---|---|
| 1 entry lane | 12 m | ``1.1 w + 0.25 m`` |
| 2 lane offset | 13.5 m | - |
| 3 side lane | 11 m | ``w + 1 m`` |
| 4 lane offset | 12.5 m | - |
| 5 exit lane | 12 m | ``1.3 w + 0.25 m``, at least 3 m |

The side lane lies 1 m beyond the entry lane (the gap between the entry lane's edge on the side of
the swerve and the side lane's near edge, ISO 3888-2 Figure 1); the exit lane shares the entry
lane's outer edge (the edge away from the swerve). The standard swerves to the LEFT (driving on
the right); ``direction = "right"`` mirrors the course.

Coordinates: ``X`` [m] forward along the course from the start of section 1, ``Y`` [m] positive
to the RIGHT (SAE, HANDLING.md 1), ``Y = 0`` on the entry lane's centreline. The centreline path
(:meth:`LaneChange.path_table`) follows each lane's centre and blends between them through the
offset sections with a half-cosine (continuous slope), the reference of a preview driver. The
standard's driver releases the throttle at the entry; this tool holds the speed (HANDLING.md 3),
and the test's result is the highest speed through the course without a cone hit.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from .steering import KMH, _SteeringInput, _duration, _positive, _speed

SECTION_LENGTHS = (12.0, 13.5, 11.0, 12.5, 12.0)   # [m], ISO 3888-2:2011 Table 1
SIDE_LANE_GAP = 1.0                                # [m], entry lane edge to side lane edge
RUN_IN = 50.0        # [m] of straight path before the course (the driver settles)
RUN_OUT = 50.0       # [m] after it
PATH_STEP = 0.25     # [m] between the points of the path table


def lane_widths(width):
    """``(entry, side, exit)`` lane widths [m] for a vehicle of ``width`` [m] (Table 1)."""
    width = _positive(width, "width")
    return (1.1 * width + 0.25, width + 1.0, max(1.3 * width + 0.25, 3.0))


@dataclass(frozen=True)
class LaneChange(_SteeringInput):
    """The ISO 3888-2 course, driven at a held speed by the handling model's path-following
    driver (its open-loop ``steer_table`` is zero: the driver's steer is added to it).

    Parameters
    ----------
    width : float
        Vehicle width [m] (> 0): the course is built from it (a full vehicle's width over the
        tires, e.g. ``2 * half_track + tire width``; the caller chooses).
    speed : float
        Held speed [m/s]; default 80 km/h (the standard's nominal entry speed).
    direction : {"left", "right"}
        The swerve; default "left" (the standard's).

    The vehicle starts (``t = 0``) on the entry lane's centreline at ``X = initial_x = -RUN_IN``,
    heading along ``X``.
    """

    kind: ClassVar[str] = "lane-change"
    width: float
    speed: float = 80.0 * KMH
    direction: str = "left"
    speed_mode: str = field(default="hold", init=False)
    initial_x: ClassVar[float] = -RUN_IN

    @classmethod
    def for_vehicle(cls, vehicle, **options):
        """The course for a full vehicle's overall ``width`` (its file's top-level ``width``).

        Raises
        ------
        ValueError
            Naming ``width`` when the vehicle has none.
        """
        width = getattr(vehicle, "width", None)
        if width is None:
            raise ValueError("width: the vehicle has no overall width (the file's top-level "
                             "width = \"1.80 m\"), needed for the ISO 3888-2 course")
        return cls(width=width, **options)

    def __post_init__(self):
        _positive(self.width, "width")
        _speed(self.speed)
        if self.direction not in ("left", "right"):
            raise ValueError(f"direction: expected \"left\" or \"right\", got {self.direction!r}")

    @property
    def _side(self):
        """-1 for a swerve to the left (negative Y), +1 to the right."""
        return -1.0 if self.direction == "left" else 1.0

    @property
    def section_starts(self):
        """``X`` [m] of the start of each section and the end of the course (6 values)."""
        return tuple(float(x) for x in np.concatenate(([0.0], np.cumsum(SECTION_LENGTHS))))

    @property
    def length(self):
        """The course length [m] (61 m)."""
        return self.section_starts[-1]

    def lanes(self):
        """The three lanes as ``(x_start, x_end, y_min, y_max)`` [m] (Y positive right).

        Returns
        -------
        tuple of tuple
            entry lane (section 1), side lane (section 3), exit lane (section 5).
        """
        w1, w3, w5 = lane_widths(self.width)
        s = self._side
        x = self.section_starts
        outer = -s * w1 / 2.0                 # the entry lane's edge away from the swerve
        near3 = s * (w1 / 2.0 + SIDE_LANE_GAP)
        lanes = ((x[0], x[1], -w1 / 2.0, w1 / 2.0),
                 (x[2], x[3]) + tuple(sorted((near3, near3 + s * w3))),
                 (x[4], x[5]) + tuple(sorted((outer, outer + s * w5))))
        return tuple(tuple(float(v) for v in lane) for lane in lanes)

    def lane_centres(self):
        """Centreline ``Y`` [m] of the entry, side and exit lanes."""
        return tuple(0.5 * (lane[2] + lane[3]) for lane in self.lanes())

    def cones(self):
        """Cone positions ``[X, Y]`` [m], ``n x 2``: both edges of each lane at its start, middle
        and end (the gates a cone hit is judged against)."""
        points = []
        for x0, x1, y0, y1 in self.lanes():
            for x in (x0, 0.5 * (x0 + x1), x1):
                points += [(x, y0), (x, y1)]
        return np.array(points)

    def path_y(self, x):
        """The centreline path ``Y`` [m] at ``X`` [m] (arrays broadcast)."""
        x = np.asarray(x, dtype=float)
        c1, c3, c5 = self.lane_centres()
        xs = self.section_starts
        y = np.full_like(x, c1)
        blend = lambda u: 0.5 - 0.5 * np.cos(np.pi * np.clip(u, 0.0, 1.0))  # noqa: E731
        y = np.where(x >= xs[1], c1 + (c3 - c1) * blend((x - xs[1]) / SECTION_LENGTHS[1]), y)
        y = np.where(x >= xs[3], c3 + (c5 - c3) * blend((x - xs[3]) / SECTION_LENGTHS[3]), y)
        return y

    def path_table(self):
        """The centreline path, ``2 x n`` ``[X [m], Y_path [m]]`` from ``-RUN_IN`` to
        ``length + RUN_OUT`` (Y positive to the RIGHT)."""
        n = int(round((self.length + RUN_IN + RUN_OUT) / PATH_STEP)) + 1
        x = np.linspace(-RUN_IN, self.length + RUN_OUT, n)
        return np.ascontiguousarray(np.vstack((x, self.path_y(x))))

    def arrival_time(self, x):
        """Time [s] at which the vehicle reaches ``X`` at the held speed (``X = -RUN_IN`` at 0)."""
        return (float(x) + RUN_IN) / self.speed

    def steer_table(self, duration):
        """Zero (the driver steers): ``[[0, duration], [0, 0]]``."""
        duration = _duration(duration)
        return np.array([[0.0, duration], [0.0, 0.0]])

