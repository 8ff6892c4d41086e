"""Memory bounded for every accepted input: what would not fit is refused up front, before allocating, with the
estimate and the option that reduces it (exit 2, one line), instead of a MemoryError traceback."""

import time

import pytest
from command_line import run_cli

import omnicopter as oc
from omnicopter import results
from omnicopter.batch import simulate_batch
from omnicopter.errors import MemoryBudgetError


def _cli(*args, cwd):
    t0 = time.perf_counter()
    res = run_cli(*args, cwd=cwd)
    return res, time.perf_counter() - t0


def test_a_run_too_long_to_log_is_refused_up_front(tmp_path):
    text = oc.scenario.builtin_scenario_text("hover").replace("duration_s = 20.0", "duration_s = 100000.0")
    (tmp_path / "long.toml").write_text(text + "\n[rates]\nlog_hz = 1000.0\n")
    res, took = _cli("run", "long.toml", "--out", "o", cwd=tmp_path)
    # refused before it runs (flown, it would take hours): the bound is the command's start-up, which under the
    # sanitizers on a busy two-core machine took 12.4 s once (10 was the bound until then)
    assert res.returncode == 2 and took < 30, res.stderr
    line = res.stderr.strip()
    assert "\n" not in line and "GiB" in line and "lower rates.log_hz or duration_s" in line and "Traceback" not in line
    assert not (tmp_path / "o").exists()


def test_a_billion_runs_are_refused_up_front(tmp_path):
    res, took = _cli("montecarlo", "hover", "-n", "1000000000", "--out", "mc", cwd=tmp_path)
    # refused before it runs (flown, it would take hours): the bound is the command's start-up, which under the
    # sanitizers on a busy two-core machine took 12.4 s once (10 was the bound until then)
    assert res.returncode == 2 and took < 30, res.stderr
    assert "1,000,000,000 runs" in res.stderr and "fly fewer runs per call" in res.stderr
    assert not (tmp_path / "mc").exists()


def test_the_budget_is_the_machines(monkeypatch):
    assert 0 < results.memory_budget() < 2**50
    monkeypatch.setattr(results, "MEMORY_SHARE", 1e-9)  # a machine with almost nothing to spare
    with pytest.raises(MemoryBudgetError, match="would need"):
        oc.simulate("stevens2012", "hover")
    with pytest.raises(MemoryBudgetError, match="runs"):
        simulate_batch("stevens2012", "hover", n=100)
