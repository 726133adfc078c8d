"""Running the model: single runs, parallel batches and the SciPy reference path.

The vehicle's ``model`` (``"half"``: the roll-plane half-car of MODEL.md, :mod:`rollplane.models.halfcar`;
``"full"``: the full vehicle of FULLCAR.md, :mod:`rollplane.models.fullcar`) names the model module
(:mod:`rollplane.models`); each module brings its parameter vector, its inputs and its compiled
kernel, the one DOPRI5 integrator of :mod:`rollplane.integrator` built for that model. Nothing here
depends on which model it is: a new model is a new module in :mod:`rollplane.models`' table.

``simulate`` runs one case, ``simulate_many`` many over all cores (``prepare``/``run`` split the
two steps); ``method="scipy"`` runs SciPy's ``solve_ivp`` on the same model functions.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import damper as damper_mod
from . import models
from .models import halfcar as model
from .inputs import LongitudinalStep, RoundedPulse, RoundedStep
from .integrator import (MAX_STEPS, N_STATS, STATUS_MESSAGES, STATUS_NOT_ASSEMBLED,  # noqa: F401
                         STATUS_NOT_FINITE, STATUS_OK, STATUS_STEP_UNDERFLOW,
                         STATUS_TOO_MANY_STEPS, _unowned)
from .results import SimulationResult

# the half-car's kernel under its historical names (tests and benchmarks call it directly)
N_STATE = model.N_STATE
integrate = model.KERNEL.integrate
integrate_batch = model.KERNEL.integrate_batch
integrate_scipy = model.KERNEL.integrate_scipy


# --- high-level API ------------------------------------------------------------------------------

DEFAULT_OUTPUT_RATE = 1000.0   # [Hz]
DEFAULT_RTOL = 1e-7
DEFAULT_ATOL = 1e-10           # [m, rad, m/s, rad/s]
DEFAULT_MAX_STEP = 1e-2        # [s]; peaks converged (docs/performance.md): the step is
                               # error-controlled, the bound only keeps the stages (at most
                               # 5 ms apart) from stepping over a short input feature. A model
                               # module may state its own (``default_max_step(params)``: the
                               # handling model's on a flat road); ``max_step=`` always wins
JACKING_WINDOW = 0.5           # [s], STUDIES.md
INPUT_NAMES = ("bump", "pothole", "lateral", "braking", "road", "none")
STEERING_INPUT_NAMES = models.STEERING_INPUTS   # the handling model's (HANDLING.md 3)
DEFAULT_SPEED = 3.0            # [m/s], the ride inputs'
DEFAULT_BUMP_AMPLITUDE = 0.05  # [m], MODEL.md 7
DEFAULT_PULSE_LENGTH = 0.4     # [m]
DEFAULT_A_MAX = 6.0            # [m/s^2]
DEFAULT_A_X = -6.0             # [m/s^2], FULLCAR.md 5 (braking)
DEFAULT_SIGMA = 10.0           # [1/s]


@dataclass(frozen=True)
class RunSpec:
    """One prepared run: the compiled model's parameters and inputs, and its description.

    ``model`` is the vehicle model's name (``"half"``, ``"full"``); ``lateral_table`` is the
    model's acceleration table (the half-car's ``[t, a_y]``, the full vehicle's ``[t, a_y, a_x]``).
    """

    params: np.ndarray
    road_table: np.ndarray
    lateral_table: np.ndarray
    duration: float
    initial_state: np.ndarray
    metadata: dict
    model: str = "half"


def resolve_damper(vehicle, damper=None, zeta_c=None, rho=None):
    """The vehicle with the requested damper on every strut.

    ``damper`` is None (the vehicle's), a name in the vehicle's dampers, a
    :class:`~rollplane.damper.Damper`, or ``"bilinear"`` / ``"linear"`` with ``zeta_c`` and ``rho``
    (``linear`` with ``zeta_c``, ``rho``: the energy-equivalent linear damper of that bilinear one),
    built on each axle's own critical damping.
    """
    if zeta_c is None and rho is None:
        return vehicle if damper is None else vehicle.with_damper(damper)
    if damper not in ("bilinear", "linear") or zeta_c is None or rho is None:
        raise ValueError("zeta_c and rho go together, with damper='bilinear' (or 'linear' for "
                         "the energy-equivalent linear damper)")
    if damper == "bilinear":
        def make(critical):
            return damper_mod.bilinear(zeta_c, rho, critical)
    else:
        def make(critical):
            coefficient = damper_mod.equivalent_linear_coefficient(zeta_c, rho, critical)
            return damper_mod.linear(coefficient, label=f"linear_{zeta_c:g}_{rho:g}")
    return models.model_of(vehicle).apply_damper(vehicle, make)


def resolve_inputs(input, *, amplitude=None, wheel=None, x_d=None, a_max=None, sigma=None,
                   a_x=None, wheelbase_delay=None, road=None, lateral=None, longitudinal=None):
    """Turn the input options of :func:`simulate` into ``(road, lateral, longitudinal)`` inputs.

    Options that do not apply to the chosen input are rejected rather than silently ignored.
    """
    pulse_options = {"amplitude": amplitude, "wheel": wheel, "x_d": x_d,
                     "wheelbase_delay": wheelbase_delay}
    step_options = {"a_max": a_max}
    rate_options = {"sigma": sigma}
    braking_options = {"a_x": a_x}
    if input is not None and input not in INPUT_NAMES:
        raise ValueError(f"input must be one of {INPUT_NAMES}, got {input!r}")
    if input in ("bump", "pothole"):
        if road is not None:
            raise ValueError(f"input={input!r} builds its own road; do not pass road=")
        size = DEFAULT_BUMP_AMPLITUDE if amplitude is None else abs(float(amplitude))
        road = RoundedPulse(amplitude=size if input == "bump" else -size,
                            length=DEFAULT_PULSE_LENGTH if x_d is None else float(x_d),
                            wheel="right" if wheel is None else wheel,
                            wheelbase_delay=True if wheelbase_delay is None else wheelbase_delay)
        _reject_unused({**step_options, **rate_options}, f"input={input!r}",
                       allowed_with=lateral)
        _reject_unused(braking_options, f"input={input!r}", allowed_with=longitudinal)
    elif input == "lateral":
        _reject_unused(pulse_options, "input='lateral'")
        _reject_unused(braking_options, "input='lateral'", allowed_with=longitudinal)
        if lateral is None:
            lateral = RoundedStep(a_max=DEFAULT_A_MAX if a_max is None else float(a_max),
                                  sigma=DEFAULT_SIGMA if sigma is None else float(sigma))
        else:
            _reject_unused({**step_options, **rate_options}, "a lateral profile")
    elif input == "braking":
        _reject_unused(pulse_options, "input='braking'")
        _reject_unused(step_options, "input='braking' (its step is a_x)")
        if longitudinal is None:
            longitudinal = LongitudinalStep(a_max=DEFAULT_A_X if a_x is None else float(a_x),
                                            sigma=DEFAULT_SIGMA if sigma is None else float(sigma))
        else:
            _reject_unused({**braking_options, **rate_options}, "a longitudinal profile")
    else:
        if input == "road" and road is None:
            raise ValueError("input='road' needs road=RoadProfile(...) (or a random road)")
        _reject_unused(pulse_options, f"input={input!r}")
        _reject_unused({**step_options, **rate_options, **braking_options}, f"input={input!r}")
    return road, lateral, longitudinal


def _reject_unused(options, context, allowed_with=None):
    given = [name for name, value in options.items() if value is not None]
    if given and allowed_with is None:
        raise ValueError(f"{', '.join(given)} do(es) not apply to {context}")


def prepare(vehicle=None, *, preset="exact", input=None, speed=None, amplitude=None,
            wheel=None, x_d=None, a_max=None, sigma=None, a_x=None, wheelbase_delay=None,
            damper=None, zeta_c=None, rho=None, duration=3.0, road=None, lateral=None,
            longitudinal=None, tire_damping=True, initial_state=None, statics=None, cache=None,
            steer=None, steer_rate=None, frequency=None, steering=None, tilt_rate=None):
    """Build the :class:`RunSpec` of one run (the options are those of :func:`simulate`).

    ``cache`` (a dict kept by the caller across calls with the same vehicle, as in
    :func:`simulate_many`) holds the parameter vector of each (damper, preset) combination, so
    that a sweep over speeds and inputs only rewrites the inputs of a copy; for the handling
    model also the vector without its dampers (a sweep over dampers rewrites only those,
    ``set_dampers``) and the steering inputs built from the same options.
    """
    from .vehicle import load_vehicle

    if vehicle is None:
        vehicle = load_vehicle()
    if input is None and steering is None:
        input = "bump"     # the default input (a steering object brings its own)
    mod = models.model_for(vehicle, input, steering)
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be a finite number of seconds > 0, got {duration!r}")
    if input in STEERING_INPUT_NAMES or steering is not None:
        return _prepare_steered(mod, vehicle, preset=preset, input=input, speed=speed,
                                ride_options=dict(amplitude=amplitude, wheel=wheel, x_d=x_d,
                                                  a_max=a_max, sigma=sigma, a_x=a_x,
                                                  wheelbase_delay=wheelbase_delay,
                                                  lateral=lateral, longitudinal=longitudinal),
                                damper=damper, zeta_c=zeta_c, rho=rho, duration=duration,
                                road=road, tire_damping=tire_damping,
                                initial_state=initial_state, statics=statics, cache=cache,
                                steer=steer, steer_rate=steer_rate, frequency=frequency,
                                steering=steering, tilt_rate=tilt_rate)
    _reject_unused({"steer": steer, "steer_rate": steer_rate, "frequency": frequency,
                    "tilt_rate": tilt_rate}, f"input={input!r} (they go with a steering input)")
    speed = DEFAULT_SPEED if speed is None else speed
    if not (isinstance(speed, (int, float)) and math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed must be a finite number of m/s > 0, got {speed!r}")
    road_input, lateral_input, longitudinal_input = resolve_inputs(
        input, amplitude=amplitude, wheel=wheel, x_d=x_d, a_max=a_max, sigma=sigma, a_x=a_x,
        wheelbase_delay=wheelbase_delay, road=road, lateral=lateral, longitudinal=longitudinal)
    key = (damper, zeta_c, rho, preset, bool(tire_damping))
    if cache is not None and key in cache:
        vehicle, base = cache[key]
    else:
        vehicle = resolve_damper(vehicle, damper, zeta_c, rho)
        base = mod.parameter_vector(vehicle, preset, tire_damping=tire_damping, statics=statics)
        if cache is not None:
            cache[key] = (vehicle, base)
    params = mod.set_inputs(base.copy(), road=road_input, lateral=lateral_input,
                            longitudinal=longitudinal_input, speed=float(speed))
    road_table, lateral_table = mod.input_tables(road_input, lateral_input, longitudinal_input)
    x0 = mod.initial_state(initial_state)
    metadata = {
        "vehicle": vehicle.name, "model": mod.NAME, "preset": preset, "input": input,
        "speed_m_s": float(speed), "damper": mod.damper_names(vehicle),
        "duration_s": float(duration), "tire_damping": tire_damping,
        "road": _describe(road_input), "lateral": _describe(lateral_input),
        "longitudinal": _describe(longitudinal_input),
    }
    return RunSpec(params, road_table, lateral_table, float(duration), x0, metadata, mod.NAME)


def _prepare_steered(mod, vehicle, *, preset, input, speed, ride_options, damper, zeta_c, rho,
                     duration, road, tire_damping, initial_state, statics, cache, steer,
                     steer_rate, frequency, steering, tilt_rate):
    """The :class:`RunSpec` of a steering or tilt-table run (the handling model)."""
    from .models import steer_inputs

    _reject_unused(ride_options, f"input={input!r} (a steering input)")
    # a batch's cases share their steering (one table per batch): built once, from its options
    inputs_key = (("handling inputs", input, steer, steer_rate, frequency, speed, duration,
                   tilt_rate) if steering is None and road is None else None)
    if cache is not None and inputs_key in cache:
        run_input, speed, road_table, table = cache[inputs_key]
    else:
        run_input, speed = steer_inputs.resolve(vehicle, input, steering=steering, steer=steer,
                                                steer_rate=steer_rate, frequency=frequency,
                                                speed=speed, duration=duration,
                                                tilt_rate=tilt_rate)
        road_table, table = mod.input_tables(road=road, run=run_input, speed=speed,
                                             duration=duration)
        if cache is not None and inputs_key is not None:
            cache[inputs_key] = (run_input, speed, road_table, table)
    key = ("handling", damper, zeta_c, rho, preset, bool(tire_damping))
    if cache is not None and key in cache:
        vehicle, base = cache[key]
    elif cache is None:
        vehicle = resolve_damper(vehicle, damper, zeta_c, rho)
        base = mod.parameter_vector(vehicle, preset, tire_damping=tire_damping, statics=statics)
    else:
        # a damper changes only its slots of the vector: the rest once per batch
        shared_key = ("handling", preset, bool(tire_damping))
        if shared_key not in cache:
            cache[shared_key] = mod.parameter_vector(vehicle, preset, tire_damping=tire_damping,
                                                     statics=statics)
        vehicle = resolve_damper(vehicle, damper, zeta_c, rho)
        base = mod.set_dampers(cache[shared_key].copy(), vehicle)
        cache[key] = (vehicle, base)
    params = mod.set_inputs(base.copy(), road=road, run=run_input, speed=speed)
    x0 = mod.initial_state(initial_state, speed=speed, initial_x=run_input.initial_x)
    if initial_state is None:
        # at speed the aerodynamic forces move the body: start in that equilibrium
        x0 = mod.aero_trim(x0, params, road_table, table)
    metadata = {
        "vehicle": vehicle.name, "model": mod.NAME, "preset": preset,
        "input": input if input is not None else type(steering).__name__,
        "speed_m_s": float(speed), "damper": mod.damper_names(vehicle),
        "duration_s": float(duration), "tire_damping": tire_damping, "road": _describe(road),
        "steer_deg": steer, "steer_rate_deg_s": steer_rate, "frequency_Hz": frequency,
        "speed_mode": run_input.speed_mode,
        "tire_models": {axle.name: axle.tire_forces.model for axle in vehicle.axles},
    }
    return RunSpec(params, road_table, table, float(duration), x0, metadata, mod.NAME)


def _describe(obj):
    if obj is None:
        return None
    if isinstance(obj, RoundedPulse):
        return {"type": "rounded_pulse", "amplitude_m": obj.amplitude, "x_d_m": obj.length,
                "wheel": obj.wheel, "wheelbase_delay": obj.wheelbase_delay}
    if isinstance(obj, (RoundedStep, LongitudinalStep)):
        return {"type": "rounded_step", "a_max_m_s2": obj.a_max, "sigma_1_s": obj.sigma}
    return {"type": type(obj).__name__}


def _check_solver_options(output_rate, rtol, atol, max_step):
    for name, value in (("output_rate", output_rate), ("rtol", rtol), ("atol", atol),
                        ("max_step", max_step)):
        if name == "max_step" and value is None:
            continue    # the model's own (:func:`max_step_of`)
        if not (isinstance(value, (int, float)) and not isinstance(value, bool)
                and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    if not rtol < 1.0:
        raise ValueError(f"rtol must be < 1 (a relative error tolerance), got {rtol!r}")


def max_step_of(spec, max_step=None):
    """The largest step [s] of a prepared run: ``max_step`` if given, else its model module's
    ``default_max_step(params)`` (the handling model: 20 ms on a flat road, 10 ms with a road
    input), else :data:`DEFAULT_MAX_STEP`."""
    if max_step is not None:
        return max_step
    default = getattr(models.module(spec.model), "default_max_step", None)
    return DEFAULT_MAX_STEP if default is None else default(spec.params)


def simulate(vehicle=None, *, preset="exact", input=None, speed=None, amplitude=None,
             wheel=None, x_d=None, a_max=None, sigma=None, a_x=None, wheelbase_delay=None,
             damper=None, zeta_c=None, rho=None, duration=3.0, road=None, lateral=None,
             longitudinal=None, tire_damping=True, initial_state=None,
             output_rate=DEFAULT_OUTPUT_RATE, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL,
             max_step=None, method="compiled", steer=None, steer_rate=None,
             frequency=None, steering=None, tilt_rate=None):
    """Simulate one run of a vehicle from static equilibrium.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in half-car (:func:`rollplane.load_vehicle`); a full vehicle
        (FULLCAR.md) runs the 7-DOF model.
    preset : {"exact", "paper"}
        Model preset (MODEL.md 5).
    input : {"bump", "pothole", "lateral", "braking", "road", "none", or a steering input}
        Default ``"bump"`` (none with ``steering=``, which brings its own).
        ``bump``/``pothole``: rounded pulse of Eq. 19 (``amplitude`` [m], default 0.05; ``x_d``
        [m], default 0.4; ``wheel``, default right: half-car right/left/both, full vehicle
        FL/FR/RL/RR/left/right/front/rear/all, with ``wheelbase_delay`` (default True: the rear
        wheel of a track meets a front wheel's pulse ``L / V`` later). ``lateral``: rounded
        step of Eq. 20 (``a_max`` [m/s^2], default 6; ``sigma`` [1/s], default 10) or
        ``lateral=`` a :class:`~rollplane.inputs.LateralProfile`. ``braking`` (full vehicle): a
        rounded step of longitudinal acceleration ``a_x`` [m/s^2] (default -6; positive
        accelerates) or ``longitudinal=`` a :class:`~rollplane.inputs.AccelerationProfile`.
        ``road``: ``road=`` a :class:`~rollplane.inputs.RoadProfile`. ``none``: free response
        from ``initial_state``. Steering inputs (a full vehicle with its handling data; they
        run the handling model, HANDLING.md): ``ramp-steer`` (ISO 4138, ``steer_rate`` [deg/s],
        default 13.5, up to ``steer`` [deg] if given), ``step-steer`` (ISO 7401: to ``steer``
        [deg] at ``steer_rate``, default 400), ``sine-steer`` (``steer`` amplitude,
        ``frequency`` [Hz], default 0.5), ``sweep-steer`` (``steer``, 0.1-3 Hz),
        ``sine-dwell`` (FMVSS 126: ``steer`` amplitude, 0.7 Hz, coasting), ``fishhook``,
        ``lane-change``, ``steer-table`` (``steering=`` a :mod:`rollplane.steering` object), and
        ``tilt-table`` (at rest, gravity tilted in the roll plane at ``tilt_rate`` [deg/s],
        default 0.5). Steering-wheel angles are positive to the RIGHT.
    speed : float
        Forward speed [m/s] (default 3 for the ride inputs, 80 km/h for most steering inputs;
        a steering input holds it, the sine with dwell coasts from it).
    damper : str or Damper, optional
        A damper name of the vehicle (``linear``, ``bilinear_0.2_2``, ...), a Damper, or
        ``"bilinear"`` with ``zeta_c`` [-] and ``rho`` [-] (every strut; a full vehicle builds it on
        each axle's critical damping).
    duration : float
        Simulated time [s].
    road, lateral, longitudinal : input objects, optional
        Arbitrary road profile / lateral / longitudinal acceleration (combine with any input).
    tire_damping : bool
        Include the tire's vertical damping.
    initial_state : array, optional
        ``[q, q_dot]`` at ``t = 0`` (default: static equilibrium, zeros); 8 values for the
        half-car, 14 for the full vehicle.
    output_rate : float
        Output samples per second [Hz].
    rtol, atol : float
        Integrator tolerances (``0 < rtol < 1``).
    max_step : float, optional
        Largest step [s]; default the model's for the run (:func:`max_step_of`: 10 ms, the
        handling model's steering runs on a flat road 20 ms); the result's metadata
        ``max_step_s`` says which.
    method : {"compiled", "scipy"}
        ``scipy`` runs SciPy's ``solve_ivp`` on the same model functions (the reference path).
    steer, steer_rate, frequency : float, optional
        Steering inputs: steering-wheel angle [deg] (positive right), rate [deg/s], frequency
        [Hz]; refused with any other input.
    steering : rollplane.steering input, optional
        A steering input object (``StepSteer(...)``, ``LaneChange(...)``,
        ``read_steer_table(path)``, ...), run as it is.
    tilt_rate : float, optional
        ``input="tilt-table"``: the tilt rate [deg/s].

    Returns
    -------
    SimulationResult
        With ``status`` ``"failed"`` and the time and cause in ``message`` if the run could not
        complete (its signals then stop at the last valid sample; no NaN is returned); a
        steering run that spins out or rolls over ends with ``status`` ``"spun out"`` or
        ``"rolled over"`` and its samples up to then (docs/handling.md).
    """
    _check_solver_options(output_rate, rtol, atol, max_step)
    if input == "fishhook" or getattr(steering, "kind", None) == "fishhook":
        return _fishhook(vehicle, steering=steering, steer=steer, speed=speed,
                         steer_rate=steer_rate, frequency=frequency, tilt_rate=tilt_rate,
                         options=dict(preset=preset, amplitude=amplitude, wheel=wheel, x_d=x_d,
                                      a_max=a_max, sigma=sigma, a_x=a_x,
                                      wheelbase_delay=wheelbase_delay, damper=damper,
                                      zeta_c=zeta_c, rho=rho, duration=duration, road=road,
                                      lateral=lateral, longitudinal=longitudinal,
                                      tire_damping=tire_damping, initial_state=initial_state),
                         solver=dict(output_rate=output_rate, rtol=rtol, atol=atol,
                                     max_step=max_step, method=method))
    spec = prepare(vehicle, preset=preset, input=input, speed=speed, amplitude=amplitude,
                   wheel=wheel, x_d=x_d, a_max=a_max, sigma=sigma, a_x=a_x,
                   wheelbase_delay=wheelbase_delay, damper=damper, zeta_c=zeta_c, rho=rho,
                   duration=duration, road=road, lateral=lateral, longitudinal=longitudinal,
                   tire_damping=tire_damping, initial_state=initial_state, steer=steer,
                   steer_rate=steer_rate, frequency=frequency, steering=steering,
                   tilt_rate=tilt_rate)
    return run(spec, output_rate=output_rate, rtol=rtol, atol=atol, max_step=max_step,
               method=method)


def _fishhook(vehicle, *, steering, steer, speed, steer_rate, frequency, tilt_rate, options,
              solver):
    """NHTSA's fishhook by the two-pass run of HANDLING.md 3 (:class:`rollplane.steering.
    Fishhook`): the first pass holds the first steer, its roll rate gives the dwell, the second
    pass countersteers after it. The first part of a run does not depend on what follows, so a
    first pass that ends early (the vehicle rolled over or spun out during the first steer) is
    the answer."""
    from . import steering as steering_mod
    from .vehicle import load_vehicle

    vehicle = load_vehicle() if vehicle is None else vehicle
    if steering is None:
        if steer_rate is not None or frequency is not None or tilt_rate is not None:
            raise ValueError("steer_rate, frequency, tilt_rate do not apply to input='fishhook' "
                             "(its rate is NHTSA's 720 deg/s)")
        models.model_for(vehicle, "fishhook")
        steering = steering_mod.steering_input("fishhook", steer=steer, speed=speed)
        speed = None
    elif steer is not None:
        raise ValueError("steer does not apply with steering= (the input object carries its own)")
    if steering.dwell is None:
        first = run(prepare(vehicle, input=None, steering=steering, speed=speed, **options),
                    **solver)
        if first.status != "ok" or first.metadata.get("status") is not None:
            return first
        steering = steering.with_dwell_from(first["t"], np.radians(first["roll_rate_deg_s"]))
    result = run(prepare(vehicle, input=None, steering=steering, speed=speed, **options),
                 **solver)
    return SimulationResult(result.series, result.status, result.message,
                            dict(result.metadata, input="fishhook",
                                 fishhook_dwell_s=steering.dwell, steer_deg=steering.A),
                            result.stats, result.output_columns)


def run(spec, *, output_rate=DEFAULT_OUTPUT_RATE, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL,
        max_step=None, method="compiled"):
    """Integrate a prepared :class:`RunSpec` and return its :class:`SimulationResult`
    (``max_step`` None: the model's, :func:`max_step_of`)."""
    _check_solver_options(output_rate, rtol, atol, max_step)
    max_step = max_step_of(spec, max_step)
    mod = models.module(spec.model)
    kernel = mod.KERNEL
    output_step = 1.0 / output_rate
    metadata = dict(spec.metadata, rtol=rtol, atol=atol, max_step_s=max_step,
                    output_rate_Hz=output_rate, method=method)
    if method == "scipy":
        try:
            series, n_rhs = kernel.integrate_scipy(spec.params, spec.road_table,
                                                   spec.lateral_table, spec.initial_state,
                                                   spec.duration, output_step, rtol, atol,
                                                   max_step)
        except RuntimeError as exc:
            return SimulationResult(np.zeros((0, mod.N_OUTPUTS)), "failed", str(exc), metadata,
                                    output_columns=mod.OUTPUT_COLUMNS)
        return SimulationResult(series, "ok", "ok", metadata, {"rhs_evaluations": n_rhs},
                                output_columns=mod.OUTPUT_COLUMNS)
    if method != "compiled":
        raise ValueError(f"method must be 'compiled' or 'scipy', got {method!r}")
    n_samples = int(math.floor(spec.duration / output_step + 1e-9)) + 1
    series = np.zeros((n_samples, mod.N_OUTPUTS))
    peaks = np.zeros(mod.N_OUTPUTS)
    tail = np.zeros(mod.N_OUTPUTS)
    stats = np.zeros(N_STATS)
    status = kernel.integrate(spec.params, spec.road_table, spec.lateral_table,
                              spec.initial_state, spec.duration, output_step, rtol, atol,
                              max_step, JACKING_WINDOW, series, peaks, tail, stats)
    return _result(series[:int(stats[4])], status, stats, metadata, mod.OUTPUT_COLUMNS, mod)


def _result(series, status, stats, metadata, output_columns, mod=None):
    info = {"rhs_evaluations": int(stats[1]), "steps": int(stats[2]),
            "rejected_steps": int(stats[3])}
    summary = getattr(mod, "run_summary", None)
    if summary is not None:
        metadata = dict(metadata, **summary(series))
    if status == STATUS_OK:
        return SimulationResult(series, "ok", "ok", metadata, info, output_columns)
    stopped = getattr(mod, "STOP_MESSAGES", {}).get(int(status))
    if stopped is not None:
        # the model ended the run on purpose (a spin-out, a rollover): its samples up to then
        t_end = series[-1, 0] if len(series) else 0.0
        message = f"run ended at t = {t_end:.3f} s: the vehicle {stopped}"
        return SimulationResult(series, stopped, message, metadata, info, output_columns)
    message = f"run failed at t = {stats[0]:.6f} s: {STATUS_MESSAGES[int(status)]}"
    return SimulationResult(series, "failed", message, metadata, info, output_columns)


def simulate_many(cases, vehicle=None, *, series=True, output_rate=DEFAULT_OUTPUT_RATE,
                  rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, max_step=None,
                  progress=False, chunk_size=256):
    """Run many cases in parallel over all cores.

    Parameters
    ----------
    cases : iterable of dict
        Each a set of keyword arguments of :func:`simulate` (``preset``, ``input``, ``speed``,
        ``damper``, ``zeta_c``, ``rho``, ``duration``, ...). Cases with a road profile or an
        acceleration profile must share the same one (one batch, one table).
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in half-car; a case may not change it.
    series : bool
        Keep every sample (a list of :class:`SimulationResult`) or only the peaks (a pandas
        DataFrame, one row per case with ``peak_<signal>``, ``jacking_m``, ``status``, ``message``).
    progress : bool
        Show a progress bar.
    chunk_size : int
        Runs per parallel call (the progress bar advances per chunk).
    output_rate, rtol, atol, max_step
        As :func:`simulate` (``max_step`` None: each case's model default, :func:`max_step_of`;
        cases with different defaults run in separate parallel calls).

    Returns
    -------
    list of SimulationResult, or pandas.DataFrame
    """
    from .vehicle import load_vehicle

    _check_solver_options(output_rate, rtol, atol, max_step)
    vehicle = load_vehicle() if vehicle is None else vehicle
    mod = models.model_of(vehicle)
    statics = mod.static_equilibrium(vehicle)
    cache = {}
    specs = [prepare(vehicle, statics=statics, cache=cache, **case) for case in cases]
    if not specs:
        return [] if series else _peaks_frame([], [], [], [], mod.OUTPUT_COLUMNS)
    # the cases' model (a steering input runs the handling model): one model per batch
    mod = models.module(specs[0].model)
    if any(spec.model != mod.NAME for spec in specs):
        raise ValueError("all cases of one batch must run the same model (steering inputs and "
                         "ride inputs go in separate batches)")
    road_table = specs[0].road_table
    lateral_table = specs[0].lateral_table
    for spec in specs:
        if not ((spec.road_table is road_table or np.array_equal(spec.road_table, road_table))
                and (spec.lateral_table is lateral_table
                     or np.array_equal(spec.lateral_table, lateral_table))):
            raise ValueError("all cases of one batch must share the same road and acceleration "
                             "tables")
    steps = [max_step_of(spec, max_step) for spec in specs]
    # one parallel call runs one largest step: the cases grouped by theirs, in order
    groups = {}
    for i, step in enumerate(steps):
        groups.setdefault(step, []).append(i)
    results, rows = [None] * len(specs), [None] * len(specs)
    bar = _progress(len(specs), progress)
    try:
        for step, members in groups.items():
            for start in range(0, len(members), chunk_size):
                indices = members[start:start + chunk_size]
                _run_chunk(mod, [specs[i] for i in indices], indices, series, output_rate, rtol,
                           atol, step, road_table, lateral_table, results, rows)
                bar.update(len(indices))
    finally:
        bar.close()
    if series:
        return results
    peak_rows, tail_rows, stat_rows, status_rows = zip(*rows)
    return _peaks_frame(peak_rows, tail_rows, stat_rows, status_rows, mod.OUTPUT_COLUMNS,
                        getattr(mod, "STOP_MESSAGES", {}))


def _run_chunk(mod, chunk, indices, series, output_rate, rtol, atol, max_step, road_table,
               lateral_table, results, rows):
    """One parallel call of :func:`simulate_many`: the runs ``chunk`` (the batch's cases
    ``indices``), their results or peak rows written to ``results[i]`` or ``rows[i]``."""
    n = len(chunk)
    output_step = 1.0 / output_rate
    params = np.ascontiguousarray(np.stack([s.params for s in chunk]))
    x0 = np.ascontiguousarray(np.stack([s.initial_state for s in chunk]))
    durations = np.array([s.duration for s in chunk])
    n_samples = (int(math.floor(durations.max() / output_step + 1e-9)) + 1) if series else 0
    out = np.zeros((n, n_samples, mod.N_OUTPUTS))
    peaks = np.zeros((n, mod.N_OUTPUTS))
    tails = np.zeros((n, mod.N_OUTPUTS))
    stats = np.zeros((n, N_STATS))
    status = np.zeros(n, dtype=np.int64)
    mod.KERNEL.integrate_batch(params, road_table, lateral_table, x0, durations, output_step,
                               rtol, atol, max_step, JACKING_WINDOW, out, peaks, tails, stats,
                               status)
    for k, (i, spec) in enumerate(zip(indices, chunk)):
        metadata = dict(spec.metadata, rtol=rtol, atol=atol, max_step_s=max_step,
                        output_rate_Hz=output_rate, method="compiled")
        if series:
            results[i] = _result(out[k, :int(stats[k, 4])], status[k], stats[k], metadata,
                                 mod.OUTPUT_COLUMNS, mod)
        else:
            rows[i] = (peaks[k], tails[k], stats[k], (int(status[k]), metadata))


def _peaks_frame(peak_rows, tail_rows, stat_rows, status_rows, output_columns, stops=None):
    import pandas as pd

    columns = [name for name, _, _ in output_columns]
    records = []
    for peaks, tails, stats, (status, metadata) in zip(peak_rows, tail_rows, stat_rows,
                                                       status_rows):
        record = {key: value for key, value in metadata.items() if not isinstance(value, dict)}
        record.update({f"peak_{name}": float(peaks[i]) for i, name in enumerate(columns)
                       if name != "t"})
        record["jacking_m"] = float(tails[columns.index("z_s")])
        stopped = (stops or {}).get(status)
        record["status"] = "ok" if status == STATUS_OK else (stopped or "failed")
        record["message"] = ("ok" if status == STATUS_OK else
                             f"run ended at t = {stats[0]:.3f} s: the vehicle {stopped}"
                             if stopped else
                             f"run failed at t = {stats[0]:.6f} s: {STATUS_MESSAGES[status]}")
        record["rhs_evaluations"] = int(stats[1])
        records.append(record)
    return pd.DataFrame.from_records(records)


def _progress(total, enabled):
    from tqdm.auto import tqdm

    return tqdm(total=total, disable=not enabled, unit="run", leave=False)
