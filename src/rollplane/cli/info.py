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
                    "comments) for a user to edit and load with --vehicle FILE. With --model full, "
                    "the default full vehicle (FULLCAR.md 4), or with --from-half a full vehicle "
                    "built from two copies of a half-car file's axle (sprung mass and roll "
                    "inertia doubled).")
    parser.add_argument("file", metavar="FILE", help="file to write (refuses to overwrite)")
    parser.add_argument("--force", action="store_true", help="overwrite an existing file")
    parser.add_argument("--model", default=None, metavar="{half,full}",
                        help="which vehicle: the roll-plane half-car (default) or the full vehicle")
    full = parser.add_argument_group("full vehicle from a half-car (with --model full)")
    full.add_argument("--from-half", metavar="HALF.toml", default=None,
                      help="half-car vehicle file whose axle becomes both axles")
    full.add_argument("--wheelbase", metavar="L", default=None,
                      help="wheelbase [m] (a number, or with a unit: '2700 mm')")
    full.add_argument("--a", metavar="A", default=None,
                      help="CG to front axle [m], 0 < A < wheelbase")
    full.add_argument("--pitch-inertia", metavar="I_Y", default=None,
                      help="pitch inertia about the CG [kg m^2]")
    parser.set_defaults(handler=run_init)


def run_info(args):
    from ..results import _jsonable
    from ..vehicle import load_vehicle

    vehicle = load_vehicle(args.vehicle)
    data = _full_data(vehicle) if vehicle.model == "full" else _half_data(vehicle)
    if args.json:
        print(json.dumps(_jsonable(data), indent=2, allow_nan=False))
        return
    print(f"{data['name']}  ({data['source']})")
    if vehicle.model == "full":
        _print_rows([("sprung mass m_s", data["sprung_mass_kg"], "kg"),
                     ("roll inertia I_x", data["roll_inertia_kg_m2"], "kg m^2"),
                     ("pitch inertia I_y", data["pitch_inertia_kg_m2"], "kg m^2"),
                     ("CG to front axle a", data["a_m"] * 1e3, "mm"),
                     ("CG to rear axle b", data["b_m"] * 1e3, "mm"),
                     ("wheelbase", data["wheelbase_m"] * 1e3, "mm"),
                     ("CG height", data["cg_height_m"] * 1e3, "mm"),
                     ("total mass", data["total_mass_kg"], "kg")])
        for name, axle in data["axles"].items():
            print(f"  {name} axle (x = {axle['x_m']:+.3f} m, static share of the sprung mass "
                  f"{axle['sprung_mass_share_kg']:.2f} kg)")
            _print_axle(axle, indent="    ")
        return
    _print_axle(data, extra_rows=[("total mass", data["total_mass_kg"], "kg")])


def _half_data(vehicle):
    from ..model import derived_data
    return derived_data(vehicle)


def _full_data(vehicle):
    """The full vehicle's data: the body's, and per axle the derived data of the half-car carrying
    the axle's lever-rule share of the sprung mass (its statics, FULLCAR.md 3)."""
    from ..model import derived_data
    from ..vehicle import AXLE_NAMES, axle_half_car

    sprung = vehicle.sprung
    axles = {}
    for name in AXLE_NAMES:
        half = axle_half_car(vehicle, name)
        axle = {key: value for key, value in derived_data(half).items()
                if key not in ("name", "source", "total_mass_kg", "cg_height_m")}
        axles[name] = {"x_m": vehicle.axle(name).x, "sprung_mass_share_kg": half.sprung.mass,
                       **axle}
    return {"name": vehicle.name, "source": vehicle.source, "model": "full",
            "sprung_mass_kg": sprung.mass, "roll_inertia_kg_m2": sprung.roll_inertia,
            "pitch_inertia_kg_m2": sprung.pitch_inertia, "a_m": sprung.a, "b_m": sprung.b,
            "wheelbase_m": sprung.wheelbase, "cg_height_m": sprung.cg[1],
            "total_mass_kg": vehicle.total_mass, "axles": axles}


def _print_rows(rows, indent="  "):
    for label, value, unit in rows:
        print(f"{indent}{label:<30s} {value:12.4f} {unit}")


