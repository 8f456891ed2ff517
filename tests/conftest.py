"""Shared fixtures. ``pipeline`` builds the results with Snakemake once per session."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import settings

# Deterministic property tests with no per-example deadline: CI machines are shared and slow
# at times, and a timing limit is not a behaviour we test.
settings.register_profile("mamp", deadline=None, derandomize=True, max_examples=60)
settings.load_profile("mamp")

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


def pytest_collection_modifyitems(config, items):
    """Tests of a pending study that need pipeline results are skipped, with the reason shown.

    A pending study (mamp.studies.PENDING_STUDIES) is not in `snakemake all`, so its results
    do not exist; its other tests run as usual.
    """
    from mamp.studies import PENDING_STUDIES

    for item in items:
        study = next((s for s in PENDING_STUDIES if item.fspath.basename.startswith(f"test_{s}")), None)
        if study and "pipeline" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.skip(
                reason=f"pending study {study} is not in the pipeline yet (paper/pending/README.md)"))
