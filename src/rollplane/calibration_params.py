"""The parameters of a calibration: names, bounds, start values, and the fitted vehicle file.

A parameter is any numeric vehicle-file field by its TOML path, or a bilinear damper's ``zeta_c``
and ``rho`` (MODEL.md 3.3) -- on a half-car of both struts; on a full vehicle of both axles
(``zeta_c``) or of one (``front.zeta_c``, ``rear.rho``), as ``synthesize`` names them
(:mod:`rollplane.synthesis.space`). On a full vehicle the axles' ``same_as`` is resolved first,
so that a path under an inheriting axle (``axles.rear.dampers.linear.coefficient``) exists and
changes that axle only. The fitted vehicle is the vehicle file with the fitted values written in.
"""
from __future__ import annotations

import math
import os
import re
import tomllib
from dataclasses import dataclass

from .synthesis.space import (AXLES, BILINEAR, MULTISTAGE, DesignSpaceError, _lookup,
                              _split_axle, apply_vehicle_values, parse_variables, resolved_data)
from .tires._layout import MF_SCALING
from .vehicle import (VehicleError, any_vehicle_from_dict, default_full_vehicle_text,
                      default_vehicle_text, file_model, quantity_si, read_toml)

CALIBRATED_DAMPER = "calibrated"
_SHORT_ARRAY = re.compile(r"\[\n((?:[ \t]+[-+0-9.eE]+,\n){1,4})\]")

# units of vehicle-file fields by their key (the fit works in SI)
_FIELD_UNITS = {
    "mass": "kg", "unsprung_mass": "kg", "roll_inertia": "kg m^2", "pitch_inertia": "kg m^2",
    "unsprung_roll_inertia": "kg m^2", "spring_rate": "N/m", "vertical_stiffness": "N/m",
    "lateral_stiffness": "N/m", "vertical_damping": "N s/m", "coefficient": "N s/m",
    "critical_damping": "N s/m", "stiffness": "N m/rad", "lever_length": "m", "radius": "m",
    "y": "m", "z": "m", "bump_stop_clearance": "m", "gravity": "m/s^2", "zeta_c": "-",
    "rho": "-", "compression_low": "N s/m", "compression_high": "N s/m", "rebound_low": "N s/m",
    "rebound_high": "N s/m", "compression_knee": "m/s", "rebound_knee": "m/s",
    "strut_lower_mount_ratio": "-", "arb_link_ratio": "-", "x_to_front_axle": "m",
    "x_to_rear_axle": "m", "wheelbase": "m", "C_alpha": "N/rad", "C_gamma": "N/rad",
    "C_kappa": "N", "mu": "-",
}


class CalibrationError(ValueError):
    """An invalid calibration set-up or a model that cannot be evaluated; one line."""


@dataclass(frozen=True)
class FitParameter:
    """One fitted parameter.

    Attributes
    ----------
    name : str
        ``zeta_c``, ``rho``, ``front.zeta_c`` (full vehicle), a vehicle-file path
        (``sprung.roll_inertia``), or ``delay`` (the outputs' time offset, ``--fit-delay``).
    lower, upper, start : float
        Bounds and start value (SI, see :attr:`unit`).
    unit : str
    """

    name: str
    lower: float
    upper: float
    start: float
    unit: str


def load_vehicle_data(vehicle=None, model="half"):
    """``(data, source)`` of a vehicle file path (None: the built-in vehicle of ``model``)."""
    if vehicle is None:
        text = default_full_vehicle_text() if model == "full" else default_vehicle_text()
        return tomllib.loads(text), "default"
    if not isinstance(vehicle, (str, os.PathLike)):
        raise TypeError("vehicle: give the vehicle file's path (the fitted vehicle file is "
                        f"written from it), got {type(vehicle).__name__}")
    return read_toml(vehicle, "vehicle file", VehicleError), str(vehicle)


