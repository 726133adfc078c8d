"""Suspension kinematics of the roll-plane model: chassis points, spindle pose, strut, anti-roll bar.

Implements section 4 of MODEL.md (the paper's Eq. 1-9), exact and linearized ("paper" preset).
All functions work in SI units (m, rad) in the rear-view frame of MODEL.md section 2: ``y`` positive
toward the right wheel, ``z`` up, origin on the ground at the centreline; the rotation matrix
``R(a) = [[cos a, sin a], [-sin a, cos a]]`` acts on ``(y, z)`` column vectors, so a positive angle
turns the right side down.

One side (one corner) is described by a flat float64 array ``geo`` (layout: the ``GEO_*`` indices
below, built by :func:`side_geometry`), so that the compiled model can keep both sides in one
parameter vector. Each side is handled by the same formulas; the left side's geometry is simply
mirrored (``y -> -y``) when the vehicle file gives only the right one.

The local coordinates of one side are ``w = (z_s, phi_s, z_u)``: roll-centre heave [m], chassis
roll [rad] and that side's wheel-centre vertical displacement [m]. Derivatives returned here are
with respect to these three.

References
----------
[1] K. P. Balike, S. Rakheja, I. Stiharu, Kineto-dynamic Performance Analysis of Vehicle with an
    Asymmetric Suspension Damper using a Roll-Plane Model (the paper), Eq. 1-9.
"""
from __future__ import annotations

import functools
import math

import numpy as np
from numba import njit

# --- layout of one side's geometry array ------------------------------------------------------
GEO_C0Y, GEO_C0Z = 0, 1        # wheel centre at design [m]
GEO_N0Y, GEO_N0Z = 2, 3        # upper ball joint [m]
GEO_P0Y, GEO_P0Z = 4, 5        # lower ball joint [m]
GEO_M0Y, GEO_M0Z = 6, 7        # upper-arm chassis pivot [m]
GEO_O0Y, GEO_O0Z = 8, 9        # lower-arm chassis pivot [m]
GEO_B0Y, GEO_B0Z = 10, 11      # strut upper mount [m]
GEO_TC0Y, GEO_TC0Z = 12, 13    # anti-roll-bar chassis mount [m]
GEO_RC0Y, GEO_RC0Z = 14, 15    # roll centre at design [m]
GEO_L_MN = 16                  # upper arm length [m]
GEO_L_OP = 17                  # lower arm length [m]
GEO_RATIO_OA = 18              # strut lower mount on the lower arm, l_OA / l_OP [-]
GEO_RATIO_OTS = 19             # anti-roll-bar link on the lower arm, l_OTs / l_OP [-]
GEO_TIRE_RADIUS = 20           # tire effective radius R [m]
GEO_DET_SIGN = 21              # sign of the constraint Jacobian at design (assembly branch)
GEO_J0 = 22                    # 6 entries: d(C_y, phi_k)/d(z_s, phi_s, z_u) at design (Newton start)
N_GEO = 28

NEWTON_TOLERANCE = 1e-13       # constraint residual, as a distance [m]
NEWTON_MAX_ITERATIONS = 30

# status codes of the compiled kinematics
OK = 0
NOT_ASSEMBLED = 1


