"""Linear analysis of the vehicle models: operating points, state-space models, modes, FRFs.

The nonlinear model (MODEL.md 5) is linearized about a steady operating point (static equilibrium
by default, or the steady state under a constant lateral acceleration and/or steady road
elevations) by central finite differences of the model's own compiled equations
(:func:`rollplane.models.halfcar.evaluate`), with Richardson extrapolation over two step sizes::

    x_dot = A dx + B du,        y = y_op + C dx + D du

States ``x = [z_s, phi_s, z_uL, z_uR, z_s_dot, phi_s_dot, z_uL_dot, z_uR_dot]`` (MODEL.md 1);
inputs ``u = [z_0L, z_0R, z_0L_dot, z_0R_dot, a_y]`` (road elevation under each wheel [m], its rate
[m/s], lateral acceleration [m/s^2]; MODEL.md 7); outputs are any columns of
:data:`rollplane.models.halfcar.OUTPUT_COLUMNS` (SI or the column's own unit, e.g. ``roll_deg`` in degrees).
The road rate is a separate input because the tire damper sees it (MODEL.md 5): a road
*displacement* input ``z_0`` drives the model through ``B_z z_0 + B_zdot z_0_dot`` with
``z_0_dot = j omega z_0`` in the frequency domain.

Two outputs need a word:

- ``nlt``: the model's column is ``|F_tR - F_tL| / (F_tR + F_tL)`` (MODEL.md 8), which has a kink
  at zero. Here ``nlt`` is the *signed* normalized load transfer ``(F_tR - F_tL) / (F_tR + F_tL)``
  (positive: load moves to the right wheel), linearized; its magnitude is the model's NLT.
- the accelerations (``z_s_ddot``, ...) depend on the inputs directly, so their ``D`` rows are not
  zero.

Asymmetric dampers are not linearized at their kink (the derivative does not exist there): every
strut damper is first replaced explicitly by a linear damper, the energy-equivalent one of
MODEL.md 3.3 (``C_s = (C_c + C_r) / 2``, :meth:`rollplane.damper.Damper.equivalent_linear`) or, when
a strut velocity amplitude is given, the describing-function (first-harmonic) coefficient at that
amplitude (:func:`describing_function_coefficient`), which for a multi-stage damper falls with the
amplitude as the high-speed stage takes over. For a bilinear damper (kink at the origin) the two
coincide at every amplitude.

Modes are the eigenvalues of ``A`` with their eigenvectors, named by the coordinates that dominate
their kinetic energy (:func:`modes`). Frequency responses from the road inputs (in phase, anti
phase, left, right) are :func:`frequency_response`.

The same functions take a full vehicle (FULLCAR.md, ``model = "full"``): the model module of the
vehicle (:func:`rollplane.models.model_of`) supplies the equations, and the small per-model table
:data:`MODEL_TABLES` says what differs (coordinates, which of them are wheels, the inputs
``[z_0FL, z_0FR, z_0RL, z_0RR, their rates, a_y, a_x]``, the signed load transfers, the road
excitations with their wheelbase delay, the mode names). The full vehicle's seven modes carry the
node of the bounce-pitch pair (:attr:`Mode.node_x_m`, FULLCAR.md 7.5); :func:`ride_rates` reads
each axle's ride rate and ride frequency from the linearized model.

The package's parts: ``_tables`` (names, constants, :data:`MODEL_TABLES`), ``_dampers`` (linear
dampers), ``_state_space`` (operating points, :func:`linearize`, :class:`LinearModel`), ``_modes``
(:func:`modes`), ``_handling`` (the handling model about straight running at a speed:
:func:`linearize_handling`, :func:`handling_modes`, also ``modes(vehicle, model="handling",
speed=V)``), ``_response`` (:func:`frequency_response`), ``_ride`` (:func:`ride_rates`); every
public name is imported here.

References
----------
MODEL.md sections 1, 3.3, 5, 6, 7, 8 (the paper's Eq. 10-18); FULLCAR.md 1, 5, 7.5.
"""
from __future__ import annotations

from ._dampers import describing_function_coefficient, linear_damper
from ._handling import HandlingLinearModel, handling_modes, linearize_handling
from ._modes import BOUNCE_PITCH, Mode, modes
from ._response import FrequencyResponse, frequency_grid, frequency_response
from ._ride import AxleRide, ride_rates, stiffness_matrix
from ._state_space import LinearModel, OperatingPoint, linearize, operating_point
from ._tables import (COORDINATE_NAMES, DEFAULT_OUTPUTS, DEFAULT_SPEED, DISPLACEMENT_STEP,
                      EXCITATION_NAMES, EXCITATIONS, INPUT_NAMES, INPUT_STEPS, INPUT_UNITS,
                      LATERAL_STEP, LIFT_OFF_MARGIN, MODEL_TABLES, NEWTON_MAX_ITERATIONS,
                      NEWTON_MAX_UPDATE, NEWTON_TOLERANCE, OUTPUT_NAMES, PHASE_PATTERN_SHARE,
                      RATE_STEP, ROAD_INPUTS, ROAD_RATE_STEP, ROAD_STEP, SIGNED_NLT_DESCRIPTION,
                      STATE_NAMES, STATE_STEPS, STATE_UNITS, ZERO_RESPONSE, ModelTable,
                      coordinate_unit, model_table, output_names)

__all__ = [
    "AxleRide", "BOUNCE_PITCH", "HandlingLinearModel", "handling_modes", "linearize_handling", "COORDINATE_NAMES", "DEFAULT_OUTPUTS", "DEFAULT_SPEED",
    "DISPLACEMENT_STEP", "EXCITATIONS", "EXCITATION_NAMES", "FrequencyResponse", "INPUT_NAMES",
    "INPUT_STEPS", "INPUT_UNITS", "LATERAL_STEP", "LIFT_OFF_MARGIN", "LinearModel", "MODEL_TABLES",
    "Mode", "ModelTable", "NEWTON_MAX_ITERATIONS", "NEWTON_MAX_UPDATE", "NEWTON_TOLERANCE",
    "OUTPUT_NAMES", "OperatingPoint", "PHASE_PATTERN_SHARE", "RATE_STEP", "ROAD_INPUTS",
    "ROAD_RATE_STEP", "ROAD_STEP", "SIGNED_NLT_DESCRIPTION", "STATE_NAMES", "STATE_STEPS",
    "STATE_UNITS", "ZERO_RESPONSE", "coordinate_unit", "describing_function_coefficient",
    "frequency_grid", "frequency_response", "linear_damper", "linearize", "model_table", "modes",
    "operating_point", "output_names", "ride_rates", "stiffness_matrix",
]
