"""The laws on the rotation (geometric SO(3), quaternion error), integral action, minimum-snap references and the
region-of-attraction study: closed forms, an independent rotation library (scipy) and independent solvers as
oracles, small-angle equivalence with the paper's PD law, recovery from the issue's upsets."""

from __future__ import annotations

import math

import numpy as np
import pytest
from omnicopter._core import ffi, lib
from scipy.optimize import linprog
from scipy.spatial.transform import Rotation

import omnicopter as oc
from omnicopter import design
from omnicopter.attraction import region_of_attraction, upset_scenario
from omnicopter.controllers import FlightController
from omnicopter.trajectories import MinSnap, min_snap_coefficients, min_snap_cost, optimal_durations


def _mat(R):
    return [list(map(float, row)) for row in R]


def _random_rotations(rng, n):
    return Rotation.from_quat(rng.standard_normal((n, 4)))


# ---- error functions: closed forms ---------------------------------------------------------------
@pytest.mark.parametrize("angle_deg", [0.0, 1e-3, 10.0, 60.0, 90.0, 150.0, 179.0])
def test_errors_of_a_turn_about_one_axis_are_sine_and_twice_the_half_sine(angle_deg, rng):
    """R = R_d exp(theta n^): e_R = sin(theta) n (Lee et al. eq. 10), e_q = 2 sin(theta / 2) n."""
    th = math.radians(angle_deg)
    for _ in range(5):
        n = rng.standard_normal(3)
        n /= np.linalg.norm(n)
        Rd = _random_rotations(rng, 1)[0]
        R = Rd * Rotation.from_rotvec(th * n)
        e, E = ffi.new("float[3]"), ffi.new("float[3][3]")
        lib.oc_nl_so3_error(_mat(Rd.as_matrix()), _mat(R.as_matrix()), e, E)
        np.testing.assert_allclose(list(e), math.sin(th) * n, atol=2e-6)
        np.testing.assert_allclose(np.array([list(r) for r in E]), (Rd.inv() * R).as_matrix(), atol=2e-6)
        qd, q = Rd.as_quat()[[3, 0, 1, 2]], R.as_quat()[[3, 0, 1, 2]]
        eq = ffi.new("float[3]")
        lib.oc_nl_quat_error(list(map(float, qd)), list(map(float, q)), eq)
        np.testing.assert_allclose(list(eq), 2 * math.sin(th / 2) * n, atol=2e-6)
        # the double cover: -q is the same attitude and gives the same error
        lib.oc_nl_quat_error(list(map(float, qd)), list(map(float, -q)), eq)
        np.testing.assert_allclose(list(eq), 2 * math.sin(th / 2) * n, atol=2e-6)


def test_quaternion_error_takes_the_shorter_turn():
    """A turn of 200 deg about n is one of 160 deg about -n."""
    n = np.array([0.0, 0.6, 0.8])
    q = Rotation.from_rotvec(math.radians(200.0) * n).as_quat()[[3, 0, 1, 2]]
    eq = ffi.new("float[3]")
    lib.oc_nl_quat_error([1.0, 0.0, 0.0, 0.0], list(map(float, q)), eq)
    np.testing.assert_allclose(list(eq), -2 * math.sin(math.radians(80.0)) * n, atol=2e-6)


def test_quaternion_of_a_rotation_matches_scipy_on_every_branch(rng):
    """Shepperd's four branches: random rotations and turns of nearly 180 deg about each axis (where the trace
    branch would lose all precision)."""
    rots = list(_random_rotations(rng, 200)) + [
        Rotation.from_rotvec(math.radians(179.9) * np.eye(3)[k]) for k in range(3)
    ]
    q = ffi.new("float[4]")
    for r in rots:
        lib.oc_nl_quat_from_rotation(_mat(r.as_matrix()), q)
        ref = r.as_quat()[[3, 0, 1, 2]]
        ref = ref if ref[0] >= 0 else -ref
        np.testing.assert_allclose(list(q), ref, atol=3e-6)
        assert q[0] >= 0.0


