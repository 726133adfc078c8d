"""``rollplane explore``: the interactive damper explorer in the browser (docs/explore.md)."""
from __future__ import annotations

from . import CommandError, add_vehicle_option, vehicle_from_args


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "explore", help="interactive damper explorer in the browser (Panel/Bokeh)",
        description="Serve the explorer page on this machine and open it: two dampers on the "
                    "same run, time histories, peaks, peak-versus-speed curves and the animated "
                    "rear view of the linkage; the half-car, or the full vehicle with --model "
                    "full or a full-vehicle --vehicle file. Listens on 127.0.0.1 only unless "
                    "--host says otherwise. Needs the 'explore' extra (pip install "
                    "'rollplane[explore]').")
    add_vehicle_option(parser)
    parser.add_argument("--host", default="127.0.0.1", metavar="ADDR",
                        help="address to listen on (default 127.0.0.1, this machine only; "
                             "another address exposes the page to that network)")
    parser.add_argument("--port", type=int, default=0, metavar="P",
                        help="TCP port (default 0: a free port)")
    parser.add_argument("--no-browser", action="store_true",
                        help="do not open a browser (the URL is printed)")
    parser.set_defaults(handler=run)


def run(args):
    from pathlib import Path

    from ..vehicle import default_full_vehicle_text, default_vehicle_text

    if not 0 <= args.port <= 65535:
        raise CommandError(f"--port: must be 0..65535, got {args.port}")
    try:
        import panel  # noqa: F401  (the optional dependency of the explorer)

        from .. import explore
    except ModuleNotFoundError as exc:
        raise CommandError(f"the explorer needs {exc.name}: pip install 'rollplane[explore]'") \
            from None
    if args.host not in ("127.0.0.1", "localhost", "::1"):
        print(f"rollplane explore: warning: listening on {args.host}: the page (and this "
              f"machine's CPU) is open to that network", flush=True)
    vehicle = vehicle_from_args(args)   # --vehicle FILE, or the built-in one of --model
    if args.vehicle is not None:
        source_text = Path(args.vehicle).read_text("utf-8")
    elif vehicle.model == "full":
        source_text = default_full_vehicle_text()
    else:
        source_text = default_vehicle_text()
    try:
        explore.serve(vehicle, source_text, host=args.host, port=args.port,
                      show=not args.no_browser, announce=lambda line: print(line, flush=True),
                      model_choice=args.vehicle is None)   # built-in: half-car or full vehicle
    except KeyboardInterrupt:
        print("rollplane explore: stopped")
    return 0
