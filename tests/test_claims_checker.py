"""The claim checker itself: bands, kinds, statuses, pinned known failures, expressions, malformed claims."""

import math

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from mamp.repro.claims import (
    Band,
    band_commits,
    cause_counts,
    claim_from_entry,
    claims_table,
    errors,
    evaluate,
    gating_problems,
    kind_counts,
    load_claims,
    machine_dependent_failures,
    parse_band,
    reading_counts,
    stale_known_failures,
    status_counts,
    unexplained_failures,
)
from mamp.repro.errors import ClaimError, ResultsError

BASE = {"id": "x.y", "study": "x", "where": "Eq. 1", "statement": "s", "paper": 1.0, "unit": "m", "note": ""}
KNOWN = {"reason": "the paper's law cannot avoid obstacles", "evidence": "t.py::test_x", "expected": {"min": 4, "max": 6},
         "cause": "dissertation", "route": "closed_form"}


def lookup_from(metrics):
    def lookup(study, scenario, key):
        if scenario not in metrics:
            raise ResultsError(f"no results for {scenario}")
        if key not in metrics[scenario]:
            raise KeyError(key)
        return metrics[scenario][key]
    return lookup


def claim(**fields):
    return claim_from_entry({**BASE, "kind": "quantitative", "metric": "run:value", "band": {"abs": 0.1},
                             "band_reason": "r", **fields})


def status(c, value):
    return evaluate(c, lookup_from({"run": {"value": value}}))["status"]


def test_abs_and_rel_bands_are_around_the_paper_value():
    assert parse_band({"abs": 0.1}, 1.0, "c") == Band(0.9, 1.1)
    assert parse_band({"rel": 0.5}, -2.0, "c") == Band(-3.0, -1.0)
    assert parse_band({"min": 0.0}, "text", "c") == Band(0.0, None)
    assert parse_band({"equals": 0}, "text", "c") == Band(0.0, 0.0)


@pytest.mark.parametrize(("spec", "pattern"), [
    ({"min": None, "max": None}, "neither a min nor a max"),
    ({"min": 2.0, "max": 1.0}, "inverted"),
    ({"min": "0.5"}, "finite number"),
    ({"max": math.inf}, "finite number"),
    ({"abs": -0.1}, ">= 0"),
    ({"equals": "yes"}, "finite number"),
    ({}, "band must be"),
    ([0, 1], "mapping"),
])
def test_empty_inverted_and_non_numeric_bands_are_rejected(spec, pattern):
    with pytest.raises(ClaimError, match=pattern):
        parse_band(spec, 1.0, "c")


@given(st.floats(-1e6, 1e6), st.floats(-1e6, 1e6), st.floats(-1e7, 1e7))
def test_an_interval_band_contains_exactly_the_numbers_between_its_ends(a, b, x):
    low, high = sorted((a, b))
    band = parse_band({"min": low, "max": high}, None, "c")
    assert band.contains(x) == (low <= x <= high)
    if low < high:
        with pytest.raises(ClaimError, match="inverted"):
            parse_band({"min": high, "max": low}, None, "c")


def test_band_membership_compares_numbers_only():
    band = Band(0.0, 1.0)
    assert band.contains(0.5) and band.contains(1.0)
    assert not band.contains(1.0001)
    for value in (math.nan, None, True, "0.5", "inf"):
        assert not band.contains(value), value
    assert Band(equals=True).contains(True) and not Band(equals=True).contains(1)
    assert not Band(None, 2.0).contains("inf") and not Band(None, None).contains("-1")


@pytest.mark.parametrize(("kind", "inside", "outside"), [
    ("quantitative", "reproduced", "failed"),
    ("qualitative", "qualitative", "failed"),
    ("identity", "holds", "failed"),
    ("target", "met", "failed"),
])
def test_each_kind_has_its_passing_status(kind, inside, outside):
    c = claim(kind=kind)
    assert status(c, 1.05) == inside and status(c, 1.2) == outside
    row = evaluate(c, lookup_from({"run": {"value": 1.05}}))
    assert row["band"] == "[0.9, 1.1]" and row["kind"] == kind


@pytest.mark.parametrize("metrics", [{}, {"run": {}}, {"run": {"value": math.nan}}, {"run": {"value": None}},
                                     {"run": {"value": "1.0"}}, {"run": {"value": math.inf}}, {"run": {"value": True}}])
