"""``rollplane info`` (derived vehicle data) and ``rollplane init`` (a vehicle file to edit)."""
from __future__ import annotations

import json
from pathlib import Path

from . import CommandError, add_vehicle_option, vehicle_from_args


def add_parser(subparsers):
    parser = subparsers.add_parser(
        "info", help="print the vehicle's derived data (roll centre, statics, ...)",
        description="Print the derived data of a vehicle: roll centre, arm lengths, motion ratio, "
                    "spring free length and preload, static tire deflection. A full vehicle "
                    "(--model full or a full-vehicle file): the body, per axle the static "
                    "load, ride rate per wheel and ride frequency (FULLCAR.md 7.5), and per "
                    "corner the spring preload and static tire load (FULLCAR.md 3).")
    add_vehicle_option(parser)
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.set_defaults(handler=run_info)

    parser = subparsers.add_parser(
        "init", help="write the default vehicle as a commented TOML file to edit",
        description="Write the built-in default vehicle as a commented TOML file (units in the "
                    "comments) for a user to edit and load with --vehicle FILE. With --model full, "
                    "the default full vehicle (FULLCAR.md 4), or with --from-half a full vehicle "
                    "built from two copies of a half-car file's axle (sprung mass and roll "
                    "inertia doubled), with the default full vehicle's handling tables (tire "
                    "forces, steering, longitudinal; aero commented) to replace with the car's "
                    "own.")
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
    full.add_argument("--yaw-inertia", metavar="I_Z", default=None,
                      help="yaw inertia about the CG [kg m^2] (handling data; default I_x + I_y, "
                           "the perpendicular-axis value of a flat body, written to edit)")
    parser.set_defaults(handler=run_init)


def run_info(args):
    from ..results import _jsonable

    vehicle = vehicle_from_args(args)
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
            ride = axle["ride"]
            _print_axle(axle, indent="    ", extra_rows=[
                ("static axle load", axle["static_load_N"], "N"),
                ("ride rate per wheel", ride["ride_rate_N_m"], "N/m"),
                ("tire rate per wheel", ride["tire_rate_N_m"], "N/m"),
                ("ride rate with tire in series", ride["equivalent_rate_N_m"], "N/m"),
                ("ride frequency", ride["ride_frequency_Hz"], "Hz")])
        print(f"  {'corner':<8s}{'preload [N]':>14s}{'free length [mm]':>18s}"
              f"{'tire load [N]':>15s}{'tire deflection [mm]':>22s}")
        for code, corner in data["corners"].items():
            print(f"  {code:<8s}{corner['spring_preload_N']:14.2f}"
                  f"{corner['spring_free_length_m'] * 1e3:18.3f}"
                  f"{corner['static_tire_load_N']:15.2f}"
                  f"{corner['static_tire_deflection_m'] * 1e3:22.4f}")
        print("  ride rate: half the axle's static heave stiffness between body and wheel "
              "centres, both wheels together (linearized model, FULLCAR.md 7.5); ride frequency "
              "sqrt(K_eq / (sprung mass per wheel)) / 2 pi")
        _print_handling(data["handling"])
        return
    _print_axle(data, extra_rows=[("total mass", data["total_mass_kg"], "kg")])


def _half_data(vehicle):
    from ..models.halfcar import derived_data
    return derived_data(vehicle)


