"""A real one-node SLURM cluster on localhost, a tiny campaign through the SLURM executor, and a comparison.

    python tests/cluster/slurm_one_node.py [--keep WORKDIR]

1. Installs Debian's ``slurm-wlm`` and ``munge`` with apt when ``slurmctld`` is missing (needs root).
2. Starts munged (unless one runs) and slurmctld + slurmd with a one-node configuration written to a
   temporary folder: ``ProctrackType=proctrack/linuxproc``, ``TaskPlugin=task/none``,
   ``SelectType=select/cons_tres``, no cgroup.conf (slurm 22.05 knows no ``CgroupPlugin=disabled``), no
   accounting daemon. Nothing outside the machine is contacted.
3. Copies the project to the temporary folder and runs a campaign of three batches there through
   ``snakemake --profile workflow/profiles/slurm-venv`` (the shipped file, unmodified: the script checks it is
   byte for byte the repository's) plus the one switch docs/cluster.md gives for a cluster without
   accounting, ``--slurm-status-command squeue`` (no slurmdbd, so sacct cannot answer; ``MinJobAge=600``
   keeps finished jobs visible to squeue). No account is set (the profile sets none; the plugin's guess with
   sacct fails here and it submits without one), no conda is needed (the profile runs the jobs with the
   interpreter running this script, the project's .venv, which it checks in the printed shell commands), and
   the copy's ``src`` is put first on PYTHONPATH (sbatch passes the environment on), so the jobs import the
   copy. On one machine every path is "shared", as the profile requires of a real cluster.
4. Runs the same campaign locally (``--cores 1``) in a second copy and compares the aggregated tables.
5. Stops the daemons it started (by their pid files), also on failure.

srun inside a job step reads /etc/slurm/slurm.conf (SLURM_CONF does not reach it), so that path is a
link to the temporary configuration while the cluster runs; the script refuses to run on a machine that
has a SLURM configuration there.

Exit status 0 when the SLURM aggregate equals the local one. Needs the executor plugin importable
(``pip install -r environment.lock``).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
NAME = "slurm_probe"
SYSTEM_CONF = Path("/etc/slurm/slurm.conf")
BATCHES = 3


def log(message: str) -> None:
    print(f"[slurm-test] {message}", flush=True)


def ensure_installed() -> None:
    """apt-get install slurm-wlm and munge when slurmctld is missing (Debian's registry only)."""
    if shutil.which("slurmctld") and shutil.which("munged"):
        return
    if os.geteuid() != 0:
        raise SystemExit("slurm-wlm and munge are missing and installing them needs root")
    log("installing slurm-wlm and munge with apt")
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    subprocess.run(["apt-get", "update", "-qq"], check=True, env=env)
    subprocess.run(["apt-get", "install", "-y", "-qq", "--no-install-recommends", "slurm-wlm", "munge"], check=True,
                   env=env)


def slurm_conf(folder: Path, node: str, cpus: int, memory_mb: int) -> str:
    return "\n".join([
        "ClusterName=mamp-test",
        "SlurmctldHost=localhost(127.0.0.1)",
        "SlurmUser=root",
        "SlurmdUser=root",
        "AuthType=auth/munge",
        "MpiDefault=none",
        "ProctrackType=proctrack/linuxproc",
        "TaskPlugin=task/none",
        "SelectType=select/cons_tres",
        "SelectTypeParameters=CR_CPU_Memory",
        "SchedulerType=sched/backfill",
        "JobAcctGatherType=jobacct_gather/none",
        "AccountingStorageType=accounting_storage/none",
        "ReturnToService=2",
        "MinJobAge=600",  # finished jobs stay visible to squeue for 10 min (the plugin's squeue status needs this)
        "SlurmctldTimeout=30",
        "SlurmdTimeout=30",
        f"StateSaveLocation={folder}/state",
        f"SlurmdSpoolDir={folder}/spool",
        f"SlurmctldPidFile={folder}/slurmctld.pid",
        f"SlurmdPidFile={folder}/slurmd.pid",
        f"SlurmctldLogFile={folder}/slurmctld.log",
        f"SlurmdLogFile={folder}/slurmd.log",
        "SlurmctldPort=6817",
        "SlurmdPort=6818",
        f"NodeName={node} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={memory_mb} State=UNKNOWN",
        f"PartitionName=test Nodes={node} Default=YES MaxTime=INFINITE State=UP",
        "",
    ])


class Cluster:
    """munged (if needed), slurmctld and slurmd on localhost; ``stop`` ends only what ``start`` started."""

    def __init__(self, folder: Path):
        self.folder = folder
        self.conf = folder / "slurm.conf"
        self.started: list[tuple[str, Path]] = []
        self.linked = False
        self.env = {**os.environ, "SLURM_CONF": str(self.conf)}

    def start(self) -> None:
        for sub in ("state", "spool"):
            (self.folder / sub).mkdir(parents=True, exist_ok=True)
        node = socket.gethostname().split(".")[0]
        memory = int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**20 * 0.8)
        self.conf.write_text(slurm_conf(self.folder, node, os.cpu_count() or 1, memory))
        # srun inside a job step reads the default path, not SLURM_CONF: link it there while the cluster runs
        if SYSTEM_CONF.exists() or SYSTEM_CONF.is_symlink():
            raise RuntimeError(f"{SYSTEM_CONF} exists: this machine has a SLURM configuration; not replacing it")
        SYSTEM_CONF.parent.mkdir(parents=True, exist_ok=True)
        SYSTEM_CONF.symlink_to(self.conf)
        self.linked = True
        if subprocess.run(["pgrep", "-x", "munged"], capture_output=True).returncode != 0:
            pidfile = self.folder / "munged.pid"
            socket_path = Path("/run/munge/munge.socket.2")
            socket_path.parent.mkdir(parents=True, exist_ok=True)
            subprocess.run(["munged", "--force", f"--pid-file={pidfile}"], check=True)
            self.started.append(("munged", pidfile))
            log("munged started")
        subprocess.run(["slurmctld", "-f", str(self.conf)], check=True, env=self.env)
        self.started.append(("slurmctld", self.folder / "slurmctld.pid"))
        subprocess.run(["slurmd", "-f", str(self.conf)], check=True, env=self.env)
        self.started.append(("slurmd", self.folder / "slurmd.pid"))
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            state = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True, env=self.env)
            if state.returncode == 0 and state.stdout.strip() in ("idle", "mixed"):
                log(f"one-node cluster up: node {node}, {os.cpu_count()} CPUs, {memory} MB")
                return
            time.sleep(1)
        raise RuntimeError("the node never became idle:\n" + self.logs())

    def logs(self) -> str:
        return "\n".join(f"--- {p.name}\n" + p.read_text()[-3000:] for p in sorted(self.folder.glob("*.log")))

    def stop(self) -> None:
        for name, pidfile in reversed(self.started):
            try:
                pid = int(pidfile.read_text().split()[0])
            except (FileNotFoundError, ValueError, IndexError):
                log(f"no pid file for {name}: nothing to stop")
                continue
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                continue
            for _ in range(100):
                try:
                    os.kill(pid, 0)
                except ProcessLookupError:
                    break
                time.sleep(0.1)
            log(f"{name} (pid {pid}) stopped")
        self.started.clear()
        if self.linked and SYSTEM_CONF.is_symlink():
            SYSTEM_CONF.unlink()
            log(f"{SYSTEM_CONF} link removed")
        self.linked = False


