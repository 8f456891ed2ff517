"""Frozen settings of the Sec. 3.5 scenarios (NMPC-LBF), built from ``workflow/config/config.yaml``.

Poses are ``[x, y, theta]`` (m, m, rad) of the controlled point of the modified unicycle (Eq. 3.94),
which is also the centre of the robot's disc and of its LiDAR (chosen). Obstacles are circles
``[x, y, r, vx, vy]`` (m, m, m, m/s, m/s) moving at constant velocity (zero: static). Every config
value names its source (Sec. 3.5.2, the author's published script, Sec. 3.2's layout, or "chosen").
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from mamp.nmpc.barriers import FORMS, check_beta
from mamp.nmpc.learned import DTYPES, LABELS, SAMPLINGS, MlpLayout, SamplingSpec
from mamp.repro.errors import ParameterError, require_int_at_least, require_positive
from mamp.repro.params import from_params, moving_obstacles, start_and_goal_poses, weight_diagonal
from mamp.robots.lidar import LidarSpec

PLANTS = ("exact", "rk4")



@dataclass(frozen=True)
class LbfSettings:
    """One NMPC-LBF run (Algorithm 6 on every robot) and its true-barrier baseline."""

    starts: tuple                    # X(0) of each robot
    goals: tuple                     # x_ref of each robot (Eq. 3.96)
    obstacles: tuple                 # [x, y, r, vx, vy] per obstacle (unknown to the robots)
    ts_s: float                      # T_s (Sec. 3.5.2: 0.01-0.05 s; the script: 0.05)
    horizon: int                     # N_p (Sec. 3.5.2: 10-20; the script: 20)
    cbc_steps: int | None            # CBC on the first steps only (None: all N_p, N_s = N_p; the script: N_p / 2)
    cbc_form: str                    # "continuous" (Eq. 3.98) or "discrete" (the engine's alternative)
    q_diag: tuple                    # Q (Sec. 3.5.2: diag(5, 5, 0.05))
    r_diag: tuple                    # R (Sec. 3.5.2: diag(2, 0.5))
    v_min_mps: float                 # v bounds (the script: |v| <= 0.2)
    v_max_mps: float
    w_max_radps: float               # |w| bound (the script: 0.75)
    xy_bound_m: float                # |x|, |y| bound of Eq. (3.95) (chosen)
    offset_m: float                  # a of Eq. (3.94) (chosen)
    robot_radius_m: float            # disc of a robot (TB3 Burger, chosen from its footprint)
    beta: float                      # gamma(h) = beta h (Sec. 3.5.2: 0.1-0.2)
    lidar_rays: int                  # R (the script: 72)
    lidar_range_m: float             # d_max (the script: 1.5)
    lidar_noise_std_m: float         # range noise (chosen: 0)
    n_samples: int                   # S (Sec. 3.5.2: 50)
    delta_m: float                   # delta of Eq. (3.101) (0.2 m); the script's margin for its label
    label: str                       # "eq_3_101", "script" (d_lidar - margin - d) or "nearest_return" (beyond the text)
    sampling: str                    # "full" (Eq. 3.100) or "band" (the script: the band around returns only)
    band_half_width_m: float         # the band's half width (band sampling only)
    hidden: tuple                    # hidden widths (Sec. 3.5.2: 32-32-16-16-8; the script: 32-32-16-8)
    learning_rate: float             # Adam l_r (0.01)
    epochs_per_step: int             # n_epochs (Sec. 3.5.2: 20; the script: 30)
    initial_epochs: int              # before the first step (the text is silent; the script: 5000)
    batch_size: int | None           # None: full batch (chosen)
    dtype: str                       # training precision (Keras' float32)
    goal_tolerance_m: float          # e_ref of Algorithm 6 (0.1 m)
    max_duration_s: float            # time cap (chosen)
    plant: str                       # "exact" or "rk4" integration of Eq. (3.94) (the NMPC predicts with Euler)
    seed: int                        # network start, shuffling, LiDAR noise, held-out points
    heldout_points: int              # held-out points per step for sigma_h (Proposition 1)
    substeps: int                    # clearance recomputed this many times per Ts
    snapshot_every: int              # keep the network's weights every this many steps (figures, animation)
    baseline: bool                   # also run the NMPC with the true barrier of the known obstacles

    def __post_init__(self) -> None:
        starts, goals = start_and_goal_poses(self.starts, self.goals)
        object.__setattr__(self, "starts", starts)
        object.__setattr__(self, "goals", goals)
        object.__setattr__(self, "obstacles", moving_obstacles(self.obstacles))
        require_positive("ts_s", self.ts_s)
        require_int_at_least("horizon", self.horizon, 1)
        if self.cbc_steps is not None:
            require_int_at_least("cbc_steps", self.cbc_steps, 1)
        if self.cbc_form not in FORMS:
            raise ParameterError(f"cbc_form must be one of {FORMS}, got {self.cbc_form!r}")
        check_beta(self.beta, self.cbc_form)
        object.__setattr__(self, "q_diag", weight_diagonal("q_diag", self.q_diag, 3, False))
        object.__setattr__(self, "r_diag", weight_diagonal("r_diag", self.r_diag, 2, True))
        for name in ("v_max_mps", "w_max_radps", "xy_bound_m", "offset_m", "robot_radius_m", "lidar_range_m",
                     "delta_m", "band_half_width_m", "learning_rate", "goal_tolerance_m", "max_duration_s"):
            require_positive(name, getattr(self, name))
        if not self.v_min_mps < self.v_max_mps:
            raise ParameterError(f"v_min_mps must be below v_max_mps, got {self.v_min_mps} and {self.v_max_mps}")
        require_int_at_least("lidar_rays", self.lidar_rays, 1)
        if not (np.isfinite(self.lidar_noise_std_m) and self.lidar_noise_std_m >= 0):
            raise ParameterError(f"lidar_noise_std_m must be >= 0, got {self.lidar_noise_std_m}")
        require_int_at_least("n_samples", self.n_samples, 1)
        if self.delta_m >= self.lidar_range_m:
            raise ParameterError(f"delta_m = {self.delta_m} must be below the LiDAR range lidar_range_m = "
                                 f"{self.lidar_range_m} (the unsafe band must lie inside the sensing range)")
        if self.delta_m <= self.robot_radius_m:
            raise ParameterError(f"delta_m = {self.delta_m} must exceed robot_radius_m = {self.robot_radius_m} "
                                 "(Sec. 3.5.2: delta is greater than the radius of the robot's circle)")
        if self.label not in LABELS:
            raise ParameterError(f"label must be one of {LABELS}, got {self.label!r}")
        if self.sampling not in SAMPLINGS:
            raise ParameterError(f"sampling must be one of {SAMPLINGS}, got {self.sampling!r}")
        object.__setattr__(self, "hidden", tuple(self.hidden))
        MlpLayout(self.hidden)
        require_int_at_least("epochs_per_step", self.epochs_per_step, 1)
        require_int_at_least("initial_epochs", self.initial_epochs, 0)
        if self.batch_size is not None:
            require_int_at_least("batch_size", self.batch_size, 1)
        if self.dtype not in DTYPES:
            raise ParameterError(f"dtype must be one of {DTYPES}, got {self.dtype!r}")
        if self.plant not in PLANTS:
            raise ParameterError(f"plant must be one of {PLANTS}, got {self.plant!r}")
        require_int_at_least("seed", self.seed, 0)
        require_int_at_least("heldout_points", self.heldout_points, 1)
        require_int_at_least("substeps", self.substeps, 1)
        require_int_at_least("snapshot_every", self.snapshot_every, 1)
        self._check_layout()

    def _check_layout(self) -> None:
        starts, goals = np.array(self.starts)[:, :2], np.array(self.goals)[:, :2]
        for name, points in (("starts", starts), ("goals", goals)):
            if np.any(np.abs(points) > self.xy_bound_m):
                raise ParameterError(f"{name} lie outside |x|, |y| <= xy_bound_m = {self.xy_bound_m}")
        r = self.robot_radius_m
        for j, (x, y, radius, vx, vy) in enumerate(self.obstacles):
            for name, points in (("starts", starts), ("goals", goals)):
                if name == "goals" and (vx != 0 or vy != 0):
                    continue                       # a moving obstacle only passes by the goal
                gap = np.hypot(points[:, 0] - x, points[:, 1] - y) - radius - r
                if np.any(gap <= 0):
                    i = int(np.argmin(gap))
                    raise ParameterError(f"{name}[{i}] lies inside obstacle {j + 1} (clearance {gap[i]:.3g} m with the "
                                         f"robot's radius {r} m): a {name[:-1]} inside an obstacle")
        for name, points in (("starts", starts), ("goals", goals)):
            if len(points) > 1:
                i, j = np.triu_indices(len(points), 1)
                gap = np.linalg.norm(points[i] - points[j], axis=1)
                if gap.min() <= 2 * r:
                    raise ParameterError(f"two {name} are {gap.min():.3g} m apart, inside two robot radii ({2 * r} m)")

    @property
    def n_robots(self) -> int:
        return len(self.starts)

    @property
    def max_steps(self) -> int:
        return int(round(self.max_duration_s / self.ts_s))

    @property
    def layout(self) -> MlpLayout:
        return MlpLayout(self.hidden)

    @property
    def lidar(self) -> LidarSpec:
        return LidarSpec(self.lidar_rays, self.lidar_range_m, self.lidar_noise_std_m)

    @property
    def sampling_spec(self) -> SamplingSpec:
        return SamplingSpec(self.n_samples, self.delta_m, self.label, self.sampling, self.band_half_width_m)

    @property
    def obstacle_array(self) -> np.ndarray:
        return np.array(self.obstacles, dtype=float).reshape(-1, 5)


def lbf_from_params(params: Mapping[str, Any]) -> LbfSettings:
    params = dict(params)
    params["hidden"] = tuple(params.get("hidden", ()))
    return from_params(LbfSettings, params)
