"""Command-line interface: ``rollplane <command> ...``, a thin layer over the Python API.

Each command lives in its own module of this package, which offers ``add_parser(subparsers)``
(registering the command and its ``handler``). Errors a user can cause (bad files, bad options, a
run that fails) end the program with a one-line message and a non-zero exit status, never a
traceback, and leave no partial output files.
"""
from __future__ import annotations

import argparse
import importlib
import sys

COMMAND_MODULES = ("simulate", "info", "modes", "kinematics", "reproduce", "road", "ride",
                   "synthesize", "calibrate", "validate", "explore", "tire", "handling")
EXIT_USAGE = 2
EXIT_FAILURE = 1


class CommandError(Exception):
    """A failure to report to the user as one line (exit status 1)."""


def build_parser():
    from .. import __version__

    parser = argparse.ArgumentParser(
        prog="rollplane",
        description="Kineto-dynamic roll-plane half-car model for suspension damper design.")
    parser.add_argument("--version", action="version", version=f"rollplane {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    subparsers.required = True
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"{__name__}.{name}":
                continue  # command not part of this build
            raise
        module.add_parser(subparsers)
    return parser


def main(argv=None):
    """Entry point of the ``rollplane`` console script."""
    from ..results import SimulationError
    from ..vehicle import VehicleError

    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.handler(args) or 0
    except BrokenPipeError:  # output piped into e.g. `head`: not an error of ours
        sys.stderr.close()
        return 0
    except (CommandError, VehicleError, SimulationError, ValueError, OSError) as exc:
        message = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(f"rollplane {args.command}: error: {message}", file=sys.stderr)
        return EXIT_FAILURE
    except KeyboardInterrupt:
        print(f"rollplane {args.command}: interrupted", file=sys.stderr)
        return 130


def add_vehicle_option(parser):
    """``--vehicle FILE`` and ``--model half|full`` (read them with :func:`vehicle_from_args`)."""
    parser.add_argument("--vehicle", metavar="FILE", default=None,
                        help="vehicle TOML file (default: the built-in vehicle; see 'rollplane init')")
    parser.add_argument("--model", choices=("half", "full"), default=None,
                        help="without --vehicle: the built-in half-car (default) or full vehicle; "
                             "with it: the model the file must be (its own 'model' key decides)")


def vehicle_from_args(args):
    """The vehicle of a command: ``--vehicle FILE``, or the built-in one of ``--model``."""
    from ..vehicle import load_vehicle

    model = getattr(args, "model", None)
    if args.vehicle is None:
        return load_vehicle(model=model or "half")
    vehicle = load_vehicle(args.vehicle)
    if model is not None and vehicle.model != model:
        raise CommandError(f"--model {model}: the vehicle file {args.vehicle} is a "
                           f"{'full vehicle' if vehicle.model == 'full' else 'half-car'} "
                           f"(model = \"{vehicle.model}\")")
    return vehicle


def add_preset_option(parser, choices=("exact", "paper"), default="exact"):
    parser.add_argument("--preset", choices=choices, default=default,
                        help=f"model preset (default: {default})")


def add_damper_options(parser, several=False):
    """``--damper`` with ``--zeta-c`` and ``--rho``; ``several``: the option may name more than
    one damper (repeated or comma-separated; the value is then a list)."""
    if several:
        parser.add_argument("--damper", action="append", default=None, metavar="NAME[,NAME...]",
                            help="damper name(s) from the vehicle file; may be repeated or "
                                 "comma-separated; 'bilinear' with --zeta-c and --rho builds one "
                                 "('linear' then means its energy-equivalent linear damper)")
    else:
        parser.add_argument("--damper", default=None, metavar="NAME",
                            help="damper: a name from the vehicle file (linear, bilinear_0.2_2, "
                                 "bilinear_0.1_5, ...) or 'bilinear'/'linear' with --zeta-c and "
                                 "--rho")
    parser.add_argument("--zeta-c", type=float, default=None, metavar="Z",
                        help="compression damping ratio C_c/C_crit [-] (with --damper "
                             "bilinear or linear)")
    parser.add_argument("--rho", type=float, default=None, metavar="R",
                        help="rebound/compression ratio C_r/C_c [-] (with --damper bilinear "
                             "or linear)")


def parse_range(text, name):
    """Parse ``start:stop[:step]`` (inclusive) into a list of floats."""
    import numpy as np

    try:
        parts = [float(x) for x in text.split(":")]
    except ValueError:
        raise CommandError(f"--{name}: expected start:stop[:step], got {text!r}") from None
    if len(parts) == 2:
        return parts
    if len(parts) != 3 or parts[2] <= 0 or parts[1] < parts[0]:
        raise CommandError(f"--{name}: expected start:stop:step with step > 0, got {text!r}")
    start, stop, step = parts
    count = int(round((stop - start) / step)) + 1
    values = start + step * np.arange(count)
    return [float(round(v, 12)) for v in values if v <= stop + 1e-9]


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
