"""Controller design: the paper's linearised models, LQR, Bryson's rule and equivalent gains.

The three control laws of the paper (PD, Lyapunov-based, LQR) reduce, on the linearised attitude
subsystem (6), to the same per-axis PD structure; :func:`equivalent_gains` gives the maps between them:

.. math::
    U_{i+1} = -K_{P,i} e_i - K_{D,i} \\omega_i, \\qquad
    K_{P,i} = k_{7+i} / b_i = K_{c,i,2i}, \\qquad K_{D,i} = k_{10+i} / b_i = K_{c,i,2i+1}

with ``e_i`` the angle error. See docs/controllers.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import scipy.linalg

from .params import Vehicle, load_vehicle

#: Entries smaller than this, relative to a matrix's largest, are round-off of exact zeros.
ROUND_OFF = 1e-12

#: The paper's weights, section IV-C.
PAPER_Q = np.diag([1.0, 0.001, 1.0, 0.001, 1.0, 0.001])
PAPER_R = 0.01 * np.eye(3)
#: The paper's K_c table as printed (4 decimals).
PAPER_KC = np.array([[10, 2.9846, 0, 0, 0, 0], [0, 0, 10, 3.1560, 0, 0], [0, 0, 0, 0, 10, 1.7550]], dtype=float)


def control_arms(vehicle: Vehicle) -> tuple[float, float]:
    """Moment arms (m) turning the paper's U2 and U3 into roll and pitch torque: ``tau_x = l_roll U2``,
    ``tau_y = l_pitch U3``. From the geometry: the largest lateral and longitudinal fan offsets
    (``l cos30`` and ``l`` for the paper's layout)."""
    az = np.radians(vehicle.fan_azimuth_deg)
    l = vehicle.arm_length_m
    return float(np.max(np.abs(l * np.sin(az)))), float(np.max(np.abs(l * np.cos(az))))


def attitude_gains_b(vehicle: Vehicle | str) -> np.ndarray:
    """``(b1, b2, b3)`` of eq. (6): ``b1 = l_roll/Ixx``, ``b2 = l_pitch/Iyy``, ``b3 = 1/Izz``."""
    v = load_vehicle(vehicle)
    l_roll, l_pitch = control_arms(v)
    ixx, iyy, izz = v.inertia_kg_m2
    return np.array([l_roll / ixx, l_pitch / iyy, 1.0 / izz])


def attitude_model(vehicle: Vehicle | str) -> tuple[np.ndarray, np.ndarray]:
    """Linearised attitude subsystem (6) in state space, ``x = [phi, phi', theta, theta', psi, psi']``,
    ``u = [U2, U3, U4]``: three double integrators ``x'' = b_i u_i``. Returns ``(A, B)``."""
    b = attitude_gains_b(vehicle)
    A = np.zeros((6, 6))
    B = np.zeros((6, 3))
    for i in range(3):
        A[2 * i, 2 * i + 1] = 1.0
        B[2 * i + 1, i] = b[i]
    return A, B


def hover_model(vehicle: Vehicle | str, yaw_rad: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """The full linearised model (9) about hover at yaw ``psi``: states
    ``[x, x', y, y', z, z', phi, phi', theta, theta', psi, psi']``, inputs ``[dU1, U2, U3, U4]``
    (``dU1 = U1 - m g``). Returns ``(A, B)``.

    .. math::
        \\ddot x = -g(\\cos\\psi\\,\\theta + \\sin\\psi\\,\\phi),\\quad
        \\ddot y = -g(\\sin\\psi\\,\\theta - \\cos\\psi\\,\\phi),\\quad
        \\ddot z = -\\delta U_1/m,\\quad \\ddot\\phi = b_1 U_2,\\ \\ddot\\theta = b_2 U_3,\\ \\ddot\\psi = b_3 U_4
    """
    v = load_vehicle(vehicle)
    g, m = v.gravity_m_s2, v.mass_kg
    A = np.zeros((12, 12))
    B = np.zeros((12, 4))
    for i in range(6):
        A[2 * i, 2 * i + 1] = 1.0
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    A[1, 6], A[1, 8] = -g * s, -g * c
    A[3, 6], A[3, 8] = g * c, -g * s
    B[5, 0] = -1.0 / m
    B[6:, 1:] = attitude_model(v)[1]
    return A, B


@dataclass(frozen=True)
class LQRResult:
    """Solution of the continuous-time LQR problem ``min int x'Qx + u'Ru dt`` for ``x' = Ax + Bu``.

    Attributes
    ----------
    K : ndarray
        Optimal gain, ``u = -K x``, ``K = R^-1 B' P``.
    P : ndarray
        Stabilising solution of ``A'P + PA - P B R^-1 B' P + Q = 0``.
    poles : ndarray
        Closed-loop eigenvalues of ``A - B K``.
    """

    K: np.ndarray
    P: np.ndarray
    poles: np.ndarray


def lqr(A, B, Q, R) -> LQRResult:
    """Continuous-time LQR by the algebraic Riccati equation (SciPy's ``solve_continuous_are``).

    Raises
    ------
    ValueError
        If a matrix has the wrong shape, Q is not symmetric positive semi-definite or R not positive definite.
    """
    A, B, Q, R = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, Q, R))
    n, m = B.shape
    for name, M, shape in (("A", A, (n, n)), ("Q", Q, (n, n)), ("R", R, (m, m))):
        if M.shape != shape:
            raise ValueError(f"{name} must have shape {shape}, got {M.shape}")
    if not np.allclose(Q, Q.T) or np.min(np.linalg.eigvalsh(Q)) < -1e-12:
        raise ValueError("Q must be symmetric positive semi-definite")
    if not np.allclose(R, R.T) or np.min(np.linalg.eigvalsh(R)) <= 0:
        raise ValueError("R must be symmetric positive definite")
    P = scipy.linalg.solve_continuous_are(A, B, Q, R)
    K = np.linalg.solve(R, B.T @ P)
    return LQRResult(K=K, P=P, poles=np.linalg.eigvals(A - B @ K))


