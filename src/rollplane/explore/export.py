"""Export of the explorer's case: the command lines that reproduce it and a vehicle TOML file.

Pure functions returning text; the page offers them as browser downloads (the server never
writes or reads a file at a path that came from a request). The vehicle file is the vehicle's own
source text (the packaged default or the file given to ``rollplane explore --vehicle``) with the
page's dampers added as named ``[dampers.<name>]`` tables and selected by the top-level
``damper`` key, so that ``rollplane simulate --vehicle FILE --damper <name> ...`` runs exactly the
page's case. A full vehicle's file is written anew (:func:`rollplane.vehicle.full_vehicle_to_toml`,
which reads back to an equal vehicle) with both dampers in each axle's ``dampers``, built on that
axle's own critical damping, and damper A selected on both axles.
"""
from __future__ import annotations

import functools
import re
import tomllib

from .case import DAMPER_FIELDS, build_damper, check_case, check_damper, is_steering

VEHICLE_FILE = "rollplane_explore_vehicle.toml"
SCRIPT_FILE = "rollplane_explore_case.sh"
LABELS = ("A", "B")

_TOP_DAMPER = re.compile(r"""^(\s*damper\s*=\s*)("[^"\n]*"|'[^'\n]*')(.*)$""")
_HEADER = re.compile(r"^\s*\[+\s*([^\]]+?)\s*\]+")


def _number(value):
    """Shortest text that reads back as the same float (``repr``), ``3`` for ``3.0``."""
    value = float(value)
    return str(int(value)) if value.is_integer() and abs(value) < 1e15 else repr(value)


@functools.lru_cache(maxsize=8)
def _existing_dampers(source_text):
    data = tomllib.loads(source_text)
    names = set(data.get("dampers", {}))
    for axle in data.get("axles", {}).values():   # a full vehicle's per-axle dampers
        names.update(axle.get("dampers", {}))
    return frozenset(names)


def damper_names(source_text, labels=LABELS):
    """Names of the exported dampers, ``explore_A``, ``explore_B``, not already in the file."""
    existing = _existing_dampers(source_text)
    names = {}
    for label in labels:
        name, k = f"explore_{label}", 2
        while name in existing:
            name, k = f"explore_{label}_{k}", k + 1
        names[label] = name
    return names


def damper_table(name, values):
    """TOML text of one damper dictionary (SI numbers, which the vehicle file reads as SI)."""
    check_damper(values)
    lines = [f'[dampers."{name}"]', f'type = "{values["kind"]}"']
    units = {"linear": "N s/m"}
    for key, spec in DAMPER_FIELDS[values["kind"]].items():
        unit = "" if spec.unit == "-" else f"  # [{units.get(values['kind'], spec.unit)}]"
        lines.append(f"{key} = {_number(values[key])}{unit}")
    return "\n".join(lines) + "\n"


def vehicle_toml(source_text, dampers, selected="A"):
    """The vehicle file with the page's dampers.

    Parameters
    ----------
    source_text : str
        The vehicle's TOML source.
    dampers : dict
        Label (``"A"``, ``"B"``) -> damper dictionary (:mod:`.case`, SI values).
    selected : str
        The label whose damper the top-level ``damper`` key selects.

    Returns
    -------
    str
        The new file's text. Per-corner ``damper`` overrides are commented out: the page puts
        one damper on both struts.

    Raises
    ------
    ValueError
        If the source has no top-level ``damper = "..."`` line to replace.
    """
    names = damper_names(source_text, tuple(dampers))
    out, table, replaced = [], None, False
    for line in source_text.splitlines():
        header = _HEADER.match(line)
        if header:
            table = header.group(1)
        match = _TOP_DAMPER.match(line)
        if match and table is None:
            line = f'{match.group(1)}"{names[selected]}"  # damper {selected} of rollplane explore'
            replaced = True
        elif match and table is not None and table.replace('"', "").startswith("corners."):
            line = "# " + line.strip() + "  # (rollplane explore: both struts use 'damper')"
        out.append(line)
    if not replaced:
        raise ValueError("vehicle file: no top-level 'damper = \"...\"' line to replace")
    text = "\n".join(out).rstrip("\n") + "\n"
    text += "\n# Dampers of rollplane explore (SI numbers: N s/m, m/s)\n"
    for label, values in dampers.items():
        text += "\n" + damper_table(names[label], values)
    tomllib.loads(text)   # a file that does not parse is never offered
    return text


