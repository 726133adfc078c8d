"""Equations of motion of the roll-plane half-car: ``M(q) q_ddot + h(q, q_dot) = Q(q, q_dot, t)``.

MODEL.md section 5 (the paper's Eq. 10-17), with the static equilibrium of section 6 and the two
presets: ``exact`` (exact kinematics, exact sprung kinetic energy, full convective terms ``h``) and
``paper`` (small-angle chassis, linearized spindle kinematics, the paper's sprung kinetic energy and
``h = 0``).

Generalized coordinates ``q = [z_s, phi_s, z_uL, z_uR]`` (roll-centre heave [m], chassis roll [rad],
wheel-centre heaves [m]); state ``x = [q, q_dot]``. The compiled core works on one flat float64
parameter vector per run, whose layout is the ``P_*`` / ``S_*`` indices below (positional access is
confined to this module and the solver); :func:`parameter_vector` builds it from a
:class:`~rollplane.vehicle.Vehicle` and the run's inputs.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .. import damper as damper_mod
from .. import integrator
from .. import kinematics as kin
from ..inputs import LateralProfile, RoadProfile, RoundedPulse, RoundedStep
# the half-car's parameter vector is its global block and one axle of the shared corner physics;
# S_M_U, S_I_UX, side_geometries and StaticEquilibrium are part of its interface too
from .corner import (PRESETS, RAD2DEG, S_M_U, S_I_UX, S_C_T, S_ROAD_KIND, S_ROAD_AMP, S_ROAD_LENGTH,
                     S_ROAD_T0, S_ROAD_Z0, S_ROAD_Z0_DOT, S_DAMPER_F, N_SIDE, LEFT, RIGHT,
                     ROAD_NONE, ROAD_PULSE, ROAD_TABLE, ROAD_STEADY, LATERAL_NONE, LATERAL_STEP,
                     LATERAL_TABLE, LATERAL_STEADY, STATUS_OK, road_at, acceleration_at,
                     axle_dynamics, sprung_body, corner_potential, StaticEquilibrium,
                     side_geometries, axle_static_equilibrium, write_axle, write_damper)  # noqa: F401

NAME = "half"                  # the vehicle files' ``model`` of this model (MODEL.md)
STATE_NAMES = ("z_s", "phi_s", "z_uL", "z_uR")   # q; the state is [q, q_dot]
N_STATE = 2 * len(STATE_NAMES)
WHEELS = ("right", "left", "both")   # where a road pulse can be applied

# --- parameter vector layout ---------------------------------------------------------------
P_PRESET = 0          # 0 exact, 1 paper
P_M_S = 1             # sprung mass [kg]
P_I_X = 2             # roll inertia about the CG [kg m^2]
P_G = 3               # gravity [m/s^2]
P_AXLE = 4            # the axle block (A_* entries, shared with the full vehicle's axles)
P_K_TB = P_AXLE + 0   # anti-roll-bar rate [N m/rad]
P_L_T = P_AXLE + 1    # anti-roll-bar lever [m]
P_THETA0 = P_AXLE + 2  # design lever-height difference (Ts_R - Tc_R) - (Ts_L - Tc_L) [m]
P_RC0Y, P_RC0Z = P_AXLE + 3, P_AXLE + 4  # roll centre at design [m]
P_G0Y, P_G0Z = 9, 10  # sprung CG at design [m]
P_SPEED = 11          # forward speed [m/s]
P_AY_KIND = 12        # 0 none, 1 rounded step (Eq. 20), 2 table, 3 steady (constant A_MAX)
P_AY_AMAX = 13        # [m/s^2]
P_AY_SIGMA = 14       # [1/s]
P_AY_T0 = 15          # start time [s]
N_GLOBAL = 16


SIDE_OFFSET = (N_GLOBAL, N_GLOBAL + N_SIDE)   # left, right
N_PARAMS = N_GLOBAL + 2 * N_SIDE


# --- output columns (one row per sample) -----------------------------------------------------
OUTPUT_COLUMNS = (
    ("t", "s", "time"),
    ("z_s", "m", "roll-centre vertical displacement"),
    ("phi_s", "rad", "chassis roll, right side down positive"),
    ("z_uL", "m", "left wheel-centre vertical displacement"),
    ("z_uR", "m", "right wheel-centre vertical displacement"),
    ("z_s_dot", "m/s", "roll-centre vertical velocity"),
    ("phi_s_dot", "rad/s", "roll rate"),
    ("z_uL_dot", "m/s", "left wheel vertical velocity"),
    ("z_uR_dot", "m/s", "right wheel vertical velocity"),
    ("z_s_ddot", "m/s^2", "roll-centre (sprung-mass) vertical acceleration"),
    ("roll_deg", "deg", "chassis roll"),
    ("roll_rate_deg_s", "deg/s", "roll rate"),
    ("camber_L_deg", "deg", "left camber variation, SAE (top out positive)"),
    ("camber_R_deg", "deg", "right camber variation, SAE (top out positive)"),
    ("y_uL", "m", "left wheel-centre lateral displacement"),
    ("y_uR", "m", "right wheel-centre lateral displacement"),
    ("s_L", "m", "left contact-patch lateral displacement"),
    ("s_R", "m", "right contact-patch lateral displacement"),
    ("dl_L", "m", "left strut deflection, compression positive"),
    ("dl_R", "m", "right strut deflection, compression positive"),
    ("dl_dot_L", "m/s", "left strut deflection rate, compression positive"),
    ("dl_dot_R", "m/s", "right strut deflection rate, compression positive"),
    ("f_spring_L", "N", "left spring force (with preload), compression positive"),
    ("f_spring_R", "N", "right spring force (with preload), compression positive"),
    ("f_damper_L", "N", "left damper force, resisting compression positive"),
    ("f_damper_R", "N", "right damper force, resisting compression positive"),
    ("theta_T", "rad", "anti-roll-bar twist"),
    ("F_tL", "N", "left tire vertical force"),
    ("F_tR", "N", "right tire vertical force"),
    ("contact_L", "-", "left tire in contact (1) or lifted (0)"),
    ("contact_R", "-", "right tire in contact (1) or lifted (0)"),
    ("nlt", "-", "normalized load transfer |F_tR - F_tL| / (F_tR + F_tL)"),
    ("z_0L", "m", "road elevation under the left wheel"),
    ("z_0R", "m", "road elevation under the right wheel"),
    ("a_y", "m/s^2", "lateral acceleration input"),
    ("phi_s_ddot", "rad/s^2", "roll acceleration"),
    ("z_uL_ddot", "m/s^2", "left wheel vertical acceleration"),
    ("z_uR_ddot", "m/s^2", "right wheel vertical acceleration"),
    ("z_G_ddot", "m/s^2", "sprung-mass CG vertical acceleration"),
    ("y_G_ddot", "m/s^2", "sprung-mass CG lateral acceleration"),
    ("phi_L", "rad", "left spindle angle (absolute, right side down positive)"),
    ("phi_R", "rad", "right spindle angle (absolute, right side down positive)"),
    ("F_yL", "N", "left tire lateral force on the contact patch"),
    ("F_yR", "N", "right tire lateral force on the contact patch"),
    ("d_tL", "m", "left tire deflection"),
    ("d_tR", "m", "right tire deflection"),
)
N_OUTPUTS = len(OUTPUT_COLUMNS)
COLUMN_INDEX = {name: i for i, (name, _, _) in enumerate(OUTPUT_COLUMNS)}
# column indices, in the order of OUTPUT_COLUMNS (compile-time constants of the core)
(COL_T, COL_Z_S, COL_PHI_S, COL_Z_UL, COL_Z_UR, COL_Z_S_DOT, COL_PHI_S_DOT, COL_Z_UL_DOT,
 COL_Z_UR_DOT, COL_Z_S_DDOT, COL_ROLL_DEG, COL_ROLL_RATE_DEG_S, COL_CAMBER_L_DEG,
 COL_CAMBER_R_DEG, COL_Y_UL, COL_Y_UR, COL_S_L, COL_S_R, COL_DL_L, COL_DL_R, COL_DL_DOT_L,
 COL_DL_DOT_R, COL_F_SPRING_L, COL_F_SPRING_R, COL_F_DAMPER_L, COL_F_DAMPER_R, COL_THETA_T,
 COL_F_TL, COL_F_TR, COL_CONTACT_L, COL_CONTACT_R, COL_NLT, COL_Z_0L, COL_Z_0R, COL_A_Y,
 COL_PHI_S_DDOT, COL_Z_UL_DDOT, COL_Z_UR_DDOT, COL_Z_G_DDOT, COL_Y_G_DDOT, COL_PHI_L,
 COL_PHI_R, COL_F_YL, COL_F_YR, COL_D_TL, COL_D_TR) = range(len(OUTPUT_COLUMNS))


# --- compiled core ---------------------------------------------------------------------------


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def road_input(t, p, road, side):
    """Road elevation [m] and its rate [m/s] under one wheel at time ``t`` (MODEL.md 7)."""
    return road_at(t, p, road, N_GLOBAL + side * N_SIDE, side, p[P_SPEED])



# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def lateral_input(t, p, lateral):
    """Lateral acceleration a_y [m/s^2] at time ``t`` (MODEL.md 7)."""
    return acceleration_at(t, p, P_AY_KIND, lateral, 1)



@njit(cache=True)
def equations_of_motion(t, x, p, road, lateral, mass, force, conv, row):
    """Assemble ``M(q)``, ``Q(q, q_dot, t)`` and ``h(q, q_dot)`` at one state (MODEL.md 5).

    Parameters
    ----------
    t : float
        Time [s].
    x : ndarray
        State ``[z_s, phi_s, z_uL, z_uR, and their rates]`` (SI).
    p : ndarray
        Parameter vector (:func:`parameter_vector`).
    road, lateral : ndarray
        Road-profile table (5 x n) and lateral-acceleration table (2 x n); dummies if unused.
    mass : ndarray (4, 4)
        Output: ``M(q)`` [kg, kg m, kg m^2].
    force : ndarray (4,)
        Output: ``Q`` [N, N m].
    conv : ndarray (4,)
        Output: ``h`` [N, N m] (zero for the paper preset).
    row : ndarray
        Output row of ``N_OUTPUTS`` measures, filled only if ``row.shape[0] == N_OUTPUTS``
        (the accelerations are filled by :func:`evaluate`).

    Returns
    -------
    int
        ``STATUS_OK`` or ``STATUS_NOT_ASSEMBLED``.
    """
    (status, m00, m10, m11, m20, m21, m22, m30, m31, m33, f0, f1, f2, f3, h0, h1, h2, h3,
     _, _, _, _) = _dynamics(t, x, p, road, lateral, row)
    mass[0, 0] = m00
    mass[0, 1] = mass[1, 0] = m10
    mass[1, 1] = m11
    mass[0, 2] = mass[2, 0] = m20
    mass[1, 2] = mass[2, 1] = m21
    mass[2, 2] = m22
    mass[0, 3] = mass[3, 0] = m30
    mass[1, 3] = mass[3, 1] = m31
    mass[2, 3] = mass[3, 2] = 0.0   # the two wheels are coupled only through the chassis
    mass[3, 3] = m33
    force[0] = f0
    force[1] = f1
    force[2] = f2
    force[3] = f3
    conv[0] = h0
    conv[1] = h1
    conv[2] = h2
    conv[3] = h3
    return status



# the half-car's columns of the per-wheel measures (left wheel; the right one follows)
AXLE_COLUMNS = (COL_Z_UL, COL_Z_UL_DOT, COL_CAMBER_L_DEG, COL_Y_UL, COL_S_L, COL_DL_L,
                COL_DL_DOT_L, COL_F_SPRING_L, COL_F_DAMPER_L, COL_F_TL, COL_CONTACT_L, COL_Z_0L,
                COL_PHI_L, COL_F_YL, COL_D_TL)


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def _dynamics(t, x, p, road, lateral, row):
    """The body of :func:`equations_of_motion`, on scalars (the hot path allocates nothing).

    Returns ``(status, M00, M10, M11, M20, M21, M22, M30, M31, M33, Q0..Q3, h0..h3, G_y, G_z,
    dG_y/dphi_s, dG_z/dphi_s)``: the lower triangle of ``M`` (``M32 = 0``), ``Q``, ``h`` and the
    sprung CG with its roll derivative (for the CG accelerations of :func:`evaluate`).
    """
    exact = p[P_PRESET] == 0.0
    z_s = x[0]
    phi_s = x[1]
    z_s_dot = x[4]
    phi_s_dot = x[5]
    g = p[P_G]
    fill = row.shape[0] == N_OUTPUTS
    # the chassis rotation, once for every chassis point of this state
    cos_phi_s = math.cos(phi_s) if exact else 1.0
    sin_phi_s = math.sin(phi_s) if exact else 0.0

    # the axle: both corners and the anti-roll bar, in (z_s, phi_s, z_uL, z_uR)
    (status, m00, m10, m11, m20, m21, m22, m30, m31, m33, f0, f1, f2, f3, h0, h1, h2, h3,
     F_tL, F_tR, theta) = axle_dynamics(t, p, road, row, fill, AXLE_COLUMNS, P_AXLE, N_GLOBAL,
                                        N_GLOBAL + N_SIDE, p[P_SPEED], g, z_s, phi_s, x[2], x[3],
                                        z_s_dot, phi_s_dot, x[6], x[7], 0.0, exact, cos_phi_s,
                                        sin_phi_s)

    # sprung mass: CG position from Eq. 1 / Eq. 3
    a_y = lateral_input(t, p, lateral)
    (s_zz, s_pz, s_pp, Q_z, Q_p, h_z, h_p, Gy, Gz, Gy_p, Gz_p) = sprung_body(
        p[P_M_S], p[P_I_X], p[P_G0Y], p[P_G0Z], p[P_RC0Y], p[P_RC0Z], z_s, phi_s, phi_s_dot, g,
        a_y, exact, cos_phi_s, sin_phi_s)
    m00 += s_zz
    m10 += s_pz
    m11 += s_pp
    h0 += h_z
    h1 += h_p
    f0 += Q_z
    f1 += Q_p

    if fill and status == STATUS_OK:
        row[COL_T] = t
        row[COL_Z_S] = z_s
        row[COL_PHI_S] = phi_s
        row[COL_Z_S_DOT] = z_s_dot
        row[COL_PHI_S_DOT] = phi_s_dot
        row[COL_ROLL_DEG] = phi_s * RAD2DEG
        row[COL_ROLL_RATE_DEG_S] = phi_s_dot * RAD2DEG
        row[COL_THETA_T] = theta
        total = F_tL + F_tR
        row[COL_NLT] = abs(F_tR - F_tL) / total if total > 0.0 else 1.0
        row[COL_A_Y] = a_y
    return (status, m00, m10, m11, m20, m21, m22, m30, m31, m33, f0, f1, f2, f3, h0, h1, h2, h3,
            Gy, Gz, Gy_p, Gz_p)


@njit(cache=True)
def solve_spd(mass, rhs, out):
    """Solve ``mass @ out = rhs`` for a symmetric positive-definite 4x4 matrix (Cholesky)."""
    n = 4
    low = np.empty((4, 4))
    for i in range(n):
        for j in range(i + 1):
            acc = mass[i, j]
            for k in range(j):
                acc -= low[i, k] * low[j, k]
            if i == j:
                low[i, i] = math.sqrt(acc) if acc > 0.0 else math.nan
            else:
                low[i, j] = acc / low[j, j]
    for i in range(n):
        acc = rhs[i]
        for k in range(i):
            acc -= low[i, k] * out[k]
        out[i] = acc / low[i, i]
    for i in range(n - 1, -1, -1):
        acc = out[i]
        for k in range(i + 1, n):
            acc -= low[k, i] * out[k]
        out[i] = acc / low[i, i]


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def _solve_mass(m00, m10, m11, m20, m21, m22, m30, m31, m33, r0, r1, r2, r3):
    """Solve ``M q_ddot = r`` for the roll-plane mass matrix, exploiting its structure.

    ``M`` is symmetric positive definite and the two wheel coordinates are coupled only through
    the chassis (``M23 = 0``), so the wheel rows are eliminated first (two independent divisions)
    and the 2x2 Schur complement on ``(z_s, phi_s)`` is solved in closed form: a shorter chain of
    dependent operations than a 4x4 Cholesky (no square roots). A matrix that is not positive
    definite gives NaN (the integrator's finiteness check then stops the run).
    """
    if not (m22 > 0.0 and m33 > 0.0):
        return math.nan, math.nan, math.nan, math.nan
    a = 1.0 / m22
    b = 1.0 / m33
    u2 = m20 * a
    v2 = m21 * a
    u3 = m30 * b
    v3 = m31 * b
    s00 = m00 - m20 * u2 - m30 * u3
    s01 = m10 - m21 * u2 - m31 * u3
    s11 = m11 - m21 * v2 - m31 * v3
    c0 = r0 - u2 * r2 - u3 * r3
    c1 = r1 - v2 * r2 - v3 * r3
    det = s00 * s11 - s01 * s01
    if not (s00 > 0.0 and det > 0.0):
        return math.nan, math.nan, math.nan, math.nan
    inv_det = 1.0 / det
    x0 = (s11 * c0 - s01 * c1) * inv_det
    x1 = (s00 * c1 - s01 * c0) * inv_det
    x2 = (r2 - m20 * x0 - m21 * x1) * a
    x3 = (r3 - m30 * x0 - m31 * x1) * b
    return x0, x1, x2, x3


@njit(cache=True)
def evaluate(t, x, p, road, lateral, xdot, work, row):
    """State derivative ``x_dot = [q_dot, M^-1 (Q - h)]``, and optionally every output measure.

    Parameters
    ----------
    t, x, p, road, lateral
        As in :func:`equations_of_motion`.
    xdot : ndarray (8,)
        Output: the state derivative.
    work : ndarray (24,)
        Scratch space; unused since the mass matrix is kept in registers (the argument stays so
        that callers need not change).
    row : ndarray
        Output measures if ``row.shape[0] == N_OUTPUTS`` (an empty array skips them).

    Returns
    -------
    int
        Model status (``STATUS_OK`` when the state is valid).
    """
    (status, m00, m10, m11, m20, m21, m22, m30, m31, m33, f0, f1, f2, f3, h0, h1, h2, h3,
     Gy, Gz, Gy_p, Gz_p) = _dynamics(t, x, p, road, lateral, row)
    if status != STATUS_OK:
        return status
    qdd0, qdd1, qdd2, qdd3 = _solve_mass(m00, m10, m11, m20, m21, m22, m30, m31, m33, f0 - h0,
                                         f1 - h1, f2 - h2, f3 - h3)
    for i in range(4):
        xdot[i] = x[4 + i]
    xdot[4] = qdd0
    xdot[5] = qdd1
    xdot[6] = qdd2
    xdot[7] = qdd3
    if row.shape[0] == N_OUTPUTS:
        row[COL_Z_S_DDOT] = qdd0
        row[COL_PHI_S_DDOT] = qdd1
        row[COL_Z_UL_DDOT] = qdd2
        row[COL_Z_UR_DDOT] = qdd3
        w2 = x[5] * x[5] if p[P_PRESET] == 0.0 else 0.0
        row[COL_Z_G_DDOT] = qdd0 + Gz_p * qdd1 - (Gz - p[P_RC0Z] - x[0]) * w2
        row[COL_Y_G_DDOT] = Gy_p * qdd1 - (Gy - p[P_RC0Y]) * w2
    return STATUS_OK



@njit(cache=True)
def energies(t, x, p, road):
    """Kinetic and potential energy ``(T, U)`` [J] at one state (MODEL.md 5).

    ``T = 1/2 q_dot^T M(q) q_dot``; ``U`` = strut springs + tire vertical springs (in contact) +
    tire lateral springs (in contact) + anti-roll bar + gravity (``m_s G_z + sum m_u C_kz``).
    """
    exact = p[P_PRESET] == 0.0
    mass = np.zeros((4, 4))
    force = np.zeros(4)
    conv = np.zeros(4)
    row = np.zeros(N_OUTPUTS)
    lateral = np.zeros((2, 2))
    equations_of_motion(t, x, p, road, lateral, mass, force, conv, row)
    kinetic = 0.0
    for i in range(4):
        for j in range(4):
            kinetic += 0.5 * x[4 + i] * mass[i, j] * x[4 + j]
    g = p[P_G]
    Gy, Gz, Gy_p, Gz_p = kin.chassis_point(p[P_G0Y], p[P_G0Z], p[P_RC0Y], p[P_RC0Z], x[0], x[1],
                                           exact)
    potential = p[P_M_S] * g * Gz
    for side in range(2):
        potential += corner_potential(p, N_GLOBAL + side * N_SIDE, x[2 + side],
                                      row[COL_DL_L + side], row[COL_D_TL + side],
                                      row[COL_S_L + side], g)
    theta = row[COL_THETA_T]
    potential += 0.5 * p[P_K_TB] * theta * theta
    return kinetic, potential


# --- Python layer: parameters, statics, derived data -------------------------------------------


def static_equilibrium(vehicle):
    """Spring preloads and static tire deflections that make ``q = 0`` an equilibrium.

    MODEL.md section 6: at rest the four equations of motion are linear in the two spring
    preloads and the two static tire loads (the anti-roll bar and the lateral tire springs are
    unloaded at design), so they are solved together; this also balances an off-centre CG. The
    result is the same for both presets (their kinematics agree to first order at design).
    """
    rcy, rcz = vehicle.roll_centre
    _, _, _, Gz_p = kin.chassis_point(vehicle.sprung.cg[0], vehicle.sprung.cg[1], rcy, rcz, 0.0,
                                      0.0, True)
    weight = vehicle.sprung.mass * vehicle.gravity
    return axle_static_equilibrium(vehicle, weight, weight * Gz_p, vehicle.gravity, "corners")



def parameter_vector(vehicle, preset="exact", *, road=None, lateral=None, speed=0.0,
                     tire_damping=True, dampers=None, statics=None):
    """The compiled model's parameter vector for one run.

    Parameters
    ----------
    vehicle : Vehicle
    preset : {"exact", "paper"}
    road : RoundedPulse or RoadProfile or None
        Road input (a pulse starts at ``t = 0`` under the wheel(s) it names; a profile starts at its
        first sample at ``t = 0`` under both wheels).
    lateral : RoundedStep or LateralProfile or None
        Lateral acceleration input, starting at ``t = 0``.
    speed : float
        Forward speed [m/s] (used by road inputs).
    tire_damping : bool
        Include the tire vertical damping ``C_t``.
    dampers : tuple of Damper, optional
        ``(left, right)`` strut dampers; default: the vehicle's.
    statics : StaticEquilibrium, optional
        Precomputed statics (saves time in sweeps over dampers).

    Returns
    -------
    ndarray
        ``N_PARAMS`` float64 values.
    """
    if preset not in PRESETS:
        raise ValueError(f"preset must be one of {PRESETS}, got {preset!r}")
    statics = statics or static_equilibrium(vehicle)
    p = np.zeros(N_PARAMS)
    p[P_PRESET] = PRESETS.index(preset)
    p[P_M_S] = vehicle.sprung.mass
    p[P_I_X] = vehicle.sprung.roll_inertia
    p[P_G] = vehicle.gravity
    p[P_G0Y], p[P_G0Z] = vehicle.sprung.cg
    dampers = dampers or (vehicle.corner_damper("left"), vehicle.corner_damper("right"))
    write_axle(p, P_AXLE, SIDE_OFFSET, vehicle, statics, dampers, tire_damping)
    return set_inputs(p, road=road, lateral=lateral, speed=speed)



def set_inputs(p, *, road=None, lateral=None, longitudinal=None, speed=0.0):
    """Write a run's road input, lateral input and speed [m/s] into ``p`` (in place; returns it).

    ``longitudinal`` must be None: a roll-plane half-car has no pitch, so braking or acceleration
    (``a_x``) needs the full vehicle (FULLCAR.md 5).
    """
    _reject_longitudinal(longitudinal)
    p[P_SPEED] = speed
    set_road(p, road)
    set_lateral(p, lateral)
    return p


def set_damper(p, side, damper):
    """Write a :class:`~rollplane.damper.Damper` into side ``side`` (0 left, 1 right) of ``p``."""
    write_damper(p, SIDE_OFFSET[side], damper)



def set_road(p, road):
    """Write a road input (None, :class:`RoundedPulse` or :class:`RoadProfile`) into ``p``."""
    for side, name in enumerate(("left", "right")):
        off = SIDE_OFFSET[side]
        p[off + S_ROAD_KIND] = ROAD_NONE
        p[off + S_ROAD_AMP] = 0.0
        p[off + S_ROAD_LENGTH] = 1.0
        p[off + S_ROAD_T0] = 0.0
        if isinstance(road, RoundedPulse):
            if road.wheel not in WHEELS:
                raise ValueError(f"wheel {road.wheel!r} is not a wheel of a roll-plane half-car "
                                 f"(one of {', '.join(WHEELS)}); FL/FR/RL/RR, front, rear and "
                                 "all need a full vehicle (model = \"full\")")
            if not road.wheelbase_delay:
                raise ValueError("wheelbase_delay applies only to a full vehicle (a half-car "
                                 "has one axle)")
            if road.wheel in (name, "both"):
                p[off + S_ROAD_KIND] = ROAD_PULSE
                p[off + S_ROAD_AMP] = road.amplitude
                p[off + S_ROAD_LENGTH] = road.length
        elif isinstance(road, RoadProfile):
            p[off + S_ROAD_KIND] = ROAD_TABLE
        elif road is not None:
            raise TypeError(f"road must be a RoundedPulse or RoadProfile, got {type(road).__name__}")


def set_lateral(p, lateral):
    """Write a lateral input (None, :class:`RoundedStep` or :class:`LateralProfile`) into ``p``."""
    p[P_AY_KIND] = LATERAL_NONE
    p[P_AY_AMAX] = 0.0
    p[P_AY_SIGMA] = 1.0
    p[P_AY_T0] = 0.0
    if isinstance(lateral, RoundedStep):
        p[P_AY_KIND] = LATERAL_STEP
        p[P_AY_AMAX] = lateral.a_max
        p[P_AY_SIGMA] = lateral.sigma
    elif isinstance(lateral, LateralProfile):
        p[P_AY_KIND] = LATERAL_TABLE
    elif lateral is not None:
        raise TypeError(f"lateral must be a RoundedStep or LateralProfile, "
                        f"got {type(lateral).__name__}")


def set_steady_inputs(p, z0=(0.0, 0.0), z0_dot=(0.0, 0.0), a_y=0.0):
    """Hold the road under each wheel at ``z0`` [m] moving at ``z0_dot`` [m/s] and the lateral
    acceleration at ``a_y`` [m/s^2] (operating points and linearization, MODEL.md 7 inputs held
    constant). ``z0``/``z0_dot`` are ``(left, right)``; modifies ``p`` in place and returns it."""
    for side in (LEFT, RIGHT):
        off = SIDE_OFFSET[side]
        p[off + S_ROAD_KIND] = ROAD_STEADY
        p[off + S_ROAD_Z0] = z0[side]
        p[off + S_ROAD_Z0_DOT] = z0_dot[side]
    p[P_AY_KIND] = LATERAL_STEADY
    p[P_AY_AMAX] = a_y
    return p


def without_damping(p):
    """A copy of ``p`` with the strut dampers and the tire damping removed (energy checks)."""
    q = p.copy()
    for off in SIDE_OFFSET:
        q[off + S_C_T] = 0.0
        q[off + S_DAMPER_F:off + S_DAMPER_F + damper_mod.MAX_TABLE_POINTS] = 0.0
    return q


def _reject_longitudinal(longitudinal):
    if longitudinal is not None:
        raise ValueError("a_x (longitudinal acceleration, input 'braking') applies only to a full "
                         "vehicle (model = \"full\"); this vehicle is a roll-plane half-car")


def input_tables(road=None, lateral=None, longitudinal=None):
    """The road (5 x n) and lateral (2 x n) tables for the compiled model (dummies if unused)."""
    _reject_longitudinal(longitudinal)
    road_table = road.table() if isinstance(road, RoadProfile) else np.zeros((5, 2))
    if not isinstance(road, RoadProfile):
        road_table[0, 1] = 1.0
    lateral_table = lateral.table() if isinstance(lateral, LateralProfile) else np.zeros((2, 2))
    if not isinstance(lateral, LateralProfile):
        lateral_table[0, 1] = 1.0
    return road_table, lateral_table


def system_matrices(vehicle, preset, x, t=0.0, p=None):
    """``M(q)``, ``Q(q, q_dot, t)`` and ``h(q, q_dot)`` at a state, for analysis and tests.

    Parameters
    ----------
    vehicle : Vehicle
    preset : {"exact", "paper"}
    x : array (8,)
        State ``[q, q_dot]`` (SI).
    t : float
        Time [s].
    p : ndarray, optional
        A parameter vector to use instead of building one from ``vehicle`` (with its inputs).

    Returns
    -------
    mass, force, conv : ndarray
    """
    p = parameter_vector(vehicle, preset) if p is None else p
    road, lateral = input_tables()
    mass = np.zeros((4, 4))
    force = np.zeros(4)
    conv = np.zeros(4)
    status = equations_of_motion(t, np.asarray(x, dtype=float), p, road, lateral, mass, force,
                                 conv, np.zeros(0))
    if status != STATUS_OK:
        raise ValueError(f"the linkage cannot assemble at state {list(x)}")
    return mass, force, conv


def derived_data(vehicle):
    """Derived data of a vehicle for reports and ``rollplane info`` (SI, keys name the unit)."""
    statics = static_equilibrium(vehicle)
    rc = vehicle.roll_centre
    right = vehicle.right.hard_points
    return {
        "name": vehicle.name,
        "source": vehicle.source,
        "roll_centre_height_m": rc[1],
        "roll_centre_y_m": rc[0],
        "l_MN_m": right.upper_arm_length,
        "l_OP_m": right.lower_arm_length,
        "motion_ratio": statics.motion_ratio[RIGHT],
        "strut_length_design_m": statics.strut_length[RIGHT],
        "spring_free_length_m": statics.spring_free_length[RIGHT],
        "spring_preload_N": statics.spring_preload[RIGHT],
        "static_tire_deflection_m": statics.tire_deflection[RIGHT],
        "static_tire_load_N": statics.tire_load[RIGHT],
        "left": {
            "motion_ratio": statics.motion_ratio[LEFT],
            "spring_free_length_m": statics.spring_free_length[LEFT],
            "spring_preload_N": statics.spring_preload[LEFT],
            "static_tire_deflection_m": statics.tire_deflection[LEFT],
            "static_tire_load_N": statics.tire_load[LEFT],
        },
        "track_m": 2.0 * vehicle.half_track,
        "cg_height_m": vehicle.sprung.cg[1],
        "total_mass_kg": vehicle.sprung.mass + vehicle.left.unsprung_mass
        + vehicle.right.unsprung_mass,
        "critical_damping_N_s_m": vehicle.critical_damping,
        "damper": vehicle.damper,
        "dampers": {name: {"kind": d.kind, **d.parameters,
                           "equivalent_linear_N_s_m": d.equivalent_linear()}
                    for name, d in vehicle.dampers.items()},
    }


# --- the model as the solver sees it ------------------------------------------------------------

KERNEL = integrator.build("halfcar", evaluate, N_STATE, N_OUTPUTS)


def initial_state(state=None, state_names=STATE_NAMES):
    """The run's initial state ``[q, q_dot]`` of a model with coordinates ``state_names``
    (default: the static equilibrium, zeros)."""
    n_state = 2 * len(state_names)
    x0 = np.zeros(n_state) if state is None else np.asarray(state, dtype=float)
    if x0.shape != (n_state,) or not np.all(np.isfinite(x0)):
        raise ValueError(f"initial_state must be {n_state} finite values "
                         f"[{', '.join(state_names)}, and their rates]")
    return x0


def apply_damper(vehicle, make):
    """The vehicle with the damper ``make(C_crit)`` on both struts (``make`` builds a
    :class:`~rollplane.damper.Damper` from the critical damping [N s/m] of the axle)."""
    return vehicle.with_damper(make(vehicle.critical_damping))


def damper_names(vehicle):
    """The run metadata's description of the dampers: the struts' damper name."""
    return vehicle.damper


# --- measured runs (rollplane.measured) ------------------------------------------------------------

MEASURED_INPUTS = ("z_0L", "z_0R", "a_y")   # the inputs a measured run gives (MODEL.md 7)
LEVEL_INPUTS = ()   # inputs kept as measured by a start trim (none: all from rest)
RUN_KINDS = {"road": "the road under each wheel (z_0L, z_0R) over time and/or the lateral "
                     "acceleration a_y"}
MEASURED_TIME_SPEED = 1.0   # [m/s]: a road measured in time is a table over x = t at 1 m/s


def measured_inputs(kind, t, signals, speed=None):
    """Keyword arguments of :func:`rollplane.simulate` that drive the model with measured inputs.

    A road elevation measured in time is a :class:`RoadProfile` over ``x = t`` read at
    :data:`MEASURED_TIME_SPEED`, so the tire damper sees the measured rate ``dz_0/dt``; the
    lateral acceleration a :class:`LateralProfile`. An input not given is zero.

    Parameters
    ----------
    kind : str
        A key of :data:`RUN_KINDS` (``road``).
    t : ndarray
        Uniform times from 0 [s].
    signals : dict of str to ndarray
        Some of :data:`MEASURED_INPUTS` on ``t`` (``z_0L``, ``z_0R`` [m], ``a_y`` [m/s^2]).
    speed : float, optional
        Not used: one axle sees the road as it is measured, whatever the speed.
    """
    if kind not in RUN_KINDS:
        raise ValueError(f"run kind {kind!r}: a half-car run is one of {', '.join(RUN_KINDS)}")
    zero = np.zeros_like(t)
    road = lateral = None
    if {"z_0L", "z_0R"} & set(signals):
        road = RoadProfile(x=t, z_left=signals.get("z_0L", zero),
                           z_right=signals.get("z_0R", zero))
    if "a_y" in signals:
        lateral = LateralProfile(t=t, a_y=signals["a_y"])
    return {"input": "road" if road is not None else "lateral", "road": road,
            "lateral": lateral, "speed": MEASURED_TIME_SPEED}
