"""Ride on random roads: the vehicle over ISO 8608 roughness, judged by ROADS.md 4-5 (ROADS.md 6).

Two ways to the same answer (ROADS.md 6):

* **time domain** (:func:`time_domain_measures`): the nonlinear model (any damper, either preset)
  driven at constant speed over a realisation of the road (:func:`rollplane.roads.generate_road`,
  or a measured profile), then the measures of :mod:`rollplane.measures` after the lead-in;
* **frequency domain** (:func:`frequency_domain_measures`): the model linearised about the static
  equilibrium (:mod:`rollplane.linear`, asymmetric dampers replaced by their energy-equivalent
  linear coefficient), ``S_out(f) = H(f) S_road(f) H(f)^*`` with the 2x2 road cross-spectral
  matrix of :func:`rollplane.roads.road_cross_spectrum`, RMS values by integration over
  frequency, weighted ones with ``|W(f)|^2`` (:func:`rollplane.comfort.weighted_rms_from_psd`).
  It is exact for the linear damper in the limit of small motions and a long road, and orders of
  magnitude faster.

The road enters the model as a table in *distance* (:class:`rollplane.inputs.RoadProfile`,
sampled every ``dx`` with the analytic slopes): the same table serves every speed, so a sweep over
speed and damper is one batch per road (:func:`ride_map`).

The full vehicle (FULLCAR.md 5-6) runs both ways: its front wheels on the road's two tracks, the
rear wheels on the same tracks ``L / V`` later; the seat is a body point at any station, and the
measures gain the longitudinal and pitch axes and run over four wheels
(:mod:`rollplane.measures`). In the frequency domain the four wheel inputs have the 4x4
cross-spectral matrix ``S_4 = E S_2 E^H`` of the two tracks, ``E = [[1, 0], [0, 1], [d, 0],
[0, d]]`` (FL, FR, RL, RR from left, right) with ``d = exp(-j omega L / V)``, so
``H_4 S_4 H_4^H = (H_4 E) S_2 (H_4 E)^H``: the output's response to each *track* (the front
wheel's and, ``L / V`` later, the rear wheel's, :meth:`rollplane.linear.LinearModel.transfer`
with the track's excitation and the speed) goes through the same 2x2 formula as the half-car's
(:func:`road_transfers`, :func:`output_psd`).

Conventions are those of :mod:`rollplane.roads` (one-sided PSD ``G_d(n)`` in spatial frequency
``n`` [cycles/m]; temporal one-sided PSD ``S(f) = G_d(f/V)/V`` [m^2/Hz]) and of MODEL.md (SI, y
right, z up, roll right side down, strut deflection positive in compression).

The package's parts, by what they do: :mod:`._common` (defaults, headline keys, argument
checks), :mod:`.road_input` (the road as a model input, its spectra), :mod:`.time_domain`,
:mod:`.frequency_domain`, :mod:`.analysis` (one ride by one or both methods) and :mod:`.maps`
(speed x class maps). Every name is importable from ``rollplane.ride``.
"""
from __future__ import annotations

from ._common import (DEFAULT_DX_M, DEFAULT_LEAD_IN_M, DEFAULT_LENGTH_M, DEFAULT_SEED,
                      FULL_SUMMARY_KEYS, MAP_MEASURES, METHODS, STUDY_DAMPERS, SUMMARY_KEYS)
from .analysis import RideAnalysis, ride_analysis, ride_measures
from .frequency_domain import (DEFAULT_POINTS_PER_DECADE, FULL_LINEAR_OUTPUTS, LINEAR_OUTPUTS,
                               combined_transfer, frequency_domain_measures,
                               gaussian_peak_factor, linear_outputs, output_psd, road_transfers)
from .maps import ride_map
from .road_input import (RoadInput, as_road_input, measured_road_input, random_road_input,
                         road_spec, road_spectra, track_width)
from .time_domain import ride_timeseries, simulate_ride, time_domain_measures, weighted_spectra

__all__ = [
    "DEFAULT_LENGTH_M",
    "DEFAULT_SEED",
    "DEFAULT_DX_M",
    "DEFAULT_LEAD_IN_M",
    "STUDY_DAMPERS",
    "METHODS",
    "SUMMARY_KEYS",
    "FULL_SUMMARY_KEYS",
    "MAP_MEASURES",
    "RoadInput",
    "track_width",
    "road_spec",
    "random_road_input",
    "measured_road_input",
    "as_road_input",
    "road_spectra",
    "simulate_ride",
    "time_domain_measures",
    "weighted_spectra",
    "ride_timeseries",
    "LINEAR_OUTPUTS",
    "FULL_LINEAR_OUTPUTS",
    "linear_outputs",
    "road_transfers",
    "combined_transfer",
    "output_psd",
    "gaussian_peak_factor",
    "frequency_domain_measures",
    "RideAnalysis",
    "ride_analysis",
    "ride_measures",
    "ride_map",
]
