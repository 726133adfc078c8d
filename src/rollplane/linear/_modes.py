"""Modes of a linear model: eigenvalues, names by kinetic-energy share, shapes, the bounce-pitch
nodes of a full vehicle (FULLCAR.md 7.5)."""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ._state_space import _as_linear_model
from ._tables import (_PHI_S, _Z_S, _Z_UL, _Z_UR, MODEL_TABLES, PHASE_PATTERN_SHARE,
                      coordinate_unit)

# --- modes -------------------------------------------------------------------------------------

# the bounce-pitch pair of a full vehicle: the modes whose node (centre of oscillation) is given
BOUNCE_PITCH = ("heave", "pitch")


@dataclass(frozen=True)
class Mode:
    """One mode of the linear model.

    Attributes
    ----------
    name : str
        Half-car: ``heave``, ``roll``, ``hop_in_phase``, ``hop_anti_phase`` (symmetric vehicle) or
        ``hop_L`` / ``hop_R`` (one wheel dominates). Full vehicle: ``heave``, ``pitch``, ``roll``,
        ``hop_front_in_phase``, ``hop_front_anti_phase``, ``hop_rear_in_phase``,
        ``hop_rear_anti_phase`` (or ``hop_FL`` ... ``hop_RR`` when one wheel dominates).
    eigenvalue : complex
        ``lambda`` [1/s] (the one with positive imaginary part; for an overdamped mode the slower
        of its two real eigenvalues, whose eigenvector gives the shape and the name).
    natural_frequency : float
        ``f_n = |lambda| / (2 pi)`` [Hz] (overdamped: ``sqrt(lambda_1 lambda_2) / (2 pi)``).
    damping_ratio : float
        ``zeta = -Re(lambda) / |lambda|`` [-] (overdamped: ``-(l1 + l2) / (2 sqrt(l1 l2))``).
    damped_frequency : float
        ``f_d = |Im(lambda)| / (2 pi)`` [Hz] (0 when overdamped).
    shape : dict
        Coordinate name -> complex amplitude, scaled so that the dominant coordinate (largest
        kinetic-energy share) is 1 with zero phase; in m for ``z_s`` and the wheels ``z_u...``
        and rad for ``phi_s`` (and ``theta_s``) per unit of the dominant coordinate.
    energy_share : dict
        Coordinate name -> share of the modal kinetic energy ``M_ii |v_i|^2 / sum_j M_jj |v_j|^2``.
    kind : str
        ``oscillatory`` or ``overdamped``.
    node_x_m : float or None
        Full vehicle, ``heave`` and ``pitch`` (the bounce-pitch pair, FULLCAR.md 7.5): the node or
        centre of oscillation, the station ``x`` [m, forward from the CG] where the body's vertical
        motion ``z(x) = z_s - x theta_s`` vanishes, ``x = Re(z_s / theta_s)`` (the least-squares
        node when damping makes the ratio complex); the quantity of Olley's flat-ride rules.
        None for the other modes, the half-car's, and a mode without pitch (node at infinity).
    """

    name: str
    eigenvalue: complex
    natural_frequency: float
    damping_ratio: float
    damped_frequency: float
    shape: dict
    energy_share: dict
    kind: str = "oscillatory"
    node_x_m: float | None = None

    def to_dict(self):
        """JSON-ready: ``name``, ``f_n_Hz``, ``zeta``, ``f_damped_Hz``, ``shape``, ...,
        ``node_x_m``."""
        return {
            "name": self.name, "f_n_Hz": self.natural_frequency, "zeta": self.damping_ratio,
            "f_damped_Hz": self.damped_frequency, "kind": self.kind,
            "eigenvalue": {"real": self.eigenvalue.real, "imag": self.eigenvalue.imag},
            "shape": {name: {"amplitude": abs(v),
                             "phase_deg": math.degrees(math.atan2(v.imag, v.real)),
                             "unit": coordinate_unit(name)} for name, v in self.shape.items()},
            "energy_share": dict(self.energy_share),
            "node_x_m": self.node_x_m,
        }


