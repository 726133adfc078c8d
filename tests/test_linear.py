"""Tests of rollplane.linear (linearization, modes, frequency responses) and the modes/frf commands.

Tiers: independent references (hand formulas from Table 1 / MODEL.md 3, the SymPy reference of the
paper preset, describing-function closed forms, the nonlinear simulation); physical invariants
(mirror symmetry, translation invariance, zero damping); numerics (finite-difference convergence).
"""
from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pandas as pd
import pytest

import rollplane
from rollplane import damper as damper_mod
from rollplane import linear
from rollplane.models import halfcar as model
from rollplane.cli import main
from rollplane.inputs import RoadProfile, rounded_pulse, rounded_step
from rollplane.linear import (EXCITATIONS, STATE_NAMES, describing_function_coefficient,
                              frequency_response, linear_damper, linearize, modes,
                              operating_point)

# Table 1 of the paper (MODEL.md 3.1) and the MODEL.md 3.2 check value of the motion ratio
M_S, M_U = 878.76, 42.27          # [kg]
K_S, K_T = 38404.0, 200e3         # [N/m]
K_TB, L_T = 560.0, 0.15           # [N m/rad], [m]
ARB_LINK_RATIO = 0.60             # l_OTs / l_OP, MODEL.md 3.2
MOTION_RATIO = 0.738              # -dl/dz_u at design, MODEL.md 3.2 check value
C_CRIT = 11978.0                  # [N s/m]
C_S = 3593.4                      # [N s/m]
TWO_PI = 2.0 * math.pi

PRESETS = ("exact", "paper")


@pytest.fixture(scope="module")
def vehicle():
    return rollplane.load_vehicle()


@pytest.fixture(scope="module")
def linear_models(vehicle):
    return {preset: linearize(vehicle, preset=preset, outputs=linear.OUTPUT_NAMES)
            for preset in PRESETS}


def _modes_by_name(found):
    return {mode.name: mode for mode in found}


# ---------------------------------------------------------------------------------------------
# independent references
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("preset", PRESETS)
def test_frequencies_match_quarter_car_hand_formulas(vehicle, preset):
    # wheel rate K_w = K_s MR^2; ride rate = K_w in series with K_t, on half the sprung mass;
    # hop: the unsprung mass between K_w and K_t (body still). Anti-phase hop adds the bar's rate
    # at the wheel, 2 K_tb (r / L_T)^2 with r ~ l_OTs/l_OP (the lower arm is nearly horizontal).
    wheel_rate = K_S * MOTION_RATIO ** 2
    ride_rate = wheel_rate * K_T / (wheel_rate + K_T)
    bar_rate = 2.0 * K_TB * (ARB_LINK_RATIO / L_T) ** 2
    hand = {"heave": math.sqrt(ride_rate / (M_S / 2.0)) / TWO_PI,
            "hop_in_phase": math.sqrt((wheel_rate + K_T) / M_U) / TWO_PI,
            "hop_anti_phase": math.sqrt((wheel_rate + K_T + bar_rate) / M_U) / TWO_PI}
    found = _modes_by_name(modes(vehicle, preset=preset))
    assert set(found) == {"heave", "roll", "hop_in_phase", "hop_anti_phase"}
    for name, f_hand in hand.items():
        assert found[name].natural_frequency == pytest.approx(f_hand, rel=0.10), name
    # ordering that the hand formulas imply
    assert found["hop_in_phase"].natural_frequency < found["hop_anti_phase"].natural_frequency


