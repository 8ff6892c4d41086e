"""Batched simulation: a batch of one is the single run, thread count changes nothing, perturbations are
what was asked for and are applied, memory stays bounded without logs."""

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from omnicopter import InputFileError, load_scenario, simulate
from omnicopter.batch import Perturbation, run_seeds, simulate_batch
from omnicopter.results import COLUMNS
from omnicopter.simulate import METRIC_NAMES


def test_batch_of_one_is_the_single_run_bit_for_bit():
    single = simulate("stevens2012", "point-to-point", "lqr", seed=42)
    batch = simulate_batch("stevens2012", "point-to-point", seeds=[42], controller="lqr", log_every=1)
    log = np.column_stack([single.data[k] for k in COLUMNS])
    assert np.array_equal(log, batch.log[0])
    for name in METRIC_NAMES:
        a, b = single.metrics[name], batch.metrics[name][0]
        assert (a == b) or (np.isnan(a) and np.isnan(b)), name


@pytest.mark.parametrize("variant", ["paper sensors, motor lags", "IMU and estimator, ESC commands"])
def test_a_run_does_not_depend_on_its_lane_or_block(variant):
    # Eleven runs of one seed fill lanes 0-7 of one SIMD block and 0-2 of the next: all alike, bit for bit,
    # and the same as the run flown alone. Two other seeds in between change nothing for their neighbours.
    sc = load_scenario("hover")
    if variant.startswith("IMU"):
        sc = sc.replace(sensors={"attitude": "imu"}, actuators={"model": "esc"}, duration_s=5.0)
    seeds = [3] * 5 + [4, 5] + [3] * 6
    batch = simulate_batch("stevens2012", sc, seeds=seeds, threads=2)
    alone = simulate_batch("stevens2012", sc, seeds=[3])
    same = [i for i, s in enumerate(seeds) if s == 3]
    for i in same:
        assert np.array_equal(batch.final_state[i], alone.final_state[0]), i
        for name in METRIC_NAMES:
            np.testing.assert_array_equal(batch.metrics[name][i], alone.metrics[name][0])
    assert not np.array_equal(batch.final_state[5], batch.final_state[6])


def test_results_do_not_depend_on_thread_count():
    kw = dict(n=12, seed=5, perturb={"mass": ("normal", 0.05), "disturbance_phase": ("uniform", None)})
    one = simulate_batch("stevens2012", "hover", threads=1, chunk=5, **kw)
    two = simulate_batch("stevens2012", "hover", threads=2, chunk=12, **kw)
    assert np.array_equal(one.final_state, two.final_state)
    for name in METRIC_NAMES:
        np.testing.assert_array_equal(one.metrics[name], two.metrics[name])
    assert len(set(one.metrics["final_error_m"])) == 12  # the runs really differ


def test_seeds_are_derived_deterministically():
    np.testing.assert_array_equal(run_seeds(9, 5), run_seeds(9, 5))
    assert len(set(run_seeds(9, 1000))) == 1000


def test_perturbation_draws_have_the_requested_distributions():
    rng = np.random.Generator(np.random.PCG64(1))
    p = Perturbation(
        {
            "mass": ("normal", 0.05),
            "thrust_coefficient_fan": ("uniform", 0.1),
            "sensor_noise": ("uniform", 0.2),
            "disturbance_phase": ("uniform", None),
        }
    )
    d = p.draw(20000, rng)
    mass = d["table"][:, 0]
    assert mass.mean() == pytest.approx(1.0, abs=0.002) and mass.std() == pytest.approx(0.05, rel=0.03)
    fan = d["table"][:, 5]
    assert fan.min() >= 0.9 and fan.max() <= 1.1 and fan.std() == pytest.approx(0.2 / np.sqrt(12), rel=0.03)
    assert np.all(d["table"][:, [1, 2, 3, 4, 6, 7]] == 1.0)
    assert d["noise_scale"].min() >= 0.8 and d["noise_scale"].max() <= 1.2
    assert d["phase"].min() >= 0 and d["phase"].max() < 2 * np.pi


def test_perturbed_mass_is_flown(vehicle):
    """The controller keeps the nominal mass: in a noise-free hover with ideal actuators a run with mass
    factor f settles where m_nom (g - kp e) = f m_nom g, i.e. e = z_ref - z = (1 - f) g / kp."""
    sc = load_scenario("hover").replace(actuators={"model": "ideal"}, duration_s=12.0)
    b = simulate_batch(
        vehicle, sc, n=16, seed=2, perturb={"mass": ("uniform", 0.1)}, noise=False, disturbance=False, log_every=1
    )
    f = b.factors["mass"]
    kp = b.metadata["gains"]["pos_kp"][2]
    z_err = -1.0 - b.final_state[:, 2]
    np.testing.assert_allclose(z_err, (1 - f) * vehicle.gravity_m_s2 / kp, rtol=2e-3, atol=2e-5)


