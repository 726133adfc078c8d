"""The handling model (HANDLING.md 1-3): the checks of HANDLING.md 6 that the time domain answers.

Every expected number comes from an independent reference written here: the linear bicycle
model by hand (steady gain and understeer gradient; the two-DOF transient integrated with SciPy),
the full vehicle's own ride run (prescribed inputs, FULLCAR.md), Newton's second law on the tire
forces, and mirror symmetry. Item 6 (the Magic Formula written out) is the tires' test suite.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from oversteering_vehicle import oversteering_full_vehicle
from scipy.integrate import solve_ivp

import rollplane
from rollplane.inputs import RoundedPulse
from rollplane.models import handling
from rollplane.tires import DEFAULT_TIR, read_tir
from rollplane.steering import SteerTable
from rollplane.vehicle import Steering, TireForces, VehicleError, load_vehicle
from by_hand import static_axle_loads

G = 9.81
TIGHT = dict(rtol=1e-9, atol=1e-11)
C_ALPHA = 43000.0     # [N/rad] per tire (the default vehicle's)


def _linear(vehicle, axle, *, C_alpha=C_ALPHA, C_gamma=0.0, mu=5.0, sigma_y=None):
    old = vehicle.axle(axle).tire_forces
    return TireForces(model="linear", sigma_y=sigma_y, C_alpha=C_alpha, C_gamma=C_gamma, mu=mu,
                      load_sensitive=False, fz_nominal=old.fz_nominal,
                      lateral_stiffness=old.lateral_stiffness)


def _with_tires(vehicle, **options):
    front = dataclasses.replace(vehicle.front, tire_forces=_linear(vehicle, "front", **options))
    rear = dataclasses.replace(vehicle.rear, tire_forces=_linear(vehicle, "rear", **options))
    return vehicle.replace(front=front, rear=rear)


@pytest.fixture(scope="module")
def full():
    return load_vehicle(model="full")


@pytest.fixture(scope="module")
def bicycle_car(full):
    """HANDLING.md 6.1: linear tires, no camber stiffness, no load sensitivity, no saturation."""
    return _with_tires(full)


def _axle_loads(vehicle):
    return static_axle_loads(vehicle, G)


def _straight(speed):
    """No steering at all: a table of zeros at a held speed."""
    return SteerTable(time=np.array([0.0, 100.0]), steer=np.zeros(2), speed=speed)


def _steady(result, name, window=0.5):
    df = result.to_pandas()
    return float(df[name][df["t"] >= df["t"].iloc[-1] - window].mean())


# --- 6.1: steady yaw-rate gain of the linear bicycle ----------------------------------------------

@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_steady_yaw_gain_is_the_bicycle_models(bicycle_car, speed):
    L = bicycle_car.wheelbase
    F_zf, F_zr = _axle_loads(bicycle_car)
    K = F_zf / (2 * C_ALPHA) - F_zr / (2 * C_ALPHA)          # rad per g
    gain = (speed / L) / (1 + K * speed ** 2 / (G * L))        # r / delta [1/s]
    # a small steer: a_y about 0.4 m/s^2
    delta = 0.4 / (speed * gain)
    steer = math.degrees(delta * bicycle_car.steering.ratio)
    result = rollplane.simulate(bicycle_car, input="step-steer", steer=steer, speed=speed,
                                duration=6.0, output_rate=100)
    assert result.ok, result.message
    assert abs(_steady(result, "a_y")) <= 0.5
    r = math.radians(_steady(result, "r_deg_s"))
    assert r / delta == pytest.approx(gain, rel=0.01)
    assert r > 0   # a right steer turns right (HANDLING.md 3)


# --- 6.2: the transient of the two-DOF bicycle -----------------------------------------------------

def _bicycle_history(vehicle, speed, delta_of_t, t_eval, C_f, C_r):
    """The linear two-DOF bicycle about the frame origin (under the sprung CG): total mass ``M``,
    first moment ``S_x`` of the masses about it, yaw inertia ``I_o`` of the whole vehicle."""
    a, b = vehicle.sprung.a, vehicle.sprung.b
    M = vehicle.total_mass
    S_x = sum((axle.left.unsprung_mass + axle.right.unsprung_mass) * axle.x
              for axle in vehicle.axles)
    I_o = handling.whole_vehicle_yaw_inertia(vehicle)
    mass = np.array([[M, S_x], [S_x, I_o]])

    def rhs(t, y):
        v, r = y
        alpha_f = (v + a * r) / speed - delta_of_t(t)   # SAE: the front moving right of its heading
        alpha_r = (v - b * r) / speed
        F_f = -C_f * alpha_f
        F_r = -C_r * alpha_r
        force = np.array([F_f + F_r - M * speed * r, a * F_f - b * F_r - S_x * speed * r])
        return np.linalg.solve(mass, force)

    sol = solve_ivp(rhs, (0, t_eval[-1]), [0.0, 0.0], t_eval=t_eval, rtol=1e-10, atol=1e-12,
                    max_step=1e-3)
    return sol.y[1]


def test_step_steer_transient_is_the_bicycle_models(full):
    # roll made stiff (anti-roll bars), sigma_y small: the handling model tends to the bicycle
    stiff_bar = dataclasses.replace(full.front.anti_roll_bar, stiffness=2e6)
    car = _with_tires(full, sigma_y=0.005)
    car = car.replace(front=dataclasses.replace(car.front, anti_roll_bar=stiff_bar),
                      rear=dataclasses.replace(car.rear, anti_roll_bar=stiff_bar))
    speed = 20.0
    steer = 6.0
    result = rollplane.simulate(car, input="step-steer", steer=steer, speed=speed, duration=2.0,
                                output_rate=200)
    assert result.ok, result.message
    df = result.to_pandas()
    t = df["t"].to_numpy()
    sw = np.radians(df["delta_sw_deg"].to_numpy())
    ratio = car.steering.ratio

    def delta_of_t(time):
        return np.interp(time, t, sw) / ratio

    r_ref = _bicycle_history(car, speed, delta_of_t, t, 2 * C_ALPHA, 2 * C_ALPHA)
    r = np.radians(df["r_deg_s"].to_numpy())
    assert np.max(np.abs(r - r_ref)) < 0.03 * np.max(np.abs(r_ref))


# --- 6.4: straight running; a bump under both front wheels ----------------------------------------

def test_straight_at_speed_without_steer_stays_straight(full):
    result = rollplane.simulate(full, steering=_straight(25.0), duration=2.0, output_rate=100)
    assert result.ok
    for name in ("r_deg_s", "v", "Y", "psi_deg", "roll_deg", "beta_deg"):
        assert np.max(np.abs(result[name])) < 1e-9, name
    np.testing.assert_allclose(result["u"], 25.0, atol=1e-9)


def _front_bump_runs(vehicle, speed):
    ride = rollplane.simulate(vehicle, input="bump", wheel="front", speed=speed, duration=1.5,
                              **TIGHT)
    steered = rollplane.simulate(vehicle, steering=_straight(speed), duration=1.5,
                                 road=RoundedPulse(amplitude=0.05, length=0.4, wheel="front"),
                                 **TIGHT)
    assert ride.ok and steered.ok
    return ride, steered


def _signed_peak(result, name):
    return result[name][np.argmax(np.abs(result[name]))]


@pytest.mark.parametrize("speed", [20.0, 30.0])
def test_bump_under_both_front_wheels_gives_the_full_vehicles_heave_and_pitch(full, speed):
    """HANDLING.md 6.4 at road speeds (72 and 108 km/h): the peaks to 1 %."""
    ride, steered = _front_bump_runs(full, speed)
    for name in ("z_s", "pitch_deg"):
        assert _signed_peak(steered, name) == pytest.approx(_signed_peak(ride, name),
                                                            rel=0.01), name
    assert np.max(np.abs(steered["roll_deg"])) < 1e-9


def test_front_bump_at_low_speed_differs_only_by_the_lateral_tire(full):
    """At 10 m/s the slip tire, relaxing over ``sigma_y = 0.43 m`` (comparable with the bump's
    ``x_d = 0.4 m``), is not the paper's spring ``K_tl`` on the scrub ``s``, and the peaks move by
    1.0 % (heave) and 1.6 % (pitch), hence 2 % here. That the lateral tire is the whole
    difference: with both lateral elements made negligible (``K_tl`` and ``C_alpha`` 1 N/m,
    1 N/rad) the two models' heave and pitch histories agree to 1e-6 of their peaks."""
    ride, steered = _front_bump_runs(full, 10.0)
    for name in ("z_s", "pitch_deg"):
        scale = np.max(np.abs(ride[name]))
        assert _signed_peak(steered, name) == pytest.approx(_signed_peak(ride, name),
                                                            rel=0.02), name
        assert np.max(np.abs(steered[name] - ride[name])) < 0.03 * scale, name

    def without_lateral_tire(axle):
        def corner(c):
            return dataclasses.replace(c, tire=dataclasses.replace(c.tire, lateral_stiffness=1.0))
        forces = TireForces(model="linear", sigma_y=None, C_alpha=1.0, C_gamma=0.0, mu=5.0,
                            load_sensitive=False, fz_nominal=axle.tire_forces.fz_nominal,
                            lateral_stiffness=1.0)
        return dataclasses.replace(axle, left=corner(axle.left), right=corner(axle.right),
                                   tire_forces=forces)

    bare = full.replace(front=without_lateral_tire(full.front),
                        rear=without_lateral_tire(full.rear))
    ride, steered = _front_bump_runs(bare, 10.0)
    for name in ("z_s", "pitch_deg", "z_uFL", "z_uRL"):
        scale = np.max(np.abs(ride[name]))
        assert np.max(np.abs(steered[name] - ride[name])) < 1e-6 * scale, name


