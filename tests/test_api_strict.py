"""The Python API is as strict as the files: gains and options given as keywords are refused as the same values
in a scenario file would be, with the project's errors naming the keyword."""

import numpy as np
import pytest

import omnicopter as oc
from omnicopter.batch import simulate_batch
from omnicopter.errors import InputFileError, MemoryBudgetError


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        (dict(pd_kp=(1.0,)), "keyword argument: pd_kp: expected a list of 3 numbers"),
        (dict(pd_kd=(1.0, float("nan"), 2.0)), "keyword argument: pd_kd[1]: nan is not a finite number"),
        (dict(pos_kp=(1.0, -2.0, 1.0)), "keyword argument: pos_kp[1]: -2.0 is out of range"),
        (dict(lqr_K=[[0.0] * 6] * 2), "keyword argument: lqr_K: expected a list of 18 numbers"),
        (dict(gains_typo=1.0), "keyword argument: gains_typo: not a gain"),
        (dict(tilt_max_rad=2.0), "keyword argument: tilt_max_rad: 2.0 is out of range"),
    ],
)
def test_bad_gains_are_refused_like_a_file_would_be(kwargs, fragment):
    with pytest.raises(InputFileError, match=fragment.replace("[", r"\[").replace("]", r"\]")):
        oc.simulate("stevens2012", "hover", **kwargs)


@pytest.mark.parametrize("seed", [1.5, -1, True, 2**64, "3"])
def test_seeds_are_integers_in_range(seed):
    with pytest.raises(ValueError, match="seed must be an integer"):
        oc.simulate("stevens2012", "hover", seed=seed)
    with pytest.raises(ValueError, match="seed must be an integer"):
        simulate_batch("stevens2012", "hover", n=2, seed=seed)


@pytest.mark.parametrize(
    "name, value", [("chunk", -1), ("chunk", 0), ("threads", 0), ("n", 0), ("log_runs", -1), ("chunk", 2.5)]
)
def test_batch_options_are_checked(name, value):
    kwargs = {"n": 3, name: value}
    with pytest.raises(ValueError, match=f"{name} must be an integer"):
        simulate_batch("stevens2012", "hover", **kwargs)


def test_good_keyword_gains_fly_as_the_same_file_fields():
    text = oc.scenario.builtin_scenario_text("hover").replace('law = "pd"', 'law = "pd"\npd_kp = [9.0, 8.0, 7.0]')
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "s.toml"
        path.write_text(text)
        from_file = oc.simulate("stevens2012", str(path), seed=2)
    from_keyword = oc.simulate("stevens2012", "hover", seed=2, pd_kp=[9.0, 8.0, 7.0])
    assert from_file.metadata["gains"] == from_keyword.metadata["gains"]
    for k, val in from_file.metrics.items():  # NaN (never settled) compares as NaN
        assert val == from_keyword.metrics[k] or (val != val and from_keyword.metrics[k] != from_keyword.metrics[k])


# ---- the stepping API, the gym environments, the allocation and the model: nothing reaches C unchecked --------


def _batch(n=16, **kwargs):
    from omnicopter.stepping import BatchSimulator

    return BatchSimulator("stevens2012", "hover", n, **kwargs)


def _hover(n):
    return np.tile(oc.model.hover_rotor_speeds(oc.load_vehicle("stevens2012")), (n, 1))


@pytest.mark.parametrize(
    "index, seeds, fragment",
    [
        ([-1], [1], r"index must be distinct integers in \[0, 15\], got \[-1\]"),
        ([16], [1], r"index must be distinct integers in \[0, 15\], got \[16\]"),
        ([1.0], [1], r"index must be distinct integers in \[0, 15\]"),
        ([True], [1], r"index must be distinct integers in \[0, 15\]"),
        ([3, 3], [1, 2], r"index must be distinct integers in \[0, 15\]"),
        ([2, 3], [1], r"seeds must be 2 integers in \[0, 2\*\*64\)"),
        ([2], [-1], r"seeds must be 1 integers in \[0, 2\*\*64\)"),
        ([2], [2.5], r"seeds must be 1 integers in \[0, 2\*\*64\)"),
    ],
)
def test_reset_runs_refuses_runs_that_do_not_exist_and_resets_nothing(index, seeds, fragment):
    a, b = _batch(), _batch()
    with pytest.raises(ValueError, match=fragment):
        a.reset_runs(index, seeds)
    assert np.array_equal(a.step(_hover(16)), b.step(_hover(16)))  # untouched: still the same runs


