#!/usr/bin/env python3
"""Mutation testing of the files a change touches (docs/contributing.md "Mutation testing").

    python scripts/mutation.py                        # the C and Python files changed since origin/main (or HEAD)
    python scripts/mutation.py --base HEAD~3          # ... since another commit
    python scripts/mutation.py --files core/sim/oc_metrics.c core/fc/oc_supervisor.c --all-lines --max 15
    python scripts/mutation.py --patch my-mutant.diff --tests tests/test_wind.py   # one hand-written mutant

Mutants come from universalmutator (``pip install universalmutator``; its ``mutate`` command, C and Python rules),
by default only on the lines the diff against ``--base`` adds or changes (``--all-lines``: the whole file). A seeded
sample of at most ``--max`` mutants per file is run. Each one is applied in a scratch copy of the working tree (never
in the working tree itself: other work may be running its tests there), the C core's float build
(``omnicopter._core``) is rebuilt there one object at a time (a full build once, then the mutated object and the
link, about 2 s), and the tests that cover the file are run there with ``PYTHONPATH`` on the copy's ``src``
(``pytest -x``). A mutant is killed when the tests fail (or time out: three times the unmutated run, plus 60 s),
survives when they pass. Not counted: a C mutant that does not compile (a dropped ``return`` or a call of an
undeclared name is refused as not compiling too), and one that compiles to the original's object code (a change in
the double build's ``#ifdef`` branch, or one the compiler folds away; for Python, the same syntax tree); the sample
goes on until ``--max`` mutants have run. The report (``--report``, by default
docs/mutation-report.md) gives the date, the machine, the commit, per file the mutants generated, sampled, killed,
survived and the kill rate, and every survivor's diff: a survivor is either a test to write or an equivalent mutant
to note.

Which tests cover a file: COVER below, else the test files that name the file's module (``omnicopter.batch``,
``from omnicopter import batch``), its C prefix (``oc_metrics``) or a function its header declares. ``--tests``
overrides it. The double-precision build (``omnicopter._core_fc64``, for precision studies only) is not rebuilt:
tests that fly it see the unmutated code.
"""

from __future__ import annotations

import argparse
import ast
import concurrent.futures
import datetime
import difflib
import importlib.util
import os
import platform
import random
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: Source file -> the test files that pin its behaviour (the grep below finds the rest).
COVER = {
    "core/sim/oc_metrics.c": ["tests/test_definitions.py"],
    "core/fc/oc_supervisor.c": ["tests/test_supervisor.py"],
    "core/model/oc_wind.c": ["tests/test_wind.py"],
    "core/model/oc_aero.c": ["tests/test_wind.py"],
    "core/model/oc_lanes.c": ["tests/test_definitions.py", "tests/test_wind.py", "tests/test_lanes.py"],
    "core/fc/oc_allocation.c": ["tests/test_allocation.py", "tests/test_tilt_allocation.py"],
    "core/fc/oc_tilt_allocation.c": ["tests/test_tilt_allocation.py", "tests/test_m2.py"],
    "core/sim/oc_block.c": ["tests/test_failures.py", "tests/test_block.py", "tests/test_batch.py"],
    "core/sim/oc_batch.c": ["tests/test_batch.py"],
    "src/omnicopter/batch.py": ["tests/test_batch.py"],
}


@dataclass
class Outcome:
    source: str
    mutant: str  # its file (or the patch)
    diff: str
    status: str  # killed, survived, timeout, invalid (does not compile), equivalent (the original's object code)
    detail: str = ""
    seconds: float = 0.0


@dataclass
class FileResult:
    source: str
    lines: int
    generated: int
    tests: list[str]
    outcomes: list[Outcome] = field(default_factory=list)

    def count(self, status: str) -> int:
        return sum(o.status == status for o in self.outcomes)


def git(*args: str, cwd: Path = ROOT) -> str:
    return subprocess.run(["git", *args], cwd=cwd, check=True, capture_output=True, text=True).stdout


def default_base() -> str:
    for ref in ("origin/main", "main"):
        if subprocess.run(["git", "rev-parse", "--verify", "-q", ref], cwd=ROOT, capture_output=True).returncode == 0:
            return ref
    return "HEAD"


def mutable(path: str) -> bool:
    return (path.startswith("core/") and path.endswith(".c") and "/tests/" not in path and "/mavlink/" not in path) or (
        path.startswith("src/omnicopter/") and path.endswith(".py")
    )


