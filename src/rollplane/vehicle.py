"""Vehicle data: frozen dataclasses, TOML loading with units, and validation.

A vehicle file (TOML) gives the sprung mass, the anti-roll bar, the right corner (and optionally
the left one; otherwise it is the mirror image) with its tire and double-wishbone hard points,
and a set of named dampers. The default vehicle (Table 1 of the paper with the geometry of
MODEL.md 3.2) ships with the package as ``data/default_vehicle.toml`` and is the only place those
numbers are written down.

Values are SI numbers or strings with a unit (``"200 kN/m"``); a unit of the wrong kind, an
unknown or missing key, a non-finite or non-physical value, or a linkage that cannot move through
its travel is rejected with a :class:`VehicleError` naming the field.
"""
from __future__ import annotations

import dataclasses
import functools
import math
import re
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from types import MappingProxyType

from . import damper as damper_mod
from . import kinematics

DEFAULT_VEHICLE_RESOURCE = "default_vehicle.toml"
ASSEMBLY_CHECK_TRAVEL = 0.05   # the linkage must assemble over +/- this wheel travel [m]


class VehicleError(ValueError):
    """A vehicle definition is invalid; the message names the field."""


# --- units ---------------------------------------------------------------------------------
# dimension -> {normalised unit text: factor to SI}
_UNITS = {
    "mass": {"kg": 1.0, "g": 1e-3, "t": 1e3, "lb": 0.45359237},
    "inertia": {"kgm^2": 1.0, "kgm2": 1.0, "gmm^2": 1e-9, "lbft^2": 0.0421401101},
    "length": {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "in": 0.0254},
    "stiffness": {"n/m": 1.0, "kn/m": 1e3, "n/mm": 1e3, "lbf/in": 175.126835},
    "damping": {"ns/m": 1.0, "kns/m": 1e3, "ns/mm": 1e3, "lbfs/in": 175.126835},
    "torsional_stiffness": {"nm/rad": 1.0, "knm/rad": 1e3, "nm/deg": 180.0 / math.pi},
    "acceleration": {"m/s^2": 1.0, "m/s2": 1.0},
    "velocity": {"m/s": 1.0, "mm/s": 1e-3},
    "force": {"n": 1.0, "kn": 1e3},
    "dimensionless": {"": 1.0, "-": 1.0},
}
_UNIT_LABEL = {"mass": "kg", "inertia": "kg m^2", "length": "m", "stiffness": "N/m",
               "damping": "N s/m", "torsional_stiffness": "N m/rad", "acceleration": "m/s^2",
               "velocity": "m/s", "force": "N", "dimensionless": "-"}
_NUMBER_UNIT = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


def _quantity(value, dimension, where):
    """A float in SI from a number (already SI) or a ``"number unit"`` string."""
    if isinstance(value, bool):
        raise VehicleError(f"{where}: expected a number in {_UNIT_LABEL[dimension]}, got {value!r}")
    if isinstance(value, (int, float)):
        number = float(value)
    elif isinstance(value, str):
        match = _NUMBER_UNIT.match(value)
        if not match:
            raise VehicleError(f"{where}: cannot read {value!r} as a number with a unit")
        unit = re.sub(r"[\s*·.]", "", match.group(2)).lower()
        factors = _UNITS[dimension]
        if unit not in factors:
            raise VehicleError(
                f"{where}: unit {match.group(2)!r} is not a {dimension.replace('_', ' ')} unit "
                f"(expected e.g. {_UNIT_LABEL[dimension]!r})")
        number = float(match.group(1)) * factors[unit]
    else:
        raise VehicleError(f"{where}: expected a number in {_UNIT_LABEL[dimension]}, got {value!r}")
    if not math.isfinite(number):
        raise VehicleError(f"{where}: must be finite, got {value!r}")
    return number


def quantity_si(value, where):
    """A vehicle-file value in SI, whatever its dimension: a number, or ``"number unit"`` with
    any unit of the vehicle file (``"247 kg m^2"`` -> 247.0, ``"200 kN/m"`` -> 200000.0).

    Parameters
    ----------
    value : float or str
    where : str
        The field, named in the :class:`VehicleError` of an unreadable value.
    """
    if isinstance(value, str):
        match = _NUMBER_UNIT.match(value)
        unit = re.sub(r"[\s*·.]", "", match.group(2)).lower() if match else None
        for dimension, factors in _UNITS.items():
            if unit in factors:
                return _quantity(value, dimension, where)
        if match:
            raise VehicleError(f"{where}: unknown unit {match.group(2)!r}")
    return _quantity(value, "dimensionless", where)


