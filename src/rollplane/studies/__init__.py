"""Studies built on the model: the paper's analyses (reproduce; reproduce_full on the full
vehicle), kinematic curves, damper curves.

Each study is a function returning its data (and, where asked, writing files); the CLI calls them.
"""

from .reproduce import Reproduction, reproduce, write_reproduction  # noqa: F401
from .reproduce_full import (FullReproduction, reproduce_full,  # noqa: F401
                             write_full_reproduction)
