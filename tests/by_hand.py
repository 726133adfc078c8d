"""Hand formulas the tests share as references (independent of the model's code)."""
from __future__ import annotations


def static_axle_loads(vehicle, g):
    """Static axle loads ``(front, rear)`` [N] by the lever rule plus the unsprung weights
    (FULLCAR.md 3), at gravity ``g`` [m/s^2]."""
    s = vehicle.sprung
    L = s.a + s.b
    m_uf = vehicle.front.left.unsprung_mass + vehicle.front.right.unsprung_mass
    m_ur = vehicle.rear.left.unsprung_mass + vehicle.rear.right.unsprung_mass
    return s.mass * g * s.b / L + m_uf * g, s.mass * g * s.a / L + m_ur * g
