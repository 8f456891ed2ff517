"""Figs 3.59/3.60, the Lyapunov and failure-sweep figures: data inside the axes, markers where the data say."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest

from mamp.repro.config import apply_overrides, load_config, scenario_params
from mamp.repro.style import heading_marker
from mamp.studies import get_study
from mamp.uav import figures


def simulate(scenario: str, **overrides):
    params = apply_overrides(scenario_params(load_config(), "uav", scenario), overrides)
    return get_study("uav").kinds[params["kind"]](params)


@pytest.fixture(scope="module")
def gazebo_2():
    return simulate("gazebo_2", duration_s=40.0)     # the failure at 30 s and 10 s after it


def _inside(ax, x, y) -> bool:
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    x, y = np.asarray(x, float), np.asarray(y, float)
    keep = np.isfinite(x) & np.isfinite(y)
    return bool(np.all((x0 <= x[keep]) & (x[keep] <= x1) & (y0 <= y[keep]) & (y[keep] <= y1)))


@pytest.mark.parametrize("theta", [0.0, np.pi / 2, -2.0])
def test_the_start_marker_points_along_the_heading(theta):
    tip = heading_marker(theta).get_user_transform().transform([(1.0, 0.0)])[0]
    assert tip == pytest.approx([np.cos(theta), np.sin(theta)], abs=1e-12)


def test_both_panels_start_the_target_where_it_starts(gazebo_2):
    fig, data = figures.fig_3_60({"gazebo_2": gazebo_2})
    fig.canvas.draw()
    ax_a, ax_b = fig.axes[:2]
    start = gazebo_2.arrays["target_pos"][0, :2]
    a = data[(data["panel"] == "a") & (data["agent"] == "target")]
    b = data[data["panel"] == "b"]
    assert a[["x_m", "y_m"]].iloc[0].to_numpy() == pytest.approx(start)
    assert b[["target_x_m", "target_y_m"]].iloc[0].to_numpy() == pytest.approx(start)
    for ax in (ax_a, ax_b):
        marker = next(line for line in ax.get_lines() if line.get_label().startswith("target start"))
        assert np.ravel(marker.get_xydata())[:2] == pytest.approx(start)
    # the centre is drawn from the end of take-off, and every plotted point is inside its panel
    takeoff = gazebo_2.metrics["takeoff_s"]
    assert b.loc[b["t_s"] < takeoff, "centroid_x_m"].isna().all() and b.loc[b["t_s"] >= takeoff, "centroid_x_m"].notna().all()
    assert _inside(ax_a, data.loc[data["panel"] == "a", "x_m"], data.loc[data["panel"] == "a", "y_m"])
    assert _inside(ax_b, b["target_x_m"], b["target_y_m"]) and _inside(ax_b, b["centroid_x_m"], b["centroid_y_m"])
    plt.close(fig)


def test_the_failure_circle_is_drawn_on_top_of_the_target_path(gazebo_2):
    fig, _ = figures.fig_3_60({"gazebo_2": gazebo_2})
    ax = fig.axes[0]
    target = next(line for line in ax.get_lines() if line.get_label() == "target (WMR)")
    failure = next(line for line in ax.get_lines() if "fails" in line.get_label())
    assert np.ravel(failure.get_xydata())[:2] == pytest.approx(gazebo_2.arrays["failure_positions"][0, :2])
    assert failure.get_zorder() > target.get_zorder() and failure.get_markerfacecolor() not in ("k", "black", "none")
    plt.close(fig)


def test_lyapunov_centroid_errors_are_floored_and_inside(gazebo_2):
    results = dict.fromkeys(figures.SCENARIOS, gazebo_2)
    fig, data = figures.fig_3_lyapunov(results)
    ax_c = fig.axes[1]
    plotted = data["centroid_error_plotted_m"].dropna()
    assert plotted.min() >= figures.CENTROID_FLOOR_M
    assert ax_c.get_ylim()[0] < figures.CENTROID_FLOOR_M and plotted.max() <= ax_c.get_ylim()[1]
    below = data["centroid_error_m"] < figures.CENTROID_FLOOR_M
    assert (data.loc[below & data["centroid_error_plotted_m"].notna(), "centroid_error_plotted_m"]
            == figures.CENTROID_FLOOR_M).all()
    plt.close(fig)


def test_failure_sweep_points_are_inside_with_a_margin():
    sweep = simulate("failure_sweep", n_uavs=[4], seeds=[0, 1])
    fig, table = figures.fig_3_failure_sweep({"failure_sweep": sweep})
    ax_r, ax_d = fig.axes[:2]
    assert table["reconvergence_max_s"].max() < ax_r.get_ylim()[1]
    assert table["min_distance_m"].max() < ax_d.get_ylim()[1]
    for ax in (ax_r, ax_d):
        points = [line for line in ax.get_lines() if line.get_label().startswith("N = ")]
        assert points and all(_inside(ax, *line.get_xydata().T) for line in points)    # jittered x included
    plt.close(fig)


def test_every_series_has_a_legend_entry_and_none_hides_another(gazebo_2):
    from mamp.repro.style import hidden_lines, legend_gaps

    for draw in (figures.fig_3_60, figures.fig_3_lyapunov):
        results = {"gazebo_2": gazebo_2} if draw is figures.fig_3_60 else dict.fromkeys(figures.SCENARIOS, gazebo_2)
        fig, _ = draw(results)
        assert legend_gaps(fig) == []
        if draw is figures.fig_3_60:          # (the Lyapunov stand-in repeats one run four times on purpose)
            assert hidden_lines(fig) == []
        plt.close(fig)
