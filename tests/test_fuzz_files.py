"""Fuzzing the input files (hypothesis): any vehicle or scenario file either loads or raises the project's error;
any vehicle that loads either flies a short hover or raises the project's error. Files are the built-ins with
fields replaced by values of any type or size (NaN and infinities, huge, negative, strings, lists, tables), fields
deleted and unknown fields added, and TOML texts of random bytes. Nothing else may escape: no KeyError, TypeError,
ZeroDivisionError, numpy or C error, and no crash."""

import tomllib
import unicodedata
from importlib import resources

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from omnicopter import OmnicopterError, simulate
from omnicopter import params as params_module
from omnicopter import scenario as scenario_module

SETTINGS = settings(
    max_examples=150, derandomize=True, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow]
)


def _builtin(folder: str, name: str) -> dict:
    text = resources.files("omnicopter").joinpath(folder, name + ".toml").read_text()
    return tomllib.loads(text)


VEHICLE = _builtin("vehicles", "stevens2012")
SCENARIO = _builtin("scenarios", "hover-wind")

scalars = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(min_value=-1e3, max_value=1e3),
    st.integers(min_value=-(10**20), max_value=10**20),
    st.booleans(),
    st.text(max_size=8),
)
values = st.recursive(
    scalars,
    lambda inner: st.one_of(st.lists(inner, max_size=6), st.dictionaries(st.text(max_size=6), inner, max_size=3)),
    max_leaves=12,
)


def _paths(doc: dict) -> list[tuple[str, ...]]:
    out = []
    for key, value in doc.items():
        if isinstance(value, dict):
            out += [(key, k) for k in value]
        out.append((key,))
    return out


@st.composite
def mutated(draw, base: dict):
    doc = {k: (dict(v) if isinstance(v, dict) else v) for k, v in base.items()}
    paths = _paths(base)
    for _ in range(draw(st.integers(min_value=1, max_value=4))):
        path = draw(st.sampled_from(paths))
        action = draw(st.sampled_from(["replace", "replace", "replace", "delete", "add"]))
        parent = doc if len(path) == 1 else doc.get(path[0])
        if not isinstance(parent, dict):
            continue
        key = path[-1]
        if action == "delete":
            parent.pop(key, None)
        elif action == "add":
            parent[draw(st.text(min_size=1, max_size=6))] = draw(values)
        else:
            parent[key] = draw(values)
    return doc


@st.composite
def rescaled(draw, base: dict):
    """The built-in with numbers scaled by factors from 1e-3 to 1e3 (sign flipped at times): files of the right
    types that mostly load, so that flying odd but valid vehicles and scenarios is searched too."""
    doc = {k: (dict(v) if isinstance(v, dict) else v) for k, v in base.items()}
    numeric = [
        p
        for p in _paths(base)
        if len(p) == 2
        and p[0] != "sources"
        and isinstance(base[p[0]][p[1]], (int, float, list))
        and not isinstance(base[p[0]][p[1]], bool)
    ]
    factor = st.floats(min_value=-3.0, max_value=3.0).map(lambda e: 10.0**e)
    for _ in range(draw(st.integers(min_value=1, max_value=3))):
        section, key = draw(st.sampled_from(numeric))
        f = draw(factor) * (-1.0 if draw(st.integers(0, 9)) == 0 else 1.0)
        v = doc[section][key]
        if isinstance(v, list):
            doc[section][key] = [x * f if isinstance(x, (int, float)) and not isinstance(x, bool) else x for x in v]
        else:
            doc[section][key] = type(v)(v * f) if isinstance(v, float) else int(v * f)
    return doc


@SETTINGS
@given(st.one_of(mutated(VEHICLE), rescaled(VEHICLE)))
def test_any_vehicle_file_loads_or_is_refused_and_flies_or_is_refused(doc):
    try:
        vehicle = params_module._from_dict(doc, "fuzz.toml")
    except OmnicopterError:
        return
    try:
        simulate(vehicle, scenario_module.load_scenario("hover").replace(duration_s=0.2), seed=1)
    except OmnicopterError:
        pass


@SETTINGS
@given(st.one_of(mutated(SCENARIO), rescaled(SCENARIO)))
def test_any_scenario_file_loads_or_is_refused_and_flies_or_is_refused(doc):
    try:
        sc = scenario_module._from_dict(doc, "fuzz.toml")
    except OmnicopterError:
        return
    try:
        simulate("stevens2012", sc.replace(duration_s=min(sc.duration_s, 0.2)), seed=1)
    except OmnicopterError:
        pass


@settings(max_examples=100, derandomize=True, deadline=None, database=None)
@given(st.binary(max_size=200))
def test_any_bytes_are_a_file_or_a_one_line_error(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("fuzz") / "f.toml"
    path.write_bytes(data)
    for load in (params_module.load_vehicle, scenario_module.load_scenario):
        try:
            load(path)
        except OmnicopterError as e:
            assert "\n" not in str(e)


@settings(max_examples=200, derandomize=True, deadline=None, database=None)
@given(st.text(max_size=80), st.text(max_size=80))
def test_any_name_and_description_are_refused_by_field_or_are_plain_text_for_c(name, description):
    from omnicopter.export import c_comment_text

    doc = {**VEHICLE, "name": name, "description": description}
    try:
        vehicle = params_module._from_dict(doc, "fuzz.toml")
    except OmnicopterError as e:
        assert e.field in ("name", "description") and "\n" not in str(e) and len(str(e)) < 400
        return
    assert c_comment_text(vehicle.name) == vehicle.name  # a name that loads needs no escaping in C
    assert "\n" not in vehicle.description and all(unicodedata.category(c) != "Cc" for c in vehicle.description)