def test_desired_rotation_has_the_thrust_axis_and_the_heading(rng):
    R = ffi.new("float[3][3]")
    for _ in range(100):
        b3 = rng.standard_normal(3)
        b3[2] = abs(b3[2]) + 0.05  # thrust axis below the horizon (body z down)
        b3 /= np.linalg.norm(b3)
        yaw = rng.uniform(-math.pi, math.pi)
        assert lib.oc_nl_rotation_from_axis(list(map(float, b3)), math.cos(yaw), math.sin(yaw), R) == 0
        M = np.array([list(r) for r in R])
        np.testing.assert_allclose(M.T @ M, np.eye(3), atol=3e-6)
        assert np.linalg.det(M) == pytest.approx(1.0, abs=3e-6)
        np.testing.assert_allclose(M[:, 2], b3, atol=1e-6)
        # b2 is normal to the heading (b2 = b3 x b1c / |.|), b1 as near it as b3 allows
        heading = np.array([math.cos(yaw), math.sin(yaw), 0.0])
        assert abs(np.dot(M[:, 1], heading)) < 3e-6
        assert np.dot(M[:, 0], heading) > 0.0
    # level thrust axis and heading psi: R is the yaw rotation itself
    lib.oc_nl_rotation_from_axis([0.0, 0.0, 1.0], math.cos(0.3), math.sin(0.3), R)
    np.testing.assert_allclose(np.array([list(r) for r in R]), Rotation.from_euler("z", 0.3).as_matrix(), atol=1e-6)
    # a thrust axis along the heading has no rotation: refused, R left as it was
    assert lib.oc_nl_rotation_from_axis([1.0, 0.0, 0.0], 1.0, 0.0, R) == -1


# ---- the laws ------------------------------------------------------------------------------------
def _law_inputs(fc, R_des, R, omega, omega_des=(0.0, 0.0, 0.0)):
    s = ffi.new("oc_fc_state *")
    m = ffi.new("oc_fc_measurement *")
    lib.oc_fc_reset(fc.c_fc_params, s)
    s.R_des = _mat(R_des)
    qd = ffi.new("float[4]")
    lib.oc_nl_quat_from_rotation(_mat(R_des), qd)
    s.q_des = list(qd)
    s.omega_des_B = list(omega_des)
    m.rot = _mat(R)
    q = ffi.new("float[4]")
    lib.oc_nl_quat_from_rotation(_mat(R), q)
    m.q = list(q)
    m.omega_B = list(map(float, omega))
    return s, m


#: The angles of the small-angle comparison (each Euler angle of R and R_d within this, rad) and its rates (rad/s).
SMALL_ANGLE_RAD = math.radians(0.5)
SMALL_RATE_RAD_S = 0.05


def _second_order_error(euler_des, euler):
    """The attitude error's rotation vector log(R_d^T R) to second order in the ZYX Euler angles.

    R = Rz(psi) Ry(theta) Rx(phi) = exp(psi e3^) exp(theta e2^) exp(phi e1^); the Baker-Campbell-Hausdorff series,
    log(e^A e^B) = A + B + [A, B] / 2 + ..., with [a^, b^] = (a x b)^, gives its rotation vector
    r(eta) = eta + q(eta) with q = (-psi theta, psi phi, -theta phi) / 2; then log(R_d^T R) = r - r_d - r_d x r / 2,
    that is (eta - eta_d) + q(eta) - q(eta_d) - eta_d x eta / 2 to second order. The laws' errors (sin|rho| rho^,
    2 sin(|rho| / 2) rho^) equal the rotation vector rho to second order too.
    """
    eta, eta_d = np.asarray(euler, dtype=float), np.asarray(euler_des, dtype=float)

    def q(x):
        phi, theta, psi = x
        return 0.5 * np.array([-psi * theta, psi * phi, -theta * phi])

    return (eta - eta_d) + q(eta) - q(eta_d) - 0.5 * np.cross(eta_d, eta)


