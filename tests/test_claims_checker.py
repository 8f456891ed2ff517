"""The claim checker itself: bands, statuses, expressions, malformed claims."""

import math

import pytest

from mamp.repro.claims import Band, claim_from_entry, evaluate, load_claims, parse_band, status_counts, claims_table
from mamp.repro.errors import ClaimError, ResultsError

BASE = {"id": "x.y", "study": "x", "where": "Eq. 1", "statement": "s", "paper": 1.0, "unit": "m", "note": ""}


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


def test_abs_and_rel_bands_are_around_the_paper_value():
    assert parse_band({"abs": 0.1}, 1.0, "c") == Band(0.9, 1.1)
    assert parse_band({"rel": 0.5}, -2.0, "c") == Band(-3.0, -1.0)
    assert parse_band({"min": 0.0}, "text", "c") == Band(0.0, None)


def test_band_membership_rejects_nan_none_and_booleans():
    band = Band(0.0, 1.0)
    assert band.contains(0.5) and band.contains(1.0)
    assert not band.contains(1.0001)
    assert not band.contains(math.nan)
    assert not band.contains(None)
    assert not band.contains(True)
    assert Band(equals=True).contains(True) and not Band(equals=True).contains(1)


@pytest.mark.parametrize(("value", "kind", "status"), [
    (1.05, "quantitative", "reproduced"),
    (1.2, "quantitative", "failed"),
    (1.05, "qualitative", "qualitative"),
    (0.5, "qualitative", "failed"),
])
def test_statuses(value, kind, status):
    row = evaluate(claim(kind=kind), lookup_from({"run": {"value": value}}))
    assert row["status"] == status
    assert row["band"] == "[0.9, 1.1]"


def test_missing_metric_fails_with_a_reason():
    row = evaluate(claim(), lookup_from({}))
    assert row["status"] == "failed" and "missing" in row["note"]
    row = evaluate(claim(), lookup_from({"run": {}}))
    assert row["status"] == "failed"


def test_expression_of_two_metrics():
    c = claim(metric="{a:t} / {b:t}", band={"min": 1.0})
    assert evaluate(c, lookup_from({"a": {"t": 20.0}, "b": {"t": 1.0}}))["reproduced"] == 20.0
    assert evaluate(c, lookup_from({"a": {"t": 0.5}, "b": {"t": 1.0}}))["status"] == "failed"
    assert c.references() == [("a", "t"), ("b", "t")]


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
])
def test_malformed_claims_are_rejected(change, pattern):
    with pytest.raises(ClaimError, match=pattern):
        claim(**change)


def test_scorecard_counts_by_study_and_status():
    table = claims_table([claim(), claim(id="x.z", kind="qualitative")], lookup_from({"run": {"value": 1.0}}))
    counts = status_counts(table)
    assert counts.loc["x", "reproduced"] == 1 and counts.loc["x", "qualitative"] == 1
    assert counts.loc["all"].sum() == 2


def test_shipped_claims_parse_and_every_computational_claim_has_a_band_reason():
    claims = load_claims()
    assert claims
    for c in claims:
        if c.kind != "not-computational":
            assert c.band is not None and len(c.band_reason) > 20, c.id


def test_known_failures_stay_failed_and_are_separated():
    from mamp.repro.claims import stale_known_failures, unexplained_failures

    known = claim(id="x.k", known_failure={"reason": "the paper's law cannot avoid obstacles", "evidence": "t.py::test_x"})
    plain = claim(id="x.p")
    table = claims_table([known, plain], lookup_from({"run": {"value": 5.0}}))
    assert list(table["status"]) == ["failed", "failed"]
    assert list(unexplained_failures(table)["id"]) == ["x.p"]
    assert "failed (explained)" in status_counts(table).columns
    passing = claims_table([known], lookup_from({"run": {"value": 1.0}}))
    assert list(stale_known_failures(passing)["id"]) == ["x.k"]


def test_known_failure_needs_reason_and_evidence():
    with pytest.raises(ClaimError, match="known_failure"):
        claim(known_failure={"reason": "because"})


def test_machine_dependent_failures_are_reported_not_gating():
    """A measured time outside its band keeps status failed and its own scorecard column, but does not stop
    the check; a known failure on a measured time is not strict (a faster machine may pass it)."""
    from mamp.repro.claims import machine_dependent_failures, stale_known_failures, unexplained_failures

    timed = claim(id="x.t", machine_dependent=True)
    timed_known = claim(id="x.tk", machine_dependent=True,
                        known_failure={"reason": "needs 30 iterations per step", "evidence": "t.py::test_x"})
    plain = claim(id="x.p")
    table = claims_table([timed, timed_known, plain], lookup_from({"run": {"value": 5.0}}))
    assert list(table["status"]) == ["failed"] * 3
    assert list(unexplained_failures(table)["id"]) == ["x.p"]
    assert list(machine_dependent_failures(table)["id"]) == ["x.t", "x.tk"]
    counts = status_counts(table)
    assert counts.loc["all", "failed (machine-dependent)"] == 2 and counts.loc["all", "failed"] == 1
    passing = claims_table([timed_known], lookup_from({"run": {"value": 1.0}}))
    assert passing["status"].iloc[0] == "reproduced" and stale_known_failures(passing).empty


def test_machine_dependent_must_be_a_boolean():
    with pytest.raises(ClaimError, match="machine_dependent"):
        claim(machine_dependent="yes")
