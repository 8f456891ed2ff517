# Generic rules: simulate a scenario, draw a figure, build a table. Studies declare their
# scenarios (config), figures and tables (mamp.<study>.STUDY); targets.smk names the targets
# from those declarations. Every rule calls the command line `python -m mamp`, as a user would.
# Lint (mixed rules and functions): this file is where the generic rules live beside the input
# functions they share with the targets and the studies' own rule files (docs/architecture.md); the
# other rule files hold rules only.
import functools
import json
from pathlib import Path

from snakemake.settings.types import DeploymentMethod

from mamp.repro.campaign import batch_spec, campaign_from_config, campaign_threads, check_campaign
from mamp.repro.claims import load_claims, machine_dependent_scenarios
from mamp.repro.sensitivity import sensitivity_plan
from mamp.repro.sources import study_simulation_sources
from mamp.studies import (STUDY_MODULES, all_studies, find_benchmark, find_figure, find_table, get_study,
                          scenario_threads, tier_studies)

# The software environment of every rule: locally the interpreter running Snakemake (.venv); with
# --software-deployment-method conda (the SLURM profile) the `python` of workflow/envs/mamp.yaml.
# Lint: the shell commands use this global PY. Passing it as a param would make it a rerun trigger,
# so moving between .venv and a cluster's conda environment would rerun every job; it is not an input.
CONDA_ENV = "../envs/mamp.yaml"  # relative to this folder (workflow/rules)
# (in the conda environment the package is imported from this project's src/; .venv has it installed)
PY = (f"PYTHONPATH={Path('src').resolve()} python"
      if DeploymentMethod.CONDA in workflow.deployment_settings.deployment_method else sys.executable)
SRC = Path("src/mamp")
RESULT_FILES = ("data.npz", "metrics.json", "trajectory.csv", "provenance.json")
SIMULATION_SUPPORT = [str(SRC / "repro" / f) for f in ("results.py", "provenance.py", "config.py", "errors.py",
                                                         "params.py")]
REPORT_ONLY = ("figures.py", "observations.py", "animation.py")  # their changes redraw, they do not resimulate
CAMPAIGN_ONLY = ("campaign.py",)  # a study's campaign runners: inputs of its campaign batches, not of its scenarios


@functools.lru_cache(maxsize=None)
def study_sources(study, campaign=False):
    """Source files whose change must rerun a study's simulations (or, ``campaign``, its campaign batches): the
    study's own modules but its plotting code, and every shared module they import, followed through the
    shared packages' re-exports (mamp.repro.sources), so a change in the learned barrier reruns Sec. 3.5
    only, not every study of the engine."""
    skipped = REPORT_ONLY if campaign else REPORT_ONLY + CAMPAIGN_ONLY
    return sorted(set(study_simulation_sources(study, SRC.parent, skipped)) | set(SIMULATION_SUPPORT))  # cached: once per
    # study and workflow run (the full campaign asks for it in each of its 1,847 jobs)


TIMED_BY_CLAIMS = machine_dependent_scenarios(load_claims())  # runs a measured time (a claim) is read from


def simulation_threads(wildcards):
    """Scenarios that measure time run alone: they claim every core, so nothing runs beside them. These are
    the scenarios of a study's timed kinds and every run a machine-dependent claim reads."""
    return scenario_threads(wildcards.study, config[wildcards.study]["scenarios"][wildcards.scenario], workflow.cores,
                            read_as_time=(wildcards.study, wildcards.scenario) in TIMED_BY_CLAIMS)


def result_files(study, scenario):
    return [f"results/{study}/{scenario}/{name}" for name in RESULT_FILES]


def figure_files(name):
    return [f"figures/{name}.{suffix}" for suffix in ("pdf", "png", "csv")]


def table_files(name):
    return [f"tables/{name}.{suffix}" for suffix in ("csv", "md")]


def drawing_inputs(study, scenarios):
    data = [f"results/{study}/{s}/{f}" for s in scenarios for f in ("data.npz", "metrics.json")]
    # the registry too: figures print the paper's values and mark the failed claims on their runs (repro.style)
    return data + [str(SRC / study / "figures.py"), str(SRC / "repro" / "style.py"), "paper/claims.yaml"]


def study_outputs(study_id):
    """Every figure, table and benchmark file of one study (its named target `rule <study_id>`)."""
    study = get_study(study_id)
    return ([f for spec in study.figures for f in figure_files(spec.name)]
            + [f for spec in study.tables + study.benchmarks for f in table_files(spec.name)])


# The tier: which studies `all` and the report build (config: tier, tiers; `make test` runs tier quick). Claims
# of the studies it leaves out are not-in-tier; the campaigns are in every tier.
TIER = config["tier"]
TIER_STUDIES = tier_studies(config)
# a study's rule file may add outputs to its study target (`snakemake <study>`, targets.smk) beyond its declared
# figures, tables and benchmarks: its animations, a run that no figure reads. They join `all` and the report's
# inputs when the tier builds the study (TIER_OUTPUTS, targets.smk).
STUDY_EXTRAS = {study_id: [] for study_id in STUDY_MODULES}



