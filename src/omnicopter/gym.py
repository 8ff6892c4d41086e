"""Gymnasium environments on the C core (``pip install omnicopter[gym]``).

``import omnicopter.gym`` registers

- ``omnicopter/Hover-v0``: hold a set-point 1 m above the ground, starting up to 0.3 m, 0.2 m/s, 10 deg and
  0.3 rad/s away from it;
- ``omnicopter/Waypoint-v0``: from hover at (0, 0, -1) m, reach a target drawn in a 2 m x 2 m x 1 m box
  around it and stay there;

each as a single environment (``gymnasium.make``) and as a native vector environment on the batched SIMD core
(``gymnasium.make_vec(id, num_envs, vectorization_mode="vector_entry_point")``, Gymnasium 1.x autoreset: the step
after an episode ends returns the new episode's first observation, reward 0, not terminated, not truncated).
Every step is one call into C for all environments; the physics is the scenarios' (the ``scenario`` keyword,
``"hover"`` by default: motor lags, the paper's disturbances, and wind if the scenario has it).

**Observation** (float32, 13): position error to the target (NED, m), velocity (m/s), attitude quaternion (w, x, y,
z, w >= 0), body rates (rad/s): the true state (``observe="state"``, default) or what the scenario's sensors give
(``observe="sensors"``: the paper's noisy measurements, or the IMU through the flight code's estimator).

**Action** (float32 in [-1, 1]), by ``action``:

- ``"rotors"`` (default): per rotor, its squared speed relative to hover trim, ``Omega^2 = Omega_trim^2 (1 + a)``
  (0: trim, -1: stopped, +1: twice the trim thrust; clipped to the speed limits); with ``mode="m2"`` three more,
  the fan angles, ``mid + a x half range`` of the tilt range (30-150 deg for the prototype);
- ``"controls"``: U1 = m g (1 + a_0), U2 = a_1 U_lateral, U3 = a_2 U_lateral, U4 = a_3 U_yaw, allocated to the rotors by
  the flight code's M1 allocation (U_lateral: half a fan's full thrust; U_yaw: half the central pair's reaction
  torque at trim).

The action is held for ``attitude_hz / control_hz`` attitude ticks (``control_hz``, default 50 Hz).

An action beyond the action space's [-1, 1] is clipped to it (as Gymnasium's own environments clip, Pendulum's
torque): what is applied and what the reward's cost counts is the clipped action, so a finite but huge action is
the limit, never a reward of -inf; a NaN or infinite action is refused.

**Reward** per step: ``2 - |e_p| - 0.2 |v| - 0.1 |omega| - 0.01 |a|^2`` (m, m/s, rad/s; ``a`` clipped).
**Termination**: position error over 2 m, tilt over 60 deg, ground contact, or a failure check of the simulator
(docs/model.md, "Failures"). **Truncation**: after ``max_episode_s`` (10 s) of simulated time.
Seeding: ``reset(seed=s)`` draws the start, the target and the run's noise seed from ``s`` (an integer in
[0, 2**64); environment i of a vector environment from ``s + i``); the same seeds and actions give the same
observations. Unseeded, the generators start from fresh entropy (``numpy.random.SeedSequence()``), as Gymnasium's
own environments do: two environments made alike differ.

Arguments are checked as the input files are: a ``control_hz`` or ``max_episode_s`` that is not a finite number
> 0 (nor one that makes an episode of no step, or of more than the simulator's 10**14 physics steps), a ``num_envs``
that is not an integer >= 1 (or more environments than memory holds), a seed out of [0, 2**64), a non-finite action
raise ValueError naming the argument and what it allows; a ``mode`` that is not a string, TypeError.
"""

from __future__ import annotations

import math

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
    from gymnasium.vector import AutoresetMode, VectorEnv
    from gymnasium.vector.utils import batch_space
except ImportError as exc:  # pragma: no cover - exercised only without the extra
    raise ImportError("omnicopter.gym needs Gymnasium: pip install 'omnicopter[gym]'") from exc

from . import _arguments as args
from . import model
from .errors import check_name
from .laws import MODES
from .params import load_vehicle
from .scenario import load_scenario
from .stepping import OBS_INDEX, UNBOUNDED_STEPS, BatchSimulator, _check_runs_memory

