"""The names of the flight code's control laws, defined once for files, the command line and the C codes.

Each name ``x`` is the C constant ``OC_LAW_<X>`` of ``core/fc/oc_fc.h``; :data:`TITLES` is how reports label
it (the paper's equation numbers). This module imports nothing heavy, so that parsing a scenario file or the
command line does not load the C core.
"""

from __future__ import annotations

#: Attitude laws: PD (eq. 7), Lyapunov-based (eq. 14), LQR (eq. 15).
LAWS: tuple[str, ...] = ("pd", "lyapunov", "lqr")
#: How the vehicle moves sideways: M1 fixed fans (the vehicle tilts), M2 tilting fans (C: ``OC_MODE_M1/M2``).
MODES: tuple[str, ...] = ("m1", "m2")
#: Report labels.
TITLES: dict[str, str] = {"pd": "PD (7)", "lyapunov": "Lyapunov (14)", "lqr": "LQR (15)"}


def c_constant(law: str) -> str:
    """The C constant's name of a law, e.g. ``OC_LAW_LQR``."""
    return f"OC_LAW_{law.upper()}"
