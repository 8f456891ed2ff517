"""Beyond the dissertation: the swaps of the scale study solved by the distributed NMPC (:mod:`mamp.nmpc.distributed`).

Each robot solves its own problem of Eq. (3.69) (the stage cost of Eq. 3.67 with Q, R of Eq. 3.79 on its own
state, its own bounds) with the distance rows of Eq. (3.68) against its neighbours' predicted trajectories,
against the same exact unicycle plant as the centralized runs. Settings and the pure simulation (no file I/O);
the figure and table are in :mod:`mamp.nmpc_pose.figures`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from mamp.nmpc import PREDICTION_MODELS, OcpSpec, QuadraticCost, SolverConfig, pairwise_min_distance, \
    pairwise_min_distance_continuous, reference_config, tuned_config
from mamp.nmpc.solver import fatrop_config
from mamp.nmpc.distributed import COORDINATIONS, DistributedConfig, DistributedLog, DistributedNmpc, StallDetour, \
    run_distributed
from mamp.nmpc_pose.settings import LAYOUTS, PoseSettings, pose_from_params
from mamp.nmpc_pose.simulation import circle_swap, random_swap
from mamp.repro.errors import ConfigError, ParameterError, require_int_at_least, require_positive
from mamp.repro.params import from_params
from mamp.repro.results import SimulationResult

ROBOT_SOLVERS = ("reference", "tuned", "fatrop")
SUBSTEPS = 10   # the plant re-integrated in 10 pieces per Ts for the distance between samples


@dataclass(frozen=True)
class DistributedScaleSettings:
    """Swaps of m robots solved by the distributed NMPC, for each m and seed."""

    base: PoseSettings               # Ts, Np, Q, R, bounds, d_min, tolerances, plant, prediction (its solver: unused)
    layout: str                      # "random": the scale study's jittered circle; "circle": evenly spaced
    robot_counts: tuple              # the default sweep
    full_sweep: bool                 # True: run full_robot_counts instead (the longer campaign)
    full_robot_counts: tuple
    reported_robot_counts: tuple     # the default sweep also runs these with the first seed only (reported, not judged)
    seeds: tuple
    radius_m: float                  # starts on a circle of this radius, goals antipodal
    max_duration_s: float
    coordination: str                # "jacobi" or "sequential" (mamp.nmpc.distributed)
    rounds: int                      # Jacobi rounds per step
    max_neighbours: int              # neighbour slots per robot NLP (capped at m - 1)
    robot_solver: str                # each robot's NLP: "reference", "tuned" (IPOPT) or "fatrop" (the engine's)
    robot_max_iter: int              # fatrop: iteration cap per solve (a capped solve falls back)
    cpu_fraction: float              # tuned: each robot's solve capped at cpu_fraction * Ts of CPU time
    stall_window_s: float            # StallDetour: no progress over this time ...
    stall_hold_s: float              # ... aims to the right for this long
    detour_m: float                  # ... at a waypoint this far to its right
    target_max_robots: int           # the targets are judged on the cases with m <= this

    def __post_init__(self) -> None:
        if self.layout not in LAYOUTS:
            raise ParameterError(f"layout must be one of {LAYOUTS}, got {self.layout!r}")
        for name in ("robot_counts", "full_robot_counts", "seeds"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
            if not getattr(self, name):
                raise ParameterError(f"{name} must list at least one value")
        object.__setattr__(self, "reported_robot_counts", tuple(self.reported_robot_counts))
        for m in (*self.robot_counts, *self.full_robot_counts, *self.reported_robot_counts):
            require_int_at_least("robot_counts", m, 1)
        overlap = sorted(set(self.reported_robot_counts) & set(self.robot_counts))
        if overlap or any(m <= self.target_max_robots for m in self.reported_robot_counts):
            raise ParameterError(f"reported_robot_counts must be above target_max_robots = {self.target_max_robots} "
                                 f"and not in robot_counts, got {list(self.reported_robot_counts)}")
        if self.coordination not in COORDINATIONS:
            raise ParameterError(f"coordination must be one of {COORDINATIONS}, got {self.coordination!r}")
        require_int_at_least("rounds", self.rounds, 1)
        require_int_at_least("max_neighbours", self.max_neighbours, 1)
        require_int_at_least("target_max_robots", self.target_max_robots, 1)
        if self.robot_solver not in ROBOT_SOLVERS:
            raise ParameterError(f"robot_solver must be one of {ROBOT_SOLVERS}, got {self.robot_solver!r}")
        require_int_at_least("robot_max_iter", self.robot_max_iter, 1)
        for name in ("radius_m", "max_duration_s", "cpu_fraction", "stall_window_s", "stall_hold_s", "detour_m"):
            require_positive(name, getattr(self, name))

    @property
    def counts(self) -> tuple:
        return self.full_robot_counts if self.full_sweep else self.robot_counts

    def sweep(self) -> list[tuple[int, tuple]]:
        """(m, seeds) in run order: the full sweep, or the default counts with every seed and the reported
        counts with the first seed only."""
        runs = [(m, self.seeds) for m in self.counts]
        if not self.full_sweep:
            runs += [(m, self.seeds[:1]) for m in self.reported_robot_counts]
        return runs


def distributed_from_params(params: Mapping[str, Any]) -> DistributedScaleSettings:
    params = dict(params)
    params.pop("kind", None)
    base = params.pop("base", None)
    if base is None:
        raise ConfigError("missing parameter(s) ['base'] for DistributedScaleSettings")
    return from_params(DistributedScaleSettings, {**params, "base": pose_from_params(base)})


def robot_spec(s: PoseSettings) -> OcpSpec:
    """One robot's problem: Eq. (3.67) with Q, R of Eq. (3.79), its own bounds and model (no neighbour rows yet)."""
    return OcpSpec(n_agents=1, horizon=s.horizon, dt=s.ts_s,
                   costs=(QuadraticCost(np.diag(s.q_diag), np.diag(s.r_diag)),),
                   state_lower=(-s.xy_bound_m, -s.xy_bound_m, -np.inf), state_upper=(s.xy_bound_m, s.xy_bound_m, np.inf),
                   input_lower=(-s.v_max_mps, -s.w_max_radps), input_upper=(s.v_max_mps, s.w_max_radps),
                   shooting=s.shooting, dynamics=PREDICTION_MODELS[s.prediction])


