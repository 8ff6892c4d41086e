"""Simulation speed: single closed-loop runs, batches, the reproduce job, and peer simulators.

    python benchmarks/simulation.py [--quick] [--json] [--peers] [--threads N]

Rows (ours always; peers with --peers, in a virtual environment this script creates at
benchmarks/.peers-venv with PyPI's rotorpy and crazyflow):
- single vehicle: the point-to-point closed loop with noise and disturbances, 20 s at 1 kHz RK4, one thread;
  time inside C, best of 30 runs. Baselines in the same run: our own open-loop plant stepped from a Python RK4 loop, and
  RotorPy (its quadrotor and SE3 controller, 20 s at 1 kHz, its scipy integrator).
- batched, N = 1, 100, 10,000, 100,000 (--quick: 1, 100, 1,000): vehicle-steps per second with all threads;
  runs of 20 s, except N = 100,000 whose runs last 2 s (the same work per step, a tenth of the wall time).
  Peer: crazyflow (its default drone, dynamics, integrator and default attitude controller, fused JAX steps,
  CPU), N = 1, 100, 10,000.
- wind (issue "Wind"): the N = 10,000 batch again with drag in still air, in a steady 3 m/s wind, and in that
  wind plus Dryden turbulence (the low-altitude model, W20 = 4 m/s, 50 Hz updates), each against its baseline
  measured in the same run (the drag's cost against no wind, the turbulence's against steady wind); and one
  900 s hover in that turbulence (time inside C).
- your own controller (issue "Bring your own controller"): the Gymnasium vector environment
  (``omnicopter/Hover-v0``, 4,096 environments, random actions) in environment steps per second, at the
  attitude-loop rate (one tick per step) and at its default 50 Hz (five ticks, 20 physics steps per step), beside
  crazyflow's ``DroneReachPos-v0`` vector environment (50 Hz) with --peers; and the overhead per call of a Python
  controller in ``simulate`` (a controller that returns a constant, against the built-in law's run).
- the floating-point limit (issue "Speed"): this machine's double-precision rate as NumPy's BLAS reaches it (a
  2,000 x 2,000 matrix product on the batch's threads), and the largest batch's rate in the same units, from the
  flops of a vehicle-step counted by hand (FLOPS_PER_VEHICLE_STEP).
- memory (issue "Speed"): a 100,000-run Monte Carlo without time series (--quick: 10,000; 2 s runs) in a fresh
  process: its peak resident memory, and what each run adds (against a 1,000-run batch's peak).
- `omnicopter reproduce` end to end, wall seconds (a subprocess: imports, design, the paper's runs, M2, wind, the
  nonlinear laws' 50,000-run region of attraction, figures, report).
The peers' quadrotors are not our vehicle: a speed ratio compares simulators at the same step rate and
duration, not the same physics.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # idle BLAS threads would compete with the batch threads

from omnicopter import load_scenario, model  # noqa: E402
from omnicopter.batch import simulate_batch  # noqa: E402

HERE = Path(__file__).resolve().parent
PEERS_VENV = HERE / ".peers-venv"
STEPS_20S = 20_000


def single(threads: int = 1, repeat: int = 30) -> float:
    # Best of 30 (0.2-0.4 s in all): this shared machine runs for stretches of several runs at half speed (5.5 ms
    # and 10-11 ms for the same run, in blocks, on 2026-12-19), which best of 5 often falls inside.
    best = min(
        simulate_batch("stevens2012", "point-to-point", seeds=[1], threads=threads).c_seconds for _ in range(repeat)
    )
    return STEPS_20S / best


def python_loop_baseline(seconds: float = 0.3) -> float:
    import numpy as np

    v = model.load_vehicle("stevens2012")
    W = model.hover_rotor_speeds(v)
    x = model.body_state((0, 0, -1))
    dt = 1e-3
    n = int(seconds / dt)
    t0 = time.perf_counter()
    for _ in range(n):
        k1 = model.state_derivative(v, x, W)
        k2 = model.state_derivative(v, x + 0.5 * dt * k1, W)
        k3 = model.state_derivative(v, x + 0.5 * dt * k2, W)
        k4 = model.state_derivative(v, x + dt * k3, W)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        x[6:10] /= np.linalg.norm(x[6:10])
    return n / (time.perf_counter() - t0)


#: The wind of the wind rows: steady 3 m/s plus the handbook's low-altitude turbulence at 1 m, W20 = 4 m/s.
WIND = {"mean_m_s": [0.0, 3.0, 0.0], "turbulence": "dryden", "altitude_m": 1.0, "w20_m_s": 4.0}


def batched(n: int, threads: int | None, wind: dict | None = None) -> tuple[float, float]:
    sc = load_scenario("point-to-point")
    if wind is not None:
        sc = sc.replace(wind=wind)
    duration = 2.0 if n >= 100_000 else sc.duration_s
    sc = sc.replace(duration_s=duration)
    res = simulate_batch("stevens2012", sc, n=n, seed=1, threads=threads)
    return n * duration * 1000 / res.c_seconds, duration


def vector_env(control_hz: float, n: int = 4096, steps: int = 100) -> float:
    import warnings

    import gymnasium
    import numpy as np

    import omnicopter.gym  # noqa: F401  (registers the environments)

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        envs = gymnasium.make_vec(
            "omnicopter/Hover-v0", num_envs=n, vectorization_mode="vector_entry_point", control_hz=control_hz
        )
    envs.reset(seed=0)
    rng = np.random.default_rng(0)
    actions = [rng.uniform(-1, 1, envs.action_space.shape).astype(np.float32) for _ in range(10)]
    best = 0.0
    for _ in range(3):
        t0 = time.perf_counter()
        for k in range(steps):
            envs.step(actions[k % 10])
        best = max(best, n * steps / (time.perf_counter() - t0))
    return best


def python_controller_overhead_us() -> float:
    from omnicopter import simulate

    v = model.load_vehicle("stevens2012")
    trim = model.hover_rotor_speeds(v)
    sc = load_scenario("hover")

    def constant(t, obs):
        return trim

    def wall(**kw) -> float:
        t0 = time.perf_counter()
        simulate(v, sc, seed=1, **kw)
        return time.perf_counter() - t0

    builtin = min(wall(controller="pd") for _ in range(3))
    ours = min(wall(controller=constant) for _ in range(3))
    calls = sc.duration_s * sc["rates"]["attitude_hz"]
    return (ours - builtin) / calls * 1e6


MC_MEMORY_SCRIPT = """
import resource, sys
from omnicopter import load_scenario
from omnicopter.batch import simulate_batch

