"""Tire forces: vertical spring-damper with lift-off, lateral spring acting only in contact.

MODEL.md section 5 and the paper's Appendix II (the four contact cases follow from applying the
single-wheel rule below to each wheel independently: both in contact, left lifted, right lifted,
both lifted).
"""
from __future__ import annotations

from numba import njit


@njit(cache=True)
def tire_vertical_force(deflection, deflection_rate, stiffness, damping):
    """Vertical tire force with wheel lift-off (Appendix II of the paper).

    Parameters
    ----------
    deflection : float
        Tire deflection ``d_t = delta_u + z_0 - z_u`` [m], positive when compressed.
    deflection_rate : float
        Its rate ``z_0_dot - z_u_dot`` [m/s].
    stiffness : float
        Vertical stiffness ``K_t`` [N/m].
    damping : float
        Vertical damping ``C_t`` [N s/m].

    Returns
    -------
    force, contact : float, bool
        Upward force on the wheel [N] (never negative: the road cannot pull the tire down) and
        whether the tire touches the ground (``d_t > 0``).
    """
    if deflection > 0.0:
        force = stiffness * deflection + damping * deflection_rate
        return (force if force > 0.0 else 0.0), True
    return 0.0, False


@njit(cache=True)
def tire_lateral_force(patch_displacement, stiffness, contact):
    """Lateral tire force on the contact patch [N] (MODEL.md 5).

    ``-K_tl s`` while in contact; a lifted wheel carries no lateral force.

    Parameters
    ----------
    patch_displacement : float
        Contact-patch lateral displacement ``s`` [m].
    stiffness : float
        Lateral stiffness ``K_tl`` [N/m].
    contact : bool
        Whether the tire touches the ground.
    """
    return -stiffness * patch_displacement if contact else 0.0
