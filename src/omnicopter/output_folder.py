"""Output folders that are written whole or not at all, and that never destroy what is not a run's own.

Every command that writes a folder (``run``, ``montecarlo``, ``sweep``, ``sitl``, ``reproduce``) writes it into a
temporary sibling and renames that into place only when it is complete. An existing folder at the target is
replaced only when it is an omnicopter output:

- it is empty, or
- it holds the marker file :data:`MARKER` (a JSON object naming the command and every entry that command wrote)
  and nothing that the marker does not list.

A folder with anything else in it (a user's file, a file added after the run, the scenario or vehicle file the
command reads), a regular file, a symbolic link, the current folder or one that holds it, and a root are refused
with :class:`OutputFolderError` before any work starts, naming the folder and what is in it.

The temporary siblings have short names of a fixed length (``.oc-partial-<key>-<random>``: 33 characters), so a
target whose own name is as long as the file system allows still works; ``<key>`` is a hash of the target's name,
and a sibling left by a process that was killed (SIGKILL: no clean-up ran) is removed by the next write to the same
target, once its owner is known to be gone. Folders are created with the process's umask, as ``mkdir`` does.
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import json
import os
import secrets
import shutil
import signal
import stat
from collections.abc import Iterable, Iterator
from pathlib import Path

from .errors import OmnicopterError, printable

#: The file that marks a folder as an omnicopter output: JSON with ``tool``, ``version``, ``command`` and
#: ``entries`` (the names written, the marker excluded).
MARKER = ".omnicopter-output.json"
#: The largest marker read (one lists a few names; anything this big is not one).
MARKER_MAX_BYTES = 1 << 20
#: Inside a temporary sibling while it is written: the writing process's id, so that a leftover is recognised.
PARTIAL_MARKER = ".omnicopter-partial"
_PARTIAL = ".oc-partial-"
_OLD = ".oc-old-"
#: Entries listed in an error message before "and N more".
_SHOWN = 5
#: Signals held back while the old folder is swapped for the new one (two renames that must both happen).
_HELD_SIGNALS = {signal.SIGINT, signal.SIGTERM, signal.SIGHUP}


class OutputFolderError(OmnicopterError, ValueError):
    """An output target that cannot be written without destroying something that is not a run's own."""

    def __init__(self, out, problem: str):
        self.out, self.problem = str(out), problem
        super().__init__(f"--out {printable(repr(self.out))}: {problem}")


def _key(out: Path) -> str:
    """A short, fixed-length name for a target's temporary siblings."""
    return hashlib.sha256(out.name.encode("utf-8", "surrogateescape")).hexdigest()[:12]


def _listing(names: list[str]) -> str:
    shown = ", ".join(printable(n) for n in sorted(names)[:_SHOWN])
    return shown + (f" and {len(names) - _SHOWN} more" if len(names) > _SHOWN else "")


def _marked_entries(folder: Path) -> set[str] | None:
    """The entries a folder's marker lists, or None when it has no readable marker: the marker must be a regular
    file (not a link, a pipe or a device, which are never opened) of at most :data:`MARKER_MAX_BYTES`."""
    path = folder / MARKER
    try:
        st = os.lstat(path)
        if not stat.S_ISREG(st.st_mode) or st.st_size > MARKER_MAX_BYTES:
            return None
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOFOLLOW", 0))
        with os.fdopen(fd, "rb") as fh:
            if not stat.S_ISREG(os.fstat(fh.fileno()).st_mode):
                return None
            raw = fh.read(MARKER_MAX_BYTES + 1)
        data = json.loads(raw.decode("utf-8"))
    except (OSError, ValueError, RecursionError):
        return None
    if not isinstance(data, dict) or data.get("tool") != "omnicopter" or not isinstance(data.get("entries"), list):
        return None
    return {e for e in data["entries"] if isinstance(e, str)}


def check_output_target(out, inputs: Iterable = ()) -> Path:
    """Refuse an output target that the command may not replace; return it as a Path.

    Parameters
    ----------
    out : str or Path
        The folder to be written.
    inputs : iterable of str or Path
        Files the command reads (scenario, vehicle, perturbation, sweep files): a target that holds one is refused.

    Raises
    ------
    OutputFolderError
        For an empty name, ``.``, ``..``, a root, the current folder or a folder above it, a regular file, a
        symbolic link, or an existing folder that is not an omnicopter output (see the module's docstring).
    """
    text = os.fspath(out)
    if not isinstance(text, str):
        text = os.fsdecode(text)
    if text.strip() == "":
        raise OutputFolderError(text, "an empty name names no folder")
    if "\0" in text:
        raise OutputFolderError(text, "a name with a NUL character cannot be a folder's")
    path = Path(text)
    if path.name in ("", ".", ".."):
        raise OutputFolderError(text, "name a folder of its own (not '.', '..' or a root): it would be replaced whole")
    try:
        return _check_target(text, path, inputs)
    except (OSError, UnicodeError) as exc:  # a name the file system cannot hold (too long, not encodable)
        why = exc.strerror if isinstance(exc, OSError) and exc.strerror else type(exc).__name__
        raise OutputFolderError(text, f"cannot be a folder here ({why})") from None


