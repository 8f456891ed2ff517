"""Shared fixtures. ``pipeline`` builds the results with Snakemake once per session."""

from __future__ import annotations

import contextlib
import fcntl
import os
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

# The tier of the pipeline the tests read (`make test`: MAMP_TIER=quick; default all, every study): the
# `pipeline` fixture builds it, and tests that read the saved results of a study it leaves out are skipped
# with the reason shown (config: tier, tiers; `make test-all` runs every study).
TIER = os.environ.get("MAMP_TIER", "all")
TIER_CONFIG = () if TIER == "all" else ("--config", f"tier={TIER}")


def tier_studies() -> tuple[str, ...]:
    from mamp.repro.config import load_config
    from mamp.studies import tier_studies as studies_of

    return studies_of(load_config(ROOT / "workflow" / "config" / "config.yaml"), TIER)


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def built_studies() -> tuple[str, ...]:
    """The studies the `pipeline` fixture builds: those of the tests' tier (MAMP_TIER, default all)."""
    return tier_studies()


@contextlib.contextmanager
def repository_lock(root: Path) -> Iterator[None]:
    """One Snakemake run in this repository at a time: pytest-xdist workers share its .snakemake/ lock."""
    path = root / ".snakemake" / "pytest-workers.lock"
    path.parent.mkdir(exist_ok=True)
    with open(path, "w") as handle:   # closing the file releases the lock
        fcntl.flock(handle, fcntl.LOCK_EX)
        yield


def snakemake_in_repository(root: Path, *args: str) -> subprocess.CompletedProcess:
    """``snakemake <args>`` in the repository (in the tests' tier), waiting for any other worker's run there to end."""
    with repository_lock(root):
        return subprocess.run([sys.executable, "-m", "snakemake", *args, *TIER_CONFIG], cwd=root,
                              capture_output=True, text=True)


@pytest.fixture(scope="session")
def repo_snakemake(root: Path) -> Callable[..., subprocess.CompletedProcess]:
    """Run Snakemake in the repository (serialized across pytest-xdist workers)."""
    return lambda *args: snakemake_in_repository(root, *args)


@pytest.fixture(scope="session")
def pipeline(root: Path) -> Path:
    """Run ``snakemake all`` in the tests' tier (up-to-date outputs are kept, stale ones rebuilt) and return the root.

    The claim tests then read freshly produced results; a failing pipeline fails them. ``make test``
    runs the pipeline before pytest, alone (its timing jobs claim the machine), so here it finds
    every output up to date; under pytest-xdist each worker checks that, one after the other.
    """
    completed = snakemake_in_repository(root, "--cores", "all", "all")
    if completed.returncode != 0:
        pytest.fail("snakemake all failed:\n" + completed.stdout[-3000:] + completed.stderr[-3000:])
    return root


def study_a_test_reads(item) -> str | None:
    """The study whose saved results a test reads: its file's (``test_<study>...``), its ``study`` marker's, or
    the study of its ``claim`` (one that reads its study's runs) or of the figure or table its ``name`` is."""
    from mamp.repro.claims import Claim, reads_study_runs
    from mamp.studies import PENDING_STUDIES, STUDY_MODULES, find_figure, find_table

    if (marker := item.get_closest_marker("study")) is not None:
        return marker.args[0]
    params = getattr(getattr(item, "callspec", None), "params", {})
    if isinstance(claim := params.get("claim"), Claim):
        return claim.study if reads_study_runs(claim) else None
    if isinstance(name := params.get("name"), str):
        for find in (find_figure, find_table):
            try:
                return find(name)[0].id
            except KeyError:
                pass
    return next((s for s in sorted({**STUDY_MODULES, **PENDING_STUDIES}, key=len, reverse=True)
                 if item.fspath.basename.startswith(f"test_{s}")), None)


def pytest_collection_modifyitems(config, items):
    """Tests that need pipeline results of a pending study, or of a study the tier leaves out, are skipped,
    with the reason shown.

    A pending study (mamp.studies.PENDING_STUDIES) is not in `snakemake all`, so its results
    do not exist; its other tests run as usual. A study outside the tests' tier (MAMP_TIER) is not built
    by the `pipeline` fixture: its unit tests run, the tests of its saved results do not.
    """
    from mamp.studies import PENDING_STUDIES

    built = tier_studies()
    for item in items:
        if "pipeline" not in getattr(item, "fixturenames", ()) or (study := study_a_test_reads(item)) is None:
            continue
        if study in PENDING_STUDIES:
            item.add_marker(pytest.mark.skip(
                reason=f"pending study {study} is not in the pipeline yet (paper/pending/README.md)"))
        elif study not in built:
            item.add_marker(pytest.mark.skip(
                reason=f"{study} is not in tier {TIER} (MAMP_TIER): make test-all builds its results"))
