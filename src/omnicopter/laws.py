"""The names of the flight code's control laws, defined once for files, the command line and the C codes.

Each name ``x`` is the C constant ``OC_LAW_<X>`` of ``core/fc/oc_fc.h``; :data:`TITLES` is how reports label
it (the paper's equation numbers). This module imports nothing heavy, so that parsing a scenario file or the
command line does not load the C core.
"""

from __future__ import annotations

#: The paper's attitude laws, on Euler angles: PD (eq. 7), Lyapunov-based (eq. 14), LQR (eq. 15).
PAPER_LAWS: tuple[str, ...] = ("pd", "lyapunov", "lqr")
#: Laws on the rotation itself (docs/controllers.md "Nonlinear laws"): geometric on SO(3) (Lee, Leok,
#: McClamroch 2010) and the quaternion-error law.
ROTATION_LAWS: tuple[str, ...] = ("geometric", "quaternion")
#: Every attitude law the flight code has.
LAWS: tuple[str, ...] = PAPER_LAWS + ROTATION_LAWS
#: How the vehicle moves sideways: M1 fixed fans (the vehicle tilts), M2 tilting fans (C: ``OC_MODE_M1/M2``).
MODES: tuple[str, ...] = ("m1", "m2")
#: Report labels.
TITLES: dict[str, str] = {
    "pd": "PD (7)",
    "lyapunov": "Lyapunov (14)",
    "lqr": "LQR (15)",
    "geometric": "geometric SO(3)",
    "quaternion": "quaternion error",
}


def c_constant(law: str) -> str:
    """The C constant's name of a law, e.g. ``OC_LAW_LQR``."""
    return f"OC_LAW_{law.upper()}"
