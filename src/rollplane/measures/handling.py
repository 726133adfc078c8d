"""The metrics of the standard handling and rollover tests (HANDLING.md 5) as pure functions.

Each function takes plain signals (1-D NumPy arrays, uniformly or non-uniformly sampled in time
unless it says otherwise) in the units given in brackets -- SI, or the units of the handling
model's columns (``delta_sw_deg``, ``r_deg_s``, ``roll_deg`` ... [deg, deg/s]) -- and returns
numbers or a small dict of them; nothing here knows the model. Signs follow HANDLING.md 1
(SAE J670 in the plane: y and ``a_y`` positive to the RIGHT, a right turn has ``r > 0`` and
``a_y > 0``; steering-wheel angle positive to the right; roll positive right side down, so a body
rolling out of a right turn has a negative roll angle and a NEGATIVE roll gradient).

Tests and clauses
-----------------
* ISO 4138:2021 (steady-state circular driving, the constant-speed / varying-steer method, the
  ramp steer): :func:`understeer_gradient`, :func:`gradient` (roll and sideslip gradients),
  :func:`steer_at_lateral_acceleration` (``A`` of FMVSS 126 S7.6: the steering-wheel angle at
  0.3 g from a linear regression of the slowly-increasing-steer data), :func:`max_lateral_acceleration`.
* ISO 7401:2011 clause 10 (step input): :func:`step_response` (response time to 90 % of the
  steady value and peak response time, both from the 50 % steer point; overshoot; steady gains).
* ISO 7401:2011 clauses 12 and 14 (random / continuous sinusoidal input): :func:`frequency_response`
  (cross-spectral estimate ``H = P_xy / P_xx``), :func:`sine_fit` (one frequency),
  :func:`bandwidth_3db`, :func:`phase_at`.
* FMVSS 126 (49 CFR 571.126) S5.2 with the data processing of S7.11:
  :func:`fmvss126_filter` (6 Hz 2-pole phaseless Butterworth), :func:`sine_with_dwell_metrics`
  (yaw-rate ratios 1.00 s and 1.75 s after completion of steer, S5.2.1 <= 35 %, S5.2.2 <= 20 %;
  lateral displacement 1.07 s after beginning of steer, S5.2.3 >= 1.83 m).
* NHTSA fishhook (the roll-rate-feedback fishhook of NHTSA's rollover resistance rating, 49 CFR
  575.106): :func:`two_wheel_lift` (both wheels of one side lifted >= 2 in = 50.8 mm at once),
  :func:`fishhook_metrics`.
* ISO 3888-2:2011 (obstacle-avoidance double lane change): :func:`cone_hits` (the vehicle's
  outline against the lane's cone lines), :func:`highest_clean_speed`.
* Rollover: :func:`static_stability_factor` (``SSF = T / 2h``), :func:`first_lift` (the tilt-table
  angle and its tangent, or the ramp-steer ``a_y``, at the first wheel lift).
"""
from __future__ import annotations

import math

import numpy as np

from ._common import _real, _signal

G = 9.80665                       # [m/s^2], standard gravity (the "g" of deg/g)
UNDERSTEER_WINDOW_G = (0.1, 0.4)  # [g] the linear range over which the ramp-steer slopes are fitted
STEER_A_WINDOW_G = (0.1, 0.375)   # [g] the regression range of A (NHTSA's FMVSS 126 procedure)
RESPONSE_FRACTION = 0.9           # ISO 7401: response time to 90 % of the steady value
STEER_REFERENCE_FRACTION = 0.5    # ISO 7401: times measured from the 50 % steer point
FMVSS126_CUTOFF_HZ = 6.0          # S7.11: 6 Hz low-pass, 2-pole phaseless Butterworth
YAW_RATIO_TIMES_S = (1.00, 1.75)  # S5.2.1, S5.2.2: after completion of steer
YAW_RATIO_LIMITS = (0.35, 0.20)   # S5.2.1, S5.2.2
DISPLACEMENT_TIME_S = 1.07        # S5.2.3: after beginning of steer
DISPLACEMENT_LIMIT_M = 1.83       # S5.2.3: vehicles of GVWR <= 3,500 kg
DISPLACEMENT_MIN_SCALE = 5.0      # S5.2.3: judged at steering amplitudes of 5 A and more
BOS_THRESHOLD_DEG = 5.0           # S7.11: beginning of steer, |delta_sw| reaches 5 deg
TWO_WHEEL_LIFT_M = 0.0508         # NHTSA: two inches


