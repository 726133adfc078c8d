"""A stand-in for the handling model in the study's tests: the linear two-DOF bicycle model (yaw and
sideslip at constant speed, written out here by hand) with a second-order roll driven by a_y and
rigid-vehicle load transfer, producing the columns of HANDLING.md 4 for every steering input.

Its answers are known in closed form (understeer gradient ``W_f/C_f - W_r/C_r``, steady yaw gain
``(u/L)/(1 + K u^2/(g L))``, a tilt-table ratio equal to ``T / 2h``), so the study's metrics can be
checked against them without the handling model.
"""
from __future__ import annotations

import math

import numpy as np
from scipy import signal

from rollplane.results import SimulationResult

G = 9.80665
C_F, C_R = 2 * 55000.0, 2 * 65000.0      # axle cornering stiffnesses [N/rad]
YAW_INERTIA = 2900.0                     # [kg m^2]
ROLL_FREQUENCY_HZ = 1.4
ROLL_GRADIENT_DEG_PER_G = -4.0           # rolls out of the turn (HANDLING.md 1)
ROLL_ZETA = {"linear": 0.25, "bilinear_0.1_5": 0.55}   # more damping -> less roll overshoot
K_T = 200000.0                           # [N/m]
FISHHOOK_DWELL_S = 0.3                   # [s] the stand-in's fishhook dwell
CORNERS = ("FL", "FR", "RL", "RR")


def vehicle_numbers(vehicle):
    """Mass, axle distances, wheelbase, track and whole-vehicle CG height."""
    m = vehicle.total_mass
    a = vehicle.front.x
    b = -vehicle.rear.x
    mu = sum(c.unsprung_mass for ax in (vehicle.front, vehicle.rear) for c in (ax.left, ax.right))
    h = (vehicle.sprung.mass * vehicle.sprung.cg[1] + mu * vehicle.front.left.hard_points
         .wheel_centre[1]) / m
    return m, a, b, a + b, 2 * vehicle.front.half_track, h


def understeer_gradient_deg_per_g(vehicle):
    m, a, b, L, _, _ = vehicle_numbers(vehicle)
    w_f, w_r = m * G * b / L, m * G * a / L
    return math.degrees(w_f / C_F - w_r / C_R)


def steer_profile(t, input, steer, steer_rate, frequency):
    if input == "ramp-steer":
        return steer_rate * t
    if input == "step-steer":
        return np.clip(steer_rate * (t - 0.2), 0.0, steer)
    if input == "sweep-steer":
        return steer * signal.chirp(t, 0.1, t[-1], 3.0, method="linear", phi=-90)
    if input == "sine-dwell":
        w, s, d = 2 * math.pi * 0.7, t - 0.5, np.zeros_like(t)
        first = (s >= 0) & (s < 0.75 / 0.7)
        d[first] = steer * np.sin(w * s[first])
        d[(s >= 0.75 / 0.7) & (s < 0.75 / 0.7 + 0.5)] = -steer
        last = (s >= 0.75 / 0.7 + 0.5) & (s < 1 / 0.7 + 0.5)
        d[last] = steer * np.sin(w * (s[last] - 0.5))
        return d
    if input in ("lane-change", "tilt-table"):
        return np.zeros_like(t)
    raise ValueError(f"stand-in: no input {input!r}")


