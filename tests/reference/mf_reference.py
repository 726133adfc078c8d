"""An independent plain-NumPy transcription of the Magic Formula, for the tests only.

Written from the published equations -- H. B. Pacejka, Tire and Vehicle Dynamics, 3rd ed.
(2012), section 4.3.2, eqs. (4.E1)-(4.E78) for MF 6.1 (with the inflation-pressure terms of
Besselink, Schmeitz & Pacejka, VSD 48 S1, 2010), and the PAC2002 / MF 5.2 forms of the 2nd ed.
(2006) / the MSC.ADAMS PAC2002 documentation -- separately from ``rollplane.tires`` and without
calling it: its own minimal .tir reader (SI files only), NumPy arrays throughout, every factor
spelled out as published (no algebraic shortcuts, no early exits). Turn slip is neglected (all
zeta = 1) and LMUV = 0, as in the package. Inputs: ``alpha`` with ``tan(alpha) = V_sy/|V_x|``,
rolling forward, ``cos'(alpha) = cos(alpha)`` (the limit of speed).
"""
from __future__ import annotations

import numpy as np

EPS = 1e-6          # eps_x, eps_y, eps_K (4.E16, 4.E26, 4.E39)
A_MU = 10.0         # 4.E8


def read_simple_tir(path):
    """``{KEY: float or str}`` of an SI .tir file (keys upper case, first occurrence wins)."""
    values = {}
    for line in open(path, encoding="utf-8"):
        line = line.strip()
        if not line or line[0] in "$![" or "=" not in line:
            continue
        key, value = (part.strip() for part in line.split("=", 1))
        if value.startswith("'"):
            value = value[1:value.index("'", 1)]
        else:
            value = value.split("$")[0].split("!")[0].strip()
            value = float(value)
        values.setdefault(key.upper(), value)
    return values


class _Coefficients(dict):
    """Missing scaling factors are 1, other coefficients 0 (the format's rule)."""

    def __missing__(self, key):
        return 1.0 if key.startswith("L") else 0.0


def _mf(B, C, D, E, x):
    """D sin[C arctan{Bx - E(Bx - arctan(Bx))}]"""
    return D * np.sin(C * np.arctan(B * x - E * (B * x - np.arctan(B * x))))


def _mf_cos(B, C, D, E, x):
    return D * np.cos(C * np.arctan(B * x - E * (B * x - np.arctan(B * x))))


