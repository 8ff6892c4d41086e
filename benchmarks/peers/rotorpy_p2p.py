"""RotorPy peer benchmark (run inside the peers' virtual environment by benchmarks/simulation.py).

RotorPy's own quadrotor (Crazyflie parameters) and its SE3 controller, flying a step from the origin to
(0.5, 0.5, 0.8) m for 20 s at 1 kHz, the same task and rate as our point-to-point row. Prints one JSON line.
"""

import json
import sys
import time

import numpy as np
from rotorpy.controllers.quadrotor_control import SE3Control
from rotorpy.environments import Environment
from rotorpy.trajectories.hover_traj import HoverTraj
from rotorpy.vehicles.crazyflie_params import quad_params
from rotorpy.vehicles.multirotor import Multirotor

duration = float(sys.argv[1]) if len(sys.argv) > 1 else 20.0
rate = 1000
env = Environment(
    vehicle=Multirotor(quad_params),
    controller=SE3Control(quad_params),
    trajectory=HoverTraj(x0=np.array([0.5, 0.5, 0.8])),
    sim_rate=rate,
)
t0 = time.perf_counter()
result = env.run(t_final=duration, use_mocap=False, terminate=False, plot=False, animate_bool=False, verbose=False)
wall = time.perf_counter() - t0
steps = int(round(duration * rate))
final = np.asarray(result["state"]["x"])[-1]
print(
    json.dumps(
        {
            "peer": "rotorpy",
            "steps": steps,
            "wall_s": wall,
            "steps_per_s": steps / wall,
            "final_position": final.tolist(),
        }
    )
)
