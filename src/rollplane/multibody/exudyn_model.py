"""The roll-plane half-car as an independent multibody system in Exudyn.

An independent reference for the ``exact`` preset (docs/validation.md): the same vehicle data
(hard points, masses, rates, tire data, damper tables), but none of rollplane's kinematics or
equations of motion. Exudyn assembles and integrates the constrained system itself:

- rigid bodies (``NodeRigidBody2D`` + ``ObjectRigidBody2D``): the chassis (node at its CG ``G``)
  and one spindle per corner (node at the wheel centre ``C``), with their masses and roll
  inertias; gravity on every body (``LoadMassProportional``);
- the massless control arms as distance constraints (``ObjectConnectorDistance``) between the
  chassis pivots ``M``, ``O`` and the ball joints ``N``, ``P`` (MODEL.md 4.2, Eq. 2);
- the chassis guided in heave and roll only: its roll-centre point ``Rc`` slides on the vertical
  line ``y = Rc0_y`` (``ObjectJointPrismatic2D`` against the ground, rotation free);
- the force elements of an axle (struts, anti-roll bar, tires) as one generalized force on its
  three bodies (``ObjectGenericODE2`` whose force user function, :class:`AxleForce`, calls the
  compiled :func:`rollplane.multibody.forces.axle_forces`) computed from the Cartesian positions
  and velocities of the attachment points: a strut is a spring and a damper
  (``rollplane.damper.Damper.table()`` as its force law) between ``B`` on the chassis and ``A`` on
  the lower arm; because a massless arm carries a force at ``A = O + r (P - O)`` to its two ends
  by virtual work, ``(1 - r)`` of it acts at ``O`` on the chassis and ``r`` at ``P`` on the
  spindle (exact, ``A`` is a fixed linear combination of ``O`` and ``P``); the anti-roll bar is the
  potential ``K_tb theta_T^2 / 2`` of the lever heights (MODEL.md 4.4), i.e. vertical forces at
  ``Ts`` (lower arm, split the same way) and ``Tc``; a tire is a vertical spring-damper on the
  wheel centre with lift-off and a lateral spring on the contact patch (the spindle point a
  radius ``R`` below ``C``), acting only in contact (MODEL.md 5);
- the lateral load ``m_s a_y(t)`` at ``G`` (``LoadForceVector`` with a time user function).

Static equilibrium (spring preloads, static tire loads) is computed by Exudyn too, independently
of :func:`rollplane.models.halfcar.static_equilibrium`: the design pose is held by four coordinate
constraints and the preloads are chosen so that the chassis constraints carry nothing (virtual
work through Exudyn's own constraint reactions; :func:`static_preloads`).

Exudyn's plane is ``(x, y)``: ``x`` is rollplane's ``y`` (toward the right wheel), ``y`` is ``z``
(up), and its rotation angle (counter-clockwise positive) is minus rollplane's roll/spindle angle
(MODEL.md 2: positive turns the right side down).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import forces
from ..inputs import (AccelerationProfile, LateralProfile, RoadProfile, RoundedPulse, RoundedStep,
                      profile_elevation, rounded_pulse, rounded_step, series_value)

SIDES = ("left", "right")


def quiet_settings(settings, sensor_period=None):
    """No solution file, no statistics or timing printed by Exudyn's solvers; sensors stored
    every ``sensor_period`` [s] if given (the option names of Exudyn 1.13 and of 1.9)."""
    solution = getattr(settings, "solution", None)
    if solution is not None and hasattr(solution, "file") and hasattr(solution, "sensors"):
        solution.file.write = False
        if sensor_period is not None:
            solution.sensors.writePeriod = sensor_period
    else:
        settings.solutionSettings.writeSolutionToFile = False
        if sensor_period is not None:
            settings.solutionSettings.sensorsWritePeriod = sensor_period
    show = getattr(settings, "show", None)
    if show is not None and hasattr(show, "statistics"):
        show.statistics = False
        show.computationTime = False
    else:
        settings.displayStatistics = False
        settings.displayComputationTime = False
    return settings


def console_output(exu, on):
    """Switch Exudyn's console printing on or off (it prints progress and a note on the memory
    allocations of Python user functions)."""
    config = getattr(exu, "config", None)
    if config is not None and hasattr(config, "printToConsole"):
        config.printToConsole = on
    else:
        exu.SetWriteToConsole(on)


def rigid_body_2d(node, mass, inertia):
    """An ``ObjectRigidBody2D`` on ``node`` with ``mass`` [kg] and ``inertia`` about its centre
    of mass [kg m^2] (parameter names of Exudyn >= 1.12, or of 1.9)."""
    from exudyn.itemInterface import ObjectRigidBody2D

    if "mass" in ObjectRigidBody2D().__dict__:
        return ObjectRigidBody2D(mass=mass, inertia=inertia, nodeNumber=node)
    return ObjectRigidBody2D(physicsMass=mass, physicsInertia=inertia, nodeNumber=node)


def import_exudyn():
    """Import Exudyn, or raise an ImportError that says how to install it."""
    try:
        import exudyn
        import exudyn.itemInterface  # noqa: F401
    except ImportError:
        raise ImportError("the multibody engine needs Exudyn: pip install 'rollplane[validate]'"
                          " (or pip install exudyn)") from None
    return exudyn


# --- data of one corner, taken from the vehicle only ------------------------------------------

@dataclass(frozen=True)
class CornerData:
    """One corner's data in Exudyn's plane (``(y, z)`` of MODEL.md as ``(x, y)``) [SI].

    Points are at design; ``preload`` [N] and ``tire_load`` [N] come from :func:`static_preloads`.
    """

    side: str
    C0: tuple
    N0: tuple
    P0: tuple
    M0: tuple
    O0: tuple
    B0: tuple
    Tc0: tuple
    ratio_a: float
    ratio_ts: float
    unsprung_mass: float
    spindle_inertia: float
    spring_rate: float
    tire_stiffness: float
    tire_damping: float
    tire_lateral_stiffness: float
    radius: float
    damper_v: tuple
    damper_f: tuple
    preload: float = 0.0
    tire_load: float = 0.0

    @property
    def A0(self):
        """Strut lower mount at design, on the lower arm (MODEL.md 3.2) [m]."""
        return _on_arm(self.O0, self.P0, self.ratio_a)

    @property
    def Ts0(self):
        """Anti-roll-bar link point at design, on the lower arm [m]."""
        return _on_arm(self.O0, self.P0, self.ratio_ts)

    @property
    def strut_design_length(self):
        """Strut length ``|A0 - B0|`` at design [m]."""
        return math.dist(self.A0, self.B0)

    @property
    def free_length(self):
        """Spring free length ``l_free`` [m] = design length + preload / rate."""
        return self.strut_design_length + self.preload / self.spring_rate

    @property
    def static_deflection(self):
        """Static tire deflection ``delta_u`` [m]."""
        return self.tire_load / self.tire_stiffness


def _on_arm(o, p, ratio):
    return (o[0] + ratio * (p[0] - o[0]), o[1] + ratio * (p[1] - o[1]))


def corner_data(vehicle, side, damper=None, tire_damping=True):
    """The :class:`CornerData` of one side of a :class:`~rollplane.vehicle.Vehicle`."""
    corner = vehicle.corner(side)
    hp = corner.hard_points
    damper = damper or vehicle.corner_damper(side)
    velocity, force = damper.table()
    return CornerData(
        side=side, C0=tuple(hp.wheel_centre), N0=tuple(hp.upper_ball_joint),
        P0=tuple(hp.lower_ball_joint), M0=tuple(hp.upper_arm_pivot), O0=tuple(hp.lower_arm_pivot),
        B0=tuple(hp.strut_upper_mount), Tc0=tuple(hp.arb_chassis_mount),
        ratio_a=hp.strut_lower_mount_ratio, ratio_ts=hp.arb_link_ratio,
        unsprung_mass=corner.unsprung_mass, spindle_inertia=corner.unsprung_roll_inertia,
        spring_rate=corner.spring_rate, tire_stiffness=corner.tire.vertical_stiffness,
        tire_damping=corner.tire.vertical_damping if tire_damping else 0.0,
        tire_lateral_stiffness=corner.tire.lateral_stiffness, radius=corner.tire.radius,
        damper_v=tuple(float(v) for v in velocity), damper_f=tuple(float(f) for f in force))


# --- inputs (the same input objects as rollplane.simulate: data plumbing, not physics) ---------

def road_functions(road, speed):
    """``(left, right)`` callables ``t -> (z_0 [m], z_0_dot [m/s])`` for a road input object."""
    def flat(t):
        return 0.0, 0.0

    if road is None:
        return flat, flat
    if isinstance(road, RoundedPulse):
        def pulse(t):
            return rounded_pulse(t, road.amplitude, road.length, speed)
        return tuple(pulse if road.wheel in (side, "both") else flat for side in SIDES)
    if isinstance(road, RoadProfile):
        table = road.table()
        x0 = float(table[0, 0])
        dx = float(table[0, 1] - table[0, 0])

        def profile(row):
            z = np.ascontiguousarray(table[1 + row])
            slope = np.ascontiguousarray(table[3 + row])

            def at(t):
                value, dzdx = profile_elevation(x0 + speed * t, x0, dx, z, slope)
                return value, dzdx * speed
            return at
        return profile(0), profile(1)
    raise TypeError(f"road must be a RoundedPulse or RoadProfile, got {type(road).__name__}")


def lateral_function(lateral):
    """Callable ``t -> a_y [m/s^2]`` for a lateral input object (None: zero)."""
    if lateral is None:
        return lambda t: 0.0
    if isinstance(lateral, RoundedStep):
        return lambda t: rounded_step(t, lateral.a_max, lateral.sigma)
    if isinstance(lateral, (LateralProfile, AccelerationProfile)):
        table = lateral.table()   # row 1 is a_y in both tables
        t0 = float(table[0, 0])
        dt = float(table[0, 1] - table[0, 0])
        values = np.ascontiguousarray(table[1])
        return lambda t: series_value(t, t0, dt, values)
    raise TypeError("lateral must be a RoundedStep, LateralProfile or AccelerationProfile, "
                    f"got {type(lateral).__name__}")


# --- the force element of an axle (compiled core in rollplane.multibody.forces) ---------------

class AxleForce:
    """The struts, anti-roll bar and tires of one axle as Exudyn's ``forceUserFunction``.

    Parameters
    ----------
    corners : (CornerData, CornerData)
        Left and right corners, with their static preloads.
    chassis_ref : tuple
        The chassis node's reference position (the CG at design) [m].
    arb_stiffness, lever_length : float
        ``K_tb`` [N m/rad], ``L_T`` [m].
    roads : (callable, callable)
        Road elevation and rate under each wheel, ``t -> (z_0 [m], z_0_dot [m/s])``.
    """

    # output column of each entry of a corner's measures row (forces.M_*), {} = L or R
    MEASURE_NAMES = ("dl_{}", "dl_dot_{}", "f_spring_{}", "f_damper_{}", "F_t{}", "F_y{}",
                     "contact_{}", "s_{}", "d_t{}")

    def __init__(self, corners, chassis_ref, arb_stiffness, lever_length, roads):
        n_table = max(len(c.damper_v) for c in corners)
        self.rows = np.zeros((2, forces.N_CORNER))
        self.tables_v = np.zeros((2, n_table))
        self.tables_f = np.zeros((2, n_table))
        for k, corner in enumerate(corners):
            row = self.rows[k]
            row[forces.K_OX:forces.K_OY + 1] = _sub(corner.O0, chassis_ref)
            row[forces.K_BX:forces.K_BY + 1] = _sub(corner.B0, chassis_ref)
            row[forces.K_TCX:forces.K_TCY + 1] = _sub(corner.Tc0, chassis_ref)
            row[forces.K_PX:forces.K_PY + 1] = _sub(corner.P0, corner.C0)
            row[forces.K_CX:forces.K_CY + 1] = _sub(corner.C0, chassis_ref)
            row[forces.K_RATIO_A] = corner.ratio_a
            row[forces.K_RATIO_TS] = corner.ratio_ts
            row[forces.K_SPRING] = corner.spring_rate
            row[forces.K_FREE_LENGTH] = corner.free_length
            row[forces.K_TIRE_K] = corner.tire_stiffness
            row[forces.K_TIRE_C] = corner.tire_damping
            row[forces.K_TIRE_LATERAL] = corner.tire_lateral_stiffness
            row[forces.K_RADIUS] = corner.radius
            row[forces.K_DEFLECTION] = corner.static_deflection
            row[forces.K_TABLE_N] = len(corner.damper_v)
            self.tables_v[k, :len(corner.damper_v)] = corner.damper_v
            self.tables_f[k, :len(corner.damper_f)] = corner.damper_f
        theta0 = ((corners[1].Ts0[1] - corners[1].Tc0[1]) - (corners[0].Ts0[1] - corners[0].Tc0[1]))
        self.arb = np.array([arb_stiffness, lever_length, theta0])
        self.roads = roads
        self.z0 = np.zeros(2)
        self.z0_dot = np.zeros(2)
        self.measures = np.zeros((2, forces.N_MEASURES))

    def forces(self, t, q, qd):
        """Generalized forces [N, N m] on the 9 node coordinates at time ``t`` [s] (a new array;
        ``self.measures`` then holds the corners' measures)."""
        for k in range(2):
            self.z0[k], self.z0_dot[k] = self.roads[k](t)
        out = np.empty(9)
        forces.axle_forces(np.asarray(q, dtype=float), np.asarray(qd, dtype=float), self.rows,
                           self.tables_v, self.tables_f, self.arb, self.z0, self.z0_dot, out,
                           self.measures)
        return out

    def __call__(self, mbs, t, item, q, q_t):
        return self.forces(t, q, q_t)

    def evaluate(self, t, q, qd):
        """The forces and a dict of the measures (``dl_L``, ``F_tR``, ``theta_T``, ``z_0L``, ...)
        at one state."""
        f = self.forces(t, q, qd)
        measures = {"theta_T": float(self.measures[0, forces.M_THETA])}
        for k, suffix in enumerate(("L", "R")):
            for j, name in enumerate(self.MEASURE_NAMES):
                measures[name.format(suffix)] = float(self.measures[k, j])
            measures[f"z_0{suffix}"] = float(self.z0[k])
        return f, measures


@dataclass
class Axle:
    """One axle in an Exudyn system (:func:`add_axle`): its spindle nodes and bodies, the four
    arm constraints and the force element (object index and the :class:`AxleForce`)."""

    corners: tuple
    spindle_nodes: tuple
    spindle_bodies: tuple
    constraints: tuple
    force_object: int
    force: AxleForce


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def add_axle(mbs, chassis_node, chassis_body, chassis_ref, corners, arb_stiffness, lever_length,
             roads, gravity):
    """Add one axle (two corners and the anti-roll bar) to an Exudyn system.

    The full-vehicle builder calls this once per axle with its own chassis node; here the chassis
    node is a ``NodeRigidBody2D`` in the roll plane.

    Parameters
    ----------
    mbs : exudyn MainSystem
    chassis_node, chassis_body : int
        Node and body of the chassis; ``chassis_ref`` [m] is the node's reference position (the
        CG at design).
    corners : (CornerData, CornerData)
        Left and right corners, with their static preloads.
    arb_stiffness, lever_length : float
        ``K_tb`` [N m/rad], ``L_T`` [m].
    roads : (callable, callable)
        Road input under each wheel (:func:`road_functions`).
    gravity : float
        ``g`` [m/s^2], on the spindles.

    Returns
    -------
    Axle
    """
    import_exudyn()
    from exudyn.itemInterface import (LoadMassProportional, MarkerBodyMass, MarkerBodyPosition,
                                      NodeRigidBody2D, ObjectConnectorDistance, ObjectGenericODE2)

    nodes, bodies, constraints = [], [], []
    for corner in corners:
        c0 = corner.C0
        node = mbs.AddNode(NodeRigidBody2D(referenceCoordinates=[c0[0], c0[1], 0.0]))
        body = mbs.AddObject(rigid_body_2d(node, corner.unsprung_mass, corner.spindle_inertia))
        marker = mbs.AddMarker(MarkerBodyMass(bodyNumber=body))
        mbs.AddLoad(LoadMassProportional(markerNumber=marker, loadVector=[0.0, -gravity, 0.0]))
        # massless arms: the chassis pivot and the ball joint keep their design distance
        for pivot, joint in ((corner.M0, corner.N0), (corner.O0, corner.P0)):
            m0 = mbs.AddMarker(MarkerBodyPosition(bodyNumber=chassis_body,
                                                  localPosition=[*_sub(pivot, chassis_ref), 0.0]))
            m1 = mbs.AddMarker(MarkerBodyPosition(bodyNumber=body,
                                                  localPosition=[*_sub(joint, c0), 0.0]))
            constraints.append(mbs.AddObject(ObjectConnectorDistance(
                markerNumbers=[m0, m1], distance=math.dist(pivot, joint))))
        nodes.append(node)
        bodies.append(body)
    force = AxleForce(corners, chassis_ref, arb_stiffness, lever_length, roads)
    element = mbs.AddObject(ObjectGenericODE2(nodeNumbers=[chassis_node, *nodes],
                                              massMatrix=np.zeros((9, 9)),
                                              forceUserFunction=force))
    return Axle(tuple(corners), tuple(nodes), tuple(bodies), tuple(constraints), element, force)


# --- the half-car ------------------------------------------------------------------------------

def roll_centre(vehicle):
    """Roll centre at design [m]: the vehicle's override, or the kinematic roll centre found here
    by hand (MODEL.md 3.2: each contact patch's line through its spindle's instant centre, the
    intersection of the arm lines O-P and M-N; the two lines meet at the roll centre)."""
    if vehicle.sprung.roll_centre is not None:
        return tuple(vehicle.sprung.roll_centre)
    lines = []
    for side in SIDES:
        hp = vehicle.corner(side).hard_points
        centre = _intersection(hp.lower_arm_pivot, hp.lower_ball_joint, hp.upper_arm_pivot,
                               hp.upper_ball_joint)
        patch = (hp.wheel_centre[0], hp.wheel_centre[1] - vehicle.corner(side).tire.radius)
        lines.append((patch, centre))
    return _intersection(lines[0][0], lines[0][1], lines[1][0], lines[1][1])


def _intersection(a1, a2, b1, b2):
    d1 = _sub(a2, a1)
    d2 = _sub(b2, b1)
    cross = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(cross) < 1e-12 * math.hypot(*d1) * math.hypot(*d2):
        raise ValueError("the arm lines are parallel: no kinematic roll centre (give "
                         "sprung.roll_centre)")
    u = ((b1[0] - a1[0]) * d2[1] - (b1[1] - a1[1]) * d2[0]) / cross
    return (a1[0] + u * d1[0], a1[1] + u * d1[1])


@dataclass
class HalfCar:
    """An assembled Exudyn half-car (:func:`build_half_car`); it keeps its ``SystemContainer``
    (which owns ``mbs``) alive. ``holds`` are the design-pose constraints, if any."""

    system_container: object
    mbs: object
    chassis_node: int
    chassis_ref: tuple
    roll_centre: tuple
    axle: Axle
    holds: tuple = ()


def build_half_car(vehicle, corners, *, road=None, lateral=None, speed=0.0, hold_design=False):
    """Build the roll-plane half-car of ``vehicle`` in Exudyn.

    Parameters
    ----------
    vehicle : Vehicle
        Sprung mass, anti-roll bar, gravity (the corners come as ``corners``).
    corners : (CornerData, CornerData)
        Left and right corners with their preloads (:func:`corner_data`, :func:`static_preloads`).
    road, lateral : input objects, optional
        As for :func:`rollplane.simulate` (a pulse or profile; a rounded step or profile).
    speed : float
        Forward speed [m/s].
    hold_design : bool
        Hold the design pose with coordinate constraints on the chassis height and angle and the
        two wheel-centre heights (static reactions of :func:`static_preloads`).

    Returns
    -------
    HalfCar
    """
    exu = import_exudyn()
    from exudyn.itemInterface import (LoadForceVector, LoadMassProportional, MarkerBodyMass,
                                      MarkerBodyPosition, MarkerBodyRigid, MarkerNodeCoordinate,
                                      NodeRigidBody2D, ObjectConnectorCoordinate, ObjectGround,
                                      ObjectJointPrismatic2D)

    system_container = exu.SystemContainer()
    mbs = system_container.AddSystem()
    ground = mbs.AddObject(ObjectGround())
    g = vehicle.gravity
    sprung = vehicle.sprung
    cg = tuple(sprung.cg)
    rc0 = roll_centre(vehicle)
    chassis_node = mbs.AddNode(NodeRigidBody2D(referenceCoordinates=[cg[0], cg[1], 0.0]))
    chassis = mbs.AddObject(rigid_body_2d(chassis_node, sprung.mass, sprung.roll_inertia))
    mass_marker = mbs.AddMarker(MarkerBodyMass(bodyNumber=chassis))
    mbs.AddLoad(LoadMassProportional(markerNumber=mass_marker, loadVector=[0.0, -g, 0.0]))
    # guide: the roll-centre point slides on the vertical y = Rc0_y (rotation free); the
    # prismatic joint's normal is given in the frame of its second marker, the ground's
    rc_marker = mbs.AddMarker(MarkerBodyRigid(bodyNumber=chassis,
                                              localPosition=[*_sub(rc0, cg), 0.0]))
    ground_marker = mbs.AddMarker(MarkerBodyRigid(bodyNumber=ground,
                                                  localPosition=[rc0[0], rc0[1], 0.0]))
    mbs.AddObject(ObjectJointPrismatic2D(markerNumbers=[rc_marker, ground_marker],
                                         axisMarker0=[0.0, 1.0, 0.0],
                                         normalMarker1=[1.0, 0.0, 0.0],
                                         constrainRotation=False))
    a_y = lateral_function(lateral)
    m_s = sprung.mass
    cg_marker = mbs.AddMarker(MarkerBodyPosition(bodyNumber=chassis, localPosition=[0.0, 0.0, 0.0]))
    mbs.AddLoad(LoadForceVector(markerNumber=cg_marker, loadVector=[0.0, 0.0, 0.0],
                                loadVectorUserFunction=lambda mbs_, t, load: [m_s * a_y(t), 0.0,
                                                                              0.0]))
    axle = add_axle(mbs, chassis_node, chassis, cg, corners, vehicle.anti_roll_bar.stiffness,
                    vehicle.anti_roll_bar.lever_length, road_functions(road, float(speed)), g)
    holds = ()
    if hold_design:
        ground_node = mbs.AddNode(exu.itemInterface.NodePointGround())
        ground_coordinate = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=ground_node,
                                                               coordinate=0))
        held = []
        for node, coordinate in ((chassis_node, 1), (chassis_node, 2),
                                 (axle.spindle_nodes[0], 1), (axle.spindle_nodes[1], 1)):
            marker = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=node, coordinate=coordinate))
            held.append(mbs.AddObject(ObjectConnectorCoordinate(
                markerNumbers=[ground_coordinate, marker])))
        holds = tuple(held)
    mbs.Assemble()
    return HalfCar(system_container, mbs, chassis_node, cg, rc0, axle, holds)


