"""The plant model, evaluated by the C core (``core/model``).

Rotor speeds in rad/s in the paper's order (1, 2 central; 3, 4, 5 fans), fan tilt angles
(alpha, beta, gamma) in rad (pi/2: thrust straight up), SI units, NED inertial frame, body frame x forward,
y right, z down. The rigid-body state is ``[p_N (3), v_N (3), q (4: w, x, y, z, body->NED), omega_B (3)]``.
"""

from __future__ import annotations

import numpy as np

from . import _arguments as args
from ._core import ffi, lib
from .params import Vehicle, load_vehicle

NX_BODY = lib.OC_NX_BODY
NX_PLANT = lib.OC_NX_PLANT
X_POS, X_VEL, X_QUAT, X_RATE = lib.OC_X_POS, lib.OC_X_VEL, lib.OC_X_QUAT, lib.OC_X_RATE
X_ROTOR, X_FAN = lib.OC_X_ROTOR, lib.OC_X_FAN
FANS_VERTICAL_RAD = (np.pi / 2,) * 3


def _vec(values, n: int, name: str, finite: bool = True) -> np.ndarray:
    """``values`` as n contiguous doubles; finite unless ``finite`` is False (the conversions, which carry a logged
    NaN through as NaN)."""
    if finite:
        return args.finite_array(name, values, (n,))
    arr = np.ascontiguousarray(values, dtype=np.float64)
    if arr.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},), got {arr.shape}")
    return arr


def _dbl(arr: np.ndarray):
    return ffi.from_buffer("double[]", arr)


def body_wrench(vehicle: Vehicle | str, rotor_speeds, fan_angles=FANS_VERTICAL_RAD, body_rates=(0.0, 0.0, 0.0)):
    """Force and torque on the body from the five rotors, eqs. (1)-(2).

    .. math::
        f_B = \\sum_i k_{F,i} \\Omega_i^2 d_i, \\qquad
        \\tau_B = \\sum_i r_i \\times k_{F,i} \\Omega_i^2 d_i - s_i k_{M,i} \\Omega_i^2 d_i
                  - \\omega_B \\times \\sum_i s_i J_i \\Omega_i d_i

    Returns
    -------
    (force_B, torque_B) : tuple of ndarray(3)
        N and N m in the body frame.

    Raises
    ------
    ValueError
        An argument that is not of its length or not finite (as for every function of this module that evaluates
        the model; the conversions :func:`quat_to_euler`, :func:`rotation_matrix` and :func:`tilt_deg` carry NaN
        through).
    """
    v = load_vehicle(vehicle)
    w = _vec(rotor_speeds, 5, "rotor_speeds")
    a = _vec(fan_angles, 3, "fan_angles")
    r = _vec(body_rates, 3, "body_rates")
    f = np.empty(3)
    t = np.empty(3)
    lib.oc_body_wrench(v.c_params, v.c_cache, _dbl(w), _dbl(a), _dbl(r), _dbl(f), _dbl(t))
    return f, t


def effectiveness(vehicle: Vehicle | str, fan_angles=FANS_VERTICAL_RAD) -> np.ndarray:
    """Actuator effectiveness E (6 x 5): wrench ``[f_B; tau_B]`` per unit squared rotor speed (no gyroscopic
    terms), so that ``wrench = E @ Omega**2``. A pure function of geometry and rotor coefficients."""
    v = load_vehicle(vehicle)
    a = _vec(fan_angles, 3, "fan_angles")
    E = np.empty((6, 5))
    lib.oc_wrench_effectiveness(v.c_params, v.c_cache, _dbl(a), ffi.cast("double (*)[5]", _dbl(E.reshape(-1))))
    return E


def rotor_axes(vehicle: Vehicle | str, fan_angles=FANS_VERTICAL_RAD) -> np.ndarray:
    """Unit thrust axes of the five rotors in body axes (5 x 3), for the fans' tilt angles (rad), in C."""
    v = load_vehicle(vehicle)
    out = np.empty((5, 3))
    lib.oc_rotor_axes(
        v.c_cache, _dbl(_vec(fan_angles, 3, "fan_angles")), ffi.cast("double (*)[3]", _dbl(out.reshape(-1)))
    )
    return out


def rotor_positions(vehicle: Vehicle | str) -> np.ndarray:
    """Positions of the five rotors' hubs in body axes (5 x 3, m), from the C cache."""
    v = load_vehicle(vehicle)
    return np.array([list(v.c_cache.rotor_pos_B_m[i]) for i in range(5)])


