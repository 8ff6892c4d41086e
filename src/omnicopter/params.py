"""Vehicle parameters: validated, frozen, documented, loaded from TOML files.

A vehicle file has the sections below; every number is in the unit its name ends with. Built-in vehicles
live in ``omnicopter/vehicles/*.toml`` and carry a ``[sources]`` table saying where each number comes
from. :func:`load_vehicle` accepts a built-in name or a path (a path has a ``/`` or a ``.toml`` suffix).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from ._cstructs import CoreStructs
from ._schema import DESCRIPTION_DOC, DESCRIPTION_PATTERN, NAME_DOC, NAME_PATTERN, Field, key_text, load_named, validate
from .errors import InputFileError

F = Field
_SPIN = (-1, 1)
#: Lower bounds of the body's size, far below any vehicle that carries five motors yet far above what makes the
#: design's Riccati equation and the plant's accelerations overflow (1e-300 did): a principal moment of inertia
#: of 1e-6 kg m^2 is a 10 g mass 1 cm from its axis (the lightest flying multirotors, ~20 g and 5 cm across, have
#: ~1e-5); an arm of 1 cm is about the radius of the smallest ducted fan, which cannot sit nearer the axis.
INERTIA_MIN_KG_M2 = 1e-6
ARM_LENGTH_MIN_M = 0.01

#: The vehicle file schema: section -> field -> :class:`Field`. Attribute names on :class:`Vehicle`
#: are the field names, prefixed for the rotor, servo and gear sections (see ``_ATTR_PREFIX``).
VEHICLE_SCHEMA: dict[str, dict[str, Field]] = {
    "": {
        "name": F("str", doc="short identifier", pattern=NAME_PATTERN, pattern_doc=NAME_DOC),
        "description": F(
            "str",
            doc="one line on what vehicle this is",
            default="",
            pattern=DESCRIPTION_PATTERN,
            pattern_doc=DESCRIPTION_DOC,
        ),
    },
    "body": {
        "mass_kg": F("float", "kg", "total take-off mass", min=0.0, min_open=True, max=1000.0),
        "inertia_kg_m2": F(
            "float[3]", "kg m^2", "principal moments of inertia Ixx, Iyy, Izz", min=INERTIA_MIN_KG_M2, max=1000.0
        ),
        "gravity_m_s2": F("float", "m/s^2", "gravitational acceleration", min=0.0, max=100.0, default=9.81),
    },
    "geometry": {
        "arm_length_m": F(
            "float", "m", "distance from the body z axis to each fan's thrust line", min=ARM_LENGTH_MIN_M, max=10.0
        ),
        "fan_azimuth_deg": F(
            "float[3]", "deg", "azimuth of fans 3, 4, 5 from body x towards body y", min=-360.0, max=360.0
        ),
    },
    "central_rotors": {
        "thrust_coefficient_n_s2": F(
            "float", "N/(rad/s)^2", "kF1: thrust per squared speed", min=0.0, min_open=True, max=1.0
        ),
        "moment_coefficient_nm_s2": F(
            "float", "N m/(rad/s)^2", "kM: reaction torque per squared speed", min=0.0, max=1.0
        ),
        "rotor_inertia_kg_m2": F("float", "kg m^2", "Jp: spin-axis inertia of one rotor", min=0.0, max=1.0),
        "speed_min_rad_s": F("float", "rad/s", "lowest commanded speed", min=0.0, max=1e5),
        "speed_max_rad_s": F("float", "rad/s", "highest speed", min=0.0, min_open=True, max=1e5),
        "time_constant_s": F("float", "s", "first-order lag of rotor speed", min=0.0, min_open=True, max=10.0),
        "spin": F("int[2]", "", "+1: spins about its thrust axis (up), -1: about the opposite axis", choices=_SPIN),
    },
    "fans": {
        "thrust_coefficient_n_s2": F(
            "float", "N/(rad/s)^2", "kF2: thrust per squared speed", min=0.0, min_open=True, max=1.0
        ),
        "moment_coefficient_nm_s2": F("float", "N m/(rad/s)^2", "reaction torque per squared speed", min=0.0, max=1.0),
        "reaction_torque": F(
            "bool", "", "apply the fans' reaction torques (the paper's eq. (2) does not)", default=False
        ),
        "rotor_inertia_kg_m2": F("float", "kg m^2", "spin-axis inertia of one fan rotor", min=0.0, max=1.0),
        "speed_min_rad_s": F("float", "rad/s", "lowest commanded speed", min=0.0, max=1e5),
        "speed_max_rad_s": F("float", "rad/s", "highest speed", min=0.0, min_open=True, max=1e5),
        "time_constant_s": F("float", "s", "first-order lag of fan speed", min=0.0, min_open=True, max=10.0),
        "spin": F("int[3]", "", "+1: spins about its thrust axis, -1: about the opposite axis", choices=_SPIN),
    },
    "fan_servos": {
        "time_constant_s": F("float", "s", "first-order lag of tilt angle", min=0.0, min_open=True, max=10.0),
        "rate_max_deg_s": F("float", "deg/s", "tilt-rate limit", min=0.0, min_open=True, max=1e5),
        "angle_min_deg": F("float", "deg", "lowest tilt (0: thrust towards the centre)", min=0.0, max=180.0),
        "angle_max_deg": F("float", "deg", "highest tilt (90: thrust straight up)", min=0.0, max=180.0),
        "pwm_min_us": F("float", "us", "servo pulse width at angle_min_deg", min=500.0, max=2500.0, default=1000.0),
        "pwm_max_us": F("float", "us", "servo pulse width at angle_max_deg", min=500.0, max=2500.0, default=2000.0),
        "frame_hz": F(
            "float",
            "Hz",
            "pulses a second the servo reads (its angle command's update rate)",
            min=1.0,
            max=1e4,
            default=50.0,
        ),
    },
    "landing_gear": {
        "stiffness_n_m": F("float", "N/m", "normal stiffness", min=0.0, min_open=True, max=1e7),
        "damping_n_s_m": F("float", "N s/m", "normal damping", min=0.0, max=1e6),
        "friction_coefficient": F("float", "", "Coulomb friction coefficient", min=0.0, max=10.0),
        "tilt_stiffness_nm_rad": F("float", "N m/rad", "levelling stiffness of the legs", min=0.0, max=1e5),
        "tilt_damping_nm_s_rad": F("float", "N m s/rad", "rotational damping in contact", min=0.0, max=1e4),
    },
    "esc": {
        "pwm_min_us": F("float", "us", "pulse width for zero throttle", min=500.0, max=2500.0),
        "pwm_max_us": F("float", "us", "pulse width for full throttle", min=500.0, max=2500.0),
        "central_speed_per_volt_rad_s_v": F(
            "float", "rad/s/V", "central rotors: speed at full throttle per volt", min=0.0, min_open=True, max=1e4
        ),
        "fan_speed_per_volt_rad_s_v": F(
            "float", "rad/s/V", "fans: speed at full throttle per volt", min=0.0, min_open=True, max=1e4
        ),
    },
    "battery": {
        "cells": F("int", "", "cells in series", min=1, max=14),
        "cell_full_v": F("float", "V", "open-circuit voltage of a full cell", min=1.0, max=5.0),
        "cell_empty_v": F("float", "V", "open-circuit voltage of an empty cell", min=1.0, max=5.0),
        "capacity_mah": F("float", "mAh", "capacity of the pack(s) feeding the motors", min=1.0, max=1e6),
        "internal_resistance_ohm": F("float", "ohm", "pack internal resistance", min=0.0, max=10.0),
        "drive_efficiency": F("float", "", "rotor shaft power / battery power", min=0.05, max=1.0),
    },
    "imu": {
        "gyro_noise_density_rad_s_rthz": F("float", "rad/s/sqrt(Hz)", "gyro white noise density", min=0.0, max=1.0),
        "gyro_bias_rad_s": F("float[3]", "rad/s", "gyro bias left after calibration", min=-1.0, max=1.0),
        "gyro_bias_walk_rad_s_rts": F("float", "rad/s/sqrt(s)", "gyro bias random walk", min=0.0, max=1.0),
        "accel_noise_density_m_s2_rthz": F(
            "float", "m/s^2/sqrt(Hz)", "accelerometer white noise density", min=0.0, max=10.0
        ),
        "accel_bias_m_s2": F("float[3]", "m/s^2", "accelerometer bias left after calibration", min=-5.0, max=5.0),
        "accel_bias_walk_m_s2_rts": F("float", "m/s^2/sqrt(s)", "accelerometer bias random walk", min=0.0, max=1.0),
        "heading_noise_rad": F("float", "rad", "magnetometer heading noise per sample", min=0.0, max=1.0),
    },
    "aerodynamics": {
        "air_density_kg_m3": F(
            "float", "kg/m^3", "air density (ISA sea level: 1.225)", min=0.0, min_open=True, max=10.0, default=1.225
        ),
        "drag_area_m2": F(
            "float[3]",
            "m^2",
            "body drag: drag coefficient x reference area along body x, y, z (force -|v| rho CdA v / 2 per axis)",
            min=0.0,
            max=100.0,
            default=(0.0, 0.0, 0.0),
        ),
        "central_rotor_drag_kg": F(
            "float",
            "N/((m/s)(rad/s))",
            "rotor drag (H-force) of each central rotor per m/s of airspeed in its disc per rad/s of its speed",
            min=0.0,
            max=1.0,
            default=0.0,
        ),
        "fan_rotor_drag_kg": F(
            "float",
            "N/((m/s)(rad/s))",
            "the same for each fan, in its tilted disc",
            min=0.0,
            max=1.0,
            default=0.0,
        ),
    },
}

_ATTR_PREFIX = {
    "": "",
    "body": "",
    "geometry": "",
    "central_rotors": "central_",
    "fans": "fan_",
    "fan_servos": "servo_",
    "landing_gear": "gear_",
    "esc": "esc_",
    "battery": "battery_",
    "imu": "imu_",
    "aerodynamics": "aero_",
}
_BUILTIN_DIR = "vehicles"


def _attr(section: str, key: str) -> str:
    prefix = _ATTR_PREFIX[section]
    if section == "fans" and key.startswith("fan_"):
        return key
    return prefix + key


@dataclass(frozen=True)
class Vehicle(CoreStructs):
    """A validated Omnicopter parameter set (SI units; angles in the file in degrees, here in radians
    where the name ends in ``_rad``).

    Build one with :func:`load_vehicle`; derive variants with :meth:`replace`, which validates again.
    Attribute names follow the file: ``mass_kg``, ``inertia_kg_m2``, ``central_thrust_coefficient_n_s2``,
    ``fan_speed_max_rad_s``, ``servo_rate_max_deg_s``, ``gear_stiffness_n_m`` and so on.
    """

    name: str
    description: str
    mass_kg: float
    inertia_kg_m2: tuple[float, float, float]
    gravity_m_s2: float
    arm_length_m: float
    fan_azimuth_deg: tuple[float, float, float]
    central_thrust_coefficient_n_s2: float
    central_moment_coefficient_nm_s2: float
    central_rotor_inertia_kg_m2: float
    central_speed_min_rad_s: float
    central_speed_max_rad_s: float
    central_time_constant_s: float
    central_spin: tuple[int, int]
    fan_thrust_coefficient_n_s2: float
    fan_moment_coefficient_nm_s2: float
    fan_reaction_torque: bool
    fan_rotor_inertia_kg_m2: float
    fan_speed_min_rad_s: float
    fan_speed_max_rad_s: float
    fan_time_constant_s: float
    fan_spin: tuple[int, int, int]
    servo_time_constant_s: float
    servo_rate_max_deg_s: float
    servo_angle_min_deg: float
    servo_angle_max_deg: float
    servo_pwm_min_us: float
    servo_pwm_max_us: float
    servo_frame_hz: float
    gear_stiffness_n_m: float
    gear_damping_n_s_m: float
    gear_friction_coefficient: float
    gear_tilt_stiffness_nm_rad: float
    gear_tilt_damping_nm_s_rad: float
    esc_pwm_min_us: float
    esc_pwm_max_us: float
    esc_central_speed_per_volt_rad_s_v: float
    esc_fan_speed_per_volt_rad_s_v: float
    battery_cells: int
    battery_cell_full_v: float
    battery_cell_empty_v: float
    battery_capacity_mah: float
    battery_internal_resistance_ohm: float
    battery_drive_efficiency: float
    imu_gyro_noise_density_rad_s_rthz: float
    imu_gyro_bias_rad_s: tuple[float, float, float]
    imu_gyro_bias_walk_rad_s_rts: float
    imu_accel_noise_density_m_s2_rthz: float
    imu_accel_bias_m_s2: tuple[float, float, float]
    imu_accel_bias_walk_m_s2_rts: float
    imu_heading_noise_rad: float
    aero_air_density_kg_m3: float
    aero_drag_area_m2: tuple[float, float, float]
    aero_central_rotor_drag_kg: float
    aero_fan_rotor_drag_kg: float
    sources: dict[str, str] = field(default_factory=dict, compare=False, repr=False)
    source_file: str = field(default="", compare=False, repr=False)

    # ---- derived quantities -------------------------------------------------------------------
    @property
    def rotor_speed_min_rad_s(self) -> tuple[float, ...]:
        """Lower speed limits of rotors 1..5 (paper numbering)."""
        return (self.central_speed_min_rad_s,) * 2 + (self.fan_speed_min_rad_s,) * 3

    @property
    def rotor_speed_max_rad_s(self) -> tuple[float, ...]:
        """Upper speed limits of rotors 1..5 (paper numbering)."""
        return (self.central_speed_max_rad_s,) * 2 + (self.fan_speed_max_rad_s,) * 3

    @property
    def speed_per_volt_rad_s_v(self) -> tuple[float, ...]:
        """ESC speed constants of rotors 1..5."""
        return (self.esc_central_speed_per_volt_rad_s_v,) * 2 + (self.esc_fan_speed_per_volt_rad_s_v,) * 3

    @property
    def battery_empty_v(self) -> float:
        return self.battery_cells * self.battery_cell_empty_v

    @property
    def weight_n(self) -> float:
        return self.mass_kg * self.gravity_m_s2

    _CACHE_TYPE = "oc_vehicle_cache"
    _CACHE_INIT = "oc_vehicle_cache_init"

    def _cache_error(self, code: int) -> Exception:  # unreachable after validation
        return InputFileError(
            self.source_file or self.name, "body", "mass, inertia and time constants must be positive"
        )

    def _build_c_params(self, ffi):
        p = ffi.new("oc_vehicle_params *")
        p.mass_kg = self.mass_kg
        p.inertia_kg_m2 = list(self.inertia_kg_m2)
        p.gravity_m_s2 = self.gravity_m_s2
        p.arm_length_m = self.arm_length_m
        p.fan_azimuth_rad = [math.radians(a) for a in self.fan_azimuth_deg]
        p.thrust_coeff_n_s2 = [self.central_thrust_coefficient_n_s2] * 2 + [self.fan_thrust_coefficient_n_s2] * 3
        p.moment_coeff_nm_s2 = [self.central_moment_coefficient_nm_s2] * 2 + [self.fan_moment_coefficient_nm_s2] * 3
        p.rotor_inertia_kg_m2 = [self.central_rotor_inertia_kg_m2] * 2 + [self.fan_rotor_inertia_kg_m2] * 3
        p.rotor_spin = [float(s) for s in self.central_spin + self.fan_spin]
        p.fan_reaction_torque = int(self.fan_reaction_torque)
        p.rotor_speed_min_rad_s = list(self.rotor_speed_min_rad_s)
        p.rotor_speed_max_rad_s = list(self.rotor_speed_max_rad_s)
        p.motor_time_constant_s = [self.central_time_constant_s] * 2 + [self.fan_time_constant_s] * 3
        p.servo_time_constant_s = self.servo_time_constant_s
        p.servo_rate_max_rad_s = math.radians(self.servo_rate_max_deg_s)
        p.fan_angle_min_rad = math.radians(self.servo_angle_min_deg)
        p.fan_angle_max_rad = math.radians(self.servo_angle_max_deg)
        p.servo_pwm_min_us = self.servo_pwm_min_us
        p.servo_pwm_max_us = self.servo_pwm_max_us
        p.gear_stiffness_n_m = self.gear_stiffness_n_m
        p.gear_damping_n_s_m = self.gear_damping_n_s_m
        p.gear_friction_coeff = self.gear_friction_coefficient
        p.gear_tilt_stiffness_nm_rad = self.gear_tilt_stiffness_nm_rad
        p.gear_tilt_damping_nm_s_rad = self.gear_tilt_damping_nm_s_rad
        p.esc_speed_per_volt_rad_s_v = list(self.speed_per_volt_rad_s_v)
        p.esc_pwm_min_us = self.esc_pwm_min_us
        p.esc_pwm_max_us = self.esc_pwm_max_us
        p.battery_cells = self.battery_cells
        p.battery_cell_full_v = self.battery_cell_full_v
        p.battery_cell_empty_v = self.battery_cell_empty_v
        p.battery_capacity_c = self.battery_capacity_mah * 3.6
        p.battery_resistance_ohm = self.battery_internal_resistance_ohm
        p.drive_efficiency = self.battery_drive_efficiency
        p.imu_gyro_noise_rad_s_rthz = self.imu_gyro_noise_density_rad_s_rthz
        p.imu_gyro_bias_rad_s = list(self.imu_gyro_bias_rad_s)
        p.imu_gyro_bias_walk_rad_s_rts = self.imu_gyro_bias_walk_rad_s_rts
        p.imu_accel_noise_m_s2_rthz = self.imu_accel_noise_density_m_s2_rthz
        p.imu_accel_bias_m_s2 = list(self.imu_accel_bias_m_s2)
        p.imu_accel_bias_walk_m_s2_rts = self.imu_accel_bias_walk_m_s2_rts
        p.imu_heading_noise_rad = self.imu_heading_noise_rad
        p.air_density_kg_m3 = self.aero_air_density_kg_m3
        p.drag_area_m2 = list(self.aero_drag_area_m2)
        p.rotor_drag_kg = [self.aero_central_rotor_drag_kg] * 2 + [self.aero_fan_rotor_drag_kg] * 3
        return p

    @property
    def has_drag(self) -> bool:
        """Whether any aerodynamic drag coefficient is non-zero (wind acts through them)."""
        return any(self.aero_drag_area_m2) or self.aero_central_rotor_drag_kg > 0 or self.aero_fan_rotor_drag_kg > 0

    def replace(self, **changes: Any) -> Vehicle:
        """A copy with some attributes changed, validated like a file (errors name ``<replace>``)."""
        data = self.to_dict()
        for attr, value in changes.items():
            section, key = _ATTR_TO_FIELD.get(attr, (None, None))
            if section is None:
                raise InputFileError("<replace>", attr, "unknown vehicle attribute", ", ".join(sorted(_ATTR_TO_FIELD)))
            target = data if section == "" else data.setdefault(section, {})
            target[key] = list(value) if isinstance(value, tuple) else value
        return _from_dict(data, "<replace>", self.sources)

    def to_dict(self) -> dict:
        """The vehicle as the TOML document that would load it."""
        out: dict[str, Any] = {}
        for section, fields in VEHICLE_SCHEMA.items():
            target = out if section == "" else out.setdefault(section, {})
            for key in fields:
                value = getattr(self, _attr(section, key))
                target[key] = list(value) if isinstance(value, tuple) else value
        return out


_ATTR_TO_FIELD = {_attr(s, k): (s, k) for s, fs in VEHICLE_SCHEMA.items() for k in fs}


def _check_physics(v: dict, file: str) -> None:
    ixx, iyy, izz = v["body"]["inertia_kg_m2"]
    for a, b, c, name in (
        (ixx, iyy, izz, "Ixx + Iyy >= Izz"),
        (iyy, izz, ixx, "Iyy + Izz >= Ixx"),
        (izz, ixx, iyy, "Izz + Ixx >= Iyy"),
    ):
        if a + b < c:
            raise InputFileError(
                file,
                "body.inertia_kg_m2",
                f"[{ixx:g}, {iyy:g}, {izz:g}] breaks the triangle inequality {name}",
                "principal moments with each no larger than the sum of the other two",
            )
    for section in ("central_rotors", "fans"):
        lo, hi = v[section]["speed_min_rad_s"], v[section]["speed_max_rad_s"]
        if not lo < hi:
            raise InputFileError(
                file, f"{section}.speed_min_rad_s", f"{lo:g} is not below speed_max_rad_s = {hi:g}", f"< {hi:g} [rad/s]"
            )
    for section, lo_key, hi_key, unit in (
        ("esc", "pwm_min_us", "pwm_max_us", "us"),
        ("battery", "cell_empty_v", "cell_full_v", "V"),
    ):
        lo, hi = v[section][lo_key], v[section][hi_key]
        if not lo < hi:
            raise InputFileError(
                file, f"{section}.{lo_key}", f"{lo:g} is not below {hi_key} = {hi:g}", f"< {hi:g} [{unit}]"
            )
    lo, hi = v["fan_servos"]["angle_min_deg"], v["fan_servos"]["angle_max_deg"]
    if not lo < hi:
        raise InputFileError(
            file, "fan_servos.angle_min_deg", f"{lo:g} is not below angle_max_deg = {hi:g}", f"< {hi:g} [deg]"
        )
    _check_flyable(v, file)


#: A vehicle must lift this many times its weight with every rotor at full speed and the fans vertical (room for
#: the attitude loop's differential thrust and for manoeuvres; the prototype has 2.4).
HOVER_MARGIN = 1.2
#: Fans closer than this in azimuth (deg) cannot give independent roll and pitch torques.
FAN_SEPARATION_MIN_DEG = 10.0


def _check_flyable(v: dict, file: str) -> None:
    """Refuse what validates field by field but cannot fly: no gravity to hover against, too little thrust,
    fans that do not span the plane, no yaw authority."""
    g = v["body"]["gravity_m_s2"]
    if not g > 0:
        raise InputFileError(
            file, "body.gravity_m_s2", f"{g:g}: the vehicle has nothing to hover against", "> 0 [m/s^2]"
        )
    weight = v["body"]["mass_kg"] * g
    c, f = v["central_rotors"], v["fans"]
    thrust = (
        2 * c["thrust_coefficient_n_s2"] * c["speed_max_rad_s"] ** 2
        + 3 * f["thrust_coefficient_n_s2"] * f["speed_max_rad_s"] ** 2
    )
    if thrust < HOVER_MARGIN * weight:
        raise InputFileError(
            file,
            "central_rotors.speed_max_rad_s",
            f"all rotors at full speed lift {thrust:.3g} N against a weight of {weight:.3g} N "
            f"(thrust to weight {thrust / weight:.2f})",
            f"thrust to weight >= {HOVER_MARGIN} (raise speed_max_rad_s or thrust_coefficient_n_s2, or lower mass_kg)",
        )
    least = (
        2 * c["thrust_coefficient_n_s2"] * c["speed_min_rad_s"] ** 2
        + 3 * f["thrust_coefficient_n_s2"] * f["speed_min_rad_s"] ** 2
    )
    if least >= weight:
        raise InputFileError(
            file,
            "central_rotors.speed_min_rad_s",
            f"every rotor at its lowest speed lifts {least:.3g} N, not less than the weight of {weight:.3g} N: "
            "the vehicle cannot descend",
            "minimum speeds whose thrust is below the weight",
        )
    az = [a % 360.0 for a in v["geometry"]["fan_azimuth_deg"]]
    for i in range(3):
        for j in range(i + 1, 3):
            gap = abs(az[i] - az[j]) % 360.0
            gap = min(gap, 360.0 - gap)
            if gap < FAN_SEPARATION_MIN_DEG:
                raise InputFileError(
                    file,
                    "geometry.fan_azimuth_deg",
                    f"fans {i + 3} and {j + 3} are {gap:g} deg apart: they cannot give independent roll and pitch",
                    f"azimuths at least {FAN_SEPARATION_MIN_DEG:g} deg apart",
                )
    if c["moment_coefficient_nm_s2"] == 0 and not (f["reaction_torque"] and f["moment_coefficient_nm_s2"] > 0):
        raise InputFileError(
            file,
            "central_rotors.moment_coefficient_nm_s2",
            "0: no rotor makes a yaw torque (the fans' reaction torques are off or zero), yaw is uncontrollable",
            "> 0 [N m/(rad/s)^2]",
        )


#: Perturbation names (omnicopter.batch.PERTURBABLE) of the principal moments, in the order of ``inertia_kg_m2``.
_INERTIA_FACTORS = ("inertia_xx", "inertia_yy", "inertia_zz")


def _factor_range(dist: str, width: float | None, truncate_sigma: float) -> tuple[float, float]:
    w = 0.0 if width is None else float(width)
    reach = truncate_sigma * w if dist == "normal" else w
    return 1.0 - reach, 1.0 + reach


def _floor4(x: float) -> float:
    """``x`` rounded down to 4 significant digits (a bound that is shown must itself pass)."""
    if x <= 0.0:
        return 0.0
    step = 10.0 ** (math.floor(math.log10(x)) - 3)
    return math.floor(x / step) * step


def check_perturbation(
    vehicle: Vehicle, spec: dict[str, tuple[str, float | None]], file: str, truncate_sigma: float = 4.0
) -> None:
    """Refuse a Monte Carlo perturbation (``{name: (distribution, width)}``, :class:`omnicopter.batch.Perturbation`)
    whose range lets a run's vehicle be one that cannot exist: a factor reaching zero or below (a normal factor
    reaches ``1 - truncate_sigma * std``, a uniform one ``1 - half_range``), or principal moments of inertia
    breaking the triangle inequality of a rigid body (Izz <= Ixx + Iyy and its permutations) at a corner of the
    ranges. A vehicle that is merely weak (too little thrust in some runs) is a result, not an error: it is flown.

    The error names the field (``inertia_zz.half_range``) and the largest width the others allow."""
    keys = {"normal": "std", "uniform": "half_range"}
    for name, (dist, width) in spec.items():
        if dist not in keys or not width:
            continue
        lo, _ = _factor_range(dist, width, truncate_sigma)
        if lo <= 0.0:
            bound = 1.0 / truncate_sigma if dist == "normal" else 1.0
            raise InputFileError(
                file,
                f"{name}.{keys[dist]}",
                f"{width:g} lets the factor reach {lo:g}: a run would fly a non-positive {name.replace('_', ' ')}",
                f"< {bound:g}" + (f": normal draws are cut at {truncate_sigma:g} std" if dist == "normal" else ""),
            )
    moments = vehicle.inertia_kg_m2
    given = [spec.get(n, ("uniform", 0.0)) for n in _INERTIA_FACTORS]
    ranges = [_factor_range(dist, width, truncate_sigma) for dist, width in given]
    labels = ("Ixx", "Iyy", "Izz")

    def deficit(c: int, rng: list[tuple[float, float]]) -> tuple[float, float]:
        a, b = (i for i in range(3) if i != c)
        return moments[a] * rng[a][0] + moments[b] * rng[b][0], moments[c] * rng[c][1]

    def reach_max(k: int) -> float:
        """The largest reach (factor - 1) of moment k's range with the other two as given."""
        out = []
        for c in range(3):
            a, b = (i for i in range(3) if i != c)
            if c == k:
                out.append((moments[a] * ranges[a][0] + moments[b] * ranges[b][0]) / moments[k] - 1.0)
            else:
                other = b if k == a else a
                out.append(1.0 - (moments[c] * ranges[c][1] - moments[other] * ranges[other][0]) / moments[k])
        return min(out)

    for c in (2, 0, 1):  # Izz <= Ixx + Iyy first: the one a flat vehicle is nearest to
        least, most = deficit(c, ranges)
        if least >= most:
            continue
        perturbed = [k for k in range(3) if given[k][1]]
        over = [k for k in perturbed if ranges[k][1] - 1.0 > reach_max(k)] or perturbed
        k = max(over, key=lambda i: (ranges[i][1] - 1.0) * moments[i])
        dist, width = given[k]
        bound = max(reach_max(k), 0.0) / (truncate_sigma if dist == "normal" else 1.0)
        a, b = (i for i in range(3) if i != c)
        raise InputFileError(
            file,
            f"{_INERTIA_FACTORS[k]}.{keys[dist]}",
            f"{width:g} lets a run's {labels[c]} reach {most:.4g} kg m^2, more than {labels[a]} + {labels[b]} ="
            f" {least:.4g} kg m^2 there: no rigid body has such moments (triangle inequality) [{vehicle.name}:"
            f" {list(moments)} kg m^2]",
            f"<= {_floor4(bound):.4g} with the other inertia ranges as given",
        )