def vehicle_path(name, full):
    """The vehicle-file path of a parameter name: on a full vehicle an axle's short name
    (``front.tire_forces.C_alpha``) is ``axles.front.tire_forces.C_alpha``, and a .tir scaling
    factor under ``tire_forces`` (``front.tire_forces.LMUY``) is in its ``scaling`` table
    (``axles.front.tire_forces.scaling.LMUY``); else the name."""
    axle, sep, rest = name.partition(".")
    if full and sep and axle in AXLES and _split_axle(name)[0] is None:
        name = f"axles.{axle}.{rest}"
    parts = name.split(".")
    if full and len(parts) == 4 and parts[0] == "axles" and parts[2] == "tire_forces" \
            and parts[3] in MF_SCALING:
        name = ".".join(parts[:3] + ["scaling", parts[3]])
    return name


def _scaling_start(path, vehicle):
    """``(axle, factor)`` of a .tir scaling path ``axles.AXLE.tire_forces.scaling.KEY``: the
    value the axle's Magic Formula tire uses (the vehicle file's, else the .tir file's); None
    for any other path. CalibrationError on an axle without a Magic Formula tire."""
    parts = path.split(".")
    if not (len(parts) == 5 and parts[0] == "axles" and parts[2:4] == ["tire_forces",
                                                                        "scaling"]):
        return None
    forces = vehicle.axle(parts[1]).tire_forces
    if forces is None or forces.model != "magic-formula":
        model = "no tire_forces" if forces is None else f"a {forces.model} tire"
        raise CalibrationError(f"--params: parameter {parts[1]}.tire_forces.{parts[4]}: a "
                               f"scaling factor of a Magic Formula tire; the {parts[1]} axle "
                               f"has {model} (fit {parts[1]}.tire_forces.C_alpha)")
    return forces.tire.coefficients[parts[4]]


def _with_scaling_tables(data, paths):
    """``data`` (resolved) with the ``scaling`` tables the scaling ``paths`` write into."""
    for path in paths:
        parts = path.split(".")
        if len(parts) == 5 and parts[2:4] == ["tire_forces", "scaling"]:
            forces = data.get("axles", {}).get(parts[1], {}).get("tire_forces")
            if isinstance(forces, dict):
                forces.setdefault("scaling", {})
    return data


def damper_names(name):
    """``(axle or None, base)`` of a damper parameter name (``front.zeta_c`` -> front, zeta_c)."""
    return _split_axle(name)


def parse_parameters(spec, vehicle_data, vehicle):
    """The fitted and fixed parameters of a ``--params`` text (or dict).

    Syntax of ``synthesize --vars`` (:func:`rollplane.synthesis.space.parse_variables`):
    ``path=lower:upper`` (fitted, starting from the vehicle file's value),
    ``path=lower:upper:start`` or ``path=value`` (held at a value), comma-separated; SI units.

    Parameters
    ----------
    spec : str or dict
    vehicle_data : dict
        The parsed vehicle file.
    vehicle : Vehicle or FullVehicle
        The vehicle built from it (start values of ``zeta_c`` and ``rho``: the compression
        slope at the origin of the right strut's damper over ``C_crit`` -- of each axle on a
        full vehicle -- and the rebound over compression slope ratio).

    Returns
    -------
    parameters : tuple of FitParameter
    fixed : dict
        ``{name: value}`` of the parameters held at a value.
    """
    try:
        parsed = parse_variables(spec, third="start", option="--params")
    except DesignSpaceError as exc:
        raise CalibrationError(_params_message(exc)) from None
    full = vehicle.model == "full"
    lookup_data = resolved_data(vehicle_data) if full else vehicle_data
    damper_start = damper_starts(vehicle)
    fitted_axles = _damper_axles(parsed, vehicle)
    parameters, fixed = [], {}
    for name, value in parsed.items():
        axle, base = _split_axle(name)
        if base in MULTISTAGE:
            raise CalibrationError(
                f"--params: parameter {name!r} is a synthesis variable; calibrate a multi-stage "
                f"damper by its vehicle-file fields, e.g. "
                f"{'axles.front.' if full else ''}dampers.NAME.compression_low")
        if base in BILINEAR:
            if axle is not None and not full:
                raise CalibrationError(f"--params: parameter {name!r}: a half-car has one axle "
                                       f"(give {base})")
            key = f"{axle or 'front'}.{base}" if full else base
            current, unit = damper_start[key], "-"
        elif "." in name and full and (_scaling_start(vehicle_path(name, full), vehicle)
                                       is not None):
            current, unit = _scaling_start(vehicle_path(name, full), vehicle), "-"
        elif "." in name:
            try:
                current = quantity_si(_lookup(lookup_data, vehicle_path(name, full)), name)
            except DesignSpaceError as exc:
                raise CalibrationError(_params_message(exc)) from None
            except VehicleError as exc:
                raise CalibrationError(f"--params: parameter {exc}") from None
            unit = _FIELD_UNITS.get(name.rsplit(".", 1)[-1], "SI")
            _check_damper_path(vehicle_path(name, full), vehicle, fitted_axles)
        else:
            axles = "zeta_c, rho, front.zeta_c, rear.rho" if full else "zeta_c, rho"
            example = ("sprung.pitch_inertia or axles.rear.corners.right.tire.vertical_damping"
                       if full else "sprung.roll_inertia or corners.right.tire.vertical_damping")
            raise CalibrationError(
                f"--params: parameter {name!r} does not exist ({axles}, or a vehicle-file "
                f"path such as {example})")
        if isinstance(value, float):
            fixed[name] = value
            continue
        lower, upper, start = value
        if start is None:
            start = current
            if not lower <= start <= upper:
                raise CalibrationError(
                    f"--params: parameter {name!r}: the start value {start:.6g} (from the "
                    f"vehicle) lies outside the bounds {lower:g}:{upper:g}; widen them or give a "
                    f"start as {name}=lower:upper:start")
        parameters.append(FitParameter(name, lower, upper, float(start), unit))
    if not parameters:
        raise CalibrationError("--params: at least one parameter must be fitted "
                               "(path=lower:upper)")
    return tuple(parameters), fixed


