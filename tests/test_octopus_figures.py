"""fig_2_motions: panel letters, legends off the curves, the 5 m line named, torsion floored as stated."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest

from mamp.octopus import figures
from mamp.repro.config import apply_overrides, load_config, scenario_params
from mamp.studies import get_study


def simulate(scenario: str, **overrides):
    params = apply_overrides(scenario_params(load_config(), "octopus", scenario), overrides)
    return get_study("octopus").kinds[params["kind"]](params)


@pytest.fixture(scope="module")
def drawn():
    # the two short runs stand in for all five trajectories (the figure only reads their arrays)
    short = {name: simulate(name) for name in ("ellipse", "reach")}
    results = {"line": short["reach"], "ellipse": short["ellipse"], "sinusoid": short["reach"],
               "reach": short["reach"], "fetch": short["ellipse"]}
    fig, data = figures.fig_2_motions(results)
    yield results, fig, data
    plt.close(fig)


def test_panels_are_lettered(drawn):
    _, fig, _ = drawn
    assert [ax.get_title(loc="left")[:3] for ax in fig.axes[:4]] == ["(a)", "(b)", "(c)", "(d)"]


def test_torsion_is_floored_and_every_plotted_value_is_inside(drawn):
    _, fig, data = drawn
    ax = fig.axes[2]
    floor = figures.TORSION_FLOOR_DEG
    assert (data["max_twist_plotted_deg"] >= floor).all()
    raw_below = data["max_twist_deg"] < floor
    assert (data.loc[raw_below, "max_twist_plotted_deg"] == floor).all()
    assert (data.loc[~raw_below, "max_twist_plotted_deg"] == data.loc[~raw_below, "max_twist_deg"]).all()
    low, high = ax.get_ylim()
    assert low <= floor and data["max_twist_plotted_deg"].max() <= high
    assert any(f"{floor:g} deg" in line.get_label() for line in ax.get_lines())     # the floor is said


def test_the_initial_length_line_is_named_and_the_trajectory_legend_sits_below(drawn):
    results, fig, _ = drawn
    ax = fig.axes[0]
    initial = results["line"].metrics["initial_length_m"]
    named = [line for line in ax.get_lines() if line.get_label() == f"initial length {initial:g} m"]
    assert named and np.allclose(named[0].get_ydata(), initial)
    assert ax.get_legend() is None and fig.legends                                   # nothing covers panel (a)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    legend = fig.legends[0].get_window_extent(renderer)
    assert not any(legend.overlaps(a.get_window_extent(renderer)) for a in fig.axes[:4])
    labels = [text.get_text() for text in fig.legends[0].get_texts()]
    assert len(labels) == len(set(labels)) == 6


def test_every_series_has_a_legend_entry(drawn):
    from mamp.repro.style import legend_gaps

    assert legend_gaps(drawn[1]) == []