def test_the_c_entry_points_refuse_what_would_be_out_of_bounds():
    from omnicopter._core import ffi, lib

    sim = _batch(n=3)  # one block of three runs
    blk, x0 = sim._blocks, ffi.from_buffer("double[]", np.ascontiguousarray(sim.x0))
    for lane in (-1, 3, 8, 10**6):
        assert lib.oc_block_reset_lane(blk, lane, x0, 1) == -1
        assert lib.oc_block_state(blk, lane, ffi.new("double[]", lib.OC_NX_PLANT)) == -1
    assert lib.oc_block_reset_lane(blk, 2, ffi.NULL, 1) == -1
    assert lib.oc_block_reset_lane(blk, 2, x0, 1) == 0
    cmd = ffi.from_buffer("double[]", np.zeros(8 * 9))
    assert lib.oc_blocks_step(blk, 1, 9, cmd, 1, 1) == -1  # nine runs in one block of eight lanes
    assert lib.oc_blocks_step(blk, 1, 3, cmd, -1, 1) == -1  # time goes forward only
    assert lib.oc_blocks_step(blk, -1, 0, cmd, 1, 1) == -1
    obs = ffi.new("double[]", 8 * lib.OC_OBS_N)
    assert lib.oc_blocks_observe(blk, 4, obs, ffi.NULL, ffi.NULL) == -1  # run 3 is no run of the block
    assert lib.oc_blocks_observe(blk, -1, obs, ffi.NULL, ffi.NULL) == -1
    assert lib.oc_blocks_observe(blk, 3, obs, ffi.NULL, ffi.NULL) == 0
    cfg = ffi.new("oc_run_config *", sim._cfg[0])
    cfg.attitude_every = 0  # a divisor in the block's clock
    fresh = ffi.new("oc_block *")
    lib.oc_block_init(fresh)
    v, fc = sim.vehicle, sim.fc
    assert lib.oc_block_add(fresh, v.c_params, v.c_cache, fc.c_params, fc.c_cache, cfg, x0) == -2
    assert fresh.n_lanes == 0


@pytest.mark.parametrize("seed", [1.5, -1, True, 2**64, "3", np.float64(2.0)])
def test_stepping_seeds_are_integers_in_range(seed):
    from omnicopter.stepping import Simulator

    with pytest.raises(ValueError, match=r"seed must be an integer in \[0, 2\*\*64\)"):
        Simulator("stevens2012", "hover", seed=seed)
    with pytest.raises(ValueError, match=r"seed must be an integer in \[0, 2\*\*64\)"):
        Simulator("stevens2012", "hover").reset(seed=seed)
    with pytest.raises(ValueError, match=r"seed must be an integer in \[0, 2\*\*64\)"):
        _batch(n=2, seed=seed)
    with pytest.raises(ValueError, match=r"seeds must be 2 integers in \[0, 2\*\*64\)"):
        _batch(n=2).reset(seeds=[seed, 1])


def test_large_seeds_and_numpy_integers_are_taken_whole():
    sim = _batch(n=2)
    sim.reset(seeds=[2**64 - 1, np.uint64(7)])
    assert sim._seeds.tolist() == [2**64 - 1, 7]


