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
- study: octopus
  where: Sec. 2.2.3, Eq. 2.42
  issue: >-
      "The parameter alpha, the ratio between the radii of each segment's base and end-effector, was initially set to 0.095." Read per segment with the platforms shared (iA = i-1B, Eq. 2.41), the tip radius of 20 segments would be 0.25 x 0.095^19 = 1e-20 m, which is impossible.
  reading: >-
      0.095 is the taper of the whole arm: tip radius / base radius. Each segment has alpha = 0.095^(1/N) (0.889 for N = 20) and base radius 0.25 alpha^(i-1) m; the volume is shared equally and Eq. 2.43 gives lengths from 1.2 cm (base) to 1.06 m (tip) summing to 5 m. During a run each segment keeps its alpha and its radii follow Eq. 2.44 from its own length. The spread over 0.095, 0.358 (= 0.95^20, alpha = 0.95 per segment, a one-digit typo) 0.7 and 1 (no taper) is tabulated (table_2_taper) because it decides whether the ellipse and reach runs work.
- study: octopus
  where: Eq. 2.41
  issue: >-
      The printed B has columns at 90, 90, 210, 210, 330, 330 deg against A's 150, 150, 270, 270, 30, 30 deg, so legs 1 and 2 (and 3 and 4, 5 and 6) join the same two points: every segment Jacobian (Eq. 2.48) is singular.
  reading: >-
      B's columns shifted by one (90, 210, 210, 330, 330, 90 deg): every base joint connects to its two neighbouring end-effector joints, the usual 3-3 (octahedral) Gough-Stewart platform. A test shows the printed pattern singular and ours regular.
- study: octopus
  where: Eq. 2.40
  issue: >-
      The expanded leg length omits the rotation of the end-effector joints (it reads p + b^T b + ... with no R) and misplaces a parenthesis.
  reading: >-
      l_k,i = ||p_i + R_i b_k,i - a_k,i|| in frame i-1, which is Eq. 2.38 with Eq. 2.39 substituted, before expansion.
- study: octopus
  where: Eq. 2.49-2.50
  issue: >-
      With Murray's adjoint about the global origin the upper half of J_robot is the spatial velocity, not the tip's linear velocity that Eq. 2.54 needs; the adjoint of block i is written with T_(i-1) but J_i's twist is that of segment i's end-effector.
  reading: >-
      Each block is Ad J_i with the adjoint of Eq. 2.49 taken about the tip: [G R_(i-1), hat(o_i - p_tip) G R_(i-1); 0, G R_(i-1)], o_i the end-effector origin of segment i. Its upper half is then exactly the tip's linear velocity (checked against finite differences), as the text requires.
- study: octopus
  where: Figs 2.12-2.15 captions, Sec. 2.2.3
  issue: >-
      The captions give average RMSEs of 0.032-0.057 cm, and the text says these are "at most about 0.285 %" of the initial length; 0.057 cm is 0.0114 % of 5 m (0.285 % is 0.057 / 20, as if the length were 20 units). With gamma = 0.05 m the tip cuts each corner of the path by up to gamma, so sub-millimetre RMSEs are not attainable in metres either. The RMSE's definition is not given.
  reading: >-
      SI units throughout, gamma = 0.05 m. RMSE of the tip path from its entry into the start point's ball to the end, sampled every 5 mm of arc length, distance to the exact curve (the distance to the polyline of the 21 points is also reported). The caption values cannot be pinned; the claims check the text's stated bound instead: RMSE below 0.3 % of 5 m (1.5 cm).
- study: octopus
  where: Sec. 2.2.3
  issue: >-
      "Not effective" below 15 segments is not defined, and neither are the magnitudes of the four motions that each trajectory "exhibits".
  reading: >-
      A run is effective when all 21 points are reached within 3 dwell times of Eq. 2.62 each, J_v keeps full rank, no segment collapses onto its base, and the RMSE is within 0.3 % of the length. A motion is exhibited when the total length rises or falls by 1 % (elongation, shortening), the base-to-tip normal angle exceeds 10 deg (bending), or some segment's relative torsion exceeds 1 deg (twisting). All thresholds were written before the runs.
- study: octopus
  where: Figs 2.12b-2.15c
  issue: >-
      The reference is parametrized by t in [0, 1], but the tracker's time is set by the dwell times of Eq. 2.62, so the "desired position over time" has no time axis of its own.
  reading: >-
      Each of the 21 points is drawn at the time the tip enters its gamma-ball; the tracked tip is drawn over the simulated time.