# --- 6.5: a left and a right step steer mirror each other ------------------------------------------

def test_left_and_right_step_steers_mirror_each_other(full):
    kwargs = dict(input="step-steer", speed=22.0, duration=2.5, output_rate=200, **TIGHT)
    right = rollplane.simulate(full, steer=40.0, **kwargs)
    left = rollplane.simulate(full, steer=-40.0, **kwargs)
    assert right.ok and left.ok
    assert np.max(right["r_deg_s"]) > 5.0
    for name in ("r_deg_s", "roll_deg", "a_y", "Y", "v", "beta_deg"):
        scale = np.max(np.abs(right[name]))
        np.testing.assert_allclose(left[name], -right[name], rtol=0, atol=1e-6 * scale,
                                   err_msg=name)
    for l_name, r_name in (("camber_FL_deg", "camber_FR_deg"), ("F_zFL", "F_zFR"),
                           ("F_zRL", "F_zRR"), ("camber_RL_deg", "camber_RR_deg")):
        scale = np.max(np.abs(right[l_name]))
        np.testing.assert_allclose(left[l_name], right[r_name], rtol=0, atol=1e-6 * scale,
                                   err_msg=l_name)
    np.testing.assert_allclose(left["pitch_deg"], right["pitch_deg"], rtol=0,
                               atol=1e-6 * np.max(np.abs(right["pitch_deg"])))


