"""Damper characteristics: force-velocity curves of the configured dampers.

A damper is judged by its force-velocity curve. This study evaluates the curves of any dampers
(linear, bilinear, multi-stage, tabulated; :mod:`rollplane.damper`, MODEL.md 3.3) with
:meth:`rollplane.damper.Damper.force_at` -- the same piecewise-linear table the dynamic model
uses -- together with each damper's energy-equivalent linear coefficient
(:meth:`~rollplane.damper.Damper.equivalent_linear`) and the critical damping ``C_crit`` of the
vehicle, for reference lines.

Sign convention (MODEL.md 2): velocity is the strut deflection rate ``dl_dot`` [m/s], positive in
compression (bump); force is along the strut [N], positive resisting compression.

The study returns data (:func:`damper_characteristics` -> :class:`DamperCurves`); the folder of
``rollplane damper`` is written by :func:`rollplane.writers.write_damper_curves`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .. import damper as damper_mod
from ..vehicle import VehicleError

# keywords that build a bilinear damper (or its equivalent linear one) from --zeta-c / --rho,
# as in rollplane.solve.resolve_damper
PARAMETRIC_NAMES = ("bilinear", "linear")


def select_dampers(vehicle, names=None, zeta_c=None, rho=None):
    """The dampers to draw, by name from the vehicle file or from ``zeta_c`` and ``rho``.

    Parameters
    ----------
    vehicle : Vehicle
        Supplies the named dampers and ``C_crit``.
    names : sequence of str or str, optional
        Damper names (a comma-separated string is split). Default: every damper of the vehicle
        file (for the default vehicle, the three dampers of STUDIES.md: ``linear``,
        ``bilinear_0.2_2``, ``bilinear_0.1_5``). With ``zeta_c`` and ``rho``, the name
        ``bilinear`` is the bilinear damper of those parameters (label ``bilinear_<zeta_c>_<rho>``)
        and ``linear`` its energy-equivalent linear damper (label ``linear_<zeta_c>_<rho>``), as
        for ``rollplane simulate``.
    zeta_c : float, optional
        Compression damping ratio ``C_c / C_crit`` [-].
    rho : float, optional
        Rebound-to-compression ratio ``C_r / C_c`` [-].

    Returns
    -------
    list of Damper
        In the order given, without duplicates.

    Raises
    ------
    VehicleError
        For an unknown name (listing the vehicle's dampers).
    ValueError
        For ``zeta_c`` without ``rho`` (or the reverse), or parameters without a ``bilinear`` or
        ``linear`` name to apply them to.
    """
    if isinstance(names, str):
        names = [names]
    names = [part.strip() for name in (names or []) for part in str(name).split(",")
             if part.strip()]
    parametric = zeta_c is not None or rho is not None
    if parametric and (zeta_c is None or rho is None):
        raise ValueError("zeta_c and rho go together (give both --zeta-c and --rho)")
    if parametric and not any(name in PARAMETRIC_NAMES for name in names):
        raise ValueError("zeta_c and rho need the damper name 'bilinear' (or 'linear' for its "
                         "energy-equivalent linear damper), e.g. --damper bilinear "
                         f"--zeta-c {zeta_c:g} --rho {rho:g}")
    if not names:
        names = list(vehicle.dampers)
    dampers = []
    for name in names:
        if parametric and name == "bilinear":
            damper = damper_mod.bilinear(zeta_c, rho, vehicle.critical_damping)
        elif parametric and name == "linear":
            coefficient = damper_mod.equivalent_linear_coefficient(zeta_c, rho,
                                                                   vehicle.critical_damping)
            damper = damper_mod.linear(coefficient, label=f"linear_{zeta_c:g}_{rho:g}")
        elif name in vehicle.dampers:
            damper = vehicle.dampers[name]
        else:
            raise VehicleError(f"damper: unknown damper {name!r} (this vehicle has: "
                               f"{', '.join(vehicle.dampers)}; or 'bilinear' with --zeta-c and "
                               "--rho)")
        if all(d.label != damper.label for d in dampers):
            dampers.append(damper)
    return dampers


def velocity_grid(v_max, n_points=401, dampers=()):
    """Strut velocities from ``-v_max`` to ``v_max`` [m/s], with every damper breakpoint inside.

    The breakpoints are added so that a piecewise-linear curve is drawn exactly (knees are not cut).

    Parameters
    ----------
    v_max : float
        Largest strut speed [m/s], > 0.
    n_points : int
        Points of the uniform part of the grid (>= 3).
    dampers : sequence of Damper
        Dampers whose breakpoints within the range are added.
    """
    if not (isinstance(v_max, (int, float)) and math.isfinite(v_max) and v_max > 0):
        raise ValueError(f"v_max must be a finite speed > 0 [m/s], got {v_max!r}")
    if not (isinstance(n_points, (int, np.integer)) and n_points >= 3):
        raise ValueError(f"n_points must be an integer >= 3, got {n_points!r}")
    grid = [np.linspace(-v_max, v_max, int(n_points)), [0.0]]
    for damper in dampers:
        v, _ = damper.table()
        grid.append(v[np.abs(v) < v_max])
    return np.unique(np.concatenate(grid))


def damper_curves(dampers, v_max=1.0, n_points=401):
    """Force-velocity curves of dampers on one velocity grid.

    Parameters
    ----------
    dampers : sequence of Damper
    v_max : float
        Largest strut speed [m/s] (the curves span ``-v_max .. v_max``).
    n_points : int
        Points of the uniform grid (damper breakpoints are added, :func:`velocity_grid`).

    Returns
    -------
    pandas.DataFrame
        ``velocity_m_s`` [m/s] (compression positive) and one force column [N] per damper,
        named by its label.
    """
    dampers = list(dampers)
    if not dampers:
        raise ValueError("dampers: need at least one damper")
    labels = [d.label for d in dampers]
    if len(set(labels)) != len(labels) or "velocity_m_s" in labels:
        raise ValueError(f"dampers: labels must be unique and not 'velocity_m_s', got {labels}")
    velocity = velocity_grid(v_max, n_points, dampers)
    columns = {"velocity_m_s": velocity}
    for damper in dampers:
        force = damper.force_at(velocity)
        if not np.all(np.isfinite(force)):
            raise ValueError(f"damper '{damper.label}': non-finite force on the velocity grid")
        columns[damper.label] = force
    return pd.DataFrame(columns)


def damper_table(dampers, critical_damping, v_max=1.0):
    """Characteristic numbers of each damper, for reports and the reference lines.

    Parameters
    ----------
    dampers : sequence of Damper
    critical_damping : float
        ``C_crit`` [N s/m], the reference for damping ratios (MODEL.md 3.3).
    v_max : float
        Speed [m/s] at which the compression and rebound forces are reported.

    Returns
    -------
    list of dict
        Per damper: ``label``, ``kind``, ``parameters``, ``equivalent_linear_N_s_m``,
        ``compression_slope_N_s_m`` and ``rebound_slope_N_s_m`` (at the origin),
        ``equivalent_damping_ratio`` (``C_eq / C_crit``), ``force_at_plus_v_max_N`` and
        ``force_at_minus_v_max_N``.
    """
    rows = []
    for damper in dampers:
        c_comp, c_reb = damper.origin_slopes()
        c_eq = damper.equivalent_linear()
        forces = damper.force_at(np.array([v_max, -v_max]))
        rows.append({
            "label": damper.label, "kind": damper.kind, "parameters": dict(damper.parameters),
            "equivalent_linear_N_s_m": c_eq,
            "compression_slope_N_s_m": c_comp, "rebound_slope_N_s_m": c_reb,
            "equivalent_damping_ratio": c_eq / critical_damping,
            "force_at_plus_v_max_N": float(forces[0]), "force_at_minus_v_max_N": float(forces[1]),
        })
    return rows


@dataclass(frozen=True)
class DamperCurves:
    """Everything ``rollplane damper`` writes: the curves, each damper's numbers, the references.

    Attributes
    ----------
    curves : pandas.DataFrame
        :func:`damper_curves`: ``velocity_m_s`` [m/s] (compression positive) and one force column
        [N] per damper, named by its label.
    table : list of dict
        :func:`damper_table`, one row per damper.
    critical_damping : float
        ``C_crit`` [N s/m] of the vehicle (the critical-damping reference line).
    v_max : float
        Largest strut speed of the curves [m/s].
    vehicle : str
        The vehicle's name.
    source : str
        Where the vehicle came from (its file, or the built-in data).
    """

    curves: pd.DataFrame
    table: list
    critical_damping: float
    v_max: float
    vehicle: str
    source: str

    def summary(self):
        """The content of ``damper_summary.json``."""
        return {"vehicle": self.vehicle, "source": self.source,
                "critical_damping_N_s_m": self.critical_damping, "v_max_m_s": self.v_max,
                "convention": CONVENTION, "dampers": self.table}

    def to_pandas(self):
        """The curves (:attr:`curves`, a copy), units in ``attrs['units']``."""
        frame = self.curves.copy()
        frame.attrs["units"] = {name: "m/s" if name == "velocity_m_s" else "N"
                                for name in frame.columns}
        return frame


CONVENTION = ("velocity = strut deflection rate, + compression; force along the strut, "
              "+ resisting compression (MODEL.md 2)")


def damper_characteristics(vehicle, dampers, v_max=1.0, n_points=401):
    """The curves and numbers of ``rollplane damper``: :func:`damper_curves` and
    :func:`damper_table` of ``dampers`` with the vehicle's critical damping.

    Parameters
    ----------
    vehicle : Vehicle
        Supplies ``C_crit`` (the critical-damping reference line) and its name.
    dampers : sequence of Damper
        E.g. :func:`select_dampers`.
    v_max : float
        Largest strut speed [m/s].
    n_points : int
        Points of the uniform velocity grid.

    Returns
    -------
    DamperCurves
        Written to a folder by :func:`rollplane.writers.write_damper_curves`.
    """
    curves = damper_curves(dampers, v_max, n_points)
    table = damper_table(dampers, vehicle.critical_damping, v_max)
    return DamperCurves(curves, table, vehicle.critical_damping, v_max, vehicle.name,
                        vehicle.source)
