"""Steering inputs of the handling model (HANDLING.md 3): the standard tests as tables.

Each input is a frozen dataclass, validated on construction (a one-line ``ValueError`` naming the
option), with

- ``steer_table(duration)``: a ``2 x n`` float64 array ``[t [s], delta_sw [rad]]`` covering
  ``0 <= t <= duration``, the steering-wheel angle (positive steering to the RIGHT, SAE: a positive
  step gives ``r > 0``, ``a_y > 0`` and negative roll), for the compiled model to interpolate
  linearly (ramps as their corners, sines sampled at :data:`SAMPLES_PER_CYCLE` points a cycle);
- ``speed_mode``: ``"hold"`` (the forward speed held at ``speed``, or at a :class:`SteerTable`'s
  speed column), ``"coast"`` (released at ``speed``: no driving force, the vehicle slows by its
  own drag) or ``"a_x"`` (a :class:`SteerTable`'s longitudinal-acceleration column); an input
  whose speed or ``a_x`` varies has ``demand_table(duration)`` -> ``[t, speed or a_x]`` (None:
  the speed held at ``speed``);
- ``speed``: the (initial) forward speed [m/s], > 0.

Angles are given in steering-wheel degrees (``steer`` arguments, as the standards give them) and
tabulated in radians (SI). The inputs hold no physics: the model reads their tables. Sources:
ISO 4138:2021 (steady-state circular driving), ISO 7401:2011 (lateral transient response),
FMVSS No. 126 (49 CFR 571.126) / UN GTR No. 8 (ESC: slowly increasing steer, sine with dwell),
NHTSA's fishhook of the NCAP rollover resistance rating (68 FR 59250, 2003; Forkenbrock, Garrott,
Heitz & O'Harra, DOT HS 809 513, 2002), ISO 3888-2:2011 (obstacle avoidance lane change).
docs/handling_inputs.md lists every input, its clause, timing and defaults.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

KMH = 1.0 / 3.6            # [m/s] per km/h
MPH = 0.44704              # [m/s] per mph
SAMPLES_PER_CYCLE = 200    # sine inputs: points per cycle (linear interpolation error ~3e-5 A)
SPEED_MODES = ("hold", "coast", "a_x")


# --- argument checks (one line naming the option) -----------------------------------------

def _finite(value, name):
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise ValueError(f"{name}: expected a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name}: must be finite, got {value!r}")
    return value


def _positive(value, name, what=""):
    value = _finite(value, name)
    if not value > 0:
        raise ValueError(f"{name}: must be > 0{what}, got {value!r}")
    return value


def _non_negative(value, name):
    value = _finite(value, name)
    if value < 0:
        raise ValueError(f"{name}: must be >= 0, got {value!r}")
    return value


def _nonzero(value, name):
    value = _finite(value, name)
    if value == 0:
        raise ValueError(f"{name}: must not be 0 (the sign gives the direction, positive right)")
    return value


def _speed(value, name="speed"):
    return _positive(value, name, " for a steering input (the tires' slip needs a rolling "
                                  "speed)")


def _duration(duration):
    return _positive(duration, "duration")


def _table(times, angles_deg, duration):
    """``[t, delta_sw_rad]`` from breakpoints [s], [deg], cut or held to ``[0, duration]``."""
    t = np.asarray(times, dtype=float)
    d = np.radians(np.asarray(angles_deg, dtype=float))
    keep = np.concatenate(([True], np.diff(t) > 0.0))   # a repeated time (start = 0) once
    t, d = t[keep], d[keep]
    inside = t < duration
    t_out = np.concatenate((t[inside], [duration]))
    d_out = np.concatenate((d[inside], [np.interp(duration, t, d)]))
    if t_out[0] > 0.0:
        t_out = np.concatenate(([0.0], t_out))
        d_out = np.concatenate(([d_out[0]], d_out))
    return np.ascontiguousarray(np.vstack((t_out, d_out)))


def _sampled(function, start, end, frequency, duration):
    """Breakpoints of ``function(tau)`` [deg] sampled on ``[start, end]`` (tau from ``start``),
    with ``SAMPLES_PER_CYCLE`` points per cycle of ``frequency`` (and every integer sample)."""
    end = min(end, duration)
    if end <= start:
        return np.array([0.0]), np.array([0.0])
    n = max(2, int(math.ceil((end - start) * frequency * SAMPLES_PER_CYCLE)) + 1)
    t = np.linspace(start, end, n)
    return t, function(t - start)


class _SteeringInput:
    """Shared behaviour: ``kind`` (the ``--input`` name) and copies with changes."""

    kind: ClassVar[str] = ""

    def demand_table(self, duration):
        """The speed or ``a_x`` history ``[t, value]`` of a varying demand; None: the speed
        held at ``speed`` (``"hold"``) or no driving force (``"coast"``)."""
        return None

    def replace(self, **changes):
        """A validated copy with fields replaced."""
        return dataclasses.replace(self, **changes)


# --- ramp and step (ISO 4138, ISO 7401) -----------------------------------------------------

@dataclass(frozen=True)
class RampSteer(_SteeringInput):
    """Slowly increasing steer at constant speed (ISO 4138:2021, constant-speed method with a
    continuously increasing steering-wheel angle; the defaults are the slowly increasing steer
    of FMVSS 126 S7.6 / GTR 8, which finds ``A``, the steering-wheel angle at 0.3 g).

    Parameters
    ----------
    steer_rate : float
        Steering-wheel rate [deg/s], signed (positive right); default 13.5.
    speed : float
        Held speed [m/s]; default 80 km/h.
    start : float
        Time of the beginning of steer [s] (straight before); default 0.5.
    final_steer : float or None
        Steering-wheel angle [deg] at which the ramp stops and holds; None: ramps to the end.
    """

    kind: ClassVar[str] = "ramp-steer"
    steer_rate: float = 13.5
    speed: float = 80.0 * KMH
    start: float = 0.5
    final_steer: float | None = None
    speed_mode: str = dataclasses.field(default="hold", init=False)

    def __post_init__(self):
        _nonzero(self.steer_rate, "steer_rate")
        _speed(self.speed)
        _non_negative(self.start, "start")
        if self.final_steer is not None:
            final = _nonzero(self.final_steer, "final_steer")
            if final * self.steer_rate < 0:
                raise ValueError("final_steer: must have the sign of steer_rate")

    def steer_table(self, duration):
        duration = _duration(duration)
        end = self.start + (duration if self.final_steer is None
                            else self.final_steer / self.steer_rate)
        end_angle = (end - self.start) * self.steer_rate
        return _table([0.0, self.start, end, max(end, duration) + 1.0],
                      [0.0, 0.0, end_angle, end_angle], duration)


@dataclass(frozen=True)
class StepSteer(_SteeringInput):
    """Step steer (ISO 7401:2011, step input): straight at constant speed, then the steering
    wheel turned at ``steer_rate`` to ``steer`` and held.

    ISO 7401 asks for a step as fast as possible (the 10 %-90 % rise within 0.15 s); 400 deg/s
    (HANDLING.md 3) gives 0.08 s for 40 deg.

    Parameters
    ----------
    steer : float
        Steering-wheel angle of the step [deg], signed (positive right); required.
    steer_rate : float
        Steering-wheel rate [deg/s] (> 0); default 400.
    speed : float
        Held speed [m/s]; default 80 km/h (ISO 7401's test speed).
    start : float
        Beginning of steer [s]; default 0.5.
    """

    kind: ClassVar[str] = "step-steer"
    steer: float
    steer_rate: float = 400.0
    speed: float = 80.0 * KMH
    start: float = 0.5
    speed_mode: str = dataclasses.field(default="hold", init=False)

    def __post_init__(self):
        _nonzero(self.steer, "steer")
        _positive(self.steer_rate, "steer_rate")
        _speed(self.speed)
        _non_negative(self.start, "start")

    @property
    def completion_time(self):
        """End of the ramp of the step [s] (``start + |steer| / steer_rate``)."""
        return self.start + abs(self.steer) / self.steer_rate

    def steer_table(self, duration):
        duration = _duration(duration)
        end = self.completion_time
        return _table([0.0, self.start, end, max(end, duration) + 1.0],
                      [0.0, 0.0, self.steer, self.steer], duration)


# --- sines (ISO 7401 sinusoidal input, frequency response) ------------------------------------

@dataclass(frozen=True)
class SineSteer(_SteeringInput):
    """Sinusoidal steer ``steer sin(2 pi f (t - start))`` (ISO 7401:2011, sinusoidal input):
    continuous, or ``cycles`` whole periods then straight.

    Parameters
    ----------
    steer : float
        Amplitude [deg], signed (positive: the first half-wave to the right); required.
    frequency : float
        [Hz] (> 0); required.
    cycles : float or None
        Number of periods (> 0); None: continuous to the end.
    speed : float
        Held speed [m/s]; default 80 km/h.
    start : float
        Beginning of steer [s]; default 0.5.
    """

    kind: ClassVar[str] = "sine-steer"
    steer: float
    frequency: float
    cycles: float | None = None
    speed: float = 80.0 * KMH
    start: float = 0.5
    speed_mode: str = dataclasses.field(default="hold", init=False)

    def __post_init__(self):
        _nonzero(self.steer, "steer")
        _positive(self.frequency, "frequency")
        if self.cycles is not None:
            _positive(self.cycles, "cycles")
        _speed(self.speed)
        _non_negative(self.start, "start")

    def steer_table(self, duration):
        duration = _duration(duration)
        end = math.inf if self.cycles is None else self.start + self.cycles / self.frequency
        t, d = _sampled(lambda tau: self.steer * np.sin(2 * np.pi * self.frequency * tau),
                        self.start, end, self.frequency, duration)
        times = np.concatenate(([0.0], t, [max(t[-1], duration) + 1.0]))
        angles = np.concatenate(([0.0], d, [d[-1]]))
        return _table(times, angles, duration)


@dataclass(frozen=True)
class SweepSteer(_SteeringInput):
    """Swept sine (chirp) for the frequency response (ISO 7401:2011 frequency response; HANDLING.md
    3: 0.1-3 Hz): ``steer sin(phase(tau))`` with the instantaneous frequency rising from
    ``f_start`` to ``f_end`` over ``sweep_time``, linearly (``spacing = "linear"``) or
    geometrically (``"logarithmic"``: equal time per octave), then straight.

    Parameters
    ----------
    steer : float
        Amplitude [deg], signed; required.
    f_start, f_end : float
        [Hz], ``0 < f_start < f_end``; default 0.1, 3.0.
    sweep_time : float
        [s] (> 0); default 30.
    spacing : {"linear", "logarithmic"}
    speed : float
        Held speed [m/s]; default 80 km/h.
    start : float
        [s]; default 0.5.
    """

    kind: ClassVar[str] = "sweep-steer"
    steer: float
    f_start: float = 0.1
    f_end: float = 3.0
    sweep_time: float = 30.0
    spacing: str = "linear"
    speed: float = 80.0 * KMH
    start: float = 0.5
    speed_mode: str = dataclasses.field(default="hold", init=False)

    def __post_init__(self):
        _nonzero(self.steer, "steer")
        _positive(self.f_start, "f_start")
        _positive(self.f_end, "f_end")
        if not self.f_end > self.f_start:
            raise ValueError(f"f_end: must be above f_start = {self.f_start:g} Hz, "
                             f"got {self.f_end!r}")
        _positive(self.sweep_time, "sweep_time")
        if self.spacing not in ("linear", "logarithmic"):
            raise ValueError(f"spacing: expected \"linear\" or \"logarithmic\", "
                             f"got {self.spacing!r}")
        _speed(self.speed)
        _non_negative(self.start, "start")

    def frequency_at(self, tau):
        """Instantaneous frequency [Hz] ``tau`` seconds after the start of the sweep (``f_end``
        past ``sweep_time``)."""
        x = np.clip(np.asarray(tau, dtype=float) / self.sweep_time, 0.0, 1.0)
        if self.spacing == "linear":
            return self.f_start + (self.f_end - self.f_start) * x
        return self.f_start * (self.f_end / self.f_start) ** x

    def phase(self, tau):
        """``2 pi`` times the integral of :meth:`frequency_at` from 0 to ``tau`` [rad]."""
        tau = np.asarray(tau, dtype=float)
        f0, f1, big_t = self.f_start, self.f_end, self.sweep_time
        within = np.minimum(tau, big_t)
        if self.spacing == "linear":
            cycles = f0 * within + 0.5 * (f1 - f0) * within ** 2 / big_t
        else:
            k = math.log(f1 / f0) / big_t
            cycles = f0 * np.expm1(k * within) / k
        return 2.0 * np.pi * (cycles + f1 * np.maximum(tau - big_t, 0.0))

    @property
    def end_time(self):
        """End of the sweep [s]: the first zero of the sine at or after ``start + sweep_time``
        (the last half-wave finished at ``f_end``, so the table ends straight without a jump)."""
        phase_end = float(self.phase(self.sweep_time))
        extra = (math.ceil(phase_end / math.pi - 1e-9) * math.pi - phase_end) / (
            2.0 * math.pi * self.f_end)
        return self.start + self.sweep_time + max(extra, 0.0)

    def steer_table(self, duration):
        duration = _duration(duration)
        # sampled for the highest frequency: SAMPLES_PER_CYCLE points of an f_end cycle
        end = self.end_time
        t, d = _sampled(lambda tau: self.steer * np.sin(self.phase(tau)), self.start, end,
                        self.f_end, duration)
        if t[-1] >= end:
            d[-1] = 0.0   # sin(k pi) to rounding
        times = np.concatenate(([0.0], t, [max(t[-1], duration) + 1.0]))
        angles = np.concatenate(([0.0], d, [d[-1]]))
        return _table(times, angles, duration)


# --- FMVSS 126 / GTR 8 sine with dwell -------------------------------------------------------

SWD_FREQUENCY = 0.7          # [Hz], FMVSS 126 S7.9
SWD_DWELL = 0.5              # [s], the 500 ms delay at the second peak
SWD_SPEED = 80.0 * KMH       # [m/s], coasting entry speed
SWD_YAW_RATIO_TIMES = (1.000, 1.750)   # [s] after completion of steer, S5.2.1, S5.2.2
SWD_YAW_RATIO_LIMITS = (0.35, 0.20)    # [-]
SWD_DISPLACEMENT_TIME = 1.07           # [s] after beginning of steer, S5.2.3
SWD_DISPLACEMENT_MIN = 1.83            # [m], GVWR <= 3500 kg (1.52 m above)


@dataclass(frozen=True)
class SineWithDwell(_SteeringInput):
    """The sine with dwell of FMVSS No. 126 S7.9 (49 CFR 571.126; the same test in UN GTR No. 8).

    A 0.7 Hz sine of amplitude ``steer``: its first half-wave, then the second half-wave up to its
    peak (three quarters of the period, 1.0714 s), held there for 500 ms (the dwell), then the
    last quarter back to zero. Beginning of steer (BOS) at ``start``; completion of steer (COS)
    at ``start + 1/f + 0.5 = start + 1.9286 s``. The vehicle coasts (throttle released) from
    80 km/h. The yaw-rate ratios are taken 1.000 s and 1.750 s after COS (limits 35 % and 20 %
    of the first yaw-rate peak, S5.2.1-S5.2.2), the lateral displacement 1.07 s after BOS
    (>= 1.83 m for a GVWR up to 3500 kg, S5.2.3). FMVSS 126 runs a series of amplitudes, from
    1.5 A up in steps of 0.5 A (:meth:`amplitude_series`), counterclockwise (left, negative
    here) first and clockwise after.

    Parameters
    ----------
    steer : float
        Amplitude [deg], signed: positive, the first half-wave to the right (clockwise);
        required (a multiple of ``A``, the angle at 0.3 g of the ramp steer).
    speed : float
        Coasting entry speed [m/s]; default 80 km/h.
    start : float
        Beginning of steer [s]; default 0.5.
    frequency, dwell : float
        The standard's 0.7 Hz and 0.5 s (change them only to study the manoeuvre).
    """

    kind: ClassVar[str] = "sine-dwell"
    steer: float
    speed: float = SWD_SPEED
    start: float = 0.5
    frequency: float = SWD_FREQUENCY
    dwell: float = SWD_DWELL
    speed_mode: str = dataclasses.field(default="coast", init=False)

    def __post_init__(self):
        _nonzero(self.steer, "steer")
        _speed(self.speed)
        _non_negative(self.start, "start")
        _positive(self.frequency, "frequency")
        _non_negative(self.dwell, "dwell")

    @property
    def beginning_of_steer(self):
        """BOS [s]."""
        return self.start

    @property
    def dwell_start(self):
        """Start of the dwell at the second peak [s] (``BOS + 3 / (4 f)``)."""
        return self.start + 0.75 / self.frequency

    @property
    def completion_of_steer(self):
        """COS [s]: the steering wheel back at zero (``BOS + 1 / f + dwell``)."""
        return self.start + 1.0 / self.frequency + self.dwell

    @property
    def yaw_ratio_times(self):
        """The times of the yaw-rate ratios [s]: COS + 1.000 s and COS + 1.750 s."""
        return tuple(self.completion_of_steer + dt for dt in SWD_YAW_RATIO_TIMES)

    @property
    def displacement_time(self):
        """The time of the lateral-displacement check [s]: BOS + 1.07 s."""
        return self.start + SWD_DISPLACEMENT_TIME

    @staticmethod
    def amplitude_series(A):
        """FMVSS 126 S7.9's amplitudes [deg] for ``A`` [deg] (> 0): 1.5 A, 2 A, ... in 0.5 A
        steps up to the final run's amplitude, the greater of 6.5 A and 270 deg, or 300 deg if
        6.5 A exceeds 300 deg."""
        A = _positive(A, "A")
        final = 300.0 if 6.5 * A > 300.0 else max(6.5 * A, 270.0)
        series = []
        k = 3   # half-A steps: 1.5 A = 3 / 2 A
        while k * A / 2.0 < final - 1e-9:
            series.append(k * A / 2.0)
            k += 1
        series.append(final)
        return series

    def steer_table(self, duration):
        duration = _duration(duration)
        f, a = self.frequency, self.steer

        def before(tau):
            return a * np.sin(2 * np.pi * f * tau)

        t1, d1 = _sampled(before, self.start, self.dwell_start, f, math.inf)
        t2, d2 = _sampled(lambda tau: a * np.sin(2 * np.pi * f * (tau + 0.75 / f)),
                          self.dwell_start + self.dwell, self.completion_of_steer, f, math.inf)
        d1[-1], d2[0], d2[-1] = -a, -a, 0.0   # the peaks and the end exact
        times = np.concatenate(([0.0], t1, t2, [max(t2[-1], duration) + 1.0]))
        angles = np.concatenate(([0.0], d1, d2, [0.0]))
        return _table(times, angles, duration)


# --- NHTSA fishhook (roll-rate feedback) ----------------------------------------------------

FISHHOOK_RATE = 720.0              # [deg/s], steering and countersteering rate
FISHHOOK_MULTIPLE = 6.5            # amplitude = 6.5 A
FISHHOOK_ROLL_RATE = math.radians(1.5)   # [rad/s], end of the dwell after the first peak
FISHHOOK_HOLD = 3.0                # [s] at the countersteer
FISHHOOK_SPEEDS = tuple(v * MPH for v in (35.0, 40.0, 45.0, 50.0))   # coasting entry speeds


@dataclass(frozen=True)
class Fishhook(_SteeringInput):
    """NHTSA's fishhook with roll-rate feedback (NCAP rollover resistance, 68 FR 59250, 2003;
    DOT HS 809 513, 2002): at ``start`` steer at 720 deg/s to ``6.5 A`` and hold until the
    roll rate has fallen to 1.5 deg/s after its first peak (the dwell), countersteer at
    720 deg/s to ``-6.5 A`` and hold 3 s, then back to zero at 720 deg/s. Coasting entry speeds
    35-50 mph in 5 mph steps (:data:`FISHHOOK_SPEEDS`).

    The dwell depends on the vehicle, so it is found by a two-pass run (HANDLING.md 3): a run of
    ``Fishhook(A, ...)`` with ``dwell = None`` holds the first steer to the end; since the first
    part of a run does not depend on what follows, :meth:`dwell_from_roll_rate` on its roll rate
    gives the dwell, and ``fishhook.replace(dwell=...)`` (or :meth:`with_dwell_from`) is the
    second pass.

    Parameters
    ----------
    A : float
        Steering-wheel angle at 0.3 g of the ramp steer [deg], signed: positive, the first steer
        to the right; required.
    speed : float
        Coasting entry speed [m/s]; default 50 mph.
    dwell : float or None
        [s] from the end of the first steer to the countersteer; None: first pass.
    start : float
        Beginning of steer [s]; default 0.5.
    steer_rate, multiple, hold : float
        720 deg/s, 6.5 and 3 s (the NHTSA values).
    """

    kind: ClassVar[str] = "fishhook"
    A: float
    speed: float = 50.0 * MPH
    dwell: float | None = None
    start: float = 0.5
    steer_rate: float = FISHHOOK_RATE
    multiple: float = FISHHOOK_MULTIPLE
    hold: float = FISHHOOK_HOLD
    speed_mode: str = dataclasses.field(default="coast", init=False)

    def __post_init__(self):
        _nonzero(self.A, "A")
        _speed(self.speed)
        if self.dwell is not None:
            _non_negative(self.dwell, "dwell")
        _non_negative(self.start, "start")
        _positive(self.steer_rate, "steer_rate")
        _positive(self.multiple, "multiple")
        _non_negative(self.hold, "hold")

    @property
    def amplitude(self):
        """``6.5 A`` [deg], signed."""
        return self.multiple * self.A

    @property
    def first_steer_end(self):
        """End of the first steer [s]."""
        return self.start + abs(self.amplitude) / self.steer_rate

    def steer_table(self, duration):
        duration = _duration(duration)
        amp = self.amplitude
        times, angles = [0.0, self.start, self.first_steer_end], [0.0, 0.0, amp]
        if self.dwell is not None:
            counter = self.first_steer_end + self.dwell
            reached = counter + 2.0 * abs(amp) / self.steer_rate
            released = reached + self.hold
            times += [counter, reached, released, released + abs(amp) / self.steer_rate]
            angles += [amp, -amp, -amp, 0.0]
        times.append(max(times[-1], duration) + 1.0)
        angles.append(angles[-1])
        return _table(times, angles, duration)

    def dwell_from_roll_rate(self, t, roll_rate):
        """The dwell [s] from a first-pass run's roll rate (NHTSA's roll-rate feedback).

        The roll of the turn's direction (a right steer rolls the body left side down: negative
        roll rate, MODEL.md's sign) is followed from the beginning of steer to its first peak;
        the dwell ends when it has fallen to 1.5 deg/s after that peak, and is counted from the
        end of the first steer (0 if that comes first).

        Parameters
        ----------
        t : array
            Time [s], increasing.
        roll_rate : array
            Roll rate ``phi_s_dot`` [rad/s] (SI; ``radians(result["roll_rate_deg_s"])``).

        Raises
        ------
        ValueError
            If the roll rate has no peak above 1.5 deg/s, or does not fall back to it in the run.
        """
        t = np.asarray(t, dtype=float)
        rate = -math.copysign(1.0, self.A) * np.asarray(roll_rate, dtype=float)
        if t.shape != rate.shape or t.ndim != 1 or t.size < 3:
            raise ValueError("roll_rate: expected a 1-D array as long as t")
        after = t >= self.start
        idx = np.flatnonzero(after)
        r = rate[idx]
        rising = np.flatnonzero((r[1:-1] >= r[:-2]) & (r[1:-1] > r[2:])
                                & (r[1:-1] > FISHHOOK_ROLL_RATE)) + 1
        if rising.size == 0:
            raise ValueError("roll_rate: no peak above 1.5 deg/s in the turn's direction after "
                             "the beginning of steer (run longer, or a larger A)")
        peak = rising[0]
        fallen = np.flatnonzero(r[peak:] <= FISHHOOK_ROLL_RATE)
        if fallen.size == 0:
            raise ValueError("roll_rate: does not fall to 1.5 deg/s after its first peak within "
                             "the run (run the first pass longer)")
        k = peak + fallen[0]
        i, j = idx[k - 1], idx[k]
        # the crossing, linearly between the two samples
        t_cross = t[i] + (FISHHOOK_ROLL_RATE - rate[i]) * (t[j] - t[i]) / (rate[j] - rate[i]) \
            if rate[j] != rate[i] else t[j]
        return max(0.0, float(t_cross - self.first_steer_end))

    def with_dwell_from(self, t, roll_rate):
        """The second-pass fishhook: a copy with :meth:`dwell_from_roll_rate`'s dwell."""
        return self.replace(dwell=self.dwell_from_roll_rate(t, roll_rate))


