"""Your own controller on the C core: a Python controller in the loop flies what the built-in law flies, the
stepping simulators are the same runs as the callback path, batches of them do not mix, resets restart one run."""

import math

import numpy as np
import pytest
from omnicopter._core import ffi, lib

from omnicopter import load_scenario, load_vehicle, model, simulate
from omnicopter.results import COLUMNS
from omnicopter.simulate import _steps
from omnicopter.stepping import OBS_INDEX, BatchSimulator, Simulator


class FlightCodePD:
    """The paper's PD loops as a Python controller that calls the flight code's own C functions (position loop
    every position_every ticks, then attitude law and allocation), with its own state: what the built-in law does
    inside the simulator, driven from outside."""

    def __init__(self, vehicle, scenario):
        self.sc = load_scenario(scenario)
        self.fc = self.sc.flight_controller(load_vehicle(vehicle), "pd")
        s = _steps(self.sc)
        self.every = s["position_every"] // s["attitude_every"]
        dt = 1.0 / self.sc["rates"]["physics_hz"]
        n_ref = s["n_steps"] // s["position_every"] + 1
        self.ref_rows = self.sc.reference().sample(np.arange(n_ref) * s["position_every"] * dt).rows()

    def reset(self):
        self.tick = 0
        self.state = ffi.new("oc_fc_state *")
        self.meas = ffi.new("oc_fc_measurement *")
        self.ref = ffi.new("oc_fc_reference *")
        lib.oc_fc_reset(self.fc.c_fc_params, self.state)
        self.resets = getattr(self, "resets", 0) + 1

    def __call__(self, t_s, obs):
        m = self.meas
        if self.tick % self.every == 0:
            row = self.ref_rows[min(self.tick // self.every, len(self.ref_rows) - 1)]
            self.ref.p_N, self.ref.v_N, self.ref.a_N = list(row[0:3]), list(row[3:6]), list(row[6:9])
            self.ref.yaw_rad = row[9]
            m.p_N, m.v_N = list(obs.p_N), list(obs.v_N)
            if self.tick == 0:  # the tilt of the tick before: here, this one's
                m.tilt_cos = math.cos(obs.euler_rad[0]) * math.cos(obs.euler_rad[1])
            lib.oc_fc_position_update(
                self.fc.c_fc_params, ffi.addressof(self.fc.c_cache, "fc"), self.ref, m, self.state
            )
        m.euler_rad, m.omega_B = list(obs.euler_rad), list(obs.omega_B)
        m.tilt_cos = math.cos(obs.euler_rad[0]) * math.cos(obs.euler_rad[1])
        lib.oc_fc_attitude_update(self.fc.c_fc_params, ffi.addressof(self.fc.c_cache, "fc"), m, self.state)
        self.tick += 1
        return np.array(list(self.state.rotor_speed_rad_s))


def test_a_python_controller_flies_what_the_built_in_law_flies():
    # The paper's Fig. 3 step with its noise and disturbances: the same noise draws, the same flight code, so the
    # same flight to float tolerance (the tilt factor is computed from the float angles here, in double there).
    ctl = FlightCodePD("stevens2012", "point-to-point")
    ours = simulate("stevens2012", "point-to-point", controller=ctl, seed=3)
    builtin = simulate("stevens2012", "point-to-point", "pd", seed=3)
    assert ctl.resets == 1
    for k in ("x", "y", "z"):
        np.testing.assert_allclose(ours.data[k], builtin.data[k], atol=1e-5)
    assert ours.metrics["rms_tracking_error_m"] == pytest.approx(builtin.metrics["rms_tracking_error_m"], rel=1e-4)
    assert ours.metadata["controller"] == "python: FlightCodePD"
    assert np.array_equal(ours.data["t"], builtin.data["t"])


def test_the_callback_path_and_the_stepping_path_are_the_same_run():
    # The same controller driven from inside (simulate) and from outside (Simulator.step): the same bytes.
    sc = load_scenario("point-to-point").replace(duration_s=4.0)
    ctl = FlightCodePD("stevens2012", sc)
    inside = simulate("stevens2012", sc, controller=ctl, seed=5)
    ctl.reset()
    sim = Simulator("stevens2012", sc, seed=5)
    obs = sim.observation
    xs = []
    for _ in range(int(round(4.0 / sim.dt_s))):
        xs.append(sim.state[:3].copy())
        obs = sim.step(ctl(obs.t_s, obs))
    # ticks every 4 ms, log rows every 10 ms: both at every 20 ms (5 ticks, 2 rows)
    log = np.column_stack([inside.data[k] for k in ("x", "y", "z")])
    ours = np.array(xs)[::5]
    assert len(ours) > 150
    assert np.array_equal(ours, log[::2][: len(ours)])


def test_stepped_runs_in_a_batch_are_the_single_run():
    v = load_vehicle("stevens2012")
    W = model.hover_rotor_speeds(v)
    sc = load_scenario("hover-wind").replace(duration_s=2.0)
    rng = np.random.default_rng(0)
    cmds = W * (1 + 0.01 * rng.standard_normal((100, 11, 5)))
    batch = BatchSimulator(v, sc, 11, seed=9, threads=2)
    seeds = batch._seeds.copy()
    obs_b = [batch.observe()]
    for k in range(100):
        obs_b.append(batch.step(cmds[k]))
    for i in (0, 7, 10):  # first and last lane of a block, and a run alone in the last block
        sim = Simulator(v, sc, seed=int(seeds[i]))
        obs = [sim._batch.observe()[0]]
        for k in range(100):
            sim.step(cmds[k, i])
            obs.append(sim._batch.observe()[0])
        assert np.array_equal(np.array(obs), np.array(obs_b)[:, i]), i
        assert np.array_equal(sim.state, batch.state[i])


def test_reset_runs_restarts_those_runs_only():
    v = load_vehicle("stevens2012")
    W = model.hover_rotor_speeds(v)
    a = BatchSimulator(v, "hover", 16, seed=2)
    b = BatchSimulator(v, "hover", 16, seed=2)
    for _ in range(30):
        a.step(np.tile(W, (16, 1)))
        b.step(np.tile(W, (16, 1)))
    x0 = a.x0.copy()
    x0[2] = -2.0
    a.reset_runs([3, 12], [77, 78], x0)
    obs = a.observe()
    assert obs[3, OBS_INDEX["t_s"]] == 0.0 and obs[12, OBS_INDEX["t_s"]] == 0.0
    assert np.array_equal(a.state[[3, 12]], np.tile(x0, (2, 1)))
    others = [i for i in range(16) if i not in (3, 12)]
    for _ in range(10):
        oa, ob = a.step(np.tile(W, (16, 1))), b.step(np.tile(W, (16, 1)))
        assert np.array_equal(oa[others], ob[others])
    assert abs(a.state[3, 2] + 2.0) < 0.05  # flying from its new start
    assert a.observe()[3, OBS_INDEX["t_s"]] == pytest.approx(10 * a.dt_s)


def test_controls_commands_go_through_the_allocation_and_hold_hover():
    v = load_vehicle("stevens2012")
    sc = load_scenario("hover").replace(noise={"enabled": False}, disturbance={"enabled": False})
    sim = Simulator(v, sc, command="controls")
    for _ in range(250):
        sim.step([v.weight_n, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(sim.state[:3], [0, 0, -1], atol=1e-3)
    w2 = sim.state[13:18] ** 2  # the allocation's own split of the thrust (its redundancy rule), lifting the weight
    thrust = v.central_thrust_coefficient_n_s2 * w2[:2].sum() + v.fan_thrust_coefficient_n_s2 * w2[2:].sum()
    assert thrust == pytest.approx(v.weight_n, rel=1e-4)


def test_imu_observations_are_the_raw_samples_and_the_estimate():
    v = load_vehicle("stevens2012")
    sc = load_scenario("hover").replace(sensors={"attitude": "imu"}, actuators={"model": "esc"})
    sim = Simulator(v, sc, seed=1)
    W = model.hover_rotor_speeds(v)
    for _ in range(50):
        obs = sim.step(W)
    assert obs.accel_B[2] == pytest.approx(-v.gravity_m_s2, abs=0.2)  # specific force at hover: up
    assert abs(obs.gyro_B).max() < 0.05
    assert np.linalg.norm(obs.q_wxyz) == pytest.approx(1.0, abs=1e-6)
    paper = Simulator(v, "hover", seed=1).step(W)
    assert not np.any(paper.gyro_B) and not np.any(paper.accel_B)


def test_fan_angles_can_be_commanded():
    v = load_vehicle("stevens2012")
    sim = Simulator(v, load_scenario("hover").replace(actuators={"model": "ideal"}), seed=1)
    sim.step((model.hover_rotor_speeds(v), [1.2, 1.5, 1.8]))
    np.testing.assert_allclose(sim.state[18:21], [1.2, 1.5, 1.8])


def test_controller_errors_and_bad_commands():
    def broken(t, obs):
        if t > 0.1:
            raise RuntimeError("controller bug")
        return np.full(5, 400.0)

    with pytest.raises(RuntimeError, match="controller bug"):
        simulate("stevens2012", "hover", controller=broken)
    with pytest.raises(ValueError, match="5 rotor speeds"):
        simulate("stevens2012", "hover", controller=lambda t, obs: [1.0, 2.0])
    sim = Simulator("stevens2012", "hover")
    with pytest.raises(ValueError, match="finite"):
        sim._batch.step(np.full((1, 5), np.nan))


def test_same_seed_same_observations():
    W = model.hover_rotor_speeds(load_vehicle("stevens2012"))
    runs = []
    for _ in range(2):
        sim = Simulator("stevens2012", "hover-wind", seed=4)
        runs.append(np.array([sim.step(W).p_N for _ in range(20)]))
    assert np.array_equal(runs[0], runs[1])
    other = Simulator("stevens2012", "hover-wind", seed=5)
    assert not np.array_equal(runs[0], np.array([other.step(W).p_N for _ in range(20)]))


def test_log_columns_unchanged_for_built_in_laws():
    assert len(COLUMNS) == lib.OC_LOG_NCOL
    assert ffi.sizeof("oc_observation") == lib.OC_OBS_N * 8


def test_the_worked_example_flies_like_the_built_in_law():
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parent.parent / "examples" / "python_controller.py"
    spec = importlib.util.spec_from_file_location("python_controller", path)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    sc = load_scenario("point-to-point").replace(duration_s=8.0)
    ours = simulate("stevens2012", sc, controller=example.QuaternionPD("stevens2012", sc), seed=1)
    builtin = simulate("stevens2012", sc, "pd", seed=1)
    assert ours.metadata["failure"] is None
    for k in ("x", "y", "z"):  # the quaternion error equals the Euler error to first order
        assert np.abs(np.asarray(ours.data[k]) - np.asarray(builtin.data[k])).max() < 5e-3
