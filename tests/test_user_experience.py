"""What a user sees: long work says what it is doing, a missing extra is one line, events are results, and the
smaller things (aligned listings, sweep folders and their best point, the SITL timing's words, simulate's help)."""

import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from command_line import run_cli

import omnicopter as oc
from omnicopter import plots
from omnicopter.cli import main, sitl_timing_lines, sweep_folder
from omnicopter.results import SimResult

ROOT = Path(__file__).resolve().parents[1]

# ---- 1. long work says what it is doing -------------------------------------------------------------------------
SECTION = re.compile(r"^\[\s*(\d+)/(\d+)\] (.+?)(?: \.\.\.|: done in (\d+\.\d) s)$")


def test_reproduce_says_each_section_as_it_starts_and_ends(tmp_path):
    """Through a pipe (not a terminal): each section's start and end, with its time, as they happen, in order;
    plain lines (no bar, no carriage return); then the summary."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "omnicopter.cli", "reproduce", "--roa-runs", "20", "--out", str(tmp_path / "rep")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    arrived = []
    assert proc.stdout is not None and proc.stderr is not None
    for line in proc.stdout:
        arrived.append((time.perf_counter(), line))
    err = proc.stderr.read()
    assert proc.wait() == 0, err
    assert err == ""
    assert not any("\r" in line for _, line in arrived)
    sections = [(t, SECTION.match(line.rstrip("\n"))) for t, line in arrived]
    matched = [(t, m) for t, m in sections if m]
    total = int(matched[0][1].group(2))
    assert len(matched) == 2 * total and total >= 8
    for k in range(total):  # start, then end, of section k + 1
        (_, start), (_, end) = matched[2 * k], matched[2 * k + 1]
        assert int(start.group(1)) == int(end.group(1)) == k + 1
        assert start.group(4) is None and end.group(4) is not None and start.group(3) == end.group(3)
    titles = [m.group(3) for _, m in matched[::2]]
    assert titles[0].startswith("LQR gain table") and any("region of attraction, 20 + 4" in t for t in titles)
    # as they happen: the first section was told seconds before the last ended, not all at once at the end
    assert matched[-1][0] - matched[0][0] > 2.0
    rest = [line for t, line in arrived if not SECTION.match(line.rstrip("\n"))]
    assert rest[0].startswith("K_c matches the paper") and rest[-1].startswith("wrote ")


def test_region_of_attraction_bars_are_per_law_and_the_same_runs():
    """The region of attraction's bar is named for its law and changes no run."""
    from omnicopter.attraction import region_of_attraction

    a = region_of_attraction(n=8, seed=1, laws=("pd", "quaternion"), duration_s=2.0)
    b = region_of_attraction(n=8, seed=1, laws=("pd", "quaternion"), duration_s=2.0, progress=True)
    for law in a.laws:
        assert np.array_equal(a.laws[law].final_error_m, b.laws[law].final_error_m)
        assert np.array_equal(a.laws[law].recovered, b.laws[law].recovered)


# ---- 2. a missing extra is a sentence -----------------------------------------------------------------------------
#: Runs the command line (or a script) with some top-level modules unimportable, as if not installed.
BLOCKING = """
import runpy, sys
blocked = set(sys.argv[1].split(","))
class Blocker:
    def find_spec(self, name, path=None, target=None):
        if name.partition(".")[0] in blocked:
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
        return None
sys.meta_path.insert(0, Blocker())
if sys.argv[2] == "--script":
    sys.argv = sys.argv[3:]
    runpy.run_path(sys.argv[0], run_name="__main__")
elif sys.argv[2] == "--import":
    try:
        __import__(sys.argv[3])
    except ImportError as exc:
        print(exc)
        sys.exit(2)
else:
    from omnicopter.cli import main
    sys.exit(main(sys.argv[2:]))
"""


