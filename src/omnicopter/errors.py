"""Typed errors for user input: each names the file, the field and what is allowed."""

from __future__ import annotations


def printable(text: str) -> str:
    """``text`` as an error message shows it, on one line: control characters and lone surrogates escaped (a newline
    as \\n)."""
    return "".join(ch if ch.isprintable() else ch.encode("unicode_escape").decode("ascii") for ch in text)


class OmnicopterError(Exception):
    """Base class of the package's errors."""


class InputFileError(OmnicopterError, ValueError):
    """A vehicle or scenario file (or an override of one of its fields) that cannot be accepted.

    Parameters
    ----------
    file : str
        The file's path or built-in name, as the user gave it.
    field : str
        Dotted path of the offending field, e.g. ``body.mass_kg``; empty for a file-level problem.
    problem : str
        What is wrong.
    allowed : str, optional
        The allowed values or range.
    """

    def __init__(self, file: str, field: str, problem: str, allowed: str | None = None):
        self.file = file
        self.field = field
        self.problem = problem
        self.allowed = allowed
        # a path or a field may hold a newline or a control character: escaped, the message stays one line
        where = printable(f"{file}: {field}" if field else str(file))
        text = f"{where}: {problem}"
        if allowed:
            text += f" (allowed: {allowed})"
        super().__init__(text)


class UnknownNameError(OmnicopterError, ValueError):
    """A built-in name (vehicle, scenario, controller) that does not exist."""

    def __init__(self, kind: str, name, choices):
        import difflib

        self.kind, self.name, self.choices = kind, name, tuple(choices)
        # a name that is not text (a number, a list) has no close match: difflib would iterate it
        close = difflib.get_close_matches(name, self.choices, n=1) if isinstance(name, str) else []
        #: The closest built-in name, when one is close enough to be a misspelling (else None).
        self.suggestion = close[0] if close else None
        hint = f"; did you mean {self.suggestion!r}?" if self.suggestion else ""
        shown = repr(name) if isinstance(name, str) else f"{type(name).__name__} {_short_repr(name)}"
        super().__init__(
            f"unknown {kind} {shown}: not one of the built-ins ({', '.join(self.choices)}); a file is named by a path "
            f"with a '/' or a .toml suffix{hint}"
        )


def _short_repr(value, limit: int = 60) -> str:
    """``repr(value)`` on one line, cut to ``limit`` characters (a repr that fails is named by its type)."""
    try:
        text = repr(value)
    except Exception:  # a hostile __repr__: the type says enough
        text = f"<{type(value).__name__}>"
    text = printable(text)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def check_name(argument: str, name, choices, kind: str | None = None) -> str:
    """``name`` if it is one of ``choices`` (the names an argument takes: a mode, a law); a TypeError naming
    ``argument`` when it is not a string at all (a list or an array would not even be hashable), an
    :class:`UnknownNameError` of ``kind`` (``argument`` by default) when it is another string."""
    choices = tuple(choices)
    if not isinstance(name, str):
        raise TypeError(
            f"{argument} must be a string, one of {', '.join(map(repr, choices))}; got {type(name).__name__} "
            f"{_short_repr(name)}"
        )
    if name not in choices:
        raise UnknownNameError(kind or argument, name, choices)
    return name


class MemoryBudgetError(OmnicopterError, ValueError):
    """What was asked for would need more memory than this machine can give; the message says how much, and
    which option reduces it."""

    def __init__(self, what: str, need_bytes: float, budget_bytes: float, remedy: str):
        self.what, self.need_bytes, self.budget_bytes, self.remedy = what, need_bytes, budget_bytes, remedy
        super().__init__(
            f"{what} would need {need_bytes / 2**30:.1f} GiB of memory, more than the "
            f"{budget_bytes / 2**30:.1f} GiB this machine has to spare; {remedy}"
        )
