"""Campaign (d) of Sec. 3.5 (beyond the dissertation): NMPC-LBF among random obstacle fields.

``obstacle_field``: one robot drives from ``start`` to ``goal`` through a seeded field of static circles drawn
in a corridor around the straight line (:func:`mamp.repro.obstacle_fields.corridor_obstacles`), with the run
settings of the study's scenarios (``base``: Ts, N_p, Q, R, bounds, beta, the LiDAR, the network and its
training). Each variant is one barrier: ``learned`` (NMPC-LBF, the barrier a network learns online from the
robot's LiDAR, Eq. 3.98-3.101: :func:`mamp.nmpc_lbf.simulation.run_learned`) or ``true_barrier`` (the same NMPC with
the true barrier of Eq. 3.89 of the obstacles it is told: :func:`mamp.nmpc_lbf.simulation.run_baseline`).
Recorded per run, judged on the truth between samples (``substeps``): success (goal within its tolerance, no
collision), collision (clearance below ``-collision_tolerance_m``), the smallest clearance, time to goal,
failed steps. The same seed draws the same field for every variant.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from mamp.nmpc_lbf.settings import LbfSettings, lbf_from_params
from mamp.nmpc_lbf.simulation import run_baseline, run_learned, run_metrics
from mamp.repro.campaign import Runner
from mamp.repro.errors import ConfigError, ParameterError
from mamp.repro.obstacle_fields import CorridorField, corridor_obstacles, segment_cuts
from mamp.repro.params import from_params

OWN_KEYS = ("base", "barrier", "field", "start", "goal", "collision_tolerance_m")
BARRIERS = ("learned", "true_barrier")  # not "true": YAML 1.1 reads it as a boolean


def field_settings(params: Mapping[str, Any], seed: int | None = None) -> tuple[LbfSettings, str, float]:
    """The run's settings: ``base`` with one robot from ``start`` to ``goal`` and (given a seed) its obstacles."""
    missing, unknown = sorted(set(OWN_KEYS) - set(params)), sorted(set(params) - set(OWN_KEYS))
    if missing or unknown:
        raise ConfigError(f"obstacle_field campaign: missing {missing}, unknown {unknown}")
    if params["barrier"] not in BARRIERS:
        raise ParameterError(f"barrier must be one of {BARRIERS}, got {params['barrier']!r}")
    field = from_params(CorridorField, params["field"])
    tolerance = float(params["collision_tolerance_m"])
    if not (np.isfinite(tolerance) and tolerance >= 0):
        raise ParameterError(f"collision_tolerance_m must be >= 0, got {tolerance}")
    base = {k: v for k, v in params["base"].items() if k != "kind"}
    start, goal = [float(v) for v in params["start"]], [float(v) for v in params["goal"]]
    if field.end_clearance_m <= float(base["robot_radius_m"]):
        raise ParameterError(f"field.end_clearance_m ({field.end_clearance_m}) must exceed robot_radius_m "
                             f"({base['robot_radius_m']}): a circle would overlap the start or the goal")
    obstacles = np.zeros((0, 3))
    if seed is not None:
        obstacles = corridor_obstacles(np.random.default_rng([seed, 7]), start, goal, field)
    rows = [[x, y, r, 0.0, 0.0] for x, y, r in obstacles.tolist()]   # static circles (zero velocity)
    s = lbf_from_params({**base, "starts": [start], "goals": [goal], "obstacles": rows,
                         "seed": int(seed or 0), "baseline": False})
    return s, params["barrier"], tolerance


def run_obstacle_field(params: Mapping[str, Any], seed: int) -> dict[str, Any]:
    s, barrier, tolerance = field_settings(params, seed)
    log = run_learned(s)[0] if barrier == "learned" else run_baseline(s)
    metrics, _, _ = run_metrics(s, log, "")
    clearance = metrics["min_clearance_m"]
    clearance = float("inf") if clearance is None else float(clearance)
    collided = bool(clearance < -tolerance)
    reached = bool(metrics["all_reached"])
    failed = int(metrics["failures"])
    obstacles = np.asarray(s.obstacle_array, dtype=float).reshape(-1, 5)[:, :3]
    return {"success": reached and not collided, "reached": reached, "collided": collided,
            "any_failed_step": failed > 0, "obstacles": len(obstacles),
            "path_blocks": segment_cuts(obstacles, s.starts[0], s.goals[0], s.robot_radius_m),
            "min_clearance_m": clearance, "min_clearance_samples_m": metrics["min_clearance_at_samples_m"],
            "time_to_goal_s": metrics["time_to_goal_s"], "max_final_distance_m": metrics["max_final_distance_m"],
            "failed_steps": failed, "fallback_steps": int(metrics["fallback_steps"]), "steps": int(metrics["steps"])}


def check_obstacle_field(params: Mapping[str, Any]) -> None:
    field_settings(params)


RUNNERS = {
    "obstacle_field": Runner(
        run=run_obstacle_field, success="success", rates=("reached", "collided", "any_failed_step"),
        values=("min_clearance_m", "min_clearance_samples_m", "time_to_goal_s", "max_final_distance_m", "obstacles",
                "path_blocks", "failed_steps", "fallback_steps", "steps"),
        check=check_obstacle_field,
        units={"min_clearance_m": "m", "min_clearance_samples_m": "m", "time_to_goal_s": "s",
               "max_final_distance_m": "m"},
        plotted=("min_clearance_m", "time_to_goal_s"),
        limits={"min_clearance_m": (0.0, "contact (clearance 0)")},
        description="NMPC-LBF and the true-barrier NMPC through random obstacle fields"),
}
