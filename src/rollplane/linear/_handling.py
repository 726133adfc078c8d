"""Modes of the handling model (HANDLING.md 1) linearized about straight running at a speed.

The handling model (:mod:`rollplane.models.handling`) is the full vehicle with the planar motion
``X, Y, psi, u, v, r`` and one lateral deflection state per tire. About straight running at a
held speed ``V`` (no steer, flat road) it is linearized by the same central differences with
Richardson extrapolation as :func:`rollplane.linear.linearize` (:func:`_central_jacobian` of the
model's compiled ``evaluate``), after Newton has found the steady body position at that speed
(``q_ddot(q) = 0`` with every rate zero and ``u = V``).

Which states are kept: the ground position ``X, Y`` and the heading ``psi`` are *ignorable*: no
force depends on them on a flat road, so their columns of the Jacobian are zero and they only
add zero eigenvalues; they are dropped. The forward speed ``u`` is held at ``V``: at straight
running its only dynamics is the speed controller's first-order loop (a property of the test
driver, not of the vehicle), and by the vehicle's left/right symmetry it is uncoupled from the
lateral motion to first order; it is dropped too. The linear model's states are the full
vehicle's seven coordinates and rates, ``v`` [m/s], ``r`` [rad/s] and the four tire deflections
``y_tFL ... y_tRR`` [m] (20 states).

Mode names: the shares of a mode's energy are taken over the body's coordinates (kinetic,
``M_ii |q_dot_i|^2`` with the full vehicle's mass matrix, :func:`rollplane.models.fullcar.
system_matrices`), the planar velocities (``m |v|^2``, ``I_z |r|^2``: total mass and the whole
vehicle's yaw inertia) and the tires (their lateral springs, ``K_tl |y_t|^2``). A mode is

- ``yaw_sideslip`` when ``v`` and ``r`` hold most of it: the bicycle-like pair, oscillatory or,
  at low speed, overdamped (two real eigenvalues, reported as one :class:`Mode` of kind
  ``overdamped`` as :func:`rollplane.linear.modes` reports every overdamped pair);
- ``tire_lag_front`` / ``tire_lag_rear`` (kind ``first_order``; a second one of an axle gets
  the suffix ``_2``) when that axle's tire deflections hold most of it: the tires' lag
  ``lambda ~ -V / sigma`` (the left and right tires of an axle lag together or in
  opposition); ``natural_frequency`` is its corner frequency ``|lambda| / 2 pi`` and the damping
  ratio 1 by convention;
- otherwise a body or wheel mode named as the full vehicle's (:func:`rollplane.linear.modes`):
  ``heave``, ``pitch``, ``roll``, ``hop_front_in_phase``, ...

Sign conventions are the model's (SAE in the plane: ``v`` and ``y`` to the right, ``r > 0`` for
a right turn; HANDLING.md 1).
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from ._dampers import linear_damper
from ._modes import BOUNCE_PITCH, Mode, _classify_full, _name_bounce_pitch_pair, _node
from ._state_space import _central_jacobian, _corner_dampers, _resolve_vehicle
from ._tables import (DISPLACEMENT_STEP, MODEL_TABLES, NEWTON_MAX_ITERATIONS, NEWTON_MAX_UPDATE,
                      NEWTON_TOLERANCE, RATE_STEP)

PLANAR_NAMES = ("v", "r")
TIRE_NAMES = ("y_tFL", "y_tFR", "y_tRL", "y_tRR")
UNITS = {"v": "m/s", "r": "rad/s"}
TIRE_STEP = 1e-5     # [m] finite-difference step of a tire deflection (a tenth of the body's:
                     # the tire spring is stiffer than the suspension)


@dataclass(frozen=True)
class HandlingLinearModel:
    """The handling model linearized about straight running (module docstring).

    Attributes
    ----------
    A : ndarray (20, 20)
        ``x_dot = A dx`` over :attr:`state_names`.
    state_names : tuple of str
        The full vehicle's coordinates and rates, ``v``, ``r``, the tire deflections.
    speed : float
        Forward speed ``V`` [m/s].
    coordinates : dict
        The steady body position at that speed, coordinate -> value [m, rad].
    residual : float
        Largest remaining rate of the kept states at the operating point.
    weights : dict
        Energy weight of each kept velocity-like state [kg, kg m^2, N/m] (module docstring).
    dampers : dict
        Per corner: the damper, its linear coefficient [N s/m] and how it was linearized.
    u_coupling : float
        Largest ``|d u_dot / d x|`` over the kept states relative to the largest entry of ``A``:
        the neglected coupling of the held speed (zero on a symmetric vehicle but for pitch
        terms; reported so that the claim can be checked).
    """

    A: np.ndarray
    state_names: tuple
    speed: float
    coordinates: dict
    residual: float
    weights: dict
    dampers: dict
    vehicle_name: str = ""
    preset: str = "exact"
    tire_damping: bool = True
    u_coupling: float = 0.0
    fd_error: float = field(default=0.0)

    @property
    def coordinate_names(self):
        return MODEL_TABLES["full"].coordinates

    def to_dict(self):
        return {"model": "handling", "speed_m_s": self.speed, "state_names": list(self.state_names),
                "A": self.A.tolist(), "operating_point": dict(self.coordinates),
                "residual": self.residual, "dampers": self.dampers,
                "u_coupling": self.u_coupling, "fd_error": self.fd_error}


def _kept_indices(module):
    """Indices in the handling model's 24 states of the 20 kept (module docstring)."""
    n_body = len(MODEL_TABLES["full"].coordinates)
    body_q = list(range(0, n_body))
    body_rates = list(range(module.X_QDOT, module.X_QDOT + n_body))
    planar = [module.X_QDOT + n_body + 1, module.X_QDOT + n_body + 2]      # v, r (u held)
    tires = list(range(module.X_TIRE, module.X_TIRE + 4))
    return body_q + body_rates + planar + tires


