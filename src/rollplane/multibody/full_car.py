"""The full vehicle (FULLCAR.md) as an Exudyn multibody system: two axles on one sprung mass.

FULLCAR.md 1-2 idealizes the body's pitch: each axle's linkage stays in its transverse plane, the
plane translates vertically with the body (axle heave ``z_a = z_s - x_a sin(theta_s)``) and rolls
with it, but does not tilt, and the body does not move longitudinally. A free 3D body with 3D
linkages would be a different model, so the multibody system realizes exactly this idealization:

- the sprung mass is one node with the coordinates ``(y_G, z_G, roll, pitch)`` and the constant mass
  matrix ``diag(m_s, m_s, I_x, I_y)`` (``ObjectGenericODE2``; with the CG at ``x = 0`` the kinetic
  energy of FULLCAR.md 3 has no coupling terms), gravity and ``m_s a_y(t)`` as coordinate loads;
- each axle has a massless planar axle frame (``NodeRigidBody2D`` at the axle's roll centre,
  ``ObjectRigidBody2D`` with no mass) tied to the sprung node by a nonlinear coordinate constraint
  (``ObjectConnectorCoordinateVector`` with user functions): the frame's roll centre stays on its
  vertical line, its angle is the body's roll, its height is the body's roll-axis height at
  ``x = 0`` minus ``x_a sin(theta_s)``; the front constraint also holds the roll axis at ``x = 0``
  on its vertical line (the guide of the half-car);
- on each frame, :func:`rollplane.multibody.exudyn_model.add_axle` builds the axle's corners,
  arms and force element unchanged.

Statics: the lever rule of FULLCAR.md 3 gives each axle its share of the sprung weight (``b/L``
front, ``a/L`` rear); each axle's preloads then follow as for the half-car
(:func:`~rollplane.multibody.exudyn_model.static_preloads` with that share).

The full vehicle's data classes are being written in parallel; this module takes each axle as a
half-car :class:`~rollplane.vehicle.Vehicle` (corners, anti-roll bar, roll centre, gravity) plus
the body's data, which is what a full-vehicle file holds per axle.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from .exudyn_model import (SIDES, _sub, add_axle, console_output, corner_data, import_exudyn,
                           lateral_function, quiet_settings, rigid_body_2d, roll_centre,
                           static_preloads)

AXLES = ("front", "rear")
CORNER_NAMES = {"front": ("FL", "FR"), "rear": ("RL", "RR")}


@dataclass(frozen=True)
class Body:
    """The sprung mass of the full vehicle (FULLCAR.md 4).

    Attributes
    ----------
    mass : float           ``m_s`` [kg]
    roll_inertia : float   ``I_x`` about the CG [kg m^2]
    pitch_inertia : float  ``I_y`` about the CG [kg m^2]
    cg : tuple             ``G0`` ``(y, z)`` [m]
    a, b : float           CG to front axle, CG to rear axle [m]
    """

    mass: float
    roll_inertia: float
    pitch_inertia: float
    cg: tuple
    a: float
    b: float

    @property
    def stations(self):
        """Longitudinal station ``x_a`` of each axle, forward positive [m]."""
        return {"front": self.a, "rear": -self.b}

    @property
    def shares(self):
        """Share of the sprung weight on each axle (lever rule) [-]."""
        wheelbase = self.a + self.b
        return {"front": self.b / wheelbase, "rear": self.a / wheelbase}


def axle_corners(axle_vehicle, share, body):
    """The two corners of an axle with their preloads for the axle's share of the sprung weight."""
    sprung = dataclasses.replace(axle_vehicle.sprung, mass=body.mass * share, cg=tuple(body.cg))
    carrier = dataclasses.replace(axle_vehicle, sprung=sprung)
    return static_preloads(carrier, tuple(corner_data(axle_vehicle, side) for side in SIDES))


def roll_axis_point(body, centres):
    """The roll axis at the CG station ``x = 0`` (through both axles' roll centres) [m]."""
    wheelbase = body.a + body.b
    return tuple((body.b * centres["front"][i] + body.a * centres["rear"][i]) / wheelbase
                 for i in range(2))


