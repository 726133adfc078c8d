"""``rollplane modes`` (natural frequencies, damping ratios, mode shapes) and ``rollplane frf``
(frequency responses from the road, Bode plots): thin layers over :mod:`rollplane.linear`."""
from __future__ import annotations

import json
import math
from pathlib import Path

from . import CommandError, add_damper_options, add_preset_option, add_vehicle_option


def _add_linearization_options(parser):
    add_vehicle_option(parser)
    add_preset_option(parser)
    add_damper_options(parser)
    parser.add_argument("--a-y", type=float, default=0.0, metavar="A",
                        help="steady lateral acceleration of the operating point [m/s^2] "
                             "(default 0: static equilibrium)")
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
                    "replaced by its energy-equivalent linear damper (MODEL.md 3.3).")
    _add_linearization_options(parser)
    parser.add_argument("--json", action="store_true",
                        help='print JSON: {"modes": [{"name", "f_n_Hz", "zeta", "f_damped_Hz", '
                             '"shape", ...}], ...}')
    parser.set_defaults(handler=run_modes)

    parser = subparsers.add_parser(
        "frf", help="frequency responses from the road (Bode plots, CSV)",
        description="Frequency responses of the linearized model from the road displacement "
                    "under each wheel, in phase (heave), anti phase (roll: left up, right down), "
                    "left only and right only. Writes DIR/frf.csv (f_Hz, then "
                    "<output>_<excitation>_mag [unit/m] and _phase_deg), DIR/frf.png/.svg, "
                    "DIR/modes.json and DIR/linear_model.json (A, B, C, D).")
    _add_linearization_options(parser)
    parser.add_argument("--output", default="z_s_ddot,roll_deg,camber_L_deg,nlt", metavar="LIST",
                        help="comma-separated outputs (model column names; nlt is the signed "
                             "load transfer) (default: z_s_ddot,roll_deg,camber_L_deg,nlt)")
    parser.add_argument("--fmin", type=float, default=0.1, metavar="HZ",
                        help="lowest frequency [Hz] (default 0.1)")
    parser.add_argument("--fmax", type=float, default=30.0, metavar="HZ",
                        help="highest frequency [Hz] (default 30)")
    parser.add_argument("--points", type=int, default=400, metavar="N",
                        help="number of frequencies, log-spaced (default 400)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.set_defaults(handler=run_frf)


def _linear_model(args, outputs=None):
    from ..linear import DEFAULT_OUTPUTS, linearize
    from ..vehicle import load_vehicle

    vehicle = load_vehicle(args.vehicle)
    return linearize(vehicle, preset=args.preset, damper=args.damper, zeta_c=args.zeta_c,
                     rho=args.rho, a_y=args.a_y, outputs=outputs or DEFAULT_OUTPUTS,
                     tire_damping=not args.no_tire_damping,
                     velocity_amplitude=args.velocity_amplitude)


def _modes_document(linear_model, found):
    return {
        "vehicle": linear_model.vehicle_name, "preset": linear_model.preset,
        "dampers": linear_model.dampers, "tire_damping": linear_model.tire_damping,
        "a_y_m_s2": linear_model.operating_point.inputs["a_y"],
        "modes": [mode.to_dict() for mode in found],
    }


def _describe_dampers(linear_model):
    parts = []
    for side, info in linear_model.dampers.items():
        coefficient = f"{info['linear_coefficient_N_s_m']:.1f} N s/m"
        if info["method"] == "linear":
            parts.append(f"{info['damper']} ({coefficient})")
        elif info["method"] == "undamped":
            parts.append(f"{info['damper']} removed (undamped)")
        else:
            parts.append(f"{info['damper']} as {info['method']} linear {coefficient}")
    left, right = parts
    return left if left == right else f"left {left}; right {right}"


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
    print(f"modes of {linear_model.vehicle_name}")
    print(f"  {linear_model.preset} preset, damper {_describe_dampers(linear_model)}, tire damping "
          f"{'on' if linear_model.tire_damping else 'off'}, a_y = "
          f"{linear_model.operating_point.inputs['a_y']:g} m/s^2")
    header = (f"  {'mode':<16s}{'f_n [Hz]':>10s}{'zeta [-]':>10s}{'f_d [Hz]':>10s}   "
              f"{'z_s [m]':>12s}{'phi_s [rad]':>12s}{'z_uL [m]':>12s}{'z_uR [m]':>12s}")
    print(header)
    for mode in found:
        shape = "".join(f"{_shape_text(mode.shape[name]):>12s}"
                        for name in ("z_s", "phi_s", "z_uL", "z_uR"))
        print(f"  {mode.name:<16s}{mode.natural_frequency:10.4f}{mode.damping_ratio:10.4f}"
              f"{mode.damped_frequency:10.4f}   {shape}")
    print("  mode shapes: per unit of the dominant coordinate (m or rad); a value @phase [deg] "
          "where not in or out of phase")


def run_modes(args):
    from ..linear import modes
    from ..results import _jsonable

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
    found = modes(linear_model)
    response = frequency_response(linear_model, frequencies)
    out = Path(args.out)
    response.to_csv(out / "frf.csv")
    write_json(out / "modes.json", _modes_document(linear_model, found))
    write_json(out / "linear_model.json", linear_model.to_dict())
    plots.save_figure(bode_figure(response, modes=found, title=_frf_title(linear_model)),
                      out / "frf")
    print_modes_table(linear_model, found)
    print(f"frequency responses of {', '.join(outputs)} at {frequencies.size} frequencies "
          f"({args.fmin:g}-{args.fmax:g} Hz) -> {out}/frf.csv, frf.png")


def _frf_title(linear_model):
    a_y = linear_model.operating_point.inputs["a_y"]
    return (f"Frequency response from the road, {linear_model.preset} preset, damper "
            f"{_describe_dampers(linear_model)}"
            + (f", a_y = {a_y:g} m/s$^2$" if a_y else ""))
