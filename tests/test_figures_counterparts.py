"""Simulated counterparts of experiment figures (Figs 3.9, 3.11, 3.58, 3.61-3.63): data, never pixels.

Each figure is drawn from a run made here (or, with the pipeline, from the saved results) and
checked as a referee would: every plotted point inside its panel's axes, every series in a legend,
no line hiding another, and a failure mark wherever the arrays flag a failure (a pair of UAVs
closer than the safety distance, a centre that does not end at the target). The expected marks are
computed here from the positions, not by the functions that draw them.
"""

from __future__ import annotations

import itertools

import matplotlib
import numpy as np
import pandas as pd
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from mamp.omni import figures as omni_figures  # noqa: E402
from mamp.repro import paths  # noqa: E402
from mamp.repro.config import apply_overrides, load_config, scenario_params  # noqa: E402
from mamp.repro.errors import ParameterError  # noqa: E402
from mamp.repro.results import load_result  # noqa: E402
from mamp.repro.style import (  # noqa: E402
    NOT_REACHED,
    VIOLATION,
    hidden_lines,
    legend_gaps,
    outside_limits,
    plotted_rows,
    read_marks,
)
from mamp.studies import get_study  # noqa: E402
from mamp.uav import figures as uav_figures  # noqa: E402
from mamp.uav.settings import tracking_from_params  # noqa: E402

SAFETY_M = 0.1          # the claims' safety distance between UAVs (uav.*.min_distance)
UAV_FIGURES = {"fig_3_58_sim": "exp_one_uav", "fig_3_61_sim": "exp_one_uav", "fig_3_62_sim": "exp_1",
               "fig_3_63_sim": "exp_2"}
OMNI_FIGURES = {"fig_3_9_sim": ("circle", 25.0), "fig_3_11_sim": ("bowtie", 10.0)}


def simulate(study: str, scenario: str, **overrides):
    params = apply_overrides(scenario_params(load_config(), study, scenario), overrides)
    return get_study(study).kinds[params["kind"]](params)


@pytest.fixture(scope="module")
def uav_runs():
    return {name: simulate("uav", name) for name in ("exp_one_uav", "exp_1", "exp_2")}


@pytest.fixture(scope="module")
def crowded():
    """exp_1 cut at 6 s with a tiny potential constant: the UAVs crowd (closer than 0.1 m) and the
    centre is still far from the target when the run ends, so both marks must appear."""
    gains = dict(scenario_params(load_config(), "uav", "exp_1")["gains"], a=1.0e-4)
    return simulate("uav", "exp_1", duration_s=6.0, gains=gains,
                    initial_positions_m=[[-0.05, -0.6], [0.05, -0.6], [0.0, -0.5]])


def expected_uav_marks(result) -> dict[str, set[str]]:
    """Who must be marked, from the positions: pairs closer than the safety distance in 3-D, and the
    centre (or the lone UAV) ending outside the reconvergence tolerance of the raised target."""
    a, m = result.arrays, result.metrics
    pos = a["pos"]
    n = pos.shape[1]
    pairs = {f"UAV {i + 1}-UAV {j + 1}" for i, j in itertools.combinations(range(n), 2)
             if np.linalg.norm(pos[:, i] - pos[:, j], axis=1).min() < SAFETY_M}
    flying = a["active"][-1]
    centre = pos[-1, flying, :2].mean(axis=0)
    off = np.linalg.norm(centre - a["target_pos"][-1, :2]) > m["reconvergence_tolerance_m"]
    return {VIOLATION: pairs, NOT_REACHED: ({"centre" if n > 1 else "UAV 1"} if off else set())}


def panels_of(fig) -> dict[str, object]:
    """Main axes by panel letter, in order ("" for a single panel)."""
    axes = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
    return {"": axes[0]} if len(axes) == 1 else dict(zip("abc", axes))


def xy_columns(rows: pd.DataFrame) -> list[tuple[str, str]]:
    """The (x, y) column pairs a panel's rows plot: x-y paths, or quantities against time."""
    pairs = [("x_m", "y_m"), ("target_x_m", "target_y_m"), ("centroid_x_m", "centroid_y_m")]
    paths_ = [(x, y) for x, y in pairs if x in rows and y in rows and rows[y].notna().any()]
    if paths_ and "uav_x_m" not in rows:
        return paths_
    return [("t_s", c) for c in rows.columns
            if c.endswith("_m") and not c.startswith("mark_") and c != "t_s" and rows[c].notna().any()]


