"""``rollplane validate``: the model against an independent multibody engine (Exudyn).

Writes into ``--out DIR``: ``validation.json`` (worst differences, per-case and per-measure
tables), ``differences.csv``, overlay and difference figures per case (PNG, SVG) and
``report.html``; see docs/validation.md. The folder is replaced as a whole, atomically.
"""
from __future__ import annotations

from . import CommandError, add_vehicle_option, vehicle_from_args


def add_parser(subparsers):
    from ..validate import CASE_NAMES, ENGINES, FULL_CASE_NAMES

    parser = subparsers.add_parser(
        "validate", help="cross-check the presets against an independent multibody engine",
        description="Build the vehicle as an independent multibody system (Exudyn; needs "
                    "rollplane[validate]), run the validation cases with it and with the exact "
                    "and paper presets, and write the largest differences per case and measure "
                    "(validation.json, differences.csv), overlay figures and report.html into "
                    "DIR (replacing an earlier result there atomically).")
    add_vehicle_option(parser)
    parser.add_argument("--engine", default="exudyn", metavar="NAME",
                        help=f"multibody engine: {', '.join(ENGINES)} (default exudyn)")
    parser.add_argument("--cases", default=None, metavar="NAME,NAME,...",
                        help=f"cases to run (default all of the model's; half-car: "
                             f"{', '.join(CASE_NAMES)}; full vehicle: "
                             f"{', '.join(FULL_CASE_NAMES)})")
    parser.add_argument("--duration", type=float, default=3.0, metavar="T",
                        help="simulated time of every case [s] (default 3)")
    parser.add_argument("--step", type=float, default=None, metavar="H",
                        help="multibody integration step [s] (default 1e-4, 2.5e-5 where a "
                             "wheel lifts off); must divide 1 ms")
    parser.add_argument("--no-step-study", action="store_true",
                        help="do not repeat lift-off cases at coarser steps")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.add_argument("--quiet", action="store_true", help="no progress or summary")
    parser.set_defaults(handler=run)


def run(args):
    from ..validate import ENGINES, check_output_folder, resolve_cases, validate, write_validation

    if args.engine not in ENGINES:
        raise CommandError(f"--engine: unknown engine {args.engine!r} (one of "
                           f"{', '.join(ENGINES)})")
    for name, value in (("duration", args.duration), ("step", args.step)):
        if value is not None and not value > 0:
            raise CommandError(f"--{name}: must be > 0, got {value}")
    check_output_folder(args.out)
    vehicle = vehicle_from_args(args)
    cases = None if args.cases is None else [c.strip() for c in args.cases.split(",")
                                             if c.strip()]
    try:
        cases = resolve_cases(cases, vehicle.model)
    except ValueError as exc:
        raise CommandError(f"--{exc}") from None
    try:
        validation = validate(vehicle, engine=args.engine, cases=cases, duration=args.duration,
                              step=args.step, step_study=not args.no_step_study,
                              progress=not args.quiet)
    except ImportError as exc:
        raise CommandError(str(exc)) from None
    write_validation(validation, args.out)
    if args.quiet:
        return
    s = validation.summary
    print(f"rollplane validate: {s['vehicle']}, engine {s['engine']} {s['engine_version']}")
    print(f"{'case':<22}{'exact max rel':>15}{'paper max rel':>15}  lift-off")
    for c in s["cases"]:
        print(f"{c['name']:<22}{c['exact_max_rel_diff']:>15.2e}{c['paper_max_rel_diff']:>15.2e}"
              f"  {'yes' if c['lift_off'] else 'no'}")
    print(f"worst: exact {s['exact_max_rel_diff']:.2e}, paper {s['paper_max_rel_diff']:.2e} "
          f"(tolerance {s['tolerance']:.0e})  -> {args.out}/report.html")
