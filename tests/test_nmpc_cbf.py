"""Sec. 3.4 study: desired trajectories consistent with Eq. (3.94), settings and bad input, safety recomputed."""

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.nmpc.obstacle_distance import ObstacleDistance
from mamp.nmpc_cbf.settings import track_from_params
from mamp.nmpc_cbf.simulation import (barrier_values, cbc_residuals, cbc_residuals_between_samples, dense_states,
                                      obstacle_clearance, robot_clearance, settle_time, simulate_layout, simulate_track,
                                      static_parameters)
from mamp.nmpc_cbf.trajectories import LanePath, desired, smoothstep, start_states
from mamp.repro.config import load_config
from mamp.repro.errors import ParameterError
from mamp.robots.unicycle import axle_from_offset, offset_rhs, offset_stepper

SCENARIOS = load_config()["nmpc_cbf"]["scenarios"]
TRACK = [name for name, p in SCENARIOS.items() if p["kind"] == "track"]


def params(name="change_obs_cbc01", **changes):
    return {**SCENARIOS[name], **changes}


@pytest.mark.parametrize("name", list(SCENARIOS))
def test_every_scenario_builds_its_settings(name):
    s = track_from_params(SCENARIOS[name])
    assert s.n_robots == 4 and s.max_steps == round(s.duration_s / s.ts_s)


def test_smoothstep_ends_at_rest():
    f, df, ddf = smoothstep(np.array([0.0, 1.0]))
    np.testing.assert_allclose(f, [0, 1])
    np.testing.assert_allclose(df, [0, 0])
    np.testing.assert_allclose(ddf, [0, 0])
    xi = np.linspace(0, 1, 2001)
    f, df, _ = smoothstep(xi)
    np.testing.assert_allclose(np.gradient(f, xi), df, atol=1e-5)


@settings(max_examples=40, deadline=None)
@given(psi=st.floats(-3.1, 3.1), speed=st.floats(0.02, 0.15), shift=st.floats(-0.5, 0.5),
       duration=st.floats(3.0, 8.0), a=st.floats(0.01, 0.2), t=st.floats(0.2, 11.8))
def test_desired_trajectory_satisfies_eq_3_94(psi, speed, shift, duration, a, t):
    """The controlled point's desired velocity is f(x_d, u_d) of Eq. (3.94), curves included (central difference)."""
    path = LanePath((0.3, -0.2), psi, speed, ((1.0, duration, shift),))
    h = 1e-6
    times = np.array([t - h, t, t + h])
    x, u = desired(path, times, 12.0, a)
    rate = (x[2] - x[0]) / (2 * h)
    np.testing.assert_allclose(rate, offset_rhs(x[1], u[1], a), atol=2e-5)


@settings(max_examples=30, deadline=None)
@given(psi=st.floats(-3.1, 3.1), shift=st.floats(-0.5, 0.5), a=st.floats(0.01, 0.2), t=st.floats(0.0, 12.0))
def test_heading_is_the_tangent_of_the_axle_path_and_the_point_is_a_ahead(psi, shift, a, t):
    path = LanePath((0.0, 0.0), psi, 0.1, ((2.0, 6.0, shift),))
    h = 1e-6
    x, _ = desired(path, np.array([t, t + h]), 12.0, a)
    axle = axle_from_offset(x, a)
    step = axle[1, :2] - axle[0, :2]
    if t + h < 12.0:
        assert np.arctan2(step[1], step[0]) == pytest.approx(x[0, 2], abs=1e-4)
    moving = desired(path, np.array([t]), 12.0, a)[1][0, 0]
    assert moving >= 0.1 - 1e-12 if t < 12.0 else moving == 0.0


def test_holding_after_the_path_keeps_the_end_pose_and_zero_inputs():
    path = LanePath((0.0, 0.0), 0.4, 0.1, ((1.0, 3.0, 0.2),))
    x, u = desired(path, np.array([5.0, 6.0, 9.0]), 5.0, 0.05)
    np.testing.assert_allclose(x[1:], np.repeat(x[:1], 2, axis=0))
    np.testing.assert_allclose(u, 0.0)


def test_exact_plant_follows_the_desired_trajectory_under_its_desired_inputs():
    """Open loop: the plant driven by u_d stays on x_d (Eq. 3.94 integrated exactly, smooth inputs)."""
    s = track_from_params(params())
    t = np.arange(s.max_steps + 1) * s.ts_s
    xd, ud = s.desired(t)
    step = offset_stepper(s.offset_a_m)
    x = xd[0]
    worst = 0.0
    for k in range(len(t) - 1):
        x = step(x, ud[k], s.ts_s)
        worst = max(worst, float(np.abs(x[:, :2] - xd[k + 1, :, :2]).max()))
    assert worst < 0.01     # a held input over Ts against smooth u_d: O(Ts) per lane change, no drift


def test_starts_are_on_the_trajectory_or_beside_it():
    s = track_from_params(params("merge_obs_cbc01"))
    xd, _ = s.desired(np.zeros(1))
    offset = s.starts[:, :2] - xd[0, :, :2]
    np.testing.assert_allclose(np.abs(offset[:, 1]), 0.35)
    np.testing.assert_allclose(offset[:, 0], 0.0, atol=1e-12)
    assert start_states(s.paths, (0.0,) * 4, 14.0, 0.05).shape == (4, 3)


