"""M2 allocation (core/fc/oc_tilt_allocation.c): the constant 6 x 8 effectiveness against hand-computed
entries and the plant model, and 10,000 random demands (feasible and not, with and without the servos' rate
window) against an independent LP oracle (scipy's HiGHS): the same achieved wrench, never worse in the stated
priority order (thrust and attitude torque, then the vertical actuators nearest mid-range unless the whole
lateral demand fits elsewhere, then the lateral force)."""

import math
import os

import numpy as np
import pytest
import scipy.optimize
from omnicopter._core import ffi, lib

from omnicopter import controllers, design, load_vehicle, model

V = load_vehicle("stevens2012")
FC = controllers.FlightController.create(V, mode="m2", lateral_accel_max_m_s2=0.0)
E6 = design.tilt_effectiveness(V)
W_MAX = np.array(V.rotor_speed_max_rad_s) ** 2
A_MIN, A_MAX = math.radians(V.servo_angle_min_deg), math.radians(V.servo_angle_max_deg)
STEP = math.radians(V.servo_rate_max_deg_s) / FC.attitude_hz
X_COLS, Y_COLS = [2, 4, 6], [3, 5, 7]
# normalised: vertical rows (fz, tau) over (w1, w2, x3, x4, x5); lateral rows (fx, fy) over (y3, y4, y5)
EV = np.column_stack(
    [E6[2:, 0] * W_MAX[0], E6[2:, 1] * W_MAX[1], *(E6[2:, c] * W_MAX[2 + i] for i, c in enumerate(X_COLS))]
)
EL = np.column_stack([E6[:2, c] * W_MAX[2 + i] for i, c in enumerate(Y_COLS)])
WEIGHT = V.mass_kg * V.gravity_m_s2


def test_effectiveness_against_hand_computed_entries():
    kf_c, kf_f = V.central_thrust_coefficient_n_s2, V.fan_thrust_coefficient_n_s2
    l = V.arm_length_m
    for i, az in enumerate(np.radians(V.fan_azimuth_deg)):
        r = l * np.array([math.cos(az), math.sin(az), 0.0])
        # vertical thrust (0, 0, -kF): torque r x (0, 0, -kF) = (-kF r_y, kF r_x, 0)
        np.testing.assert_allclose(E6[:, X_COLS[i]], [0, 0, -kf_f, -kf_f * r[1], kf_f * r[0], 0], atol=1e-15)
        # radial thrust kF inward: no torque about the centre of mass (the fans lie in its plane)
        np.testing.assert_allclose(E6[:, Y_COLS[i]], [-kf_f * r[0] / l, -kf_f * r[1] / l, 0, 0, 0, 0], atol=1e-15)
    km = V.central_moment_coefficient_nm_s2
    np.testing.assert_allclose(E6[:, 0], [0, 0, -kf_c, 0, 0, km], atol=1e-15)  # spin +1
    np.testing.assert_allclose(E6[:, 1], [0, 0, -kf_c, 0, 0, -km], atol=1e-15)  # spin -1


def test_effectiveness_is_the_plant_model_at_every_angle():
    """The plant's effectiveness is linear in the fan axis: column(a) = sin a x-column + cos a y-column."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        a = rng.uniform(0.0, math.pi, 3)
        E = model.effectiveness(V, a)
        for i in range(3):
            expected = math.sin(a[i]) * E6[:, X_COLS[i]] + math.cos(a[i]) * E6[:, Y_COLS[i]]
            np.testing.assert_allclose(E[:, 2 + i], expected, rtol=1e-12, atol=1e-18)


def _window(a0):
    """Each fan's angle window for present angles a0 (None: the whole range), and its largest sin."""
    if a0 is None:
        lo, hi = np.full(3, A_MIN), np.full(3, A_MAX)
    else:
        lo, hi = np.maximum(A_MIN, a0 - STEP), np.minimum(A_MAX, a0 + STEP)
    top = np.where((lo <= math.pi / 2) & (hi >= math.pi / 2), 1.0, np.maximum(np.sin(lo), np.sin(hi)))
    return lo, hi, top


def _normalised(r):
    w = (r.rotor_speeds_rad_s.astype(float) / np.sqrt(W_MAX)) ** 2
    a = r.fan_angles_rad.astype(float)
    return w[:2], w[2:] * np.sin(a), w[2:] * np.cos(a)