def test_laws_on_the_rotation_equal_the_pd_law_at_small_angles(vehicle, rng):
    """Gains equal the Lyapunov constants b_i pd_kp_i, b_i pd_kd_i: near hover U2..U4 agree with eq. (7) to first
    order in the angles, and their difference is what the second-order terms predict.

    U_law = -pd_kp e - pd_kd w + c (w x J w) / b (c = J^-1 applied per axis, the gyroscopic term the laws cancel),
    its yaw part times cos(phi) cos(theta) (the yaw torque fading with the tilt), e = log(R_d^T R) + O(delta^3)
    (:func:`_second_order_error`); eq. (7) is U_pd = -pd_kp (eta - eta_d) - pd_kd w. The rate terms are the same in
    both (body rates, no desired rate). What is left is third order in the angles: the series' next terms
    (double commutators, 1/12 each, of rotations of at most delta) and the sine against the angle, |rho|^3 / 6 with
    |rho| <= 2 sqrt(3) delta (at most 6.9 delta^3): 9 delta^3 bounds their sum (a search over 10^5 pairs of
    rotations found at most 1.5 delta^3 for the series, 4.2 delta^3 with the sine); the rest is float32's rounding
    of U and of the rotations passed in (6e-8 relative).
    """
    third_order = 9.0
    delta, wmax = SMALL_ANGLE_RAD, SMALL_RATE_RAD_S
    pd = FlightController.create("stevens2012", "pd")
    kp = np.asarray(pd.gains.pd_kp)
    b = design.attitude_gains_b(vehicle)
    Ixx, Iyy, Izz = vehicle.inertia_kg_m2
    coupling = np.array([(Izz - Iyy) / Ixx, (Ixx - Izz) / Iyy, (Iyy - Ixx) / Izz]) / b
    for law in ("geometric", "quaternion"):
        fc = FlightController.create("stevens2012", law)
        # the rate shaping starts beyond the largest error here: the laws as published
        assert min(fc.c_cache.fc.nl_shape_lin) > 2 * delta * (1 + delta)
        for _ in range(300):
            e_des = rng.uniform(-1, 1, 3) * delta
            e = rng.uniform(-1, 1, 3) * delta
            w = rng.uniform(-1, 1, 3) * wmax
            Rd = Rotation.from_euler("ZYX", e_des[::-1]).as_matrix()
            R = Rotation.from_euler("ZYX", e[::-1]).as_matrix()
            s, m = _law_inputs(fc, Rd, R, w)
            U = ffi.new("float[3]")
            lib.oc_fc_rotation_law(fc.c_fc_params, ffi.addressof(fc.c_cache, "fc"), s, m, U)
            U = np.array(list(U))
            U_pd = pd.attitude_law(e_des, e, w).astype(float)
            ww = np.array([w[1] * w[2], w[0] * w[2], w[0] * w[1]])
            predicted = U_pd - kp * (_second_order_error(e_des, e) - (e - e_des)) + coupling * ww
            predicted[2] *= R[2, 2]
            bound = kp * third_order * delta**3 + 4e-7 * (np.abs(U_pd) + kp * delta) + 1e-9
            assert np.all(np.abs(U - predicted) <= bound), (law, U - predicted, bound)
            # first order: the difference from eq. (7) is second order, within kp 2 delta^2 and the rate products
            second = kp * 2 * delta**2 + np.abs(coupling) * wmax**2 + np.abs(U_pd) * delta**2
            assert np.all(np.abs(U - U_pd) <= second + bound), (law, U - U_pd, second)


def test_rate_shaping_leaves_the_linear_region_alone_and_bounds_the_rate_demand_beyond():
    """Within |e| <= a / k^2 the law is exactly the published one; beyond, the rate demand is
    sqrt(2 a (|e| - a / 2k^2)): continuous at the boundary, and at rest at a large error the angular
    acceleration asked is k_rate sqrt(2 a |e| ...) instead of k_angle |e|."""
    shaped = FlightController.create("stevens2012", "quaternion")
    plain = FlightController.create("stevens2012", "quaternion", nl_accel_max=(0.0, 0.0, 0.0))
    g = shaped.gains
    k = np.array(g.nl_k_angle) / np.array(g.nl_k_rate)
    a = np.array(g.nl_accel_max)
    b = design.attitude_gains_b(shaped.vehicle)
    lin = a / k**2
    for frac, inside in ((0.5, True), (3.0, False), (20.0, False)):  # 20: 2 rad, under pi
        th = float(frac * lin[0])
        Rd = np.eye(3)
        R = Rotation.from_rotvec([th, 0.0, 0.0]).as_matrix()
        outs = []
        for fc in (shaped, plain):
            s, m = _law_inputs(fc, Rd, R, (0.0, 0.0, 0.0))
            U = ffi.new("float[3]")
            lib.oc_fc_rotation_law(fc.c_fc_params, ffi.addressof(fc.c_cache, "fc"), s, m, U)
            outs.append(np.array(list(U)))
        e = 2 * math.sin(th / 2)
        if inside:
            np.testing.assert_allclose(outs[0], outs[1], rtol=1e-6, atol=1e-7)
        else:
            wd = math.sqrt(2 * a[0] * (e - lin[0] / 2))
            assert outs[0][0] * b[0] == pytest.approx(-g.nl_k_rate[0] * wd, rel=1e-4)
            assert abs(outs[0][0]) < abs(outs[1][0])


