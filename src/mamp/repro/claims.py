"""Claims: every checkable statement of the dissertation, evaluated against saved metrics.

``paper/claims.yaml`` lists the claims. Each computational claim names a metric, either
``<scenario>:<key>`` of its study's ``metrics.json`` or an arithmetic expression of such
references in braces (``{slow:t} / {fast:t}``, ``max({a:e}, {b:e})``), and a band written
before the result was seen. A scenario ``campaign.<name>`` reads the aggregate of the robustness
campaign ``<name>`` of the claim's study (``results/campaigns/<name>/metrics.json``, keys
``<variant>.<column>`` of ``tables/campaigns/<name>.csv``; :mod:`mamp.repro.campaign`).

Kinds, and the status a claim inside its band gets:

- ``quantitative``: a value the dissertation states -> ``reproduced``;
- ``qualitative``: a statement of the dissertation, checked as a predicate that can fail
  (the paper leaves out what would pin a number) -> ``qualitative``;
- ``identity``: a quantity our implementation makes true by construction (a sanity check)
  -> ``holds``; shown in its own table, never counted as a reproduction;
- ``target``: a project target (performance, beyond the dissertation, an author's script)
  -> ``met``; its own table, not the dissertation's scorecard;
- ``not-computational``: a physical experiment with no data; listed, never faked.

Outside its band a claim is ``failed``. A metric that is missing, not a number (or not a
boolean for an ``equals: true/false`` band) or not finite gives ``error``: an error of the
pipeline, never an expected failure, and it stops the check whatever the claim's kind.

A claim is ``not-applicable`` when a run it reads was not made with the registered
parameters (its ``provenance.json`` records another parameter hash than the scenario of
the config file, or there is no run): the band was written for the registered scenario, so
the claim is not judged (never reproduced, never failed) and the check stops on it. The
reason is in the column ``not_applicable``; :func:`mamp.repro.provenance.run_applicability`
tells which runs apply.

A claim is ``not-in-tier`` when it reads runs of a study that the run of the pipeline left out
(``snakemake all --config tier=quick``, :func:`mamp.studies.tier_studies`): it is not judged, never
reproduced or failed, and it does not stop the check, which lists how many there are; the column
``not_applicable`` names the tier. Claims on a campaign aggregate are judged in every tier (every tier
builds the campaigns), and tier ``all`` leaves nothing out.

A claim may carry ``known_failure: {reason, evidence, expected}``: the project has shown
*why* the statement does not hold (``evidence`` names the test that demonstrates the
mechanism) and ``expected`` pins the range the failing metric must lie in, written from
that reason. Its status stays ``failed`` everywhere; the check counts it as explained only
while the metric is inside ``expected`` (outside it, the failure is no longer the one
explained), and a known failure that starts to pass is stale: both stop the check.

A claim with ``machine_dependent: true`` is a measured *time*. Its status is computed and
shown like any other, but performance is measured by benchmarks, never by timed tests, so
its failure is reported without stopping the check, and a known failure on it is not strict.

``alternatives: {reading: metric}`` lists other readings of an ambiguous quantity; their
spread (min, max, the reading nearest the paper value) is shown beside the claim and never
used to pass: the ``metric`` is the one pre-registered primary reading.

Every known failure says whose it is, ``known_failure.cause`` (:data:`CAUSES`):

- ``dissertation``: a [not-Re] finding. ``route`` (:data:`ROUTES`) says how its evidence test is
  independent of the failing run (a closed form, another code path, the author's own code, every
  plausible reading tried); the test carries ``@pytest.mark.evidence(route)`` and never reads the
  saved runs (``tests/test_registry.py`` checks both);
- ``reproduction``: ours. ``choice`` (:data:`CHOICES`) names what we chose, and the claim has a repair
  beside it (``readings`` rows or ``repaired_by``), or ``no_repair`` says why none exists yet;
- ``undecided``: ``settle`` says what would settle it.

``readings: {name: {metric, note[, known_failure]}}`` runs the claim under another documented reading
or method as its own judged row ``<id>@<name>`` (:func:`reading_rows`): same statement, kind and band
(a reading can never change the band), ``reading_of`` the parent. Reading rows gate the check like any
claim but are not counted in the dissertation's scorecard; they repair a parent whose cause is ours,
and they show both sides of a self-contradiction of the text.
"""

from __future__ import annotations

import ast
import math
import numbers
import operator
import re
import subprocess
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass, field, replace
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import pandas as pd

from mamp.repro import paths
from mamp.repro.config import load_yaml
from mamp.repro.errors import ClaimError, ResultsError
from mamp.repro.results import load_metrics

CAUSES = ("dissertation", "reproduction", "undecided")  # whose failure it is (known_failure.cause)
ROUTES = ("closed_form", "other_code_path", "author_code", "every_reading")  # a [not-Re] finding's independent route
CHOICES = ("reading", "parameter", "layout", "start", "run_length", "threshold", "solver")  # what of ours fails
KINDS = ("quantitative", "qualitative", "identity", "target", "not-computational")
DISSERTATION_KINDS = ("quantitative", "qualitative", "not-computational")  # what the scorecard counts
PASSING = {"quantitative": "reproduced", "qualitative": "qualitative", "identity": "holds", "target": "met"}
STATUSES = ("reproduced", "qualitative", "failed", "not-computational")  # the scorecard's statuses
NOT_APPLICABLE = "not-applicable"  # a run it reads was made with other parameters, or is missing
NOT_IN_TIER = "not-in-tier"  # its study's runs are not in the tier this pipeline run built (not judged, not gating)
ALL_STATUSES = (*STATUSES, "holds", "met", "error", NOT_APPLICABLE, NOT_IN_TIER)
COLUMNS = ("id", "study", "kind", "where", "statement", "paper", "reproduced", "unit", "band", "status", "note",
           "metric", "band_reason", "known_failure", "evidence", "expected", "explained", "machine_dependent",
           "alternatives", "error", "not_applicable", "repaired_by", "cause", "cause_detail", "reading_of")
