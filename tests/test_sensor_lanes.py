"""The paper's attitude sensor in lanes (core/sim/oc_sensor_lanes.c): each lane's noise is exactly what its own
scalar generator gives, in the same order, and the tilt factor's cosine is libm's to rounding."""

import math

import numpy as np
from omnicopter._core import ffi, lib

LANES = 8


def _streams(seeds):
    rngs = [ffi.new("oc_rng *") for _ in seeds]
    for r, s in zip(rngs, seeds, strict=True):
        lib.oc_rng_seed(r, s)
    return rngs


def _lanes_sensor(rngs, ticks, e, rate, sd_att, sd_rate, mask=None):
    """ticks measurements of the lanes from rngs (updated), as arrays [tick][k][lane]."""
    r = ffi.new("oc_rng_lanes *")
    for lane, one in enumerate(rngs):
        lib.oc_rng_lanes_load(r, lane, one)
    out = ffi.new("oc_attitude_lanes *")
    mask = (1 << len(rngs)) - 1 if mask is None else mask
    ev, rv = ffi.new("double[3][8]", e), ffi.new("double[3][8]", rate)
    sa, sr = ffi.new("double[8]", list(sd_att)), ffi.new("double[8]", list(sd_rate))
    angles, rates, tilt = [], [], []
    for _ in range(ticks):
        lib.oc_lanes_attitude_sensor(r, mask, ev, rv, sa, sr, out, LANES)
        angles.append([list(out.euler_rad[k]) for k in range(3)])
        rates.append([list(out.omega_B[k]) for k in range(3)])
        tilt.append(list(out.tilt_cos))
    for lane, one in enumerate(rngs):
        if (mask >> lane) & 1:
            lib.oc_rng_lanes_store(r, lane, one)
    return np.array(angles), np.array(rates), np.array(tilt)


def test_each_lane_draws_its_own_streams_normals_in_order():
    # 300 ticks of 6 draws in 8 lanes: about 400 draws outside their layer's rectangle go through the scalar
    # generator's rejection steps; every value and the streams' final states must be the scalar generator's.
    seeds = [11, 12, 13, 14, 15, 16, 17, 18]
    zeros = [[0.0] * LANES for _ in range(3)]
    angles, rates, _ = _lanes_sensor(_streams(seeds), 300, zeros, zeros, [1.0] * LANES, [1.0] * LANES)
    rejected = 0
    for lane, seed in enumerate(seeds):
        (ref,) = _streams([seed])
        for t in range(300):
            for k in range(3):
                assert angles[t, k, lane] == lib.oc_rng_normal(ref)
                assert rates[t, k, lane] == lib.oc_rng_normal(ref)
        check = _streams([seed])[0]
        draws = 0
        while list(check.s) != list(ref.s):  # how many raw draws the 1,800 normals took
            lib.oc_rng_next(check)
            draws += 1
        rejected += draws - 1800
    assert rejected > 200


def test_lanes_outside_the_mask_leave_the_others_exact():
    seeds = [3, 4, 5, 6, 7, 8, 9, 10]
    zeros = [[0.0] * LANES for _ in range(3)]
    full, _, _ = _lanes_sensor(_streams(seeds), 100, zeros, zeros, [1.0] * LANES, [1.0] * LANES)
    part, _, _ = _lanes_sensor(_streams(seeds), 100, zeros, zeros, [1.0] * LANES, [1.0] * LANES, mask=0b10100101)
    for lane in (0, 2, 5, 7):
        assert np.array_equal(full[:, :, lane], part[:, :, lane])


def test_the_measurement_is_truth_plus_scaled_noise_and_its_tilt():
    rng = np.random.default_rng(5)
    seeds = list(range(100, 108))
    e = rng.uniform(-3.2, 3.2, (3, LANES))
    e[1] = rng.uniform(-1.6, 1.6, LANES)
    rate = rng.normal(0.0, 2.0, (3, LANES))
    sd_att, sd_rate = rng.uniform(0.0, 0.1, LANES), rng.uniform(0.0, 0.1, LANES)
    angles, rates, tilt = _lanes_sensor(_streams(seeds), 20, e.tolist(), rate.tolist(), sd_att, sd_rate)
    for lane, seed in enumerate(seeds):
        (ref,) = _streams([seed])
        one = _streams([seed])[0]
        em, om, tc = ffi.new("double[3]"), ffi.new("double[3]"), ffi.new("double *")
        for t in range(20):
            for k in range(3):
                assert angles[t, k, lane] == e[k, lane] + sd_att[lane] * lib.oc_rng_normal(ref)
                assert rates[t, k, lane] == rate[k, lane] + sd_rate[lane] * lib.oc_rng_normal(ref)
            roll, pitch = angles[t, 0, lane], angles[t, 1, lane]
            assert tilt[t, lane] == lib.oc_cos_poly(roll) * lib.oc_cos_poly(pitch)
            assert abs(tilt[t, lane] - math.cos(roll) * math.cos(pitch)) <= 4.5e-16
            # a run alone (one lane) measures the same
            e_l, rate_l = list(e[:, lane]), list(rate[:, lane])
            lib.oc_attitude_sensor_one(one, e_l, rate_l, sd_att[lane], sd_rate[lane], em, om, tc)
            assert list(em) == list(angles[t, :, lane]) and list(om) == list(rates[t, :, lane])
            assert tc[0] == tilt[t, lane]


def test_the_tilt_cosine_is_libms_to_two_ulp():
    rng = np.random.default_rng(2)
    x = np.concatenate(
        [
            rng.uniform(-4.5, 4.5, 200_000),
            rng.normal(0.0, 0.05, 20_000),
            # near the quadrant edges and the zeros of the cosine
            (np.arange(-8, 9)[:, None] * np.pi / 4 + rng.uniform(-1e-6, 1e-6, (17, 500))).ravel(),
            rng.uniform(-1e5, 1e5, 20_000),
            [0.0, -0.0, 1e-300, np.pi, -np.pi, np.pi / 2],
        ]
    )
    ours = np.array([lib.oc_cos_poly(float(v)) for v in x])
    exact = np.cos(x)
    ulp = np.spacing(np.abs(exact))
    assert np.max(np.abs(ours - exact) / ulp) <= 2.0
    for bad in (math.nan, math.inf, -math.inf):
        assert math.isnan(lib.oc_cos_poly(bad))
