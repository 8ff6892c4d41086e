"""Batched simulation and Monte Carlo: many runs of one scenario, in C, across threads.

:func:`simulate_batch` flies ``n`` copies of a scenario, each with its own noise seed and optionally its own
perturbed vehicle, noise level and disturbance phase, and returns per-run metrics always and time series
only when asked (``log_every``), so that 100,000 runs of 20 s fit in memory. Each run is the same C code as
:func:`omnicopter.simulate` (a batch of one is the single run, bit for bit), and the results do not depend
on the number of threads.
"""

from __future__ import annotations

import math
import os
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ._core import ffi, lib
from ._schema import Field, load_toml, validate
from .errors import InputFileError
from .memory import check_memory
from .params import Vehicle, check_perturbation, load_vehicle
from .progress import Progress
from .results import run_metadata
from .scenario import Scenario, load_scenario
from .simulate import FAILURES, METRIC_NAMES, initial_state, run_config
from .wind import check_vehicle

#: Perturbable quantities: name -> column of the C factor table (core/sim/oc_batch.h).
PERTURBABLE = {
    "mass": lib.OC_PERTURB_MASS,
    "inertia_xx": lib.OC_PERTURB_IXX,
    "inertia_yy": lib.OC_PERTURB_IYY,
    "inertia_zz": lib.OC_PERTURB_IZZ,
    "thrust_coefficient_central": lib.OC_PERTURB_KF_CENTRAL,
    "thrust_coefficient_fan": lib.OC_PERTURB_KF_FAN,
    "moment_coefficient_central": lib.OC_PERTURB_KM_CENTRAL,
    "motor_time_constant": lib.OC_PERTURB_MOTOR_TAU,
}
#: Not vehicle parameters, but drawn the same way: the noise level, the disturbance phase, and the wind's
#: strength (mean and gusts) and turbulence intensity (each run's turbulence is its own draw from its seed).
EXTRA = ("sensor_noise", "disturbance_phase", "wind_speed", "turbulence_intensity")
#: Extras that are factors (as the vehicle's), each filling its own per-run array.
_SCALES = ("sensor_noise", "wind_speed", "turbulence_intensity")
_DIST = Field("str", "", "distribution of the multiplicative factor", choices=("normal", "uniform"))
PERTURB_SCHEMA = {
    name: {
        "distribution": _DIST,
        "std": Field("float", "", "normal: standard deviation of the factor around 1", min=0.0, max=0.5, default=0.0),
        "half_range": Field("float", "", "uniform: factor in [1 - h, 1 + h]", min=0.0, max=0.9, default=0.0),
    }
    for name in (*PERTURBABLE, *_SCALES)
}
PERTURB_SCHEMA["disturbance_phase"] = {
    "distribution": Field(
        "str", "", "phase offset of the disturbance sines, uniform in [0, 2 pi)", choices=("uniform",)
    ),
}
#: Normal draws are clipped at this many standard deviations (a range whose clipped draws could reach zero, or
#: break the inertias' triangle inequality, is refused: :func:`omnicopter.params.check_perturbation`).
TRUNCATE_SIGMA = 4.0


