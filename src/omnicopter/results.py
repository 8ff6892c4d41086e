"""Simulation results: named time series, units, run metadata and metrics; CSV, Parquet and JSON output.

Files are written under temporary names and renamed into place, so an interrupted or failed write leaves
no half-written file.
"""

from __future__ import annotations

import json
import os
import platform
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ._core import lib
from .memory import check_memory, memory_budget
from .readers import (
    TEXT,
    describe_value,
    json_table,
    one_line,
    read_csv,
    read_json,
    read_number,
    read_numbers,
    read_parquet,
    require_finite,
)

_L = lib


def _cols(prefix_names, start):
    return {name: start + i for i, name in enumerate(prefix_names)}


#: Column name -> (index in the C log row, unit).
COLUMNS: dict[str, tuple[int, str]] = {}
for _names, _start, _unit in (
    (["t"], _L.OC_LOG_T, "s"),
    (["x", "y", "z"], _L.OC_LOG_POS, "m"),
    (["vx", "vy", "vz"], _L.OC_LOG_VEL, "m/s"),
    (["roll", "pitch", "yaw"], _L.OC_LOG_EULER, "rad"),
    (["p", "q", "r"], _L.OC_LOG_RATE, "rad/s"),
    (["x_ref", "y_ref", "z_ref"], _L.OC_LOG_REF_POS, "m"),
    (["vx_ref", "vy_ref", "vz_ref"], _L.OC_LOG_REF_VEL, "m/s"),
    (["yaw_ref"], _L.OC_LOG_REF_YAW, "rad"),
    (["roll_des", "pitch_des", "yaw_des"], _L.OC_LOG_EULER_DES, "rad"),
    (["U1", "U2", "U3"], _L.OC_LOG_U, "N"),
    (["U4"], _L.OC_LOG_U + 3, "N m"),
    (["U1_achieved", "U2_achieved", "U3_achieved"], _L.OC_LOG_U_ACHIEVED, "N"),
    (["U4_achieved"], _L.OC_LOG_U_ACHIEVED + 3, "N m"),
    ([f"omega{i}" for i in range(1, 6)], _L.OC_LOG_ROTOR, "rad/s"),
    ([f"omega{i}_cmd" for i in range(1, 6)], _L.OC_LOG_ROTOR_CMD, "rad/s"),
    (["alpha", "beta", "gamma"], _L.OC_LOG_FAN, "rad"),
    (["saturation"], _L.OC_LOG_SAT, "flags (1 thrust, 2 attitude, 4 clipped, 8 lateral)"),
    (["qw", "qx", "qy", "qz"], _L.OC_LOG_QUAT, "1"),
    (["roll_used", "pitch_used", "yaw_used"], _L.OC_LOG_EULER_USED, "rad (the attitude the controller used)"),
    (["battery_v"], _L.OC_LOG_BATTERY_V, "V"),
    ([f"pwm{i}" for i in range(1, 6)], _L.OC_LOG_PWM, "us"),
    (["alpha_cmd", "beta_cmd", "gamma_cmd"], _L.OC_LOG_FAN_CMD, "rad (fan angles commanded)"),
    (["servo3", "servo4", "servo5"], _L.OC_LOG_SERVO, "us (tilt servo pulses)"),
    (["f_lat_x", "f_lat_y"], _L.OC_LOG_F_LAT, "N (M2: lateral body force asked of the fans)"),
    (["lateral_scale"], _L.OC_LOG_LATERAL_SCALE, "1 (M2: the share of it the allocation gave)"),
    (["battery_a"], _L.OC_LOG_BATTERY_A, "A"),
    (["wind_n", "wind_e", "wind_d"], _L.OC_LOG_WIND, "m/s (air velocity at the vehicle, NED)"),
    (["aero_fx", "aero_fy", "aero_fz"], _L.OC_LOG_AERO_F, "N (aerodynamic drag, body axes)"),
    (["flight_state"], _L.OC_LOG_FLIGHT_STATE, "the supervisor's state: 0 disarmed, 1 armed, 2 failsafe"),
    (["failsafe_cause"], _L.OC_LOG_FAILSAFE_CAUSE, "last failsafe cause: 0 none, 1 IMU read, 2 range, 3 stuck"),
):
    for _n, _i in _cols(_names, _start).items():
        COLUMNS[_n] = (_i, _unit)
