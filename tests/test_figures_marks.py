"""Figures show what the data say, failures included (data, never pixels).

The shared vocabulary of ``mamp.repro.style`` (goal misses, stalls, pair violations, limits
from the data, labels that do not overprint, marks recorded in the figure's CSV), and the
nmpc_pose figures that use it, on small synthetic runs with known failures and, when they
exist, on the project's saved results. The expected marks are computed here from the
states and metrics, not by the functions that draw them.
"""

from __future__ import annotations

import io
import itertools

import matplotlib
import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

matplotlib.use("Agg")

from mamp.nmpc_pose import STUDY  # noqa: E402
from mamp.nmpc_pose import figures as F  # noqa: E402
from mamp.repro import paths  # noqa: E402
from mamp.repro.results import SimulationResult, load_result  # noqa: E402
from mamp.repro.style import (  # noqa: E402
    NOT_REACHED,
    NOTE,
    STALL,
    VIOLATION,
    Mark,
    data_limits,
    equal_span_limits,
    goal_misses,
    hidden_lines,
    label_offsets,
    legend_gaps,
    merge_close_labels,
    outside_limits,
    pair_violations,
    plotted_rows,
    read_marks,
    stall_onset,
    with_marks,
)

TOL, D_MIN = 0.1, 0.3
VIOLATION_TOL = 0.01    # m: a pair counts as violating below d_min - 1 cm (the min-distance claims' tolerance)
STALL_PROGRESS = 0.02   # m: a stall gains less than this until the end (the figures' stated threshold)


# --------------------------------------------------------------------------- the vocabulary

def test_goal_misses_mark_only_agents_outside_the_tolerance_with_their_distance():
    final = np.array([[1.0, 0.0], [0.0, 0.5], [2.0, 2.0]])
    goals = np.array([[1.05, 0.0], [0.0, 0.0], [2.0, 2.09]])
    marks = goal_misses(final, goals, TOL, 30.0)
    assert [m.who for m in marks] == ["R#2"]
    assert marks[0].value == pytest.approx(0.5) and (marks[0].x, marks[0].y) == (0.0, 0.5)
    assert "0.50 m" in marks[0].label and marks[0].segment == (0.0, 0.5, 0.0, 0.0)


def test_stall_onset_is_where_progress_ends_for_good():
    t = np.arange(0, 20, 0.1)
    stalled = np.maximum(2.0 - 0.2 * t, 0.9)                       # stops 0.9 m short at t = 5.5 s
    assert t[stall_onset(t, stalled, 2.0, 0.02, TOL)] == pytest.approx(5.4, abs=0.11)
    reached = np.maximum(2.0 - 0.2 * t, 0.05)
    assert stall_onset(t, reached, 2.0, 0.02, TOL) is None         # ends inside the tolerance
    paused = np.where(t < 5, 2.0 - 0.2 * t, np.where(t < 9, 1.0, np.maximum(1.0 - 0.2 * (t - 9), 0.5)))
    assert t[stall_onset(t, paused, 2.0, 0.02, TOL)] == pytest.approx(11.4, abs=0.11)  # the pause is not final
    late = np.maximum(2.0 - 0.1 * t, 0.12)                          # arrives at 18.8 s: less than 2 s left
    assert stall_onset(t, late, 2.0, 0.02, TOL) is None


def _crossing(n_t: int = 101, closest: float = 0.25):
    """Two agents passing each other, closest (``closest`` apart) at the middle sample; a third far away."""
    t = np.linspace(0, 10, n_t)
    x = np.linspace(-1, 1, n_t)
    xy = np.zeros((n_t, 3, 2))
    xy[:, 0] = np.column_stack([x, np.full(n_t, closest / 2)])
    xy[:, 1] = np.column_stack([-x, np.full(n_t, -closest / 2)])
    xy[:, 2] = [5.0, 5.0]
    return t, xy