# --- 6.7: the steady cornering balance ----------------------------------------------------------

def test_steady_cornering_balances_the_tire_forces(bicycle_car):
    speed = 20.0
    result = rollplane.simulate(bicycle_car, input="step-steer", steer=4.0, speed=speed,
                                duration=8.0, output_rate=50, **TIGHT)
    assert result.ok
    last = result.to_pandas().iloc[-1]
    weight = bicycle_car.total_mass * G
    a_y = last["a_y"]
    assert a_y > 0.2

    def lateral(c):     # the tire's force in the vehicle frame
        d = math.radians(last[f"delta_{c}_deg"])
        return last[f"F_x{c}"] * math.sin(d) + last[f"F_y{c}"] * math.cos(d)

    front = lateral("FL") + lateral("FR")
    rear = lateral("RL") + lateral("RR")
    M = bicycle_car.total_mass
    assert abs(front + rear - M * a_y) < 1e-6 * weight
    # the lever rule about the mass centre of the whole vehicle
    a, b = bicycle_car.sprung.a, bicycle_car.sprung.b
    S_x = sum((axle.left.unsprung_mass + axle.right.unsprung_mass) * axle.x
              for axle in bicycle_car.axles)
    x_cg = S_x / M
    L = a + b
    assert abs(front - M * a_y * (b + x_cg) / L) < 1e-6 * weight
    assert abs(rear - M * a_y * (a - x_cg) / L) < 1e-6 * weight