def test_paper_preset_linearization_matches_sympy_reference(linear_models):
    from reference.sympy_paper import build_paper_reference, default_data

    ref = build_paper_reference(default_data(C_c=C_S, rho=1.0))   # linear damper C_s
    mass = ref.mass_matrix(np.zeros(4))
    zero = np.zeros(4)

    def generalized(q=zero, q_dot=zero, z0=(0.0, 0.0), z0_dot=(0.0, 0.0), a_y=0.0):
        return ref.generalized_forces(q, q_dot, z0=z0, z0_dot=z0_dot, a_y=a_y)

    h = 1e-6
    stiffness = np.column_stack([(generalized(q=h * e) - generalized(q=-h * e)) / (2 * h)
                                 for e in np.eye(4)])
    damping = np.column_stack([(generalized(q_dot=h * e) - generalized(q_dot=-h * e)) / (2 * h)
                               for e in np.eye(4)])
    road = np.column_stack([(generalized(z0=h * e) - generalized(z0=-h * e)) / (2 * h)
                            for e in np.eye(2)])
    road_rate = np.column_stack([(generalized(z0_dot=h * e) - generalized(z0_dot=-h * e)) / (2 * h)
                                 for e in np.eye(2)])
    lateral = ((generalized(a_y=h) - generalized(a_y=-h)) / (2 * h))[:, None]
    a_ref = np.linalg.solve(mass, np.hstack((stiffness, damping)))
    b_ref = np.linalg.solve(mass, np.hstack((road, road_rate, lateral)))

    lm = linear_models["paper"]
    a_dyn, b_dyn = lm.A[4:], lm.B[4:]
    assert np.max(np.abs(a_dyn - a_ref)) < 1e-6 * np.max(np.abs(a_ref))
    assert np.max(np.abs(b_dyn - b_ref)) < 1e-6 * np.max(np.abs(b_ref))
    assert np.allclose(lm.mass_matrix, mass, rtol=0, atol=1e-9 * np.max(mass))


@pytest.mark.parametrize("amplitude", [0.01, 0.3, 2.0])
@pytest.mark.parametrize("zeta_c, rho", [(0.1, 5.0), (0.2, 2.0)])
def test_describing_function_of_bilinear_damper_is_energy_equivalent(zeta_c, rho, amplitude):
    d = damper_mod.bilinear(zeta_c, rho, C_CRIT)
    closed_form = zeta_c * C_CRIT * (1.0 + rho) / 2.0            # MODEL.md 3.3
    assert describing_function_coefficient(d, amplitude) == pytest.approx(closed_form, rel=1e-12)
    assert linear_damper(d).origin_slopes() == pytest.approx((closed_form, closed_form),
                                                            rel=1e-12)


def test_describing_function_of_blow_off_damper_hand_formula():
    # symmetric two-stage damper = c2 v + (c1 - c2) sat(v); the describing function of a unit
    # saturation at v_k is (2/pi)(asin r + r sqrt(1 - r^2)), r = v_k / V
    c1, c2, knee = 4000.0, 1000.0, 0.1
    d = damper_mod.multistage(c1, knee, c2, c1, knee, c2)
    for amplitude in (0.05, 0.1, 0.15, 0.5, 3.0):
        r = min(1.0, knee / amplitude)
        hand = c2 + (c1 - c2) * 2.0 / math.pi * (math.asin(r) + r * math.sqrt(1.0 - r * r))
        assert describing_function_coefficient(d, amplitude) == pytest.approx(hand, rel=1e-10)
    lm_small = linearize(damper=d, outputs=["roll_deg"])
    lm_large = linearize(damper=d, outputs=["roll_deg"], velocity_amplitude=0.5)
    assert lm_small.dampers["right"]["linear_coefficient_N_s_m"] == pytest.approx(c1)
    assert lm_large.dampers["right"]["linear_coefficient_N_s_m"] == pytest.approx(
        describing_function_coefficient(d, 0.5))
    # less damping at large amplitude: every damping ratio drops
    small = _modes_by_name(modes(lm_small))
    large = _modes_by_name(modes(lm_large))
    assert all(large[name].damping_ratio < small[name].damping_ratio for name in small)


