"""The cluster pieces: the two SLURM profiles, the rules' conda environment, and a real one-node SLURM run.

``workflow/profiles/slurm`` runs the jobs in the conda environment, ``workflow/profiles/slurm-venv`` with the
project's .venv interpreter; both are the same profile otherwise (tested), and docs/cluster.md is their guide.
The dry-run tests run ``snakemake --profile <profile> campaigns --config campaign=full -n`` (1,847 jobs, about
20 s each here) from the project root with this interpreter's Snakemake: the venv profile must pass as
shipped; the conda profile needs conda even for a dry run (Snakemake runs ``conda info`` while it builds the
job graph), so where conda is missing the test asserts exactly that failure and nothing else.

The SLURM test (marked ``cluster``; part of the default suite, so CI runs it) starts a one-node
cluster on localhost with tests/cluster/slurm_one_node.py, runs a three-batch campaign through the
shipped slurm-venv profile (plus docs/cluster.md's switch for a cluster without accounting), compares its
aggregate with a local run and stops the daemons. It takes about two minutes on a 2-core machine (the
plugin's status checks dominate), installs slurm-wlm and munge with apt the first time, and needs root;
without root or the executor plugin it is skipped with the reason.
"""

from __future__ import annotations

import importlib.util
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from mamp.repro.config import load_config

PROFILES = ("slurm", "slurm-venv")
DEPLOYMENT_KEYS = ("software-deployment-method", "conda-frontend")  # the only keys in which the two differ


def profile(root: Path, name: str) -> dict:
    return yaml.safe_load((root / "workflow/profiles" / name / "config.yaml").read_text())


def lock_pins(root) -> dict[str, str]:
    lines = (root / "environment.lock").read_text().splitlines()
    return dict(line.strip().split("==") for line in lines if "==" in line and not line.lstrip().startswith("#"))


def test_conda_environment_pins_exactly_the_lock(root):
    env = yaml.safe_load((root / "workflow/envs/mamp.yaml").read_text())
    pip = next(item["pip"] for item in env["dependencies"] if isinstance(item, dict))
    pins = dict(p.split("==") for p in pip if "==" in p)
    assert pins == lock_pins(root), "run python workflow/envs/make_env.py after changing environment.lock"
    assert "python=3.11" in env["dependencies"]


def test_the_lock_pins_the_slurm_executor(root):
    pins = lock_pins(root)
    assert pins["snakemake-executor-plugin-slurm"] == "2.8.0"
    assert "snakemake-executor-plugin-slurm-jobstep" in pins


def test_every_rule_with_a_shell_command_declares_the_conda_environment(root):
    for path in (root / "workflow/rules").glob("*.smk"):
        text = path.read_text()
        for rule, body in re.findall(r"^rule (\w+):\n((?:    .*\n|\n)+)", text, re.M):
            if "    shell:" in body and path.name in ("common.smk", "claims.smk", "campaigns.smk"):
                assert "    conda:\n        CONDA_ENV" in body, f"{path.name}: rule {rule} has no conda environment"


@pytest.mark.parametrize("name", PROFILES)
def test_profile_resources_name_existing_rules(root, name):
    settings = profile(root, name)
    rules = set()
    for path in [root / "Snakefile", *(root / "workflow/rules").glob("*.smk")]:
        rules |= set(re.findall(r"^rule (\w+):", path.read_text(), re.M))
    assert settings["executor"] == "slurm"
    assert set(settings["set-resources"]) <= rules
    for resources in [settings["default-resources"], *settings["set-resources"].values()]:
        assert all(isinstance(v, int) and v > 0 for v in resources.values())
        # the plugin asks SLURM for a job's threads unless cpus_per_task is set, which would replace them,
        # a timing job's (threads: workflow.cores) too
        assert "cpus_per_task" not in resources


