"""Claims: every checkable statement of the dissertation, evaluated against saved metrics.

``paper/claims.yaml`` lists the claims. Each computational claim names a metric, either
``<scenario>:<key>`` of its study's ``metrics.json`` or an arithmetic expression of such
references in braces (``{slow:t} / {fast:t}``), and a band written before the result
was seen. Statuses (DESIGN.md):

- ``reproduced``: a quantitative claim whose metric lies in its band;
- ``qualitative``: the paper leaves something out, so a stated predicate (the band)
  is checked instead, and holds;
- ``failed``: outside the band, or the metric is missing;
- ``not-computational``: a physical experiment with no data; listed, never faked.

A claim may carry ``known_failure: {reason, evidence}``: the project has shown *why* the
dissertation's statement does not hold (``evidence`` names the test that demonstrates
the mechanism). Its status stays ``failed`` in every table and in the report; the check
then treats it like a strict expected failure: it must keep failing (a known failure
that starts to pass is an error), and only unexplained failures stop the pipeline.

A claim with ``machine_dependent: true`` is a measured *time* (a solve time against Ts, a
speed-up, a success under a CPU cap). Its status is computed and shown like any other,
but, as DESIGN.md has performance measured by benchmarks and never by timed tests, its
failure is reported ("failed (machine-dependent)") without stopping the check or the
tests, and a known failure on it is not strict.
"""

from __future__ import annotations

import ast
import math
import operator
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from mamp.repro import paths
from mamp.repro.config import load_yaml
from mamp.repro.errors import ClaimError, ResultsError
from mamp.repro.results import load_metrics

KINDS = ("quantitative", "qualitative", "not-computational")
STATUSES = ("reproduced", "qualitative", "failed", "not-computational")
COLUMNS = ("id", "study", "where", "statement", "paper", "reproduced", "unit", "band", "status", "note",
           "metric", "band_reason", "known_failure", "evidence", "machine_dependent")
REQUIRED = ("id", "study", "where", "statement", "paper", "unit", "kind", "note")
REFERENCE = re.compile(r"\{([A-Za-z0-9_.\-]+):([A-Za-z0-9_.\-]+)\}")


@dataclass(frozen=True)
class Band:
    """A closed interval ``[low, high]`` (either end may be open-ended), or a required boolean."""

    low: float | None = None
    high: float | None = None
    equals: bool | None = None

    def contains(self, value: Any) -> bool:
        if self.equals is not None:
            return isinstance(value, bool) and value is self.equals
        if isinstance(value, bool) or value is None:
            return False
        number = float(value)
        if math.isnan(number):
            return False
        return (self.low is None or number >= self.low) and (self.high is None or number <= self.high)

    def text(self) -> str:
        if self.equals is not None:
            return f"== {str(self.equals).lower()}"
        low = "-inf" if self.low is None else f"{self.low:.6g}"
        high = "inf" if self.high is None else f"{self.high:.6g}"
        return f"[{low}, {high}]"


def parse_band(spec: Mapping[str, Any], paper: Any, claim_id: str) -> Band:
    """Band from ``{abs: d}`` or ``{rel: r}`` around the paper value, ``{min, max}``, or ``{equals}``."""
    keys = set(spec)
    if keys == {"equals"}:
        if isinstance(spec["equals"], bool):
            return Band(equals=spec["equals"])
        value = float(spec["equals"])
        return Band(value, value)
    if keys <= {"min", "max"} and keys:
        return Band(spec.get("min"), spec.get("max"))
    if keys in ({"abs"}, {"rel"}):
        if not isinstance(paper, (int, float)) or isinstance(paper, bool):
            raise ClaimError(f"claim {claim_id}: an abs/rel band needs a numeric paper value, got {paper!r}")
        width = spec["abs"] if "abs" in spec else abs(paper) * spec["rel"]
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
    machine_dependent: bool = False  # a measured time: reported, never gating (DESIGN.md: no timed tests)

    def references(self) -> list[tuple[str, str]]:
        """The ``(scenario, key)`` pairs the metric expression reads."""
        if self.metric is None:
            return []
        found = REFERENCE.findall(self.metric)
        if found:
            return found
        scenario, _, key = self.metric.partition(":")
        return [(scenario, key)]


