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
    """Number of rays R, range d_max [m] and the std of the range noise [m].

    Parameters
    ----------
    n_rays : int
        R, >= 1.
    range_m : float
        d_max [m], > 0.
    noise_std_m : float, optional
        Std of the Gaussian noise on a ray that hits [m], >= 0.

    Raises
    ------
    ParameterError
        A value out of its domain.

    Examples
    --------
    >>> from mamp.robots.lidar import LidarSpec
    >>> LidarSpec(n_rays=4, range_m=5.0).angles.round(4).tolist()
    [0.0, 1.5708, 3.1416, 4.7124]
    """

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
    """One scan: the sensor's pose [x, y, theta] and the R ranges [m] at ``angles`` (relative).

    Made by :func:`scan`.

    Parameters
    ----------
    pose : numpy.ndarray
        The sensor's pose [x, y, theta] (3,).
    angles : numpy.ndarray
        The rays' angles relative to the heading (R,) [rad].
    ranges : numpy.ndarray
        The readings (R,) [m]; ``range_m`` where a ray hits nothing.
    range_m : float
        d_max [m].

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.lidar import LidarSpec, scan
    >>> reading = scan(np.zeros(3), LidarSpec(4, 5.0), centres=np.array([[2.0, 0.0]]), radii=np.array([0.5]))
    >>> reading.ranges.tolist(), reading.hits.tolist()
    ([1.5, 5.0, 5.0, 5.0], [True, False, False, False])
    """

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

    Parameters
    ----------
    origins : array_like
        Ray origins (..., 2).
    directions : array_like
        Unit directions (..., 2).
    centres : array_like
        Circle centres (n, 2).
    radii : array_like
        Their radii (n,), > 0.
    max_range : float
        The cap [m].

    Returns
    -------
    numpy.ndarray
        The distances, of the broadcast shape of origins and directions without the last axis.

    Raises
    ------
    ParameterError
        Not one radius per centre, or a radius not positive or not finite.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.lidar import ray_distances
    >>> ray_distances(np.zeros(2), np.array([[1.0, 0.0], [0.0, 1.0]]), np.array([[2.0, 0.0]]), np.array([0.5]),
    ...               5.0).tolist()
    [1.5, 5.0]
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
    """One scan from ``pose`` against the circles; noise needs ``rng`` when ``noise_std_m > 0``.

    Parameters
    ----------
    pose : array_like
        The sensor's pose [x, y, theta].
    spec : LidarSpec
        The sensor.
    centres : array_like
        Circle centres (n, 2).
    radii : array_like
        Their radii (n,).
    rng : numpy.random.Generator or None, optional
        The noise's generator.

    Returns
    -------
    Scan
        The readings.

    Raises
    ------
    ParameterError
        A noisy sensor without ``rng``, or bad circles (:func:`ray_distances`).

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.robots.lidar import LidarSpec, scan
    >>> spec = LidarSpec(4, 5.0, noise_std_m=0.01)
    >>> reading = scan(np.zeros(3), spec, np.array([[2.0, 0.0]]), np.array([0.5]), np.random.default_rng(0))
    >>> bool(abs(reading.ranges[0] - 1.5) < 0.05), reading.ranges[1:].tolist()   # no noise without a return
    (True, [5.0, 5.0, 5.0])
    """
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
