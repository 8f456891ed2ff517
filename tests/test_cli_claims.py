"""`mamp claims` on a results root: claims on runs made with other parameters than the registered
scenario (by the parameter hash of provenance.json), or on scenarios not run, are not-applicable."""

import json

import pandas as pd
import pytest

from mamp.cli import main
from mamp.repro.claims import (
    NOT_APPLICABLE,
    claim_from_entry,
    claims_table,
    evaluate,
    gating_problems,
    kind_counts,
    load_claims,
    status_counts,
)
from mamp.repro.config import load_config, params_hash, scenario_params
from mamp.repro.provenance import applicability_reason, params_difference, run_applicability

BASE = {"study": "x", "where": "Eq. 1", "statement": "s", "paper": 1.0, "unit": "m", "note": "",
        "kind": "quantitative", "band": {"abs": 0.5}, "band_reason": "r"}
CONFIG = {"x": {"scenarios": {"a": {"kind": "k", "gain": 1.0, "integrator": {"rtol": 1e-9}}, "b": {"kind": "k"}}}}


def write_run(root, scenario, params, value=1.0, provenance=True):
    folder = root / "x" / scenario
    folder.mkdir(parents=True)
    (folder / "metrics.json").write_text(json.dumps({"value": value}))
    if provenance:
        (folder / "provenance.json").write_text(json.dumps({"params": params, "params_hash": params_hash(params)}))


def lookup(root):
    return lambda study, scenario, key: json.loads((root / study / scenario / "metrics.json").read_text())[key]


def test_a_run_applies_only_with_the_registered_parameter_hash(tmp_path):
    registered = CONFIG["x"]["scenarios"]["a"]
    write_run(tmp_path, "a", registered)
    applies = run_applicability(tmp_path, CONFIG)
    assert applies("x", "a") == ""
    changed = {**registered, "integrator": {"rtol": 1e-6}}
    reason = applicability_reason(tmp_path / "x" / "a", changed)
    assert "x/a was run with other parameters than the registered scenario" in reason
    assert "integrator.rtol = 1e-09 (registered 1e-06)" in reason
    assert applies("x", "b").startswith("not run: ")
    assert applies("x", "zz") == "x/zz is not a scenario of the registered config"


def test_a_run_without_provenance_does_not_apply(tmp_path):
    write_run(tmp_path, "a", {}, provenance=False)
    assert "has no provenance.json: the parameters of the run are unknown" in run_applicability(tmp_path, CONFIG)("x", "a")


def test_params_difference_lists_dotted_keys():
    assert params_difference({"a": 1, "n": {"b": 2}}, {"a": 1, "n": {"b": 3}, "c": 0}) == \
        "c = '<absent>' (registered 0), n.b = 2 (registered 3)"


@pytest.mark.parametrize("value", [1.0, 5.0])  # inside and outside the band: neither is judged
def test_claims_on_a_changed_run_are_not_applicable_never_reproduced_or_failed(tmp_path, value):
    write_run(tmp_path, "a", {**CONFIG["x"]["scenarios"]["a"], "gain": 2.0}, value=value)
    claim = claim_from_entry({**BASE, "id": "x.a", "metric": "a:value"})
    row = evaluate(claim, lookup(tmp_path), run_applicability(tmp_path, CONFIG))
    assert row["status"] == NOT_APPLICABLE and row["reproduced"] == ""
    assert "gain = 2.0 (registered 1.0)" in row["not_applicable"] and row["error"] == ""


def test_the_same_claim_is_judged_on_the_registered_run(tmp_path):
    write_run(tmp_path, "a", CONFIG["x"]["scenarios"]["a"], value=5.0)
    claim = claim_from_entry({**BASE, "id": "x.a", "metric": "a:value"})
    row = evaluate(claim, lookup(tmp_path), run_applicability(tmp_path, CONFIG))
    assert row["status"] == "failed" and row["not_applicable"] == ""


def test_an_expression_needs_every_run_it_reads_and_alternatives_are_withheld(tmp_path):
    write_run(tmp_path, "a", CONFIG["x"]["scenarios"]["a"], value=1.0)
    applies = run_applicability(tmp_path, CONFIG)
    ratio = claim_from_entry({**BASE, "id": "x.r", "metric": "{a:value} / {b:value}"})
    row = evaluate(ratio, lookup(tmp_path), applies)
    assert row["status"] == NOT_APPLICABLE and row["not_applicable"].startswith("not run: ")
    alt = claim_from_entry({**BASE, "id": "x.alt", "metric": "a:value", "alternatives": {"other": "b:value"}})
    row = evaluate(alt, lookup(tmp_path), applies)
    assert row["status"] == "reproduced" and row["alternatives"].startswith("not shown: not run: ")


def test_not_applicable_is_counted_apart_and_stops_the_check(tmp_path):
    write_run(tmp_path, "a", CONFIG["x"]["scenarios"]["a"], value=1.0)
    claims = [claim_from_entry({**BASE, "id": f"x.{s}", "metric": f"{s}:value"}) for s in ("a", "b")]
    claims.append(claim_from_entry({**BASE, "id": "x.t", "kind": "target", "metric": "b:value"}))
    table = claims_table(claims, lookup(tmp_path), run_applicability(tmp_path, CONFIG))
    counts = status_counts(table)
    assert counts.loc["x", "reproduced"] == 1 and counts.loc["x", NOT_APPLICABLE] == 1
    assert counts.loc["x", "failed"] == 0
    assert kind_counts(table, "target").loc["x", NOT_APPLICABLE] == 1
    problems = gating_problems(table)
    assert len(problems) == 2 and all(p.startswith("NOT APPLICABLE: x.") for p in problems)
    assert NOT_APPLICABLE not in status_counts(table[table["id"] == "x.a"]).columns  # shown only when present


