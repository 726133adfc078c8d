"""``rollplane kinematics`` (kinematic curves, linkage drawings) and ``rollplane damper``
(force-velocity curves).

Thin layer over :mod:`rollplane.studies.kinematic_curves` and
:mod:`rollplane.studies.damper_curves`: parse the options, call the study, write its folder
(:mod:`rollplane.writers.kinematics`), print a summary.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from . import CommandError, add_damper_options, add_vehicle_option, parse_range, vehicle_from_args

# grid spacing when a range is given as start:stop (a third field start:stop:step overrides)
TRAVEL_STEP_MM = 1.0
ROLL_STEP_DEG = 0.1


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "kinematics", help="suspension kinematic curves (bump, roll) and linkage drawings",
        description="Kinematic curves of the suspension, exact and linearized (paper preset) side "
                    "by side: right-wheel bump/rebound with the chassis fixed (camber, wheel-centre "
                    "and contact-patch lateral shift, strut length and motion ratio, anti-roll-bar "
                    "lever rotation, kingpin inclination, scrub radius; roll-centre height in "
                    "heave) and chassis roll with the wheels at design height (camber of both "
                    "wheels, roll-centre height and lateral migration). Writes DIR/kinematics.csv, "
                    "DIR/roll.csv, DIR/summary.json and figures (bump_curves, roll_curves, "
                    "linkage_bump, linkage_roll; PNG and SVG).")
    add_vehicle_option(parser)
    parser.add_argument("--travel", default="-0.08:0.08", metavar="START:STOP[:STEP]",
                        help="wheel travel range [m], + bump (default -0.08:0.08, "
                             f"{TRAVEL_STEP_MM:g} mm steps)")
    parser.add_argument("--roll", default="-6:6", metavar="START:STOP[:STEP]",
                        help=f"chassis roll range [deg], + right side down (default -6:6, "
                             f"{ROLL_STEP_DEG:g} deg steps)")
    parser.add_argument("--compare-travel", type=float, default=0.05, metavar="T",
                        help="travel [m] at which exact and linearized kinematics are compared "
                             "in summary.json (default 0.05)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.set_defaults(handler=run_kinematics)
    _accept_negative_ranges(parser)

    parser = subparsers.add_parser(
        "damper", help="damper force-velocity curves (CSV + figure)",
        description="Force-velocity curves of dampers (strut deflection rate, compression "
                    "positive) with each damper's energy-equivalent linear line and the "
                    "critical-damping line. Writes DIR/damper.csv (velocity_m_s and one force "
                    "column [N] per damper), DIR/damper_summary.json and DIR/damper.png/.svg. "
                    "Default: every damper of the vehicle file (the default vehicle's are the "
                    "three dampers of STUDIES.md).")
    add_vehicle_option(parser)
    add_damper_options(parser, several=True)
    parser.add_argument("--vmax", type=float, default=1.0, metavar="V",
                        help="largest strut speed [m/s] (default 1.0)")
    parser.add_argument("--points", type=int, default=401, metavar="N",
                        help="points of the velocity grid (default 401; breakpoints are added)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.set_defaults(handler=run_damper)


# "-0.08:0.08" is a value, not an option: argparse before Python 3.13 only recognizes plain
# negative numbers (its private _negative_number_matcher); widen that pattern to ranges
_NEGATIVE_NUMBER_OR_RANGE = re.compile(r"^-\d+$|^-\d*\.\d+$|^-\d*\.?\d*(:[-+]?\d*\.?\d*){1,2}$")


def _accept_negative_ranges(parser):
    if hasattr(parser, "_negative_number_matcher"):
        parser._negative_number_matcher = _NEGATIVE_NUMBER_OR_RANGE


def _sweep(text, option, step, scale):
    """Values of a ``start:stop[:step]`` option, in SI (``scale`` converts the step)."""
    if text.count(":") not in (1, 2):
        raise CommandError(f"--{option}: expected start:stop[:step], got {text!r}")
    values = parse_range(text, option)
    if len(values) == 2:
        start, stop = values
        if not stop > start:
            raise CommandError(f"--{option}: expected start < stop, got {text!r}")
        count = int(round((stop - start) / (step * scale))) + 1
        values = np.linspace(start, stop, max(count, 3))
    if len(values) < 2:
        raise CommandError(f"--{option}: need at least two values, got {text!r}")
    return np.asarray(values, dtype=float)


def _axles(vehicle, out):
    """``(vehicle, folder)`` per roll-plane axle: the half-car itself, or each axle of a full
    vehicle as a half-car (``vehicle.axle_half_car``) into ``out/front`` and ``out/rear``."""
    from ..vehicle import axle_half_car

    if vehicle.model != "full":
        return [(vehicle, out)]
    return [(axle_half_car(vehicle, name), out / name) for name in ("front", "rear")]


def run_kinematics(args):
    from ..studies.kinematic_curves import kinematic_curves
    from ..writers.kinematics import write_kinematic_curves

    travel = _sweep(args.travel, "travel", TRAVEL_STEP_MM, 1e-3)
    roll = _sweep(args.roll, "roll", ROLL_STEP_DEG, 1.0)
    axles = _axles(vehicle_from_args(args), Path(args.out))
    results = [(vehicle, out, kinematic_curves(vehicle, travel, roll,
                                               comparison_travel=args.compare_travel))
               for vehicle, out in axles]      # every axle computed before anything is written
    for vehicle, out, curves in results:
        write_kinematic_curves(curves, out)
        s = curves.summary
        diff = s["linear_minus_exact"]
        print(f"{vehicle.name}: camber gain {s['camber_gain_deg_per_mm']:+.4f} deg/mm, roll "
              f"camber {s['roll_camber_coefficient_deg_per_deg']:+.3f} deg/deg, motion ratio "
              f"{s['motion_ratio']:.4f}, roll centre {s['roll_centre_height_m'] * 1e3:.1f} mm, "
              f"scrub {s['scrub_radius_m'] * 1e3:+.1f} mm, KPI "
              f"{s['kingpin_inclination_deg']:.2f} deg")
        print("linearized - exact camber at "
              + ", ".join(f"{t:+.0f} mm: {d:+.3f} deg" for t, d in zip(diff["travel_mm"],
                                                                       diff["camber_deg"]))
              + f"  -> {out}")


def run_damper(args):
    from ..studies.damper_curves import damper_characteristics, select_dampers
    from ..writers.kinematics import write_damper_curves

    axles = _axles(vehicle_from_args(args), Path(args.out))
    chosen = [(vehicle, out, select_dampers(vehicle, args.damper, args.zeta_c, args.rho))
              for vehicle, out in axles]      # every axle's dampers checked before writing
    for vehicle, out, dampers in chosen:
        result = damper_characteristics(vehicle, dampers, v_max=args.vmax,
                                        n_points=args.points)
        write_damper_curves(result, out)
        table = result.table
        if len(chosen) > 1:
            print(vehicle.name)
        for row in table:
            print(f"{row['label']:<20s} {row['kind']:<10s} compression "
                  f"{row['compression_slope_N_s_m']:8.1f} N s/m, rebound "
                  f"{row['rebound_slope_N_s_m']:8.1f} N s/m, equivalent linear "
                  f"{row['equivalent_linear_N_s_m']:8.1f} N s/m")
        print(f"-> {out}")