REQUIRED = ("id", "study", "where", "statement", "paper", "unit", "kind", "note")
OPTIONAL = ("metric", "band", "band_reason", "known_failure", "machine_dependent", "alternatives", "repaired_by",
            "readings")
KNOWN_FIELDS = ("reason", "evidence", "expected", "cause", "route", "choice", "no_repair", "settle")
READING_FIELDS = ("metric", "note", "known_failure")
READING_NAME = re.compile(r"^[a-z0-9_]+$")
REFERENCE = re.compile(r"\{([A-Za-z0-9_.\-]+):([A-Za-z0-9_.\-]+)\}")


def is_number(value: Any) -> bool:
    """A real number (Python or numpy), not a boolean and not a string."""
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


@dataclass(frozen=True)
class Band:
    """A closed interval ``[low, high]`` (one end may be open), or a required boolean."""

    low: float | None = None
    high: float | None = None
    equals: bool | None = None

    def contains(self, value: Any) -> bool:
        """Numbers against an interval, booleans against ``equals``; anything else is outside."""
        if self.equals is not None:
            return isinstance(value, bool) and value is self.equals
        if not is_number(value) or math.isnan(value):
            return False
        return (self.low is None or value >= self.low) and (self.high is None or value <= self.high)

    def accepts(self, value: Any) -> bool:
        """Whether ``value`` is of the type this band compares (a finite number, or a boolean)."""
        if self.equals is not None:
            return isinstance(value, bool)
        return is_number(value) and math.isfinite(value)

    def text(self) -> str:
        if self.equals is not None:
            return f"== {str(self.equals).lower()}"
        low = "-inf" if self.low is None else f"{self.low:.6g}"
        high = "inf" if self.high is None else f"{self.high:.6g}"
        return f"[{low}, {high}]"


def _band_number(value: Any, name: str, claim_id: str) -> float:
    if not is_number(value) or not math.isfinite(value):
        raise ClaimError(f"claim {claim_id}: band {name} must be a finite number, got {value!r}")
    return float(value)


def parse_band(spec: Mapping[str, Any], paper: Any, claim_id: str) -> Band:
    """Band from ``{abs: d}`` or ``{rel: r}`` around the paper value, ``{min, max}``, or ``{equals}``.

    Rejected: an empty interval (neither end given), an inverted one (min > max), a
    negative width, and ends that are not finite numbers.
    """
    if not isinstance(spec, Mapping):
        raise ClaimError(f"claim {claim_id}: band must be a mapping, got {spec!r}")
    keys = set(spec)
    if keys == {"equals"}:
        if isinstance(spec["equals"], bool):
            return Band(equals=spec["equals"])
        value = _band_number(spec["equals"], "equals", claim_id)
        return Band(value, value)
    if keys and keys <= {"min", "max"}:
        low = None if spec.get("min") is None else _band_number(spec["min"], "min", claim_id)
        high = None if spec.get("max") is None else _band_number(spec["max"], "max", claim_id)
        if low is None and high is None:
            raise ClaimError(f"claim {claim_id}: band {dict(spec)} has neither a min nor a max (it cannot fail)")
        if low is not None and high is not None and low > high:
            raise ClaimError(f"claim {claim_id}: band {dict(spec)} is inverted (min > max)")
        return Band(low, high)
    if keys in ({"abs"}, {"rel"}):
        if not is_number(paper):
            raise ClaimError(f"claim {claim_id}: an abs/rel band needs a numeric paper value, got {paper!r}")
        (name,) = keys
        width = _band_number(spec[name], name, claim_id)
        if width < 0:
            raise ClaimError(f"claim {claim_id}: band {name} must be >= 0, got {width}")
        width = width if name == "abs" else abs(paper) * width
        return Band(paper - width, paper + width)
    raise ClaimError(f"claim {claim_id}: band must be {{abs}}, {{rel}}, {{min, max}} or {{equals}}, got {dict(spec)}")


@dataclass(frozen=True)
class Claim:
    id: str
    study: str
    where: str
    statement: str
    paper: Any
    unit: str
    kind: str
    note: str
    metric: str | None = None
    band: Band | None = None
    band_reason: str = ""
    known_failure: str = ""   # why the dissertation's statement fails, when the project has shown it
    evidence: str = ""        # the test that demonstrates that mechanism
    expected: Band | None = None  # where the failing metric must lie for the failure to be the one explained
    machine_dependent: bool = False  # a measured time: reported, never gating (performance is benchmarked, never timed in tests)
    alternatives: dict[str, str] = field(default_factory=dict)  # other readings: shown, never used to pass
    repaired_by: tuple[str, ...] = ()  # claims of a documented repair (another reading or method) of this literal row
    cause: str = ""           # whose failure a known failure is (CAUSES)
    route: str = ""           # cause dissertation: how its evidence is independent of the failing run (ROUTES)
    choice: str = ""          # cause reproduction: what we chose (CHOICES)
    no_repair: str = ""       # cause reproduction: why no repair exists yet
    settle: str = ""          # cause undecided: what would settle it
    reading_of: str = ""      # a reading row: the claim it runs under another reading or method

    def cause_detail(self) -> str:
        """The cause's own field in words (route, choice and repair, or what would settle it)."""
        if self.cause == "dissertation":
            return f"route: {self.route.replace('_', ' ')}"
        if self.cause == "reproduction":
            repair = f"repaired by {', '.join(self.repaired_by)}" if self.repaired_by else f"no repair yet: {self.no_repair}"
            return f"our {self.choice.replace('_', ' ')}; {repair}"
        if self.cause == "undecided":
            return f"would settle it: {self.settle}"
        return ""

    def references(self) -> list[tuple[str, str]]:
        """The ``(scenario, key)`` pairs the metric expression and the alternatives read."""
        found: list[tuple[str, str]] = []
        for expression in ([self.metric] if self.metric else []) + list(self.alternatives.values()):
            found += expression_references(expression)
        return found


