"""The ground-station link (core/fc/oc_link.c) on the host build, the pulses command of the stepping API, and the
APM2 image flying the simulated vehicle under simavr (omnicopter.sitl) against the simulator's own flight."""

import struct
from pathlib import Path

import numpy as np
import pytest
import toolchains
from omnicopter._core import ffi, lib
from oracle import crc_mcrf4xx

from omnicopter import load_scenario, sitl
from omnicopter.cli import main
from omnicopter.stepping import Simulator

#: The repository's firmware sources (the tests may run against an installed package, which carries none).
FIRMWARE = Path(__file__).resolve().parent.parent / "firmware"


def frame(msg_id: int, payload: bytes, extra: int, seq: int = 3) -> bytes:
    head = bytes([len(payload), seq, 255, 0, msg_id])
    return b"\xfe" + head + payload + struct.pack("<H", crc_mcrf4xx(head + payload + bytes([extra])))


def feed(data: bytes, parser=None):
    """Every byte through oc_link_feed: the list of (result, message copy) for results other than NONE."""
    p = parser if parser is not None else ffi.new("oc_link_parser *")
    if parser is None:
        lib.oc_link_reset(p)
    m = ffi.new("oc_link_message *")
    out = []
    for b in data:
        r = lib.oc_link_feed(p, b, m)
        if r != lib.OC_LINK_NONE:
            out.append((r, list(m.p_N), list(m.v_N), m.yaw_rad))
    return out, p


def test_link_frames_decode_and_match_the_python_ground_station():
    pos = frame(lib.OC_LINK_MSG_POSITION, struct.pack("<6f", 0.5, -1.25, -0.8, 0.1, 0.2, -0.3), 93)
    sp = frame(lib.OC_LINK_MSG_SETPOINT, struct.pack("<4f", 1.0, 2.0, -3.0, 0.5), 151)
    assert pos == sitl.position_frame((0.5, -1.25, -0.8), (0.1, 0.2, -0.3), seq=3)
    assert sp == sitl.setpoint_frame((1.0, 2.0, -3.0), 0.5, seq=3)
    assert lib.OC_LINK_POSITION_CRC_EXTRA == 93 and lib.OC_LINK_SETPOINT_CRC_EXTRA == 151
    got, p = feed(b"xA" + pos + b"D" + sp)
    assert [g[0] for g in got] == [lib.OC_LINK_ARM, lib.OC_LINK_POSITION, lib.OC_LINK_DISARM, lib.OC_LINK_SETPOINT]
    assert got[1][1] == pytest.approx([0.5, -1.25, -0.8]) and got[1][2] == pytest.approx([0.1, 0.2, -0.3], rel=1e-6)
    assert got[3][1] == pytest.approx([1.0, 2.0, -3.0]) and got[3][3] == pytest.approx(0.5)
    assert p.bad_frames == 0


def test_link_drops_corrupt_and_unknown_frames_and_resynchronises():
    pos = frame(lib.OC_LINK_MSG_POSITION, struct.pack("<6f", *range(6)), 93)
    corrupt = bytearray(pos)
    corrupt[10] ^= 0x01  # one payload bit
    unknown = frame(77, b"\x01\x02\x03", 0)
    short = frame(lib.OC_LINK_MSG_POSITION, struct.pack("<4f", 1, 2, 3, 4), 93)  # wrong length for its id
    wrong_extra = frame(lib.OC_LINK_MSG_SETPOINT, struct.pack("<4f", 1, 2, 3, 4), 93)
    got, p = feed(bytes(corrupt) + unknown + short + wrong_extra + pos)
    assert [g[0] for g in got] == [lib.OC_LINK_BAD_FRAME] * 4 + [lib.OC_LINK_POSITION]
    assert p.bad_frames == 4 and got[-1][1] == pytest.approx([0.0, 1.0, 2.0])
    # a frame split anywhere across calls decodes the same
    p2 = ffi.new("oc_link_parser *")
    lib.oc_link_reset(p2)
    first, _ = feed(pos[:13], p2)
    rest, _ = feed(pos[13:], p2)
    assert first == [] and [g[0] for g in rest] == [lib.OC_LINK_POSITION]
    # a length beyond any message of ours is not a frame of ours: the parser is back between frames at once
    got, p3 = feed(b"\xfe\xff" + b"A")
    assert [g[0] for g in got] == [lib.OC_LINK_BAD_FRAME, lib.OC_LINK_ARM] and p3.bad_frames == 1


def test_telemetry_decoder_reads_the_flight_codes_packets():
    s = ffi.new("oc_supervisor_state *")
    lib.oc_supervisor_reset(s, 1)
    s.overruns = 5
    out = ffi.new("uint8_t[]", lib.OC_TELEMETRY_BYTES)
    lib.oc_telemetry_pack(s, 70000, 11.5, 2, 1, out)
    pkt = bytes(out)
    noisy = b"\x00\xfe" + pkt[:7] + pkt + bytes([pkt[0]]) + pkt[1:-1] + bytes([pkt[-1] ^ 0xFF])
    got = sitl.decode_telemetry(noisy)
    assert len(got) == 1  # the truncated copy and the one with a bad CRC are skipped
    assert got[0] | {"battery_v": round(got[0]["battery_v"], 3)} == {
        "tick": 70000,
        "overruns": 5,
        "battery_v": 11.5,
        "state": "armed",
        "cause": 0,
        "saturation": 2,
    }


