"""Run folders are self-contained and their readers trust nothing they read: ``omnicopter replay`` and ``omnicopter
export mcap`` work from what the folder holds (the vehicle's parameters recorded in run.json or summary.json, never
a path named there), and a damaged, truncated or crafted file is refused with one line naming it (exit 2)."""

import importlib.util
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from command_line import run_cli

import omnicopter as oc
from omnicopter.errors import InputFileError
from omnicopter.results import SimResult, load_runs, load_summary

HAS_MCAP = importlib.util.find_spec("mcap") is not None
#: The readers of a run folder a user meets on the command line.
READERS = [("replay",)] + ([("export", "mcap")] if HAS_MCAP else [])


def _vehicle_file(tmp_path, name="moved.toml"):
    """A vehicle file the run is flown with, to be deleted afterwards (the built-in's text, renamed)."""
    res = run_cli("vehicles", "show", "stevens2012")
    assert res.returncode == 0, res.stderr
    path = tmp_path / name
    path.write_text(res.stdout.replace('name = "stevens2012"', 'name = "moved"'))
    return path


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory):
    """A hover run flown with a vehicle file that no longer exists."""
    d = tmp_path_factory.mktemp("readers")
    vehicle = _vehicle_file(d)
    out = d / "run"
    res = run_cli("run", "hover", "--no-plots", "--quiet", "--vehicle", str(vehicle), "--out", str(out))
    assert res.returncode == 0, res.stderr
    vehicle.unlink()
    return out


@pytest.fixture(scope="module")
def mc_folder(tmp_path_factory):
    """A small Monte Carlo (with paths.parquet for the replay page) flown with a vehicle file since deleted."""
    d = tmp_path_factory.mktemp("readers-mc")
    vehicle = _vehicle_file(d)
    out = d / "mc"
    res = run_cli("montecarlo", "hover", "-n", "3", "--quiet", "--vehicle", str(vehicle), "--out", str(out))
    assert res.returncode == 0, res.stderr
    vehicle.unlink()
    return out


def _copy(folder, tmp_path):
    d = tmp_path / folder.name
    shutil.copytree(folder, d)
    return d


def _edit_json(path, edit):
    doc = json.loads(path.read_text())
    edit(doc)
    path.write_text(json.dumps(doc))


def _edit_parquet(path, edit):
    path.write_bytes(_parquet_bytes(edit(pq.read_table(path))))


def _parquet_bytes(table) -> bytes:
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    return sink.getvalue().to_pybytes()


def _set_column(table, name, values, type=None):
    return table.set_column(table.column_names.index(name), name, pa.array(values, type))


def _refused_in_one_line(res, *fragments):
    """Exit 2, one line on stderr naming what it should, no traceback, never the empty ``error: : None``."""
    lines = res.stderr.strip().splitlines()
    assert res.returncode == 2, res.stderr
    assert len(lines) == 1 and "Traceback" not in res.stderr, res.stderr
    assert ": None" not in lines[0] and "error: :" not in lines[0], lines[0]
    for fragment in fragments:
        assert fragment in lines[0], lines[0]


