"""Design variables of a damper synthesis (SYNTHESIS.md 1).

Three families, freely combined (except the two damper families with each other):

* bilinear damper (Eq. 18 of the paper, MODEL.md 3.3): ``zeta_c`` = C_c / C_crit [-] and
  ``rho`` = C_r / C_c [-]; default bounds [0.05, 0.6] and [1, 8];
* multi-stage (blow-off) damper (:func:`rollplane.damper.multistage`): ``compression_low`` and
  ``rebound_low`` (low-speed slopes [N s/m]), ``compression_knee`` and ``rebound_knee`` (knee
  velocities [m/s]), ``compression_high_ratio`` and ``rebound_high_ratio`` (high-speed slopes as
  ratios of the low-speed ones [-], in [0, 1]);
* any numeric field of the vehicle file by its TOML path, e.g. ``anti_roll_bar.stiffness``
  [N m/rad] or ``corners.right.spring_rate`` [N/m], always in SI units. A path under
  ``corners.right`` (or ``corners.left``) is applied to both corners when the file defines both,
  so that the vehicle stays symmetric (without ``[corners.left]`` the left corner is the mirror
  of the right one anyway). A coordinate of a ``[y, z]`` point is addressed as ``path.y`` or
  ``path.z`` (``sprung.cg.z``, the CG height [m]; the mirrored corner gets ``-y``). The vehicle
  is rebuilt from the modified file data by
  :func:`rollplane.vehicle.vehicle_from_dict`, so every validation of the vehicle file applies.

A variable is given as ``name=lower:upper`` (searched), ``name=lower:upper:levels`` (searched;
``levels`` grid points, grid method only) or ``name=value`` (held fixed). A damper family's
variables must all be present (free or fixed): a synthesis never falls back on a hidden value.
Without damper variables the vehicle's own damper is used.

Full vehicle (FULLCAR.md, a vehicle file with ``model = "full"``)
-----------------------------------------------------------------
* damper variables per axle: ``front.zeta_c``, ``front.rho``, ``rear.zeta_c``, ``rear.rho`` (and
  ``front.compression_low`` ... for the multi-stage family); the damper of an axle is built on
  that axle's critical damping ``C_crit``. A name without an axle (``zeta_c``, ``rho``) means
  both axles; an axle's own variable wins over it. Every axle needs every parameter of the
  family, from one or the other.
* vehicle paths of the full file, e.g. ``axles.rear.corners.right.spring_rate``,
  ``axles.front.anti_roll_bar.stiffness``, ``sprung.pitch_inertia``. A corner path sets both
  corners of that axle (as on the half-car). The axles' ``same_as`` is resolved first (each axle
  gets its own complete table), so a front path changes the front axle only, even where the
  rear says ``same_as = "front"``; a rear path exists even where the rear inherits the value.
* per-axle damper variables on a half-car are refused (the message names the variable).
"""
from __future__ import annotations

import copy
import json
import math
from dataclasses import dataclass

from .. import damper as damper_mod

BILINEAR = {"zeta_c": ("-", "compression damping ratio C_c / C_crit"),
            "rho": ("-", "rebound / compression ratio C_r / C_c")}
MULTISTAGE = {
    "compression_low": ("N s/m", "low-speed compression slope"),
    "compression_knee": ("m/s", "compression knee (blow-off) velocity"),
    "compression_high_ratio": ("-", "high-speed / low-speed compression slope"),
    "rebound_low": ("N s/m", "low-speed rebound slope"),
    "rebound_knee": ("m/s", "rebound knee velocity (as a positive speed)"),
    "rebound_high_ratio": ("-", "high-speed / low-speed rebound slope"),
}
DEFAULT_VARIABLES = "zeta_c=0.05:0.6,rho=1:8"   # SYNTHESIS.md 1
AXLES = ("front", "rear")


class DesignSpaceError(ValueError):
    """An invalid design variable; the message names it."""


