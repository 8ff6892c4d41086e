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


def _euler_args(q):
    """The arguments oc_euler_from_quat hands to atan2 and asin (the same operations in double)."""
    w, x, y, z = q.T
    return (
        (2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y)),
        np.clip(2.0 * (w * y - x * z), -1.0, 1.0),
        (2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)),
    )


def _poly_euler(q):
    out, e = np.empty((len(q), 3)), ffi.new("double[3]")
    for i, qi in enumerate(q):
        lib.oc_euler_of_quat_poly(ffi.new("double[4]", list(qi)), e)
        out[i] = list(e)
    return out


def test_sensor_euler_angles_are_libms_to_rounding():
    """The paper's sensor's true angles (polynomial atan2 and asin, scripts/euler_poly.py) against libm's on the
    same arguments: random attitudes, level, upside down, near and at gimbal lock, the axes' signed zeros."""
    rng = np.random.default_rng(4)
    q = rng.normal(size=(60_000, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    special = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [-1, 0, 0, 0]]
    c, s = math.cos(math.pi / 4), math.sin(math.pi / 4)
    special += [[c, 0, s, 0], [c, 0, -s, 0], [c, 1e-9, s, 0], [c, s, 0, 0], [c, -s, 0, 0], [c, 0, 0, -s]]
    q = np.vstack([q, special, -q[:100]])
    got = _poly_euler(q)
    (ry, rx), sp, (yy, yx) = _euler_args(q)
    exact = np.column_stack([np.arctan2(ry, rx), np.arcsin(sp), np.arctan2(yy, yx)])
    assert np.max(np.abs(got - exact)) <= 4.5e-16  # measured 4.4e-16 (2 ulp of pi)
    # the same branch as libm wherever an axis value is a signed zero: +-pi, +-0 kept
    assert np.array_equal(np.signbit(got), np.signbit(exact))
    e = ffi.new("double[3]")
    lib.oc_euler_of_quat_poly(ffi.new("double[4]", [math.nan, 0.0, 0.0, 0.0]), e)
    assert all(math.isnan(v) for v in e)


def test_sensor_euler_angles_of_eight_lanes_are_each_lanes_alone():
    rng = np.random.default_rng(5)
    x = ffi.new(f"double[{lib.OC_NX_PLANT}][{lib.OC_LANES}]")
    e8 = ffi.new(f"double[3][{lib.OC_LANES}]")
    e1 = ffi.new(f"double[3][{lib.OC_LANES}]")
    for _ in range(200):
        q = rng.normal(size=(lib.OC_LANES, 4))
        q /= np.linalg.norm(q, axis=1)[:, None]
        for lane in range(lib.OC_LANES):
            for k in range(4):
                x[lib.OC_X_QUAT + k][lane] = q[lane, k]
        lib.oc_lanes_euler(x, e8, lib.OC_LANES)
        for lane in range(lib.OC_LANES):
            one = ffi.new(f"double[{lib.OC_NX_PLANT}][{lib.OC_LANES}]")
            for k in range(4):
                one[lib.OC_X_QUAT + k][0] = q[lane, k]
            lib.oc_lanes_euler(one, e1, 1)
            assert (
                [e8[k][lane] for k in range(3)]
                == [e1[k][0] for k in range(3)]
                == list(_poly_euler(q[lane : lane + 1])[0])
            )