@dataclass(frozen=True)
class Perturbation:
    """Per-run random factors ``{name: (distribution, width)}``; see :data:`PERTURBABLE` and :data:`EXTRA`.

    ``("normal", s)``: factor ~ N(1, s^2) clipped to 1 +- 4 s; ``("uniform", h)``: factor ~ U(1 - h, 1 + h);
    ``disturbance_phase``: ``("uniform", None)``, a phase offset ~ U(0, 2 pi).
    """

    spec: dict[str, tuple[str, float | None]] = field(default_factory=dict)

    @classmethod
    def from_file(cls, path) -> Perturbation:
        data = load_toml(Path(path), str(path))
        for name in data:
            if name not in PERTURB_SCHEMA:
                raise InputFileError(str(path), name, "unknown quantity", ", ".join(PERTURB_SCHEMA))
        # Every section is optional: validate the ones given.
        v = validate(data, {"": {}, **{name: PERTURB_SCHEMA[name] for name in data}}, str(path))
        spec: dict[str, tuple[str, float | None]] = {}
        for name in data:
            d = v[name]
            if name == "disturbance_phase":
                spec[name] = ("uniform", None)
                continue
            width = d["std"] if d["distribution"] == "normal" else d["half_range"]
            other = "half_range" if d["distribution"] == "normal" else "std"
            if name in data and other in data[name]:
                raise InputFileError(
                    str(path),
                    f"{name}.{other}",
                    f"does not apply to a {d['distribution']} factor",
                    "std with normal, half_range with uniform",
                )
            spec[name] = (d["distribution"], width)
        return cls(spec)

    def draw(self, n: int, rng: np.random.Generator) -> dict[str, np.ndarray]:
        """Factors for n runs: the C factor table (n x 8), the scales of noise, wind and turbulence, phase
        offsets."""
        table = np.ones((n, lib.OC_PERTURB_N))
        scales = {name: np.ones(n) for name in _SCALES}
        phase = np.zeros(n)
        for name in sorted(self.spec):  # a fixed order: the same seed gives the same draws
            dist, width = self.spec[name]
            if name == "disturbance_phase":
                phase = rng.uniform(0.0, 2 * math.pi, n)
                continue
            width = 0.0 if width is None else width
            if dist == "normal":
                z = rng.standard_normal(n)
                z = np.clip(z, -TRUNCATE_SIGMA, TRUNCATE_SIGMA)
                f = 1.0 + width * z
            else:
                f = rng.uniform(1.0 - width, 1.0 + width, n)
            if name in scales:
                scales[name] = f
            else:
                table[:, PERTURBABLE[name]] = f
        return {
            "table": np.ascontiguousarray(table),
            "noise_scale": scales["sensor_noise"],
            "wind_scale": scales["wind_speed"],
            "turbulence_scale": scales["turbulence_intensity"],
            "phase": phase,
        }


@dataclass
class BatchResult:
    """Results of a batch.

    Attributes
    ----------
    metrics : dict of ndarray
        One array of length n per metric (names of :data:`omnicopter.simulate.METRIC_NAMES`), plus
        ``diverged``.
    seeds : ndarray of uint64
    factors : dict of ndarray
        The perturbation factors each run was flown with (1 where not perturbed).
    final_state : ndarray (n, 21)
    log : ndarray (runs logged, rows, ncol) or None
        Time series (C log columns, :data:`omnicopter.results.COLUMNS`) when ``log_every`` was given.
    """

    metrics: dict[str, np.ndarray]
    seeds: np.ndarray
    factors: dict[str, np.ndarray]
    final_state: np.ndarray
    log: np.ndarray | None
    metadata: dict[str, Any]
    c_seconds: float = 0.0  # wall time spent in the C batch calls (not part of the results)

    @property
    def n(self) -> int:
        return len(self.seeds)

    def table(self) -> dict[str, np.ndarray]:
        """One row per run: index, seed, factors, metrics."""
        out = {"run": np.arange(self.n), "seed": self.seeds}
        out.update({f"factor_{k}": v for k, v in self.factors.items()})
        out.update(self.metrics)
        return out


def _metrics_arrays(buf, n: int) -> dict[str, np.ndarray]:
    names = {name: (np.float64, ffi.offsetof("oc_run_metrics", name)) for name in METRIC_NAMES}
    extra = {"diverged": np.intc, "failure": np.intc, "failure_t_s": np.float64, "failure_value": np.float64}
    dtype = np.dtype(
        {
            "names": [*names, *extra],
            "formats": [np.float64] * len(names) + list(extra.values()),
            "offsets": [o for _, o in names.values()] + [ffi.offsetof("oc_run_metrics", k) for k in extra],
            "itemsize": ffi.sizeof("oc_run_metrics"),
        }
    )
    arr = np.frombuffer(ffi.buffer(buf, n * ffi.sizeof("oc_run_metrics")), dtype=dtype)
    out = {name: np.array(arr[name]) for name in names}
    out["diverged"] = arr["diverged"].astype(bool)
    out["failure"] = np.array([FAILURES[c][0] if c else "" for c in arr["failure"]], dtype=object)
    out["failure_t_s"] = np.array(arr["failure_t_s"])
    out["failure_value"] = np.array(arr["failure_value"])
    return out


