"""IMU model, attitude estimator, motor commands and the ESC/battery model."""

import numpy as np
import pytest
from command_line import run_cli
from omnicopter._core import ffi, lib

from omnicopter import load_scenario, model, simulate
from omnicopter.controllers import FlightController


def test_accelerometer_reads_specific_force_at_rest(vehicle):
    """Hovering (v' = 0) level: f_B = R^T (0 - g e3) = (0, 0, -g), plus the vehicle file's bias."""
    x = np.zeros(model.NX_PLANT)
    x[:13] = model.body_state((0, 0, -1))
    x[model.X_ROTOR : model.X_ROTOR + 5] = model.hover_rotor_speeds(vehicle)
    x[model.X_FAN :] = np.pi / 2
    xdot = np.zeros(model.NX_PLANT)
    xdot[:13] = model.state_derivative(vehicle, x[:13], x[model.X_ROTOR : model.X_ROTOR + 5])
    p = ffi.new("oc_vehicle_params *", vehicle.c_params[0])
    p.imu_gyro_noise_rad_s_rthz = p.imu_accel_noise_m_s2_rthz = p.imu_heading_noise_rad = 0.0
    p.imu_gyro_bias_walk_rad_s_rts = p.imu_accel_bias_walk_m_s2_rts = 0.0
    s, rng, out = ffi.new("oc_imu_state *"), ffi.new("oc_rng *"), ffi.new("oc_imu_sample *")
    lib.oc_imu_reset(p, s)
    lib.oc_rng_seed(rng, 1)
    lib.oc_imu_sample_state(p, s, rng, ffi.from_buffer("double[]", x), ffi.from_buffer("double[]", xdot), 0.004, out)
    np.testing.assert_allclose(
        list(out.accel_B), np.array([0, 0, -vehicle.gravity_m_s2]) + vehicle.imu_accel_bias_m_s2, atol=1e-9
    )
    np.testing.assert_allclose(list(out.gyro_B), vehicle.imu_gyro_bias_rad_s, atol=1e-12)


def test_imu_noise_has_the_datasheet_density(vehicle):
    """Per-sample std = density x sqrt(rate / 2)."""
    p = vehicle.c_params
    s, rng, out = ffi.new("oc_imu_state *"), ffi.new("oc_rng *"), ffi.new("oc_imu_sample *")
    lib.oc_imu_reset(p, s)
    lib.oc_rng_seed(rng, 3)
    x = np.zeros(model.NX_PLANT)
    x[6] = 1.0
    xdot = np.zeros(model.NX_PLANT)
    xb, xdb = ffi.from_buffer("double[]", x), ffi.from_buffer("double[]", xdot)
    g = []
    for _ in range(20000):
        lib.oc_imu_sample_state(p, s, rng, xb, xdb, 0.004, out)
        g.append(list(out.gyro_B))
    g = np.diff(np.array(g), axis=0)  # differences remove the slowly walking bias
    expected = vehicle.imu_gyro_noise_density_rad_s_rthz * np.sqrt(250 / 2)
    assert np.std(g) / np.sqrt(2) == pytest.approx(expected, rel=0.05)


def test_estimator_tracks_the_attitude_in_flight():
    """IMU mode through the flight code's Mahony filter, hover with disturbances: the estimate stays within
    1 deg RMS of the truth (measured roll 0.44, pitch 0.21, yaw 0.22 deg, seed 2; the accelerometer's residual
    bias alone tilts it by 0.3 deg) and the vehicle holds its height."""
    r = simulate("stevens2012", load_scenario("hover").replace(sensors={"attitude": "imu"}), seed=2)
    d = r.data
    for used, true, bound in (("roll_used", "roll", 1.0), ("pitch_used", "pitch", 1.0), ("yaw_used", "yaw", 1.0)):
        err = np.degrees(np.angle(np.exp(1j * (d[used] - d[true]))))
        assert np.sqrt(np.mean(err[100:] ** 2)) < bound, used
    assert abs(np.mean(d["z"][-500:]) + 1.0) < 0.2


def test_estimator_learns_a_gyro_bias():
    from omnicopter import load_vehicle

    v = load_vehicle("stevens2012").replace(imu_gyro_bias_rad_s=(0.05, -0.04, 0.0))
    fc = FlightController.create(v)
    est = ffi.addressof(fc.c_params, "est")
    s = ffi.new("oc_est_state *")
    lib.oc_est_reset(s)
    gyro = [0.05, -0.04, 0.0]
    accel = [0.0, 0.0, -9.81]
    for _ in range(250 * 120):  # two minutes at rest
        lib.oc_est_update(est, s, gyro, accel, 0.0, 1, 0.004)
        e = ffi.new("float[3]")
        t = ffi.new("float *")
        lib.oc_est_euler(s, e, t)
    np.testing.assert_allclose(list(s.bias_rad_s), gyro, atol=2e-3)
    np.testing.assert_allclose(list(e), 0.0, atol=2e-3)


