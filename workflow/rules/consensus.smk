# Sec. 2.1: consensus control of a planar soft continuum robot (study "consensus").
# Scenarios: workflow/config/config.yaml (consensus.scenarios); figures and tables:
# mamp.consensus.STUDY. Each named target builds one figure or table and what it needs.


rule fig_2_4:
    input:
        figure_files("fig_2_4"),


rule fig_2_5:
    input:
        figure_files("fig_2_5"),


rule fig_2_6:
    input:
        figure_files("fig_2_6"),


rule fig_2_7:
    input:
        figure_files("fig_2_7"),


rule fig_2_8:
    input:
        figure_files("fig_2_8"),


rule fig_2_9:
    input:
        figure_files("fig_2_9"),


rule fig_2_rates:
    input:
        figure_files("fig_2_rates"),


rule fig_2_rmse_spacing:
    input:
        figure_files("fig_2_rmse_spacing"),


rule table_2_rates:
    input:
        table_files("table_2_rates"),


rule table_2_overshoot_region:
    input:
        table_files("table_2_overshoot_region"),


rule table_2_rmse_spacing:
    input:
        table_files("table_2_rmse_spacing"),


rule bench_2_controller:
    input:
        table_files("bench_2_controller"),


rule consensus:
    input:
        study_outputs("consensus"),