def peak_kib():
    # VmHWM: this process's own high-water mark (ru_maxrss would start from the parent's at fork on Linux)
    try:
        with open("/proc/self/status") as fh:
            return int(next(line for line in fh if line.startswith("VmHWM")).split()[1])
    except (OSError, StopIteration):
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss

n = int(sys.argv[1])
simulate_batch("stevens2012", load_scenario("point-to-point").replace(duration_s=2.0), n=n, seed=1)
print(peak_kib(), peak_kib())
"""


def monte_carlo_memory(n: int, small: int = 1_000) -> tuple[float, float]:
    """Peak resident memory (MB) of a fresh process that flies an ``n``-run Monte Carlo without time series, and
    what each run adds (bytes): the peaks of ``n`` and of ``small`` runs, each in its own process, apart (the
    process's own peak after its imports can be above a small batch's, so a difference of peaks is the measure)."""

    def peak_kb(runs: int) -> int:
        out = subprocess.run(
            [sys.executable, "-c", MC_MEMORY_SCRIPT, str(runs)], check=True, capture_output=True, text=True
        ).stdout.split()
        return int(out[1])  # KiB

    big, little = peak_kb(n), peak_kb(small)
    return big / 1024.0, (big - little) * 1024.0 / (n - small)


#: Floating-point operations in one vehicle-step of the point-to-point batch (fused multiply-adds counted as two),
#: counted by hand from the C kernels: docs/performance.md, "How far from the machine's limit".
FLOPS_PER_VEHICLE_STEP = 943

GEMM = """
import time, numpy as np
n = 2000
a, b = np.random.default_rng(0).random((n, n)), np.random.default_rng(1).random((n, n))
a @ b
times = []
for _ in range(3):
    t0 = time.perf_counter()
    a @ b
    times.append(time.perf_counter() - t0)
