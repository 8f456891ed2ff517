# Every computed number stated in Sec. 2.2 of the dissertation (text, captions, Table 2.1), each with the claims
# that check it (paper/claims.yaml). Parameters given by the text (N = 20, m = 21, gamma = 0.05, alpha = 0.095,
# 0.25 m, 5 m, K = 20, the 120 deg joint layout) are inputs, not results, and are left out.
- where: Sec. 2.2 (opening paragraph)
  quote: "tracks the reference trajectories with average root-mean-square errors that are less than $0.3 \\%$ of the robot's initial length"
  value: 0.3
  unit: "% of the initial length"
  claims: [octopus.rmse_line, octopus.rmse_ellipse, octopus.rmse_sinusoid, octopus.rmse_reach, octopus.rmse_fetch]
- where: Sec. 2.2.3, Fig. 2.12 caption
  quote: "Tracking the Linear Trajectory Eq. (2.63). Average Tracking RMSE $=0.032 \\mathrm{~cm}$."
  value: 0.032
  unit: cm
  claims: [octopus.rmse_line_cm, octopus.rmse_line_cm@taper, octopus.rmse_line_cm@taper_wln]
- where: Sec. 2.2.3, Fig. 2.13 caption
  quote: "Tracking the Elliptical Trajectory (2.64). Average Tracking RMSE $=0.044 \\mathrm{~cm}$."
  value: 0.044
  unit: cm
  claims: [octopus.rmse_ellipse_cm, octopus.rmse_ellipse_cm@taper, octopus.rmse_ellipse_cm@taper_wln]
- where: Sec. 2.2.3, Fig. 2.14 caption
  quote: "Tracking the Sinusoidal Trajectory Eq. (2.65). Average Tracking RMSE $=0.049 \\mathrm{~cm}$."
  value: 0.049
  unit: cm
  claims: [octopus.rmse_sinusoid_cm, octopus.rmse_sinusoid_cm@taper, octopus.rmse_sinusoid_cm@taper_wln]
- where: Sec. 2.2.3, Fig. 2.15 caption
  quote: "Average Tracking RMSEs for Reaching and Fetching Are 0.051 cm and 0.057 cm , Respectively."
  value: 0.051
  unit: cm
  claims: [octopus.rmse_reach_cm, octopus.rmse_reach_cm@taper, octopus.rmse_reach_cm@taper_wln]
- where: Sec. 2.2.3, Fig. 2.15 caption
  quote: "Average Tracking RMSEs for Reaching and Fetching Are 0.051 cm and 0.057 cm , Respectively."
  value: 0.057
  unit: cm
  claims: [octopus.rmse_fetch_cm, octopus.rmse_fetch_cm@taper, octopus.rmse_fetch_cm@taper_wln]
- where: Sec. 2.2.3
  quote: "These values are at most about $0.285 \\%$ of the initial length of the robot, indicating the effectiveness of the control strategy."
  value: 0.285
  unit: "% of the initial length"
  claims: [octopus.rmse_max_percent, octopus.rmse_max_percent@taper, octopus.rmse_max_percent@taper_wln]
- where: Sec. 2.2.3
  quote: "the robot did not exhibit effective performance at position and tracking control when the number of segments was lower than 15"
  value: 15
  unit: segments
  claims: [octopus.segments_below_15_ineffective]
- where: Sec. 2.2.3, Table 2.1 (N = 10)
  quote: "| Calculation time (ms) | 32.14 | 77.48 | 91.17 | 135.84 | 192.66 |"
  value: 32.14
  unit: ms
  claims: [octopus.table_2_1_n10, octopus.table_2_1_n10@taper, octopus.table_2_1_n10@taper_wln, octopus.table_2_1_superlinear]
- where: Sec. 2.2.3, Table 2.1 (N = 15)
  quote: "| Calculation time (ms) | 32.14 | 77.48 | 91.17 | 135.84 | 192.66 |"
  value: 77.48
  unit: ms
  claims: [octopus.table_2_1_n15, octopus.table_2_1_n15@taper, octopus.table_2_1_n15@taper_wln, octopus.table_2_1_superlinear]
- where: Sec. 2.2.3, Table 2.1 (N = 20)
  quote: "| Calculation time (ms) | 32.14 | 77.48 | 91.17 | 135.84 | 192.66 |"
  value: 91.17
  unit: ms
  claims: [octopus.table_2_1_n20, octopus.table_2_1_n20@taper, octopus.table_2_1_n20@taper_wln, octopus.table_2_1_superlinear]
- where: Sec. 2.2.3, Table 2.1 (N = 25)
  quote: "| Calculation time (ms) | 32.14 | 77.48 | 91.17 | 135.84 | 192.66 |"
  value: 135.84
  unit: ms
  claims: [octopus.table_2_1_n25, octopus.table_2_1_n25@taper, octopus.table_2_1_n25@taper_wln, octopus.table_2_1_superlinear]
- where: Sec. 2.2.3, Table 2.1 (N = 30)
  quote: "| Calculation time (ms) | 32.14 | 77.48 | 91.17 | 135.84 | 192.66 |"
  value: 192.66
  unit: ms
  claims: [octopus.table_2_1_n30, octopus.table_2_1_n30@taper, octopus.table_2_1_n30@taper_wln, octopus.table_2_1_superlinear, octopus.step_under_1ms_at_30]
