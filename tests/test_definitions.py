"""Tests that pin what the numbers mean: every metric recomputed from the log by its documented definition, the
generator against the published xoshiro256** and SplitMix64 definitions, attitude scaling ending at a rotor's
limit, and the SIMD lanes' derivative against the scalar physics from pytest."""

import math

import numpy as np
import pytest
from omnicopter._core import ffi, lib

import omnicopter as oc
from omnicopter import controllers, model

MASK = (1 << 64) - 1


def _rotl(x, k):
    return ((x << k) | (x >> (64 - k))) & MASK


def _splitmix64(state):
    state = (state + 0x9E3779B97F4A7C15) & MASK
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return state, z ^ (z >> 31)


def _xoshiro256ss(s):
    """One step of xoshiro256** (Blackman and Vigna's reference definition), on a list of four words."""
    result = (_rotl((s[1] * 5) & MASK, 7) * 9) & MASK
    t = (s[1] << 17) & MASK
    s[2] ^= s[0]
    s[3] ^= s[1]
    s[1] ^= s[2]
    s[0] ^= s[3]
    s[2] ^= t
    s[3] = _rotl(s[3], 45)
    return result


def test_generator_is_xoshiro256starstar_seeded_by_splitmix64():
    # published known answers: SplitMix64 from 0 starts 0xE220A8397B1DCDAF; xoshiro256** from (1, 2, 3, 4)
    # starts 11520, 0 (rotl(2 * 5, 7) * 9 = 11520)
    assert _splitmix64(0)[1] == 0xE220A8397B1DCDAF
    s = [1, 2, 3, 4]
    assert [_xoshiro256ss(s), _xoshiro256ss(s)] == [11520, 0]
    for seed in (0, 1, 2012, 2**64 - 1):
        r = ffi.new("oc_rng *")
        lib.oc_rng_seed(r, seed)
        state, words = seed, []
        for _ in range(4):
            state, w = _splitmix64(state)
            words.append(w)
        assert list(r.s) == words
        assert [lib.oc_rng_next(r) for _ in range(1000)] == [_xoshiro256ss(words) for _ in range(1000)]


@pytest.fixture(scope="module", params=[True, False], ids=["noise (never settles)", "no noise (settles)"])
def run(request):
    # the log at the attitude rate, so that every attitude update is a row (saturation time is counted per update)
    sc = oc.load_scenario("point-to-point").replace(rates={"log_hz": 250.0}, actuators={"model": "lag"})
    return oc.simulate("stevens2012", sc, seed=7, noise=request.param)


def test_every_metric_is_its_definition_recomputed_from_the_log(run):
    d, m = run.data, run.metrics
    dt = 1.0 / 250.0
    p = run.position()
    err = np.linalg.norm(p - run.reference(), axis=1)
    assert m["final_error_m"] == pytest.approx(err[-1], rel=1e-12)
    assert m["rms_tracking_error_m"] == pytest.approx(math.sqrt(np.mean(err**2)), rel=1e-12)
    assert m["max_tracking_error_m"] == pytest.approx(err.max(), rel=1e-12)
    assert m["peak_roll_deg"] == pytest.approx(np.degrees(np.abs(d["roll"]).max()), rel=1e-12)
    assert m["peak_pitch_deg"] == pytest.approx(np.degrees(np.abs(d["pitch"]).max()), rel=1e-12)
    assert m["thrust_impulse_n_s"] == pytest.approx(d["U1"].astype(float).sum() * dt, rel=1e-12)
    for k, unit in (("U2", "n"), ("U3", "n"), ("U4", "nm")):
        assert m[f"rms_{k}_{unit}"] == pytest.approx(math.sqrt(np.mean(d[k].astype(float) ** 2)), rel=1e-12)
    assert m["mean_power_w"] == pytest.approx(np.mean(d["battery_v"] * d["battery_a"]), rel=1e-12)
    # the last row is the end state, after the last attitude update
    assert m["saturation_time_s"] == pytest.approx(np.mean(d["saturation"][:-1] != 0) * 20.0, rel=1e-12)
    # settling: the first sample after which the distance to the final point stays within max(5 % of the move,
    # 1 cm); overshoot: the largest excursion past it along the move, in percent of the move
    target, start = run.reference()[-1], p[0]
    move = np.linalg.norm(target - start)
    band = max(0.05 * move, 0.01)
    assert m["settling_band_m"] == pytest.approx(band, rel=1e-12)
    outside = np.flatnonzero(np.linalg.norm(p - target, axis=1) > band)
    expected = 0.0 if outside.size == 0 else (outside[-1] + 1) * dt
    if outside.size and outside[-1] + 1 >= len(p):
        assert math.isnan(m["settling_time_s"])
    else:
        assert m["settling_time_s"] == pytest.approx(expected, rel=1e-12) and expected > 1.0
    along = (p - target) @ ((target - start) / move)
    assert m["overshoot_percent"] == pytest.approx(100 * max(0.0, along.max()) / move, rel=1e-12)