def reads_study_runs(claim: Claim) -> bool:
    """Whether a claim reads runs of its study's scenarios (not only campaign aggregates, which every tier builds)."""
    return any(not scenario.startswith(CAMPAIGN_PREFIX) for scenario, _ in claim.references())


def expression_references(expression: str) -> list[tuple[str, str]]:
    found = REFERENCE.findall(expression)
    if found:
        return found
    scenario, _, key = expression.partition(":")
    return [(scenario, key)]


@dataclass(frozen=True)
class KnownFailure:
    """A ``known_failure`` entry: why the claim fails, whose failure it is, and where its metric must lie."""

    reason: str = ""
    evidence: str = ""
    expected: Band | None = None
    cause: str = ""
    route: str = ""
    choice: str = ""
    no_repair: str = ""
    settle: str = ""


def _known_failure(entry: Mapping[str, Any], claim_id: str) -> KnownFailure:
    known = entry.get("known_failure") or {}
    if not known:
        return KnownFailure()
    if not isinstance(known, Mapping) or not {"reason", "evidence"} <= set(known) or not known["reason"] \
            or not known["evidence"]:
        raise ClaimError(f"claim {claim_id}: known_failure needs a reason, an evidence (a test) and the expected "
                         f"range of the failing metric, got {known}")
    unknown = sorted(set(known) - set(KNOWN_FIELDS))
    if unknown:
        raise ClaimError(f"claim {claim_id}: known_failure has unknown fields {unknown} (known: {list(KNOWN_FIELDS)})")
    cause = known.get("cause")
    if cause not in CAUSES:
        raise ClaimError(f"claim {claim_id}: known_failure.cause must be one of {CAUSES} (whose failure it is), "
                         f"got {cause!r}")
    wanted = {"dissertation": ("route", ROUTES), "reproduction": ("choice", CHOICES), "undecided": ("settle", None)}
    field_name, allowed = wanted[cause]
    value = known.get(field_name)
    if not value or (allowed is not None and value not in allowed):
        needs = f"one of {allowed}" if allowed else "a sentence"
        raise ClaimError(f"claim {claim_id}: a known failure with cause {cause} needs {field_name}: {needs}, "
                         f"got {value!r}")
    stray = sorted(f for f in ("route", "choice", "no_repair", "settle") if known.get(f) and f != field_name
                   and not (cause == "reproduction" and f == "no_repair"))
    if stray:
        raise ClaimError(f"claim {claim_id}: cause {cause} takes {field_name}, not {stray}")
    expected = None  # unpinned: loads, but is never an explained failure (and a registry test fails)
    if "expected" in known:
        expected = parse_band(known["expected"], entry.get("paper"), f"{claim_id} (known_failure.expected)")
    return KnownFailure(str(known["reason"]), str(known["evidence"]), expected, cause,
                        **{f: str(known.get(f) or "") for f in ("route", "choice", "no_repair", "settle")})


def _inside(expected: Band, band: Band) -> bool:
    """Whether every value ``expected`` admits lies inside ``band`` (then no failure can be expected)."""
    if expected.equals is not None or band.equals is not None:
        return expected.equals is not None and expected.equals is band.equals
    return expected.low is not None and expected.high is not None and band.contains(expected.low) \
        and band.contains(expected.high)


def claim_from_entry(entry: Mapping[str, Any]) -> Claim:
    missing = [key for key in REQUIRED if key not in entry]
    claim_id = entry.get("id", "<no id>")
    if missing:
        raise ClaimError(f"claim {claim_id}: missing fields {missing}")
    unknown = set(entry) - set(REQUIRED) - set(OPTIONAL)
    if unknown:
        raise ClaimError(f"claim {claim_id}: unknown fields {sorted(unknown)}")
    machine = entry.get("machine_dependent", False)
    if not isinstance(machine, bool):
        raise ClaimError(f"claim {claim_id}: machine_dependent must be true or false, got {machine!r}")
    kind = entry["kind"]
    if kind not in KINDS:
        raise ClaimError(f"claim {claim_id}: kind must be one of {KINDS}, got {kind!r}")
    if kind == "not-computational":
        extra = sorted(set(entry) & set(OPTIONAL))
        if extra:
            raise ClaimError(f"claim {claim_id}: a not-computational claim has no metric or band (got {extra})")
        return Claim(**{k: entry[k] for k in REQUIRED})
    for key in ("metric", "band", "band_reason"):
        if not entry.get(key):
            raise ClaimError(f"claim {claim_id}: a {kind} claim needs a {key}")
    alternatives = entry.get("alternatives") or {}
    if not isinstance(alternatives, Mapping) or not all(isinstance(v, str) and v for v in alternatives.values()):
        raise ClaimError(f"claim {claim_id}: alternatives must map reading names to metrics, got {alternatives!r}")
    band = parse_band(entry["band"], entry["paper"], claim_id)
    repaired = entry.get("repaired_by") or []
    if not isinstance(repaired, list) or not all(isinstance(r, str) and r for r in repaired):
        raise ClaimError(f"claim {claim_id}: repaired_by must list claim ids, got {repaired!r}")
    known = _known_failure(entry, claim_id)
    if known.expected is not None and _inside(known.expected, band):
        raise ClaimError(f"claim {claim_id}: known_failure.expected {known.expected.text()} lies inside the band "
                             f"{band.text()}: a failure cannot be there")
    readings = entry.get("readings") or {}
    if not isinstance(readings, Mapping):
        raise ClaimError(f"claim {claim_id}: readings must map reading names to {{metric, note}}, got {readings!r}")
    children = tuple(row.id for row in reading_rows(entry))  # validates each reading
    return Claim(**{k: entry[k] for k in REQUIRED}, metric=entry["metric"], band=band,
                 band_reason=entry["band_reason"], known_failure=known.reason, evidence=known.evidence,
                 expected=known.expected, machine_dependent=machine, alternatives=dict(alternatives),
                 repaired_by=tuple(repaired) + children, cause=known.cause, route=known.route,
                 choice=known.choice, no_repair=known.no_repair, settle=known.settle)