def modes(system=None, **options):
    """Modes of the linearized model: natural frequency, damping ratio, name and shape.

    Parameters
    ----------
    system : LinearModel or Vehicle or FullVehicle, optional
        A linear model, or a vehicle (default: the built-in half-car) to linearize with
        ``options`` (those of :func:`linearize`, e.g. ``preset``, ``damper``, ``a_y``).

    model : {"handling"}, optional
        ``model="handling"`` with ``speed=V`` [m/s]: the modes of the handling model of a full
        vehicle about straight running at ``V`` (:func:`rollplane.linear.handling_modes`: the
        yaw/sideslip pair, the tire lags and the body modes).

    Returns
    -------
    list of Mode
        Sorted by natural frequency.

    Notes
    -----
    Each eigenvector's coordinate part ``v`` is weighted by the diagonal of the mass matrix at the
    operating point (kinetic-energy shares). A mode is a body mode when the body coordinates hold
    most of its energy, otherwise a wheel mode.

    Half-car: a body mode is ``heave`` if ``z_s`` dominates, else ``roll``; a wheel mode is
    ``hop_in_phase`` / ``hop_anti_phase`` when the in-phase ``(z_uL + z_uR)`` or anti-phase
    ``(z_uL - z_uR)`` pattern carries at least :data:`PHASE_PATTERN_SHARE` of the wheels' energy,
    else ``hop_L`` / ``hop_R`` by the dominant wheel.

    Full vehicle (FULLCAR.md 7.5): a body mode is ``roll`` if ``phi_s`` holds more energy than
    ``z_s`` and ``theta_s`` together, else ``heave`` or ``pitch`` by which of ``z_s`` and
    ``theta_s`` dominates (of two bounce-pitch modes with the same name, the one with the larger
    ``z_s`` share is ``heave``); both get :attr:`Mode.node_x_m`. A wheel mode belongs to the axle
    whose wheels hold more of its energy and is ``hop_<axle>_in_phase`` / ``_anti_phase`` by the
    same pattern rule on that axle's wheels, else ``hop_<corner>``. A repeated name gets a suffix
    ``_2``.
    """
    if options.get("model") == "handling":
        from ._handling import handling_modes

        return handling_modes(system, **{k: v for k, v in options.items() if k != "model"})
    if "model" in options:
        raise ValueError(f"model: only 'handling' is chosen here (the vehicle's own model runs "
                         f"without it), got {options['model']!r}")
    linear_model = _as_linear_model(system, options)
    table = linear_model.table
    eigenvalues, vectors = np.linalg.eig(linear_model.A)
    n_q = len(table.coordinates)
    weights = np.real(np.diag(linear_model.mass_matrix))
    scale = float(np.max(np.abs(eigenvalues))) or 1.0
    oscillatory, real = [], []
    for k, value in enumerate(eigenvalues):
        if value.imag > 1e-9 * scale:
            oscillatory.append((value, vectors[:n_q, k]))
        elif abs(value.imag) <= 1e-9 * scale:
            real.append((value.real, np.real(vectors[:n_q, k])))
    found = []
    for value, shape in oscillatory:
        found.append(_make_mode(value, None, shape, weights, table))
    # overdamped modes: real eigenvalues come in pairs (complex ones in conjugate pairs); pair
    # those whose vectors have the closest mirror symmetry (exact on a symmetric vehicle: the
    # slow and fast root of one symmetric or antisymmetric motion)
    real.sort(key=lambda item: (_mirror_symmetry(item[1], weights, table), -item[0]))
    for first, second in zip(real[0::2], real[1::2]):
        slow, fast = (first, second) if abs(first[0]) <= abs(second[0]) else (second, first)
        found.append(_make_mode(slow[0], fast[0], slow[1], weights, table))
    found.sort(key=lambda mode: mode.natural_frequency)
    if table.name == "full":
        found = _name_bounce_pitch_pair(found)
    seen = {}
    named = []
    for mode in found:
        count = seen.get(mode.name, 0) + 1
        seen[mode.name] = count
        if count > 1:
            mode = dataclasses.replace(mode, name=f"{mode.name}_{count}")
        named.append(mode)
    return named


def _energy(shape, weights):
    return weights * np.abs(shape) ** 2


def _mirror_symmetry(shape, weights, table=None):
    """Share of a mode's (mass-weighted) motion that is mirror symmetric (y -> -y): 1 for heave-
    like, 0 for roll-like motion."""
    table = table or MODEL_TABLES["half"]
    scaled = np.sqrt(weights) * shape
    image = np.empty_like(scaled)
    for i, (j, sign) in enumerate(table.mirror):
        image[i] = sign * scaled[j] if sign < 0 else scaled[j]
    symmetric = float(np.sum(np.abs(scaled + image) ** 2))
    antisymmetric = float(np.sum(np.abs(scaled - image) ** 2))
    return symmetric / (symmetric + antisymmetric)


