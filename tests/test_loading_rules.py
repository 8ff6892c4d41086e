"""Names, paths and fields mean what they say: which argument is a file and which a built-in, what a name may hold,
what an error echoes, the bounds that keep a vehicle physical (perturbed ones included), sweep files read from
their own folder and validated whole, rate defaults that follow the rate the user gave, sentinels that are only
themselves. Every refusal is one line naming the file and the field."""

import warnings
from importlib import resources

import pytest
from command_line import run_cli

from omnicopter import InputFileError, UnknownNameError, load_scenario, load_vehicle
from omnicopter.batch import TRUNCATE_SIGMA, Perturbation
from omnicopter.params import check_perturbation
from omnicopter.scenario import builtin_scenario_text
from omnicopter.sitl import sitl_scenario
from omnicopter.sweep import load_sweep

BOM = b"\xef\xbb\xbf"


def vehicle_text() -> str:
    return resources.files("omnicopter").joinpath("vehicles", "stevens2012.toml").read_text()


def _write(path, text):
    path.write_text(text)
    return path


def _refused(load, arg, field, fragment=""):
    with pytest.raises(InputFileError) as info:
        load(arg)
    message = str(info.value)
    assert "\n" not in message and info.value.field == field, message
    assert fragment in message, message
    return message


# ---- a name or a file: one rule ---------------------------------------------------------------------------


def test_a_bare_name_is_the_builtin_even_beside_a_folder_of_that_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "hover").mkdir()
    with pytest.warns(UserWarning, match=r"'hover' is the built-in; the file ./hover is not read"):
        sc = load_scenario("hover")
    assert sc == load_scenario(resources.files("omnicopter").joinpath("scenarios", "hover.toml"))


def test_a_bare_name_is_the_builtin_even_beside_a_file_of_that_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _write(tmp_path / "stevens2012", vehicle_text().replace("mass_kg = 1.00641", "mass_kg = 1.2"))
    with pytest.warns(UserWarning, match="give ./stevens2012 for the file"):
        assert load_vehicle("stevens2012").mass_kg == pytest.approx(1.00641)
    assert load_vehicle("./stevens2012").mass_kg == 1.2  # with a slash: the file


def test_a_bare_builtin_name_alone_loads_without_a_warning(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert load_scenario("hover").name == "hover"


def test_a_slash_a_toml_suffix_or_a_path_object_make_a_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    text = builtin_scenario_text("hover").replace('name = "hover"', 'name = "mine"')
    _write(tmp_path / "hover", text)
    _write(tmp_path / "hover.toml", text)
    assert load_scenario("./hover").name == "mine"
    assert load_scenario("hover.toml").name == "mine"
    assert load_scenario(tmp_path / "hover").name == "mine"


def test_a_folder_given_as_a_path_is_named_as_a_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "hover").mkdir()
    _refused(load_scenario, "./hover", "", "is a folder, not a TOML file")


def test_an_unknown_bare_name_lists_the_builtins_and_suggests_the_file_of_that_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(UnknownNameError, match="point-to-point") as info:
        load_scenario("mine")
    assert "./mine" not in str(info.value)
    _write(tmp_path / "mine", builtin_scenario_text("hover"))
    with pytest.raises(UnknownNameError, match=r"hover.*give ./mine to read the file of that name"):
        load_scenario("mine")
    with pytest.raises(UnknownNameError, match="stevens2012.*give ./mine"):
        load_vehicle("mine")