def reading_rows(entry: Mapping[str, Any]) -> list[Claim]:
    """The judged rows ``<id>@<name>`` of an entry's ``readings``: the parent's statement, kind and band.

    A reading names its metric and a note (what the reading or method is, where it is documented), and
    may carry its own ``known_failure``; it can change nothing else, so its band is the parent's.
    """
    readings = entry.get("readings") or {}
    rows = []
    for name, spec in readings.items():
        where = f"claim {entry.get('id')}, reading {name!r}"
        if not isinstance(name, str) or not READING_NAME.match(name):
            raise ClaimError(f"{where}: a reading's name is lower case letters, digits and _")
        if not isinstance(spec, Mapping) or not spec.get("metric") or not spec.get("note"):
            raise ClaimError(f"{where}: a reading needs a metric and a note, got {spec!r}")
        unknown = sorted(set(spec) - set(READING_FIELDS))
        if unknown:
            raise ClaimError(f"{where}: unknown fields {unknown} (a reading takes {list(READING_FIELDS)}; "
                             "its band is the claim's)")
        child = {k: v for k, v in entry.items() if k not in ("readings", "known_failure", "repaired_by",
                                                                "alternatives")}
        child.update(id=f"{entry['id']}@{name}", metric=spec["metric"], note=spec["note"])
        if spec.get("known_failure"):
            child["known_failure"] = spec["known_failure"]
        rows.append(replace(claim_from_entry(child), reading_of=str(entry["id"])))
    return rows


def load_claims(path: Path | None = None) -> list[Claim]:
    entries = load_yaml(path or paths.claims_file()) or []
    claims = [claim for entry in entries for claim in (claim_from_entry(entry), *reading_rows(entry))]
    ids = [claim.id for claim in claims]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise ClaimError(f"duplicate claim ids: {duplicates}")
    known = set(ids)
    for claim in claims:
        missing = [r for r in claim.repaired_by if r not in known or r == claim.id]
        if missing:
            raise ClaimError(f"claim {claim.id}: repaired_by names no other claim: {missing}")
    return claims


_OPERATORS: dict[type, Callable[..., float]] = {
    ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
    ast.USub: operator.neg, ast.UAdd: operator.pos,
}
_FUNCTIONS: dict[str, Callable[..., float]] = {"max": max, "min": min, "abs": abs}


def _arithmetic(node: ast.AST, names: Mapping[str, Any]) -> Any:
    if isinstance(node, ast.Expression):
        return _arithmetic(node.body, names)
    if isinstance(node, ast.Constant) and is_number(node.value):
        return node.value
    if isinstance(node, ast.Name) and node.id in names:
        return names[node.id]
    if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
        return _OPERATORS[type(node.op)](_arithmetic(node.left, names), _arithmetic(node.right, names))
    if isinstance(node, ast.UnaryOp) and type(node.op) in _OPERATORS:
        return _OPERATORS[type(node.op)](_arithmetic(node.operand, names))
    if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in _FUNCTIONS
            and node.args and not node.keywords and (node.func.id != "abs" or len(node.args) == 1)):
        args = [_arithmetic(a, names) for a in node.args]
        if any(isinstance(a, float) and math.isnan(a) for a in args):
            return math.nan  # max/min would otherwise drop a NaN term depending on its position
        return _FUNCTIONS[node.func.id](*args)
    raise ClaimError(f"unsupported element in a metric expression: {ast.dump(node)}")


MetricLookup = Callable[[str, str, str], Any]
Applicability = Callable[[str, str], str]  # (study, scenario) -> "" when its run applies, else why not
Tier = tuple[str, Collection[str]]  # a tier's name and the studies it builds (mamp.studies.tier_studies)


def expression_value(expression: str, study: str, lookup: MetricLookup, claim_id: str) -> Any:
    """The value of one metric expression; raises ResultsError/KeyError when a metric is missing."""
    if not REFERENCE.search(expression):
        scenario, key = expression_references(expression)[0]
        return lookup(study, scenario, key)
    names = {}
    for k, (scenario, key) in enumerate(REFERENCE.findall(expression)):
        value = lookup(study, scenario, key)
        if not is_number(value):
            raise ClaimError(f"claim {claim_id}: {scenario}:{key} = {value!r} cannot enter arithmetic")
        names[f"_m{k}"] = value
        expression = expression.replace(f"{{{scenario}:{key}}}", f"_m{k}", 1)
    return _arithmetic(ast.parse(expression, mode="eval"), names)


def metric_value(claim: Claim, lookup: MetricLookup) -> Any:
    """The claim's reproduced value (its primary reading)."""
    assert claim.metric is not None
    return expression_value(claim.metric, claim.study, lookup, claim.id)


CAMPAIGN_PREFIX = "campaign."   # scenario ``campaign.<name>``: the aggregate of campaign <name> (mamp.repro.campaign)


