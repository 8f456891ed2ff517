"""`snakemake --lint` reports only the two lints the workflow keeps on purpose, each justified in a comment.

- the shell commands use the global ``PY`` (workflow/rules/common.smk: as a param it would be a rerun
  trigger, so moving between .venv and a cluster's conda environment would rerun every job);
- common.smk mixes rules with the input functions the other rule files share (its header says why).

Anything else (a rule without a conda environment or a log, a new kind of lint) fails here.
"""

from __future__ import annotations

import re

JUSTIFIED_ANYWHERE = {"Shell command directly uses variable PY from outside of the rule"}
JUSTIFIED_IN_COMMON = {"Mixed rules and functions in same snakefile."}


def lints(text: str) -> list[tuple[str, str]]:
    """(where, lint title) for every item of the text report."""
    found, where = [], None
    for line in text.splitlines():
        if line.startswith("Lints for "):
            where = line[len("Lints for "):].rstrip(":")
        elif (match := re.match(r"^    \* (.+?):?$", line)) and where is not None:
            found.append((where, match.group(1)))
    return found


def test_the_parser_reads_where_and_what():
    text = "Lints for rule a (line 3, x.smk):\n    * Specify a conda environment or container for each rule.:\n" \
           "      Explanation text.\n"
    assert lints(text) == [("rule a (line 3, x.smk)", "Specify a conda environment or container for each rule.")]


def test_only_the_justified_lints_remain(repo_snakemake):
    completed = repo_snakemake("--lint")
    found = lints(completed.stdout + completed.stderr)
    assert found, "no lint report parsed: has Snakemake's --lint text changed?\n" + completed.stderr[-1500:]
    unjustified = [(where, title) for where, title in found
                   if title not in JUSTIFIED_ANYWHERE
                   and not (title in JUSTIFIED_IN_COMMON and where.endswith("workflow/rules/common.smk"))]
    assert not unjustified, unjustified