def test_pulses_command_drives_the_esc_model_like_the_flight_codes_own_pulses():
    """A vehicle given, as pulses, what the flight code's motor layer sends for hover speeds holds its height
    (ESC model, battery sag) as closely as the same speeds given directly; the pulses kind needs the ESC model."""
    sc = load_scenario("hover").replace(actuators={"model": "esc"}, noise={"enabled": False}, duration_s=2.0)
    sc = sc.replace(disturbance={"enabled": False})
    from omnicopter import model

    v = sitl.load_vehicle("stevens2012")
    speeds = np.asarray(model.hover_rotor_speeds(v), dtype=float)
    rotors = Simulator(v, sc, command="rotors")
    pulses_sim = Simulator(v, sc, command="pulses")
    pwm = ffi.new("uint16_t[5]")
    servo = ffi.new("uint16_t[3]")
    fp = pulses_sim._batch.fc.c_params
    for _ in range(250):
        obs = pulses_sim.observation
        lib.oc_motor_commands(ffi.addressof(fp.motor), speeds.tolist(), obs.battery_v, pwm)
        lib.oc_servo_commands(ffi.addressof(fp.motor), list(rotors._batch.fan_angles_rad), servo)
        pulses_sim.step([*pwm, *servo])
        rotors.step(speeds)
    assert abs(pulses_sim.state[2] - rotors.state[2]) < 0.05
    assert np.all(np.abs(pulses_sim.state[13:18] - rotors.state[13:18]) < 0.01 * speeds)
    with pytest.raises(ValueError, match="pulses"):
        Simulator(v, "hover", command="pulses")
    with pytest.raises(ValueError, match="8 numbers"):
        pulses_sim.step([1500.0] * 5)


# ---- the image in the loop ---------------------------------------------------------------------
def _sitl_tools_missing():
    return toolchains.missing(("avr-gcc", "make", "cc", "pkg-config"), ("/usr/include/simavr/sim_avr.h",))


@pytest.fixture(scope="module")
def flight(tmp_path_factory):
    toolchains.require(_sitl_tools_missing())
    return sitl.fly(
        "stevens2012",
        "point-to-point",
        duration_s=6.0,
        build_dir=tmp_path_factory.mktemp("sitl"),
        firmware_dir=FIRMWARE,
    )


def test_the_image_flies_the_point_to_point_move_like_the_simulator(flight):
    s = flight.summary()
    target = np.array([0.5, 0.5, -0.8])
    # the simulator's flight from the ground to near the target (PD without integral, and at 6 s mid-swing: 9.9 cm
    # away), the image's within the stated tolerance of it (below)
    assert np.linalg.norm(flight.sim_p_N[-1] - target) < 0.12
    assert flight.p_N[0] == pytest.approx([0.0, 0.0, 0.0], abs=1e-3)
    # the stated tolerance: within 7 cm of the simulator's own flight of the same code at the end, 6 cm in RMS. The
    # two flights draw their IMU noise independently, and that draw alone spreads the difference: over the plant's
    # seeds 0-3 measured 2.5-6.5 cm at the end and 2.1-5.2 cm RMS (before this session's flight-step changes
    # 2.0-6.1 and 2.3-4.8: a 5 cm bound had passed or failed by the draw)
    assert s["final_difference_m"] < 0.07 and s["rms_difference_m"] < 0.06, s
    # armed over the link ('A' at 0.1 s), reported by telemetry within its 0.1 s packet period
    assert 0.1 < s["armed_reported_s"] < 0.25 and s["last_state"] == "armed"


def test_the_images_loop_keeps_its_period_at_every_tick(flight):
    """The loop's ticks start one period (64,000 cycles) apart, the climb from the ground included: its saturated
    position ticks' flight step fits the period (the replay benchmark), and the board's background (the uplink's
    bytes, the telemetry packet: firmware/apm2/main.c) waits for a tick with time instead of lengthening them."""
    sp, period = flight.tick_spacing_cycles, flight.period_cycles
    # the ticks fill the flight from the first (after start-up and oc_flight_init, about 10 ms)
    assert 6.0 * 250 - 6 <= sp.sum() / period <= 6.0 * 250 - 1
    assert 6.0 * 250 - 10 <= len(sp) + 1 < 6.0 * 250
    # no tick late (measured: the longest 64,004 cycles from one tick's start to the next; with the uplink parsed
    # before the step, the climb's saturated position ticks had been up to 68,479)
    assert sp.max() < 1.01 * period, np.flatnonzero(sp > 1.01 * period)
    assert np.median(sp) == pytest.approx(64_000, abs=10)
    # every tick's step (the sensors read, the commands out, the flight code's tasks: the image's own mark) ends
    # within its period, the board's work and the uplink's interrupts included (measured: 63,171 cycles at the
    # longest, the first position tick of the climb from stopped rotors; 41,819 median)
    assert len(flight.step_cycles) >= len(sp) and flight.step_cycles.max() < period
    assert flight.overruns == 0  # the overrun counter the telemetry carries: no period missed
    # the telemetry packet every tenth of a second (one byte a tick, packed when the last has gone)
    assert len(flight.telemetry) >= 6.0 * 10 - 2


