"""Ride, handling and structure measures of one run (ROADS.md sections 4 and 5).

Pure functions over a :class:`~rollplane.results.SimulationResult` (its columns are those of
:data:`rollplane.models.halfcar.OUTPUT_COLUMNS`) and the :class:`~rollplane.vehicle.Vehicle` it was run
with. Every measure is taken *after the lead-in* (``lead_in_s`` [s], the time the vehicle needs to
cover the road's fade-in, ROADS.md 3): samples with ``t < lead_in_s`` are dropped (the frequency
weightings are applied to the whole run first, from rest, as an instrument would).

The seat point and the specific forces (the derivations) are in :mod:`rollplane.measures.seat`;
the package's other parts: :mod:`._common` (checks, static wheel values, sampling and lead-in),
:mod:`.signals` (measures of plain signals) and :mod:`.run` (the measures of a run). Every name
is importable from ``rollplane.measures``.

Measures
--------
* comfort (ROADS.md 4, :mod:`rollplane.comfort`): per axis the weighted RMS ``a_w``, MTVV (1 s),
  VDV and crest factor, for vertical (Wk on the seat's vertical acceleration), lateral (Wd on
  ``f_y``) and roll (We on ``phi_s_ddot``); the full vehicle adds longitudinal (Wd on ``f_x``)
  and pitch (We on ``theta_s_ddot``; ISO 2631-1 reports the rotational axes separately); the
  vector total with the factors 1.4 (horizontal axes; the longitudinal axis is not in a
  roll-plane model and counts as 0 there) and 1.0 (vertical); the comfort reaction for the vector
  total.
* handling and structure (ROADS.md 5): dynamic tire load coefficient
  ``DLC_k = std(F_tk) / F_tk,static`` (static loads from :func:`rollplane.models.halfcar.static_equilibrium`),
  lift-off fraction of time per wheel, strut travel (deflection ``dl_k`` relative to its static
  value ``l_free - l_0``, the preload compression; compression positive) RMS and extremes, optionally against a travel limit
  (bump-stop clearance [m]), RMS camber variation per wheel, RMS roll angle, RMS NLT.
  Per-wheel keys end in the wheel's suffix: ``L``, ``R`` on the half-car, ``FL``, ``FR``, ``RL``,
  ``RR`` on the full vehicle (FULLCAR.md 6), which also has ``pitch_rms_deg``,
  ``nlt_rms_front``, ``nlt_rms_rear`` and ``llt_rms`` (instead of ``nlt_rms``).

RMS values are root mean squares about zero (the static design position), not standard
deviations: a mean offset (e.g. the jacking of an asymmetric damper) counts. ``DLC`` is a standard
deviation by its definition.
"""
from __future__ import annotations

from ._common import lead_in_mask, sample_rate, static_strut_deflection, wheel_statics
from .run import (VECTOR_FACTORS, angle_measures, comfort_axes, run_measures, tire_measures,
                  travel_measures)
from .seat import (SEAT_AXES, chassis_point_motion, default_seat_point, lateral_specific_force,
                   linear_seat_coefficients, longitudinal_specific_force, seat_accelerations,
                   seat_axes)
from .signals import dynamic_load_coefficient, liftoff_fraction, rms, travel_statistics

__all__ = [
    "default_seat_point",
    "sample_rate",
    "lead_in_mask",
    "chassis_point_motion",
    "seat_accelerations",
    "seat_axes",
    "longitudinal_specific_force",
    "wheel_statics",
    "linear_seat_coefficients",
    "lateral_specific_force",
    "rms",
    "dynamic_load_coefficient",
    "liftoff_fraction",
    "travel_statistics",
    "static_strut_deflection",
    "comfort_axes",
    "tire_measures",
    "travel_measures",
    "angle_measures",
    "run_measures",
]
