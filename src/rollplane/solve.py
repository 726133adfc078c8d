"""Time integration: a compiled Dormand-Prince 5(4) integrator, single runs and parallel batches.

MODEL.md section 9 asks for error-controlled integration whose peaks converge when the tolerance is
tightened, output at a chosen rate, and no silent NaN. The integrator here is the classical
DOPRI5 of Hairer, Norsett & Wanner (Solving ODEs I, 2nd ed., section II.5, with its stabilized
step-size controller and 4th-order dense output), compiled with Numba together with the model so
that the right-hand side is an ordinary inlined call. Output samples are produced from the dense
output at exactly the requested times and every measure is evaluated there from the model's own
equations (accelerations included).

Why not CyRK's ``nbsolve_ivp``: see ``docs/performance.md`` (measured by ``benchmarks/run.py``).

``integrate`` works on one parameter vector; ``integrate_batch`` runs many in parallel over the
machine's cores (``numba.prange``). A plain SciPy ``solve_ivp`` run of the same model functions,
:func:`integrate_scipy`, is the reference the benchmarks compare against.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange, types
from numba.extending import intrinsic, overload

from . import damper as damper_mod
from . import model
from .inputs import RoundedPulse, RoundedStep
from .results import SimulationResult

# integrator status codes
STATUS_OK = 0
STATUS_NOT_ASSEMBLED = 1
STATUS_NOT_FINITE = 2
STATUS_STEP_UNDERFLOW = 3
STATUS_TOO_MANY_STEPS = 4
STATUS_MESSAGES = {
    STATUS_OK: "ok",
    STATUS_NOT_ASSEMBLED: "the suspension linkage cannot assemble (the wheel travel or roll is "
                          "beyond what the arms can reach)",
    STATUS_NOT_FINITE: "the state became non-finite (the run diverged)",
    STATUS_STEP_UNDERFLOW: "the step size fell below its minimum (stiff or discontinuous dynamics)",
    STATUS_TOO_MANY_STEPS: "too many steps",
}
MAX_STEPS = 5_000_000

# Dormand-Prince 5(4) tableau
C2, C3, C4, C5 = 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0
A21 = 1.0 / 5.0
A31, A32 = 3.0 / 40.0, 9.0 / 40.0
A41, A42, A43 = 44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0
A51, A52, A53, A54 = 19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0
A61, A62, A63, A64, A65 = (9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0,
                           -5103.0 / 18656.0)
A71, A73, A74, A75, A76 = (35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0,
                           11.0 / 84.0)
E1, E3, E4, E5, E6, E7 = (71.0 / 57600.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0,
                          22.0 / 525.0, -1.0 / 40.0)
D1, D3, D4, D5, D6, D7 = (-12715105075.0 / 11282082432.0, 87487479700.0 / 32700410799.0,
                          -10690763975.0 / 1880347072.0, 701980252875.0 / 199316789632.0,
                          -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0)
N_STATE = 8
N_STATS = 5


def _unowned(array):
    """A view of ``array`` that Numba does not reference-count (valid while ``array`` lives).

    Numba increments and decrements the reference count of every array it passes to a compiled
    function, an atomic operation; on the right-hand-side path that is dozens of atomics per
    evaluation (more time than the model's arithmetic), and in a parallel batch the threads
    contend for the counters of the shared input tables, which defeats the scaling over cores.
    The integrator therefore hands the model views without an owner (a null ``meminfo``, which
    Numba's counting skips); they view only the integrator's own arguments and scratch buffer,
    which live for the whole call. In plain Python (``NUMBA_DISABLE_JIT=1``) this is the array.
    """
    return array


@intrinsic
def _unowned_view(typingctx, array):
    """Compiled :func:`_unowned`: copy the array structure with a null ``meminfo``."""
    if not isinstance(array, types.Array):
        return None

    def codegen(context, builder, signature, args):
        source = context.make_array(signature.args[0])(context, builder, value=args[0])
        view = context.make_array(signature.return_type)(context, builder)
        context.populate_array(view, data=source.data, shape=source.shape,
                               strides=source.strides, itemsize=source.itemsize, meminfo=None)
        return view._getvalue()

    return array(array), codegen


@overload(_unowned)
def _overload_unowned(array):
    if isinstance(array, types.Array):
        return lambda array: _unowned_view(array)
    return None


@njit(cache=True)
def _record(t, y, p, road, lateral, work, scratch, row, series, k, peaks, tail_sum, tail_start):
    """Evaluate every measure at an output sample; keep its signed peak and tail sum."""
    status = model.evaluate(t, y, p, road, lateral, scratch, work, row)
    if status != model.STATUS_OK:
        return status
    keep_series = series.shape[0] > 0
    in_tail = t >= tail_start
    for j in range(model.N_OUTPUTS):
        value = row[j]
        if abs(value) > abs(peaks[j]):
            peaks[j] = value
        if in_tail:
            tail_sum[j] += value
        if keep_series:
            series[k, j] = value
    return model.STATUS_OK


# scratch layout of the integrator: 7 stages, 5 dense-output coefficients, 5 state vectors,
# the model's work array and an output row
_N_VECTORS = 7 + 5 + 5
_SCRATCH_SIZE = _N_VECTORS * N_STATE + 24 + model.N_OUTPUTS


@njit(cache=True)
def integrate(p, road, lateral, x0, t_end, output_step, rtol, atol, max_step, tail_window,
              series, peaks, tail_mean, stats):
    """Integrate one run from ``x0`` over ``[0, t_end]`` with output every ``output_step``.

    Parameters
    ----------
    p : ndarray
        Model parameter vector (:func:`rollplane.model.parameter_vector`).
    road, lateral : ndarray
        Input tables (:func:`rollplane.model.input_tables`).
    x0 : ndarray (8,)
        Initial state.
    t_end : float
        Duration [s].
    output_step : float
        Output sample spacing [s].
    rtol, atol : float
        Relative and absolute error tolerances of the step control (absolute in SI state units).
    max_step : float
        Largest step [s].
    tail_window : float
        Window at the end of the run over which ``tail_mean`` averages each measure [s].
    series : ndarray (n_samples, N_OUTPUTS) or (0, N_OUTPUTS)
        Output: every measure at every sample, or nothing if it has no rows.
    peaks : ndarray (N_OUTPUTS,)
        Output: the sample of largest magnitude of each measure, signed.
    tail_mean : ndarray (N_OUTPUTS,)
        Output: the mean of each measure over the samples in the tail window.
    stats : ndarray (N_STATS,)
        Output: ``[time reached, right-hand-side evaluations, accepted steps, rejected steps,
        output samples written]``.

    Returns
    -------
    int
        Integrator status (``STATUS_OK`` or the cause of failure; ``stats[0]`` is when it failed).
    """
    scratch = np.empty(_SCRATCH_SIZE)
    # `scratch` is passed as well so that it outlives the call (its view has no owner)
    return _integrate(_unowned(p), _unowned(road), _unowned(lateral), _unowned(x0), t_end,
                      output_step, rtol, atol, max_step, tail_window, _unowned(series),
                      _unowned(peaks), _unowned(tail_mean), _unowned(stats), _unowned(scratch),
                      scratch)


@njit(cache=True)
def _integrate(p, road, lateral, x0, t_end, output_step, rtol, atol, max_step, tail_window,
               series, peaks, tail_mean, stats, buffer, owner):
    """The body of :func:`integrate`, on views without an owner; ``buffer`` is the scratch space
    (``_SCRATCH_SIZE`` values) and ``owner`` the array that owns it (kept alive, unused)."""
    n = N_STATE
    vectors = buffer[:_N_VECTORS * n]
    k1 = vectors[0:n]
    k2 = vectors[n:2 * n]
    k3 = vectors[2 * n:3 * n]
    k4 = vectors[3 * n:4 * n]
    k5 = vectors[4 * n:5 * n]
    k6 = vectors[5 * n:6 * n]
    k7 = vectors[6 * n:7 * n]
    r1 = vectors[7 * n:8 * n]
    r2 = vectors[8 * n:9 * n]
    r3 = vectors[9 * n:10 * n]
    r4 = vectors[10 * n:11 * n]
    r5 = vectors[11 * n:12 * n]
    y = vectors[12 * n:13 * n]
    y1 = vectors[13 * n:14 * n]
    ys = vectors[14 * n:15 * n]
    yd = vectors[15 * n:16 * n]
    sample_xdot = vectors[16 * n:17 * n]   # the state derivative at an output sample (unused)
    work = buffer[_N_VECTORS * n:_N_VECTORS * n + 24]
    row = buffer[_N_VECTORS * n + 24:_N_VECTORS * n + 24 + model.N_OUTPUTS]
    no_row = buffer[:0]   # stage evaluations fill no output row
    for i in range(n):
        y[i] = x0[i]
    for j in range(model.N_OUTPUTS):
        peaks[j] = 0.0
        tail_mean[j] = 0.0
    n_samples = int(math.floor(t_end / output_step + 1e-9)) + 1
    tail_start = t_end - tail_window - 1e-12
    n_tail = 0
    for k in range(n_samples):
        if k * output_step >= tail_start:
            n_tail += 1
    stats[0] = 0.0
    stats[1] = 0.0
    stats[2] = 0.0
    stats[3] = 0.0
    stats[4] = 0.0

    t = 0.0
    status = model.evaluate(t, y, p, road, lateral, k1, work, no_row)
    n_rhs = 1
    if status != model.STATUS_OK:
        return STATUS_NOT_ASSEMBLED
    _record(t, y, p, road, lateral, work, sample_xdot, row, series, 0, peaks, tail_mean,
            tail_start)
    next_sample = 1
    h = min(1e-4, max_step, t_end)
    h_min = 1e-12 * max(1.0, t_end)
    fac_old = 1e-4
    beta = 0.04
    expo1 = 0.2 - beta * 0.75
    n_accepted = 0
    n_rejected = 0
    result = STATUS_OK
    while t < t_end:
        if n_accepted + n_rejected > MAX_STEPS:
            result = STATUS_TOO_MANY_STEPS
            break
        if h < h_min:
            result = STATUS_STEP_UNDERFLOW
            break
        if t + 1.01 * h >= t_end:
            h = t_end - t
        # stages
        for i in range(n):
            ys[i] = y[i] + h * A21 * k1[i]
        s2 = model.evaluate(t + C2 * h, ys, p, road, lateral, k2, work, no_row)
        for i in range(n):
            ys[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i])
        s3 = model.evaluate(t + C3 * h, ys, p, road, lateral, k3, work, no_row)
        for i in range(n):
            ys[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i])
        s4 = model.evaluate(t + C4 * h, ys, p, road, lateral, k4, work, no_row)
        for i in range(n):
            ys[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i])
        s5 = model.evaluate(t + C5 * h, ys, p, road, lateral, k5, work, no_row)
        for i in range(n):
            ys[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i]
                                + A65 * k5[i])
        s6 = model.evaluate(t + h, ys, p, road, lateral, k6, work, no_row)
        for i in range(n):
            y1[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i]
                                + A76 * k6[i])
        s7 = model.evaluate(t + h, y1, p, road, lateral, k7, work, no_row)
        n_rhs += 6
        stage_failed = (s2 | s3 | s4 | s5 | s6 | s7) != model.STATUS_OK
        finite = True
        for i in range(n):
            if not math.isfinite(y1[i]) or not math.isfinite(k7[i]):
                finite = False
        if stage_failed or not finite:
            # a stage left the model's domain: retry with a much smaller step; persisting, fail
            if h <= 1e3 * h_min:
                result = STATUS_NOT_ASSEMBLED if stage_failed else STATUS_NOT_FINITE
                break
            h *= 0.1
            n_rejected += 1
            continue
        # error estimate (RMS norm)
        total = 0.0
        for i in range(n):
            err = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i]
                       + E7 * k7[i])
            scale = atol + rtol * max(abs(y[i]), abs(y1[i]))
            total += (err / scale) ** 2
        error = math.sqrt(total / n)
        fac11 = error ** expo1
        if error <= 1.0:
            fac = fac11 / fac_old ** beta
            fac = max(0.1, min(5.0, fac / 0.9))
            h_new = h / fac
            t_new = t + h
            if next_sample < n_samples and next_sample * output_step <= t_new + 1e-12:
                # dense output coefficients over [t, t + h], only for steps with samples
                for i in range(n):
                    r1[i] = y[i]
                    ydiff = y1[i] - y[i]
                    r2[i] = ydiff
                    bspl = h * k1[i] - ydiff
                    r3[i] = bspl
                    r4[i] = ydiff - h * k7[i] - bspl
                    r5[i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i]
                                 + D6 * k6[i] + D7 * k7[i])
            while next_sample < n_samples and next_sample * output_step <= t_new + 1e-12:
                ts = next_sample * output_step
                theta = (ts - t) / h
                theta1 = 1.0 - theta
                for i in range(n):
                    yd[i] = r1[i] + theta * (r2[i] + theta1 * (r3[i] + theta * (
                        r4[i] + theta1 * r5[i])))
                s = _record(ts, yd, p, road, lateral, work, sample_xdot, row, series,
                            next_sample, peaks, tail_mean, tail_start)
                n_rhs += 1
                if s != model.STATUS_OK:
                    result = STATUS_NOT_ASSEMBLED
                    break
                next_sample += 1
            if result != STATUS_OK:
                break
            for i in range(n):
                y[i] = y1[i]
                k1[i] = k7[i]
            t = t_new
            fac_old = max(error, 1e-4)
            n_accepted += 1
            h = min(h_new, max_step)
        else:
            h = h / min(5.0, fac11 / 0.9)
            n_rejected += 1
    stats[0] = t
    stats[1] = n_rhs
    stats[2] = n_accepted
    stats[3] = n_rejected
    stats[4] = next_sample
    if result == STATUS_OK:
        # samples at t_end that rounding left out
        while next_sample < n_samples:
            _record(next_sample * output_step, y, p, road, lateral, work, sample_xdot, row,
                    series, next_sample, peaks, tail_mean, tail_start)
            next_sample += 1
        stats[4] = next_sample
    if n_tail > 0:
        for j in range(model.N_OUTPUTS):
            tail_mean[j] /= n_tail
    return result


@njit(cache=True, parallel=True)
def integrate_batch(params, road, lateral, x0, t_end, output_step, rtol, atol, max_step,
                    tail_window, series, peaks, tail_mean, stats, status):
    """Integrate many runs in parallel (one parameter vector per row of ``params``).

    Arguments as in :func:`integrate`, with a leading run axis on ``params`` (n, N_PARAMS),
    ``x0`` (n, 8), ``t_end`` (n,), ``series`` (n, n_samples, N_OUTPUTS) or (n, 0, N_OUTPUTS),
    ``peaks``/``tail_mean`` (n, N_OUTPUTS), ``stats`` (n, N_STATS) and ``status`` (n,). All runs share
    the input tables ``road`` and ``lateral``.
    """
    n_runs = params.shape[0]
    for r in prange(n_runs):
        status[r] = integrate(params[r], road, lateral, x0[r], t_end[r], output_step, rtol, atol,
                              max_step, tail_window, series[r], peaks[r], tail_mean[r], stats[r])


def integrate_scipy(p, road, lateral, x0, t_end, output_step, rtol, atol, max_step):
    """Reference path: SciPy ``solve_ivp`` (RK45) on the same model functions.

    With ``NUMBA_DISABLE_JIT=1`` in the environment this is the plain-Python baseline of the
    benchmarks; otherwise it calls the compiled right-hand side from Python.

    Returns
    -------
    series : ndarray (n_samples, N_OUTPUTS)
    n_rhs : int
        Right-hand-side evaluations made by the integrator.
    """
    from scipy.integrate import solve_ivp

    work = np.empty(24)
    empty = np.empty(0)

    def fun(t, x):
        dx = np.empty(N_STATE)
        status = model.evaluate(t, x, p, road, lateral, dx, work, empty)
        if status != model.STATUS_OK:
            raise RuntimeError(f"the linkage cannot assemble at t = {t:.6f} s")
        return dx

    n_samples = int(math.floor(t_end / output_step + 1e-9)) + 1
    t_eval = np.arange(n_samples) * output_step
    solution = solve_ivp(fun, (0.0, t_end), x0, method="RK45", t_eval=t_eval, rtol=rtol,
                         atol=atol, max_step=max_step, first_step=min(1e-4, max_step))
    if not solution.success:
        raise RuntimeError(solution.message)
    series = np.empty((n_samples, model.N_OUTPUTS))
    dx = np.empty(N_STATE)
    for k in range(n_samples):
        model.evaluate(t_eval[k], solution.y[:, k], p, road, lateral, dx, work, series[k])
    return series, int(solution.nfev)


# --- high-level API ------------------------------------------------------------------------------

DEFAULT_OUTPUT_RATE = 1000.0   # [Hz]
DEFAULT_RTOL = 1e-7
DEFAULT_ATOL = 1e-10           # [m, rad, m/s, rad/s]
DEFAULT_MAX_STEP = 1e-2        # [s]; peaks converged (docs/performance.md): the step is
                               # error-controlled, the bound only keeps the stages (at most
                               # 5 ms apart) from stepping over a short input feature
JACKING_WINDOW = 0.5           # [s], STUDIES.md
INPUT_NAMES = ("bump", "pothole", "lateral", "road", "none")
DEFAULT_BUMP_AMPLITUDE = 0.05  # [m], MODEL.md 7
DEFAULT_PULSE_LENGTH = 0.4     # [m]
DEFAULT_A_MAX = 6.0            # [m/s^2]
DEFAULT_SIGMA = 10.0           # [1/s]


@dataclass(frozen=True)
class RunSpec:
    """One prepared run: the compiled model's parameters and inputs, and its description."""

    params: np.ndarray
    road_table: np.ndarray
    lateral_table: np.ndarray
    duration: float
    initial_state: np.ndarray
    metadata: dict


def resolve_damper(vehicle, damper=None, zeta_c=None, rho=None):
    """The vehicle with the requested damper on both struts.

    ``damper`` is None (the vehicle's), a name in ``vehicle.dampers``, a
    :class:`~rollplane.damper.Damper`, or ``"bilinear"`` / ``"linear"`` with ``zeta_c`` and ``rho``
    (``linear`` with ``zeta_c``, ``rho``: the energy-equivalent linear damper of that bilinear one).
    """
    if zeta_c is None and rho is None:
        return vehicle if damper is None else vehicle.with_damper(damper)
    if damper not in ("bilinear", "linear") or zeta_c is None or rho is None:
        raise ValueError("zeta_c and rho go together, with damper='bilinear' (or 'linear' for "
                         "the energy-equivalent linear damper)")
    if damper == "bilinear":
        return vehicle.with_damper(damper_mod.bilinear(zeta_c, rho, vehicle.critical_damping))
    coefficient = damper_mod.equivalent_linear_coefficient(zeta_c, rho, vehicle.critical_damping)
    return vehicle.with_damper(damper_mod.linear(coefficient, label=f"linear_{zeta_c:g}_{rho:g}"))


def resolve_inputs(input, *, amplitude=None, wheel=None, x_d=None, a_max=None, sigma=None,
                   road=None, lateral=None):
    """Turn the input options of :func:`simulate` into ``(road, lateral)`` input objects.

    Options that do not apply to the chosen input are rejected rather than silently ignored.
    """
    pulse_options = {"amplitude": amplitude, "wheel": wheel, "x_d": x_d}
    step_options = {"a_max": a_max, "sigma": sigma}
    if input is not None and input not in INPUT_NAMES:
        raise ValueError(f"input must be one of {INPUT_NAMES}, got {input!r}")
    if input in ("bump", "pothole"):
        if road is not None:
            raise ValueError(f"input={input!r} builds its own road; do not pass road=")
        size = DEFAULT_BUMP_AMPLITUDE if amplitude is None else abs(float(amplitude))
        road = RoundedPulse(amplitude=size if input == "bump" else -size,
                            length=DEFAULT_PULSE_LENGTH if x_d is None else float(x_d),
                            wheel="right" if wheel is None else wheel)
        _reject_unused(step_options, f"input={input!r}", allowed_with=lateral)
    elif input == "lateral":
        _reject_unused(pulse_options, "input='lateral'")
        if lateral is None:
            lateral = RoundedStep(a_max=DEFAULT_A_MAX if a_max is None else float(a_max),
                                  sigma=DEFAULT_SIGMA if sigma is None else float(sigma))
        else:
            _reject_unused(step_options, "a lateral profile")
    else:
        if input == "road" and road is None:
            raise ValueError("input='road' needs road=RoadProfile(...) (or a random road)")
        _reject_unused(pulse_options, f"input={input!r}")
        _reject_unused(step_options, f"input={input!r}")
    return road, lateral


def _reject_unused(options, context, allowed_with=None):
    given = [name for name, value in options.items() if value is not None]
    if given and allowed_with is None:
        raise ValueError(f"{', '.join(given)} do(es) not apply to {context}")


def prepare(vehicle=None, *, preset="exact", input="bump", speed=3.0, amplitude=None,
            wheel=None, x_d=None, a_max=None, sigma=None, damper=None, zeta_c=None, rho=None,
            duration=3.0, road=None, lateral=None, tire_damping=True, initial_state=None,
            statics=None, cache=None):
    """Build the :class:`RunSpec` of one run (the options are those of :func:`simulate`).

    ``cache`` (a dict kept by the caller across calls with the same vehicle, as in
    :func:`simulate_many`) holds the parameter vector of each (damper, preset) combination, so
    that a sweep over speeds and inputs only rewrites the inputs of a copy.
    """
    from .vehicle import Vehicle, load_vehicle

    if vehicle is None:
        vehicle = load_vehicle()
    elif not isinstance(vehicle, Vehicle):
        raise TypeError(f"vehicle must be a Vehicle (see load_vehicle), got {type(vehicle).__name__}")
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be a finite number of seconds > 0, got {duration!r}")
    if not (isinstance(speed, (int, float)) and math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed must be a finite number of m/s > 0, got {speed!r}")
    road_input, lateral_input = resolve_inputs(input, amplitude=amplitude, wheel=wheel, x_d=x_d,
                                               a_max=a_max, sigma=sigma, road=road,
                                               lateral=lateral)
    key = (damper, zeta_c, rho, preset, bool(tire_damping))
    if cache is not None and key in cache:
        vehicle, base = cache[key]
    else:
        vehicle = resolve_damper(vehicle, damper, zeta_c, rho)
        base = model.parameter_vector(vehicle, preset, tire_damping=tire_damping, statics=statics)
        if cache is not None:
            cache[key] = (vehicle, base)
    params = model.set_inputs(base.copy(), road=road_input, lateral=lateral_input,
                              speed=float(speed))
    road_table, lateral_table = model.input_tables(road_input, lateral_input)
    x0 = np.zeros(N_STATE) if initial_state is None else np.asarray(initial_state, dtype=float)
    if x0.shape != (N_STATE,) or not np.all(np.isfinite(x0)):
        raise ValueError("initial_state must be 8 finite values [z_s, phi_s, z_uL, z_uR, rates]")
    metadata = {
        "vehicle": vehicle.name, "preset": preset, "input": input, "speed_m_s": float(speed),
        "damper": vehicle.damper, "duration_s": float(duration), "tire_damping": tire_damping,
        "road": _describe(road_input), "lateral": _describe(lateral_input),
    }
    return RunSpec(params, road_table, lateral_table, float(duration), x0, metadata)


def _describe(obj):
    if obj is None:
        return None
    if isinstance(obj, RoundedPulse):
        return {"type": "rounded_pulse", "amplitude_m": obj.amplitude, "x_d_m": obj.length,
                "wheel": obj.wheel}
    if isinstance(obj, RoundedStep):
        return {"type": "rounded_step", "a_max_m_s2": obj.a_max, "sigma_1_s": obj.sigma}
    return {"type": type(obj).__name__}


def _check_solver_options(output_rate, rtol, atol, max_step):
    for name, value in (("output_rate", output_rate), ("rtol", rtol), ("atol", atol),
                        ("max_step", max_step)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a finite number > 0, got {value!r}")


def simulate(vehicle=None, *, preset="exact", input="bump", speed=3.0, amplitude=None,
             wheel=None, x_d=None, a_max=None, sigma=None, damper=None, zeta_c=None, rho=None,
             duration=3.0, road=None, lateral=None, tire_damping=True, initial_state=None,
             output_rate=DEFAULT_OUTPUT_RATE, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL,
             max_step=DEFAULT_MAX_STEP, method="compiled"):
    """Simulate one run of the roll-plane model from static equilibrium.

    Parameters
    ----------
    vehicle : Vehicle, optional
        Default: the built-in vehicle (:func:`rollplane.load_vehicle`).
    preset : {"exact", "paper"}
        Model preset (MODEL.md 5).
    input : {"bump", "pothole", "lateral", "road", "none"}
        ``bump``/``pothole``: rounded pulse of Eq. 19 (``amplitude`` [m], default 0.05; ``x_d``
        [m], default 0.4; ``wheel`` right/left/both, default right). ``lateral``: rounded step of
        Eq. 20 (``a_max`` [m/s^2], default 6; ``sigma`` [1/s], default 10) or ``lateral=`` a
        :class:`~rollplane.inputs.LateralProfile`. ``road``: ``road=`` a
        :class:`~rollplane.inputs.RoadProfile`. ``none``: free response from ``initial_state``.
    speed : float
        Forward speed [m/s].
    damper : str or Damper, optional
        A damper name of the vehicle (``linear``, ``bilinear_0.2_2``, ...), a Damper, or
        ``"bilinear"`` with ``zeta_c`` [-] and ``rho`` [-].
    duration : float
        Simulated time [s].
    road, lateral : input objects, optional
        Arbitrary road profile / lateral acceleration (combine with any input).
    tire_damping : bool
        Include the tire's vertical damping.
    initial_state : array (8,), optional
        ``[q, q_dot]`` at ``t = 0`` (default: static equilibrium, zeros).
    output_rate : float
        Output samples per second [Hz].
    rtol, atol, max_step : float
        Integrator tolerances and largest step [s].
    method : {"compiled", "scipy"}
        ``scipy`` runs SciPy's ``solve_ivp`` on the same model functions (the reference path).

    Returns
    -------
    SimulationResult
        With ``status`` ``"failed"`` and the time and cause in ``message`` if the run could not
        complete (its signals then stop at the last valid sample; no NaN is returned).
    """
    _check_solver_options(output_rate, rtol, atol, max_step)
    spec = prepare(vehicle, preset=preset, input=input, speed=speed, amplitude=amplitude,
                   wheel=wheel, x_d=x_d, a_max=a_max, sigma=sigma, damper=damper, zeta_c=zeta_c,
                   rho=rho, duration=duration, road=road, lateral=lateral,
                   tire_damping=tire_damping, initial_state=initial_state)
    return run(spec, output_rate=output_rate, rtol=rtol, atol=atol, max_step=max_step,
               method=method)


def run(spec, *, output_rate=DEFAULT_OUTPUT_RATE, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL,
        max_step=DEFAULT_MAX_STEP, method="compiled"):
    """Integrate a prepared :class:`RunSpec` and return its :class:`SimulationResult`."""
    output_step = 1.0 / output_rate
    metadata = dict(spec.metadata, rtol=rtol, atol=atol, max_step_s=max_step,
                    output_rate_Hz=output_rate, method=method)
    if method == "scipy":
        try:
            series, n_rhs = integrate_scipy(spec.params, spec.road_table, spec.lateral_table,
                                            spec.initial_state, spec.duration, output_step, rtol,
                                            atol, max_step)
        except RuntimeError as exc:
            return SimulationResult(np.zeros((0, model.N_OUTPUTS)), "failed", str(exc), metadata)
        return SimulationResult(series, "ok", "ok", metadata, {"rhs_evaluations": n_rhs})
    if method != "compiled":
        raise ValueError(f"method must be 'compiled' or 'scipy', got {method!r}")
    n_samples = int(math.floor(spec.duration / output_step + 1e-9)) + 1
    series = np.zeros((n_samples, model.N_OUTPUTS))
    peaks = np.zeros(model.N_OUTPUTS)
    tail = np.zeros(model.N_OUTPUTS)
    stats = np.zeros(N_STATS)
    status = integrate(spec.params, spec.road_table, spec.lateral_table, spec.initial_state,
                       spec.duration, output_step, rtol, atol, max_step, JACKING_WINDOW, series,
                       peaks, tail, stats)
    return _result(series[:int(stats[4])], status, stats, metadata)


def _result(series, status, stats, metadata):
    info = {"rhs_evaluations": int(stats[1]), "steps": int(stats[2]),
            "rejected_steps": int(stats[3])}
    if status == STATUS_OK:
        return SimulationResult(series, "ok", "ok", metadata, info)
    message = f"run failed at t = {stats[0]:.6f} s: {STATUS_MESSAGES[int(status)]}"
    return SimulationResult(series, "failed", message, metadata, info)


def simulate_many(cases, vehicle=None, *, series=True, output_rate=DEFAULT_OUTPUT_RATE,
                  rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, max_step=DEFAULT_MAX_STEP,
                  progress=False, chunk_size=256):
    """Run many cases in parallel over all cores.

    Parameters
    ----------
    cases : iterable of dict
        Each a set of keyword arguments of :func:`simulate` (``preset``, ``input``, ``speed``,
        ``damper``, ``zeta_c``, ``rho``, ``duration``, ...). Cases with a road profile or a
        lateral profile must share the same one (one batch, one table).
    vehicle : Vehicle, optional
        Default: the built-in vehicle; a case may not change it.
    series : bool
        Keep every sample (a list of :class:`SimulationResult`) or only the peaks (a pandas
        DataFrame, one row per case with ``peak_<signal>``, ``jacking_m``, ``status``, ``message``).
    progress : bool
        Show a progress bar.
    chunk_size : int
        Runs per parallel call (the progress bar advances per chunk).

    Returns
    -------
    list of SimulationResult, or pandas.DataFrame
    """
    from .vehicle import load_vehicle

    _check_solver_options(output_rate, rtol, atol, max_step)
    vehicle = load_vehicle() if vehicle is None else vehicle
    statics = model.static_equilibrium(vehicle)
    cache = {}
    specs = [prepare(vehicle, statics=statics, cache=cache, **case) for case in cases]
    if not specs:
        return [] if series else _peaks_frame([], [], [], [], [])
    road_table = specs[0].road_table
    lateral_table = specs[0].lateral_table
    for spec in specs:
        if not (np.array_equal(spec.road_table, road_table)
                and np.array_equal(spec.lateral_table, lateral_table)):
            raise ValueError("all cases of one batch must share the same road and lateral tables")
    output_step = 1.0 / output_rate
    results, peak_rows, tail_rows, stat_rows, status_rows = [], [], [], [], []
    bar = _progress(len(specs), progress)
    try:
        for start in range(0, len(specs), chunk_size):
            chunk = specs[start:start + chunk_size]
            n = len(chunk)
            params = np.ascontiguousarray(np.stack([s.params for s in chunk]))
            x0 = np.ascontiguousarray(np.stack([s.initial_state for s in chunk]))
            durations = np.array([s.duration for s in chunk])
            n_samples = (int(math.floor(durations.max() / output_step + 1e-9)) + 1) if series else 0
            out = np.zeros((n, n_samples, model.N_OUTPUTS))
            peaks = np.zeros((n, model.N_OUTPUTS))
            tails = np.zeros((n, model.N_OUTPUTS))
            stats = np.zeros((n, N_STATS))
            status = np.zeros(n, dtype=np.int64)
            integrate_batch(params, road_table, lateral_table, x0, durations, output_step, rtol,
                            atol, max_step, JACKING_WINDOW, out, peaks, tails, stats, status)
            for i, spec in enumerate(chunk):
                metadata = dict(spec.metadata, rtol=rtol, atol=atol, max_step_s=max_step,
                                output_rate_Hz=output_rate, method="compiled")
                if series:
                    results.append(_result(out[i, :int(stats[i, 4])], status[i], stats[i],
                                           metadata))
                else:
                    peak_rows.append(peaks[i])
                    tail_rows.append(tails[i])
                    stat_rows.append(stats[i])
                    status_rows.append((int(status[i]), metadata))
            bar.update(n)
    finally:
        bar.close()
    if series:
        return results
    return _peaks_frame(peak_rows, tail_rows, stat_rows, status_rows, specs)


def _peaks_frame(peak_rows, tail_rows, stat_rows, status_rows, specs):
    import pandas as pd

    from .results import COLUMNS

    records = []
    for peaks, tails, stats, (status, metadata) in zip(peak_rows, tail_rows, stat_rows,
                                                       status_rows):
        record = {key: value for key, value in metadata.items() if not isinstance(value, dict)}
        record.update({f"peak_{name}": float(peaks[i]) for i, name in enumerate(COLUMNS)
                       if name != "t"})
        record["jacking_m"] = float(tails[COLUMNS.index("z_s")])
        record["status"] = "ok" if status == STATUS_OK else "failed"
        record["message"] = ("ok" if status == STATUS_OK else
                             f"run failed at t = {stats[0]:.6f} s: {STATUS_MESSAGES[status]}")
        record["rhs_evaluations"] = int(stats[1])
        records.append(record)
    return pd.DataFrame.from_records(records)


def _progress(total, enabled):
    from tqdm.auto import tqdm

    return tqdm(total=total, disable=not enabled, unit="run", leave=False)
