"""Controller design: the paper's K_c, LQR against closed forms, Bryson's rule, equivalent gains, and the
linearised model (9) against a numerical linearisation of the nonlinear C model."""

import math

import numpy as np
import pytest

from omnicopter import design, model
from omnicopter.controllers import FlightController


def test_paper_kc_table_to_4_decimals(vehicle):
    res = design.paper_lqr(vehicle)
    np.testing.assert_array_equal(np.round(res.K, 4) + 0.0, design.PAPER_KC)
    assert np.all(res.poles.real < 0)
    np.testing.assert_allclose(res.P, res.P.T, atol=1e-12)


@pytest.mark.parametrize("b, q1, q2, r", [(2.0, 1.0, 0.001, 0.01), (7.5, 4.0, 0.5, 0.2), (0.3, 1.0, 0.0, 1.0)])
def test_lqr_double_integrator_closed_form(b, q1, q2, r):
    """K = [sqrt(q1/r), sqrt((q2 + 2 sqrt(q1 r)/b)/r)] for x'' = b u (derived in docs/vehicle-stevens2012.md)."""
    res = design.lqr([[0, 1], [0, 0]], [[0], [b]], np.diag([q1, q2]), [[r]])
    expected = [math.sqrt(q1 / r), math.sqrt((q2 + 2 * math.sqrt(q1 * r) / b) / r)]
    np.testing.assert_allclose(res.K.ravel(), expected, rtol=1e-9)


def test_lqr_rejects_bad_weights():
    with pytest.raises(ValueError, match="R must be symmetric positive definite"):
        design.lqr([[0, 1], [0, 0]], [[0], [1]], np.eye(2), [[0.0]])
    with pytest.raises(ValueError, match="Q must have shape"):
        design.lqr([[0, 1], [0, 0]], [[0], [1]], np.eye(3), [[1.0]])


def test_bryson_squares_the_maxima():
    Q, R = design.bryson([1.0, np.sqrt(1000.0), 1.0, np.sqrt(1000.0), 1.0, np.sqrt(1000.0)], [10.0] * 3)
    np.testing.assert_allclose(Q, design.PAPER_Q)
    np.testing.assert_allclose(R, design.PAPER_R)
    with pytest.raises(ValueError, match="positive"):
        design.bryson([0.0], [1.0])


def test_b_coefficients_from_geometry(vehicle):
    ixx, iyy, izz = vehicle.inertia_kg_m2
    l = vehicle.arm_length_m
    np.testing.assert_allclose(design.attitude_gains_b(vehicle), [l * math.cos(math.pi / 6) / ixx, l / iyy, 1 / izz])


def test_hover_model_matches_numerical_linearisation_of_the_c_model(vehicle):
    """Eq. (9) at hover: the Jacobian of the nonlinear C model (finite differences) w.r.t. attitude and U."""
    yaw = 0.6
    A, B = design.hover_model(vehicle, yaw)
    fc = FlightController.create(vehicle)
    E_U = design.allocation_effectiveness(vehicle)
    W0 = model.hover_rotor_speeds(vehicle)

    def accel(euler, U_delta):
        # speeds realising U = U_hover + delta exactly (least-norm squared-speed change)
        dw = np.linalg.lstsq(E_U, U_delta, rcond=None)[0]
        W = np.sqrt(W0**2 + dw)
        x = model.body_state((0, 0, -5), (0, 0, 0), euler)
        xd = model.state_derivative(vehicle, x, W)
        return np.concatenate([xd[3:6], xd[10:13]])

    h = 1e-6
    base = accel((0, 0, yaw), np.zeros(4))
    for j, col in ((0, 6), (1, 8)):  # roll, pitch
        e = np.array([0.0, 0.0, yaw])
        e[j] += h
        d = (accel(e, np.zeros(4)) - base) / h
        np.testing.assert_allclose(d[:3], [A[1, col], A[3, col], A[5, col]], atol=1e-5)
    for k in range(4):
        dU = np.zeros(4)
        dU[k] = 1e-4
        d = (accel((0, 0, yaw), dU) - base) / 1e-4
        lin = B[[1, 3, 5, 7, 9, 11], k]
        np.testing.assert_allclose(d, lin, rtol=1e-4, atol=1e-6)
    assert fc.law == "pd"


