"""C structs of Python objects, one per build of the core (``_core``; ``_core_fc64`` for precision tests).

Frozen dataclasses hold them beside their fields in ``__dict__``, as ``functools.cached_property`` does.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any


def per_core(obj: Any, name: str, core, build: Callable[[], Any]) -> Any:
    key = f"_{name}_{core.__name__}"
    if key not in obj.__dict__:
        obj.__dict__[key] = build()
    return obj.__dict__[key]


class CoreStructs:
    """Mixin for an object with a C parameter struct and a cache computed from it in C.

    Subclasses set ``_CACHE_TYPE`` (the cache's C type), ``_CACHE_INIT`` (the C function filling it, returning
    0 on success) and implement ``_build_c_params(ffi)`` and ``_cache_error(code)`` (the error for its code).
    """

    _CACHE_TYPE = ""
    _CACHE_INIT = ""

    def __getstate__(self):
        """Pickled without the C structs (cffi memory of this process): they are rebuilt on first use where the
        object lands (e.g. a Dask worker)."""
        return {k: v for k, v in self.__dict__.items() if not k.startswith(("_c_params_", "_c_cache_"))}

    def __setstate__(self, state):
        self.__dict__.update(state)

    @property
    def c_params(self):
        """The parameter struct in the package's core (single-precision flight code)."""
        from . import _core

        return self.c_params_in(_core)

    @property
    def c_cache(self):
        """The cache computed from :attr:`c_params` by the core."""
        from . import _core

        return self.c_cache_in(_core)

    def c_params_in(self, core):
        """The parameter struct in a given build of the core (``omnicopter._core`` or ``_core_fc64``)."""
        return per_core(self, "c_params", core, lambda: self._build_c_params(core.ffi))

    def c_cache_in(self, core):
        def build():
            c = core.ffi.new(self._CACHE_TYPE + " *")
            code = getattr(core.lib, self._CACHE_INIT)(self.c_params_in(core), c)
            if code != 0:
                raise self._cache_error(code)
            return c

        return per_core(self, "c_cache", core, build)

    def _build_c_params(self, ffi):  # pragma: no cover - abstract
        raise NotImplementedError

    def _cache_error(self, code: int) -> Exception:  # pragma: no cover - abstract
        raise NotImplementedError
