"""Writers of the studies' folders: a study's result object in, the command's files out.

The studies compute data and return it (result objects with ``to_pandas()``, DataFrames with
units in ``attrs['units']``); a writer here turns one result into the folder its command writes
(CSV tables, JSON summaries, figures drawn by :mod:`rollplane.plots`, pages by
:mod:`rollplane.report`), with the same file names for every caller. The command line calls the
writers directly; a result's ``write(out)`` method reaches them through :func:`write`
(:func:`rollplane.results.write_result` looks this package up by name when called), so that no
study imports a face (docs/architecture.md, tests/test_architecture.py).

- :func:`write_reproduction`, :func:`write_full_reproduction`: ``rollplane reproduce``
  (:mod:`rollplane.writers.reproduce`, :mod:`rollplane.writers.reproduce_full`, the texts and
  pages in :mod:`rollplane.writers.reproduce_report`);
- :func:`write_kinematic_curves`, :func:`write_damper_curves`: ``rollplane kinematics`` and
  ``rollplane damper`` (:mod:`rollplane.writers.kinematics`);
- :func:`write_synthesis`: the figures and report of ``rollplane synthesize``
  (:mod:`rollplane.writers.synthesis`);
- :func:`write_handling`: ``rollplane handling`` (:mod:`rollplane.writers.handling`).
"""
from __future__ import annotations

from functools import singledispatch

from ..studies.damper_curves import DamperCurves
from ..studies.handling import HandlingStudy
from ..studies.kinematic_curves import KinematicCurves
from ..studies.reproduce import Reproduction
from ..studies.reproduce_full import FullReproduction
from ..synthesis import SynthesisResult
from .handling import write_handling
from .kinematics import write_damper_curves, write_kinematic_curves
from .reproduce import write_reproduction
from .reproduce_full import write_full_reproduction
from .synthesis import write_synthesis

__all__ = ["write", "write_damper_curves", "write_full_reproduction", "write_handling",
           "write_kinematic_curves", "write_reproduction", "write_synthesis"]


@singledispatch
def write(result, out, **options):
    """Write ``result`` (a study's result object) into folder ``out`` with its writer.

    Raises
    ------
    TypeError
        For an object without a writer.
    """
    raise TypeError(f"no writer for a {type(result).__name__} (writers: "
                    f"{', '.join(sorted(t.__name__ for t in write.registry if t is not object))})")


write.register(Reproduction, write_reproduction)
write.register(FullReproduction, write_full_reproduction)
write.register(KinematicCurves, write_kinematic_curves)
write.register(DamperCurves, write_damper_curves)
write.register(HandlingStudy, write_handling)


@write.register
def _(result: SynthesisResult, out, **options):
    # a synthesis result knows its folder (the results store's); ``out`` must be that one
    return write_synthesis(result, out, **options)
