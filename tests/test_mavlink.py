"""The flight code's MAVLink 2 endpoint (core/fc/oc_mavlink.c) against frames that pymavlink, a ground-station library
this project did not write, builds and parses: what the vehicle sends and at what rates, the commands it takes and
refuses, its parameters, and the link's safety rules (only complete CRC-valid frames act; non-finite or
out-of-range values never reach the control law; a disarm in flight needs the force code)."""

from __future__ import annotations

import math

import numpy as np
import pytest

pymavlink = pytest.importorskip("pymavlink")
from omnicopter._core import ffi, lib  # noqa: E402
from pymavlink.dialects.v20 import common as mavlink2  # noqa: E402

from omnicopter.controllers import FlightController  # noqa: E402
from omnicopter.flight_computer import FlightComputer, parameter_table  # noqa: E402

G = 9.80665
LEVEL_ACCEL = (0.0, 0.0, -G)  # the specific force of a level vehicle at rest, body FRD
FORCE = 21196  # MAV_CMD_COMPONENT_ARM_DISARM's param2 that forces a disarm


class Ground:
    """A ground station: pymavlink's encoder and parser, system 255."""

    def __init__(self):
        self.tx = mavlink2.MAVLink(None, srcSystem=255, srcComponent=190)
        self.rx = mavlink2.MAVLink(None)
        self.rx.robust_parsing = True

    def frame(self, msg) -> bytes:
        return msg.pack(self.tx)

    def parse(self, frames) -> list:
        out = []
        for f in frames:
            out += self.rx.parse_buffer(f) or []
        return out


@pytest.fixture
def gcs():
    return Ground()


def _computer(law="pd", mode="m1"):
    return FlightComputer(FlightController.create("stevens2012", law, mode=mode))


def _fix(g: Ground, fc: FlightComputer, p=(0.0, 0.0, 0.0), v=(0.0, 0.0, 0.0)):
    usec = fc.ticks * 1_000_000 // fc.tick_hz
    data = g.frame(mavlink2.MAVLink_att_pos_mocap_message(usec, [1.0, 0.0, 0.0, 0.0], *p))
    data += g.frame(mavlink2.MAVLink_vision_speed_estimate_message(usec, *v))
    return fc.receive(data)


#: The IMU's noise (rad/s, m/s^2): a sample repeated bit for bit is a stuck sensor to the supervisor.
IMU_NOISE = (1e-3, 1e-2)


def _fly(fc: FlightComputer, g: Ground, ticks: int, accel=LEVEL_ACCEL, gyro=(0.0, 0.0, 0.0), fix=True):
    """Ticks of a vehicle at rest (its IMU samples noisy, from a generator seeded by the tick) with fixes at the
    position rate; the messages it sent."""
    msgs = []
    for _ in range(ticks):
        if fix and fc.ticks % 5 == 0:
            _fix(g, fc)
        noise = np.random.default_rng(fc.ticks).standard_normal(6)
        fc.step(np.add(gyro, IMU_NOISE[0] * noise[:3]), np.add(accel, IMU_NOISE[1] * noise[3:]), 11.1)
        msgs += g.parse(fc.transmit())
    return msgs


def _command(g, command, *params):
    p = list(params) + [0.0] * (7 - len(params))
    return g.frame(mavlink2.MAVLink_command_long_message(1, 1, command, 0, *p))


def _acks(msgs, command):
    return [m.result for m in msgs if m.get_type() == "COMMAND_ACK" and m.command == command]


def _texts(msgs):
    return [m.text for m in msgs if m.get_type() == "STATUSTEXT"]


def _armed(fc, g):
    _fly(fc, g, 250)
    fc.receive(_command(g, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM, 1.0, math.nan))
    msgs = _fly(fc, g, 2)
    assert fc.flight_state == lib.OC_STATE_ARMED, _texts(msgs)
    return msgs


