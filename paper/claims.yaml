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

# ---------------------------------------------------------------- Sec. 3.1 omni
- id: omni.circle_classical_pose
  study: omni
  where: Sec. 3.1.3, Fig. 3.4a
  statement: "Simulation, circle reference, classical: the maximum pose error norm over one cycle after the transient is 0.62 m."
  paper: 0.62
  unit: m
  kind: qualitative
  metric: readings:circle_classical_pose_nearest
  band: {abs: 0.067}
  band_reason: The mass, the initial state, the cycle and whether the plotted errors are true or measured are not given, so the number cannot be pinned; the predicate is that at least one reading of the documented grid (32 readings) gives the paper's value within half a unit of its last printed digit plus 10 %.
  note: The claims table shows the nearest reading's value; the readings table gives every reading, the primary reading among them, and which reading is nearest.

- id: omni.circle_classical_twist
  study: omni
  where: Sec. 3.1.3, Fig. 3.4a
  statement: "Simulation, circle reference, classical: the maximum twist error norm over one cycle after the transient is 0.27 m/s."
  paper: 0.27
  unit: m/s
  kind: qualitative
  metric: readings:circle_classical_twist_nearest
  band: {abs: 0.032}
  band_reason: The mass, the initial state, the cycle and whether the plotted errors are true or measured are not given, so the number cannot be pinned; the predicate is that at least one reading of the documented grid (32 readings) gives the paper's value within half a unit of its last printed digit plus 10 %.
  note: The claims table shows the nearest reading's value; the readings table gives every reading, the primary reading among them, and which reading is nearest.

- id: omni.circle_hinf_eq_3_20_pose
  study: omni
  where: Sec. 3.1.3, Fig. 3.4b
  statement: "Simulation, circle reference, H-infinity (Eq. 3.20): the maximum pose error norm over one cycle after the transient is 0.1 m."
  paper: 0.1
  unit: m
  kind: qualitative
  metric: readings:circle_hinf_eq_3_20_pose_nearest
  band: {abs: 0.06}
  band_reason: The mass, the initial state, the cycle and whether the plotted errors are true or measured are not given, so the number cannot be pinned; the predicate is that at least one reading of the documented grid (32 readings) gives the paper's value within half a unit of its last printed digit plus 10 %.
  note: The claims table shows the nearest reading's value; the readings table gives every reading, the primary reading among them, and which reading is nearest.

- id: omni.circle_hinf_eq_3_20_twist
  study: omni
  where: Sec. 3.1.3, Fig. 3.4b
  statement: "Simulation, circle reference, H-infinity (Eq. 3.20): the maximum twist error norm over one cycle after the transient is 0.2 m/s."
  paper: 0.2
  unit: m/s
  kind: qualitative
  metric: readings:circle_hinf_eq_3_20_twist_nearest
  band: {abs: 0.07}
  band_reason: The mass, the initial state, the cycle and whether the plotted errors are true or measured are not given, so the number cannot be pinned; the predicate is that at least one reading of the documented grid (32 readings) gives the paper's value within half a unit of its last printed digit plus 10 %.
  note: The claims table shows the nearest reading's value; the readings table gives every reading, the primary reading among them, and which reading is nearest.

- id: omni.bowtie_classical_pose
  study: omni
  where: Sec. 3.1.3, Fig. 3.6a
  statement: "Simulation, bowtie reference, classical: the maximum pose error norm over one cycle after the transient is 0.3 m."
  paper: 0.3
  unit: m
  kind: qualitative
  metric: readings:bowtie_classical_pose_nearest
  band: {abs: 0.08}
  band_reason: The mass, the initial state, the cycle and whether the plotted errors are true or measured are not given, so the number cannot be pinned; the predicate is that at least one reading of the documented grid (32 readings) gives the paper's value within half a unit of its last printed digit plus 10 %.
  note: The claims table shows the nearest reading's value; the readings table gives every reading, the primary reading among them, and which reading is nearest.

