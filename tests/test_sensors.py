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
    """A 110 mAh pack cannot feed a 200 W hover for long: the run records when the terminal voltage fell under the
    empty level (cells x cell_empty_v), in the metrics, run.json's events and a warning of the command line (the
    pack is not flat yet at 20 s: the run flies to its end)."""
    import json

    import omnicopter as oc

    v = oc.load_vehicle("stevens2012").replace(battery_capacity_mah=110.0)
    r = oc.simulate(v, "hover", seed=1, actuators="esc")
    empty = v.battery_cells * v.battery_cell_empty_v
    t_empty = r.metrics["battery_empty_s"]
    assert 0 < t_empty < 20 and r.metadata["failure"] is None
    first = np.flatnonzero(r.data["battery_v"] < empty)[0]
    assert t_empty == pytest.approx(r.t[first], abs=1e-12)
    assert r.metadata["events"] == [
        {"t_s": t_empty, "event": "battery empty", "detail": f"terminal voltage under {empty:g} V"}
    ]
    assert oc.simulate("stevens2012", "hover", seed=1).metadata["events"] == []
    path = tmp_path / "small.toml"
    text = oc.params.resources.files("omnicopter").joinpath("vehicles", "stevens2012.toml").read_text()
    path.write_text(text.replace("capacity_mah = 2700.0", "capacity_mah = 110.0"))
    out = tmp_path / "run"
    res = run_cli(
        "run", "hover", "--vehicle", str(path), "--actuators", "esc", "--no-plots", "--quiet", "--out", str(out)
    )
    assert res.returncode == 0 and "warning: battery empty at t =" in res.stderr
    assert json.loads((out / "run.json").read_text())["metadata"]["events"][0]["event"] == "battery empty"


def _pack_energy_j(v, n=100_000):
    """The energy a full pack holds: its open-circuit voltage (core/model/oc_power.h) integrated over the charge."""
    s = (np.arange(n) + 0.5) / n
    v_oc = v.battery_cells * (v.battery_cell_full_v - (v.battery_cell_full_v - v.battery_cell_empty_v) * s)
    tail = 0.02  # OC_BATTERY_TAIL
    u = (s - (1.0 - tail)) / tail
    v_oc = np.where(s > 1.0 - tail, v_oc * (1.0 - u * u), v_oc)
    return float(v_oc.mean() * v.battery_capacity_mah * 3.6)


def test_an_empty_battery_gives_no_energy():
    """A 1 mAh pack, hovering at 1 m on ESCs, logged every physics step: under the empty level at 0.18 s, flat at
    0.22 s: the open-circuit voltage falls steeply over the last 2 % of the charge to 0, and the voltage, the ESC
    speeds and the thrust with it; the vehicle drops and the run stops with ground_strike (it flew on at 10 V and
    20 A for the whole run before). The charge drawn never exceeds the capacity, the energy never what the pack
    holds; the batch flies it bit for bit as the single run."""
    import omnicopter as oc
    from omnicopter.batch import simulate_batch
    from omnicopter.results import COLUMNS

    v = oc.load_vehicle("stevens2012").replace(battery_capacity_mah=1.0)
    sc = load_scenario("hover").replace(actuators={"model": "esc"}, rates={"log_hz": 1000.0})
    r = simulate(v, sc, seed=1)
    d, t = r.data, r.t
    assert 0.15 < r.metrics["battery_empty_s"] < 0.2
    assert r.metadata["failure"]["check"] == "ground_strike" and r.metadata["failure"]["t_s"] < 1.0
    flat = t[np.flatnonzero(d["battery_v"] <= 1e-9)[0]]
    assert 0.2 < flat < 0.25 and np.all(d["battery_v"][t >= flat] <= 1e-9) and np.all(d["battery_a"][t >= flat] == 0)
    thrust = sum(v.c_params.thrust_coeff_n_s2[i] * d[f"omega{i + 1}"] ** 2 for i in range(5))
    hover = v.mass_kg * 9.80665
    assert thrust[t < flat].min() > 0.7 * hover and thrust[t > flat + 0.1].max() < 0.2 * hover
    assert d["vz"][-1] > 4.0  # falling
    dt = 1.0 / sc["rates"]["physics_hz"]
    drawn_c = float(np.sum(d["battery_a"][1:]) * dt)  # row k: the current drawn over the step before it
    assert drawn_c <= v.battery_capacity_mah * 3.6 * (1 + 1e-9) and drawn_c > 0.99 * v.battery_capacity_mah * 3.6
    assert float(np.sum((d["battery_v"] * d["battery_a"])[1:]) * dt) < _pack_energy_j(v)
    b = simulate_batch(v, sc, seeds=[1], log_every=1)
    assert np.array_equal(np.column_stack([d[k] for k in COLUMNS]), b.log[0][: len(t)], equal_nan=True)
    assert b.metrics["failure_t_s"][0] == r.metadata["failure"]["t_s"]


def test_speed_commands_stop_when_the_pack_cannot_power_them():
    """With motor lags (speed commands: the pack's voltage does not limit them) a flat pack cannot be flown on:
    battery_depleted, as soon as it cannot give the rotors' power, the terminal voltage named; ideal actuators alike."""
    import omnicopter as oc

    v = oc.load_vehicle("stevens2012").replace(battery_capacity_mah=1.0)
    for actuators in ("lag", "ideal"):
        r = oc.simulate(v, "hover", seed=1, actuators=actuators)
        f = r.metadata["failure"]
        assert f["check"] == "battery_depleted" and 0.18 < f["t_s"] < 0.25 and f["value"] < 6.0, (actuators, f)
        assert r.metrics["battery_empty_s"] < f["t_s"]


def test_the_battery_knee_is_continuous_and_reaches_zero(vehicle):
    """oc_battery_output: the linear law down to 98 % used, then the knee, continuous in value, falling to 0 at a
    full discharge; the current held at V_oc / (2 R) once the pack cannot give the rotors' power."""
    b = ffi.new("oc_battery_state *")
    v, i = ffi.new("double *"), ffi.new("double *")
    cap = vehicle.battery_capacity_mah * 3.6
    speeds = list(model.hover_rotor_speeds(vehicle))
    out = []
    for share in (0.98 - 1e-9, 0.98 + 1e-9, 0.99, 0.999, 1.0, 1.5):
        b.charge_used_c = share * cap
        lib.oc_battery_output(vehicle.c_params, b, [0.0] * 5, v, i)
        out.append(v[0])
    lin = 3 * (4.2 - 0.7 * 0.98)
    assert out[0] == pytest.approx(lin, rel=1e-8) and out[1] == pytest.approx(lin, rel=1e-8)
    assert out[2] == pytest.approx(3 * (4.2 - 0.7 * 0.99) * 0.75) and out[4] == 0.0 and out[5] == 0.0
    b.charge_used_c = 0.999 * cap
    lib.oc_battery_output(vehicle.c_params, b, [0.0] * 5, v, i)
    v_oc = v[0]
    lib.oc_battery_output(vehicle.c_params, b, speeds, v, i)
    assert i[0] == pytest.approx(v_oc / (2 * vehicle.battery_internal_resistance_ohm)) and v[0] == pytest.approx(
        v_oc / 2
    )