# --- the tire's sign, proved ----------------------------------------------------------------------

@pytest.fixture(scope="module")
def mf_car(full):
    tire = read_tir(DEFAULT_TIR)
    forces = TireForces(model="magic-formula", sigma_y=None, file=DEFAULT_TIR,
                        magic_formula_tire=tire)
    return full.replace(front=dataclasses.replace(full.front, tire_forces=forces),
                        rear=dataclasses.replace(full.rear, tire_forces=forces))


@pytest.mark.parametrize("tire", ["linear", "magic-formula"])
def test_a_tire_sliding_right_gets_a_force_to_the_left(full, mf_car, tire):
    car = full if tire == "linear" else mf_car
    x0 = handling.initial_state(speed=20.0)
    x0[handling.X_V] = 0.5          # the whole car sliding to the right (SAE y)
    result = rollplane.simulate(car, steering=_straight(20.0), duration=0.05, initial_state=x0,
                                output_rate=1000)
    assert result.ok
    last = result.to_pandas().iloc[-1]
    for c in handling.CORNERS:
        assert last[f"F_y{c}"] < -100.0, c          # SAE: negative is to the left
        assert last[f"alpha_{c}_deg"] > 0.0, c      # SAE slip angle: moving right of heading
    # and the forces slow the slide
    assert result["v"][-1] < 0.5


# --- runs that end early; bad input ---------------------------------------------------------------

def test_a_run_that_spins_out_ends_cleanly_with_its_samples(tmp_path):
    # the default car's data before issue 18 (it spun; the default car now ploughs)
    full = oversteering_full_vehicle(tmp_path)
    result = rollplane.simulate(full, input="step-steer", steer=90.0, speed=25.0, duration=6.0,
                                output_rate=100)
    assert result.status == "spun out"
    assert "spun out" in result.message
    beta = result["beta_deg"]
    assert len(beta) > 50 and np.all(np.isfinite(beta))
    assert np.max(np.abs(beta)) <= handling.DEFAULT_SPIN_BETA_DEG + 1.0
    assert result["t"][-1] < 6.0


def test_bad_steering_calls_are_one_line_errors(full):
    with pytest.raises(ValueError, match="full vehicle"):
        rollplane.simulate(load_vehicle(), input="step-steer", steer=10.0)
    with pytest.raises(ValueError, match="speed"):
        rollplane.simulate(full, input="step-steer", steer=10.0, speed=0.0)
    with pytest.raises(ValueError, match="steer"):
        rollplane.simulate(full, input="step-steer")
    with pytest.raises(ValueError, match="amplitude"):
        rollplane.simulate(full, input="step-steer", steer=10.0, amplitude=0.02)
    with pytest.raises(ValueError, match="steer"):
        rollplane.simulate(full, input="bump", steer=10.0)
    bare = full.replace(front=dataclasses.replace(full.front, tire_forces=None),
                        rear=dataclasses.replace(full.rear, tire_forces=None))
    with pytest.raises(VehicleError, match="tire_forces"):
        rollplane.simulate(bare, input="step-steer", steer=10.0)
    bad_ratio = dataclasses.replace(full, steering=Steering(ratio=0.0, ackermann=0.0))
    with pytest.raises(ValueError, match="steering.ratio"):
        rollplane.simulate(bad_ratio, input="step-steer", steer=10.0)


