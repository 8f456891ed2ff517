"""The scale sweep of Sec. 3.3's engine (issue targets): the cases the budget runs, readings, bad input, the
per-case safety numbers recomputed from the plant, the table's verdicts and the figure."""

import numpy as np
import pandas as pd
import pytest

from mamp.nmpc import pairwise_min_distance
from mamp.nmpc_pose.figures import fig_3_scale, table_3_scale
from mamp.nmpc_pose.settings import scale_from_params
from mamp.nmpc_pose.simulation import SWAP_LAYOUTS, circle_swap, random_swap, simulate_scale
from mamp.repro.config import load_config
from mamp.repro.errors import ConfigError, ParameterError
from mamp.repro.style import hidden_lines, legend_gaps
from mamp.robots.unicycle import step_exact

SCALE = load_config()["nmpc_pose"]["scenarios"]["scale"]


def settings(**changes):
    return scale_from_params({**SCALE, **changes})


def test_the_default_runs_the_budget_and_the_full_sweep_every_case():
    s = settings()
    cases = s.cases()
    full = settings(full_sweep=True).cases()
    assert len(full) == len(s.layouts) * len(s.robot_counts) * len(s.seeds) * len(s.configurations)
    assert set(cases) < set(full)
    for layout, m, seed, name in full:
        limits = s.budget[name]
        runs = m <= limits["up_to_m"] and (seed == s.seeds[0] or m <= limits["all_seeds_up_to_m"])
        assert ((layout, m, seed, name) in cases) == runs
    # the grid: both layouts, m = 2 ... 16, 3 seeds, every configuration at every judged m
    assert set(s.layouts) == {"random", "circle"} and {2, 4, 6, 8, 12, 16} <= set(s.robot_counts)
    assert len(s.seeds) >= 3
    for name in s.configurations:
        assert {m for _, m, _, c in cases if c == name} >= {m for m in s.robot_counts if m <= s.target_max_robots}


def test_a_reading_changes_only_its_solver_prediction_and_terminal_weight():
    s = settings()
    run = s.run_settings("rti_exact_p50", s.base)
    assert (run.solver, run.prediction, run.terminal_weight) == ("rti", "exact", 50.0)
    assert run.q_diag == s.base.q_diag and run.ts_s == s.base.ts_s
    plain = s.run_settings("sqp2", s.base)
    assert (plain.solver, plain.prediction, plain.terminal_weight) == ("sqp2", s.base.prediction, s.base.terminal_weight)


@pytest.mark.parametrize("change, message", [
    ({"configurations": ["tuned", "nope"]}, "configurations must be distinct"),
    ({"readings": {"rti": {"solver": "rti"}}}, "is a solver name"),
    ({"readings": {"x": {"prediction": "exact"}}}, "readings.x must give solver"),
    ({"readings": {"x": {"solver": "rti", "prediction": "rk9"}}, "configurations": ["x"], "budget": {}},
     "prediction must be one of"),
    ({"budget": {"reference": {"all_seeds_up_to_m": 2, "up_to_m": 4}}}, "budget names 'reference'"),
    ({"budget": {"rti": {"up_to_m": 4}}}, "budget.rti needs exactly"),
    ({"budget": {"rti": {"all_seeds_up_to_m": 0, "up_to_m": 4}}}, "budget.rti.all_seeds_up_to_m"),
    ({"layouts": ["random", "square"]}, "layouts must be distinct names"),
    ({"robot_counts": [1, 2]}, "robot_counts"),
    ({"target_max_robots": 0}, "target_max_robots"),
])
def test_bad_input_names_the_parameter(change, message):
    with pytest.raises(ParameterError, match=message):
        settings(**change)


def test_missing_base_is_a_config_error():
    with pytest.raises(ConfigError, match="base"):
        scale_from_params({k: v for k, v in SCALE.items() if k != "base"})


@pytest.mark.parametrize("layout", ["random", "circle"])
def test_layouts_are_antipodal_swaps_on_the_circle(layout):
    starts, goals = SWAP_LAYOUTS[layout](6, 1.5, 3)
    np.testing.assert_allclose(np.hypot(starts[:, 0], starts[:, 1]), 1.5)
    np.testing.assert_allclose(goals[:, :2], -starts[:, :2])
    # headings point at the centre (towards the goal)
    np.testing.assert_allclose(np.cos(starts[:, 2]), -starts[:, 0] / 1.5, atol=1e-12)
    if layout == "circle":
        angles = np.sort(np.mod(np.arctan2(starts[:, 1], starts[:, 0]), 2 * np.pi))
        np.testing.assert_allclose(np.diff(angles), 2 * np.pi / 6, atol=1e-9)
    assert SWAP_LAYOUTS == {"random": random_swap, "circle": circle_swap}


