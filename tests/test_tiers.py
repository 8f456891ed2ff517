"""Tiers: `snakemake all --config tier=quick` (make test) builds a subset of the studies, every campaign, the
claims and the report; the claims of the studies it leaves out are not-in-tier (not judged, not gating)."""

import subprocess
import sys

import pandas as pd
import pytest
from test_claims_checker import BASE, claim, lookup_from

from mamp.cli import main
from mamp.repro.claims import (
    NOT_IN_TIER,
    claim_from_entry,
    claims_table,
    evaluate,
    gating_problems,
    load_claims,
    not_in_tier,
    reads_study_runs,
    status_counts,
)
from mamp.repro.config import load_config
from mamp.studies import STUDY_MODULES, tier_studies

CONFIG = load_config()
QUICK = ("quick", ("y",))   # a tier that builds study y, not study x (the checker tests' claims are of study x)


def test_tier_all_is_every_study_in_the_dissertation_s_order():
    assert tier_studies(CONFIG, "all") == tuple(STUDY_MODULES)
    assert tier_studies({**CONFIG, "tier": "all"}) == tuple(STUDY_MODULES)


def test_tier_quick_is_its_config_list_in_the_dissertation_s_order():
    quick = tier_studies(CONFIG, "quick")
    assert set(quick) == set(CONFIG["tiers"]["quick"]) and quick == tuple(s for s in STUDY_MODULES if s in quick)
    assert tier_studies({**CONFIG, "tier": "quick"}) == quick


def test_an_unknown_tier_or_study_is_a_clear_error():
    with pytest.raises(KeyError, match=r"unknown tier 'fast'; known: \['all', 'quick'\]"):
        tier_studies(CONFIG, "fast")
    with pytest.raises(KeyError, match=r"tier 'mine' names unknown studies \['nmpc'\]"):
        tier_studies({"tiers": {"mine": ["consensus", "nmpc"]}}, "mine")


def test_a_claim_outside_the_tier_is_not_judged_and_does_not_gate():
    failing = claim(paper=1.0)                                       # reads run:value of study x; 5 is outside
    row = evaluate(failing, lookup_from({"run": {"value": 5.0}}), tier=QUICK)
    assert row["status"] == NOT_IN_TIER and row["reproduced"] == ""
    assert row["not_applicable"] == "not in tier quick (snakemake all builds every study)"
    table = pd.DataFrame([row])
    assert gating_problems(table) == [] and len(not_in_tier(table)) == 1
    assert status_counts(table).loc["x", NOT_IN_TIER] == 1
    # without a tier, or in a tier that builds x, the same claim is judged (and fails, and gates)
    assert evaluate(failing, lookup_from({"run": {"value": 5.0}}))["status"] == "failed"
    assert evaluate(failing, lookup_from({"run": {"value": 5.0}}), tier=("mine", ("x",)))["status"] == "failed"


def test_a_claim_on_a_campaign_aggregate_is_judged_in_every_tier():
    on_campaign = claim(metric="campaign.fields:learned.reached_rate")
    assert not reads_study_runs(on_campaign)
    row = evaluate(on_campaign, lookup_from({"campaign.fields": {"learned.reached_rate": 1.0}}), tier=QUICK)
    assert row["status"] == "reproduced"
    mixed = claim(metric="{campaign.fields:learned.reached_rate} - {run:value}")
    assert reads_study_runs(mixed)
    assert evaluate(mixed, lookup_from({}), tier=QUICK)["status"] == NOT_IN_TIER


def test_not_computational_claims_keep_their_status_in_any_tier():
    experiment = claim_from_entry({**BASE, "kind": "not-computational"})
    assert evaluate(experiment, lookup_from({}), tier=QUICK)["status"] == "not-computational"


def test_the_registry_in_tier_quick_leaves_out_exactly_the_claims_on_runs_of_the_other_studies():
    claims = load_claims()
    quick = tier_studies(CONFIG, "quick")
    table = claims_table(claims, lambda study, scenario, key: 0.0, tier=("quick", quick))
    expected = {c.id for c in claims if c.study not in quick and c.kind != "not-computational" and reads_study_runs(c)}
    assert set(not_in_tier(table)["id"]) == expected and expected
    assert not set(table.loc[table["study"].isin(quick), "status"]) & {NOT_IN_TIER}


def test_check_lists_the_claims_not_in_the_tier_and_passes(tmp_path, capsys):
    rows = [evaluate(claim(id="x.a"), lookup_from({}), tier=QUICK),
            evaluate(claim(id="y.b", study="y"), lookup_from({"run": {"value": 1.0}}), tier=QUICK)]
    pd.DataFrame(rows).to_csv(tmp_path / "claims.csv", index=False)
    assert main(["check", "--table", str(tmp_path / "claims.csv")]) == 0
    out = capsys.readouterr().out
    assert "not judged (not-in-tier, not gating): 1 claims of the studies x: not in tier quick" in out


def test_the_quick_tier_s_dry_run_has_every_campaign_and_no_run_of_the_studies_it_leaves_out(root):
    dry = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--forceall", "all", "--config", "tier=quick"],
                         cwd=root, capture_output=True, text=True)
    out = dry.stdout + dry.stderr
    assert dry.returncode == 0, out[-3000:]
    left_out = [s for s in STUDY_MODULES if s not in tier_studies(CONFIG, "quick")]
    assert left_out and not any(f"Simulating {s}/" in out for s in left_out)
    for study in tier_studies(CONFIG, "quick"):
        assert f"Simulating {study}/" in out
    for name in CONFIG["campaigns"]:
        assert f"Aggregating campaign {name}" in out
    assert "Checking every claim against its band" in out and "Rendering paper/report.html" in out


def test_make_test_builds_and_tests_one_tier_and_ci_runs_the_readmes_test_command(root):
    """`make test`'s pipeline and its tests name the same tier (else the tests' fixture would build every study
    beside the test workers), and CI runs the README's test command, `make test` (`make test-all` is past CI's
    limit since session 10; .ci/run and the README say so)."""
    makefile = (root / "Makefile").read_text()
    recipe = makefile.split("\ntest: ")[1].split("\n\n")[0]
    tier = recipe.split("--config tier=")[1].split()[0]
    assert tier in CONFIG["tiers"] and f"MAMP_TIER={tier} " in recipe
    assert "--config tier" not in makefile.split("\ntest-all: ")[1].split("\n\n")[0]
    ci = [line.strip() for line in (root / ".ci" / "run").read_text().splitlines() if line.startswith("make")]
    assert ci == ["make test"]
    readme = (root / "README.md").read_text()
    assert "make test " in readme and "make test-all " in readme
    assert "`.ci/run` (CI) runs `make test`" in readme
