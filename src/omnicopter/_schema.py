"""Declarative validation of TOML input files (vehicles, scenarios).

A schema is a mapping ``section -> {field -> Field}`` (a section name of ``""`` holds top-level keys).
Validation refuses unknown sections and keys, missing required fields, wrong types, NaN and infinities,
and values outside each field's range, always with an :class:`~omnicopter.errors.InputFileError` naming
the file, the dotted field and the allowed range.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import reprlib
import tomllib
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .errors import InputFileError

_MISSING = object()

#: Values and keys echoed in error messages are cut to this many characters (a 1 MB string is not repeated whole).
ECHO_LIMIT = 60


class _LongInt(int):
    """An integer of a file too long for Python's integer-string limit: a stand-in of its sign, echoed by its
    digit count (it is out of every field's range, so validation names the field it was given for)."""

    digits: int

    def __new__(cls, sign: int, digits: int) -> _LongInt:
        obj = super().__new__(cls, sign * 10**400)
        obj.digits = digits
        return obj

    def __repr__(self) -> str:
        return f"<an integer of {self.digits} digits>"

    __str__ = __repr__


class _Echo(reprlib.Repr):
    def __init__(self) -> None:
        super().__init__()
        self.maxlevel, self.maxlist, self.maxtuple, self.maxdict = 3, 8, 8, 4
        self.maxstring = self.maxother = ECHO_LIMIT

    def repr_int(self, x, level):
        if x.bit_length() > 200:  # beyond any field's range; str() of a huge one raises past the digit limit
            return f"<an integer of about {int(x.bit_length() * math.log10(2)) + 1} digits>"
        return super().repr_int(x, level)


_ECHO = _Echo()


def echo(value, limit: int = ECHO_LIMIT) -> str:
    """``repr(value)`` for an error message: at most ``limit`` characters (cut with "..."), one line, nested
    lists and tables shown a few levels deep, huge integers by their length."""
    text = _ECHO.repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


#: What a vehicle's or scenario's ``name`` may hold: it names output folders (results/NAME-LAW-MODE) and goes into
#: generated C comments, so no path, space, quote or comment delimiter of its own.
NAME_PATTERN = r"[A-Za-z0-9][A-Za-z0-9_.+-]{0,63}"
NAME_DOC = "1-64 letters, digits and _ . + -, starting with a letter or digit: no path, space or quote"
#: What a ``description`` may hold: one line of text (it is printed in listings and headers).
DESCRIPTION_PATTERN = "[^\x00-\x1f\x7f-\x9f\u2028\u2029]{0,500}"
DESCRIPTION_DOC = "one line of at most 500 characters (no control characters)"

_BARE_KEY = re.compile(r"[A-Za-z0-9_.-]{1,60}")


def key_text(key) -> str:
    """A key of a file as an error names it: itself when a short bare key, else quoted and cut short."""
    return key if isinstance(key, str) and _BARE_KEY.fullmatch(key) else echo(key)


@dataclass(frozen=True)
class Field:
    """One field of an input file.

    ``kind`` is ``"float"``, ``"int"``, ``"bool"``, ``"str"``, ``"float[n]"`` or ``"int[n]"`` (a list
    of exactly n values) or ``"float[]"`` (any non-empty length), or ``"table[]"``: a list of inline tables,
    each validated against ``row`` (``(key, Field)`` pairs; at most ``max`` of them). A bound applies to every
    element, or, given as a tuple of n bounds, element by element (``initial.position_m``: only z is bounded by
    the ground).
    """

    kind: str
    unit: str = ""
    doc: str = ""
    min: float | tuple[float, ...] | None = None
    max: float | tuple[float, ...] | None = None
    min_open: bool = False
    max_open: bool = False
    choices: tuple | None = None
    default: Any = _MISSING
    row: tuple[tuple[str, Field], ...] | None = None
    #: str: a regular expression the whole string must match, and what it allows in words (for messages and docs).
    pattern: str | None = None
    pattern_doc: str = ""
    #: number: a value outside [min, max] that stands for something else, and what (``(-1.0, "never")``).
    sentinel: tuple[float, str] | None = None

    @property
    def required(self) -> bool:
        return self.default is _MISSING

    def element(self, i: int) -> Field:
        """The field of element i of a list (its own bounds when they are given per element)."""
        lo = self.min[i] if isinstance(self.min, tuple) else self.min
        hi = self.max[i] if isinstance(self.max, tuple) else self.max
        return dataclasses.replace(self, kind=self.kind.partition("[")[0], min=lo, max=hi, default=_MISSING, row=None)

    def allowed(self) -> str:
        if isinstance(self.min, tuple) or isinstance(self.max, tuple):
            n_elems = len(self.min) if isinstance(self.min, tuple) else len(self.max)  # type: ignore[arg-type]
            parts = [self.element(i).allowed().removeprefix("a number ").split(" [")[0] for i in range(n_elems)]
            return (
                f"a list of {n_elems} numbers: "
                + "; ".join(f"[{i}] {p}" for i, p in enumerate(parts))
                + (f" [{self.unit}]" if self.unit else "")
            )
        if self.choices is not None:
            return "one of " + ", ".join(repr(c) for c in self.choices)
        if self.pattern is not None and self.kind == "str":
            return self.pattern_doc or f"a string matching {self.pattern}"
        if self.sentinel is not None:
            plain = dataclasses.replace(self, sentinel=None).allowed()
            return f"{self.sentinel[0]:g} ({self.sentinel[1]}) or {plain}"
        if self.kind == "table[]":
            keys = ", ".join(k for k, _ in self.row or ())
            return f"a list of at most {self.max:g} tables {{{keys}}}"
        if self.kind.startswith("float[]["):
            row = self.kind[len("float[][") : -1]
            return f"a list of rows of {row} numbers" + (f" [{self.unit}]" if self.unit else "")
        base, _, count = self.kind.partition("[")
        lo = "" if self.min is None else f"{'>' if self.min_open else '>='} {self.min:g}"
        hi = "" if self.max is None else f"{'<' if self.max_open else '<='} {self.max:g}"
        rng = " and ".join(s for s in (lo, hi) if s)
        what = {"float": "a number", "int": "an integer", "bool": "true or false", "str": "a string"}[base]
        if count:
            size = count.rstrip("]")
            what = f"a list of {size + ' ' if size else ''}{'numbers' if base == 'float' else base + 's'}"
        if rng:
            what += f" {rng}"
        return what + (f" [{self.unit}]" if self.unit else "")


def _check_scalar(value, f: Field, base: str, file: str, path: str):
    if base == "bool":
        if not isinstance(value, bool):
            raise InputFileError(file, path, f"expected true or false, got {echo(value)}", f.allowed())
        return value
    if base == "str":
        if not isinstance(value, str):
            raise InputFileError(file, path, f"expected a string, got {echo(value)}", f.allowed())
        if f.choices is not None and value not in f.choices:
            raise InputFileError(file, path, f"{echo(value)} is not allowed", f.allowed())
        if f.pattern is not None and not re.fullmatch(f.pattern, value):
            raise InputFileError(file, path, f"{echo(value)} is not allowed", f.allowed())
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputFileError(file, path, f"expected a number, got {echo(value)}", f.allowed())
    if base == "int" and not isinstance(value, int):
        raise InputFileError(file, path, f"expected an integer, got {echo(value)}", f.allowed())
    if isinstance(value, float) and not math.isfinite(value):
        raise InputFileError(file, path, f"{value} is not a finite number", f.allowed())
    if f.choices is not None and value not in f.choices:
        raise InputFileError(file, path, f"{echo(value)} is not allowed", f.allowed())
    if f.sentinel is not None and value == f.sentinel[0]:
        return float(value) if base == "float" else value
    lo, hi = f.min, f.max  # scalars here: a list's field passes each element's own (Field.element)
    assert not isinstance(lo, tuple) and not isinstance(hi, tuple), "per-element bounds reach a scalar check"
    if lo is not None and (value < lo or (f.min_open and value == lo)):
        raise InputFileError(file, path, f"{echo(value)} is out of range", f.allowed())
    if hi is not None and (value > hi or (f.max_open and value == hi)):
        raise InputFileError(file, path, f"{echo(value)} is out of range", f.allowed())
    return float(value) if base == "float" else value


def _check_rows(value, f: Field, file: str, path: str) -> tuple:
    """A list of inline tables, each against f.row: a tuple of dicts with defaults filled in."""
    if not isinstance(value, list) or not all(isinstance(r, dict) for r in value):
        raise InputFileError(file, path, f"expected a list of tables, got {echo(value)}", f.allowed())
    if f.max is not None and len(value) > f.max:  # type: ignore[operator]
        raise InputFileError(file, path, f"{len(value)} tables are too many", f.allowed())
    fields = dict(f.row or ())
    out = []
    for i, r in enumerate(value):
        for key in r:
            if key not in fields:
                raise InputFileError(file, f"{path}[{i}].{key_text(key)}", "unknown key", ", ".join(fields))
        row = {}
        for key, rf in fields.items():
            if key in r:
                row[key] = check_value(r[key], rf, file, f"{path}[{i}].{key}")
            elif rf.required:
                raise InputFileError(file, f"{path}[{i}].{key}", "missing field", rf.allowed())
            else:
                row[key] = rf.default
        out.append(row)
    return tuple(out)


def check_value(value, f: Field, file: str, path: str):
    """Validate one value against its field; returns it normalised (floats as float, lists as tuples)."""
    if f.kind == "table[]":
        return _check_rows(value, f, file, path)
    if f.kind.startswith("float[]["):
        # A table: a list of rows, each a list of a fixed count of numbers.
        row = Field(f.kind[len("float[]") :].join(("float", "")), f.unit, f.doc, f.min, f.max, f.min_open, f.max_open)
        if not isinstance(value, list):
            raise InputFileError(file, path, f"expected a list of rows, got {echo(value)}", f.doc or row.allowed())
        return tuple(check_value(r, row, file, f"{path}[{i}]") for i, r in enumerate(value))
    base, bracket, count = f.kind.partition("[")
    if not bracket:
        return _check_scalar(value, f, base, file, path)
    n = count.rstrip("]")
    if not isinstance(value, list) or (n and len(value) != int(n)) or not value:
        raise InputFileError(file, path, f"expected {f.allowed().split(' [')[0]}, got {echo(value)}", f.allowed())
    return tuple(_check_scalar(v, f.element(i), base, file, f"{path}[{i}]") for i, v in enumerate(value))


#: A decimal integer of at least this many digits is out of every field's range; Python refuses to convert one of
#: 4,300 or more (its integer-string limit), so such runs are read as a stand-in that validation refuses by name.
_LONG_DIGITS = 1000
_LONG_INT = re.compile(r"(?<![\w.+-])([+-]?)([0-9](?:_?[0-9]){" + str(_LONG_DIGITS - 1) + r",})(?![\w.])")
_LONG_MARK = "@@omnicopter-long-integer-{}@@"
_BOM = "\ufeff"


def _parse(text: str) -> dict:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        raise
    except ValueError:  # a decimal integer beyond Python's integer-string limit
        pass
    longs: list[_LongInt] = []

    def mark(m: re.Match) -> str:
        longs.append(_LongInt(-1 if m.group(1) == "-" else 1, len(m.group(2).replace("_", ""))))
        return '"' + _LONG_MARK.format(len(longs) - 1) + '"'

    data = tomllib.loads(_LONG_INT.sub(mark, text))
    marks = {_LONG_MARK.format(i): v for i, v in enumerate(longs)}

    def restore(value):
        if isinstance(value, str):
            return marks.get(value, value)
        if isinstance(value, list):
            return [restore(v) for v in value]
        if isinstance(value, dict):
            return {k: restore(v) for k, v in value.items()}
        return value

    return restore(data)


def load_toml(path: Path, display: str) -> dict:
    """Read a TOML file (UTF-8, a byte-order mark at its start accepted), turning I/O and syntax errors into
    one-line :class:`InputFileError`."""
    try:
        folder = Path(path).is_dir()
        if not folder:
            with open(path, "rb") as fh:
                raw = fh.read()
    except FileNotFoundError:
        raise InputFileError(display, "", "file not found") from None
    except OSError as exc:
        raise InputFileError(display, "", f"cannot be read ({exc.strerror})") from None
    except ValueError as exc:  # a name the system cannot look up (a NUL byte)
        raise InputFileError(display, "", f"cannot be read ({exc})") from None
    if folder:
        raise InputFileError(display, "", "is a folder, not a TOML file")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputFileError(
            display, "", f"is not UTF-8 text (byte {exc.start}: {exc.reason})", "a UTF-8 TOML file"
        ) from None
    try:
        return _parse(text.removeprefix(_BOM))
    except tomllib.TOMLDecodeError as exc:
        raise InputFileError(display, "", f"is not valid TOML ({exc})") from None
    except RecursionError:
        raise InputFileError(display, "", "is not readable TOML: arrays or tables nested too deep") from None
    except ValueError as exc:  # left by _parse: not a long integer it could find
        raise InputFileError(display, "", f"cannot be read as TOML ({echo(str(exc))})") from None


def validate(
    data: dict, schema: dict[str, dict[str, Field]], file: str, free_sections: tuple[str, ...] = ()
) -> dict[str, dict[str, Any]]:
    """Validate a parsed TOML document against ``schema``.

    Returns ``{section: {field: value}}`` with defaults filled in. Sections named in ``free_sections``
    are passed through unvalidated (their contents are checked by the caller).
    """
    out: dict[str, dict[str, Any]] = {}
    top = schema.get("", {})
    for key, value in data.items():
        if key in top:
            continue
        if key in free_sections:
            continue
        if key not in schema or key == "":
            allowed = sorted([k for k in schema if k] + list(top) + list(free_sections))
            raise InputFileError(file, key_text(key), "unknown key", ", ".join(allowed))
        if not isinstance(value, dict):
            raise InputFileError(file, key, f"expected a table [{key}], got {echo(value)}")
    for section, fields in schema.items():
        raw = data if section == "" else data.get(section, {})
        if section and section not in data and any(f.required for f in fields.values()):
            raise InputFileError(file, section, "missing section")
        values: dict[str, Any] = {}
        for key in raw:
            if section == "" and (key in schema or key in free_sections):
                continue
            if key not in fields:
                path = f"{section}.{key_text(key)}" if section else key_text(key)
                raise InputFileError(file, path, "unknown key", ", ".join(sorted(fields)))
        for key, f in fields.items():
            path = f"{section}.{key}" if section else key
            if key in raw:
                values[key] = check_value(raw[key], f, file, path)
            elif f.required:
                raise InputFileError(file, path, "missing field", f.allowed())
            else:
                values[key] = f.default
        out[section] = values
    return out


class ShadowedFileWarning(UserWarning):
    """A bare name loaded the built-in while a file of that name exists in the current folder (it is not read)."""


def is_path(name_or_path) -> bool:
    """The rule that tells a file from a built-in name: a path object, or text with a ``/`` (or the system's own
    separator) or ending in ``.toml``, is a file; any other text is a built-in's name (``hover`` is the built-in
    even where a file ``./hover`` exists: ``./hover`` is that file)."""
    if isinstance(name_or_path, os.PathLike):
        return True
    text = str(name_or_path)
    seps = {"/", os.sep} | ({os.altsep} if os.altsep else set())
    return any(sep in text for sep in seps) or text.lower().endswith(".toml")


def _exists(path: Path) -> bool:
    try:
        return path.exists()
    except (OSError, ValueError):  # a name the system cannot look up (a NUL byte, too long)
        return False


def load_named(name_or_path, kind: str, package: str, folder: str, builtins: list[str], from_dict):
    """Load a built-in TOML file by name (``<package>/<folder>/<name>.toml``) or a file by path, and build
    the object with ``from_dict(data, display_name)``.

    Which it is follows :func:`is_path` alone, never what happens to exist: ``"hover"`` is the built-in (with a
    warning where a file ``hover`` exists in the current folder too), ``"./hover"``, ``"hover.toml"`` and
    ``Path("hover")`` are files. A bare name that is no built-in raises
    :class:`~omnicopter.errors.UnknownNameError` listing the built-ins (and suggesting ``./NAME`` where such a
    file exists)."""
    from importlib import resources

    from .errors import UnknownNameError

    text = str(name_or_path)
    if not is_path(name_or_path):
        local = _exists(Path(text))
        if text not in builtins:
            shown = text if len(text) <= ECHO_LIMIT else text[: ECHO_LIMIT - 3] + "..."
            err = UnknownNameError(kind, shown, builtins)
            if local:
                hint = f"; did you mean {err.suggestion!r}?" if err.suggestion else ""
                err.args = (
                    f"unknown {kind} {shown!r}: not one of the built-ins ({', '.join(builtins)}){hint}; a name without"
                    f" '/' or '.toml' is a built-in's: give ./{shown} to read the file of that name",
                )
            raise err
        if local:
            warnings.warn(
                f"{kind} {text!r} is the built-in; the file ./{text} is not read (give ./{text} for the file)",
                ShadowedFileWarning,
                stacklevel=3,
            )
        with resources.as_file(resources.files(package).joinpath(folder, text + ".toml")) as builtin:
            return from_dict(load_toml(builtin, text), text)
    return from_dict(load_toml(Path(text), text), text)


def _toml_value(value) -> str:
    """A validated value as TOML (strings, booleans, numbers, lists and lists of rows: all a schema holds)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {_toml_value(v)}" for k, v in value.items() if v is not None) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _comment(f: Field) -> str:
    parts = [f.doc] if f.doc else []
    parts.append(f.allowed())
    if not f.required:
        parts.append("default: " + ("none (see docs)" if f.default is None else _toml_value(f.default)))
    return "; ".join(parts)


def annotated_toml(values: dict[str, dict[str, Any]], schema: dict[str, dict[str, Field]], header: str = "") -> str:
    """The TOML text of validated ``values`` with every field of ``schema``, each with its meaning, unit,
    allowed range and default as a comment; fields without a value (``None``) are written commented out."""
    lines = [f"# {line}" if line else "#" for line in header.splitlines()]
    for section, fields in schema.items():
        if section:
            lines += ["", f"[{section}]"]
        for key, f in fields.items():
            value = values.get(section, {}).get(key)
            lines.append(f"# {_comment(f)}")
            lines.append(f"{key} = {_toml_value(value)}" if value is not None else f"# {key} = ...")
    return "\n".join(lines).lstrip("\n") + "\n"


def reference_markdown(schema: dict[str, dict[str, Field]], title: str, intro: str) -> str:
    """A Markdown reference of a schema: one table per section, every field with its type, unit, range,
    default and meaning (docs/scenario-file.md and docs/vehicle-file.md are generated by this)."""
    out = [f"# {title}", "", intro, ""]
    for section, fields in schema.items():
        out += [f"## {'[' + section + ']' if section else 'Top level'}", ""]
        out += ["| field | allowed | default | meaning |", "|---|---|---|---|"]
        for key, f in fields.items():
            default = "required" if f.required else ("—" if f.default is None else f"`{_toml_value(f.default)}`")
            doc, allowed = f.doc.replace("|", r"\|"), f.allowed().replace("|", r"\|")
            out.append(f"| `{key}` | {allowed} | {default} | {doc} |")
            for sub, sf in f.row or ():
                sub_default = "required" if sf.required else f"`{_toml_value(sf.default)}`"
                sub_doc, sub_allowed = sf.doc.replace("|", r"\|"), sf.allowed().replace("|", r"\|")
                out.append(f"| `{key}[].{sub}` | {sub_allowed} | {sub_default} | {sub_doc} |")
        out.append("")
    return "\n".join(out)