def linearize_handling(vehicle=None, *, speed, preset="exact", damper=None, zeta_c=None,
                       rho=None, tire_damping=True, velocity_amplitude=None):
    """Linearize the handling model about straight running at ``speed``.

    Parameters
    ----------
    vehicle : FullVehicle, optional
        With its handling data (default: the built-in full vehicle).
    speed : float
        Forward speed [m/s], > 0.
    preset, damper, zeta_c, rho, tire_damping, velocity_amplitude
        As :func:`rollplane.linear.linearize` (each strut damper is replaced by its linear
        equivalent, :func:`rollplane.linear.linear_damper`).

    Returns
    -------
    HandlingLinearModel
    """
    from ..models import fullcar
    from ..models import handling as module
    from ..vehicle import load_vehicle, require_handling_data

    if not (isinstance(speed, (int, float)) and not isinstance(speed, bool)
            and math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed: the handling model's modes need a forward speed > 0 m/s, "
                         f"got {speed!r}")
    vehicle = load_vehicle(model="full") if vehicle is None else vehicle
    if getattr(vehicle, "model", None) != "full":
        raise ValueError("model='handling': needs a full vehicle (model = \"full\"); the "
                         "half-car has no yaw or tire slip")
    require_handling_data(vehicle, "model='handling'")
    vehicle = _resolve_vehicle(vehicle, damper, zeta_c, rho)
    originals = _corner_dampers(vehicle)
    linear = {c: linear_damper(d, velocity_amplitude) for c, d in originals.items()}
    run = module.HandlingInput(speed_mode="hold")
    statics = module.static_equilibrium(vehicle)
    params = module.parameter_vector(vehicle, preset, run=run, speed=float(speed),
                                     tire_damping=tire_damping, dampers=tuple(linear.values()),
                                     statics=statics)
    road, table = module.input_tables(run=run, speed=float(speed), duration=1.0)
    work = np.zeros(module.WORK_SIZE)
    row = np.zeros(module.N_OUTPUTS)
    base = module.initial_state(None, speed=float(speed))
    kept = _kept_indices(module)
    n_body = len(MODEL_TABLES["full"].coordinates)

    def rates(x):
        x_dot = np.zeros(module.N_STATE)
        status = module.evaluate(0.0, np.ascontiguousarray(x, dtype=float), params, road, table,
                                 x_dot, work, row)
        if status != module.STATUS_OK or not np.all(np.isfinite(x_dot)):
            raise ValueError(f"the handling model cannot be evaluated at speed {speed:g} m/s "
                             f"near straight running (status {status})")
        return x_dot

    # Newton on the body coordinates: q_ddot(q) = 0 at u = V, every other rate zero
    def accelerations(q):
        x = base.copy()
        x[:n_body] = q
        return rates(x)[module.X_QDOT:module.X_QDOT + n_body]

    q = np.zeros(n_body)
    for _ in range(NEWTON_MAX_ITERATIONS):
        jacobian, _ = _central_jacobian(accelerations, q, (DISPLACEMENT_STEP,) * n_body)
        update = np.linalg.solve(jacobian, -accelerations(q))
        largest = float(np.max(np.abs(update)))
        if largest > NEWTON_MAX_UPDATE:
            update *= NEWTON_MAX_UPDATE / largest
        q = q + update
        if largest < NEWTON_TOLERANCE:
            break
    else:
        raise ValueError(f"no steady straight running found at {speed:g} m/s (Newton did not "
                         "converge)")
    x_op = base.copy()
    x_op[:n_body] = q

    def reduced(z):
        x = x_op.copy()
        x[kept] = z
        return rates(x)

    steps = ((DISPLACEMENT_STEP,) * n_body + (RATE_STEP,) * (n_body + 2) + (TIRE_STEP,) * 4)
    jacobian, error = _central_jacobian(reduced, x_op[kept], steps)
    A = jacobian[kept]
    A[:n_body] = 0.0                          # the kinematic rows are exact: dq/dt = q_dot
    A[:n_body, n_body:2 * n_body] = np.eye(n_body)
    scale = float(np.max(np.abs(A))) or 1.0
    u_row = module.X_QDOT + n_body
    mass, _, _ = fullcar.system_matrices(vehicle, preset, np.concatenate((q, np.zeros(n_body))),
                                         p=params[:fullcar.N_PARAMS])
    body = MODEL_TABLES["full"].coordinates
    weights = {name: float(mass[i, i]) for i, name in enumerate(body)}
    weights["v"] = float(vehicle.total_mass)
    weights["r"] = float(module.whole_vehicle_yaw_inertia(vehicle))
    for k, (axle, side) in enumerate(((a, s) for a in vehicle.axles
                                      for s in ("left", "right"))):
        weights[TIRE_NAMES[k]] = float(axle.corner(side).tire.lateral_stiffness)
    state_names = (body + tuple(f"{n}_dot" for n in body) + PLANAR_NAMES + TIRE_NAMES)
    dampers = {c: {"damper": originals[c].label, "kind": originals[c].kind,
                   "linear_coefficient_N_s_m": float(linear[c].origin_slopes()[0]),
                   "method": ("linear" if linear[c] is originals[c] else "energy-equivalent"
                              if velocity_amplitude is None
                              else f"describing function at {velocity_amplitude:g} m/s")}
               for c in originals}
    return HandlingLinearModel(
        A=A, state_names=state_names, speed=float(speed),
        coordinates={n: float(v) for n, v in zip(body, q)},
        residual=float(np.max(np.abs(rates(x_op)[kept][n_body:]))), weights=weights,
        dampers=dampers, vehicle_name=vehicle.name, preset=preset,
        tire_damping=bool(tire_damping),
        u_coupling=float(np.max(np.abs(jacobian[u_row]))) / scale,
        fd_error=float(np.max(error[kept])) / scale)


