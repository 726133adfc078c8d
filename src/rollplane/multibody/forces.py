"""The force element of one axle of the multibody model, compiled: struts, anti-roll bar, tires.

Generalized forces on the node coordinates ``(x, y, angle)`` of the chassis and the two spindles
(Exudyn's plane, see :mod:`rollplane.multibody.exudyn_model`) from point forces at the attachment
points, computed from the bodies' poses and velocities only (docs/validation.md):

- strut: spring ``K_s (l_free - l)`` and the damper table along ``B - A``; the force at ``A`` on the
  massless lower arm acts ``(1 - r)`` at ``O`` (chassis) and ``r`` at ``P`` (spindle);
- anti-roll bar: ``U = K_tb theta_T^2 / 2`` of the lever heights (MODEL.md 4.4), vertical forces at
  ``Ts`` (lower arm, split like the strut) and ``Tc`` (chassis);
- tire: vertical spring-damper at the wheel centre with lift-off, lateral spring at the contact
  patch (a radius below the wheel centre on the spindle), only in contact.

Compiled with Numba because Exudyn calls it several times per step (a Python version costs
about 30 us a call, two thirds of a run).
"""
from __future__ import annotations

import math

from numba import njit

# one corner's parameter row (``exudyn_model.corner_rows`` builds it); chassis points relative to
# the chassis node (the CG at design), spindle points relative to the wheel centre
K_OX, K_OY = 0, 1       # lower-arm pivot O, chassis-local [m]
K_BX, K_BY = 2, 3       # strut upper mount B, chassis-local [m]
K_TCX, K_TCY = 4, 5     # anti-roll-bar mount Tc, chassis-local [m]
K_PX, K_PY = 6, 7       # lower ball joint P, spindle-local [m]
K_RATIO_A = 8           # l_OA / l_OP [-]
K_RATIO_TS = 9          # l_OTs / l_OP [-]
K_SPRING = 10           # K_s [N/m]
K_FREE_LENGTH = 11      # l_free [m]
K_TIRE_K = 12           # K_t [N/m]
K_TIRE_C = 13           # C_t [N s/m]
K_TIRE_LATERAL = 14     # K_tl [N/m]
K_RADIUS = 15           # R [m]
K_DEFLECTION = 16       # static tire deflection delta_u [m]
K_TABLE_N = 17          # damper table points in use
K_CX, K_CY = 18, 19     # wheel centre at design relative to the chassis node's reference [m]
N_CORNER = 20

# measures of one corner (a row of ``measures``); the last column of both rows is theta_T
M_DL, M_DL_DOT, M_F_SPRING, M_F_DAMPER, M_F_TIRE, M_F_LATERAL, M_CONTACT, M_PATCH, M_D_T = range(9)
M_THETA = 9
N_MEASURES = 10


@njit(cache=True)
def table_force(v, table_v, table_f, n):
    """Piecewise-linear force through the damper table, end segments extended [N]."""
    i = 0
    while i < n - 2 and v > table_v[i + 1]:
        i += 1
    v0 = table_v[i]
    f0 = table_f[i]
    return f0 + (table_f[i + 1] - f0) * (v - v0) / (table_v[i + 1] - v0)


