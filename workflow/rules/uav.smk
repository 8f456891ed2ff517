# Sec. 3.6: UAVs tracking a ground robot with collision avoidance (study "uav").
# Scenarios: workflow/config/config.yaml (uav.scenarios); figures and tables:
# mamp.uav.STUDY. Each named target builds one figure or table and what it needs.


rule fig_3_56:
    input:
        figure_files("fig_3_56"),


rule fig_3_57:
    input:
        figure_files("fig_3_57"),


rule fig_3_59:
    input:
        figure_files("fig_3_59"),


rule fig_3_60:
    input:
        figure_files("fig_3_60"),


rule fig_3_58_sim:
    input:
        figure_files("fig_3_58_sim"),


rule fig_3_61_sim:
    input:
        figure_files("fig_3_61_sim"),


rule fig_3_62_sim:
    input:
        figure_files("fig_3_62_sim"),


rule fig_3_63_sim:
    input:
        figure_files("fig_3_63_sim"),


rule fig_3_lyapunov:
    input:
        figure_files("fig_3_lyapunov"),


rule fig_3_failure_sweep:
    input:
        figure_files("fig_3_failure_sweep"),


rule table_3_failure_sweep:
    input:
        table_files("table_3_failure_sweep"),


rule uav:
    input:
        study_outputs("uav"),
        # the alternative run of the published script is not in a figure; build it with the study
        result_files("uav", "script_circle"),