@pytest.mark.parametrize("extra", [{}, {"machine_dependent": True}, {"known_failure": KNOWN}])
def test_missing_nan_or_non_numeric_metric_is_an_error_for_every_claim(metrics, extra):
    """Never an expected failure, never excused as a measured time."""
    table = claims_table([claim(**extra)], lookup_from(metrics))
    assert list(table["status"]) == ["error"] and table["error"].iloc[0]
    assert list(errors(table)["id"]) == ["x.y"]
    assert any(line.startswith("ERROR: x.y") for line in gating_problems(table))


def test_a_boolean_band_needs_a_boolean_metric():
    c = claim(band={"equals": True}, paper="holds")
    assert status(c, True) == "reproduced" and status(c, False) == "failed" and status(c, 1) == "error"


def test_expression_of_two_metrics_and_worst_term_functions():
    c = claim(metric="{a:t} / {b:t}", band={"min": 1.0})
    assert evaluate(c, lookup_from({"a": {"t": 20.0}, "b": {"t": 1.0}}))["reproduced"] == 20.0
    assert evaluate(c, lookup_from({"a": {"t": 0.5}, "b": {"t": 1.0}}))["status"] == "failed"
    assert c.references() == [("a", "t"), ("b", "t")]
    worst = claim(metric="max({a:e}, {b:e}, abs({c:e}))", band={"max": 0.1})
    metrics = {"a": {"e": 0.01}, "b": {"e": 0.02}, "c": {"e": -0.5}}
    assert evaluate(worst, lookup_from(metrics))["reproduced"] == 0.5
    metrics["c"]["e"] = math.nan  # a NaN term must not vanish inside max()
    assert evaluate(worst, lookup_from(metrics))["status"] == "error"


def test_expressions_reject_other_functions():
    c = claim(metric="sorted({a:e})", band={"max": 0.1})
    assert evaluate(c, lookup_from({"a": {"e": 0.0}}))["status"] == "error"


def test_not_computational_claims_have_no_metric():
    entry = {**BASE, "kind": "not-computational"}
    assert evaluate(claim_from_entry(entry), lookup_from({}))["status"] == "not-computational"
    with pytest.raises(ClaimError, match="no metric"):
        claim_from_entry({**entry, "metric": "a:b"})


@pytest.mark.parametrize(("change", "pattern"), [
    ({"kind": "maybe"}, "kind must be one of"),
    ({"band": {"abs": 0.1}, "paper": "text"}, "numeric paper value"),
    ({"band": {"width": 3}}, "band must be"),
    ({"band_reason": ""}, "needs a band_reason"),
    ({"colour": "red"}, "unknown fields"),
    ({"known_failure": {"reason": "because"}}, "known_failure"),
    ({"known_failure": {**KNOWN, "expected": {"min": 0.95, "max": 1.05}}}, "inside the band"),
    ({"known_failure": {**KNOWN, "expected": {"min": 5, "max": 4}}}, "inverted"),
    ({"alternatives": ["run:other"]}, "alternatives"),
    ({"machine_dependent": "yes"}, "machine_dependent"),
    ({"known_failure": {k: v for k, v in KNOWN.items() if k != "cause"}}, "cause must be one of"),
    ({"known_failure": {**KNOWN, "cause": "paper"}}, "cause must be one of"),
    ({"known_failure": {**KNOWN, "route": "a hunch"}}, "needs route: one of"),
    ({"known_failure": {**KNOWN, "cause": "reproduction", "route": ""}}, "needs choice"),
    ({"known_failure": {**KNOWN, "cause": "reproduction", "choice": "start"}}, "takes choice, not \\['route'\\]"),
    ({"known_failure": {**KNOWN, "cause": "undecided", "route": ""}}, "needs settle"),
    ({"known_failure": {**KNOWN, "whose": "ours"}}, "unknown fields \\['whose'\\]"),
    ({"readings": {"Other": {"metric": "b:c", "note": "n"}}}, "lower case"),
    ({"readings": {"other": {"metric": "b:c"}}}, "needs a metric and a note"),
    ({"readings": {"other": {"metric": "b:c", "note": "n", "band": {"max": 9}}}}, "its band is the claim's"),
])
def test_malformed_claims_are_rejected(change, pattern):
    with pytest.raises(ClaimError, match=pattern):
        claim(**change)