def changed_files(base: str) -> list[str]:
    tracked = git("diff", "--name-only", base, "--").split()
    untracked = git("ls-files", "--others", "--exclude-standard").split()
    return sorted({p for p in tracked + untracked if mutable(p) and (ROOT / p).exists()})


def changed_lines(base: str, path: str) -> set[int] | None:
    """Lines of ``path`` the diff against base adds or changes; None: the file is new (all of it)."""
    if path in git("ls-files", "--others", "--exclude-standard").split():
        return None
    out = git("diff", "-U0", base, "--", path)
    lines: set[int] = set()
    for m in re.finditer(r"^@@ -\S+ \+(\d+)(?:,(\d+))? @@", out, flags=re.M):
        start, count = int(m.group(1)), int(m.group(2) or "1")
        lines.update(range(start, start + count))
    return lines


def covering_tests(path: str) -> list[str]:
    tests = list(COVER.get(path, []))
    stem = Path(path).stem
    if path.endswith(".py"):
        mod = stem
        patterns = [rf"omnicopter\.{mod}\b", rf"from omnicopter import [^\n]*\b{mod}\b"]
    else:
        patterns = [rf"\b{stem}\b"]
        header = ROOT / Path(path).with_suffix(".h")
        if header.exists():
            names = set(re.findall(r"\b(oc_\w+)\s*\(", header.read_text()))
            patterns += [rf"\b{n}\b" for n in sorted(names)]
    rx = re.compile("|".join(patterns))
    for t in sorted((ROOT / "tests").glob("test_*.py")):
        rel = str(t.relative_to(ROOT))
        if rel not in tests and rx.search(t.read_text(errors="replace")):
            tests.append(rel)
    return tests


def generate(path: str, lines: set[int] | None, work: Path) -> list[Path]:
    """universalmutator's mutants of path (only on ``lines`` unless None), as files in work."""
    if shutil.which("mutate") is None:
        sys.exit("mutation.py needs universalmutator: pip install universalmutator")
    out = work / "mutants" / path.replace("/", "__")
    out.mkdir(parents=True)
    src = work / "orig" / Path(path).name
    src.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy2(ROOT / path, src)
    cmd = ["mutate", str(src), "c" if path.endswith(".c") else "python", "--noCheck", "--mutantDir", str(out)]
    if lines is not None:
        if not lines:
            return []
        lf = work / (path.replace("/", "__") + ".lines")
        lf.write_text("".join(f"{n}\n" for n in sorted(lines)))
        cmd += ["--lines", str(lf)]
    subprocess.run(cmd, cwd=src.parent, check=True, capture_output=True, text=True)

    def number(p: Path) -> int:
        m = re.search(r"\.mutant\.(\d+)\.", p.name)
        return int(m.group(1)) if m else -1

    return sorted(out.iterdir(), key=number)


def short_diff(a: str, b: str, name: str) -> str:
    return "".join(difflib.unified_diff(a.splitlines(True), b.splitlines(True), f"a/{name}", f"b/{name}", n=1)).rstrip()