@pytest.mark.parametrize(
    "kwargs, error, fragment",
    [
        (dict(noise="no"), ValueError, "noise must be True, False or None, got 'no'"),
        (dict(noise=0), ValueError, "noise must be True, False or None"),
        (dict(disturbance="off"), ValueError, "disturbance must be True, False or None"),
        (dict(progress="yes"), ValueError, "progress must be True or False"),
        (dict(record_ticks=-5), ValueError, "record_ticks must be an integer >= 0, got -5"),
        (dict(record_ticks=2.5), ValueError, "record_ticks must be an integer >= 0, got 2.5"),
        (dict(gains={}), TypeError, "gains must be an omnicopter.design.Gains or None, got dict"),
        (dict(gains={}, pd_kp=[1.0, 2.0, 3.0]), TypeError, "gains must be an omnicopter.design.Gains"),
    ],
)
def test_simulate_refuses_options_of_the_wrong_kind(kwargs, error, fragment):
    with pytest.raises(error, match=fragment):
        oc.simulate("stevens2012", "hover", **kwargs)


def test_a_flight_record_too_large_for_memory_is_refused_with_a_sentence():
    sc = oc.load_scenario("hover").replace(sensors={"attitude": "imu"}, actuators={"model": "esc"})
    with pytest.raises(MemoryBudgetError, match="a flight record of .* ticks would need .* lower record_ticks"):
        oc.simulate("stevens2012", sc, record_ticks=10**15)


@pytest.mark.parametrize("duration_s", [-1, 0.0, float("nan"), float("inf"), True, "5", 1e300])
def test_stepping_durations_are_finite_and_one_step_or_more(duration_s):
    from omnicopter.stepping import Simulator

    with pytest.raises(ValueError, match=r"duration_s must be a finite number in \[0.001, 1e\+11\] s"):
        Simulator("stevens2012", "hover", duration_s=duration_s)


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        (dict(n=0), "n must be an integer >= 1, got 0"),
        (dict(n=2.5), "n must be an integer >= 1, got 2.5"),
        (dict(n=True), "n must be an integer >= 1, got True"),
        (dict(threads=-4), r"threads must be an integer in \[1, 1024\] or None \(all cores\), got -4"),
        (dict(threads=0), r"threads must be an integer in \[1, 1024\] or None"),
        (dict(threads=1.0), r"threads must be an integer in \[1, 1024\] or None"),
        (dict(threads=10**6), r"threads must be an integer in \[1, 1024\] or None"),
    ],
)
def test_batch_simulator_counts_are_checked(kwargs, fragment):
    with pytest.raises(ValueError, match=fragment):
        _batch(**{"n": 2, **kwargs})


def test_a_batch_simulator_too_large_for_memory_is_refused_with_a_sentence():
    with pytest.raises(MemoryBudgetError, match=r"1,000,000,000 stepped runs would need .* step fewer runs \(n\)"):
        _batch(n=10**9)


@pytest.mark.parametrize("ticks", [-5, 1.5, True, "2", 10**15])
def test_step_counts_are_integers_in_range(ticks):
    from omnicopter.stepping import Simulator

    sim = Simulator("stevens2012", "hover")
    with pytest.raises(ValueError, match=r"ticks must be an integer in \[0, "):
        sim.step(_hover(1)[0], ticks=ticks)
    with pytest.raises(ValueError, match=r"ticks must be an integer in \[0, "):
        _batch(n=2).step(_hover(2), ticks=ticks)


def test_simulator_steps_several_ticks_as_the_batch_does():
    from omnicopter.stepping import Simulator

    sim, batch = Simulator("stevens2012", "hover", seed=3), _batch(n=1)
    batch.reset(seeds=[3])
    obs = sim.step(_hover(1)[0], ticks=4)
    assert np.array_equal(batch.step(_hover(1), ticks=4)[0], sim._batch.observe()[0])
    assert obs.t_s == pytest.approx(4 * sim.dt_s)


@pytest.mark.parametrize(
    "commands, fragment",
    [
        (np.full((2, 5), np.inf), r"commands must be finite numbers with \|x\| <= 3.403e\+38 \(float32\)"),
        (np.full((2, 5), 1e39), r"commands must be finite numbers with \|x\| <= 3.403e\+38 \(float32\)"),
        (np.full((2, 6), 400.0), r"commands must have shape \(2, 5 or 8\), got \(2, 6\)"),
        (np.full((3, 5), 400.0), r"commands must have shape \(2, 5 or 8\), got \(3, 5\)"),
    ],
)
def test_commands_are_finite_numbers_float32_can_hold(commands, fragment):
    with pytest.raises(ValueError, match=fragment):
        _batch(n=2).step(commands)


