"""The real flight image in the loop: the APM2 firmware, unmodified, flying the simulated vehicle under simavr.

:func:`fly` builds the ArduPilotMega 2 image (``firmware/apm2``, the flight code of ``core/fc`` with the board layer)
with the scenario's flight parameters, runs it on simavr's ATmega2560 at 16 MHz through a small bridge
(``firmware/host/sitl_bridge.c``), and closes the loop with the plant simulator at its physics rate (1 kHz):

- every millisecond the MPU-6000's sample registers take the simulated IMU's specific force and body rates, in
  the chip's frame and counts (8 g, 2000 deg/s: the ranges the board configures), and the battery pin its volts
  through the power module's divider; the image reads them over SPI and the ADC when its own timer says;
- the ground station's side of the telemetry port: the setpoint and the arm command, then a position fix (motion
  capture relayed over the XBee link, ``core/fc/oc_link.h``) every ``fix_period_s``, each byte delivered as the
  port's receiver takes it; the telemetry packets the image sends back are decoded (state, failsafe cause, loop
  overruns);
- the pulse widths on the ESC and servo pins, as the ESCs see them (latched once a 400 Hz frame), drive the plant's
  ESC model (``command="pulses"`` of :class:`omnicopter.stepping.Simulator`).

The image's own cycle timing decides when a command takes effect: a step that runs past its period shows as a
late command and in the overrun counter, not as a skipped computation. :func:`fly` also flies the simulator's own
run of the same flight code on the same scenario (:func:`omnicopter.simulate`) and reports how far apart the two
flights are.

Needs avr-gcc, avr-libc and libsimavr-dev (``scripts/test.sh`` installs them) and the repository's ``firmware/``
folder.
"""

from __future__ import annotations

import ctypes
import shutil
import struct
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import model
from ._core import ffi
from ._core import lib as core
from .errors import InputFileError, OmnicopterError
from .params import Vehicle, load_vehicle
from .scenario import Scenario, load_scenario

#: The chip's clock (ArduPilotMega 2.x).
F_CPU_HZ = 16_000_000
#: The board's sensor scales (firmware/apm2/board_apm2.c): 4096 counts per g, 16.4 counts per deg/s.
ACCEL_COUNTS_PER_M_S2 = 4096.0 / 9.80665
GYRO_COUNTS_PER_RAD_S = 16.4 / 0.0174532925
#: Body (x forward, y right, z down) -> chip (x forward, y left, z up).
CHIP_AXES = np.array([1.0, -1.0, -1.0])
#: The power module's divider: battery volts per volt at the ADC pin.
BATTERY_DIVIDER = 10.1
#: The uplink's bytes per second under simavr 1.6 (firmware/host/sitl_bridge.c: one byte in flight, RXC two byte
#: times after it; the real port at 57,600 baud carries 5,714).
LINK_BYTES_PER_S = 16_000_000 / 6_200
#: Flight states of the supervisor (core/fc/oc_supervisor.h OC_STATE_*) and failsafe causes (OC_CAUSE_*).
STATES = {core.OC_STATE_DISARMED: "disarmed", core.OC_STATE_ARMED: "armed", core.OC_STATE_FAILSAFE: "failsafe"}
CAUSES = {
    core.OC_CAUSE_NONE: "none",
    core.OC_CAUSE_IMU_READ: "imu read",
    core.OC_CAUSE_IMU_RANGE: "imu range",
    core.OC_CAUSE_IMU_STUCK: "imu stuck",
}
#: The MPU-6000's identity register.
MPU_WHO_AM_I = 0x75
#: The ground station's schedule: the setpoint before the arm command, the position fixes once it is through
#: (its 24 bytes take 9.3 ms on simavr's link).
SETPOINT_AT_S = 0.05
FIXES_FROM_S = 0.06

ROOT = Path(__file__).resolve().parents[2]


class SitlUnavailable(OmnicopterError):
    """The toolchain, simavr's library or the firmware sources are missing."""


def crc_x25(data: bytes, crc: int = 0xFFFF) -> int:
    """CRC-16/MCRF4XX, MAVLink's checksum: the flight code's own (core/fc/oc_link.c), continuing from ``crc``."""
    return int(core.oc_crc_x25(crc, ffi.from_buffer("uint8_t[]", data), len(data)))


