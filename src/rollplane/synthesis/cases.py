"""Load cases of a damper synthesis and their constraints (SYNTHESIS.md 2).

A load case is one run of the model from static equilibrium: a rounded bump or pothole (Eq. 19 of
the paper, MODEL.md 7) at one speed, the rounded-step lateral acceleration (Eq. 20), or an
ISO 8608 random road (ROADS.md 1-3) at one speed. A :class:`CaseSet` is the list of cases every
design is evaluated on, with the model preset, an optional travel limit and the constraints.

Default cases (SYNTHESIS.md 2)
------------------------------
* ``bump`` and ``pothole``: +/-50 mm, ``x_d`` 0.4 m under the right wheel, at 3, 6, 9, 12 and
  15 m/s, 3 s each (the run length of STUDIES.md);
* ``lateral``: 6 m/s^2 rounded step, ``sigma`` 10 1/s, 4 s (STUDIES.md);
* ``road``: ISO 8608 class C at 20 m/s over 400 m (20 s), seed 1, the class's left/right
  coherence (ROADS.md 2), 10 m lead-in, sampled every 0.05 m with the analytic slopes.

The pulse and step sizes are those of MODEL.md 7 (the constants of :mod:`rollplane.solve`).

On a full vehicle (FULLCAR.md 5) the same cases apply: a ``right`` (``left``) bump or pothole is
met by the front right (left) wheel at ``t = 0`` and by the rear wheel of that track ``L / V``
later (the feature lies on the road), ``both`` by both front wheels and then both rear wheels;
the road's two tracks reach the rear wheels ``L / V`` after the front ones; the lateral step acts
at G. The default set adds

* ``braking``: a rounded step of longitudinal acceleration ``a_x = -6 m/s^2``, ``sigma``
  10 1/s, 4 s (FULLCAR.md 5), the case of the ``pitch_peak`` objective;

and the steering cases, which run the handling model (HANDLING.md; the vehicle file needs its
``tire_forces`` and ``[steering]`` tables), with the settings of the handling study
(:mod:`rollplane.studies.handling`) at fixed steering-wheel angles chosen for the default vehicle
(its ``A``, the steering-wheel angle of 0.3 g in the slowly increasing steer, is about 27 deg):

* ``step_steer_80kmh``: ISO 7401 step steer, 25 deg at 400 deg/s, 80 km/h, 5 s (about
  4 m/s^2 steady on the default vehicle, the level of ISO 7401);
* ``sine_dwell_80kmh``: FMVSS 126 sine with dwell, amplitude 81 deg (3 A of the default
  vehicle; from about 4 A on it spins out, which leaves no yaw-rate ratio), coasting from
  80 km/h, 5 s;
* ``fishhook_80kmh``: NHTSA's fishhook with ``A`` = 27 deg (it steers to 6.5 A = 175.5 deg at
  720 deg/s, the dwell found from the roll rate by the two-pass run), coasting from 80 km/h
  (50 mph is 80.5 km/h), 6 s. The default vehicle spins out in it; the run ends there and
  its smallest tire load is that up to the spin.

Steering-wheel angles are in degrees and positive to the RIGHT (HANDLING.md 1); the amplitude of
a sine with dwell or a fishhook is an angle, not a multiple of ``A``: a damper does not change
the steady-state ``A``, and a design space over vehicle variables should state its own angles.

Case files (TOML)
-----------------
A user's case set, all values in SI units (m, m/s, s, m/s^2)::

    preset = "exact"             # optional, "exact" (default) or "paper"
    travel_limit = 0.08          # optional [m], the strut travel available from the static
                                 # position (needed by the `travel` objective)

    [[case]]
    input = "bump"               # bump | pothole | lateral | road
    speeds = [3, 6, 9, 12, 15]   # or `speed = 3.0`; one case per speed  [m/s]
    amplitude = 0.05             # optional [m] (default 0.05; the sign comes from `input`)
    x_d = 0.4                    # optional [m] (default 0.4)
    wheel = "right"              # optional: right | left | both
    duration = 3.0               # optional [s] (default 3)

    [[case]]
    input = "lateral"
    a_max = 6.0                  # optional [m/s^2] (default 6)
    sigma = 10.0                 # optional [1/s] (default 10)
    duration = 4.0               # optional [s] (default 4)

    [[case]]
    input = "braking"            # full vehicle only
    a_x = -6.0                   # optional [m/s^2] (default -6; > 0 accelerates)
    sigma = 10.0                 # optional [1/s] (default 10)
    duration = 4.0               # optional [s] (default 4)

    [[case]]
    input = "step-steer"         # full vehicle: step-steer | sine-dwell | fishhook
    steer = 25.0                 # optional [deg], positive right (step; sine amplitude;
                                 # fishhook A): defaults 25, 81, 27
    steer_rate = 400.0           # optional [deg/s], step-steer only (default 400)
    speed = 22.22                # optional [m/s] (default 80 km/h), or `speeds = [...]`
    duration = 5.0               # optional [s] (default 5; fishhook 6)

    [[case]]
    input = "road"
    road_class = "C"             # or gd_n0 = 256e-6  [m^3]
    speed = 20.0                 # [m/s]
    length = 400.0               # [m]; the run lasts length / speed
    seed = 1                     # integer; the same seed gives the same road bit for bit
    coherence = "class"          # optional: class | A..E | correlated | independent
    lead_in = 10.0               # optional [m] (default 10)
    dx = 0.05                    # optional sampling of the profile [m] (default 0.05)

    [constraints]                # optional, see :class:`Constraints`
    min_liftoff_speed = 6.0      # [m/s]
    max_travel = 0.08            # [m]
    max_damper_force = 4000.0    # [N]

Each case may carry a ``name`` (default ``bump_3``, ``pothole_6``, ``lateral``, ``road_C_20``,
``step_steer_80kmh``).
Unknown keys are rejected with a message naming them.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

from .. import solve

PULSE_INPUTS = ("bump", "pothole")
STEERING_INPUTS = ("step-steer", "sine-dwell", "fishhook")   # the handling model's (HANDLING.md 3)
CASE_INPUTS = ("bump", "pothole", "lateral", "braking", "road") + STEERING_INPUTS
FULL_ONLY_INPUTS = ("braking",) + STEERING_INPUTS
PULSE_WHEELS = ("right", "left", "both")
DEFAULT_PULSE_SPEEDS = (3.0, 6.0, 9.0, 12.0, 15.0)   # [m/s], SYNTHESIS.md 2
DEFAULT_PULSE_DURATION = 3.0                         # [s], STUDIES.md ("each road run lasts 3 s")
DEFAULT_LATERAL_DURATION = 4.0                       # [s], STUDIES.md ("each lateral run 4 s")
DEFAULT_BRAKING_DURATION = 4.0                       # [s], as the lateral step's
DEFAULT_ROAD = {"road_class": "C", "speed": 20.0, "length": 400.0, "seed": 1,
                "coherence": "class", "lead_in": 10.0, "dx": 0.05}   # SYNTHESIS.md 2, ROADS.md
STEERING_SPEED = 80.0 / 3.6                          # [m/s], ISO 7401, FMVSS 126
#: defaults of the steering cases (module docstring): steer [deg], steer_rate [deg/s], duration [s]
DEFAULT_STEERING = {"step-steer": {"steer": 25.0, "steer_rate": 400.0, "duration": 5.0},
                    "sine-dwell": {"steer": 81.0, "duration": 5.0},
                    "fishhook": {"steer": 27.0, "duration": 6.0}}
PRESETS = ("exact", "paper")

_PULSE_KEYS = ("input", "name", "speed", "speeds", "amplitude", "x_d", "wheel", "duration")
_LATERAL_KEYS = ("input", "name", "a_max", "sigma", "duration")
_BRAKING_KEYS = ("input", "name", "a_x", "sigma", "duration")
_ROAD_KEYS = ("input", "name", "road_class", "gd_n0", "speed", "speeds", "length", "seed",
              "coherence", "lead_in", "dx", "duration")
_STEERING_KEYS = {"step-steer": ("input", "name", "speed", "speeds", "steer", "steer_rate",
                                 "duration"),
                  "sine-dwell": ("input", "name", "speed", "speeds", "steer", "duration"),
                  "fishhook": ("input", "name", "speed", "speeds", "steer", "duration")}
_TOP_KEYS = ("preset", "travel_limit", "case", "constraints")


class CaseError(ValueError):
    """An invalid load case or case file; the message names the field."""


def _number(value, where, *, positive=True, allow_zero=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise CaseError(f"{where}: expected a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise CaseError(f"{where}: must be finite, got {value!r}")
    if positive and not (value > 0 or (allow_zero and value == 0)):
        raise CaseError(f"{where}: must be {'>= 0' if allow_zero else '> 0'}, got {value!r}")
    return value


@dataclass(frozen=True)
class LoadCase:
    """One run every design is evaluated on.

    Attributes
    ----------
    name : str
        Case name, used in tables (``bump_3``, ``lateral``, ...).
    input : str
        ``bump``, ``pothole``, ``lateral``, ``braking`` (full vehicle), ``road``, or a
        steering input of the full vehicle: ``step-steer``, ``sine-dwell``, ``fishhook``.
    duration : float
        Simulated time [s].
    speed : float or None
        Forward speed [m/s] (bump, pothole, road; the steering cases' initial speed; None for
        lateral).
    amplitude : float or None
        Pulse height/depth ``z_0max`` [m], > 0 (bump/pothole; the sign follows the input).
    x_d : float or None
        Pulse length ``x_d`` [m] (bump/pothole).
    wheel : str or None
        Wheel(s) meeting the pulse: ``right``, ``left`` or ``both``.
    a_max : float or None
        Lateral step ``A_max`` [m/s^2] (lateral).
    sigma : float or None
        Step rate ``sigma`` [1/s] (lateral, braking).
    a_x : float or None
        Longitudinal step ``A_x`` [m/s^2] (braking; negative decelerates).
    road : dict or None
        Random road (road): ``road_class`` or ``gd_n0`` [m^3], ``length`` [m], ``seed``,
        ``coherence``, ``lead_in`` [m], ``dx`` [m] (profile sampling).
    steer : float or None
        Steering-wheel angle [deg], positive right: the step, the sine with dwell's amplitude,
        the fishhook's ``A`` (steering cases).
    steer_rate : float or None
        Steering-wheel rate of the step [deg/s] (step-steer).
    """

    name: str
    input: str
    duration: float
    speed: float | None = None
    amplitude: float | None = None
    x_d: float | None = None
    wheel: str | None = None
    a_max: float | None = None
    sigma: float | None = None
    road: dict | None = field(default=None, hash=False)
    a_x: float | None = None
    steer: float | None = None
    steer_rate: float | None = None

    @property
    def is_pulse(self):
        """True for a bump or pothole case."""
        return self.input in PULSE_INPUTS

    @property
    def is_steering(self):
        """True for a steering case (the handling model's run)."""
        return self.input in STEERING_INPUTS

    @property
    def lead_in_s(self):
        """Time spent on the road's fade-in [s] (0 for other inputs)."""
        if self.input != "road":
            return 0.0
        return self.road["lead_in"] / self.speed

    def to_dict(self):
        """The case as plain data (for hashing, JSON and tables)."""
        data = asdict(self)
        return {k: v for k, v in data.items() if v is not None}

    def simulate_kwargs(self, model="half"):
        """Keyword arguments of :func:`rollplane.simulate` for this case (without road/damper).

        ``model``: the vehicle's (``half`` or ``full``); on the full vehicle a ``both`` pulse is
        the front axle's two wheels (the rear ones meet it ``L / V`` later).
        """
        kwargs = {"input": self.input, "duration": self.duration}
        if self.speed is not None:
            kwargs["speed"] = self.speed
        if self.is_pulse:
            wheel = "front" if model == "full" and self.wheel == "both" else self.wheel
            kwargs.update(amplitude=self.amplitude, x_d=self.x_d, wheel=wheel)
        elif self.input == "lateral":
            kwargs.update(a_max=self.a_max, sigma=self.sigma)
        elif self.input == "braking":
            kwargs.update(a_x=self.a_x, sigma=self.sigma)
        elif self.is_steering:
            kwargs["steer"] = self.steer
            if self.steer_rate is not None:
                kwargs["steer_rate"] = self.steer_rate
        return kwargs


def pulse_case(input, speed, *, amplitude=solve.DEFAULT_BUMP_AMPLITUDE,
               x_d=solve.DEFAULT_PULSE_LENGTH, wheel="right", duration=DEFAULT_PULSE_DURATION,
               name=None):
    """A bump or pothole case (Eq. 19; MODEL.md 7).

    Parameters
    ----------
    input : {"bump", "pothole"}
    speed : float
        Forward speed [m/s].
    amplitude : float
        Pulse height (bump) or depth (pothole) [m], > 0.
    x_d : float
        Distance to the pulse's peak [m].
    wheel : {"right", "left", "both"}
    duration : float
        Simulated time [s].
    name : str, optional
        Default ``<input>_<speed>``.
    """
    if input not in PULSE_INPUTS:
        raise CaseError(f"input: expected bump or pothole, got {input!r}")
    speed = _number(speed, f"{input}.speed")
    if wheel not in ("right", "left", "both"):
        raise CaseError(f"{input}.wheel: expected right, left or both, got {wheel!r}")
    return LoadCase(name=name or f"{input}_{speed:g}", input=input,
                    duration=_number(duration, f"{input}.duration"), speed=speed,
                    amplitude=abs(_number(amplitude, f"{input}.amplitude")),
                    x_d=_number(x_d, f"{input}.x_d"), wheel=wheel)


def lateral_case(*, a_max=solve.DEFAULT_A_MAX, sigma=solve.DEFAULT_SIGMA,
                 duration=DEFAULT_LATERAL_DURATION, name="lateral"):
    """A rounded-step lateral acceleration case (Eq. 20; MODEL.md 7).

    Parameters
    ----------
    a_max : float
        ``A_max`` [m/s^2], non-zero.
    sigma : float
        Rate parameter [1/s], > 0.
    duration : float
        Simulated time [s]; the steady roll is the mean over its last 0.5 s.
    """
    a_max = _number(a_max, "lateral.a_max", positive=False)
    if a_max == 0.0:
        raise CaseError("lateral.a_max: must be non-zero [m/s^2]")
    return LoadCase(name=name, input="lateral", duration=_number(duration, "lateral.duration"),
                    a_max=a_max, sigma=_number(sigma, "lateral.sigma"))


def braking_case(*, a_x=solve.DEFAULT_A_X, sigma=solve.DEFAULT_SIGMA,
                 duration=DEFAULT_BRAKING_DURATION, name="braking"):
    """A rounded-step longitudinal acceleration case, full vehicle only (FULLCAR.md 5).

    Parameters
    ----------
    a_x : float
        ``A_x`` [m/s^2], non-zero (braking: negative; default -6).
    sigma : float
        Rate parameter [1/s], > 0.
    duration : float
        Simulated time [s].
    """
    a_x = _number(a_x, "braking.a_x", positive=False)
    if a_x == 0.0:
        raise CaseError("braking.a_x: must be non-zero [m/s^2]")
    return LoadCase(name=name, input="braking", duration=_number(duration, "braking.duration"),
                    a_x=a_x, sigma=_number(sigma, "braking.sigma"))


def steering_case(input, *, steer=None, steer_rate=None, speed=STEERING_SPEED, duration=None,
                  name=None):
    """A steering case of the full vehicle's handling model (HANDLING.md 3; module docstring).

    Parameters
    ----------
    input : {"step-steer", "sine-dwell", "fishhook"}
    steer : float, optional
        Steering-wheel angle [deg], non-zero, positive right: the step (ISO 7401), the sine with
        dwell's amplitude (FMVSS 126), the fishhook's ``A`` (NHTSA; it steers to 6.5 A).
        Default :data:`DEFAULT_STEERING`.
    steer_rate : float, optional
        The step's steering-wheel rate [deg/s], > 0 (step-steer only; default 400).
    speed : float
        Initial forward speed [m/s], > 0 (held in the step, coasting in the others).
    duration : float, optional
        Simulated time [s] (default 5; fishhook 6).
    name : str, optional
        Default ``<input>_<speed in km/h>kmh`` (``step_steer_80kmh``).
    """
    if input not in STEERING_INPUTS:
        raise CaseError(f"input: expected one of {', '.join(STEERING_INPUTS)}, got {input!r}")
    defaults = DEFAULT_STEERING[input]
    steer = _number(defaults["steer"] if steer is None else steer, f"{input}.steer",
                    positive=False)
    if steer == 0.0:
        raise CaseError(f"{input}.steer: must be non-zero [deg]")
    if steer_rate is not None and input != "step-steer":
        raise CaseError(f"{input}.steer_rate: only the step-steer has a steer rate")
    if input == "step-steer":
        steer_rate = _number(defaults["steer_rate"] if steer_rate is None else steer_rate,
                             f"{input}.steer_rate")
    speed = _number(speed, f"{input}.speed")
    duration = _number(defaults["duration"] if duration is None else duration,
                       f"{input}.duration")
    label = input.replace("-", "_")
    return LoadCase(name=name or f"{label}_{speed * 3.6:.0f}kmh", input=input, duration=duration,
                    speed=speed, steer=steer, steer_rate=steer_rate)


def road_case(*, speed=DEFAULT_ROAD["speed"], length=DEFAULT_ROAD["length"],
              road_class=DEFAULT_ROAD["road_class"], gd_n0=None, seed=DEFAULT_ROAD["seed"],
              coherence=DEFAULT_ROAD["coherence"], lead_in=DEFAULT_ROAD["lead_in"],
              dx=DEFAULT_ROAD["dx"], duration=None, name=None):
    """An ISO 8608 random-road case (ROADS.md 1-3).

    Parameters
    ----------
    speed : float
        Forward speed [m/s].
    length : float
        Road length [m]; the run lasts ``length / speed`` unless ``duration`` is given.
    road_class : str, optional
        ISO 8608 class ``A``..``H`` (give it or ``gd_n0``).
    gd_n0 : float, optional
        ``G_d(n0)`` [m^3], instead of a class.
    seed : int
        Seed of the realisation (>= 0).
    coherence : str or tuple
        Left/right coherence option of :class:`rollplane.roads.RoadSpec`.
    lead_in : float
        Fade-in length [m]; the measures start after it.
    dx : float
        Profile sampling handed to the model [m] (cubic Hermite with analytic slopes).
    duration : float, optional
        Simulated time [s] (default ``length / speed``; at most that).
    """
    from ..roads import RoadSpec

    speed = _number(speed, "road.speed")
    length = _number(length, "road.length")
    if gd_n0 is not None:
        road_class = None
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise CaseError(f"road.seed: expected an integer >= 0, got {seed!r}")
    road = {"road_class": road_class, "gd_n0": None if gd_n0 is None else float(gd_n0),
            "length": length, "seed": seed,
            "coherence": list(coherence) if isinstance(coherence, (list, tuple)) else coherence,
            "lead_in": _number(lead_in, "road.lead_in", allow_zero=True),
            "dx": _number(dx, "road.dx")}
    try:  # validate now (the track width is the vehicle's; any positive value checks the rest)
        RoadSpec(**road_spec_kwargs(road, track_width=1.0))
    except ValueError as exc:
        raise CaseError(f"road: {exc}") from None
    full = length / speed
    duration = full if duration is None else _number(duration, "road.duration")
    if duration > full * (1 + 1e-12):
        raise CaseError(f"road.duration: {duration:g} s runs past the end of the road "
                        f"({length:g} m at {speed:g} m/s = {full:g} s)")
    if duration - road["lead_in"] / speed < 1.0:
        raise CaseError("road.duration: less than 1 s of the run is left after the lead-in")
    label = road_class if road_class is not None else f"{gd_n0:g}"
    return LoadCase(name=name or f"road_{label}_{speed:g}", input="road", duration=duration,
                    speed=speed, road=road)


def road_spec_kwargs(road, track_width):
    """Keyword arguments of :class:`rollplane.roads.RoadSpec` for a road case's ``road`` dict.

    Parameters
    ----------
    road : dict
        :attr:`LoadCase.road`.
    track_width : float
        The vehicle's track width ``b`` [m] (the coherence model's, ROADS.md 2).
    """
    coherence = road["coherence"]
    return {"road_class": road["road_class"], "gd_n0": road["gd_n0"], "length_m": road["length"],
            "track_width_m": track_width, "seed": road["seed"],
            "coherence": tuple(coherence) if isinstance(coherence, list) else coherence,
            "lead_in_m": road["lead_in"]}


@dataclass(frozen=True)
class Constraints:
    """Optional design constraints (SYNTHESIS.md 2); a design violating one is infeasible.

    Attributes
    ----------
    min_liftoff_speed : float or None
        No wheel may lift off (NLT reaching 1) in any bump/pothole case at or below this
        speed [m/s].
    max_travel : float or None
        Largest strut travel from the static position over all cases [m].
    max_damper_force : float or None
        Largest strut damper force over all cases [N].
    """

    min_liftoff_speed: float | None = None
    max_travel: float | None = None
    max_damper_force: float | None = None

    NAMES = ("min_liftoff_speed", "max_travel", "max_damper_force")
    UNITS = {"min_liftoff_speed": "m/s", "max_travel": "m", "max_damper_force": "N"}

    def __post_init__(self):
        for name in self.NAMES:
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, _number(value, f"constraints.{name}"))

    def active(self):
        """``{name: value}`` of the constraints that are set."""
        return {n: getattr(self, n) for n in self.NAMES if getattr(self, n) is not None}


