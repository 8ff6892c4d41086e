"""The Dask engine against the local one on this machine: wall time of the same Monte Carlo (identical results)
with the local engine (threads) and on a local Dask cluster of 1 and 2 worker processes, and the per-chunk
overhead (many one-run chunks of a short scenario against the same runs locally).

    python benchmarks/dask_engine.py [--n 2000]
"""

from __future__ import annotations

import argparse
import os
import time

import distributed
import numpy as np

from omnicopter import load_scenario
from omnicopter.batch import simulate_batch


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2000)
    n = ap.parse_args().n
    print(f"{os.cpu_count()} cores; point-to-point, 20 s runs, n = {n}")
    t0 = time.perf_counter()
    local = simulate_batch("stevens2012", "point-to-point", n=n, seed=1)
    t_local = time.perf_counter() - t0
    print(f"{'local engine, all cores':<40}{t_local:8.2f} s")
    for workers in (1, 2):
        cluster = distributed.LocalCluster(
            n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
        )
        client = distributed.Client(cluster)
        t0 = time.perf_counter()
        remote = simulate_batch("stevens2012", "point-to-point", n=n, seed=1, engine="dask", client=client)
        t = time.perf_counter() - t0
        assert np.array_equal(local.metrics["rms_tracking_error_m"], remote.metrics["rms_tracking_error_m"])
        print(f"{f'dask, {workers} local worker(s), default chunks':<40}{t:8.2f} s   x{t_local / t:.2f} of local")
        if workers == 2:
            short = load_scenario("hover").replace(duration_s=0.01)
            runs = 200
            t0 = time.perf_counter()
            simulate_batch("stevens2012", short, n=runs, seed=1)
            base = time.perf_counter() - t0
            t0 = time.perf_counter()
            simulate_batch("stevens2012", short, n=runs, seed=1, engine="dask", client=client, chunk_runs=1)
            t = time.perf_counter() - t0
            print(f"{'per-chunk overhead (200 one-run chunks)':<40}{1e3 * (t - base) / runs:8.2f} ms")
        client.close()
        cluster.close()


if __name__ == "__main__":
    main()