# --- helpers ---------------------------------------------------------------------------------

def _pair(name_x, x, name_y, y):
    x, y = _signal(name_x, x), _signal(name_y, y)
    if x.shape != y.shape:
        raise ValueError(f"{name_x} and {name_y} must have the same length, got {x.size} and "
                         f"{y.size}")
    return x, y


def _time(t, *signals):
    t = _signal("t", t)
    if t.size < 3 or np.any(np.diff(t) <= 0):
        raise ValueError("t must hold at least 3 strictly increasing times [s]")
    for name, s in signals:
        if s.shape != t.shape:
            raise ValueError(f"{name} must have one value per time sample ({t.size}), got "
                             f"{s.size}")
    return t


def _crossing(t, x, level, start=0):
    """First time at or after index ``start`` where ``x`` reaches ``level`` (linear
    interpolation between samples) [s]; None if it never does."""
    x = x[start:] - level
    t = t[start:]
    if x[0] == 0.0:
        return float(t[0])
    sign = np.sign(x[0])
    hit = np.nonzero(np.sign(x) != sign)[0]
    if hit.size == 0:
        return None
    i = hit[0]
    x0, x1 = x[i - 1], x[i]
    return float(t[i - 1] + (t[i] - t[i - 1]) * x0 / (x0 - x1))


def least_squares_slope(x, y, window=None):
    """Slope and intercept of the least-squares line of ``y`` on ``x`` over ``window``.

    Parameters
    ----------
    x, y : array_like
        Samples (same length) [any units].
    window : (float, float), optional
        Only samples with ``window[0] <= |x| <= window[1]`` (x's units); default all.

    Returns
    -------
    (float, float)
        ``dy/dx`` [y's unit per x's unit] and the intercept [y's unit].

    Raises
    ------
    ValueError
        If fewer than 3 samples fall into the window.
    """
    x, y = _pair("x", x, "y", y)
    if window is not None:
        lo, hi = window
        keep = (np.abs(x) >= lo) & (np.abs(x) <= hi)
        x, y = x[keep], y[keep]
    if x.size < 3 or np.ptp(x) == 0.0:
        raise ValueError(f"window {window}: fewer than 3 distinct samples to fit a line "
                         "through (does the run reach that range?)")
    slope, intercept = np.polyfit(x, y, 1)
    return float(slope), float(intercept)


# --- ISO 4138 ramp steer ---------------------------------------------------------------------

def understeer_gradient(a_y, delta_sw_deg, *, ratio, wheelbase, speed,
                        window_g=UNDERSTEER_WINDOW_G):
    """Understeer gradient [deg/g] from a constant-speed ramp steer (ISO 4138:2021).

    ``K = d(delta_sw / i_s)/d(a_y) - d(delta_Ackermann)/d(a_y)``: the least-squares slope of the
    mean road-wheel angle ``delta_sw / i_s`` against ``a_y`` over ``window_g[0] <= |a_y| / g <=
    window_g[1]``, less the Ackermann (kinematic) slope of a steady turn at constant speed,
    ``delta_A = L / R = L a_y / u^2``, i.e. ``L g / u^2`` [rad/g]. Positive: understeer.

    Parameters
    ----------
    a_y : array_like
        Lateral acceleration at the CG [m/s^2].
    delta_sw_deg : array_like
        Steering-wheel angle [deg], same samples.
    ratio : float
        Overall steering ratio ``i_s`` [-] (> 0).
    wheelbase : float
        ``L`` [m] (> 0).
    speed : float
        The test's constant forward speed ``u`` [m/s] (> 0).
    window_g : (float, float)
        The fitted range of ``|a_y|`` [g]; default (0.1, 0.4), the linear range.

    Returns
    -------
    float
        ``K`` [deg/g].
    """
    ratio = _real("ratio", ratio, 0.0, strict=True)
    wheelbase = _real("wheelbase", wheelbase, 0.0, strict=True)
    speed = _real("speed", speed, 0.0, strict=True)
    a, d = _pair("a_y", a_y, "delta_sw_deg", delta_sw_deg)
    slope, _ = least_squares_slope(a / G, d / ratio, window_g)          # [deg/g]
    ackermann = math.degrees(wheelbase * G / speed ** 2)                # [deg/g]
    return slope - ackermann


