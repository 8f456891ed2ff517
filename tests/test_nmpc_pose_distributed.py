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


def test_the_default_adds_the_reported_counts_with_the_first_seed_and_the_full_sweep_every_seed():
    s = distributed_from_params(SCENARIOS["distributed_random"])
    assert s.sweep() == [(m, s.seeds) for m in s.robot_counts] + [(m, s.seeds[:1]) for m in s.reported_robot_counts]
    assert set(s.reported_robot_counts) == {16, 24}
    full = distributed_from_params({**SCENARIOS["distributed_random"], "full_sweep": True})
    assert full.sweep() == [(m, s.seeds) for m in s.full_robot_counts]


def test_circle_swap_is_evenly_spaced_and_antipodal():
    starts, goals = circle_swap(6, 1.5, 3)
    np.testing.assert_allclose(np.linalg.norm(starts[:, :2], axis=1), 1.5)
    gaps = np.linalg.norm(starts[:, :2] - np.roll(starts[:, :2], 1, axis=0), axis=1)
    np.testing.assert_allclose(gaps, 1.5)                                  # a hexagon: the side is the radius
    np.testing.assert_allclose(goals[:, :2], -starts[:, :2])


def test_a_small_sweep_keeps_d_min_recomputed_from_its_trajectory():
    params = {**SCENARIOS["distributed_circle"], "robot_counts": [3], "seeds": [1], "max_duration_s": 8.0,
              "reported_robot_counts": [],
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
    ({"reported_robot_counts": [12]}, "reported_robot_counts must be above target_max_robots"),
    ({"reported_robot_counts": [16], "robot_counts": [2, 16]}, "reported_robot_counts must be above"),
])
def test_bad_settings_are_rejected_by_name(change, message):
    with pytest.raises(ParameterError, match=message):
        distributed_from_params({**SCENARIOS["distributed_random"], **change})


def test_missing_base_is_a_config_error():
    params = {k: v for k, v in SCENARIOS["distributed_random"].items() if k != "base"}
    with pytest.raises(ConfigError, match="base"):
        distributed_from_params(params)


def test_figure_and_table_against_the_centralized_cases():
    """The table's ratios are the centralized median over the distributed one; the figure explains every series."""
    from mamp.nmpc_pose.figures import fig_3_scale_distributed, table_3_scale_distributed
    from mamp.repro.results import SimulationResult
    from mamp.repro.style import hidden_lines, legend_gaps
    results = {}
    for name in NAMES:
        params = {**SCENARIOS[name], "robot_counts": [2], "seeds": [1, 2], "max_duration_s": 4.0, "reported_robot_counts": [],
                  "robot_solver": "reference", "base": {**SCENARIOS[name]["base"], "horizon": 10}}
        results[name] = simulate_distributed(distributed_from_params(params))
    # the centralized cases per layout: the circle's medians are 3x the random ones (compared layout by layout)
    scale = {"layout": np.array(["random"] * 3 + ["circle"] * 3), "m": np.array([2, 2, 4] * 2),
             "seed": np.ones(6, dtype=int), "configuration": np.array(["tuned", "rti", "tuned"] * 2),
             "median_s": np.array([0.04, 0.002, 0.08, 0.12, 0.006, 0.24]), "p95_s": np.zeros(6), "max_s": np.zeros(6),
             "success": np.array([True, True, False] * 2)}
    results["scale"] = SimulationResult(scale, {"ts_s": 0.2})
    table = table_3_scale_distributed(results)
    for _, row in table.iterrows():
        a = results[f"distributed_{row['layout']}"].arrays
        median = float(np.median(a["latency_median_s"][a["m"] == row["m"]]))
        factor = 3.0 if row["layout"] == "circle" else 1.0
        assert row["centralized tuned / distributed median"] == pytest.approx(factor * 0.04 / median)
        assert row["centralized rti / distributed median"] == pytest.approx(factor * 0.002 / median)
        assert row["median / Ts"] == pytest.approx(median / 0.2)
    fig, data = fig_3_scale_distributed(results)
    fig.canvas.draw()
    assert legend_gaps(fig) == [] and hidden_lines(fig) == []
    assert {"centralized tuned median", "centralized rti median", "distributed random median",
            "distributed circle median"} <= set(data["series"])
