"""Ride on random roads: the vehicle over ISO 8608 roughness, judged by ROADS.md 4-5 (ROADS.md 6).

Two ways to the same answer (ROADS.md 6):

* **time domain** (:func:`time_domain_measures`): the nonlinear model (any damper, either preset)
  driven at constant speed over a realisation of the road (:func:`rollplane.roads.generate_road`,
  or a measured profile), then the measures of :mod:`rollplane.measures` after the lead-in;
* **frequency domain** (:func:`frequency_domain_measures`): the model linearised about the static
  equilibrium (:mod:`rollplane.linear`, asymmetric dampers replaced by their energy-equivalent
  linear coefficient), ``S_out(f) = H(f) S_road(f) H(f)^*`` with the 2x2 road cross-spectral
  matrix of :func:`rollplane.roads.road_cross_spectrum`, RMS values by integration over
  frequency, weighted ones with ``|W(f)|^2`` (:func:`rollplane.comfort.weighted_rms_from_psd`).
  It is exact for the linear damper in the limit of small motions and a long road, and orders of
  magnitude faster.

The road enters the model as a table in *distance* (:class:`rollplane.inputs.RoadProfile`,
sampled every ``dx`` with the analytic slopes): the same table serves every speed, so a sweep over
speed and damper is one batch per road (:func:`ride_map`).

The full vehicle (FULLCAR.md 5-6) runs both ways: its front wheels on the road's two tracks, the
rear wheels on the same tracks ``L / V`` later; the seat is a body point at any station, and the
measures gain the longitudinal and pitch axes and run over four wheels
(:mod:`rollplane.measures`). In the frequency domain the four wheel inputs have the 4x4
cross-spectral matrix ``S_4 = E S_2 E^H`` of the two tracks, ``E = [[1, 0], [0, 1], [d, 0],
[0, d]]`` (FL, FR, RL, RR from left, right) with ``d = exp(-j omega L / V)``, so
``H_4 S_4 H_4^H = (H_4 E) S_2 (H_4 E)^H``: the output's response to each *track* (the front
wheel's and, ``L / V`` later, the rear wheel's, :meth:`rollplane.linear.LinearModel.transfer`
with the track's excitation and the speed) goes through the same 2x2 formula as the half-car's
(:func:`road_transfers`, :func:`output_psd`).

Conventions are those of :mod:`rollplane.roads` (one-sided PSD ``G_d(n)`` in spatial frequency
``n`` [cycles/m]; temporal one-sided PSD ``S(f) = G_d(f/V)/V`` [m^2/Hz]) and of MODEL.md (SI, y
right, z up, roll right side down, strut deflection positive in compression).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from numbers import Real
from pathlib import Path

import numpy as np
import pandas as pd

from . import comfort, measures
from . import roads as roads_mod

__all__ = [
    "DEFAULT_LENGTH_M",
    "DEFAULT_SEED",
    "DEFAULT_DX_M",
    "DEFAULT_LEAD_IN_M",
    "STUDY_DAMPERS",
    "METHODS",
    "SUMMARY_KEYS",
    "FULL_SUMMARY_KEYS",
    "MAP_MEASURES",
    "RoadInput",
    "track_width",
    "road_spec",
    "random_road_input",
    "measured_road_input",
    "as_road_input",
    "road_spectra",
    "simulate_ride",
    "time_domain_measures",
    "weighted_spectra",
    "ride_timeseries",
    "LINEAR_OUTPUTS",
    "FULL_LINEAR_OUTPUTS",
    "linear_outputs",
    "road_transfers",
    "combined_transfer",
    "output_psd",
    "gaussian_peak_factor",
    "frequency_domain_measures",
    "RideAnalysis",
    "ride_analysis",
    "ride_measures",
    "ride_map",
]

#: Default road length [m] of a ride run (ROADS.md does not fix one).
DEFAULT_LENGTH_M = 500.0
#: Default seed of the road realisation.
DEFAULT_SEED = 1
#: Spacing of the road table the model interpolates [m]: 17 samples per shortest wavelength of
#: the default band (1/2.83 m), with the analytic slopes (cubic Hermite).
DEFAULT_DX_M = 0.05
#: Fade-in length applied to a measured profile [m] (that of a generated road, ROADS.md 3).
DEFAULT_LEAD_IN_M = 10.0
#: The three dampers compared throughout (STUDIES.md).
STUDY_DAMPERS = ("linear", "bilinear_0.2_2", "bilinear_0.1_5")
#: The ways to the answer (ROADS.md 6).
METHODS = ("time", "frequency", "both")

#: The headline measures written to ride.json (and mapped by :func:`ride_map`).
SUMMARY_KEYS = (
    "a_w_vertical_m_s2", "a_w_lateral_m_s2", "a_w_roll_rad_s2", "a_w_total_m_s2",
    "vdv_vertical_m_s1_75", "crest_factor_vertical", "dlc_L", "dlc_R", "liftoff_fraction_L",
    "liftoff_fraction_R", "travel_rms_m", "travel_max_m", "camber_rms_L_deg", "camber_rms_R_deg",
    "roll_rms_deg", "nlt_rms", "comfort_reaction",
)
#: The headline measures of a full vehicle (FULLCAR.md 6 names: per corner FL, FR, RL, RR).
FULL_SUMMARY_KEYS = (
    "a_w_vertical_m_s2", "a_w_lateral_m_s2", "a_w_longitudinal_m_s2", "a_w_roll_rad_s2",
    "a_w_pitch_rad_s2", "a_w_total_m_s2", "vdv_vertical_m_s1_75", "crest_factor_vertical",
) + tuple(f"{m}_{c}" for m in ("dlc", "liftoff_fraction") for c in ("FL", "FR", "RL", "RR")) + (
    "travel_rms_m", "travel_max_m",
) + tuple(f"camber_rms_{c}_deg" for c in ("FL", "FR", "RL", "RR")) + (
    "roll_rms_deg", "pitch_rms_deg", "nlt_rms_front", "nlt_rms_rear", "llt_rms",
    "comfort_reaction",
)
#: The numeric measures a ride map plots: key -> (label, unit).
MAP_MEASURES = {
    "a_w_vertical_m_s2": ("weighted vertical acceleration a_w (Wk)", "m/s^2"),
    "a_w_lateral_m_s2": ("weighted lateral specific force a_w (Wd)", "m/s^2"),
    "a_w_roll_rad_s2": ("weighted roll acceleration a_w (We)", "rad/s^2"),
    "a_w_total_m_s2": ("vector total a_v", "m/s^2"),
    "vdv_vertical_m_s1_75": ("vertical VDV", "m/s^1.75"),
    "dlc_R": ("dynamic load coefficient, right wheel", "-"),
    "liftoff_fraction_R": ("lift-off fraction of time, right wheel", "-"),
    "travel_rms_m": ("strut travel RMS", "m"),
    "travel_max_m": ("strut travel maximum", "m"),
    "camber_rms_R_deg": ("camber RMS, right wheel", "deg"),
    "roll_rms_deg": ("roll angle RMS", "deg"),
    "nlt_rms": ("normalized load transfer RMS", "-"),
    # full vehicle (FULLCAR.md 6)
    "a_w_pitch_rad_s2": ("weighted pitch acceleration a_w (We)", "rad/s^2"),
    "dlc_FR": ("dynamic load coefficient, front-right wheel", "-"),
    "dlc_RR": ("dynamic load coefficient, rear-right wheel", "-"),
    "camber_rms_FR_deg": ("camber RMS, front-right wheel", "deg"),
    "pitch_rms_deg": ("pitch angle RMS", "deg"),
}

# memory budget of one parallel batch of series [bytes]
_BATCH_BYTES = 160 * 2 ** 20


# --------------------------------------------------------------------------------------------
# validation helpers
# --------------------------------------------------------------------------------------------

def _positive(name, value):
    if isinstance(value, bool) or not isinstance(value, (Real, np.floating, np.integer)):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    value = float(value)
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return value


def _vehicle(vehicle):
    from .vehicle import FullVehicle, Vehicle, load_vehicle

    if vehicle is None:
        return load_vehicle()
    if not isinstance(vehicle, (Vehicle, FullVehicle)):
        raise ValueError(f"vehicle must be a Vehicle (see rollplane.load_vehicle), "
                         f"got {type(vehicle).__name__}")
    return vehicle


def _method(method):
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    return method


def _statics(vehicle):
    from .models import model_of

    return model_of(vehicle).static_equilibrium(vehicle)


def _damper_name(vehicle):
    from .models import model_of

    return model_of(vehicle).damper_names(vehicle)


# --------------------------------------------------------------------------------------------
# the road as a model input
# --------------------------------------------------------------------------------------------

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
    from .inputs import RoadProfile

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


# --------------------------------------------------------------------------------------------
# time domain
# --------------------------------------------------------------------------------------------

def simulate_ride(vehicle, road, speed, *, damper=None, zeta_c=None, rho=None, preset="exact",
                  dx=DEFAULT_DX_M, **solver_options):
    """Drive the nonlinear model over a road at constant speed (ROADS.md 3, 6 "time domain").

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle or None
        The vehicle (default: the built-in one).
    road : RoadInput, RoadSpec, RandomRoad, DataFrame or path
        The road (see :func:`as_road_input`).
    speed : float
        Forward speed ``V`` [m/s], > 0; the run lasts ``length / V``.
    damper, zeta_c, rho
        Damper selection as in :func:`rollplane.simulate`.
    preset : {"exact", "paper"}
        Model preset (MODEL.md 5).
    dx : float
        Road table spacing [m] when ``road`` is a spec.
    **solver_options
        ``output_rate`` [Hz], ``rtol``, ``atol``, ``max_step`` [s], ``tire_damping``.

    Returns
    -------
    SimulationResult
    """
    from .solve import simulate

    road = as_road_input(road, dx)
    speed = _positive("speed", speed)
    return simulate(_vehicle(vehicle), preset=preset, input="road", road=road.profile,
                    speed=speed, duration=road.duration(speed), damper=damper, zeta_c=zeta_c,
                    rho=rho, **solver_options)


def time_domain_measures(result, vehicle, road, speed, *, seat_offset=None,
                         travel_limit_m=None, statics=None):
    """The measures of ROADS.md 4-5 of one ride run, after the road's lead-in.

    Parameters
    ----------
    result : SimulationResult
        A completed run over ``road`` at ``speed``.
    vehicle : Vehicle or FullVehicle
        Its vehicle.
    road : RoadInput
        Its road (the lead-in length).
    speed : float
        Its speed [m/s].
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) of the seat from
        the default seat, the centreline at G's height at the CG station (default none).
    travel_limit_m : float, optional
        Available strut travel from static (bump-stop clearance) [m].
    statics : StaticEquilibrium, optional
        Precomputed statics.

    Returns
    -------
    dict
        :func:`rollplane.measures.run_measures`.
    """
    road = as_road_input(road)
    return measures.run_measures(result, vehicle, road.lead_in_s(speed), seat_offset=seat_offset,
                                 travel_limit_m=travel_limit_m, statics=statics)


def _welch_segment(count, fs):
    """Welch segment: the power of two nearest 8 s, at most a quarter of the record."""
    target = min(8.0 * fs, count / 4.0)
    return int(max(64, 2 ** round(math.log2(max(64.0, target)))))


def weighted_spectra(result, vehicle, lead_in_s, seat_offset=None):
    """Welch PSDs of the weighted seat signals of a run (after the lead-in).

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle or FullVehicle
        Its vehicle.
    lead_in_s : float
        Time discarded at the start [s].
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) of the seat from
        the default seat, the centreline at G's height at the CG station (default none).

    Returns
    -------
    dict
        ``f`` [Hz] and, per axis ``vertical``, ``lateral`` [(m/s^2)^2/Hz] and ``roll``
        [(rad/s^2)^2/Hz] (full vehicle: also ``longitudinal``, ``pitch``), the one-sided PSD of
        the frequency-weighted signal.
    """
    from scipy import signal

    fs = measures.sample_rate(result)
    mask = measures.lead_in_mask(result, lead_in_s)
    seat = measures.seat_accelerations(result, vehicle, seat_offset)
    out = {}
    for axis, (weighting, _) in measures.seat_axes(vehicle).items():
        a_w = comfort.weight_signal(weighting, seat[axis], fs)[mask]
        f, psd = signal.welch(a_w, fs=fs, nperseg=_welch_segment(a_w.size, fs))
        out["f"] = f
        out[axis] = psd
    return out


def ride_timeseries(result, vehicle, seat_offset=None, statics=None):
    """The run's signals plus the seat's ride signals, as one table.

    Adds to :meth:`SimulationResult.to_pandas` the seat point's vertical acceleration
    ``seat_z_ddot`` [m/s^2], its lateral specific force ``seat_f_y`` [m/s^2], the weighted
    signals ``a_w_vertical`` (Wk), ``a_w_lateral`` (Wd) [m/s^2], ``a_w_roll`` (We) [rad/s^2], and
    the strut travel from static ``travel_L``, ``travel_R`` [m]. The full vehicle adds the
    longitudinal specific force ``seat_f_x`` and ``a_w_longitudinal`` (Wd) [m/s^2], ``a_w_pitch``
    (We) [rad/s^2], and its travel columns are ``travel_FL`` ... ``travel_RR``.

    Parameters
    ----------
    result : SimulationResult
        A completed run.
    vehicle : Vehicle or FullVehicle
        Its vehicle.
    seat_offset : tuple of float, optional
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) from the default seat.
    statics : StaticEquilibrium or tuple of them, optional
        Precomputed statics.

    Returns
    -------
    pandas.DataFrame
        Units in ``frame.attrs['units']``.
    """
    fs = measures.sample_rate(result)
    seat = measures.seat_accelerations(result, vehicle, seat_offset)
    frame = result.to_pandas()
    extra = {"seat_z_ddot": (seat["vertical"], "m/s^2"), "seat_f_y": (seat["lateral"], "m/s^2")}
    if "longitudinal" in seat:
        extra["seat_f_x"] = (seat["longitudinal"], "m/s^2")
    for axis, (weighting, unit) in measures.seat_axes(vehicle).items():
        extra[f"a_w_{axis}"] = (comfort.weight_signal(weighting, seat[axis], fs), f"{unit}/s^2")
    for c, _, static_dl, _ in measures.wheel_statics(vehicle, statics):
        extra[f"travel_{c}"] = (result[f"dl_{c}"] - static_dl, "m")
    units = dict(frame.attrs["units"])
    for name, (values, unit) in extra.items():
        frame[name] = values
        units[name] = unit
    frame.attrs["units"] = units
    return frame


# --------------------------------------------------------------------------------------------
# frequency domain
# --------------------------------------------------------------------------------------------

#: Outputs of the linear model used by the frequency-domain path (MODEL.md 8 columns; ``nlt`` is
#: the signed load transfer of :mod:`rollplane.linear`, whose RMS equals that of the magnitude).
LINEAR_OUTPUTS = ("z_s_ddot", "phi_s_ddot", "phi_s", "F_tL", "F_tR", "dl_L", "dl_R",
                  "camber_L_deg", "camber_R_deg", "roll_deg", "nlt")
#: The full vehicle's (FULLCAR.md 6 columns; ``nlt_front``, ``nlt_rear`` signed, ``llt`` is the
#: longitudinal load transfer less its static value).
FULL_LINEAR_OUTPUTS = (
    ("z_s_ddot", "theta_s_ddot", "phi_s_ddot", "theta_s", "phi_s")
    + tuple(f"F_t{c}" for c in ("FL", "FR", "RL", "RR"))
    + tuple(f"dl_{c}" for c in ("FL", "FR", "RL", "RR"))
    + tuple(f"camber_{c}_deg" for c in ("FL", "FR", "RL", "RR"))
    + ("roll_deg", "pitch_deg", "nlt_front", "nlt_rear", "llt"))
#: Frequency points per decade of the frequency-domain integration (log spaced over the road's
#: temporal band). On the default vehicle the weighted RMS values change by < 1e-5 between 200
#: and 4000 points per decade.
DEFAULT_POINTS_PER_DECADE = 500


def linear_outputs(vehicle):
    """The linear model's outputs the frequency domain uses: :data:`LINEAR_OUTPUTS` (half-car)
    or :data:`FULL_LINEAR_OUTPUTS` (full vehicle)."""
    return FULL_LINEAR_OUTPUTS if getattr(vehicle, "model", "half") == "full" else LINEAR_OUTPUTS


def road_transfers(linear_model, frequencies, speed=None):
    """Responses of the linear model's outputs to the left and right road tracks.

    Parameters
    ----------
    linear_model : rollplane.linear.LinearModel
        The linear model.
    frequencies : array_like
        Frequencies [Hz], >= 0.
    speed : float, optional
        Forward speed [m/s]; required for a full vehicle (its rear wheels meet the front wheels'
        tracks ``L / V`` later), not for the half-car.

    Returns
    -------
    h_left, h_right : ndarray (n_f, n_outputs), complex
        Output per metre of road on the left / right track (the road rate ``j omega z_0``
        included, :meth:`rollplane.linear.LinearModel.transfer`); on the full vehicle
        ``H_front + H_rear exp(-j omega L / V)`` of that track's two wheels.
    """
    f = np.asarray(frequencies, dtype=float)
    if linear_model.model == "half":
        if speed is not None:
            raise ValueError("speed applies to a full vehicle's wheelbase delay; the half-car "
                             "has one axle")
        return linear_model.transfer(f, "left"), linear_model.transfer(f, "right")
    if speed is None:
        raise ValueError("speed: the full vehicle's road transfers need the forward speed [m/s] "
                         "(the wheelbase delay L / V)")
    speed = _positive("speed", speed)
    return (linear_model.transfer(f, "left", speed=speed),
            linear_model.transfer(f, "right", speed=speed))


def combined_transfer(linear_model, transfers, coefficients):
    """Responses of a linear combination ``sum_k c_k y_k`` of outputs to each road.

    Parameters
    ----------
    linear_model : rollplane.linear.LinearModel
        The linear model (its output names).
    transfers : tuple of ndarray
        ``(h_left, h_right)`` from :func:`road_transfers`.
    coefficients : dict
        Output name -> coefficient (e.g. :func:`rollplane.measures.linear_seat_coefficients`).

    Returns
    -------
    g_left, g_right : ndarray (n_f,), complex
    """
    rows = {name: linear_model.output_index(name) for name in coefficients}
    return tuple(sum(c * h[:, rows[name]] for name, c in coefficients.items())
                 for h in transfers)


def output_psd(spec, speed, frequencies, g_left, g_right):
    """One-sided auto-spectrum of an output under a two-track random road (ROADS.md 6).

    ``S_out(f) = H(f) S_road(f) H(f)^*`` with ``H = [H_L, H_R]`` (1 x 2) and ``S_road`` the 2x2
    cross-spectral matrix of :func:`rollplane.roads.road_cross_spectrum`:
    ``S = |H_L|^2 S_LL + |H_R|^2 S_RR + 2 Re(H_L S_LR H_R^*)``.

    Parameters
    ----------
    spec : RoadSpec
        The road.
    speed : float
        Forward speed [m/s].
    frequencies : array_like
        Frequencies [Hz], >= 0.
    g_left, g_right : array_like (n_f,) or (n_f, n_outputs), complex
        The output's responses to the left and right road [unit/m].

    Returns
    -------
    ndarray
        One-sided PSD [unit^2/Hz], the shape of ``g_left``.
    """
    f = np.asarray(frequencies, dtype=float)
    road = roads_mod.road_cross_spectrum(spec, f, speed)
    g_left = np.asarray(g_left)
    g_right = np.asarray(g_right)
    shape = (-1,) + (1,) * (g_left.ndim - 1)
    s_ll, s_rr, s_lr = (road[:, i, j].reshape(shape) for i, j in ((0, 0), (1, 1), (0, 1)))
    psd = (np.abs(g_left) ** 2 * s_ll + np.abs(g_right) ** 2 * s_rr
           + 2.0 * np.real(g_left * s_lr * np.conj(g_right)))
    return np.maximum(psd, 0.0)  # rounding only: the matrix is positive semi-definite


def gaussian_peak_factor(f, psd, duration_s):
    """Expected largest ``|x| / sigma`` of a stationary Gaussian process over a duration.

    Davenport (1964): with ``nu`` the rate of the maxima counted (here the zero up-crossing rate
    ``nu_0 = sqrt(m2/m0)`` twice over, for the peaks of both signs of ``|x|``) and
    ``k = sqrt(2 ln(nu T))``, the expected largest peak is ``(k + 0.5772 / k) sigma``. Used as the
    frequency-domain estimate of a crest factor and of the maximum travel.

    Parameters
    ----------
    f : array_like
        Frequencies [Hz], increasing.
    psd : array_like
        One-sided PSD of ``x`` [unit^2/Hz].
    duration_s : float
        Duration ``T`` [s], > 0.

    Returns
    -------
    float or None
        The peak factor [-]; None for a zero spectrum.
    """
    from scipy.integrate import trapezoid

    f = np.asarray(f, dtype=float)
    psd = np.asarray(psd, dtype=float)
    m0 = float(trapezoid(psd, f))
    if not m0 > 0.0:
        return None
    m2 = float(trapezoid(f * f * psd, f))
    count = 2.0 * math.sqrt(m2 / m0) * _positive("duration_s", duration_s)
    if count <= math.e:
        return 1.0  # fewer than ~3 peaks: the asymptotic formula does not apply; ~ one sigma
    k = math.sqrt(2.0 * math.log(count))
    return k + 0.5772 / k


def _gaussian_exceedance(level, sigma):
    """Fraction of time a zero-mean Gaussian of standard deviation ``sigma`` has ``x > level``."""
    if sigma <= 0.0:
        return 0.0
    return 0.5 * math.erfc(level / (sigma * math.sqrt(2.0)))


def frequency_domain_measures(vehicle, road, speed, *, preset="exact", seat_offset=None,
                              travel_limit_m=None, statics=None,
                              points_per_decade=DEFAULT_POINTS_PER_DECADE):
    """The measures of ROADS.md 4-5 by the frequency-domain route (ROADS.md 6).

    The model is linearised about the static equilibrium (:func:`rollplane.linear.linearize`,
    each strut damper replaced by its energy-equivalent linear damper); the output spectra under
    the road's 2x2 cross-spectral matrix (:func:`output_psd`) are integrated over the road's
    temporal band ``V n_min .. V n_max`` (nothing outside it), weighted with ``|W(f)|^2`` for the
    ISO 2631-1 measures.

    What has no exact frequency-domain counterpart is estimated for a Gaussian response of the
    run's evaluated duration ``T = (length - lead-in) / V``: the VDV by the standard's estimated
    VDV ``1.4 a_w T^(1/4)``, crest factor and maximum travel by :func:`gaussian_peak_factor`,
    the lift-off fraction as the probability that the linear tire force is negative
    (``P(F_t,static + dF < 0)``), the travel exceedance as ``P(|travel| > limit)``; MTVV is None.
    All RMS values are about the static position (the linear model has no mean offset: the
    jacking of an asymmetric damper appears only in the time domain).

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle
        The vehicle with its damper (a full vehicle: the rear wheels on the front wheels' tracks
        ``L / V`` later, :func:`road_transfers`; the measures with its names, FULLCAR.md 6).
    road : RoadInput or RoadSpec
        A random road (its spectrum).
    speed : float
        Forward speed [m/s], > 0.
    preset : {"exact", "paper"}
        Model preset of the linearisation.
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) of the seat from
        the default seat, the centreline at G's height at the CG station (default none).
    travel_limit_m : float, optional
        Available strut travel from static [m].
    statics : StaticEquilibrium or tuple of them, optional
        Precomputed statics (static tire loads).
    points_per_decade : int
        Integration points per decade of frequency.

    Returns
    -------
    dict
        The keys of :func:`rollplane.measures.run_measures` (those that apply).
    """
    return _frequency_domain(vehicle, road, speed, preset=preset, seat_offset=seat_offset,
                             travel_limit_m=travel_limit_m, statics=statics,
                             points_per_decade=points_per_decade)["measures"]


def _frequency_domain(vehicle, road, speed, *, preset="exact", seat_offset=None,
                      travel_limit_m=None, statics=None,
                      points_per_decade=DEFAULT_POINTS_PER_DECADE):
    """:func:`frequency_domain_measures` with the spectra and the linear model's settings."""
    from scipy.integrate import trapezoid

    from . import linear

    if isinstance(road, roads_mod.RoadSpec):
        spec, lead_in_m, length_m = road, road.lead_in_m, road.length_m
    else:
        road = as_road_input(road)
        if road.spec is None:
            raise ValueError("road: the frequency domain needs a random road's spectrum (a "
                             "class or G_d(n0)), not a measured profile")
        spec, lead_in_m, length_m = road.spec, road.lead_in_m, road.length_m
    speed = _positive("speed", speed)
    if (isinstance(points_per_decade, bool) or not isinstance(points_per_decade, int)
            or points_per_decade < 50):
        raise ValueError(f"points_per_decade must be an integer >= 50, got {points_per_decade!r}")
    full = vehicle.model == "full"
    statics = statics or _statics(vehicle)
    model = linear.linearize(vehicle, preset=preset, outputs=linear_outputs(vehicle))
    f_lo, f_hi = speed * spec.n_min, speed * spec.n_max
    count = max(2, int(math.ceil(points_per_decade * math.log10(f_hi / f_lo))) + 1)
    f = np.geomspace(f_lo, f_hi, count)
    f[0], f[-1] = f_lo, f_hi
    transfers = road_transfers(model, f, speed if full else None)
    all_psd = output_psd(spec, speed, f, *transfers)
    spectra = {name: all_psd[:, i] for i, name in enumerate(model.output_names)}
    seat = measures.linear_seat_coefficients(vehicle, seat_offset, exact=preset == "exact")
    duration = (length_m - lead_in_m) / speed

    def sigma(psd):
        return float(math.sqrt(max(0.0, trapezoid(psd, f))))

    out = {}
    weighted = {"f": f}
    for axis, (weighting, unit) in measures.seat_axes(vehicle).items():
        psd = output_psd(spec, speed, f, *combined_transfer(model, transfers, seat[axis]))
        a_w = comfort.weighted_rms_from_psd(f, psd, weighting)
        w_psd = comfort.weighting_magnitude(weighting, f) ** 2 * psd
        weighted[axis] = w_psd
        out[f"a_w_{axis}_{unit}_s2"] = a_w
        out[f"mtvv_{axis}_{unit}_s2"] = None
        out[f"vdv_{axis}_{unit}_s1_75"] = comfort.estimated_vdv(a_w, duration)
        out[f"crest_factor_{axis}"] = gaussian_peak_factor(f, w_psd, duration)
    out["a_w_total_m_s2"] = comfort.vector_total(out.get("a_w_longitudinal_m_s2", 0.0),
                                                 out["a_w_lateral_m_s2"],
                                                 out["a_w_vertical_m_s2"],
                                                 kx=measures.VECTOR_FACTORS["lateral"],
                                                 ky=measures.VECTOR_FACTORS["lateral"],
                                                 kz=measures.VECTOR_FACTORS["vertical"])
    out["comfort_reaction"] = comfort.comfort_reaction(out["a_w_total_m_s2"])
    out["evaluated_duration_s"] = duration
    wheels = [c for c, _, _, _ in measures.wheel_statics(vehicle, statics)]
    for c, static, _, _ in measures.wheel_statics(vehicle, statics):
        dlc = sigma(spectra[f"F_t{c}"]) / static
        out[f"dlc_{c}"] = dlc
        out[f"liftoff_fraction_{c}"] = _gaussian_exceedance(1.0, dlc)
        out[f"static_tire_load_{c}_N"] = static
    peaks = {}
    for c in wheels:
        psd = spectra[f"dl_{c}"]
        rms_value = sigma(psd)
        factor = gaussian_peak_factor(f, psd, duration) or 0.0
        peaks[c] = factor * rms_value
        out[f"travel_rms_{c}_m"] = rms_value
        out[f"travel_max_{c}_m"] = peaks[c]
        # a zero-mean Gaussian: the expected extremes of either sign are equal
        out[f"travel_compression_max_{c}_m"] = peaks[c]
        out[f"travel_rebound_max_{c}_m"] = peaks[c]
    out["travel_rms_m"] = max(out[f"travel_rms_{c}_m"] for c in wheels)
    out["travel_max_m"] = max(peaks.values())
    if travel_limit_m is not None:
        limit = _positive("travel_limit_m", travel_limit_m)
        out["travel_limit_m"] = limit
        out["travel_max_over_limit"] = out["travel_max_m"] / limit
        for c in wheels:
            out[f"travel_exceedance_fraction_{c}"] = 2.0 * _gaussian_exceedance(
                limit, out[f"travel_rms_{c}_m"])
    for c in wheels:
        out[f"camber_rms_{c}_deg"] = sigma(spectra[f"camber_{c}_deg"])
    out["roll_rms_deg"] = sigma(spectra["roll_deg"])
    if full:
        out["pitch_rms_deg"] = sigma(spectra["pitch_deg"])
        out["nlt_rms_front"] = sigma(spectra["nlt_front"])
        out["nlt_rms_rear"] = sigma(spectra["nlt_rear"])
        out["llt_rms"] = sigma(spectra["llt"])
    else:
        out["nlt_rms"] = sigma(spectra["nlt"])
    settings = {"dampers": model.dampers, "preset": model.preset,
                "frequency_band_Hz": [f_lo, f_hi], "frequency_points": int(f.size),
                "fd_error_relative": model.fd_error}
    if full:
        settings["wheelbase_delay_s"] = model.delay(speed)
    return {"measures": out, "spectra": weighted, "settings": settings, "model": model}


