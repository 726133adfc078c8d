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
from dataclasses import dataclass

import numpy as np
from numba import njit

from . import damper as damper_mod
from . import integrator
from . import kinematics as kin
from .inputs import (LateralProfile, RoadProfile, RoundedPulse, RoundedStep, profile_elevation,
                     rounded_pulse, rounded_step, series_value)
from .tire import tire_lateral_force, tire_vertical_force

PRESETS = ("exact", "paper")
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

# one axle's block (offsets from its start): the roll-plane axle of MODEL.md 4.4 and 3.2
A_K_TB = 0            # anti-roll-bar rate [N m/rad]
A_L_T = 1             # anti-roll-bar lever [m]
A_THETA0 = 2          # design lever-height difference [m]
A_RC0Y, A_RC0Z = 3, 4  # the axle's roll centre at design [m]
N_AXLE = 5

S_GEO = 0                       # kinematics geometry block (kin.N_GEO entries)
S_M_U = kin.N_GEO               # unsprung mass [kg]
S_I_UX = S_M_U + 1              # spindle inertia [kg m^2]
S_K_S = S_M_U + 2               # spring rate [N/m]
S_K_T = S_M_U + 3               # tire vertical stiffness [N/m]
S_C_T = S_M_U + 4               # tire vertical damping [N s/m]
S_K_TL = S_M_U + 5              # tire lateral stiffness [N/m]
S_L_FREE = S_M_U + 6            # spring free length [m]
S_DELTA_U = S_M_U + 7           # static tire deflection [m]
S_ROAD_KIND = S_M_U + 8         # 0 none, 1 rounded pulse, 2 profile table, 3 steady
S_ROAD_AMP = S_M_U + 9          # pulse amplitude [m]
S_ROAD_LENGTH = S_M_U + 10      # pulse x_d [m]
S_ROAD_T0 = S_M_U + 11          # time the wheel reaches the road feature / profile start [s]
S_ROAD_Z0 = S_M_U + 12          # steady road elevation [m] (kind 3; linearization, offsets)
S_ROAD_Z0_DOT = S_M_U + 13      # steady road elevation rate [m/s] (kind 3)
S_DAMPER_N = S_M_U + 14         # number of damper table points
S_DAMPER_V = S_DAMPER_N + 1     # damper table velocities [m/s]
S_DAMPER_F = S_DAMPER_V + damper_mod.MAX_TABLE_POINTS   # damper table forces [N]
N_SIDE = S_DAMPER_F + damper_mod.MAX_TABLE_POINTS
SIDE_OFFSET = (N_GLOBAL, N_GLOBAL + N_SIDE)   # left, right
N_PARAMS = N_GLOBAL + 2 * N_SIDE
LEFT, RIGHT = 0, 1

ROAD_NONE, ROAD_PULSE, ROAD_TABLE, ROAD_STEADY = 0, 1, 2, 3
LATERAL_NONE, LATERAL_STEP, LATERAL_TABLE, LATERAL_STEADY = 0, 1, 2, 3

# status codes of the compiled model
STATUS_OK = 0
STATUS_NOT_ASSEMBLED = 1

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
RAD2DEG = 180.0 / math.pi


# --- compiled core ---------------------------------------------------------------------------

# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def road_at(t, p, road, off, track, speed):
    """Road elevation [m] and its rate [m/s] under the wheel whose side block starts at
    ``p[off]``, at time ``t`` (MODEL.md 7); a profile table is read on ``track`` (0 left, 1 right).
    """
    kind = p[off + S_ROAD_KIND]
    if kind == ROAD_PULSE:
        return rounded_pulse(t - p[off + S_ROAD_T0], p[off + S_ROAD_AMP], p[off + S_ROAD_LENGTH],
                             speed)
    if kind == ROAD_TABLE:
        x = road[0, 0] + speed * (t - p[off + S_ROAD_T0])
        z, slope = profile_elevation(x, road[0, 0], road[0, 1] - road[0, 0], road[1 + track],
                                     road[3 + track])
        return z, slope * speed
    if kind == ROAD_STEADY:
        return p[off + S_ROAD_Z0], p[off + S_ROAD_Z0_DOT]
    return 0.0, 0.0


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def road_input(t, p, road, side):
    """Road elevation [m] and its rate [m/s] under one wheel at time ``t`` (MODEL.md 7)."""
    return road_at(t, p, road, N_GLOBAL + side * N_SIDE, side, p[P_SPEED])


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def acceleration_at(t, p, base, table, row):
    """An acceleration input [m/s^2] at time ``t`` whose ``[kind, A_max, sigma, t0]`` entries start
    at ``p[base]``: the rounded step of Eq. 20, row ``row`` of a time table, or a steady value."""
    kind = p[base]
    if kind == LATERAL_STEP:
        return rounded_step(t - p[base + 3], p[base + 1], p[base + 2])
    if kind == LATERAL_TABLE:
        return series_value(t - p[base + 3], table[0, 0], table[0, 1] - table[0, 0], table[row])
    if kind == LATERAL_STEADY:
        return p[base + 1]
    return 0.0


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def lateral_input(t, p, lateral):
    """Lateral acceleration a_y [m/s^2] at time ``t`` (MODEL.md 7)."""
    return acceleration_at(t, p, P_AY_KIND, lateral, 1)


