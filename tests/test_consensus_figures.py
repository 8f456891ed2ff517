"""Figs 2.6-2.9, fig_2_rates and fig_2_rmse_spacing: labels clear of the drawing, series told apart, data inside."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.colors import to_rgba
from matplotlib.text import Text

from mamp.consensus import figures
from mamp.repro.config import apply_overrides, load_config, scenario_params
from mamp.repro.results import SimulationResult
from mamp.studies import get_study


def simulate(scenario: str, **overrides):
    params = apply_overrides(scenario_params(load_config(), "consensus", scenario), overrides)
    return get_study("consensus").kinds[params["kind"]](params)


@pytest.fixture(scope="module")
def regulation():
    return {name: simulate(name) for name in (figures.SLOW, figures.FAST)}


def _label_boxes(ax):
    renderer = ax.figure.canvas.get_renderer()
    # the text's own box (an annotation's extent would include its leader line)
    return [Text.get_window_extent(text, renderer) for text in ax.texts if text.get_text().endswith(" s")]


def _assert_labels_clear(ax, lines: list[np.ndarray]) -> None:
    """No two time labels overlap, and no point of the drawn polylines lies inside a label's box."""
    ax.figure.canvas.draw()
    boxes = _label_boxes(ax)
    assert boxes
    for i, a in enumerate(boxes):
        assert not any(a.overlaps(b) for b in boxes[i + 1:])
    points = np.vstack([figures._polyline_samples(line, 0.01) for line in lines])
    pixels = ax.transData.transform(points)
    for box in boxes:
        inside = (box.x0 < pixels[:, 0]) & (pixels[:, 0] < box.x1) & (box.y0 < pixels[:, 1]) & (pixels[:, 1] < box.y1)
        assert not inside.any(), box


def test_fig_2_9_time_labels_keep_off_the_letters_and_each_other():
    r = simulate("asu")
    fig, _ = figures.fig_2_9({"asu": r})
    letters = [r.arrays[f"outline_{name}"] * figures.CM for name in ("A", "S", "U")]
    _assert_labels_clear(fig.axes[0], letters)
    assert len(_label_boxes(fig.axes[0])) == len(r.arrays["snapshot_times"])
    plt.close(fig)


def test_fig_2_7_time_labels_keep_off_the_links(regulation):
    r = regulation[figures.SLOW]
    fig, _ = figures.fig_2_7(regulation)
    joints = r.arrays["joints"] * figures.CM
    _assert_labels_clear(fig.axes[0], [joints[i, :, :2] for i in r.arrays["snapshot_index"]])
    plt.close(fig)


def test_fig_2_6_draws_down_to_the_rounding_floor(regulation):
    fig, data = figures.fig_2_6(regulation)
    ax = fig.axes[0]
    floor = figures.rounding_floor([(g["error_cm"].to_numpy(), g["eq_2_26_cm"].to_numpy()) for _, g in data.groupby("gain")])
    plotted = data[data["plotted"]]
    assert ax.get_ylim()[0] <= plotted["error_cm"].min() and plotted["error_cm"].max() <= ax.get_ylim()[1]
    assert (data.loc[~data["plotted"], "error_cm"] < floor).all()
    slow = data[data["gain"] == regulation[figures.SLOW].metrics["gain"]]
    assert slow["plotted"].all()                                  # the slow run is never cut (it was at 1e-6 cm)
    above = plotted["error_cm"] > 10 * floor                       # above the floor the run follows Eq. 2.26
    assert np.allclose(plotted.loc[above, "error_cm"], plotted.loc[above, "eq_2_26_cm"], rtol=figures.ROUNDING_REL)
    plt.close(fig)


def test_fig_2_rates_every_curve_of_panel_b_has_its_own_colour():
    sweep = simulate("rate_sweep", n_segments=[3, 5], gain_ratio_count=12)
    fig, data = figures.fig_2_rates({"rate_sweep": sweep})
    ax, bx = fig.axes[:2]
    colours = [to_rgba(line.get_color()) for line in bx.get_lines()]
    assert len(colours) == int(np.sum(sweep.arrays["n_segments"] == 5)) == len(set(colours))
    spread = figures._spread_over_n(sweep.arrays, "tip_rate")
    assert spread < figures.SAME_RATE_REL and "within" in ax.get_title()     # Eq. 2.26: the tip rate is K for any N
    labels = [line.get_label() for line in ax.get_lines() if not line.get_label().startswith("_")]
    assert len(labels) == len(set(labels))
    rates = np.concatenate([data["tip_rate"] / data["lambda2"], data["dispersion_rate"] / data["lambda2"]])
    assert ax.get_ylim()[0] <= rates.min() and rates.max() <= ax.get_ylim()[1]
    for line in bx.get_lines():
        y = line.get_ydata()
        assert bx.get_ylim()[0] <= y[y > 0].min() and y.max() <= bx.get_ylim()[1]
    plt.close(fig)


def test_fig_2_rmse_spacing_legend_is_outside_the_axes():
    spacing = np.array([0.001, 0.002, 0.005, 0.01])
    rmse = {"spacing_m": spacing, "rmse_mean_cm": 40 * spacing, "rmse_time_mean_cm": 30 * spacing,
            "rmse_polyline_mean_cm": 3 * spacing ** 0.5}
    fig, _ = figures.fig_2_rmse_spacing({"asu_spacing": SimulationResult(rmse, {})})
    ax = fig.axes[0]
    assert ax.get_legend() is None and fig.legends
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    assert not fig.legends[0].get_window_extent(renderer).overlaps(ax.get_window_extent(renderer))
    plt.close(fig)


def test_regulation_figures_explain_every_series(regulation):
    from mamp.repro.style import legend_gaps

    for draw in (figures.fig_2_6, figures.fig_2_7, figures.fig_2_8):
        fig, _ = draw(regulation)
        assert legend_gaps(fig) == []
        plt.close(fig)