def summarize(result: BatchResult, failure_error_m: float) -> dict:
    """Statistics of each metric over the runs that did not diverge (NaN values ignored) and the number of
    failures: runs that diverged or ended farther than ``failure_error_m`` from the reference."""
    ok = ~result.metrics["diverged"]
    stats: dict[str, dict[str, float] | None] = {}
    for name in METRIC_NAMES:
        x = result.metrics[name][ok]
        x = x[np.isfinite(x)]
        if x.size == 0:
            stats[name] = None
            continue
        p = np.percentile(x, [5, 25, 50, 75, 95])
        stats[name] = {
            "mean": float(x.mean()),
            "std": float(x.std()),
            "min": float(x.min()),
            "p5": float(p[0]),
            "p25": float(p[1]),
            "p50": float(p[2]),
            "p75": float(p[3]),
            "p95": float(p[4]),
            "max": float(x.max()),
            "count": int(x.size),
        }
    failed = result.metrics["diverged"] | ~(result.metrics["final_error_m"] <= failure_error_m)
    checks = result.metrics["failure"]
    stopped = {name: int((checks == name).sum()) for name, *_ in FAILURES.values() if (checks == name).any()}
    first = [
        {
            "run": int(i),
            "check": checks[i],
            "t_s": float(result.metrics["failure_t_s"][i]),
            "value": float(result.metrics["failure_value"][i]),
        }
        for i in np.flatnonzero(checks != "")[:20]
    ]
    return {
        "n": result.n,
        "failures": int(failed.sum()),
        "failure_rule": f"diverged or final_error_m > {failure_error_m:g}",
        "diverged": int(result.metrics["diverged"].sum()),
        "stopped_by": stopped,
        "stopped_runs": first,
        "metrics": stats,
        "metadata": result.metadata,
    }


def _check_batch_memory(n: int, rows: int, n_logged: int) -> None:
    """Refuse up front a batch that would not fit: per run its seed, factors, metrics, final state and table
    columns, and the kept time series."""
    per_run = ffi.sizeof("oc_run_metrics") + 8 * (
        1 + lib.OC_PERTURB_N + 2 + lib.OC_NX_PLANT + 2 * (len(METRIC_NAMES) + 16)
    )
    check_memory(
        f"{n:,} runs" + (f" with {n_logged:,} time series of {rows:,} rows" if n_logged else ""),
        n * per_run + n_logged * rows * lib.OC_LOG_NCOL * 8,
        "fly fewer runs per call (their tables can be joined), keep fewer time series (log_runs, log_every), or "
        "lower the log rate",
    )


def interruptible(call, stop):
    """``call()`` (one C batch call, the GIL released) on a helper thread, the main thread waiting in short
    slices: Ctrl-C sets the C batch's stop flag, which it reads between pools of blocks and every
    ``OC_BATCH_STOP_STEPS`` steps (a few ms), and the KeyboardInterrupt goes on once it has returned (never
    before: the C code writes into this process's arrays). Waits on an Event, not ``Thread.join``: a join that a
    KeyboardInterrupt cut short may return at once the next time (CPython), while the thread still runs."""
    out: dict = {}
    done = threading.Event()

    def target():
        try:
            out["status"] = call()
        finally:
            done.set()

    threading.Thread(target=target, daemon=True).start()
    try:
        while not done.wait(0.05):
            pass
    except KeyboardInterrupt:
        stop[0] = 1
        while True:
            try:
                done.wait()
                break
            except KeyboardInterrupt:  # a second Ctrl-C: still wait for the C code to let go of the arrays
                continue
        raise
    return out["status"]


#: The most threads (or Dask workers) a batch may ask for: far more than any machine's cores, far fewer than
#: OpenMP's runtime survives (libgomp aborts near 50,000 threads).
MAX_THREADS = 1024


def run_seeds(seed: int, n: int) -> np.ndarray:
    """The noise seeds of n runs derived from one master seed (numpy SeedSequence)."""
    return np.random.SeedSequence(int(seed)).generate_state(n, dtype=np.uint64)


