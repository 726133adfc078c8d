"""Shared fixtures: the default vehicle and small helpers."""
from __future__ import annotations

import numpy as np
import pytest

import rollplane


@pytest.fixture(scope="session")
def vehicle():
    """The built-in default vehicle (Table 1 + MODEL.md 3.2 geometry)."""
    return rollplane.load_vehicle()


@pytest.fixture(scope="session")
def rng():
    return np.random.default_rng(20261213)