def claim_from_entry(entry: Mapping[str, Any]) -> Claim:
    missing = [key for key in REQUIRED if key not in entry]
    claim_id = entry.get("id", "<no id>")
    if missing:
        raise ClaimError(f"claim {claim_id}: missing fields {missing}")
    unknown = set(entry) - set(REQUIRED) - {"metric", "band", "band_reason", "known_failure", "machine_dependent"}
    if unknown:
        raise ClaimError(f"claim {claim_id}: unknown fields {sorted(unknown)}")
    known = entry.get("known_failure") or {}
    if known and (set(known) != {"reason", "evidence"} or not all(known.values())):
        raise ClaimError(f"claim {claim_id}: known_failure needs exactly a reason and an evidence (a test), got {known}")
    machine = entry.get("machine_dependent", False)
    if not isinstance(machine, bool):
        raise ClaimError(f"claim {claim_id}: machine_dependent must be true or false, got {machine!r}")
    kind = entry["kind"]
    if kind not in KINDS:
        raise ClaimError(f"claim {claim_id}: kind must be one of {KINDS}, got {kind!r}")
    if kind == "not-computational":
        if "metric" in entry or "band" in entry:
            raise ClaimError(f"claim {claim_id}: a not-computational claim has no metric or band")
        return Claim(**{k: entry[k] for k in REQUIRED})
    for key in ("metric", "band", "band_reason"):
        if not entry.get(key):
            raise ClaimError(f"claim {claim_id}: a {kind} claim needs a {key}")
    band = parse_band(entry["band"], entry["paper"], claim_id)
    return Claim(**{k: entry[k] for k in REQUIRED}, metric=entry["metric"], band=band,
                 band_reason=entry["band_reason"], known_failure=known.get("reason", ""),
                 evidence=known.get("evidence", ""), machine_dependent=machine)


def load_claims(path: Path | None = None) -> list[Claim]:
    entries = load_yaml(path or paths.claims_file()) or []
    claims = [claim_from_entry(entry) for entry in entries]
    ids = [claim.id for claim in claims]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise ClaimError(f"duplicate claim ids: {duplicates}")
    return claims


_OPERATORS: dict[type, Callable[..., float]] = {
    ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
    ast.USub: operator.neg, ast.UAdd: operator.pos,
}


def _arithmetic(node: ast.AST, names: Mapping[str, Any]) -> Any:
    if isinstance(node, ast.Expression):
        return _arithmetic(node.body, names)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        return node.value
    if isinstance(node, ast.Name) and node.id in names:
        return names[node.id]
    if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
        return _OPERATORS[type(node.op)](_arithmetic(node.left, names), _arithmetic(node.right, names))
    if isinstance(node, ast.UnaryOp) and type(node.op) in _OPERATORS:
        return _OPERATORS[type(node.op)](_arithmetic(node.operand, names))
    raise ClaimError(f"unsupported element in a metric expression: {ast.dump(node)}")


MetricLookup = Callable[[str, str, str], Any]


def metric_value(claim: Claim, lookup: MetricLookup) -> Any:
    """The claim's reproduced value; raises ResultsError/KeyError when a metric is missing."""
    assert claim.metric is not None
    refs = claim.references()
    if not REFERENCE.search(claim.metric):
        scenario, key = refs[0]
        return lookup(claim.study, scenario, key)
    names = {}
    expression = claim.metric
    for k, (scenario, key) in enumerate(refs):
        value = lookup(claim.study, scenario, key)
        if value is None or isinstance(value, bool):
            raise ClaimError(f"claim {claim.id}: {scenario}:{key} = {value!r} cannot enter arithmetic")
        names[f"_m{k}"] = value
        expression = expression.replace(f"{{{scenario}:{key}}}", f"_m{k}", 1)
    return _arithmetic(ast.parse(expression, mode="eval"), names)


def results_lookup(results_root: Path | None = None) -> MetricLookup:
    """Read metrics from ``<results>/<study>/<scenario>/metrics.json`` (cached per scenario)."""
    cache: dict[tuple[str, str], dict[str, Any]] = {}
    base = results_root or paths.results_dir()

    def lookup(study: str, scenario: str, key: str) -> Any:
        if (study, scenario) not in cache:
            cache[(study, scenario)] = load_metrics(base / study / scenario)
        metrics = cache[(study, scenario)]
        if key not in metrics:
            raise KeyError(f"{study}/{scenario}/metrics.json has no {key!r}")
        return metrics[key]

    return lookup


