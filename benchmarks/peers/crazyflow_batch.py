"""crazyflow peer benchmark (run inside the peers' virtual environment by benchmarks/simulation.py).

crazyflow's default drone, dynamics, integrator and default controller (attitude: roll, pitch, yaw, collective
thrust), N worlds stepped together on the CPU with fused steps (sim.step(n) compiles n steps into one JAX call),
commanded to hover (level, thrust = weight), 1 kHz dynamics. Its state (position) controller gave NaN states
with the jax/mujoco-mjx versions PyPI served here, so it is not used. The JIT compilation is excluded (a
warm-up call first). Prints one JSON line per N.
"""

import json
import sys
import time

import jax
import numpy as np
from crazyflow.sim import Sim

duration = float(sys.argv[1]) if len(sys.argv) > 1 else 20.0
sizes = [int(s) for s in sys.argv[2].split(",")] if len(sys.argv) > 2 else [1, 100, 10000]
rate = 1000
chunk = 1000  # fused steps per call
for n in sizes:
    sim = Sim(n_worlds=n, n_drones=1, freq=rate, attitude_freq=rate, device="cpu")
    weight = float(np.asarray(sim.data.params.mass).ravel()[0]) * 9.81
    cmd = np.zeros((n, 1, 4), dtype=np.float32)
    cmd[..., 3] = weight
    sim.attitude_control(cmd)
    sim.step(chunk)  # compile
    jax.block_until_ready(sim.data.states.pos)
    sim.reset()
    sim.attitude_control(cmd)
    steps = int(round(duration * rate))
    t0 = time.perf_counter()
    for _ in range(steps // chunk):
        sim.step(chunk)
    jax.block_until_ready(sim.data.states.pos)
    wall = time.perf_counter() - t0
    pos = np.asarray(sim.data.states.pos)[0, 0]
    print(
        json.dumps(
            {
                "peer": "crazyflow",
                "n": n,
                "steps": steps,
                "wall_s": wall,
                "vehicle_steps_per_s": n * steps / wall,
                "final_position": pos.tolist(),
            }
        ),
        flush=True,
    )
