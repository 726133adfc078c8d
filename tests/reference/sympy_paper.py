"""Independent SymPy reference derivation of the ``paper`` preset of the
roll-plane kineto-dynamic half-car model.

Derived from ``MODEL.md`` alone (sections 2-7 and 10) and deliberately
independent of the main implementation in ``src/``: nothing is imported from
it.  The test suite uses this module as a slow but transparent reference.

Model (``paper`` preset), generalized coordinates ``q = [z_s, phi_s, z_uL, z_uR]``:

* chassis points, small-angle form (MODEL.md 4.1, Eq. 3)::

      X_y = X0_y + phi_s (X0_z - Rc0_z)
      X_z = -phi_s (X0_y - Rc0_y) + X0_z + z_s

* spindle k (MODEL.md 4.2, linearized Eq. 4 as corrected in section 10):
  ``C_kz = C0_kz + z_uk``; ``N_k = C_k + R_lin(phi_k)(N0_k - C0_k)``,
  ``P_k = C_k + R_lin(phi_k)(P0_k - C0_k)`` with ``R_lin = [[1, phi], [-phi, 1]]``;
  the two first-order arm constraints::

      (N0y + M0y - 2 M_y) N_y + (N0z + M0z - 2 M_z) N_z
          = N0y^2 + M0y^2 + N0z^2 + M0z^2 - (N0y + M0y) M_y - (N0z + M0z) M_z

  and the same with (P, O).  Substituting N and P, this is a 2x2 linear system
  in ``(C_ky, phi_k)`` (the 6x6 system of the paper after eliminating the four
  joint coordinates), solved symbolically by Cramer's rule.

* strut ``l_k = |A_k - B_k|`` (exact norm), ``A_k = O_k + r_OA (P_k - O_k)``;
  ``dl_k = l_free - l_k``; bilinear damper ``f_d``; generalized damper force
  ``-f_d(dl_dot_k) d(dl_k)/dq``.
* anti-roll bar (MODEL.md 4.4) ``theta_T`` linear in the lever-end heights,
  ``U_tb = K_tb theta_T^2 / 2``.
* contact patch ``s_k = y_uk - R phi_k``; lateral tire spring
  ``K_tl s_k^2/2`` only while tire k is in contact.
* tire vertical force ``F_tk = max(0, K_t d_tk + C_t d_tk_dot)`` while
  ``d_tk = delta_u + z_0k - z_uk > 0``, else 0; acts on ``z_uk``.
* gravity ``U_g = g (m_s G_z + m_u (C_Lz + C_Rz))``; lateral load
  ``m_s a_y d(G_y)/dq``.
* kinetic energy::

      T = 1/2 m_s z_s_dot^2 + 1/2 (I_x + m_s (G0z - Rc0z)^2) phi_s_dot^2
          + sum_k [1/2 m_u (C_ky_dot^2 + C_kz_dot^2) + 1/2 I_ux phi_k_dot^2]

  ``M(q) = d^2 T / d q_dot^2``; the preset drops the convective terms (h = 0).

Static equilibrium (MODEL.md 6): at ``q = 0`` the z_s equation fixes the spring
preload (hence ``l_free``) and the z_uk equations fix ``delta_u``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Dict, Sequence, Tuple

import numpy as np
import sympy as sp

__all__ = [
    "PaperReference",
    "build_paper_reference",
    "instant_centre_roll_centre",
    "mirror_point",
    "default_data",
]

SIDES = ("L", "R")
HARD_POINTS = ("C", "N", "P", "M", "O", "B", "Tc")


# ---------------------------------------------------------------------------
# geometry helpers
# ---------------------------------------------------------------------------
def mirror_point(p: Sequence[float]) -> Tuple[float, float]:
    """Mirror a right-side point to the left side (y -> -y)."""
    return (-float(p[0]), float(p[1]))


def _line_intersection(p1, p2, p3, p4):
    """Intersection of line p1-p2 with line p3-p4 (2-D), or None if parallel."""
    p1, p2, p3, p4 = (np.asarray(p, dtype=float) for p in (p1, p2, p3, p4))
    d1 = p2 - p1
    d2 = p4 - p3
    den = d1[0] * d2[1] - d1[1] * d2[0]
    scale = np.linalg.norm(d1) * np.linalg.norm(d2)
    if abs(den) <= 1e-14 * scale:
        return None
    t = ((p3[0] - p1[0]) * d2[1] - (p3[1] - p1[1]) * d2[0]) / den
    return p1 + t * d1


def instant_centre_roll_centre(points: Dict[str, Sequence[float]]) -> Tuple[float, float]:
    """Kinematic roll centre of the design geometry by the instant-centre method.

    MODEL.md 3.2: the right spindle's instant centre IC is the intersection of
    the lines O_R P_R (lower arm) and M_R N_R (upper arm); the line from the
    contact patch (C_Ry, 0) through IC meets the vehicle centreline (y = 0) at
    Rc.  By symmetry the left side gives the same point.  If the two arms are
    parallel (IC at infinity), the line through the contact patch is taken
    parallel to the arms.  Returns (Rc_y, Rc_z) = (0, h_Rc).
    """
    O = np.asarray(points["O"], dtype=float)
    P = np.asarray(points["P"], dtype=float)
    M = np.asarray(points["M"], dtype=float)
    N = np.asarray(points["N"], dtype=float)
    C = np.asarray(points["C"], dtype=float)
    cp = np.array([C[0], 0.0])
    ic = _line_intersection(O, P, M, N)
    if ic is None:
        direction = P - O
    else:
        direction = ic - cp
    if abs(direction[0]) < 1e-15:
        raise ValueError("roll-centre line is vertical; roll centre undefined")
    t = (0.0 - cp[0]) / direction[0]
    return (0.0, float(cp[1] + t * direction[1]))


# ---------------------------------------------------------------------------
# the reference object
# ---------------------------------------------------------------------------
@dataclass
class PaperReference:
    """Numeric reference functions of the paper preset (built by SymPy)."""

    data: dict
    l_free: float
    delta_u: float
    spring_preload: float
    l0: Tuple[float, float]
    _f_mass: Callable = field(repr=False)
    _f_kin: Callable = field(repr=False)
    _kin_names: Tuple[str, ...] = field(repr=False)
    _f_grad: Callable = field(repr=False)
    _grad_names: Tuple[str, ...] = field(repr=False)
    _f_T: Callable = field(repr=False)
    static_residual: np.ndarray = field(default=None, repr=False)
    symbols: dict = field(default_factory=dict, repr=False)

    # -- helpers -------------------------------------------------------------
    @staticmethod
    def _q(q) -> np.ndarray:
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.shape != (4,):
            raise ValueError("q must have 4 entries [z_s, phi_s, z_uL, z_uR]")
        return q

    def _grads(self, q) -> Dict[str, np.ndarray]:
        vals = self._f_grad(*q)
        return {n: np.asarray(v, dtype=float).reshape(4) for n, v in zip(self._grad_names, vals)}

    # -- public API ----------------------------------------------------------
    def mass_matrix(self, q) -> np.ndarray:
        """M(q) (4x4) of the paper preset."""
        q = self._q(q)
        return np.asarray(self._f_mass(*q), dtype=float).reshape(4, 4)

    def kinetic_energy(self, q, q_dot) -> float:
        q = self._q(q)
        qd = self._q(q_dot)
        return float(self._f_T(*q, *qd))

    def kinematics(self, q) -> Dict[str, float]:
        """Numeric kinematic quantities at q (paper preset)."""
        q = self._q(q)
        vals = self._f_kin(*q)
        out = {n: float(v) for n, v in zip(self._kin_names, vals)}
        out["dl_L"] = self.l_free - out["l_L"]
        out["dl_R"] = self.l_free - out["l_R"]
        out["camber_L"] = -out["phi_L"]
        out["camber_R"] = out["phi_R"]
        return out

    def jacobians(self, q) -> Dict[str, np.ndarray]:
        """Gradients d(.)/dq (length-4 arrays) of l_k, s_k, theta_T, G_y, G_z,
        C_ky, C_kz, phi_k at q."""
        return self._grads(self._q(q))

    def tire_forces(self, q, q_dot, z0=(0.0, 0.0), z0_dot=(0.0, 0.0)):
        """Vertical tire forces (F_tL, F_tR) and contact flags (in_L, in_R)."""
        q = self._q(q)
        qd = self._q(q_dot)
        K_t = float(self.data["K_t"])
        C_t = float(self.data["C_t"])
        F = []
        contact = []
        for i, idx in enumerate((2, 3)):
            d = self.delta_u + float(z0[i]) - q[idx]
            dd = float(z0_dot[i]) - qd[idx]
            if d > 0.0:
                F.append(max(0.0, K_t * d + C_t * dd))
                contact.append(True)
            else:
                F.append(0.0)
                contact.append(False)
        return tuple(F), tuple(contact)

    def damper_force(self, v: float) -> float:
        """Bilinear strut damper force along the strut, v = dl_dot (>0 compression)."""
        C_c = float(self.data["C_c"])
        rho = float(self.data["rho"])
        return C_c * v if v >= 0.0 else rho * C_c * v

    def potential_energy(self, q, z0=(0.0, 0.0)) -> float:
        """U(q) of the conservative parts, incl. the tire springs K_t d^2/2 (in
        contact only) and lateral tire springs (in contact only).  Gravity
        uses the absolute heights G_z, C_kz (ground datum z = 0)."""
        q = self._q(q)
        d = self.data
        k = self.kinematics(q)
        U = 0.0
        for side, idx, i in (("L", 2, 0), ("R", 3, 1)):
            dl = self.l_free - k["l_" + side]
            U += 0.5 * d["K_s"] * dl * dl
            dt = self.delta_u + float(z0[i]) - q[idx]
            if dt > 0.0:
                U += 0.5 * d["K_t"] * dt * dt
                U += 0.5 * d["K_tl"] * k["s_" + side] ** 2
        U += 0.5 * d["K_tb"] * k["theta_T"] ** 2
        U += d["g"] * (d["m_s"] * k["G_z"] + d["m_u"] * (k["C_Lz"] + k["C_Rz"]))
        return float(U)

    def generalized_forces(self, q, q_dot, z0=(0.0, 0.0), z0_dot=(0.0, 0.0), a_y=0.0) -> np.ndarray:
        """Q(q, q_dot, t) of the paper preset (h = 0 in this preset)."""
        q = self._q(q)
        qd = self._q(q_dot)
        d = self.data
        K_s = float(d["K_s"])
        K_tl = float(d["K_tl"])
        K_tb = float(d["K_tb"])
        g = float(d["g"])
        m_s = float(d["m_s"])
        m_u = float(d["m_u"])

        kin = self._f_kin(*q)
        kin = dict(zip(self._kin_names, (float(v) for v in kin)))
        J = self._grads(q)
        (F_L, F_R), (in_L, in_R) = self.tire_forces(q, qd, z0, z0_dot)

        Q = np.zeros(4)
        for side, F, inc, idx in (("L", F_L, in_L, 2), ("R", F_R, in_R, 3)):
            grad_dl = -J["l_" + side]  # d(dl)/dq, dl = l_free - l
            dl = self.l_free - kin["l_" + side]
            dl_dot = float(grad_dl @ qd)
            Q -= (K_s * dl + self.damper_force(dl_dot)) * grad_dl
            if inc:
                Q -= K_tl * kin["s_" + side] * J["s_" + side]
            Q[idx] += F
        Q -= K_tb * kin["theta_T"] * J["theta_T"]
        Q -= g * (m_s * J["G_z"] + m_u * (J["C_Lz"] + J["C_Rz"]))
        Q += m_s * float(a_y) * J["G_y"]
        return Q


# ---------------------------------------------------------------------------
# symbolic derivation
# ---------------------------------------------------------------------------
def _num(x) -> sp.Float:
    return sp.Float(float(x), 17)


def _side_points(points: dict, side: str) -> Dict[str, Tuple[float, float]]:
    out = {}
    for name in HARD_POINTS:
        p = points[name]
        out[name] = (float(p[0]), float(p[1])) if side == "R" else mirror_point(p)
    return out


def build_paper_reference(data: dict) -> PaperReference:
    """Derive the paper preset symbolically from MODEL.md and lambdify it."""
    for key in ("m_s", "I_x", "m_u", "I_ux", "K_s", "K_t", "C_t", "K_tl", "R", "K_tb",
                "g", "C_c", "rho", "ratio_OA", "ratio_OTs", "L_T", "Rc0", "points"):
        if key not in data:
            raise KeyError(f"missing data key {key!r}")
    pts = data["points"]
    for name in HARD_POINTS + ("G",):
        if name not in pts:
            raise KeyError(f"missing hard point {name!r}")

    z_s, phi_s, z_uL, z_uR = sp.symbols("z_s phi_s z_uL z_uR", real=True)
    q = sp.Matrix([z_s, phi_s, z_uL, z_uR])
    qd = sp.Matrix(sp.symbols("zd_s phid_s zd_uL zd_uR", real=True))
    z_u = {"L": z_uL, "R": z_uR}

    Rc0y, Rc0z = (_num(v) for v in data["Rc0"])
    r_OA = _num(data["ratio_OA"])
    r_OTs = _num(data["ratio_OTs"])
    L_T = _num(data["L_T"])
    R_t = _num(data["R"])
    m_s = _num(data["m_s"])
    I_x = _num(data["I_x"])
    m_u = _num(data["m_u"])
    I_ux = _num(data["I_ux"])
    G0 = tuple(_num(v) for v in pts["G"])

    def chassis(X0):
        """MODEL.md 4.1 small-angle form (Eq. 3)."""
        X0y, X0z = X0
        return sp.Matrix([X0y + phi_s * (X0z - Rc0z),
                          -phi_s * (X0y - Rc0y) + X0z + z_s])

    G = chassis(G0)

    kin: Dict[str, sp.Expr] = {}
    theta_parts = {}
    theta0_parts = {}
    T_uns = sp.Integer(0)
    for side in SIDES:
        P0 = {k: (_num(v[0]), _num(v[1])) for k, v in _side_points(pts, side).items()}
        M = chassis(P0["M"])
        O = chassis(P0["O"])
        B = chassis(P0["B"])
        Tc = chassis(P0["Tc"])
        Cy, ph = sp.symbols(f"Cy_{side} ph_{side}", real=True)
        Cz = P0["C"][1] + z_u[side]

        def spindle_point(X0):
            ay = X0[0] - P0["C"][0]
            az = X0[1] - P0["C"][1]
            # R_lin(ph) = [[1, ph], [-ph, 1]] acting on (ay, az)
            return sp.Matrix([Cy + ay + ph * az, Cz - ph * ay + az])

        N = spindle_point(P0["N"])
        P = spindle_point(P0["P"])

        def lin_constraint(X, X0, Y, Y0):
            """First-order arm constraint of MODEL.md 4.2 for spindle joint X
            (design X0) and chassis joint Y (design Y0)."""
            lhs = (X0[0] + Y0[0] - 2 * Y[0]) * X[0] + (X0[1] + Y0[1] - 2 * Y[1]) * X[1]
            rhs = (X0[0] ** 2 + Y0[0] ** 2 + X0[1] ** 2 + Y0[1] ** 2
                   - (X0[0] + Y0[0]) * Y[0] - (X0[1] + Y0[1]) * Y[1])
            return sp.expand(lhs - rhs)

        eqs = [lin_constraint(N, P0["N"], M, P0["M"]),
               lin_constraint(P, P0["P"], O, P0["O"])]
        # linear in (Cy, ph): A x = b
        A = sp.Matrix([[sp.diff(e, v) for v in (Cy, ph)] for e in eqs])
        b = sp.Matrix([-e.subs({Cy: 0, ph: 0}) for e in eqs])
        # sanity: truly linear
        for e in eqs:
            for v in (Cy, ph):
                assert sp.diff(e, v, 2) == 0
            assert sp.expand(sp.diff(e, Cy, ph)) == 0
        det = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
        Cy_sol = (b[0] * A[1, 1] - A[0, 1] * b[1]) / det
        ph_sol = (A[0, 0] * b[1] - A[1, 0] * b[0]) / det
        sub = {Cy: Cy_sol, ph: ph_sol}
        Nq = N.subs(sub)
        Pq = P.subs(sub)
        Aq = O + r_OA * (Pq - O)
        Tsq = O + r_OTs * (Pq - O)
        lvec = Aq - B
        l = sp.sqrt(lvec[0] ** 2 + lvec[1] ** 2)
        y_u = Cy_sol - P0["C"][0]
        s = y_u - R_t * ph_sol

        kin.update({
            f"y_u{side}": y_u, f"phi_{side}": ph_sol, f"s_{side}": s, f"l_{side}": l,
            f"C_{side}y": Cy_sol, f"C_{side}z": Cz,
            f"N_{side}y": Nq[0], f"N_{side}z": Nq[1], f"P_{side}y": Pq[0], f"P_{side}z": Pq[1],
            f"A_{side}y": Aq[0], f"A_{side}z": Aq[1], f"B_{side}y": B[0], f"B_{side}z": B[1],
            f"M_{side}y": M[0], f"M_{side}z": M[1], f"O_{side}y": O[0], f"O_{side}z": O[1],
            f"Ts_{side}y": Tsq[0], f"Ts_{side}z": Tsq[1], f"Tc_{side}y": Tc[0], f"Tc_{side}z": Tc[1],
        })
        theta_parts[side] = Tsq[1] - Tc[1]
        Ts0z = P0["O"][1] + r_OTs * (P0["P"][1] - P0["O"][1])
        theta0_parts[side] = Ts0z - P0["Tc"][1]

        Cy_dot = (sp.Matrix([Cy_sol]).jacobian(q) * qd)[0]
        ph_dot = (sp.Matrix([ph_sol]).jacobian(q) * qd)[0]
        Cz_dot = (sp.Matrix([Cz]).jacobian(q) * qd)[0]
        T_uns += sp.Rational(1, 2) * m_u * (Cy_dot ** 2 + Cz_dot ** 2) + sp.Rational(1, 2) * I_ux * ph_dot ** 2

    theta_T = ((theta_parts["R"] - theta_parts["L"])
               - (theta0_parts["R"] - theta0_parts["L"])) / L_T
    kin["theta_T"] = theta_T
    kin["G_y"] = G[0]
    kin["G_z"] = G[1]

    # kinetic energy of the paper preset and its mass matrix (Hessian in q_dot)
    T_spr = (sp.Rational(1, 2) * m_s * qd[0] ** 2
             + sp.Rational(1, 2) * (I_x + m_s * (G0[1] - Rc0z) ** 2) * qd[1] ** 2)
    T = T_spr + T_uns
    Mmat = sp.hessian(T, list(qd))

    # gradients needed for Q
    grad_names = ("l_L", "l_R", "s_L", "s_R", "theta_T", "G_y", "G_z",
                  "C_Ly", "C_Ry", "C_Lz", "C_Rz", "phi_L", "phi_R")
    grads = [sp.Matrix([kin[n]]).jacobian(q) for n in grad_names]

    # ---- static equilibrium at q = 0 (MODEL.md 6), symbolically -------------
    l_free_s, delta_u_s = sp.symbols("l_free delta_u", real=True)
    K_s = _num(data["K_s"])
    K_t = _num(data["K_t"])
    K_tl = _num(data["K_tl"])
    K_tb = _num(data["K_tb"])
    g = _num(data["g"])
    U_static = (sum(K_s * (l_free_s - kin[f"l_{k}"]) ** 2 / 2 for k in SIDES)
                + sum(K_tl * kin[f"s_{k}"] ** 2 / 2 for k in SIDES)
                + K_tb * theta_T ** 2 / 2
                + g * (m_s * G[1] + m_u * (kin["C_Lz"] + kin["C_Rz"])))
    zero = {z_s: 0, phi_s: 0, z_uL: 0, z_uR: 0}
    Q0 = [(-sp.diff(U_static, v)).subs(zero) for v in q]
    # tire forces at rest: K_t delta_u on z_uL and z_uR
    Q0[2] = Q0[2] + K_t * delta_u_s
    Q0[3] = Q0[3] + K_t * delta_u_s
    l_free_val = float(sp.solve(sp.Eq(Q0[0], 0), l_free_s)[0])
    Q0 = [sp.sympify(e).subs(l_free_s, l_free_val) for e in Q0]
    du_L = float(sp.solve(sp.Eq(Q0[2], 0), delta_u_s)[0])
    du_R = float(sp.solve(sp.Eq(Q0[3], 0), delta_u_s)[0])
    delta_u_val = 0.5 * (du_L + du_R)
    static_res = np.array([float(sp.N(e.subs(delta_u_s, delta_u_val))) for e in Q0])
    l0_L = float(kin["l_L"].subs(zero))
    l0_R = float(kin["l_R"].subs(zero))
    if abs(l0_L - l0_R) > 1e-12 * max(l0_L, 1.0):
        raise ValueError("left and right design strut lengths differ; geometry not mirrored")
    preload = float(data["K_s"]) * (l_free_val - l0_R)

    # ---- lambdify -------------------------------------------------------
    qs = list(q)
    kin_names = tuple(kin.keys())
    f_kin = sp.lambdify(qs, [kin[n] for n in kin_names], modules="numpy", cse=True)
    f_grad = sp.lambdify(qs, [list(gm) for gm in grads], modules="numpy", cse=True)
    f_mass = sp.lambdify(qs, [list(Mmat.row(i)) for i in range(4)], modules="numpy", cse=True)
    f_T = sp.lambdify(qs + list(qd), T, modules="numpy", cse=True)

    ref = PaperReference(
        data=dict(data),
        l_free=l_free_val,
        delta_u=delta_u_val,
        spring_preload=preload,
        l0=(l0_L, l0_R),
        _f_mass=f_mass,
        _f_kin=f_kin,
        _kin_names=kin_names,
        _f_grad=f_grad,
        _grad_names=grad_names,
        _f_T=f_T,
        static_residual=static_res,
        symbols={"q": q, "q_dot": qd, "T": T, "M": Mmat, "kin": kin},
    )
    return ref


# ---------------------------------------------------------------------------
# default data (MODEL.md 3.1, 3.2) for tests and quick runs
# ---------------------------------------------------------------------------
DEFAULT_POINTS = {
    "C": (0.750, 0.350),
    "N": (0.680, 0.560),
    "P": (0.715, 0.180),
    "M": (0.420, 0.540),
    "O": (0.300, 0.190),
    "B": (0.560, 0.700),
    "Tc": (0.450, 0.300),
    "G": (0.000, 0.520),
}


def default_data(C_c: float = 0.2 * 11978.0, rho: float = 2.0) -> dict:
    """Table 1 of MODEL.md 3.1 with the geometry of 3.2; Rc0 by the
    instant-centre construction."""
    return {
        "m_s": 878.76, "I_x": 247.00, "m_u": 42.27, "I_ux": 1.86,
        "K_s": 38404.0, "K_t": 200e3, "C_t": 352.27, "K_tl": 100e3,
        "R": 0.35, "K_tb": 560.0, "g": 9.81, "C_c": C_c, "rho": rho,
        "ratio_OA": 0.75, "ratio_OTs": 0.60, "L_T": 0.15,
        "Rc0": instant_centre_roll_centre(DEFAULT_POINTS),
        "points": dict(DEFAULT_POINTS),
    }


if __name__ == "__main__":  # pragma: no cover
    import time

    t0 = time.perf_counter()
    ref = build_paper_reference(default_data())
    print(f"build {time.perf_counter() - t0:.2f} s")
    print("Rc0", ref.data["Rc0"])
    print("l0", ref.l0, "l_free", ref.l_free, "delta_u", ref.delta_u, "preload", ref.spring_preload)
    print("static residual", ref.static_residual)
    print("M(0)=\n", ref.mass_matrix(np.zeros(4)))
    print("Q(0,0)", ref.generalized_forces(np.zeros(4), np.zeros(4)))
    print(ref.kinematics(np.zeros(4)))
