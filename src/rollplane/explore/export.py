"""Export of the explorer's case: the command lines that reproduce it and a vehicle TOML file.

Pure functions returning text; the page offers them as browser downloads (the server never
writes or reads a file at a path that came from a request). The vehicle file is the vehicle's own
source text (the packaged default or the file given to ``rollplane explore --vehicle``) with the
page's dampers added as named ``[dampers.<name>]`` tables and selected by the top-level
``damper`` key, so that ``rollplane simulate --vehicle FILE --damper <name> ...`` runs exactly the
page's case.
"""
from __future__ import annotations

import functools
import re
import tomllib

from .case import DAMPER_FIELDS, check_case, check_damper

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
    return frozenset(tomllib.loads(source_text).get("dampers", {}))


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


def _shell(word):
    return word if re.fullmatch(r"[A-Za-z0-9_.,:/=+-]+", word) else "'" + word.replace(
        "'", "'\\''") + "'"


def command_line(case, damper_name, vehicle_file=VEHICLE_FILE, out=None):
    """The ``rollplane`` command that runs ``case`` with the named damper of ``vehicle_file``.

    ``simulate`` for bump, pothole and lateral inputs; ``ride`` (same road realisation: class,
    length, seed) for a random road.
    """
    check_case(case)
    out = out or f"run_{damper_name}"
    args = ["rollplane"]
    if case.input == "road":
        args += ["ride", "--vehicle", vehicle_file, "--preset", case.preset,
                 "--class", case.road_class, "--length", _number(case.road_length),
                 "--seed", str(int(case.road_seed)), "--speed", _number(case.speed)]
    else:
        args += ["simulate", "--vehicle", vehicle_file, "--preset", case.preset,
                 "--input", case.input, "--speed", _number(case.speed)]
        if case.input in ("bump", "pothole"):
            args += ["--amplitude", _number(case.amplitude), "--x-d", _number(case.x_d),
                     "--wheel", case.wheel]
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
