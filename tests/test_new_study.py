"""``mamp new-study``: a study written from the template into a copy of this repository passes its own tests and
the registry's, runs, and has its named targets, so the template cannot rot; bad requests are refused by message
before anything is written."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from mamp.repro.errors import MampError
from mamp.repro.newstudy import NewStudy, check_new

STUDY = "template_check"
COPIED = ("Snakefile", "pyproject.toml", "workflow", "src", "paper", "tests")
GENERATED = shutil.ignore_patterns(".git", "results", "figures", "tables", "logs", ".snakemake", "__pycache__",
                                   ".pytest_cache", ".hypothesis", "report.html", "*.egg-info")


def run(copy: Path, *args: str, timeout: int = 600) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("MAMP_ROOT", "PYTHONPATH")}
    env["PYTHONPATH"] = str(copy / "src")  # the copy's package, not this checkout's
    done = subprocess.run([sys.executable, *args], cwd=copy, env=env, capture_output=True, text=True,
                          timeout=timeout)
    assert done.returncode == 0, f"{' '.join(args)}:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


@pytest.fixture(scope="module")
def project(root, tmp_path_factory) -> Path:
    """A copy of this repository's sources with the study ``template_check`` (Sec. 9.1) added by the command."""
    copy = tmp_path_factory.mktemp("new_study") / "project"
    copy.mkdir()
    for name in COPIED:
        source = root / name
        if source.is_dir():
            shutil.copytree(source, copy / name, ignore=GENERATED)
        else:
            shutil.copy2(source, copy / name)
    run(copy, "-m", "mamp", "new-study", STUDY, "--title", "Template check", "--section", "9.1")
    return copy


def job_counts(stdout: str) -> dict[str, int]:
    table = stdout.split("Job stats:", 1)[1].split("\n\n", 1)[0]
    return {line.split()[0]: int(line.split()[1]) for line in table.splitlines()[3:] if line.strip()}


def test_the_new_study_passes_its_tests_and_the_registry_tests(project):
    done = run(project, "-m", "pytest", "-q", "-p", "no:cacheprovider", f"tests/test_{STUDY}.py",
               "tests/test_registry.py", "tests/test_pipeline.py", "-m", "not pipeline")
    assert " passed" in done.stdout and "failed" not in done.stdout, done.stdout[-2000:]


def test_the_new_study_runs_and_its_identity_claims_hold(project):
    run(project, "-m", "mamp", "run", STUDY, "demo")
    assert (project / "results" / STUDY / "demo" / "metrics.json").is_file()
    run(project, "-m", "mamp", "claims")
    table = pd.read_csv(project / "tables" / "claims.csv", keep_default_na=False)
    mine = table[table["study"] == STUDY]
    assert len(mine) == 3 and set(mine["status"]) == {"holds"}, mine[["id", "reproduced", "status"]]


def test_the_new_study_has_its_named_targets(project):
    study = job_counts(run(project, "-m", "snakemake", "-n", "--forceall", STUDY).stdout)
    assert study == {"simulate": 1, "figure": 1, "table": 1, STUDY: 1, "total": 4}
    figure = job_counts(run(project, "-m", "snakemake", "-n", "--forceall", f"fig_9_{STUDY}").stdout)
    assert figure == {"simulate": 1, "figure": 1, f"fig_9_{STUDY}": 1, "total": 3}
    assert not (project / "workflow" / "rules" / f"{STUDY}.smk").exists()  # no rule file was needed


@pytest.mark.parametrize(("study", "section", "message"), [
    ("consensus", "2.1", "already registered"),
    ("Bad-id", "4.1", "must be lower case letters"),
    ("rates", "2.1", "fig_2_rates is already declared by another study"),
    ("fresh", "four", "must be the dissertation's section number"),
])
def test_a_bad_request_is_refused_before_anything_is_written(root, study, section, message):
    with pytest.raises(MampError, match=message):
        check_new(root, NewStudy(study, "A title", section))
    assert not (root / "src" / "mamp" / "fresh").exists()