assert len(COLUMNS) == _L.OC_LOG_NCOL

#: Columns that hold the flight code's numbers (``oc_real``: float32 as flown, float64 in the precision-test
#: build): written with 9 significant digits, which round-trip every float32, and stored as float32.
FLIGHT_CODE_COLUMNS = frozenset(
    ["roll_des", "pitch_des", "yaw_des", "roll_used", "pitch_used", "yaw_used"]
    + [f"U{i}" for i in range(1, 5)]
    + [f"U{i}_achieved" for i in range(1, 5)]
    + ["alpha_cmd", "beta_cmd", "gamma_cmd", "f_lat_x", "f_lat_y", "lateral_scale"]
)
#: Integer columns and their types: saturation flags, pulse widths (whole microseconds, as the timers hold them).
INTEGER_COLUMNS = {
    "saturation": np.int32,
    **{f"pwm{i}": np.uint16 for i in range(1, 6)},
    **{f"servo{i}": np.uint16 for i in range(3, 6)},
}


def column_dtype(name: str, precision: str = "float32") -> np.dtype:
    """The type a log column is held and stored in (``precision``: the flight code's number type)."""
    if name in INTEGER_COLUMNS:
        return np.dtype(INTEGER_COLUMNS[name])
    if name in FLIGHT_CODE_COLUMNS and precision == "float32":
        return np.dtype(np.float32)
    return np.dtype(np.float64)


#: Why the supervisor entered its failsafe (the log's ``failsafe_cause``, core/fc/oc_supervisor.h OC_CAUSE_*): the
#: cause's name in ``run.json`` and what it means.
FAILSAFE_CAUSES = {
    _L.OC_CAUSE_IMU_READ: ("imu_read", "the IMU could not be read"),
    _L.OC_CAUSE_IMU_RANGE: ("imu_range", "an IMU sample at or beyond the sensor's full scale, or not a number"),
    _L.OC_CAUSE_IMU_STUCK: ("imu_stuck", "the IMU's samples stuck, unchanged"),
}
#: Height above the ground (m) a vehicle must have flown since its last ground contact for the next one to be a
#: touchdown (the gear's bounces and a take-off's hops are not).
TOUCHDOWN_AIRBORNE_M = 0.05
#: The reference columns :meth:`SimResult.flown_reference` gives as flown.
FLOWN_REFERENCE_COLUMNS = ("x_ref", "y_ref", "z_ref", "roll_des", "pitch_des", "yaw_des")
#: Events ``omnicopter run`` also warns of on standard error (a stopped run has its own error line there).
WARNING_EVENTS = ("battery empty", "failsafe")


def _codes(column) -> np.ndarray:
    """A log's state or cause column as integers (-1 where a read log holds no number: no state)."""
    x = np.asarray(column, dtype=float)
    return np.where(np.isfinite(x), x, -1.0).astype(int)


def _event(t_s, event: str, detail: str, cause: str | None = None) -> dict:
    e: dict[str, Any] = {"t_s": float(t_s), "event": event, "detail": detail}
    if cause is not None:
        e["cause"] = cause
    return e


