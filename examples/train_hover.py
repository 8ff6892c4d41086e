"""Learn to hover the Omnicopter with PPO (Stable-Baselines3) on the batched C core.

    pip install 'omnicopter[train]'
    python examples/train_hover.py [--timesteps 10000000] [--envs 64] [--out results/train_hover]

Trains on ``omnicopter/Hover-v0`` (normalised rotor commands around hover trim, 50 Hz actions, the true state
observed, the hover scenario's motor lags and disturbances), through a small adapter from Gymnasium's vector API
to Stable-Baselines3's (both autoreset on the same step here). Writes the learning curve (mean episode return and
length per update) as ``learning_curve.csv`` and ``learning_curve.png``, the policy as ``ppo_hover.zip``, and an
evaluation of the deterministic policy on 100 new episodes in ``summary.json``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

try:
    from gymnasium.vector import AutoresetMode
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import VecEnv, VecMonitor

    from omnicopter.gym import OmnicopterVectorEnv
except ImportError as exc:  # the [train] extra is missing: one line and exit 2, as the command line does
    missing = exc.name or getattr(exc.__cause__, "name", None) or "gymnasium"
    print(f"train_hover.py needs the {missing} package: pip install 'omnicopter[train]'", file=sys.stderr)
    raise SystemExit(2) from None


class SB3VecEnv(VecEnv):
    """Stable-Baselines3's vector interface over a same-step-autoreset :class:`OmnicopterVectorEnv`."""

    def __init__(self, venv: OmnicopterVectorEnv, seed: int = 0):
        self.venv, self._seed = venv, seed
        super().__init__(venv.num_envs, venv.single_observation_space, venv.single_action_space)

    def reset(self):
        obs, _ = self.venv.reset(seed=self._seed)
        self._seed += self.num_envs
        return obs

    def step_async(self, actions):
        self._actions = actions

    def step_wait(self):
        obs, reward, term, trunc, info = self.venv.step(self._actions)
        infos = [{} for _ in range(self.num_envs)]
        for i in np.flatnonzero(term | trunc):
            infos[i]["terminal_observation"] = info["final_obs"][i]
            infos[i]["TimeLimit.truncated"] = bool(trunc[i] and not term[i])
        return obs, reward.astype(np.float32), term | trunc, infos

    def close(self):
        pass

    def get_attr(self, attr_name, indices=None):
        return [getattr(self.venv, attr_name)] * self.num_envs

    def set_attr(self, attr_name, value, indices=None):
        setattr(self.venv, attr_name, value)

    def env_method(self, method_name, *args, indices=None, **kwargs):
        return [getattr(self.venv, method_name)(*args, **kwargs)]

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False] * self.num_envs


class Curve(BaseCallback):
    """Mean return and length of the episodes that ended during each rollout."""

    def __init__(self):
        super().__init__()
        self.rows: list[tuple[int, float, float, float]] = []
        self.t0 = time.perf_counter()

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        buf = self.model.ep_info_buffer
        if buf:
            r = float(np.mean([e["r"] for e in buf]))
            n = float(np.mean([e["l"] for e in buf]))
            self.rows.append((self.num_timesteps, r, n, time.perf_counter() - self.t0))


def evaluate(model, episodes: int = 100, seed: int = 10_000) -> dict:
    venv = OmnicopterVectorEnv(episodes, autoreset_mode=AutoresetMode.SAME_STEP)
    obs, _ = venv.reset(seed=seed)
    done = np.zeros(episodes, dtype=bool)
    ret = np.zeros(episodes)
    length = np.zeros(episodes, dtype=int)
    crashed = np.zeros(episodes, dtype=bool)
    err = np.zeros(episodes)
    while not done.all():
        action, _ = model.predict(obs, deterministic=True)
        obs, r, term, trunc, info = venv.step(action)
        live = ~done
        ret[live] += r[live]
        length[live] += 1
        ended = (term | trunc) & live
        crashed |= term & live
        for i in np.flatnonzero(ended):
            err[i] = float(np.linalg.norm(info["final_obs"][i][0:3]))
        done |= ended
    return {
        "episodes": episodes,
        "mean_return": float(ret.mean()),
        "mean_length_steps": float(length.mean()),
        "crashed": int(crashed.sum()),
        "final_position_error_m": {"median": float(np.median(err)), "p95": float(np.percentile(err, 95))},
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timesteps", type=int, default=10_000_000)
    ap.add_argument("--envs", type=int, default=64)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="results/train_hover")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    env = VecMonitor(SB3VecEnv(OmnicopterVectorEnv(args.envs, autoreset_mode=AutoresetMode.SAME_STEP), args.seed))
    model = PPO(
        "MlpPolicy",
        env,
        n_steps=256,
        batch_size=2048,
        n_epochs=5,
        gamma=0.99,
        learning_rate=3e-4,
        ent_coef=0.0,
        policy_kwargs={"net_arch": [64, 64]},
        seed=args.seed,
        device="cpu",
        verbose=0,
    )
    curve = Curve()
    t0 = time.perf_counter()
    model.learn(args.timesteps, callback=curve)
    wall = time.perf_counter() - t0
    model.save(out / "ppo_hover")
    with open(out / "learning_curve.csv", "w") as fh:
        fh.write("timesteps,mean_return,mean_length_steps,wall_s\n")
        for row in curve.rows:
            fh.write(",".join(f"{v:.6g}" for v in row) + "\n")
    summary = {"timesteps": args.timesteps, "envs": args.envs, "wall_s": wall, "evaluation": evaluate(model)}
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")

    from matplotlib.figure import Figure

    fig = Figure(figsize=(7, 3.5))
    ax = fig.subplots()
    rows = np.array(curve.rows)
    ax.plot(rows[:, 0], rows[:, 1])
    ax.set_xlabel("environment steps")
    ax.set_ylabel("mean episode return")
    ax.set_title(f"PPO on omnicopter/Hover-v0 ({wall / 60:.1f} min on this machine)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "learning_curve.png", dpi=110)
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
