"""``omnicopter serve``: the simulated vehicle on the network, flown by ground software this project did not write —
a pymavlink script (the whole flight: parameters, a gain, arm, take off, a square of setpoints in M2, land, disarm),
MAVProxy (parameters and arming) and MAVSDK-Python (connection, telemetry, arm, take off, land)."""

from __future__ import annotations

import asyncio
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

import pytest

pytest.importorskip("pymavlink")
from pymavlink import mavutil  # noqa: E402

from omnicopter.flight_computer import parameter_table  # noqa: E402

#: The flight's speed against real time: the vehicle keeps it on two busy cores (it reaches about 8 x alone).
SPEED = 3.0


def _free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _serve(port, *args, duration=120.0, speed=SPEED, out=None):
    cmd = [sys.executable, "-m", "omnicopter.cli", "serve", "--mavlink", f"udp:127.0.0.1:{port}", "--quiet"]
    cmd += ["--speed", str(speed), "--duration", str(duration), *args]
    if out is not None:
        cmd += ["--out", str(out)]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _end(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    return proc.returncode, out, err


def _euler_deg(m):
    q0, q1, q2, q3 = m.q1, m.q2, m.q3, m.q4
    roll = math.atan2(2 * (q0 * q1 + q2 * q3), 1 - 2 * (q1 * q1 + q2 * q2))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (q0 * q2 - q3 * q1))))
    return math.degrees(roll), math.degrees(pitch)


class Script:
    """A pymavlink ground station: what a user's script does."""

    def __init__(self, port):
        self.m = mavutil.mavlink_connection(f"udpin:127.0.0.1:{port}", source_system=255, source_component=190)
        self.tilt_deg = 0.0
        self.texts: list[str] = []

    def wait(self, types, condition=lambda m: True, timeout=30.0):
        t0 = time.monotonic()
        types = [types] if isinstance(types, str) else list(types)
        while time.monotonic() - t0 < timeout:
            m = self.m.recv_match(type=[*types, "ATTITUDE_QUATERNION", "STATUSTEXT"], blocking=True, timeout=0.5)
            if m is None:
                continue
            if m.get_type() == "ATTITUDE_QUATERNION":
                self.tilt_deg = max(self.tilt_deg, *map(abs, _euler_deg(m))) if self.track else self.tilt_deg
            if m.get_type() == "STATUSTEXT":
                self.texts.append(m.text)
            if m.get_type() in types and condition(m):
                return m
        raise AssertionError(f"no {types} within {timeout} s (texts: {self.texts})")

    track = False

    def command(self, command, *params):
        p = list(params) + [math.nan] * (7 - len(params))
        self.m.mav.command_long_send(1, 1, command, 0, *p)
        return self.wait("COMMAND_ACK", lambda a: a.command == command)

    def at(self, target, tol=0.05, timeout=30.0):
        return self.wait("LOCAL_POSITION_NED", lambda m: math.dist((m.x, m.y, m.z), target) < tol, timeout)

    def go(self, start, end, seconds=4.0, steps=20):
        """Stream setpoints from start to end over ``seconds`` (simulated), as an offboard script does."""
        mask = 0b0000_1001_1111_1000  # position and yaw used
        for k in range(1, steps + 1):
            p = [a + (b - a) * k / steps for a, b in zip(start, end, strict=True)]
            self.m.mav.set_position_target_local_ned_send(0, 1, 1, 1, mask, *p, 0, 0, 0, 0, 0, 0, 0.0, 0)
            time.sleep(seconds / steps / SPEED)
        return self.at(end, tol=0.05)


