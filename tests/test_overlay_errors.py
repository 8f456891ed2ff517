"""A bad key in a Snakemake config overlay is the error `mamp run` gives, not jsonschema's dump of the schema."""

import copy
import json

import pytest
import yaml

from mamp.cli import main
from mamp.repro import paths
from mamp.repro.config import load_config, load_yaml, scenario_params, validate_workflow
from mamp.repro.errors import ConfigError

OVERLAY = "nmpc_pose:\n  scenarios:\n    m1:\n      bogus_key: 1\n"


@pytest.fixture(scope="module")
def schema():
    return load_yaml(paths.schema_file())


def cli_error(study: str, scenario: str, params: dict, tmp_path, capsys) -> str:
    """What `mamp run` prints (after ``mamp: error: ``) for a scenario with these parameters."""
    assert main(["run", study, scenario, "--params-json", json.dumps(params), "--outdir", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("mamp: error: ") and not any(tmp_path.iterdir())
    return err.removeprefix("mamp: error: ").rstrip("\n")


def test_an_unknown_key_in_an_overlay_is_the_cli_error(tmp_path, capsys, repo_snakemake):
    """`snakemake -n --configfile overlay.yaml` (a dry run: nothing is written but .snakemake/) stops at the
    Snakefile's validation with the message of `mamp run`, naming the study, scenario and key."""
    expected = cli_error("nmpc_pose", "m1", {**scenario_params(load_config(), "nmpc_pose", "m1"), "bogus_key": 1},
                         tmp_path, capsys)
    assert expected.startswith("nmpc_pose/m1: parameters do not match the schema:") and "'bogus_key'" in expected
    overlay = tmp_path / "overlay.yaml"
    overlay.write_text(OVERLAY)
    done = repo_snakemake("-n", "--configfile", str(overlay))
    out = done.stdout + done.stderr
    assert done.returncode != 0
    assert expected in out
    error = out[out.index("WorkflowError"):].splitlines()
    assert len(error) < 15 and "Failed validating" not in out, out


def test_a_yaml_1_1_string_names_the_scenario_and_key(schema):
    """Snakemake reads an overlay's 5e-1 as a string: the error names consensus/regulation_fast and gain."""
    config = load_yaml(paths.config_file())
    config["consensus"]["scenarios"]["regulation_fast"]["gain"] = "5e-1"
    with pytest.raises(ConfigError, match=r"^consensus/regulation_fast: parameters do not match the schema:\n  "
                                          r"gain: '5e-1' is not of type 'number'$"):
        validate_workflow(config, schema)


def test_errors_outside_the_scenarios_are_listed_as_before(schema):
    config = load_yaml(paths.config_file())
    assert validate_workflow(copy.deepcopy(config), schema) is None
    config["tier"] = 5
    with pytest.raises(ConfigError, match=r"^configuration does not match the schema:\n  tier: 5 is not of type"):
        validate_workflow(config, schema)


def test_snakemake_reads_the_shipped_config_as_valid(schema):
    """The Snakefile validates the config as Snakemake loads it (YAML 1.1): the shipped one passes."""
    assert validate_workflow(yaml.safe_load(paths.config_file().read_text()), schema) is None