def simulate_batch(
    vehicle: Vehicle | str,
    scenario: Scenario | str,
    n: int | None = None,
    seeds=None,
    seed: int = 0,
    perturb: Perturbation | dict | str | None = None,
    controller: str | None = None,
    log_every: int | None = None,
    threads: int | None = None,
    noise: bool | None = None,
    disturbance: bool | None = None,
    actuators: str | None = None,
    progress: bool = False,
    log_runs: int | None = None,
    chunk: int | None = None,
    mode: str | None = None,
    engine: str = "local",
    address: str | None = None,
    workers: int | None = None,
    chunk_runs: int | None = None,
    client=None,
    initial_states=None,
    security=None,
) -> BatchResult:
    """Fly ``n`` runs of ``scenario``.

    Parameters
    ----------
    n : int
        Number of runs (or ``len(seeds)``).
    seeds : array of int, optional
        Noise seeds, one per run; by default derived from ``seed`` (:func:`run_seeds`).
    seed : int
        Master seed of the seeds and of the perturbation draws.
    perturb : Perturbation, dict or path to a TOML file, optional
        Per-run parameter perturbations (the controller keeps its nominal design).
    log_every : int, optional
        Keep time series, one row every ``log_every`` logged samples of the scenario's log rate; None: metrics
        only. The metrics are computed from the same samples.
    log_runs : int, optional
        With ``log_every``: keep the time series of the first ``log_runs`` runs only (default: all).
    threads : int, optional
        Threads (default: all cores).
    mode : {"m1", "m2"}, optional
        Fixed or tilting fans (default: the scenario's ``controller.mode``).
    engine : {"local", "dask"}
        ``"dask"``: the runs in chunks of ``chunk_runs``, each a ``simulate_batch`` on a worker of a Dask cluster
        (``address``: an existing scheduler; else a local cluster of ``workers`` processes), gathered in order:
        the same results, bit for bit, as ``"local"`` whatever the workers or chunks (docs/montecarlo.md); or on
        ``client``, an open ``distributed.Client``. Needs the ``dask`` extra. A local cluster listens on
        127.0.0.1 only and is closed with the batch, however it ends.
    security : distributed.security.Security, optional
        With ``engine="dask"``: the TLS credentials for the scheduler at a ``tls://`` ``address`` (required
        there, unless Dask's configuration holds them) or for the local cluster
        (:func:`omnicopter.distributed.tls_security` makes one from CA, certificate and key files; default for a
        local cluster: in-memory credentials of its own, docs/montecarlo.md "Shared machines").
    initial_states : array (n, 21), optional
        Each run's own initial simulator state (position, velocity, quaternion w-first, body rates, rotor
        speeds, fan angles: :func:`omnicopter.simulate.initial_state`'s layout); by default the scenario's for
        all. The reference and failure checks stay the scenario's.
    """
    v = load_vehicle(vehicle)
    sc = load_scenario(scenario)
    if actuators is not None:
        sc = sc.replace(actuators={"model": actuators})
    for name, value, least, most in (
        ("n", n, 1, None),
        ("threads", threads, 1, MAX_THREADS),
        ("chunk", chunk, 1, None),
        ("log_runs", log_runs, 0, None),
        ("chunk_runs", chunk_runs, 1, None),
        ("workers", workers, 1, MAX_THREADS),
    ):
        if value is not None and (
            isinstance(value, bool)
            or not isinstance(value, (int, np.integer))
            or value < least
            or (most is not None and value > most)
        ):
            allowed = f">= {least}" if most is None else f"between {least} and {most}"
            raise ValueError(f"{name} must be an integer {allowed}, got {value!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= int(seed) < 2**64:
        raise ValueError(f"seed must be an integer in [0, 2**64), got {seed!r}")
    if seeds is None:
        if n is None or n < 1:
            raise ValueError(f"n must be a positive integer, got {n}")
        # before the seeds and draws are made: they alone would not fit a billion runs
        rows = int(round(sc.duration_s * sc["rates"]["log_hz"] / (log_every or 1))) + 1
        kept = 0 if log_every is None else (n if log_runs is None else min(int(log_runs), n))
        _check_batch_memory(int(n), rows, kept)
        seeds = run_seeds(seed, n)
    seeds = np.ascontiguousarray(seeds, dtype=np.uint64)
    n = len(seeds)
    if log_every is not None:
        if int(log_every) < 1:
            raise ValueError(f"log_every must be >= 1, got {log_every}")
        base = sc["rates"]["physics_hz"] / sc["rates"]["log_hz"]
        sc = sc.replace(rates={"log_hz": sc["rates"]["physics_hz"] / (base * int(log_every))})
    perturb_file = str(perturb) if isinstance(perturb, (str, Path)) else "perturb"
    if isinstance(perturb, (str, Path)):
        perturb = Perturbation.from_file(perturb)
    elif isinstance(perturb, dict):
        perturb = Perturbation(dict(perturb))
    if perturb is not None:  # a range that can fly an impossible vehicle is refused before any run
        check_perturbation(v, perturb.spec, perturb_file, TRUNCATE_SIGMA)
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([int(seed), 1])))
    drawn = (perturb or Perturbation()).draw(n, rng)
    if initial_states is not None:
        x0s = np.ascontiguousarray(initial_states, dtype=np.float64)
        if x0s.shape != (n, lib.OC_NX_PLANT) or not np.all(np.isfinite(x0s)):
            raise ValueError(f"initial_states must be finite, of shape ({n}, {lib.OC_NX_PLANT}), got {x0s.shape}")
        q = x0s[:, 6:10]
        if np.any(np.abs(np.linalg.norm(q, axis=1) - 1.0) > 1e-9):
            raise ValueError("initial_states: columns 6..9 must be unit quaternions (w, x, y, z)")
        drawn["initial_states"] = x0s
    options: dict[str, Any] = {
        "controller": controller,
        "log_every": log_every,
        "noise": noise,
        "disturbance": disturbance,
        "log_runs": log_runs,
        "chunk": chunk,
        "mode": mode,
        "master_seed": int(seed),
        "perturb": perturb,
    }
    if engine == "dask":
        from .distributed import run_on_dask

        return run_on_dask(
            v,
            sc,
            seeds,
            drawn,
            options,
            address=address,
            workers=workers,
            chunk_runs=chunk_runs,
            progress=progress,
            client=client,
            security=security,
        )
    if engine != "local":
        raise ValueError(f"engine must be 'local' or 'dask', got {engine!r}")
    return fly(v, sc, seeds, drawn, threads=threads, progress=progress, **options)