def metrics_folder(results_root: Path, study: str, scenario: str) -> Path:
    """Where a reference's ``metrics.json`` is: ``<results>/<study>/<scenario>/``, or for a scenario
    ``campaign.<name>`` the campaign's aggregate, ``<results>/campaigns/<name>/``."""
    if scenario.startswith(CAMPAIGN_PREFIX):
        return results_root / "campaigns" / scenario[len(CAMPAIGN_PREFIX):]
    return results_root / study / scenario


def machine_dependent_scenarios(claims: Sequence[Claim]) -> frozenset[tuple[str, str]]:
    """The ``(study, scenario)`` runs a machine-dependent claim (a measured time) reads.

    The workflow runs each with the machine to itself, as the scenarios of a study's ``timed_kinds``.
    Campaign aggregates (``campaign.<name>``) are left out: their batches claim the machine when their
    runner is ``timed`` (:func:`mamp.repro.campaign.campaign_threads`).
    """
    return frozenset((claim.study, scenario) for claim in claims if claim.machine_dependent
                     for scenario, _ in claim.references() if not scenario.startswith(CAMPAIGN_PREFIX))


def results_lookup(results_root: Path | None = None) -> MetricLookup:
    """Read metrics from ``<results>/<study>/<scenario>/metrics.json`` (cached per scenario)."""
    cache: dict[tuple[str, str], dict[str, Any]] = {}
    base = results_root or paths.results_dir()

    def lookup(study: str, scenario: str, key: str) -> Any:
        if (study, scenario) not in cache:
            cache[(study, scenario)] = load_metrics(metrics_folder(base, study, scenario))
        metrics = cache[(study, scenario)]
        if key not in metrics:
            raise KeyError(f"{metrics_folder(Path(), study, scenario)}/metrics.json has no {key!r}")
        return metrics[key]

    return lookup


def alternatives_text(claim: Claim, lookup: MetricLookup) -> str:
    """The spread of the other readings: min, max and the reading nearest the paper value."""
    if not claim.alternatives:
        return ""
    values: dict[str, float] = {}
    for name, expression in claim.alternatives.items():
        try:
            value = expression_value(expression, claim.study, lookup, claim.id)
        except (ResultsError, KeyError, ClaimError, ZeroDivisionError, TypeError):
            return f"{len(claim.alternatives)} readings; {name} is missing"
        if not is_number(value) or not math.isfinite(value):
            return f"{len(claim.alternatives)} readings; {name} = {value!r} is not a finite number"
        values[name] = float(value)
    low, high = min(values, key=values.get), max(values, key=values.get)
    text = (f"{len(values)} other readings: min {values[low]:.4g} ({low}), max {values[high]:.4g} ({high})")
    if is_number(claim.paper):
        near = min(values, key=lambda name: abs(values[name] - claim.paper))
        text += f"; nearest the paper: {near} = {values[near]:.4g}"
    return text


def _not_applicable(study: str, expressions: list[str], applies: Applicability | None) -> str:
    """Why the runs these metric expressions read do not apply ("" when they all do)."""
    if applies is None:
        return ""
    scenarios = dict.fromkeys(scenario for e in expressions for scenario, _ in expression_references(e))
    return "; ".join(reason for scenario in scenarios if (reason := applies(study, scenario)))


def evaluate(claim: Claim, lookup: MetricLookup, applies: Applicability | None = None,
             tier: Tier | None = None) -> dict[str, Any]:
    """One row of the claims table; with ``applies``, a claim on a run that does not apply is not judged; with
    ``tier`` (its name and the studies it built), neither is a claim on runs of a study the tier left out."""
    row = {
        "id": claim.id, "study": claim.study, "kind": claim.kind, "where": claim.where,
        "statement": claim.statement, "paper": claim.paper, "unit": claim.unit, "note": claim.note,
        "metric": claim.metric or "", "band": claim.band.text() if claim.band else "",
        "band_reason": claim.band_reason, "known_failure": claim.known_failure, "evidence": claim.evidence,
        "expected": claim.expected.text() if claim.expected else "", "explained": False,
        "machine_dependent": claim.machine_dependent, "alternatives": "", "error": "", "not_applicable": "",
        "repaired_by": ", ".join(claim.repaired_by), "cause": claim.cause, "cause_detail": claim.cause_detail(),
        "reading_of": claim.reading_of,
    }
    if claim.kind == "not-computational":
        return {**row, "reproduced": "", "status": "not-computational"}
    assert claim.band is not None
    assert claim.metric is not None
    if tier is not None and claim.study not in tier[1] and reads_study_runs(claim):
        return {**row, "reproduced": "", "status": NOT_IN_TIER,
                "not_applicable": f"not in tier {tier[0]} (snakemake all builds every study)"}
    reason = _not_applicable(claim.study, [claim.metric], applies)
    if reason:
        return {**row, "reproduced": "", "status": NOT_APPLICABLE, "not_applicable": reason}
    other = _not_applicable(claim.study, list(claim.alternatives.values()), applies)
    row["alternatives"] = f"not shown: {other}" if other else alternatives_text(claim, lookup)
    try:
        value = metric_value(claim, lookup)
    except (ResultsError, KeyError, ClaimError, ZeroDivisionError, TypeError) as error:
        return {**row, "reproduced": "", "status": "error", "error": f"metric missing: {error}"}
    if not claim.band.accepts(value):
        wanted = "a boolean" if claim.band.equals is not None else "a finite number"
        return {**row, "reproduced": value, "status": "error", "error": f"metric is {value!r}, not {wanted}"}
    status = PASSING[claim.kind] if claim.band.contains(value) else "failed"
    explained = status == "failed" and claim.expected is not None and claim.expected.contains(value)
    return {**row, "reproduced": value, "status": status, "explained": explained}