def test_pair_violation_is_marked_at_its_worst_sample_with_its_size():
    t, xy = _crossing()
    marks = pair_violations(t, xy, D_MIN, 0.01)
    assert [m.who for m in marks] == ["R#1-R#2"]
    assert marks[0].t_s == pytest.approx(5.0) and marks[0].value == pytest.approx(0.25)
    assert (marks[0].x, marks[0].y) == pytest.approx((0.0, 0.0))
    assert pair_violations(*_crossing(closest=0.295), D_MIN, 0.01) == []   # within the tolerance


def test_coinciding_time_labels_merge_into_one():
    points = np.array([[0, 0], [100, 0], [100.5, 0.5], [100, 1]])
    merged = merge_close_labels(points, ["0.0 s", "12.0 s", "19.9 s", "39.9 s"], 10)
    assert merged == [(0, "0.0 s"), (1, "12.0, 19.9, 39.9 s")]


@given(st.lists(st.tuples(st.floats(100, 400), st.floats(100, 400)), min_size=1, max_size=8))
def test_labels_do_not_overprint_when_there_is_room(anchors):
    sizes = np.tile([40.0, 8.0], (len(anchors), 1))
    offsets = label_offsets(np.array(anchors), sizes, (0, 0, 500, 500))
    boxes = [(ax + dx, ay + dy, ax + dx + w, ay + dy + h)
             for (ax, ay), (dx, dy), (w, h) in zip(anchors, offsets, sizes)]
    for a, b in itertools.combinations(boxes, 2):
        assert min(a[2], b[2]) <= max(a[0], b[0]) + 1e-9 or min(a[3], b[3]) <= max(a[1], b[1]) + 1e-9


def test_limits_hold_the_data_with_the_stated_margin():
    lo, hi = data_limits(np.array([0.0, 1.0]), np.array([3.7, np.nan]), margin=0.1)
    assert (lo, hi) == pytest.approx((-0.37, 4.07))
    (x0, x1, y0, y1), (a0, a1, b0, b1) = equal_span_limits([(0, 2, 0, 0.2), (0, 1, -1, 1)])
    assert x1 - x0 == y1 - y0 == a1 - a0 == b1 - b0 == pytest.approx(2.0)
    assert (y0 + y1) / 2 == pytest.approx(0.1)


def test_marks_survive_the_csv():
    data = pd.DataFrame({"t_s": [0.0, 1.0], "x_m": [0.0, 1.0]})
    marks = [Mark(NOT_REACHED, "R#1 0.90 m from goal", 1.0, 2.0, 30.0, 0.9, "m", "R#1")]
    back = pd.read_csv(io.StringIO(with_marks(data, marks).to_csv(index=False)))
    assert len(plotted_rows(back)) == 2 and read_marks(back)["mark_value"].tolist() == [0.9]
    assert read_marks(pd.read_csv(io.StringIO(with_marks(data, []).to_csv(index=False)))).empty


# --------------------------------------------------------------------------- synthetic runs

def _pose_result(states: np.ndarray, goals: np.ndarray, dt: float = 0.1, d_min: float = D_MIN) -> SimulationResult:
    """A pose run as the simulation saves it, from given states (T, n, 3) and goals (n, 3)."""
    t = dt * np.arange(len(states))
    inputs = np.diff(states[:, :, :2], axis=0)
    inputs = np.stack([np.linalg.norm(inputs, axis=2) / dt, np.zeros(inputs.shape[:2])], axis=2)
    error = np.linalg.norm(states[:, :, :2] - goals[None, :, :2], axis=2)
    full = np.linalg.norm((states - goals).reshape(len(t), -1), axis=1)
    n = states.shape[1]
    pair = min((np.linalg.norm(states[:, i, :2] - states[:, j, :2], axis=1).min()
                for i, j in itertools.combinations(range(n), 2)), default=float("nan"))
    metrics = {"n_robots": n, "ts_s": dt, "horizon": 30, "d_min_m": d_min, "v_max_mps": 0.22, "w_max_radps": 2.0,
               "goal_position_tolerance_m": TOL, "all_reached": bool(error[-1].max() <= TOL),
               "max_final_position_error_m": float(error[-1].max()), "min_pairwise_distance_m": pair,
               "stop_test_met": bool(full[-1] < 0.05), "stop_state_norm": 0.05,
               "time_to_goal_s": float(t[-1])}
    arrays = {"t": t, "states": states, "inputs": inputs, "goals": goals, "position_error": error,
              "state_error_norm": full}
    return SimulationResult(arrays, metrics)


