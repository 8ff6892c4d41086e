"""Failure checks (core/sim/oc_block.h OC_FAIL_*): each fires on the flight it names and stops the run, which
reports the check, its time and value in run.json, the batch tables and the command line (exit 3); the metrics of a
stopped run cover the flown part only."""

import json

import numpy as np
import pytest
from command_line import run_cli

import omnicopter as oc
from omnicopter.batch import simulate_batch, summarize

HOVER = oc.load_scenario("hover")
CASES = {
    # upside down high up: it falls for a second, flipped the whole time
    "attitude": HOVER.replace(
        initial={"euler_deg": [175.0, 0.0, 0.0], "position_m": [0.0, 0.0, -60.0]},
        reference={"waypoints": [[0.0, 0.0, 0.0, -60.0, 0.0]]},
    ),
    # motors stopped at 1 m: it hits the ground at about 4.4 m/s
    "ground_strike": HOVER.replace(reference={"disarm_at_s": 1.0}),
    # blown away by a 60 N push: far beyond 20 m from the hover point
    "position_error": HOVER.replace(
        disturbance={"force_amplitude_n": [60.0, 0.0], "force_omega_rad_s": [0.3, 0.1], "force_axes": [1.0, 0.0, 0.0]}
    ),
    # pressed down ever harder (40 sin(0.05 t) N): beyond full thrust after about 7 s, it sinks, saturated, stuck
    "stuck_saturated": HOVER.replace(
        disturbance={"force_amplitude_n": [40.0, 0.0], "force_omega_rad_s": [0.05, 0.1], "force_axes": [0.0, 0.0, 1.0]}
    ),
}


@pytest.mark.parametrize("check", list(CASES))
def test_each_check_fires_on_its_flight_and_stops_the_run(check):
    r = oc.simulate("stevens2012", CASES[check], seed=1, noise=False)
    f = r.metadata["failure"]
    assert r.metadata["diverged"] and f["check"] == check, f
    # the run stopped where the check fired: the log ends there, the metrics cover the flown part
    assert r.t[-1] <= f["t_s"] + 1e-9 < r.t[-1] + 0.01 and r.t[-1] < HOVER.duration_s  # ground strikes: any step
    assert r.metrics["saturation_time_s"] <= f["t_s"] + 1e-9
    assert np.isfinite(r.metrics["final_error_m"]) and np.isfinite(r.metrics["rms_tracking_error_m"])
    if check == "attitude":
        assert f["value"] >= 90 and f["t_s"] == pytest.approx(1.0, abs=0.02)
    if check == "ground_strike":
        assert f["value"] > 2.0 and f["t_s"] > 1.0
    if check == "position_error":
        assert f["value"] > 20.0
    if check == "stuck_saturated":
        assert f["value"] >= 0.5 and f["t_s"] >= 2.0


def test_ordinary_flights_pass_every_check():
    for name in oc.builtin_scenarios():
        for mode in ("m1", "m2"):
            r = oc.simulate("stevens2012", name, mode=mode, seed=2)
            assert r.metadata["failure"] is None and not r.metadata["diverged"], (name, mode, r.metadata["failure"])


def test_batches_list_the_stopped_runs():
    res = simulate_batch("stevens2012", CASES["ground_strike"], n=6, seed=4)
    assert list(res.metrics["failure"]) == ["ground_strike"] * 6
    assert np.all(res.metrics["failure_t_s"] > 1.0) and np.all(res.metrics["failure_value"] > 2.0)
    s = summarize(res, 0.25)
    assert s["stopped_by"] == {"ground_strike": 6} and len(s["stopped_runs"]) == 6
    ok = simulate_batch("stevens2012", "hover", n=4, seed=4)
    assert list(ok.metrics["failure"]) == [""] * 4 and np.all(np.isnan(ok.metrics["failure_t_s"]))


def test_the_command_line_exits_3_with_one_line_and_keeps_the_files(tmp_path):
    path = tmp_path / "falls.toml"
    text = oc.scenario.builtin_scenario_text("hover").replace("[reference]", "[reference]\ndisarm_at_s = 1.0")
    path.write_text(text)
    out = tmp_path / "run"
    res = run_cli("run", str(path), "--no-plots", "--quiet", "--out", str(out))
    assert res.returncode == 3
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "run failed: ground_strike at t =" in lines[0] and "Traceback" not in res.stderr
    meta = json.loads((out / "run.json").read_text())["metadata"]
    assert meta["failure"]["check"] == "ground_strike" and meta["diverged"] is True
