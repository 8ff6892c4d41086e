"""Monte Carlo and sweeps on Dask (the ``dask`` extra): the same tables as the local engine whatever the
workers or chunks, a worker killed mid-run survived, a sweep's table equal to its points run one by one."""

import os
import signal
import threading
import time

import numpy as np
import pytest
from command_line import run_cli

distributed = pytest.importorskip("distributed")

from omnicopter.batch import simulate_batch  # noqa: E402
from omnicopter.sweep import STATS, load_sweep, run_sweep  # noqa: E402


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