def _fan_rows(lo_a, hi_a, polygon, inner):
    """A_ub rows over (w1, w2, x3..5, y3..5) for the wedges and the speed discs (a polygon, inscribed when
    ``inner``): y <= x cot(lo), y >= x cot(hi), cos(th) x + sin(th) y <= rho."""
    rows, rhs = [], []
    rho = math.cos(math.pi / polygon) if inner else 1.0
    for i in range(3):
        xi, yi = 2 + i, 5 + i
        r = np.zeros(8)
        r[yi], r[xi] = 1.0, -1.0 / math.tan(lo_a[i])
        rows.append(r), rhs.append(0.0)
        r = np.zeros(8)
        r[yi], r[xi] = -1.0, 1.0 / math.tan(hi_a[i])
        rows.append(r), rhs.append(0.0)
        for th in np.linspace(0, 2 * math.pi, polygon, endpoint=False):
            r = np.zeros(8)
            r[xi], r[yi] = math.cos(th), math.sin(th)
            rows.append(r), rhs.append(rho)
    return np.array(rows), np.array(rhs)


def _bounds(top):
    return [(0.0, 1.0)] * 2 + [(0.0, t) for t in top] + [(-1.0, 1.0)] * 3


def _margin_lp(vertical, lateral, lo_a, hi_a, top, inner=True):
    """The largest common slack delta of every inequality (inscribed discs) with the vertical and lateral
    parts met exactly; None if even delta = -inf is infeasible (the equalities cannot hold)."""
    A, b = _fan_rows(lo_a, hi_a, 48, inner)
    n = 9  # 8 actuator components and delta
    A_ub = np.hstack([A, np.ones((len(A), 1))])
    # box bounds as inequalities with the slack too
    for k, (lo, hi) in enumerate(_bounds(top)):
        r = np.zeros(n)
        r[k], r[-1] = 1.0, 1.0
        A_ub = np.vstack([A_ub, r])
        b = np.append(b, hi)
        r = np.zeros(n)
        r[k], r[-1] = -1.0, 1.0
        A_ub = np.vstack([A_ub, r])
        b = np.append(b, -lo)
    A_eq = np.zeros((4 + (lateral is not None) * 2, n))
    A_eq[:4, :5] = EV
    b_eq = list(vertical)
    if lateral is not None:
        A_eq[4:, 5:8] = EL
        b_eq += list(lateral)
    c = np.zeros(n)
    c[-1] = -1.0
    res = scipy.optimize.linprog(
        c, A_ub=A_ub, b_ub=b, A_eq=A_eq, b_eq=b_eq, bounds=[(None, None)] * 8 + [(-1, 1)], method="highs"
    )
    return -res.fun if res.status == 0 else None


def _nearest_thrust_lp(vertical, top, share=1.0):
    """M1's priority with the window's fan bounds: the attitude torques exact (times ``share``), the vertical force
    as near the demand as the limits allow; the least |fz - fz_demand|, or None if no thrust gives that torque."""
    # variables: w1, w2, x3..5, e
    A_eq = np.hstack([EV[1:], np.zeros((3, 1))])
    A_ub = np.array([[*EV[0], -1.0], [*(-EV[0]), -1.0]])
    b_ub = [vertical[0], -vertical[0]]
    bounds = [(0.0, 1.0)] * 2 + [(0.0, t) for t in top] + [(0.0, None)]
    b_eq = share * np.asarray(vertical[1:], dtype=float)
    res = scipy.optimize.linprog(
        [0, 0, 0, 0, 0, 1.0], A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=b_eq, bounds=bounds, method="highs"
    )
    return res.fun if res.status == 0 else None


def _torque_share_lp(vertical, top):
    """The largest lam in [0, 1] for which some thrust gives lam times the torque demand, every vertical actuator
    within its bounds (the fans' at their window's top): docs/controllers.md, M1's rule when no U1 fits."""
    tau = np.asarray(vertical[1:], dtype=float)
    A_eq = np.hstack([EV[1:], -tau.reshape(3, 1)])
    bounds = [(0.0, 1.0)] * 2 + [(0.0, t) for t in top] + [(0.0, 1.0)]
    res = scipy.optimize.linprog([0, 0, 0, 0, 0, -1.0], A_eq=A_eq, b_eq=np.zeros(3), bounds=bounds, method="highs")
    assert res.status == 0  # lam = 0 (no torque, rotors stopped) is always feasible
    return -res.fun