def run_without(modules, *args, env=None, cwd=None):
    return subprocess.run(
        [sys.executable, "-c", BLOCKING, ",".join(modules), *args], capture_output=True, text=True, env=env, cwd=cwd
    )


def one_line(res, *fragments):
    assert res.returncode == 2, (res.returncode, res.stdout, res.stderr)
    lines = res.stderr.strip().splitlines() or res.stdout.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in res.stderr, res.stderr
    for fragment in fragments:
        assert fragment in lines[0], lines[0]
    return lines[0]


@pytest.mark.parametrize("module", ["dask", "distributed"])
@pytest.mark.parametrize("command", ["montecarlo", "sweep"])
def test_the_dask_engine_without_the_dask_extra_is_one_line(tmp_path, module, command):
    args = (
        ["montecarlo", "hover", "-n", "2"] if command == "montecarlo" else ["sweep", str(ROOT / "examples/sweep.toml")]
    )
    res = run_without([module], *args, "--engine", "dask", "--workers", "1", "--out", str(tmp_path / "o"))
    line = one_line(res, f"omnicopter {command}: error: --engine dask needs the {module} package")
    assert line.endswith("pip install 'omnicopter[dask]'")
    assert not (tmp_path / "o").exists()


def test_mcap_serve_and_ffmpeg_missing_are_one_line(tmp_path):
    d = tmp_path / "run"
    res = run_without(["mcap"], "run", "hover", "--no-plots", "--quiet", "--out", str(d))
    assert res.returncode == 0, res.stderr
    assert (d / "run.json").exists() and not (d / "log.mcap").exists()  # a run without the extra writes no MCAP
    one_line(
        run_without(["mcap"], "export", "mcap", str(d)), "needs the mcap package", "pip install 'omnicopter[foxglove]'"
    )
    one_line(run_without(["pymavlink"], "serve", "--duration", "1"), "pymavlink", "pip install 'omnicopter[mavlink]'")
    env = dict(os.environ, PATH=str(tmp_path / "nothing-here"))  # no ffmpeg on it
    line = one_line(run_without([], "replay", str(d), "--video", str(tmp_path / "v.mp4"), env=env), "ffmpeg")
    assert line.startswith("omnicopter replay: error: --video needs the ffmpeg program on the PATH")
    assert not (tmp_path / "v.mp4").exists()


def test_gym_and_the_training_example_name_their_extras(tmp_path):
    res = run_without(["gymnasium"], "--import", "omnicopter.gym")
    assert res.returncode == 2 and "pip install 'omnicopter[gym]'" in res.stdout, res.stdout + res.stderr
    script = str(ROOT / "examples" / "train_hover.py")
    for missing in (["stable_baselines3"], ["gymnasium"]):
        res = run_without(missing, "--script", script, "--help", cwd=tmp_path)
        one_line(res, "train_hover.py needs the", "pip install 'omnicopter[train]'")


# ---- 3. events are results ----------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def failsafe_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("failsafe") / "run"
    res = run_cli("run", "imu-failsafe", "--out", str(d))
    assert res.returncode == 0, res.stderr
    return d, res


def test_the_failsafe_touchdown_and_disarm_are_in_the_summary_and_run_json(failsafe_run):
    d, res = failsafe_run
    lines = res.stdout.splitlines()
    assert "final error" in lines[0]
    told = [line.split() for line in lines[1:4]]
    assert [(w[0], w[2]) for w in told] == [("4.10", "failsafe:"), ("6.23", "touchdown:"), ("7.15", "disarmed:")]
    assert "samples stuck" in lines[1] and "0.5 m/s" in lines[1] and lines[4].startswith("wrote ")
    assert "warning: failsafe at t = 4.10 s" in res.stderr
    events = json.loads((d / "run.json").read_text())["metadata"]["events"]
    assert [(e["event"], e.get("cause")) for e in events] == [
        ("failsafe", "imu_stuck"),
        ("touchdown", None),
        ("disarmed", "landed"),
    ]
    assert [e["t_s"] for e in events] == pytest.approx([4.1, 6.23, 7.15])
    result = SimResult.load(d)
    t = result.t
    state = result.data["flight_state"]
    assert state[np.searchsorted(t, 4.1)] == 2 and state[np.searchsorted(t, 7.15)] == 0
    assert result.data["z"][np.searchsorted(t, 6.23)] > 0 > result.data["z"][np.searchsorted(t, 6.23) - 1]