@pytest.mark.parametrize("preset", PRESETS)
def test_operating_point_under_lateral_acceleration_matches_simulated_steady_state(preset):
    a_y = 3.0
    point = operating_point(preset=preset, a_y=a_y)
    run = rollplane.simulate(preset=preset, input="lateral", a_max=a_y, duration=8.0)
    assert run.ok
    for name in ("roll_deg", "camber_L_deg", "camber_R_deg", "F_tL", "F_tR"):
        assert point.outputs[name] == pytest.approx(run.tail_mean(name, 0.5), rel=1e-4), name
    assert point.outputs["roll_deg"] > 0.5          # a_y > 0: right side down (MODEL.md 2)
    assert point.residual < 1e-9


def test_static_operating_point_is_the_design_position():
    for preset in PRESETS:
        point = operating_point(preset=preset)
        assert max(abs(point.state[name]) for name in STATE_NAMES) < 1e-12


# ---------------------------------------------------------------------------------------------
# against the nonlinear simulation
# ---------------------------------------------------------------------------------------------

def _relative_error(linear_signal, nonlinear_signal):
    return np.max(np.abs(linear_signal - nonlinear_signal)) / np.max(np.abs(nonlinear_signal))


# each disturbance with the signals it excites at first order (on a symmetric vehicle heave
# does not roll and roll does not heave; those responses are second order, ~1e-9)
DISTURBANCES = {
    "heave": ({"z_s": 1e-3}, ("z_s", "z_uL", "z_uR", "z_s_ddot", "camber_L_deg", "camber_R_deg")),
    "roll": ({"phi_s": math.radians(0.01)},
             ("phi_s", "z_uL", "z_uR", "roll_deg", "camber_L_deg", "camber_R_deg")),
}


def _free_response_errors(vehicle, preset, damper, disturbance, scale=1.0):
    lm = linearize(vehicle, preset=preset, damper=damper,
                   outputs=["z_s_ddot", "roll_deg", "camber_L_deg", "camber_R_deg"])
    values, signals = DISTURBANCES[disturbance]
    deviation = lm.state_vector(**{name: scale * v for name, v in values.items()})
    run = rollplane.simulate(vehicle, preset=preset, input="none", damper=damper,
                             initial_state=deviation, duration=2.0, output_rate=500.0,
                             rtol=1e-10, atol=1e-14)
    assert run.ok
    response = lm.free_response(deviation, run.time)
    return {name: _relative_error(response[name], run[name]) for name in signals}


@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("damper_name", ["linear", "bilinear_0.1_5"])
@pytest.mark.parametrize("disturbance", list(DISTURBANCES))
def test_free_response_matches_nonlinear_simulation(vehicle, preset, damper_name, disturbance):
    # the nonlinear run uses the same energy-equivalent linear damper (MODEL.md 3.3)
    equivalent = linear_damper(vehicle.dampers[damper_name])
    errors = _free_response_errors(vehicle, preset, equivalent, disturbance)
    assert max(errors.values()) < 0.01, errors


def test_free_response_error_is_second_order_in_the_disturbance(vehicle):
    # the remaining difference is the model's own nonlinearity: it halves with the disturbance
    big = _free_response_errors(vehicle, "exact", "linear", "heave", scale=1.0)
    small = _free_response_errors(vehicle, "exact", "linear", "heave", scale=0.5)
    for name in big:
        assert 1.7 < big[name] / small[name] < 2.3, name


