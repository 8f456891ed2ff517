"""A referee's reading of the quick-tier figures (issue 29): data and artists, never pixels.

Every reproduced number a figure shows has the paper's value beside it, read from paper/claims.yaml; every
claim on a figure's runs that fails is marked in the figure's data (a ``failed_claim`` row naming the claim)
and listed in the image; panel letters are distinct; one robot has one colour in every study; legends and
labels keep off the data; the simulated counterparts say so in the image; the campaign figures state their
success rule with the result k/n. The expected claims are judged here with mamp.repro.claims on the saved
metrics (or read from the registry with yaml), not by the figure code that draws them.
"""

from __future__ import annotations

import itertools
import re

import matplotlib
import numpy as np
import pandas as pd
import pytest
import yaml

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402
from matplotlib.text import Text  # noqa: E402

from mamp.repro import paths  # noqa: E402
from mamp.repro.campaign import Runner, campaign_figure, campaign_from_config, get_runner  # noqa: E402
from mamp.repro.claims import claims_table, expression_references, load_claims, results_lookup  # noqa: E402
from mamp.repro.config import load_config  # noqa: E402
from mamp.repro.results import SimulationResult, load_result  # noqa: E402
from mamp.repro.style import (  # noqa: E402
    FAILED_CLAIM,
    NOTE,
    PAPER_VALUE,
    failed_claim_marks,
    hidden_lines,
    legend_gaps,
    outside_limits,
    paper_text,
    paper_value,
    plotted_rows,
    read_marks,
    robot_colour,
)
from mamp.studies import get_study  # noqa: E402

# the figures changed for the referee, by study
CHANGED = {
    "consensus": ("fig_2_8", "fig_2_9"),
    "octopus": ("fig_2_12", "fig_2_13", "fig_2_14", "fig_2_15", "fig_2_timing"),
    "omni": ("fig_3_4", "fig_3_6", "fig_3_8_sim", "fig_3_10_sim"),
    "quaternion": ("fig_3_16_sim", "fig_3_17_sim"),
    "uav": ("fig_3_58_sim", "fig_3_59", "fig_3_60", "fig_3_61_sim", "fig_3_62_sim", "fig_3_63_sim"),
}
FIGURES = [(study, name) for study, names in CHANGED.items() for name in names]
# the numbers the dissertation states that these figures reproduce: the claims whose paper value stands beside ours
SHOWN = {
    "fig_2_9": ("consensus.asu_rmse", "consensus.asu_rmse_percent"),
    "fig_2_12": ("octopus.rmse_line_cm",), "fig_2_13": ("octopus.rmse_ellipse_cm",),
    "fig_2_14": ("octopus.rmse_sinusoid_cm",), "fig_2_15": ("octopus.rmse_reach_cm", "octopus.rmse_fetch_cm"),
    "fig_3_4": tuple(f"omni.circle_{c}_{q}" for c in ("classical", "hinf_eq_3_20") for q in ("pose", "twist")),
    "fig_3_6": tuple(f"omni.bowtie_{c}_{q}" for c in ("classical", "hinf_eq_3_20") for q in ("pose", "twist")),
}
COUNTERPARTS = {"fig_3_58_sim": "simulated counterpart", "fig_3_61_sim": "simulated counterpart",
                "fig_3_62_sim": "simulated counterpart", "fig_3_63_sim": "simulated counterpart",
                "fig_3_59": "re-simulation, not Gazebo", "fig_3_60": "re-simulation, not Gazebo"}


def registry_paper(claim_id: str):
    """The paper value of a claim, read from paper/claims.yaml directly (not through the figures' code)."""
    entries = yaml.safe_load(paths.claims_file().read_text())
    return next(entry["paper"] for entry in entries if entry["id"] == claim_id)


def figure_texts(fig) -> list[str]:
    """Every text of the figure: titles, labels, annotations, figure texts, suptitle and legend entries."""
    texts = [t.get_text() for t in fig.findobj(Text)]
    return [t for t in texts if t]