def _positive(value, dimension, where):
    number = _quantity(value, dimension, where)
    if not number > 0:
        raise VehicleError(f"{where}: must be > 0, got {value!r}")
    return number


def _point(value, where):
    if not (isinstance(value, (list, tuple)) and len(value) == 2):
        raise VehicleError(f"{where}: expected a point [y, z] in m, got {value!r}")
    return (_quantity(value[0], "length", f"{where}[y]"), _quantity(value[1], "length", f"{where}[z]"))


def _keys(table, required, optional, where):
    if not isinstance(table, dict):
        raise VehicleError(f"{where}: expected a table, got {table!r}")
    unknown = sorted(set(table) - set(required) - set(optional))
    if unknown:
        raise VehicleError(f"{where}: unknown key(s) {', '.join(unknown)} "
                           f"(allowed: {', '.join(sorted(set(required) | set(optional)))})")
    missing = [key for key in required if key not in table]
    if missing:
        raise VehicleError(f"{where}: missing key(s) {', '.join(missing)}")


# --- data classes --------------------------------------------------------------------------

@dataclass(frozen=True)
class Tire:
    """Tire of one corner.

    Attributes
    ----------
    vertical_stiffness : float  ``K_t`` [N/m]
    vertical_damping : float    ``C_t`` [N s/m]
    lateral_stiffness : float   ``K_tl`` [N/m]
    radius : float              effective loaded radius ``R`` [m]
    """

    vertical_stiffness: float
    vertical_damping: float
    lateral_stiffness: float
    radius: float


@dataclass(frozen=True)
class HardPoints:
    """Double-wishbone hard points of one corner at design, ``(y, z)`` in m (MODEL.md 3.2)."""

    wheel_centre: tuple            # C
    upper_ball_joint: tuple        # N
    lower_ball_joint: tuple        # P
    upper_arm_pivot: tuple         # M
    lower_arm_pivot: tuple         # O
    strut_upper_mount: tuple       # B
    arb_chassis_mount: tuple       # Tc
    strut_lower_mount_ratio: float  # l_OA / l_OP [-]
    arb_link_ratio: float           # l_OTs / l_OP [-]

    POINTS = ("wheel_centre", "upper_ball_joint", "lower_ball_joint", "upper_arm_pivot",
              "lower_arm_pivot", "strut_upper_mount", "arb_chassis_mount")

    def mirrored(self):
        """The mirror image about the centreline (``y -> -y``)."""
        return dataclasses.replace(self, **{name: kinematics.mirror_point(getattr(self, name))
                                            for name in self.POINTS})

    @property
    def upper_arm_length(self):
        """``l_MN`` [m]."""
        return math.dist(self.upper_ball_joint, self.upper_arm_pivot)

    @property
    def lower_arm_length(self):
        """``l_OP`` [m]."""
        return math.dist(self.lower_ball_joint, self.lower_arm_pivot)


@dataclass(frozen=True)
class Corner:
    """One wheel assembly with its strut, tire and linkage.

    Attributes
    ----------
    unsprung_mass : float          ``m_u`` [kg]
    unsprung_roll_inertia : float  ``I_ux`` [kg m^2]
    spring_rate : float            ``K_s`` along the strut [N/m]
    tire : Tire
    hard_points : HardPoints
    damper : str or None           name of this corner's damper (None: the vehicle's)
    bump_stop_clearance : float or None
        strut compression travel available from the static position [m] (travel limit of the
        ride measures, ROADS.md 5); None: not given
    """

    unsprung_mass: float
    unsprung_roll_inertia: float
    spring_rate: float
    tire: Tire
    hard_points: HardPoints
    damper: str | None = None
    bump_stop_clearance: float | None = None

    def mirrored(self):
        return dataclasses.replace(self, hard_points=self.hard_points.mirrored())


