"""Frozen settings of the Sec. 3.3 scenarios, built from ``workflow/config/config.yaml``.

Poses are ``[x, y, theta]`` in m, m, rad; each config value names where it comes from
(Figs 3.24-3.29, Table 3.1, Eq. 3.79, the author's published scripts, or "chosen").
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from mamp.repro.errors import ConfigError, ParameterError, require_int_at_least, require_positive
from mamp.repro.params import from_params, start_and_goal_poses, weight_diagonal

SOLVERS = ("reference", "tuned", "rti", "sqp2")   # IPOPT (Algorithm 1), tuned IPOPT, RTI-HPIPM, 2 SQP steps
PLANTS = ("exact", "rk4")
PREDICTIONS = ("euler", "exact")



@dataclass(frozen=True)
class PoseSettings:
    """One pose-stabilization run of Eq. (3.69) (m robots, fixed goals)."""

    starts: tuple                    # initial poses X(0), one [x, y, theta] per robot
    goals: tuple                     # goal poses X_ref (Eq. 3.66)
    ts_s: float                      # sampling time T_s (Table 3.1)
    horizon: int                     # prediction horizon N_P = N_C (Table 3.1)
    q_diag: tuple                    # Q of Eq. (3.79)
    r_diag: tuple                    # R of Eq. (3.79)
    v_max_mps: float                 # |v| bound (Sec. 3.3.3: 0.22 m/s)
    w_max_radps: float               # |w| bound (Sec. 3.3.3: 2.84 rad/s)
    xy_bound_m: float                # |x|, |y| bound (the scripts: 10 m)
    d_min_m: float                   # d_min of Eq. (3.68)
    max_duration_s: float            # time cap of the run (chosen)
    stop_state_norm: float           # delta of Algorithm 1 (the scripts: 0.05 or 0.1)
    goal_position_tolerance_m: float # a robot has reached its goal within this distance (chosen)
    plant: str                       # "exact" or "rk4" (the plant is not the Euler model)
    odometry_noise_std: tuple        # std of the measured x [m], y [m], theta [rad] (0 = none)
    seed: int
    solver: str                      # "reference" (Algorithm 1) or "tuned"
    shooting: str = "multiple"
    prediction: str = "euler"        # Eq. (3.57); "exact": the plant's own step (an alternative reading)
    terminal_weight: float = 0.0     # 0: none (Eq. 3.67); > 0: terminal cost ||X(N) - X_ref||^2 with P = w Q (a reading)
    soft_distance_weight: float = 0.0  # 0: hard rows (Eq. 3.68); > 0: exact L1 penalty weight (robust step)
    stall_window_s: float = 0.0      # 0: off; > 0: re-plan when no robot moved for this long (stall detector)
    stall_motion_m: float = 0.05     # "no motion": every measured position within this distance over the window
    d_min_margin_m: float = 0.0      # the NLP keeps measured positions d_min + margin apart (noise tightening)

    def __post_init__(self) -> None:
        starts, goals = start_and_goal_poses(self.starts, self.goals)
        object.__setattr__(self, "starts", starts)
        object.__setattr__(self, "goals", goals)
        require_positive("ts_s", self.ts_s)
        require_int_at_least("horizon", self.horizon, 1)
        object.__setattr__(self, "q_diag", weight_diagonal("q_diag", self.q_diag, 3, False))
        object.__setattr__(self, "r_diag", weight_diagonal("r_diag", self.r_diag, 2, True))
        for name in ("v_max_mps", "w_max_radps", "xy_bound_m", "d_min_m", "max_duration_s", "stop_state_norm",
                     "goal_position_tolerance_m"):
            require_positive(name, getattr(self, name))
        if self.plant not in PLANTS:
            raise ParameterError(f"plant must be one of {PLANTS}, got {self.plant!r}")
        if self.solver not in SOLVERS:
            raise ParameterError(f"solver must be one of {SOLVERS}, got {self.solver!r}")
        if self.prediction not in PREDICTIONS:
            raise ParameterError(f"prediction must be one of {PREDICTIONS}, got {self.prediction!r}")
        require_positive("stall_motion_m", self.stall_motion_m)
        for name in ("terminal_weight", "soft_distance_weight", "stall_window_s", "d_min_margin_m"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0):
                raise ParameterError(f"{name} must be a finite number >= 0, got {value}")
        if self.soft_distance_weight > 0 and self.solver in ("rti", "sqp2"):
            raise ParameterError("soft_distance_weight needs an IPOPT solver (reference or tuned): the soft rows' "
                                 "slacks lie outside the stages of the structure-exploiting QP")
        if 0 < self.stall_window_s < 2 * self.ts_s:
            raise ParameterError(f"stall_window_s must cover at least two samples (2 Ts = {2 * self.ts_s:g} s), "
                                 f"got {self.stall_window_s}")
        noise = weight_diagonal("odometry_noise_std", self.odometry_noise_std, 3, False)
        object.__setattr__(self, "odometry_noise_std", noise)
        for name, poses in (("starts", starts), ("goals", goals)):
            p = np.array(poses)[:, :2]
            if np.any(np.abs(p) > self.xy_bound_m):
                raise ParameterError(f"{name} lie outside the bound |x|, |y| <= xy_bound_m = {self.xy_bound_m}")
            if len(p) > 1:
                i, j = np.triu_indices(len(p), 1)
                closest = float(np.linalg.norm(p[i] - p[j], axis=1).min())
                if closest < self.d_min_m:
                    raise ParameterError(f"two {name} are {closest:.3g} m apart, less than d_min_m = {self.d_min_m} "
                                         "(Sec. 3.3.3 assumes at least d_min)")

    @property
    def n_robots(self) -> int:
        return len(self.starts)

    @property
    def max_steps(self) -> int:
        return int(round(self.max_duration_s / self.ts_s))


@dataclass(frozen=True)
class ShootingSettings:
    """Multiple versus single shooting on the first steps of given pose runs."""

    cases: Mapping[str, PoseSettings]
    steps: int

    def __post_init__(self) -> None:
        require_int_at_least("steps", self.steps, 3)
        if not self.cases:
            raise ParameterError("cases must list at least one pose scenario")


@dataclass(frozen=True)
class TimingSettings:
    """Reference versus tuned configuration on the same closed loops."""

    cases: Mapping[str, PoseSettings]
    repeats: int
    cpu_fraction: float              # tuned: max_cpu_time = cpu_fraction * Ts
    mu_init: float                   # tuned: IPOPT mu_init
    configurations: tuple = ("reference", "tuned")   # the first is the baseline of the speed-ups

    def __post_init__(self) -> None:
        _configurations(self.configurations)
        if self.configurations[0] != "reference":
            raise ParameterError(f"configurations must start with the baseline 'reference', got {self.configurations}")
        require_int_at_least("repeats", self.repeats, 1)
        require_positive("cpu_fraction", self.cpu_fraction)
        require_positive("mu_init", self.mu_init)


LAYOUTS = ("random", "circle")   # random: jittered circle (random_swap); circle: evenly spaced (circle_swap)
READING_KEYS = ("solver", "prediction", "terminal_weight")   # what a named reading may change in the base run
BUDGET_KEYS = ("all_seeds_up_to_m", "up_to_m")


@dataclass(frozen=True)
class ScaleSettings:
    """Swaps on a circle of m robots, goals antipodal; solve time, success and collisions against m.

    ``configurations`` names solver configurations (:data:`SOLVERS`) or ``readings`` (a solver with the base
    run's prediction model and terminal weight replaced: a repair reading). The default sweep is reduced per
    configuration by ``budget`` (``{name: {all_seeds_up_to_m, up_to_m}}``: seeds after the first only while
    m <= all_seeds_up_to_m, no case above up_to_m); ``full_sweep`` runs every (layout, m, seed, configuration).
    """

    base: PoseSettings               # Ts, Np, weights, bounds, tolerances (its starts/goals are ignored)
    robot_counts: tuple
    seeds: tuple
    radius_m: float
    max_duration_s: float
    cpu_fraction: float = 1.0        # tuned: max_cpu_time = cpu_fraction * Ts
    configurations: tuple = ("tuned",)   # solver configurations swept (the first gives success_fraction)
    layouts: tuple = ("random",)
    readings: Mapping = dataclasses.field(default_factory=dict)
    budget: Mapping = dataclasses.field(default_factory=dict)
    full_sweep: bool = False
    target_max_robots: int = 12      # the targets are judged on the cases with m <= this

    def __post_init__(self) -> None:
        readings = {str(k): dict(v) for k, v in dict(self.readings).items()}
        for name, reading in readings.items():
            if name in SOLVERS:
                raise ParameterError(f"readings: {name!r} is a solver name; a reading needs a name of its own")
            extra = sorted(set(reading) - set(READING_KEYS))
            if extra or "solver" not in reading:
                raise ParameterError(f"readings.{name} must give solver and may give {READING_KEYS[1:]}, "
                                     f"got {sorted(reading)}")
        object.__setattr__(self, "readings", readings)
        names = tuple(self.configurations)
        unknown = [n for n in names if n not in SOLVERS and n not in readings]
        if not names or unknown or len(set(names)) != len(names):
            raise ParameterError(f"configurations must be distinct names from {SOLVERS} or the readings "
                                 f"{sorted(readings)}, got {list(names)}")
        object.__setattr__(self, "configurations", names)
        for name in readings:
            self.run_settings(name, self.base)   # a reading's values are checked by PoseSettings now
        budget = {str(k): dict(v) for k, v in dict(self.budget).items()}
        for name, limits in budget.items():
            if name not in names:
                raise ParameterError(f"budget names {name!r}, which is not among the configurations {list(names)}")
            if sorted(limits) != sorted(BUDGET_KEYS):
                raise ParameterError(f"budget.{name} needs exactly {BUDGET_KEYS}, got {sorted(limits)}")
            for key in BUDGET_KEYS:
                require_int_at_least(f"budget.{name}.{key}", limits[key], 1)
        object.__setattr__(self, "budget", budget)
        require_positive("cpu_fraction", self.cpu_fraction)
        for name in ("robot_counts", "seeds", "layouts"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        if not self.robot_counts:
            raise ParameterError("robot_counts must list at least one robot count")
        for m in self.robot_counts:
            require_int_at_least("robot_counts", m, 2)
        if not self.seeds:
            raise ParameterError("seeds must list at least one seed")
        if not self.layouts or any(layout not in LAYOUTS for layout in self.layouts) \
                or len(set(self.layouts)) != len(self.layouts):
            raise ParameterError(f"layouts must be distinct names from {LAYOUTS}, got {list(self.layouts)}")
        require_int_at_least("target_max_robots", self.target_max_robots, 1)
        require_positive("radius_m", self.radius_m)
        require_positive("max_duration_s", self.max_duration_s)

    def run_settings(self, configuration: str, run: PoseSettings) -> PoseSettings:
        """``run`` with the configuration's solver (and a reading's prediction model and terminal weight)."""
        reading = self.readings.get(configuration, {"solver": configuration})
        return dataclasses.replace(run, **reading)

    def cases(self) -> list[tuple[str, int, int, str]]:
        """Every (layout, m, seed, configuration) the sweep runs, in run order (the budget unless full_sweep)."""
        out = []
        for layout, m, seed, name in itertools.product(self.layouts, self.robot_counts, self.seeds,
                                                       self.configurations):
            limits = self.budget.get(name)
            if not self.full_sweep and limits is not None and (
                    m > limits["up_to_m"] or (seed != self.seeds[0] and m > limits["all_seeds_up_to_m"])):
                continue
            out.append((layout, m, seed, name))
        return out


def _configurations(value: Any) -> tuple[str, ...]:
    names = tuple(value)
    if not names:
        raise ParameterError("configurations must list at least one solver configuration")
    unknown = [n for n in names if n not in SOLVERS]
    if unknown or len(set(names)) != len(names):
        raise ParameterError(f"configurations must be distinct names from {SOLVERS}, got {list(names)}")
    return names


def pose_from_params(params: Mapping[str, Any]) -> PoseSettings:
    return from_params(PoseSettings, params)


def _cases(params: Mapping[str, Any], key: str) -> dict[str, PoseSettings]:
    if key not in params:
        raise ConfigError(f"missing parameter(s) [{key!r}]")
    return {name: pose_from_params(value) for name, value in params[key].items()}


def shooting_from_params(params: Mapping[str, Any]) -> ShootingSettings:
    extra = sorted(set(params) - {"kind", "cases", "steps"})
    if extra:
        raise ConfigError(f"unknown parameter(s) {extra} for ShootingSettings")
    return ShootingSettings(_cases(params, "cases"), params.get("steps", 0))


def timing_from_params(params: Mapping[str, Any]) -> TimingSettings:
    known = {"kind", "cases", "repeats", "cpu_fraction", "mu_init", "configurations"}
    if set(params) - known or known - set(params) - {"kind"}:
        raise ConfigError(f"TimingSettings needs exactly {sorted(known - {'kind'})}, got {sorted(params)}")
    return TimingSettings(_cases(params, "cases"), params["repeats"], params["cpu_fraction"], params["mu_init"],
                          tuple(params["configurations"]))


def scale_from_params(params: Mapping[str, Any]) -> ScaleSettings:
    params = dict(params)
    params.pop("kind", None)
    base = params.pop("base", None)
    if base is None:
        raise ConfigError("missing parameter(s) ['base'] for ScaleSettings")
    return from_params(ScaleSettings, {**params, "base": pose_from_params(base),
                                       "robot_counts": tuple(params.get("robot_counts", ())),
                                       "configurations": tuple(params.get("configurations", ("tuned",))),
                                       "seeds": tuple(params.get("seeds", ())),
                                       "layouts": tuple(params.get("layouts", ("random",))),
                                       "readings": params.get("readings", {}), "budget": params.get("budget", {}),
                                       "full_sweep": params.get("full_sweep", False),
                                       "target_max_robots": params.get("target_max_robots", 12)})
