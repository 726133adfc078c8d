"""Signal processing of measured runs: resampling, zero-phase filters, start trim, time offset.

* Channels at different rates (an MDF file's channel groups) are resampled linearly onto one
  uniform time grid at the model's output rate, over the span all of them cover.
* A zero-phase Butterworth low-pass filter (:func:`scipy.signal.butter`, applied forward and
  backward by :func:`scipy.signal.sosfiltfilt`, so that it delays nothing) per channel: ISO 7401
  and FMVSS 126 prescribe such filters for their analyses. The comparison applies the same
  filter to the model's prediction of the channel, so that both are seen through one filter.
* The start trimmed to rest: ``start`` [s of file time], or ``"auto"``: the last moment before
  any input leaves its initial level by more than :data:`REST_FRACTION` of its range, less
  :data:`PRE_ROLL`. The inputs are taken relative to their value at the new start (the model
  starts at rest in static equilibrium with its inputs at zero).
* The time offset between a file's inputs and outputs: the lag that maximizes the
  cross-correlation of a measured channel with the model's prediction of it
  (:func:`estimate_delay`), positive when the measurement lags the model.
"""
from __future__ import annotations

import math

import numpy as np

from .run import MeasuredRunError

FILTER_ORDER = 4             # Butterworth order of --filter (a 2nd-order section pair, each way)
REST_FRACTION = 0.02         # an input has left rest when it moves by this fraction of its range
REST_SAMPLES = 20            # the initial level: the median of the first samples
PRE_ROLL = 0.1               # [s] kept before the first movement by start = "auto"
UNIFORM_TOLERANCE = 1e-6     # relative spread of the time step of a uniformly sampled run
MAX_DELAY_FRACTION = 0.1     # the delay searched: up to this fraction of the run's duration


def common_time(series, rate, where):
    """One time base for ``{signal: (time, values)}``: the shared one, or a uniform grid.

    Returns ``(time, {signal: values}, resampled)``; ``resampled`` is False when every signal
    already has the same sample times.
    """
    items = list(series.items())
    first = items[0][1][0]
    if all(t is first or (t.shape == first.shape and np.array_equal(t, first))
           for _, (t, _) in items):
        return first, {k: v for k, (_, v) in items}, False
    start = max(float(t[0]) for _, (t, _) in items)
    end = min(float(t[-1]) for _, (t, _) in items)
    if not end > start:
        spans = ", ".join(f"{k} {t[0]:.6g}-{t[-1]:.6g} s" for k, (t, _) in items)
        raise MeasuredRunError(f"{where}: the mapped channels do not overlap in time ({spans})")
    n = int(math.floor((end - start) * rate + 1e-9)) + 1
    grid = start + np.arange(n) / rate
    return grid, {k: np.interp(grid, t, v) for k, (t, v) in items}, True


def sample_rate(time, where):
    """The rate of uniformly sampled times [Hz] (MeasuredRunError if they are not uniform)."""
    steps = np.diff(time)
    step = float(np.median(steps))
    if np.max(np.abs(steps - step)) > UNIFORM_TOLERANCE * step + 1e-12:
        raise MeasuredRunError(f"{where}: a filter needs uniformly sampled channels (the time "
                               "step varies); resample the file or drop the filter")
    return 1.0 / step


def lowpass(values, cutoff, rate, what, order=FILTER_ORDER):
    """Zero-phase Butterworth low-pass of ``values`` sampled at ``rate`` [Hz], cut-off [Hz]."""
    from scipy import signal

    if not 0 < cutoff < 0.5 * rate:
        raise MeasuredRunError(f"{what}: filter cut-off {cutoff:g} Hz must be below half the "
                               f"sample rate ({0.5 * rate:g} Hz)")
    sos = signal.butter(order, cutoff, btype="low", fs=rate, output="sos")
    values = np.asarray(values, dtype=float)
    pad = min(3 * (2 * len(sos) + 1), values.size - 1)
    return signal.sosfiltfilt(sos, values, padlen=pad)


def rest_start(time, inputs, levels=()):
    """The start of ``start = "auto"`` [s of file time] (module docstring); the inputs named
    in ``levels`` (a steering run's speed ``u``) do not count as movement."""
    first_move = time[-1]
    for name, values in inputs.items():
        if name in levels:
            continue
        level = float(np.median(values[:REST_SAMPLES]))
        span = float(np.ptp(values))
        if span == 0.0:
            continue
        moved = np.flatnonzero(np.abs(values - level) > REST_FRACTION * span)
        if moved.size:
            first_move = min(first_move, float(time[moved[0]]))
    return max(float(time[0]), first_move - PRE_ROLL)


def trim_start(time, inputs, outputs, start, where, levels=()):
    """The run from ``start`` [s] on, inputs relative to their value there, except those named
    in ``levels`` (the model module's ``LEVEL_INPUTS``: a speed), kept as measured.

    Returns ``(time, inputs, outputs, start)``.
    """
    if start == "auto":
        start = rest_start(time, inputs, levels)
    start = float(start)
    if not time[0] <= start < time[-1]:
        raise MeasuredRunError(f"{where}: start {start:g} s lies outside the run "
                               f"({time[0]:.6g}-{time[-1]:.6g} s)")
    keep = time >= start - 1e-12
    time = time[keep]
    inputs = {k: v[keep] if k in levels else v[keep] - v[keep][0] for k, v in inputs.items()}
    outputs = {k: v[keep] for k, v in outputs.items()}
    return time, inputs, outputs, start


def estimate_delay(t, measured, predicted, max_lag=None):
    """The time by which ``measured`` lags ``predicted`` [s] (both on uniform times ``t``).

    The lag that maximizes their cross-correlation (means removed), refined by a parabola
    through the peak and its neighbours; searched within ``max_lag`` [s] (default
    :data:`MAX_DELAY_FRACTION` of the duration). None for a constant signal.
    """
    dt = float(np.median(np.diff(t)))
    a = np.asarray(measured, dtype=float) - np.mean(measured)
    b = np.asarray(predicted, dtype=float) - np.mean(predicted)
    if not (np.std(a) > 0 and np.std(b) > 0):
        return None
    n = a.size
    max_lag = MAX_DELAY_FRACTION * (t[-1] - t[0]) if max_lag is None else max_lag
    k_max = max(1, min(n - 2, int(round(max_lag / dt))))
    from scipy import signal

    corr = signal.correlate(a, b, mode="full", method="fft")
    lags = np.arange(-(n - 1), n)
    window = np.abs(lags) <= k_max
    corr, lags = corr[window], lags[window]
    i = int(np.argmax(corr))
    shift = float(lags[i])
    if 0 < i < corr.size - 1:
        y0, y1, y2 = corr[i - 1], corr[i], corr[i + 1]
        denom = y0 - 2 * y1 + y2
        if denom < 0:
            shift += 0.5 * (y0 - y2) / denom
    return shift * dt
