# Sec. 3.3: centralized NMPC pose stabilization (study "nmpc_pose").
# Scenarios: workflow/config/config.yaml (nmpc_pose.scenarios); figures and tables:
# mamp.nmpc_pose.STUDY. Each named target builds one figure or table and what it needs.
# The timing benchmark's table tables/nmpc_timing.{csv,md} is built by the rule nmpc_timing
# below from the saved timing scenario (the generic benchmark rule matches only bench_*).

rule fig_3_24:
    input:
        figure_files("fig_3_24"),


rule fig_3_25:
    input:
        figure_files("fig_3_25"),


rule fig_3_26:
    input:
        figure_files("fig_3_26"),


rule fig_3_27:
    input:
        figure_files("fig_3_27"),


rule fig_3_28:
    input:
        figure_files("fig_3_28"),


rule fig_3_29:
    input:
        figure_files("fig_3_29"),


rule fig_3_30:
    input:
        figure_files("fig_3_30"),


rule fig_3_31:
    input:
        figure_files("fig_3_31"),


rule fig_3_32:
    input:
        figure_files("fig_3_32"),


rule fig_3_33:
    input:
        figure_files("fig_3_33"),


rule fig_3_34:
    input:
        figure_files("fig_3_34"),


rule fig_3_35:
    input:
        figure_files("fig_3_35"),


rule fig_3_36:
    input:
        figure_files("fig_3_36"),


rule fig_3_37:
    input:
        figure_files("fig_3_37"),


rule fig_3_38:
    input:
        figure_files("fig_3_38"),


rule fig_3_39:
    input:
        figure_files("fig_3_39"),


rule fig_3_40:
    input:
        figure_files("fig_3_40"),


rule fig_3_41:
    input:
        figure_files("fig_3_41"),


rule fig_3_42:
    input:
        figure_files("fig_3_42"),


rule fig_3_small:
    input:
        figure_files("fig_3_small"),


rule fig_3_plateau:
    input:
        figure_files("fig_3_plateau"),


rule fig_3_timing:
    input:
        figure_files("fig_3_timing"),


rule fig_3_scale:
    input:
        figure_files("fig_3_scale"),


rule table_3_1:
    input:
        table_files("table_3_1"),


rule table_3_shooting:
    input:
        table_files("table_3_shooting"),


rule table_3_tuning:
    input:
        table_files("table_3_tuning"),


rule table_3_scale:
    input:
        table_files("table_3_scale"),


rule nmpc_timing:
    message:
        "Tabulating the NMPC timing benchmark"
    input:
        result_files("nmpc_pose", "timing"),
        str(SRC / "nmpc_pose" / "figures.py"),
    output:
        csv="tables/nmpc_timing.csv",
        md="tables/nmpc_timing.md",
    log:
        "logs/benchmarks/nmpc_timing.log",
    shell:
        "{PY} -m mamp bench nmpc_timing > {log} 2>&1"


rule nmpc_pose:
    input:
        study_outputs("nmpc_pose"),


# distributed NMPC against the centralized one (beyond the dissertation)
rule fig_3_scale_distributed:
    input:
        figure_files("fig_3_scale_distributed"),


rule table_3_scale_distributed:
    input:
        table_files("table_3_scale_distributed"),
