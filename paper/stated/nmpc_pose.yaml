# Every computed number stated in Sec. 3.3 (Sec. 3.3.1-3.3.6, Table 3.1, captions of Figs 3.20-3.42), with the
# claims that check it. The section reports no measured value (no time, error or distance): its results are
# statements (all robots reach their goals without collision or deadlock, in six scenarios) and the tuning
# guidance of Sec. 3.3.5.
#
# Left out as parameters (inputs given by the text): the velocity bounds 0.22 m/s and 2.84 rad/s (Sec. 3.3.3) and
# the experiment's 0.15 m/s and 1.5 rad/s (Scenario 3), the IPOPT options 1e-8, 1e-6 and 2000 (Algorithm 1),
# Q = diag(1, 5, 0.1) and R = diag(0.5, 0.05) (Eq. 3.79), every Ts and N_P of Table 3.1 (simulation and experiment
# columns), the goal poses of the captions of Figs 3.24-3.29, the robot counts m = 1-6 of the scenarios.
#
# Left out as advice or definitions, not results of a computation (not checkable as numbers here):
# - "we may define N_C as 10%-20% of N_P, as is standard in MPC design" (Sec. 3.3.5): a convention quoted from
#   MPC practice, not an observation of the section; the engine (src/mamp/nmpc, owned by another issue) fixes
#   N_C = N_P as every run of the dissertation does, so the related statement "the smaller the control horizon,
#   the lower the computational cost" is not checked here either (it needs the move blocking of Eq. 3.63).
# - "q11 and q22 ... (e.g., 10 to 50 times larger) than q33", "r11 ... (e.g., 10 times larger) than r22"
#   (Sec. 3.3.5): examples of a weighting choice (Eq. 3.79 follows them: 1/0.1 = 10, 5/0.1 = 50, 0.5/0.05 = 10).
# - d_min "twice the diameter of the smallest circle ... that completely encloses the robot" (Sec. 3.3.3): the
#   definition of a parameter; the values used and why are in paper/errata.yaml (Eq. 3.68, Sec. 3.3.3).
# - "If N_P is large, then the MPC method may produce overly conservative optimal control velocities": no
#   number or criterion for "overly conservative"; the cost side of a large N_P is checked (np_larger_*).
# Checked as statements with no number (claims without an entry here): "reducing T_s increases the computational
# cost" (nmpc_pose.ts_smaller_raises_cost_*), "increasing N_P raises the computational cost"
# (nmpc_pose.np_larger_raises_cost_*), "too small N_P -> deadlock" (nmpc_pose.deadlock*_short_horizon_fails).
- where: Sec. 3.3 (introduction), Sec. 3.3.4
  quote: "validate its effectiveness at producing collision-free multirobot navigation in six different scenarios, both in simulations and physical experiments"
  value: 6
  unit: scenarios in which all robots reach their goals without collision or deadlock
  claims: [nmpc_pose.experiments, nmpc_pose.gazebo, nmpc_pose.m1.reached, nmpc_pose.m2.reached, nmpc_pose.m3.reached,
           nmpc_pose.sc1_sim.reached, nmpc_pose.sc2_sim.reached, nmpc_pose.sc3_sim.reached]
- where: Sec. 3.3.5 (tuning N_P)
  quote: "Based on our empirical observations, our recommendation is to set $N_{P}$ between 25 and 110 time steps."
  value: 25
  unit: time steps (lower end of the recommended prediction horizon)
  claims: [nmpc_pose.sc1_np25.reached, nmpc_pose.sc1_np25.min_distance]
- where: Sec. 3.3.5 (tuning N_P)
  quote: "Based on our empirical observations, our recommendation is to set $N_{P}$ between 25 and 110 time steps."
  value: 110
  unit: time steps (upper end of the recommended prediction horizon)
  claims: [nmpc_pose.sc1_np110.reached, nmpc_pose.sc1_np110.min_distance]
