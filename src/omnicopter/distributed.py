"""Batches on a Dask cluster: the runs of :func:`omnicopter.batch.simulate_batch` split into chunks, each chunk
one ``simulate_batch`` on a worker, gathered in order.

A run's result depends on its seed and its perturbation factors only (the C batch is bit-reproducible across
threads, blocks and CPUs), and the driver derives both from the master seed exactly as the local engine does
before splitting: the tables are the same bytes whatever the number of workers or chunks. A chunk whose worker
dies is recomputed by the scheduler (Dask reschedules a lost worker's tasks) and a chunk that raises is retried
(``RETRIES``); a run that diverges is a result like any other, reported in its row. Needs ``dask[distributed]``
(``pip install 'omnicopter[dask]'``).

The local cluster that ``workers`` starts listens on 127.0.0.1 only (scheduler, nannies, workers, and their HTTP
servers, which serve no page), speaks mutual TLS (in-memory credentials of its own when ``cryptography`` is
installed, or the ``security`` given) so that another user of the machine cannot submit work to it, and is closed
with the batch: normally, on an error, on Ctrl-C (the CLI turns SIGTERM and SIGHUP into one); its worker processes
also exit by themselves if the driver dies (they watch the process that started them). A ``tls://`` scheduler
needs ``security`` (docs/montecarlo.md, "Shared machines").
"""

from __future__ import annotations

import math
import time
from contextlib import contextmanager, nullcontext

import numpy as np

from .progress import Progress

#: Times a chunk that raised is submitted again before the batch fails.
RETRIES = 2


#: The one interface the local cluster listens on: nothing off this machine can reach it.
LOOPBACK = "127.0.0.1"


def _distributed():
    try:
        import distributed
    except ImportError:
        raise ImportError("the Dask engine needs dask[distributed]: pip install 'omnicopter[dask]'") from None
    return distributed


def tls_security(ca_file, cert, key=None):
    """A ``distributed.security.Security`` for mutual TLS from PEM files: every role (this client, a local
    cluster's scheduler and workers) presents ``cert`` (with ``key``, or the key inside ``cert``'s file) and trusts
    only certificates that ``ca_file`` signed. The files are loaded here, so a missing, unreadable or wrong one is
    a ``ValueError`` naming it now, not a failed connection later."""
    import ssl

    _distributed()
    from distributed.security import Security

    files = {"CA file": ca_file, "certificate": cert, "key": key}
    for what, path in files.items():
        if path is None:
            continue
        try:
            with open(path, "rb") as fh:
                fh.read(1)
        except OSError as exc:
            raise ValueError(f"TLS {what} {path}: cannot be read ({exc.strerror or exc})") from None
    ca, cert, key = (None if p is None else str(p) for p in files.values())
    roles = {
        f"tls_{role}_{part}": value
        for role in ("client", "scheduler", "worker")
        for part, value in (("cert", cert), ("key", key))
    }
    sec = Security(require_encryption=True, tls_ca_file=ca, **roles)
    try:
        sec.get_connection_args("client")  # loads the CA, the certificate and its key
    except ssl.SSLError as exc:
        raise ValueError(
            f"TLS files {ca}, {cert}{'' if key is None else ', ' + key}: not a PEM CA, certificate and matching key "
            f"({exc.reason or exc})"
        ) from None
    return sec


def _local_security():
    """A local cluster's own credentials: a self-signed certificate and key made now, held in memory and passed to
    the worker processes it starts (Dask writes them only to load them, into a private temporary folder it removes
    at once); without ``cryptography``, Dask's configured security (by default none: plain TCP, on loopback)."""
    from distributed.security import Security

    try:
        import cryptography  # noqa: F401
    except ImportError:
        return Security()
    return Security.temporary()


def _check_tls_address(address: str, security) -> None:
    if not str(address).startswith("tls://"):
        return
    from distributed.security import Security

    sec = Security() if security is None else security  # None: Dask's configuration
    if not (getattr(sec, "tls_ca_file", None) and getattr(sec, "tls_client_cert", None)):
        raise ValueError(
            f"the scheduler {address} speaks TLS: give security= (omnicopter.distributed.tls_security(ca_file, "
            "cert, key)), docs/montecarlo.md 'Shared machines'"
        )


def _client(address: str | None, workers: int | None, security=None):
    """A client of the scheduler at ``address``, or of a local cluster of ``workers`` processes that it starts
    (returned too, for closing): loopback only, TLS with ``security`` or credentials of its own."""
    distributed = _distributed()
    if address:
        _check_tls_address(address, security)
        return distributed.Client(address, security=security), None
    sec = _local_security() if security is None else security
    import dask

    # no HTTP pages (health, metrics, the scheduler's info pages with the workers' logs): the HTTP servers that
    # Dask starts anyway answer 404, and the scheduler's takes a free port rather than 8787
    with dask.config.set({"distributed.scheduler.http.routes": [], "distributed.worker.http.routes": []}):
        cluster = distributed.LocalCluster(
            n_workers=int(workers or 2),
            threads_per_worker=1,
            processes=True,
            host=LOOPBACK,
            protocol="tls://" if sec.require_encryption else "tcp://",
            security=sec,
            dashboard_address=None,
            scheduler_kwargs={"dashboard_address": f"{LOOPBACK}:0"},
            preload=[__name__],  # dask_setup below, in each worker process
        )
    try:
        return distributed.Client(cluster, security=sec), cluster
    except BaseException:
        cluster.close()
        raise


def dask_setup(worker) -> None:
    """Dask's preload hook, run in each worker process of the local cluster as it starts: Ctrl-C at a terminal
    reaches the whole process group, and the driver alone answers it (closing the cluster, its workers with it),
    so the workers ignore SIGINT instead of dying half-way and being restarted by their nannies."""
    import signal
    import threading

    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)


@contextmanager
def connected(address: str | None = None, workers: int | None = None, security=None):
    """A client for the span of the ``with``: of ``address``, or of a local cluster started for it; the client and
    the cluster (its scheduler and worker processes) are closed when the block ends, however it ends (an error,
    Ctrl-C, the CLI's SIGTERM)."""
    client, cluster = _client(address, workers, security)
    try:
        yield client
    finally:
        try:
            client.close()
        finally:
            if cluster is not None:
                cluster.close()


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
    security=None,
):
    """The batch of ``seeds`` on Dask; see :func:`omnicopter.batch.simulate_batch` (``engine="dask"``).
    ``client``: an open ``distributed.Client`` to use (left open), instead of ``address`` or a local cluster;
    ``security``: a ``distributed.security.Security`` (:func:`tls_security`) for either."""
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
    session = nullcontext(client) if client is not None else connected(address, workers, security)
    with session as client:  # an own cluster is gone when this block is left, however it is left
        t0 = time.perf_counter()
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