def frame(msg_id: int, payload: bytes, crc_extra: int, seq: int = 0) -> bytes:
    """A MAVLink v1 frame from the ground station (system 255, component 0)."""
    head = bytes([len(payload), seq & 0xFF, 255, 0, msg_id])
    crc = crc_x25(bytes([crc_extra]), crc_x25(head + payload))
    return b"\xfe" + head + payload + struct.pack("<H", crc)


def position_frame(p_N, v_N, seq: int = 0) -> bytes:
    return frame(core.OC_LINK_MSG_POSITION, struct.pack("<6f", *p_N, *v_N), core.OC_LINK_POSITION_CRC_EXTRA, seq)


def setpoint_frame(p_N, yaw_rad: float, seq: int = 0) -> bytes:
    return frame(core.OC_LINK_MSG_SETPOINT, struct.pack("<4f", *p_N, yaw_rad), core.OC_LINK_SETPOINT_CRC_EXTRA, seq)


def decode_telemetry(data: bytes, times_s=None) -> list[dict]:
    """The telemetry packets in a byte stream (bad CRCs skipped): tick, overruns, battery, state, cause, and with
    ``times_s`` (each byte's arrival) the time its last byte came."""
    n, payload = core.OC_TELEMETRY_BYTES, core.OC_TELEMETRY_PAYLOAD
    out, i = [], 0
    while i + n <= len(data):
        if data[i] != 0xFE or data[i + 1] != payload or data[i + 5] != core.OC_TELEMETRY_MSG_ID:
            i += 1
            continue
        pkt = data[i : i + n]
        crc = crc_x25(bytes([core.OC_TELEMETRY_CRC_EXTRA]), crc_x25(pkt[1:18]))
        if crc != struct.unpack("<H", pkt[18:20])[0]:
            i += 1
            continue
        tick, overruns, mv, state, cause, sat = struct.unpack("<IHHBBH", pkt[6:18])
        pkt_info = {
            "tick": tick,
            "overruns": overruns,
            "battery_v": mv / 1000.0,
            "state": STATES.get(state, str(state)),
        }
        pkt_info |= {"cause": cause, "saturation": sat}
        if times_s is not None:
            pkt_info["t_s"] = float(times_s[i + n - 1])
        out.append(pkt_info)
        i += n
    return out


