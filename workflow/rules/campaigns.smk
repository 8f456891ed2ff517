# Robustness campaigns (config: campaign, campaigns; code: mamp.repro.campaign and each study's
# campaign module): one job per batch of seeded runs, then one aggregation job per campaign.
#   snakemake --cores 2 campaigns                      the small campaigns (also part of `all`)
#   snakemake --cores 2 campaigns --config campaign=full   the full ones (meant for a cluster)
# A run that fails is a record in its batch file, never a failed job; a killed campaign
# restarted reruns only the batches whose files are missing.
# The campaigns, their batch files and outputs: CAMPAIGNS, campaign_* and ALL_CAMPAIGNS in common.smk.


wildcard_constraints:
    campaign="|".join(CAMPAIGNS) or "^$",
    size="small|full",
    index="[0-9]{4}",


rule campaign_batch:
    message:
        "Campaign {wildcards.campaign} ({wildcards.size}): {wildcards.variant}, batch {wildcards.index}"
    input:
        lambda wc: study_sources(CAMPAIGNS[wc.campaign].study, campaign=True),
        "src/mamp/repro/campaign.py",
        "src/mamp/repro/obstacle_fields.py",
    output:
        "results/campaigns/{campaign}/{size}/{variant}/batch_{index}.json",
    params:
        spec=campaign_batch_spec,  # the batch's seeds and parameters: a change reruns this batch only
    threads: lambda wc: campaign_threads(CAMPAIGNS[wc.campaign], workflow.cores)  # all cores when its runs are timed
    resources:
        runtime=lambda wc: CAMPAIGNS[wc.campaign].runtime_min,
        mem_mb=1000,
    conda:
        CONDA_ENV
    log:
        "logs/campaigns/{campaign}/{size}/{variant}/batch_{index}.log",
    shell:
        "{PY} -m mamp campaign-batch {wildcards.campaign} {wildcards.variant} {wildcards.index} "
        "--size {wildcards.size} --spec-json {params.spec:q} --out {output} > {log} 2>&1"


rule campaign_aggregate:
    message:
        "Aggregating campaign {wildcards.campaign}"
    input:
        batches=lambda wc: campaign_batch_files(wc.campaign),
        code=["src/mamp/repro/campaign.py", "src/mamp/repro/style.py"],
    output:
        csv="tables/campaigns/{campaign}.csv",
        md="tables/campaigns/{campaign}.md",
        runs="tables/campaigns/{campaign}_runs.csv",
        pdf="figures/campaigns/{campaign}.pdf",
        png="figures/campaigns/{campaign}.png",
        data="figures/campaigns/{campaign}.csv",
        metrics="results/campaigns/{campaign}/metrics.json",  # the claims' campaign.<name> metrics
        provenance="results/campaigns/{campaign}/provenance.json",
    params:
        config=campaign_config_json,
    threads: 1
    resources:
        runtime=10,
        mem_mb=2000,
    conda:
        CONDA_ENV
    log:
        "logs/campaigns/{campaign}/aggregate.log",
    shell:
        "{PY} -m mamp campaign-aggregate {wildcards.campaign} --config-json {params.config:q} "
        "--batches {input.batches} > {log} 2>&1"


rule campaigns:
    input:
        ALL_CAMPAIGNS,
