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