# Output columns an axle fills, as the LEFT wheel's column of each per-wheel measure (the right
# wheel's is the next one): z_u, z_u_dot, camber, y_u, s, dl, dl_dot, f_spring, f_damper, F_t,
# contact, z_0, phi, F_y, d_t.
N_AXLE_COLUMNS = 15


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def axle_dynamics(t, p, road, row, fill, cols, axle, off_left, off_right, speed, g, z_a, phi_s,
                  z_uL, z_uR, z_a_dot, phi_s_dot, z_uL_dot, z_uR_dot, z_a_conv, exact, cos_phi_s,
                  sin_phi_s):
    """One roll-plane axle's share of ``M``, ``Q`` and ``h`` (MODEL.md 4-5), without the sprung
    mass: both corners (unsprung mass and spindle inertia, strut spring and damper, tire vertical
    and lateral forces, gravity on the unsprung masses) and the anti-roll bar.

    Everything is in the axle's local coordinates ``w = (z_a, phi_s, z_uL, z_uR)``: ``z_a`` is the
    vertical displacement of the axle's roll centre [m] (the half-car's ``z_s``; the full vehicle's
    ``z_s - x_a sin(theta_s)``, FULLCAR.md 2). ``z_a_conv`` [m/s^2] is the part of ``z_a_ddot`` that
    does not depend on ``q_ddot`` (zero for the half-car); it adds to the convective terms.

    Parameters
    ----------
    t : float                time [s]
    p, road : ndarray        parameter vector and road table
    row : ndarray            output row; per-wheel measures written at ``cols`` if ``fill``
    cols : tuple of int      left-wheel column of each per-wheel measure (``N_AXLE_COLUMNS``)
    axle, off_left, off_right : int
        Offsets of the axle block (``A_*``) and of its two side blocks (``S_*``) in ``p``.
    speed : float            forward speed [m/s]
    g : float                gravity [m/s^2]
    z_a, phi_s, z_uL, z_uR : float             local coordinates [m, rad, m, m]
    z_a_dot, phi_s_dot, z_uL_dot, z_uR_dot : float  their rates [m/s, rad/s, m/s, m/s]
    exact : bool             exact kinematics and convective terms (else the paper preset)
    cos_phi_s, sin_phi_s : float  of the chassis roll (1, 0 for the paper preset)

    Returns
    -------
    tuple
        ``(status, M_aa, M_pa, M_pp, M_La, M_Lp, M_LL, M_Ra, M_Rp, M_RR, Q_a, Q_p, Q_L, Q_R, h_a,
        h_p, h_L, h_R, F_tL, F_tR, theta_T)``: the axle's entries of the (symmetric) mass matrix
        (its wheels are coupled only through the chassis), generalized forces [N, N m] and
        convective terms, the tire loads [N] and the anti-roll-bar twist [rad].
    """
    status = STATUS_OK
    m00 = m10 = m11 = 0.0
    f0 = f1 = 0.0
    h0 = h1 = 0.0
    mL0 = mL1 = mLL = mR0 = mR1 = mRR = 0.0
    fL = fR = hL = hR = 0.0
    arb_height = 0.0
    arb_zs = 0.0
    arb_ph = 0.0
    arb_zuL = 0.0
    arb_zuR = 0.0
    F_tL = 0.0
    F_tR = 0.0
    for side in range(2):
        off = off_left if side == LEFT else off_right
        z_u = z_uL if side == LEFT else z_uR
        z_u_dot = z_uL_dot if side == LEFT else z_uR_dot
        (kin_status, Cy, phi, dCy_zs, dCy_ph, dCy_zu, dph_zs, dph_ph, dph_zu,
         length, dl_zs, dl_ph, dl_zu, hT, dhT_zs, dhT_ph, dhT_zu, s, ds_zs, ds_ph, ds_zu,
         Cy_conv, phi_conv) = kin._side_kinematics_at(p, off + S_GEO, z_a, phi_s, z_u, z_a_dot,
                                                       phi_s_dot, z_u_dot, exact, cos_phi_s,
                                                       sin_phi_s)
        if kin_status != kin.OK:
            status = STATUS_NOT_ASSEMBLED
            break
        m_u = p[off + S_M_U]
        i_ux = p[off + S_I_UX]
        # unsprung mass at C (lateral from the linkage, vertical = z_u) and spindle rotation:
        # m_u a a^T + i_ux b b^T on (z_a, phi_s, z_u) with a = dC_y/dw, b = dphi/dw; this
        # wheel's row of M starts at zero, the chassis block accumulates.
        m00 += m_u * dCy_zs * dCy_zs
        m10 += m_u * dCy_ph * dCy_zs
        m11 += m_u * dCy_ph * dCy_ph
        mk0 = m_u * dCy_zu * dCy_zs
        mk1 = m_u * dCy_zu * dCy_ph
        mkk = m_u * dCy_zu * dCy_zu
        mkk += m_u
        m00 += i_ux * dph_zs * dph_zs
        m10 += i_ux * dph_ph * dph_zs
        m11 += i_ux * dph_ph * dph_ph
        mk0 += i_ux * dph_zu * dph_zs
        mk1 += i_ux * dph_zu * dph_ph
        mkk += i_ux * dph_zu * dph_zu
        hk = 0.0
        if exact:
            Cy_conv += dCy_zs * z_a_conv
            phi_conv += dph_zs * z_a_conv
            h0 += m_u * dCy_zs * Cy_conv + i_ux * dph_zs * phi_conv
            h1 += m_u * dCy_ph * Cy_conv + i_ux * dph_ph * phi_conv
            hk += m_u * dCy_zu * Cy_conv + i_ux * dph_zu * phi_conv

        # strut: spring and damper along the strut, dl = l_free - l (Eq. 5-6, 18)
        dl = p[off + S_L_FREE] - length
        dl_dot = -(dl_zs * z_a_dot + dl_ph * phi_s_dot + dl_zu * z_u_dot)
        f_spring = p[off + S_K_S] * dl
        n_table = int(p[off + S_DAMPER_N])
        f_damper = damper_mod.damper_force(
            dl_dot, p[off + S_DAMPER_V:off + S_DAMPER_V + n_table],
            p[off + S_DAMPER_F:off + S_DAMPER_F + n_table], n_table)
        f_strut = f_spring + f_damper
        f0 += f_strut * dl_zs
        f1 += f_strut * dl_ph
        fk = f_strut * dl_zu

        # tire: vertical force with lift-off, lateral spring while in contact (Appendix II)
        z0, z0_dot = road_at(t, p, road, off, side, speed)
        d_t = p[off + S_DELTA_U] + z0 - z_u
        f_t, contact = tire_vertical_force(d_t, z0_dot - z_u_dot, p[off + S_K_T], p[off + S_C_T])
        f_lat = tire_lateral_force(s, p[off + S_K_TL], contact)
        fk += f_t - m_u * g
        f0 += f_lat * ds_zs
        f1 += f_lat * ds_ph
        fk += f_lat * ds_zu

        # anti-roll bar: twist from the difference of the lever heights (Eq. 7-9)
        sign = 1.0 if side == RIGHT else -1.0
        arb_height += sign * hT
        arb_zs += sign * dhT_zs
        arb_ph += sign * dhT_ph
        if side == LEFT:
            arb_zuL = -dhT_zu
            F_tL = f_t
            mL0, mL1, mLL, fL, hL = mk0, mk1, mkk, fk, hk
        else:
            arb_zuR = dhT_zu
            F_tR = f_t
            mR0, mR1, mRR, fR, hR = mk0, mk1, mkk, fk, hk
        if fill:
            row[cols[0] + side] = z_u
            row[cols[1] + side] = z_u_dot
            row[cols[2] + side] = sign * phi * RAD2DEG
            row[cols[3] + side] = Cy - p[off + kin.GEO_C0Y]
            row[cols[4] + side] = s
            row[cols[5] + side] = dl
            row[cols[6] + side] = dl_dot
            row[cols[7] + side] = f_spring
            row[cols[8] + side] = f_damper
            row[cols[9] + side] = f_t
            row[cols[10] + side] = 1.0 if contact else 0.0
            row[cols[11] + side] = z0
            row[cols[12] + side] = phi
            row[cols[13] + side] = f_lat
            row[cols[14] + side] = d_t

    l_t = p[axle + A_L_T]
    theta = (arb_height - p[axle + A_THETA0]) / l_t
    torque = p[axle + A_K_TB] * theta / l_t
    f0 -= torque * arb_zs
    f1 -= torque * arb_ph
    fL -= torque * arb_zuL
    fR -= torque * arb_zuR
    return (status, m00, m10, m11, mL0, mL1, mLL, mR0, mR1, mRR, f0, f1, fL, fR, h0, h1, hL, hR,
            F_tL, F_tR, theta)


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


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def sprung_body(m_s, i_x, g0y, g0z, rcy, rcz, z_s, phi_s, phi_s_dot, g, a_y, exact, cos_phi_s,
                sin_phi_s):
    """The sprung mass's share of ``M``, ``Q`` and ``h`` in heave and roll about a roll centre
    (MODEL.md 5, Eq. 1 / Eq. 3; the full vehicle's roll axis at the CG station, FULLCAR.md 2-3).

    Parameters
    ----------
    m_s, i_x : float        sprung mass [kg], roll inertia about the CG [kg m^2]
    g0y, g0z : float        CG at design [m]
    rcy, rcz : float        the centre of roll at design [m]
    z_s, phi_s : float      its heave [m] and the roll [rad]
    phi_s_dot : float       roll rate [rad/s]
    g, a_y : float          gravity and lateral acceleration [m/s^2] (the load ``m_s a_y`` at G)
    exact : bool            exact kinematic energy and convective terms (else the paper preset)
    cos_phi_s, sin_phi_s : float

    Returns
    -------
    tuple
        ``(M_zz, M_pz, M_pp, Q_z, Q_p, h_z, h_p, G_y, G_z, dG_y/dphi_s, dG_z/dphi_s)`` [SI].
    """
    Gy, Gz, Gy_p, Gz_p = kin._chassis_point(g0y, g0z, rcy, rcz, z_s, phi_s, cos_phi_s, sin_phi_s,
                                            exact)
    if exact:
        m_pz = m_s * Gz_p
        m_pp = m_s * (Gy_p * Gy_p + Gz_p * Gz_p) + i_x
        w2 = phi_s_dot * phi_s_dot
        accGy = -(Gy - rcy) * w2
        accGz = -(Gz - rcz - z_s) * w2
        h_z = m_s * accGz
        h_p = m_s * (Gy_p * accGy + Gz_p * accGz)
    else:
        dz = g0z - rcz
        m_pz = 0.0
        m_pp = i_x + m_s * dz * dz
        h_z = 0.0
        h_p = 0.0
    return (m_s, m_pz, m_pp, -m_s * g, -m_s * g * Gz_p + m_s * a_y * Gy_p, h_z, h_p, Gy, Gz, Gy_p,
            Gz_p)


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