@dataclass(frozen=True)
class Variable:
    """One searched design variable.

    Attributes
    ----------
    name : str
        ``zeta_c``, ``rho``, a multi-stage parameter or a TOML path of the vehicle file.
    lower, upper : float
        Bounds (SI units; see :attr:`unit`).
    levels : int or None
        Grid points of this variable (grid method), None to let the budget decide.
    unit : str
    description : str
    family : str
        ``bilinear``, ``multistage`` or ``vehicle``.
    """

    name: str
    lower: float
    upper: float
    levels: int | None
    unit: str
    description: str
    family: str


def _split_axle(name):
    """``("front", "zeta_c")`` for ``front.zeta_c``; ``(None, name)`` for anything else."""
    axle, sep, rest = name.partition(".")
    if sep and axle in AXLES and (rest in BILINEAR or rest in MULTISTAGE):
        return axle, rest
    return None, name


def _family(name):
    name = _split_axle(name)[1]
    if name in BILINEAR:
        return "bilinear"
    if name in MULTISTAGE:
        return "multistage"
    if "." in name:
        return "vehicle"
    raise DesignSpaceError(
        f"variable {name!r}: unknown (bilinear: {', '.join(BILINEAR)}; multi-stage: "
        f"{', '.join(MULTISTAGE)}; or a TOML path of the vehicle file such as "
        "anti_roll_bar.stiffness)")


POINT_COORDINATES = ("y", "z")   # a ``[y, z]`` point's coordinates, addressed as ``path.y``


def _lookup(data, path):
    """The value at a dotted TOML path, or a DesignSpaceError naming what exists there.

    A coordinate of a ``[y, z]`` point is addressed by a last part ``y`` or ``z``
    (``sprung.cg.z``: the CG height [m]).
    """
    node = data
    parts = path.split(".")
    for i, part in enumerate(parts):
        if (isinstance(node, list) and len(node) == 2 and i == len(parts) - 1
                and part in POINT_COORDINATES):
            node = node[POINT_COORDINATES.index(part)]
            break
        if not isinstance(node, dict) or part not in node:
            where = ".".join(parts[:i]) or "top level"
            if isinstance(node, dict):
                keys = ", ".join(sorted(node))
            elif isinstance(node, list) and len(node) == 2:
                keys = "a point [y, z]: address a coordinate as .y or .z"
            else:
                keys = "(not a table)"
            raise DesignSpaceError(f"variable {path!r}: the vehicle file has no {part!r} under "
                                   f"{where} (it has: {keys})")
        node = node[part]
    if isinstance(node, list) and len(node) == 2:
        raise DesignSpaceError(f"variable {path!r}: a point [y, z]; address one coordinate as "
                               f"{path}.y or {path}.z")
    if isinstance(node, bool) or not isinstance(node, (int, float, str)):
        raise DesignSpaceError(f"variable {path!r}: not a number in the vehicle file "
                               f"(got {type(node).__name__})")
    return node


def _paths_to_set(data, path):
    """The paths a TOML-path variable writes: both corners (of its axle) for a corner field."""
    parts = path.split(".")
    if len(parts) > 2 and parts[0] == "corners" and parts[1] in ("left", "right"):
        sides = [s for s in ("right", "left") if s in data.get("corners", {})]
        return [".".join(["corners", side] + parts[2:]) for side in sides]
    if (len(parts) > 4 and parts[0] == "axles" and parts[1] in AXLES and parts[2] == "corners"
            and parts[3] in ("left", "right")):
        corners = data.get("axles", {}).get(parts[1], {}).get("corners", {})
        sides = [s for s in ("right", "left") if s in corners]
        return [".".join(parts[:3] + [side] + parts[4:]) for side in sides]
    return [path]


