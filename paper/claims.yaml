# Every checkable statement the dissertation makes about a computation.
# Each band was written before the reproduced number was seen; band_reason says why it
# is that wide. metric: <scenario>:<key> of results/<study>/<scenario>/metrics.json, or
# an arithmetic expression of {<scenario>:<key>} references.
# kind: quantitative (reproduced/failed), qualitative (a predicate stands in for a number
# the paper does not pin down), not-computational (a physical experiment, never faked).

# ---------------------------------------------------------------- Sec. 2.1 consensus
- id: consensus.lambda2
  study: consensus
  where: Sec. 2.1.4
  statement: The chain graph of the 5-segment robot has lambda2(L) = 0.382.
  paper: 0.382
  unit: "1/s"
  kind: quantitative
  metric: regulation_slow:lambda2
  band: {abs: 5.0e-4}
  band_reason: The paper rounds to three decimals; the eigenvalue is computed to machine precision.
  note: lambda2 of the path graph P5, 2(1 - cos(pi/5)) = 0.381966.

- id: consensus.tip_exponential_slow
  study: consensus
  where: Eq. 2.26, Fig. 2.6
  statement: With K = 0.0382 the tip error norm follows ||E0|| exp(-K t) exactly.
  paper: exact
  unit: relative deviation
  kind: quantitative
  metric: regulation_slow:tip_error_max_rel_deviation
  band: {max: 1.0e-6}
  band_reason: Exact by Eq. 2.23-2.26; the joint-space simulation (rtol 1e-11) may only add integration error, far below 1e-6. Compared while ||E|| >= gamma.
  note: The simulation integrates the joint state under Eq. 2.3; the tip error is recomputed from the joint state by forward kinematics.

- id: consensus.tip_exponential_fast
  study: consensus
  where: Eq. 2.26, Fig. 2.6
  statement: With K = 0.764 the tip error norm follows ||E0|| exp(-K t) exactly.
  paper: exact
  unit: relative deviation
  kind: quantitative
  metric: regulation_fast:tip_error_max_rel_deviation
  band: {max: 1.0e-6}
  band_reason: Exact by Eq. 2.23-2.26; integration error (rtol 1e-11) stays far below 1e-6 over the run.
  note: Compared while ||E|| >= gamma.

- id: consensus.faster_with_larger_gain
  study: consensus
  where: Fig. 2.6 caption
  statement: K = 0.764 brings the tip into the gamma-ball faster than K = 0.0382.
  paper: faster
  unit: time ratio slow / fast
  kind: qualitative
  metric: "{regulation_slow:gamma_entry_time_s} / {regulation_fast:gamma_entry_time_s}"
  band: {min: 1.0}
  band_reason: The paper gives no times; the predicate is that the ratio exceeds 1 (Eq. 2.37 predicts 0.764 / 0.0382 = 20 from the same start).
  note: Same initial configuration and target for both gains (chosen; not given).

- id: consensus.closed_form_slow
  study: consensus
  where: Eq. 2.27-2.28
  statement: The global chord vectors follow the spectral closed form of Eq. 2.28 (K = 0.0382).
  paper: exact
  unit: relative deviation
  kind: quantitative
  metric: regulation_slow:closed_form_max_rel_deviation
  band: {max: 1.0e-6}
  band_reason: Exact for the linear consensus system of Eq. 2.19; only integration error remains.
  note: max over t of ||P_sim(t) - P_2.28(t)|| / ||P(0)||.

- id: consensus.closed_form_fast
  study: consensus
  where: Eq. 2.27-2.28
  statement: The global chord vectors follow the spectral closed form of Eq. 2.28 (K = 0.764).
  paper: exact
  unit: relative deviation
  kind: quantitative
  metric: regulation_fast:closed_form_max_rel_deviation
  band: {max: 1.0e-6}
  band_reason: Exact for the linear consensus system of Eq. 2.19; only integration error (rtol 1e-11) remains.
  note: max over t of ||P_sim(t) - P_2.28(t)|| / ||P(0)||.

- id: consensus.limit_slow
  study: consensus
  where: Eq. 2.33, Theorem 2.1.3
  statement: Every segment vector converges to p_d / N (K = 0.0382).
  paper: p_d / N
  unit: relative error at the end of the run
  kind: quantitative
  metric: regulation_slow:limit_max_rel_error
  band: {max: 1.0e-4}
  band_reason: The run lasts 400 s = 15.3 / K, so the slowest mode has decayed by exp(-15.3) = 2e-7 times its (order-one to ten) initial weight; 1e-4 leaves room for that weight only.
  note: max_i ||Gp_i(T) - p_d/N|| / ||p_d/N||.