# --------------------------------------------------------------------------- layouts (Figs 3.45-3.47)

@pytest.mark.parametrize("name", ["cross_layout", "merge_layout", "change_layout"])
def test_layouts_are_consistent_with_the_model_and_start_clear(name):
    m = simulate_layout(track_from_params(SCENARIOS[name])).metrics
    assert m["model_residual_max"] < 1e-4
    assert m["start_min_obstacle_clearance_m"] > 0 and m["start_min_robot_clearance_m"] > 0
    assert m["end_min_obstacle_clearance_m"] > 0       # every path's end can be reached
    assert m["desired_v_max_mps"] <= 0.2 and m["desired_w_max_radps"] <= 1.5


def test_layout_descriptions_of_the_text():
    cross = simulate_layout(track_from_params(SCENARIOS["cross_layout"])).metrics
    merge = simulate_layout(track_from_params(SCENARIOS["merge_layout"])).metrics
    assert cross["paths_cutting_an_obstacle"] == 3 and cross["desired_min_robot_clearance_m"] < -0.1
    assert merge["desired_collinear_max_offset_m"] < 1e-9 and merge["obstacles_tangent_max_gap_m"] < 1e-9


# --------------------------------------------------------------------------- bad input, before any solve

@pytest.mark.parametrize("changes, message", [
    ({"beta": 0.0}, "beta must be positive"),
    ({"beta": -0.1}, "beta must be positive"),
    ({"beta": 1.0, "form": "discrete"}, "beta must be below 1"),
    ({"offset_a_m": 0.0}, "offset_a_m"),
    ({"offset_a_m": -0.05}, "offset_a_m"),
    ({"obstacles": [[-1.25, 0.18, 0.15]]}, "obstacles: obstacle 1 overlaps robot 1's start"),
    ({"start_lateral_m": [0.0, 0.3, 0.0, 0.0]}, "robots 1 and 2 start"),
    ({"xy_bound_m": 1.0}, "paths: a desired trajectory leaves the state bounds"),
    ({"v_min_mps": -0.1}, "v_min_mps"),
    ({"form": "implicit"}, "form must be one of"),
    ({"constraint": "potential"}, "constraint must be one of"),
    ({"start_lateral_m": [0.0]}, "start_lateral_m needs one entry per robot"),
    ({"path_duration_s": 5.0}, "lane changes end at"),
])
def test_bad_input_is_rejected_by_name(changes, message):
    with pytest.raises(ParameterError, match=message):
        track_from_params(params(**changes))


def test_a_desired_speed_above_v_max_is_rejected():
    p = params()
    p["paths"] = [dict(path, speed_mps=0.25) for path in p["paths"]]
    p["xy_bound_m"] = 12.0                      # room for 40 s at 0.25 m/s: only the speed is wrong
    with pytest.raises(ParameterError, match="paths: a desired speed"):
        track_from_params(p)


def test_obstacle_distance_piece_checks_its_start():
    piece = ObstacleDistance(1)
    values = {"x0": np.array([0.0, 0.0, 0.0]), "robot_radii": np.array([[0.16]]),
              "obstacle_centres": np.array([[0.1], [0.0]]), "obstacle_radii": np.array([[0.15]]),
              "obstacle_velocities": np.zeros((2, 1))}
    with pytest.raises(ParameterError, match="obstacle 1 overlaps robot 1's start"):
        piece.check(values, True, 1)
    with pytest.raises(ParameterError, match="n_obstacles"):
        ObstacleDistance(0)


# --------------------------------------------------------------------------- metrics from raw trajectories

def test_clearances_and_residuals_by_hand():
    states = np.array([[[0.0, 0.0, 0.0], [1.0, 0.0, np.pi]], [[0.1, 0.0, 0.0], [0.9, 0.0, np.pi]]])
    inputs = np.array([[[0.1, 0.0], [0.1, 0.0]]])
    obstacles = np.array([[0.5, 0.5, 0.1]])
    r = 0.16
    np.testing.assert_allclose(robot_clearance(states, r), [1.0 - 0.32, 0.8 - 0.32])
    d = np.hypot(0.5, 0.5)
    assert obstacle_clearance(states[:1], r, obstacles)[0] == pytest.approx(d - 0.26)
    h = barrier_values(states, r, obstacles)
    assert h[0, 0] == pytest.approx(1.0 - 0.32 ** 2)
    res = cbc_residuals(states, inputs, r, obstacles, 0.05, 0.1)
    # head-on at 0.1 m/s each: d|p1 - p2|^2/dt = 2 (p1 - p2) . (v1 - v2) = 2 (-1)(0.2) = -0.4
    assert res["continuous"][0, 0] == pytest.approx(-0.4 + 0.1 * h[0, 0])
    assert res["discrete"][0, 0] == pytest.approx(h[1, 0] - h[0, 0] + 0.1 * h[0, 0])