def gradient(a_y, signal, *, window_g=UNDERSTEER_WINDOW_G):
    """Least-squares gradient of ``signal`` against ``a_y`` [signal unit per g] (ISO 4138:2021):
    the roll gradient with ``roll_deg`` [deg/g] (negative: the body rolls out of the turn, HANDLING.md
    1), the sideslip gradient with ``beta_deg`` [deg/g].

    Parameters
    ----------
    a_y : array_like
        Lateral acceleration [m/s^2].
    signal : array_like
        The quantity, same samples (e.g. roll angle [deg]).
    window_g : (float, float)
        Fitted range of ``|a_y|`` [g].
    """
    a, s = _pair("a_y", a_y, "signal", signal)
    return least_squares_slope(a / G, s, window_g)[0]


def steer_at_lateral_acceleration(a_y, delta_sw_deg, *, level_g=0.3,
                                  window_g=STEER_A_WINDOW_G):
    """The steering-wheel angle at ``|a_y| = level_g`` [deg]: FMVSS 126 S7.6's ``A`` (0.3 g).

    From the least-squares line of ``delta_sw`` against ``a_y`` over ``window_g`` (the slowly
    increasing steer's data, 0.1 g to 0.375 g in NHTSA's procedure), evaluated at the level, with
    the sign of the steer (positive to the right).

    Parameters
    ----------
    a_y : array_like
        Lateral acceleration [m/s^2].
    delta_sw_deg : array_like
        Steering-wheel angle [deg].
    level_g : float
        The lateral acceleration [g] (> 0).
    window_g : (float, float)
        Regression range of ``|a_y|`` [g].
    """
    level = _real("level_g", level_g, 0.0, strict=True)
    a, d = _pair("a_y", a_y, "delta_sw_deg", delta_sw_deg)
    slope, intercept = least_squares_slope(np.abs(a) / G, np.abs(d), window_g)
    sign = float(np.sign(np.mean(d[np.abs(d) > 0]))) if np.any(d) else 1.0
    return sign * (slope * level + intercept)


def steer_at_first_crossing(a_y, delta_sw_deg, level):
    """The steering-wheel angle [deg, its sign] at which ``|a_y|`` first reaches ``level``
    [m/s^2] in a quasi-steady ramp steer, linear between the two samples around the crossing
    (ISO 7401 clause 10: a step's amplitude is the angle of the wanted steady lateral
    acceleration); None if the run never reaches it.

    Parameters
    ----------
    a_y : array_like
        Lateral acceleration [m/s^2].
    delta_sw_deg : array_like
        Steering-wheel angle [deg].
    level : float
        The lateral acceleration [m/s^2] (> 0).
    """
    level = _real("level", level, 0.0, strict=True)
    a, d = _pair("a_y", a_y, "delta_sw_deg", delta_sw_deg)
    a = np.abs(a)
    above = np.flatnonzero(a >= level)
    if above.size == 0 or above[0] == 0:
        return None
    i = above[0]
    w = (level - a[i - 1]) / (a[i] - a[i - 1])
    return float(d[i - 1] + w * (d[i] - d[i - 1]))


def max_lateral_acceleration(a_y):
    """The sample of largest magnitude of ``a_y``, signed [m/s^2] (ISO 4138: maximum a_y)."""
    a = _signal("a_y", a_y)
    return float(a[np.argmax(np.abs(a))])


# --- ISO 7401 step steer ---------------------------------------------------------------------

def steady_value(t, x, window):
    """Mean of ``x`` over the last ``window`` seconds of the record [x's unit]."""
    t = _time(t, ("x", _signal("x", x)))
    window = _real("window", window, 0.0, strict=True)
    x = np.asarray(x, dtype=float)
    return float(np.mean(x[t >= t[-1] - window]))


