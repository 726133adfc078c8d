"""The compiled Dormand-Prince 5(4) integrator, shared by every vehicle model.

MODEL.md section 9 asks for error-controlled integration whose peaks converge when the tolerance is
tightened, output at a chosen rate, and no silent NaN. The integrator here is the classical
DOPRI5 of Hairer, Norsett & Wanner (Solving ODEs I, 2nd ed., section II.5, with its stabilized
step-size controller and 4th-order dense output), compiled with Numba together with the model so
that the right-hand side is an ordinary inlined call. Output samples are produced from the dense
output at exactly the requested times and every measure is evaluated there from the model's own
equations (accelerations included).

Why our own kernel and not CyRK's ``nbsolve_ivp`` or SciPy: see ``docs/performance.md`` (measured
by ``benchmarks/run.py``: no dense output there, and a slower compiled path).

How a model plugs in
--------------------
A vehicle model is a module with a compiled right-hand side
``evaluate(t, x, p, road, accel, xdot, work, row) -> status`` (``0`` when the state is valid),
its state size and its number of output measures. :func:`build` makes that model's kernel: the
integrator's functions below are written once, as plain Python, and :func:`build` compiles a copy of
each with the model's ``evaluate`` and sizes bound as globals, so that the right-hand side is
inlined into the step loop exactly as if it had been written there (a function passed as an
argument would be an indirect call, and Numba cannot cache functions that take a dispatcher or
close over one: a new process would recompile for 15 s). Each model's copy has its own name, hence
its own entry in Numba's cache. Nothing in this module knows any model.

``integrate`` works on one parameter vector; ``integrate_batch`` runs many in parallel over the
machine's cores (``numba.prange``); ``integrate_scipy``, a plain SciPy ``solve_ivp`` run of the same
model functions, is the reference the benchmarks and tests compare against.
"""
from __future__ import annotations

import math
import types as pytypes
from dataclasses import dataclass

import numpy as np
from numba import njit, prange, types
from numba.extending import intrinsic, overload

MODEL_OK = 0   # the status every model's ``evaluate`` returns for a valid state


@njit(cache=True)
def no_input_changes(t, p):
    """The default ``next_input_change`` of a model whose inputs start at ``t = 0``: none [s]."""
    return math.inf

# integrator status codes
STATUS_OK = 0
STATUS_NOT_ASSEMBLED = 1
STATUS_NOT_FINITE = 2
STATUS_STEP_UNDERFLOW = 3
STATUS_TOO_MANY_STEPS = 4
# A model may end a run on purpose: ``evaluate`` returns a code >= STATUS_STOPPED while filling an
# output sample (never in a stage), and the run ends there with the samples before it. The codes
# and their messages are the model's (``STOP_MESSAGES`` of its module).
STATUS_STOPPED = 16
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


# --- the integrator, written once; compiled per model by build() -----------------------

# Bound per model by build(): the model's right-hand side, its input-onset function and its sizes.
# These module-level placeholders are never used: the functions below run only as build()'s copies.
evaluate = next_input_change = None
N_STATE = N_OUTPUTS = SCRATCH_SIZE = WORK_SIZE = 0

def _record(t, y, p, road, lateral, work, scratch, row, series, k, peaks, tail_sum, tail_start):
    """Evaluate every measure at an output sample; keep its signed peak and tail sum."""
    status = evaluate(t, y, p, road, lateral, scratch, work, row)
    if status != MODEL_OK:
        return status
    # one branch-free loop per task (the compiler vectorizes them; a model has ~50-100 measures)
    for j in range(N_OUTPUTS):
        value = row[j]
        peaks[j] = value if abs(value) > abs(peaks[j]) else peaks[j]
    if t >= tail_start:
        for j in range(N_OUTPUTS):
            tail_sum[j] += row[j]
    if series.shape[0] > 0:
        for j in range(N_OUTPUTS):
            series[k, j] = row[j]
    return MODEL_OK


# scratch layout of the integrator: 7 stages, 5 dense-output coefficients, 5 state vectors,
# the model's work array and an output row
_N_VECTORS = 7 + 5 + 5


