# Every computed number stated in Sec. 3.2 (Sec. 3.2.1-3.2.3, captions of Figs 3.12-3.19), with the claims
# that check it. Parameters given by the text (gains of the captions of Figs 3.14 and 3.16, k_w = 2 k_v of
# Theorem 3.2.7, m = -1, 0, 1 of Fig. 3.13, the 9 obstacles in a 4.5 m disk of Fig. 3.15 and the 6 obstacles
# in a 2.5 m boundary of the experiments) are inputs and are left out. The section states no table.
- where: Sec. 3.2.2, Fig. 3.14
  quote: "we simulated the position controller for 12 different initial configurations of the robot"
  value: 12
  unit: runs stabilized to the origin ("From each initial configuration ... the robot is successfully stabilized")
  claims: [quaternion.fig_3_14_converge]
- where: Remark 3.2.6, Fig. 3.14
  quote: "negative gains can be used when $\\beta(0)=2 m \\pi$ (cases 4 and 6 in Fig. 3.14)"
  value: 4
  unit: case of Fig. 3.14 that converges with negative gains from beta0 = 2 m pi
  claims: [quaternion.remark_special_converge, quaternion.remark_other_sign_diverges]
- where: Remark 3.2.6, Fig. 3.14
  quote: "negative gains can be used when $\\beta(0)=2 m \\pi$ (cases 4 and 6 in Fig. 3.14)"
  value: 6
  unit: case of Fig. 3.14 that converges with negative gains from beta0 = 2 m pi
  claims: [quaternion.remark_special_converge, quaternion.remark_other_sign_diverges]
- where: Remark 3.2.6, Fig. 3.14
  quote: "positive controller gains can be used when $\\beta(0)=(2 m+1) \\pi$ (cases 7 and 10 in Fig. 3.14)"
  value: 7
  unit: case of Fig. 3.14 that converges with positive gains from beta0 = (2 m + 1) pi
  claims: [quaternion.remark_special_converge, quaternion.remark_other_sign_diverges]
- where: Remark 3.2.6, Fig. 3.14
  quote: "positive controller gains can be used when $\\beta(0)=(2 m+1) \\pi$ (cases 7 and 10 in Fig. 3.14)"
  value: 10
  unit: case of Fig. 3.14 that converges with positive gains from beta0 = (2 m + 1) pi
  claims: [quaternion.remark_special_converge, quaternion.remark_other_sign_diverges]
- where: Sec. 3.2.2, Fig. 3.15
  quote: "We tested the controller for 7 different initial robot configurations."
  value: 7
  unit: runs that avoid every obstacle and reach the origin ("in all cases, the robot successfully avoids collisions")
  claims: [quaternion.fig_3_15_nav_converge, quaternion.fig_3_15_art_converge, quaternion.fig_3_15_nav_no_collision,
           quaternion.fig_3_15_art_no_collision]
- where: Sec. 3.2.2, Figs 3.16-3.17 (experiments)
  quote: "Figures 3.16a and 3.16b display the robot's trajectory during four of the experiments"
  value: 4
  unit: experiments
  claims: [quaternion.experiments_position]
