"""The ISO 3888-2 lane change's driving line and the handling model's preview driver, and the
spin-out criterion (docs/handling.md, "Steering and the driver", "Runs that end early").

References: the lanes' own bounds (the line must keep the vehicle's outline inside them, checked
here with the exact rotated rectangle, not the line's small-angle rows), the cone-hit count of
rollplane.measures.handling, the kinematic limit of a friction-limited turn (|a_y| = |u r| <= mu g
in a steady turn), and mirror symmetry.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest
from oversteering_vehicle import oversteering_full_vehicle

import rollplane
from rollplane.steering import KMH, LaneChange
from rollplane.studies import handling as study

G = 9.81


@pytest.fixture(scope="module")
def full():
    return rollplane.load_vehicle(model="full")


def _outline_corners(X, Y, psi, front, rear, half):
    """The plan outline's four corners, ``(x, y)`` arrays ``4 x n``, SAE (y right)."""
    xs, ys = [], []
    for s in (front, -rear):
        for side in (1.0, -1.0):
            xs.append(X + s * np.cos(psi) - side * half * np.sin(psi))
            ys.append(Y + s * np.sin(psi) + side * half * np.cos(psi))
    return np.array(xs), np.array(ys)


def _clearance(xs, ys, lanes):
    """The smallest distance [m] of any corner inside a lane's stretch from that lane's edges
    (negative: outside)."""
    worst = np.inf
    for x0, x1, y0, y1 in lanes:
        beside = (xs >= x0) & (xs <= x1)
        if beside.any():
            worst = min(worst, float(np.min(ys[beside] - y0)), float(np.min(y1 - ys[beside])))
    return worst


@pytest.mark.parametrize("kmh, direction", [(40.0, "left"), (80.0, "right")])
def test_driving_line_keeps_the_outline_inside_the_lanes(kmh, direction):
    course = LaneChange(width=1.8, speed=kmh * KMH, direction=direction)
    line = course.driving_line(1.25, 1.45)
    X, Y = line
    assert np.allclose(X, course.path_table()[0])
    psi = np.arctan(np.gradient(Y, X))
    xs, ys = _outline_corners(X, Y, psi, 1.25, 1.45, 0.9)
    # the line's margin (0.12 m) less the small-angle rows' error at a few degrees of heading
    assert _clearance(xs, ys, course.lanes()) > 0.1
    # straight on the entry lane's centre from the run-in, straight after the course
    assert np.allclose(Y[X < -20.0], course.lane_centres()[0], atol=1e-12)
    assert np.ptp(Y[X > course.length + 10.0]) < 1e-12
    # the swerve goes the way of the course
    side = -1.0 if direction == "left" else 1.0
    assert side * Y[np.argmin(np.abs(X - 31.0))] > 2.5


def test_driving_line_mirrors_and_refuses_bad_input():
    left = LaneChange(width=1.8, speed=15.0).driving_line(1.25, 1.45)
    right = LaneChange(width=1.8, speed=15.0, direction="right").driving_line(1.25, 1.45)
    assert np.allclose(right[1], -left[1], atol=1e-9)
    with pytest.raises(ValueError, match="^length_front"):
        LaneChange(width=1.8).driving_line(0.0, 1.45)
    with pytest.raises(ValueError, match="^margin"):
        LaneChange(width=1.8).driving_line(1.25, 1.45, margin=-0.1)
    with pytest.raises(ValueError, match="^margin"):
        LaneChange(width=1.8).driving_line(1.25, 1.45, margin=0.5)


def _lane_run(vehicle, kmh, direction="left"):
    course = LaneChange.for_vehicle(vehicle, speed=kmh * KMH, direction=direction)
    result = rollplane.simulate(vehicle, steering=course,
                                duration=(course.length - course.initial_x + 10.0) / course.speed)
    return course, result


def _assert_clean(vehicle, course, result):
    """The run got through: no early end, past the course, the plan outline inside every lane
    and no cone hit by the study's count. Returns the run's frame and its ``X``, ``Y``."""
    assert result.status == "ok"
    frame = result.to_pandas()
    X, Y = frame["X"].to_numpy(), frame["Y"].to_numpy()
    psi = np.radians(frame["psi_deg"].to_numpy())
    assert X[-1] > course.length
    xs, ys = _outline_corners(X, Y, psi, vehicle.front.x, -vehicle.rear.x, 0.5 * vehicle.width)
    assert _clearance(xs, ys, course.lanes()) > 0.0       # the outline inside every lane
    outline = {"length_front": vehicle.front.x, "length_rear": -vehicle.rear.x,
               "half_width": 0.5 * vehicle.width}
    row = study.lane_change_series([(course.speed, result)], course.lanes(), outline)["runs"][0]
    assert row["cone_hits"] == 0 and row["clean"]
    return frame, X, Y


def test_lane_change_clean_at_a_modest_speed(full):
    course, result = _lane_run(full, 40.0)
    frame, X, Y = _assert_clean(full, course, result)
    # the driver follows its line closely (the lanes leave 0.2-0.65 m either side)
    line = course.driving_line(full.front.x, -full.rear.x)
    inside = (X > 0.0) & (X < course.length)
    assert np.max(np.abs(Y[inside] - np.interp(X[inside], *line))) < 0.12
    # and the car ends back on a straight heading in the exit lane
    exit_lane = course.lanes()[2]
    assert exit_lane[2] < Y[-1] < exit_lane[3] and abs(frame["r_deg_s"].iloc[-1]) < 3.0


