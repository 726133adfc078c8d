"""The handling model's compiled core: layout, output columns and equations (HANDLING.md 1-2).

:mod:`rollplane.models.handling` is the model as the solver and the Python API see it (its
kernel, parameter vector and inputs); this module is what the kernel compiles.

The full vehicle of :mod:`rollplane.models.fullcar` (seven coordinates in a vehicle frame that
moves with the body's yaw) gains the planar motion ``X, Y, psi`` with the quasi-velocities
``u, v, r`` (SAE J670: x forward, y RIGHT, yaw rate positive for a RIGHT turn), and one lateral
tire-deflection state per tire. The corner physics is the full vehicle's own
(:func:`rollplane.models.corner.axle_dynamics_patch`, mapped to ``q`` by the same chain rule as
:mod:`rollplane.models.fullcar`), with the lateral tire spring replaced by the slip tire of
:mod:`rollplane.tires.compiled` acting at the contact patch through the patch's lateral
displacement ``s_k(q)``.

Equations (docs/handling.md derives them): Lagrange's equations in the quasi-velocities of a
frame turning at ``r`` (``d/dt dT/du - r dT/dv = F_x``, ``d/dt dT/dv + r dT/du = F_y``,
``d/dt dT/dr + u dT/dv - v dT/du = M_z``, and the ordinary ones for ``q``), with
``T = sum_b 1/2 m_b [(u - r y_b)^2 + (v + r x_b + y_b_dot)^2 + z_b_dot^2] + rotations`` over the
sprung mass (``x = 0``, ``y = G_y(q)``) and the four unsprung masses (``x = x_a``,
``y = C_ky(q)``), the sprung body's yaw inertia ``I_z`` and roll/yaw product ``I_xz``
(``-I_xz phi_dot r``). Every body point keeps the full vehicle's longitudinal position (FULLCAR.md 1:
no longitudinal motion of the body); the pitch sees the inertial load ``-m_s a_x z_G`` of the
computed ``a_x = u_dot - v r`` exactly as FULLCAR.md 5 applies a prescribed one, which puts one
entry ``m_s z_G`` (pitch row, ``u_dot`` column) outside the symmetric mass matrix.

Aerodynamic drag and lift (optional, the vehicle file's ``[aero]``) are applied forces like the
tires': :func:`_aero_loads` gives their generalized forces (docs/handling.md, "Aerodynamics").

State ``x = [q (7), X, Y, psi, q_dot (7), u, v, r, v_FL, v_FR, v_RL, v_RR]`` (24): the
full vehicle's coordinates and rates, the frame origin's ground position [m] and yaw [rad], its
velocity in the vehicle frame [m/s] and yaw rate [rad/s], and the tires' lateral deflections
[m] (SAE sign: the contact patch to the right of the wheel plane positive).
"""
from __future__ import annotations

import math

from numba import njit

from .. import integrator
from ..inputs import series_value
from ..tires import compiled as tires_compiled
from ..tires.compiled import N_TIRE_BLOCK, relaxed_tire_forces, tire_forces
from . import corner
from . import fullcar
from .corner import STATUS_OK

NAME = "handling"
STATE_NAMES = fullcar.STATE_NAMES + ("X", "Y", "psi")
RATE_NAMES = tuple(f"{name}_dot" for name in fullcar.STATE_NAMES) + ("u", "v", "r")
TIRE_STATE_NAMES = ("v_FL", "v_FR", "v_RL", "v_RR")
N_Q = 10                                    # position-like coordinates
N_STATE = 2 * N_Q + 4
CORNERS = fullcar.CORNERS
WHEELS = fullcar.WHEELS

# state indices
X_Q = 0            # the full vehicle's seven coordinates
X_X, X_Y, X_PSI = 7, 8, 9
X_QDOT = 10        # their rates
X_U, X_V, X_R = 17, 18, 19
X_TIRE = 20        # lateral deflections FL, FR, RL, RR

# --- parameter vector: the full vehicle's, then the handling block, then four tire blocks ---
H = fullcar.N_PARAMS
H_I_Z = H + 0             # sprung yaw inertia about its CG [kg m^2]
H_I_XZ = H + 1            # roll/yaw product of inertia [kg m^2]
H_MASS = H + 2            # total mass [kg]
H_RATIO = H + 3           # steering ratio [-]
H_ACKERMANN = H + 4       # Ackermann fraction [-]
H_BUMP_STEER = H + 5      # front, rear [rad/m], toe-in per wheel jounce positive
H_ROLL_STEER = H + 7      # front, rear [rad/rad]: axle steer per body roll
H_STEER_KIND = H + 9      # STEER_TABLE or STEER_DRIVER
H_SPEED_MODE = H + 10     # SPEED_COAST, SPEED_HOLD or SPEED_AX
H_SPEED_GAIN = H + 11     # speed controller gain [1/s]
H_BRAKE_FRONT = H + 12    # brake balance, front share [-]
H_DRIVEN_REAR = H + 13    # 1.0 rear-wheel drive, 0.0 front
H_MU = H + 14             # front, rear friction coefficient of the longitudinal limit [-]
H_SIGMA = H + 16          # relaxation lengths FL, FR, RL, RR [m]
H_TILT_RATE = H + 20      # tilt-table rate [rad/s] (0: no tilt)
H_TILT_MAX = H + 21       # largest tilt [rad]
H_PREVIEW = H + 22        # the driver's yaw natural frequency over its loop's [-]
H_SPIN_BETA = H + 23      # sideslip beyond which the run ends as spun out [rad]
H_ROLL_LIMIT = H + 24     # roll beyond which the run ends as rolled over [rad]
H_LIFT_LIMIT = H + 25     # both wheels of a side lifted this high: rolled over [m]
H_TRACK = H + 26          # front track [m] (Ackermann)
H_SIGMA_RULE = H + 27     # 1.0: sigma_y = C_alpha(F_z) / K_tl per tire at its current load
H_FZ_STATIC = H + 28      # static tire loads FL, FR, RL, RR [N]
H_ASSEMBLE_ONLY = H + 32  # 1.0: evaluate stops after assembling the system (system_matrices)
H_UNDERSTEER = H + 33     # the driver's understeer gradient K = F_zf/C_f - F_zr/C_r [rad per g]
H_SPIN_YAW = H + 34       # spun out when |r| u > this factor times mu g [-]
H_LAG_D = H + 35          # the car's steer lag T(u) = D u / (A + B u^2) - E / u [s]: D [m/s^2]
H_YAW_A = H + 36          # the car's yaw natural frequency^2 = A / u^2 + B: A [m^2/s^4]
H_YAW_B = H + 37          # B [1/s^2]
H_LAG_E = H + 38          # E [m]: the rear axle's lead less the front tires' relaxation length
H_AERO_DRAG = H + 39      # 1/2 rho C_d A [kg/m] (0: no drag)
H_AERO_LIFT = H + 40      # 1/2 rho C_l A front, rear [kg/m], positive up
H_DRAG_HEIGHT = H + 42    # where the drag acts on the body at rest, above the ground [m]
N_HANDLING = 43
TIRE_OFFSET = tuple(H + N_HANDLING + k * N_TIRE_BLOCK for k in range(4))
N_PARAMS = H + N_HANDLING + 4 * N_TIRE_BLOCK