def test_yaw_torque_fades_with_the_tilt():
    fc = FlightController.create("stevens2012", "geometric")
    Rd = np.eye(3)
    U = ffi.new("float[3]")
    out = {}
    for tilt_deg in (0.0, 60.0, 120.0):
        R = (Rotation.from_euler("x", math.radians(tilt_deg)) * Rotation.from_euler("z", 0.2)).as_matrix()
        s, m = _law_inputs(fc, Rd, R, (0.0, 0.0, 0.0))
        lib.oc_fc_rotation_law(fc.c_fc_params, ffi.addressof(fc.c_cache, "fc"), s, m, U)
        out[tilt_deg] = U[2]
    assert out[0.0] < 0.0
    assert out[120.0] == 0.0  # inverted past 90 deg: no yaw torque at all


@pytest.mark.parametrize("law", ["geometric", "quaternion"])
@pytest.mark.parametrize("euler_deg", [(150.0, 0.0, 0.0), (0.0, 80.0, 120.0)])
def test_recovers_from_the_issues_upsets_without_touching_the_ground(law, euler_deg):
    """From 30 m, rolled 150 deg, or pitched 80 deg and yawed 120 deg, at hover rotor speeds (motor lags, no
    noise), with the default failure checks (upset_scenario's): flown to 15 s, within 1 cm of the hover point then,
    never below 5 m."""
    sc = upset_scenario(30.0, 15.0).replace(initial={"euler_deg": list(euler_deg)})
    assert sc["checks"] == oc.load_scenario("hover")["checks"]  # the defaults
    r = oc.simulate("stevens2012", sc, law, seed=1)
    assert r.metadata.get("failure") is None and r.t[-1] == pytest.approx(15.0)
    assert r.metrics["final_error_m"] < 0.01
    assert r.data["z"].max() < -5.0


def test_the_papers_laws_do_not_recover_from_a_150_degree_roll():
    sc = upset_scenario(30.0, 15.0).replace(initial={"euler_deg": [150.0, 0.0, 0.0]})
    r = oc.simulate("stevens2012", sc, "pd", seed=1)
    assert r.metadata["failure"]["check"] == "ground_strike"


def test_m2_holds_a_pitched_attitude_over_a_fixed_point():
    """In M2 the whole pose is held: pitched 5 deg over a fixed point, the fans cancelling the tilted thrust's
    sideways pull (no noise). This vehicle's fans (about 1 N each) can cancel at most a tilt of
    atan(lateral_accel_max / g) = 6.8 deg: asked for 15 deg it holds that limit and still the point."""
    from omnicopter.controllers import FlightController

    limit = math.degrees(
        math.atan(FlightController.create("stevens2012", "pd", mode="m2").lateral_accel_max_m_s2 / 9.80665)
    )
    base = oc.load_scenario("hover").replace(noise={"enabled": False}, disturbance={"enabled": False}, duration_s=8.0)
    for law in ("pd", "geometric", "quaternion"):
        for pitch, expect in ((5.0, 5.0), (15.0, limit)):
            sc = base.replace(controller={"mode": "m2", "attitude_deg": [0.0, pitch]})
            r = oc.simulate("stevens2012", sc, law, seed=1)
            d = r.data
            last = d["t"] >= 6.0
            assert np.degrees(d["pitch"][last]).mean() == pytest.approx(expect, abs=0.2), (law, pitch)
            assert r.metrics["final_error_m"] < 0.01


