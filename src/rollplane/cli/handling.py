"""``rollplane handling``: the standard handling and rollover tests with their metrics.

Runs HANDLING.md 5 (:func:`rollplane.studies.handling.handling_study`) for two damper pairs and
writes into ``--out DIR``: ``handling.json`` (the metrics under ``ramp_steer``, ``step_steer``,
``frequency_response``, ``sine_with_dwell``, ``fishhook``, ``lane_change``, ``rollover``), every
figure as PNG + SVG with its CSV, ``summary.md`` and a self-contained ``report.html``; the folder is
replaced as a whole, atomically (docs/handling_tests.md).
"""
from __future__ import annotations

import time

from . import CommandError, add_vehicle_option, vehicle_from_args


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "handling", help="run the handling and rollover tests (ISO 4138, ISO 7401, FMVSS 126, "
                         "fishhook, ISO 3888-2, tilt table) for two damper pairs",
        description="Run the standard handling and rollover tests on the full vehicle (ramp "
                    "steer, step steer, frequency response, sine with dwell, fishhook, lane "
                    "change, tilt table) for two damper pairs side by side; write handling.json, "
                    "the figures (PNG, SVG) with their data (CSV), summary.md and a "
                    "self-contained report.html into DIR (replacing an earlier result there "
                    "atomically).")
    add_vehicle_option(parser)
    parser.add_argument("--dampers", default=None, metavar="SPEC,SPEC",
                        help="the damper pairs compared (one on all four struts each): names of "
                             "the vehicle file's dampers or bilinear:ZETA_C:RHO (default "
                             "linear,bilinear_0.1_5)")
    parser.add_argument("--tests", default=None, metavar="TEST,TEST",
                        help="run only these tests (ramp_steer always runs: its A scales the "
                             "others): ramp_steer, step_steer, frequency_response, "
                             "sine_with_dwell, fishhook, lane_change, rollover (default all)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    parser.set_defaults(handler=run)


def parse_dampers(text):
    """``NAME`` or ``bilinear:ZETA_C:RHO`` items, comma-separated -> the study's damper specs."""
    specs = []
    for item in (part.strip() for part in text.split(",")):
        if not item:
            continue
        if ":" in item:
            kind, *numbers = item.split(":")
            if kind not in ("bilinear", "linear") or len(numbers) != 2:
                raise CommandError(f"--dampers: expected NAME or bilinear:ZETA_C:RHO, got "
                                   f"{item!r}")
            try:
                zeta_c, rho = (float(x) for x in numbers)
            except ValueError:
                raise CommandError(f"--dampers: ZETA_C and RHO must be numbers, got "
                                   f"{item!r}") from None
            specs.append({"damper": kind, "zeta_c": zeta_c, "rho": rho})
        else:
            specs.append(item)
    if not specs:
        raise CommandError("--dampers: give at least one damper")
    return specs


def run(args):
    from ..writers.handling import check_handling_folder, metric_table, write_handling
    from ..studies.handling import DEFAULT_DAMPERS, TESTS, handling_study

    dampers = DEFAULT_DAMPERS if args.dampers is None else parse_dampers(args.dampers)
    tests = TESTS if args.tests is None else tuple(
        name.strip() for name in args.tests.split(",") if name.strip())
    unknown = [name for name in tests if name not in TESTS]
    if unknown or not tests:
        raise CommandError(f"--tests: expected names of {', '.join(TESTS)}, got "
                           f"{args.tests!r}")
    check_handling_folder(args.out)
    if args.model == "half":
        raise CommandError("--model half: the handling tests need the full vehicle "
                           "(--model full)")
    if args.vehicle is None:
        args.model = "full"
    vehicle = vehicle_from_args(args)
    if vehicle.model != "full":
        raise CommandError(f"--vehicle {args.vehicle}: the handling tests need a full vehicle "
                           "(model = \"full\")")
    start = time.perf_counter()
    study = handling_study(vehicle, dampers=dampers, tests=tests, progress=not args.quiet)
    write_handling(study, args.out)
    if args.quiet:
        return
    print(f"rollplane handling: {vehicle.name}, dampers {', '.join(study.dampers.values())}, "
          f"{time.perf_counter() - start:.1f} s")
    for test in TESTS:
        if not study.metrics[test]:
            continue
        print(f"\n{test}:")
        print(metric_table(study, test).to_string(index=False))
    print(f"\nwritten: {args.out}/report.html (handling.json, summary.md, figures .png/.svg/.csv)")
