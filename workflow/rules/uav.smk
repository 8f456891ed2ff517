# Sec. 3.6: UAVs tracking a ground robot with collision avoidance (study "uav"): what is not in
# mamp.uav.STUDY's generic targets (targets.smk).
# The alternative run of the published script is not in a figure (claims read it): the target uav builds it.
STUDY_EXTRAS["uav"].extend(result_files("uav", "script_gains_circle"))