@njit(cache=True)
def chassis_point(x0y, x0z, rc0y, rc0z, z_s, phi_s, exact):
    """Position of a chassis point and its derivative with respect to roll.

    Eq. 1 of [1] (exact) or Eq. 3 (small angle): ``X = Rc + R(phi_s)(X0 - Rc0)``,
    ``Rc = Rc0 + (0, z_s)``.

    Parameters
    ----------
    x0y, x0z : float
        The point at design [m].
    rc0y, rc0z : float
        Roll centre at design [m].
    z_s : float
        Roll-centre vertical displacement [m].
    phi_s : float
        Chassis roll angle [rad], positive right side down.
    exact : bool
        Exact rotation (True) or the small-angle form of the paper (False).

    Returns
    -------
    y, z, dy_dphi, dz_dphi : float
        Position [m] and its derivative with respect to ``phi_s`` [m/rad]; the derivative with
        respect to ``z_s`` is ``(0, 1)``. With exact kinematics the second derivative with respect
        to ``phi_s`` is ``-(X - Rc)``; with the small-angle form it is zero.
    """
    if exact:
        return _chassis_point(x0y, x0z, rc0y, rc0z, z_s, phi_s, math.cos(phi_s),
                              math.sin(phi_s), True)
    return _chassis_point(x0y, x0z, rc0y, rc0z, z_s, phi_s, 1.0, 0.0, False)


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True)
def chassis_point_path(x0y, x0z, rc0y, rc0z, z_s, phi_s, exact):
    """:func:`chassis_point` over a run: arrays ``z_s`` [m] and ``phi_s`` [rad] of equal length.

    Returns an array (n, 4) of ``y, z`` [m] and ``dy/dphi_s, dz/dphi_s`` [m/rad] per sample.
    """
    out = np.empty((z_s.shape[0], 4))
    for i in range(z_s.shape[0]):
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = chassis_point(x0y, x0z, rc0y, rc0z, z_s[i],
                                                                   phi_s[i], exact)
    return out


@njit(cache=True, inline='always')
def _chassis_point(x0y, x0z, rc0y, rc0z, z_s, phi_s, cos_phi_s, sin_phi_s, exact):
    """:func:`chassis_point` with ``cos(phi_s)``, ``sin(phi_s)`` given (unused if not exact).

    The compiled model evaluates the chassis rotation once per state and passes it to every
    chassis point (five per side), which saves most of the trigonometry of an evaluation.
    """
    dy = x0y - rc0y
    dz = x0z - rc0z
    if exact:
        c = cos_phi_s
        s = sin_phi_s
        return (rc0y + c * dy + s * dz, rc0z + z_s - s * dy + c * dz,
                -s * dy + c * dz, -c * dy - s * dz)
    return x0y + phi_s * dz, x0z + z_s - phi_s * dy, dz, -dy


@njit(cache=True)
def spindle_pose(geo, z_s, phi_s, z_u, exact):
    """Solve the arm constraints for the spindle pose ``(C_y, phi_k)``.

    Eq. 2 of [1] with the correction of MODEL.md section 10 (exact: ``|N - M| = l_MN``,
    ``|P - O| = l_OP``, solved by Newton from the first-order prediction, residual below
    ``NEWTON_TOLERANCE``) or the linearized constraints of Eq. 4 (MODEL.md 4.2), a linear system.

    Parameters
    ----------
    geo : ndarray
        One side's geometry array (:func:`side_geometry`).
    z_s : float
        Roll-centre vertical displacement [m].
    phi_s : float
        Chassis roll [rad].
    z_u : float
        Wheel-centre vertical displacement of this side [m].
    exact : bool
        Exact (True) or linearized (False) kinematics.

    Returns
    -------
    tuple
        ``(status, C_y, phi, Ny, Nz, Py, Pz, My, Mz, Oy, Oz, My_p, Mz_p, Oy_p, Oz_p, a11, a12, a21,
        a22, e1y, e1z, e2y, e2z, gM1y, gM1z, gM2y, gM2z)``: the spindle pose [m, rad], the current
        spindle joints N, P and chassis pivots M, O [m], the pivots' derivatives with respect to
        roll [m/rad], the 2x2 constraint Jacobian with respect to ``(C_y, phi)``, the vectors
        ``e1, e2`` whose z components are the constraints' derivatives with respect to ``C_z``
        (``N - M`` and ``P - O`` for exact kinematics), and the constraints' gradients with respect
        to the chassis pivots ``gM1 = dg1/dM``, ``gM2 = dg2/dO``. ``status`` is ``OK`` or
        ``NOT_ASSEMBLED``.
    """
    if exact:
        out = _spindle_pose_at(geo, 0, z_s, phi_s, z_u, True, math.cos(phi_s), math.sin(phi_s))
    else:
        out = _spindle_pose_at(geo, 0, z_s, phi_s, z_u, False, 1.0, 0.0)
    return out[:27]


