"""Studies built on the model: the paper's analyses (reproduce), kinematic curves, damper curves.

Each study is a function returning its data (and, where asked, writing files); the CLI calls them.
"""

from .reproduce import Reproduction, reproduce, write_reproduction  # noqa: F401
