# Every computed number the dissertation states in Sec. 3.6 (text, captions), each with the claims
# (paper/claims.yaml) that check it.
#
# The simulations of Sec. 3.6 state no computed number: their results are statements without
# values (velocity errors -> 0, Eq. 3.124; distances -> constants, Eq. 3.125; the centroid tracks
# the target, Eq. 3.129; no collision; the formation encloses the target; reconvergence "soon" after
# a failure), checked as qualitative claims (uav.*). Their numbers are inputs, left out as
# parameters: UAV counts (3, 5; 3 and 4 in Gazebo), durations (60 s, 100 s), failure times
# (t = 20 s, t = 30 s). The only other numbers are those of the physical experiments (listed below,
# mapped to their not-computational claims), their 20-Hz logging and 5-Hz filter (set-up values),
# and hardware names (Crazyflie 2.1, Crazyradio 2.4 GHz, Flow deck v2).
- where: Sec. 3.6.3, Fig. 3.61
  quote: "Figure 3.61: Scenario 1: One UAV Tracking the Ground Mobile Target. Total Duration: 20 Seconds."
  value: 20
  unit: s
  claims: [uav.experiment_one_uav]
- where: Sec. 3.6.3, Fig. 3.62
  quote: "Figure 3.62: Robot Trajectories During an Experimental Trial (Duration: 30 s) of Scenario 1."
  value: 30
  unit: s
  claims: [uav.experiment_three_uavs]
- where: Sec. 3.6.3, Fig. 3.63
  quote: "Figure 3.63: Robot trajectories during an experimental trial (duration: 40 s) of Scenario 2."
  value: 40
  unit: s
  claims: [uav.experiment_failure]
- where: Sec. 3.6.3 (experimental results)
  quote: "At $t=15 \\mathrm{~s}$, one UAV stops tracking and lands on the ground, emulating the failure of one member of the UAV team."
  value: 15
  unit: s
  claims: [uav.experiment_failure]
- where: Sec. 3.6.3 (experimental results)
  quote: "In Scenario 2, four UAVs track the target, and after 30 s , one of the UAV lands (fails), and the tracking continues with three UAVs."
  value: 30
  unit: s
  claims: [uav.experiment_failure]
