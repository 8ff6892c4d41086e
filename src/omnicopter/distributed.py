"""Batches on a Dask cluster: the runs of :func:`omnicopter.batch.simulate_batch` split into chunks, each chunk
one ``simulate_batch`` on a worker, gathered in order.

A run's result depends on its seed and its perturbation factors only (the C batch is bit-reproducible across
threads, blocks and CPUs), and the driver derives both from the master seed exactly as the local engine does
before splitting: the tables are the same bytes whatever the number of workers or chunks. A chunk whose worker
dies is recomputed by the scheduler (Dask reschedules a lost worker's tasks) and a chunk that raises is retried
(``RETRIES``); a run that diverges is a result like any other, reported in its row. Needs ``dask[distributed]``
(``pip install 'omnicopter[dask]'``).
"""

from __future__ import annotations

import math
import time

import numpy as np

from .progress import Progress

#: Times a chunk that raised is submitted again before the batch fails.
RETRIES = 2


def _client(address: str | None, workers: int | None):
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise ImportError("the Dask engine needs dask[distributed]: pip install 'omnicopter[dask]'") from None
    if address:
        return Client(address), None
    cluster = LocalCluster(n_workers=int(workers or 2), threads_per_worker=1, processes=True, dashboard_address=None)
    return Client(cluster), cluster


def _chunk(v, sc, seeds, drawn, options):
    """One chunk on a worker: one thread in C (the workers are the parallelism)."""
    from .batch import fly

    return fly(v, sc, seeds, drawn, threads=1, **options)


def chunks(n: int, chunk_runs: int) -> list[tuple[int, int]]:
    """The runs [first, last) of each chunk."""
    return [(f, min(f + chunk_runs, n)) for f in range(0, n, chunk_runs)]


def run_on_dask(
    v,
    sc,
    seeds: np.ndarray,
    drawn: dict,
    options: dict,
    *,
    address=None,
    workers=None,
    chunk_runs=None,
    progress=False,
    client=None,
):
    """The batch of ``seeds`` on Dask; see :func:`omnicopter.batch.simulate_batch` (``engine="dask"``).
    ``client``: an open ``distributed.Client`` to use (left open), instead of ``address`` or a local cluster."""
    from distributed import as_completed

    from .batch import BatchResult

    n = len(seeds)
    if workers is not None and int(workers) < 1:
        raise ValueError(f"workers must be >= 1, got {workers}")
    if chunk_runs is None:
        chunk_runs = max(64, math.ceil(n / (4 * int(workers or 2))))
    if int(chunk_runs) < 1:
        raise ValueError(f"chunk_runs must be >= 1, got {chunk_runs}")
    parts = chunks(n, int(chunk_runs))
    log_runs = options.get("log_runs")
    own = client is None
    cluster = None
    if own:
        client, cluster = _client(address, workers)
    t0 = time.perf_counter()
    try:
        futures = {}
        for first, last in parts:
            opts = dict(options)
            if options.get("log_every") is not None:  # the first log_runs runs keep their time series, as locally
                total = n if log_runs is None else int(log_runs)
                opts["log_runs"] = max(0, min(last, total) - first)
            piece = {k: val[first:last] for k, val in drawn.items()}
            fut = client.submit(_chunk, v, sc, seeds[first:last], piece, opts, retries=RETRIES, pure=False)
            futures[fut] = first
        results = {}
        with Progress(len(parts), f"{sc.name} x {n} on Dask", enabled=progress) as bar:
            for done, fut in enumerate(as_completed(futures), 1):
                results[futures[fut]] = fut.result()
                bar.update(done)
    finally:
        if own:
            client.close()
            if cluster is not None:
                cluster.close()
    ordered = [results[first] for first, _ in parts]
    logs = [r.log for r in ordered if r.log is not None and len(r.log)]
    metrics = {k: np.concatenate([r.metrics[k] for r in ordered]) for k in ordered[0].metrics}
    factors = {k: np.concatenate([r.factors[k] for r in ordered]) for k in ordered[0].factors}
    meta = dict(ordered[0].metadata)
    meta["n"] = n
    log = np.concatenate(logs) if logs else (None if options.get("log_every") is None else ordered[0].log)
    out = BatchResult(
        metrics,
        np.concatenate([r.seeds for r in ordered]),
        factors,
        np.concatenate([r.final_state for r in ordered]),
        log,
        meta,
        sum(r.c_seconds for r in ordered),
    )
    out.wall_seconds = time.perf_counter() - t0  # type: ignore[attr-defined]
    return out