@dataclass(frozen=True)
class Sprung:
    """The sprung mass (chassis).

    Attributes
    ----------
    mass : float                 ``m_s`` [kg]
    roll_inertia : float         ``I_x`` about the CG [kg m^2]
    cg : tuple                   ``G`` [m]
    roll_centre : tuple or None  ``Rc`` override [m]; None: the kinematic roll centre
    """

    mass: float
    roll_inertia: float
    cg: tuple
    roll_centre: tuple | None = None


@dataclass(frozen=True)
class AntiRollBar:
    """Anti-roll bar: torsional rate ``K_tb`` [N m/rad], lever length ``L_T`` [m]."""

    stiffness: float
    lever_length: float


@dataclass(frozen=True)
class Vehicle:
    """A roll-plane vehicle definition (see the module docstring).

    Attributes
    ----------
    name : str
    gravity : float              ``g`` [m/s^2]
    critical_damping : float     ``C_crit`` [N s/m], reference for damping ratios
    damper : str                 name of the struts' damper in ``dampers``
    sprung : Sprung
    anti_roll_bar : AntiRollBar
    left, right : Corner
    dampers : mapping of str to :class:`rollplane.damper.Damper`
    source : str                 where the data came from (file path or "default")
    """

    name: str
    gravity: float
    critical_damping: float
    damper: str
    sprung: Sprung
    anti_roll_bar: AntiRollBar
    left: Corner
    right: Corner
    dampers: MappingProxyType = field(compare=False)
    source: str = "default"

    @functools.cached_property
    def roll_centre(self):
        """Roll centre ``Rc0`` at design [m]: the override, or the kinematic roll centre."""
        if self.sprung.roll_centre is not None:
            return self.sprung.roll_centre
        return kinematic_roll_centre(self)

    @property
    def half_track(self):
        """Half the track width (mean of the wheel-centre |y|) [m]."""
        return 0.5 * (abs(self.left.hard_points.wheel_centre[0])
                      + abs(self.right.hard_points.wheel_centre[0]))

    def corner(self, side):
        """The ``"left"`` or ``"right"`` corner."""
        if side not in ("left", "right"):
            raise ValueError(f"side must be 'left' or 'right', got {side!r}")
        return self.left if side == "left" else self.right

    def corner_damper(self, side):
        """The :class:`~rollplane.damper.Damper` of one corner."""
        name = self.corner(side).damper or self.damper
        return self.dampers[name]

    def with_damper(self, damper):
        """A copy whose struts (both) use ``damper`` (a name in ``dampers`` or a Damper)."""
        if isinstance(damper, str):
            if damper not in self.dampers:
                raise VehicleError(f"damper: unknown damper {damper!r} "
                                   f"(this vehicle has: {', '.join(self.dampers)})")
            name, dampers = damper, self.dampers
        elif isinstance(damper, damper_mod.Damper):
            name = damper.label
            dampers = MappingProxyType({**self.dampers, name: damper})
        else:
            raise TypeError(f"damper must be a name or a Damper, got {type(damper).__name__}")
        return dataclasses.replace(
            self, damper=name, dampers=dampers,
            left=dataclasses.replace(self.left, damper=None),
            right=dataclasses.replace(self.right, damper=None))

    def replace(self, **changes):
        """A validated copy with top-level fields replaced (``dataclasses.replace`` + checks)."""
        vehicle = dataclasses.replace(self, **changes)
        validate(vehicle)
        return vehicle


def kinematic_roll_centre(vehicle):
    """Kinematic roll centre of the design geometry (instant-centre method, MODEL.md 3.2) [m]."""
    geo_left = kinematics.side_geometry(vehicle.left.hard_points, (0.0, 0.0),
                                        vehicle.left.tire.radius)
    geo_right = kinematics.side_geometry(vehicle.right.hard_points, (0.0, 0.0),
                                         vehicle.right.tire.radius)
    return kinematics.kinematic_roll_centre(geo_left, geo_right)


# --- loading -------------------------------------------------------------------------------

_TOP = ("name", "gravity", "critical_damping", "damper", "sprung", "anti_roll_bar", "corners",
        "dampers")
