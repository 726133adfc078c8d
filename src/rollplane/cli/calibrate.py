"""``rollplane compare`` and ``rollplane calibrate``: the model against measured runs.

A thin layer over :func:`rollplane.measured.compare`, :func:`rollplane.calibrate.calibrate` and
the folder writers of :mod:`rollplane.calibration_report`; see docs/calibration.md.
"""
from __future__ import annotations

from . import (CommandError, add_damper_options, add_preset_option, add_vehicle_option,
               vehicle_from_args)

MEASURED_HELP = ("measured run: an ASAM MDF4 file (.mf4, .mdf), a CSV (headers name or "
                 "'name [unit]') or a Parquet file; channels named like the model's signals "
                 "(simulate's timeseries.csv) or mapped by --channels; repeat the option to "
                 "use several runs together")


def add_parser(subparsers):
    from ..calibrate import DEFAULT_MAX_NFEV, RANGE_FRACTION
    from ..measured import DEFAULT_RTOL

    compare = subparsers.add_parser(
        "compare", help="compare the model with measured runs: error metrics and overlays",
        description="Drive the model with the inputs of measured runs and write, per measured "
                    "channel, the RMS error, peak error and correlation (DIR/metrics.csv, "
                    "DIR/metrics.json), overlays (DIR/overlay_RUN.png|svg) and DIR/report.html.")
    compare.add_argument("--measured", action="append", required=True, metavar="FILE",
                         help=MEASURED_HELP)
    _reading_options(compare)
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
    calibrate.add_argument("--measured", action="append", required=True, metavar="FILE",
                           help=MEASURED_HELP)
    _reading_options(calibrate)
    calibrate.add_argument("--params", required=True, metavar="LIST",
                           help="fitted parameters, comma-separated: path=lower:upper (start: "
                                "the vehicle's value), path=lower:upper:start, or path=value "
                                "(held); zeta_c and rho (a bilinear damper on both struts) or "
                                "any vehicle-file path such as sprung.roll_inertia, "
                                "corners.right.tire.vertical_damping, sprung.cg.z; on a full "
                                "vehicle per axle front.zeta_c, rear.rho and paths such as "
                                "axles.rear.dampers.linear.coefficient; SI units")
    add_vehicle_option(calibrate)
    add_preset_option(calibrate)
    calibrate.add_argument("--weighting", choices=("range", "noise"), default="range",
                           help="channel weights 1/sigma: sigma = "
                                f"{100 * RANGE_FRACTION:g} %% of the channel's range, or its "
                                "noise estimated from the data (default: range)")
    calibrate.add_argument("--noise", default=None, metavar="COL=SIGMA,...",
                           help="noise standard deviation of channels [their SI units], e.g. "
                                "roll_deg=0.02,z_s_ddot=0.1; wins over --weighting")
    calibrate.add_argument("--loss", default="linear",
                           choices=("linear", "soft_l1", "huber", "cauchy", "arctan"),
                           help="least-squares loss (SciPy's; soft_l1 etc. are robust to "
                                "outliers; default linear)")
    calibrate.add_argument("--fit-delay", nargs="?", const="", default=None,
                           metavar="LOWER:UPPER",
                           help="fit the time offset of the outputs against the inputs [s] "
                                "(default bounds -0.1:0.1)")
    _solver_options(calibrate, DEFAULT_RTOL)
    calibrate.add_argument("--max-nfev", type=int, default=DEFAULT_MAX_NFEV, metavar="N",
                           help=f"largest number of model evaluations (default "
                                f"{DEFAULT_MAX_NFEV})")
    calibrate.add_argument("--out", required=True, metavar="DIR", help="output folder")
    calibrate.add_argument("--quiet", action="store_true", help="no summary on the terminal")
    calibrate.set_defaults(handler=run_calibrate)


def _reading_options(parser):
    parser.add_argument("--channels", metavar="MAP.toml", default=None,
                        help="channel map: [inputs] and [outputs] tables of model_signal = "
                             "\"file channel\" (or {channel = ..., unit = ...}), optional [run] "
                             "and [accelerometers] (docs/calibration.md); applies to every "
                             "--measured file")
    parser.add_argument("--kind", default=None, metavar="KIND",
                        help="how the inputs drive the model: half-car road; full vehicle rig "
                             "(four posts, default) or road (front wheels, rear by L/V)")
    parser.add_argument("--speed", type=float, default=None, metavar="M/S",
                        help="forward speed of a road run [m/s]")
    parser.add_argument("--filter", action="append", default=None, metavar="SIGNAL=HZ",
                        help="zero-phase Butterworth low-pass of a signal (and of its model "
                             "prediction), e.g. pitch_deg=10; may be repeated or "
                             "comma-separated")
    parser.add_argument("--start", default=None, metavar="T|auto",
                        help="trim the run's start to rest: a time [s] of the file, or auto "
                             "(just before the inputs first move); inputs then start at zero")
    parser.add_argument("--delay", type=float, default=0.0, metavar="S",
                        help="time by which the measured outputs lag the inputs [s] (default "
                             "0; the estimated delay is reported)")


