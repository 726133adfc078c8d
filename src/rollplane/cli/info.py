"""``rollplane info`` (derived vehicle data) and ``rollplane init`` (a vehicle file to edit)."""
from __future__ import annotations

import json
from pathlib import Path

from . import CommandError, add_vehicle_option


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "info", help="print the vehicle's derived data (roll centre, statics, ...)",
        description="Print the derived data of a vehicle: roll centre, arm lengths, motion ratio, "
                    "spring free length and preload, static tire deflection.")
    add_vehicle_option(parser)
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.set_defaults(handler=run_info)

    parser = subparsers.add_parser(
        "init", help="write the default vehicle as a commented TOML file to edit",
        description="Write the built-in default vehicle as a commented TOML file (units in the "
                    "comments) for a user to edit and load with --vehicle FILE.")
    parser.add_argument("file", metavar="FILE", help="file to write (refuses to overwrite)")
    parser.add_argument("--force", action="store_true", help="overwrite an existing file")
    parser.set_defaults(handler=run_init)


def run_info(args):
    from ..model import derived_data
    from ..results import _jsonable
    from ..vehicle import load_vehicle

    data = derived_data(load_vehicle(args.vehicle))
    if args.json:
        print(json.dumps(_jsonable(data), indent=2, allow_nan=False))
        return
    print(f"{data['name']}  ({data['source']})")
    rows = [("roll centre height", data["roll_centre_height_m"] * 1e3, "mm"),
            ("upper arm length l_MN", data["l_MN_m"] * 1e3, "mm"),
            ("lower arm length l_OP", data["l_OP_m"] * 1e3, "mm"),
            ("strut motion ratio -dl/dz_u", data["motion_ratio"], "-"),
            ("strut length at design", data["strut_length_design_m"] * 1e3, "mm"),
            ("spring free length", data["spring_free_length_m"] * 1e3, "mm"),
            ("spring preload", data["spring_preload_N"], "N"),
            ("static tire deflection", data["static_tire_deflection_m"] * 1e3, "mm"),
            ("static tire load", data["static_tire_load_N"], "N"),
            ("track", data["track_m"] * 1e3, "mm"),
            ("total mass", data["total_mass_kg"], "kg")]
    for label, value, unit in rows:
        print(f"  {label:<30s} {value:12.4f} {unit}")
    print(f"  damper: {data['damper']}  (available: {', '.join(data['dampers'])})")


def run_init(args):
    from ..results import write_atomic
    from ..vehicle import default_vehicle_text

    path = Path(args.file)
    if path.exists() and not args.force:
        raise CommandError(f"{path} exists (use --force to overwrite)")
    text = default_vehicle_text()
    write_atomic(path, lambda handle: handle.write(text))
    print(f"wrote {path}: edit it and pass --vehicle {path}")
