"""Campaign machinery (mamp.repro.campaign) and the studies' campaign runners."""

from __future__ import annotations

import json
import math
import time

import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mamp.cli import main
from mamp.repro import campaign as C
from mamp.repro.config import load_config
from mamp.repro.errors import ConfigError, ParameterError

CONFIG = load_config()


def test_wilson_interval_known_values():
    # Wilson (1927) score interval, z = 1.96: 0/10 -> [0, 0.2775], 5/10 -> [0.2366, 0.7634], 10/10 -> [0.7225, 1]
    assert C.wilson_interval(0, 10) == (0.0, pytest.approx(0.27753, abs=1e-4))
    low, high = C.wilson_interval(5, 10)
    assert (low, high) == (pytest.approx(0.23659, abs=1e-4), pytest.approx(0.76341, abs=1e-4))
    assert C.wilson_interval(10, 10) == (pytest.approx(0.72247, abs=1e-4), 1.0)


@given(st.integers(1, 5000), st.data())
def test_wilson_interval_contains_the_rate_and_is_symmetric(n, data):
    k = data.draw(st.integers(0, n))
    low, high = C.wilson_interval(k, n)
    assert 0.0 <= low <= k / n <= high <= 1.0
    mirrored = C.wilson_interval(n - k, n)
    assert mirrored == (pytest.approx(1 - high, abs=1e-12), pytest.approx(1 - low, abs=1e-12))


def test_wilson_interval_rejects_impossible_counts():
    with pytest.raises(ValueError, match="outside 0..3"):
        C.wilson_interval(4, 3)


def _runner(run, success="ok_flag"):
    return C.Runner(run=run, success=success, rates=(success,), values=("x",), check=lambda p: None, units={},
                    plotted=("x",))


def test_a_run_that_raises_is_a_failed_record_not_an_exception():
    def boom(params, seed):
        raise FloatingPointError(f"solver diverged at seed {seed}")

    record = C.run_one(_runner(boom), {}, 7, timeout_s=10.0)
    assert record["status"] == "error" and record["seed"] == 7
    assert "FloatingPointError: solver diverged at seed 7" in record["error"]


def test_a_run_past_its_timeout_is_recorded_as_timeout():
    def slow(params, seed):
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:  # interrupted by the campaign's alarm long before
            pass
        return {"ok_flag": True, "x": 1.0}

    record = C.run_one(_runner(slow), {}, 1, timeout_s=0.2)
    assert record["status"] == "timeout"
    assert "timeout_s = 0.2" in record["error"]


def test_a_runner_that_omits_a_declared_key_fails_its_run():
    record = C.run_one(_runner(lambda p, s: {"ok_flag": True}), {}, 1, timeout_s=10.0)
    assert record["status"] == "error" and "['x']" in record["error"]


def test_failed_runs_count_as_non_successes_and_leave_the_distributions():
    runs = pd.DataFrame([
        {"variant": "a", "seed": 0, "status": "ok", "error": "", "ok_flag": True, "x": 1.0},
        {"variant": "a", "seed": 1, "status": "ok", "error": "", "ok_flag": False, "x": 3.0},
        {"variant": "a", "seed": 2, "status": "error", "error": "boom", "ok_flag": None, "x": None},
        {"variant": "a", "seed": 3, "status": "timeout", "error": "late", "ok_flag": None, "x": None},
    ])
    row = C.aggregate(runs, _runner(None), ["a"]).iloc[0]
    assert (row["runs"], row["completed"], row["errors"], row["timeouts"]) == (4, 2, 1, 1)
    assert row["ok_flag_count"] == 1 and row["ok_flag_rate"] == 0.25
    assert (row["ok_flag_ci_low"], row["ok_flag_ci_high"]) == C.wilson_interval(1, 4)
    assert row["x_n"] == 2 and row["x_median"] == 2.0


def test_seeds_are_explicit_and_batches_partition_them():
    c = C.campaign_from_config(CONFIG, "quaternion_obstacles", "full")
    seeds = [s for i in range(c.batches()) for s in c.batch_seeds(i)]
    assert seeds == list(range(c.seed, c.seed + c.runs))
    with pytest.raises(ConfigError, match="outside"):
        c.batch_seeds(c.batches())