def check_uav_figure(fig, data: pd.DataFrame, result) -> None:
    fig.canvas.draw()
    plotted, marks = plotted_rows(data), read_marks(data)
    panels = panels_of(fig)
    for panel, ax in panels.items():
        rows = plotted[plotted["panel"].fillna("") == panel] if panel else plotted
        assert len(rows) > 0, panel
        for x, y in xy_columns(rows):
            assert outside_limits(ax, rows[x], rows[y]) == 0, f"{x}, {y} clipped in panel {panel!r}"
        here = marks[marks["panel"].astype("string").fillna("") == panel]
        assert outside_limits(ax, here["mark_x"], here["mark_y"]) == 0, f"marks clipped in panel {panel!r}"
    assert legend_gaps(fig) == []
    assert hidden_lines(fig) == []
    expected = expected_uav_marks(result)
    for kind, who in expected.items():
        assert set(marks.loc[marks["mark"] == kind, "who"]) == who, kind


# --------------------------------------------------------------------------- the one-UAV runs

def test_one_uav_is_a_valid_scenario_with_no_pair_metrics(uav_runs):
    m = uav_runs["exp_one_uav"].metrics
    assert m["n_uavs"] == 1
    assert m["min_distance_m"] is None and m["distance_bound_m"] is None and m["distance_drift_final_m"] is None
    assert m["H_max_increase_rel"] <= 1e-8           # H of Eq. 3.122 (no potential term) still falls


def test_no_uav_at_all_is_refused_with_a_message():
    params = scenario_params(load_config(), "uav", "exp_one_uav")
    with pytest.raises(ParameterError, match="at least one"):
        tracking_from_params({k: v for k, v in {**params, "initial_positions_m": []}.items() if k != "kind"})


def test_a_lone_uav_ends_above_the_target_at_the_flight_altitude(uav_runs):
    a, m = uav_runs["exp_one_uav"].arrays, uav_runs["exp_one_uav"].metrics
    final = a["pos"][-1, 0]
    assert np.linalg.norm(final[:2] - a["target_pos"][-1, :2]) < m["reconvergence_tolerance_m"]
    assert final[2] == pytest.approx(m["altitude_m"], abs=m["reconvergence_tolerance_m"])


# --------------------------------------------------------------------------- the UAV figures

@pytest.mark.parametrize("name", UAV_FIGURES)
def test_uav_counterparts_show_their_data_inside_and_explain_every_series(uav_runs, name):
    spec = get_study("uav").figure(name)
    result = uav_runs[UAV_FIGURES[name]]
    fig, data = spec.draw({UAV_FIGURES[name]: result})
    check_uav_figure(fig, data, result)
    assert plotted_rows(data)["t_s"].max() == pytest.approx(result.metrics["duration_s"])
    plt.close(fig)


def test_a_crowded_unconverged_run_is_marked_in_every_panel_that_shows_it(crowded):
    assert expected_uav_marks(crowded)[VIOLATION] and expected_uav_marks(crowded)[NOT_REACHED]
    fig, data = uav_figures.fig_3_62_sim({"exp_1": crowded})
    check_uav_figure(fig, data, crowded)
    marks = read_marks(data)
    assert set(marks.loc[marks["mark"] == VIOLATION, "panel"]) == {"a"}
    assert set(marks.loc[marks["mark"] == NOT_REACHED, "panel"]) == {"b"}
    worst = min(np.linalg.norm(crowded.arrays["pos"][:, i] - crowded.arrays["pos"][:, j], axis=1).min()
                for i, j in itertools.combinations(range(3), 2))
    assert marks.loc[marks["mark"] == VIOLATION, "mark_value"].min() == pytest.approx(worst)
    plt.close(fig)


