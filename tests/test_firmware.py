"""Design -> firmware -> chip: the generated parameter block, float32 against float64 flight code, the host
and AVR builds of core/fc against the simulator's, and the cycle budget on the ATmega2560."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import toolchains

from omnicopter import simulate
from omnicopter.cli import main

ROOT = Path(__file__).resolve().parent.parent
TOOLS = ("avr-gcc", "arm-none-eabi-gcc", "qemu-system-arm", "pkg-config", "make")


def test_committed_parameter_block_is_current(tmp_path, capsys):
    out = tmp_path / "p.h"
    assert main(["export-gains", "--out", str(out)]) == 0
    committed = (ROOT / "firmware" / "generated" / "oc_params_generated.h").read_text()
    assert out.read_text() == committed, (
        "regenerate: omnicopter export-gains --out firmware/generated/oc_params_generated.h"
    )


def test_exported_header_holds_the_simulated_numbers(tmp_path):
    from omnicopter import load_scenario

    fc = load_scenario("hover").flight_controller("stevens2012", "lqr")
    out = tmp_path / "p.h"
    assert main(["export-gains", "--controller", "lqr", "--out", str(out)]) == 0
    text = out.read_text()
    assert ".law = OC_LAW_LQR," in text
    assert f".pd_kd = {{{', '.join(f'{x:.9g}f' for x in np.float32(fc.gains.pd_kd))}}}," in text
    assert ".position_every = 5," in text and "#define OC_GEN_ATTITUDE_HZ 250" in text


@pytest.mark.parametrize("scenario", ["point-to-point", "trajectory"])
def test_float32_flight_code_flies_like_float64(scenario):
    """Measured: 0.15 um largest position difference over the run (seed 5); the bound is 10 um."""
    a = simulate("stevens2012", scenario, "pd", seed=5)
    b = simulate("stevens2012", scenario, "pd", seed=5, precision="float64")
    assert np.max(np.linalg.norm(a.position() - b.position(), axis=1)) < 1e-5
    assert a.metrics["rms_tracking_error_m"] == pytest.approx(b.metrics["rms_tracking_error_m"], rel=1e-4)


def _toolchains_missing():
    return toolchains.missing(TOOLS)


@pytest.fixture(scope="module")
def firmware(tmp_path_factory):
    toolchains.require(_toolchains_missing())
    build = tmp_path_factory.mktemp("firmware")
    res = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "firmware_cycles.py"), "--json", "--build", str(build)],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert res.stdout, res.stderr
    return json.loads(res.stdout.strip().splitlines()[-1]), res.returncode


def test_firmware_benchmark_passes_its_checks(firmware):
    result, rc = firmware
    assert rc == 0 and result["failures"] == [], result["failures"]


def test_avr_cycle_counting_chain_is_exact(firmware):
    a = firmware[0]["atmega2560"]
    assert a["calibration_cycles"] == 4001 and a["marker_overhead_cycles"] == 2
    assert firmware[0]["cortex_m4f"]["calibration_instructions"] == 2001


def test_avr_and_host_builds_command_what_the_simulator_commanded(firmware):
    result = firmware[0]
    assert result["atmega2560"]["ticks"] == 250
    assert result["atmega2560"]["pwm_max_difference_us"] <= 1
    assert result["host_build"]["ticks"] == 250 and result["host_build"]["pwm_max_difference_us"] == 0


def test_every_tick_fits_the_attitude_loop_on_the_atmega2560(firmware):
    """The paper's PD law, M1 and M2: every tick of the three recorded flights within the 250 Hz period, the worst
    paths among them (the first tick, the saturated climb, position ticks, the supervisor's arming and failsafe, the
    image in the loop's climb from stopped rotors after arming on the ground (M1's), and in M2 the frame task's stages
    beside the speeds at the held angles)."""
    for suffix in ("", "_supervisor", "_ground_start", "_m2", "_m2_supervisor"):
        a, bound = firmware[0]["atmega2560" + suffix], firmware[0]["bound" + suffix]
        assert a["cycles_max"] <= bound["period_cycles"] and a["ticks_over_period"] == 0, suffix
        assert bound["every_tick_fit"] and bound["cycles_to_spare"] >= 0
        assert a["cycles_max_saturated"] is not None  # the recording holds saturated ticks
    a = firmware[0]["atmega2560"]
    assert 0 < a["cycles_min"] <= a["cycles_max"]
    assert a["flash_bytes"] < 256 * 1024 and a["ram_bytes"] < 8 * 1024
    m = firmware[0]["cortex_m4f"]
    assert 0 < m["instructions_min"] <= m["instructions_max"] and m["flash_bytes"] > 0


def test_the_apm2_loops_background_stays_within_the_bounds_it_waits_for(firmware):
    """The APM2 main loop starts an uplink byte or the telemetry packing only while the tick has the cycles its
    bound in main.c names left (firmware/apm2/main.c), so the bounds must hold what the board's code costs: every
    byte of a fix and of a setpoint frame, and the packing. The byte that ends a frame (its CRC check, the floats
    out) is the longest."""
    bg = firmware[0]["atmega2560_background"]
    assert bg["link_byte_max"] <= bg["bounds"]["link_byte_max"]
    assert bg["telemetry_pack"] <= bg["bounds"]["telemetry_pack"]
    assert 0 < bg["link_byte_median"] < bg["link_byte_max"]


def test_m2_flight_code_on_the_chips_commands_what_the_simulator_commanded(firmware):
    """M2: the same replay of a recorded flight (tilting fans), ESC and servo pulses alike, and the same keys."""
    result = firmware[0]
    for target in ("atmega2560", "cortex_m4f", "host_build"):
        assert set(result[target + "_m2"]) == set(result[target]), target
    a = result["atmega2560_m2"]
    assert a["ticks"] == 250 and a["pwm_max_difference_us"] <= 1  # as M1: avr-libc's sqrt may round differently
    assert result["host_build_m2"]["ticks"] == 250 and result["host_build_m2"]["pwm_max_difference_us"] == 0
    assert 0 < a["cycles_min"] <= a["cycles_median"] <= a["cycles_max"]
    assert a["flash_bytes"] < 256 * 1024 and a["ram_bytes"] < 8 * 1024


def test_quaternion_law_on_the_chips_commands_what_the_simulator_commanded(firmware):
    """The quaternion-error law (no Euler angles in the flight step) builds for both chips and replays its
    recorded flight with the simulator's commands, reported with the same keys as the paper's PD law."""
    result = firmware[0]
    for target in ("atmega2560", "cortex_m4f", "host_build", "bound"):
        assert set(result[target + "_quaternion"]) == set(result[target]), target
    a = result["atmega2560_quaternion"]
    assert a["ticks"] == 250 and a["pwm_max_difference_us"] <= 1
    assert result["host_build_quaternion"]["pwm_max_difference_us"] == 0
    assert 0 < a["cycles_min"] <= a["cycles_median"] <= a["cycles_max"]


def test_supervisor_paths_on_the_chips_command_what_the_simulator_commanded(firmware):
    """The supervisor's paths replayed on the AVR and the host build: disarmed on the ground (the stop pulse),
    armed, the IMU stuck, the failsafe's descent, touchdown and the disarm after it, commands equal tick by
    tick."""
    result = firmware[0]
    for suffix in ("_supervisor", "_m2_supervisor"):
        ticks = result["flight" + suffix]["ticks_by_state"]
        assert ticks["disarmed"] > 0 and ticks["armed"] > 0 and ticks["failsafe"] > 0, suffix
        a = result["atmega2560" + suffix]
        assert a["ticks"] == sum(ticks.values()) and a["pwm_max_difference_us"] <= 1, suffix
        assert result["host_build" + suffix]["pwm_max_difference_us"] == 0, suffix


def test_per_part_cycles_add_up_to_the_step(firmware):
    """The parts image times each part of the flight step (core/fc/oc_fc_trace.h): every part runs, and the
    parts' medians add up to the step's median within 10 % (the parts image carries its markers; a median of
    sums is not a sum of medians)."""
    for suffix in ("", "_m2", "_quaternion"):
        a = firmware[0]["atmega2560" + suffix]
        parts = a["parts_cycles"]
        runs = [k for k in parts if suffix == "_m2" or k != "frame_task"]  # M1's fans hold their angle
        assert all(parts[k]["max"] > 0 for k in runs), (suffix, parts)
        assert (parts["frame_task"]["max"] > 0) == (suffix == "_m2")
        assert parts["position_loop"]["spacing_ticks"] == [5]  # one tick in five, from the first flight tick
        # the position loop and the estimator's correction run one tick in five: not in the median tick
        total = sum(p["median"] for k, p in parts.items() if k not in ("position_loop", "estimator_correction"))
        assert total == pytest.approx(a["cycles_median"], rel=0.1), (suffix, total, a["cycles_median"])


def test_the_mavlink_endpoint_runs_on_the_atmega2560(firmware):
    """The endpoint's pieces under simavr (firmware/bench/avr/mavlink.c): every uplink frame parsed and acted on
    (the byte ending each frame is the long one), the tick, and the packing of each message sent; the figures
    docs/ground-station.md builds its budget on (328 cycles a byte, a fix with its velocity under 40,000)."""
    mv = firmware[0]["atmega2560_mavlink"]
    frames = mv["frames"]
    assert set(frames) == {"att_pos_mocap", "vision_speed_estimate", "command_long", "set_position_target", "param_set"}
    for f in frames.values():
        assert f["byte_median"] <= 400 and f["last_byte"] > 5 * f["byte_median"]
    assert frames["att_pos_mocap"]["total"] + frames["vision_speed_estimate"]["total"] < 40_000
    assert frames["param_set"]["last_byte"] > 64_000  # the whole cache again: more than a period (docs say why)
    assert mv["tick"] < 2_000 and mv["packed"] >= 10 and mv["pack_max"] < 10_000