def inside_canvas(fig) -> list[str]:
    """Titles, figure legends and figure texts that stick out of the canvas (empty when everything is inside)."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    width, height = fig.bbox.width, fig.bbox.height
    out = []
    items = [t for ax in fig.axes for t in (ax.title, ax._left_title, ax._right_title) if t.get_text()]
    for item in items + list(fig.legends) + [t for t in fig.texts if t.get_text()]:
        box = item.get_window_extent(renderer)
        if box.x0 < -1 or box.y0 < -1 or box.x1 > width + 1 or box.y1 > height + 1:
            out.append(str(getattr(item, "get_text", lambda: type(item).__name__)())[:40])
    return out


# --------------------------------------------------------------------------- the vocabulary, on made-up runs

def test_paper_values_are_the_registry_s():
    for claim_id in itertools.chain(*SHOWN.values()):
        assert paper_value(claim_id) == registry_paper(claim_id)
    assert paper_text("octopus.rmse_line_cm") == f"paper {registry_paper('octopus.rmse_line_cm'):g} cm"
    assert paper_text("consensus.asu_rmse_percent").endswith(" %")
    with pytest.raises(KeyError, match="not in"):
        paper_value("octopus.no_such_claim")


def _asu(rmse_cm: float) -> SimulationResult:
    return SimulationResult({}, {"rmse_mean_cm": rmse_cm})


def test_a_claim_on_the_runs_is_marked_when_it_fails_and_only_then():
    """consensus.asu_rmse reads asu:rmse_mean_cm, band [0.012, 0.048]: a run at the paper's value passes, one at a
    tenth of it fails; the claims whose metric is missing from the run are not judged (never marked)."""
    assert failed_claim_marks("consensus", {"asu": _asu(0.024)}) == []
    marks = failed_claim_marks("consensus", {"asu": _asu(0.0024)}, where={"consensus.asu_rmse": (1.0, 2.0, "a")})
    assert [m.who for m in marks] == ["consensus.asu_rmse"]
    assert marks[0].kind == FAILED_CLAIM and marks[0].value == pytest.approx(0.0024)
    assert (marks[0].x, marks[0].y, marks[0].panel) == (1.0, 2.0, "a")
    assert "paper 0.024 cm" in marks[0].label and "ours 0.0024 cm" in marks[0].label
    assert failed_claim_marks("consensus", {"not_a_run": _asu(0.0024)}) == []     # claims on other runs: none


def test_one_robot_palette_from_uav_to_nmpc():
    from mamp.nmpc_cbf import figures as cbf
    from mamp.nmpc_lbf import figures as lbf
    from mamp.nmpc_pose import figures as pose
    from mamp.uav import figures as uav

    for i in range(12):
        assert pose._colour(i) == cbf._colour(i) == lbf._colour(i) == robot_colour(i)
    n, t = 3, np.linspace(0, 10, 11)
    arrays = {"t": t, "pos": np.stack([np.column_stack([t, t + i, 0 * t]) for i in range(n)], axis=1),
              "target_pos": np.column_stack([t, 0 * t, 0 * t]), "target_theta": np.zeros(11),
              "failure_uavs": np.array([], int), "failure_positions": np.zeros((0, 3)), "failure_times": np.zeros(0)}
    fig, ax = plt.subplots()
    uav._xy_panel(ax, SimulationResult(arrays, {}))
    colours = {line.get_label(): to_rgba(line.get_color()) for line in ax.get_lines()}
    for i in range(n):
        assert colours[f"UAV {i + 1}"] == to_rgba(robot_colour(i))     # UAV 1 is blue, as R#1 of the NMPC studies
    assert to_rgba(uav.CENTRE_COLOUR) not in {to_rgba(robot_colour(i)) for i in range(4)}
    plt.close(fig)


def _campaign(counts: dict[str, tuple[int, int]], values: dict[str, list[float]]):
    """A made-up campaign: per variant (successes, runs) and the plotted values of its completed runs."""
    runner = Runner(run=lambda p, s: {}, success="reached", rates=("reached", "collided"), values=("gap_m",),
                    check=lambda p: None, units={"gap_m": "m"}, plotted=("gap_m",))
    rows, summary = [], []
    for variant, (hits, n) in counts.items():
        gaps = values[variant] + [np.nan] * (n - len(values[variant]))
        rows += [{"variant": variant, "seed": k, "status": "ok", "reached": k < hits, "collided": k >= hits,
                  "gap_m": gaps[k]} for k in range(n)]
        collided = n - hits
        summary.append({"variant": variant, "runs": n, "errors": 0, "timeouts": 0,
                        "reached_count": hits, "reached_rate": hits / n, "reached_ci_low": 0.0, "reached_ci_high": 1.0,
                        "collided_count": collided, "collided_rate": collided / n, "collided_ci_low": 0.0,
                        "collided_ci_high": 1.0})
    return pd.DataFrame(rows), pd.DataFrame(summary), runner


def test_a_campaign_figure_states_its_rule_and_result_and_shows_empty_bars_and_short_ecdfs():
    runs, summary, runner = _campaign({"a": (3, 3), "b": (0, 4)}, {"a": [0.1, 0.2, 0.3], "b": [0.5]})
    fig, data = campaign_figure(runs, summary, runner, ["a", "b"], "Made-up runs: reached the goal untouched")
    title = fig._suptitle.get_text()
    assert "success = reached the goal untouched (reached)" in title and "a 3/3" in title and "b 0/4" in title
    notes = read_marks(data)
    assert notes["mark"].tolist() == [NOTE, NOTE] and notes["mark_value"].tolist() == [3.0, 0.0]
    rates = plotted_rows(data).query("panel == 'rates'")
    empty = rates[rates["y"] == 0]
    assert set(zip(empty["variant"], empty["quantity"])) == {("a", "collided"), ("b", "reached")}
    assert empty["value_printed"].all() and not rates.loc[rates["y"] > 0, "value_printed"].any()
    printed = [t.get_text() for t in fig.axes[0].texts]
    assert sorted(printed) == ["0/3", "0/4"]
    steps = {line.get_label().split(" ")[0]: line for line in fig.axes[1].get_lines()}
    assert steps["b"].get_marker() == "o" and steps["a"].get_marker() in ("None", None, "")   # 1 point: marked
    assert not inside_canvas(fig)
    plt.close(fig)


def test_the_two_simulated_position_figures_draw_each_run_alike():
    from mamp.quaternion import figures as quaternion
    from mamp.repro.config import scenario_params

    params = scenario_params(load_config(), "quaternion", "fig_3_16_sim")
    run = get_study("quaternion").kinds[params["kind"]](params)
    check_same_series_styles(quaternion.fig_3_16_sim({"fig_3_16_sim": run})[0],
                             quaternion.fig_3_17_sim({"fig_3_16_sim": run})[0])


def check_same_series_styles(paths_fig, rho_fig) -> None:
    """Each panel's scenario lines have the same colour and dashes in Fig. 3.16_sim and Fig. 3.17_sim."""
    def styles(fig):
        return [{line.get_label(): (to_rgba(line.get_color()), line.get_linestyle()) for line in ax.get_lines()
                 if line.get_label().startswith("scenario")} for ax in fig.axes]

    left, right = styles(paths_fig), styles(rho_fig)
    assert len(left) == len(right) == 2 and all(len(panel) == 2 for panel in left)
    assert left == right
    for fig in (paths_fig, rho_fig):
        assert legend_gaps(fig) == [] and hidden_lines(fig) == []
        assert all(ax.get_legend() is None for ax in fig.axes) and fig.legends    # one legend, under the panels
        plt.close(fig)


