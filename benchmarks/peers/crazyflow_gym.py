"""crazyflow's Gymnasium vector environment (run inside the peers' virtual environment by benchmarks/simulation.py).

``DroneReachPos-v0`` (its reach-a-position task, attitude actions, 50 Hz environment steps over its default
dynamics), num_envs environments on the CPU, random actions, JAX arrays converted to numpy at the boundary as an
RL library would use them (gymnasium.wrappers.vector.JaxToNumpy). The first steps (JIT compilation) are excluded.
Prints one JSON line.
"""

import json
import sys
import time

import crazyflow  # noqa: F401  (registers its environments)
import gymnasium
import numpy as np
from gymnasium.wrappers.vector import JaxToNumpy

n = int(sys.argv[1]) if len(sys.argv) > 1 else 4096
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 200
envs = JaxToNumpy(gymnasium.make_vec("DroneReachPos-v0", num_envs=n, freq=50, device="cpu"))
envs.reset(seed=0)
rng = np.random.default_rng(0)
actions = [rng.uniform(-1, 1, envs.action_space.shape).astype(np.float32) for _ in range(10)]
for k in range(20):  # compile
    envs.step(actions[k % 10])
t0 = time.perf_counter()
for k in range(steps):
    envs.step(actions[k % 10])
wall = time.perf_counter() - t0
print(json.dumps({"peer": "crazyflow gym", "n": n, "steps": steps, "env_steps_per_s": n * steps / wall}), flush=True)