def _phase_pattern(shape, weights, left, right):
    """``in_phase``, ``anti_phase`` or None: the pattern of two wheels' (mass-weighted) motion
    that carries at least :data:`PHASE_PATTERN_SHARE` of their energy."""
    a = math.sqrt(weights[left]) * shape[left]
    b = math.sqrt(weights[right]) * shape[right]
    in_phase = abs(a + b) ** 2
    anti_phase = abs(a - b) ** 2
    share = in_phase / (in_phase + anti_phase)
    if share >= PHASE_PATTERN_SHARE:
        return "in_phase"
    if share <= 1.0 - PHASE_PATTERN_SHARE:
        return "anti_phase"
    return None


def _classify(shape, weights):
    """Mode name from a half-car coordinate-space eigenvector (see :func:`modes`)."""
    energy = _energy(shape, weights)
    if energy[_Z_S] + energy[_PHI_S] >= energy[_Z_UL] + energy[_Z_UR]:
        return "heave" if energy[_Z_S] >= energy[_PHI_S] else "roll"
    pattern = _phase_pattern(shape, weights, _Z_UL, _Z_UR)
    if pattern is not None:
        return f"hop_{pattern}"
    return "hop_L" if energy[_Z_UL] >= energy[_Z_UR] else "hop_R"


def _classify_full(shape, weights, table):
    """Mode name from a full-vehicle coordinate-space eigenvector (see :func:`modes`)."""
    energy = _energy(shape, weights)
    index = {name: i for i, name in enumerate(table.coordinates)}
    z_s, theta_s, phi_s = (energy[index[name]] for name in ("z_s", "theta_s", "phi_s"))
    wheels = {c: index[f"z_u{c}"] for c in table.corners}
    if z_s + theta_s + phi_s >= sum(energy[i] for i in wheels.values()):
        if phi_s >= z_s + theta_s:
            return "roll"
        return "heave" if z_s >= theta_s else "pitch"
    axle, (left, right) = max(table.axles.items(),
                              key=lambda item: energy[wheels[item[1][0]]]
                              + energy[wheels[item[1][1]]])
    pattern = _phase_pattern(shape, weights, wheels[left], wheels[right])
    if pattern is not None:
        return f"hop_{axle}_{pattern}"
    return f"hop_{left if energy[wheels[left]] >= energy[wheels[right]] else right}"


def _node(shape, table):
    """The node ``x = Re(z_s / theta_s)`` [m] of a bounce-pitch mode (None without pitch)."""
    z_s = shape[table.coordinates.index("z_s")]
    theta_s = shape[table.coordinates.index("theta_s")]
    if abs(theta_s) <= 1e-12 * abs(z_s):
        return None
    return float((z_s / theta_s).real)


def _name_bounce_pitch_pair(found):
    """Two bounce-pitch modes with the same name: the one with the larger ``z_s`` share of the
    body's heave-pitch energy is ``heave``, the other ``pitch``."""
    pair = [mode for mode in found if mode.name in BOUNCE_PITCH]
    if len(pair) != 2 or pair[0].name != pair[1].name:
        return found

    def heave_share(mode):
        z_s, theta_s = mode.energy_share["z_s"], mode.energy_share["theta_s"]
        return z_s / (z_s + theta_s)

    heave = max(pair, key=heave_share)
    return [dataclasses.replace(mode, name="heave" if mode is heave else "pitch")
            if mode in pair else mode for mode in found]


def _make_mode(value, second_real, shape, weights, table=None):
    table = table or MODEL_TABLES["half"]
    energy = _energy(shape, weights)
    dominant = int(np.argmax(energy))
    normalized = shape / shape[dominant]
    share = energy / float(np.sum(energy))
    if second_real is None:
        magnitude = abs(value)
        natural = magnitude / (2.0 * math.pi)
        zeta = -value.real / magnitude
        damped = abs(value.imag) / (2.0 * math.pi)
        eigenvalue, kind = complex(value), "oscillatory"
    else:
        first, other = float(np.real(value)), float(second_real)
        product = first * other
        natural = math.sqrt(abs(product)) / (2.0 * math.pi)
        zeta = -(first + other) / (2.0 * math.sqrt(abs(product)))
        damped = 0.0
        eigenvalue, kind = complex(first), "overdamped"
    if table.name == "half":
        name, node = _classify(shape, weights), None
    else:
        name = _classify_full(shape, weights, table)
        node = _node(normalized, table) if name in BOUNCE_PITCH else None
    return Mode(name=name, eigenvalue=eigenvalue,
                natural_frequency=float(natural), damping_ratio=float(zeta),
                damped_frequency=float(damped),
                shape={n: complex(v) for n, v in zip(table.coordinates, normalized)},
                energy_share={n: float(v) for n, v in zip(table.coordinates, share)}, kind=kind,
                node_x_m=node)
