"""Per-object memo of C structs, one per build of the core (``_core``, ``_core_fc64``).

Frozen dataclasses hold them beside their fields in ``__dict__``, as ``functools.cached_property`` does.
"""
from __future__ import annotations

from typing import Any, Callable


def per_core(obj: Any, name: str, core, build: Callable[[], Any]) -> Any:
    key = f"_{name}_{core.__name__}"
    if key not in obj.__dict__:
        obj.__dict__[key] = build()
    return obj.__dict__[key]