def overlay() -> str:
    """The probe campaign: quaternion_free with one variant, three batches of two runs (YAML, floats with a dot)."""
    import yaml

    sys.path.insert(0, str(ROOT / "src"))
    from mamp.repro.config import load_config

    entry = load_config(ROOT / "workflow/config/config.yaml")["campaigns"]["quaternion_free"]
    entry.update(runs={"small": 2 * BATCHES, "full": 2 * BATCHES}, batch={"small": 2, "full": 2},
                 runtime_min={"small": 5, "full": 5}, variants={"negative": entry["variants"]["negative"]},
                 title="SLURM probe")
    return yaml.safe_dump({"campaigns": {NAME: entry}})


def copy_project(dest: Path) -> Path:
    shutil.rmtree(dest, ignore_errors=True)
    for name in ("src", "workflow", "paper"):
        shutil.copytree(ROOT / name, dest / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "report.html"))
    shutil.copy(ROOT / "Snakefile", dest / "Snakefile")
    (dest / "overlay.yaml").write_text(overlay())
    return dest


PROFILE = "workflow/profiles/slurm-venv"
# docs/cluster.md's switch for a cluster without accounting (no slurmdbd): the only option added to the profile
NO_ACCOUNTING = ("--slurm-status-command", "squeue")


def shipped_profile(project: Path) -> Path:
    """The copy's slurm-venv profile folder, after checking its file is the repository's, byte for byte."""
    copied, shipped = project / PROFILE / "config.yaml", ROOT / PROFILE / "config.yaml"
    if copied.read_bytes() != shipped.read_bytes():
        raise RuntimeError(f"{copied} differs from the shipped {shipped}")
    return copied.parent


