"""M2 in closed loop: the targets of the M2 issue, the design, and M2 through every path (sensors, actuators,
batches, the command line)."""

import json
import math

import numpy as np
import pytest
from command_line import run_cli

import omnicopter as oc
from omnicopter import controllers, design
from omnicopter.batch import simulate_batch


def _tilt(r) -> float:
    return max(r.metrics["peak_roll_deg"], r.metrics["peak_pitch_deg"])


def test_level_translation_stays_level_in_m2_and_tilts_in_m1():
    """Target: no noise, motor lags: M2 peak |roll|, |pitch| < 0.5 deg, M1 > 1 deg, final error < 2 cm."""
    m1 = oc.simulate("stevens2012", "level-translation", mode="m1", noise=False)
    m2 = oc.simulate("stevens2012", "level-translation", mode="m2", noise=False)
    assert m1.metadata["actuators"] == "lag" and m2.metadata["mode"] == "m2"
    assert _tilt(m2) < 0.5 < 1.0 < _tilt(m1)
    assert m2.metrics["final_error_m"] < 0.02
    # the move was made by the fans: they tilted, and the lateral demand was met in full throughout
    assert np.ptp(np.degrees(m2.data["alpha"])) > 20 and np.all(m2.data["lateral_scale"] == 1.0)
    assert np.all(m1.data["alpha"] == m1.data["alpha"][0])


def test_lateral_disturbance_is_rejected_by_the_fans():
    """Target: under a 0.6 N peak lateral force, M2 peak tilt <= a quarter of M1's, RMS position error no worse."""
    sc = oc.load_scenario("disturbance-rejection")
    d = sc["disturbance"]
    assert sum(d["force_amplitude_n"]) == pytest.approx(0.6) and d["force_axes"] == (1.0, 1.0, 0.0)
    m1 = oc.simulate("stevens2012", sc, mode="m1", noise=False)
    m2 = oc.simulate("stevens2012", sc, mode="m2", noise=False)
    assert _tilt(m2) <= _tilt(m1) / 4
    assert m2.metrics["rms_tracking_error_m"] <= m1.metrics["rms_tracking_error_m"]


@pytest.mark.parametrize("mode", ["m1", "m2"])
def test_the_papers_fig3_move_flies_in_both_modes(mode):
    r = oc.simulate("stevens2012", "point-to-point", mode=mode, seed=3)
    assert not r.metadata["diverged"] and r.metrics["final_error_m"] < 0.2 and _tilt(r) < 10


def test_fan_commands_respect_the_tilt_range_and_the_servo_rate():
    r = oc.simulate("stevens2012", "point-to-point", mode="m2", seed=3, actuators="lag")
    v = oc.load_vehicle("stevens2012")
    cmd = np.column_stack([r.data[k + "_cmd"] for k in ("alpha", "beta", "gamma")])
    assert cmd.min() >= math.radians(v.servo_angle_min_deg) - 1e-6
    assert cmd.max() <= math.radians(v.servo_angle_max_deg) + 1e-6
    # log rows every 10 ms = 2.5 attitude ticks: at most 3 rate steps between rows
    step = math.radians(v.servo_rate_max_deg_s) / 250.0
    assert np.abs(np.diff(cmd, axis=0)).max() <= 3 * step + 1e-5


@pytest.mark.parametrize("sensors, actuators", [("imu", "esc"), ("imu", "lag"), ("paper", "esc")])
def test_m2_flies_on_every_sensor_and_actuator_path(sensors, actuators):
    sc = oc.load_scenario("level-translation").replace(sensors={"attitude": sensors}, actuators={"model": actuators})
    r = oc.simulate("stevens2012", sc, mode="m2", seed=2)
    assert not r.metadata["diverged"] and r.metrics["final_error_m"] < 0.3 and _tilt(r) < 3
    if actuators == "esc":  # the servos are driven by their pulse widths
        v = oc.load_vehicle("stevens2012")
        span = math.radians(v.servo_angle_max_deg - v.servo_angle_min_deg)
        per_us = span / (v.servo_pwm_max_us - v.servo_pwm_min_us)
        expected = math.radians(v.servo_angle_min_deg) + (r.data["servo3"].astype(float) - v.servo_pwm_min_us) * per_us
        assert np.abs(expected - r.data["alpha_cmd"]).max() <= per_us / 2 + 1e-6


def test_a_batch_of_one_is_the_single_m2_run_bit_for_bit():
    single = oc.simulate("stevens2012", "disturbance-rejection", mode="m2", seed=11)
    batch = simulate_batch("stevens2012", "disturbance-rejection", seeds=[11], mode="m2", log_every=1)
    np.testing.assert_array_equal(batch.log[0][:, 1:4], single.position())
    assert batch.metrics["rms_tracking_error_m"][0] == single.metrics["rms_tracking_error_m"]
    two = simulate_batch("stevens2012", "disturbance-rejection", seeds=[5, 11, 7], mode="m2", threads=2)
    assert two.metrics["rms_tracking_error_m"][1] == single.metrics["rms_tracking_error_m"]


