"""rollplane.tires.compiled.relaxed_tire_forces: the handling kernel's one call for the
relaxation length at the current load and the forces gives exactly what its definition does,
``sigma = |cornering_stiffness(stiffness_load, gamma)| / K_tl``, ``alpha = atan(v / sigma)``
and ``tire_forces(fz, kappa, alpha, gamma, vx)``, on both sides (mirroring), at the file's range
limits (clipping), for a lifting wheel (a stiffness load other than the force's) and for the
linear tire."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from rollplane.tires import DEFAULT_TIR, LinearTire, read_tir
from rollplane.tires.compiled import cornering_stiffness, relaxed_tire_forces, tire_forces

DATA = Path(__file__).parent / "data"
K_TL = 150_000.0      # [N/m] a car tire's lateral carcass stiffness


def _by_definition(block, fz, kappa, gamma, vx, deflection, stiffness_load):
    sigma = abs(cornering_stiffness(block, 0, stiffness_load, gamma)) / K_TL
    alpha = math.atan(deflection / sigma)
    fx, fy, mz, flags = tire_forces(block, 0, fz, kappa, alpha, gamma, vx)
    return fx, fy, mz, flags, sigma, alpha


def _tire(label):
    if label == "linear":
        return LinearTire(C_alpha=80000.0, C_gamma=4000.0, mu=0.9, sigma_y=0.4,
                          load_sensitive=True, fz_nominal=4000.0)
    return read_tir(DEFAULT_TIR if label == "packaged" else DATA / label)


@pytest.mark.parametrize("label", ["packaged", "pac2002_all_terms.tir", "mf61_all_terms.tir",
                                   "linear"])
@pytest.mark.parametrize("side", ["left", "right"])
def test_equals_its_definition(label, side):
    tire = _tire(label)
    block = np.ascontiguousarray(tire.parameter_block(side))
    cases = []
    for fz in (50.0, 900.0, 4000.0, 7500.0, 30_000.0):          # below FZMIN, inside, above FZMAX
        for deflection in (-0.2, -0.01, -1e-4, 0.0, 3e-3, 0.05, 0.4):   # up to alpha's limits
            for gamma in (-0.5, -0.03, 0.0, 0.02, 0.5):           # beyond the camber range too
                for kappa in (0.0, 0.05):
                    for vx in (22.0, -3.0, math.inf):
                        cases.append((fz, kappa, gamma, vx, deflection, fz))
    # a lifting wheel: the stiffness at a floor load, the forces at the (smaller or no) load
    cases += [(fz, 0.0, 0.01, 20.0, 0.01, 400.0) for fz in (-10.0, 0.0, 120.0)]
    for case in cases:
        got = relaxed_tire_forces(block, 0, *case[:5], K_TL, case[5])
        want = _by_definition(block, *case)
        assert got == want, (label, side, case, got, want)


def test_clipping_flags_reported():
    """Past the file's slip-angle range the shared path reports the clip, as tire_forces does."""
    tire = read_tir(DATA / "mf61_all_terms.tir")
    block = np.ascontiguousarray(tire.parameter_block("left"))
    fx, fy, mz, flags, sigma, alpha = relaxed_tire_forces(block, 0, 4000.0, 0.0, 0.0, 20.0, 5.0,
                                                          K_TL, 4000.0)
    assert alpha > 1.0 and flags & 2
    fx, fy, mz, flags, sigma, alpha = relaxed_tire_forces(block, 0, 4000.0, 0.0, 0.0, 20.0, 1e-3,
                                                          K_TL, 4000.0)
    assert flags == 0 and sigma > 0.0
