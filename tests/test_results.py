"""Results on disk: saved and loaded back, column types, CSV digits, pandas, figures without pyplot."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import omnicopter as oc
from omnicopter.results import COLUMNS, FLIGHT_CODE_COLUMNS, INTEGER_COLUMNS, SimResult


@pytest.fixture(scope="module")
def result():
    return oc.simulate("stevens2012", "point-to-point", seed=4, controller="lqr")


def test_save_and_load_round_trip_every_column_and_type(result, tmp_path):
    result.save(tmp_path)
    back = SimResult.load(tmp_path)
    assert back.metadata == result.metadata
    assert back.metrics.keys() == result.metrics.keys()
    for name in COLUMNS:
        assert back.data[name].dtype == result.data[name].dtype, name
        np.testing.assert_array_equal(back.data[name], result.data[name], err_msg=name)
    assert result.data["saturation"].dtype == np.int32 and result.data["pwm1"].dtype == np.uint16
    assert result.data["U1"].dtype == np.float32 and result.data["x"].dtype == np.float64


def test_metrics_that_do_not_apply_are_saved_as_null_and_load_back_as_nan(result, tmp_path):
    nan = sorted(k for k, v in result.metrics.items() if math.isnan(v))
    assert nan  # e.g. battery_empty_s: the battery never ran empty
    result.save(tmp_path)
    written = json.loads((tmp_path / "run.json").read_text())["metrics"]
    assert sorted(k for k, v in written.items() if v is None) == nan
    back = SimResult.load(tmp_path).metrics
    assert back.keys() == result.metrics.keys()
    for k, v in result.metrics.items():
        assert (math.isnan(v) and math.isnan(back[k])) or back[k] == v, k


def test_the_saved_metadata_holds_the_vehicle_it_was_flown_with(result, tmp_path):
    result.save(tmp_path)
    assert SimResult.load(tmp_path).vehicle() == oc.load_vehicle("stevens2012")


def test_csv_holds_float32_with_9_digits_and_round_trips(result, tmp_path):
    result.save(tmp_path)
    (tmp_path / "log.parquet").unlink()  # load falls back to the CSV
    back = SimResult.load(tmp_path)
    for name in COLUMNS:
        np.testing.assert_array_equal(back.data[name], result.data[name], err_msg=name)
    lines = (tmp_path / "log.csv").read_text().splitlines()
    cells = dict(zip(lines[0].split(","), lines[500].split(","), strict=True))  # mid-move: nothing is zero

    def significant_digits(cell: str) -> int:
        return len(cell.split("e")[0].replace("-", "").replace(".", "").lstrip("0"))

    assert max(significant_digits(cells[k]) for k in FLIGHT_CODE_COLUMNS) == 9
    assert significant_digits(cells["vx"]) > 9
    assert all("." not in cells[k] and "e" not in cells[k] for k in INTEGER_COLUMNS)


def test_load_names_the_missing_file(tmp_path):
    with pytest.raises(oc.errors.InputFileError, match="run.json: file not found"):
        SimResult.load(tmp_path)


def test_to_pandas_indexed_by_time_with_units(result):
    df = result.to_pandas()
    assert df.index.name == "t" and len(df) == len(result.t)
    assert df.attrs["units"]["x"] == "m" and df["saturation"].dtype == np.int32


def test_importing_plots_leaves_the_matplotlib_backend_alone():
    code = (
        "import matplotlib; matplotlib.use('svg'); import omnicopter.plots, omnicopter as oc; "
        "r = oc.simulate('stevens2012', 'hover', noise=False); f = omnicopter.plots.position(r); "
        "import matplotlib.pyplot as plt; print(matplotlib.get_backend(), type(f).__name__, len(plt.get_fignums()))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["svg", "Figure", "0"]