def test_the_lone_uav_far_from_the_target_is_marked_in_both_one_uav_figures():
    short = simulate("uav", "exp_one_uav", duration_s=5.0)
    for draw in (uav_figures.fig_3_58_sim, uav_figures.fig_3_61_sim):
        fig, data = draw({"exp_one_uav": short})
        check_uav_figure(fig, data, short)
        assert read_marks(data)["mark"].tolist() == [NOT_REACHED]
        plt.close(fig)


def named_points(texts) -> set[str]:
    """What labels name: "target, UAV 1 end" (labels of one point, merged) names "target end" and "UAV 1 end"."""
    named = set()
    for text in texts:
        who, _, where = text.rpartition(" ")
        named |= {f"{part} {where}" for part in who.split(", ")} if who else {text}
    return named


def test_fig_3_61_points_out_the_start_and_end_of_the_uav_and_the_target(uav_runs):
    fig, _ = uav_figures.fig_3_61_sim({"exp_one_uav": uav_runs["exp_one_uav"]})
    texts = {child.get_text() for child in fig.axes[0].texts}
    assert {"target start", "target end", "UAV 1 start", "UAV 1 end"} <= named_points(texts)
    plt.close(fig)


def test_fig_3_58_keeps_the_flight_altitude_as_its_distance(uav_runs):
    r = uav_runs["exp_one_uav"]
    fig, data = uav_figures.fig_3_58_sim({"exp_one_uav": r})
    rows = plotted_rows(data).query("panel == 'b'")
    late = rows["t_s"] >= r.metrics["duration_s"] - 5.0                # the last 5 s (the settle window)
    assert rows.loc[late, "distance_m"].to_numpy() == pytest.approx(r.metrics["altitude_m"], abs=0.02)
    altitude = next(line for line in fig.axes[1].get_lines() if line.get_label().startswith("flight altitude"))
    assert np.ravel(altitude.get_ydata())[0] == pytest.approx(r.metrics["altitude_m"])
    plt.close(fig)


def test_fig_3_63_marks_the_failure_with_a_white_circle_and_black_arrows(uav_runs):
    r = uav_runs["exp_2"]
    fig, _ = uav_figures.fig_3_63_sim({"exp_2": r})
    ax_a, ax_b = fig.axes[:2]
    target = next(line for line in ax_a.get_lines() if line.get_label() == "target (WMR)")
    circle = next(line for line in ax_a.get_lines() if "fails" in line.get_label())
    assert np.ravel(circle.get_xydata())[:2] == pytest.approx(r.arrays["failure_positions"][0, :2])
    # distinguishable from the black target loop: white fill, drawn on top
    assert circle.get_markerfacecolor() in ("white", "w") and circle.get_zorder() > target.get_zorder()
    k = int(np.argmin(np.abs(r.arrays["t"] - r.arrays["failure_times"][0])))
    for ax, where in ((ax_a, r.arrays["failure_positions"][0, :2]), (ax_b, r.arrays["centroid"][k, :2])):
        arrows = [t for t in ax.texts if getattr(t, "arrow_patch", None) is not None and t.get_text() == ""]
        assert any(np.allclose(arrow.xy, where) for arrow in arrows)
    plt.close(fig)


def test_fig_3_63_shows_the_jump_of_the_centre_at_the_failure_and_its_return(uav_runs):
    r = uav_runs["exp_2"]
    _, data = uav_figures.fig_3_63_sim({"exp_2": r})
    c = plotted_rows(data).query("panel == 'c'")
    t_f, tol = r.arrays["failure_times"][0], r.metrics["reconvergence_tolerance_m"]
    before = c.loc[(c["t_s"] > t_f - 1.0) & (c["t_s"] < t_f), "centroid_error_m"].max()
    after = c.loc[(c["t_s"] > t_f) & (c["t_s"] < t_f + 1.0), "centroid_error_m"].max()
    assert after > 10 * max(before, tol / 10)                    # the sudden shift of the text
    assert c.loc[c["t_s"] >= t_f + r.arrays["reconvergence_times"][0], "centroid_error_m"].max() <= tol
    plt.close("all")


# --------------------------------------------------------------------------- the omni figures

@pytest.fixture(scope="module")
def omni_runs():
    return {name: simulate("omni", name) for name in ("circle", "bowtie")}