@pytest.mark.parametrize("preset", PRESETS)
def test_road_and_lateral_inputs_match_nonlinear_simulation(vehicle, preset):
    lm = linearize(vehicle, preset=preset,
                   outputs=["z_s_ddot", "roll_deg", "camber_L_deg", "camber_R_deg", "nlt"])
    speed, amplitude, length = 3.0, 1e-3, 0.4
    run = rollplane.simulate(vehicle, preset=preset, input="bump", amplitude=amplitude,
                             speed=speed, duration=2.0, rtol=1e-9, atol=1e-12)
    road = np.array([rounded_pulse(t, amplitude, length, speed) for t in run.time])
    response = lm.forced_response(run.time, {"z_0R": road[:, 0], "z_0R_dot": road[:, 1]})
    for name in ("z_s", "roll_deg", "camber_L_deg", "z_s_ddot"):
        assert _relative_error(response[name], run[name]) < 0.01, name
    assert _relative_error(np.abs(response["nlt"]), run["nlt"]) < 0.01

    a_max, sigma = 0.05, 10.0
    run = rollplane.simulate(vehicle, preset=preset, input="lateral", a_max=a_max, sigma=sigma,
                             duration=2.0, rtol=1e-9, atol=1e-12)
    a_y = np.array([rounded_step(t, a_max, sigma) for t in run.time])
    response = lm.forced_response(run.time, {"a_y": a_y})
    # (heave under a_y is second order, the jacking of the asymmetric kinematics: not compared)
    for name in ("roll_deg", "camber_L_deg", "camber_R_deg"):
        assert _relative_error(response[name], run[name]) < 0.01, name


@pytest.mark.parametrize("frequency", [1.2, 11.0])
def test_frequency_response_matches_sinusoidal_nonlinear_simulation(vehicle, frequency):
    # a 1 mm sine under the left wheel only; fit the steady state of the nonlinear run
    speed, amplitude, duration = 10.0, 1e-3, 5.0
    wavelength = speed / frequency
    x = np.arange(0.0, speed * duration + 1.0, wavelength / 200.0)
    k = TWO_PI / wavelength
    profile = RoadProfile(x=x, z_left=amplitude * np.sin(k * x), z_right=np.zeros_like(x),
                          slope_left=amplitude * k * np.cos(k * x), slope_right=np.zeros_like(x))
    run = rollplane.simulate(vehicle, input="road", road=profile, speed=speed, duration=duration,
                             rtol=1e-9, atol=1e-12, output_rate=1000.0)
    assert run.ok
    lm = linearize(vehicle, outputs=["z_s_ddot", "roll_deg"])
    response = frequency_response(lm, [frequency], excitations=["left"])
    tail = run.time >= duration - 2.0
    t = run.time[tail]
    basis = np.column_stack((np.sin(TWO_PI * frequency * t), np.cos(TWO_PI * frequency * t),
                             np.ones_like(t)))
    for name in ("z_s_ddot", "roll_deg"):
        (a_sin, a_cos, _), *_ = np.linalg.lstsq(basis, run[name][tail], rcond=None)
        measured = complex(a_sin, a_cos) / amplitude     # input is amplitude * sin(w t)
        predicted = response.response(name, "left")[0]
        assert abs(measured) == pytest.approx(abs(predicted), rel=0.01), name
        assert abs(math.degrees(np.angle(measured / predicted))) < 1.0, name


# ---------------------------------------------------------------------------------------------
# physical invariants
# ---------------------------------------------------------------------------------------------

def _mirror_operator():
    # y -> -y: z_s and z_s_dot stay, phi_s changes sign, the wheels swap (MODEL.md 2)
    mirror = np.zeros((8, 8))
    image = {"z_s": ("z_s", 1), "phi_s": ("phi_s", -1), "z_uL": ("z_uR", 1), "z_uR": ("z_uL", 1)}
    for name, (target, sign) in image.items():
        for suffix in ("", "_dot"):
            mirror[STATE_NAMES.index(target + suffix), STATE_NAMES.index(name + suffix)] = sign
    return mirror


