"""Checks of the Python API's arguments: each refuses what a C entry point could misread (a bool or a float taken
as an integer, a negative count wrapping around, NaN or infinity where a finite number is meant, a number float32
cannot hold) with a ValueError naming the argument and what it allows, as the input files' checks do."""

from __future__ import annotations

import math

import numpy as np

#: The largest C ``int`` (32 bits on every supported target).
INT_MAX = 2**31 - 1
#: The largest C ``long`` on the supported 64-bit targets.
LONG_MAX = 2**63 - 1
#: The largest finite float32: the flight code's number type.
FLOAT32_MAX = float(np.finfo(np.float32).max)
#: Seeds are C ``uint64_t``.
SEED_RANGE = "in [0, 2**64)"


def is_integer(value) -> bool:
    """An int or numpy integer, not a bool."""
    # bools are ints to Python, but True as a count or a seed is a mistake, never a 1
    return isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_))


def is_real(value) -> bool:
    """A real number (int, float or numpy's), not a bool."""
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, (bool, np.bool_))


def _between(least, most) -> str:
    if most is None:
        return f">= {least}"
    return f"in [{least}, {most}]"


def integer(name: str, value, least: int = 0, most: int | None = INT_MAX) -> int:
    """``value`` as an int, or ValueError unless it is an integer (not a bool) in ``[least, most]``."""
    if not is_integer(value) or value < least or (most is not None and value > most):
        raise ValueError(f"{name} must be an integer {_between(least, most)}, got {value!r}")
    return int(value)


def optional_integer(name: str, value, least: int, most: int | None, none: str):
    """None, or :func:`integer`; ``none`` says what None means (in the message)."""
    if value is None:
        return None
    if not is_integer(value) or value < least or (most is not None and value > most):
        raise ValueError(f"{name} must be an integer {_between(least, most)} or None ({none}), got {value!r}")
    return int(value)


def seed(name: str, value) -> int:
    """A seed: an integer in [0, 2**64) (a C ``uint64_t``)."""
    if not is_integer(value) or not 0 <= value < 2**64:
        raise ValueError(f"{name} must be an integer {SEED_RANGE}, got {value!r}")
    return int(value)


def _integers(values) -> list | None:
    """The elements of ``values`` as ints, or None unless every one is an integer (a bool in a list is refused,
    though numpy would make ``[True, 2]`` an integer array)."""
    if isinstance(values, np.ndarray) and values.dtype.kind in "iu":
        return values.reshape(-1).tolist()
    try:
        flat = np.asarray(values, dtype=object).reshape(-1).tolist()
    except ValueError:  # ragged
        return None
    return [int(v) for v in flat] if all(is_integer(v) for v in flat) else None


def seeds(name: str, values, n: int) -> np.ndarray:
    """``n`` seeds as uint64, each an integer in [0, 2**64); floats, bools and negatives are refused, never cast."""
    flat = _integers(values)
    if flat is None or len(flat) != n or not all(0 <= s < 2**64 for s in flat):
        raise ValueError(f"{name} must be {n} integers {SEED_RANGE}, got {short(values)}")
    return np.array(flat, dtype=np.uint64)


def indices(name: str, values, n: int) -> np.ndarray:
    """Distinct integers in [0, n - 1] (int64): which of n runs."""
    flat = _integers(values)
    if flat is None or np.ndim(values) > 1 or not all(0 <= i < n for i in flat) or len(set(flat)) != len(flat):
        raise ValueError(f"{name} must be distinct integers in [0, {n - 1}], got {short(values)}")
    return np.array(flat, dtype=np.int64)


def number(name: str, value, least=None, most=None, *, above=None) -> float:
    """``value`` as a float, or ValueError unless it is a finite real number (not a bool) with
    ``least <= value <= most`` and ``value > above`` where given."""
    ok = is_real(value) and math.isfinite(value)
    ok = ok and (least is None or value >= least) and (most is None or value <= most)
    ok = ok and (above is None or value > above)
    if not ok:
        bounds = [f"> {above:g}" if above is not None else "", f">= {least:g}" if least is not None else ""]
        bounds.append(f"<= {most:g}" if most is not None else "")
        allowed = " and ".join(b for b in bounds if b)
        raise ValueError(f"{name} must be a finite number{' ' + allowed if allowed else ''}, got {value!r}")
    return float(value)


def flag(name: str, value, optional: bool = False):
    """True or False (numpy's too), or None when ``optional``; anything else (``"no"``, 0, 1) is refused."""
    if value is None and optional:
        return None
    if not isinstance(value, (bool, np.bool_)):
        allowed = "True, False or None" if optional else "True or False"
        raise ValueError(f"{name} must be {allowed}, got {value!r}")
    return bool(value)


def shape(name: str, values) -> tuple[int, ...]:
    """The shape of ``values``, or ValueError naming it for a ragged nesting (numpy's own message names nothing)."""
    try:
        return np.shape(values)
    except ValueError:
        raise ValueError(f"{name} must be an array of numbers, got a ragged {short(values)}") from None


def finite_array(name: str, values, shape: tuple[int, ...], float32: bool = False) -> np.ndarray:
    """``values`` as a contiguous float64 array of ``shape``, every element finite (and within float32's range,
    where the flight code will read it in single precision)."""
    try:
        arr = np.ascontiguousarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        arr = None
    limit = FLOAT32_MAX if float32 else math.inf
    if arr is None or arr.shape != shape or not np.all(np.isfinite(arr) & (np.abs(arr) <= limit)):
        kind = f"finite numbers with |x| <= {FLOAT32_MAX:.4g} (float32)" if float32 else "finite numbers"
        got = f"shape {arr.shape}" if arr is not None and arr.shape != shape else short(values)
        raise ValueError(f"{name} must be {kind}, of shape {shape}, got {got}")
    return arr


def short(values) -> str:
    """``repr(values)``, cut to a message's length."""
    text = repr(values)
    return text if len(text) <= 120 else text[:117] + "..."