def standin_simulate(vehicle, *, input, damper, speed=None, steer=0.0, steer_rate=0.0,
                     frequency=None, steering=None, tilt_rate=None, duration=5.0,
                     output_rate=200.0, zeta_c=None, rho=None, **_):
    t = np.arange(0.0, duration + 0.5 / output_rate, 1.0 / output_rate)
    m, a, b, L, T, h = vehicle_numbers(vehicle)
    ratio = vehicle.steering.ratio
    if input == "fishhook" and steering is None:
        # the model's two-pass run finds the dwell from the roll rate; a fixed one here
        from rollplane.steering import Fishhook
        steering = Fishhook(A=steer, speed=speed, dwell=FISHHOOK_DWELL_S)
    if steering is not None:
        speed = steering.speed
        table = steering.steer_table(duration)
        delta_sw = np.degrees(np.interp(t, table[0], table[1]))
    else:
        delta_sw = steer_profile(t, input, steer, steer_rate, frequency)
    loads = {"F": m * G * b / L / 2, "R": m * G * a / L / 2}
    columns = {"t": t, "delta_sw_deg": delta_sw}
    if input == "tilt-table":
        tilt = np.minimum(tilt_rate * t, 60.0)
        th = np.radians(tilt)
        for c in CORNERS:
            side = 1.0 if c[1] == "R" else -1.0      # tilted right side down
            columns[f"F_z{c}"] = loads[c[0]] * (np.cos(th) + side * 2 * h / T * np.sin(th))
        columns["tilt_deg"] = tilt
        zero = np.zeros_like(t)
        for name in ("a_y", "r_deg_s", "roll_deg", "beta_deg", "roll_rate_deg_s", "X", "Y",
                     "psi_deg"):
            columns[name] = zero
        return _result(columns, input, damper)
    u = speed
    wn, zeta = 2 * math.pi * ROLL_FREQUENCY_HZ, ROLL_ZETA.get(damper, 0.4)
    k_roll = math.radians(ROLL_GRADIENT_DEG_PER_G) / G          # [rad per m/s^2]
    A = np.array([[-(C_F + C_R) / (m * u), -(a * C_F - b * C_R) / (m * u) - u],
                  [-(a * C_F - b * C_R) / (YAW_INERTIA * u),
                   -(a * a * C_F + b * b * C_R) / (YAW_INERTIA * u)]])
    B = np.array([[C_F / m], [a * C_F / YAW_INERTIA]])
    x = signal.lsim((A, B, np.eye(2), np.zeros((2, 1))), np.radians(delta_sw / ratio), t)[2]
    v, r = x[:, 0], x[:, 1]
    v_dot = (A @ x.T + B @ np.radians(delta_sw / ratio)[None, :])[0]
    a_y = v_dot + u * r
    _, roll, _ = signal.lsim(([wn ** 2 * k_roll], [1.0, 2 * zeta * wn, wn ** 2]), a_y, t)
    psi = np.concatenate(([0.0], np.cumsum(0.5 * (r[1:] + r[:-1]) * np.diff(t))))
    xd, yd = u * np.cos(psi) - v * np.sin(psi), u * np.sin(psi) + v * np.cos(psi)
    integrate = lambda y: np.concatenate(([0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(t))))  # noqa: E731
    columns.update({"a_y": a_y, "r_deg_s": np.degrees(r), "roll_deg": np.degrees(roll),
                    "roll_rate_deg_s": np.gradient(np.degrees(roll), t),
                    "beta_deg": np.degrees(np.arctan2(v, u)), "psi_deg": np.degrees(psi),
                    "X": integrate(xd), "Y": integrate(yd)})
    for c in CORNERS:
        side = -1.0 if c[1] == "R" else 1.0                      # right turn loads the left
        raw = loads[c[0]] + side * (m * a_y * h / T) * (b / L if c[0] == "F" else a / L)
        columns[f"F_z{c}"] = np.maximum(raw, 0.0)
        columns[f"lift_{c}_m"] = np.maximum(-raw, 0.0) / K_T
    if input == "lane-change":
        # a perfect driver: the frame origin on the course's centreline, heading along it
        x = u * t
        y = steering.path_y(x)
        columns.update(X=x, Y=y, psi_deg=np.degrees(np.arctan(np.gradient(y, x))))
    return _result(columns, input, damper)


def _result(columns, input, damper, metadata=None):
    names = list(columns)
    series = np.column_stack([columns[n] for n in names])
    return SimulationResult(series, "ok", "", {"input": input, "damper": damper,
                                                **(metadata or {})}, {},
                            tuple((n, "-", n) for n in names))