def handling_modes(system=None, *, speed=None, **options):
    """The modes of the handling model about straight running (module docstring).

    Parameters
    ----------
    system : HandlingLinearModel or FullVehicle, optional
        A linearized handling model, or a vehicle to linearize at ``speed`` [m/s] with
        ``options`` (those of :func:`linearize_handling`).

    Returns
    -------
    list of Mode
        Sorted by natural frequency. The shape holds the body's coordinates [m, rad], ``v``
        [m/s], ``r`` [rad/s] and the tire deflections [m], per unit of the coordinate holding
        the largest energy share; the shares are over the body's rates, ``v``, ``r`` and the
        tire springs (module docstring).
    """
    if isinstance(system, HandlingLinearModel):
        if options or speed is not None:
            raise ValueError("speed and the options of linearize_handling() do not apply to an "
                             "already linearized model")
        model = system
    else:
        if speed is None:
            raise ValueError("speed: model='handling' needs the forward speed [m/s] of its "
                             "straight running")
        model = linearize_handling(system, speed=speed, **options)
    n_body = len(model.coordinate_names)
    names = model.coordinate_names + PLANAR_NAMES + TIRE_NAMES
    weights = np.array([model.weights[n] for n in names])
    table = MODEL_TABLES["full"]
    eigenvalues, vectors = np.linalg.eig(model.A)
    scale = float(np.max(np.abs(eigenvalues))) or 1.0
    entries = []
    for k, value in enumerate(eigenvalues):
        if value.imag < -1e-9 * scale:
            continue                                   # the conjugate of a listed one
        vector = vectors[:, k]
        # energy-carrying parts: body rates, v, r (velocities), tire deflections (springs)
        parts = np.concatenate((vector[n_body:2 * n_body], vector[2 * n_body:]))
        energy = weights * np.abs(parts) ** 2
        shape = np.concatenate((vector[:n_body], vector[2 * n_body:]))   # positions, v, r, y_t
        groups = {"body": float(np.sum(energy[:n_body])),
                  "planar": float(np.sum(energy[n_body:n_body + 2])),
                  "tire": float(np.sum(energy[n_body + 2:]))}
        group = max(groups, key=groups.get)
        entries.append((value, parts, energy, group, shape))
    found = []
    real = {"body": [], "planar": []}
    for value, parts, energy, group, shape in entries:
        oscillatory = value.imag > 1e-9 * scale
        if group == "tire" and not oscillatory:
            tire = energy[n_body + 2:]
            axle = "front" if tire[0] + tire[1] >= tire[2] + tire[3] else "rear"
            found.append(_mode(f"tire_lag_{axle}", value.real, None, shape, energy, names,
                               "first_order"))
        elif oscillatory:
            found.append(_mode(_name(group, parts, weights, n_body, table), value, None, shape,
                               energy, names, "oscillatory"))
        else:
            real.setdefault(group, []).append((value.real, parts, energy, shape))
    for group, roots in real.items():
        roots.sort(key=lambda item: -item[0])          # slowest first
        for first, second in zip(roots[0::2], roots[1::2]):
            slow, fast = (first, second) if abs(first[0]) <= abs(second[0]) else (second, first)
            found.append(_mode(_name(group, slow[1], weights, n_body, table), slow[0], fast[0],
                               slow[3], slow[2], names, "overdamped"))
    found.sort(key=lambda mode: mode.natural_frequency)
    found = _name_bounce_pitch_pair(found)
    seen, named = {}, []
    for mode in found:
        seen[mode.name] = seen.get(mode.name, 0) + 1
        if seen[mode.name] > 1:
            mode = dataclasses.replace(mode, name=f"{mode.name}_{seen[mode.name]}")
        named.append(mode)
    return named


