"""The firmware toolchains the chip tests need: skipped where they are missing, a failure in CI (.ci/run installs
them, so a missing one there means the environment is broken, not that the test does not apply)."""

import os
import shutil
from pathlib import Path

import pytest


def missing(tools, headers=()) -> list[str]:
    return [t for t in tools if not shutil.which(t)] + [h for h in headers if not Path(h).is_file()]


def require(absent: list[str]) -> None:
    if absent:
        if os.environ.get("CI"):
            pytest.fail(f"CI must have the firmware toolchains (.ci/run installs them); missing: {absent}")
        pytest.skip(f"firmware toolchains not installed: {absent}")