def bryson(x_max, u_max) -> tuple[np.ndarray, np.ndarray]:
    """Bryson's rule: ``Q = diag(1/x_max^2)``, ``R = diag(1/u_max^2)`` (errata E6: the paper omits the
    squares). Entries of ``x_max`` may be ``inf`` to leave a state unweighted.

    Raises
    ------
    ValueError
        If any maximum is not positive.
    """
    x = np.asarray(x_max, dtype=float)
    u = np.asarray(u_max, dtype=float)
    if np.any(~(x > 0)) or np.any(~(u > 0)):
        raise ValueError("bryson: every maximum acceptable value must be positive (inf allowed for states)")
    return np.diag(1.0 / x**2), np.diag(1.0 / u**2)


def paper_lqr(vehicle: Vehicle | str, Q=PAPER_Q, R=PAPER_R) -> LQRResult:
    """LQR on the attitude subsystem (6) with the paper's Q and R by default (section IV-C)."""
    A, B = attitude_model(vehicle)
    return lqr(A, B, Q, R)


#: Default position-loop gains (1/s^2, 1/s), NED x, y, z. Horizontal: natural frequency 1.2 rad/s, damping
#: 0.8, four times slower than the attitude loop the paper's K_c gives (4.8 rad/s in roll), so the
#: nested-loop separation holds. Vertical: 2 rad/s, critically damped (thrust acts directly).
DEFAULT_POS_KP = (1.44, 1.44, 4.0)
DEFAULT_POS_KD = (1.92, 1.92, 4.0)