# ---- integral action -----------------------------------------------------------------------------
def test_integral_action_removes_the_hover_offset():
    """The built-in hover (motor lags, the paper's noise and disturbances) sits about 14 cm below its set-point
    without integral action (every seed over 10 cm); with it, the mean error over the last 5 s is under 2 cm
    (median of eight seeds; the largest under 3 cm: what is left is the paper's 10 cm position noise and its slow
    disturbance sine, averaged over 5 s)."""
    base = oc.load_scenario("hover")
    bias = {}
    for integral in (False, True):
        sc = base.replace(controller={"integral": integral})
        out = []
        for seed in range(8):
            d = oc.simulate("stevens2012", sc, "pd", seed=seed).data
            last = d["t"] >= 15.0
            out.append(np.linalg.norm([(d[a] - d[a + "_ref"])[last].mean() for a in ("x", "y", "z")]))
        bias[integral] = np.array(out)
    assert bias[False].min() > 0.10
    assert np.median(bias[True]) < 0.02
    assert bias[True].max() < 0.03


def test_integral_holds_while_saturated_and_stays_in_its_bound():
    fc = FlightController.create("stevens2012", "pd", integral=True, integral_max_m_s2=0.5)
    s = ffi.new("oc_fc_state *")
    m = ffi.new("oc_fc_measurement *")
    ref = ffi.new("oc_fc_reference *")
    lib.oc_fc_reset(fc.c_fc_params, s)
    m.tilt_cos = 1.0
    ref.p_N = [0.0, 0.0, -1.0]
    m.p_N = [0.0, 0.0, 0.0]  # 1 m below
    cache = ffi.addressof(fc.c_cache, "fc")
    lib.oc_fc_position_update(fc.c_fc_params, cache, ref, m, s)
    ki, dt = fc.gains.pos_ki[2], 1.0 / fc.position_hz
    assert s.integral_m_s2[2] == pytest.approx(-ki * dt, rel=1e-6)
    s.saturation = lib.OC_SAT_THRUST
    before = s.integral_m_s2[2]
    lib.oc_fc_position_update(fc.c_fc_params, cache, ref, m, s)
    assert s.integral_m_s2[2] == before  # anti-windup: nothing added on a saturated tick
    s.saturation = 0
    for _ in range(2000):
        lib.oc_fc_position_update(fc.c_fc_params, cache, ref, m, s)
    assert s.integral_m_s2[2] == pytest.approx(-0.5)


def test_integral_gains_follow_ziegler_nichols_ratio_and_keep_the_loop_stable():
    kp, kd = design.DEFAULT_POS_KP, design.DEFAULT_POS_KD
    ki = design.integral_gains(kp, kd)
    for p, d, i in zip(kp, kd, ki, strict=True):
        assert i == pytest.approx(p * p / (4 * d))
        assert np.all(np.roots([1.0, d, p, i]).real < 0)
    # overriding the loop's gains moves its integral gain with them
    fc = FlightController.create("stevens2012", "pd", pos_kp=(2.0, 2.0, 9.0))
    assert fc.gains.pos_ki == pytest.approx(design.integral_gains((2.0, 2.0, 9.0), fc.gains.pos_kd))


# ---- the allocation's attitude share -------------------------------------------------------------
def test_allocation_gives_the_largest_attitude_share_any_thrust_allows(rng):
    """When no thrust fits the whole attitude demand, the share given is the largest feasible one (an LP over
    the squared speeds and the share, HiGHS as the oracle) to float rounding, and the rotors get thrust even when
    none was asked (an inverted vehicle must still turn)."""
    fc = FlightController.create("stevens2012", "pd")
    v = fc.vehicle
    E = design.allocation_effectiveness(v)
    w_max = np.asarray(v.rotor_speed_max_rad_s, dtype=float) ** 2
    checked = 0
    for _ in range(300):
        U = np.array([rng.uniform(0.0, 25.0), *rng.uniform(-3, 3, 2), rng.uniform(-1, 1)])
        a = fc.allocate(U)
        if not a.saturation & lib.OC_SAT_ATTITUDE:
            continue
        # max lam s.t. E[1:] w = lam U[1:], 0 <= w <= w_max (thrust free)
        c = np.zeros(6)
        c[5] = -1.0
        A_eq = np.hstack([E[1:], -U[1:, None]])
        res = linprog(c, A_eq=A_eq, b_eq=np.zeros(3), bounds=[*zip(np.zeros(5), w_max, strict=True), (0, 1)])
        lam_opt = res.x[5]
        lam = np.dot(a.U_achieved[1:], U[1:]) / np.dot(U[1:], U[1:])
        # exact to float rounding (the bisection it replaced was within 2^-8 below)
        assert lam == pytest.approx(lam_opt, abs=2e-4)
        assert lam <= lam_opt + 2e-4  # never more than fits
        assert a.U_achieved[0] > 0.0
        checked += 1
    assert checked > 50


