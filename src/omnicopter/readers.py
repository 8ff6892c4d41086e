"""Readers that trust nothing they read: run folders, Monte Carlo folders and anything else omnicopter reads back.

A file is read only when it is a regular file (never a device, a pipe or a folder), within a size that such a file
can have and the memory budget; JSON, Parquet and CSV are checked for what the caller needs (an object, the columns,
their types, finite numbers). Every problem is an :class:`~omnicopter.errors.InputFileError` naming the file, the
field and what is wrong: the command line prints one line and exits 2.
"""

from __future__ import annotations

import json
import math
import os
import stat
from collections.abc import Callable
from pathlib import Path

import numpy as np

from .memory import check_memory

#: Largest ``run.json`` or ``summary.json`` read (they hold a few kB; anything this big is not one).
JSON_LIMIT_BYTES = 16 * 2**20


def one_line(exc: BaseException) -> str:
    """An exception's message on one line (never empty)."""
    return " ".join(str(exc).split()) or type(exc).__name__


def read_bytes(path, limit: float | None = None) -> bytes:
    """The bytes of the regular file at ``path``; a device, a pipe, a folder, a missing or unreadable file, or one
    over ``limit`` bytes is refused (:class:`~omnicopter.errors.InputFileError` naming it) without reading it."""
    from .errors import InputFileError

    path = Path(path)
    name = str(path)

    def refuse_kind(mode: int) -> None:
        if not stat.S_ISREG(mode):
            kind = "a folder" if stat.S_ISDIR(mode) else "a device, pipe or socket"
            raise InputFileError(name, "", f"is {kind}, not a file")

    try:
        refuse_kind(os.stat(path).st_mode)  # before opening: opening a device may itself do something
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise InputFileError(name, "", "file not found") from None
    except OSError as exc:
        raise InputFileError(name, "", f"cannot be read ({exc.strerror or one_line(exc)})") from None
    with os.fdopen(fd, "rb") as fh:
        st = os.fstat(fh.fileno())
        refuse_kind(st.st_mode)  # what was opened, should the path have changed in between
        if limit is not None and st.st_size > limit:
            raise InputFileError(name, "", f"is {st.st_size} bytes, more than such a file ever holds ({limit:.0f})")
        check_memory(f"reading {name}", st.st_size, "the file is larger than this machine can hold")
        try:
            return fh.read()
        except OSError as exc:
            raise InputFileError(name, "", f"cannot be read ({exc.strerror or one_line(exc)})") from None


def read_json(path, what: str) -> dict:
    """The JSON object in the file at ``path`` (``what`` it should be, for the message): read as
    :func:`read_bytes` does, and refused unless UTF-8 JSON whose top level is an object."""
    from .errors import InputFileError

    name = str(path)
    raw = read_bytes(path, JSON_LIMIT_BYTES)
    try:
        doc = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise InputFileError(name, "", f"is not UTF-8 text (byte {exc.start}: {exc.reason})") from None
    except RecursionError:
        raise InputFileError(name, "", "is not valid JSON (nested too deeply)") from None
    except ValueError as exc:
        raise InputFileError(name, "", f"is not valid JSON ({one_line(exc)}; truncated or overwritten?)") from None
    if not isinstance(doc, dict):
        raise InputFileError(name, "", f"is not {what} (a JSON object expected, found {type(doc).__name__})")
    return doc


def json_table(doc: dict, key: str, file: str) -> dict:
    """``doc[key]``, which must be a JSON object (a table)."""
    from .errors import InputFileError

    if key not in doc:
        raise InputFileError(file, key, "missing")
    value = doc[key]
    if not isinstance(value, dict):
        raise InputFileError(file, key, f"expected a table, found {describe_value(value)}")
    return value


def describe_value(value) -> str:
    text = repr(value)
    return f"{type(value).__name__} {text[:40]}{'...' if len(text) > 40 else ''}"