- id: consensus.limit_fast
  study: consensus
  where: Eq. 2.33, Theorem 2.1.3
  statement: Every segment vector converges to p_d / N (K = 0.764).
  paper: p_d / N
  unit: relative error at the end of the run
  kind: quantitative
  metric: regulation_fast:limit_max_rel_error
  band: {max: 1.0e-4}
  band_reason: The run lasts 60 s = 22.9 / lambda2; the slowest mode has decayed by exp(-22.9) = 1e-10.
  note: max_i ||Gp_i(T) - p_d/N|| / ||p_d/N||.

- id: consensus.dwell_regulation_slow
  study: consensus
  where: Eq. 2.37
  statement: The tip enters the gamma-ball at T = -(1/K) log(gamma / ||E0||) (K = 0.0382).
  paper: Eq. 2.37
  unit: relative error
  kind: quantitative
  metric: regulation_slow:gamma_entry_time_rel_error
  band: {max: 1.0e-6}
  band_reason: Exact by Eq. 2.36; the event is located by the solver to far better than 1e-6.
  note: Entry time found by the solver's event detection on ||E|| = gamma.

- id: consensus.dwell_regulation_fast
  study: consensus
  where: Eq. 2.37
  statement: The tip enters the gamma-ball at T = -(1/K) log(gamma / ||E0||) (K = 0.764).
  paper: Eq. 2.37
  unit: relative error
  kind: quantitative
  metric: regulation_fast:gamma_entry_time_rel_error
  band: {max: 1.0e-6}
  band_reason: Exact by Eq. 2.36; the solver's event location is accurate to far better than 1e-6.
  note: Entry time found by the solver's event detection on ||E|| = gamma.

- id: consensus.no_overshoot_below_lambda2
  study: consensus
  where: Sec. 2.1.4, Fig. 2.4
  statement: With K = 0.0382 < lambda2 the link lengths converge without overshoot.
  paper: 0
  unit: links overshooting
  kind: qualitative
  metric: regulation_slow:overshoot_count
  band: {equals: 0}
  band_reason: The initial configuration is not given, so the lengths cannot be compared; the predicate is the text's statement that no link overshoots.
  note: A link overshoots when its length leaves the range between its initial and final value by more than 5 % of the final length. Initial configuration (a 90-degree arc of 1-cm links) and target chosen.

- id: consensus.two_overshoots_above_lambda2
  study: consensus
  where: Sec. 2.1.4, Fig. 2.5
  statement: With K = 0.764 > lambda2 two links overshoot ("two with large overshoots").
  paper: 2
  unit: links overshooting
  kind: qualitative
  metric: regulation_fast:overshoot_count
  band: {equals: 2}
  band_reason: The count depends on the unknown initial configuration; the predicate is the text's count of two.
  note: Same definition of overshoot, configuration and target as for K = 0.0382.

- id: consensus.asu_rmse
  study: consensus
  where: Sec. 2.1.4, Fig. 2.9
  statement: The 15-link robot tracks "ASU" with an average RMSE of 0.024 cm, 0.16 % of its 15-cm length.
  paper: 0.16
  unit: "% of initial length"
  kind: qualitative
  metric: asu:rmse_mean_percent_of_length
  band: {max: 0.16}
  band_reason: The letter shapes, their size, the point spacing and the RMSE definition are not given, so 0.024 cm cannot be pinned; the predicate is the paper's point, an average RMSE no larger than 0.16 % of the length, on our documented letters at a 2-mm spacing fixed before the run.
  note: RMSE per letter of the tip path (arc-length samples) against the exact letter outline, averaged over A, S and U; transits between letters excluded. The table of RMSE versus spacing shows how it depends on the spacing.

- id: consensus.asu_all_points_reached
  study: consensus
  where: Corollary 2.1.4
  statement: The switching controller brings the tip into the gamma-ball of every point of P in finite time.
  paper: 0
  unit: points missed
  kind: quantitative
  metric: asu:switch_failures
  band: {equals: 0}
  band_reason: Corollary 2.1.4 guarantees it; a switch counts as missed if it takes longer than 3 x Eq. 2.37's dwell time.
  note: Every one of the points of the designed "ASU" path.

