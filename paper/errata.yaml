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
