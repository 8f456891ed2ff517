"""Shared fixtures. ``pipeline`` builds the results with Snakemake once per session."""

from __future__ import annotations

import contextlib
import fcntl
import subprocess
import sys
from collections.abc import Callable, Iterator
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


@contextlib.contextmanager
def repository_lock(root: Path) -> Iterator[None]:
    """One Snakemake run in this repository at a time: pytest-xdist workers share its .snakemake/ lock."""
    path = root / ".snakemake" / "pytest-workers.lock"
    path.parent.mkdir(exist_ok=True)
    with open(path, "w") as handle:   # closing the file releases the lock
        fcntl.flock(handle, fcntl.LOCK_EX)
        yield


def snakemake_in_repository(root: Path, *args: str) -> subprocess.CompletedProcess:
    """``snakemake <args>`` in the repository, waiting for any other worker's run there to end."""
    with repository_lock(root):
        return subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=root, capture_output=True, text=True)


@pytest.fixture(scope="session")
def repo_snakemake(root: Path) -> Callable[..., subprocess.CompletedProcess]:
    """Run Snakemake in the repository (serialized across pytest-xdist workers)."""
    return lambda *args: snakemake_in_repository(root, *args)


@pytest.fixture(scope="session")
def pipeline(root: Path) -> Path:
    """Run ``snakemake all`` (up-to-date outputs are kept, stale ones rebuilt) and return the root.

    The claim tests then read freshly produced results; a failing pipeline fails them. ``make test``
    runs the pipeline before pytest, alone (its timing jobs claim the machine), so here it finds
    every output up to date; under pytest-xdist each worker checks that, one after the other.
    """
    completed = snakemake_in_repository(root, "--cores", "all", "all")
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
