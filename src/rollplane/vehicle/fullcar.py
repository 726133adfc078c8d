"""Full-vehicle data (FULLCAR.md 1 and 4): one sprung mass on a front and a rear roll-plane axle.

Each axle is the roll-plane axle of MODEL.md (two double-wishbone corners, struts, dampers, an
anti-roll bar) at a longitudinal station ``x`` from the sprung-mass CG (forward positive:
``x_f = +a``, ``x_r = -b``). A full-vehicle file says ``model = "full"`` at its top level and has
``[sprung]`` (with ``pitch_inertia`` and the CG's station between the axles) and ``[axles.front]``,
``[axles.rear]`` tables holding the half-car's corner, anti-roll-bar and damper tables; an axle may
say ``same_as = "front"`` and override single keys (docs/vehicle_file.md, "Full vehicle").

The tables are read by the half-car's readers (:mod:`rollplane.vehicle.halfcar`) with the field
names prefixed ``axles.front.`` / ``axles.rear.``; the default full vehicle ships as
``data/default_full_vehicle.toml``, the only place its numbers are written down.
"""
from __future__ import annotations

import dataclasses
import functools
import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from types import MappingProxyType
from typing import ClassVar

from .handling import (Aero, Longitudinal, Steering, TireForces, read_aero, read_longitudinal,
                       read_steering, read_tire_forces, validate_handling)
from .halfcar import (AntiRollBar, Corner, Sprung, Vehicle, _RunningGear, _anti_roll_bar, _corners,
                      _dampers, _validate_cg, _validate_roll_centre, _validate_running_gear,
                      kinematic_roll_centre)
from .units import VehicleError, _keys, _point, _positive, _quantity

DEFAULT_FULL_VEHICLE_RESOURCE = "default_full_vehicle.toml"
AXLE_NAMES = ("front", "rear")
WHEELBASE_TOLERANCE = 1e-6   # a + b must equal a given wheelbase to this [m]

_TOP = ("model", "name", "gravity", "sprung", "axles")
_TOP_OPTIONAL = ("width", "steering", "longitudinal", "aero")   # handling data (HANDLING.md)
_SPRUNG = ("mass", "roll_inertia", "pitch_inertia", "cg")
_SPRUNG_OPTIONAL = ("yaw_inertia", "roll_yaw_product")
_STATIONS = ("x_to_front_axle", "x_to_rear_axle", "wheelbase")
# an axle table: the half-car's top-level keys without name/gravity/sprung, plus these
_AXLE = ("critical_damping", "damper", "anti_roll_bar", "corners", "dampers")
_AXLE_OPTIONAL = ("roll_centre", "same_as", "tire_forces")


@dataclass(frozen=True)
class FullSprung:
    """The sprung mass of a full vehicle (FULLCAR.md 1, 4).

    Attributes
    ----------
    mass : float            ``m_s`` [kg]
    roll_inertia : float    ``I_x`` about the CG [kg m^2]
    pitch_inertia : float   ``I_y`` about the CG [kg m^2]
    cg : tuple              ``G0 = (y, z)`` in the rear view [m] (z: CG height)
    a : float               CG to front axle [m] (> 0)
    b : float               CG to rear axle [m] (> 0)
    yaw_inertia : float or None     ``I_z`` about the CG [kg m^2] (handling data; None: not
                                    given, and the handling model refuses the vehicle)
    roll_yaw_product : float        ``I_xz`` about the CG [kg m^2] (default 0, HANDLING.md 1)
    """

    mass: float
    roll_inertia: float
    pitch_inertia: float
    cg: tuple
    a: float
    b: float
    yaw_inertia: float | None = None
    roll_yaw_product: float = 0.0

    @property
    def wheelbase(self):
        """``L = a + b`` [m]."""
        return self.a + self.b