# --------------------------------------------------------------------------------------------
# one ride: both methods
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class RideAnalysis:
    """One ride analysis: the measures by method, the run, the spectra, the settings.

    Attributes
    ----------
    measures : dict
        ``method -> dict of measures`` for the methods run (``"time"``, ``"frequency"``).
    settings : dict
        Vehicle, damper, preset, speed, road, seat point, travel limit (JSON-ready).
    result : SimulationResult or None
        The time-domain run.
    road : RoadInput
        The road.
    spectra : dict
        ``"time"``: :func:`weighted_spectra` of the run; ``"frequency"``: the weighted PSDs of
        the linear model (``f`` and per axis), when that method ran.
    """

    measures: dict
    settings: dict
    result: object = None
    road: RoadInput | None = None
    spectra: dict = field(default_factory=dict)

    def summary(self):
        """The ride.json content: the headline measures of the primary method (time domain if
        it ran), all measures per method, and for both methods the relative difference."""
        primary = "time" if "time" in self.measures else "frequency"
        out = {"method": "both" if len(self.measures) == 2 else primary,
               "primary_method": primary}
        keys = FULL_SUMMARY_KEYS if self.settings.get("model") == "full" else SUMMARY_KEYS
        out.update({key: self.measures[primary].get(key) for key in keys})
        out["settings"] = self.settings
        out["measures"] = self.measures
        if len(self.measures) == 2:
            diff = {}
            for key in keys:
                a, b = self.measures["time"].get(key), self.measures["frequency"].get(key)
                if isinstance(a, float) and isinstance(b, float) and b != 0.0:
                    diff[key] = 100.0 * (a - b) / b
            out["time_vs_frequency_percent"] = diff
        return out


