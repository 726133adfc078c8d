"""Tires for the handling model (HANDLING.md 2): the linear tire and the Magic Formula.

* :func:`read_tir` reads a TNO / ADAMS tire property file (PAC2002 / MF 5.2, MF 6.1 / 6.2) into a
  :class:`MagicFormulaTire` (:mod:`.tir_file`); :func:`tire_by_name` opens a file shipped with
  the package (``DEFAULT_TIR`` is the default one).
* :class:`LinearTire`: constant cornering and camber stiffness on a friction circle
  (:mod:`.linear`).
* Both have ``forces(fz=, alpha=, kappa=0.0, gamma=0.0)`` over NumPy arrays (a dict of arrays
  ``fx``, ``fy``, ``mz`` [N, N, N m] and ``clip_flags``) in the TYDEX W-axis convention
  (:mod:`.magic_formula` documents the signs), ``cornering_stiffness(fz, gamma)`` and
  ``parameter_block(side)`` for the compiled kernel (:mod:`.compiled`). The arrays are
  evaluated by the same compiled scalar function the kernel calls.
* :func:`curves` computes the characteristic curves (``rollplane tire``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from ._layout import INDEX, KIND_MF61, MF_COEFFICIENTS, MF_GENERAL, MF_SCALING, N_TIRE_BLOCK
from .linear import LinearTire
from .tir_file import TireFileError, read_tir_data

__all__ = ["read_tir", "LinearTire", "MagicFormulaTire", "TireFileError", "DEFAULT_TIR",
           "DEFAULT_TIRE_NAME", "tire_by_name", "packaged_tires", "curves", "TireCurves"]

DEFAULT_TIRE_NAME = "rollplane_205_55R16"
_DATA = Path(str(resources.files("rollplane") / "data" / "tires"))
DEFAULT_TIR = _DATA / f"{DEFAULT_TIRE_NAME}.tir"


@dataclass(frozen=True, eq=False)     # compared and hashed by identity (it holds dicts)
class MagicFormulaTire:
    """A Magic Formula tire read from a .tir file (use :func:`read_tir`).

    Attributes
    ----------
    name : str
        The file's stem.
    path : Path
        The file.
    format : str
        "PAC2002" (PAC2002 / MF 5.2) or "MF6.1" (MF 6.1 / 6.2).
    tyreside : str
        "left" or "right": the side the tire was measured on (TYRESIDE).
    coefficients : dict
        Every block value by its .tir key, SI (defaults applied, see :mod:`.tir_file`); for
        MF 6.1 ``PRESSURE`` [Pa] is the inflation pressure used.
    values : dict
        Every key of the file (SI where dimensional), for reference.
    """

    name: str
    path: Path
    format: str
    kind: int
    tyreside: str
    coefficients: dict = field(repr=False)
    values: dict = field(repr=False)

    @property
    def fnomin(self):
        """Nominal load FNOMIN [N]."""
        return self.coefficients["FNOMIN"]

    @property
    def unloaded_radius(self):
        """UNLOADED_RADIUS [m]."""
        return self.coefficients["UNLOADED_RADIUS"]

    @property
    def pressure(self):
        """Inflation pressure [Pa] of an MF 6.1 tire (None for PAC2002, which has no pressure)."""
        return self.coefficients["PRESSURE"] if self.kind == KIND_MF61 else None

    def with_pressure(self, pressure):
        """The same MF 6.1 tire at inflation pressure ``pressure`` [Pa] (> 0)."""
        if self.kind != KIND_MF61:
            raise ValueError(f"pressure: {self.name} is a {self.format} tire, which has no "
                             "pressure terms")
        pressure = float(pressure)
        if not pressure > 0.0:
            raise ValueError(f"pressure: must be > 0 Pa, got {pressure!r}")
        coefficients = dict(self.coefficients, PRESSURE=pressure)
        return MagicFormulaTire(self.name, self.path, self.format, self.kind, self.tyreside,
                                coefficients, self.values)

    def with_scaling(self, factors):
        """The same tire with scaling factors replaced: ``{key: value}`` of the .tir file's
        ``L*`` keys (:data:`MF_SCALING`, e.g. ``LMUY``), each a finite number >= 0 [-].
        ValueError naming an unknown key or a bad value."""
        for key, value in factors.items():
            if key not in MF_SCALING:
                raise ValueError(f"{key!r} is not a scaling factor of the .tir file "
                                 f"({', '.join(MF_SCALING)})")
            if isinstance(value, bool) or not isinstance(value, (int, float)) \
                    or not math.isfinite(value) or value < 0:
                raise ValueError(f"{key}: must be a number >= 0, got {value!r}")
        coefficients = dict(self.coefficients, **{k: float(v) for k, v in factors.items()})
        return MagicFormulaTire(self.name, self.path, self.format, self.kind, self.tyreside,
                                coefficients, self.values)

    def parameter_block(self, side):
        """The compiled parameter block (:mod:`.compiled`) of this tire mounted on ``side``
        ("left"/"right"): mirrored (``TB_MIRROR`` = 1) when that is not the file's TYRESIDE."""
        from .compiled import check_side

        check_side(side)
        block = np.zeros(N_TIRE_BLOCK)
        block[INDEX["KIND"]] = self.kind
        block[INDEX["MIRROR"]] = 0.0 if side == self.tyreside else 1.0
        for key in MF_GENERAL + MF_SCALING + MF_COEFFICIENTS:
            block[INDEX[key]] = self.coefficients[key]
        return block

    def forces(self, fz, alpha, kappa=0.0, gamma=0.0, vx=None, side=None):
        """Combined-slip forces over NumPy arrays (broadcast), TYDEX W-axis.

        Parameters
        ----------
        fz : array_like
            Vertical load [N].
        alpha : array_like
            Slip angle [rad] (``tan(alpha) = V_sy / |V_x|``).
        kappa : array_like
            Longitudinal slip [-].
        gamma : array_like
            Inclination [rad] (top leaning to -y positive).
        vx : array_like, optional
            Forward speed [m/s] of ``cos'(alpha)`` (Pacejka 4.E6); None: the limit of speed.
        side : str, optional
            "left"/"right" mounting side (default: the file's TYRESIDE, i.e. no mirroring).

        Returns
        -------
        dict of ndarray
            ``fx``, ``fy`` [N], ``mz`` [N m], ``clip_flags`` (bits: 1 F_z, 2 alpha, 4 gamma,
            8 kappa clipped to the file's ranges).
        """
        from .compiled import evaluate_block

        return evaluate_block(self.parameter_block(side or self.tyreside), fz, alpha, kappa,
                              gamma, vx)

    def cornering_stiffness(self, fz, gamma=0.0, side=None):
        """``dFy/dalpha`` [N/rad] at ``alpha = 0``, ``kappa = 0`` (arrays broadcast; negative for
        a typical file)."""
        from .compiled import stiffness_block

        return stiffness_block(self.parameter_block(side or self.tyreside), fz, gamma)