def read_number(value, file: str, field_name: str) -> float:
    """A number as JSON holds it: ``null`` (what :func:`json_safe` writes for NaN) back to NaN."""
    from .errors import InputFileError

    if value is None:
        return math.nan
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputFileError(file, field_name, f"expected a number, found {describe_value(value)}")
    try:
        return float(value)
    except OverflowError:  # JSON holds integers of any size; 10**400 is no float
        magnitude = int(abs(int(value)).bit_length() * math.log10(2))  # str() refuses an int of 4,300 digits
        raise InputFileError(
            file, field_name, f"an integer of about 10**{magnitude}, beyond a float's range", "|x| <= 1.8e308"
        ) from None


def read_numbers(raw, file: str, field_name: str) -> dict[str, float]:
    """A JSON table of numbers (``null`` for NaN) as a dict of floats."""
    from .errors import InputFileError

    if not isinstance(raw, dict):
        raise InputFileError(file, field_name, f"expected a table of numbers, found {describe_value(raw)}")
    return {k: read_number(v, file, f"{field_name}.{k}") for k, v in raw.items()}


def numeric_column(values: np.ndarray, dtype: np.dtype, file: str, name: str) -> np.ndarray:
    """A column read from a file, as ``dtype``: numbers only; for an integer type whole numbers in its range, for
    a boolean one true/false or 0/1."""
    from .errors import InputFileError

    values = np.asarray(values)
    if dtype.kind == "b":
        if values.dtype.kind == "b":
            return values
        if values.dtype.kind in "iu" and np.isin(values, (0, 1)).all():
            return values.astype(bool)
        raise InputFileError(file, name, "holds values other than true and false")
    if values.dtype.kind not in "iuf":
        kind = {"U": "text", "S": "bytes", "O": "text or mixed values", "b": "true/false values"}
        raise InputFileError(file, name, f"holds {kind.get(values.dtype.kind, str(values.dtype))}, not numbers")
    if dtype.kind in "iu":
        if values.dtype.kind == "f":
            bad = ~np.isfinite(values) | (values != np.round(values))
            if bad.any():
                k = int(np.argmax(bad))
                raise InputFileError(file, name, f"row {k + 1}: {float(values[k]):g} is not a whole number")
        info = np.iinfo(dtype)
        if values.size and (values.min() < info.min or values.max() > info.max):
            raise InputFileError(file, name, f"holds values outside {info.min}..{info.max}")
    with np.errstate(over="ignore"):  # a float64 beyond float32's range becomes infinite, for the finite checks
        return values.astype(dtype, copy=False)


#: In :func:`read_parquet`'s ``dtypes``: a column of text (strings), not numbers.
TEXT = "text"


