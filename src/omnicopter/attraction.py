"""Where each attitude law works: recovery from random upsets, flown by the batched core.

:func:`region_of_attraction` starts ``n`` vehicles high above the ground at attitudes drawn uniformly on SO(3)
(Shoemake's method: a normalised four-dimensional standard normal is a uniformly distributed unit quaternion)
with body rates drawn uniformly in a box, the rotors at their hover speeds, and flies each law from the same
``n`` initial conditions (common random numbers: the laws' differences are not sampling noise) with noise and
disturbances off. A run *recovers* when no failure check stopped it, it ends within ``tolerance_m`` of the
hover point, and its largest distance from that point stayed below the height it started at (so that it
never reached the ground: a sufficient condition, the reference being straight above the start). The
recovery time is the run's settling time: from then on it stayed within 1 cm of the point
(``oc_metrics.h``); a recovered run not yet within 1 cm at the end counts as later than the run (inf).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import model
from .batch import simulate_batch
from .laws import LAWS, TITLES
from .params import Vehicle, load_vehicle
from .scenario import Scenario, load_scenario
from .simulate import initial_state


def upset_scenario(height_m: float = 30.0, duration_s: float = 15.0) -> Scenario:
    """Hover at ``height_m`` for ``duration_s`` with no noise and no disturbance, the paper's sensors and motor
    lags, and the default failure checks: they stop a run that diverges (falls faster than it can stop before the
    ground, flies off, stays upside down), not one upside down, saturated or far off while it recovers
    (docs/model.md, "Failures")."""
    return load_scenario("hover").replace(
        name="upset-recovery",
        description=f"recover to hover at {height_m:g} m from an upset",
        duration_s=float(duration_s),
        initial={"position_m": [0.0, 0.0, -float(height_m)], "euler_deg": [0.0, 0.0, 0.0]},
        reference={"kind": "waypoints", "interpolation": "step", "waypoints": [[0.0, 0.0, 0.0, -float(height_m), 0.0]]},
        noise={"enabled": False},
        disturbance={"enabled": False},
    )


def random_upsets(n: int, seed: int, rate_max_deg_s: float, heading: str = "uniform") -> tuple[np.ndarray, np.ndarray]:
    """``n`` unit quaternions (w-first, w >= 0) uniform on SO(3) and body rates uniform in
    ``[-rate_max, rate_max]^3`` (rad/s), from their own generator seeded with ``seed``. ``heading = "zero"``
    keeps each attitude's roll and pitch (ZYX) and sets its yaw to the reference's, 0: the tilt of a uniform
    attitude without the heading error."""
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([int(seed), 0x524F41])))  # "ROA"
    q = rng.standard_normal((n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    if heading == "zero":
        from scipy.spatial.transform import Rotation

        e = Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_euler("ZYX")
        e[:, 0] = 0.0
        q = Rotation.from_euler("ZYX", e).as_quat()[:, [3, 0, 1, 2]]
    elif heading != "uniform":
        raise ValueError(f"heading must be 'uniform' or 'zero', got {heading!r}")
    q *= np.where(q[:, :1] < 0.0, -1.0, 1.0)
    rates = rng.uniform(-1.0, 1.0, (n, 3)) * math.radians(rate_max_deg_s)
    return q, rates


@dataclass(frozen=True)
class LawRecovery:
    """One law over the initial conditions: ``recovered`` (n,) bool, ``recovery_time_s`` (n,) (NaN where not
    recovered), ``final_error_m``, ``max_error_m`` (n,), ``tilt_deg`` (n,) the initial tilt of each."""

    law: str
    recovered: np.ndarray
    recovery_time_s: np.ndarray
    final_error_m: np.ndarray
    max_error_m: np.ndarray
    tilt_deg: np.ndarray
    c_seconds: float

    @property
    def fraction(self) -> float:
        return float(np.mean(self.recovered))


@dataclass(frozen=True)
class AttractionResult:
    """:func:`region_of_attraction`'s answer: per law a :class:`LawRecovery`, the initial conditions
    (``quaternions``, ``rates_rad_s``) and what the study was."""

    laws: dict[str, LawRecovery]
    quaternions: np.ndarray
    rates_rad_s: np.ndarray
    height_m: float
    duration_s: float
    tolerance_m: float
    rate_max_deg_s: float
    mode: str
    heading: str

    def table(self, bins_deg=(0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0)) -> list[dict]:
        """Rows per law: the fraction recovered overall and per band of initial tilt, the median and 95th
        percentile recovery time of the recovered runs."""
        rows = []
        for law, r in self.laws.items():
            row = {"law": law, "title": TITLES[law], "n": int(r.recovered.size), "recovered": r.fraction}
            t = r.recovery_time_s[r.recovered]
            # order statistics (no interpolation: a recovered run still outside 1 cm at the end counts as inf)
            row["median_recovery_s"] = float(np.quantile(t, 0.5, method="inverted_cdf")) if t.size else math.nan
            row["p95_recovery_s"] = float(np.quantile(t, 0.95, method="inverted_cdf")) if t.size else math.nan
            for lo, hi in zip(bins_deg[:-1], bins_deg[1:], strict=True):
                band = (r.tilt_deg >= lo) & (r.tilt_deg < hi) if hi < 180.0 else (r.tilt_deg >= lo)
                row[f"tilt_{lo:g}_{hi:g}"] = float(np.mean(r.recovered[band])) if band.any() else math.nan
            rows.append(row)
        return rows


def region_of_attraction(
    vehicle: Vehicle | str = "stevens2012",
    laws=LAWS,
    n: int = 10_000,
    seed: int = 0,
    height_m: float = 30.0,
    duration_s: float = 15.0,
    rate_max_deg_s: float = 60.0,
    tolerance_m: float = 0.1,
    mode: str = "m1",
    threads: int | None = None,
    heading: str = "uniform",
    progress: bool = False,
) -> AttractionResult:
    """Fly every law in ``laws`` from the same ``n`` random upsets (uniform attitudes, rates uniform in
    ``±rate_max_deg_s`` per axis) at ``height_m`` for ``duration_s``; see the module's notes for what
    recovering means; ``heading = "zero"``: the same tilts without a heading error (:func:`random_upsets`).
    Deterministic for a ``seed``. ``progress``: a bar per law on a terminal (standard error) when its upsets take
    more than a second."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    for name, value in (("height_m", height_m), ("duration_s", duration_s), ("tolerance_m", tolerance_m)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a positive number, got {value!r}")
    if not (isinstance(rate_max_deg_s, (int, float)) and 0 <= rate_max_deg_s <= 3600):
        raise ValueError(f"rate_max_deg_s must be in [0, 3600], got {rate_max_deg_s!r}")
    v = load_vehicle(vehicle)
    sc = upset_scenario(height_m, duration_s)
    q, rates = random_upsets(int(n), seed, rate_max_deg_s, heading)
    x0 = np.tile(initial_state(v, sc), (int(n), 1))
    x0[:, 6:10] = q
    x0[:, 10:13] = rates
    tilt = model.tilt_deg(q)
    out = {}
    for law in laws:
        # named for the bar only ("upsets-quaternion x 10000"): the runs are the same whatever the name
        named = sc.replace(name=f"upsets-{law}") if progress else sc
        b = simulate_batch(
            v,
            named,
            n=int(n),
            seed=seed,
            controller=law,
            mode=mode,
            threads=threads,
            initial_states=x0,
            progress=progress,
        )
        m = b.metrics
        ok = (m["failure"] == "") & (m["final_error_m"] < tolerance_m) & (m["max_tracking_error_m"] < height_m)
        # recovered but not yet within the 1 cm band at the end: later than the run (inf)
        t = np.where(ok, np.where(np.isfinite(m["settling_time_s"]), m["settling_time_s"], np.inf), np.nan)
        out[law] = LawRecovery(law, ok, t, m["final_error_m"], m["max_tracking_error_m"], tilt, b.c_seconds)
    return AttractionResult(
        out, q, rates, float(height_m), float(duration_s), float(tolerance_m), float(rate_max_deg_s), mode, heading
    )