@pytest.mark.parametrize("preset", PRESETS)
def test_mirror_symmetry_of_the_linear_model_and_its_modes(linear_models, preset):
    lm = linear_models[preset]
    mirror = _mirror_operator()
    assert np.max(np.abs(mirror @ lm.A @ mirror - lm.A)) < 1e-9 * np.max(np.abs(lm.A))
    found = _modes_by_name(modes(lm))
    for name in ("heave", "hop_in_phase"):
        shape = found[name].shape
        assert abs(shape["phi_s"]) < 1e-8
        assert abs(shape["z_uL"] - shape["z_uR"]) < 1e-8 * abs(shape["z_uL"])
    for name in ("roll", "hop_anti_phase"):
        shape = found[name].shape
        assert abs(shape["z_s"]) < 1e-8
        assert abs(shape["z_uL"] + shape["z_uR"]) < 1e-8 * abs(shape["z_uL"])
    response = frequency_response(lm, linear.frequency_grid(0.2, 25.0, 40))
    for left_name, right_name in (("z_uL", "z_uR"), ("F_tL", "F_tR")):
        assert np.allclose(response.response(left_name, "left"),
                           response.response(right_name, "right"), rtol=1e-8, atol=0)
    assert np.allclose(response.response("z_s_ddot", "left"),
                       response.response("z_s_ddot", "right"), rtol=1e-8, atol=0)
    assert np.allclose(response.response("roll_deg", "left"),
                       -response.response("roll_deg", "right"), rtol=1e-8, atol=0)
    assert np.allclose(response.response("camber_L_deg", "left"),
                       response.response("camber_R_deg", "right"), rtol=1e-8, atol=0)
    assert np.allclose(response.response("nlt", "left"), -response.response("nlt", "right"),
                       rtol=1e-8, atol=0)
    assert response.is_zero("roll_deg", "inphase") and response.is_zero("z_s_ddot", "antiphase")


def _mirrored(vehicle):
    return dataclasses.replace(
        vehicle, left=vehicle.right.mirrored(), right=vehicle.left.mirrored(),
        sprung=dataclasses.replace(vehicle.sprung, cg=(-vehicle.sprung.cg[0], vehicle.sprung.cg[1])))


def test_asymmetric_vehicle_decouples_the_wheels_and_mirrors(vehicle):
    heavy_left = vehicle.replace(left=dataclasses.replace(vehicle.left, unsprung_mass=60.0))
    found = _modes_by_name(modes(heavy_left))
    image = _modes_by_name(modes(_mirrored(heavy_left)))
    assert set(found) == {"heave", "roll", "hop_L", "hop_R"}
    # the heavier wheel hops lower; the mirror image swaps the wheels and keeps the frequencies
    assert found["hop_L"].natural_frequency < found["hop_R"].natural_frequency
    swap = {"heave": "heave", "roll": "roll", "hop_L": "hop_R", "hop_R": "hop_L"}
    for name, other in swap.items():
        assert image[other].natural_frequency == pytest.approx(found[name].natural_frequency,
                                                               rel=1e-9)
        assert image[other].damping_ratio == pytest.approx(found[name].damping_ratio, rel=1e-8)
        assert image[other].energy_share["z_uR"] == pytest.approx(
            found[name].energy_share["z_uL"], abs=1e-9)


@pytest.mark.parametrize("preset", PRESETS)
def test_undamped_model_has_purely_imaginary_eigenvalues(vehicle, preset):
    lm = linearize(vehicle, preset=preset, damping=False, outputs=["roll_deg"])
    eigenvalues = np.linalg.eigvals(lm.A)
    assert np.max(np.abs(eigenvalues.real)) < 1e-9 * np.max(np.abs(eigenvalues))
    assert all(abs(mode.damping_ratio) < 1e-9 for mode in modes(lm))


def test_overdamped_modes_pair_their_real_eigenvalues(vehicle):
    # a strut damper 50x the equivalent locks the body to the wheels: the relative motions become
    # overdamped; each pair of real roots -zeta w +- w sqrt(zeta^2 - 1) must be eigenvalues of A
    lm = linearize(vehicle, damper=damper_mod.linear(50.0 * C_S), outputs=["roll_deg"])
    found = modes(lm)
    assert len(found) == 4 and len({mode.name for mode in found}) == 4
    eigenvalues = np.linalg.eigvals(lm.A)
    overdamped = [mode for mode in found if mode.kind == "overdamped"]
    assert len(overdamped) == 2
    for mode in overdamped:
        omega, zeta = TWO_PI * mode.natural_frequency, mode.damping_ratio
        assert zeta > 1.0
        for root in (-zeta * omega + omega * math.sqrt(zeta ** 2 - 1.0),
                     -zeta * omega - omega * math.sqrt(zeta ** 2 - 1.0)):
            assert np.min(np.abs(eigenvalues - root)) < 1e-8 * abs(root)