def step_response(t, steer, response, *, steady_window):
    """ISO 7401:2011 clause 10 (step input): response time, peak response time and overshoot.

    Times are measured from the 50 % steer point ``t_50`` (the steering-wheel angle first reaches
    half its steady value); the steady values are means over the last ``steady_window`` seconds.

    Parameters
    ----------
    t : array_like
        Time [s], strictly increasing.
    steer : array_like
        Steering-wheel angle [deg] (any unit: only its fraction matters, and the gain's unit).
    response : array_like
        The response (yaw rate [deg/s], lateral acceleration [m/s^2], roll angle [deg], ...).
    steady_window : float
        Averaging window at the end of the record [s] (> 0).

    Returns
    -------
    dict
        ``t_50_s`` [s]; ``response_time_s`` (to 90 % of the steady value, after ``t_50``) [s];
        ``peak_response_time_s`` [s] (the largest magnitude in the steady value's sign);
        ``peak`` and ``steady`` [response unit]; ``overshoot_pct`` ``100 (peak - steady) /
        steady`` [%]; ``gain`` ``steady / steady steer`` [response unit per steer unit].
        Times are None if the level is never reached.
    """
    steer, response = _pair("steer", steer, "response", response)
    t = _time(t, ("steer", steer), ("response", response))
    keep = t >= t[-1] - _real("steady_window", steady_window, 0.0, strict=True)
    steer_ss = float(np.mean(steer[keep]))
    steady = float(np.mean(response[keep]))
    if steer_ss == 0.0 or steady == 0.0:
        raise ValueError("step_response: the steady steer and the steady response must be "
                         "non-zero")
    t50 = _crossing(t, steer, STEER_REFERENCE_FRACTION * steer_ss)
    i50 = int(np.searchsorted(t, t50))
    t90 = _crossing(t, response, RESPONSE_FRACTION * steady, start=max(i50 - 1, 0))
    signed = np.sign(steady) * response
    ipk = i50 + int(np.argmax(signed[i50:]))
    peak = float(response[ipk])
    return {"t_50_s": t50,
            "response_time_s": None if t90 is None else t90 - t50,
            "peak_response_time_s": float(t[ipk] - t50),
            "peak": peak, "steady": steady,
            "overshoot_pct": 100.0 * (peak - steady) / steady,
            "gain": steady / steer_ss}


# --- frequency response (ISO 7401 clauses 12, 14) --------------------------------------------

def frequency_response(t, steer, response, *, segment_s=None):
    """Gain and phase of ``response`` over ``steer`` by cross-spectral estimates (ISO 7401:2011
    clause 12): ``H(f) = P_xy(f) / P_xx(f)`` (Welch, Hann windows, ``scipy.signal.csd`` and
    ``welch``), with the coherence ``|P_xy|^2 / (P_xx P_yy)``.

    Parameters
    ----------
    t : array_like
        Time [s], uniformly sampled.
    steer, response : array_like
        Input (steering-wheel angle [deg]) and output (yaw rate [deg/s], roll [deg], ...).
    segment_s : float, optional
        Welch segment length [s]; default the whole record (one segment: a swept sine's
        transfer function at the record's resolution).

    Returns
    -------
    dict of numpy arrays
        ``frequency_Hz``, ``gain`` [response unit per steer unit], ``phase_deg`` (response
        behind the steer is negative), ``coherence`` [-].
    """
    from scipy import signal

    steer, response = _pair("steer", steer, "response", response)
    t = _time(t, ("steer", steer), ("response", response))
    dt = np.diff(t)
    if np.ptp(dt) > 1e-6 * dt.mean():
        raise ValueError("frequency_response: t must be uniformly sampled")
    fs = 1.0 / dt.mean()
    n = t.size if segment_s is None else min(t.size, int(round(segment_s * fs)))
    x = steer - steer.mean()
    y = response - response.mean()
    f, pxy = signal.csd(x, y, fs=fs, nperseg=n, window="hann")
    _, pxx = signal.welch(x, fs=fs, nperseg=n, window="hann")
    _, pyy = signal.welch(y, fs=fs, nperseg=n, window="hann")
    with np.errstate(divide="ignore", invalid="ignore"):
        h = pxy / pxx
        coherence = np.abs(pxy) ** 2 / (pxx * pyy)
    keep = pxx > 0
    return {"frequency_Hz": f[keep], "gain": np.abs(h[keep]),
            "phase_deg": np.degrees(np.unwrap(np.angle(h[keep]))),
            "coherence": coherence[keep]}


def sine_fit(t, x, frequency):
    """Amplitude and phase of the sinusoid of ``frequency`` in ``x`` by least squares (ISO
    7401:2011 clause 14, continuous sinusoidal input): ``x ~ c + a sin(w t) + b cos(w t)``.

    Parameters
    ----------
    t : array_like
        Time [s].
    x : array_like
        Signal [any unit].
    frequency : float
        [Hz] (> 0).

    Returns
    -------
    (float, float)
        Amplitude [x's unit] and phase [deg] of ``amplitude sin(w t + phase)``.
    """
    x = _signal("x", x)
    t = _time(t, ("x", x))
    w = 2.0 * math.pi * _real("frequency", frequency, 0.0, strict=True)
    basis = np.column_stack((np.ones_like(t), np.sin(w * t), np.cos(w * t)))
    (_, a, b), *_ = np.linalg.lstsq(basis, x, rcond=None)
    return float(math.hypot(a, b)), float(math.degrees(math.atan2(b, a)))


