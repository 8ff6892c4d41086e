"""The documentation and the comments describe the project as it is, not how the work on it went.

History (what a build measured before a change, which working session did what, "today", "the issue's"
target) belongs in CHANGELOG.md and in the commit log. This test scans README.md, docs/ and the comments and
docstrings of core/, firmware/, src/, scripts/ and benchmarks/ for history words and fails naming each file and
line. Generated and vendored files are not ours to word and are skipped; CHANGELOG.md is history by design.
"""

from __future__ import annotations

import bisect
import io
import os
import re
import tokenize
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: Scanned whole: every line is prose.
PROSE = ["README.md", "docs"]
#: Scanned for their comments and docstrings only.
CODE = ["core", "firmware", "src", "scripts", "benchmarks"]

#: Generated (by mavgen, export-gains, scripts/ziggurat_table.py, cffi) or vendored: not scanned.
SKIP_PREFIXES = (
    "core/fc/mavlink/",
    "firmware/generated/",
    "core/sim/oc_ziggurat_table.h",
    "src/omnicopter/web/three.min.js",
    "src/omnicopter/web/uPlot.iife.min.js",
    "src/omnicopter/web/uPlot.min.css",
)
SKIP_DIRS = {"__pycache__", "build", "dist", "node_modules"}

#: History words and phrases, case-insensitive, each at word boundaries. Where a word also has a use that is
#: not history, the pattern names the history use only ("session" alone is not banned: a Dask client's session
#: is one; "session 13", "this session", "the session's start" are history).
HISTORY_WORDS = [
    r"sessions? \d+",  # session 13, sessions 9 and 10
    r"session-\d+",  # session-1 units
    r"session-start",
    r"session'?s",  # session's start, the session's build
    r"(this|last|next|previous|earlier|later|that|each|one) sessions?",
    r"in sessions?",
    r"since sessions?",
    r"until sessions?",
    r"today'?s?",
    r"yesterday",
    r"tomorrow",
    r"the ([\w-]+ )?issue'?s",  # the 25 M, the firmware issue's work
    r"until then",
    r"since then",
    r"before/after",
    r"previously",
    r"\(was \d+",  # "(was 5)": a number as it was before a change
    r"day's",  # session 13's day, the day's table
    r"(slow|slower|faster|usual) (day|hour)",  # a slow hour, a usual day of the machine
    r"earlier (tables?|builds?|sessions?)",
    r"(before|after) the change",
    r"the code before it",
]
#: A phrase may wrap onto the next line of a paragraph or comment: its spaces match any run of white space.
HISTORY = re.compile(r"(?<!\w)(?:" + "|".join(HISTORY_WORDS).replace(" ", r"\s+") + r")(?!\w)", re.IGNORECASE)

PROSE_SUFFIXES = {".md", ".html"}
C_SUFFIXES = {".c", ".h", ".ld", ".js", ".css"}
HASH_SUFFIXES = {".sh", ".toml", ".cmake", ".cfg", ".txt"}
HASH_NAMES = {"Makefile", "CMakeLists.txt"}


def c_comments(text: str) -> Iterator[tuple[int, str]]:
    """(line number, text) of every line of every // and /* */ comment, outside string and character literals."""
    i, n, line = 0, len(text), 1
    while i < n:
        ch = text[i]
        if ch == "\n":
            line += 1
            i += 1
        elif ch in "\"'":
            j = i + 1
            while j < n and text[j] != ch and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            i = j + 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            yield line, text[i + 2 : j]
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j
            for k, part in enumerate(text[i + 2 : j].split("\n")):
                yield line + k, part.lstrip(" \t*") if k else part  # a continuation line's leading " * " is layout
            line += text.count("\n", i, j)
            i = j + 2
        else:
            i += 1


def hash_comments(text: str) -> Iterator[tuple[int, str]]:
    """(line number, text) of every # comment of a shell script, Makefile or TOML file: a '#' that starts a word,
    outside quotes."""
    for number, row in enumerate(text.splitlines(), 1):
        quote = None
        for k, ch in enumerate(row):
            if quote:
                if ch == quote:
                    quote = None
            elif ch in "\"'":
                quote = ch
            elif ch == "#" and (k == 0 or row[k - 1].isspace()):
                yield number, row[k + 1 :]
                break


def python_comments(text: str) -> Iterator[tuple[int, str]]:
    """(line number, text) of every comment and every docstring (a string that is a statement of its own: module,
    class, function and attribute docstrings) of a Python source."""
    tokens = [t for t in tokenize.generate_tokens(io.StringIO(text).readline) if t.type != tokenize.NL]
    starts = {tokenize.NEWLINE, tokenize.INDENT, tokenize.DEDENT}
    previous = tokenize.NEWLINE
    for k, tok in enumerate(tokens):
        if tok.type == tokenize.COMMENT:
            yield tok.start[0], tok.string[1:]
            continue
        if tok.type == tokenize.STRING and previous in starts:
            following = next((t.type for t in tokens[k + 1 :] if t.type != tokenize.COMMENT), None)
            if following in (tokenize.NEWLINE, tokenize.ENDMARKER):
                for j, part in enumerate(tok.string.split("\n")):
                    yield tok.start[0] + j, part
        previous = tok.type