def test_initial_states_are_one_finite_state_per_run():
    sim = _batch(n=2)
    with pytest.raises(ValueError, match=r"x0 must be one plant state \(21,\) or one per run \(2, 21\)"):
        sim.reset(x0=np.zeros((3, 21)))
    bad = np.tile(sim.x0, (2, 1))
    bad[1, 0] = np.nan
    with pytest.raises(ValueError, match=r"x0 must be finite numbers, of shape \(2, 21\)"):
        sim.reset(x0=bad)
    bad[1, 0], bad[1, 6] = 0.0, 2.0
    with pytest.raises(ValueError, match="x0: elements 6..9 must be a unit quaternion"):
        sim.reset_runs([0, 1], [1, 2], bad)
    with pytest.raises(ValueError, match="observe must be True or False"):
        sim.step(_hover(2), observe="no")


@pytest.mark.parametrize(
    "wrench, fragment",
    [
        ([0, 0, -1e39, 0, 0, 0], r"wrench_B must be 6 finite numbers .* with \|x\| <= 3.403e\+38 \(float32\)"),
        ([0, 0, -np.inf, 0, 0, 0], r"wrench_B must be 6 finite numbers .* with \|x\| <= 3.403e\+38 \(float32\)"),
        ([0, 0, np.nan, 0, 0, 0], r"wrench_B must be 6 finite numbers"),
        ([0, 0, 0, 3e38, 0, 0], r"wrench_B = .* overflows the float32 allocation .* \|x\| <= 1e30"),
    ],
)
@pytest.mark.parametrize("mode", ["m2", "m1"])
def test_allocate_refuses_wrenches_float32_cannot_hold(wrench, fragment, mode):
    from omnicopter.controllers import allocate

    with pytest.raises(ValueError, match=fragment):
        allocate("stevens2012", wrench, mode=mode)


@pytest.mark.parametrize("mode", ["m2", "m1"])
def test_huge_but_holdable_wrenches_are_allocated_saturated(mode):
    from omnicopter.controllers import allocate

    r = allocate("stevens2012", [1e30, -1e30, -1e30, 1e30, -1e30, 1e30], mode=mode)
    assert np.all(np.isfinite(r.rotor_speeds_rad_s)) and r.saturated


