"""The road as a model input (ROADS.md 1-3): a random or measured two-track road in distance.

:class:`RoadInput` holds the model's table (:class:`rollplane.inputs.RoadProfile`, sampled every
``dx`` [m] with the analytic slopes) and what it came from; :func:`road_spec`,
:func:`random_road_input` and :func:`measured_road_input` build one, :func:`as_road_input`
normalises the road argument of the ride functions, :func:`road_spectra` checks a road's PSDs and
coherence against their models.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Real
from pathlib import Path

import numpy as np
import pandas as pd

from .. import roads as roads_mod
from ._common import (DEFAULT_DX_M, DEFAULT_LEAD_IN_M, DEFAULT_LENGTH_M, DEFAULT_SEED, _positive,
                      _vehicle)


@dataclass(frozen=True, eq=False)
class RoadInput:
    """A road ready for the model: the distance table and what it came from.

    Attributes
    ----------
    profile : rollplane.inputs.RoadProfile
        The model's input (elevations and slopes of both tracks against distance).
    length_m : float
        Distance covered from the first to the last sample [m].
    lead_in_m : float
        Fade-in length at the start [m]; measures are taken after it.
    spec : RoadSpec or None
        The random road's specification (None for a measured profile).
    road : RandomRoad or None
        The realisation (None for a measured profile).
    source : str
        Human-readable origin (``"ISO 8608 class C, seed 1"``, ``"profile road.csv"``).
    """

    profile: object
    length_m: float
    lead_in_m: float
    spec: roads_mod.RoadSpec | None = None
    road: roads_mod.RandomRoad | None = None
    source: str = ""

    def duration(self, speed_m_s):
        """Time to drive the whole road at ``speed_m_s`` [m/s] -> [s]."""
        return self.length_m / _positive("speed", speed_m_s)

    def lead_in_s(self, speed_m_s):
        """Time spent on the lead-in at ``speed_m_s`` [m/s] -> [s]."""
        return self.lead_in_m / _positive("speed", speed_m_s)

    def table(self):
        """The profile as a DataFrame ``x_m, z_L_m, z_R_m`` [m] (the model's samples)."""
        x = np.asarray(self.profile.x, dtype=float)
        return pd.DataFrame({"x_m": x, "z_L_m": np.asarray(self.profile.z_left, dtype=float),
                             "z_R_m": np.asarray(self.profile.z_right, dtype=float)})

    def describe(self):
        """Settings of the road for reports (JSON-ready)."""
        out = {"source": self.source, "length_m": self.length_m, "lead_in_m": self.lead_in_m}
        if self.spec is not None:
            spec = self.spec
            coh = spec.coherence_option
            out.update({
                "iso_class": spec.iso_class, "gd_n0_m3": spec.gd_n0_value,
                "waviness": spec.waviness, "band_cycles_per_m": [spec.n_min, spec.n_max],
                "coherence": coh if isinstance(coh, str) else
                {"omega_p_rad_per_m": coh[0], "p": coh[1], "a": coh[2]},
                "track_width_m": spec.track_width_m, "seed": spec.seed,
                "n_harmonics": spec.n_harmonics,
                "sigma_m": math.sqrt(spec.variance()),
            })
        return out


def track_width(vehicle):
    """Wheel track of a vehicle, twice the mean half track [m] (the coherence model's ``b``);
    of a full vehicle, its front axle's (the rear wheels run on the front wheels' tracks,
    FULLCAR.md 5)."""
    vehicle = _vehicle(vehicle)
    if vehicle.model == "full":
        vehicle = vehicle.front
    return 2.0 * float(vehicle.half_track)


def road_spec(road_class=None, *, gd_n0=None, vehicle=None, length_m=DEFAULT_LENGTH_M,
              seed=DEFAULT_SEED, coherence="class", track_width_m=None, **options):
    """A :class:`rollplane.roads.RoadSpec` for a ride run (ROADS.md 1-3).

    Parameters
    ----------
    road_class : str, optional
        ISO 8608 class ``'A'``..``'H'`` (or give ``gd_n0``).
    gd_n0 : float, optional
        ``G_d(n0)`` [m^3] instead of a class.
    vehicle : Vehicle, optional
        Supplies the track width when ``track_width_m`` is not given (default vehicle if None).
    length_m : float
        Road length [m] (default 500).
    seed : int
        Seed of the realisation (default 1).
    coherence : str or tuple
        ``'class'``, a class letter, ``'correlated'``, ``'independent'`` or ``(Omega_p, p, a)``.
    track_width_m : float, optional
        Track width ``b`` [m]; default: the vehicle's wheel track (:func:`track_width`).
    **options
        Other fields of :class:`~rollplane.roads.RoadSpec` (``waviness``, ``n_min``, ``n_max``,
        ``lead_in_m``, ``n_harmonics``).

    Returns
    -------
    RoadSpec
    """
    if track_width_m is None:
        track_width_m = track_width(vehicle)
    return roads_mod.RoadSpec(road_class=road_class, gd_n0=gd_n0, length_m=length_m,
                              seed=seed, coherence=coherence, track_width_m=track_width_m,
                              **options)


def random_road_input(spec, dx=DEFAULT_DX_M):
    """Realise a random road and sample it for the model (ROADS.md 3).

    Parameters
    ----------
    spec : RoadSpec or RandomRoad
        The road (a spec is realised with :func:`rollplane.roads.generate_road`).
    dx : float
        Table spacing [m], > 0 (default 0.05 m; keep it well below the shortest wavelength).

    Returns
    -------
    RoadInput
    """
    if isinstance(spec, roads_mod.RoadSpec):
        road = roads_mod.generate_road(spec)
    elif isinstance(spec, roads_mod.RandomRoad):
        road, spec = spec, spec.spec
    else:
        raise ValueError(f"spec must be a RoadSpec or RandomRoad, got {type(spec).__name__}")
    dx = _positive("dx", dx)
    profile = road.to_input(dx)
    x = np.asarray(profile.x)
    source = "random road"
    if spec is not None:
        source = (f"ISO 8608 class {spec.iso_class} (G_d(n0) = {spec.gd_n0_value * 1e6:g}e-6 "
                  f"m^3), seed {spec.seed}")
    return RoadInput(profile=profile, length_m=float(x[-1] - x[0]), lead_in_m=road.lead_in_m,
                     spec=spec, road=road, source=source)


def measured_road_input(profile, lead_in_m=DEFAULT_LEAD_IN_M, source=None):
    """A measured two-track profile as a model input (ROADS.md 3, "Measured profiles").

    The profile (columns ``x_m, z_L_m, z_R_m``) is faded in over its first ``lead_in_m`` metres
    with the same window as a generated road (:meth:`rollplane.roads.RandomRoad.window`), so the
    run starts from equilibrium on a level road whatever the profile's first elevations; its
    slopes are taken by finite differences. It is resampled to a uniform step if needed (by
    :class:`rollplane.inputs.RoadProfile`).

    Parameters
    ----------
    profile : pandas.DataFrame or str or os.PathLike
        The table, or a CSV file read with :func:`rollplane.roads.read_profile_csv`.
    lead_in_m : float
        Fade-in length [m], >= 0 and shorter than the profile.
    source : str, optional
        Description for reports (default: the file name).

    Returns
    -------
    RoadInput
    """
    from ..inputs import RoadProfile

    if isinstance(profile, pd.DataFrame):
        table = roads_mod.validate_profile_frame(profile, "profile")
        source = source or "measured profile (table)"
    else:
        path = Path(profile)
        table = roads_mod.read_profile_csv(path)
        source = source or f"measured profile {path.name}"
    x = table["x_m"].to_numpy()
    length = float(x[-1] - x[0])
    if isinstance(lead_in_m, bool) or not isinstance(lead_in_m, (Real, np.floating)):
        raise ValueError(f"lead_in_m must be a number of metres >= 0, got {lead_in_m!r}")
    lead_in_m = float(lead_in_m)
    if not (math.isfinite(lead_in_m) and 0.0 <= lead_in_m < length):
        raise ValueError(f"lead_in_m must be >= 0 and shorter than the profile ({length:g} m), "
                         f"got {lead_in_m!r}")
    # the generated roads' window, from its one definition (a road with no harmonics)
    empty = np.zeros(0)
    fade = roads_mod.RandomRoad(left_freq=empty, left_amp=empty, left_phase=empty,
                                right_freq=empty, right_amp=empty, right_phase=empty,
                                lead_in_m=lead_in_m, length_m=length)
    window, _ = fade.window(x - x[0])
    road_profile = RoadProfile(x, window * table["z_L_m"].to_numpy(),
                               window * table["z_R_m"].to_numpy())
    return RoadInput(profile=road_profile, length_m=length, lead_in_m=lead_in_m, source=source)


def as_road_input(road, dx=DEFAULT_DX_M):
    """Normalise the road argument of the ride functions to a :class:`RoadInput`.

    ``road`` is a :class:`RoadInput`, a :class:`~rollplane.roads.RoadSpec` or
    :class:`~rollplane.roads.RandomRoad` (random road), or a measured profile (DataFrame or CSV
    path).
    """
    if isinstance(road, RoadInput):
        return road
    if isinstance(road, (roads_mod.RoadSpec, roads_mod.RandomRoad)):
        return random_road_input(road, dx)
    if isinstance(road, (pd.DataFrame, str, Path)):
        return measured_road_input(road)
    raise ValueError("road must be a RoadSpec, RandomRoad, RoadInput, a profile DataFrame or a "
                     f"CSV path, got {type(road).__name__}")


def road_spectra(road, nperseg=None, coherence_nperseg=None):
    """Welch estimates of a road's track PSDs and left/right coherence, with the models.

    ROADS.md 1-2: each track must show the class PSD and the pair the coherence model. The
    estimates use the samples after the lead-in. A coherence estimate from ``K`` segments is
    biased upward by about ``1/K`` where the true coherence is small, so it uses shorter
    segments (more of them) than the PSD.

    Parameters
    ----------
    road : RoadInput
        The road (the model's table is analysed).
    nperseg : int, optional
        Welch segment length of the PSDs [samples]; default: the power of two nearest a quarter
        of the road after its lead-in (at most 2^16).
    coherence_nperseg : int, optional
        Segment length of the coherence [samples]; default: the power of two nearest a
        sixteenth of the road after its lead-in (at least 64).

    Returns
    -------
    dict
        ``n`` [cycles/m], ``psd_L``, ``psd_R`` [m^3] (one-sided), ``segment_m`` [m];
        ``n_coherence`` [cycles/m], ``coherence`` [-], ``coherence_segments`` (number of
        averaged segments); for a random road also ``psd_model`` [m^3] at ``n`` and
        ``coherence_model`` [-] at ``n_coherence``; ``dx_m`` [m].
    """
    from scipy import signal

    road = as_road_input(road)
    table = road.table()
    x = table["x_m"].to_numpy()
    dx = float(np.mean(np.diff(x)))
    keep = x - x[0] >= road.lead_in_m
    zl = table["z_L_m"].to_numpy()[keep]
    zr = table["z_R_m"].to_numpy()[keep]
    if zl.size < 256:
        raise ValueError("road: fewer than 256 samples after the lead-in; cannot estimate spectra")

    def segment(fraction, given):
        if given is not None:
            if isinstance(given, bool) or not isinstance(given, (int, np.integer)) or given < 16:
                raise ValueError(f"segment lengths must be integers >= 16, got {given!r}")
            return min(int(given), zl.size)
        return min(int(2 ** round(math.log2(max(64, zl.size * fraction)))), 2 ** 16, zl.size)

    nperseg = segment(0.25, nperseg)
    coherence_nperseg = segment(1.0 / 16.0, coherence_nperseg)
    fs = 1.0 / dx
    n, pl = signal.welch(zl, fs=fs, nperseg=nperseg)
    _, pr = signal.welch(zr, fs=fs, nperseg=nperseg)
    if np.array_equal(zl, zr):
        n_coh = np.fft.rfftfreq(coherence_nperseg, dx)
        coh = np.ones_like(n_coh)
    else:
        n_coh, coh = signal.coherence(zl, zr, fs=fs, nperseg=coherence_nperseg)
    out = {"n": n, "psd_L": pl, "psd_R": pr, "segment_m": nperseg * dx, "n_coherence": n_coh,
           "coherence": coh,
           "coherence_segments": int((zl.size - coherence_nperseg) // (coherence_nperseg // 2)) + 1,
           "dx_m": dx}
    if road.spec is not None:
        out["psd_model"] = road.spec.psd(n)
        out["coherence_model"] = road.spec.coherence_at(2.0 * np.pi * n_coh)
        out["band_cycles_per_m"] = (road.spec.n_min, road.spec.n_max)
    return out
