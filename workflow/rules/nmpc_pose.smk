# Sec. 3.3: centralized NMPC pose stabilization (study "nmpc_pose"): what is not in mamp.nmpc_pose.STUDY's
# generic targets (targets.smk). The timing benchmark's table tables/nmpc_timing.{csv,md} is built by the
# rule nmpc_timing below from the saved timing scenario (the generic benchmark rule matches only bench_*).

rule nmpc_timing:
    message:
        "Tabulating the NMPC timing benchmark"
    input:
        result_files("nmpc_pose", "timing"),
        str(SRC / "nmpc_pose" / "figures.py"),
    output:
        csv="tables/nmpc_timing.csv",
        md="tables/nmpc_timing.md",
    conda:
        CONDA_ENV
    log:
        "logs/benchmarks/nmpc_timing.log",
    shell:
        "{PY} -m mamp bench nmpc_timing --study nmpc_pose > {log} 2>&1"