# --------------------------------------------------------------------------- the saved results

def saved_results(study: str, scenarios) -> dict[str, SimulationResult]:
    folders = {s: paths.scenario_dir(study, s) for s in scenarios}
    if not all((f / "metrics.json").is_file() for f in folders.values()):
        pytest.fail(f"the pipeline ran but left no saved {study} results for " + ", ".join(scenarios))
    return {s: load_result(f, trajectory=False) for s, f in folders.items()}


def drawn(study: str, name: str):
    spec = get_study(study).figure(name)
    return spec, *spec.draw(saved_results(study, spec.scenarios))


def expected_failed_claims(study: str, scenarios) -> set[str]:
    """The claims of the study whose metric reads only these runs and that fail on the saved metrics."""
    shown = set(scenarios)
    claims = [c for c in load_claims() if c.study == study and c.metric and c.kind != "not-computational"
              and {s for s, _ in expression_references(c.metric)} <= shown]
    table = claims_table(claims, results_lookup())
    return set(table.loc[table["status"] == "failed", "id"])


@pytest.mark.pipeline
@pytest.mark.parametrize(("study", "name"), FIGURES)
def test_saved_figures_mark_every_failed_claim_on_their_runs(pipeline, study, name):
    spec, fig, data = drawn(study, name)
    expected = expected_failed_claims(study, spec.scenarios)
    for frame in (data, pd.read_csv(paths.figure_file(name, "csv"))):    # as drawn, and as saved beside the image
        marks = read_marks(frame)
        assert set(marks.loc[marks["mark"] == FAILED_CLAIM, "who"]) == expected, name
    listed = " ".join(t for legend in fig.legends for t in (x.get_text() for x in legend.get_texts()))
    assert all(claim in listed for claim in expected)                        # and named in the image
    assert inside_canvas(fig) == []
    plt.close(fig)