def resolved_data(data):
    """The vehicle file data with a full vehicle's ``same_as`` resolved (each axle's own complete
    table); a half-car's data unchanged. Both describe the same vehicle."""
    from ..vehicle import VehicleError, file_model
    from ..vehicle.fullcar import _axle_tables

    if file_model(data) != "full" or not isinstance(data.get("axles"), dict):
        return data
    out = copy.deepcopy(data)
    try:
        # one copy per axle: a same_as table shares sub-tables with its base (deepcopy of the
        # pair would keep that sharing, and a front value would reach the rear)
        out["axles"] = {name: copy.deepcopy(table)
                        for name, table in _axle_tables(data["axles"]).items()}
    except VehicleError:
        return data    # invalid axles: the vehicle's own validation reports it
    return out


def apply_vehicle_values(data, values):
    """A deep copy of the vehicle file data with TOML-path variables set (SI numbers).

    Parameters
    ----------
    data : dict
        Parsed vehicle file (:func:`tomllib.loads`).
    values : dict
        ``{toml_path: value}``.
    """
    out = copy.deepcopy(resolved_data(data) if values else data)
    for path, value in values.items():
        for target in _paths_to_set(out, path):
            parts = target.split(".")
            node = out
            for part in parts[:-1]:
                node = node[part]
            if isinstance(node, list):   # a coordinate of a [y, z] point
                # the other corner is the mirror image: its y has the opposite sign
                mirrored = parts[-1] == "y" and target.split(".")[1] != path.split(".")[1]
                node[POINT_COORDINATES.index(parts[-1])] = -float(value) if mirrored \
                    else float(value)
            else:
                node[parts[-1]] = float(value)
    return out