STEER_TABLE, STEER_DRIVER = 0.0, 1.0
# the driver's preview distance at walking pace [m] (its loop sets it at speed), and the step
# of its path derivatives [m]: the lane change's path step (rollplane.lane_change.PATH_STEP),
# many times the resampled table's spacing (1 ms of travel) and well below the path's bends
DRIVER_MIN_PREVIEW = 2.0
DRIVER_DIFF_STEP = 0.25
# the step [m] of the path curvature's rate (the feedforward's lead term): the driving line's
# knot spacing (rollplane.lane_change.LINE_KNOT_STEP), over which its cubic's curvature is linear
DRIVER_RATE_STEP = 1.0
# the tilt table's surface (docs/handling.md): friction well above any tilt a car survives
# (tan 60 deg = 1.73), and the time over which a sliding tire's deflection returns to its limit
TILT_FRICTION = 3.0      # [-]
TILT_SLIP_TIME = 0.01    # [s]
SPEED_COAST, SPEED_HOLD, SPEED_AX = 0.0, 1.0, 2.0

# model status codes that end a run on purpose (integrator.STATUS_STOPPED and above)
STATUS_SPUN_OUT = integrator.STATUS_STOPPED
STATUS_ROLLED_OVER = integrator.STATUS_STOPPED + 1
STOP_MESSAGES = {STATUS_SPUN_OUT: "spun out", STATUS_ROLLED_OVER: "rolled over"}

# input table rows: [t, delta_sw [rad], speed reference [m/s] or a_x demand [m/s^2], X [m],
# Y_path [m]] (t and X each uniformly spaced)
TABLE_ROWS = 5

# the integrator's scratch: a 6x7 augmented system, then 20 values per wheel
W_SYSTEM = 0
W_WHEEL = 42
N_WHEEL_WORK = 19
WORK_SIZE = W_WHEEL + 4 * N_WHEEL_WORK
# per-wheel scratch entries
K_B0, K_B1, K_B2 = 0, 1, 2        # coupling to (z_s, theta_s, phi_s)
K_D = 3                           # diagonal mass
K_E = 4                           # m_u dC_y/dz_u (coupling to v_dot; times x_a to r_dot)
K_RHS = 5                         # right-hand side of the wheel row
K_X = 6                           # axle station [m]
K_PHI = 7                         # spindle angle [rad]
K_SDOT = 8                        # contact-patch lateral velocity ds/dt [m/s]
K_FZ = 9                          # tire load [N]
K_PATCH_Y = 11                    # contact-patch lateral position [m]
K_FY, K_MZ = 12, 13               # pure-slip lateral force and aligning moment, SAE [N, N m]
K_DELTA, K_SIN = 14, 10           # cos and sin of the road-wheel steer angle
K_DS_ZS, K_DS_PH, K_DS_ZU = 15, 16, 17   # d s / d(z_a, phi_s, z_u)
K_T = 18                          # dz_a/dtheta_s of the wheel's axle

# --- output columns: the full vehicle's, then the planar motion and the slip tires ------------
_REDEFINED = {
    "a_y": ("a_y", "m/s^2", "lateral acceleration v_dot + u r at the CG station, SAE (right "
                            "positive)"),
    "a_x": ("a_x", "m/s^2", "longitudinal acceleration u_dot - v r (negative: braking)"),
    "F_y{c}": None,
}
_PER_CORNER = (
    ("delta_{c}_deg", "deg", "{w} road-wheel steer angle, right positive"),
    ("alpha_{c}_deg", "deg", "{w} slip angle, SAE (the wheel moving to its right positive)"),
    ("F_x{c}", "N", "{w} tire longitudinal force, wheel frame, forward positive"),
    ("M_z{c}", "N m", "{w} tire aligning moment, SAE (about z down)"),
    ("F_z{c}", "N", "{w} tire vertical load"),
    ("gamma_{c}_deg", "deg", "{w} inclination to the road, ISO (top leaning right positive)"),
    ("lift_{c}_m", "m", "{w} gap between tire and road (0 in contact)"),
    ("v_tire_{c}", "m", "{w} tire lateral deflection state (patch right of the wheel positive)"),
    ("clip_{c}", "-", "{w} tire-file range clipping flags (1 F_z, 2 alpha, 4 gamma, 8 kappa)"),
)
_WORDS = {"FL": "front-left", "FR": "front-right", "RL": "rear-left", "RR": "rear-right"}
OUTPUT_COLUMNS = tuple(
    ((name, unit, "{} tire lateral force, wheel frame, SAE (right positive)".format(
        text.split(" tire")[0])) if name.startswith("F_y") else _REDEFINED.get(name) or
     (name, unit, text))
    for name, unit, text in fullcar.OUTPUT_COLUMNS
) + (
    ("u", "m/s", "longitudinal velocity (vehicle frame)"),
    ("v", "m/s", "lateral velocity at the CG station (vehicle frame, right positive)"),
    ("r_deg_s", "deg/s", "yaw rate, right turn positive"),
    ("psi_deg", "deg", "yaw angle, right positive"),
    ("X", "m", "ground position, forward at the start"),
    ("Y", "m", "ground position, right of the start positive"),
    ("beta_deg", "deg", "sideslip at the CG, atan(v/u)"),
    ("delta_sw_deg", "deg", "steering-wheel angle, right positive"),
    ("r_dot_deg_s2", "deg/s^2", "yaw acceleration"),
    ("tilt_deg", "deg", "tilt-table angle (right side down positive)"),
) + tuple((name.format(c=c), unit, text.format(w=_WORDS[c]))
          for name, unit, text in _PER_CORNER for c in CORNERS)
