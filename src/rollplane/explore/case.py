"""The explorer's case: fields with units and bounds, validation, dampers, runs and sweeps.

Pure functions over the public API (:func:`rollplane.simulate`, :func:`rollplane.simulate_many`,
:mod:`rollplane.damper`, :func:`rollplane.ride.simulate_ride`); the web page (:mod:`.app`) only
collects values and shows what these return. Every number a page sends goes through
:func:`parse_field` first: a value outside its field's bounds is refused with a one-line message
and never reaches the model.

Values are SI inside (m, m/s, N s/m); a field may be shown in another unit (``mm`` for the pulse
amplitude), converted at the edge by its ``scale``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from .. import damper as damper_mod
from .. import models, ride
from ..models.handling import STOP_MESSAGES
from ..results import signed_peak
from ..solve import simulate, simulate_many
from ..studies import handling as handling_study


class FieldError(ValueError):
    """A value typed on the page is refused (the message names the field and its bounds)."""


@dataclass(frozen=True)
class Field:
    """One numeric input of the page.

    Attributes
    ----------
    name : str
        Key in the case or damper dictionary.
    label : str
        What the page calls it.
    unit : str
        Display unit (``-`` for none).
    low, high : float
        Accepted range in display units (inclusive).
    step : float
        Slider step in display units.
    scale : float
        SI value of one display unit (``1e-3`` for mm) [SI / display unit].
    integer : bool
        Only whole numbers are accepted.
    """

    name: str
    label: str
    unit: str
    low: float
    high: float
    step: float
    scale: float = 1.0
    integer: bool = False

    @property
    def title(self):
        """Label with unit, e.g. ``speed [m/s]``."""
        return self.label if self.unit == "-" else f"{self.label} [{self.unit}]"

    def to_display(self, value):
        """SI value -> display units, rounded to the slider step's decimals."""
        return round(value / self.scale, _decimals(self.step) + 3)

    def from_display(self, value):
        """A slider's display value -> SI, rounded to the step's decimals (the slider's
        floating-point steps, e.g. 0.30000000000000004, become the value the page shows)."""
        return round(float(value), _decimals(self.step) + 3) * self.scale

    def format(self, value):
        """SI value as the page shows it (``%g`` of the display value)."""
        return f"{self.to_display(value):g}"


def _decimals(step):
    text = f"{step:g}"
    return len(text.split(".")[1]) if "." in text else 0


def _fields(*items):
    return {item.name: item for item in items}


# the case (input and run); bounds: what a bump/pothole/lateral study of a car needs, and within
# what the model handles (the linkage fails to assemble beyond some bump heights: a run message)
CASE_FIELDS = _fields(
    Field("speed", "speed", "m/s", 0.5, 40.0, 0.5),
    Field("amplitude", "pulse height/depth", "mm", 1.0, 500.0, 1.0, scale=1e-3),
    Field("x_d", "pulse length", "m", 0.1, 5.0, 0.05),
    Field("a_max", "lateral acceleration A_max", "m/s^2", 0.5, 12.0, 0.25),
    Field("sigma", "rise rate sigma (lateral, braking)", "1/s", 1.0, 50.0, 0.5),
    # full vehicle (FULLCAR.md 5): braking negative, traction positive; beyond about 1 g the
    # tires could not transmit it
    Field("a_x", "longitudinal acceleration A_x", "m/s^2", -12.0, 6.0, 0.25),
    Field("duration", "duration", "s", 0.5, 10.0, 0.5),
    Field("road_length", "road length", "m", 20.0, 500.0, 10.0),
    Field("road_seed", "road seed", "-", 0.0, 10_000.0, 1.0, integer=True),
    # the steering tests of the full vehicle (HANDLING.md 3): the standards give the speed in
    # km/h (80 km/h, ISO 7401 and FMVSS 126) and the steering-wheel angle in degrees, positive
    # to the right; beyond one turn each way no test steers, beyond 2000 deg/s no robot does
    Field("steer", "steering-wheel angle (step) / amplitude (sine with dwell), + right", "deg",
          -360.0, 360.0, 1.0),
    Field("steer_rate", "steering-wheel rate (step)", "deg/s", 10.0, 2000.0, 10.0),
    Field("test_speed", "test speed (steering tests)", "km/h", 10.0, 160.0, 1.0,
          scale=1.0 / 3.6),
)
# the steering inputs of the page (HANDLING.md 3) and the options each takes
STEERING_INPUTS = ("step-steer", "sine-dwell")
# a run of the handling model that ends on purpose (a spin-out, a rollover) is a result to show,
# with its samples up to that time, not a failed run
ENDED_STATUSES = tuple(STOP_MESSAGES.values())