def _full_data(vehicle):
    """The full vehicle's data from its own model (FULLCAR.md 3, 7.5): the body's; per corner the
    static equilibrium (:func:`rollplane.models.fullcar.derived_data`); per axle its geometry, the right
    corner's statics (``left``: the left corner's, as the half-car's ``info``), the static load
    and the ride rate and frequency (:func:`rollplane.linear.ride_rates`)."""
    from ..models import fullcar
    from ..linear import ride_rates

    derived = fullcar.derived_data(vehicle)
    rides = ride_rates(vehicle)
    sprung = vehicle.sprung
    weight_shares = fullcar.axle_loads(vehicle)
    axles = {}
    for (name, axle_data), axle, share in zip(derived["axles"].items(),
                                               (vehicle.front, vehicle.rear), weight_shares):
        prefix = name[0].upper()
        right = derived["corners"][prefix + "R"]
        left = derived["corners"][prefix + "L"]
        hard_points = axle.right.hard_points
        axles[name] = {
            "x_m": axle_data["x_m"],
            "sprung_mass_share_kg": share / vehicle.gravity,
            "roll_centre_height_m": axle_data["roll_centre_height_m"],
            "roll_centre_y_m": axle_data["roll_centre_y_m"],
            "l_MN_m": hard_points.upper_arm_length,
            "l_OP_m": hard_points.lower_arm_length,
            **{key: right[key] for key in ("motion_ratio", "strut_length_design_m",
                                           "spring_free_length_m", "spring_preload_N",
                                           "static_tire_deflection_m", "static_tire_load_N")},
            "left": {key: left[key] for key in ("motion_ratio", "spring_free_length_m",
                                                "spring_preload_N", "static_tire_deflection_m",
                                                "static_tire_load_N")},
            "static_load_N": axle_data["static_load_N"],
            "track_m": axle_data["track_m"],
            "critical_damping_N_s_m": axle_data["critical_damping_N_s_m"],
            "anti_roll_bar_N_m_rad": axle_data["anti_roll_bar_N_m_rad"],
            "damper": axle.damper,
            "dampers": {label: {"kind": d.kind, **d.parameters,
                                "equivalent_linear_N_s_m": d.equivalent_linear()}
                        for label, d in axle.dampers.items()},
            "ride": rides[name].to_dict(),
        }
    return {"name": vehicle.name, "source": vehicle.source, "model": "full",
            "sprung_mass_kg": sprung.mass, "roll_inertia_kg_m2": sprung.roll_inertia,
            "pitch_inertia_kg_m2": sprung.pitch_inertia, "a_m": sprung.a, "b_m": sprung.b,
            "wheelbase_m": sprung.wheelbase, "cg_height_m": sprung.cg[1],
            "roll_axis_height_at_cg_m": derived["roll_axis_height_at_cg_m"],
            "total_mass_kg": vehicle.total_mass, "axles": axles, "corners": derived["corners"],
            "handling": _handling_data(vehicle)}


def _handling_data(vehicle):
    """The handling data (HANDLING.md 2-3; None where the file has no such table)."""
    import dataclasses
    import math

    sprung = vehicle.sprung
    tires = {}
    for axle in vehicle.axles:
        data = axle.tire_forces
        if data is None:
            tires[axle.name] = None
        elif data.model == "linear":
            tires[axle.name] = {
                "model": "linear", "C_alpha_N_rad": data.C_alpha, "C_gamma_N_rad": data.C_gamma,
                "mu": data.mu, "load_sensitive": data.load_sensitive,
                "sigma_y_m": data.sigma_y, "sigma_y_rule": data.sigma_y is None,
                "static_tire_load_N": data.fz_nominal,
                # the cornering coefficient: C_alpha per degree over the static load [1/deg]
                "cornering_coefficient_per_deg": math.radians(data.C_alpha)
                / data.fz_nominal}
        else:
            tires[axle.name] = {"model": "magic-formula",
                                "file": str(data.file) if data.file else None,
                                "packaged": data.packaged, "sigma_y_m": data.sigma_y,
                                "sigma_y_rule": data.sigma_y is None}
    return {"width_m": vehicle.width, "yaw_inertia_kg_m2": sprung.yaw_inertia,
            "roll_yaw_product_kg_m2": sprung.roll_yaw_product, "tire_forces": tires,
            **{name: (None if getattr(vehicle, name) is None
                      else dataclasses.asdict(getattr(vehicle, name)))
               for name in ("steering", "longitudinal", "aero")}}