- id: consensus.asu_dwell_times
  study: consensus
  where: Eq. 2.37
  statement: Each dwell time of the switching tracker equals -(1/K) log(gamma / ||E_tl||).
  paper: Eq. 2.37
  unit: max relative error
  kind: quantitative
  metric: asu:dwell_max_rel_deviation
  band: {max: 1.0e-5}
  band_reason: Exact by Eq. 2.36 with E_tl measured at each switch; integration (rtol 1e-10) and event location leave errors far below 1e-5.
  note: Over every switching interval of the ASU run.

- id: consensus.asu_within_gamma_of_polyline
  study: consensus
  where: Eq. 2.8, 2.35
  statement: Between two points the tip moves in a straight line from within gamma of the first to the second, so it never leaves a gamma-tube around the polyline through P.
  paper: 1.0e-4
  unit: m
  kind: quantitative
  metric: asu:max_deviation_polyline_m
  band: {max: 1.0001e-4}
  band_reason: The tip obeys E' = -K E (Eq. 2.34), a straight line to the target; gamma = 1e-4 m bounds the offset at each switch, plus 0.01 % for integration and resampling.
  note: Distance of arc-length samples of the tip path to the polyline through the points of each letter.

- id: consensus.rmse_grows_with_spacing
  study: consensus
  where: beyond the dissertation
  statement: The ASU RMSE grows with the spacing of the points of P.
  paper: not reported
  unit: predicate
  kind: qualitative
  metric: asu_spacing:rmse_increases_with_spacing
  band: {equals: true}
  band_reason: The tip cuts the chords between points, so a coarser spacing must deviate more from the curved strokes.
  note: Spacings 1, 2, 5 and 10 mm; tables/table_2_rmse_spacing gives the values.

- id: consensus.tip_rate_is_K
  study: consensus
  where: Eq. 2.24-2.26
  statement: Over K / lambda2 in [0.05, 20] and N in {3, 5, 10, 20}, the tip error decays at exactly K.
  paper: K
  unit: max relative error of the fitted rate
  kind: quantitative
  metric: rate_sweep:tip_rate_max_rel_error
  band: {max: 1.0e-4}
  band_reason: Exact; the log-linear fit over four decades of an exact exponential sees only integration error (rtol 1e-12).
  note: 48 runs of the joint-space model; fit where the error is between 1e-8 and 1e-4 of its initial value.

- id: consensus.dispersion_rate_is_min
  study: consensus
  where: Eq. 2.28
  statement: Over the same runs, the disagreement of the segment vectors decays asymptotically at min(K, lambda2).
  paper: min(K, lambda2)
  unit: max relative error of the fitted rate
  kind: quantitative
  metric: rate_sweep:dispersion_rate_max_rel_error
  band: {max: 0.05}
  band_reason: The rate is asymptotic; a fit over a finite window (1e-4 to 1e-8 of the initial disagreement) keeps a bias from the next-slowest mode, of order exp(-gap t); the grid avoids K = lambda2, where t exp(-K t) would bias it further. 5 % covers that bias, not a wrong rate (the rates differ by a factor 1.3 or more).
  note: Disagreement sqrt(sum_i ||Gp_i - mean||^2).

- id: consensus.sweep_all_fitted
  study: consensus
  where: Eq. 2.24-2.28
  statement: Every run of the sweep reaches the fit window (enough samples to fit both rates).
  paper: 0
  unit: runs without a fit
  kind: quantitative
  metric: rate_sweep:unfitted_runs
  band: {equals: 0}
  band_reason: A run without a fit would silently drop out of the two rate claims above.
  note: At least 10 samples inside the fit window for both signals.

# ---------------------------------------------------------------- Sec. 2.2 octopus
- id: octopus.rmse_line
  study: "octopus"
  where: "Fig. 2.12 caption, Sec. 2.2.3"
  statement: "The tip tracks the line of Eq. 2.63 with an average RMSE below 0.3 % of the initial length (the caption gives 0.032 cm)."
  paper: 0.032
  unit: "% of the 5 m initial length"
  kind: "qualitative"
  metric: "line:rmse_percent_of_length"
  band: {max: 0.3}
  band_reason: "The RMSE's definition is not given and its unit is inconsistent with the text (0.057 cm is 0.0114 % of 5 m, not the 0.285 % stated; errata), so the caption value cannot be pinned. The predicate is the text's own bound, stated twice: average RMSEs less than 0.3 % of the robot's initial length."
  note: "RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the exact curve; gamma = 0.05 m. The distance to the polyline of the 21 points is in the metrics (rmse_polyline_cm)."

