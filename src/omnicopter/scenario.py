"""Scenarios: what to fly, from TOML files (built-ins in ``omnicopter/scenarios/``).

A scenario sets the initial state, the reference, the loop rates, the measurement noise, the disturbances,
and the controller (law and any gain overrides). ``omnicopter scenarios show NAME`` prints a built-in file:
the starting point for a user's own.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from ._schema import (
    DESCRIPTION_DOC,
    DESCRIPTION_PATTERN,
    ECHO_LIMIT,
    NAME_DOC,
    NAME_PATTERN,
    Field,
    echo,
    load_named,
    validate,
)
from .errors import InputFileError, UnknownNameError
from .laws import LAWS, MODES
from .trajectories import Helix, MinSnap, Waypoints

F = Field
_PI = math.pi

SCENARIO_SCHEMA: dict[str, dict[str, Field]] = {
    "": {
        "name": F("str", doc="short identifier (names the output folders)", pattern=NAME_PATTERN, pattern_doc=NAME_DOC),
        "description": F(
            "str",
            doc="one line on what the scenario flies",
            default="",
            pattern=DESCRIPTION_PATTERN,
            pattern_doc=DESCRIPTION_DOC,
        ),
        "duration_s": F("float", "s", "simulated time", min=0.0, min_open=True, max=1e5),
    },
    "initial": {
        "position_m": F(
            "float[3]",
            "m",
            "NED position (z = 0 is the ground, up is negative)",
            min=(-1e4, -1e4, -1e4),
            max=(1e4, 1e4, 0.0),
            default=(0.0, 0.0, 0.0),
        ),
        "velocity_m_s": F("float[3]", "m/s", "NED velocity", min=-100.0, max=100.0, default=(0.0, 0.0, 0.0)),
        "euler_deg": F("float[3]", "deg", "roll, pitch, yaw", min=-180.0, max=180.0, default=(0.0, 0.0, 0.0)),
        "rates_deg_s": F(
            "float[3]", "deg/s", "body rates p, q, r (FRD)", min=-3600.0, max=3600.0, default=(0.0, 0.0, 0.0)
        ),
        "rotors": F(
            "str", "", "initial rotor speeds: hover trim or stopped", choices=("hover", "off"), default="hover"
        ),
        "armed": F(
            "bool",
            "",
            "imu sensors: the flight code starts armed, in flight (true), or disarmed until arm_at_s (the "
            "supervisor then arms only level, still and with the throttle low)",
            default=True,
        ),
        "arm_at_s": F("float", "s", "armed = false: when the arm command is sent", min=0.0, max=1e5, default=0.0),
    },
    "reference": {
        "kind": F(
            "str",
            "",
            "reference trajectory: waypoints (steps or minimum-jerk moves), a helix, or a minimum-snap spline "
            "through the waypoints",
            choices=("waypoints", "helix", "min-snap"),
        ),
        "interpolation": F(
            "str", "", "waypoints: step set-points or minimum-jerk moves", choices=("step", "min-jerk"), default="step"
        ),
        "waypoints": F(
            "float[][5]", "", "waypoints: [[t_s, x_m, y_m, z_m, yaw_deg], ...]", min=-1e5, max=1e5, default=()
        ),
        "time_allocation": F(
            "str",
            "",
            "min-snap: pass each waypoint at its time (given), or keep the last time and split it between the "
            "segments to minimise the total snap (optimal)",
            choices=("given", "optimal"),
            default="given",
        ),
        "center_m": F("float[3]", "m", "helix: centre (NED)", min=-1e4, max=1e4, default=(0.0, 0.0, -1.0)),
        "radius_m": F("float", "m", "helix: radius", min=0.0, max=1e3, default=0.5),
        "period_s": F("float", "s", "helix: time per turn", min=0.0, min_open=True, max=1e4, default=10.0),
        "climb_rate_m_s": F("float", "m/s", "helix: climb rate (positive up)", min=-10.0, max=10.0, default=0.0),
        "start_s": F("float", "s", "helix: when the circle starts", min=0.0, max=1e5, default=0.0),
        "ramp_s": F("float", "s", "helix: blend-in time", min=0.0, min_open=True, max=1e4, default=2.0),
        "disarm_at_s": F(
            "float",
            "s",
            "time at which the motors are stopped (-1: never)",
            min=0.0,
            max=1e5,
            default=-1.0,
            sentinel=(-1.0, "never"),
        ),
    },
    "actuators": {
        "model": F(
            "str",
            "",
            "ideal: rotors and fans follow their commands at once, as in the paper's simulations;"
            " lag: first-order motor lags and the servo model of the vehicle file; esc: the flight code's"
            " pulse widths through the ESC and battery model, then the lags",
            choices=("ideal", "lag", "esc"),
            default="lag",
        ),
    },
    "sensors": {
        "attitude": F(
            "str",
            "",
            "paper: true attitude and rates plus white noise (section V); imu: gyro, "
            "accelerometer and magnetometer of the vehicle file through the flight code's estimator",
            choices=("paper", "imu"),
            default="paper",
        ),
        "estimator_kp": F("float", "1/s", "Mahony proportional gain", min=0.0, max=100.0, default=1.0),
        "estimator_ki": F("float", "1/s^2", "Mahony integral (gyro bias) gain", min=0.0, max=100.0, default=0.05),
        "heading_gain": F("float", "", "weight of the magnetometer heading", min=0.0, max=100.0, default=0.5),
    },
    "rates": {
        "physics_hz": F("float", "Hz", "RK4 step rate", min=10.0, max=1e6, default=1000.0),
        "attitude_hz": F("float", "Hz", "attitude loop and allocation", min=1.0, max=1e5, default=250.0),
        "position_hz": F("float", "Hz", "position loop", min=1.0, max=1e5, default=50.0),
        "log_hz": F("float", "Hz", "logged samples", min=1.0, max=1e6, default=100.0),
    },
    "noise": {
        "enabled": F("bool", default=True),
        "position_variance_m2": F(
            "float", "m^2", "per sample, each axis (paper: 0.01)", min=0.0, max=100.0, default=0.01
        ),
        "velocity_variance_m2_s2": F("float", "m^2/s^2", "per sample (paper: 0.01)", min=0.0, max=100.0, default=0.01),
        "attitude_variance_rad2": F(
            "float", "rad^2", "per sample, Euler angles (paper: 0.0001)", min=0.0, max=1.0, default=1e-4
        ),
        "rate_variance_rad2_s2": F(
            "float", "rad^2/s^2", "per sample, body rates (paper: 0.0001)", min=0.0, max=100.0, default=1e-4
        ),
    },
    "disturbance": {
        "enabled": F("bool", default=True),
        "force_amplitude_n": F(
            "float[2]", "N", "d1: amplitude of the two sine terms, every axis", min=0.0, max=1e3, default=(0.01, 0.01)
        ),
        "force_omega_rad_s": F(
            "float[2]", "rad/s", "d1: angular frequencies", min=0.0, max=1e4, default=(_PI, _PI / 10)
        ),
        "force_axes": F(
            "float[3]",
            "",
            "d1: factor on each NED axis (the paper's: 1, 1, 1; [1, 1, 0]: lateral only)",
            min=0.0,
            max=1.0,
            default=(1.0, 1.0, 1.0),
        ),
        "torque_amplitude_nm": F(
            "float[2]",
            "N m",
            "d2: amplitude of the two sine terms, every axis",
            min=0.0,
            max=1e2,
            default=(0.001, 0.001),
        ),
        "torque_omega_rad_s": F(
            "float[2]", "rad/s", "d2: angular frequencies", min=0.0, max=1e4, default=(_PI, _PI / 10)
        ),
    },
    "wind": {
        "enabled": F(
            "bool",
            "",
            "wind and aerodynamic drag (the paper's model has neither); an empty [wind] table is still air with drag",
            default=None,
        ),
        "mean_m_s": F(
            "float[3]",
            "m/s",
            "steady wind, NED (air moving towards north for x > 0)",
            min=-50.0,
            max=50.0,
            default=(0.0, 0.0, 0.0),
        ),
        "turbulence": F(
            "str", "", "turbulence model (MIL-F-8785C Dryden forms)", choices=("none", "dryden"), default="none"
        ),
        "sigma_m_s": F(
            "float[3]",
            "m/s",
            "dryden: intensities of u (along the mean wind), v (across), w (down)",
            min=0.0,
            max=20.0,
            default=None,
        ),
        "length_scale_m": F("float[3]", "m", "dryden: scale lengths L_u, L_v, L_w", min=0.1, max=1e4, default=None),
        "altitude_m": F(
            "float",
            "m",
            "dryden, instead of sigma and L: height above ground (MIL-F-8785C low altitude)",
            min=1.0,
            max=304.8,
            default=None,
        ),
        "w20_m_s": F(
            "float",
            "m/s",
            "dryden, with altitude_m: wind speed at 6.1 m (20 ft), sets sigma_w = 0.1 W20",
            min=0.0,
            max=50.0,
            default=None,
        ),
        "update_hz": F(
            "float",
            "Hz",
            "turbulence updates (exact steps of the Dryden filters, held in between); default: the highest rate "
            "up to 50 Hz that divides physics_hz",
            min=1.0,
            max=1e6,
            default=None,
        ),
        "gusts": F(
            "table[]",
            "",
            "discrete 1-cosine gusts",
            max=32,
            default=(),
            row=(
                ("start_s", F("float", "s", "when the gust starts", min=0.0, max=1e5)),
                ("duration_s", F("float", "s", "pulse: rise and fall; step: rise", min=0.0, min_open=True, max=1e4)),
                ("amplitude_m_s", F("float[3]", "m/s", "peak wind added, NED", min=-50.0, max=50.0)),
                (
                    "shape",
                    F(
                        "str",
                        "",
                        "pulse: (A/2)(1 - cos(2 pi t/d)), back to 0; step: MIL-F-8785C's "
                        "(A/2)(1 - cos(pi t/d)), then held at A",
                        choices=("pulse", "step"),
                        default="pulse",
                    ),
                ),
            ),
        ),
    },
    "faults": {
        "imu_at_s": F(
            "float",
            "s",
            "imu sensors: when the IMU fails (-1: never); the flight code's supervisor enters its failsafe",
            min=0.0,
            max=1e5,
            default=-1.0,
            sentinel=(-1.0, "never"),
        ),
        "imu_kind": F(
            "str",
            "",
            "read: the board's read fails; stuck: the samples freeze; range: the gyro reads beyond full scale",
            choices=("read", "stuck", "range"),
            default="stuck",
        ),
    },
    "checks": {
        "position_error_m": F(
            "float",
            "m",
            "stop the run as failed once the tracking error is beyond this for 1 s and still growing, neither turned "
            "back nor braking (0: max(20 m, 5 x the reference's extent))",
            min=0.0,
            max=1e6,
            default=0.0,
        ),
        "flipped_s": F(
            "float",
            "s",
            "stop the run as failed once tilted 90 deg or more this long on end and not turning back upright",
            min=0.01,
            max=1e5,
            default=1.0,
        ),
        "stuck_s": F(
            "float",
            "s",
            "stop the run as failed once saturated or on the ground and still (slower than 1 m/s, no closer) this "
            "long on end, 0.5 m or more off, or saturated most of the time",
            min=0.01,
            max=1e5,
            default=2.0,
        ),
    },
    "controller": {
        "law": F("str", "", "attitude control law", choices=LAWS, default="pd"),
        "mode": F(
            "str",
            "",
            "m1: fixed fan angles, the vehicle tilts to move (the paper); m2: the fans tilt and push sideways "
            "at the held attitude, the vehicle tilting only for the rest (docs/controllers.md)",
            choices=MODES,
            default="m1",
        ),
        "attitude_deg": F(
            "float[2]", "deg", "m2: roll and pitch held while translating", min=-30.0, max=30.0, default=(0.0, 0.0)
        ),
        "lateral_accel_max_m_s2": F(
            "float",
            "m/s^2",
            "m2: the fans' share of the horizontal acceleration (default: 0.8 of what they hold at zero attitude)",
            min=0.0,
            max=100.0,
            default=None,
        ),
        "fan_angle_deg": F(
            "float", "deg", "fixed fan tilt (90: vertical, the paper's configuration)", min=0.0, max=180.0, default=90.0
        ),
        "tilt_max_deg": F("float", "deg", "limit on desired roll and pitch", min=1.0, max=80.0, default=30.0),
        "tilt_compensation": F("bool", "", "divide U1 by cos(roll) cos(pitch)", default=True),
        "pos_kp": F("float[3]", "1/s^2", "position loop stiffness, NED axes", min=0.0, max=1e4, default=None),
        "pos_kd": F("float[3]", "1/s", "position loop damping, NED axes", min=0.0, max=1e4, default=None),
        "pd_kp": F("float[3]", "N/rad", "eq. (7) KP2..KP4", min=0.0, max=1e4, default=None),
        "pd_kd": F("float[3]", "N s/rad", "eq. (7) KD2..KD4", min=0.0, max=1e4, default=None),
        "lyap_k_angle": F("float[3]", "1/s^2", "eq. (14) k7..k9", min=0.0, max=1e5, default=None),
        "lyap_k_rate": F("float[3]", "1/s", "eq. (14) k10..k12", min=0.0, max=1e4, default=None),
        "lqr_K": F("float[18]", "", "eq. (15) K, 3 x 6 row by row", min=-1e5, max=1e5, default=None),
        "nl_k_angle": F(
            "float[3]",
            "1/s^2",
            "geometric, quaternion: angular acceleration per rad of error",
            min=0.0,
            max=1e5,
            default=None,
        ),
        "nl_k_rate": F(
            "float[3]",
            "1/s",
            "geometric, quaternion: angular acceleration per rad/s of rate error",
            min=0.0,
            max=1e4,
            default=None,
        ),
        "nl_accel_max": F(
            "float[3]",
            "rad/s^2",
            "geometric, quaternion: angular acceleration of the large-angle rate demand "
            "(0: the laws as published; default: half of what the rotors give at hover thrust)",
            min=0.0,
            max=1e5,
            default=None,
        ),
        "integral": F(
            "bool",
            "",
            "integral action in the position loop, with anti-windup (the paper's loops have none)",
            default=False,
        ),
        "pos_ki": F(
            "float[3]", "1/s^3", "integral gain, NED axes (default: T_i = 4 T_d)", min=0.0, max=1e4, default=None
        ),
        "integral_max_m_s2": F(
            "float", "m/s^2", "bound on each axis' integral acceleration", min=0.0, max=100.0, default=2.0
        ),
    },
}

GAIN_FIELDS = (
    "pos_kp",
    "pos_kd",
    "pd_kp",
    "pd_kd",
    "lyap_k_angle",
    "lyap_k_rate",
    "lqr_K",
    "nl_k_angle",
    "nl_k_rate",
    "nl_accel_max",
    "pos_ki",
    "integral_max_m_s2",
)


@dataclass(frozen=True)
class Scenario:
    """A validated scenario. ``sections`` holds every field by section, defaults filled in (SI units;
    fields ending in ``_deg`` are degrees, as in the file). Build with :func:`load_scenario`."""

    name: str
    description: str
    duration_s: float
    sections: dict[str, dict[str, Any]] = field(compare=True, repr=False)
    source_file: str = field(default="", compare=False, repr=False)

    def __getitem__(self, section: str) -> dict[str, Any]:
        return self.sections[section]

    @property
    def controller_law(self) -> str:
        return self.sections["controller"]["law"]

    @property
    def mode(self) -> str:
        return self.sections["controller"]["mode"]

    def gain_overrides(self) -> dict[str, Any]:
        """Gains given in the file (``None`` ones omitted), ``lqr_K`` as 3 x 6."""
        out = {}
        for k in GAIN_FIELDS:
            v = self.sections["controller"][k]
            if v is not None:
                out[k] = tuple(tuple(v[6 * i : 6 * i + 6]) for i in range(3)) if k == "lqr_K" else v
        c = self.sections["controller"]
        out["tilt_max_rad"] = math.radians(c["tilt_max_deg"])
        out["tilt_compensation"] = c["tilt_compensation"]
        return out

    def flight_controller(self, vehicle, law: str | None = None, gains=None, mode: str | None = None, **gain_overrides):
        """The :class:`~omnicopter.controllers.FlightController` this scenario flies: its law (or ``law``), its
        mode (or ``mode``), gain overrides, loop rates and estimator gains."""
        from .controllers import EstimatorGains, FlightController

        s, c = self.sections["sensors"], self.sections["controller"]
        est = EstimatorGains(kp=s["estimator_kp"], ki=s["estimator_ki"], heading_gain=s["heading_gain"])
        return FlightController.create(
            vehicle,
            self.controller_law if law is None else law,
            gains,
            estimator=est,
            attitude_hz=self.sections["rates"]["attitude_hz"],
            position_hz=self.sections["rates"]["position_hz"],
            mode=self.mode if mode is None else mode,  # checked there (an array has no truth value to test)
            fan_angle_deg=c["fan_angle_deg"],
            lateral_accel_max_m_s2=c["lateral_accel_max_m_s2"],
            attitude_deg=c["attitude_deg"],
            integral=c["integral"],
            **{**self.gain_overrides(), **gain_overrides},
        )

    def reference(self):
        """The reference trajectory object (:mod:`omnicopter.trajectories`)."""
        r = self.sections["reference"]
        ini = self.sections["initial"]
        yaw0 = math.radians(ini["euler_deg"][2])
        if r["kind"] == "helix":
            return Helix(
                tuple(r["center_m"]), r["radius_m"], r["period_s"], r["climb_rate_m_s"], r["start_s"], r["ramp_s"], yaw0
            )
        pts = tuple((w[0], w[1], w[2], w[3], math.radians(w[4])) for w in r["waypoints"])
        x0, y0, z0 = (float(c) for c in ini["position_m"])
        if r["kind"] == "min-snap":
            return MinSnap((x0, y0, z0, yaw0), pts, r["time_allocation"])
        return Waypoints((x0, y0, z0, yaw0), pts, r["interpolation"])

    def replace(self, **updates) -> Scenario:
        """A copy with fields changed, validated: a section takes a dict of its fields
        (``replace(noise={"enabled": False})``), a top-level field its value (``replace(duration_s=5.0)``)."""
        data = self.to_dict()
        for key, value in updates.items():
            if key in SCENARIO_SCHEMA[""]:
                data[key] = value
            else:
                data.setdefault(key, {}).update(value)
        return _from_dict(data, self.source_file or self.name)

    def annotated_toml(self) -> str:
        """This scenario as a TOML file with every field (defaults included), each with its meaning, unit,
        allowed range and default as a comment (``omnicopter scenarios show NAME --full``)."""
        from ._schema import annotated_toml

        values = {
            "": {"name": self.name, "description": self.description, "duration_s": self.duration_s},
            **self.sections,
        }
        header = (
            f"Scenario {self.name!r} with every field it runs with, defaults included.\n"
            "Fields commented out take their value from the design (docs/controllers.md)."
        )
        return annotated_toml(values, SCENARIO_SCHEMA, header)

    def to_dict(self) -> dict:
        out: dict[str, Any] = {"name": self.name, "description": self.description, "duration_s": self.duration_s}
        for section, values in self.sections.items():
            if section == "wind" and not values["enabled"]:
                continue  # no [wind] table: still no wind when loaded again, and replace(wind=...) turns it on
            clean = {k: _plain(v) for k, v in values.items() if v is not None}
            out[section] = clean
        return out


def _plain(value):
    """A validated value as the lists and dicts a TOML document has (tuples back to lists, at any depth)."""
    if isinstance(value, tuple):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items() if v is not None}
    return value


def _from_dict(data: dict, file: str) -> Scenario:
    v = validate(data, SCENARIO_SCHEMA, file)
    top = v.pop("")
    if top["duration_s"] * v["rates"]["physics_hz"] < 1.0:
        raise InputFileError(
            file,
            "duration_s",
            f"{top['duration_s']:g} s is shorter than one physics step ({1 / v['rates']['physics_hz']:g} s)",
            f">= {1 / v['rates']['physics_hz']:g} [s]",
        )
    ref = v["reference"]
    if ref["kind"] in ("waypoints", "min-snap") and not ref["waypoints"]:
        raise InputFileError(
            file,
            "reference.waypoints",
            f'at least one waypoint is needed for kind = "{ref["kind"]}"',
            "[[t_s, x_m, y_m, z_m, yaw_deg], ...]",
        )
    times = [w[0] for w in ref["waypoints"]]
    if ref["kind"] == "min-snap" and any(b <= a for a, b in zip([0.0, *times[:-1]], times, strict=True)):
        raise InputFileError(
            file,
            "reference.waypoints",
            f"min-snap: times {echo(times)} must increase strictly from t = 0 (every segment needs a duration)",
            "0 < t_1 < t_2 < ... [s]",
        )
    if any(t < 0 for t in times) or times != sorted(times):
        raise InputFileError(file, "reference.waypoints", f"times {echo(times)} must be >= 0 and non-decreasing")
    for i, w in enumerate(ref["waypoints"]):
        if w[3] > 0.5:
            raise InputFileError(
                file,
                f"reference.waypoints[{i}]",
                f"z = {w[3]:g} m is below the ground",
                "z <= 0.5 m (NED: up is negative)",
            )
    _check_wind(data, v, file)
    if v["sensors"]["attitude"] != "imu":
        if not v["initial"]["armed"]:
            raise InputFileError(
                file,
                "initial.armed",
                "arming is the flight code's supervisor: it needs the IMU path",
                'true, or [sensors] attitude = "imu"',
            )
        if v["faults"]["imu_at_s"] >= 0:
            raise InputFileError(
                file, "faults.imu_at_s", "an IMU fault needs the IMU path", '-1, or [sensors] attitude = "imu"'
            )
    rates, given = v["rates"], data.get("rates", {})
    for name, base in (("attitude_hz", "physics_hz"), ("position_hz", "attitude_hz"), ("log_hz", "physics_hz")):
        _check_divides(file, name, base, rates, given)
    return Scenario(top["name"], top["description"], top["duration_s"], v, file)


def _divides(rate: float, base: float) -> bool:
    ratio = base / rate
    return rate <= base and abs(ratio - round(ratio)) <= 1e-9 * ratio


def _check_divides(file: str, name: str, base_name: str, rates: dict, given: dict) -> None:
    """``rates.name`` must divide ``rates.base_name``; the error names the one the file gave: a default that does
    not fit is no field the user wrote, so the rate they did write is named, with the default."""
    rate, base = rates[name], rates[base_name]
    if _divides(rate, base):
        return
    if name in given or base_name not in given:
        raise InputFileError(
            file,
            f"rates.{name}",
            f"{rate:g} Hz does not divide {base_name} = {base:g} Hz",
            f"{base_name} / N for a whole N >= 1",
        )
    raise InputFileError(
        file,
        f"rates.{base_name}",
        f"{base:g} Hz is not a whole multiple of the default {name} = {rate:g} Hz",
        f"a whole multiple of {rate:g} Hz, or give {name} too",
    )


#: The turbulence's update rate when the file gives none: this, or the highest rate below it that divides the
#: physics rate (40 Hz at 120 Hz).
WIND_UPDATE_HZ = 50.0


def _check_wind(data: dict, v: dict, file: str) -> None:
    """[wind]: on when the file has the table; the turbulence given one way (sigma and L, or altitude and
    W20), and only with turbulence = "dryden"; the update rate a divisor of the physics rate."""
    w = v["wind"]
    if w["enabled"] is None:
        w["enabled"] = "wind" in data
    direct, handbook = ("sigma_m_s", "length_scale_m"), ("altitude_m", "w20_m_s")
    given = [k for k in direct + handbook if w[k] is not None]
    if w["turbulence"] == "none":
        if given:
            raise InputFileError(file, f"wind.{given[0]}", 'applies to turbulence = "dryden" only', '"dryden" or none')
    else:
        for keys, others in ((direct, handbook), (handbook, direct)):
            if any(w[k] is not None for k in keys):
                missing = [k for k in keys if w[k] is None]
                if missing:
                    raise InputFileError(file, f"wind.{missing[0]}", f"missing: {keys[0]} and {keys[1]} go together")
                mixed = [k for k in others if w[k] is not None]
                if mixed:
                    raise InputFileError(
                        file, f"wind.{mixed[0]}", "give sigma_m_s and length_scale_m, or altitude_m and w20_m_s"
                    )
        if not given:
            raise InputFileError(
                file,
                "wind.sigma_m_s",
                'turbulence = "dryden" needs its intensity',
                "sigma_m_s and length_scale_m, or altitude_m and w20_m_s",
            )
    physics = v["rates"]["physics_hz"]
    if w["update_hz"] is None:  # not given: the turbulence's own default follows the physics rate
        w["update_hz"] = physics / math.ceil(physics / WIND_UPDATE_HZ - 1e-9)
    elif w["enabled"] and not _divides(w["update_hz"], physics):
        raise InputFileError(
            file,
            "wind.update_hz",
            f"{w['update_hz']:g} Hz does not divide physics_hz = {physics:g} Hz",
            "physics_hz / N for a whole N >= 1",
        )


def builtin_scenarios() -> list[str]:
    return sorted(
        p.name[:-5] for p in resources.files(__package__).joinpath("scenarios").iterdir() if p.name.endswith(".toml")
    )


def builtin_scenario_text(name: str) -> str:
    if name not in builtin_scenarios():
        shown = name if len(name) <= ECHO_LIMIT else name[: ECHO_LIMIT - 3] + "..."
        raise UnknownNameError("scenario", shown, builtin_scenarios())
    return resources.files(__package__).joinpath("scenarios", name + ".toml").read_text()


def load_scenario(name_or_path: str | Path | Scenario) -> Scenario:
    """Load a scenario by built-in name (``omnicopter scenarios`` lists them) or from a TOML file.

    The rule (the same for vehicles): text with a ``/`` or ending in ``.toml``, or a :class:`~pathlib.Path`, is a
    file; any other text is a built-in's name, whatever files exist (``"hover"`` is the built-in even beside a
    file or folder ``./hover``, with a warning; ``"./hover"`` is that file). A UTF-8 byte-order mark at the file's
    start is accepted.

    Raises
    ------
    InputFileError
        A field is missing, unknown, of the wrong type or out of range (the message names file and field).
    UnknownNameError
        A bare name (no ``/``, no ``.toml``) that is no built-in (the message suggests ``./NAME`` where a file of
        that name exists).
    """
    if isinstance(name_or_path, Scenario):
        return name_or_path
    return load_named(name_or_path, "scenario", __package__, "scenarios", builtin_scenarios(), _from_dict)