@pytest.mark.pipeline
@pytest.mark.parametrize("name", SHOWN)
def test_saved_figures_give_the_paper_value_beside_each_reproduced_number(pipeline, name):
    study = next(s for s, names in CHANGED.items() if name in names)
    _, fig, data = drawn(study, name)
    titles = " ".join(ax.get_title() for ax in fig.axes)
    saved = read_marks(pd.read_csv(paths.figure_file(name, "csv")))
    for claim_id in SHOWN[name]:
        paper = registry_paper(claim_id)
        assert f"paper {paper:g}" in titles, (name, claim_id)
        row = saved[(saved["mark"] == PAPER_VALUE) & (saved["who"] == claim_id)]
        assert row["mark_value"].tolist() == [pytest.approx(paper)]
    plt.close(fig)


@pytest.mark.pipeline
@pytest.mark.study("octopus")
def test_saved_fig_2_15_letters_its_panels_once_each(pipeline):
    _, fig, data = drawn("octopus", "fig_2_15")
    tags = [ax.get_title().split(" ")[0] for ax in fig.axes if ax.get_title()]
    assert tags == ["(a1)", "(b)", "(a2)", "(c)"] and len(set(tags)) == len(tags)
    assert set(plotted_rows(data)["panel"]) == {"a1", "a2", "b", "c"}
    plt.close(fig)


