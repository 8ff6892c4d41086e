"""The SIMD lanes' disturbance sines (carried by angle addition, re-anchored every OC_LANES_REANCHOR steps)
against the exact sines of oc_disturbance_eval at every RK4 stage time."""

import math

import numpy as np
from omnicopter._core import ffi, lib

from omnicopter import load_scenario
from omnicopter.simulate import _disturbance


def test_lane_disturbances_follow_the_exact_sines():
    d = _disturbance(load_scenario("point-to-point"))
    ld = ffi.new("oc_lanes_disturbance *")
    lanes = lib.OC_LANES
    shifted = []
    for lane in range(lanes):  # each lane its own phase, as a batch gives them
        c = ffi.new("oc_disturbance *", d[0])
        for ch in range(6):
            for k in range(2):
                c.phase_rad[ch][k] += 0.7 * lane
        shifted.append(c)
        lib.oc_lanes_disturbance_set(ld, lane, c)
    dist = ffi.new(f"double[3][6][{lanes}]")
    d1, d2 = ffi.new("double[3]"), ffi.new("double[3]")
    h, worst, amp = 1e-3, 0.0, max(abs(d.amplitude[ch][k]) for ch in range(6) for k in range(2))
    assert amp > 0
    for step in range(5000):
        lib.oc_lanes_disturbance_step(ld, step, h, dist, lanes)
        if step % 7:
            continue
        for lane in (0, 3, lanes - 1):
            for s, t in enumerate((step * h, step * h + h / 2, step * h + h)):
                lib.oc_disturbance_eval(shifted[lane], t, d1, d2)
                exact = list(d1) + list(d2)
                got = [dist[s][ch][lane] for ch in range(6)]
                worst = max(worst, max(abs(a - b) for a, b in zip(got, exact, strict=True)))
    assert worst < 1e-12 * amp  # measured: 1.1e-13 of the amplitude over 5 s
    assert not math.isnan(worst)


def test_one_lane_gives_the_bits_of_eight():
    d = _disturbance(load_scenario("point-to-point"))
    one, eight = ffi.new("oc_lanes_disturbance *"), ffi.new("oc_lanes_disturbance *")
    for lane in range(lib.OC_LANES):
        lib.oc_lanes_disturbance_set(one, lane, d)
        lib.oc_lanes_disturbance_set(eight, lane, d)
    a = ffi.new(f"double[3][6][{lib.OC_LANES}]")
    b = ffi.new(f"double[3][6][{lib.OC_LANES}]")
    for step in range(3000):
        lib.oc_lanes_disturbance_step(one, step, 1e-3, a, 1)
        lib.oc_lanes_disturbance_step(eight, step, 1e-3, b, lib.OC_LANES)
    av = np.frombuffer(ffi.buffer(a), dtype=float).reshape(3, 6, -1)
    bv = np.frombuffer(ffi.buffer(b), dtype=float).reshape(3, 6, -1)
    assert np.array_equal(av[:, :, 0], bv[:, :, 0])