def _y_bounds(x, lo_a, hi_a):
    """Each fan's interval of y at fixed vertical x: its wedge cut by its speed limit."""
    bounds = []
    for i in range(3):
        root = math.sqrt(max(0.0, 1.0 - x[i] ** 2))
        ylo = max(x[i] / math.tan(hi_a[i]), -root)
        yhi = min(x[i] / math.tan(lo_a[i]), root)
        bounds.append((ylo, max(ylo, yhi)))
    return bounds


def _lambda_lp(x, lateral, lo_a, hi_a):
    """The largest lam in [0, 1] with L y = lam f and every fan within its interval at fixed vertical x."""
    bounds = _y_bounds(x, lo_a, hi_a)
    A_eq = np.hstack([EL, -np.asarray(lateral, dtype=float).reshape(2, 1)])
    res = scipy.optimize.linprog(
        [0, 0, 0, -1.0], A_eq=A_eq, b_eq=[0.0, 0.0], bounds=bounds + [(0.0, 1.0)], method="highs"
    )
    return -res.fun if res.status == 0 else None


def _random_case(rng, kind):
    a0 = None if rng.random() < 0.5 else rng.uniform(A_MIN, A_MAX, 3)
    lo_a, hi_a, top = _window(a0)
    # actuators within every limit: a feasible demand by construction
    w = rng.uniform(0.0, 1.0, 2)
    r = rng.uniform(0.0, 1.0, 3)
    a = rng.uniform(lo_a, hi_a)
    x, y = r * np.sin(a), r * np.cos(a)
    vertical = EV @ np.concatenate([w, x])
    lateral = EL @ y
    if kind == "lateral":  # beyond the fans: 1.5 to 4 times what the random state gave, or a fixed large push
        lateral = lateral * rng.uniform(1.5, 4.0) + rng.normal(0, 1.0, 2)
    elif kind == "vertical":  # thrust beyond the rotors or torques beyond the fans
        vertical = vertical * np.array([rng.uniform(1.2, 2.5), *rng.uniform(-4, 4, 3)])
        lateral = lateral + rng.normal(0, 0.5, 2)
    wrench = np.array([lateral[0], lateral[1], *vertical])
    return wrench, a0, (lo_a, hi_a, top)


# The sanitized run (scripts/test_sanitized.sh) draws a quarter of the oracle's demands: the sanitizers check the C
# paths, which a quarter runs through; the time is scipy's LPs. The plain run draws all 10,000.
ORACLE_SHARE = float(os.environ.get("OC_TEST_ORACLE_SHARE", "1"))