def sine_response(t, steer, response, frequency):
    """Gain [response per steer unit] and phase [deg] (response relative to steer, lagging
    negative, in (-360, 0] ... (-180, 180]) at one frequency [Hz] by :func:`sine_fit`."""
    amp_in, ph_in = sine_fit(t, steer, frequency)
    amp_out, ph_out = sine_fit(t, response, frequency)
    if amp_in == 0.0:
        raise ValueError("sine_response: the steer has no component at that frequency")
    phase = (ph_out - ph_in + 180.0) % 360.0 - 180.0
    return amp_out / amp_in, phase


def bandwidth_3db(frequency_hz, gain, *, reference_gain=None):
    """The -3 dB bandwidth [Hz]: the lowest frequency at which the gain has fallen to
    ``reference_gain / sqrt(2)`` (linear interpolation in frequency); None if it never does.

    Parameters
    ----------
    frequency_hz, gain : array_like
        Gain curve (increasing frequency) [Hz], [any unit].
    reference_gain : float, optional
        The steady (low-frequency) gain; default the gain at the lowest frequency.
    """
    f, g = _pair("frequency_hz", frequency_hz, "gain", gain)
    ref = float(g[0]) if reference_gain is None else _real("reference_gain", reference_gain)
    level = ref / math.sqrt(2.0)
    below = np.nonzero(g < level)[0]
    if below.size == 0:
        return None
    i = below[0]
    if i == 0:
        return float(f[0])
    return float(f[i - 1] + (f[i] - f[i - 1]) * (g[i - 1] - level) / (g[i - 1] - g[i]))


def phase_at(frequency_hz, phase_deg, frequency):
    """The phase [deg] at ``frequency`` [Hz] (linear interpolation): the phase lag at 1 Hz is
    ``-phase_at(f, phase, 1.0)``."""
    f, p = _pair("frequency_hz", frequency_hz, "phase_deg", phase_deg)
    value = _real("frequency", frequency)
    if not f[0] <= value <= f[-1]:
        raise ValueError(f"frequency {value:g} Hz is outside the curve's {f[0]:g}-{f[-1]:g} Hz")
    return float(np.interp(value, f, p))


# --- FMVSS 126 sine with dwell ---------------------------------------------------------------

def fmvss126_filter(t, x, cutoff_hz=FMVSS126_CUTOFF_HZ):
    """FMVSS 126 S7.11: a 2-pole phaseless Butterworth low-pass (``scipy.signal.butter`` order 2,
    applied forward and backward by ``filtfilt``) at ``cutoff_hz`` [Hz] (6 Hz for yaw rate and
    lateral acceleration). ``t`` uniformly sampled [s]; returns the filtered ``x``."""
    from scipy import signal

    x = _signal("x", x)
    t = _time(t, ("x", x))
    fs = 1.0 / np.mean(np.diff(t))
    if cutoff_hz >= fs / 2:
        return x.copy()   # the record holds nothing above the cut-off
    b, a = signal.butter(2, cutoff_hz / (fs / 2))
    return signal.filtfilt(b, a, x, padlen=min(3 * max(len(a), len(b)), x.size - 1))


def _zeroed(t, x, zero_end):
    if zero_end is None:
        return x
    before = t <= zero_end
    return x - np.mean(x[before]) if np.count_nonzero(before) >= 1 else x