N_OUTPUTS = len(OUTPUT_COLUMNS)
COLUMN_INDEX = {name: i for i, (name, _, _) in enumerate(OUTPUT_COLUMNS)}
COL_U = COLUMN_INDEX["u"]
COL_DELTA = COLUMN_INDEX["delta_FL_deg"]
COL_ALPHA = COLUMN_INDEX["alpha_FL_deg"]
COL_FX = COLUMN_INDEX["F_xFL"]
COL_MZ = COLUMN_INDEX["M_zFL"]
COL_FZ = COLUMN_INDEX["F_zFL"]
COL_GAMMA = COLUMN_INDEX["gamma_FL_deg"]
COL_LIFT = COLUMN_INDEX["lift_FL_m"]
COL_VTIRE = COLUMN_INDEX["v_tire_FL"]
COL_CLIP = COLUMN_INDEX["clip_FL"]
COL_FY = fullcar.COLUMN_INDEX["F_yFL"]
COL_DT = fullcar.COLUMN_INDEX["d_tFL"]
RAD2DEG = 180.0 / math.pi


# --- compiled core ---------------------------------------------------------------------------

@njit(cache=True, inline='always')
def _path_at(X, x0, dx, path):
    """The path's ``Y`` [m], slope [-] and curvature [1/m] at ``X`` (central differences)."""
    h = DRIVER_DIFF_STEP
    y_mid = series_value(X, x0, dx, path)
    y_ahead = series_value(X + h, x0, dx, path)
    y_back = series_value(X - h, x0, dx, path)
    slope = (y_ahead - y_back) / (2.0 * h)
    root = math.sqrt(1.0 + slope * slope)
    return y_mid, slope, (y_ahead - 2.0 * y_mid + y_back) / (h * h * root * root * root)


@njit(cache=True, inline='always')
def _driver_steer(x, p, table):
    """The path-following driver's steering-wheel angle [rad] (docs/handling.md, "the driver").

    The path's curvature with its rate times the car's lag (feedforward: the first-order inverse
    of the car's curvature response, ``kappa_path + T u dkappa_path/dX``) plus a single-point
    preview on the path's tangent (Sharp, Casanova & Symonds 2000, section 2):
    ``kappa = kappa_ff + 2 e / D^2``, ``e = e_0 + D sin(chi_path - chi)`` the miss
    at the preview distance ``D`` of the direction the car moves (its course angle
    ``chi = psi + beta``: a sliding body's heading is not where it goes) from the path's tangent,
    ``e_0`` its offset from the path. Linearised, the error obeys ``e'' + (2/D) e' + (2/D^2) e =
    0`` in distance: damping 1/sqrt(2), natural frequency ``sqrt(2) u / D`` in time, held at
    ``1 / H_PREVIEW`` times the car's own yaw natural frequency ``omega_z^2 = A / u^2 + B`` (the
    bicycle model's), so the preview distance grows with speed as the car's yaw response slows.
    The curvature becomes a road-wheel angle by the vehicle's own steady yaw gain,
    ``delta = kappa (L + K u^2 / g)`` (the inverse of ``(u/L) / (1 + K u^2/(g L))``). The lag
    ``T(u) = D u / (A + B u^2) - E / u`` (at least 0) is the bicycle model's low-frequency lag of
    lateral acceleration behind steer plus the front tires' relaxation, ``sigma_f / u``
    (:func:`rollplane.models.handling.steer_lag_terms`).
    """
    u = x[X_U]
    speed = max(u, 0.1)
    omega2 = max(p[H_YAW_A] / (speed * speed) + p[H_YAW_B], 0.1 * p[H_YAW_A] / (speed * speed))
    distance = max(p[H_PREVIEW] * math.sqrt(2.0) * speed / math.sqrt(omega2), DRIVER_MIN_PREVIEW)
    x0 = table[3, 0]
    dx = table[3, 1] - x0
    y_here, slope, _ = _path_at(x[X_X], x0, dx, table[4])
    _, _, kappa_path = _path_at(x[X_X], x0, dx, table[4])
    _, _, kappa_ahead = _path_at(x[X_X] + DRIVER_RATE_STEP, x0, dx, table[4])
    _, _, kappa_back = _path_at(x[X_X] - DRIVER_RATE_STEP, x0, dx, table[4])
    lag = max(p[H_LAG_D] * speed / (p[H_YAW_A] + p[H_YAW_B] * speed * speed)
              - p[H_LAG_E] / speed, 0.0)
    kappa_path += lag * u * (kappa_ahead - kappa_back) / (2.0 * DRIVER_RATE_STEP)
    course = x[X_PSI] + (math.atan2(x[X_V], u) if u > 0.0 else 0.0)
    error = ((y_here - x[X_Y]) / math.sqrt(1.0 + slope * slope)
             + distance * math.sin(math.atan(slope) - course))
    kappa = kappa_path + 2.0 * error / (distance * distance)
    gain = p[fullcar.P_WHEELBASE] + p[H_UNDERSTEER] * u * u / p[fullcar.P_G]
    return p[H_RATIO] * kappa * gain


@njit(cache=True, inline='always')
def _inputs_at(t, x, p, table):
    """Steering-wheel angle [rad], speed reference or a_x demand, tilt [rad] at time ``t``."""
    t0 = table[0, 0]
    dt = table[0, 1] - table[0, 0]
    if p[H_STEER_KIND] == STEER_DRIVER:
        delta_sw = series_value(t, t0, dt, table[1]) + _driver_steer(x, p, table)
    else:
        delta_sw = series_value(t, t0, dt, table[1])
    demand = series_value(t, t0, dt, table[2])
    tilt = min(p[H_TILT_RATE] * t, p[H_TILT_MAX]) if p[H_TILT_RATE] > 0.0 else 0.0
    return delta_sw, demand, tilt


