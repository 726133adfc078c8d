"""``rollplane reproduce``: the paper's Figs. 3-9, their data, summary tables and a report.

Writes into ``--out DIR``: ``fig3.png|svg|csv`` ... ``fig9``, ``summary.json``, ``summary.md``
and ``report.html`` (with ``--preset both`` also ``presets_sweep`` and ``presets_lateral``), see
docs/studies.md. The folder is replaced as a whole, atomically.
"""
from __future__ import annotations

import sys
import time

from . import CommandError, add_vehicle_option, parse_range


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "reproduce", help="run the paper's analyses: Figs. 3-9, tables, summary and report",
        description="Run the analyses of the paper (STUDIES.md): bump and pothole at the right "
                    "wheel over a speed sweep, time histories at 3 m/s and a rounded-step "
                    "lateral acceleration, for the three dampers; write the figures (PNG, SVG) "
                    "with their data (CSV), summary.json, summary.md and a self-contained "
                    "report.html into DIR (replacing an earlier result there atomically).")
    add_vehicle_option(parser)
    parser.add_argument("--preset", choices=("paper", "exact", "both"), default="paper",
                        help="model preset; 'both' adds figures comparing paper and exact "
                             "(default: paper)")
    parser.add_argument("--speeds", default="3:15:0.5", metavar="START:STOP:STEP",
                        help="forward speeds of the sweep [m/s], inclusive (default 3:15:0.5)")
    parser.add_argument("--dampers", default=None, metavar="NAME,NAME,...",
                        help="damper names of the vehicle file to compare (default "
                             "linear,bilinear_0.2_2,bilinear_0.1_5)")
    parser.add_argument("--amplitude", type=float, default=None, metavar="Z0",
                        help="bump height / pothole depth z_0max [m] (default 0.05)")
    parser.add_argument("--a-max", type=float, default=None, metavar="A",
                        help="lateral acceleration A_max [m/s^2] (default 6)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.add_argument("--quiet", action="store_true", help="no progress bars or summary")
    parser.set_defaults(handler=run)


def run(args):
    from ..studies.reproduce import (DEFAULT_DAMPERS, check_output_folder, headline_tables,
                                     reproduce)
    from ..vehicle import load_vehicle

    speeds = parse_range(args.speeds, "speeds")
    dampers = DEFAULT_DAMPERS if args.dampers is None else tuple(
        name.strip() for name in args.dampers.split(",") if name.strip())
    if not dampers:
        raise CommandError("--dampers: give at least one damper name")
    check_output_folder(args.out)
    vehicle = load_vehicle(args.vehicle)
    start = time.perf_counter()
    reproduction = reproduce(vehicle, preset=args.preset, speeds=speeds, dampers=dampers,
                             amplitude=args.amplitude, a_max=args.a_max,
                             progress=not args.quiet, out=args.out)
    elapsed = time.perf_counter() - start
    if args.quiet:
        return
    tables = headline_tables(reproduction)
    tables.pop("_captions")
    print(f"rollplane reproduce: {reproduction.summary['vehicle']}, "
          f"{', '.join(reproduction.presets)} preset, {len(speeds)} speeds "
          f"{min(speeds):g}-{max(speeds):g} m/s, {elapsed:.1f} s")
    for key, title in (("peaks", f"peaks at {reproduction.settings['history_speed_m_s']:g} m/s"),
                       ("liftoff", "lift-off speed"), ("lateral", "lateral step")):
        print(f"\n{title}:")
        print(tables[key].to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    print(f"\nwritten: {args.out}/report.html (figures fig3..fig9 .png/.svg/.csv, "
          "summary.json, summary.md)", file=sys.stdout)