def test_the_plots_mark_the_events_and_draw_the_descent_flown(failsafe_run):
    d, _ = failsafe_run
    result = SimResult.load(d)
    figures = plots.standard_set(result)
    events = [(e["t_s"], e["event"]) for e in result.metadata["events"]]
    for stem in ("position", "attitude", "controls"):
        for ax in figures[stem].axes:
            marks = sorted(line.get_xdata()[0] for line in ax.lines if len(set(line.get_xdata())) == 1)
            assert marks == pytest.approx([t for t, _ in events]), stem
        assert {text.get_text().strip() for text in figures[stem].axes[0].texts} == {name for _, name in events}
    z_ax = figures["position"].axes[2]
    (ref,) = [line for line in z_ax.lines if "as flown" in str(line.get_label())]
    t, z_ref = np.asarray(ref.get_xdata()), np.asarray(ref.get_ydata())
    k = np.searchsorted(t, 5.0)
    z_at_failsafe = result.data["z"][np.searchsorted(t, 4.1)]
    assert z_ref[np.searchsorted(t, 3.0)] == pytest.approx(-1.0)  # the hover point until the failsafe
    assert z_ref[k] == pytest.approx(z_at_failsafe + 0.5 * (t[k] - 4.1), abs=1e-9)  # then the descent, 0.5 m/s
    assert z_ref[np.searchsorted(t, 7.0)] == 0.0  # down to the ground
    assert np.all(np.isnan(z_ref[t > 7.2]))  # disarmed: nothing flown
    (x_ref,) = [line for line in figures["position"].axes[0].lines if "as flown" in str(line.get_label())]
    assert np.all(np.isnan(np.asarray(x_ref.get_ydata())[k:]))  # no lateral position asked in the failsafe
    for fig in figures.values():
        fig.clear()


def test_the_events_are_on_an_mcap_log_channel(failsafe_run):
    pytest.importorskip("mcap")
    from mcap.reader import make_reader

    d, _ = failsafe_run
    with open(d / "log.mcap", "rb") as fh:
        got = [
            (schema.name, message.log_time, json.loads(message.data))
            for schema, _, message in make_reader(fh).iter_messages(topics=["/events"])
        ]
    assert [name for name, _, _ in got] == ["foxglove.Log"] * 3
    assert [ns for _, ns, _ in got] == [4_100_000_000, 6_230_000_000, 7_150_000_000]
    assert [m["level"] for _, _, m in got] == [3, 2, 2]  # the failsafe a warning
    assert got[0][2]["message"].startswith("failsafe: the IMU's samples stuck")


def test_arming_the_motor_stop_and_a_failure_check_are_events():
    sc = oc.load_scenario("point-to-point").replace(
        duration_s=1.0, sensors={"attitude": "imu"}, initial={"armed": False, "arm_at_s": 0.1}
    )
    (armed,) = oc.simulate("stevens2012", sc).metadata["events"]
    assert (armed["event"], armed["cause"], armed["t_s"]) == ("armed", "arm command", pytest.approx(0.1))
    landing = oc.simulate("stevens2012", "takeoff-land").metadata["events"]
    assert [e["event"] for e in landing] == ["touchdown", "motors stopped"]
    assert landing[1]["t_s"] == 14.0 and landing[1]["cause"] == "reference.disarm_at_s"
    upset = oc.load_scenario("hover").replace(initial={"euler_deg": [170.0, 0.0, 0.0]})
    r = oc.simulate("stevens2012", upset)
    f, last = r.metadata["failure"], r.metadata["events"][-1]
    assert f is not None and (last["event"], last["cause"], last["t_s"]) == ("run stopped", f["check"], f["t_s"])
    assert last["detail"].startswith(f"failure check {f['check']}: {f['variable']} = ")


