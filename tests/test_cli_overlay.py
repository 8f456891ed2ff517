"""The config-overlay route of docs/what-if.md: `snakemake -n <target> --configfile overlay.yaml`
reruns only the scenario the overlay changes (Snakemake compares each job's params)."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
OVERLAY = "consensus:\n  scenarios:\n    regulation_fast:\n      gain: 0.5\n"


def snakemake(project: Path, *args: str) -> subprocess.CompletedProcess:
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(project / "src"), "HOME": str(project)}
    return subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=project, env=env,
                          capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def project(tmp_path_factory) -> Path:
    """A copy of the workflow with fig_2_6 built as registered (its two consensus scenarios simulated)."""
    copy = tmp_path_factory.mktemp("overlay") / "project"
    copy.mkdir()
    shutil.copy(ROOT / "Snakefile", copy)
    for folder in ("workflow", "src", "paper"):
        shutil.copytree(ROOT / folder, copy / folder, ignore=shutil.ignore_patterns("__pycache__", "*.html"))
    (copy / "overlay.yaml").write_text(OVERLAY)
    built = snakemake(copy, "--cores", "2", "fig_2_6")
    assert built.returncode == 0, built.stderr[-3000:]
    return copy


def test_the_registered_target_is_up_to_date(project):
    dry = snakemake(project, "-n", "fig_2_6")
    assert dry.returncode == 0 and "Nothing to be done" in dry.stdout + dry.stderr


@pytest.mark.parametrize("order", [
    ("-n", "fig_2_6", "--configfile", "overlay.yaml"),       # the documented form: targets first
    ("-n", "--configfile=overlay.yaml", "fig_2_6"),           # or the option with '='
    ("-n", "--configfile", "overlay.yaml", "--", "fig_2_6"),  # or '--' before the targets
])
def test_an_overlay_reruns_only_the_changed_scenario(project, order):
    dry = snakemake(project, *order)
    out = dry.stdout + dry.stderr
    assert dry.returncode == 0, out[-3000:]
    assert "Simulating consensus/regulation_fast" in out
    assert "Params have changed since last execution" in out
    assert "Simulating consensus/regulation_slow" not in out
    assert "Drawing fig_2_6" in out


def test_the_option_before_the_target_swallows_it(project):
    """--configfile takes several files, so `-n --configfile overlay.yaml fig_2_6` reads fig_2_6 as one."""
    dry = snakemake(project, "-n", "--configfile", "overlay.yaml", "fig_2_6")
    assert dry.returncode != 0 and "No such file or directory: 'fig_2_6'" in dry.stdout + dry.stderr


def test_snakemake_reads_overlays_as_yaml_1_1(project):
    """Snakemake's own loader reads 5e-1 as a string: the schema names the key; write 5.0e-1 in overlays."""
    (project / "overlay_11.yaml").write_text(OVERLAY.replace("0.5", "5e-1"))
    dry = snakemake(project, "-n", "fig_2_6", "--configfile", "overlay_11.yaml")
    out = dry.stdout + dry.stderr
    assert dry.returncode != 0 and "'5e-1' is not of type 'number'" in out
    assert "consensus/regulation_fast: parameters do not match the schema" in out   # the CLI's one line, naming the run
