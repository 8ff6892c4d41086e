"""The repository holds together: every path a comment or document names exists, and every field of a C
parameter struct that Python fills is assigned (cffi zero-fills, so a forgotten field would silently be 0)."""

import re
import subprocess
from pathlib import Path

import pytest

import omnicopter as oc
from omnicopter import _core
from omnicopter.controllers import FlightController
from omnicopter.simulate import run_config

ROOT = Path(__file__).resolve().parent.parent
TOP = ("core", "src", "tests", "docs", "firmware", "scripts", "benchmarks", "examples", ".ci")
#: Paths that commands write (ignored by git): named in docs, absent from a checkout.
WRITTEN_AT_RUN_TIME = ("results/", "build/", "dist/", "benchmarks/.peers-venv")
PATH = re.compile(r"(?<![\w/.-])((?:" + "|".join(re.escape(t) for t in TOP) + r")/[\w./*-]*[\w*])")


def _tracked_text_files():
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    keep = (".md", ".c", ".h", ".py", ".sh", ".toml", ".ld", ".cff", ".in", ".txt", "Makefile", "run")
    return [ROOT / f for f in files if f.endswith(keep) and (ROOT / f).is_file()]


def _named_paths():
    for f in _tracked_text_files():
        for line_no, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
            for m in PATH.finditer(line):
                yield f.relative_to(ROOT), line_no, m.group(1).rstrip(".")


def test_every_path_named_in_comments_and_docs_exists():
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    missing = []
    for where, line_no, path in _named_paths():
        base = path.split("::")[0]
        if "*" in base:  # a git pathspec: matches at any depth
            found = any(ROOT.glob(base.replace("/*", "/**/*")))
        else:
            found = (ROOT / base).exists() or base.startswith(WRITTEN_AT_RUN_TIME)
        if not found:
            missing.append(f"{where}:{line_no}: {path}")
    assert not missing, "paths named but not in the repository:\n" + "\n".join(missing)


def test_the_path_check_sees_paths():
    """The scan finds the paths it must (a regex that matched nothing would pass the test above)."""
    named = {p for _, _, p in _named_paths()}
    assert {"core/fc/oc_allocation.c", "docs/errata.md", "tests/test_lanes.py"} <= named


def test_field_reference_pages_are_current():
    import importlib.util

    spec = importlib.util.spec_from_file_location("field_reference", ROOT / "scripts" / "field_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for name, text in module.pages().items():
        assert (ROOT / "docs" / name).read_text() == text, f"docs/{name} is stale: python scripts/field_reference.py"


# ---- every field of the C parameter structs that Python fills is assigned -----------------------------

SENTINEL = 0xA5


class _PrefilledFFI:
    """An ffi whose new() hands out memory filled with a sentinel instead of zeros."""

    def __init__(self, ffi):
        self._ffi = ffi

    def new(self, ctype, init=None):
        obj = self._ffi.new(ctype, init)
        if init is None:
            buf = self._ffi.buffer(obj)
            buf[:] = bytes([SENTINEL]) * len(buf)
        return obj

    def __getattr__(self, name):
        return getattr(self._ffi, name)


def _leaves(ffi, ctype, offset=0, prefix=""):
    """(name, offset, size) of every scalar leaf of a struct type, padding excluded."""
    if ctype.kind == "struct":
        for name, fld in ctype.fields:
            yield from _leaves(ffi, fld.type, offset + fld.offset, f"{prefix}.{name}" if prefix else name)
    elif ctype.kind == "array" and ctype.item.kind == "struct":
        for i in range(ctype.length):
            yield from _leaves(ffi, ctype.item, offset + i * ffi.sizeof(ctype.item), f"{prefix}[{i}]")
    else:
        yield prefix, offset, ffi.sizeof(ctype)


def _unassigned(ffi, zeroed, prefilled):
    ctype = ffi.typeof(zeroed).item
    a, b = bytes(ffi.buffer(zeroed)), bytes(ffi.buffer(prefilled))
    return [name for name, off, size in _leaves(ffi, ctype) if a[off : off + size] != b[off : off + size]]


@pytest.mark.parametrize("law", ["pd", "lyapunov", "lqr"])
def test_flight_controller_assigns_every_field(law):
    fc = FlightController.create("stevens2012", law)
    ffi = _core.ffi
    assert _unassigned(ffi, fc._build_c_params(ffi), fc._build_c_params(_PrefilledFFI(ffi))) == []


def test_vehicle_assigns_every_field():
    v = oc.load_vehicle("stevens2012")
    ffi = _core.ffi
    assert _unassigned(ffi, v._build_c_params(ffi), v._build_c_params(_PrefilledFFI(ffi))) == []


def test_run_config_assigns_every_field():
    sc = oc.load_scenario("point-to-point")
    zeroed, _keep1 = run_config(sc, 3)

    class Core:
        ffi, lib = _PrefilledFFI(_core.ffi), _core.lib

    prefilled, _keep2 = run_config(sc, 3, core=Core)
    # pointers differ by value (own buffers); compare everything else
    names = _unassigned(_core.ffi, zeroed, prefilled)
    assert sorted(names) == ["disturbance", "reference"]
    assert prefilled.disturbance[0].amplitude[0][0] == zeroed.disturbance[0].amplitude[0][0]


def test_the_field_check_finds_a_forgotten_field():
    """A builder that forgets a field is caught (the check is not vacuous)."""
    fc = FlightController.create("stevens2012", "pd")
    ffi = _core.ffi

    def forgetful(f):
        p = fc._build_c_params(f)
        if isinstance(f, _PrefilledFFI):
            p.fc.tilt_max_rad = float("nan")  # as if never assigned: differs from the zero-filled build
        return p

    assert _unassigned(ffi, forgetful(ffi), forgetful(_PrefilledFFI(ffi))) == ["fc.tilt_max_rad"]