def prose(text: str) -> Iterator[tuple[int, str]]:
    yield from enumerate(text.splitlines(), 1)


def reader(path: Path, prose_root: bool):
    """The function that gives a file's scanned lines, or None for a file that is not scanned."""
    if prose_root or path.suffix in PROSE_SUFFIXES:
        return prose if path.suffix in PROSE_SUFFIXES else None
    if path.suffix == ".py":
        return python_comments
    if path.suffix in C_SUFFIXES:
        return c_comments
    if path.suffix in HASH_SUFFIXES or path.name in HASH_NAMES:
        return hash_comments
    if not path.suffix and path.read_bytes()[:2] == b"#!":
        return hash_comments
    return None


def _tracked() -> set[str] | None:
    """The files git tracks (build outputs are not the project's text), or None outside a checkout."""
    import subprocess

    try:
        out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    return set(out.splitlines())


def scanned_files() -> Iterator[tuple[Path, object]]:
    tracked = _tracked()
    for top in PROSE + CODE:
        base = ROOT / top
        paths = [base] if base.is_file() else []
        for folder, dirs, files in os.walk(base):
            dirs[:] = sorted(
                d for d in dirs if d not in SKIP_DIRS and not d.startswith(".") and not d.endswith(".egg-info")
            )
            paths += [Path(folder, name) for name in sorted(files)]
        for path in paths:
            if tracked is not None and path.relative_to(ROOT).as_posix() not in tracked:
                continue
            relative = path.relative_to(ROOT).as_posix()
            if relative.startswith(SKIP_PREFIXES) or relative == "CHANGELOG.md":
                continue
            read = reader(path, top in PROSE)
            if read is not None:
                yield path, read


def history_lines() -> list[str]:
    """Every history word of the scanned text as "path:line: word in line". A file's scanned lines are searched as
    one text, so that a phrase wrapped across two lines of a paragraph or of a comment is found too."""
    found = []
    for path, read in scanned_files():
        numbered = list(read(path.read_text(encoding="utf-8")))  # type: ignore[operator]
        starts, offset = [], 0
        for _, line in numbered:
            starts.append(offset)
            offset += len(line) + 1
        text = "\n".join(line for _, line in numbered)
        for match in HISTORY.finditer(text):
            number, line = numbered[bisect.bisect_right(starts, match.start()) - 1]
            words = " ".join(match.group(0).split())
            found.append(f"{path.relative_to(ROOT).as_posix()}:{number}: {words!r} in {line.strip()!r}")
    return found


def test_scanner_sees_the_files_it_promises() -> None:
    names = {path.relative_to(ROOT).as_posix() for path, _ in scanned_files()}
    for expected in [
        "README.md",
        "docs/performance.md",
        "docs/firmware.md",
        "core/sim/oc_block.c",
        "firmware/apm2/main.c",
        "src/omnicopter/batch.py",
        "scripts/test.sh",
        "benchmarks/simulation.py",
    ]:
        assert expected in names
    assert not any(name.startswith(SKIP_PREFIXES) for name in names)
    assert "CHANGELOG.md" not in names


def test_comment_readers_find_comments_and_only_them() -> None:
    c = 'int a = 1; /* one\n * two */ const char *s = "// session 1"; // three\nchar q = \'"\'; /* four */\n'
    assert list(c_comments(c)) == [(1, " one"), (2, "two "), (2, " three"), (3, " four ")]
    py = '"""Doc."""\nx = "today"  # note\n\n\ndef f():\n    """Body\n    doc."""\n    return f"{x}"\n'
    assert [line for _, line in python_comments(py)] == ['"""Doc."""', " note", '"""Body', '    doc."""']
    sh = 'echo "# not" $# ${#a} # yes\n# whole\n'
    assert list(hash_comments(sh)) == [(1, " yes"), (2, " whole")]


def test_history_words_match_history_only() -> None:
    for history in [
        "in session 13",
        "session-1 units",
        "this session's build",
        "today's table",
        "the issue's 25 M",
        "the firmware issue's work",
        "until then",
        "before/after",
        "best of 30 (was 5)",
        "a slow hour",
        "session 13's day",
        "the session-start build",
        "the code before it",
        "(session\n13 measured",
    ]:
        assert HISTORY.search(history), history
    for current in [
        "a Dask session",
        "with session as client",
        "the issue tracker",
        "holidays",
        "was 0",
        "no longer fits the period",
        "the tick before it",
        "the same hour",
    ]:
        assert not HISTORY.search(current), current


def test_docs_and_comments_name_no_history() -> None:
    found = history_lines()
    assert not found, "history words (history goes to CHANGELOG.md):\n" + "\n".join(found)