@njit(cache=True)
def axle_forces(q, qd, corners, tables_v, tables_f, arb, z0, z0_dot, f, measures):
    """Generalized forces of one axle's force elements (see the module docstring).

    Parameters
    ----------
    q, qd : ndarray (9,)
        Displacement coordinates ``(x, y, angle)`` of the chassis, left and right spindle nodes
        (from their reference positions) [m, rad] and their rates [m/s, rad/s].
    corners : ndarray (2, N_CORNER)
        Left and right corner rows (``K_*`` layout).
    tables_v, tables_f : ndarray (2, n)
        Damper tables: strut deflection rates [m/s] (compression positive) and forces [N].
    arb : ndarray (3,)
        ``K_tb`` [N m/rad], ``L_T`` [m], design lever-height difference
        ``(Ts_R - Tc_R) - (Ts_L - Tc_L)`` [m].
    z0, z0_dot : ndarray (2,)
        Road elevation [m] and its rate [m/s] under the left and right wheel.
    f : ndarray (9,)
        Output: generalized forces [N, N m] (right-hand side).
    measures : ndarray (2, N_MEASURES)
        Output: each corner's measures (``M_*`` layout).
    """
    for i in range(9):
        f[i] = 0.0
    c = math.cos(q[2])
    s = math.sin(q[2])
    w = qd[2]
    # positions relative to the chassis node's reference position (only differences matter)
    gx = q[0]
    gy = q[1]
    h_left = 0.0
    h_right = 0.0
    for k in range(2):
        row = corners[k]
        b = 3 * (1 + k)
        cs = math.cos(q[b + 2])
        sn = math.sin(q[b + 2])
        ws = qd[b + 2]
        # offsets from the nodes, rotated with their bodies
        orx = c * row[K_OX] - s * row[K_OY]
        ory = s * row[K_OX] + c * row[K_OY]
        brx = c * row[K_BX] - s * row[K_BY]
        bry = s * row[K_BX] + c * row[K_BY]
        tcy = s * row[K_TCX] + c * row[K_TCY]
        prx = cs * row[K_PX] - sn * row[K_PY]
        pry = sn * row[K_PX] + cs * row[K_PY]
        ox, oy = gx + orx, gy + ory
        bx, by = gx + brx, gy + bry
        px = row[K_CX] + q[b] + prx
        py = row[K_CY] + q[b + 1] + pry
        ovx, ovy = qd[0] - w * ory, qd[1] + w * orx
        bvx, bvy = qd[0] - w * bry, qd[1] + w * brx
        pvx, pvy = qd[b] - ws * pry, qd[b + 1] + ws * prx
        # strut between B (chassis) and A = O + r (P - O) on the lower arm
        r = row[K_RATIO_A]
        ax, ay = ox + r * (px - ox), oy + r * (py - oy)
        avx, avy = ovx + r * (pvx - ovx), ovy + r * (pvy - ovy)
        dx, dy = bx - ax, by - ay
        length = math.sqrt(dx * dx + dy * dy)
        ex, ey = dx / length, dy / length
        dl = row[K_FREE_LENGTH] - length
        dl_dot = -(ex * (bvx - avx) + ey * (bvy - avy))
        f_spring = row[K_SPRING] * dl
        f_damper = table_force(dl_dot, tables_v[k], tables_f[k], int(row[K_TABLE_N]))
        f_strut = f_spring + f_damper          # compression positive: pushes B and A apart
        _add(f, 0, brx, bry, f_strut * ex, f_strut * ey)
        _add(f, 0, orx, ory, -(1.0 - r) * f_strut * ex, -(1.0 - r) * f_strut * ey)
        _add(f, 1 + k, prx, pry, -r * f_strut * ex, -r * f_strut * ey)
        # anti-roll-bar lever height: Ts on the lower arm minus Tc on the chassis
        rt = row[K_RATIO_TS]
        height = (oy + rt * (py - oy)) - (gy + tcy)
        if k == 0:
            h_left = height
        else:
            h_right = height
        # tire: vertical force at the wheel centre with lift-off; the lateral spring on the
        # contact patch, the spindle point (0, -R), only in contact
        d_t = row[K_DEFLECTION] + z0[k] - q[b + 1]
        contact = d_t > 0.0
        f_tire = 0.0
        f_lat = 0.0
        qrx = sn * row[K_RADIUS]
        qry = -cs * row[K_RADIUS]
        patch = q[b] + qrx
        if contact:
            f_tire = row[K_TIRE_K] * d_t + row[K_TIRE_C] * (z0_dot[k] - qd[b + 1])
            if f_tire < 0.0:
                f_tire = 0.0
            f[b + 1] += f_tire
            f_lat = -row[K_TIRE_LATERAL] * patch
            _add(f, 1 + k, qrx, qry, f_lat, 0.0)
        m = measures[k]
        m[M_DL] = dl
        m[M_DL_DOT] = dl_dot
        m[M_F_SPRING] = f_spring
        m[M_F_DAMPER] = f_damper
        m[M_F_TIRE] = f_tire
        m[M_F_LATERAL] = f_lat
        m[M_CONTACT] = 1.0 if contact else 0.0
        m[M_PATCH] = patch
        m[M_D_T] = d_t
    # anti-roll bar: U = K_tb theta^2 / 2, theta = (h_R - h_L - design) / L_T (MODEL.md 4.4); the
    # force -dU/d(height) acts on Ts (split between O and P) and the opposite one on Tc
    theta = (h_right - h_left - arb[2]) / arb[1]
    lever_force = arb[0] * theta / arb[1]
    for k in range(2):
        row = corners[k]
        fz = -lever_force if k == 1 else lever_force      # on Ts_k, upward positive
        rt = row[K_RATIO_TS]
        b = 3 * (1 + k)
        orx = c * row[K_OX] - s * row[K_OY]
        tcx = c * row[K_TCX] - s * row[K_TCY]
        prx = math.cos(q[b + 2]) * row[K_PX] - math.sin(q[b + 2]) * row[K_PY]
        _add(f, 0, orx, 0.0, 0.0, (1.0 - rt) * fz)
        _add(f, 1 + k, prx, 0.0, 0.0, rt * fz)
        _add(f, 0, tcx, 0.0, 0.0, -fz)
        measures[k, M_THETA] = theta


@njit(cache=True, inline="always")
def _add(f, body, rx, ry, fx, fy):
    """Add a force ``(fx, fy)`` at offset ``(rx, ry)`` from the node of ``body``."""
    k = 3 * body
    f[k] += fx
    f[k + 1] += fy
    f[k + 2] += rx * fy - ry * fx