DAMPER_FIELDS = {
    "linear": _fields(Field("coefficient", "C_s", "N s/m", 100.0, 20_000.0, 50.0)),
    "bilinear": _fields(Field("zeta_c", "zeta_c (compression C_c/C_crit)", "-", 0.01, 1.5, 0.005),
                        Field("rho", "rho (rebound/compression)", "-", 0.1, 10.0, 0.05)),
    "multistage": _fields(
        Field("compression_low", "compression, low speed", "N s/m", 100.0, 20_000.0, 50.0),
        Field("compression_knee", "compression knee", "m/s", 0.01, 2.0, 0.01),
        Field("compression_high", "compression, high speed", "N s/m", 0.0, 20_000.0, 50.0),
        Field("rebound_low", "rebound, low speed", "N s/m", 100.0, 40_000.0, 50.0),
        Field("rebound_knee", "rebound knee", "m/s", 0.01, 2.0, 0.01),
        Field("rebound_high", "rebound, high speed", "N s/m", 0.0, 40_000.0, 50.0)),
}
DAMPER_KINDS = tuple(DAMPER_FIELDS)
PRESETS = ("exact", "paper")
ROAD_CLASSES = ("A", "B", "C", "D", "E", "F", "G", "H")

# the paper's measures (MODEL.md 8), as the page shows them: column -> (label, unit, scale
# [SI per display unit], from static). "From static" measures are the change from the first
# sample, the static equilibrium (MODEL.md 6): the strut deflection column counts from the
# spring's free length, the travel an engineer reads counts from ride height.
MEASURES = {
    "z_s_ddot": ("sprung-mass vertical acceleration", "m/s^2", 1.0, False),
    "z_G_ddot": ("CG vertical acceleration", "m/s^2", 1.0, False),
    "y_G_ddot": ("CG lateral acceleration", "m/s^2", 1.0, False),
    "roll_deg": ("roll angle", "deg", 1.0, False),
    "roll_rate_deg_s": ("roll rate", "deg/s", 1.0, False),
    "camber_L_deg": ("camber left", "deg", 1.0, False),
    "camber_R_deg": ("camber right", "deg", 1.0, False),
    "y_uL": ("wheel lateral displacement left", "mm", 1e-3, False),
    "y_uR": ("wheel lateral displacement right", "mm", 1e-3, False),
    "s_L": ("contact-patch lateral displacement left", "mm", 1e-3, False),
    "s_R": ("contact-patch lateral displacement right", "mm", 1e-3, False),
    "dl_L": ("strut travel from static left (compression +)", "mm", 1e-3, True),
    "dl_R": ("strut travel from static right (compression +)", "mm", 1e-3, True),
    "dl_dot_R": ("strut rate right", "m/s", 1.0, False),
    "f_damper_R": ("damper force right", "N", 1.0, False),
    "F_tL": ("tire load left", "N", 1.0, False),
    "F_tR": ("tire load right", "N", 1.0, False),
    "nlt": ("normalized load transfer NLT", "-", 1.0, False),
}
DEFAULT_MEASURES = ("z_s_ddot", "roll_deg", "camber_R_deg", "nlt")