def test_a_stopped_run_lists_its_failure_under_the_summary(tmp_path):
    path = tmp_path / "upset.toml"
    path.write_text(oc.load_scenario("hover").replace(initial={"euler_deg": [170.0, 0.0, 0.0]}).annotated_toml())
    res = run_cli("run", str(path), "--no-plots", "--out", str(tmp_path / "o"))
    assert res.returncode == 3
    assert re.search(r"^ +\d+\.\d\d s  run stopped: failure check ground_strike", res.stdout, re.M), res.stdout
    assert "run failed: ground_strike" in res.stderr


# ---- 9. smaller things ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("command", ["scenarios", "vehicles"])
def test_listings_align_their_columns(command, capsys):
    assert main([command]) == 0
    lines = capsys.readouterr().out.splitlines()
    names = [line.split()[0] for line in lines]
    width = max(map(len, names))
    for line, name in zip(lines, names, strict=True):
        assert line[:width].rstrip() == name and line[width : width + 2] == "  " and line[width + 2] != " "


def test_sweep_folders_and_the_best_point_by_its_values(tmp_path):
    assert sweep_folder("examples/sweep.toml") == Path("results/sweep")
    assert sweep_folder("a/mass-Sweep.toml") == Path("results/mass-Sweep")
    assert sweep_folder("grid.toml") == Path("results/sweep-grid")
    (tmp_path / "grid.toml").write_text(
        'scenario = "hover"\nruns = 2\nmetric = "final_error_m"\n'
        '[[parameter]]\nname = "scenario.controller.mode"\nvalues = ["m1", "m2"]\n'
        '[[parameter]]\nname = "vehicle.mass_kg"\nvalues = [0.95]\n'
    )
    res = run_cli("sweep", "grid.toml", "--no-plots", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert (tmp_path / "results" / "sweep-grid" / "sweep.csv").exists()
    first = res.stdout.splitlines()[0]
    assert re.search(
        r"lowest median final_error_m \S+ at scenario\.controller\.mode = m[12], vehicle\.mass_kg = 0\.95 "
        r"\(point [01]\)$",
        first,
    ), first


def test_sitl_timing_says_what_the_numbers_are_against_the_period():
    base = {
        "ticks": 2498,
        "ticks_late": 0,
        "loop_overruns": 0,
        "longest_tick_cycles": 64_004,
        "step_cycles_median": 41_459.0,
        "longest_step_cycles": 62_811,
    }
    text = " ".join(" ".join(sitl_timing_lines(base, 64_000.0)).split())
    assert "2,498, none late, no period missed" in text
    assert "longest 62,811 cycles of the 64,000-cycle period (98 %, 1,189 to spare)" in text
    assert "4 cycles of the start mark's latency" in text and "not a late tick" in text
    over = " ".join(" ".join(sitl_timing_lines(dict(base, longest_step_cycles=64_133), 64_000.0)).split())
    assert "(100.2 %), 133 cycles over it" in over and "no period was missed" in over
    late = " ".join(" ".join(sitl_timing_lines(dict(base, ticks_late=6, longest_tick_cycles=68_479), 64_000.0)).split())
    assert "6 late" in late and "4,479 over the 64,000-cycle period" in late


def test_simulate_help_lists_every_law_and_actuator_model_and_types_the_callable():
    from omnicopter.laws import LAWS
    from omnicopter.scenario import SCENARIO_SCHEMA

    doc = oc.simulate.__doc__
    for name in (*LAWS, *SCENARIO_SCHEMA["actuators"]["model"].choices):
        assert f'``"{name}"``' in doc, name
    assert "Callable[[float, omnicopter.stepping.Observation]" in doc
