"""Monte Carlo and sweeps on Dask (the ``dask`` extra): the same tables as the local engine whatever the
workers or chunks, a worker killed mid-run survived, a sweep's table equal to its points run one by one; the
local cluster on loopback only, closed to strangers and gone with its command; TLS clusters."""

import datetime
import importlib.util
import ipaddress
import itertools
import os
import shutil
import signal
import socket
import ssl
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request

import numpy as np
import pytest
from command_line import run_cli

distributed = pytest.importorskip("distributed")

import psutil  # noqa: E402  (a dependency of distributed)

from omnicopter.batch import simulate_batch  # noqa: E402
from omnicopter.cli import main  # noqa: E402
from omnicopter.distributed import connected, tls_security  # noqa: E402
from omnicopter.sweep import STATS, load_sweep, run_sweep  # noqa: E402

#: The local cluster's own TLS credentials need the cryptography package; without it, plain TCP on loopback.
OWN_TLS = importlib.util.find_spec("cryptography") is not None


@pytest.fixture(scope="module")
def cluster():
    c = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = distributed.Client(c)
    yield c, client
    client.close()
    c.close()


def _same(a, b):
    for k in a.metrics:
        np.testing.assert_array_equal(a.metrics[k], b.metrics[k], err_msg=k)
    np.testing.assert_array_equal(a.seeds, b.seeds)
    np.testing.assert_array_equal(a.final_state, b.final_state)
    for k in a.factors:
        np.testing.assert_array_equal(a.factors[k], b.factors[k], err_msg=k)
    assert a.metadata == b.metadata


@pytest.mark.parametrize("chunk_runs", [7, 64])
def test_dask_gives_the_local_results_bit_for_bit(cluster, chunk_runs):
    kw = dict(
        n=150,
        seed=9,
        perturb={"mass": ("normal", 0.05), "disturbance_phase": ("uniform", None)},
        log_every=5,
        log_runs=40,
    )
    local = simulate_batch("stevens2012", "hover", **kw)
    remote = simulate_batch("stevens2012", "hover", engine="dask", client=cluster[1], chunk_runs=chunk_runs, **kw)
    _same(local, remote)
    np.testing.assert_array_equal(local.log, remote.log)


def test_a_worker_killed_mid_run_is_survived(cluster):
    c, client = cluster
    kw = dict(n=800, seed=3)
    local = simulate_batch("stevens2012", "point-to-point", **kw)
    pids = [w.process.pid for w in c.workers.values()]
    killed_at = []

    def kill_one():
        time.sleep(0.4)
        os.kill(pids[0], signal.SIGKILL)
        killed_at.append(time.perf_counter())

    killer = threading.Thread(target=kill_one)
    t0 = time.perf_counter()
    killer.start()
    remote = simulate_batch("stevens2012", "point-to-point", engine="dask", client=client, chunk_runs=8, **kw)
    done = time.perf_counter()
    killer.join()
    assert killed_at and killed_at[0] < done, "the worker was killed after the batch ended: make the batch longer"
    assert done - t0 > 0.4
    _same(local, remote)


def test_the_command_line_writes_the_same_bytes(tmp_path):
    outs = []
    for extra in ([], ["--engine", "dask", "--workers", "2", "--chunk-runs", "25"]):
        out = tmp_path / ("dask" if extra else "local")
        res = run_cli(
            "montecarlo", "hover", "-n", "100", "--seed", "5", "--no-plots", "--quiet", "--out", str(out), *extra
        )
        assert res.returncode == 0, res.stderr
        outs.append(out)
    for name in ("runs.parquet", "summary.json"):
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes(), name


SWEEP = """
scenario = "disturbance-rejection"
runs = 12
seed = 4
design = "grid"
metric = "peak_roll_deg"
plot = ["scenario.controller.mode", "vehicle.mass_kg"]

[[parameter]]
name = "scenario.controller.mode"
values = ["m1", "m2"]

[[parameter]]
name = "vehicle.mass_kg"
values = [0.95, 1.1]
"""