def integrate(p, road, lateral, x0, t_end, output_step, rtol, atol, max_step, tail_window,
              series, peaks, tail_mean, stats):
    """Integrate one run from ``x0`` over ``[0, t_end]`` with output every ``output_step``.

    Parameters
    ----------
    p : ndarray
        The model's parameter vector (e.g. :func:`rollplane.models.halfcar.parameter_vector`).
    road, lateral : ndarray
        The model's input tables (e.g. :func:`rollplane.models.halfcar.input_tables`).
    x0 : ndarray (N_STATE,)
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
    scratch = np.empty(SCRATCH_SIZE)
    # `scratch` is passed as well so that it outlives the call (its view has no owner)
    return _integrate(_unowned(p), _unowned(road), _unowned(lateral), _unowned(x0), t_end,
                      output_step, rtol, atol, max_step, tail_window, _unowned(series),
                      _unowned(peaks), _unowned(tail_mean), _unowned(stats), _unowned(scratch),
                      scratch)


def _integrate(p, road, lateral, x0, t_end, output_step, rtol, atol, max_step, tail_window,
               series, peaks, tail_mean, stats, buffer, owner):
    """The body of :func:`integrate`, on views without an owner; ``buffer`` is the scratch space
    (``SCRATCH_SIZE`` values) and ``owner`` the array that owns it (kept alive, unused)."""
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
    work = buffer[_N_VECTORS * n:_N_VECTORS * n + WORK_SIZE]
    row = buffer[_N_VECTORS * n + WORK_SIZE:_N_VECTORS * n + WORK_SIZE + N_OUTPUTS]
    no_row = buffer[:0]   # stage evaluations fill no output row
    for i in range(n):
        y[i] = x0[i]
    for j in range(N_OUTPUTS):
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
    status = evaluate(t, y, p, road, lateral, k1, work, no_row)
    n_rhs = 1
    if status != MODEL_OK:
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
        # land exactly on the next input onset (a rear wheel meeting a pulse L/V later): the
        # road's second derivative jumps there, and a step across it would be rejected
        t_event = next_input_change(t, p)
        t_stop = t_event if t_event < t_end else t_end
        landing = False
        if t + 1.01 * h >= t_stop:
            h = t_stop - t
            landing = t_stop < t_end
        # stages
        for i in range(n):
            ys[i] = y[i] + h * A21 * k1[i]
        s2 = evaluate(t + C2 * h, ys, p, road, lateral, k2, work, no_row)
        for i in range(n):
            ys[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i])
        s3 = evaluate(t + C3 * h, ys, p, road, lateral, k3, work, no_row)
        for i in range(n):
            ys[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i])
        s4 = evaluate(t + C4 * h, ys, p, road, lateral, k4, work, no_row)
        for i in range(n):
            ys[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i])
        s5 = evaluate(t + C5 * h, ys, p, road, lateral, k5, work, no_row)
        for i in range(n):
            ys[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i]
                                + A65 * k5[i])
        s6 = evaluate(t + h, ys, p, road, lateral, k6, work, no_row)
        for i in range(n):
            y1[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i]
                                + A76 * k6[i])
        s7 = evaluate(t + h, y1, p, road, lateral, k7, work, no_row)
        n_rhs += 6
        stage_failed = (s2 | s3 | s4 | s5 | s6 | s7) != MODEL_OK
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
            t_new = t_stop if landing else t + h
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
                if s != MODEL_OK:
                    result = s if s >= STATUS_STOPPED else STATUS_NOT_ASSEMBLED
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
        for j in range(N_OUTPUTS):
            tail_mean[j] /= n_tail
    return result


def integrate_batch(params, road, lateral, x0, t_end, output_step, rtol, atol, max_step,
                    tail_window, series, peaks, tail_mean, stats, status):
    """Integrate many runs in parallel (one parameter vector per row of ``params``).

    Arguments as in :func:`integrate`, with a leading run axis on ``params`` (n, N_PARAMS),
    ``x0`` (n, N_STATE), ``t_end`` (n,), ``series`` (n, n_samples, N_OUTPUTS) or (n, 0, N_OUTPUTS),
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

    work = np.empty(WORK_SIZE)
    empty = np.empty(0)

    def fun(t, x):
        dx = np.empty(N_STATE)
        status = evaluate(t, x, p, road, lateral, dx, work, empty)
        if status != MODEL_OK:
            raise RuntimeError(f"the linkage cannot assemble at t = {t:.6f} s")
        return dx

    n_samples = int(math.floor(t_end / output_step + 1e-9)) + 1
    t_eval = np.arange(n_samples) * output_step
    solution = solve_ivp(fun, (0.0, t_end), x0, method="RK45", t_eval=t_eval, rtol=rtol,
                         atol=atol, max_step=max_step, first_step=min(1e-4, max_step))
    if not solution.success:
        raise RuntimeError(solution.message)
    series = np.empty((n_samples, N_OUTPUTS))
    dx = np.empty(N_STATE)
    for k in range(n_samples):
        evaluate(t_eval[k], solution.y[:, k], p, road, lateral, dx, work, series[k])
    return series, int(solution.nfev)


