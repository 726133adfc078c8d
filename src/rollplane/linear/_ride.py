"""Ride rates, tire rates and ride frequencies per axle, read from the linearized model
(FULLCAR.md 7.5)."""
from __future__ import annotations

import math
from dataclasses import dataclass

from ._state_space import linearize


@dataclass(frozen=True)
class AxleRide:
    """The ride rate and ride frequency of one axle, per wheel (FULLCAR.md 7.5).

    Attributes
    ----------
    axle : str
        ``front``, ``rear`` (full vehicle) or ``axle`` (half-car).
    ride_rate : float
        ``K_r`` [N/m per wheel]: half the static heave stiffness of the axle between the body and
        the wheel centres with both wheels moving together, read from the linearized model (the
        anti-roll bar does not count; the strut through its motion ratio, the spring preload
        through the linkage's curvature and the lateral tire spring through the scrub do).
    tire_rate : float
        ``K_t`` [N/m per wheel]: the tire's vertical stiffness, read from the same model (the
        road input's force on the wheel).
    equivalent_rate : float
        ``K_r K_t / (K_r + K_t)`` [N/m per wheel]: ride rate and tire in series.
    sprung_mass_per_wheel : float
        The sprung mass one wheel carries at rest [kg]: the axle's lever-rule share, halved
        (FULLCAR.md 3; the half-car: ``m_s / 2``).
    ride_frequency : float
        ``sqrt(equivalent_rate / sprung_mass_per_wheel) / (2 pi)`` [Hz], the classical
        quarter-car ride frequency of the axle.
    """

    axle: str
    ride_rate: float
    tire_rate: float
    equivalent_rate: float
    sprung_mass_per_wheel: float
    ride_frequency: float

    def to_dict(self):
        """JSON-ready, keys with units."""
        return {"ride_rate_N_m": self.ride_rate, "tire_rate_N_m": self.tire_rate,
                "equivalent_rate_N_m": self.equivalent_rate,
                "sprung_mass_per_wheel_kg": self.sprung_mass_per_wheel,
                "ride_frequency_Hz": self.ride_frequency}


def stiffness_matrix(linear_model):
    """The static stiffness ``K = -dQ/dq = -M A_qq`` [N/m, N, N m/rad] at the operating point.

    At a steady state ``Q - h = 0``, so the coordinate block of ``A`` (``d q_ddot / d q``) is
    ``M^-1 dQ/dq`` exactly and ``K = -M A_qq``.
    """
    n_q = len(linear_model.coordinate_names)
    return -linear_model.mass_matrix @ linear_model.A[n_q:, :n_q]


def ride_rates(vehicle=None, *, preset="exact"):
    """Ride rate, tire rate and ride frequency of each axle (FULLCAR.md 7.5).

    The model is linearized at static equilibrium (undamped: the dampers do not load a static
    deflection) and its stiffness matrix ``K`` (:func:`stiffness_matrix`) is read with the body
    held still and both wheels of an axle moved up together, ``e`` = 1 on the two wheel
    coordinates: ``e^T K e`` is the axle's heave stiffness to ground (suspension and tires), the
    tires' part is ``K_tL + K_tR`` (the road input's force on each wheel, ``M B``), and the ride
    rate per wheel is ``K_r = (e^T K e - K_tL - K_tR) / 2``. Because both wheels move together
    the anti-roll bar does not twist and adds nothing.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in half-car.
    preset : {"exact", "paper"}

    Returns
    -------
    dict
        Axle name (``front``, ``rear``; the half-car's ``axle``) -> :class:`AxleRide`.
    """
    from ..vehicle import load_vehicle

    vehicle = load_vehicle() if vehicle is None else vehicle
    linear_model = linearize(vehicle, preset=preset, damping=False, outputs=("z_s_ddot",))
    table = linear_model.table
    n_q = len(table.coordinates)
    stiffness = stiffness_matrix(linear_model)
    road_forces = linear_model.mass_matrix @ linear_model.B[n_q:]
    if table.name == "full":
        from ..models.fullcar import axle_loads
        masses = {name: load / vehicle.gravity / 2.0
                  for name, load in zip(("front", "rear"), axle_loads(vehicle))}
    else:
        masses = {"axle": vehicle.sprung.mass / 2.0}
    result = {}
    for axle, corners in table.axles.items():
        wheels = [table.coordinates.index(f"z_u{c}") for c in corners]
        roads = [linear_model.input_index(f"z_0{c}") for c in corners]
        heave = float(sum(stiffness[i, j] for i in wheels for j in wheels))
        tires = [float(road_forces[i, r]) for i, r in zip(wheels, roads)]
        ride = 0.5 * (heave - sum(tires))
        tire = 0.5 * sum(tires)
        equivalent = ride * tire / (ride + tire)
        mass = masses[axle]
        result[axle] = AxleRide(axle=axle, ride_rate=ride, tire_rate=tire,
                                equivalent_rate=equivalent, sprung_mass_per_wheel=mass,
                                ride_frequency=math.sqrt(equivalent / mass) / (2.0 * math.pi))
    return result