CORNER_NAMES = {"FL": "front left", "FR": "front right", "RL": "rear left", "RR": "rear right"}
# the full vehicle's measures (FULLCAR.md 6), same layout as MEASURES
FULL_MEASURES = {
    "z_s_ddot": MEASURES["z_s_ddot"],
    "pitch_deg": ("pitch angle (nose down +)", "deg", 1.0, False),
    "pitch_rate_deg_s": ("pitch rate", "deg/s", 1.0, False),
    "roll_deg": MEASURES["roll_deg"],
    "roll_rate_deg_s": MEASURES["roll_rate_deg_s"],
    "z_front": ("front roll-centre heave (dive = -)", "mm", 1e-3, False),
    "z_rear": ("rear roll-centre heave", "mm", 1e-3, False),
    **{f"camber_{c}_deg": (f"camber {w}", "deg", 1.0, False) for c, w in CORNER_NAMES.items()},
    **{f"dl_{c}": (f"strut travel from static {w} (compression +)", "mm", 1e-3, True)
       for c, w in CORNER_NAMES.items()},
    **{f"F_t{c}": (f"tire load {w}", "N", 1.0, False) for c, w in CORNER_NAMES.items()},
    "nlt_front": ("normalized load transfer NLT front", "-", 1.0, False),
    "nlt_rear": ("normalized load transfer NLT rear", "-", 1.0, False),
    "llt": ("longitudinal load transfer (from static)", "-", 1.0, False),
    "z_G_ddot": MEASURES["z_G_ddot"],
    "y_G_ddot": MEASURES["y_G_ddot"],
}
# the handling model's (HANDLING.md 4): the full vehicle's and the steering test's own
HANDLING_MEASURES = {
    "r_deg_s": ("yaw rate (+ turning right)", "deg/s", 1.0, False),
    "a_y": ("lateral acceleration a_y (+ right)", "m/s^2", 1.0, False),
    "beta_deg": ("sideslip angle beta", "deg", 1.0, False),
    "psi_deg": ("yaw angle psi", "deg", 1.0, False),
    "delta_sw_deg": ("steering-wheel angle (+ right)", "deg", 1.0, False),
    "Y": ("lateral position Y (+ right)", "m", 1.0, False),
    "u": ("forward speed u", "m/s", 1.0, False),
    **FULL_MEASURES,
    **{f"F_z{c}": (f"tire vertical force {w}", "N", 1.0, False) for c, w in CORNER_NAMES.items()},
    **{f"lift_{c}_m": (f"wheel lift {w}", "mm", 1e-3, False) for c, w in CORNER_NAMES.items()},
    **{f"alpha_{c}_deg": (f"slip angle {w}", "deg", 1.0, False) for c, w in CORNER_NAMES.items()},
    **{f"F_y{c}": (f"tire lateral force {w}", "N", 1.0, False) for c, w in CORNER_NAMES.items()},
}
_ALL_MEASURES = {**MEASURES, **FULL_MEASURES, **HANDLING_MEASURES}
# the peak curve uses the peaks of simulate_many, which has no series to subtract the static
# value from
SWEEP_MEASURES = tuple(name for name, item in MEASURES.items() if not item[3])


def measures_of(vehicle, case=None):
    """The measures the page shows for ``vehicle`` (its model's columns) and ``case`` (a
    steering input runs the handling model, whose columns are more): name -> (label, unit,
    scale, from static)."""
    if vehicle.model != "full":
        return MEASURES
    return HANDLING_MEASURES if case is not None and is_steering(case) else FULL_MEASURES


def is_steering(case):
    """Whether a case is a steering test (run by the handling model, HANDLING.md)."""
    return case.input in STEERING_INPUTS


def sweep_measures_of(vehicle, case=None):
    """The measures the peak curve offers for ``vehicle`` and ``case`` (those not counted from
    static)."""
    return tuple(name for name, item in measures_of(vehicle, case).items() if not item[3])


def excited_corner(case):
    """The corner of a full vehicle whose response the page shows first for a case: the first
    wheel the pulse meets (``FR`` for inputs that meet no one wheel)."""
    if case.input not in ("bump", "pothole"):
        return "FR"
    return {"left": "FL", "rear": "RR"}.get(case.wheel, case.wheel if case.wheel in
                                            CORNER_NAMES else "FR")


def default_measures(vehicle, case):
    """The time histories the page opens with for ``vehicle`` and ``case``.

    Half-car: :data:`DEFAULT_MEASURES`. Full vehicle: heave acceleration, pitch, roll, camber and
    tire load of the excited corner and the tire load of the other corner of its track (the rear
    wheel meets a front wheel's pulse ``L/V`` later, FULLCAR.md 5); for braking, the dive and
    lift of the axles and the load transfer instead of the camber.
    """
    if vehicle.model != "full":
        return DEFAULT_MEASURES
    if is_steering(case):
        # a right steer loads the left wheels: the inner front wheel is the one that lifts
        inner = "FR" if case.steer > 0 else "FL"
        return ("r_deg_s", "a_y", "roll_deg", "beta_deg", "delta_sw_deg", f"F_z{inner}")
    corner = excited_corner(case)
    other = ("R" if corner[0] == "F" else "F") + corner[1]
    if case.input == "braking":
        return ("z_s_ddot", "pitch_deg", "z_front", "z_rear", "F_tFR", "F_tRR")
    return ("z_s_ddot", "pitch_deg", "roll_deg", f"camber_{corner}_deg", f"F_t{corner}",
            f"F_t{other}")