def _approach(start, goal, n_t: int, stop_short: float = 0.0) -> np.ndarray:
    """A straight run from start to goal at 0.2 m/s that ends ``stop_short`` before the goal."""
    start, goal = np.asarray(start, float), np.asarray(goal, float)
    direction = (goal - start) / np.linalg.norm(goal - start)
    reach = np.linalg.norm(goal - start) - stop_short
    s = np.minimum(0.02 * np.arange(n_t), reach)
    xy = start + s[:, None] * direction
    return np.column_stack([xy, np.full(n_t, np.arctan2(direction[1], direction[0]))])


def synthetic_failing_run(n_t: int = 200) -> SimulationResult:
    """R#1 and R#2 swap and pass 0.2 m apart (d_min 0.3 m); R#2 stalls 0.5 m short; R#3 reaches alone."""
    goals = np.array([[1.0, 0.1, 0.02], [-1.0, -0.1, np.pi - 0.02], [0.0, 1.5, np.pi / 2 + 0.02]])
    states = np.stack([_approach([-1.0, 0.1], goals[0, :2], n_t), _approach([1.0, -0.1], goals[1, :2], n_t, 0.5),
                       _approach([0.0, 0.8], goals[2, :2], n_t)], axis=1)
    return _pose_result(states, goals)


def synthetic_good_run(n_t: int = 200) -> SimulationResult:
    goals = np.array([[1.0, 0.5, 0.02], [-1.0, -0.5, np.pi - 0.02]])
    states = np.stack([_approach([-1.0, 0.5], goals[0, :2], n_t), _approach([1.0, -0.5], goals[1, :2], n_t)], axis=1)
    return _pose_result(states, goals)


def expected_failures(result: SimulationResult, panel: str = "") -> dict[str, set[str]]:
    """Who a figure must mark, from the states (not from the drawing code): misses and violations."""
    s, g, m = result.arrays["states"], result.arrays["goals"], result.metrics
    final = np.linalg.norm(s[-1, :, :2] - g[:, :2], axis=1)
    misses = {f"R#{i + 1}" for i in np.flatnonzero(final > m["goal_position_tolerance_m"])}
    pairs = {f"R#{i + 1}-R#{j + 1}" for i, j in itertools.combinations(range(s.shape[1]), 2)
             if np.linalg.norm(s[:, i, :2] - s[:, j, :2], axis=1).min() < m["d_min_m"] - VIOLATION_TOL}
    return {NOT_REACHED: misses, VIOLATION: pairs}


def check_figure(fig, data: pd.DataFrame, panels: dict[str, object], columns: tuple[str, str],
                 failed: dict[str, SimulationResult], per_line: bool = False) -> None:
    """The three checks of a figure: nothing clipped, every series in a legend, every failure marked."""
    fig.canvas.draw()
    plotted, marks = plotted_rows(data), read_marks(data)
    for panel, ax in panels.items():
        rows = plotted if panel == "" else plotted[plotted["scenario"] == panel]
        assert len(rows) > 0
        assert outside_limits(ax, rows[columns[0]], rows[columns[1]]) == 0, f"data clipped in panel {panel!r}"
        inside = marks[(marks["panel"].astype("string").fillna("") == panel) & marks["mark_x"].notna()]
        assert outside_limits(ax, inside["mark_x"], inside["mark_y"]) == 0, f"marks clipped in panel {panel!r}"
    assert legend_gaps(fig, per_line=per_line) == []
    assert hidden_lines(fig) == []
    for panel, result in failed.items():
        expected = expected_failures(result)
        here = marks[marks["panel"].astype("string").fillna("") == panel]
        for kind, who in expected.items():
            assert set(here.loc[here["mark"] == kind, "who"]) == who, (panel, kind)