@dataclass
class SitlResult:
    """A flight of the APM2 image under simavr beside the simulator's own flight of the same code.

    ``t_s`` (n,), ``p_N`` (n, 3): the image's flight at the plant's physics rate; ``sim_t_s``, ``sim_p_N``: the
    simulator's own flight (its log); ``final_difference_m``: the distance between the two at the end;
    ``rms_difference_m``: RMS of the distance over the flight (on the simulator's log times); ``telemetry``: the
    packets the image sent; ``overruns``: the loop-overrun counter of the last packet (it restarts at arming);
    ``cycles``: the chip's cycles run; ``tick_spacing_cycles``: cycles between the starts of successive loop ticks
    (one period when on time; a step that overran shows as the spacing after it: its own length);
    ``step_cycles``: for each tick, the cycles from its start to its step's end (the commands out and the flight
    code's tasks done: the image's mark, ``board_step_done``), what the tick spent before its background;
    ``peak_tilt_deg``, ``sim_peak_tilt_deg``: the largest angle of body z from down in each flight."""

    t_s: np.ndarray
    p_N: np.ndarray
    sim_t_s: np.ndarray
    sim_p_N: np.ndarray
    final_difference_m: float
    rms_difference_m: float
    telemetry: list[dict] = field(default_factory=list)
    overruns: int = 0
    cycles: int = 0
    tick_spacing_cycles: np.ndarray = field(default_factory=lambda: np.zeros(0))
    step_cycles: np.ndarray = field(default_factory=lambda: np.zeros(0))
    period_cycles: float = 64_000.0
    peak_tilt_deg: float = 0.0
    sim_peak_tilt_deg: float = 0.0
    mode: str = "m1"
    sim_state_times_s: dict = field(default_factory=dict)
    scenario: str = ""

    def save(self, out_dir) -> list[Path]:
        """Write ``sitl.json`` (:meth:`summary`), ``sitl.csv`` (both flights on the simulator's log times, m) and
        ``sitl.png`` (:func:`omnicopter.plots.sitl`) into ``out_dir``; returns the paths."""
        import json

        from . import plots
        from .results import atomic_write

        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        mine = np.column_stack([np.interp(self.sim_t_s, self.t_s, self.p_N[:, i]) for i in range(3)])
        table = np.column_stack([self.sim_t_s, mine, self.sim_p_N])
        header = "t_s,x_image_m,y_image_m,z_image_m,x_sim_m,y_sim_m,z_sim_m"
        paths = [out / "sitl.json", out / "sitl.csv", out / "sitl.png"]
        atomic_write(paths[0], lambda tmp: tmp.write_text(json.dumps(self.summary(), indent=1) + "\n"))
        atomic_write(
            paths[1], lambda tmp: np.savetxt(tmp, table, delimiter=",", header=header, comments="", fmt="%.6f")
        )
        plots.save(plots.sitl(self), paths[2])
        return paths

    def summary(self) -> dict:
        states = [p["state"] for p in self.telemetry]
        return {
            "scenario": self.scenario,
            "mode": self.mode,
            "duration_s": float(self.t_s[-1]) if len(self.t_s) else 0.0,
            "final_position_m": [round(float(x), 4) for x in self.p_N[-1]],
            "simulator_final_position_m": [round(float(x), 4) for x in self.sim_p_N[-1]],
            "final_difference_m": round(self.final_difference_m, 4),
            "rms_difference_m": round(self.rms_difference_m, 4),
            "peak_tilt_deg": round(self.peak_tilt_deg, 2),
            "simulator_peak_tilt_deg": round(self.sim_peak_tilt_deg, 2),
            "telemetry_packets": len(self.telemetry),
            "armed_reported_s": _first_reported(self.telemetry),
            "failsafe_reported_s": (fs := _first_reported(self.telemetry, "failsafe")),
            "disarmed_reported_s": None if fs is None else _first_reported(self.telemetry, "disarmed", fs),
            "simulator_state_times_s": self.sim_state_times_s,
            "last_state": states[-1] if states else None,
            "last_cause": CAUSES.get(self.telemetry[-1]["cause"]) if self.telemetry else None,
            "loop_overruns": self.overruns,
            "ticks": int(len(self.tick_spacing_cycles) + 1),
            "ticks_late": int(np.sum(self.tick_spacing_cycles > 1.01 * self.period_cycles)),
            "longest_tick_cycles": int(self.tick_spacing_cycles.max()) if len(self.tick_spacing_cycles) else 0,
            "step_cycles_median": float(np.median(self.step_cycles)) if len(self.step_cycles) else 0.0,
            "longest_step_cycles": int(self.step_cycles.max()) if len(self.step_cycles) else 0,
            "avr_cycles": self.cycles,
        }


def _first_reported(telemetry: list[dict], state: str = "armed", after_s: float = -1.0) -> float | None:
    """When the first telemetry packet after ``after_s`` reported ``state``."""
    for p in telemetry:
        if p["state"] == state and p.get("t_s", 0.0) > after_s:
            return p.get("t_s")
    return None


def _first_time(t: np.ndarray, mask: np.ndarray) -> float | None:
    i = np.flatnonzero(mask)
    return round(float(t[i[0]]), 4) if len(i) else None


def sitl_scenario(scenario: Scenario | str = "point-to-point", duration_s: float = 10.0) -> Scenario:
    """The flight both fly: ``scenario`` from rest on the ground, disarmed, armed at 0.1 s, on the IMU and ESC
    path, without the paper's position noise and disturbances (the position fix on the link is the true one, as
    the simulator's is then; the IMU keeps the vehicle file's noise and biases: a noiseless gyro would read as
    stuck to the supervisor). The image is sent one set-point, the reference's last waypoint: a scenario without
    waypoints (a helix) is refused, naming its ``reference.kind``."""
    sc = load_scenario(scenario)
    ref = sc["reference"]
    if ref["kind"] == "helix" or not ref["waypoints"]:
        raise InputFileError(
            sc.source_file or sc.name,
            "reference.kind",
            f"{ref['kind']!r}: omnicopter sitl sends the image one set-point, the last waypoint, and this reference "
            "has none (the link carries no trajectory)",
            '"waypoints" or "min-snap"',
        )
    return sc.replace(
        duration_s=duration_s,
        sensors={"attitude": "imu"},
        actuators={"model": "esc"},
        initial={"position_m": [0.0, 0.0, 0.0], "rotors": "off", "armed": False, "arm_at_s": 0.1},
        noise={"enabled": False},
        disturbance={"enabled": False},
    )


