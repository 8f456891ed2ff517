# Claims and report: evaluate paper/claims.yaml against the saved metrics, fail loudly on
# a failed claim (check), and render paper/report.html.
from mamp.repro.claims import load_claims

REPORT_TIMEOUT = 900  # seconds for the whole report; each cell also has a 600 s limit


def claim_metric_files():
    refs = {(c.study, scenario) for c in load_claims() for scenario, _ in c.references()}
    return sorted(f"results/{study}/{scenario}/metrics.json" for study, scenario in refs)


rule claims:
    message:
        "Checking every claim against its band"
    input:
        claim_metric_files(),
        "paper/claims.yaml",
        "src/mamp/repro/claims.py",
    output:
        csv="tables/claims.csv",
        md="tables/claims.md",
    log:
        "logs/claims.log",
    shell:
        "{PY} -m mamp claims > {log} 2>&1"


rule check:
    message:
        "Failing if any claim failed"
    input:
        "tables/claims.csv",
    shell:
        "{PY} -m mamp check --table {input}"


rule report:
    message:
        "Rendering paper/report.html"
    input:
        ALL_FIGURES,
        ALL_TABLES,
        ALL_BENCHMARKS,
        ALL_CAMPAIGNS,
        "tables/claims.csv",
        "paper/report.py",
        "paper/errata.yaml",
        "src/mamp/repro/report.py",
        [str(p) for study in all_studies() for p in (SRC / study.id).glob("observations.py")],
    output:
        "paper/report.html",
    log:
        "logs/report.log",
    shell:
        "timeout {REPORT_TIMEOUT} {PY} -m mamp report > {log} 2>&1"