print(2 * n**3 / min(times) / 1e9)
"""


def machine_gflops(threads: int) -> float:
    """The machine's double-precision rate as its BLAS reaches it: a 2,000 x 2,000 matrix product (2 n^3 flops),
    best of three, on ``threads`` threads (a subprocess: the BLAS reads its thread count once, at load)."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS=str(threads), OMP_NUM_THREADS=str(threads))
    out = subprocess.run([sys.executable, "-c", GEMM], check=True, capture_output=True, text=True, env=env)
    return float(out.stdout)


def reproduce_wall() -> float:
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "omnicopter", "reproduce", "--out", tmp], check=True, capture_output=True)
        return time.perf_counter() - t0


def peers_python() -> Path:
    py = PEERS_VENV / "bin" / "python"
    if not py.exists():
        subprocess.run([sys.executable, "-m", "venv", str(PEERS_VENV)], check=True)
        subprocess.run([str(py), "-m", "pip", "install", "--quiet", "rotorpy", "crazyflow"], check=True)
    return py


def run_peer(py: Path, script: str, *args: str) -> list[dict]:
    out = subprocess.run([str(py), str(HERE / "peers" / script), *args], capture_output=True, text=True, timeout=3000)
    if out.returncode != 0:
        raise RuntimeError(f"{script} failed: {out.stderr.strip().splitlines()[-1:]}")
    return [json.loads(line) for line in out.stdout.splitlines() if line.startswith("{")]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="our rows only, smaller N (under a minute)")
    ap.add_argument("--json", action="store_true", help="print the table as one JSON object")
    ap.add_argument("--peers", action="store_true", help="also measure RotorPy and crazyflow (creates a venv)")
    ap.add_argument("--threads", type=int, default=os.cpu_count(), help="threads for the batched rows")
    args = ap.parse_args()

    rows = []
    ours = single()
    base = max(python_loop_baseline() for _ in range(3))  # best of three: one 0.3 s window is easily disturbed
    rows.append(
        {
            "row": "single vehicle, point-to-point closed loop, 20 s @ 1 kHz, 1 thread",
            "unit": "steps/s",
            "ours": ours,
            "target": 5e6,
            "baseline": base,
            "baseline_name": "our plant from a Python RK4 loop (open loop)",
        }
    )
    sizes = (1, 100, 1000) if args.quick else (1, 100, 10_000, 100_000)
    for n in sizes:
        speed, duration = batched(n, args.threads)
        rows.append(
            {
                "row": f"batched N = {n:,}, {duration:g} s runs, {args.threads} threads",
                "unit": "vehicle-steps/s",
                "ours": speed,
                "target": 25e6 if n >= 10_000 else None,
                "n": n,
            }
        )
    # how far the largest batch is from what this machine's floating-point units give a dense kernel
    gflops = machine_gflops(args.threads)
    largest = next(r for r in reversed(rows) if r.get("n") in (1000, 10_000))
    rows.append(
        {
            "row": f"machine: NumPy's BLAS, 2,000 x 2,000 matrix product, {args.threads} threads",
            "unit": "GFLOP/s",
            "ours": gflops,
        }
    )
    rows.append(
        {
            "row": f"batched N = {largest['n']:,} in flops ({FLOPS_PER_VEHICLE_STEP:,} a vehicle-step, counted)",
            "unit": "GFLOP/s",
            "ours": largest["ours"] * FLOPS_PER_VEHICLE_STEP / 1e9,
            "baseline": gflops,
            "baseline_name": "the matrix product's rate, this run",
        }
    )
    n_wind = 1000 if args.quick else 10_000
    # interleaved, best of three each: on a shared machine one batch's speed varies by 20 % from run to run
    variants = {"plain": None, "steady": {"mean_m_s": WIND["mean_m_s"]}, "still": {}, "turbulent": WIND}
    best = dict.fromkeys(variants, 0.0)
    for _ in range(3):
        for name, wind in variants.items():
            best[name] = max(best[name], batched(n_wind, args.threads, wind)[0])
    plain, steady, still, turbulent = (best[k] for k in ("plain", "steady", "still", "turbulent"))
    for label, speed, base, base_name in (
        ("drag in still air", still, plain, "the same batch without wind, this run"),
        ("3 m/s steady wind", steady, plain, "the same batch without wind, this run"),
        ("3 m/s wind + Dryden turbulence", turbulent, steady, "the same batch in steady wind: the turbulence's cost"),
    ):
        rows.append(
            {
                "row": f"batched N = {n_wind:,} with {label}, {args.threads} threads",
                "unit": "vehicle-steps/s",
                "ours": speed,
                "baseline": base,
                "baseline_name": base_name,
                "runs": n_wind,  # not "n": crazyflow's rows are matched by n
            }
        )
    for hz in (250.0, 50.0):
        rows.append(
            {
                "row": f"Gymnasium vector env, 4,096 envs, random actions, {hz:g} Hz steps",
                "unit": "env-steps/s",
                "ours": vector_env(hz),
                "target": 5e5,
                "gym_hz": hz,
            }
        )
    rows.append(
        {
            "row": "Python controller in simulate(): overhead per call",
            "unit": "us",
            "ours": python_controller_overhead_us(),
        }
    )
    hover = load_scenario("hover").replace(duration_s=900.0, wind=WIND)
    rows.append(
        {
            "row": "one 900 s hover in Dryden turbulence, time in C",
            "unit": "s",
            "ours": min(simulate_batch("stevens2012", hover, seeds=[1]).c_seconds for _ in range(3)),
            "target": 1.0,
        }
    )
    n_mc = 10_000 if args.quick else 100_000
    peak_mb, per_run = monte_carlo_memory(n_mc)
    rows.append(
        {
            "row": f"Monte Carlo of {n_mc:,} runs without time series: peak resident memory",
            "unit": "MB",
            "ours": peak_mb,
            "target": 200.0,
        }
    )
    rows.append({"row": "... what each run adds", "unit": "B", "ours": per_run, "target": 1024.0})
    if not args.quick:
        rows.append({"row": "omnicopter reproduce, end to end", "unit": "s", "ours": reproduce_wall(), "target": 60.0})
    if args.peers and not args.quick:
        py = peers_python()
        rp = run_peer(py, "rotorpy_p2p.py", "20")[0]
        rows[0]["peer"], rows[0]["peer_name"] = rp["steps_per_s"], "RotorPy (quadrotor, SE3, scipy RK45 per step)"
        cf = {r["n"]: r for r in run_peer(py, "crazyflow_batch.py", "20", "1,100,10000")}
        for r in rows:
            if r.get("n") in cf:
                r["peer"], r["peer_name"] = cf[r["n"]]["vehicle_steps_per_s"], "crazyflow (quadrotor, JAX, CPU)"
        cf_gym = run_peer(py, "crazyflow_gym.py", "4096", "200")[0]
        for r in rows:
            if r.get("gym_hz") == 50.0:
                r["peer"], r["peer_name"] = cf_gym["env_steps_per_s"], "crazyflow DroneReachPos-v0 (50 Hz, JAX, CPU)"

    machine = (
        f"{platform.machine()}, {os.cpu_count()} cores, {platform.processor() or 'cpu'}, "
        f"Python {platform.python_version()}"
    )
    if args.json:
        print(json.dumps({"machine": machine, "rows": rows}))
        return
    print(f"omnicopter simulation speed on {machine}")
    print(f"{'row':<66}{'ours':>14}{'target':>10}{'ratio':>8}  vs (ratio = ours / theirs)")
    for r in rows:
        target = (
            ""
            if r.get("target") is None
            else (f"{r['target']:.0f} {r['unit']}" if r["unit"] in ("s", "MB", "B") else f"{r['target'] / 1e6:g}M")
        )
        ours_s = {
            "s": f"{r['ours']:.2f} s",
            "us": f"{r['ours']:.1f} us",
            "MB": f"{r['ours']:.0f} MB",
            "B": f"{r['ours']:.0f} B",
            "GFLOP/s": f"{r['ours']:.1f} GFLOP/s",
        }.get(r["unit"], f"{r['ours']:,.0f}")
        ref = r.get("peer") or r.get("baseline")
        ratio = f"{r['ours'] / ref:.1f}" if ref else ""
        vs = r.get("peer_name") or r.get("baseline_name") or ""
        print(f"{r['row']:<66}{ours_s:>14}{target:>10}{ratio:>8}  {vs}")
        if r.get("peer") and r.get("baseline"):
            print(f"{'':<66}{'':>14}{'':>10}{r['ours'] / r['baseline']:>8.1f}  {r['baseline_name']}")


if __name__ == "__main__":
    main()
