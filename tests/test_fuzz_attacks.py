"""Fuzzing what an attacker (or an accident) controls (hypothesis, derandomised): output targets and what is in
them, the Python API's arguments, the text that ends up in generated C, and the files of a run folder. Each test
checks an invariant over everything its strategies draw, not a list of cases:

1. An output target is either refused with :class:`OutputFolderError` and nothing under the temporary folder
   changes (contents included), or it is empty, absent or a marked output listing everything, the write succeeds,
   and afterwards the target holds exactly what was written plus the marker and nothing else changed.
2. An API call with a hostile argument works (no NaN in what it returns) or raises ValueError / TypeError / the
   project's error naming the argument; never another exception, never a crash.
3. Any text through ``c_comment_text`` stays one line of printable ASCII that cannot leave its comment, and
   drawn names, descriptions, paths and command lines give a header that compiles to the plain header's code.
4. A damaged run or Monte Carlo folder (bytes flipped, truncated, garbage inserted, JSON values swapped for other
   types, NaN, infinities, huge numbers, deep nesting) loads and replays, or is refused with an InputFileError
   naming the damaged file (on the command line: exit 2, one stderr line, no traceback, never ': None').

Inputs that hit a known defect are kept out of the broad strategies and drawn by their own test, marked
``xfail(strict=True)`` with the defect in its reason: when the defect is fixed, that test passes (and fails as
an unexpected pass), and its inputs can join the broad strategy."""

import dataclasses
import functools
import hashlib
import importlib.util
import json
import math
import os
import shutil
import stat
import subprocess
import sys
import textwrap
import threading
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from command_line import run_cli
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import omnicopter as oc
from omnicopter import OmnicopterError, load_scenario, load_vehicle
from omnicopter.errors import InputFileError
from omnicopter.output_folder import MARKER, PARTIAL_MARKER, OutputFolderError, check_output_target, output_directory

ROOT = Path(__file__).resolve().parent.parent
HAS_GYM = importlib.util.find_spec("gymnasium") is not None
HAS_MCAP = importlib.util.find_spec("mcap") is not None
CC = shutil.which("cc")


def fuzz(n: int, shrink: bool = True):
    """Derandomised settings (the same examples on every run, nothing stored between runs); ``shrink=False`` for
    tests expected to fail (xfail) or whose cases are too many to shrink within the file's time budget."""
    phases = [Phase.explicit, Phase.generate] + ([Phase.shrink] if shrink else [])
    return settings(
        max_examples=n,
        derandomize=True,
        database=None,
        deadline=None,
        phases=phases,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
    )


def search(n: int, strategy, body, fixed=()) -> None:
    """``body(example)`` for each of ``fixed``, then for ``n`` derandomised examples of ``strategy``; failures are
    collected and the first is raised once every example has run. For the tests of known defects (xfail) and the
    many cases of the API test: hypothesis neither shrinks them (time) nor writes a patch file for them
    (.hypothesis/patches)."""
    failures = []
    for example in fixed:
        try:
            body(example)
        except Exception as exc:  # collected, raised below
            failures.append(f"{example!r:.300}: {type(exc).__name__}: {str(exc)[:400]}")

    @fuzz(n, shrink=False)
    @given(strategy)
    def each(example):
        try:
            body(example)
        except Exception as exc:  # collected, raised below
            failures.append(f"{example!r:.300}: {type(exc).__name__}: {str(exc)[:400]}")

    each()
    assert not failures, f"{len(failures)} of {len(fixed) + n} examples fail; the first: {failures[0]}"


def _one_line(msg: str) -> None:
    """One line, and never an empty problem (``error: : None``: an exception without a message). A value's repr
    may hold ``: None`` (``{'a': None}``), so only the message's parts are checked."""
    assert "\n" not in msg and "\r" not in msg, msg
    assert not msg.rstrip().endswith((":", ": None")) and ": None: " not in msg and "error: :" not in msg, msg


# =====================================================================================================================
# 1. Output targets
# =====================================================================================================================
#: A pid that no process has (pid_max is at most 2**22): a leftover sibling that names it is a killed writer's.
DEAD_PID = 2**30 + 7
#: A pid that always runs (init): a sibling that names it belongs to a live writer and stays.
LIVE_PID = 1
#: Names that look like the marker or the temporary siblings, for files that are not what they look like.
MARKERISH = [
    MARKER + ".bak",
    MARKER.upper(),
    " " + MARKER,
    MARKER + " ",
    MARKER + "~",
    PARTIAL_MARKER,
    ".oc-partial-0123456789ab-deadbeef",
    ".oc-old-0123456789ab-deadbeef",
    "omnicopter-output.json",
]
_NAME_CHARS = st.characters(blacklist_categories=("Cs",), blacklist_characters="/\x00")


def _fits(name: str) -> bool:
    return name not in ("", ".", "..") and len(name.encode("utf-8")) <= 255


NAMES = st.one_of(
    st.sampled_from(
        ["a", "log.csv", "run.json", ".hidden", " ", "x y", "-rf", "~", "*", "\\", "\n", "?", "...", *MARKERISH]
    ),
    st.text(_NAME_CHARS, min_size=1, max_size=12),
    st.integers(200, 255).map(lambda n: "n" * n),  # as long as a file name can be (bytes)
    st.integers(100, 127).map(lambda n: "\u00e9" * n),  # two bytes a character: up to 254
).filter(_fits)
CONTENT = st.one_of(st.binary(max_size=40), st.sampled_from([b"", b"{}", b"years of work"]))


def _key(name: str) -> str:
    """The temporary siblings' key of a target named ``name`` (output_folder._key, restated)."""
    return hashlib.sha256(name.encode("utf-8", "surrogateescape")).hexdigest()[:12]


@st.composite
def markers(draw, names: list[str]):
    """A marker file's kind and bytes: valid (listing all, more, or fewer names than the folder holds), crafted
    or damaged JSON, not UTF-8, a folder, a link to a valid marker elsewhere."""
    kind = draw(
        st.sampled_from(
            ["all", "all", "more", "fewer", "text", "not object", "tool", "entries", "utf8", "empty", "dir", "link"]
        )
    )
    listed = list(names)
    if kind == "more":
        listed += draw(st.lists(NAMES, max_size=3))
    elif kind == "fewer" and listed:
        listed.pop(draw(st.integers(0, len(listed) - 1)))
    doc = {"tool": "omnicopter", "version": draw(st.text(max_size=4)), "command": draw(st.text(max_size=6))}
    doc["entries"] = draw(st.permutations(listed))
    if kind == "text":
        data = draw(st.one_of(st.text(max_size=30), st.sampled_from(['{"tool": "omnicopter"', "NaN", "[", "{}}"])))
        return kind, data.encode("utf-8", "surrogatepass")
    if kind == "not object":
        return kind, json.dumps(draw(st.one_of(st.lists(st.text(max_size=3)), st.text(), st.none()))).encode()
    if kind == "tool":
        doc["tool"] = draw(st.one_of(st.sampled_from(["Omnicopter", "omnicopter ", ""]), st.none(), st.integers()))
        if draw(st.booleans()):
            doc.pop("tool")
    if kind == "entries":
        doc["entries"] = draw(
            st.one_of(st.none(), st.text(max_size=3), st.dictionaries(st.text(max_size=3), st.none()))
        )
    if kind == "utf8":
        return kind, b"\xff\xfe" + json.dumps(doc).encode()
    if kind == "empty":
        return kind, b""
    return kind, json.dumps(doc).encode()


