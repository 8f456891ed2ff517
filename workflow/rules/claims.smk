# Claims and report: evaluate paper/claims.yaml against the saved metrics, fail loudly on
# a failed claim (check), and render paper/report.html.
from mamp.repro.claims import CAMPAIGN_PREFIX, load_claims, metrics_folder

REPORT_TIMEOUT = 900  # seconds for the whole report; each cell also has a 600 s limit


rule claims:
    message:
        "Checking every claim against its band"
    input:
        # every metrics.json a claim reads: of the tier's studies, and the campaigns' (in every tier)
        sorted({f"{metrics_folder(Path('results'), c.study, s)}/metrics.json" for c in load_claims()
                for s, _ in c.references() if c.study in TIER_STUDIES or s.startswith(CAMPAIGN_PREFIX)}),
        "paper/claims.yaml",
        "src/mamp/repro/claims.py",
    output:
        csv="tables/claims.csv",
        md="tables/claims.md",
    conda:
        CONDA_ENV
    params:
        tier=TIER,  # claims of the studies it leaves out are not-in-tier
    log:
        "logs/claims.log",
    shell:
        "{PY} -m mamp claims --tier {params.tier} > {log} 2>&1"


rule check:
    message:
        "Failing if any claim failed"
    input:
        "tables/claims.csv",
    conda:
        CONDA_ENV
    log:
        "logs/check.log",
    shell:  # shown on the terminal too: the failing claims are what the user runs this for
        "{PY} -m mamp check --table {input} 2>&1 | tee {log}"


rule report:
    message:
        "Rendering paper/report.html"
    input:
        TIER_OUTPUTS,
        ALL_CAMPAIGNS,
        "tables/claims.csv",
        SENSITIVITY_TABLES,
        "paper/report.py",
        "paper/errata.yaml",
        "src/mamp/repro/report.py",
        [str(p) for study in all_studies() for p in (SRC / study.id).glob("observations.py")],
    output:
        "paper/report.html",
    conda:
        CONDA_ENV
    params:
        timeout=REPORT_TIMEOUT,
        tier=TIER,  # the studies it leaves out are listed, not drawn
    log:
        "logs/report.log",
    shell:
        "timeout {params.timeout} {PY} -m mamp report --tier {params.tier} > {log} 2>&1"


rule run_times:
    message:
        "Shipping the measured wall times (paper/run_times.csv)"
    input:
        # the provenance of every scenario of the tier: its elapsed_s is the time shipped for a fresh clone
        [f"results/{study_id}/{name}/provenance.json" for study_id in TIER_STUDIES
         for name in config[study_id].get("scenarios", {})],
        "src/mamp/repro/runtimes.py",
    output:
        "paper/run_times.csv",
    conda:
        CONDA_ENV
    log:
        "logs/run_times.log",
    shell:
        "{PY} -m mamp runtimes --write > {log} 2>&1"
