"""Closed-loop simulation: a scenario flown by a flight controller on a vehicle, in the C core.

:func:`simulate` samples the scenario's reference at the position-loop rate, fills the C run
configuration (noise, disturbances, rates, seed) and flies it as a block of one lane
(``oc_block_advance``, core/sim/oc_block.h); Python does no per-step work. The result is a
:class:`~omnicopter.results.SimResult`.
"""

from __future__ import annotations

import importlib
import math
from collections.abc import Callable

import numpy as np

from . import _arguments as args
from . import _core, model
from ._core import ffi
from .design import Gains
from .memory import check_memory
from .params import Vehicle, load_vehicle
from .progress import Progress
from .results import SimResult
from .scenario import Scenario, load_scenario
from .wind import c_wind_params, check_vehicle


def _core_fc64():
    return importlib.import_module("omnicopter._core_fc64")


#: Builds of the core by the flight code's number type.
CORES = {"float32": lambda: _core, "float64": _core_fc64}

#: Simulated seconds per call into C: fine enough for a live progress bar, coarse enough to cost nothing.
CHUNK_S = 2.0


def _steps(scenario: Scenario) -> dict[str, int]:
    r = scenario["rates"]
    return {
        "n_steps": int(round(scenario.duration_s * r["physics_hz"])),
        "attitude_every": int(round(r["physics_hz"] / r["attitude_hz"])),
        "position_every": int(round(r["physics_hz"] / r["position_hz"])),
        "log_every": int(round(r["physics_hz"] / r["log_hz"])),
    }


def initial_state(vehicle: Vehicle, scenario: Scenario) -> np.ndarray:
    """The 21-element simulator state at t = 0."""
    ini = scenario["initial"]
    body = model.body_state(
        ini["position_m"], ini["velocity_m_s"], np.radians(ini["euler_deg"]), np.radians(ini["rates_deg_s"])
    )
    rotors = model.hover_rotor_speeds(vehicle) if ini["rotors"] == "hover" else np.zeros(5)
    fan = math.radians(scenario["controller"]["fan_angle_deg"])
    return np.concatenate([body, rotors, [fan] * 3])


def _disturbance(scenario: Scenario, ffi=ffi):
    d = scenario["disturbance"]
    c = ffi.new("oc_disturbance *")
    amp = [[a * k for a in d["force_amplitude_n"]] for k in d["force_axes"]] + [list(d["torque_amplitude_nm"])] * 3
    om = [list(d["force_omega_rad_s"])] * 3 + [list(d["torque_omega_rad_s"])] * 3
    c.amplitude = amp
    c.omega_rad_s = om
    c.phase_rad = [[0.0, 0.0]] * 6
    return c


#: Bytes the reference's sampling takes a position tick, at its peak: the 16 doubles of a row (position, velocity,
#: acceleration, jerk, yaw, its sines) and as many again in the sampling's temporaries (times, segment indices, powers).
REFERENCE_BYTES_PER_ROW = 2 * 16 * 8


