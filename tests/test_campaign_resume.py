"""A campaign killed halfway and restarted reruns only its missing batches, and aggregates to the same tables.

The project is copied to a temporary folder (so the registered results/ are left alone) with an
overlay config holding one small campaign of several one-run batches. Snakemake runs it in a
subprocess and is terminated (SIGTERM, as a scheduler's kill or Ctrl-C) once some batches are
written; the restart must leave those files untouched and run only the missing batches. The
aggregate is compared with that of an uninterrupted run of the same batches by the same commands.
Takes about half a minute on a 2-core machine.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import yaml

from mamp.cli import main
from mamp.repro.campaign import batch_spec, campaign_from_config
from mamp.repro.config import load_config

NAME = "resume_probe"
BATCHES = 6


def overlay(root: Path) -> dict:
    """A copy of quaternion_free with one variant, six batches of one run (each a job)."""
    entry = json.loads(json.dumps(load_config(root / "workflow/config/config.yaml")["campaigns"]["quaternion_free"]))
    entry.update(runs={"small": BATCHES, "full": BATCHES}, batch={"small": 1, "full": 1},
                 variants={"negative": entry["variants"]["negative"]}, title="resume probe")
    return {"campaigns": {NAME: entry}}


def copy_project(root: Path, dest: Path) -> None:
    for name in ("src", "workflow", "paper"):
        shutil.copytree(root / name, dest / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "report.html"))
    shutil.copy(root / "Snakefile", dest / "Snakefile")


def snakemake(project: Path, *extra: str) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": str(project / "src"), "MAMP_ROOT": str(project)}
    command = [sys.executable, "-m", "snakemake", "--cores", "1", f"tables/campaigns/{NAME}.csv",
               "--configfile", "overlay.yaml", *extra]
    return subprocess.Popen(command, cwd=project, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)


def batch_files(project: Path) -> dict[str, int]:
    folder = project / "results" / "campaigns" / NAME / "small" / "negative"
    return {p.name: p.stat().st_mtime_ns for p in sorted(folder.glob("batch_*.json"))}


def test_killed_campaign_resumes_with_only_the_missing_batches(root, tmp_path):
    project = tmp_path / "project"
    copy_project(root, project)
    (project / "overlay.yaml").write_text(yaml.safe_dump(overlay(root)))  # floats with a dot: Snakemake reads YAML 1.1

    first = snakemake(project)
    deadline = time.monotonic() + 300
    while len(batch_files(project)) < 2 and first.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    first.send_signal(signal.SIGTERM)
    log, _ = first.communicate(timeout=120)
    done = batch_files(project)
    assert 0 < len(done) < BATCHES, f"the kill came too late or too early ({len(done)} batches):\n{log[-3000:]}"

    second = snakemake(project)
    log2, _ = second.communicate(timeout=300)
    assert second.returncode == 0, log2[-3000:]
    after = batch_files(project)
    assert len(after) == BATCHES
    assert {name: after[name] for name in done} == done, "a finished batch was run again"
    ran = re.search(r"^campaign_batch\s+(\d+)\s*$", log2, re.M)
    assert ran and int(ran[1]) == BATCHES - len(done), log2[-3000:]

    # the uninterrupted run: the same commands, every batch in one go, into another root
    config = {**load_config(project / "workflow/config/config.yaml"), "campaign": "small"}
    config["campaigns"] = {**config["campaigns"], **overlay(root)["campaigns"]}
    campaign = campaign_from_config(config, NAME)
    clean = tmp_path / "clean"
    outs = []
    for index in range(BATCHES):
        out = clean / f"batch_{index:04d}.json"
        spec = json.dumps(batch_spec(campaign, "negative", index))
        assert main(["campaign-batch", NAME, "negative", str(index), "--spec-json", spec, "--out", str(out)]) == 0
        outs.append(str(out))
    assert main(["campaign-aggregate", NAME, "--config-json", json.dumps(config), "--batches", *outs,
                 "--root", str(clean)]) == 0
    for table in (f"{NAME}.csv", f"{NAME}_runs.csv"):
        resumed = pd.read_csv(project / "tables" / "campaigns" / table)
        uninterrupted = pd.read_csv(clean / "tables" / "campaigns" / table)
        pd.testing.assert_frame_equal(resumed, uninterrupted)
    assert pd.read_csv(project / "tables" / "campaigns" / f"{NAME}_runs.csv")["seed"].tolist() == campaign.seeds()