def ride_analysis(vehicle=None, *, road, speed, damper=None, zeta_c=None, rho=None,
                  preset="exact", method="time", seat_offset=None, travel_limit_m=None,
                  dx=DEFAULT_DX_M, **solver_options):
    """Ride measures of one vehicle/damper/road/speed by one or both methods (ROADS.md 4-6).

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in vehicle. A full vehicle (FULLCAR.md 5-6): the rear wheels on the
        front tracks ``L / V`` later (in the frequency domain through the delayed-road transfer
        functions), the measures with the full vehicle's names (:mod:`rollplane.measures`).
    road : RoadInput, RoadSpec, RandomRoad, DataFrame or path
        A random road (both methods) or a measured profile (time domain only).
    speed : float
        Forward speed [m/s], > 0.
    damper, zeta_c, rho
        Damper selection as in :func:`rollplane.simulate`.
    preset : {"exact", "paper"}
        Model preset.
    method : {"time", "frequency", "both"}
        ROADS.md 6.
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) of the seat from
        the default seat, the centreline at G's height at the CG station (default none).
    travel_limit_m : float, optional
        Available strut travel from static (bump-stop clearance) [m].
    dx : float
        Road table spacing [m].
    **solver_options
        ``output_rate`` [Hz], ``rtol``, ``atol``, ``max_step`` [s].

    Returns
    -------
    RideAnalysis

    Raises
    ------
    SimulationError
        If the time-domain run fails (the message says when and why).
    """
    from .solve import resolve_damper

    vehicle = _vehicle(vehicle)
    method = _method(method)
    if method == "frequency" and solver_options:
        raise ValueError(f"{', '.join(solver_options)}: solver options apply to the time domain "
                         "only (method='time' or 'both')")
    vehicle = _vehicle(vehicle)
    speed = _positive("speed", speed)
    road = as_road_input(road, dx)
    if method != "time" and road.spec is None:
        raise ValueError("method: the frequency domain needs a random road's spectrum (a class "
                         "or G_d(n0)); a measured profile runs in the time domain only")
    run_vehicle = resolve_damper(vehicle, damper, zeta_c, rho)
    statics = _statics(run_vehicle)
    settings = {
        "vehicle": run_vehicle.name, "model": run_vehicle.model,
        "damper": _damper_name(run_vehicle), "preset": preset,
        "speed_m_s": speed, "road": road.describe(), "lead_in_s": road.lead_in_s(speed),
        "seat_point_m": list(measures.default_seat_point(run_vehicle, seat_offset)),
        "travel_limit_m": travel_limit_m,
    }
    results = {}
    spectra = {}
    result = None
    if method in ("time", "both"):
        result = simulate_ride(run_vehicle, road, speed, preset=preset, **solver_options)
        result.raise_for_status()
        results["time"] = time_domain_measures(result, run_vehicle, road, speed,
                                               seat_offset=seat_offset,
                                               travel_limit_m=travel_limit_m, statics=statics)
        spectra["time"] = weighted_spectra(result, run_vehicle, road.lead_in_s(speed),
                                           seat_offset)
        settings["output_rate_Hz"] = result.metadata.get("output_rate_Hz")
    if method in ("frequency", "both"):
        freq = _frequency_domain(run_vehicle, road, speed, preset=preset,
                                 seat_offset=seat_offset, travel_limit_m=travel_limit_m,
                                 statics=statics)
        results["frequency"] = freq["measures"]
        spectra["frequency"] = freq["spectra"]
        settings["linear_model"] = freq["settings"]
    return RideAnalysis(measures=results, settings=settings, result=result, road=road,
                        spectra=spectra)