def _damper_axles(parsed, vehicle):
    """The axles whose struts get a fitted bilinear damper (``("half",)`` on a half-car)."""
    names = [_split_axle(n) for n in parsed]
    if vehicle.model != "full":
        return ("half",) if any(base in BILINEAR for _, base in names) else ()
    return tuple(a for a in AXLES
                 if any(base in BILINEAR and axle in (None, a) for axle, base in names))


def _check_damper_path(name, vehicle, fitted_axles):
    parts = name.split(".")
    if vehicle.model == "full":
        if len(parts) < 3 or parts[0] != "axles" or parts[2] != "dampers":
            return
        axle_name, damper_name = parts[1], parts[3] if len(parts) > 3 else ""
        axle = vehicle.axle(axle_name)
        label = f"the {axle_name} struts"
    else:
        if parts[0] != "dampers":
            return
        axle_name, damper_name, axle = "half", parts[1], vehicle
        label = "the struts"
    used = {axle.damper} | {c.damper for c in (axle.left, axle.right) if c.damper is not None}
    if axle_name in fitted_axles:
        raise CalibrationError(f"--params: parameter {name!r}: {label} get the fitted "
                               f"bilinear damper (zeta_c, rho); its damper {damper_name!r} is "
                               "not used")
    if damper_name not in used:
        raise CalibrationError(f"--params: parameter {name!r}: damper {damper_name!r} is not "
                               f"on {label} (they use {', '.join(sorted(used))})")


def _params_message(exc):
    text = str(exc)
    text = text.replace("variable ", "parameter ", 1)
    return text if text.startswith("--params") else f"--params: {text}"


def _start_of(running_gear):
    c_comp, c_reb = running_gear.corner_damper("right").origin_slopes()
    if not c_comp > 0:
        return math.nan, math.nan
    return c_comp / running_gear.critical_damping, c_reb / c_comp


def damper_starts(vehicle):
    """Start values of the bilinear damper parameters: ``{zeta_c, rho}`` of a half-car's
    struts; ``{front.zeta_c, front.rho, rear.zeta_c, rear.rho}`` of a full vehicle's axles."""
    if vehicle.model != "full":
        zeta, rho = _start_of(vehicle)
        return {"zeta_c": zeta, "rho": rho}
    out = {}
    for axle in vehicle.axles:
        zeta, rho = _start_of(axle)
        out[f"{axle.name}.zeta_c"], out[f"{axle.name}.rho"] = zeta, rho
    return out


