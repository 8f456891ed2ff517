"""Desired trajectories of Sec. 3.4 consistent with the modified unicycle (Eq. 3.94).

A desired trajectory is designed for the wheel axle as an ordinary unicycle path: a lane
along a direction psi, travelled at a constant forward speed, with smooth lateral lane
changes (quintic smoothstep, so curvature and the desired angular velocity are
continuous); the desired heading is the tangent of the axle path, and the desired inputs
are its speed and turn rate. The controlled point, a metres ahead of the axle, is
``q = p + a (cos theta, sin theta)``. Differentiating gives
``q' = v (cos theta, sin theta) + a w (-sin theta, cos theta)``, which is Eq. (3.94) with
the same ``(v, w)``: the desired state ``[q, theta]`` and input ``[v, w]`` satisfy the
prediction model exactly (not only on straight segments). After ``duration`` the desired
pose holds (v = w = 0) at the end of the path.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mamp.repro.errors import ParameterError, require_positive


def smoothstep(xi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Quintic ``s = 10 xi^3 - 15 xi^4 + 6 xi^5`` on [0, 1] (clamped) and its first two derivatives in xi.

    s, s' and s'' are 0 at xi = 0 and s = 1, s' = s'' = 0 at xi = 1 (continuous curvature).
    """
    xi = np.clip(np.asarray(xi, dtype=float), 0.0, 1.0)
    s = xi ** 3 * (10 - 15 * xi + 6 * xi ** 2)
    ds = 30 * xi ** 2 * (1 - xi) ** 2
    dds = 60 * xi * (1 - xi) * (1 - 2 * xi)
    return s, ds, dds


@dataclass(frozen=True)
class LanePath:
    """The axle's desired path: ``p(t) = origin + speed min(t, T) e_psi + l(t) n_psi``.

    ``changes`` are lane changes ``(t_start_s, duration_s, shift_m)``: the lateral offset
    ``l`` moves by ``shift_m`` (positive to the left of the direction of travel) along a
    quintic smoothstep between ``t_start_s`` and ``t_start_s + duration_s``.
    """

    origin: tuple[float, float]
    heading_rad: float
    speed_mps: float
    changes: tuple[tuple[float, float, float], ...] = ()

    def __post_init__(self) -> None:
        origin = tuple(float(v) for v in self.origin)
        if len(origin) != 2:
            raise ParameterError(f"paths: origin must be [x, y], got {list(self.origin)}")
        object.__setattr__(self, "origin", origin)
        object.__setattr__(self, "heading_rad", float(self.heading_rad))
        require_positive("paths: speed_mps", self.speed_mps)
        changes = []
        for change in self.changes:
            if len(change) != 3:
                raise ParameterError(f"paths: a lane change is [t_start_s, duration_s, shift_m], got {list(change)}")
            t0, duration, shift = (float(v) for v in change)
            if t0 < 0:
                raise ParameterError(f"paths: a lane change starts at t >= 0, got t_start_s = {t0}")
            require_positive("paths: lane change duration_s", duration)
            changes.append((t0, duration, shift))
        changes.sort()
        for (a0, ad, _), (b0, _, _) in zip(changes, changes[1:]):
            if b0 < a0 + ad:
                raise ParameterError(f"paths: lane changes overlap in time ({a0} + {ad} s > {b0} s)")
        object.__setattr__(self, "changes", tuple(changes))

    def last_change_end(self) -> float:
        return max((t0 + d for t0, d, _ in self.changes), default=0.0)

    def axle(self, t: np.ndarray, duration: float) -> tuple[np.ndarray, ...]:
        """Along-track s, lateral l and their first and second time derivatives at times t."""
        t = np.asarray(t, dtype=float)
        moving = t < duration
        s = self.speed_mps * np.minimum(t, duration)
        ds = np.where(moving, self.speed_mps, 0.0)
        dds = np.zeros_like(t)
        l, dl, ddl = np.zeros_like(t), np.zeros_like(t), np.zeros_like(t)
        for t0, d, shift in self.changes:
            f, df, ddf = smoothstep((t - t0) / d)
            l, dl, ddl = l + shift * f, dl + shift * df / d, ddl + shift * ddf / d ** 2
        return s, ds, dds, l, dl, ddl


def desired(path: LanePath, t: np.ndarray, duration: float, a: float) -> tuple[np.ndarray, np.ndarray]:
    """Desired state ``[x, y, theta]`` of the controlled point (T, 3) and input ``[v, w]`` (T, 2) at times t.

    theta is the tangent of the axle path (kept at its last value while holding), v its
    speed and w = theta' (Sec. 3.4.1: heading along the tangent; Eq. 3.94 holds exactly).
    """
    require_positive("a", a)
    t = np.asarray(t, dtype=float)
    s, ds, dds, l, dl, ddl = path.axle(t, duration)
    psi = path.heading_rad
    e, n = np.array([np.cos(psi), np.sin(psi)]), np.array([-np.sin(psi), np.cos(psi)])
    p = np.asarray(path.origin) + s[:, None] * e + l[:, None] * n
    moving = t < duration
    # while holding the heading stays at the tangent at the end of the path
    _, ds_end, _, _, dl_end, _ = path.axle(np.array([duration * (1 - 1e-12)]), duration)
    ds_h, dl_h = np.where(moving, ds, ds_end[0]), np.where(moving, dl, dl_end[0])
    theta = psi + np.arctan2(dl_h, ds_h)
    speed2 = ds ** 2 + dl ** 2
    v = np.sqrt(speed2)
    w = np.where(moving, (ds * ddl - dl * dds) / np.where(speed2 > 0, speed2, 1.0), 0.0)
    q = p + a * np.column_stack([np.cos(theta), np.sin(theta)])
    return np.column_stack([q, theta]), np.column_stack([v, w])


def desired_all(paths: Sequence[LanePath], t: np.ndarray, duration: float, a: float) -> tuple[np.ndarray, np.ndarray]:
    """The m robots' desired states (T, m, 3) and inputs (T, m, 2), Eq. (3.91)."""
    out = [desired(path, t, duration, a) for path in paths]
    return np.stack([x for x, _ in out], axis=1), np.stack([u for _, u in out], axis=1)


def start_states(paths: Sequence[LanePath], lateral: Sequence[float], duration: float, a: float) -> np.ndarray:
    """Initial states (m, 3): the axle ``lateral`` m to the left of its desired start, desired heading."""
    x0, _ = desired_all(paths, np.zeros(1), duration, a)
    x0 = x0[0].copy()
    for i, (path, offset) in enumerate(zip(paths, lateral)):
        n = np.array([-np.sin(path.heading_rad), np.cos(path.heading_rad)])
        x0[i, :2] += float(offset) * n
    return x0