# --- 6.3: one answer from two models --------------------------------------------------------------

def _light_unsprung(vehicle):
    """The vehicle with (nearly) massless wheels: MODEL.md 5 puts the prescribed lateral load
    ``m_s a_y`` on the sprung mass only, the steered model on every mass."""
    def corner(c):
        return dataclasses.replace(c, unsprung_mass=2.0, unsprung_roll_inertia=0.05)

    def axle(a):
        return dataclasses.replace(a, left=corner(a.left), right=corner(a.right))

    return vehicle.replace(front=axle(vehicle.front), rear=axle(vehicle.rear))


@pytest.fixture(scope="module")
def light_car(full):
    return _with_tires(_light_unsprung(full))


def _steady_and_prescribed(vehicle, steer):
    """The steered car's steady right turn (the last 0.5 s of a 6-s step steer) and the
    prescribed-``a_y`` full vehicle at the same centripetal acceleration (its last 0.5 s)."""
    steered = rollplane.simulate(vehicle, input="step-steer", steer=steer, speed=22.0,
                                 duration=6.0, output_rate=100, **TIGHT)
    assert steered.ok
    last = steered.to_pandas().iloc[-50:].mean()
    prescribed = rollplane.simulate(vehicle, input="lateral", a_max=last["a_y"], speed=22.0,
                                    duration=6.0, **TIGHT)
    return last, prescribed.to_pandas().iloc[-500:].mean()


MIRRORED = (("FL", "FR"), ("FR", "FL"), ("RL", "RR"), ("RR", "RL"))


def test_steady_cornering_rolls_and_cambers_as_the_prescribed_full_vehicle(light_car):
    """A right turn at centripetal ``a`` is MODEL.md's prescribed ``a_y = a`` (a left turn)
    mirrored (HANDLING.md 1). The paper's model has no lateral body coordinate: the body is held
    sideways at its roll centre Rc, which takes the lateral load there, so the roll centre's share
    of the load transfer, ``m_s a h_Rc / T``, never reaches its tires. The steered car's tires
    carry all of it: 10.7 % more load transfer, so more tire deflection, which rolls the body
    (about a fifth of its roll at the paper's ``K_t``): the 2.1 % roll and 2-3 % camber the two
    differ by at any ``a`` (docs/handling.md), hence 3 % and 4 % here (HANDLING.md 6.3 asks 2 %;
    the next test removes the cause and meets it)."""
    last, ref = _steady_and_prescribed(light_car, 25.0)
    assert last["a_y"] > 3.0
    assert last["roll_deg"] < 0 < ref["roll_deg"]
    assert -last["roll_deg"] == pytest.approx(ref["roll_deg"], rel=0.03)
    for c, mirror in MIRRORED:
        assert last[f"camber_{c}_deg"] == pytest.approx(ref[f"camber_{mirror}_deg"], rel=0.04), c
    # the steered tires carry the roll centre's share of the load transfer: more than the paper's
    transfer = sum(last[f"F_z{c}"] - last[f"F_z{m}"] for c, m in (("FL", "FR"), ("RL", "RR")))
    transfer_ref = sum(ref[f"F_t{m}"] - ref[f"F_t{c}"] for c, m in (("FL", "FR"), ("RL", "RR")))
    assert transfer > 1.05 * transfer_ref > 0


