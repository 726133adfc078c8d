"""Vehicle data: frozen dataclasses, TOML loading with units, and validation.

Two models share the readers of this package (docs/vehicle_file.md):

- the roll-plane half-car (MODEL.md 3), :class:`Vehicle`, in :mod:`.halfcar`; the default is
  ``data/default_vehicle.toml`` (Table 1 of the paper with the geometry of MODEL.md 3.2);
- the full vehicle (FULLCAR.md 4), :class:`FullVehicle` with two :class:`Axle` objects, in
  :mod:`.fullcar`; the default is ``data/default_full_vehicle.toml``. Its handling data
  (HANDLING.md 2-3: :class:`TireForces` per axle, :class:`Steering`, :class:`Longitudinal`,
  :class:`Aero`) is read by :mod:`.handling`.

:func:`load_vehicle` reads either (a file's top-level ``model = "full"`` chooses the full vehicle);
values are SI numbers or strings with a unit (``"200 kN/m"``, :mod:`.units`); every invalid field
raises a :class:`VehicleError` naming it.
"""
from __future__ import annotations

from .fullcar import (AXLE_NAMES, DEFAULT_FULL_VEHICLE_RESOURCE, Axle, FullSprung, FullVehicle,
                      _default_full_vehicle, axle_half_car, default_full_vehicle_text,
                      full_from_half, full_vehicle_from_dict, validate_full)
from .halfcar import (ASSEMBLY_CHECK_TRAVEL, DEFAULT_VEHICLE_RESOURCE, AntiRollBar, Corner,
                      HardPoints, Sprung, Tire, Vehicle, _corner, _damper, _default_vehicle,
                      default_vehicle_text, kinematic_roll_centre, read_toml, validate,
                      vehicle_from_dict)
from .handling import (SIGMA_Y_RULE, TIRE_MODELS, Aero, Longitudinal, Steering, TireForces,
                       require_handling_data, validate_handling)
from .loading import MODELS, any_vehicle_from_dict, file_model, load_full_vehicle, load_vehicle
from .units import VehicleError, _keys, _point, _positive, _quantity, quantity_si
from .writing import full_vehicle_to_toml

__all__ = [
    "Aero", "Longitudinal", "SIGMA_Y_RULE", "Steering", "TIRE_MODELS", "TireForces",
    "require_handling_data", "validate_handling",
    "ASSEMBLY_CHECK_TRAVEL", "AXLE_NAMES", "AntiRollBar", "Axle", "Corner",
    "DEFAULT_FULL_VEHICLE_RESOURCE", "DEFAULT_VEHICLE_RESOURCE", "FullSprung", "FullVehicle",
    "HardPoints", "MODELS", "Sprung", "Tire", "Vehicle", "VehicleError", "any_vehicle_from_dict",
    "axle_half_car", "default_full_vehicle_text", "default_vehicle_text", "file_model",
    "full_from_half", "full_vehicle_from_dict", "full_vehicle_to_toml", "kinematic_roll_centre",
    "load_full_vehicle", "load_vehicle", "quantity_si", "read_toml", "validate", "validate_full",
    "vehicle_from_dict",
]
