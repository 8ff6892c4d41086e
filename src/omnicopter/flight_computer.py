"""The flight computer on the host: the flight code's step and its MAVLink endpoint, called in the order the APM2's
main loop calls them (firmware/apm2/main.c), on structures of its own.

A tick: the sensors in, :c:func:`oc_flight_control` (the commands out), :c:func:`oc_flight_tasks`, then the link:
:c:func:`oc_mav_tick` and the frames due (:c:func:`oc_mav_transmit`); the bytes received between ticks go to
:c:func:`oc_mav_receive`, so a command never acts inside a tick. ``omnicopter serve`` flies the simulated vehicle
with it; the tests drive it with frames that pymavlink builds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._core import ffi, lib
from .controllers import FlightController


@dataclass(frozen=True)
class Commands:
    """What one tick sends to the actuators: five ESC and three servo pulse widths (us), the supervisor's state
    (``OC_STATE_*``) and the allocation's saturation flags."""

    pwm_us: np.ndarray
    servo_us: np.ndarray
    flight_state: int
    saturation: int


class FlightComputer:
    """One vehicle's flight code and MAVLink endpoint, as the board runs them.

    Parameters
    ----------
    controller : FlightController
        The flight parameters (copied: the ground station's PARAM_SET changes this computer's copy only).
    system_id : int
        The vehicle's MAVLink system id (1-255).
    """

    def __init__(self, controller: FlightController, system_id: int = 1):
        if isinstance(system_id, bool) or not isinstance(system_id, int) or not 1 <= system_id <= 255:
            raise ValueError(f"system_id must be an integer in [1, 255], got {system_id!r}")
        self.controller = controller
        self.tick_hz = int(round(controller.attitude_hz))
        self.params = ffi.new("oc_flight_params *")
        ffi.memmove(self.params, controller.c_params, ffi.sizeof("oc_flight_params"))
        self.cache = ffi.new("oc_flight_cache *")
        if lib.oc_flight_init(self.params, self.cache) != 0:
            raise ValueError("the flight parameters do not initialise (oc_flight_init)")
        self.state = ffi.new("oc_flight_state *")
        lib.oc_flight_reset(self.params, self.state, 0)  # disarmed, as at power-up
        self.sensors = ffi.new("oc_flight_sensors *")
        self.ref = ffi.new("oc_fc_reference *")
        self.out = ffi.new("oc_flight_output *")
        self.link_params = ffi.new("oc_mav_params *")
        lib.oc_mav_init(self.link_params, self.tick_hz)
        self.link_params.system_id = system_id
        self.link = ffi.new("oc_mav_state *")
        lib.oc_mav_reset(self.link_params, self.link)
        self.view = ffi.new(
            "oc_mav_vehicle *",
            {
                "params": self.params,
                "cache": self.cache,
                "state": self.state,
                "sensors": self.sensors,
                "ref": self.ref,
                "out": self.out,
            },
        )
        self._frame = ffi.new(f"uint8_t[{lib.OC_MAV_FRAME_MAX}]")
        self.ticks = 0

    # ---- the link --------------------------------------------------------------------------------------------
    def receive(self, data: bytes) -> list[int]:
        """Feed received bytes to the endpoint (between ticks); the results of the frames they completed
        (``OC_MAV_RX_*`` or the id of the message acted on)."""
        results: list[int] = []
        for b in bytes(data):
            r = lib.oc_mav_receive(self.link_params, self.link, b, self.view)
            if r != lib.OC_MAV_RX_NONE:
                results.append(int(r))
        return results

    def transmit(self, max_frames: int | None = None) -> list[bytes]:
        """The frames due now, in the order the endpoint gives them (at most ``max_frames``)."""
        frames: list[bytes] = []
        while max_frames is None or len(frames) < max_frames:
            n = lib.oc_mav_transmit(self.link_params, self.link, self.view, self._frame)
            if n == 0:
                break
            frames.append(bytes(ffi.buffer(self._frame, n)))
        return frames

    # ---- a tick ---------------------------------------------------------------------------------------------
    def step(
        self,
        gyro_B,
        accel_B,
        battery_v: float,
        heading_rad: float | None = None,
        imu_valid: bool = True,
        load_permille: int = 0,
    ) -> Commands:
        """One tick of the flight code with this IMU sample (rad/s, specific force m/s^2, body FRD), battery
        voltage and, where the vehicle has one, magnetometer heading; then the endpoint's tick. The position fix
        and the arm command come through the link (:meth:`receive`)."""
        s = self.sensors
        s.gyro_B = [float(x) for x in gyro_B]
        s.accel_B = [float(x) for x in accel_B]
        s.heading_valid = int(heading_rad is not None)
        s.heading_rad = float(heading_rad or 0.0)
        s.battery_v = float(battery_v)
        s.periods = 1
        s.imu_valid = int(bool(imu_valid))
        s.throttle = 0.0  # no pilot stick: the ground station's arm command stands for it
        lib.oc_flight_control(self.params, self.cache, self.state, s, self.ref, self.out)
        commands = Commands(
            np.array(list(self.out.pwm_us), dtype=np.uint16),
            np.array(list(self.out.servo_us), dtype=np.uint16),
            int(self.out.flight_state),
            int(self.out.saturation),
        )
        lib.oc_flight_tasks(self.params, self.cache, self.state, s, self.ref)
        self.view.load_permille = int(load_permille)
        self.view.time_usec = int(self.ticks * 1_000_000 // self.tick_hz)
        lib.oc_mav_tick(self.link_params, self.link, self.view)
        s.arm_command = lib.OC_ARM_NONE  # flown
        self.ticks += 1
        return commands

    @property
    def flight_state(self) -> int:
        return int(self.state.sv.state)

    def counters(self) -> dict[str, int]:
        """The link's counts: frames received, bad (CRC, unknown), refused (values), ignored (not for this vehicle),
        frames sent, events dropped."""
        k = self.link
        return {
            "rx_frames": int(k.rx_frames),
            "rx_bad": int(k.rx_bad),
            "rx_refused": int(k.rx_refused),
            "rx_ignored": int(k.rx_ignored),
            "tx_frames": int(k.tx_frames),
            "events_dropped": int(k.events_dropped),
        }


def parameter_table() -> list[dict]:
    """The vehicle's MAVLink parameters: name, where it lives, range (core/fc/oc_mavlink.c)."""
    rows = []
    for i in range(lib.oc_mav_param_count()):
        d = lib.oc_mav_param_at(i)
        rows.append(
            {
                "name": ffi.string(d.name).decode(),
                "link": bool(d.link),
                "switch": bool(d.is_int),
                "min": float(d.min),
                "max": float(d.max),
            }
        )
    return rows


__all__ = ["Commands", "FlightComputer", "parameter_table"]