def _state_events(data: dict, scenario) -> list[dict]:
    """The supervisor's transitions in the log's ``flight_state`` (arming, failsafe, disarm) and the reference's
    motor stop."""
    from .controllers import Supervisor

    out: list[dict] = []
    t = np.asarray(data["t"], dtype=float)
    state, cause = _codes(data["flight_state"]), _codes(data["failsafe_cause"])
    disarm_at = scenario["reference"]["disarm_at_s"] if scenario is not None else -1.0
    for k in np.flatnonzero(np.diff(state)) + 1:
        before, after = int(state[k - 1]), int(state[k])
        if after == _L.OC_STATE_ARMED and before == _L.OC_STATE_DISARMED:
            out.append(_event(t[k], "armed", "on the arm command: level, still, throttle low", "arm command"))
        elif after == _L.OC_STATE_FAILSAFE:
            name, meaning = FAILSAFE_CAUSES.get(int(cause[k]), (f"cause {int(cause[k])}", "unknown cause"))
            rate = Supervisor().descent_rate_m_s
            out.append(
                _event(
                    t[k],
                    "failsafe",
                    f"{meaning}: no attitude control, a descent at {rate:g} m/s until touchdown",
                    name,
                )
            )
        elif after == _L.OC_STATE_DISARMED and before == _L.OC_STATE_FAILSAFE:
            out.append(_event(t[k], "disarmed", "landed in the failsafe's descent: the motors stopped", "landed"))
        elif after == _L.OC_STATE_DISARMED:
            commanded = disarm_at >= 0 and abs(t[k] - disarm_at) <= 0.1
            out.append(
                _event(
                    t[k],
                    "disarmed",
                    "on the disarm command" if commanded else "landed: the motors stopped",
                    "disarm command" if commanded else "landed",
                )
            )
    if 0 <= disarm_at <= t[-1] and not any(
        e["event"] == "disarmed" and e.get("cause") == "disarm command" for e in out
    ):
        out.append(
            _event(
                disarm_at,
                "motors stopped",
                "the reference's disarm_at_s: the rotors are no longer driven",
                "reference.disarm_at_s",
            )
        )
    return out


def _touchdowns(data: dict) -> list[dict]:
    """Each ground contact (the gear compressed, ``z > 0``) after the vehicle was at least
    :data:`TOUCHDOWN_AIRBORNE_M` up, with the vertical speed it met the ground at."""
    out = []
    z = np.asarray(data["z"], dtype=float)
    contact = z > 0.0
    onsets = np.flatnonzero(contact & ~np.concatenate([[False], contact[:-1]]))
    airborne = np.cumsum(z < -TOUCHDOWN_AIRBORNE_M)  # airborne samples up to each one
    seen = 0
    for k in onsets:
        if airborne[k] > seen:  # flown since the last touchdown
            seen = int(airborne[k])
            vz = float(data["vz"][max(k - 1, 0)])
            out.append(_event(data["t"][k], "touchdown", f"the gear met the ground at {vz:.2f} m/s down"))
    return out


def failure_event(failure: dict) -> dict:
    """The failure check that stopped a run (:func:`omnicopter.simulate.failure_dict`) as an event."""
    return _event(
        failure["t_s"],
        "run stopped",
        f"failure check {failure['check']}: {failure['variable']} = {failure['value']:.4g} ({failure['meaning']})",
        failure["check"],
    )


def events(metrics: dict, vehicle, data: dict | None = None, failure: dict | None = None, scenario=None) -> list[dict]:
    """What happened during a run, in time order, each ``{"t_s", "event", "detail"}`` and, where there is one, its
    ``cause``: the battery's terminal voltage falling under its empty level (``battery empty``); from the log
    (``data``), the supervisor's transitions in ``flight_state`` (``armed``, ``failsafe`` with the IMU's fault as
    its cause, ``disarmed``: landed or on the command), the reference's motor stop (``motors stopped``: the
    scenario's ``disarm_at_s``) and each ``touchdown`` after flight; and the ``failure`` check that stopped the
    run (``run stopped``, the check's name as its cause)."""
    out = []
    t_empty = metrics.get("battery_empty_s", float("nan"))
    if t_empty == t_empty:  # not NaN
        out.append(
            {
                "t_s": t_empty,
                "event": "battery empty",
                "detail": f"terminal voltage under {vehicle.battery_empty_v:g} V",
            }
        )
    if data is not None and len(data["t"]):
        out += _state_events(data, scenario)
        out += _touchdowns(data)
    if failure:
        out.append(failure_event(failure))
    return sorted(out, key=lambda e: e["t_s"])