@njit(cache=True, inline='always')
def corner_potential(p, off, z_u, dl, d_t, s, g):
    """One corner's potential energy [J] (MODEL.md 5): strut spring ``K_s dl^2 / 2``, the unsprung
    mass's gravity ``m_u g C_z``, and, in contact, the tire's vertical and lateral springs; the
    side block starts at ``p[off]``; ``z_u`` [m], strut deflection ``dl`` [m], tire deflection
    ``d_t`` [m], contact-patch displacement ``s`` [m], gravity ``g`` [m/s^2]."""
    energy = 0.5 * p[off + S_K_S] * dl * dl + p[off + S_M_U] * g * (p[off + kin.GEO_C0Z] + z_u)
    if d_t > 0.0:
        energy += 0.5 * p[off + S_K_T] * d_t * d_t + 0.5 * p[off + S_K_TL] * s * s
    return energy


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

@dataclass(frozen=True)
class StaticEquilibrium:
    """Static equilibrium at ``q = 0`` (MODEL.md 6), per side ``(left, right)``.

    Attributes
    ----------
    strut_length : tuple    design strut length ``l_0`` [m]
    spring_preload : tuple  spring force at rest ``K_s (l_free - l_0)`` [N]
    spring_free_length : tuple  ``l_free`` [m]
    tire_load : tuple       static tire force ``K_t delta_u`` [N]
    tire_deflection : tuple ``delta_u`` [m]
    motion_ratio : tuple    ``-dl/dz_u`` at design [-]
    """

    strut_length: tuple
    spring_preload: tuple
    spring_free_length: tuple
    tire_load: tuple
    tire_deflection: tuple
    motion_ratio: tuple