def test_translation_invariance_at_low_frequency(linear_models):
    # exact preset: a slow in-phase road lifts the vehicle rigidly (z_s / z_0 -> 1, no camber);
    # the paper preset's linearized constraints break this invariance (MODEL.md 5, Presets)
    f = np.array([0.002])
    exact = linear_models["exact"].select_outputs(["z_s", "camber_L_deg", "z_s_ddot"])
    h = exact.transfer(f, "inphase")[0]
    assert abs(h[0] - 1.0) < 1e-4
    assert abs(h[1]) < 1e-3                               # deg per m of road
    assert h[2] == pytest.approx(-(TWO_PI * f[0]) ** 2, rel=1e-4)
    paper = linear_models["paper"].select_outputs(["z_s"]).transfer(f, "inphase")[0, 0]
    assert abs(paper - 1.0) > 0.01


def test_all_three_dampers_share_the_equivalent_linear_model(vehicle):
    # MODEL.md 3.3: both bilinear dampers have the equivalent C_s of Table 1
    reference = linearize(vehicle, damper="linear", outputs=["roll_deg"])
    for name in ("bilinear_0.2_2", "bilinear_0.1_5"):
        lm = linearize(vehicle, damper=name, outputs=["roll_deg"])
        assert lm.dampers["left"]["linear_coefficient_N_s_m"] == pytest.approx(C_S, rel=1e-12)
        assert np.allclose(lm.A, reference.A, rtol=1e-12, atol=1e-12)


# ---------------------------------------------------------------------------------------------
# numerics
# ---------------------------------------------------------------------------------------------

def _plain_central_difference(vehicle, preset, displacement_step):
    p = model.set_steady_inputs(model.parameter_vector(vehicle, preset))
    road, lateral = model.input_tables()
    work = np.zeros(24)

    def rate(x):
        out = np.zeros(8)
        model.evaluate(0.0, x, p, road, lateral, out, work, np.zeros(0))
        return out

    steps = [displacement_step] * 4 + [1e-3] * 4
    return np.column_stack([(rate(h * e) - rate(-h * e)) / (2 * h) for h, e in zip(steps, np.eye(8))])


@pytest.mark.parametrize("preset", PRESETS)
def test_linearization_converges_with_the_step_size(vehicle, linear_models, preset):
    lm = linear_models[preset]
    finer = linearize(vehicle, preset=preset, outputs=lm.output_names, step_scale=0.25)
    for key in ("A", "B", "C", "D"):
        coarse, fine = getattr(lm, key), getattr(finer, key)
        assert np.max(np.abs(coarse - fine)) < 1e-7 * np.max(np.abs(fine)), key
    # an independent plain central difference approaches it at second order
    errors = [np.max(np.abs(_plain_central_difference(vehicle, preset, h) - lm.A))
              for h in (4e-3, 2e-3)]
    assert 3.0 < errors[0] / errors[1] < 5.0
    assert lm.fd_error["A"] < 1e-6


# ---------------------------------------------------------------------------------------------
# API errors
# ---------------------------------------------------------------------------------------------

def test_bad_arguments_name_the_parameter():
    with pytest.raises(ValueError, match="outputs"):
        linearize(outputs=["no_such_signal"])
    with pytest.raises(ValueError, match="outputs"):
        linearize(outputs=["contact_L"])
    with pytest.raises(ValueError, match="lifts off"):
        operating_point(a_y=20.0)
    with pytest.raises(ValueError, match="velocity_amplitude"):
        linearize(velocity_amplitude=-1.0)
    with pytest.raises(ValueError, match="fmax"):
        linear.frequency_grid(10.0, 1.0)
    with pytest.raises(ValueError, match="excitation"):
        frequency_response(linearize(outputs=["roll_deg"]), [1.0], excitations=["sideways"])
    assert set(EXCITATIONS) == {"inphase", "antiphase", "left", "right"}


