"""Characteristic curves of a tire (``rollplane tire``): the data, computed from ``forces``.

:func:`curves` evaluates a tire (:class:`~rollplane.tires.MagicFormulaTire` or
:class:`~rollplane.tires.LinearTire`) through its ``forces`` -- the compiled function the kernel
uses -- on the usual grids: ``F_y`` and ``M_z`` against slip angle at several loads and
cambers, ``F_x`` against longitudinal slip, combined-slip curves at the nominal load, and the
cornering and camber stiffness against load. Every table is tidy, with the unit in each column
name; the figures are drawn from them by :mod:`rollplane.plots.tire`. Signs are the tire's
TYDEX W-axis (:mod:`rollplane.tires.magic_formula`): for a typical tire ``F_y < 0`` at
``alpha > 0``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..results import write_json

LOAD_FACTORS = (0.5, 1.0, 1.5)            # x the nominal load
CAMBERS_DEG = (-3.0, 0.0, 3.0)
COMBINED_KAPPAS = (0.0, 0.05, 0.1, 0.2)
COMBINED_ALPHAS_DEG = (0.0, 2.0, 5.0, 10.0)
STIFFNESS_LOAD_FACTORS = (0.1, 2.0)        # range of the stiffness-against-load table
CAMBER_STEP = 1e-5                        # [rad] central difference of the camber stiffness
TABLES = ("lateral", "longitudinal", "combined_lateral", "combined_longitudinal", "stiffness")


def nominal_load(tire):
    """The tire's nominal load [N]: FNOMIN of a .tir file, ``fz_nominal`` of a linear tire."""
    return float(tire.fnomin if hasattr(tire, "fnomin") else tire.fz_nominal)


@dataclass(frozen=True)
class TireCurves:
    """The curves of one tire: DataFrames by name (:data:`TABLES`) and a summary dict."""

    name: str
    tables: dict = field(repr=False)
    summary: dict = field(repr=False)

    def to_pandas(self):
        """The tables (name -> DataFrame, units in the column names)."""
        return dict(self.tables)


def _check(name, value, low=0.0):
    value = float(value)
    if not (math.isfinite(value) and value > low):
        raise ValueError(f"{name}: must be a finite number > {low:g}, got {value!r}")
    return value


