"""Sec. 2.2.3 simulations: invariants recomputed from the saved arrays of short runs."""

import dataclasses

import numpy as np
import pytest

from mamp.octopus import STUDY
from mamp.octopus.model import forward_kinematics, leg_lengths, quaternion_to_matrix, segment_volume
from mamp.octopus.settings import TimingSettings, TrackingSettings, sweep_from_params, tracking_from_params
from mamp.octopus.simulation import simulate_timing, simulate_tracking
from mamp.octopus.trajectories import reference, target_points
from mamp.repro.config import load_config
from mamp.repro.errors import ConfigError, ParameterError

CONFIG = load_config()["octopus"]["scenarios"]


def short(line: str = "line", **changes) -> TrackingSettings:
    """The configured run with fewer points and segments, to keep the tests quick."""
    base = tracking_from_params(CONFIG[line])
    return dataclasses.replace(base, **{"n_points": 4, "n_segments": 8, "samples_per_interval": 6, **changes})


@pytest.fixture(scope="module")
def line_run():
    return simulate_tracking(short("line"))


def test_every_point_is_reached_and_the_error_decays_at_k(line_run):
    m = line_run.metrics
    assert m["all_points_reached"] and m["switch_failures"] == 0 and m["singular"] == "none"
    assert m["closed_loop_max_rel_deviation"] < 1e-6     # Eq. (2.60)
    assert m["dwell_max_rel_error"] < 1e-6               # Eq. (2.62)
    assert m["jv_full_rank"] and m["jv_min_eig_ratio"] > 0


def test_tip_enters_each_gamma_ball_recomputed_from_the_trajectory_csv(line_run):
    """Safety-style predicate from the tidy table alone: at each switch the tip is gamma from the point."""
    a, frame = line_run.arrays, line_run.trajectory
    n = line_run.metrics["n_segments"]
    tip = frame[frame["agent"] == f"segment_{n}"].sort_values("t")
    gamma = short().gamma_m
    for time, point in zip(a["switch_times"][1:], a["points"]):
        row = tip.iloc[int(np.argmin(np.abs(tip["t"].to_numpy() - time)))]
        assert np.linalg.norm(row[["x", "y", "z"]].to_numpy(float) - point) == pytest.approx(gamma, rel=1e-6)


def test_volumes_constant_recomputed_from_lengths_and_radii(line_run):
    a, m = line_run.arrays, line_run.metrics
    volumes = segment_volume(a["lengths"], a["radii"], m["alpha"])   # Eq. (2.43)
    np.testing.assert_allclose(volumes, m["segment_volume_m3"], rtol=1e-12)
    assert np.ptp(a["lengths"]) > 0.01  # the segments did change length


def test_poses_and_leg_lengths_stay_consistent(line_run):
    """The saved legs are Eq. (2.40) of the saved poses, and numerical FK maps them back."""
    a, m = line_run.arrays, line_run.metrics
    n = m["n_segments"]
    for k in (0, len(a["t"]) // 2, len(a["t"]) - 1):
        state = a["state"][k]
        p, R = state[: 3 * n].reshape(n, 3), quaternion_to_matrix(state[3 * n:].reshape(n, 4))
        np.testing.assert_allclose(leg_lengths(p, R, a["radii"][k], m["alpha"]), a["legs"][k], rtol=1e-12)
        guess = a["state"][max(k - 1, 0)]
        p0, R0 = guess[: 3 * n].reshape(n, 3), quaternion_to_matrix(guess[3 * n:].reshape(n, 4))
        for i in (0, n - 1):
            p_fk, R_fk = forward_kinematics(a["legs"][k][i], a["radii"][k][i], m["alpha"], p0[i], R0[i])
            np.testing.assert_allclose(p_fk, p[i], atol=1e-9)
            np.testing.assert_allclose(R_fk, R[i], atol=1e-9)


def test_trajectory_table_has_the_design_columns(line_run):
    assert list(line_run.trajectory.columns) == ["t", "agent", "x", "y", "z", "theta"]


def test_references_start_and_end_as_printed():
    np.testing.assert_allclose(reference("line", [0.0, 1.0]), [[-0.5, 0.5, 6.0], [2.5, 3.5, 7.0]])
    np.testing.assert_allclose(reference("ellipse", [0.0]), [[1.0, 0.0, 4.0]])
    np.testing.assert_allclose(reference("fetch", [1.0]), [[1.0, 2.0, 2.0]])
    np.testing.assert_allclose(reference("reach", [0.0]), [[-2.0, 0.5, 1.0]])
    assert target_points("sinusoid", 21).shape == (21, 3)


@pytest.mark.parametrize("change, match", [
    ({"trajectory": "circle"}, "trajectory"), ({"taper_ratio": 0.0}, "alpha"), ({"taper_ratio": 1.2}, "alpha"),
    ({"n_segments": 0}, "n_segments"), ({"base_radius_m": -0.25}, "base_radius"), ({"gain": 0.0}, "gain"),
    ({"initial_length_m": 0.0}, "initial_length"), ({"gamma_m": -0.05}, "gamma"),
])
def test_bad_settings_are_rejected(change, match):
    with pytest.raises(ParameterError, match=match):
        short(**change)


def test_unknown_parameter_is_rejected():
    with pytest.raises(ConfigError, match="unknown"):
        tracking_from_params({**CONFIG["line"], "alhpa": 0.1})


def test_sweep_params_carry_both_lists():
    sweep = sweep_from_params(CONFIG["segment_sweep"])
    assert sweep.n_segments_list == (5, 10, 15, 20, 30) and sweep.taper_ratios == (0.095,)


def test_timing_run_compares_fast_and_dense_on_the_same_states():
    """The benchmark scenario checks agreement; its timings are recorded, never asserted."""
    result = simulate_timing(TimingSettings((3, 12), 3, 1, 10, 3, 10.0, 0, 20.0, 0.25, 5.0, 0.095))
    assert result.metrics["agreement_max_rel"] < 1e-9
    assert {"fast_ms_at_3", "dense_ms_at_12", "speedup_vs_dense_at_12"} <= set(result.metrics)


def test_collapse_is_recorded_not_raised():
    """With the dissertation's taper, shortening towards the ellipse's start flattens segment 1:
    the run stops and records it (Eq. 2.48 is singular there) instead of raising LinAlgError."""
    result = simulate_tracking(short("ellipse", n_segments=20))
    assert "collapsed" in result.metrics["singular"] and not result.metrics["all_points_reached"]


def test_study_declares_table_2_1_and_the_figures():
    assert {"table_2_1", "table_2_rmse_segments"} <= {t.name for t in STUDY.tables}
    assert {f"fig_2_{k}" for k in (12, 13, 14, 15)} <= {f.name for f in STUDY.figures}
