"""Equations of motion of the full vehicle: heave, pitch, roll and four corners (FULLCAR.md).

One rigid sprung mass on two roll-plane axles. Each axle is the half-car axle of MODEL.md (two
double-wishbone corners, struts, anti-roll bar, tires with lift-off and lateral compliance) in its
transverse plane at the station ``x_a`` (forward from the CG: ``+a`` front, ``-b`` rear); the
axle's roll centre heaves by ``z_a = z_s - x_a sin(theta_s)`` (exact; ``z_s - x_a theta_s`` for the
paper preset) and rolls with the body (FULLCAR.md 2). The corner physics is the half-car's own,
:func:`rollplane.models.corner.axle_dynamics`, evaluated in each axle's local coordinates
``w = (z_a, phi_s, z_uL, z_uR)`` and mapped to ``q`` by the chain rule ``dz_a/dtheta_s =
-x_a cos(theta_s)``; ``d2z_a/dt2`` has the convective part ``x_a sin(theta_s) theta_s_dot^2``.

Generalized coordinates ``q = [z_s, theta_s, phi_s, z_uFL, z_uFR, z_uRL, z_uRR]``: roll-axis heave
at the CG station [m], pitch [rad, nose down positive], roll [rad, right side down positive],
wheel-centre heaves [m]; state ``x = [q, q_dot]`` (14). The compiled core works on one flat
parameter vector (layout ``P_*`` below; each axle block is the half-car's ``A_*`` block plus its
station, each corner block the half-car's ``S_*`` side block); :func:`parameter_vector` builds it
from a :class:`~rollplane.vehicle.FullVehicle`.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .. import damper as damper_mod
from .. import integrator
from .. import kinematics as kin
from . import corner
from . import halfcar as half
from ..inputs import (AccelerationProfile, LateralProfile, LongitudinalStep, RoadProfile,
                     RoundedPulse, RoundedStep, WheelProfiles)
from .corner import (LATERAL_NONE, LATERAL_STEADY, LATERAL_STEP, LATERAL_TABLE, PRESETS,
                    ROAD_NONE, ROAD_PULSE, ROAD_STEADY, ROAD_TABLE, STATUS_OK)

NAME = "full"
STATE_NAMES = ("z_s", "theta_s", "phi_s", "z_uFL", "z_uFR", "z_uRL", "z_uRR")
N_Q = len(STATE_NAMES)
N_STATE = 2 * N_Q
CORNERS = ("FL", "FR", "RL", "RR")
AXLES = ("front", "rear")
WHEELS = ("FL", "FR", "RL", "RR", "left", "right", "front", "rear", "all")

# --- parameter vector layout ---------------------------------------------------------------
P_PRESET = 0          # 0 exact, 1 paper
P_M_S = 1             # sprung mass [kg]
P_I_X = 2             # roll inertia about the CG [kg m^2]
P_I_Y = 3             # pitch inertia about the CG [kg m^2]
P_G = 4               # gravity [m/s^2]
P_G0Y, P_G0Z = 5, 6   # sprung CG at design (rear view) [m]
P_RA0Y, P_RA0Z = 7, 8  # the roll axis at the CG station at design [m]
P_SPEED = 9           # forward speed [m/s]
P_AY = 10             # lateral acceleration: kind, A_max [m/s^2], sigma [1/s], t0 [s]
P_AX = 14             # longitudinal acceleration: kind, A_x [m/s^2], sigma [1/s], t0 [s]
P_LLT0 = 18           # static longitudinal load transfer (F_front - F_rear) / total [-]
P_WHEELBASE = 19      # L [m]
N_GLOBAL = 20
A_X = corner.N_AXLE     # the axle's station from the CG, forward positive [m]
N_AXLE = corner.N_AXLE + 1
AXLE_OFFSET = (N_GLOBAL, N_GLOBAL + N_AXLE)                   # front, rear
CORNER_BASE = N_GLOBAL + 2 * N_AXLE
N_SIDE = corner.N_SIDE
CORNER_OFFSET = tuple(CORNER_BASE + k * N_SIDE for k in range(4))   # FL, FR, RL, RR
N_PARAMS = CORNER_BASE + 4 * N_SIDE
FRONT, REAR = 0, 1
RIG_TABLE_SPEED = 1.0   # [m/s]: a four-post rig's records are read in time (x = t at 1 m/s)

# --- output columns (one row per sample; FULLCAR.md 6) ---------------------------------------
_PER_CORNER = (
    # the order of rollplane.models.corner.axle_dynamics' ``cols`` (each quantity: FL, FR, RL, RR)
    ("z_u{c}", "m", "{w} wheel-centre vertical displacement"),
    ("z_u{c}_dot", "m/s", "{w} wheel vertical velocity"),
    ("camber_{c}_deg", "deg", "{w} camber variation, SAE (top out positive)"),
    ("y_u{c}", "m", "{w} wheel-centre lateral displacement"),
    ("s_{c}", "m", "{w} contact-patch lateral displacement"),
    ("dl_{c}", "m", "{w} strut deflection, compression positive"),
    ("dl_dot_{c}", "m/s", "{w} strut deflection rate, compression positive"),
    ("f_spring_{c}", "N", "{w} spring force (with preload), compression positive"),
    ("f_damper_{c}", "N", "{w} damper force, resisting compression positive"),
    ("F_t{c}", "N", "{w} tire vertical force"),
    ("contact_{c}", "-", "{w} tire in contact (1) or lifted (0)"),
    ("z_0{c}", "m", "road elevation under the {w} wheel"),
    ("phi_{c}", "rad", "{w} spindle angle (absolute, right side down positive)"),
    ("F_y{c}", "N", "{w} tire lateral force on the contact patch"),
    ("d_t{c}", "m", "{w} tire deflection"),
)
_WHEEL_WORDS = {"FL": "front-left", "FR": "front-right", "RL": "rear-left", "RR": "rear-right"}
OUTPUT_COLUMNS = (
    ("t", "s", "time"),
    ("z_s", "m", "roll-axis vertical displacement at the CG station"),
    ("theta_s", "rad", "pitch, nose down positive"),
    ("phi_s", "rad", "roll, right side down positive"),
    ("z_s_dot", "m/s", "roll-axis vertical velocity at the CG station"),
    ("theta_s_dot", "rad/s", "pitch rate"),
    ("phi_s_dot", "rad/s", "roll rate"),
    ("z_s_ddot", "m/s^2", "sprung-mass vertical acceleration (roll axis at the CG station)"),
    ("theta_s_ddot", "rad/s^2", "pitch acceleration"),
    ("phi_s_ddot", "rad/s^2", "roll acceleration"),
    ("pitch_deg", "deg", "pitch, nose down positive"),
    ("pitch_rate_deg_s", "deg/s", "pitch rate"),
    ("roll_deg", "deg", "roll"),
    ("roll_rate_deg_s", "deg/s", "roll rate"),
) + tuple((name.format(c=c), unit, text.format(w=_WHEEL_WORDS[c]))
          for name, unit, text in _PER_CORNER for c in CORNERS) + tuple(
    (f"z_u{c}_ddot", "m/s^2", f"{_WHEEL_WORDS[c]} wheel vertical acceleration") for c in CORNERS
) + (
    ("z_front", "m", "front roll-centre vertical displacement (negative: the front dives)"),
    ("z_rear", "m", "rear roll-centre vertical displacement"),
    ("theta_T_front", "rad", "front anti-roll-bar twist"),
    ("theta_T_rear", "rad", "rear anti-roll-bar twist"),
    ("nlt_front", "-", "front normalized load transfer |F_tFR - F_tFL| / (F_tFR + F_tFL)"),
    ("nlt_rear", "-", "rear normalized load transfer |F_tRR - F_tRL| / (F_tRR + F_tRL)"),
    ("llt", "-", "longitudinal load transfer (F_front - F_rear) / total, less its static value"),
    ("a_y", "m/s^2", "lateral acceleration input"),
    ("a_x", "m/s^2", "longitudinal acceleration input (negative: braking)"),
    ("z_G_ddot", "m/s^2", "sprung-mass CG vertical acceleration"),
    ("y_G_ddot", "m/s^2", "sprung-mass CG lateral acceleration"),
)
N_OUTPUTS = len(OUTPUT_COLUMNS)
COLUMN_INDEX = {name: i for i, (name, _, _) in enumerate(OUTPUT_COLUMNS)}
COL_T = COLUMN_INDEX["t"]
COL_Z_S = COLUMN_INDEX["z_s"]
COL_Z_S_DDOT = COLUMN_INDEX["z_s_ddot"]
COL_PITCH_DEG = COLUMN_INDEX["pitch_deg"]
COL_ROLL_DEG = COLUMN_INDEX["roll_deg"]
COL_Z_U_DDOT = COLUMN_INDEX["z_uFL_ddot"]
COL_Z_FRONT = COLUMN_INDEX["z_front"]
COL_THETA_T_FRONT = COLUMN_INDEX["theta_T_front"]
COL_NLT_FRONT = COLUMN_INDEX["nlt_front"]
COL_LLT = COLUMN_INDEX["llt"]
COL_A_Y = COLUMN_INDEX["a_y"]
COL_A_X = COLUMN_INDEX["a_x"]
COL_Z_G_DDOT = COLUMN_INDEX["z_G_ddot"]
COL_Y_G_DDOT = COLUMN_INDEX["y_G_ddot"]
# each axle's ``cols`` for axle_dynamics: the column of its left wheel for every quantity
FRONT_COLUMNS = tuple(COLUMN_INDEX[name.format(c="FL")] for name, _, _ in _PER_CORNER)
REAR_COLUMNS = tuple(COLUMN_INDEX[name.format(c="RL")] for name, _, _ in _PER_CORNER)
RAD2DEG = 180.0 / math.pi


# --- compiled core ---------------------------------------------------------------------------

# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def _dynamics(t, x, p, road, accel, row):
    """``M``, ``Q`` and ``h`` of the full vehicle at one state, on scalars (FULLCAR.md 2-3).

    Returns ``(status, chassis, coupling, wheels, force, conv, Gy, Gz, Gy_p, Gz_p, z_front,
    z_rear)`` with ``chassis`` the 3x3 block of ``(z_s, theta_s, phi_s)`` as its six lower-triangle
    entries, ``coupling`` the 4x3 wheel-chassis block (12 entries, row-major), ``wheels`` the four
    wheel diagonal entries (the wheels are coupled only through the chassis), ``force``/``conv``
    the 7 entries of ``Q``/``h``, the sprung CG and its roll derivatives, the axle heaves.
    """
    exact = p[P_PRESET] == 0.0
    z_s = x[0]
    theta = x[1]
    phi_s = x[2]
    z_s_dot = x[7]
    theta_dot = x[8]
    phi_s_dot = x[9]
    g = p[P_G]
    speed = p[P_SPEED]
    fill = row.shape[0] == N_OUTPUTS
    cos_phi_s = math.cos(phi_s) if exact else 1.0
    sin_phi_s = math.sin(phi_s) if exact else 0.0
    cos_theta = math.cos(theta) if exact else 1.0
    sin_theta = math.sin(theta) if exact else theta

    c_zz = c_tz = c_tt = c_pz = c_pt = c_pp = 0.0
    f_z = f_t = f_p = 0.0
    h_z = h_t = h_p = 0.0
    status = STATUS_OK
    z_front = 0.0
    z_rear = 0.0
    F_front = 0.0
    F_rear = 0.0
    # per wheel (FL, FR, RL, RR): coupling to (z_s, theta_s, phi_s), diagonal, force, conv
    b0z = b0t = b0p = b1z = b1t = b1p = b2z = b2t = b2p = b3z = b3t = b3p = 0.0
    d0 = d1 = d2 = d3 = 0.0
    q0 = q1 = q2 = q3 = 0.0
    k0 = k1 = k2 = k3 = 0.0
    for a in range(2):
        axle = N_GLOBAL + a * N_AXLE
        x_a = p[axle + A_X]
        # the axle's roll centre heaves with the body: z_a = z_s - x_a sin(theta) (FULLCAR.md 2)
        z_a = z_s - x_a * sin_theta
        dza_dtheta = -x_a * cos_theta
        z_a_dot = z_s_dot + dza_dtheta * theta_dot
        z_a_conv = x_a * sin_theta * theta_dot * theta_dot if exact else 0.0
        left = CORNER_BASE + 2 * a * N_SIDE
        wL = 3 + 2 * a
        cols = FRONT_COLUMNS if a == FRONT else REAR_COLUMNS
        (s, m_aa, m_pa, m_pp, m_La, m_Lp, m_LL, m_Ra, m_Rp, m_RR, Q_a, Q_p, Q_L, Q_R, hw_a, hw_p,
         h_L, h_R, F_tL, F_tR, theta_T) = corner.axle_dynamics(
            t, p, road, row, fill, cols, axle, left, left + N_SIDE, speed, g, z_a, phi_s, x[wL],
            x[wL + 1], z_a_dot, phi_s_dot, x[7 + wL], x[8 + wL], z_a_conv, exact, cos_phi_s,
            sin_phi_s)
        if s != STATUS_OK:
            status = s
            break
        T = dza_dtheta
        # the axle in the body's rows: chain rule w = (z_a, phi_s, z_u) -> q (FULLCAR.md 2)
        (c_zz, c_tz, c_tt, c_pz, c_pt, c_pp, f_z, f_t, f_p, h_z, h_t,
         h_p) = corner.add_axle_to_body(
            c_zz, c_tz, c_tt, c_pz, c_pt, c_pp, f_z, f_t, f_p, h_z, h_t, h_p,
            T, m_aa, m_pa, m_pp, Q_a, Q_p, hw_a, hw_p)
        if a == FRONT:
            b0z, b0t, b0p, d0, q0, k0 = m_La, T * m_La, m_Lp, m_LL, Q_L, h_L
            b1z, b1t, b1p, d1, q1, k1 = m_Ra, T * m_Ra, m_Rp, m_RR, Q_R, h_R
            z_front = z_a
            F_front = F_tL + F_tR
        else:
            b2z, b2t, b2p, d2, q2, k2 = m_La, T * m_La, m_Lp, m_LL, Q_L, h_L
            b3z, b3t, b3p, d3, q3, k3 = m_Ra, T * m_Ra, m_Rp, m_RR, Q_R, h_R
            z_rear = z_a
            F_rear = F_tL + F_tR
        if fill:
            row[COL_THETA_T_FRONT + a] = theta_T
            total = F_tL + F_tR
            row[COL_NLT_FRONT + a] = abs(F_tR - F_tL) / total if total > 0.0 else 1.0

    # sprung mass: CG rotating about the roll axis at the CG station (FULLCAR.md 2)
    a_y = corner.acceleration_at(t, p, P_AY, accel, 1)
    a_x = corner.acceleration_at(t, p, P_AX, accel, 2)
    (s_zz, s_pz, s_pp, Q_z, Q_p, hs_z, hs_p, Gy, Gz, Gy_p, Gz_p) = corner.sprung_body(
        p[P_M_S], p[P_I_X], p[P_G0Y], p[P_G0Z], p[P_RA0Y], p[P_RA0Z], z_s, phi_s, phi_s_dot, g,
        a_y, exact, cos_phi_s, sin_phi_s)
    c_zz += s_zz
    c_pz += s_pz
    c_pp += s_pp
    c_tt += p[P_I_Y]
    h_z += hs_z
    h_p += hs_p
    f_z += Q_z
    f_p += Q_p
    # the inertial load -m_s a_x at G pitches the body about the ground (FULLCAR.md 5)
    f_t -= p[P_M_S] * a_x * Gz

    if fill and status == STATUS_OK:
        row[COL_T] = t
        for i in range(3):
            row[COL_Z_S + i] = x[i]
            row[COL_Z_S + 3 + i] = x[7 + i]
        row[COL_PITCH_DEG] = theta * RAD2DEG
        row[COL_PITCH_DEG + 1] = theta_dot * RAD2DEG
        row[COL_ROLL_DEG] = phi_s * RAD2DEG
        row[COL_ROLL_DEG + 1] = phi_s_dot * RAD2DEG
        row[COL_Z_FRONT] = z_front
        row[COL_Z_FRONT + 1] = z_rear
        total = F_front + F_rear
        row[COL_LLT] = ((F_front - F_rear) / total if total > 0.0 else 0.0) - p[P_LLT0]
        row[COL_A_Y] = a_y
        row[COL_A_X] = a_x
    return (status, c_zz, c_tz, c_tt, c_pz, c_pt, c_pp,
            b0z, b0t, b0p, b1z, b1t, b1p, b2z, b2t, b2p, b3z, b3t, b3p, d0, d1, d2, d3,
            f_z, f_t, f_p, q0, q1, q2, q3, h_z, h_t, h_p, k0, k1, k2, k3, Gy, Gz, Gy_p, Gz_p)


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def _solve_mass(c_zz, c_tz, c_tt, c_pz, c_pt, c_pp, b0z, b0t, b0p, b1z, b1t, b1p, b2z, b2t, b2p,
                b3z, b3t, b3p, d0, d1, d2, d3, r_z, r_t, r_p, r0, r1, r2, r3):
    """Solve ``M q_ddot = r`` for the full vehicle's mass matrix, exploiting its structure.

    The four wheel coordinates are coupled only through the chassis, so their rows are eliminated
    first (four divisions) and the 3x3 Schur complement on ``(z_s, theta_s, phi_s)`` is solved by
    Cholesky. A matrix that is not positive definite gives NaN (the integrator's finiteness check
    then stops the run).
    """
    nan = math.nan
    if not (d0 > 0.0 and d1 > 0.0 and d2 > 0.0 and d3 > 0.0):
        return nan, nan, nan, nan, nan, nan, nan
    i0 = 1.0 / d0
    i1 = 1.0 / d1
    i2 = 1.0 / d2
    i3 = 1.0 / d3
    # S = C - B^T D^-1 B, c = r_c - B^T D^-1 r_w
    s_zz = c_zz - b0z * b0z * i0 - b1z * b1z * i1 - b2z * b2z * i2 - b3z * b3z * i3
    s_tz = c_tz - b0t * b0z * i0 - b1t * b1z * i1 - b2t * b2z * i2 - b3t * b3z * i3
    s_tt = c_tt - b0t * b0t * i0 - b1t * b1t * i1 - b2t * b2t * i2 - b3t * b3t * i3
    s_pz = c_pz - b0p * b0z * i0 - b1p * b1z * i1 - b2p * b2z * i2 - b3p * b3z * i3
    s_pt = c_pt - b0p * b0t * i0 - b1p * b1t * i1 - b2p * b2t * i2 - b3p * b3t * i3
    s_pp = c_pp - b0p * b0p * i0 - b1p * b1p * i1 - b2p * b2p * i2 - b3p * b3p * i3
    u0 = r0 * i0
    u1 = r1 * i1
    u2 = r2 * i2
    u3 = r3 * i3
    c_z = r_z - b0z * u0 - b1z * u1 - b2z * u2 - b3z * u3
    c_t = r_t - b0t * u0 - b1t * u1 - b2t * u2 - b3t * u3
    c_p = r_p - b0p * u0 - b1p * u1 - b2p * u2 - b3p * u3
    # Cholesky of the 3x3 SPD Schur complement
    if not s_zz > 0.0:
        return nan, nan, nan, nan, nan, nan, nan
    l00 = math.sqrt(s_zz)
    l10 = s_tz / l00
    l20 = s_pz / l00
    a11 = s_tt - l10 * l10
    if not a11 > 0.0:
        return nan, nan, nan, nan, nan, nan, nan
    l11 = math.sqrt(a11)
    l21 = (s_pt - l20 * l10) / l11
    a22 = s_pp - l20 * l20 - l21 * l21
    if not a22 > 0.0:
        return nan, nan, nan, nan, nan, nan, nan
    l22 = math.sqrt(a22)
    y0 = c_z / l00
    y1 = (c_t - l10 * y0) / l11
    y2 = (c_p - l20 * y0 - l21 * y1) / l22
    x_p = y2 / l22
    x_t = (y1 - l21 * x_p) / l11
    x_z = (y0 - l10 * x_t - l20 * x_p) / l00
    w0 = (r0 - b0z * x_z - b0t * x_t - b0p * x_p) * i0
    w1 = (r1 - b1z * x_z - b1t * x_t - b1p * x_p) * i1
    w2 = (r2 - b2z * x_z - b2t * x_t - b2p * x_p) * i2
    w3 = (r3 - b3z * x_z - b3t * x_t - b3p * x_p) * i3
    return x_z, x_t, x_p, w0, w1, w2, w3


@njit(cache=True)
def evaluate(t, x, p, road, accel, xdot, work, row):
    """State derivative ``x_dot = [q_dot, M^-1 (Q - h)]``, and optionally every output measure.

    Parameters
    ----------
    t : float
        Time [s].
    x : ndarray (14,)
        State ``[q, q_dot]`` (SI).
    p : ndarray
        Parameter vector (:func:`parameter_vector`).
    road, accel : ndarray
        Road-profile table (5 x n) and acceleration table ``[t, a_y, a_x]`` (3 x n).
    xdot : ndarray (14,)
        Output: the state derivative.
    work : ndarray
        Scratch space (unused; the integrator's interface).
    row : ndarray
        Output measures if ``row.shape[0] == N_OUTPUTS`` (an empty array skips them).

    Returns
    -------
    int
        Model status (``STATUS_OK`` when the state is valid).
    """
    (status, c_zz, c_tz, c_tt, c_pz, c_pt, c_pp,
     b0z, b0t, b0p, b1z, b1t, b1p, b2z, b2t, b2p, b3z, b3t, b3p, d0, d1, d2, d3,
     f_z, f_t, f_p, q0, q1, q2, q3, h_z, h_t, h_p, k0, k1, k2, k3,
     Gy, Gz, Gy_p, Gz_p) = _dynamics(t, x, p, road, accel, row)
    if status != STATUS_OK:
        return status
    a_z, a_t, a_p, a0, a1, a2, a3 = _solve_mass(
        c_zz, c_tz, c_tt, c_pz, c_pt, c_pp, b0z, b0t, b0p, b1z, b1t, b1p, b2z, b2t, b2p,
        b3z, b3t, b3p, d0, d1, d2, d3, f_z - h_z, f_t - h_t, f_p - h_p, q0 - k0, q1 - k1,
        q2 - k2, q3 - k3)
    for i in range(N_Q):
        xdot[i] = x[N_Q + i]
    xdot[7] = a_z
    xdot[8] = a_t
    xdot[9] = a_p
    xdot[10] = a0
    xdot[11] = a1
    xdot[12] = a2
    xdot[13] = a3
    if row.shape[0] == N_OUTPUTS:
        row[COL_Z_S_DDOT] = a_z
        row[COL_Z_S_DDOT + 1] = a_t
        row[COL_Z_S_DDOT + 2] = a_p
        row[COL_Z_U_DDOT] = a0
        row[COL_Z_U_DDOT + 1] = a1
        row[COL_Z_U_DDOT + 2] = a2
        row[COL_Z_U_DDOT + 3] = a3
        w2 = x[9] * x[9] if p[P_PRESET] == 0.0 else 0.0
        row[COL_Z_G_DDOT] = a_z + Gz_p * a_p - (Gz - p[P_RA0Z] - x[0]) * w2
        row[COL_Y_G_DDOT] = Gy_p * a_p - (Gy - p[P_RA0Y]) * w2
    return STATUS_OK


@njit(cache=True)
def mass_matrix(t, x, p, road, accel, mass, force, conv):
    """Assemble the full ``M(q)`` (7x7), ``Q`` and ``h`` at one state (analysis and tests).

    Returns the model status; the outputs are written into ``mass``, ``force`` and ``conv``.
    """
    (status, c_zz, c_tz, c_tt, c_pz, c_pt, c_pp,
     b0z, b0t, b0p, b1z, b1t, b1p, b2z, b2t, b2p, b3z, b3t, b3p, d0, d1, d2, d3,
     f_z, f_t, f_p, q0, q1, q2, q3, h_z, h_t, h_p, k0, k1, k2, k3,
     Gy, Gz, Gy_p, Gz_p) = _dynamics(t, x, p, road, accel, np.empty(0))
    if status != STATUS_OK:
        return status
    mass[:, :] = 0.0
    mass[0, 0] = c_zz
    mass[1, 0] = mass[0, 1] = c_tz
    mass[1, 1] = c_tt
    mass[2, 0] = mass[0, 2] = c_pz
    mass[2, 1] = mass[1, 2] = c_pt
    mass[2, 2] = c_pp
    coupling = ((b0z, b0t, b0p), (b1z, b1t, b1p), (b2z, b2t, b2p), (b3z, b3t, b3p))
    diagonal = (d0, d1, d2, d3)
    for k in range(4):
        for j in range(3):
            mass[3 + k, j] = mass[j, 3 + k] = coupling[k][j]
        mass[3 + k, 3 + k] = diagonal[k]
    forces = (f_z, f_t, f_p, q0, q1, q2, q3)
    convs = (h_z, h_t, h_p, k0, k1, k2, k3)
    for i in range(7):
        force[i] = forces[i]
        conv[i] = convs[i]
    return STATUS_OK


@njit(cache=True)
def energies(t, x, p, road):
    """Kinetic and potential energy ``(T, U)`` [J] at one state (FULLCAR.md 3).

    ``T = 1/2 q_dot^T M(q) q_dot``; ``U`` = strut springs + tire vertical and lateral springs (in
    contact) + anti-roll bars + gravity (``m_s G_z + sum m_u C_kz``).
    """
    exact = p[P_PRESET] == 0.0
    mass = np.zeros((7, 7))
    force = np.zeros(7)
    conv = np.zeros(7)
    accel = np.zeros((3, 2))
    accel[0, 1] = 1.0
    row = np.zeros(N_OUTPUTS)
    xdot = np.zeros(N_STATE)
    mass_matrix(t, x, p, road, accel, mass, force, conv)
    evaluate(t, x, p, road, accel, xdot, np.empty(0), row)
    kinetic = 0.0
    for i in range(7):
        for j in range(7):
            kinetic += 0.5 * x[7 + i] * mass[i, j] * x[7 + j]
    g = p[P_G]
    Gy, Gz, Gy_p, Gz_p = kin.chassis_point(p[P_G0Y], p[P_G0Z], p[P_RA0Y], p[P_RA0Z], x[0], x[2],
                                           exact)
    potential = p[P_M_S] * g * Gz
    for k in range(4):
        potential += corner.corner_potential(p, CORNER_OFFSET[k], x[3 + k],
                                           row[FRONT_COLUMNS[5] + k], row[FRONT_COLUMNS[14] + k],
                                           row[FRONT_COLUMNS[4] + k], g)
    for a in range(2):
        theta_T = row[COL_THETA_T_FRONT + a]
        potential += 0.5 * p[AXLE_OFFSET[a] + corner.A_K_TB] * theta_T * theta_T
    return kinetic, potential


@njit(cache=True)
def next_input_change(t, p):
    """The next time after ``t`` at which an input starts [s] (``inf`` if none): a rear wheel
    meeting a road pulse or profile ``L / V`` after the front one, or a delayed step."""
    soon = t + 1e-9 * max(1.0, t)
    best = math.inf
    for k in range(4):
        off = CORNER_OFFSET[k]
        kind = p[off + corner.S_ROAD_KIND]
        t0 = p[off + corner.S_ROAD_T0]
        if (kind == ROAD_PULSE or kind == ROAD_TABLE) and soon < t0 < best:
            best = t0
    for base in (P_AY, P_AX):
        t0 = p[base + 3]
        if (p[base] == LATERAL_STEP or p[base] == LATERAL_TABLE) and soon < t0 < best:
            best = t0
    return best


# --- Python layer: parameters, statics, derived data -------------------------------------------

def roll_axis(vehicle):
    """The roll axis at the CG station at design, ``(y, z)`` [m]: the line through the two axles'
    roll centres, ``(b Rc_f0 + a Rc_r0) / L`` (FULLCAR.md 2; its ``y`` is zero for symmetric
    axles, as FULLCAR.md writes it)."""
    return roll_axis_at(vehicle, 0.0)


def axle_loads(vehicle):
    """Sprung weight carried by each axle at rest, ``(front, rear)`` [N]: the lever rule,
    ``m_s g b / L`` and ``m_s g a / L`` (FULLCAR.md 3)."""
    a, b = vehicle.sprung.a, vehicle.sprung.b
    weight = vehicle.sprung.mass * vehicle.gravity
    return weight * b / (a + b), weight * a / (a + b)


def static_equilibrium(vehicle):
    """Spring preloads and static tire deflections that make ``q = 0`` an equilibrium.

    FULLCAR.md 3: the body's three equations at rest (heave, pitch, roll) cannot fix four
    preloads alone (a four-wheeled body is statically indeterminate: warp), so the sprung weight
    is split between the axles by the lever rule, and each axle carries its share as a half-car
    axle carries its sprung weight: at the CG, with the roll moment of a laterally off-centre CG
    about that axle's own roll centre; its preloads and tire loads then follow from its own corner
    equations (MODEL.md 6, :func:`rollplane.models.corner.axle_static_equilibrium`, the same rule as
    :func:`rollplane.vehicle.axle_half_car`). The body's pitch and roll equations balance by
    construction.

    Returns
    -------
    tuple of StaticEquilibrium
        ``(front, rear)``, each per side ``(left, right)``.
    """
    gy, gz = vehicle.sprung.cg
    statics = []
    for axle, load in zip((vehicle.front, vehicle.rear), axle_loads(vehicle)):
        rcy, rcz = axle.roll_centre
        _, _, _, Gz_p = kin.chassis_point(gy, gz, rcy, rcz, 0.0, 0.0, True)
        statics.append(corner.axle_static_equilibrium(axle, load, load * Gz_p, vehicle.gravity,
                                                    f"axles.{axle.name}.corners"))
    return tuple(statics)


def parameter_vector(vehicle, preset="exact", *, road=None, lateral=None, longitudinal=None,
                     speed=0.0, tire_damping=True, dampers=None, statics=None):
    """The compiled model's parameter vector for one run of a full vehicle.

    Parameters
    ----------
    vehicle : FullVehicle
    preset : {"exact", "paper"}
    road : RoundedPulse or RoadProfile or None
        Road input (see :func:`set_road`).
    lateral : RoundedStep, LateralProfile, AccelerationProfile or None
        Lateral acceleration, starting at ``t = 0``.
    longitudinal : LongitudinalStep, AccelerationProfile or None
        Longitudinal acceleration, starting at ``t = 0``.
    speed : float
        Forward speed [m/s].
    tire_damping : bool
        Include the tire vertical damping ``C_t``.
    dampers : tuple of Damper, optional
        ``(FL, FR, RL, RR)`` strut dampers; default: the vehicle's.
    statics : tuple of StaticEquilibrium, optional
        Precomputed :func:`static_equilibrium` (saves time in sweeps).

    Returns
    -------
    ndarray
        ``N_PARAMS`` float64 values.
    """
    if preset not in PRESETS:
        raise ValueError(f"preset must be one of {PRESETS}, got {preset!r}")
    statics = statics or static_equilibrium(vehicle)
    sprung = vehicle.sprung
    p = np.zeros(N_PARAMS)
    p[P_PRESET] = PRESETS.index(preset)
    p[P_M_S] = sprung.mass
    p[P_I_X] = sprung.roll_inertia
    p[P_I_Y] = sprung.pitch_inertia
    p[P_G] = vehicle.gravity
    p[P_G0Y], p[P_G0Z] = sprung.cg
    p[P_RA0Y], p[P_RA0Z] = roll_axis(vehicle)
    p[P_WHEELBASE] = sprung.a + sprung.b
    loads = [sum(s.tire_load) for s in statics]
    p[P_LLT0] = (loads[FRONT] - loads[REAR]) / (loads[FRONT] + loads[REAR])
    if dampers is None:
        dampers = tuple(axle.corner_damper(side) for axle in (vehicle.front, vehicle.rear)
                        for side in ("left", "right"))
    for a, axle in enumerate((vehicle.front, vehicle.rear)):
        p[AXLE_OFFSET[a] + A_X] = axle.x
        corner.write_axle(p, AXLE_OFFSET[a], CORNER_OFFSET[2 * a:2 * a + 2], axle, statics[a],
                        dampers[2 * a:2 * a + 2], tire_damping)
    return set_inputs(p, road=road, lateral=lateral, longitudinal=longitudinal, speed=speed)


def set_inputs(p, *, road=None, lateral=None, longitudinal=None, speed=0.0):
    """Write a run's inputs and speed [m/s] into ``p`` (in place; returns it).

    On a four-post rig (:class:`~rollplane.inputs.WheelProfiles`) the vehicle stands still and
    the posts' records are tables in time, read at :data:`RIG_TABLE_SPEED`; ``speed`` then does
    not apply (it only reads roads in this model).
    """
    if isinstance(road, WheelProfiles):
        speed = RIG_TABLE_SPEED
    p[P_SPEED] = speed
    set_road(p, road, speed)
    set_accelerations(p, lateral, longitudinal)
    return p


# which corners a pulse under ``wheel`` reaches first (t = 0) and, with the wheelbase delay, after
# L / V (the rear wheels on the same tracks; FULLCAR.md 5)
_PULSE_FIRST = {"FL": ("FL",), "FR": ("FR",), "RL": ("RL",), "RR": ("RR",),
                "left": ("FL",), "right": ("FR",), "front": ("FL", "FR"), "rear": ("RL", "RR"),
                "all": ("FL", "FR")}
_PULSE_AT_ONCE = {"FL": ("FL",), "FR": ("FR",), "RL": ("RL",), "RR": ("RR",),
                  "left": ("FL", "RL"), "right": ("FR", "RR"), "front": ("FL", "FR"),
                  "rear": ("RL", "RR"), "all": CORNERS}
_BEHIND = {"FL": "RL", "FR": "RR"}


def set_road(p, road, speed):
    """Write a road input into ``p``.

    A :class:`RoundedPulse` under ``wheel`` (FL, FR, RL, RR, left, right, front, rear, all):
    with ``wheelbase_delay`` (default) the feature lies on the road, so the front wheel(s) of the
    named track(s) meet it at ``t = 0`` and the rear wheel(s) of the same track(s) ``L / V``
    later; a rear wheel's pulse is met by that wheel only. Without it, only the named wheels see
    the pulse, all at ``t = 0``. :class:`WheelProfiles` (a four-post rig, read at ``speed`` =
    :data:`RIG_TABLE_SPEED`): every wheel on its own post's record from ``t = 0``; the rear
    wheels start down their track by the rear record's offset
    (:meth:`WheelProfiles.rear_offset`). A :class:`RoadProfile`: the front wheels start on it at
    ``t = 0``, the rear wheels run on the same two tracks ``L / V`` later.
    """
    delay = p[P_WHEELBASE] / speed if speed > 0.0 else 0.0
    for k in range(4):
        off = CORNER_OFFSET[k]
        p[off + corner.S_ROAD_KIND] = ROAD_NONE
        p[off + corner.S_ROAD_AMP] = 0.0
        p[off + corner.S_ROAD_LENGTH] = 1.0
        p[off + corner.S_ROAD_T0] = 0.0
    if isinstance(road, RoundedPulse):
        if road.wheel not in WHEELS:
            raise ValueError(f"wheel {road.wheel!r} is not a wheel of a full vehicle (one of "
                             f"{', '.join(WHEELS)})")
        if road.wheelbase_delay:
            first = _PULSE_FIRST[road.wheel]
            later = tuple(_BEHIND[c] for c in first if c in _BEHIND)
        else:
            first = _PULSE_AT_ONCE[road.wheel]
            later = ()
        for corners, t0 in ((first, 0.0), (later, delay)):
            for c in corners:
                off = CORNER_OFFSET[CORNERS.index(c)]
                p[off + corner.S_ROAD_KIND] = ROAD_PULSE
                p[off + corner.S_ROAD_AMP] = road.amplitude
                p[off + corner.S_ROAD_LENGTH] = road.length
                p[off + corner.S_ROAD_T0] = t0
    elif isinstance(road, WheelProfiles):
        rear_start = -road.rear_offset() / speed
        for k in range(4):
            off = CORNER_OFFSET[k]
            p[off + corner.S_ROAD_KIND] = ROAD_TABLE
            p[off + corner.S_ROAD_T0] = 0.0 if k < 2 else rear_start
    elif isinstance(road, RoadProfile):
        for k in range(4):
            off = CORNER_OFFSET[k]
            p[off + corner.S_ROAD_KIND] = ROAD_TABLE
            p[off + corner.S_ROAD_T0] = 0.0 if k < 2 else delay
    elif road is not None:
        raise TypeError(f"road must be a RoundedPulse, RoadProfile or WheelProfiles, got "
                        f"{type(road).__name__}")


def _acceleration_profile(lateral, longitudinal):
    """The one acceleration table of a run (a lateral and a longitudinal profile must be one)."""
    profiles = [x for x in (lateral, longitudinal)
                if isinstance(x, (LateralProfile, AccelerationProfile))]
    if len(profiles) == 2 and profiles[0] is not profiles[1]:
        raise ValueError("lateral and longitudinal tables of one run must be one "
                         "AccelerationProfile(t, a_y=..., a_x=...)")
    if not profiles:
        return None
    profile = profiles[0]
    if isinstance(profile, LateralProfile):
        return AccelerationProfile(profile.t, a_y=profile.a_y)
    return profile


def set_accelerations(p, lateral, longitudinal):
    """Write the lateral and longitudinal acceleration inputs into ``p``.

    ``lateral``: None, :class:`RoundedStep`, :class:`LateralProfile` or
    :class:`AccelerationProfile`; ``longitudinal``: None, :class:`LongitudinalStep` or
    :class:`AccelerationProfile`. An acceleration profile given as either drives every channel it
    has (a combined table, e.g. braking in a turn).
    """
    if lateral is not None and not isinstance(lateral, (RoundedStep, LateralProfile,
                                                        AccelerationProfile)):
        raise TypeError(f"lateral must be a RoundedStep, LateralProfile or AccelerationProfile, "
                        f"got {type(lateral).__name__}")
    if longitudinal is not None and not isinstance(longitudinal, (LongitudinalStep,
                                                                  AccelerationProfile)):
        raise TypeError(f"longitudinal must be a LongitudinalStep or AccelerationProfile, "
                        f"got {type(longitudinal).__name__}")
    profile = _acceleration_profile(lateral, longitudinal)
    for base, step, channel in ((P_AY, lateral, "a_y"), (P_AX, longitudinal, "a_x")):
        p[base:base + 4] = (LATERAL_NONE, 0.0, 1.0, 0.0)
        if isinstance(step, (RoundedStep, LongitudinalStep)):
            p[base] = LATERAL_STEP
            p[base + 1] = step.a_max
            p[base + 2] = step.sigma
        elif profile is not None and getattr(profile, channel) is not None:
            p[base] = LATERAL_TABLE


def input_tables(road=None, lateral=None, longitudinal=None):
    """The road (5 x n) and acceleration (3 x n: ``[t, a_y, a_x]``) tables (dummies if unused)."""
    tabled = isinstance(road, (RoadProfile, WheelProfiles))
    road_table = road.table() if tabled else np.zeros((5, 2))
    if not tabled:
        road_table[0, 1] = 1.0
    profile = _acceleration_profile(lateral, longitudinal)
    if profile is None:
        accel_table = np.zeros((3, 2))
        accel_table[0, 1] = 1.0
    else:
        accel_table = profile.table()
    return road_table, accel_table


def set_steady_inputs(p, z0=(0.0,) * 4, z0_dot=(0.0,) * 4, a_y=0.0, a_x=0.0):
    """Hold the road under each wheel (FL, FR, RL, RR) at ``z0`` [m] moving at ``z0_dot`` [m/s]
    and the accelerations at ``a_y``, ``a_x`` [m/s^2] (operating points and linearization);
    modifies ``p`` in place and returns it."""
    for k in range(4):
        off = CORNER_OFFSET[k]
        p[off + corner.S_ROAD_KIND] = ROAD_STEADY
        p[off + corner.S_ROAD_Z0] = z0[k]
        p[off + corner.S_ROAD_Z0_DOT] = z0_dot[k]
    p[P_AY] = LATERAL_STEADY
    p[P_AY + 1] = a_y
    p[P_AX] = LATERAL_STEADY
    p[P_AX + 1] = a_x
    return p


def without_damping(p):
    """A copy of ``p`` with the strut dampers and the tire damping removed (energy checks)."""
    q = p.copy()
    for off in CORNER_OFFSET:
        q[off + corner.S_C_T] = 0.0
        q[off + corner.S_DAMPER_F:off + corner.S_DAMPER_F + damper_mod.MAX_TABLE_POINTS] = 0.0
    return q


def system_matrices(vehicle, preset, x, t=0.0, p=None):
    """``M(q)`` (7x7), ``Q(q, q_dot, t)`` and ``h(q, q_dot)`` at a state, for analysis and tests."""
    p = parameter_vector(vehicle, preset) if p is None else p
    road, accel = input_tables()
    mass = np.zeros((7, 7))
    force = np.zeros(7)
    conv = np.zeros(7)
    status = mass_matrix(t, np.asarray(x, dtype=float), p, road, accel, mass, force, conv)
    if status != STATUS_OK:
        raise ValueError(f"the linkage cannot assemble at state {list(x)}")
    return mass, force, conv


def initial_state(state=None):
    """The run's initial state ``[q, q_dot]`` (default: the static equilibrium, zeros)."""
    return half.initial_state(state, STATE_NAMES)


def apply_damper(vehicle, make):
    """The vehicle with the damper ``make(C_crit)`` on every strut, built on each axle's own
    critical damping [N s/m]."""
    for axle in (vehicle.front, vehicle.rear):
        vehicle = vehicle.with_damper(make(axle.critical_damping), axle=axle.name)
    return vehicle


def set_dampers(p, vehicle):
    """Write the strut dampers of ``vehicle`` (each corner's) into ``p`` (in place; returns it):
    all that a damper changes in :func:`parameter_vector`, so that a sweep over the dampers of
    one vehicle builds the rest once (:func:`rollplane.solve.prepare`)."""
    for a, axle in enumerate((vehicle.front, vehicle.rear)):
        for side, name in enumerate(("left", "right")):
            corner.write_damper(p, CORNER_OFFSET[2 * a + side], axle.corner_damper(name))
    return p


def damper_names(vehicle):
    """The run metadata's description of the dampers: one name, or the front and rear ones."""
    front, rear = vehicle.front.damper, vehicle.rear.damper
    return front if front == rear else f"front {front}, rear {rear}"


def derived_data(vehicle):
    """Derived data of a full vehicle for reports and ``rollplane info`` (SI, keys name the unit).

    Per corner: motion ratio, spring free length and preload, static tire deflection and load;
    per axle: roll centre, the static axle load (the ride rates per wheel and ride frequencies of
    the linearized model, FULLCAR.md 7.5, are :func:`rollplane.linear.ride_rates`; ``rollplane
    info`` adds them).
    """
    statics = static_equilibrium(vehicle)
    sprung = vehicle.sprung
    corners = {}
    axles = {}
    for a, axle in enumerate((vehicle.front, vehicle.rear)):
        s = statics[a]
        for side, letter in enumerate("LR"):
            code = ("F" if a == FRONT else "R") + letter
            corners[code] = {
                "motion_ratio": s.motion_ratio[side],
                "strut_length_design_m": s.strut_length[side],
                "spring_free_length_m": s.spring_free_length[side],
                "spring_preload_N": s.spring_preload[side],
                "static_tire_deflection_m": s.tire_deflection[side],
                "static_tire_load_N": s.tire_load[side],
                "spring_rate_N_m": axle.corner(("left", "right")[side]).spring_rate,
            }
        axles[axle.name] = {
            "x_m": axle.x,
            "roll_centre_y_m": axle.roll_centre[0],
            "roll_centre_height_m": axle.roll_centre[1],
            "static_load_N": sum(s.tire_load),
            "track_m": 2.0 * axle.half_track,
            "critical_damping_N_s_m": axle.critical_damping,
            "damper": axle.damper,
            "anti_roll_bar_N_m_rad": axle.anti_roll_bar.stiffness,
        }
    return {
        "name": vehicle.name,
        "source": vehicle.source,
        "model": NAME,
        "sprung_mass_kg": sprung.mass,
        "roll_inertia_kg_m2": sprung.roll_inertia,
        "pitch_inertia_kg_m2": sprung.pitch_inertia,
        "cg_height_m": sprung.cg[1],
        "cg_to_front_axle_m": sprung.a,
        "cg_to_rear_axle_m": sprung.b,
        "wheelbase_m": sprung.a + sprung.b,
        "roll_axis_height_at_cg_m": roll_axis(vehicle)[1],
        "total_mass_kg": sprung.mass + sum(axle.corner(side).unsprung_mass
                                           for axle in (vehicle.front, vehicle.rear)
                                           for side in ("left", "right")),
        "axles": axles,
        "corners": corners,
    }


# --- the model as the solver sees it ------------------------------------------------------------

KERNEL = integrator.build("fullcar", evaluate, N_STATE, N_OUTPUTS, next_input_change)


# --- body points (ride measures, FULLCAR.md 6) -------------------------------------------------

def roll_axis_at(vehicle, x):
    """The roll axis at the station ``x`` [m] (forward of the CG) at design, ``(y, z)`` [m].

    The line through the axles' roll centres (FULLCAR.md 2): ``Rc_r0 + (x + b) / L (Rc_f0 -
    Rc_r0)``; it is :func:`roll_axis` at ``x = 0`` and each axle's roll centre at its station. A
    body point at ``x`` rotates about it in roll and heaves with it by ``z_s - x sin(theta_s)``
    (:func:`rollplane.measures.chassis_point_motion`).
    """
    a, b = vehicle.sprung.a, vehicle.sprung.b
    front, rear = vehicle.front.roll_centre, vehicle.rear.roll_centre
    u = (float(x) + b) / (a + b)
    return (rear[0] + u * (front[0] - rear[0]), rear[1] + u * (front[1] - rear[1]))


# --- measured runs (rollplane.measured) ------------------------------------------------------------

MEASURED_INPUTS = ("z_0FL", "z_0FR", "z_0RL", "z_0RR", "a_y", "a_x")   # FULLCAR.md 5
LEVEL_INPUTS = ()   # inputs kept as measured by a start trim (none: all from rest)
RUN_KINDS = {
    "rig": "a four-post rig: each wheel on its own post's record z_0FL, z_0FR, z_0RL, z_0RR "
           "(no wheelbase delay; the vehicle stands still)",
    "road": "a road run at constant speed: the road measured under the front wheels (z_0FL, "
            "z_0FR), the rear wheels on the same tracks L / V later",
}


def measured_inputs(kind, t, signals, speed=None):
    """Keyword arguments of :func:`rollplane.simulate` that drive the model with measured inputs.

    ``rig``: a :class:`~rollplane.inputs.WheelProfiles` of the four posts (a post not given
    stays at zero). ``road``: a :class:`~rollplane.inputs.RoadProfile` over ``x = V t`` under the
    front wheels, read at ``V``, so that the rear wheels meet it ``L / V`` later (FULLCAR.md 5).
    Either with the accelerations ``a_y``, ``a_x`` as an
    :class:`~rollplane.inputs.AccelerationProfile` when given.

    Parameters
    ----------
    kind : str
        A key of :data:`RUN_KINDS`.
    t : ndarray
        Uniform times from 0 [s].
    signals : dict of str to ndarray
        Some of :data:`MEASURED_INPUTS` on ``t`` ([m], [m/s^2]).
    speed : float, optional
        Forward speed of a road run [m/s] (required there; not used on a rig).
    """
    if kind not in RUN_KINDS:
        raise ValueError(f"run kind {kind!r}: a full-vehicle run is one of "
                         f"{', '.join(RUN_KINDS)}")
    zero = np.zeros_like(t)
    road = accel = None
    if "a_y" in signals or "a_x" in signals:
        accel = AccelerationProfile(t, a_y=signals.get("a_y"), a_x=signals.get("a_x"))
    if kind == "rig":
        if any(f"z_0{c}" in signals for c in CORNERS):
            road = WheelProfiles(t, *(signals.get(f"z_0{c}", zero) for c in CORNERS))
        speed = RIG_TABLE_SPEED
    else:
        rear = [f"z_0{c}" for c in ("RL", "RR") if f"z_0{c}" in signals]
        if rear:
            raise ValueError(f"a road run's rear wheels follow the front wheels' road L / V "
                             f"later: {', '.join(rear)} is measured, not an input (a run with "
                             "each wheel's own input is kind 'rig')")
        if not (isinstance(speed, (int, float)) and math.isfinite(speed) and speed > 0):
            raise ValueError(f"a road run needs its forward speed > 0 [m/s], got {speed!r}")
        if {"z_0FL", "z_0FR"} & set(signals):
            road = RoadProfile(x=speed * t, z_left=signals.get("z_0FL", zero),
                               z_right=signals.get("z_0FR", zero))
    if road is None and accel is None:
        raise ValueError(f"no input measured: give one of {', '.join(MEASURED_INPUTS)}")
    if road is not None:
        name = "road"
    else:
        name = "lateral" if accel is not None and accel.a_y is not None else "braking"
    return {"input": name, "road": road, "lateral": accel, "longitudinal": accel,
            "speed": float(speed)}