# ---- what it sends -----------------------------------------------------------------------------------------------
def test_streams_at_their_rates_with_honest_heartbeats(gcs):
    fc = _computer()
    msgs = _fly(fc, gcs, 4 * fc.tick_hz)  # 4 s at 250 Hz
    count = {}
    for m in msgs:
        count[m.get_type()] = count.get(m.get_type(), 0) + 1
    assert 4 <= count["HEARTBEAT"] <= 5
    assert 4 <= count["SYS_STATUS"] <= 5
    assert 100 <= count["ATTITUDE_QUATERNION"] <= 101  # 25 Hz
    assert 40 <= count["LOCAL_POSITION_NED"] <= 41  # 10 Hz
    assert 20 <= count["SERVO_OUTPUT_RAW"] <= 21  # 5 Hz
    hb = [m for m in msgs if m.get_type() == "HEARTBEAT"][-1]
    assert hb.type == mavlink2.MAV_TYPE_GENERIC_MULTIROTOR and hb.autopilot == mavlink2.MAV_AUTOPILOT_GENERIC
    assert hb.system_status == mavlink2.MAV_STATE_STANDBY and not hb.base_mode & mavlink2.MAV_MODE_FLAG_SAFETY_ARMED
    assert hb.get_srcSystem() == 1 and hb.mavlink_version == 3
    st = [m for m in msgs if m.get_type() == "SYS_STATUS"][-1]
    assert st.voltage_battery == 11100
    healthy = mavlink2.MAV_SYS_STATUS_SENSOR_3D_GYRO | mavlink2.MAV_SYS_STATUS_SENSOR_3D_ACCEL
    assert st.onboard_control_sensors_health & healthy == healthy
    assert st.onboard_control_sensors_health & mavlink2.MAV_SYS_STATUS_SENSOR_VISION_POSITION
    att = [m for m in msgs if m.get_type() == "ATTITUDE_QUATERNION"][-1]
    assert att.q1 == pytest.approx(1.0, abs=1e-3)
    assert {m.get_header().mlen > 0 for m in msgs} == {True}


def test_every_frame_is_mavlink_2(gcs):
    fc = _computer()
    frames = []
    for _ in range(fc.tick_hz):
        fc.step((0, 0, 0), LEVEL_ACCEL, 11.1)
        frames += fc.transmit()
    assert frames and {f[0] for f in frames} == {0xFD}


def test_the_link_budget_fits_57600_baud_both_ways(gcs):
    """What the vehicle sends by default, and the fixes at the position rate, each under the 5,760 bytes/s that
    57,600 baud carries one way (docs/ground-station.md, "Link budget")."""
    fc = _computer()
    sent = 0
    for _ in range(2 * fc.tick_hz):
        fc.step((0, 0, 0), LEVEL_ACCEL, 11.1)
        sent += sum(len(f) for f in fc.transmit())
    down = sent / 2.0
    fix_bytes = len(gcs.frame(mavlink2.MAVLink_att_pos_mocap_message(0, [1, 0, 0, 0], 1.5, -2.5, -1.0)))
    fix_bytes += len(gcs.frame(mavlink2.MAVLink_vision_speed_estimate_message(0, 0.1, 0.2, 0.3)))
    up = fix_bytes * fc.controller.position_hz + 21  # and the ground station's heartbeat
    assert down < 0.6 * 5760, down
    assert up < 0.8 * 5760, up


# ---- arming and disarming ---------------------------------------------------------------------------------------
def test_arms_with_mavsdks_nan_param2_and_reports_it(gcs):
    fc = _computer()
    msgs = _armed(fc, gcs)
    assert _acks(msgs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM) == [mavlink2.MAV_RESULT_ACCEPTED]
    assert "Armed" in _texts(msgs)
    hb = [m for m in msgs if m.get_type() == "HEARTBEAT"]
    assert hb and hb[-1].base_mode & mavlink2.MAV_MODE_FLAG_SAFETY_ARMED
    assert hb[-1].system_status == mavlink2.MAV_STATE_ACTIVE


@pytest.mark.parametrize(
    "accel, gyro, fix, reason",
    [
        ((0.0, G * math.sin(0.5), -G * math.cos(0.5)), (0.0, 0.0, 0.0), True, "not level"),
        (LEVEL_ACCEL, (0.0, 0.0, 0.6), True, "turning"),
        (LEVEL_ACCEL, (0.0, 0.0, 0.0), False, "no position fix"),
    ],
)
def test_arming_is_refused_with_the_reason(gcs, accel, gyro, fix, reason):
    fc = _computer()
    _fly(fc, gcs, 250, accel=accel, gyro=gyro, fix=fix)
    fc.receive(_command(gcs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM, 1.0, math.nan))
    msgs = _fly(fc, gcs, 3, accel=accel, gyro=gyro, fix=fix)
    assert _acks(msgs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM) == [mavlink2.MAV_RESULT_DENIED]
    assert any(t.startswith("Arming refused: " + reason) for t in _texts(msgs)), _texts(msgs)
    assert fc.flight_state == lib.OC_STATE_DISARMED