- id: omni.bowtie_classical_twist
  study: omni
  where: Sec. 3.1.3, Fig. 3.6a
  statement: "Simulation, bowtie reference, classical: the maximum twist error norm over one cycle after the transient is 0.18 m/s."
  paper: 0.18
  unit: m/s
  kind: qualitative
  metric: readings:bowtie_classical_twist_nearest
  band: {abs: 0.023}
  band_reason: The mass, the initial state, the cycle and whether the plotted errors are true or measured are not given, so the number cannot be pinned; the predicate is that at least one reading of the documented grid (32 readings) gives the paper's value within half a unit of its last printed digit plus 10 %.
  note: The claims table shows the nearest reading's value; the readings table gives every reading, the primary reading among them, and which reading is nearest.

- id: omni.bowtie_hinf_eq_3_20_pose
  study: omni
  where: Sec. 3.1.3, Fig. 3.6b
  statement: "Simulation, bowtie reference, H-infinity (Eq. 3.20): the maximum pose error norm over one cycle after the transient is 0.1 m."
  paper: 0.1
  unit: m
  kind: qualitative
  metric: readings:bowtie_hinf_eq_3_20_pose_nearest
  band: {abs: 0.06}
  band_reason: The mass, the initial state, the cycle and whether the plotted errors are true or measured are not given, so the number cannot be pinned; the predicate is that at least one reading of the documented grid (32 readings) gives the paper's value within half a unit of its last printed digit plus 10 %.
  note: The claims table shows the nearest reading's value; the readings table gives every reading, the primary reading among them, and which reading is nearest.

- id: omni.bowtie_hinf_eq_3_20_twist
  study: omni
  where: Sec. 3.1.3, Fig. 3.6b
  statement: "Simulation, bowtie reference, H-infinity (Eq. 3.20): the maximum twist error norm over one cycle after the transient is 0.22 m/s."
  paper: 0.22
  unit: m/s
  kind: qualitative
  metric: readings:bowtie_hinf_eq_3_20_twist_nearest
  band: {abs: 0.027}
  band_reason: The mass, the initial state, the cycle and whether the plotted errors are true or measured are not given, so the number cannot be pinned; the predicate is that at least one reading of the documented grid (32 readings) gives the paper's value within half a unit of its last printed digit plus 10 %.
  note: The claims table shows the nearest reading's value; the readings table gives every reading, the primary reading among them, and which reading is nearest.

- id: omni.hinf_lowers_max_pose_error
  study: omni
  where: Sec. 3.1.3, Figs 3.4 and 3.6
  statement: With the gain of Eq. 3.20 the H-infinity controller lowers the maximum pose error below the classical controller's on both references.
  paper: lower on both
  unit: predicate
  kind: qualitative
  metric: readings:hinf_lowers_max_pose_in_every_reading
  band: {equals: true}
  band_reason: The paper's central simulation claim, required to hold in every reading of the grid, not just in one.
  note: Minimum over readings and both references of (classical - H-infinity) maximum pose error, which must be positive.

