"""Shared fixtures: the default vehicle and small helpers."""
from __future__ import annotations

import numpy as np
import pytest

import rollplane

# Hang guards, not deadlines: a ``timeout=`` in a test only ends a test that hangs. A subprocess
# of the CLI may compile a kernel cold (~20 s here) and then work (the slowest such call here takes
# ~40 s); 30 min is ~40x that, far beyond a 3x slower machine with both cores loaded.
SUBPROCESS_HANG_GUARD_S = 1800


@pytest.fixture(scope="session")
def vehicle():
    """The built-in default vehicle (Table 1 + MODEL.md 3.2 geometry)."""
    return rollplane.load_vehicle()


@pytest.fixture(scope="session")
def rng():
    return np.random.default_rng(20261213)