- id: octopus.rmse_ellipse
  study: "octopus"
  where: "Fig. 2.13 caption, Sec. 2.2.3"
  statement: "The tip tracks the ellipse of Eq. 2.64 with an average RMSE below 0.3 % of the initial length (the caption gives 0.044 cm)."
  paper: 0.044
  unit: "% of the 5 m initial length"
  kind: "qualitative"
  metric: "ellipse:rmse_percent_of_length"
  band: {max: 0.3}
  band_reason: "The RMSE's definition is not given and its unit is inconsistent with the text (0.057 cm is 0.0114 % of 5 m, not the 0.285 % stated; errata), so the caption value cannot be pinned. The predicate is the text's own bound, stated twice: average RMSEs less than 0.3 % of the robot's initial length."
  note: "RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the exact curve; gamma = 0.05 m. The distance to the polyline of the 21 points is in the metrics (rmse_polyline_cm)."

- id: octopus.rmse_sinusoid
  study: "octopus"
  where: "Fig. 2.14 caption, Sec. 2.2.3"
  statement: "The tip tracks the sinusoid of Eq. 2.65 with an average RMSE below 0.3 % of the initial length (the caption gives 0.049 cm)."
  paper: 0.049
  unit: "% of the 5 m initial length"
  kind: "qualitative"
  metric: "sinusoid:rmse_percent_of_length"
  band: {max: 0.3}
  band_reason: "The RMSE's definition is not given and its unit is inconsistent with the text (0.057 cm is 0.0114 % of 5 m, not the 0.285 % stated; errata), so the caption value cannot be pinned. The predicate is the text's own bound, stated twice: average RMSEs less than 0.3 % of the robot's initial length."
  note: "RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the exact curve; gamma = 0.05 m. The distance to the polyline of the 21 points is in the metrics (rmse_polyline_cm)."

- id: octopus.rmse_reach
  study: "octopus"
  where: "Fig. 2.15 caption, Sec. 2.2.3"
  statement: "The tip tracks the reach of Eq. 2.66 with an average RMSE below 0.3 % of the initial length (the caption gives 0.051 cm)."
  paper: 0.051
  unit: "% of the 5 m initial length"
  kind: "qualitative"
  metric: "reach:rmse_percent_of_length"
  band: {max: 0.3}
  band_reason: "The RMSE's definition is not given and its unit is inconsistent with the text (0.057 cm is 0.0114 % of 5 m, not the 0.285 % stated; errata), so the caption value cannot be pinned. The predicate is the text's own bound, stated twice: average RMSEs less than 0.3 % of the robot's initial length."
  note: "RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the exact curve; gamma = 0.05 m. The distance to the polyline of the 21 points is in the metrics (rmse_polyline_cm)."

- id: octopus.rmse_fetch
  study: "octopus"
  where: "Fig. 2.15 caption, Sec. 2.2.3"
  statement: "The tip tracks the fetch of Eq. 2.67 with an average RMSE below 0.3 % of the initial length (the caption gives 0.057 cm)."
  paper: 0.057
  unit: "% of the 5 m initial length"
  kind: "qualitative"
  metric: "fetch:rmse_percent_of_length"
  band: {max: 0.3}
  band_reason: "The RMSE's definition is not given and its unit is inconsistent with the text (0.057 cm is 0.0114 % of 5 m, not the 0.285 % stated; errata), so the caption value cannot be pinned. The predicate is the text's own bound, stated twice: average RMSEs less than 0.3 % of the robot's initial length."
  note: "RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the exact curve; gamma = 0.05 m. The distance to the polyline of the 21 points is in the metrics (rmse_polyline_cm)."

- id: octopus.volume_constant
  study: "octopus"
  where: "Eq. 2.43-2.44"
  statement: "Every segment keeps its volume while it elongates or shortens, on all five trajectories."
  paper: "exact"
  unit: "sum over the five runs of max relative volume deviation"
  kind: "quantitative"
  metric: "{line:volume_max_rel_deviation} + {ellipse:volume_max_rel_deviation} + {sinusoid:volume_max_rel_deviation} + {reach:volume_max_rel_deviation} + {fetch:volume_max_rel_deviation}"
  band: {max: 1.0e-12}
  band_reason: "The base radius follows Eq. 2.44 from the current length, so Eq. 2.43 returns s_i up to rounding (1e-16 per segment); recomputed from the saved lengths and radii."
  note: "max over time and segments of |s_i(t)/s_i - 1|, summed over the five references."