TASKS = ("hover", "waypoint")
ACTIONS = ("rotors", "controls")
OBS_DIM = 13
#: Termination limits.
MAX_ERROR_M = 2.0
MAX_TILT_DEG = 60.0
SET_POINT_N = np.array([0.0, 0.0, -1.0])


class _Episodes:
    """The environments' common part: n episodes on one :class:`BatchSimulator`, their starts, targets, observations,
    rewards and ends, vectorised over n."""

    def __init__(
        self,
        n: int,
        task: str,
        vehicle,
        scenario,
        action: str,
        mode: str,
        control_hz: float,
        max_episode_s: float,
        observe: str,
        threads,
    ):
        if task not in TASKS:
            raise ValueError(f"task must be one of {TASKS}, got {task!r}")
        if action not in ACTIONS:
            raise ValueError(f"action must be one of {ACTIONS}, got {action!r}")
        if observe not in ("state", "sensors"):
            raise ValueError(f"observe must be 'state' or 'sensors', got {observe!r}")
        if mode is not None:
            check_name("mode", mode, MODES)  # before the comparisons below: an array has no truth value
        if action == "controls" and mode == "m2":
            raise ValueError('action = "controls" allocates with M1 (fixed fans); use action = "rotors" for M2')
        control_hz = args.number("control_hz", control_hz, above=0.0)
        max_episode_s = args.number("max_episode_s", max_episode_s, above=0.0)
        self.v = load_vehicle(vehicle)
        self.sc = load_scenario(scenario)
        attitude_hz = self.sc["rates"]["attitude_hz"]
        ticks = attitude_hz / control_hz  # infinite for a control_hz as small as 5e-324: round() cannot take it
        if not math.isfinite(ticks) or abs(ticks - round(ticks)) > 1e-9 or round(ticks) < 1:
            raise ValueError(
                f"control_hz must divide attitude_hz = {attitude_hz:g} Hz (a whole number of attitude ticks per "
                f"action), got {control_hz:g}"
            )
        self.ticks = int(round(ticks))
        # an episode of no step would be truncated before it began; one longer than the simulator's runs (3,000
        # years) is no episode either, and 1e308 s would be infinitely many steps
        longest_s = UNBOUNDED_STEPS / self.sc["rates"]["physics_hz"]
        steps = max_episode_s * control_hz
        if not (math.isfinite(steps) and max_episode_s <= longest_s):
            raise ValueError(
                f"max_episode_s must be a finite number <= {longest_s:g} s (the simulator's {UNBOUNDED_STEPS:.0e} "
                f"physics steps), got {max_episode_s:g}"
            )
        self.max_steps = int(round(steps))
        if self.max_steps < 1:
            raise ValueError(
                f"max_episode_s must be a finite number >= {0.5 / control_hz:g} s (one action at control_hz = "
                f"{control_hz:g} Hz), got {max_episode_s:g}"
            )
        self.n, self.task, self.action, self.mode, self.observe = n, task, action, mode, observe
        self.sim = BatchSimulator(
            self.v, self.sc, n, 0, mode, "controls" if action == "controls" else "rotors", None, threads
        )
        self.trim = model.hover_rotor_speeds(self.v)
        self.lo2 = np.asarray(self.v.rotor_speed_min_rad_s) ** 2
        self.hi2 = np.asarray(self.v.rotor_speed_max_rad_s) ** 2
        a_lo, a_hi = math.radians(self.v.servo_angle_min_deg), math.radians(self.v.servo_angle_max_deg)
        self.fan_mid, self.fan_half = 0.5 * (a_lo + a_hi), 0.5 * (a_hi - a_lo)
        fan_full = self.v.fan_thrust_coefficient_n_s2 * self.v.fan_speed_max_rad_s**2
        yaw = 2 * self.v.central_moment_coefficient_nm_s2 * self.trim[0] ** 2
        self.u_scale = np.array([self.v.weight_n, 0.5 * fan_full, 0.5 * fan_full, 0.5 * yaw])
        self.act_dim = 4 if action == "controls" else (8 if mode == "m2" else 5)
        self.target = np.tile(SET_POINT_N, (n, 1))
        self.steps = np.zeros(n, dtype=np.int64)
        # unseeded: fresh entropy, as Gymnasium's environments (a fixed default would make every env the same)
        fresh = np.random.SeedSequence().entropy
        assert isinstance(fresh, int)  # 128 bits from the OS when no entropy is given
        self.rngs = self.generators(fresh)

    def generators(self, seed: int) -> list[np.random.Generator]:
        """Episode i's generator from ``seed + i``: environment i of a vector environment is the single environment
        seeded ``seed + i``."""
        return [np.random.default_rng(int(seed) + i) for i in range(self.n)]

    # ---- starts ---------------------------------------------------------------------------------------------
    def draw_starts(self, index) -> tuple[np.ndarray, np.ndarray]:
        """Initial plant states and run seeds for episodes ``index``, from their own generators; sets targets."""
        x0 = np.tile(self.sim.x0, (len(index), 1))
        seeds = np.empty(len(index), dtype=np.uint64)
        for k, i in enumerate(index):
            r = self.rngs[i]
            u = 2.0 * r.random(12) - 1.0  # one draw per start: 12 numbers in [-1, 1)
            if self.task == "hover":
                x0[k, 0:3] = SET_POINT_N + 0.3 * u[0:3]
                x0[k, 3:6] = 0.2 * u[3:6]
                euler = np.radians(10.0) * u[6:9]
                x0[k, 10:13] = 0.3 * u[9:12]
                self.target[i] = SET_POINT_N
            else:
                euler = np.zeros(3)
                x0[k, 0:3] = SET_POINT_N
                self.target[i] = SET_POINT_N + np.array([1.0, 1.0, 0.5]) * u[0:3]
            x0[k, 6:10] = model.euler_to_quat(*euler)
            x0[k, 13:18] = self.trim
            seeds[k] = r.integers(0, 2**63, dtype=np.uint64)
        self.steps[index] = 0
        return x0, seeds

    def reset_all(self, seed: int | None) -> np.ndarray:
        if seed is not None:
            self.rngs = self.generators(args.seed("seed", seed))
        index = np.arange(self.n)
        x0, seeds = self.draw_starts(index)
        self.sim.reset(seeds=seeds, x0=x0)
        return self.observation()

    def reset_some(self, index) -> None:
        x0, seeds = self.draw_starts(index)
        self.sim.reset_runs(index, seeds, x0)

    # ---- steps ----------------------------------------------------------------------------------------------
    def actions(self, actions, name: str) -> np.ndarray:
        """The (n, act_dim) actions as applied: refused unless of that size and finite (NaN has no place to be
        clipped to), then clipped to the action space's [-1, 1], as Gymnasium's own environments clip (Pendulum's
        torque): the command and the cost are those of the clipped action, so a finite 1e200 is the limit and its
        cost 0.01 per element, never an overflow to a reward of -inf."""
        shape = (self.act_dim,) if name == "action" else (self.n, self.act_dim)
        try:
            a = np.asarray(actions, dtype=np.float64)
        except (TypeError, ValueError, OverflowError):
            a = np.full(shape, np.nan)
        if a.size != self.n * self.act_dim or not np.all(np.isfinite(a)):
            raise ValueError(
                f"{name} must be finite numbers of shape {shape} (in [-1, 1]; beyond, they are clipped), got "
                f"{args.short(actions)}"
            )
        return np.clip(a.reshape(self.n, self.act_dim), -1.0, 1.0)

    def commands(self, a: np.ndarray) -> np.ndarray:
        """The simulator's commands of the checked and clipped actions ``a`` (:meth:`actions`)."""
        if self.action == "controls":
            u = a * self.u_scale
            u[:, 0] += self.v.weight_n
            return u
        w2 = np.clip(self.trim**2 * (1.0 + a[:, :5]), self.lo2, self.hi2)
        speeds = np.sqrt(w2)
        if self.mode != "m2":
            return speeds
        return np.hstack([speeds, self.fan_mid + self.fan_half * a[:, 5:8]])

    def observation(self) -> np.ndarray:
        if self.observe == "state":
            x = self.sim._x
            p, v, q, w = x[:, 0:3], x[:, 3:6], x[:, 6:10], x[:, 10:13]
        else:
            o = self.sim._obs
            p, v, q, w = (
                o[:, OBS_INDEX["p_N"]],
                o[:, OBS_INDEX["v_N"]],
                o[:, OBS_INDEX["q_wxyz"]],
                o[:, OBS_INDEX["omega_B"]],
            )
        q = np.where(q[:, :1] < 0, -q, q)
        return np.hstack([p - self.target, v, q, w]).astype(np.float32)

    def outcome(self, actions) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Rewards, terminations and truncations of the step just taken (true state)."""
        x = self.sim._x
        err = np.linalg.norm(x[:, 0:3] - self.target, axis=1)
        speed = np.linalg.norm(x[:, 3:6], axis=1)
        rate = np.linalg.norm(x[:, 10:13], axis=1)
        a = np.asarray(actions, dtype=np.float64).reshape(self.n, self.act_dim)  # checked and clipped in actions()
        reward = 2.0 - err - 0.2 * speed - 0.1 * rate - 0.01 * np.sum(a * a, axis=1)
        qx, qy = x[:, 7], x[:, 8]
        cos_tilt = 1.0 - 2.0 * (qx * qx + qy * qy)
        terminated = (
            (err > MAX_ERROR_M)
            | (cos_tilt < math.cos(math.radians(MAX_TILT_DEG)))
            | (x[:, 2] > 0.0)
            | (self.sim._failure != 0)
        )
        self.steps += 1
        truncated = (self.steps >= self.max_steps) & ~terminated
        return reward.astype(np.float64), terminated, truncated

    def spaces(self):
        obs = spaces.Box(-np.inf, np.inf, (OBS_DIM,), np.float32)
        act = spaces.Box(-1.0, 1.0, (self.act_dim,), np.float32)
        return obs, act


class OmnicopterEnv(gymnasium.Env):
    """One Omnicopter environment (see the module's documentation for spaces, reward and episode ends).

    Raises
    ------
    ValueError
        An unknown ``task``, ``action`` or ``observe``; ``control_hz`` not a finite number > 0 dividing the
        scenario's attitude rate; ``max_episode_s`` not a finite number of one action or more (and at most the
        simulator's 10**14 physics steps). :meth:`reset` and :meth:`step` refuse a seed out of [0, 2**64) and a
        non-finite action; :meth:`step` clips a finite action to [-1, 1] (the reward's cost is the clipped one's).
    TypeError
        A ``mode`` that is not a string.
    """

    metadata = {"render_modes": []}

    def __init__(
        self,
        task: str = "hover",
        vehicle="stevens2012",
        scenario="hover",
        action: str = "rotors",
        mode: str = "m1",
        control_hz: float = 50.0,
        max_episode_s: float = 10.0,
        observe: str = "state",
    ):
        self._e = _Episodes(1, task, vehicle, scenario, action, mode, control_hz, max_episode_s, observe, 1)
        self.observation_space, self.action_space = self._e.spaces()

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            seed = args.seed("seed", seed)
        super().reset(seed=seed)
        if seed is None and not hasattr(self, "_seeded"):
            seed = int(self.np_random.integers(0, 2**31))
        self._seeded = True
        obs = self._e.reset_all(seed)
        return obs[0], {"target_N": self._e.target[0].copy()}

    def step(self, action):
        action = self._e.actions(action, "action")
        self._e.sim.step(self._e.commands(action), self._e.ticks, observe=False)
        self._e.sim.observe()
        reward, terminated, truncated = self._e.outcome(action)
        obs = self._e.observation()
        return obs[0], float(reward[0]), bool(terminated[0]), bool(truncated[0]), {"t_s": self.t_s}

    @property
    def t_s(self) -> float:
        return float(self._e.sim._obs[0, OBS_INDEX["t_s"]])


class OmnicopterVectorEnv(VectorEnv):
    """``num_envs`` Omnicopter environments on the batched core, one C call per step (autoreset: next step).

    Raises
    ------
    ValueError
        As :class:`OmnicopterEnv`, and for ``num_envs`` not an integer >= 1 (a
        :class:`~omnicopter.errors.MemoryBudgetError` naming it for more than memory holds), ``threads`` not None or
        an integer >= 1, an unknown ``autoreset_mode``. :meth:`reset` refuses a seed that is not one integer in
        [0, 2**64) and :meth:`step` actions that are not ``(num_envs, action dimension)`` finite numbers (finite
        ones it clips to [-1, 1]).
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}
    #: Autoreset modes offered: NEXT_STEP (Gymnasium's default) and SAME_STEP (the ended episode's last observation in
    #: ``info["final_obs"]``, the new one's first returned at once: what Stable-Baselines3's vector API expects).
    AUTORESET_MODES = (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP)

    def __init__(
        self,
        num_envs: int,
        task: str = "hover",
        vehicle="stevens2012",
        scenario="hover",
        action: str = "rotors",
        mode: str = "m1",
        control_hz: float = 50.0,
        max_episode_s: float = 10.0,
        observe: str = "state",
        threads: int | None = None,
        autoreset_mode: AutoresetMode = AutoresetMode.NEXT_STEP,
    ):
        if autoreset_mode not in self.AUTORESET_MODES:
            raise ValueError(f"autoreset_mode must be one of {[m.value for m in self.AUTORESET_MODES]}")
        self.metadata = {**self.metadata, "autoreset_mode": autoreset_mode}
        self.num_envs = args.integer("num_envs", num_envs, 1, None)
        # in this class's terms (BatchSimulator's own refusal would name its n)
        _check_runs_memory(self.num_envs, "environments", "make fewer environments (num_envs)")
        self._e = _Episodes(
            self.num_envs, task, vehicle, scenario, action, mode, control_hz, max_episode_s, observe, threads
        )
        self.single_observation_space, self.single_action_space = self._e.spaces()
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._autoreset = np.zeros(self.num_envs, dtype=bool)

    def reset(self, *, seed=None, options=None):
        if isinstance(seed, (list, tuple)):
            raise ValueError("seed: one integer (environment i is seeded with seed + i)")
        obs = self._e.reset_all(None if seed is None else args.seed("seed", seed))
        self._autoreset[:] = False
        return obs, {}

    def step(self, actions):
        actions = self._e.actions(actions, "actions")
        if self.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP:
            return self._step_same(actions)
        self._e.sim.step(self._e.commands(actions), self._e.ticks, observe=False)
        restart = np.flatnonzero(self._autoreset)
        if restart.size:
            # these ended at the last step: their new episode's first observation, nothing else
            self._e.reset_some(restart)
        self._e.sim.observe()
        reward, terminated, truncated = self._e.outcome(actions)
        if restart.size:
            reward[restart] = 0.0
            terminated[restart] = truncated[restart] = False
            self._e.steps[restart] = 0  # the new episodes have taken no step yet
        self._autoreset = terminated | truncated
        return self._e.observation(), reward, terminated, truncated, {}

    def _step_same(self, actions):
        self._e.sim.step(self._e.commands(actions), self._e.ticks)
        reward, terminated, truncated = self._e.outcome(actions)
        obs = self._e.observation()
        info: dict = {}
        done = np.flatnonzero(terminated | truncated)
        if done.size:
            final = np.full(self.num_envs, None, dtype=object)
            for i in done:
                final[i] = obs[i].copy()
            info = {"final_obs": final, "_final_obs": terminated | truncated}
            self._e.reset_some(done)
            self._e.sim.observe()
            obs = self._e.observation()
        return obs, reward, terminated, truncated, info


for _task, _name in (("hover", "Hover-v0"), ("waypoint", "Waypoint-v0")):
    if f"omnicopter/{_name}" not in gymnasium.registry:
        gymnasium.register(
            id=f"omnicopter/{_name}",
            entry_point="omnicopter.gym:OmnicopterEnv",
            vector_entry_point="omnicopter.gym:OmnicopterVectorEnv",
            kwargs={"task": _task},
        )

__all__ = ["OmnicopterEnv", "OmnicopterVectorEnv", "TASKS", "ACTIONS"]