def test_perturbation_file(tmp_path):
    good = tmp_path / "p.toml"
    good.write_text('[mass]\ndistribution = "normal"\nstd = 0.1\n[disturbance_phase]\ndistribution = "uniform"\n')
    assert Perturbation.from_file(good).spec == {"mass": ("normal", 0.1), "disturbance_phase": ("uniform", None)}
    for text, field in (
        ('[mas]\ndistribution = "normal"\n', "mas"),
        ('[mass]\ndistribution = "normal"\nstd = 0.9\n', "mass.std"),
        ('[mass]\ndistribution = "gauss"\n', "mass.distribution"),
        ('[mass]\ndistribution = "normal"\nhalf_range = 0.1\n', "mass.half_range"),
    ):
        bad = tmp_path / "bad.toml"
        bad.write_text(text)
        with pytest.raises(InputFileError) as info:
            Perturbation.from_file(bad)
        assert info.value.field == field


def test_memory_stays_bounded_without_logs():
    """20,000 short runs without time series: peak RSS grows by the metrics (about 3 MB) and final states
    (3 MB), not by the 400 MB their logs would take."""
    code = textwrap.dedent("""
        import resource, numpy as np
        from omnicopter import load_scenario
        from omnicopter.batch import simulate_batch
        sc = load_scenario("hover").replace(duration_s=0.5)
        simulate_batch("stevens2012", sc, n=10)
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        b = simulate_batch("stevens2012", sc, n=20000, threads=2)
        after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        assert b.log is None and len(b.metrics["final_error_m"]) == 20000
        print((after - before) / 1024.0)
    """)
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert float(res.stdout) < 60.0  # MiB


def test_montecarlo_cli_same_bytes_whatever_the_threads(tmp_path):
    outs = []
    for threads in (1, 2):
        out = tmp_path / f"t{threads}"
        res = subprocess.run(
            [
                sys.executable,
                "-m",
                "omnicopter",
                "montecarlo",
                "hover",
                "-n",
                "6",
                "--seed",
                "4",
                "--threads",
                str(threads),
                "--perturb",
                "examples/perturb.toml",
                "--out",
                str(out),
            ],
            capture_output=True,
            text=True,
        )
        assert res.returncode == 0, res.stderr
        outs.append(out)
    for name in ("runs.parquet", "summary.json"):
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes(), name
    summary = json.loads((outs[0] / "summary.json").read_text())
    assert summary["n"] == 6 and "p95" in summary["metrics"]["final_error_m"]
    assert (outs[0] / "envelope.png").stat().st_size > 0 and (outs[0] / "histograms.png").stat().st_size > 0
    import pyarrow.parquet as pq

    table = pq.read_table(outs[0] / "runs.parquet")
    assert table.num_rows == 6 and "factor_mass" in table.column_names and "seed" in table.column_names


def test_montecarlo_cli_bad_input_exits_2(tmp_path):
    res = subprocess.run(
        [sys.executable, "-m", "omnicopter", "montecarlo", "hover", "-n", "0", "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
    )
    assert res.returncode == 2 and len(res.stderr.strip().splitlines()) == 1 and "-n" in res.stderr
    assert not (tmp_path / "o").exists()


def test_a_diverging_run_stops_alone():
    # Lane 1 starts 2,000 km away (the divergence test trips after its first step); lane 0 flies on, as alone.
    from omnicopter._core import ffi, lib

    from omnicopter import load_vehicle
    from omnicopter.simulate import initial_state, run_config

    v, sc = load_vehicle("stevens2012"), load_scenario("hover")
    fc = sc.flight_controller(v, "pd")
    cfg, keep = run_config(sc, 3)
    x, far = initial_state(v, sc), initial_state(v, sc)
    far[2] = 2e6
    blk = ffi.new("oc_block *")
    lib.oc_block_init(blk)
    for x0 in (x, far):
        assert (
            lib.oc_block_add(blk, v.c_params, v.c_cache, fc.c_params, fc.c_cache, cfg, ffi.from_buffer("double[]", x0))
            >= 0
        )
    lib.oc_block_advance(blk, cfg.n_steps, ffi.NULL, ffi.NULL)
    assert blk.st[1].summary.diverged == 1 and blk.st[1].summary.steps_done == 1
    assert blk.st[0].summary.diverged == 0 and blk.st[0].k == cfg.n_steps
    end0, end1 = np.zeros(lib.OC_NX_PLANT), np.zeros(lib.OC_NX_PLANT)
    lib.oc_block_state(blk, 0, ffi.from_buffer("double[]", end0))
    lib.oc_block_state(blk, 1, ffi.from_buffer("double[]", end1))
    assert end1[2] > 1e6  # the state it diverged at, kept
    alone = simulate_batch(v, sc, seeds=[3])
    assert np.array_equal(end0, alone.final_state[0])
    del keep