@st.composite
def output_scenes(draw):
    """A parent folder, the target in it (absent, an empty or full folder, a file, a link, a FIFO), the target's
    entries and marker, the parent's other entries (a user's files, temporary siblings of live and killed writers),
    the target's spelling, the command's input files, what is written and whether the writer fails."""
    # a target named PARTIAL_MARKER: test_a_target_named_like_the_partial_marker_is_replaced
    tname = draw(
        st.one_of(NAMES, st.just(MARKER)).filter(
            lambda n: not n.startswith(("sib-", "sub-dir")) and n != PARTIAL_MARKER
        )
    )
    kind = draw(
        st.sampled_from(["absent", "absent", "dir", "dir", "dir", "file", "link_dir", "link_file", "broken", "fifo"])
    )
    entries = []
    marker = None
    if kind == "dir":
        entries = draw(
            st.lists(
                st.tuples(
                    st.sampled_from(["file", "file", "dir", "link", "fifo"]),
                    NAMES.filter(lambda n: n != MARKER),
                    CONTENT,
                ),
                max_size=4,
                unique_by=lambda e: e[1],
            )
        )
        if draw(st.integers(0, 3)):
            marker = draw(markers([e[1] for e in entries]))
    form = draw(
        st.sampled_from(["plain", "plain", "slash", "dot", "dot_prefix", "double_slash", "via_dotdot", "new_parents"])
    )
    if form == "new_parents" and kind != "absent":
        form = "plain"
    leftovers = draw(
        st.lists(st.sampled_from(["dead", "live", "own", "no_marker", "file", "old_dead", "other_key"]), max_size=3)
    )
    inputs = draw(st.sampled_from(["none", "none", "inside", "parent", "missing", "None"]))
    written = draw(
        st.lists(
            st.tuples(NAMES.filter(lambda n: n not in (MARKER, PARTIAL_MARKER)), CONTENT, st.booleans()),
            max_size=3,
            unique_by=lambda e: e[0],
        )
    )
    fail = draw(st.integers(0, 5)) == 0
    return dict(
        tname=tname,
        kind=kind,
        entries=entries,
        marker=marker,
        form=form,
        leftovers=leftovers,
        inputs=inputs,
        written=written,
        fail=fail,
    )


def _build(root: Path, s: dict) -> tuple[str, list]:
    """Make the scene under ``root``; the target's text and the inputs to pass."""
    parent = root / "box" / "parent"
    parent.mkdir(parents=True)
    elsewhere = root / "elsewhere"
    elsewhere.mkdir()
    (elsewhere / "keep.txt").write_bytes(b"not the run's")
    (parent / "sib-0").write_bytes(b"a user's file beside the target")
    (parent / "sub-dir").mkdir()
    target = parent / s["tname"]
    kind = s["kind"]
    if kind == "dir":
        target.mkdir()
        for what, name, content in s["entries"]:
            p = target / name
            if what == "file":
                p.write_bytes(content)
            elif what == "dir":
                p.mkdir()
                (p / "inner").write_bytes(content)
                (p / MARKER).write_bytes(b'{"tool": "omnicopter", "entries": []}')  # a nested marker lists nothing
            elif what == "link":
                os.symlink(
                    ["../sib-0", str(elsewhere), "missing", ".", str(elsewhere / "keep.txt")][len(content) % 5], p
                )
            else:
                os.mkfifo(p)
        if s["marker"] is not None:
            mk, data = s["marker"]
            if mk == "dir":
                (target / MARKER).mkdir()
            elif mk == "link":
                (elsewhere / "marker.json").write_bytes(data)
                os.symlink(elsewhere / "marker.json", target / MARKER)
            else:
                (target / MARKER).write_bytes(data)
    elif kind == "file":
        target.write_bytes(b"a file, never replaced")
    elif kind == "link_dir":
        os.symlink(elsewhere, target)
    elif kind == "link_file":
        os.symlink(elsewhere / "keep.txt", target)
    elif kind == "broken":
        os.symlink(root / "nowhere", target)
    elif kind == "fifo":
        os.mkfifo(target)
    key = _key(s["tname"])
    for i, lo in enumerate(s["leftovers"]):
        prefix = ".oc-old-" if lo == "old_dead" else ".oc-partial-"
        name = f"{prefix}{'fedcba987654' if lo == 'other_key' else key}-{i:08x}"
        p = parent / name
        if lo == "file":
            p.write_bytes(b"not a folder")
            continue
        p.mkdir()
        (p / "half-written").write_bytes(b"x")
        if lo != "no_marker":
            pid = {"live": LIVE_PID, "own": os.getpid()}.get(lo, DEAD_PID)
            (p / PARTIAL_MARKER).write_text(f"{pid}\n")
    form, base = s["form"], str(parent)
    text = {
        "plain": f"{base}/{s['tname']}",
        "slash": f"{base}/{s['tname']}/",
        "dot": f"{base}/{s['tname']}/.",
        "dot_prefix": f"{base}/./{s['tname']}",
        "double_slash": f"{base}//{s['tname']}",
        "via_dotdot": f"{base}/sub-dir/../{s['tname']}",
        "new_parents": f"{base}/new-1/new-2/{s['tname']}",
    }[form]
    regular = [target / e[1] for e in s["entries"] if e[0] == "file"]
    inputs = {
        "none": [],
        "inside": regular[:1],
        "parent": [parent / "sib-0"],
        "missing": [root / "missing.toml"],
        "None": [None],
    }[s["inputs"]]
    return text, inputs


def _snapshot(root: Path) -> dict:
    """Every entry under ``root``: kind and contents (links by their text; FIFOs never opened)."""
    snap = {}
    for dirpath, dirnames, filenames in os.walk(root, followlinks=False):
        for name in dirnames + filenames:
            p = os.path.join(dirpath, name)
            rel = os.path.relpath(p, root)
            mode = os.lstat(p).st_mode
            if stat.S_ISLNK(mode):
                snap[rel] = ("link", os.readlink(p))
            elif stat.S_ISDIR(mode):
                snap[rel] = ("dir",)
            elif stat.S_ISREG(mode):
                snap[rel] = ("file", Path(p).read_bytes())
            else:
                snap[rel] = ("other", stat.S_IFMT(mode))
    return snap


