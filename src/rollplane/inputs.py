"""Model inputs: road profiles under each wheel and the lateral acceleration.

MODEL.md section 7: the rounded pulse (bump or pothole, the paper's Eq. 19), the rounded step of
lateral acceleration (Eq. 20), and arbitrary road profiles ``z_0(x)`` per wheel and ``a_y(t)``
given as arrays. The compiled evaluators take plain floats and arrays; the dataclasses are the
user-facing descriptions, validated on construction.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

E2_OVER_4 = math.e ** 2 / 4.0


@njit(cache=True)
def rounded_pulse(t, amplitude, length, speed):
    """Rounded pulse road input, Eq. 19 of the paper.

    ``z_0(t) = z_0max (e^2/4) (2Vt/x_d)^2 exp(-2Vt/x_d)`` for ``t >= 0`` (zero before), with its
    peak ``z_0max`` at ``V t = x_d``.

    Parameters
    ----------
    t : float
        Time since the wheel reached the start of the pulse [s].
    amplitude : float
        ``z_0max`` [m]: positive for a bump, negative for a pothole.
    length : float
        ``x_d`` [m].
    speed : float
        Forward speed ``V`` [m/s].

    Returns
    -------
    z, z_dot : float
        Road elevation [m] and its time derivative [m/s].
    """
    if t <= 0.0:
        return 0.0, 0.0
    rate = 2.0 * speed / length
    tau = rate * t
    decay = math.exp(-tau)
    return (amplitude * E2_OVER_4 * tau * tau * decay,
            amplitude * E2_OVER_4 * rate * (2.0 * tau - tau * tau) * decay)


@njit(cache=True)
def rounded_step(t, a_max, sigma):
    """Rounded step lateral acceleration, Eq. 20 of the paper [m/s^2].

    ``a_y(t) = A_max [1 - exp(-sigma t)(1 + sigma t)]`` for ``t >= 0`` (zero before).

    Parameters
    ----------
    t : float
        Time since the start of the manoeuvre [s].
    a_max : float
        ``A_max`` [m/s^2]; positive pushes the sprung mass toward +y (right), a left-hand turn.
    sigma : float
        Rate parameter [1/s].
    """
    if t <= 0.0:
        return 0.0
    st = sigma * t
    return a_max * (1.0 - math.exp(-st) * (1.0 + st))


@njit(cache=True)
def profile_elevation(x, x0, dx, z, slope):
    """Road elevation and slope from a uniformly sampled profile, cubic Hermite [m, -].

    The profile is continuous with a continuous slope, so the tire damper force (which sees the
    road velocity ``V dz/dx``) has no jumps. Before the first sample and after the last one the
    end elevation is held.

    Parameters
    ----------
    x : float
        Position along the road [m].
    x0, dx : float
        First sample position and sample spacing [m].
    z, slope : ndarray
        Elevation [m] and slope dz/dx [-] at the samples.
    """
    n = z.shape[0]
    u = (x - x0) / dx
    if u <= 0.0:
        return z[0], 0.0
    if u >= n - 1:
        return z[n - 1], 0.0
    i = int(u)
    if i > n - 2:
        i = n - 2
    s = u - i
    s2 = s * s
    s3 = s2 * s
    h00 = 2.0 * s3 - 3.0 * s2 + 1.0
    h10 = s3 - 2.0 * s2 + s
    h01 = -2.0 * s3 + 3.0 * s2
    h11 = s3 - s2
    m0 = slope[i] * dx
    m1 = slope[i + 1] * dx
    value = h00 * z[i] + h10 * m0 + h01 * z[i + 1] + h11 * m1
    d = ((6.0 * s2 - 6.0 * s) * z[i] + (3.0 * s2 - 4.0 * s + 1.0) * m0
         + (-6.0 * s2 + 6.0 * s) * z[i + 1] + (3.0 * s2 - 2.0 * s) * m1) / dx
    return value, d


@njit(cache=True)
def series_value(t, t0, dt, values):
    """Linear interpolation of a uniformly sampled time series (end values held)."""
    n = values.shape[0]
    u = (t - t0) / dt
    if u <= 0.0:
        return values[0]
    if u >= n - 1:
        return values[n - 1]
    i = int(u)
    if i > n - 2:
        i = n - 2
    s = u - i
    return values[i] * (1.0 - s) + values[i + 1] * s


# --- user-facing input descriptions ------------------------------------------------------------

WHEELS = ("right", "left", "both",                      # the half-car's wheels
          "FL", "FR", "RL", "RR", "front", "rear", "all")  # the full vehicle's (FULLCAR.md 5)


@dataclass(frozen=True)
class RoundedPulse:
    """A bump (``amplitude > 0``) or pothole (``< 0``) of Eq. 19 under one or several wheels.

    Attributes
    ----------
    amplitude : float
        ``z_0max`` [m].
    length : float
        ``x_d`` [m], distance to the peak.
    wheel : str
        Half-car: ``right`` (default, as in the paper), ``left`` or ``both``. Full vehicle
        (FULLCAR.md 5): ``FL``, ``FR``, ``RL``, ``RR``, ``left``, ``right`` (one side), ``front``,
        ``rear`` (one axle) or ``all``.
    wheelbase_delay : bool
        Full vehicle: the feature lies on the road, so a front wheel's pulse reaches the rear wheel
        of its side ``L / V`` later (default). False: only the named wheels see it, all at
        ``t = 0`` (an input at one axle only, or both axles of a side at once).
    """

    amplitude: float
    length: float = 0.4
    wheel: str = "right"
    wheelbase_delay: bool = True

    def __post_init__(self):
        _finite("amplitude", self.amplitude)
        if self.amplitude == 0.0:
            raise ValueError("amplitude must be non-zero [m]")
        _positive("length (x_d)", self.length)
        if self.wheel not in WHEELS:
            raise ValueError(f"wheel must be one of {WHEELS}, got {self.wheel!r}")
        if not isinstance(self.wheelbase_delay, bool):
            raise ValueError(f"wheelbase_delay must be True or False, got {self.wheelbase_delay!r}")


@dataclass(frozen=True)
class RoadProfile:
    """Arbitrary road profiles under the left and right wheels, as samples over distance.

    The vehicle starts at ``x[0]`` and travels at the run's speed; samples are resampled to a
    uniform spacing (the smallest one given) and interpolated by cubic Hermite with the slopes
    given (e.g. analytic ones of a random road) or estimated by central differences.

    Attributes
    ----------
    x : array
        Positions [m], strictly increasing.
    z_left, z_right : array
        Elevations under the left and right wheels [m].
    slope_left, slope_right : array, optional
        dz/dx at the samples [-].
    """

    x: np.ndarray
    z_left: np.ndarray
    z_right: np.ndarray
    slope_left: np.ndarray | None = None
    slope_right: np.ndarray | None = None

    def __post_init__(self):
        x = np.asarray(self.x, dtype=float)
        if x.ndim != 1 or x.size < 2:
            raise ValueError("road profile x must be 1-D with at least 2 samples [m]")
        if not np.all(np.isfinite(x)) or np.any(np.diff(x) <= 0):
            raise ValueError("road profile x must be finite and strictly increasing [m]")
        for name in ("z_left", "z_right", "slope_left", "slope_right"):
            value = getattr(self, name)
            if value is None:
                continue
            arr = np.asarray(value, dtype=float)
            if arr.shape != x.shape:
                raise ValueError(f"road profile {name} must have the shape of x {x.shape}")
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"road profile {name} must be finite")

    def table(self):
        """The uniform table ``[x, z_L, z_R, dz_L/dx, dz_R/dx]`` (5 x n) for the compiled model."""
        x = np.asarray(self.x, dtype=float)
        dx = float(np.min(np.diff(x)))
        uniform = np.allclose(np.diff(x), dx, rtol=1e-9, atol=0.0)
        grid = x if uniform else np.arange(x[0], x[-1] + 0.5 * dx, dx)
        rows = [grid]
        slopes = []
        for z, slope in ((self.z_left, self.slope_left), (self.z_right, self.slope_right)):
            z = np.asarray(z, dtype=float)
            zi = z if uniform else np.interp(grid, x, z)
            rows.append(zi)
            if slope is not None:
                slopes.append(np.asarray(slope, dtype=float) if uniform
                              else np.interp(grid, x, np.asarray(slope, dtype=float)))
            else:
                slopes.append(np.gradient(zi, grid))
        return np.ascontiguousarray(np.vstack(rows + slopes))


@dataclass(frozen=True)
class WheelProfiles:
    """Road elevations under each of the four wheels over time: a four-post rig (full vehicle).

    Each wheel stands on its own post, so every wheel sees its own record at the same time (no
    wheelbase delay) and the vehicle does not move: the records are read in time, and the run's
    speed does not apply. Samples need not be uniform (resampled to a uniform step, the median
    one, and interpolated by cubic Hermite with slopes by central differences).

    Attributes
    ----------
    t : array
        Times [s], strictly increasing, starting at the run's ``t = 0``.
    z_FL, z_FR, z_RL, z_RR : array
        Post (road) elevations under the front-left, front-right, rear-left and rear-right
        wheels [m].
    """

    t: np.ndarray
    z_FL: np.ndarray
    z_FR: np.ndarray
    z_RL: np.ndarray
    z_RR: np.ndarray

    WHEEL_NAMES = ("FL", "FR", "RL", "RR")
    # a gap of held samples between the front and the rear record of a track (below)
    GAP_SAMPLES = 16

    def __post_init__(self):
        t = np.asarray(self.t, dtype=float)
        if t.ndim != 1 or t.size < 2:
            raise ValueError("wheel profiles t must be 1-D with at least 2 samples [s]")
        if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
            raise ValueError("wheel profiles t must be finite and strictly increasing [s]")
        for wheel in self.WHEEL_NAMES:
            arr = np.asarray(getattr(self, f"z_{wheel}"), dtype=float)
            if arr.shape != t.shape:
                raise ValueError(f"wheel profiles z_{wheel} must have the shape of t {t.shape}")
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"wheel profiles z_{wheel} must be finite")

    def uniform(self):
        """``(grid, {wheel: z})``: the records on a uniform time grid [s] (the median step)."""
        t = np.asarray(self.t, dtype=float)
        step = float(np.median(np.diff(t)))
        n = max(int(round((t[-1] - t[0]) / step)), 1) + 1
        grid = np.linspace(t[0], t[-1], n)
        return grid, {w: np.interp(grid, t, np.asarray(getattr(self, f"z_{w}"), dtype=float))
                      for w in self.WHEEL_NAMES}

    def rear_offset(self):
        """Where the rear record of each track starts in :meth:`table`, as a time [s]."""
        grid, _ = self.uniform()
        return (grid.size + self.GAP_SAMPLES) * (grid[1] - grid[0])

    def table(self):
        """The road table ``[x, z_L, z_R, dz_L/dx, dz_R/dx]`` (5 x n) of the compiled model.

        The model's road table has two tracks (left, right). Each track holds its front post's
        record, a gap of :data:`GAP_SAMPLES` samples holding the front record's last value, then
        its rear post's record; positions are times read at 1 m/s, and the rear wheels start
        :meth:`rear_offset` down the track (the full vehicle's ``set_road``). Slopes are taken
        within each record, so nothing of one post's record leaks into the other's.
        """
        grid, z = self.uniform()
        dt = grid[1] - grid[0]
        n = grid.size
        x = grid[0] + dt * np.arange(2 * n + self.GAP_SAMPLES)
        rows, slopes = [x], []
        for front, rear in (("FL", "RL"), ("FR", "RR")):
            gap = np.full(self.GAP_SAMPLES, z[front][-1])
            rows.append(np.concatenate([z[front], gap, z[rear]]))
            slopes.append(np.concatenate([np.gradient(z[front], grid),
                                          np.zeros(self.GAP_SAMPLES),
                                          np.gradient(z[rear], grid)]))
        return np.ascontiguousarray(np.vstack(rows + slopes))


@dataclass(frozen=True)
class RoundedStep:
    """Rounded step lateral acceleration of Eq. 20.

    Attributes
    ----------
    a_max : float
        ``A_max`` [m/s^2] (positive: toward the right wheel, a left-hand turn).
    sigma : float
        Rate parameter [1/s].
    """

    a_max: float = 6.0
    sigma: float = 10.0

    def __post_init__(self):
        _finite("a_max", self.a_max)
        _positive("sigma", self.sigma)


@dataclass(frozen=True)
class LateralProfile:
    """Arbitrary lateral acceleration ``a_y(t)`` as samples (linear interpolation, held after).

    Attributes
    ----------
    t : array
        Times [s], strictly increasing (resampled to a uniform step).
    a_y : array
        Lateral acceleration [m/s^2].
    """

    t: np.ndarray
    a_y: np.ndarray

    def __post_init__(self):
        t = np.asarray(self.t, dtype=float)
        a = np.asarray(self.a_y, dtype=float)
        if t.ndim != 1 or t.size < 2 or a.shape != t.shape:
            raise ValueError("lateral profile t and a_y must be 1-D of equal length >= 2")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(a))) or np.any(np.diff(t) <= 0):
            raise ValueError("lateral profile: t must be strictly increasing, all values finite")

    def table(self):
        """The uniform table ``[t, a_y]`` (2 x n) for the compiled model."""
        t = np.asarray(self.t, dtype=float)
        a = np.asarray(self.a_y, dtype=float)
        dt = float(np.min(np.diff(t)))
        grid = np.arange(t[0], t[-1] + 0.5 * dt, dt)
        return np.ascontiguousarray(np.vstack([grid, np.interp(grid, t, a)]))


@dataclass(frozen=True)
class LongitudinalStep:
    """Rounded step of longitudinal acceleration, Eq. 20's form (FULLCAR.md 5).

    Attributes
    ----------
    a_max : float
        ``A_x`` [m/s^2]: negative brakes (the default, -6), positive accelerates.
    sigma : float
        Rate parameter [1/s].
    """

    a_max: float = -6.0
    sigma: float = 10.0

    def __post_init__(self):
        _finite("a_x", self.a_max)
        _positive("sigma", self.sigma)


@dataclass(frozen=True)
class AccelerationProfile:
    """Lateral and longitudinal acceleration ``a_y(t)``, ``a_x(t)`` as samples (combined inputs,
    e.g. braking in a turn; linear interpolation, end values held; FULLCAR.md 5).

    Attributes
    ----------
    t : array
        Times [s], strictly increasing (resampled to a uniform step).
    a_y, a_x : array, optional
        Lateral [m/s^2] (positive toward the right wheel) and longitudinal [m/s^2] (negative
        braking) acceleration; at least one.
    """

    t: np.ndarray
    a_y: np.ndarray | None = None
    a_x: np.ndarray | None = None

    def __post_init__(self):
        t = np.asarray(self.t, dtype=float)
        if t.ndim != 1 or t.size < 2:
            raise ValueError("acceleration profile t must be 1-D with at least 2 samples [s]")
        if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
            raise ValueError("acceleration profile t must be finite and strictly increasing [s]")
        if self.a_y is None and self.a_x is None:
            raise ValueError("acceleration profile needs a_y, a_x or both")
        for name in ("a_y", "a_x"):
            value = getattr(self, name)
            if value is None:
                continue
            arr = np.asarray(value, dtype=float)
            if arr.shape != t.shape:
                raise ValueError(f"acceleration profile {name} must have the shape of t {t.shape}")
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"acceleration profile {name} must be finite")

    def table(self):
        """The uniform table ``[t, a_y, a_x]`` (3 x n; a missing one is zero)."""
        t = np.asarray(self.t, dtype=float)
        dt = float(np.min(np.diff(t)))
        grid = np.arange(t[0], t[-1] + 0.5 * dt, dt)
        rows = [grid]
        for value in (self.a_y, self.a_x):
            rows.append(np.zeros_like(grid) if value is None
                        else np.interp(grid, t, np.asarray(value, dtype=float)))
        return np.ascontiguousarray(np.vstack(rows))


def _finite(name, value):
    if not (isinstance(value, (int, float)) and math.isfinite(value)):
        raise ValueError(f"{name} must be a finite number, got {value!r}")


def _positive(name, value):
    _finite(name, value)
    if value <= 0:
        raise ValueError(f"{name} must be > 0, got {value!r}")