class Tree:
    """A scratch copy of the working tree with the float core built object by object."""

    def __init__(self, where: Path):
        self.root = where / "tree"
        files = git("ls-files", "-co", "--exclude-standard", "-z").split("\0")
        for rel in files:
            if not rel or rel.startswith("build/"):
                continue
            s = ROOT / rel
            if s.is_file():
                d = self.root / rel
                d.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(s, d)
        for so in (ROOT / "src" / "omnicopter").glob("_core*.so"):  # ignored build outputs
            shutil.copy2(so, self.root / "src" / "omnicopter" / so.name)
        for so in (self.root / "src" / "omnicopter").glob("_core.*.so"):
            so.unlink()  # the float core is built here
        self.obj = where / "obj"
        self.obj.mkdir()
        self.env = dict(os.environ, PYTHONPATH=str(self.root / "src"), PYTHONDONTWRITEBYTECODE="1")
        self._setup_build()

    def _setup_build(self) -> None:
        spec = importlib.util.spec_from_file_location("_oc_cffi_build", self.root / "core/bindings/cffi_build.py")
        assert spec is not None and spec.loader is not None
        cb = importlib.util.module_from_spec(spec)
        cwd = os.getcwd()
        os.chdir(self.root)  # it probes the compiler from here
        try:
            spec.loader.exec_module(cb)
            flags = list(cb.BASE_FLAGS) + (["-fopenmp"] if cb._supported(["-fopenmp"]) else [])
            ffi = cb.make_builder("omnicopter._core", "float", [], flags)
            self.sources = [str(s) for s in cb.SOURCES]
        finally:
            os.chdir(cwd)
        glue = self.obj / "_core.c"
        ffi.emit_c_code(str(glue))
        self.cc = shlex.split(os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc")
        inc = [f"-I{self.root / 'core' / d}" for d in ("model", "fc", "sim")] + [
            f"-I{sysconfig.get_paths()['include']}"
        ]
        # a mutant that drops a return or calls an undeclared name is no program (undefined behaviour, or a symbol
        # that only fails at import): refused as not compiling
        self.cflags = [
            "-fPIC",
            "-DNDEBUG",
            *flags,
            "-Werror=return-type",
            "-Werror=implicit-function-declaration",
            *inc,
        ]
        self.ldflags = ["-shared", *(["-fopenmp"] if "-fopenmp" in flags else []), "-lm"]
        self.units = {"_core.c": glue, **{s: self.root / s for s in self.sources}}
        with concurrent.futures.ThreadPoolExecutor(os.cpu_count() or 1) as pool:
            for err in pool.map(self._compile, self.units):
                if err:
                    sys.exit(f"the unmutated core does not compile:\n{err}")
        err = self._link()
        if err:
            sys.exit(f"the unmutated core does not link:\n{err}")
        self.original_objects = {u: self._object(u).read_bytes() for u in self.units}

    def _object(self, unit: str) -> Path:
        return self.obj / (unit.replace("/", "__") + ".o")

    def _compile(self, unit: str) -> str:
        res = subprocess.run(
            [*self.cc, *self.cflags, "-c", str(self.units[unit]), "-o", str(self._object(unit))],
            capture_output=True,
            text=True,
        )
        return "" if res.returncode == 0 else res.stderr[-2000:]

    def _link(self) -> str:
        out = self.root / "src" / "omnicopter" / "_core.abi3.so"
        res = subprocess.run(
            [*self.cc, *[str(self._object(u)) for u in self.units], "-o", str(out), *self.ldflags],
            capture_output=True,
            text=True,
        )
        return "" if res.returncode == 0 else "link: " + res.stderr[-2000:]

    def set_source(self, rel: str, text: str) -> str:
        """Writes text as rel in the tree; rebuilds the core for a C file. Returns a compile error, or ''."""
        (self.root / rel).write_text(text)
        if rel.endswith(".c") and rel in self.units:
            return self._compile(rel) or self._link()
        elif rel.endswith(".py"):
            try:
                compile(text, rel, "exec")
            except SyntaxError as e:
                return f"{type(e).__name__}: {e}"
        return ""

    def unchanged(self, rel: str, text: str) -> bool:
        """Whether the mutant written as rel builds to what the original does: the same object code (a change in
        code the preprocessor leaves out, such as the double build's branch, or one the compiler folds away), or
        for Python the same syntax tree (a change in a comment)."""
        if rel.endswith(".c") and rel in self.units:
            return self._object(rel).read_bytes() == self.original_objects[rel]
        if rel.endswith(".py"):
            return ast.dump(ast.parse(text)) == ast.dump(ast.parse((ROOT / rel).read_text()))
        return False

    def run_tests(self, tests: list[str], timeout: float) -> tuple[int | None, str, float]:
        t0 = time.monotonic()
        try:
            res = subprocess.run(
                [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", "-p", "no:randomly", *tests],
                cwd=self.root,
                env=self.env,
                capture_output=True,
                text=True,
                timeout=timeout,
            )
        except subprocess.TimeoutExpired:
            return None, "timeout", time.monotonic() - t0
        failed = re.findall(r"^(?:FAILED|ERROR) (.+?)(?: - .*)?$", res.stdout, flags=re.M)
        if failed:
            tail = failed[0]
        else:
            last = [x for x in (res.stdout + res.stderr).strip().splitlines() if x.strip()]
            tail = (f"pytest exit {res.returncode}: " if res.returncode not in (0, 1) else "") + (
                last[-1] if last else ""
            )
        return res.returncode, tail[:200], time.monotonic() - t0

    def check_imports_here(self) -> None:
        res = subprocess.run(
            [sys.executable, "-c", "import omnicopter._core as c; print(c.__file__)"],
            cwd=self.root,
            env=self.env,
            capture_output=True,
            text=True,
            check=True,
        )
        if not res.stdout.strip().startswith(str(self.root)):
            sys.exit(f"the scratch tree's package is not the one imported: {res.stdout.strip()}")


def run_file(tree: Tree, path: str, mutants: list[Path], tests: list[str], timeout: float, want: int, log):
    """Runs mutants in the given (shuffled) order until ``want`` of them compiled and ran; those that do not compile
    are recorded as invalid and do not count."""
    original = (ROOT / path).read_text()
    outcomes: list[Outcome] = []
    ran = 0
    try:
        for m in mutants:
            if ran == want:
                break
            text = m.read_text()
            diff = short_diff(original, text, path)
            if not diff:
                continue  # the same text (a rule that changed nothing)
            t0 = time.monotonic()
            err = tree.set_source(path, text)
            if err:
                outcomes.append(Outcome(path, m.name, diff, "invalid", err.strip().splitlines()[0] if err else ""))
                log(f"  {m.name}: does not compile")
                continue
            if tree.unchanged(path, text):
                outcomes.append(Outcome(path, m.name, diff, "equivalent", "the same object code"))
                log(f"  {m.name}: builds to the same code")
                continue
            ran += 1
            rc, detail, secs = tree.run_tests(tests, timeout)
            status = "timeout" if rc is None else ("survived" if rc in (0, 5) else "killed")  # 5: no test ran
            outcomes.append(Outcome(path, m.name, diff, status, detail, time.monotonic() - t0))
            log(f"  [{ran}/{want}] {m.name}: {status} ({detail}, {secs:.0f} s)")
    finally:
        tree.set_source(path, original)
    return outcomes


def machine() -> str:
    try:
        info = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        model = re.search(r"^Model name:\s*(.+)$", info, flags=re.M)
        cpus = re.search(r"^CPU\(s\):\s*(\d+)", info, flags=re.M)
        name = model.group(1).strip() if model else platform.processor()
        return f"{name}, {cpus.group(1) if cpus else os.cpu_count()} cores"
    except OSError:
        return f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores"


def write_report(path: Path, results: list[FileResult], args, started: float) -> None:
    commit = git("rev-parse", "--short", "HEAD").strip()
    dirty = bool(git("status", "--porcelain", "--untracked-files=no").strip())
    killed = sum(r.count("killed") + r.count("timeout") for r in results)
    survived = sum(r.count("survived") for r in results)
    total = killed + survived
    lines = [
        "# Mutation report",
        "",
        f"- date: {datetime.date.today().isoformat()}",
        f"- machine: {machine()}, Python {platform.python_version()}",
        f"- commit: {commit}" + (" with uncommitted changes in the working tree" if dirty else ""),
        f"- command: `python scripts/mutation.py {' '.join(shlex.quote(a) for a in args.argv)}`",
        f"- mutants: universalmutator {universalmutator_version()}, "
        + ("every line of each file" if args.all_lines or args.files else f"the lines changed since {args.base}")
        + f", a sample of at most {args.max} per file (seed {args.seed})",
        f"- time: {time.monotonic() - started:.0f} s",
        "",
        f"**Kill rate: {killed} of {total} mutants killed ({100.0 * killed / total:.0f} %)**, {survived} survived."
        if total
        else "**No mutant was run.**",
        "",
        "Per file: the lines mutated, the mutants universalmutator made of them, those tried (in the sample's order,"
        " until the sample's size had compiled and run), those that did not compile and those that built to the"
        " original's object code (neither counts), then the ones run against the tests.",
        "",
        "| file | tests | lines | mutants | tried | not compiling | same code | run | killed | timed out | survived "
        "| kill rate |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        k, t, s = r.count("killed"), r.count("timeout"), r.count("survived")
        rate = f"{100.0 * (k + t) / (k + t + s):.0f} %" if k + t + s else "-"
        tests = ", ".join(Path(x).name for x in r.tests) or "none found"
        lines.append(
            f"| `{r.source}` | {tests} | {r.lines} | {r.generated} | {len(r.outcomes)} | {r.count('invalid')} "
            f"| {r.count('equivalent')} | {k + t + s} | {k} | {t} | {s} | {rate} |"
        )
    lines += ["", "## Survivors", ""]
    surv = [o for r in results for o in r.outcomes if o.status == "survived"]
    if not surv:
        lines.append("None.")
    for o in surv:
        lines += [f"`{o.mutant}`:", "", "```diff", o.diff, "```", ""]
    lines += ["## Killed", "", "| mutant | change | first failing test |", "|---|---|---|"]
    for r in results:
        for o in r.outcomes:
            if o.status in ("killed", "timeout"):
                change = next(
                    (x[1:].strip() for x in o.diff.splitlines() if x.startswith("+") and not x.startswith("+++")), ""
                )
                change = change.replace("|", "\\|")
                lines.append(f"| `{o.mutant}` | `{change[:90]}` | {o.detail.replace('|', '/')} |")
    path.write_text("\n".join(lines).rstrip() + "\n")


def universalmutator_version() -> str:
    try:
        from importlib.metadata import version

        return version("universalmutator")
    except Exception:  # noqa: BLE001 - only for the report
        return "(version unknown)"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--base", default=None, help="the commit the change is against (default: origin/main, or HEAD)")
    ap.add_argument("--files", nargs="+", help="mutate these files (every line) instead of the diff's")
    ap.add_argument("--all-lines", action="store_true", help="every line of the changed files, not only the diff's")
    ap.add_argument("--max", type=int, default=30, help="mutants per file at most (a seeded sample; default 30)")
    ap.add_argument("--seed", type=int, default=1, help="the sample's seed")
    ap.add_argument("--tests", nargs="+", help="the tests to run (default: the files that cover each source)")
    ap.add_argument("--patch", help="run one hand-written mutant instead: a unified diff against the working tree")
    ap.add_argument("--report", default=str(ROOT / "docs" / "mutation-report.md"), help="where the report goes")
    ap.add_argument("--keep", action="store_true", help="keep the scratch tree (its path is printed)")
    args = ap.parse_args(argv)
    args.argv = sys.argv[1:] if argv is None else argv
    args.base = args.base or default_base()
    started = time.monotonic()
    log = lambda s: print(s, flush=True)  # noqa: E731

    work = Path(tempfile.mkdtemp(prefix="oc-mutation-"))
    try:
        log(f"scratch tree in {work}; building the core there")
        tree = Tree(work)
        tree.check_imports_here()
        if args.patch:
            return run_patch(tree, Path(args.patch).resolve(), args.tests, log)
        files = args.files or changed_files(args.base)
        if not files:
            log(f"no C or Python source changed since {args.base}")
            return 0
        results = []
        for path in files:
            lines = None if (args.files or args.all_lines) else changed_lines(args.base, path)
            tests = args.tests or covering_tests(path)
            mutants = generate(path, lines, work)
            order = list(mutants)
            random.Random(f"{args.seed}:{path}").shuffle(order)
            nlines = len((ROOT / path).read_text().splitlines()) if lines is None else len(lines)
            r = FileResult(path, nlines, len(mutants), tests)
            against = ", ".join(tests) or "no tests"
            log(f"{path}: {len(mutants)} mutants, running {min(args.max, len(mutants))} against {against}")
            if not tests:
                results.append(r)
                continue
            rc, detail, secs = tree.run_tests(tests, 3600)
            if rc != 0:
                sys.exit(f"the unmutated tests do not pass ({detail}): fix them first")
            r.outcomes = run_file(tree, path, order, tests, 3 * secs + 60, args.max, log)
            results.append(r)
        report = Path(args.report)
        write_report(report, results, args, started)
        log(f"report: {report}")
        return 0
    finally:
        if args.keep:
            log(f"kept {work}")
        else:
            shutil.rmtree(work, ignore_errors=True)


def run_patch(tree: Tree, patch: Path, tests: list[str] | None, log) -> int:
    """One hand-written mutant: applied in the scratch tree, its files rebuilt, then each test (file or node id) run
    on its own, so that each is seen to kill it or not; 0 if every one killed it."""
    touched = re.findall(r"^\+\+\+ b/(\S+)", patch.read_text(), flags=re.M)
    res = subprocess.run(["git", "apply", str(patch)], cwd=tree.root, capture_output=True, text=True)
    if res.returncode != 0:
        sys.exit(f"the patch does not apply: {res.stdout}{res.stderr}")
    for rel in touched:
        err = tree.set_source(rel, (tree.root / rel).read_text())
        if err:
            sys.exit(f"the mutant does not compile: {err}")
    tests = tests or sorted({t for rel in touched for t in covering_tests(rel)})
    survivors = 0
    for test in tests:
        rc, detail, secs = tree.run_tests([test], 3600)
        status = "survived" if rc in (0, 5) else ("timeout" if rc is None else "killed")
        survivors += status == "survived"
        log(f"{patch.name}: {status} by {test} ({detail}, {secs:.0f} s)")
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main())