def controller_for(settings: DistributedScaleSettings, m: int) -> DistributedNmpc:
    """The team's controller for m robots (the NLP is built here, once for every seed)."""
    s = settings.base
    config = DistributedConfig(s.d_min_m, settings.coordination, settings.rounds, settings.max_neighbours)
    return DistributedNmpc(m, robot_spec(s), config, robot_solver(settings))


def robot_solver(settings: DistributedScaleSettings) -> SolverConfig:
    """Each robot's solver: IPOPT (reference, or tuned with its CPU cap) or FATROP with an iteration cap."""
    if settings.robot_solver == "reference":
        return reference_config()
    if settings.robot_solver == "tuned":
        return tuned_config(settings.base.ts_s, settings.cpu_fraction)
    base = fatrop_config()
    return dataclasses.replace(base, fatrop={**base.fatrop, "max_iter": settings.robot_max_iter})


def run_case(settings: DistributedScaleSettings, controller: DistributedNmpc, starts: np.ndarray,
             goals: np.ndarray) -> tuple[DistributedLog, StallDetour]:
    """One swap: the loop ends when every robot's own ``||x_i - x_ref,i||`` is below delta (Algorithm 1) or at the cap."""
    s = settings.base
    detour = StallDetour(goals, max(1, round(settings.stall_window_s / s.ts_s)),
                         max(1, round(settings.stall_hold_s / s.ts_s)), settings.detour_m, s.goal_position_tolerance_m)

    def stop(x: np.ndarray) -> bool:
        return bool(np.all(np.linalg.norm(x - goals, axis=1) < s.stop_state_norm))

    log = run_distributed(controller, starts, detour, int(round(settings.max_duration_s / s.ts_s)), plant=s.plant,
                          stop=stop)
    return log, detour