- id: octopus.closed_loop_exponential
  study: "octopus"
  where: "Eq. 2.56, 2.60"
  statement: "Between switches the tip error follows E(t) = E(t_i) exp(-K (t - t_i)) (J_v has full row rank)."
  paper: "exact"
  unit: "sum over the five runs of max ||E - E_ti e^(-K tau)|| / ||E_ti||"
  kind: "quantitative"
  metric: "{line:closed_loop_max_rel_deviation} + {ellipse:closed_loop_max_rel_deviation} + {sinusoid:closed_loop_max_rel_deviation} + {reach:closed_loop_max_rel_deviation} + {fetch:closed_loop_max_rel_deviation}"
  band: {max: 1.0e-6}
  band_reason: "Exact by Eq. 2.54-2.56 whenever J_v J_v^T is invertible; the pose integration (DOP853, rtol 1e-10) adds only integration error, far below 1e-6."
  note: "The tip is recomputed from the integrated segment poses by Eq. 2.45; the vector error, not only its norm, is compared."

- id: octopus.dwell_time
  study: "octopus"
  where: "Eq. 2.62"
  statement: "The tip enters each gamma-ball after the dwell time T_i = -(1/K) log(gamma / ||E_ti||)."
  paper: "exact"
  unit: "sum over the five runs of max relative error"
  kind: "quantitative"
  metric: "{line:dwell_max_rel_error} + {ellipse:dwell_max_rel_error} + {sinusoid:dwell_max_rel_error} + {reach:dwell_max_rel_error} + {fetch:dwell_max_rel_error}"
  band: {max: 1.0e-6}
  band_reason: "Exact by Eq. 2.61; the switching event is located by the solver to far better than 1e-6."
  note: "Switching by event detection on ||E|| = gamma."

- id: octopus.all_points_reached
  study: "octopus"
  where: "Eq. 2.58, Sec. 2.2.3"
  statement: "On every trajectory the tip enters the gamma-ball of all 21 points (no singular Jacobian, no late switch)."
  paper: 105
  unit: "points reached over the five runs"
  kind: "quantitative"
  metric: "{line:points_reached} + {ellipse:points_reached} + {sinusoid:points_reached} + {reach:points_reached} + {fetch:points_reached}"
  band: {equals: 105}
  band_reason: "Eq. 2.56 guarantees each switch while J_v has full row rank; a singular Jacobian stops a run and is reported."
  note: "5 x 21 points."