def _print_axle(data, indent="  ", extra_rows=()):
    _print_rows([("roll centre height", data["roll_centre_height_m"] * 1e3, "mm"),
                 ("upper arm length l_MN", data["l_MN_m"] * 1e3, "mm"),
                 ("lower arm length l_OP", data["l_OP_m"] * 1e3, "mm"),
                 ("strut motion ratio -dl/dz_u", data["motion_ratio"], "-"),
                 ("strut length at design", data["strut_length_design_m"] * 1e3, "mm"),
                 ("spring free length", data["spring_free_length_m"] * 1e3, "mm"),
                 ("spring preload", data["spring_preload_N"], "N"),
                 ("static tire deflection", data["static_tire_deflection_m"] * 1e3, "mm"),
                 ("static tire load", data["static_tire_load_N"], "N"),
                 ("track", data["track_m"] * 1e3, "mm"), *extra_rows], indent)
    print(f"{indent}damper: {data['damper']}  (available: {', '.join(data['dampers'])})")


_FROM_HALF_OPTIONS = (("--wheelbase", "wheelbase", "length"), ("--a", "a", "length"),
                      ("--pitch-inertia", "pitch_inertia", "inertia"))


def run_init(args):
    from ..results import write_atomic

    model = args.model or "half"
    if model not in ("half", "full"):
        raise CommandError(f"--model: unknown model {args.model!r} (half or full)")
    given = [option for option, dest in (("--from-half", "from_half"), ("--wheelbase", "wheelbase"),
                                         ("--a", "a"), ("--pitch-inertia", "pitch_inertia"))
             if getattr(args, dest) is not None]
    if given and model != "full":
        raise CommandError(f"{given[0]}: needs --model full")
    path = Path(args.file)
    if path.exists() and not args.force:
        raise CommandError(f"{path} exists (use --force to overwrite)")
    if model == "half":
        from ..vehicle import default_vehicle_text
        text = default_vehicle_text()
    elif args.from_half is None:
        if given:
            raise CommandError(f"{given[0]}: needs --from-half HALF.toml")
        from ..vehicle import default_full_vehicle_text
        text = default_full_vehicle_text()
    else:
        text = _full_from_half_text(args)
    write_atomic(path, lambda handle: handle.write(text))
    print(f"wrote {path}: edit it and pass --vehicle {path}")


def _full_from_half_text(args):
    """The vehicle file of ``full_from_half`` for the --from-half options, checked to load back
    to the same vehicle before anything is written."""
    import tomllib

    from ..vehicle import (VehicleError, _quantity, full_from_half, full_vehicle_from_dict,
                           full_vehicle_to_toml, load_vehicle)

    values = {}
    for option, dest, dimension in _FROM_HALF_OPTIONS:
        if getattr(args, dest) is None:
            raise CommandError(f"{option}: required with --from-half")
        text = getattr(args, dest)
        try:
            number = float(text)   # a plain number is SI, as in a vehicle file
        except ValueError:
            number = text
        try:
            value = _quantity(number, dimension, option)
        except VehicleError as exc:
            raise CommandError(str(exc)) from None
        if not value > 0:
            raise CommandError(f"{option}: must be > 0, got {getattr(args, dest)}")
        values[dest] = value
    if not values["a"] < values["wheelbase"]:
        raise CommandError(f"--a: the CG must lie between the axles (0 < a < wheelbase = "
                           f"{values['wheelbase']:g} m), got {values['a']:g} m")
    try:
        half = load_vehicle(args.from_half, model="half")
    except VehicleError as exc:
        raise CommandError(f"--from-half: {exc}") from None
    vehicle = full_from_half(half, **values)
    text = full_vehicle_to_toml(vehicle, header=(
        f"rollplane full vehicle file, built by `rollplane init --model full --from-half`\n"
        f"from two copies of the axle of {args.from_half} (sprung mass and roll inertia doubled;\n"
        f"wheelbase {values['wheelbase']:g} m, a = {values['a']:g} m, pitch inertia "
        f"{values['pitch_inertia']:g} kg m^2). Values in SI units; see docs/vehicle_file.md."))
    if full_vehicle_from_dict(tomllib.loads(text), vehicle.source) != vehicle:
        raise CommandError("internal error: the full vehicle file does not read back to the "
                           "vehicle built (nothing written)")
    return text