def test_steady_cornering_on_stiff_tires_rolls_as_the_prescribed_full_vehicle(light_car):
    """HANDLING.md 6.3 at its 2 %: the tires' vertical deflection (their stiffness ``K_t`` x 100)
    no longer rolls the body, so the load transfer the paper's tires miss no longer matters and
    the two models agree (0.3 % roll, camber within 0.7 %, measured)."""
    def stiff(axle):
        def corner(c):
            return dataclasses.replace(c, tire=dataclasses.replace(
                c.tire, vertical_stiffness=100.0 * c.tire.vertical_stiffness))
        return dataclasses.replace(axle, left=corner(axle.left), right=corner(axle.right))

    vehicle = light_car.replace(front=stiff(light_car.front), rear=stiff(light_car.rear))
    last, ref = _steady_and_prescribed(vehicle, 10.0)
    assert last["a_y"] > 1.0
    assert -last["roll_deg"] == pytest.approx(ref["roll_deg"], rel=0.02)
    for c, mirror in MIRRORED:
        assert last[f"camber_{c}_deg"] == pytest.approx(ref[f"camber_{mirror}_deg"], rel=0.02), c


def _ground_moment(vehicle, last, g_z, g_y, a_y):
    """Both sides of Newton's moment balance about the x axis on the ground for a vehicle at
    rest in its frame (steady): the tire loads' moment (vertical load at the contact patch, the
    lateral force at the patch's height, R below the wheel centre along the wheel plane, MODEL.md
    4.2) and the masses' (weight with components ``g_z`` down and ``g_y`` to the right; the
    centripetal ``a_y`` to the right), in the rear view's (y right, z up) sense."""
    from rollplane import kinematics as kin
    from rollplane.models import fullcar

    rcy, rcz = fullcar.roll_axis(vehicle)
    g0y, g0z = vehicle.sprung.cg
    Gy, Gz, _, _ = kin.chassis_point(g0y, g0z, rcy, rcz, last["z_s"], last["phi_s"], True)
    loads = 0.0
    masses = vehicle.sprung.mass * (g_z * Gy + (g_y - a_y) * Gz)
    for axle, (cl, cr) in zip(vehicle.axles, (("FL", "FR"), ("RL", "RR"))):
        for side, c in (("left", cl), ("right", cr)):
            corner = axle.corner(side)
            y0, z0 = corner.hard_points.wheel_centre
            d = math.radians(last[f"delta_{c}_deg"])
            lateral = last[f"F_x{c}"] * math.sin(d) + last[f"F_y{c}"] * math.cos(d)
            height = z0 + last[f"z_u{c}"] - corner.tire.radius * math.cos(last[f"phi_{c}"])
            loads += last[f"F_z{c}"] * (y0 + last[f"s_{c}"]) - lateral * height
            masses += corner.unsprung_mass * (g_z * (y0 + last[f"y_u{c}"])
                                              + (g_y - a_y) * (z0 + last[f"z_u{c}"]))
    return loads, masses


def test_steady_cornering_tire_loads_balance_the_moments_about_the_ground(bicycle_car):
    """The lateral load transfer of a steady turn is Newton's, not the paper's: its body, having no
    lateral coordinate, is held sideways at its roll centre (a reaction that model does not
    report), so its load transfer is not compared here (docs/handling.md)."""
    result = rollplane.simulate(bicycle_car, input="step-steer", steer=25.0, speed=22.0,
                                duration=6.0, output_rate=100, **TIGHT)
    last = result.to_pandas().iloc[-1]
    loads, masses = _ground_moment(bicycle_car, last, G, 0.0, last["a_y"])
    assert abs(masses) > 2000.0
    assert loads == pytest.approx(masses, rel=0.01)


@pytest.fixture(scope="module")
def tilt_run(full):
    return rollplane.simulate(full, input="tilt-table", tilt_rate=2.0, duration=30.0,
                              output_rate=100)