# inline='always': merged into the compiled right-hand side (no call, no array passing there)
@njit(cache=True, inline='always')
def _spindle_pose_at(geo, g, z_s, phi_s, z_u, exact, cos_phi_s, sin_phi_s):
    """:func:`spindle_pose` of the geometry block that starts at ``geo[g]``.

    The compiled model passes its whole parameter vector with the side's offset (no array views on
    the hot path) and ``cos(phi_s)``, ``sin(phi_s)`` computed once per state. Returns the tuple of
    :func:`spindle_pose` followed by ``cos(phi), sin(phi)`` of the spindle angle (exact kinematics;
    ``1, 0`` otherwise), which :func:`_side_kinematics_at` reuses.
    """
    rcy = geo[g + GEO_RC0Y]
    rcz = geo[g + GEO_RC0Z]
    My, Mz, My_p, Mz_p = _chassis_point(geo[g + GEO_M0Y], geo[g + GEO_M0Z], rcy, rcz, z_s, phi_s,
                                        cos_phi_s, sin_phi_s, exact)
    Oy, Oz, Oy_p, Oz_p = _chassis_point(geo[g + GEO_O0Y], geo[g + GEO_O0Z], rcy, rcz, z_s, phi_s,
                                        cos_phi_s, sin_phi_s, exact)
    c0y = geo[g + GEO_C0Y]
    c0z = geo[g + GEO_C0Z]
    rNy = geo[g + GEO_N0Y] - c0y
    rNz = geo[g + GEO_N0Z] - c0z
    rPy = geo[g + GEO_P0Y] - c0y
    rPz = geo[g + GEO_P0Z] - c0z
    Cz = c0z + z_u
    status = OK
    c = 1.0
    s = 0.0
    if exact:
        # first-order prediction from the design Jacobian, then Newton on the two circle constraints
        Cy = c0y + geo[g + GEO_J0] * z_s + geo[g + GEO_J0 + 1] * phi_s + geo[g + GEO_J0 + 2] * z_u
        phi = (geo[g + GEO_J0 + 3] * z_s + geo[g + GEO_J0 + 4] * phi_s
               + geo[g + GEO_J0 + 5] * z_u)
        l_mn = geo[g + GEO_L_MN]
        l_op = geo[g + GEO_L_OP]
        det_sign = geo[g + GEO_DET_SIGN]
        converged = False
        c = math.cos(phi)
        s = math.sin(phi)
        for _ in range(NEWTON_MAX_ITERATIONS):
            # R(phi) r and, since dR/dphi r = (R r)_z, -(R r)_y, its derivative for free
            nry = c * rNy + s * rNz
            nrz = -s * rNy + c * rNz
            pry = c * rPy + s * rPz
            prz = -s * rPy + c * rPz
            d1y = Cy + nry - My
            d1z = Cz + nrz - Mz
            d2y = Cy + pry - Oy
            d2z = Cz + prz - Oz
            g1 = 0.5 * (d1y * d1y + d1z * d1z - l_mn * l_mn)
            g2 = 0.5 * (d2y * d2y + d2z * d2z - l_op * l_op)
            if abs(g1) < NEWTON_TOLERANCE * l_mn and abs(g2) < NEWTON_TOLERANCE * l_op:
                converged = True
                break
            a11 = d1y
            a12 = d1y * nrz - d1z * nry
            a21 = d2y
            a22 = d2y * prz - d2z * pry
            det = a11 * a22 - a12 * a21
            if det * det_sign <= 0.0:
                break  # the linkage went through a toggle position: a different branch
            inv_det = 1.0 / det
            Cy -= (a22 * g1 - a12 * g2) * inv_det
            step = -(a11 * g2 - a21 * g1) * inv_det
            phi += step
            if not (abs(phi) < 1.5 and abs(Cy - c0y) < 10.0 * l_op):
                break  # runaway iterate: no assembly near the design pose
            if abs(step) < 1e-2:
                # rotate (cos, sin) by the small step (series exact to rounding) instead of
                # evaluating both functions again
                s2 = step * step
                cos_step = 1.0 - s2 * (0.5 - s2 * (1.0 / 24.0 - s2 * (1.0 / 720.0)))
                sin_step = step * (1.0 - s2 * (1.0 / 6.0 - s2 * (1.0 / 120.0
                                                             - s2 * (1.0 / 5040.0))))
                c, s = c * cos_step - s * sin_step, s * cos_step + c * sin_step
            else:
                c = math.cos(phi)
                s = math.sin(phi)
        if not converged:
            status = NOT_ASSEMBLED
            c = math.cos(phi)
            s = math.sin(phi)
        nry = c * rNy + s * rNz
        nrz = -s * rNy + c * rNz
        pry = c * rPy + s * rPz
        prz = -s * rPy + c * rPz
        Ny = Cy + nry
        Nz = Cz + nrz
        Py = Cy + pry
        Pz = Cz + prz
        e1y = Ny - My
        e1z = Nz - Mz
        e2y = Py - Oy
        e2z = Pz - Oz
        gM1y, gM1z = -e1y, -e1z
        gM2y, gM2z = -e2y, -e2z
        nry_p, nrz_p = nrz, -nry
        pry_p, prz_p = prz, -pry
    else:
        # Eq. 4 (corrected): (N0 + M0 - 2M).N = |N0|^2 + |M0|^2 - (N0 + M0).M, same for (P, O),
        # with N = C + R_lin(phi)(N0 - C0): linear in (C_y, phi).
        n0y = geo[g + GEO_N0Y]
        n0z = geo[g + GEO_N0Z]
        m0y = geo[g + GEO_M0Y]
        m0z = geo[g + GEO_M0Z]
        p0y = geo[g + GEO_P0Y]
        p0z = geo[g + GEO_P0Z]
        o0y = geo[g + GEO_O0Y]
        o0z = geo[g + GEO_O0Z]
        e1y = n0y + m0y - 2.0 * My
        e1z = n0z + m0z - 2.0 * Mz
        e2y = p0y + o0y - 2.0 * Oy
        e2z = p0z + o0z - 2.0 * Oz
        b1 = n0y * n0y + n0z * n0z + m0y * m0y + m0z * m0z - (n0y + m0y) * My - (n0z + m0z) * Mz
        b2 = p0y * p0y + p0z * p0z + o0y * o0y + o0z * o0z - (p0y + o0y) * Oy - (p0z + o0z) * Oz
        a11 = e1y
        a12 = e1y * rNz - e1z * rNy
        a21 = e2y
        a22 = e2y * rPz - e2z * rPy
        r1 = b1 - e1y * rNy - e1z * (Cz + rNz)
        r2 = b2 - e2y * rPy - e2z * (Cz + rPz)
        det = a11 * a22 - a12 * a21
        if det * geo[g + GEO_DET_SIGN] <= 0.0:
            status = NOT_ASSEMBLED
            det = geo[g + GEO_DET_SIGN]
        inv_det = 1.0 / det
        Cy = (a22 * r1 - a12 * r2) * inv_det
        phi = (a11 * r2 - a21 * r1) * inv_det
        Ny = Cy + rNy + phi * rNz
        Nz = Cz + rNz - phi * rNy
        Py = Cy + rPy + phi * rPz
        Pz = Cz + rPz - phi * rPy
        gM1y = n0y + m0y - 2.0 * Ny
        gM1z = n0z + m0z - 2.0 * Nz
        gM2y = p0y + o0y - 2.0 * Py
        gM2z = p0z + o0z - 2.0 * Pz
        nry_p, nrz_p = rNz, -rNy
        pry_p, prz_p = rPz, -rPy
    a11 = e1y
    a21 = e2y
    a12 = e1y * nry_p + e1z * nrz_p
    a22 = e2y * pry_p + e2z * prz_p
    return (status, Cy, phi, Ny, Nz, Py, Pz, My, Mz, Oy, Oz, My_p, Mz_p, Oy_p, Oz_p,
            a11, a12, a21, a22, e1y, e1z, e2y, e2z, gM1y, gM1z, gM2y, gM2z, c, s)


