# Claims of the octopus study (Sec. 2.2), parked while the study is in progress (issue 3 stays open).
# Bands were written before the runs (helper commit 5ab52b9 on the octopus branch). Under the former
# whole-arm taper reading of alpha 16 of these 32 failed, under the literal per-segment reading (now
# primary) 7 fail (see paper/pending/README.md); they move back into
# paper/claims.yaml, unchanged, when the study is registered in src/mamp/studies.py.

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