def ride_measures(vehicle=None, **options):
    """The ride.json content of :func:`ride_analysis` (same arguments): a JSON-ready dict."""
    return ride_analysis(vehicle, **options).summary()


# --------------------------------------------------------------------------------------------
# maps over speed and road class
# --------------------------------------------------------------------------------------------

def _batches(cases, durations, output_rate, n_outputs):
    """Split cases (sorted by duration) into batches whose series fit the memory budget."""
    order = np.argsort(durations)[::-1]
    batch, batch_max = [], 0.0
    for i in order:
        longest = max(batch_max, durations[i])
        size = (len(batch) + 1) * (longest * output_rate + 1) * n_outputs * 8
        if batch and size > _BATCH_BYTES:
            yield batch
            batch, longest = [], durations[i]
        batch.append(int(i))
        batch_max = longest
    if batch:
        yield batch


def ride_map(vehicle=None, *, speeds, classes, dampers=STUDY_DAMPERS, method="time",
             length_m=DEFAULT_LENGTH_M, seed=DEFAULT_SEED, coherence="class",
             track_width_m=None, preset="exact", seat_offset=None, travel_limit_m=None,
             dx=DEFAULT_DX_M, output_rate=1000.0, progress=True, **solver_options):
    """Ride measures over speed and road class for several dampers (ROADS.md 4-6, STUDIES.md).

    One road realisation per class (same seed), sampled in distance, serves every speed and
    damper: the time-domain runs of one class go through :func:`rollplane.simulate_many` (over
    all cores) in batches that bound the memory of the kept series; each run is reduced to its
    measures at once.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in vehicle.
    speeds : sequence of float
        Forward speeds [m/s], > 0.
    classes : sequence of str
        ISO 8608 classes (``'A'``..``'H'``).
    dampers : sequence of str
        Damper names of the vehicle (default: the three of STUDIES.md).
    method : {"time", "frequency", "both"}
        ROADS.md 6.
    length_m, seed, coherence, track_width_m
        The road (see :func:`road_spec`).
    preset : {"exact", "paper"}
        Model preset.
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) of the seat from
        the default seat, the centreline at G's height at the CG station (default none).
    travel_limit_m : float, optional
        Available strut travel from static (bump-stop clearance) [m].
    dx : float
        Road table spacing [m].
    output_rate : float
        Output samples per second of the runs [Hz].
    progress : bool
        Show a progress bar.
    **solver_options
        ``rtol``, ``atol``, ``max_step`` [s].

    Returns
    -------
    pandas.DataFrame
        One row per (class, speed, damper, method): ``road_class``, ``speed_m_s``, ``damper``,
        ``method``, ``status`` (``ok``/``failed``), ``message`` and the measures (empty for a
        failed run).
    """
    from tqdm.auto import tqdm

    from .models import model_of
    from .solve import simulate_many

    vehicle = _vehicle(vehicle)
    method = _method(method)
    speeds = [_positive("speeds", s) for s in speeds]
    classes = [str(c).strip().upper() for c in classes]
    dampers = list(dampers)
    if not speeds or not classes or not dampers:
        raise ValueError("speeds, classes and dampers must each hold at least one value")
    for name in dampers:
        vehicle.with_damper(name)  # validates the name
    statics = {name: _statics(vehicle.with_damper(name)) for name in dampers}
    rows = []
    n_time = len(classes) * len(speeds) * len(dampers) if method != "frequency" else 0
    bar = tqdm(total=n_time, disable=not progress or n_time == 0, unit="run",
               desc="ride map (time domain)")
    try:
        for road_class in classes:
            spec = road_spec(road_class, vehicle=vehicle, length_m=length_m, seed=seed,
                             coherence=coherence, track_width_m=track_width_m)
            road = random_road_input(spec, dx)
            if method in ("time", "both"):
                combos = [(v, d) for v in speeds for d in dampers]
                cases = [dict(input="road", road=road.profile, speed=v,
                              duration=road.duration(v), damper=d, preset=preset)
                         for v, d in combos]
                durations = np.array([c["duration"] for c in cases])
                for batch in _batches(cases, durations, output_rate,
                                      model_of(vehicle).N_OUTPUTS):
                    results = simulate_many([cases[i] for i in batch], vehicle, series=True,
                                            output_rate=output_rate, progress=False,
                                            **solver_options)
                    for i, result in zip(batch, results):
                        v, d = combos[i]
                        row = {"road_class": road_class, "speed_m_s": v, "damper": d,
                               "method": "time", "status": result.status,
                               "message": result.message}
                        if result.ok:
                            run_vehicle = vehicle.with_damper(d)
                            row.update(time_domain_measures(
                                result, run_vehicle, road, v, seat_offset=seat_offset,
                                travel_limit_m=travel_limit_m, statics=statics[d]))
                        rows.append(row)
                    del results
                    bar.update(len(batch))
            if method in ("frequency", "both"):
                for v in speeds:
                    for d in dampers:
                        run_vehicle = vehicle.with_damper(d)
                        row = {"road_class": road_class, "speed_m_s": v, "damper": d,
                               "method": "frequency", "status": "ok", "message": "ok"}
                        row.update(_frequency_domain(
                            run_vehicle, road, v, preset=preset, seat_offset=seat_offset,
                            travel_limit_m=travel_limit_m, statics=statics[d])["measures"])
                        rows.append(row)
    finally:
        bar.close()
    frame = pd.DataFrame.from_records(rows)
    key = ["road_class", "method", "damper", "speed_m_s"]
    order = {name: i for i, name in enumerate(dampers)}
    frame = frame.sort_values(key, key=lambda col: col.map(order) if col.name == "damper"
                              else col, kind="stable").reset_index(drop=True)
    return frame