_CORNER = ("unsprung_mass", "unsprung_roll_inertia", "spring_rate", "tire", "hard_points")
_TIRE = ("vertical_stiffness", "vertical_damping", "lateral_stiffness", "radius")
_DAMPER_KEYS = {
    "linear": ("coefficient",),
    "bilinear": ("zeta_c", "rho"),
    "multistage": ("compression_low", "compression_knee", "compression_high", "rebound_low",
                   "rebound_knee", "rebound_high"),
    "tabulated": ("velocity", "force"),
}


def default_vehicle_text():
    """The packaged default vehicle file, as text (commented; the template of ``rollplane init``)."""
    return resources.files("rollplane.data").joinpath(DEFAULT_VEHICLE_RESOURCE).read_text("utf-8")


def load_vehicle(path=None):
    """Load and validate a vehicle TOML file; without ``path``, the built-in default vehicle.

    Parameters
    ----------
    path : str or Path, optional
        A vehicle file (see ``rollplane init`` for a commented template).

    Returns
    -------
    Vehicle

    Raises
    ------
    VehicleError
        For unreadable files and every invalid field, with the field's name in the message.
    """
    if path is None:
        return _default_vehicle()
    source = str(path)
    data = read_toml(path, "vehicle file", VehicleError)
    try:
        return vehicle_from_dict(data, source)
    except VehicleError as exc:
        raise VehicleError(f"vehicle file {source}: {exc}") from None


def read_toml(path, kind, error):
    """Parse a TOML file; an unreadable or invalid file raises ``error`` naming ``kind`` and path."""
    try:
        text = Path(path).read_text("utf-8")
    except OSError as exc:
        raise error(f"{kind} {path}: cannot read it ({exc.strerror})") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise error(f"{kind} {path}: not valid TOML ({exc})") from None


@functools.lru_cache(maxsize=1)
def _default_vehicle():
    """The built-in vehicle, parsed and validated once (vehicles are immutable)."""
    return vehicle_from_dict(tomllib.loads(default_vehicle_text()), "default")


def vehicle_from_dict(data, source="dict"):
    """Build and validate a :class:`Vehicle` from the parsed TOML structure."""
    _keys(data, _TOP, (), "top level")
    if not isinstance(data["name"], str):
        raise VehicleError("name: expected a string")
    sprung_t = data["sprung"]
    _keys(sprung_t, ("mass", "roll_inertia", "cg"), ("roll_centre",), "sprung")
    sprung = Sprung(
        mass=_positive(sprung_t["mass"], "mass", "sprung.mass"),
        roll_inertia=_positive(sprung_t["roll_inertia"], "inertia", "sprung.roll_inertia"),
        cg=_point(sprung_t["cg"], "sprung.cg"),
        roll_centre=(_point(sprung_t["roll_centre"], "sprung.roll_centre")
                     if "roll_centre" in sprung_t else None))
    arb_t = data["anti_roll_bar"]
    _keys(arb_t, ("stiffness", "lever_length"), (), "anti_roll_bar")
    arb_stiffness = _quantity(arb_t["stiffness"], "torsional_stiffness", "anti_roll_bar.stiffness")
    if arb_stiffness < 0:
        raise VehicleError("anti_roll_bar.stiffness: must be >= 0 (0: no bar)")
    arb = AntiRollBar(arb_stiffness,
                      _positive(arb_t["lever_length"], "length", "anti_roll_bar.lever_length"))

    corners_t = data["corners"]
    _keys(corners_t, ("right",), ("left",), "corners")
    right = _corner(corners_t["right"], "corners.right")
    left = _corner(corners_t["left"], "corners.left") if "left" in corners_t else right.mirrored()

    dampers_t = data["dampers"]
    if not isinstance(dampers_t, dict) or not dampers_t:
        raise VehicleError("dampers: expected a table of at least one named damper")
    critical = _positive(data["critical_damping"], "damping", "critical_damping")
    dampers = {name: _damper(name, table, critical) for name, table in dampers_t.items()}
    vehicle = Vehicle(
        name=data["name"],
        gravity=_positive(data["gravity"], "acceleration", "gravity"),
        critical_damping=critical,
        damper=data["damper"],
        sprung=sprung, anti_roll_bar=arb, left=left, right=right,
        dampers=MappingProxyType(dampers), source=source)
    validate(vehicle)
    return vehicle