def state_derivative(
    vehicle: Vehicle | str,
    state,
    rotor_speeds,
    fan_angles=FANS_VERTICAL_RAD,
    force_disturbance=(0.0, 0.0, 0.0),
    torque_disturbance=(0.0, 0.0, 0.0),
) -> np.ndarray:
    """Time derivative of the 13-element rigid-body state, eq. (16), ground contact included.

    ``force_disturbance`` is d1 (N, NED frame), ``torque_disturbance`` d2 (N m, body frame).
    """
    v = load_vehicle(vehicle)
    x = _vec(state, NX_BODY, "state")
    out = np.empty(NX_BODY)
    lib.oc_state_derivative(
        v.c_params,
        v.c_cache,
        _dbl(x),
        _dbl(_vec(rotor_speeds, 5, "rotor_speeds")),
        _dbl(_vec(fan_angles, 3, "fan_angles")),
        _dbl(_vec(force_disturbance, 3, "force_disturbance")),
        _dbl(_vec(torque_disturbance, 3, "torque_disturbance")),
        _dbl(out),
    )
    return out


def euler_to_quat(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Quaternion (w, x, y, z), body->NED, of ZYX Euler angles: R = Rz(yaw) Ry(pitch) Rx(roll).

    Raises
    ------
    ValueError
        An angle that is not a finite number (rad).
    """
    angles = [args.number(name, a) for name, a in (("roll", roll), ("pitch", pitch), ("yaw", yaw))]
    q = np.empty(4)
    lib.oc_quat_from_euler(*angles, _dbl(q))
    return q


def quat_to_euler(q) -> np.ndarray:
    """ZYX Euler angles (roll, pitch, yaw) in rad of a unit quaternion (w, x, y, z); NaN for a NaN (a log's gap)."""
    e = np.empty(3)
    lib.oc_euler_from_quat(_dbl(_vec(q, 4, "q", finite=False)), _dbl(e))
    return e


def rotation_matrix(q) -> np.ndarray:
    """Body->NED rotation matrix of a unit quaternion: the paper's R_rot (NaN for a NaN)."""
    R = np.empty((3, 3))
    lib.oc_rotation_from_quat(_dbl(_vec(q, 4, "q", finite=False)), ffi.cast("double (*)[3]", _dbl(R.reshape(-1))))
    return R


def tilt_deg(q) -> np.ndarray:
    """Angle between body z and NED down (deg) of unit quaternions (w, x, y, z), shape (..., 4):
    acos(R33), R33 = 1 - 2 (x^2 + y^2)."""
    q = np.asarray(q, dtype=float)
    return np.degrees(np.arccos(np.clip(1.0 - 2.0 * (q[..., 1] ** 2 + q[..., 2] ** 2), -1.0, 1.0)))


def body_state(
    position=(0.0, 0.0, 0.0), velocity=(0.0, 0.0, 0.0), euler=(0.0, 0.0, 0.0), body_rates=(0.0, 0.0, 0.0)
) -> np.ndarray:
    """Assemble a 13-element rigid-body state from position, velocity, ZYX Euler angles and body rates."""
    return np.concatenate(
        [
            _vec(position, 3, "position"),
            _vec(velocity, 3, "velocity"),
            euler_to_quat(*euler),
            _vec(body_rates, 3, "body_rates"),
        ]
    )


def hover_rotor_speeds(vehicle: Vehicle | str, fan_share: float = 0.5) -> np.ndarray:
    """Rotor speeds (rad/s) whose thrust holds the vehicle's weight with zero torque, fans vertical.

    The one free choice is how much fan thrust there is: ``fan_share`` in [0, 1] sets the three equal fans'
    squared speed as that fraction of their range (the zero-roll, zero-pitch condition forces equal fans), moved
    as little as needed to keep the central pair within its speed range (a light vehicle: less fan thrust; a heavy
    one: more). A vehicle that loads always has such a trim (its file's checks: thrust to weight, minimum thrust).

    Raises
    ------
    ValueError
        ``fan_share`` that is not a finite number in [0, 1].
    """
    v = load_vehicle(vehicle)
    fan_share = args.number("fan_share", fan_share, 0.0, 1.0)
    kc, kf, w = v.central_thrust_coefficient_n_s2, v.fan_thrust_coefficient_n_s2, v.weight_n
    lo2, hi2 = v.fan_speed_min_rad_s**2, v.fan_speed_max_rad_s**2
    c_lo2, c_hi2 = v.central_speed_min_rad_s**2, v.central_speed_max_rad_s**2
    # fans' squared speeds that keep the central pair's (w - 3 kf w_fan) / (2 kc) within its range
    fan_lo = max(lo2, (w - 2.0 * kc * c_hi2) / (3.0 * kf))
    fan_hi = min(hi2, (w - 2.0 * kc * c_lo2) / (3.0 * kf))
    w_fan = min(max(lo2 + fan_share * (hi2 - lo2), fan_lo), fan_hi)
    w_central = (w - 3.0 * kf * w_fan) / (2.0 * kc)
    return np.sqrt(np.maximum([w_central, w_central, w_fan, w_fan, w_fan], 0.0))


class Plant:
    """The simulator's plant (rigid body, rotor lags, fan servos) stepped by RK4 in the C core.

    ``state`` is the 21-element simulator state: the rigid body, rotor speeds (5), fan angles (3).
    """

    def __init__(self, vehicle: Vehicle | str, body=None, rotor_speeds=None, fan_angles=FANS_VERTICAL_RAD):
        self.vehicle = load_vehicle(vehicle)
        self.state = np.zeros(NX_PLANT)
        self.state[:NX_BODY] = body_state() if body is None else _vec(body, NX_BODY, "body")
        self.state[X_ROTOR : X_ROTOR + 5] = (
            np.zeros(5) if rotor_speeds is None else _vec(rotor_speeds, 5, "rotor_speeds")
        )
        self.state[X_FAN : X_FAN + 3] = _vec(fan_angles, 3, "fan_angles")
        self._cmd = ffi.new("oc_actuator_cmd *")
        self._dist = ffi.new("oc_disturbance *")
        self._inputs = ffi.new("oc_plant_inputs *")
        self._inputs.params = self.vehicle.c_params
        self._inputs.cache = self.vehicle.c_cache
        self._inputs.cmd = self._cmd
        self._inputs.disturbance = ffi.NULL
        self._axes = ffi.new("oc_axes_cache *")
        self._inputs.axes_cache = self._axes
        self.command(self.state[X_ROTOR : X_ROTOR + 5], self.state[X_FAN : X_FAN + 3])

    def command(self, rotor_speeds, fan_angles=FANS_VERTICAL_RAD) -> None:
        """Hold these actuator commands until the next call."""
        self._cmd.rotor_speed_rad_s = list(_vec(rotor_speeds, 5, "rotor_speeds"))
        self._cmd.fan_angle_rad = list(_vec(fan_angles, 3, "fan_angles"))

    def disturb(self, amplitude, omega_rad_s, phase_rad=None) -> None:
        """Periodic disturbance, each (6, 2): channel (d1 x, y, z [N]; d2 x, y, z [N m]) x sine term.

        Raises
        ------
        ValueError
            An argument that is not 12 finite numbers.
        """
        amp = args.finite_array("amplitude", np.reshape(amplitude, -1), (12,)).reshape(6, 2)
        om = args.finite_array("omega_rad_s", np.reshape(omega_rad_s, -1), (12,)).reshape(6, 2)
        ph = np.zeros((6, 2)) if phase_rad is None else np.reshape(phase_rad, -1)
        ph = args.finite_array("phase_rad", ph, (12,)).reshape(6, 2)
        self._dist.amplitude = amp.tolist()
        self._dist.omega_rad_s = om.tolist()
        self._dist.phase_rad = ph.tolist()
        self._inputs.disturbance = self._dist

    def run(self, dt: float, n_steps: int, t0: float = 0.0) -> np.ndarray:
        """Advance ``n_steps`` RK4 steps of ``dt`` seconds in C; returns (a view of) the new state.

        Raises
        ------
        ValueError
            ``dt`` not a finite number > 0, ``n_steps`` not an integer >= 0 (a C long), ``t0`` not finite.
        """
        dt = args.number("dt", dt, above=0.0)
        n_steps = args.integer("n_steps", n_steps, 0, args.LONG_MAX)
        t0 = args.number("t0", t0)
        lib.oc_plant_run_open_loop(self._inputs, t0, dt, n_steps, _dbl(self.state))
        return self.state

    @property
    def body(self) -> np.ndarray:
        return self.state[:NX_BODY]
