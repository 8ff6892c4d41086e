"""Memory bounded for every accepted input: what would not fit is refused up front, before allocating, with the
estimate and the option that reduces it (exit 2, one line), instead of a MemoryError traceback."""

import os
import time

import pytest
from command_line import run_cli

import omnicopter as oc
from omnicopter import memory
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
    assert 0 < memory.memory_budget() < 2**50
    monkeypatch.setattr(memory, "MEMORY_SHARE", 1e-9)  # a machine with almost nothing to spare
    with pytest.raises(MemoryBudgetError, match="would need"):
        oc.simulate("stevens2012", "hover")
    with pytest.raises(MemoryBudgetError, match="runs"):
        simulate_batch("stevens2012", "hover", n=100)


def _cgroup(tmp_path, lines, files):
    tmp_path.mkdir(parents=True, exist_ok=True)
    (tmp_path / "self").write_text("\n".join(lines) + "\n")
    for rel, text in files.items():
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text(text)
    return memory.cgroup_headroom(tmp_path, tmp_path / "self")


def test_the_budget_reads_the_control_groups_limit_v2_and_v1(tmp_path):
    v2 = {"job/memory.max": "1000000000\n", "job/memory.current": "300000000\n"}
    assert _cgroup(tmp_path / "a", ["0::/job"], v2) == 700_000_000
    assert _cgroup(tmp_path / "b", ["0::/job"], {"job/memory.max": "max\n", "job/memory.current": "5"}) == float("inf")
    v1 = {"memory/j/memory.limit_in_bytes": "2000\n", "memory/j/memory.usage_in_bytes": "500\n"}
    assert _cgroup(tmp_path / "c", ["4:memory:/j", "3:cpuset:/"], v1) == 1500
    # v1 writes "no limit" as a number near 2**63
    v1_free = {"memory/j/memory.limit_in_bytes": str(2**63 - 4096), "memory/j/memory.usage_in_bytes": "500"}
    assert _cgroup(tmp_path / "d", ["4:memory:/j"], v1_free) == float("inf")
    assert memory.cgroup_headroom(tmp_path / "none", tmp_path / "no-such-file") == float("inf")


def test_the_budget_is_the_least_of_the_machine_the_address_space_and_the_cgroup(monkeypatch):
    monkeypatch.setattr(memory, "available_bytes", lambda: 8e9)
    monkeypatch.setattr(memory, "address_space_headroom", lambda: 3e9)
    monkeypatch.setattr(memory, "cgroup_headroom", lambda: 5e9)
    assert memory.memory_budget() == memory.MEMORY_SHARE * 3e9
    monkeypatch.setattr(memory, "cgroup_headroom", lambda: 1e9)
    assert memory.memory_budget() == memory.MEMORY_SHARE * 1e9


@pytest.mark.skipif(
    "libasan" in os.environ.get("LD_PRELOAD", ""),
    reason="AddressSanitizer maps terabytes of shadow memory: no process under it runs with RLIMIT_AS capped",
)
def test_a_montecarlo_under_ulimit_v_is_refused_in_one_line(tmp_path):
    """``ulimit -v`` caps the address space: the budget is what it leaves, not the machine's free memory."""
    import subprocess
    import sys

    text = oc.scenario.builtin_scenario_text("hover").replace("duration_s = 20.0", "duration_s = 100.0")
    (tmp_path / "long.toml").write_text(text)
    code = (
        "import resource, sys; resource.setrlimit(resource.RLIMIT_AS, (1_500_000_000, resource.RLIM_INFINITY)); "
        "from omnicopter.cli import main; sys.exit(main(sys.argv[1:]))"
    )
    res = subprocess.run(
        [sys.executable, "-c", code, "montecarlo", "long.toml", "-n", "200", "--out", "mc"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert res.returncode == 2, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr, res.stderr
    assert "GiB of memory" in res.stderr and not (tmp_path / "mc").exists()


def test_a_reference_sampled_beyond_the_budget_is_refused_up_front(tmp_path):
    """10^5 s at a 10^5 Hz position loop: 10^10 reference rows, refused before any is made."""
    (tmp_path / "big.toml").write_text(
        'name = "big"\nduration_s = 100000.0\n[reference]\nkind = "waypoints"\n'
        "waypoints = [[0.0, 0.0, 0.0, -1.0, 0.0]]\n[rates]\nphysics_hz = 1000000.0\nattitude_hz = 100000.0\n"
        "position_hz = 100000.0\nlog_hz = 1.0\n"
    )
    res, took = _cli("run", "big.toml", "--no-plots", "--out", "o", cwd=tmp_path)
    assert res.returncode == 2 and "reference sampled at 10,000,000,001 position ticks" in res.stderr, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and not (tmp_path / "o").exists()


def test_a_wind_series_beyond_the_budget_is_refused():
    from omnicopter import wind

    with pytest.raises(MemoryBudgetError, match="wind series"):
        wind.series(oc.load_scenario("hover-wind"), 10**12, 5.0)
    with pytest.raises(ValueError, match="n must be an integer"):
        wind.series(oc.load_scenario("hover-wind"), -1, 5.0)
    assert wind.series(oc.load_scenario("hover-wind"), 4, 5.0).shape == (4, 3)