def test_attitude_scaling_leaves_a_rotor_exactly_at_its_limit():
    fc = controllers.FlightController.create("stevens2012")
    v = fc.vehicle
    lo, hi = np.array(v.rotor_speed_min_rad_s), np.array(v.rotor_speed_max_rad_s)
    weight = v.mass_kg * v.gravity_m_s2
    rng = np.random.default_rng(5)
    scaled = 0
    for _ in range(300):
        U = [weight * rng.uniform(0.3, 1.7), *rng.normal(0, 3.0, 2), rng.normal(0, 0.3)]
        r = fc.allocate(U)
        if not r.saturation & controllers.SAT_ATTITUDE:
            continue
        scaled += 1
        w = (r.rotor_speeds_rad_s.astype(float) / hi) ** 2
        margin = np.minimum(w - (lo / hi) ** 2, 1.0 - w)
        # the largest share any thrust lets through (tests/test_nonlinear.py checks it against an LP): some rotor
        # is at a limit, to float rounding (and to the 8-bit ESC-free speeds' own rounding)
        assert margin.min() <= 2e-6, (U, r)
        assert margin.min() >= -2e-6, (U, r)  # and every rotor within its limits
        # and the attitude direction kept
        got = r.U_achieved[1:].astype(float)
        assert got @ np.array(U[1:]) > 0 and np.linalg.norm(np.cross(got, U[1:])) <= 1e-3 * np.linalg.norm(U[1:]) ** 2
    assert scaled > 30


def test_the_lanes_derivative_is_the_scalar_physics():
    """oc_lanes (every closed-loop run steps there) against the scalar plant's derivative, eight lanes of random
    states, rotor speeds, fan angles and disturbances, ground contact included (the C test does the same)."""
    v = oc.load_vehicle("stevens2012")
    L = lib.OC_LANES
    lp, work, inp = ffi.new("oc_lanes_params *"), ffi.new("oc_lanes_work *"), ffi.new("oc_lanes_inputs *")
    x = np.zeros((lib.OC_NX_PLANT, L))
    rng = np.random.default_rng(11)
    states = []
    for lane in range(L):
        lib.oc_lanes_set_vehicle(lp, work, lane, v.c_params, v.c_cache)
        body = model.body_state(
            (rng.normal(0, 1), rng.normal(0, 1), rng.uniform(-1.0, 0.002)),
            rng.normal(0, 1, 3),
            rng.normal(0, 0.4, 3),
            rng.normal(0, 1, 3),
        )
        speeds = rng.uniform(0.2, 1.0, 5) * np.array(v.rotor_speed_max_rad_s)
        fans = rng.uniform(math.radians(40), math.radians(140), 3)
        d1, d2 = rng.normal(0, 0.1, 3), rng.normal(0, 0.01, 3)
        x[:13, lane], x[13:18, lane], x[18:21, lane] = body, speeds, fans
        for i in range(5):
            inp.cmd[i][lane] = speeds[i]
        for i in range(3):
            inp.cmd[5 + i][lane] = fans[i]
            inp.dist[0][i][lane], inp.dist[0][3 + i][lane] = d1[i], d2[i]
        states.append((body, speeds, fans, d1, d2))
    xdot = np.zeros_like(x)
    lib.oc_lanes_derivative(
        lp,
        work,
        inp,
        0,
        ffi.cast(f"double (*)[{L}]", ffi.from_buffer("double[]", x)),
        ffi.cast(f"double (*)[{L}]", ffi.from_buffer("double[]", xdot)),
    )
    for lane, (body, speeds, fans, d1, d2) in enumerate(states):
        ref = model.state_derivative(v, body, speeds, fans, d1, d2)
        np.testing.assert_allclose(xdot[:13, lane], ref, rtol=1e-12, atol=1e-12)
        # actuators at their commands: no change
        np.testing.assert_allclose(xdot[13:, lane], 0.0, atol=1e-12)
