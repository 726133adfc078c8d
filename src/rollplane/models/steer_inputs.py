"""The handling model's inputs by name (HANDLING.md 3): options -> a :class:`HandlingInput`.

``rollplane.simulate(vehicle, input="step-steer", steer=<deg>, ...)`` and the CLI come here;
a steering-input object (``steering=``, :mod:`rollplane.steering`: anything with
``steer_table(duration)`` -> ``2 x n [t [s], delta_sw [rad]]``, ``speed_mode`` and ``speed``,
and for a path-following driver ``path_table()`` -> ``2 x n [X [m], Y_path [m]]``) is used as it
is. Steering-wheel angles are given in degrees, positive to the RIGHT (SAE).

Defaults (HANDLING.md 3): ramp steer 13.5 deg/s at 80 km/h (ISO 4138), step steer at 400 deg/s
(ISO 7401), sine with dwell at 0.7 Hz with a 500 ms dwell at the second peak, coasting from
80 km/h (FMVSS 126 S7.9), tilt table at 0.5 deg/s. A steering input starts 0.5 s into the run
(``STEER_START``): the car rolls straight first, as the test procedures prescribe.
"""
from __future__ import annotations

import math

import numpy as np

from .handling import HandlingInput

STEERING_INPUTS = ("ramp-steer", "step-steer", "sine-steer", "sweep-steer", "sine-dwell",
                   "fishhook", "lane-change", "steer-table")
TILT_INPUT = "tilt-table"
INPUT_NAMES = STEERING_INPUTS + (TILT_INPUT,)
STEER_START = 0.5                 # [s]
KMH = 1.0 / 3.6
DEFAULT_SPEED = {"ramp-steer": 80 * KMH, "step-steer": 80 * KMH, "sine-steer": 80 * KMH,
                 "sweep-steer": 80 * KMH, "sine-dwell": 80 * KMH, "fishhook": 50 * 1.609344 * KMH,
                 "lane-change": 80 * KMH, "steer-table": 80 * KMH}
DEFAULT_STEER_RATE = {"ramp-steer": 13.5, "step-steer": 400.0, "fishhook": 720.0}   # [deg/s]
DEFAULT_FREQUENCY = {"sine-steer": 0.5, "sine-dwell": 0.7}                         # [Hz]
SWEEP_BAND = (0.1, 3.0)           # [Hz], HANDLING.md 3
DWELL = 0.5                       # [s], FMVSS 126 S7.9
DEFAULT_TILT_RATE = 0.5           # [deg/s]
MAX_TILT = 60.0                   # [deg]
# which options each input reads (the others are refused, as resolve_inputs does)
_OPTIONS = {"ramp-steer": ("steer", "steer_rate"), "step-steer": ("steer", "steer_rate"),
            "sine-steer": ("steer", "frequency"), "sweep-steer": ("steer",),
            "sine-dwell": ("steer", "frequency"), "fishhook": ("steer", "steer_rate"),
            "lane-change": (), "steer-table": (), "tilt-table": ("tilt_rate",)}


def _finite(name, value, positive=True):
    if not (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(value) and (value > 0 if positive else True)):
        raise ValueError(f"{name} must be a finite number{' > 0' if positive else ''}, "
                         f"got {value!r}")
    return float(value)


def _table(times, degrees):
    return np.array([np.asarray(times, dtype=float), np.radians(np.asarray(degrees, float))])


def ramp(steer_rate, steer=None, duration=10.0):
    """ISO 4138 ramp: 0 until ``STEER_START``, then ``steer_rate`` [deg/s] (up to ``steer``
    [deg] if given, held); ``2 x n [t, delta_sw [rad]]``."""
    end = STEER_START + (abs(steer) / steer_rate if steer is not None else duration)
    top = math.copysign(steer_rate * (end - STEER_START), steer if steer is not None else 1.0)
    return _table([0.0, STEER_START, end, max(end, duration) + 1.0], [0.0, 0.0, top, top])


def step(steer, steer_rate):
    """ISO 7401 step: a ramp at ``steer_rate`` [deg/s] to ``steer`` [deg], held."""
    end = STEER_START + abs(steer) / steer_rate
    return _table([0.0, STEER_START, end, end + 1e4], [0.0, 0.0, steer, steer])


def sine(steer, frequency, duration, step=1e-3):
    """A sine of amplitude ``steer`` [deg] at ``frequency`` [Hz] from ``STEER_START``."""
    t = np.arange(0.0, duration + step, step)
    phase = 2 * math.pi * frequency * np.clip(t - STEER_START, 0.0, None)
    return _table(t, steer * np.sin(phase))


def sweep(steer, duration, band=SWEEP_BAND, step=1e-3):
    """A linear chirp of amplitude ``steer`` [deg] from ``band[0]`` to ``band[1]`` [Hz] between
    ``STEER_START`` and the end of the run."""
    t = np.arange(0.0, duration + step, step)
    tau = np.clip(t - STEER_START, 0.0, None)
    length = max(duration - STEER_START, 1e-9)
    f0, f1 = band
    phase = 2 * math.pi * (f0 * tau + 0.5 * (f1 - f0) / length * tau ** 2)
    return _table(t, steer * np.sin(phase))