# ---- numeric personalities (config: sensitivity, sensitivity_set; rules: sensitivity.smk)
SENSITIVITY = sensitivity_plan(config, TIER_STUDIES)
PERSONALITIES = {p.name: p for p in SENSITIVITY.personalities}
SENSITIVITY_ROOT = "results/sensitivity"
SENSITIVITY_TABLES = [f"tables/sensitivity_{part}.{suffix}" for part in ("claims", "trajectories")
                      for suffix in ("csv", "md")]


def personality_run_files(name, study, scenario):
    return [f"{SENSITIVITY_ROOT}/{name}/{study}/{scenario}/{f}" for f in RESULT_FILES]


# ---- robustness campaigns (config: campaign, campaigns; rules: campaigns.smk)
CAMPAIGN_SIZE = config["campaign"]
CAMPAIGNS = {name: campaign_from_config(config, name, CAMPAIGN_SIZE) for name in config["campaigns"]}
for _campaign in CAMPAIGNS.values():
    check_campaign(_campaign)  # every variant's parameters, before any job runs


def campaign_batch_files(name):
    c = CAMPAIGNS[name]
    return [f"results/campaigns/{name}/{CAMPAIGN_SIZE}/{variant}/batch_{index:04d}.json"
            for variant in c.variants for index in range(c.batches())]


def campaign_outputs(name):
    return (table_files(f"campaigns/{name}") + [f"tables/campaigns/{name}_runs.csv"]
            + figure_files(f"campaigns/{name}"))


def campaign_batch_spec(wildcards):
    return json.dumps(batch_spec(CAMPAIGNS[wildcards.campaign], wildcards.variant, int(wildcards.index)),
                      sort_keys=True)


def campaign_config_json(wildcards):
    # not sorted: the order of the variants is the order of the tables and figures
    return json.dumps({"campaign": CAMPAIGN_SIZE, "campaigns": {wildcards.campaign: config["campaigns"][wildcards.campaign]}})


ALL_CAMPAIGNS = [f for name in CAMPAIGNS for f in campaign_outputs(name)]


wildcard_constraints:
    study="|".join(STUDY_MODULES),
    scenario="[A-Za-z0-9_]+",


rule simulate:
    message:
        "Simulating {wildcards.study}/{wildcards.scenario}"
    input:
        lambda wc: study_sources(wc.study),
    output:
        data="results/{study}/{scenario}/data.npz",
        metrics="results/{study}/{scenario}/metrics.json",
        trajectory="results/{study}/{scenario}/trajectory.csv",
        provenance="results/{study}/{scenario}/provenance.json",
    params:
        # the scenario's parameters from the validated config (so --configfile/--config
        # are honoured); a change of them reruns this scenario only, a new commit does not
        spec=lambda wc: json.dumps(config[wc.study]["scenarios"][wc.scenario], sort_keys=True),
    threads: simulation_threads
    conda:
        CONDA_ENV
    log:
        "logs/{study}/{scenario}.log",
    shell:
        "{PY} -m mamp run {wildcards.study} {wildcards.scenario} --params-json {params.spec:q} > {log} 2>&1"


rule figure:
    message:
        "Drawing {wildcards.name}"
    input:
        lambda wc: drawing_inputs(find_figure(wc.name)[0].id, find_figure(wc.name)[1].scenarios),
    output:
        pdf="figures/{name}.pdf",
        png="figures/{name}.png",
        csv="figures/{name}.csv",
    wildcard_constraints:
        name="fig_[A-Za-z0-9_]+",
    conda:
        CONDA_ENV
    log:
        "logs/figures/{name}.log",
    params:
        study=lambda wc: find_figure(wc.name)[0].id,  # the job imports only this study
    shell:
        "{PY} -m mamp figure {wildcards.name} --study {params.study} > {log} 2>&1"


rule table:
    message:
        "Building {wildcards.name}"
    input:
        lambda wc: drawing_inputs(find_table(wc.name)[0].id, find_table(wc.name)[1].scenarios),
    output:
        csv="tables/{name}.csv",
        md="tables/{name}.md",
    wildcard_constraints:
        name="table_[A-Za-z0-9_]+",
    conda:
        CONDA_ENV
    log:
        "logs/tables/{name}.log",
    params:
        study=lambda wc: find_table(wc.name)[0].id,  # the job imports only this study
    shell:
        "{PY} -m mamp table {wildcards.name} --study {params.study} > {log} 2>&1"


rule benchmark:
    message:
        "Benchmarking {wildcards.name}"
    input:
        lambda wc: study_sources(find_benchmark(wc.name)[0].id),
    output:
        csv="tables/{name}.csv",
        md="tables/{name}.md",
    wildcard_constraints:
        name="bench_[A-Za-z0-9_]+",
    conda:
        CONDA_ENV
    log:
        "logs/benchmarks/{name}.log",
    threads: workflow.cores  # a benchmark claims the whole machine: nothing runs beside it
    params:
        study=lambda wc: find_benchmark(wc.name)[0].id,  # the job imports only this study
    shell:
        "{PY} -m mamp bench {wildcards.name} --study {params.study} > {log} 2>&1"
