"""Vehicle files: the built-in prototype and every kind of bad file."""

import math
import tomllib
from importlib import resources

import numpy as np
import pytest
import scipy.linalg

import omnicopter
from omnicopter import InputFileError, UnknownNameError, load_vehicle


def builtin_text():
    return resources.files("omnicopter").joinpath("vehicles", "stevens2012.toml").read_text()


def test_builtin_prototype_mass_from_its_weight(vehicle):
    assert vehicle.mass_kg == pytest.approx((2 * 16 + 3.5) * 0.028349523125, abs=1e-5)  # 2 lb 3.5 oz


def test_builtin_inertia_reproduces_paper_lqr_table(vehicle):
    """Independent check (scipy's CARE) that b1 = l cos30/Ixx, b2 = l/Iyy, b3 = 1/Izz give K_c."""
    l = vehicle.arm_length_m
    Ixx, Iyy, Izz = vehicle.inertia_kg_m2
    expected = [(10.0, 2.9846), (10.0, 3.1560), (10.0, 1.7550)]
    for b, (kp, kd) in zip((l * math.cos(math.pi / 6) / Ixx, l / Iyy, 1 / Izz), expected, strict=True):
        A = np.array([[0.0, 1.0], [0.0, 0.0]])
        B = np.array([[0.0], [b]])
        P = scipy.linalg.solve_continuous_are(A, B, np.diag([1.0, 0.001]), np.array([[0.01]]))
        K = (B.T @ P / 0.01).ravel()
        assert round(K[0], 4) == kp and round(K[1], 4) == kd


def test_every_field_has_a_source(vehicle):
    for path, _ in omnicopter.params.vehicle_fields():
        if path in ("name", "description"):
            continue
        assert path in vehicle.sources, path


def test_load_by_path_equals_builtin(tmp_path, vehicle):
    path = tmp_path / "copy.toml"
    path.write_text(builtin_text())
    assert load_vehicle(path) == vehicle
    assert load_vehicle(str(path)) == vehicle


def test_unknown_builtin_name():
    with pytest.raises(UnknownNameError, match="stevens2012"):
        load_vehicle("nosuchvehicle")


def _edit(text, old, new):
    assert old in text, old
    return text.replace(old, new, 1)


