"""What the kernel uses: a fixed-length float64 block per tire and two compiled functions.

Block layout (:mod:`rollplane.tires._layout`, every ``TB_*`` constant re-exported here):
``N_TIRE_BLOCK`` floats; ``TB_KIND`` is 0 (linear), 1 (PAC2002 / MF 5.2) or 2 (MF 6.1/6.2);
``TB_MIRROR`` is 1.0 when the file's TYRESIDE differs from the side the tire is mounted on; the
rest are the coefficients at named positions, SI. Build a block with
``tire.parameter_block(side)`` (``side`` "left"/"right") and copy it into the model's flat
parameter vector at an offset ``off``.

* :func:`tire_forces` ``(block, off, fz, kappa, alpha, gamma, vx) -> (fx, fy, mz, clip_flags)``
* :func:`cornering_stiffness` ``(block, off, fz, gamma) -> dFy/dalpha`` at ``alpha = 0``
* :func:`relaxed_tire_forces` ``(block, off, fz, kappa, gamma, vx, deflection, carcass_stiffness,
  stiffness_load) -> (fx, fy, mz, clip_flags, sigma, alpha)``: both of the above for a tire whose
  slip angle is its lateral deflection over a load-dependent relaxation length, in one call

Inputs and outputs are in the tire's TYDEX W-axis frame (:mod:`rollplane.tires.magic_formula`).

Mirroring (TYRESIDE): a tire measured on one side and mounted on the other is its mirror image in
the wheel's x-z plane: ``Fy(alpha, gamma) = -Fy_file(-alpha, -gamma)``, ``Mz`` likewise,
``Fx(alpha, gamma) = Fx_file(-alpha, -gamma)`` -- the reflection MF-Tyre applies to a tire
mounted on the other side. The file's ranges apply in the file's frame, after the reflection.

Range clipping (our reading of MF-Tyre 5.2 / 6.1, whose models do not extrapolate outside the
measured ranges): ``kappa``, ``alpha`` and ``gamma`` are clipped to ``[KPUMIN, KPUMAX]``,
``[ALPMIN, ALPMAX]``, ``[CAMMIN, CAMMAX]``; ``F_z`` above ``FZMAX`` is evaluated at ``FZMAX``;
below ``FZMIN`` the forces are those at ``FZMIN`` scaled by ``F_z / FZMIN``, so that they vanish
with the load as the wheel lifts (MF-Tyre reduces the forces smoothly toward zero load; a lifted
wheel, ``F_z <= 0``, carries nothing). A range the file does not give is not clipped. The bits of
``clip_flags`` (1 ``F_z``, 2 ``alpha``, 4 ``gamma``, 8 ``kappa``) say which input was clipped, so
a run can report it.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import _layout
from ._layout import *  # noqa: F401,F403  (the TB_* positions and KIND_* values)
from ._layout import (CLIP_ALPHA, CLIP_FZ, CLIP_GAMMA, CLIP_KAPPA, KIND_LINEAR, N_TIRE_BLOCK,
                      TB_ALPMAX, TB_ALPMIN, TB_CAMMAX, TB_CAMMIN, TB_FZMAX, TB_FZMIN, TB_KIND,
                      TB_KPUMAX, TB_KPUMIN, TB_MIRROR)
from .linear import linear_cornering_stiffness, linear_forces
from .magic_formula import (cornering_stiffness_at, load_point, magic_formula,
                            magic_formula_at, mf_cornering_stiffness)

__all__ = ["N_TIRE_BLOCK", "tire_forces", "cornering_stiffness", "relaxed_tire_forces",
           "check_side",
           "evaluate_block", "stiffness_block"] + [f"TB_{name}" for name in _layout.BLOCK_NAMES]

SIDES = ("left", "right")


def check_side(side):
    """``side`` is "left" or "right" (ValueError naming it otherwise)."""
    if side not in SIDES:
        raise ValueError(f"side: expected 'left' or 'right', got {side!r}")
    return side


@njit(cache=True, inline="always")
def _clip(x, low, high):
    if x < low:
        return low, True
    if x > high:
        return high, True
    return x, False


@njit(cache=True, inline="always")
def _clip_flagged(x, low, high, flags, flag):
    """``x`` clipped to ``[low, high]``, and ``flags`` with ``flag`` set where it was."""
    x, clipped = _clip(x, low, high)
    return x, (flags | flag) if clipped else flags


@njit(cache=True)
def _mf_inputs(block, off, fz, kappa, alpha, gamma):
    """The file-frame inputs after mirroring and clipping: ``(fz, kappa, alpha, gamma,
    load_scale, flags)``."""
    if block[off + TB_MIRROR] != 0.0:
        alpha = -alpha
        gamma = -gamma
    flags = 0
    scale = 1.0
    if fz > block[off + TB_FZMAX]:
        fz = block[off + TB_FZMAX]
        flags |= CLIP_FZ
    elif fz < block[off + TB_FZMIN]:
        scale = fz / block[off + TB_FZMIN]
        fz = block[off + TB_FZMIN]
        flags |= CLIP_FZ
    alpha, flags = _clip_flagged(alpha, block[off + TB_ALPMIN], block[off + TB_ALPMAX], flags,
                                  CLIP_ALPHA)
    gamma, flags = _clip_flagged(gamma, block[off + TB_CAMMIN], block[off + TB_CAMMAX], flags,
                                  CLIP_GAMMA)
    kappa, flags = _clip_flagged(kappa, block[off + TB_KPUMIN], block[off + TB_KPUMAX], flags,
                                  CLIP_KAPPA)
    return fz, kappa, alpha, gamma, scale, flags


@njit(cache=True)
def tire_forces(block, off, fz, kappa, alpha, gamma, vx):
    """Tire forces of the block at ``off``: ``(fx [N], fy [N], mz [N m], clip_flags)``.

    Parameters
    ----------
    block : ndarray
        Flat parameter vector; the tire's ``N_TIRE_BLOCK`` floats start at ``off`` (int).
    fz : float
        Vertical load [N]; ``<= 0``: all zero (a lifted wheel).
    kappa, alpha, gamma : float
        Longitudinal slip [-], slip angle [rad], inclination [rad], TYDEX W-axis
        (:mod:`rollplane.tires.magic_formula`).
    vx : float
        Wheel-centre forward speed [m/s]: its sign and ``cos'(alpha) = V_cx / V_c'`` (Pacejka
        4.E6) enter the aligning moment (0 at standstill); ``inf`` is the limit of speed
        (``cos'(alpha) = cos(alpha)``).
    """
    if fz <= 0.0:
        return 0.0, 0.0, 0.0, 0
    if block[off + TB_KIND] == KIND_LINEAR:
        fx, fy = linear_forces(block, off, fz, kappa, alpha, gamma)
        return fx, fy, 0.0, 0
    fz, kappa, alpha, gamma, scale, flags = _mf_inputs(block, off, fz, kappa, alpha, gamma)
    fx, fy, mz = magic_formula(block, off, fz, kappa, alpha, gamma, vx)
    if block[off + TB_MIRROR] != 0.0:
        fy = -fy
        mz = -mz
    return fx * scale, fy * scale, mz * scale, flags


@njit(cache=True)
def cornering_stiffness(block, off, fz, gamma):
    """``dFy/dalpha`` [N/rad] at ``alpha = 0``, ``kappa = 0`` of the block at ``off``, at load
    ``fz`` [N] (clipped and scaled as in :func:`tire_forces`; 0 for ``fz <= 0``) and inclination
    ``gamma`` [rad]. Negative for a typical tire; its magnitude is what ``sigma_y = C_alpha /
    K_tl`` needs."""
    if fz <= 0.0:
        return 0.0
    if block[off + TB_KIND] == KIND_LINEAR:
        return linear_cornering_stiffness(block, off, fz)
    fz, kappa, alpha, gamma, scale, flags = _mf_inputs(block, off, fz, 0.0, 0.0, gamma)
    # mirrored: d/dalpha [-Fy(-alpha, -gamma)] = Fy'(-alpha, -gamma), the same sign
    return mf_cornering_stiffness(block, off, fz, gamma) * scale


@njit(cache=True)
def relaxed_tire_forces(block, off, fz, kappa, gamma, vx, deflection, carcass_stiffness,
                        stiffness_load):
    """A tire with a lateral relaxation length at its current load, in one call.

    ``sigma = |C_alpha(stiffness_load, gamma)| / carcass_stiffness`` (:func:`cornering_stiffness`;
    the relaxation-length rule of HANDLING.md 2), the slip angle of the deflection state
    ``alpha = atan(deflection / sigma)``, and the forces :func:`tire_forces` ``(fz, kappa, alpha,
    gamma, vx)`` there. The same numbers as those two calls; when ``stiffness_load == fz`` (the
    usual case) the Magic Formula's load terms (:func:`rollplane.tires.magic_formula.load_point`)
    are computed once for both, the clipping and mirroring of ``fz`` and ``gamma`` too.

    Parameters
    ----------
    block, off, fz, kappa, gamma, vx
        As :func:`tire_forces` (``fz`` [N], ``kappa`` [-], ``gamma`` [rad], ``vx`` [m/s]).
    deflection : float
        The lateral deflection state [m], in the slip angle's sign convention.
    carcass_stiffness : float
        Lateral stiffness of the carcass ``K_tl`` [N/m], > 0.
    stiffness_load : float
        The load at which ``C_alpha`` is taken [N], > 0 (a lifting wheel's floor).

    Returns
    -------
    (fx [N], fy [N], mz [N m], clip_flags, sigma [m], alpha [rad])
    """
    if fz != stiffness_load or fz <= 0.0 or block[off + TB_KIND] == KIND_LINEAR:
        sigma = abs(cornering_stiffness(block, off, stiffness_load, gamma)) / carcass_stiffness
        alpha = math.atan(deflection / sigma)
        fx, fy, mz, flags = tire_forces(block, off, fz, kappa, alpha, gamma, vx)
        return fx, fy, mz, flags, sigma, alpha
    # the load terms at (fz, gamma) as both calls clip and mirror them (alpha = 0 here: its
    # clipping follows once alpha is known)
    fz_file, k_unused, a_unused, gamma_file, scale, flags = _mf_inputs(block, off, fz, 0.0, 0.0,
                                                                      gamma)
    flags &= CLIP_FZ | CLIP_GAMMA       # alpha and kappa: clipped below, at their values
    point = load_point(block, off, fz_file, gamma_file)
    sigma = abs(cornering_stiffness_at(block, off, point) * scale) / carcass_stiffness
    alpha = math.atan(deflection / sigma)
    alpha_file = -alpha if block[off + TB_MIRROR] != 0.0 else alpha
    alpha_file, flags = _clip_flagged(alpha_file, block[off + TB_ALPMIN],
                                      block[off + TB_ALPMAX], flags, CLIP_ALPHA)
    kappa, flags = _clip_flagged(kappa, block[off + TB_KPUMIN], block[off + TB_KPUMAX], flags,
                                  CLIP_KAPPA)
    fx, fy, mz = magic_formula_at(block, off, point, fz_file, kappa, alpha_file, vx)
    if block[off + TB_MIRROR] != 0.0:
        fy = -fy
        mz = -mz
    return fx * scale, fy * scale, mz * scale, flags, sigma, alpha


@njit(cache=True)
def _forces_loop(block, fz, kappa, alpha, gamma, vx, fx, fy, mz, flags):
    for i in range(fz.size):
        fx[i], fy[i], mz[i], flags[i] = tire_forces(block, 0, fz[i], kappa[i], alpha[i],
                                                    gamma[i], vx[i])


@njit(cache=True)
def _stiffness_loop(block, fz, gamma, out):
    for i in range(fz.size):
        out[i] = cornering_stiffness(block, 0, fz[i], gamma[i])


def evaluate_block(block, fz, alpha, kappa=0.0, gamma=0.0, vx=None):
    """:func:`tire_forces` over broadcast NumPy arrays: ``{"fx", "fy", "mz", "clip_flags"}``.

    ``vx`` None is the limit of speed (``cos'(alpha) = cos(alpha)``, rolling forward).
    """
    vx = np.inf if vx is None else vx
    arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (fz, kappa, alpha, gamma,
                                                                           vx)))
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(a).ravel() for a in arrays]
    fx, fy, mz = (np.empty(flat[0].size) for _ in range(3))
    flags = np.empty(flat[0].size, dtype=np.int64)
    _forces_loop(np.ascontiguousarray(block, dtype=float), *flat, fx, fy, mz, flags)
    return {"fx": fx.reshape(shape), "fy": fy.reshape(shape), "mz": mz.reshape(shape),
            "clip_flags": flags.reshape(shape)}


def stiffness_block(block, fz, gamma=0.0):
    """:func:`cornering_stiffness` over broadcast NumPy arrays [N/rad]."""
    fz, gamma = np.broadcast_arrays(np.asarray(fz, dtype=float), np.asarray(gamma, dtype=float))
    out = np.empty(fz.size)
    _stiffness_loop(np.ascontiguousarray(block, dtype=float),
                    np.ascontiguousarray(fz).ravel(), np.ascontiguousarray(gamma).ravel(), out)
    return out.reshape(fz.shape)
