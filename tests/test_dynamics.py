"""Rigid-body dynamics, integrator and ground: oracles, invariants and closed-form solutions."""

import numpy as np
import pytest
from oracle import paper_force_B, paper_torque_B, r_rot

from omnicopter import load_vehicle, model

AIRBORNE = (0.0, 0.0, -10.0)


def test_state_derivative_matches_eq_16(vehicle, rng):
    m, J, g = vehicle.mass_kg, np.diag(vehicle.inertia_kg_m2), vehicle.gravity_m_s2
    for _ in range(100):
        euler = rng.uniform([-1, -1.2, -3], [1, 1.2, 3])
        omega = rng.normal(0, 1, 3)
        vel = rng.normal(0, 2, 3)
        W = rng.uniform(0, [760, 760, 3000, 3000, 3000])
        angles = rng.uniform(np.radians(30), np.radians(150), 3)
        d1, d2 = rng.normal(0, 0.1, 3), rng.normal(0, 0.01, 3)
        x = model.body_state(AIRBORNE, vel, euler, omega)
        xdot = model.state_derivative(vehicle, x, W, angles, d1, d2)
        R = r_rot(*euler)
        acc = g * np.array([0, 0, 1.0]) + (R @ paper_force_B(vehicle, W, angles) + d1) / m
        tau = paper_torque_B(vehicle, W, angles, omega) + d2
        omega_dot = np.linalg.solve(J, tau - np.cross(omega, J @ omega))
        np.testing.assert_allclose(xdot[0:3], vel, rtol=1e-13)
        np.testing.assert_allclose(xdot[3:6], acc, rtol=1e-11, atol=1e-12)
        np.testing.assert_allclose(xdot[10:13], omega_dot, rtol=1e-11, atol=1e-12)
        # q' = 1/2 q (x) (0, omega): check through R' = R sk(omega) of eq. (5)
        q, qd = x[6:10], xdot[6:10]
        h = 1e-7
        R_plus = model.rotation_matrix((q + h * qd) / np.linalg.norm(q + h * qd))
        sk = np.array([[0, -omega[2], omega[1]], [omega[2], 0, -omega[0]], [-omega[1], omega[0], 0]])
        np.testing.assert_allclose((R_plus - R) / h, R @ sk, atol=1e-5)


def test_hover_trim_has_zero_derivative(vehicle):
    for share in (0.0, 0.3, 0.5, 0.9):
        W = model.hover_rotor_speeds(vehicle, fan_share=share)
        xdot = model.state_derivative(vehicle, model.body_state(AIRBORNE), W)
        np.testing.assert_allclose(xdot, 0.0, atol=1e-12)


def test_hover_trim_holds_in_the_simulator(vehicle):
    W = model.hover_rotor_speeds(vehicle)
    plant = model.Plant(vehicle, model.body_state(AIRBORNE), rotor_speeds=W)
    plant.run(1e-3, 20_000)
    np.testing.assert_allclose(plant.body[0:3], AIRBORNE, atol=1e-9)
    np.testing.assert_allclose(plant.body[10:13], 0.0, atol=1e-12)


def _angular_momentum_and_energy(vehicle, body):
    J = np.array(vehicle.inertia_kg_m2)
    omega = body[10:13]
    h_N = model.rotation_matrix(body[6:10]) @ (J * omega)
    return h_N, 0.5 * omega @ (J * omega)


def test_torque_free_body_conserves_momentum_and_energy(vehicle):
    """Rotors off, spinning near the unstable intermediate axis for 60 s at 1 kHz: the motion tumbles,
    yet |h_N - h_N(0)| / |h| < 1e-7 and the kinetic energy's relative drift < 1e-7 (RK4, h = 1 ms)."""
    body = model.body_state((0, 0, -1e6), (0, 0, 0), (0.1, 0.2, 0.3), (0.05, 3.0, 0.1))
    plant = model.Plant(vehicle, body)
    h0, e0 = _angular_momentum_and_energy(vehicle, plant.body)
    worst_h = worst_e = 0.0
    for _ in range(60):
        plant.run(1e-3, 1000)
        h, e = _angular_momentum_and_energy(vehicle, plant.body)
        worst_h = max(worst_h, np.linalg.norm(h - h0) / np.linalg.norm(h0))
        worst_e = max(worst_e, abs(e - e0) / e0)
    assert worst_h < 1e-7
    assert worst_e < 1e-7
    # It did tumble: the body rate about y changed sign at some point (intermediate-axis instability).
    assert np.linalg.norm(plant.body[10:13] - body[10:13]) > 0.1


def _axisymmetric_error(dt):
    """Torque-free axisymmetric body (Ixx = Iyy): omega_xy rotates at (Izz - Ixx)/Ixx * wz, exactly."""
    from omnicopter import load_vehicle

    v = load_vehicle("stevens2012").replace(inertia_kg_m2=(0.08, 0.08, 0.15))
    w0 = np.array([1.0, 0.0, 4.0])
    T = 2.0
    plant = model.Plant(v, model.body_state((0, 0, -1e6), (0, 0, 0), (0, 0, 0), w0))
    plant.run(dt, int(round(T / dt)))
    lam = (0.15 - 0.08) / 0.08 * w0[2]
    exact = np.array([np.cos(lam * T), np.sin(lam * T), w0[2]]) * np.array([w0[0], w0[0], 1.0])
    return np.linalg.norm(plant.body[10:13] - exact)