def sine_with_dwell_metrics(t, delta_sw_deg, r_deg_s, a_y, *, zero_period_end=None,
                            filter_signals=True):
    """FMVSS 126 S5.2: the yaw-rate ratios and the lateral displacement of one sine-with-dwell run.

    Processing (S7.11): yaw rate and lateral acceleration low-passed by :func:`fmvss126_filter`
    (when ``filter_signals``) and zeroed by their means up to ``zero_period_end`` [s]; the
    beginning of steer ``BOS`` is the first time ``|delta_sw|`` reaches 5 deg; the completion of
    steer ``COS`` is the time the steering-wheel angle returns to zero after the dwell (the first
    zero after its largest magnitude in the second half-cycle's sign); the yaw-rate peak
    ``r_peak`` is the first local peak of the yaw rate in the second half-cycle's sign (after the
    steer changes sign). Ratios: ``r(COS + 1.00) / r_peak`` (S5.2.1, <= 35 %) and
    ``r(COS + 1.75) / r_peak`` (S5.2.2, <= 20 %). Lateral displacement (S5.2.3): the double
    integral of ``a_y`` from BOS (zero lateral velocity there) to ``BOS + 1.07 s``, positive in
    the direction of the initial steer (>= 1.83 m).

    Parameters
    ----------
    t : array_like
        Time [s], uniformly sampled.
    delta_sw_deg : array_like
        Steering-wheel angle [deg] (positive right).
    r_deg_s : array_like
        Yaw rate [deg/s].
    a_y : array_like
        Lateral acceleration at the CG [m/s^2].
    zero_period_end : float, optional
        End of the zero-offset period [s] (before the steer begins); None: no zeroing.
    filter_signals : bool
        Apply the 6 Hz filter (False for signals already processed).

    Returns
    -------
    dict
        ``bos_s``, ``cos_s`` [s], ``r_peak_deg_s``, ``yaw_ratio_1_00``, ``yaw_ratio_1_75`` [-],
        ``lateral_displacement_m`` [m], ``stable`` (both ratios within their limits), and
        ``t_end_s``; a ratio is None if the record ends before its time.
    """
    from scipy.integrate import cumulative_trapezoid

    d, r = _pair("delta_sw_deg", delta_sw_deg, "r_deg_s", r_deg_s)
    a = _signal("a_y", a_y)
    t = _time(t, ("delta_sw_deg", d), ("r_deg_s", r), ("a_y", a))
    if filter_signals:
        r, a = fmvss126_filter(t, r), fmvss126_filter(t, a)
    r, a = _zeroed(t, r, zero_period_end), _zeroed(t, a, zero_period_end)
    moving = np.nonzero(np.abs(d) >= BOS_THRESHOLD_DEG)[0]
    if moving.size == 0:
        raise ValueError(f"sine_with_dwell_metrics: the steer never reaches "
                         f"{BOS_THRESHOLD_DEG:g} deg (no beginning of steer)")
    ibos = moving[0]
    first_sign = np.sign(d[ibos])
    bos = _crossing(t, np.abs(d), BOS_THRESHOLD_DEG)
    second = -first_sign * d                                  # > 0 in the second half-cycle
    reversal = np.nonzero((second > 0) & (np.arange(d.size) > ibos))[0]
    if reversal.size == 0:
        raise ValueError("sine_with_dwell_metrics: the steer never changes sign")
    irev = reversal[0]
    idwell = irev + int(np.argmax(second[irev:]))
    back = np.nonzero(second[idwell:] <= 0.0)[0]
    if back.size == 0:
        raise ValueError("sine_with_dwell_metrics: the steer does not return to zero after the "
                         "dwell (no completion of steer)")
    cos = _crossing(t, second, 0.0, start=idwell)
    yaw = -first_sign * r                                      # > 0 toward the second steer
    peaks = np.nonzero((yaw[1:-1] >= yaw[:-2]) & (yaw[1:-1] > yaw[2:]) & (yaw[1:-1] > 0))[0] + 1
    peaks = peaks[peaks >= irev]
    ipk = int(peaks[0]) if peaks.size else irev + int(np.argmax(yaw[irev:]))
    r_peak = float(yaw[ipk])
    ratios = {}
    for when in YAW_RATIO_TIMES_S:
        at = cos + when
        key = f"yaw_ratio_{when:.2f}".replace(".", "_")
        ratios[key] = (float(np.interp(at, t, yaw)) / r_peak
                       if at <= t[-1] and r_peak > 0 else None)
    vel = cumulative_trapezoid(a, t, initial=0.0)
    pos = cumulative_trapezoid(vel - np.interp(bos, t, vel), t, initial=0.0)
    target = bos + DISPLACEMENT_TIME_S
    lateral = (first_sign * (np.interp(target, t, pos) - np.interp(bos, t, pos))
               if target <= t[-1] else None)
    stable = all(v is not None and v <= limit
                 for v, limit in zip(ratios.values(), YAW_RATIO_LIMITS))
    return {"bos_s": bos, "cos_s": cos, "r_peak_deg_s": float(r[ipk]),
            **ratios,
            "lateral_displacement_m": None if lateral is None else float(lateral),
            "stable": bool(stable), "t_end_s": float(t[-1])}


