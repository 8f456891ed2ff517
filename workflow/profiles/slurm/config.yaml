# Snakemake profile for a SLURM cluster with conda (snakemake-executor-plugin-slurm 2.8.0, pinned in
# environment.lock): the rules' shell commands run in the conda environment workflow/envs/mamp.yaml (the pins of
# environment.lock), which Snakemake builds once, on the login node, into .snakemake/conda/ (downloads).
# docs/cluster.md is the guide; workflow/profiles/slurm-venv is the same profile without conda (the rules run
# .venv's python). On a login node, in the project folder (a clone on a shared file system), with .venv active:
#   snakemake --profile workflow/profiles/slurm campaigns --config campaign=full -n   # check first
#   snakemake --profile workflow/profiles/slurm campaigns --config campaign=full
# Conda is needed on the login node even for the dry run (-n): Snakemake 9.27 runs `conda info` while it
# builds the job graph. Snakemake itself runs from .venv (it holds the executor plugin); in a job, the rules
# call the environment's `python` with PYTHONPATH=<project>/src (workflow/rules/common.smk, PY).
#
# What is shared (shared-fs-usage, below): the project folder at the same path on the login and the compute
# nodes (sources, results/figures/tables/logs, Snakemake's .snakemake/ records) and .snakemake/conda/, the
# environment the jobs activate; .venv's interpreter starts each job's Snakemake, so it is shared as well.
#
# Partition and account: the profile sets neither (SLURM's default partition; the plugin guesses an account
# from sacct, or submits without one). Pass them on the command line, repeating the two defaults below
# (a command-line --default-resources replaces the profile's whole default-resources):
#   --default-resources mem_mb=2000 runtime=30 slurm_partition=<partition> slurm_account=<account>
# A cluster without accounting (no slurmdbd: sacct does not answer) needs --slurm-status-command squeue and no
# slurm_account (the plugin checks a given account with sacctmgr/sshare and stops when they fail).
# A job killed with its node is rerun (rerun-incomplete). After a hard kill of Snakemake itself, cancel its jobs
# (scancel --name <the SLURM run ID it printed>), run the same command with --unlock once, then the command
# again: it submits only the missing jobs.
executor: slurm
jobs: 200                        # jobs in the queue at once
cores: 4                         # the CPUs a timing job (benchmarks, timed scenarios and campaign batches: "all cores")
                                 # asks for on its node (--cores N on a cluster whose nodes have fewer)
software-deployment-method: conda
conda-frontend: conda
shared-fs-usage:                 # everything above lives on the shared file system (Snakemake's default, stated)
  - persistence                  # .snakemake/ metadata and locks
  - input-output                 # results/, figures/, tables/, logs/
  - sources                      # Snakefile, workflow/, src/
  - source-cache
  - software-deployment          # .snakemake/conda/: built on the login node, activated by the jobs
  - software-deployment-cache
  - storage-local-copies
rerun-incomplete: true           # a job killed with its node is rerun, not an error
latency-wait: 60                 # seconds for a shared file system to show a job's outputs
max-status-checks-per-second: 1
printshellcmds: true
keep-going: true                 # a failed job does not stop the other campaign batches
default-resources:               # no cpus_per_task, on purpose: the plugin then asks for each job's threads (1, or
                                 # `cores` for a timing job); a cpus_per_task here would override them in every job
  mem_mb: 2000
  runtime: 30                    # minutes
set-resources:                   # per rule; campaign batches take their runtime from the campaign (runtime_min)
  simulate:
    mem_mb: 4000                 # the largest scenarios (octopus N = 1000, the NMPC scale sweep) hold big arrays
    runtime: 120
  simulate_personality:          # the same runs as simulate, under a numeric personality (snakemake sensitivity)
    mem_mb: 4000
    runtime: 120
  sensitivity_tables:
    mem_mb: 2000
    runtime: 15
  benchmark:
    mem_mb: 4000
    runtime: 60
  figure:
    mem_mb: 2000
    runtime: 15
  table:
    mem_mb: 2000
    runtime: 15
  campaign_batch:
    mem_mb: 1000
  campaign_aggregate:
    mem_mb: 2000
    runtime: 15
  claims:
    mem_mb: 2000
    runtime: 15
  report:
    mem_mb: 4000
    runtime: 30