@dataclass(frozen=True)
class Gains:
    """Gains of all three laws, in the units of the C flight code (``core/fc/oc_fc.h``).

    ``pos_kp``, ``pos_kd``: position loop (1/s^2, 1/s), per NED axis — the same law for PD (eq. 8, with
    errata E3) and Lyapunov (eq. 12, with E4): ``k1..k3 = pos_kp``, ``k4..k6 = pos_kd``.
    ``pd_kp``, ``pd_kd``: eq. (7) (N/rad, N s/rad; yaw N m/rad, N m s/rad).
    ``lyap_k_angle`` (k7..k9, 1/s^2), ``lyap_k_rate`` (k10..k12, 1/s): eq. (14).
    ``lqr_K``: 3 x 6, eq. (15).
    ``nl_k_angle`` (1/s^2), ``nl_k_rate`` (1/s): the geometric and quaternion laws' angular accelerations per
    unit attitude and rate error (core/fc/oc_fc.h); by default the Lyapunov constants, the same closed loop
    near hover.
    ``nl_accel_max`` (rad/s^2): the angular acceleration those laws shape their rate demand for far from the
    target (0: the laws as published); by default :data:`NL_ACCEL_SHARE` of :func:`attitude_authority`.
    ``pos_ki`` (1/s^3): the position loop's integral gain, used when integral action is on;
    ``integral_max_m_s2``: the bound on each axis' integral acceleration.
    """

    pos_kp: tuple[float, ...]
    pos_kd: tuple[float, ...]
    pd_kp: tuple[float, ...]
    pd_kd: tuple[float, ...]
    lyap_k_angle: tuple[float, ...]
    lyap_k_rate: tuple[float, ...]
    lqr_K: tuple[tuple[float, ...], ...]
    nl_k_angle: tuple[float, ...] = (0.0, 0.0, 0.0)
    nl_k_rate: tuple[float, ...] = (0.0, 0.0, 0.0)
    nl_accel_max: tuple[float, ...] = (0.0, 0.0, 0.0)
    pos_ki: tuple[float, ...] = (0.0, 0.0, 0.0)
    integral_max_m_s2: float = 2.0
    tilt_max_rad: float = math.radians(30.0)
    tilt_compensation: bool = True

    def to_dict(self) -> dict:
        return {
            "pos_kp": list(self.pos_kp),
            "pos_kd": list(self.pos_kd),
            "pd_kp": list(self.pd_kp),
            "pd_kd": list(self.pd_kd),
            "lyap_k_angle": list(self.lyap_k_angle),
            "lyap_k_rate": list(self.lyap_k_rate),
            "lqr_K": [list(r) for r in self.lqr_K],
            "nl_k_angle": list(self.nl_k_angle),
            "nl_k_rate": list(self.nl_k_rate),
            "nl_accel_max": list(self.nl_accel_max),
            "pos_ki": list(self.pos_ki),
            "integral_max_m_s2": self.integral_max_m_s2,
            "tilt_max_rad": self.tilt_max_rad,
            "tilt_compensation": self.tilt_compensation,
        }


def equivalent_gains(
    vehicle: Vehicle | str, lqr_result: LQRResult | None = None, pos_kp=DEFAULT_POS_KP, pos_kd=DEFAULT_POS_KD
) -> Gains:
    """Gains for the three laws that are equivalent on the linearised model (6): from the LQR gain
    (by default :func:`paper_lqr`), ``pd_kp = K[i, 2i]``, ``pd_kd = K[i, 2i+1]``, and the Lyapunov constants
    ``k_{7+i} = b_i pd_kp_i``, ``k_{10+i} = b_i pd_kd_i``, which the laws on the rotation take too; the
    position loop's integral gain from :func:`integral_gains`."""
    v = load_vehicle(vehicle)
    res = lqr_result or paper_lqr(v)
    K = np.array(res.K)
    K[np.abs(K) < ROUND_OFF * np.abs(K).max()] = 0.0  # the CARE's round-off where the design is decoupled
    b = attitude_gains_b(v)
    kp = np.array([K[i, 2 * i] for i in range(3)])
    kd = np.array([K[i, 2 * i + 1] for i in range(3)])
    return Gains(
        pos_kp=tuple(map(float, pos_kp)),
        pos_kd=tuple(map(float, pos_kd)),
        pd_kp=tuple(map(float, kp)),
        pd_kd=tuple(map(float, kd)),
        lyap_k_angle=tuple(map(float, b * kp)),
        lyap_k_rate=tuple(map(float, b * kd)),
        lqr_K=tuple(tuple(map(float, row)) for row in K),
        nl_k_angle=tuple(map(float, b * kp)),
        nl_k_rate=tuple(map(float, b * kd)),
        nl_accel_max=tuple(float(NL_ACCEL_SHARE * a) for a in attitude_authority(v)),
        pos_ki=integral_gains(pos_kp, pos_kd),
    )


#: The share of the vehicle's angular acceleration at hover thrust (:func:`attitude_authority`) that the laws
#: on the rotation plan their large-angle rate demand for: the rest is margin for the thrust and the other axes.
NL_ACCEL_SHARE = 0.5