@pytest.mark.pipeline
@pytest.mark.study("consensus")
def test_saved_fig_2_8_shows_how_link_5_changes_and_marks_the_claim(pipeline):
    _, fig, data = drawn("consensus", "fig_2_8")
    run = saved_results("consensus", ("regulation_fast",))["regulation_fast"]
    lengths = run.arrays["lengths"][:, -1]
    rows = plotted_rows(data).query("panel == 'b' and link == 5")
    change = 100 * (lengths / lengths[0] - 1)
    assert rows["change_percent"].min() == pytest.approx(change.min())          # link 5's extreme is plotted
    elongates = change.max() > 1e-4                                           # more than 1e-6 of its length
    if run.metrics["largest_elongation_link"] == 0:                            # the metric: no link elongates
        assert not elongates and rows["change_percent"].max() <= 1e-4         # and the panel shows link 5 never longer
    bx = fig.axes[1]
    assert outside_limits(bx, plotted_rows(data).query("panel == 'b'")["t_s"],
                          plotted_rows(data).query("panel == 'b'")["change_percent"]) == 0
    words = " ".join(t.get_text() for t in bx.texts)
    assert ("contracts" in words) == (not elongates) and f"{change.min():+.0f} %" in words
    marks = read_marks(data)
    claim = marks[(marks["mark"] == FAILED_CLAIM) & (marks["who"] == "consensus.fifth_link_large_elongation")]
    if run.metrics["largest_elongation_link"] != 5:                          # the failed claim, where link 5 is shortest
        k = int(np.argmin(lengths))
        assert claim[["mark_x", "mark_y"]].iloc[0].tolist() == pytest.approx([run.arrays["t"][k], change[k]])
        assert claim["panel"].tolist() == ["b"]
    assert legend_gaps(fig) == []
    plt.close(fig)


@pytest.mark.pipeline
@pytest.mark.study("quaternion")
def test_saved_figs_3_16_and_3_17_sim_draw_each_run_alike(pipeline):
    check_same_series_styles(drawn("quaternion", "fig_3_16_sim")[1], drawn("quaternion", "fig_3_17_sim")[1])


@pytest.mark.pipeline
@pytest.mark.parametrize("name", COUNTERPARTS)
def test_saved_uav_figures_say_what_they_are_and_colour_each_uav_as_its_robot(pipeline, name):
    _, fig, data = drawn("uav", name)
    assert any(COUNTERPARTS[name] in text for text in figure_texts(fig))
    for ax in fig.axes:
        for line in ax.get_lines():                  # "UAV 2", "UAV 1 x", "UAV 1 altitude z": the UAV's own colour
            if (match := re.fullmatch(r"UAV (\d+)( x| y| altitude z)?", line.get_label())):
                assert to_rgba(line.get_color()) == to_rgba(robot_colour(int(match.group(1)) - 1)), line.get_label()
    assert legend_gaps(fig) == [] and hidden_lines(fig) == [] and inside_canvas(fig) == []
    plt.close(fig)


def _overlaps_axes(fig, legend) -> bool:
    renderer = fig.canvas.get_renderer()
    box = legend.get_window_extent(renderer)
    return any(box.overlaps(ax.get_window_extent(renderer)) for ax in fig.axes)


LEGENDS_MOVED = [("octopus", "fig_2_timing"), ("consensus", "fig_2_9"), ("uav", "fig_3_59"), ("uav", "fig_3_60"),
                 ("uav", "fig_3_58_sim"), ("quaternion", "fig_3_16_sim"), ("quaternion", "fig_3_15"),
                 ("quaternion", "fig_3_18_sim")]   # their legends covered data before


@pytest.mark.pipeline
@pytest.mark.parametrize(("study", "name"), LEGENDS_MOVED)
def test_saved_legends_keep_off_the_data(pipeline, study, name):
    _, fig, _ = drawn(study, name)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    for legend in fig.legends:
        assert not _overlaps_axes(fig, legend), name
    for ax in fig.axes:                          # an axes legend (3.58) sits outside its own axes
        if ax.get_legend() is not None:
            assert not ax.get_legend().get_window_extent(renderer).overlaps(ax.get_window_extent(renderer)), name
    plt.close(fig)


@pytest.mark.pipeline
@pytest.mark.study("uav")
def test_saved_fig_3_61_labels_neither_overprint_nor_sit_on_a_path(pipeline):
    _, fig, _ = drawn("uav", "fig_3_61_sim")
    ax = fig.axes[0]
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    boxes = [Text.get_window_extent(t, renderer) for t in ax.texts if t.get_text()]
    assert len(boxes) >= 3
    for a, b in itertools.combinations(boxes, 2):
        assert not a.overlaps(b)
    run = saved_results("uav", ("exp_one_uav",))["exp_one_uav"]
    paths_xy = np.vstack([run.arrays["target_pos"][:, :2], run.arrays["pos"][:, 0, :2]])
    pixels = ax.transData.transform(paths_xy)
    for box in boxes:
        inside = (box.x0 < pixels[:, 0]) & (pixels[:, 0] < box.x1) & (box.y0 < pixels[:, 1]) & (pixels[:, 1] < box.y1)
        assert not inside.any(), box
    plt.close(fig)


