"""tools/pipeline_time.py reads a Snakemake log: job times, how many ran at once, totals per study."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("pipeline_time", ROOT / "tools" / "pipeline_time.py")
pipeline_time = importlib.util.module_from_spec(spec)
sys.modules["pipeline_time"] = pipeline_time   # its dataclass looks its module up there
spec.loader.exec_module(pipeline_time)

# Two jobs side by side for 4 s, then a timing job alone for 10 s (the shape Snakemake 9 writes).
LOG = """Select jobs to execute...
Execute 2 jobs...
[Wed Dec 16 13:16:06 2026]
Job 3: Simulating omni/bowtie
Reason: Missing output files: results/omni/bowtie/metrics.json
[Wed Dec 16 13:16:06 2026]
Job 4: Drawing fig_2_4
Reason: Missing output files: figures/fig_2_4.pdf
[Wed Dec 16 13:16:10 2026]
Finished jobid: 3 (Rule: simulate)
[Wed Dec 16 13:16:10 2026]
Finished jobid: 4 (Rule: figure)
[Wed Dec 16 13:16:10 2026]
Job 5: Simulating nmpc_pose/scale
[Wed Dec 16 13:16:20 2026]
Finished jobid: 5 (Rule: simulate)
[Wed Dec 16 13:16:20 2026]
Job 6: Simulating omni/circle
""".splitlines()


def test_jobs_their_seconds_and_studies_are_read_and_an_unfinished_job_is_left_out():
    jobs = pipeline_time.read_jobs(LOG)
    assert [(j.rule, j.study, j.seconds) for j in jobs] == [
        ("simulate", "omni", 4.0), ("figure", "figure", 4.0), ("simulate", "nmpc_pose", 10.0)]


def test_concurrency_splits_the_wall_time_by_the_number_of_running_jobs():
    spent = pipeline_time.concurrency(pipeline_time.read_jobs(LOG))
    assert spent.get(2) == 4.0 and spent.get(1) == 10.0
    assert sum(spent.values()) == 14.0


def test_the_report_gives_wall_time_job_seconds_and_the_longest_job_first():
    text = pipeline_time.report(pipeline_time.read_jobs(LOG), top=1)
    assert "3 jobs, wall 14 s, 18 job-seconds" in text
    assert "1: 10, 2: 4" in text
    assert text.splitlines()[-1].strip() == "10 s  Simulating nmpc_pose/scale"


def test_latest_takes_the_newest_log_even_when_it_ran_nothing(tmp_path):
    """After an up-to-date `snakemake all` (as in `make test`), --latest reports that run, not an older one."""
    import os

    logs = tmp_path / ".snakemake" / "log"
    logs.mkdir(parents=True)
    older, newer = logs / "a.snakemake.log", logs / "b.snakemake.log"
    older.write_text("\n".join(LOG))
    newer.write_text("Building DAG of jobs...\nNothing to be done (all requested files are present and up to date).\n")
    os.utime(older, (1, 1))
    assert pipeline_time.newest_log(tmp_path) == older
    assert pipeline_time.newest_log(tmp_path, ran_jobs=False) == newer
    jobs = pipeline_time.read_jobs(newer.read_text().splitlines())
    assert pipeline_time.report(jobs, 5) == "no finished jobs in the log"
