"""The C core's body wrench against an independent transcription of the paper's eqs. (1)-(2)."""

import numpy as np
import pytest
from oracle import paper_controls, paper_force_B, paper_torque_B

from omnicopter import model


def test_wrench_matches_paper_eqs_1_2_for_any_fan_angles(vehicle, rng):
    for _ in range(200):
        W = rng.uniform(0, [760, 760, 3000, 3000, 3000])
        angles = rng.uniform(np.radians(30), np.radians(150), 3)
        omega = rng.normal(0, 2.0, 3)
        f, t = model.body_wrench(vehicle, W, angles, omega)
        np.testing.assert_allclose(f, paper_force_B(vehicle, W, angles), rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(t, paper_torque_B(vehicle, W, angles, omega), rtol=1e-12, atol=1e-14)


def test_vertical_fans_reduce_to_controls_U1_to_U4(vehicle, rng):
    l, c30 = vehicle.arm_length_m, np.cos(np.pi / 6)
    for _ in range(50):
        W = rng.uniform(0, [760, 760, 3000, 3000, 3000])
        f, t = model.body_wrench(vehicle, W, model.FANS_VERTICAL_RAD, (0, 0, 0))
        U = paper_controls(vehicle, W)
        np.testing.assert_allclose(f[:2], 0.0, atol=1e-12)
        assert f[2] == pytest.approx(-U[0], rel=1e-12)
        assert t[0] == pytest.approx(l * c30 * U[1], rel=1e-12, abs=1e-15)  # b1 = l cos30 / Ixx
        assert t[1] == pytest.approx(l * U[2], rel=1e-12, abs=1e-15)  # b2 = l / Iyy
        assert t[2] == pytest.approx(U[3], rel=1e-12, abs=1e-15)  # b3 = 1 / Izz


def test_effectiveness_is_the_wrench_per_squared_speed(vehicle, rng):
    angles = rng.uniform(np.radians(30), np.radians(150), 3)
    W = rng.uniform(0, [760, 760, 3000, 3000, 3000])
    E = model.effectiveness(vehicle, angles)
    f, t = model.body_wrench(vehicle, W, angles, (0, 0, 0))
    np.testing.assert_allclose(E @ W**2, np.concatenate([f, t]), rtol=1e-12, atol=1e-15)


def test_effectiveness_hand_computed_at_vertical_fans(vehicle):
    k1, k2, km = (
        vehicle.central_thrust_coefficient_n_s2,
        vehicle.fan_thrust_coefficient_n_s2,
        vehicle.central_moment_coefficient_nm_s2,
    )
    l, s30, c30 = vehicle.arm_length_m, 0.5, np.sqrt(3) / 2
    expected = np.array(
        [
            [0, 0, 0, 0, 0],
            [0, 0, 0, 0, 0],
            [-k1, -k1, -k2, -k2, -k2],
            [0, 0, 0, -k2 * l * c30, k2 * l * c30],
            [0, 0, -k2 * l, k2 * l * s30, k2 * l * s30],
            [km, -km, 0, 0, 0],
        ]
    )
    np.testing.assert_allclose(model.effectiveness(vehicle), expected, rtol=1e-12, atol=1e-20)


def test_fan_positions_rear_front_right_front_left(vehicle):
    """Each fan alone, vertical: the torque r x F locates it (fan 3 rear, 4 front right, 5 front left)."""
    E = model.effectiveness(vehicle)
    tau_x, tau_y = E[3], E[4]
    assert tau_y[2] < 0 and abs(tau_x[2]) < 1e-20  # rear: lifting it pitches the nose down
    assert tau_y[3] > 0 and tau_x[3] < 0  # front right: nose up, left wing down
    assert tau_y[4] > 0 and tau_x[4] > 0  # front left: nose up, right wing down


def test_tilted_fans_push_towards_the_centre(vehicle):
    for i, azimuth in enumerate(np.radians(vehicle.fan_azimuth_deg)):
        angles = np.full(3, np.pi / 2)
        angles[i] = 0.0
        E = model.effectiveness(vehicle, angles)
        direction = E[:3, 2 + i] / np.linalg.norm(E[:3, 2 + i])
        np.testing.assert_allclose(direction, [-np.cos(azimuth), -np.sin(azimuth), 0.0], atol=1e-12)
        np.testing.assert_allclose(E[3:, 2 + i], 0.0, atol=1e-20)  # thrust line through the centre


def test_fan_reaction_torque_option(vehicle):
    off = model.body_wrench(vehicle, [0, 0, 2000, 2000, 2000])[1]
    on_vehicle = vehicle.replace(fan_reaction_torque=True)
    on = model.body_wrench(on_vehicle, [0, 0, 2000, 2000, 2000])[1]
    # Three fans spinning about their (up) thrust axes push the body about +z_B: 3 kM W^2.
    assert on[2] - off[2] == pytest.approx(3 * vehicle.fan_moment_coefficient_nm_s2 * 2000.0**2, rel=1e-12)
    np.testing.assert_allclose(on[:2], off[:2], atol=1e-15)