@dataclass(frozen=True)
class Kernel:
    """One model's compiled integrator (see :func:`build`).

    Attributes
    ----------
    name : str                 the model's name (also the suffix of its compiled functions)
    n_state : int              state size
    n_outputs : int            output measures per sample
    integrate : callable       one run (:func:`integrate`'s signature)
    integrate_batch : callable many runs in parallel (:func:`integrate_batch`)
    integrate_scipy : callable the SciPy reference path (:func:`integrate_scipy`)
    """

    name: str
    n_state: int
    n_outputs: int
    integrate: object
    integrate_batch: object
    integrate_scipy: object


# the functions of one kernel, in build order, with their compile options (None: plain Python)
_TEMPLATES = (("_record", dict(cache=True)), ("_integrate", dict(cache=True)),
              ("integrate", dict(cache=True)), ("integrate_batch", dict(cache=True, parallel=True)),
              ("integrate_scipy", None))


def build(name, evaluate, n_state, n_outputs, next_input_change=no_input_changes,
          work_size=24):
    """Compile the integrator for one model.

    Parameters
    ----------
    name : str
        The model's name, a Python identifier (``"halfcar"``); names its compiled functions
        (``integrate__halfcar``) and so its Numba cache entries.
    evaluate : numba dispatcher
        The model's compiled right-hand side, ``evaluate(t, x, p, road, accel, xdot, work, row)``
        returning ``0`` for a valid state: ``x`` (``n_state``) the state, ``p`` the parameter
        vector, ``road``/``accel`` the input tables, ``xdot`` the output derivative, ``work``
        ``work_size`` scratch values, ``row`` the ``n_outputs`` measures (filled only when it has that size).
    n_state, n_outputs : int
        State size and number of output measures.
    next_input_change : numba dispatcher, optional
        ``next_input_change(t, p)``: the time [s] of the next onset of an input after ``t``
        (``inf`` if none), where the integrator ends a step exactly.
    work_size : int, optional
        Scratch values the model's ``evaluate`` gets as ``work`` (default 24).

    Returns
    -------
    Kernel
    """
    if not name.isidentifier():
        raise ValueError(f"a kernel name must be an identifier, got {name!r}")
    namespace = dict(globals())
    namespace.update(evaluate=evaluate, next_input_change=next_input_change,
                     N_STATE=int(n_state), N_OUTPUTS=int(n_outputs),
                     WORK_SIZE=int(work_size),
                     SCRATCH_SIZE=_N_VECTORS * int(n_state) + int(work_size) + int(n_outputs))
    built = {}
    for function_name, options in _TEMPLATES:
        template = globals()[function_name]
        function = pytypes.FunctionType(template.__code__, namespace, function_name,
                                        template.__defaults__)
        function.__qualname__ = f"{function_name}__{name}"
        function.__doc__ = template.__doc__
        function.__module__ = __name__
        compiled = function if options is None else njit(**options)(function)
        namespace[function_name] = compiled
        built[function_name] = compiled
    return Kernel(name, int(n_state), int(n_outputs), built["integrate"],
                  built["integrate_batch"], built["integrate_scipy"])