def test_a_sweep_is_its_points_run_one_by_one(tmp_path, cluster):
    path = tmp_path / "s.toml"
    path.write_text(SWEEP)
    s = load_sweep(path)
    table = run_sweep(s)
    assert list(table["scenario.controller.mode"]) == ["m1", "m1", "m2", "m2"]
    assert list(table["vehicle.mass_kg"]) == [0.95, 1.1, 0.95, 1.1]
    for k, point in enumerate(s.design_points()):
        v, sc = s.apply(point)
        assert v.mass_kg == point["vehicle.mass_kg"] and sc.mode == point["scenario.controller.mode"]
        one = simulate_batch(v, sc, n=12, seed=4)
        ok = ~one.metrics["diverged"]
        x = one.metrics["rms_tracking_error_m"][ok]
        assert table["rms_tracking_error_m_median"][k] == np.median(x)
        assert table["rms_tracking_error_m_mean"][k] == pytest.approx(x.mean(), rel=1e-15)
    assert {f"peak_roll_deg_{stat}" for stat in STATS} <= set(table)
    # M2 holds the vehicle level under the same pushes
    assert np.all(table["peak_roll_deg_median"][2:] < table["peak_roll_deg_median"][:2] / 4)


def test_bad_sweep_files_name_the_field(tmp_path):
    cases = {
        'name = "scenario.controller.mode"\nvalues = ["m3"]': "parameter scenario.controller.mode",
        'name = "wind.speed"\nvalues = [1]': "parameter[0].name",
        'name = "vehicle.mass_kg"\nvalues = []': "parameter[0].values",
        'name = "vehicle.mass_kg"\nvalues = [-1.0]': "parameter vehicle.mass_kg",
    }
    head = 'scenario = "hover"\nruns = 2\n\n[[parameter]]\n'
    for body, field in cases.items():
        path = tmp_path / "bad.toml"
        path.write_text(head + body + "\n")
        res = run_cli("sweep", str(path), "--out", str(tmp_path / "o"))
        assert res.returncode == 2 and field in res.stderr and len(res.stderr.strip().splitlines()) == 1, res.stderr
        assert not (tmp_path / "o").exists()


def test_a_random_design_is_drawn_from_the_seed_within_its_ranges(tmp_path):
    from omnicopter.batch import sweep

    path = tmp_path / "r.toml"
    path.write_text(
        'scenario = "hover"\nruns = 3\nseed = 8\ndesign = "random"\npoints = 5\n\n'
        '[[parameter]]\nname = "vehicle.mass_kg"\nrange = [0.9, 1.2]\n\n'
        '[[parameter]]\nname = "scenario.controller.mode"\nvalues = ["m1", "m2"]\n'
    )
    a, b = load_sweep(path).design_points(), load_sweep(path).design_points()
    assert a == b and len(a) == 5
    assert all(0.9 <= p["vehicle.mass_kg"] <= 1.2 and p["scenario.controller.mode"] in ("m1", "m2") for p in a)
    table = sweep(path)
    np.testing.assert_array_equal(table["vehicle.mass_kg"], [p["vehicle.mass_kg"] for p in a])


# ---- shared machines: loopback only, nothing let in, nothing left behind ----