@dataclass(frozen=True)
class Axle(_RunningGear):
    """One axle: the roll-plane axle of MODEL.md (two corners, anti-roll bar, dampers).

    Attributes
    ----------
    name : str                   ``"front"`` or ``"rear"``
    x : float                    station from the CG [m], forward positive (``+a``; ``-b`` rear)
    critical_damping : float     ``C_crit`` of this axle [N s/m]
    damper : str                 name in ``dampers`` used by both struts of this axle
    anti_roll_bar : AntiRollBar
    left, right : Corner
    dampers : mapping of str to :class:`rollplane.damper.Damper` (built with this axle's C_crit)
    roll_centre_override : tuple or None   ``(y, z)`` [m]; None: the kinematic roll centre
    tire_forces : TireForces or None       the tires' slip forces (HANDLING.md 2); None: the
                                           file has no ``tire_forces`` table (ride data only)

    ``half_track``, ``corner(side)``, ``corner_damper(side)`` and ``with_damper(damper)`` are the
    half-car :class:`~rollplane.vehicle.Vehicle`'s, with the same meaning.
    """

    name: str
    x: float
    critical_damping: float
    damper: str
    anti_roll_bar: AntiRollBar
    left: Corner
    right: Corner
    dampers: MappingProxyType = field(hash=False)
    roll_centre_override: tuple | None = None
    tire_forces: TireForces | None = None

    @property
    def _field_prefix(self):
        return f"axles.{self.name}."

    @functools.cached_property
    def roll_centre(self):
        """Roll centre ``Rc_a0`` of this axle at design [m]: the override, or the kinematic one."""
        if self.roll_centre_override is not None:
            return self.roll_centre_override
        return kinematic_roll_centre(self)


@dataclass(frozen=True)
class FullVehicle:
    """A full vehicle: sprung mass in heave, pitch and roll on two axles (FULLCAR.md).

    Attributes
    ----------
    name : str
    gravity : float        ``g`` [m/s^2]
    sprung : FullSprung
    front, rear : Axle     stations ``x = +a`` and ``x = -b``
    source : str           where the data came from (file path or "default"); not compared
    width : float or None                overall width [m] (the ISO 3888-2 course); None: not
                                         given
    steering : Steering or None          ``[steering]`` (HANDLING.md 3); None: not given
    longitudinal : Longitudinal or None  ``[longitudinal]`` (brake balance, driven axle)
    aero : Aero or None                  ``[aero]``; None: no aerodynamic force (the default)
    model : str            class constant ``"full"``

    The handling data (``steering``, ``longitudinal``, ``aero``, the axles' ``tire_forces``,
    ``sprung.yaw_inertia``, ``sprung.roll_yaw_product``) is not read by the ride model;
    :func:`rollplane.vehicle.require_handling_data` names what a steering input lacks.
    """

    model: ClassVar[str] = "full"
    name: str
    gravity: float
    sprung: FullSprung
    front: Axle
    rear: Axle
    source: str = field(default="default", compare=False)
    steering: Steering | None = None
    width: float | None = None
    longitudinal: Longitudinal | None = None
    aero: Aero | None = None

    @property
    def axles(self):
        """``(front, rear)``."""
        return (self.front, self.rear)

    def axle(self, name):
        """The ``"front"`` or ``"rear"`` :class:`Axle`."""
        if name not in AXLE_NAMES:
            raise ValueError(f"axle must be 'front' or 'rear', got {name!r}")
        return self.front if name == "front" else self.rear

    @property
    def wheelbase(self):
        """``L = a + b`` [m]."""
        return self.sprung.wheelbase

    @property
    def total_mass(self):
        """Sprung plus the four unsprung masses [kg]."""
        return self.sprung.mass + sum(axle.left.unsprung_mass + axle.right.unsprung_mass
                                      for axle in self.axles)

    def with_damper(self, damper, axle=None):
        """A copy whose struts use ``damper`` (a name in the axle's ``dampers`` or a Damper):
        those of both axles, or of ``axle`` (``"front"`` or ``"rear"``) only."""
        names = AXLE_NAMES if axle is None else (self.axle(axle).name,)
        return dataclasses.replace(self, **{name: self.axle(name).with_damper(damper)
                                            for name in names})

    def replace(self, **changes):
        """A validated copy with top-level fields replaced (``dataclasses.replace`` + checks);
        a linear tire's static load and ``K_tl`` follow a changed mass, station or corner."""
        vehicle = _with_tire_loads(dataclasses.replace(self, **changes))
        validate_full(vehicle)
        return vehicle


# --- reading -------------------------------------------------------------------------------

def default_full_vehicle_text():
    """The packaged default full vehicle file, as text (the template of ``rollplane init
    --model full``)."""
    return resources.files("rollplane.data").joinpath(DEFAULT_FULL_VEHICLE_RESOURCE).read_text(
        "utf-8")


@functools.lru_cache(maxsize=1)
def _default_full_vehicle():
    """The built-in full vehicle, parsed and validated once (vehicles are immutable)."""
    return full_vehicle_from_dict(tomllib.loads(default_full_vehicle_text()), "default")


