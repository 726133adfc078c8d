"""The folders of ``rollplane kinematics`` and ``rollplane damper``: tables, summaries, figures.

Faces of :mod:`rollplane.studies.kinematic_curves` and :mod:`rollplane.studies.damper_curves`:
they take the study's result object and write its CSV tables, its JSON summary and its figures
(:mod:`rollplane.plots.kinematics`, PNG and SVG); nothing here computes physics.
"""
from __future__ import annotations

from pathlib import Path

from ..plots import kinematics as kplots
from ..plots import save_figure
from ..results import write_atomic, write_json


def _write_csv(path, frame):
    write_atomic(path, lambda handle: frame.to_csv(handle, index=False, float_format="%.10g"))


def write_kinematic_curves(curves, out_dir):
    """Write ``kinematics.csv``, ``roll.csv``, ``summary.json`` and the figures to ``out_dir``.

    Figures (PNG and SVG): ``bump_curves``, ``roll_curves``, ``linkage_bump`` (the right corner at
    rebound, design and bump) and ``linkage_roll`` (the axle at design and rolled).

    Parameters
    ----------
    curves : rollplane.studies.kinematic_curves.KinematicCurves
    out_dir : str or Path

    Returns
    -------
    list of Path
        The files written.
    """
    out = Path(out_dir)
    written = []
    for name, frame in (("kinematics.csv", curves.bump), ("roll.csv", curves.roll)):
        _write_csv(out / name, frame)
        written.append(out / name)
    write_json(out / "summary.json", curves.summary)
    written.append(out / "summary.json")
    figures = {
        "bump_curves": lambda: kplots.bump_curves_figure(curves.bump, curves.summary),
        "roll_curves": lambda: kplots.roll_curves_figure(curves.roll, curves.summary),
        "linkage_bump": lambda: kplots.corner_drawing_figure(curves.poses["corner"],
                                                             curves.summary),
        "linkage_roll": lambda: kplots.axle_drawing_figure(curves.poses["axle"], curves.summary),
    }
    for stem, build in figures.items():
        save_figure(build(), out / stem)
        written += [out / f"{stem}.png", out / f"{stem}.svg"]
    return written


def write_damper_curves(result, out_dir):
    """Write ``damper.csv``, ``damper_summary.json`` and ``damper.png``/``.svg`` to ``out_dir``.

    Parameters
    ----------
    result : rollplane.studies.damper_curves.DamperCurves
        :func:`rollplane.studies.damper_curves.damper_characteristics`.
    out_dir : str or Path

    Returns
    -------
    list of Path
        The files written.
    """
    out = Path(out_dir)
    _write_csv(out / "damper.csv", result.curves)
    write_json(out / "damper_summary.json", result.summary())
    save_figure(kplots.damper_curves_figure(result.curves, result.table,
                                            result.critical_damping), out / "damper")
    return [out / "damper.csv", out / "damper_summary.json", out / "damper.png",
            out / "damper.svg"]