# ---- minimum snap --------------------------------------------------------------------------------
def test_one_segment_minimum_snap_is_the_known_septic():
    """Rest to rest in one segment: p(u) = 35u^4 - 84u^5 + 70u^6 - 20u^7."""
    c = min_snap_coefficients(np.array([[0.0], [1.0]]), np.array([2.0]))[0, :, 0]
    np.testing.assert_allclose(c, [0, 0, 0, 0, 35, -84, 70, -20], atol=1e-9)


def test_minimum_snap_is_the_optimum_of_an_independent_higher_degree_qp():
    """The spline of min_snap_coefficients (degree 7, C6 at the waypoints) has the least snap among all
    piecewise polynomials of degree 9 through the same waypoints with the same end conditions and C3 joins:
    its KKT system, solved here independently, reaches the same cost and the same positions."""
    pts = np.array([[0.0], [1.0], [-0.5], [2.0]])
    T = np.array([1.0, 1.5, 0.8])
    ours = min_snap_coefficients(pts, T)
    deg = 9
    n, m = len(T), deg + 1

    def row(d, u, Ti):
        return np.array([math.perm(k, d) * u ** (k - d) / Ti**d if k >= d else 0.0 for k in range(m)])

    Q = np.zeros((n * m, n * m))
    for i, Ti in enumerate(T):
        for k in range(4, m):
            for j in range(4, m):
                Q[i * m + k, i * m + j] = math.perm(k, 4) * math.perm(j, 4) / (k + j - 7) / Ti**7
    A, b = [], []
    for d in range(4):
        r = np.zeros(n * m)
        r[:m] = row(d, 0.0, T[0])
        A.append(r)
        b.append(pts[0, 0] if d == 0 else 0.0)
        r = np.zeros(n * m)
        r[-m:] = row(d, 1.0, T[-1])
        A.append(r)
        b.append(pts[-1, 0] if d == 0 else 0.0)
    for i in range(1, n):
        for side, u, Ti in ((i - 1, 1.0, T[i - 1]), (i, 0.0, T[i])):
            r = np.zeros(n * m)
            r[side * m : side * m + m] = row(0, u, Ti)
            A.append(r)
            b.append(pts[i, 0])
        for d in range(1, 4):
            r = np.zeros(n * m)
            r[(i - 1) * m : i * m] = row(d, 1.0, T[i - 1])
            r[i * m : i * m + m] = -row(d, 0.0, T[i])
            A.append(r)
            b.append(0.0)
    A, b = np.array(A), np.array(b)
    K = np.block([[2 * Q, A.T], [A, np.zeros((len(A), len(A)))]])
    sol = np.linalg.lstsq(K, np.concatenate([np.zeros(n * m), b]), rcond=None)[0][: n * m]
    cost_qp = sol @ Q @ sol
    assert min_snap_cost(ours, T) == pytest.approx(cost_qp, rel=1e-6)
    u = np.linspace(0, 1, 7)
    for i in range(n):
        ours_p = [np.polyval(ours[i, ::-1, 0], x) for x in u]
        qp_p = [np.polyval(sol[i * m : i * m + m][::-1], x) for x in u]
        np.testing.assert_allclose(ours_p, qp_p, atol=1e-6)


def test_minimum_snap_reference_passes_its_waypoints_smoothly_and_at_rest_at_the_ends():
    ref = MinSnap(
        (0.0, 0.0, -1.0, 0.0), ((1.0, 1.0, 0.0, -1.5, 0.0), (2.5, 1.0, 1.0, -1.0, 0.5), (4.0, 0.0, 0.0, -1.0, 0.0))
    )
    s = ref.sample(np.array([0.0, 1.0, 2.5, 4.0, 5.0]))
    np.testing.assert_allclose(s.p, [[0, 0, -1], [1, 0, -1.5], [1, 1, -1], [0, 0, -1], [0, 0, -1]], atol=1e-9)
    np.testing.assert_allclose(s.yaw[[0, 2]], [0.0, 0.5], atol=1e-9)
    for k in (s.v, s.a, s.j):
        np.testing.assert_allclose(k[[0, 3, 4]], 0.0, atol=1e-9)
    # continuity of velocity, acceleration and jerk across a waypoint, and derivatives consistent
    eps = 1e-6
    lo, hi = ref.sample(np.array([1.0 - eps])), ref.sample(np.array([1.0 + eps]))
    for k in ("v", "a", "j"):
        np.testing.assert_allclose(getattr(lo, k), getattr(hi, k), atol=1e-4)
    t = np.linspace(0.1, 3.9, 50)
    h = 1e-5
    up, dn, mid = ref.sample(t + h), ref.sample(t - h), ref.sample(t)
    np.testing.assert_allclose((up.p - dn.p) / (2 * h), mid.v, atol=1e-5)
    np.testing.assert_allclose((up.a - dn.a) / (2 * h), mid.j, atol=1e-4)


