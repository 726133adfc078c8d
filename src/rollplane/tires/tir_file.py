"""Reading TNO / ADAMS tire property files (.tir): sections, units, format, coefficients.

A .tir file is a list of ``[SECTION]`` blocks of ``KEY = value`` lines; ``$`` and ``!`` start a
comment (a whole line, or the rest of a line outside quotes), strings are quoted with ``'`` or
``"``; lines of a section without ``=`` (the ``[SHAPE]`` table and the like) are kept as rows and
not used. Keys are case-insensitive and taken from any section.

Units: ``[UNITS]`` names LENGTH, FORCE, ANGLE, MASS and TIME (missing: SI, the format's
default). The dimensional operating data are converted to SI -- lengths (``UNLOADED_RADIUS``,
``WIDTH``, ...), forces (``FNOMIN``, ``FZMIN``, ``FZMAX``), angles (``ALPMIN``..``CAMMAX``),
speeds, pressures (``NOMPRES``, ``INFLPRES``: FORCE / LENGTH^2, or an explicit ``[UNITS]
PRESSURE`` such as 'kPa' or 'bar'), stiffnesses, masses, inertias.
The Magic Formula coefficients (``P*``, ``Q*``, ``R*``, ``S*``) and scaling factors (``L*``)
are dimensionless by the format's definition (referred to N, m, rad) and never converted. The
unit names are a small explicit table rather than a general unit library, because a .tir file's
unit names are a closed vocabulary ('meter', 'mm', 'newton', 'kN', 'radians', 'deg', ...) in
which a library would misread some ('kn' is a knot to pint).

Format: ``FITTYP`` decides (6 or 21: PAC2002 / MF 5.2; 61 or 62: MF 6.1 / 6.2); without it,
``PROPERTY_FILE_FORMAT`` ('PAC2002', 'MF_05': MF 5.2; 'MF_61', 'MF_62', 'MF61', 'MF62': MF 6.x).

Coefficients: those without which the formula degenerates (the shape, peak and stiffness
factors of ``Fx``, ``Fy`` and ``Mz`` and of the combined-slip weights; MF 6.1 also ``PKY4`` and
``NOMPRES``) and ``FNOMIN``, ``UNLOADED_RADIUS`` are required: a missing one is a
:class:`TireFileError` naming it. Every scaling factor ``L*`` missing is 1 and every other
coefficient missing is 0 -- the MF-Tyre / PAC2002 rule for parameters a file leaves out (a
factor of 1 and a term of 0 switch the effect off). A range (``FZMIN``/``FZMAX``,
``KPUMIN``/``KPUMAX``, ``ALPMIN``/``ALPMAX``, ``CAMMIN``/``CAMMAX``) the file does not give is
not clipped. ``TYRESIDE`` ('LEFT' or 'RIGHT') missing is 'LEFT', MF-Tyre's default.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

from ._layout import KIND_MF61, KIND_PAC2002, MF_COEFFICIENTS, MF_SCALING


class TireFileError(ValueError):
    """A tire property file cannot be used; the message names the file and the key."""


# [UNITS] entry -> {unit name (lower case): factor to SI}
_UNIT_NAMES = {
    "LENGTH": {"meter": 1.0, "metre": 1.0, "m": 1.0, "meters": 1.0, "mm": 1e-3,
               "millimeter": 1e-3, "millimetre": 1e-3, "cm": 1e-2, "centimeter": 1e-2,
               "km": 1e3, "kilometer": 1e3, "inch": 0.0254, "in": 0.0254, "foot": 0.3048,
               "ft": 0.3048},
    "FORCE": {"newton": 1.0, "n": 1.0, "kn": 1e3, "kilonewton": 1e3, "knewton": 1e3,
              "lbf": 4.4482216152605, "pound_force": 4.4482216152605, "kgf": 9.80665},
    "ANGLE": {"radians": 1.0, "radian": 1.0, "rad": 1.0, "degrees": math.pi / 180.0,
              "degree": math.pi / 180.0, "deg": math.pi / 180.0},
    "MASS": {"kg": 1.0, "kilogram": 1.0, "gram": 1e-3, "g": 1e-3, "tonne": 1e3, "t": 1e3,
             "pound_mass": 0.45359237, "lbm": 0.45359237, "slug": 14.593903},
    "TIME": {"second": 1.0, "sec": 1.0, "s": 1.0, "millisecond": 1e-3, "ms": 1e-3,
             "minute": 60.0, "min": 60.0, "hour": 3600.0, "h": 3600.0},
}
_UNIT_KEYS = ("LENGTH", "FORCE", "ANGLE", "MASS", "TIME")
_PRESSURE = (-2, 1, 0, 0, 0)
# an explicit [UNITS] PRESSURE entry, which some files add, overrides FORCE / LENGTH^2
_PRESSURE_NAMES = {"pascal": 1.0, "pa": 1.0, "kpa": 1e3, "kilopascal": 1e3, "bar": 1e5,
                   "mpa": 1e6, "psi": 6894.757293168}
# dimensional keys -> exponents of (LENGTH, FORCE, ANGLE, MASS, TIME)
_DIMENSIONS = {
    **{k: (1, 0, 0, 0, 0) for k in ("UNLOADED_RADIUS", "WIDTH", "RIM_RADIUS", "RIM_WIDTH",
                                     "BOTTOM_OFFST", "Q_RE0")},
    **{k: (0, 1, 0, 0, 0) for k in ("FNOMIN", "FZMIN", "FZMAX")},
    **{k: (0, 0, 1, 0, 0) for k in ("ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX")},
    **{k: (1, 0, 0, 0, -1) for k in ("LONGVL", "VXLOW")},
    **{k: _PRESSURE for k in ("NOMPRES", "INFLPRES", "PRESMIN", "PRESMAX")},
    **{k: (-1, 1, 0, 0, 0) for k in ("VERTICAL_STIFFNESS", "LONGITUDINAL_STIFFNESS",
                                      "LATERAL_STIFFNESS", "BOTTOM_STIFF")},
    "VERTICAL_DAMPING": (-1, 1, 0, 0, 1),
    "MASS": (0, 0, 0, 1, 0),
    **{k: (2, 0, 0, 1, 0) for k in ("IXX", "IYY", "IZZ")},
}

FORMATS = {KIND_PAC2002: "PAC2002", KIND_MF61: "MF6.1"}
_FITTYP = {6: KIND_PAC2002, 21: KIND_PAC2002, 61: KIND_MF61, 62: KIND_MF61}
_PROPERTY_FILE_FORMAT = {"PAC2002": KIND_PAC2002, "MF_05": KIND_PAC2002, "MF_61": KIND_MF61,
                         "MF_62": KIND_MF61, "MF61": KIND_MF61, "MF62": KIND_MF61}

REQUIRED = ("FNOMIN", "UNLOADED_RADIUS", "PCX1", "PDX1", "PKX1", "RBX1", "RCX1",
            "PCY1", "PDY1", "PKY1", "PKY2", "RBY1", "RCY1", "QBZ1", "QCZ1", "QDZ1")
REQUIRED_MF61 = ("PKY4", "NOMPRES")
RANGES = {"FZMIN": 0.0, "FZMAX": math.inf, "KPUMIN": -math.inf, "KPUMAX": math.inf,
          "ALPMIN": -math.inf, "ALPMAX": math.inf, "CAMMIN": -math.inf, "CAMMAX": math.inf}

_SECTION = re.compile(r"^\[([^\]]+)\]")


def _strip_comment(text):
    """The value part of a line: a quoted string, or the text before ``$`` / ``!``."""
    text = text.strip()
    if text[:1] in ("'", '"'):
        end = text.find(text[0], 1)
        if end < 0:
            raise ValueError("unterminated string")
        return text[1:end], True
    for mark in ("$", "!"):
        if mark in text:
            text = text[:text.index(mark)]
    return text.strip(), False


def parse_tir(text, where="tire file"):
    """Sections of a .tir text: ``{SECTION: {KEY: float or str}}`` plus ``{SECTION: rows}``.

    Raises :class:`TireFileError` naming ``where`` and the line for a line that cannot be read.
    """
    sections, tables = {}, {}
    current = None
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line[0] in "$!":
            continue
        match = _SECTION.match(line)
        if match:
            current = match.group(1).strip().upper()
            sections.setdefault(current, {})
            tables.setdefault(current, [])
            continue
        if "=" not in line:
            tables.setdefault(current, []).append(line)
            continue
        key, _, rest = line.partition("=")
        key = key.strip().upper()
        try:
            value, quoted = _strip_comment(rest)
        except ValueError:
            raise TireFileError(f"{where}: line {number}: {key}: unterminated string") from None
        if not quoted:
            try:
                value = float(value)
            except ValueError:
                pass   # an unquoted word (some files write FITTYP-like flags so)
        sections.setdefault(current, {})[key] = value
    return sections, tables


def _unit_factors(units, where):
    factors = []
    for key in _UNIT_KEYS:
        name = units.get(key)
        if name is None:
            factors.append(1.0)
            continue
        table = _UNIT_NAMES[key]
        unit = str(name).strip().lower()
        if unit not in table:
            raise TireFileError(f"{where}: [UNITS] {key} = {name!r} is not a known "
                                f"{key.lower()} unit (expected one of {', '.join(sorted(table))})")
        factors.append(table[unit])
    return factors


def _pressure_factor(units, where):
    """Factor of an explicit ``[UNITS] PRESSURE`` entry (None: FORCE / LENGTH^2)."""
    name = units.get("PRESSURE")
    if name is None:
        return None
    unit = str(name).strip().lower()
    if unit not in _PRESSURE_NAMES:
        raise TireFileError(f"{where}: [UNITS] PRESSURE = {name!r} is not a known pressure unit "
                            f"(expected one of {', '.join(sorted(_PRESSURE_NAMES))})")
    return _PRESSURE_NAMES[unit]


def _format(values, where):
    fittyp = values.get("FITTYP")
    if fittyp is not None:
        try:
            code = int(float(fittyp))
        except (TypeError, ValueError):
            code = None
        if code not in _FITTYP:
            raise TireFileError(f"{where}: FITTYP = {fittyp!r} is not a format rollplane reads "
                                "(6 or 21: PAC2002 / MF 5.2; 61 or 62: MF 6.1 / 6.2)")
        return _FITTYP[code]
    name = values.get("PROPERTY_FILE_FORMAT")
    if name is None:
        raise TireFileError(f"{where}: FITTYP: missing (and no PROPERTY_FILE_FORMAT): the Magic "
                            "Formula version is not stated")
    kind = _PROPERTY_FILE_FORMAT.get(str(name).strip().upper())
    if kind is None:
        raise TireFileError(f"{where}: PROPERTY_FILE_FORMAT = {name!r} is not a format rollplane "
                            f"reads (expected one of {', '.join(_PROPERTY_FILE_FORMAT)})")
    return kind


def _number(values, key, where):
    value = values[key]
    if isinstance(value, str) or not math.isfinite(value):
        raise TireFileError(f"{where}: {key} = {value!r} is not a finite number")
    return float(value)


def read_tir_data(path):
    """Read a .tir file into what :class:`~rollplane.tires.MagicFormulaTire` needs.

    Returns
    -------
    dict
        ``kind`` (``KIND_PAC2002`` / ``KIND_MF61``), ``format`` ("PAC2002" / "MF6.1"),
        ``tyreside`` ("left"/"right"), ``coefficients`` (every block key: SI values, scaling
        factors defaulted to 1 and other coefficients to 0 as the format prescribes),
        ``values`` (every key of the file, SI where dimensional), ``given`` (the keys the file
        gives).

    Raises
    ------
    TireFileError
        For a missing file, an unreadable line, an unknown unit or format, a missing required
        coefficient (each message names the file and the key).
    """
    path = Path(path)
    where = str(path)
    if not path.is_file():
        raise TireFileError(f"tire file {where}: no such file")
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise TireFileError(f"tire file {where}: cannot read it ({exc.strerror})") from None
    sections, _ = parse_tir(text, where)
    values = {}
    for name, section in sections.items():
        if name != "UNITS":       # [UNITS] MASS = 'kg' is not [INERTIA] MASS
            for key, value in section.items():
                values.setdefault(key, value)
    units = sections.get("UNITS", {})
    factors = _unit_factors(units, where)
    pressure_factor = _pressure_factor(units, where)
    for key, exponents in _DIMENSIONS.items():
        if key in values and not isinstance(values[key], str):
            if exponents == _PRESSURE and pressure_factor is not None:
                values[key] = values[key] * pressure_factor
            else:
                values[key] = values[key] * math.prod(f ** e for f, e in zip(factors, exponents))

    kind = _format(values, where)
    for key in REQUIRED + (REQUIRED_MF61 if kind == KIND_MF61 else ()):
        if key not in values:
            raise TireFileError(f"{where}: {key}: missing (the {FORMATS[kind]} formula needs it)")
    coefficients = {}
    for key in MF_SCALING:
        coefficients[key] = _number(values, key, where) if key in values else 1.0
    for key in MF_COEFFICIENTS:
        coefficients[key] = _number(values, key, where) if key in values else 0.0
    for key, default in RANGES.items():
        coefficients[key] = _number(values, key, where) if key in values else default
    for key in ("FNOMIN", "UNLOADED_RADIUS"):
        coefficients[key] = _number(values, key, where)
        if coefficients[key] <= 0.0:
            raise TireFileError(f"{where}: {key} must be > 0, got {values[key]!r}")
    if coefficients["LFZO"] <= 0.0:
        raise TireFileError(f"{where}: LFZO must be > 0, got {coefficients['LFZO']!r}")
    if kind == KIND_MF61:
        coefficients["NOMPRES"] = _number(values, "NOMPRES", where)
        if coefficients["NOMPRES"] <= 0.0:
            raise TireFileError(f"{where}: NOMPRES must be > 0, got {values['NOMPRES']!r}")
        coefficients["PRESSURE"] = (_number(values, "INFLPRES", where) if "INFLPRES" in values
                                    else coefficients["NOMPRES"])
    else:
        coefficients["NOMPRES"] = coefficients["PRESSURE"] = 0.0
    for low, high in (("FZMIN", "FZMAX"), ("KPUMIN", "KPUMAX"), ("ALPMIN", "ALPMAX"),
                      ("CAMMIN", "CAMMAX")):
        if not coefficients[low] < coefficients[high]:
            raise TireFileError(f"{where}: {low} = {coefficients[low]:g} must be below "
                                f"{high} = {coefficients[high]:g}")
    if coefficients["FZMIN"] < 0.0:
        raise TireFileError(f"{where}: FZMIN must be >= 0, got {coefficients['FZMIN']:g}")
    side = str(values.get("TYRESIDE", "LEFT")).strip().upper()
    if side not in ("LEFT", "RIGHT"):
        raise TireFileError(f"{where}: TYRESIDE = {values['TYRESIDE']!r}: expected 'LEFT' or "
                            "'RIGHT'")
    return {"kind": kind, "format": FORMATS[kind], "tyreside": side.lower(),
            "coefficients": coefficients, "values": values, "given": frozenset(values)}