# --- the --input names ---------------------------------------------------------------------

from .lane_change import LaneChange  # noqa: E402  (they build on the helpers above)
from .steer_table import SteerTable, read_steer_table  # noqa: E402

INPUTS = {cls.kind: cls for cls in (RampSteer, StepSteer, SineSteer, SweepSteer, SineWithDwell,
                                    Fishhook, LaneChange, SteerTable)}


def steering_input(name, *, steer=None, steer_rate=None, speed=None, frequency=None,
                   table=None, width=None):
    """A steering input from ``rollplane.simulate``'s options (``input=name``).

    Parameters
    ----------
    name : str
        One of :data:`INPUTS`: ``"ramp-steer"``, ``"step-steer"``, ``"sine-steer"``,
        ``"sweep-steer"``, ``"sine-dwell"``, ``"fishhook"``, ``"lane-change"``,
        ``"steer-table"``.
    steer : float, optional
        [deg], signed (positive right): the step, the sine's or sweep's amplitude, the sine with
        dwell's amplitude, the fishhook's ``A`` (it steers to 6.5 ``steer``), the ramp's final
        angle. Required by step, sine, sweep, sine with dwell and fishhook.
    steer_rate : float, optional
        [deg/s]: the ramp's (default 13.5) or the step's (default 400).
    speed : float, optional
        [m/s] (> 0); default the input's own (80 km/h; fishhook 50 mph).
    frequency : float, optional
        [Hz]: the sine's (required for ``sine-steer``).
    table : str or Path, optional
        The CSV of ``steer-table``.
    width : float, optional
        Vehicle width [m] for ``lane-change``.

    Raises
    ------
    ValueError
        One line naming the option (``input``, ``steer``, ``frequency``, ``speed``, ...).
    """
    if name not in INPUTS:
        raise ValueError(f"input: unknown steering input {name!r} (one of: {', '.join(INPUTS)})")
    given = {key: value for key, value in (("steer", steer), ("steer_rate", steer_rate),
                                           ("speed", speed), ("frequency", frequency),
                                           ("table", table), ("width", width))
             if value is not None}
    allowed = {"ramp-steer": ("steer", "steer_rate", "speed"),
               "step-steer": ("steer", "steer_rate", "speed"),
               "sine-steer": ("steer", "frequency", "speed"),
               "sweep-steer": ("steer", "speed"),
               "sine-dwell": ("steer", "speed"),
               "fishhook": ("steer", "speed"),
               "lane-change": ("width", "speed"),
               "steer-table": ("table", "speed")}[name]
    for key in given:
        if key not in allowed:
            raise ValueError(f"{key}: not an option of input {name!r} (its options: "
                             f"{', '.join(allowed)})")
    required = {"step-steer": ("steer",), "sine-steer": ("steer", "frequency"),
                "sweep-steer": ("steer",), "sine-dwell": ("steer",), "fishhook": ("steer",),
                "lane-change": ("width",), "steer-table": ("table",)}.get(name, ())
    for key in required:
        if key not in given:
            raise ValueError(f"{key}: required by input {name!r}")
    extra = {"speed": given["speed"]} if "speed" in given else {}
    if name == "ramp-steer":
        if "steer_rate" in given:
            extra["steer_rate"] = given["steer_rate"]
        if "steer" in given:
            extra["final_steer"] = given["steer"]
            rate = extra.get("steer_rate", RampSteer.steer_rate)
            extra["steer_rate"] = math.copysign(abs(rate), given["steer"])
        return RampSteer(**extra)
    if name == "step-steer":
        return StepSteer(steer=given["steer"], **extra,
                         **({"steer_rate": given["steer_rate"]} if "steer_rate" in given else {}))
    if name == "sine-steer":
        return SineSteer(steer=given["steer"], frequency=given["frequency"], **extra)
    if name == "sweep-steer":
        return SweepSteer(steer=given["steer"], **extra)
    if name == "sine-dwell":
        return SineWithDwell(steer=given["steer"], **extra)
    if name == "fishhook":
        return Fishhook(A=given["steer"], **extra)
    if name == "lane-change":
        return LaneChange(width=given["width"], **extra)
    return read_steer_table(given["table"], speed=given.get("speed"))


__all__ = ["INPUTS", "KMH", "MPH", "SAMPLES_PER_CYCLE", "SPEED_MODES", "Fishhook", "LaneChange",
           "RampSteer", "SineSteer", "SineWithDwell", "SteerTable", "StepSteer", "SweepSteer",
           "read_steer_table", "steering_input"]