def test_cli_reads_the_builtin_beside_a_folder_of_its_name(tmp_path):
    (tmp_path / "hover").mkdir()
    out = tmp_path / "p.h"
    res = run_cli("export-gains", "--scenario", "hover", "--out", str(out), cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert "OC_GEN_ATTITUDE_HZ 250" in out.read_text()
    res = run_cli("export-gains", "--scenario", "./hover", "--out", str(out), cwd=tmp_path)
    assert res.returncode == 2 and res.stderr.strip().endswith("./hover: is a folder, not a TOML file")


# ---- what a file may hold ---------------------------------------------------------------------------------


def test_a_byte_order_mark_at_the_start_is_accepted(tmp_path, vehicle):
    path = tmp_path / "bom.toml"
    path.write_bytes(BOM + vehicle_text().encode())
    assert load_vehicle(path) == vehicle
    path.write_bytes(BOM + builtin_scenario_text("hover").encode())
    assert load_scenario(path) == load_scenario("hover")


HOSTILE_NAMES = [
    "nl\n",
    "x */\n#error injected\n/* ",
    'x */ static __attribute__((used)) const char p[] = "pwned"; /* ',
    "../elsewhere",
    "a b",
    "",
    "-flag",
    "x" * 65,
]


@pytest.mark.parametrize("name", HOSTILE_NAMES)
def test_a_name_outside_the_safe_characters_is_refused_at_load_naming_the_field(tmp_path, name):
    escaped = name.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    for load, text, old in (
        (load_vehicle, vehicle_text(), 'name = "stevens2012"'),
        (load_scenario, builtin_scenario_text("hover"), 'name = "hover"'),
    ):
        path = _write(tmp_path / "bad.toml", text.replace(old, f'name = "{escaped}"'))
        _refused(load, path, "name", "1-64 letters, digits and _ . + -")


def test_cli_refuses_a_hostile_vehicle_name_with_one_line_naming_the_field(tmp_path):
    hostile = 'x */ static __attribute__((used)) const char p[] = \\"pwned\\"; /* '
    path = _write(tmp_path / "v.toml", vehicle_text().replace('name = "stevens2012"', f'name = "{hostile}"'))
    out = tmp_path / "p.h"
    res = run_cli("export-gains", "--vehicle", str(path), "--out", str(out))
    assert res.returncode == 2 and "Traceback" not in res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and f"{path}: name: " in lines[0] and "1-64 letters" in lines[0], res.stderr
    assert not out.exists()


def test_a_description_on_more_than_one_line_is_refused(tmp_path):
    path = _write(tmp_path / "bad.toml", vehicle_text().replace('description = "', 'description = "two\\nlines '))
    _refused(load_vehicle, path, "description", "one line")


def test_an_echoed_value_is_cut_short(tmp_path):
    path = _write(tmp_path / "big.toml", vehicle_text().replace('name = "stevens2012"', f'name = "{"a" * 10**6}"'))
    message = _refused(load_vehicle, path, "name")
    assert len(message) < len(str(path)) + 250 and "..." in message


def test_an_unknown_key_of_a_megabyte_is_cut_short(tmp_path):
    path = _write(tmp_path / "key.toml", builtin_scenario_text("hover") + f'\n["{"k" * 10**6}"]\nx = 1\n')
    with pytest.raises(InputFileError, match="unknown key") as info:
        load_scenario(path)
    assert len(info.value.field) <= 60


def test_an_integer_of_5000_digits_names_its_field(tmp_path):
    path = _write(tmp_path / "digits.toml", vehicle_text().replace("mass_kg = 1.00641", f"mass_kg = {'9' * 5000}"))
    _refused(load_vehicle, path, "body.mass_kg", "<an integer of 5000 digits> is out of range")
    path = _write(tmp_path / "digits.toml", vehicle_text().replace("cells = 3", f"cells = -{'1_0' * 2500}"))
    _refused(load_vehicle, path, "battery.cells", "<an integer of 5000 digits> is out of range (allowed: an integer")


def test_arrays_nested_5000_deep_are_a_one_line_error_naming_the_file(tmp_path):
    deep = "[" * 5000 + "]" * 5000
    path = _write(tmp_path / "deep.toml", vehicle_text().replace("mass_kg = 1.00641", f"mass_kg = {deep}"))
    _refused(load_vehicle, path, "", "nested too deep")
    res = run_cli("run", "hover", "--vehicle", str(path), cwd=tmp_path)
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert res.stderr.strip().splitlines() == [
        f"omnicopter run: error: {path}: is not readable TOML: arrays or tables nested too deep"
    ]


def test_arrays_nested_a_few_hundred_deep_are_echoed_a_few_levels_deep(tmp_path):
    deep = "[" * 300 + "]" * 300
    path = _write(tmp_path / "deep.toml", vehicle_text().replace("mass_kg = 1.00641", f"mass_kg = {deep}"))
    _refused(load_vehicle, path, "body.mass_kg", "expected a number, got [[[[...]]]]")


# ---- a negative time is -1 (never) or nothing --------------------------------------------------------------


@pytest.mark.parametrize("section, key", [("faults", "imu_at_s"), ("reference", "disarm_at_s")])
def test_a_negative_time_other_than_never_is_refused(tmp_path, section, key):
    text = builtin_scenario_text("imu-failsafe").replace("\nimu_at_s = 4.0", "")  # the IMU path: both apply
    path = _write(tmp_path / "s.toml", text.replace(f"[{section}]", f"[{section}]\n{key} = -0.5", 1))
    _refused(load_scenario, path, f"{section}.{key}", "-1 (never) or a number >= 0")
    never = _write(tmp_path / "s.toml", path.read_text().replace(f"{key} = -0.5", f"{key} = -1.0"))
    assert load_scenario(never)[section][key] == -1.0


# ---- defaults follow the rates the file gives ---------------------------------------------------------------

RATES_120 = "[rates]\nphysics_hz = 120.0\nattitude_hz = 120.0\nposition_hz = 40.0\nlog_hz = 40.0\n\n[noise]"


def test_a_scenario_at_120_hz_without_wind_is_not_refused_for_the_wind_it_does_not_have(tmp_path):
    text = builtin_scenario_text("hover")
    assert "[wind]" not in text
    sc = load_scenario(_write(tmp_path / "s.toml", text.replace("[noise]", RATES_120, 1)))
    assert not sc["wind"]["enabled"]
    assert sc["wind"]["update_hz"] == 40.0  # the highest rate up to 50 Hz that divides 120 Hz


def test_the_turbulence_update_default_follows_the_physics_rate_and_a_given_one_is_checked(tmp_path):
    text = builtin_scenario_text("hover-wind")
    assert "[wind]" in text and "update_hz" not in text
    text = text.replace("[noise]", RATES_120, 1)
    sc = load_scenario(_write(tmp_path / "s.toml", text))
    assert sc["wind"]["enabled"] and sc["wind"]["update_hz"] == 40.0
    given = _write(tmp_path / "s.toml", text.replace("[wind]", "[wind]\nupdate_hz = 50.0", 1))
    _refused(load_scenario, given, "wind.update_hz", "50 Hz does not divide physics_hz = 120 Hz")


def test_a_default_rate_that_does_not_divide_names_the_rate_the_file_gave(tmp_path):
    text = builtin_scenario_text("hover").replace("[noise]", "[rates]\nphysics_hz = 120.0\n\n[noise]", 1)
    _refused(
        load_scenario,
        _write(tmp_path / "s.toml", text),
        "rates.physics_hz",
        "120 Hz is not a whole multiple of the default attitude_hz = 250 Hz (allowed: a whole multiple of 250 Hz, "
        "or give attitude_hz too)",
    )
    given = _write(tmp_path / "s.toml", text.replace("physics_hz = 120.0", "physics_hz = 1000.0\nattitude_hz = 300.0"))
    _refused(load_scenario, given, "rates.attitude_hz", "300 Hz does not divide physics_hz = 1000 Hz")


# ---- a perturbation may not make a vehicle that cannot exist ----------------------------------------------


def _perturbation(tmp_path, text):
    path = _write(tmp_path / "perturb.toml", text)
    return Perturbation.from_file(path).spec, str(path)


def test_an_inertia_range_that_breaks_the_triangle_inequality_is_refused_naming_field_and_bound(tmp_path, vehicle):
    spec, file = _perturbation(tmp_path, '[inertia_zz]\ndistribution = "uniform"\nhalf_range = 0.9\n')
    with pytest.raises(InputFileError) as info:
        check_perturbation(vehicle, spec, file, TRUNCATE_SIGMA)
    err = info.value
    assert err.file == file and err.field == "inertia_zz.half_range"
    assert "Izz reach 0.2831 kg m^2, more than Ixx + Iyy = 0.1749 kg m^2" in err.problem
    assert err.allowed == "<= 0.1736 with the other inertia ranges as given"
    # the bound it gives passes, and the one above it does not
    check_perturbation(vehicle, {"inertia_zz": ("uniform", 0.1736)}, file, TRUNCATE_SIGMA)
    with pytest.raises(InputFileError, match="inertia_zz.half_range"):
        check_perturbation(vehicle, {"inertia_zz": ("uniform", 0.1738)}, file, TRUNCATE_SIGMA)


def test_a_normal_inertia_range_counts_its_truncation(tmp_path, vehicle):
    spec, file = _perturbation(tmp_path, '[inertia_xx]\ndistribution = "normal"\nstd = 0.1\n')
    with pytest.raises(InputFileError, match=r"inertia_xx.std: 0.1 lets a run's Izz .*allowed: <= 0.08482"):
        check_perturbation(vehicle, spec, file, TRUNCATE_SIGMA)
    check_perturbation(vehicle, {"inertia_xx": ("normal", 0.0848)}, file, TRUNCATE_SIGMA)


def test_a_normal_factor_that_reaches_zero_is_refused(tmp_path, vehicle):
    spec, file = _perturbation(tmp_path, '[mass]\ndistribution = "normal"\nstd = 0.3\n')
    with pytest.raises(InputFileError, match=r"mass.std: 0.3 lets the factor reach -0.2.*allowed: < 0.25"):
        check_perturbation(vehicle, spec, file, TRUNCATE_SIGMA)


def test_perturbations_of_every_quantity_within_the_bounds_pass(vehicle):
    # inertias within 6 % (4 std) of nominal keep Izz <= Ixx + Iyy at every corner: the bound is 0.01998
    inertia = {f"inertia_{axis}": ("normal", 0.015) for axis in ("xx", "yy", "zz")}
    factors = {"mass": ("normal", 0.05), "motor_time_constant": ("uniform", 0.3), "sensor_noise": ("uniform", 0.9)}
    check_perturbation(vehicle, {**inertia, **factors, "disturbance_phase": ("uniform", None)}, "p.toml", 4.0)


# ---- sweep files ---------------------------------------------------------------------------------------------

SWEEP = """scenario = "{scenario}"
runs = 2

[[parameter]]
name = "vehicle.mass_kg"
values = {values}
"""


def test_a_sweeps_scenario_file_is_read_beside_the_sweep_file(tmp_path, monkeypatch):
    folder = tmp_path / "study"
    folder.mkdir()
    _write(folder / "base.toml", builtin_scenario_text("hover").replace('name = "hover"', 'name = "base"'))
    sweep = _write(folder / "sweep.toml", SWEEP.format(scenario="base.toml", values="[1.0, 1.1]"))
    monkeypatch.chdir(tmp_path)  # not the sweep's folder
    assert load_sweep(sweep).scenario.name == "base"
    assert load_sweep("study/sweep.toml").scenario.name == "base"
    builtin = _write(folder / "sweep.toml", SWEEP.format(scenario="hover", values="[1.0]"))
    assert load_sweep(builtin).scenario.name == "hover"


def test_every_sweep_point_is_validated_before_the_first_run(tmp_path):
    sweep = _write(tmp_path / "sweep.toml", SWEEP.format(scenario="hover", values="[1.0, 1.1, -1.0]"))
    _refused(load_sweep, sweep, "parameter vehicle.mass_kg", "point 2: value -1.0")


def test_a_parameter_swept_twice_is_refused(tmp_path):
    text = SWEEP.format(scenario="hover", values="[1.0]") + '\n[[parameter]]\nname = "vehicle.mass_kg"\nvalues = [2]\n'
    _refused(load_sweep, _write(tmp_path / "sweep.toml", text), "parameter[1].name", "swept already by parameter[0]")


# ---- omnicopter sitl flies to a set-point -----------------------------------------------------------------


def test_sitl_refuses_a_reference_without_waypoints_naming_its_kind():
    with pytest.raises(InputFileError) as info:
        sitl_scenario("trajectory")
    assert info.value.field == "reference.kind" and "'helix'" in info.value.problem


def test_sitl_command_with_the_helix_scenario_is_a_one_line_error(tmp_path):
    res = run_cli("sitl", "--scenario", "trajectory", cwd=tmp_path)
    assert res.returncode == 2 and "Traceback" not in res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "trajectory: reference.kind: 'helix'" in lines[0], res.stderr


def test_a_montecarlo_whose_perturbation_could_fly_an_impossible_vehicle_is_refused_before_any_run(tmp_path):
    from command_line import run_cli

    from omnicopter.batch import simulate_batch

    with pytest.raises(InputFileError, match=r"inertia_zz\.half_range"):
        simulate_batch("stevens2012", "hover", n=2, perturb={"inertia_zz": ("uniform", 0.9)})
    path = tmp_path / "p.toml"
    path.write_text('[inertia_zz]\ndistribution = "uniform"\nhalf_range = 0.9\n')
    res = run_cli("montecarlo", "hover", "-n", "2", "--perturb", str(path), "--no-plots", "--out", str(tmp_path / "mc"))
    assert res.returncode == 2 and "inertia_zz.half_range" in res.stderr and "p.toml" in res.stderr, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and not (tmp_path / "mc").exists()
    # the example file flies
    ok = simulate_batch("stevens2012", "hover", n=2, perturb="examples/perturb.toml")
    assert ok.n == 2
