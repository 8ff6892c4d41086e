"""Progress bars on standard error, through tqdm: shown only on a terminal, and only once a task has run for
more than a second (so logs, pipes and CI stay clean)."""

from __future__ import annotations

import sys

from tqdm import tqdm


class Progress:
    """Context manager over a tqdm bar that takes the work done so far: ``bar.update(done)``."""

    def __init__(self, total: int, label: str, enabled: bool = True, delay_s: float = 1.0, stream=None):
        stream = stream or sys.stderr
        on_terminal = bool(getattr(stream, "isatty", lambda: False)())
        self._bar = tqdm(
            total=max(int(total), 1),
            desc=label,
            file=stream,
            delay=delay_s,
            disable=not (enabled and on_terminal),
            leave=True,
            dynamic_ncols=True,
        )

    def __enter__(self) -> Progress:
        return self

    def update(self, done: int) -> None:
        self._bar.update(int(done) - self._bar.n)

    def __exit__(self, *exc) -> None:
        self._bar.close()