@njit(cache=True)
def side_kinematics(geo, z_s, phi_s, z_u, z_s_dot, phi_s_dot, z_u_dot, exact):
    """Everything the dynamics needs from one corner's linkage.

    Spindle pose (Eq. 2/4 of [1]), its Jacobian with respect to ``w = (z_s, phi_s, z_u)`` by
    implicit differentiation of the constraints, the strut length (Eq. 5-6), the anti-roll-bar
    lever height (Eq. 7), the contact-patch lateral displacement (MODEL.md 4.2) and, for exact
    kinematics, the convective accelerations ``(d2/dt2 at w_ddot = 0)`` of ``C_y`` and ``phi``
    needed for the velocity-quadratic terms ``h`` (MODEL.md 5).

    Parameters
    ----------
    geo : ndarray
        One side's geometry array.
    z_s, phi_s, z_u : float
        Local coordinates [m, rad, m].
    z_s_dot, phi_s_dot, z_u_dot : float
        Their rates [m/s, rad/s, m/s] (used only for the convective terms).
    exact : bool
        Exact (True) or linearized (False) kinematics.

    Returns
    -------
    tuple
        ``(status, C_y, phi, dCy_dzs, dCy_dphis, dCy_dzu, dphi_dzs, dphi_dphis, dphi_dzu,
        l, dl_dzs, dl_dphis, dl_dzu, h_T, dhT_dzs, dhT_dphis, dhT_dzu, s, ds_dzs, ds_dphis, ds_dzu,
        Cy_conv, phi_conv)`` with ``l`` the strut length [m], ``h_T = Ts_z - Tc_z`` the
        anti-roll-bar lever height [m], ``s`` the contact-patch lateral displacement [m] and the
        convective accelerations [m/s^2, rad/s^2] (zero for linearized kinematics).
    """
    if exact:
        return _side_kinematics_at(geo, 0, z_s, phi_s, z_u, z_s_dot, phi_s_dot, z_u_dot, True,
                                   math.cos(phi_s), math.sin(phi_s))
    return _side_kinematics_at(geo, 0, z_s, phi_s, z_u, z_s_dot, phi_s_dot, z_u_dot, False,
                               1.0, 0.0)