def firmware_sources(firmware_dir: Path | str | None = None) -> Path:
    """The repository's ``firmware/`` folder: ``firmware_dir`` if given, else ``firmware/`` under the current folder
    or beside the package's source tree (an editable install); an installed package carries no firmware sources."""
    candidates = [Path(firmware_dir)] if firmware_dir is not None else [Path.cwd() / "firmware", ROOT / "firmware"]
    for fw in candidates:
        if (fw / "apm2" / "main.c").is_file():
            return fw
    raise SitlUnavailable(
        f"{candidates[0]}: no firmware/apm2 sources (run omnicopter sitl in a clone of the repository, or give its"
        " firmware folder)"
    )


def build(controller, build_dir: Path, firmware_dir: Path | None = None) -> tuple[Path, Path]:
    """The APM2 image with ``controller``'s parameters, and the bridge library: (elf, library)."""
    from .export import flight_params_header

    fw = firmware_sources(firmware_dir)
    for tool in ("avr-gcc", "make", "cc", "pkg-config"):
        if shutil.which(tool) is None:
            raise SitlUnavailable(f"omnicopter sitl needs {tool} (scripts/test.sh installs the toolchain)")
    if not Path("/usr/include/simavr/sim_avr.h").is_file():
        raise SitlUnavailable("omnicopter sitl needs libsimavr-dev (scripts/test.sh installs it)")
    build_dir = Path(build_dir).resolve()
    gen = build_dir / "gen"
    gen.mkdir(parents=True, exist_ok=True)
    header = flight_params_header(controller, "omnicopter sitl")
    target = gen / "oc_params_generated.h"
    if not target.is_file() or target.read_text() != header:
        target.write_text(header)
    res = subprocess.run(
        ["make", "-s", "-C", str(fw), f"BUILD={build_dir}", f"GEN={gen}", "sitl"], capture_output=True, text=True
    )
    if res.returncode != 0:
        raise SitlUnavailable(f"building the SITL image failed:\n{res.stderr.strip()}")
    return build_dir / "avr" / "omnicopter_apm2.elf", build_dir / "host" / "libomnicopter_sitl.so"


def _bridge(lib_path: Path) -> ctypes.CDLL:
    lib = ctypes.CDLL(str(lib_path))
    lib.oc_sitl_open.restype = ctypes.c_void_p
    lib.oc_sitl_open.argtypes = [ctypes.c_char_p, ctypes.c_uint32]
    lib.oc_sitl_close.argtypes = [ctypes.c_void_p]
    lib.oc_sitl_run_to.restype = ctypes.c_int
    lib.oc_sitl_run_to.argtypes = [ctypes.c_void_p, ctypes.c_uint64]
    lib.oc_sitl_cycle.restype = ctypes.c_uint64
    lib.oc_sitl_cycle.argtypes = [ctypes.c_void_p]
    lib.oc_sitl_set_imu.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_int16)]
    lib.oc_sitl_set_imu_register.argtypes = [ctypes.c_void_p, ctypes.c_uint8, ctypes.c_uint8]
    lib.oc_sitl_set_battery_pin_mv.argtypes = [ctypes.c_void_p, ctypes.c_uint32]
    lib.oc_sitl_send.restype = ctypes.c_int
    lib.oc_sitl_send.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int]
    lib.oc_sitl_receive.restype = ctypes.c_int
    lib.oc_sitl_receive.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int]
    lib.oc_sitl_pulses_us.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint16)]
    lib.oc_sitl_tick_starts.restype = ctypes.c_int
    lib.oc_sitl_tick_starts.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint64), ctypes.c_int]
    lib.oc_sitl_step_ends.restype = ctypes.c_int
    lib.oc_sitl_step_ends.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint64), ctypes.c_int]
    return lib


def imu_counts(gyro_B, accel_B) -> np.ndarray:
    """The MPU-6000's seven sample registers (accel x y z, temperature, gyro x y z) for body-frame samples."""
    acc = np.clip(np.rint(np.asarray(accel_B) * CHIP_AXES * ACCEL_COUNTS_PER_M_S2), -32768, 32767)
    gyr = np.clip(np.rint(np.asarray(gyro_B) * CHIP_AXES * GYRO_COUNTS_PER_RAD_S), -32768, 32767)
    return np.array([*acc, 0.0, *gyr]).astype(np.int16)


