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
        [f for spec in find_figure("fig_3_3")[0].figures for f in figure_files(spec.name)],
        [f for spec in find_figure("fig_3_3")[0].tables for f in table_files(spec.name)],