def _print_handling(data):
    """The handling data, one line per table (``-`` where the file has none)."""
    import math

    yaw = data["yaw_inertia_kg_m2"]
    width = data["width_m"]
    print(f"  handling data (HANDLING.md): width {'-' if width is None else f'{width:.3f} m'}, "
          f"yaw inertia I_z "
          f"{'-' if yaw is None else f'{yaw:.1f} kg m^2'}, I_xz "
          f"{data['roll_yaw_product_kg_m2']:.1f} kg m^2")
    for name, tire in data["tire_forces"].items():
        if tire is None:
            text = "- (no tire_forces table: no steering inputs)"
        elif tire["model"] == "linear":
            sigma = "C_alpha/K_tl" if tire["sigma_y_rule"] else f"{tire['sigma_y_m']:.3f} m"
            text = (f"linear, C_alpha {tire['C_alpha_N_rad']:.0f} N/rad at "
                    f"{tire['static_tire_load_N']:.1f} N ("
                    f"{tire['cornering_coefficient_per_deg']:.3f} /deg), C_gamma "
                    f"{tire['C_gamma_N_rad']:.0f} N/rad, mu {tire['mu']:g}, sigma_y {sigma}"
                    f"{', load sensitive' if tire['load_sensitive'] else ''}")
        else:
            sigma = "C_alpha/K_tl" if tire["sigma_y_rule"] else f"{tire['sigma_y_m']:.3f} m"
            text = f"magic formula, {tire['packaged'] or tire['file']}, sigma_y {sigma}"
        print(f"    {name} tires: {text}")
    steering = data["steering"]
    print("    steering: " + ("-" if steering is None else
                              f"ratio {steering['ratio']:g}, Ackermann {steering['ackermann']:g}, "
                              f"bump steer {math.degrees(steering['bump_steer_front']):g} / "
                              f"{math.degrees(steering['bump_steer_rear']):g} deg/m, roll steer "
                              f"{steering['roll_steer_front']:g} / "
                              f"{steering['roll_steer_rear']:g} (front / rear)"))
    longitudinal = data["longitudinal"]
    print("    longitudinal: " + ("-" if longitudinal is None else
                                  f"brake balance {longitudinal['brake_balance_front']:g} front, "
                                  f"{longitudinal['driven_axle']} axle driven"))
    aero = data["aero"]
    print("    aero: " + ("none" if aero is None else
                          f"C_d A {aero['drag_area']:g} m^2, C_l A {aero['lift_area_front']:g} / "
                          f"{aero['lift_area_rear']:g} m^2, rho {aero['air_density']:g} kg/m^3, "
                          + ("drag at the sprung CG's height" if aero["drag_height"] is None
                             else f"drag at {aero['drag_height']:g} m")))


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
_FROM_HALF_OPTIONAL = (("--yaw-inertia", "yaw_inertia", "inertia"),)


def run_init(args):
    from ..results import write_atomic

    model = args.model or "half"
    if model not in ("half", "full"):
        raise CommandError(f"--model: unknown model {args.model!r} (half or full)")
    given = [option for option, dest in (("--from-half", "from_half"), ("--wheelbase", "wheelbase"),
                                         ("--a", "a"), ("--pitch-inertia", "pitch_inertia"),
                                         ("--yaw-inertia", "yaw_inertia"))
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
    from ..vehicle.fullcar import HANDLING_TEMPLATE

    values = {}
    for option, dest, dimension in _FROM_HALF_OPTIONS + _FROM_HALF_OPTIONAL:
        if getattr(args, dest) is None:
            if (option, dest, dimension) in _FROM_HALF_OPTIONAL:
                continue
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
    if "yaw_inertia" not in values:
        # the CLI's stated choice, written into the file's header: the perpendicular-axis value
        # I_x + I_y of a flat body (an upper bound; the default full vehicle's 3000 kg m^2 is 6 %
        # below its 3194)
        values["yaw_inertia"] = 2.0 * half.sprung.roll_inertia + values["pitch_inertia"]
    vehicle = full_from_half(half, handling=HANDLING_TEMPLATE, **values)
    yaw = ("given by --yaw-inertia" if args.yaw_inertia is not None else
           "I_x + I_y, the perpendicular-axis value\nof a flat body (an upper bound: a body with "
           "height has less); --yaw-inertia gives it")
    text = full_vehicle_to_toml(vehicle, explain=True, header=(
        f"rollplane full vehicle file, built by `rollplane init --model full --from-half`\n"
        f"from two copies of the axle of {args.from_half} (sprung mass and roll inertia doubled;\n"
        f"wheelbase {values['wheelbase']:g} m, a = {values['a']:g} m, pitch inertia "
        f"{values['pitch_inertia']:g} kg m^2).\n"
        f"Values in SI units; see docs/vehicle_file.md.\n"
        f"\n"
        f"Handling data (HANDLING.md; the ride model does not read it): the tire forces, the\n"
        f"[steering] and [longitudinal] tables are the default full vehicle's (FULLCAR.md 4), a\n"
        f"template to replace with this car's; sprung.yaw_inertia is {yaw}."))
    if full_vehicle_from_dict(tomllib.loads(text), vehicle.source) != vehicle:
        raise CommandError("internal error: the full vehicle file does not read back to the "
                           "vehicle built (nothing written)")
    return text