@settings(max_examples=30, deadline=None)
@given(v=st.floats(0.0, 0.2), w=st.floats(-1.5, 1.5), beta=st.floats(0.05, 0.5), substeps=st.integers(1, 6))
def test_between_samples_the_cbc_agrees_with_the_sampled_rows_at_the_samples(v, w, beta, substeps):
    """At t_k the continuous residual between samples is the sampled one; at t_k+1 the discrete one is."""
    states0 = np.array([[0.0, 0.0, 0.0], [0.6, 0.1, np.pi]])
    inputs = np.tile(np.array([[v, w], [v, -w]]), (3, 1, 1))
    plant = offset_stepper(0.05, "exact")
    dense = dense_states(np.stack([states0] * 4), inputs, 0.05, substeps, plant)
    states = dense[::substeps]
    obstacles = np.array([[0.3, 0.4, 0.1]])
    sampled = cbc_residuals(states, inputs, 0.1, obstacles, 0.05, beta)
    between = cbc_residuals_between_samples(dense, inputs, substeps, 0.1, obstacles, 0.05, beta)
    np.testing.assert_allclose(between["continuous"][::substeps], sampled["continuous"], atol=1e-12)
    np.testing.assert_allclose(between["discrete"][substeps - 1::substeps], sampled["discrete"], atol=1e-12)


def test_between_samples_catches_a_cbc_violation_that_the_sample_does_not_show():
    """One held input straight at an obstacle: the continuous CBC holds at t_0 and fails inside the interval."""
    a, beta, r, substeps = 0.05, 0.6, 0.1, 10
    obstacles = np.array([[1.0, 0.0, 0.1]])
    x0 = np.array([[0.5, 0.0, 0.0]])                      # h = 0.25 - 0.04 = 0.21; dh/dt = -2 (0.5) v
    u = np.array([[[0.1, 0.0]]])                          # -0.1 + 0.6 (0.21) = +0.026 at t_0
    dense = dense_states(x0[None], u, 1.0, substeps, offset_stepper(a, "exact"))
    sampled = cbc_residuals(dense[::substeps], u, r, obstacles, a, beta)["continuous"]
    between = cbc_residuals_between_samples(dense, u, substeps, r, obstacles, a, beta)["continuous"]
    assert sampled.min() == pytest.approx(0.026) and between.min() < 0   # t = 0.9: -0.082 + 0.6 (0.1281) < 0


def test_settle_time():
    t = np.arange(5.0)
    e = np.array([[0.3], [0.1], [0.01], [0.2], [0.01]])
    assert settle_time(t, e, 0.05) == 4.0
    assert np.isnan(settle_time(t, np.array([[0.0], [0.0], [0.0], [0.0], [0.2]]), 0.05))


def test_static_parameters_match_the_constraint():
    cbc = static_parameters(track_from_params(params()))
    assert set(cbc) == {"beta", "robot_radii", "obstacle_centres", "obstacle_radii", "obstacle_velocities"}
    dist = static_parameters(track_from_params(params("change_free_cbc01", constraint="distance")))
    assert set(dist) == {"d_min"} and dist["d_min"][0, 0] == pytest.approx(0.32)


@pytest.fixture(scope="module")
def short_run():
    """Lane Changing with obstacles cut to 2 s of straight lanes and Np = 10 (a few seconds of CPU)."""
    s = track_from_params(params(path_duration_s=2.0, hold_s=0.0, horizon=10, settle_window_s=1.0,
                                 paths=[dict(p, changes=[]) for p in SCENARIOS["change_obs_cbc01"]["paths"]]))
    return s, simulate_track(s)


def test_clearance_recomputed_from_the_trajectory_table(short_run):
    s, result = short_run
    wide = result.trajectory.pivot(index="t", columns="agent", values=["x", "y"])
    xs, ys = wide["x"].to_numpy(), wide["y"].to_numpy()
    gaps = [np.hypot(xs[:, i] - xs[:, j], ys[:, i] - ys[:, j]) - 2 * s.robot_radius_m
            for i in range(4) for j in range(i + 1, 4)]
    assert np.min(gaps) == pytest.approx(result.metrics["min_robot_clearance_samples_m"], abs=1e-12)
    assert result.metrics["min_robot_clearance_m"] <= result.metrics["min_robot_clearance_samples_m"] + 1e-12


def test_the_continuous_cbc_holds_on_the_plant_at_solved_steps(short_run):
    s, result = short_run
    a = result.arrays
    solved = ~a["fallback"]
    assert np.min(a["cbc_residual_continuous"][solved]) >= -1e-4
    assert result.metrics["input_bound_excess"] <= 1e-6 and result.metrics["min_v_mps"] >= -1e-9


def test_the_continuous_cbc_keeps_every_barrier_above_its_gronwall_bound(short_run):
    """dh/dt >= -beta h at the samples makes h(t) >= h(0) exp(-beta t) on the plant (to O(Ts) per step)."""
    s, result = short_run
    a = result.arrays
    h = barrier_values(a["states"], s.robot_radius_m, a["obstacles"])
    bound = h[0] * np.exp(-s.beta * a["t"])[:, None]
    assert np.all(h >= bound - 1e-3)