def static_preloads(vehicle, corners):
    """Spring preloads and static tire loads that make the design pose an equilibrium [N].

    Computed with Exudyn, independently of rollplane's statics: the design pose is held by
    coordinate constraints on the chassis height and angle and the two wheel-centre heights, the
    tires are unloaded, and Exudyn's static solver returns the constraint reactions. They are
    affine in the two spring preloads; the preloads that leave the chassis constraints unloaded
    are the static ones, and the wheel constraints then carry the static tire loads.

    Returns
    -------
    (CornerData, CornerData)
        The corners with ``preload`` and ``tire_load`` set.

    Raises
    ------
    ValueError
        If a spring would have to pull or a tire carry a negative load (as rollplane does).
    """
    import dataclasses

    base = [dataclasses.replace(c, preload=0.0, tire_load=0.0) for c in corners]
    reactions = []
    for unit in ((0.0, 0.0), (1000.0, 0.0), (0.0, 1000.0)):
        trial = tuple(dataclasses.replace(c, preload=p) for c, p in zip(base, unit))
        reactions.append(_held_reactions(vehicle, trial))
    r0 = reactions[0]
    a = np.column_stack([(reactions[1] - r0) / 1000.0, (reactions[2] - r0) / 1000.0])
    preloads = np.linalg.solve(a[:2], -r0[:2])
    loads = r0[2:] + a[2:] @ preloads
    out = []
    for corner, preload, load in zip(base, preloads, loads):
        if not preload > 0:
            raise ValueError(f"corners.{corner.side}: the spring would have to pull "
                             f"({preload:.1f} N) to hold the static design position")
        if not load > 0:
            raise ValueError(f"corners.{corner.side}: the static tire load is not positive "
                             f"({load:.1f} N): the vehicle would tip over")
        out.append(dataclasses.replace(corner, preload=float(preload), tire_load=float(load)))
    return tuple(out)


def _held_reactions(vehicle, corners):
    """Reactions of the four design-pose constraints [N, N m]: chassis height, chassis angle,
    left and right wheel-centre heights; signed as the load the held body needs from outside
    (for a wheel: the upward tire load that would replace the constraint)."""
    exu = import_exudyn()
    car = build_half_car(vehicle, corners, hold_design=True)
    settings = exu.SimulationSettings()
    settings.staticSolver.verboseMode = 0
    settings.staticSolver.newton.relativeTolerance = 1e-13
    settings.staticSolver.newton.absoluteTolerance = 1e-12
    quiet_settings(settings)
    if not car.mbs.SolveStatic(settings):
        raise RuntimeError("Exudyn's static solver did not converge at the design pose")
    values = [float(np.ravel(car.mbs.GetObjectOutput(h, exu.OutputVariableType.Force))[0])
              for h in car.holds]
    return np.array(values)
