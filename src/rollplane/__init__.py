"""rollplane: the kineto-dynamic roll-plane half-car model for suspension damper design.

Quick start::

    import rollplane
    v = rollplane.load_vehicle()                       # the built-in default vehicle
    r = rollplane.simulate(v, preset="exact", input="bump", speed=3.0, duration=3.0)
    r.peaks()["roll_deg"], r.to_pandas()
"""
from . import _jit  # noqa: F401  (must come first: sets the compile cache folder)
from .damper import Damper
from .results import SimulationError, SimulationResult
from .solve import simulate, simulate_many
from .vehicle import Vehicle, VehicleError, load_vehicle

__version__ = "0.1.0"
__all__ = ["Damper", "SimulationError", "SimulationResult", "Vehicle", "VehicleError",
           "load_vehicle", "simulate", "simulate_many", "__version__"]