def test_a_pymavlink_script_flies_the_whole_mission_in_m2(tmp_path):
    """Connect, list the parameters, change a gain, arm, take off to 1 m, fly a 1 m square of position setpoints in
    M2 with roll and pitch within 1 deg, land, see the disarm; the flight is written on Ctrl-C."""
    port = _free_udp_port()
    proc = _serve(port, "--mode", "m2", out=tmp_path / "flight")
    try:
        gcs = Script(port)
        hb = gcs.wait("HEARTBEAT", timeout=20)
        assert hb.type == mavutil.mavlink.MAV_TYPE_GENERIC_MULTIROTOR and hb.custom_mode == 1  # M2
        gcs.m.mav.param_request_list_send(1, 1)
        names = {gcs.wait("PARAM_VALUE").param_id for _ in parameter_table()}
        assert names == {row["name"] for row in parameter_table()}
        gcs.m.mav.param_set_send(1, 1, b"POS_KD_N", 2.1, mavutil.mavlink.MAV_PARAM_TYPE_REAL32)
        assert gcs.wait("PARAM_VALUE", lambda m: m.param_id == "POS_KD_N").param_value == pytest.approx(2.1)
        gcs.wait(
            "SYS_STATUS",
            lambda m: m.onboard_control_sensors_health & mavutil.mavlink.MAV_SYS_STATUS_SENSOR_VISION_POSITION,
        )
        time.sleep(1.0 / SPEED)
        assert gcs.command(mavutil.mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1.0).result == 0
        assert gcs.command(mavutil.mavlink.MAV_CMD_NAV_TAKEOFF, *[math.nan] * 6, 1.0).result == 0
        gcs.at((0.0, 0.0, -1.0), timeout=30)
        gcs.wait("LOCAL_POSITION_NED", timeout=3.0)
        gcs.track = True  # the square: the fans push sideways, the vehicle stays level
        corners = [(0.0, 0.0, -1.0), (1.0, 0.0, -1.0), (1.0, 1.0, -1.0), (0.0, 1.0, -1.0), (0.0, 0.0, -1.0)]
        for a, b in zip(corners, corners[1:], strict=False):
            gcs.go(a, b)
        gcs.track = False
        assert gcs.tilt_deg < 1.0, gcs.tilt_deg
        assert gcs.command(mavutil.mavlink.MAV_CMD_NAV_LAND).result == 0
        gcs.wait("HEARTBEAT", lambda m: not m.base_mode & mavutil.mavlink.MAV_MODE_FLAG_SAFETY_ARMED, timeout=40)
        if "Landed: disarmed" not in gcs.texts:
            gcs.wait("STATUSTEXT", lambda m: m.text == "Landed: disarmed", timeout=5)
    finally:
        rc, out, err = _end(proc)
    assert rc == 0, err
    doc = json.loads((tmp_path / "flight" / "serve.json").read_text())
    assert doc["summary"]["link"]["rx_bad"] == 0 and doc["summary"]["interrupted"]
    import pyarrow.parquet as pq

    log = pq.read_table(tmp_path / "flight" / "log.parquet").to_pydict()
    assert min(log["z"]) < -0.9 and log["flight_state"][-1] == 0


@pytest.mark.skipif(shutil.which("mavproxy.py") is None, reason="MAVProxy (PyPI MAVProxy) is not installed")
def test_mavproxy_lists_the_parameters_and_arms(tmp_path):
    port = _free_udp_port()
    proc = _serve(port, duration=60.0, speed=1.0)
    try:
        time.sleep(2.0)
        # MAVProxy reads its commands from standard input and asks for the parameters on connecting; its MAVLink
        # FTP module, which the vehicle does not speak (it falls back to PARAM_REQUEST_LIST after a time-out), is
        # unloaded so that the list comes at once
        script = "sleep 8; echo 'param show POS_KP_N'; echo 'arm throttle'; sleep 3; echo 'exit'"
        feeder = subprocess.Popen(["bash", "-c", script], stdout=subprocess.PIPE)
        mp = subprocess.run(
            [
                "mavproxy.py",
                f"--master=udpin:127.0.0.1:{port}",
                "--state-basedir",
                str(tmp_path),
                "--cmd=module unload ftp",
            ],
            stdin=feeder.stdout,
            capture_output=True,
            text=True,
            timeout=45,
            cwd=tmp_path,
        )
        feeder.wait()
    finally:
        _end(proc)
    out = mp.stdout
    assert f"Received {len(parameter_table())} parameters" in out, out
    shown = [line.split() for line in out.splitlines() if "POS_KP_N" in line]
    assert any(len(w) >= 2 and w[-2].endswith("POS_KP_N") and float(w[-1]) == pytest.approx(1.44) for w in shown), out
    assert "COMPONENT_ARM_DISARM: ACCEPTED" in out and "ARMED" in out, out


