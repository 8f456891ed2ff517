# Every computed number stated in Sec. 3.5 (Sec. 3.5.1-3.5.5, captions of Figs 3.48-3.54), with the claims that
# check it. The section reports no measured value (no time, distance or error): its results are statements (the
# robots reach their goals without collision, the limitation with fast aligned obstacles, Proposition 1) checked
# as qualitative claims in paper/claims.yaml.
#
# Left out as parameters (inputs given by the text): N_p = 10-20, T_s = 0.01-0.05 s, Q = diag(5, 5, 0.05),
# R = diag(2, 0.5), l_r = 0.01, S = 50, delta = 0.2 m, n_epochs = 20, beta = 0.1-0.2 (Sec. 3.5.2), the hidden
# widths 32-32-16-16-8 (Sec. 3.5.2), e_ref = 0.1 (Algorithm 6), the counts of robots (1, 4) and obstacles (6, 2)
# of scenarios 1-2 (Sec. 3.5.3), "two of these scenarios" presented (Sec. 3.5.3).
- where: Sec. 3.5.3 (experimental tests)
  quote: "we implemented the NMPC-LBF method on a single robot in three different scenarios in which the robot should stabilize to its goal pose in environment with one or two unknown static obstacle(s)"
  value: 3
  unit: physical experiments
  claims: [nmpc_lbf.experiments]
