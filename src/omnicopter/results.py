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
    (["saturation"], _L.OC_LOG_SAT, "flags (1 thrust, 2 attitude, 4 clipped)"),
    (["qw", "qx", "qy", "qz"], _L.OC_LOG_QUAT, "1"),
    (["roll_used", "pitch_used", "yaw_used"], _L.OC_LOG_EULER_USED, "rad (the attitude the controller used)"),
    (["battery_v"], _L.OC_LOG_BATTERY_V, "V"),
    ([f"pwm{i}" for i in range(1, 6)], _L.OC_LOG_PWM, "us"),
):
    for _n, _i in _cols(_names, _start).items():
        COLUMNS[_n] = (_i, _unit)
assert len(COLUMNS) == _L.OC_LOG_NCOL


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

    @classmethod
    def from_log(
        cls, log: np.ndarray, *, vehicle, scenario, controller, seed, noise, disturbance, metrics: dict
    ) -> SimResult:
        data = {name: np.ascontiguousarray(log[:, idx]) for name, (idx, _) in COLUMNS.items()}
        meta = {
            "vehicle": vehicle.name,
            "vehicle_file": vehicle.source_file,
            "scenario": scenario.name,
            "scenario_file": scenario.source_file,
            "controller": controller.law,
            "gains": controller.gains.to_dict(),
            "estimator": controller.estimator.to_dict(),
            "sensors": scenario["sensors"]["attitude"],
            "actuators": scenario["actuators"]["model"],
            "seed": int(seed),
            "duration_s": scenario.duration_s,
            "rates_hz": dict(scenario["rates"]),
            "noise": noise,
            "disturbance": disturbance,
            "diverged": metrics["diverged"],
            "versions": versions(),
        }
        return cls(data, meta, {k: v for k, v in metrics.items() if k != "diverged"})

    @property
    def t(self) -> np.ndarray:
        return self.data["t"]

    def position(self) -> np.ndarray:
        return np.column_stack([self.data[k] for k in ("x", "y", "z")])

    def reference(self) -> np.ndarray:
        return np.column_stack([self.data[k] for k in ("x_ref", "y_ref", "z_ref")])

    # ---- output ---------------------------------------------------------------------------------
    def units(self) -> dict[str, str]:
        return {name: unit for name, (_, unit) in COLUMNS.items()}

    def _matrix(self) -> np.ndarray:
        return np.column_stack([self.data[k] for k in COLUMNS])

    def to_csv(self, path) -> None:
        header = ",".join(COLUMNS)
        atomic_write(
            Path(path),
            lambda tmp: np.savetxt(tmp, self._matrix(), delimiter=",", header=header, comments="", fmt="%.17g"),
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


__all__ = ["SimResult", "COLUMNS", "atomic_write", "json_safe", "versions"]
