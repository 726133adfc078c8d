"""Studies built on the model: the paper's analyses (reproduce; reproduce_full on the full
vehicle), kinematic curves, damper curves.

Each study is a function returning its data (a result object with ``to_pandas()``, DataFrames
with units); it writes nothing and draws nothing. The folders of the commands are written by
:mod:`rollplane.writers` (a result's ``write(out)`` method calls its writer there), the figures
drawn by :mod:`rollplane.plots` (docs/architecture.md).
"""

from .reproduce import Reproduction, reproduce  # noqa: F401
from .reproduce_full import FullReproduction, reproduce_full  # noqa: F401
