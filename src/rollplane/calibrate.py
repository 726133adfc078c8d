"""Calibration of a vehicle against measured runs, and the comparison of model and measurement.

:func:`compare` drives the model with the inputs of one or more measured runs
(:mod:`rollplane.measured`) and reports, per measured channel, the RMS and peak error and the
correlation of model and measurement. :func:`calibrate` fits chosen parameters of the vehicle --
any numeric vehicle-file field by its TOML path, or ``zeta_c`` and ``rho`` of a bilinear damper on
both struts (MODEL.md 3.3), per axle on the full vehicle (``front.zeta_c``;
:mod:`rollplane.calibration_params`), and optionally the time offset ``delay`` of the measured
outputs -- to the runs by bounded nonlinear least squares (:func:`scipy.optimize.least_squares`,
a robust ``loss`` if asked), and reports what the data can and cannot determine:

* residual of run ``r``, channel ``c``, sample ``i``: ``(y_model - y_measured) / sigma_rc``, the
  model output interpolated linearly onto the measured sample times; ``sigma_rc`` the channel's
  noise (given, or estimated from the data) or, by default, :data:`RANGE_FRACTION` of its range;
* covariance of the estimate ``s^2 (J^T J)^-1`` with ``J`` the Jacobian of the weighted
  residuals at the solution (central differences) and ``s^2`` the residual variance
  ``sum r^2 / (m - n)``; 95 % confidence intervals with Student's t at ``m - n`` degrees of
  freedom; the correlation matrix from the covariance;
* a parameter is *not identifiable* when its correlation with another exceeds
  :data:`CORRELATION_LIMIT` in magnitude, its interval is wider than :data:`RELATIVE_CI_LIMIT`
  of its value, or the data carry no information on it (a zero direction of ``J``).

The fitted vehicle is the vehicle file with the fitted values written in (SI numbers); a fitted
bilinear damper becomes the damper ``calibrated`` of both struts (of its axle on a full vehicle).
See docs/calibration.md.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

# the parameters' names, the fitted file and its writer, under their historical module
from .calibration_params import (CALIBRATED_DAMPER, CalibrationError,  # noqa: F401
                                 FitParameter, fitted_vehicle_data, held_damper_values,
                                 load_vehicle_data, parse_parameters, vehicle_from_data,
                                 vehicle_toml)
from .measured import (DEFAULT_RTOL, MeasuredRunError, channel_metrics, check_model, load_runs,
                       predictions_at, run_delay, run_summary, simulate_runs)
from .results import SimulationError
from .vehicle import VehicleError

CONFIDENCE = 0.95             # level of the reported intervals
CORRELATION_LIMIT = 0.95      # |correlation| above this: the data cannot separate the two
RELATIVE_CI_LIMIT = 0.5       # interval width / |value| above this: not determined
RANGE_FRACTION = 0.01         # default channel weight: 1 / (this fraction of its range)
DIFF_STEP = 1e-4              # finite-difference step, as a fraction of the bound range
DEFAULT_MAX_NFEV = 200        # model evaluations of the least-squares search
START_INSET = 1e-3            # a start on a bound begins the search this fraction inside
RANK_TOLERANCE = 1e-9         # singular values of J below this x the largest: no information
WEIGHTINGS = ("range", "noise")
LOSSES = ("linear", "soft_l1", "huber", "cauchy", "arctan")   # scipy.optimize.least_squares
DELAY = "delay"               # the fitted time offset of the outputs [s] (--fit-delay)
DEFAULT_DELAY_BOUND = 0.1     # [s]: --fit-delay searches -0.1 s to 0.1 s unless told


@dataclass(frozen=True)
class ParameterEstimate:
    """A fitted value with its uncertainty (module docstring).

    ``std``, ``ci_low`` and ``ci_high`` are None when the data carry no information on the
    parameter. ``identifiable`` is False with the reason in ``note`` when the data cannot
    determine it; ``at_bound`` when the fit stopped on a bound (the interval is then only
    indicative).
    """

    name: str
    unit: str
    value: float
    start: float
    lower: float
    upper: float
    std: float | None
    ci_low: float | None
    ci_high: float | None
    at_bound: bool
    identifiable: bool
    note: str


# --- the model of the measured runs ------------------------------------------------------------

class RunModel:
    """The model driven by the inputs of measured runs, for parameter values.

    Parameters
    ----------
    runs : sequence of MeasuredRun
    vehicle_data : dict
        Parsed vehicle file.
    source : str
        Where the vehicle came from (messages).
    base_values : dict
        Values always applied (start values of the damper pair, fixed parameters).
    preset : {"exact", "paper"}
    rtol : float
        Integrator relative tolerance.
    output_rate : float
        Model output rate [Hz], interpolated onto the measured times.
    """

    def __init__(self, runs, vehicle_data, source, base_values, preset, rtol, output_rate,
                 delay=0.0):
        self.runs = tuple(runs)
        self.delay = delay
        self.vehicle_data = vehicle_data
        self.source = source
        self.base_values = dict(base_values)
        self.preset = preset
        self.rtol = rtol
        self.output_rate = output_rate
        self._cache = {}

    def vehicle(self, values):
        """The :class:`Vehicle` for parameter values ``{name: value}``."""
        merged = {k: v for k, v in {**self.base_values, **values}.items() if k != DELAY}
        return vehicle_from_data(fitted_vehicle_data(self.vehicle_data, merged), self.source)

    def simulate(self, values):
        """``(vehicle, results)``: the vehicle and one :class:`SimulationResult` per run for
        parameter values (CalibrationError if the vehicle is invalid or a run fails)."""
        key = tuple(sorted((k, v) for k, v in values.items() if k != DELAY))
        if key in self._cache:
            return self._cache[key]
        try:
            vehicle = self.vehicle(values)
        except VehicleError as exc:
            raise CalibrationError(f"the vehicle is invalid at {_describe(values)}: {exc}") \
                from None
        try:
            results = simulate_runs(self.runs, vehicle, preset=self.preset, rtol=self.rtol,
                                    output_rate=self.output_rate)
        except SimulationError as exc:
            raise CalibrationError(f"the model failed at {_describe(values)}: {exc}") from None
        if len(self._cache) > 64:
            self._cache.clear()
        self._cache[key] = (vehicle, results)
        return vehicle, results

    def predictions(self, values):
        """``[{channel: model output at the measured times}]`` per run (the model at
        ``t - delay``, the fitted ``delay`` or the one given)."""
        vehicle, results = self.simulate(values)
        delay = values.get(DELAY, self.delay)
        return [predictions_at(run, result, vehicle, delay)
                for run, result in zip(self.runs, results)]


def _describe(values):
    return ", ".join(f"{k} = {v:.6g}" for k, v in values.items()) or "the start values"


def channel_sigmas(runs, weighting="range", noise=None):
    """Weights of the measured channels: ``{(run name, channel): sigma}`` [channel units], and
    the channels left out of the fit, ``{(run name, channel): reason}``.

    A channel without a given noise whose weight would be infinite -- a constant signal (its
    range is zero) or, with ``noise`` weighting, one without noise (e.g. a contact flag) -- is
    left out and reported rather than refused, so that a complete ``timeseries.csv`` can be
    used as it is.

    Parameters
    ----------
    runs : sequence of MeasuredRun
    weighting : {"range", "noise"}
        ``range``: :data:`RANGE_FRACTION` of the channel's peak-to-peak range; ``noise``: the
        noise estimated from the data, ``1.4826 MAD(second difference) / sqrt(6)`` (white noise
        of standard deviation sigma has second differences of variance ``6 sigma^2``; the median
        keeps the signal's own curvature out on densely sampled runs).
    noise : dict, optional
        ``{channel: sigma}`` given by the user; wins over ``weighting``.
    """
    if weighting not in WEIGHTINGS:
        raise CalibrationError(f"weighting must be one of {', '.join(WEIGHTINGS)}, "
                               f"got {weighting!r}")
    noise = dict(noise or {})
    known = {name for run in runs for name in run.channel_names}
    for name, sigma in noise.items():
        if name not in known:
            raise CalibrationError(f"--noise: {name!r} is not a measured channel "
                                   f"({', '.join(sorted(known))})")
        if not (math.isfinite(sigma) and sigma > 0):
            raise CalibrationError(f"--noise: {name}: must be a number > 0, got {sigma!r}")
    out, excluded = {}, {}
    for run in runs:
        for name, values in run.channels.items():
            if name in noise:
                sigma = float(noise[name])
            elif weighting == "range":
                sigma = RANGE_FRACTION * float(np.ptp(values))
            else:
                d2 = np.diff(values, 2)
                sigma = 1.4826 * float(np.median(np.abs(d2 - np.median(d2)))) / math.sqrt(6.0)
            if sigma > 0:
                out[(run.name, name)] = sigma
            else:
                excluded[(run.name, name)] = (
                    f"left out of the fit: {'constant' if np.ptp(values) == 0 else 'no noise'}"
                    f" with weighting {weighting!r} (give --noise {name}=SIGMA to use it)")
    if not out:
        raise CalibrationError("no measured channel has a weight (all constant or noise-free); "
                               "give --noise CHANNEL=SIGMA")
    return out, excluded


# --- calibration --------------------------------------------------------------------------------

@dataclass(frozen=True)
class CalibrationResult:
    """The outcome of :func:`calibrate`.

    Attributes
    ----------
    parameters : tuple of ParameterEstimate
    correlation : ndarray (n, n)
        Correlation of the estimates (NaN where a parameter is undetermined).
    cost : float
        ``1/2 sum r^2`` of the weighted residuals at the solution (as least_squares).
    start_cost : float
        The same at the start values.
    residual_std : float
        ``s``, the RMS weighted residual ``sqrt(sum r^2 / (m - n))`` [-].
    dof : int
        Degrees of freedom ``m - n``.
    runs : tuple of MeasuredRun
    start_results, fitted_results : tuple of SimulationResult
        The model at the start and at the fitted values, per run.
    sigmas : dict
        ``{(run, channel): sigma}`` weights used [channel units].
    excluded : dict
        ``{(run, channel): reason}`` of measured channels left out of the fit.
    vehicle_data : dict
        The fitted vehicle file (:func:`vehicle_toml` writes it).
    converged : bool
    message : str
        The optimizer's message.
    nfev : int
        Model evaluations of the search (each runs every measured run).
    settings : dict
    """

    parameters: tuple
    correlation: np.ndarray
    cost: float
    start_cost: float
    residual_std: float
    dof: int
    runs: tuple
    start_results: tuple
    fitted_results: tuple
    sigmas: dict
    excluded: dict
    vehicle_data: dict
    converged: bool
    message: str
    nfev: int
    settings: dict = field(default_factory=dict)
    start_vehicle: object = None
    start_delay: float = 0.0
    delay: float = 0.0

    @property
    def names(self):
        """Names of the fitted parameters."""
        return tuple(p.name for p in self.parameters)

    @property
    def values(self):
        """``{name: fitted value}``."""
        return {p.name: p.value for p in self.parameters}

    def __getitem__(self, name):
        for p in self.parameters:
            if p.name == name:
                return p
        raise KeyError(f"no fitted parameter {name!r}; fitted: {', '.join(self.names)}")

    @property
    def vehicle(self):
        """The fitted :class:`Vehicle`."""
        return vehicle_from_data(self.vehicle_data, "calibrated")

    @property
    def identifiable(self):
        """True when every fitted parameter is determined by the data."""
        return all(p.identifiable for p in self.parameters)

    def to_pandas(self):
        """The estimates as a DataFrame (one row per parameter)."""
        import pandas as pd

        return pd.DataFrame([vars(p) for p in self.parameters])

    def correlation_frame(self):
        """The correlation matrix as a labelled DataFrame."""
        import pandas as pd

        return pd.DataFrame(self.correlation, index=self.names, columns=self.names)

    def metrics(self, which="fitted"):
        """Per-channel error metrics (:func:`channel_metrics`) at ``start`` or ``fitted``."""
        return [row for run, predicted in zip(self.runs, self.predictions(which))
                for row in channel_metrics(run, predicted)]

    def predictions(self, which="fitted"):
        """``[{channel: model at the measured times}]`` per run, at ``start`` or ``fitted``."""
        if which == "fitted":
            results, vehicle, delay = self.fitted_results, self.vehicle, self.delay
        else:
            results, vehicle, delay = self.start_results, self.start_vehicle, self.start_delay
        return [predictions_at(run, result, vehicle, delay)
                for run, result in zip(self.runs, results)]

    def residuals_frame(self):
        """Long table of the fitted channels: run, t, channel, measured, model at the start and
        fitted values, residual (model - measured) and weighted residual."""
        import pandas as pd

        frames = []
        for run, before, after in zip(self.runs, self.predictions("start"),
                                      self.predictions("fitted")):
            for name, measured in run.channels.items():
                if (run.name, name) not in self.sigmas:
                    continue   # left out of the fit
                frames.append(pd.DataFrame({
                    "run": run.name, "t": run.time, "channel": name, "measured": measured,
                    "model_start": before[name], "model_fitted": after[name],
                    "residual": after[name] - measured,
                    "weighted_residual": (after[name] - measured) / self.sigmas[(run.name,
                                                                                  name)]}))
        return pd.concat(frames, ignore_index=True)

    def to_dict(self):
        """Plain data of the result (``calibration.json``; undetermined numbers are None)."""
        def num(value):
            return None if value is None or not math.isfinite(value) else float(value)

        corr = [[num(v) for v in row] for row in self.correlation]
        units = {(run.name, c): run.unit(c) for run in self.runs for c in run.channel_names}
        return {
            "parameters": {p.name: {"value": p.value, "start": p.start, "ci_low": num(p.ci_low),
                                    "ci_high": num(p.ci_high), "std": num(p.std),
                                    "lower": p.lower, "upper": p.upper, "unit": p.unit,
                                    "at_bound": p.at_bound, "identifiable": p.identifiable,
                                    "note": p.note} for p in self.parameters},
            "correlation": {"names": list(self.names), "matrix": corr},
            "cost": self.cost, "start_cost": self.start_cost,
            "residual_std": self.residual_std, "dof": self.dof,
            "confidence": CONFIDENCE, "converged": self.converged, "message": self.message,
            "nfev": self.nfev, "identifiable": self.identifiable,
            "limits": {"correlation": CORRELATION_LIMIT, "relative_ci_width": RELATIVE_CI_LIMIT},
            "weights": [{"run": r, "channel": c, "sigma": s, "unit": units[(r, c)]}
                        for (r, c), s in self.sigmas.items()],
            "excluded_channels": [{"run": r, "channel": c, "reason": why}
                                  for (r, c), why in self.excluded.items()],
            "metrics": {"start": self.metrics("start"), "fitted": self.metrics("fitted")},
            "settings": self.settings,
        }


def calibrate(measured, params, vehicle=None, *, preset="exact", weighting="range", noise=None,
              rtol=DEFAULT_RTOL, output_rate=1000.0, max_nfev=DEFAULT_MAX_NFEV, loss="linear",
              delay=0.0, fit_delay=None):
    """Fit vehicle parameters to measured runs by bounded nonlinear least squares.

    Parameters
    ----------
    measured : MeasuredRun, path, or a sequence of them
        The runs fitted together (:mod:`rollplane.measured`), all of one model.
    params : str or dict
        Fitted parameters, ``"zeta_c=0.05:0.6,rho=1:6,sprung.roll_inertia=150:400"``;
        on a full vehicle also per axle, ``"front.zeta_c=0.05:0.6,rear.zeta_c=0.05:0.6"``
        (:func:`parse_parameters`; SI units).
    vehicle : str or Path, optional
        Vehicle file (default: the built-in vehicle of the runs' model): the start values and
        everything not fitted.
    preset : {"exact", "paper"}
    weighting : {"range", "noise"}
        Channel weights without a ``noise`` entry (:func:`channel_sigmas`).
    noise : dict, optional
        ``{channel: sigma}`` [channel units].
    rtol : float
        Integrator relative tolerance (tight, so that finite differences are smooth).
    output_rate : float
        Model output rate [Hz].
    max_nfev : int
        Largest number of model evaluations of the search.
    loss : {"linear", "soft_l1", "huber", "cauchy", "arctan"}
        The loss of :func:`scipy.optimize.least_squares` (``f_scale`` 1: a weighted residual
        beyond one sigma counts less than its square); the intervals assume ``linear``.
    delay : float
        Time by which the measured outputs lag the inputs [s] (held unless fitted).
    fit_delay : None, True or (lower, upper)
        Fit the delay too (the parameter ``delay`` [s]), within +-:data:`DEFAULT_DELAY_BOUND`
        or the bounds given, starting from the delay estimated at the start values.

    Returns
    -------
    CalibrationResult
    """
    from scipy import optimize, stats

    if loss not in LOSSES:
        raise CalibrationError(f"--loss: must be one of {', '.join(LOSSES)}, got {loss!r}")
    runs = load_runs(measured)
    model_name = runs[0].model
    data, source = load_vehicle_data(vehicle, model_name)
    try:
        base_vehicle = vehicle_from_data(data, source)
    except VehicleError as exc:
        raise VehicleError(f"vehicle file {source}: {exc}") from None
    try:
        check_model(runs, base_vehicle)
    except MeasuredRunError as exc:
        raise CalibrationError(str(exc)) from None
    parameters, fixed = parse_parameters(params, data, base_vehicle)
    sigmas, excluded = channel_sigmas(runs, weighting, noise)
    base = dict(fixed)
    base.update(held_damper_values([p.name for p in parameters] + list(fixed), base_vehicle))
    model = RunModel(runs, data, source, base, preset, rtol, output_rate, delay)
    _check_bounds_valid(model, parameters)
    estimated = _estimated_delays(model, {p.name: p.start for p in parameters})
    if fit_delay is not None and fit_delay is not False:
        parameters = parameters + (_delay_parameter(fit_delay, estimated, delay),)
    names = [p.name for p in parameters]
    lower = np.array([p.lower for p in parameters])
    upper = np.array([p.upper for p in parameters])
    span = upper - lower
    start = np.array([p.start for p in parameters])

    def values_of(u):
        return dict(zip(names, (lower + u * span).tolist()))

    def residuals(u):
        out = []
        for run, predicted in zip(runs, model.predictions(values_of(u))):
            for name, values in run.channels.items():
                if (run.name, name) in sigmas:
                    out.append((predicted[name] - values) / sigmas[(run.name, name)])
        return np.concatenate(out)

    u0 = (start - lower) / span
    r0 = residuals(u0)
    m, n = r0.size, len(names)
    dof = m - n
    if dof <= 0:
        raise CalibrationError(f"{m} measured samples for {n} parameters: measure more")
    # the trust-region reflective method cannot leave a start on a bound (its scaling vanishes
    # there): begin the search a little inside; the start cost stays that of the given start
    u_search = np.clip(u0, START_INSET, 1.0 - START_INSET)
    solution = optimize.least_squares(residuals, u_search, bounds=(0.0, 1.0), method="trf",
                                      diff_step=DIFF_STEP, x_scale=1.0, max_nfev=max_nfev,
                                      loss=loss)
    u = solution.x
    r = residuals(u)
    jac = _central_jacobian(residuals, u, r)
    s2 = float(r @ r) / dof
    cov_u, undetermined = _covariance(jac, s2)
    cov = cov_u * np.outer(span, span)
    std = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    std[undetermined] = np.nan
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(std, std)
    corr[undetermined, :] = np.nan
    corr[:, undetermined] = np.nan
    np.fill_diagonal(corr, 1.0)
    t_value = float(stats.t.ppf(0.5 + CONFIDENCE / 2, dof))
    value = lower + u * span
    estimates = []
    for j, p in enumerate(parameters):
        estimates.append(_estimate(p, value[j], std[j], t_value, corr[j], names, u[j]))
    fitted_values = dict(zip(names, value.tolist()))
    fitted_delay = fitted_values.pop(DELAY, delay)
    start_values = values_of(u0)
    start_delay = start_values.pop(DELAY, delay)
    fitted_data = fitted_vehicle_data(data, {**base, **fitted_values})
    fitted_data["name"] = f"{data['name']} (calibrated)"
    start_vehicle, start_results = model.simulate(start_values)
    _, fitted_results = model.simulate(fitted_values)
    settings = {"vehicle": source, "model": model_name, "preset": preset, "rtol": rtol,
                "output_rate_Hz": output_rate, "weighting": weighting,
                "noise": dict(noise or {}), "max_nfev": max_nfev, "loss": loss,
                "diff_step_fraction_of_range": DIFF_STEP, "fixed": fixed,
                "held": {k: v for k, v in base.items() if k not in fixed},
                "delay_s": {"fitted": fit_delay is not None and fit_delay is not False,
                            "value": fitted_delay, "estimated_at_start": estimated},
                "runs": [run_summary(run) for run in runs], "n_residuals": m}
    return CalibrationResult(
        parameters=tuple(estimates), correlation=corr, cost=0.5 * float(r @ r),
        start_cost=0.5 * float(r0 @ r0), residual_std=math.sqrt(s2), dof=dof, runs=runs,
        start_results=tuple(start_results), fitted_results=tuple(fitted_results), sigmas=sigmas,
        excluded=excluded, vehicle_data=fitted_data, converged=bool(solution.status > 0),
        message=str(solution.message), nfev=int(solution.nfev), settings=settings,
        start_vehicle=start_vehicle, start_delay=start_delay, delay=fitted_delay)


def _estimated_delays(model, start_values):
    """``{run: delay [s]}`` estimated at the start values (:func:`run_delay`)."""
    out = {}
    for run, predicted in zip(model.runs, model.predictions(start_values)):
        out[run.name] = run_delay(channel_metrics(run, predicted))
    return out


def _delay_parameter(fit_delay, estimated, delay):
    if fit_delay is True:
        lower, upper = -DEFAULT_DELAY_BOUND, DEFAULT_DELAY_BOUND
    else:
        try:
            lower, upper = (float(v) for v in fit_delay)
        except (TypeError, ValueError):
            raise CalibrationError(f"--fit-delay: expected lower:upper [s], got "
                                   f"{fit_delay!r}") from None
    if not (math.isfinite(lower) and math.isfinite(upper) and lower < upper):
        raise CalibrationError(f"--fit-delay: bounds must be finite with lower < upper, got "
                               f"{lower:g}:{upper:g}")
    known = [d for d in estimated.values() if d is not None]
    start = float(np.median(known)) + delay if known else delay
    start = min(max(start, lower), upper)
    return FitParameter(DELAY, lower, upper, start, "s")


def _check_bounds_valid(model, parameters):
    """Every bound gives a valid vehicle (the others at their start), checked before the fit."""
    starts = {p.name: p.start for p in parameters}
    for p in parameters:
        for label, bound in (("lower", p.lower), ("upper", p.upper)):
            try:
                model.vehicle({**starts, p.name: bound})
            except VehicleError as exc:
                raise CalibrationError(f"--params: parameter {p.name!r}: the vehicle is invalid "
                                       f"at the {label} bound {bound:g}: {exc}") from None
            except ValueError as exc:   # e.g. a damper parameter that must be > 0
                raise CalibrationError(f"--params: parameter {p.name!r}: invalid at the {label}"
                                       f" bound {bound:g}: {exc}") from None


def _central_jacobian(fun, u, r):
    """Jacobian of ``fun`` at ``u`` by central differences (one-sided at a bound)."""
    jac = np.empty((r.size, u.size))
    for j in range(u.size):
        h = DIFF_STEP
        up, down = u.copy(), u.copy()
        if u[j] + h <= 1.0 and u[j] - h >= 0.0:
            up[j] += h
            down[j] -= h
            jac[:, j] = (fun(up) - fun(down)) / (2 * h)
        elif u[j] + h <= 1.0:
            up[j] += h
            jac[:, j] = (fun(up) - r) / h
        else:
            down[j] -= h
            jac[:, j] = (r - fun(down)) / h
    return jac


def _covariance(jac, s2):
    """``s^2 (J^T J)^-1`` by the SVD of J, and which parameters the data do not determine."""
    _, sv, vt = np.linalg.svd(jac, full_matrices=False)
    keep = sv > RANK_TOLERANCE * (sv[0] if sv.size and sv[0] > 0 else 1.0)
    inv = np.zeros_like(sv)
    inv[keep] = 1.0 / sv[keep] ** 2
    cov = s2 * (vt.T * inv) @ vt
    undetermined = np.zeros(jac.shape[1], dtype=bool)
    for k in np.flatnonzero(~keep):
        undetermined |= np.abs(vt[k]) > 1e-3
    return cov, undetermined


def _estimate(p, value, std, t_value, corr_row, names, u):
    at_bound = bool(u <= 1e-6 or u >= 1.0 - 1e-6)
    notes = []
    if not math.isfinite(std):
        ci_low = ci_high = std_out = None
        notes.append("the data carry no information on it")
    else:
        std_out = float(std)
        ci_low, ci_high = float(value - t_value * std), float(value + t_value * std)
        width = (ci_high - ci_low) / abs(value) if value != 0 else math.inf
        if ci_high - ci_low > p.upper - p.lower:
            notes.append("the data carry almost no information on it (its interval is wider "
                         "than the bounds)")
        elif width > RELATIVE_CI_LIMIT:
            notes.append(f"interval {100 * width:.0f} % of the value wide "
                         f"(limit {100 * RELATIVE_CI_LIMIT:.0f} %)")
    for other, c in zip(names, corr_row):
        if other != p.name and math.isfinite(c) and abs(c) > CORRELATION_LIMIT:
            notes.append(f"correlation {c:+.3f} with {other}: the data cannot separate them")
    identifiable = not notes
    if at_bound:
        notes.append("stopped at a bound (interval indicative only)")
    return ParameterEstimate(p.name, p.unit, float(value), p.start, p.lower, p.upper, std_out,
                             ci_low, ci_high, at_bound, identifiable, "; ".join(notes))


def parse_noise(text):
    """``{channel: sigma}`` from ``"roll_deg=0.02,z_s_ddot=0.1"`` (``--noise``)."""
    out = {}
    for part in (text or "").split(","):
        part = part.strip()
        if not part:
            continue
        name, sep, value = part.partition("=")
        try:
            sigma = float(value)
        except ValueError:
            sigma = None
        if not sep or sigma is None:
            raise CalibrationError(f"--noise: expected channel=sigma, got {part!r}")
        out[name.strip()] = sigma
    return out

