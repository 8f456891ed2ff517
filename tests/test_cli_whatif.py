"""What-if runs from the command line: --set values (YAML 1.2), schema validation of the overridden
scenario, the results layout that run --outdir writes and figure/claims --results read."""

import json

import numpy as np
import pandas as pd
import pytest

from mamp.cli import main, parse_overrides
from mamp.repro import paths
from mamp.repro.config import (
    apply_overrides,
    load_config,
    load_yaml,
    params_hash,
    parse_yaml,
    scenario_params,
    validate_scenario,
)
from mamp.repro.errors import ConfigError, MampError


@pytest.mark.parametrize(("text", "value"), [
    ("5e-1", 0.5), ("1e-8", 1e-8), ("1.0e-8", 1e-8), ("-2E+3", -2000.0), (".5", 0.5), ("3.", 3.0),
    ("15", 15), ("0x10", 16), ("0o17", 15), ("true", True), (".inf", float("inf")),
    ("[1e-3, 2]", [0.001, 2]), ("{rtol: 1e-9}", {"rtol": 1e-9}),
])
def test_values_are_read_as_yaml_1_2(text, value):
    parsed = parse_yaml(text)
    assert parsed == value and type(parsed) is type(value)


@pytest.mark.parametrize("text", ["yes", "off", "1_000", "2026-01-01", "abc", "1e"])
def test_yaml_1_1_only_forms_stay_strings(text):
    assert parse_yaml(text) == text


def test_set_parses_exponent_floats_and_dotted_keys():
    assert parse_overrides(["gain=5e-1", "integrator.rtol=1e-8"]) == {"gain": 0.5, "integrator.rtol": 1e-8}
    with pytest.raises(MampError, match="--set expects key=value"):
        parse_overrides(["gain"])
    with pytest.raises(MampError, match="--set gain: cannot read"):
        parse_overrides(["gain=[1, 2"])


def test_config_files_are_read_as_yaml_1_2(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("a: 1e-8\nb: yes\nbase: &b {x: 5e-1}\nc:\n  <<: *b\n  y: 2\n")
    assert load_yaml(path) == {"a": 1e-8, "b": "yes", "base": {"x": 0.5}, "c": {"x": 0.5, "y": 2}}


def test_d_min_override_is_a_number_that_passes_the_schema():
    params = apply_overrides(scenario_params(load_config(), "nmpc_pose", "m1"), parse_overrides(["d_min_m=3e-1"]))
    assert params["d_min_m"] == 0.3 and isinstance(params["d_min_m"], float)
    validate_scenario("nmpc_pose", "m1", params)
    with pytest.raises(ConfigError, match=r"nmpc_pose/m1: parameters do not match the schema:\n  "
                                          r"d_min_m: '3e-1' is not of type 'number'"):
        validate_scenario("nmpc_pose", "m1", {**params, "d_min_m": "3e-1"})


@pytest.mark.parametrize(("study", "scenario", "item", "message"), [
    ("consensus", "regulation_fast", "integrator.rtol=fast", "integrator.rtol: 'fast' is not of type 'number'"),
    ("consensus", "regulation_fast", "n_segments=2.5", "n_segments: 2.5 is not of type 'integer'"),
    ("nmpc_pose", "m1", "d_min_m=abc", "d_min_m: 'abc' is not of type 'number'"),
    ("nmpc_pose", "m1", "plant=rk5", "plant: 'rk5' is not one of"),
])
def test_a_wrong_type_is_an_error_naming_the_key_before_anything_runs(study, scenario, item, message, tmp_path, capsys):
    assert main(["run", study, scenario, "--set", item, "--outdir", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert f"mamp: error: {study}/{scenario}: parameters do not match the schema" in err and message in err
    assert "Traceback" not in err and not any(tmp_path.iterdir())


def test_params_json_is_validated_too(tmp_path, capsys):
    params = scenario_params(load_config(), "consensus", "regulation_fast")
    bad = json.dumps({**params, "gain": "5e-1"})
    assert main(["run", "consensus", "regulation_fast", "--params-json", bad, "--outdir", str(tmp_path)]) == 2
    assert "gain: '5e-1' is not of type 'number'" in capsys.readouterr().err


def test_params_json_reads_a_file_and_refuses_what_is_neither_json_nor_a_file(tmp_path, capsys):
    params = scenario_params(load_config(), "consensus", "regulation_fast")
    source = tmp_path / "params.json"
    source.write_text(json.dumps({**params, "gain": "5e-1"}))
    assert main(["run", "consensus", "regulation_fast", "--params-json", str(source), "--outdir", str(tmp_path)]) == 2
    assert "gain: '5e-1' is not of type 'number'" in capsys.readouterr().err
    missing = str(tmp_path / "no_such.json")
    assert main(["run", "consensus", "regulation_fast", "--params-json", missing, "--outdir", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "--params-json is neither a JSON object nor a file holding one" in err and "Traceback" not in err


@pytest.fixture(scope="module")
def whatif(tmp_path_factory):
    """A results root with one changed run: regulation_fast at K = 5e-1 for 15 s."""
    root = tmp_path_factory.mktemp("whatif")
    code = main(["run", "consensus", "regulation_fast", "--set", "gain=5e-1", "--set", "duration_s=15",
                 "--set", "integrator.rtol=1e-8", "--outdir", str(root)])
    assert code == 0
    return root


def test_run_writes_the_results_layout_and_records_numbers(whatif):
    folder = whatif / "consensus" / "regulation_fast"
    assert sorted(p.name for p in folder.iterdir()) == sorted(paths.RESULT_FILES)
    provenance = json.loads((folder / "provenance.json").read_text())
    assert provenance["overrides"] == {"gain": 0.5, "duration_s": 15, "integrator.rtol": 1e-8}
    assert provenance["params"]["gain"] == 0.5 and provenance["params"]["integrator"]["rtol"] == 1e-8
    assert provenance["params_hash"] == params_hash(provenance["params"])
    assert json.loads((folder / "metrics.json").read_text())["gain"] == 0.5


def test_figure_reads_what_run_wrote_and_writes_beside_it(whatif, capsys):
    project_png = paths.figure_file("fig_2_5", "png")
    before = project_png.stat().st_mtime_ns if project_png.exists() else None
    assert main(["figure", "fig_2_5", "--results", str(whatif)]) == 0
    captured = capsys.readouterr()
    for suffix in ("pdf", "png", "csv"):
        assert str(whatif / "figures" / f"fig_2_5.{suffix}") in captured.out
    assert "consensus/regulation_fast was run with other parameters" in captured.err
    assert "gain = 0.5 (registered 0.764)" in captured.err
    data = pd.read_csv(whatif / "figures" / "fig_2_5.csv")
    assert np.isclose(data["t_s"].max(), 15.0)          # the changed run, not the registered 60 s one
    after = project_png.stat().st_mtime_ns if project_png.exists() else None
    assert after == before                               # the registered figure is untouched


def test_figure_names_the_missing_scenarios_and_the_command(whatif, capsys):
    assert main(["figure", "fig_2_6", "--results", str(whatif)]) == 2
    err = capsys.readouterr().err
    assert f"{whatif} has no results of consensus/regulation_slow" in err
    assert f"python -m mamp run consensus regulation_slow --outdir {whatif}" in err
