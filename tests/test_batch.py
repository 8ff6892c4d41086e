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


def test_runs_moved_between_blocks_go_on_as_alone():
    # Random upsets 30 m up with noise, disturbances and turbulence: most of PD's strike the ground within seconds,
    # each at its own time, so the pools move the live runs into fewer blocks again and again (128 runs, one thread:
    # four pools of four blocks). Every run's log, metrics and final state equal its run flown alone.
    from omnicopter import load_vehicle
    from omnicopter.attraction import initial_state, random_upsets, upset_scenario

    v = load_vehicle("stevens2012")
    sc = upset_scenario(30.0, 6.0).replace(
        noise={"enabled": True},
        disturbance={"enabled": True},
        wind={"mean_m_s": [2.0, 0.0, 0.0], "turbulence": "dryden", "altitude_m": 1.0, "w20_m_s": 4.0},
    )
    n = 128
    q, rates = random_upsets(n, 11, 60.0, "uniform")
    x0 = np.tile(initial_state(v, sc), (n, 1))
    x0[:, 6:10], x0[:, 10:13] = q, rates
    seeds = list(range(100, 100 + n))
    batch = simulate_batch(v, sc, seeds=seeds, controller="pd", threads=1, initial_states=x0, log_every=5)
    ends = np.where(batch.metrics["failure"] == "", sc.duration_s, batch.metrics["failure_t_s"])
    assert 0.5 < np.mean(batch.metrics["failure"] != "") < 1.0  # runs that end early beside runs that go on
    assert len(np.unique(np.round(ends, 2))) > n // 2  # at many different times
    for i in range(n):
        alone = simulate_batch(v, sc, seeds=[seeds[i]], controller="pd", initial_states=x0[i : i + 1], log_every=5)
        assert np.array_equal(batch.final_state[i], alone.final_state[0]), i
        assert np.array_equal(batch.log[i], alone.log[0], equal_nan=True), i
        for name in METRIC_NAMES:
            np.testing.assert_array_equal(batch.metrics[name][i], alone.metrics[name][0])


def test_a_moved_run_keeps_its_sines_when_the_plans_differ():
    # oc_block_move_lane between blocks whose disturbance plans differ: block A's runs have the paper's terms (ten
    # take their sines from two others); block B's first run has twelve distinct frequencies (no sharing). A run
    # moved from A into B must carry the sines its terms took from others, and A's remaining run, whose plan then
    # computes every term, must hold them too. Each run ends as it does alone.
    from omnicopter._core import ffi, lib

    from omnicopter import load_vehicle
    from omnicopter.simulate import initial_state, run_config

    v = load_vehicle("stevens2012")
    sc = load_scenario("hover").replace(disturbance={"enabled": True}, duration_s=3.0)
    fc = sc.flight_controller(v, "pd")
    x0 = ffi.from_buffer("double[]", initial_state(v, sc))
    keep = []

    def cfg_of(seed, odd=False):
        cfg, k = run_config(sc, seed)
        keep.append(k)
        if odd:
            d = ffi.new("oc_disturbance *")
            d.amplitude = [[0.02, 0.01]] * 3 + [[0.002, 0.001]] * 3
            d.omega_rad_s = [[1.0 + j, 1.5 + j] for j in range(6)]
            d.phase_rad = [[0.1 * j, 0.2 * j] for j in range(6)]
            keep.append(d)
            cfg.disturbance = d
        keep.append(cfg)
        return cfg

    def block(*cfgs):
        b = ffi.new("oc_block *")
        lib.oc_block_init(b)
        for c in cfgs:
            assert lib.oc_block_add(b, v.c_params, v.c_cache, fc.c_params, fc.c_cache, c, x0) >= 0
        return b

    def end(b, lane):
        out = np.zeros(lib.OC_NX_PLANT)
        lib.oc_block_state(b, lane, ffi.from_buffer("double[]", out))
        return out

    odd = cfg_of(5, odd=True)
    a, b = block(cfg_of(3), cfg_of(4)), block(odd, cfg_of(6))
    for blk in (a, b):
        lib.oc_block_advance(blk, 777, ffi.NULL, ffi.NULL)
    lib.oc_block_move_lane(b, 1, a, 1)  # seed 4 into B (over seed 6)
    lib.oc_block_move_lane(a, 1, b, 0)  # the odd run into A
    n = odd.n_steps
    for blk in (a, b):
        lib.oc_block_advance(blk, n, ffi.NULL, ffi.NULL)
    alone_odd = block(odd)
    lib.oc_block_advance(alone_odd, n, ffi.NULL, ffi.NULL)
    assert np.array_equal(end(a, 0), simulate_batch(v, sc, seeds=[3]).final_state[0])
    assert np.array_equal(end(b, 1), simulate_batch(v, sc, seeds=[4]).final_state[0])
    assert np.array_equal(end(a, 1), end(alone_odd, 0))
    assert b.st[0].summary.diverged == 1  # the lane the odd run left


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