def test_tilt_table_loads_balance_the_tilted_weight(full, tilt_run):
    df = tilt_run.to_pandas()
    last = df[df["t"] <= 10.0].iloc[-1]          # 20 deg, slowly: quasi-static
    beta = math.radians(last["tilt_deg"])
    assert beta == pytest.approx(math.radians(20.0))
    M = full.total_mass
    loads = sum(last[f"F_z{c}"] for c in handling.CORNERS)
    lateral = sum(last[f"F_y{c}"] for c in handling.CORNERS)
    assert loads == pytest.approx(M * G * math.cos(beta), rel=1e-4)
    assert lateral == pytest.approx(-M * G * math.sin(beta), rel=1e-4)
    moment_loads, moment_masses = _ground_moment(full, last, G * math.cos(beta),
                                                 G * math.sin(beta), 0.0)
    assert moment_loads == pytest.approx(moment_masses, rel=0.003)


def test_tilt_table_threshold_is_below_ssf_and_the_run_ends_rolled_over(full, tilt_run):
    """HANDLING.md 5: the first wheel lifts below the static stability factor T / 2h (the roll,
    the wheels' and tires' lateral compliance move the CG toward the low side); past it the
    vehicle tips over and the run says so."""
    assert tilt_run.status == "rolled over", tilt_run.message
    df = tilt_run.to_pandas()
    lifted = (df[[f"contact_{c}" for c in handling.CORNERS]] < 0.5).any(axis=1)
    assert lifted.any()
    ratio = math.tan(math.radians(df["tilt_deg"][lifted].iloc[0]))
    ssf = 2 * full.front.half_track / (2 * full.sprung.cg[1])
    assert 0.6 * ssf < ratio < ssf


# --- the planar coupling against its SymPy derivation --------------------------------------------

@pytest.fixture(scope="module")
def planar_reference():
    from reference.sympy_planar import planar_terms

    return planar_terms(5)


def _bodies(vehicle, x):
    """Masses, stations, lateral positions and their Jacobians by ``q`` at state ``x``, from the
    kinematics alone (MODEL.md 4, FULLCAR.md 2): the sprung CG and the four wheel centres."""
    from rollplane import kinematics as kin
    from rollplane.models import corner, fullcar

    z_s, theta, phi = x[0], x[1], x[2]
    rcy, rcz = fullcar.roll_axis(vehicle)
    g0y, g0z = vehicle.sprung.cg
    Gy, Gz, Gy_p, _ = kin.chassis_point(g0y, g0z, rcy, rcz, z_s, phi, True)
    m, xs, ys, J = [vehicle.sprung.mass], [0.0], [Gy], [[0, 0, Gy_p, 0, 0, 0, 0]]
    for a, axle in enumerate(vehicle.axles):
        geos = corner.side_geometries(axle)
        z_a = z_s - axle.x * math.sin(theta)
        for side in range(2):
            k = 2 * a + side
            out = kin.side_kinematics(geos[side], z_a, phi, x[3 + k], 0.0, 0.0, 0.0, True)
            row = [out[3], -axle.x * math.cos(theta) * out[3], out[4], 0, 0, 0, 0]
            row[3 + k] = out[5]
            m.append(axle.corner(("left", "right")[side]).unsprung_mass)
            xs.append(axle.x)
            ys.append(out[1])
            J.append(row)
    return dict(m=m, x=xs, y=ys, J=J), Gz


