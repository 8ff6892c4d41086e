"""Reference trajectories: position, velocity, acceleration, jerk (NED) and yaw as functions of time.

Each reference is exact in its derivatives (no numerical differencing), so the feedforward terms of the
position loop are consistent with the position they track.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np


def _smoothstep(u):
    """Minimum-jerk blend S(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1] with its first three derivatives (in u; the
    third is zero outside [0, 1], where S is constant)."""
    inside = (u >= 0.0) & (u <= 1.0)
    u = np.clip(u, 0.0, 1.0)
    s = u**3 * (10 - 15 * u + 6 * u**2)
    ds = 30 * u**2 * (1 - u) ** 2
    dds = 60 * u * (1 - u) * (1 - 2 * u)
    ddds = np.where(inside, 60 * (1 - 6 * u + 6 * u**2), 0.0)
    return s, ds, dds, ddds


@dataclass(frozen=True)
class ReferenceSamples:
    """Reference sampled at times ``t`` (n,): ``p``, ``v``, ``a``, ``j`` (jerk) (n, 3) NED, ``yaw`` (n,) rad."""

    t: np.ndarray
    p: np.ndarray
    v: np.ndarray
    a: np.ndarray
    yaw: np.ndarray
    j: np.ndarray

    def rows(self) -> np.ndarray:
        """(n, 13) rows ``p, v, a, yaw, j`` in the layout of the C runner (``OC_REF_NCOL``)."""
        return np.ascontiguousarray(np.column_stack([self.p, self.v, self.a, self.yaw, self.j]), dtype=np.float64)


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
        j = np.zeros((t.size, 3))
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
            s, ds, dds, ddds = _smoothstep((t[mask] - t0) / T)
            d = q1 - q0
            p[mask] = q0[:3] + np.outer(s, d[:3])
            v[mask] = np.outer(ds / T, d[:3])
            a[mask] = np.outer(dds / T**2, d[:3])
            j[mask] = np.outer(ddds / T**3, d[:3])
            yaw[mask] = q0[3] + s * d[3]
        return ReferenceSamples(t, p, v, a, yaw, j)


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
        s, ds, dds, ddds = _smoothstep(u)
        ds, dds, ddds = ds / self.ramp_s, dds / self.ramp_s**2, ddds / self.ramp_s**3
        gx, gy = self.radius_m * np.sin(w * tau), self.radius_m * (1 - np.cos(w * tau))
        dgx, dgy = self.radius_m * w * np.cos(w * tau), self.radius_m * w * np.sin(w * tau)
        ddgx, ddgy = -self.radius_m * w**2 * np.sin(w * tau), self.radius_m * w**2 * np.cos(w * tau)
        dddgx, dddgy = -self.radius_m * w**3 * np.cos(w * tau), -self.radius_m * w**3 * np.sin(w * tau)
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
        j = np.column_stack(
            [
                ddds * gx + 3 * dds * dgx + 3 * ds * ddgx + s * dddgx,
                ddds * gy + 3 * dds * dgy + 3 * ds * ddgy + s * dddgy,
                -self.climb_rate_m_s * dds,
            ]
        )
        return ReferenceSamples(t, p, v, a, np.full(t.size, self.yaw_rad), j)


# ---- minimum snap ----------------------------------------------------------------------------------
_DEGREE = 7  # snap is the 4th derivative: the optimum is a degree-7 spline, C6 at the interior waypoints


def _falling(k: int, d: int) -> float:
    """k (k-1) ... (k-d+1): the factor of the d-th derivative of u^k."""
    out = 1.0
    for i in range(d):
        out *= k - i
    return out


def _derivative_row(d: int, u: float, T: float) -> np.ndarray:
    """Row r with p^(d)(tau) = r . c for p(tau) = sum_k c_k (tau/T)^k at u = tau/T."""
    return np.array([_falling(k, d) * u ** (k - d) / T**d if k >= d else 0.0 for k in range(_DEGREE + 1)], dtype=float)


def _snap_cost_matrix(T: float) -> np.ndarray:
    """Q with int_0^T (p'''')^2 dtau = c^T Q c (normalised time u = tau/T)."""
    Q = np.zeros((_DEGREE + 1, _DEGREE + 1))
    for k in range(4, _DEGREE + 1):
        for m in range(4, _DEGREE + 1):
            Q[k, m] = _falling(k, 4) * _falling(m, 4) / (k + m - 7) / T**7
    return Q


def min_snap_coefficients(points: np.ndarray, durations: np.ndarray) -> np.ndarray:
    """The minimum-snap spline through ``points`` (n + 1, dims) with segment ``durations`` (n,), at rest
    (velocity, acceleration and jerk zero) at both ends.

    With polynomials of degree 7 and the position fixed at every waypoint, minimising the integral of the
    squared snap makes the derivatives 1..6 continuous at the interior waypoints (the Euler-Lagrange
    condition of the problem: the optimum's 8th derivative vanishes inside every segment), so the optimum is
    the unique solution of 8n linear equations: 4 + 4 end conditions and 2 + 6 per interior waypoint
    (Mellinger and Kumar 2011; Richter, Bry and Roy 2013 solve the same problem as a QP). Returns (n, 8,
    dims) coefficients in the normalised time u = tau / T_i of each segment.
    """
    pts = np.asarray(points, dtype=float)
    T = np.asarray(durations, dtype=float)
    n = len(T)
    N = 8 * n
    A = np.zeros((N, N))
    b = np.zeros((N, pts.shape[1]))
    row = 0
    for d in range(4):  # start: p = points[0], v = a = j = 0
        A[row, 0:8] = _derivative_row(d, 0.0, T[0])
        b[row] = pts[0] if d == 0 else 0.0
        row += 1
    for d in range(4):  # end: p = points[-1], at rest
        A[row, 8 * (n - 1) : 8 * n] = _derivative_row(d, 1.0, T[-1])
        b[row] = pts[-1] if d == 0 else 0.0
        row += 1
    for i in range(1, n):  # interior waypoint i between segments i - 1 and i
        A[row, 8 * (i - 1) : 8 * i] = _derivative_row(0, 1.0, T[i - 1])
        b[row] = pts[i]
        row += 1
        A[row, 8 * i : 8 * i + 8] = _derivative_row(0, 0.0, T[i])
        b[row] = pts[i]
        row += 1
        for d in range(1, 7):
            A[row, 8 * (i - 1) : 8 * i] = _derivative_row(d, 1.0, T[i - 1])
            A[row, 8 * i : 8 * i + 8] = -_derivative_row(d, 0.0, T[i])
            row += 1
    c = np.linalg.solve(A, b)
    return c.reshape(n, 8, pts.shape[1])


def min_snap_cost(coefficients: np.ndarray, durations: np.ndarray) -> float:
    """Sum over segments and dimensions of the integral of the squared snap."""
    return float(
        sum(np.einsum("kd,km,md->", c, _snap_cost_matrix(T), c) for c, T in zip(coefficients, durations, strict=True))
    )


def optimal_durations(points: np.ndarray, total_s: float, durations0: np.ndarray | None = None) -> np.ndarray:
    """Segment durations summing to ``total_s`` that minimise the total snap (the time allocation of
    Mellinger and Kumar 2011, there by gradient descent on the durations under the same constraint): here
    Nelder-Mead on their log-ratios (a softmax keeps them positive and their sum fixed), started from
    durations proportional to the square root of each segment's length, deterministic."""
    from scipy.optimize import minimize

    pts = np.asarray(points, dtype=float)
    n = len(pts) - 1
    if n == 1:
        return np.array([float(total_s)])
    if durations0 is None:
        length = np.sqrt(np.maximum(np.linalg.norm(np.diff(pts[:, :3], axis=0), axis=1), 1e-3))
        durations0 = total_s * length / length.sum()

    def split(z):
        e = np.exp(z - z.max())
        return total_s * e / e.sum()

    def cost(z):
        T = split(z)
        return math.log(min_snap_cost(min_snap_coefficients(pts, T), T) + 1e-300)

    res = minimize(
        cost,
        np.log(np.asarray(durations0, dtype=float)),
        method="Nelder-Mead",
        options={"xatol": 1e-6, "fatol": 1e-9, "maxiter": 400 * n},
    )
    return split(res.x)


@dataclass(frozen=True)
class MinSnap:
    """Minimum-snap reference from ``start`` (x, y, z, yaw_rad) at t = 0 through waypoints ``(t_s, x, y, z,
    yaw_rad)``, at rest at both ends, held at the last waypoint afterwards; yaw is splined with the position.

    ``time_allocation = "given"`` passes each waypoint at its time; ``"optimal"`` keeps only the last time (the
    total duration) and splits it between the segments to minimise the total snap (:func:`optimal_durations`).
    Position, velocity, acceleration and jerk are the spline's own derivatives.
    """

    start: tuple[float, float, float, float]
    points: tuple[tuple[float, float, float, float, float], ...]
    time_allocation: str = "given"

    @functools.cached_property
    def _spline(self) -> tuple[np.ndarray, np.ndarray]:
        pts = np.array([self.start] + [p[1:] for p in self.points], dtype=float)
        times = np.array([0.0] + [p[0] for p in self.points], dtype=float)
        durations = np.diff(times)
        if self.time_allocation == "optimal":
            durations = optimal_durations(pts, float(times[-1]), durations)
        return min_snap_coefficients(pts, durations), durations

    @property
    def durations(self) -> np.ndarray:
        """The segments' durations (s), as given or as allocated."""
        return self._spline[1].copy()

    def sample(self, t) -> ReferenceSamples:
        t = np.asarray(t, dtype=float)
        coeffs, durations = self._spline
        starts = np.concatenate([[0.0], np.cumsum(durations)])
        seg = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(durations) - 1)
        T = durations[seg]
        u = np.clip((t - starts[seg]) / T, 0.0, 1.0)
        held = (t < 0.0) | (t > starts[-1])
        out = []
        for d in range(4):
            k = np.arange(_DEGREE + 1)
            fac = np.array([_falling(int(kk), d) for kk in k])
            powers = np.where(k >= d, u[:, None] ** np.maximum(k - d, 0), 0.0) * fac / T[:, None] ** d
            val = np.einsum("nk,nkd->nd", powers, coeffs[seg])
            if d > 0:
                val[held] = 0.0
            out.append(val)
        p, v, a, j = out
        return ReferenceSamples(t, p[:, :3], v[:, :3], a[:, :3], p[:, 3], j[:, :3])
