"""A minimal progress bar on standard error, shown only once a task has run for more than a second."""
from __future__ import annotations

import sys
import time


class Progress:
    """Context manager: ``with Progress(total, label) as bar: bar.update(done)``."""

    def __init__(self, total: int, label: str, enabled: bool = True, delay_s: float = 1.0, stream=None):
        self.total, self.label, self.enabled, self.delay_s = max(int(total), 1), label, enabled, delay_s
        self.stream = stream or sys.stderr
        self._t0 = time.monotonic()
        self._shown = False

    def __enter__(self) -> "Progress":
        return self

    def update(self, done: int) -> None:
        if not self.enabled:
            return
        elapsed = time.monotonic() - self._t0
        if elapsed < self.delay_s and not self._shown:
            return
        self._shown = True
        frac = min(done / self.total, 1.0)
        width = 30
        bar = "#" * int(frac * width) + "-" * (width - int(frac * width))
        eta = elapsed / frac - elapsed if frac > 0 else float("nan")
        self.stream.write(f"\r{self.label} [{bar}] {frac * 100:5.1f}% {elapsed:5.1f}s eta {eta:4.1f}s")
        self.stream.flush()

    def __exit__(self, *exc) -> None:
        if self._shown:
            self.stream.write("\n")
            self.stream.flush()
