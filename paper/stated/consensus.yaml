# Every computed number the dissertation states in Sec. 2.1 (text, captions), each with the claims
# (paper/claims.yaml) that check it. Parameters given by the text (N = 5 and 15, K = 0.0382, 0.764
# and 0.25, gamma = 0.01 cm, the 15-cm initial length) are inputs, not stated results, and are left out.
- where: Sec. 2.1 (introduction)
  quote: "a simulated 15-link robot can track a complex reference trajectory with an average root-mean-square error of only $0.16 \\%$ of the"
  value: 0.16
  unit: "% of initial length"
  claims: [consensus.asu_rmse_percent]
- where: Sec. 2.1.4
  quote: "We consider a 5 -segment continuum robot for which $\\lambda_{2}(\\vec{L})=0.382$"
  value: 0.382
  unit: "1/s"
  claims: [consensus.lambda2]
- where: Sec. 2.1.4, Fig. 2.4
  quote: "the fact that $\\lambda_{2}(\\vec{L})>0.0382$ causes the prismatic joints to converge to their common steady-state value more quickly than in the first simulation, in which $K=0.0382$"
  value: 0.0382
  unit: "1/s"
  claims: [consensus.consensus_rate_slow, consensus.consensus_rate_fast]
- where: Sec. 2.1.4, Fig. 2.5
  quote: "Since $\\lambda_{2}(\\vec{L})<K$ in this case, $\\lambda_{2}(\\vec{L})=0.382$ governs the asymptotic convergence rate of the consensus dynamics"
  value: 0.382
  unit: "1/s"
  claims: [consensus.consensus_rate_fast, consensus.dispersion_rate_is_min]
- where: Sec. 2.1.4, Fig. 2.5
  quote: "the lengths of the prismatic joints are still changing significantly, two with large overshoots (see Fig. 2.5)"
  value: 2
  unit: links overshooting
  claims: [consensus.two_overshoots_above_lambda2]
- where: Sec. 2.1.4, Fig. 2.8
  quote: "The fifth link undergoes a large elongation, which could exceed its prismatic joint limit in practice."
  value: 5
  unit: link index
  claims: [consensus.fifth_link_large_elongation]
- where: Sec. 2.1.4, Fig. 2.9
  quote: "computing the average root-mean-square error (RMSE) between the reference trajectory and the trajectory of the robot's tip. This value is 0.024 cm"
  value: 0.024
  unit: cm
  claims: [consensus.asu_rmse]
- where: Sec. 2.1.4, Fig. 2.9
  quote: "This value is 0.024 cm , which is $0.16 \\%$ of the initial length of the robot $(15 \\mathrm{~cm})$."
  value: 0.16
  unit: "% of initial length"
  claims: [consensus.asu_rmse_percent]
- where: Fig. 2.9 caption
  quote: "The Average RMSE of Tracking is 0.024 cm ."
  value: 0.024
  unit: cm
  claims: [consensus.asu_rmse]