@njit(cache=True)
def _side_kinematics_at(geo, g, z_s, phi_s, z_u, z_s_dot, phi_s_dot, z_u_dot, exact, cos_phi_s,
                        sin_phi_s):
    """:func:`side_kinematics` of the geometry block that starts at ``geo[g]``, with
    ``cos(phi_s)``, ``sin(phi_s)`` given (see :func:`_spindle_pose_at`)."""
    (status, Cy, phi, Ny, Nz, Py, Pz, My, Mz, Oy, Oz, My_p, Mz_p, Oy_p, Oz_p,
     a11, a12, a21, a22, e1y, e1z, e2y, e2z, gM1y, gM1z, gM2y, gM2z, c, s_phi) = _spindle_pose_at(
        geo, g, z_s, phi_s, z_u, exact, cos_phi_s, sin_phi_s)
    det = a11 * a22 - a12 * a21
    minus_inv_det = -1.0 / det
    # d(g1, g2)/dw: the pivots move with z_s (0, 1) and phi_s (M', O'); C_z moves with z_u.
    g1_zs = gM1z
    g1_ph = gM1y * My_p + gM1z * Mz_p
    g1_zu = e1z
    g2_zs = gM2z
    g2_ph = gM2y * Oy_p + gM2z * Oz_p
    g2_zu = e2z
    dCy_zs = (a22 * g1_zs - a12 * g2_zs) * minus_inv_det
    dph_zs = (a11 * g2_zs - a21 * g1_zs) * minus_inv_det
    dCy_ph = (a22 * g1_ph - a12 * g2_ph) * minus_inv_det
    dph_ph = (a11 * g2_ph - a21 * g1_ph) * minus_inv_det
    dCy_zu = (a22 * g1_zu - a12 * g2_zu) * minus_inv_det
    dph_zu = (a11 * g2_zu - a21 * g1_zu) * minus_inv_det

    rcy = geo[g + GEO_RC0Y]
    rcz = geo[g + GEO_RC0Z]
    c0y = geo[g + GEO_C0Y]
    c0z = geo[g + GEO_C0Z]
    rPy = geo[g + GEO_P0Y] - c0y
    rPz = geo[g + GEO_P0Z] - c0z
    if exact:
        pry_p = -s_phi * rPy + c * rPz
        prz_p = -c * rPy - s_phi * rPz
    else:
        pry_p = rPz
        prz_p = -rPy
    # lower ball joint P: dP/dw = e_y dCy + e_z dCz + R'(phi) rP dphi
    dPy_zs = dCy_zs + pry_p * dph_zs
    dPz_zs = prz_p * dph_zs
    dPy_ph = dCy_ph + pry_p * dph_ph
    dPz_ph = prz_p * dph_ph
    dPy_zu = dCy_zu + pry_p * dph_zu
    dPz_zu = 1.0 + prz_p * dph_zu

    # strut: A on the lower arm, B on the chassis (Eq. 5)
    ra = geo[g + GEO_RATIO_OA]
    Ay = Oy + ra * (Py - Oy)
    Az = Oz + ra * (Pz - Oz)
    By, Bz, By_p, Bz_p = _chassis_point(geo[g + GEO_B0Y], geo[g + GEO_B0Z], rcy, rcz, z_s, phi_s,
                                        cos_phi_s, sin_phi_s, exact)
    uy = Ay - By
    uz = Az - Bz
    length = math.sqrt(uy * uy + uz * uz)
    inv_length = 1.0 / length
    uy *= inv_length
    uz *= inv_length
    dl_zs = uy * (ra * dPy_zs) + uz * ((1.0 - ra) + ra * dPz_zs - 1.0)
    dl_ph = (uy * ((1.0 - ra) * Oy_p + ra * dPy_ph - By_p)
             + uz * ((1.0 - ra) * Oz_p + ra * dPz_ph - Bz_p))
    dl_zu = uy * (ra * dPy_zu) + uz * (ra * dPz_zu)

    # anti-roll-bar link point Ts on the lower arm, chassis mount Tc (Eq. 7)
    rt = geo[g + GEO_RATIO_OTS]
    Tsz = Oz + rt * (Pz - Oz)
    Tcy, Tcz, Tcy_p, Tcz_p = _chassis_point(geo[g + GEO_TC0Y], geo[g + GEO_TC0Z], rcy, rcz, z_s,
                                            phi_s, cos_phi_s, sin_phi_s, exact)
    hT = Tsz - Tcz
    dhT_zs = (1.0 - rt) + rt * dPz_zs - 1.0
    dhT_ph = (1.0 - rt) * Oz_p + rt * dPz_ph - Tcz_p
    dhT_zu = rt * dPz_zu

    # contact-patch lateral displacement s = y_u - R sin(phi) (exact) or y_u - R phi (paper)
    radius = geo[g + GEO_TIRE_RADIUS]
    if exact:
        s = (Cy - c0y) - radius * s_phi
        ds_dphi = radius * c
    else:
        s = (Cy - c0y) - radius * phi
        ds_dphi = radius
    ds_zs = dCy_zs - ds_dphi * dph_zs
    ds_ph = dCy_ph - ds_dphi * dph_ph
    ds_zu = dCy_zu - ds_dphi * dph_zu

    Cy_conv = 0.0
    phi_conv = 0.0
    if exact:
        # second time derivative of the constraints at w_ddot = 0:
        # e.(N_ddot - M_ddot) + |N_dot - M_dot|^2 = 0 with R'' = -R.
        Cy_dot = dCy_zs * z_s_dot + dCy_ph * phi_s_dot + dCy_zu * z_u_dot
        phi_dot = dph_zs * z_s_dot + dph_ph * phi_s_dot + dph_zu * z_u_dot
        rNy = geo[g + GEO_N0Y] - c0y
        rNz = geo[g + GEO_N0Z] - c0z
        nry_p = -s_phi * rNy + c * rNz
        nrz_p = -c * rNy - s_phi * rNz
        vNy = Cy_dot + nry_p * phi_dot - My_p * phi_s_dot
        vNz = z_u_dot + nrz_p * phi_dot - z_s_dot - Mz_p * phi_s_dot
        vPy = Cy_dot + pry_p * phi_dot - Oy_p * phi_s_dot
        vPz = z_u_dot + prz_p * phi_dot - z_s_dot - Oz_p * phi_s_dot
        w2 = phi_s_dot * phi_s_dot
        p2 = phi_dot * phi_dot
        # N_ddot (conv) = -(N - C) phi_dot^2 ; M_ddot (conv) = -(M - Rc) phi_s_dot^2
        accNy = -(Ny - Cy) * p2 + (My - rcy) * w2
        accNz = -(Nz - (c0z + z_u)) * p2 + (Mz - rcz - z_s) * w2
        accPy = -(Py - Cy) * p2 + (Oy - rcy) * w2
        accPz = -(Pz - (c0z + z_u)) * p2 + (Oz - rcz - z_s) * w2
        r1 = -(vNy * vNy + vNz * vNz + e1y * accNy + e1z * accNz)
        r2 = -(vPy * vPy + vPz * vPz + e2y * accPy + e2z * accPz)
        inv_det = 1.0 / det
        Cy_conv = (a22 * r1 - a12 * r2) * inv_det
        phi_conv = (a11 * r2 - a21 * r1) * inv_det

    return (status, Cy, phi, dCy_zs, dCy_ph, dCy_zu, dph_zs, dph_ph, dph_zu,
            length, dl_zs, dl_ph, dl_zu, hT, dhT_zs, dhT_ph, dhT_zu, s, ds_zs, ds_ph, ds_zu,
            Cy_conv, phi_conv)