def test_a_batch_spec_does_not_depend_on_the_run_count():
    """Adding runs adds batches; the existing batches keep their specification (Snakemake reruns none)."""
    entry = json.loads(json.dumps(CONFIG["campaigns"]["quaternion_free"]))
    bigger = json.loads(json.dumps(entry))
    bigger["runs"]["small"] = entry["runs"]["small"] * 3
    first = C.campaign_from_config({"campaign": "small", "campaigns": {"q": entry}}, "q")
    second = C.campaign_from_config({"campaign": "small", "campaigns": {"q": bigger}}, "q")
    assert second.batches() == 3 * first.batches()
    assert C.batch_spec(first, "negative", 0) == C.batch_spec(second, "negative", 0)


@pytest.mark.parametrize("size", C.SIZES)
@pytest.mark.parametrize("name", sorted(CONFIG["campaigns"]))
def test_every_configured_campaign_validates(name, size):
    C.check_campaign(C.campaign_from_config(CONFIG, name, size))


def test_a_misspelled_campaign_parameter_is_rejected_before_any_job():
    entry = json.loads(json.dumps(CONFIG["campaigns"]["quaternion_free"]))
    entry["params"]["rho_mx_m"] = 4.0
    c = C.campaign_from_config({"campaign": "small", "campaigns": {"q": entry}}, "q")
    with pytest.raises(ConfigError, match=r"variant negative: unknown parameter\(s\) \['rho_mx_m'\]"):
        C.check_campaign(c)


def test_an_unknown_runner_names_the_known_ones():
    with pytest.raises(ConfigError, match="no campaign runner 'spiral'.*random_pose"):
        C.get_runner("quaternion", "spiral")


def test_the_same_seed_draws_the_same_problem_for_every_variant():
    from mamp.quaternion.campaign import ObstacleField, avoidance_settings
    from mamp.repro.params import from_params

    c = C.campaign_from_config(CONFIG, "quaternion_obstacles")
    problems = set()
    for variant in c.variants:
        s = avoidance_settings(from_params(ObstacleField, c.variant_params(variant)), 12345)
        problems.add((s.field.obstacles, s.starts))
    assert len(problems) == 1


@given(st.integers(0, 2**31))
def test_random_obstacle_fields_keep_their_gaps(seed):
    from mamp.quaternion.campaign import ObstacleField, draw_obstacles, draw_start
    from mamp.repro.params import from_params

    s = from_params(ObstacleField, CONFIG["campaigns"]["quaternion_obstacles"]["params"])
    rng = np.random.default_rng(seed)
    obstacles = draw_obstacles(rng, s)
    x, y, _ = draw_start(rng, s, obstacles)
    assert s.count_min <= len(obstacles) <= s.count_max
    for i, (cx, cy, r) in enumerate(obstacles):
        assert s.radius_min_m <= r <= s.radius_max_m
        assert math.hypot(cx, cy) - r >= s.goal_clearance_m - 1e-12
        assert math.hypot(cx, cy) + r <= s.domain_radius_m - s.gap_m + 1e-12
        assert math.hypot(x - cx, y - cy) - r >= s.start_margin_m
        for cx2, cy2, r2 in obstacles[i + 1:]:
            assert math.hypot(cx - cx2, cy - cy2) >= r + r2 + s.gap_m - 1e-12


def test_obstacle_run_clearance_is_recomputed_from_the_trajectory():
    """The recorded minimum clearance equals the clearance recomputed from the integrated states."""
    from mamp.quaternion.campaign import ObstacleField, avoidance_settings
    from mamp.quaternion.simulation import simulate_avoidance
    from mamp.repro.params import from_params

    c = C.campaign_from_config(CONFIG, "quaternion_obstacles")
    params = c.variant_params("art_polar")
    settings = avoidance_settings(from_params(ObstacleField, params), c.seed)
    result = simulate_avoidance(settings)
    xy = result.arrays["state"][:, :2]
    clearance = min(float(np.min(np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) - r)) for cx, cy, r in settings.field.obstacles)
    record = C.get_runner("quaternion", "obstacle_field").run(params, c.seed)
    assert record["min_clearance_m"] == pytest.approx(clearance, abs=1e-12)
    assert record["collided"] == (clearance <= params["contact_m"] + 1e-9)


def test_uav_campaign_rejects_a_formation_too_small_to_lose_a_uav():
    params = dict(CONFIG["campaigns"]["uav_failures"]["params"], n_uavs=2)
    with pytest.raises(ParameterError, match="n_uavs"):
        C.get_runner("uav", "random_failures").check(params)


