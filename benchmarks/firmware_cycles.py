"""Flight code on the vehicle's chips: AVR cycles under simavr, Cortex-M4F instructions under QEMU, flash/RAM.

    python benchmarks/firmware_cycles.py [--json] [--ticks N] [--build DIR]

1. Records N consecutive attitude ticks (default 250, one second) of the flight code in the simulator: the
   `point-to-point` scenario flown on the IMU -> estimator -> controller path with ESC commands, so the ticks
   include the start's saturated allocations, position-loop ticks and steady flight. Writes the parameter
   block (omnicopter export-gains) and the recording as headers.
2. Builds core/fc unchanged for the ATmega2560 (avr-gcc -Os) and the Cortex-M4F (arm-none-eabi-gcc, hard
   float) with firmware/Makefile: the APM2 flight image, the M4F flight image, and a replay image per chip.
3. AVR: runs the replay image under simavr (firmware/host/simavr_cycles.c) reading simavr's cycle counter at
   the firmware's GPIOR0 markers; checks the counting chain on code of known length (4001 cycles) and the
   marker overhead (2 cycles); compares the pulse widths the AVR commanded with the simulator's, tick by tick.
   Cortex-M4F: runs its replay image in qemu-system-arm (mps2-an386) with one instruction per block and counts
   the executed instructions between its markers (QEMU counts instructions, not cycles), checked on a loop
   of known length.
4. Does all of this for the paper's fixed fans (M1) and for the tilting fans (M2: the servos' pulses compared
   too) with the paper's PD law, and for M1 with the quaternion-error law (no Euler angles), and prints a table,
   or with --json one object:
   {"atmega2560": {"cycles_min", "cycles_max", "flash_bytes", "ram_bytes", ...},
    "cortex_m4f": {"instructions_min", "instructions_max", "flash_bytes", "ram_bytes", ...},
    "atmega2560_m2": {...}, "cortex_m4f_m2": {...}, "atmega2560_quaternion": {...}, "cortex_m4f_quaternion": {...},
    "host_build", "host_build_m2", "host_build_quaternion", "bound", "bound_m2", "bound_quaternion"}.
   Exits 1 if the chain check fails, the AVR's or the host build's commands differ from the simulator's, or any
   PD step, M1 or M2, of the point-to-point, the supervisor or the ground-start flight (first, saturated, position
   and M2's frame-task ticks included) does not fit the generated attitude-loop period (the quaternion law's is
   reported).
   The supervisor flight (400 ticks): on the ground disarmed, armed, a climb, the IMU stuck, the failsafe's
   descent, touchdown, disarm; its keys end in "_supervisor" ("_m2_supervisor" in M2), and "flight_supervisor"
   counts its ticks by state. The ground-start flight (300 ticks, the image in the loop's: point-to-point from the
   ground, disarmed, armed at 0.1 s, the climb from stopped rotors): keys "_ground_start" (M1 only, for CI's
   time: M2's ground start, 54,172 cycles at worst when replayed at aff7113, stays below its supervisor flight's).
5. Times single operations on the ATmega2560 (firmware/bench/avr/ops.c): soft-float multiply, add, divide,
   square root, atan2 (avr-libc's and the flight code's polynomial), asin against the integer forms a fixed-point
   flight code would use ("atmega2560_ops").
6. Times the APM2 main loop's background on the ATmega2560 (firmware/bench/avr/background.c): each byte of a
   position fix and of a setpoint through the board's uplink code, and the telemetry packet's packing
   ("atmega2560_background"); exits 1 if either exceeds the bound firmware/apm2/main.c waits for before it
   (LINK_BYTE_CYCLES, TELEMETRY_PACK_CYCLES: the background never starts what might delay the next tick).
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
F_CPU_HZ = 16_000_000
AVR_CALIBRATION_CYCLES = 4001  # 1000-pass SBIW/BRNE loop with its two LDI (firmware/bench/avr/target.h)
M4F_CALIBRATION_INSTRUCTIONS = 2001  # MOV + 1000 x (SUBS, BNE) (firmware/bench/m4f/target.h)
PWM_TOLERANCE_US = 1
#: What is recorded, built and replayed: (mode, law, suffix of its JSON keys, flight, ticks). The paper's PD law
#: in M1 and M2, the quaternion law (no Euler angles: no atan2 or asin on the AVR) in M1, and the supervisor's
#: paths (arming on the ground, the IMU failsafe, touchdown, disarm), M1 and M2, in 400 ticks (1.6 s: the
#: recording stays in the AVR's first 64 KiB of flash, where memcpy_P reads).
CONFIGURATIONS = (
    ("m1", "pd", "", "point-to-point", 250),
    ("m2", "pd", "_m2", "point-to-point", 250),
    ("m1", "quaternion", "_quaternion", "point-to-point", 250),
    ("m1", "pd", "_supervisor", "supervisor", 400),
    ("m2", "pd", "_m2_supervisor", "supervisor", 400),
    ("m1", "pd", "_ground_start", "ground-start", 300),
)


def flight_scenario(flight: str):
    """The recorded flight: the paper's point-to-point step; the supervisor's paths (``"supervisor"``): on the
    ground disarmed, armed at 0.1 s, a climb, the IMU stuck at 0.5 s, the failsafe's descent, touchdown and the
    disarm after it; or the image in the loop's flight (``"ground-start"``, omnicopter.sitl.sitl_scenario): the
    point-to-point step from the ground, disarmed, armed at 0.1 s, the climb's saturated ticks from stopped rotors
    (the longest steps the image flies)."""
    from omnicopter import load_scenario

    if flight == "ground-start":
        from omnicopter.sitl import sitl_scenario

        return sitl_scenario("point-to-point", duration_s=2.0)
    if flight == "supervisor":
        return load_scenario("takeoff-land").replace(
            sensors={"attitude": "imu"},
            actuators={"model": "esc"},
            initial={"armed": False, "arm_at_s": 0.1, "position_m": [0.0, 0.0, 0.0]},
            reference={"waypoints": [[0.3, 0.0, 0.0, -0.25, 0.0]], "interpolation": "min-jerk", "disarm_at_s": -1.0},
            faults={"imu_at_s": 0.5, "imu_kind": "stuck"},
            checks={"stuck_s": 100.0},
        )
    return load_scenario("point-to-point").replace(sensors={"attitude": "imu"}, actuators={"model": "esc"})


def record(ticks: int, gen: Path, mode: str, law: str = "pd", flight: str = "point-to-point") -> dict:
    from omnicopter import simulate
    from omnicopter.export import flight_params_header, recorded_flight_header

    sc = flight_scenario(flight)
    res = simulate("stevens2012", sc, law, seed=1, record_ticks=ticks, mode=mode)
    gen.mkdir(parents=True, exist_ok=True)
    cmd = "python benchmarks/firmware_cycles.py"
    (gen / "oc_params_generated.h").write_text(flight_params_header(res.controller, cmd))
    (gen / "oc_recorded_flight.h").write_text(
        recorded_flight_header(res.flight_record, res.flight_record_count, cmd, armed=sc["initial"]["armed"])
    )
    rec = res.flight_record
    n = res.flight_record_count
    return {
        "pwm": np.array(
            [[*(rec[i].out.pwm_us[k] for k in range(5)), *(rec[i].out.servo_us[k] for k in range(3))] for i in range(n)]
        ),
        "saturated": np.array([rec[i].out.saturation != 0 for i in range(n)]),
        "states": np.array([rec[i].out.flight_state for i in range(n)]),
        "attitude_hz": res.controller.attitude_hz,
        "position_every": int(round(res.controller.attitude_hz / res.controller.position_hz)),
    }


def build(build: Path, gen: Path) -> None:
    subprocess.run(
        ["make", "-s", "-C", str(ROOT / "firmware"), f"BUILD={build}", f"GEN={gen}", "images", "bench"], check=True
    )


def sizes_avr(elf: Path) -> dict:
    out = subprocess.run(["avr-size", "-A", str(elf)], capture_output=True, text=True, check=True).stdout
    sec = {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\.\w+)\s+(\d+)", out, re.M)}
    return {
        "flash_bytes": sec.get(".text", 0) + sec.get(".data", 0),
        "ram_bytes": sec.get(".data", 0) + sec.get(".bss", 0),
    }


def sizes_arm(elf: Path) -> dict:
    out = subprocess.run(["arm-none-eabi-size", str(elf)], capture_output=True, text=True, check=True).stdout
    text, data, bss = (int(x) for x in out.splitlines()[1].split()[:3])
    return {"flash_bytes": text + data, "ram_bytes": data + bss}


#: The operations the ops image (firmware/bench/avr/ops.c) times, in its order; each includes loading its operands
#: from and storing its result to memory, which the last, a bare copy, is alone.
OPS = (
    "float_mul",
    "float_add",
    "float_div",
    "float_sqrt",
    "float_atan2",
    "float_asin",
    "atan2_polynomial",
    "q16_16_mul_via_int64",
    "int32_add",
    "q15_mul_int16_to_int32",
    "q16_16_div_via_int64",
    "float_copy",
)


def op_costs(build: Path) -> dict:
    """Cycles of one operation each on the ATmega2560 (the second of the image's two passes)."""
    steps = run_avr(build, "ops_avr.elf")["steps"]
    return dict(zip(OPS, steps[len(OPS) : 2 * len(OPS)], strict=True))


#: The bounds the APM2 main loop's background keeps (firmware/apm2/main.c), by the measurement they bound.
BACKGROUND_BOUNDS = {"link_byte_max": "LINK_BYTE_CYCLES", "telemetry_pack": "TELEMETRY_PACK_CYCLES"}


def background_costs(build: Path) -> tuple[dict, list[str]]:
    """Cycles of the main loop's background pieces (the second of the image's two passes) against main.c's bounds."""
    steps = run_avr(build, "background_avr.elf")["steps"]
    frames = 2 * 8 + 24 + 16  # a position fix and a setpoint, every byte
    expected = 2 * (frames + 1)
    if len(steps) != expected:
        raise RuntimeError(f"background image: {len(steps)} steps, {expected} expected (a frame did not decode)")
    second = steps[frames + 1 :]
    main_c = (ROOT / "firmware" / "apm2" / "main.c").read_text()
    bounds = {k: int(re.search(rf"#define {name} (\d+)", main_c).group(1)) for k, name in BACKGROUND_BOUNDS.items()}
    result = {
        "link_byte_median": float(np.median(second[:frames])),
        "link_byte_max": int(max(second[:frames])),
        "link_frame_total": int(sum(second[:frames])),
        "telemetry_pack": int(second[frames]),
        "bounds": bounds,
    }
    over = [k for k, b in bounds.items() if result[k] > b]
    fails = [f"{k} {result[k]} cycles exceeds main.c's {BACKGROUND_BOUNDS[k]} {bounds[k]}" for k in over]
    return result, fails


#: The uplink frames of the MAVLink bench (firmware/bench/avr/mavlink.c), in the order it feeds them.
MAVLINK_FRAMES = ("att_pos_mocap", "vision_speed_estimate", "command_long", "set_position_target", "param_set")


def mavlink_costs(build: Path) -> dict:
    """Cycles of the MAVLink endpoint's pieces on the ATmega2560 (core/fc/oc_mavlink.c): per uplink byte (median,
    and the byte that ends each frame, where it is acted on), a tick, and the packing of each frame sent."""
    d = run_avr(build, "mavlink_avr.elf", pwm=False)
    steps, lengths = d["steps"], list(bytes.fromhex(d["uart_hex"]))
    if len(lengths) != len(MAVLINK_FRAMES):
        raise RuntimeError(f"MAVLink bench: {len(lengths)} frame lengths, {len(MAVLINK_FRAMES)} expected")
    out: dict = {"frames": {}}
    i = 0
    for name, n in zip(MAVLINK_FRAMES, lengths, strict=True):
        x = steps[i : i + n]
        i += n
        out["frames"][name] = {"bytes": n, "byte_median": float(np.median(x)), "last_byte": int(x[-1]), "total": sum(x)}
    out["tick"] = int(steps[i])
    sent = steps[i + 1 : -1]  # the last call found nothing due
    out["pack_median"], out["pack_max"], out["packed"] = float(np.median(sent)), int(max(sent)), len(sent)
    return out


#: The flight step's parts (core/fc/oc_fc_trace.h OC_PART_*), as the parts image times them.
PARTS = (
    "supervisor",
    "estimator",
    "position_loop",
    "attitude_law",
    "allocation",
    "landing_and_outputs",
    "estimator_correction",
    "frame_task",
)


def run_avr(build: Path, image: str = "replay_avr.elf", pwm: bool = True) -> dict:
    out = subprocess.run(
        [str(build / "host" / "simavr_cycles"), str(build / "avr" / image)], capture_output=True, text=True
    )
    line = [l for l in out.stdout.splitlines() if l.startswith("{")][-1]
    d = json.loads(line)
    raw = bytes.fromhex(d["uart_hex"])
    if pwm:  # what a replay image sends: five ESC pulses, three servo pulses a tick
        d["pwm"] = np.frombuffer(raw, dtype="<u2").reshape(-1, 8)
    return d


def run_m4f(build: Path) -> dict:
    elf = build / "m4f" / "replay_m4f.elf"
    with tempfile.TemporaryDirectory() as tmp:
        trace = Path(tmp) / "trace.txt"
        subprocess.run(
            [
                "qemu-system-arm",
                "-M",
                "mps2-an386",
                "-nographic",
                "-semihosting-config",
                "enable=on,target=native",
                "-kernel",
                str(elf),
                "-singlestep",
                "-d",
                "exec,nochain",
                "-D",
                str(trace),
            ],
            check=True,
            timeout=600,
            capture_output=True,
        )
        counts, calib, current, inside = [], None, None, None
        with open(trace) as fh:
            for line in fh:
                name = line.rsplit(" ", 1)[-1].strip()
                if name in ("oc_mark_start", "oc_mark_calib_start"):
                    inside, current = name, 0
                elif name in ("oc_mark_stop", "oc_mark_calib_stop"):
                    if inside == "oc_mark_start":
                        counts.append(current)
                    elif inside == "oc_mark_calib_start":
                        calib = current
                    inside = None
                elif inside:
                    current += 1
    return {"raw_steps": counts, "raw_calibration": calib}


def measure(
    build_dir: Path, ticks: int, mode: str, law: str = "pd", flight: str = "point-to-point"
) -> tuple[dict, list[str]]:
    """Record, build and replay one mode's and law's flight code; its result objects and failed checks."""
    gen = build_dir / "gen"
    rec = record(ticks, gen, mode, law, flight)
    build(build_dir, gen)

    avr = run_avr(build_dir)
    steps = np.array(avr["steps"])
    parts = np.array(run_avr(build_dir, "replay_avr_parts.elf")["parts"])[:, 1 : 1 + len(PARTS)]
    # the position ticks: where the position loop ran (the flight's tick 0 is the recording's second when its first
    # tick aligns the estimator, which does not fly)
    position = parts[:, PARTS.index("position_loop")] > 0
    part_costs = {
        name: {
            "median": float(np.median(parts[:, k][parts[:, k] > 0])) if np.any(parts[:, k] > 0) else 0.0,
            "max": int(parts[:, k].max()),
            "max_position_tick": int(parts[position, k].max()) if position.any() else 0,
        }
        for k, name in enumerate(PARTS)
    }
    part_costs["position_loop"]["spacing_ticks"] = sorted({int(d) for d in np.diff(np.flatnonzero(position))})
    n = min(len(steps), len(rec["pwm"]), len(avr["pwm"]))
    pwm_diff = int(np.abs(avr["pwm"][:n].astype(int) - rec["pwm"][:n].astype(int)).max()) if n else 10**6
    unsat = steps[:n][~rec["saturated"][:n]]
    sat = steps[:n][rec["saturated"][:n]]
    period_cycles = F_CPU_HZ / rec["attitude_hz"]
    host = subprocess.run([str(build_dir / "host" / "replay_host")], capture_output=True, text=True, check=True)
    host_pwm = np.array([[int(x) for x in line.split()] for line in host.stdout.splitlines()])
    host_diff = int(np.abs(host_pwm - rec["pwm"]).max()) if host_pwm.shape == rec["pwm"].shape else 10**6
    m4 = run_m4f(build_dir)
    overhead = m4["raw_calibration"] - M4F_CALIBRATION_INSTRUCTIONS if m4["raw_calibration"] is not None else 0
    instr = np.array(m4["raw_steps"]) - overhead

    result = {
        "atmega2560": {
            "cycles_min": int(steps.min()),
            "cycles_max": int(steps.max()),
            "cycles_median": float(np.median(steps)),
            "cycles_max_unsaturated": int(unsat.max()) if unsat.size else None,
            "cycles_max_saturated": int(sat.max()) if sat.size else None,
            "us_max": float(steps.max() / F_CPU_HZ * 1e6),
            # ticks longer than the loop period (each an overrun on the vehicle) and the longest after the first
            "ticks_over_period": int(np.sum(steps > F_CPU_HZ / rec["attitude_hz"])),
            "cycles_max_after_first_tick": int(steps[1:].max()) if steps.size > 1 else None,
            "loop_rate_max_hz": float(F_CPU_HZ / steps.max()),
            "loop_rate_max_unsaturated_hz": float(F_CPU_HZ / unsat.max()) if unsat.size else None,
            # what a 400 Hz loop (40,000 cycles a tick) would still need taken out of the worst tick
            "cycles_over_400hz": int(max(0, steps.max() - F_CPU_HZ // 400)),
            "cycles_over_400hz_unsaturated": int(max(0, unsat.max() - F_CPU_HZ // 400)) if unsat.size else None,
            "calibration_cycles": avr["calibration"],
            "marker_overhead_cycles": avr["overhead"],
            "ticks": int(n),
            "pwm_max_difference_us": pwm_diff,
            "parts_cycles": part_costs,
            **sizes_avr(build_dir / "avr" / "omnicopter_apm2.elf"),
        },
        "cortex_m4f": {
            # QEMU counts instructions: at 168 MHz and at least one cycle each, the loop rate is at most this
            "loop_rate_bound_168mhz_hz": float(168e6 / instr.max()),
            "instructions_min": int(instr.min()),
            "instructions_max": int(instr.max()),
            "instructions_median": float(np.median(instr)),
            "calibration_instructions": int(m4["raw_calibration"] - overhead),
            "marker_overhead_instructions": int(overhead),
            "ticks": int(instr.size),
            **sizes_arm(build_dir / "m4f" / "omnicopter_m4f.elf"),
        },
        "host_build": {"ticks": int(len(host_pwm)), "pwm_max_difference_us": host_diff},
        "flight": {
            "scenario": flight,
            "ticks_by_state": {
                name: int(np.sum(rec["states"] == code))
                for code, name in ((0, "disarmed"), (1, "armed"), (2, "failsafe"))
            },
        },
        "bound": {"attitude_hz": rec["attitude_hz"], "period_cycles": period_cycles},
    }
    failures = []
    if avr["calibration"] != AVR_CALIBRATION_CYCLES or avr["overhead"] != 2:
        failures.append(
            f"AVR counting chain: loop {avr['calibration']} (expected {AVR_CALIBRATION_CYCLES}), "
            f"overhead {avr['overhead']}"
        )
    if pwm_diff > PWM_TOLERANCE_US or n != len(rec["pwm"]):
        failures.append(f"AVR commands differ from the simulator's by {pwm_diff} us over {n} ticks")
    if host_diff != 0:
        failures.append(f"host build of core/fc differs from the simulator's by {host_diff} us")
    fits = bool(unsat.size == 0 or unsat.max() <= period_cycles)
    every_fits = bool(steps.max() <= period_cycles)
    result["bound"]["unsaturated_fit"] = fits
    result["bound"]["every_tick_fit"] = every_fits
    result["bound"]["cycles_to_spare"] = int(period_cycles - steps.max())
    # The bound with the paper's PD law is enforced (CI fails), M1 and M2, on every tick of the point-to-point
    # flight and of the supervisor flight (first, saturated, position and frame-task ticks included); the
    # quaternion law's is measured and reported (docs/firmware.md: the firmware that never misses a tick)
    if law == "pd" and not every_fits:
        failures.append(
            f"slowest AVR step of the {flight} flight {steps.max()} cycles exceeds the {rec['attitude_hz']:g} Hz "
            f"period ({period_cycles:.0f})"
        )
    return result, failures


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.add_argument("--ticks", type=int, default=250, help="recorded attitude ticks to replay (default: %(default)s)")
    ap.add_argument("--build", default=str(ROOT / "build" / "firmware"), help="build folder")
    args = ap.parse_args()
    for tool in ("avr-gcc", "arm-none-eabi-gcc", "qemu-system-arm", "pkg-config"):
        if not shutil.which(tool):
            print(f"firmware_cycles: {tool} not found; install the toolchains (README, 'Firmware')", file=sys.stderr)
            return 2
    result, failures = {}, []
    for mode, law, suffix, flight, ticks in CONFIGURATIONS:
        n_ticks = args.ticks if flight == "point-to-point" else ticks
        part, fails = measure(Path(args.build + suffix.replace("_", "-")), n_ticks, mode, law, flight)
        result.update({f"{k}{suffix}": v for k, v in part.items()})
        failures += [f"{mode} {law}: {f}" for f in fails]
    result["atmega2560_ops"] = op_costs(Path(args.build))
    result["atmega2560_background"], fails = background_costs(Path(args.build))
    failures += [f"background: {f}" for f in fails]
    result["atmega2560_mavlink"] = mavlink_costs(Path(args.build))
    result["failures"] = failures
    if args.json:
        print(json.dumps(result))
    else:
        print(f"{'target':<15}{'min':>10}{'median':>10}{'max':>10}{'flash B':>10}{'RAM B':>8}  notes")
        for _, law, suffix, _, _ in CONFIGURATIONS:
            label = {
                "": "M1",
                "_m2": "M2",
                "_supervisor": "M1 sup.",
                "_m2_supervisor": "M2 sup.",
                "_ground_start": "M1 ground",
            }.get(suffix, "M1 " + law[:4])
            a, m = result["atmega2560" + suffix], result["cortex_m4f" + suffix]
            host = result["host_build" + suffix]
            print(
                f"{'ATmega2560 ' + label:<15}{a['cycles_min']:>10}{a['cycles_median']:>10.0f}{a['cycles_max']:>10}"
                f"{a['flash_bytes']:>10}{a['ram_bytes']:>8}  cycles @ 16 MHz: max {a['us_max']:.0f} us, loop <= "
                f"{a['loop_rate_max_hz']:.0f} Hz (unsaturated: {a['loop_rate_max_unsaturated_hz']:.0f} Hz)"
            )
            print(
                f"{'Cortex-M4F ' + label:<15}{m['instructions_min']:>10}{m['instructions_median']:>10.0f}"
                f"{m['instructions_max']:>10}{m['flash_bytes']:>10}{m['ram_bytes']:>8}  instructions (QEMU)"
            )
            print(
                f"  {label} chain: AVR loop {a['calibration_cycles']} cycles (4001 expected), marker overhead "
                f"{a['marker_overhead_cycles']}; M4F loop {m['calibration_instructions']} instructions (2001); "
                f"AVR vs simulator commands (ESCs and servos): max {a['pwm_max_difference_us']} us over "
                f"{a['ticks']} ticks; host build vs simulator: max {host['pwm_max_difference_us']} us"
            )
        print("ATmega2560 cycles per part of the step (median where it runs / largest):")
        for _, _, suffix, _, _ in CONFIGURATIONS:
            pc = result["atmega2560" + suffix]["parts_cycles"]
            row = "  ".join(f"{k} {v['median']:.0f}/{v['max']}" for k, v in pc.items())
            print(f"  {suffix.lstrip('_') or 'm1':<11}{row}")
        for suffix, label in (("_quaternion", "the quaternion law"),):
            if not result["bound" + suffix]["every_tick_fit"]:
                a = result["atmega2560" + suffix]
                print(
                    f"NOTE: {a['ticks_over_period']} of {label}'s {a['ticks']} AVR steps exceed the "
                    f"{result['bound' + suffix]['period_cycles']:.0f}-cycle period, the slowest "
                    f"{a['cycles_max']} cycles (reported, not enforced)"
                )
        print(
            "ATmega2560 cycles per operation (with its operands' loads and stores): "
            + ", ".join(f"{k} {v}" for k, v in result["atmega2560_ops"].items())
        )
        bg = result["atmega2560_background"]
        print(
            f"ATmega2560 background of the APM2 loop: an uplink byte {bg['link_byte_median']:.0f} median /"
            f" {bg['link_byte_max']} max cycles (bound {bg['bounds']['link_byte_max']}), a fix and a setpoint"
            f" {bg['link_frame_total']} in all; telemetry packing {bg['telemetry_pack']}"
            f" (bound {bg['bounds']['telemetry_pack']})"
        )
        mv = result["atmega2560_mavlink"]
        print(
            "ATmega2560 MAVLink endpoint (not in the APM2 image yet): "
            + ", ".join(
                f"{k} {v['bytes']} B {v['total']} cycles (last byte {v['last_byte']})" for k, v in mv["frames"].items()
            )
            + f"; a tick {mv['tick']}; packing a frame {mv['pack_median']:.0f} median / {mv['pack_max']} max"
        )
        for f in failures:
            print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