def run_metadata(vehicle, scenario, controller, noise: bool, disturbance: bool, precision: str = "float32") -> dict:
    """What a run was flown with, as ``run.json`` and a Monte Carlo's ``summary.json`` record it."""
    return {
        "vehicle": vehicle.name,
        "vehicle_file": vehicle.source_file,
        # the vehicle itself, so that the folder keeps what its readers need: the file may move or change
        "vehicle_params": vehicle.to_dict(),
        "scenario": scenario.name,
        "scenario_file": scenario.source_file,
        "controller": controller.law,
        "mode": controller.mode,
        "gains": controller.gains.to_dict(),
        "estimator": controller.estimator.to_dict(),
        "sensors": scenario["sensors"]["attitude"],
        "actuators": scenario["actuators"]["model"],
        "duration_s": scenario.duration_s,
        "rates_hz": dict(scenario["rates"]),
        "noise": bool(noise),
        "disturbance": bool(disturbance),
        "flight_code_precision": precision,
        "versions": versions(),
    }


def atomic_write(path: Path, write: Callable[[Path], object]) -> None:
    """Call ``write(tmp)`` on a temporary path next to ``path``, then rename it into place."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def output_directory(out, command: str = "omnicopter", inputs=()):
    """A directory written whole or not at all, never replacing what is not an omnicopter output:
    :func:`omnicopter.output_folder.output_directory`."""
    from .output_folder import output_directory as _output_directory

    return _output_directory(out, command, inputs)


def json_safe(obj):
    """Replace non-finite floats by None, recursively (JSON has no NaN)."""
    if isinstance(obj, float):
        return obj if np.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    return obj


def versions() -> dict[str, str]:
    import numpy
    import scipy

    from . import __version__

    return {
        "omnicopter": __version__,
        "python": platform.python_version(),
        "numpy": numpy.__version__,
        "scipy": scipy.__version__,
    }


def vehicle_from_metadata(metadata: dict, file: str):
    """The vehicle a run (or a Monte Carlo) was flown with, from the parameters its metadata records
    (``vehicle_params``), validated as a vehicle file is. No file it names is opened: the vehicle file may have
    moved or changed since, and the folder may come from anyone. A folder written before the parameters were
    recorded is read if it flew a built-in vehicle (taken from the package, never from a path).

    Raises
    ------
    InputFileError
        The parameters are missing or are not a valid vehicle (names ``file`` and the field).
    """
    from ._schema import load_toml
    from .errors import InputFileError
    from .params import _BUILTIN_DIR, _from_dict, builtin_vehicles

    params = metadata.get("vehicle_params")
    if params is None:
        name = metadata.get("vehicle")
        if isinstance(name, str) and name in builtin_vehicles() and metadata.get("vehicle_file") in (None, "", name):
            from importlib import resources

            with resources.as_file(resources.files(__package__).joinpath(_BUILTIN_DIR, name + ".toml")) as builtin:
                return _from_dict(load_toml(builtin, name), name)
        raise InputFileError(
            file,
            "metadata.vehicle_params",
            "missing: the vehicle's parameters are not recorded (written by an older omnicopter from a vehicle file, "
            "which is not read back); fly it again",
        )
    if not isinstance(params, dict):
        raise InputFileError(file, "metadata.vehicle_params", f"expected a table, found {describe_value(params)}")
    try:
        return _from_dict(params, file)
    except InputFileError as exc:
        where = f"metadata.vehicle_params.{exc.field}" if exc.field else "metadata.vehicle_params"
        raise InputFileError(file, where, exc.problem, exc.allowed) from None
    except (TypeError, ValueError, KeyError, AttributeError) as exc:
        raise InputFileError(file, "metadata.vehicle_params", f"is not a vehicle ({one_line(exc)})") from None


@dataclass
class SimResult:
    """One simulated flight.

    Attributes
    ----------
    data : dict of ndarray
        One array per column of :data:`COLUMNS` (true state, references, controls, actuators, flags).
    metadata : dict
        Vehicle, scenario, controller law and gains, seed, rates, noise and disturbance switches, versions.
    metrics : dict
        Computed by the C core while the run went (``core/sim/oc_metrics.h``): final, RMS and largest
        tracking error (m), peak roll and pitch (deg), thrust impulse (N s), RMS of U2..U4, time saturated (s),
        and for moves to a fixed point settling time (s), overshoot (%) and the settling band (m).
    """

    data: dict[str, np.ndarray]
    metadata: dict[str, Any]
    metrics: dict[str, float] = field(default_factory=dict)
    #: IMU mode with ``simulate(..., record_ticks=N)``: the flight code's recorded ticks (cffi array), their
    #: count and the controller that flew them, for replay on the firmware targets.
    flight_record: Any = field(default=None, repr=False, compare=False)
    flight_record_count: int = 0
    controller: Any = field(default=None, repr=False, compare=False)
    #: The files a loaded result was read from (:meth:`load`), for the messages of the checks that follow.
    json_file: str = field(default="", repr=False, compare=False)
    log_file: str = field(default="", repr=False, compare=False)

    @classmethod
    def from_log(
        cls,
        log: np.ndarray,
        *,
        vehicle,
        scenario,
        controller,
        seed,
        noise,
        disturbance,
        metrics: dict,
        precision: str = "float32",
        failure: dict | None = None,
    ) -> SimResult:
        """A result from the C log (rows of :data:`COLUMNS`) and the run's metrics; ``failure``: the check that
        stopped it (:func:`omnicopter.simulate.failure_dict`), recorded in the metadata and its events."""
        data = {
            name: np.ascontiguousarray(log[:, idx]).astype(column_dtype(name, precision), copy=False)
            for name, (idx, _) in COLUMNS.items()
        }
        meta = run_metadata(vehicle, scenario, controller, noise, disturbance, precision)
        meta.update(
            seed=int(seed),
            diverged=metrics["diverged"],
            failure=failure,
            events=events(metrics, vehicle, data, failure, scenario),
        )
        return cls(data, meta, {k: v for k, v in metrics.items() if k != "diverged"})

    @classmethod
    def load(cls, run_dir) -> SimResult:
        """A result saved by :meth:`save` (or ``omnicopter run``): ``run.json`` and ``log.parquet`` (or, without
        it, ``log.csv``), with the columns in the types they were written in; metrics saved as ``null`` (NaN) are
        NaN again.

        Nothing read is trusted: the files must be regular files (a device or a pipe is refused unopened), and
        ``run.json`` a run's metadata, whose paths are never opened; the log must hold every column, as numbers
        (whole numbers in the integer columns), at least one row, and a finite, increasing time. What a reader
        needs beyond that it checks itself (:meth:`require_finite`, :meth:`vehicle`).

        Raises
        ------
        InputFileError
            A file is missing, unreadable, truncated, or not a run's (names the file, the field and the problem).
        """
        from .errors import InputFileError

        d = Path(run_dir)
        run_json = str(d / "run.json")
        if not (d / "run.json").exists() and not (d / "run.json").is_symlink():
            raise InputFileError(run_json, "", "file not found (not a run folder?)")
        info = read_json(d / "run.json", "a run's metadata")
        metadata = json_table(info, "metadata", run_json)
        metrics = read_numbers(json_table(info, "metrics", run_json), run_json, "metrics")
        precision = metadata.get("flight_code_precision", "float32")
        if precision not in ("float32", "float64"):
            raise InputFileError(
                run_json,
                "metadata.flight_code_precision",
                f"{describe_value(precision)} is unknown",
                "float32, float64",
            )
        dtypes = {name: column_dtype(name, precision) for name in COLUMNS}
        parquet, csv = d / "log.parquet", d / "log.csv"
        if parquet.exists() or parquet.is_symlink():
            log = str(parquet)
            data = read_parquet(parquet, COLUMNS, dtypes)
        elif csv.exists() or csv.is_symlink():
            log = str(csv)
            data = read_csv(csv, COLUMNS, dtypes)
        else:
            raise InputFileError(str(parquet), "", "file not found (nor log.csv)")
        t = data["t"]
        if len(t) == 0:
            raise InputFileError(log, "", "has no rows: the log is empty")
        require_finite(data, ["t"], log)
        back = np.flatnonzero(np.diff(t) <= 0)
        if back.size:
            k = int(back[0])
            raise InputFileError(log, "t", f"row {k + 2}: the time does not increase ({t[k]:g} s, then {t[k + 1]:g} s)")
        return cls(data, metadata, metrics, json_file=run_json, log_file=log)

    def vehicle(self):
        """The vehicle this run was flown with, built from the parameters its metadata records
        (:func:`vehicle_from_metadata`): never loaded again from the file it came from."""
        return vehicle_from_metadata(self.metadata, self.json_file or "run.json")

    def require_finite(self, columns) -> None:
        """Refuse (:class:`~omnicopter.errors.InputFileError` naming the log, the column and the row) NaN or
        infinite values in the log ``columns`` a reader needs."""
        require_finite(self.data, columns, self.log_file or "the log", self.t)

    def to_pandas(self):
        """The time series as a :class:`pandas.DataFrame` indexed by ``t`` (units and metadata in ``.attrs``).
        Needs pandas (``pip install pandas``)."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("SimResult.to_pandas needs pandas: pip install pandas") from None
        df = pd.DataFrame({k: v for k, v in self.data.items() if k != "t"}, index=pd.Index(self.t, name="t"))
        df.attrs["units"] = self.units()
        df.attrs["metadata"] = self.metadata
        return df

    @property
    def t(self) -> np.ndarray:
        return self.data["t"]

    def position(self) -> np.ndarray:
        return np.column_stack([self.data[k] for k in ("x", "y", "z")])

    def reference(self) -> np.ndarray:
        return np.column_stack([self.data[k] for k in ("x_ref", "y_ref", "z_ref")])

    def flown_reference(self) -> dict[str, np.ndarray]:
        """The reference the flight code flew, column by column (:data:`FLOWN_REFERENCE_COLUMNS`): the log's
        reference columns hold the scenario's reference throughout, but in the supervisor's failsafe
        (``flight_state`` 2) the vehicle flies the failsafe's descent, from where it was at the rate of
        :class:`omnicopter.controllers.Supervisor` down to the ground (``z_ref``), with no lateral position and no
        attitude asked for (``x_ref``, ``y_ref`` and the desired angles NaN), and disarmed (``flight_state`` 0)
        nothing is flown (every column NaN)."""
        from .controllers import Supervisor

        out = {k: np.asarray(self.data[k], dtype=float).copy() for k in FLOWN_REFERENCE_COLUMNS}
        if "flight_state" not in self.data or not len(self.t):
            return out
        state = _codes(self.data["flight_state"])
        t, z = np.asarray(self.t, dtype=float), np.asarray(self.data["z"], dtype=float)
        failsafe = state == _L.OC_STATE_FAILSAFE
        for k in np.flatnonzero(failsafe & ~np.concatenate([[False], failsafe[:-1]])):  # each failsafe's start
            end = k + int(np.argmin(failsafe[k:])) if not failsafe[k:].all() else len(t)
            descent = z[k] + Supervisor().descent_rate_m_s * (t[k:end] - t[k])
            out["z_ref"][k:end] = np.minimum(descent, 0.0)
        for name in out:
            if name != "z_ref":
                out[name][failsafe] = np.nan
            out[name][state == _L.OC_STATE_DISARMED] = np.nan
        return out

    # ---- output ---------------------------------------------------------------------------------
    def units(self) -> dict[str, str]:
        return {name: unit for name, (_, unit) in COLUMNS.items()}

    def _matrix(self) -> np.ndarray:
        return np.column_stack([self.data[k].astype(np.float64) for k in COLUMNS])

    def _csv_formats(self) -> list[str]:
        """Integers as integers, float32 with the 9 digits that round-trip it, float64 with 17."""

        def fmt(name: str) -> str:
            kind = self.data[name].dtype
            return "%d" if kind.kind in "iu" else "%.9g" if kind == np.float32 else "%.17g"

        return [fmt(name) for name in COLUMNS]

    def to_csv(self, path) -> None:
        header = ",".join(COLUMNS)
        fmt = self._csv_formats()
        atomic_write(
            Path(path),
            lambda tmp: np.savetxt(tmp, self._matrix(), delimiter=",", header=header, comments="", fmt=fmt),
        )

    def to_parquet(self, path) -> None:
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.table({k: self.data[k] for k in COLUMNS})
        table = table.replace_schema_metadata({"units": json.dumps(self.units())})
        atomic_write(Path(path), lambda tmp: pq.write_table(table, tmp))

    def run_json(self) -> dict:
        """The content of ``run.json``; metrics that do not apply (NaN) become ``null``."""
        return {"metadata": self.metadata, "units": self.units(), "metrics": json_safe(self.metrics)}

    def to_json(self, path) -> None:
        text = json.dumps(self.run_json(), indent=2, sort_keys=True, allow_nan=False) + "\n"
        atomic_write(Path(path), lambda tmp: tmp.write_text(text))

    def save(self, out_dir) -> dict[str, Path]:
        """Write ``log.csv``, ``log.parquet`` and ``run.json`` into ``out_dir`` (created if needed)."""
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        paths = {"csv": out / "log.csv", "parquet": out / "log.parquet", "json": out / "run.json"}
        self.to_csv(paths["csv"])
        self.to_parquet(paths["parquet"])
        self.to_json(paths["json"])
        return paths