def _name(group, parts, weights, n_body, table):
    if group == "planar":
        return "yaw_sideslip"
    return _classify_full(parts[:n_body], weights[:n_body], table)


def _mode(name, value, second_real, shape, energy, names, kind):
    dominant = int(np.argmax(energy))
    normalized = shape / shape[dominant]
    share = energy / float(np.sum(energy))
    if kind == "oscillatory":
        magnitude = abs(value)
        natural, zeta = magnitude / (2 * math.pi), -value.real / magnitude
        damped, eigenvalue = abs(value.imag) / (2 * math.pi), complex(value)
    elif kind == "overdamped":
        product = float(value) * float(second_real)
        natural = math.sqrt(abs(product)) / (2 * math.pi)
        zeta = -(float(value) + float(second_real)) / (2 * math.sqrt(abs(product)))
        damped, eigenvalue = 0.0, complex(float(value))
    else:                                              # a first-order lag
        natural, zeta, damped, eigenvalue = abs(value) / (2 * math.pi), 1.0, 0.0, complex(value)
    node = None
    if name in BOUNCE_PITCH:
        node = _node(normalized[:len(MODEL_TABLES["full"].coordinates)], MODEL_TABLES["full"])
    return Mode(name=name, eigenvalue=eigenvalue, natural_frequency=float(natural),
                damping_ratio=float(zeta), damped_frequency=float(damped),
                shape={n: complex(v) for n, v in zip(names, normalized)},
                energy_share={n: float(v) for n, v in zip(names, share)}, kind=kind,
                node_x_m=node)