def snakemake(project: Path, env: dict, *args: str) -> subprocess.CompletedProcess:
    env = {**env, "PYTHONPATH": os.pathsep.join(filter(None, [str(project / "src"), os.environ.get("PYTHONPATH")])),
           "MAMP_ROOT": str(project)}
    command = [sys.executable, "-m", "snakemake", f"tables/campaigns/{NAME}.csv", "--configfile", "overlay.yaml",
               *args]
    log("running " + " ".join(command[2:]) + f" in {project}")
    return subprocess.run(command, cwd=project, env=env, capture_output=True, text=True, timeout=900)


def tables(project: Path) -> dict[str, str]:
    folder = project / "tables" / "campaigns"
    return {name: (folder / name).read_text() for name in (f"{NAME}.csv", f"{NAME}_runs.csv")}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--keep", type=Path, help="work in this folder and keep it (default: a temporary one)")
    args = parser.parse_args(argv)
    try:
        import snakemake_executor_plugin_slurm  # noqa: F401
    except ImportError:
        log("snakemake-executor-plugin-slurm is not importable: pip install -r environment.lock")
        return 2
    ensure_installed()
    work = args.keep or Path(tempfile.mkdtemp(prefix="mamp-slurm-"))
    work.mkdir(parents=True, exist_ok=True)
    shutil.rmtree(work / "slurm", ignore_errors=True)
    cluster = Cluster(work / "slurm")
    try:
        cluster.start()
        remote = copy_project(work / "on-slurm")
        started = time.monotonic()
        done = snakemake(remote, cluster.env, "--profile", str(shipped_profile(remote)), *NO_ACCOUNTING)
        if done.returncode != 0:
            log("the SLURM run failed:\n" + done.stdout[-4000:] + done.stderr[-4000:] + cluster.logs())
            return 1
        submitted = done.stderr.count("Job ") and sorted(set(
            line.split("SLURM jobid ")[1].split()[0].strip("()") for line in done.stderr.splitlines()
            if "SLURM jobid " in line))
        log(f"SLURM run done in {time.monotonic() - started:.0f} s; SLURM job ids: {submitted}")
        if not submitted:
            log("no job went through sbatch:\n" + done.stderr[-4000:])
            return 1
        interpreter = f"{sys.executable} -m mamp campaign-batch"
        if interpreter not in done.stdout + done.stderr:
            log(f"the jobs did not run {sys.executable}:\n" + done.stderr[-4000:])
            return 1
        log(f"the jobs ran {sys.executable} (no conda)")
        local = copy_project(work / "local")
        done = snakemake(local, os.environ.copy(), "--cores", "1")
        if done.returncode != 0:
            log("the local run failed:\n" + done.stderr[-4000:])
            return 1
        if tables(remote) != tables(local):
            log("the SLURM aggregate differs from the local one")
            return 1
        log(f"the SLURM aggregate equals the local one ({', '.join(tables(local))})")
        return 0
    finally:
        cluster.stop()
        if args.keep is None:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    raise SystemExit(main())
