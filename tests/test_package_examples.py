"""Every script in examples/ runs as a user would run it (python examples/<name>.py), in seconds."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted((ROOT / "examples").glob("*.py"))


def run_example(path: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "MPLBACKEND": "Agg"}
    return subprocess.run([sys.executable, str(path), *args], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=300)


def test_there_are_examples():
    assert EXAMPLES


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_every_example_runs(path):
    completed = run_example(path)
    assert completed.returncode == 0, completed.stderr[-3000:]


@pytest.mark.parametrize("d_min", [0.4, 0.7])
def test_nmpc_swap_reaches_the_goals_keeping_its_own_distance(d_min):
    completed = run_example(ROOT / "examples" / "nmpc_swap.py", "--json", "--d-min", str(d_min))
    assert completed.returncode == 0, completed.stderr[-3000:]
    summary = json.loads(completed.stdout.strip().splitlines()[-1])
    assert summary["parameters"] == {"x0": [6, 1], "x_ref": [6, 1], "d_min": [1, 1]}  # two robots, 3 states each
    assert summary["arrived"] and max(summary["final_position_error_m"]) < summary["tolerance_m"]
    assert summary["solver_failures"] == 0
    assert summary["min_distance_sampled_m"] >= d_min - 1e-6          # Eq. (3.68) at every sample
    assert summary["min_distance_continuous_m"] >= 0.95 * d_min       # and nearly so between samples
    assert summary["max_speed_mps"] <= summary["v_max_mps"] + 1e-6


def summary_of(name: str, *args: str) -> dict:
    completed = run_example(ROOT / "examples" / name, "--json", *args)
    assert completed.returncode == 0, completed.stderr[-3000:]
    return json.loads(completed.stdout.strip().splitlines()[-1])


def test_octopus_closed_loop_tracks_its_own_reference():
    summary = summary_of("octopus_closed_loop.py")
    lag = summary["predicted_lag_m"]                   # max |p_d'| / K
    plain, forward = summary["without_feedforward"], summary["with_feedforward"]
    for loop in (plain, forward):
        assert loop["integrated"] and loop["initial_error_m"] > 0.2      # it starts off the reference
        assert loop["collapse_margin_min"] > 0                           # no segment folded through its base
    # Eq. (2.54) alone: a first-order loop lags a moving target by at most |p_d'| / K, and nearly that here
    assert 0.9 * lag <= plain["settled_error_max_m"] <= lag
    # with the feed-forward, E(t) = E(0) exp(-K t) (Eq. 2.56/2.60) along the moving reference
    assert forward["deviation_from_exp_decay_max_m"] < 1e-5 * forward["initial_error_m"]
    assert forward["settled_error_max_m"] < 1e-3 * lag
    switching = summary["switching_eq_2_58"]          # the paper's tracker along the same curve
    assert switching["trajectory"] == "wavy_circle_unit"
    assert switching["all_points_reached"] and switching["points_reached"] == switching["n_points"]
    assert switching["rmse_cm"] < 100 * switching["gamma_m"]
    assert switching["closed_loop_max_rel_deviation"] < 1e-4             # Eq. (2.60) in every interval
    assert switching["volume_max_rel_deviation"] < 1e-9                  # Eq. (2.44)


def test_compare_readings_shows_the_errata_difference_of_the_alpha_readings():
    summary = summary_of("compare_readings.py")
    assert summary["scenario"] == "ellipse"
    taper, per_segment = summary["rows"]
    assert (taper["reading"], per_segment["reading"]) == ("arm_taper", "per_segment")
    for row in (taper, per_segment):
        assert row["total_length_m"] == pytest.approx(5.0)               # Sec. 2.2.3: 5 m
    # errata: the taper's segments get longer from base to tip (1.2 cm to 1.06 m); per segment they are equal
    assert taper["alpha_per_segment"] == pytest.approx(0.095 ** (1 / 20))
    assert taper["base_segment_m"] == pytest.approx(0.012, abs=5e-4)
    assert taper["tip_segment_m"] == pytest.approx(1.06, abs=5e-3)
    assert per_segment["alpha_per_segment"] == 0.095
    assert per_segment["base_segment_m"] == pytest.approx(0.25) == per_segment["tip_segment_m"]
    # errata/claims: along the ellipse the flat base segment collapses under the taper; per segment it tracks
    assert "segment 1 collapsed" in taper["singular"] and taper["points_reached"] < taper["n_points"]
    assert per_segment["singular"] == "none" and per_segment["points_reached"] == per_segment["n_points"]
    assert per_segment["rmse_cm"] < taper["rmse_cm"]


def test_obstacle_swap_crosses_around_the_obstacle_safe_at_every_sample_and_nearly_so_between(tmp_path):
    """Four robots to the opposite corners around a central obstacle: every robot arrives, no solve fails, and the
    clearances recomputed from the plant between samples (not read from the solver) are those the rows impose
    at the samples, up to the chord of a held input (below 1 mm at these speeds)."""
    figure = tmp_path / "swap.png"
    summary = summary_of("obstacle_swap.py", "--figure", str(figure))
    assert summary["robots"] == 4 and summary["arrived"] and summary["solver_failures"] == 0
    assert summary["final_position_error_max_m"] < summary["tolerance_m"]
    assert summary["min_robot_clearance_m"] > -1e-3 and summary["min_obstacle_clearance_m"] > -1e-3
    assert summary["max_speed_mps"] <= summary["v_max_mps"] + 1e-6
    assert figure.is_file() and figure.stat().st_size > 10_000


@pytest.mark.parametrize(("name", "args", "message"), [
    ("obstacle_swap.py", ("--radius", "-1"), "radius must be a positive number"),
    ("obstacle_swap.py", ("--obstacle-radius", "1.4"), "covers the starts"),
    ("nmpc_swap.py", ("--horizon", "0"), "horizon must be an integer >= 1"),
    ("octopus_closed_loop.py", ("--gain", "-1"), "gain K must be a positive finite number"),
    ("compare_readings.py", ("--scenario", "nothere"), "unknown scenario 'nothere'"),
])
def test_a_bad_number_is_one_line_naming_it_not_a_traceback(name, args, message):
    completed = run_example(ROOT / "examples" / name, *args)
    assert completed.returncode == 2
    assert completed.stderr.strip().count("\n") == 0 and message in completed.stderr
    assert completed.stderr.startswith(f"{name}: error: ") and "Traceback" not in completed.stderr