def read_parquet(path, columns, dtypes=None, optional: Callable[[str], bool] | None = None) -> dict[str, np.ndarray]:
    """The named ``columns`` of a Parquet file (and those ``optional`` accepts, where present), each a numeric
    array (``dtypes``: name -> numpy type, default float64; :data:`TEXT` for strings), all of one length. A file
    that is not Parquet, is truncated, lacks a column, holds text or empty cells where numbers belong, or would not
    fit in memory is refused with an :class:`~omnicopter.errors.InputFileError` naming the file (pyarrow's own
    errors, OSError among them, become one)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from .errors import InputFileError

    name = str(path)
    types = dtypes or {}
    raw = read_bytes(path)
    try:
        pf = pq.ParquetFile(pa.BufferReader(raw))
        schema = pf.schema_arrow
        present = list(schema.names)
        required = list(columns)
        columns = required + [c for c in present if optional and c not in required and optional(c)]
        missing = [c for c in columns if c not in present]
        if missing:
            more = f" and {len(missing) - 5} more" if len(missing) > 5 else ""
            plural = "s" if len(missing) > 1 else ""
            raise InputFileError(name, "", f"lacks the column{plural} {', '.join(missing[:5])}{more}")
        for c in columns:
            if present.count(c) > 1:
                raise InputFileError(name, c, "appears more than once")
            kind = schema.field(c).type
            if types.get(c) == TEXT:
                if not (pa.types.is_string(kind) or pa.types.is_large_string(kind)):
                    raise InputFileError(name, c, f"holds {kind} values, not text")
            elif not (pa.types.is_integer(kind) or pa.types.is_floating(kind) or pa.types.is_boolean(kind)):
                raise InputFileError(name, c, f"holds {kind} values, not numbers")
        rows = pf.metadata.num_rows
        check_memory(f"reading {name}", 16.0 * rows * len(columns), f"it says it holds {rows} rows: damaged?")
        table = pf.read(columns=columns)
        out = {}
        for c in columns:
            col = table.column(c)
            if col.null_count:
                raise InputFileError(name, c, f"has {col.null_count} empty cell{'s' if col.null_count > 1 else ''}")
            out[c] = col.to_numpy(zero_copy_only=False)
    except InputFileError:
        raise
    except (pa.ArrowException, OSError, ValueError, TypeError, KeyError, IndexError, EOFError) as exc:
        raise InputFileError(
            name, "", f"is not a readable Parquet file ({one_line(exc)}; truncated or corrupt?)"
        ) from None
    return {
        c: np.array(v, dtype=object)
        if types.get(c) == TEXT
        else numeric_column(v, np.dtype(types.get(c, np.float64)), name, c)
        for c, v in out.items()
    }


def read_csv(path, columns, dtypes=None) -> dict[str, np.ndarray]:
    """The named ``columns`` of a CSV file whose first line names them (as :meth:`SimResult.to_csv` writes it);
    refused like :func:`read_parquet`, a bad cell named by its line and column."""
    import io
    import warnings

    from .errors import InputFileError

    name = str(path)
    raw = read_bytes(path)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputFileError(name, "", f"is not UTF-8 text (byte {exc.start}: {exc.reason})") from None
    lines = text.splitlines()
    if not lines or not lines[0].strip():
        raise InputFileError(name, "", "is empty (no header line naming the columns)")
    header = [h.strip() for h in lines[0].split(",")]
    missing = [c for c in columns if c not in header]
    if missing:
        more = f" and {len(missing) - 5} more" if len(missing) > 5 else ""
        raise InputFileError(
            name, "", f"lacks the column{'s' if len(missing) > 1 else ''} {', '.join(missing[:5])}{more}"
        )
    for c in columns:
        if header.count(c) > 1:
            raise InputFileError(name, c, "appears more than once")
    rows = sum(1 for line in lines[1:] if line.strip())
    check_memory(f"reading {name}", 16.0 * rows * len(header), "the file is larger than this machine can hold")
    if rows == 0:
        table = np.empty((0, len(header)))
    else:
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                table = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, ndmin=2, comments=None)
        except ValueError as exc:
            raise InputFileError(name, "", _csv_problem(lines, header) or one_line(exc).split(";")[0]) from None
        if table.shape[1] != len(header):
            raise InputFileError(name, "", f"rows have {table.shape[1]} cells, the header names {len(header)} columns")
    types = dtypes or {}
    return {c: numeric_column(table[:, header.index(c)], np.dtype(types.get(c, np.float64)), name, c) for c in columns}


def _csv_problem(lines: list[str], header: list[str]) -> str:
    """The first bad line of a CSV file that numpy refused, said as a person would."""
    for number, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        cells = line.split(",")
        if len(cells) != len(header):
            return f"line {number} has {len(cells)} cells, the header names {len(header)} columns (truncated?)"
        for column, cell in zip(header, cells, strict=True):
            try:
                float(cell)
            except ValueError:
                return f"line {number}, column {column}: {cell.strip()[:30]!r} is not a number"
    return ""


def require_finite(data: dict, columns, file: str, t=None) -> None:
    """Refuse NaN or infinite values in ``columns`` of ``data`` (naming ``file``, the column and the row)."""
    from .errors import InputFileError

    for c in columns:
        values = np.asarray(data[c])
        if values.dtype.kind != "f":
            continue
        bad = ~np.isfinite(values)
        if bad.any():
            k = int(np.argmax(bad))
            at = f" (t = {float(t[k]):g} s)" if t is not None and np.isfinite(t[k]) else ""
            what = "NaN" if np.isnan(values[k]) else "infinite"
            raise InputFileError(file, c, f"row {k + 1}{at} is {what}, where a number is needed")