def test_planar_coupling_is_its_sympy_derivation(bicycle_car, planar_reference):
    from rollplane import solve

    spec = solve.prepare(bicycle_car, steering=_straight(20.0), duration=1.0)
    params = spec.params.copy()
    params[handling.H_SPEED_MODE] = handling.SPEED_COAST   # no longitudinal demand
    spec = dataclasses.replace(spec, params=params)
    rng = np.random.default_rng(18)
    for _ in range(3):
        x = np.zeros(handling.N_STATE)
        x[:7] = rng.normal(0, 1, 7) * [0.02, 0.01, 0.05, 0.02, 0.02, 0.02, 0.02]
        x[10:17] = rng.normal(0, 1, 7) * [0.2, 0.1, 0.3, 0.3, 0.3, 0.3, 0.3]
        u, v, r = 15.0 + 10 * rng.random(), rng.normal(0, 1), rng.normal(0, 0.5)
        moving = x.copy()
        moving[handling.X_U:handling.X_R + 1] = (u, v, r)
        mass, rhs = handling.system_matrices(spec, moving)
        _, rhs_still = handling.system_matrices(spec, x)     # u = v = r = 0: tires carry nothing
        values, Gz = _bodies(bicycle_car, x)
        values.update(q_dot=x[10:17], u=u, v=v, r=r, I_z=bicycle_car.sprung.yaw_inertia,
                      I_xz=bicycle_car.sprung.roll_yaw_product)
        ref_mass, ref_velocity = planar_reference(values)
        # FULLCAR.md 5's pitch rule for the computed a_x = u_dot - v r (not in the Lagrangian)
        m_zG = bicycle_car.sprung.mass * Gz
        ref_mass[1, 7] += m_zG
        ref_velocity[1] -= m_zG * v * r
        scale = np.max(np.abs(ref_mass[7:, 7:]))
        np.testing.assert_allclose(mass[7:, :], ref_mass[7:, :], rtol=0, atol=1e-9 * scale)
        np.testing.assert_allclose(mass[:, 7:], ref_mass[:, 7:], rtol=0, atol=1e-9 * scale)
        np.testing.assert_allclose(rhs - rhs_still, -ref_velocity, rtol=1e-8,
                                   atol=1e-8 * np.max(np.abs(ref_velocity)))


# --- the command line -----------------------------------------------------------------------------

def test_cli_simulate_step_steer_writes_its_folder_and_refuses_a_half_car(tmp_path, capsys):
    import json

    from rollplane.cli import main

    out = tmp_path / "step"
    assert main(["simulate", "--model", "full", "--input", "step-steer", "--steer", "20",
                 "--speed", "22", "--duration", "2", "--out", str(out)]) == 0
    peaks = json.loads((out / "peaks.json").read_text())
    assert peaks["r_deg_s"] > 0 and peaks["roll_deg"] < 0     # a right turn rolls left side down
    assert "yaw rate" in capsys.readouterr().out
    half = tmp_path / "half"
    assert main(["simulate", "--input", "step-steer", "--steer", "20", "--out", str(half)]) == 1
    assert "full vehicle" in capsys.readouterr().err
    assert not half.exists()
    assert main(["simulate", "--model", "full", "--input", "bump", "--steer", "3", "--out",
                 str(half)]) == 1
    assert "--steer" in capsys.readouterr().err


def _first_lift_row(result):
    df = result.to_pandas()
    lifted = (df[[f"contact_{c}" for c in handling.CORNERS]] < 0.5).any(axis=1)
    assert lifted.any()
    return df[lifted].iloc[0]


def test_tilt_table_lifts_before_the_steady_turn_because_the_table_unloads_the_springs(
        bicycle_car):
    """HANDLING.md 6.3's tilt half, as far as it holds (docs/handling.md, (d)): the table holds the
    car at ``g cos(beta)`` on springs preloaded for ``g``, so the body rises and the high side
    lifts at a lower ratio than in a slow ramp steer at ``g``; both below SSF."""
    tilt = _first_lift_row(rollplane.simulate(bicycle_car, input="tilt-table", tilt_rate=1.0,
                                              duration=120.0, output_rate=20))
    ramp = _first_lift_row(rollplane.simulate(bicycle_car, input="ramp-steer", steer_rate=1.0,
                                              speed=22.2, duration=240.0, output_rate=20))
    tilt_ratio = math.tan(math.radians(tilt["tilt_deg"]))
    ramp_ratio = ramp["a_y"] / bicycle_car.gravity
    ssf = bicycle_car.front.half_track / bicycle_car.sprung.cg[1]
    assert tilt_ratio < ramp_ratio < ssf
    assert tilt["z_s"] > ramp["z_s"] + 0.03