def case_row(settings: DistributedScaleSettings, m: int, seed: int, log: DistributedLog, detour: StallDetour,
             goals: np.ndarray) -> dict[str, Any]:
    """Per-case numbers, every time over the steps after the first (the cold start, as the centralized runs)."""
    s = settings.base
    ts = s.ts_s
    lat, total, slowest, cpu = log.latency_s[1:], log.step_sum_s[1:], log.step_max_s[1:], log.latency_cpu_s[1:]
    final_error = np.linalg.norm(log.states[-1, :, :2] - goals[:, :2], axis=1)
    between = pairwise_min_distance_continuous(log.states, log.inputs, ts, SUBSTEPS, plant=s.plant)
    return {
        "m": m, "seed": seed, "steps": int(len(log.latency_s)), "stopped_by_test": log.stopped_by_test,
        "latency_median_s": float(np.median(lat)), "latency_p99_s": float(np.percentile(lat, 99)),
        "latency_max_s": float(lat.max()), "first_s": float(log.latency_s[0]),
        "sum_median_s": float(np.median(total)), "sum_max_s": float(total.max()),
        "slowest_robot_median_s": float(np.median(slowest)),
        "robot_solve_median_s": float(np.median(log.solve_time_s[1:])),
        "latency_median_over_ts": float(np.median(lat) / ts), "latency_p99_over_ts": float(np.percentile(lat, 99) / ts),
        "latency_max_over_ts": float(lat.max() / ts),
        "cpu_latency_median_over_ts": float(np.median(cpu) / ts),
        "cpu_latency_p99_over_ts": float(np.percentile(cpu, 99) / ts), "cpu_latency_max_over_ts": float(cpu.max() / ts),
        "fallback_fraction": float(log.fallback[1:].mean()), "solver_failures": int((~log.solver_success).sum()),
        "iterations_median": float(np.median(log.iterations[1:])), "neighbours_max": int(log.neighbours.max()),
        "dropped_max": int(log.dropped.max()), "detours": int(detour.detours),
        "max_final_position_error_m": float(final_error.max()),
        "all_reached": bool(final_error.max() <= s.goal_position_tolerance_m),
        "min_distance_samples_m": pairwise_min_distance(log.states),
        "min_distance_between_samples_m": float(between),
        "collision": bool(between < s.d_min_m),
        "separation_m": float(log.separation),
    }


def _aggregate(table: pd.DataFrame, prefix: str = "") -> dict[str, Any]:
    """The targets over a set of cases: the worst case of each (never a sum over cases)."""
    return {
        f"{prefix}cases": int(len(table)),
        f"{prefix}latency_median_over_ts_max": float(table["latency_median_over_ts"].max()),
        f"{prefix}latency_p99_over_ts_max": float(table["latency_p99_over_ts"].max()),
        f"{prefix}latency_max_over_ts_max": float(table["latency_max_over_ts"].max()),
        f"{prefix}cpu_latency_median_over_ts_max": float(table["cpu_latency_median_over_ts"].max()),
        f"{prefix}cpu_latency_p99_over_ts_max": float(table["cpu_latency_p99_over_ts"].max()),
        f"{prefix}cpu_latency_max_over_ts_max": float(table["cpu_latency_max_over_ts"].max()),
        f"{prefix}all_reached_fraction": float(table["all_reached"].mean()),
        f"{prefix}max_final_position_error_m": float(table["max_final_position_error_m"].max()),
        f"{prefix}collisions": int(table["collision"].sum()),
        f"{prefix}min_distance_between_samples_m": float(table["min_distance_between_samples_m"].min()),
        f"{prefix}fallback_fraction_max": float(table["fallback_fraction"].max()),
    }


def simulate_distributed(settings: DistributedScaleSettings) -> SimulationResult:
    """Every (m, seed) swap of the layout; the targets judged over the cases with m <= target_max_robots."""
    layout = random_swap if settings.layout == "random" else circle_swap
    rows, trajectories = [], []
    for m, seeds in settings.sweep():
        controller = controller_for(settings, m)
        for seed in seeds:
            starts, goals = layout(m, settings.radius_m, seed)
            log, detour = run_case(settings, controller, starts, goals)
            rows.append(case_row(settings, m, seed, log, detour, goals))
            if seed == settings.seeds[0]:
                trajectories.append(pd.DataFrame({
                    "t": np.repeat(log.t, m), "agent": np.tile([f"m{m}_robot_{i + 1}" for i in range(m)], len(log.t)),
                    "x": log.states[:, :, 0].ravel(), "y": log.states[:, :, 1].ravel(),
                    "theta": log.states[:, :, 2].ravel()}))
    table = pd.DataFrame(rows)
    judged = table[table["m"] <= settings.target_max_robots]
    metrics: dict[str, Any] = {"ts_s": settings.base.ts_s, "d_min_m": settings.base.d_min_m,
                               "goal_position_tolerance_m": settings.base.goal_position_tolerance_m,
                               "coordination": settings.coordination, "rounds": settings.rounds,
                               "largest_m": int(table["m"].max()), "target_max_robots": settings.target_max_robots,
                               **_aggregate(judged)}
    metrics.update(_aggregate(table, "all_"))
    for m, group in table.groupby("m"):
        metrics[f"m{m}_latency_median_s"] = float(group["latency_median_s"].median())
        metrics[f"m{m}_sum_median_s"] = float(group["sum_median_s"].median())
        metrics[f"m{m}_all_reached_fraction"] = float(group["all_reached"].mean())
    arrays = {c: table[c].to_numpy() for c in table.columns}
    return SimulationResult(arrays, metrics, pd.concat(trajectories, ignore_index=True))