def attitude_authority(vehicle: Vehicle | str) -> np.ndarray:
    """The largest angular acceleration (rad/s^2) about each body axis that the rotors can give at hover thrust
    with no torque about the other two, the smaller of the two directions: ``b_i max |U_{i+1}|`` over the
    squared speeds in their limits, a linear programme on the allocation's effectiveness
    (:func:`allocation_effectiveness`, fans vertical) solved by scipy's HiGHS. For the Omnicopter it is the
    fans' thrust (about 1 N each) on their arms: roughly 2 rad/s^2 in roll and pitch."""
    from scipy.optimize import linprog

    v = load_vehicle(vehicle)
    E = allocation_effectiveness(v)
    w_max = np.asarray(v.rotor_speed_max_rad_s, dtype=float) ** 2
    w_min = np.asarray(v.rotor_speed_min_rad_s, dtype=float) ** 2
    b = attitude_gains_b(v)
    out = np.zeros(3)
    for axis in range(3):
        best = np.inf
        for sign in (1.0, -1.0):
            others = [r for r in range(4) if r != axis + 1]
            rhs = np.zeros(3)
            rhs[0] = v.mass_kg * v.gravity_m_s2
            res = linprog(-sign * E[axis + 1], A_eq=E[others], b_eq=rhs, bounds=list(zip(w_min, w_max, strict=True)))
            best = min(best, -res.fun if res.status == 0 else 0.0)
        out[axis] = b[axis] * best
    return out


def integral_gains(pos_kp, pos_kd) -> tuple[float, ...]:
    """Integral gains (1/s^3) for a position loop ``kp, kd`` per axis: the PID's integral time four times its
    derivative time, ``T_i = 4 T_d`` (Ziegler and Nichols 1942; Astrom and Hagglund, *PID Controllers*, 1995),
    i.e. ``ki = kp / T_i = kp^2 / (4 kd)``. On the double integrator the loop ``s^3 + kd s^2 + kp s + ki``
    stays stable (``kd kp > ki`` for any ``kp, kd > 0``) and keeps the PD's poles nearly where they were: for
    the default vertical loop (kp = 4, kd = 4) the poles are -1, -0.38 and -2.62 (1/s), i.e. a steady offset
    decays with a 2.6 s time constant. An axis without damping (kd = 0) gets no integral."""
    return tuple(float(kp * kp / (4.0 * kd)) if kd > 0 else 0.0 for kp, kd in zip(pos_kp, pos_kd, strict=True))


def with_overrides(gains: Gains, **overrides) -> Gains:
    """A copy of ``gains`` with some fields replaced (lists become tuples)."""
    clean: dict[str, Any] = {
        k: (tuple(map(tuple, v)) if k == "lqr_K" else tuple(v) if isinstance(v, (list, tuple)) else v)
        for k, v in overrides.items()
    }
    return replace(gains, **clean)


def allocation_effectiveness(vehicle: Vehicle | str, fan_angles=None) -> np.ndarray:
    """The 4 x 5 matrix ``E_U`` with ``[U1, U2, U3, U4] = E_U Omega^2``, from the plant model's wrench
    effectiveness (evaluated by the C core): ``U1 = -f_z``, ``U2 = tau_x / l_roll``, ``U3 = tau_y / l_pitch``,
    ``U4 = tau_z``. For vertical fans this is section VI-B's relation row by row."""
    from . import model

    v = load_vehicle(vehicle)
    E = model.effectiveness(v, model.FANS_VERTICAL_RAD if fan_angles is None else fan_angles)
    l_roll, l_pitch = control_arms(v)
    E_U = np.vstack([-E[2], E[3] / l_roll, E[4] / l_pitch, E[5]])
    # cos(90 deg) and sin(180 deg) leave ~1e-17 relative round-off where the geometry has exact zeros
    E_U[np.abs(E_U) < ROUND_OFF * np.abs(E_U).max()] = 0.0
    return E_U


# ---- M2: the fans tilting --------------------------------------------------------------------------------

#: Bryson maxima of the M2 position design (per NED axis): position error (m), velocity error (m/s) and the
#: acceleration the loop may ask for it (m/s^2, i.e. force per unit mass). They give M1's bandwidth
#: (horizontal 1.26 rad/s, damping 0.95; vertical kp = kd = 4, as M1's), so that an M1-M2 comparison shows the
#: way of translating, not a faster loop; and a step of the paper's Fig. 3 (0.7 m) then asks for about what
#: the fans can give level (1.1 m/s^2 against their 1.2).
M2_POSITION_MAX_M = (0.25, 0.25, 0.1)
M2_VELOCITY_MAX_M_S = (0.25, 0.25, 0.1 * math.sqrt(2.0))
M2_ACCEL_MAX_M_S2 = (0.4, 0.4, 0.4)
#: Share of the fans' zero-attitude lateral capacity the M2 position loop gives them (the rest is headroom for
#: the servos' rate limit and the attitude loop's torques); beyond it the vehicle tilts.
M2_LATERAL_SHARE = 0.8


