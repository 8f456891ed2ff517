"""Numeric personalities (mamp.repro.sensitivity): settings that must take effect, perturbations, the comparison."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from mamp.repro.config import load_config
from mamp.repro.sensitivity import (
    REFERENCE,
    Personality,
    PersonalityError,
    claims_spread,
    machine_dependent_outcomes,
    perturb_initial_state,
    personality_problems,
    sensitivity_plan,
    trajectory_deviation,
)
from mamp.studies import all_studies, tier_studies

CONFIG = load_config()


def test_every_configured_personality_is_valid_and_every_set_names_known_ones():
    section = CONFIG["sensitivity"]
    for name in section["sets"]:
        plan = sensitivity_plan(CONFIG, tier_studies(CONFIG, "all"), name)
        assert plan.personalities and plan.runs
    full = sensitivity_plan(CONFIG, tier_studies(CONFIG, "quick"), "full")
    assert {s for s, _ in full.runs} == set(tier_studies(CONFIG, "quick"))  # runs: tier is every scenario of the tier
    assert len(full.runs) == sum(len(CONFIG[s]["scenarios"]) for s in tier_studies(CONFIG, "quick"))


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"name": "x", "env": {"OPENBLAS_CORETYP": "Haswell"}}, "unknown variables"),
    ({"name": "x"}, "changes nothing"),
    ({"name": REFERENCE, "perturb": True}, "other than 'reference'"),
    ({"name": "has space", "perturb": True}, "identifier"),
])
def test_a_malformed_personality_is_refused_by_name(kwargs, message):
    with pytest.raises(PersonalityError, match=message):
        Personality(**kwargs)


def test_an_unknown_set_or_personality_or_run_is_a_clear_error():
    bad = {**CONFIG, "sensitivity": {**CONFIG["sensitivity"], "sets": {"s": {"personalities": ["nope"], "runs": "tier"}}}}
    with pytest.raises(PersonalityError, match="unknown personalities"):
        sensitivity_plan(bad, ["omni"], "s")
    with pytest.raises(PersonalityError, match="not in config sensitivity.sets"):
        sensitivity_plan(CONFIG, ["omni"], "nope")
    bad["sensitivity"]["sets"] = {"s": {"personalities": ["sandybridge"], "runs": ["omni/nothing"]}}
    with pytest.raises(PersonalityError, match="no scenario 'omni/nothing'"):
        sensitivity_plan(bad, ["omni"], "s")


floats = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False)
states = st.recursive(st.one_of(floats, st.integers(-5, 5), st.booleans(), st.text(max_size=3)),
                      lambda inner: st.lists(inner, max_size=4), max_leaves=12)


@given(states, st.floats(min_value=1e-15, max_value=1e-6))
def test_the_perturbation_is_relative_deterministic_and_touches_floats_only(state, relative):
    params = {"start": state, "other": 1.5}
    a = perturb_initial_state(params, ["start", "absent"], relative, "s/x")
    b = perturb_initial_state(params, ["start", "absent"], relative, "s/x")
    assert a == b and a["other"] == 1.5 and set(a) == set(params)

    def check(old, new):
        if isinstance(old, list):
            assert isinstance(new, list) and len(new) == len(old)
            for o, n in zip(old, new):
                check(o, n)
        elif isinstance(old, float):
            assert abs(new - old) <= relative * abs(old) * (1 + 1e-12) and (old != 0.0 or new == 0.0)
        else:
            assert new == old and type(new) is type(old)

    check(state, a["start"])


def test_the_perturbation_moves_a_start_and_refuses_a_large_or_zero_size():
    params = {"starts": [[-1.0, 0.5, 0.3]]}
    moved = perturb_initial_state(params, ["starts"], 1e-12, "s/x")["starts"][0]
    assert moved != params["starts"][0] and np.allclose(moved, params["starts"][0], rtol=1e-12, atol=0)
    for relative in (0.0, 0.01):
        with pytest.raises(PersonalityError, match="relative_perturbation"):
            perturb_initial_state(params, ["starts"], relative, "s/x")


def test_every_study_declares_initial_state_keys_its_scenarios_have():
    for study in all_studies():
        keys = {k for scenario in CONFIG[study.id]["scenarios"].values() for k in scenario}
        assert study.initial_state and set(study.initial_state) <= keys, study.id


def test_a_setting_that_did_not_take_effect_is_reported():
    numeric = {"openblas": {"lib.so": "Haswell"}, "numpy_simd": ["X86_V3"], "torch_capability": "AVX2"}
    assert personality_problems({}, numeric) == []
    assert personality_problems({"OPENBLAS_CORETYPE": "haswell"}, numeric, {"lib.so": "Haswell"}) == []
    assert "stay the CPU's own" in personality_problems({"OPENBLAS_CORETYPE": "Prescott"}, numeric,
                                                         {"lib.so": "Haswell"})[0]
    # a forced core that OpenBLAS runs with a neighbour's kernels still changed the kernels
    assert personality_problems({"OPENBLAS_CORETYPE": "Prescott"}, {**numeric, "openblas": {"lib.so": "Katmai"}},
                                {"lib.so": "Haswell"}) == []
    assert "X86_V3" in personality_problems({"NPY_DISABLE_CPU_FEATURES": "AVX2,FMA3"}, numeric)[0]
    assert personality_problems({"NPY_DISABLE_CPU_FEATURES": "X86_V3"}, {**numeric, "numpy_simd": []}) == []
    assert "torch runs AVX2" in personality_problems({"ATEN_CPU_CAPABILITY": "default"}, numeric)[0]


def _run_env(**env: str) -> dict[str, str]:
    return {**{k: v for k, v in os.environ.items() if k not in env}, **env}


def test_numpy_s_silent_ignoring_of_feature_names_stops_a_personality_run(tmp_path):
    """numpy 2.4 dispatches by group (X86_V3); AVX2,FMA3 leave it as it is, and the run says so instead of running."""
    from numpy._core._multiarray_umath import __cpu_features__

    if not __cpu_features__.get("AVX2"):
        pytest.skip("this CPU has no AVX2: numpy dispatches nothing above its baseline")
    config = load_config()
    config["sensitivity"]["personalities"]["numpy_avx2"] = {"env": {"NPY_DISABLE_CPU_FEATURES": "AVX2,FMA3"},
                                                             "about": "the feature names of numpy 1.x"}
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(config))
    run = [sys.executable, "-m", "mamp", "run", "omni", "lmi", "--outdir", str(tmp_path), "--config", str(path),
           "--personality", "numpy_avx2"]
    out = subprocess.run(run, capture_output=True, text=True, env=_run_env(NPY_DISABLE_CPU_FEATURES="AVX2,FMA3"))
    assert out.returncode == 2
    assert "numpy still dispatches" in out.stderr and "X86_V3" in out.stderr
    assert not (tmp_path / "omni").exists()
    # the personality's settings must be in the environment: a run that forgot them is refused
    out = subprocess.run(run, capture_output=True, text=True, env=_run_env(NPY_DISABLE_CPU_FEATURES="X86_V3"))
    assert out.returncode == 2 and "needs {'NPY_DISABLE_CPU_FEATURES': 'AVX2,FMA3'}" in out.stderr
    out = subprocess.run(run[:-1] + ["nobody"], capture_output=True, text=True, env=_run_env())
    assert out.returncode == 2 and "unknown personality 'nobody'" in out.stderr


def test_a_personality_run_records_the_kernels_it_ran_on(tmp_path):
    out = subprocess.run([sys.executable, "-m", "mamp", "run", "uav", "exp_one_uav", "--outdir", str(tmp_path),
                          "--personality", "sandybridge", "--perturb-initial", "1e-12"], capture_output=True,
                         text=True, env=_run_env(OPENBLAS_CORETYPE="Sandybridge"))
    assert out.returncode == 0, out.stderr
    record = json.loads((tmp_path / "uav" / "exp_one_uav" / "provenance.json").read_text())
    numeric = record["numeric"]
    # the personality's setting; the user's other variables (make test under another personality) are recorded too
    assert numeric["personality"] == "sandybridge" and numeric["env"]["OPENBLAS_CORETYPE"] == "Sandybridge"
    assert set(numeric["openblas"].values()) == {"Sandybridge"}
    assert numeric["perturb_initial"] == {"relative": 1e-12, "keys": ["initial_positions_m"]}
    # the registered parameters stay in the provenance: the run is the registered scenario, perturbed
    assert record["params"]["initial_positions_m"] == CONFIG["uav"]["scenarios"]["exp_one_uav"]["initial_positions_m"]


def _claims(status: dict[str, str], value: dict[str, float], timed=()):
    return pd.DataFrame([{"id": i, "study": "s", "kind": "qualitative", "status": status[i], "reproduced": value[i],
                          "machine_dependent": i in timed, "known_failure": "", "explained": False}
                         for i in status])


def test_the_spread_flags_a_changed_outcome_and_sets_measured_times_apart():
    ref = _claims({"a": "qualitative", "b": "qualitative", "t": "qualitative", "n": "qualitative"},
                  {"a": 1.0, "b": 2.0, "t": 1.0, "n": 1.0})
    one = _claims({"a": "qualitative", "b": "failed", "t": "failed", "n": "not-applicable"},
                  {"a": 1.5, "b": 3.0, "t": 9.0, "n": 1.0}, timed=("t",))
    ref.loc[ref["id"] == "t", "machine_dependent"] = True
    spread = claims_spread({REFERENCE: ref, "one": one}).set_index("id")
    assert "n" not in spread.index                                  # not run under the personality: not compared
    assert spread.loc["a", "spread"] == pytest.approx(0.5) and not spread.loc["a", "status_changed"]
    assert spread.loc["b", "status_changed"] and spread.loc["t", "status_changed"]
    assert list(machine_dependent_outcomes(spread.reset_index())["id"]) == ["b"]


def test_an_explained_failure_that_drifts_is_a_changed_outcome():
    ref = _claims({"k": "failed"}, {"k": 1.0})
    ref["known_failure"], ref["explained"] = "reason", True
    other = ref.copy()
    other["explained"], other["reproduced"] = False, 7.0
    spread = claims_spread({REFERENCE: ref, "one": other})
    assert bool(spread.loc[0, "status_changed"])
    assert spread.loc[0, "status_reference"] == "failed (explained)" and spread.loc[0, "status_one"] == "failed (drifted)"


def test_trajectory_deviation_is_the_largest_difference_and_its_column(tmp_path):
    a = pd.DataFrame({"t": [0.0, 1.0], "agent": ["r", "r"], "x": [0.0, 2.0], "y": [1.0, 1.0]})
    b = a.copy()
    b.loc[1, "y"] = 1.5
    a.to_csv(tmp_path / "a.csv", index=False)
    b.to_csv(tmp_path / "b.csv", index=False)
    out = trajectory_deviation(tmp_path / "a.csv", tmp_path / "b.csv")
    assert out["max_abs_deviation"] == pytest.approx(0.5) and out["worst_column"] == "y"
    assert out["relative_deviation"] == pytest.approx(0.25)
    b.iloc[:1].to_csv(tmp_path / "c.csv", index=False)
    assert trajectory_deviation(tmp_path / "a.csv", tmp_path / "c.csv")["worst_column"] == "shape differs"


@pytest.mark.pipeline
def test_no_claim_s_outcome_depends_on_the_personality(pipeline):
    """The set of `all` (config sensitivity_set): every claim its runs decide has one outcome under every
    personality (measured times aside), and each personality ran on the kernels it names."""
    spread = pd.read_csv(pipeline / "tables" / "sensitivity_claims.csv")
    plan = sensitivity_plan(CONFIG, tier_studies(CONFIG, os.environ.get("MAMP_TIER", "all")))
    assert len(spread) > 0 and set(spread["set"]) == {plan.name}
    changed = machine_dependent_outcomes(spread)
    assert changed.empty, changed[["id", *[c for c in spread.columns if c.startswith("status_")]]].to_string()
    deviations = pd.read_csv(pipeline / "tables" / "sensitivity_trajectories.csv")
    assert len(deviations) == len(plan.runs) * len(plan.personalities)
    for personality in plan.personalities:
        for study, scenario in plan.runs:
            record = json.loads((pipeline / "results" / "sensitivity" / personality.name / study / scenario
                                 / "provenance.json").read_text())["numeric"]
            assert record["personality"] == personality.name
            # Snakemake sets the thread counts of every job; the personality's own settings win
            assert {key: record["env"].get(key) for key in personality.env} == dict(personality.env)
