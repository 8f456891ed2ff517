"""The pipeline end to end: claims on fresh results, figure targets, outputs and the report.

The ``pipeline`` fixture runs ``snakemake all`` first (outputs already up to date are
kept; anything stale or missing is rebuilt).
"""

import re
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from mamp.repro import paths
from mamp.repro.claims import CAMPAIGN_PREFIX, evaluate, load_claims, results_lookup
from mamp.repro.config import load_config
from mamp.studies import STUDY_MODULES, all_studies

CLAIMS = load_claims()
FIGURES = [spec.name for study in all_studies() for spec in study.figures]
TABLES = [spec.name for study in all_studies() for spec in study.tables]


@pytest.mark.pipeline
@pytest.mark.parametrize("claim", CLAIMS, ids=[c.id for c in CLAIMS])
def test_claim_holds_on_fresh_results(pipeline, claim):
    """Every claim holds, except known failures, which must keep failing inside their expected range (strict
    expected failure); a missing or non-finite metric is an error for every claim."""
    row = evaluate(claim, results_lookup(pipeline / "results"))
    assert row["status"] != "error", f"{claim.id}: {row['error']}"
    if claim.machine_dependent:   # a measured time: benchmarked, never timed in tests, so it is reported, not asserted
        if row["status"] == "failed":
            pytest.xfail(f"machine-dependent {claim.id}: measured {row['reproduced']} outside {row['band']}")
        return
    if claim.known_failure:
        assert row["status"] == "failed", f"{claim.id} is marked as a known failure but now passes: remove the mark"
        assert row["explained"], (f"{claim.id}: fails with {row['reproduced']}, outside the expected "
                                  f"{row['expected'] or '(none given)'}: not the failure its reason explains")
    else:
        assert row["status"] != "failed", f"{claim.id}: reproduced {row['reproduced']} outside {row['band']} ({row['note']})"


@pytest.mark.parametrize("claim", [c for c in CLAIMS if c.known_failure], ids=[c.id for c in CLAIMS if c.known_failure])
def test_known_failures_name_an_existing_test(root, claim):
    """The evidence of a known failure is a test that exists (and so runs in this suite)."""
    path, _, name = claim.evidence.partition("::")
    assert (root / path).is_file(), claim.evidence
    assert f"def {name}(" in (root / path).read_text(), claim.evidence


@pytest.mark.pipeline
def test_snakemake_check_passes(pipeline, repo_snakemake):
    completed = repo_snakemake("--cores", "1", "check")
    assert completed.returncode == 0, completed.stdout[-2000:] + completed.stderr[-2000:]


@pytest.mark.pipeline
@pytest.mark.parametrize("name", FIGURES)
def test_every_figure_exists_with_its_data(pipeline, name):
    for suffix in ("pdf", "png"):
        assert paths.figure_file(name, suffix, pipeline).stat().st_size > 1000
    assert len(pd.read_csv(paths.figure_file(name, "csv", pipeline))) > 0


@pytest.mark.pipeline
@pytest.mark.parametrize("name", TABLES)
def test_every_table_exists(pipeline, name):
    assert len(pd.read_csv(paths.table_file(name, "csv", pipeline))) > 0
    assert paths.table_file(name, "md", pipeline).read_text().count("|") > 4


@pytest.mark.pipeline
def test_claims_table_has_the_design_columns(pipeline):
    table = pd.read_csv(paths.table_file("claims", "csv", pipeline), keep_default_na=False)
    for column in ("id", "study", "where", "statement", "paper", "reproduced", "unit", "band", "status", "note"):
        assert column in table.columns
    assert sorted(table["id"]) == sorted(c.id for c in CLAIMS)


@pytest.mark.pipeline
def test_figure_data_are_the_saved_results(pipeline):
    """Fig. 2.6 plots exactly the tip errors the simulations saved."""
    data = pd.read_csv(paths.figure_file("fig_2_6", "csv", pipeline))
    with np.load(paths.scenario_dir("consensus", "regulation_fast", pipeline) / "data.npz") as saved:
        fast = data[data["gain"] == 0.764]
        np.testing.assert_allclose(fast["error_cm"].to_numpy(), saved["tip_error"] * 100, rtol=1e-7)