def sine_with_dwell_verdict(runs):
    """Pass/fail of a sine-with-dwell series (FMVSS 126 S5.2).

    Parameters
    ----------
    runs : sequence of (float, dict)
        ``(scale, metrics)``: the amplitude as a multiple of ``A`` [-] and the dict of
        :func:`sine_with_dwell_metrics` of that run.

    Returns
    -------
    dict
        ``stability_pass`` (every run's ratios within S5.2.1 and S5.2.2), ``responsiveness_pass``
        (every run at ``>= 5 A`` displaces >= 1.83 m, S5.2.3; None if no such run), ``pass``.
    """
    runs = list(runs)
    if not runs:
        raise ValueError("runs: give at least one (scale, metrics) pair")
    stability = all(m["stable"] for _, m in runs)
    judged = [m["lateral_displacement_m"] for s, m in runs if s >= DISPLACEMENT_MIN_SCALE]
    responsive = (None if not judged else
                  all(v is not None and v >= DISPLACEMENT_LIMIT_M for v in judged))
    return {"stability_pass": bool(stability), "responsiveness_pass": responsive,
            "pass": bool(stability and responsive is not False)}


# --- NHTSA fishhook --------------------------------------------------------------------------

def two_wheel_lift(t, lift_front, lift_rear, *, threshold=TWO_WHEEL_LIFT_M):
    """Two-wheel lift of one side (NHTSA fishhook): both wheels of the side lifted by at least
    ``threshold`` [m] (2 in = 0.0508 m) at the same sample.

    Parameters
    ----------
    t : array_like
        Time [s].
    lift_front, lift_rear : array_like
        The gap between tire and road of the front and the rear wheel of one side [m] (0 in
        contact; the ``lift_<corner>_m`` columns).

    Returns
    -------
    float or None
        The first time of two-wheel lift [s]; None if there is none.
    """
    f, r = _pair("lift_front", lift_front, "lift_rear", lift_rear)
    t = _time(t, ("lift_front", f), ("lift_rear", r))
    both = np.nonzero((f >= threshold) & (r >= threshold))[0]
    return float(t[both[0]]) if both.size else None


def fishhook_metrics(t, roll_deg, lifts, tire_loads):
    """The fishhook's metrics of one run.

    Parameters
    ----------
    t : array_like
        Time [s].
    roll_deg : array_like
        Roll angle [deg].
    lifts : mapping corner -> array_like
        ``lift_<corner>_m`` [m] for ``FL, FR, RL, RR``.
    tire_loads : mapping corner -> array_like
        Vertical tire loads ``F_z<corner>`` [N].

    Returns
    -------
    dict
        ``two_wheel_lift`` (bool), ``two_wheel_lift_side`` ("left"/"right"/None),
        ``two_wheel_lift_time_s``, ``peak_roll_deg`` (signed, largest magnitude),
        ``min_tire_load_N`` per corner and ``min_tire_load_any_N``.
    """
    roll = _signal("roll_deg", roll_deg)
    t = _time(t, ("roll_deg", roll))
    times = {"left": two_wheel_lift(t, lifts["FL"], lifts["RL"]),
             "right": two_wheel_lift(t, lifts["FR"], lifts["RR"])}
    found = {side: when for side, when in times.items() if when is not None}
    side = min(found, key=found.get) if found else None
    minima = {c: float(np.min(_signal(f"tire_loads[{c}]", tire_loads[c])))
              for c in ("FL", "FR", "RL", "RR")}
    return {"two_wheel_lift": side is not None, "two_wheel_lift_side": side,
            "two_wheel_lift_time_s": found.get(side) if side else None,
            "peak_roll_deg": float(roll[np.argmax(np.abs(roll))]),
            "min_tire_load_N": minima, "min_tire_load_any_N": min(minima.values())}


# --- ISO 3888-2 lane change ------------------------------------------------------------------

def vehicle_outline(x, y, psi, *, length_front, length_rear, half_width):
    """The four corners of the vehicle's rectangular plan outline [m] over time.

    ``x, y`` [m] a reference point (y positive to the RIGHT, HANDLING.md 1), ``psi`` [rad] yaw
    (positive turning right); the outline reaches ``length_front`` ahead of and ``length_rear``
    behind the point and ``half_width`` to each side [m]. Returns ``(X, Y)``, each (n, 4):
    front-left, front-right, rear-left, rear-right.
    """
    x, y = _pair("x", x, "y", y)
    psi = _signal("psi", psi)
    c, s = np.cos(psi)[:, None], np.sin(psi)[:, None]
    lx = np.array([length_front, length_front, -length_rear, -length_rear])
    ly = np.array([-half_width, half_width, -half_width, half_width])
    return x[:, None] + lx * c - ly * s, y[:, None] + lx * s + ly * c