- id: octopus.line_bending
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.12a"
  statement: "Tracking the line requires bending."
  paper: "yes"
  unit: "deg"
  kind: "qualitative"
  metric: "line:bending_max_deg"
  band: {min: 10.0}
  band_reason: "The text names the motion but gives no magnitude. The angle between the base normal and the tip normal exceeds 10 deg at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.line_elongation
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.12a"
  statement: "Tracking the line requires elongation."
  paper: "yes"
  unit: "fraction of the initial length"
  kind: "qualitative"
  metric: "line:elongation_fraction"
  band: {min: 0.01}
  band_reason: "The text names the motion but gives no magnitude. The total length (sum of the segment lengths ||p_i||) exceeds the initial 5 m by at least 1 % (5 cm) at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.line_twisting
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.12a"
  statement: "Tracking the line requires twisting."
  paper: "yes"
  unit: "deg"
  kind: "qualitative"
  metric: "line:twist_max_deg"
  band: {min: 1.0}
  band_reason: "The text names the motion but gives no magnitude. Some segment's relative torsion about its axis (swing-twist decomposition of i-1 R_i about its z axis) exceeds 1 deg at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.ellipse_shortening
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.13a"
  statement: "Tracking the ellipse requires shortening."
  paper: "yes"
  unit: "fraction of the initial length"
  kind: "qualitative"
  metric: "ellipse:shortening_fraction"
  band: {min: 0.01}
  band_reason: "The text names the motion but gives no magnitude. The total length falls at least 1 % (5 cm) below the initial 5 m at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.ellipse_twisting
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.13a"
  statement: "Tracking the ellipse requires twisting."
  paper: "yes"
  unit: "deg"
  kind: "qualitative"
  metric: "ellipse:twist_max_deg"
  band: {min: 1.0}
  band_reason: "The text names the motion but gives no magnitude. Some segment's relative torsion about its axis (swing-twist decomposition of i-1 R_i about its z axis) exceeds 1 deg at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.ellipse_bending
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.13a"
  statement: "Tracking the ellipse requires bending."
  paper: "yes"
  unit: "deg"
  kind: "qualitative"
  metric: "ellipse:bending_max_deg"
  band: {min: 10.0}
  band_reason: "The text names the motion but gives no magnitude. The angle between the base normal and the tip normal exceeds 10 deg at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.sinusoid_bending
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.14a"
  statement: "Tracking the sinusoid requires bending."
  paper: "yes"
  unit: "deg"
  kind: "qualitative"
  metric: "sinusoid:bending_max_deg"
  band: {min: 10.0}
  band_reason: "The text names the motion but gives no magnitude. The angle between the base normal and the tip normal exceeds 10 deg at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.sinusoid_elongation
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.14a"
  statement: "Tracking the sinusoid requires elongation."
  paper: "yes"
  unit: "fraction of the initial length"
  kind: "qualitative"
  metric: "sinusoid:elongation_fraction"
  band: {min: 0.01}
  band_reason: "The text names the motion but gives no magnitude. The total length (sum of the segment lengths ||p_i||) exceeds the initial 5 m by at least 1 % (5 cm) at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.sinusoid_shortening
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.14a"
  statement: "Tracking the sinusoid requires shortening."
  paper: "yes"
  unit: "fraction of the initial length"
  kind: "qualitative"
  metric: "sinusoid:shortening_fraction"
  band: {min: 0.01}
  band_reason: "The text names the motion but gives no magnitude. The total length falls at least 1 % (5 cm) below the initial 5 m at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.sinusoid_twisting
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.14a"
  statement: "Tracking the sinusoid requires twisting."
  paper: "yes"
  unit: "deg"
  kind: "qualitative"
  metric: "sinusoid:twist_max_deg"
  band: {min: 1.0}
  band_reason: "The text names the motion but gives no magnitude. Some segment's relative torsion about its axis (swing-twist decomposition of i-1 R_i about its z axis) exceeds 1 deg at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.reach_bending
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.15a"
  statement: "Tracking the reach requires bending."
  paper: "yes"
  unit: "deg"
  kind: "qualitative"
  metric: "reach:bending_max_deg"
  band: {min: 10.0}
  band_reason: "The text names the motion but gives no magnitude. The angle between the base normal and the tip normal exceeds 10 deg at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.reach_elongation
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.15a"
  statement: "Tracking the reach requires elongation."
  paper: "yes"
  unit: "fraction of the initial length"
  kind: "qualitative"
  metric: "reach:elongation_fraction"
  band: {min: 0.01}
  band_reason: "The text names the motion but gives no magnitude. The total length (sum of the segment lengths ||p_i||) exceeds the initial 5 m by at least 1 % (5 cm) at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.reach_shortening
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.15a"
  statement: "Tracking the reach requires shortening."
  paper: "yes"
  unit: "fraction of the initial length"
  kind: "qualitative"
  metric: "reach:shortening_fraction"
  band: {min: 0.01}
  band_reason: "The text names the motion but gives no magnitude. The total length falls at least 1 % (5 cm) below the initial 5 m at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.reach_twisting
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.15a"
  statement: "Tracking the reach requires twisting."
  paper: "yes"
  unit: "deg"
  kind: "qualitative"
  metric: "reach:twist_max_deg"
  band: {min: 1.0}
  band_reason: "The text names the motion but gives no magnitude. Some segment's relative torsion about its axis (swing-twist decomposition of i-1 R_i about its z axis) exceeds 1 deg at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.fetch_bending
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.15a"
  statement: "Tracking the fetch requires bending."
  paper: "yes"
  unit: "deg"
  kind: "qualitative"
  metric: "fetch:bending_max_deg"
  band: {min: 10.0}
  band_reason: "The text names the motion but gives no magnitude. The angle between the base normal and the tip normal exceeds 10 deg at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.fetch_elongation
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.15a"
  statement: "Tracking the fetch requires elongation."
  paper: "yes"
  unit: "fraction of the initial length"
  kind: "qualitative"
  metric: "fetch:elongation_fraction"
  band: {min: 0.01}
  band_reason: "The text names the motion but gives no magnitude. The total length (sum of the segment lengths ||p_i||) exceeds the initial 5 m by at least 1 % (5 cm) at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.fetch_shortening
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.15a"
  statement: "Tracking the fetch requires shortening."
  paper: "yes"
  unit: "fraction of the initial length"
  kind: "qualitative"
  metric: "fetch:shortening_fraction"
  band: {min: 0.01}
  band_reason: "The text names the motion but gives no magnitude. The total length falls at least 1 % (5 cm) below the initial 5 m at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.fetch_twisting
  study: "octopus"
  where: "Sec. 2.2.3, Fig. 2.15a"
  statement: "Tracking the fetch requires twisting."
  paper: "yes"
  unit: "deg"
  kind: "qualitative"
  metric: "fetch:twist_max_deg"
  band: {min: 1.0}
  band_reason: "The text names the motion but gives no magnitude. Some segment's relative torsion about its axis (swing-twist decomposition of i-1 R_i about its z axis) exceeds 1 deg at some time; decided before running."
  note: "Measured along the whole run (approach included) from the integrated poses."

