"""The claims registry as a whole: kinds that say what a claim is, pinned known failures, no sums that hide
a bad term, and every number the dissertation states listed in paper/stated/ and checked by a claim."""

import math
import re

import pytest

from mamp.repro import paths
from mamp.repro.claims import REFERENCE, is_number, load_claims
from mamp.repro.config import load_yaml

CLAIMS = load_claims()
BY_ID = {c.id: c for c in CLAIMS}
# Sections whose stated numbers must all be registered (issue 16); the studies of Secs 3.4-3.5 add theirs.
STATED_STUDIES = ("consensus", "octopus", "omni", "quaternion", "nmpc_pose", "nmpc_cbf", "uav")
NOT_THE_DISSERTATION = re.compile(r"not reported|beyond|issue target|script", re.IGNORECASE)


def stated_file(study):
    return paths.paper_dir() / "stated" / f"{study}.yaml"


def stated_entries(study):
    return load_yaml(stated_file(study)) or []


@pytest.mark.parametrize("claim", [c for c in CLAIMS if c.known_failure], ids=lambda c: c.id)
def test_every_known_failure_pins_the_range_of_its_metric(claim):
    assert claim.expected is not None, f"{claim.id}: known_failure needs expected: {{min, max}} from its reason"


@pytest.mark.parametrize("claim", [c for c in CLAIMS if c.metric], ids=lambda c: c.id)
def test_no_claim_sums_the_same_quantity_over_scenarios(claim):
    """A sum of per-scenario errors or counts lets one bad term hide behind another: use max() or one claim each."""
    terms = [part for part in re.split(r"\+", claim.metric) if REFERENCE.search(part)]
    keys = [REFERENCE.search(term)[2] for term in terms]
    assert len(keys) == len(set(keys)), f"{claim.id} sums {keys}"


@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.id)
def test_project_targets_are_not_counted_as_dissertation_claims(claim):
    """A row whose source is 'not reported', 'beyond the dissertation', an issue's target or an author's script
    is a project target, not a value or statement of the dissertation."""
    if NOT_THE_DISSERTATION.search(f"{claim.where} | {claim.paper}"):
        assert claim.kind == "target", f"{claim.id} ({claim.where}; paper {claim.paper!r}) is kind {claim.kind}"


def _matches(paper, value) -> bool:
    if is_number(paper) and is_number(value):
        return math.isclose(paper, value, rel_tol=1e-9, abs_tol=1e-12)
    return f"{value}" in f"{paper}"


@pytest.mark.parametrize("study", STATED_STUDIES)
def test_every_stated_number_has_a_claim_that_checks_it(study):
    entries = stated_entries(study)
    assert entries, f"{stated_file(study)} lists no stated numbers"
    for entry in entries:
        assert {"where", "quote", "value", "unit", "claims"} <= set(entry), entry
        assert entry["claims"], f"{study}: {entry['where']} {entry['value']} has no claim"
        unknown = [i for i in entry["claims"] if i not in BY_ID]
        assert not unknown, f"{study}: {entry['where']} names unknown claims {unknown}"
        assert any(_matches(BY_ID[i].paper, entry["value"]) for i in entry["claims"]), (
            f"{study}: no claim among {entry['claims']} has paper value {entry['value']} ({entry['quote']!r})")


@pytest.mark.parametrize("study", STATED_STUDIES)
def test_every_quantitative_claim_with_a_number_is_in_the_stated_list(study):
    listed = {i for entry in stated_entries(study) for i in entry.get("claims", [])}
    missing = [c.id for c in CLAIMS if c.study == study and c.kind == "quantitative" and is_number(c.paper)
               and c.id not in listed]
    assert not missing, f"{study}: quantitative claims with a number but no entry in paper/stated: {missing}"
