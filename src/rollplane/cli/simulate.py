"""``rollplane simulate``: one run, written as timeseries.csv, peaks.json and a figure."""
from __future__ import annotations

from pathlib import Path

from . import CommandError, add_damper_options, add_preset_option, add_vehicle_option


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "simulate", help="simulate one run (bump, pothole or lateral input)",
        description="Simulate one run from static equilibrium and write DIR/timeseries.csv, "
                    "DIR/peaks.json (signed peak of every column) and DIR/timeseries.png.")
    add_vehicle_option(parser)
    add_preset_option(parser)
    parser.add_argument("--input", required=True, choices=("bump", "pothole", "lateral"),
                        help="road pulse (Eq. 19) or rounded-step lateral acceleration (Eq. 20)")
    parser.add_argument("--speed", type=float, default=3.0, metavar="V",
                        help="forward speed [m/s] (default 3)")
    parser.add_argument("--amplitude", type=float, default=None, metavar="Z0",
                        help="pulse height/depth z_0max [m] (default 0.05)")
    parser.add_argument("--x-d", type=float, default=None, metavar="XD",
                        help="pulse length x_d [m] (default 0.4)")
    parser.add_argument("--wheel", choices=("right", "left", "both"), default=None,
                        help="wheel(s) meeting the pulse (default right)")
    parser.add_argument("--a-max", type=float, default=None, metavar="A",
                        help="lateral acceleration A_max [m/s^2] (default 6)")
    parser.add_argument("--sigma", type=float, default=None, metavar="S",
                        help="rise-rate parameter of the lateral step [1/s] (default 10)")
    add_damper_options(parser)
    parser.add_argument("--duration", type=float, default=None, metavar="T",
                        help="simulated time [s] (default 3 for road inputs, 4 for lateral)")
    parser.add_argument("--output-rate", type=float, default=1000.0, metavar="HZ",
                        help="output samples per second (default 1000)")
    parser.add_argument("--rtol", type=float, default=None, help="integrator relative tolerance")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.set_defaults(handler=run)


def run(args):
    from .. import plots
    from ..results import write_json
    from ..solve import DEFAULT_RTOL, simulate
    from ..vehicle import load_vehicle

    vehicle = load_vehicle(args.vehicle)
    duration = args.duration if args.duration is not None else (
        4.0 if args.input == "lateral" else 3.0)
    result = simulate(vehicle, preset=args.preset, input=args.input, speed=args.speed,
                      amplitude=args.amplitude, wheel=args.wheel, x_d=args.x_d, a_max=args.a_max,
                      sigma=args.sigma, damper=args.damper, zeta_c=args.zeta_c, rho=args.rho,
                      duration=duration, output_rate=args.output_rate,
                      rtol=args.rtol if args.rtol is not None else DEFAULT_RTOL)
    if not result.ok:
        raise CommandError(result.message)
    out = Path(args.out)
    result.to_csv(out / "timeseries.csv")
    write_json(out / "peaks.json", result.peaks())
    plots.save_figure(plots.timeseries_figure(result), out / "timeseries")
    peaks = result.peaks()
    print(f"{args.input} at {args.speed:g} m/s, {result.metadata['damper']}, {args.preset} preset: "
          f"peak z_s_ddot {peaks['z_s_ddot']:+.3f} m/s^2, roll {peaks['roll_deg']:+.3f} deg, "
          f"NLT {peaks['nlt']:.3f}  -> {out}")
