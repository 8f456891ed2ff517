# Sec. 3.4: centralized NMPC with control barrier conditions, trajectory tracking (study "nmpc_cbf"): what
# is not in mamp.nmpc_cbf.STUDY's generic targets (targets.smk).
# The timing table tables/nmpc_cbf_timing.{csv,md} (beside Sec. 3.3's tables/nmpc_timing) is built by the rule
# nmpc_cbf_timing from the saved runs; the animations figures/anim_nmpc_cbf_<layout>.gif by anim_nmpc_cbf_<layout>
# (they join the target nmpc_cbf, and `all` and the report's inputs, through STUDY_EXTRAS, common.smk).

from mamp.nmpc_cbf.figures import LAYOUTS as CBF_LAYOUTS, PRIMARY as CBF_PRIMARY, track_runs as cbf_track_runs

CBF_ANIMATIONS = [f"figures/anim_nmpc_cbf_{layout}.gif" for layout in CBF_LAYOUTS]
STUDY_EXTRAS["nmpc_cbf"].extend(CBF_ANIMATIONS)


rule nmpc_cbf_timing:
    message:
        "Tabulating the NMPC-CBC solve times"
    input:
        [f for run in cbf_track_runs() for f in result_files("nmpc_cbf", run)],
        str(SRC / "nmpc_cbf" / "figures.py"),
    output:
        csv="tables/nmpc_cbf_timing.csv",
        md="tables/nmpc_cbf_timing.md",
    conda:
        CONDA_ENV
    log:
        "logs/benchmarks/nmpc_cbf_timing.log",
    shell:
        "{PY} -m mamp bench nmpc_cbf_timing --study nmpc_cbf > {log} 2>&1"


rule anim_nmpc_cbf:
    message:
        "Animating {wildcards.layout} (nmpc_cbf)"
    input:
        lambda wc: result_files("nmpc_cbf", f"{wc.layout}_{CBF_PRIMARY}"),
        str(SRC / "nmpc_cbf" / "animation.py"),
        str(SRC / "nmpc_cbf" / "figures.py"),
    output:
        "figures/anim_nmpc_cbf_{layout}.gif",
    wildcard_constraints:
        layout="|".join(CBF_LAYOUTS),
    conda:
        CONDA_ENV
    log:
        "logs/figures/anim_nmpc_cbf_{layout}.log",
    shell:
        "{PY} -m mamp.nmpc_cbf.animation {wildcards.layout} > {log} 2>&1"


rule anim_nmpc_cbf_cross:
    input:
        "figures/anim_nmpc_cbf_cross.gif",


rule anim_nmpc_cbf_merge:
    input:
        "figures/anim_nmpc_cbf_merge.gif",


rule anim_nmpc_cbf_change:
    input:
        "figures/anim_nmpc_cbf_change.gif",
