"""Campaign (a) of Sec. 3.3 (beyond the dissertation): the NMPC engine on random swap and crossing problems.

``random_swap``: m robots (drawn per seed from ``robot_counts``) in one of two layouts: ``swap`` starts on a
jittered circle and goes to the antipodal poses (:func:`mamp.nmpc_pose.simulation.random_swap`, the scale
study's generator); ``crossing`` puts the robots in queues on two or four one-way lines through the origin
(:func:`crossing`), so every path meets at the intersection. Each variant is one solver configuration of
the engine (:func:`mamp.nmpc_pose.simulation.solver_config`: reference IPOPT, tuned IPOPT, the real-time
iteration, two SQP steps) on one layout. Recorded per run, from the plant's trajectory:

- success: every robot at its goal, no failed step, no collision;
- collided: the distance between samples (the plant's exact arcs) falls below ``d_min_m - collision_tolerance_m``;
- not reached, deadlock (not reached, and every robot moved less than ``stall_motion_m`` over the last
  ``stall_window_s``: stuck away from the goal, Fig. 3.42's deadlocks) and stall (some window of that length
  without motion while a robot is away from its goal, recovered or not);
- the time to goal, and the solve times against Ts (median, 95th percentile, maximum, fraction of steps over Ts).

Solve times, and with a CPU cap (tuned) the outcomes, depend on the machine: this campaign is reproducible
seed by seed up to them.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

import numpy as np

from mamp.nmpc_pose.settings import pose_from_params
from mamp.nmpc_pose.simulation import pose_metrics, random_swap, run_pose, solver_config
from mamp.repro.campaign import Runner
from mamp.repro.errors import ConfigError, ParameterError, require_positive
from mamp.robots.unicycle import wrap_angle

OWN_KEYS = ("base", "layout", "robot_counts", "radius_m", "spacing_m", "jitter_m", "max_duration_s", "cpu_fraction",
            "collision_tolerance_m", "stall_window_s", "stall_motion_m")
LAYOUTS = ("swap", "crossing")


def crossing(m: int, radius: float, spacing: float, jitter: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """m robots queued on one-way lines through the origin (two lines for m < 4, else four), headings along them.

    Line l points along ``phi + l pi / L`` (``phi`` uniform, each line's direction a random sign); robot k
    of a line's queue (k = 0 nearest the origin) starts ``radius + k spacing + U(0, jitter)`` behind the
    origin and ends ``radius + (n - 1 - k) spacing`` past it, so a queue keeps its order and every path
    crosses the others at the origin. Lines are at least ``pi / L`` apart, so starts (and goals) on
    different lines are at least ``radius sin(pi / 4)`` apart; on one line, ``spacing`` (minus the jitter).
    """
    if m < 2:
        raise ParameterError(f"a crossing needs m >= 2 robots, got {m}")
    rng = np.random.default_rng([seed, 11])
    lines = 2 if m < 4 else 4
    phi = rng.uniform(0.0, np.pi)
    directions = phi + np.pi * np.arange(lines) / lines + np.pi * rng.integers(0, 2, lines)
    line_of = np.arange(m) % lines
    starts, goals = np.zeros((m, 3)), np.zeros((m, 3))
    for line in range(lines):
        members = np.flatnonzero(line_of == line)
        n = members.size
        unit = np.array([np.cos(directions[line]), np.sin(directions[line])])
        for k, i in enumerate(members):
            behind = radius + k * spacing + rng.uniform(0.0, jitter)
            ahead = radius + (n - 1 - k) * spacing
            heading = float(wrap_angle(directions[line]))
            starts[i] = [*(-behind * unit), heading]
            goals[i] = [*(ahead * unit), heading]
    return starts, goals


def stalled_samples(states: np.ndarray, goals: np.ndarray, window: int, motion: float, tolerance: float) -> np.ndarray:
    """Per sample k >= window: every robot moved less than ``motion`` [m] over samples k - window .. k while
    some robot is farther than ``tolerance`` from its goal position (False before the first full window)."""
    xy = states[:, :, :2]
    out = np.zeros(len(states), dtype=bool)
    if len(states) <= window:
        return out
    moved = np.linalg.norm(xy[window:] - xy[:-window], axis=2).max(axis=1)
    away = np.linalg.norm(xy[window:] - goals[None, :, :2], axis=2).max(axis=1) > tolerance
    out[window:] = (moved < motion) & away
    return out


def settings_from(params: Mapping[str, Any]):
    missing, unknown = sorted(set(OWN_KEYS) - set(params)), sorted(set(params) - set(OWN_KEYS))
    if missing or unknown:
        raise ConfigError(f"random_swap campaign: missing {missing}, unknown {unknown}")
    counts = [int(m) for m in params["robot_counts"]]
    if not counts or min(counts) < 2:
        raise ParameterError(f"robot_counts must list robot counts >= 2, got {params['robot_counts']}")
    if params["layout"] not in LAYOUTS:
        raise ParameterError(f"layout must be one of {LAYOUTS}, got {params['layout']!r}")
    base = pose_from_params(params["base"])
    solver_config(base.solver, base.ts_s)  # an unknown solver configuration fails here, before any run
    spacing, jitter = require_positive("spacing_m", params["spacing_m"]), float(params["jitter_m"])
    if not 0.0 <= jitter < spacing - base.d_min_m:
        raise ParameterError(f"jitter_m must lie in [0, spacing_m - d_min_m) = [0, {spacing - base.d_min_m:g}), "
                             f"got {jitter}")
    return dict(base=base, layout=params["layout"], counts=counts,
                radius=require_positive("radius_m", params["radius_m"]), spacing=spacing, jitter=jitter,
                duration=require_positive("max_duration_s", params["max_duration_s"]),
                cpu_fraction=require_positive("cpu_fraction", params["cpu_fraction"]),
                tolerance=float(params["collision_tolerance_m"]),
                stall_window=require_positive("stall_window_s", params["stall_window_s"]),
                stall_motion=require_positive("stall_motion_m", params["stall_motion_m"]))


def problem(p: Mapping[str, Any], seed: int) -> tuple[int, np.ndarray, np.ndarray]:
    """The seed's robot count, starts and goals (the same for every solver configuration)."""
    m = int(np.random.default_rng([seed, 3]).choice(p["counts"]))
    if p["layout"] == "swap":
        return (m, *random_swap(m, p["radius"], seed))
    return (m, *crossing(m, p["radius"], p["spacing"], p["jitter"], seed))


def run_random_swap(params: Mapping[str, Any], seed: int) -> dict[str, Any]:
    p = settings_from(params)
    m, starts, goals = problem(p, seed)
    s = dataclasses.replace(p["base"], starts=tuple(map(tuple, starts)), goals=tuple(map(tuple, goals)),
                            max_duration_s=p["duration"], seed=seed)
    log = run_pose(s, cpu_fraction=p["cpu_fraction"])
    metrics, _ = pose_metrics(s, log)
    collided = bool(metrics["min_pairwise_distance_continuous_m"] < s.d_min_m - p["tolerance"])
    failed_steps = int(metrics["failures"])  # steps whose solve failed (pose_metrics' count)
    reached = bool(metrics["all_reached"])
    window = max(1, int(round(p["stall_window"] / s.ts_s)))
    stalled = stalled_samples(log.states, goals, window, p["stall_motion"], s.goal_position_tolerance_m)
    solve = np.asarray(log.solve_time_s[1:], dtype=float) / s.ts_s
    return {"success": reached and not collided and failed_steps == 0, "reached": reached, "collided": collided,
            "not_reached": not reached, "deadlock": (not reached) and bool(stalled[-1]), "stall": bool(stalled.any()),
            "robots": m, "failed_steps": failed_steps,
            "time_to_goal_s": metrics["time_to_goal_s"] if reached else float("nan"),
            "min_distance_continuous_m": metrics["min_pairwise_distance_continuous_m"],
            "min_distance_samples_m": metrics["min_pairwise_distance_m"],
            "solve_median_over_ts": float(np.median(solve)), "solve_p95_over_ts": float(np.quantile(solve, 0.95)),
            "solve_max_over_ts": float(solve.max()), "steps_over_ts_fraction": float(np.mean(solve > 1.0))}


def check_random_swap(params: Mapping[str, Any]) -> None:
    settings_from(params)


RUNNERS = {
    "random_swap": Runner(
        run=run_random_swap, success="success", rates=("reached", "collided", "not_reached", "deadlock", "stall"),
        values=("time_to_goal_s", "min_distance_continuous_m", "min_distance_samples_m", "solve_median_over_ts",
                "solve_p95_over_ts", "solve_max_over_ts", "steps_over_ts_fraction", "failed_steps", "robots"),
        check=check_random_swap, units={"time_to_goal_s": "s", "min_distance_continuous_m": "m",
                                        "min_distance_samples_m": "m"},
        plotted=("time_to_goal_s", "min_distance_continuous_m", "solve_p95_over_ts"),
        limits={"solve_p95_over_ts": (1.0, "solve time = Ts")},
        description="NMPC pose stabilization on random swap and crossing problems, per solver configuration",
        timed=True),  # solve time / Ts is recorded: a batch claims the whole machine
}
