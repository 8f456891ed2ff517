"""Sec. 2.2.3 simulations: invariants recomputed from the saved arrays of short runs."""

import dataclasses

import numpy as np
import pytest

from mamp.octopus import STUDY
from mamp.octopus.model import (
    BASE_PATTERN,
    END_PATTERN,
    forward_kinematics,
    leg_lengths,
    quaternion_to_matrix,
    segment_volume,
)
from mamp.octopus.settings import TimingSettings, TrackingSettings, sweep_from_params, tracking_from_params
from mamp.octopus.simulation import (
    initial_state,
    largest_ineffective_n,
    leg_rate_mismatch,
    leg_rates_commanded_and_geometric,
    simulate_timing,
    simulate_tracking,
)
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
    volumes = segment_volume(a["lengths"], a["radii"], m["alpha_per_segment"])   # Eq. (2.43)
    np.testing.assert_allclose(volumes, a["initial_volumes"][None, :].repeat(len(a["t"]), 0), rtol=1e-12)
    assert np.ptp(a["lengths"]) > 0.01  # the segments did change length


def end_radii_from_legs(p: np.ndarray, R: np.ndarray, base_radius: np.ndarray, legs: np.ndarray
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Candidate end-effector radii r_b of each segment (N, 2) from its leg lengths (Eq. 2.40), and which of them
    fit all six legs: ||d_k + r_b R e_k||^2 = l_k^2 (e_k the unit end joint direction, d_k = p - a_k) is a
    quadratic in r_b; at a symmetric pose (the vertical start) both roots fit."""
    e = np.einsum("nij,jk->nik", R, END_PATTERN)                       # (N, 3, 6)
    d = p[:, :, None] - base_radius[:, None, None] * BASE_PATTERN[None]
    half_b = np.einsum("nik,nik->nk", e, d)[:, 0]
    c = np.einsum("nik,nik->nk", d, d)[:, 0] - legs[:, 0] ** 2
    roots = np.stack([-half_b + np.sqrt(half_b**2 - c), -half_b - np.sqrt(half_b**2 - c)], axis=1)  # (N, 2)
    residual = np.abs(np.linalg.norm(d[:, None] + roots[:, :, None, None] * e[:, None], axis=2) - legs[:, None])
    return roots, residual.max(axis=2) < 1e-9


def test_primary_reading_is_per_segment_alpha_with_identical_segments():
    """Primary reading (errata, issue 26, by the rule: Eq. 2.42's definition and Fig. 2.11's "identical
    interconnected segments"): every one of the 20 segments has r_b,i / r_a,i = 0.095, base radius 0.25 m and
    length 5 m / 20, so all have the same volume (Eq. 2.43); the main scenarios run Eq. (2.54) and measure the RMSE
    against the polyline of P; recomputed by hand from a run's saved arrays."""
    for name in ("line", "ellipse", "sinusoid", "reach", "fetch", "timing"):
        assert (CONFIG[name]["alpha_reading"], CONFIG[name]["alpha"], CONFIG[name]["redundancy"]) == \
            ("per_segment", 0.095, "least_norm"), name
    settings = tracking_from_params(CONFIG["line"])
    assert (settings.n_segments, settings.rmse_reference) == (20, "polyline")
    run = simulate_tracking(dataclasses.replace(settings, n_points=2, samples_per_interval=2))
    a, m = run.arrays, run.metrics
    assert m["alpha_per_segment"] == 0.095 and m["alpha_reading"] == "per_segment"
    np.testing.assert_allclose(a["radii"][0], 0.25, rtol=1e-12)
    np.testing.assert_allclose(a["lengths"][0], 0.25, rtol=1e-12)
    volumes = np.pi / 3 * a["lengths"][0] * a["radii"][0] ** 2 * (1 + 0.095 + 0.095**2)   # Eq. (2.43) by hand
    np.testing.assert_allclose(a["initial_volumes"], volumes, rtol=1e-12)
    assert m["length_ratio_min_initial"] == pytest.approx(1.0, abs=1e-12)


def test_taper_reading_is_the_whole_arm_taper_with_lengths_increasing_from_base_to_tip():
    """The taper reading (errata; primary in issue 16, a reading row since issue 26): 0.095 is the tip / base radius
    of the arm; the segments share their platforms at the start (r_a,i+1 = r_b,i = alpha r_a,i, Eq. 2.41), hold
    equal volumes (Eq. 2.43) and so have lengths that increase from base to tip (Sec. 2.2.3), summing to 5 m;
    recomputed by hand from the saved run. The *_taper_wln scenarios differ only in the redundancy resolution."""
    settings = tracking_from_params(CONFIG["line_taper"])
    assert (settings.alpha_reading, settings.alpha, settings.n_segments) == ("arm_taper", 0.095, 20)
    assert settings.redundancy == "least_norm"
    wln = tracking_from_params(CONFIG["line_taper_wln"])
    assert dataclasses.replace(wln, redundancy="least_norm") == settings and wln.weight_exponent == 4.0
    run = simulate_tracking(dataclasses.replace(settings, n_points=2, samples_per_interval=2))
    a, m = run.arrays, run.metrics
    alpha = 0.095 ** (1 / 20)
    assert m["alpha_per_segment"] == pytest.approx(alpha, rel=1e-12)
    radii, lengths = a["radii"][0], a["lengths"][0]
    np.testing.assert_allclose(radii, 0.25 * alpha ** np.arange(20), rtol=1e-10)   # shared platforms at the start
    assert radii[-1] * alpha == pytest.approx(0.25 * 0.095, rel=1e-10)             # tip / base radius = 0.095
    volumes = np.pi / 3 * lengths * radii**2 * (1 + alpha + alpha**2)              # Eq. (2.43) by hand
    np.testing.assert_allclose(volumes, volumes[0], rtol=1e-10)
    assert lengths.sum() == pytest.approx(5.0, rel=1e-12)
    assert np.all(np.diff(lengths) > 0) and lengths[-1] / lengths[0] > 50
    assert m["length_ratio_min_initial"] == pytest.approx(alpha**-2, rel=1e-9)


@pytest.mark.parametrize("scenario, per_segment, taper", [("line_taper", 0.095 ** (1 / 20), 0.095),
                                                          ("line", 0.095, 0.095)])
def test_metrics_name_both_alphas_the_segment_ratio_and_the_arm_taper(scenario, per_segment, taper):
    """The config's alpha = 0.095 is one of two radius ratios, as its alpha_reading says; a run's metrics give both by
    name: alpha_per_segment = r_b,i / r_a,i of every segment (Eq. 2.42, 0.889 under arm_taper with N = 20) and
    alpha_arm_taper = the arm's tip / base radius r_b,N / r_a,1 at the start, recomputed here from the saved radii.
    Under arm_taper the segments share their platforms, so the taper is alpha_per_segment ** N; under per_segment
    every segment starts at the base radius and the two are equal. No metric is called plain "alpha"."""
    settings = tracking_from_params(CONFIG[scenario])
    assert settings.alpha == 0.095 and settings.n_segments == 20
    run = simulate_tracking(dataclasses.replace(settings, n_points=2, samples_per_interval=2))
    m, radii = run.metrics, run.arrays["radii"][0]
    assert "alpha" not in m and "alpha_end_over_base" not in m
    assert m["alpha_per_segment"] == pytest.approx(per_segment, rel=1e-12)
    assert m["alpha_arm_taper"] == pytest.approx(taper, rel=1e-10)
    assert m["alpha_arm_taper"] == pytest.approx(m["alpha_per_segment"] * radii[-1] / radii[0], rel=1e-12)
    if settings.alpha_reading == "arm_taper":
        assert round(m["alpha_per_segment"], 3) == 0.889
        assert m["alpha_arm_taper"] == pytest.approx(m["alpha_per_segment"] ** 20, rel=1e-10)
    else:
        assert m["alpha_arm_taper"] == pytest.approx(m["alpha_per_segment"], rel=1e-12)


def test_per_segment_reading_keeps_every_segment_alpha_and_volume_along_the_run():
    """Alternative reading (errata): every segment starts as a 0.25 m frustum from r_a = 0.25 m to 0.02375 m, and
    along the run r_b,i / r_a,i = 0.095 (Eq. 2.42), recovered from the saved leg lengths and poses, while each
    segment's own volume stays at its initial value (Eq. 2.43-2.44) although its length changes."""
    line_run = simulate_tracking(short("line", alpha_reading="per_segment"))
    a, m = line_run.arrays, line_run.metrics
    assert m["alpha_reading"] == "per_segment" and m["alpha_per_segment"] == 0.095
    assert m["length_ratio_min_initial"] == pytest.approx(1.0, abs=1e-12)
    n, L0 = m["n_segments"], m["initial_length_m"]
    np.testing.assert_allclose(a["lengths"][0], L0 / n, rtol=1e-12)
    np.testing.assert_allclose(a["radii"][0], 0.25, rtol=1e-12)
    frustum = np.pi / 3 * (L0 / n) * (0.25**2 + 0.25 * 0.02375 + 0.02375**2)
    np.testing.assert_allclose(a["initial_volumes"], frustum, rtol=1e-12)
    unique = 0
    for k in range(len(a["t"])):
        state = a["state"][k]
        p, R = state[: 3 * n].reshape(n, 3), quaternion_to_matrix(state[3 * n:].reshape(n, 4))
        roots, fits = end_radii_from_legs(p, R, a["radii"][k], a["legs"][k])
        ratio_fits = fits & (np.abs(roots / a["radii"][k][:, None] - 0.095) < 1e-9)
        assert np.all(ratio_fits.any(axis=1)), f"sample {k}: r_b / r_a = 0.095 does not fit the legs"
        unique += int(np.sum(fits.sum(axis=1) == 1))
    assert unique > 0.5 * n * len(a["t"])  # off the symmetric start the legs pin r_b down
    volumes = np.pi / 3 * a["lengths"] * a["radii"] ** 2 * (1 + 0.095 + 0.095**2)   # Eq. (2.43) by hand
    assert np.max(np.abs(volumes / frustum - 1)) < 1e-12
    assert np.ptp(a["radii"]) > 1e-3 and np.ptp(a["lengths"]) > 1e-2  # radii and lengths did change


def test_poses_and_leg_lengths_stay_consistent(line_run):
    """The saved legs are Eq. (2.40) of the saved poses, and numerical FK maps them back."""
    a, m = line_run.arrays, line_run.metrics
    n = m["n_segments"]
    for k in (0, len(a["t"]) // 2, len(a["t"]) - 1):
        state = a["state"][k]
        p, R = state[: 3 * n].reshape(n, 3), quaternion_to_matrix(state[3 * n:].reshape(n, 4))
        np.testing.assert_allclose(leg_lengths(p, R, a["radii"][k], m["alpha_per_segment"]), a["legs"][k], rtol=1e-12)
        guess = a["state"][max(k - 1, 0)]
        p0, R0 = guess[: 3 * n].reshape(n, 3), quaternion_to_matrix(guess[3 * n:].reshape(n, 4))
        for i in (0, n - 1):
            p_fk, R_fk = forward_kinematics(a["legs"][k][i], a["radii"][k][i], m["alpha_per_segment"], p0[i], R0[i])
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
    ({"trajectory": "circle"}, "trajectory"), ({"alpha": 0.0}, "alpha"), ({"alpha": 1.2}, "alpha"),
    ({"alpha_reading": "tip_over_base"}, "alpha_reading"), ({"redundancy": "damped"}, "redundancy"),
    ({"rmse_reference": "points"}, "rmse_reference"), ({"weight_exponent": 0.0}, "weight_exponent"),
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
    assert sweep.n_segments_list == (5, 10, 15, 20, 30) and sweep.readings == (("per_segment", 0.095),)
    assert sweep.tracking.alpha_reading == "per_segment" and sweep.tracking.redundancy == "least_norm"
    for name, redundancy in (("segment_sweep_taper", "least_norm"), ("segment_sweep_taper_wln", "weighted_least_norm")):
        taper = sweep_from_params(CONFIG[name])
        assert taper.readings == (("arm_taper", 0.095),) and taper.tracking.redundancy == redundancy
        assert taper.n_segments_list == sweep.n_segments_list and taper.trajectories == sweep.trajectories
    readings = sweep_from_params(CONFIG["alpha_readings"]).readings
    assert ("per_segment", 0.095) in readings and ("arm_taper", 0.095) in readings


def test_largest_ineffective_n_is_a_number_in_every_case():
    assert largest_ineffective_n({5: False, 10: False, 15: True, 20: True}) == 10
    assert largest_ineffective_n({5: True, 10: True}) == 0
    assert largest_ineffective_n({5: False, 30: False}) == 30


def test_leg_rate_mismatch_vanishes_when_the_radii_are_held_fixed():
    """The finite difference of Eq. (2.40) along the motion equals the commanded rates of Eq. (2.54) when the radii
    are frozen (Eq. 2.48's assumption), and differs when they follow Eq. (2.44) (errata)."""
    settings = short("reach", alpha_reading="per_segment")
    arm, y = initial_state(settings)
    p, _, R = arm.unpack(y)
    bent = y.copy()
    bent[3 * arm.n:] = np.tile([np.cos(0.05), np.sin(0.05), 0.0, 0.0], arm.n)  # every segment tilted 0.1 rad
    target = arm.tip(bent)[:3, 3] + np.array([0.3, -0.2, -0.4])
    frozen = dataclasses.replace(arm)
    object.__setattr__(frozen, "radii", lambda pp, r=arm.radii(arm.unpack(bent)[0]): r)
    commanded, geometric = leg_rates_commanded_and_geometric(frozen, bent, target, settings.gain)
    np.testing.assert_allclose(geometric, commanded, rtol=1e-5, atol=1e-8 * np.abs(commanded).max())
    assert leg_rate_mismatch(arm, bent, target, settings.gain) > 1e-3


def test_sweep_reading_entries_are_checked():
    bad = {**CONFIG["segment_sweep"], "readings": [{"alpha_reading": "per_segment"}]}
    with pytest.raises(ParameterError, match="alpha_reading and alpha"):
        sweep_from_params(bad)


def test_timing_run_compares_fast_and_dense_on_the_same_states():
    """The benchmark scenario checks agreement; its timings are recorded, never asserted."""
    result = simulate_timing(TimingSettings((3, 10, 15), 3, 1, 10, 3, 10.0, 0, 20.0, 0.25, 5.0, 0.095, "arm_taper"))
    assert result.metrics["agreement_max_rel"] < 1e-9
    assert {"fast_ms_at_3", "dense_ms_at_15", "speedup_vs_dense_at_15"} <= set(result.metrics)
    shape = [result.metrics[f"dense_shape_ms_at_{n}"] for n in (10, 15)]   # scaled to the paper's geometric mean
    assert np.sqrt(shape[0] * shape[1]) == pytest.approx(np.sqrt(32.14 * 77.48), rel=1e-9)
    assert shape[1] / shape[0] == pytest.approx(result.metrics["dense_ms_at_15"] / result.metrics["dense_ms_at_10"])


def test_collapse_is_recorded_not_raised():
    """Under the alternative whole-arm taper reading (flat base segments), shortening towards the ellipse's start
    flattens segment 1: the run stops and records it (Eq. 2.48 is singular there) instead of raising LinAlgError."""
    result = simulate_tracking(short("ellipse", n_segments=20, alpha_reading="arm_taper"))
    assert "collapsed" in result.metrics["singular"] and not result.metrics["all_points_reached"]


def test_study_declares_table_2_1_and_the_figures():
    assert {"table_2_1", "table_2_rmse_segments"} <= {t.name for t in STUDY.tables}
    assert {f"fig_2_{k}" for k in (12, 13, 14, 15)} <= {f.name for f in STUDY.figures}


def test_tip_path_and_rmse_do_not_depend_on_the_arm():
    """Eq. (2.56): between switches E(t) = E(t_i) e^(-K tau), so the tip runs straight to each point and the
    RMSE depends only on the reference, m and gamma, not on N or the reading of alpha (while J_v keeps rank)."""
    literal = simulate_tracking(short("ellipse", alpha_reading="per_segment"))
    other = simulate_tracking(short("ellipse", n_segments=5, alpha_reading="arm_taper", alpha=1.0))
    for run in (literal, other):
        assert run.metrics["all_points_reached"] and run.metrics["singular"] == "none"
    np.testing.assert_allclose(literal.arrays["switch_times"], other.arrays["switch_times"], rtol=1e-7)
    assert literal.metrics["rmse_cm"] == pytest.approx(other.metrics["rmse_cm"], rel=1e-6)
    a = literal.arrays
    for k in range(1, len(a["switch_times"]) - 1):  # tip samples of interval k lie on the chord to point k
        inside = (a["t"] > a["switch_times"][k]) & (a["t"] < a["switch_times"][k + 1])
        start, point = a["tip"][np.argmin(np.abs(a["t"] - a["switch_times"][k]))], a["points"][k]
        chord = (point - start) / np.linalg.norm(point - start)
        rel = a["tip"][inside] - start
        off = np.linalg.norm(rel - np.outer(rel @ chord, chord), axis=1)
        assert off.max() < 1e-6


# --- one's own reference and closed loop (issue 17: the exports of mamp.octopus) ---

def test_a_curve_of_ones_own_equal_to_a_builtin_reference_gives_the_builtin_run(line_run):
    def own_line(t):
        return reference("line", t)

    own = simulate_tracking(short("line"), curve=own_line)
    assert own.metrics["trajectory"] == "own_line"
    assert {k: v for k, v in own.metrics.items() if k != "trajectory"} == \
        {k: v for k, v in line_run.metrics.items() if k != "trajectory"}
    np.testing.assert_array_equal(own.arrays["tip"], line_run.arrays["tip"])


@pytest.mark.parametrize("curve, match", [
    (lambda t: np.zeros((len(t), 2)), r"shape \(4, 3\)"),
    (lambda t: np.full((len(t), 3), np.nan), "finite positions"),
])
def test_a_bad_curve_is_rejected_by_message(curve, match):
    with pytest.raises(ParameterError, match=match):
        simulate_tracking(short("line"), curve=curve)


def test_moving_target_loop_with_a_fixed_target_is_the_regulator_and_feedforward_is_a_shift():
    from mamp.octopus import closed_loop, moving_target_loop, vertical_arm

    arm, y = vertical_arm(8)
    target = np.array([0.3, -0.2, 4.8])
    velocity = np.array([0.1, 0.2, -0.3])
    regulator = closed_loop(arm, target, 20.0)(0.0, y)
    np.testing.assert_array_equal(moving_target_loop(arm, lambda t: target, 20.0)(0.7, y), regulator)
    shifted = closed_loop(arm, target + velocity / 20.0, 20.0)(0.0, y)
    np.testing.assert_allclose(moving_target_loop(arm, lambda t: target, 20.0, lambda t: velocity)(0.7, y), shifted)


def test_vertical_arm_defaults_are_sec_2_2_3_and_match_the_configured_initial_state():
    from mamp.octopus import vertical_arm

    arm, y = vertical_arm()
    arm_cfg, y_cfg = initial_state(tracking_from_params(CONFIG["line"]))
    np.testing.assert_array_equal(y, y_cfg)
    assert arm.n == 20 and arm.alpha == 0.095                            # the per-segment primary (issue 26)
    taper, y_taper = vertical_arm(alpha_reading="arm_taper")
    np.testing.assert_array_equal(y_taper, initial_state(tracking_from_params(CONFIG["line_taper"]))[1])
    assert taper.alpha == pytest.approx(0.095 ** (1 / 20))
    assert arm.tip(y)[:3, 3] == pytest.approx([0.0, 0.0, 5.0])


# --- the weighted least-norm resolution in the closed loop (issue 26) ---

def test_weighted_least_norm_keeps_the_flat_base_segment_up_where_eq_2_54_collapses_it():
    """Under the whole-arm taper, plain Eq. (2.54) flattens segment 1 onto its base toward the ellipse's first point
    (the collapse event); the weighted least norm (weights max(1, (h0 / h)^4)) reaches every point instead, with
    E' = -K E intact (Eq. 2.56: the same switch times and tip path as the per-segment arm), and the segment that was
    spared stays above the collapse threshold while it does lose height (the weights did act)."""
    taper = short("ellipse_taper", n_points=3)
    plain = simulate_tracking(taper)
    assert "collapsed" in plain.metrics["singular"] and plain.metrics["points_reached"] == 0
    weighted = simulate_tracking(dataclasses.replace(taper, redundancy="weighted_least_norm"))
    m = weighted.metrics
    assert m["all_points_reached"] and m["singular"] == "none" and m["redundancy"] == "weighted_least_norm"
    assert m["closed_loop_max_rel_deviation"] < 1e-6 and m["dwell_max_rel_error"] < 1e-6
    reference = simulate_tracking(short("ellipse", n_points=3))
    np.testing.assert_allclose(weighted.arrays["switch_times"], reference.arrays["switch_times"], rtol=1e-7)
    assert m["rmse_cm"] == pytest.approx(reference.metrics["rmse_cm"], rel=1e-6)
    heights = weighted.arrays["state"][:, 2]                         # p_z of segment 1 over the run
    assert 1e-3 * heights[0] < heights.min() < 0.9 * heights[0]


def test_rmse_reference_selects_the_primary_and_both_are_reported(line_run):
    """rmse_cm is the configured reference's (the polyline of P, primary); the curve's is rmse_curve_cm."""
    curve = simulate_tracking(short("line", rmse_reference="curve"))
    m, c = line_run.metrics, curve.metrics
    assert m["rmse_reference"] == "polyline" and c["rmse_reference"] == "curve"
    assert m["rmse_cm"] == m["rmse_polyline_cm"] and c["rmse_cm"] == c["rmse_curve_cm"]
    assert m["rmse_curve_cm"] == c["rmse_curve_cm"] and m["rmse_polyline_cm"] == c["rmse_polyline_cm"]
    assert m["rmse_percent_of_length"] == pytest.approx(m["rmse_polyline_cm"] / m["initial_length_m"])
