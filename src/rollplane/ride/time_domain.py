"""Ride in the time domain (ROADS.md 6): the nonlinear model driven over a road at constant speed.

:func:`simulate_ride` runs it, :func:`time_domain_measures` reduces a run to the measures of
ROADS.md 4-5 after the lead-in (:mod:`rollplane.measures`), :func:`weighted_spectra` gives the
Welch PSDs of the weighted seat signals, :func:`ride_timeseries` the run's signals with the seat's.
"""
from __future__ import annotations

import math

from .. import comfort, measures
from ._common import DEFAULT_DX_M, _positive, _vehicle
from .road_input import as_road_input


def simulate_ride(vehicle, road, speed, *, damper=None, zeta_c=None, rho=None, preset="exact",
                  dx=DEFAULT_DX_M, **solver_options):
    """Drive the nonlinear model over a road at constant speed (ROADS.md 3, 6 "time domain").

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle or None
        The vehicle (default: the built-in one).
    road : RoadInput, RoadSpec, RandomRoad, DataFrame or path
        The road (see :func:`as_road_input`).
    speed : float
        Forward speed ``V`` [m/s], > 0; the run lasts ``length / V``.
    damper, zeta_c, rho
        Damper selection as in :func:`rollplane.simulate`.
    preset : {"exact", "paper"}
        Model preset (MODEL.md 5).
    dx : float
        Road table spacing [m] when ``road`` is a spec.
    **solver_options
        ``output_rate`` [Hz], ``rtol``, ``atol``, ``max_step`` [s], ``tire_damping``.

    Returns
    -------
    SimulationResult
    """
    from ..solve import simulate

    road = as_road_input(road, dx)
    speed = _positive("speed", speed)
    return simulate(_vehicle(vehicle), preset=preset, input="road", road=road.profile,
                    speed=speed, duration=road.duration(speed), damper=damper, zeta_c=zeta_c,
                    rho=rho, **solver_options)


def time_domain_measures(result, vehicle, road, speed, *, seat_offset=None,
                         travel_limit_m=None, statics=None):
    """The measures of ROADS.md 4-5 of one ride run, after the road's lead-in.

    Parameters
    ----------
    result : SimulationResult
        A completed run over ``road`` at ``speed``.
    vehicle : Vehicle or FullVehicle
        Its vehicle.
    road : RoadInput
        Its road (the lead-in length).
    speed : float
        Its speed [m/s].
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) of the seat from
        the default seat, the centreline at G's height at the CG station (default none).
    travel_limit_m : float, optional
        Available strut travel from static (bump-stop clearance) [m].
    statics : StaticEquilibrium, optional
        Precomputed statics.

    Returns
    -------
    dict
        :func:`rollplane.measures.run_measures`.
    """
    road = as_road_input(road)
    return measures.run_measures(result, vehicle, road.lead_in_s(speed), seat_offset=seat_offset,
                                 travel_limit_m=travel_limit_m, statics=statics)


def _welch_segment(count, fs):
    """Welch segment: the power of two nearest 8 s, at most a quarter of the record."""
    target = min(8.0 * fs, count / 4.0)
    return int(max(64, 2 ** round(math.log2(max(64.0, target)))))


def weighted_spectra(result, vehicle, lead_in_s, seat_offset=None):
    """Welch PSDs of the weighted seat signals of a run (after the lead-in).

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle or FullVehicle
        Its vehicle.
    lead_in_s : float
        Time discarded at the start [s].
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) of the seat from
        the default seat, the centreline at G's height at the CG station (default none).

    Returns
    -------
    dict
        ``f`` [Hz] and, per axis ``vertical``, ``lateral`` [(m/s^2)^2/Hz] and ``roll``
        [(rad/s^2)^2/Hz] (full vehicle: also ``longitudinal``, ``pitch``), the one-sided PSD of
        the frequency-weighted signal.
    """
    from scipy import signal

    fs = measures.sample_rate(result)
    mask = measures.lead_in_mask(result, lead_in_s)
    seat = measures.seat_accelerations(result, vehicle, seat_offset)
    out = {}
    for axis, (weighting, _) in measures.seat_axes(vehicle).items():
        a_w = comfort.weight_signal(weighting, seat[axis], fs)[mask]
        f, psd = signal.welch(a_w, fs=fs, nperseg=_welch_segment(a_w.size, fs))
        out["f"] = f
        out[axis] = psd
    return out


def ride_timeseries(result, vehicle, seat_offset=None, statics=None):
    """The run's signals plus the seat's ride signals, as one table.

    Adds to :meth:`SimulationResult.to_pandas` the seat point's vertical acceleration
    ``seat_z_ddot`` [m/s^2], its lateral specific force ``seat_f_y`` [m/s^2], the weighted
    signals ``a_w_vertical`` (Wk), ``a_w_lateral`` (Wd) [m/s^2], ``a_w_roll`` (We) [rad/s^2], and
    the strut travel from static ``travel_L``, ``travel_R`` [m]. The full vehicle adds the
    longitudinal specific force ``seat_f_x`` and ``a_w_longitudinal`` (Wd) [m/s^2], ``a_w_pitch``
    (We) [rad/s^2], and its travel columns are ``travel_FL`` ... ``travel_RR``.

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle or FullVehicle
        Its vehicle.
    seat_offset : tuple of float, optional
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) from the default seat.
    statics : StaticEquilibrium or tuple of them, optional
        Precomputed statics.

    Returns
    -------
    pandas.DataFrame
        Units in ``frame.attrs['units']``.
    """
    fs = measures.sample_rate(result)
    seat = measures.seat_accelerations(result, vehicle, seat_offset)
    frame = result.to_pandas()
    extra = {"seat_z_ddot": (seat["vertical"], "m/s^2"), "seat_f_y": (seat["lateral"], "m/s^2")}
    if "longitudinal" in seat:
        extra["seat_f_x"] = (seat["longitudinal"], "m/s^2")
    for axis, (weighting, unit) in measures.seat_axes(vehicle).items():
        extra[f"a_w_{axis}"] = (comfort.weight_signal(weighting, seat[axis], fs), f"{unit}/s^2")
    for c, _, static_dl, _ in measures.wheel_statics(vehicle, statics):
        extra[f"travel_{c}"] = (result[f"dl_{c}"] - static_dl, "m")
    units = dict(frame.attrs["units"])
    for name, (values, unit) in extra.items():
        frame[name] = values
        units[name] = unit
    frame.attrs["units"] = units
    return frame