def test_optimal_time_allocation_lowers_the_snap_and_keeps_the_total_time():
    pts = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.0, 0.3, 0.0], [0.0, 0.0, 0.0]])
    given = np.array([2.0, 2.0, 2.0])
    best = optimal_durations(pts, 6.0, given)
    assert best.sum() == pytest.approx(6.0)
    assert min_snap_cost(min_snap_coefficients(pts, best), best) < 0.9 * min_snap_cost(
        min_snap_coefficients(pts, given), given
    )
    assert best[1] < best[0]  # the short middle segment gets less time


def test_flatness_feed_forward_improves_tracking_of_the_min_snap_loop():
    """The laws on the rotation feed forward the body rates of the reference's jerk: dropping the jerk from the
    reference rows (no feed-forward) makes the tracking error larger (no noise)."""
    sc = oc.load_scenario("min-snap").replace(noise={"enabled": False}, disturbance={"enabled": False})
    with_ff = oc.simulate("stevens2012", sc, "geometric", seed=1).metrics["rms_tracking_error_m"]

    class NoJerk:
        def __init__(self, ref):
            self.ref = ref

        def sample(self, t):
            s = self.ref.sample(t)
            return type(s)(s.t, s.p, s.v, s.a, s.yaw, np.zeros_like(s.j))

    import omnicopter.scenario as scenario_module

    original = scenario_module.Scenario.reference
    try:
        scenario_module.Scenario.reference = lambda self: NoJerk(original(self))
        without = oc.simulate("stevens2012", sc, "geometric", seed=1).metrics["rms_tracking_error_m"]
    finally:
        scenario_module.Scenario.reference = original
    assert with_ff < 0.8 * without


def test_min_snap_scenario_refuses_times_that_do_not_increase(tmp_path):
    from omnicopter.errors import InputFileError

    bad = tmp_path / "s.toml"
    bad.write_text(
        'name = "x"\nduration_s = 5.0\n[reference]\nkind = "min-snap"\n'
        "waypoints = [[1.0, 1, 0, -1, 0], [1.0, 2, 0, -1, 0]]\n"
    )
    with pytest.raises(InputFileError, match="reference.waypoints"):
        oc.load_scenario(bad)


# ---- region of attraction ------------------------------------------------------------------------
def test_region_of_attraction_is_deterministic_and_orders_the_laws():
    """A small study (the report flies 10,000 per law): the same seed gives the same answer; the laws on the
    rotation recover from more upsets than the paper's; and every run's initial attitude is a unit quaternion
    with a uniform distribution's mean tilt (90 + 2/pi x 45 ... : E[cos tilt] = 0 for uniform SO(3))."""
    a = region_of_attraction(n=400, seed=3, laws=("pd", "quaternion"), duration_s=10.0)
    b = region_of_attraction(n=400, seed=3, laws=("pd", "quaternion"), duration_s=10.0)
    for law in a.laws:
        np.testing.assert_array_equal(a.laws[law].recovered, b.laws[law].recovered)
    assert a.laws["quaternion"].fraction > a.laws["pd"].fraction + 0.2
    np.testing.assert_allclose(np.linalg.norm(a.quaternions, axis=1), 1.0, atol=1e-12)
    cos_tilt = np.cos(np.radians(a.laws["pd"].tilt_deg))
    assert abs(cos_tilt.mean()) < 4 / math.sqrt(3 * 400)
    rows = a.table()
    assert [r["law"] for r in rows] == ["pd", "quaternion"]
