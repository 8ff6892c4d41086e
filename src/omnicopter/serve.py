"""A vehicle on the network (``omnicopter serve``), as PX4's and ArduPilot's SITL are: the simulated Omnicopter with
its flight code and MAVLink endpoint, speaking MAVLink 2 over UDP to a ground station.

The loop, once an attitude tick (the flight code's rate), in real time times ``speed``:

1. the datagrams that arrived go to the endpoint (:meth:`FlightComputer.receive`): commands act between ticks;
2. the motion-capture fix, every position period: the simulated tracker's fix (the scenario's noise) relayed into
   the link as ATT_POS_MOCAP and VISION_SPEED_ESTIMATE frames, as the paper's ground computer relayed the motion
   capture over the XBee link;
3. the flight code's tick on the plant's IMU sample and battery (:meth:`FlightComputer.step`), its pulses to the
   simulated ESCs and servos for the next attitude period (:class:`omnicopter.stepping.Simulator`);
4. the frames due, to the ground station: first to ``udp:HOST:PORT`` (where QGroundControl and
   ``mavproxy.py --master udpin:0.0.0.0:14550`` listen), then to whoever sent the last datagram.

The vehicle starts disarmed on the ground. The flight is logged (the plant's true state, the flight state, the
pulses, at the attitude rate) and written on exit, Ctrl-C included, with the link's counts.
"""

from __future__ import annotations

import ipaddress
import re
import socket
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .controllers import FlightController
from .errors import OmnicopterError
from .flight_computer import FlightComputer
from .params import Vehicle, load_vehicle
from .scenario import Scenario, load_scenario

#: Where the vehicle sends first: QGroundControl's and MAVProxy's default UDP port on this machine.
DEFAULT_ADDRESS = "udp:127.0.0.1:14550"
#: The motion capture's noise, per fix and axis: a camera system's millimetre (the paper's simulations used 0.1 m,
#: its prototype a motion-capture room) and the centimetre per second of its differentiated velocity.
MOCAP_POSITION_STD_M = 1e-3
MOCAP_VELOCITY_STD_M_S = 1e-2
#: Datagrams read per tick at most (a ground station sends a few; a flood is not a reason to miss the tick).
MAX_DATAGRAMS_PER_TICK = 64
_ADDRESS = re.compile(r"udp:(?P<host>[^:\s]+|\[[0-9A-Fa-f:.]+\]):(?P<port>\d{1,5})")


def parse_address(text: str) -> tuple[str, int]:
    """``udp:HOST:PORT`` as a host and a port; a one-line error otherwise."""
    m = _ADDRESS.fullmatch(str(text))
    if not m or not 1 <= int(m["port"]) <= 65535:
        raise OmnicopterError(f"--mavlink must be udp:HOST:PORT with a port in 1..65535, got {text!r}")
    host = m["host"].strip("[]")
    try:
        ipaddress.ip_address(host)
    except ValueError:
        if not re.fullmatch(r"[A-Za-z0-9.-]{1,253}", host):
            raise OmnicopterError(f"--mavlink: {host!r} is neither an IP address nor a host name") from None
    return host, int(m["port"])


def serve_scenario(scenario: Scenario | str = "hover") -> Scenario:
    """``scenario`` as a vehicle on the network flies it: from rest on the ground, disarmed until the ground station
    arms it, on the IMU and ESC path (the flight code's own estimator and motor commands, the vehicle file's IMU
    noise), with a motion-capture system's fixes (:data:`MOCAP_POSITION_STD_M`, :data:`MOCAP_VELOCITY_STD_M_S`);
    its reference is the ground station's."""
    sc = load_scenario(scenario)
    return sc.replace(
        sensors={"attitude": "imu"},
        actuators={"model": "esc"},
        initial={"position_m": [0.0, 0.0, 0.0], "rotors": "off", "armed": False},
        noise={
            "enabled": True,
            "position_variance_m2": MOCAP_POSITION_STD_M**2,
            "velocity_variance_m2_s2": MOCAP_VELOCITY_STD_M_S**2,
        },
        disturbance={"enabled": False},
        # a served vehicle is flown by whoever is at the ground station: the physics decides, no check ends it
        checks={"position_error_m": 1e6, "flipped_s": 1e5, "stuck_s": 1e5},
    )


@dataclass
class ServeLog:
    """What a served flight recorded, at the attitude rate."""

    t_s: list[float] = field(default_factory=list)
    x: list[np.ndarray] = field(default_factory=list)
    flight_state: list[int] = field(default_factory=list)
    pulses: list[np.ndarray] = field(default_factory=list)

    def table(self) -> dict[str, np.ndarray]:
        x = np.array(self.x).reshape(-1, 10) if self.x else np.zeros((0, 10))
        p = np.array(self.pulses, dtype=float).reshape(-1, 8)
        cols: dict[str, np.ndarray] = {"t": np.array(self.t_s)}
        for i, name in enumerate(("x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz")):
            cols[name] = x[:, i]
        cols["flight_state"] = np.array(self.flight_state, dtype=np.int32)
        for i in range(5):
            cols[f"pwm{i + 1}_us"] = p[:, i]
        for i in range(3):
            cols[f"servo{i + 1}_us"] = p[:, 5 + i]
        return cols


