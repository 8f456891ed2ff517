"""Provenance sidecars: which code, packages and parameters produced a result.

Written next to each result (``provenance.json``), never passed as rule params, so a
new commit does not rerun the pipeline.
"""

from __future__ import annotations

import platform
import subprocess
import sys
from collections.abc import Mapping
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path
from typing import Any

from mamp.repro import paths
from mamp.repro.config import params_hash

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