class _FrameConstraint:
    """Constraint of one axle frame on the sprung node (user functions of Exudyn's
    ``ObjectConnectorCoordinateVector``); ``q`` = sprung ``(y, z, roll, pitch)`` + frame
    ``(x, y, angle)`` coordinates (Exudyn passes them with their reference values, which are
    subtracted); Exudyn's angles are minus rollplane's."""

    def __init__(self, offset, station, guide, reference):
        self.reference = np.asarray(reference, dtype=float)   # Exudyn passes total coordinates
        self.dx, self.dz = offset      # roll-axis point at x = 0 minus the CG, at design [m]
        self.station = station         # x_a [m]
        self.guide = guide             # also hold the roll axis laterally (one frame does)
        self.n = 4 if guide else 3

    def values(self, q):
        c, s = math.cos(q[2]), math.sin(q[2])
        # pitch positive nose down lowers the front (x_a > 0): z_a = z_s - x_a sin(theta)
        # (Exudyn's pitch coordinate is rollplane's theta_s, no sign change: it is not an
        # angle of the plane)
        axis_z = q[1] + s * self.dx + c * self.dz - self.dz
        out = [q[4], q[6] - q[2], q[5] - axis_z + self.station * math.sin(q[3])]
        if self.guide:
            out.append(q[0] + c * self.dx - s * self.dz - self.dx)
        return out

    def jacobian(self, q):
        c, s = math.cos(q[2]), math.sin(q[2])
        rows = [[0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
                [0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0],
                [0.0, -1.0, -(c * self.dx - s * self.dz), self.station * math.cos(q[3]),
                 0.0, 1.0, 0.0]]
        if self.guide:
            rows.append([1.0, 0.0, -s * self.dx - c * self.dz, 0.0, 0.0, 0.0, 0.0])
        return np.array(rows)

    def constraint(self, mbs, t, item, q, q_t, velocity_level):
        q = np.asarray(q) - self.reference
        if velocity_level:
            return self.jacobian(q) @ np.asarray(q_t)
        return self.values(q)

    def constraint_jacobian(self, mbs, t, item, q, q_t, velocity_level):
        return self.jacobian(np.asarray(q) - self.reference)


@dataclass
class FullCar:
    """An assembled Exudyn full vehicle (:func:`build_full_car`)."""

    system_container: object
    mbs: object
    body_node: int
    body: Body
    axis_point: tuple
    frames: dict
    centres: dict
    axles: dict
    holds: tuple = ()


def build_full_car(body, axles, *, roads=None, lateral=None, longitudinal=None, corners=None):
    """Build the full vehicle in Exudyn.

    Parameters
    ----------
    body : Body
    axles : dict
        ``{"front": Vehicle, "rear": Vehicle}``: each axle as a half-car vehicle (its corners,
        dampers, anti-roll bar, roll centre and gravity; its sprung data is not used).
    roads : dict, optional
        ``{"FL": callable, ...}``: road elevation and rate ``t -> (z_0 [m], z_0_dot [m/s])`` per
        corner (missing corners: flat road).
    lateral : input object, optional
        Lateral acceleration (a ``RoundedStep`` or ``LateralProfile``).
    longitudinal : callable, optional
        Longitudinal acceleration ``t -> a_x [m/s^2]`` (:func:`longitudinal_function`): the
        inertial load ``-m_s a_x`` at ``G`` on a body that cannot move longitudinally, reacted at
        the ground (FULLCAR.md 5), is the couple ``-m_s a_x z_G`` on the pitch coordinate, with
        ``z_G`` the CG's current height (from the body node).
    corners : dict, optional
        ``{"front": (CornerData, CornerData), ...}`` with preloads (default: :func:`axle_corners`).

    Returns
    -------
    FullCar
    """
    exu = import_exudyn()
    from exudyn.itemInterface import (LoadCoordinate, MarkerNodeCoordinate,
                                      MarkerNodeCoordinates, NodeGenericODE2, NodeRigidBody2D,
                                      ObjectConnectorCoordinateVector, ObjectGenericODE2)

    g = axles["front"].gravity
    roads = roads or {}
    corners = corners or {axle: axle_corners(axles[axle], body.shares[axle], body)
                          for axle in AXLES}
    centres = {axle: roll_centre(axles[axle]) for axle in AXLES}
    axis = roll_axis_point(body, centres)
    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()
    cg = tuple(body.cg)
    body_node = mbs.AddNode(NodeGenericODE2(referenceCoordinates=[cg[0], cg[1], 0.0, 0.0],
                                            initialCoordinates=[0.0] * 4,
                                            initialCoordinates_t=[0.0] * 4,
                                            numberOfODE2Coordinates=4))
    body_mass = np.diag([body.mass, body.mass, body.roll_inertia, body.pitch_inertia])
    if longitudinal is None:
        mbs.AddObject(ObjectGenericODE2(nodeNumbers=[body_node], massMatrix=body_mass))
    else:
        mbs.AddObject(ObjectGenericODE2(nodeNumbers=[body_node], massMatrix=body_mass,
                                        forceUserFunction=_PitchCouple(body.mass, cg[1],
                                                                       longitudinal)))
    weight_marker = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=body_node, coordinate=1))
    mbs.AddLoad(LoadCoordinate(markerNumber=weight_marker, load=-body.mass * g))
    a_y = lateral_function(lateral)
    lateral_marker = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=body_node, coordinate=0))
    mbs.AddLoad(LoadCoordinate(markerNumber=lateral_marker, load=0.0,
                               loadUserFunction=lambda mbs_, t, load: body.mass * a_y(t)))
    body_coordinates = mbs.AddMarker(MarkerNodeCoordinates(nodeNumber=body_node))
    frames, built, constraints = {}, {}, []
    for axle in AXLES:
        rc = centres[axle]
        node = mbs.AddNode(NodeRigidBody2D(referenceCoordinates=[rc[0], rc[1], 0.0]))
        frame = mbs.AddObject(rigid_body_2d(node, 0.0, 0.0))   # massless: set by its constraint
        law = _FrameConstraint(_sub(axis, cg), body.stations[axle], guide=axle == "front",
                               reference=[cg[0], cg[1], 0.0, 0.0, rc[0], rc[1], 0.0])
        constraints.append(law)
        frame_coordinates = mbs.AddMarker(MarkerNodeCoordinates(nodeNumber=node))
        mbs.AddObject(ObjectConnectorCoordinateVector(
            markerNumbers=[body_coordinates, frame_coordinates],
            scalingMarker0=np.zeros((law.n, 1)), constraintUserFunction=law.constraint,
            jacobianUserFunction=law.constraint_jacobian))
        names = CORNER_NAMES[axle]
        axle_roads = tuple(roads.get(name, _flat_road) for name in names)
        vehicle = axles[axle]
        built[axle] = add_axle(mbs, node, frame, rc, corners[axle],
                               vehicle.anti_roll_bar.stiffness, vehicle.anti_roll_bar.lever_length,
                               axle_roads, g)
        frames[axle] = node
    mbs.variables["rollplane_frame_constraints"] = constraints   # keep the user functions alive
    mbs.Assemble()
    return FullCar(system_container, mbs, body_node, body, axis, frames, centres, built)


