"""Ride in the frequency domain (ROADS.md 6): the linearised model under the road's spectra.

``S_out(f) = H(f) S_road(f) H(f)^*`` with the 2x2 cross-spectral matrix of the two tracks
(:func:`output_psd`); on the full vehicle the output's response to each track includes its rear
wheel ``L / V`` later (:func:`road_transfers`). :func:`frequency_domain_measures` integrates the
spectra into the measures of ROADS.md 4-5, with Gaussian estimates (:func:`gaussian_peak_factor`)
where there is no exact counterpart.
"""
from __future__ import annotations

import math

import numpy as np

from .. import comfort, measures
from .. import roads as roads_mod
from ._common import _positive, _statics
from .road_input import as_road_input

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

    from .. import linear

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
