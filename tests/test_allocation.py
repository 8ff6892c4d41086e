"""Allocation U1..U4 -> rotor speeds: round trip, the null-space rule, saturation priorities."""

import numpy as np
import pytest
from oracle import paper_controls

from omnicopter import design
from omnicopter.controllers import SAT_ATTITUDE, SAT_CLIPPED, SAT_THRUST, FlightController


@pytest.fixture(scope="module")
def fc():
    from omnicopter import load_vehicle

    return FlightController.create(load_vehicle("stevens2012"))


def test_effectiveness_rows_are_section_VIB(vehicle):
    k1, k2, km = (
        vehicle.central_thrust_coefficient_n_s2,
        vehicle.fan_thrust_coefficient_n_s2,
        vehicle.central_moment_coefficient_nm_s2,
    )
    expected = np.array([[k1, k1, k2, k2, k2], [0, 0, 0, -k2, k2], [0, 0, -k2, k2 / 2, k2 / 2], [km, -km, 0, 0, 0]])
    np.testing.assert_allclose(design.allocation_effectiveness(vehicle), expected, rtol=1e-12, atol=1e-20)


def test_round_trip_U_to_speeds_to_U(fc, vehicle, rng):
    W = vehicle.weight_n
    for _ in range(300):
        U = np.array(
            [rng.uniform(0.6, 1.6) * W, rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.1, 0.1)]
        )
        a = fc.allocate(U)
        assert a.saturation == 0
        back = paper_controls(vehicle, a.rotor_speeds_rad_s.astype(float))
        np.testing.assert_allclose(back, U, atol=2e-5 * W)
        np.testing.assert_allclose(a.U_achieved, U, atol=2e-5 * W)
        assert np.all(a.rotor_speeds_rad_s <= np.array(vehicle.rotor_speed_max_rad_s) + 1e-3)


def test_hover_uses_equal_fans_and_the_least_squares_centre(fc, vehicle):
    """Hand case: U = (mg, 0, 0, 0) forces w3 = w4 = w5 and w1 = w2; the free fan level s is the one
    minimising the normalised squared distance of all five rotors from mid-range (an independent 1-D fit)."""
    a = fc.allocate([vehicle.weight_n, 0, 0, 0])
    w = a.rotor_speeds_rad_s.astype(float) ** 2
    assert w[2] == pytest.approx(w[3], rel=1e-5) and w[3] == pytest.approx(w[4], rel=1e-5)
    assert w[0] == pytest.approx(w[1], rel=1e-5)
    k1, k2 = vehicle.central_thrust_coefficient_n_s2, vehicle.fan_thrust_coefficient_n_s2
    wc_max, wf_max = vehicle.central_speed_max_rad_s**2, vehicle.fan_speed_max_rad_s**2
    fan = np.linspace(0, wf_max, 200001)
    central = (vehicle.weight_n - 3 * k2 * fan) / (2 * k1)
    cost = 2 * (central / wc_max - 0.5) ** 2 + 3 * (fan / wf_max - 0.5) ** 2
    best = fan[np.argmin(cost)]
    assert w[2] == pytest.approx(best, rel=1e-3)


def test_null_vector_changes_no_control(fc, vehicle):
    n = fc.null_vector().astype(float)
    D = np.array(vehicle.rotor_speed_max_rad_s) ** 2
    E = design.allocation_effectiveness(vehicle)
    np.testing.assert_allclose(E @ (D * n), 0.0, atol=1e-6)
    assert np.linalg.norm(n) == pytest.approx(1.0, rel=1e-6)


def test_too_much_thrust_keeps_attitude(fc, vehicle):
    U = [40.0, 0.2, -0.1, 0.05]
    a = fc.allocate(U)
    assert a.saturation & SAT_THRUST and not a.saturation & SAT_ATTITUDE
    np.testing.assert_allclose(a.U_achieved[1:], U[1:], atol=1e-4)
    assert a.U_achieved[0] < 40.0


def test_too_little_thrust_keeps_attitude(fc):
    """A yaw torque needs central differential thrust: kM (w1 - w2) = U4 forces U1 >= kF1 U4 / kM."""
    U = [0.5, 0.0, 0.0, 0.05]
    a = fc.allocate(U)
    assert a.saturation == SAT_THRUST
    np.testing.assert_allclose(a.U_achieved[1:], U[1:], atol=1e-4)
    k1, km = fc.vehicle.central_thrust_coefficient_n_s2, fc.vehicle.central_moment_coefficient_nm_s2
    assert a.U_achieved[0] == pytest.approx(k1 * 0.05 / km, rel=1e-3)


