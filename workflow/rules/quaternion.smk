# Sec. 3.2: quaternion-based position stabilization (study "quaternion").
# Scenarios: workflow/config/config.yaml (quaternion.scenarios); figures and tables:
# mamp.quaternion.STUDY. Each named target builds one figure or table and what it needs.


rule fig_3_13:
    input:
        figure_files("fig_3_13"),


rule fig_3_14:
    input:
        figure_files("fig_3_14"),


rule fig_3_15:
    input:
        figure_files("fig_3_15"),


rule fig_3_15_gradient:
    input:
        figure_files("fig_3_15_gradient"),


rule fig_3_16_sim:
    input:
        figure_files("fig_3_16_sim"),


rule fig_3_17_sim:
    input:
        figure_files("fig_3_17_sim"),


rule fig_3_18_sim:
    input:
        figure_files("fig_3_18_sim"),


rule fig_3_19_sim:
    input:
        figure_files("fig_3_19_sim"),


rule table_3_avoidance:
    input:
        table_files("table_3_avoidance"),


rule quaternion:
    input:
        study_outputs("quaternion"),


rule bench_3_quaternion_controller:
    input:
        table_files("bench_3_quaternion_controller"),