# ---- a Monte Carlo folder (omnicopter montecarlo): summary.json, runs.parquet -----------------------------------
def load_summary(folder) -> dict:
    """A Monte Carlo's ``summary.json``, checked as :meth:`SimResult.load` checks ``run.json``: a JSON object with
    ``n`` (a positive whole number), ``metadata`` (a table; its paths are never opened, its vehicle is
    :func:`vehicle_from_metadata`'s) and ``metrics`` (each metric ``null``, when no run gave a value, or a table of
    statistics, ``null`` in it read back as NaN); ``failures`` and ``diverged``, where present, counts; the
    ``stopped_runs`` a list of tables (their ``null`` times and values NaN again).

    Raises
    ------
    InputFileError
        The file is missing, unreadable, truncated or not a Monte Carlo summary (names the file and the field).
    """
    from .errors import InputFileError

    path = Path(folder) / "summary.json"
    name = str(path)
    doc = read_json(path, "a Monte Carlo summary")
    n = doc.get("n")
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise InputFileError(name, "n", f"expected a positive whole number of runs, found {describe_value(n)}")
    json_table(doc, "metadata", name)
    metrics = json_table(doc, "metrics", name)
    doc["metrics"] = {k: None if v is None else read_numbers(v, name, f"metrics.{k}") for k, v in metrics.items()}
    for key in ("failures", "diverged"):
        if key in doc:
            v = doc[key]
            if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v <= n:
                raise InputFileError(name, key, f"expected a count of runs (0..{n}), found {describe_value(v)}")
    stopped = doc.get("stopped_runs", [])
    if not isinstance(stopped, list):
        raise InputFileError(name, "stopped_runs", f"expected a list, found {describe_value(stopped)}")
    for i, entry in enumerate(stopped):
        if not isinstance(entry, dict):
            raise InputFileError(name, f"stopped_runs[{i}]", f"expected a table, found {describe_value(entry)}")
        for key in ("t_s", "value"):
            if key in entry:
                entry[key] = read_number(entry[key], name, f"stopped_runs[{i}].{key}")
    return doc