def fly(
    v: Vehicle,
    sc: Scenario,
    seeds: np.ndarray,
    drawn: dict,
    *,
    controller,
    log_every,
    noise,
    disturbance,
    log_runs,
    chunk,
    mode,
    master_seed: int,
    perturb,
    threads=None,
    progress=False,
) -> BatchResult:
    """The runs of ``seeds`` with the perturbation factors ``drawn`` (as :meth:`Perturbation.draw` makes them),
    in C: the part of :func:`simulate_batch` after the seeds and draws, which an engine may call on a slice of
    them (the results of a run depend on nothing else)."""
    n = len(seeds)
    seed = master_seed
    check_vehicle(v, sc)
    fc = sc.flight_controller(v, controller, mode=mode)
    cfg, keep = run_config(sc, 0, noise, disturbance)
    x0s = drawn.get("initial_states")
    x0 = initial_state(v, sc) if x0s is None else np.ascontiguousarray(x0s)

    b = ffi.new("oc_batch *")
    b.n = n
    if perturb and any(k in PERTURBABLE for k in perturb.spec):
        params = ffi.new("oc_vehicle_params[]", n)
        caches = ffi.new("oc_vehicle_cache[]", n)
        bad = lib.oc_batch_perturb(v.c_params, ffi.from_buffer("double[]", drawn["table"]), n, params, caches)
        if bad >= 0:
            raise ValueError(f"run {bad}: a perturbation factor made a parameter non-positive")
        b.vehicle, b.vehicle_cache, b.vehicle_stride = params, caches, 1
    else:
        params = caches = None
        b.vehicle, b.vehicle_cache, b.vehicle_stride = v.c_params, v.c_cache, 0
    b.fc, b.fc_cache, b.fc_stride = fc.c_params, fc.c_cache, 0
    b.seed = ffi.from_buffer("uint64_t[]", seeds)
    noise_scale = np.ascontiguousarray(drawn["noise_scale"])
    phase = np.ascontiguousarray(drawn["phase"])
    b.noise_scale = ffi.from_buffer("double[]", noise_scale)
    b.disturbance_phase_rad = ffi.from_buffer("double[]", phase)
    wind_scale = np.ascontiguousarray(drawn.get("wind_scale", np.ones(n)))
    turbulence_scale = np.ascontiguousarray(drawn.get("turbulence_scale", np.ones(n)))
    b.wind_scale = ffi.from_buffer("double[]", wind_scale)
    b.turbulence_scale = ffi.from_buffer("double[]", turbulence_scale)
    b.reference, b.reference_stride = cfg.reference, 0
    b.x0, b.x0_stride = ffi.from_buffer("double[]", x0), (0 if x0s is None else lib.OC_NX_PLANT)
    stop = ffi.new("int *")
    b.stop = stop

    n_threads = int(threads) if threads else (os.cpu_count() or 1)
    rows = cfg.n_steps // cfg.log_every + 1
    n_logged = 0 if log_every is None else (n if log_runs is None else max(0, min(int(log_runs), n)))
    _check_batch_memory(n, rows, n_logged)
    final = np.zeros((n, lib.OC_NX_PLANT))
    metrics = ffi.new("oc_run_metrics[]", n)
    log = np.zeros((n_logged, rows, lib.OC_LOG_NCOL)) if log_every is not None else None
    step = chunk or max(1, min(n, 1024))
    # Chunks: the logged runs first (their own chunks), then the rest; a chunk is one call into C.
    bounds = [(f, min(f + step, n_logged)) for f in range(0, n_logged, step)]
    bounds += [(f, min(f + step, n)) for f in range(n_logged, n, step)]
    c_seconds = 0.0
    with Progress(n, f"{sc.name} x {n}", enabled=progress) as bar:
        for first, last in bounds:
            count = last - first
            out_log = ffi.from_buffer("double[]", log[first:last]) if log is not None and first < n_logged else ffi.NULL
            t0 = time.perf_counter()
            status = interruptible(
                lambda first=first, last=last, count=count, out_log=out_log: lib.oc_batch_run(
                    cfg,
                    b,
                    first,
                    count,
                    ffi.from_buffer("double[]", final[first:last]),
                    metrics + first,
                    out_log,
                    n_threads,
                ),
                stop,
            )
            c_seconds += time.perf_counter() - t0
            if status == -2:  # a block refused a run: the runs' timings differ (a bug here, not bad input)
                raise RuntimeError(f"oc_batch_run refused runs {first}..{last - 1}")
            # status -1 (built without OpenMP: one thread) gives the same results, only slower
            bar.update(last)
    disturbance_on = keep[0] != ffi.NULL
    del keep, params, caches
    factors = {name: drawn["table"][:, col] for name, col in PERTURBABLE.items()}
    factors["sensor_noise"] = noise_scale
    factors["disturbance_phase"] = phase
    factors["wind_speed"] = wind_scale
    factors["turbulence_intensity"] = turbulence_scale
    noise_on = bool(cfg.noise_std_pos_m or cfg.noise_std_att_rad)
    meta = run_metadata(v, sc, fc, noise_on, disturbance_on)
    meta.update(
        n=n,
        seed=int(seed),
        perturb={k: list(val) for k, val in (perturb or Perturbation()).spec.items()},
        log_every=log_every,
    )
    return BatchResult(_metrics_arrays(metrics, n), seeds, factors, final, log, meta, c_seconds)


def sweep(
    path,
    engine: str = "local",
    address: str | None = None,
    workers: int | None = None,
    progress: bool = False,
    security=None,
) -> dict[str, np.ndarray]:
    """The table of a sweep file (:mod:`omnicopter.sweep`): a row per design point, each a Monte Carlo of the
    file's runs, locally or on Dask (``engine``, ``address``, ``workers``, ``security`` as in
    :func:`simulate_batch`)."""
    from .sweep import load_sweep, run_sweep

    return run_sweep(
        load_sweep(path), engine=engine, address=address, workers=workers, progress=progress, security=security
    )


__all__ = ["simulate_batch", "sweep", "BatchResult", "Perturbation", "PERTURBABLE", "run_seeds", "summarize"]