def test_motor_commands_invert_the_esc_model(vehicle):
    """pwm = pwm_min + (pwm_max - pwm_min) Omega / (k_v V), rounded; the plant's ESC model maps it back
    to within one microsecond's worth of speed."""
    fc = FlightController.create(vehicle)
    motor = ffi.addressof(fc.c_params, "motor")
    speeds = [300.0, 500.0, 1000.0, 2000.0, 2900.0]
    for volts in (12.6, 11.1, 10.6):
        pwm = ffi.new("uint16_t[5]")
        lib.oc_motor_commands(motor, speeds, volts, pwm)
        back = ffi.new("double[5]")
        lib.oc_esc_speeds(vehicle.c_params, pwm, volts, back)
        kv = np.array(vehicle.speed_per_volt_rad_s_v)
        per_us = kv * volts / (vehicle.esc_pwm_max_us - vehicle.esc_pwm_min_us)
        assert np.all(np.abs(np.array(list(back)) - speeds) <= 0.5 * per_us + 1e-6)


def test_battery_sags_under_load_and_discharges(vehicle):
    b = ffi.new("oc_battery_state *")
    v0, i0 = ffi.new("double *"), ffi.new("double *")
    lib.oc_battery_output(vehicle.c_params, b, [0.0] * 5, v0, i0)
    assert v0[0] == pytest.approx(3 * 4.2) and i0[0] == 0.0
    v1, i1 = ffi.new("double *"), ffi.new("double *")
    lib.oc_battery_output(vehicle.c_params, b, list(model.hover_rotor_speeds(vehicle)), v1, i1)
    assert 1.0 < i1[0] < 30.0 and v1[0] == pytest.approx(12.6 - vehicle.battery_internal_resistance_ohm * i1[0])
    b.charge_used_c = vehicle.battery_capacity_mah * 3.6 / 2
    v2, i2 = ffi.new("double *"), ffi.new("double *")
    lib.oc_battery_output(vehicle.c_params, b, [0.0] * 5, v2, i2)
    assert v2[0] == pytest.approx(3 * (4.2 + 3.5) / 2)


def test_esc_mode_flies_like_speed_commands():
    sc = load_scenario("hover").replace(noise={"enabled": False}, disturbance={"enabled": False})
    lag = simulate("stevens2012", sc)
    esc = simulate("stevens2012", sc.replace(actuators={"model": "esc"}))
    assert np.max(np.abs(esc.position() - lag.position())) < 5e-3  # pulse-width quantisation only
    assert esc.data["battery_v"][-1] < esc.data["battery_v"][0]
    assert 1000 < esc.data["pwm1"][-1] < 2000


def test_a_depleted_battery_is_an_event_not_silent(tmp_path):
    """A 30 mAh pack cannot feed a 200 W hover for long: the run records when the terminal voltage fell under the
    empty level (cells x cell_empty_v), in the metrics, run.json's events and a warning of the command line."""
    import json

    import omnicopter as oc

    v = oc.load_vehicle("stevens2012").replace(battery_capacity_mah=30.0)
    r = oc.simulate(v, "hover", seed=1, actuators="esc")
    empty = v.battery_cells * v.battery_cell_empty_v
    t_empty = r.metrics["battery_empty_s"]
    assert 0 < t_empty < 20
    first = np.flatnonzero(r.data["battery_v"] < empty)[0]
    assert t_empty == pytest.approx(r.t[first], abs=1e-12)
    assert r.metadata["events"] == [
        {"t_s": t_empty, "event": "battery empty", "detail": f"terminal voltage under {empty:g} V"}
    ]
    assert oc.simulate("stevens2012", "hover", seed=1).metadata["events"] == []
    path = tmp_path / "small.toml"
    text = oc.params.resources.files("omnicopter").joinpath("vehicles", "stevens2012.toml").read_text()
    path.write_text(text.replace("capacity_mah = 2700.0", "capacity_mah = 30.0"))
    out = tmp_path / "run"
    res = run_cli(
        "run", "hover", "--vehicle", str(path), "--actuators", "esc", "--no-plots", "--quiet", "--out", str(out)
    )
    assert res.returncode == 0 and "warning: battery empty at t =" in res.stderr
    assert json.loads((out / "run.json").read_text())["metadata"]["events"][0]["event"] == "battery empty"
