"""Potential fields with circular obstacles and their analytic gradients (Sec. 3.2.2).

- :class:`NavigationFunction`: Rimon and Koditschek (1992) on a disk,
  ``psi = gamma / (gamma^kappa + beta)^(1/kappa)`` with ``gamma = ||x||^2``,
  ``beta = beta_0 prod_i beta_i``, ``beta_0 = R^2 - ||x||^2``, ``beta_i = ||x - c_i||^2 - r_i^2``;
  ``psi = 0`` at the target, ``1`` on every boundary.
- :class:`AttractiveRepulsive`: Khatib (1985) in the plane,
  ``U = k_a ||x||^2 / 2 + sum_i eta / 2 (1 / d_i - 1 / d_0)^2`` for ``d_i < d_0``,
  ``d_i = ||x - c_i|| - r_i``; ``||grad U|| -> infinity`` at an obstacle.

``value_and_gradient(x, y)`` works on scalars or arrays. Clearance is the distance to
the nearest obstacle or boundary (negative inside).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mamp.quaternion.settings import FieldSettings


@dataclass(frozen=True)
class Obstacles:
    """Circular obstacles (centres (n, 2) and radii (n,), m) and an optional disk boundary."""

    centres: np.ndarray
    radii: np.ndarray
    boundary_radius: float | None

    def clearance(self, x, y):
        """Distance from ``(x, y)`` to the nearest obstacle or the boundary [m]."""
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        dx = x[..., None] - self.centres[:, 0]
        dy = y[..., None] - self.centres[:, 1]
        d = (np.hypot(dx, dy) - self.radii).min(axis=-1) if len(self.radii) else np.full(x.shape, np.inf)
        if self.boundary_radius is not None:
            d = np.minimum(d, self.boundary_radius - np.hypot(x, y))
        return d


@dataclass(frozen=True)
class NavigationFunction:
    """Rimon-Koditschek navigation function on a disk with circular obstacles."""

    obstacles: Obstacles
    kappa: float

    def value_and_gradient(self, x, y):
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        ob = self.obstacles
        gamma = x * x + y * y
        dx = x[..., None] - ob.centres[:, 0]
        dy = y[..., None] - ob.centres[:, 1]
        b_i = dx * dx + dy * dy - ob.radii**2                      # (..., n)
        b_0 = ob.boundary_radius**2 - gamma
        factors = np.concatenate([b_0[..., None], b_i], axis=-1)    # (..., n + 1)
        gx_f = np.concatenate([-2 * x[..., None], 2 * dx], axis=-1)
        gy_f = np.concatenate([-2 * y[..., None], 2 * dy], axis=-1)
        beta = np.prod(factors, axis=-1)
        # product rule: d beta = sum_k d f_k prod_{j != k} f_j (no division by a vanishing factor)
        ones = np.ones(factors.shape[:-1] + (1,))
        prefix = np.concatenate([ones, np.cumprod(factors[..., :-1], axis=-1)], axis=-1)
        suffix = np.concatenate([np.cumprod(factors[..., :0:-1], axis=-1)[..., ::-1], ones], axis=-1)
        others = prefix * suffix
        beta_x = np.sum(gx_f * others, axis=-1)
        beta_y = np.sum(gy_f * others, axis=-1)
        k = self.kappa
        base = gamma**k + beta
        psi = gamma * base ** (-1.0 / k)
        # d psi = d gamma base^(-1/k) - gamma / k base^(-1/k - 1) (k gamma^(k-1) d gamma + d beta)
        common = base ** (-1.0 / k - 1.0)
        gxg, gyg = 2 * x, 2 * y
        grad_x = gxg * base ** (-1.0 / k) - gamma / k * common * (k * gamma ** (k - 1) * gxg + beta_x)
        grad_y = gyg * base ** (-1.0 / k) - gamma / k * common * (k * gamma ** (k - 1) * gyg + beta_y)
        return psi, grad_x, grad_y


@dataclass(frozen=True)
class AttractiveRepulsive:
    """Khatib's attractive-repulsive field (FIRAS repulsion) with circular obstacles."""

    obstacles: Obstacles
    attraction: float
    repulsion: float
    influence: float

    def value_and_gradient(self, x, y):
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        ob = self.obstacles
        dx = x[..., None] - ob.centres[:, 0]
        dy = y[..., None] - ob.centres[:, 1]
        dist = np.hypot(dx, dy)
        d = dist - ob.radii
        inside = d < self.influence
        safe_d = np.where(inside, d, self.influence)
        excess = np.where(inside, 1.0 / safe_d - 1.0 / self.influence, 0.0)
        u = 0.5 * self.attraction * (x * x + y * y) + 0.5 * self.repulsion * np.sum(excess**2, axis=-1)
        # d/dx [eta/2 (1/d - 1/d0)^2] = -eta (1/d - 1/d0) / d^2 * (x - c) / ||x - c||
        weight = -self.repulsion * excess / safe_d**2 / dist
        grad_x = self.attraction * x + np.sum(weight * dx, axis=-1)
        grad_y = self.attraction * y + np.sum(weight * dy, axis=-1)
        return u, grad_x, grad_y


def obstacles_from(settings: FieldSettings) -> Obstacles:
    array = np.array(settings.obstacles, dtype=float).reshape(-1, 3)
    return Obstacles(array[:, :2].copy(), array[:, 2].copy(), settings.boundary_radius_m)


def build_field(settings: FieldSettings) -> NavigationFunction | AttractiveRepulsive:
    """The field the settings describe."""
    obstacles = obstacles_from(settings)
    if settings.type == "navigation":
        return NavigationFunction(obstacles, settings.kappa)
    return AttractiveRepulsive(obstacles, settings.attraction, settings.repulsion, settings.influence_m)
