# Sec. 2.2: octopus-inspired arm of Gough-Stewart segments (study "octopus").
# Scenarios: workflow/config/config.yaml (octopus.scenarios); figures and tables:
# mamp.octopus.STUDY. Each named target builds one figure or table and what it needs.


rule fig_2_12:
    input:
        figure_files("fig_2_12"),


rule fig_2_13:
    input:
        figure_files("fig_2_13"),


rule fig_2_14:
    input:
        figure_files("fig_2_14"),


rule fig_2_15:
    input:
        figure_files("fig_2_15"),


rule fig_2_motions:
    input:
        figure_files("fig_2_motions"),


rule fig_2_timing:
    input:
        figure_files("fig_2_timing"),


rule table_2_1:
    input:
        table_files("table_2_1"),


rule table_2_rmse_segments:
    input:
        table_files("table_2_rmse_segments"),


rule table_2_alpha_readings:
    input:
        table_files("table_2_alpha_readings"),


rule octopus:
    input:
        study_outputs("octopus"),
