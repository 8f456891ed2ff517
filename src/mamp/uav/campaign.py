"""Campaign of Sec. 3.6 (beyond the dissertation): UAV tracking through random failures.

``random_failures``: N UAVs (the variant) take off from seeded random ground positions and
track the target of the base scenario; 1 to N-2 of them (the count drawn uniformly per seed)
fail at seeded random times at least ``min_failure_gap_s`` apart (as the failure sweep,
:func:`mamp.uav.simulation.sweep_failures`). Recorded: whether the centroid reconverged after
every failure (to ``reconvergence_tolerance_m``), the longest reconvergence time, the minimum
distance between flying UAVs, and a collision when that distance falls below
``collision_distance_m`` (chosen). Parameters: ``campaigns.<name>.params`` in the config.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

import numpy as np

from mamp.repro.campaign import Runner
from mamp.repro.errors import ConfigError, require_int_at_least, require_positive
from mamp.uav.settings import SweepSettings, sweep_from_params
from mamp.uav.simulation import simulate_tracking, sweep_failures, sweep_start_positions

OWN_KEYS = ("n_uavs", "collision_distance_m")  # this runner's keys; the rest is a failure sweep's


def settings_from(params: Mapping[str, Any]) -> tuple[SweepSettings, int, float]:
    """The sweep settings (base run, windows, boxes), N and the collision distance."""
    missing = sorted(set(OWN_KEYS) - set(params))
    if missing:
        raise ConfigError(f"missing parameter(s) {missing} for the random_failures campaign")
    n = require_int_at_least("n_uavs", params["n_uavs"], 3)
    collision = require_positive("collision_distance_m", params["collision_distance_m"])
    sweep = {k: v for k, v in params.items() if k not in OWN_KEYS}
    sweep.update(n_uavs=[n], seeds=[0])
    return sweep_from_params(sweep), n, collision


def run_random_failures(params: Mapping[str, Any], seed: int) -> dict[str, Any]:
    settings, n, collision = settings_from(params)
    rng = np.random.default_rng([seed, n])
    count = int(rng.integers(1, n - 1))  # 1 .. N-2 failures
    start = sweep_start_positions(rng, n, settings)
    failures = sweep_failures(rng, n, count, settings)
    m = simulate_tracking(dataclasses.replace(settings.base, initial_positions_m=tuple(map(tuple, start)),
                                              failures=failures)).metrics
    reconverged = bool(m["all_reconverged"])
    collided = bool(m["min_distance_active_m"] < collision)
    return {"ok_tracking": reconverged and not collided, "reconverged": reconverged, "collided": collided,
            "distance_bound_holds": bool(m["distance_bound_holds"]), "failures": count,
            "reconvergence_max_s": m["reconvergence_time_max_s"], "min_distance_m": m["min_distance_active_m"],
            "first_failure_s": failures[0].time_s}


def check_random_failures(params: Mapping[str, Any]) -> None:
    settings_from(params)


RUNNERS = {
    "random_failures": Runner(
        run=run_random_failures, success="ok_tracking", rates=("reconverged", "collided", "distance_bound_holds"),
        values=("reconvergence_max_s", "min_distance_m", "failures"), check=check_random_failures,
        units={"reconvergence_max_s": "s", "min_distance_m": "m"}, plotted=("reconvergence_max_s", "min_distance_m"),
        description="Eq. (3.116) through 1 to N-2 random UAV failures"),
}