def held_damper_values(names, vehicle):
    """The start values that complete the bilinear dampers of fitted/fixed ``names``.

    Every strut that gets a fitted bilinear damper needs both ``zeta_c`` and ``rho``; the one
    not given is held at its start (the struts' own damper's slopes).
    """
    starts = damper_starts(vehicle)
    given = set(names)
    out = {}
    if vehicle.model != "full":
        if given & set(BILINEAR):
            out = {k: v for k, v in starts.items() if k not in given}
        return out
    for axle in _damper_axles(given, vehicle):
        for base in BILINEAR:
            if base not in given and f"{axle}.{base}" not in given:
                out[f"{axle}.{base}"] = starts[f"{axle}.{base}"]
    return out


def fitted_vehicle_data(vehicle_data, values):
    """The vehicle file data with parameter values written in (SI numbers).

    Half-car: ``zeta_c`` and ``rho`` (both present) become the bilinear damper
    :data:`CALIBRATED_DAMPER` of both struts (corner overrides removed). Full vehicle: each axle
    with a ``zeta_c``/``rho`` (its own, ``front.zeta_c``, or both axles', ``zeta_c``) gets the
    bilinear damper :data:`CALIBRATED_DAMPER` on its axle's ``C_crit``, in its own (``same_as``
    resolved) table. Other names are vehicle-file paths
    (:func:`rollplane.synthesis.space.apply_vehicle_values`).

    Parameters
    ----------
    vehicle_data : dict
    values : dict
        ``{name: value}``.
    """
    full = file_model(vehicle_data) == "full"
    paths = {vehicle_path(k, full): v for k, v in values.items()
             if _split_axle(k)[1] not in BILINEAR}
    dampers = {k: v for k, v in values.items() if _split_axle(k)[1] in BILINEAR}
    if full and paths:
        vehicle_data = _with_scaling_tables(resolved_data(vehicle_data), paths)
    data = apply_vehicle_values(vehicle_data, paths)
    if not dampers:
        return data
    if file_model(data) != "full":
        data["dampers"][CALIBRATED_DAMPER] = {"type": "bilinear",
                                              "zeta_c": float(values["zeta_c"]),
                                              "rho": float(values["rho"])}
        data["damper"] = CALIBRATED_DAMPER
        for corner in data["corners"].values():
            corner.pop("damper", None)
        return data
    data = resolved_data(data)   # each axle its own table (a copy: data is ours already)
    for axle in AXLES:
        own = {}
        for key, value in dampers.items():
            owner, base = _split_axle(key)
            if owner is None:
                own.setdefault(base, value)
        for key, value in dampers.items():
            owner, base = _split_axle(key)
            if owner == axle:
                own[base] = value
        if not own:
            continue
        missing = [b for b in BILINEAR if b not in own]
        if missing:
            raise CalibrationError(f"{axle} axle: the bilinear damper needs "
                                   f"{', '.join(f'{axle}.{m}' for m in missing)}")
        table = data["axles"][axle]
        table.setdefault("dampers", {})[CALIBRATED_DAMPER] = {
            "type": "bilinear", "zeta_c": float(own["zeta_c"]), "rho": float(own["rho"])}
        table["damper"] = CALIBRATED_DAMPER
        for corner in table.get("corners", {}).values():
            corner.pop("damper", None)
    return data


def vehicle_from_data(data, source):
    """The Vehicle or FullVehicle of vehicle file data (its ``model`` decides)."""
    return any_vehicle_from_dict(data, source)


def vehicle_toml(data, header=""):
    """The TOML text of vehicle file data (tomli-w), with ``header`` as leading comments."""
    import tomli_w

    comments = "".join(f"# {line}\n".replace("# \n", "#\n") for line in header.splitlines())
    # points [y, z] and short number lists on one line, as in the hand-written files
    body = _SHORT_ARRAY.sub(lambda m: "[" + ", ".join(x.rstrip(",") for x in m.group(1).split())
                            + "]", tomli_w.dumps(data))
    text = comments + body
    if tomllib.loads(text) != data:   # what we write must read back as the same data
        raise RuntimeError("vehicle_toml: the TOML text does not read back as the data")
    return text
