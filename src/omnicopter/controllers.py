"""The flight controller of ``core/fc``, configured from Python: law, gains, vehicle constants, allocation.

:class:`FlightController` builds the C ``oc_fc_params`` (single precision, as the firmware holds them) and
its cache (computed by ``oc_fc_init`` in C), and exposes the controller's own functions for tests.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import design
from ._core import ffi, lib
from ._cstructs import CoreStructs
from .errors import UnknownNameError
from .laws import LAWS, c_constant
from .params import Vehicle, load_vehicle

LAW_CODES = {law: getattr(lib, c_constant(law)) for law in LAWS}
SAT_THRUST, SAT_ATTITUDE, SAT_CLIPPED = lib.OC_SAT_THRUST, lib.OC_SAT_ATTITUDE, lib.OC_SAT_CLIPPED


@dataclass(frozen=True)
class FlightController(CoreStructs):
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
    estimator: EstimatorGains
    attitude_hz: float = 250.0
    position_hz: float = 50.0

    @classmethod
    def create(
        cls,
        vehicle: Vehicle | str,
        law: str = "pd",
        gains: design.Gains | None = None,
        estimator: EstimatorGains | None = None,
        attitude_hz: float = 250.0,
        position_hz: float = 50.0,
        **overrides,
    ) -> FlightController:
        v = load_vehicle(vehicle)
        if law not in LAW_CODES:
            raise UnknownNameError("controller", law, LAW_CODES)
        g = gains or design.equivalent_gains(v)
        if overrides:
            g = design.with_overrides(g, **overrides)
        return cls(v, law, g, estimator or EstimatorGains(), float(attitude_hz), float(position_hz))

    _CACHE_TYPE = "oc_flight_cache"
    _CACHE_INIT = "oc_flight_init"

    def _cache_error(self) -> Exception:
        return ValueError(f"vehicle {self.vehicle.name!r}: the allocation's effectiveness matrix is rank deficient")

    def _build_c_params(self, ffi):
        v = self.vehicle
        f = ffi.new("oc_flight_params *")
        self._fill_fc(f.fc)
        e = self.estimator
        f.est.kp, f.est.ki, f.est.k_heading = e.kp, e.ki, e.heading_gain
        f.est.accel_reject_m_s2, f.est.gravity_m_s2, f.est.bias_max_rad_s = (
            e.accel_reject_m_s2,
            v.gravity_m_s2,
            e.bias_max_rad_s,
        )
        f.motor.volt_per_speed_v_s_rad = [1.0 / k for k in v.speed_per_volt_rad_s_v]
        f.motor.pwm_min_us, f.motor.pwm_max_us = v.esc_pwm_min_us, v.esc_pwm_max_us
        f.motor.battery_min_v = v.battery_empty_v
        f.dt_s = 1.0 / self.attitude_hz
        f.position_every = int(round(self.attitude_hz / self.position_hz))
        return f

    @property
    def c_fc_params(self):
        """The control laws' ``oc_fc_params`` inside :attr:`c_params`."""
        return ffi.addressof(self.c_params, "fc")

    def _fill_fc(self, p):
        v, g = self.vehicle, self.gains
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

    # ---- the C flight code's functions, one call each ---------------------------------------------
    def attitude_law(self, euler_des, euler, omega_B) -> np.ndarray:
        """U2, U3, U4 from the attitude law alone (float32 in C)."""
        out = ffi.new("float[3]")
        lib.oc_fc_attitude_law(
            self.c_fc_params, list(map(float, euler_des)), list(map(float, euler)), list(map(float, omega_B)), out
        )
        return np.array(list(out), dtype=np.float32)

    def allocate(self, U) -> Allocation:
        """Rotor speeds for controls U1..U4, with what was achieved and the saturation flags."""
        _ = self.c_cache
        r = ffi.new("oc_alloc_result *")
        alloc = ffi.addressof(self.c_params, "fc", "alloc")
        lib.oc_alloc_solve(alloc, ffi.addressof(self.c_cache, "fc", "alloc"), list(map(float, U)), r)
        achieved = ffi.new("float[4]")
        lib.oc_alloc_achieved(alloc, r.rotor_speed_rad_s, achieved)
        return Allocation(
            np.array(list(r.rotor_speed_rad_s), dtype=np.float32),
            np.array(list(achieved), dtype=np.float32),
            int(r.saturation),
        )

    def null_vector(self) -> np.ndarray:
        """Unit null vector n of the normalised effectiveness, from the C cache."""
        return np.array(list(self.c_cache.fc.alloc.n), dtype=np.float32)


@dataclass(frozen=True)
class EstimatorGains:
    """Gains of the Mahony attitude estimator (``core/fc/oc_estimator.h``).

    ``kp`` (1/s): crossover between gyro integration and the gravity/heading references; 1 rad/s trusts the
    gyro above about 0.16 Hz. ``ki`` (1/s^2): gyro-bias tracking, time constant about kp/ki = 20 s.
    ``heading_gain``: weight of the magnetometer heading against gravity. ``accel_reject_m_s2``: skip the
    accelerometer while its magnitude is farther than this from g. ``bias_max_rad_s``: bias clamp.
    """

    kp: float = 1.0
    ki: float = 0.05
    heading_gain: float = 0.5
    accel_reject_m_s2: float = 2.0
    bias_max_rad_s: float = 0.2

    def to_dict(self) -> dict:
        return {
            "kp": self.kp,
            "ki": self.ki,
            "heading_gain": self.heading_gain,
            "accel_reject_m_s2": self.accel_reject_m_s2,
            "bias_max_rad_s": self.bias_max_rad_s,
        }


@dataclass(frozen=True)
class Allocation:
    """Result of one allocation: ``rotor_speeds_rad_s`` (5), ``U_achieved`` (4), ``saturation`` flags
    (``SAT_THRUST``: U1 was changed, ``SAT_ATTITUDE``: U2..U4 were scaled, ``SAT_CLIPPED``: speeds clipped)."""

    rotor_speeds_rad_s: np.ndarray
    U_achieved: np.ndarray
    saturation: int