def read_runs(args, vehicle):
    """The --measured runs of a command, read for ``vehicle``'s model."""
    from ..measured import load_runs

    filters = {}
    for item in args.filter or []:
        for part in item.split(","):
            part = part.strip()
            if not part:
                continue
            name, sep, value = part.partition("=")
            try:
                filters[name.strip()] = float(value)
            except ValueError:
                sep = ""
            if not sep:
                raise CommandError(f"--filter: expected SIGNAL=HZ, got {part!r}")
    start = args.start
    if start is not None and start != "auto":
        try:
            start = float(start)
        except ValueError:
            raise CommandError(f"--start: expected a time [s] or auto, got {start!r}") from None
    # channels at different rates are resampled onto the model's output times
    return load_runs(args.measured, channels=args.channels, model=vehicle.model, kind=args.kind,
                     speed=args.speed, filters=filters or None, start=start,
                     rate=args.output_rate)


def _solver_options(parser, rtol):
    parser.add_argument("--rtol", type=float, default=rtol,
                        help=f"integrator relative tolerance (default {rtol:g})")
    parser.add_argument("--output-rate", type=float, default=1000.0, metavar="HZ",
                        help="model output rate, interpolated onto the measured times "
                             "(default 1000)")




def run_compare(args):
    from ..calibration_report import check_folder, write_comparison
    from ..measured import compare
    from ..solve import resolve_damper

    vehicle = vehicle_from_args(args)
    check_folder(args.out, "compare")
    runs = read_runs(args, vehicle)
    vehicle = resolve_damper(vehicle, args.damper, args.zeta_c, args.rho)
    comparison = compare(runs, vehicle, preset=args.preset, rtol=args.rtol,
                         output_rate=args.output_rate, delay=args.delay)
    out = write_comparison(comparison, args.out)
    for row in comparison.metrics:
        corr = "n/a" if row["correlation"] is None else f"{row['correlation']:.3f}"
        print(f"{row['run']:>12s} {row['channel']:>16s}: RMS error {row['rms_error']:.4g}, "
              f"peak error {row['peak_error']:+.4g} {row['unit']}, correlation {corr}")
    for run, lag in comparison.settings["estimated_delays_s"].items():
        if lag is not None:
            print(f"{run:>12s}: the outputs lag the model by {lag * 1e3:+.1f} ms (estimated)")
    print(f"-> {out}")


def run_calibrate(args):
    from ..calibrate import calibrate, parse_noise
    from ..calibration_report import check_folder, write_calibration

    vehicle = vehicle_from_args(args)
    if args.max_nfev < 1:
        raise CommandError(f"--max-nfev: must be >= 1, got {args.max_nfev}")
    fit_delay = None
    if args.fit_delay is not None:
        fit_delay = True
        if args.fit_delay:
            try:
                fit_delay = tuple(float(v) for v in args.fit_delay.split(":"))
            except ValueError:
                fit_delay = ()
            if len(fit_delay) != 2:
                raise CommandError(f"--fit-delay: expected LOWER:UPPER [s], got "
                                   f"{args.fit_delay!r}")
    check_folder(args.out, "calibrate")
    runs = read_runs(args, vehicle)
    result = calibrate(runs, args.params, args.vehicle, preset=args.preset,
                       weighting=args.weighting, noise=parse_noise(args.noise), rtol=args.rtol,
                       output_rate=args.output_rate, max_nfev=args.max_nfev, loss=args.loss,
                       delay=args.delay, fit_delay=fit_delay)
    out = write_calibration(result, args.out)
    if args.quiet:
        return
    delay = result.settings["delay_s"]
    for run, lag in delay["estimated_at_start"].items():
        if lag is not None:
            print(f"  {run}: the outputs lag the model by {lag * 1e3:+.1f} ms (estimated at the "
                  "start values)")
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