class _PitchCouple:
    """Force user function of the body node: the couple ``-m_s a_x(t) z_G`` on the pitch
    coordinate (the horizontal inertial load at ``G``, height ``z_G`` = reference + displacement,
    and its reaction at the ground, z = 0; positive pitches the nose down)."""

    def __init__(self, mass, cg_height, a_x):
        self.mass, self.cg_height, self.a_x = mass, cg_height, a_x

    def __call__(self, mbs, t, item, q, q_t):
        return [0.0, 0.0, 0.0, -self.mass * self.a_x(t) * (self.cg_height + q[1])]


def longitudinal_function(longitudinal):
    """Callable ``t -> a_x [m/s^2]`` for a longitudinal input object (None: zero): a
    ``LongitudinalStep`` (Eq. 20's form) or the ``a_x`` channel of an ``AccelerationProfile``."""
    from ..inputs import AccelerationProfile, LongitudinalStep, rounded_step, series_value

    if longitudinal is None:
        return lambda t: 0.0
    if isinstance(longitudinal, LongitudinalStep):
        return lambda t: rounded_step(t, longitudinal.a_max, longitudinal.sigma)
    if isinstance(longitudinal, AccelerationProfile) and longitudinal.a_x is not None:
        table = longitudinal.table()
        t0 = float(table[0, 0])
        dt = float(table[0, 1] - table[0, 0])
        values = np.ascontiguousarray(table[2])
        return lambda t: series_value(t, t0, dt, values)
    raise TypeError("longitudinal must be a LongitudinalStep or an AccelerationProfile with a_x, "
                    f"got {type(longitudinal).__name__}")


def _flat_road(t):
    return 0.0, 0.0


