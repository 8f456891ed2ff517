"""A simulated planar LiDAR: ray casting against circles (vectorized, NumPy).

The sensor sits at a robot's position and casts ``n_rays`` rays at the angles
``alpha_r = 2 pi r / R`` (r = 0..R-1) from the robot's heading (Sec. 3.5.2, Fig. 3.48). Every
circle of the world (static obstacles, moving obstacles at their current position, the
discs of the other robots) is a target; a ray returns the distance to its first hit, or
``range_m`` when it hits nothing within the range (the convention of a clipped scan). The
reading of a ray that hits carries additive Gaussian noise of std ``noise_std_m`` (clipped to
[0, range_m]); a ray without a return is not noisy. A sensor inside a circle reads 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mamp.repro.errors import ParameterError, require_int_at_least, require_positive


@dataclass(frozen=True)
class LidarSpec:
    """Number of rays R, range d_max [m] and the std of the range noise [m]."""

    n_rays: int
    range_m: float
    noise_std_m: float = 0.0

    def __post_init__(self) -> None:
        require_int_at_least("n_rays", self.n_rays, 1)
        require_positive("range_m", self.range_m)
        if not (np.isfinite(self.noise_std_m) and self.noise_std_m >= 0):
            raise ParameterError(f"noise_std_m must be a finite number >= 0, got {self.noise_std_m!r}")

    @property
    def angles(self) -> np.ndarray:
        """``alpha_r`` [rad], relative to the heading, evenly over the full turn."""
        return 2 * np.pi * np.arange(self.n_rays) / self.n_rays


@dataclass(frozen=True)
class Scan:
    """One scan: the sensor's pose [x, y, theta] and the R ranges [m] at ``angles`` (relative)."""

    pose: np.ndarray
    angles: np.ndarray
    ranges: np.ndarray
    range_m: float

    @property
    def hits(self) -> np.ndarray:
        """Rays that returned within the range."""
        return self.ranges < self.range_m

    @property
    def directions(self) -> np.ndarray:
        """World-frame unit vectors of the rays (R, 2): ``R_z(theta) [cos alpha, sin alpha]``, Eq. (3.100)."""
        world = self.pose[2] + self.angles
        return np.column_stack([np.cos(world), np.sin(world)])


def _circles(centres: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    centres = np.asarray(centres, dtype=float).reshape(-1, 2)
    radii = np.asarray(radii, dtype=float).reshape(-1)
    if centres.shape[0] != radii.shape[0]:
        raise ParameterError(f"need one radius per circle centre, got {centres.shape[0]} centres and "
                             f"{radii.shape[0]} radii")
    if np.any(radii <= 0) or not np.all(np.isfinite(radii)):
        raise ParameterError(f"circle radii must be positive and finite, got {radii}")
    return centres, radii


def ray_distances(origins: np.ndarray, directions: np.ndarray, centres: np.ndarray, radii: np.ndarray,
                  max_range: float) -> np.ndarray:
    """Distance along each ray (origin o, unit direction d) to its first circle, capped at ``max_range``.

    Solves ``|o + t d - c|^2 = r^2`` for the smallest ``t >= 0`` over all circles at once:
    ``t = b - sqrt(b^2 - (|o - c|^2 - r^2))`` with ``b = d . (c - o)``; an origin inside a circle gives 0.
    ``origins`` (..., 2) broadcast against ``directions`` (..., 2); the result has their broadcast shape.
    """
    o = np.asarray(origins, dtype=float)[..., None, :]
    d = np.asarray(directions, dtype=float)[..., None, :]
    centres, radii = _circles(centres, radii)
    shape = np.broadcast_shapes(o.shape[:-2], d.shape[:-2])
    if centres.shape[0] == 0:
        return np.full(shape, float(max_range))
    rel = centres - o                                   # (..., n, 2)
    b = np.sum(rel * d, axis=-1)
    c = np.sum(rel * rel, axis=-1) - radii ** 2         # > 0 outside the circle
    disc = b * b - c
    with np.errstate(invalid="ignore"):
        t = b - np.sqrt(disc)
    hit = (disc >= 0) & (t >= 0)
    t = np.where(hit, t, np.inf)
    t = np.where(c <= 0, 0.0, t)                        # the origin is inside (or on) a circle
    return np.minimum(t.min(axis=-1), float(max_range))


def scan(pose: np.ndarray, spec: LidarSpec, centres: np.ndarray, radii: np.ndarray,
         rng: np.random.Generator | None = None) -> Scan:
    """One scan from ``pose`` against the circles; noise needs ``rng`` when ``noise_std_m > 0``."""
    pose = np.asarray(pose, dtype=float).reshape(3)
    angles = spec.angles
    world = pose[2] + angles
    directions = np.column_stack([np.cos(world), np.sin(world)])
    ranges = ray_distances(pose[:2], directions, centres, radii, spec.range_m)
    if spec.noise_std_m > 0:
        if rng is None:
            raise ParameterError("a noisy LiDAR (noise_std_m > 0) needs a random generator rng")
        hit = ranges < spec.range_m
        noisy = ranges + rng.normal(0.0, spec.noise_std_m, ranges.shape)
        ranges = np.where(hit, np.clip(noisy, 0.0, spec.range_m), ranges)
    return Scan(pose, angles, ranges, float(spec.range_m))