def m2_model(vehicle: Vehicle | str) -> tuple[np.ndarray, np.ndarray]:
    """The linearised fully-actuated model of M2 about hover: states as :func:`hover_model`
    (``[x, x', y, y', z, z', phi, phi', theta, theta', psi, psi']``), inputs
    ``[F_x, F_y, F_z, U2, U3, U4]`` with ``F`` the NED force demand beyond the weight (N).

    .. math::
        \\ddot x = F_x/m,\\quad \\ddot y = F_y/m,\\quad \\ddot z = F_z/m,\\quad
        \\ddot\\phi = b_1 U_2,\\ \\ddot\\theta = b_2 U_3,\\ \\ddot\\psi = b_3 U_4

    Unlike model (9) the tilt does not enter the translation: the flight code turns its NED force demand into
    body axes with the measured attitude (``R^T F``, core/fc/oc_fc.c), so the fans cancel the tilt's lateral
    component; the model is six decoupled double integrators (docs/controllers.md "M2").
    """
    v = load_vehicle(vehicle)
    A = np.zeros((12, 12))
    B = np.zeros((12, 6))
    for i in range(6):
        A[2 * i, 2 * i + 1] = 1.0
    for i in range(3):
        B[2 * i + 1, i] = 1.0 / v.mass_kg
    B[6:, 3:] = attitude_model(v)[1]
    return A, B


def m2_lqr(
    vehicle: Vehicle | str,
    position_max_m=M2_POSITION_MAX_M,
    velocity_max_m_s=M2_VELOCITY_MAX_M_S,
    accel_max_m_s2=M2_ACCEL_MAX_M_S2,
) -> LQRResult:
    """LQR on :func:`m2_model`: Bryson weights on the translation (``Q = diag(1/x_max^2, 1/v_max^2)`` per axis,
    ``R = 1/(m a_max)^2``), the paper's Q and R on the attitude (section IV-C), so that M1 and M2 differ only in
    how they translate."""
    v = load_vehicle(vehicle)
    A, B = m2_model(v)
    xq = []
    for p, vel in zip(position_max_m, velocity_max_m_s, strict=True):
        xq += [p, vel]
    Qt, Rt = bryson(xq, np.asarray(accel_max_m_s2, dtype=float) * v.mass_kg)
    Q = scipy.linalg.block_diag(Qt, PAPER_Q)
    R = scipy.linalg.block_diag(Rt, PAPER_R)
    return lqr(A, B, Q, R)


def m2_gains(vehicle: Vehicle | str, lqr_result: LQRResult | None = None) -> Gains:
    """Gains flown in M2: the position loop from :func:`m2_lqr`'s translational block (``kp = K[F_i, x_i] / m``,
    ``kd = K[F_i, x_i'] / m``), the attitude laws as in M1 (:func:`equivalent_gains` of the paper's design)."""
    v = load_vehicle(vehicle)
    K = (lqr_result or m2_lqr(v)).K
    kp = tuple(float(K[i, 2 * i]) / v.mass_kg for i in range(3))
    kd = tuple(float(K[i, 2 * i + 1]) / v.mass_kg for i in range(3))
    return equivalent_gains(v, pos_kp=kp, pos_kd=kd)


def tilt_effectiveness(vehicle: Vehicle | str) -> np.ndarray:
    """The constant 6 x 8 effectiveness of M2 (core/fc/oc_tilt_allocation.h): body ``(f, tau)`` per
    ``(Omega1^2, Omega2^2, x3, y3, x4, y4, x5, y5)`` with ``x = Omega^2 sin a`` (vertical) and
    ``y = Omega^2 cos a`` (radial, inward) of each fan. From the plant's wrench effectiveness (evaluated in C),
    which is linear in the fan's thrust axis ``d = cos(a) inward + sin(a) (-z_B)``: a fan's x column is its
    column at 90 deg, its y column its column at 0 deg."""
    from . import model

    v = load_vehicle(vehicle)
    vertical = model.effectiveness(v, (math.pi / 2,) * 3)
    radial = model.effectiveness(v, (0.0, 0.0, 0.0))
    E = np.zeros((6, 8))
    E[:, 0:2] = vertical[:, 0:2]
    for i in range(3):
        E[:, 2 + 2 * i] = vertical[:, 2 + i]
        E[:, 3 + 2 * i] = radial[:, 2 + i]
    # cos(90 deg) leaves ~1e-17 relative round-off where the geometry has exact zeros
    for col in range(8):
        scale = np.abs(E[:, col]).max()
        E[np.abs(E[:, col]) < ROUND_OFF * scale, col] = 0.0
    return E
