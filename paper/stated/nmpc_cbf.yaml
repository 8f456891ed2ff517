# Every computed number stated in Sec. 3.4 (Sec. 3.4.1-3.4.4, captions of Figs 3.43-3.47), with the claims that
# check it. The section reports no measured value (no time, error or distance): its results are statements (the
# robots track their trajectories without collisions in the three scenarios; the videos).
#
# Left out as parameters (inputs given by the text): Ts = 0.05 s, N_P = 30, beta in [0.1, 0.2], Q = diag(2, 2, 0.5),
# R = diag(0.5, 0.05), the Burger's v in [-0.22, 0.22] m/s and omega in [-2.84, 2.84] rad/s and the bounds used,
# v in [0, 0.2] m/s and omega in [-1.5, 1.5] rad/s (Sec. 3.4.3), the four robots and three obstacles of the
# scenarios. Checked as statements with no number (claims without an entry here): the CBCs hold
# (nmpc_cbf.*.cbc_holds), the robots return to their trajectories (nmpc_cbf.*.returns), no deadlock
# (nmpc_cbf.*.no_deadlock), a small beta keeps a wide margin (nmpc_cbf.*.beta_margin), each of three paths cuts an
# obstacle in the Intersection Cross (nmpc_cbf.cross_layout.paths_cut_obstacles, a design check), two lane changes
# (nmpc_cbf.change_layout.two_changes, a design check).
- where: Sec. 3.4 (introduction), Sec. 3.4.3
  quote: "We validate the effectiveness of our approach at enforcing safe multirobot navigation in 3D simulations of three different trajectory tracking scenarios with four nonholonomic WMRs and three static obstacles."
  value: 3
  unit: scenarios in which the robots navigate without collisions
  claims: [nmpc_cbf.gazebo, nmpc_cbf.cross_obs_cbc01.no_collision, nmpc_cbf.merge_obs_cbc01.no_collision,
           nmpc_cbf.change_obs_cbc01.no_collision, nmpc_cbf.cross_obs_cbc01.no_deadlock,
           nmpc_cbf.merge_obs_cbc01.no_deadlock, nmpc_cbf.change_obs_cbc01.no_deadlock]