def _pem_files(folder):
    """PEM files made now: a CA (ca.pem), a certificate it signed for every role with its key (cert.pem, key.pem),
    and a stranger's self-signed certificate and key (other.pem, other-key.pem). With the cryptography package, or
    with the openssl command of docs/montecarlo.md. The extensions are those Python 3.13's strict checks want."""
    names = ("ca.pem", "cert.pem", "key.pem", "other.pem", "other-key.pem")
    files = {n: folder / n for n in names}
    try:
        from cryptography import x509
        from cryptography.hazmat.primitives import hashes, serialization
        from cryptography.hazmat.primitives.asymmetric import ec
        from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID
    except ImportError:
        if shutil.which("openssl") is None:
            pytest.skip("neither the cryptography package nor openssl to make certificates")
        ec_key = ["-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-noenc", "-days", "1"]
        leaf = ["-addext", "basicConstraints=critical,CA:FALSE", "-addext", "keyUsage=critical,digitalSignature"]
        leaf += ["-addext", "extendedKeyUsage=serverAuth,clientAuth"]
        for cmd in (
            [*ec_key, "-subj", "/CN=test CA", "-addext", "keyUsage=critical,keyCertSign,cRLSign"]
            + ["-keyout", folder / "ca-key.pem", "-out", files["ca.pem"]],
            [*ec_key, "-subj", "/CN=test", "-CA", files["ca.pem"], "-CAkey", folder / "ca-key.pem", *leaf]
            + ["-keyout", files["key.pem"], "-out", files["cert.pem"]],
            [*ec_key, "-subj", "/CN=stranger", *leaf, "-keyout", files["other-key.pem"], "-out", files["other.pem"]],
        ):
            subprocess.run(["openssl", "req", "-x509", *map(str, cmd)], check=True, capture_output=True)
        return files
    now = datetime.datetime.now(datetime.UTC)

    def cert(cn, key, issuer=None, issuer_key=None):
        ca = issuer is None and cn.endswith("CA")
        b = (
            x509.CertificateBuilder()
            .subject_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, cn)]))
            .issuer_name(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, issuer or cn)]))
            .public_key(key.public_key())
            .serial_number(x509.random_serial_number())
            .not_valid_before(now - datetime.timedelta(minutes=5))
            .not_valid_after(now + datetime.timedelta(days=1))
            .add_extension(x509.BasicConstraints(ca=ca, path_length=None), critical=True)
            .add_extension(x509.SubjectKeyIdentifier.from_public_key(key.public_key()), critical=False)
            .add_extension(
                x509.AuthorityKeyIdentifier.from_issuer_public_key((issuer_key or key).public_key()), critical=False
            )
            .add_extension(
                x509.KeyUsage(not ca, False, False, False, False, ca, ca, False, False), critical=True
            )  # digital_signature for a leaf; key_cert_sign and crl_sign for the CA
        )
        if not ca:
            b = b.add_extension(
                x509.ExtendedKeyUsage([ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH]),
                critical=False,
            ).add_extension(
                x509.SubjectAlternativeName([x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]), critical=False
            )
        return b.sign(issuer_key or key, hashes.SHA256()).public_bytes(serialization.Encoding.PEM)

    def pem(key):
        return key.private_bytes(
            serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8, serialization.NoEncryption()
        )

    ca_key, key, other_key = (ec.generate_private_key(ec.SECP256R1()) for _ in range(3))
    files["ca.pem"].write_bytes(cert("test CA", ca_key))
    files["cert.pem"].write_bytes(cert("test", key, "test CA", ca_key))
    files["key.pem"].write_bytes(pem(key))
    files["other.pem"].write_bytes(cert("stranger", other_key))
    files["other-key.pem"].write_bytes(pem(other_key))
    return files


@pytest.fixture(scope="module")
def pem(tmp_path_factory):
    return _pem_files(tmp_path_factory.mktemp("pem"))


def _strangers(pem):
    """What another user could try: plain TCP, TLS without a certificate, TLS with a certificate of their own
    (trusting any server, so that only the server's refusal stops them)."""
    out = {"plain TCP": None}
    for name, chain in (("TLS, no certificate", None), ("TLS, own certificate", ("other.pem", "other-key.pem"))):
        ctx = ssl.create_default_context()
        ctx.check_hostname = False
        ctx.verify_mode = ssl.CERT_NONE
        if chain:
            ctx.load_cert_chain(pem[chain[0]], pem[chain[1]])
        out[name] = ctx
    return out


def _refused(address: str, ctx, wait=2.0) -> bool:
    """Whether the comm at ``address`` (tls://HOST:PORT) hangs up on a connection made with ``ctx`` (None: plain
    TCP) before it says anything: a refused TLS handshake, or a reset. An accepted one waits ``wait`` s for the
    Dask handshake, so this is False then."""
    host, port = address.split("://")[1].rsplit(":", 1)
    with socket.create_connection((host, int(port)), timeout=wait) as raw:
        try:
            if ctx is None:
                raw.sendall(b"\x00" * 16)
                return raw.recv(1) == b""
            with ctx.wrap_socket(raw) as s:  # TLS 1.3: the server's verdict on our certificate comes with a read
                s.sendall(b"\x00" * 16)
                return s.recv(1) == b""
        except (ssl.SSLError, ConnectionError):
            return True
        except TimeoutError:
            return False


def _comm_addresses(client) -> list[str]:
    """The scheduler's, every worker's and every nanny's address."""
    info = client.scheduler_info()
    workers = info["workers"]
    return [info["address"], *workers, *(w["nanny"] for w in workers.values() if w.get("nanny"))]


