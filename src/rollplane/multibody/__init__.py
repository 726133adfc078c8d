"""Independent multibody model of the roll-plane vehicle (Exudyn), the cross-check of the
``exact`` preset (docs/validation.md). Needs the optional extra ``rollplane[validate]``.

``simulate_multibody(vehicle, input=..., ...)`` takes the options of :func:`rollplane.simulate`
and returns a :class:`~rollplane.results.SimulationResult` with the same columns. The full vehicle
(FULLCAR.md) is built from two axles in :mod:`rollplane.multibody.full_car`; for a
:class:`~rollplane.vehicle.FullVehicle`, ``simulate_multibody`` runs it
(:mod:`rollplane.multibody.full_run`) with the columns of :data:`rollplane.models.fullcar.OUTPUT_COLUMNS`.
"""
from .exudyn_model import (Axle, AxleForce, CornerData, HalfCar, add_axle, build_half_car,
                           corner_data, import_exudyn, roll_centre, static_preloads)
from .run import DEFAULT_STEP, output_series, run_half_car, simulate_multibody

__all__ = ["Axle", "AxleForce", "CornerData", "DEFAULT_STEP", "HalfCar", "add_axle",
           "build_half_car", "corner_data", "import_exudyn", "output_series", "roll_centre",
           "run_half_car", "simulate_multibody", "static_preloads"]
