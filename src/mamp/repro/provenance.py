"""Provenance sidecars: which code, packages and parameters produced a result.

Written next to each result (``provenance.json``), never passed as rule params, so a
new commit does not rerun the pipeline.
"""

from __future__ import annotations

import json
import math
import platform
import subprocess
import sys
from collections.abc import Callable, Mapping
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path
from typing import Any

from mamp.repro import paths
from mamp.repro.config import load_config, params_hash

TRACKED_PACKAGES = (
    "mamp", "numpy", "scipy", "pandas", "matplotlib", "snakemake", "casadi", "cvxpy",
    "torch", "jupytext",
)


def package_versions(names: tuple[str, ...] = TRACKED_PACKAGES) -> dict[str, str]:
    versions = {}
    for name in names:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def git_revision(root: Path | None = None) -> str:
    """``HEAD``'s hash, with ``-dirty`` when the work tree has changes; ``unknown`` outside git."""
    root = root or paths.project_root()
    try:
        head = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=root, capture_output=True, text=True, check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head + ("-dirty" if dirty else "")


def provenance_record(study: str, scenario: str, params: Mapping[str, Any]) -> dict[str, Any]:
    """The sidecar of one scenario run."""
    return {
        "study": study,
        "scenario": scenario,
        "params": dict(params),
        "params_hash": params_hash(params),
        "git_revision": git_revision(),
        "packages": package_versions(),
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "created_utc": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }


def read_provenance(folder: Path) -> dict[str, Any] | None:
    """The ``provenance.json`` of one scenario folder, or None when there is none."""
    path = folder / "provenance.json"
    if not path.is_file():
        return None
    record = json.loads(path.read_text(encoding="utf-8"))
    return record if isinstance(record, dict) else None


def elapsed_seconds(folder: Path) -> float | None:
    """The wall time of the last run saved in ``folder`` (``elapsed_s`` of its ``provenance.json``), or None
    when there is no provenance, or it predates the record, or the value is not a finite non-negative number."""
    record = read_provenance(folder)
    value = record.get("elapsed_s") if record else None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
        return None
    return float(value)


def format_duration(seconds: float | None) -> str:
    """``"unknown"`` for None, else a short human duration: ``0.4 s``, ``12 s``, ``3 min 05 s``, ``1 h 02 min``."""
    if seconds is None:
        return "unknown"
    if seconds < 10:
        return f"{seconds:.1f} s"
    whole = int(round(seconds))
    if whole < 60:
        return f"{whole} s"
    if whole < 3600:
        return f"{whole // 60} min {whole % 60:02d} s"
    return f"{whole // 3600} h {whole % 3600 // 60:02d} min"


def flat_params(params: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested parameters as ``{dotted.key: value}`` (the keys ``--set`` takes)."""
    flat: dict[str, Any] = {}
    for key, value in params.items():
        if isinstance(value, Mapping):
            flat.update(flat_params(value, f"{prefix}{key}."))
        else:
            flat[f"{prefix}{key}"] = value
    return flat


def params_difference(run: Mapping[str, Any], registered: Mapping[str, Any], limit: int = 4) -> str:
    """The dotted keys whose values differ, ``key = run (registered value)``, at most ``limit`` of them."""
    a, b = flat_params(run), flat_params(registered)
    keys = sorted(k for k in set(a) | set(b) if json.dumps(a.get(k), default=str) != json.dumps(b.get(k), default=str))
    shown = [f"{k} = {a.get(k, '<absent>')!r} (registered {b.get(k, '<absent>')!r})" for k in keys[:limit]]
    return ", ".join(shown) + (f" and {len(keys) - limit} more" if len(keys) > limit else "")


def applicability_reason(folder: Path, registered: Mapping[str, Any]) -> str:
    """Why the run in ``folder`` does not apply to the registered scenario ("" when it does).

    It applies when its ``provenance.json`` records the parameter hash of ``registered``
    (:func:`mamp.repro.config.params_hash`): the run used the registered parameters.
    """
    record = read_provenance(folder)
    if record is None:
        has_run = (folder / "metrics.json").is_file()
        return (f"{folder} has no provenance.json: the parameters of the run are unknown" if has_run
                else f"not run: {folder} has no results")
    wanted = params_hash(registered)
    if record.get("params_hash") == wanted:
        return ""
    study_scenario = "/".join(folder.parts[-2:])
    difference = params_difference(record.get("params") or {}, registered)
    return (f"{study_scenario} was run with other parameters than the registered scenario "
            f"(params_hash {record.get('params_hash')} != {wanted}" + (f"; {difference}" if difference else "") + ")")


def run_applicability(results_root: Path | None = None,
                      config: Mapping[str, Any] | None = None) -> Callable[[str, str], str]:
    """A function ``(study, scenario) -> reason`` ("" when ``<results_root>/<study>/<scenario>`` was run
    with the registered parameters of ``config``, by default the validated ``workflow/config/config.yaml``).

    The claims were written for the registered scenarios: :func:`mamp.repro.claims.claims_table` marks a
    claim on a run that does not apply ``not-applicable`` instead of judging it.
    """
    base = results_root or paths.results_dir()
    registered_config = config if config is not None else load_config()
    cache: dict[tuple[str, str], str] = {}

    def reason(study: str, scenario: str) -> str:
        if (study, scenario) not in cache and scenario.startswith("campaign."):   # mamp.repro.claims.CAMPAIGN_PREFIX
            name = scenario[len("campaign."):]
            entry = registered_config.get("campaigns", {}).get(name)
            if entry is None or entry.get("study") != study:
                cache[(study, scenario)] = f"{name} is not a campaign of study {study} in the registered config"
            else:
                cache[(study, scenario)] = applicability_reason(base / "campaigns" / name, entry)
        if (study, scenario) not in cache:
            scenarios = registered_config.get(study, {}).get("scenarios", {})
            if scenario not in scenarios:
                cache[(study, scenario)] = f"{study}/{scenario} is not a scenario of the registered config"
            else:
                cache[(study, scenario)] = applicability_reason(base / study / scenario, scenarios[scenario])
        return cache[(study, scenario)]

    return reason
