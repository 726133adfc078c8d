"""The default full vehicle's handling balance (issue 18, docs/handling.md "Where the default car
fails"): a road car's moderate understeer in the linear range and an understeering limit, and the
driver's feedforward lag from the two-DOF bicycle model.

References: ISO 4138's understeer gradient of a quasi-steady ramp steer against the range of
mid-size passenger cars (a few deg/g) and against the bicycle model's ``F_zf/C_f - F_zr/C_r`` of
the same tire data; the invariant of an understeering limit (the front axle's slip angle beyond
the rear's, the car ploughing, not spinning); the bicycle model's transfer function evaluated
numerically (scipy.signal on its state-space matrices), not the closed form under test.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

import rollplane
from rollplane.models import handling as mh
from rollplane.steering import KMH
from rollplane.studies import handling as study


@pytest.fixture(scope="module")
def full():
    return rollplane.load_vehicle(model="full")


@pytest.fixture(scope="module")
def statics(full):
    return mh.static_equilibrium(full)


def test_default_car_understeers_in_the_quasi_steady_ramp(full, statics):
    # ISO 4138 constant speed, slowly increasing steer: the study's quasi-steady ramp
    result = rollplane.simulate(full, input="ramp-steer", steer_rate=study.SLOW_RAMP_RATE_DEG_S,
                                speed=study.TEST_SPEED, duration=study.SLOW_RAMP_DURATION_S)
    metrics = study.ramp_steer_metrics(result, full, study.TEST_SPEED)
    gradient = metrics["understeer_gradient_deg_per_g"]
    # a mid-size car understeers moderately: 2-5 deg/g
    assert 2.0 < gradient < 5.0
    # and the full model agrees with the bicycle model of its tires within what the camber,
    # roll and load transfer add (the bicycle model has none of them)
    bicycle = math.degrees(mh.understeer_gradient(full, statics))
    assert abs(gradient - bicycle) < 0.5


def test_default_car_ploughs_at_the_limit(full):
    # a ramp past the limit at 80 km/h, held: the front axle saturates first, so the car
    # ploughs (front slip growing, a_y no longer) and does not spin
    result = rollplane.simulate(full, input="ramp-steer", steer_rate=5.0, speed=80.0 * KMH,
                                duration=40.0)
    assert result.status == "ok"
    frame = result.to_pandas()
    a_y = np.abs(frame["a_y"].to_numpy())
    front = np.abs(0.5 * (frame["alpha_FL_deg"] + frame["alpha_FR_deg"]).to_numpy())
    rear = np.abs(0.5 * (frame["alpha_RL_deg"] + frame["alpha_RR_deg"]).to_numpy())
    peak = int(np.argmax(a_y))
    assert a_y[peak] > 0.8 * 9.81                       # it reached the limit of a road tire
    assert peak < len(a_y) - 100                        # and steered on past it
    past = slice(peak, None)
    # past the limit, everywhere: the front slides more than the rear
    assert np.all(front[past] > rear[past])
    # the front's slip grows on with the steer, the rear's does not
    assert front[-1] > front[peak] + 2.0 and rear[-1] <= rear[peak] + 0.5
    assert abs(frame["beta_deg"].iloc[-1]) < 10.0


def _bicycle_lag(vehicle, statics, speed):
    """The low-frequency lag [s] of a_y behind steer of the two-DOF bicycle model, from its
    state-space matrices (states v, r) by scipy.signal: ``-phase(w) / w`` at a small ``w``."""
    stiff = [sum(abs(float(np.asarray(axle.tire_forces.tire.cornering_stiffness(load))))
                 for load in statics[i].tire_load) for i, axle in enumerate(vehicle.axles)]
    cf, cr = stiff
    a, b = vehicle.front.x, -vehicle.rear.x
    m = vehicle.total_mass
    iz = vehicle.sprung.yaw_inertia + sum(
        (axle.left.unsprung_mass + axle.right.unsprung_mass) * axle.x ** 2
        for axle in vehicle.axles)
    u = speed
    A = np.array([[-(cf + cr) / (m * u), -u - (a * cf - b * cr) / (m * u)],
                  [-(a * cf - b * cr) / (iz * u), -(a * a * cf + b * b * cr) / (iz * u)]])
    B = np.array([[cf / m], [a * cf / iz]])
    # a_y = v_dot + u r
    C = A[0:1, :] + np.array([[0.0, u]])
    D = B[0:1, :]
    w = 1e-3
    _, h = signal.freqresp(signal.StateSpace(A, B, C, D), w=[w])
    return -np.angle(h[0]) / w


@pytest.mark.parametrize("kmh", [40.0, 60.0, 90.0])
def test_driver_lag_is_the_bicycle_models_plus_the_front_relaxation(full, statics, kmh):
    speed = kmh * KMH
    d, e = mh.steer_lag_terms(full, statics)
    A, B = mh.yaw_frequency_terms(full, statics)
    lag = d * speed / (A + B * speed ** 2) - e / speed
    load = statics[0].tire_load[1]
    sigma = abs(float(full.front.tire_forces.tire.cornering_stiffness(load))) / \
        full.front.corner("right").tire.lateral_stiffness
    reference = _bicycle_lag(full, statics, speed) + sigma / speed
    assert lag == pytest.approx(reference, rel=1e-4)
    assert 0.05 < lag < 0.4        # a car's lateral response: tenths of a second