def read_tir(path, pressure=None):
    """Read a tire property file (.tir) into a :class:`MagicFormulaTire`.

    Parameters
    ----------
    path : str or Path
        The file (PAC2002 / MF 5.2 or MF 6.1 / 6.2, :mod:`.tir_file`).
    pressure : float, optional
        Inflation pressure [Pa] of an MF 6.1 tire (default: the file's INFLPRES, else NOMPRES).

    Raises
    ------
    TireFileError
        A missing file, an unknown format (FITTYP), a missing coefficient the formula needs:
        one line naming the file and the key.
    """
    path = Path(path)
    data = read_tir_data(path)
    tire = MagicFormulaTire(path.stem, path, data["format"], data["kind"], data["tyreside"],
                            data["coefficients"], data["values"])
    return tire if pressure is None else tire.with_pressure(pressure)


def packaged_tires():
    """Names of the tire files shipped with the package."""
    return sorted(p.stem for p in _DATA.glob("*.tir"))


def tire_by_name(name):
    """A tire file shipped with the package, by name (e.g. ``"rollplane_205_55R16"``)."""
    path = _DATA / f"{name}.tir"
    if not path.is_file():
        raise TireFileError(f"tire: no packaged tire named {name!r} (packaged: "
                            f"{', '.join(packaged_tires())})")
    return read_tir(path)


def __getattr__(name):   # the study (pandas) only when asked for
    if name in ("curves", "TireCurves"):
        from . import study

        return getattr(study, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