@pytest.fixture(scope="module")
def small_sweep():
    """m = 2 and 3, both layouts, two seeds, a short horizon and run: a few seconds."""
    s = settings(robot_counts=[2, 3], seeds=[1, 2], max_duration_s=4.0, configurations=["rti", "rti_exact_p50"],
                 budget={"rti": {"all_seeds_up_to_m": 2, "up_to_m": 3}}, target_max_robots=2,
                 base={**SCALE["base"], "horizon": 8})
    return s, simulate_scale(s)


def test_small_sweep_runs_its_cases_and_judges_only_m_up_to_the_target(small_sweep):
    s, result = small_sweep
    a = result.arrays
    got = list(zip(a["layout"], a["m"].tolist(), a["seed"].tolist(), a["configuration"]))
    assert got == s.cases()
    judged = a["m"] <= s.target_max_robots
    for name in s.configurations:
        pick = judged & (a["configuration"] == name)
        assert result.metrics[f"{name}_cases"] == int(pick.sum())
        assert result.metrics[f"{name}_p99_over_ts_max"] == pytest.approx(a["p99_over_ts"][pick].max())
        assert result.metrics[f"{name}_collisions"] == int(a["collision"][pick].sum())
        assert result.metrics[f"{name}_success_fraction"] == pytest.approx(a["success"][pick].mean())


def test_small_sweep_percentiles_are_ordered_and_success_is_the_conjunction(small_sweep):
    s, result = small_sweep
    a = result.arrays
    assert np.all(a["median_s"] <= a["p95_s"]) and np.all(a["p95_s"] <= a["p99_s"]) and np.all(a["p99_s"] <= a["max_s"])
    np.testing.assert_allclose(a["p99_over_ts"], a["p99_s"] / s.base.ts_s)
    collision = a["min_distance_continuous_m"] < s.base.d_min_m - result.metrics["collision_tolerance_m"]
    np.testing.assert_array_equal(a["collision"], collision)
    np.testing.assert_array_equal(a["success"], a["all_reached"] & (a["failures"] == 0) & ~collision)
    # between samples can only be closer than at the samples
    assert np.all(a["min_distance_continuous_m"] <= a["min_distance_m"] + 1e-12)


def test_distance_between_samples_recomputed_from_a_plant_rerun():
    """The case's between-sample distance equals an independent re-integration of the plant (20 pieces per Ts:
    at most as close as the 10-piece one, and within 1 mm of it)."""
    s = settings(robot_counts=[3], seeds=[2], layouts=["circle"], max_duration_s=3.0, configurations=["rti"],
                 budget={}, base={**SCALE["base"], "horizon": 8})
    from mamp.nmpc_pose.simulation import run_pose
    import dataclasses
    starts, goals = circle_swap(3, s.radius_m, 2)
    run = s.run_settings("rti", dataclasses.replace(s.base, starts=tuple(map(tuple, starts)),
                                                     goals=tuple(map(tuple, goals)), max_duration_s=3.0, seed=2))
    log = run_pose(run)
    result = simulate_scale(s)
    best = pairwise_min_distance(log.states)
    for k in range(log.inputs.shape[0]):
        x = log.states[k]
        for _ in range(20):
            x = np.array([step_exact(xi, ui, s.base.ts_s / 20) for xi, ui in zip(x, log.inputs[k])])
            best = min(best, pairwise_min_distance(x[None]))
    assert result.arrays["min_distance_continuous_m"][0] == pytest.approx(best, abs=1e-3)
    assert best <= result.arrays["min_distance_continuous_m"][0] + 1e-12


def synthetic_scale(ts=0.2):
    """A hand-made sweep: two layouts, m = 2, 12, 16, two configurations, two seeds."""
    rows = []
    for layout in ("random", "circle"):
        for m in (2, 12, 16):
            for seed in (1, 2):
                for name, base in (("rti", 0.001), ("tuned", 0.01)):
                    scale = m * seed
                    rows.append({"layout": layout, "m": m, "seed": seed, "configuration": name,
                                 "median_s": base * scale, "p95_s": 2 * base * scale, "p99_s": 3 * base * scale,
                                 "max_s": 4 * base * scale, "first_s": 0.5, "success": seed == 1,
                                 "all_reached": True, "collision": seed == 2, "failures": 0, "timeouts": 0,
                                 "rescued_steps": seed, "max_final_position_error_m": 0.01 * seed,
                                 "min_distance_continuous_m": 0.3 - 0.01 * seed})
    frame = pd.DataFrame(rows)
    from mamp.repro.results import SimulationResult
    metrics = {"ts_s": ts, "target_max_robots": 12, "cpu_cap_s": ts, "goal_position_tolerance_m": 0.1,
               "collision_tolerance_m": 0.01}
    return frame, {"scale": SimulationResult({c: frame[c].to_numpy() for c in frame.columns}, metrics)}


