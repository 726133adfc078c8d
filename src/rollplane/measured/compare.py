"""The model against measured runs: driven by their inputs, compared channel by channel."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..results import signed_peak
from .run import DEFAULT_RTOL, MeasuredRun, MeasuredRunError, run_summary
from .signals import estimate_delay, lowpass


def predictions_at(run, result, vehicle=None, delay=0.0):
    """The model outputs of ``result`` at the sample times of ``run``, per measured channel.

    Parameters
    ----------
    run : MeasuredRun
    result : SimulationResult
    vehicle : Vehicle or FullVehicle, optional
        The vehicle of ``result``: needed for accelerometers at body points
        (:func:`rollplane.measures.chassis_point_motion`).
    delay : float
        Time by which the measured outputs lag the inputs [s]: the model at ``t - delay``.

    A channel filtered on reading (``run.info["filters_Hz"]``) is predicted through the same
    zero-phase filter.
    """
    t = result.time
    at = run.model_time - delay
    filters = run.info.get("filters_Hz", {})
    out = {}
    for name in run.channel_names:
        if name in run.points:
            if vehicle is None:
                raise MeasuredRunError(f"run {run.name}: channel {name!r} is an accelerometer at "
                                       "a body point: its prediction needs the vehicle")
            from ..measures import chassis_point_motion

            values = chassis_point_motion(result, vehicle, run.points[name])["z_ddot"]
        else:
            values = result[name]
        predicted = np.interp(at, t, values)
        if name in filters:
            predicted = lowpass(predicted, filters[name], 1.0 / float(np.median(np.diff(
                run.time))), f"run {run.name}: channel {name!r}")
        out[name] = predicted
    return out


def channel_metrics(run, predicted):
    """Error metrics of each measured channel of ``run`` against ``predicted`` (same times).

    Returns a list of dicts: ``run``, ``channel``, ``unit``, ``rms_error`` (model minus
    measurement), ``peak_error`` (largest magnitude of the difference, signed), ``nrms_error``
    (RMS error over the measured range), ``correlation`` (Pearson; None for a constant
    signal), ``measured_peak``, ``model_peak`` (signed peaks), ``n_samples``, ``lag_s`` (the time
    by which the measurement lags the model, :func:`~rollplane.measured.estimate_delay`; None for
    a constant signal).
    """
    rows = []
    grid = np.linspace(0.0, run.duration, run.time.size)
    for name, measured in run.channels.items():
        model_values = predicted[name]
        error = model_values - measured
        span = float(np.ptp(measured))
        if np.std(measured) > 0 and np.std(model_values) > 0:
            correlation = float(np.corrcoef(measured, model_values)[0, 1])
        else:
            correlation = None
        lag = estimate_delay(grid, np.interp(grid, run.model_time, measured),
                             np.interp(grid, run.model_time, model_values))
        rows.append({"run": run.name, "channel": name, "unit": run.unit(name),
                     "rms_error": float(np.sqrt(np.mean(error ** 2))),
                     "peak_error": signed_peak(error),
                     "nrms_error": float(np.sqrt(np.mean(error ** 2))) / span if span > 0
                     else None,
                     "correlation": correlation, "measured_peak": signed_peak(measured),
                     "model_peak": signed_peak(model_values), "n_samples": int(measured.size),
                     "lag_s": lag})
    return rows


def run_delay(metrics):
    """The time offset of a run's outputs [s]: the median lag of its channels (None if none)."""
    lags = [row["lag_s"] for row in metrics if row.get("lag_s") is not None]
    return float(np.median(lags)) if lags else None


@dataclass(frozen=True)
class Comparison:
    """The model against measured runs (:func:`compare`).

    Attributes
    ----------
    runs : tuple of MeasuredRun
    results : tuple of SimulationResult
        The model runs driven by each run's inputs.
    metrics : list of dict
        Per run and channel (:func:`channel_metrics`).
    settings : dict
        Including ``delays_s``: the estimated time offset of each run's outputs.
    vehicle : Vehicle or FullVehicle, optional
    """

    runs: tuple
    results: tuple
    metrics: list
    settings: dict = field(default_factory=dict)
    vehicle: object = None

    def predictions(self):
        """``[{channel: model at the measured times}]`` per run."""
        return [predictions_at(r, s, self.vehicle) for r, s in zip(self.runs, self.results)]

    def to_pandas(self):
        """The metrics as a DataFrame (one row per run and channel)."""
        import pandas as pd

        return pd.DataFrame(self.metrics)