def run_config(scenario: Scenario, seed: int, noise: bool | None = None, disturbance: bool | None = None, core=_core):
    """The C ``oc_run_config`` for a scenario, with the buffers it points to (keep them alive together).

    Returns ``(cfg, keepalive)``.

    Raises
    ------
    ValueError
        ``seed`` not an integer in [0, 2**64), or ``noise`` / ``disturbance`` neither a bool nor None.
    """
    seed = args.seed("seed", seed)
    noise = args.flag("noise", noise, optional=True)
    disturbance = args.flag("disturbance", disturbance, optional=True)
    s = _steps(scenario)
    dt = 1.0 / scenario["rates"]["physics_hz"]
    n_ref = s["n_steps"] // s["position_every"] + 1
    # the reference at every position tick: its rows and the sampling's temporaries (times, the spline's terms)
    check_memory(
        f"the reference sampled at {n_ref:,} position ticks",
        n_ref * REFERENCE_BYTES_PER_ROW,
        "lower rates.position_hz or duration_s",
    )
    ref_rows = scenario.reference().sample(np.arange(n_ref) * s["position_every"] * dt).rows()
    ffi, lib = core.ffi, core.lib
    cfg = ffi.new("oc_run_config *")
    cfg.dt_s = dt
    for k, v in s.items():
        setattr(cfg, k, v)
    nz = scenario["noise"]
    noise_on = nz["enabled"] if noise is None else noise
    cfg.noise_std_pos_m = math.sqrt(nz["position_variance_m2"]) if noise_on else 0.0
    cfg.noise_std_vel_m_s = math.sqrt(nz["velocity_variance_m2_s2"]) if noise_on else 0.0
    cfg.noise_std_att_rad = math.sqrt(nz["attitude_variance_rad2"]) if noise_on else 0.0
    cfg.noise_std_rate_rad_s = math.sqrt(nz["rate_variance_rad2_s2"]) if noise_on else 0.0
    cfg.seed = seed
    cfg.fan_angle_cmd_rad = [math.radians(scenario["controller"]["fan_angle_deg"])] * 3
    disarm = scenario["reference"]["disarm_at_s"]
    cfg.disarm_step = int(round(disarm / dt)) if disarm >= 0 else -1
    cfg.actuators = {"lag": lib.OC_ACTUATORS_LAG, "ideal": lib.OC_ACTUATORS_IDEAL, "esc": lib.OC_ACTUATORS_ESC}[
        scenario["actuators"]["model"]
    ]
    cfg.sensors = {"paper": lib.OC_SENSORS_PAPER, "imu": lib.OC_SENSORS_IMU}[scenario["sensors"]["attitude"]]
    dist_on = scenario["disturbance"]["enabled"] if disturbance is None else disturbance
    dist = _disturbance(scenario, ffi) if dist_on else ffi.NULL
    cfg.disturbance = dist
    wind = c_wind_params(scenario, core)
    cfg.wind = wind
    # the flight code's laws; omnicopter.stepping switches to external control
    cfg.control = lib.OC_CONTROL_FLIGHT_CODE
    cfg.command_kind = lib.OC_COMMAND_ROTORS
    cfg.controller = ffi.NULL
    cfg.controller_user = ffi.NULL
    cfg.reference = ffi.from_buffer("double[]", ref_rows)
    cfg.n_reference = n_ref
    cfg.flipped_limit_s = scenario["checks"]["flipped_s"]
    cfg.stuck_limit_s = scenario["checks"]["stuck_s"]
    cfg.position_limit_m = scenario["checks"]["position_error_m"]
    cfg.start_disarmed = int(not scenario["initial"]["armed"])
    cfg.arm_at_s = scenario["initial"]["arm_at_s"]
    faults = scenario["faults"]
    cfg.imu_fault = 0 if faults["imu_at_s"] < 0 else IMU_FAULTS[faults["imu_kind"]]
    cfg.imu_fault_at_s = max(faults["imu_at_s"], 0.0)
    return cfg, (dist, ref_rows, wind)