def claims_table(claims: list[Claim], lookup: MetricLookup, applies: Applicability | None = None,
                 tier: Tier | None = None) -> pd.DataFrame:
    return pd.DataFrame([evaluate(claim, lookup, applies, tier) for claim in claims], columns=list(COLUMNS))


def write_claims_table(table: pd.DataFrame, root: Path | None = None) -> tuple[Path, Path]:
    csv_path = paths.table_file("claims", "csv", root)
    md_path = paths.table_file("claims", "md", root)
    shown = table[["id", "study", "kind", "where", "paper", "reproduced", "unit", "band", "status"]].copy()
    shown["reproduced"] = shown["reproduced"].map(format_value)
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(csv_path, index=False)
    md_path.write_text("**Claims of the dissertation, identities and targets**\n\n"
                       + shown.to_markdown(index=False) + "\n")
    return csv_path, md_path


def format_value(value: Any) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return f"{value:.4g}"
    return "" if value is None else str(value)


def _flag(table: pd.DataFrame, column: str) -> pd.Series:
    """A boolean column of a table that may have been read back from CSV (strings)."""
    if column not in table:
        return pd.Series(False, index=table.index)
    return table[column].map(lambda v: v is True or str(v).lower() == "true")


def _known(table: pd.DataFrame) -> pd.Series:
    return table["known_failure"].fillna("").astype(str) != ""


def _kind(table: pd.DataFrame) -> pd.Series:
    return table["kind"] if "kind" in table else pd.Series("quantitative", index=table.index)


def _reading_row(table: pd.DataFrame) -> pd.Series:
    if "reading_of" not in table:
        return pd.Series(False, index=table.index)
    return table["reading_of"].fillna("").astype(str) != ""


def dissertation_claims(table: pd.DataFrame) -> pd.DataFrame:
    """Rows that are the dissertation's own values and statements (what the scorecard counts); reading rows
    (``<id>@<reading>``) are shown beside their claim, never counted."""
    return table[_kind(table).isin(DISSERTATION_KINDS) & ~_reading_row(table)]


def claims_of_kind(table: pd.DataFrame, kind: str) -> pd.DataFrame:
    return table[(_kind(table) == kind) & ~_reading_row(table)]


def reading_claims(table: pd.DataFrame) -> pd.DataFrame:
    """The reading rows: claims run under another documented reading or method (repairs, and both sides of a
    self-contradiction of the text)."""
    return table[_reading_row(table)]


FAILURE_LABELS = tuple(f"failed ({cause})" for cause in CAUSES)  # explained failures, by whose they are
MACHINE_LABEL = "failed (machine-dependent)"


def _cause(table: pd.DataFrame) -> pd.Series:
    if "cause" not in table:
        return pd.Series("", index=table.index)
    return table["cause"].fillna("").astype(str)


def scorecard_label(table: pd.DataFrame) -> pd.Series:
    """Status, with failures split by cause: explained (pinned) failures by whose they are (``failed
    (dissertation)``, ``failed (reproduction)``, ``failed (undecided)``), measured times ``failed
    (machine-dependent)``; plain ``failed`` is a failure nobody has explained (it stops the check)."""
    failed = table["status"] == "failed"
    explained = failed & _flag(table, "explained") & (_cause(table) != "")
    labels = table["status"].where(~explained, "failed (" + _cause(table) + ")")
    return labels.where(~(failed & _flag(table, "machine_dependent")), MACHINE_LABEL)


def _counts(rows: pd.DataFrame, columns: list[str], optional: tuple[str, ...]) -> pd.DataFrame:
    counts = pd.crosstab(rows["study"], scorecard_label(rows)).reindex(columns=columns, fill_value=0)
    counts = counts.drop(columns=[c for c in optional if not counts[c].any()])
    counts.loc["all"] = counts.sum()
    return counts


def status_counts(table: pd.DataFrame) -> pd.DataFrame:
    """Dissertation claims by study and status, failures by cause (the report's scorecard); identities, targets
    and reading rows are not counted."""
    columns = [*STATUSES[:3], *FAILURE_LABELS, MACHINE_LABEL, STATUSES[3], "error", NOT_APPLICABLE, NOT_IN_TIER]
    return _counts(dissertation_claims(table), columns, ("error", NOT_APPLICABLE, NOT_IN_TIER))


def kind_counts(table: pd.DataFrame, kind: str) -> pd.DataFrame:
    """Identities or targets by study and status."""
    columns = [PASSING[kind], "failed", *FAILURE_LABELS, MACHINE_LABEL, "error", NOT_APPLICABLE, NOT_IN_TIER]
    return _counts(claims_of_kind(table, kind), columns, (NOT_APPLICABLE, NOT_IN_TIER))


def reading_counts(table: pd.DataFrame) -> pd.DataFrame:
    """Reading rows by study and status (every kind's passing status in one column, ``holds``)."""
    rows = reading_claims(table).copy()
    rows["status"] = rows["status"].where(~rows["status"].isin(list(PASSING.values())), "passes")
    columns = ["passes", "failed", *FAILURE_LABELS, MACHINE_LABEL, "error", NOT_APPLICABLE, NOT_IN_TIER]
    return _counts(rows, columns, ("error", NOT_APPLICABLE, NOT_IN_TIER))


def cause_counts(table: pd.DataFrame) -> dict[str, int]:
    """How many claims fail, by cause (``unexplained`` for failures no one has explained; measured times apart)."""
    labels = scorecard_label(table[table["status"] == "failed"])
    counts = {cause: int((labels == f"failed ({cause})").sum()) for cause in CAUSES}
    counts["machine-dependent"] = int((labels == MACHINE_LABEL).sum())
    counts["unexplained"] = int((labels == "failed").sum())
    return counts


def errors(table: pd.DataFrame) -> pd.DataFrame:
    """Claims whose metric is missing, not finite or of the wrong type: always stop the check."""
    return table[table["status"] == "error"]


