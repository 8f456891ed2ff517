"""The nmpc_pose distributed scenarios: settings, layouts, a small sweep recomputed from its trajectory, bad input."""

import numpy as np
import pytest

from mamp.nmpc_pose.distributed import circle_swap, distributed_from_params, simulate_distributed
from mamp.repro.config import load_config
from mamp.repro.errors import ConfigError, ParameterError

SCENARIOS = load_config()["nmpc_pose"]["scenarios"]
NAMES = ("distributed_random", "distributed_circle")


@pytest.mark.parametrize("name", NAMES)
def test_the_distributed_scenarios_build_and_judge_m_up_to_12(name):
    s = distributed_from_params(SCENARIOS[name])
    assert s.target_max_robots == 12 and max(s.robot_counts) == 12 and len(s.seeds) >= 3
    assert set(s.full_robot_counts) >= {2, 4, 6, 8, 12, 16, 24}
    assert s.base.prediction == "exact" and s.base.plant == "exact"      # what the safety argument needs


def test_circle_swap_is_evenly_spaced_and_antipodal():
    starts, goals = circle_swap(6, 1.5, 3)
    np.testing.assert_allclose(np.linalg.norm(starts[:, :2], axis=1), 1.5)
    gaps = np.linalg.norm(starts[:, :2] - np.roll(starts[:, :2], 1, axis=0), axis=1)
    np.testing.assert_allclose(gaps, 1.5)                                  # a hexagon: the side is the radius
    np.testing.assert_allclose(goals[:, :2], -starts[:, :2])


def test_a_small_sweep_keeps_d_min_recomputed_from_its_trajectory():
    params = {**SCENARIOS["distributed_circle"], "robot_counts": [3], "seeds": [1], "max_duration_s": 8.0,
              "robot_solver": "reference", "base": {**SCENARIOS["distributed_circle"]["base"], "horizon": 12}}
    result = simulate_distributed(distributed_from_params(params))
    traj = result.trajectory
    wide = traj.pivot(index="t", columns="agent", values=["x", "y"])
    names = sorted(traj["agent"].unique())
    xy = np.stack([np.column_stack([wide["x"][n], wide["y"][n]]) for n in names], axis=1)
    i, j = np.triu_indices(len(names), 1)
    samples = float(np.linalg.norm(xy[:, i] - xy[:, j], axis=-1).min())
    assert samples == pytest.approx(result.metrics["all_min_distance_between_samples_m"], abs=0.01)
    assert samples >= result.metrics["all_min_distance_between_samples_m"] >= 0.3
    assert result.metrics["all_collisions"] == 0


@pytest.mark.parametrize("change, message", [
    ({"layout": "grid"}, "layout must be one of"),
    ({"coordination": "gossip"}, "coordination must be one of"),
    ({"rounds": -1}, "rounds must be an integer >= 1"),
    ({"seeds": []}, "seeds must list at least one value"),
    ({"detour_m": 0.0}, "detour_m must be a positive"),
    ({"robot_solver": "snopt"}, "robot_solver must be one of"),
    ({"robot_max_iter": 0}, "robot_max_iter must be an integer >= 1"),
])
def test_bad_settings_are_rejected_by_name(change, message):
    with pytest.raises(ParameterError, match=message):
        distributed_from_params({**SCENARIOS["distributed_random"], **change})


def test_missing_base_is_a_config_error():
    params = {k: v for k, v in SCENARIOS["distributed_random"].items() if k != "base"}
    with pytest.raises(ConfigError, match="base"):
        distributed_from_params(params)
