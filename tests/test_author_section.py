"""The report's section "The author's code" (issue 27): the studies' lists of script defects, their pairings of each
replay with our run and the repair, and the table built from them (mamp.repro.author, mamp.repro.report).

No pipeline: the registry checks read the modules and workflow/config/config.yaml; where a run is saved in
results/ its metrics.json is checked for the keys the table reads.
"""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path
from types import SimpleNamespace

import pytest

from mamp.repro import paths
from mamp.repro.author import (
    COLUMNS,
    MISSING,
    NO_REPAIR,
    NOT_RECORDED,
    REFERENCE_MARK,
    ComparisonRow,
    ReplayPairing,
    ScriptDefect,
    author_modules,
    comparison_table,
)
from mamp.repro.claims import load_claims
from mamp.repro.config import load_config
from mamp.repro.report import author_code_html, toc_html

ROOT = Path(__file__).resolve().parents[1]
# study -> (its replay's settings dataclass, the config kind of its replayed scenarios)
SETTINGS = {"uav": ("AuthorScript", "author_replay"), "quaternion": ("AuthorAvoidance", "author_avoidance"),
            "nmpc_pose": ("AuthorSettings", "author"), "nmpc_lbf": ("AuthorLbfSettings", "author")}
MODULES = author_modules()
DEFECTS = [(study, d) for study, module in MODULES.items() for d in module.SCRIPT_DEFECTS]
CLAIM_ID = re.compile(r"\b(?:consensus|octopus|omni|quaternion|nmpc_pose|nmpc_cbf|nmpc_lbf|uav)\.[A-Za-z0-9_.]*"
                      r"[A-Za-z0-9_](?:@[a-z_]+)?")
METRIC_KEY = re.compile(r"\b([a-z][a-z0-9_]*):([a-z][a-z0-9_]*)\b")
TEST_REF = re.compile(r"(tests/[\w/]+\.py)::(\w+)")


@pytest.fixture(scope="module")
def config() -> dict:
    return load_config(ROOT / "workflow" / "config" / "config.yaml")


@pytest.fixture(scope="module")
def claim_ids() -> set[str]:
    return {c.id for c in load_claims(ROOT / "paper" / "claims.yaml")}


def settings_fields(study: str) -> dict[str, dataclasses.Field]:
    return {f.name: f for f in dataclasses.fields(getattr(MODULES[study], SETTINGS[study][0]))}


def saved_metrics(study: str, scenario: str) -> dict | None:
    path = paths.scenario_dir(study, scenario, ROOT) / "metrics.json"
    return json.loads(path.read_text()) if path.is_file() else None


def test_every_study_that_replays_the_author_s_code_has_an_author_module():
    assert list(MODULES) == ["quaternion", "nmpc_pose", "nmpc_lbf", "uav"]    # the dissertation's order
    for module in MODULES.values():
        assert module.SCRIPT_DEFECTS and module.REPLAYS and module.COMPARISON_ROWS
        assert all(isinstance(d, ScriptDefect) for d in module.SCRIPT_DEFECTS)
        assert all(isinstance(p, ReplayPairing) for p in module.REPLAYS.values())
        assert all(isinstance(r, ComparisonRow) for r in module.COMPARISON_ROWS)


@pytest.mark.parametrize(("study", "defect"), DEFECTS, ids=[f"{s}-{d.switch}" for s, d in DEFECTS])
def test_a_defect_names_a_real_switch_and_says_what_the_script_the_text_and_the_change_are(study, defect):
    for name in ("switch", "script", "text", "effect"):
        assert isinstance(getattr(defect, name), str) and getattr(defect, name).strip(), name
    if defect.switchable:
        assert defect.switch in settings_fields(study), f"{defect.switch} is no field of {SETTINGS[study][0]}"
        assert defect.value is not None
    else:                                   # kept without a switch: the replay's function that implements it
        assert callable(getattr(MODULES[study], defect.switch[:-2], None)), defect.switch
        assert defect.value is None


@pytest.mark.parametrize("study", list(SETTINGS))
def test_each_switch_is_listed_once(study):
    switches = [d.switch for d in MODULES[study].SCRIPT_DEFECTS]
    assert len(switches) == len(set(switches))


@pytest.mark.parametrize(("study", "defect"), [(s, d) for s, d in DEFECTS if d.switchable],
                         ids=[f"{s}-{d.switch}" for s, d in DEFECTS if d.switchable])