- id: octopus.segments_below_15_ineffective
  study: "octopus"
  where: "Sec. 2.2.3"
  statement: "Position and tracking control are not effective with fewer than 15 segments."
  paper: 15
  unit: "smallest N from which every N tracks all five references effectively"
  kind: "qualitative"
  metric: "segment_sweep:smallest_effective_n"
  band: {min: 11, max: 15}
  band_reason: "The text does not define effective. A run is effective when all 21 points are reached in time, J_v keeps full rank, no segment folds over its base (local p_z > 0) and the RMSE is within 0.3 % of the length (the text's bound); on the grid N = 5, 10, 15, 20, 30 the claim holds when N = 10 fails and N = 15 and above succeed."
  note: "Per-segment alpha = 0.095^(1/N) keeps the arm's taper for every N (errata)."

- id: octopus.step_under_1ms_at_30
  study: "octopus"
  where: "Table 2.1"
  statement: "One controller step for N = 30 takes under 1 ms (the paper's MATLAB took 192.66 ms on an i7-8750H)."
  paper: 192.66
  unit: "ms, median"
  kind: "qualitative"
  metric: "timing:fast_ms_at_30"
  band: {max: 1.0}
  band_reason: "Absolute times depend on the machine and language, so the paper's value cannot be reproduced; the predicate is the project's speed target, written before measuring."
  note: "Frames from the tip (Eq. 2.52), segment Jacobians (Eq. 2.48) and the least-norm solve (Eq. 2.54); median of many steps on a shared machine."

- id: octopus.step_linear_in_n
  study: "octopus"
  where: "Table 2.1"
  statement: "The controller's cost grows at most linearly in N (N = 100 to 1000)."
  paper: "grows with N"
  unit: "log-log slope of median time against N"
  kind: "qualitative"
  metric: "timing:loglog_slope_fast_n_ge_100"
  band: {max: 1.2}
  band_reason: "The structured solve is O(N) (plus a log N scan); 1.2 leaves room for timing noise and cache effects, not for O(N^2)."
  note: "Least-squares slope of log median time over N >= 100."

- id: octopus.fast_equals_dense
  study: "octopus"
  where: "Eq. 2.50, 2.54"
  statement: "The O(N) solve gives the same joint rates as the dense pinv baseline."
  paper: "exact"
  unit: "max relative difference"
  kind: "quantitative"
  metric: "timing:agreement_max_rel"
  band: {max: 1.0e-9}
  band_reason: "Both compute J_v^+ E exactly; they differ by rounding only (a 3 x 3 solve against an SVD)."
  note: "Over every N of the timing run, up to 1000."

- id: octopus.faster_than_dense_at_1000
  study: "octopus"
  where: "Table 2.1"
  statement: "At N = 1000 the O(N) solve is faster than the dense 6 x 6N Jacobian with numpy.linalg.pinv."
  paper: "n/a"
  unit: "dense time / our time"
  kind: "qualitative"
  metric: "timing:speedup_vs_dense_at_1000"
  band: {min: 1.0}
  band_reason: "Not in the dissertation; the predicate is that the structured solve beats the baseline in the same process."
  note: "Same configuration and target for both."
