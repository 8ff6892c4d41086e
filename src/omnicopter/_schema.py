"""Declarative validation of TOML input files (vehicles, scenarios).

A schema is a mapping ``section -> {field -> Field}`` (a section name of ``""`` holds top-level keys).
Validation refuses unknown sections and keys, missing required fields, wrong types, NaN and infinities,
and values outside each field's range, always with an :class:`~omnicopter.errors.InputFileError` naming
the file, the dotted field and the allowed range.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .errors import InputFileError

_MISSING = object()


@dataclass(frozen=True)
class Field:
    """One field of an input file.

    ``kind`` is ``"float"``, ``"int"``, ``"bool"``, ``"str"``, ``"float[n]"`` or ``"int[n]"`` (a list
    of exactly n values) or ``"float[]"`` (any non-empty length). Bounds apply to every element.
    """

    kind: str
    unit: str = ""
    doc: str = ""
    min: float | None = None
    max: float | None = None
    min_open: bool = False
    max_open: bool = False
    choices: tuple | None = None
    default: Any = _MISSING

    @property
    def required(self) -> bool:
        return self.default is _MISSING

    def allowed(self) -> str:
        if self.choices is not None:
            return "one of " + ", ".join(repr(c) for c in self.choices)
        base, _, count = self.kind.partition("[")
        lo = "" if self.min is None else f"{'>' if self.min_open else '>='} {self.min:g}"
        hi = "" if self.max is None else f"{'<' if self.max_open else '<='} {self.max:g}"
        rng = " and ".join(s for s in (lo, hi) if s)
        what = {"float": "a number", "int": "an integer", "bool": "true or false", "str": "a string"}[base]
        if count:
            n = count.rstrip("]")
            what = f"a list of {n + ' ' if n else ''}{'numbers' if base == 'float' else base + 's'}"
        if rng:
            what += f" {rng}"
        return what + (f" [{self.unit}]" if self.unit else "")


def _check_scalar(value, f: Field, base: str, file: str, path: str):
    if base == "bool":
        if not isinstance(value, bool):
            raise InputFileError(file, path, f"expected true or false, got {value!r}", f.allowed())
        return value
    if base == "str":
        if not isinstance(value, str):
            raise InputFileError(file, path, f"expected a string, got {value!r}", f.allowed())
        if f.choices is not None and value not in f.choices:
            raise InputFileError(file, path, f"{value!r} is not allowed", f.allowed())
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputFileError(file, path, f"expected a number, got {value!r}", f.allowed())
    if base == "int" and not isinstance(value, int):
        raise InputFileError(file, path, f"expected an integer, got {value!r}", f.allowed())
    if isinstance(value, float) and not math.isfinite(value):
        raise InputFileError(file, path, f"{value} is not a finite number", f.allowed())
    if f.choices is not None and value not in f.choices:
        raise InputFileError(file, path, f"{value!r} is not allowed", f.allowed())
    if f.min is not None and (value < f.min or (f.min_open and value == f.min)):
        raise InputFileError(file, path, f"{value!r} is out of range", f.allowed())
    if f.max is not None and (value > f.max or (f.max_open and value == f.max)):
        raise InputFileError(file, path, f"{value!r} is out of range", f.allowed())
    return float(value) if base == "float" else value


def check_value(value, f: Field, file: str, path: str):
    """Validate one value against its field; returns it normalised (floats as float, lists as tuples)."""
    if f.kind.startswith("float[]["):
        # A table: a list of rows, each a list of a fixed count of numbers.
        row = Field(f.kind[len("float[]"):].join(("float", "")), f.unit, f.doc, f.min, f.max, f.min_open, f.max_open)
        if not isinstance(value, list):
            raise InputFileError(file, path, f"expected a list of rows, got {value!r}", f.doc or row.allowed())
        return tuple(check_value(r, row, file, f"{path}[{i}]") for i, r in enumerate(value))
    base, bracket, count = f.kind.partition("[")
    if not bracket:
        return _check_scalar(value, f, base, file, path)
    n = count.rstrip("]")
    if not isinstance(value, list) or (n and len(value) != int(n)) or not value:
        raise InputFileError(file, path, f"expected {f.allowed().split(' [')[0]}, got {value!r}", f.allowed())
    return tuple(_check_scalar(v, f, base, file, f"{path}[{i}]") for i, v in enumerate(value))


def load_toml(path: Path, display: str) -> dict:
    """Read a TOML file, turning I/O and syntax errors into one-line :class:`InputFileError`."""
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise InputFileError(display, "", "file not found") from None
    except OSError as exc:
        raise InputFileError(display, "", f"cannot be read ({exc.strerror})") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputFileError(display, "", f"is not valid TOML ({exc})") from None


def validate(data: dict, schema: dict[str, dict[str, Field]], file: str,
             free_sections: tuple[str, ...] = ()) -> dict[str, dict[str, Any]]:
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
            raise InputFileError(file, key, "unknown key", ", ".join(allowed))
        if not isinstance(value, dict):
            raise InputFileError(file, key, f"expected a table [{key}], got {value!r}")
    for section, fields in schema.items():
        raw = data if section == "" else data.get(section, {})
        if section and section not in data and any(f.required for f in fields.values()):
            raise InputFileError(file, section, "missing section")
        values: dict[str, Any] = {}
        for key in raw:
            if section == "" and (key in schema or key in free_sections):
                continue
            if key not in fields:
                path = f"{section}.{key}" if section else key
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


def load_named(name_or_path, kind: str, package: str, folder: str, builtins: list[str], from_dict):
    """Load a built-in TOML file by name (``<package>/<folder>/<name>.toml``) or a file by path, and build
    the object with ``from_dict(data, display_name)``. A name that is neither raises
    :class:`~omnicopter.errors.UnknownNameError` listing the built-ins."""
    from importlib import resources

    from .errors import UnknownNameError

    text = str(name_or_path)
    path = Path(text)
    if not path.exists() and "/" not in text and not text.endswith(".toml"):
        if text not in builtins:
            raise UnknownNameError(kind, text, builtins)
        with resources.as_file(resources.files(package).joinpath(folder, text + ".toml")) as builtin:
            return from_dict(load_toml(builtin, text), text)
    return from_dict(load_toml(path, text), text)