def parse_constraints(text):
    """:class:`Constraints` from ``"min_liftoff_speed=6,max_damper_force=4000"`` (SI units)."""
    if isinstance(text, Constraints):
        return text
    if text is None or text == "":
        return Constraints()
    if isinstance(text, dict):
        items = text
    else:
        items = {}
        for part in str(text).split(","):
            name, sep, value = part.partition("=")
            if not sep:
                raise CaseError(f"constraints: expected name=value, got {part!r}")
            try:
                items[name.strip()] = float(value)
            except ValueError:
                raise CaseError(f"constraints.{name.strip()}: expected a number, "
                                f"got {value!r}") from None
    unknown = set(items) - set(Constraints.NAMES)
    if unknown:
        raise CaseError(f"constraints: unknown {', '.join(sorted(unknown))} "
                        f"(known: {', '.join(Constraints.NAMES)})")
    return Constraints(**items)


@dataclass(frozen=True)
class CaseSet:
    """The load cases of a synthesis, the model preset, a travel limit and the constraints.

    Attributes
    ----------
    cases : tuple of LoadCase
    preset : {"exact", "paper"}
    travel_limit : float or None
        Strut travel available from the static position (bump-stop clearance) [m]; the
        ``travel`` objective is the largest travel divided by it.
    constraints : Constraints
    """

    cases: tuple
    preset: str = "exact"
    travel_limit: float | None = None
    constraints: Constraints = Constraints()

    def __post_init__(self):
        if self.preset not in PRESETS:
            raise CaseError(f"preset: expected one of {PRESETS}, got {self.preset!r}")
        if not self.cases:
            raise CaseError("case: at least one load case is needed")
        names = [c.name for c in self.cases]
        duplicates = sorted({n for n in names if names.count(n) > 1})
        if duplicates:
            raise CaseError(f"case: duplicate case names {', '.join(duplicates)}")
        if self.travel_limit is not None:
            object.__setattr__(self, "travel_limit", _number(self.travel_limit, "travel_limit"))

    def check_model(self, model):
        """Refuse cases the vehicle's model cannot run (``braking`` needs a full vehicle)."""
        if model != "full":
            bad = [c for c in self.cases if c.input in FULL_ONLY_INPUTS]
            if bad:
                raise CaseError(f"case {bad[0].name}: input '{bad[0].input}' needs a full "
                                "vehicle (a vehicle file with model = \"full\", or --model full)")
        return self

    def by_input(self, *inputs):
        """The cases whose input is one of ``inputs``."""
        return tuple(c for c in self.cases if c.input in inputs)

    def select(self, inputs):
        """A copy keeping only the cases whose input is in ``inputs`` (order kept)."""
        return CaseSet(tuple(c for c in self.cases if c.input in inputs), self.preset,
                       self.travel_limit, self.constraints)

    def to_dict(self):
        """Plain data of everything that changes the results (for the store's hash)."""
        return {"preset": self.preset, "cases": [c.to_dict() for c in self.cases]}

    def to_json(self):
        return json.dumps(self.to_dict(), sort_keys=True)


