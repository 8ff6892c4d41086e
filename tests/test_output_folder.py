"""Output folders never destroy what is not a run's own: a folder is replaced only when it is an omnicopter output
(empty, or marked and holding nothing the marker does not list); files, links, the current folder, roots and
folders holding a user's files or the command's inputs are refused with exit 2 and left as they were; temporary
siblings have short names, follow the umask, and a killed process's leftovers go with the next write."""

import json
import os
import signal
import subprocess
import sys
import textwrap

import pytest
from command_line import run_cli

from omnicopter.output_folder import (
    MARKER,
    OutputFolderError,
    check_output_target,
    output_directory,
    remove_leftovers,
)

#: The commands that write a folder, each with arguments that make it quick; the refusal comes before any work.
COMMANDS = {
    "run": ["run", "hover", "--no-plots", "--quiet"],
    "montecarlo": ["montecarlo", "hover", "-n", "2", "--no-plots", "--quiet"],
    "reproduce": ["reproduce", "--roa-runs", "1"],
    "sitl": ["sitl", "--duration", "0.1"],
}


def _refused(res, *fragments):
    assert res.returncode == 2, (res.returncode, res.stderr)
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in res.stderr, res.stderr
    for f in fragments:
        assert f in lines[0], lines[0]


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_a_folder_holding_a_users_file_is_refused_and_kept(tmp_path, command):
    d = tmp_path / "d"
    d.mkdir()
    (d / "thesis.txt").write_text("years of work")
    res = run_cli(*COMMANDS[command], "--out", str(d))
    _refused(res, str(d), "thesis.txt")
    assert sorted(os.listdir(d)) == ["thesis.txt"] and (d / "thesis.txt").read_text() == "years of work"
    assert sorted(os.listdir(tmp_path)) == ["d"]


def test_a_sweep_into_a_users_folder_is_refused(tmp_path):
    d = tmp_path / "d"
    d.mkdir()
    (d / "notes.md").write_text("x")
    sweep = tmp_path / "s.toml"
    sweep.write_text(
        'scenario = "hover"\nruns = 2\ndesign = "grid"\n[[parameter]]\nname = "scenario.controller.mode"\n'
        'values = ["m1"]\n'
    )
    res = run_cli("sweep", str(sweep), "--out", str(d), "--no-plots", "--quiet")
    _refused(res, "notes.md")
    assert os.listdir(d) == ["notes.md"]


def test_a_regular_file_is_never_replaced(tmp_path):
    f = tmp_path / "result"
    f.write_text("a file")
    _refused(run_cli(*COMMANDS["run"], "--out", str(f)), "is a file")
    assert f.read_text() == "a file"


def test_the_folder_holding_the_inputs_is_refused(tmp_path):
    scenario = tmp_path / "inputs" / "my.toml"
    scenario.parent.mkdir()
    scenario.write_text(run_cli("scenarios", "show", "hover").stdout)
    # even when the folder looks like an output (marked), the scenario file inside it is not replaced
    (scenario.parent / MARKER).write_text(json.dumps({"tool": "omnicopter", "entries": ["my.toml"]}))
    res = run_cli("run", str(scenario), "--no-plots", "--out", str(scenario.parent))
    _refused(res, "my.toml", "reads")
    assert scenario.exists()


@pytest.mark.parametrize("target", [".", "..", "/", "", " ", "./", "a/.."])
def test_degenerate_targets_are_refused_leaving_nothing(tmp_path, target):
    work = tmp_path / "work"
    (work / "a").mkdir(parents=True)
    (work / "keep.txt").write_text("x")
    res = run_cli(*COMMANDS["run"], "--out", target, cwd=work)
    _refused(res, "--out")
    assert sorted(os.listdir(work)) == ["a", "keep.txt"]
    assert sorted(os.listdir(tmp_path)) == ["work"]
    assert not [p for p in os.listdir("/") if p.startswith(".oc-")]


def test_the_current_folder_and_those_above_it_are_refused(tmp_path):
    inner = tmp_path / "x" / "y"
    inner.mkdir(parents=True)
    for target in (str(inner), str(tmp_path / "x")):
        with pytest.raises(OutputFolderError, match="holds it"):
            cwd = os.getcwd()
            os.chdir(inner)
            try:
                check_output_target(target)
            finally:
                os.chdir(cwd)


