"""Figs 3.4 / 3.6 show every sample they save: data against the axes the figure reports, not pixels."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pytest

from mamp.omni import figures
from mamp.repro.config import apply_overrides, load_config, scenario_params
from mamp.repro.style import plotted_rows
from mamp.studies import get_study


def simulate(scenario: str, **overrides):
    params = apply_overrides(scenario_params(load_config(), "omni", scenario), overrides)
    return get_study("omni").kinds[params["kind"]](params)


@pytest.fixture(scope="module")
def circle():
    return simulate("circle")


@pytest.fixture(scope="module")
def drawn(circle):
    fig, data = figures.fig_3_4({"circle": circle})
    yield fig, plotted_rows(data)          # the plotted samples (the claims' rows follow them in the CSV)
    plt.close(fig)


def _axes(fig, prefix: str) -> dict[str, object]:
    every = [a for ax in fig.axes for a in (ax, *ax.child_axes)]            # insets are child axes
    return {ax.get_label().split(" ", 1)[1]: ax for ax in every if ax.get_label().startswith(prefix)}


def test_every_sample_lies_inside_its_panel(drawn):
    fig, data = drawn
    panels = _axes(fig, "panel ")
    assert set(panels) == set(data["controller"])
    for name, rows in data.groupby("controller"):
        ax = panels[name]
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        assert x0 <= rows["t_s"].min() and rows["t_s"].max() <= x1
        for column in ("pose_error_m", "twist_error_m_s"):
            assert y0 <= rows[column].min() and rows[column].max() <= y1, (name, column, rows[column].max(), y1)


def test_the_start_up_transient_is_not_cut(drawn, circle):
    """The circle starts 3.6 m from its reference: the axis reaches that, with a margin."""
    fig, data = drawn
    top = max(ax.get_ylim()[1] for ax in _axes(fig, "panel ").values())
    assert top >= data["pose_error_m"].max() > 3.0


def test_an_inset_shows_the_maxima_when_the_transient_dwarfs_them(drawn, circle):
    fig, _ = drawn
    m = circle.metrics
    insets = _axes(fig, "inset ")
    assert set(insets) == set(figures.CONTROLLERS)
    for name, ix in insets.items():
        low, high = ix.get_ylim()
        assert low <= 0 and high >= max(m[f"{name}_pose_max"], m[f"{name}_twist_max"])
        assert high < 0.5 * _axes(fig, "panel ")[name].get_ylim()[1]      # a zoom, not a copy


def test_no_inset_when_the_steady_state_is_comparable():
    """Fig. 3.6: the bowtie's transient is under 2.5 times its steady part, so no inset, and no sample is cut."""
    fig, data = figures.fig_3_6({"bowtie": simulate("bowtie")})
    data = plotted_rows(data)
    assert not _axes(fig, "inset ")
    for name, ax in _axes(fig, "panel ").items():
        rows = data[data["controller"] == name]
        assert rows[["pose_error_m", "twist_error_m_s"]].to_numpy().max() <= ax.get_ylim()[1]
    plt.close(fig)


def test_the_y_label_names_both_units(drawn):
    fig, _ = drawn
    label = _axes(fig, "panel ")["classical"].get_ylabel()
    assert "[m]" in label and "[m/s]" in label


def test_every_series_has_a_legend_entry(drawn):
    from mamp.repro.style import legend_gaps

    assert legend_gaps(drawn[0]) == []
