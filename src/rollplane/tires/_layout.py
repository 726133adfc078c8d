"""The fixed-length parameter block of one tire: names and positions (no code, no Numba).

One float64 vector per tire, ``N_TIRE_BLOCK`` long, read by the compiled functions of
:mod:`rollplane.tires.magic_formula`, :mod:`rollplane.tires.linear` and
:mod:`rollplane.tires.compiled` at ``off + TB_<NAME>``. The names of the Magic Formula
coefficients are the .tir file's keys (PCX1, PDY3, QBZ10, ...); a slot is SI (N, m, rad, Pa).
Every ``TB_*`` constant is importable from :mod:`rollplane.tires.compiled`; outside the compiled
core, build blocks with ``tire.parameter_block(side)`` and never index them by hand.
"""
from __future__ import annotations

KIND_LINEAR = 0
KIND_PAC2002 = 1      # PAC2002 / MF-Tyre 5.2 (FITTYP 6 or 21)
KIND_MF61 = 2         # MF-Tyre 6.1 / 6.2 (FITTYP 61 or 62)

HEADER = (
    "KIND",            # KIND_* above
    "MIRROR",          # 1.0: the file's TYRESIDE differs from the mounting side (mirror y)
)
# the linear tire (rollplane.tires.linear)
LINEAR = (
    "LIN_C_ALPHA",     # cornering stiffness [N/rad], > 0 (magnitude)
    "LIN_C_GAMMA",     # camber stiffness [N/rad] (magnitude, thrust toward the lean)
    "LIN_C_KAPPA",     # longitudinal slip stiffness [N] (0: no longitudinal force)
    "LIN_MU",          # friction coefficient [-] (friction circle mu Fz)
    "LIN_LOAD_SENSITIVE",  # 1.0: stiffnesses proportional to Fz / LIN_FZ_NOMINAL
    "LIN_FZ_NOMINAL",  # load at which the stiffnesses are given [N]
)
# the Magic Formula: operating point, ranges (SI), then the coefficients by their .tir keys
MF_GENERAL = (
    "FNOMIN", "UNLOADED_RADIUS", "NOMPRES", "PRESSURE",
    "FZMIN", "FZMAX", "ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX", "KPUMIN", "KPUMAX",
)
MF_SCALING = (
    "LFZO", "LCX", "LMUX", "LEX", "LKX", "LHX", "LVX", "LGAX",
    "LCY", "LMUY", "LEY", "LKY", "LHY", "LVY", "LGAY",
    "LTR", "LRES", "LGAZ", "LXAL", "LYKA", "LVYKA", "LS", "LKYC", "LKZC",
)
MF_LONGITUDINAL = (
    "PCX1", "PDX1", "PDX2", "PDX3", "PEX1", "PEX2", "PEX3", "PEX4", "PKX1", "PKX2", "PKX3",
    "PHX1", "PHX2", "PVX1", "PVX2", "PPX1", "PPX2", "PPX3", "PPX4",
    "RBX1", "RBX2", "RBX3", "RCX1", "REX1", "REX2", "RHX1",
)
MF_LATERAL = (
    "PCY1", "PDY1", "PDY2", "PDY3", "PEY1", "PEY2", "PEY3", "PEY4", "PEY5",
    "PKY1", "PKY2", "PKY3", "PKY4", "PKY5", "PKY6", "PKY7",
    "PHY1", "PHY2", "PHY3", "PVY1", "PVY2", "PVY3", "PVY4",
    "PPY1", "PPY2", "PPY3", "PPY4", "PPY5",
    "RBY1", "RBY2", "RBY3", "RBY4", "RCY1", "REY1", "REY2", "RHY1", "RHY2",
    "RVY1", "RVY2", "RVY3", "RVY4", "RVY5", "RVY6",
)
MF_ALIGNING = (
    "QBZ1", "QBZ2", "QBZ3", "QBZ4", "QBZ5", "QBZ6", "QBZ9", "QBZ10", "QCZ1",
    "QDZ1", "QDZ2", "QDZ3", "QDZ4", "QDZ6", "QDZ7", "QDZ8", "QDZ9", "QDZ10", "QDZ11",
    "QEZ1", "QEZ2", "QEZ3", "QEZ4", "QEZ5", "QHZ1", "QHZ2", "QHZ3", "QHZ4",
    "PPZ1", "PPZ2", "SSZ1", "SSZ2", "SSZ3", "SSZ4",
)
MF_COEFFICIENTS = MF_LONGITUDINAL + MF_LATERAL + MF_ALIGNING
BLOCK_NAMES = HEADER + LINEAR + MF_GENERAL + MF_SCALING + MF_COEFFICIENTS
N_TIRE_BLOCK = len(BLOCK_NAMES)
INDEX = {name: i for i, name in enumerate(BLOCK_NAMES)}

# TB_<NAME> = position, as module constants (Numba freezes them at compile time)
globals().update({f"TB_{name}": i for i, name in enumerate(BLOCK_NAMES)})

# clip_flags bits of tire_forces
CLIP_FZ = 1
CLIP_ALPHA = 2
CLIP_GAMMA = 4
CLIP_KAPPA = 8

__all__ = (["KIND_LINEAR", "KIND_PAC2002", "KIND_MF61", "N_TIRE_BLOCK", "BLOCK_NAMES", "INDEX",
            "CLIP_FZ", "CLIP_ALPHA", "CLIP_GAMMA", "CLIP_KAPPA"]
           + [f"TB_{name}" for name in BLOCK_NAMES])
