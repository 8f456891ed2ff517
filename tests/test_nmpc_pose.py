"""Sec. 3.3 study: settings, safety recomputed from trajectories, helpers and bad input."""

import dataclasses
import statistics

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.nmpc_pose.settings import pose_from_params, scale_from_params, shooting_from_params, timing_from_params
from mamp.nmpc_pose.simulation import random_swap, simulate_pose, time_to_goal
from mamp.repro import paths
from mamp.repro.config import load_config
from mamp.repro.errors import ConfigError, ParameterError

SCENARIOS = load_config()["nmpc_pose"]["scenarios"]
POSE = [name for name, p in SCENARIOS.items() if p["kind"] == "pose"]


def quick(**changes):
    """The m = 2 swap, shortened: a run of a few seconds."""
    params = {**SCENARIOS["m2"], "max_duration_s": 12.0, "horizon": 20, **changes}
    return pose_from_params(params)


@pytest.mark.parametrize("name", POSE)
def test_every_pose_scenario_builds_its_settings(name):
    s = pose_from_params(SCENARIOS[name])
    assert s.n_robots == len(SCENARIOS[name]["goals"])


def test_the_other_kinds_build():
    assert shooting_from_params(SCENARIOS["shooting"]).steps >= 3
    assert timing_from_params(SCENARIOS["timing"]).repeats >= 1
    assert max(scale_from_params(SCENARIOS["scale"]).robot_counts) >= 12


def test_scenario_1_starts_are_the_opposite_vertices_with_the_goal_headings():
    p = SCENARIOS["sc1_sim"]
    starts, goals = np.array(p["starts"]), np.array(p["goals"])
    np.testing.assert_allclose(starts[:, :2], -goals[:, :2])
    np.testing.assert_allclose(starts[:, 2], goals[:, 2])
    # facing the centre: the heading points from the start to the origin
    np.testing.assert_allclose(np.arctan2(-starts[:, 1], -starts[:, 0]), starts[:, 2], atol=1e-3)


@pytest.fixture(scope="module")
def swap_run():
    return quick(), simulate_pose(quick())


def test_distance_recomputed_from_the_trajectory_table(swap_run):
    s, result = swap_run
    traj = result.trajectory
    wide = traj.pivot(index="t", columns="agent", values=["x", "y"])
    d = np.hypot(wide["x"]["robot_1"] - wide["x"]["robot_2"], wide["y"]["robot_1"] - wide["y"]["robot_2"])
    assert d.min() == pytest.approx(result.metrics["min_pairwise_distance_m"], abs=1e-12)
    assert d.min() >= s.d_min_m - 0.01


def test_inputs_respect_the_bounds_and_the_plant_is_not_the_model(swap_run):
    s, result = swap_run
    u = result.arrays["inputs"]
    assert np.abs(u[..., 0]).max() <= s.v_max_mps + 1e-6
    assert np.abs(u[..., 1]).max() <= s.w_max_radps + 1e-6
    assert result.metrics["model_mismatch_max_m"] > 0   # exact plant versus Euler prediction


def test_the_stop_test_ends_the_run(swap_run):
    s, result = swap_run
    e = result.arrays["state_error_norm"]
    if result.metrics["stop_test_met"]:
        assert e[-1] < s.stop_state_norm and np.all(e[:-1] >= s.stop_state_norm)
    else:
        assert result.metrics["steps"] == s.max_steps


def test_a_too_large_d_min_is_rejected_before_solving():
    with pytest.raises(ParameterError, match="d_min_m"):
        quick(starts=[[0.0, 0.0, 0.0], [0.2, 0.0, 0.0]], goals=[[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]])


def test_bad_settings_name_the_parameter():
    with pytest.raises(ParameterError, match="starts and goals"):
        quick(goals=[[1.0, 0.0, 0.0]])
    with pytest.raises(ParameterError, match="solver"):
        quick(solver="fast")
    with pytest.raises(ParameterError, match="r_diag"):
        quick(r_diag=[0.5, 0.0])
    with pytest.raises(ParameterError, match="plant"):
        quick(plant="euler")
    with pytest.raises(ParameterError, match="xy_bound_m"):
        quick(xy_bound_m=0.5)
    with pytest.raises(ConfigError, match="unknown parameter"):
        pose_from_params({**SCENARIOS["m2"], "horizn": 3})


