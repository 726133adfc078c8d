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
offset sections with a half-cosine (continuous slope): the course as drawn. The line the
handling model's driver follows is :meth:`LaneChange.driving_line`: the smooth line of least peak
curvature on which the vehicle's plan outline stays inside every lane (a linear programme over a
cubic spline), the line a test driver takes through the gates. The standard's driver releases the
throttle at the entry; this tool holds the speed (HANDLING.md 3), and the test's result is the
highest speed through the course without a cone hit.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import ClassVar

import numpy as np
from scipy.interpolate import BSpline
from scipy.optimize import linprog

from .steering import KMH, _SteeringInput, _duration, _positive, _speed

SECTION_LENGTHS = (12.0, 13.5, 11.0, 12.5, 12.0)   # [m], ISO 3888-2:2011 Table 1
SIDE_LANE_GAP = 1.0                                # [m], entry lane edge to side lane edge
RUN_IN = 50.0        # [m] of straight path before the course (the driver settles)
RUN_OUT = 50.0       # [m] after it
PATH_STEP = 0.25     # [m] between the points of the path table
# the driving line (LaneChange.driving_line): the lanes narrowed on each side by what the line
# cannot know, the body's sideslip (3 deg at 0.65 g over the 1.45 m from the reference to the
# rear axle: 0.08 m) and the driver's tracking error (a few cm)
LINE_MARGIN = 0.12   # [m]
LINE_KNOT_STEP = 1.0     # [m] between the spline's knots: well below the lanes' 11-13.5 m
LINE_START = -15.0       # [m] the line is straight on the entry lane's centre before this X
LINE_BODY_POINTS = 7     # points along each side of the outline that the lanes hold
# the line's curvature grows from zero to its peak over no less than this time at the course's
# speed: a driver's steering and the car's yaw response take that long (ISO 7401 yaw-rate
# response times of cars: 0.2-0.4 s)
LINE_RAMP_TIME = 0.3     # [s]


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

    def driving_line(self, length_front, length_rear, margin=LINE_MARGIN):
        """The line the driver follows, ``2 x n`` ``[X [m], Y [m]]`` on the grid of
        :meth:`path_table`: the smooth line of least peak curvature on which a vehicle's plan
        outline stays inside every lane.

        The vehicle is the rectangle of :func:`rollplane.measures.handling.cone_hits` (from
        ``length_rear`` behind the reference point to ``length_front`` ahead of it, the course's
        ``width`` wide) moving along the line with its heading on the line's tangent (no
        sideslip: ``margin`` [m] off each lane edge stands for it). The line is a cubic spline
        (knots every ``LINE_KNOT_STEP``), straight on the entry lane's centre up to
        ``LINE_START`` and straight after the course, its curvature growing from zero to its
        peak over no less than ``LINE_RAMP_TIME`` at the course's ``speed``. Two linear
        programmes (SciPy's HiGHS) under the lanes' bounds on ``Y + s Y' +- width/2`` at
        ``LINE_BODY_POINTS`` points ``s`` along the body (small heading angles: ``cos psi``
        taken as 1): the least peak ``|Y''|``, then, within a thousandth of it, the least total
        curvature (no needless weaving). Its peak curvature times the speed squared is the
        lateral acceleration the course needs: on a 1.8 m wide car with 1.25 m / 1.45 m to the
        axles, 0.026-0.029 1/m, 7.5 m/s^2 at 60 km/h and 14 m/s^2 at 80 km/h.

        Parameters
        ----------
        length_front, length_rear : float
            Reference point (the frame origin) to the front and rear axle [m] (> 0).
        margin : float
            Clearance kept from every lane edge [m] (>= 0).

        Raises
        ------
        ValueError
            Naming ``length_front``, ``length_rear`` or ``margin`` when out of range or when the
            lanes cannot hold the vehicle.
        """
        length_front = _positive(length_front, "length_front")
        length_rear = _positive(length_rear, "length_rear")
        if not (isinstance(margin, (int, float)) and margin >= 0.0):
            raise ValueError(f"margin: expected a clearance >= 0 m, got {margin!r}")
        y = _driving_line(self.lanes(), float(self.width), float(length_front),
                          float(length_rear), float(margin), LINE_RAMP_TIME * self.speed)
        x = self.path_table()[0]
        return np.ascontiguousarray(np.vstack((x, y(x))))

    def arrival_time(self, x):
        """Time [s] at which the vehicle reaches ``X`` at the held speed (``X = -RUN_IN`` at 0)."""
        return (float(x) + RUN_IN) / self.speed

    def steer_table(self, duration):
        """Zero (the driver steers): ``[[0, duration], [0, 0]]``."""
        duration = _duration(duration)
        return np.array([[0.0, duration], [0.0, 0.0]])



