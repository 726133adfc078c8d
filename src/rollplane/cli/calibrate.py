"""``rollplane compare`` and ``rollplane calibrate``: the model against measured runs.

A thin layer over :func:`rollplane.measured.compare`, :func:`rollplane.calibrate.calibrate` and
the folder writers of :mod:`rollplane.calibration_report`; see docs/calibration.md.
"""
from __future__ import annotations

from . import (CommandError, add_damper_options, add_preset_option, add_vehicle_option,
               vehicle_from_args)

MEASURED_HELP = ("measured run: a CSV like simulate's timeseries.csv (time column t, the input "
                 "z_0L, z_0R and/or a_y, and any model output columns by name, SI units of the "
                 "model); repeat the option to use several runs together")


def add_parser(subparsers):
    from ..calibrate import DEFAULT_MAX_NFEV, RANGE_FRACTION
    from ..measured import DEFAULT_RTOL

    compare = subparsers.add_parser(
        "compare", help="compare the model with measured runs: error metrics and overlays",
        description="Drive the model with the inputs of measured runs and write, per measured "
                    "channel, the RMS error, peak error and correlation (DIR/metrics.csv, "
                    "DIR/metrics.json), overlays (DIR/overlay_RUN.png|svg) and DIR/report.html.")
    compare.add_argument("--measured", action="append", required=True, metavar="FILE.csv",
                         help=MEASURED_HELP)
    add_vehicle_option(compare)
    add_preset_option(compare)
    add_damper_options(compare)
    _solver_options(compare, DEFAULT_RTOL)
    compare.add_argument("--out", required=True, metavar="DIR", help="output folder")
    compare.set_defaults(handler=run_compare)

    calibrate = subparsers.add_parser(
        "calibrate", help="fit vehicle parameters to measured runs, with confidence intervals",
        description="Fit chosen vehicle parameters to measured runs by bounded nonlinear least "
                    "squares and write the fitted vehicle (DIR/vehicle_fitted.toml), the "
                    "values with confidence intervals and their correlation "
                    "(DIR/calibration.json, parameters.csv, correlation.csv), residuals.csv, "
                    "metrics.csv, overlays before/after and DIR/report.html. A parameter the "
                    "data cannot determine is reported as not identifiable.")
    calibrate.add_argument("--measured", action="append", required=True, metavar="FILE.csv",
                           help=MEASURED_HELP)
    calibrate.add_argument("--params", required=True, metavar="LIST",
                           help="fitted parameters, comma-separated: path=lower:upper (start: "
                                "the vehicle's value), path=lower:upper:start, or path=value "
                                "(held); zeta_c and rho (a bilinear damper on both struts) or "
                                "any vehicle-file path such as sprung.roll_inertia, "
                                "corners.right.tire.vertical_damping, sprung.cg.z; SI units")
    add_vehicle_option(calibrate)
    add_preset_option(calibrate)
    calibrate.add_argument("--weighting", choices=("range", "noise"), default="range",
                           help="channel weights 1/sigma: sigma = "
                                f"{100 * RANGE_FRACTION:g} %% of the channel's range, or its "
                                "noise estimated from the data (default: range)")
    calibrate.add_argument("--noise", default=None, metavar="COL=SIGMA,...",
                           help="noise standard deviation of channels [their SI units], e.g. "
                                "roll_deg=0.02,z_s_ddot=0.1; wins over --weighting")
    _solver_options(calibrate, DEFAULT_RTOL)
    calibrate.add_argument("--max-nfev", type=int, default=DEFAULT_MAX_NFEV, metavar="N",
                           help=f"largest number of model evaluations (default "
                                f"{DEFAULT_MAX_NFEV})")
    calibrate.add_argument("--out", required=True, metavar="DIR", help="output folder")
    calibrate.add_argument("--quiet", action="store_true", help="no summary on the terminal")
    calibrate.set_defaults(handler=run_calibrate)


def _solver_options(parser, rtol):
    parser.add_argument("--rtol", type=float, default=rtol,
                        help=f"integrator relative tolerance (default {rtol:g})")
    parser.add_argument("--output-rate", type=float, default=1000.0, metavar="HZ",
                        help="model output rate, interpolated onto the measured times "
                             "(default 1000)")


def _half_car(args, command):
    """The command's vehicle, which must be a half-car: a measured run here is a half-car's
    (inputs z_0L, z_0R, a_y; MODEL.md columns)."""
    vehicle = vehicle_from_args(args)
    if vehicle.model != "half":
        raise CommandError(f"--model full: rollplane {command} takes a roll-plane half-car's "
                           "measured run (z_0L, z_0R, a_y); the full vehicle is not supported "
                           "by it yet (use rollplane validate for the full vehicle)")
    return vehicle


def run_compare(args):
    from ..calibration_report import check_folder, write_comparison
    from ..measured import compare, load_runs
    from ..solve import resolve_damper

    vehicle = _half_car(args, "compare")
    check_folder(args.out, "compare")
    runs = load_runs(args.measured)
    vehicle = resolve_damper(vehicle, args.damper, args.zeta_c, args.rho)
    comparison = compare(runs, vehicle, preset=args.preset, rtol=args.rtol,
                         output_rate=args.output_rate)
    out = write_comparison(comparison, args.out)
    for row in comparison.metrics:
        corr = "n/a" if row["correlation"] is None else f"{row['correlation']:.3f}"
        print(f"{row['run']:>12s} {row['channel']:>16s}: RMS error {row['rms_error']:.4g}, "
              f"peak error {row['peak_error']:+.4g} {row['unit']}, correlation {corr}")
    print(f"-> {out}")


def run_calibrate(args):
    from ..calibrate import calibrate, parse_noise
    from ..calibration_report import check_folder, write_calibration
    from ..measured import load_runs

    _half_car(args, "calibrate")
    if args.max_nfev < 1:
        raise CommandError(f"--max-nfev: must be >= 1, got {args.max_nfev}")
    check_folder(args.out, "calibrate")
    runs = load_runs(args.measured)
    result = calibrate(runs, args.params, args.vehicle, preset=args.preset,
                       weighting=args.weighting, noise=parse_noise(args.noise), rtol=args.rtol,
                       output_rate=args.output_rate, max_nfev=args.max_nfev)
    out = write_calibration(result, args.out)
    if args.quiet:
        return
    print(f"cost {result.start_cost:.6g} -> {result.cost:.6g} in {result.nfev} evaluations"
          f"{'' if result.converged else ' (NOT converged: ' + result.message + ')'}")
    if result.excluded:
        print(f"  {len(result.excluded)} constant or noise-free channel(s) left out: "
              + ", ".join(f"{run}/{channel}" for run, channel in result.excluded))
    for p in result.parameters:
        interval = ("no information" if p.ci_low is None
                    else f"95 % interval [{p.ci_low:.6g}, {p.ci_high:.6g}]")
        flag = "" if p.identifiable else "  NOT IDENTIFIABLE: " + p.note
        print(f"  {p.name} = {p.value:.6g} {p.unit} (start {p.start:.6g}), {interval}{flag}")
    print(f"-> {out}")
