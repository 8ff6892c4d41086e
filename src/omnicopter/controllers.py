"""The flight controller of ``core/fc``, configured from Python: law, gains, vehicle constants, allocation.

:class:`FlightController` builds the C ``oc_fc_params`` (single precision, as the firmware holds them) and
its cache (computed by ``oc_fc_init`` in C), and exposes the controller's own functions for tests.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass

import numpy as np

from . import _arguments as args
from . import design
from ._core import ffi, lib
from ._cstructs import CoreStructs
from .errors import InputFileError, check_name
from .laws import LAWS, MODES, c_constant
from .params import Vehicle, load_vehicle

LAW_CODES = {law: getattr(lib, c_constant(law)) for law in LAWS}
MODE_CODES = {mode: getattr(lib, f"OC_MODE_{mode.upper()}") for mode in MODES}
SAT_THRUST, SAT_ATTITUDE, SAT_CLIPPED = lib.OC_SAT_THRUST, lib.OC_SAT_ATTITUDE, lib.OC_SAT_CLIPPED
SAT_LATERAL = lib.OC_SAT_LATERAL


@dataclass(frozen=True)
class FlightController(CoreStructs):
    """A control law with its gains for one vehicle.

    Parameters
    ----------
    vehicle : Vehicle
    law : {"pd", "lyapunov", "lqr", "geometric", "quaternion"}
        The paper's laws on Euler angles, or the laws on the rotation (geometric on SO(3), quaternion error).
    gains : design.Gains
        By default :func:`omnicopter.design.equivalent_gains` (the paper's LQR design mapped onto all three);
        in M2 :func:`omnicopter.design.m2_gains` (the position loop of the fully-actuated LQR).
    mode : {"m1", "m2"}
        M1: fixed fan angles, the vehicle tilts to move (the paper); M2: the fans tilt and push sideways while
        the attitude is held (``attitude_deg``, level by default), the vehicle tilting only for what exceeds
        ``lateral_accel_max_m_s2`` (by default :data:`omnicopter.design.M2_LATERAL_SHARE` of what the fans
        can hold at zero attitude, :func:`lateral_capacity`).
    integral : bool
        Integral action in the position loop (``gains.pos_ki``, anti-windup on the allocation's saturation).

    :meth:`create` checks its arguments: it raises TypeError for ``gains`` or ``estimator`` of another type or a
    ``law`` or ``mode`` that is not a string (:class:`~omnicopter.errors.UnknownNameError` for an unknown one),
    ValueError for a loop rate that is not a finite number > 0, a non-finite angle or lateral limit, or an
    ``integral`` that is not a bool, and :class:`~omnicopter.errors.InputFileError` for a bad gain override.
    """

    vehicle: Vehicle
    law: str
    gains: design.Gains
    estimator: EstimatorGains
    attitude_hz: float = 250.0
    position_hz: float = 50.0
    mode: str = "m1"
    fan_angle_deg: float = 90.0
    lateral_accel_max_m_s2: float = 0.0
    attitude_deg: tuple[float, float] = (0.0, 0.0)
    integral: bool = False

    @classmethod
    def create(
        cls,
        vehicle: Vehicle | str,
        law: str = "pd",
        gains: design.Gains | None = None,
        estimator: EstimatorGains | None = None,
        attitude_hz: float = 250.0,
        position_hz: float = 50.0,
        mode: str = "m1",
        fan_angle_deg: float = 90.0,
        lateral_accel_max_m_s2: float | None = None,
        attitude_deg=(0.0, 0.0),
        integral: bool = False,
        **overrides,
    ) -> FlightController:
        v = load_vehicle(vehicle)
        # names are checked as strings first: a list or an array is not even hashable (``in`` a dict fails)
        check_name("controller law", law, LAW_CODES, "controller")
        check_name("mode", mode, MODE_CODES)
        _check_types(gains, estimator)
        attitude_hz = args.number("attitude_hz", attitude_hz, above=0.0)
        # the position loop runs every round(attitude_hz / position_hz) attitude ticks: one or more
        position_hz = args.number("position_hz", position_hz, most=attitude_hz, above=0.0)
        fan_angle_deg = args.number("fan_angle_deg", fan_angle_deg)
        if lateral_accel_max_m_s2 is not None:
            lateral_accel_max_m_s2 = args.number("lateral_accel_max_m_s2", lateral_accel_max_m_s2, least=0.0)
        attitude_deg = tuple(args.finite_array("attitude_deg", attitude_deg, (2,)))
        integral = args.flag("integral", integral)
        g = gains or (design.m2_gains(v) if mode == "m2" else design.equivalent_gains(v))
        if overrides:
            checked = checked_gains(overrides)
            if ("pos_kp" in checked or "pos_kd" in checked) and "pos_ki" not in checked:
                # the integral follows the loop it is part of
                checked["pos_ki"] = design.integral_gains(
                    checked.get("pos_kp", g.pos_kp), checked.get("pos_kd", g.pos_kd)
                )
            g = design.with_overrides(g, **checked)
        fc = cls(
            v,
            law,
            g,
            estimator or EstimatorGains(),
            float(attitude_hz),
            float(position_hz),
            mode,
            float(fan_angle_deg),
            0.0,
            (float(attitude_deg[0]), float(attitude_deg[1])),
            bool(integral),
        )
        if mode == "m2":
            if lateral_accel_max_m_s2 is None:
                lateral_accel_max_m_s2 = design.M2_LATERAL_SHARE * float(np.min(lateral_capacity(fc)))
            fc = dataclasses.replace(fc, lateral_accel_max_m_s2=float(lateral_accel_max_m_s2))
        return fc

    _CACHE_TYPE = "oc_flight_cache"
    _CACHE_INIT = "oc_flight_init"

    def _cache_error(self, code: int) -> Exception:
        name = self.vehicle.source_file or self.vehicle.name
        if code == -3:
            return InputFileError(
                name,
                "fan_servos.angle_min_deg",
                "M2 needs the tilt range, widened by what the servo may turn in one of its frames, to stay "
                "1 deg or more from horizontal thrust (0 and 180 deg)",
                f"angle_min_deg > {1 + self.vehicle.servo_rate_max_deg_s * self._frame_every / self.attitude_hz:.2f} "
                "and angle_max_deg below 180 minus as much",
            )
        if code == -2:
            return InputFileError(
                name,
                "fans.reaction_torque",
                "M2 needs the fans' radial thrust to make no torque: fans in the plane of the centre "
                "of mass and no fan reaction torque",
                "false",
            )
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
        f.motor.servo_pwm_min_us, f.motor.servo_pwm_max_us = v.servo_pwm_min_us, v.servo_pwm_max_us
        f.motor.servo_angle_min_rad = math.radians(v.servo_angle_min_deg)
        f.motor.servo_us_per_rad = (v.servo_pwm_max_us - v.servo_pwm_min_us) / math.radians(
            v.servo_angle_max_deg - v.servo_angle_min_deg
        )
        Supervisor().fill(f.sv, v, self.attitude_hz, self.position_hz)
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
        p.nl_k_angle = list(g.nl_k_angle)
        p.nl_k_rate = list(g.nl_k_rate)
        p.nl_accel_max = list(g.nl_accel_max)
        Ixx, Iyy, Izz = v.inertia_kg_m2
        p.inertia_coupling = [(Izz - Iyy) / Ixx, (Ixx - Izz) / Iyy, (Iyy - Ixx) / Izz]
        p.integral = int(self.integral)
        p.pos_ki = list(g.pos_ki)
        p.integral_max_m_s2 = g.integral_max_m_s2
        p.position_dt_s = 1.0 / self.position_hz
        p.alloc.E = design.allocation_effectiveness(v).tolist()
        p.alloc.speed_min_rad_s = list(v.rotor_speed_min_rad_s)
        p.alloc.speed_max_rad_s = list(v.rotor_speed_max_rad_s)
        p.mode = MODE_CODES[self.mode]
        p.fan_angle_rad = math.radians(self.fan_angle_deg)
        p.lateral_accel_max_m_s2 = self.lateral_accel_max_m_s2
        p.attitude_cmd_rad = [math.radians(a) for a in self.attitude_deg]
        # the fans' share filtered with twice the servos' time constant (sampled at the position rate)
        tau, dt_pos = 2.0 * v.servo_time_constant_s, 1.0 / self.position_hz
        p.lateral_filter_gain = dt_pos / (tau + dt_pos)
        t = p.tilt
        t.E = design.tilt_effectiveness(v).tolist()
        t.arm_roll_m, t.arm_pitch_m = design.control_arms(v)
        t.angle_min_rad, t.angle_max_rad = math.radians(v.servo_angle_min_deg), math.radians(v.servo_angle_max_deg)
        t.rate_max_rad_s = math.radians(v.servo_rate_max_deg_s)
        t.dt_s = 1.0 / self.attitude_hz
        t.frame_every = self._frame_every

    @property
    def _frame_every(self) -> int:
        """Attitude ticks per servo frame: the flight step decides the fans' angles once a frame."""
        return max(1, int(round(self.attitude_hz / self.vehicle.servo_frame_hz)))

    # ---- the C flight code's functions, one call each ---------------------------------------------
    def attitude_law(self, euler_des, euler, omega_B) -> np.ndarray:
        """U2, U3, U4 from the attitude law alone (float32 in C).

        Raises
        ------
        ValueError
            An argument that is not 3 finite numbers within float32's range.
        """
        vectors = [
            args.finite_array(name, value, (3,), float32=True).tolist()
            for name, value in (("euler_des", euler_des), ("euler", euler), ("omega_B", omega_B))
        ]
        out = ffi.new("float[3]")
        lib.oc_fc_attitude_law(self.c_fc_params, *vectors, out)
        return np.array(list(out), dtype=np.float32)

    def allocate(self, U) -> Allocation:
        """Rotor speeds for controls U1..U4, with what was achieved and the saturation flags.

        Raises
        ------
        ValueError
            ``U`` not 4 finite numbers within float32's range, or so large that the float32 allocation overflows.
        """
        u = args.finite_array("U", U, (4,), float32=True)
        _ = self.c_cache
        r = ffi.new("oc_alloc_result *")
        alloc = ffi.addressof(self.c_params, "fc", "alloc")
        lib.oc_alloc_solve(alloc, ffi.addressof(self.c_cache, "fc", "alloc"), u.tolist(), r)
        achieved = ffi.new("float[4]")
        lib.oc_alloc_achieved(alloc, r.rotor_speed_rad_s, achieved)
        out = Allocation(
            np.array(list(r.rotor_speed_rad_s), dtype=np.float32),
            np.array(list(achieved), dtype=np.float32),
            int(r.saturation),
        )
        _check_finite_result("U", U, out.rotor_speeds_rad_s, out.U_achieved)
        return out

    def allocate_wrench(self, wrench_B, fan_angles_rad=None) -> TiltAllocation:
        """The M2 allocation of a body wrench ``(fx, fy, fz, tau_x, tau_y, tau_z)`` (N, N m), in C; with the fans'
        present angles ``fan_angles_rad`` the servos' rate limit over one attitude tick applies, without it the
        whole tilt range is open."""
        return _tilt_allocate(self, wrench_B, fan_angles_rad)

    def null_vector(self) -> np.ndarray:
        """Unit null vector n of the normalised effectiveness, from the C cache."""
        return np.array(list(self.c_cache.fc.alloc.n), dtype=np.float32)


@dataclass(frozen=True)
class Supervisor:
    """Settings of the flight code's supervisor (``core/fc/oc_supervisor.h``: arming, landing, the IMU failsafe).

    ``arm_tilt_max_deg``, ``arm_rate_max_rad_s``, ``arm_throttle_max``: arming needs the vehicle level, still and
    the pilot's throttle low. ``gyro_max_deg_s``, ``accel_max_g``: the full scale the APM2 board layer sets on its
    MPU-6000 (2000 deg/s, 8 g; InvenSense PS-MPU-6000A-00 rev. 3.4, sec. 6.1-6.2): a sample at or beyond it is
    implausible. ``stuck_s``: gyro and accelerometer unchanged on every axis this long means a stuck sensor (a
    live MPU-6000's noise, 0.005 deg/s/sqrt(Hz), never repeats six 16-bit samples exactly). ``descent_rate_m_s``:
    the failsafe's. Landed: the vertical speed (low-passed with time constant ``speed_filter_s``: the position
    fix's velocity is noisy) below ``landed_speed_m_s`` for ``landed_s`` while asked to go down: in the failsafe's
    descent, or with the reference ``landed_depth_m`` or more below the vehicle (low-passed too), once the
    reference has been as far above it since arming (airborne).
    """

    arm_tilt_max_deg: float = 10.0
    arm_rate_max_rad_s: float = 0.2
    arm_throttle_max: float = 0.1
    gyro_max_deg_s: float = 2000.0
    accel_max_g: float = 8.0
    stuck_s: float = 0.1
    descent_rate_m_s: float = 0.5
    landed_speed_m_s: float = 0.1
    speed_filter_s: float = 0.25
    landed_depth_m: float = 0.05
    landed_s: float = 0.5

    def fill(self, sv, vehicle: Vehicle, attitude_hz: float, position_hz: float) -> None:
        """The C ``oc_supervisor_params`` for ``vehicle`` at the loop rates (the landing detector runs once per
        position update, when the position fix is new)."""
        sv.arm_tilt_cos_min = math.cos(math.radians(self.arm_tilt_max_deg))
        sv.arm_rate_max_rad_s = self.arm_rate_max_rad_s
        sv.arm_throttle_max = self.arm_throttle_max
        sv.gyro_max_rad_s = math.radians(self.gyro_max_deg_s)
        sv.accel_max_m_s2 = self.accel_max_g * vehicle.gravity_m_s2
        sv.stuck_ticks = max(1, int(round(self.stuck_s * attitude_hz)))
        sv.descent_rate_m_s = self.descent_rate_m_s
        sv.landed_speed_m_s = self.landed_speed_m_s
        dt = 1.0 / position_hz
        sv.speed_filter_gain = dt / (self.speed_filter_s + dt)
        sv.landed_depth_m = self.landed_depth_m
        sv.landed_ticks = max(1, int(round(self.landed_s * position_hz)))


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


#: Where keyword arguments are named in errors (as a file is for its fields).
KEYWORDS = "keyword argument"


def checked_gains(overrides: dict) -> dict:
    """Gain overrides given as keywords, through the same validation as a scenario file's ``[controller]`` table
    (a list of the right length, finite, in range; ``lqr_K`` as 3 x 6 or 18 numbers), so that ``pd_kp=(1.0,)`` or a
    NaN is refused as it would be in a file. Raises :class:`~omnicopter.errors.InputFileError` naming the keyword."""
    from ._schema import check_value
    from .scenario import GAIN_FIELDS, SCENARIO_SCHEMA

    out = {}
    for key, value in overrides.items():
        if key in GAIN_FIELDS:
            raw = np.asarray(value, dtype=object).reshape(-1).tolist() if key == "lqr_K" else value
            if isinstance(raw, np.ndarray) and raw.ndim == 0:  # np.array(1.0): a number, which list() cannot iterate
                raw = raw.item()
            elif isinstance(raw, (tuple, np.ndarray)):
                raw = list(raw)
            if isinstance(raw, list):
                raw = [x.item() if isinstance(x, np.generic) else x for x in raw]
            checked = check_value(raw, SCENARIO_SCHEMA["controller"][key], KEYWORDS, key)
            out[key] = tuple(tuple(checked[6 * i : 6 * i + 6]) for i in range(3)) if key == "lqr_K" else checked
        elif key == "tilt_max_rad":
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < math.pi / 2:
                raise InputFileError(KEYWORDS, key, f"{value!r} is out of range", "> 0 and < pi/2 [rad]")
            out[key] = float(value)
        elif key == "tilt_compensation":
            if not isinstance(value, bool):
                raise InputFileError(KEYWORDS, key, f"expected True or False, got {value!r}", "a bool")
            out[key] = value
        else:
            allowed = ", ".join((*GAIN_FIELDS, "tilt_max_rad", "tilt_compensation"))
            raise InputFileError(KEYWORDS, key, "not a gain", allowed)
    return out


def _check_types(gains, estimator) -> None:
    # a dict (or anything else) would fail later, inside dataclasses, with a message that names neither
    if gains is not None and not isinstance(gains, design.Gains):
        raise TypeError(f"gains must be an omnicopter.design.Gains or None, got {type(gains).__name__}")
    if estimator is not None and not isinstance(estimator, EstimatorGains):
        raise TypeError(
            f"estimator must be an omnicopter.controllers.EstimatorGains or None, got {type(estimator).__name__}"
        )


def _overflow(name: str, value) -> ValueError:
    return ValueError(
        f"{name} = {value!r} overflows the float32 allocation (its rotor speeds would be NaN); demands well within "
        "float32's range (e.g. |x| <= 1e30) are allocated, saturated where beyond the actuators"
    )


def _check_finite_result(name: str, value, *results) -> None:
    """Refuse an input the float32 allocation overflowed on (its speeds or achieved wrench not finite): a finite
    number within float32's range can still overflow in the allocation's own arithmetic (a torque over a short
    arm), and NaN rotor speeds must not come back as an answer."""
    if not all(np.all(np.isfinite(r)) for r in results):
        raise _overflow(name, value)


def _wrench(wrench_B) -> np.ndarray:
    try:
        w = np.asarray(wrench_B, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        w = np.array([])
    # the allocation is float32: a larger number is infinity there, and its rotor speeds NaN
    if w.shape != (6,) or not np.all(np.isfinite(w) & (np.abs(w) <= args.FLOAT32_MAX)):
        raise ValueError(
            "wrench_B must be 6 finite numbers (fx, fy, fz, tau_x, tau_y, tau_z) with |x| <= "
            f"{args.FLOAT32_MAX:.4g} (float32), got {wrench_B!r}"
        )
    return w


def _fan_angles(fan_angles_rad) -> np.ndarray:
    """The fans' present angles: 3 numbers in [0, pi] rad (a fan tilts from horizontal one way to the other; its
    servo keeps it within the tilt range). Text, a complex number or an angle of many turns (1e308, which float32
    cannot hold and whose sine is noise) is refused here, naming the argument, not later as the wrench's overflow."""
    try:
        a = np.asarray(fan_angles_rad, dtype=float).reshape(-1)
    except (TypeError, ValueError, OverflowError):
        a = np.array([np.nan])
    if a.shape != (3,) or not np.all((a >= 0.0) & (a <= math.pi)):  # NaN is in no range
        raise ValueError(
            f"fan_angles_rad must be 3 finite angles in [0, pi] rad or None, got {args.short(fan_angles_rad)}"
        )
    return a


def _tilt_allocate(fc: FlightController, wrench_B, fan_angles_rad) -> TiltAllocation:
    w = _wrench(wrench_B)
    cache = fc.c_cache
    tilt, alloc = ffi.addressof(fc.c_params, "fc", "tilt"), ffi.addressof(fc.c_params, "fc", "alloc")
    st = ffi.new("oc_tilt_state *")
    if fan_angles_rad is None:
        lib.oc_tilt_state_set(st, ffi.NULL)
    else:
        lib.oc_tilt_state_set(st, _fan_angles(fan_angles_rad).tolist())
    r = ffi.new("oc_tilt_result *")
    lib.oc_tilt_solve_wrench(
        tilt,
        ffi.addressof(cache, "fc", "tilt"),
        alloc,
        ffi.addressof(cache, "fc", "alloc"),
        st,
        w.tolist(),
        r,
    )
    achieved = ffi.new("float[6]")
    lib.oc_tilt_achieved(tilt, r.rotor_speed_rad_s, r.fan_angle_rad, achieved)
    out = TiltAllocation(
        np.array(list(r.rotor_speed_rad_s), dtype=np.float32),
        np.array(list(r.fan_angle_rad), dtype=np.float32),
        np.array(list(achieved), dtype=np.float32),
        float(r.lateral_scale),
        int(r.saturation),
    )
    _check_finite_result(
        "wrench_B" if fan_angles_rad is None else "wrench_B (with these fan_angles_rad)",
        wrench_B,
        out.rotor_speeds_rad_s,
        out.fan_angles_rad,
        out.wrench_achieved,
    )
    return out


@functools.lru_cache(maxsize=8)
def _allocation_controller(vehicle: Vehicle) -> FlightController:
    """The flight controller whose allocation :func:`allocate` calls, per vehicle (its design and C cache are
    built once: a few milliseconds, against a microsecond per allocation)."""
    return FlightController.create(vehicle, mode="m2", lateral_accel_max_m_s2=0.0)


def allocate(vehicle: Vehicle | str, wrench_B, mode: str = "m2", fan_angles_rad=None):
    """Allocate a body wrench ``(fx, fy, fz, tau_x, tau_y, tau_z)`` (N, N m) to the vehicle's actuators, in C.

    Parameters
    ----------
    vehicle : name, path or Vehicle
    wrench_B : array of 6
    mode : {"m2", "m1"}
        ``"m2"``: two central rotor speeds, three fan speeds and three fan angles
        (core/fc/oc_tilt_allocation.h); ``"m1"``: the paper's allocation, fans fixed vertical (the lateral
        force cannot be made and is ignored; U1 = -fz, U2 = tau_x / l_roll, U3 = tau_y / l_pitch, U4 = tau_z).
    fan_angles_rad : array of 3, optional
        M2: the fans' angles now (in [0, pi] rad), for the servos' rate limit over one attitude tick; None: no rate
        limit.

    Returns
    -------
    TiltAllocation
        ``rotor_speeds_rad_s`` (5), ``fan_angles_rad`` (3), ``wrench_achieved`` (6), ``lateral_scale``,
        ``saturation`` flags and ``saturated``.

    Raises
    ------
    ValueError
        ``wrench_B`` not 6 finite numbers within float32's range (the allocation's number type), or so large that
        the allocation overflows (NaN rotor speeds are never returned); ``fan_angles_rad`` not 3 angles in
        [0, pi] rad.
    UnknownNameError
        An unknown ``mode``.
    TypeError
        A ``mode`` that is not a string.
    """
    check_name("mode", mode, MODE_CODES)
    fc = _allocation_controller(load_vehicle(vehicle))
    if mode == "m2":
        return _tilt_allocate(fc, wrench_B, fan_angles_rad)
    w = _wrench(wrench_B)
    arm_roll, arm_pitch = design.control_arms(fc.vehicle)
    controls = np.array([-w[2], w[3] / arm_roll, w[4] / arm_pitch, w[5]])
    if not np.all(np.abs(controls) <= args.FLOAT32_MAX):  # a torque over a short arm can pass float32's range
        raise _overflow("wrench_B", wrench_B)
    try:
        m1 = fc.allocate(controls)
    except ValueError as exc:  # named as the caller gave it
        raise _overflow("wrench_B", wrench_B) from exc
    angles = np.full(3, math.pi / 2, dtype=np.float32)
    achieved = ffi.new("float[6]")
    lib.oc_tilt_achieved(
        ffi.addressof(fc.c_params, "fc", "tilt"), m1.rotor_speeds_rad_s.tolist(), angles.tolist(), achieved
    )
    lateral = 0.0 if np.hypot(w[0], w[1]) > 0 else 1.0
    return TiltAllocation(
        m1.rotor_speeds_rad_s,
        angles,
        np.array(list(achieved), dtype=np.float32),
        lateral,
        m1.saturation | (SAT_LATERAL if lateral < 1 else 0),
    )


def lateral_capacity(controller: FlightController, directions: int = 72) -> np.ndarray:
    """The largest lateral acceleration (m/s^2) the fans can hold at zero attitude in hover, per direction
    (``directions`` evenly spaced from body x towards body y), from the C allocation with no rate limit: the
    achieved lateral force for a demand far beyond it, over the mass."""
    directions = args.integer("directions", directions, 1, None)
    v = controller.vehicle
    weight = v.mass_kg * v.gravity_m_s2
    big = 10.0 * weight
    out = np.empty(directions)
    for k, ang in enumerate(np.linspace(0.0, 2 * math.pi, directions, endpoint=False)):
        r = _tilt_allocate(controller, [big * math.cos(ang), big * math.sin(ang), -weight, 0.0, 0.0, 0.0], None)
        out[k] = r.lateral_scale * big / v.mass_kg
    return out


@dataclass(frozen=True)
class TiltAllocation:
    """Result of an M2 allocation: ``rotor_speeds_rad_s`` (5), ``fan_angles_rad`` (3), ``wrench_achieved`` (6,
    body f and tau of those commands), ``lateral_scale`` (the share of the lateral demand given) and the
    ``saturation`` flags (:data:`SAT_THRUST`, :data:`SAT_ATTITUDE`, :data:`SAT_CLIPPED`, :data:`SAT_LATERAL`)."""

    rotor_speeds_rad_s: np.ndarray
    fan_angles_rad: np.ndarray
    wrench_achieved: np.ndarray
    lateral_scale: float
    saturation: int

    @property
    def saturated(self) -> bool:
        return self.saturation != 0


@dataclass(frozen=True)
class Allocation:
    """Result of one allocation: ``rotor_speeds_rad_s`` (5), ``U_achieved`` (4), ``saturation`` flags
    (``SAT_THRUST``: U1 was changed, ``SAT_ATTITUDE``: U2..U4 were scaled, ``SAT_CLIPPED``: speeds clipped)."""

    rotor_speeds_rad_s: np.ndarray
    U_achieved: np.ndarray
    saturation: int