def test_the_local_cluster_is_on_loopback_and_refuses_strangers(pem):
    with connected(workers=2) as client:
        addresses = _comm_addresses(client)
        assert len(addresses) == 5, addresses  # scheduler, 2 workers, 2 nannies
        protocol = "tls" if OWN_TLS else "tcp"
        assert all(a.startswith(f"{protocol}://127.0.0.1:") for a in addresses), addresses
        if OWN_TLS:  # in-memory credentials of its own: another user of this machine cannot submit work
            for a in addresses:
                for name, ctx in _strangers(pem).items():
                    assert _refused(a, ctx), (a, name)
        assert client.submit(sum, [1, 2]).result() == 3
        # the HTTP servers Dask starts anyway serve nothing: no info pages (workers' logs), health or metrics
        ports = [
            client.cluster.scheduler.http_server.port,
            *client.run(lambda dask_worker: dask_worker.http_server.port).values(),
        ]
        for port, page in itertools.product(ports, ("health", "metrics", "info/main/workers.html")):
            with pytest.raises(urllib.error.HTTPError) as info:
                urllib.request.urlopen(f"http://127.0.0.1:{port}/{page}", timeout=5)
            assert info.value.code == 404, (port, page)


def _watch(args, *, signal_after=None, timeout=120):
    """Run the command line; while it runs, record its processes (with their start times) and the addresses they
    listen on. ``signal_after``: SIGTERM that many seconds after two of its child processes listen (the workers).
    Returns the exit status, stderr, the processes seen, the listening IPs, the child processes that listened."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "omnicopter.cli", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    root = psutil.Process(proc.pid)
    seen: dict[int, float] = {}
    listening: set[tuple[int, str]] = set()
    workers_up = None
    t_end = time.monotonic() + timeout
    while proc.poll() is None and time.monotonic() < t_end:
        try:
            for p in [root, *root.children(recursive=True)]:
                seen.setdefault(p.pid, p.create_time())
                for c in p.net_connections(kind="inet"):
                    if c.status == psutil.CONN_LISTEN:
                        listening.add((p.pid, c.laddr.ip))
        except psutil.Error:  # a process that ended while looked at
            pass
        if workers_up is None and len({pid for pid, _ in listening if pid != proc.pid}) >= 2:
            workers_up = time.monotonic()
        if signal_after is not None and workers_up is not None and time.monotonic() > workers_up + signal_after:
            proc.send_signal(signal.SIGTERM)
            signal_after = None
        time.sleep(0.05)
    _, err = proc.communicate(timeout=30)
    listeners = {pid for pid, _ in listening if pid != proc.pid}
    return proc.returncode, err, seen, {ip for _, ip in listening}, listeners


def _left(seen: dict[int, float], wait=5.0) -> list[str]:
    """The recorded processes still alive after ``wait`` s (a zombie, reaped or not, is gone)."""
    t_end = time.monotonic() + wait
    while True:
        left = []
        for pid, started in seen.items():
            try:
                p = psutil.Process(pid)
                if p.create_time() == started and p.status() != psutil.STATUS_ZOMBIE:
                    left.append(f"{pid} {' '.join(p.cmdline())}")
            except psutil.NoSuchProcess:
                pass
        if not left or time.monotonic() > t_end:
            return left
        time.sleep(0.1)


@pytest.mark.parametrize("ending", ["done", "SIGTERM"])
def test_the_command_lines_cluster_listens_on_loopback_and_goes_with_it(tmp_path, ending):
    out = tmp_path / "mc"
    n = "600" if ending == "done" else "6000"
    args = ["montecarlo", "point-to-point", "-n", n, "--no-plots", "--quiet", "--out", str(out)]
    rc, err, seen, ips, workers = _watch(
        [*args, "--engine", "dask", "--workers", "2"], signal_after=None if ending == "done" else 1.0
    )
    assert len(workers) == 2, err  # the scheduler and nannies in the command, a worker process each
    assert ips == {"127.0.0.1"}  # every listening socket of them all: nothing on 0.0.0.0 or another interface
    if ending == "done":
        assert rc == 0, err
        assert (out / "runs.parquet").exists()
    else:  # mid-run: the command had not ended
        assert rc == 128 + signal.SIGTERM, err
        stopped = "omnicopter montecarlo: ended by SIGTERM (nothing written: output folders are replaced only when"
        assert any(line.startswith(stopped) for line in err.splitlines()), err
        assert not out.exists()
    assert len(seen) >= 3 and not _left(seen), _left(seen, 0)  # workers, scheduler, multiprocessing's helper


def _files_args(pem):
    return ["--tls-ca-file", str(pem["ca.pem"]), "--tls-cert", str(pem["cert.pem"]), "--tls-key", str(pem["key.pem"])]


def test_a_tls_cluster_gives_the_local_bytes_and_refuses_strangers(tmp_path, pem):
    from distributed.security import Security

    roles = {f"tls_{r}_{p}": str(pem[f"{p}.pem"]) for r in ("client", "scheduler", "worker") for p in ("cert", "key")}
    sec = Security(require_encryption=True, tls_ca_file=str(pem["ca.pem"]), **roles)
    # as `dask scheduler --tls-ca-file ... ` and `dask worker ...` with the same files would run it
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, host="127.0.0.1", protocol="tls://", security=sec, dashboard_address=None
    )
    client = distributed.Client(cluster, security=sec)
    try:
        runs = ["montecarlo", "hover", "-n", "60", "--seed", "2", "--no-plots", "--quiet"]
        dask = ["--engine", "dask", "--chunk-runs", "20", *_files_args(pem)]
        outs = {}
        for name, extra in (
            ("local", []),
            ("tls-address", [*dask, "--address", cluster.scheduler_address]),
            ("own-tls-cluster", [*dask, "--workers", "1"]),
        ):
            outs[name] = tmp_path / name
            res = run_cli(*runs, "--out", str(outs[name]), *extra)
            assert res.returncode == 0, (name, res.stderr)
        for name in ("runs.parquet", "summary.json"):
            first = (outs["local"] / name).read_bytes()
            assert all((o / name).read_bytes() == first for o in outs.values()), name
        # a sweep on it, from Python, with the security the files make
        path = tmp_path / "s.toml"
        path.write_text(SWEEP)
        s = load_sweep(path)
        on_tls = run_sweep(
            s,
            engine="dask",
            address=cluster.scheduler_address,
            security=tls_security(pem["ca.pem"], pem["cert.pem"], pem["key.pem"]),
        )
        local = run_sweep(s)
        for k in local:
            np.testing.assert_array_equal(on_tls[k], local[k], err_msg=k)
        # nobody without a certificate the CA signed: not at the scheduler, not at a worker or a nanny
        addresses = _comm_addresses(client)
        for a in addresses:
            for name, ctx in _strangers(pem).items():
                assert _refused(a, ctx), (a, name)
        mine = ssl.create_default_context(cafile=pem["ca.pem"])
        mine.check_hostname = False
        mine.load_cert_chain(pem["cert.pem"], pem["key.pem"])
        assert not _refused(addresses[0], mine, wait=0.5)  # the same probe, with the right files: let in
    finally:
        client.close()
        cluster.close()


def test_the_tls_options_are_checked_before_any_run(tmp_path, pem, capsys):
    out = tmp_path / "o"
    base = ["montecarlo", "hover", "-n", "4", "--no-plots", "--quiet", "--out", str(out), "--engine", "dask"]
    ca, cert, key = (str(pem[n]) for n in ("ca.pem", "cert.pem", "key.pem"))
    garbage = tmp_path / "garbage.pem"
    garbage.write_text("not a certificate\n")
    missing = str(tmp_path / "missing.pem")
    cases = {
        ("--address", "tls://127.0.0.1:1"): "--tls-ca-file",
        ("--tls-ca-file", missing, "--tls-cert", cert, "--tls-key", key): missing,
        ("--tls-ca-file", ca, "--tls-cert", str(tmp_path), "--tls-key", key): str(tmp_path),  # a folder
        ("--tls-ca-file", ca, "--tls-cert", str(garbage), "--tls-key", key): str(garbage),
        ("--tls-ca-file", ca, "--tls-cert", cert, "--tls-key", str(pem["other-key.pem"])): "matching key",
        ("--tls-cert", cert, "--tls-key", key): "--tls-ca-file",
        ("--tls-ca-file", ca, "--tls-cert", cert, "--address", "tcp://127.0.0.1:1"): "tls://",
    }
    for extra, named in cases.items():
        assert main([*base, *extra]) == 2, extra
        err = capsys.readouterr().err
        assert named in err and len(err.strip().splitlines()) == 1, (extra, err)
    assert main([*base[:-2], "--tls-cert", cert]) == 2
    assert "--engine dask" in capsys.readouterr().err
    assert main(["sweep", str(tmp_path / "any.toml"), "--engine", "dask", "--address", "tls://127.0.0.1:1"]) == 2
    assert "--tls-ca-file" in capsys.readouterr().err  # before the sweep file is read
    assert not out.exists()
    with pytest.raises(ValueError, match="speaks TLS"):
        simulate_batch("stevens2012", "hover", n=2, engine="dask", address="tls://127.0.0.1:1")