def _marker_lists(folder: str) -> set | None:
    """The names a folder's marker lists, read as docs/output-folders.md says (a regular file, not a link, holding
    a JSON object from omnicopter with a list of entries), or None."""
    path = Path(folder, MARKER)
    if path.is_symlink() or not path.is_file():
        return None
    try:
        doc = json.loads(path.read_bytes().decode("utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(doc, dict) or doc.get("tool") != "omnicopter" or not isinstance(doc.get("entries"), list):
        return None
    return {e for e in doc["entries"] if isinstance(e, str)}


def _replaceable(text: str, inputs) -> bool:
    """docs/output-folders.md's rule: absent, empty, or marked and holding nothing the marker does not list; never
    a file, a link, or a folder holding an input."""
    p = Path(text)
    real = os.path.realpath(p)
    for f in inputs:
        if f is not None and os.path.lexists(f) and Path(real) in Path(os.path.realpath(f)).parents:
            return False
    if os.path.islink(p):
        return False
    if not os.path.lexists(p):
        return True
    if not os.path.isdir(p):
        return False
    names = os.listdir(p)
    if not names:
        return True
    listed = _marker_lists(str(p))
    return listed is not None and all(n == MARKER or n in listed for n in names)


class _Boom(Exception):
    pass


def _under(rel: str, top: str) -> bool:
    return rel == top or rel.startswith(top + os.sep)


@fuzz(400)
@given(output_scenes())
def test_an_output_target_is_refused_untouched_or_written_whole(tmp_path_factory, scene):
    root = Path(os.path.realpath(tmp_path_factory.mktemp("target")))
    try:
        text, inputs = _build(root, scene)
        expect_ok = _replaceable(text, inputs)
        real_rel = os.path.relpath(os.path.realpath(Path(text)), root)
        parent_real = os.path.realpath(Path(text).parent)
        before = _snapshot(root)
        entered = False
        try:
            with output_directory(text, "fuzz", inputs) as tmp:
                entered = True
                assert Path(tmp).parent == Path(text).parent and Path(tmp).name.startswith(".oc-partial-")
                for name, content, nested in scene["written"]:
                    if nested:
                        (tmp / name).mkdir()
                        (tmp / name / "inner").write_bytes(content)
                    else:
                        (tmp / name).write_bytes(content)
                if scene["fail"]:
                    raise _Boom()
        except OutputFolderError as e:
            assert not expect_ok, f"refused a replaceable target: {e}"
            assert not entered and str(e).startswith("--out ")
            if all(name.isprintable() for _, name, _ in scene["entries"]):  # else: test_a_refusal_listing_...
                _one_line(str(e))
            assert _snapshot(root) == before  # refused: nothing changed, contents included
            with pytest.raises(OutputFolderError):
                check_output_target(text, inputs)
            return
        except _Boom:
            assert entered
        assert expect_ok, f"{text!r} was written over: {before}"
        after = _snapshot(root)
        # the killed writers' siblings of this target go; the live ones' and anything unmarked stay
        gone = set()
        if parent_real == str(root / "box" / "parent"):
            key = _key(Path(text).name)
            for rel, entry in before.items():
                name = os.path.basename(rel)
                if os.path.dirname(rel) == os.path.join("box", "parent") and entry == ("dir",):
                    if name.startswith((f".oc-partial-{key}-", f".oc-old-{key}-")):
                        marker = before.get(os.path.join(rel, PARTIAL_MARKER))
                        if marker is not None and marker[1].strip() in (
                            str(DEAD_PID).encode(),
                            str(os.getpid()).encode(),
                        ):
                            gone |= {k for k in before if _under(k, rel)}
        expected = {k: v for k, v in before.items() if k not in gone}
        if not scene["fail"]:
            expected = {k: v for k, v in expected.items() if not _under(k, real_rel)}
            expected[real_rel] = ("dir",)
            for name, content, nested in scene["written"]:
                if nested:
                    expected[os.path.join(real_rel, name)] = ("dir",)
                    expected[os.path.join(real_rel, name, "inner")] = ("file", content)
                else:
                    expected[os.path.join(real_rel, name)] = ("file", content)
            marker = after.pop(os.path.join(real_rel, MARKER), None)
            assert marker is not None and marker[0] == "file", after
            doc = json.loads(marker[1])
            assert doc["tool"] == "omnicopter" and doc["command"] == "fuzz"
            assert doc["entries"] == sorted(n for n, _, _ in scene["written"])
        created = {k for k in after.keys() - expected.keys()}
        # only the folders above the target that the path names and that did not exist (mkdir -p) are new
        assert all(after[k] == ("dir",) and _under(real_rel, k) for k in created), created
        assert {k: after[k] for k in after if k not in created} == expected
        assert not any(os.path.basename(k).startswith((".oc-partial-", ".oc-old-")) for k in created)
    finally:
        shutil.rmtree(root, ignore_errors=True)


#: Targets never written: only checked, each must be refused.
_CWD = os.getcwd()
NEVER_WRITTEN = st.one_of(
    st.tuples(
        st.sampled_from(["/", "//", "///", "/.", "/..", "/../..", _CWD, str(Path(_CWD).parent), "/dev/null", "/etc"]),
        st.sampled_from(["", "/", "//", "/."]),
    ).map("".join),
    st.tuples(
        st.sampled_from([".", "..", "./.", "../..", "x/..", "./..", "x/y/.."]), st.sampled_from(["", "/", "//"])
    ).map("".join),
    st.text(st.sampled_from(" \t\n\r\x0b\x0c"), max_size=4),  # blank
    # links (on Linux): refused as links, never followed
    st.sampled_from(
        [p for p in ("/proc/self", "/proc/self/cwd", "/dev/stdin", "/dev/fd") if os.path.islink(p)] or ["/"]
    ),
)


@fuzz(120)
@given(NEVER_WRITTEN)
def test_roots_the_current_folder_dots_blanks_devices_and_links_are_refused(target):
    with pytest.raises(OutputFolderError) as err:
        check_output_target(target)
    assert str(err.value).startswith("--out ")
    _one_line(str(err.value))


# ---- defects found by the probes: their own tests -------------------------------------------------------------
def test_a_target_below_a_regular_file_is_refused(tmp_path_factory):
    def body(example):
        file_name, rest = example
        root = Path(os.path.realpath(tmp_path_factory.mktemp("below-file")))
        try:
            (root / file_name).write_bytes(b"a file")
            text = os.path.join(str(root), file_name, *rest)
            before = _snapshot(root)
            with pytest.raises(OutputFolderError):
                check_output_target(text)
            assert _snapshot(root) == before
        finally:
            shutil.rmtree(root, ignore_errors=True)

    search(10, st.tuples(NAMES, st.lists(NAMES, min_size=1, max_size=2)), body)


def test_a_refusal_listing_a_name_with_a_control_character_stays_one_line(tmp_path_factory):
    def body(name):
        root = Path(os.path.realpath(tmp_path_factory.mktemp("control-names")))
        (root / "out").mkdir()
        (root / "out" / name).write_bytes(b"a user's file")
        with pytest.raises(OutputFolderError) as err:
            check_output_target(root / "out")
        _one_line(str(err.value))
        assert str(err.value).isprintable(), str(err.value)

    control = st.sampled_from(["\n", "\r", "\x1b", "\x85", "\u2028", "\x0b"])
    search(
        10, st.tuples(st.text(_NAME_CHARS, max_size=3), control, st.text(_NAME_CHARS, max_size=3)).map("".join), body
    )


def test_a_target_named_like_the_partial_marker_is_replaced(tmp_path_factory):
    def body(example):
        marked, written = example
        root = Path(os.path.realpath(tmp_path_factory.mktemp("partial-name")))
        target = root / PARTIAL_MARKER
        target.mkdir()
        if marked:  # an earlier output of this name
            (target / "old").write_bytes(b"x")
            (target / MARKER).write_text(json.dumps({"tool": "omnicopter", "entries": ["old"]}))
        with output_directory(target, "fuzz") as tmp:
            for name, content in written:
                (tmp / name).write_bytes(content)
        assert sorted(os.listdir(root)) == [PARTIAL_MARKER]
        assert sorted(os.listdir(target)) == sorted([MARKER, *(n for n, _ in written)])

    files = st.lists(
        st.tuples(st.sampled_from(["a", "log.csv", "run.json"]), CONTENT), max_size=2, unique_by=lambda e: e[0]
    )
    search(4, st.tuples(st.booleans(), files), body)


OS_REFUSED_NAMES = st.one_of(
    st.tuples(st.text(_NAME_CHARS, max_size=4), st.text(_NAME_CHARS, max_size=4)).map(lambda t: t[0] + "\x00" + t[1]),
    st.integers(256, 400).map(lambda n: "n" * n),
    st.integers(128, 200).map(lambda n: "\u00e9" * n),  # 256 bytes or more
    st.tuples(st.text(_NAME_CHARS, max_size=3), st.sampled_from(["\ud800", "\udfff"])).map("".join),
)


def test_a_name_the_file_system_cannot_hold_is_an_output_folder_error(tmp_path_factory):
    def body(name):
        root = Path(os.path.realpath(tmp_path_factory.mktemp("os-names")))
        with pytest.raises(OutputFolderError):
            check_output_target(os.path.join(str(root), name))
        assert os.listdir(root) == []

    search(12, OS_REFUSED_NAMES, body)


def test_a_marker_nested_too_deeply_is_refused(tmp_path_factory):
    def body(example):
        depth, opener, user_file = example
        root = Path(os.path.realpath(tmp_path_factory.mktemp("deep-marker")))
        target = root / "out"
        target.mkdir()
        (target / MARKER).write_text(opener * depth)
        if user_file:
            (target / "thesis.txt").write_text("years of work")
        before = _snapshot(root)
        with pytest.raises(OutputFolderError):
            check_output_target(target)
        assert _snapshot(root) == before

    search(8, st.tuples(st.integers(2000, 200_000), st.sampled_from(["[", '{"a":']), st.booleans()), body)


def test_a_fifo_for_a_marker_is_refused_without_waiting(tmp_path):
    target = tmp_path / "out"
    target.mkdir()
    fifo = target / MARKER
    os.mkfifo(fifo)
    outcome = []

    def check():
        try:
            check_output_target(target)
            outcome.append("accepted")
        except OutputFolderError:
            outcome.append("refused")
        except BaseException as exc:  # reported below
            outcome.append(repr(exc))

    thread = threading.Thread(target=check, daemon=True)
    thread.start()
    thread.join(2)
    hung = thread.is_alive()
    if hung:  # let it go: a writer that opens and closes the FIFO ends the read
        os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))
        thread.join(5)
    assert not hung, "check_output_target waited on the FIFO"
    assert outcome == ["refused"]