@pytest.mark.parametrize("name", OMNI_FIGURES)
def test_error_norm_counterparts_hold_every_sample_of_their_window(omni_runs, name):
    scenario, duration = OMNI_FIGURES[name]
    fig, data = get_study("omni").figure(name).draw({scenario: omni_runs[scenario]})
    fig.canvas.draw()
    assert data["t_s"].max() == pytest.approx(duration) and data["t_s"].min() == 0.0
    assert set(data["controller"]) == set(omni_figures.EXPERIMENT_CONTROLLERS)
    panels = {ax.get_label().split(" ", 1)[1]: ax for ax in fig.axes if ax.get_label().startswith("panel ")}
    for controller, rows in data.groupby("controller"):
        for column in ("pose_error_m", "twist_error_m_s"):
            assert outside_limits(panels[controller], rows["t_s"], rows[column]) == 0, (controller, column)
        stated = omni_figures.EXPERIMENT_MAXIMA[scenario][controller]
        lines = {round(float(np.ravel(line.get_ydata())[0]), 6) for line in panels[controller].get_lines()
                 if line.get_linestyle() == ":"}
        assert lines == {round(v, 6) for v in stated}              # the experiment's stated maxima, dotted
    assert legend_gaps(fig) == [] and hidden_lines(fig) == []
    plt.close(fig)


def test_only_a_panel_whose_transient_dwarfs_the_rest_gets_an_inset(omni_runs):
    fig, data = omni_figures.fig_3_9_sim({"circle": omni_runs["circle"]})
    insets = {ax.get_label() for main in fig.axes for ax in main.child_axes}
    for controller, rows in data.groupby("controller"):
        later = rows["t_s"] >= 2 * np.pi
        ratio = rows[["pose_error_m", "twist_error_m_s"]].to_numpy().max() / max(
            rows.loc[later, ["pose_error_m", "twist_error_m_s"]].to_numpy().max(),
            *omni_figures.EXPERIMENT_MAXIMA["circle"][controller])
        assert (f"inset {controller}" in insets) == (ratio > omni_figures.INSET_RATIO)
    plt.close(fig)


# --------------------------------------------------------------------------- the saved results

def _saved(study: str, scenarios: tuple[str, ...]):
    folders = {s: paths.scenario_dir(study, s) for s in scenarios}
    if not all((f / "metrics.json").is_file() for f in folders.values()):
        pytest.fail(f"the pipeline ran but left no saved {study} results for " + ", ".join(scenarios))
    return {s: load_result(f, trajectory=False) for s, f in folders.items()}


@pytest.mark.pipeline
@pytest.mark.parametrize("name", UAV_FIGURES)
def test_saved_uav_counterparts_mark_what_the_metrics_flag(pipeline, name):
    spec = get_study("uav").figure(name)
    results = _saved("uav", spec.scenarios)
    result = results[spec.scenarios[0]]
    fig, data = spec.draw(results)
    check_uav_figure(fig, data, result)
    m, marks = result.metrics, read_marks(data)
    if m["min_distance_m"] is not None and m["min_distance_m"] < SAFETY_M:
        assert marks.loc[marks["mark"] == VIOLATION, "mark_value"].min() == pytest.approx(m["min_distance_m"])
    if m["centroid_error_xy_final_m"] > m["reconvergence_tolerance_m"]:
        assert (marks["mark"] == NOT_REACHED).any()
    saved = pd.read_csv(paths.figure_file(name, "csv"))
    assert len(plotted_rows(saved)) == len(plotted_rows(data)) and len(read_marks(saved)) == len(marks)
    plt.close(fig)


@pytest.mark.pipeline
@pytest.mark.parametrize("name", OMNI_FIGURES)
def test_saved_error_norm_counterparts_are_the_saved_runs(pipeline, name):
    scenario, duration = OMNI_FIGURES[name]
    run = _saved("omni", (scenario,))[scenario]
    saved = pd.read_csv(paths.figure_file(name, "csv"))
    for controller, rows in saved.groupby("controller"):
        keep = run.arrays["t"] <= duration + 1e-9
        assert rows["pose_error_m"].to_numpy() == pytest.approx(run.arrays[f"{controller}_pose_error_true"][keep],
                                                                rel=1e-6)
