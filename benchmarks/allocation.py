"""Cost of one control allocation on the host, in C: M1 (the paper's, four controls to five rotors) and M2
(the whole wrench to five rotors and three fan angles), with and without the servos' rate window, on random
demands of three kinds (feasible, lateral beyond the fans, vertical beyond the rotors), beside a general LP
solver doing one of the M2 oracle's problems (scipy HiGHS, tests/test_tilt_allocation.py) in the same run.

    python benchmarks/allocation.py [--n 200000]

The target (the M2 issue): under 2 us per M2 call.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time

import numpy as np
import scipy.optimize
from omnicopter._core import ffi, lib

from omnicopter import controllers, load_vehicle


def _demands(v, n: int, rng, kind: str) -> np.ndarray:
    weight = v.mass_kg * v.gravity_m_s2
    w = np.zeros((n, 6))
    w[:, 2] = -weight * rng.uniform(0.8, 1.2, n)
    w[:, 3:] = rng.normal(0, 0.02, (n, 3))
    w[:, :2] = rng.normal(0, 0.4, (n, 2))
    if kind == "lateral":
        w[:, :2] *= 6.0
    elif kind == "vertical":
        w[:, 2] *= 1.6
        w[:, 3:] *= 20
    return np.ascontiguousarray(w, dtype=np.float32)


def _time(fn, repeats: int = 3) -> float:
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=200_000, help="calls per row (default: %(default)s)")
    n = ap.parse_args().n
    v = load_vehicle("stevens2012")
    fc = controllers.FlightController.create(v, mode="m2", lateral_accel_max_m_s2=0.0)
    cache = fc.c_cache
    tilt, alloc = ffi.addressof(fc.c_params, "fc", "tilt"), ffi.addressof(fc.c_params, "fc", "alloc")
    tcache, acache = ffi.addressof(cache, "fc", "tilt"), ffi.addressof(cache, "fc", "alloc")
    rng = np.random.default_rng(0)
    print(
        f"host: {platform.machine()}, {os.cpu_count()} cores, {platform.processor() or 'cpu'}; {n} calls a row, "
        "best of 3, one thread"
    )
    print(f"{'allocation':<44}{'demands':<12}{'ns/call':>10}{'saturated':>11}")
    free = ffi.new("oc_tilt_state *")
    lib.oc_tilt_state_set(free, ffi.NULL)
    limited = ffi.new("oc_tilt_state *")
    lib.oc_tilt_state_set(limited, [1.3, 1.7, 1.5])
    out = ffi.new("oc_tilt_result[]", n)
    for kind in ("feasible", "lateral", "vertical"):
        w = _demands(v, n, rng, kind)
        wp = ffi.cast("float (*)[6]", ffi.from_buffer("float[]", w))
        for label, st in (("M2 (tilt), no rate window", free), ("M2 (tilt), rate window +-2.4 deg", limited)):
            s = _time(lambda st=st, wp=wp: lib.oc_tilt_solve_many(tilt, tcache, alloc, acache, st, n, wp, out))
            sat = np.mean([out[i].saturation != 0 for i in range(0, n, max(1, n // 2000))])
            print(f"{label:<44}{kind:<12}{1e9 * s / n:>10.0f}{100 * sat:>10.0f}%")
        arm_roll, arm_pitch = np.float32(fc.c_params.fc.tilt.arm_roll_m), np.float32(fc.c_params.fc.tilt.arm_pitch_m)
        U = np.ascontiguousarray(
            np.column_stack([-w[:, 2], w[:, 3] / arm_roll, w[:, 4] / arm_pitch, w[:, 5]]), dtype=np.float32
        )
        Up = ffi.cast("float (*)[4]", ffi.from_buffer("float[]", U))
        m1 = ffi.new("oc_alloc_result[]", n)
        s = _time(lambda Up=Up, m1=m1: lib.oc_alloc_solve_many(alloc, acache, n, Up, m1))
        sat = np.mean([m1[i].saturation != 0 for i in range(0, n, max(1, n // 2000))])
        print(f"{'M1 (paper), fans fixed: baseline':<44}{kind:<12}{1e9 * s / n:>10.0f}{100 * sat:>10.0f}%")
    # a general solver on one of the oracle's problems: the largest lateral share at fixed vertical components
    E = np.array([list(row) for row in fc.c_cache.fc.tilt.L])
    k = 200
    t0 = time.perf_counter()
    for _ in range(k):
        f = rng.normal(0, 2.0, 2)
        scipy.optimize.linprog(
            [0, 0, 0, -1.0],
            A_eq=np.hstack([E, -f.reshape(2, 1)]),
            b_eq=[0, 0],
            bounds=[(-0.8, 0.8)] * 3 + [(0, 1)],
            method="highs",
        )
    print(
        f"{'peer: scipy HiGHS LP, lateral share only':<44}{'lateral':<12}{1e9 * (time.perf_counter() - t0) / k:>10.0f}"
    )


if __name__ == "__main__":
    main()