def test_equivalent_gains_make_pd_and_lyapunov_identical(vehicle, rng):
    g = design.equivalent_gains(vehicle)
    pd = FlightController.create(vehicle, "pd", g)
    ly = FlightController.create(vehicle, "lyapunov", g)
    lq = FlightController.create(vehicle, "lqr", g)
    for _ in range(50):
        des = rng.normal(0, 0.1, 3)
        eul = rng.normal(0, 0.1, 3)
        w = rng.normal(0, 0.5, 3)
        u_pd, u_ly = pd.attitude_law(des, eul, w), ly.attitude_law(des, eul, w)
        np.testing.assert_allclose(u_ly, u_pd, rtol=1e-5, atol=1e-6)
        # LQR: u = -K x with x from Euler angles and Euler-angle rates (section III's kinematics).
        phi, th = eul[0], eul[1]
        T = np.array(
            [
                [1, np.sin(phi) * np.tan(th), np.cos(phi) * np.tan(th)],
                [0, np.cos(phi), -np.sin(phi)],
                [0, np.sin(phi) / np.cos(th), np.cos(phi) / np.cos(th)],
            ]
        )
        rates = T @ w
        err = eul - des
        x = np.array([err[0], rates[0], err[1], rates[1], err[2], rates[2]])
        np.testing.assert_allclose(lq.attitude_law(des, eul, w), -np.array(g.lqr_K) @ x, rtol=1e-5, atol=1e-5)
    level = (0.0, 0.0, 0.0)
    np.testing.assert_allclose(
        lq.attitude_law((0.1, -0.1, 0.2), level, (0.3, 0.2, 0.1)),
        pd.attitude_law((0.1, -0.1, 0.2), level, (0.3, 0.2, 0.1)),
        rtol=1e-6,
    )


def test_attitude_laws_have_stabilising_signs(vehicle):
    """A roll to the right (phi > 0) with no rate must command U2 < 0 (b1 > 0): restoring, for every law."""
    for law in ("pd", "lyapunov", "lqr"):
        fc = FlightController.create(vehicle, law)
        u = fc.attitude_law((0, 0, 0), (0.1, 0.1, 0.1), (0, 0, 0))
        assert np.all(u < 0), (law, u)
        u = fc.attitude_law((0, 0, 0), (0, 0, 0), (1.0, 1.0, 1.0))
        assert np.all(u < 0), (law, u)


def test_printed_altitude_laws_are_unstable_and_corrected_ones_stable():
    """Errata E3/E4: the printed laws put a pole in the right half plane; the implemented ones do not."""
    kp, kd = design.DEFAULT_POS_KP[2], design.DEFAULT_POS_KD[2]
    printed = np.roots([1.0, -kd, -kp])  # e'' = kd e' + kp e  (eq. 8 as printed, e = z_d - z)
    printed_lyap = np.roots([1.0, -kd, kp])  # x6' = -k3 x5 + k6 x6 (eq. 12 as printed)
    corrected = np.roots([1.0, kd, kp])
    assert printed.real.max() > 0 and printed_lyap.real.max() > 0
    assert corrected.real.max() < 0


def test_wrap_pi_in_yaw_error(vehicle):
    fc = FlightController.create(vehicle, "pd")
    # desired yaw just across +-pi from the actual one: the error is small, not ~2 pi
    u = fc.attitude_law((0, 0, math.pi - 0.05), (0, 0, -math.pi + 0.05), (0, 0, 0))
    assert u[2] == pytest.approx(-fc.gains.pd_kp[2] * 0.1, rel=1e-4)
