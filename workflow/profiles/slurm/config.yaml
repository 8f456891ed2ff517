# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm 2.8.0, pinned in environment.lock).
# On a login node, in the project folder, with .venv active (make venv):
#   snakemake --profile workflow/profiles/slurm all --config campaign=full
# Every job is submitted with sbatch and runs in the conda environment workflow/envs/mamp.yaml (the pins of
# environment.lock), built once on the login node. Jobs are resumable: rerunning the command after a kill
# submits only the missing jobs (after a hard kill of Snakemake itself: snakemake --unlock first).
# Without accounting (no slurmdbd) add --slurm-status-command squeue (tests/cluster/ does so).
executor: slurm
jobs: 200                        # jobs in the queue at once
cores: 4                         # what a timing job (benchmarks, timed scenarios and campaign batches: "all cores") asks for on its node
software-deployment-method: conda
conda-frontend: conda
rerun-incomplete: true           # a job killed with its node is rerun, not an error
latency-wait: 60                 # seconds for a shared file system to show a job's outputs
max-status-checks-per-second: 1
printshellcmds: true
keep-going: true                 # a failed job does not stop the other campaign batches
default-resources:
  cpus_per_task: 1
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
