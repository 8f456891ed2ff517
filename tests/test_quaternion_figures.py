"""Figs 3.13, 3.15-3.18 (simulated): data inside the axes, series told apart, the same-path finding measured."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest

from mamp.quaternion import figures
from mamp.repro.config import apply_overrides, load_config, scenario_params
from mamp.studies import get_study


def simulate(scenario: str, **overrides):
    params = apply_overrides(scenario_params(load_config(), "quaternion", scenario), overrides)
    return get_study("quaternion").kinds[params["kind"]](params)


@pytest.fixture(scope="module")
def avoidance():
    return {name: simulate(name) for name in ("fig_3_18_sim_nav", "fig_3_18_sim_art")}


def test_portrait_axes_hold_every_trajectory_and_equilibrium():
    results = {name: simulate(name) for name in ("portrait_negative", "portrait_positive")}
    fig, data = figures.fig_3_13(results)
    panels = [ax for ax in fig.axes if ax.get_title().startswith("(")]
    for ax, (tag, rows), name in zip(panels, data.groupby("panel", sort=True), ("portrait_negative", "portrait_positive")):
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        assert x0 <= rows["rho_m"].min() and rows["rho_m"].max() <= x1
        beta = rows["beta_rad"] / np.pi
        orders = results[name].arrays["equilibrium_order"]
        assert y0 <= min(beta.min(), orders.min()) and max(beta.max(), orders.max()) <= y1
        assert x1 < 1.1 * rows["rho_m"].max() + 0.2      # no empty band beyond the data (it ran to 4.3 m)
    plt.close(fig)


def test_the_two_scenarios_of_fig_3_16_sim_are_drawn_differently():
    fig, data = figures.fig_3_16_sim({"fig_3_16_sim": simulate("fig_3_16_sim")})
    for ax in fig.axes:
        paths = [line for line in ax.get_lines() if line.get_label().startswith("scenario")]
        styles = {(line.get_color(), line.get_linestyle()) for line in paths}
        assert len(paths) >= 2 and len(styles) == len(paths)
    plt.close(fig)


def test_path_distance_is_the_gap_between_polylines_not_between_samples():
    """Two samplings of one arc (10 and 500 points) are one path; a 5 cm shift is a 5 cm gap."""
    arc = lambda n: np.stack([np.cos(np.linspace(0, 1.5, n)), np.sin(np.linspace(0, 1.5, n))], 1) * 2.0
    sparse, dense = arc(10), arc(500)
    sagitta = 2.0 * (1 - np.cos(1.5 / 9 / 2))             # the largest chord-to-arc gap of the sparse one
    assert figures.path_distance(sparse, dense) <= 1.01 * sagitta
    assert figures.path_distance(dense, dense + [0.05, 0.0]) == pytest.approx(0.05, rel=1e-6)


def test_fig_3_18_sim_states_the_same_path_finding_and_has_colour_bars(avoidance):
    fig, data = figures.fig_3_18_sim(avoidance)
    apart = figures.paths_apart(avoidance["fig_3_18_sim_nav"], avoidance["fig_3_18_sim_art"])
    assert apart < figures.SAME_PATH_M and np.allclose(data["paths_apart_max_m"], apart)
    notes = " ".join(text.get_text() for text in fig.texts)
    assert "same path" in notes and f"{1e3 * apart:.2g} mm" in notes
    assert sum(ax.get_label() == "<colorbar>" for ax in fig.axes) == 2
    panels = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
    for ax, (_, rows) in zip(panels, data.groupby("field", sort=False)):
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        assert x0 <= rows["x_m"].min() and rows["x_m"].max() <= x1 and y0 <= rows["y_m"].min() and rows["y_m"].max() <= y1
    plt.close(fig)


def test_different_paths_are_reported_as_different(avoidance):
    """Swap the art field's runs (start 1 against start 2): the note then gives the gap, not the finding."""
    from mamp.repro.results import SimulationResult

    art = avoidance["fig_3_18_sim_art"]
    a = dict(art.arrays)
    a["run"] = np.where(a["run"] == 0, 1, 0)
    swapped = {"fig_3_18_sim_nav": avoidance["fig_3_18_sim_nav"], "fig_3_18_sim_art": SimulationResult(a, art.metrics)}
    fig, _ = figures.fig_3_18_sim(swapped)
    notes = " ".join(text.get_text() for text in fig.texts)
    assert "same path" not in notes and "differ" in notes
    plt.close(fig)


def test_fig_3_17_sim_shows_the_whole_run():
    from mamp.repro.style import plotted_rows

    fig, data = figures.fig_3_17_sim({"fig_3_16_sim": simulate("fig_3_16_sim")})
    data = plotted_rows(data)
    assert len(fig.axes) == 2                                      # (a) negative, (b) positive gains, as Fig. 3.16
    for ax, (panel, rows) in zip(fig.axes, data.groupby("panel", sort=True)):
        assert ax.get_xlim()[0] <= rows["t_s"].min() and rows["t_s"].max() <= ax.get_xlim()[1]
        assert ax.get_ylim()[0] <= rows["rho_m"].min() and rows["rho_m"].max() <= ax.get_ylim()[1]
        labels = [line.get_label() for line in ax.get_lines()]
        assert len(labels) == len(set(labels)) == rows["run"].nunique()
    plt.close(fig)


def test_every_series_has_a_legend_entry_and_none_hides_another(avoidance):
    from mamp.repro.style import hidden_lines, legend_gaps

    drawn = [figures.fig_3_18_sim(avoidance), figures.fig_3_16_sim({"fig_3_16_sim": simulate("fig_3_16_sim")}),
             figures.fig_3_13({name: simulate(name) for name in ("portrait_negative", "portrait_positive")})]
    for fig, _ in drawn:
        assert legend_gaps(fig) == [] and hidden_lines(fig) == []
        plt.close(fig)
