"""The UAV model, the tracking law with collision avoidance and its Lyapunov function.

Double integrator ``m x_i'' = u_i`` (Eq. 3.114); potential ``V_ij = r_ij + a / r_ij``
(Eq. 3.115); the law ``u_i = -K1 s_i + m x_t'' - K2 h_i`` with ``s_i = e_i + Lambda e_i'``
(Eq. 3.116-3.117) and ``h_i = sum_j grad V_ij`` (Eq. 3.118); the Lyapunov function H
(Eq. 3.122) and its derivative (Eq. 3.123). Positions are arrays of shape (N, 3).
The ground target is the shared unicycle (:mod:`mamp.robots.unicycle`).
"""

from __future__ import annotations

import numpy as np

from mamp.robots.unicycle import step_exact
from mamp.uav.settings import Gains, TargetProfile


def pair_vectors(positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``r_ij = x_i - x_j`` (N, N, 3) and ``r_ij = ||r_ij||`` (N, N), with r_ii = inf."""
    diff = positions[:, None, :] - positions[None, :, :]
    dist = np.linalg.norm(diff, axis=-1)
    np.fill_diagonal(dist, np.inf)
    return diff, dist


def potential(r: np.ndarray | float, a: float) -> np.ndarray | float:
    """``V_ij = r_ij + a / r_ij``, Eq. (3.115)."""
    return r + a / r


def potential_gradient_sum(positions: np.ndarray, a: float) -> np.ndarray:
    """``h_i = sum_{j != i} (1 - a / r_ij^2) p_ij`` with ``p_ij = r_ij / r_ij``, Eq. (3.118).

    This is ``grad_{x_i}`` of ``sum_j V_ij``; its negative repels below ``r = sqrt(a)``.
    """
    diff, dist = pair_vectors(positions)
    weight = (1.0 - a / dist**2) / dist  # zero on the diagonal (dist = inf)
    return np.einsum("ij,ijk->ik", weight, diff)


def control(e: np.ndarray, e_dot: np.ndarray, positions: np.ndarray, target_acc: np.ndarray,
            gains: Gains) -> np.ndarray:
    """``u_i = -K1 (e_i + Lambda e_i') + m x_t'' - K2 h_i``, Eq. (3.116)-(3.118).

    The published script's ``m x_t'' - k1 e - k2 e' - k3 grad V`` is the same law with
    ``lam = k2 / k1`` and ``K2 = k3`` (:meth:`Gains.from_script`).
    """
    s = e + gains.lam * e_dot  # Eq. (3.117)
    return -gains.k1 * s + gains.m * target_acc[None, :] - gains.k2 * potential_gradient_sum(positions, gains.a)


def lyapunov(e: np.ndarray, e_dot: np.ndarray, positions: np.ndarray, gains: Gains) -> float:
    """H of Eq. (3.122), with the kinetic term weighted by the mass.

    ``H = 1/2 k2 sum_i sum_{j != i} V_ij + 1/2 sum_i (m e_i'.e_i' + e_i' K1 e_i)``; the
    dissertation sets m = 1 ("without loss of generality"), where both coincide; with the
    mass weight Eq. (3.123) holds for any m (errata).
    """
    _, dist = pair_vectors(positions)
    off = ~np.eye(len(positions), dtype=bool)
    pot = 0.5 * gains.k2 * float(np.sum(potential(dist[off], gains.a)))
    return pot + 0.5 * float(np.sum(gains.m * e_dot**2 + gains.k1 * e**2))


def lyapunov_rate(e_dot: np.ndarray, gains: Gains) -> float:
    """``H' = -sum_i e_i' Lambda K1 e_i'``, Eq. (3.123)."""
    return -gains.lam * gains.k1 * float(np.sum(e_dot**2))


def distance_lower_bound(h0: float, n_active: int, gains: Gains) -> float:
    """Smallest r_ij allowed by ``H(t) <= H(t0)`` (Eq. 3.122-3.123).

    Every other pair holds ``V >= 2 sqrt(a)``, so ``k2 (r + a / r) <= H0 - k2 (P - 1) 2 sqrt(a)``
    with P pairs; the smaller root of ``r^2 - c r + a = 0`` bounds r from below.
    """
    pairs = n_active * (n_active - 1) // 2
    c = (h0 - gains.k2 * (pairs - 1) * 2.0 * np.sqrt(gains.a)) / gains.k2
    disc = c * c - 4.0 * gains.a
    if disc < 0:  # H0 below what one pair can hold: the bound is sqrt(a) (cannot happen for a true H0)
        return float(np.sqrt(gains.a))
    return float((c - np.sqrt(disc)) / 2.0)


class GroundTarget:
    """The ground robot: a unicycle (Eq. 3.23) at constant speed, omega piecewise constant.

    The UAVs are given its position, velocity and acceleration at time t, never its plan.
    The state at t is the exact unicycle solution (:func:`step_exact`) from the start of
    the current segment.
    """

    def __init__(self, profile: TargetProfile) -> None:
        self.speed = profile.speed_mps
        self.omegas = np.deg2rad([w for _, w in profile.segments])
        durations = np.array([d for d, _ in profile.segments])
        self.starts = np.concatenate([[0.0], np.cumsum(durations)[:-1]])
        x, y, theta = profile.start
        states = [np.array([x, y, np.deg2rad(theta)])]
        for duration, omega in zip(durations[:-1], self.omegas[:-1]):
            states.append(step_exact(states[-1], np.array([self.speed, omega]), float(duration)))
        self.segment_states = np.array(states)

    def breakpoints(self, until: float) -> list[float]:
        """Times where the turn rate (and so the acceleration) jumps, inside (0, until)."""
        return [float(t) for t in self.starts[1:] if 0.0 < t < until]

    def segment(self, t: float) -> int:
        return int(np.searchsorted(self.starts, t, side="right") - 1)

    def pose(self, t: float) -> np.ndarray:
        """``[x, y, theta]`` at time t."""
        k = self.segment(t)
        tau = t - self.starts[k]
        if tau <= 0.0:
            return self.segment_states[k].copy()
        return step_exact(self.segment_states[k], np.array([self.speed, self.omegas[k]]), tau)

    def kinematics(self, t: float, segment: int | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """Position, velocity, acceleration (3-vectors, z = 0) and heading at t.

        ``segment`` forces the segment (for the one-sided value at a breakpoint).
        """
        k = self.segment(t) if segment is None else segment
        tau = t - self.starts[k]
        state = self.segment_states[k]
        if tau > 0.0:
            state = step_exact(state, np.array([self.speed, self.omegas[k]]), tau)
        elif tau < 0.0:
            raise ValueError("segment starts after t")
        theta = float(state[2])
        direction = np.array([np.cos(theta), np.sin(theta), 0.0])
        normal = np.array([-np.sin(theta), np.cos(theta), 0.0])
        position = np.array([state[0], state[1], 0.0])
        return position, self.speed * direction, self.speed * self.omegas[k] * normal, theta
