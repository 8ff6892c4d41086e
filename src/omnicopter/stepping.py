"""Your own controller on the C core: Python controllers in the closed loop, and simulators you step yourself.

Both replace the flight code's laws at the attitude tick by external commands (core/sim/oc_block.h, "External
control") and keep everything else the scenarios have: the sensors (the paper's noisy measurements, or the IMU
through the flight code's estimator), the actuator models (lags, ESC and battery, tilt servos), disturbances, wind,
failure checks. A controller sees an :class:`Observation` and returns

- five rotor speeds (rad/s; the fans keep the scenario's fixed angle), or
- a pair (five rotor speeds, three fan angles in rad), or, with ``command="controls"``,
- U1 (N), U2, U3 (N), U4 (N m), allocated to the rotors by the flight code's M1 allocation (in C), or, with
  ``command="pulses"``,
- five ESC and three servo pulse widths (us) through the ESC and servo models: a flight computer's outputs
  (:mod:`omnicopter.sitl` flies the APM2 image this way).

:func:`omnicopter.simulate` takes such a controller (``controller=fn``) and calls it in the loop;
:class:`Simulator` and :class:`BatchSimulator` (N vehicles on the SIMD core) are stepped by the caller.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from . import _arguments as args
from ._core import ffi, lib
from .errors import check_name
from .laws import MODES
from .params import Vehicle, load_vehicle
from .scenario import Scenario, load_scenario

#: Observation fields, in the C struct's order (oc_observation): name, length.
OBS_FIELDS = (
    ("t_s", 1),
    ("p_N", 3),
    ("v_N", 3),
    ("q_wxyz", 4),
    ("omega_B", 3),
    ("euler_rad", 3),
    ("gyro_B", 3),
    ("accel_B", 3),
    ("heading_rad", 1),
    ("battery_v", 1),
)
#: Column of each field in an observation row (slices for vectors, ints for scalars).
OBS_INDEX: dict[str, Any] = {}
_i = 0
for _name, _n in OBS_FIELDS:
    OBS_INDEX[_name] = _i if _n == 1 else slice(_i, _i + _n)
    _i += _n
assert _i == lib.OC_OBS_N
COMMANDS = {"rotors": lib.OC_COMMAND_ROTORS, "controls": lib.OC_COMMAND_CONTROLS, "pulses": lib.OC_COMMAND_PULSES}
#: A run's steps when it has no end of its own (stepping, Gymnasium): 3,000 years at 1 kHz.
UNBOUNDED_STEPS = 10**14


class Observation:
    """What the scenario's sensors give at one attitude tick (copies: keep them as long as you like).

    Attributes
    ----------
    t_s : float
        Time since the run's start.
    p_N, v_N : ndarray (3,)
        The latest position fix (NED, m and m/s), noisy as the scenario's ``[noise]`` says; taken at the
        position-loop rate.
    q_wxyz : ndarray (4,)
        Attitude, body to NED: from the measured Euler angles (paper sensors) or the flight code's estimator (IMU).
    omega_B : ndarray (3,)
        Body rates: measured (paper) or the gyro less the estimator's bias (IMU), rad/s.
    euler_rad : ndarray (3,)
        The same attitude as roll, pitch, yaw.
    gyro_B, accel_B : ndarray (3,); heading_rad : float
        ``[sensors] attitude = "imu"``: this tick's raw samples (specific force in m/s^2); zeros otherwise.
    battery_v : float
        Battery terminal voltage.
    """

    __slots__ = tuple(name for name, _ in OBS_FIELDS)
    t_s: float
    p_N: np.ndarray
    v_N: np.ndarray
    q_wxyz: np.ndarray
    omega_B: np.ndarray
    euler_rad: np.ndarray
    gyro_B: np.ndarray
    accel_B: np.ndarray
    heading_rad: float
    battery_v: float

    def __init__(self, row: np.ndarray):
        for name, _ in OBS_FIELDS:
            value = row[OBS_INDEX[name]]
            setattr(self, name, float(value) if np.ndim(value) == 0 else np.array(value))

    def __repr__(self) -> str:
        return f"Observation(t_s={self.t_s:.4f}, p_N={self.p_N}, q_wxyz={self.q_wxyz})"


def _floats(value, kind: str) -> np.ndarray:
    """``value`` as a flat float64 array, or ValueError naming the command (numpy's own errors for text, bytes, a
    dict or a complex number name nothing)."""
    try:
        return np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"a {kind} command must be numbers, got {args.short(value)}") from None


def command_row(out, fan_angles_rad, kind: str) -> np.ndarray:
    """A controller's output as the 8 doubles of a C command (OC_COMMAND_*); ValueError naming the command for
    anything else."""
    cmd = np.empty(8)
    if kind == "pulses":
        u = np.concatenate([_floats(a, kind) for a in out]) if isinstance(out, tuple) else out
        u = _floats(u, kind)
        if u.shape != (8,) or not np.all(np.isfinite(u)):
            raise ValueError(f"a pulses command is 5 ESC and 3 servo pulse widths (us, 8 numbers), got {u}")
        cmd[:] = u
        return cmd
    if kind == "controls":
        u = _floats(out, kind)
        if u.shape != (4,):
            raise ValueError(f"a controls command is U1..U4 (4 numbers), got shape {u.shape}")
        cmd[:4], cmd[4:] = u, 0.0
        return cmd
    if isinstance(out, tuple) and len(out) == 2:
        speeds, fans = (_floats(a, kind) for a in out)
    else:
        speeds, fans = _floats(out, kind), np.asarray(fan_angles_rad, dtype=float)
    if speeds.shape != (5,) or fans.shape != (3,):
        raise ValueError(
            f"a rotors command is 5 rotor speeds (rad/s) or (5 speeds, 3 fan angles), got {speeds.shape}, {fans.shape}"
        )
    cmd[:5], cmd[5:] = speeds, fans
    if not np.all(np.isfinite(cmd)):
        raise ValueError(f"the controller returned a non-finite command {cmd}")
    return cmd


def controller_callback(controller: Callable, fan_angles_rad, kind: str = "rotors"):
    """The C callback (``oc_controller_fn``) that calls ``controller(t_s, observation)`` at every attitude tick.

    Returns ``(callback, errors)``: an exception the controller raises is kept in ``errors`` and stops the run
    (the caller re-raises it)."""
    errors: list[BaseException] = []
    n = lib.OC_OBS_N

    def on_error(exc_type, exc_value, tb):
        errors.append(exc_value)
        return 1

    @ffi.callback("oc_controller_fn", onerror=on_error)
    def call(user, obs, cmd):
        row = np.frombuffer(ffi.buffer(obs, n * 8), dtype=np.float64)
        out = controller(float(row[0]), Observation(row))
        ffi.memmove(cmd, command_row(out, fan_angles_rad, kind).tobytes(), 64)
        return 0

    return call, errors


def _n_steps(duration_s, physics_hz: float) -> int:
    """Physics steps of a run of ``duration_s`` (None: :data:`UNBOUNDED_STEPS`): one or more, and no more than C's
    step counter is meant to hold."""
    if duration_s is None:
        return UNBOUNDED_STEPS
    steps = 0
    if args.is_real(duration_s):
        try:
            physics = float(duration_s) * physics_hz  # an int beyond float's range: OverflowError
        except OverflowError:
            physics = math.inf
        if math.isfinite(physics):  # 1e308 s is infinitely many steps, which round() cannot make an int
            steps = round(physics)
    if not 1 <= steps <= UNBOUNDED_STEPS:
        lo, hi = 1.0 / physics_hz, UNBOUNDED_STEPS / physics_hz
        raise ValueError(
            f"duration_s must be a finite number in [{lo:g}, {hi:g}] s (1 to {UNBOUNDED_STEPS:.0e} physics steps) "
            f"or None (no end), got {duration_s!r}"
        )
    return int(steps)


def _c_setup(vehicle, scenario, mode, command: str, duration_s):
    from .simulate import run_config
    from .wind import check_vehicle

    if not isinstance(command, str) or command not in COMMANDS:  # a list is not hashable: not even ``in`` a dict
        raise ValueError(f"command must be one of {sorted(COMMANDS)}, got {args.short(command)}")
    if mode is not None:
        check_name("mode", mode, MODES)
    v, sc = load_vehicle(vehicle), load_scenario(scenario)
    n_steps = _n_steps(duration_s, sc["rates"]["physics_hz"])
    check_vehicle(v, sc)
    if command == "pulses" and sc["actuators"]["model"] != "esc":
        raise ValueError(
            f"{sc.name}: command='pulses' needs actuators.model = \"esc\" (pulses go through the ESC model),"
            f" got {sc['actuators']['model']!r}"
        )
    fc = sc.flight_controller(v, mode=mode)
    cfg, keep = run_config(sc, 0)
    cfg.control = lib.OC_CONTROL_COMMANDS
    cfg.command_kind = COMMANDS[command]
    cfg.n_steps = n_steps
    return v, sc, fc, cfg, keep


def _check_runs_memory(n: int, what: str = "stepped runs", remedy: str = "step fewer runs (n)") -> None:
    """Refuse up front a simulator whose blocks would not fit (a block of eight runs is some 80 kB); ``what`` and
    ``remedy`` say it in the caller's terms (a vector environment's ``num_envs``)."""
    from .memory import check_memory

    n_blocks = (n + lib.OC_LANES - 1) // lib.OC_LANES
    # observations, states, failures, seeds, commands, and the allocation's check of U1..U4
    per_run = 8 * (lib.OC_OBS_N + lib.OC_NX_PLANT + 1 + 8) + ffi.sizeof("oc_alloc_result") + 16
    check_memory(f"{n:,} {what}", n_blocks * ffi.sizeof("oc_block") + n * per_run, remedy)


class BatchSimulator:
    """N vehicles flown by your commands on the SIMD core, stepped together (vector environments, batched
    controllers). Each is a run of ``scenario`` with its own seed, in blocks of eight lanes; a step is one call
    into C for all of them, threads sharing the blocks.

    Parameters
    ----------
    vehicle, scenario : name, path or object
    n : int
        Number of runs, 1 or more (as many as this machine's memory holds).
    seed : int
        Master seed, in [0, 2**64): run i's noise and turbulence seed is ``omnicopter.batch.run_seeds(seed, n)[i]``.
    mode : {"m1", "m2"}, optional
        Whose flight-code parameters (estimator, motor layer, allocation) the runs use; the scenario's by default.
    command : {"rotors", "controls", "pulses"}
        What :meth:`step` takes: rotor speeds and fan angles, U1..U4 through the M1 allocation, or ESC and servo
        pulse widths (us; needs ``actuators.model = "esc"``).
    duration_s : float or None
        Run length, one physics step or more; None (default): no end (the caller truncates).
    threads : int, optional
        Threads for :meth:`step`, 1 to ``omnicopter.batch.MAX_THREADS``; None (default): all cores.

    Raises
    ------
    ValueError
        An argument out of its range or of the wrong kind (a bool or float for ``n``, NaN for ``duration_s``, a
        list for ``command``...); the message names it and what it allows (a TypeError for a ``mode`` that is not a
        string). :class:`~omnicopter.errors.MemoryBudgetError` (a ValueError) when
        ``n`` runs would not fit in memory.
    """

    def __init__(
        self,
        vehicle: Vehicle | str,
        scenario: Scenario | str,
        n: int,
        seed: int = 0,
        mode: str | None = None,
        command: str = "rotors",
        duration_s: float | None = None,
        threads: int | None = None,
    ):
        from .batch import MAX_THREADS, run_seeds
        from .simulate import initial_state

        # C takes the run count as a long and indexes its blocks with it: checked before anything is allocated
        self.n = args.integer("n", n, 1, None)
        _check_runs_memory(self.n)
        seed = args.seed("seed", seed)
        # 0 is C's "all cores", given here as None
        self.threads = args.optional_integer("threads", threads, 1, MAX_THREADS, "all cores") or 0
        self.vehicle, self.scenario, self.fc, self._cfg, self._keep = _c_setup(
            vehicle, scenario, mode, command, duration_s
        )
        self.command = command
        self.attitude_every = int(self._cfg.attitude_every)
        self.dt_s = float(self._cfg.dt_s) * self.attitude_every
        self.x0 = initial_state(self.vehicle, self.scenario)
        self.fan_angles_rad = np.array(list(self._cfg.fan_angle_cmd_rad))
        self._n_blocks = (self.n + lib.OC_LANES - 1) // lib.OC_LANES
        self._blocks = ffi.new("oc_block[]", self._n_blocks)
        self._seeds = run_seeds(seed, self.n)
        self._obs = np.zeros((self.n, lib.OC_OBS_N))
        self._x = np.zeros((self.n, lib.OC_NX_PLANT))
        self._failure = np.zeros(self.n, dtype=np.int32)
        self._alloc_out: Any = None  # command="controls": the allocation's check (_check_allocation), made at first use
        self._alloc_U = np.empty((0, 4), dtype=np.float32)
        self.reset()

    def _initial_states(self, x0, m: int) -> np.ndarray:
        """(m, 21) initial plant states from ``x0`` (None: the scenario's; one state for all, or one per run),
        finite with unit quaternions, as the batches' initial_states."""
        if x0 is None:
            return np.ascontiguousarray(np.broadcast_to(self.x0, (m, lib.OC_NX_PLANT)))
        nx = lib.OC_NX_PLANT
        shape = args.shape("x0", x0)
        if shape not in ((nx,), (m, nx)):
            raise ValueError(f"x0 must be one plant state ({nx},) or one per run ({m}, {nx}), got shape {shape}")
        x = args.finite_array("x0", x0, shape)
        x = np.ascontiguousarray(np.broadcast_to(x, (m, nx)))
        if np.any(np.abs(np.linalg.norm(x[:, 6:10], axis=1) - 1.0) > 1e-9):
            raise ValueError("x0: elements 6..9 must be a unit quaternion (w, x, y, z)")
        return x

    def reset(self, seeds=None, x0=None) -> np.ndarray:
        """Every run from its start; returns the observations (n, OC_OBS_N rows; :data:`OBS_INDEX` names the
        columns).

        Parameters
        ----------
        seeds : array of n ints, optional
            The runs' noise and turbulence seeds, each in [0, 2**64) (default: those they had).
        x0 : array (21,) or (n, 21), optional
            Initial plant states (finite, unit quaternions); default the scenario's.

        Raises
        ------
        ValueError
            Seeds that are not n integers in [0, 2**64) (floats are refused, never truncated), or an ``x0`` of
            another shape, not finite, or without a unit quaternion.
        """
        if seeds is not None:
            self._seeds = args.seeds("seeds", seeds, self.n)
        x0 = self._initial_states(x0, self.n)
        cfg = self._cfg  # oc_block_add copies it, seed included
        for j in range(self._n_blocks):
            blk = self._blocks + j
            lib.oc_block_init(blk)
            for i in range(j * lib.OC_LANES, min(self.n, (j + 1) * lib.OC_LANES)):
                cfg.seed = int(self._seeds[i])
                lane = lib.oc_block_add(
                    blk,
                    self.vehicle.c_params,
                    self.vehicle.c_cache,
                    self.fc.c_params,
                    self.fc.c_cache,
                    cfg,
                    ffi.from_buffer("double[]", x0[i]),
                )
                if lane < 0:  # cannot happen: every run shares cfg's timing
                    raise RuntimeError("oc_block_add refused a run")
            lib.oc_block_sense(blk)
        return self.observe()

    def reset_runs(self, index, seeds, x0=None) -> None:
        """Runs ``index`` from their start again with ``seeds`` (``x0``: their initial states), the others going
        on: Gymnasium's per-environment reset. The block's clock goes on (the periodic disturbance's phase with
        it); each run's time, gusts, estimator and failure checks start anew.

        Parameters
        ----------
        index : array of ints
            Which runs: distinct integers in [0, n - 1].
        seeds : array of ints
            One seed per run of ``index``, each in [0, 2**64).
        x0 : array (21,) or (len(index), 21), optional
            Their initial plant states; default the scenario's.

        Raises
        ------
        ValueError
            An index out of [0, n - 1] or repeated, seeds not one integer in [0, 2**64) per index, or a bad ``x0``
            (see :meth:`reset`). Nothing is reset then.
        """
        index = args.indices("index", index, self.n)
        seeds = args.seeds("seeds", seeds, len(index))
        x0 = self._initial_states(x0, len(index))
        for k, i in enumerate(index):
            self._seeds[i] = seeds[k]
            status = lib.oc_block_reset_lane(
                self._blocks + int(i) // lib.OC_LANES,
                int(i) % lib.OC_LANES,
                ffi.from_buffer("double[]", x0[k]),
                int(seeds[k]),
            )
            if status != 0:  # cannot happen past the checks above; C refuses rather than write out of bounds
                raise ValueError(f"index: run {i} is not one of the {self.n} runs")

    def _commands(self, commands) -> np.ndarray:
        """The n x 8 C commands of :meth:`step`'s ``commands``: finite, and within float32's range (the flight code
        takes them in single precision, where a larger number is infinity)."""
        want = {"rotors": (5, 8), "controls": (4,), "pulses": (8,)}[self.command]
        shape = args.shape("commands", commands)
        shape = (1, *shape) if len(shape) == 1 else shape
        if len(shape) != 2 or shape[0] != self.n or shape[1] not in want:
            raise ValueError(f"commands must have shape ({self.n}, {' or '.join(map(str, want))}), got {shape}")
        c = args.finite_array("commands", np.reshape(commands, shape), shape, float32=True)
        full = np.empty((self.n, 8))
        if c.shape[1] == 5:
            full[:, :5], full[:, 5:] = c, self.fan_angles_rad
        elif c.shape[1] == 4:
            self._check_allocation(c)
            full[:, :4], full[:, 4:] = c, 0.0
        else:
            full[:] = c
        return full

    def _check_allocation(self, U: np.ndarray) -> None:
        """Refuse controls U1..U4 the float32 M1 allocation overflows on (a number within float32's range can
        still overflow in its arithmetic: U4 = 3e38), as :func:`omnicopter.controllers.allocate` refuses them: the
        same C allocation the runs make (one call for all n), before any run is given NaN rotor speeds."""
        if self._alloc_out is None:
            self._alloc_out = ffi.new("oc_alloc_result[]", self.n)
            self._alloc_U = np.empty((self.n, 4), dtype=np.float32)
        self._alloc_U[:] = U  # within float32's range (checked): the cast C makes
        lib.oc_alloc_solve_many(
            ffi.addressof(self.fc.c_params, "fc", "alloc"),
            ffi.addressof(self.fc.c_cache, "fc", "alloc"),
            self.n,
            ffi.cast("oc_real (*)[4]", ffi.from_buffer(self._alloc_U)),
            self._alloc_out,
        )
        speeds = np.frombuffer(ffi.buffer(self._alloc_out), dtype=np.float32).reshape(self.n, -1)[:, :5]
        bad = ~np.all(np.isfinite(speeds), axis=1)
        if bad.any():
            i = int(np.argmax(bad))
            raise ValueError(
                f"commands: run {i}'s U1..U4 = {U[i].tolist()} overflow the float32 M1 allocation (its rotor speeds "
                "would be NaN); controls well within float32's range (e.g. |U| <= 1e30) are allocated, saturated "
                "where beyond the actuators"
            )

    def step(self, commands, ticks: int = 1, observe: bool = True) -> np.ndarray | None:
        """Apply ``commands`` for ``ticks`` attitude periods (the same command at each tick, as a slower controller
        would hold it); returns the observations of the tick after.

        Parameters
        ----------
        commands : array
            n x 8 rotor speeds and fan angles, n x 5 rotor speeds with the fans at the scenario's angle, with
            ``command="controls"`` n x 4 U1..U4, with ``command="pulses"`` n x 8 ESC and servo pulse widths in us;
            finite, within float32's range.
        ticks : int
            Attitude periods, 0 or more (0: the commands are set, time does not advance).
        observe : bool
            False: return nothing (call :meth:`observe` when the observations are wanted).

        Raises
        ------
        ValueError
            Commands of another shape, not finite or beyond float32 (or, with ``command="controls"``, U1..U4 so
            large that the float32 M1 allocation overflows on them, as :func:`omnicopter.controllers.allocate`
            refuses them), ``ticks`` not an integer in its range, or ``observe`` not a bool.
        """
        full = self._commands(commands)
        ticks = args.integer("ticks", ticks, 0, UNBOUNDED_STEPS // self.attitude_every)
        observe = args.flag("observe", observe)
        status = lib.oc_blocks_step(
            self._blocks,
            self._n_blocks,
            self.n,
            ffi.from_buffer("double[]", full),
            self.attitude_every * ticks,
            self.threads,
        )
        if status != 0:  # cannot happen past the checks above
            raise ValueError(f"oc_blocks_step refused {self.n} runs of {ticks} ticks")
        return self.observe() if observe else None

    def observe(self) -> np.ndarray:
        """The last observations (n x OC_OBS_N), and with them :attr:`state` and :attr:`failure`."""
        status = lib.oc_blocks_observe(
            self._blocks,
            self.n,
            ffi.from_buffer("double[]", self._obs),
            ffi.from_buffer("double[]", self._x),
            ffi.from_buffer("int[]", self._failure),
        )
        if status != 0:  # cannot happen: n runs fill the blocks
            raise ValueError(f"oc_blocks_observe refused {self.n} runs")
        return self._obs.copy()

    @property
    def state(self) -> np.ndarray:
        """True plant states (n x 21: position, velocity, quaternion, rates, rotor speeds, fan angles); a stopped run
        keeps the state at which it stopped."""
        return self._x.copy()

    @property
    def failure(self) -> np.ndarray:
        """Each run's failure code (0: none; see :data:`omnicopter.simulate.FAILURES`): a stopped run stays
        stopped until it is reset."""
        return self._failure.copy()


class Simulator:
    """One vehicle flown by your commands, stepped one attitude period at a time.

    ``sim = Simulator("stevens2012", "hover", seed=1)``; ``obs = sim.reset()``; ``obs = sim.step(speeds)``
    (five rotor speeds, or (speeds, fan angles), or U1..U4 with ``command="controls"``). :attr:`state` is the true
    plant state, :attr:`t` the time, :attr:`failure` the failure check that stopped the run (or None). The
    same C code as :class:`BatchSimulator` with one run, and as every scenario run.

    Parameters
    ----------
    vehicle, scenario : name, path or object
    seed : int
        Noise and turbulence seed, in [0, 2**64).
    mode, command, duration_s
        As :class:`BatchSimulator`'s.

    Raises
    ------
    ValueError
        As :class:`BatchSimulator`, and for a seed that is not an integer in [0, 2**64).
    """

    def __init__(
        self,
        vehicle: Vehicle | str,
        scenario: Scenario | str,
        seed: int = 0,
        mode: str | None = None,
        command: str = "rotors",
        duration_s: float | None = None,
    ):
        self.seed = args.seed("seed", seed)
        self._batch = BatchSimulator(vehicle, scenario, 1, 0, mode, command, duration_s, threads=1)
        self.reset()

    def reset(self, seed: int | None = None) -> Observation:
        """Back to the scenario's start (with a new noise and turbulence seed, in [0, 2**64), if given)."""
        if seed is not None:
            self.seed = args.seed("seed", seed)
        return Observation(self._batch.reset(seeds=[self.seed])[0])

    def step(self, command, ticks: int = 1) -> Observation:
        """Apply ``command`` for ``ticks`` attitude periods (1 by default, 0 or more); the next tick's observation.

        Raises
        ------
        ValueError
            A command of the wrong length, not numbers, not finite or beyond float32 (or controls the allocation
            overflows on, as :meth:`BatchSimulator.step`); ``ticks`` not an integer >= 0.
        """
        out = command_row(command, self._batch.fan_angles_rad, self._batch.command)
        c = out[:4] if self._batch.command == "controls" else out
        self._batch.step(c[None, :], ticks)
        return self.observation

    @property
    def observation(self) -> Observation:
        return Observation(self._batch._obs[0])

    @property
    def state(self) -> np.ndarray:
        return self._batch.state[0]

    @property
    def t(self) -> float:
        return float(self._batch._obs[0, OBS_INDEX["t_s"]])

    @property
    def dt_s(self) -> float:
        """The attitude-loop period: what one :meth:`step` advances."""
        return self._batch.dt_s

    @property
    def failure(self) -> dict | None:
        from .simulate import FAILURES

        code = int(self._batch.failure[0])
        return None if code == 0 else {"check": FAILURES[code][0], "meaning": FAILURES[code][2]}


__all__ = ["Observation", "Simulator", "BatchSimulator", "OBS_FIELDS", "OBS_INDEX", "controller_callback"]