def test_the_two_profiles_differ_only_in_the_software_deployment(root):
    conda, venv = profile(root, "slurm"), profile(root, "slurm-venv")
    assert conda["software-deployment-method"] == "conda"
    assert not set(DEPLOYMENT_KEYS) & set(venv)   # no deployment: workflow/rules/common.smk's PY is sys.executable
    assert {key: value for key, value in conda.items() if key not in DEPLOYMENT_KEYS} == venv
    assert "software-deployment" in venv["shared-fs-usage"]   # the jobs start the login node's interpreter


def test_the_documented_partition_and_account_line_repeats_the_profiles_defaults(root):
    """A --default-resources on the command line replaces the profile's whole default-resources."""
    defaults = " ".join(f"{key}={value}" for key, value in profile(root, "slurm-venv")["default-resources"].items())
    line = f"--default-resources {defaults} slurm_partition=<partition> slurm_account=<account>"
    for path in ("docs/cluster.md", "workflow/profiles/slurm/config.yaml", "workflow/profiles/slurm-venv/config.yaml"):
        assert line in (root / path).read_text(), path


def test_the_one_node_cluster_adds_only_the_documented_switch(root):
    spec = importlib.util.spec_from_file_location("slurm_one_node", root / "tests/cluster/slurm_one_node.py")
    one_node = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(one_node)
    assert one_node.PROFILE == "workflow/profiles/slurm-venv"
    assert " ".join(one_node.NO_ACCOUNTING) in (root / "docs/cluster.md").read_text()


def dry_run(root: Path, name: str) -> tuple[int, str]:
    """``snakemake --profile workflow/profiles/<name> campaigns --config campaign=full -n`` in the project root."""
    done = subprocess.run([sys.executable, "-m", "snakemake", "--profile", f"workflow/profiles/{name}", "campaigns",
                           "--config", "campaign=full", "-n"], cwd=root, capture_output=True, text=True, timeout=600)
    return done.returncode, done.stdout + done.stderr


def full_batches(root: Path) -> int:
    campaigns = load_config(root / "workflow/config/config.yaml")["campaigns"]
    return sum(len(c["variants"]) * -(-c["runs"]["full"] // c["batch"]["full"]) for c in campaigns.values())


def test_the_venv_profile_dry_runs_the_full_campaigns_with_this_interpreter(root):
    code, out = dry_run(root, "slurm-venv")
    assert code == 0, out[-4000:]
    assert re.search(rf"^campaign_batch\s+{full_batches(root)}$", out, re.M), out[-2000:]
    assert f"{sys.executable} -m mamp campaign-batch" in out   # .venv's python, no conda


def test_the_conda_profile_dry_run_needs_conda_and_nothing_else(root):
    code, out = dry_run(root, "slurm")
    if shutil.which("conda"):
        assert code == 0, out[-4000:]
        assert re.search(rf"^campaign_batch\s+{full_batches(root)}$", out, re.M), out[-2000:]
        assert re.search(r"PYTHONPATH=\S+/src python -m mamp campaign-batch", out), out[-2000:]
    else:   # measured with Snakemake 9.27.1: the profile is read, then the job graph needs `conda info`
        assert code != 0
        assert "Building DAG of jobs..." in out
        lines = out.splitlines()
        assert lines.count("WorkflowError:") == 1, out[-4000:]   # one error, and it is conda's
        assert lines[lines.index("WorkflowError:") + 1].startswith("Error running conda info."), out[-4000:]


@pytest.mark.cluster
def test_campaign_through_a_real_one_node_slurm_cluster(root):
    if os.geteuid() != 0:
        pytest.skip("starting slurmctld/slurmd and installing slurm-wlm need root")
    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
        pytest.skip("snakemake-executor-plugin-slurm is not installed (pip install -r environment.lock)")
    done = subprocess.run([sys.executable, str(root / "tests/cluster/slurm_one_node.py")], capture_output=True,
                          text=True, timeout=1200)
    out = done.stdout + done.stderr
    assert done.returncode == 0, out[-6000:]
    assert "the SLURM aggregate equals the local one" in out
    assert re.search(r"SLURM job ids: \['\d+'", out), out[-3000:]