def full_vehicle_from_dict(data, source="dict", base_dir=None):
    """Build and validate a :class:`FullVehicle` from the parsed TOML structure (FULLCAR.md 4,
    with the handling data of HANDLING.md 2-3 where the file has it).

    ``base_dir`` is the folder against which a relative tire ``file`` is resolved (the vehicle
    file's; None: the working folder).

    Raises
    ------
    VehicleError
        For every invalid field, naming it (e.g. ``axles.rear.corners.right.spring_rate``).
    """
    _keys(data, _TOP, _TOP_OPTIONAL, "top level")
    if data["model"] != "full":
        raise VehicleError(f"model: expected \"full\" for a full vehicle, got {data['model']!r}")
    if not isinstance(data["name"], str):
        raise VehicleError("name: expected a string")
    gravity = _positive(data["gravity"], "acceleration", "gravity")
    sprung_t = data["sprung"]
    _keys(sprung_t, _SPRUNG, _STATIONS + _SPRUNG_OPTIONAL, "sprung")
    a, b = _stations(sprung_t)
    sprung = FullSprung(
        mass=_positive(sprung_t["mass"], "mass", "sprung.mass"),
        roll_inertia=_positive(sprung_t["roll_inertia"], "inertia", "sprung.roll_inertia"),
        pitch_inertia=_positive(sprung_t["pitch_inertia"], "inertia", "sprung.pitch_inertia"),
        cg=_point(sprung_t["cg"], "sprung.cg"), a=a, b=b,
        yaw_inertia=(_positive(sprung_t["yaw_inertia"], "inertia", "sprung.yaw_inertia")
                     if "yaw_inertia" in sprung_t else None),
        roll_yaw_product=(_quantity(sprung_t["roll_yaw_product"], "inertia",
                                    "sprung.roll_yaw_product")
                          if "roll_yaw_product" in sprung_t else 0.0))
    tables = _axle_tables(data["axles"])
    axles = {}
    for name, x in (("front", a), ("rear", -b)):
        axle = _axle(name, tables[name], x)
        if "tire_forces" in tables[name]:
            axle = dataclasses.replace(axle, tire_forces=read_tire_forces(
                tables[name]["tire_forces"], f"axles.{name}.tire_forces",
                static_load=_static_tire_load(axle, sprung, gravity),
                lateral_stiffness=axle.right.tire.lateral_stiffness, base_dir=base_dir))
        axles[name] = axle
    vehicle = FullVehicle(
        name=data["name"], gravity=gravity, sprung=sprung, front=axles["front"],
        rear=axles["rear"], source=source,
        steering=read_steering(data["steering"]) if "steering" in data else None,
        longitudinal=(read_longitudinal(data["longitudinal"]) if "longitudinal" in data
                      else None),
        aero=read_aero(data["aero"]) if "aero" in data else None,
        width=_positive(data["width"], "length", "width") if "width" in data else None)
    validate_full(vehicle)
    return vehicle


def _with_tire_loads(vehicle):
    """``vehicle`` with each axle's tire data at its current static load per tire and ``K_tl``
    (the derived ``fz_nominal`` and ``lateral_stiffness`` of :class:`TireForces`)."""
    changes = {}
    for axle in vehicle.axles:
        data = axle.tire_forces
        if data is None:
            continue
        load = _static_tire_load(axle, vehicle.sprung, vehicle.gravity) \
            if data.model == "linear" else None
        stiffness = axle.right.tire.lateral_stiffness
        if (data.fz_nominal, data.lateral_stiffness) != (load, stiffness):
            changes[axle.name] = dataclasses.replace(axle, tire_forces=dataclasses.replace(
                data, fz_nominal=load, lateral_stiffness=stiffness))
    return dataclasses.replace(vehicle, **changes) if changes else vehicle


def _static_tire_load(axle, sprung, gravity):
    """The axle's static load per tire [N]: its lever-rule share of the sprung weight
    (FULLCAR.md 3: ``b/L`` front, ``a/L`` rear) shared by its two tires, plus the mean unsprung
    weight (the mean of the static equilibrium's left and right tire loads)."""
    share = (sprung.b if axle.x > 0 else sprung.a) / sprung.wheelbase
    unsprung = 0.5 * (axle.left.unsprung_mass + axle.right.unsprung_mass)
    return (0.5 * share * sprung.mass + unsprung) * gravity


