"""Reference trajectories: position, velocity, acceleration (NED) and yaw as functions of time.

Each reference is exact in its derivatives (no numerical differencing), so the feedforward terms of the
position loop are consistent with the position they track.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def _smoothstep(u):
    """Minimum-jerk blend S(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1] with its first two derivatives (in u)."""
    u = np.clip(u, 0.0, 1.0)
    s = u**3 * (10 - 15 * u + 6 * u**2)
    ds = 30 * u**2 * (1 - u) ** 2
    dds = 60 * u * (1 - u) * (1 - 2 * u)
    return s, ds, dds


@dataclass(frozen=True)
class ReferenceSamples:
    """Reference sampled at times ``t`` (n,): ``p``, ``v``, ``a`` (n, 3) NED, ``yaw`` (n,) rad."""

    t: np.ndarray
    p: np.ndarray
    v: np.ndarray
    a: np.ndarray
    yaw: np.ndarray

    def rows(self) -> np.ndarray:
        """(n, 10) rows ``p, v, a, yaw`` in the layout of the C runner (``OC_REF_NCOL``)."""
        return np.ascontiguousarray(np.column_stack([self.p, self.v, self.a, self.yaw]), dtype=np.float64)


@dataclass(frozen=True)
class Waypoints:
    """Piecewise reference through waypoints ``(t_s, x, y, z, yaw_rad)``.

    The reference starts at ``start`` (position and yaw). With ``interpolation = "step"`` each waypoint is a
    set-point from its time on (the paper's point-to-point task); with ``"min-jerk"`` the reference moves from
    ``start`` at t = 0 to each waypoint in turn along the minimum-jerk quintic, at rest at every waypoint,
    arriving at its time.
    """

    start: tuple[float, float, float, float]
    points: tuple[tuple[float, float, float, float, float], ...]
    interpolation: str = "step"

    def sample(self, t) -> ReferenceSamples:
        t = np.asarray(t, dtype=float)
        t_start = 0.0 if self.interpolation == "min-jerk" else -np.inf
        knots = [(t_start, *self.start)] + [tuple(p) for p in self.points]
        p = np.empty((t.size, 3))
        v = np.zeros((t.size, 3))
        a = np.zeros((t.size, 3))
        yaw = np.empty(t.size)
        p[:] = self.start[:3]
        yaw[:] = self.start[3]
        for (t0, *k0), (t1, *k1) in zip(knots[:-1], knots[1:], strict=True):
            q0, q1 = np.array(k0), np.array(k1)
            if self.interpolation == "step" or not np.isfinite(t0) or t1 <= t0:
                mask = t >= t1
                p[mask], yaw[mask] = q1[:3], q1[3]
                continue
            mask = t >= t0
            T = t1 - t0
            s, ds, dds = _smoothstep((t[mask] - t0) / T)
            d = q1 - q0
            p[mask] = q0[:3] + np.outer(s, d[:3])
            v[mask] = np.outer(ds / T, d[:3])
            a[mask] = np.outer(dds / T**2, d[:3])
            yaw[mask] = q0[3] + s * d[3]
        return ReferenceSamples(t, p, v, a, yaw)


@dataclass(frozen=True)
class Helix:
    """A climbing circle, blended in smoothly: with ``S`` the minimum-jerk ramp over ``[start_s, start_s +
    ramp_s]``,

    .. math::
        x = c_x + S r \\sin\\omega\\tau,\\quad y = c_y + S r (1 - \\cos\\omega\\tau),\\quad
        z = c_z - \\dot h \\int_0^t S\\,dt, \\qquad \\tau = t - t_s

    so that position, velocity and acceleration are continuous from rest at the centre.
    """

    center_m: tuple[float, float, float]
    radius_m: float
    period_s: float
    climb_rate_m_s: float
    start_s: float
    ramp_s: float
    yaw_rad: float = 0.0

    def sample(self, t) -> ReferenceSamples:
        t = np.asarray(t, dtype=float)
        w = 2 * np.pi / self.period_s
        tau = np.maximum(t - self.start_s, 0.0)
        u = tau / self.ramp_s
        s, ds, dds = _smoothstep(u)
        ds, dds = ds / self.ramp_s, dds / self.ramp_s**2
        gx, gy = self.radius_m * np.sin(w * tau), self.radius_m * (1 - np.cos(w * tau))
        dgx, dgy = self.radius_m * w * np.cos(w * tau), self.radius_m * w * np.sin(w * tau)
        ddgx, ddgy = -self.radius_m * w**2 * np.sin(w * tau), self.radius_m * w**2 * np.cos(w * tau)
        uc = np.clip(u, 0.0, 1.0)
        integral_s = np.where(
            u < 1.0, self.ramp_s * uc**4 * (2.5 - 3 * uc + uc**2), self.ramp_s * 0.5 + tau - self.ramp_s
        )
        cx, cy, cz = self.center_m
        p = np.column_stack([cx + s * gx, cy + s * gy, cz - self.climb_rate_m_s * integral_s])
        v = np.column_stack([ds * gx + s * dgx, ds * gy + s * dgy, -self.climb_rate_m_s * s])
        a = np.column_stack(
            [dds * gx + 2 * ds * dgx + s * ddgx, dds * gy + 2 * ds * dgy + s * ddgy, -self.climb_rate_m_s * ds]
        )
        return ReferenceSamples(t, p, v, a, np.full(t.size, self.yaw_rad))