@pytest.mark.parametrize("kind, count", [("feasible", 4000), ("lateral", 3000), ("vertical", 3000)])
def test_random_demands_against_the_lp_oracle(kind, count):
    count = max(200, int(count * ORACLE_SHARE))
    rng = np.random.default_rng({"feasible": 1, "lateral": 2, "vertical": 3}[kind])
    exact, scaled, nearest, thrust_moved, torque_scaled = 0, 0, 0, 0, 0
    for _ in range(count):
        wrench, a0, (lo_a, hi_a, top) = _random_case(rng, kind)
        r = FC.allocate_wrench(wrench, a0)
        wc, x, y = _normalised(r)
        # every output within its limits, the angles within the rate window
        assert np.all(r.rotor_speeds_rad_s <= np.sqrt(W_MAX) * (1 + 1e-6))
        assert np.all(r.fan_angles_rad >= lo_a - 1e-5) and np.all(r.fan_angles_rad <= hi_a + 1e-5), (a0, r)
        got = r.wrench_achieved.astype(float)
        vertical_ok = np.allclose(got[2:], wrench[2:], atol=2e-4 + 2e-5 * np.abs(wrench[2:]))
        lateral_ok = np.allclose(got[:2], wrench[:2], atol=2e-4 + 2e-5 * np.abs(wrench[:2]))
        if vertical_ok and lateral_ok:
            exact += 1
            assert r.saturation & ~controllers.SAT_CLIPPED == 0 or r.lateral_scale > 0.9999, r
            continue
        assert r.saturated, (wrench, r)
        if not vertical_ok:
            # priority 1: the vertical part fits nowhere (with room to spare), or it would have been met
            margin = _margin_lp(wrench[2:], None, lo_a, hi_a, top)
            assert margin is None or margin < 1e-4, (wrench, a0, margin, r)
            # attitude before thrust: when some thrust gives the whole torque, the torque is met and the thrust
            # is the nearest such (M1's rule, here with each fan's window bound)
            gap = _nearest_thrust_lp(wrench[2:], top)
            if gap is not None:
                assert np.all(np.abs(got[3:] - wrench[3:]) <= 1e-4 + 1e-4 * np.abs(wrench[3:])), (wrench, got, a0)
                assert abs(got[2] - wrench[2]) == pytest.approx(gap, abs=2e-3 + 1e-4 * abs(wrench[2]))
                thrust_moved += 1
            else:
                # no thrust gives the whole torque: M1's rule with the window's fan bounds, the torque scaled down in
                # its direction by the largest share lam some thrust lets through, the thrust nearest for that share
                lam = _torque_share_lp(wrench[2:], top)
                tau = wrench[3:]
                lam_got = got[3:] @ tau / (tau @ tau)
                assert lam_got == pytest.approx(lam, abs=2e-4), (wrench, a0, got, lam)
                assert np.linalg.norm(got[3:] - lam_got * tau) <= 1e-4 * (1 + np.linalg.norm(tau)), (wrench, a0, got)
                gap = _nearest_thrust_lp(wrench[2:], top, share=lam)
                assert abs(got[2] - wrench[2]) == pytest.approx(gap, abs=2e-3 + 1e-4 * abs(wrench[2])), (wrench, a0)
                torque_scaled += 1
            continue
        # vertical met: the whole lateral demand must fit nowhere, or only with almost no room
        margin = _margin_lp(wrench[2:], wrench[:2], lo_a, hi_a, top)
        assert margin is None or margin < 2e-3, (wrench, a0, margin, r)
        # priority 3 at the kept vertical solution: the largest lam, achieved in the demand's direction
        lam = _lambda_lp(x, wrench[:2], lo_a, hi_a)
        if lam is not None:
            assert r.lateral_scale == pytest.approx(lam, abs=2e-4), (wrench, a0, r, lam)
            np.testing.assert_allclose(got[:2], lam * wrench[:2], atol=3e-4)
            scaled += 1
        else:
            # no lam in [0, 1] fits (the rate windows force a lateral force): the nearest lateral force, against
            # scipy's bounded least squares
            b = np.array(_y_bounds(x, lo_a, hi_a))
            b[:, 1] = np.maximum(b[:, 1], b[:, 0] + 1e-12)  # lsq_linear wants lo < hi (a stopped fan: lo = hi)
            best = scipy.optimize.lsq_linear(EL, wrench[:2], bounds=(b[:, 0], b[:, 1]), tol=1e-12)
            ours = np.linalg.norm(got[:2] - wrench[:2])
            assert ours <= np.linalg.norm(EL @ best.x - wrench[:2]) + 3e-4, (wrench, a0, r, best.x)
            nearest += 1
    # the cases each branch checked (a branch that never ran would check nothing)
    if kind == "feasible":
        assert exact >= 0.99 * count, (exact, count)  # the rest: the lateral demand fits only in a sliver of s
    elif kind == "lateral":
        assert scaled > 0.3 * count and nearest > 0.1 * count, (exact, scaled, nearest)
    else:
        assert thrust_moved > 0.1 * count and torque_scaled > 0.3 * count, (exact, scaled, thrust_moved, torque_scaled)


def test_feasible_small_demands_use_the_stated_rule():
    """Rule: M1's least-squares s (rotors nearest mid-range) and t = 0 (no squeeze: the radial components
    are the minimum-norm solution, orthogonal to the squeeze direction n_L = (1, 1, 1)/sqrt(3))."""
    rng = np.random.default_rng(9)
    hover = np.array([0.0, 0.0, -WEIGHT, 0.0, 0.0, 0.0])
    m1 = controllers.allocate(V, hover, mode="m1")
    for _ in range(500):
        wrench = hover + np.concatenate([rng.normal(0, 0.2, 2), [0.0], rng.normal(0, 0.005, 3)])
        r = FC.allocate_wrench(wrench)
        assert not r.saturated
        wc, x, y = _normalised(r)
        assert abs(y.sum()) < 1e-4
    r = FC.allocate_wrench(hover)
    np.testing.assert_allclose(r.rotor_speeds_rad_s, m1.rotor_speeds_rad_s, rtol=1e-5)
    np.testing.assert_allclose(r.fan_angles_rad, math.pi / 2, atol=1e-6)


