# Sec. 3.1: H-infinity versus classical tracking of an omnidirectional robot (study "omni").
# Scenarios: workflow/config/config.yaml (omni.scenarios); figures and tables: mamp.omni.STUDY.


rule fig_3_3:
    input:
        figure_files("fig_3_3"),


rule fig_3_4:
    input:
        figure_files("fig_3_4"),


rule fig_3_5:
    input:
        figure_files("fig_3_5"),


rule fig_3_6:
    input:
        figure_files("fig_3_6"),


rule fig_3_9_sim:
    input:
        figure_files("fig_3_9_sim"),


rule fig_3_11_sim:
    input:
        figure_files("fig_3_11_sim"),


rule fig_3_readings:
    input:
        figure_files("fig_3_readings"),


rule table_3_lmi:
    input:
        table_files("table_3_lmi"),


rule table_3_readings:
    input:
        table_files("table_3_readings"),


rule omni:
    input:
        study_outputs("omni"),