@njit(cache=True, inline='always')
def _aero_loads(p, u, v, z_s, phi_s, cos_theta, cos_phi_s, sin_phi_s, exact):
    """The aerodynamic forces (docs/handling.md, "Aerodynamics"; HANDLING.md 1) as generalized
    forces, in still air: drag ``1/2 rho C_d A V^2`` against the frame origin's velocity
    ``(u, v)`` [m/s], ``V^2 = u^2 + v^2``, at the body point of the CG station at the drag height;
    lift ``1/2 rho C_l A V^2`` up on the body above each axle (on the CG's line).

    Returns ``(F_x [N], F_y [N], M_z [N m], Q_z [N], Q_theta [N m], Q_phi [N m])``: the planar
    force and yaw moment about the frame origin, and the virtual work of the forces on the heave,
    pitch (nose down) and roll coordinates. As the full vehicle's ``a_x`` (FULLCAR.md 5), the
    drag's pitch moment is taken about the ground (the point's height its arm): body points keep
    their longitudinal position.
    """
    speed = math.sqrt(u * u + v * v)
    drag = p[H_AERO_DRAG] * speed
    F_x = -drag * u
    F_y = -drag * v
    # the drag point: the CG's lateral position in the body, at the drag height
    Py, Pz, Py_p, _ = corner.kin._chassis_point(
        p[fullcar.P_G0Y], p[H_DRAG_HEIGHT], p[fullcar.P_RA0Y], p[fullcar.P_RA0Z], z_s, phi_s,
        cos_phi_s, sin_phi_s, exact)
    # the lift points: the CG's body point moved to each axle station (its height moves with
    # z_a = z_s - x_a sin(theta) and the roll)
    _, _, _, Gz_p = corner.kin._chassis_point(
        p[fullcar.P_G0Y], p[fullcar.P_G0Z], p[fullcar.P_RA0Y], p[fullcar.P_RA0Z], z_s, phi_s,
        cos_phi_s, sin_phi_s, exact)
    lift_f = p[H_AERO_LIFT] * speed * speed
    lift_r = p[H_AERO_LIFT + 1] * speed * speed
    x_f = p[fullcar.N_GLOBAL + fullcar.A_X]
    x_r = p[fullcar.N_GLOBAL + fullcar.N_AXLE + fullcar.A_X]
    Q_z = lift_f + lift_r
    Q_t = -(x_f * lift_f + x_r * lift_r) * cos_theta + F_x * Pz
    Q_p = (lift_f + lift_r) * Gz_p + F_y * Py_p
    return F_x, F_y, -Py * F_x, Q_z, Q_t, Q_p


@njit(cache=True, inline='always')
def _solve6(a, n):
    """Solve the ``n x (n + 1)`` augmented system stored row-major in ``a`` in place (Gaussian
    elimination with partial pivoting); the solution is left in column ``n``. False if
    singular."""
    m = n + 1
    for k in range(n):
        best = k
        big = abs(a[k * m + k])
        for i in range(k + 1, n):
            value = abs(a[i * m + k])
            if value > big:
                big = value
                best = i
        if not big > 0.0:
            return False
        if best != k:
            for j in range(k, m):
                tmp = a[k * m + j]
                a[k * m + j] = a[best * m + j]
                a[best * m + j] = tmp
        pivot = a[k * m + k]
        for i in range(k + 1, n):
            factor = a[i * m + k] / pivot
            if factor != 0.0:
                for j in range(k, m):
                    a[i * m + j] -= factor * a[k * m + j]
    for k in range(n - 1, -1, -1):
        total = a[k * m + n]
        for j in range(k + 1, n):
            total -= a[k * m + j] * a[j * m + n]
        a[k * m + n] = total / a[k * m + k]
    return True