def side_geometries(vehicle):
    """The kinematics geometry arrays ``(left, right)`` of a vehicle."""
    rc = vehicle.roll_centre
    return tuple(kin.side_geometry(vehicle.corner(side).hard_points, rc,
                                   vehicle.corner(side).tire.radius)
                 for side in ("left", "right"))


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


def axle_static_equilibrium(axle, sprung_load, sprung_roll_moment, gravity, where):
    """Static equilibrium of one roll-plane axle carrying part of the sprung weight (MODEL.md 6).

    Parameters
    ----------
    axle : Vehicle or Axle
        Anything with ``corner(side)`` and ``roll_centre`` (the half-car, or one axle of the full
        vehicle).
    sprung_load : float
        The sprung weight this axle carries [N] (all of it for the half-car; the lever-rule share
        for an axle of the full vehicle, FULLCAR.md 3).
    sprung_roll_moment : float
        That load's generalized force on the roll coordinate, ``load * dG_z/dphi_s`` at design
        [N m] (non-zero for a CG off the roll centre laterally).
    gravity : float
        ``g`` [m/s^2].
    where : str
        The corners' field prefix in error messages (``corners``, ``axles.front.corners``).

    Returns
    -------
    StaticEquilibrium
    """
    geos = side_geometries(axle)
    a = np.zeros((4, 4))
    b = np.array([sprung_load, sprung_roll_moment, axle.corner("left").unsprung_mass * gravity,
                  axle.corner("right").unsprung_mass * gravity])
    lengths = []
    ratios = []
    for side, geo in enumerate(geos):
        out = kin.side_kinematics(geo, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, True)
        length, dl_zs, dl_ph, dl_zu = out[9:13]
        lengths.append(length)
        ratios.append(-dl_zu)
        # Q = sum_k preload_k dl_k/dq + F_tk e_zuk - gravity = 0
        a[0, side] = dl_zs
        a[1, side] = dl_ph
        a[2 + side, side] = dl_zu
        a[2 + side, 2 + side] = 1.0
    preload_l, preload_r, load_l, load_r = np.linalg.solve(a, b)
    preloads = (float(preload_l), float(preload_r))
    loads = (float(load_l), float(load_r))
    corners = (axle.corner("left"), axle.corner("right"))
    for side, name in enumerate(("left", "right")):
        if not preloads[side] > 0:
            raise ValueError(f"{where}.{name}: the spring would have to pull "
                             f"({preloads[side]:.1f} N) to hold the static design position")
        if not loads[side] > 0:
            raise ValueError(f"{where}.{name}: the static tire load is not positive "
                             f"({loads[side]:.1f} N): the vehicle would tip over")
    return StaticEquilibrium(
        strut_length=tuple(lengths),
        spring_preload=preloads,
        spring_free_length=tuple(lengths[k] + preloads[k] / corners[k].spring_rate
                                 for k in range(2)),
        tire_load=loads,
        tire_deflection=tuple(loads[k] / corners[k].tire.vertical_stiffness for k in range(2)),
        motion_ratio=tuple(ratios))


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


