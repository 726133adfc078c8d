"""The Magic Formula tire, PAC2002 / MF-Tyre 5.2 and MF-Tyre 6.1/6.2, compiled on plain floats.

Equations: H. B. Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. (Butterworth-Heinemann, 2012),
section 4.3.2, numbered (4.E1)-(4.E78) as there; the MF 6.1 pressure terms as in I. J. M.
Besselink, A. J. C. Schmeitz, H. B. Pacejka, "An improved Magic Formula/Swift tyre model that can
handle inflation pressure changes", Vehicle System Dynamics 48 (S1), 2010. PAC2002 / MF 5.2 is the
same structure without the pressure terms, with its own load-camber forms of ``K_ya``, ``S_Hy``,
``S_Vy``, ``B_t``, ``D_t``, ``D_r`` and camber scaled by ``LGAX``/``LGAY``/``LGAZ`` (Pacejka, 2nd
ed., 2006, section 4.3.2; the MSC.ADAMS PAC2002 tire documentation). Where the two formats differ
the code says which is which. Every function reads its coefficients from a tire's parameter block
``p[o + TB_<KEY>]`` (:mod:`rollplane.tires._layout`, SI; the keys are the .tir file's).

Conventions: TYDEX / ISO W-axis, the file's own
-----------------------------------------------
Axes at the contact point: x forward along the wheel plane's intersection with the road, y to
the LEFT, z up. Inputs:

* ``fz`` [N]: vertical load, positive in compression (``fz <= 0``: no force at all).
* ``kappa`` [-]: longitudinal slip ``-V_sx / |V_x|`` (4.E5): positive when driving (the tread
  moves backward relative to the road), ``-1`` at a locked wheel.
* ``alpha`` [rad]: slip angle, ``tan(alpha) = V_sy / |V_x|`` with ``V_sy`` the contact point's
  lateral slip velocity along the W-axis y (to the left) and ``V_x`` the wheel's forward speed:
  the wheel moving to its LEFT relative to where it points has ``alpha > 0``. The formula uses
  ``alpha* = tan(alpha)`` (4.E3, forward rolling; ``vx < 0`` enters only the trail's sign).
* ``gamma`` [rad]: inclination, the wheel plane's rotation about the W-axis x: ``gamma > 0`` when
  the wheel's top leans to the RIGHT (toward -y). For a car's right wheel that is SAE camber
  "top out" positive; for the left wheel ISO ``gamma`` = -SAE camber.

Outputs ``fx`` [N] (positive forward), ``fy`` [N] (positive to the left), ``mz`` [N m] (about z
up). For a typical file (``PKY1 < 0``, as every TNO/ADAMS file has it) the force opposes the
slip: ``alpha > 0`` gives ``fy < 0`` (cornering stiffness ``dFy/dalpha < 0``), ``gamma > 0`` gives
``fy < 0`` (camber thrust toward the lean), ``kappa > 0`` gives ``fx > 0``, and the aligning
moment turns the wheel toward its velocity: ``mz > 0`` for ``alpha > 0`` at small slip.

Not modelled: turn slip (every zeta factor of 4.E1-4.E78 is 1, Pacejka's rule for negligible
path curvature and spin), the speed dependence of friction (``LMUV`` = 0), the overturning and
rolling-resistance moments ``Mx``/``My``, and the transient (relaxation) behaviour, which is the
handling model's lateral-deflection state. Range clipping and TYRESIDE mirroring are applied by
:func:`rollplane.tires.compiled.tire_forces`, not here.
"""
from __future__ import annotations

import math

from numba import njit

# the block's positions TB_<KEY> (the .tir keys) and KIND_MF61
from ._layout import *  # noqa: F401,F403,F405

# Pacejka's small numbers against division by zero (eps_x, eps_y, eps_K of 4.E16, 4.E26, 4.E39)
EPS = 1e-6
# eps_V [m^2/s^2] of the cosine of the slip angle cos'(alpha) = V_cx / V_c' (4.E6)
EPS_V = 1e-6
# A_mu of the composite friction scaling (4.E8), Pacejka's suggested value
A_MU = 10.0


