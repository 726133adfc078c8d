"""The linear tire (HANDLING.md 2, ``model = "linear"``): constant stiffnesses on a friction circle.

In the Magic Formula's TYDEX W-axis convention (:mod:`rollplane.tires.magic_formula`: x forward,
y left, ``alpha > 0`` when the wheel slides to its left, ``gamma > 0`` top leaning right), so both
tires are interchangeable::

    Fy = -(C_alpha alpha + C_gamma gamma) s,   Fx = C_kappa kappa s,   Mz = 0,
    s = F_z / fz_nominal if load_sensitive else 1,

then (Fx, Fy) scaled down onto the friction circle ``mu F_z`` when outside it. ``C_alpha`` and
``C_gamma`` are magnitudes (> 0 and >= 0): the force opposes the slip and the camber thrust
points toward the lean, as for a typical .tir file. ``sigma_y`` [m] is the relaxation length the
handling model's lateral-deflection state uses; the force law itself does not need it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from ._layout import (KIND_LINEAR, N_TIRE_BLOCK, TB_KIND, TB_LIN_C_ALPHA, TB_LIN_C_GAMMA,
                      TB_LIN_C_KAPPA, TB_LIN_FZ_NOMINAL, TB_LIN_LOAD_SENSITIVE, TB_LIN_MU,
                      TB_MIRROR)


@njit(cache=True)
def linear_forces(p, o, fz, kappa, alpha, gamma):
    """``(Fx, Fy)`` [N] of the linear tire at load ``fz`` > 0 [N], slip ``kappa`` [-], slip angle
    ``alpha`` [rad], inclination ``gamma`` [rad] (module docstring)."""
    scale = fz / p[o + TB_LIN_FZ_NOMINAL] if p[o + TB_LIN_LOAD_SENSITIVE] != 0.0 else 1.0
    fy = -(p[o + TB_LIN_C_ALPHA] * alpha + p[o + TB_LIN_C_GAMMA] * gamma) * scale
    fx = p[o + TB_LIN_C_KAPPA] * kappa * scale
    limit = p[o + TB_LIN_MU] * fz
    total = math.sqrt(fx * fx + fy * fy)
    if total > limit:        # friction circle: keep the direction, cut the magnitude
        fx *= limit / total
        fy *= limit / total
    return fx, fy


@njit(cache=True)
def linear_cornering_stiffness(p, o, fz):
    """``dFy/dalpha`` [N/rad] at ``alpha = 0`` (negative: ``-C_alpha`` times the load scale)."""
    scale = fz / p[o + TB_LIN_FZ_NOMINAL] if p[o + TB_LIN_LOAD_SENSITIVE] != 0.0 else 1.0
    return -p[o + TB_LIN_C_ALPHA] * scale


def _positive(name, value, allow_zero=False):
    value = float(value)
    if not math.isfinite(value) or value < 0.0 or (value == 0.0 and not allow_zero):
        raise ValueError(f"LinearTire: {name} must be {'>= 0' if allow_zero else '> 0'}, "
                         f"got {value!r}")
    return value


@dataclass(frozen=True)
class LinearTire:
    """Linear tire (HANDLING.md 2). Every parameter is explicit; ``C_kappa = None`` means the
    tire carries no longitudinal force (``Fx = 0``), which is what the brake-balance model wants.

    Parameters
    ----------
    C_alpha : float
        Cornering stiffness per tire [N/rad] (> 0), at ``fz_nominal`` when ``load_sensitive``.
    C_gamma : float
        Camber stiffness [N/rad] (>= 0).
    mu : float
        Friction coefficient [-] of the friction circle ``mu F_z``.
    sigma_y : float
        Lateral relaxation length [m] (> 0).
    load_sensitive : bool
        Stiffnesses proportional to ``F_z / fz_nominal``.
    fz_nominal : float
        Load [N] at which the stiffnesses are given (> 0; the static load per tire).
    C_kappa : float or None
        Longitudinal slip stiffness [N] (``dFx/dkappa``), or None for no longitudinal force.
    """

    C_alpha: float
    C_gamma: float
    mu: float
    sigma_y: float
    load_sensitive: bool
    fz_nominal: float
    C_kappa: float | None = None

    kind = "linear"

    def __post_init__(self):
        _positive("C_alpha", self.C_alpha)
        _positive("C_gamma", self.C_gamma, allow_zero=True)
        _positive("mu", self.mu)
        _positive("sigma_y", self.sigma_y)
        _positive("fz_nominal", self.fz_nominal)
        if self.C_kappa is not None:
            _positive("C_kappa", self.C_kappa, allow_zero=True)
        if not isinstance(self.load_sensitive, (bool, np.bool_)):
            raise ValueError(f"LinearTire: load_sensitive must be true or false, got "
                             f"{self.load_sensitive!r}")

    def parameter_block(self, side="left"):
        """The tire's compiled parameter block (:mod:`rollplane.tires.compiled`); the linear
        tire is symmetric, so ``side`` ("left"/"right") changes nothing."""
        from .compiled import check_side

        check_side(side)
        block = np.zeros(N_TIRE_BLOCK)
        block[TB_KIND] = KIND_LINEAR
        block[TB_MIRROR] = 0.0
        block[TB_LIN_C_ALPHA] = self.C_alpha
        block[TB_LIN_C_GAMMA] = self.C_gamma
        block[TB_LIN_C_KAPPA] = 0.0 if self.C_kappa is None else self.C_kappa
        block[TB_LIN_MU] = self.mu
        block[TB_LIN_LOAD_SENSITIVE] = 1.0 if self.load_sensitive else 0.0
        block[TB_LIN_FZ_NOMINAL] = self.fz_nominal
        return block

    def forces(self, fz, alpha, kappa=0.0, gamma=0.0, vx=None, side=None):
        """Forces on NumPy arrays (broadcast): ``{"fx", "fy", "mz"}`` [N, N, N m], W-axis."""
        from .compiled import evaluate_block

        return evaluate_block(self.parameter_block(side or "left"), fz, alpha, kappa, gamma, vx)

    def cornering_stiffness(self, fz, gamma=0.0, side=None):
        """``dFy/dalpha`` [N/rad] at ``alpha = 0`` (NumPy arrays broadcast; negative)."""
        from .compiled import stiffness_block

        return stiffness_block(self.parameter_block(side or "left"), fz, gamma)
