"""Failure checks (core/sim/oc_block.h OC_FAIL_*): each fires on the flight it names and stops the run, which
reports the check, its time and value in run.json, the batch tables and the command line (exit 3); the metrics of a
stopped run cover the flown part only. They fire on divergence, not on a bad moment: a recovering upset flies on."""

import json

import numpy as np
import pytest
from command_line import run_cli

import omnicopter as oc
from omnicopter.attraction import random_upsets, upset_scenario
from omnicopter.batch import simulate_batch, summarize
from omnicopter.simulate import initial_state

HOVER = oc.load_scenario("hover")
CASES = {
    # upside down high up, the motors off: it falls for a second, flipped the whole time and never turning back (and
    # never saturated: the flip's time counts whatever the allocation does)
    "attitude": HOVER.replace(
        initial={"euler_deg": [175.0, 0.0, 0.0], "position_m": [0.0, 0.0, -60.0]},
        reference={"waypoints": [[0.0, 0.0, 0.0, -60.0, 0.0]], "disarm_at_s": 0.0},
    ),
    # motors stopped at 1 m: it would hit the ground at about 4.4 m/s, called just before
    "ground_strike": HOVER.replace(reference={"disarm_at_s": 1.0}),
    # blown away by a 60 N push: beyond 20 m from the hover point and still accelerating away a second later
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
        assert f["value"] >= 170 and f["t_s"] == pytest.approx(1.0, abs=0.02)
    if check == "ground_strike":
        assert f["value"] >= 4.0 and f["t_s"] > 1.0 and r.data["z"][-1] < 0.0  # called in the air: it was certain
    if check == "position_error":
        assert f["value"] > 20.0 and f["t_s"] >= 1.0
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


# ---- divergence, not a bad moment ------------------------------------------------------------------------------------
def _upset(law, euler_deg=(150.0, 0.0, 0.0)):
    sc = upset_scenario(30.0, 15.0).replace(initial={"euler_deg": list(euler_deg)})
    return oc.simulate("stevens2012", sc, law, seed=1)


@pytest.mark.parametrize("law", ["geometric", "quaternion"])
def test_a_recovering_upset_flies_on_with_the_default_checks(law):
    """The README's upset (30 m, rolled 150 deg) with the default checks: upside down for over a second, saturated for
    seconds, 24 to 30 m off (beyond the 20 m limit for 1 to 3 s), and back within 1 cm by 15 s. The checks before
    stopped it at 1.0 s (attitude), relaxed that at about 2 s (position_error) and relaxed that too at 3.3 s
    (stuck_saturated)."""
    r = _upset(law)
    assert r.metadata["failure"] is None and not r.metadata["diverged"]
    assert r.t[-1] == pytest.approx(15.0) and r.metrics["final_error_m"] < 0.01
    d = r.data
    tilt = np.degrees(np.arccos(np.cos(d["roll"]) * np.cos(d["pitch"])))
    flipped = d["t"][tilt >= 90.0]
    assert flipped[-1] - flipped[0] > 0.9  # upside down about a second
    assert r.metrics["max_tracking_error_m"] > 20.0  # beyond the position limit for a while
    assert r.metrics["saturation_time_s"] > 2.0


def test_runs_that_diverge_are_still_stopped_by_name():
    """What diverges is stopped, each by the check that names it: the paper's PD law from that upset falls faster than
    full thrust could stop before the ground (called at 0.98 s, 17.8 m up: it met the ground at 1.78 s); an unstable
    gain (no attitude damping) oscillates into the ground; a vehicle flipped with its motors off; one pushed away;
    one pressed onto the ground below its reference."""
    r = _upset("pd")
    f = r.metadata["failure"]
    assert f["check"] == "ground_strike" and f["t_s"] < 1.2 and f["value"] >= 4.0 and r.data["z"][-1] < -15.0
    unstable = oc.simulate("stevens2012", HOVER.replace(controller={"pd_kd": [0.0, 0.0, 0.0]}), seed=1, noise=False)
    assert unstable.metadata["failure"]["check"] == "ground_strike"
    assert unstable.metrics["peak_roll_deg"] > 45.0  # a growing attitude oscillation
    for check in ("attitude", "position_error", "stuck_saturated"):
        for law in ("pd", "geometric", "quaternion"):
            got = oc.simulate("stevens2012", CASES[check], law, seed=1, noise=False).metadata["failure"]
            assert got is not None and got["check"] == check, (check, law, got)


def test_a_flip_is_timed_whether_or_not_the_allocation_saturates():
    """The flip's timer runs while tilted 90 deg or more, saturated or not (it was restarted at every unsaturated
    sample: a vehicle flipped with its motors off, never saturated, was never reported as flipped)."""
    r = oc.simulate("stevens2012", CASES["attitude"], seed=1, noise=False)
    assert not np.any(r.data["saturation"])  # the motors are off: no allocation runs
    assert r.metadata["failure"]["check"] == "attitude"


def test_a_vehicle_turning_back_upright_is_not_a_flip():
    """Rolled 175 deg at 60 m: the laws on the rotation turn it back upright within the second and recover (the check
    before stopped them at 1.0 s); the paper's PD law turns it too, but falls too fast to stop before the ground."""
    flipped = HOVER.replace(
        initial={"euler_deg": [175.0, 0.0, 0.0], "position_m": [0.0, 0.0, -60.0]},
        reference={"waypoints": [[0.0, 0.0, 0.0, -60.0, 0.0]]},
    )
    for law in ("geometric", "quaternion"):
        r = oc.simulate("stevens2012", flipped, law, seed=1, noise=False)
        assert r.metadata["failure"] is None and r.metrics["final_error_m"] < 0.05, law
    pd = oc.simulate("stevens2012", flipped, "pd", seed=1, noise=False).metadata["failure"]
    assert pd["check"] == "ground_strike"


def test_a_run_saturated_most_of_the_time_is_stopped():
    """A PD upset that neither recovers nor falls: it wanders 20 to 60 m off, saturated in bouts of 5 to 7 s broken by
    tenths of a second, never still: stopped once the saturated share of its samples, averaged over 4 s, reaches 0.9.
    No run of the laws on the rotation that recovers comes near that (at most 0.79 over the 10,000 upsets)."""
    q, rates = random_upsets(10_000, 2012, 60.0)
    i = 568  # of the region-of-attraction study's upsets (seed 2012)
    sc = upset_scenario(30.0, 15.0)
    x0 = initial_state(oc.load_vehicle("stevens2012"), sc)
    x0[6:10], x0[10:13] = q[i], rates[i]
    b = simulate_batch("stevens2012", sc, seeds=[2012], controller="pd", initial_states=x0[None, :])
    assert b.metrics["failure"][0] == "stuck_saturated" and 9.0 < b.metrics["failure_t_s"][0] < 15.0


def test_a_ground_strike_is_timed_at_the_step_of_first_contact():
    """With wind the falling-speed prediction is off (oc_block.h): the strike is the contact itself, checked every
    physics step. Logged at the physics rate, the run ends with the last row in the air, and the strike is at the end
    of the next step, where the vehicle's height (the last row's, carried one step by its velocity and acceleration)
    is below the ground: contact faster than 2 m/s, the speed the run reports."""
    sc = HOVER.replace(reference={"disarm_at_s": 1.0}, wind={"mean_m_s": [0.0, 0.0, 0.0]}, rates={"log_hz": 1000.0})
    r = oc.simulate("stevens2012", sc, seed=1, noise=False)
    f = r.metadata["failure"]
    assert f["check"] == "ground_strike"
    dt = 1.0 / sc["rates"]["physics_hz"]
    z, vz, t = r.data["z"], r.data["vz"], r.t
    assert np.all(z < 0.0)  # no logged row touches the ground (z > 0 is below it, NED)
    assert f["t_s"] == pytest.approx(t[-1] + dt, abs=1e-12)
    accel = (vz[-1] - vz[-2]) / dt
    z_next = z[-1] + vz[-1] * dt + 0.5 * accel * dt * dt
    assert z_next > 0.0 and z[-1] < 0.0
    # the value: the downward speed at the end of that step, over 2 m/s, already slowed by the gear it compressed
    assert 2.0 < f["value"] < vz[-1] + accel * dt
