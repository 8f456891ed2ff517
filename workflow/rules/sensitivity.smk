# Sensitivity to the machine (config: sensitivity, sensitivity_set; mamp.repro.sensitivity). Each run of the set is
# rerun under each numeric personality into results/sensitivity/<personality>/, by the same `mamp run` as the
# registered run, with the personality's variables in its environment (and --perturb-initial for `perturb`); the
# run fails when a setting did not take effect. The tables compare every claim and trajectory with the registered
# runs of results/:
#   snakemake sensitivity                                   the set sensitivity_set names (quick: in `all`)
#   snakemake sensitivity --config sensitivity_set=full     every run of the tier under every personality
# (SENSITIVITY, PERSONALITIES and personality_run_files are in common.smk, beside the other input functions)


rule simulate_personality:
    message:
        "Simulating {wildcards.study}/{wildcards.scenario} under personality {wildcards.personality}"
    input:
        lambda wc: study_sources(wc.study),
    output:
        [f"{SENSITIVITY_ROOT}/{{personality}}/{{study}}/{{scenario}}/{f}" for f in RESULT_FILES],
    wildcard_constraints:
        personality="|".join(PERSONALITIES) or "no_personality",
    params:
        spec=lambda wc: json.dumps(config[wc.study]["scenarios"][wc.scenario], sort_keys=True),
        env=lambda wc: PERSONALITIES[wc.personality].shell_prefix(),
        perturb=lambda wc: (f"--perturb-initial {SENSITIVITY.relative_perturbation!r}"
                            if PERSONALITIES[wc.personality].perturb else ""),
        outdir=lambda wc: f"{SENSITIVITY_ROOT}/{wc.personality}",
    threads: simulation_threads  # a timed run stays alone under a personality too
    conda:
        CONDA_ENV
    log:
        "logs/sensitivity/{personality}/{study}/{scenario}.log",
    shell:
        "{params.env} {PY} -m mamp run {wildcards.study} {wildcards.scenario} --params-json {params.spec:q}"
        " --outdir {params.outdir} --personality {wildcards.personality} {params.perturb} > {log} 2>&1"


rule sensitivity_tables:
    message:
        "Comparing the claims and trajectories of set {params.set} with the registered runs"
    input:
        [f for study, scenario in SENSITIVITY.runs for f in result_files(study, scenario)],
        [f for p in SENSITIVITY.personalities for study, scenario in SENSITIVITY.runs
         for f in personality_run_files(p.name, study, scenario)],
        "paper/claims.yaml",
        "src/mamp/repro/claims.py",
        "src/mamp/repro/sensitivity.py",
    output:
        SENSITIVITY_TABLES,
    params:
        set=SENSITIVITY.name,
        tier=TIER,
    conda:
        CONDA_ENV
    log:
        "logs/sensitivity.log",
    shell:
        "{PY} -m mamp sensitivity --set {params.set} --tier {params.tier} > {log} 2>&1"


rule sensitivity:
    input:
        SENSITIVITY_TABLES,