def measure_title(name):
    """``label [unit]`` of a measure."""
    label, unit = _ALL_MEASURES[name][:2]
    return label if unit == "-" else f"{label} [{unit}]"


def measure_values(result, name):
    """A measure's samples of a result in display units (``MEASURES``, ``FULL_MEASURES``)."""
    _, _, scale, from_static = _ALL_MEASURES[name]
    values = result[name]
    if from_static and len(values):
        values = values - values[0]
    return values / scale


def _result_measures(result):
    return {"full": FULL_MEASURES, "handling": HANDLING_MEASURES}.get(
        result.metadata.get("model"), MEASURES)


def result_measures(result):
    """The measures of a result's model (``MEASURES``, ``FULL_MEASURES`` or
    ``HANDLING_MEASURES``): name -> (label, unit, scale, from static)."""
    return _result_measures(result)


def measure_peaks(result):
    """Signed peak of every measure of a result (those of its model), display units (MODEL.md 8,
    FULLCAR.md 6)."""
    return {name: signed_peak(measure_values(result, name)) for name in _result_measures(result)}


def input_choices(vehicle):
    """The inputs the page offers for ``vehicle``: key -> label.

    A function of the vehicle: a full vehicle (FULLCAR.md 5) adds the braking step, and with
    its handling data (HANDLING.md) the step steer and the sine with dwell.
    """
    choices = {"bump": "bump (Eq. 19)", "pothole": "pothole (Eq. 19)",
               "lateral": "lateral step (Eq. 20)"}
    if vehicle.model == "full":
        choices["braking"] = "braking / acceleration step (A_x)"
    choices["road"] = "random road (ISO 8608)"
    if can_steer(vehicle):
        choices["step-steer"] = "step steer (ISO 7401)"
        choices["sine-dwell"] = "sine with dwell (FMVSS 126)"
    return choices


def can_steer(vehicle):
    """Whether ``vehicle`` runs the steering tests: a full vehicle with its handling data (tire
    forces, steering; :func:`rollplane.models.model_for`). A full-vehicle file without them
    opens the page without the steering tests."""
    try:
        models.model_for(vehicle, STEERING_INPUTS[0])
    except ValueError:
        return False
    return True


_WHEEL_LABELS = {"right": "right wheel", "left": "left wheel", "both": "both wheels",
                 **{c: f"{w} wheel" for c, w in CORNER_NAMES.items()},
                 "front": "both front wheels", "rear": "both rear wheels", "all": "all four wheels"}


def wheel_choices(vehicle):
    """The wheels a pulse can meet on ``vehicle``: key -> label (the model's ``WHEELS``; on a
    full vehicle the rear wheel of a track meets a front wheel's pulse ``L/V`` later)."""
    return {wheel: _WHEEL_LABELS[wheel] for wheel in models.model_of(vehicle).WHEELS}


@dataclass(frozen=True)
class Case:
    """One run of the explorer, without its damper (SI units)."""

    preset: str = "exact"
    input: str = "bump"
    wheel: str = "right"
    speed: float = 3.0            # [m/s]
    amplitude: float = 0.05       # [m]
    x_d: float = 0.4              # [m]
    a_max: float = 6.0            # [m/s^2]
    sigma: float = 10.0           # [1/s]
    a_x: float = -6.0             # [m/s^2] (full vehicle, braking: FULLCAR.md 5)
    duration: float = 3.0         # [s] (bump, pothole, lateral; a road run lasts length/speed)
    road_class: str = "C"
    road_length: float = 100.0    # [m]
    road_seed: int = 1
    steer: float = 40.0           # [deg] steering wheel, + right (step-steer, sine-dwell)
    steer_rate: float = 400.0     # [deg/s] (step-steer; ISO 7401's "as fast as possible")
    test_speed: float = 80.0 / 3.6   # [m/s] (step-steer, sine-dwell: 80 km/h)

    def with_(self, **changes):
        """A copy with fields replaced (each checked like a typed value)."""
        return check_case(replace(self, **changes))