# --- Python-level helpers (not compiled) -------------------------------------------------------

def side_geometry(hard_points, roll_centre, tire_radius):
    """Build one side's geometry array from its hard points (a new array; see
    :func:`_side_geometry` for the parameters).

    Sweeps build the same geometry for every run (a vehicle copied with another damper is a new
    object with the same hard points), so the arrays are remembered by their (immutable) hard
    points, roll centre and radius.
    """
    key = (hard_points, (float(roll_centre[0]), float(roll_centre[1])), float(tire_radius))
    try:
        return _cached_side_geometry(*key).copy()
    except TypeError:   # hard points that cannot be hashed (not the frozen dataclass)
        return _side_geometry(*key)


@functools.lru_cache(maxsize=512)
def _cached_side_geometry(hard_points, roll_centre, tire_radius):
    return _side_geometry(hard_points, roll_centre, tire_radius)


def _side_geometry(hard_points, roll_centre, tire_radius):
    """Build one side's geometry array from its hard points.

    Parameters
    ----------
    hard_points : HardPoints
        The side's hard points at design (see :mod:`rollplane.vehicle`) [m].
    roll_centre : tuple of float
        Roll centre ``(y, z)`` at design [m].
    tire_radius : float
        Tire effective radius [m].

    Returns
    -------
    ndarray
        The geometry array (``N_GEO`` entries) used by the compiled kinematics.
    """
    hp = hard_points
    geo = np.zeros(N_GEO)
    for index, point in ((GEO_C0Y, hp.wheel_centre), (GEO_N0Y, hp.upper_ball_joint),
                         (GEO_P0Y, hp.lower_ball_joint), (GEO_M0Y, hp.upper_arm_pivot),
                         (GEO_O0Y, hp.lower_arm_pivot), (GEO_B0Y, hp.strut_upper_mount),
                         (GEO_TC0Y, hp.arb_chassis_mount), (GEO_RC0Y, roll_centre)):
        geo[index] = point[0]
        geo[index + 1] = point[1]
    geo[GEO_L_MN] = math.dist(hp.upper_ball_joint, hp.upper_arm_pivot)
    geo[GEO_L_OP] = math.dist(hp.lower_ball_joint, hp.lower_arm_pivot)
    geo[GEO_RATIO_OA] = hp.strut_lower_mount_ratio
    geo[GEO_RATIO_OTS] = hp.arb_link_ratio
    geo[GEO_TIRE_RADIUS] = tire_radius
    # constraint Jacobian at design: a11 a22 - a12 a21 with e1 = N0 - M0, e2 = P0 - O0
    rN = np.subtract(hp.upper_ball_joint, hp.wheel_centre)
    rP = np.subtract(hp.lower_ball_joint, hp.wheel_centre)
    e1 = np.subtract(hp.upper_ball_joint, hp.upper_arm_pivot)
    e2 = np.subtract(hp.lower_ball_joint, hp.lower_arm_pivot)
    det = e1[0] * (e2[0] * rP[1] - e2[1] * rP[0]) - (e1[0] * rN[1] - e1[1] * rN[0]) * e2[0]
    scale = geo[GEO_L_MN] * geo[GEO_L_OP] * max(math.hypot(*rN), math.hypot(*rP))
    if not abs(det) > 1e-6 * scale:
        raise ValueError("the linkage is singular at design (the arms cannot locate the spindle:"
                         " parallel constraint directions)")
    geo[GEO_DET_SIGN] = math.copysign(1.0, det)
    out = side_kinematics(geo, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, False)
    geo[GEO_J0:GEO_J0 + 6] = out[3:9]
    return geo


