"""Campaign of Sec. 3.3 (beyond the dissertation): the NMPC engine on random swaps, per solver configuration.

``random_swap``: m robots (drawn per seed from ``robot_counts``) start on a jittered circle and swap to
the antipodal poses (:func:`mamp.nmpc_pose.simulation.random_swap`, the scale study's generator); each
variant is one solver configuration (reference IPOPT, tuned IPOPT, the real-time iteration). Recorded:
success (every robot at its goal, no failed step, no collision), a collision when the distance between
samples (the plant's exact arcs) falls below ``d_min_m - collision_tolerance_m``, not reaching the goals
(deadlock or stall), the time to goal and the solve times against Ts. Solve times, and with a CPU cap
the outcomes, depend on the machine: this campaign is reproducible seed by seed up to them.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

import numpy as np

from mamp.nmpc_pose.settings import pose_from_params
from mamp.nmpc_pose.simulation import pose_metrics, random_swap, run_pose
from mamp.repro.campaign import Runner
from mamp.repro.errors import ConfigError, ParameterError, require_positive

OWN_KEYS = ("base", "robot_counts", "radius_m", "max_duration_s", "cpu_fraction", "collision_tolerance_m")


def settings_from(params: Mapping[str, Any]):
    missing, unknown = sorted(set(OWN_KEYS) - set(params)), sorted(set(params) - set(OWN_KEYS))
    if missing or unknown:
        raise ConfigError(f"random_swap campaign: missing {missing}, unknown {unknown}")
    counts = [int(m) for m in params["robot_counts"]]
    if not counts or min(counts) < 2:
        raise ParameterError(f"robot_counts must list robot counts >= 2, got {params['robot_counts']}")
    return (pose_from_params(params["base"]), counts, require_positive("radius_m", params["radius_m"]),
            require_positive("max_duration_s", params["max_duration_s"]),
            require_positive("cpu_fraction", params["cpu_fraction"]),
            float(params["collision_tolerance_m"]))


def run_random_swap(params: Mapping[str, Any], seed: int) -> dict[str, Any]:
    base, counts, radius, duration, cpu_fraction, tolerance = settings_from(params)
    m = int(np.random.default_rng([seed, 3]).choice(counts))
    starts, goals = random_swap(m, radius, seed)
    s = dataclasses.replace(base, starts=tuple(map(tuple, starts)), goals=tuple(map(tuple, goals)),
                            max_duration_s=duration, seed=seed)
    log = run_pose(s, cpu_fraction=cpu_fraction)
    metrics, _ = pose_metrics(s, log)
    collided = bool(metrics["min_pairwise_distance_continuous_m"] < s.d_min_m - tolerance)
    failed_steps = int(metrics["failures"])  # steps whose solve failed (pose_metrics' count)
    reached = bool(metrics["all_reached"])
    solve = np.asarray(log.solve_time_s[1:], dtype=float)
    return {"success": reached and not collided and failed_steps == 0, "reached": reached, "collided": collided,
            "not_reached": not reached, "robots": m, "failed_steps": failed_steps,
            "time_to_goal_s": metrics["time_to_goal_s"] if reached else float("nan"),
            "min_distance_continuous_m": metrics["min_pairwise_distance_continuous_m"],
            "solve_median_over_ts": float(np.median(solve) / s.ts_s),
            "solve_p95_over_ts": float(np.quantile(solve, 0.95) / s.ts_s)}


def check_random_swap(params: Mapping[str, Any]) -> None:
    settings_from(params)


RUNNERS = {
    "random_swap": Runner(
        run=run_random_swap, success="success", rates=("reached", "collided", "not_reached"),
        values=("time_to_goal_s", "min_distance_continuous_m", "solve_median_over_ts", "solve_p95_over_ts",
                "failed_steps", "robots"),
        check=check_random_swap, units={"time_to_goal_s": "s", "min_distance_continuous_m": "m"},
        plotted=("time_to_goal_s", "solve_p95_over_ts"),
        description="NMPC pose stabilization on random swaps, per solver configuration"),
}