def simulate(
    vehicle: Vehicle | str,
    scenario: Scenario | str,
    controller: str | Callable | None = None,
    seed: int = 0,
    gains: Gains | None = None,
    noise: bool | None = None,
    disturbance: bool | None = None,
    actuators: str | None = None,
    progress: bool = False,
    record_ticks: int = 0,
    precision: str = "float32",
    mode: str | None = None,
    **gain_overrides,
) -> SimResult:
    """Fly ``scenario`` with ``vehicle`` and return the logged result.

    Parameters
    ----------
    vehicle, scenario : name, path or object
        A built-in name (``omnicopter vehicles``, ``omnicopter scenarios``), a TOML file, or a
        :class:`~omnicopter.params.Vehicle` / :class:`~omnicopter.scenario.Scenario`.
    controller : {"pd", "lyapunov", "lqr", "geometric", "quaternion"} or callable, optional
        The attitude law (every name of :data:`omnicopter.laws.LAWS`; docs/controllers.md); by default the
        scenario's ``controller.law``:

        - ``"pd"``: the paper's PD law on Euler angles, eq. (7);
        - ``"lyapunov"``: the paper's Lyapunov-based law, eq. (14);
        - ``"lqr"``: the paper's LQR state feedback, eq. (15), gains K_c of section IV-C;
        - ``"geometric"``: the geometric controller on SO(3) (Lee, Leok, McClamroch 2010);
        - ``"quaternion"``: the quaternion-error law most flight stacks use.

        Or your own controller, a
        ``Callable[[float, omnicopter.stepping.Observation], ArrayLike | tuple[ArrayLike, ArrayLike]]``:
        ``controller(t_s, observation)`` is called at every attitude tick with the time (s) and what the
        scenario's sensors give (:class:`~omnicopter.stepping.Observation`) and returns five rotor speeds (rad/s)
        or a pair (five rotor speeds, three fan angles in rad); an object with ``reset()`` is reset first. The
        actuator models, log and metrics are the same as the laws'; an exception it raises stops the run and is
        raised again here.
    seed : int
        Seed of the measurement-noise generator, in [0, 2**64); the same seed gives byte-identical logs.
    gains : Gains, optional
        All gains; by default the paper's LQR design mapped onto the chosen law
        (:func:`omnicopter.design.equivalent_gains`), then the scenario's overrides, then ``gain_overrides``.
    noise, disturbance : bool, optional
        Force measurement noise or the disturbances on or off (default: as the scenario says).
    actuators : {"ideal", "lag", "esc"}, optional
        Override the scenario's ``[actuators] model`` (docs/model.md):

        - ``"ideal"``: rotors and fans follow their commands at once, as in the paper's simulations;
        - ``"lag"``: first-order motor lags and the vehicle file's servo model;
        - ``"esc"``: the flight code's pulse widths through the ESC and battery model, then the lags.
    progress : bool
        Show a progress bar on standard error when the run takes longer than a second.
    record_ticks : int
        IMU mode: keep the flight code's inputs and outputs of its first ``record_ticks`` attitude ticks (0 or
        more; 0: none) in ``result.flight_record`` (a cffi array of ``oc_flight_record``), for replay on the
        firmware targets.
    mode : {"m1", "m2"}, optional
        M1 (fixed fans, the paper) or M2 (tilting fans); by default the scenario's ``controller.mode``.
    precision : {"float32", "float64"}
        The flight code's number type: float32 as on the vehicle (default), or the same sources built in double
        (``omnicopter._core_fc64``) to measure what single precision costs. The plant is double either way.
    **gain_overrides
        Fields of :class:`~omnicopter.design.Gains` (e.g. ``pos_kp=[1, 1, 2]``), applied after the scenario's
        overrides.

    Returns
    -------
    SimResult
        The log (:data:`omnicopter.results.COLUMNS`), the metadata (``failure``: the check that stopped the run or
        None; ``events``: arming, the failsafe, touchdowns, the disarm, an empty battery, the failure check, in time
        order: :func:`omnicopter.results.events`) and the metrics.

    Raises
    ------
    ValueError
        An option out of its range or of the wrong kind: ``seed`` not an integer in [0, 2**64) (a float is never
        truncated), ``noise``, ``disturbance`` or ``progress`` not a bool (``noise="no"`` is refused, not taken as
        on), ``record_ticks`` not an integer >= 0, an unknown ``precision``; the message names the argument and what
        it allows. :class:`~omnicopter.errors.InputFileError` (a ValueError) for a bad gain override, as the same
        value in a scenario file; :class:`~omnicopter.errors.MemoryBudgetError` when the log or the flight record
        would not fit in memory.
    TypeError
        ``gains`` that is not a :class:`~omnicopter.design.Gains`.
    """
    # the options first: none of them costs the loading of the files
    seed = args.seed("seed", seed)
    args.flag("noise", noise, optional=True)
    args.flag("disturbance", disturbance, optional=True)
    progress = args.flag("progress", progress)
    record_ticks = args.integer("record_ticks", record_ticks, 0, None)
    if not isinstance(precision, str) or precision not in CORES:  # a list is not hashable: not even ``in`` a dict
        raise ValueError(f"precision must be one of {sorted(CORES)}, got {precision!r:.60}")
    v = load_vehicle(vehicle)
    sc = load_scenario(scenario)
    if actuators is not None:
        sc = sc.replace(actuators={"model": actuators})
    if controller is not None and not callable(controller) and not isinstance(controller, str):
        raise TypeError(
            f"controller must be a law's name, a callable fn(t_s, obs) or None (the scenario's law), got "
            f"{type(controller).__name__} {controller!r:.60}"
        )
    external = controller if callable(controller) else None
    law: str = controller if isinstance(controller, str) else sc.controller_law
    check_vehicle(v, sc)
    fc = sc.flight_controller(v, law, gains, mode=mode, **gain_overrides)
    core = CORES[precision]()
    ffi, lib = core.ffi, core.lib
    cfg, keep = run_config(sc, seed, noise, disturbance, core)
    x = initial_state(v, sc)
    errors: list[BaseException] = []
    if external is not None:
        if precision != "float32":
            raise ValueError("a Python controller flies with the float32 core")
        from .stepping import controller_callback

        if hasattr(external, "reset"):
            external.reset()
        callback, errors = controller_callback(external, list(cfg.fan_angle_cmd_rad))
        keep = (*keep, callback)
        cfg.control = lib.OC_CONTROL_CALLBACK
        cfg.controller = callback
    rows_needed = cfg.n_steps // cfg.log_every + 1
    # the C log, its columns in the result, and the CSV's matrix: three copies at the peak
    check_memory(
        f"a log of {rows_needed:,} rows ({sc.duration_s:g} s at {sc['rates']['log_hz']:g} Hz)",
        3.0 * rows_needed * lib.OC_LOG_NCOL * 8,
        "lower rates.log_hz or duration_s",
    )
    log = np.zeros((rows_needed, lib.OC_LOG_NCOL))
    # A single run is a block of one lane: the same SIMD plant step and flight code as every batch.
    blk = ffi.new("oc_block *")
    lib.oc_block_init(blk)
    if (
        lib.oc_block_add(
            blk,
            v.c_params_in(core),
            v.c_cache_in(core),
            fc.c_params_in(core),
            fc.c_cache_in(core),
            cfg,
            ffi.from_buffer("double[]", x),
        )
        != 0
    ):
        raise RuntimeError("oc_block_add refused the run")  # cannot happen for a block's first lane
    st = blk.st[0]
    if record_ticks:
        if sc["sensors"]["attitude"] != "imu":
            raise ValueError('record_ticks needs a scenario with [sensors] attitude = "imu"')
        check_memory(
            f"a flight record of {record_ticks:,} ticks",
            record_ticks * ffi.sizeof("oc_flight_record"),
            "lower record_ticks",
        )
    record = ffi.new("oc_flight_record[]", record_ticks) if record_ticks else ffi.NULL
    if record_ticks:
        st.record, st.record_capacity = record, record_ticks
    logs = ffi.new("double *[]", lib.OC_LANES)
    logs[0] = ffi.from_buffer("double[]", log)
    rows = ffi.new("long[]", lib.OC_LANES)
    chunk = max(1, int(round(CHUNK_S / cfg.dt_s)))
    with Progress(cfg.n_steps, f"{sc.name} ({law})", enabled=progress) as bar:
        while st.k < cfg.n_steps and not st.summary.diverged:
            lib.oc_block_advance(blk, chunk, logs, rows)
            bar.update(st.k)
    if errors:
        raise errors[0]
    lib.oc_block_state(blk, 0, ffi.from_buffer("double[]", x))
    rows = int(rows[0])
    metrics = ffi.new("oc_run_metrics *")
    lib.oc_block_metrics(ffi.addressof(blk.cfg[0]), ffi.addressof(blk.st[0]), metrics)
    flags = {"noise": bool(cfg.noise_std_pos_m or cfg.noise_std_att_rad), "disturbance": keep[0] != ffi.NULL}
    # wind is recorded in the scenario (run.json) and in the log's wind columns
    result = SimResult.from_log(
        log[:rows],
        vehicle=v,
        scenario=sc,
        controller=fc,
        seed=seed,
        **flags,
        metrics=metrics_dict(metrics[0]),
        precision=precision,
        failure=failure_dict(metrics[0]),
    )
    if external is not None:
        result.metadata["controller"] = "python: " + getattr(external, "__name__", type(external).__name__)
    if record_ticks:
        result.flight_record = record  # cffi array; the first flight_record_count entries are filled
        result.flight_record_count = int(st.record_count)
        result.controller = fc
    return result


