"""Open-loop hover, 20 s at 1 kHz RK4, in the C core: simulated steps per second.

Baseline, measured in the same run: the same RK4 stepped by a Python loop that calls the C core's state
derivative each stage (what a user would get by driving the model from Python).

    python benchmarks/hover_open_loop.py [--repeat N] [--json]
"""

from __future__ import annotations

import argparse
import json
import platform
import time

import numpy as np

from omnicopter import load_vehicle, model

DT = 1e-3
DURATION_S = 20.0


def c_core(vehicle, repeat: int) -> float:
    n = int(round(DURATION_S / DT))
    W = model.hover_rotor_speeds(vehicle)
    best = float("inf")
    for _ in range(repeat):
        plant = model.Plant(vehicle, model.body_state((0, 0, -1)), rotor_speeds=W)
        t0 = time.perf_counter()
        plant.run(DT, n)
        best = min(best, time.perf_counter() - t0)
    return n / best


def python_loop(vehicle, seconds: float = 0.5) -> float:
    W = model.hover_rotor_speeds(vehicle)
    x = model.body_state((0, 0, -1))
    f = lambda s: model.state_derivative(vehicle, s, W)  # noqa: E731
    n = int(round(seconds / DT))
    t0 = time.perf_counter()
    for _ in range(n):
        k1 = f(x)
        k2 = f(x + 0.5 * DT * k1)
        k3 = f(x + 0.5 * DT * k2)
        k4 = f(x + DT * k3)
        x = x + DT / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        x[6:10] /= np.linalg.norm(x[6:10])
    return n / (time.perf_counter() - t0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5, help="timed repetitions of the C run (best is kept)")
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    args = ap.parse_args()
    vehicle = load_vehicle("stevens2012")
    ours = c_core(vehicle, args.repeat)
    base = python_loop(vehicle)
    if args.json:
        print(json.dumps({"c_core_steps_per_s": ours, "python_loop_steps_per_s": base, "ratio": ours / base}))
        return
    print(
        f"open-loop hover, {DURATION_S:g} s at {1 / DT:g} Hz RK4, stevens2012, "
        f"{platform.processor() or platform.machine()}"
    )
    print(f"{'implementation':<44}{'steps/s':>14}{'ratio':>9}")
    print(f"{'C core (oc_plant_run_open_loop), one thread':<44}{ours:>14,.0f}{ours / base:>9.1f}")
    print(f"{'baseline: Python RK4 loop over C derivative':<44}{base:>14,.0f}{1.0:>9.1f}")


if __name__ == "__main__":
    main()