def test_sitl_command_prints_its_summary(flight, tmp_path, capsys):
    out = tmp_path / "out"
    args = ["sitl", "--duration", "0.5", "--build", str(tmp_path / "b"), "--firmware", str(FIRMWARE)]
    assert main([*args, "--json", "--out", str(out)]) == 0
    import json

    s = json.loads(capsys.readouterr().out)
    assert 115 <= s["ticks"] < 125 and s["scenario"] == "point-to-point"
    assert json.loads((out / "sitl.json").read_text()) == s
    table = np.loadtxt(out / "sitl.csv", delimiter=",", skiprows=1)
    assert table.shape[1] == 7 and table[-1, 0] == pytest.approx(0.5, abs=0.011)
    assert (out / "sitl.png").stat().st_size > 10_000
    assert main(args) == 0  # the same flight as text: its loop timing, the steps' against the period
    text = " ".join(capsys.readouterr().out.split())  # the lines are wrapped
    assert f"loop ticks {s['ticks']:,}, none late, no period missed" in text
    assert f"longest {s['longest_step_cycles']:,} cycles of the 64,000-cycle period" in text
    assert main(["sitl", "--duration", "-1"]) == 2
    assert "duration_s must be in (0, 600]" in capsys.readouterr().err
    assert main(["sitl", "--duration", "1", "--firmware", str(tmp_path)]) == 2  # no firmware sources there
    assert "no firmware/apm2 sources" in capsys.readouterr().err


def test_the_m2_image_flies_the_move_with_its_fans_and_keeps_its_period(tmp_path):
    """The M2 image drives the three tilt servos too (their angles decided once a servo frame, in stages of the
    flight step's tasks: docs/firmware.md); its step and the board's own work fit the ATmega2560's 250 Hz period at
    every tick, and the move ends where the simulator's flight of the same code does, nearly level."""
    toolchains.require(_sitl_tools_missing())
    r = sitl.fly(
        "stevens2012", "point-to-point", duration_s=3.0, build_dir=tmp_path / "b", mode="m2", firmware_dir=FIRMWARE
    )
    s = r.summary()
    # measured: 1.8 cm at the end, 3.1 cm RMS over these 3 s, the climb and the move (1.5 and 2.6 cm over 5 s; with
    # the whole tilt allocation at every tick, whose loop ran at about 150 Hz: 2.0 and 6.3 cm over 5 s)
    assert s["mode"] == "m2" and s["final_difference_m"] < 0.05 and s["rms_difference_m"] < 0.07, s
    assert r.peak_tilt_deg < 3.0 and r.sim_peak_tilt_deg < 3.0, s
    # no tick late (measured: the longest 64,004 cycles from one tick's start to the next), no period missed
    assert s["ticks_late"] == 0 and r.overruns == 0, s
    assert r.tick_spacing_cycles.max() < 1.01 * r.period_cycles
    assert r.step_cycles.max() < r.period_cycles  # measured: 57,973 cycles at the longest (over 5 s)


def test_the_images_imu_failsafe_descends_and_disarms_like_the_simulators(tmp_path):
    """The MPU-6000 stops answering in flight: the real image's board layer sees its WHO_AM_I fail, the supervisor
    enters the failsafe, descends at 0.5 m/s and disarms after touchdown, and its telemetry says so, when the
    simulator's flight of the same code does (within what the telemetry can say: a packet is packed every 25 ticks
    and sent a byte a tick, 20 ticks, so a change is on the ground at most 45 ticks plus the detecting tick and the
    last byte's 0.5 ms later, 0.185 s at 250 Hz; and the landing detector's filters)."""
    toolchains.require(_sitl_tools_missing())
    r = sitl.fly(
        "stevens2012",
        "point-to-point",
        duration_s=5.0,
        build_dir=tmp_path / "b",
        imu_fault_at_s=2.0,
        firmware_dir=FIRMWARE,
    )
    s = r.summary()
    sim = s["simulator_state_times_s"]
    assert sim["failsafe"] == pytest.approx(2.0, abs=0.01) and sim["disarmed after failsafe"] is not None, s
    assert 2.0 < s["failsafe_reported_s"] < 2.0 + 0.185, s
    assert sim["disarmed after failsafe"] - 0.1 < s["disarmed_reported_s"] < sim["disarmed after failsafe"] + 0.4, s
    assert s["last_state"] == "disarmed" and s["last_cause"] == "imu read"
    assert r.p_N[-1][2] > -0.01 and r.sim_p_N[-1][2] > -0.01  # both on the ground
    assert s["ticks_late"] == 0 and r.step_cycles.max() < r.period_cycles  # the failsafe's ticks fit too
