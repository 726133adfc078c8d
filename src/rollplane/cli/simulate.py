"""``rollplane simulate``: one run, written as timeseries.csv, peaks.json and a figure."""
from __future__ import annotations

from pathlib import Path

from ..inputs import WHEELS
from . import (CommandError, add_damper_options, add_preset_option, add_vehicle_option,
               vehicle_from_args)


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "simulate", help="simulate one run (bump, pothole or lateral input)",
        description="Simulate one run from static equilibrium and write DIR/timeseries.csv, "
                    "DIR/peaks.json (signed peak of every column) and DIR/timeseries.png.")
    add_vehicle_option(parser)
    add_preset_option(parser)
    parser.add_argument("--input", required=True,
                        choices=("bump", "pothole", "lateral", "braking", "ramp-steer",
                                 "step-steer", "sine-steer", "sweep-steer", "sine-dwell",
                                 "fishhook", "lane-change", "tilt-table"),
                        help="road pulse (Eq. 19), rounded-step lateral acceleration (Eq. 20) or, "
                             "for a full vehicle, a rounded step of longitudinal acceleration; "
                             "for a full vehicle with its handling data, a steering input "
                             "(HANDLING.md 3: the handling model) or the tilt table")
    parser.add_argument("--speed", type=float, default=None, metavar="V",
                        help="forward speed [m/s] (default 3; steering inputs 22.2 = 80 km/h)")
    parser.add_argument("--steer", type=float, default=None, metavar="DEG",
                        help="steering inputs: steering-wheel angle [deg], positive right "
                             "(step: the step; sine, sweep, sine-dwell: the amplitude; ramp: "
                             "the largest)")
    parser.add_argument("--steer-rate", type=float, default=None, metavar="DEG_S",
                        help="ramp-steer, step-steer: steering-wheel rate [deg/s] (default 13.5 "
                             "and 400)")
    parser.add_argument("--frequency", type=float, default=None, metavar="HZ",
                        help="sine-steer, sine-dwell: frequency [Hz] (default 0.5 and 0.7)")
    parser.add_argument("--tilt-rate", type=float, default=None, metavar="DEG_S",
                        help="tilt-table: tilt rate [deg/s] (default 0.5)")
    parser.add_argument("--amplitude", type=float, default=None, metavar="Z0",
                        help="pulse height/depth z_0max [m] (default 0.05)")
    parser.add_argument("--x-d", type=float, default=None, metavar="XD",
                        help="pulse length x_d [m] (default 0.4)")
    parser.add_argument("--wheel", choices=WHEELS, default=None, metavar="WHEEL",
                        help="wheel(s) meeting the pulse (default right): half-car right, left, "
                             "both; full vehicle FL, FR, RL, RR, left, right, front, rear, all")
    parser.add_argument("--no-wheelbase-delay", dest="wheelbase_delay", action="store_false",
                        default=None,
                        help="full vehicle: only the named wheels meet the pulse, all at t = 0 "
                             "(default: a rear wheel meets a front wheel's pulse L/V later)")
    parser.add_argument("--a-max", type=float, default=None, metavar="A",
                        help="lateral acceleration A_max [m/s^2] (default 6)")
    parser.add_argument("--a-x", type=float, default=None, metavar="AX",
                        help="full vehicle, --input braking: longitudinal acceleration A_x "
                             "[m/s^2] (default -6: braking; positive accelerates)")
    parser.add_argument("--sigma", type=float, default=None, metavar="S",
                        help="rise-rate parameter of the lateral or longitudinal step [1/s] "
                             "(default 10)")
    add_damper_options(parser)
    parser.add_argument("--duration", type=float, default=None, metavar="T",
                        help="simulated time [s] (default 3 for road inputs, 4 for lateral)")
    parser.add_argument("--output-rate", type=float, default=1000.0, metavar="HZ",
                        help="output samples per second (default 1000)")
    parser.add_argument("--rtol", type=float, default=None, help="integrator relative tolerance")
    parser.add_argument("--max-step", type=float, default=None, metavar="S",
                        help="largest integrator step [s] (default the model's: 0.01, a steering "
                             "run on a flat road 0.02)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.set_defaults(handler=run)


def run(args):
    from .. import models, plots
    from ..results import write_json
    from ..solve import DEFAULT_RTOL, simulate

    vehicle = vehicle_from_args(args)
    mod = models.model_of(vehicle)
    kind = "a full vehicle" if vehicle.model == "full" else "a roll-plane half-car"
    if args.wheel is not None and args.wheel not in mod.WHEELS:
        raise CommandError(f"--wheel {args.wheel}: not a wheel of {kind} (one of "
                           f"{', '.join(mod.WHEELS)})")
    if vehicle.model != "full":
        for option, value in (("--a-x", args.a_x), ("--no-wheelbase-delay", args.wheelbase_delay)):
            if value is not None:
                raise CommandError(f"{option}: applies only to a full vehicle (--model full or a "
                                   "vehicle file with model = \"full\"); this is a half-car")
        if args.input == "braking":
            raise CommandError("--input braking: applies only to a full vehicle (--model full or "
                               "a vehicle file with model = \"full\"); this is a half-car")
    steered = args.input in models.STEERING_INPUTS
    if not steered:
        for option, value in (("--steer", args.steer), ("--steer-rate", args.steer_rate),
                              ("--frequency", args.frequency), ("--tilt-rate", args.tilt_rate)):
            if value is not None:
                raise CommandError(f"{option}: applies only to a steering input (--input "
                                   "step-steer, ...)")
    try:
        models.model_for(vehicle, args.input)
    except ValueError as exc:
        raise CommandError(str(exc)) from None
    default_duration = {"tilt-table": 120.0, "ramp-steer": 12.0, "sweep-steer": 20.0}.get(
        args.input, 5.0 if steered else (4.0 if args.input in ("lateral", "braking") else 3.0))
    duration = args.duration if args.duration is not None else default_duration
    steering_options = (dict(steer=args.steer, steer_rate=args.steer_rate,
                             frequency=args.frequency, tilt_rate=args.tilt_rate)
                        if steered else {})
    result = simulate(vehicle, preset=args.preset, input=args.input, speed=args.speed,
                      amplitude=args.amplitude, wheel=args.wheel, x_d=args.x_d, a_max=args.a_max,
                      sigma=args.sigma, a_x=args.a_x, wheelbase_delay=args.wheelbase_delay,
                      damper=args.damper, zeta_c=args.zeta_c, rho=args.rho,
                      duration=duration, output_rate=args.output_rate,
                      rtol=args.rtol if args.rtol is not None else DEFAULT_RTOL,
                      max_step=args.max_step, **steering_options)
    if result.status == "failed":
        raise CommandError(result.message)
    out = Path(args.out)
    result.to_csv(out / "timeseries.csv")
    write_json(out / "peaks.json", result.peaks())
    plots.save_figure(plots.timeseries_figure(result), out / "timeseries")
    peaks = result.peaks()
    pitch = f", pitch {peaks['pitch_deg']:+.3f} deg" if "pitch_deg" in peaks else ""
    load_transfer = (f"NLT {peaks['nlt']:.3f}" if "nlt" in peaks else
                     f"NLT front {peaks['nlt_front']:.3f} rear {peaks['nlt_rear']:.3f}")
    handling = (f", yaw rate {peaks['r_deg_s']:+.2f} deg/s, a_y {peaks['a_y']:+.2f} m/s^2"
                if "r_deg_s" in peaks else "")
    ended = "" if result.ok else f" ({result.message})"
    print(f"{args.input} at {result.metadata['speed_m_s']:g} m/s, {result.metadata['damper']}, "
          f"{args.preset} preset: peak z_s_ddot {peaks['z_s_ddot']:+.3f} m/s^2, roll "
          f"{peaks['roll_deg']:+.3f} deg{pitch}{handling}, {load_transfer}{ended}  -> {out}")
