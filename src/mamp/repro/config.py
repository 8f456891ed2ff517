"""Load the workflow configuration and validate it against its JSON schema.

The same schema is applied by the Snakefile (``snakemake.utils.validate``) and by the
command-line entry point, so a misspelled key or a value of the wrong type is rejected
before anything runs, whichever way the pipeline is started.
"""

from __future__ import annotations

import copy
import hashlib
import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from mamp.repro import paths
from mamp.repro.errors import ConfigError


def load_yaml(path: Path) -> Any:
    with open(path, encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def validation_errors(config: Mapping[str, Any], schema: Mapping[str, Any]) -> list[str]:
    """Every schema violation as ``'<path>: <message>'``, sorted by path."""
    validator = jsonschema.Draft202012Validator(schema)
    messages = []
    for error in validator.iter_errors(config):
        where = "/".join(str(part) for part in error.absolute_path) or "<top>"
        messages.append(f"{where}: {error.message}")
    return sorted(messages)


def validate(config: Mapping[str, Any], schema: Mapping[str, Any]) -> None:
    """Raise :class:`ConfigError` listing every violation of ``schema``."""
    errors = validation_errors(config, schema)
    if errors:
        raise ConfigError("configuration does not match the schema:\n  " + "\n  ".join(errors))


def load_config(path: Path | None = None, schema_path: Path | None = None) -> dict[str, Any]:
    """The validated configuration (``workflow/config/config.yaml`` by default)."""
    config = load_yaml(path or paths.config_file())
    if not isinstance(config, dict):
        raise ConfigError(f"{path}: the configuration must be a mapping")
    validate(config, load_yaml(schema_path or paths.schema_file()))
    return config


def scenario_params(config: Mapping[str, Any], study: str, scenario: str) -> dict[str, Any]:
    """A deep copy of ``config[study]['scenarios'][scenario]``, with a clear error if absent."""
    if study not in config:
        raise ConfigError(f"unknown study {study!r}; the config has {sorted(config)}")
    scenarios = config[study].get("scenarios", {})
    if scenario not in scenarios:
        raise ConfigError(
            f"unknown scenario {scenario!r} of study {study!r}; known: {sorted(scenarios)}"
        )
    return copy.deepcopy(scenarios[scenario])


def apply_overrides(params: dict[str, Any], overrides: Mapping[str, Any]) -> dict[str, Any]:
    """Return ``params`` with ``overrides`` applied; dotted keys reach nested mappings.

    Unknown keys are rejected, so a typo never silently leaves a parameter unchanged.
    """
    updated = copy.deepcopy(params)
    for dotted, value in overrides.items():
        target = updated
        *parents, leaf = dotted.split(".")
        for key in parents:
            if not isinstance(target.get(key), dict):
                raise ConfigError(f"unknown parameter {dotted!r}; known: {sorted(target)}")
            target = target[key]
        if leaf not in target:
            raise ConfigError(f"unknown parameter {dotted!r}; known: {sorted(target)}")
        target[leaf] = value
    return updated


def params_hash(params: Mapping[str, Any]) -> str:
    """A short stable hash of a parameter mapping (sorted JSON), for provenance and reruns."""
    text = json.dumps(params, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]