def full_vehicle_toml(vehicle, source_text, dampers, selected="A"):
    """The full vehicle's file with the page's dampers on both axles.

    Parameters
    ----------
    vehicle : FullVehicle
        The page's vehicle.
    source_text : str
        Its TOML source (for the names already taken).
    dampers : dict
        Label -> damper dictionary (:mod:`.case`, SI values).
    selected : str
        The label whose damper both axles use.

    Returns
    -------
    str
        A full-vehicle file (:func:`rollplane.vehicle.full_vehicle_to_toml`): each axle's
        ``dampers`` hold the page's dampers (a bilinear one on that axle's ``C_crit``), its
        ``damper`` is the selected one; per-corner damper choices are dropped (the page puts one
        damper on every strut).
    """
    from ..vehicle import full_vehicle_to_toml

    names = damper_names(source_text, tuple(dampers))
    out = vehicle
    for label in [k for k in dampers if k != selected] + [selected]:   # the selected one last
        check_damper(dampers[label])
        for axle in vehicle.axles:
            damper = build_damper(dampers[label], vehicle, names[label], axle.critical_damping)
            out = out.with_damper(damper, axle=axle.name)
    text = full_vehicle_to_toml(out, header=(
        f"rollplane explore: vehicle {vehicle.name!r} ({vehicle.source}) with dampers "
        f"{', '.join(f'{k} = {names[k]}' for k in dampers)} on both axles; damper "
        f"{selected} selected"))
    tomllib.loads(text)   # a file that does not parse is never offered
    return text


def vehicle_file(vehicle, source_text, dampers, selected="A"):
    """The exported vehicle file of either model (:func:`vehicle_toml` for a half-car,
    :func:`full_vehicle_toml` for a full vehicle)."""
    if vehicle.model == "full":
        return full_vehicle_toml(vehicle, source_text, dampers, selected)
    return vehicle_toml(source_text, dampers, selected)


def _shell(word):
    return word if re.fullmatch(r"[A-Za-z0-9_.,:/=+-]+", word) else "'" + word.replace(
        "'", "'\\''") + "'"


def command_line(case, damper_name, vehicle_file=VEHICLE_FILE, out=None):
    """The ``rollplane`` command that runs ``case`` with the named damper of ``vehicle_file``.

    ``simulate`` for bump, pothole, lateral, braking and steering inputs (a steering test's
    speed in m/s, as ``simulate --speed`` takes it); ``ride`` (same road realisation:
    class, length, seed) for a random road. The vehicle file says its model (a full vehicle's:
    ``model = "full"``).
    """
    check_case(case)
    out = out or f"run_{damper_name}"
    args = ["rollplane"]
    if case.input == "road":
        args += ["ride", "--vehicle", vehicle_file, "--preset", case.preset,
                 "--class", case.road_class, "--length", _number(case.road_length),
                 "--seed", str(int(case.road_seed)), "--speed", _number(case.speed)]
    else:
        speed = case.test_speed if is_steering(case) else case.speed
        args += ["simulate", "--vehicle", vehicle_file, "--preset", case.preset,
                 "--input", case.input, "--speed", _number(speed)]
        if is_steering(case):
            args += ["--steer", _number(case.steer)]
            if case.input == "step-steer":
                args += ["--steer-rate", _number(case.steer_rate)]
        elif case.input in ("bump", "pothole"):
            args += ["--amplitude", _number(case.amplitude), "--x-d", _number(case.x_d),
                     "--wheel", case.wheel]
        elif case.input == "braking":
            args += ["--a-x", _number(case.a_x), "--sigma", _number(case.sigma)]
        else:
            args += ["--a-max", _number(case.a_max), "--sigma", _number(case.sigma)]
        args += ["--duration", _number(case.duration)]
    args += ["--damper", damper_name, "--out", out]
    return " ".join(_shell(a) for a in args)


def script(case, dampers, source_text, vehicle_name):
    """The shell script of the case: one command per damper, with the vehicle file's name."""
    names = damper_names(source_text, tuple(dampers))
    lines = ["#!/bin/sh",
             f"# rollplane explore: the case of the page on vehicle {vehicle_name!r}.",
             f"# Needs the vehicle file {VEHICLE_FILE} (Export > vehicle) in this folder.",
             "set -e"]
    for label in dampers:
        lines.append(f"# damper {label}")
        lines.append(command_line(case, names[label]))
    return "\n".join(lines) + "\n"