@pytest.mark.skipif(not os.path.exists("/proc/self/status"), reason="caps the child's memory by /proc/self/status")
def test_a_marker_linked_to_an_endless_device_is_refused(tmp_path):
    target = tmp_path / "out"
    target.mkdir()
    (target / MARKER).symlink_to("/dev/zero")
    # in a child whose address space is capped 512 MiB above what it uses: the read cannot take the machine's memory
    code = textwrap.dedent(
        f"""
        import resource, re
        from omnicopter.output_folder import check_output_target, OutputFolderError
        kb = int(re.search(r"VmSize:\\s+(\\d+)", open("/proc/self/status").read()).group(1))
        cap = kb * 1024 + 512 * 2**20
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
        try:
            check_output_target({str(target)!r})
            print("accepted")
        except OutputFolderError:
            print("refused")
        except BaseException as exc:
            print(type(exc).__name__)
        """
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert res.stdout.strip() == "refused", (res.stdout, res.stderr[-500:])


# =====================================================================================================================
# 2. API arguments
# =====================================================================================================================
NAN, INF = math.nan, math.inf
# fmt: off
_HOSTILE_LIST = [
    NAN, INF, -INF, 1e308, -1e308, 3.5e38, -3.5e38, 5e-324, -0.0, 0, -1, -(2**31), 2**31, 2**63, 2**64, -(2**63),
    True, False, None, "", "1", "nan", "m1", "0x10", b"1", 1j, 1.5, 0.5, -2.5,
    np.float32("nan"), np.float64(INF), np.float16(1), np.int64(-1), np.int8(1), np.uint64(2**64 - 1),
    np.bool_(True), np.array(1.0), np.array([1.0]), np.zeros(0), np.array(["a"]), [], [1, 2], [[1.0]], {}, {"a": 1},
    (), (1,), object(), Path("x"), range(3),
]
# fmt: on
#: Tried for every argument before the drawn values: one of each kind of mistake.
CLASSIC_HOSTILE = [NAN, INF, 1e308, -1, 2**64, 1.5, True, None, "", [1, 2], np.array([1.0]), object()]
#: Integers: small, around C's limits, huge, but never the range where a count would be valid and costly
#: (n = 10**6 runs would be allowed and take gigabytes).
HOSTILE_INTS = st.one_of(st.integers(-10, 20), st.integers(2**31 - 2, 2**80), st.integers(-(2**80), -10))
HOSTILE_NUMBERS = st.one_of(st.floats(), HOSTILE_INTS, st.sampled_from([NAN, INF, -INF, 1e308, 3.5e38, 5e-324, True]))
HOSTILE = st.one_of(
    st.sampled_from(_HOSTILE_LIST),
    HOSTILE_NUMBERS,
    st.text(max_size=6).filter(lambda s: "/" not in s and not s.endswith(".toml")),
    st.lists(HOSTILE_NUMBERS, max_size=9),
    st.lists(st.lists(st.floats(-10, 10), max_size=9), max_size=4),
)


def vectors(n: int, lo: float, hi: float):
    """Lists of about ``n`` numbers: mostly plausible, some with one hostile element, some of the wrong length."""
    good = st.floats(lo, hi)
    return st.one_of(
        st.lists(good, min_size=n, max_size=n),
        st.tuples(
            st.lists(good, min_size=n, max_size=n),
            st.integers(0, n - 1),
            st.one_of(HOSTILE_NUMBERS, st.sampled_from(_HOSTILE_LIST)),
        ).map(lambda t: t[0][: t[1]] + [t[2]] + t[0][t[1] + 1 :]),
        st.lists(good, min_size=0, max_size=2 * n + 1).filter(lambda v: len(v) != n),
        st.lists(good, min_size=n, max_size=n).map(np.array),
    )


def _finite(*arrays) -> None:
    for a in arrays:
        a = np.asarray(a, dtype=float)
        assert np.all(np.isfinite(a)), f"an accepted call returned non-finite values: {a}"


def _check_result(r) -> None:
    for name, column in r.data.items():
        if column.dtype.kind == "f":
            assert np.all(np.isfinite(column)), f"log column {name} holds NaN or infinity"


def _check_obs(o) -> None:
    _finite(*(getattr(o, name) for name in o.__slots__))


SHORT = load_scenario("hover").replace(duration_s=0.01)
V = load_vehicle("stevens2012")


def _simulate(**kw):
    r = oc.simulate(kw.pop("vehicle", V), kw.pop("scenario", SHORT), **kw)
    _check_result(r)


def _simulator(**kw):
    from omnicopter.stepping import Simulator

    s = Simulator(kw.pop("vehicle", V), kw.pop("scenario", "hover"), **{"duration_s": 0.02, **kw})
    _check_obs(s.step([500.0] * 5))
    _finite(s.state)
    return s


def _batch(**kw):
    from omnicopter.stepping import BatchSimulator

    b = BatchSimulator(kw.pop("vehicle", V), kw.pop("scenario", "hover"), **{"n": 2, "duration_s": 0.02, **kw})
    _finite(b.step(np.full((b.n, 5), 500.0)), b.state)
    return b


def _sim_step(command=None, ticks=1):
    s = _simulator()
    _check_obs(s.step([500.0] * 5 if command is None else command, ticks=ticks))
    _finite(s.state)


def _batch_call(method, **kw):
    b = _batch(n=3)
    out = getattr(b, method)(**kw)
    if out is not None:
        _finite(out)
    _finite(b.observe(), b.state)


def _len(v) -> int:
    """How many seeds an index of ``v`` needs (so that a refusal is the index's)."""
    try:
        return len(v)
    except TypeError:
        return 1


def _allocate(wrench=(0.0, 0.0, -10.0, 0.0, 0.0, 0.0), **kw):
    from omnicopter.controllers import allocate

    a = allocate(kw.pop("vehicle", V), wrench, **kw)
    _finite(a.rotor_speeds_rad_s, a.fan_angles_rad, a.wrench_achieved, a.lateral_scale)


def _env(**kw):
    import omnicopter.gym as og

    e = og.OmnicopterEnv(**{"max_episode_s": 0.1, **kw})
    obs, _ = e.reset(seed=1)
    _finite(obs)
    obs, reward, *_ = e.step(np.zeros(e.action_space.shape))
    _finite(obs, reward)
    return e


def _env_call(method, value):
    e = _env()
    if method == "reset":
        obs, _ = e.reset(seed=value)
        _finite(obs)
    else:
        obs, reward, *_ = e.step(value)
        _finite(obs, reward)


def _vec(**kw):
    import omnicopter.gym as og

    e = og.OmnicopterVectorEnv(**{"num_envs": 2, "max_episode_s": 0.1, **kw})
    obs, _ = e.reset(seed=1)
    obs, reward, *_ = e.step(np.zeros(e.action_space.shape))
    _finite(obs, reward)


def _vec_call(method, value):
    import omnicopter.gym as og

    e = og.OmnicopterVectorEnv(2, max_episode_s=0.1)
    e.reset(seed=1)
    if method == "reset":
        obs, _ = e.reset(seed=value)
        _finite(obs)
    else:
        obs, reward, *_ = e.step(value)
        _finite(obs, reward)


def _names(prefix: str, *more):
    """Plausible values of a name argument: the right ones, near misses, and text."""
    return st.one_of(st.sampled_from([*more, prefix.upper(), prefix + " ", "x"]), st.text(max_size=5))


_NOT_BUILTIN = st.text(max_size=8).filter(
    lambda s: "/" not in s and not s.endswith(".toml") and s not in oc.builtin_vehicles() + oc.builtin_scenarios()
)


def _xfail(reason: str):
    return pytest.mark.xfail(strict=True, reason=reason)


_DURATIONS = st.one_of(st.floats(1e-4, 0.05), st.sampled_from([2**64 + 1, 10**30, 1e-300]))
#: (id, call taking the drawn value, the argument's name, extra plausible values, defect mark or None)
API_CASES = [
    ("simulate-vehicle", lambda v: _simulate(vehicle=v), "vehicle", _NOT_BUILTIN, None),
    ("simulate-scenario", lambda v: _simulate(scenario=v), "scenario", _NOT_BUILTIN, None),
    (
        "simulate-controller",
        lambda v: _simulate(controller=v),
        "controller",
        _names("pd", "pd", "lqr", "lyapunov"),
        None,
    ),
    ("simulate-seed", lambda v: _simulate(seed=v), "seed", st.integers(0, 2**64 - 1), None),
    ("simulate-gains", lambda v: _simulate(gains=v), "gains", st.none(), None),
    ("simulate-noise", lambda v: _simulate(noise=v), "noise", st.booleans(), None),
    ("simulate-disturbance", lambda v: _simulate(disturbance=v), "disturbance", st.booleans(), None),
    ("simulate-actuators", lambda v: _simulate(actuators=v), "actuators", _names("lag", "ideal", "lag", "esc"), None),
    ("simulate-progress", lambda v: _simulate(progress=v), "progress", st.booleans(), None),
    ("simulate-record_ticks", lambda v: _simulate(record_ticks=v), "record_ticks", st.integers(0, 3), None),
    (
        "simulate-precision",
        lambda v: _simulate(precision=v),
        "precision",
        _names("float32", "float32", "float64"),
        None,
    ),
    ("simulate-mode", lambda v: _simulate(mode=v), "mode", _names("m1", "m1", "m2"), None),
    ("simulate-pd_kp", lambda v: _simulate(pd_kp=v), "pd_kp", vectors(3, -10, 1e4), None),
    ("simulate-pos_kd", lambda v: _simulate(pos_kd=v), "pos_kd", vectors(3, -10, 1e4), None),
    (
        "simulate-integral_max_m_s2",
        lambda v: _simulate(integral_max_m_s2=v),
        "integral_max_m_s2",
        st.floats(-1.0, 20.0),
        None,
    ),
    ("Simulator-seed", lambda v: _simulator(seed=v), "seed", st.integers(0, 2**64 - 1), None),
    ("Simulator-mode", lambda v: _simulator(mode=v), "mode", _names("m1", "m1", "m2"), None),
    ("Simulator-command", lambda v: _simulator(command=v), "command", _names("rotors", "rotors"), None),
    ("Simulator-duration_s", lambda v: _simulator(duration_s=v), "duration_s", _DURATIONS, None),
    (
        "Simulator.step-command",
        lambda v: _sim_step(command=v),
        "command",
        vectors(5, 0.0, 1e3),
        None,
    ),
    ("Simulator.step-ticks", lambda v: _sim_step(ticks=v), "ticks", st.integers(0, 10**6), None),
    ("Simulator.reset-seed", lambda v: _check_obs(_simulator().reset(seed=v)), "seed", st.integers(0, 2**64 - 1), None),
    ("BatchSimulator-n", lambda v: _batch(n=v), "n", st.integers(1, 17), None),
    ("BatchSimulator-seed", lambda v: _batch(seed=v), "seed", st.integers(0, 2**64 - 1), None),
    ("BatchSimulator-mode", lambda v: _batch(mode=v), "mode", _names("m1", "m1", "m2"), None),
    ("BatchSimulator-command", lambda v: _batch(command=v), "command", _names("rotors", "rotors"), None),
    ("BatchSimulator-duration_s", lambda v: _batch(duration_s=v), "duration_s", _DURATIONS, None),
    ("BatchSimulator-threads", lambda v: _batch(threads=v), "threads", st.integers(1, 4), None),
    (
        "BatchSimulator.step-commands",
        lambda v: _batch_call("step", commands=v),
        "commands",
        st.lists(vectors(5, 0.0, 1e3), min_size=3, max_size=3),
        None,
    ),
    (
        "BatchSimulator.step-ticks",
        lambda v: _batch_call("step", commands=np.full((3, 5), 500.0), ticks=v),
        "ticks",
        st.integers(0, 10**6),
        None,
    ),
    (
        "BatchSimulator.step-observe",
        lambda v: _batch_call("step", commands=np.full((3, 5), 500.0), observe=v),
        "observe",
        st.booleans(),
        None,
    ),
    (
        "BatchSimulator.reset-seeds",
        lambda v: _batch_call("reset", seeds=v),
        "seeds",
        st.lists(st.integers(0, 2**64 - 1), min_size=3, max_size=3),
        None,
    ),
    ("BatchSimulator.reset-x0", lambda v: _batch_call("reset", x0=v), "x0", vectors(21, -1.0, 1.0), None),
    (
        "BatchSimulator.reset_runs-index",
        lambda v: _batch_call("reset_runs", index=v, seeds=[1] * _len(v)),
        "index",
        st.lists(st.integers(-1, 3), max_size=3),
        None,
    ),
    (
        "BatchSimulator.reset_runs-seeds",
        lambda v: _batch_call("reset_runs", index=[1], seeds=v),
        "seeds",
        st.lists(st.integers(0, 2**64 - 1), min_size=1, max_size=1),
        None,
    ),
    ("allocate-vehicle", lambda v: _allocate(vehicle=v), "vehicle", _NOT_BUILTIN, None),
    ("allocate-wrench_B", lambda v: _allocate(wrench=v), "wrench_B", vectors(6, -1e3, 1e3), None),
    ("allocate-mode", lambda v: _allocate(mode=v), "mode", _names("m2", "m1", "m2"), None),
    (
        "allocate-fan_angles_rad",
        lambda v: _allocate(fan_angles_rad=v),
        "fan_angles_rad",
        vectors(3, 0.0, 3.0),
        None,
    ),
]
if HAS_GYM:
    _ACTIONS = st.one_of(vectors(5, -2.0, 2.0), st.sampled_from([[1e200, 0.0, 0.0, 0.0, 0.0], [-1e160] * 5]))
    API_CASES += [
        ("Env-task", lambda v: _env(task=v), "task", _names("hover", "hover", "waypoint"), None),
        ("Env-vehicle", lambda v: _env(vehicle=v), "vehicle", _NOT_BUILTIN, None),
        ("Env-scenario", lambda v: _env(scenario=v), "scenario", _NOT_BUILTIN, None),
        ("Env-action", lambda v: _env(action=v), "action", _names("rotors", "rotors", "controls"), None),
        ("Env-mode", lambda v: _env(mode=v), "mode", _names("m1", "m1", "m2"), None),
        (
            "Env-control_hz",
            lambda v: _env(control_hz=v),
            "control_hz",
            st.sampled_from([5e-324, 1e-310, 50.0, 250.0, 7.0]),
            None,
        ),
        ("Env-max_episode_s", lambda v: _env(max_episode_s=v), "max_episode_s", st.floats(1e-3, 1.0), None),
        (
            "VectorEnv-max_episode_s",
            lambda v: _vec(max_episode_s=v),
            "max_episode_s",
            st.floats(1e-3, 1.0),
            None,
        ),
        ("Env-observe", lambda v: _env(observe=v), "observe", _names("state", "state", "sensors"), None),
        ("Env.reset-seed", lambda v: _env_call("reset", v), "seed", st.integers(0, 2**64 - 1), None),
        ("Env.step-action", lambda v: _env_call("step", v), "action", _ACTIONS, None),
        (
            "VectorEnv-num_envs",
            lambda v: _vec(num_envs=v),
            "num_envs",
            st.integers(1, 17),
            None,
        ),
        ("VectorEnv-threads", lambda v: _vec(threads=v), "threads", st.integers(1, 4), None),
        (
            "VectorEnv-autoreset_mode",
            lambda v: _vec(autoreset_mode=v),
            "autoreset_mode",
            st.sampled_from(["next_step"]),
            None,
        ),
        (
            "VectorEnv-control_hz",
            lambda v: _vec(control_hz=v),
            "control_hz",
            st.sampled_from([5e-324, 1e-310, 50.0, 25]),
            None,
        ),
        ("VectorEnv.reset-seed", lambda v: _vec_call("reset", v), "seed", st.integers(0, 2**64 - 1), None),
        (
            "VectorEnv.step-actions",
            lambda v: _vec_call("step", v),
            "actions",
            st.lists(_ACTIONS, min_size=2, max_size=2),
            None,
        ),
    ]
_CASES = {c[0]: c for c in API_CASES}
#: The values that showed a case's defect (now fixed), tried every time: a regression need not wait for a lucky draw.
TRIGGERS = {
    "Env-control_hz": [5e-324],
    "VectorEnv-control_hz": [5e-324],
    "Env.step-action": [[1e200, 0.0, 0.0, 0.0, 0.0]],
    "VectorEnv.step-actions": [[[1e200, 0.0, 0.0, 0.0, 0.0], [0.0] * 5]],
    "allocate-fan_angles_rad": [[1e308, 0.0, 0.0]],
    "simulate-integral_max_m_s2": [np.array(1.0)],
}


@pytest.mark.parametrize(
    "case", [pytest.param(c[0], marks=[c[4]] if c[4] else []) for c in API_CASES], ids=[c[0] for c in API_CASES]
)
def test_a_hostile_argument_works_or_is_refused_naming_it(case):
    _, call, name, plausible, _ = _CASES[case]

    def body(value):
        try:
            call(value)
        except (ValueError, TypeError, OmnicopterError) as e:
            if isinstance(e, InputFileError) and isinstance(value, os.PathLike) and e.file == os.fspath(value):
                return  # a path: the error names the file, as for a file given on the command line
            assert name in str(e), f"{type(e).__name__} for {name}={value!r} does not name it: {e}"

    search(15, st.one_of(HOSTILE, plausible), body, fixed=CLASSIC_HOSTILE + TRIGGERS.get(case, []))


def test_controls_the_allocation_overflows_on_are_refused_or_fly_finite():
    from omnicopter.stepping import Simulator

    def body(U):
        s = Simulator(V, "hover", command="controls", duration_s=0.02)
        try:
            o = s.step(U)
        except ValueError as e:
            assert "command" in str(e)
            return
        _check_obs(o)
        _finite(s.state)

    search(
        25,
        st.lists(st.one_of(st.floats(-3.4e38, 3.4e38), st.sampled_from([3e38, -3e38, 1e20])), min_size=4, max_size=4),
        body,
    )


# =====================================================================================================================
# 3. Generated C
# =====================================================================================================================
TRIGRAPHS = {"=": "#", "(": "[", "/": "\\", ")": "]", "'": "^", "<": "{", "!": "|", ">": "}", "-": "~"}
#: What user text could bring into a comment: ends and starts of comments, trigraphs, splices, directives.
# fmt: off
FRAGMENTS = [
    "*/", "/*", "//", "*", "/", "??/", "??=", "??", "?", "\\", "\\\n", "\n", "\r", "\t", "#", "#error x",
    "#define OC_GEN_ATTITUDE_HZ 1", "\x00", "\x7f", "\u2028", "\u00e9", "\U0001f600", "\ud800", '"', "'", " ",
]
# fmt: on
HOSTILE_TEXT = st.one_of(
    st.text(max_size=40),
    st.text(
        st.characters(min_codepoint=0, max_codepoint=0x10FFFF, blacklist_categories=()), max_size=20
    ),  # surrogates too
    st.lists(st.one_of(st.sampled_from(FRAGMENTS), st.text(max_size=3)), max_size=10).map("".join),
)


def _c_phases(text: str) -> str:
    """Translation phases 1 and 2 of C (trigraphs, then backslash-newline splices): what the compiler scans."""
    out, i = [], 0
    while i < len(text):
        if text.startswith("??", i) and i + 2 < len(text) and text[i + 2] in TRIGRAPHS:
            out.append(TRIGRAPHS[text[i + 2]])
            i += 3
        else:
            out.append(text[i])
            i += 1
    return "".join(out).replace("\\\n", "")


@fuzz(1500)
@given(HOSTILE_TEXT, st.sampled_from([" ", ": ", " * Vehicle: ", " ("]), st.sampled_from(["\n", " (", "), mass", " "]))
def test_comment_text_never_leaves_its_comment_or_its_line(text, before, after):
    from omnicopter.export import c_comment_text

    safe = c_comment_text(text)
    assert all(0x20 <= ord(ch) < 0x7F for ch in safe)  # one line of printable ASCII
    for token in ("*/", "/*", "??"):
        assert token not in safe
    if text.isascii() and text.isprintable() and not any(t in text for t in ("\\", "*/", "/*", "??")):
        assert safe == text
    # as the header puts it: the comment opened before, closed after; as the compiler sees it after phases 1-2
    comment = _c_phases("/*" + before + safe + after + " */\nint after_the_comment;\n")
    end = comment.find("*/")
    assert comment[end:] == "*/\nint after_the_comment;\n", comment
    assert "/*" not in comment[2:end]  # no nested opening (-Wcomment)


def _cc_flags(gen: Path) -> list[str]:
    # as firmware/Makefile builds the APM2 image (tests/test_generated_c.py)
    return ["-std=c99", "-Wall", "-Wextra", f"-I{ROOT / 'core' / 'fc'}", f"-I{gen}", f"-I{ROOT / 'firmware' / 'apm2'}"]


def _compiled(header: str, gen: Path) -> str:
    """firmware/apm2/params.c compiled against ``header`` (no diagnostic allowed); the header's preprocessed code."""
    gen.mkdir(parents=True, exist_ok=True)
    (gen / "oc_params_generated.h").write_text(header)
    res = subprocess.run(
        [CC, "-fsyntax-only", *_cc_flags(gen), str(ROOT / "firmware" / "apm2" / "params.c")],
        capture_output=True,
        text=True,
    )
    assert res.returncode == 0 and not res.stderr, res.stderr
    pre = subprocess.run(
        [CC, "-E", "-P", *_cc_flags(gen), str(gen / "oc_params_generated.h")], capture_output=True, text=True
    )
    assert pre.returncode == 0, pre.stderr
    return pre.stdout


def _hover_controller(vehicle):
    return load_scenario("hover").flight_controller(vehicle)


@functools.cache
def _plain_code(tmp: Path) -> str:
    from omnicopter.export import flight_params_header

    return _compiled(flight_params_header(_hover_controller(V), "omnicopter export-gains"), tmp / "plain")


needs_cc = pytest.mark.skipif(CC is None, reason="no host C compiler (cc)")


@needs_cc
@fuzz(20)
@given(HOSTILE_TEXT, HOSTILE_TEXT, st.one_of(st.none(), HOSTILE_TEXT), HOSTILE_TEXT)
def test_drawn_names_descriptions_paths_and_commands_compile_to_the_plain_code(
    tmp_path_factory, name, description, path, command
):
    from omnicopter.export import flight_params_header

    base = tmp_path_factory.getbasetemp() / "fuzz-c"
    source = None if path is None else f"/tmp/{path}/v.toml"
    vehicle = dataclasses.replace(V, name=name, description=description, source_file=source)
    header = flight_params_header(_hover_controller(vehicle), command)
    code = _compiled(header, base / "drawn")
    assert code == _plain_code(base)
    lines = header.splitlines()
    assert lines[0].startswith("/* Generated by omnicopter") and lines[lines.index(" */") + 1].startswith("#ifndef")


_C_NAMES = [
    "OC_FLIGHT_H",
    "OC_FLIGHT_PARAMS",
    "oc_flight_params",
    "OC_GEN_ATTITUDE_HZ",
    "static",
    "float",
    "const",
    "int",
]


@needs_cc
def test_any_guard_is_refused_naming_it_or_compiles_to_the_plain_code(tmp_path_factory):
    from omnicopter.export import flight_params_header

    base = tmp_path_factory.getbasetemp()

    def body(guard):
        try:
            header = flight_params_header(_hover_controller(V), "omnicopter export-gains", guard=guard)
        except (ValueError, TypeError) as e:
            assert "guard" in str(e), e
            return
        assert _compiled(header, base / "fuzz-guard") == _plain_code(base / "fuzz-c")

    identifiers = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,12}", fullmatch=True)
    search(10, st.one_of(st.sampled_from(_C_NAMES), identifiers, HOSTILE), body)


