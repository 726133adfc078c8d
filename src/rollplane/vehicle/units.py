"""Units and field readers of vehicle files: SI numbers or ``"number unit"`` strings.

Every reader takes ``where``, the dotted name of the field, and raises :class:`VehicleError`
naming it (docs/vehicle_file.md, "Values and units").
"""
from __future__ import annotations

import math
import re


class VehicleError(ValueError):
    """A vehicle definition is invalid; the message names the field."""


# --- units ---------------------------------------------------------------------------------
# dimension -> {normalised unit text: factor to SI}
_UNITS = {
    "mass": {"kg": 1.0, "g": 1e-3, "t": 1e3, "lb": 0.45359237},
    "inertia": {"kgm^2": 1.0, "kgm2": 1.0, "gmm^2": 1e-9, "lbft^2": 0.0421401101},
    "length": {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "in": 0.0254},
    "stiffness": {"n/m": 1.0, "kn/m": 1e3, "n/mm": 1e3, "lbf/in": 175.126835},
    "damping": {"ns/m": 1.0, "kns/m": 1e3, "ns/mm": 1e3, "lbfs/in": 175.126835},
    "torsional_stiffness": {"nm/rad": 1.0, "knm/rad": 1e3, "nm/deg": 180.0 / math.pi},
    "acceleration": {"m/s^2": 1.0, "m/s2": 1.0},
    "velocity": {"m/s": 1.0, "mm/s": 1e-3},
    "force": {"n": 1.0, "kn": 1e3},
    "dimensionless": {"": 1.0, "-": 1.0},
    # handling data (HANDLING.md 2-3)
    "cornering_stiffness": {"n/rad": 1.0, "kn/rad": 1e3, "n/deg": 180.0 / math.pi,
                            "kn/deg": 180e3 / math.pi},
    "steer_per_length": {"rad/m": 1.0, "deg/m": math.pi / 180.0, "deg/mm": math.pi / 180.0 * 1e3},
    "angle_ratio": {"": 1.0, "-": 1.0, "rad/rad": 1.0, "deg/deg": 1.0},
    "area": {"m^2": 1.0, "m2": 1.0},
    "density": {"kg/m^3": 1.0, "kg/m3": 1.0},
}
_UNIT_LABEL = {"mass": "kg", "inertia": "kg m^2", "length": "m", "stiffness": "N/m",
               "damping": "N s/m", "torsional_stiffness": "N m/rad", "acceleration": "m/s^2",
               "velocity": "m/s", "force": "N", "dimensionless": "-",
               "cornering_stiffness": "N/rad", "steer_per_length": "rad/m",
               "angle_ratio": "rad/rad", "area": "m^2", "density": "kg/m^3"}
_NUMBER_UNIT = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


def _quantity(value, dimension, where):
    """A float in SI from a number (already SI) or a ``"number unit"`` string."""
    if isinstance(value, bool):
        raise VehicleError(f"{where}: expected a number in {_UNIT_LABEL[dimension]}, got {value!r}")
    if isinstance(value, (int, float)):
        number = float(value)
    elif isinstance(value, str):
        match = _NUMBER_UNIT.match(value)
        if not match:
            raise VehicleError(f"{where}: cannot read {value!r} as a number with a unit")
        unit = re.sub(r"[\s*·.]", "", match.group(2)).lower()
        factors = _UNITS[dimension]
        if unit not in factors:
            raise VehicleError(
                f"{where}: unit {match.group(2)!r} is not a {dimension.replace('_', ' ')} unit "
                f"(expected e.g. {_UNIT_LABEL[dimension]!r})")
        number = float(match.group(1)) * factors[unit]
    else:
        raise VehicleError(f"{where}: expected a number in {_UNIT_LABEL[dimension]}, got {value!r}")
    if not math.isfinite(number):
        raise VehicleError(f"{where}: must be finite, got {value!r}")
    return number


def _positive(value, dimension, where):
    number = _quantity(value, dimension, where)
    if not number > 0:
        raise VehicleError(f"{where}: must be > 0, got {value!r}")
    return number


def _point(value, where):
    if not (isinstance(value, (list, tuple)) and len(value) == 2):
        raise VehicleError(f"{where}: expected a point [y, z] in m, got {value!r}")
    return (_quantity(value[0], "length", f"{where}[y]"), _quantity(value[1], "length", f"{where}[z]"))


def _keys(table, required, optional, where):
    if not isinstance(table, dict):
        raise VehicleError(f"{where}: expected a table, got {table!r}")
    unknown = sorted(set(table) - set(required) - set(optional))
    if unknown:
        raise VehicleError(f"{where}: unknown key(s) {', '.join(unknown)} "
                           f"(allowed: {', '.join(sorted(set(required) | set(optional)))})")
    missing = [key for key in required if key not in table]
    if missing:
        raise VehicleError(f"{where}: missing key(s) {', '.join(missing)}")


def quantity_si(value, where):
    """A vehicle-file value in SI, whatever its dimension: a number, or ``"number unit"`` with
    any unit of the vehicle file (``"247 kg m^2"`` -> 247.0, ``"200 kN/m"`` -> 200000.0).

    Parameters
    ----------
    value : float or str
    where : str
        The field, named in the :class:`VehicleError` of an unreadable value.
    """
    if isinstance(value, str):
        match = _NUMBER_UNIT.match(value)
        unit = re.sub(r"[\s*·.]", "", match.group(2)).lower() if match else None
        for dimension, factors in _UNITS.items():
            if unit in factors:
                return _quantity(value, dimension, where)
        if match:
            raise VehicleError(f"{where}: unknown unit {match.group(2)!r}")
    return _quantity(value, "dimensionless", where)