def load_runs(measured, **read_options):
    """A tuple of :class:`MeasuredRun` from a run, a path, or a sequence of them (unique names).

    ``read_options`` go to :func:`rollplane.measured.read_measured` for the paths.
    """
    from . import read_measured

    items = [measured] if isinstance(measured, (str, MeasuredRun)) or hasattr(measured,
                                                                              "__fspath__") \
        else list(measured)
    if not items:
        raise MeasuredRunError("no measured run given")
    runs = [item if isinstance(item, MeasuredRun) else read_measured(item, **read_options)
            for item in items]
    names = [run.name for run in runs]
    out = []
    for i, run in enumerate(runs):
        if names.count(run.name) > 1:
            run = run.with_changes(name=f"{run.name}_{i + 1}")
        out.append(run)
    return tuple(out)


def check_model(runs, vehicle):
    """Refuse runs of another model than the vehicle's (one line naming the run)."""
    for run in runs:
        if run.model != vehicle.model:
            what = {"half": "a roll-plane half-car", "full": "a full vehicle"}
            raise MeasuredRunError(
                f"run {run.name} ({run.source}) is a run of {what.get(run.model, run.model)}, "
                f"the vehicle is {what.get(vehicle.model, vehicle.model)} (read the run with "
                f"model={vehicle.model!r}, or use --model {run.model})")


def simulate_runs(runs, vehicle, *, preset="exact", rtol=DEFAULT_RTOL, output_rate=1000.0):
    """The model driven by the inputs of each run: one :class:`SimulationResult` per run.

    Parameters
    ----------
    runs : sequence of MeasuredRun
    vehicle : Vehicle or FullVehicle
    preset : {"exact", "paper"}
    rtol : float
        Integrator relative tolerance.
    output_rate : float
        Model output rate [Hz] (interpolated linearly onto the measured times).

    Raises
    ------
    SimulationError
        A run that does not complete, naming the run, the time and the cause.
    """
    from ..results import SimulationError
    from ..solve import simulate

    check_model(runs, vehicle)
    results = []
    for run in runs:
        options = run.simulate_options()
        # one output step past the last sample so that every measured time is covered
        options["duration"] += 1.0 / output_rate
        result = simulate(vehicle, preset=preset, rtol=rtol, output_rate=output_rate, **options)
        if not result.ok:
            raise SimulationError(f"run {run.name}: {result.message}")
        results.append(result)
    return results


def compare(measured, vehicle=None, *, preset="exact", rtol=DEFAULT_RTOL, output_rate=1000.0,
            delay=0.0):
    """Drive the model with the inputs of measured runs and measure its error per channel.

    Parameters
    ----------
    measured : MeasuredRun, path, or a sequence of them
    vehicle : Vehicle, FullVehicle, str or Path, optional
        The vehicle or its file (default: the built-in vehicle of the runs' model).
    preset : {"exact", "paper"}
    rtol : float
        Integrator relative tolerance.
    output_rate : float
        Model output rate [Hz] (interpolated linearly onto the measured times).
    delay : float
        Time by which the measured outputs lag the inputs [s] (the model is compared at
        ``t - delay``); the delay each run shows is estimated and reported either way.

    Returns
    -------
    Comparison
    """
    from ..vehicle import load_vehicle

    runs = load_runs(measured)
    if vehicle is None or not hasattr(vehicle, "model"):
        vehicle = load_vehicle(vehicle, model=None if vehicle is not None else runs[0].model)
    results = simulate_runs(runs, vehicle, preset=preset, rtol=rtol, output_rate=output_rate)
    metrics, delays = [], {}
    for run, result in zip(runs, results):
        rows = channel_metrics(run, predictions_at(run, result, vehicle, delay))
        metrics.extend(rows)
        delays[run.name] = run_delay(rows)
    damper = getattr(vehicle, "damper", None) or {a.name: a.damper for a in vehicle.axles}
    settings = {"vehicle": vehicle.source, "vehicle_name": vehicle.name, "model": vehicle.model,
                "preset": preset, "damper": damper, "rtol": rtol, "output_rate_Hz": output_rate,
                "delay_s": delay, "estimated_delays_s": delays,
                "runs": [run_summary(r) for r in runs]}
    return Comparison(runs, tuple(results), metrics, settings, vehicle)