def _check_target(text: str, path: Path, inputs: Iterable) -> Path:
    resolved = path.resolve()
    if resolved == resolved.parent:
        raise OutputFolderError(text, "a root folder is never replaced")
    cwd = Path.cwd().resolve()
    if cwd == resolved or resolved in cwd.parents:
        raise OutputFolderError(text, "is the current folder or holds it, and would be replaced whole")
    # the nearest existing folder above it must be a folder (FILE/out cannot be made)
    for above in path.absolute().parents:
        if above.exists() or above.is_symlink():
            if not above.is_dir():
                raise OutputFolderError(text, f"is below {printable(str(above))}, which is not a folder")
            break
    for f in inputs:
        if f is None:
            continue
        p = Path(f)
        if p.exists() and resolved in p.resolve().parents:
            raise OutputFolderError(text, f"holds {f}, which this command reads; choose another folder")
    if path.is_symlink():
        raise OutputFolderError(text, "is a symbolic link; name the folder it points to, or another one")
    if not path.exists():
        return path
    if not path.is_dir():
        raise OutputFolderError(text, "is a file, and a file is never replaced; choose another name")
    try:
        names = os.listdir(path)
    except OSError as exc:
        raise OutputFolderError(text, f"cannot be read ({exc.strerror})") from None
    if not names:
        return path
    marked = _marked_entries(path)
    if marked is None:
        raise OutputFolderError(
            text,
            f"is not an omnicopter output folder (no {MARKER}) and holds {_listing(names)}; it is left as it is: "
            "choose another folder, or empty this one",
        )
    foreign = [n for n in names if n != MARKER and n not in marked]
    if foreign:
        raise OutputFolderError(
            text,
            f"holds {_listing(foreign)}, which omnicopter did not write there; it is left as it is: move "
            "those away or choose another folder",
        )
    return path


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def remove_leftovers(out) -> list[Path]:
    """Remove the temporary siblings of ``out`` that a killed process left (its id in the partial marker no
    longer runs); returns what was removed. Siblings of a live process, and anything without the marker, stay."""
    out = Path(out)
    parent = out.parent
    removed: list[Path] = []
    key = _key(out)
    try:
        candidates = list(parent.iterdir())
    except OSError:
        return removed
    for p in candidates:
        if not (p.name.startswith(_PARTIAL + key + "-") or p.name.startswith(_OLD + key + "-")):
            continue
        if p.is_symlink() or not p.is_dir():
            continue
        try:
            pid = int((p / PARTIAL_MARKER).read_text().strip())
        except (OSError, ValueError):
            continue
        if pid != os.getpid() and _pid_alive(pid):
            continue
        shutil.rmtree(p, ignore_errors=True)
        removed.append(p)
    return removed


def _sibling(out: Path, prefix: str) -> Path:
    """Create a new, empty temporary sibling of ``out`` (mode 0777 less the umask, as ``mkdir`` makes it)."""
    for _ in range(100):
        p = out.parent / f"{prefix}{_key(out)}-{secrets.token_hex(4)}"
        try:
            os.mkdir(p)
        except FileExistsError:
            continue
        (p / PARTIAL_MARKER).write_text(f"{os.getpid()}\n")
        return p
    raise FileExistsError(errno.EEXIST, "no free temporary name", str(out.parent))


def _write_marker(folder: Path, command: str) -> None:
    from . import __version__

    entries = sorted(n for n in os.listdir(folder) if n not in (MARKER, PARTIAL_MARKER))
    text = json.dumps({"tool": "omnicopter", "version": __version__, "command": command, "entries": entries})
    (folder / MARKER).write_text(text + "\n", encoding="utf-8")


@contextlib.contextmanager
def output_directory(out, command: str = "omnicopter", inputs: Iterable = ()) -> Iterator[Path]:
    """A folder written whole or not at all.

    The caller writes into a temporary sibling (the yielded path); when the block completes, the sibling gets the
    marker and replaces ``out`` (which :func:`check_output_target` allows, checked again here); an error, Ctrl-C,
    SIGTERM or SIGHUP leaves ``out`` as it was and removes the sibling.

    Parameters
    ----------
    out : str or Path
        The target folder.
    command : str
        What wrote it (recorded in the marker).
    inputs : iterable of str or Path
        Files the command reads (see :func:`check_output_target`).
    """
    out = check_output_target(out, inputs)
    out.parent.mkdir(parents=True, exist_ok=True)
    remove_leftovers(out)
    tmp = _sibling(out, _PARTIAL)
    try:
        yield tmp
        check_output_target(out, inputs)  # the folder may have changed while the command ran
        (tmp / PARTIAL_MARKER).unlink()
        _write_marker(tmp, command)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    # the swap: two renames that a signal must not come between (held until both are done)
    held = signal.pthread_sigmask(signal.SIG_BLOCK, _HELD_SIGNALS)
    try:
        if out.exists():
            old = _sibling(out, _OLD)
            replaced = old / "replaced"  # a name of its own: the target's could be the partial marker's
            os.replace(out, replaced)
            try:
                os.replace(tmp, out)
            except BaseException:
                os.replace(replaced, out)  # the old folder back where it was
                raise
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, held)


__all__ = ["MARKER", "OutputFolderError", "check_output_target", "output_directory", "remove_leftovers"]