def load_runs(folder) -> dict[str, np.ndarray]:
    """A Monte Carlo's ``runs.parquet`` (one row per run: index, seed, factors, metrics, failure), checked as
    :func:`read_parquet` checks a file: every column there, of its type (the run index and seed whole numbers,
    ``diverged`` true/false, ``failure`` text, the rest numbers), at least one row.

    Raises
    ------
    InputFileError
        The file is missing, unreadable, truncated, or lacks or mistypes a column (names the file and the column).
    """
    from .errors import InputFileError
    from .simulate import METRIC_NAMES

    path = Path(folder) / "runs.parquet"
    columns = ["run", "seed", *METRIC_NAMES, "diverged", "failure"]
    dtypes = {"run": np.int64, "seed": np.uint64, "diverged": bool, "failure": TEXT}
    table = read_parquet(
        path, columns, dtypes, optional=lambda c: c.startswith("factor_") or c in ("failure_t_s", "failure_value")
    )
    if len(table["run"]) == 0:
        raise InputFileError(str(path), "", "has no rows: no runs")
    return table


__all__ = [
    "SimResult",
    "COLUMNS",
    "atomic_write",
    "json_safe",
    "versions",
    "vehicle_from_metadata",
    "load_summary",
    "load_runs",
    "check_memory",
    "memory_budget",
]