def evaluate(claim: Claim, lookup: MetricLookup) -> dict[str, Any]:
    """One row of the claims table."""
    row = {
        "id": claim.id, "study": claim.study, "where": claim.where, "statement": claim.statement,
        "paper": claim.paper, "unit": claim.unit, "note": claim.note, "metric": claim.metric or "",
        "band": claim.band.text() if claim.band else "", "band_reason": claim.band_reason,
        "known_failure": claim.known_failure, "evidence": claim.evidence,
        "machine_dependent": claim.machine_dependent,
    }
    if claim.kind == "not-computational":
        return {**row, "reproduced": "", "status": "not-computational"}
    assert claim.band is not None
    try:
        value = metric_value(claim, lookup)
    except (ResultsError, KeyError, ClaimError, ZeroDivisionError) as error:
        return {**row, "reproduced": "", "status": "failed", "note": f"{claim.note} [missing: {error}]"}
    inside = claim.band.contains(value)
    status = ("reproduced" if claim.kind == "quantitative" else "qualitative") if inside else "failed"
    return {**row, "reproduced": value, "status": status}


def claims_table(claims: list[Claim], lookup: MetricLookup) -> pd.DataFrame:
    return pd.DataFrame([evaluate(claim, lookup) for claim in claims], columns=list(COLUMNS))


def write_claims_table(table: pd.DataFrame, root: Path | None = None) -> tuple[Path, Path]:
    csv_path = paths.table_file("claims", "csv", root)
    md_path = paths.table_file("claims", "md", root)
    shown = table[["id", "study", "where", "paper", "reproduced", "unit", "band", "status"]].copy()
    shown["reproduced"] = shown["reproduced"].map(format_value)
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(csv_path, index=False)
    md_path.write_text("**Claims of the dissertation**\n\n" + shown.to_markdown(index=False) + "\n")
    return csv_path, md_path


def format_value(value: Any) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return f"{value:.4g}"
    return "" if value is None else str(value)


def _explained(table: pd.DataFrame) -> pd.Series:
    return table["known_failure"].fillna("").astype(str) != ""


def _machine_dependent(table: pd.DataFrame) -> pd.Series:
    if "machine_dependent" not in table:
        return pd.Series(False, index=table.index)
    return table["machine_dependent"].map(lambda v: v is True or str(v).lower() == "true")


def status_counts(table: pd.DataFrame) -> pd.DataFrame:
    """Claims by study and status (the report's scorecard); failures split into explained,
    machine-dependent (a measured time) or neither."""
    failed = table["status"] == "failed"
    labels = table["status"].where(~(failed & _explained(table)), "failed (explained)")
    labels = labels.where(~(failed & _machine_dependent(table)), "failed (machine-dependent)")
    columns = [*STATUSES[:3], "failed (explained)", "failed (machine-dependent)", *STATUSES[3:]]
    counts = pd.crosstab(table["study"], labels).reindex(columns=columns, fill_value=0)
    counts.loc["all"] = counts.sum()
    return counts


def unexplained_failures(table: pd.DataFrame) -> pd.DataFrame:
    """Failed claims without a shown reason that are not measured times: these stop the check and the tests."""
    return table[(table["status"] == "failed") & ~_explained(table) & ~_machine_dependent(table)]


def machine_dependent_failures(table: pd.DataFrame) -> pd.DataFrame:
    """Failed measured-time claims: reported, never gating."""
    return table[(table["status"] == "failed") & _machine_dependent(table)]


def stale_known_failures(table: pd.DataFrame) -> pd.DataFrame:
    """Claims marked as known failures that no longer fail: the mark must go (not for measured times)."""
    return table[_explained(table) & (table["status"] != "failed") & ~_machine_dependent(table)]


def failed_claims(table: pd.DataFrame) -> pd.DataFrame:
    """Every failed claim, explained or not."""
    return table[table["status"] == "failed"]