def test_a_disarm_in_flight_needs_the_force_code_which_stops_the_motors_at_once(gcs):
    fc = _computer()
    _armed(fc, gcs)
    fc.receive(_command(gcs, mavlink2.MAV_CMD_NAV_TAKEOFF, *[math.nan] * 6, 1.0))
    fc.state.sv.airborne = 1  # in flight (the landing detector's flag; the host flies no plant here)
    fc.receive(_command(gcs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM, 0.0))
    msgs = _fly(fc, gcs, 2)
    assert _acks(msgs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM) == [mavlink2.MAV_RESULT_DENIED]
    assert any("Disarm refused in flight" in t for t in _texts(msgs)) and fc.flight_state == lib.OC_STATE_ARMED
    fc.receive(_command(gcs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM, 0.0, FORCE))
    cmd = fc.step((1e-3, 0, 0), LEVEL_ACCEL, 11.1)
    msgs = gcs.parse(fc.transmit())
    assert fc.flight_state == lib.OC_STATE_DISARMED
    assert np.all(cmd.pwm_us == fc.params.motor.pwm_min_us)  # the ESCs' stop pulse in the same tick
    assert any(t.startswith("Emergency stop") for t in _texts(msgs))


def test_on_the_ground_a_disarm_needs_no_force(gcs):
    fc = _computer()
    _armed(fc, gcs)
    fc.receive(_command(gcs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM, 0.0, math.nan))
    msgs = _fly(fc, gcs, 2)
    assert _acks(msgs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM) == [mavlink2.MAV_RESULT_ACCEPTED]
    assert fc.flight_state == lib.OC_STATE_DISARMED and "Disarmed" in _texts(msgs)


# ---- takeoff, land, setpoints -----------------------------------------------------------------------------------
def test_takeoff_sets_the_reference_above_home_and_land_brings_it_down(gcs):
    fc = _computer()
    _armed(fc, gcs)
    fc.receive(_command(gcs, mavlink2.MAV_CMD_NAV_TAKEOFF, *[math.nan] * 6, 1.0))  # MAVSDK: the height, rest NaN
    msgs = _fly(fc, gcs, 2)
    assert _acks(msgs, mavlink2.MAV_CMD_NAV_TAKEOFF) == [mavlink2.MAV_RESULT_ACCEPTED]
    assert fc.ref.p_N[2] == pytest.approx(-1.0) and "Takeoff to 100 cm" in _texts(msgs)
    fc.receive(_command(gcs, mavlink2.MAV_CMD_NAV_LAND, *[math.nan] * 7))
    z0 = fc.ref.p_N[2]
    msgs = _fly(fc, gcs, fc.tick_hz)
    descent = fc.params.sv.descent_rate_m_s
    assert _acks(msgs, mavlink2.MAV_CMD_NAV_LAND) == [mavlink2.MAV_RESULT_ACCEPTED]
    assert fc.ref.p_N[2] - z0 == pytest.approx(min(descent, -z0 + 2 * fc.params.sv.landed_depth_m), rel=1e-3)


@pytest.mark.parametrize("height", [0.0, -1.0, 50.0, math.nan, math.inf])
def test_a_takeoff_height_out_of_range_is_denied(gcs, height):
    fc = _computer()
    _armed(fc, gcs)
    before = list(fc.ref.p_N)
    fc.receive(_command(gcs, mavlink2.MAV_CMD_NAV_TAKEOFF, *[math.nan] * 6, height))
    msgs = _fly(fc, gcs, 2)
    assert _acks(msgs, mavlink2.MAV_CMD_NAV_TAKEOFF) == [mavlink2.MAV_RESULT_DENIED]
    assert list(fc.ref.p_N) == before


