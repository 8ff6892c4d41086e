"""The paper's closed loop: targets reached, laws agree, tracking bounds, determinism, take-off and landing."""

import numpy as np
import pytest
from omnicopter._core import ffi, lib

from omnicopter import load_scenario
from omnicopter.simulate import simulate

LAWS = ("pd", "lyapunov", "lqr")
TARGET = np.array([0.5, 0.5, -0.8])


@pytest.fixture(scope="module")
def p2p():
    return {law: simulate("stevens2012", "point-to-point", law, seed=7) for law in LAWS}


@pytest.mark.parametrize("law", LAWS)
def test_each_law_reaches_the_target_without_noise(law):
    r = simulate("stevens2012", "point-to-point", law, noise=False, disturbance=False)
    assert np.linalg.norm(r.position()[-1] - TARGET) < 1e-3
    assert r.metrics["settling_time_s"] < 3.0
    assert r.metrics["overshoot_percent"] < 5.0
    assert not r.metadata["diverged"]


def test_each_law_reaches_the_target_with_noise_and_disturbances(p2p):
    """Measured: 2.4 cm from the target over the last 2 s for each law (seed 7); the bound is 6 cm, below the
    10 cm noise std."""
    for law, r in p2p.items():
        final = r.position()[-200:]  # the last 2 s
        assert np.linalg.norm(final.mean(axis=0) - TARGET) < 0.06, law
        assert r.metrics["peak_roll_deg"] < 10 and r.metrics["peak_pitch_deg"] < 10


def test_equivalent_gains_give_almost_identical_responses(p2p):
    """The paper's claim, quantified: PD and Lyapunov agree to float rounding (< 0.1 mm); LQR, which uses
    Euler-angle rather than body rates, within 2 mm (measured 0.8 mm, seed 7) over the 1.07 m move."""
    pos = {law: r.position() for law, r in p2p.items()}
    assert np.max(np.linalg.norm(pos["pd"] - pos["lyapunov"], axis=1)) < 1e-4
    assert np.max(np.linalg.norm(pos["pd"] - pos["lqr"], axis=1)) < 2e-3


def test_trajectory_tracking_with_noise():
    """Measured: RMS 5.3 cm, max 17 cm (seed 2012); bounds 10 and 30 cm."""
    r = simulate("stevens2012", "trajectory", "pd", seed=2012)
    assert r.metrics["rms_tracking_error_m"] < 0.10
    assert r.metrics["max_tracking_error_m"] < 0.30


def test_trajectory_tracking_without_noise():
    """Without noise what is left is the attitude loop's lag behind the fed-forward tilt (measured RMS 4.9 cm,
    largest in the blend-in); the altitude channel, actuated directly, tracks to about 1 mm."""
    r = simulate("stevens2012", "trajectory", "pd", noise=False)
    assert r.metrics["rms_tracking_error_m"] < 0.07
    assert np.abs(r.data["z"] - r.data["z_ref"]).max() < 3e-3


def test_same_seed_same_bytes_different_seed_different(tmp_path):
    paths = []
    for i, seed in enumerate((3, 3, 4)):
        r = simulate("stevens2012", "hover", "lqr", seed=seed)
        r.to_csv(tmp_path / f"{i}.csv")
        r.to_parquet(tmp_path / f"{i}.parquet")
        paths.append(i)
    read = lambda name: (tmp_path / name).read_bytes()  # noqa: E731
    assert read("0.csv") == read("1.csv")
    assert read("0.parquet") == read("1.parquet")
    assert read("0.csv") != read("2.csv")


def test_takeoff_land_ends_at_rest_on_the_ground(vehicle):
    r = simulate(vehicle, "takeoff-land", "pd", seed=1)
    d = r.data
    assert d["z"].min() < -0.7  # it flew
    rest = vehicle.weight_n / vehicle.gear_stiffness_n_m
    assert d["z"][-1] == pytest.approx(rest, rel=1e-2)  # resting on the gear
    assert abs(d["vz"][-1]) < 1e-6 and np.hypot(d["vx"][-1], d["vy"][-1]) < 1e-6
    assert max(d[f"omega{i}"][-1] for i in range(1, 6)) < 1e-6
    assert abs(d["roll"][-1]) < 1e-3 and abs(d["pitch"][-1]) < 1e-3


def test_noise_off_and_disturbance_off_switches():
    sc = load_scenario("hover")
    quiet = simulate("stevens2012", sc, noise=False, disturbance=False)
    # float32 flight code against a float64 trim: sub-micrometre drift
    np.testing.assert_allclose(quiet.position(), np.tile([0, 0, -1.0], (len(quiet.t), 1)), atol=1e-5)
    disturbed = simulate("stevens2012", sc, noise=False)
    assert 1e-5 < np.abs(disturbed.position() - [0, 0, -1]).max() < 0.05


def test_rng_normal_statistics():
    r = ffi.new("oc_rng *")
    lib.oc_rng_seed(r, 12345)
    x = np.array([lib.oc_rng_normal(r) for _ in range(200_000)])
    assert abs(x.mean()) < 0.01
    assert x.var() == pytest.approx(1.0, abs=0.01)
    assert abs(np.mean(x[:-1] * x[1:])) < 0.01  # white


def test_measurement_noise_has_the_scenario_variance():
    """Motors stopped on the ground: the position loop still runs on noisy measurements, and with its
    damping gain zeroed its desired roll is -kp n_y / g (yaw 0), so std(roll_des) g / kp = sigma_position."""
    sc = load_scenario("hover").replace(
        disturbance={"enabled": False},
        initial={"rotors": "off", "position_m": [0, 0, 0]},
        reference={"waypoints": [[0.0, 0.0, 0.0, 0.0, 0.0]], "disarm_at_s": 0.0},
        rates={"log_hz": 50.0},
    )
    r = simulate("stevens2012", sc, noise=True, pos_kd=(0.0, 0.0, 0.0))
    kp = r.metadata["gains"]["pos_kp"][1]
    sigma = np.std(r.data["roll_des"]) * 9.81 / kp
    assert sigma == pytest.approx(np.sqrt(sc["noise"]["position_variance_m2"]), rel=0.1)
