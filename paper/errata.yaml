# Ambiguities of the dissertation and the reading chosen, by study. Rendered in the report.
- study: consensus
  where: Figs 2.5 and 2.7
  issue: >-
      The caption of Fig. 2.5 says prismatic lengths for K = 0.764, while the text of the first simulation (K = 0.0382) says "Figure 2.5 plots snapshots of the robot's configuration".
  reading: >-
      We follow the captions, which are consistent with each other and with the later text: Fig. 2.5 shows lengths for K = 0.764, Fig. 2.7 the snapshots for K = 0.0382, Fig. 2.8 those for K = 0.764.
- study: consensus
  where: Sec. 2.1.4, Figs 2.4-2.8
  issue: >-
      The initial configuration, the target point, the units and the prismatic joint limits of the 5-segment runs are not given.
  reading: >-
      A 90-degree constant-curvature arc of five 1-cm links (directions 10, 30, 50, 70, 90 deg), target (4, 1) cm, limits 0.2-3 cm, all in workflow/config/config.yaml. The qualitative overshoot claims depend on this choice.
- study: consensus
  where: Sec. 2.1.2, Eq. 2.2-2.3
  issue: >-
      theta_i is called a joint variable, but the proof uses omega_i = [0 0 theta_i'] as the segment's angular velocity in the global frame, and Eq. 2.3 commands every q_i independently, so the tangent continuity of a piecewise-constant-curvature robot (frame i+1 = end tangent of segment i) is not enforced.
  reading: >-
      theta_i is the orientation of segment i's frame in the global frame (GR_i = Rz(theta_i)); each segment's state is (ip_i, theta_i) and evolves by Eq. 2.3 as printed. Arc parameters (L_i, alpha_i) are recovered from ip_i by inverting Eq. 2.1.
- study: consensus
  where: Eq. 2.3-2.4
  issue: >-
      G_i^+ mixes linear and angular rates, so how the pseudo-inverse splits a command between the prismatic and the rotational rates depends on the length unit; the global vectors and the tip do not.
  reading: >-
      Lengths in metres throughout. Every reported quantity (tip error, global vectors, link lengths) is independent of this choice.
- study: consensus
  where: Eq. 2.8
  issue: >-
      The switching law is garbled in the typesetting (misplaced superscripts and parentheses).
  reading: >-
      Eq. 2.3 with E replaced by E^(l) of Eq. 2.9; l advances to l + 1 when the tip enters B_gamma^(l), and the run ends in B_gamma^(m).
- study: consensus
  where: Eq. 2.25
  issue: >-
      The matrix exponential is written to the right of P0 (P0 e^(-L t)).
  reading: >-
      e^(-L t) P0, the solution of the linear system Eq. 2.19.
- study: consensus
  where: Sec. 2.1.4, Fig. 2.9
  issue: >-
      The letter shapes, their size and place, the spacing of the points of P and the definition of the "average RMSE" are not given.
  reading: >-
      Block letters of height 4 cm from straight strokes and circular arcs (module mamp.consensus.letters), points at most 2 mm apart with every corner a point, transits between letters excluded; RMSE per letter of the tip path sampled uniformly in arc length, distance to the exact outline, averaged over the three letters. Time-uniform sampling and distance to the discretized polyline are reported too, and the RMSE is tabulated against the spacing.
- study: consensus
  where: Sec. 2.1.4, Fig. 2.5
  issue: >-
      "Large overshoots" is not defined.
  reading: >-
      A link overshoots when its length leaves the interval between its initial and its final value by more than 5 % of the final value.
- study: quaternion
  where: Eq. 3.42
  issue: >-
      The closed form rho(t) = rho0 (zeta / (1 + zeta)^2)^(k_v / 2 k_beta) omits the integration constant of Eq. 3.39-3.41: at t = 0 it gives rho0 (zeta0 / (1 + zeta0)^2)^(k_v / 2 k_beta), not rho0 (zeta0/(1+zeta0)^2 <= 1/4), and it is 0 or undefined for eta0 = 0 or infinity.
  reading: >-
      rho(t) = rho0 [ (zeta/(1+zeta)^2) / (zeta0/(1+zeta0)^2) ]^(k_v / 2 k_beta) = rho0 exp(k_v t) (cos^2(beta0/2) + sin^2(beta0/2) exp(2 k_beta t))^(-k_v / k_beta), finite for every beta0. This form is compared with the simulations; the printed form's error at t = 0 is reported.
- study: quaternion
  where: Theorem 3.2.7 vs Figs 3.14-3.19
  issue: >-
      Theorem 3.2.7 requires k_w = 2 k_v, but the gains used elsewhere are k_w = 5 k_v (Fig. 3.14, -0.1 and -0.5) and k_w = 3 k_v (Figs 3.16-3.17, -0.5 and -1.5); the gains of the obstacle runs (Figs 3.15, 3.18) are not given.
  reading: >-
      The obstacle-free runs use the stated gains (Theorem 3.2.4 only needs k_w < k_v < 0 or 0 < k_v < k_w). The obstacle runs use k_v = -0.5 and k_w = 2 k_v = -1.0 as the theorem requires; the same starts are also run with k_w = 3 k_v (the experiments' ratio) and k_w = 1.2 k_v to show what changes when the relation is violated.
- study: quaternion
  where: Eq. 3.44, proof of Theorem 3.2.7
  issue: >-
      Eq. 3.44 multiplies both v and omega of Eq. 3.28 by mu / rho. With alpha the polar angle of the position (as in Eq. 3.27 and the proof), d rho / d beta does not depend on mu, so the potential field only changes the speed along the obstacle-free path (a circle through the origin for k_w = 2 k_v, by Lemma 3.2.8) and cannot steer around an obstacle. The text's claim that any gradient-based holonomic law is adapted suggests alpha might be meant as the direction of grad phi.
  reading: >-
      Primary ("polar"): Eq. 3.44 as printed, alpha = atan2(y, x), which the proof uses. Alternative ("gradient"): alpha = direction of grad phi, everything else as printed (both equal Eq. 3.28 for phi = ||x||^2 / 2). Both are run (fig_3_15, fig_3_15_gradient, table_3_avoidance, 30 random starts per field and reading).
- study: quaternion
  where: Eq. 3.54
  issue: >-
      Substituting Eq. 3.52 into Eq. 3.45 gives mu = rho0 beta' / (k_v sin(beta0)), not sin(beta0) beta' / (k_v rho0); and the bound on beta' (Lemma 3.2.9) does not bound mu independently of the path, since beta' = k_v mu sin(beta0) / rho0 is itself proportional to mu.
  reading: >-
      Not used for any computation; collision freedom is checked directly from the recomputed clearance.
- study: quaternion
  where: Sec. 3.2.2, Figs 3.13-3.15, 3.18
  issue: >-
      The gains of Fig. 3.13, the 12 initial configurations of Fig. 3.14, the obstacle layouts (9 obstacles in a 4.5 m disk, 6 in a 2.5 m disk), the 7 initial configurations of Fig. 3.15, the field parameters (kappa, k_a, eta, d_0) and the experiments' initial configurations are not given.
  reading: >-
      All chosen and listed in workflow/config/config.yaml: Fig. 3.13 uses the gains of Fig. 3.14; Fig. 3.15 has 3 obstacles of radius 0.4 m at 1.5 m and 6 of radius 0.5 m at 3 m; the 7 starts lie 4 m from the origin at polar angles 15 + 360 k / 7 deg with beta0 = 45 deg, a rule fixed before any run and independent of the obstacles; kappa = 6, k_a = 1, eta = 0.02, d_0 = 0.5 m. Fig. 3.18 (sim) has 6 obstacles of radius 0.2 m on a 1.2 m ring, kappa = 4, d_0 = 0.3 m.
- study: quaternion
  where: Theorem 3.2.7, Fig. 3.15b
  issue: >-
      The attractive-repulsive gradient grows without bound at an obstacle, so an integrator cannot follow a colliding run to zero clearance (its steps shrink below machine precision).
  reading: >-
      A run that comes within contact_m = 1 mm of an obstacle or the boundary counts as a collision and stops there; the minimum clearance of every run is recomputed from trajectory.csv in the tests.