def not_applicable(table: pd.DataFrame) -> pd.DataFrame:
    """Claims not judged because a run they read has other parameters than registered, or is missing."""
    return table[table["status"] == NOT_APPLICABLE]


def not_in_tier(table: pd.DataFrame) -> pd.DataFrame:
    """Claims not judged because the pipeline run's tier left their study out: listed, never gating."""
    return table[table["status"] == NOT_IN_TIER]


def unexplained_failures(table: pd.DataFrame) -> pd.DataFrame:
    """Failed claims that are not measured times and whose failure is not the pinned one: these stop the check.

    A known failure whose metric has left its ``expected`` range is unexplained: the failure is no
    longer the one the reason and the evidence test describe.
    """
    failed = table["status"] == "failed"
    return table[failed & ~_flag(table, "explained") & ~_flag(table, "machine_dependent")]


def drifted_known_failures(table: pd.DataFrame) -> pd.DataFrame:
    """Known failures that fail outside their expected range, or state none (a subset of the unexplained ones)."""
    return table[(table["status"] == "failed") & _known(table) & ~_flag(table, "explained")]


def machine_dependent_failures(table: pd.DataFrame) -> pd.DataFrame:
    """Failed measured-time claims: reported, never gating."""
    return table[(table["status"] == "failed") & _flag(table, "machine_dependent")]


def stale_known_failures(table: pd.DataFrame) -> pd.DataFrame:
    """Claims marked as known failures that no longer fail: the mark must go (not for measured times)."""
    passing = table["status"].isin(list(PASSING.values()))
    return table[_known(table) & passing & ~_flag(table, "machine_dependent")]


def failed_claims(table: pd.DataFrame) -> pd.DataFrame:
    """Every failed claim, explained or not."""
    return table[table["status"] == "failed"]


def gating_problems(table: pd.DataFrame) -> list[str]:
    """One line per reason the check fails: errors, claims not applicable, unexplained, drifted and stale failures."""
    lines = [f"ERROR: {r['id']}: {r['error']}" for _, r in errors(table).iterrows()]
    lines += [f"NOT APPLICABLE: {r['id']}: {r.get('not_applicable', '')}" for _, r in not_applicable(table).iterrows()]
    drifted = set(drifted_known_failures(table)["id"])
    for _, r in unexplained_failures(table).iterrows():
        if r["id"] in drifted:
            where = f"outside the expected {r['expected']}" if r["expected"] else "with no expected range"
            lines.append(f"UNPINNED known failure: {r['id']}: reproduced {r['reproduced']} outside its band "
                         f"{r['band']} and {where}: not the failure explained")
        else:
            lines.append(f"FAILED: {r['id']}: reproduced {r['reproduced']} outside {r['band']} ({r['note']})")
    lines += [f"STALE known failure: {r['id']} now has status {r['status']}: remove its known_failure mark"
              for _, r in stale_known_failures(table).iterrows()]
    return lines


BAND_LINE = re.compile(r"^\s+band:")
ID_LINE = re.compile(r"^- id:\s*['\"]?([^'\"\s]+)")