def _setpoint(g, x, y, z, yaw, mask=None, frame=mavlink2.MAV_FRAME_LOCAL_NED):
    if mask is None:
        mask = 0b0000_1001_1111_1000  # position and yaw used: velocity, acceleration, yaw rate ignored
    return g.frame(
        mavlink2.MAVLink_set_position_target_local_ned_message(0, 1, 1, frame, mask, x, y, z, 0, 0, 0, 0, 0, 0, yaw, 0)
    )


def test_a_position_setpoint_moves_the_reference(gcs):
    fc = _computer()
    fc.receive(_setpoint(gcs, 1.5, -2.0, -1.2, 0.3))
    assert list(fc.ref.p_N) == pytest.approx([1.5, -2.0, -1.2]) and fc.ref.yaw_rad == pytest.approx(0.3)
    fc.receive(_setpoint(gcs, 0.5, 0.5, -1.0, 2.0, mask=0b0000_1101_1111_1000))  # yaw ignored: kept
    assert list(fc.ref.p_N) == pytest.approx([0.5, 0.5, -1.0]) and fc.ref.yaw_rad == pytest.approx(0.3)


@pytest.mark.parametrize(
    "args",
    [
        (math.nan, 0.0, -1.0, 0.0),
        (0.0, math.inf, -1.0, 0.0),
        (0.0, 0.0, -1e6, 0.0),
        (0.0, 0.0, -1.0, math.nan),
    ],
)
def test_a_non_finite_or_far_setpoint_never_reaches_the_control_law(gcs, args):
    fc = _computer()
    fc.receive(_setpoint(gcs, 1.0, 2.0, -1.0, 0.1))
    before = (list(fc.ref.p_N), fc.ref.yaw_rad)
    assert fc.receive(_setpoint(gcs, *args)) == [lib.OC_MAV_RX_REFUSED]
    assert (list(fc.ref.p_N), fc.ref.yaw_rad) == before
    msgs = _fly(fc, gcs, 2)
    assert any(t.startswith("Setpoint refused") for t in _texts(msgs))


@pytest.mark.parametrize(
    "mask", [0, 0b0000_1001_1111_1001, 0b0000_1001_1100_0000, 0b0000_0001_1111_1000]
)  # velocity used, x ignored, acceleration used, yaw rate used
def test_a_type_mask_the_position_loop_cannot_honour_is_refused(gcs, mask):
    fc = _computer()
    assert fc.receive(_setpoint(gcs, 1.0, 1.0, -1.0, 0.0, mask=mask)) == [lib.OC_MAV_RX_REFUSED]
    assert list(fc.ref.p_N) == [0.0, 0.0, 0.0]


def test_a_setpoint_in_another_frame_or_for_another_vehicle_is_not_taken(gcs):
    fc = _computer()
    assert fc.receive(_setpoint(gcs, 1.0, 1.0, -1.0, 0.0, frame=mavlink2.MAV_FRAME_BODY_NED)) == [lib.OC_MAV_RX_REFUSED]
    other = gcs.frame(
        mavlink2.MAVLink_set_position_target_local_ned_message(
            0, 7, 1, 1, 0b100111111000, 1, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0
        )
    )
    assert fc.receive(other) == [lib.OC_MAV_RX_IGNORED]
    assert list(fc.ref.p_N) == [0.0, 0.0, 0.0]


def test_fixes_set_the_position_and_without_a_speed_message_their_differences_the_velocity(gcs):
    fc = _computer()
    for k in range(3):
        usec = 20_000 * k
        fc.receive(gcs.frame(mavlink2.MAVLink_att_pos_mocap_message(usec, [1, 0, 0, 0], 0.02 * k, 0.0, -0.01 * k)))
        for _ in range(5):
            fc.step((0, 0, 0), LEVEL_ACCEL, 11.1)
    assert list(fc.sensors.p_N) == pytest.approx([0.04, 0.0, -0.02])
    assert list(fc.sensors.v_N) == pytest.approx([1.0, 0.0, -0.5], rel=1e-5)
    fc.receive(gcs.frame(mavlink2.MAVLink_vision_speed_estimate_message(60_000, 0.3, -0.2, 0.1)))
    assert list(fc.sensors.v_N) == pytest.approx([0.3, -0.2, 0.1])
    bad = gcs.frame(mavlink2.MAVLink_att_pos_mocap_message(80_000, [1, 0, 0, 0], math.inf, 0.0, 0.0))
    assert fc.receive(bad) == [lib.OC_MAV_RX_REFUSED]
    assert list(fc.sensors.p_N) == pytest.approx([0.04, 0.0, -0.02])
    vision = gcs.frame(mavlink2.MAVLink_vision_position_estimate_message(90_000, 1.0, 2.0, -3.0, 0, 0, 0))
    assert fc.receive(vision) == [mavlink2.MAVLINK_MSG_ID_VISION_POSITION_ESTIMATE]
    assert list(fc.sensors.p_N) == pytest.approx([1.0, 2.0, -3.0])