def test_cli_batch_records_failed_runs_and_exits_zero(tmp_path, capsys):
    spec = C.batch_spec(C.campaign_from_config(CONFIG, "quaternion_free"), "negative", 0)
    spec["seeds"] = [5, 6]
    spec["timeout_s"] = 1e-6  # every run exceeds it: recorded as timeouts, the job still succeeds
    out = tmp_path / "batch.json"
    code = main(["campaign-batch", "quaternion_free", "negative", "0", "--spec-json", json.dumps(spec),
                 "--out", str(out)])
    assert code == 0
    payload = json.loads(out.read_text())
    assert [r["seed"] for r in payload["runs"]] == [5, 6]
    assert {r["status"] for r in payload["runs"]} == {"timeout"}
    assert "2 runs, 2 failed" in capsys.readouterr().out


def test_nmpc_campaign_rejects_a_single_robot_swap():
    params = json.loads(json.dumps(CONFIG["campaigns"]["nmpc_swaps"]["params"]))
    params["robot_counts"] = [1, 2]
    with pytest.raises(ParameterError, match="robot_counts must list robot counts >= 2"):
        C.get_runner("nmpc_pose", "random_swap").check(params)


def test_per_size_parameters_resolve_at_the_campaign_size():
    entry = json.loads(json.dumps(CONFIG["campaigns"]["nmpc_swaps"]))
    assert entry["params"]["robot_counts"] == {"small": [2, 3, 4], "full": [2, 4, 6, 8, 10, 12]}
    small = C.campaign_from_config(CONFIG, "nmpc_swaps", "small")
    full = C.campaign_from_config(CONFIG, "nmpc_swaps", "full")
    assert small.variant_params("rti_crossing")["robot_counts"] == [2, 3, 4]
    assert full.variant_params("rti_crossing")["robot_counts"] == [2, 4, 6, 8, 10, 12]
    assert C.sized({"a": {"small": 1, "full": 2}, "b": {"small": 1}}, "full") == {"a": 2, "b": {"small": 1}}


def test_nmpc_campaign_covers_every_solver_configuration_on_both_layouts():
    from mamp.nmpc_pose.campaign import LAYOUTS

    c = C.campaign_from_config(CONFIG, "nmpc_swaps")
    pairs = {(c.variant_params(v)["base"]["solver"], c.variant_params(v)["layout"]) for v in c.variants}
    assert pairs == {(solver, layout) for solver in ("reference", "tuned", "rti", "sqp2") for layout in LAYOUTS}


def _cross(a, b):
    """The z component of the cross product of planar vectors."""
    a, b = np.asarray(a), np.asarray(b)
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


@given(st.integers(2, 12), st.integers(0, 2**31))
def test_crossing_problems_start_and_end_apart_on_one_way_lines(m, seed):
    from mamp.nmpc_pose.campaign import crossing

    radius, spacing, jitter, d_min = 1.0, 0.5, 0.1, 0.3
    starts, goals = crossing(m, radius, spacing, jitter, seed)
    for poses in (starts, goals):
        gaps = np.linalg.norm(poses[:, None, :2] - poses[None, :, :2], axis=2)[np.triu_indices(m, 1)]
        assert gaps.min() >= min(spacing - jitter, radius * math.sin(math.pi / 4)) - 1e-9 > d_min
    travel = goals[:, :2] - starts[:, :2]
    heading = np.column_stack([np.cos(starts[:, 2]), np.sin(starts[:, 2])])
    assert np.allclose(_cross(heading, travel), 0.0, atol=1e-9)            # each robot drives along its line
    assert (np.einsum("ij,ij->i", heading, travel) > 0).all()                # forwards, through the origin
    assert np.allclose(_cross(starts[:, :2], goals[:, :2]), 0.0, atol=1e-9)
    assert np.allclose(starts[:, 2], goals[:, 2])


def test_a_stall_is_a_window_without_motion_away_from_the_goal():
    from mamp.nmpc_pose.campaign import stalled_samples

    goals = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    states = np.zeros((10, 2, 3))
    states[:, 1, :2] = goals[1, :2]                     # robot 2 sits at its goal, robot 1 stands still away
    states[:5, 0, 0] = np.linspace(0.0, 0.4, 5)         # robot 1 moves for 4 samples, then stops at x = 0.4
    states[5:, 0, 0] = 0.4
    stalled = stalled_samples(states, goals, window=3, motion=0.05, tolerance=0.1)
    assert stalled.tolist() == [False] * 7 + [True] * 3
    states[:, 0, :2] = goals[0, :2]                     # at the goal: never stalled
    assert not stalled_samples(states, goals, 3, 0.05, 0.1).any()