def _from_dict(data: dict, file: str, sources: dict | None = None) -> Vehicle:
    v = validate(data, VEHICLE_SCHEMA, file, free_sections=("sources",))
    _check_physics(v, file)
    src = dict(sources or {})
    raw_sources = data.get("sources", {})
    if not isinstance(raw_sources, dict):
        raise InputFileError(file, "sources", 'expected a table of field = "source" strings')
    for key, text in raw_sources.items():
        section, _, name = key.rpartition(".")
        if section not in VEHICLE_SCHEMA or name not in VEHICLE_SCHEMA[section] or not isinstance(text, str):
            raise InputFileError(
                file,
                f"sources.{key_text(key)}",
                "must name a field of the file and give a string",
                "'section.field' = \"where the number comes from\"",
            )
        src[key] = text
    kwargs = {_attr(s, k): val for s, fs in v.items() for k, val in fs.items()}
    return Vehicle(**kwargs, sources=src, source_file=file)


def builtin_vehicles() -> list[str]:
    """Names of the vehicles shipped with the package."""
    return sorted(
        p.name[:-5] for p in resources.files(__package__).joinpath(_BUILTIN_DIR).iterdir() if p.name.endswith(".toml")
    )


def load_vehicle(name_or_path: str | Path | Vehicle) -> Vehicle:
    """Load a vehicle by built-in name (e.g. ``"stevens2012"``) or from a TOML file path.

    The rule (the same for scenarios): text with a ``/`` or ending in ``.toml``, or a :class:`~pathlib.Path`, is a
    file; any other text is a built-in's name, whatever files exist (``"stevens2012"`` is the built-in even beside
    a file ``./stevens2012``, with a warning; ``"./stevens2012"`` is that file). A UTF-8 byte-order mark at the
    file's start is accepted.

    Raises
    ------
    InputFileError
        The file is missing, not TOML, or a field is missing, unknown, of the wrong type or out of range.
    UnknownNameError
        ``name_or_path`` is a bare name (no ``/``, no ``.toml``) that is no built-in (the message suggests
        ``./NAME`` where a file of that name exists).
    """
    if isinstance(name_or_path, Vehicle):
        return name_or_path
    return load_named(name_or_path, "vehicle", __package__, _BUILTIN_DIR, builtin_vehicles(), _from_dict)


def vehicle_fields() -> list[tuple[str, Field]]:
    """Every field of a vehicle file as ``(dotted path, Field)``, for documentation."""
    return [(f"{s}.{k}" if s else k, f) for s, fs in VEHICLE_SCHEMA.items() for k, f in fs.items()]


__all__ = ["Vehicle", "load_vehicle", "builtin_vehicles", "vehicle_fields", "check_perturbation", "VEHICLE_SCHEMA"]