def test_snapshots_mark_the_miss_the_stall_and_the_violation():
    run = synthetic_failing_run()
    fig, data = F.snapshots(run, "synthetic")
    check_figure(fig, data, {"": fig.axes[0]}, ("x_m", "y_m"), {"": run})
    marks = read_marks(data)
    miss = marks[marks["mark"] == NOT_REACHED].iloc[0]
    assert miss["mark_value"] == pytest.approx(0.5, abs=1e-6)
    assert marks.loc[marks["mark"] == STALL, "who"].tolist() == ["R#2"]
    violation = marks[marks["mark"] == VIOLATION].iloc[0]
    distance = np.linalg.norm(run.arrays["states"][:, 0, :2] - run.arrays["states"][:, 1, :2], axis=1)
    assert violation["mark_value"] == pytest.approx(distance.min())
    assert violation["mark_t_s"] == pytest.approx(run.arrays["t"][np.argmin(distance)])


def test_a_run_without_failures_has_no_failure_marks():
    fig, data = F.snapshots(synthetic_good_run(), "synthetic")
    check_figure(fig, data, {"": fig.axes[0]}, ("x_m", "y_m"), {})
    assert read_marks(data)["mark"].tolist() == [NOTE]       # the outcome line only


def test_velocities_mark_where_the_stall_starts():
    run = synthetic_failing_run()
    fig, data = F.velocities(run, 0, "synthetic")
    check_figure(fig, data, {"": fig.axes[0]}, ("t_s", "v_mps"), {})
    stall = read_marks(data)
    assert stall["mark"].tolist() == [STALL] and stall["who"].tolist() == ["R#2"]
    t, d = run.arrays["t"], run.arrays["position_error"][:, 1]
    arrived = t[np.flatnonzero(d <= d[-1] + STALL_PROGRESS)[0]]
    assert stall["mark_t_s"].iloc[0] == pytest.approx(arrived)


def test_deadlock_panels_mark_the_deadlock_or_say_there_is_none():
    good, bad = synthetic_good_run(), synthetic_failing_run()
    results = {"deadlock1": good, "deadlock1_short": bad, "deadlock2": good, "deadlock2_short": bad,
               "deadlock3": good, "deadlock3_short": good}
    fig, data = F.fig_3_42(results)
    panels = {name: ax for name, ax in zip(F.DEADLOCKS, fig.axes)}
    scenario_panels = {f"{name}_short": ax for name, ax in panels.items()} | panels
    check_figure(fig, data, scenario_panels, ("x_m", "y_m"), {"deadlock1_short": bad, "deadlock2_short": bad})
    notes = read_marks(data)
    assert notes.loc[notes["mark"] == NOTE, "panel"].tolist() == ["deadlock3"]


def test_plateau_has_one_legend_entry_per_line_and_marks_the_unmet_stop_test():
    good, bad = synthetic_good_run(), synthetic_failing_run()
    fig, data = F.fig_3_plateau({"sc1_sim": bad, "sc2_sim": good, "sc3_sim": synthetic_good_run(150)})
    check_figure(fig, data, {}, ("t_s", "state_error_norm"), {}, per_line=True)
    ax = fig.axes[0]
    for name in F.PLATEAU:
        rows = plotted_rows(data)[plotted_rows(data)["scenario"] == name]
        assert outside_limits(ax, rows["t_s"], rows["state_error_norm"]) == 0
    marks = read_marks(data)
    assert set(marks.loc[marks["mark"] == NOT_REACHED, "panel"]) == {"sc1_sim"}


def test_small_runs_mark_the_robot_that_stops_short():
    good, bad = synthetic_good_run(), synthetic_failing_run()
    fig, data = F.fig_3_small({"m1": good, "m2": bad, "m3": good})
    check_figure(fig, data, dict(zip(F.SMALL, fig.axes)), ("x_m", "y_m"), {"m2": bad})