def test_lateral_capacity_at_zero_attitude_from_the_geometry():
    """In hover the fans sit at the rule's x (mid-range: x = (Omega/Omega_max)^2 = 0.49), and 60 deg of tilt
    either way lets each push x tan(60 deg) of its largest thrust inwards or outwards (inside its speed limit);
    the three at 120 deg give twice that along a fan's axis, sqrt(3) times across it."""
    hover = FC.allocate_wrench([0, 0, -WEIGHT, 0, 0, 0])
    x = float((hover.rotor_speeds_rad_s[2] / math.sqrt(W_MAX[2])) ** 2)
    assert 0.45 < x < 0.55 and math.hypot(x, x * math.tan(math.radians(60))) < 1
    cap = controllers.lateral_capacity(FC, directions=12)
    unit = V.fan_thrust_coefficient_n_s2 * W_MAX[2] * x * math.tan(math.radians(60)) / V.mass_kg
    assert cap.max() == pytest.approx(2 * unit, rel=1e-4)
    assert cap.min() == pytest.approx(math.sqrt(3) * unit, rel=1e-4)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="6 finite numbers"):
        controllers.allocate(V, [0.0, 1.0])
    with pytest.raises(ValueError, match="6 finite numbers"):
        controllers.allocate(V, "abc", mode="m1")
    with pytest.raises(ValueError, match="3 finite angles"):
        controllers.allocate(V, [0, 0, -WEIGHT, 0, 0, 0], fan_angles_rad=[1.0, float("nan"), 1.0])


# ---- the flight step's M2: speeds at the angles held, the fans' angles once a servo frame -------------------------
FRAME_EVERY = max(1, round(FC.attitude_hz / V.servo_frame_hz))
FRAME_STEP = math.radians(V.servo_rate_max_deg_s) * FRAME_EVERY / FC.attitude_hz


def _frame_call(name, *args):
    cache = FC.c_cache
    tilt = ffi.addressof(FC.c_params, "fc", "tilt")
    alloc = ffi.addressof(FC.c_params, "fc", "alloc")
    c_tilt, c_alloc = ffi.addressof(cache, "fc", "tilt"), ffi.addressof(cache, "fc", "alloc")
    if name == "speeds":
        return lib.oc_tilt_speeds(alloc, c_alloc, *args)
    if name == "frame":
        return lib.oc_tilt_frame(tilt, c_tilt, *args)
    if name in ("directions",):
        return lib.oc_tilt_frame_directions(tilt, c_tilt, *args)
    return getattr(lib, "oc_tilt_frame_" + name)(c_tilt, *args)


def _state(a0):
    st = ffi.new("oc_tilt_state *")
    lib.oc_tilt_state_set(st, list(map(float, a0)))
    return st


def _speeds(st, U):
    out = ffi.new("oc_tilt_result *")
    _frame_call("speeds", st, list(map(float, U)), 1, out)
    w = (np.array(list(out.rotor_speed_rad_s), dtype=float) / np.sqrt(W_MAX)) ** 2
    return out, w


def _frame_case(rng):
    """Fans at random angles in range, a vertical demand near hover the rotors can meet, a lateral demand of up to
    twice what the fans' window over a frame allows."""
    a0 = rng.uniform(A_MIN, A_MAX, 3)
    w = rng.uniform(0.2, 0.8, 2)
    r = rng.uniform(0.2, 0.8, 3)
    vertical = EV @ np.concatenate([w, r * np.sin(a0)])
    U = [-vertical[0], vertical[1] / FC_ARMS[0], vertical[2] / FC_ARMS[1], vertical[3]]
    a = np.clip(a0 + rng.uniform(-FRAME_STEP, FRAME_STEP, 3), A_MIN, A_MAX)
    lateral = EL @ (r * np.cos(a)) * rng.uniform(0.0, 2.0)
    return a0, np.array(U), vertical, lateral


FC_ARMS = design.control_arms(V)