@given(st.integers(0, 2**31))
def test_corridor_fields_keep_their_gaps_and_leave_the_ends_free(seed):
    from mamp.repro.obstacle_fields import CorridorField, corridor_obstacles

    field = CorridorField(2, 5, 0.08, 0.2, 0.3, 0.3, 0.33)
    start, goal = np.array([-0.85, 0.0]), np.array([0.75, 0.2])
    obstacles = corridor_obstacles(np.random.default_rng(seed), start, goal, field)
    assert len(obstacles) <= 5
    direction = (goal - start) / np.linalg.norm(goal - start)
    for i, (x, y, r) in enumerate(obstacles):
        centre = np.array([x, y])
        assert field.radius_min_m <= r <= field.radius_max_m
        assert min(np.linalg.norm(centre - start), np.linalg.norm(centre - goal)) - r >= field.end_clearance_m
        assert abs(_cross(direction, centre - start)) <= field.half_width_m + 1e-12
        for x2, y2, r2 in obstacles[i + 1:]:
            assert math.hypot(x - x2, y - y2) >= r + r2 + field.gap_m


def test_a_corridor_field_rejects_an_empty_count_range():
    from mamp.repro.obstacle_fields import CorridorField

    with pytest.raises(ParameterError, match="count_min, count_max"):
        CorridorField(3, 2, 0.1, 0.2, 0.3, 0.3, 0.3)


def test_segment_cuts_counts_circles_within_the_margin():
    from mamp.repro.obstacle_fields import segment_cuts

    circles = np.array([[0.0, 0.1, 0.05], [0.5, -0.2, 0.1], [2.0, 0.0, 0.5]])  # 5 cm off, 10 cm off, beyond the end
    assert segment_cuts(circles, (-1.0, 0.0), (1.0, 0.0)) == 0
    assert segment_cuts(circles, (-1.0, 0.0), (1.0, 0.0), margin=0.06) == 1
    assert segment_cuts(circles, (-1.0, 0.0), (1.0, 0.0), margin=0.11) == 2
    assert segment_cuts(circles, (-1.0, 0.0), (1.0, 0.0), margin=0.51) == 3


def test_barrier_campaigns_reject_a_field_that_overlaps_the_start():
    for study, name in (("nmpc_cbf", "cbf_fields"), ("nmpc_lbf", "lbf_fields")):
        params = json.loads(json.dumps(C.campaign_from_config(CONFIG, name).variant_params(
            next(iter(CONFIG["campaigns"][name]["variants"])))))
        params["field"]["end_clearance_m"] = 0.05
        with pytest.raises(ParameterError, match="end_clearance_m"):
            C.get_runner(study, "obstacle_field").check(params)


def test_the_lbf_campaign_names_its_barriers_without_a_yaml_boolean():
    params = C.campaign_from_config(CONFIG, "lbf_fields").variant_params("learned")
    with pytest.raises(ParameterError, match="barrier must be one of"):
        C.get_runner("nmpc_lbf", "obstacle_field").check({**params, "barrier": True})


def test_claims_read_a_campaign_aggregate_and_its_applicability(tmp_path):
    """A claim's campaign.<name> reference reads results/campaigns/<name>/metrics.json; it applies while the
    campaign's config entry is the registered one (either size), and not once the entry changes."""
    from mamp.repro.claims import results_lookup
    from mamp.repro.provenance import run_applicability

    runs = pd.DataFrame([{"variant": "a", "seed": s, "status": "ok", "error": "", "ok_flag": s % 2 == 0, "x": float(s)}
                         for s in range(4)])
    summary = C.aggregate(runs, _runner(None), ["a"])
    entry = {"study": "quaternion", "runs": {"small": 4, "full": 8}, "params": {"k": 1.0}}
    C.write_campaign_metrics(summary, "small", entry, C.campaign_folder(tmp_path, "probe"))
    lookup = results_lookup(tmp_path)
    assert lookup("quaternion", "campaign.probe", "a.ok_flag_count") == 2
    assert lookup("quaternion", "campaign.probe", "a.x_max") == 3.0
    config = {"campaigns": {"probe": entry}}
    assert run_applicability(tmp_path, config)("quaternion", "campaign.probe") == ""
    assert "not a campaign of study uav" in run_applicability(tmp_path, config)("uav", "campaign.probe")
    changed = {"campaigns": {"probe": {**entry, "params": {"k": 2.0}}}}
    assert "other parameters" in run_applicability(tmp_path, changed)("quaternion", "campaign.probe")
