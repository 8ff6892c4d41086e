"""The Python API is as strict as the files: gains and options given as keywords are refused as the same values
in a scenario file would be, with the project's errors naming the keyword."""

import pytest

import omnicopter as oc
from omnicopter.batch import simulate_batch
from omnicopter.errors import InputFileError


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        (dict(pd_kp=(1.0,)), "keyword argument: pd_kp: expected a list of 3 numbers"),
        (dict(pd_kd=(1.0, float("nan"), 2.0)), "keyword argument: pd_kd[1]: nan is not a finite number"),
        (dict(pos_kp=(1.0, -2.0, 1.0)), "keyword argument: pos_kp[1]: -2.0 is out of range"),
        (dict(lqr_K=[[0.0] * 6] * 2), "keyword argument: lqr_K: expected a list of 18 numbers"),
        (dict(gains_typo=1.0), "keyword argument: gains_typo: not a gain"),
        (dict(tilt_max_rad=2.0), "keyword argument: tilt_max_rad: 2.0 is out of range"),
    ],
)
def test_bad_gains_are_refused_like_a_file_would_be(kwargs, fragment):
    with pytest.raises(InputFileError, match=fragment.replace("[", r"\[").replace("]", r"\]")):
        oc.simulate("stevens2012", "hover", **kwargs)


@pytest.mark.parametrize("seed", [1.5, -1, True, 2**64, "3"])
def test_seeds_are_integers_in_range(seed):
    with pytest.raises(ValueError, match="seed must be an integer"):
        oc.simulate("stevens2012", "hover", seed=seed)
    with pytest.raises(ValueError, match="seed must be an integer"):
        simulate_batch("stevens2012", "hover", n=2, seed=seed)


@pytest.mark.parametrize(
    "name, value", [("chunk", -1), ("chunk", 0), ("threads", 0), ("n", 0), ("log_runs", -1), ("chunk", 2.5)]
)
def test_batch_options_are_checked(name, value):
    kwargs = {"n": 3, name: value}
    with pytest.raises(ValueError, match=f"{name} must be an integer"):
        simulate_batch("stevens2012", "hover", **kwargs)


def test_good_keyword_gains_fly_as_the_same_file_fields():
    text = oc.scenario.builtin_scenario_text("hover").replace('law = "pd"', 'law = "pd"\npd_kp = [9.0, 8.0, 7.0]')
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "s.toml"
        path.write_text(text)
        from_file = oc.simulate("stevens2012", str(path), seed=2)
    from_keyword = oc.simulate("stevens2012", "hover", seed=2, pd_kp=[9.0, 8.0, 7.0])
    assert from_file.metadata["gains"] == from_keyword.metadata["gains"]
    for k, val in from_file.metrics.items():  # NaN (never settled) compares as NaN
        assert val == from_keyword.metrics[k] or (val != val and from_keyword.metrics[k] != from_keyword.metrics[k])
