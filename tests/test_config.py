"""The schema rejects misspelled keys and wrong types before anything runs."""

import copy

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from mamp.repro import paths
from mamp.repro.config import apply_overrides, load_config, load_yaml, params_hash, validation_errors
from mamp.repro.errors import ConfigError


@pytest.fixture(scope="module")
def config():
    return load_yaml(paths.config_file())


@pytest.fixture(scope="module")
def schema():
    return load_yaml(paths.schema_file())


def test_the_shipped_config_is_valid(config, schema):
    assert validation_errors(config, schema) == []


@pytest.mark.parametrize(("path", "value", "pattern"), [
    (("regulation_slow", "gian"), 0.1, "'gian' was unexpected"),
    (("regulation_slow", "gain"), "fast", "'fast' is not of type 'number'"),
    (("regulation_slow", "gain"), -0.1, "less than or equal to the minimum of 0"),
    (("regulation_slow", "n_segments"), 2.5, "is not of type 'integer'"),
    (("asu", "letters", "heigth_m"), 0.04, "'heigth_m' was unexpected"),
    (("rate_sweep", "kind"), "sweep", "is not one of"),
])
def test_schema_errors_name_the_key(config, schema, path, value, pattern):
    broken = copy.deepcopy(config)
    node = broken["consensus"]["scenarios"]
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    errors = validation_errors(broken, schema)
    assert any(pattern in e for e in errors), errors
    with pytest.raises(WorkflowError):
        validate(broken, str(paths.schema_file()))


def test_snakemake_refuses_a_misspelled_config_before_running(tmp_path, repo_snakemake, config):
    broken = copy.deepcopy(config)
    broken["consensus"]["scenarios"]["regulation_fast"]["gian"] = 1.0
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(broken))
    completed = repo_snakemake("-n", "fig_2_5", "--configfile", str(bad))
    assert completed.returncode != 0
    assert "gian" in completed.stdout + completed.stderr


def test_load_config_raises_config_error(tmp_path, config):
    broken = copy.deepcopy(config)
    broken["consensus"]["scenarios"]["asu"]["gain"] = "x"
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(broken))
    with pytest.raises(ConfigError, match="asu/gain"):
        load_config(bad)


def test_overrides_reach_nested_keys_and_reject_unknown_ones():
    params = {"gain": 1.0, "letters": {"height_m": 0.04}}
    assert apply_overrides(params, {"letters.height_m": 0.05})["letters"]["height_m"] == 0.05
    assert params["letters"]["height_m"] == 0.04  # the input is not mutated
    with pytest.raises(ConfigError, match="gian"):
        apply_overrides(params, {"gian": 2.0})
    with pytest.raises(ConfigError, match="letters.width"):
        apply_overrides(params, {"letters.width": 2.0})


def test_params_hash_is_stable_and_sensitive():
    assert params_hash({"a": 1, "b": 2}) == params_hash({"b": 2, "a": 1})
    assert params_hash({"a": 1}) != params_hash({"a": 2})
