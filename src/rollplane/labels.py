"""Display names shared by the studies and the faces (figures, reports, the command line).

They live below both so that a study can put a damper's legend label into its data (a
``Reproduction``'s ``dampers`` mapping, ``summary.json``) without importing the plotting layer,
and every figure and report shows the same words for the same damper.
"""
from __future__ import annotations

# the labels of the three dampers of STUDIES.md, by their names in the vehicle file
DAMPER_LABELS = {"linear": "linear (equivalent)", "bilinear_0.2_2": "bilinear 0.2/2",
                 "bilinear_0.1_5": "bilinear 0.1/5"}


def damper_label(name, damper=None):
    """Legend label of a damper: the STUDIES.md label, else one built from its parameters.

    Parameters
    ----------
    name : str
        Damper name in the vehicle file.
    damper : rollplane.damper.Damper, optional
        The damper (for a label like ``bilinear 0.3/1.5`` of a bilinear damper not in STUDIES.md).
    """
    if name in DAMPER_LABELS:
        return DAMPER_LABELS[name]
    if damper is not None and damper.kind == "bilinear":
        return f"bilinear {damper.parameters['zeta_c']:g}/{damper.parameters['rho']:g}"
    return name
