# The longer NMPC-LBF campaign (issue 13), an overlay of workflow/config/config.yaml: the author's script's
# 72 rays in every scenario, twice the held-out points, longer time caps. It reruns the five nmpc_lbf runs
# (about 6-8 CPU-minutes on a 2-core laptop-class machine); their claims become not-applicable (other
# parameters than registered), and the report states so.
#   snakemake --cores 2 nmpc_lbf --configfile workflow/config/nmpc_lbf_campaign.yaml
nmpc_lbf:
  scenarios:
    sc1: {lidar_rays: 72, heldout_points: 400, max_duration_s: 60.0}
    sc2: {lidar_rays: 72, heldout_points: 400, max_duration_s: 40.0}
    sc3: {lidar_rays: 72, heldout_points: 400, max_duration_s: 40.0}
    sc4: {lidar_rays: 72, heldout_points: 400, max_duration_s: 15.0, baseline: true}
    sc1_script_label: {heldout_points: 400, max_duration_s: 60.0}