def _parse_number(text, where):
    try:
        value = float(text)
    except ValueError:
        raise DesignSpaceError(f"{where}: expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise DesignSpaceError(f"{where}: must be finite, got {text!r}")
    return value


def parse_variables(spec, third="levels", option="--vars"):
    """``{name: (lower, upper, levels) or value}`` from ``"zeta_c=0.05:0.6,rho=5"`` or a dict.

    A dict may map a name to a number (fixed), a pair ``(lower, upper)`` or a triple
    ``(lower, upper, levels)``.

    Parameters
    ----------
    spec : str or dict
    third : {"levels", "start"}
        Meaning of an optional third field ``lower:upper:x``: grid levels (an integer >= 2,
        synthesis) or a start value within the bounds (calibration, ``rollplane calibrate
        --params``), returned as a float.
    option : str
        The option named in messages.
    """
    if isinstance(spec, dict):
        items = dict(spec)
    else:
        items = {}
        for part in str(spec).split(","):
            part = part.strip()
            if not part:
                continue
            name, sep, value = part.partition("=")
            name = name.strip()
            if not sep or not name:
                raise DesignSpaceError(f"{option}: expected name=lower:upper or name=value, "
                                       f"got {part!r}")
            if name in items:
                raise DesignSpaceError(f"variable {name!r}: given twice")
            fields = value.split(":")
            if len(fields) == 1:
                items[name] = _parse_number(fields[0], f"variable {name!r}")
            elif len(fields) in (2, 3):
                bounds = [_parse_number(f, f"variable {name!r}") for f in fields[:2]]
                if len(fields) == 3:
                    bounds.append(_parse_number(fields[2], f"variable {name!r} {third}"))
                items[name] = tuple(bounds)
            else:
                raise DesignSpaceError(f"variable {name!r}: expected lower:upper[:{third}] or a "
                                       f"value, got {value!r}")
    out = {}
    for name, value in items.items():
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            out[name] = float(value)
            continue
        try:
            bounds = tuple(value)
        except TypeError:
            raise DesignSpaceError(f"variable {name!r}: expected a value or (lower, upper)"
                                   f"[, levels], got {value!r}") from None
        if len(bounds) not in (2, 3):
            raise DesignSpaceError(f"variable {name!r}: expected (lower, upper[, {third}])")
        lower, upper = float(bounds[0]), float(bounds[1])
        extra = None
        if len(bounds) == 3 and third == "start":
            extra = float(bounds[2])
            if not math.isfinite(extra):
                raise DesignSpaceError(f"variable {name!r}: start must be finite, got {extra!r}")
        elif len(bounds) == 3:
            extra = bounds[2]
            if float(extra) != int(extra) or int(extra) < 2:
                raise DesignSpaceError(f"variable {name!r}: levels must be an integer >= 2, "
                                       f"got {extra!r}")
            extra = int(extra)
        if not (math.isfinite(lower) and math.isfinite(upper) and lower < upper):
            raise DesignSpaceError(f"variable {name!r}: bounds must be finite with lower < upper,"
                                   f" got {lower!r}:{upper!r}")
        if extra is not None and third == "start" and not lower <= extra <= upper:
            raise DesignSpaceError(f"variable {name!r}: start {extra!r} lies outside the bounds "
                                   f"{lower!r}:{upper!r}")
        out[name] = (lower, upper, extra)
    if not out:
        raise DesignSpaceError(f"{option}: no variables given")
    return out


@dataclass(frozen=True)
class DesignSpace:
    """Searched variables and fixed values; turns a design into a vehicle and a damper.

    Build one with :meth:`from_spec`. A *design* is a dict ``{variable name: value}`` of the
    searched variables (SI units); :meth:`assignment` adds the fixed values.

    Attributes
    ----------
    variables : tuple of Variable
        The searched variables, in the order given.
    fixed : tuple of (str, float)
        Variables held at a value.
    damper_family : str or None
        ``bilinear``, ``multistage`` or None (the vehicle's own damper).
    model : str
        The vehicle's model, ``half`` or ``full`` (per-axle damper variables: full only).
    """

    variables: tuple
    fixed: tuple
    damper_family: str | None
    model: str = "half"

    @classmethod
    def from_spec(cls, spec, vehicle_data):
        """Parse ``--vars`` text (or a dict, see :func:`parse_variables`) against a vehicle file.

        Parameters
        ----------
        spec : str or dict
        vehicle_data : dict
            The parsed vehicle file (to check the TOML paths).
        """
        from ..vehicle import file_model

        parsed = parse_variables(spec)
        model = file_model(vehicle_data)
        if model != "full":
            per_axle = [name for name in parsed if _split_axle(name)[0] is not None]
            if per_axle:
                raise DesignSpaceError(
                    f"--vars: variable {per_axle[0]!r}: per-axle damper variables need a full "
                    "vehicle (a vehicle file with model = \"full\", or --model full)")
        vehicle_data = resolved_data(vehicle_data)
        families = {_family(name) for name in parsed}
        if {"bilinear", "multistage"} <= families:
            raise DesignSpaceError("variables: bilinear (zeta_c, rho) and multi-stage damper "
                                   "variables cannot be combined")
        damper_family = next((f for f in ("bilinear", "multistage") if f in families), None)
        if damper_family is not None:
            required = BILINEAR if damper_family == "bilinear" else MULTISTAGE
            if model == "full":
                missing = [f"{axle}.{name}" for axle in AXLES for name in required
                           if name not in parsed and f"{axle}.{name}" not in parsed]
            else:
                missing = [name for name in required if name not in parsed]
            if missing:
                raise DesignSpaceError(
                    f"variables: the {damper_family} damper needs {', '.join(missing)} too "
                    "(give a range, or a fixed value as name=value)")
        variables, fixed = [], []
        for name, value in parsed.items():
            family = _family(name)
            if family == "vehicle":
                current = _lookup(vehicle_data, name)
                unit, description = "SI", f"vehicle file field {name} (file value {current!r})"
                checks = [value] if isinstance(value, float) else list(value[:2])
                if any(v < 0 for v in checks):
                    raise DesignSpaceError(f"variable {name!r}: vehicle fields are non-negative")
            else:
                axle, base = _split_axle(name)
                unit, description = (BILINEAR if family == "bilinear" else MULTISTAGE)[base]
                if axle is not None:
                    description = f"{axle} axle: {description}"
                elif model == "full":
                    description = f"both axles: {description}"
                checks = [value] if isinstance(value, float) else list(value[:2])
                for v in checks:
                    _check_damper_value(base, v)
            if isinstance(value, float):
                fixed.append((name, value))
            else:
                lower, upper, levels = value
                variables.append(Variable(name, lower, upper, levels, unit, description, family))
        if not variables:
            raise DesignSpaceError("variables: at least one must be searched (name=lower:upper)")
        return cls(tuple(variables), tuple(fixed), damper_family, model)

    @property
    def names(self):
        """Names of the searched variables."""
        return tuple(v.name for v in self.variables)

    @property
    def bounds(self):
        """``(lower, upper)`` arrays of the searched variables."""
        import numpy as np

        return (np.array([v.lower for v in self.variables]),
                np.array([v.upper for v in self.variables]))

    def assignment(self, design):
        """Every variable's value for a design: the searched ones and the fixed ones."""
        missing = [n for n in self.names if n not in design]
        if missing:
            raise DesignSpaceError(f"design: missing {', '.join(missing)}")
        out = dict(self.fixed)
        out.update({n: float(design[n]) for n in self.names})
        return out

    def vehicle_values(self, design):
        """``{toml_path: value}`` of a design (vehicle-path variables only)."""
        return {k: v for k, v in self.assignment(design).items() if _family(k) == "vehicle"}

    def damper(self, design, critical_damping):
        """The design's strut damper (both struts), or None for the vehicle's own.

        Parameters
        ----------
        design : dict
        critical_damping : float
            ``C_crit`` of the vehicle [N s/m] (reference of ``zeta_c``).
        """
        return self._make_damper(self.assignment(design), critical_damping)

    def axle_values(self, design, axle):
        """The damper parameters of one axle of a full vehicle: ``axle.name``, else ``name``."""
        values = self.assignment(design)
        out = {}
        for key, value in values.items():
            owner, base = _split_axle(key)
            if owner is None and _family(key) != "vehicle":
                out.setdefault(base, value)
        for key, value in values.items():
            owner, base = _split_axle(key)
            if owner == axle:
                out[base] = value
        return out

    def axle_dampers(self, design, vehicle):
        """The design's dampers of a full vehicle, ``{"front": Damper, "rear": Damper}``, each
        built on its axle's critical damping; None for the vehicle's own dampers."""
        if self.damper_family is None:
            return None
        return {axle.name: self._make_damper(self.axle_values(design, axle.name),
                                             axle.critical_damping, f"design {axle.name}")
                for axle in vehicle.axles}

    def _make_damper(self, values, critical_damping, label="design"):
        if self.damper_family == "bilinear":
            return damper_mod.bilinear(values["zeta_c"], values["rho"], critical_damping,
                                       label=label)
        if self.damper_family == "multistage":
            return damper_mod.multistage(
                values["compression_low"], values["compression_knee"],
                values["compression_low"] * values["compression_high_ratio"],
                values["rebound_low"], values["rebound_knee"],
                values["rebound_low"] * values["rebound_high_ratio"], label=label)
        return None

    def to_dict(self):
        """Plain data describing the space (for summaries)."""
        return {"variables": [{"name": v.name, "lower": v.lower, "upper": v.upper,
                               "levels": v.levels, "unit": v.unit, "family": v.family,
                               "description": v.description} for v in self.variables],
                "fixed": dict(self.fixed), "damper_family": self.damper_family,
                **({"model": self.model} if self.model != "half" else {})}

    def design_json(self, design):
        """Canonical JSON of a design's full assignment (part of its store key)."""
        return json.dumps(self.assignment(design), sort_keys=True)


def _check_damper_value(name, value):
    if name.endswith("_high_ratio"):
        if not 0.0 <= value <= 1.0:
            raise DesignSpaceError(f"variable {name!r}: a high-speed slope ratio must be in "
                                   f"[0, 1], got {value!r}")
    elif not value > 0.0:
        raise DesignSpaceError(f"variable {name!r}: must be > 0, got {value!r}")