# =====================================================================================================================
# 4. Run-folder readers
# =====================================================================================================================
#: Rows kept in the small copy of the run that most examples damage (reading and replaying it is quick).
ROWS = 120


@pytest.fixture(scope="module")
def run_bases(tmp_path_factory):
    """A hover run as ``omnicopter run`` writes it, and a copy with its log cut to ROWS rows."""
    d = tmp_path_factory.mktemp("fuzz-run")
    full = d / "run"
    res = run_cli("run", "hover", "--no-plots", "--quiet", "--out", str(full))
    assert res.returncode == 0, res.stderr
    small = d / "small"
    shutil.copytree(full, small)
    pq.write_table(pq.read_table(small / "log.parquet").slice(0, ROWS), small / "log.parquet")
    lines = (small / "log.csv").read_text().splitlines(keepends=True)
    (small / "log.csv").write_text("".join(lines[: ROWS + 1]))
    (small / "log.mcap").unlink(missing_ok=True)
    assert len(oc.SimResult.load(small).t) == ROWS
    return {"full": full, "small": small}


@pytest.fixture(scope="module")
def mc_base(tmp_path_factory):
    """A Monte Carlo of three runs (summary.json, runs.parquet, paths.parquet for the replay page)."""
    d = tmp_path_factory.mktemp("fuzz-mc")
    out = d / "mc"
    res = run_cli("montecarlo", "hover", "-n", "3", "--quiet", "--out", str(out))
    assert res.returncode == 0, res.stderr
    for png in out.glob("*.png"):
        png.unlink()
    return out


