"""Numba compile cache keyed by the compiled sources.

Numba's own cache (``cache=True``) checks only the timestamp of the file that defines a function,
not of the files it calls into, so after an edit of ``models/corner.py`` a cached ``solve.integrate`` would
keep the old model inlined. The cache therefore lives in a folder named by a hash of every
compiled module's source (plus the Numba and Python versions): any change gives a fresh cache.
The folder is ``$ROLLPLANE_CACHE_DIR`` or ``$XDG_CACHE_HOME/rollplane`` (default
``~/.cache/rollplane``); delete it to force a cold start.
"""
from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path

import numba

COMPILED_MODULES = ("kinematics", "damper", "tire", "inputs", "integrator", "models/corner",
                    "models/halfcar", "models/fullcar", "models/handling_core", "models/handling",
                    "solve", "tires/_layout", "tires/magic_formula", "tires/linear",
                    "tires/compiled")


def cache_root():
    """Folder holding the compile caches of all source versions."""
    if os.environ.get("ROLLPLANE_CACHE_DIR"):
        return Path(os.environ["ROLLPLANE_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "rollplane"


def source_hash():
    """Hash of the compiled modules' sources and the toolchain versions."""
    digest = hashlib.sha256()
    here = Path(__file__).parent
    for name in COMPILED_MODULES:
        digest.update((here / f"{name}.py").read_bytes())
    digest.update(f"{numba.__version__} {sys.version}".encode())
    return digest.hexdigest()[:16]


def cache_dir():
    """This source version's compile cache folder."""
    return cache_root() / f"numba-{source_hash()}"


def configure():
    """Point Numba's cache at :func:`cache_dir` (before any compiled module is imported)."""
    folder = cache_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return  # read-only home: Numba falls back to its default locations
    numba.config.CACHE_DIR = str(folder)


configure()
