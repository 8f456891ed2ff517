"""Random fields of static circular obstacles between a start and a goal (campaign support, beyond the dissertation).

Shared by the campaigns of the studies whose scenarios place circles by hand (Secs 3.4, 3.5): a seeded
draw of circles in a corridor around the segment from start to goal, so that most of them cut the straight
path and the controller has to go around. Pure functions of their arguments and a numpy Generator.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mamp.repro.errors import ParameterError


@dataclass(frozen=True)
class CorridorField:
    """How circles are drawn: count, radii, how far from the straight path, and the gaps they keep.

    A circle's centre is ``start + s (goal - start) + l n`` with ``s ~ U(0, 1)``, ``l ~ U(-half_width_m,
    half_width_m)`` (n: the unit normal) and radius ``~ U(radius_min_m, radius_max_m)``; it is kept when its
    edge is at least ``end_clearance_m`` from the start and from the goal and at least ``gap_m`` from every
    circle kept before (rejection sampling, at most ``attempts`` draws per circle: a crowded field may hold
    fewer than drawn, the run records how many).
    """

    count_min: int
    count_max: int
    radius_min_m: float
    radius_max_m: float
    half_width_m: float
    end_clearance_m: float
    gap_m: float
    attempts: int = 200

    def __post_init__(self) -> None:
        if not 1 <= int(self.count_min) <= int(self.count_max):
            raise ParameterError(f"count_min, count_max must satisfy 1 <= count_min <= count_max, got "
                                 f"{self.count_min}, {self.count_max}")
        if not 0 < float(self.radius_min_m) <= float(self.radius_max_m):
            raise ParameterError(f"radius_min_m, radius_max_m must satisfy 0 < min <= max, got "
                                 f"{self.radius_min_m}, {self.radius_max_m}")
        for name in ("half_width_m", "end_clearance_m", "gap_m"):
            if not (np.isfinite(getattr(self, name)) and getattr(self, name) >= 0):
                raise ParameterError(f"{name} must be a finite number >= 0, got {getattr(self, name)}")
        if int(self.attempts) < 1:
            raise ParameterError(f"attempts must be >= 1, got {self.attempts}")


def corridor_obstacles(rng: np.random.Generator, start, goal, field: CorridorField) -> np.ndarray:
    """Circles ``[x, y, r]`` (k, 3) drawn as :class:`CorridorField` says, between ``start`` and ``goal`` (x, y)."""
    a, b = np.asarray(start, dtype=float)[:2], np.asarray(goal, dtype=float)[:2]
    length = float(np.linalg.norm(b - a))
    if length <= 0:
        raise ParameterError("start and goal must differ")
    along = (b - a) / length
    normal = np.array([-along[1], along[0]])
    wanted = int(rng.integers(field.count_min, field.count_max + 1))
    kept: list[tuple[float, float, float]] = []
    for _ in range(wanted):
        for _ in range(field.attempts):
            centre = a + rng.uniform(0.0, 1.0) * (b - a) + rng.uniform(-field.half_width_m, field.half_width_m) * normal
            radius = float(rng.uniform(field.radius_min_m, field.radius_max_m))
            if min(np.linalg.norm(centre - a), np.linalg.norm(centre - b)) - radius < field.end_clearance_m:
                continue
            if any(np.hypot(centre[0] - x, centre[1] - y) < radius + r + field.gap_m for x, y, r in kept):
                continue
            kept.append((float(centre[0]), float(centre[1]), radius))
            break
    return np.array(kept, dtype=float).reshape(-1, 3)


def segment_cuts(obstacles: np.ndarray, start, goal, margin: float = 0.0) -> int:
    """How many circles the straight segment from ``start`` to ``goal`` comes closer to than ``r + margin``
    (with ``margin`` the robot's radius: the circles that block the straight path of the robot's disc)."""
    a, b = np.asarray(start, dtype=float)[:2], np.asarray(goal, dtype=float)[:2]
    d = b - a
    count = 0
    for x, y, r in np.asarray(obstacles, dtype=float).reshape(-1, 3):
        s = np.clip(np.dot(np.array([x, y]) - a, d) / np.dot(d, d), 0.0, 1.0)
        count += int(np.linalg.norm(a + s * d - np.array([x, y])) < r + margin)
    return count