def fly(
    vehicle: Vehicle | str = "stevens2012",
    scenario: Scenario | str = "point-to-point",
    duration_s: float = 10.0,
    build_dir: Path | str = Path("build") / "sitl",
    fix_period_s: float = 0.02,
    firmware_dir: Path | str | None = None,
    mode: str | None = None,
    imu_fault_at_s: float | None = None,
    imu_fault: str = "read",
) -> SitlResult:
    """Fly ``scenario`` (see :func:`sitl_scenario`) with the APM2 image under simavr, and with the simulator.

    Parameters
    ----------
    vehicle : name, path or :class:`~omnicopter.params.Vehicle`
    scenario : name, path or :class:`~omnicopter.scenario.Scenario`
        Its reference's last waypoint is the setpoint sent to the image (a point; trajectories need a setpoint
        stream, which the link does not carry yet).
    duration_s : float
    build_dir : path
        Where the image, the bridge and the generated parameter block go (default: build/sitl under the current
        folder).
    firmware_dir : path, optional
        The repository's ``firmware/`` folder (default: :func:`firmware_sources`).
    mode : {"m1", "m2"}, optional
        The image's mode (default: the scenario's); M2 drives the three tilt servos.
    imu_fault_at_s : float, optional
        When the IMU fails (both flights): ``imu_fault = "read"`` makes the MPU-6000 stop answering (its WHO_AM_I
        register reads 0, as a chip that has lost power or its bus does), ``"stuck"`` freezes its sample registers;
        the image's supervisor enters the failsafe, descends and disarms after touchdown, the simulator's flight
        runs the same code on its ``[faults]``.
    fix_period_s : float
        Period of the position fixes on the link (32 bytes each: 12.4 ms on simavr's link, 5.6 ms on the real
        57,600 baud port); the default is the position loop's own period.

    Raises
    ------
    SitlUnavailable
        Without avr-gcc, libsimavr-dev or the firmware sources.
    """
    from .simulate import simulate
    from .stepping import Simulator

    if not 0.0 < duration_s <= 600.0:
        raise ValueError(f"duration_s must be in (0, 600] s, got {duration_s}")
    fix_time = len(position_frame((0, 0, 0), (0, 0, 0))) / LINK_BYTES_PER_S
    if not 1.2 * fix_time < fix_period_s <= 1.0:
        raise ValueError(
            f"fix_period_s must be in ({1.2 * fix_time:.4f}, 1] s (a fix's time on the link and a margin),"
            f" got {fix_period_s}"
        )
    v = load_vehicle(vehicle)
    sc = sitl_scenario(scenario, duration_s)
    if mode is not None:
        if mode not in ("m1", "m2"):
            raise ValueError(f"mode must be 'm1' or 'm2', got {mode!r}")
        sc = sc.replace(controller={"mode": mode})
    if imu_fault_at_s is not None:
        if imu_fault not in ("read", "stuck"):
            raise ValueError(f"imu_fault must be 'read' or 'stuck', got {imu_fault!r}")
        if not 0.0 < imu_fault_at_s < duration_s:
            raise ValueError(f"imu_fault_at_s must be in (0, duration_s = {duration_s}) s, got {imu_fault_at_s}")
        # on the ground after the failsafe, far from the setpoint: not a failure of the run
        sc = sc.replace(faults={"imu_at_s": imu_fault_at_s, "imu_kind": imu_fault}, checks={"stuck_s": 600.0})
    fc = sc.flight_controller(v)
    elf, lib_path = build(fc, Path(build_dir), None if firmware_dir is None else Path(firmware_dir))
    lib = _bridge(lib_path)

    # the plant at its physics rate: the IMU sampled and the pulses applied every physics step
    physics_hz = sc["rates"]["physics_hz"]
    plant_sc = sc.replace(rates={"attitude_hz": physics_hz, "position_hz": 1.0 / fix_period_s})
    plant = Simulator(v, plant_sc, command="pulses", duration_s=duration_s + 1.0)
    target = sc["reference"]["waypoints"][-1]
    setpoint = setpoint_frame(target[1:4], target[4])
    arm_at = sc["initial"]["arm_at_s"]

    handle = lib.oc_sitl_open(str(elf).encode(), F_CPU_HZ)
    if not handle:
        raise SitlUnavailable(f"simavr could not load {elf}")
    cycles_per_step = int(round(F_CPU_HZ / physics_hz))
    n = int(round(duration_s * physics_hz))
    t, p, q = np.empty(n + 1), np.empty((n + 1, 3)), np.empty((n + 1, 4))
    raw = (ctypes.c_int16 * 7)()
    pulses = (ctypes.c_uint16 * 8)()
    buf = ctypes.create_string_buffer(4096)
    down, down_t = bytearray(), []
    fix_every = int(round(fix_period_s * physics_hz))
    seq = 0
    try:
        obs = plant.observation
        for k in range(n + 1):
            x = plant.state
            t[k], p[k], q[k] = k / physics_hz, x[:3], x[6:10]
            if k == n:
                break
            now = k / physics_hz
            failed = imu_fault_at_s is not None and now >= imu_fault_at_s - 1e-12
            if failed and imu_fault == "read":
                lib.oc_sitl_set_imu_register(handle, MPU_WHO_AM_I, 0x00)
            if not (failed and imu_fault == "stuck"):
                raw[:] = imu_counts(obs.gyro_B, obs.accel_B).tolist()
                lib.oc_sitl_set_imu(handle, raw)
            lib.oc_sitl_set_battery_pin_mv(handle, int(round(obs.battery_v / BATTERY_DIVIDER * 1000.0)))
            if k == int(round(SETPOINT_AT_S * physics_hz)):
                lib.oc_sitl_send(handle, setpoint, len(setpoint))
            if k == int(round(arm_at * physics_hz)):
                lib.oc_sitl_send(handle, b"A", 1)
            if k % fix_every == 0 and now > FIXES_FROM_S:
                fix = position_frame(obs.p_N, obs.v_N, seq)
                seq += 1
                lib.oc_sitl_send(handle, fix, len(fix))
            lib.oc_sitl_pulses_us(handle, pulses)
            # (before the first PWM frame no pulse has come: 0 us, which an ESC reads as stop)
            obs = plant.step(np.array(pulses[:], dtype=float))
            lib.oc_sitl_run_to(handle, (k + 1) * cycles_per_step)
            got = lib.oc_sitl_receive(handle, buf, len(buf))
            down += buf.raw[:got]
            down_t += [(k + 1) / physics_hz] * got
        cycles = int(lib.oc_sitl_cycle(handle))
        starts = (ctypes.c_uint64 * (n + 16))()
        n_starts = lib.oc_sitl_tick_starts(handle, starts, len(starts))
        tick_starts = np.array(starts[:n_starts], dtype=np.int64)
        n_ends = lib.oc_sitl_step_ends(handle, starts, len(starts))
        step_ends = np.array(starts[:n_ends], dtype=np.int64)
    finally:
        lib.oc_sitl_close(handle)

    sim = simulate(v, sc, seed=1)
    sim_t, sim_p = sim.t, sim.position()
    sim_tilt = model.tilt_deg(np.column_stack([sim.data[k] for k in ("qw", "qx", "qy", "qz")]))
    sim_states = {
        name: _first_time(sim_t, sim.data["flight_state"] == code)
        for code, name in STATES.items()
        if name != "disarmed"
    }
    after = sim_t >= (sim_states["failsafe"] if sim_states["failsafe"] is not None else np.inf)
    sim_states["disarmed after failsafe"] = _first_time(sim_t, after & (sim.data["flight_state"] == 0))
    mine = np.column_stack([np.interp(sim_t, t, p[:, i]) for i in range(3)])
    dist = np.linalg.norm(mine - sim_p, axis=1)
    telemetry = decode_telemetry(bytes(down), down_t)
    spacing = np.diff(tick_starts)
    # each tick's step ends at the first mark after its start (the last tick's may not have ended within the flight)
    first_end = np.searchsorted(step_ends, tick_starts)
    ended = first_end < len(step_ends)
    step = step_ends[first_end[ended]] - tick_starts[ended]
    return SitlResult(
        t_s=t,
        p_N=p,
        sim_t_s=sim_t,
        sim_p_N=sim_p,
        final_difference_m=float(np.linalg.norm(p[-1] - sim_p[-1])),
        rms_difference_m=float(np.sqrt(np.mean(dist**2))),
        telemetry=telemetry,
        overruns=telemetry[-1]["overruns"] if telemetry else 0,
        cycles=cycles,
        tick_spacing_cycles=spacing,
        step_cycles=step,
        peak_tilt_deg=float(model.tilt_deg(q).max()),
        sim_peak_tilt_deg=float(sim_tilt.max()),
        mode=fc.mode,
        sim_state_times_s=sim_states,
        period_cycles=F_CPU_HZ / fc.attitude_hz,
        scenario=sc.name,
    )


__all__ = ["fly", "SitlResult", "SitlUnavailable", "sitl_scenario", "decode_telemetry", "frame"]
