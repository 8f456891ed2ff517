# mamp: regenerate every figure and table of the dissertation, check every claim.
#   snakemake all        everything, then the report   (snakemake -n fig_2_6: one figure's jobs)
#   snakemake check      every claim against its band; fails when any claim failed
import sys

from snakemake.utils import min_version, validate

min_version("9.0")

CONFIGFILE = "workflow/config/config.yaml"


configfile: CONFIGFILE


validate(config, "workflow/config/schema.yaml")


include: "workflow/rules/common.smk"


# one rule file per study, named by its id (src/mamp/studies.py lists the studies)
for study_id in STUDY_MODULES:

    include: f"workflow/rules/{study_id}.smk"


include: "workflow/rules/campaigns.smk"


include: "workflow/rules/claims.smk"


rule all:
    default_target: True
    input:
        ALL_FIGURES,
        ALL_TABLES,
        ALL_BENCHMARKS,
        ALL_CAMPAIGNS,
        EXTRA_OUTPUTS,
        "tables/claims.csv",
        "paper/report.html",
