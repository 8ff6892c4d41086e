"""The command line as a user runs it: a fresh interpreter, so exit codes, stderr and signals are the real ones."""

import subprocess
import sys


def run_cli(*args, cwd=None):
    """Run ``python -m omnicopter.cli ARGS``; the completed process with text stdout and stderr."""
    return subprocess.run([sys.executable, "-m", "omnicopter.cli", *args], capture_output=True, text=True, cwd=cwd)