def test_a_lost_fix_and_a_lost_ground_station_are_reported(gcs):
    fc = _computer()
    fc.receive(gcs.frame(mavlink2.MAVLink_heartbeat_message(mavlink2.MAV_TYPE_GCS, 8, 0, 0, 4, 3)))
    msgs = _fly(fc, gcs, fc.tick_hz)  # fixes, no more heartbeats
    msgs += _fly(fc, gcs, fc.tick_hz, fix=False)
    assert "Position fix lost" in _texts(msgs)
    msgs = _fly(fc, gcs, 5 * fc.tick_hz)
    assert "Ground station lost: landing if in the air" in _texts(msgs)
    assert fc.flight_state == lib.OC_STATE_DISARMED  # on the ground: nothing to land


def test_a_ground_station_lost_in_flight_lands_the_vehicle(gcs):
    fc = _computer()
    gcs_heartbeat = gcs.frame(mavlink2.MAVLink_heartbeat_message(mavlink2.MAV_TYPE_GCS, 8, 0, 0, 4, 3))
    fc.receive(gcs_heartbeat)
    _armed(fc, gcs)
    fc.receive(_command(gcs, mavlink2.MAV_CMD_NAV_TAKEOFF, *[math.nan] * 6, 1.0))
    fc.receive(gcs_heartbeat)
    timeout_ticks = int(fc.link_params.gcs_timeout_s * fc.tick_hz)
    msgs = _fly(fc, gcs, timeout_ticks - 10)
    assert fc.ref.p_N[2] == pytest.approx(-1.0) and "Landing" not in _texts(msgs)
    msgs = _fly(fc, gcs, 20 + fc.tick_hz)
    assert "Ground station lost: landing if in the air" in _texts(msgs) and "Landing" in _texts(msgs)
    assert fc.ref.p_N[2] > -1.0 + 0.5 * fc.params.sv.descent_rate_m_s  # the reference descends
    hb = [m for m in msgs if m.get_type() == "HEARTBEAT"]
    assert hb[-1].system_status == mavlink2.MAV_STATE_CRITICAL


# ---- commands a client asks on connecting ----------------------------------------------------------------------
def test_the_commands_mavsdk_sends_on_connecting_are_answered(gcs):
    fc = _computer()
    _fly(fc, gcs, 5)
    fc.receive(_command(gcs, mavlink2.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES, 1.0))
    fc.receive(_command(gcs, mavlink2.MAV_CMD_REQUEST_MESSAGE, mavlink2.MAVLINK_MSG_ID_AUTOPILOT_VERSION))
    fc.receive(_command(gcs, mavlink2.MAV_CMD_REQUEST_MESSAGE, mavlink2.MAVLINK_MSG_ID_HOME_POSITION))
    fc.receive(_command(gcs, mavlink2.MAV_CMD_SET_MESSAGE_INTERVAL, mavlink2.MAVLINK_MSG_ID_EXTENDED_SYS_STATE, 5e5))
    msgs = _fly(fc, gcs, 3)
    assert _acks(msgs, mavlink2.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES) == [mavlink2.MAV_RESULT_ACCEPTED]
    assert _acks(msgs, mavlink2.MAV_CMD_REQUEST_MESSAGE) == [mavlink2.MAV_RESULT_ACCEPTED, mavlink2.MAV_RESULT_DENIED]
    assert _acks(msgs, mavlink2.MAV_CMD_SET_MESSAGE_INTERVAL) == [mavlink2.MAV_RESULT_ACCEPTED]
    versions = [m for m in msgs if m.get_type() == "AUTOPILOT_VERSION"]
    # two requests before it was sent: one answer
    assert len(versions) == 1 and versions[0].capabilities & mavlink2.MAV_PROTOCOL_CAPABILITY_MAVLINK2
    ext = [m for m in _fly(fc, gcs, 2 * fc.tick_hz) if m.get_type() == "EXTENDED_SYS_STATE"]
    assert 4 <= len(ext) <= 5 and ext[-1].landed_state == mavlink2.MAV_LANDED_STATE_ON_GROUND
    _armed(fc, gcs)
    fc.receive(_command(gcs, mavlink2.MAV_CMD_REQUEST_MESSAGE, mavlink2.MAVLINK_MSG_ID_HOME_POSITION))
    assert [m for m in _fly(fc, gcs, 3) if m.get_type() == "HOME_POSITION"]


