"""Property tests (hypothesis): invariants of the C model that hold for every input, searched for
counterexamples rather than sampled on a fixed grid. Each property is exact physics or geometry, so a failure
is a bug, not a tolerance to widen: rotations orthonormal and the paper's R_rot, Euler round trips away from
gimbal lock, the wrench linear in squared rotor speeds, and a free rigid body whose quaternion keeps its norm
and whose rotational kinetic energy is constant (the gyroscopic term w x Jw does no work)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from oracle import r_rot

from omnicopter import load_vehicle, model

V = load_vehicle("stevens2012")
J = np.diag(V.inertia_kg_m2)  # principal axes (vehicle file: Jxx, Jyy, Jzz)
# deterministic across runs: the examples come from the test's own derandomised search, not a global RNG
PROPERTY = settings(max_examples=300, deadline=None, derandomize=True, database=None)

angle = st.floats(-np.pi, np.pi, allow_nan=False)
# 1e-3 rad short of +-pi/2: ZYX Euler angles are not unique at gimbal lock
tilt = st.floats(-np.pi / 2 + 1e-3, np.pi / 2 - 1e-3, allow_nan=False)
finite = st.floats(-1.0, 1.0, allow_nan=False)
fan_angle = st.floats(0.0, np.pi, allow_nan=False)
rate = st.floats(-20.0, 20.0, allow_nan=False)
speed = st.floats(0.0, 1500.0, allow_nan=False)


@PROPERTY
@given(st.tuples(finite, finite, finite, finite).filter(lambda q: np.linalg.norm(q) > 1e-3))
def test_rotation_of_any_unit_quaternion_is_proper_orthonormal(q):
    q = np.asarray(q) / np.linalg.norm(q)
    R = model.rotation_matrix(q)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-12)
    # q and -q are the same rotation
    np.testing.assert_allclose(model.rotation_matrix(-q), R, atol=1e-15)


@PROPERTY
@given(tilt, tilt, angle)
def test_euler_quaternion_is_the_papers_rotation_and_round_trips(roll, pitch, yaw):
    q = model.euler_to_quat(roll, pitch, yaw)
    assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(model.rotation_matrix(q), r_rot(roll, pitch, yaw), atol=1e-12)
    e = model.quat_to_euler(q)
    np.testing.assert_allclose(e[:2], [roll, pitch], atol=1e-9)
    # yaw is defined modulo 2 pi: compare on the circle
    assert abs(np.angle(np.exp(1j * (e[2] - yaw)))) < 1e-9


@PROPERTY
@given(st.tuples(*[speed] * 5), st.tuples(*[fan_angle] * 3), st.floats(0.0, 3.0, allow_nan=False))
def test_wrench_is_the_effectiveness_times_squared_speeds_and_scales_with_them(w, a, k):
    """Body rates zero: no gyroscopic term, so the wrench is E(a) w^2 and scaling w by sqrt(k) scales it by k."""
    w = np.asarray(w)
    f, t = model.body_wrench(V, w, a)
    expected = model.effectiveness(V, a) @ w**2
    scale = max(1.0, float(np.abs(expected).max()))
    np.testing.assert_allclose(np.concatenate([f, t]), expected, atol=1e-12 * scale)
    f2, t2 = model.body_wrench(V, np.sqrt(k) * w, a)
    np.testing.assert_allclose(np.concatenate([f2, t2]), k * expected, atol=1e-11 * scale)


@PROPERTY
@given(tilt, tilt, angle, st.tuples(rate, rate, rate))
def test_free_rigid_body_keeps_quaternion_norm_and_rotational_energy(roll, pitch, yaw, omega):
    """Rotors stopped, far above the ground: d/dt |q|^2 = 2 q.qdot = 0 and d/dt (w.Jw / 2) = w.J wdot = 0."""
    omega = np.asarray(omega)
    x = model.body_state(position=(0.0, 0.0, -100.0), euler=(roll, pitch, yaw), body_rates=omega)
    dx = model.state_derivative(V, x, np.zeros(5))
    q, qdot, wdot = x[6:10], dx[6:10], dx[10:13]
    scale = 1.0 + float(np.abs(omega).max())
    assert abs(q @ qdot) < 1e-14 * scale
    energy_rate = omega @ J @ wdot
    assert abs(energy_rate) < 1e-12 * scale**2 * float(np.abs(J).max())
    # and gravity is the only force: free fall at g, NED down
    np.testing.assert_allclose(dx[3:6], [0.0, 0.0, V.gravity_m_s2], atol=1e-12)