def default_case(vehicle):
    """The case the page opens with (the paper's 50-mm bump at 3 m/s, right wheel; on a full
    vehicle the front right wheel)."""
    return Case(wheel="FR") if vehicle.model == "full" else Case()


def critical_damping(vehicle):
    """``C_crit`` [N s/m] the page's dampers are drawn and started with: the half-car's, or the
    full vehicle's front axle's (each axle's own builds its bilinear damper in a run)."""
    return vehicle.front.critical_damping if vehicle.model == "full" else \
        vehicle.critical_damping


def default_dampers(vehicle):
    """Dampers A and B the page opens with: the paper's asymmetric damper (a) and its
    energy-equivalent linear damper."""
    critical = critical_damping(vehicle)
    coefficient = damper_mod.equivalent_linear_coefficient(0.1, 5.0, critical)
    return ({"kind": "bilinear", "zeta_c": 0.1, "rho": 5.0},
            {"kind": "linear", "coefficient": round(coefficient, 1)})


def default_damper_values(kind, vehicle):
    """Start values of a damper kind when the user switches to it (SI)."""
    critical = critical_damping(vehicle)
    if kind == "linear":
        return {"kind": "linear", "coefficient": round(0.3 * critical, -1)}
    if kind == "bilinear":
        return {"kind": "bilinear", "zeta_c": 0.2, "rho": 2.0}
    if kind == "multistage":
        return {"kind": "multistage", "compression_low": round(0.3 * critical, -1),
                "compression_knee": 0.1, "compression_high": round(0.1 * critical, -1),
                "rebound_low": round(0.9 * critical, -1), "rebound_knee": 0.1,
                "rebound_high": round(0.3 * critical, -1)}
    raise FieldError(f"damper type must be one of {', '.join(DAMPER_KINDS)}, got {kind!r}")


# --- validation ----------------------------------------------------------------------------------

def parse_field(spec, text):
    """Parse a value typed on the page (display units) into SI, or refuse it.

    Parameters
    ----------
    spec : Field
    text : str or float
        What the page sent.

    Returns
    -------
    float
        The SI value.

    Raises
    ------
    FieldError
        Not a number, not finite, not whole where it must be, or outside ``[low, high]``; the
        message names the field, its unit and its range.
    """
    where = f"{spec.title}"
    try:
        value = float(str(text).strip().replace(",", "."))
    except ValueError:
        raise FieldError(f"{where}: {str(text)!r} is not a number") from None
    if not math.isfinite(value):
        raise FieldError(f"{where}: must be a finite number, got {text!r}")
    if spec.integer and value != int(value):
        raise FieldError(f"{where}: must be a whole number, got {text!r}")
    if not spec.low <= value <= spec.high:
        raise FieldError(f"{where}: must be between {spec.low:g} and {spec.high:g}, got "
                         f"{value:g}")
    return float(int(value)) * spec.scale if spec.integer else value * spec.scale


def check_value(spec, value):
    """Check an SI value against a field's bounds (raises :class:`FieldError`)."""
    parse_field(spec, repr(value / spec.scale))
    return value


def check_case(case, vehicle=None):
    """Return ``case`` if every field is within its bounds (and its input and wheel are ones of
    ``vehicle``, default: a half-car), else raise :class:`FieldError`."""
    inputs = ("bump", "pothole", "lateral", "road", "braking", *STEERING_INPUTS)
    wheels = tuple(_WHEEL_LABELS)
    if vehicle is not None:
        inputs, wheels = tuple(input_choices(vehicle)), tuple(wheel_choices(vehicle))
    if case.preset not in PRESETS:
        raise FieldError(f"preset must be one of {', '.join(PRESETS)}, got {case.preset!r}")
    if case.input not in inputs:
        raise FieldError(f"input must be one of {', '.join(inputs)}, got {case.input!r}")
    if case.wheel not in wheels:
        raise FieldError(f"wheel must be one of {', '.join(wheels)}, got {case.wheel!r}")
    if case.road_class not in ROAD_CLASSES:
        raise FieldError(f"road class must be one of A..H, got {case.road_class!r}")
    for name, spec in CASE_FIELDS.items():
        check_value(spec, getattr(case, name))
    if is_steering(case) and case.steer == 0.0:
        raise FieldError(f"{CASE_FIELDS['steer'].title}: must not be 0 for a steering test")
    return case