def test_time_to_goal_is_the_last_entry_into_the_tolerance():
    t = np.arange(6.0)
    error = np.array([[1.0], [0.05], [0.2], [0.05], [0.04], [0.01]])
    assert time_to_goal(t, error, 0.1) == 3.0
    assert np.isnan(time_to_goal(t, np.array([[1.0]] * 6), 0.1))


@settings(max_examples=25, deadline=None)
@given(st.integers(2, 14), st.integers(0, 10_000))
def test_random_swaps_are_antipodal_and_spaced(m, seed):
    starts, goals = random_swap(m, 1.5, seed)
    np.testing.assert_allclose(goals[:, :2], -starts[:, :2])
    np.testing.assert_allclose(np.hypot(starts[:, 0], starts[:, 1]), 1.5)
    i, j = np.triu_indices(m, 1)
    spacing = np.linalg.norm(starts[i, :2] - starts[j, :2], axis=1).min()
    assert spacing >= 2 * 1.5 * np.sin(0.8 * np.pi / m / 2) - 1e-9   # jitter at most 20 % of the gap


@pytest.mark.pipeline
@pytest.mark.parametrize("name", [n for n in POSE if len(SCENARIOS[n]["goals"]) > 1])
def test_saved_min_distance_matches_trajectory_csv(pipeline, name):
    folder = paths.scenario_dir("nmpc_pose", name, pipeline)
    traj = pd.read_csv(folder / "trajectory.csv")
    import json

    metrics = json.loads((folder / "metrics.json").read_text())
    x = traj.pivot(index="t", columns="agent", values="x").to_numpy()
    y = traj.pivot(index="t", columns="agent", values="y").to_numpy()
    i, j = np.triu_indices(x.shape[1], 1)
    d = np.hypot(x[:, i] - x[:, j], y[:, i] - y[:, j]).min()
    assert d == pytest.approx(metrics["min_pairwise_distance_m"], abs=1e-8)


def test_computational_cost_sums_the_cpu_time_of_the_steps_after_the_first(swap_run):
    """Recomputed from the saved per-step CPU times of the run (not from the helper): per simulated second over
    the steps after the first (each covers one Ts), and the IPOPT iterations likewise."""
    from mamp.nmpc_pose.simulation import computational_cost, run_pose

    s, _ = swap_run
    log = run_pose(s)
    cpu, iterations = log.cpu_time_s, log.iterations
    assert cpu.size > 10 and np.all(cpu > 0)                       # the run solved steps and timed them
    cost = computational_cost(log)
    seconds = (cpu.size - 1) * s.ts_s
    assert cost["cpu_time_per_simulated_s"] == pytest.approx(sum(cpu.tolist()[1:]) / seconds, rel=1e-9)
    assert cost["iterations_per_simulated_s"] == pytest.approx(sum(iterations.tolist()[1:]) / seconds, rel=1e-9)
    assert cost["cpu_time_median_s"] == pytest.approx(statistics.median(cpu.tolist()[1:]), rel=1e-12)


def test_tuning_scenarios_differ_from_scenario_1_only_in_ts_and_horizon():
    """The Sec. 3.3.5 sweep: the same layout, weights, bounds and time cap as sc1_sim; only Ts or N_P differ."""
    base = SCENARIOS["sc1_sim"]
    expected = {"sc1_ts005": (0.05, 50), "sc1_ts02": (0.2, 50), "sc1_ts005_np100": (0.05, 100),
                "sc1_ts02_np25": (0.2, 25), "sc1_np25": (0.1, 25), "sc1_np110": (0.1, 110)}
    for name, (ts, horizon) in expected.items():
        p = SCENARIOS[name]
        assert (p["ts_s"], p["horizon"]) == (ts, horizon)
        assert {k: v for k, v in p.items() if k not in ("ts_s", "horizon")} == \
            {k: v for k, v in base.items() if k not in ("ts_s", "horizon")}
    assert (base["ts_s"], base["horizon"]) == (0.1, 50)            # Table 3.1
