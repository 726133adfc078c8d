"""``rollplane modes`` (natural frequencies, damping ratios, mode shapes) and ``rollplane frf``
(frequency responses from the road, Bode plots): thin layers over :mod:`rollplane.linear`, for the
half-car and the full vehicle (``--model full`` or a full-vehicle ``--vehicle`` file)."""
from __future__ import annotations

import json
import math
from pathlib import Path

from ..linear import coordinate_unit
from . import (CommandError, add_damper_options, add_preset_option, add_vehicle_option,
               vehicle_from_args)


def _add_linearization_options(parser):
    add_vehicle_option(parser)
    add_preset_option(parser)
    add_damper_options(parser)
    parser.add_argument("--a-y", type=float, default=0.0, metavar="A",
                        help="steady lateral acceleration of the operating point [m/s^2] "
                             "(default 0: static equilibrium)")
    parser.add_argument("--a-x", type=float, default=0.0, metavar="A",
                        help="steady longitudinal acceleration of the operating point [m/s^2] "
                             "(full vehicle only; braking < 0; default 0)")
    parser.add_argument("--velocity-amplitude", type=float, default=None, metavar="V",
                        help="linearize the damper by its describing function at this strut "
                             "velocity amplitude [m/s] (default: energy-equivalent linear damper)")
    parser.add_argument("--no-tire-damping", action="store_true",
                        help="leave out the tire vertical damping C_t")


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "modes", help="natural frequencies, damping ratios and mode shapes (linearized model)",
        description="Linearize the model about its operating point (static equilibrium, or "
                    "steady cornering with --a-y) and print its modes: natural frequency, "
                    "damping ratio, damped frequency and mode shape. An asymmetric damper is "
                    "replaced by its energy-equivalent linear damper (MODEL.md 3.3). A full "
                    "vehicle has seven modes (heave, pitch, roll, four wheel hops) and the node "
                    "of the bounce-pitch pair (x station where the body does not move "
                    "vertically, forward from the CG; FULLCAR.md 7.5).")
    _add_linearization_options(parser)
    parser.add_argument("--speed", type=float, default=None, metavar="V",
                        help="full vehicle: the modes of the handling model (HANDLING.md) "
                             "linearized about straight running at V [m/s]: the yaw/sideslip "
                             "pair, the tires' lags and the body modes (X, Y, psi ignorable "
                             "and dropped, the speed held)")
    parser.add_argument("--json", action="store_true",
                        help='print JSON: {"modes": [{"name", "f_n_Hz", "zeta", "f_damped_Hz", '
                             '"shape", "node_x_m", ...}], ...}')
    parser.set_defaults(handler=run_modes)

    parser = subparsers.add_parser(
        "frf", help="frequency responses from the road (Bode plots, CSV)",
        description="Frequency responses of the linearized model from the road displacement "
                    "under each wheel, in phase (heave), anti phase (roll: left up, right down), "
                    "left only and right only; a full vehicle's rear wheels meet the front "
                    "wheels' road a wheelbase later (L/V at --speed), and front only / rear only "
                    "excite one axle. Writes DIR/frf.csv (f_Hz, then "
                    "<output>_<excitation>_mag [unit/m] and _phase_deg), DIR/frf.png/.svg, "
                    "DIR/modes.json and DIR/linear_model.json (A, B, C, D).")
    _add_linearization_options(parser)
    parser.add_argument("--output", default=None, metavar="LIST",
                        help="comma-separated outputs (model column names; nlt, nlt_front, "
                             "nlt_rear are the signed load transfers) (default: half-car "
                             "z_s_ddot,roll_deg,camber_L_deg,nlt; full vehicle "
                             "z_s_ddot,pitch_deg,roll_deg,camber_FL_deg,nlt_front)")
    parser.add_argument("--speed", type=float, default=None, metavar="V",
                        help="full vehicle: forward speed [m/s] of the wheelbase delay L/V of "
                             "the rear wheels' road (default 20)")
    parser.add_argument("--fmin", type=float, default=0.1, metavar="HZ",
                        help="lowest frequency [Hz] (default 0.1)")
    parser.add_argument("--fmax", type=float, default=30.0, metavar="HZ",
                        help="highest frequency [Hz] (default 30)")
    parser.add_argument("--points", type=int, default=400, metavar="N",
                        help="number of frequencies, log-spaced (default 400)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.set_defaults(handler=run_frf)


def _linear_model(args, outputs=None):
    from ..linear import linearize

    vehicle = vehicle_from_args(args)
    if vehicle.model != "full" and args.a_x:
        raise CommandError("--a-x: applies only to a full vehicle (--model full)")
    return linearize(vehicle, preset=args.preset, damper=args.damper, zeta_c=args.zeta_c,
                     rho=args.rho, a_y=args.a_y, outputs=outputs,
                     tire_damping=not args.no_tire_damping,
                     velocity_amplitude=args.velocity_amplitude,
                     **({"a_x": args.a_x} if vehicle.model == "full" else {}))


def _modes_document(linear_model, found):
    inputs = linear_model.operating_point.inputs
    document = {
        "vehicle": linear_model.vehicle_name, "model": linear_model.model,
        "preset": linear_model.preset,
        "dampers": linear_model.dampers, "tire_damping": linear_model.tire_damping,
        "a_y_m_s2": inputs["a_y"],
    }
    if "a_x" in inputs:
        document["a_x_m_s2"] = inputs["a_x"]
    document["modes"] = [mode.to_dict() for mode in found]
    return document


def _describe_dampers(linear_model):
    parts = {}
    for place, info in linear_model.dampers.items():
        coefficient = f"{info['linear_coefficient_N_s_m']:.1f} N s/m"
        if info["method"] == "linear":
            parts[place] = f"{info['damper']} ({coefficient})"
        elif info["method"] == "undamped":
            parts[place] = f"{info['damper']} removed (undamped)"
        else:
            parts[place] = f"{info['damper']} as {info['method']} linear {coefficient}"
    texts = list(parts.values())
    if all(text == texts[0] for text in texts):
        return texts[0]
    if linear_model.model == "full" and parts["FL"] == parts["FR"] and parts["RL"] == parts["RR"]:
        return f"front {parts['FL']}; rear {parts['RL']}"
    return "; ".join(f"{place} {text}" for place, text in parts.items())


def _shape_text(value):
    """A mode-shape entry: signed amplitude when (nearly) in or out of phase, else with phase."""
    magnitude = abs(value)
    if magnitude < 5e-5:
        return "0"
    phase = math.degrees(math.atan2(value.imag, value.real))
    if abs(phase) <= 10.0:
        return f"{magnitude:+.4f}"
    if abs(phase) >= 170.0:
        return f"{-magnitude:+.4f}"
    return f"{magnitude:.4f}@{phase:+.0f}"


def print_modes_table(linear_model, found):
    """Print the modes as a table (one line per mode)."""
    from ..linear import coordinate_unit

    inputs = linear_model.operating_point.inputs
    accelerations = ", ".join(f"{name} = {inputs[name]:g}" for name in ("a_y", "a_x")
                              if name in inputs)
    print(f"modes of {linear_model.vehicle_name}")
    print(f"  {linear_model.preset} preset, damper {_describe_dampers(linear_model)}, tire damping "
          f"{'on' if linear_model.tire_damping else 'off'}, {accelerations} m/s^2")
    full = linear_model.model == "full"
    width = 22 if full else 16
    column = 14 if full else 12
    coordinates = linear_model.coordinate_names
    header = (f"  {'mode':<{width}s}{'f_n [Hz]':>10s}{'zeta [-]':>10s}{'f_d [Hz]':>10s}"
              + (f"{'node x [m]':>12s}" if full else "") + "   "
              + "".join(f"{name + ' [' + coordinate_unit(name) + ']':>{column}s}"
                        for name in coordinates))
    print(header)
    for mode in found:
        shape = "".join(f"{_shape_text(mode.shape[name]):>{column}s}" for name in coordinates)
        node = ""
        if full:
            node = f"{'-' if mode.node_x_m is None else format(mode.node_x_m, '+.3f'):>12s}"
        print(f"  {mode.name:<{width}s}{mode.natural_frequency:10.4f}{mode.damping_ratio:10.4f}"
              f"{mode.damped_frequency:10.4f}{node}   {shape}")
    print("  mode shapes: per unit of the dominant coordinate (m or rad); a value @phase [deg] "
          "where not in or out of phase")
    if full:
        print("  node x: station of the bounce-pitch mode's centre of oscillation, forward from "
              "the CG (front axle at +a, rear at -b; FULLCAR.md 7.5)")


def _handling_modes(args):
    from ..linear import handling_modes, linearize_handling
    from ..results import _jsonable

    vehicle = vehicle_from_args(args)
    if vehicle.model != "full":
        raise CommandError("--speed: the handling model's modes need a full vehicle "
                           "(--model full)")
    if args.a_y or args.a_x:
        raise CommandError("--a-y/--a-x: the handling model is linearized about straight "
                           "running at --speed (no steady acceleration)")
    if not (math.isfinite(args.speed) and args.speed > 0):
        raise CommandError(f"--speed: must be a forward speed > 0 [m/s], got {args.speed:g}")
    model = linearize_handling(vehicle, speed=args.speed, preset=args.preset,
                               damper=args.damper, zeta_c=args.zeta_c, rho=args.rho,
                               tire_damping=not args.no_tire_damping,
                               velocity_amplitude=args.velocity_amplitude)
    found = handling_modes(model)
    if args.json:
        document = {"vehicle": model.vehicle_name, "model": "handling", "preset": model.preset,
                    "speed_m_s": model.speed, "dampers": model.dampers,
                    "tire_damping": model.tire_damping,
                    "states": list(model.state_names),
                    "dropped_states": ["X", "Y", "psi", "u"],
                    "modes": [mode.to_dict() for mode in found]}
        print(json.dumps(_jsonable(document), indent=2, allow_nan=False))
        return
    names = model.coordinate_names + ("v", "r")
    print(f"modes of the handling model of {model.vehicle_name} at {model.speed:g} m/s "
          f"({model.speed * 3.6:.0f} km/h), straight running")
    print(f"  {model.preset} preset, tire damping {'on' if model.tire_damping else 'off'}; "
          "X, Y, psi ignorable and dropped, u held")
    print(f"  {'mode':<22s}{'kind':>12s}{'f_n [Hz]':>10s}{'zeta [-]':>10s}{'f_d [Hz]':>10s}   "
          + "".join(f"{name + ' [' + coordinate_unit(name) + ']':>14s}" for name in names))
    for mode in found:
        shape = "".join(f"{_shape_text(mode.shape[name]):>14s}" for name in names)
        print(f"  {mode.name:<22s}{mode.kind:>12s}{mode.natural_frequency:10.4f}"
              f"{mode.damping_ratio:10.4f}{mode.damped_frequency:10.4f}   {shape}")
    print("  overdamped: f_n = sqrt(l1 l2) / 2 pi of the two real eigenvalues; first_order (a "
          "tire's lag): f_n = |l| / 2 pi, zeta 1")


def run_modes(args):
    from ..linear import modes
    from ..results import _jsonable

    if args.speed is not None:
        return _handling_modes(args)
    linear_model = _linear_model(args)
    found = modes(linear_model)
    if args.json:
        print(json.dumps(_jsonable(_modes_document(linear_model, found)), indent=2,
                         allow_nan=False))
        return
    print_modes_table(linear_model, found)


def run_frf(args):
    from .. import plots
    from ..linear import frequency_grid, frequency_response, modes
    from ..plots.linear import bode_figure
    from ..results import write_json

    outputs = None
    if args.output is not None:
        outputs = [name.strip() for name in args.output.split(",") if name.strip()]
        if not outputs:
            raise CommandError("--output: give at least one output name")
    try:
        frequencies = frequency_grid(args.fmin, args.fmax, args.points)
    except ValueError as exc:
        raise CommandError(f"--fmin/--fmax/--points: {exc}") from None
    try:
        linear_model = _linear_model(args, outputs)
    except ValueError as exc:
        if str(exc).startswith("outputs:"):
            raise CommandError(f"--output: {str(exc)[len('outputs: '):]}") from None
        raise
    if linear_model.model != "full" and args.speed is not None:
        raise CommandError("--speed: applies only to a full vehicle (the wheelbase delay of the "
                           "rear wheels' road)")
    speed = None
    if linear_model.model == "full":
        speed = 20.0 if args.speed is None else args.speed
        if not (math.isfinite(speed) and speed > 0):
            raise CommandError(f"--speed: must be a forward speed > 0 [m/s], got {args.speed:g}")
    found = modes(linear_model)
    response = frequency_response(linear_model, frequencies, speed=speed)
    out = Path(args.out)
    document = _modes_document(linear_model, found)
    if speed is not None:
        document["speed_m_s"] = speed
    response.to_csv(out / "frf.csv")
    write_json(out / "modes.json", document)
    write_json(out / "linear_model.json", linear_model.to_dict())
    plots.save_figure(bode_figure(response, modes=found, title=_frf_title(linear_model, speed)),
                      out / "frf")
    print_modes_table(linear_model, found)
    delay = (f", rear wheels {linear_model.delay(speed) * 1e3:.0f} ms behind the front at "
             f"{speed:g} m/s" if speed is not None else "")
    print(f"frequency responses of {', '.join(linear_model.output_names)} at {frequencies.size} "
          f"frequencies ({args.fmin:g}-{args.fmax:g} Hz{delay}) -> {out}/frf.csv, frf.png")


def _frf_title(linear_model, speed=None):
    inputs = linear_model.operating_point.inputs
    steady = "".join(f", {name} = {inputs[name]:g} m/s$^2$" for name in ("a_y", "a_x")
                     if inputs.get(name))
    return (f"Frequency response from the road, {linear_model.preset} preset, damper "
            f"{_describe_dampers(linear_model)}" + steady
            + (f", {speed:g} m/s (wheelbase delay)" if speed is not None else ""))