# --------------------------------------------------------------------------- the saved results

SNAPSHOTS = ("fig_3_24", "fig_3_25", "fig_3_26", "fig_3_27", "fig_3_28", "fig_3_29")


def _saved(names: tuple[str, ...]) -> dict[str, SimulationResult]:
    folders = {n: paths.scenario_dir("nmpc_pose", n) for n in names}
    if not all((f / "metrics.json").is_file() for f in folders.values()):
        pytest.fail("the pipeline ran but left no saved nmpc_pose results for " + ", ".join(names))
    return {n: load_result(f, trajectory=False) for n, f in folders.items()}


@pytest.mark.pipeline
@pytest.mark.parametrize("name", SNAPSHOTS)
def test_saved_snapshots_mark_every_failure_the_metrics_flag(pipeline, name):
    spec = STUDY.figure(name)
    results = _saved(spec.scenarios)
    run = results[spec.scenarios[0]]
    fig, data = spec.draw(results)
    check_figure(fig, data, {"": fig.axes[0]}, ("x_m", "y_m"), {"": run})
    m, marks = run.metrics, read_marks(data)
    outcome = " ".join(marks.loc[marks["mark"] == NOTE, "mark_label"])
    assert ("stop test never met" in outcome) == (not m["stop_test_met"])
    assert f"{m['max_final_position_error_m']:.3f} m" in outcome or not m["all_reached"]
    if not m["all_reached"]:
        assert (marks["mark"] == NOT_REACHED).any()
    if m["min_pairwise_distance_m"] < m["d_min_m"] - VIOLATION_TOL:
        worst = marks[marks["mark"] == VIOLATION]["mark_value"].min()
        assert worst == pytest.approx(m["min_pairwise_distance_m"])


@pytest.mark.pipeline
@pytest.mark.study("nmpc_pose")
def test_saved_fig_3_31_marks_the_stalls(pipeline):
    spec = STUDY.figure("fig_3_31")
    results = _saved(spec.scenarios)
    fig, data = spec.draw(results)
    check_figure(fig, data, {"": fig.axes[0]}, ("t_s", "v_mps"), {})
    run = results[spec.scenarios[0]]
    short = {f"R#{i + 1}" for i in np.flatnonzero(run.arrays["position_error"][-1] > TOL)}
    assert short and set(read_marks(data).query("mark == @STALL")["who"]) == short


@pytest.mark.pipeline
@pytest.mark.study("nmpc_pose")
def test_saved_fig_3_42_plateau_and_small(pipeline):
    spec = STUDY.figure("fig_3_42")
    results = _saved(spec.scenarios)
    fig, data = spec.draw(results)
    panels = {name: ax for name, ax in zip(F.DEADLOCKS, fig.axes)}
    failed = {n: r for n, r in results.items() if not r.metrics["all_reached"]}
    check_figure(fig, data, {f"{n}_short": ax for n, ax in panels.items()} | panels, ("x_m", "y_m"), failed)
    for name in F.DEADLOCKS:
        if results[name].metrics["all_reached"] and results[f"{name}_short"].metrics["all_reached"]:
            assert name in set(read_marks(data).query("mark == @NOTE")["panel"])
    plateau = STUDY.figure("fig_3_plateau")
    fig, data = plateau.draw(_saved(plateau.scenarios))
    check_figure(fig, data, {}, ("t_s", "state_error_norm"), {}, per_line=True)
    unmet = {n for n, r in _saved(plateau.scenarios).items() if not r.metrics["stop_test_met"]}
    assert set(read_marks(data).query("mark == @NOT_REACHED")["panel"]) == unmet
    small = STUDY.figure("fig_3_small")
    results = _saved(small.scenarios)
    fig, data = small.draw(results)
    check_figure(fig, data, dict(zip(F.SMALL, fig.axes)), ("x_m", "y_m"),
                 {n: r for n, r in results.items() if not r.metrics["all_reached"]})