def test_table_verdicts_are_the_worst_seed_against_each_bound():
    frame, results = synthetic_scale()
    table = table_3_scale(results)
    assert len(table) == 2 * 3 * 2
    for _, row in table.iterrows():
        g = frame[(frame["layout"] == row["layout"]) & (frame["m"] == row["m"])
                  & (frame["configuration"] == row["configuration"])]
        median, p99, worst = g["median_s"].max() / 0.2, g["p99_s"].max() / 0.2, g["max_s"].max() / 0.2
        assert row["median / Ts"] == pytest.approx(median) and row["p99 / Ts"] == pytest.approx(p99)
        assert row["collisions (seeds)"] == 1 and row["successful (seeds)"] == "1/2"
        if row["m"] > 12:
            assert row["median <= Ts/10"] == "reported only"
            continue
        for column, ratio, bound in (("median <= Ts/10", median, 0.1), ("p99 <= Ts/2", p99, 0.5),
                                     ("max < Ts", worst, 1.0)):
            expected = "met" if ratio <= bound and not (bound == 1.0 and ratio >= 1.0) else f"missed x{ratio / bound:.3g}"
            assert row[column] == expected


def test_figure_has_every_configuration_and_the_ts_levels():
    frame, results = synthetic_scale()
    fig, data = fig_3_scale(results)
    fig.canvas.draw()
    assert legend_gaps(fig) == [] and hidden_lines(fig) == []
    assert set(data["configuration"]) == {"rti", "tuned"} and set(data["layout"]) == {"random", "circle"}
    worst = data[(data["series"] == "max_s") & (data["configuration"] == "tuned") & (data["layout"] == "circle")]
    assert dict(zip(worst["m"], worst["ms"])) == pytest.approx({m: 1e3 * 4 * 0.01 * m * 2 for m in (2, 12, 16)})
    ax = fig.axes[0]
    assert ax.get_yscale() == "log"
    levels = sorted(round(line.get_ydata()[0], 6) for line in ax.get_lines() if len(set(line.get_ydata())) == 1
                    and len(line.get_ydata()) == 2)
    assert {20.0, 100.0, 200.0} <= set(levels)
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert any(t.startswith("Ts = ") for t in labels) and any("not successful" in t for t in labels)


def test_a_sweep_of_large_m_only_is_reported_with_nan_targets():
    """A what-if run above target_max_robots: the cases are kept, the judged metrics are NaN (never a crash)."""
    s = settings(robot_counts=[3], seeds=[1], layouts=["circle"], max_duration_s=2.0, configurations=["rti"],
                 budget={}, target_max_robots=2, base={**SCALE["base"], "horizon": 6})
    result = simulate_scale(s)
    assert list(result.arrays["m"]) == [3]
    assert np.isnan(result.metrics["success_fraction"]) and np.isnan(result.metrics["median_ratio_largest_smallest"])
    assert "rti_success_fraction" not in result.metrics
    table = table_3_scale({"scale": result})
    assert table["median <= Ts/10"].tolist() == ["reported only"]


def test_timing_verdicts_judge_each_target_of_scenarios_1_to_3_against_its_bound():
    """Issue 11's Scenario 1-3 targets on the timing table: no failed step, median <= Ts/20, speed-up >= 3
    against the reference, closed-loop cost within 1 % of it; the reference row is the baseline, not judged."""
    from mamp.nmpc_pose.figures import timing_verdicts
    table = pd.DataFrame({
        "scenario": ["sc1_sim"] * 3, "configuration": ["reference", "fast", "slow"],
        "failures (sum over repeats)": [0, 0, 4], "median / Ts": [0.2, 0.05, 0.1],
        "median speed-up vs reference": [1.0, 4.0, 1.5], "closed-loop cost / reference": [1.0, 1.01, 1.046]})
    v = timing_verdicts(table).set_index("configuration")
    assert (v.loc["reference", ["no failed step", "median <= Ts/20", "all targets"]] == "-").all()
    assert (v.loc["fast", ["no failed step", "median <= Ts/20", "speed-up >= 3", "cost within 1 %",
                           "all targets"]] == "met").all()                     # each bound is inclusive
    assert v.loc["slow", "no failed step"] == "missed (4 failed)"
    assert v.loc["slow", "median <= Ts/20"] == "missed x2"
    assert v.loc["slow", "speed-up >= 3"] == "missed x2"
    assert v.loc["slow", "cost within 1 %"] == "missed (+4.60 %)"
    assert v.loc["slow", "all targets"] == "missed"