def default_cases(preset="exact", model="half"):
    """The default case set of SYNTHESIS.md 2 (see the module docstring); a full vehicle's adds
    the braking step."""
    cases = [pulse_case(kind, speed) for kind in PULSE_INPUTS for speed in DEFAULT_PULSE_SPEEDS]
    cases.append(lateral_case())
    if model == "full":
        cases.append(braking_case())
    cases.append(road_case())
    if model == "full":
        cases.extend(steering_case(kind) for kind in STEERING_INPUTS)
    return CaseSet(tuple(cases), preset=preset)


def _case_from_table(table, index):
    where = f"case[{index}]"
    if not isinstance(table, dict) or "input" not in table:
        raise CaseError(f"{where}: expected a table with an 'input' ({', '.join(CASE_INPUTS)})")
    kind = table["input"]
    if kind not in CASE_INPUTS:
        raise CaseError(f"{where}.input: expected one of {', '.join(CASE_INPUTS)}, got {kind!r}")
    allowed = {"bump": _PULSE_KEYS, "pothole": _PULSE_KEYS, "lateral": _LATERAL_KEYS,
               "braking": _BRAKING_KEYS, "road": _ROAD_KEYS, **_STEERING_KEYS}[kind]
    unknown = sorted(set(table) - set(allowed))
    if unknown:
        raise CaseError(f"{where}: unknown key(s) {', '.join(unknown)} for input {kind!r} "
                        f"(allowed: {', '.join(allowed)})")
    options = {k: v for k, v in table.items() if k not in ("input", "speed", "speeds")}
    if kind in ("lateral", "braking"):
        try:
            return [(lateral_case if kind == "lateral" else braking_case)(**options)]
        except TypeError as exc:
            raise CaseError(f"{where}: {exc}") from None
    if kind in STEERING_INPUTS and "speed" not in table and "speeds" not in table:
        table = dict(table, speed=STEERING_SPEED)
    if ("speed" in table) == ("speeds" in table):
        raise CaseError(f"{where}: give exactly one of 'speed' and 'speeds' [m/s]")
    speeds = table["speeds"] if "speeds" in table else [table["speed"]]
    if not isinstance(speeds, list) or not speeds:
        raise CaseError(f"{where}.speeds: expected a non-empty list of speeds [m/s]")
    if "name" in options and len(speeds) > 1:
        raise CaseError(f"{where}.name: a name needs a single speed")
    out = []
    for speed in speeds:
        speed = _number(speed, f"{where}.speed")
        try:
            if kind == "road":
                out.append(road_case(speed=speed, **options))
            elif kind in STEERING_INPUTS:
                out.append(steering_case(kind, speed=speed, **options))
            else:
                out.append(pulse_case(kind, speed, **options))
        except CaseError as exc:
            raise CaseError(f"{where}: {exc}") from None
    return out


