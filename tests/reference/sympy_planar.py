"""The planar coupling of the handling model, derived with SymPy from HANDLING.md 1 alone.

Lagrange's equations in the quasi-velocities ``u, v, r`` of a frame turning at ``r`` (SAE: x
forward, y right) for point masses ``m_b`` at ``(x_b, y_b(q))`` (x constant, y a function of the
coordinates) plus a body with yaw inertia ``I_z`` and roll/yaw product ``I_xz``:

    T = sum_b 1/2 m_b [(u - r y_b)^2 + (v + r x_b + dy_b/dt)^2] + 1/2 I_z r^2 - I_xz phi_dot r
    d/dt dT/du - r dT/dv,  d/dt dT/dv + r dT/du,  d/dt dT/dr + u dT/dv - v dT/du,
    d/dt dT/dq_dot_i - dT/dq_i = sum_b (d/dt dT/dy_b_dot - dT/dy_b) dy_b/dq_i  (+ the I_xz term)

(the last: T depends on q only through the y_b and their rates, ``y_b_dot = sum_i J_bi q_dot_i``).
The vertical and rotational energy of the full vehicle (FULLCAR.md 3) is the full vehicle's and is
checked by its own tests. :func:`planar_terms` returns the coefficients of ``(q_ddot, u_dot,
v_dot, r_dot)`` in every equation and the terms that change with ``u, v, r`` at a given ``q_dot``.
"""
from __future__ import annotations

import numpy as np
import sympy as sp

N_Q = 7
PHI = 2          # the roll coordinate's index


def planar_terms(n_bodies):
    """A numeric evaluator ``evaluate(values) -> (mass 10 x 10, velocity_terms 10)``.

    ``values``: dict with ``m``, ``x``, ``y`` (per body), ``J`` (per body, the 7 derivatives of y
    by q), ``q_dot`` (7), ``u``, ``v``, ``r``, ``I_z``, ``I_xz``. ``velocity_terms``: the
    equations' left-hand sides at zero accelerations less their value at ``u = v = r = 0`` (so
    the bodies' convective ``d2y/dt2`` at zero ``q_ddot``, which does not depend on ``u, v, r``,
    drops out).
    """
    t = sp.symbols("t")
    u, v, r = (sp.Function(name)(t) for name in ("u", "v", "r"))
    ys = [sp.Function(f"y{b}")(t) for b in range(n_bodies)]
    m = sp.symbols(f"m0:{n_bodies}")
    x = sp.symbols(f"x0:{n_bodies}")
    Iz, Ixz, phi_dot = sp.symbols("I_z I_xz phi_dot")
    T = sp.Rational(1, 2) * Iz * r ** 2
    for b in range(n_bodies):
        T += sp.Rational(1, 2) * m[b] * ((u - r * ys[b]) ** 2
                                         + (v + r * x[b] + ys[b].diff(t)) ** 2)
    # symbols standing for the functions, to differentiate by them
    U, V, R = sp.symbols("U V R")
    Y = sp.symbols(f"Y0:{n_bodies}")
    Yd = sp.symbols(f"Yd0:{n_bodies}")
    to_sym = {**{ys[b].diff(t): Yd[b] for b in range(n_bodies)}, u: U, v: V, r: R}
    to_sym_y = {ys[b]: Y[b] for b in range(n_bodies)}
    Ts = T.subs(to_sym).subs(to_sym_y)
    back = {U: u, V: v, R: r, **{Yd[b]: ys[b].diff(t) for b in range(n_bodies)},
            **{Y[b]: ys[b] for b in range(n_bodies)}}

    def d(symbol):
        return sp.diff(Ts, symbol).subs(back)

    dTu, dTv, dTr = d(U), d(V), d(R)
    eq_u = dTu.diff(t) - r * dTv
    eq_v = dTv.diff(t) + r * dTu
    eq_r = dTr.diff(t) + u * dTv - v * dTu
    euler = [d(Yd[b]).diff(t) - d(Y[b]) for b in range(n_bodies)]
    # the -I_xz phi_dot r term: d/dt of dT/dphi_dot = -I_xz r_dot in the roll row, and
    # dT/dr gains -I_xz phi_dot, whose d/dt is -I_xz phi_ddot
    qdd = sp.symbols(f"qdd0:{N_Q}")
    qd = sp.symbols(f"qd0:{N_Q}")
    ud, vd, rd = sp.symbols("ud vd rd")
    J = [sp.symbols(f"J{b}_0:{N_Q}") for b in range(n_bodies)]
    C = sp.symbols(f"C0:{n_bodies}")        # d2y_b/dt2 at q_ddot = 0 (convective)
    us, vs, rs = sp.symbols("us vs rs")

    def numeric(e):
        e = e.subs({u.diff(t): ud, v.diff(t): vd, r.diff(t): rd})
        for b in range(n_bodies):
            e = e.subs(ys[b].diff(t, 2), sum(J[b][i] * qdd[i] for i in range(N_Q)) + C[b])
            e = e.subs(ys[b].diff(t), sum(J[b][i] * qd[i] for i in range(N_Q)))
            e = e.subs(ys[b], sp.Symbol(f"yv{b}"))
        return sp.expand(e.subs({u: us, v: vs, r: rs}))

    euler = [numeric(e) for e in euler]
    rows = [sum(J[b][i] * euler[b] for b in range(n_bodies)) for i in range(N_Q)]
    rows[PHI] += -Ixz * rd
    rows += [numeric(eq_u), numeric(eq_v), numeric(eq_r) - Ixz * qdd[PHI]]
    rows = [sp.expand(e) for e in rows]
    unknowns = list(qdd) + [ud, vd, rd]
    mass = [[sp.diff(e, a) for a in unknowns] for e in rows]
    zero = {a: 0 for a in unknowns}
    velocity = [e.subs(zero) - e.subs(zero).subs({us: 0, vs: 0, rs: 0}) for e in rows]
    yv = [sp.Symbol(f"yv{b}") for b in range(n_bodies)]
    args = (list(m) + list(x) + yv + [s for row in J for s in row] + list(C) + list(qd)
            + [us, vs, rs, Iz, Ixz])
    f_mass = sp.lambdify(args, mass, "numpy")
    f_vel = sp.lambdify(args, velocity, "numpy")

    def evaluate(values):
        numbers = (list(values["m"]) + list(values["x"]) + list(values["y"])
                   + [float(s) for row in values["J"] for s in row] + [0.0] * n_bodies
                   + list(values["q_dot"])
                   + [values["u"], values["v"], values["r"], values["I_z"], values["I_xz"]])
        return (np.array(f_mass(*numbers), dtype=float),
                np.array(f_vel(*numbers), dtype=float))

    return evaluate