def test_lane_change_clean_at_a_road_car_speed(full):
    # ISO 3888-2 at 55 km/h: the line asks 6.7 m/s^2 steady, the reversals more; the default
    # car (an understeering limit at 0.95 g) and the driver get through without a cone
    course, result = _lane_run(full, 55.0)
    frame, X, Y = _assert_clean(full, course, result)
    # a real manoeuvre: past 0.7 g
    assert np.max(np.abs(frame["a_y"].to_numpy())) > 0.7 * G
    # the driver follows its line within the line's margin (0.12 m from each lane edge)
    line = course.driving_line(full.front.x, -full.rear.x)
    inside = (X > 0.0) & (X < course.length)
    assert np.max(np.abs(Y[inside] - np.interp(X[inside], *line))) < 0.1


def test_lane_change_mirror_symmetry(full):
    _, left = _lane_run(full, 40.0)
    _, right = _lane_run(full, 40.0, "right")
    a, b = left.to_pandas(), right.to_pandas()
    assert len(a) == len(b)
    for name, sign in (("Y", -1.0), ("r_deg_s", -1.0), ("delta_sw_deg", -1.0), ("X", 1.0),
                       ("roll_deg", -1.0)):
        scale = np.ptp(a[name].to_numpy())
        # the integrator's tolerance, amplified by the closed loop over 7 s
        assert np.max(np.abs(b[name].to_numpy() - sign * a[name].to_numpy())) < 1e-4 * scale


@dataclass(frozen=True)
class _OffsetPath:
    """A straight path ``offset`` [m] to the right of the start: the driver's step response."""

    offset: float
    speed: float
    speed_mode: str = "hold"
    initial_x: float = 0.0

    def steer_table(self, duration):
        return np.array([[0.0, duration], [0.0, 0.0]])

    def driving_line(self, length_front, length_rear):
        x = np.linspace(-10.0, 2000.0, 8041)
        return np.vstack((x, np.full_like(x, self.offset)))


@pytest.mark.parametrize("speed, offset", [(10.0, 0.5), (25.0, 0.2)])
def test_driver_converges_to_an_offset_path_without_oscillating(full, speed, offset):
    result = rollplane.simulate(full, steering=_OffsetPath(offset, speed), duration=8.0)
    assert result.status == "ok"
    frame = result.to_pandas()
    Y = frame["Y"].to_numpy()
    # settles on the path: within 1 mm after 8 s, heading straight
    assert abs(Y[-1] - offset) < 1e-3 and abs(frame["psi_deg"].iloc[-1]) < 0.05
    # without oscillating: the preview loop's damping ratio is 1/sqrt(2) (4.3 % overshoot in
    # the kinematic limit); the car's lag adds a little, and no second swing of note
    overshoot = (np.max(Y) - offset) / offset
    assert overshoot < 0.15
    crossed = np.nonzero(Y > offset)[0]
    if len(crossed):
        assert np.min(Y[crossed[0]:]) > offset - 0.05 * offset
    # and it gets there: 90 % of the way within 3 s
    reach = frame["t"].to_numpy()[np.argmax(Y > 0.9 * offset)]
    assert 0.0 < reach < 3.0


def test_study_lane_change_metric_is_a_number(full):
    result = study.handling_study(full, dampers=("linear",), tests=("lane_change",))
    block = result.metrics["lane_change"]
    speed = block["highest_clean_speed_m_s"]["linear"]
    assert speed is not None and np.isfinite(speed) and speed >= 40.0 * KMH
    runs = block["runs"]["linear"]
    # every run below the highest clean speed is clean; the series ends in a failure
    assert all(r["clean"] for r in runs if r["speed_m_s"] <= speed)
    assert not runs[-1]["clean"]


def test_study_lane_change_clean_at_road_car_speeds(full):
    # the study's series on the default car: clean through 55 km/h (at 60 km/h it is at its
    # limit, docs/handling.md "Where the default car fails")
    result = study.handling_study(full, dampers=("linear",), tests=("lane_change",))
    block = result.metrics["lane_change"]
    assert block["highest_clean_speed_m_s"]["linear"] >= 55.0 * KMH - 1e-9


@pytest.fixture(scope="module")
def oversteering(tmp_path_factory):
    return oversteering_full_vehicle(tmp_path_factory.mktemp("oversteering"))


def test_spin_out_by_a_yaw_rate_friction_cannot_give(oversteering):
    full = oversteering
    # a 40 deg step at 90 km/h: the yaw rate goes beyond 3 mu g / u (a_y = u r would be three
    # times what mu = 1 allows) before the sideslip reaches 30 deg: a spin
    result = rollplane.simulate(full, input="step-steer", steer=40.0, speed=90.0 * KMH,
                                duration=5.0)
    assert result.status == "spun out"
    frame = result.to_pandas()
    last = frame.iloc[-1]
    assert abs(np.radians(last["r_deg_s"])) * last["u"] > 2.99 * G
    assert abs(last["beta_deg"]) < 30.0
    assert frame["t"].iloc[-1] < 5.0
    # a controlled step steer runs to its end, its yaw rate within what friction allows
    calm = rollplane.simulate(full, input="step-steer", steer=20.0, speed=80.0 * KMH,
                              duration=5.0)
    assert calm.status == "ok"
    frame = calm.to_pandas()
    assert np.max(np.abs(np.radians(frame["r_deg_s"]) * frame["u"])) < G
    # a sine with dwell at 6.5 A (A = 27 deg) that recovers: its yaw-rate transient (2 mu g)
    # is not a spin
    recovers = rollplane.simulate(full, input="sine-dwell", steer=6.5 * 27.0, speed=80.0 * KMH,
                                  duration=5.0, damper="bilinear", zeta_c=0.1, rho=5.0)
    assert recovers.status == "ok" and recovers.to_pandas()["t"].iloc[-1] == pytest.approx(5.0)
