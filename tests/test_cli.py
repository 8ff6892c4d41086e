"""The command line: every command, and bad input exiting 2 with one line and no files written."""

import importlib.util
import json
import os

import pytest
from command_line import run_cli

from omnicopter.cli import main
from omnicopter.output_folder import MARKER
from omnicopter.scenario import builtin_scenario_text

#: omnicopter run also writes log.mcap where the [foxglove] extra (mcap) is installed, as in CI
MCAP = ["log.mcap"] if importlib.util.find_spec("mcap") else []


def test_help_for_every_command():
    for cmd in (
        [],
        ["scenarios"],
        ["vehicles"],
        ["run"],
        ["gains"],
        ["reproduce"],
        ["montecarlo"],
        ["export-gains"],
        ["sweep"],
    ):
        with pytest.raises(SystemExit) as info:
            main([*cmd, "--help"])
        assert info.value.code == 0


def test_scenarios_list_and_show(capsys):
    assert main(["scenarios"]) == 0
    out = capsys.readouterr().out
    for name in ("point-to-point", "trajectory", "hover", "takeoff-land"):
        assert name in out
    assert main(["scenarios", "show", "point-to-point"]) == 0
    assert capsys.readouterr().out == builtin_scenario_text("point-to-point")


def test_gains_lqr_json(capsys):
    assert main(["gains", "lqr", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    K = doc["K"]
    assert len(K) == 3 and all(len(row) == 6 for row in K)
    assert [round(K[i][2 * i + 1], 4) for i in range(3)] == [2.9846, 3.1560, 1.7550]


def test_run_writes_logs_metadata_and_plots(tmp_path):
    out = tmp_path / "run"
    res = run_cli("run", "hover", "--controller", "lqr", "--seed", "5", "--out", str(out), "--no-disturbance")
    assert res.returncode == 0, res.stderr
    names = sorted(p.name for p in out.iterdir())
    expected = ["attitude.png", "controls.png", "log.csv", "log.parquet", "path3d.png", "position.png", "run.json"]
    assert names == sorted([*expected, *MCAP, MARKER])
    header = (out / "log.csv").read_text().splitlines()[0].split(",")
    for col in (
        "t",
        "x",
        "y",
        "z",
        "vx",
        "vy",
        "vz",
        "roll",
        "pitch",
        "yaw",
        "p",
        "q",
        "r",
        "x_ref",
        "y_ref",
        "z_ref",
        "U1",
        "U2",
        "U3",
        "U4",
        "omega1",
        "omega5",
        "alpha",
        "beta",
        "gamma",
    ):
        assert col in header
    doc = json.loads((out / "run.json").read_text())
    assert doc["metadata"]["controller"] == "lqr" and doc["metadata"]["seed"] == 5
    assert doc["metadata"]["disturbance"] is False
    assert doc["units"]["z"] == "m" and doc["units"]["U4"] == "N m"
    for key in ("final_error_m", "rms_tracking_error_m", "peak_roll_deg", "saturation_time_s"):
        assert key in doc["metrics"]
    import pyarrow.parquet as pq

    table = pq.read_table(out / "log.parquet")
    assert table.num_rows == len((out / "log.csv").read_text().splitlines()) - 1
    assert not [p for p in out.iterdir() if p.name.startswith(".") and p.name != MARKER]  # no temporary files left


def _bad_scenario(tmp_path, old, new):
    text = builtin_scenario_text("point-to-point")
    assert old in text
    path = tmp_path / "bad.toml"
    path.write_text(text.replace(old, new, 1))
    return path


BAD_SCENARIOS = [
    ("unknown key", "duration_s = 20.0", "duration_s = 20.0\nduraton = 3", "duraton"),
    ("negative duration", "duration_s = 20.0", "duration_s = -1.0", "duration_s"),
    ("wrong type", "enabled = true\nposition", 'enabled = "yes"\nposition', "noise.enabled"),
    ("bad law", 'law = "pd"', 'law = "pid"', "controller.law"),
    (
        "waypoint length",
        "waypoints = [[0.0, 0.5, 0.5, -0.8, 0.0]]",
        "waypoints = [[0.0, 0.5, 0.5]]",
        "reference.waypoints[0]",
    ),
    (
        "waypoint under ground",
        "waypoints = [[0.0, 0.5, 0.5, -0.8, 0.0]]",
        "waypoints = [[0.0, 0.5, 0.5, 3.0, 0.0]]",
        "reference.waypoints[0]",
    ),
    ("NaN variance", "position_variance_m2 = 0.01", "position_variance_m2 = nan", "noise.position_variance_m2"),
    ("rate not dividing", "[noise]", "[rates]\nattitude_hz = 300.0\n\n[noise]", "rates.attitude_hz"),
    ("name with a path", 'name = "point-to-point"', 'name = "/tmp/elsewhere"', "name"),
    ("shorter than a step", "duration_s = 20.0", "duration_s = 0.0004", "duration_s"),
]


@pytest.mark.parametrize("case, old, new, field", BAD_SCENARIOS, ids=[b[0] for b in BAD_SCENARIOS])
def test_bad_scenario_file_exits_2_with_one_line_and_writes_nothing(tmp_path, case, old, new, field):
    path = _bad_scenario(tmp_path, old, new)
    out = tmp_path / "out"
    res = run_cli("run", str(path), "--out", str(out))
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    assert str(path) in lines[0] and field in lines[0]
    assert "Traceback" not in res.stderr
    assert not out.exists()


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["run", "no-such-scenario"], "unknown scenario"),
        (["run", "hover", "--vehicle", "no-such-vehicle"], "unknown vehicle"),
        (["run", "hover", "--vehicle", "missing.toml"], "file not found"),
        (["run", "hover", "--seed", "-3"], "seed"),
        (["run", "hover", "--controller", "pid"], "invalid choice"),
        (["scenarios", "show", "nope"], "unknown scenario"),
        (["scenarios", "show", "hovr"], "did you mean 'hover'?"),
        (["scenarios", "show"], "give a scenario name (built-ins: disturbance-rejection, gust-translation, hover"),
        (["vehicles", "show"], "give a vehicle name (built-ins: stevens2012"),
        (["vehicles", "show", "stevens2013"], "did you mean 'stevens2012'?"),
        (["run", "hover", "--plot-format", "jpg"], "invalid choice"),
        (["montecarlo", "hover", "-n", "2", "--actuators", "magic"], "invalid choice"),
        (["gains", "lqr", "--vehicle", "nope"], "unknown vehicle"),
    ],
)
def test_bad_arguments_exit_2_with_one_line(tmp_path, args, fragment):
    res = run_cli(*args, cwd=tmp_path)
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], res.stderr
    assert not os.listdir(tmp_path)