def check_damper(values):
    """Return a damper dictionary if its kind and values are valid, else raise
    :class:`FieldError`."""
    kind = values.get("kind")
    if kind not in DAMPER_FIELDS:
        raise FieldError(f"damper type must be one of {', '.join(DAMPER_KINDS)}, got {kind!r}")
    for name, spec in DAMPER_FIELDS[kind].items():
        if name not in values:
            raise FieldError(f"{spec.title}: missing")
        check_value(spec, values[name])
    return values


# --- dampers, runs, sweeps ---------------------------------------------------------------------

def build_damper(values, vehicle, label, critical=None):
    """The :class:`~rollplane.damper.Damper` of a damper dictionary (SI values).

    ``bilinear`` takes its compression coefficient from ``zeta_c`` and the critical damping
    ``critical`` [N s/m] (default :func:`critical_damping` of the vehicle; Eq. 18, MODEL.md 3.3),
    as ``rollplane simulate --damper bilinear`` does.
    """
    check_damper(values)
    kind = values["kind"]
    if kind == "linear":
        return damper_mod.linear(values["coefficient"], label=label)
    if kind == "bilinear":
        critical = critical_damping(vehicle) if critical is None else critical
        return damper_mod.bilinear(values["zeta_c"], values["rho"], critical, label=label)
    keys = DAMPER_FIELDS["multistage"]
    return damper_mod.multistage(**{key: values[key] for key in keys}, label=label)


def damped_vehicle(values, vehicle, label):
    """``vehicle`` with the damper of a dictionary on every strut: on a full vehicle both axles,
    a bilinear damper built on each axle's own ``C_crit`` (``apply_damper`` of the model, as
    ``rollplane.simulate(damper="bilinear", ...)`` does)."""
    check_damper(values)
    return models.model_of(vehicle).apply_damper(
        vehicle, lambda critical: build_damper(values, vehicle, label, critical))


def describe_damper(values):
    """A short text of a damper dictionary, e.g. ``bilinear zeta_c 0.1, rho 5``."""
    kind = values["kind"]
    parts = [f"{name} {values[name]:g}" for name in DAMPER_FIELDS[kind]]
    return f"{kind} " + ", ".join(parts)


_ROAD_CACHE = {}


def road_input(case, vehicle):
    """The random road of a case (:func:`rollplane.ride.random_road_input`; cached per
    class, length, seed and vehicle track)."""
    key = (case.road_class, case.road_length, int(case.road_seed), ride.track_width(vehicle))
    if key not in _ROAD_CACHE:
        if len(_ROAD_CACHE) > 16:
            _ROAD_CACHE.clear()
        spec = ride.road_spec(case.road_class, vehicle=vehicle, length_m=case.road_length,
                              seed=int(case.road_seed))
        _ROAD_CACHE[key] = ride.random_road_input(spec)
    return _ROAD_CACHE[key]


def simulate_kwargs(case, speed=None, a_max=None, a_x=None):
    """Keyword arguments of :func:`rollplane.simulate` for a bump, pothole, lateral, braking or
    steering case (``speed`` [m/s] replaces the case's; a steering case's is ``test_speed``)."""
    if is_steering(case):
        steer = dict(steer=case.steer, steer_rate=case.steer_rate) \
            if case.input == "step-steer" else dict(steer=case.steer)
        return dict(preset=case.preset, input=case.input, **steer,
                    speed=case.test_speed if speed is None else speed, duration=case.duration)
    speed = case.speed if speed is None else speed
    if case.input == "braking":
        return dict(preset=case.preset, input="braking", speed=speed,
                    a_x=case.a_x if a_x is None else a_x, sigma=case.sigma,
                    duration=case.duration)
    if case.input in ("bump", "pothole"):
        return dict(preset=case.preset, input=case.input, speed=speed,
                    amplitude=case.amplitude, x_d=case.x_d, wheel=case.wheel,
                    duration=case.duration)
    if case.input == "lateral":
        return dict(preset=case.preset, input="lateral", speed=speed,
                    a_max=case.a_max if a_max is None else a_max, sigma=case.sigma,
                    duration=case.duration)
    raise FieldError(f"input {case.input!r} has no simulate() options (a road run)")