def sine_with_dwell(steer, frequency=0.7, dwell=DWELL, step=1e-3):
    """FMVSS 126 S7.9: a sine of ``frequency`` [Hz] and amplitude ``steer`` [deg] whose second
    peak is held for ``dwell`` [s] before the last quarter cycle back to zero."""
    period = 1.0 / frequency
    t_peak = 0.75 * period
    t_end = period + dwell
    t = np.arange(0.0, STEER_START + t_end + 1.0, step)
    tau = t - STEER_START
    angle = np.where(tau < t_peak, np.sin(2 * math.pi * frequency * np.clip(tau, 0, None)),
                     np.where(tau < t_peak + dwell, -1.0,
                              np.where(tau < t_end,
                                       np.sin(2 * math.pi * frequency * (tau - dwell)), 0.0)))
    angle[tau < 0] = 0.0
    return _table(t, steer * angle)


def resolve(vehicle, input, *, steering=None, steer=None, steer_rate=None, frequency=None,
            speed=None, duration=None, tilt_rate=None):
    """The :class:`HandlingInput` and initial speed [m/s] of a handling run.

    Parameters
    ----------
    vehicle : FullVehicle
    input : str or None
        One of :data:`INPUT_NAMES` (None with ``steering=``).
    steering : steering-input object, optional
        A :mod:`rollplane.steering` input (its own table, speed mode and speed).
    steer, steer_rate, frequency : float, optional
        Steering-wheel angle [deg] (positive right), rate [deg/s], frequency [Hz].
    speed : float, optional
        Initial forward speed [m/s] (default per input; the tilt table stands still).
    duration : float
        The run's length [s].
    tilt_rate : float, optional
        Tilt-table rate [deg/s] (default 0.5).

    Returns
    -------
    (HandlingInput, float)
    """
    given = {"steer": steer, "steer_rate": steer_rate, "frequency": frequency,
             "tilt_rate": tilt_rate}
    if steering is not None:
        used = [name for name, value in given.items() if value is not None]
        if used:
            raise ValueError(f"{', '.join(used)} do(es) not apply with steering= (the input "
                             "object carries its own)")
        return _from_object(steering, speed, duration)
    if input not in INPUT_NAMES:
        raise ValueError(f"input must be one of {', '.join(INPUT_NAMES)}, got {input!r}")
    unused = [name for name, value in given.items()
              if value is not None and name not in _OPTIONS[input]]
    if unused:
        raise ValueError(f"{', '.join(unused)} do(es) not apply to input={input!r}")
    if input == TILT_INPUT:
        if speed not in (None, 0, 0.0):
            raise ValueError(f"speed does not apply to input='tilt-table' (the vehicle stands "
                             f"on the table), got {speed!r}")
        rate = DEFAULT_TILT_RATE if tilt_rate is None else _finite("tilt_rate", tilt_rate)
        return HandlingInput(speed_mode="coast", tilt_rate=math.radians(rate),
                             tilt_max=math.radians(MAX_TILT)), 0.0
    if input in ("fishhook", "lane-change", "steer-table"):
        raise ValueError(f"input={input!r} needs steering= a rollplane.steering input object "
                         f"(its course or table)")
    speed = DEFAULT_SPEED[input] if speed is None else speed
    if not (isinstance(speed, (int, float)) and math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed: a steering input needs a forward speed > 0 m/s, got {speed!r}")
    if input != "ramp-steer" and steer is None:
        raise ValueError(f"input={input!r} needs steer= (steering-wheel angle [deg], positive "
                         "right)")
    if steer is not None:
        steer = _finite("steer", steer, positive=False)
    mode = "hold"
    if input in ("ramp-steer", "step-steer"):
        rate = DEFAULT_STEER_RATE[input] if steer_rate is None else _finite("steer_rate",
                                                                           steer_rate)
        table = ramp(rate, steer, duration) if input == "ramp-steer" else step(steer, rate)
    elif input == "sine-steer":
        f = DEFAULT_FREQUENCY[input] if frequency is None else _finite("frequency", frequency)
        table = sine(steer, f, duration)
    elif input == "sweep-steer":
        table = sweep(steer, duration)
    else:   # sine-dwell: coasting (FMVSS 126 S7.9)
        f = DEFAULT_FREQUENCY[input] if frequency is None else _finite("frequency", frequency)
        table = sine_with_dwell(steer, f)
        mode = "coast"
    return HandlingInput(steer=table, speed_mode=mode), float(speed)


def _from_object(steering, speed, duration):
    """A :mod:`rollplane.steering` input object's table, speed mode and speed."""
    own = getattr(steering, "speed", None)
    if speed is not None and own is not None and speed != own:
        raise ValueError(f"speed={speed!r} contradicts the steering input's own speed {own!r}")
    speed = own if speed is None else speed
    if not (isinstance(speed, (int, float)) and math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed: a steering input needs a forward speed > 0 m/s, got {speed!r}")
    mode = getattr(steering, "speed_mode", "hold")
    path = steering.path_table() if hasattr(steering, "path_table") else None
    table = None if path is not None else np.asarray(steering.steer_table(duration), float)
    demand = getattr(steering, "demand_table", None)
    demand = demand(duration) if callable(demand) else None
    if demand is not None and mode == "hold" and np.asarray(demand).shape[0] == 2:
        mode = "hold"
    return HandlingInput(steer=table, path=path, speed_mode=mode, demand=demand), float(speed)