def test_scorecard_counts_dissertation_claims_only():
    claims = [claim(), claim(id="x.z", kind="qualitative"), claim(id="x.i", kind="identity"),
              claim(id="x.t", kind="target")]
    table = claims_table(claims, lookup_from({"run": {"value": 1.0}}))
    counts = status_counts(table)
    assert counts.loc["x", "reproduced"] == 1 and counts.loc["x", "qualitative"] == 1
    assert counts.loc["all"].sum() == 2
    assert kind_counts(table, "identity").loc["x", "holds"] == 1
    assert kind_counts(table, "target").loc["all", "met"] == 1


def test_known_failure_is_explained_only_inside_its_expected_range():
    known, plain = claim(id="x.k", known_failure=KNOWN), claim(id="x.p")
    table = claims_table([known, plain], lookup_from({"run": {"value": 5.0}}))
    assert list(table["status"]) == ["failed", "failed"]
    assert list(table["explained"]) == [True, False]
    assert list(unexplained_failures(table)["id"]) == ["x.p"]
    assert status_counts(table).loc["x", "failed (dissertation)"] == 1
    assert cause_counts(table) == {"dissertation": 1, "reproduction": 0, "undecided": 0, "machine-dependent": 0,
                                   "unexplained": 1}
    drifted = claims_table([known], lookup_from({"run": {"value": 9.0}}))
    assert drifted["status"].iloc[0] == "failed" and not drifted["explained"].iloc[0]
    assert list(unexplained_failures(drifted)["id"]) == ["x.k"]
    assert any("outside the expected [4, 6]" in line for line in gating_problems(drifted))
    passing = claims_table([known], lookup_from({"run": {"value": 1.0}}))
    assert list(stale_known_failures(passing)["id"]) == ["x.k"]
    assert any(line.startswith("STALE") for line in gating_problems(passing))


def test_a_known_failure_without_an_expected_range_is_never_explained():
    unpinned = claim(id="x.u", known_failure={k: KNOWN[k] for k in ("reason", "evidence", "cause", "route")})
    table = claims_table([unpinned], lookup_from({"run": {"value": 5.0}}))
    assert list(unexplained_failures(table)["id"]) == ["x.u"]
    assert any("no expected range" in line for line in gating_problems(table))


def test_machine_dependent_failures_are_reported_not_gating():
    """A measured time outside its band keeps status failed and its own scorecard column, but does not stop
    the check; a known failure on a measured time is not strict (a faster machine may pass it)."""
    timed = claim(id="x.t", machine_dependent=True)
    timed_known = claim(id="x.tk", machine_dependent=True, known_failure=KNOWN)
    plain = claim(id="x.p")
    table = claims_table([timed, timed_known, plain], lookup_from({"run": {"value": 5.0}}))
    assert list(table["status"]) == ["failed"] * 3
    assert list(unexplained_failures(table)["id"]) == ["x.p"]
    assert list(machine_dependent_failures(table)["id"]) == ["x.t", "x.tk"]
    counts = status_counts(table)
    assert counts.loc["all", "failed (machine-dependent)"] == 2 and counts.loc["all", "failed"] == 1
    passing = claims_table([timed_known], lookup_from({"run": {"value": 1.0}}))
    assert passing["status"].iloc[0] == "reproduced" and stale_known_failures(passing).empty


def test_alternatives_are_shown_but_never_pass_a_claim():
    c = claim(alternatives={"gradient": "other:value", "literal": "third:value"})
    metrics = {"run": {"value": 2.0}, "other": {"value": 1.0}, "third": {"value": 0.5}}
    row = evaluate(c, lookup_from(metrics))
    assert row["status"] == "failed"
    assert "min 0.5 (literal)" in row["alternatives"] and "nearest the paper: gradient = 1" in row["alternatives"]
    assert c.references() == [("run", "value"), ("other", "value"), ("third", "value")]


def test_shipped_claims_parse_and_every_computational_claim_has_a_band_reason():
    claims = load_claims()
    assert claims
    for c in claims:
        if c.kind != "not-computational":
            assert c.band is not None and len(c.band_reason) > 20, c.id


def test_band_commits_name_a_commit_for_every_band_in_a_git_checkout(root):
    commits = band_commits()
    if not (root / ".git").exists():
        pytest.skip("not a git checkout: band commits cannot be read")
    computational = [c.id for c in load_claims() if c.kind != "not-computational" and not c.reading_of]
    assert set(computational) <= set(commits)   # a reading row's band is its claim's line
    assert all(len(h) == 10 or h == "uncommitted" for h, _ in commits.values())


