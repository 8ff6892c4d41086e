"""The flight code's supervisor (core/fc/oc_supervisor.h): arming, landing, the IMU failsafe and the telemetry
packet, on the host build through the C functions and in closed-loop simulations of the flight step (the AVR
replays the same paths in tests/test_firmware.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from omnicopter._core import ffi, lib
from oracle import crc_mcrf4xx

import omnicopter as oc
from omnicopter.controllers import FlightController
from omnicopter.errors import InputFileError

FC = FlightController.create("stevens2012", "pd")
SV = ffi.addressof(FC.c_params, "sv")


def _state():
    s = ffi.new("oc_supervisor_state *")
    lib.oc_supervisor_reset(s, 1)
    return s


def test_imu_checks_catch_a_failed_read_an_out_of_range_or_nan_sample_and_a_stuck_sensor():
    s = _state()
    ok_g, ok_a = [0.01, -0.02, 0.03], [0.1, -0.2, -9.8]
    assert lib.oc_supervisor_check_imu(SV, s, 0, ok_g, ok_a) == lib.OC_CAUSE_IMU_READ
    assert lib.oc_supervisor_check_imu(SV, s, 1, [math.radians(2000.0), 0.0, 0.0], ok_a) == lib.OC_CAUSE_IMU_RANGE
    assert lib.oc_supervisor_check_imu(SV, s, 1, ok_g, [0.0, 0.0, -8.1 * 9.80665]) == lib.OC_CAUSE_IMU_RANGE
    assert lib.oc_supervisor_check_imu(SV, s, 1, [float("nan"), 0.0, 0.0], ok_a) == lib.OC_CAUSE_IMU_RANGE
    assert lib.oc_supervisor_check_imu(SV, s, 1, [-math.radians(1999.0), 0.0, 0.0], ok_a) == lib.OC_CAUSE_NONE
    # stuck: stuck_ticks identical samples in a row (0.1 s at 250 Hz), not one fewer; a change resets the count
    s = _state()
    n = SV.stuck_ticks
    assert n == 25
    causes = [lib.oc_supervisor_check_imu(SV, s, 1, ok_g, ok_a) for _ in range(n + 1)]
    assert causes[:n] == [0] * n and causes[n] == lib.OC_CAUSE_IMU_STUCK
    assert lib.oc_supervisor_check_imu(SV, s, 1, [0.0100001, -0.02, 0.03], ok_a) == lib.OC_CAUSE_NONE


def test_arming_needs_level_still_and_throttle_low():
    level, still = math.cos(math.radians(5.0)), [0.01, 0.0, -0.01]
    assert lib.oc_supervisor_may_arm(SV, level, still, 0.0)
    assert not lib.oc_supervisor_may_arm(SV, math.cos(math.radians(15.0)), still, 0.0)
    assert not lib.oc_supervisor_may_arm(SV, level, [0.0, 0.3, 0.0], 0.0)
    assert not lib.oc_supervisor_may_arm(SV, level, still, 0.5)
    assert not lib.oc_supervisor_may_arm(SV, float("nan"), still, 0.0)


def test_telemetry_packet_frames_as_mavlink_v1_with_an_independent_crc():
    s = _state()
    s.state, s.cause, s.overruns = lib.OC_STATE_FAILSAFE, lib.OC_CAUSE_IMU_STUCK, 7
    out = ffi.new("uint8_t[]", lib.OC_TELEMETRY_BYTES)
    lib.oc_telemetry_pack(s, 123456, 11.1, 3, 9, out)
    b = bytes(out)
    assert b[0] == 0xFE and b[1] == 12 and b[2] == 9 and b[5] == lib.OC_TELEMETRY_MSG_ID
    tick = int.from_bytes(b[6:10], "little")
    overruns, mv = int.from_bytes(b[10:12], "little"), int.from_bytes(b[12:14], "little")
    assert (tick, overruns, mv, b[14], b[15], int.from_bytes(b[16:18], "little")) == (123456, 7, 11100, 2, 3, 3)

    assert crc_mcrf4xx(b"123456789") == 0x6F91  # the CRC catalogue's check value for CRC-16/MCRF4XX
    assert int.from_bytes(b[18:20], "little") == crc_mcrf4xx(b[1:18] + bytes([lib.OC_TELEMETRY_CRC_EXTRA]))


HOVER = oc.load_scenario("hover").replace(sensors={"attitude": "imu"}, duration_s=12.0, checks={"stuck_s": 30.0})


@pytest.mark.parametrize("kind, cause", [("read", 1), ("range", 2), ("stuck", 3)])
@pytest.mark.parametrize("mode", ["m1", "m2"])
def test_an_imu_fault_in_flight_descends_at_the_set_rate_and_disarms_on_touchdown(kind, cause, mode):
    """Hover at 1 m, the IMU fails at 5 s: the failsafe within 0.1 s (stuck: its 0.1 s of identical samples),
    descending at 0.5 m/s, level within a few degrees, touchdown at well under 2 m/s, disarmed (rotors stopped)
    within 1.5 s of it."""
    sc = HOVER.replace(faults={"imu_at_s": 5.0, "imu_kind": kind})
    r = oc.simulate("stevens2012", sc, "pd", seed=1, mode=mode)
    d = r.data
    state = d["flight_state"].astype(int)
    t_fs = d["t"][np.argmax(state == 2)]
    assert 5.0 <= t_fs <= 5.11
    assert set(state[d["t"] < 5.0]) == {1}
    assert int(d["failsafe_cause"][-1]) == cause
    descending = (d["t"] > t_fs + 0.8) & (d["z"] < -0.1)
    assert np.median(d["vz"][descending]) == pytest.approx(0.5, abs=0.05)
    assert np.degrees(np.maximum(np.abs(d["roll"]), np.abs(d["pitch"]))).max() < 5.0
    touchdown = d["t"][np.argmax(d["z"] > -0.005)]
    t_off = d["t"][np.argmax(state == 0)]
    assert 0.0 < t_off - touchdown < 1.5
    assert d["omega1_cmd"][-1] == 0.0 and d["pwm1"][-1] == 1000
    assert r.metadata.get("failure") is None


def test_a_vehicle_armed_on_the_ground_flies_lands_and_disarms_itself():
    base = oc.load_scenario("takeoff-land")
    wp = [list(w) for w in base["reference"]["waypoints"]]
    wp[-1][3] = 0.1  # the landing's reference ends 10 cm under the ground: the vehicle is pressed down
    sc = base.replace(
        sensors={"attitude": "imu"},
        initial={"armed": False, "arm_at_s": 0.5},
        reference={"disarm_at_s": -1.0, "waypoints": wp},
    )
    d = oc.simulate("stevens2012", sc, "pd", seed=2).data
    state = d["flight_state"].astype(int)
    before = d["t"] < 0.5
    assert set(state[before]) == {0} and set(d["pwm1"][before]) == {1000}  # the stop pulse until armed
    changes = [(round(float(d["t"][i + 1]), 2), int(state[i + 1])) for i in np.nonzero(np.diff(state))[0]]
    assert changes[0] == (0.5, 1) and changes[-1][1] == 0 and len(changes) == 2
    assert 12.5 < changes[-1][0] < 14.0  # after the reference reaches the ground at 13 s
    assert d["z"].min() < -0.9  # it flew


def test_a_tilted_vehicle_does_not_arm():
    sc = oc.load_scenario("takeoff-land").replace(
        sensors={"attitude": "imu"},
        initial={"armed": False, "arm_at_s": 0.2, "euler_deg": [20.0, 0.0, 0.0], "position_m": [0.0, 0.0, -2.0]},
        reference={"disarm_at_s": -1.0},
        duration_s=1.0,
        checks={"stuck_s": 30.0, "flipped_s": 30.0},
    )
    d = oc.simulate("stevens2012", sc, "pd", seed=1).data
    assert set(d["flight_state"].astype(int)) == {0}


def test_supervisor_needs_the_imu_path(tmp_path):
    text = oc.scenario.builtin_scenario_text("hover")
    for edited, field in (
        (text.replace("[initial]\n", "[initial]\narmed = false\n"), "initial.armed"),
        (text + "\n[faults]\nimu_at_s = 1.0\n", "faults.imu_at_s"),
    ):
        f = tmp_path / "s.toml"
        f.write_text(edited)
        with pytest.raises(InputFileError, match=field.replace(".", r"\.")):
            oc.load_scenario(f)


# ---- the documented thresholds, at them and one step either side -------------------------------------------------
def test_landing_is_detected_at_exactly_landed_ticks_position_updates():
    """Landed once the conditions held for landed_ticks position updates on end: at that update, not one later."""
    s = _state()
    s.airborne = 1
    s.depth_filtered = s.v_down_filtered = 0.0
    depth = 10 * SV.landed_depth_m  # the reference well below the vehicle, the vehicle still
    n = int(SV.landed_ticks)
    landed = [lib.oc_supervisor_landed(SV, s, 0.0, depth, 0) for _ in range(n + 60)]
    first = landed.index(1)
    # the depth's low-pass needs updates to pass landed_depth; from then on the count runs
    filtered, k = 0.0, 0
    while filtered <= SV.landed_depth_m:
        filtered += SV.speed_filter_gain * (depth - filtered)
        k += 1
    # update i (from 0) is the (i - k + 2)-th on end once the depth has passed, k updates in: landed at n of them
    assert first == n + k - 2, (first, k, n)
    assert all(landed[first:])


def test_the_landing_counter_restarts_when_the_vehicle_moves():
    s = _state()
    s.airborne = 1
    s.depth_filtered = 1.0
    n = int(SV.landed_ticks)
    for _ in range(n - 1):
        assert lib.oc_supervisor_landed(SV, s, 0.0, 1.0, 0) == 0
    s.v_down_filtered = 0.0
    assert lib.oc_supervisor_landed(SV, s, 10 * SV.landed_speed_m_s / SV.speed_filter_gain, 1.0, 0) == 0
    assert s.landed_count == 0


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_arming_refuses_a_turn_about_any_axis_at_the_rate_limit(axis):
    level = math.cos(math.radians(1.0))
    rate = [0.0, 0.0, 0.0]
    rate[axis] = SV.arm_rate_max_rad_s  # at the limit: "below" it is what arms
    assert lib.oc_supervisor_arm_refusal(SV, level, rate, 0.0) == lib.OC_ARM_REFUSED_RATE
    rate[axis] = -SV.arm_rate_max_rad_s
    assert not lib.oc_supervisor_may_arm(SV, level, rate, 0.0)
    rate[axis] = 0.999 * SV.arm_rate_max_rad_s
    assert lib.oc_supervisor_may_arm(SV, level, rate, 0.0)


def test_arming_refusals_say_which_check_failed_first():
    still = [0.0, 0.0, 0.0]
    tilt_min = SV.arm_tilt_cos_min
    assert lib.oc_supervisor_arm_refusal(SV, tilt_min, still, 0.0) == lib.OC_ARM_OK
    assert lib.oc_supervisor_arm_refusal(SV, tilt_min * (1 - 1e-6), still, 0.0) == lib.OC_ARM_REFUSED_TILT
    assert lib.oc_supervisor_arm_refusal(SV, 1.0, still, SV.arm_throttle_max) == lib.OC_ARM_REFUSED_THROTTLE
    assert lib.oc_supervisor_arm_refusal(SV, 1.0, still, float("nan")) == lib.OC_ARM_REFUSED_THROTTLE


def test_a_reset_starts_the_stuck_count_afresh():
    """After a reset the first sample is compared with nothing: a sensor stuck at the same value as before the reset
    is called stuck after stuck_ticks identical samples again, not one sooner."""
    s = _state()
    g, a = [0.01, -0.02, 0.03], [0.1, -0.2, -9.8]
    n = SV.stuck_ticks
    for _ in range(n - 1):
        assert lib.oc_supervisor_check_imu(SV, s, 1, g, a) == lib.OC_CAUSE_NONE
    lib.oc_supervisor_reset(s, 1)
    causes = [lib.oc_supervisor_check_imu(SV, s, 1, g, a) for _ in range(n + 1)]
    assert causes[:n] == [0] * n and causes[n] == lib.OC_CAUSE_IMU_STUCK


def test_the_telemetry_packs_the_battery_voltage_in_millivolts_within_16_bits():
    """uint16 mV, rounded: nothing below 0 (a negative or NaN reading packs as 0), 65,535 at and above 65.535 V."""
    s = _state()
    out = ffi.new("uint8_t[]", lib.OC_TELEMETRY_BYTES)
    for volts, mv in [
        (11.1, 11100),
        (0.0004, 0),
        (0.0006, 1),
        (0.0, 0),
        (-0.2, 0),
        (-70.0, 0),
        (float("nan"), 0),
        (65.534, 65534),
        (65.535, 65535),
        (65.6, 65535),
        (1e9, 65535),
    ]:
        lib.oc_telemetry_pack(s, 1, volts, 0, 0, out)
        assert int.from_bytes(bytes(out)[12:14], "little") == mv, volts


def test_the_telemetry_packs_overruns_beyond_16_bits_as_the_largest_count():
    s = _state()
    out = ffi.new("uint8_t[]", lib.OC_TELEMETRY_BYTES)
    for overruns, packed in [(70_000, 65_535), (65_535, 65_535), (65_534, 65_534), (2**31 - 1, 65_535)]:
        s.overruns = overruns
        lib.oc_telemetry_pack(s, 1, 11.1, 0, 0, out)
        assert int.from_bytes(bytes(out)[10:12], "little") == packed


# ---- the estimator's documented limits ------------------------------------------------------------------------------
EST = ffi.addressof(FC.c_params, "est")


def _aligned():
    s = ffi.new("oc_est_state *")
    lib.oc_est_reset(s)
    lib.oc_est_update(EST, s, [0.0, 0.0, 0.0], [0.0, 0.0, -EST.gravity_m_s2], 0.0, 0, 0.004)
    assert s.initialised
    return s


def _tilt(s):
    q = list(s.q)
    return 1.0 - 2.0 * (q[1] ** 2 + q[2] ** 2)  # cos(tilt)


@pytest.mark.parametrize("g_multiple", [1.8, 0.2])
def test_a_sustained_acceleration_far_from_gravity_is_not_taken_for_gravity(g_multiple):
    """A specific force whose magnitude differs from g by accel_reject or more (a thrust transient, free fall) makes
    no correction: the level estimate stays level however long it lasts."""
    s = _aligned()
    g = EST.gravity_m_s2
    assert abs(g_multiple * g - g) >= EST.accel_reject_m_s2
    tilted = [g_multiple * g * math.sin(0.5), 0.0, -g_multiple * g * math.cos(0.5)]
    for _ in range(2500):  # 10 s at 250 Hz
        lib.oc_est_update(EST, s, [0.0, 0.0, 0.0], tilted, 0.0, 0, 0.004)
    assert _tilt(s) > math.cos(math.radians(0.01))
    assert list(s.bias_rad_s) == [0.0, 0.0, 0.0]


def test_a_sample_near_gravity_is_taken_and_tilts_the_estimate_toward_it():
    s = _aligned()
    g = EST.gravity_m_s2
    tilted = [g * math.sin(0.2), 0.0, -g * math.cos(0.2)]
    for _ in range(2500):
        lib.oc_est_update(EST, s, [0.0, 0.0, 0.0], tilted, 0.0, 0, 0.004)
    assert math.acos(_tilt(s)) == pytest.approx(0.2, abs=math.radians(0.5))


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_the_gyro_bias_estimate_stays_within_its_bound(sign):
    """A gyro that reads a large constant rate on a vehicle held level: the bias estimate follows and stops at
    +-bias_max, on both sides."""
    s = _aligned()
    g = [0.0, 0.0, -EST.gravity_m_s2]
    for _ in range(20_000):
        lib.oc_est_update(EST, s, [sign * 1.0, sign * 1.0, 0.0], g, 0.0, 0, 0.004)
    b = list(s.bias_rad_s)
    assert max(abs(x) for x in b) <= EST.bias_max_rad_s * (1 + 1e-6)
    assert sign * b[0] == pytest.approx(EST.bias_max_rad_s, rel=1e-6)