def test_reproduce_writes_report_and_figures(tmp_path):
    out = tmp_path / "rep"
    # the region-of-attraction study at 500 upsets per law (the default 10,000 takes most of a minute); --quiet:
    # nothing but errors (tests/test_user_experience.py reads what it says without)
    res = run_cli("reproduce", "--out", str(out), "--roa-runs", "500", "--quiet")
    assert res.returncode == 0, res.stderr
    assert res.stdout == "" and res.stderr == ""
    for name in (
        "report.md",
        "metrics.json",
        "nl_region_of_attraction.png",
        "nl_upset_position.png",
        "nl_min_snap_position.png",
        "fig3_point_to_point.png",
        "fig4_position.png",
        "fig4_attitude.png",
        "fig5_controls.png",
        "fig6_path3d.png",
    ):
        assert (out / name).stat().st_size > 0, name
    report = (out / "report.md").read_text()
    assert "Agreement to 4 decimals: **yes**" in report
    assert "![Fig. 3](fig3_point_to_point.png)" in report
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["kc"]["match_4_decimals"] is True
    assert "### Region of attraction" in report and "500 initial attitudes per law" in report
    rows = {r["law"]: r for r in metrics["nonlinear"]["attraction"]["table"]}
    assert rows["quaternion"]["recovered"] > rows["pd"]["recovered"]


def test_scenarios_show_full_lists_every_field_and_runs_the_same(capsys, tmp_path):
    """--full writes every field with its default, unit and range; the file it prints is the same scenario."""
    from omnicopter.scenario import SCENARIO_SCHEMA, load_scenario

    assert main(["scenarios", "show", "hover", "--full"]) == 0
    text = capsys.readouterr().out
    for section, fields in SCENARIO_SCHEMA.items():
        if section:
            assert f"[{section}]" in text
        for key in fields:
            assert f"{key} = " in text, key
    assert "tilt_max_deg = 30.0" in text and "time_constant" not in text.split("[actuators]")[0]
    path = tmp_path / "full.toml"
    path.write_text(text)
    assert load_scenario(str(path)) == load_scenario("hover")