def cone_hits(outline_x, outline_y, lanes):
    """Cone hits in the ISO 3888-2:2011 double lane change: where the vehicle's outline leaves a
    lane of the course (a cone line crossed is a cone knocked down).

    Parameters
    ----------
    outline_x, outline_y : array_like, shape (n, k)
        The outline's points over time [m] (:func:`vehicle_outline`), y positive to the right.
    lanes : sequence of (x_start, x_end, y_left, y_right)
        The course's lanes [m]: between ``x_start`` and ``x_end`` every point of the outline must
        stay within ``y_left <= y <= y_right`` (``y_left`` the left cone line, the smaller y).

    Returns
    -------
    dict
        ``hits`` (number of lanes whose cone lines the outline crossed), ``first_hit_x_m``
        (None without a hit), ``clean`` (no hit).
    """
    ox = np.asarray(outline_x, dtype=float)
    oy = np.asarray(outline_y, dtype=float)
    if ox.shape != oy.shape or ox.ndim != 2:
        raise ValueError("outline_x and outline_y must be (n, k) arrays of the same shape")
    hits, first = 0, None
    for x0, x1, y_left, y_right in lanes:
        inside = (ox >= x0) & (ox <= x1)
        out = inside & ((oy < y_left) | (oy > y_right))
        if np.any(out):
            hits += 1
            x_hit = float(np.min(ox[out]))
            first = x_hit if first is None else min(first, x_hit)
    return {"hits": hits, "first_hit_x_m": first, "clean": hits == 0}


def highest_clean_speed(speeds, clean):
    """The highest speed [m/s] of an ascending series below which every run was clean (ISO
    3888-2: the highest entry speed through the course without a cone hit); None if the first
    run already hit a cone."""
    speeds = _signal("speeds", speeds)
    clean = list(clean)
    best = None
    for v, ok in sorted(zip(speeds, clean)):
        if not ok:
            break
        best = float(v)
    return best


# --- rollover --------------------------------------------------------------------------------

def static_stability_factor(track, cg_height):
    """Static stability factor ``SSF = T / (2 h)`` [-] (NHTSA's rollover resistance rating):
    ``track`` ``T`` [m] and CG height ``h`` [m] of the whole vehicle."""
    track = _real("track", track, 0.0, strict=True)
    cg_height = _real("cg_height", cg_height, 0.0, strict=True)
    return track / (2.0 * cg_height)


def first_lift(x, tire_loads):
    """The value of ``x`` at the first wheel lift: the first time any tire load falls to zero,
    linearly interpolated between the samples that bracket it.

    Parameters
    ----------
    x : array_like
        The quantity to read (the tilt angle [deg] of a tilt-table run, or ``a_y`` [m/s^2] of a
        ramp steer).
    tire_loads : mapping or sequence of array_like
        The vertical loads of the tires [N], same samples.

    Returns
    -------
    dict or None
        ``{"value": x at lift, "index": sample, "corner": key or position}``; None if no tire
        lifts.
    """
    x = _signal("x", x)
    items = tire_loads.items() if hasattr(tire_loads, "items") else enumerate(tire_loads)
    best = None
    for key, load in items:
        f = _signal(f"tire_loads[{key}]", load)
        if f.shape != x.shape:
            raise ValueError(f"tire_loads[{key}] must have one value per sample of x")
        zero = np.nonzero(f <= 0.0)[0]
        if zero.size == 0:
            continue
        i = int(zero[0])
        if best is None or i < best[0] or (i == best[0] and _frac(f, i) < best[2]):
            best = (i, key, _frac(f, i))
    if best is None:
        return None
    i, key, frac = best
    value = x[i] if i == 0 else x[i - 1] + frac * (x[i] - x[i - 1])
    return {"value": float(value), "index": i, "corner": key}


def _frac(f, i):
    """Fraction of the step ``i-1 -> i`` at which ``f`` reaches zero."""
    if i == 0 or f[i - 1] == f[i]:
        return 0.0
    return float(f[i - 1] / (f[i - 1] - f[i]))


def tilt_table_threshold(tilt_deg, tire_loads):
    """The tilt-table static threshold: the tilt angle [deg] at the first wheel lift and its
    tangent [-] (the lateral acceleration in g a quasi-static turn would need: ``g sin`` lateral
    against ``g cos`` vertical). None if no wheel lifts."""
    found = first_lift(tilt_deg, tire_loads)
    if found is None:
        return None
    angle = found["value"]
    return {"angle_deg": angle, "tilt_table_ratio": math.tan(math.radians(abs(angle))),
            "corner": found["corner"]}