def mf61(values, Fz, kappa, alpha, gamma, pressure=None):
    """MF 6.1: ``(Fx, Fy, Mz)`` of combined slip, eqs. (4.E1)-(4.E78)."""
    q = _Coefficients(values)
    Fz, kappa, alpha, gamma = np.broadcast_arrays(*(np.asarray(v, float)
                                                    for v in (Fz, kappa, alpha, gamma)))
    Fz0 = q["FNOMIN"]
    R0 = q["UNLOADED_RADIUS"]
    pi0 = q["NOMPRES"]
    p_i = pressure if pressure is not None else q.get("INFLPRES", pi0)

    Fz0_ = q["LFZO"] * Fz0                                      # (4.E1)
    dfz = (Fz - Fz0_) / Fz0_                                    # (4.E2a)
    dpi = (p_i - pi0) / pi0                                     # (4.E2b)
    alpha_s = np.tan(alpha)                                     # (4.E3), V_cx > 0
    gamma_s = np.sin(gamma)                                     # (4.E4)
    cos_p = np.cos(alpha)                                       # (4.E6), V -> infinity
    LMUX_s = q["LMUX"]                                          # (4.E7), LMUV = 0
    LMUY_s = q["LMUY"]
    LMUX_p = A_MU * LMUX_s / (1 + (A_MU - 1) * LMUX_s)          # (4.E8)
    LMUY_p = A_MU * LMUY_s / (1 + (A_MU - 1) * LMUY_s)
    zeta = 1.0                                                  # no turn slip

    # --- pure longitudinal slip
    SHx = (q["PHX1"] + q["PHX2"] * dfz) * q["LHX"]              # (4.E17)
    kappa_x = kappa + SHx                                       # (4.E10)
    Cx = q["PCX1"] * q["LCX"]                                   # (4.E11)
    mux = ((q["PDX1"] + q["PDX2"] * dfz) * (1 + q["PPX3"] * dpi + q["PPX4"] * dpi ** 2)
           * (1 - q["PDX3"] * gamma ** 2) * LMUX_s)             # (4.E13)
    Dx = mux * Fz * zeta                                        # (4.E12)
    Ex = ((q["PEX1"] + q["PEX2"] * dfz + q["PEX3"] * dfz ** 2)
          * (1 - q["PEX4"] * np.sign(kappa_x)) * q["LEX"])      # (4.E14)
    Ex = np.minimum(Ex, 1.0)
    Kxk = (Fz * (q["PKX1"] + q["PKX2"] * dfz) * np.exp(q["PKX3"] * dfz)
           * (1 + q["PPX1"] * dpi + q["PPX2"] * dpi ** 2) * q["LKX"])   # (4.E15)
    Bx = Kxk / (Cx * Dx + EPS)                                  # (4.E16)
    SVx = Fz * (q["PVX1"] + q["PVX2"] * dfz) * q["LVX"] * LMUX_p * zeta  # (4.E18)
    Fx0 = _mf(Bx, Cx, Dx, Ex, kappa_x) + SVx                    # (4.E9)

    # --- pure lateral slip
    Cy = q["PCY1"] * q["LCY"]                                   # (4.E21)
    muy = ((q["PDY1"] + q["PDY2"] * dfz) * (1 + q["PPY3"] * dpi + q["PPY4"] * dpi ** 2)
           * (1 - q["PDY3"] * gamma_s ** 2) * LMUY_s)           # (4.E23)
    Dy = muy * Fz * zeta                                        # (4.E22)
    Kya = (q["PKY1"] * Fz0_ * (1 + q["PPY1"] * dpi) * (1 - q["PKY3"] * np.abs(gamma_s))
           * np.sin(q["PKY4"] * np.arctan((Fz / Fz0_)
                                          / ((q["PKY2"] + q["PKY5"] * gamma_s ** 2)
                                             * (1 + q["PPY2"] * dpi))))
           * zeta * q["LKY"])                                   # (4.E25)
    Kyg0 = Fz * (q["PKY6"] + q["PKY7"] * dfz) * (1 + q["PPY5"] * dpi) * q["LKYC"]  # (4.E30)
    SVyg = Fz * (q["PVY3"] + q["PVY4"] * dfz) * gamma_s * q["LKYC"] * LMUY_p * zeta  # (4.E28)
    SVy = Fz * (q["PVY1"] + q["PVY2"] * dfz) * q["LVY"] * LMUY_p * zeta + SVyg      # (4.E29)
    Kya_ = Kya + EPS * np.where(Kya >= 0, 1.0, -1.0)          # (4.E39)
    SHy = ((q["PHY1"] + q["PHY2"] * dfz) * q["LHY"]
           + (Kyg0 * gamma_s - SVyg) / Kya_ * zeta + zeta - 1)  # (4.E27)
    alpha_y = alpha_s + SHy                                     # (4.E20)
    Ey = ((q["PEY1"] + q["PEY2"] * dfz)
          * (1 + q["PEY5"] * gamma_s ** 2 - (q["PEY3"] + q["PEY4"] * gamma_s) * np.sign(alpha_y))
          * q["LEY"])                                           # (4.E24)
    Ey = np.minimum(Ey, 1.0)
    By = Kya / (Cy * Dy + EPS)                                  # (4.E26)
    Fy0 = _mf(By, Cy, Dy, Ey, alpha_y) + SVy                    # (4.E19)

    # --- pure aligning moment
    SHt = q["QHZ1"] + q["QHZ2"] * dfz + (q["QHZ3"] + q["QHZ4"] * dfz) * gamma_s  # (4.E35)
    alpha_t = alpha_s + SHt                                     # (4.E34)
    Bt = ((q["QBZ1"] + q["QBZ2"] * dfz + q["QBZ3"] * dfz ** 2)
          * (1 + q["QBZ5"] * np.abs(gamma_s) + q["QBZ6"] * gamma_s ** 2)
          * q["LKY"] / LMUY_s)                                  # (4.E40)
    Ct = q["QCZ1"]                                              # (4.E41)
    Dt0 = Fz * (R0 / Fz0_) * (q["QDZ1"] + q["QDZ2"] * dfz) * (1 - q["PPZ1"] * dpi) * q["LTR"]  # (4.E42)
    Dt = Dt0 * (1 + q["QDZ3"] * np.abs(gamma_s) + q["QDZ4"] * gamma_s ** 2) * zeta  # (4.E43)
    Et = ((q["QEZ1"] + q["QEZ2"] * dfz + q["QEZ3"] * dfz ** 2)
          * (1 + (q["QEZ4"] + q["QEZ5"] * gamma_s) * (2 / np.pi) * np.arctan(Bt * Ct * alpha_t)))  # (4.E44)
    Et = np.minimum(Et, 1.0)
    SHf = SHy + SVy / Kya_                                      # (4.E38)
    alpha_r = alpha_s + SHf                                     # (4.E37)
    Br = (q["QBZ9"] * q["LKY"] / LMUY_s + q["QBZ10"] * By * Cy) * zeta  # (4.E45)
    Cr = zeta                                                   # (4.E46)
    Dr = (Fz * R0 * ((q["QDZ6"] + q["QDZ7"] * dfz) * q["LRES"] * zeta
                     + ((q["QDZ8"] + q["QDZ9"] * dfz) * (1 + q["PPZ2"] * dpi)
                        + (q["QDZ10"] + q["QDZ11"] * dfz) * np.abs(gamma_s)) * gamma_s
                     * q["LKZC"] * zeta) * LMUY_s * cos_p + zeta - 1)  # (4.E47)

    # --- combined slip, Fx
    SHxa = q["RHX1"]                                            # (4.E57)
    alpha_S = alpha_s + SHxa                                    # (4.E53)
    Bxa = (q["RBX1"] + q["RBX3"] * gamma_s ** 2) * np.cos(np.arctan(q["RBX2"] * kappa)) * q["LXAL"]  # (4.E54)
    Cxa = q["RCX1"]                                             # (4.E55)
    Exa = np.minimum(q["REX1"] + q["REX2"] * dfz, 1.0)          # (4.E56)
    Gxa0 = _mf_cos(Bxa, Cxa, 1.0, Exa, SHxa)                    # (4.E52)
    Gxa = _mf_cos(Bxa, Cxa, 1.0, Exa, alpha_S) / Gxa0           # (4.E51)
    Fx = Gxa * Fx0                                              # (4.E50)

    # --- combined slip, Fy
    SHyk = q["RHY1"] + q["RHY2"] * dfz                          # (4.E65)
    kappa_S = kappa + SHyk                                      # (4.E61)
    Byk = ((q["RBY1"] + q["RBY4"] * gamma_s ** 2)
           * np.cos(np.arctan(q["RBY2"] * (alpha_s - q["RBY3"]))) * q["LYKA"])  # (4.E62)
    Cyk = q["RCY1"]                                             # (4.E63)
    Eyk = np.minimum(q["REY1"] + q["REY2"] * dfz, 1.0)          # (4.E64)
    DVyk = (muy * Fz * (q["RVY1"] + q["RVY2"] * dfz + q["RVY3"] * gamma_s)
            * np.cos(np.arctan(q["RVY4"] * alpha_s)) * zeta)    # (4.E67)
    SVyk = DVyk * np.sin(q["RVY5"] * np.arctan(q["RVY6"] * kappa)) * q["LVYKA"]  # (4.E66)
    Gyk0 = _mf_cos(Byk, Cyk, 1.0, Eyk, SHyk)                    # (4.E60)
    Gyk = _mf_cos(Byk, Cyk, 1.0, Eyk, kappa_S) / Gyk0           # (4.E59)
    Fy = Gyk * Fy0 + SVyk                                       # (4.E58)

    # --- combined slip, Mz
    alpha_t_eq = np.sqrt(alpha_t ** 2 + (Kxk / Kya_) ** 2 * kappa ** 2) * np.sign(alpha_t)  # (4.E77)
    alpha_r_eq = np.sqrt(alpha_r ** 2 + (Kxk / Kya_) ** 2 * kappa ** 2) * np.sign(alpha_r)  # (4.E78)
    s = R0 * (q["SSZ1"] + q["SSZ2"] * (Fy / Fz0_) + (q["SSZ3"] + q["SSZ4"] * dfz) * gamma_s) * q["LS"]  # (4.E76)
    Mzr = Dr * np.cos(Cr * np.arctan(Br * alpha_r_eq))          # (4.E75)
    t = _mf_cos(Bt, Ct, Dt, Et, alpha_t_eq) * cos_p             # (4.E73)
    Fy_ = Fy - SVyk                                             # (4.E74)
    Mz = -t * Fy_ + Mzr + s * Fx                                # (4.E71)
    return Fx, Fy, Mz


