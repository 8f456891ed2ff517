# mamp: regenerate every figure and table of the dissertation, check every claim.
#   snakemake all        everything, then the report   (snakemake -n fig_2_6: one figure's jobs)
#   snakemake all --config tier=quick   the studies of tier quick only (make test; config: tiers)
#   snakemake check      every claim against its band; fails when any claim failed
#   snakemake sensitivity  the runs of a set under each numeric personality, compared (config sensitivity)
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.utils import min_version

from mamp.repro.config import load_yaml, validate_workflow
from mamp.repro.errors import ConfigError

min_version("9.0")

CONFIGFILE = "workflow/config/config.yaml"


configfile: CONFIGFILE


# the merged config (with any --configfile overlay) against the schema; a bad scenario key is the error
# `mamp run` gives (study/scenario and the key), not jsonschema's dump of the schema
try:
    validate_workflow(config, load_yaml(Path(workflow.basedir) / "workflow" / "config" / "schema.yaml"))
except ConfigError as error:
    raise WorkflowError(str(error)) from None  # the message alone, without a traceback


include: "workflow/rules/common.smk"


# a study's own rules, if it has any beyond its declared figures and tables (animations, a benchmark built from
# saved runs), are in workflow/rules/<study id>.smk; most studies have none (src/mamp/studies.py lists the studies)
for study_id in STUDY_MODULES:
    if (Path(workflow.basedir) / "workflow" / "rules" / f"{study_id}.smk").is_file():

        include: f"workflow/rules/{study_id}.smk"


# the named targets of every study's figures, tables and benchmarks, and of the study (after its own rules)
include: "workflow/rules/targets.smk"


include: "workflow/rules/campaigns.smk"


# numeric personalities: the runs of the set sensitivity_set under each (the report reads its tables)
include: "workflow/rules/sensitivity.smk"


include: "workflow/rules/claims.smk"


rule all:
    default_target: True
    input:
        TIER_OUTPUTS,
        ALL_CAMPAIGNS,
        "tables/claims.csv",
        SENSITIVITY_TABLES,
        "paper/report.html",
        "paper/run_times.csv",
