# Sec. 3.5: decentralized NMPC with a learned barrier function (study "nmpc_lbf"): what is not in
# mamp.nmpc_lbf.STUDY's generic targets (targets.smk).
# The speed table tables/lbf_timing.{csv,md} is built by the rule lbf_timing from the saved runs; the
# animations of scenarios 2 and 3 by the rule lbf_animations (figures/anim_nmpc_lbf_<scenario>.gif).

LBF_ANIMATIONS = ["figures/anim_nmpc_lbf_sc2.gif", "figures/anim_nmpc_lbf_sc3.gif"]
STUDY_EXTRAS["nmpc_lbf"].extend(LBF_ANIMATIONS)  # built by the target nmpc_lbf and `all`, read by the report (common.smk)


rule lbf_timing:
    message:
        "Tabulating the NMPC-LBF speed table"
    input:
        [f for s in ("sc1", "sc2", "sc3", "sc4", "sc1_script_label") for f in result_files("nmpc_lbf", s)],
        str(SRC / "nmpc_lbf" / "figures.py"),
    output:
        csv="tables/lbf_timing.csv",
        md="tables/lbf_timing.md",
    conda:
        CONDA_ENV
    log:
        "logs/benchmarks/lbf_timing.log",
    shell:
        "{PY} -m mamp bench lbf_timing --study nmpc_lbf > {log} 2>&1"


rule anim_nmpc_lbf:
    message:
        "Animating nmpc_lbf/{wildcards.scenario}"
    input:
        result_files("nmpc_lbf", "{scenario}"),
        str(SRC / "nmpc_lbf" / "animation.py"),
    output:
        "figures/anim_nmpc_lbf_{scenario}.gif",
    wildcard_constraints:
        scenario="sc2|sc3",
    conda:
        CONDA_ENV
    log:
        "logs/figures/anim_nmpc_lbf_{scenario}.log",
    shell:
        "{PY} -m mamp.nmpc_lbf.animation {wildcards.scenario} {output} > {log} 2>&1"


rule lbf_animations:
    input:
        LBF_ANIMATIONS,