def simulate_full_multibody(body, axles, *, roads=None, lateral=None, duration=3.0,
                            output_rate=1000.0, step=1e-4):
    """Integrate the Exudyn full vehicle from static equilibrium; a table of its motions.

    Parameters
    ----------
    body, axles, roads, lateral
        As for :func:`build_full_car`.
    duration : float
        Simulated time [s].
    output_rate : float
        Output samples per second [Hz]; ``step`` [s] must divide its period.
    step : float
        Fixed step of the generalized-alpha integrator [s].

    Returns
    -------
    pandas.DataFrame
        ``t`` [s], ``z_s`` [m] (roll axis at the CG station), ``theta_s`` [rad] (pitch, nose down
        positive), ``phi_s`` [rad] (roll), ``roll_deg`` [deg], and per corner ``k`` in FL, FR, RL,
        RR: ``z_u<k>``, ``y_u<k>`` [m], ``camber_<k>_deg`` [deg] (SAE), ``dl_<k>`` [m],
        ``F_t<k>`` [N], ``contact_<k>`` [-]. ``attrs`` hold the status, message and statics.
    """
    import pandas as pd

    exu = import_exudyn()
    from exudyn.itemInterface import SensorNode

    car = build_full_car(body, axles, roads=roads, lateral=lateral)
    mbs = car.mbs
    period = 1.0 / output_rate
    if abs(period / step - round(period / step)) > 1e-6:
        raise ValueError(f"step ({step:g} s) must divide the output period ({period:g} s)")
    n_samples = int(math.floor(duration * output_rate + 1e-9)) + 1
    # the body, then per axle its frame and spindles: each axle's 9 coordinates in the order of
    # its force element
    nodes = [car.body_node] + [n for axle in AXLES
                               for n in (car.frames[axle], *car.axles[axle].spindle_nodes)]
    sensors = [mbs.AddSensor(SensorNode(nodeNumber=node, storeInternal=True, writeToFile=False,
                                        outputVariableType=kind))
               for kind in (exu.OutputVariableType.Coordinates,
                            exu.OutputVariableType.Coordinates_t) for node in nodes]
    mbs.Assemble()
    settings = exu.SimulationSettings()
    integration = settings.timeIntegration
    integration.numberOfSteps = max(1, int(round((n_samples - 1) * period / step)))
    integration.endTime = max((n_samples - 1) * period, step)
    integration.verboseMode = 0
    integration.adaptiveStep = False
    integration.newton.useModifiedNewton = True
    integration.newton.relativeTolerance = 1e-10
    integration.newton.absoluteTolerance = 1e-10
    integration.generalizedAlpha.spectralRadius = 0.9
    quiet_settings(settings, sensor_period=period)
    console_output(exu, False)
    try:
        ok = mbs.SolveDynamic(settings, solverType=exu.DynamicSolverType.GeneralizedAlpha)
        message = "ok" if ok else "Exudyn's solver did not complete"
    except Exception as exc:   # Exudyn raises plain errors from C++
        ok, message = False, f"Exudyn's solver stopped: {str(exc).strip()[:200]}"
    finally:
        console_output(exu, True)
    data = [np.asarray(mbs.GetSensorStoredData(s)) for s in sensors]
    if any(block.ndim != 2 or block.shape[0] == 0 for block in data):
        raise RuntimeError(f"the full-vehicle multibody run stopped at the start: {message}")
    n = min(min(block.shape[0] for block in data), n_samples)
    half = len(nodes)
    q = np.hstack([block[:n, 1:] for block in data[:half]])
    qd = np.hstack([block[:n, 1:] for block in data[half:]])
    if not np.all(np.isfinite(q)):
        raise RuntimeError("the full-vehicle multibody run diverged")
    t = data[0][:n, 0]
    dx, dz = _sub(car.axis_point, body.cg)
    roll = q[:, 2]
    frame = {"t": t,
             "z_s": q[:, 1] + np.sin(roll) * dx + np.cos(roll) * dz - dz,
             "theta_s": q[:, 3], "phi_s": -roll, "roll_deg": np.degrees(-roll)}
    column = 4
    for axle in AXLES:
        block = slice(column, column + 9)
        for k, name in enumerate(CORNER_NAMES[axle]):
            b = column + 3 * (1 + k)
            frame[f"z_u{name}"] = q[:, b + 1]
            frame[f"y_u{name}"] = q[:, b]
            frame[f"camber_{name}_deg"] = np.degrees(q[:, b + 2] if k == 0 else -q[:, b + 2])
        measures = [car.axles[axle].force.evaluate(float(t[i]), q[i, block], qd[i, block])[1]
                    for i in range(n)]
        for name, side in zip(CORNER_NAMES[axle], ("L", "R")):
            for key in ("dl_{}", "F_t{}", "contact_{}"):
                frame[key.format(name)] = np.array([m[key.format(side)] for m in measures])
        column += 9
    result = pd.DataFrame(frame)
    result.attrs.update({"status": "ok" if ok and n == n_samples else "failed",
                         "message": message,
                         "tire_load_N": {name: c.tire_load for axle in AXLES
                                         for name, c in zip(CORNER_NAMES[axle],
                                                            car.axles[axle].corners)}})
    return result

