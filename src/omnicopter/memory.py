"""The memory budget: what a command may plan to allocate, checked before it allocates (one sentence instead of a
MemoryError part-way through).

The budget is :data:`MEMORY_SHARE` of the least of what limits this process:

- the memory the machine has available (``MemAvailable`` of ``/proc/meminfo``: free memory and the caches the
  kernel gives back; the free pages of ``sysconf`` where that file is missing);
- the address space left under ``ulimit -v`` (RLIMIT_AS, less the process's present size);
- the memory left in its control group (cgroup v2 ``memory.max`` less ``memory.current``, or v1's
  ``memory.limit_in_bytes`` less ``memory.usage_in_bytes``), as containers and batch schedulers set it.
"""

from __future__ import annotations

import os
import resource
from pathlib import Path

#: Share of the memory this process may use that one command may plan to use.
MEMORY_SHARE = 0.5
#: Where the memory is unknown (no /proc, no sysconf): a small machine's.
UNKNOWN_BYTES = 8 * 2**30
#: Where control groups are mounted, and where the process says which it is in.
CGROUP_ROOT = Path("/sys/fs/cgroup")
PROC_SELF_CGROUP = Path("/proc/self/cgroup")


def _meminfo_kib(key: str, path: Path = Path("/proc/meminfo")) -> float | None:
    try:
        for line in path.read_text().splitlines():
            name, _, rest = line.partition(":")
            if name == key:
                return float(rest.split()[0])
    except (OSError, ValueError, IndexError):
        return None
    return None


def available_bytes() -> float:
    """The memory the machine has available now."""
    kib = _meminfo_kib("MemAvailable")
    if kib is not None:
        return kib * 1024.0
    try:
        return float(os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))
    except (ValueError, OSError, AttributeError):
        return float(UNKNOWN_BYTES)


def address_space_headroom() -> float:
    """What ``ulimit -v`` (RLIMIT_AS) leaves this process beyond its present size; infinite without a limit."""
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft == resource.RLIM_INFINITY:
        return float("inf")
    size_kib = _meminfo_kib("VmSize", Path("/proc/self/status"))
    return max(0.0, float(soft) - (size_kib or 0.0) * 1024.0)


def _read_number(path: Path) -> float | None:
    try:
        text = path.read_text().strip()
    except OSError:
        return None
    if text == "max":
        return float("inf")
    try:
        return float(text)
    except ValueError:
        return None


def cgroup_headroom(root: Path = CGROUP_ROOT, self_cgroup: Path = PROC_SELF_CGROUP) -> float:
    """The memory this process's control group has left (v2 or v1); infinite without a limit or a group."""
    try:
        lines = self_cgroup.read_text().splitlines()
    except OSError:
        return float("inf")
    left = float("inf")
    for line in lines:
        parts = line.split(":", 2)
        if len(parts) != 3:
            continue
        _, controllers, group = parts
        rel = group.lstrip("/")
        if controllers == "":  # v2: the unified hierarchy
            limit, used = root / rel / "memory.max", root / rel / "memory.current"
        elif "memory" in controllers.split(","):  # v1: the memory controller's own hierarchy
            limit, used = (
                root / "memory" / rel / "memory.limit_in_bytes",
                root / "memory" / rel / "memory.usage_in_bytes",
            )
        else:
            continue
        cap, now = _read_number(limit), _read_number(used)
        # v1 writes "no limit" as a number near 2**63
        if cap is not None and cap < 2**60:
            left = min(left, max(0.0, cap - (now or 0.0)))
    return left


def memory_budget() -> float:
    """Bytes a command may plan for: :data:`MEMORY_SHARE` of the least of the machine's available memory, the
    address space ``ulimit -v`` leaves and the control group's memory left."""
    return MEMORY_SHARE * min(available_bytes(), address_space_headroom(), cgroup_headroom())


def check_memory(what: str, need_bytes: float, remedy: str) -> None:
    """Refuse up front what would not fit (:class:`~omnicopter.errors.MemoryBudgetError`), before allocating."""
    from .errors import MemoryBudgetError

    budget = memory_budget()
    if need_bytes > budget:
        raise MemoryBudgetError(what, need_bytes, budget, remedy)
