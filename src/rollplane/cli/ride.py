"""``rollplane ride``: ride comfort and road-holding on a random road or a measured profile.

One run (``--class``/``--gd-n0`` or ``--profile``, ``--speed``) writes DIR/ride.json,
DIR/timeseries.csv and figures; a map (``--speeds`` and/or ``--classes``) writes one figure per
measure and the table DIR/ride_map.csv for the dampers of STUDIES.md.
"""
from __future__ import annotations

import math
from pathlib import Path

from . import (CommandError, add_damper_options, add_preset_option, add_vehicle_option,
               parse_range, vehicle_from_args)
from .road import add_road_realisation_options, parse_coherence, road_options


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "ride", help="ride comfort (ISO 2631-1) and road holding on a random road",
        description="Drive the vehicle at constant speed over an ISO 8608 random road (or a "
                    "measured profile) and evaluate ROADS.md 4-5: ISO 2631-1 weighted seat "
                    "accelerations, VDV, crest factor, dynamic tire load, lift-off, strut travel, "
                    "camber, roll and NLT, by the nonlinear time-domain model and/or the linear "
                    "frequency-domain model (ROADS.md 6). One run writes DIR/ride.json, "
                    "DIR/timeseries.csv, DIR/ride_spectra.png and DIR/ride_timeseries.png; with "
                    "--speeds/--classes a map over speed and class for the three dampers of "
                    "STUDIES.md writes DIR/ride_map.csv and DIR/ride_map_<measure>.png. A full "
                    "vehicle (--model full or a model = \"full\" file; both methods, the rear "
                    "wheels on the front tracks L / V later) adds "
                    "the longitudinal and pitch axes and measures each corner.")
    add_vehicle_option(parser)
    add_damper_options(parser)
    add_preset_option(parser)
    road = parser.add_mutually_exclusive_group()
    road.add_argument("--class", dest="road_class", metavar="C",
                      help="ISO 8608 road class A..H (one run)")
    road.add_argument("--gd-n0", type=float, metavar="G",
                      help="G_d(n0) [m^3] at n0 = 0.1 cycles/m instead of a class")
    road.add_argument("--profile", metavar="FILE.csv",
                      help="measured profile, CSV with columns x_m, z_L_m, z_R_m (time domain)")
    parser.add_argument("--speed", type=float, default=20.0, metavar="V",
                        help="forward speed [m/s] (default 20)")
    add_road_realisation_options(parser)
    parser.add_argument("--lead-in", type=float, default=10.0, metavar="L",
                        help="fade-in length applied to a --profile [m] (default 10)")
    parser.add_argument("--method", choices=("time", "frequency", "both"), default="time",
                        help="time (nonlinear simulation), frequency (linear model, ROADS.md 6) "
                             "or both (default time)")
    parser.add_argument("--seat-offset", nargs="+", default=None, metavar="D",
                        help="seat position from the default seat (the centreline at the CG "
                             "height) [m]: DY DZ on the half-car, DX DY DZ on the full vehicle "
                             "(DX forward of the CG; default 0)")
    parser.add_argument("--travel-limit", type=float, default=None, metavar="M",
                        help="available strut travel from static (bump-stop clearance) [m]")
    parser.add_argument("--speeds", default=None, metavar="A:B:STEP",
                        help="map over speeds [m/s], e.g. 5:30:5")
    parser.add_argument("--classes", default=None, metavar="A:E",
                        help="map over road classes, e.g. A:E or B,C,D")
    parser.add_argument("--dampers", default=None, metavar="N1,N2",
                        help="dampers of the map (default: linear,bilinear_0.2_2,bilinear_0.1_5)")
    parser.add_argument("--output-rate", type=float, default=1000.0, metavar="HZ",
                        help="output samples per second (default 1000)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.set_defaults(handler=run)


def parse_classes(text):
    """``A:E`` (inclusive range of letters) or ``B,C,D`` -> a list of class letters."""
    from ..roads import ISO8608_CLASSES

    letters = list(ISO8608_CLASSES)
    text = text.strip().upper()
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 2 or parts[0] not in letters or parts[1] not in letters:
            raise CommandError(f"--classes: expected e.g. A:E with letters A..H, got {text!r}")
        start, stop = letters.index(parts[0]), letters.index(parts[1])
        if stop < start:
            raise CommandError(f"--classes: the range must run upward, got {text!r}")
        return letters[start:stop + 1]
    chosen = [c.strip() for c in text.split(",") if c.strip()]
    bad = [c for c in chosen if c not in letters]
    if bad or not chosen:
        raise CommandError(f"--classes: unknown class(es) {bad or text!r}; use letters A..H")
    return chosen


def parse_seat_offset(values, vehicle):
    """``--seat-offset`` -> a tuple of floats [m]: (DY, DZ) on a half-car, (DX, DY, DZ) on a
    full vehicle; None when not given."""
    if values is None:
        return None
    names = "DX DY DZ" if vehicle.model == "full" else "DY DZ"
    if len(values) != len(names.split()):
        raise CommandError(f"--seat-offset: expected {len(names.split())} numbers ({names}) [m] "
                           f"for the {'full vehicle' if vehicle.model == 'full' else 'half-car'}, "
                           f"got {len(values)}")
    out = []
    for text in values:
        try:
            value = float(text)
        except ValueError:
            raise CommandError(f"--seat-offset: expected numbers [m], got {text!r}") from None
        if not math.isfinite(value):
            raise CommandError(f"--seat-offset: must be finite, got {text!r}")
        out.append(value)
    return tuple(out)


def run(args):
    vehicle = vehicle_from_args(args)
    args.seat_offset = parse_seat_offset(args.seat_offset, vehicle)
    out = Path(args.out)
    if args.speeds is not None or args.classes is not None:
        return run_map(args, vehicle, out)
    return run_single(args, vehicle, out)


def _road(args, vehicle):
    from .. import ride

    if args.profile is not None:
        return ride.measured_road_input(args.profile, lead_in_m=args.lead_in)
    if args.road_class is None and args.gd_n0 is None:
        raise CommandError("give the road: --class C, --gd-n0 G or --profile FILE.csv")
    spec = ride.road_spec(args.road_class, gd_n0=args.gd_n0, vehicle=vehicle,
                          length_m=args.length, seed=args.seed,
                          coherence=parse_coherence(args.coherence),
                          track_width_m=args.track_width, **road_options(args))
    return ride.random_road_input(spec)


def run_single(args, vehicle, out):
    from .. import plots, ride
    from ..plots import roads as road_plots
    from ..results import write_atomic, write_json

    road = _road(args, vehicle)
    analysis = ride.ride_analysis(vehicle, road=road, speed=args.speed, damper=args.damper,
                                  zeta_c=args.zeta_c, rho=args.rho, preset=args.preset,
                                  method=args.method, seat_offset=args.seat_offset,
                                  travel_limit_m=args.travel_limit,
                                  **({"output_rate": args.output_rate}
                                     if args.method != "frequency" else {}))
    summary = analysis.summary()
    damper = analysis.settings["damper"]
    out.mkdir(parents=True, exist_ok=True)
    title = f"{road.source} at {args.speed:g} m/s, {args.preset} preset"
    if analysis.result is not None:
        frame = ride.ride_timeseries(analysis.result, vehicle, args.seat_offset)
        write_atomic(out / "timeseries.csv",
                     lambda handle: frame.to_csv(handle, index=False, float_format="%.10g"))
        plots.save_figure(road_plots.ride_timeseries_figure(frame, road.lead_in_s(args.speed),
                                                            damper, title),
                          out / "ride_timeseries")
    plots.save_figure(road_plots.ride_spectra_figure(analysis.spectra, damper, title,
                                                     analysis.measures),
                      out / "ride_spectra")
    write_json(out / "ride.json", summary)
    parts = []
    wheel = "FR" if vehicle.model == "full" else "R"
    for method, values in analysis.measures.items():
        pitch = (f", pitch a_w {values['a_w_pitch_rad_s2']:.3f} rad/s^2"
                 if "a_w_pitch_rad_s2" in values else "")
        parts.append(f"{method}: a_w vertical {values['a_w_vertical_m_s2']:.3f} m/s^2, lateral "
                     f"{values['a_w_lateral_m_s2']:.3f} m/s^2{pitch}, DLC {wheel} "
                     f"{values[f'dlc_{wheel}']:.3f}, "
                     f"travel RMS {1e3 * values['travel_rms_m']:.1f} mm")
    print(f"{title}, damper {damper}: " + "; ".join(parts)
          + f"; {summary['comfort_reaction']}  -> {out}")


def run_map(args, vehicle, out):
    from .. import plots, ride
    from ..plots import roads as road_plots
    from ..results import write_atomic

    if args.profile is not None:
        raise CommandError("--profile is a single run; a map uses random roads (--classes)")
    if args.damper is not None or args.zeta_c is not None or args.rho is not None:
        raise CommandError("a map compares the dampers of --dampers; do not give --damper")
    speeds = parse_range(args.speeds, "speeds") if args.speeds is not None else [args.speed]
    if args.classes is not None:
        classes = parse_classes(args.classes)
    elif args.road_class is not None:
        classes = [args.road_class.strip().upper()]
    else:
        raise CommandError("give --classes (e.g. A:E) or --class for the map")
    dampers = ([d.strip() for d in args.dampers.split(",") if d.strip()]
               if args.dampers is not None else list(ride.STUDY_DAMPERS))
    frame = ride.ride_map(vehicle, speeds=speeds, classes=classes, dampers=dampers,
                          method=args.method, length_m=args.length, seed=args.seed,
                          coherence=parse_coherence(args.coherence),
                          track_width_m=args.track_width, preset=args.preset,
                          seat_offset=args.seat_offset, travel_limit_m=args.travel_limit,
                          output_rate=args.output_rate, progress=not args.no_progress)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "ride_map.csv",
                 lambda handle: frame.to_csv(handle, index=False, float_format="%.8g"))
    for measure, (label, unit) in ride.MAP_MEASURES.items():
        if measure in frame:
            plots.save_figure(road_plots.ride_map_figure(frame, measure, label, unit, dampers),
                              out / f"ride_map_{measure}")
    failed = frame[frame["status"] != "ok"]
    table = frame.pivot_table(index=["road_class", "speed_m_s"], columns=["method", "damper"],
                              values="a_w_vertical_m_s2")
    print(f"weighted vertical acceleration a_w [m/s^2]:\n{table.round(3).to_string()}")
    if len(failed):
        print(f"{len(failed)} run(s) failed, e.g. class {failed.iloc[0]['road_class']} at "
              f"{failed.iloc[0]['speed_m_s']:g} m/s ({failed.iloc[0]['damper']}): "
              f"{failed.iloc[0]['message']}")
    print(f"{len(frame)} rows -> {out / 'ride_map.csv'}")