def write_axle(p, axle_offset, side_offsets, axle, statics, dampers, tire_damping=True):
    """Write one roll-plane axle into a parameter vector (in place).

    Parameters
    ----------
    p : ndarray
        The parameter vector.
    axle_offset : int
        Start of the axle block (``A_*`` entries).
    side_offsets : tuple of int
        Starts of the left and right side blocks (``S_*`` entries).
    axle : Vehicle or Axle
        The half-car or one axle of the full vehicle (``corner(side)``, ``roll_centre``,
        ``anti_roll_bar``).
    statics : StaticEquilibrium
        This axle's static equilibrium (free lengths, tire deflections).
    dampers : tuple of Damper
        ``(left, right)`` strut dampers.
    tire_damping : bool
        Include the tire vertical damping ``C_t``.
    """
    geos = side_geometries(axle)
    p[axle_offset + A_K_TB] = axle.anti_roll_bar.stiffness
    p[axle_offset + A_L_T] = axle.anti_roll_bar.lever_length
    p[axle_offset + A_RC0Y], p[axle_offset + A_RC0Z] = axle.roll_centre
    heights = [kin.side_kinematics(geo, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, True)[13] for geo in geos]
    p[axle_offset + A_THETA0] = heights[RIGHT] - heights[LEFT]
    for side, name in enumerate(("left", "right")):
        corner = axle.corner(name)
        off = side_offsets[side]
        p[off + S_GEO:off + S_GEO + kin.N_GEO] = geos[side]
        p[off + S_M_U] = corner.unsprung_mass
        p[off + S_I_UX] = corner.unsprung_roll_inertia
        p[off + S_K_S] = corner.spring_rate
        p[off + S_K_T] = corner.tire.vertical_stiffness
        p[off + S_C_T] = corner.tire.vertical_damping if tire_damping else 0.0
        p[off + S_K_TL] = corner.tire.lateral_stiffness
        p[off + S_L_FREE] = statics.spring_free_length[side]
        p[off + S_DELTA_U] = statics.tire_deflection[side]
        write_damper(p, off, dampers[side])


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


def write_damper(p, off, damper):
    """Write a :class:`~rollplane.damper.Damper` into the side block that starts at ``p[off]``."""
    v, f = damper.table()
    p[off + S_DAMPER_N] = v.size
    p[off + S_DAMPER_V:off + S_DAMPER_V + damper_mod.MAX_TABLE_POINTS] = 0.0
    p[off + S_DAMPER_F:off + S_DAMPER_F + damper_mod.MAX_TABLE_POINTS] = 0.0
    p[off + S_DAMPER_V:off + S_DAMPER_V + v.size] = v
    p[off + S_DAMPER_F:off + S_DAMPER_F + v.size] = f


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