def mirror_point(point):
    """Mirror a rear-view point about the vehicle centreline (``y -> -y``)."""
    return (-point[0], point[1])


def instant_centre(geo, z_s=0.0, phi_s=0.0, z_u=0.0, exact=True):
    """Instant centre of one spindle: intersection of lines O-P and M-N [m].

    MODEL.md 3.2. Raises ``ValueError`` where the arms are parallel (instant centre at infinity).
    """
    out = spindle_pose(geo, z_s, phi_s, z_u, exact)
    if out[0] != OK:
        raise ValueError(f"linkage cannot assemble at z_s={z_s} m, phi_s={phi_s} rad, z_u={z_u} m")
    Ny, Nz, Py, Pz, My, Mz, Oy, Oz = out[3:11]
    return line_intersection((Oy, Oz), (Py, Pz), (My, Mz), (Ny, Nz))


def line_intersection(a1, a2, b1, b2):
    """Intersection of the line through a1, a2 with the line through b1, b2 (2-D points)."""
    d1 = (a2[0] - a1[0], a2[1] - a1[1])
    d2 = (b2[0] - b1[0], b2[1] - b1[1])
    cross = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(cross) < 1e-12 * math.hypot(*d1) * math.hypot(*d2):
        raise ValueError("lines are parallel: the instant centre is at infinity")
    t = ((b1[0] - a1[0]) * d2[1] - (b1[1] - a1[1]) * d2[0]) / cross
    return (a1[0] + t * d1[0], a1[1] + t * d1[1])


def kinematic_roll_centre(geo_left, geo_right, z_s=0.0, phi_s=0.0, z_u_left=0.0, z_u_right=0.0,
                          exact=True):
    """Kinematic roll centre by the instant-centre method (MODEL.md 3.2) [m].

    Each side's force line runs from its contact patch through its spindle instant centre; the roll
    centre is where the two lines meet (on the centreline for a symmetric vehicle at design). The
    patch is at the contact-patch lateral position of MODEL.md 4.2 (``C_y - R sin(phi)``) on the
    ground under that wheel, which moves with the wheel (``z = C_z - R``, i.e. ``z_u``; the ground
    ``z = 0`` at design and in pure roll).
    """
    lines = []
    for geo, z_u in ((geo_left, z_u_left), (geo_right, z_u_right)):
        out = spindle_pose(geo, z_s, phi_s, z_u, exact)
        radius = geo[GEO_TIRE_RADIUS]
        patch = (out[1] - radius * math.sin(out[2]), geo[GEO_C0Z] + z_u - radius)
        lines.append((patch, instant_centre(geo, z_s, phi_s, z_u, exact)))
    return line_intersection(lines[0][0], lines[0][1], lines[1][0], lines[1][1])
