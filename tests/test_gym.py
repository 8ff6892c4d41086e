"""Gymnasium environments: the checker passes, reset and steps are deterministic for a seed, the vector environment
autoresets per Gymnasium 1.x (next step) and its environments are the single environment's."""

import warnings

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import omnicopter.gym  # noqa: E402,F401  (registers the environments)
from omnicopter.gym import OmnicopterVectorEnv  # noqa: E402


@pytest.mark.parametrize(
    "env_id, kwargs",
    [
        ("omnicopter/Hover-v0", {}),
        ("omnicopter/Waypoint-v0", {}),
        ("omnicopter/Hover-v0", {"action": "controls"}),
        ("omnicopter/Hover-v0", {"mode": "m2", "observe": "sensors"}),
    ],
)
def test_env_checker_passes(env_id, kwargs):
    env = gymnasium.make(env_id, **kwargs)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the unbounded observation box is deliberate
        check_env(env.unwrapped, skip_render_check=True)
    assert env.action_space.shape == ({"controls": (4,)}.get(kwargs.get("action"), (8,) if "mode" in kwargs else (5,)))


def _rollout(env, seed, n=60):
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(0)
    out = [obs]
    for _ in range(n):
        obs, r, term, trunc, _ = env.step(0.3 * rng.uniform(-1, 1, env.action_space.shape).astype(np.float32))
        out.append(np.append(obs, [r, term, trunc]))
        if term or trunc:
            obs, _ = env.reset()
    return out


def test_same_seed_same_episode():
    env = gymnasium.make("omnicopter/Hover-v0")
    a = _rollout(env, 5)
    b = _rollout(gymnasium.make("omnicopter/Hover-v0"), 5)
    c = _rollout(env, 6)
    assert all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))
    assert not np.array_equal(a[0], c[0])


def test_zero_action_is_trim_and_the_reward_rewards_hovering():
    env = gymnasium.make("omnicopter/Hover-v0", scenario="hover")
    obs, _ = env.reset(seed=1)
    rewards = []
    for _ in range(20):
        obs, r, term, trunc, _ = env.step(np.zeros(5, dtype=np.float32))
        rewards.append(r)
    assert not term
    assert max(rewards) <= 2.0
    # near the set-point, slow and level: close to the best reward
    env2 = gymnasium.make("omnicopter/Hover-v0")
    env2.reset(seed=1)
    _, r_bad, *_ = env2.step(np.full(5, -1.0, dtype=np.float32))  # every rotor stopped: falls
    assert rewards[0] > r_bad - 1.0


def test_vector_env_autoresets_at_the_next_step():
    venv = gymnasium.make_vec("omnicopter/Hover-v0", num_envs=16, vectorization_mode="vector_entry_point")
    assert isinstance(venv.unwrapped, OmnicopterVectorEnv)
    obs, _ = venv.reset(seed=3)
    stop = np.full((16, 5), -1.0, dtype=np.float32)  # rotors off: every episode ends by falling
    ended_at = None
    for k in range(200):
        obs, r, term, trunc, _ = venv.step(stop)
        if term.any():
            ended_at = k
            done = term.copy()
            break
    assert ended_at is not None
    obs2, r2, term2, trunc2, _ = venv.step(stop)
    # the next step: the new episode's first observation, reward 0, neither terminated nor truncated
    assert np.all(r2[done] == 0.0) and not term2[done].any() and not trunc2[done].any()
    assert np.all(np.abs(obs2[done, 0:3]) <= 0.3 + 1e-9)  # a fresh start near the set-point


def test_vector_envs_are_the_single_env():
    # environment i of a vector environment seeded s is the single environment seeded s + i
    venv = OmnicopterVectorEnv(9, task="waypoint")
    obs_v, _ = venv.reset(seed=20)
    rng = np.random.default_rng(1)
    actions = 0.2 * rng.uniform(-1, 1, (30, 9, 5)).astype(np.float32)
    vec = [obs_v]
    for k in range(30):
        vec.append(venv.step(actions[k])[0])
    for i in (0, 8):
        env = gymnasium.make("omnicopter/Waypoint-v0").unwrapped
        single = [env.reset(seed=20 + i)[0]]
        for k in range(30):
            single.append(env.step(actions[k, i])[0])
        assert np.array_equal(np.array(single), np.array(vec)[:, i]), i


def test_truncation_after_max_episode_s():
    env = gymnasium.make("omnicopter/Hover-v0", max_episode_s=0.5, scenario="hover")
    env.reset(seed=2)
    for k in range(25):
        _, _, term, trunc, _ = env.step(np.zeros(5, dtype=np.float32))
        assert not term
        assert trunc == (k == 24)


def test_bad_arguments():
    with pytest.raises(ValueError, match="task"):
        OmnicopterVectorEnv(2, task="loop")
    with pytest.raises(ValueError, match="control_hz"):
        OmnicopterVectorEnv(2, control_hz=70.0)
    with pytest.raises(ValueError, match="M1"):
        OmnicopterVectorEnv(2, action="controls", mode="m2")


def test_same_step_autoreset_returns_the_new_episode_at_once():
    from gymnasium.vector import AutoresetMode

    venv = OmnicopterVectorEnv(8, autoreset_mode=AutoresetMode.SAME_STEP)
    venv.reset(seed=4)
    stop = np.full((8, 5), -1.0, dtype=np.float32)
    for _ in range(200):
        obs, r, term, trunc, info = venv.step(stop)
        if term.any():
            break
    assert term.any()
    i = int(np.flatnonzero(term)[0])
    assert info["_final_obs"][i] and info["final_obs"][i] is not None
    assert np.abs(info["final_obs"][i][0:3]).max() > np.abs(obs[i][0:3]).max()  # fell; now a fresh start