# ---------------------------------------------------------------------------------------------
# command line
# ---------------------------------------------------------------------------------------------

def test_cli_modes_json(capsys):
    assert main(["modes", "--json", "--preset", "paper", "--damper", "bilinear_0.2_2"]) == 0
    document = json.loads(capsys.readouterr().out)
    names = [mode["name"] for mode in document["modes"]]
    assert sorted(names) == sorted(["heave", "roll", "hop_in_phase", "hop_anti_phase"])
    for mode in document["modes"]:
        assert {"name", "f_n_Hz", "zeta", "f_damped_Hz", "shape"} <= set(mode)
        assert mode["f_damped_Hz"] == pytest.approx(
            mode["f_n_Hz"] * math.sqrt(1.0 - mode["zeta"] ** 2), rel=1e-9)
        assert set(mode["shape"]) == {"z_s", "phi_s", "z_uL", "z_uR"}
    assert document["dampers"]["left"]["linear_coefficient_N_s_m"] == pytest.approx(C_S)


def test_cli_frf_writes_csv_figures_and_model(tmp_path, capsys):
    out = tmp_path / "frf"
    assert main(["frf", "--out", str(out), "--points", "30", "--fmin", "0.5", "--fmax", "20",
                 "--output", "z_s_ddot,roll_deg,nlt"]) == 0
    for name in ("frf.csv", "frf.png", "frf.svg", "modes.json", "linear_model.json"):
        assert (out / name).is_file(), name
    frame = pd.read_csv(out / "frf.csv")
    expected = ["f_Hz"] + [f"{o}_{e}_{part}" for o in ("z_s_ddot", "roll_deg", "nlt")
                           for e in ("inphase", "antiphase", "left", "right")
                           for part in ("mag", "phase_deg")]
    assert list(frame.columns) == expected
    assert len(frame) == 30 and frame["f_Hz"].iloc[0] == pytest.approx(0.5)
    assert np.all(np.isfinite(frame.to_numpy())) and np.all(frame.filter(like="_mag") >= 0)
    # superposition: in phase = left + right, anti phase = left - right (complex)
    def complex_of(column):
        return frame[f"{column}_mag"] * np.exp(1j * np.radians(frame[f"{column}_phase_deg"]))
    assert np.allclose(complex_of("z_s_ddot_inphase"),
                       complex_of("z_s_ddot_left") + complex_of("z_s_ddot_right"), rtol=1e-8)
    assert np.allclose(complex_of("roll_deg_antiphase"),
                       complex_of("roll_deg_left") - complex_of("roll_deg_right"), rtol=1e-8)
    model_document = json.loads((out / "linear_model.json").read_text())
    assert np.array(model_document["A"]).shape == (8, 8)
    assert [o["name"] for o in model_document["outputs"]] == ["z_s_ddot", "roll_deg", "nlt"]


@pytest.mark.parametrize("argv, message", [
    (["frf", "--output", "z_s_ddot,warp_speed"], "--output"),
    (["frf", "--fmin", "0"], "fmin"),
    (["modes", "--a-y", "25"], "lifts off"),
])
def test_cli_errors_are_one_line(tmp_path, capsys, monkeypatch, argv, message):
    monkeypatch.chdir(tmp_path)  # `modes` writes no files: nothing may appear here either
    if argv[0] == "frf":
        argv = argv + ["--out", str(tmp_path / "x")]
    assert main(argv) == 1
    captured = capsys.readouterr()
    assert message in captured.err and len(captured.err.strip().splitlines()) == 1
    assert captured.out == ""          # no partial report on stdout
    assert list(tmp_path.iterdir()) == []
