"""The flight controller of ``core/fc``, configured from Python: law, gains, vehicle constants, allocation.

:class:`FlightController` builds the C ``oc_fc_params`` (single precision, as the firmware holds them) and
its cache (computed by ``oc_fc_init`` in C), and exposes the controller's own functions for tests.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from . import design
from ._core import ffi, lib
from .errors import UnknownNameError
from .params import Vehicle, load_vehicle

LAW_CODES = {"pd": lib.OC_LAW_PD, "lyapunov": lib.OC_LAW_LYAPUNOV, "lqr": lib.OC_LAW_LQR}
SAT_THRUST, SAT_ATTITUDE, SAT_CLIPPED = lib.OC_SAT_THRUST, lib.OC_SAT_ATTITUDE, lib.OC_SAT_CLIPPED


@dataclass(frozen=True)
class FlightController:
    """A control law with its gains for one vehicle.

    Parameters
    ----------
    vehicle : Vehicle
    law : {"pd", "lyapunov", "lqr"}
    gains : design.Gains
        By default :func:`omnicopter.design.equivalent_gains` (the paper's LQR design mapped onto all three).
    """

    vehicle: Vehicle
    law: str
    gains: design.Gains

    @classmethod
    def create(cls, vehicle: Vehicle | str, law: str = "pd", gains: design.Gains | None = None,
               **overrides) -> "FlightController":
        v = load_vehicle(vehicle)
        if law not in LAW_CODES:
            raise UnknownNameError("controller", law, LAW_CODES)
        g = gains or design.equivalent_gains(v)
        if overrides:
            g = design.with_overrides(g, **overrides)
        return cls(v, law, g)

    @cached_property
    def c_params(self):
        v, g = self.vehicle, self.gains
        p = ffi.new("oc_fc_params *")
        p.law = LAW_CODES[self.law]
        p.mass_kg = v.mass_kg
        p.gravity_m_s2 = v.gravity_m_s2
        p.b = list(design.attitude_gains_b(v))
        p.pos_kp = list(g.pos_kp)
        p.pos_kd = list(g.pos_kd)
        p.tilt_max_rad = g.tilt_max_rad
        p.tilt_compensation = int(g.tilt_compensation)
        p.pd_kp = list(g.pd_kp)
        p.pd_kd = list(g.pd_kd)
        p.lyap_k_angle = list(g.lyap_k_angle)
        p.lyap_k_rate = list(g.lyap_k_rate)
        p.lqr_K = [list(r) for r in g.lqr_K]
        p.alloc.E = design.allocation_effectiveness(v).tolist()
        p.alloc.speed_min_rad_s = list(v.rotor_speed_min_rad_s)
        p.alloc.speed_max_rad_s = list(v.rotor_speed_max_rad_s)
        return p

    @cached_property
    def c_cache(self):
        c = ffi.new("oc_fc_cache *")
        if lib.oc_fc_init(self.c_params, c) != 0:
            raise ValueError(f"vehicle {self.vehicle.name!r}: the allocation's effectiveness matrix is rank deficient")
        return c

    # ---- the C flight code's functions, one call each ---------------------------------------------
    def attitude_law(self, euler_des, euler, omega_B) -> np.ndarray:
        """U2, U3, U4 from the attitude law alone (float32 in C)."""
        out = ffi.new("float[3]")
        lib.oc_fc_attitude_law(self.c_params, list(map(float, euler_des)), list(map(float, euler)),
                               list(map(float, omega_B)), out)
        return np.array(list(out), dtype=np.float32)

    def allocate(self, U) -> "Allocation":
        """Rotor speeds for controls U1..U4, with what was achieved and the saturation flags."""
        _ = self.c_cache
        r = ffi.new("oc_alloc_result *")
        lib.oc_alloc_solve(ffi.addressof(self.c_params, "alloc"), ffi.addressof(self.c_cache, "alloc"),
                           list(map(float, U)), r)
        return Allocation(np.array(list(r.rotor_speed_rad_s), dtype=np.float32),
                          np.array(list(r.U_achieved), dtype=np.float32), int(r.saturation))

    def null_vector(self) -> np.ndarray:
        """Unit null vector n of the normalised effectiveness, from the C cache."""
        return np.array(list(self.c_cache.alloc.n), dtype=np.float32)


@dataclass(frozen=True)
class Allocation:
    """Result of one allocation: ``rotor_speeds_rad_s`` (5), ``U_achieved`` (4), ``saturation`` flags
    (``SAT_THRUST``: U1 was changed, ``SAT_ATTITUDE``: U2..U4 were scaled, ``SAT_CLIPPED``: speeds clipped)."""

    rotor_speeds_rad_s: np.ndarray
    U_achieved: np.ndarray
    saturation: int