def test_flight_controller_arguments_are_checked():
    from omnicopter.controllers import FlightController, lateral_capacity

    with pytest.raises(ValueError, match="attitude_hz must be a finite number > 0, got 0"):
        FlightController.create("stevens2012", attitude_hz=0)
    with pytest.raises(ValueError, match="position_hz must be a finite number > 0 and <= 250, got nan"):
        FlightController.create("stevens2012", position_hz=float("nan"))
    with pytest.raises(ValueError, match="position_hz must be a finite number > 0 and <= 250, got 1000"):
        FlightController.create("stevens2012", position_hz=1000.0)
    with pytest.raises(ValueError, match="integral must be True or False, got 1"):
        FlightController.create("stevens2012", integral=1)
    with pytest.raises(TypeError, match="estimator must be an omnicopter.controllers.EstimatorGains or None"):
        FlightController.create("stevens2012", estimator={"kp": 1.0})
    fc = FlightController.create("stevens2012")
    with pytest.raises(ValueError, match=r"U must be finite numbers with \|x\| <= 3.403e\+38 \(float32\)"):
        fc.allocate([np.inf, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"omega_B must be finite numbers .* of shape \(3,\)"):
        fc.attitude_law([0, 0, 0], [0, 0, 0], [0, np.nan, 0])
    with pytest.raises(ValueError, match="directions must be an integer >= 1, got 0"):
        lateral_capacity(FlightController.create("stevens2012", mode="m2"), directions=0)


def test_model_functions_refuse_non_finite_inputs_and_conversions_carry_nan():
    from omnicopter import model

    v = oc.load_vehicle("stevens2012")
    with pytest.raises(ValueError, match=r"rotor_speeds must be finite numbers, of shape \(5,\)"):
        model.body_wrench(v, [400.0, 400.0, np.nan, 400.0, 400.0])
    with pytest.raises(ValueError, match=r"fan_angles must be finite numbers, of shape \(3,\)"):
        model.effectiveness(v, [np.inf, 0.0, 0.0])
    with pytest.raises(ValueError, match="pitch must be a finite number, got inf"):
        model.euler_to_quat(0.0, np.inf, 0.0)
    with pytest.raises(ValueError, match=r"fan_share must be a finite number >= 0 and <= 1, got True"):
        model.hover_rotor_speeds(v, fan_share=True)
    plant = model.Plant(v)
    with pytest.raises(ValueError, match="dt must be a finite number > 0, got 0"):
        plant.run(0.0, 10)
    with pytest.raises(ValueError, match="n_steps must be an integer in"):
        plant.run(0.001, -1)
    assert np.isnan(model.quat_to_euler([np.nan, 0.0, 0.0, 0.0])).all()  # a log's gap stays a gap


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        (dict(control_hz=0), "control_hz must be a finite number > 0, got 0"),
        (dict(control_hz=float("nan")), "control_hz must be a finite number > 0, got nan"),
        (dict(control_hz=True), "control_hz must be a finite number > 0, got True"),
        (dict(control_hz=70.0), "control_hz must divide attitude_hz = 250 Hz"),
        (dict(max_episode_s=-5), "max_episode_s must be a finite number > 0, got -5"),
        (dict(max_episode_s=float("inf")), "max_episode_s must be a finite number > 0, got inf"),
        (dict(max_episode_s=0.001), "max_episode_s must be a finite number >= 0.01 s"),
    ],
)
def test_gym_rates_and_episode_lengths_are_checked(kwargs, fragment):
    gym = pytest.importorskip("omnicopter.gym")
    with pytest.raises(ValueError, match=fragment):
        gym.OmnicopterEnv(**kwargs)
    with pytest.raises(ValueError, match=fragment):
        gym.OmnicopterVectorEnv(2, **kwargs)


def test_gym_refuses_infinite_actions_bad_counts_and_seeds():
    gym = pytest.importorskip("omnicopter.gym")
    env = gym.OmnicopterEnv()
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"action must be finite numbers of shape \(5,\) \(in \[-1, 1\]"):
        env.step(np.full(5, np.inf))
    with pytest.raises(ValueError, match=r"seed must be an integer in \[0, 2\*\*64\), got -1"):
        env.reset(seed=-1)
    venv = gym.OmnicopterVectorEnv(3)
    venv.reset(seed=1)
    with pytest.raises(ValueError, match=r"actions must be finite numbers of shape \(3, 5\)"):
        venv.step(np.full((3, 5), -np.inf))
    with pytest.raises(ValueError, match=r"actions must be finite numbers of shape \(3, 5\)"):
        venv.step(np.zeros((2, 5)))
    with pytest.raises(ValueError, match=r"seed must be an integer in \[0, 2\*\*64\), got 1.5"):
        venv.reset(seed=1.5)
    for n in (0, 2.5, True):
        with pytest.raises(ValueError, match="num_envs must be an integer >= 1"):
            gym.OmnicopterVectorEnv(n)


def test_unseeded_vector_envs_draw_fresh_entropy_and_a_seed_gives_the_same_bytes():
    gym = pytest.importorskip("omnicopter.gym")
    a, b = gym.OmnicopterVectorEnv(2), gym.OmnicopterVectorEnv(2)
    assert not np.array_equal(a.reset()[0], b.reset()[0])
    assert a.reset(seed=9)[0].tobytes() == b.reset(seed=9)[0].tobytes()


@pytest.mark.parametrize("controller", [1.5, b"pd", ["pd"], object()])
def test_a_controller_that_is_neither_a_law_nor_a_callable_is_refused(controller):
    with pytest.raises(TypeError, match="controller must be a law's name, a callable"):
        oc.simulate("stevens2012", "hover", controller=controller)