class NetworkVehicle:
    """The simulated vehicle, its flight computer and a UDP socket.

    Parameters
    ----------
    vehicle, scenario :
        As :func:`omnicopter.simulate` takes them; the scenario is flown as :func:`serve_scenario` makes it.
    address : str
        ``udp:HOST:PORT`` to send to until a ground station speaks.
    mode : {"m1", "m2"}, optional
    seed : int
    """

    def __init__(
        self,
        vehicle: Vehicle | str = "stevens2012",
        scenario: Scenario | str = "hover",
        address: str = DEFAULT_ADDRESS,
        mode: str | None = None,
        seed: int = 0,
        law: str | None = None,
    ):
        from pymavlink.dialects.v20 import common as mavlink2

        from .stepping import Simulator

        self.vehicle = load_vehicle(vehicle)
        sc = serve_scenario(scenario)
        if mode is not None:
            sc = sc.replace(controller={"mode": mode})
        self.scenario = sc
        fc = sc.flight_controller(self.vehicle, law)
        self.computer = FlightComputer(fc)
        self.tick_hz = self.computer.tick_hz
        self.position_every = int(round(fc.attitude_hz / fc.position_hz))
        self.plant = Simulator(self.vehicle, sc, command="pulses", duration_s=None, seed=seed)
        self.observation = self.plant.observation
        self.peer = parse_address(address)
        self.sock = socket.socket(socket.AF_INET6 if ":" in self.peer[0] else socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("::" if ":" in self.peer[0] else "0.0.0.0", 0))
        self.sock.setblocking(False)
        # the motion-capture relay: system 255 (a ground computer), component 197 (visual-inertial odometry)
        self._relay = mavlink2.MAVLink(None, srcSystem=255, srcComponent=197)
        self._mavlink2 = mavlink2
        self.log = ServeLog()
        self.datagrams_in = self.datagrams_out = 0
        self.controller: FlightController = fc

    @property
    def local_port(self) -> int:
        return int(self.sock.getsockname()[1])

    def _receive(self) -> None:
        for _ in range(MAX_DATAGRAMS_PER_TICK):
            try:
                data, sender = self.sock.recvfrom(65535)
            except (BlockingIOError, InterruptedError):
                return
            except OSError:  # an ICMP port-unreachable from a peer that is not listening (yet)
                return
            self.peer = sender[:2]
            self.datagrams_in += 1
            self.computer.receive(data)

    def _relay_fix(self, t_s: float) -> None:
        obs = self.observation
        usec = int(round(t_s * 1e6))
        m = self._mavlink2
        data = m.MAVLink_att_pos_mocap_message(usec, [1.0, 0.0, 0.0, 0.0], *map(float, obs.p_N)).pack(self._relay)
        data += m.MAVLink_vision_speed_estimate_message(usec, *map(float, obs.v_N)).pack(self._relay)
        self.computer.receive(data)

    def tick(self, k: int) -> None:
        """Attitude tick ``k``."""
        t_s = k / self.tick_hz
        self._receive()
        if k % self.position_every == 0:
            self._relay_fix(t_s)
        obs = self.observation
        cmd = self.computer.step(obs.gyro_B, obs.accel_B, obs.battery_v)
        pulses = np.concatenate([cmd.pwm_us, cmd.servo_us]).astype(float)
        self.log.t_s.append(t_s)
        self.log.x.append(self.plant.state[:10].copy())  # position, velocity, attitude quaternion
        self.log.flight_state.append(cmd.flight_state)
        self.log.pulses.append(pulses)
        self.observation = self.plant.step(pulses)
        for frame in self.computer.transmit():
            try:
                self.sock.sendto(frame, self.peer)
                self.datagrams_out += 1
            except OSError:  # nobody listening there yet: the next tick tries again
                pass

    def run(self, duration_s: float | None = None, speed: float = 1.0, on_tick=None) -> dict:
        """Fly until ``duration_s`` of simulated time (None: until Ctrl-C), paced at ``speed`` times real time (0:
        as fast as it computes); returns the summary. A KeyboardInterrupt ends the flight cleanly."""
        n = None if duration_s is None else int(round(duration_s * self.tick_hz))
        t0 = time.monotonic()
        k = 0
        interrupted = False
        try:
            while n is None or k < n:
                self.tick(k)
                k += 1
                if on_tick is not None:
                    on_tick(k)
                if speed > 0:
                    ahead = k / self.tick_hz / speed - (time.monotonic() - t0)
                    if ahead > 0:
                        time.sleep(ahead)
        except KeyboardInterrupt:
            interrupted = True
        wall = time.monotonic() - t0
        return {
            "simulated_s": k / self.tick_hz,
            "wall_s": wall,
            "real_time_factor": (k / self.tick_hz) / wall if wall > 0 else float("inf"),
            "interrupted": interrupted,
            "datagrams_in": self.datagrams_in,
            "datagrams_out": self.datagrams_out,
            "link": self.computer.counters(),
            "last_flight_state": int(self.computer.flight_state),
        }

    def close(self) -> None:
        self.sock.close()

    def save(self, out_dir: Path, summary: dict) -> list[Path]:
        """``log.parquet`` (the flight) and ``serve.json`` (the summary and the link's counts) into ``out_dir``."""
        import json

        import pyarrow as pa
        import pyarrow.parquet as pq

        from .results import atomic_write, json_safe, versions

        out_dir = Path(out_dir)
        table = pa.table(self.log.table())
        atomic_write(out_dir / "log.parquet", lambda tmp: pq.write_table(table, tmp))
        doc = {
            "summary": summary,
            "metadata": {
                "vehicle": self.vehicle.name,
                "scenario": self.scenario.name,
                "controller": self.controller.law,
                "mode": self.controller.mode,
                "attitude_hz": self.tick_hz,
                "versions": versions(),
            },
        }
        text = json.dumps(json_safe(doc), indent=1, sort_keys=True, allow_nan=False) + "\n"
        atomic_write(out_dir / "serve.json", lambda tmp: tmp.write_text(text))
        return [out_dir / "log.parquet", out_dir / "serve.json"]


__all__ = ["DEFAULT_ADDRESS", "NetworkVehicle", "parse_address", "serve_scenario"]