@lru_cache(maxsize=32)
def _driving_line(lanes, width, length_front, length_rear, margin, ramp):
    """The least-peak-curvature line of :meth:`LaneChange.driving_line` as a callable
    ``Y(X)`` (straight outside the spline's span)."""
    end = lanes[-1][1] + length_rear + 2.0 * LINE_KNOT_STEP
    start = LINE_START
    inner = np.arange(start, end + LINE_KNOT_STEP, LINE_KNOT_STEP)
    end = float(inner[-1])
    knots = np.concatenate(([start] * 3, inner, [end] * 3))
    n = len(knots) - 4
    xs = np.arange(start, end + 1e-9, PATH_STEP)
    eye = np.eye(n)
    splines = [BSpline(knots, eye[i], 3) for i in range(n)]
    basis = [np.stack([s.derivative(d)(xs) if d else s(xs) for s in splines], axis=1)
             for d in range(3)]
    # the lanes' bounds on the outline, rows over the spline's n coefficients
    rows, bounds_ub = [], []
    half = 0.5 * width + margin
    for x0, x1, y0, y1 in lanes:
        if y1 - y0 < 2.0 * half:
            raise ValueError(f"margin: a lane {y1 - y0:.3g} m wide cannot hold the vehicle's "
                             f"{width:.3g} m with {margin:.3g} m each side")
    for s in np.linspace(-length_rear, length_front, LINE_BODY_POINTS):
        y_body = basis[0] + s * basis[1]
        for x0, x1, y0, y1 in lanes:
            block = y_body[(xs + s >= x0) & (xs + s <= x1)]
            rows += [block, -block]
            bounds_ub += [np.full(len(block), y1 - half), np.full(len(block), -(y0 + half))]
    lane_rows, lane_bounds = np.vstack(rows), np.concatenate(bounds_ub)
    # straight on the entry lane's centre at the start (value, slope, curvature: the first three
    # coefficients), straight at the end (the last three equal)
    centre = 0.5 * (lanes[0][2] + lanes[0][3])
    fixed = [(centre, centre)] * 3 + [(None, None)] * (n - 3)
    ends = np.zeros((2, n))
    ends[0, n - 1], ends[0, n - 2] = 1.0, -1.0
    ends[1, n - 1], ends[1, n - 3] = 1.0, -1.0
    m = len(xs)
    curvature = basis[2]
    middles = 0.5 * (inner[1:] + inner[:-1])
    rate = np.stack([s.derivative(3)(middles) for s in splines], axis=1)   # dY''/dX per interval

    def solve(cost, rows, bounds_ub, bounds):
        """The linear programme over the coefficients and ``len(bounds)`` more variables."""
        extra = len(bounds)
        a_ub = np.vstack([np.hstack((lane_rows, np.zeros((len(lane_rows), extra))))] + rows)
        result = linprog(cost, A_ub=a_ub, b_ub=np.concatenate([lane_bounds] + bounds_ub),
                         A_eq=np.hstack((ends, np.zeros((2, extra)))), b_eq=np.zeros(2),
                         bounds=fixed + bounds, method="highs")
        if result.status != 0:
            raise ValueError(f"length_front, length_rear: no line keeps a "
                             f"{length_rear + length_front:.3g} m long vehicle inside the lanes "
                             f"({result.message})")
        return result
    # first the least peak curvature c: |Y''| <= c everywhere and |dY''/dX| <= c / ramp (the
    # curvature builds up over at least the ramp length)
    ones = np.ones((m, 1))
    slow = np.full((len(middles), 1), 1.0 / ramp)
    peak = solve(np.concatenate((np.zeros(n), [1.0])),
                 [np.hstack((curvature, -ones)), np.hstack((-curvature, -ones)),
                  np.hstack((rate, -slow)), np.hstack((-rate, -slow))],
                 [np.zeros(m)] * 2 + [np.zeros(len(middles))] * 2, [(0.0, None)]).x[-1]
    # then, among the lines within a thousandth of it, the one of least total curvature (no
    # needless weaving): w_j >= |Y''(x_j)|, sum w_j least
    peak *= 1.001
    eye_m = np.eye(m)
    zero_m = np.zeros((len(middles), m))
    result = solve(np.concatenate((np.zeros(n), np.ones(m))),
                   [np.hstack((curvature, -eye_m)), np.hstack((-curvature, -eye_m)),
                    np.hstack((rate, zero_m)), np.hstack((-rate, zero_m))],
                   [np.zeros(m)] * 2 + [np.full(len(middles), peak / ramp)] * 2,
                   [(0.0, peak)] * m)
    line = BSpline(knots, result.x[:n], 3)
    first, last = float(line(start)), float(line(end))
    return lambda x: np.where(x <= start, first, np.where(x >= end, last,
                                                          line(np.clip(x, start, end))))
