"""The claims registry as a whole: kinds that say what a claim is, pinned known failures, no sums that hide
a bad term, and every number the dissertation states listed in paper/stated/ and checked by a claim."""

import ast
import math
import re

import pytest

from mamp.repro import paths
from mamp.repro.claims import REFERENCE, ROUTES, is_number, load_claims
from mamp.repro.config import load_yaml

CLAIMS = load_claims()
BY_ID = {c.id: c for c in CLAIMS}
# Sections whose stated numbers must all be registered (issue 16); the studies of Secs 3.4-3.5 add theirs.
STATED_STUDIES = ("consensus", "octopus", "omni", "quaternion", "nmpc_pose", "nmpc_cbf", "nmpc_lbf", "uav")
NOT_THE_DISSERTATION = re.compile(r"not reported|beyond|issue target|script", re.IGNORECASE)


def stated_file(study):
    return paths.paper_dir() / "stated" / f"{study}.yaml"


def stated_entries(study):
    return load_yaml(stated_file(study)) or []


@pytest.mark.parametrize("claim", [c for c in CLAIMS if c.known_failure], ids=lambda c: c.id)
def test_every_known_failure_pins_the_range_of_its_metric(claim):
    assert claim.expected is not None, f"{claim.id}: known_failure needs expected: {{min, max}} from its reason"


# Studies whose failures issue 26 reviewed: a failure that is ours has its repair beside it.
REPAIRED_STUDIES = ("consensus", "octopus", "omni")


def evidence_function(evidence: str) -> ast.FunctionDef:
    """The test function ``tests/<file>.py::<name>`` names, parsed (not run)."""
    path, _, name = evidence.partition("::")
    tree = ast.parse((paths.project_root() / path).read_text())
    found = [n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef) and n.name == name]
    assert len(found) == 1, f"{evidence}: no single test function {name}"
    return found[0]


def evidence_routes(function: ast.FunctionDef) -> list[str]:
    """The routes of the ``@pytest.mark.evidence(route)`` marks of a test function."""
    routes = []
    for decorator in function.decorator_list:
        if (isinstance(decorator, ast.Call) and ast.unparse(decorator.func) == "pytest.mark.evidence"
                and decorator.args and isinstance(decorator.args[0], ast.Constant)):
            routes.append(decorator.args[0].value)
    return routes


@pytest.mark.parametrize("claim", [c for c in CLAIMS if c.cause == "dissertation"], ids=lambda c: c.id)
def test_a_dissertation_failure_has_evidence_independent_of_the_failing_run(claim):
    """A [not-Re] finding's evidence test takes its own route (marked with it) and never reads the saved runs."""
    function = evidence_function(claim.evidence)
    arguments = [a.arg for a in function.args.args]
    assert "pipeline" not in arguments, f"{claim.id}: {claim.evidence} re-reads the saved runs (pipeline fixture)"
    assert claim.route in ROUTES and evidence_routes(function) == [claim.route], (
        f"{claim.id}: {claim.evidence} must carry @pytest.mark.evidence({claim.route!r}), has {evidence_routes(function)}")


@pytest.mark.parametrize("claim", [c for c in CLAIMS if c.cause == "reproduction"], ids=lambda c: c.id)
def test_a_failure_of_ours_names_its_repair(claim):
    """A failure whose cause is ours has a repair beside it, or says why none exists yet (not in the reviewed studies)."""
    assert claim.repaired_by or claim.no_repair, f"{claim.id}: cause reproduction needs a reading row, repaired_by or no_repair"
    if claim.study in REPAIRED_STUDIES:
        assert claim.repaired_by, f"{claim.id}: in {claim.study} a failure of ours has its repair claim beside it"


@pytest.mark.parametrize("claim", [c for c in CLAIMS if c.known_failure], ids=lambda c: c.id)
def test_every_known_failure_says_whose_it_is(claim):
    assert claim.cause and claim.cause_detail(), f"{claim.id}: known_failure needs a cause and its field"
    assert "Placeholder" not in claim.settle, f"{claim.id}: its cause is still a placeholder"