#: Metric names, in the order of the C struct oc_run_metrics.
METRIC_NAMES = (
    "final_error_m",
    "rms_tracking_error_m",
    "max_tracking_error_m",
    "peak_roll_deg",
    "peak_pitch_deg",
    "thrust_impulse_n_s",
    "rms_U2_n",
    "rms_U3_n",
    "rms_U4_nm",
    "saturation_time_s",
    "settling_time_s",
    "overshoot_percent",
    "settling_band_m",
    "mean_power_w",
    "battery_empty_s",
)


#: Injected IMU faults ([faults] imu_kind) by their C codes (core/sim/oc_block.h OC_IMU_FAULT_*).
IMU_FAULTS = {
    "read": _core.lib.OC_IMU_FAULT_READ,
    "stuck": _core.lib.OC_IMU_FAULT_STUCK,
    "range": _core.lib.OC_IMU_FAULT_RANGE,
}
#: The failure checks by their C codes (core/sim/oc_block.h OC_FAIL_*): name, what the value is, what fired. Each
#: fires on divergence, not on a bad moment: a vehicle upside down, saturated or far off while it turns back,
#: brakes or closes in flies on (docs/model.md, "Failures").
FAILURES = {
    1: ("non_finite", "z (m)", "the state became non-finite or |z| >= 1e6 m"),
    2: (
        "position_error",
        "tracking error (m)",
        "tracking error beyond checks.position_error_m (default max(20 m, 5 x the reference's extent)) for 1 s and "
        "still growing, neither turned back nor braking (or beyond 10 times that limit)",
    ),
    3: (
        "attitude",
        "tilt (deg)",
        "tilted 90 deg or more for checks.flipped_s on end (default 1 s) and not turning back upright",
    ),
    4: (
        "ground_strike",
        "downward speed (m/s)",
        "hit the ground faster than 2 m/s, or descending so fast that even full thrust would meet it at 4 m/s or more",
    ),
    5: (
        "stuck_saturated",
        "tracking error (m)",
        "0.5 m or more from the reference, saturated (thrust or attitude) or on the ground and still (slower than "
        "1 m/s, no closer) checks.stuck_s on end (default 2 s), or saturated or on the ground most of the time",
    ),
    6: ("controller", "its return value", "the external controller raised an error or asked to stop"),
    7: (
        "battery_depleted",
        "terminal voltage (V)",
        "the battery cannot give the power the rotors draw (near its full discharge) while they are driven by speed "
        "commands (actuators lag or ideal; with ESCs the rotors slow with its voltage instead)",
    ),
}


def failure_dict(m) -> dict | None:
    """The first failure check that stopped a run (``oc_run_metrics``), or None."""
    if not m.failure:
        return None
    name, variable, meaning = FAILURES[int(m.failure)]
    return {
        "check": name,
        "t_s": float(m.failure_t_s),
        "variable": variable,
        "value": float(m.failure_value),
        "meaning": meaning,
    }


def metrics_dict(m) -> dict:
    """The C metrics of one run as a dict (``diverged`` as bool; NaN where a metric does not apply)."""
    out = {name: float(getattr(m, name)) for name in METRIC_NAMES}
    out["diverged"] = bool(m.diverged)
    return out