@njit(cache=True, inline="always")
def _sign(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@njit(cache=True, inline="always")
def _kya_prime(kya):
    """``K_ya' = K_ya + eps_K sgn(K_ya)`` (4.E39): kept away from zero with its own sign."""
    return kya + (EPS if kya >= 0.0 else -EPS)


@njit(cache=True, inline="always")
def _shape(b, c, e, x):
    """``C arctan{Bx - E(Bx - arctan Bx)}``: the argument of the Magic Formula (4.E9)."""
    bx = b * x
    if e == 0.0:       # exactly C arctan(Bx): one transcendental call saved
        return c * math.atan(bx)
    return c * math.atan(bx - e * (bx - math.atan(bx)))


@njit(cache=True, inline="always")
def _cos_atan(x):
    """``cos(arctan x) = 1 / sqrt(1 + x^2)`` without the two transcendental calls."""
    return 1.0 / math.sqrt(1.0 + x * x)


@njit(cache=True, inline="always")
def _weight_at_shift(b, c, e, shift):
    """``cos(C arctan{B S - E(B S - arctan B S)})`` of a combined-slip weight's shift ``S``
    (4.E52, 4.E60): exactly 1 when ``S`` is 0, as in most files."""
    return 1.0 if shift == 0.0 else math.cos(_shape(b, c, e, shift))


@njit(cache=True, inline="always")
def _shape_and_slope(b, c, e, x):
    """:func:`_shape` and its derivative with respect to ``x`` (for the cornering stiffness),
    sharing ``arctan(Bx)``."""
    bx = b * x
    if e == 0.0:
        u = bx
        shape = c * math.atan(bx)
    else:
        u = bx - e * (bx - math.atan(bx))
        shape = c * math.atan(u)
    return shape, c * (b - e * (b - b / (1.0 + bx * bx))) / (1.0 + u * u)


@njit(cache=True)
def operating_point(p, o, fz, gamma):
    """Normalised load and pressure, and the inclination as the formula's camber variables.

    Returns ``(fz0p, dfz, dpi, gx, gy, gz)``: the scaled nominal load ``F_z0' = LFZO FNOMIN``
    [N] (4.E1), ``df_z`` (4.E2a), ``dp_i`` (4.E2b; 0 for PAC2002), and the camber variables of
    the longitudinal, lateral and aligning equations [rad]: MF 6.1 ``gamma`` in the friction
    of ``Fx`` (4.E13) and ``gamma* = sin(gamma)`` (4.E4) elsewhere, PAC2002 ``gamma LGAX``,
    ``gamma LGAY``, ``gamma LGAZ``.
    """
    fz0p = p[o + TB_LFZO] * p[o + TB_FNOMIN]
    dfz = (fz - fz0p) / fz0p
    if p[o + TB_KIND] == KIND_MF61:
        dpi = (p[o + TB_PRESSURE] - p[o + TB_NOMPRES]) / p[o + TB_NOMPRES]
        g = math.sin(gamma)
        return fz0p, dfz, dpi, gamma, g, g
    return fz0p, dfz, 0.0, gamma * p[o + TB_LGAX], gamma * p[o + TB_LGAY], gamma * p[o + TB_LGAZ]


@njit(cache=True, inline="always")
def _composite_mu(p, o, name):
    """``(LMU*, LMU')``: the friction scaling and its composite form (4.E7-4.E8; LMUV = 0)
    for MF 6.1; PAC2002 uses the scaling factor as it is in both places."""
    lam = p[o + name]
    if p[o + TB_KIND] == KIND_MF61:
        return lam, A_MU * lam / (1.0 + (A_MU - 1.0) * lam)
    return lam, lam


@njit(cache=True)
def fx_pure(p, o, fz, kappa, dfz, dpi, gx):
    """Pure longitudinal slip (4.E9-4.E18): ``(Fx0 [N], K_xk [N])``."""
    lmux, lmux_p = _composite_mu(p, o, TB_LMUX)
    shx = (p[o + TB_PHX1] + p[o + TB_PHX2] * dfz) * p[o + TB_LHX]                      # 4.E17
    kx = kappa + shx                                                                  # 4.E10
    svx = fz * (p[o + TB_PVX1] + p[o + TB_PVX2] * dfz) * p[o + TB_LVX] * lmux_p       # 4.E18
    if kappa == 0.0 and shx == 0.0:   # free rolling: sin(0) = 0, and K_xk only multiplies kappa
        return svx, 0.0
    cx = p[o + TB_PCX1] * p[o + TB_LCX]                                               # 4.E11
    mux = ((p[o + TB_PDX1] + p[o + TB_PDX2] * dfz)
           * (1.0 + p[o + TB_PPX3] * dpi + p[o + TB_PPX4] * dpi * dpi)
           * (1.0 - p[o + TB_PDX3] * gx * gx) * lmux)                                 # 4.E13
    dx = mux * fz                                                                     # 4.E12
    ex = ((p[o + TB_PEX1] + p[o + TB_PEX2] * dfz + p[o + TB_PEX3] * dfz * dfz)
          * (1.0 - p[o + TB_PEX4] * _sign(kx)) * p[o + TB_LEX])                       # 4.E14
    ex = min(ex, 1.0)
    kxk = (fz * (p[o + TB_PKX1] + p[o + TB_PKX2] * dfz) * math.exp(p[o + TB_PKX3] * dfz)
           * (1.0 + p[o + TB_PPX1] * dpi + p[o + TB_PPX2] * dpi * dpi) * p[o + TB_LKX])  # 4.E15
    bx = kxk / (cx * dx + EPS)                                                        # 4.E16
    return dx * math.sin(_shape(bx, cx, ex, kx)) + svx, kxk                           # 4.E9


@njit(cache=True, inline="always")
def _fy_load_terms(p, o, fz, fz0p, dfz, dpi, gy):
    """The lateral factors that do not depend on the slip: ``(By, Cy, Dy, SHy, SVy, K_ya, mu_y)``
    (see :func:`fy_pure_coefficients`)."""
    lmuy, lmuy_p = _composite_mu(p, o, TB_LMUY)
    cy = p[o + TB_PCY1] * p[o + TB_LCY]                                               # 4.E21
    muy = ((p[o + TB_PDY1] + p[o + TB_PDY2] * dfz)
           * (1.0 + p[o + TB_PPY3] * dpi + p[o + TB_PPY4] * dpi * dpi)
           * (1.0 - p[o + TB_PDY3] * gy * gy) * lmuy)                                 # 4.E23
    dy = muy * fz                                                                     # 4.E22
    if p[o + TB_KIND] == KIND_MF61:
        kya = (p[o + TB_PKY1] * fz0p * (1.0 + p[o + TB_PPY1] * dpi)
               * (1.0 - p[o + TB_PKY3] * abs(gy))
               * math.sin(p[o + TB_PKY4] * math.atan(
                   (fz / fz0p) / ((p[o + TB_PKY2] + p[o + TB_PKY5] * gy * gy)
                                  * (1.0 + p[o + TB_PPY2] * dpi))))
               * p[o + TB_LKY])                                                       # 4.E25
        kyg0 = (fz * (p[o + TB_PKY6] + p[o + TB_PKY7] * dfz) * (1.0 + p[o + TB_PPY5] * dpi)
                * p[o + TB_LKYC])                                                     # 4.E30
        svyg = fz * (p[o + TB_PVY3] + p[o + TB_PVY4] * dfz) * gy * p[o + TB_LKYC] * lmuy_p  # 4.E28
        svy = fz * (p[o + TB_PVY1] + p[o + TB_PVY2] * dfz) * p[o + TB_LVY] * lmuy_p + svyg  # 4.E29
        shy = ((p[o + TB_PHY1] + p[o + TB_PHY2] * dfz) * p[o + TB_LHY]
               + (kyg0 * gy - svyg) / _kya_prime(kya))                                # 4.E27
    else:
        x = fz / (p[o + TB_PKY2] * fz0p)     # sin(2 arctan x) = 2x / (1 + x^2)
        kya = (p[o + TB_PKY1] * fz0p * (2.0 * x / (1.0 + x * x))
               * (1.0 - p[o + TB_PKY3] * abs(gy)) * p[o + TB_LKY])
        shy = (p[o + TB_PHY1] + p[o + TB_PHY2] * dfz) * p[o + TB_LHY] + p[o + TB_PHY3] * gy
        svy = fz * ((p[o + TB_PVY1] + p[o + TB_PVY2] * dfz) * p[o + TB_LVY]
                    + (p[o + TB_PVY3] + p[o + TB_PVY4] * dfz) * gy) * lmuy
    by = kya / (cy * dy + EPS)                                                        # 4.E26
    return by, cy, dy, shy, svy, kya, muy


@njit(cache=True, inline="always")
def _fy_curvature(p, o, dfz, gy, ay):
    """``E_y`` (4.E24) at ``alpha_y = ay`` (4.E20): the only lateral factor that depends on the
    slip (through the sign of ``alpha_y``)."""
    ey = ((p[o + TB_PEY1] + p[o + TB_PEY2] * dfz)
          * (1.0 + p[o + TB_PEY5] * gy * gy - (p[o + TB_PEY3] + p[o + TB_PEY4] * gy) * _sign(ay))
          * p[o + TB_LEY])                                                            # 4.E24
    return min(ey, 1.0)


@njit(cache=True)
def fy_pure_coefficients(p, o, fz, alpha_s, fz0p, dfz, dpi, gy):
    """The lateral Magic Formula's factors: ``(By, Cy, Dy, Ey, SHy, SVy, K_ya, mu_y)``.

    MF 6.1: 4.E20-4.E30. PAC2002: ``K_ya = PKY1 F_z0' sin(2 arctan(F_z / (PKY2 F_z0')))
    (1 - PKY3 |gamma_y|) LKY``, ``S_Hy = (PHY1 + PHY2 df_z) LHY + PHY3 gamma_y``, ``S_Vy = F_z
    ((PVY1 + PVY2 df_z) LVY + (PVY3 + PVY4 df_z) gamma_y) LMUY``. ``alpha_s`` is ``alpha*``.
    """
    by, cy, dy, shy, svy, kya, muy = _fy_load_terms(p, o, fz, fz0p, dfz, dpi, gy)
    ey = _fy_curvature(p, o, dfz, gy, alpha_s + shy)                                  # 4.E20
    return by, cy, dy, ey, shy, svy, kya, muy


@njit(cache=True)
def load_point(p, o, fz, gamma):
    """Every term of the formula that depends on the load and inclination only, not on the slip:
    ``(fz0p, dfz, dpi, gx, gy, gz, By, Cy, Dy, SHy, SVy, K_ya, mu_y)``
    (:func:`operating_point`, :func:`fy_pure_coefficients` without ``E_y``).

    :func:`magic_formula_at` (the forces) and :func:`cornering_stiffness_at` (``dFy/dalpha``)
    both start from it, so that a caller needing both at one load (the handling model's
    relaxation length ``sigma_y = C_alpha(F_z) / K_tl``, then the forces) computes it once.
    ``fz`` [N] > 0, ``gamma`` [rad] as :func:`magic_formula`.
    """
    fz0p, dfz, dpi, gx, gy, gz = operating_point(p, o, fz, gamma)
    by, cy, dy, shy, svy, kya, muy = _fy_load_terms(p, o, fz, fz0p, dfz, dpi, gy)
    return fz0p, dfz, dpi, gx, gy, gz, by, cy, dy, shy, svy, kya, muy


@njit(cache=True)
def fy_pure(p, o, fz, alpha_s, fz0p, dfz, dpi, gy):
    """Pure lateral slip ``Fy0`` [N] (4.E19) at ``alpha* = alpha_s``."""
    by, cy, dy, ey, shy, svy, kya, muy = fy_pure_coefficients(p, o, fz, alpha_s, fz0p, dfz, dpi,
                                                              gy)
    return dy * math.sin(_shape(by, cy, ey, alpha_s + shy)) + svy


@njit(cache=True)
def magic_formula(p, o, fz, kappa, alpha, gamma, vx):
    """Combined-slip ``(Fx, Fy, Mz)`` [N, N, N m] of one tire in its file's W-axis frame.

    Parameters
    ----------
    p : ndarray
        Parameter vector holding the tire's block at offset ``o`` (int).
    fz : float
        Vertical load [N], > 0 (the caller handles lift-off and the file's range).
    kappa, alpha, gamma : float
        Longitudinal slip [-], slip angle [rad], inclination [rad] (module docstring).
    vx : float
        Wheel-centre forward speed ``V_cx`` [m/s]: its sign enters the trail and residual
        moment (4.E42, 4.E47) and ``cos'(alpha) = V_cx / V_c'`` (4.E6), with the wheel centre's
        lateral velocity ``V_cy = |V_cx| tan(alpha)``; ``+-inf`` is the limit of speed
        (``cos'(alpha) = +-cos(alpha)``). At ``V_cx = 0`` trail and residual moment vanish.
    """
    return magic_formula_at(p, o, load_point(p, o, fz, gamma), fz, kappa, alpha, vx)


@njit(cache=True)
def magic_formula_at(p, o, point, fz, kappa, alpha, vx):
    """:func:`magic_formula` at the :func:`load_point` ``point`` of ``(fz, gamma)``."""
    fz0p, dfz, dpi, gx, gy, gz, by, cy, dy, shy, svy, kya, muy = point
    alpha_s = math.tan(alpha)                                                         # 4.E3
    if math.isinf(vx):
        vx_sign = 1.0 if vx > 0.0 else -1.0
        cos_alpha = vx_sign * math.cos(alpha)
    else:
        vx_sign = _sign(vx)
        cos_alpha = vx / math.sqrt(vx * vx * (1.0 + alpha_s * alpha_s) + EPS_V)       # 4.E6
    mf61 = p[o + TB_KIND] == KIND_MF61
    lmuy = p[o + TB_LMUY]
    r0 = p[o + TB_UNLOADED_RADIUS]

    # pure slip
    fx0, kxk = fx_pure(p, o, fz, kappa, dfz, dpi, gx)
    ey = _fy_curvature(p, o, dfz, gy, alpha_s + shy)                                  # 4.E20
    fy0 = dy * math.sin(_shape(by, cy, ey, alpha_s + shy)) + svy                      # 4.E19

    # combined slip, longitudinal (4.E50-4.E57): no force to weight without a pure-slip one
    fx = 0.0
    if fx0 != 0.0:
        shxa = p[o + TB_RHX1]                                                         # 4.E57
        bxa = ((p[o + TB_RBX1] + p[o + TB_RBX3] * gy * gy)  # gamma* (MF 6.1 only has RBX3)
               * _cos_atan(p[o + TB_RBX2] * kappa) * p[o + TB_LXAL])                  # 4.E54
        cxa = p[o + TB_RCX1]                                                          # 4.E55
        exa = min(p[o + TB_REX1] + p[o + TB_REX2] * dfz, 1.0)                         # 4.E56
        gxa = (math.cos(_shape(bxa, cxa, exa, alpha_s + shxa))                        # 4.E51, 4.E53
               / _weight_at_shift(bxa, cxa, exa, shxa))                               # 4.E52
        fx = gxa * fx0                                                                # 4.E50

    # combined slip, lateral (4.E58-4.E67)
    svyk = 0.0
    gyk = 1.0            # at kappa = 0 exactly: G_yk = 1 and S_Vyk = 0 (sin 0)
    if kappa != 0.0:
        shyk = p[o + TB_RHY1] + p[o + TB_RHY2] * dfz                                  # 4.E65
        byk = ((p[o + TB_RBY1] + p[o + TB_RBY4] * gy * gy)
               * _cos_atan(p[o + TB_RBY2] * (alpha_s - p[o + TB_RBY3]))
               * p[o + TB_LYKA])                                                      # 4.E62
        cyk = p[o + TB_RCY1]                                                          # 4.E63
        eyk = min(p[o + TB_REY1] + p[o + TB_REY2] * dfz, 1.0)                         # 4.E64
        dvyk = (muy * fz * (p[o + TB_RVY1] + p[o + TB_RVY2] * dfz + p[o + TB_RVY3] * gy)
                * _cos_atan(p[o + TB_RVY4] * alpha_s))                                # 4.E67
        if dvyk != 0.0:
            svyk = (dvyk * math.sin(p[o + TB_RVY5] * math.atan(p[o + TB_RVY6] * kappa))
                    * p[o + TB_LVYKA])                                                # 4.E66
        gyk = (math.cos(_shape(byk, cyk, eyk, kappa + shyk))                          # 4.E59, 4.E61
               / _weight_at_shift(byk, cyk, eyk, shyk))                               # 4.E60
    fy = gyk * fy0 + svyk                                                             # 4.E58

    # aligning moment: pneumatic trail (4.E33-4.E35, 4.E40-4.E44)
    sht = p[o + TB_QHZ1] + p[o + TB_QHZ2] * dfz + (p[o + TB_QHZ3] + p[o + TB_QHZ4] * dfz) * gz  # 4.E35
    at = alpha_s + sht                                                                # 4.E34
    bt_load = p[o + TB_QBZ1] + p[o + TB_QBZ2] * dfz + p[o + TB_QBZ3] * dfz * dfz
    dt0 = (fz * (r0 / fz0p) * (p[o + TB_QDZ1] + p[o + TB_QDZ2] * dfz)
           * (1.0 - p[o + TB_PPZ1] * dpi) * p[o + TB_LTR] * vx_sign)                  # 4.E42
    if mf61:
        bt = (bt_load * (1.0 + p[o + TB_QBZ5] * abs(gz) + p[o + TB_QBZ6] * gz * gz)
              * p[o + TB_LKY] / lmuy)                                                 # 4.E40
        dt = dt0 * (1.0 + p[o + TB_QDZ3] * abs(gz) + p[o + TB_QDZ4] * gz * gz)        # 4.E43
    else:   # PAC2002: signed camber in B_t's and D_t's linear terms
        bt = (bt_load * (1.0 + p[o + TB_QBZ4] * gz + p[o + TB_QBZ5] * abs(gz))
              * p[o + TB_LKY] / lmuy)
        dt = dt0 * (1.0 + p[o + TB_QDZ3] * gz + p[o + TB_QDZ4] * gz * gz)
    ct = p[o + TB_QCZ1]                                                               # 4.E41
    et = p[o + TB_QEZ1] + p[o + TB_QEZ2] * dfz + p[o + TB_QEZ3] * dfz * dfz
    et_shape = p[o + TB_QEZ4] + p[o + TB_QEZ5] * gz
    if et_shape != 0.0:
        et *= 1.0 + et_shape * (2.0 / math.pi) * math.atan(bt * ct * at)
    et = min(et, 1.0)                                                                 # 4.E44

    # residual moment (4.E36-4.E38, 4.E45-4.E47)
    kya_p = _kya_prime(kya)
    ar = alpha_s + shy + svy / kya_p                                                  # 4.E37, 4.E38
    br = p[o + TB_QBZ9] * p[o + TB_LKY] / lmuy + p[o + TB_QBZ10] * by * cy            # 4.E45
    if mf61:
        camber_moment = (((p[o + TB_QDZ8] + p[o + TB_QDZ9] * dfz) * (1.0 + p[o + TB_PPZ2] * dpi)
                          + (p[o + TB_QDZ10] + p[o + TB_QDZ11] * dfz) * abs(gz))
                         * gz * p[o + TB_LKZC])
    else:
        camber_moment = (p[o + TB_QDZ8] + p[o + TB_QDZ9] * dfz) * gz
    dr = (fz * r0 * ((p[o + TB_QDZ6] + p[o + TB_QDZ7] * dfz) * p[o + TB_LRES] + camber_moment)
          * lmuy * vx_sign * cos_alpha)                                               # 4.E47

    # combined slip aligning moment (4.E71-4.E78)
    ratio = kxk / kya_p
    slip_share = ratio * ratio * kappa * kappa
    if slip_share == 0.0:   # sqrt(a^2) sgn(a) = a: two square roots saved at free rolling
        at_eq = at                                                                    # 4.E77
        ar_eq = ar                                                                    # 4.E78
    else:
        at_eq = math.sqrt(at * at + slip_share) * _sign(at)                           # 4.E77
        ar_eq = math.sqrt(ar * ar + slip_share) * _sign(ar)                           # 4.E78
    t = dt * math.cos(_shape(bt, ct, et, at_eq)) * cos_alpha                          # 4.E73
    mzr = dr * _cos_atan(br * ar_eq)                                                  # 4.E75 (C_r = 1, 4.E46)
    s = r0 * (p[o + TB_SSZ1] + p[o + TB_SSZ2] * (fy / fz0p)
              + (p[o + TB_SSZ3] + p[o + TB_SSZ4] * dfz) * gz) * p[o + TB_LS]          # 4.E76
    fy_prime = fy - svyk                                                              # 4.E74
    mz = -t * fy_prime + mzr + s * fx                                                 # 4.E71
    return fx, fy, mz


@njit(cache=True)
def mf_cornering_stiffness(p, o, fz, gamma):
    """``dFy/dalpha`` [N/rad] at ``alpha = 0``, ``kappa = 0`` (pure slip, 4.E19 differentiated;
    ``d alpha*/d alpha = 1`` at 0). Equals ``K_ya`` (4.E25) when ``S_Hy`` is 0."""
    return cornering_stiffness_at(p, o, load_point(p, o, fz, gamma))


@njit(cache=True)
def cornering_stiffness_at(p, o, point):
    """:func:`mf_cornering_stiffness` at the :func:`load_point` ``point``."""
    fz0p, dfz, dpi, gx, gy, gz, by, cy, dy, shy, svy, kya, muy = point
    ey = _fy_curvature(p, o, dfz, gy, shy)          # alpha_y = S_Hy at alpha = 0 (4.E20)
    # at alpha = 0 and kappa = 0: G_yk = 1, S_Vyk = 0 (sin 0), so Fy = Fy0 locally
    shape, slope = _shape_and_slope(by, cy, ey, shy)
    return dy * math.cos(shape) * slope
