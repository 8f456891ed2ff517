"""Campaigns of Sec. 3.2 (beyond the dissertation): many seeded random starts and obstacle fields.

``random_pose``: Eq. (3.29)-(3.30) without obstacles from a random pose (rho0, alpha0,
theta0 uniform): convergence and the time to reach the tolerance. ``obstacle_field``: Eq. (3.44)
with a navigation function or the attractive-repulsive field, in the polar or gradient reading
of alpha, among a random field of circular obstacles from a random start: convergence,
collisions, minimum clearance and whether the path is the obstacle-free one (the invariant
``rho |sin beta|^p`` of the obstacle-free law, Sec. 3.2 finding). A seed draws the same pose and
obstacles for every variant, so fields and readings are compared on the same problems.
Parameters come from ``campaigns.<name>.params`` (workflow/config/config.yaml).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from mamp.quaternion.settings import FIELDS, READINGS, AvoidanceSettings, Case, PositionSettings, check_gains
from mamp.quaternion.simulation import simulate_avoidance, simulate_position
from mamp.repro.campaign import Runner
from mamp.repro.errors import ParameterError, require_int_at_least, require_positive
from mamp.repro.params import Integrator, from_params


@dataclass(frozen=True)
class RandomPose:
    """Eq. (3.29)-(3.30) from a random pose: rho0 uniform in [rho_min_m, rho_max_m], alpha0 and theta0 uniform."""

    k_v: float
    k_w: float
    rho_min_m: float
    rho_max_m: float
    duration_s: float
    samples: int
    rho_tolerance_m: float
    integrator: Integrator

    def __post_init__(self) -> None:
        check_gains(self.k_v, self.k_w)
        require_positive("rho_min_m", self.rho_min_m)
        if not self.rho_max_m > self.rho_min_m:
            raise ParameterError(f"rho_max_m = {self.rho_max_m} must exceed rho_min_m = {self.rho_min_m}")
        require_positive("duration_s", self.duration_s)
        require_int_at_least("samples", self.samples, 2)
        require_positive("rho_tolerance_m", self.rho_tolerance_m)
        object.__setattr__(self, "integrator", self.integrator if isinstance(self.integrator, Integrator)
                           else Integrator(**self.integrator))


def draw_pose(rng: np.random.Generator, rho_min: float, rho_max: float) -> tuple[float, float, float]:
    """A pose (x [m], y [m], theta [deg]): rho uniform in [rho_min, rho_max], polar angle and heading uniform."""
    rho = rng.uniform(rho_min, rho_max)
    alpha, theta = rng.uniform(-math.pi, math.pi, 2)
    return float(rho * math.cos(alpha)), float(rho * math.sin(alpha)), float(math.degrees(theta))


def first_below(t: np.ndarray, values: np.ndarray, level: float) -> float:
    """The first sample time at which ``values`` is below ``level``; NaN if never."""
    below = np.nonzero(values < level)[0]
    return float(t[below[0]]) if below.size else float("nan")


def run_random_pose(params: Mapping[str, Any], seed: int) -> dict[str, Any]:
    s = from_params(RandomPose, params)
    x, y, heading = draw_pose(np.random.default_rng(seed), s.rho_min_m, s.rho_max_m)
    position = PositionSettings(cases=(Case("r", x, y, heading, s.k_v, s.k_w),), duration_s=s.duration_s,
                                samples=s.samples, rho_tolerance_m=s.rho_tolerance_m, divergence_factor=10.0,
                                beta_monotone_tolerance_rad=1e-6, integrator=s.integrator)
    result = simulate_position(position)
    rho = np.hypot(result.arrays["state"][:, 0], result.arrays["state"][:, 1])
    m = result.metrics
    return {"converged": m["converged_count"] == 1, "beta_monotone": bool(
        (m["beta_monotone_fraction_negative"] if s.k_v < 0 else m["beta_monotone_fraction_positive"]) == 1.0),
        "time_to_tolerance_s": first_below(result.arrays["t"], rho, s.rho_tolerance_m),
        "rho0_m": float(rho[0]), "rho_final_m": float(rho[-1]),
        "rho_closed_form_max_rel_error": m["rho_closed_form_max_rel_error"]}


def check_random_pose(params: Mapping[str, Any]) -> None:
    from_params(RandomPose, params)


@dataclass(frozen=True)
class ObstacleField:
    """Eq. (3.44) among random circular obstacles inside a disk of ``domain_radius_m`` (also the
    navigation function's boundary); ``count_min..count_max`` obstacles of radius in
    [radius_min_m, radius_max_m], at least ``gap_m`` apart, from the boundary and from the goal
    (the origin: ``goal_clearance_m``); the start uniform in the disk of ``start_radius_m`` with
    clearance >= ``start_margin_m``. The field's constants are those of ``FieldSettings``."""

    field_type: str
    reading: str
    k_v: float
    k_w: float
    count_min: int
    count_max: int
    radius_min_m: float
    radius_max_m: float
    gap_m: float
    goal_clearance_m: float
    domain_radius_m: float
    start_radius_m: float
    start_margin_m: float
    kappa: float
    attraction: float
    repulsion: float
    influence_m: float
    duration_s: float
    samples: int
    rho_tolerance_m: float
    contact_m: float
    path_tolerance: float      # largest relative deviation of rho |sin beta|^p still "the obstacle-free path"
    integrator: Integrator

    def __post_init__(self) -> None:
        if self.field_type not in FIELDS:
            raise ParameterError(f"field_type must be one of {FIELDS}, got {self.field_type!r}")
        if self.reading not in READINGS:
            raise ParameterError(f"reading must be one of {READINGS}, got {self.reading!r}")
        require_int_at_least("count_min", self.count_min, 1)
        if require_int_at_least("count_max", self.count_max, 1) < self.count_min:
            raise ParameterError(f"count_max = {self.count_max} must be >= count_min = {self.count_min}")
        require_positive("radius_min_m", self.radius_min_m)
        if self.radius_max_m < self.radius_min_m:
            raise ParameterError(f"radius_max_m = {self.radius_max_m} must be >= radius_min_m = {self.radius_min_m}")
        for name in ("gap_m", "goal_clearance_m", "domain_radius_m", "start_radius_m", "start_margin_m",
                     "duration_s", "rho_tolerance_m", "contact_m", "path_tolerance"):
            require_positive(name, getattr(self, name))
        if self.start_radius_m >= self.domain_radius_m:
            raise ParameterError(f"start_radius_m = {self.start_radius_m} must be inside domain_radius_m = "
                                 f"{self.domain_radius_m}")
        if self.goal_clearance_m + 2 * self.radius_max_m + self.gap_m >= self.domain_radius_m:
            raise ParameterError("domain_radius_m leaves no room for an obstacle between the goal clearance and the "
                                 "boundary")
        object.__setattr__(self, "integrator", self.integrator if isinstance(self.integrator, Integrator)
                           else Integrator(**self.integrator))


MAX_DRAWS = 100_000  # rejection sampling gives up after this many candidates (a ParameterError: recorded, not hung)


def draw_obstacles(rng: np.random.Generator, s: ObstacleField) -> list[list[float]]:
    """Non-overlapping obstacles [cx, cy, r], clear of the goal and of the boundary by the stated gaps."""
    count = int(rng.integers(s.count_min, s.count_max + 1))
    obstacles: list[list[float]] = []
    for _ in range(MAX_DRAWS):
        if len(obstacles) == count:
            return obstacles
        r = rng.uniform(s.radius_min_m, s.radius_max_m)
        reach = s.domain_radius_m - r - s.gap_m
        d = math.sqrt(rng.uniform((s.goal_clearance_m + r) ** 2, reach ** 2))
        a = rng.uniform(-math.pi, math.pi)
        c = (d * math.cos(a), d * math.sin(a))
        if all(math.hypot(c[0] - o[0], c[1] - o[1]) >= r + o[2] + s.gap_m for o in obstacles):
            obstacles.append([float(c[0]), float(c[1]), float(r)])
    raise ParameterError(f"could not place {count} obstacles in {MAX_DRAWS} draws")


def draw_start(rng: np.random.Generator, s: ObstacleField, obstacles: list[list[float]]) -> list[float]:
    """A start [x, y, theta_deg] uniform in the start disk with clearance >= start_margin_m."""
    for _ in range(MAX_DRAWS):
        r = s.start_radius_m * math.sqrt(rng.uniform())
        a, heading = rng.uniform(-math.pi, math.pi, 2)
        x, y = r * math.cos(a), r * math.sin(a)
        clear = min(math.hypot(x - o[0], y - o[1]) - o[2] for o in obstacles)
        if clear >= s.start_margin_m and r > 10 * s.rho_tolerance_m:
            return [float(x), float(y), float(math.degrees(heading))]
    raise ParameterError(f"no free start found in {MAX_DRAWS} draws")


def avoidance_settings(s: ObstacleField, seed: int) -> AvoidanceSettings:
    """The run of one seed: its obstacles and start (the same for every field and reading)."""
    rng = np.random.default_rng(seed)
    obstacles = draw_obstacles(rng, s)
    start = draw_start(rng, s, obstacles)
    navigation = s.field_type == "navigation"
    field = {"type": s.field_type, "obstacles": obstacles,
             "boundary_radius_m": s.domain_radius_m if navigation else None, "kappa": s.kappa,
             "attraction": s.attraction, "repulsion": s.repulsion, "influence_m": s.influence_m}
    return AvoidanceSettings(field=field, reading=s.reading, k_v=s.k_v, k_w=s.k_w, require_theorem_gains=False,
                             starts=(tuple(start),), random_starts=0, random_radius_m=s.start_radius_m,
                             random_margin_m=s.start_margin_m, seed=seed, duration_s=s.duration_s,
                             samples=s.samples, rho_tolerance_m=s.rho_tolerance_m, contact_m=s.contact_m,
                             integrator=s.integrator)


def run_obstacle_field(params: Mapping[str, Any], seed: int) -> dict[str, Any]:
    s = from_params(ObstacleField, params)
    settings = avoidance_settings(s, seed)
    m = simulate_avoidance(settings).metrics
    converged, collided = m["converged_count"] == 1, m["collisions"] == 1
    return {"reached": converged and not collided, "converged": converged, "collided": collided,
            "stopped_short": not converged and not collided,
            "keeps_free_path": bool(m["invariant_max_rel_deviation"] <= s.path_tolerance),
            "min_clearance_m": m["min_clearance_m"], "time_to_goal_s": m["t_end_max_s"] if converged else float("nan"),
            "path_deviation_rel": m["invariant_max_rel_deviation"], "obstacles": len(settings.field.obstacles)}


def check_obstacle_field(params: Mapping[str, Any]) -> None:
    avoidance_settings(from_params(ObstacleField, params), 0)


RUNNERS = {
    "random_pose": Runner(
        run=run_random_pose, success="converged", rates=("converged", "beta_monotone"),
        values=("time_to_tolerance_s", "rho0_m", "rho_final_m", "rho_closed_form_max_rel_error"),
        check=check_random_pose, units={"time_to_tolerance_s": "s", "rho0_m": "m", "rho_final_m": "m"},
        plotted=("time_to_tolerance_s",),
        description="Eq. (3.29)-(3.30) from random poses, no obstacles"),
    "obstacle_field": Runner(
        run=run_obstacle_field, success="reached",
        rates=("converged", "collided", "stopped_short", "keeps_free_path"),
        values=("min_clearance_m", "time_to_goal_s", "path_deviation_rel", "obstacles"),
        check=check_obstacle_field, units={"min_clearance_m": "m", "time_to_goal_s": "s"},
        plotted=("min_clearance_m",),
        description="Eq. (3.44) among random obstacle fields"),
}
