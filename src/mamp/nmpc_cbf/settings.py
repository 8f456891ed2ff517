"""Frozen settings of the Sec. 3.4 scenarios, built from ``workflow/config/config.yaml``.

Positions in m, headings in rad, times in s. Each config value names where it comes from
(Sec. 3.4.3, Figs 3.45-3.47, Eq. 3.86-3.94, or "chosen" where the text is silent). Every
check below runs before any NLP is built, so bad input fails before a solve.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from mamp.nmpc.barriers import check_beta
from mamp.nmpc_cbf.trajectories import LanePath, desired_all, start_states
from mamp.repro.errors import ParameterError, require_int_at_least, require_positive
from mamp.repro.params import from_params, weight_diagonal

LAYOUTS = ("intersection_cross", "lane_merging", "lane_changing")
CONSTRAINTS = ("cbc", "distance")      # Eq. 3.86/3.88 CBCs, or the plain distance constraint of Sec. 3.3 (Eq. 3.68)
FORMS = ("continuous", "discrete")
PLANTS = ("exact", "rk4")
PREDICTIONS = ("euler", "exact")
SOLVERS = ("reference", "tuned")


def _path(value: Any) -> LanePath:
    if isinstance(value, LanePath):
        return value
    if not isinstance(value, Mapping):
        raise ParameterError(f"paths: each path is a mapping with origin, heading_rad, speed_mps, changes; got {value!r}")
    keys = {"origin", "heading_rad", "speed_mps", "changes"}
    if set(value) != keys:
        raise ParameterError(f"paths: a path needs exactly {sorted(keys)}, got {sorted(value)}")
    return LanePath(tuple(value["origin"]), value["heading_rad"], value["speed_mps"],
                    tuple(tuple(c) for c in value["changes"]))


def _obstacles(value: Any) -> tuple[tuple[float, float, float], ...]:
    rows = []
    for row in value:
        row = tuple(float(v) for v in row)
        if len(row) != 3:
            raise ParameterError(f"obstacles: each obstacle is [x, y, radius], got {list(row)}")
        if not all(np.isfinite(row)):
            raise ParameterError(f"obstacles must be finite, got {list(row)}")
        if row[2] <= 0:
            raise ParameterError(f"obstacles: radius must be positive, got {row[2]}")
        rows.append(row)
    return tuple(rows)


@dataclass(frozen=True)
class TrackSettings:
    """One run of the NMPC of Eq. (3.93): m robots track desired trajectories among s static obstacles."""

    layout: str                      # which of the three scenarios (Sec. 3.4.3); a label for figures
    paths: tuple                     # per robot, the axle's desired path (trajectories.LanePath)
    start_lateral_m: tuple           # per robot, start displaced this far left of its desired start
    path_duration_s: float           # the desired trajectories move for this long ...
    hold_s: float                    # ... then hold their end pose (v_d = w_d = 0) this long
    obstacles: tuple                 # [x, y, r_obs] per static obstacle (Figs 3.45-3.47); () for none
    robot_radius_m: float            # r_i of Eq. (3.87), about the controlled point
    offset_a_m: float                # a of Eq. (3.94)
    ts_s: float                      # T_s (Sec. 3.4.3)
    horizon: int                     # N_P (Sec. 3.4.3)
    q_diag: tuple                    # Q (Sec. 3.4.3)
    r_diag: tuple                    # R (Sec. 3.4.3)
    v_min_mps: float                 # v bounds (Sec. 3.4.3: 0 .. 0.2, no reversing)
    v_max_mps: float
    w_max_radps: float               # |w| bound (Sec. 3.4.3: 1.5)
    xy_bound_m: float                # |x|, |y| state bound of Eq. (3.93) (chosen)
    constraint: str                  # "cbc" (Eq. 3.86, 3.88) or "distance" (Sec. 3.3's Eq. 3.68, and its obstacle analogue)
    form: str                        # CBC form: "continuous" (the text, Eq. 3.84) or "discrete" (alternative)
    beta: float                      # gamma(h) = beta h (Sec. 3.4.2)
    plant: str                       # "exact" (zero-order hold, exact arc) or "rk4": the plant, not the Euler model
    prediction: str                  # "euler" (Eq. 3.93) or "exact"
    solver: str                      # "reference" (Algorithm 1 options) or "tuned"
    cpu_fraction: float              # tuned: IPOPT CPU cap = cpu_fraction * Ts
    substeps: int                    # plant sub-steps per Ts for the between-sample metrics
    tracking_tolerance_m: float      # "returned to the trajectory": position error below this (chosen)
    settle_window_s: float           # ... over the last settle_window_s of the run (chosen)
    end_tolerance_m: float           # "reached the end of its path" (no deadlock): final distance below this

    def __post_init__(self) -> None:
        if self.layout not in LAYOUTS:
            raise ParameterError(f"layout must be one of {LAYOUTS}, got {self.layout!r}")
        paths = tuple(_path(p) for p in self.paths)
        if not paths:
            raise ParameterError("paths must list one desired path per robot")
        object.__setattr__(self, "paths", paths)
        lateral = tuple(float(v) for v in self.start_lateral_m)
        if len(lateral) != len(paths):
            raise ParameterError(f"start_lateral_m needs one entry per robot ({len(paths)}), got {len(lateral)}")
        object.__setattr__(self, "start_lateral_m", lateral)
        for name in ("path_duration_s", "robot_radius_m", "ts_s", "v_max_mps", "w_max_radps", "xy_bound_m",
                     "cpu_fraction", "tracking_tolerance_m", "settle_window_s", "end_tolerance_m"):
            require_positive(name, getattr(self, name))
        require_positive("offset_a_m (a of Eq. 3.94)", self.offset_a_m)
        if not (np.isfinite(float(self.hold_s)) and float(self.hold_s) >= 0):
            raise ParameterError(f"hold_s must be >= 0, got {self.hold_s}")
        require_int_at_least("horizon", self.horizon, 1)
        require_int_at_least("substeps", self.substeps, 1)
        object.__setattr__(self, "q_diag", weight_diagonal("q_diag", self.q_diag, 3, False))
        object.__setattr__(self, "r_diag", weight_diagonal("r_diag", self.r_diag, 2, True))
        if not 0 <= float(self.v_min_mps) < float(self.v_max_mps):
            raise ParameterError(f"v_min_mps must be in [0, v_max_mps) (no reversing, Sec. 3.4.3), got {self.v_min_mps}")
        for name, value, allowed in (("constraint", self.constraint, CONSTRAINTS), ("form", self.form, FORMS),
                                     ("plant", self.plant, PLANTS), ("prediction", self.prediction, PREDICTIONS),
                                     ("solver", self.solver, SOLVERS)):
            if value not in allowed:
                raise ParameterError(f"{name} must be one of {allowed}, got {value!r}")
        check_beta(self.beta, self.form)
        object.__setattr__(self, "obstacles", _obstacles(self.obstacles))
        if self.settle_window_s > self.duration_s:
            raise ParameterError(f"settle_window_s ({self.settle_window_s}) exceeds the run ({self.duration_s} s)")
        for i, path in enumerate(paths):
            if path.last_change_end() > self.path_duration_s:
                raise ParameterError(f"paths: robot {i + 1}'s lane changes end at {path.last_change_end():g} s, "
                                     f"after path_duration_s = {self.path_duration_s}")
        self._check_geometry()

    def _check_geometry(self) -> None:
        """The desired trajectories inside the state bounds, and a start with nothing overlapping."""
        t = np.linspace(0.0, self.duration_s, 201)
        xd, ud = desired_all(self.paths, t, self.path_duration_s, self.offset_a_m)
        worst = float(np.abs(xd[..., :2]).max())
        if worst > self.xy_bound_m:
            raise ParameterError(f"paths: a desired trajectory leaves the state bounds |x|, |y| <= xy_bound_m = "
                                 f"{self.xy_bound_m} (reaches {worst:.3g} m)")
        if ud[..., 0].max() > self.v_max_mps + 1e-9 or ud[..., 0].min() < self.v_min_mps - 1e-9:
            raise ParameterError(f"paths: a desired speed {ud[..., 0].max():.3g} m/s lies outside "
                                 f"[v_min_mps, v_max_mps] = [{self.v_min_mps}, {self.v_max_mps}]")
        if np.abs(ud[..., 1]).max() > self.w_max_radps + 1e-9:
            raise ParameterError(f"paths: a desired turn rate {np.abs(ud[..., 1]).max():.3g} rad/s exceeds "
                                 f"w_max_radps = {self.w_max_radps}")
        x0 = self.starts
        if np.abs(x0[:, :2]).max() > self.xy_bound_m:
            raise ParameterError(f"start_lateral_m puts a start outside |x|, |y| <= xy_bound_m = {self.xy_bound_m}")
        r = self.robot_radius_m
        for i in range(self.n_robots):
            for j in range(i + 1, self.n_robots):
                gap = float(np.linalg.norm(x0[i, :2] - x0[j, :2]))
                if gap < 2 * r:
                    raise ParameterError(f"robots {i + 1} and {j + 1} start {gap:.3g} m apart, inside each other's "
                                         f"safety radius (2 robot_radius_m = {2 * r:g} m, Eq. 3.87)")
            for j, (ox, oy, orad) in enumerate(self.obstacles):
                gap = float(np.hypot(x0[i, 0] - ox, x0[i, 1] - oy))
                if gap < r + orad:
                    raise ParameterError(f"obstacles: obstacle {j + 1} overlaps robot {i + 1}'s start (centre "
                                         f"distance {gap:.3g} m < robot_radius_m + r_obs = {r + orad:g} m, Eq. 3.89)")

    @property
    def n_robots(self) -> int:
        return len(self.paths)

    @property
    def duration_s(self) -> float:
        return float(self.path_duration_s) + float(self.hold_s)

    @property
    def max_steps(self) -> int:
        return int(round(self.duration_s / self.ts_s))

    @property
    def starts(self) -> np.ndarray:
        """Initial states (m, 3) of the controlled points."""
        return start_states(self.paths, self.start_lateral_m, self.path_duration_s, self.offset_a_m)

    def desired(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Desired states (T, m, 3) and inputs (T, m, 2), Eq. (3.91)."""
        return desired_all(self.paths, t, self.path_duration_s, self.offset_a_m)


def track_from_params(params: Mapping[str, Any]) -> TrackSettings:
    return from_params(TrackSettings, params)
