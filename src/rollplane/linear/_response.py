"""Frequency responses from the road (per-wheel patterns, the full vehicle's wheelbase delay)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._state_space import _as_linear_model
from ._tables import DEFAULT_SPEED, ZERO_RESPONSE, _index


@dataclass(frozen=True)
class FrequencyResponse:
    """Frequency responses of outputs to road displacement patterns.

    Attributes
    ----------
    frequency : ndarray
        Frequencies [Hz].
    values : ndarray (n_f, n_outputs, n_excitations), complex
        Output per unit road displacement [output unit / m]; responses below
        :data:`ZERO_RESPONSE` of the output's largest one are exactly 0 (zero by symmetry).
    output_names, output_units : tuple of str
    excitations : tuple of str
        Names of the model's excitations (:data:`EXCITATIONS`; a full vehicle's in
        :data:`MODEL_TABLES`).
    speed : float or None
        Forward speed [m/s] of a full vehicle's wheelbase delay (None for the half-car).
    """

    frequency: np.ndarray
    values: np.ndarray
    output_names: tuple
    output_units: tuple
    excitations: tuple
    speed: float | None = None

    def response(self, output, excitation):
        """Complex response of one output to one excitation over frequency."""
        return self.values[:, _index(self.output_names, output, "output"),
                           _index(self.excitations, excitation, "excitation")]

    def magnitude(self, output, excitation):
        """``|H|`` [output unit / m]."""
        return np.abs(self.response(output, excitation))

    def phase_deg(self, output, excitation):
        """Phase [deg], unwrapped along frequency and shifted by whole turns so that its value at
        the lowest frequency lies in (-180, 180]; 0 where the response is zero."""
        value = self.response(output, excitation)
        if not np.any(value != 0):
            return np.zeros(value.size)
        phase = np.unwrap(np.angle(value))
        phase -= 2.0 * math.pi * math.ceil((phase[0] - math.pi) / (2.0 * math.pi))
        return np.degrees(np.where(value != 0, phase, 0.0))

    def is_zero(self, output, excitation):
        """True when the response is zero at every frequency (e.g. by symmetry)."""
        return not np.any(self.response(output, excitation) != 0)

    def to_frame(self):
        """A DataFrame: ``f_Hz``, then ``<output>_<excitation>_mag`` and ``..._phase_deg``."""
        import pandas as pd

        columns = {"f_Hz": self.frequency}
        for output in self.output_names:
            for excitation in self.excitations:
                columns[f"{output}_{excitation}_mag"] = self.magnitude(output, excitation)
                columns[f"{output}_{excitation}_phase_deg"] = self.phase_deg(output, excitation)
        frame = pd.DataFrame(columns)
        frame.attrs["units"] = {f"{o}_{e}_mag": f"{u}/m" for o, u in
                                zip(self.output_names, self.output_units)
                                for e in self.excitations}
        return frame

    def to_csv(self, path):
        """Write :meth:`to_frame` as CSV (atomically)."""
        from ..results import write_atomic

        frame = self.to_frame()
        write_atomic(path, lambda handle: frame.to_csv(handle, index=False, float_format="%.10g"))


def frequency_grid(fmin=0.1, fmax=30.0, points=400):
    """Logarithmically spaced frequencies [Hz] from ``fmin`` to ``fmax`` (both > 0)."""
    for name, value in (("fmin", fmin), ("fmax", fmax)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a finite frequency > 0 [Hz], got {value!r}")
    if not fmax > fmin:
        raise ValueError(f"fmax ({fmax} Hz) must be above fmin ({fmin} Hz)")
    if not (isinstance(points, int) and points >= 2):
        raise ValueError(f"points must be an integer >= 2, got {points!r}")
    return np.geomspace(fmin, fmax, points)


def frequency_response(system=None, frequencies=None, *, excitations=None, speed=None,
                       **options):
    """Frequency responses from the road inputs to the model's outputs.

    Parameters
    ----------
    system : LinearModel or Vehicle or FullVehicle, optional
        A linear model, or a vehicle (default: the built-in half-car) linearized with
        ``options`` (those of :func:`linearize`, e.g. ``preset``, ``damper``, ``outputs``).
    frequencies : array, optional
        Frequencies [Hz] (default: :func:`frequency_grid` ``(0.1, 30, 400)``).
    excitations : sequence of str, optional
        Names of the model's excitations (default: all). Half-car (:data:`EXCITATIONS`):
        ``inphase`` (both roads ``z_0``), ``antiphase`` (left ``+z_0``, right ``-z_0``),
        ``left``, ``right`` (one road ``z_0``, the other still). Full vehicle: the same patterns
        under the front wheels, reaching the rear wheels of the same tracks ``L / V`` later, and
        ``front``, ``rear`` (both wheels of one axle, the other axle still).
    speed : float, optional
        Full vehicle: the forward speed [m/s] of the wheelbase delay (default
        :data:`DEFAULT_SPEED` = 20 m/s). Not for the half-car.

    Returns
    -------
    FrequencyResponse
        Outputs per metre of road displacement amplitude, e.g. ``z_s_ddot`` in (m/s^2)/m. The
        road rate enters with the displacement: ``u = [z_0, j omega z_0]``.
    """
    linear_model = _as_linear_model(system, options)
    f = frequency_grid() if frequencies is None else np.asarray(frequencies, dtype=float)
    names = linear_model.excitation_names if excitations is None else tuple(excitations)
    if not names:
        raise ValueError("excitations: give at least one")
    if linear_model.model == "half":
        if speed is not None:
            raise ValueError("speed applies to a full vehicle's wheelbase delay; the half-car "
                             "has one axle")
    else:
        speed = DEFAULT_SPEED if speed is None else speed
        linear_model.delay(speed)
    for name in names:
        if not isinstance(name, str):
            raise ValueError(f"excitations: names of {', '.join(linear_model.excitation_names)}, "
                             f"got {name!r}")
        linear_model._excitation_patterns(name)
    values = np.stack([linear_model.transfer(f, name, speed=speed) for name in names], axis=-1)
    largest = np.max(np.abs(values), axis=(0, 2), keepdims=True)
    values = np.where(np.abs(values) <= ZERO_RESPONSE * largest, 0.0, values)
    return FrequencyResponse(frequency=f, values=values, output_names=linear_model.output_names,
                             output_units=linear_model.output_units, excitations=names,
                             speed=None if speed is None else float(speed))
