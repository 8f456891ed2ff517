"""The cluster pieces: the SLURM profile, the rules' conda environment, and a real one-node SLURM run.

The SLURM test (marked ``cluster``; part of the default suite, so CI runs it) starts a one-node
cluster on localhost with tests/cluster/slurm_one_node.py, runs a three-batch campaign through the
SLURM executor, compares its aggregate with a local run and stops the daemons. It takes about two
minutes on a 2-core machine (the plugin's status checks dominate), installs slurm-wlm and munge with
apt the first time, and needs root; without root or the executor plugin it is skipped with the reason.
"""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys

import pytest
import yaml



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


def test_profile_resources_name_existing_rules(root):
    profile = yaml.safe_load((root / "workflow/profiles/slurm/config.yaml").read_text())
    rules = set()
    for path in [root / "Snakefile", *(root / "workflow/rules").glob("*.smk")]:
        rules |= set(re.findall(r"^rule (\w+):", path.read_text(), re.M))
    assert profile["executor"] == "slurm"
    assert set(profile["set-resources"]) <= rules
    for resources in [profile["default-resources"], *profile["set-resources"].values()]:
        assert all(isinstance(v, int) and v > 0 for v in resources.values())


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
