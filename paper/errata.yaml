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
- study: omni
  where: Eq. 3.16
  issue: >-
      The printed LMI is garbled (its right side reads D11^T), and taken literally with the realization of Eq. 3.7-3.8
      (D11 = [I 0 0; 0 0 0]: the reference passes straight to the error) its optimum gamma = 1 is not attained: P runs to
      its floor and the gain to about 1e7.
  reading: >-
      The standard bounded-real-lemma LMI for u = K X. Reported: the literal min-gamma design (degenerate), the literal
      problem backed off to 1.05 gamma* with the smallest gain bound, and a weighted error-coordinate formulation
      (w = d, z = [e; 0.1 u]), each with gamma, K, eigenvalues and the norm by a frequency sweep and by Hamiltonian
      bisection. Our own gain in the simulations is the backed-off literal design.
- study: omni
  where: Sec. 3.1.1, Eq. 3.5, 3.9, 3.12
  issue: >-
      The mass m and the wheel distance d are not given; Eq. 3.9 adds the reference acceleration without M, and Eq. 3.12
      (with "e" where Lambda e belongs) holds only for M = I. Eq. 3.5 writes B_p = M^-1 [0; I] (a 3 x 3 times a 6 x 3).
  reading: >-
      m = 1 kg (M = I in the plane, where Eq. 3.12 holds as printed) and d = 0.1 m (only the heading channel and the
      wheel maps use it); m = 2.5 kg and the mass-corrected feedforward M x_r'' are run as alternative readings.
      B_p = [0; M^-1].
- study: omni
  where: Sec. 3.1.3, Figs 3.4 and 3.6
  issue: >-
      Whether the plotted errors use the true or the measured (noisy) state, which window "one complete cycle after the
      transient" is, and the initial state are not given.
  reading: >-
      Primary reading (fixed before any run): start at rest at the origin, true-state errors, maxima over the second
      cycle [2 pi, 4 pi] s. The grid of 32 readings (mass 1 or 2.5 kg, printed or mass feedforward, start at the origin
      or on the reference, true or measured errors, second or last cycle) is run and tabulated; each paper number is
      checked against the nearest reading, and the best single reading is reported.
- study: omni
  where: Eq. 3.19
  issue: >-
      The noise vector is printed with five entries and a stray transpose; the disturbance with four column slots for
      three entries.
  reading: >-
      n = [0.15 sin 2t, 0.1 sin 3t, 0, 0.25 sin 4t, 0.25 sin 2t, 0] (the text says the first three entries hit the pose,
      the last three the twist) and d = [0.05 sin(t/2), 0.15 sin(t/4), 0], a wrench added to the control input
      (B1 = [0 B_p 0]).
- study: omni
  where: Eq. 3.21-3.22
  issue: >-
      The first row of the odometry matrix of Eq. 3.21 reads [2r/3, -r/3, +r/3], but Eq. 3.22 (the torque map) is the
      transpose of [2r/3, -r/3, -r/3]; only the latter is symmetric for wheels 120 degrees apart.
  reading: >-
      [2r/3, -r/3, -r/3], so that Eq. 3.22 is the transpose of Eq. 3.21 and wheel power equals body power (tested).
      r = 0.03 m (chosen).
- study: omni
  where: Sec. 3.1 abstract
  issue: >-
      "Up to 47.8 % and 45.8 %" decreases: the experimental numbers give 72.5 % (circle pose), 45.8 % (circle twist),
      47.8 % (bowtie pose) and 41.7 % (bowtie twist).
  reading: >-
      Listed as not-computational (no data); the abstract's pair mixes the two references.
