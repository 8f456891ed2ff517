"""Campaign (d) of Sec. 3.4 (beyond the dissertation): the NMPC of Eq. (3.93) among random obstacle fields.

``obstacle_field``: one robot tracks a straight desired trajectory (Eq. 3.91, the axle's lane along
``heading_rad`` at ``speed_mps``) through a seeded field of static circles drawn in a corridor around it
(:func:`mamp.repro.obstacle_fields.corridor_obstacles`, most of them cut the path), with the run settings of
the study's scenarios (``base``: Ts, N_P, Q, R, bounds, radii, a of Eq. 3.94). Each variant is one safety
constraint: the continuous CBC of Eq. (3.88), its discrete form, or the plain distance constraint (Sec. 3.3's
analogue of Eq. 3.68). Recorded per run, recomputed from the exact plant between samples (``substeps``):

- success: the robot ends within ``end_tolerance_m`` of its path's end with no collision and no failed step;
- collided: the smallest clearance (distance minus radii) below ``-collision_tolerance_m``;
- the smallest clearance, between samples and at the samples, the number of circles and how many block the
  straight path of the robot's disc, failed and fallback steps, the largest tracking error and the solve times
  against Ts.

The same seed draws the same field for every variant.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from mamp.nmpc_cbf.settings import TrackSettings, track_from_params
from mamp.nmpc_cbf.simulation import run_track, track_metrics
from mamp.repro.campaign import Runner
from mamp.repro.errors import ConfigError, ParameterError
from mamp.repro.obstacle_fields import CorridorField, corridor_obstacles, segment_cuts
from mamp.repro.params import from_params

OWN_KEYS = ("base", "field", "origin_m", "heading_rad", "speed_mps", "collision_tolerance_m")


def path_ends(s: TrackSettings) -> tuple[np.ndarray, np.ndarray]:
    """The controlled point's desired start and end positions (Eq. 3.91 at t = 0 and at the path's end)."""
    xd, _ = s.desired(np.array([0.0, s.path_duration_s]))
    return xd[0, 0, :2], xd[1, 0, :2]


def field_settings(params: Mapping[str, Any], seed: int | None = None) -> tuple[TrackSettings, CorridorField, float]:
    """The run's settings: ``base`` with one straight path and (given a seed) the seed's obstacle field."""
    missing, unknown = sorted(set(OWN_KEYS) - set(params)), sorted(set(params) - set(OWN_KEYS))
    if missing or unknown:
        raise ConfigError(f"obstacle_field campaign: missing {missing}, unknown {unknown}")
    field = from_params(CorridorField, params["field"])
    tolerance = float(params["collision_tolerance_m"])
    if not (np.isfinite(tolerance) and tolerance >= 0):
        raise ParameterError(f"collision_tolerance_m must be >= 0, got {tolerance}")
    path = {"origin": list(params["origin_m"]), "heading_rad": float(params["heading_rad"]),
            "speed_mps": float(params["speed_mps"]), "changes": []}
    base = {k: v for k, v in params["base"].items() if k != "kind"}
    free = track_from_params({**base, "paths": [path], "start_lateral_m": [0.0], "obstacles": []})
    if field.end_clearance_m <= free.robot_radius_m:
        raise ParameterError(f"field.end_clearance_m ({field.end_clearance_m}) must exceed robot_radius_m "
                             f"({free.robot_radius_m}): a circle would overlap the start or the path's end")
    if seed is None:
        return free, field, tolerance
    start, end = path_ends(free)
    obstacles = corridor_obstacles(np.random.default_rng([seed, 7]), start, end, field)
    return track_from_params({**base, "paths": [path], "start_lateral_m": [0.0], "obstacles": obstacles.tolist()}), \
        field, tolerance


def run_obstacle_field(params: Mapping[str, Any], seed: int) -> dict[str, Any]:
    s, _, tolerance = field_settings(params, seed)
    log = run_track(s)
    metrics, _ = track_metrics(s, log)
    start, end = path_ends(s)
    collided = bool(metrics["min_clearance_m"] < -tolerance)
    failed = int(metrics["failures"])
    reached = bool(metrics["all_reached_end"])
    solve = np.asarray(log.solve_time_s[1:], dtype=float) / s.ts_s
    return {"success": reached and not collided and failed == 0, "reached_end": reached, "collided": collided,
            "any_failed_step": failed > 0, "obstacles": len(s.obstacles),
            "path_blocks": segment_cuts(np.array(s.obstacles), start, end, s.robot_radius_m), "failed_steps": failed,
            "fallback_steps": int(metrics["fallback_steps"]),
            "min_clearance_m": metrics["min_clearance_m"],
            "min_clearance_samples_m": metrics.get("min_obstacle_clearance_samples_m", float("inf")),
            "max_end_distance_m": metrics["max_end_distance_m"],
            "max_tracking_error_m": metrics["max_tracking_error_m"],
            "solve_p95_over_ts": float(np.quantile(solve, 0.95)), "solve_max_over_ts": float(solve.max())}


def check_obstacle_field(params: Mapping[str, Any]) -> None:
    field_settings(params)


RUNNERS = {
    "obstacle_field": Runner(
        run=run_obstacle_field, success="success", rates=("reached_end", "collided", "any_failed_step"),
        values=("min_clearance_m", "min_clearance_samples_m", "max_end_distance_m", "max_tracking_error_m",
                "obstacles", "path_blocks", "failed_steps", "fallback_steps", "solve_p95_over_ts", "solve_max_over_ts"),
        check=check_obstacle_field,
        units={"min_clearance_m": "m", "min_clearance_samples_m": "m", "max_end_distance_m": "m",
               "max_tracking_error_m": "m"},
        plotted=("min_clearance_m", "max_end_distance_m"),
        limits={"min_clearance_m": (0.0, "contact (clearance 0)")},
        description="NMPC with barrier conditions (Eq. 3.93) through random obstacle fields, per safety constraint",
        timed=True),  # solve time / Ts is recorded: a batch claims the whole machine
}