def test_normal_factors_are_cut_at_four_standard_deviations():
    """docs/montecarlo.md: N(1, std^2) truncated at 4 std. Over 400,000 draws (about 25 beyond 4 std if nothing cut
    them) none lies beyond 1 +- 4 std, and their spread is the truncated normal's (its std 0.99947 of the parent's,
    the shares within 1, 2 and 3 std)."""
    from scipy import stats

    from omnicopter.batch import TRUNCATE_SIGMA

    assert TRUNCATE_SIGMA == 4.0
    std, n = 0.1, 400_000
    d = Perturbation({"mass": ("normal", std), "inertia_zz": ("normal", 0.05)}).draw(n, np.random.default_rng(8))
    for col, s in ((0, std), (3, 0.05)):
        z = (d["table"][:, col] - 1.0) / s
        assert np.abs(z).max() <= 4.0 + 1e-9, np.abs(z).max()
        assert np.abs(z).max() > 3.9  # the tail is there up to the cut
        truncated = stats.truncnorm(-4.0, 4.0)
        assert z.std() == pytest.approx(truncated.std(), abs=4 / np.sqrt(2 * n))
        assert abs(z.mean()) < 4 / np.sqrt(n)
        for k in (1.0, 2.0, 3.0):
            share = np.mean(np.abs(z) <= k)
            expected = truncated.cdf(k) - truncated.cdf(-k)
            assert share == pytest.approx(expected, abs=4 * np.sqrt(expected * (1 - expected) / n)), k


# name -> how the vehicle file's parameters change for a factor f (docs/montecarlo.md: each multiplies its nominal)
_PERTURBED = {
    "mass": lambda v, f: {"mass_kg": v.mass_kg * f},
    "inertia_xx": lambda v, f: {"inertia_kg_m2": (v.inertia_kg_m2[0] * f, *v.inertia_kg_m2[1:])},
    "inertia_yy": lambda v, f: {"inertia_kg_m2": (v.inertia_kg_m2[0], v.inertia_kg_m2[1] * f, v.inertia_kg_m2[2])},
    "inertia_zz": lambda v, f: {"inertia_kg_m2": (*v.inertia_kg_m2[:2], v.inertia_kg_m2[2] * f)},
    "thrust_coefficient_central": lambda v, f: {
        "central_thrust_coefficient_n_s2": v.central_thrust_coefficient_n_s2 * f
    },
    "thrust_coefficient_fan": lambda v, f: {"fan_thrust_coefficient_n_s2": v.fan_thrust_coefficient_n_s2 * f},
    "moment_coefficient_central": lambda v, f: {
        "central_moment_coefficient_nm_s2": v.central_moment_coefficient_nm_s2 * f
    },
    "motor_time_constant": lambda v, f: {
        "central_time_constant_s": v.central_time_constant_s * f,
        "fan_time_constant_s": v.fan_time_constant_s * f,
    },
}


def _fly_alone(plant, nominal, sc, seed):
    """One run with the vehicle ``plant`` flown by the flight controller of ``nominal`` (a Monte Carlo run's
    controller knows only the nominal vehicle): the block simulate() uses, its final state."""
    from omnicopter._core import ffi, lib

    from omnicopter.simulate import initial_state, run_config

    fc = sc.flight_controller(nominal)
    cfg, keep = run_config(sc, seed)
    x = initial_state(nominal, sc)
    blk = ffi.new("oc_block *")
    lib.oc_block_init(blk)
    assert (
        lib.oc_block_add(
            blk, plant.c_params, plant.c_cache, fc.c_params, fc.c_cache, cfg, ffi.from_buffer("double[]", x)
        )
        == 0
    )
    while blk.st[0].k < cfg.n_steps and not blk.st[0].summary.diverged:
        lib.oc_block_advance(blk, 1000, ffi.NULL, ffi.NULL)
    out = np.empty(lib.OC_NX_PLANT)
    lib.oc_block_state(blk, 0, ffi.from_buffer("double[]", out))
    del keep
    return out


def test_the_perturbable_quantities_are_the_documented_ones():
    from omnicopter.batch import PERTURBABLE

    assert set(PERTURBABLE) == set(_PERTURBED)


@pytest.mark.parametrize("name", list(_PERTURBED))
def test_each_factor_scales_its_own_parameter_and_nothing_else(name, tmp_path):
    """A Monte Carlo with only ``name`` perturbed: each run is, bit for bit, the run of the nominal vehicle with that
    parameter (and no other) multiplied by the factor runs.parquet records for it, flown by the nominal controller."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from omnicopter import load_vehicle
    from omnicopter.results import load_runs

    v = load_vehicle("stevens2012")
    sc = load_scenario("point-to-point").replace(duration_s=3.0, actuators={"model": "lag"})
    res = simulate_batch(v, sc, n=3, seed=6, perturb={name: ("uniform", 0.15)})
    pq.write_table(pa.table(res.table()), tmp_path / "runs.parquet")
    runs = load_runs(tmp_path)
    for other in _PERTURBED:
        if other != name and f"factor_{other}" in runs:
            assert np.all(runs[f"factor_{other}"] == 1.0), other
    nominal_end = _fly_alone(v, v, sc, int(runs["seed"][0]))
    for i in range(3):
        f = float(runs[f"factor_{name}"][i])
        assert abs(f - 1.0) > 0.01
        plant = v.replace(**_PERTURBED[name](v, f))
        end = _fly_alone(plant, v, sc, int(runs["seed"][i]))
        assert np.array_equal(res.final_state[i], end), (name, i)
    # and the factor changed the flight (the parameter matters in it)
    assert not np.array_equal(res.final_state[0], nominal_end)