@pytest.mark.parametrize("claim", [c for c in CLAIMS if c.reading_of], ids=lambda c: c.id)
def test_a_reading_row_keeps_its_claims_statement_and_band(claim):
    parent = BY_ID[claim.reading_of]
    assert (claim.band, claim.statement, claim.kind, claim.paper) == (parent.band, parent.statement, parent.kind, parent.paper)
    assert claim.id in parent.repaired_by and claim.id.startswith(parent.id + "@")


@pytest.mark.parametrize("claim", [c for c in CLAIMS if c.metric], ids=lambda c: c.id)
def test_no_claim_sums_the_same_quantity_over_scenarios(claim):
    """A sum of per-scenario errors or counts lets one bad term hide behind another: use max() or one claim each."""
    terms = [part for part in re.split(r"\+", claim.metric) if REFERENCE.search(part)]
    keys = [REFERENCE.search(term)[2] for term in terms]
    assert len(keys) == len(set(keys)), f"{claim.id} sums {keys}"


@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.id)
def test_project_targets_are_not_counted_as_dissertation_claims(claim):
    """A row whose source is 'not reported', 'beyond the dissertation', an issue's target or an author's script
    is a project target (or an identity of our implementation), not a value or statement of the dissertation."""
    if NOT_THE_DISSERTATION.search(f"{claim.where} | {claim.paper}"):
        assert claim.kind in ("target", "identity"), f"{claim.id} ({claim.where}; paper {claim.paper!r}) is kind {claim.kind}"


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
               and c.id not in listed and not c.reading_of]   # a reading row checks its claim's stated number
    assert not missing, f"{study}: quantitative claims with a number but no entry in paper/stated: {missing}"


# ---------------------------------------------------------------- measured times are measured alone
MEASURED = [c for c in CLAIMS if c.machine_dependent]


@pytest.mark.parametrize("claim", MEASURED, ids=lambda c: c.id)
def test_every_measured_time_comes_from_a_job_that_has_the_machine_to_itself(claim):
    """A machine-dependent claim (a measured time) reads runs whose jobs claim every core: a scenario through
    the workflow's simulation threads, a campaign through a timed runner (its batches claim every core)."""
    from mamp.repro.campaign import campaign_from_config, campaign_threads
    from mamp.repro.claims import CAMPAIGN_PREFIX, machine_dependent_scenarios
    from mamp.repro.config import load_config
    from mamp.studies import scenario_threads

    config, timed = load_config(), machine_dependent_scenarios(CLAIMS)
    for scenario, _ in claim.references():
        if scenario.startswith(CAMPAIGN_PREFIX):
            campaign = campaign_from_config(config, scenario[len(CAMPAIGN_PREFIX):])
            assert campaign_threads(campaign, 8) == 8, f"{claim.id}: campaign {campaign.name}'s runner is not timed"
        else:
            params = config[claim.study]["scenarios"][scenario]
            assert scenario_threads(claim.study, params, 8, read_as_time=(claim.study, scenario) in timed) == 8


def test_measured_scenarios_are_the_runs_machine_dependent_claims_read():
    from mamp.repro.claims import machine_dependent_scenarios

    found = machine_dependent_scenarios(CLAIMS)
    assert ("nmpc_pose", "sc1_ts005") in found          # a CPU-time ratio of Sec. 3.3.5 (a 'pose' run)
    assert ("octopus", "timing") in found
    assert not any(scenario.startswith("campaign.") for _, scenario in found)
    assert not any(study == "consensus" for study, _ in found)  # no claim of Sec. 2.1 is a measured time
    rules = (paths.project_root() / "workflow" / "rules" / "common.smk").read_text()
    assert "read_as_time=(wildcards.study, wildcards.scenario) in TIMED_BY_CLAIMS" in rules


def test_campaign_runners_that_record_solve_times_are_timed():
    """A runner whose records hold solve time / Ts measures time: its batches must claim the machine."""
    from mamp.repro.campaign import get_runner
    from mamp.repro.config import load_config

    for name, entry in load_config()["campaigns"].items():
        runner = get_runner(entry["study"], entry["runner"])
        if any("solve" in value for value in runner.values):
            assert runner.timed, f"campaign {name}: runner {entry['runner']} records solve times but is not timed"