def pac2002(values, Fz, kappa, alpha, gamma):
    """PAC2002 / MF 5.2: ``(Fx, Fy, Mz)`` of combined slip (no pressure terms; camber scaled
    by LGAX, LGAY, LGAZ)."""
    q = _Coefficients(values)
    Fz, kappa, alpha, gamma = np.broadcast_arrays(*(np.asarray(v, float)
                                                    for v in (Fz, kappa, alpha, gamma)))
    Fz0 = q["FNOMIN"]
    R0 = q["UNLOADED_RADIUS"]
    Fz0_ = q["LFZO"] * Fz0
    dfz = (Fz - Fz0_) / Fz0_
    a = np.tan(alpha)
    cos_a = np.cos(alpha)
    gx, gy, gz = gamma * q["LGAX"], gamma * q["LGAY"], gamma * q["LGAZ"]

    # pure Fx
    SHx = (q["PHX1"] + q["PHX2"] * dfz) * q["LHX"]
    kx = kappa + SHx
    Cx = q["PCX1"] * q["LCX"]
    Dx = (q["PDX1"] + q["PDX2"] * dfz) * (1 - q["PDX3"] * gx ** 2) * q["LMUX"] * Fz
    Ex = np.minimum((q["PEX1"] + q["PEX2"] * dfz + q["PEX3"] * dfz ** 2)
                    * (1 - q["PEX4"] * np.sign(kx)) * q["LEX"], 1.0)
    Kx = Fz * (q["PKX1"] + q["PKX2"] * dfz) * np.exp(q["PKX3"] * dfz) * q["LKX"]
    Bx = Kx / (Cx * Dx + EPS)
    SVx = Fz * (q["PVX1"] + q["PVX2"] * dfz) * q["LVX"] * q["LMUX"]
    Fx0 = _mf(Bx, Cx, Dx, Ex, kx) + SVx

    # pure Fy
    SHy = (q["PHY1"] + q["PHY2"] * dfz) * q["LHY"] + q["PHY3"] * gy
    ay = a + SHy
    Cy = q["PCY1"] * q["LCY"]
    muy = (q["PDY1"] + q["PDY2"] * dfz) * (1 - q["PDY3"] * gy ** 2) * q["LMUY"]
    Dy = muy * Fz
    Ey = np.minimum((q["PEY1"] + q["PEY2"] * dfz)
                    * (1 - (q["PEY3"] + q["PEY4"] * gy) * np.sign(ay)) * q["LEY"], 1.0)
    Kya0 = q["PKY1"] * Fz0 * np.sin(2 * np.arctan(Fz / (q["PKY2"] * Fz0 * q["LFZO"]))) * q["LFZO"] * q["LKY"]
    Kya = Kya0 * (1 - q["PKY3"] * np.abs(gy))
    By = Kya / (Cy * Dy + EPS)
    SVy = Fz * ((q["PVY1"] + q["PVY2"] * dfz) * q["LVY"] + (q["PVY3"] + q["PVY4"] * dfz) * gy) * q["LMUY"]
    Fy0 = _mf(By, Cy, Dy, Ey, ay) + SVy

    # pure Mz
    SHt = q["QHZ1"] + q["QHZ2"] * dfz + (q["QHZ3"] + q["QHZ4"] * dfz) * gz
    at = a + SHt
    Bt = ((q["QBZ1"] + q["QBZ2"] * dfz + q["QBZ3"] * dfz ** 2)
          * (1 + q["QBZ4"] * gz + q["QBZ5"] * np.abs(gz)) * q["LKY"] / q["LMUY"])
    Ct = q["QCZ1"]
    Dt = Fz * (q["QDZ1"] + q["QDZ2"] * dfz) * (1 + q["QDZ3"] * gz + q["QDZ4"] * gz ** 2) * (R0 / Fz0_) * q["LTR"]
    Et = np.minimum((q["QEZ1"] + q["QEZ2"] * dfz + q["QEZ3"] * dfz ** 2)
                    * (1 + (q["QEZ4"] + q["QEZ5"] * gz) * (2 / np.pi) * np.arctan(Bt * Ct * at)), 1.0)
    Kya_ = Kya + EPS * np.where(Kya >= 0, 1.0, -1.0)          # (4.E39)
    SHf = SHy + SVy / Kya_
    ar = a + SHf
    Br = q["QBZ9"] * q["LKY"] / q["LMUY"] + q["QBZ10"] * By * Cy
    Dr = Fz * ((q["QDZ6"] + q["QDZ7"] * dfz) * q["LRES"] + (q["QDZ8"] + q["QDZ9"] * dfz) * gz) * R0 * q["LMUY"]

    # combined Fx
    Bxa = q["RBX1"] * np.cos(np.arctan(q["RBX2"] * kappa)) * q["LXAL"]
    Cxa = q["RCX1"]
    Exa = np.minimum(q["REX1"] + q["REX2"] * dfz, 1.0)
    SHxa = q["RHX1"]
    Gxa = _mf_cos(Bxa, Cxa, 1.0, Exa, a + SHxa) / _mf_cos(Bxa, Cxa, 1.0, Exa, SHxa)
    Fx = Gxa * Fx0

    # combined Fy
    Byk = q["RBY1"] * np.cos(np.arctan(q["RBY2"] * (a - q["RBY3"]))) * q["LYKA"]
    Cyk = q["RCY1"]
    Eyk = np.minimum(q["REY1"] + q["REY2"] * dfz, 1.0)
    SHyk = q["RHY1"] + q["RHY2"] * dfz
    DVyk = muy * Fz * (q["RVY1"] + q["RVY2"] * dfz + q["RVY3"] * gy) * np.cos(np.arctan(q["RVY4"] * a))
    SVyk = DVyk * np.sin(q["RVY5"] * np.arctan(q["RVY6"] * kappa)) * q["LVYKA"]
    Gyk = _mf_cos(Byk, Cyk, 1.0, Eyk, kappa + SHyk) / _mf_cos(Byk, Cyk, 1.0, Eyk, SHyk)
    Fy = Gyk * Fy0 + SVyk

    # combined Mz
    at_eq = np.sqrt(at ** 2 + (Kx / Kya_) ** 2 * kappa ** 2) * np.sign(at)
    ar_eq = np.sqrt(ar ** 2 + (Kx / Kya_) ** 2 * kappa ** 2) * np.sign(ar)
    t = _mf_cos(Bt, Ct, Dt, Et, at_eq) * cos_a
    Mzr = Dr * np.cos(np.arctan(Br * ar_eq)) * cos_a
    s = (q["SSZ1"] + q["SSZ2"] * (Fy / Fz0_) + (q["SSZ3"] + q["SSZ4"] * dfz) * gz) * R0 * q["LS"]
    Mz = -t * (Fy - SVyk) + Mzr + s * Fx
    return Fx, Fy, Mz