def _read_run(d: Path, mcap: bool = False) -> None:
    from omnicopter import replay

    r = oc.SimResult.load(d)
    r.vehicle()
    replay.write(d)
    if mcap and HAS_MCAP:
        from omnicopter import mcap_log

        mcap_log.write(oc.SimResult.load(d), d / "log.mcap")


def _read_mc(d: Path) -> None:
    from omnicopter import replay
    from omnicopter.results import load_summary

    load_summary(d)
    replay.write(d)


def _loads_or_names(read, d: Path, damaged: Path) -> None:
    """``read(d)`` works, or raises InputFileError naming the damaged file, on one line."""
    try:
        read(d)
    except InputFileError as e:
        assert str(damaged) in str(e), f"the error does not name {damaged.name}: {e}"
        _one_line(str(e))


def _fresh(tmp_path_factory, base: Path) -> Path:
    d = tmp_path_factory.mktemp("damaged") / base.name
    shutil.copytree(base, d)
    return d


# ---- the damage ------------------------------------------------------------------------------------------------
# fmt: off
GARBAGE = st.one_of(
    st.binary(min_size=1, max_size=16),
    st.sampled_from([b"\x00", b"\xff\xfe", b"NaN", b"1e999", b",", b"\n", b"\r\n", b"{", b"[", b'"', b"\\", b"-",
                     b"\xef\xbb\xbf"]),
)
# fmt: on