def test_any_other_command_is_unsupported_and_intervals_beyond_the_link_are_denied(gcs):
    fc = _computer()
    fc.receive(_command(gcs, mavlink2.MAV_CMD_DO_SET_MODE, 1.0))
    fc.receive(
        gcs.frame(
            mavlink2.MAVLink_command_int_message(1, 1, 0, mavlink2.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 0, 0, 0)
        )
    )
    fc.receive(
        _command(gcs, mavlink2.MAV_CMD_SET_MESSAGE_INTERVAL, mavlink2.MAVLINK_MSG_ID_ATTITUDE_QUATERNION, 1000.0)
    )
    fc.receive(_command(gcs, mavlink2.MAV_CMD_SET_MESSAGE_INTERVAL, math.nan, 1000.0))
    msgs = _fly(fc, gcs, 3)
    assert _acks(msgs, mavlink2.MAV_CMD_DO_SET_MODE) == [mavlink2.MAV_RESULT_UNSUPPORTED]
    assert _acks(msgs, mavlink2.MAV_CMD_NAV_TAKEOFF) == [mavlink2.MAV_RESULT_UNSUPPORTED]
    assert _acks(msgs, mavlink2.MAV_CMD_SET_MESSAGE_INTERVAL) == [mavlink2.MAV_RESULT_DENIED] * 2


# ---- parameters -------------------------------------------------------------------------------------------------
def test_the_parameter_list_has_every_parameter_once_with_its_value(gcs):
    fc = _computer()
    fc.receive(gcs.frame(mavlink2.MAVLink_param_request_list_message(1, 1)))
    values = [m for m in _fly(fc, gcs, 60) if m.get_type() == "PARAM_VALUE"]
    table = parameter_table()
    assert [v.param_id for v in values] == [row["name"] for row in table]
    assert {v.param_count for v in values} == {len(table)} and [v.param_index for v in values] == list(
        range(len(table))
    )
    assert all(len(row["name"]) <= 16 for row in table)
    by_name = {v.param_id: v.param_value for v in values}
    assert by_name["POS_KP_N"] == pytest.approx(fc.controller.gains.pos_kp[0])
    assert by_name["ATT_KD_PITCH"] == pytest.approx(fc.controller.gains.pd_kd[1], rel=1e-6)
    assert by_name["FS_FIX_TIMEOUT"] == pytest.approx(0.5) and by_name["POS_INT_ON"] == 0.0
    assert {v.param_type for v in values} == {mavlink2.MAV_PARAM_TYPE_REAL32}


def _param_set(g, name, value, kind=mavlink2.MAV_PARAM_TYPE_REAL32):
    return g.frame(mavlink2.MAVLink_param_set_message(1, 1, name.encode(), value, kind))


def test_a_parameter_set_in_range_changes_the_flight_code_and_is_answered(gcs):
    fc = _computer()
    fc.receive(_param_set(gcs, "POS_KP_N", 2.5))
    fc.receive(_param_set(gcs, "POS_INT_ON", 1.0))
    msgs = [m for m in _fly(fc, gcs, 3) if m.get_type() == "PARAM_VALUE"]
    assert [(m.param_id, m.param_value) for m in msgs] == [("POS_KP_N", 2.5)] or [
        (m.param_id, m.param_value) for m in msgs
    ][-1] == ("POS_INT_ON", 1.0)
    assert fc.params.fc.pos_kp[0] == pytest.approx(2.5) and fc.params.fc.integral == 1
    # the cache follows: the integral's gain per position update is recomputed from the new parameters
    assert fc.cache.fc.pos_ki_dt[0] == pytest.approx(fc.params.fc.pos_ki[0] * fc.params.fc.position_dt_s)