def test_m2_model_and_lqr_design():
    v = oc.load_vehicle("stevens2012")
    A, B = design.m2_model(v)
    # six decoupled double integrators: the tilt does not enter the translation (the fans cancel it)
    assert np.count_nonzero(A) == 6 and np.all(A[[0, 2, 4, 6, 8, 10], [1, 3, 5, 7, 9, 11]] == 1)
    np.testing.assert_allclose(B[[1, 3, 5], [0, 1, 2]], 1 / v.mass_kg)
    np.testing.assert_allclose(B[6:, 3:], design.attitude_model(v)[1])
    res = design.m2_lqr(v)
    assert np.all(res.poles.real < 0)
    # the attitude block is the paper's K_c; the translation: kp = a_max / x_max (Bryson), as documented
    np.testing.assert_allclose(res.K[3:, 6:], design.paper_lqr(v).K, atol=1e-9)
    g = design.m2_gains(v)
    kp = np.array(design.M2_ACCEL_MAX_M_S2) / np.array(design.M2_POSITION_MAX_M)
    np.testing.assert_allclose(g.pos_kp, kp, rtol=1e-9)
    kd = np.sqrt(2 * kp + (np.array(design.M2_ACCEL_MAX_M_S2) / np.array(design.M2_VELOCITY_MAX_M_S)) ** 2)
    np.testing.assert_allclose(g.pos_kd, kd, rtol=1e-9)


def test_m2_is_refused_when_radial_thrust_makes_torque(tmp_path):
    """With the fans' reaction torques on, a radial thrust twists the body: the parts do not separate."""
    v = oc.load_vehicle("stevens2012").replace(fan_reaction_torque=True)
    fc = controllers.FlightController.create(v, mode="m2", lateral_accel_max_m_s2=1.0)
    with pytest.raises(oc.errors.InputFileError, match="fans.reaction_torque: M2 needs the fans. radial thrust"):
        fc.c_cache  # noqa: B018 - the cache's construction is the check


def test_scenario_mode_and_the_command_line(tmp_path):
    out = tmp_path / "lt"
    res = run_cli("run", "level-translation", "--mode", "m2", "--no-noise", "--no-plots", "--out", str(out))
    assert res.returncode == 0, res.stderr
    meta = json.loads((out / "run.json").read_text())
    assert meta["metadata"]["mode"] == "m2" and meta["metrics"]["peak_roll_deg"] < 0.5
    text = oc.scenario.builtin_scenario_text("hover").replace('law = "pd"', 'law = "pd"\nmode = "m3"')
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    res = run_cli("run", str(bad))
    assert res.returncode == 2 and "controller.mode" in res.stderr and "'m2'" in res.stderr


def test_m2_is_refused_when_the_tilt_range_reaches_horizontal():
    v = oc.load_vehicle("stevens2012").replace(servo_angle_min_deg=2.0)
    fc = controllers.FlightController.create(v, mode="m2", lateral_accel_max_m_s2=1.0)
    with pytest.raises(oc.errors.InputFileError, match="fan_servos.angle_min_deg: M2 needs the tilt range"):
        fc.c_cache  # noqa: B018 - the cache's construction is the check
    assert controllers.FlightController.create(v, mode="m1").c_cache is not None  # M1 does not tilt: fine


def test_the_flight_step_turns_the_fans_once_a_servo_frame():
    """IMU mode flies the flight step, as the board does: the fans' angles change once a servo frame (5 ticks at
    250 Hz and the standard 50 Hz servo frame; measured: 197 of 198 changes 5 ticks apart, one 6), never by more than
    a frame's servo travel (12 deg at 600 deg/s: the Fig. 3 step reaches it), the servo pulses with them."""
    v = oc.load_vehicle("stevens2012")
    frame = round(250 / v.servo_frame_hz)
    travel = math.radians(v.servo_rate_max_deg_s) * frame / 250
    sc = oc.load_scenario("point-to-point").replace(sensors={"attitude": "imu"}, actuators={"model": "esc"})
    r = oc.simulate("stevens2012", sc, mode="m2", seed=2, record_ticks=1000)
    rec, n = r.flight_record, r.flight_record_count
    angles = np.array([[rec[i].out.fan_angle_rad[k] for k in range(3)] for i in range(n)])
    servo = np.array([[rec[i].out.servo_us[k] for k in range(3)] for i in range(n)])
    changed = np.any(np.diff(angles, axis=0) != 0, axis=1)
    gaps = np.diff(np.flatnonzero(changed))
    assert changed.sum() > 150 and gaps.min() >= frame and np.median(gaps) == frame, np.bincount(gaps)
    steps = np.abs(np.diff(angles, axis=0)).max(axis=1)
    assert steps.max() <= travel + 1e-6 and steps.max() > 0.99 * travel
    np.testing.assert_array_equal(np.any(np.diff(servo, axis=0) != 0, axis=1) & ~changed, False)
