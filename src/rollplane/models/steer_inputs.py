"""The handling model's inputs by name (HANDLING.md 3): options -> a :class:`HandlingInput`.

``rollplane.simulate(vehicle, input="step-steer", steer=<deg>, ...)`` and the CLI come here. The
steering inputs themselves are :mod:`rollplane.steering`'s (``steering_input(name, ...)``: each
has ``steer_table(duration)`` -> ``2 x n [t [s], delta_sw [rad]]``, ``speed_mode`` and
``speed``; the lane change's ``driving_line(length_front, length_rear)`` -> ``2 x n [X [m],
Y [m]]`` is followed by the model's driver); an input object may be passed as it is (``steering=``).
Steering-wheel angles are in degrees, positive to the RIGHT (SAE). This module only turns them
into the model's tables; the tilt table (a vehicle at rest, gravity turning in the roll plane
at ``tilt_rate``, default 0.5 deg/s) is the model's own input.
"""
from __future__ import annotations

import math

import numpy as np

from .. import steering as steering_mod
from .handling import HandlingInput

STEERING_INPUTS = tuple(steering_mod.INPUTS)
TILT_INPUT = "tilt-table"
INPUT_NAMES = STEERING_INPUTS + (TILT_INPUT,)
DEFAULT_TILT_RATE = 0.5           # [deg/s]
MAX_TILT = 60.0                   # [deg]


def _finite(name, value):
    if not (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return float(value)


def vehicle_width(vehicle):
    """The vehicle's overall width [m] (its file's top-level ``width``), the ISO 3888-2 course's
    (ValueError naming ``width`` when it has none)."""
    width = getattr(vehicle, "width", None)
    if width is None:
        raise ValueError("width: the vehicle has no overall width (the file's top-level width = "
                         "\"1.80 m\"), needed for the ISO 3888-2 course")
    return float(width)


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
        Steering-wheel angle [deg] (positive right), rate [deg/s], frequency [Hz], as
        :func:`rollplane.steering.steering_input` takes them.
    speed : float, optional
        Initial forward speed [m/s] (default the input's own; the tilt table stands still).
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
        if input is not None and input != getattr(steering, "kind", input):
            raise ValueError(f"input={input!r} contradicts steering= (a {steering.kind!r})")
        return _from_object(steering, speed, duration, vehicle)
    if input not in INPUT_NAMES:
        raise ValueError(f"input must be one of {', '.join(INPUT_NAMES)}, got {input!r}")
    if input == TILT_INPUT:
        unused = [name for name, value in given.items()
                  if value is not None and name != "tilt_rate"]
        if unused:
            raise ValueError(f"{', '.join(unused)} do(es) not apply to input='tilt-table'")
        if speed not in (None, 0, 0.0):
            raise ValueError(f"speed does not apply to input='tilt-table' (the vehicle stands "
                             f"on the table), got {speed!r}")
        rate = DEFAULT_TILT_RATE if tilt_rate is None else _finite("tilt_rate", tilt_rate)
        return HandlingInput(speed_mode="coast", tilt_rate=math.radians(rate),
                             tilt_max=math.radians(MAX_TILT)), 0.0
    if tilt_rate is not None:
        raise ValueError(f"tilt_rate does not apply to input={input!r}")
    if input == "steer-table":
        raise ValueError("input='steer-table' needs steering=rollplane.steering."
                         "read_steer_table(path) (the table's CSV)")
    if speed is not None and not (isinstance(speed, (int, float)) and math.isfinite(speed)
                                  and speed > 0):
        raise ValueError(f"speed: a steering input needs a forward speed > 0 m/s, got {speed!r}")
    width = vehicle_width(vehicle) if input == "lane-change" else None
    obj = steering_mod.steering_input(input, steer=steer, steer_rate=steer_rate, speed=speed,
                                      frequency=frequency, width=width)
    return _from_object(obj, None, duration, vehicle)


def _from_object(steering, speed, duration, vehicle):
    """A :mod:`rollplane.steering` input object's tables, speed mode and speed; a lane change's
    path is its driving line for the vehicle's axles (``LaneChange.driving_line``)."""
    own = getattr(steering, "speed", None)
    if speed is not None and own is not None and speed != own:
        raise ValueError(f"speed={speed!r} contradicts the steering input's own speed {own!r}")
    speed = own if speed is None else speed
    if not (isinstance(speed, (int, float)) and math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed: a steering input needs a forward speed > 0 m/s, got {speed!r}")
    mode = getattr(steering, "speed_mode", "hold")
    demand = None
    if mode == "speed-table":
        mode, demand = "hold", np.asarray(steering.speed_table(duration), float)
    elif mode == "a_x-table":
        mode, demand = "a_x", np.asarray(steering.a_x_table(duration), float)
    path = None
    if hasattr(steering, "driving_line"):
        path = np.asarray(steering.driving_line(vehicle.front.x, -vehicle.rear.x), float)
    initial_x = float(getattr(steering, "initial_x", 0.0))
    table = np.asarray(steering.steer_table(duration), float)
    return HandlingInput(steer=table, path=path, speed_mode=mode, demand=demand,
                         initial_x=initial_x), float(speed)