def test_the_script_s_behaviour_is_the_default_and_the_registered_value(study, defect, config):
    """The dataclass default (where there is one) and every replayed scenario's value are the script's, except in a
    scenario that switches it on purpose (``ReplayPairing.switched``), which differs."""
    field = settings_fields(study)[defect.switch]
    has_default = field.default is not dataclasses.MISSING
    if has_default:
        assert field.default == defect.value
    scenarios = config[study]["scenarios"]
    for scenario, pairing in MODULES[study].REPLAYS.items():
        entry = scenarios[scenario]
        assert defect.switch in entry or has_default, f"{scenario} does not say {defect.switch}"
        value = entry.get(defect.switch, field.default)
        if defect.switch in pairing.switched:
            assert value != defect.value, scenario
        else:
            assert value == defect.value, scenario


@pytest.mark.parametrize("study", list(SETTINGS))
def test_every_pairing_names_scenarios_of_the_config(study, config):
    scenarios = config[study]["scenarios"]
    replays = MODULES[study].REPLAYS
    kind = SETTINGS[study][1]
    assert set(replays) == {name for name, entry in scenarios.items() if entry.get("kind") == kind}
    for scenario, pairing in replays.items():
        assert pairing.why.strip()
        for other in (pairing.ours, pairing.repair):
            assert other is None or other in scenarios, other
        assert pairing.ours is None or scenarios[pairing.ours].get("kind") != kind   # ours is ours, not a replay
        if pairing.ours is None:      # the ours column is the replay's own run of our reference configuration
            assert scenarios[scenario].get("compare_reference") is True, scenario
        assert set(pairing.switched) <= {d.switch for d in MODULES[study].SCRIPT_DEFECTS}


@pytest.mark.parametrize(("study", "defect"), DEFECTS, ids=[f"{s}-{d.switch}" for s, d in DEFECTS])
def test_an_effect_cites_claims_metrics_and_tests_that_exist(study, defect, config, claim_ids):
    """Every claim id, ``scenario:metric`` key and test an effect names exists; an effect with a decimal number
    names where it was measured."""
    text = defect.effect
    cited = CLAIM_ID.findall(text)
    assert not [c for c in cited if c not in claim_ids], cited
    keys = [(s, k) for s, k in METRIC_KEY.findall(text) if s in config[study]["scenarios"]]
    for scenario, key in keys:
        saved = saved_metrics(study, scenario)
        assert saved is None or key in saved, f"{scenario}:{key}"
    for path, name in TEST_REF.findall(text):
        assert f"def {name}(" in (ROOT / path).read_text(), f"{path}::{name}"
    numbers = re.findall(r"(?<![\w.])\d+\.\d+(?![\w.])", re.sub(r"\bEqs?\. [\d.\-]+|\bSec\. [\d.]+", "", text))
    assert not numbers or cited or keys, f"numbers {numbers} with no claim or metric cited"


@pytest.mark.parametrize("study", list(SETTINGS))
def test_the_rows_read_keys_the_saved_replays_record(study):
    """Where a replay is saved, every key a row reads from it is there (the ratio a replay measures itself is
    there only with compare_reference, so ratio rows are left out)."""
    for scenario in MODULES[study].REPLAYS:
        saved = saved_metrics(study, scenario)
        if saved is None:
            continue
        missing = [r.replay for r in MODULES[study].COMPARISON_ROWS
                   if r.replay and not r.ratio and r.replay not in saved]
        assert not missing, f"{scenario}: {missing}"


ROWS = (
    ComparisonRow("final error", "largest final distance [m]", replay="final_m", ours="final_m",
                  reference="reference_final_m"),
    ComparisonRow("closest pair", "smallest distance [m]", replay="pair_m", ours="pair_m"),
    ComparisonRow("cost", "closed-loop cost", replay="cost", ours="cost", reference="reference_cost"),
    ComparisonRow("failed solves", "failures", replay="failures", ours="failures", reference="reference_failures"),
    ComparisonRow("CPU ratio", "median CPU per solve, over ours", replay="cpu_ratio", ours="cpu_s", ratio=True),
    ComparisonRow("wall ratio", "median wall time per solve, over ours", ours="wall_s", ratio=True),
    ComparisonRow("extra", "", absent="no such thing"),
)
REPLAY = {"final_m": 0.25, "pair_m": 0.2, "cost": 12.0, "failures": 3, "cpu_s": 0.3, "wall_s": 0.6,
          "reference_final_m": 0.05, "reference_cost": 10.0, "reference_failures": 1, "cpu_ratio": 1.5}
