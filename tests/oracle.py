"""Independent oracles of the paper's equations, written from the paper's text, not from the C core."""

import numpy as np

S30, C30 = np.sin(np.pi / 6), np.cos(np.pi / 6)


def r_rot(phi, theta, psi):
    """The paper's R_rot (section III), body -> inertial."""
    c, s = np.cos, np.sin
    return np.array(
        [
            [
                c(psi) * c(theta),
                c(psi) * s(theta) * s(phi) - s(psi) * c(phi),
                c(psi) * s(theta) * c(phi) + s(psi) * s(phi),
            ],
            [
                s(psi) * c(theta),
                s(psi) * s(theta) * s(phi) + c(psi) * c(phi),
                s(psi) * s(theta) * c(phi) - s(phi) * c(psi),
            ],
            [-s(theta), c(theta) * s(phi), c(theta) * c(phi)],
        ]
    )


def paper_force_B(v, W, angles):
    """Eq. (1) without R_rot: the body-frame force."""
    a, b, g = angles
    k1, k2 = v.central_thrust_coefficient_n_s2, v.fan_thrust_coefficient_n_s2
    W2 = np.asarray(W) ** 2
    return np.array(
        [
            k2 * (W2[2] * np.cos(a) - (W2[3] * np.cos(b) + W2[4] * np.cos(g)) * S30),
            k2 * (W2[4] * np.cos(g) - W2[3] * np.cos(b)) * C30,
            -k1 * (W2[0] + W2[1]) - k2 * (W2[2] * np.sin(a) + W2[3] * np.sin(b) + W2[4] * np.sin(g)),
        ]
    )


def paper_torque_B(v, W, angles, omega):
    """Eq. (2): F_i = kF2 Omega_i^2 are the fans' thrusts."""
    a, b, g = angles
    l, jp, km = v.arm_length_m, v.central_rotor_inertia_kg_m2, v.central_moment_coefficient_nm_s2
    F = v.fan_thrust_coefficient_n_s2 * np.asarray(W) ** 2
    W = np.asarray(W)
    return np.array(
        [
            (F[4] * np.sin(g) - F[3] * np.sin(b)) * l * C30 + jp * omega[1] * (W[0] - W[1]),
            (F[3] * np.sin(b) + F[4] * np.sin(g)) * l * S30 - F[2] * np.sin(a) * l + jp * omega[0] * (W[1] - W[0]),
            km * (W[0] ** 2 - W[1] ** 2),
        ]
    )


def paper_controls(v, W):
    """U1..U4 of sections IV-A and VI-B."""
    k1, k2, km = v.central_thrust_coefficient_n_s2, v.fan_thrust_coefficient_n_s2, v.central_moment_coefficient_nm_s2
    W2 = np.asarray(W) ** 2
    return np.array(
        [
            k1 * (W2[0] + W2[1]) + k2 * (W2[2] + W2[3] + W2[4]),
            k2 * (W2[4] - W2[3]),
            k2 * ((W2[3] + W2[4]) * S30 - W2[2]),
            km * (W2[0] - W2[1]),
        ]
    )


def crc_mcrf4xx(data: bytes) -> int:
    """CRC-16/MCRF4XX, MAVLink's X.25 checksum, bit by bit (reflected polynomial 0x8408, init 0xFFFF): independent
    of the byte-wise form in core/fc/oc_link.c (which omnicopter.sitl calls)."""
    crc = 0xFFFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ 0x8408 if crc & 1 else crc >> 1
    return crc
