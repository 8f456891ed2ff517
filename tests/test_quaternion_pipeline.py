"""Sec. 3.2 safety and convergence predicates recomputed from the saved trajectory.csv alone."""

import numpy as np
import pandas as pd
import pytest

from mamp.repro import paths
from mamp.repro.config import load_config
from mamp.repro.results import load_metrics

AVOIDANCE = ["fig_3_15_nav", "fig_3_15_art", "fig_3_18_sim_nav", "fig_3_18_sim_art", "sweep_nav_polar"]


def clearance(field: dict, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Distance to the nearest obstacle or boundary, from the config alone."""
    d = np.full(x.shape, np.inf)
    for cx, cy, r in field["obstacles"]:
        d = np.minimum(d, np.hypot(x - cx, y - cy) - r)
    if field["boundary_radius_m"] is not None:
        d = np.minimum(d, field["boundary_radius_m"] - np.hypot(x, y))
    return d


@pytest.mark.pipeline
@pytest.mark.parametrize("scenario", AVOIDANCE)
def test_collisions_and_convergence_recomputed_from_the_csv(pipeline, scenario):
    folder = paths.scenario_dir("quaternion", scenario, pipeline)
    trajectory = pd.read_csv(folder / "trajectory.csv")
    params = load_config()["quaternion"]["scenarios"][scenario]
    metrics = load_metrics(folder)
    collided = converged = 0
    for _, run in trajectory.groupby("agent"):
        gap = clearance(params["field"], run["x"].to_numpy(), run["y"].to_numpy())
        rho_end = float(np.hypot(run["x"].iloc[-1], run["y"].iloc[-1]))
        if gap.min() <= params["contact_m"] * (1 + 1e-6):
            collided += 1
        else:
            assert gap.min() > 0
        converged += rho_end <= params["rho_tolerance_m"] * (1 + 1e-6)
    assert collided == metrics["collisions"]
    assert converged == metrics["converged_count"]


@pytest.mark.pipeline
@pytest.mark.parametrize("scenario", ["fig_3_14", "fig_3_16_sim"])
def test_position_runs_end_at_the_origin_by_the_csv(pipeline, scenario):
    trajectory = pd.read_csv(paths.scenario_dir("quaternion", scenario, pipeline) / "trajectory.csv")
    ends = trajectory.sort_values("t").groupby("agent").tail(1)
    assert len(ends) == len(load_config()["quaternion"]["scenarios"][scenario]["cases"])
    assert np.all(np.hypot(ends["x"], ends["y"]) < 1e-3)


@pytest.mark.pipeline
def test_lemma_3_2_8_invariant_recomputed_from_the_csv(pipeline):
    """rho / sin(beta) = (x^2 + y^2) / (x sin(theta) - y cos(theta)) is constant (k_w = 2 k_v)."""
    trajectory = pd.read_csv(paths.scenario_dir("quaternion", "fig_3_15_art", pipeline) / "trajectory.csv")
    for _, run in trajectory.groupby("agent"):
        x, y, th = run["x"].to_numpy(), run["y"].to_numpy(), run["theta"].to_numpy()
        ratio = (x**2 + y**2) / (x * np.sin(th) - y * np.cos(th))
        np.testing.assert_allclose(ratio, ratio[0], rtol=1e-4)  # the CSV keeps 10 digits; k_w = 3 k_v deviates by > 1e-2