@pytest.mark.parametrize(
    "name, value, kind",
    [
        ("POS_KP_N", -1.0, mavlink2.MAV_PARAM_TYPE_REAL32),
        ("POS_KP_N", 500.0, mavlink2.MAV_PARAM_TYPE_REAL32),
        ("POS_KP_N", math.nan, mavlink2.MAV_PARAM_TYPE_REAL32),
        ("POS_KP_N", math.inf, mavlink2.MAV_PARAM_TYPE_REAL32),
        ("POS_INT_ON", 0.5, mavlink2.MAV_PARAM_TYPE_REAL32),
        ("POS_KP_N", 2.0, mavlink2.MAV_PARAM_TYPE_INT32),
    ],
)
def test_a_parameter_set_out_of_range_is_refused_and_answered_with_the_unchanged_value(gcs, name, value, kind):
    fc = _computer()
    before = bytes(ffi.buffer(fc.params))
    index = [row["name"] for row in parameter_table()].index(name)
    old = lib.oc_mav_param_get(fc.link_params, fc.params, index)
    assert fc.receive(_param_set(gcs, name, value, kind)) == [lib.OC_MAV_RX_REFUSED]
    msgs = _fly(fc, gcs, 3)
    answer = [m for m in msgs if m.get_type() == "PARAM_VALUE"]
    assert len(answer) == 1 and answer[0].param_id == name and answer[0].param_value == pytest.approx(old)
    assert any(t.startswith("PARAM_SET refused: " + name) for t in _texts(msgs))
    assert bytes(ffi.buffer(fc.params)) == before


def test_an_unknown_parameter_changes_nothing(gcs):
    fc = _computer()
    before = bytes(ffi.buffer(fc.params))
    assert fc.receive(_param_set(gcs, "NO_SUCH_PARAM", 1.0)) == [lib.OC_MAV_RX_REFUSED]
    assert bytes(ffi.buffer(fc.params)) == before


def test_a_parameter_can_be_read_by_name_and_by_index(gcs):
    fc = _computer()
    fc.receive(gcs.frame(mavlink2.MAVLink_param_request_read_message(1, 1, b"TKOFF_MAX_M", -1)))
    fc.receive(gcs.frame(mavlink2.MAVLink_param_request_read_message(1, 1, b"", 0)))
    got = [(m.param_id, m.param_index) for m in _fly(fc, gcs, 3) if m.get_type() == "PARAM_VALUE"]
    names = [row["name"] for row in parameter_table()]
    assert ("TKOFF_MAX_M", names.index("TKOFF_MAX_M")) in got and (names[0], 0) in got


# ---- safety of the framing --------------------------------------------------------------------------------------
def _snapshot(fc):
    return (
        fc.sensors.arm_command,
        tuple(fc.ref.p_N),
        fc.ref.yaw_rad,
        bytes(ffi.buffer(fc.params)),
        tuple(fc.sensors.p_N),
    )


def test_no_single_byte_corruption_or_truncation_of_a_command_ever_acts(gcs):
    """Every byte of an arm command, a setpoint and a parameter set replaced by every other value, and every
    truncation: only complete CRC-valid frames act (the CRC with CRC_EXTRA catches a single changed byte; a changed
    length or id makes the frame another one, whose CRC fails)."""
    fc = _computer()
    _fly(fc, gcs, 250)
    frames = [
        _command(gcs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM, 1.0, math.nan),
        _setpoint(gcs, 1.0, 2.0, -1.0, 0.5),
        _param_set(gcs, "POS_KP_N", 3.0),
    ]
    clean = _snapshot(fc)
    acted = 0
    for frame in frames:
        for i in range(len(frame)):
            for value in range(256):
                if value == frame[i]:
                    continue
                bad = bytearray(frame)
                bad[i] = value
                fc.receive(bytes(bad))
                # a corrupted length byte leaves the parser waiting for more: a clean frame after it completes or
                # fails the damaged one, and is itself read whole only if the parser is back in step
                fc.receive(b"\x00" * 300)
                if _snapshot(fc) != clean:
                    acted += 1
                    fc.sensors.arm_command = clean[0]
                    fc.ref.p_N, fc.ref.yaw_rad = list(clean[1]), clean[2]
        for n in range(len(frame) - 1):
            fc.receive(frame[:n] + b"\x00" * 300)
            assert _snapshot(fc) == clean
    assert acted == 0
    assert fc.counters()["rx_bad"] > 0