def _stations(table):
    """``(a, b)`` [m] from ``x_to_front_axle``/``x_to_rear_axle`` or ``wheelbase`` and one of them;
    the CG must lie between the axles (the error names the key that puts it outside)."""
    given = {key: _quantity(table[key], "length", f"sprung.{key}") for key in _STATIONS
             if key in table}
    front, rear = given.get("x_to_front_axle"), given.get("x_to_rear_axle")
    if "wheelbase" in given:
        wheelbase = given["wheelbase"]
        if not wheelbase > 0:
            raise VehicleError(f"sprung.wheelbase: must be > 0, got {table['wheelbase']!r}")
        if front is not None and rear is not None:
            if abs(front + rear - wheelbase) > WHEELBASE_TOLERANCE:
                raise VehicleError(
                    f"sprung.wheelbase: {wheelbase} m differs from x_to_front_axle + "
                    f"x_to_rear_axle = {front + rear} m (give two of the three)")
        elif front is None and rear is None:
            raise VehicleError("sprung: with wheelbase give x_to_front_axle or x_to_rear_axle")
        derived = "sprung.wheelbase"
    elif front is None or rear is None:
        missing = "x_to_front_axle" if front is None else "x_to_rear_axle"
        raise VehicleError(f"sprung: missing key {missing} (give x_to_front_axle and "
                           "x_to_rear_axle, or wheelbase and one of them)")
    else:
        wheelbase, derived = front + rear, None
    for key, value in (("x_to_front_axle", front), ("x_to_rear_axle", rear)):
        if value is not None and not value > 0:
            raise VehicleError(f"sprung.{key}: must be > 0 (the CG must lie between the axles), "
                               f"got {table[key]!r}")
    if front is None:
        front = wheelbase - rear
    if rear is None:
        rear = wheelbase - front
    if not (front > 0 and rear > 0):
        raise VehicleError(f"{derived}: the CG must lie between the axles (0 < x_to_front_axle < "
                           f"wheelbase), got a = {front:g} m, b = {rear:g} m")
    return front, rear


def _axle_tables(axles):
    """The two axle tables with every ``same_as`` resolved (a deep merge of the named axle's
    table with this axle's keys: tables merge recursively, other values replace)."""
    if not isinstance(axles, dict):
        raise VehicleError(f"axles: expected a table with [axles.front] and [axles.rear], "
                           f"got {axles!r}")
    _keys(axles, (), AXLE_NAMES, "axles")
    for name in AXLE_NAMES:
        if name not in axles:
            raise VehicleError(f"axles.{name}: missing (a full vehicle needs [axles.front] and "
                               "[axles.rear])")
        if not isinstance(axles[name], dict):
            raise VehicleError(f"axles.{name}: expected a table, got {axles[name]!r}")
    resolved = {}

    def resolve(name, chain):
        if name not in resolved:
            table = axles[name]
            if "same_as" not in table:
                resolved[name] = table
            else:
                base = table["same_as"]
                where = f"axles.{name}.same_as"
                others = [other for other in AXLE_NAMES if other != name]
                if not isinstance(base, str) or base not in others:
                    raise VehicleError(f"{where}: {base!r} names no other axle "
                                       f"(one of: {', '.join(others)})")
                if base in chain:
                    cycle = " -> ".join(chain + (name, base))
                    raise VehicleError(f"{where}: circular same_as ({cycle})")
                overrides = {key: value for key, value in table.items() if key != "same_as"}
                base_table = resolve(base, chain + (name,))
                tire = overrides.get("tire_forces")
                if isinstance(tire, dict) and isinstance(base_table.get("tire_forces"), dict) \
                        and tire.get("model", base_table["tire_forces"].get("model")) != \
                        base_table["tire_forces"].get("model"):
                    # another tire model: its table replaces the base's (no linear keys on a
                    # Magic Formula tire)
                    base_table = {key: value for key, value in base_table.items()
                                  if key != "tire_forces"}
                resolved[name] = _deep_merge(base_table, overrides)
        return resolved[name]

    return {name: resolve(name, ()) for name in AXLE_NAMES}