BAD = [
    ("missing field", lambda t: _edit(t, "mass_kg = 1.00641\n", ""), "body.mass_kg", "missing field"),
    (
        "missing section",
        lambda t: t[: t.index("\n[landing_gear]")] + t[t.index("\n[sources]") :],
        "landing_gear",
        "missing section",
    ),
    ("wrong type", lambda t: _edit(t, "mass_kg = 1.00641", 'mass_kg = "heavy"'), "body.mass_kg", "expected a number"),
    (
        "bool for number",
        lambda t: _edit(t, "arm_length_m = 0.20", "arm_length_m = true"),
        "geometry.arm_length_m",
        "expected a number",
    ),
    (
        "unknown key",
        lambda t: _edit(t, "mass_kg = 1.00641", "mass_kg = 1.00641\nmas_kg = 1.0"),
        "body.mas_kg",
        "unknown key",
    ),
    ("unknown section", lambda t: t + "\n[extras]\nx = 1\n", "extras", "unknown key"),
    ("zero mass", lambda t: _edit(t, "mass_kg = 1.00641", "mass_kg = 0.0"), "body.mass_kg", "> 0"),
    ("negative mass", lambda t: _edit(t, "mass_kg = 1.00641", "mass_kg = -1.0"), "body.mass_kg", "> 0"),
    ("NaN", lambda t: _edit(t, "mass_kg = 1.00641", "mass_kg = nan"), "body.mass_kg", "finite"),
    ("inf", lambda t: _edit(t, "arm_length_m = 0.20", "arm_length_m = inf"), "geometry.arm_length_m", "finite"),
    (
        "non-positive inertia",
        lambda t: _edit(t, "[0.076278, 0.098603, 0.14900]", "[0.076278, -0.1, 0.14900]"),
        "body.inertia_kg_m2[1]",
        ">= 1e-06",
    ),
    # tiny but positive: refused by the physical lower bounds, not left to overflow the design's Riccati solver
    (
        "vanishing inertia",
        lambda t: _edit(t, "[0.076278, 0.098603, 0.14900]", "[1e-300, 0.098603, 0.14900]"),
        "body.inertia_kg_m2[0]",
        ">= 1e-06",
    ),
    (
        "vanishing arm",
        lambda t: _edit(t, "arm_length_m = 0.20", "arm_length_m = 1e-300"),
        "geometry.arm_length_m",
        ">= 0.01",
    ),
    (
        "inertia triangle",
        lambda t: _edit(t, "[0.076278, 0.098603, 0.14900]", "[0.05, 0.06, 0.14900]"),
        "body.inertia_kg_m2",
        "Ixx + Iyy >= Izz",
    ),
    (
        "inertia triangle permuted",
        lambda t: _edit(t, "[0.076278, 0.098603, 0.14900]", "[0.3, 0.098603, 0.14900]"),
        "body.inertia_kg_m2",
        "Iyy + Izz >= Ixx",
    ),
    (
        "inertia wrong length",
        lambda t: _edit(t, "[0.076278, 0.098603, 0.14900]", "[0.076278, 0.098603]"),
        "body.inertia_kg_m2",
        "list of 3",
    ),
    (
        "speed limits out of order",
        lambda t: _edit(
            t, "speed_min_rad_s = 0.0\nspeed_max_rad_s = 731.0", "speed_min_rad_s = 800.0\nspeed_max_rad_s = 731.0"
        ),
        "central_rotors.speed_min_rad_s",
        "not below",
    ),
    (
        "angle limits out of order",
        lambda t: _edit(t, "angle_min_deg = 30.0", "angle_min_deg = 160.0"),
        "fan_servos.angle_min_deg",
        "not below",
    ),
    ("spin not a sign", lambda t: _edit(t, "spin = [1, -1]", "spin = [1, 0]"), "central_rotors.spin[1]", "one of"),
    ("bad source key", lambda t: t + '"body.nothing" = "x"\n', "sources.body.nothing", "must name a field"),
    ("not TOML", lambda t: t + "\nthis is = = not toml\n", "", "not valid TOML"),
    # what validates field by field but cannot fly
    (
        "no gravity",
        lambda t: _edit(t, "gravity_m_s2 = 9.81", "gravity_m_s2 = 0.0"),
        "body.gravity_m_s2",
        "nothing to hover against",
    ),
    (
        "cannot lift itself",
        lambda t: _edit(t, "mass_kg = 1.00641", "mass_kg = 2.2"),
        "central_rotors.speed_max_rad_s",
        "thrust to weight 1.10",
    ),
    (
        "coincident fans",
        lambda t: _edit(t, "fan_azimuth_deg = [180.0, 60.0, -60.0]", "fan_azimuth_deg = [180.0, 60.0, 65.0]"),
        "geometry.fan_azimuth_deg",
        "5 deg apart",
    ),
    (
        "no yaw torque",
        lambda t: _edit(t, "moment_coefficient_nm_s2 = 5.22e-7", "moment_coefficient_nm_s2 = 0.0"),
        "central_rotors.moment_coefficient_nm_s2",
        "yaw is uncontrollable",
    ),
]


@pytest.mark.parametrize("case, edit, field, fragment", BAD, ids=[b[0] for b in BAD])
def test_bad_vehicle_file_is_refused_with_one_clear_line(tmp_path, case, edit, field, fragment):
    path = tmp_path / "bad.toml"
    path.write_text(edit(builtin_text()))
    with pytest.raises(InputFileError) as info:
        load_vehicle(path)
    err = info.value
    message = str(err)
    assert "\n" not in message
    assert message.startswith(str(path))
    assert err.field == field
    assert fragment in message


def test_a_file_that_is_not_utf8_is_named(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes(builtin_text().replace("Omnicopter prototype", "Omnicopt\xe8re").encode("latin-1"))
    with pytest.raises(InputFileError, match=r"latin1.toml: is not UTF-8 text \(byte \d+"):
        load_vehicle(path)


def test_missing_file(tmp_path):
    with pytest.raises(InputFileError, match="file not found"):
        load_vehicle(tmp_path / "absent.toml")


def test_replace_validates_and_keeps_the_rest(vehicle):
    heavier = vehicle.replace(mass_kg=1.2)
    assert heavier.mass_kg == 1.2 and heavier.inertia_kg_m2 == vehicle.inertia_kg_m2
    with pytest.raises(InputFileError, match="body.mass_kg"):
        vehicle.replace(mass_kg=-1.0)
    with pytest.raises(InputFileError, match="unknown vehicle attribute"):
        vehicle.replace(mass=1.0)


def test_to_dict_round_trips(vehicle, tmp_path):
    doc = vehicle.to_dict()
    assert tomllib.loads(builtin_text())["body"] == doc["body"]
