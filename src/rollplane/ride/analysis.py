"""One ride analysis by one or both methods (ROADS.md 4-6): :func:`ride_analysis`.

:class:`RideAnalysis` holds the measures per method, the run, the spectra and the settings; its
:meth:`RideAnalysis.summary` is the ``ride.json`` content (:func:`ride_measures`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from .. import measures
from ._common import (DEFAULT_DX_M, FULL_SUMMARY_KEYS, SUMMARY_KEYS, _damper_name, _method,
                      _positive, _statics, _vehicle)
from .frequency_domain import _frequency_domain
from .road_input import RoadInput, as_road_input
from .time_domain import simulate_ride, time_domain_measures, weighted_spectra


@dataclass(frozen=True, eq=False)
class RideAnalysis:
    """One ride analysis: the measures by method, the run, the spectra, the settings.

    Attributes
    ----------
    measures : dict
        ``method -> dict of measures`` for the methods run (``"time"``, ``"frequency"``).
    settings : dict
        Vehicle, damper, preset, speed, road, seat point, travel limit (JSON-ready).
    result : SimulationResult or None
        The time-domain run.
    road : RoadInput
        The road.
    spectra : dict
        ``"time"``: :func:`weighted_spectra` of the run; ``"frequency"``: the weighted PSDs of
        the linear model (``f`` and per axis), when that method ran.
    """

    measures: dict
    settings: dict
    result: object = None
    road: RoadInput | None = None
    spectra: dict = field(default_factory=dict)

    def summary(self):
        """The ride.json content: the headline measures of the primary method (time domain if
        it ran), all measures per method, and for both methods the relative difference."""
        primary = "time" if "time" in self.measures else "frequency"
        out = {"method": "both" if len(self.measures) == 2 else primary,
               "primary_method": primary}
        keys = FULL_SUMMARY_KEYS if self.settings.get("model") == "full" else SUMMARY_KEYS
        out.update({key: self.measures[primary].get(key) for key in keys})
        out["settings"] = self.settings
        out["measures"] = self.measures
        if len(self.measures) == 2:
            diff = {}
            for key in keys:
                a, b = self.measures["time"].get(key), self.measures["frequency"].get(key)
                if isinstance(a, float) and isinstance(b, float) and b != 0.0:
                    diff[key] = 100.0 * (a - b) / b
            out["time_vs_frequency_percent"] = diff
        return out


def ride_analysis(vehicle=None, *, road, speed, damper=None, zeta_c=None, rho=None,
                  preset="exact", method="time", seat_offset=None, travel_limit_m=None,
                  dx=DEFAULT_DX_M, **solver_options):
    """Ride measures of one vehicle/damper/road/speed by one or both methods (ROADS.md 4-6).

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in vehicle. A full vehicle (FULLCAR.md 5-6): the rear wheels on the
        front tracks ``L / V`` later (in the frequency domain through the delayed-road transfer
        functions), the measures with the full vehicle's names (:mod:`rollplane.measures`).
    road : RoadInput, RoadSpec, RandomRoad, DataFrame or path
        A random road (both methods) or a measured profile (time domain only).
    speed : float
        Forward speed [m/s], > 0.
    damper, zeta_c, rho
        Damper selection as in :func:`rollplane.simulate`.
    preset : {"exact", "paper"}
        Model preset.
    method : {"time", "frequency", "both"}
        ROADS.md 6.
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) of the seat from
        the default seat, the centreline at G's height at the CG station (default none).
    travel_limit_m : float, optional
        Available strut travel from static (bump-stop clearance) [m].
    dx : float
        Road table spacing [m].
    **solver_options
        ``output_rate`` [Hz], ``rtol``, ``atol``, ``max_step`` [s].

    Returns
    -------
    RideAnalysis

    Raises
    ------
    SimulationError
        If the time-domain run fails (the message says when and why).
    """
    from ..solve import resolve_damper

    vehicle = _vehicle(vehicle)
    method = _method(method)
    if method == "frequency" and solver_options:
        raise ValueError(f"{', '.join(solver_options)}: solver options apply to the time domain "
                         "only (method='time' or 'both')")
    vehicle = _vehicle(vehicle)
    speed = _positive("speed", speed)
    road = as_road_input(road, dx)
    if method != "time" and road.spec is None:
        raise ValueError("method: the frequency domain needs a random road's spectrum (a class "
                         "or G_d(n0)); a measured profile runs in the time domain only")
    run_vehicle = resolve_damper(vehicle, damper, zeta_c, rho)
    statics = _statics(run_vehicle)
    settings = {
        "vehicle": run_vehicle.name, "model": run_vehicle.model,
        "damper": _damper_name(run_vehicle), "preset": preset,
        "speed_m_s": speed, "road": road.describe(), "lead_in_s": road.lead_in_s(speed),
        "seat_point_m": list(measures.default_seat_point(run_vehicle, seat_offset)),
        "travel_limit_m": travel_limit_m,
    }
    results = {}
    spectra = {}
    result = None
    if method in ("time", "both"):
        result = simulate_ride(run_vehicle, road, speed, preset=preset, **solver_options)
        result.raise_for_status()
        results["time"] = time_domain_measures(result, run_vehicle, road, speed,
                                               seat_offset=seat_offset,
                                               travel_limit_m=travel_limit_m, statics=statics)
        spectra["time"] = weighted_spectra(result, run_vehicle, road.lead_in_s(speed),
                                           seat_offset)
        settings["output_rate_Hz"] = result.metadata.get("output_rate_Hz")
    if method in ("frequency", "both"):
        freq = _frequency_domain(run_vehicle, road, speed, preset=preset,
                                 seat_offset=seat_offset, travel_limit_m=travel_limit_m,
                                 statics=statics)
        results["frequency"] = freq["measures"]
        spectra["frequency"] = freq["spectra"]
        settings["linear_model"] = freq["settings"]
    return RideAnalysis(measures=results, settings=settings, result=result, road=road,
                        spectra=spectra)


def ride_measures(vehicle=None, **options):
    """The ride.json content of :func:`ride_analysis` (same arguments): a JSON-ready dict."""
    return ride_analysis(vehicle, **options).summary()
