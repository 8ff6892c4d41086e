"""Ctrl-C, SIGTERM and SIGHUP stop within a second with one line and exit 128 + the signal, and output folders are
written whole or not at all: an interrupted run leaves the folder as it was, a completed rerun replaces it whole."""

import importlib.util
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from command_line import run_cli

import omnicopter
from omnicopter.output_folder import MARKER, output_directory

#: omnicopter run also writes log.mcap where the [foxglove] extra (mcap) is installed, as in CI
MCAP = ["log.mcap"] if importlib.util.find_spec("mcap") else []


def _interrupt(args, after_s, signum=signal.SIGINT):
    p = subprocess.Popen(
        [sys.executable, "-m", "omnicopter.cli", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    time.sleep(after_s)
    if p.poll() is not None:
        pytest.fail(f"finished before the interrupt: {p.communicate()}")
    t0 = time.perf_counter()
    p.send_signal(signum)
    out, err = p.communicate(timeout=30)
    return p.returncode, time.perf_counter() - t0, err


def _long_hover(folder):
    """A hover of 20,000 s (hours to fly) on a vehicle whose pack lasts that long (the stock 2.7 Ah one would empty
    in minutes and end the run): the scenario's path and the ``--vehicle`` arguments, both in ``folder``."""
    text = omnicopter.scenario.builtin_scenario_text("hover").replace("duration_s = 20.0", "duration_s = 20000.0")
    path = folder / "long.toml"
    path.write_text(text)
    vehicle = (Path(omnicopter.__file__).parent / "vehicles" / "stevens2012.toml").read_text()
    big = folder / "long-battery.toml"
    big.write_text(vehicle.replace("capacity_mah = 2700.0", "capacity_mah = 1000000.0"))
    return [str(path), "--vehicle", str(big)]


@pytest.mark.parametrize("kind", ["many runs", "one long block"])
def test_ctrl_c_stops_a_batch_within_a_second_and_leaves_the_folder_as_it_was(tmp_path, kind):
    scenarios = tmp_path / "scenarios"
    scenarios.mkdir()
    if kind == "many runs":
        args = ["montecarlo", "point-to-point", "-n", "50000", "--no-plots"]
    else:  # a block of eight runs of 20,000 s: stopped inside the block
        args = ["montecarlo", *_long_hover(scenarios), "-n", "8", "--threads", "1", "--no-plots"]
    out = tmp_path / "out"
    with output_directory(out, "montecarlo") as d:  # an earlier output
        (d / "earlier-result.txt").write_text("kept")
    rc, took, err = _interrupt([*args, "--out", str(out)], after_s=2.5)
    assert rc == 130 and took < 1.0, (rc, took, err)
    lines = [line for line in err.replace("\r", "\n").splitlines() if line.strip() and "%" not in line]
    assert len(lines) == 1 and "interrupted" in lines[0] and "Traceback" not in err
    assert sorted(p.name for p in out.iterdir()) == [MARKER, "earlier-result.txt"]
    assert (out / "earlier-result.txt").read_text() == "kept"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "scenarios"]  # no partial folder left behind


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP])
def test_sigterm_and_sighup_end_a_run_as_ctrl_c_does(tmp_path, signum):
    out = tmp_path / "o"
    with output_directory(out, "run") as d:  # an earlier output
        (d / "run.json").write_text("{}")
    rc, took, err = _interrupt(["run", *_long_hover(tmp_path), "--no-plots", "--out", str(out)], 2.5, signum)
    assert rc == 128 + signum and took < 1.0, (rc, took, err)
    assert err.count("\n") == 1 and signal.Signals(signum).name in err and "Traceback" not in err, err
    assert sorted(p.name for p in out.iterdir()) == [MARKER, "run.json"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["long-battery.toml", "long.toml", "o"]  # no partial left


def test_ctrl_c_stops_a_long_single_run(tmp_path):
    rc, took, err = _interrupt(["run", *_long_hover(tmp_path), "--no-plots", "--out", str(tmp_path / "o")], 2.5)
    assert rc == 130 and took < 1.0 and not (tmp_path / "o").exists(), (rc, took, err)


def test_a_completed_rerun_replaces_the_folder_whole(tmp_path):
    out = tmp_path / "out"
    with output_directory(out, "run") as d:  # an earlier output, with a plot this run will not write
        (d / "position.png").write_text("from an earlier run")
    res = run_cli("run", "hover", "--no-plots", "--quiet", "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert sorted(p.name for p in out.iterdir()) == sorted(["log.csv", "log.parquet", "run.json", MARKER] + MCAP)
    assert [p.name for p in tmp_path.iterdir()] == ["out"]
