"""Wind for the C core: a scenario's ``[wind]`` table as ``oc_wind_params`` (core/model/oc_wind.h), the
handbook's low-altitude turbulence, and the wind alone as a time series.

The model itself (mean, Dryden turbulence by exact steps of its shaping filters, 1-cosine gusts) and the drag
through which it acts (core/model/oc_aero.h) are C; docs/model.md "Wind and drag" has the equations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _core
from .errors import InputFileError

#: Feet in a metre's units: the handbook's low-altitude formulas take the height in feet.
FOOT_M = 0.3048
_SHAPES = {"pulse": "OC_GUST_PULSE", "step": "OC_GUST_STEP"}


@dataclass(frozen=True)
class Turbulence:
    """Dryden intensities and scale lengths of u (along the mean wind), v (across it) and w (down)."""

    sigma_m_s: tuple[float, float, float]
    length_scale_m: tuple[float, float, float]


def low_altitude_turbulence(altitude_m: float, w20_m_s: float) -> Turbulence:
    """MIL-F-8785C's low-altitude Dryden parameters (h < 1000 ft), with h in feet:

    .. math::
        L_w = h, \\quad L_u = L_v = \\frac{h}{(0.177 + 0.000823 h)^{1.2}}, \\quad
        \\sigma_w = 0.1 W_{20}, \\quad \\sigma_u = \\sigma_v = \\frac{\\sigma_w}{(0.177 + 0.000823 h)^{0.4}}

    ``w20_m_s`` is the wind speed at 20 ft (6.1 m).
    """
    h = altitude_m / FOOT_M
    base = 0.177 + 0.000823 * h
    length_u = h / base**1.2 * FOOT_M
    sigma_w = 0.1 * w20_m_s
    sigma_u = sigma_w / base**0.4
    return Turbulence((sigma_u, sigma_u, sigma_w), (length_u, length_u, altitude_m))


def turbulence(scenario) -> Turbulence | None:
    """The scenario's Dryden parameters (given directly or from altitude and W20), or None without turbulence."""
    w = scenario["wind"]
    if w["turbulence"] != "dryden":
        return None
    if w["sigma_m_s"] is not None:
        return Turbulence(tuple(w["sigma_m_s"]), tuple(w["length_scale_m"]))
    return low_altitude_turbulence(w["altitude_m"], w["w20_m_s"])


def c_wind_params(scenario, core=_core):
    """``oc_wind_params`` for the scenario's wind, or NULL when it has none (no wind and no drag)."""
    ffi, lib = core.ffi, core.lib
    w = scenario["wind"]
    if not w["enabled"]:
        return ffi.NULL
    c = ffi.new("oc_wind_params *")
    c.mean_N = list(w["mean_m_s"])
    turb = turbulence(scenario)
    c.turbulence = lib.OC_TURBULENCE_DRYDEN if turb else lib.OC_TURBULENCE_NONE
    if turb:
        c.sigma_m_s = list(turb.sigma_m_s)
        c.length_m = list(turb.length_scale_m)
    physics = scenario["rates"]["physics_hz"]
    c.update_every = int(round(physics / w["update_hz"]))
    c.n_gusts = len(w["gusts"])
    for i, g in enumerate(w["gusts"]):
        c.gust[i].start_s = g["start_s"]
        c.gust[i].duration_s = g["duration_s"]
        c.gust[i].amplitude_N = list(g["amplitude_m_s"])
        c.gust[i].shape = getattr(lib, _SHAPES[g["shape"]])
    return c


def check_vehicle(vehicle, scenario) -> None:
    """Wind acts only through drag: refuse a windy scenario for a vehicle without drag coefficients."""
    if scenario["wind"]["enabled"] and not vehicle.has_drag:
        raise InputFileError(
            vehicle.source_file or vehicle.name,
            "aerodynamics",
            f"has no drag coefficients, so the wind of scenario {scenario.name!r} cannot act on it",
            "drag_area_m2 or a rotor drag coefficient > 0",
        )


def series(scenario, n: int, airspeed_m_s: float, seed: int = 0, core=_core) -> np.ndarray:
    """The scenario's wind (mean + turbulence + gusts, NED, m/s) at ``n`` turbulence updates, for a vehicle at a
    constant frozen-field ``airspeed_m_s``: the C model alone, with a run's seed and stream. Shape (n, 3); row i
    is at t = i / update_hz."""
    from . import _arguments as args
    from .memory import check_memory

    n = args.integer("n", n, 0, 2**62)
    check_memory(f"a wind series of {n:,} samples", 24.0 * n, "ask for fewer samples (n)")
    params = c_wind_params(scenario, core)
    if params == core.ffi.NULL:
        return np.zeros((n, 3))
    out = np.empty((n, 3))
    h = 1.0 / scenario["wind"]["update_hz"]
    core.lib.oc_wind_series(params, int(seed), float(airspeed_m_s), h, int(n), core.ffi.from_buffer("double[]", out))
    return out


__all__ = ["Turbulence", "low_altitude_turbulence", "turbulence", "c_wind_params", "check_vehicle", "series"]
