"""``rollplane reproduce``: the paper's Figs. 3-9, their data, summary tables and a report.

Writes into ``--out DIR``: ``fig3.png|svg|csv`` ... ``fig9``, ``summary.json``, ``summary.md``
and ``report.html`` (with ``--preset both`` also ``presets_sweep`` and ``presets_lateral``), see
docs/studies.md. The folder is replaced as a whole, atomically. With ``--model full`` (or a full
vehicle file) the full-vehicle study of :mod:`rollplane.studies.reproduce_full`: the same
analyses with the pulse under the front right wheel, plus braking and the bounce-pitch modes.
The study computes; the folder is written by :mod:`rollplane.writers`.
"""
from __future__ import annotations

import sys
import time

from . import CommandError, add_vehicle_option, parse_range, vehicle_from_args


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "reproduce", help="run the paper's analyses: Figs. 3-9, tables, summary and report",
        description="Run the analyses of the paper (STUDIES.md): bump and pothole at the right "
                    "wheel over a speed sweep, time histories at 3 m/s and a rounded-step "
                    "lateral acceleration, for the three dampers; write the figures (PNG, SVG) "
                    "with their data (CSV), summary.json, summary.md and a self-contained "
                    "report.html into DIR (replacing an earlier result there atomically). "
                    "With --model full (or a full vehicle file): the same on the whole vehicle "
                    "(pulse under the front right wheel, the rear wheel meeting it a wheelbase "
                    "later), plus a braking step (pitch, axle dive) and the bounce-pitch modes.")
    add_vehicle_option(parser)
    parser.add_argument("--preset", choices=("paper", "exact", "both"), default="paper",
                        help="model preset; 'both' (half-car only) adds figures comparing paper "
                             "and exact (default: paper)")
    parser.add_argument("--speeds", default="3:15:0.5", metavar="START:STOP:STEP",
                        help="forward speeds of the sweep [m/s], inclusive (default 3:15:0.5)")
    parser.add_argument("--dampers", default=None, metavar="NAME,NAME,...",
                        help="damper names of the vehicle file to compare (default "
                             "linear,bilinear_0.2_2,bilinear_0.1_5)")
    parser.add_argument("--amplitude", type=float, default=None, metavar="Z0",
                        help="bump height / pothole depth z_0max [m] (default 0.05)")
    parser.add_argument("--a-max", type=float, default=None, metavar="A",
                        help="lateral acceleration A_max [m/s^2] (default 6)")
    parser.add_argument("--a-x", type=float, default=None, metavar="A",
                        help="full vehicle: longitudinal acceleration of the braking step "
                             "[m/s^2] (default -6)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.add_argument("--quiet", action="store_true", help="no progress bars or summary")
    parser.set_defaults(handler=run)


def run(args):
    from ..studies.reproduce import DEFAULT_DAMPERS, reproduce
    from ..studies.reproduce_full import reproduce_full
    from ..writers import reproduce_full as full_writer
    from ..writers.reproduce import check_output_folder, headline_tables, write_reproduction

    speeds = parse_range(args.speeds, "speeds")
    dampers = DEFAULT_DAMPERS if args.dampers is None else tuple(
        name.strip() for name in args.dampers.split(",") if name.strip())
    if not dampers:
        raise CommandError("--dampers: give at least one damper name")
    check_output_folder(args.out)
    vehicle = vehicle_from_args(args)
    full = vehicle.model == "full"
    if full and args.preset == "both":
        raise CommandError("--preset both: the full-vehicle study runs one preset (paper or "
                           "exact)")
    if not full and args.a_x is not None:
        raise CommandError("--a-x: the braking step is part of the full-vehicle study "
                           "(--model full)")
    start = time.perf_counter()
    if full:
        reproduction = reproduce_full(
            vehicle, preset=args.preset, speeds=speeds, dampers=dampers,
            amplitude=args.amplitude, a_max=args.a_max, a_x=args.a_x, progress=not args.quiet)
        full_writer.write_full_reproduction(reproduction, args.out, progress=not args.quiet)
    else:
        reproduction = reproduce(vehicle, preset=args.preset, speeds=speeds, dampers=dampers,
                                 amplitude=args.amplitude, a_max=args.a_max,
                                 progress=not args.quiet)
        write_reproduction(reproduction, args.out, progress=not args.quiet)
    elapsed = time.perf_counter() - start
    if args.quiet:
        return
    tables = (full_writer.headline_tables if full else headline_tables)(reproduction)
    tables.pop("_captions")
    presets = [reproduction.preset] if full else list(reproduction.presets)
    print(f"rollplane reproduce: {reproduction.summary['vehicle']}, "
          f"{', '.join(presets)} preset, {len(speeds)} speeds "
          f"{min(speeds):g}-{max(speeds):g} m/s, {elapsed:.1f} s")
    titles = {"peaks": f"peaks at {reproduction.settings['history_speed_m_s']:g} m/s",
              "liftoff": "lift-off speed", "lateral": "lateral step",
              "braking": "braking step (pitch positive nose down, dive positive down)",
              "modes": "bounce-pitch modes"}
    for key, title in titles.items():
        if key in tables:
            print(f"\n{title}:")
            print(tables[key].to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    names = ", ".join(full_writer.figure_names(reproduction)) if full else "fig3..fig9"
    print(f"\nwritten: {args.out}/report.html (figures {names} .png/.svg/.csv, "
          "summary.json, summary.md)", file=sys.stdout)