@njit(cache=True)
def evaluate(t, x, p, road, table, xdot, work, row):
    """State derivative of the handling model, and optionally every output measure.

    Parameters
    ----------
    t : float            time [s]
    x : ndarray (24,)    state (module docstring)
    p : ndarray          parameter vector (:func:`parameter_vector`)
    road : ndarray       road-profile table (5 x n), as the full vehicle's
    table : ndarray      input table (``TABLE_ROWS`` x n): ``[t, delta_sw, speed or a_x, X,
                         Y_path]``
    xdot : ndarray (24,) output: the state derivative
    work : ndarray       scratch (``WORK_SIZE`` values)
    row : ndarray        output measures if ``row.shape[0] == N_OUTPUTS``

    Returns
    -------
    int
        ``STATUS_OK``; a linkage that cannot assemble, a singular mass matrix; while filling an
        output row, ``STATUS_SPUN_OUT`` or ``STATUS_ROLLED_OVER`` to end the run there.
    """
    exact = p[fullcar.P_PRESET] == 0.0
    fill = row.shape[0] == N_OUTPUTS
    z_s = x[0]
    theta = x[1]
    phi_s = x[2]
    z_s_dot = x[X_QDOT]
    theta_dot = x[X_QDOT + 1]
    phi_s_dot = x[X_QDOT + 2]
    u = x[X_U]
    v = x[X_V]
    r = x[X_R]
    road_speed = p[fullcar.P_SPEED]    # the road's features pass at the run's nominal speed
    delta_sw, demand, tilt = _inputs_at(t, x, p, table)
    g_full = p[fullcar.P_G]
    g = g_full * math.cos(tilt) if tilt != 0.0 else g_full
    g_y = g_full * math.sin(tilt) if tilt != 0.0 else 0.0
    cos_phi_s = math.cos(phi_s) if exact else 1.0
    sin_phi_s = math.sin(phi_s) if exact else 0.0
    cos_theta = math.cos(theta) if exact else 1.0
    sin_theta = math.sin(theta) if exact else theta
    m_s = p[fullcar.P_M_S]

    # the sprung body (heave and roll about the roll axis at the CG station), its lateral loads
    # from the frame's motion and the tilt: -m_s (u r - r^2 G_y) + m_s g_y toward +y
    Gy, Gz, Gy_p, Gz_p = corner.kin._chassis_point(
        p[fullcar.P_G0Y], p[fullcar.P_G0Z], p[fullcar.P_RA0Y], p[fullcar.P_RA0Z], z_s, phi_s,
        cos_phi_s, sin_phi_s, exact)
    push_s = g_y - u * r + r * r * Gy
    (s_zz, s_pz, s_pp, Q_z, Q_p, hs_z, hs_p, Gy, Gz, Gy_p, Gz_p) = corner.sprung_body(
        m_s, p[fullcar.P_I_X], p[fullcar.P_G0Y], p[fullcar.P_G0Z], p[fullcar.P_RA0Y],
        p[fullcar.P_RA0Z], z_s, phi_s, phi_s_dot, g, push_s, exact, cos_phi_s, sin_phi_s)
    c_zz = s_zz
    c_tz = 0.0
    c_tt = p[fullcar.P_I_Y]
    c_pz = s_pz
    c_pt = 0.0
    c_pp = s_pp
    f_z = Q_z
    f_t = 0.0
    f_p = Q_p
    h_z = hs_z
    h_t = 0.0
    h_p = hs_p
    # lateral coupling of every body: Y_i = sum m_b dy_b/dq_i, YX_i = sum m_b x_b dy_b/dq_i
    yz = yt = 0.0
    yp = m_s * Gy_p
    yxz = yxt = yxp = 0.0
    S_y = m_s * Gy
    S_x = 0.0
    y_dot_G = Gy_p * phi_s_dot
    S_ydot = m_s * y_dot_G
    conv_G = -(Gy - p[fullcar.P_RA0Y]) * phi_s_dot * phi_s_dot if exact else 0.0
    S_conv = m_s * conv_G
    SX_conv = 0.0
    S_yydot = m_s * Gy * y_dot_G
    I_zz = p[H_I_Z] + m_s * Gy * Gy

    status = STATUS_OK
    z_front = z_rear = 0.0
    F_front = F_rear = 0.0
    for a in range(2):
        axle = fullcar.N_GLOBAL + a * fullcar.N_AXLE
        x_a = p[axle + fullcar.A_X]
        z_a = z_s - x_a * sin_theta
        T = -x_a * cos_theta
        z_a_dot = z_s_dot + T * theta_dot
        z_a_conv = x_a * sin_theta * theta_dot * theta_dot if exact else 0.0
        left = fullcar.CORNER_BASE + 2 * a * fullcar.N_SIDE
        wL = 3 + 2 * a
        cols = fullcar.FRONT_COLUMNS if a == fullcar.FRONT else fullcar.REAR_COLUMNS
        z_uL_dot = x[X_QDOT + wL]
        z_uR_dot = x[X_QDOT + wL + 1]
        (s, m_aa, m_pa, m_pp, m_La, m_Lp, m_LL, m_Ra, m_Rp, m_RR, Q_a, Q_pa, Q_L, Q_R, hw_a,
         hw_p, h_L, h_R, F_tL, F_tR, theta_T,
         CyL, dCyL_zs, dCyL_ph, dCyL_zu, convL, sL, dsL_zs, dsL_ph, dsL_zu, phiL, cL,
         CyR, dCyR_zs, dCyR_ph, dCyR_zu, convR, sR, dsR_zs, dsR_ph, dsR_zu, phiR, cR
         ) = corner.axle_dynamics_patch(
            t, p, road, row, fill, cols, axle, left, left + fullcar.N_SIDE, road_speed, g, z_a,
            phi_s, x[wL], x[wL + 1], z_a_dot, phi_s_dot, z_uL_dot, z_uR_dot, z_a_conv, exact,
            cos_phi_s, sin_phi_s, False)
        if s != STATUS_OK:
            status = s
            break
        # the axle in the body's rows: chain rule w = (z_a, phi_s, z_u) -> q (FULLCAR.md 2)
        (c_zz, c_tz, c_tt, c_pz, c_pt, c_pp, f_z, f_t, f_p, h_z, h_t,
         h_p) = corner.add_axle_to_body(
            c_zz, c_tz, c_tt, c_pz, c_pt, c_pp, f_z, f_t, f_p, h_z, h_t, h_p,
            T, m_aa, m_pa, m_pp, Q_a, Q_pa, hw_a, hw_p)
        if a == fullcar.FRONT:
            z_front = z_a
            F_front = F_tL + F_tR
        else:
            z_rear = z_a
            F_rear = F_tL + F_tR
        for side in range(2):
            k = 2 * a + side
            w = W_WHEEL + k * N_WHEEL_WORK
            off = left + side * fullcar.N_SIDE
            m_u = p[off + corner.S_M_U]
            if side == 0:
                Cy, dzs, dph, dzu, conv = CyL, dCyL_zs, dCyL_ph, dCyL_zu, convL
                sk, ds_zs, ds_ph, ds_zu, phik, ck = sL, dsL_zs, dsL_ph, dsL_zu, phiL, cL
                mb0, mb2, md, fq, hq, F_t, z_u_dot = m_La, m_Lp, m_LL, Q_L, h_L, F_tL, z_uL_dot
            else:
                Cy, dzs, dph, dzu, conv = CyR, dCyR_zs, dCyR_ph, dCyR_zu, convR
                sk, ds_zs, ds_ph, ds_zu, phik, ck = sR, dsR_zs, dsR_ph, dsR_zu, phiR, cR
                mb0, mb2, md, fq, hq, F_t, z_u_dot = m_Ra, m_Rp, m_RR, Q_R, h_R, F_tR, z_uR_dot
            cy_dot = dzs * z_a_dot + dph * phi_s_dot + dzu * z_u_dot
            # the unsprung mass's lateral loads from the frame's motion and the tilt
            push = m_u * (g_y - u * r + r * r * Cy)
            f_z += push * dzs
            f_t += push * T * dzs
            f_p += push * dph
            work[w + K_B0] = mb0
            work[w + K_B1] = T * mb0
            work[w + K_B2] = mb2
            work[w + K_D] = md
            work[w + K_E] = m_u * dzu
            work[w + K_RHS] = fq - hq + push * dzu
            work[w + K_X] = x_a
            work[w + K_PATCH_Y] = p[off + corner.kin.GEO_C0Y] + sk
            work[w + K_DS_ZS] = ds_zs
            work[w + K_DS_PH] = ds_ph
            work[w + K_DS_ZU] = ds_zu
            work[w + K_T] = T
            work[w + K_FZ] = F_t if ck != 0.0 else 0.0
            work[w + K_PHI] = phik
            work[w + K_SDOT] = ds_zs * z_a_dot + ds_ph * phi_s_dot + ds_zu * z_u_dot
            yz += m_u * dzs
            yt += m_u * T * dzs
            yp += m_u * dph
            yxz += m_u * x_a * dzs
            yxt += m_u * x_a * T * dzs
            yxp += m_u * x_a * dph
            S_y += m_u * Cy
            S_x += m_u * x_a
            S_ydot += m_u * cy_dot
            S_conv += m_u * conv
            SX_conv += m_u * x_a * conv
            S_yydot += m_u * Cy * cy_dot
            I_zz += m_u * (x_a * x_a + Cy * Cy)
        if fill:
            row[fullcar.COL_THETA_T_FRONT + a] = theta_T
            total = F_tL + F_tR
            row[fullcar.COL_NLT_FRONT + a] = abs(F_tR - F_tL) / total if total > 0.0 else 1.0
    if status != STATUS_OK:
        return status

    # --- steering (HANDLING.md 3): road-wheel angles of the four wheels ------------------------
    # the fraction A of the way to the full-Ackermann angle of each wheel, whose turn centre is
    # at R = L / tan(delta) from the rear-axle centre: tan(delta_k) = L tan(delta) / (L - y_k
    # tan(delta)) (y_k = +-t/2; rollplane.vehicle.Steering)
    delta0 = delta_sw / p[H_RATIO]
    tan0 = math.tan(delta0) if p[H_ACKERMANN] != 0.0 else 0.0
    wheelbase = p[fullcar.P_WHEELBASE]
    half_track = 0.5 * p[H_TRACK]
    ack = p[H_ACKERMANN]

    # --- tire forces: slip of each contact patch in its wheel's frame ----------------------------
    F_x = F_y = M_z = 0.0
    resist = 0.0
    delta_left = cd = sd = 0.0
    for k in range(4):
        w = W_WHEEL + k * N_WHEEL_WORK
        a = k // 2
        side = k % 2
        off = fullcar.CORNER_BASE + k * fullcar.N_SIDE
        F_t = work[w + K_FZ]
        phik = work[w + K_PHI]
        s_dot = work[w + K_SDOT]
        x_a = work[w + K_X]
        patch_y = work[w + K_PATCH_Y]
        # wheel jounce relative to the body at its corner, for bump steer
        jounce = (x[3 + k] - (z_s - x_a * sin_theta) + sin_phi_s * p[off + corner.kin.GEO_C0Y]
                  if exact else x[3 + k] - (z_s - x_a * theta) + phi_s * p[off + corner.kin.GEO_C0Y])
        toe = p[H_BUMP_STEER + a] * jounce
        delta = p[H_ROLL_STEER + a] * phi_s + (toe if side == 0 else -toe)
        if a == 0:
            y_wheel = half_track if side == 1 else -half_track
            full = math.atan(wheelbase * tan0 / (wheelbase - y_wheel * tan0)) if ack != 0.0 \
                else delta0
            delta += delta0 + ack * (full - delta0)
        # the wheels of an axle without toe or roll steer share their angle: its cosine and
        # sine once per axle
        if side == 0 or delta != delta_left:
            cd = math.cos(delta)
            sd = math.sin(delta)
        delta_left = delta
        # contact-patch velocity in the vehicle frame (SAE), then in the wheel's frame
        vx_patch = u - r * patch_y
        vy_patch = v + r * x_a + s_dot
        vxw = vx_patch * cd + vy_patch * sd
        vyw = -vx_patch * sd + vy_patch * cd
        deflection = x[X_TIRE + k]
        tilt_table = p[H_TILT_RATE] > 0.0
        spring = p[off + corner.S_K_TL]
        sigma = p[H_SIGMA + k]
        fy_iso = mz_iso = 0.0
        flags = 0
        shared = False
        if p[H_SIGMA_RULE] != 0.0:
            # sigma_y = C_alpha(F_z) / K_tl at the current load (HANDLING.md 2), the load held
            # above a tenth of the static one so that a lifting wheel keeps a finite length
            load = max(F_t, 0.1 * p[H_FZ_STATIC + k])
            if tilt_table:
                sigma = abs(tires_compiled.cornering_stiffness(p, TIRE_OFFSET[k], load, phik)
                            ) / spring
            else:
                # the stiffness and the forces in one call: they share the load terms
                fx_w, fy_iso, mz_iso, flags, sigma, alpha_iso = relaxed_tire_forces(
                    p, TIRE_OFFSET[k], F_t, 0.0, phik, vxw, deflection, spring, load)
                shared = True
        if not shared:
            alpha_iso = math.atan(deflection / sigma)
        xdot[X_TIRE + k] = -(abs(vxw) / sigma) * deflection - vyw
        if tilt_table:
            # the tilt table's tire: the lateral spring K_tl on the deflection, sliding
            # (elasto-plastic) beyond TILT_FRICTION F_z, so that a lifting wheel's force fades
            # with its load instead of jumping to zero
            limit = TILT_FRICTION * F_t
            if spring * abs(deflection) >= limit and deflection * vyw < 0.0:
                xdot[X_TIRE + k] = -(deflection - math.copysign(limit / spring, deflection)
                                     ) / TILT_SLIP_TIME
            # on the tilt table the tire stands on a high-friction surface: the paper's lateral
            # spring K_tl on the deflection, limited to TILT_FRICTION F_z
            fy_w = spring * deflection
            fy_w = max(-limit, min(limit, fy_w))
            mz_w = 0.0
        else:
            # ISO inclination: the spindle's absolute angle (right side down = top to the right)
            if not shared:
                fx_w, fy_iso, mz_iso, flags = tire_forces(p, TIRE_OFFSET[k], F_t, 0.0,
                                                          alpha_iso, phik, vxw)
            fy_w = -fy_iso          # W-axis y is to the left; SAE to the right
            mz_w = -mz_iso          # about z up -> about z down
        # longitudinal demand (HANDLING.md 2; docs/handling.md: demand, not wheel spin)
        work[w + K_FY] = fy_w
        work[w + K_MZ] = mz_w
        work[w + K_DELTA] = cd
        work[w + K_SIN] = sd
        resist += -fy_w * sd
        if fill:
            row[COL_DELTA + k] = delta * RAD2DEG
            row[COL_ALPHA + k] = -alpha_iso * RAD2DEG
            row[COL_GAMMA + k] = phik * RAD2DEG
            row[COL_FZ + k] = F_t
            d_t = row[COL_DT + k]
            row[COL_LIFT + k] = -d_t if d_t < 0.0 else 0.0
            row[COL_VTIRE + k] = deflection
            row[COL_CLIP + k] = flags
    # aerodynamic forces (optional: skipped without them, the run bit for bit as before)
    aero = p[H_AERO_DRAG] != 0.0 or p[H_AERO_LIFT] != 0.0 or p[H_AERO_LIFT + 1] != 0.0
    aero_x = aero_y = aero_mz = 0.0
    if aero:
        aero_x, aero_y, aero_mz, aero_z, aero_t, aero_p = _aero_loads(
            p, u, v, z_s, phi_s, cos_theta, cos_phi_s, sin_phi_s, exact)
        f_z += aero_z
        f_t += aero_t
        f_p += aero_p
        # the speed controller's drive also overcomes the drag
        resist += aero_x
    mass = p[H_MASS]
    mode = p[H_SPEED_MODE]
    if mode == SPEED_HOLD:
        drive = mass * p[H_SPEED_GAIN] * (demand - u) - resist - mass * v * r
    elif mode == SPEED_AX:
        drive = mass * demand
    else:
        drive = 0.0
    for k in range(4):
        w = W_WHEEL + k * N_WHEEL_WORK
        a = k // 2
        fy_w = work[w + K_FY]
        mz_w = work[w + K_MZ]
        cd = work[w + K_DELTA]
        sd = work[w + K_SIN]
        if drive > 0.0:
            rear = p[H_DRIVEN_REAR]
            share = 0.5 * (rear if a == 1 else 1.0 - rear)
        else:
            share = 0.5 * (p[H_BRAKE_FRONT] if a == 0 else 1.0 - p[H_BRAKE_FRONT])
        fx_w = share * drive
        # friction ellipse on the tire's peak: F_x first, F_y keeps what is left
        limit = p[H_MU + a] * work[w + K_FZ]
        if fx_w > limit:
            fx_w = limit
        elif fx_w < -limit:
            fx_w = -limit
        room = limit * limit - fx_w * fx_w
        if fy_w * fy_w > room and p[H_TILT_RATE] == 0.0:
            fy_w = math.copysign(math.sqrt(room), fy_w) if room > 0.0 else 0.0
        fx_v = fx_w * cd - fy_w * sd
        fy_v = fx_w * sd + fy_w * cd
        patch_y = work[w + K_PATCH_Y]
        x_a = work[w + K_X]
        F_x += fx_v
        F_y += fy_v
        M_z += x_a * fy_v - patch_y * fx_v + mz_w
        # the lateral force at the patch does work through the patch's displacement s(q)
        T = work[w + K_T]
        f_z += fy_v * work[w + K_DS_ZS]
        f_t += fy_v * T * work[w + K_DS_ZS]
        f_p += fy_v * work[w + K_DS_PH]
        work[w + K_RHS] += fy_v * work[w + K_DS_ZU]
        if fill:
            row[COL_FX + k] = fx_w
            row[COL_FY + k] = fy_w
            row[COL_MZ + k] = mz_w
    if aero:
        F_x += aero_x
        F_y += aero_y
        M_z += aero_mz

    # --- the coupled system: eliminate the wheels, solve (z_s, theta, phi, u, v, r) -----------
    i_xz = p[H_I_XZ]
    m_zG = m_s * Gz
    A = work
    n = 6
    m = 7
    # chassis rows
    A[0 * m + 0] = c_zz
    A[0 * m + 1] = c_tz
    A[0 * m + 2] = c_pz
    A[0 * m + 3] = 0.0
    A[0 * m + 4] = yz
    A[0 * m + 5] = yxz
    A[0 * m + 6] = f_z - h_z
    A[1 * m + 0] = c_tz
    A[1 * m + 1] = c_tt
    A[1 * m + 2] = c_pt
    A[1 * m + 3] = m_zG             # FULLCAR.md 5: -m_s a_x z_G, with a_x = u_dot - v r
    A[1 * m + 4] = yt
    A[1 * m + 5] = yxt
    A[1 * m + 6] = f_t - h_t + m_zG * v * r
    A[2 * m + 0] = c_pz
    A[2 * m + 1] = c_pt
    A[2 * m + 2] = c_pp
    A[2 * m + 3] = 0.0
    A[2 * m + 4] = yp
    A[2 * m + 5] = yxp - i_xz
    A[2 * m + 6] = f_p - h_p
    # u: d/dt dT/du - r dT/dv = F_x
    A[3 * m + 0] = 0.0
    A[3 * m + 1] = 0.0
    A[3 * m + 2] = 0.0
    A[3 * m + 3] = mass
    A[3 * m + 4] = 0.0
    A[3 * m + 5] = -S_y
    A[3 * m + 6] = F_x + mass * v * r + r * r * S_x + 2.0 * r * S_ydot
    # v: d/dt dT/dv + r dT/du = F_y (+ the tilt's lateral weight)
    A[4 * m + 0] = yz
    A[4 * m + 1] = yt
    A[4 * m + 2] = yp
    A[4 * m + 3] = 0.0
    A[4 * m + 4] = mass
    A[4 * m + 5] = S_x
    A[4 * m + 6] = F_y - S_conv - mass * u * r + r * r * S_y + mass * g_y
    # r: d/dt dT/dr + u dT/dv - v dT/du = M_z
    A[5 * m + 0] = yxz
    A[5 * m + 1] = yxt
    A[5 * m + 2] = yxp - i_xz
    A[5 * m + 3] = -S_y
    A[5 * m + 4] = S_x
    A[5 * m + 5] = I_zz
    A[5 * m + 6] = (M_z - 2.0 * r * S_yydot - SX_conv - u * r * S_x - v * r * S_y
                    + S_x * g_y)
    if p[H_ASSEMBLE_ONLY] != 0.0:
        return STATUS_OK      # system_matrices: the assembled rows, before the elimination
    # wheel rows: d_k a_k + w_k . c = rhs_k with w_k = (B_k, 0, e_k, x_k e_k)
    for k in range(4):
        wk = W_WHEEL + k * N_WHEEL_WORK
        d = work[wk + K_D]
        if not d > 0.0:
            return integrator.STATUS_NOT_FINITE
        e = work[wk + K_E]
        x_k = work[wk + K_X]
        c0 = work[wk + K_B0]
        c1 = work[wk + K_B1]
        c2 = work[wk + K_B2]
        rk = work[wk + K_RHS]
        inv = 1.0 / d
        for i in range(n):
            wi = c0 if i == 0 else (c1 if i == 1 else (c2 if i == 2 else (
                0.0 if i == 3 else (e if i == 4 else x_k * e))))
            if wi == 0.0:
                continue
            f = wi * inv
            A[i * m + 0] -= f * c0
            A[i * m + 1] -= f * c1
            A[i * m + 2] -= f * c2
            A[i * m + 4] -= f * e
            A[i * m + 5] -= f * x_k * e
            A[i * m + 6] -= f * rk
    if not _solve6(A, n):
        return integrator.STATUS_NOT_FINITE
    a_z = A[0 * m + 6]
    a_t = A[1 * m + 6]
    a_p = A[2 * m + 6]
    u_dot = A[3 * m + 6]
    v_dot = A[4 * m + 6]
    r_dot = A[5 * m + 6]
    for k in range(4):
        wk = W_WHEEL + k * N_WHEEL_WORK
        e = work[wk + K_E]
        xdot[X_QDOT + 3 + k] = (work[wk + K_RHS] - work[wk + K_B0] * a_z - work[wk + K_B1] * a_t
                                - work[wk + K_B2] * a_p - e * (v_dot + work[wk + K_X] * r_dot)
                                ) / work[wk + K_D]
    for i in range(7):
        xdot[i] = x[X_QDOT + i]
    psi = x[X_PSI]
    cpsi = math.cos(psi)
    spsi = math.sin(psi)
    xdot[X_X] = u * cpsi - v * spsi
    xdot[X_Y] = u * spsi + v * cpsi
    xdot[X_PSI] = r
    xdot[X_QDOT] = a_z
    xdot[X_QDOT + 1] = a_t
    xdot[X_QDOT + 2] = a_p
    xdot[X_U] = u_dot
    xdot[X_V] = v_dot
    xdot[X_R] = r_dot

    if fill:
        row[fullcar.COL_T] = t
        for i in range(3):
            row[fullcar.COL_Z_S + i] = x[i]
            row[fullcar.COL_Z_S + 3 + i] = x[X_QDOT + i]
        row[fullcar.COL_Z_S_DDOT] = a_z
        row[fullcar.COL_Z_S_DDOT + 1] = a_t
        row[fullcar.COL_Z_S_DDOT + 2] = a_p
        for k in range(4):
            row[fullcar.COL_Z_U_DDOT + k] = xdot[X_QDOT + 3 + k]
        row[fullcar.COL_PITCH_DEG] = theta * RAD2DEG
        row[fullcar.COL_PITCH_DEG + 1] = theta_dot * RAD2DEG
        row[fullcar.COL_ROLL_DEG] = phi_s * RAD2DEG
        row[fullcar.COL_ROLL_DEG + 1] = phi_s_dot * RAD2DEG
        row[fullcar.COL_Z_FRONT] = z_front
        row[fullcar.COL_Z_FRONT + 1] = z_rear
        total = F_front + F_rear
        row[fullcar.COL_LLT] = ((F_front - F_rear) / total if total > 0.0 else 0.0) - p[
            fullcar.P_LLT0]
        row[fullcar.COL_A_Y] = v_dot + u * r
        row[fullcar.COL_A_X] = u_dot - v * r
        w2 = phi_s_dot * phi_s_dot if exact else 0.0
        row[fullcar.COL_Z_G_DDOT] = a_z + Gz_p * a_p - (Gz - p[fullcar.P_RA0Z] - z_s) * w2
        row[fullcar.COL_Y_G_DDOT] = Gy_p * a_p - (Gy - p[fullcar.P_RA0Y]) * w2
        row[COL_U] = u
        row[COL_U + 1] = v
        row[COL_U + 2] = r * RAD2DEG
        row[COL_U + 3] = x[X_PSI] * RAD2DEG
        row[COL_U + 4] = x[X_X]
        row[COL_U + 5] = x[X_Y]
        beta = math.atan2(v, u) if u > 0.0 else 0.0
        row[COL_U + 6] = beta * RAD2DEG
        row[COL_U + 7] = delta_sw * RAD2DEG
        row[COL_U + 8] = r_dot * RAD2DEG
        row[COL_U + 9] = tilt * RAD2DEG
        # a run that spins out or rolls over ends here, cleanly (docs/handling.md)
        if u > 1.0 and (abs(beta) > p[H_SPIN_BETA]
                        or abs(r) * u > p[H_SPIN_YAW] * max(p[H_MU], p[H_MU + 1]) * g_full):
            return STATUS_SPUN_OUT
        if abs(phi_s) > p[H_ROLL_LIMIT]:
            return STATUS_ROLLED_OVER
        lift = p[H_LIFT_LIMIT]
        left_up = row[COL_LIFT] > lift and row[COL_LIFT + 2] > lift
        right_up = row[COL_LIFT + 1] > lift and row[COL_LIFT + 3] > lift
        if (left_up and phi_s_dot > 0.0) or (right_up and phi_s_dot < 0.0):
            return STATUS_ROLLED_OVER
    return STATUS_OK
