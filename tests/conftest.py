"""Shared fixtures. ``pipeline`` builds the results with Snakemake once per session."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def pipeline(root: Path) -> Path:
    """Run ``snakemake all`` (up-to-date outputs are kept, stale ones rebuilt) and return the root.

    The claim tests then read freshly produced results; a failing pipeline fails them.
    """
    command = [sys.executable, "-m", "snakemake", "--cores", "all", "all"]
    completed = subprocess.run(command, cwd=root, capture_output=True, text=True)
    if completed.returncode != 0:
        pytest.fail("snakemake all failed:\n" + completed.stdout[-3000:] + completed.stderr[-3000:])
    return root