def band_commits(path: Path | None = None) -> dict[str, tuple[str, str]]:
    """For each claim id, the commit (short hash, date) that last wrote its ``band:`` line.

    From ``git blame -C -C`` of the work tree's ``paper/claims.yaml`` (lines moved from another file
    keep their first commit); a band changed after the last commit shows as ``uncommitted``. Empty
    outside a git checkout.
    """
    path = path or paths.claims_file()
    try:
        out = subprocess.run(["git", "blame", "--line-porcelain", "-C", "-C", "--", path.name], cwd=path.parent,
                             capture_output=True, text=True, check=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        return {}
    commits: dict[str, tuple[str, str]] = {}
    current_id, commit, date = None, "", ""
    for line in out.splitlines():
        if re.match(r"^[0-9a-f]{40} ", line):
            commit = line[:40]
        elif line.startswith("committer-time "):
            date = datetime.fromtimestamp(int(line.split()[1]), tz=timezone.utc).strftime("%Y-%m-%d")
        elif line.startswith("\t"):
            text = line[1:]
            found = ID_LINE.match(text)
            if found:
                current_id = found[1]
            elif current_id and BAND_LINE.match(text):
                committed = commit.strip("0") != ""
                commits[current_id] = (commit[:10], date) if committed else ("uncommitted", "")
    return commits


# --------------------------------------------------------------------------- what-if runs
#
# A what-if results root (``mamp run ... --outdir DIR``) holds a few runs, some with other parameters than
# registered. Its claims table marks nearly every claim not-applicable; the claims that read a run present in
# DIR are the ones the what-if is about: :func:`affected_claims` evaluates them anyway (the band was written
# for the registered parameters, so the value is compared with it, never counted as a reproduction).

AFFECTED_COLUMNS = ("id", "study", "kind", "statement", "band", "whatif_value", "verdict", "status", "parameters",
                    "metric")


def metric_runs(claim: Claim) -> list[str]:
    """The scenarios the claim's metric (its primary reading) reads, in order, without repeats."""
    return list(dict.fromkeys(scenario for scenario, _ in expression_references(claim.metric))) if claim.metric else []


def run_present(results_root: Path, study: str, scenario: str) -> bool:
    """Whether ``results_root`` holds the run's metrics (``<study>/<scenario>/`` or a campaign's aggregate)."""
    return (metrics_folder(results_root, study, scenario) / "metrics.json").is_file()


def reads_present_run(claim: Claim, results_root: Path) -> bool:
    """Whether the claim's metric reads at least one run present in ``results_root`` (the what-if touches it)."""
    return any(run_present(results_root, claim.study, scenario) for scenario in metric_runs(claim))


def run_parameters(results_root: Path, study: str, scenario: str, config: Mapping[str, Any]) -> str:
    """How a run of ``results_root`` differs from the registered scenario of ``config``: ``""`` when it has the
    registered parameters, else the dotted keys that differ (``gain = 0.5 (registered 0.764)``) or why they are
    unknown."""
    from mamp.repro.config import params_hash
    from mamp.repro.provenance import params_difference, read_provenance

    if scenario.startswith(CAMPAIGN_PREFIX):
        registered = config.get("campaigns", {}).get(scenario[len(CAMPAIGN_PREFIX):])
    else:
        registered = config.get(study, {}).get("scenarios", {}).get(scenario)
    if registered is None:
        return "not a scenario of the registered config"
    record = read_provenance(metrics_folder(results_root, study, scenario))
    if record is None:
        return "parameters unknown (no provenance.json)"
    if record.get("params_hash") == params_hash(registered):
        return ""
    return params_difference(record.get("params") or {}, registered) or f"params_hash {record.get('params_hash')}"


def whatif_verdict(claim: Claim, lookup: MetricLookup) -> tuple[Any, str]:
    """The claim's value on the runs as they are (whatever their parameters) and where it lies: ``inside
    (<the status a pass gets>)``, ``outside (failed)``, or ``error: ...`` as :func:`evaluate` would say."""
    assert claim.band is not None
    try:
        value = metric_value(claim, lookup)
    except (ResultsError, KeyError, ClaimError, ZeroDivisionError, TypeError) as error:
        return "", f"error: metric missing: {error}"
    if not claim.band.accepts(value):
        wanted = "a boolean" if claim.band.equals is not None else "a finite number"
        return value, f"error: metric is {value!r}, not {wanted}"
    return value, f"inside ({PASSING[claim.kind]})" if claim.band.contains(value) else "outside (failed)"


def affected_claims(claims: Sequence[Claim], table: pd.DataFrame, results_root: Path,
                    config: Mapping[str, Any] | None = None) -> pd.DataFrame:
    """The claims whose metric reads a run present in ``results_root``, in the registry's order (columns
    :data:`AFFECTED_COLUMNS`): the band, the value on the runs as they are (``whatif_value``), its ``verdict``
    against the band, the claim's ``status`` in ``table`` (its claims table: not-applicable when a run it reads
    has other parameters) and, in ``parameters``, each run it reads that differs from the registered one.

    A claim that also reads a run absent from ``results_root`` has no value: its verdict names the missing run.
    """
    from mamp.repro.config import load_config

    config = load_config() if config is None else config
    statuses = dict(zip(table["id"], table["status"]))
    lookup = results_lookup(results_root)
    rows = []
    for claim in claims:
        if claim.band is None or not reads_present_run(claim, results_root):
            continue
        runs = metric_runs(claim)
        missing = [s for s in runs if not run_present(results_root, claim.study, s)]
        changed = [f"{s}: {difference}" for s in runs if s not in missing
                   and (difference := run_parameters(results_root, claim.study, s, config))]
        if missing:
            value, verdict = "", "not computed: " + ", ".join(f"{claim.study}/{s}" for s in missing) + " not run"
        else:
            value, verdict = whatif_verdict(claim, lookup)
        rows.append({"id": claim.id, "study": claim.study, "kind": claim.kind, "statement": claim.statement,
                     "band": claim.band.text(), "whatif_value": value, "verdict": verdict,
                     "status": statuses.get(claim.id, ""), "parameters": "; ".join(changed) or "registered",
                     "metric": claim.metric})
    return pd.DataFrame(rows, columns=list(AFFECTED_COLUMNS))


def whatif_claims(results_root: Path, tier: Tier | None = None,
                  config: Mapping[str, Any] | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The claims table of a results root (every claim, as ``mamp claims --results`` writes it) and its
    :func:`affected_claims`."""
    from mamp.repro.config import load_config
    from mamp.repro.provenance import run_applicability

    config = load_config() if config is None else config
    claims = load_claims()
    table = claims_table(claims, results_lookup(results_root), run_applicability(results_root, config), tier)
    return table, affected_claims(claims, table, results_root, config)


def others_line(table: pd.DataFrame, affected: pd.DataFrame, results_root: Path, study: str | None = None) -> str:
    """One line for the claims a what-if does not touch: ``N other claims not applicable: their runs are not in
    DIR``, then the other statuses among them (not-computational, not-in-tier) and, with ``study``, how many
    claims of the other studies are left out."""
    rest = table[~table["id"].isin(affected["id"])]
    left_out = 0
    if study is not None:
        left_out = int((rest["study"] != study).sum())
        rest = rest[rest["study"] == study]
    counts = rest["status"].value_counts()
    shown = int(counts.get(NOT_APPLICABLE, 0))
    of = f" of {study}" if study is not None else ""
    line = f"{shown} other claims{of} not applicable: their runs are not in {results_root}"
    besides = [f"{n} {status}" for status, n in counts.items() if status != NOT_APPLICABLE]
    if besides:
        line += f" (besides them: {', '.join(besides)})"
    if left_out:
        line += f"; {left_out} claims of the other studies not listed (--study {study})"
    return line


def not_run_claims(table: pd.DataFrame) -> pd.DataFrame:
    """Not-applicable claims whose every run is absent (each reason is ``not run: ...``): the claims a what-if
    results root does not touch (:func:`mamp.repro.provenance.applicability_reason`)."""
    if "not_applicable" not in table:
        return table.iloc[0:0]
    reasons = table["not_applicable"].fillna("").astype(str)
    only_missing = reasons.map(lambda text: bool(text) and all(part.startswith("not run: ")
                                                               for part in text.split("; ")))
    return table[(table["status"] == NOT_APPLICABLE) & only_missing]