@pytest.mark.pipeline
@pytest.mark.parametrize(("name", "scenario", "duration"), [("fig_3_8_sim", "circle", 25.0),
                                                            ("fig_3_10_sim", "bowtie", 10.0)])
def test_saved_fig_3_8_and_3_10_sim_draw_the_experiments_durations(pipeline, name, scenario, duration):
    from mamp.omni import figures as omni

    _, fig, data = drawn("omni", name)
    rows = plotted_rows(data)
    assert rows["t_s"].min() == 0.0 and rows["t_s"].max() == pytest.approx(duration, abs=0.01)
    start, end = omni.shown_cycle(duration)
    assert end - start == pytest.approx(omni.PERIOD_S, abs=0.01) and end <= duration + 1e-9
    cycle = rows[rows["in_cycle"].astype(bool)]
    assert cycle["t_s"].min() == pytest.approx(start, abs=0.01) and cycle["t_s"].max() == pytest.approx(end, abs=0.01)
    run = saved_results("omni", (scenario,))[scenario]
    panels = dict(zip(omni.EXPERIMENT_CONTROLLERS, fig.axes))
    for controller, part in rows.groupby("controller"):
        assert part["x_m"].to_numpy() == pytest.approx(run.arrays[f"{controller}_x"][: len(part), 0])
        assert outside_limits(panels[controller], part["x_m"], part["y_m"]) == 0
        assert outside_limits(panels[controller], part["x_ref_m"], part["y_ref_m"]) == 0
        assert int(part["snapshot"].astype(bool).sum()) == omni.SNAPSHOTS_PER_CYCLE
    assert any("simulated counterpart" in t for t in figure_texts(fig))
    assert legend_gaps(fig) == [] and hidden_lines(fig) == []
    plt.close(fig)


@pytest.mark.pipeline
@pytest.mark.parametrize("name", ["quaternion_obstacles", "uav_failures"])
def test_saved_campaign_figures_state_the_rule_the_result_and_the_empty_bars(pipeline, name):
    campaign = campaign_from_config(load_config(), name)
    runner = get_runner(campaign.study, campaign.runner)
    summary = pd.read_csv(paths.table_file(f"campaigns/{name}", "csv"))
    saved = pd.read_csv(paths.figure_file(f"campaigns/{name}", "csv"))
    notes = read_marks(saved).set_index("who")
    for _, row in summary.iterrows():                       # the suptitle's k/n, as saved beside the image
        assert notes.loc[row["variant"], "mark_value"] == row[f"{runner.success}_count"]
        assert f"{row['variant']}: {runner.success} {row[f'{runner.success}_count']}/{row['runs']}" == \
            notes.loc[row["variant"], "mark_label"]
    rates = plotted_rows(saved).query("panel == 'rates'")
    assert (rates["value_printed"].astype(bool) == (rates["y"] == 0)).all()
    runs = pd.read_csv(paths.table_file(f"campaigns/{name}_runs", "csv"))
    fig, _ = campaign_figure(runs, summary, runner, list(campaign.variants), campaign.title)
    title = fig._suptitle.get_text()
    assert "success = " in title and all(f"{v} {int(c)}/{int(n)}" in title for v, c, n in
                                         zip(summary["variant"], summary[f"{runner.success}_count"], summary["runs"]))
    assert sum(t.get_text().startswith("0/") for t in fig.axes[0].texts) == int((rates["y"] == 0).sum())
    assert inside_canvas(fig) == []
    plt.close(fig)