def test_every_registered_scenario_hashes_alike_on_the_workflow_route():
    """The simulate rule passes json.dumps(config entry) from Snakemake's own loading of the config;
    the run records its hash, which must be the registered one (else every claim would be not-applicable)."""
    from snakemake.common.configfile import load_configfile

    from mamp.repro import paths

    ours, snakemakes = load_config(), load_configfile(str(paths.config_file()))
    for study, section in ours.items():
        if study in ("tier", "tiers", "campaign", "campaigns", "sensitivity_set", "sensitivity"):  # not studies: the
            # tiers, the campaigns' size and definitions, the numeric personalities
            continue
        for scenario in section["scenarios"]:
            registered = scenario_params(ours, study, scenario)
            via_rule = json.loads(json.dumps(snakemakes[study]["scenarios"][scenario], sort_keys=True))
            assert params_hash(via_rule) == params_hash(registered), f"{study}/{scenario}"


@pytest.fixture(scope="module")
def two_roots(tmp_path_factory):
    """regulation_fast run as registered in one results root, with K = 5e-1 in another."""
    registered, changed = tmp_path_factory.mktemp("registered"), tmp_path_factory.mktemp("changed")
    assert main(["run", "consensus", "regulation_fast", "--outdir", str(registered)]) == 0
    assert main(["run", "consensus", "regulation_fast", "--set", "gain=5e-1", "--outdir", str(changed)]) == 0
    return registered, changed


def _reads_only_regulation_fast(row):
    from mamp.repro.claims import expression_references

    return row["study"] == "consensus" and {s for s, _ in expression_references(row["metric"])} == {"regulation_fast"}


def test_claims_cli_judges_the_registered_run_and_not_the_changed_one(two_roots, capsys):
    registered, changed = two_roots
    for root in (registered, changed):
        assert main(["claims", "--results", str(root)]) == 0
        assert str(root / "tables" / "claims.csv") in capsys.readouterr().out   # beside the results
    judged = pd.read_csv(registered / "tables" / "claims.csv", keep_default_na=False)
    other = pd.read_csv(changed / "tables" / "claims.csv", keep_default_na=False)
    on_fast = judged.apply(_reads_only_regulation_fast, axis=1)
    assert on_fast.sum() >= 5 and len(judged) == len(load_claims())
    assert not (judged.loc[on_fast, "status"] == NOT_APPLICABLE).any()
    assert (other.loc[on_fast, "status"] == NOT_APPLICABLE).all()
    assert other.loc[on_fast, "not_applicable"].str.contains("gain = 0.5 \\(registered 0.764\\)").all()
    # scenarios not run are not applicable (never failed, never an error); experiments stay not-computational
    computational = other["kind"] != "not-computational"
    assert set(other.loc[computational, "status"]) == {NOT_APPLICABLE}
    assert other.loc[computational & ~on_fast, "not_applicable"].str.startswith("not run: ").all()
    assert main(["check", "--table", str(changed / "tables" / "claims.csv")]) == 1
    assert "NOT APPLICABLE: consensus." in capsys.readouterr().err


def test_the_report_shows_not_applicable_claims(tmp_path):
    from mamp.repro.report import kind_counts_html, scorecard_html

    claims = [claim_from_entry({**BASE, "id": "x.b", "metric": "b:value"}),
              claim_from_entry({**BASE, "id": "x.t", "kind": "target", "metric": "b:value"})]
    table = claims_table(claims, lookup(tmp_path), run_applicability(tmp_path, CONFIG))
    assert "<th>not-applicable</th>" in scorecard_html(table) and "not-applicable" in kind_counts_html(table, "target")


def test_the_report_and_the_check_count_failures_by_cause(tmp_path, capsys):
    """The scorecard has a column per cause; the errata list only the dissertation's failures as [not-Re]
    findings and the others as this project's open work; `mamp check` prints the count per cause."""
    from mamp.repro.report import findings_html, scorecard_html

    def known(cause, **field):
        return {"cause": cause, "reason": "r", "evidence": "t.py::test_x", "expected": {"min": 4, "max": 6}, **field}

    entries = [{**BASE, "id": "x.d", "metric": "a:value", "known_failure": known("dissertation", route="closed_form")},
               {**BASE, "id": "x.o", "metric": "a:value", "known_failure": known("reproduction", choice="start",
                                                                                  no_repair="none yet")},
               {**BASE, "id": "x.u", "metric": "a:value", "known_failure": known("undecided", settle="the author's code")},
               {**BASE, "id": "x.p", "metric": "b:value"}]
    table = claims_table([claim_from_entry(e) for e in entries],
                         lambda study, scenario, key: {"a": 5.0, "b": 1.0}[scenario])
    counts = status_counts(table)
    assert [counts.loc["x", f"failed ({c})"] for c in ("dissertation", "reproduction", "undecided")] == [1, 1, 1]
    assert "<th>failed (dissertation)</th>" in scorecard_html(table)
    findings = findings_html(table)
    head, _, rest = findings.partition("Open work of this project")
    assert "x.d" in head and "x.o" not in head and "x.u" not in head
    assert "x.o" in rest and "x.u" in rest and "would settle it: the author" in rest
    csv = tmp_path / "claims.csv"
    table.to_csv(csv, index=False)
    assert main(["check", "--table", str(csv)]) == 0
    assert "failures by cause: 1 dissertation, 1 reproduction, 1 undecided" in capsys.readouterr().out