def test_random_bytes_never_arm_move_the_setpoint_or_change_a_parameter(rng):
    fc = _computer()
    clean = _snapshot(fc)
    for _ in range(200):
        fc.receive(rng.integers(0, 256, int(rng.integers(1, 600)), dtype=np.uint8).tobytes())
    assert _snapshot(fc)[:4] == clean[:4]


def test_old_private_bytes_do_nothing(gcs):
    fc = _computer()
    _fly(fc, gcs, 250)
    fc.receive(b"A" * 10 + b"D" * 10)
    _fly(fc, gcs, 2)
    assert fc.flight_state == lib.OC_STATE_DISARMED


def test_in_failsafe_a_disarm_needs_the_force_code_and_then_stops_the_motors(gcs):
    fc = _computer()
    _armed(fc, gcs)
    msgs = []
    for _ in range(int(fc.params.sv.stuck_ticks) + 5):  # the gyro's samples frozen bit for bit: a stuck IMU
        fc.step((1e-3, 2e-3, -1e-3), LEVEL_ACCEL, 11.1)
        msgs += gcs.parse(fc.transmit())
    assert fc.flight_state == lib.OC_STATE_FAILSAFE
    assert any(t.startswith("Failsafe: IMU samples stuck") for t in _texts(msgs)), _texts(msgs)
    hb = [m for m in msgs if m.get_type() == "HEARTBEAT"]
    assert hb[-1].system_status == mavlink2.MAV_STATE_EMERGENCY
    fc.receive(_command(gcs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM, 0.0, math.nan))
    msgs = _fly(fc, gcs, 2)
    assert _acks(msgs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM) == [mavlink2.MAV_RESULT_DENIED]
    assert fc.flight_state == lib.OC_STATE_FAILSAFE
    fc.receive(_command(gcs, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM, 0.0, FORCE))
    cmd = fc.step((1e-3, 0, 0), LEVEL_ACCEL, 11.1)
    assert fc.flight_state == lib.OC_STATE_DISARMED and np.all(cmd.pwm_us == fc.params.motor.pwm_min_us)


@pytest.mark.parametrize("law, mode", [("pd", "m1"), ("lqr", "m2")])
def test_the_params_file_holds_the_design_and_loads_back_without_a_change(gcs, tmp_path, law, mode):
    """omnicopter export-params writes QGroundControl's .params format: every parameter once, the design's value
    (the gains of omnicopter.design, independently of the endpoint), and a ground station that loads it (PARAM_SET
    each line, as QGroundControl and MAVProxy do) is refused nothing and changes nothing."""
    from command_line import run_cli

    from omnicopter.qgc_params import read_params_file

    path = tmp_path / "vehicle.params"
    res = run_cli("export-params", "--controller", law, "--mode", mode, "--out", str(path), "--quiet")
    assert res.returncode == 0, res.stderr
    lines = [ln for ln in path.read_text().splitlines() if ln and not ln.startswith("#")]
    assert all(ln.split("\t")[0] == "1" and ln.split("\t")[4] == "9" for ln in lines)
    values = read_params_file(path.read_text())
    assert list(values) == [row["name"] for row in parameter_table()]
    fc = FlightComputer(FlightController.create("stevens2012", law, mode=mode))
    g = fc.controller.gains
    assert [values[f"POS_KP_{a}"] for a in "NED"] == pytest.approx(g.pos_kp)
    assert [values[f"ATT_KD_{a}"] for a in ("ROLL", "PITCH", "YAW")] == pytest.approx(g.pd_kd, rel=1e-6)
    assert values["TILT_MAX_RAD"] == pytest.approx(g.tilt_max_rad, rel=1e-6)
    before = bytes(ffi.buffer(fc.params)), bytes(ffi.buffer(fc.link_params))
    results = []
    for name, value in values.items():
        results += fc.receive(_param_set(gcs, name, value))
    assert results == [mavlink2.MAVLINK_MSG_ID_PARAM_SET] * len(values)
    assert (bytes(ffi.buffer(fc.params)), bytes(ffi.buffer(fc.link_params))) == before