def test_a_figure_caption_names_the_failed_claims_on_its_runs():
    from mamp.repro.report import failures_line, figure_failures

    claims = [claim(id="x.a", metric="run:value"), claim(id="x.b", metric="max({other:value}, {run:value})"),
              claim(id="x.c", metric="third:value"), claim(id="x.d", metric="run:value", band={"abs": 10.0})]
    metrics = {"run": {"value": 5.0}, "other": {"value": 0.0}, "third": {"value": 5.0}}
    table = claims_table(claims, lookup_from(metrics))
    shown = figure_failures(table, "x", ["run"])
    assert list(shown["id"]) == ["x.a", "x.b"]  # x.c reads another scenario, x.d passes
    line = failures_line(shown)
    assert "x.a</code> (unexplained; reproduced 5 against 1.0)" in line
    assert failures_line(figure_failures(table, "x", ["nothing"])) == ""


def test_repaired_by_links_a_literal_row_to_its_repair_and_must_name_a_claim(tmp_path):
    from mamp.repro.claims import load_claims
    from mamp.repro.errors import ClaimError
    base = ("- id: s.literal\n  study: s\n  where: w\n  statement: st\n  paper: 1\n  unit: u\n  kind: qualitative\n"
            "  note: n\n  metric: a:b\n  band: {max: 1}\n  band_reason: r\n  repaired_by: [{target}]\n"
            "- id: s.repair\n  study: s\n  where: w\n  statement: st\n  paper: n/a\n  unit: u\n  kind: target\n"
            "  note: n\n  metric: a:c\n  band: {max: 1}\n  band_reason: r\n")
    good = tmp_path / "good.yaml"
    good.write_text(base.replace("{target}", "s.repair"))
    assert load_claims(good)[0].repaired_by == ("s.repair",)
    bad = tmp_path / "bad.yaml"
    bad.write_text(base.replace("{target}", "s.nowhere"))
    with pytest.raises(ClaimError, match="repaired_by names no other claim"):
        load_claims(bad)


def test_the_claims_table_keeps_the_repair_links():
    """The report reads repaired_by from the claims table: the column must survive claims_table()."""
    from mamp.repro.claims import COLUMNS, load_claims
    assert "repaired_by" in COLUMNS
    linked = [c for c in load_claims() if c.repaired_by]
    assert linked, "the registry links literal rows to their repairs"


def test_a_reading_row_is_judged_with_its_claims_band_and_counted_apart(tmp_path):
    """``readings`` give judged rows ``<id>@<name>`` with the parent's band; the parent is repaired by them; they
    stop the check when they fail unexplained, and they are not in the dissertation's scorecard."""
    ours = {**{k: v for k, v in KNOWN.items() if k != "route"}, "cause": "reproduction", "choice": "reading"}
    path = tmp_path / "claims.yaml"
    path.write_text(yaml.safe_dump([{**BASE, "id": "x.lit", "kind": "quantitative", "metric": "run:value",
                                     "band": {"abs": 0.1}, "band_reason": "r", "note": "n", "known_failure": ours,
                                     "readings": {"measured": {"metric": "fixed:value", "note": "Eq. 3.10 as written"},
                                                  "bad": {"metric": "broken:value", "note": "n"}}}], sort_keys=False))
    claims = load_claims(path)
    assert [c.id for c in claims] == ["x.lit", "x.lit@measured", "x.lit@bad"]
    parent, fixed, bad = claims
    assert parent.repaired_by == ("x.lit@measured", "x.lit@bad") and parent.cause == "reproduction"
    assert fixed.band == parent.band and fixed.reading_of == "x.lit" and not fixed.known_failure
    table = claims_table(claims, lookup_from({"run": {"value": 5.0}, "fixed": {"value": 1.0}, "broken": {"value": 7.0}}))
    assert list(table["status"]) == ["failed", "reproduced", "failed"]
    assert status_counts(table).loc["all"].sum() == 1 and reading_counts(table).loc["x", "passes"] == 1
    assert list(unexplained_failures(table)["id"]) == ["x.lit@bad"]
    assert "repaired by x.lit@measured" in table["cause_detail"].iloc[0]