def run_case(case, damper, vehicle):
    """Simulate a case with one damper.

    Parameters
    ----------
    case : Case
    damper : Damper or None
        None: the vehicle's own (e.g. :func:`damped_vehicle`).
    vehicle : Vehicle or FullVehicle

    Returns
    -------
    SimulationResult
        Its ``status`` and ``message`` tell a failed run (the linkage cannot assemble) or a
        steering run that ended on purpose (:data:`ENDED_STATUSES`: its samples up to then).
    """
    check_case(case, vehicle)
    if case.input == "road":
        road = road_input(case, vehicle)
        return ride.simulate_ride(vehicle, road, case.speed, damper=damper, preset=case.preset)
    return simulate(vehicle, damper=damper, **simulate_kwargs(case))


@dataclass(frozen=True)
class Sweep:
    """The peak-versus-speed (or -A_max) curve of one case and one damper: its cases."""

    variable: str                 # "speed", "a_max" or "a_x"
    values: tuple                 # SI values of the variable
    cases: list = field(repr=False)
    road: object = None           # shared road table of a road sweep


SWEEP_SPEEDS = tuple(float(v) for v in range(1, 26))            # [m/s]
SWEEP_A_MAX = tuple(0.5 * k for k in range(1, 21))               # [m/s^2]
SWEEP_ROAD_SPEEDS = tuple(float(v) for v in range(5, 31, 2))    # [m/s]
SWEEP_BRAKING = tuple(-0.5 * k for k in range(1, 25))            # [m/s^2]
SWEEP_TRACTION = tuple(0.5 * k for k in range(1, 13))            # [m/s^2]
# the steering tests' speeds, 40-120 km/h (the standards' 80 km/h among them) [m/s]
SWEEP_TEST_SPEEDS = tuple(kmh / 3.6 for kmh in range(40, 121, 10))


def sweep(case, damper, vehicle):
    """The cases of the peak curve of a case: speed for road inputs, A_max for the lateral step
    and A_x for braking (whose responses do not depend on speed), the test speed for a steering
    test (40-120 km/h).

    Returns
    -------
    Sweep
        ``cases`` are keyword arguments of :func:`rollplane.simulate_many` (a steering test's:
        of :func:`rollplane.simulate`, one run each, see :func:`run_sweep_chunk`).
    """
    check_case(case, vehicle)
    if is_steering(case):
        cases = [dict(simulate_kwargs(case, speed=v), damper=damper) for v in SWEEP_TEST_SPEEDS]
        return Sweep("test_speed", SWEEP_TEST_SPEEDS, cases)
    if case.input == "lateral":
        cases = [dict(simulate_kwargs(case, a_max=a), damper=damper) for a in SWEEP_A_MAX]
        return Sweep("a_max", SWEEP_A_MAX, cases)
    if case.input == "braking":
        values = SWEEP_BRAKING if case.a_x <= 0 else SWEEP_TRACTION
        cases = [dict(simulate_kwargs(case, a_x=a), damper=damper) for a in values]
        return Sweep("a_x", values, cases)
    if case.input == "road":
        road = road_input(case, vehicle)
        cases = [dict(preset=case.preset, input="road", road=road.profile, speed=v,
                      duration=road.duration(v), damper=damper) for v in SWEEP_ROAD_SPEEDS]
        return Sweep("speed", SWEEP_ROAD_SPEEDS, cases, road)
    cases = [dict(simulate_kwargs(case, speed=v), damper=damper) for v in SWEEP_SPEEDS]
    return Sweep("speed", SWEEP_SPEEDS, cases)