def _cli_with_open_stdin(*args, timeout=120):
    """The command line with a standard input that stays open (a read of /dev/stdin would wait for ever)."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "omnicopter.cli", *args],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        pytest.fail(f"{' '.join(args)} did not end in {timeout} s: it read what run.json named")
    out, err = proc.stdout.read(), proc.stderr.read()
    proc.stdin.close()
    proc.stdout.close()
    proc.stderr.close()
    return subprocess.CompletedProcess(proc.args, proc.returncode, out, err)


# ---- the folder keeps what its readers need --------------------------------------------------------------------
def test_replay_and_export_work_after_the_vehicle_file_is_gone(run_folder, tmp_path):
    d = _copy(run_folder, tmp_path)
    meta = json.loads((d / "run.json").read_text())["metadata"]
    assert meta["vehicle"] == "moved" and meta["vehicle_file"].endswith("moved.toml")
    assert not os.path.exists(meta["vehicle_file"])
    for reader in READERS:
        res = run_cli(*reader, str(d), "--quiet")
        assert res.returncode == 0, res.stderr
    assert (d / "replay.html").stat().st_size > 100_000
    if HAS_MCAP:
        assert (d / "log.mcap").stat().st_size > 10_000


def test_the_vehicle_read_back_is_the_one_flown(run_folder):
    vehicle = SimResult.load(run_folder).vehicle()
    assert vehicle.name == "moved"
    assert vehicle == oc.load_vehicle("stevens2012").replace(name="moved")  # every parameter, none reloaded


def test_a_monte_carlo_folder_replays_after_the_vehicle_file_is_gone(mc_folder, tmp_path):
    d = _copy(mc_folder, tmp_path)
    res = run_cli("replay", str(d), "--quiet")
    assert res.returncode == 0, res.stderr
    html = (d / "replay.html").read_text()
    data = json.loads(html.split("const DATA = ", 1)[1].split(";</script>", 1)[0])
    assert data["kind"] == "envelope" and len(data["paths"]) == 3
    assert data["vehicle"]["arm_m"] == oc.load_vehicle("stevens2012").arm_length_m


def test_a_folder_from_before_the_parameters_were_recorded_replays_if_its_vehicle_is_built_in(tmp_path):
    out = tmp_path / "run"
    assert run_cli("run", "hover", "--no-plots", "--quiet", "--out", str(out)).returncode == 0
    _edit_json(out / "run.json", lambda doc: doc["metadata"].pop("vehicle_params"))
    assert SimResult.load(out).vehicle() == oc.load_vehicle("stevens2012")
    res = run_cli("replay", str(out), "--quiet")
    assert res.returncode == 0, res.stderr


# ---- paths from run.json are never opened ---------------------------------------------------------------------
@pytest.mark.parametrize("device", ["/dev/zero", "/dev/stdin"])
def test_a_path_named_in_run_json_is_never_opened(run_folder, tmp_path, device):
    d = _copy(run_folder, tmp_path)
    _edit_json(d / "run.json", lambda doc: doc["metadata"].update(vehicle_file=device, scenario_file=device))
    for reader in READERS:
        res = _cli_with_open_stdin(*reader, str(d), "--quiet")
        assert res.returncode == 0, res.stderr
    # without the recorded parameters the vehicle is missing, not read from the path
    _edit_json(d / "run.json", lambda doc: doc["metadata"].pop("vehicle_params"))
    for reader in READERS:
        _refused_in_one_line(_cli_with_open_stdin(*reader, str(d)), "run.json", "metadata.vehicle_params", "missing")


def test_a_path_named_in_summary_json_is_never_opened(mc_folder, tmp_path):
    d = _copy(mc_folder, tmp_path)
    _edit_json(d / "summary.json", lambda doc: doc["metadata"].update(vehicle_file="/dev/stdin"))
    res = _cli_with_open_stdin("replay", str(d), "--quiet")
    assert res.returncode == 0, res.stderr
    _edit_json(d / "summary.json", lambda doc: doc["metadata"].pop("vehicle_params"))
    _refused_in_one_line(_cli_with_open_stdin("replay", str(d)), "summary.json", "metadata.vehicle_params")


def test_a_device_or_pipe_in_place_of_a_file_is_refused_unread(run_folder, tmp_path):
    d = _copy(run_folder, tmp_path)
    (d / "log.parquet").unlink()
    os.mkfifo(d / "log.parquet")  # opening it to read would wait for a writer
    for reader in READERS:
        _refused_in_one_line(_cli_with_open_stdin(*reader, str(d)), "log.parquet", "not a file")
    (d / "run.json").unlink()
    (d / "run.json").symlink_to("/dev/zero")  # reading it would never end
    for reader in READERS:
        _refused_in_one_line(_cli_with_open_stdin(*reader, str(d)), "run.json", "not a file")


# ---- damaged files: one line naming the file and the problem --------------------------------------------------
def _truncate(path):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def _scribble(path):
    data = bytearray(path.read_bytes())
    n = len(data)
    data[n - 400 : n - 300] = b"\x07" * 100  # inside the footer
    path.write_bytes(bytes(data))


def _csv_only(d):
    (d / "log.parquet").unlink()
    return d / "log.csv"


def _csv_header_only(path):
    path.write_text(path.read_text().splitlines()[0] + "\n")


def _csv_cell(d, line, column, text):
    path = _csv_only(d)
    lines = path.read_text().splitlines()
    cells = lines[line - 1].split(",")
    cells[lines[0].split(",").index(column)] = text
    lines[line - 1] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")


def _nan_at(table, name, row):
    values = table.column(name).to_pylist()
    values[row] = float("nan")
    return _set_column(table, name, values, table.schema.field(name).type)


DAMAGE = {
    "truncated parquet": (lambda d: _truncate(d / "log.parquet"), ("log.parquet", "not a readable Parquet file")),
    "corrupt parquet": (lambda d: _scribble(d / "log.parquet"), ("log.parquet", "not a readable Parquet file")),
    "empty parquet": (lambda d: (d / "log.parquet").write_bytes(b""), ("log.parquet", "not a readable Parquet")),
    "0-row parquet": (lambda d: _edit_parquet(d / "log.parquet", lambda t: t.slice(0, 0)), ("log.parquet", "no rows")),
    "strings in a column": (
        lambda d: _edit_parquet(d / "log.parquet", lambda t: _set_column(t, "x", [str(v) for v in t.column("x")])),
        ("log.parquet", "x:", "not numbers"),
    ),
    "NaN where a value is needed": (
        lambda d: _edit_parquet(d / "log.parquet", lambda t: _nan_at(t, "z", 7)),
        ("log.parquet", "z:", "row 8", "NaN"),
    ),
    "NaN in the time": (
        lambda d: _edit_parquet(d / "log.parquet", lambda t: _nan_at(t, "t", 3)),
        ("log.parquet", "t:", "row 4", "NaN"),
    ),
    "a missing column": (
        lambda d: _edit_parquet(d / "log.parquet", lambda t: t.drop_columns(["qw"])),
        ("log.parquet", "lacks the column qw"),
    ),
    "empty cells": (
        lambda d: _edit_parquet(d / "log.parquet", lambda t: _set_column(t, "y", [None] * t.num_rows, pa.float64())),
        ("log.parquet", "y:", "empty cells"),
    ),
    "fractions in an integer column": (
        lambda d: _edit_parquet(d / "log.parquet", lambda t: _set_column(t, "pwm1", [1500.5] * t.num_rows)),
        ("log.parquet", "pwm1:", "not a whole number"),
    ),
    "time going back": (
        lambda d: _edit_parquet(d / "log.parquet", lambda t: _set_column(t, "t", t.column("t").to_pylist()[::-1])),
        ("log.parquet", "t:", "does not increase"),
    ),
    "truncated csv": (lambda d: _truncate(_csv_only(d)), ("log.csv", "cells, the header names")),
    "0-row csv": (lambda d: _csv_header_only(_csv_only(d)), ("log.csv", "no rows")),
    "a word in a csv cell": (lambda d: _csv_cell(d, 4, "x", "abc"), ("log.csv", "line 4, column x", "not a number")),
    "NaN in a csv cell": (lambda d: _csv_cell(d, 4, "x", "nan"), ("log.csv", "x:", "row 3", "NaN")),
    "no log at all": (
        lambda d: ((d / "log.parquet").unlink(), (d / "log.csv").unlink()),
        ("log.parquet", "file not found"),
    ),
    "truncated run.json": (lambda d: _truncate(d / "run.json"), ("run.json", "not valid JSON")),
    "run.json not an object": (lambda d: (d / "run.json").write_text("[1, 2]\n"), ("run.json", "JSON object expected")),
    "run.json not UTF-8": (lambda d: (d / "run.json").write_bytes(b"\xff\xfe{}"), ("run.json", "not UTF-8")),
    "run.json without metadata": (
        lambda d: _edit_json(d / "run.json", lambda doc: doc.pop("metadata")),
        ("run.json", "metadata: missing"),
    ),
    "a metric that is text": (
        lambda d: _edit_json(d / "run.json", lambda doc: doc["metrics"].update(final_error_m="small")),
        ("run.json", "metrics.final_error_m", "expected a number"),
    ),
    "an unknown precision": (
        lambda d: _edit_json(d / "run.json", lambda doc: doc["metadata"].update(flight_code_precision="float16")),
        ("run.json", "metadata.flight_code_precision"),
    ),
    "a vehicle that cannot be": (
        lambda d: _edit_json(d / "run.json", lambda doc: doc["metadata"]["vehicle_params"]["body"].update(mass_kg=-1)),
        ("run.json", "metadata.vehicle_params.body.mass_kg", "out of range"),
    ),
    "vehicle parameters that are not a table": (
        lambda d: _edit_json(d / "run.json", lambda doc: doc["metadata"].update(vehicle_params=[1, 2])),
        ("run.json", "metadata.vehicle_params", "expected a table"),
    ),
}


@pytest.mark.parametrize("damage", list(DAMAGE))
def test_a_damaged_run_folder_is_refused_in_one_line_naming_the_file(run_folder, tmp_path, damage):
    d = _copy(run_folder, tmp_path)
    spoil, fragments = DAMAGE[damage]
    spoil(d)
    for reader in READERS:
        _refused_in_one_line(run_cli(*reader, str(d)), str(d), *fragments)
    with pytest.raises(InputFileError):  # the same check for a program that reads the folder
        r = SimResult.load(d)
        r.vehicle()
        r.require_finite(r.data)


def test_export_refuses_times_an_mcap_file_cannot_stamp(run_folder, tmp_path):
    pytest.importorskip("mcap")
    d = _copy(run_folder, tmp_path)
    _edit_parquet(d / "log.parquet", lambda t: _set_column(t, "t", [v - 1.0 for v in t.column("t").to_pylist()]))
    _refused_in_one_line(run_cli("export", "mcap", str(d)), "log.parquet", "t:", "runs from -1")


MC_DAMAGE = {
    "truncated summary.json": (lambda d: _truncate(d / "summary.json"), ("summary.json", "not valid JSON")),
    "a run count that is text": (
        lambda d: _edit_json(d / "summary.json", lambda doc: doc.update(n="three")),
        ("summary.json", "n:", "positive whole number"),
    ),
    "statistics that are not numbers": (
        lambda d: _edit_json(d / "summary.json", lambda doc: doc["metrics"]["final_error_m"].update(p50="x")),
        ("summary.json", "metrics.final_error_m.p50", "expected a number"),
    ),
    "truncated paths.parquet": (lambda d: _truncate(d / "paths.parquet"), ("paths.parquet", "not a readable Parquet")),
    "0-row paths.parquet": (
        lambda d: _edit_parquet(d / "paths.parquet", lambda t: t.slice(0, 0)),
        ("paths.parquet", "no rows"),
    ),
    "strings in a path column": (
        lambda d: _edit_parquet(d / "paths.parquet", lambda t: _set_column(t, "z", [str(v) for v in t.column("z")])),
        ("paths.parquet", "z:", "not numbers"),
    ),
    "NaN in a path": (
        lambda d: _edit_parquet(d / "paths.parquet", lambda t: _nan_at(t, "x", 5)),
        ("paths.parquet", "x:", "row 6", "NaN"),
    ),
    "runs of different lengths": (
        lambda d: _edit_parquet(d / "paths.parquet", lambda t: t.slice(0, t.num_rows - 1)),
        ("paths.parquet", "different numbers of rows"),
    ),
    "a missing path column": (
        lambda d: _edit_parquet(d / "paths.parquet", lambda t: t.drop_columns(["gamma"])),
        ("paths.parquet", "lacks the column gamma"),
    ),
    "not a quaternion": (
        lambda d: _edit_parquet(d / "paths.parquet", lambda t: _set_column(t, "qw", [3.0] * t.num_rows, pa.float32())),
        ("paths.parquet", "not a unit quaternion"),
    ),
}


@pytest.mark.parametrize("damage", list(MC_DAMAGE))
def test_a_damaged_monte_carlo_folder_is_refused_in_one_line_naming_the_file(mc_folder, tmp_path, damage):
    d = _copy(mc_folder, tmp_path)
    spoil, fragments = MC_DAMAGE[damage]
    spoil(d)
    _refused_in_one_line(run_cli("replay", str(d)), str(d), *fragments)


# ---- what is read back is what was written --------------------------------------------------------------------
def _same_numbers(a: dict, b: dict) -> bool:
    """Equal keys and values, NaN equal to NaN."""
    return a.keys() == b.keys() and all(
        (isinstance(a[k], float) and isinstance(b[k], float) and math.isnan(a[k]) and math.isnan(b[k])) or a[k] == b[k]
        for k in a
    )


def test_the_monte_carlo_readers_give_back_what_was_written(mc_folder):
    runs = load_runs(mc_folder)
    table = pq.read_table(mc_folder / "runs.parquet").to_pydict()
    assert set(runs) == set(table)
    for name, values in table.items():
        if name == "failure":
            assert list(runs[name]) == values
        else:
            np.testing.assert_array_equal(runs[name], values, err_msg=name)
    summary = load_summary(mc_folder)
    written = json.loads((mc_folder / "summary.json").read_text())
    assert summary["n"] == 3 and summary["metadata"] == written["metadata"]
    assert summary["metadata"]["vehicle_params"]["name"] == "moved"
    for name, stats in written["metrics"].items():
        if stats is None:  # no run gave a value: no statistics, as written
            assert summary["metrics"][name] is None
        else:
            assert _same_numbers(summary["metrics"][name], {k: math.nan if v is None else v for k, v in stats.items()})


def test_a_null_in_the_statistics_is_read_back_as_nan(mc_folder, tmp_path):
    d = _copy(mc_folder, tmp_path)
    _edit_json(d / "summary.json", lambda doc: doc["metrics"]["final_error_m"].update(std=None))
    assert math.isnan(load_summary(d)["metrics"]["final_error_m"]["std"])


@pytest.mark.parametrize(
    "spoil, fragment",
    [
        (_truncate, "not a readable Parquet file"),
        (lambda p: _edit_parquet(p, lambda t: t.drop_columns(["final_error_m"])), "lacks the column final_error_m"),
        (lambda p: _edit_parquet(p, lambda t: _set_column(t, "seed", [0.5] * t.num_rows)), "seed: row 1"),
        (lambda p: _edit_parquet(p, lambda t: _set_column(t, "failure", [1] * t.num_rows)), "failure:"),
        (lambda p: _edit_parquet(p, lambda t: t.slice(0, 0)), "no rows"),
    ],
    ids=["truncated", "missing column", "fractional seed", "failure not text", "no rows"],
)
def test_a_damaged_runs_table_is_refused_naming_it(mc_folder, tmp_path, spoil, fragment):
    d = _copy(mc_folder, tmp_path)
    spoil(d / "runs.parquet")
    with pytest.raises(InputFileError, match="runs.parquet") as err:
        load_runs(d)
    assert fragment in str(err.value) and "\n" not in str(err.value)