def test_a_symbolic_link_is_refused(tmp_path):
    real = tmp_path / "real"
    real.mkdir()
    (tmp_path / "link").symlink_to(real)
    with pytest.raises(OutputFolderError, match="symbolic link"):
        check_output_target(tmp_path / "link")


def test_an_output_is_replaced_but_not_a_file_added_to_it_since(tmp_path):
    out = tmp_path / "o"
    assert run_cli(*COMMANDS["run"], "--out", str(out)).returncode == 0
    marker = json.loads((out / MARKER).read_text())
    assert marker["tool"] == "omnicopter" and marker["command"] == "run"
    assert sorted(marker["entries"]) == sorted(n for n in os.listdir(out) if n != MARKER)
    assert run_cli(*COMMANDS["run"], "--seed", "1", "--out", str(out)).returncode == 0  # ours: replaced
    (out / "my-analysis.ipynb").write_text("{}")
    _refused(run_cli(*COMMANDS["run"], "--out", str(out)), "my-analysis.ipynb")
    assert (out / "my-analysis.ipynb").exists()


def test_an_empty_folder_is_used(tmp_path):
    out = tmp_path / "empty"
    out.mkdir()
    assert run_cli(*COMMANDS["run"], "--out", str(out)).returncode == 0
    assert (out / "run.json").exists()


def test_a_name_as_long_as_the_file_system_allows_works(tmp_path):
    out = tmp_path / ("n" * 250)
    res = run_cli(*COMMANDS["run"], "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert (out / "run.json").exists()
    assert run_cli(*COMMANDS["run"], "--out", str(out)).returncode == 0  # and replaced again


@pytest.mark.parametrize("umask", [0o022, 0o077, 0o002])
def test_output_folders_follow_the_umask(tmp_path, umask):
    out = tmp_path / "o"
    code = f"import os, sys; os.umask({umask}); from omnicopter.cli import main; sys.exit(main(sys.argv[1:]))"
    res = subprocess.run(
        [sys.executable, "-c", code, *COMMANDS["run"], "--out", str(out)], capture_output=True, text=True
    )
    assert res.returncode == 0, res.stderr
    assert (out.stat().st_mode & 0o777) == 0o777 & ~umask


def test_a_killed_writers_leftover_goes_with_the_next_write_to_the_same_target(tmp_path):
    out = tmp_path / "o"
    # a writer killed by SIGKILL in the middle of writing: no clean-up runs
    code = textwrap.dedent(
        f"""
        import os, signal
        from omnicopter.output_folder import output_directory
        with output_directory({str(out)!r}, "run") as d:
            (d / "log.csv").write_bytes(b"x" * 100000)
            os.kill(os.getpid(), signal.SIGKILL)
        """
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.returncode == -signal.SIGKILL
    left = [p for p in os.listdir(tmp_path) if p.startswith(".oc-partial-")]
    assert len(left) == 1
    # a sibling of another target, and one of a live writer, stay
    other = tmp_path / "other"
    with output_directory(other, "run"):
        pass
    live = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        live_left = tmp_path / (left[0][:-8] + "00000000")
        live_left.mkdir()
        (live_left / ".omnicopter-partial").write_text(f"{live.pid}\n")
        assert run_cli(*COMMANDS["run"], "--out", str(out)).returncode == 0
        assert sorted(os.listdir(tmp_path)) == sorted(["o", "other", live_left.name])
    finally:
        live.kill()
        live.wait()
    assert remove_leftovers(out) == [live_left]


def test_an_error_inside_leaves_the_old_folder_and_no_sibling(tmp_path):
    out = tmp_path / "o"
    with output_directory(out, "run") as d:
        (d / "a").write_text("first")
    with pytest.raises(RuntimeError):
        with output_directory(out, "run") as d:
            (d / "a").write_text("second")
            raise RuntimeError("stop")
    assert (out / "a").read_text() == "first"
    assert sorted(os.listdir(tmp_path)) == ["o"]