def test_speeds_at_the_held_angles_meet_the_vertical_demand():
    """oc_tilt_speeds: M1's solve of the vertical components, each fan's squared speed x / sin a at its held angle,
    so the thrust and torques are met exactly at those angles (the plant's effectiveness, in double); 800 demands."""
    rng = np.random.default_rng(21)
    exact = 0
    for _ in range(800):
        a0, U, vertical, _ = _frame_case(rng)
        st = _state(a0)
        out, w = _speeds(st, U)
        assert out.saturation & ~controllers.SAT_CLIPPED == 0
        np.testing.assert_array_equal(np.array(list(out.fan_angle_rad)), np.float32(a0))
        x = np.array(list(st.x), dtype=float)
        if out.saturation & controllers.SAT_CLIPPED:
            # a fan asked for more vertical thrust than its held angle gives at full speed: at full speed, flagged
            assert np.any(x > np.sin(a0) * (1 + 1e-6)) and np.max(w[2:]) == pytest.approx(1.0, abs=1e-6)
            continue
        exact += 1
        got = model.effectiveness(V, np.array(list(out.fan_angle_rad), dtype=float)) @ (w * W_MAX)
        assert np.all(np.abs(got[2:] - vertical) <= 2e-4 + 2e-5 * np.abs(vertical)), (a0, U, got, vertical)
        # the lateral force between frames is each fan's x cot a
        np.testing.assert_allclose(got[:2], EL @ (x / np.tan(a0)), atol=2e-4)
    assert exact > 600


def test_a_frame_gives_the_largest_lateral_share_its_window_allows():
    """oc_tilt_frame at the speeds' vertical components: the angles within the tilt range and a frame's servo
    travel of the last, lam the largest share in [0, 1] that fits (scipy's HiGHS at the same x and windows), and
    at the next tick's speeds the lateral force lam times the demand, the vertical demand still met."""
    rng = np.random.default_rng(22)
    scaled = 0
    for _ in range(600):
        a0, U, vertical, lateral = _frame_case(rng)
        st = _state(a0)
        _speeds(st, U)
        x = np.array(list(st.x), dtype=float)
        _frame_call("frame", st, list(map(float, lateral)))
        angles = np.array(list(st.angle_rad), dtype=float)
        assert np.all(angles >= A_MIN - 1e-6) and np.all(angles <= A_MAX + 1e-6)
        assert np.all(np.abs(angles - np.float32(a0)) <= FRAME_STEP + 1e-6)
        lo_a, hi_a = np.maximum(A_MIN, a0 - FRAME_STEP), np.minimum(A_MAX, a0 + FRAME_STEP)
        lam = _lambda_lp(x, lateral, lo_a, hi_a)
        if lam is None:
            continue  # the windows force a lateral force of their own: clipped (the LP has no lam in [0, 1])
        assert st.lateral_scale == pytest.approx(lam, abs=2e-4), (a0, lateral, lam)
        assert bool(st.lateral_saturated) == (lam < 1 - 1e-4)
        scaled += lam < 1 - 1e-4
        out, w = _speeds(st, U)
        got = model.effectiveness(V, np.array(list(out.fan_angle_rad), dtype=float)) @ (w * W_MAX)
        assert np.all(np.abs(got[2:] - vertical) <= 2e-4 + 2e-5 * np.abs(vertical)), (a0, U, got, vertical)
        # the angle approximation's 1.2e-5 rad at up to a fan's full thrust
        np.testing.assert_allclose(got[:2], st.lateral_scale * lateral, atol=5e-4)
    assert scaled > 40  # the reduction (lam < 1) ran and was checked


def test_a_frame_in_stages_is_the_frame_in_one_call():
    """The flight step runs a frame a stage a tick; the stages in a row give the one call's state bit for bit."""
    rng = np.random.default_rng(23)
    reduced = 0
    for _ in range(120):
        a0, U, _, lateral = _frame_case(rng)
        one, staged = _state(a0), _state(a0)
        _speeds(one, U), _speeds(staged, U)
        _frame_call("frame", one, list(map(float, lateral)))
        work = ffi.new("oc_tilt_frame_work *")
        _frame_call("windows", staged, work)
        if not _frame_call("lateral", staged, list(map(float, lateral)), work):
            _frame_call("reduce", work)
            reduced += 1
        _frame_call("directions", staged, work, 0, 2)
        _frame_call("directions", staged, work, 2, 3)
        lib.oc_tilt_frame_commit(staged, work)
        assert bytes(ffi.buffer(one)) == bytes(ffi.buffer(staged))
    assert reduced > 8