def _mavsdk():
    """MAVSDK-Python's gRPC API: PyPI's mavsdk-grpc (imported as mavsdk_grpc), or mavsdk below 4, its old name."""
    try:
        import mavsdk_grpc

        return mavsdk_grpc
    except ImportError:
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", FutureWarning)  # the rename notice of mavsdk 3.17
            mavsdk = pytest.importorskip("mavsdk")
        if not hasattr(mavsdk, "System"):
            pytest.skip("mavsdk 4 is the native binding; the test drives the gRPC API (mavsdk-grpc)")
        return mavsdk


def _mavsdk_flight(port):
    System = _mavsdk().System

    async def fly():
        drone = System()
        await drone.connect(system_address=f"udpin://0.0.0.0:{port}")
        async for state in drone.core.connection_state():
            if state.is_connected:
                break
        seen = {}
        async for q in drone.telemetry.attitude_quaternion():
            seen["q"] = (q.w, q.x, q.y, q.z)
            break
        async for e in drone.telemetry.attitude_euler():
            seen["euler"] = (e.roll_deg, e.pitch_deg)
            break
        async for pv in drone.telemetry.position_velocity_ned():
            seen["down"] = pv.position.down_m
            break
        async for armed in drone.telemetry.armed():
            seen["armed_before"] = armed
            break
        await asyncio.sleep(1.0)
        await drone.action.arm()
        await drone.action.set_takeoff_altitude(1.0)
        await drone.action.takeoff()
        async for pv in drone.telemetry.position_velocity_ned():
            if pv.position.down_m < -0.9:
                seen["climbed"] = pv.position.down_m
                break
        await drone.action.land()
        async for armed in drone.telemetry.armed():
            if not armed:
                seen["disarmed"] = True
                break
        return seen

    return asyncio.run(asyncio.wait_for(fly(), 90))


def test_mavsdk_connects_reads_the_telemetry_arms_takes_off_and_lands():
    _mavsdk()
    port = _free_udp_port()
    proc = _serve(port, duration=150.0, speed=2.0)
    try:
        seen = _mavsdk_flight(port)
    finally:
        _end(proc)
    assert seen["q"][0] == pytest.approx(1.0, abs=0.01) and max(map(abs, seen["euler"])) < 2.0
    assert abs(seen["down"]) < 0.01 and seen["armed_before"] is False  # on the ground, a millimetre's noise
    assert seen["climbed"] < -0.9 and seen["disarmed"]


def test_serve_refuses_bad_options_in_one_line(tmp_path):
    from command_line import run_cli

    for args, fragment in [
        (["--mavlink", "tcp:1.2.3.4:5"], "--mavlink must be udp:HOST:PORT"),
        (["--mavlink", "udp:127.0.0.1:70000"], "port in 1..65535"),
        (["--speed", "-1"], "--speed must be"),
        (["--duration", "nan"], "--duration must be"),
    ]:
        res = run_cli("serve", *args, "--out", str(tmp_path / "o"))
        assert res.returncode == 2 and fragment in res.stderr, res.stderr
        assert len(res.stderr.strip().splitlines()) == 1 and not (tmp_path / "o").exists()
    os.makedirs(tmp_path / "mine")
    (tmp_path / "mine" / "notes.txt").write_text("x")
    res = run_cli("serve", "--duration", "1", "--out", str(tmp_path / "mine"))
    assert res.returncode == 2 and "notes.txt" in res.stderr