@st.composite
def byte_damage(draw, data: bytes):
    """1 to 3 edits of the bytes: a bit flipped, a byte set, cut at any point, garbage inserted, a range deleted or
    repeated; positions anywhere, or near the end (a Parquet footer)."""
    b = bytearray(data)
    for op in draw(
        st.lists(st.sampled_from(["flip", "set", "truncate", "insert", "delete", "repeat"]), min_size=1, max_size=3)
    ):
        n = len(b)
        pos = draw(st.one_of(st.integers(0, n), st.integers(max(0, n - 600), n)))
        if op == "flip" and pos < n:
            b[pos] ^= 1 << draw(st.integers(0, 7))
        elif op == "set" and pos < n:
            b[pos] = draw(st.integers(0, 255))
        elif op == "truncate":
            del b[pos:]
        elif op == "insert":
            b[pos:pos] = draw(GARBAGE)
        elif op == "delete":
            del b[pos : pos + draw(st.integers(1, 64))]
        elif op == "repeat":
            b[pos:pos] = b[pos : pos + draw(st.integers(1, 64))]
    return bytes(b)


#: Deep nesting is put in as text (json.dumps itself refuses to nest that deep).
DEEP = "\x00deep\x00"
JSON_SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**500), 10**500),  # beyond float's range too (refused, naming the file: test_huge_integers_...)
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([1e308, -1e308, 5e-324, -0.0, 0, -1, 2**63, 2**64, "", "float64", "stevens2012", DEEP]),
    st.text(max_size=8),
)
JSON_VALUES = st.recursive(
    JSON_SCALARS,
    lambda inner: st.one_of(st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=3)),
    max_leaves=8,
)


def _json_paths(doc, prefix=()) -> list[tuple]:
    out = []
    items = doc.items() if isinstance(doc, dict) else enumerate(doc) if isinstance(doc, list) else ()
    for k, v in items:
        out.append((*prefix, k))
        if len(prefix) < 5:
            out += _json_paths(v, (*prefix, k))
    return out


def _at(doc, path):
    for k in path:
        doc = doc[k]
    return doc


@st.composite
def json_damage(draw, doc: dict):
    """The document with 1 to 4 values replaced by values of any JSON type (NaN, infinities, huge numbers, deep
    nesting), keys deleted or added, then written out; at times its text damaged as bytes too."""
    doc = json.loads(json.dumps(doc))
    for _ in range(draw(st.integers(1, 4))):
        paths = _json_paths(doc)
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        parent, key = _at(doc, path[:-1]), path[-1]
        op = draw(st.sampled_from(["replace", "replace", "replace", "delete", "add", "wrap"]))
        if op == "delete":
            del parent[key]
        elif op == "add" and isinstance(parent, dict):
            parent[draw(st.text(max_size=8))] = draw(JSON_VALUES)
        elif op == "wrap":
            parent[key] = draw(st.sampled_from([[parent[key]], {"value": parent[key]}, str(parent[key])[:50]]))
        else:
            parent[key] = draw(JSON_VALUES)
    depth = draw(st.sampled_from([1, 2, 50, 500, 990, 2000, 100_000]))
    opener = draw(st.sampled_from(["[", '{"a":']))
    closer = "]" if opener == "[" else "}"
    text = json.dumps(doc, allow_nan=True).replace(json.dumps(DEEP), opener * depth + "1" + closer * depth)
    data = text.encode("utf-8", "surrogatepass")
    if draw(st.integers(0, 4)) == 0:
        data = draw(byte_damage(data))
    return data


_HUGE = 1.7e308  # finite values up to float's largest: beyond float32's, the replay refuses them naming the log
CELLS = st.one_of(
    st.sampled_from(
        [NAN, INF, -INF, _HUGE, -_HUGE, 1e160, 1e305, 0.0, -0.0, -1.0, 1.5, 2**40, -(2**40), None, "1", "x"]
    ),
    st.floats(-_HUGE, _HUGE),
)


def _column_values(column, rows, value):
    """``column`` (a pyarrow column) with ``rows`` set to ``value``: of the type pyarrow infers (an integer column
    with a fraction becomes float, with a huge integer int64), or text when ``value`` is text."""
    values = column.to_pylist()
    for r in rows:
        values[r] = value
    try:
        return pa.array(values)
    except (pa.ArrowException, OverflowError):  # text among numbers: the column becomes text
        return pa.array([None if v is None else str(v) for v in values])