def _deep_merge(base, overrides):
    """A copy of ``base`` with ``overrides`` merged in (tables recursively, values replaced)."""
    merged = dict(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = _deep_merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def _axle(name, table, x):
    """An :class:`Axle` from its (``same_as``-resolved) table, read by the half-car's readers."""
    prefix = f"axles.{name}."
    _keys(table, _AXLE, _AXLE_OPTIONAL, f"axles.{name}")
    arb = _anti_roll_bar(table["anti_roll_bar"], f"{prefix}anti_roll_bar")
    left, right = _corners(table["corners"], f"{prefix}corners")
    critical, dampers = _dampers(table["dampers"], table["critical_damping"],
                                 f"{prefix}critical_damping", f"{prefix}dampers")
    if not isinstance(table["damper"], str):
        raise VehicleError(f"{prefix}damper: expected a damper name, got {table['damper']!r}")
    return Axle(name=name, x=x, critical_damping=critical, damper=table["damper"],
                anti_roll_bar=arb, left=left, right=right, dampers=dampers,
                roll_centre_override=(_point(table["roll_centre"], f"{prefix}roll_centre")
                                      if "roll_centre" in table else None))


# --- checks and construction ---------------------------------------------------------------

def validate_full(vehicle):
    """Check a full vehicle for physical sense; raise :class:`VehicleError` naming the field.

    The half-car's checks per axle (damper names, linkages through their travel, the CG between
    the wheels, the roll centre below the CG), field names prefixed ``axles.front.`` /
    ``axles.rear.``; and the CG between the axles, positive masses, inertias and gravity, and the
    axles at their stations ``+a``, ``-b``.
    """
    sprung = vehicle.sprung
    for where, value in (("gravity", vehicle.gravity), ("sprung.mass", sprung.mass),
                         ("sprung.roll_inertia", sprung.roll_inertia),
                         ("sprung.pitch_inertia", sprung.pitch_inertia)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise VehicleError(f"{where}: must be > 0, got {value!r}")
    for where, value in (("sprung.x_to_front_axle", sprung.a), ("sprung.x_to_rear_axle", sprung.b)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise VehicleError(f"{where}: must be > 0 (the CG must lie between the axles), "
                               f"got {value!r}")
    for axle, name, station in ((vehicle.front, "front", sprung.a),
                                (vehicle.rear, "rear", -sprung.b)):
        prefix = f"axles.{name}."
        if axle.name != name:
            raise VehicleError(f"{prefix}name: the {name} axle is named {axle.name!r}")
        if not abs(axle.x - station) <= 1e-12 * max(1.0, abs(station)):
            raise VehicleError(f"{prefix}x: the {name} axle must be at x = {station:g} m "
                               f"({'+a' if name == 'front' else '-b'}), got {axle.x!r}")
        if not (math.isfinite(axle.critical_damping) and axle.critical_damping > 0):
            raise VehicleError(f"{prefix}critical_damping: must be > 0, got "
                               f"{axle.critical_damping!r}")
        _validate_running_gear(axle, prefix)
        gz = _validate_cg(sprung.cg, axle.half_track, "sprung.cg",
                          between=f"the wheels of the {name} axle")
        where = f"{prefix}roll_centre" if axle.roll_centre_override is not None else \
            f"{prefix}roll_centre (kinematic, from the hard points)"
        _validate_roll_centre(axle, gz, where)
    validate_handling(vehicle)


def axle_half_car(vehicle, name):
    """The half-car of one axle with its static share of the sprung mass (FULLCAR.md 3).

    The sprung weight splits by the lever rule, ``b/L`` of it on the front axle and ``a/L`` on the
    rear, so the axle's static equilibrium (spring preloads, tire loads) is that of a roll-plane
    half-car with this axle's corners, bar, dampers and roll centre carrying that share at the
    CG's ``(y, z)``. The roll inertia is shared in the same ratio; the result is a vehicle for
    per-axle statics and derived data, not a dynamic model of the axle.

    Parameters
    ----------
    vehicle : FullVehicle
    name : {"front", "rear"}

    Returns
    -------
    Vehicle
    """
    axle = vehicle.axle(name)
    sprung = vehicle.sprung
    share = (sprung.b if name == "front" else sprung.a) / sprung.wheelbase
    return Vehicle(
        name=f"{vehicle.name}: {name} axle", gravity=vehicle.gravity,
        critical_damping=axle.critical_damping, damper=axle.damper,
        sprung=Sprung(mass=share * sprung.mass, roll_inertia=share * sprung.roll_inertia,
                      cg=sprung.cg, roll_centre=axle.roll_centre),
        anti_roll_bar=axle.anti_roll_bar, left=axle.left, right=axle.right, dampers=axle.dampers,
        source=f"{vehicle.source} ({name} axle)")


HANDLING_TEMPLATE = "default"   # full_from_half's handling data: the default full vehicle's


def full_from_half(half, *, wheelbase, a, pitch_inertia, name=None, yaw_inertia=None,
                   handling=None):
    """A full vehicle from two copies of a half-car's axle (FULLCAR.md 7.1).

    Both axles get the half-car's corners, anti-roll bar, dampers, critical damping, damper choice
    and roll-centre override; the sprung mass and roll inertia are doubled, the CG is the
    half-car's (``(y, z)``), at ``a`` behind the front axle.

    A half-car has no handling data (HANDLING.md 2-3): by default the full vehicle has none either
    (a ride-only full vehicle). ``handling="default"`` takes the default full vehicle's tables
    (FULLCAR.md 4: the tire forces of both axles, ``[steering]``, ``[longitudinal]``; no
    ``[aero]``) as a template to replace with the car's own, so that it runs the steering inputs,
    and then needs ``yaw_inertia``; ``rollplane init --model full --from-half`` does that and
    writes the tables into the file with their comments. The ride model does not read them.

    Parameters
    ----------
    half : Vehicle
        The half-car.
    wheelbase : float
        ``L`` [m], > 0.
    a : float
        CG to front axle [m], ``0 < a < wheelbase`` (``b = wheelbase - a``).
    pitch_inertia : float
        ``I_y`` about the CG [kg m^2], > 0.
    name : str, optional
        Default: the half-car's name with "(full vehicle: two copies of its axle)".
    yaw_inertia : float, optional
        ``I_z`` about the CG [kg m^2], > 0: required with handling data (no silent default; the
        CLI's ``--from-half`` states the one it takes), optional without.
    handling : "default", FullVehicle or None
        Where the handling tables come from: ``"default"`` the default full vehicle, a
        :class:`FullVehicle` its own (tire forces, steering, longitudinal, aero), None (the
        default) none: a ride-only full vehicle.

    Returns
    -------
    FullVehicle
    """
    if not isinstance(half, Vehicle):
        raise TypeError(f"half must be a half-car Vehicle, got {type(half).__name__}")
    for label, value in (("wheelbase", wheelbase), ("a", a), ("pitch_inertia", pitch_inertia)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or \
                not math.isfinite(value) or not value > 0:
            raise VehicleError(f"{label}: must be a finite number > 0, got {value!r}")
    if not a < wheelbase:
        raise VehicleError(f"a: the CG must lie between the axles (0 < a < wheelbase = "
                           f"{wheelbase} m), got {a}")
    wheelbase, a, pitch_inertia = float(wheelbase), float(a), float(pitch_inertia)
    b = wheelbase - a
    front = Axle(name="front", x=a, critical_damping=half.critical_damping, damper=half.damper,
                 anti_roll_bar=half.anti_roll_bar, left=half.left, right=half.right,
                 dampers=half.dampers, roll_centre_override=half.sprung.roll_centre)
    sprung = FullSprung(mass=2.0 * half.sprung.mass, roll_inertia=2.0 * half.sprung.roll_inertia,
                        pitch_inertia=pitch_inertia, cg=half.sprung.cg, a=a, b=b)
    rear = dataclasses.replace(front, name="rear", x=-b)
    tables = {}
    if isinstance(handling, str) and handling == HANDLING_TEMPLATE:
        handling = _default_full_vehicle()
    if handling is not None:
        if not isinstance(handling, FullVehicle):
            raise VehicleError(f"handling: expected {HANDLING_TEMPLATE!r}, a FullVehicle or None, "
                               f"got {handling!r}")
        front = dataclasses.replace(front, tire_forces=handling.front.tire_forces)
        rear = dataclasses.replace(rear, tire_forces=handling.rear.tire_forces)
        tables = dict(steering=handling.steering, longitudinal=handling.longitudinal,
                      aero=handling.aero)
        if yaw_inertia is None:
            raise VehicleError("yaw_inertia: required with handling data (the sprung mass's yaw "
                               "inertia about its CG, kg m^2)")
    if yaw_inertia is not None:
        if isinstance(yaw_inertia, bool) or not isinstance(yaw_inertia, (int, float)) or \
                not math.isfinite(yaw_inertia) or not yaw_inertia > 0:
            raise VehicleError(f"yaw_inertia: must be a finite number > 0, got {yaw_inertia!r}")
        sprung = dataclasses.replace(sprung, yaw_inertia=float(yaw_inertia))
    vehicle = _with_tire_loads(FullVehicle(
        name=name or f"{half.name} (full vehicle: two copies of its axle)",
        gravity=half.gravity, sprung=sprung, front=front, rear=rear,
        source=f"full_from_half({half.source})", **tables))
    validate_full(vehicle)
    return vehicle