def _corner(table, where):
    _keys(table, _CORNER, ("damper", "bump_stop_clearance"), where)
    tire_t = table["tire"]
    _keys(tire_t, _TIRE, (), f"{where}.tire")
    tire = Tire(
        vertical_stiffness=_positive(tire_t["vertical_stiffness"], "stiffness",
                                     f"{where}.tire.vertical_stiffness"),
        vertical_damping=_quantity(tire_t["vertical_damping"], "damping",
                                   f"{where}.tire.vertical_damping"),
        lateral_stiffness=_positive(tire_t["lateral_stiffness"], "stiffness",
                                    f"{where}.tire.lateral_stiffness"),
        radius=_positive(tire_t["radius"], "length", f"{where}.tire.radius"))
    if tire.vertical_damping < 0:
        raise VehicleError(f"{where}.tire.vertical_damping: must be >= 0")
    hp_t = table["hard_points"]
    _keys(hp_t, HardPoints.POINTS + ("strut_lower_mount_ratio", "arb_link_ratio"), (),
          f"{where}.hard_points")
    points = {name: _point(hp_t[name], f"{where}.hard_points.{name}") for name in HardPoints.POINTS}
    ratios = {}
    for name in ("strut_lower_mount_ratio", "arb_link_ratio"):
        ratio = _quantity(hp_t[name], "dimensionless", f"{where}.hard_points.{name}")
        if not 0.0 < ratio <= 1.0:
            raise VehicleError(f"{where}.hard_points.{name}: must be in (0, 1] (a point on the "
                               f"lower arm, as a fraction of its length), got {ratio}")
        ratios[name] = ratio
    damper_name = table.get("damper")
    if damper_name is not None and not isinstance(damper_name, str):
        raise VehicleError(f"{where}.damper: expected a damper name")
    return Corner(
        unsprung_mass=_positive(table["unsprung_mass"], "mass", f"{where}.unsprung_mass"),
        unsprung_roll_inertia=_positive(table["unsprung_roll_inertia"], "inertia",
                                        f"{where}.unsprung_roll_inertia"),
        spring_rate=_positive(table["spring_rate"], "stiffness", f"{where}.spring_rate"),
        tire=tire, hard_points=HardPoints(**points, **ratios), damper=damper_name,
        bump_stop_clearance=(_positive(table["bump_stop_clearance"], "length",
                                       f"{where}.bump_stop_clearance")
                             if "bump_stop_clearance" in table else None))


def _damper(name, table, critical):
    where = f"dampers.{name}"
    if not isinstance(table, dict) or "type" not in table:
        raise VehicleError(f"{where}: expected a table with a 'type' "
                           f"({', '.join(_DAMPER_KEYS)})")
    kind = table["type"]
    if kind not in _DAMPER_KEYS:
        raise VehicleError(f"{where}.type: unknown damper type {kind!r} "
                           f"(one of {', '.join(_DAMPER_KEYS)})")
    _keys(table, ("type",) + _DAMPER_KEYS[kind], (), where)
    try:
        if kind == "linear":
            return damper_mod.linear(_positive(table["coefficient"], "damping",
                                               f"{where}.coefficient"), label=name)
        if kind == "bilinear":
            return damper_mod.bilinear(_positive(table["zeta_c"], "dimensionless", f"{where}.zeta_c"),
                                       _positive(table["rho"], "dimensionless", f"{where}.rho"),
                                       critical, label=name)
        if kind == "multistage":
            values = {}
            for key in _DAMPER_KEYS["multistage"]:
                dimension = "velocity" if key.endswith("knee") else "damping"
                values[key] = _quantity(table[key], dimension, f"{where}.{key}")
            return damper_mod.multistage(**values, label=name)
        velocity, force = table["velocity"], table["force"]
        if not (isinstance(velocity, list) and isinstance(force, list)):
            raise VehicleError(f"{where}: velocity and force must be lists")
        v = [_quantity(x, "velocity", f"{where}.velocity[{i}]") for i, x in enumerate(velocity)]
        f = [_quantity(x, "force", f"{where}.force[{i}]") for i, x in enumerate(force)]
        return damper_mod.tabulated(v, f, label=name)
    except VehicleError:
        raise
    except ValueError as exc:
        raise VehicleError(f"{where}: {exc}") from None


