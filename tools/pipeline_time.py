"""Where a Snakemake run's wall time went, read from its log (.snakemake/log/<stamp>.snakemake.log).

    python tools/pipeline_time.py                 # the newest log that ran jobs
    python tools/pipeline_time.py LOG --top 20
    python tools/pipeline_time.py --latest        # the last run, even if it ran nothing

Prints the wall time, how long 0, 1, 2, ... jobs ran at once (on 2 cores the timing jobs run
alone, so the time with one job running is mostly theirs), the job-seconds per rule and per
study, and the longest jobs. Snakemake stamps its log to the second, so short jobs round.
"""

from __future__ import annotations

import argparse
import collections
import datetime
import re
import sys
from dataclasses import dataclass
from pathlib import Path

STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ [\d:]+ \d{4})\]$")
START = re.compile(r"^(?:local)?[Jj]ob (\d+): (.*)$")
RULE = re.compile(r"^(?:local)?rule (\w+):$")
FINISH = re.compile(r"^Finished jobid: (\d+) \(Rule: (\w+)\)$")


@dataclass(frozen=True)
class Job:
    rule: str
    message: str
    start: datetime.datetime
    end: datetime.datetime

    @property
    def seconds(self) -> float:
        return (self.end - self.start).total_seconds()

    @property
    def study(self) -> str:
        """The study of a simulation (``Simulating <study>/<scenario>``), else the rule."""
        words = self.message.split()
        return words[1].split("/")[0] if words[:1] == ["Simulating"] and len(words) > 1 else self.rule


def read_jobs(lines: list[str]) -> list[Job]:
    """Every job that started and finished in the log."""
    now: datetime.datetime | None = None
    started: dict[str, tuple[datetime.datetime, str]] = {}
    jobs = []
    for line in lines:
        if match := STAMP.match(line):
            now = datetime.datetime.strptime(match.group(1), "%a %b %d %H:%M:%S %Y")
        elif (match := START.match(line)) and now is not None:
            started[match.group(1)] = (now, match.group(2))
        elif (match := FINISH.match(line)) and match.group(1) in started and now is not None:
            begin, message = started.pop(match.group(1))
            jobs.append(Job(match.group(2), message, begin, now))
    return jobs


def concurrency(jobs: list[Job]) -> dict[int, float]:
    """Seconds during which n jobs ran at once, for each n."""
    events = sorted([(j.start, 1) for j in jobs] + [(j.end, -1) for j in jobs])
    spent: dict[int, float] = collections.Counter()
    running, last = 0, events[0][0] if events else None
    for when, change in events:
        spent[running] += (when - last).total_seconds()
        running, last = running + change, when
    return dict(sorted(spent.items()))


def newest_log(root: Path, ran_jobs: bool = True) -> Path:
    """The newest Snakemake log under ``root``; with ``ran_jobs``, the newest one that ran a job."""
    logs = sorted((root / ".snakemake" / "log").glob("*.snakemake.log"), key=lambda p: p.stat().st_mtime)
    for path in reversed(logs):
        if not ran_jobs or "Finished jobid" in path.read_text(errors="replace"):
            return path
    raise SystemExit(f"no Snakemake log{' that ran a job' if ran_jobs else ''} under {root / '.snakemake' / 'log'}")


def report(jobs: list[Job], top: int) -> str:
    if not jobs:
        return "no finished jobs in the log"
    wall = (max(j.end for j in jobs) - min(j.start for j in jobs)).total_seconds()
    lines = [f"{len(jobs)} jobs, wall {wall:.0f} s, {sum(j.seconds for j in jobs):.0f} job-seconds",
             "seconds with n jobs running: " + ", ".join(f"{n}: {s:.0f}" for n, s in concurrency(jobs).items())]
    for title, key in (("per rule", lambda j: j.rule), ("per study (simulations) or rule", lambda j: j.study)):
        totals: dict[str, float] = collections.Counter()
        for job in jobs:
            totals[key(job)] += job.seconds
        lines.append(f"job-seconds {title}: " + ", ".join(f"{k} {v:.0f}" for k, v in
                                                          sorted(totals.items(), key=lambda kv: -kv[1])))
    lines.append(f"longest {top} jobs:")
    lines += [f"  {j.seconds:6.0f} s  {j.message}" for j in sorted(jobs, key=lambda j: -j.seconds)[:top]]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", nargs="?", type=Path, help="a Snakemake log (default: the newest that ran jobs)")
    parser.add_argument("--top", type=int, default=15, help="how many of the longest jobs to list")
    parser.add_argument("--latest", action="store_true",
                        help="the newest log even if it ran no job (after `snakemake all`, as `make test` does)")
    args = parser.parse_args(argv)
    path = args.log or newest_log(Path(__file__).resolve().parents[1], ran_jobs=not args.latest)
    print(path)
    print(report(read_jobs(path.read_text(errors="replace").splitlines()), args.top))
    return 0


if __name__ == "__main__":
    sys.exit(main())