@pytest.mark.pipeline
@pytest.mark.parametrize("scenario", ["regulation_slow", "regulation_fast"])
def test_tip_error_recomputed_from_the_trajectory_csv(pipeline, scenario):
    """Anyone can recompute the error from trajectory.csv alone (t, agent, x, y, theta)."""
    folder = paths.scenario_dir("consensus", scenario, pipeline)
    trajectory = pd.read_csv(folder / "trajectory.csv")
    config = load_config()["consensus"]["scenarios"][scenario]
    tip = trajectory[trajectory["agent"] == f"segment_{config['n_segments']}"].sort_values("t")
    error = np.hypot(tip["x"] - config["target_m"][0], tip["y"] - config["target_m"][1]).to_numpy()
    t = tip["t"].to_numpy()
    before = error > config["gamma_m"]
    predicted = error[0] * np.exp(-config["gain"] * t)
    assert np.max(np.abs(error - predicted)[before] / predicted[before]) < 1e-6


@pytest.mark.pipeline
def test_asu_tip_path_stays_near_the_points_recomputed_from_the_csv(pipeline):
    folder = paths.scenario_dir("consensus", "asu", pipeline)
    trajectory = pd.read_csv(folder / "trajectory.csv")
    tip = trajectory[trajectory["agent"] == "segment_15"][["x", "y"]].to_numpy()
    with np.load(folder / "data.npz") as saved:
        points = saved["points"]
    nearest = np.min(np.linalg.norm(points[None, :, :] - tip[-50:, None, :], axis=2), axis=1)
    assert nearest[-1] <= 1e-4 * (1 + 1e-6)  # the run ends inside the last gamma-ball


@pytest.mark.pipeline
def test_report_has_scorecard_figures_claims_and_errata(pipeline, built_studies):
    html = (pipeline / "paper" / "report.html").read_text()
    assert "<title>mamp: results report" in html     # not nbconvert's "Notebook"
    for needle in ("Scorecard", "Errata", "consensus.lambda2", "reading chosen", "[not-Re] findings",
                   "Open work of this project", "failed (dissertation)"):
        assert needle in html
    drawn = [spec.name for study in all_studies() if study.id in built_studies for spec in study.figures]
    assert html.count("data:image/png;base64") >= len(drawn)
    assert "Traceback" not in html


def test_every_figure_and_table_has_a_named_target(root):
    rules = subprocess.run([sys.executable, "-m", "snakemake", "--list-rules"], cwd=root, capture_output=True,
                           text=True, check=True).stdout.split()
    benchmarks = [spec.name for study in all_studies() for spec in study.benchmarks]
    for name in FIGURES + TABLES + benchmarks + [study.id for study in all_studies()] + ["all", "check", "report", "claims"]:
        assert name in rules, f"no rule named {name}"


def test_every_rule_file_is_shared_or_a_study_s(root):
    """The Snakefile includes workflow/rules/<id>.smk only for a registered study id: a misnamed file would be
    silently left out, so every other file there is one of the shared ones."""
    shared = {"common.smk", "targets.smk", "campaigns.smk", "claims.smk", "sensitivity.smk"}
    for path in (root / "workflow" / "rules").glob("*.smk"):
        assert path.name in shared or path.stem in STUDY_MODULES, f"{path.name} is neither shared nor a study's"


def test_dry_run_of_one_figure_shows_only_its_jobs(root):
    completed = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--forceall", "fig_2_4"], cwd=root,
                               capture_output=True, text=True, check=True)
    stats = dict(re.findall(r"^(\w+)\s+(\d+)$", completed.stdout, flags=re.MULTILINE))
    assert stats == {"simulate": "1", "figure": "1", "fig_2_4": "1", "total": "3"}, completed.stdout[-1500:]


def test_every_claim_names_a_configured_scenario():
    config = load_config()
    for claim in CLAIMS:
        for scenario, _ in claim.references():
            if scenario.startswith(CAMPAIGN_PREFIX):  # a campaign's aggregate: a campaign of the claim's study
                campaign = config["campaigns"].get(scenario[len(CAMPAIGN_PREFIX):], {})
                assert campaign.get("study") == claim.study, f"{claim.id} reads unknown campaign {scenario}"
                continue
            assert scenario in config[claim.study]["scenarios"], f"{claim.id} reads unknown scenario {scenario}"


def test_every_scenario_feeds_a_figure_table_or_claim():
    config = load_config()
    for study in all_studies():
        used = {s for spec in study.figures + study.tables for s in spec.scenarios}
        used |= {s for c in CLAIMS if c.study == study.id for s, _ in c.references()}
        assert set(config[study.id]["scenarios"]) <= used


def test_every_figure_has_a_caption_and_a_chapter_name():
    for study in all_studies():
        for spec in study.figures:
            assert re.fullmatch(r"fig_\d+_\w+", spec.name) and len(spec.caption) > 30
