"""Handling data of a full vehicle (HANDLING.md 1-3): tire forces, steering, longitudinal, aero.

These tables are data the ride model of FULLCAR.md does not read; the handling model
(:mod:`rollplane.models.handling`) needs them, and a steering input on a vehicle without them is
refused by :func:`require_handling_data` naming the missing table.

File layout (docs/vehicle_file.md, "Handling data"):

- ``[axles.front.tire_forces]`` (rear likewise; ``same_as`` merges it as any axle table):
  ``model = "linear"`` with ``C_alpha`` [N/rad] per tire at its static load, ``C_gamma`` [N/rad],
  ``mu`` [-], ``sigma_y`` [m] or ``"C_alpha/K_tl"``, ``load_sensitive`` [bool]; or
  ``model = "magic-formula"`` with ``file`` (a .tir file relative to the vehicle file, or the name
  of a tire shipped in the package) and ``sigma_y``; an optional
  ``[axles.front.tire_forces.scaling]`` sets scaling factors of the .tir file (``LMUY = 0.9``,
  any of its ``L*`` keys), replacing the file's values.
- ``[steering]``: ``ratio`` [-], ``ackermann`` [-], optional ``bump_steer_front``,
  ``bump_steer_rear`` [rad/m; "deg/m" accepted], ``roll_steer_front``, ``roll_steer_rear``
  [rad/rad = deg/deg].
- ``[sprung]`` gains ``yaw_inertia`` [kg m^2] and optional ``roll_yaw_product`` (``I_xz``, 0).
- ``[longitudinal]``: ``brake_balance_front`` [-], ``driven_axle`` ("front" | "rear").
- ``[aero]`` (optional; none: no aerodynamic force): ``drag_area`` (``C_d A``) [m^2],
  ``lift_area_front``, ``lift_area_rear`` (``C_l A`` per axle, positive up) [m^2],
  ``air_density`` [kg/m^3], optional ``drag_height`` [m] (where the drag acts, above the ground;
  default: the sprung mass's CG height).
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from pathlib import Path

from .units import VehicleError, _keys, _quantity

TIRE_MODELS = ("linear", "magic-formula")
SIGMA_Y_RULE = "C_alpha/K_tl"   # the file's spelling of HANDLING.md 2's sigma_y = C_alpha / K_tl
DRIVEN_AXLES = ("front", "rear")

_LINEAR = ("model", "C_alpha", "C_gamma", "mu", "sigma_y", "load_sensitive")
_MAGIC_FORMULA = ("model", "file", "sigma_y")
_MAGIC_FORMULA_OPTIONAL = ("scaling",)   # [..tire_forces.scaling]: L* keys over the .tir's
_STEERING = ("ratio", "ackermann")
_STEERING_OPTIONAL = ("bump_steer_front", "bump_steer_rear", "roll_steer_front",
                      "roll_steer_rear")
_LONGITUDINAL = ("brake_balance_front", "driven_axle")
_AERO = ("drag_area", "lift_area_front", "lift_area_rear", "air_density")
_AERO_OPTIONAL = ("drag_height",)


@dataclass(frozen=True, eq=False)
class TireForces:
    """The tire-force data of one axle (HANDLING.md 2), both tires alike.

    Attributes
    ----------
    model : str
        ``"linear"`` or ``"magic-formula"``.
    sigma_y : float or None
        Lateral relaxation length [m]; None: ``sigma_y = C_alpha(F_z) / K_tl`` per tire (the
        spec's rule, with the cornering stiffness at the tire's current load and the corner's
        lateral stiffness ``K_tl``: the paper's lateral spring at standstill), written in the file
        as ``sigma_y = "C_alpha/K_tl"``.
    C_alpha : float or None
        Linear: cornering stiffness per tire [N/rad] at ``fz_nominal`` (> 0).
    C_gamma : float or None
        Linear: camber stiffness per tire [N/rad] (>= 0), ISO sign (force toward the side the
        wheel top leans to).
    mu : float or None
        Linear: friction coefficient [-] of the friction circle ``mu F_z`` (> 0).
    load_sensitive : bool or None
        Linear: stiffnesses proportional to ``F_z / fz_nominal``.
    fz_nominal : float or None
        Linear: the static load per tire of this axle [N] (lever rule, FULLCAR.md 3:
        ``(m_s g b/L) / 2 + m_u g`` at the front), at which ``C_alpha`` is given.
    lateral_stiffness : float or None
        The axle's tire lateral stiffness ``K_tl`` [N/m] (its right corner's tire table), for the
        nominal relaxation length of the rule ``C_alpha / K_tl`` (the model uses each corner's).

    Equality compares the file's data (model, sigma_y, the linear parameters, the file), not the
    derived ``fz_nominal`` and ``lateral_stiffness``.
    file : Path or None
        Magic Formula: the .tir file (resolved, absolute).
    packaged : str or None
        Magic Formula: the name of the packaged tire file, when chosen by name.
    scaling : tuple
        Magic Formula: ``((key, value), ...)`` of the vehicle file's scaling factors that
        replace the .tir file's (``LMUY`` ...), applied to :attr:`tire`.
    tire : LinearTire or MagicFormulaTire
        The :mod:`rollplane.tires` object (``tire.parameter_block(side)`` for the compiled
        model); a linear tire is built from the fields above on first use.
    """

    model: str
    sigma_y: float | None
    C_alpha: float | None = None
    C_gamma: float | None = None
    mu: float | None = None
    load_sensitive: bool | None = None
    fz_nominal: float | None = None
    lateral_stiffness: float | None = None
    file: Path | None = None
    packaged: str | None = None
    magic_formula_tire: object = field(default=None, repr=False)
    scaling: tuple = ()

    def _key(self):
        return (self.model, self.sigma_y, self.C_alpha, self.C_gamma, self.mu,
                self.load_sensitive, self.file, self.packaged, self.scaling)

    def __eq__(self, other):
        # the file's data: a Magic Formula tire is the file it was read from; fz_nominal and
        # lateral_stiffness are derived from the vehicle (two axles with the same table compare
        # equal, as a same_as axle does)
        if not isinstance(other, TireForces):
            return NotImplemented
        return self._key() == other._key()

    def __hash__(self):
        return hash(self._key())

    @functools.cached_property
    def tire(self):
        """The tire object of :mod:`rollplane.tires` (built once)."""
        if self.model == "magic-formula":
            return self.magic_formula_tire
        from rollplane.tires import LinearTire

        # LinearTire needs a relaxation length: with the rule, the rule's value at the static
        # load (the model applies the rule per corner at the current load)
        return LinearTire(C_alpha=self.C_alpha, C_gamma=self.C_gamma, mu=self.mu,
                          sigma_y=self.relaxation_length(self.C_alpha, self.lateral_stiffness),
                          load_sensitive=self.load_sensitive, fz_nominal=self.fz_nominal)

    def relaxation_length(self, cornering_stiffness, lateral_stiffness):
        """``sigma_y`` [m]: the given one, or ``C_alpha / K_tl`` (HANDLING.md 2).

        Parameters
        ----------
        cornering_stiffness : float
            The tire's ``C_alpha`` at its load [N/rad].
        lateral_stiffness : float
            The corner's ``K_tl`` [N/m].
        """
        if self.sigma_y is not None:
            return self.sigma_y
        return cornering_stiffness / lateral_stiffness


@dataclass(frozen=True)
class Steering:
    """Steering of a full vehicle (HANDLING.md 3).

    Road-wheel angles of the front wheels (positive steering to the RIGHT, SAE):
    ``delta = delta_sw / ratio`` for both wheels with ``ackermann = 0`` (parallel steer); with
    ``ackermann = A`` each wheel's angle moves the fraction ``A`` of the way from ``delta`` to
    the full-Ackermann angle of a turn centre at ``R = L / tan(delta)`` from the rear-axle centre:
    ``delta_inner = atan(L / (R - t/2))``, ``delta_outer = atan(L / (R + t/2))`` (track ``t``).
    Bump steer adds ``bump_steer * s`` per wheel (``s`` the wheel's travel in bump, compression
    positive; positive ``bump_steer`` toes the wheel IN as it rises: ``-`` on the right wheel's
    SAE angle, ``+`` on the left's); roll steer adds ``roll_steer * phi_s`` to both wheels of the
    axle (``phi_s`` positive right side down: positive ``roll_steer`` steers toward the side that
    goes down, i.e. out of the turn: roll understeer at the front, roll oversteer at the rear).

    Attributes
    ----------
    ratio : float              steering ratio ``i_s`` [-] (> 0)
    ackermann : float          Ackermann fraction [-] (0 parallel, 1 full Ackermann)
    bump_steer_front, bump_steer_rear : float   [rad/m]
    roll_steer_front, roll_steer_rear : float   [rad/rad]
    """

    ratio: float
    ackermann: float
    bump_steer_front: float = 0.0
    bump_steer_rear: float = 0.0
    roll_steer_front: float = 0.0
    roll_steer_rear: float = 0.0

    def bump_steer(self, axle):
        """``bump_steer_front`` or ``_rear`` [rad/m]."""
        return self.bump_steer_front if _axle_name(axle) == "front" else self.bump_steer_rear

    def roll_steer(self, axle):
        """``roll_steer_front`` or ``_rear`` [rad/rad]."""
        return self.roll_steer_front if _axle_name(axle) == "front" else self.roll_steer_rear


@dataclass(frozen=True)
class Longitudinal:
    """Longitudinal force distribution (HANDLING.md 2, "Longitudinal").

    Attributes
    ----------
    brake_balance_front : float   share of the braking force on the front axle [-], 0..1
    driven_axle : str             ``"front"`` or ``"rear"``: the axle that carries a driving force
    """

    brake_balance_front: float
    driven_axle: str


@dataclass(frozen=True)
class Aero:
    """Aerodynamic drag and lift (optional; HANDLING.md 1): ``F = 1/2 rho V^2 (C A)``, ``V`` the
    speed of the car through still air (docs/handling.md, "Aerodynamics").

    Attributes
    ----------
    drag_area : float            ``C_d A`` [m^2] (>= 0), drag against the car's velocity
    lift_area_front : float      ``C_l A`` on the front axle [m^2], positive up (a lift; negative:
                                 downforce)
    lift_area_rear : float       the same on the rear axle [m^2]
    air_density : float          ``rho`` [kg/m^3] (> 0)
    drag_height : float or None  height above the ground at which the drag acts [m] (> 0), a
                                 point of the body at the CG station; None: the sprung mass's CG
                                 (``sprung.cg`` z)
    """

    drag_area: float
    lift_area_front: float
    lift_area_rear: float
    air_density: float
    drag_height: float | None = None


def _axle_name(axle):
    if axle not in DRIVEN_AXLES:
        raise ValueError(f"axle must be 'front' or 'rear', got {axle!r}")
    return axle


# --- reading -------------------------------------------------------------------------------

def _number(value, where, low=None, high=None, low_open=False):
    number = _quantity(value, "dimensionless", where)
    if low is not None and (number <= low if low_open else number < low):
        raise VehicleError(f"{where}: must be {'>' if low_open else '>='} {low:g}, got {value!r}")
    if high is not None and number > high:
        raise VehicleError(f"{where}: must be <= {high:g}, got {value!r}")
    return number


def read_tire_forces(table, where, *, static_load, lateral_stiffness, base_dir=None):
    """A :class:`TireForces` from an axle's ``tire_forces`` table.

    Parameters
    ----------
    table : dict
        The (``same_as``-resolved) table.
    where : str
        Its dotted name, e.g. ``axles.front.tire_forces`` (named in every error).
    static_load : float
        The axle's static load per tire [N] (``fz_nominal`` of a linear tire).
    lateral_stiffness : float
        The axle's ``K_tl`` [N/m] (the right corner's), for the linear tire's nominal
        ``sigma_y = C_alpha / K_tl``.
    base_dir : Path or None
        The vehicle file's folder, against which a relative ``file`` is resolved (None: the
        working folder).

    Raises
    ------
    VehicleError
        Naming the field: unknown or missing keys, ``C_alpha <= 0``, ``mu <= 0``, a .tir path
        that does not exist, a tire file the tire module refuses.
    """
    if not isinstance(table, dict):
        raise VehicleError(f"{where}: expected a table, got {table!r}")
    model = table.get("model")
    if model not in TIRE_MODELS:
        raise VehicleError(f"{where}.model: expected one of {', '.join(map(repr, TIRE_MODELS))}, "
                           f"got {model!r}")
    sigma_y = _sigma_y(table.get("sigma_y"), f"{where}.sigma_y")
    if model == "linear":
        _keys(table, _LINEAR, (), where)
        load_sensitive = table["load_sensitive"]
        if not isinstance(load_sensitive, bool):
            raise VehicleError(f"{where}.load_sensitive: expected true or false, "
                               f"got {load_sensitive!r}")
        c_alpha = _quantity(table["C_alpha"], "cornering_stiffness", f"{where}.C_alpha")
        if not c_alpha > 0:
            raise VehicleError(f"{where}.C_alpha: must be > 0, got {table['C_alpha']!r}")
        c_gamma = _quantity(table["C_gamma"], "cornering_stiffness", f"{where}.C_gamma")
        if c_gamma < 0:
            raise VehicleError(f"{where}.C_gamma: must be >= 0, got {table['C_gamma']!r}")
        mu = _number(table["mu"], f"{where}.mu", low=0.0, low_open=True)
        return TireForces(model=model, sigma_y=sigma_y, C_alpha=c_alpha, C_gamma=c_gamma, mu=mu,
                          load_sensitive=load_sensitive, fz_nominal=float(static_load),
                          lateral_stiffness=float(lateral_stiffness))
    _keys(table, _MAGIC_FORMULA, _MAGIC_FORMULA_OPTIONAL, where)
    tire, path, packaged = _magic_formula_tire(table["file"], f"{where}.file", base_dir)
    scaling = table.get("scaling", {})
    if not isinstance(scaling, dict):
        raise VehicleError(f"{where}.scaling: expected a table of .tir scaling factors "
                           f"(LMUY = 0.9), got {scaling!r}")
    try:
        # the file's tire object as it is without overrides (a packaged tire is shared)
        tire = tire.with_scaling(scaling) if scaling else tire
    except ValueError as exc:
        raise VehicleError(f"{where}.scaling: {exc}") from None
    return TireForces(model=model, sigma_y=sigma_y, file=path, packaged=packaged,
                      lateral_stiffness=float(lateral_stiffness), magic_formula_tire=tire,
                      scaling=tuple(sorted((k, float(v)) for k, v in scaling.items())))


def _sigma_y(value, where):
    if isinstance(value, str) and value.replace(" ", "") == SIGMA_Y_RULE:
        return None
    if value is None:
        raise VehicleError(f"{where}: missing (a length, or \"{SIGMA_Y_RULE}\")")
    sigma = _quantity(value, "length", where)
    if not sigma > 0:
        raise VehicleError(f"{where}: must be > 0 (or \"{SIGMA_Y_RULE}\"), got {value!r}")
    return sigma


def _magic_formula_tire(value, where, base_dir):
    """``(tire, path, packaged name)`` of a ``file`` value: a .tir path relative to ``base_dir``
    or, when no such file exists and the value is a bare name, a packaged tire."""
    if not isinstance(value, str) or not value.strip():
        raise VehicleError(f"{where}: expected a .tir file name, got {value!r}")
    from rollplane import tires

    path = Path(value).expanduser()
    if not path.is_absolute():
        path = (Path(base_dir) if base_dir is not None else Path.cwd()) / path
    is_bare_name = Path(value).name == value and not value.lower().endswith(".tir")
    try:
        if path.is_file():
            tire = tires.read_tir(path.resolve())
            return tire, path.resolve(), None
        if is_bare_name:
            packaged = tires.packaged_tires()
            if value in packaged:
                tire = tires.tire_by_name(value)
                return tire, None, value
            raise VehicleError(f"{where}: no file {str(path)!r} and no packaged tire named "
                               f"{value!r} (packaged: {', '.join(packaged)})")
    except tires.TireFileError as exc:
        raise VehicleError(f"{where}: {exc}") from None
    raise VehicleError(f"{where}: no such file {str(path)!r}")


def read_steering(table, where="steering"):
    """A :class:`Steering` from the ``[steering]`` table (``ratio > 0``)."""
    _keys(table, _STEERING, _STEERING_OPTIONAL, where)
    ratio = _number(table["ratio"], f"{where}.ratio", low=0.0, low_open=True)
    ackermann = _number(table["ackermann"], f"{where}.ackermann", low=0.0, high=1.0)
    values = {}
    for key in _STEERING_OPTIONAL:
        dimension = "steer_per_length" if key.startswith("bump") else "angle_ratio"
        values[key] = _quantity(table[key], dimension, f"{where}.{key}") if key in table else 0.0
    return Steering(ratio=ratio, ackermann=ackermann, **values)


def read_longitudinal(table, where="longitudinal"):
    """A :class:`Longitudinal` from the ``[longitudinal]`` table."""
    _keys(table, _LONGITUDINAL, (), where)
    balance = _number(table["brake_balance_front"], f"{where}.brake_balance_front", low=0.0,
                      high=1.0)
    driven = table["driven_axle"]
    if driven not in DRIVEN_AXLES:
        raise VehicleError(f"{where}.driven_axle: expected \"front\" or \"rear\", got {driven!r}")
    return Longitudinal(brake_balance_front=balance, driven_axle=driven)


def read_aero(table, where="aero"):
    """An :class:`Aero` from the optional ``[aero]`` table."""
    _keys(table, _AERO, _AERO_OPTIONAL, where)
    drag = _quantity(table["drag_area"], "area", f"{where}.drag_area")
    if drag < 0:
        raise VehicleError(f"{where}.drag_area: must be >= 0, got {table['drag_area']!r}")
    density = _quantity(table["air_density"], "density", f"{where}.air_density")
    if not density > 0:
        raise VehicleError(f"{where}.air_density: must be > 0, got {table['air_density']!r}")
    return Aero(drag_area=drag,
                lift_area_front=_quantity(table["lift_area_front"], "area",
                                          f"{where}.lift_area_front"),
                lift_area_rear=_quantity(table["lift_area_rear"], "area",
                                         f"{where}.lift_area_rear"),
                air_density=density,
                drag_height=(_aero_drag_height(table["drag_height"], where)
                             if "drag_height" in table else None))


def _aero_drag_height(value, where):
    height = _quantity(value, "length", f"{where}.drag_height")
    if not height > 0:
        raise VehicleError(f"{where}.drag_height: must be > 0 (above the ground), got {value!r}")
    return height


# --- checks --------------------------------------------------------------------------------

def validate_handling(vehicle):
    """Check the handling data a :class:`FullVehicle` carries (built in Python, not read from a
    file); raise :class:`VehicleError` naming the field."""
    for axle in vehicle.axles:
        data = axle.tire_forces
        where = f"axles.{axle.name}.tire_forces"
        if data is None:
            continue
        if not isinstance(data, TireForces):
            raise VehicleError(f"{where}: expected a TireForces, got {type(data).__name__}")
        if data.model not in TIRE_MODELS:
            raise VehicleError(f"{where}.model: expected one of "
                               f"{', '.join(map(repr, TIRE_MODELS))}, got {data.model!r}")
        if data.sigma_y is not None and not (math.isfinite(data.sigma_y) and data.sigma_y > 0):
            raise VehicleError(f"{where}.sigma_y: must be > 0, got {data.sigma_y!r}")
        if data.model == "linear":
            for name, value, strict in (("C_alpha", data.C_alpha, True),
                                        ("C_gamma", data.C_gamma, False), ("mu", data.mu, True),
                                        ("fz_nominal", data.fz_nominal, True),
                                        ("lateral_stiffness", data.lateral_stiffness, True)):
                if not (isinstance(value, (int, float)) and math.isfinite(value)
                        and (value > 0 if strict else value >= 0)):
                    raise VehicleError(f"{where}.{name}: must be {'>' if strict else '>='} 0, "
                                       f"got {value!r}")
        elif data.magic_formula_tire is None:
            raise VehicleError(f"{where}.file: no tire read")
    tables = [axle.tire_forces is None for axle in vehicle.axles]
    if tables[0] != tables[1]:
        missing = vehicle.axles[tables.index(True)].name
        raise VehicleError(f"axles.{missing}.tire_forces: missing (the other axle has one: give "
                           "both axles tire forces, or neither)")
    steering = vehicle.steering
    if steering is not None:
        if not (math.isfinite(steering.ratio) and steering.ratio > 0):
            raise VehicleError(f"steering.ratio: must be > 0, got {steering.ratio!r}")
        if not 0.0 <= steering.ackermann <= 1.0:
            raise VehicleError(f"steering.ackermann: must be in [0, 1], got {steering.ackermann!r}")
        for name in ("bump_steer_front", "bump_steer_rear", "roll_steer_front", "roll_steer_rear"):
            if not math.isfinite(getattr(steering, name)):
                raise VehicleError(f"steering.{name}: must be finite, got "
                                   f"{getattr(steering, name)!r}")
    longitudinal = vehicle.longitudinal
    if longitudinal is not None:
        if not 0.0 <= longitudinal.brake_balance_front <= 1.0:
            raise VehicleError("longitudinal.brake_balance_front: must be in [0, 1], got "
                               f"{longitudinal.brake_balance_front!r}")
        if longitudinal.driven_axle not in DRIVEN_AXLES:
            raise VehicleError("longitudinal.driven_axle: expected \"front\" or \"rear\", got "
                               f"{longitudinal.driven_axle!r}")
    aero = vehicle.aero
    if aero is not None:
        if not isinstance(aero, Aero):
            raise VehicleError(f"aero: expected an Aero, got {type(aero).__name__}")
        for name, low in (("drag_area", 0.0), ("lift_area_front", None), ("lift_area_rear", None),
                          ("air_density", 0.0), ("drag_height", 0.0)):
            value = getattr(aero, name)
            if name == "drag_height" and value is None:
                continue
            strict = name != "drag_area"
            if not (isinstance(value, (int, float)) and not isinstance(value, bool)
                    and math.isfinite(value)
                    and (low is None or (value > low if strict else value >= low))):
                bound = "finite" if low is None else f"{'>' if strict else '>='} 0"
                raise VehicleError(f"aero.{name}: must be {bound}, got {value!r}")
    if vehicle.width is not None:
        track = max(2.0 * axle.half_track for axle in vehicle.axles)
        if not (math.isfinite(vehicle.width) and vehicle.width > track):
            raise VehicleError(f"width: the overall width must exceed the track "
                               f"({track:g} m), got {vehicle.width!r}")
    sprung = vehicle.sprung
    if sprung.yaw_inertia is not None and not (math.isfinite(sprung.yaw_inertia)
                                               and sprung.yaw_inertia > 0):
        raise VehicleError(f"sprung.yaw_inertia: must be > 0, got {sprung.yaw_inertia!r}")
    if not math.isfinite(sprung.roll_yaw_product):
        raise VehicleError(f"sprung.roll_yaw_product: must be finite, got "
                           f"{sprung.roll_yaw_product!r}")
    if sprung.yaw_inertia is not None and \
            not sprung.roll_yaw_product ** 2 < sprung.roll_inertia * sprung.yaw_inertia:
        # the roll/yaw block of the inertia tensor must be positive definite
        raise VehicleError(f"sprung.roll_yaw_product: |I_xz| must be below sqrt(I_x I_z) = "
                           f"{math.sqrt(sprung.roll_inertia * sprung.yaw_inertia):.6g} kg m^2, "
                           f"got {sprung.roll_yaw_product!r}")


def require_handling_data(vehicle, what="a steering input"):
    """Raise a one-line :class:`VehicleError` naming the first table or key the handling model
    needs and ``vehicle`` lacks (tire forces of both axles, ``[steering]``,
    ``sprung.yaw_inertia``, ``[longitudinal]``); a half-car is refused likewise.

    Parameters
    ----------
    vehicle : FullVehicle
    what : str
        What needs the data, for the message (e.g. ``"--input step-steer"``).
    """
    if getattr(vehicle, "model", None) != "full":
        raise VehicleError(f"{what} needs a full vehicle (model = \"full\"; the half-car has no "
                           "yaw or steering)")
    hint = "(see docs/vehicle_file.md; `rollplane init --model full` writes it)"
    for axle in vehicle.axles:
        if axle.tire_forces is None:
            raise VehicleError(f"axles.{axle.name}.tire_forces: missing: {what} needs the "
                               f"tire-force tables {hint}")
    if vehicle.steering is None:
        raise VehicleError(f"steering: missing: {what} needs the [steering] table {hint}")
    if vehicle.sprung.yaw_inertia is None:
        raise VehicleError(f"sprung.yaw_inertia: missing: {what} needs the sprung mass's yaw "
                           f"inertia {hint}")
    if vehicle.longitudinal is None:
        raise VehicleError(f"longitudinal: missing: {what} needs the [longitudinal] table "
                           f"{hint}")