def run_sweep_chunk(cases, vehicle):
    """Peaks of some sweep cases (:func:`rollplane.simulate_many` with ``series=False``, all
    cores): a DataFrame with ``peak_<signal>``, ``status``, ``message`` per case.

    Steering cases are run one by one with :func:`rollplane.simulate` (every speed has its own
    steer and speed tables, which one batch of ``simulate_many`` cannot hold) and give the same
    columns (``SimulationResult.peaks``)."""
    if cases and cases[0].get("input") in STEERING_INPUTS:
        import pandas as pd

        rows = []
        for kwargs in cases:
            result = simulate(vehicle, **kwargs)
            rows.append({**{f"peak_{k}": v for k, v in result.peaks().items()},
                         "status": result.status, "message": result.message})
        return pd.DataFrame(rows)
    return simulate_many(cases, vehicle, series=False)


def sweep_peaks(frame, measure):
    """Peak magnitudes of ``measure`` (display units) of a sweep frame; a failed run -> None
    (drawn as a gap, never as NaN or zero)."""
    scale = _ALL_MEASURES[measure][2]
    return [abs(float(peak)) / scale if status == "ok" else None
            for peak, status in zip(frame[f"peak_{measure}"], frame["status"])]


# --- the steering tests' metrics (HANDLING.md 5) -------------------------------------------------

# the metrics the page shows of a steering run: key -> (label, unit); the peaks are the signed
# peaks of the result's columns (SimulationResult.peaks), the rest the handling study's metrics
# of that one run (rollplane.studies.handling over rollplane.measures.handling)
STEERING_METRICS = {
    "step-steer": {
        "peak_yaw_rate": ("peak yaw rate", "deg/s"),
        "peak_a_y": ("peak lateral acceleration a_y", "m/s^2"),
        "peak_roll": ("peak roll angle", "deg"),
        "yaw_rate_response_time_s": ("yaw-rate response time (ISO 7401, 90 %)", "s"),
        "yaw_rate_overshoot_pct": ("yaw-rate overshoot (ISO 7401)", "%"),
        "yaw_rate_steady_deg_s": ("steady yaw rate", "deg/s"),
    },
    "sine-dwell": {
        "peak_yaw_rate": ("peak yaw rate", "deg/s"),
        "peak_a_y": ("peak lateral acceleration a_y", "m/s^2"),
        "peak_roll": ("peak roll angle", "deg"),
        "yaw_ratio_1_00": ("yaw-rate ratio at COS + 1.00 s (FMVSS 126 S5.2.1, <= 0.35)", "-"),
        "yaw_ratio_1_75": ("yaw-rate ratio at COS + 1.75 s (FMVSS 126 S5.2.2, <= 0.20)", "-"),
        "lateral_displacement_m": ("lateral displacement at BOS + 1.07 s (S5.2.3)", "m"),
    },
}


def steering_metrics(case, result):
    """The metrics of a steering run as the page shows them: key -> value or None (the run does
    not hold what the metric needs: too short, or it ended early).

    Peaks: the signed peaks of ``r_deg_s`` [deg/s], ``a_y`` [m/s^2] and ``roll_deg`` [deg]
    (:meth:`SimulationResult.peaks`). Step steer: the handling study's ISO 7401 clause 10 metrics
    (:func:`rollplane.studies.handling.step_steer_metrics`: response time [s] from the 50 % steer
    point, overshoot [%], steady yaw rate [deg/s]). Sine with dwell: FMVSS 126 S5.2's yaw-rate
    ratios [-] and lateral displacement [m] (:func:`rollplane.studies.handling.
    sine_with_dwell_series` of this one run, which applies :func:`rollplane.measures.handling.
    sine_with_dwell_metrics` with the standard's filter and zeroing).
    """
    if not is_steering(case):
        raise FieldError(f"input {case.input!r} is not a steering test")
    peaks = result.peaks()
    out = {"peak_yaw_rate": peaks["r_deg_s"], "peak_a_y": peaks["a_y"],
           "peak_roll": peaks["roll_deg"]}
    if case.input == "step-steer":
        metrics = handling_study.step_steer_metrics(result)
    else:
        # the scale of A does not matter for one run's ratios and displacement (it only sorts
        # the runs of the standard's series for its verdict)
        metrics = handling_study.sine_with_dwell_series([(1.0, case.steer, result)])["runs"][0]
    for key in STEERING_METRICS[case.input]:
        if key not in out:
            value = metrics.get(key)
            out[key] = None if value is None or not np.isfinite(value) else float(value)
    return out
