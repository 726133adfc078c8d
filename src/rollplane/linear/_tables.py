"""Names, units, numerical constants and the per-model tables of the linear analysis
(:mod:`rollplane.linear`)."""
from __future__ import annotations

from dataclasses import dataclass

from ..models import halfcar as model

# --- names and units ---------------------------------------------------------------------------

_UNITS = {name: unit for name, unit, _ in model.OUTPUT_COLUMNS}

COORDINATE_NAMES = ("z_s", "phi_s", "z_uL", "z_uR")      # q, MODEL.md 1
_Z_S, _PHI_S, _Z_UL, _Z_UR = (COORDINATE_NAMES.index(n) for n in ("z_s", "phi_s", "z_uL", "z_uR"))
STATE_NAMES = COORDINATE_NAMES + tuple(f"{name}_dot" for name in COORDINATE_NAMES)
STATE_UNITS = tuple(_UNITS[name] for name in STATE_NAMES)
INPUT_NAMES = ("z_0L", "z_0R", "z_0L_dot", "z_0R_dot", "a_y")
INPUT_UNITS = ("m", "m", "m/s", "m/s", "m/s^2")
ROAD_INPUTS = {"left": ("z_0L", "z_0L_dot"), "right": ("z_0R", "z_0R_dot")}

# outputs that cannot be linearized (time, on/off flags) are refused
_NOT_LINEARIZABLE = ("t", "contact_L", "contact_R")
OUTPUT_NAMES = tuple(name for name, _, _ in model.OUTPUT_COLUMNS if name not in _NOT_LINEARIZABLE)
SIGNED_NLT_DESCRIPTION = ("signed normalized load transfer (F_tR - F_tL) / (F_tR + F_tL), "
                          "positive toward the right wheel (its magnitude is the model's nlt)")
DEFAULT_OUTPUTS = ("z_s_ddot", "roll_deg", "camber_L_deg", "nlt")

# road excitations of a frequency response: (left, right) road amplitude per unit input [m/m].
# "antiphase" lifts the left road and lowers the right one: the body rolls right side down
# (positive roll) at low frequency.
EXCITATIONS = {"inphase": (1.0, 1.0), "antiphase": (1.0, -1.0), "left": (1.0, 0.0),
               "right": (0.0, 1.0)}
EXCITATION_NAMES = tuple(EXCITATIONS)

# --- finite-difference steps (central differences, Richardson over h and h/2) ------------------
# The truncation error of one central difference at 1e-4 m is ~1e-7 relative (the nonlinearity's
# length scale is the arm length, ~0.4 m); Richardson removes its h^2 term, and the round-off
# (~eps |force| / h, with the kinematics' Newton converged to ~1e-16 m) stays near 1e-10.
DISPLACEMENT_STEP = 1e-4    # [m] and [rad]
RATE_STEP = 1e-3            # [m/s] and [rad/s] (the model is linear in the rates but for h)
ROAD_STEP = 1e-4            # [m]
ROAD_RATE_STEP = 1e-3       # [m/s]
LATERAL_STEP = 1e-2         # [m/s^2]
STATE_STEPS = (DISPLACEMENT_STEP,) * 4 + (RATE_STEP,) * 4
INPUT_STEPS = (ROAD_STEP, ROAD_STEP, ROAD_RATE_STEP, ROAD_RATE_STEP, LATERAL_STEP)
# smallest tire deflection at an operating point, in multiples of the largest step (the tire
# force has a kink at lift-off, MODEL.md 5 / Appendix II)
LIFT_OFF_MARGIN = 20.0

# operating-point Newton iteration
NEWTON_TOLERANCE = 1e-12    # [m, rad]: largest coordinate update at convergence
NEWTON_MAX_ITERATIONS = 50
NEWTON_MAX_UPDATE = 0.02    # [m, rad]: largest coordinate change per iteration

# mode naming: a pair of wheel modes is "in/anti phase" when that pattern carries at least this
# share of the wheels' kinetic energy; below, each is named by its dominant wheel (hop_L, hop_R)
PHASE_PATTERN_SHARE = 0.9

# a frequency response below this fraction of the output's largest response is zero by symmetry
# (e.g. roll under in-phase excitation of a symmetric vehicle) and is written as exactly 0
ZERO_RESPONSE = 1e-9

# default forward speed of a full vehicle's frequency response [m/s]: the rear wheels meet the
# front wheels' road L / V later (FULLCAR.md 5); the CLI's ``frf --speed`` default
DEFAULT_SPEED = 20.0


# --- what differs between the models (keyed by the vehicle's ``model``) -----------------------