- id: omni.eq_3_20_stabilizes
  study: omni
  where: Eq. 3.20, Eq. 3.15
  statement: The printed gain of Eq. 3.20 gives a Hurwitz closed loop A + B2 K.
  paper: stabilizing
  unit: max Re(eig) [1/s]
  kind: qualitative
  metric: lmi:eq_3_20_max_real_eigenvalue
  band: {max: -1.0e-6}
  band_reason: An H-infinity-optimal gain must stabilize; the mass and inertia are not given (m = 1 kg, d = 0.1 m chosen), so stability, not a number, is the predicate.
  note: Whether Eq. 3.20 is consistent with any LMI formulation is reported in the LMI table (its closed-loop norm in each formulation's channels).

- id: omni.literal_lmi_gamma_is_one
  study: omni
  where: Eq. 3.16 with Eq. 3.7-3.8
  statement: Taken literally (the reference passes straight to the error through D11 = [I 0 0; 0 0 0]), the bounded real lemma has the optimal gamma = 1.
  paper: not reported
  unit: gamma
  kind: quantitative
  metric: lmi:literal_gamma
  band: {min: 1.0, max: 1.001}
  band_reason: "||T|| >= sigma_max(D11) = 1 for every gain, and the infimum 1 is approached as the gains grow; the LMI margin (1e-7) and floor on P (1e-7) keep the solver's gamma a hair above 1."
  note: The printed LMI is garbled (its right side reads D11^T); we solve the standard bounded-real-lemma LMI.

- id: omni.literal_lmi_gains_unbounded
  study: omni
  where: Eq. 3.16
  statement: The literal min-gamma problem drives P to its floor and the gain to very large values (the optimum is not attained).
  paper: not reported
  unit: "||K||"
  kind: qualitative
  metric: lmi:literal_gain_norm
  band: {min: 1000.0}
  band_reason: Measured before filing at 1e5-1e6; the predicate is only that the gain runs away (more than 1e3), which Eq. 3.20's gain (norm 53) does not.
  note: Backing off to 1.05 gamma* and minimizing a bound on the gain gives finite gains (LMI table).

- id: omni.lmi_certificates_hold
  study: omni
  where: Eq. 3.15-3.16
  statement: For every formulation solved, the closed-loop H-infinity norm computed independently (frequency sweep) does not exceed the LMI's gamma, and every design is Hurwitz.
  paper: not reported
  unit: predicate
  kind: quantitative
  metric: lmi:lmi_bound_holds
  band: {equals: true}
  band_reason: The bounded real lemma certifies ||T|| < gamma; a violation would mean a wrong LMI or an inaccurate solver answer.
  note: Solver hygiene (Clarabel, margins, status and P > 0 checked).

- id: omni.norm_by_two_methods
  study: omni
  where: Eq. 3.15
  statement: The closed-loop H-infinity norms of the finite designs agree between a frequency sweep and Hamiltonian bisection.
  paper: not reported
  unit: max relative difference
  kind: quantitative
  metric: lmi:sweep_vs_hamiltonian_max_rel
  band: {max: 1.0e-6}
  band_reason: Both methods are exact up to the sweep's refinement (xatol 1e-10 in log-frequency) and the bisection tolerance (1e-9).
  note: The literal min-gamma design is too ill-conditioned for the Hamiltonian test and is excluded.

- id: omni.wheel_pipeline_matches
  study: omni
  where: Eq. 3.21-3.22, Sec. 3.1.4
  statement: Passing the controller's wrench through wheel torques (Eq. 3.22) and measuring the pose by wheel odometry (Eq. 3.21) reproduces the direct simulation.
  paper: not reported
  unit: max abs difference of the error norms [m, m/s]
  kind: quantitative
  metric: wheels:max_abs_difference
  band: {max: 1.0e-3}
  band_reason: "With consistent maps the round trip is exact; what remains is the implicit integrator's tolerance (Radau, rtol 1e-8) and the direct run's linear input interpolation over 5 ms, about dt^2/8 max|w''| ||G|| = 3e-6 x 4 x 13 = 2e-4."
  note: Eq. 3.21 is read with -r/3 as its third first-row entry so that Eq. 3.22 is its transpose (errata).

- id: omni.experiment_circle
  study: omni
  where: Sec. 3.1.4, Fig. 3.9
  statement: "Experiment, circle: H-infinity reduces the maximum pose error from 0.4 m to 0.11 m and the twist error from 0.24 m/s to 0.13 m/s."
  paper: "0.4 -> 0.11 m; 0.24 -> 0.13 m/s"
  unit: m, m/s
  kind: not-computational
  note: Physical experiment on the robot of Fig. 3.7; no data. The wheel-level simulation exercises the same pipeline.

- id: omni.experiment_bowtie
  study: omni
  where: Sec. 3.1.4, Fig. 3.11
  statement: "Experiment, bowtie: H-infinity reduces the maximum pose error from 0.23 m to 0.12 m and the twist error from 0.12 m/s to 0.07 m/s."
  paper: "0.23 -> 0.12 m; 0.12 -> 0.07 m/s"
  unit: m, m/s
  kind: not-computational
  note: Physical experiment; no data.

- id: omni.abstract_reductions
  study: omni
  where: Sec. 3.1 (abstract)
  statement: Up to 47.8 % and 45.8 % decrease in the maximum pose and twist errors over a full cycle with H-infinity.
  paper: "47.8 %, 45.8 %"
  unit: "%"
  kind: not-computational
  note: The experimental numbers give 72.5 % / 45.8 % (circle) and 47.8 % / 41.7 % (bowtie); the abstract's pair mixes the two references. No data to recompute.