def test_rk4_converges_at_fourth_order():
    errors = [_axisymmetric_error(dt) for dt in (0.04, 0.02, 0.01, 0.005)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 3.8) and np.all(orders < 4.2), orders


def test_ground_holds_a_vehicle_with_too_little_thrust(vehicle):
    W = model.hover_rotor_speeds(vehicle) * np.sqrt(0.6)  # 60 % of the weight
    plant = model.Plant(vehicle, model.body_state((0.0, 0.0, 0.0)), rotor_speeds=W)
    plant.run(1e-3, 5000)
    deflection = 0.4 * vehicle.weight_n / vehicle.gear_stiffness_n_m
    assert plant.body[2] == pytest.approx(deflection, rel=1e-3)
    np.testing.assert_allclose(plant.body[3:6], 0.0, atol=1e-9)
    np.testing.assert_allclose(plant.body[10:13], 0.0, atol=1e-9)


def test_ground_catches_a_drop_and_the_vehicle_rests_level(vehicle):
    body = model.body_state((0.0, 0.0, -0.3), (0.5, 0.0, 0.0), (0.05, -0.04, 0.0))
    plant = model.Plant(vehicle, body)
    plant.run(1e-3, 1000)
    assert plant.body[2] > 0.0
    plant.run(1e-3, 4000)
    assert plant.body[2] == pytest.approx(vehicle.weight_n / vehicle.gear_stiffness_n_m, rel=1e-3)
    np.testing.assert_allclose(plant.body[3:6], 0.0, atol=1e-6)  # friction stopped the slide
    np.testing.assert_allclose(model.quat_to_euler(plant.body[6:10])[:2], 0.0, atol=1e-4)


def test_take_off_from_the_ground(vehicle):
    W = model.hover_rotor_speeds(vehicle) * np.sqrt(1.2)
    plant = model.Plant(
        vehicle, model.body_state((0.0, 0.0, vehicle.weight_n / vehicle.gear_stiffness_n_m)), rotor_speeds=W
    )
    plant.run(1e-3, 1000)
    assert plant.body[2] < -0.5 * 0.2 * 9.81 * 0.5  # climbing at about 0.2 g


def test_rotor_lag_and_saturation(vehicle):
    plant = model.Plant(vehicle, model.body_state((0, 0, -100)))
    plant.command([1e4, 300, 0, 0, 0])  # rotor 1 far above its limit
    tau = vehicle.central_time_constant_s
    plant.run(1e-4, int(round(tau / 1e-4)))
    omega = plant.state[model.X_ROTOR : model.X_ROTOR + 5]
    assert omega[0] == pytest.approx(vehicle.central_speed_max_rad_s * (1 - np.exp(-1)), rel=1e-6)
    assert omega[1] == pytest.approx(300 * (1 - np.exp(-1)), rel=1e-6)


def test_servo_rate_limit_and_fixed_angle(vehicle):
    plant = model.Plant(vehicle, model.body_state((0, 0, -100)))
    plant.run(1e-3, 100)
    np.testing.assert_array_equal(plant.state[model.X_FAN :], model.FANS_VERTICAL_RAD)
    plant.command(np.zeros(5), [np.radians(30), np.pi / 2, np.pi / 2])
    plant.run(1e-3, 10)
    rate = np.radians(vehicle.servo_rate_max_deg_s)
    assert plant.state[model.X_FAN] == pytest.approx(np.pi / 2 - rate * 0.01, rel=1e-9)


def test_euler_quaternion_helpers_match_r_rot(rng):
    for _ in range(100):
        e = rng.uniform([-3, -1.5, -3], [3, 1.5, 3])
        q = model.euler_to_quat(*e)
        assert np.linalg.norm(q) == pytest.approx(1.0)
        np.testing.assert_allclose(model.rotation_matrix(q), r_rot(*e), atol=1e-14)
        np.testing.assert_allclose(model.quat_to_euler(q), e, atol=1e-10)


@pytest.mark.parametrize("mass_kg", [0.1, 1.00641, 1.9])
def test_hover_trim_lifts_the_weight_within_every_speed_range(mass_kg):
    # a light vehicle gets less fan thrust (its fans alone at half range would lift more than its weight), a heavy
    # one more; the trim always lifts exactly the weight with every rotor within its range (found by
    # tests/test_fuzz_files.py)
    v = load_vehicle("stevens2012").replace(mass_kg=mass_kg)
    w = model.hover_rotor_speeds(v)
    thrust = v.central_thrust_coefficient_n_s2 * np.sum(w[:2] ** 2) + v.fan_thrust_coefficient_n_s2 * np.sum(w[2:] ** 2)
    assert thrust == pytest.approx(v.weight_n, rel=1e-12)
    assert np.all(w >= np.array(v.rotor_speed_min_rad_s)) and np.all(w <= np.array(v.rotor_speed_max_rad_s) + 1e-9)