def case_set_from_dict(data, source="dict"):
    """A :class:`CaseSet` from the parsed TOML structure of a case file (module docstring)."""
    if not isinstance(data, dict):
        raise CaseError(f"{source}: expected a table")
    unknown = sorted(set(data) - set(_TOP_KEYS))
    if unknown:
        raise CaseError(f"{source}: unknown key(s) {', '.join(unknown)} "
                        f"(allowed: {', '.join(_TOP_KEYS)})")
    tables = data.get("case")
    if not isinstance(tables, list) or not tables:
        raise CaseError(f"{source}: expected at least one [[case]] table")
    cases = []
    for i, table in enumerate(tables):
        cases.extend(_case_from_table(table, i))
    constraints = data.get("constraints", {})
    if not isinstance(constraints, dict):
        raise CaseError(f"{source}: [constraints] must be a table")
    return CaseSet(tuple(cases), preset=data.get("preset", "exact"),
                   travel_limit=data.get("travel_limit"),
                   constraints=parse_constraints(constraints))


def load_cases(path):
    """Read a case file (TOML, see the module docstring) into a :class:`CaseSet`."""
    from ..vehicle import read_toml

    path = Path(path)
    data = read_toml(path, "case file", CaseError)
    try:
        return case_set_from_dict(data, str(path))
    except CaseError as exc:
        message = str(exc)
        raise CaseError(message if message.startswith(str(path)) else
                        f"case file {path}: {message}") from None
