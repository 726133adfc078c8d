"""``rollplane road``: realise an ISO 8608 two-track random road, write road.csv and its figure."""
from __future__ import annotations

from pathlib import Path

from . import CommandError, add_vehicle_option, vehicle_from_args


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "road", help="generate an ISO 8608 random road with correlated left/right tracks",
        description="Realise a seeded two-track random road (ROADS.md 1-3) and write "
                    "DIR/road.csv (x_m, z_L_m, z_R_m), DIR/road.json (its settings and "
                    "statistics) and DIR/road.png/.svg: both tracks, their estimated PSDs against "
                    "the class line and their coherence against the model.")
    level = parser.add_mutually_exclusive_group(required=True)
    level.add_argument("--class", dest="road_class", metavar="C",
                       help="ISO 8608 road class A..H")
    level.add_argument("--gd-n0", type=float, metavar="G",
                       help="G_d(n0) [m^3] at n0 = 0.1 cycles/m instead of a class")
    add_road_realisation_options(parser)
    add_vehicle_option(parser)
    parser.add_argument("--dx", type=float, default=0.05, metavar="DX",
                        help="sample spacing of road.csv [m] (default 0.05)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.set_defaults(handler=run)


def add_road_realisation_options(parser):
    """The options of one random-road realisation (ROADS.md 1-3), shared by ``road`` and ``ride``."""
    parser.add_argument("--length", type=float, default=500.0, metavar="L",
                        help="road length [m] (default 500)")
    parser.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    parser.add_argument("--coherence", default="class", metavar="C",
                        help="left/right coherence: 'class' (default: the road class's preset), a "
                             "class letter A..H, 'correlated' (identical tracks), 'independent', "
                             "or OMEGA_P,P,A")
    parser.add_argument("--track-width", type=float, default=None, metavar="W",
                        help="track width b [m] of the coherence model (default: the vehicle's "
                             "wheel track)")
    parser.add_argument("--waviness", type=float, default=2.0, metavar="W",
                        help="waviness w of the PSD (default 2)")
    parser.add_argument("--band", type=float, nargs=2, default=None, metavar=("NMIN", "NMAX"),
                        help="spatial-frequency band [cycles/m] (default 0.011 2.83)")


def parse_coherence(text):
    """A --coherence value: a name/letter, or three comma-separated numbers."""
    if "," in text:
        try:
            values = tuple(float(v) for v in text.split(","))
        except ValueError:
            raise CommandError(f"--coherence: expected OMEGA_P,P,A numbers, got {text!r}") from None
        if len(values) != 3:
            raise CommandError(f"--coherence: expected three numbers OMEGA_P,P,A, got {text!r}")
        return values
    return text


def road_options(args):
    """RoadSpec keyword options shared by ``road`` and ``ride``."""
    options = {"waviness": args.waviness}
    if args.band is not None:
        options["n_min"], options["n_max"] = args.band
    return options


def run(args):
    import numpy as np

    from .. import plots, ride, roads
    from ..plots import roads as road_plots
    from ..results import write_json
    vehicle = vehicle_from_args(args) if args.track_width is None else None
    spec = ride.road_spec(args.road_class, gd_n0=args.gd_n0, vehicle=vehicle,
                          length_m=args.length, seed=args.seed,
                          coherence=parse_coherence(args.coherence),
                          track_width_m=args.track_width, **road_options(args))
    if not args.dx > 0 or args.dx > spec.length_m:
        raise CommandError(f"--dx must be > 0 and <= the length, got {args.dx!r}")
    road = ride.random_road_input(spec, args.dx)
    table = road.table()
    spectra = ride.road_spectra(road)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    roads.write_profile_csv(table, out / "road.csv")
    keep = table["x_m"].to_numpy() >= road.lead_in_m
    sigma = {side: float(np.std(table[f"z_{side}_m"].to_numpy()[keep])) for side in "LR"}
    info = road.describe()
    info.update({"dx_m": args.dx, "sigma_estimated_L_m": sigma["L"],
                 "sigma_estimated_R_m": sigma["R"],
                 "correlation_LR": float(np.corrcoef(table["z_L_m"][keep],
                                                     table["z_R_m"][keep])[0, 1])})
    write_json(out / "road.json", info)
    title = (f"{road.source}: {spec.length_m:g} m, track width {spec.track_width_m:g} m, "
             f"coherence {args.coherence}")
    plots.save_figure(road_plots.road_figure(table, spectra, title), out / "road")
    print(f"{road.source}, {spec.length_m:g} m: sigma {1e3 * info['sigma_m']:.2f} mm (band), "
          f"estimated L {1e3 * sigma['L']:.2f} / R {1e3 * sigma['R']:.2f} mm after the lead-in"
          f"  -> {out}")