@st.composite
def parquet_damage(draw, data: bytes):
    """A log with cells set to NaN, infinities, huge numbers, fractions in integer columns, nulls or text; columns
    dropped, repeated or retyped; rows cut, repeated or reordered; or its bytes damaged."""
    if draw(st.integers(0, 2)) == 0:
        return draw(byte_damage(data))
    table = pq.read_table(pa.BufferReader(data))
    for _ in range(draw(st.integers(1, 3))):
        if table.num_columns == 0 or table.num_rows == 0:
            break
        i = draw(st.integers(0, table.num_columns - 1))
        name, column = table.column_names[i], table.column(i)
        op = draw(st.sampled_from(["cell", "cell", "cell", "drop", "repeat", "text", "rows", "reorder"]))
        if op == "cell":
            rows = draw(st.lists(st.integers(0, table.num_rows - 1), min_size=1, max_size=3))
            table = table.set_column(i, name, _column_values(column, rows, draw(CELLS)))
        elif op == "drop":
            table = table.remove_column(i)
        elif op == "repeat":
            table = table.append_column(name, column)
        elif op == "text":
            table = table.set_column(i, name, pa.array([str(v) for v in column.to_pylist()]))
        elif op == "rows":
            table = table.slice(draw(st.integers(0, table.num_rows)), draw(st.integers(0, table.num_rows)))
        else:
            order = list(draw(st.permutations(range(min(table.num_rows, 6)))))
            table = table.take(order + list(range(len(order), table.num_rows)))
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    return sink.getvalue().to_pybytes()


# fmt: off
CSV_TOKENS = st.one_of(
    st.sampled_from(["nan", "NaN", "inf", "-inf", "1e999", "", " ", "abc", "0x1p3", "1e100", "1e305", "-0", "+5", "1_0",
                     "\u0661", "1,2", '"1"', "1.5", "70000", "-1"]),
    st.text(max_size=6),
    st.floats(-_HUGE, _HUGE).map(repr),
)
# fmt: on


@st.composite
def csv_damage(draw, data: bytes):
    """A CSV log with cells replaced by other text (NaN, infinities, words, hex, separators), lines deleted,
    repeated, blanked or swapped, the header's names changed; or its bytes damaged."""
    if draw(st.integers(0, 2)) == 0:
        return draw(byte_damage(data))
    lines = data.decode("utf-8").split("\n")
    for _ in range(draw(st.integers(1, 3))):
        i = draw(st.integers(0, len(lines) - 1))
        op = draw(st.sampled_from(["cell", "cell", "cell", "delete", "repeat", "blank", "swap", "crlf"]))
        if op == "cell":
            cells = lines[i].split(",")
            cells[draw(st.integers(0, max(0, len(cells) - 1)))] = draw(CSV_TOKENS)
            lines[i] = ",".join(cells)
        elif op == "delete":
            del lines[i]
        elif op == "repeat":
            lines.insert(i, lines[i])
        elif op == "blank":
            lines.insert(i, draw(st.sampled_from(["", " ", ",", "#"])))
        elif op == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        else:
            lines = [line + "\r" for line in lines]
        if not lines:
            break
    return "\n".join(lines).encode("utf-8", "surrogatepass")


# ---- the invariant, file by file -------------------------------------------------------------------------------
@fuzz(150)
@given(data=st.data())
def test_a_damaged_run_json_loads_or_is_refused_naming_it(tmp_path_factory, run_bases, data):
    d = _fresh(tmp_path_factory, run_bases["small"])
    doc = json.loads((d / "run.json").read_text())
    (d / "run.json").write_bytes(data.draw(json_damage(doc)))
    _loads_or_names(_read_run, d, d / "run.json")
    shutil.rmtree(d.parent)


@fuzz(120)
@given(data=st.data())
def test_a_damaged_parquet_log_loads_or_is_refused_naming_it(tmp_path_factory, run_bases, data):
    d = _fresh(tmp_path_factory, run_bases["small"])
    (d / "log.parquet").write_bytes(data.draw(parquet_damage((d / "log.parquet").read_bytes())))
    _loads_or_names(lambda folder: _read_run(folder, mcap=True), d, d / "log.parquet")
    shutil.rmtree(d.parent)


@fuzz(100)
@given(data=st.data())
def test_a_damaged_csv_log_loads_or_is_refused_naming_it(tmp_path_factory, run_bases, data):
    d = _fresh(tmp_path_factory, run_bases["small"])
    (d / "log.parquet").unlink()  # the CSV is read only without the Parquet log
    (d / "log.csv").write_bytes(data.draw(csv_damage((d / "log.csv").read_bytes())))
    _loads_or_names(lambda folder: _read_run(folder, mcap=True), d, d / "log.csv")
    shutil.rmtree(d.parent)


@fuzz(150)
@given(data=st.data())
def test_a_damaged_summary_json_loads_or_is_refused_naming_it(tmp_path_factory, mc_base, data):
    d = _fresh(tmp_path_factory, mc_base)
    doc = json.loads((d / "summary.json").read_text())
    (d / "summary.json").write_bytes(data.draw(json_damage(doc)))
    _loads_or_names(_read_mc, d, d / "summary.json")
    shutil.rmtree(d.parent)


_CLI_FILES = ["run.json", "log.parquet", "log.csv", "summary.json"]


@fuzz(8)
@given(st.sampled_from(_CLI_FILES), st.sampled_from(["replay", "export"]), st.data())
def test_the_command_line_replays_a_damaged_folder_or_refuses_it_in_one_line(
    tmp_path_factory, run_bases, mc_base, file, reader, data
):
    if file == "summary.json":
        d, reader = _fresh(tmp_path_factory, mc_base), "replay"
    else:
        d = _fresh(tmp_path_factory, run_bases["full"])
        if file == "log.csv":
            (d / "log.parquet").unlink()
    if reader == "export" and not HAS_MCAP:
        reader = "replay"
    path = d / file
    if file.endswith(".parquet") or data.draw(st.booleans()):
        damaged = data.draw(byte_damage(path.read_bytes()))
    elif file.endswith(".json"):
        damaged = data.draw(json_damage(json.loads(path.read_text())))
    else:
        damaged = data.draw(csv_damage(path.read_bytes()))
    path.write_bytes(damaged)
    res = run_cli(*(["replay"] if reader == "replay" else ["export", "mcap"]), str(d), "--quiet")
    if res.returncode != 0:
        lines = res.stderr.strip().splitlines()
        assert res.returncode == 2, res.stderr
        assert len(lines) == 1 and "Traceback" not in res.stderr, res.stderr
        assert str(path) in lines[0], lines[0]
        _one_line(lines[0])
    shutil.rmtree(d.parent)


# ---- defects found by the probes: their own tests --------------------------------------------------------------
def test_huge_integers_in_json_are_read_or_refused_naming_the_file(tmp_path_factory, run_bases, mc_base):
    def body(example):
        where, big, pick = example
        if where == "metric":
            d = _fresh(tmp_path_factory, run_bases["small"])
            path, read = d / "run.json", _read_run
            doc = json.loads(path.read_text())
            names = sorted(doc["metrics"])
            doc["metrics"][names[pick % len(names)]] = big
        else:
            d = _fresh(tmp_path_factory, mc_base)
            path, read = d / "summary.json", _read_mc
            doc = json.loads(path.read_text())
            if where == "statistic":
                stats = sorted(k for k, v in doc["metrics"].items() if isinstance(v, dict))
                doc["metrics"][stats[pick % len(stats)]]["p50"] = big
            else:
                doc["stopped_runs"] = [{"t_s": big, "value": 1.0}]
        path.write_text(json.dumps(doc))
        _loads_or_names(read, d, path)

    where = st.sampled_from(["metric", "statistic", "stopped"])
    search(8, st.tuples(where, st.integers(2**1024, 10**500), st.integers(0, 100)), body)


def test_huge_finite_values_in_a_log_replay_or_are_refused_naming_it(tmp_path_factory, run_bases):
    def body(example):
        column, value, row = example
        d = _fresh(tmp_path_factory, run_bases["small"])
        table = pq.read_table(d / "log.parquet")
        i = table.column_names.index(column)
        table = table.set_column(i, column, _column_values(table.column(i), [row], value))
        pq.write_table(table, d / "log.parquet")
        _loads_or_names(_read_run, d, d / "log.parquet")

    columns = st.sampled_from(["x", "y", "z", "x_ref", "omega1", "omega5", "roll", "yaw", "alpha"])
    search(8, st.tuples(columns, st.floats(1e160, 1.7e308), st.integers(0, ROWS - 1)), body)