def validate(vehicle):
    """Check a vehicle for physical sense; raise :class:`VehicleError` naming the field."""
    if vehicle.damper not in vehicle.dampers:
        raise VehicleError(f"damper: {vehicle.damper!r} is not one of the dampers "
                           f"({', '.join(vehicle.dampers)})")
    for side in ("right", "left"):  # right first: a mirrored left fails only where the right does
        corner = vehicle.corner(side)
        where = f"corners.{side}"
        if corner.damper is not None and corner.damper not in vehicle.dampers:
            raise VehicleError(f"{where}.damper: {corner.damper!r} is not one of the dampers")
        _validate_linkage(corner, side, where)
    half_track = vehicle.half_track
    gy, gz = vehicle.sprung.cg
    if not 0.0 < gz < 5.0:
        raise VehicleError(f"sprung.cg: the CG must be above the ground (0 < z < 5 m), got z = {gz}")
    if not abs(gy) < half_track:
        raise VehicleError(f"sprung.cg: the CG must lie between the wheels (|y| < {half_track:.3f} m)"
                           f", got y = {gy}")
    where = "sprung.roll_centre" if vehicle.sprung.roll_centre is not None else \
        "sprung.roll_centre (kinematic, from the hard points)"
    try:
        rcy, rcz = vehicle.roll_centre
    except ValueError as exc:
        raise VehicleError(f"{where}: {exc}") from None
    if not abs(rcy) < half_track:
        raise VehicleError(f"{where}: the roll centre must lie between the wheels, got y = {rcy:.4f} m")
    if not -0.5 < rcz < gz:
        raise VehicleError(f"{where}: the roll centre must lie below the CG (z = {gz} m) and no "
                           f"more than 0.5 m below the ground, got z = {rcz:.4f} m")


def _validate_linkage(corner, side, where):
    hp = corner.hard_points
    sign = 1.0 if side == "right" else -1.0
    for name in HardPoints.POINTS:
        if not sign * getattr(hp, name)[0] > 0:
            raise VehicleError(f"{where}.hard_points.{name}: a {side} point must have "
                               f"{'y > 0' if sign > 0 else 'y < 0'}, got y = {getattr(hp, name)[0]}")
    if not abs(hp.wheel_centre[1] - corner.tire.radius) <= 1e-3:
        raise VehicleError(f"{where}.hard_points.wheel_centre: its height ({hp.wheel_centre[1]} m) "
                           f"must equal the tire radius ({corner.tire.radius} m) at design")
    for a, b, label in (("upper_ball_joint", "upper_arm_pivot", "upper arm"),
                        ("lower_ball_joint", "lower_arm_pivot", "lower arm"),
                        ("upper_ball_joint", "lower_ball_joint", "spindle")):
        if math.dist(getattr(hp, a), getattr(hp, b)) < 1e-3:
            raise VehicleError(f"{where}.hard_points.{a}: the {label} has no length "
                               f"({a} and {b} coincide)")
    try:
        geo = kinematics.side_geometry(hp, (0.0, 0.0), corner.tire.radius)
    except ValueError as exc:
        raise VehicleError(f"{where}.hard_points: {exc}") from None
    mount_y = hp.lower_arm_pivot[0] + hp.strut_lower_mount_ratio * (
        hp.lower_ball_joint[0] - hp.lower_arm_pivot[0])
    mount_z = hp.lower_arm_pivot[1] + hp.strut_lower_mount_ratio * (
        hp.lower_ball_joint[1] - hp.lower_arm_pivot[1])
    if math.dist((mount_y, mount_z), hp.strut_upper_mount) < 0.05:
        raise VehicleError(f"{where}.hard_points.strut_upper_mount: the strut is shorter than "
                           "50 mm at design")
    for travel in (-ASSEMBLY_CHECK_TRAVEL, ASSEMBLY_CHECK_TRAVEL):
        steps = 20
        for i in range(1, steps + 1):
            z_u = travel * i / steps
            if kinematics.spindle_pose(geo, 0.0, 0.0, z_u, True)[0] != kinematics.OK:
                raise VehicleError(
                    f"{where}.hard_points: the linkage cannot assemble at a wheel travel of "
                    f"{z_u * 1e3:+.1f} mm (it must move through +/-{ASSEMBLY_CHECK_TRAVEL * 1e3:.0f}"
                    " mm)")