def test_impossible_roll_is_scaled_down_not_distorted(fc, vehicle):
    U = np.array([vehicle.weight_n, 5.0, 1.0, 0.0])  # U2 far beyond the fans' differential thrust
    a = fc.allocate(U)
    assert a.saturation & SAT_ATTITUDE
    lam = a.U_achieved[1] / U[1]
    assert 0 < lam < 1
    assert a.U_achieved[2] == pytest.approx(lam * U[2], rel=1e-3, abs=1e-4)  # same direction
    assert not a.saturation & SAT_CLIPPED


def test_zero_thrust_gives_stopped_rotors(fc):
    a = fc.allocate([0.0, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(a.rotor_speeds_rad_s, 0.0, atol=1e-3)
    assert a.saturation == 0


def test_thrust_saturation_matches_a_linear_program(fc, vehicle, rng):
    """Attitude before thrust, against an independent oracle: with U2..U4 held, the thrust the allocation
    delivers is the demand clamped to [min, max] of E_1 x over all squared speeds x within the rotor limits
    with E_2..4 x = U2..U4 (two linear programs, scipy's HiGHS)."""
    from scipy.optimize import linprog

    E = design.allocation_effectiveness(vehicle)
    w_min, w_max = np.array(vehicle.rotor_speed_min_rad_s) ** 2, np.array(vehicle.rotor_speed_max_rad_s) ** 2
    box = list(zip(w_min, w_max, strict=True))
    W, checked, clamped = vehicle.weight_n, 0, 0
    for _ in range(400):
        U = np.array([rng.uniform(-0.5, 4.5) * W, rng.normal(0, 0.6), rng.normal(0, 0.6), rng.normal(0, 0.08)])
        lo = linprog(E[0], A_eq=E[1:], b_eq=U[1:], bounds=box, method="highs")
        hi = linprog(-E[0], A_eq=E[1:], b_eq=U[1:], bounds=box, method="highs")
        if not (lo.success and hi.success):
            continue  # the attitude demand alone is infeasible: the scaling case, tested above
        expected = np.clip(U[0], lo.fun, -hi.fun)
        a = fc.allocate(U)
        if expected != U[0]:
            assert a.saturation & SAT_THRUST and not a.saturation & SAT_ATTITUDE
            clamped += 1
        assert a.U_achieved[0] == pytest.approx(expected, abs=2e-4 * W)
        np.testing.assert_allclose(a.U_achieved[1:], U[1:], atol=2e-4 * W)
        checked += 1
    assert checked > 150 and clamped > 50  # both sides of the range are reached


def test_going_straight_to_the_bounds_is_the_same_allocation(fc, vehicle):
    """After a saturated tick the flight step skips the least-squares try (oc_alloc_solve_try with try_first = 0):
    the same flags and speeds (the try's s clamped into the bounds' interval, which holds it: the same bits but
    where rounding puts s on an edge), on demands inside and beyond the limits; the return says whether the try
    fitted (then nothing saturated)."""
    from omnicopter._core import ffi, lib

    rng = np.random.default_rng(31)
    hover = vehicle.mass_kg * vehicle.gravity_m_s2
    alloc, cache = ffi.addressof(fc.c_params, "fc", "alloc"), ffi.addressof(fc.c_cache, "fc", "alloc")
    fitted_seen = same_bits = 0
    for _ in range(3000):
        U = [hover * rng.uniform(0.3, 2.0), *rng.normal(0.0, [0.6, 0.6, 0.05])]
        a, b = ffi.new("oc_alloc_result *"), ffi.new("oc_alloc_result *")
        fitted = lib.oc_alloc_solve_try(alloc, cache, U, 1, a)
        assert lib.oc_alloc_solve_try(alloc, cache, U, 0, b) == 0
        assert a.saturation == b.saturation, U
        np.testing.assert_allclose(list(a.rotor_speed_rad_s), list(b.rotor_speed_rad_s), rtol=1e-6)
        same_bits += list(a.rotor_speed_rad_s) == list(b.rotor_speed_rad_s)
        assert not fitted or a.saturation == 0
        fitted_seen += fitted
    assert 300 < fitted_seen < 2700  # both kinds of demand were drawn
    assert same_bits >= 2990  # measured: all 3,000 (s is clamped into an interval it already lies in)
