"""Load the workflow configuration and validate it against its JSON schema.

The same schema is applied by the Snakefile (:func:`validate_workflow`) and by the
command-line entry point, so a misspelled key or a value of the wrong type is rejected
before anything runs, whichever way the pipeline is started, with the same message.
"""

from __future__ import annotations

import copy
import difflib
import hashlib
import json
import math
import re
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from mamp.repro import paths
from mamp.repro.errors import ConfigError


_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml's parser when PyYAML has it (5x faster)


class Yaml12Loader(_SafeLoader):
    """PyYAML's safe loader with the scalars of YAML 1.2's core schema.

    PyYAML resolves plain scalars by YAML 1.1, where ``5e-1`` and ``1e-8`` are strings
    (a float needs a dot), ``yes``/``no``/``on``/``off`` are booleans, ``0755`` is octal and ``2026-01-01`` a date.
    Here, as in YAML 1.2: a float is ``[-+]?(.d+|d+(.d*)?)([eE][-+]?d+)?`` (or ``.inf``,
    ``.nan``), an integer ``[-+]?d+`` (``0o``/``0x`` too), a boolean only ``true``/``false``, no dates.
    Merge keys (``<<``) and anchors keep working.
    """


def _core_schema_resolvers() -> dict[str | None, list[tuple[str, re.Pattern[str]]]]:
    dropped = {"tag:yaml.org,2002:bool", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float",
               "tag:yaml.org,2002:timestamp"}  # YAML 1.2 has no implicit dates
    resolvers = {first: [(tag, regexp) for tag, regexp in entries if tag not in dropped]
                 for first, entries in yaml.SafeLoader.yaml_implicit_resolvers.items()}
    core = (
        ("tag:yaml.org,2002:bool", r"^(?:true|True|TRUE|false|False|FALSE)$", "tTfF"),
        ("tag:yaml.org,2002:int", r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$", "-+0123456789"),
        ("tag:yaml.org,2002:float", r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
                                    r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$", "-+.0123456789"),
    )
    for tag, pattern, first in core:
        for char in first:
            resolvers.setdefault(char, []).append((tag, re.compile(pattern)))
    return resolvers


def _construct_int(loader: _SafeLoader, node: yaml.ScalarNode) -> int:
    text = loader.construct_scalar(node)
    if text.startswith("0o"):
        return int(text[2:], 8)
    return int(text, 0) if text.startswith("0x") else int(text, 10)


def _construct_float(loader: _SafeLoader, node: yaml.ScalarNode) -> float:
    text = loader.construct_scalar(node).lower()
    if text.endswith(".inf"):
        return -math.inf if text.startswith("-") else math.inf
    return math.nan if text == ".nan" else float(text)


Yaml12Loader.yaml_implicit_resolvers = _core_schema_resolvers()
Yaml12Loader.add_constructor("tag:yaml.org,2002:int", _construct_int)
Yaml12Loader.add_constructor("tag:yaml.org,2002:float", _construct_float)


def parse_yaml(text: str) -> Any:
    """A YAML document (or one value, ``5e-1``, ``[1, 2e-3]``) read with YAML 1.2's core schema."""
    return yaml.load(text, Loader=Yaml12Loader)  # noqa: S506 (a SafeLoader subclass)


def load_yaml(path: Path) -> Any:
    """A YAML file, read with YAML 1.2's core schema (:class:`Yaml12Loader`)."""
    with open(path, encoding="utf-8") as handle:
        return yaml.load(handle, Loader=Yaml12Loader)  # noqa: S506 (a SafeLoader subclass)


def validation_errors(config: Mapping[str, Any], schema: Mapping[str, Any], separator: str = "/") -> list[str]:
    """Every schema violation as ``'<path>: <message>'``, sorted by path (its keys joined by ``separator``)."""
    validator = jsonschema.Draft202012Validator(schema)
    messages = []
    for error in validator.iter_errors(config):
        where = separator.join(str(part) for part in error.absolute_path) or "<top>"
        messages.append(f"{where}: {error.message}")
    return sorted(messages)


def validate(config: Mapping[str, Any], schema: Mapping[str, Any]) -> None:
    """Raise :class:`ConfigError` listing every violation of ``schema``."""
    errors = validation_errors(config, schema)
    if errors:
        raise ConfigError("configuration does not match the schema:\n  " + "\n  ".join(errors))


def load_config(path: Path | None = None, schema_path: Path | None = None) -> dict[str, Any]:
    """The validated configuration (``workflow/config/config.yaml`` by default).

    Raises
    ------
    ConfigError
        When the file is missing (outside a project: set ``MAMP_ROOT``), is not a mapping, or breaks the schema.
    """
    path = path or paths.config_file()
    if not path.is_file():
        raise ConfigError(f"no configuration at {path}: run mamp inside the project (the folder with the Snakefile) "
                          "or set MAMP_ROOT to it")
    config = load_yaml(path)
    if not isinstance(config, dict):
        raise ConfigError(f"{path}: the configuration must be a mapping")
    validate(config, load_yaml(schema_path or paths.schema_file()))
    return config


def scenario_schema(schema: Mapping[str, Any], study: str) -> dict[str, Any]:
    """The schema one scenario of ``study`` must match (with the ``$defs`` it refers to)."""
    try:
        entry = schema["properties"][study]["properties"]["scenarios"]["additionalProperties"]
    except (KeyError, TypeError):
        raise ConfigError(f"the schema has no scenarios of study {study!r}") from None
    return {**entry, "$defs": schema.get("$defs", {})}


def validate_scenario(study: str, scenario: str, params: Mapping[str, Any],
                      schema: Mapping[str, Any] | None = None) -> None:
    """Raise :class:`ConfigError` naming every key of ``params`` that breaks the scenario schema.

    Used on a scenario after ``--set`` overrides (and on ``--params-json``), so a value of the
    wrong type is an error naming its key, not a traceback from deep inside a simulation.
    """
    schema = schema if schema is not None else load_yaml(paths.schema_file())
    errors = validation_errors(params, scenario_schema(schema, study), separator=".")  # the keys --set takes
    if errors:
        raise ConfigError(f"{study}/{scenario}: parameters do not match the schema:\n  " + "\n  ".join(errors))


def validate_workflow(config: Mapping[str, Any], schema: Mapping[str, Any]) -> None:
    """The Snakefile's check of its merged config (config.yaml and any ``--configfile`` overlay).

    A scenario that breaks the schema raises what ``mamp run`` raises (:func:`validate_scenario`:
    study/scenario, then each bad key), not jsonschema's dump of the schema; any other
    violation raises as :func:`validate` does.
    """
    studies = config_studies(config)
    errors = jsonschema.Draft202012Validator(schema).iter_errors(config)
    for path in sorted((tuple(error.absolute_path) for error in errors), key=lambda p: [str(k) for k in p]):
        if len(path) >= 3 and path[0] in studies and path[1] == "scenarios":
            study, scenario = path[0], path[2]
            validate_scenario(study, str(scenario), config[study]["scenarios"][scenario], schema)
    validate(config, schema)


def config_studies(config: Mapping[str, Any]) -> list[str]:
    """The studies of a config: its top-level entries that have scenarios (not ``tier``, ``campaigns``, ...)."""
    return sorted(k for k, v in config.items() if isinstance(v, Mapping) and "scenarios" in v)


def did_you_mean(name: str, known: Iterable[str]) -> str:
    """``" (did you mean 'x'?)"`` for the closest known name, or ``""``."""
    close = difflib.get_close_matches(name, list(known), n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def scenario_params(config: Mapping[str, Any], study: str, scenario: str) -> dict[str, Any]:
    """A deep copy of ``config[study]['scenarios'][scenario]``, with a clear error if absent."""
    studies = config_studies(config)
    if study not in studies:
        raise ConfigError(f"unknown study {study!r}{did_you_mean(study, studies)}; the studies are {studies}")
    scenarios = config[study].get("scenarios", {})
    if scenario not in scenarios:
        raise ConfigError(f"unknown scenario {scenario!r} of study {study!r}{did_you_mean(scenario, scenarios)}; "
                          f"known: {sorted(scenarios)}")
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