def curves(tire, alpha_max_deg=15.0, kappa_max=0.3, points=121, load_factors=LOAD_FACTORS,
           cambers_deg=CAMBERS_DEG, side=None):
    """Characteristic curves of ``tire``.

    Parameters
    ----------
    tire : MagicFormulaTire or LinearTire
    alpha_max_deg : float
        Slip angles from ``-alpha_max_deg`` to ``+alpha_max_deg`` [deg].
    kappa_max : float
        Longitudinal slip from ``-kappa_max`` to ``+kappa_max`` [-].
    points : int
        Points per curve (>= 11).
    load_factors : sequence of float
        Loads as multiples of the nominal load [-].
    cambers_deg : sequence of float
        Inclinations [deg] of the lateral curves.
    side : str, optional
        Mounting side "left"/"right" (default: the file's own, no mirroring).

    Returns
    -------
    TireCurves
        ``lateral`` (``fz_N, gamma_deg, alpha_deg, fy_N, mz_Nm, clip_flags``), ``longitudinal``
        (``fz_N, kappa, fx_N, clip_flags``), ``combined_lateral`` (``kappa, alpha_deg, fx_N,
        fy_N, mz_Nm``), ``combined_longitudinal`` (``alpha_deg, kappa, fx_N, fy_N``),
        ``stiffness`` (``fz_N``, ``cornering_stiffness_N_per_rad`` = dFy/dalpha,
        ``camber_stiffness_N_per_rad`` = dFy/dgamma at alpha = 0, both signed), and a summary
        (nominal values, peak friction, how many points were clipped to the file's ranges).
    """
    alpha_max = math.radians(_check("alpha_max_deg", alpha_max_deg))
    kappa_max = _check("kappa_max", kappa_max)
    points = int(points)
    if points < 11:
        raise ValueError(f"points: need at least 11, got {points}")
    fz0 = nominal_load(tire)
    loads = [_check("load_factors", f) * fz0 for f in load_factors]
    cambers = [float(c) for c in cambers_deg]
    forces = (lambda **kw: tire.forces(side=side, **kw)) if side else tire.forces
    alpha = np.linspace(-alpha_max, alpha_max, points)
    kappa = np.linspace(-kappa_max, kappa_max, points)

    rows = []
    for fz in loads:
        for camber in cambers:
            r = forces(fz=fz, alpha=alpha, gamma=math.radians(camber))
            rows.append(pd.DataFrame({"fz_N": fz, "gamma_deg": camber,
                                      "alpha_deg": np.degrees(alpha), "fy_N": r["fy"],
                                      "mz_Nm": r["mz"], "clip_flags": r["clip_flags"]}))
    lateral = pd.concat(rows, ignore_index=True)
    rows = []
    for fz in loads:
        r = forces(fz=fz, alpha=0.0, kappa=kappa)
        rows.append(pd.DataFrame({"fz_N": fz, "kappa": kappa, "fx_N": r["fx"],
                                  "clip_flags": r["clip_flags"]}))
    longitudinal = pd.concat(rows, ignore_index=True)
    rows = []
    for k in COMBINED_KAPPAS:
        r = forces(fz=fz0, alpha=alpha, kappa=k)
        rows.append(pd.DataFrame({"kappa": k, "alpha_deg": np.degrees(alpha), "fx_N": r["fx"],
                                  "fy_N": r["fy"], "mz_Nm": r["mz"],
                                  "clip_flags": r["clip_flags"]}))
    combined_lateral = pd.concat(rows, ignore_index=True)
    rows = []
    for a in COMBINED_ALPHAS_DEG:
        r = forces(fz=fz0, alpha=math.radians(a), kappa=kappa)
        rows.append(pd.DataFrame({"alpha_deg": a, "kappa": kappa, "fx_N": r["fx"],
                                  "fy_N": r["fy"], "clip_flags": r["clip_flags"]}))
    combined_longitudinal = pd.concat(rows, ignore_index=True)

    fz_grid = np.linspace(STIFFNESS_LOAD_FACTORS[0] * fz0, STIFFNESS_LOAD_FACTORS[1] * fz0, 39)
    stiff = (tire.cornering_stiffness(fz_grid, side=side) if side
             else tire.cornering_stiffness(fz_grid))
    up = forces(fz=fz_grid, alpha=0.0, gamma=CAMBER_STEP)["fy"]
    down = forces(fz=fz_grid, alpha=0.0, gamma=-CAMBER_STEP)["fy"]
    stiffness = pd.DataFrame({"fz_N": fz_grid, "cornering_stiffness_N_per_rad": stiff,
                              "camber_stiffness_N_per_rad": (up - down) / (2 * CAMBER_STEP)})

    tables = {"lateral": lateral, "longitudinal": longitudinal,
              "combined_lateral": combined_lateral,
              "combined_longitudinal": combined_longitudinal, "stiffness": stiffness}
    nominal = lateral[(lateral["fz_N"] == fz0) & (lateral["gamma_deg"] == 0.0)] \
        if 0.0 in cambers and fz0 in loads else None
    c_alpha = float(np.interp(fz0, fz_grid, stiff))
    summary = {
        "tire": getattr(tire, "name", "linear"),
        "model": getattr(tire, "format", "linear"),
        "tyreside": getattr(tire, "tyreside", None),
        "mounted_side": side,
        "nominal_load_N": fz0,
        "cornering_stiffness_at_nominal_N_per_rad": c_alpha,
        "cornering_stiffness_at_nominal_per_load_1_per_rad": c_alpha / fz0,
        "camber_stiffness_at_nominal_N_per_rad":
            float(np.interp(fz0, fz_grid, stiffness["camber_stiffness_N_per_rad"])),
        "peak_fy_at_nominal_N": None if nominal is None else float(nominal["fy_N"].abs().max()),
        "peak_fx_at_nominal_N": float(longitudinal.loc[longitudinal["fz_N"] == fz0, "fx_N"]
                                      .abs().max()) if fz0 in loads else None,
        "clipped_points": {name: int((table["clip_flags"] != 0).sum())
                           for name, table in tables.items() if "clip_flags" in table},
        "sign_convention": "TYDEX W-axis: x forward, y left, z up; alpha > 0 when the wheel "
                           "slides to its left; gamma > 0 top leaning right",
    }
    return TireCurves(getattr(tire, "name", "linear"), tables, summary)


MARKER_FILE = "tire_summary.json"


def write_tire_curves(result, out, figures=None):
    """Write the curves' CSV files and figures into ``out`` as a whole
    (:func:`rollplane.outputs.write_folder`): ``<table>.csv`` beside ``<table>.png/.svg`` and
    ``tire_summary.json``. ``figures``: name -> ``build(table) -> Figure`` (default
    :data:`rollplane.plots.tire.FIGURES`)."""
    from ..outputs import write_folder, write_table_and_figure
    from ..plots import save_figure

    if figures is None:
        from ..plots.tire import FIGURES as figures

    def write_files(folder):
        for name in TABLES:
            table = result.tables[name]
            write_table_and_figure(table, lambda: figures[name](table, result.name),
                                   folder / name, save_figure)
        write_json(folder / MARKER_FILE, result.summary)

    return write_folder(out, write_files, MARKER_FILE, "tire")
