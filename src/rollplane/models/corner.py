"""The corner physics both vehicle models share: one roll-plane axle (MODEL.md 4-6).

An axle is two double-wishbone corners (unsprung mass and spindle inertia, strut spring and damper,
tire vertical force with lift-off and lateral spring) and an anti-roll bar in one transverse plane,
carrying part of a sprung body that heaves and rolls about the axle's roll centre. The half-car
(:mod:`rollplane.models.halfcar`) is one such axle under its sprung mass; the full vehicle
(:mod:`rollplane.models.fullcar`) is two of them at their stations under one pitching body; the
handling model adds the planar motion on top.

Here: the layout of an axle's block (``A_*``) and of a corner's side block (``S_*``) inside a
model's flat parameter vector, the input kinds, the compiled pieces (``road_at``,
``acceleration_at``, ``axle_dynamics``, ``sprung_body``, ``corner_potential``) and the Python layer
that writes an axle into a parameter vector and solves its statics (``axle_static_equilibrium``,
``write_axle``, ``write_damper``). Each model owns its global block (``P_*``) and output columns.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from .. import damper as damper_mod
from .. import kinematics as kin
from ..inputs import profile_elevation, rounded_pulse, rounded_step, series_value
from ..tire import tire_lateral_force, tire_vertical_force

PRESETS = ("exact", "paper")
RAD2DEG = 180.0 / math.pi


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


LEFT, RIGHT = 0, 1


ROAD_NONE, ROAD_PULSE, ROAD_TABLE, ROAD_STEADY = 0, 1, 2, 3
LATERAL_NONE, LATERAL_STEP, LATERAL_TABLE, LATERAL_STEADY = 0, 1, 2, 3

# status codes of the compiled model
STATUS_OK = 0
STATUS_NOT_ASSEMBLED = 1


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



# Output columns an axle fills, as the LEFT wheel's column of each per-wheel measure (the right
# wheel's is the next one): z_u, z_u_dot, camber, y_u, s, dl, dl_dot, f_spring, f_damper, F_t,
# contact, z_0, phi, F_y, d_t.
N_AXLE_COLUMNS = 15


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def axle_dynamics(t, p, road, row, fill, cols, axle, off_left, off_right, speed, g, z_a, phi_s,
                  z_uL, z_uR, z_a_dot, phi_s_dot, z_uL_dot, z_uR_dot, z_a_conv, exact, cos_phi_s,
                  sin_phi_s):
    """One roll-plane axle's share of ``M``, ``Q`` and ``h`` with the lateral tire spring (the
    half-car and the full vehicle): :func:`axle_dynamics_patch` without its contact-patch
    kinematics; arguments and the first 21 results as there."""
    out = axle_dynamics_patch(t, p, road, row, fill, cols, axle, off_left, off_right, speed, g,
                              z_a, phi_s, z_uL, z_uR, z_a_dot, phi_s_dot, z_uL_dot, z_uR_dot,
                              z_a_conv, exact, cos_phi_s, sin_phi_s, True)
    return (out[0], out[1], out[2], out[3], out[4], out[5], out[6], out[7], out[8], out[9],
            out[10], out[11], out[12], out[13], out[14], out[15], out[16], out[17], out[18],
            out[19], out[20])



# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def axle_dynamics_patch(t, p, road, row, fill, cols, axle, off_left, off_right, speed, g, z_a,
                        phi_s, z_uL, z_uR, z_a_dot, phi_s_dot, z_uL_dot, z_uR_dot, z_a_conv,
                        exact, cos_phi_s, sin_phi_s, lateral_spring):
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

    lateral_spring : bool
        Apply the lateral tire spring ``-K_tl s`` (MODEL.md 5). Without it (the handling model's
        slip tire, HANDLING.md 2) the caller applies the tire's lateral force itself, through the
        contact-patch kinematics returned here.

    Returns
    -------
    tuple
        ``(status, M_aa, M_pa, M_pp, M_La, M_Lp, M_LL, M_Ra, M_Rp, M_RR, Q_a, Q_p, Q_L, Q_R, h_a,
        h_p, h_L, h_R, F_tL, F_tR, theta_T)``: the axle's entries of the (symmetric) mass matrix
        (its wheels are coupled only through the chassis), generalized forces [N, N m] and
        convective terms, the tire loads [N] and the anti-roll-bar twist [rad]; then per side
        (left, then right) the wheel centre's lateral position ``C_y`` [m] and its derivatives
        with respect to ``(z_a, phi_s, z_u)``, its convective acceleration ``d2C_y/dt2`` at
        ``w_ddot = 0`` [m/s^2] (exact preset; 0 for the paper's), the contact-patch lateral
        displacement ``s`` [m] and its derivatives, the spindle angle ``phi`` [rad] and the
        contact flag (1.0 or 0.0): 11 values per side.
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
    CyL = dCyL_zs = dCyL_ph = dCyL_zu = convL = sL = dsL_zs = dsL_ph = dsL_zu = phiL = cL = 0.0
    CyR = dCyR_zs = dCyR_ph = dCyR_zu = convR = sR = dsR_zs = dsR_ph = dsR_zu = phiR = cR = 0.0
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
        f_lat = tire_lateral_force(s, p[off + S_K_TL], contact) if lateral_spring else 0.0
        fk += f_t - m_u * g
        f0 += f_lat * ds_zs
        f1 += f_lat * ds_ph
        fk += f_lat * ds_zu

        # anti-roll bar: twist from the difference of the lever heights (Eq. 7-9)
        sign = 1.0 if side == RIGHT else -1.0
        arb_height += sign * hT
        arb_zs += sign * dhT_zs
        arb_ph += sign * dhT_ph
        conv = Cy_conv if exact else 0.0
        if side == LEFT:
            arb_zuL = -dhT_zu
            F_tL = f_t
            mL0, mL1, mLL, fL, hL = mk0, mk1, mkk, fk, hk
            CyL, dCyL_zs, dCyL_ph, dCyL_zu, convL = Cy, dCy_zs, dCy_ph, dCy_zu, conv
            sL, dsL_zs, dsL_ph, dsL_zu, phiL = s, ds_zs, ds_ph, ds_zu, phi
            cL = 1.0 if contact else 0.0
        else:
            arb_zuR = dhT_zu
            F_tR = f_t
            mR0, mR1, mRR, fR, hR = mk0, mk1, mkk, fk, hk
            CyR, dCyR_zs, dCyR_ph, dCyR_zu, convR = Cy, dCy_zs, dCy_ph, dCy_zu, conv
            sR, dsR_zs, dsR_ph, dsR_zu, phiR = s, ds_zs, ds_ph, ds_zu, phi
            cR = 1.0 if contact else 0.0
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
            F_tL, F_tR, theta,
            CyL, dCyL_zs, dCyL_ph, dCyL_zu, convL, sL, dsL_zs, dsL_ph, dsL_zu, phiL, cL,
            CyR, dCyR_zs, dCyR_ph, dCyR_zu, convR, sR, dsR_zs, dsR_ph, dsR_zu, phiR, cR)



# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def add_axle_to_body(c_zz, c_tz, c_tt, c_pz, c_pt, c_pp, f_z, f_t, f_p, h_z, h_t, h_p,
                     T, m_aa, m_pa, m_pp, Q_a, Q_p, hw_a, hw_p):
    """One axle's terms in the body's rows ``(z_s, theta_s, phi_s)``, by the chain rule
    ``w = (z_a, phi_s, z_u) -> q`` with ``dz_a/dz_s = 1``, ``dz_a/dtheta_s = T`` (FULLCAR.md 2).

    The body's mass block (``c_zz .. c_pp`` [kg, kg m, kg m^2]), generalized forces (``f``) and
    velocity terms (``h``) [N, N m] so far, and the axle's ``(z_a, phi_s)`` block ``m_aa, m_pa,
    m_pp``, forces ``Q_a, Q_p`` and terms ``hw_a, hw_p``; returns the twelve sums with the axle
    added. The full vehicle and the handling model share it.
    """
    return (c_zz + m_aa, c_tz + T * m_aa, c_tt + T * T * m_aa, c_pz + m_pa, c_pt + T * m_pa,
            c_pp + m_pp, f_z + Q_a, f_t + T * Q_a, f_p + Q_p, h_z + hw_a, h_t + T * hw_a,
            h_p + hw_p)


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



def write_damper(p, off, damper):
    """Write a :class:`~rollplane.damper.Damper` into the side block that starts at ``p[off]``."""
    v, f = damper.table()
    p[off + S_DAMPER_N] = v.size
    p[off + S_DAMPER_V:off + S_DAMPER_V + damper_mod.MAX_TABLE_POINTS] = 0.0
    p[off + S_DAMPER_F:off + S_DAMPER_F + damper_mod.MAX_TABLE_POINTS] = 0.0
    p[off + S_DAMPER_V:off + S_DAMPER_V + v.size] = v
    p[off + S_DAMPER_F:off + S_DAMPER_F + v.size] = f