@dataclass(frozen=True)
class ModelTable:
    """The linear analysis' description of one vehicle model (see :data:`MODEL_TABLES`).

    Attributes
    ----------
    name : str
        The model's name (``"half"``, ``"full"``; :mod:`rollplane.models`).
    coordinates : tuple of str
        ``q`` (the model module's ``STATE_NAMES``).
    body : tuple of str
        The sprung mass' coordinates; the others are wheel-centre heaves ``z_u<corner>``.
    corners : tuple of str
        Corner suffixes, in the order of the wheel coordinates (``L, R``; ``FL, FR, RL, RR``).
    axles : dict
        Axle name -> its (left, right) corners.
    accelerations : tuple of str
        The acceleration inputs after the road inputs (``a_y``; ``a_y, a_x``).
    load_transfers : dict
        Signed load-transfer output -> (left, right) tire-force columns.
    excitations : dict
        Road excitation name -> ``(immediate, delayed)`` per-corner road amplitudes [m/m];
        ``delayed`` (or None) reaches its corners a wheelbase later, ``L / V``.
    default_outputs : tuple of str
    mirror : tuple of (int, float)
        Per coordinate: the coordinate of its mirror image (y -> -y) and the sign.
    wheel_words : dict
        Corner -> its name in messages.
    """

    name: str
    coordinates: tuple
    body: tuple
    corners: tuple
    axles: dict
    accelerations: tuple
    load_transfers: dict
    excitations: dict
    default_outputs: tuple
    mirror: tuple
    wheel_words: dict

    @property
    def wheels(self):
        """The wheel coordinates ``z_u<corner>``."""
        return tuple(f"z_u{c}" for c in self.corners)

    @property
    def input_names(self):
        """``[z_0<corner>..., z_0<corner>_dot..., accelerations...]``."""
        return (tuple(f"z_0{c}" for c in self.corners)
                + tuple(f"z_0{c}_dot" for c in self.corners) + self.accelerations)

    @property
    def input_units(self):
        n = len(self.corners)
        return ("m",) * n + ("m/s",) * n + ("m/s^2",) * len(self.accelerations)

    @property
    def input_steps(self):
        """Finite-difference step of each input."""
        n = len(self.corners)
        return (ROAD_STEP,) * n + (ROAD_RATE_STEP,) * n + (LATERAL_STEP,) * len(self.accelerations)


_FULL_CORNERS = ("FL", "FR", "RL", "RR")
MODEL_TABLES = {
    "half": ModelTable(
        name="half", coordinates=COORDINATE_NAMES, body=("z_s", "phi_s"), corners=("L", "R"),
        axles={"axle": ("L", "R")}, accelerations=("a_y",),
        load_transfers={"nlt": ("F_tL", "F_tR")},
        excitations={name: (pattern, None) for name, pattern in EXCITATIONS.items()},
        default_outputs=DEFAULT_OUTPUTS,
        mirror=((0, 1.0), (1, -1.0), (3, 1.0), (2, 1.0)),
        wheel_words={"L": "left", "R": "right"}),
    # FULLCAR.md 1, 5: a front wheel's road reaches the rear wheel of its track L / V later;
    # "front" and "rear" excite one axle only (no delay)
    "full": ModelTable(
        name="full", coordinates=("z_s", "theta_s", "phi_s") + tuple(f"z_u{c}" for c in
                                                                   _FULL_CORNERS),
        body=("z_s", "theta_s", "phi_s"), corners=_FULL_CORNERS,
        axles={"front": ("FL", "FR"), "rear": ("RL", "RR")}, accelerations=("a_y", "a_x"),
        load_transfers={"nlt_front": ("F_tFL", "F_tFR"), "nlt_rear": ("F_tRL", "F_tRR")},
        excitations={"inphase": ((1.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 1.0)),
                     "antiphase": ((1.0, -1.0, 0.0, 0.0), (0.0, 0.0, 1.0, -1.0)),
                     "left": ((1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0)),
                     "right": ((0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)),
                     "front": ((1.0, 1.0, 0.0, 0.0), None),
                     "rear": ((0.0, 0.0, 1.0, 1.0), None)},
        default_outputs=("z_s_ddot", "pitch_deg", "roll_deg", "camber_FL_deg", "nlt_front"),
        mirror=((0, 1.0), (1, 1.0), (2, -1.0), (4, 1.0), (3, 1.0), (6, 1.0), (5, 1.0)),
        wheel_words={"FL": "front-left", "FR": "front-right", "RL": "rear-left",
                     "RR": "rear-right"}),
}


def model_table(model_name):
    """The :class:`ModelTable` of a model name (``"half"``, ``"full"``)."""
    try:
        return MODEL_TABLES[model_name]
    except KeyError:
        raise ValueError(f"model must be one of {', '.join(MODEL_TABLES)}, "
                         f"got {model_name!r}") from None


def _model(model_name):
    """``(module, table)`` of a model, checked against each other."""
    from .. import models

    module = models.module(model_name)
    table = model_table(model_name)
    if tuple(module.STATE_NAMES) != table.coordinates:
        raise RuntimeError(f"linear.MODEL_TABLES[{model_name!r}] does not match "
                           f"{module.__name__}.STATE_NAMES")
    return module, table


def output_names(model_name="half"):
    """The outputs a linear model of ``model_name`` can have (every column but time and the
    contact flags; load transfers signed)."""
    module, table = _model(model_name)
    return tuple(name for name, _, _ in module.OUTPUT_COLUMNS
                 if name != "t" and not name.startswith("contact_"))


def _units(model_name):
    module, _ = _model(model_name)
    return {name: unit for name, unit, _ in module.OUTPUT_COLUMNS}



def _check_outputs(outputs, model_name="half"):
    names = tuple(outputs)
    allowed = OUTPUT_NAMES if model_name == "half" else output_names(model_name)
    if not names:
        raise ValueError("outputs: give at least one output name")
    unknown = [name for name in names if name not in allowed]
    if unknown:
        raise ValueError(f"outputs: unknown or non-linearizable output(s) {', '.join(unknown)} "
                         f"(choose from: {', '.join(allowed)})")
    if len(set(names)) != len(names):
        raise ValueError("outputs: each output may appear once")
    return names


def _index(names, name, kind):
    try:
        return names.index(name)
    except ValueError:
        raise KeyError(f"no {kind} {name!r}; {kind}s: {', '.join(names)}") from None



def coordinate_unit(name):
    """Unit of a coordinate (rad for the angles, m for the displacements)."""
    return (_UNITS.get(name) or {"v": "m/s", "r": "rad/s"}.get(name)
            or ("rad" if name in ("theta_s", "phi_s") else "m"))