def test_run_with_esc_actuators_no_plots_pdf_and_quiet(tmp_path):
    out = tmp_path / "esc"
    res = run_cli("run", "hover", "--actuators", "esc", "--no-plots", "--quiet", "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert res.stdout == "" and res.stderr == ""
    assert sorted(p.name for p in out.iterdir()) == sorted(["log.csv", "log.parquet", "run.json", MARKER, *MCAP])
    assert json.loads((out / "run.json").read_text())["metadata"]["actuators"] == "esc"
    out = tmp_path / "pdf"
    res = run_cli("run", "hover", "--no-noise", "--plot-format", "pdf", "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert (out / "position.pdf").read_bytes()[:5] == b"%PDF-"


def test_montecarlo_takes_the_run_options(tmp_path):
    out = tmp_path / "mc"
    res = run_cli(
        "montecarlo",
        "hover",
        "-n",
        "3",
        "--no-noise",
        "--no-disturbance",
        "--actuators",
        "ideal",
        "--no-plots",
        "--quiet",
        "--out",
        str(out),
    )
    assert res.returncode == 0, res.stderr
    assert sorted(p.name for p in out.iterdir()) == sorted([MARKER, "runs.parquet", "summary.json"])
    meta = json.loads((out / "summary.json").read_text())["metadata"]
    assert (meta["noise"], meta["disturbance"], meta["actuators"]) == (False, False, "ideal")
    # everything run.json records about how a run was flown, summary.json records too
    run = tmp_path / "run"
    assert run_cli("run", "hover", "--no-plots", "--quiet", "--out", str(run)).returncode == 0
    run_meta = json.loads((run / "run.json").read_text())["metadata"]
    assert set(run_meta) - {"seed", "diverged", "events", "failure"} <= set(meta)  # per-run facts
    for key in ("sensors", "rates_hz", "scenario_file", "vehicle_file", "estimator", "gains"):
        assert meta[key] == run_meta[key], key


def test_a_scenario_may_start_north_and_east_of_the_origin(tmp_path):
    text = builtin_scenario_text("hover").replace("position_m = [0.0, 0.0, -1.0]", "position_m = [0.3, -0.2, -1.2]")
    path = tmp_path / "offset.toml"
    path.write_text(text)
    from omnicopter.scenario import load_scenario

    assert load_scenario(str(path))["initial"]["position_m"] == (0.3, -0.2, -1.2)
    path.write_text(text.replace("[0.3, -0.2, -1.2]", "[0.3, -0.2, 0.5]"))
    res = run_cli("run", str(path), "--out", str(tmp_path / "o"))
    assert res.returncode == 2 and "initial.position_m[2]" in res.stderr and "<= 0" in res.stderr


def test_a_montecarlo_whose_every_run_failed_exits_3_with_its_files(tmp_path):
    out = tmp_path / "mc"
    res = run_cli(
        "montecarlo", "hover", "-n", "2", "--failure-error", "1e-9", "--no-plots", "--quiet", "--out", str(out)
    )
    assert res.returncode == 3, res.stderr
    assert "every run failed" in res.stderr and len(res.stderr.strip().splitlines()) == 1
    assert json.loads((out / "summary.json").read_text())["failures"] == 2
    # one run that holds: exit 0
    res = run_cli("montecarlo", "hover", "-n", "2", "--no-plots", "--quiet", "--out", str(out))
    assert res.returncode == 0, res.stderr


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--failure-error", "nan"], "--failure-error must be a positive distance"),
        (["--failure-error", "-1"], "--failure-error must be a positive distance"),
        (["--failure-error", "inf"], "--failure-error must be a positive distance"),
        (["--threads", "100000"], "--threads must be between 1 and 1024"),
        (["--threads", "0"], "--threads must be between 1 and 1024"),
        (["--address", "tcp://127.0.0.1:9"], "--address needs --engine dask"),
        (["--workers", "2"], "--workers needs --engine dask"),
        (["--engine", "dask", "--workers", "2", "--address", "tcp://127.0.0.1:9"], "with --address the cluster"),
        (["--engine", "dask", "--workers", "100000"], "--workers must be between 1 and 1024"),
    ],
)
def test_montecarlo_options_out_of_range_are_refused_in_one_line(tmp_path, args, fragment):
    res = run_cli("montecarlo", "hover", "-n", "2", "--no-plots", *args, "--out", str(tmp_path / "mc"))
    assert res.returncode == 2 and fragment in res.stderr, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and not (tmp_path / "mc").exists()