OURS = {"final_m": 0.04, "pair_m": 0.31, "failures": 0, "cpu_s": 0.2, "wall_s": 0.3}
REPAIR = {"final_m": 0.01, "pair_m": 0.3, "cost": 9.0, "failures": 0, "cpu_s": 0.4, "wall_s": 0.15}


def test_the_table_puts_each_run_s_metric_in_its_column():
    frame = comparison_table(ROWS, ReplayPairing("mine", "fixed", "why"), REPLAY, OURS, REPAIR)
    assert list(frame.columns) == list(COLUMNS)
    rows = {label.split(":")[0]: list(row) for label, row in zip(frame.index, frame.itertuples(index=False))}
    assert rows["final error"] == ["0.25", "0.04", "0.01"]
    assert rows["closest pair"] == ["0.2", "0.31", "0.3"]
    assert rows["cost"] == ["12", "10" + REFERENCE_MARK, "9"]      # ours records none: the replay's reference run
    assert rows["failed solves"] == ["3", "0", "0"]
    assert rows["CPU ratio"] == ["1.5" + REFERENCE_MARK, "1", "2"]   # the replay's own ratio; repair 0.4 / 0.2
    assert rows["wall ratio"] == ["2", "1", "0.5"]                   # 0.6 / 0.3 and 0.15 / 0.3
    assert rows["extra"] == ["no such thing"] * 3


def test_without_a_scenario_of_ours_the_ours_column_is_the_replay_s_reference_run():
    frame = comparison_table(ROWS, ReplayPairing(None, None, "why"), REPLAY, None, None)
    rows = {label.split(":")[0]: list(row) for label, row in zip(frame.index, frame.itertuples(index=False))}
    assert rows["final error"] == ["0.25", "0.05" + REFERENCE_MARK, NO_REPAIR]
    assert rows["closest pair"] == ["0.2", NOT_RECORDED, NO_REPAIR]
    assert rows["failed solves"] == ["3", "1" + REFERENCE_MARK, NO_REPAIR]
    assert rows["CPU ratio"] == ["1.5" + REFERENCE_MARK, "1" + REFERENCE_MARK, NO_REPAIR]
    assert rows["wall ratio"] == [NOT_RECORDED, NOT_RECORDED, NO_REPAIR]


def test_a_missing_run_is_shown_missing_and_a_replay_repair_reads_the_replay_s_keys():
    frame = comparison_table(ROWS, ReplayPairing("mine", "switched_replay", "why"), None, OURS,
                             {"final_m": 0.07, "cpu_s": 0.1}, repair_is_replay=True)
    rows = {label.split(":")[0]: list(row) for label, row in zip(frame.index, frame.itertuples(index=False))}
    assert rows["final error"] == [MISSING, "0.04", "0.07"]
    assert rows["CPU ratio"] == [MISSING, "1", "0.5"]
    assert rows["closest pair"][2] == NOT_RECORDED


def fake_module(name: str) -> SimpleNamespace:
    return SimpleNamespace(__name__=name, REPLAYS={"author_x": ReplayPairing("ours_x", None, "the reason")},
                           COMPARISON_ROWS=ROWS[:2],
                           SCRIPT_DEFECTS=(ScriptDefect("flag", "does a", "says b", "changes c", value="a"),
                                           ScriptDefect("replay()", "does d", "says e", "changes f")))


def test_a_study_outside_the_tier_says_not_built_and_reads_nothing(tmp_path):
    html = author_code_html({"late": fake_module("mamp.late.author")}, built=("early",), tier="quick",
                            root=tmp_path)
    assert "not built in tier quick" in html and MISSING not in html
    assert "author_x" in html and "ours_x" in html and "the reason" in html
    assert "<code>flag</code> = <code>a</code>" in html and "kept in <code>replay()</code>" in html
    assert "changes c" in html and "changes f" in html


def test_a_study_in_the_tier_without_its_runs_says_missing(tmp_path):
    html = author_code_html({"early": fake_module("mamp.early.author")}, built=("early",), tier="quick",
                            root=tmp_path)
    assert MISSING in html and "not built in tier" not in html


def test_the_section_builds_for_every_study_from_saved_or_absent_results():
    html = author_code_html(MODULES, built=("uav", "quaternion"), tier="quick", root=ROOT)
    for module in MODULES.values():
        for scenario in module.REPLAYS:
            assert f"<code>{scenario}</code>" in html
    assert html.count("not built in tier quick") >= len(MODULES["nmpc_pose"].REPLAYS)


def test_the_table_of_contents_links_the_section_the_report_defines():
    assert "href='#author-code'" in toc_html([])
    assert '<h2 id="author-code">' in (ROOT / "paper" / "report.py").read_text()
