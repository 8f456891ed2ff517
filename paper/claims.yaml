# Every checkable statement the dissertation makes about a computation.
# Each band was written before the reproduced number was seen; band_reason says why it
# is that wide. metric: <scenario>:<key> of results/<study>/<scenario>/metrics.json,
# campaign.<name>:<variant>.<column> of a campaign's aggregate, or an arithmetic expression
# of {<scenario>:<key>} references.
# kind: quantitative (a number the dissertation states: reproduced/failed), qualitative (a
# statement checked as a predicate that can fail), identity (true by construction of our
# code: holds/failed), target (a project or issue target beyond the text: met/failed),
# not-computational (a physical experiment, listed, never faked). Optional: alternatives
# (other readings, shown, never used to pass), known_failure (reason, evidence test,
# expected range), repaired_by (the claims of a documented reading that repairs this one),
# machine_dependent (a measured time: reported, never gating). CONTRIBUTING.md, "Claims".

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
  kind: identity
  metric: "{regulation_slow:gamma_entry_time_s} / {regulation_fast:gamma_entry_time_s}"
  band: {min: 1.0}
  band_reason: The paper gives no times; the predicate is that the ratio exceeds 1 (Eq. 2.37 predicts 0.764 / 0.0382 = 20 from the same start).
  note: "Same initial configuration and target for both gains (chosen; not given). An identity since issue 26: the implemented closed loop gives E' = -K E (Eq. 2.24) from any start, so the entry time is -(1/K) log(gamma / ||E0||) (Eq. 2.37) and the ratio is 0.764 / 0.0382 = 20 by construction; it cannot fail unless the integration does, and the dwell claims already check Eq. 2.37."

- id: consensus.consensus_rate_slow
  study: consensus
  where: Sec. 2.1.4, Fig. 2.4
  statement: "With K = 0.0382 < lambda2, K governs the asymptotic convergence rate of the consensus dynamics: the disagreement of the segment vectors decays at 0.0382 /s."
  paper: 0.0382
  unit: "1/s"
  kind: quantitative
  metric: regulation_slow:dispersion_fitted_rate
  band: {rel: 0.01}
  band_reason: "Written before the run. By Eq. 2.28 the disagreement is a sum of exp(-K t) and exp(-lambda_j t) terms; with K = lambda2 / 10 the next mode (0.382 /s) is gone long before the fit window (disagreement between 1e-8 and 1e-4 of its initial value), so only the log-linear fit's integration noise remains; 1 % is generous for that and still excludes lambda2 or any other rate."
  note: Fitted slope of log sqrt(sum_i ||Gp_i - mean||^2) on the Fig. 2.4 run.

- id: consensus.consensus_rate_fast
  study: consensus
  where: Sec. 2.1.4, Fig. 2.5
  statement: "With K = 0.764 > lambda2, lambda2 = 0.382 governs the asymptotic convergence rate of the consensus dynamics."
  paper: 0.382
  unit: "1/s"
  kind: quantitative
  metric: regulation_fast:dispersion_fitted_rate
  band: {rel: 0.01}
  band_reason: "Written before the run. The paper rounds lambda2 = 0.381966 to 0.382 (0.01 %); in the fit window (1e-4 to 1e-8 of the initial disagreement, t > 24 s) the next mode, exp(-K t) with K - lambda2 = 0.382 /s, weighs 1e-4 times its coefficient ratio or less, which biases the slope by well under 1 %."
  note: Fitted slope of log sqrt(sum_i ||Gp_i - mean||^2) on the Fig. 2.5 run.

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
  where: Sec. 2.1.4, Figs 2.4-2.5 (K versus lambda2)
  statement: "For K < lambda2 the link lengths converge to their common value without overshoot (the text's contrast between K = 0.0382 < lambda2, where the links undergo similar changes, and K = 0.764 > lambda2, with overshoots), checked over K / lambda2 in [0.05, 0.95] and six starts."
  paper: 0
  unit: runs with K < lambda2 in which a link overshoots
  kind: target
  metric: overshoot_sweep:overshooting_runs_below_lambda2
  band: {equals: 0}
  band_reason: "The statement is about the regime K < lambda2, not one gain or one start, so it is checked on every run of the sweep with K < lambda2 (5-segment robot, the Fig. 2.4 start and five seeded starts). Overshoot has its control meaning, the only basis the text gives: a link's length passes its final value p_d / N (on the side away from its start) by more than a numerical tolerance, 1e-6 of the final length (integration error is below 1e-9)."
  note: tables/table_2_overshoot_region gives every run of the sweep (K / lambda2 from 0.05 to 5) and the region where the statement holds. Before issue 16 this was checked at K = 0.0382 from one start with a 5 % excursion threshold that had no stated basis. A target since issue 26, a generalisation the text does not make (it speaks of its two runs); the text's literal statement on its K = 0.0382 run is consensus.similar_length_changes_slow.
  repaired_by: [consensus.similar_length_changes_slow]
  known_failure:
    cause: reproduction
    choice: reading
    reason: 'Our reading of the text as a statement over every gain and start (the text speaks of its two runs). The tip moves on the straight line of Eq. 2.35 from its start to p_d whatever K. For K much smaller than lambda2 the consensus keeps every chord near tip / N, so every length follows ||tip|| / N and passes below ||p_d|| / N whenever that straight path passes closer to the base than p_d: four of the six starts (the Fig. 2.4 start among them, by 2.2 % on every link) overshoot at every K < lambda2. The other two overshoot as K nears lambda2, where the forced modes of Eq. 2.28, weighted K / (lambda_j - K), grow on the leader link. So at least the 44 runs of the four dipping starts (4 x 11 gains below lambda2) overshoot, at most all 66.'
    evidence: tests/test_consensus_overshoot.py::test_straight_tip_path_makes_the_links_pass_their_final_value_for_k_below_lambda2
    expected: {min: 44, max: 66}

- id: consensus.similar_length_changes_slow
  study: consensus
  where: Sec. 2.1.4, Figs 2.4 and 2.7
  statement: With K = 0.0382 < lambda2 the links of the robot undergo similar changes in their lengths as the tip gradually approaches the target.
  paper: similar
  unit: largest spread of the links' length changes / final length
  kind: qualitative
  metric: regulation_slow:length_change_spread_rel
  band: {max: 0.05}
  band_reason: "Written from the text before the metric was computed (issue 26; the per-link overshoots of this run, 2.2 % each, were known from the registry). The text contrasts this run's similar changes with the K = 0.764 run's disparities and two large overshoots, so one yardstick serves both: the changes L_i(t) - L_i(0) are similar when at no time two links differ by what the text calls large, 5 % of the final length p_d / N (errata: large_overshoot_threshold, the 5 % settling band). A spread above it is a disparity a reader of Fig. 2.4 would see."
  note: "The literal statement on the run the text speaks of (the sweep of consensus.no_overshoot_below_lambda2 is a target). max over t of (max_i - min_i) of L_i(t) - L_i(0), over ||p_d|| / N. The orientations are left out (errata): from a bent start every link must turn by a different angle to reach Eq. 2.33's common direction."
  readings:
    target_ahead:
      metric: regulation_slow_ahead:length_change_spread_rel
      note: The same run from the start of issue 26, the target one link ahead of the tip along link 5 (errata; scenario regulation_slow_ahead), so the claims of the Fig. 2.4-2.8 runs are shown under both starts.
      known_failure:
        cause: undecided
        settle: The start and target of Figs 2.4 and 2.7 (not given).
        reason: 'The same two parts of Eq. (2.28) from the same bent arc (start transient 3.7 %, forced modes of a 1-cm E_0) give 6.3 %, above the 5 % yardstick and 6 times smaller than the K = 0.764 run from this start (38 %).'
        evidence: tests/test_consensus_overshoot.py::test_length_change_spread_by_eq_2_28_is_the_start_transient_plus_the_forced_modes
        expected: {min: 0.055, max: 0.072}
  known_failure:
    cause: undecided
    settle: The start and target of Figs 2.4 and 2.7 (not given); the figure's five length curves would show the spread directly.
    reason: 'By Eq. (2.28) the spread of the length changes has two parts, the decay of the start''s disagreement (our bent arc: 4.6 % of the final length by itself) and the forced modes, weighted K / (lambda_j - K) times E_0 on the leader, which our ||E_0|| of 3.2 final lengths makes as large again: 9.0 % in all, above the 5 % yardstick, though 5.6 times smaller than the K = 0.764 run''s 50 %, so the text''s contrast holds as a comparison. Whether the text''s own start kept it below 5 % depends on that start and target.'
    evidence: tests/test_consensus_overshoot.py::test_length_change_spread_by_eq_2_28_is_the_start_transient_plus_the_forced_modes
    expected: {min: 0.08, max: 0.1}

- id: consensus.two_overshoots_above_lambda2
  study: consensus
  where: Sec. 2.1.4, Fig. 2.5
  statement: With K = 0.764 > lambda2 two links overshoot ("two with large overshoots").
  paper: 2
  unit: links overshooting
  kind: qualitative
  metric: regulation_fast:overshoot_count
  band: {equals: 2}
  band_reason: "The count depends on the unknown initial configuration; the predicate is the text's count of two. Overshoot in its control meaning (the text gives no other basis): the length passes its final value, on the side away from its start, by more than the numerical tolerance 1e-6 of the final length; \"large\" has no stated threshold, so every overshoot above the tolerance counts."
  alternatives:
    excursion_over_5_percent: regulation_fast:excursion_count
  note: "Same configuration and target as for K = 0.0382. The alternative is the former reading (the length leaves the range between its initial and final value by more than 5 % of the final length), reported, never used to pass. Since issue 26 the repair rows count only large overshoots, beyond the 5 % settling band of the final length (errata), on our start and on the start with the target ahead of link 5."
  readings:
    large_overshoots:
      metric: regulation_fast:large_overshoot_count
      note: Overshoot in its control meaning (passing p_d / N), counted when it exceeds 5 % of the final length, the conventional settling band (config large_overshoot_threshold; errata, issue 26). The 5 % is the project's first threshold (walking skeleton 5e14df4, 2026-12-12), kept; the excursion metric of excursion_over_5_percent (registered in f9a6d96, 2026-12-16) is not adopted, as it also counts links that come back from their own side.
    target_ahead_large_overshoots:
      metric: regulation_fast_ahead:large_overshoot_count
      note: The large-overshoot count from the start of issue 26, the target one link ahead of the tip along link 5 (errata; scenario regulation_fast_ahead); threshold written before this run.
    target_ahead:
      metric: regulation_fast_ahead:overshoot_count
      note: The registered reading (every overshoot above the 1e-6 tolerance) from the start of issue 26 (scenario regulation_fast_ahead), to show what the start alone changes.
  known_failure:
    cause: reproduction
    choice: threshold
    reason: 'Every link passes its final value: links 4 and 5, next to the leader (the only segment that sees E, Eq. 2.5), by far more than the 2.2 % dip of the straight tip path (Eq. 2.35), links 1 to 3, which follow the mean chord tip / N, by less than that dip but above the numerical tolerance. The text''s "two" are the two large ones; with no stated threshold for "large", the small ones count too, so three to five links overshoot.'
    evidence: tests/test_consensus_overshoot.py::test_fast_run_passes_final_value_on_every_link_by_eq_2_28
    expected: {min: 3, max: 5}

- id: consensus.fifth_link_large_elongation
  study: consensus
  where: Sec. 2.1.4, Fig. 2.8
  statement: With K = 0.764 the fifth link undergoes a large elongation, which could exceed its prismatic joint limit in practice.
  paper: link 5
  unit: link with the largest elongation
  kind: qualitative
  metric: regulation_fast:largest_elongation_link
  band: {equals: 5}
  band_reason: "Written before the run. The text singles out the fifth link as the one that elongates; the predicate is that link 5 has the largest elongation of the five links, elongation being max over t of (length - initial length) / initial length, and that it is positive (the metric is 0 when no link grows beyond its initial length by more than 1e-6)."
  note: Initial configuration and target are chosen (errata); the elongation of every link is in the metrics (elongation_link_i). Since issue 26 the repair row runs the start of the text's mechanism, the target one link ahead of the tip along link 5.
  readings:
    target_ahead:
      metric: regulation_fast_ahead:largest_elongation_link
      note: The same start with the target one link length ahead of the tip along link 5, p_d = tip_0 + 1 cm P_5 / ||P_5|| (errata, issue 26; scenario regulation_fast_ahead), so that P_N . (p_d - tip_0) > 0 as the text's fifth-link elongation needs (Eq. 2.5).
  known_failure:
    cause: reproduction
    choice: start
    reason: 'Only segment N sees the error (Eq. 2.5), so for K > lambda2 the last link changes length first along P_N . (p_d - tip_0). From our chosen start the target lies behind the last link (that product is negative) and every link starts longer than p_d / N (1 cm against 0.82 cm), so no link ever grows beyond its initial length: link 5 contracts most instead. The same start with a target ahead of the last link makes link 5 elongate most, as the text says; the dissertation''s start is not given.'
    evidence: tests/test_consensus_overshoot.py::test_last_link_contracts_when_the_target_lies_behind_it_and_elongates_when_ahead
    expected: {equals: 0}

- id: consensus.asu_rmse
  study: consensus
  where: Sec. 2.1.4, Fig. 2.9
  statement: The 15-link robot tracks "ASU" with an average RMSE of 0.024 cm.
  paper: 0.024
  unit: cm
  kind: quantitative
  metric: asu:rmse_mean_cm
  band: {min: 0.012, max: 0.048}
  band_reason: "Written before the run. The letter shapes, their size, the point spacing and the RMSE definition are not given, so the paper's two digits cannot be pinned; a reproduction within a factor of two (0.012-0.048 cm) shows the same tracking accuracy, one outside it a different one. Our letters and the 2-mm spacing were fixed before any run."
  alternatives:
    time_uniform_samples: asu:rmse_time_mean_cm
    distance_to_polyline: asu:rmse_polyline_mean_cm
    spacing_1mm: asu_spacing:rmse_cm_at_0.1cm
    spacing_5mm: asu_spacing:rmse_cm_at_0.5cm
    spacing_10mm: asu_spacing:rmse_cm_at_1cm
  note: "RMSE per letter of the tip path (arc-length samples) against the exact letter outline, averaged over A, S and U; transits between letters excluded. Before issue 16 this claim checked the bound RMSE <= 0.16 % of the length instead of the number. The alternatives are other readings of the RMSE and other spacings, reported beside the claim, never used to pass. Since issue 26 the spacing is a reading picked by the rule (errata): the repair row gamma_sag."
  readings:
    gamma_sag:
      metric: asu_gamma_sag:rmse_mean_cm
      note: Spacing s = sqrt(8 R gamma) = 2.83 mm, the largest whose chords stay within gamma, the "acceptable tracking error" of Eq. 2.7's definition, on the tightest arc of our letters (R = 1 cm); corners kept as points (errata, issue 26; scenario asu_gamma_sag).
      known_failure:
        cause: undecided
        settle: The number of points and the letters of Fig. 2.9 (its image, which we do not have, would give both).
        reason: 'Under this reading the chords stay within gamma of the letters and the tip within gamma of the chords (Eq. 2.35), so no tip sample lies farther than 2 gamma = 0.02 cm from the letters, whatever their shape: the paper''s 0.024 cm is out of reach, and so is anything above 0.012 cm: the chord RMSE is 0.0036 cm and the tip''s offset from each chord falls linearly from at most gamma to 0 (RMS gamma / sqrt(3) = 0.0058 cm), 0.0094 cm at most together. The paper''s value says its chords left the acceptable tracking error, at a spacing of 5 to 10 mm for our letters; which spacing and letters it used is not given.'
        evidence: tests/test_consensus_asu.py::test_gamma_sag_spacing_keeps_every_chord_within_gamma_so_the_rmse_stays_below_2_gamma
        expected: {min: 0.0036, max: 0.0119}
  known_failure:
    cause: reproduction
    choice: reading
    reason: 'At the pre-registered 2-mm spacing the tip cuts the chords between the points of P (straight lines between gamma-balls, Eq. 2.35), so its RMSE against our letters is the chords'' sag on the 1-cm arcs of S and U (s^2 / 8R = 0.005 cm at most, about 0.002 cm averaged over the three letters by geometry alone) plus at most gamma = 0.01 cm of offset: 0.001-0.012 cm, below the factor-two band around 0.024 cm. The same geometry puts 0.024 cm between spacings of 5 and 10 mm for our letters; the dissertation gives neither its spacing nor its letters.'
    evidence: tests/test_consensus_asu.py::test_chord_sag_puts_the_2mm_rmse_far_below_the_paper_and_the_spacing_decides
    expected: {min: 0.001, max: 0.012}

- id: consensus.asu_rmse_percent
  study: consensus
  where: Sec. 2.1 (introduction), Sec. 2.1.4
  statement: The average RMSE of the "ASU" tracking is 0.16 % of the robot's initial length (15 cm).
  paper: 0.16
  unit: "% of initial length"
  kind: quantitative
  metric: asu:rmse_mean_percent_of_length
  band: {min: 0.08, max: 0.32}
  band_reason: "Written before the run. The same measurement as consensus.asu_rmse divided by the 15-cm initial length (0.024 / 15 = 0.16 %), so the same factor-of-two band for the same reasons (letters, spacing and RMSE definition not given)."
  note: The text states "0.16 %" as the value of the error ("only 0.16 %"), not as a bound, so no separate bound claim. Since issue 26 the spacing is a reading picked by the rule (errata), the repair row gamma_sag.
  readings:
    gamma_sag:
      metric: asu_gamma_sag:rmse_mean_percent_of_length
      note: The spacing read from gamma's definition, s = sqrt(8 R gamma) = 2.83 mm (as consensus.asu_rmse@gamma_sag; errata, issue 26; scenario asu_gamma_sag).
      known_failure:
        cause: undecided
        settle: The number of points and the letters of Fig. 2.9.
        reason: 'The same measurement as consensus.asu_rmse@gamma_sag over the 15-cm length: 0.0036-0.0119 cm is 0.024-0.079 %, below the band around 0.16 % (and 2 gamma = 0.13 % bounds every sample).'
        evidence: tests/test_consensus_asu.py::test_gamma_sag_spacing_keeps_every_chord_within_gamma_so_the_rmse_stays_below_2_gamma
        expected: {min: 0.024, max: 0.079}
  known_failure:
    cause: reproduction
    choice: reading
    reason: 'The same measurement as consensus.asu_rmse over the 15-cm length: the chord sag of the 2-mm spacing plus at most gamma gives 0.001-0.012 cm, that is 0.0067-0.08 % of 15 cm, below the factor-two band around 0.16 %.'
    evidence: tests/test_consensus_asu.py::test_chord_sag_puts_the_2mm_rmse_far_below_the_paper_and_the_spacing_decides
    expected: {min: 0.0067, max: 0.08}

- id: consensus.asu_all_points_reached
  study: consensus
  where: Corollary 2.1.4
  statement: The switching controller brings the tip into the gamma-ball of every point of P in finite time.
  paper: 0
  unit: points missed
  kind: qualitative
  metric: asu:switch_failures
  band: {equals: 0}
  band_reason: Corollary 2.1.4 guarantees it; a switch counts as missed if it takes longer than 3 x Eq. 2.37's dwell time.
  note: Every one of the points of the designed "ASU" path. The 0 is the corollary's statement checked as a predicate, not a number stated by the text (kind qualitative since issue 16).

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
  paper: within gamma = 1e-4 m
  unit: m
  kind: identity
  metric: asu:max_deviation_polyline_m
  band: {max: 1.0001e-4}
  band_reason: The tip obeys E' = -K E (Eq. 2.34), a straight line to the target; gamma = 1e-4 m bounds the offset at each switch, plus 0.01 % for integration and resampling.
  note: Distance of arc-length samples of the tip path to the polyline through the points of each letter. gamma is a parameter of the text, not a stated result, so the claim is Eq. 2.35's straight-line motion checked as a predicate (kind qualitative since issue 16). An identity since issue 26, since E' = -K E (Eq. 2.34) makes the tip move on the straight line from its position at the switch to the next point, whatever the points, so the tube holds by construction of our closed loop.

- id: consensus.rmse_grows_with_spacing
  study: consensus
  where: beyond the dissertation
  statement: The ASU RMSE grows with the spacing of the points of P.
  paper: not reported
  unit: predicate
  kind: target
  metric: asu_spacing:rmse_increases_with_spacing
  band: {equals: true}
  band_reason: The tip cuts the chords between points, so a coarser spacing must deviate more from the curved strokes.
  note: Spacings 1, 2, 5 and 10 mm; tables/table_2_rmse_spacing gives the values. Not a statement of the dissertation (a project target since issue 16).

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
  kind: identity
  metric: rate_sweep:unfitted_runs
  band: {equals: 0}
  band_reason: A run without a fit would silently drop out of the two rate claims above.
  note: At least 10 samples inside the fit window for both signals. A sanity check of our sweep (its horizon is chosen to reach the window), not a statement of the dissertation (an identity since issue 16).

# ---------------------------------------------------------------- Sec. 3.1 omni

- id: omni.circle_classical_pose
  study: omni
  where: Sec. 3.1.3, Fig. 3.4a
  statement: "Simulation, circle reference, classical: the maximum pose error norm over one complete cycle after the initial transient is 0.62 m."
  paper: 0.62
  unit: m
  kind: quantitative
  metric: circle:classical_pose_max
  band: {abs: 0.005}
  band_reason: "The paper prints two decimals and states no uncertainty: half a unit of the last digit (0.005). The simulation is exact for inputs linear between 5-ms samples, so the band is the rounding only."
  note: "Primary reading (errata, fixed before any run): m = 1 kg, printed feedforward, start at rest at the origin, true-state errors, the maximum over the first whole reference cycle after the per-cycle maxima of both error norms stop decreasing by more than 5 % (settled window, mamp.omni.windows). The alternatives are the other readings of the grid (readings table; 64 readings since issue 26 added the on-trajectory window, those without a window left out); they are shown, never used to pass. The measured-error reading of Eq. 3.10-3.11 is judged in the reading row measured. Two readings (m = 2.5 kg, mass feedforward, start at the origin, true or measured errors) have no settled window for the classical circle run (its transient still drops by more than 5 % per cycle at 50 s) and are left out of the alternatives."
  known_failure:
    cause: undecided
    settle: "Which cycle (and which error signal) the dashed line of Fig. 3.4a covers: the figure's data or the author's script. 0.62 m is the maximum of cycle 3 (0.619 m in our run, true errors), which both stated criteria count as the approach (settled: cycle 6; on-trajectory: cycle 4, its noise-free approach is above the 0.180-m pose-noise bound until after 18.85 s); after the approach the m = 1 kg readings from the origin give 0.36-0.56 m (true or measured, settled or on-trajectory window; reading row measured: 0.412 m)."
    reason: "The paper's 0.62 m is the maximum of cycle 3 (0.619 m in our run), still inside the classical transient: the slow classical loop (poles -0.125 +- 0.70j) drops the per-cycle maximum by 36 % to the next cycle. Past the transient (the settled window, cycle 6, from 37.7 s) the error is the steady state of the sinusoids of Eq. 3.19 (the reference drops out for M = I) plus what is left of the transient: closed form (phasors plus exp(A_cl t), no simulation) steady-state maximum 0.361 m, transient at most 0.030 m there, so 0.33-0.39 m."
    evidence: tests/test_omni_registry.py::test_the_runs_maxima_are_the_closed_form_steady_state_plus_a_bounded_transient
    expected: {min: 0.33, max: 0.40}
  alternatives:
    m1_printed_origin_true_second_cycle: readings:circle_classical_pose__m1_printed_origin_true_second_cycle
    m1_printed_origin_true_last_cycle: readings:circle_classical_pose__m1_printed_origin_true_last_cycle
    m1_printed_origin_measured_settled: readings:circle_classical_pose__m1_printed_origin_measured_settled
    m1_printed_origin_measured_second_cycle: readings:circle_classical_pose__m1_printed_origin_measured_second_cycle
    m1_printed_origin_measured_last_cycle: readings:circle_classical_pose__m1_printed_origin_measured_last_cycle
    m1_printed_reference_true_settled: readings:circle_classical_pose__m1_printed_reference_true_settled
    m1_printed_reference_true_second_cycle: readings:circle_classical_pose__m1_printed_reference_true_second_cycle
    m1_printed_reference_true_last_cycle: readings:circle_classical_pose__m1_printed_reference_true_last_cycle
    m1_printed_reference_measured_settled: readings:circle_classical_pose__m1_printed_reference_measured_settled
    m1_printed_reference_measured_second_cycle: readings:circle_classical_pose__m1_printed_reference_measured_second_cycle
    m1_printed_reference_measured_last_cycle: readings:circle_classical_pose__m1_printed_reference_measured_last_cycle
    m1_mass_origin_true_settled: readings:circle_classical_pose__m1_mass_origin_true_settled
    m1_mass_origin_true_second_cycle: readings:circle_classical_pose__m1_mass_origin_true_second_cycle
    m1_mass_origin_true_last_cycle: readings:circle_classical_pose__m1_mass_origin_true_last_cycle
    m1_mass_origin_measured_settled: readings:circle_classical_pose__m1_mass_origin_measured_settled
    m1_mass_origin_measured_second_cycle: readings:circle_classical_pose__m1_mass_origin_measured_second_cycle
    m1_mass_origin_measured_last_cycle: readings:circle_classical_pose__m1_mass_origin_measured_last_cycle
    m1_mass_reference_true_settled: readings:circle_classical_pose__m1_mass_reference_true_settled
    m1_mass_reference_true_second_cycle: readings:circle_classical_pose__m1_mass_reference_true_second_cycle
    m1_mass_reference_true_last_cycle: readings:circle_classical_pose__m1_mass_reference_true_last_cycle
    m1_mass_reference_measured_settled: readings:circle_classical_pose__m1_mass_reference_measured_settled
    m1_mass_reference_measured_second_cycle: readings:circle_classical_pose__m1_mass_reference_measured_second_cycle
    m1_mass_reference_measured_last_cycle: readings:circle_classical_pose__m1_mass_reference_measured_last_cycle
    m2.5_printed_origin_true_settled: readings:circle_classical_pose__m2.5_printed_origin_true_settled
    m2.5_printed_origin_true_second_cycle: readings:circle_classical_pose__m2.5_printed_origin_true_second_cycle
    m2.5_printed_origin_true_last_cycle: readings:circle_classical_pose__m2.5_printed_origin_true_last_cycle
    m2.5_printed_origin_measured_settled: readings:circle_classical_pose__m2.5_printed_origin_measured_settled
    m2.5_printed_origin_measured_second_cycle: readings:circle_classical_pose__m2.5_printed_origin_measured_second_cycle
    m2.5_printed_origin_measured_last_cycle: readings:circle_classical_pose__m2.5_printed_origin_measured_last_cycle
    m2.5_printed_reference_true_settled: readings:circle_classical_pose__m2.5_printed_reference_true_settled
    m2.5_printed_reference_true_second_cycle: readings:circle_classical_pose__m2.5_printed_reference_true_second_cycle
    m2.5_printed_reference_true_last_cycle: readings:circle_classical_pose__m2.5_printed_reference_true_last_cycle
    m2.5_printed_reference_measured_settled: readings:circle_classical_pose__m2.5_printed_reference_measured_settled
    m2.5_printed_reference_measured_second_cycle: readings:circle_classical_pose__m2.5_printed_reference_measured_second_cycle
    m2.5_printed_reference_measured_last_cycle: readings:circle_classical_pose__m2.5_printed_reference_measured_last_cycle
    m2.5_mass_origin_true_second_cycle: readings:circle_classical_pose__m2.5_mass_origin_true_second_cycle
    m2.5_mass_origin_true_last_cycle: readings:circle_classical_pose__m2.5_mass_origin_true_last_cycle
    m2.5_mass_origin_measured_second_cycle: readings:circle_classical_pose__m2.5_mass_origin_measured_second_cycle
    m2.5_mass_origin_measured_last_cycle: readings:circle_classical_pose__m2.5_mass_origin_measured_last_cycle
    m2.5_mass_reference_true_settled: readings:circle_classical_pose__m2.5_mass_reference_true_settled
    m2.5_mass_reference_true_second_cycle: readings:circle_classical_pose__m2.5_mass_reference_true_second_cycle
    m2.5_mass_reference_true_last_cycle: readings:circle_classical_pose__m2.5_mass_reference_true_last_cycle
    m2.5_mass_reference_measured_settled: readings:circle_classical_pose__m2.5_mass_reference_measured_settled
    m2.5_mass_reference_measured_second_cycle: readings:circle_classical_pose__m2.5_mass_reference_measured_second_cycle
    m2.5_mass_reference_measured_last_cycle: readings:circle_classical_pose__m2.5_mass_reference_measured_last_cycle
    m1_printed_origin_true_on_trajectory: readings:circle_classical_pose__m1_printed_origin_true_on_trajectory
    m1_printed_reference_true_on_trajectory: readings:circle_classical_pose__m1_printed_reference_true_on_trajectory
    m1_printed_reference_measured_on_trajectory: readings:circle_classical_pose__m1_printed_reference_measured_on_trajectory
    m1_mass_origin_true_on_trajectory: readings:circle_classical_pose__m1_mass_origin_true_on_trajectory
    m1_mass_origin_measured_on_trajectory: readings:circle_classical_pose__m1_mass_origin_measured_on_trajectory
    m1_mass_reference_true_on_trajectory: readings:circle_classical_pose__m1_mass_reference_true_on_trajectory
    m1_mass_reference_measured_on_trajectory: readings:circle_classical_pose__m1_mass_reference_measured_on_trajectory
    m2.5_printed_reference_true_on_trajectory: readings:circle_classical_pose__m2.5_printed_reference_true_on_trajectory
    m2.5_printed_reference_measured_on_trajectory: readings:circle_classical_pose__m2.5_printed_reference_measured_on_trajectory
    m2.5_mass_reference_true_on_trajectory: readings:circle_classical_pose__m2.5_mass_reference_true_on_trajectory
    m2.5_mass_reference_measured_on_trajectory: readings:circle_classical_pose__m2.5_mass_reference_measured_on_trajectory
  readings:
    measured:
      metric: "circle:classical_pose_max_measured_on_trajectory"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."
      known_failure:
        cause: undecided
        settle: "Which error signal and which cycle the author plotted (the data of Figs 3.4 and 3.6 or the author's script): at m = 1 kg the measured errors of Eq. 3.10-3.11 give none of the eight maxima within its band, the true errors two (the bowtie classical pair)."
        reason: "Closed form (steady state of the sinusoids of Eq. 3.19 plus the noise n of the measured signal, plus the decaying transient; no simulation, no window code of mamp): on the trajectory from cycle 4 (25.1 s), maximum 0.412 m, between the steady-state maximum less and plus what is left of the approach (0.32-0.57 m); the paper's 0.62 m is the maximum of cycle 3 (0.619 m, true errors), which is still the approach by this criterion."
        evidence: tests/test_omni_registry.py::test_the_on_trajectory_maxima_are_the_closed_form_with_or_without_the_noise
        expected: {min: 0.31, max: 0.58}

- id: omni.circle_classical_twist
  study: omni
  where: Sec. 3.1.3, Fig. 3.4a
  statement: "Simulation, circle reference, classical: the maximum twist error norm over one complete cycle after the initial transient is 0.27 m/s."
  paper: 0.27
  unit: m/s
  kind: quantitative
  metric: circle:classical_twist_max
  band: {abs: 0.005}
  band_reason: "The paper prints two decimals and states no uncertainty: half a unit of the last digit (0.005). The simulation is exact for inputs linear between 5-ms samples, so the band is the rounding only."
  note: "Primary reading (errata, fixed before any run): m = 1 kg, printed feedforward, start at rest at the origin, true-state errors, the maximum over the first whole reference cycle after the per-cycle maxima of both error norms stop decreasing by more than 5 % (settled window, mamp.omni.windows). The alternatives are the other readings of the grid (readings table; 64 readings since issue 26 added the on-trajectory window, those without a window left out); they are shown, never used to pass. The measured-error reading of Eq. 3.10-3.11 is judged in the reading row measured. Two readings (m = 2.5 kg, mass feedforward, start at the origin, true or measured errors) have no settled window for the classical circle run (its transient still drops by more than 5 % per cycle at 50 s) and are left out of the alternatives."
  known_failure:
    cause: undecided
    settle: "The error signal and the cycle of Fig. 3.4a (the figure's data or the author's script): no reading of the 64 of the grid gives 0.27 m/s within the band (nearest 0.238 m/s, m = 2.5 kg, mass feedforward, true errors, last cycle); after the approach the m = 1 kg readings from the origin give 0.16-0.17 m/s with the true errors and 0.42-0.45 m/s with the measured ones (reading row measured: 0.450 m/s)."
    reason: "Past the transient (settled window from 37.7 s) the classical twist error is the steady state of the sinusoids of Eq. 3.19 (the reference drops out for M = I) plus what is left of the transient: closed form (phasors plus exp(A_cl t), no simulation) steady-state maximum 0.142 m/s, transient at most 0.022 m/s there, so 0.12-0.16 m/s; no post-transient cycle reaches the paper's 0.27 m/s (cycle 2, in the transient, has 0.57 m/s, cycle 3 0.21 m/s)."
    evidence: tests/test_omni_registry.py::test_the_runs_maxima_are_the_closed_form_steady_state_plus_a_bounded_transient
    expected: {min: 0.11, max: 0.17}
  alternatives:
    m1_printed_origin_true_second_cycle: readings:circle_classical_twist__m1_printed_origin_true_second_cycle
    m1_printed_origin_true_last_cycle: readings:circle_classical_twist__m1_printed_origin_true_last_cycle
    m1_printed_origin_measured_settled: readings:circle_classical_twist__m1_printed_origin_measured_settled
    m1_printed_origin_measured_second_cycle: readings:circle_classical_twist__m1_printed_origin_measured_second_cycle
    m1_printed_origin_measured_last_cycle: readings:circle_classical_twist__m1_printed_origin_measured_last_cycle
    m1_printed_reference_true_settled: readings:circle_classical_twist__m1_printed_reference_true_settled
    m1_printed_reference_true_second_cycle: readings:circle_classical_twist__m1_printed_reference_true_second_cycle
    m1_printed_reference_true_last_cycle: readings:circle_classical_twist__m1_printed_reference_true_last_cycle
    m1_printed_reference_measured_settled: readings:circle_classical_twist__m1_printed_reference_measured_settled
    m1_printed_reference_measured_second_cycle: readings:circle_classical_twist__m1_printed_reference_measured_second_cycle
    m1_printed_reference_measured_last_cycle: readings:circle_classical_twist__m1_printed_reference_measured_last_cycle
    m1_mass_origin_true_settled: readings:circle_classical_twist__m1_mass_origin_true_settled
    m1_mass_origin_true_second_cycle: readings:circle_classical_twist__m1_mass_origin_true_second_cycle
    m1_mass_origin_true_last_cycle: readings:circle_classical_twist__m1_mass_origin_true_last_cycle
    m1_mass_origin_measured_settled: readings:circle_classical_twist__m1_mass_origin_measured_settled
    m1_mass_origin_measured_second_cycle: readings:circle_classical_twist__m1_mass_origin_measured_second_cycle
    m1_mass_origin_measured_last_cycle: readings:circle_classical_twist__m1_mass_origin_measured_last_cycle
    m1_mass_reference_true_settled: readings:circle_classical_twist__m1_mass_reference_true_settled
    m1_mass_reference_true_second_cycle: readings:circle_classical_twist__m1_mass_reference_true_second_cycle
    m1_mass_reference_true_last_cycle: readings:circle_classical_twist__m1_mass_reference_true_last_cycle
    m1_mass_reference_measured_settled: readings:circle_classical_twist__m1_mass_reference_measured_settled
    m1_mass_reference_measured_second_cycle: readings:circle_classical_twist__m1_mass_reference_measured_second_cycle
    m1_mass_reference_measured_last_cycle: readings:circle_classical_twist__m1_mass_reference_measured_last_cycle
    m2.5_printed_origin_true_settled: readings:circle_classical_twist__m2.5_printed_origin_true_settled
    m2.5_printed_origin_true_second_cycle: readings:circle_classical_twist__m2.5_printed_origin_true_second_cycle
    m2.5_printed_origin_true_last_cycle: readings:circle_classical_twist__m2.5_printed_origin_true_last_cycle
    m2.5_printed_origin_measured_settled: readings:circle_classical_twist__m2.5_printed_origin_measured_settled
    m2.5_printed_origin_measured_second_cycle: readings:circle_classical_twist__m2.5_printed_origin_measured_second_cycle
    m2.5_printed_origin_measured_last_cycle: readings:circle_classical_twist__m2.5_printed_origin_measured_last_cycle
    m2.5_printed_reference_true_settled: readings:circle_classical_twist__m2.5_printed_reference_true_settled
    m2.5_printed_reference_true_second_cycle: readings:circle_classical_twist__m2.5_printed_reference_true_second_cycle
    m2.5_printed_reference_true_last_cycle: readings:circle_classical_twist__m2.5_printed_reference_true_last_cycle
    m2.5_printed_reference_measured_settled: readings:circle_classical_twist__m2.5_printed_reference_measured_settled
    m2.5_printed_reference_measured_second_cycle: readings:circle_classical_twist__m2.5_printed_reference_measured_second_cycle
    m2.5_printed_reference_measured_last_cycle: readings:circle_classical_twist__m2.5_printed_reference_measured_last_cycle
    m2.5_mass_origin_true_second_cycle: readings:circle_classical_twist__m2.5_mass_origin_true_second_cycle
    m2.5_mass_origin_true_last_cycle: readings:circle_classical_twist__m2.5_mass_origin_true_last_cycle
    m2.5_mass_origin_measured_second_cycle: readings:circle_classical_twist__m2.5_mass_origin_measured_second_cycle
    m2.5_mass_origin_measured_last_cycle: readings:circle_classical_twist__m2.5_mass_origin_measured_last_cycle
    m2.5_mass_reference_true_settled: readings:circle_classical_twist__m2.5_mass_reference_true_settled
    m2.5_mass_reference_true_second_cycle: readings:circle_classical_twist__m2.5_mass_reference_true_second_cycle
    m2.5_mass_reference_true_last_cycle: readings:circle_classical_twist__m2.5_mass_reference_true_last_cycle
    m2.5_mass_reference_measured_settled: readings:circle_classical_twist__m2.5_mass_reference_measured_settled
    m2.5_mass_reference_measured_second_cycle: readings:circle_classical_twist__m2.5_mass_reference_measured_second_cycle
    m2.5_mass_reference_measured_last_cycle: readings:circle_classical_twist__m2.5_mass_reference_measured_last_cycle
    m1_printed_origin_true_on_trajectory: readings:circle_classical_twist__m1_printed_origin_true_on_trajectory
    m1_printed_reference_true_on_trajectory: readings:circle_classical_twist__m1_printed_reference_true_on_trajectory
    m1_printed_reference_measured_on_trajectory: readings:circle_classical_twist__m1_printed_reference_measured_on_trajectory
    m1_mass_origin_true_on_trajectory: readings:circle_classical_twist__m1_mass_origin_true_on_trajectory
    m1_mass_origin_measured_on_trajectory: readings:circle_classical_twist__m1_mass_origin_measured_on_trajectory
    m1_mass_reference_true_on_trajectory: readings:circle_classical_twist__m1_mass_reference_true_on_trajectory
    m1_mass_reference_measured_on_trajectory: readings:circle_classical_twist__m1_mass_reference_measured_on_trajectory
    m2.5_printed_reference_true_on_trajectory: readings:circle_classical_twist__m2.5_printed_reference_true_on_trajectory
    m2.5_printed_reference_measured_on_trajectory: readings:circle_classical_twist__m2.5_printed_reference_measured_on_trajectory
    m2.5_mass_reference_true_on_trajectory: readings:circle_classical_twist__m2.5_mass_reference_true_on_trajectory
    m2.5_mass_reference_measured_on_trajectory: readings:circle_classical_twist__m2.5_mass_reference_measured_on_trajectory
  readings:
    measured:
      metric: "circle:classical_twist_max_measured_on_trajectory"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."
      known_failure:
        cause: undecided
        settle: "Which error signal and which cycle the author plotted (the data of Figs 3.4 and 3.6 or the author's script): at m = 1 kg the measured errors of Eq. 3.10-3.11 give none of the eight maxima within its band, the true errors two (the bowtie classical pair)."
        reason: "Closed form (steady state of the sinusoids of Eq. 3.19 plus the noise n of the measured signal, plus the decaying transient; no simulation, no window code of mamp): on the trajectory from cycle 4 (25.1 s), maximum 0.450 m/s (0.34-0.58 m/s): the twist noise of Eq. 3.19 (0.25 sin 4t, 0.25 sin 2t) passes straight into the measured twist error, which the slow classical loop cannot follow."
        evidence: tests/test_omni_registry.py::test_the_on_trajectory_maxima_are_the_closed_form_with_or_without_the_noise
        expected: {min: 0.33, max: 0.59}

- id: omni.circle_hinf_eq_3_20_pose
  study: omni
  where: Sec. 3.1.3, Fig. 3.4b
  statement: "Simulation, circle reference, H-infinity (Eq. 3.20): the maximum pose error norm over one complete cycle after the initial transient is 0.1 m."
  paper: 0.1
  unit: m
  kind: quantitative
  metric: circle:hinf_eq_3_20_pose_max
  band: {abs: 0.05}
  band_reason: "The paper prints one decimal and states no uncertainty: half a unit of the last digit (0.05). The simulation is exact for inputs linear between 5-ms samples, so the band is the rounding only."
  note: "Primary reading (errata, fixed before any run): m = 1 kg, printed feedforward, start at rest at the origin, true-state errors, the maximum over the first whole reference cycle after the per-cycle maxima of both error norms stop decreasing by more than 5 % (settled window, mamp.omni.windows). The alternatives are the other readings of the grid (readings table; 64 readings since issue 26 added the on-trajectory window, those without a window left out); they are shown, never used to pass. The measured-error reading of Eq. 3.10-3.11 is judged in the reading row measured."
  known_failure:
    cause: undecided
    settle: "The robot's mass and inertia (not given) or the author's data: every reading of the 64 of the grid gives 0.15-0.35 m (nearest 0.152 m, m = 2.5 kg, mass feedforward, start on the reference, true errors, last cycle); for M = I the true error's floor is the pose noise passed by the fast loop (closed form 0.154-0.158 m), and the measured errors of Eq. 3.10-3.11 (reading row measured) give 0.237 m."
    reason: "With M = I and the printed feedforward the error obeys E' = (A - B_p G) E + B_p (-G n + d): the reference drops out, and past the transient the true error is the steady state of the sinusoids of Eq. 3.19. The Eq. 3.20 loop is fast (|T(jw)| about 1 at the noise's 2-4 rad/s), so the true state follows the measurement noise and the true errors are the noise's size on either reference: closed form (phasors plus the decaying transient, no simulation) 0.154-0.157 m in the settled window (from 18.85 s). The paper's value is below that floor; the measured-error readings come nearer (alternatives), so the paper probably plotted measured errors, while the primary reading, fixed beforehand, uses the true state (Eq. 3.6)."
    evidence: tests/test_omni_registry.py::test_the_runs_maxima_are_the_closed_form_steady_state_plus_a_bounded_transient
    expected: {min: 0.154, max: 0.158}
  alternatives:
    m1_printed_origin_true_second_cycle: readings:circle_hinf_eq_3_20_pose__m1_printed_origin_true_second_cycle
    m1_printed_origin_true_last_cycle: readings:circle_hinf_eq_3_20_pose__m1_printed_origin_true_last_cycle
    m1_printed_origin_measured_settled: readings:circle_hinf_eq_3_20_pose__m1_printed_origin_measured_settled
    m1_printed_origin_measured_second_cycle: readings:circle_hinf_eq_3_20_pose__m1_printed_origin_measured_second_cycle
    m1_printed_origin_measured_last_cycle: readings:circle_hinf_eq_3_20_pose__m1_printed_origin_measured_last_cycle
    m1_printed_reference_true_settled: readings:circle_hinf_eq_3_20_pose__m1_printed_reference_true_settled
    m1_printed_reference_true_second_cycle: readings:circle_hinf_eq_3_20_pose__m1_printed_reference_true_second_cycle
    m1_printed_reference_true_last_cycle: readings:circle_hinf_eq_3_20_pose__m1_printed_reference_true_last_cycle
    m1_printed_reference_measured_settled: readings:circle_hinf_eq_3_20_pose__m1_printed_reference_measured_settled
    m1_printed_reference_measured_second_cycle: readings:circle_hinf_eq_3_20_pose__m1_printed_reference_measured_second_cycle
    m1_printed_reference_measured_last_cycle: readings:circle_hinf_eq_3_20_pose__m1_printed_reference_measured_last_cycle
    m1_mass_origin_true_settled: readings:circle_hinf_eq_3_20_pose__m1_mass_origin_true_settled
    m1_mass_origin_true_second_cycle: readings:circle_hinf_eq_3_20_pose__m1_mass_origin_true_second_cycle
    m1_mass_origin_true_last_cycle: readings:circle_hinf_eq_3_20_pose__m1_mass_origin_true_last_cycle
    m1_mass_origin_measured_settled: readings:circle_hinf_eq_3_20_pose__m1_mass_origin_measured_settled
    m1_mass_origin_measured_second_cycle: readings:circle_hinf_eq_3_20_pose__m1_mass_origin_measured_second_cycle
    m1_mass_origin_measured_last_cycle: readings:circle_hinf_eq_3_20_pose__m1_mass_origin_measured_last_cycle
    m1_mass_reference_true_settled: readings:circle_hinf_eq_3_20_pose__m1_mass_reference_true_settled
    m1_mass_reference_true_second_cycle: readings:circle_hinf_eq_3_20_pose__m1_mass_reference_true_second_cycle
    m1_mass_reference_true_last_cycle: readings:circle_hinf_eq_3_20_pose__m1_mass_reference_true_last_cycle
    m1_mass_reference_measured_settled: readings:circle_hinf_eq_3_20_pose__m1_mass_reference_measured_settled
    m1_mass_reference_measured_second_cycle: readings:circle_hinf_eq_3_20_pose__m1_mass_reference_measured_second_cycle
    m1_mass_reference_measured_last_cycle: readings:circle_hinf_eq_3_20_pose__m1_mass_reference_measured_last_cycle
    m2.5_printed_origin_true_settled: readings:circle_hinf_eq_3_20_pose__m2.5_printed_origin_true_settled
    m2.5_printed_origin_true_second_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_printed_origin_true_second_cycle
    m2.5_printed_origin_true_last_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_printed_origin_true_last_cycle
    m2.5_printed_origin_measured_settled: readings:circle_hinf_eq_3_20_pose__m2.5_printed_origin_measured_settled
    m2.5_printed_origin_measured_second_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_printed_origin_measured_second_cycle
    m2.5_printed_origin_measured_last_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_printed_origin_measured_last_cycle
    m2.5_printed_reference_true_settled: readings:circle_hinf_eq_3_20_pose__m2.5_printed_reference_true_settled
    m2.5_printed_reference_true_second_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_printed_reference_true_second_cycle
    m2.5_printed_reference_true_last_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_printed_reference_true_last_cycle
    m2.5_printed_reference_measured_settled: readings:circle_hinf_eq_3_20_pose__m2.5_printed_reference_measured_settled
    m2.5_printed_reference_measured_second_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_printed_reference_measured_second_cycle
    m2.5_printed_reference_measured_last_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_printed_reference_measured_last_cycle
    m2.5_mass_origin_true_settled: readings:circle_hinf_eq_3_20_pose__m2.5_mass_origin_true_settled
    m2.5_mass_origin_true_second_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_mass_origin_true_second_cycle
    m2.5_mass_origin_true_last_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_mass_origin_true_last_cycle
    m2.5_mass_origin_measured_settled: readings:circle_hinf_eq_3_20_pose__m2.5_mass_origin_measured_settled
    m2.5_mass_origin_measured_second_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_mass_origin_measured_second_cycle
    m2.5_mass_origin_measured_last_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_mass_origin_measured_last_cycle
    m2.5_mass_reference_true_settled: readings:circle_hinf_eq_3_20_pose__m2.5_mass_reference_true_settled
    m2.5_mass_reference_true_second_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_mass_reference_true_second_cycle
    m2.5_mass_reference_true_last_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_mass_reference_true_last_cycle
    m2.5_mass_reference_measured_settled: readings:circle_hinf_eq_3_20_pose__m2.5_mass_reference_measured_settled
    m2.5_mass_reference_measured_second_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_mass_reference_measured_second_cycle
    m2.5_mass_reference_measured_last_cycle: readings:circle_hinf_eq_3_20_pose__m2.5_mass_reference_measured_last_cycle
    m1_printed_origin_true_on_trajectory: readings:circle_hinf_eq_3_20_pose__m1_printed_origin_true_on_trajectory
    m1_printed_reference_true_on_trajectory: readings:circle_hinf_eq_3_20_pose__m1_printed_reference_true_on_trajectory
    m1_printed_reference_measured_on_trajectory: readings:circle_hinf_eq_3_20_pose__m1_printed_reference_measured_on_trajectory
    m1_mass_origin_true_on_trajectory: readings:circle_hinf_eq_3_20_pose__m1_mass_origin_true_on_trajectory
    m1_mass_origin_measured_on_trajectory: readings:circle_hinf_eq_3_20_pose__m1_mass_origin_measured_on_trajectory
    m1_mass_reference_true_on_trajectory: readings:circle_hinf_eq_3_20_pose__m1_mass_reference_true_on_trajectory
    m1_mass_reference_measured_on_trajectory: readings:circle_hinf_eq_3_20_pose__m1_mass_reference_measured_on_trajectory
    m2.5_printed_origin_true_on_trajectory: readings:circle_hinf_eq_3_20_pose__m2.5_printed_origin_true_on_trajectory
    m2.5_printed_origin_measured_on_trajectory: readings:circle_hinf_eq_3_20_pose__m2.5_printed_origin_measured_on_trajectory
    m2.5_printed_reference_true_on_trajectory: readings:circle_hinf_eq_3_20_pose__m2.5_printed_reference_true_on_trajectory
    m2.5_printed_reference_measured_on_trajectory: readings:circle_hinf_eq_3_20_pose__m2.5_printed_reference_measured_on_trajectory
    m2.5_mass_origin_true_on_trajectory: readings:circle_hinf_eq_3_20_pose__m2.5_mass_origin_true_on_trajectory
    m2.5_mass_origin_measured_on_trajectory: readings:circle_hinf_eq_3_20_pose__m2.5_mass_origin_measured_on_trajectory
    m2.5_mass_reference_true_on_trajectory: readings:circle_hinf_eq_3_20_pose__m2.5_mass_reference_true_on_trajectory
    m2.5_mass_reference_measured_on_trajectory: readings:circle_hinf_eq_3_20_pose__m2.5_mass_reference_measured_on_trajectory
  readings:
    measured:
      metric: "circle:hinf_eq_3_20_pose_max_measured_on_trajectory"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."
      known_failure:
        cause: undecided
        settle: "The robot's mass, inertia and start (not given) or the author's data: every reading of the grid gives 0.15-0.35 m; at m = 1 kg the true errors give 0.156 m and the measured 0.237 m."
        reason: "Closed form (steady state of the sinusoids of Eq. 3.19 plus the noise n of the measured signal, plus the decaying transient; no simulation, no window code of mamp): on the trajectory from cycle 2 (12.57 s), maximum 0.237 m (0.22-0.27 m): the fast Eq. 3.20 loop makes the true pose follow the measurement noise, and the measured error adds that noise again."
        evidence: tests/test_omni_registry.py::test_the_on_trajectory_maxima_are_the_closed_form_with_or_without_the_noise
        expected: {min: 0.22, max: 0.27}

- id: omni.circle_hinf_eq_3_20_twist
  study: omni
  where: Sec. 3.1.3, Fig. 3.4b
  statement: "Simulation, circle reference, H-infinity (Eq. 3.20): the maximum twist error norm over one complete cycle after the initial transient is 0.2 m/s."
  paper: 0.2
  unit: m/s
  kind: quantitative
  metric: circle:hinf_eq_3_20_twist_max
  band: {abs: 0.05}
  band_reason: "The paper prints one decimal and states no uncertainty: half a unit of the last digit (0.05). The simulation is exact for inputs linear between 5-ms samples, so the band is the rounding only."
  note: "Primary reading (errata, fixed before any run): m = 1 kg, printed feedforward, start at rest at the origin, true-state errors, the maximum over the first whole reference cycle after the per-cycle maxima of both error norms stop decreasing by more than 5 % (settled window, mamp.omni.windows). The alternatives are the other readings of the grid (readings table; 64 readings since issue 26 added the on-trajectory window, those without a window left out); they are shown, never used to pass. The measured-error reading of Eq. 3.10-3.11 is judged in the reading row measured."
  known_failure:
    cause: undecided
    settle: "The robot's mass and the feedforward (not given for this purpose) or the author's script: with the measured errors of Eq. 3.10-3.11 (reading row measured, m = 1 kg as in the primary reading, Eq. 3.12 holding for M = I) the maximum is 0.115 m/s; at m = 2.5 kg it is 0.202 m/s, inside the band, with the mass feedforward M x_r'' (not the printed Eq. 3.9/3.14) and 0.284 m/s with the printed one (alternatives); the true errors give 0.33-0.42 m/s in every reading."
    reason: "With M = I and the printed feedforward the error obeys E' = (A - B_p G) E + B_p (-G n + d): the reference drops out, and past the transient the true error is the steady state of the sinusoids of Eq. 3.19. The Eq. 3.20 loop is fast (|T(jw)| about 1 at the noise's 2-4 rad/s), so the true state follows the measurement noise and the true errors are the noise's size on either reference: closed form (phasors plus the decaying transient, no simulation) 0.391-0.392 m/s in the settled window (from 18.85 s). The paper's value is below that floor; the measured-error readings come nearer (alternatives), so the paper probably plotted measured errors, while the primary reading, fixed beforehand, uses the true state (Eq. 3.6)."
    evidence: tests/test_omni_registry.py::test_the_runs_maxima_are_the_closed_form_steady_state_plus_a_bounded_transient
    expected: {min: 0.39, max: 0.393}
  alternatives:
    m1_printed_origin_true_second_cycle: readings:circle_hinf_eq_3_20_twist__m1_printed_origin_true_second_cycle
    m1_printed_origin_true_last_cycle: readings:circle_hinf_eq_3_20_twist__m1_printed_origin_true_last_cycle
    m1_printed_origin_measured_settled: readings:circle_hinf_eq_3_20_twist__m1_printed_origin_measured_settled
    m1_printed_origin_measured_second_cycle: readings:circle_hinf_eq_3_20_twist__m1_printed_origin_measured_second_cycle
    m1_printed_origin_measured_last_cycle: readings:circle_hinf_eq_3_20_twist__m1_printed_origin_measured_last_cycle
    m1_printed_reference_true_settled: readings:circle_hinf_eq_3_20_twist__m1_printed_reference_true_settled
    m1_printed_reference_true_second_cycle: readings:circle_hinf_eq_3_20_twist__m1_printed_reference_true_second_cycle
    m1_printed_reference_true_last_cycle: readings:circle_hinf_eq_3_20_twist__m1_printed_reference_true_last_cycle
    m1_printed_reference_measured_settled: readings:circle_hinf_eq_3_20_twist__m1_printed_reference_measured_settled
    m1_printed_reference_measured_second_cycle: readings:circle_hinf_eq_3_20_twist__m1_printed_reference_measured_second_cycle
    m1_printed_reference_measured_last_cycle: readings:circle_hinf_eq_3_20_twist__m1_printed_reference_measured_last_cycle
    m1_mass_origin_true_settled: readings:circle_hinf_eq_3_20_twist__m1_mass_origin_true_settled
    m1_mass_origin_true_second_cycle: readings:circle_hinf_eq_3_20_twist__m1_mass_origin_true_second_cycle
    m1_mass_origin_true_last_cycle: readings:circle_hinf_eq_3_20_twist__m1_mass_origin_true_last_cycle
    m1_mass_origin_measured_settled: readings:circle_hinf_eq_3_20_twist__m1_mass_origin_measured_settled
    m1_mass_origin_measured_second_cycle: readings:circle_hinf_eq_3_20_twist__m1_mass_origin_measured_second_cycle
    m1_mass_origin_measured_last_cycle: readings:circle_hinf_eq_3_20_twist__m1_mass_origin_measured_last_cycle
    m1_mass_reference_true_settled: readings:circle_hinf_eq_3_20_twist__m1_mass_reference_true_settled
    m1_mass_reference_true_second_cycle: readings:circle_hinf_eq_3_20_twist__m1_mass_reference_true_second_cycle
    m1_mass_reference_true_last_cycle: readings:circle_hinf_eq_3_20_twist__m1_mass_reference_true_last_cycle
    m1_mass_reference_measured_settled: readings:circle_hinf_eq_3_20_twist__m1_mass_reference_measured_settled
    m1_mass_reference_measured_second_cycle: readings:circle_hinf_eq_3_20_twist__m1_mass_reference_measured_second_cycle
    m1_mass_reference_measured_last_cycle: readings:circle_hinf_eq_3_20_twist__m1_mass_reference_measured_last_cycle
    m2.5_printed_origin_true_settled: readings:circle_hinf_eq_3_20_twist__m2.5_printed_origin_true_settled
    m2.5_printed_origin_true_second_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_printed_origin_true_second_cycle
    m2.5_printed_origin_true_last_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_printed_origin_true_last_cycle
    m2.5_printed_origin_measured_settled: readings:circle_hinf_eq_3_20_twist__m2.5_printed_origin_measured_settled
    m2.5_printed_origin_measured_second_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_printed_origin_measured_second_cycle
    m2.5_printed_origin_measured_last_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_printed_origin_measured_last_cycle
    m2.5_printed_reference_true_settled: readings:circle_hinf_eq_3_20_twist__m2.5_printed_reference_true_settled
    m2.5_printed_reference_true_second_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_printed_reference_true_second_cycle
    m2.5_printed_reference_true_last_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_printed_reference_true_last_cycle
    m2.5_printed_reference_measured_settled: readings:circle_hinf_eq_3_20_twist__m2.5_printed_reference_measured_settled
    m2.5_printed_reference_measured_second_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_printed_reference_measured_second_cycle
    m2.5_printed_reference_measured_last_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_printed_reference_measured_last_cycle
    m2.5_mass_origin_true_settled: readings:circle_hinf_eq_3_20_twist__m2.5_mass_origin_true_settled
    m2.5_mass_origin_true_second_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_mass_origin_true_second_cycle
    m2.5_mass_origin_true_last_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_mass_origin_true_last_cycle
    m2.5_mass_origin_measured_settled: readings:circle_hinf_eq_3_20_twist__m2.5_mass_origin_measured_settled
    m2.5_mass_origin_measured_second_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_mass_origin_measured_second_cycle
    m2.5_mass_origin_measured_last_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_mass_origin_measured_last_cycle
    m2.5_mass_reference_true_settled: readings:circle_hinf_eq_3_20_twist__m2.5_mass_reference_true_settled
    m2.5_mass_reference_true_second_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_mass_reference_true_second_cycle
    m2.5_mass_reference_true_last_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_mass_reference_true_last_cycle
    m2.5_mass_reference_measured_settled: readings:circle_hinf_eq_3_20_twist__m2.5_mass_reference_measured_settled
    m2.5_mass_reference_measured_second_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_mass_reference_measured_second_cycle
    m2.5_mass_reference_measured_last_cycle: readings:circle_hinf_eq_3_20_twist__m2.5_mass_reference_measured_last_cycle
    m1_printed_origin_true_on_trajectory: readings:circle_hinf_eq_3_20_twist__m1_printed_origin_true_on_trajectory
    m1_printed_reference_true_on_trajectory: readings:circle_hinf_eq_3_20_twist__m1_printed_reference_true_on_trajectory
    m1_printed_reference_measured_on_trajectory: readings:circle_hinf_eq_3_20_twist__m1_printed_reference_measured_on_trajectory
    m1_mass_origin_true_on_trajectory: readings:circle_hinf_eq_3_20_twist__m1_mass_origin_true_on_trajectory
    m1_mass_origin_measured_on_trajectory: readings:circle_hinf_eq_3_20_twist__m1_mass_origin_measured_on_trajectory
    m1_mass_reference_true_on_trajectory: readings:circle_hinf_eq_3_20_twist__m1_mass_reference_true_on_trajectory
    m1_mass_reference_measured_on_trajectory: readings:circle_hinf_eq_3_20_twist__m1_mass_reference_measured_on_trajectory
    m2.5_printed_origin_true_on_trajectory: readings:circle_hinf_eq_3_20_twist__m2.5_printed_origin_true_on_trajectory
    m2.5_printed_origin_measured_on_trajectory: readings:circle_hinf_eq_3_20_twist__m2.5_printed_origin_measured_on_trajectory
    m2.5_printed_reference_true_on_trajectory: readings:circle_hinf_eq_3_20_twist__m2.5_printed_reference_true_on_trajectory
    m2.5_printed_reference_measured_on_trajectory: readings:circle_hinf_eq_3_20_twist__m2.5_printed_reference_measured_on_trajectory
    m2.5_mass_origin_true_on_trajectory: readings:circle_hinf_eq_3_20_twist__m2.5_mass_origin_true_on_trajectory
    m2.5_mass_origin_measured_on_trajectory: readings:circle_hinf_eq_3_20_twist__m2.5_mass_origin_measured_on_trajectory
    m2.5_mass_reference_true_on_trajectory: readings:circle_hinf_eq_3_20_twist__m2.5_mass_reference_true_on_trajectory
    m2.5_mass_reference_measured_on_trajectory: readings:circle_hinf_eq_3_20_twist__m2.5_mass_reference_measured_on_trajectory
  readings:
    measured:
      metric: "circle:hinf_eq_3_20_twist_max_measured_on_trajectory"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."
      known_failure:
        cause: undecided
        settle: "The robot's mass and the feedforward (not given for this purpose): with the measured errors the on-trajectory maximum is 0.115 m/s at m = 1 kg, 0.202 m/s (inside the band) at m = 2.5 kg with the mass feedforward M x_r'' that Eq. 3.9/3.14 do not print, 0.284 m/s at m = 2.5 kg with the printed one (alternatives)."
        reason: "Closed form (steady state of the sinusoids of Eq. 3.19 plus the noise n of the measured signal, plus the decaying transient; no simulation, no window code of mamp): on the trajectory from cycle 2 (12.57 s), maximum 0.115 m/s (0.10-0.13 m/s): with m = 1 kg the fast loop makes the true twist follow the twist noise, so the measured twist error (true twist plus noise minus reference) is small, below the paper's 0.2 m/s."
        evidence: tests/test_omni_registry.py::test_the_on_trajectory_maxima_are_the_closed_form_with_or_without_the_noise
        expected: {min: 0.1, max: 0.13}

- id: omni.bowtie_classical_pose
  study: omni
  where: Sec. 3.1.3, Fig. 3.6a
  statement: "Simulation, bowtie reference, classical: the maximum pose error norm over one complete cycle after the initial transient is 0.3 m."
  paper: 0.3
  unit: m
  kind: quantitative
  metric: bowtie:classical_pose_max
  band: {abs: 0.05}
  band_reason: "The paper prints one decimal and states no uncertainty: half a unit of the last digit (0.05). The simulation is exact for inputs linear between 5-ms samples, so the band is the rounding only."
  note: "Primary reading (errata, fixed before any run): m = 1 kg, printed feedforward, start at rest at the origin, true-state errors, the maximum over the first whole reference cycle after the per-cycle maxima of both error norms stop decreasing by more than 5 % (settled window, mamp.omni.windows). The alternatives are the other readings of the grid (readings table; 64 readings since issue 26 added the on-trajectory window, those without a window left out); they are shown, never used to pass. The measured-error reading of Eq. 3.10-3.11 is judged in the reading row measured."
  alternatives:
    m1_printed_origin_true_second_cycle: readings:bowtie_classical_pose__m1_printed_origin_true_second_cycle
    m1_printed_origin_true_last_cycle: readings:bowtie_classical_pose__m1_printed_origin_true_last_cycle
    m1_printed_origin_measured_settled: readings:bowtie_classical_pose__m1_printed_origin_measured_settled
    m1_printed_origin_measured_second_cycle: readings:bowtie_classical_pose__m1_printed_origin_measured_second_cycle
    m1_printed_origin_measured_last_cycle: readings:bowtie_classical_pose__m1_printed_origin_measured_last_cycle
    m1_printed_reference_true_settled: readings:bowtie_classical_pose__m1_printed_reference_true_settled
    m1_printed_reference_true_second_cycle: readings:bowtie_classical_pose__m1_printed_reference_true_second_cycle
    m1_printed_reference_true_last_cycle: readings:bowtie_classical_pose__m1_printed_reference_true_last_cycle
    m1_printed_reference_measured_settled: readings:bowtie_classical_pose__m1_printed_reference_measured_settled
    m1_printed_reference_measured_second_cycle: readings:bowtie_classical_pose__m1_printed_reference_measured_second_cycle
    m1_printed_reference_measured_last_cycle: readings:bowtie_classical_pose__m1_printed_reference_measured_last_cycle
    m1_mass_origin_true_settled: readings:bowtie_classical_pose__m1_mass_origin_true_settled
    m1_mass_origin_true_second_cycle: readings:bowtie_classical_pose__m1_mass_origin_true_second_cycle
    m1_mass_origin_true_last_cycle: readings:bowtie_classical_pose__m1_mass_origin_true_last_cycle
    m1_mass_origin_measured_settled: readings:bowtie_classical_pose__m1_mass_origin_measured_settled
    m1_mass_origin_measured_second_cycle: readings:bowtie_classical_pose__m1_mass_origin_measured_second_cycle
    m1_mass_origin_measured_last_cycle: readings:bowtie_classical_pose__m1_mass_origin_measured_last_cycle
    m1_mass_reference_true_settled: readings:bowtie_classical_pose__m1_mass_reference_true_settled
    m1_mass_reference_true_second_cycle: readings:bowtie_classical_pose__m1_mass_reference_true_second_cycle
    m1_mass_reference_true_last_cycle: readings:bowtie_classical_pose__m1_mass_reference_true_last_cycle
    m1_mass_reference_measured_settled: readings:bowtie_classical_pose__m1_mass_reference_measured_settled
    m1_mass_reference_measured_second_cycle: readings:bowtie_classical_pose__m1_mass_reference_measured_second_cycle
    m1_mass_reference_measured_last_cycle: readings:bowtie_classical_pose__m1_mass_reference_measured_last_cycle
    m2.5_printed_origin_true_settled: readings:bowtie_classical_pose__m2.5_printed_origin_true_settled
    m2.5_printed_origin_true_second_cycle: readings:bowtie_classical_pose__m2.5_printed_origin_true_second_cycle
    m2.5_printed_origin_true_last_cycle: readings:bowtie_classical_pose__m2.5_printed_origin_true_last_cycle
    m2.5_printed_origin_measured_settled: readings:bowtie_classical_pose__m2.5_printed_origin_measured_settled
    m2.5_printed_origin_measured_second_cycle: readings:bowtie_classical_pose__m2.5_printed_origin_measured_second_cycle
    m2.5_printed_origin_measured_last_cycle: readings:bowtie_classical_pose__m2.5_printed_origin_measured_last_cycle
    m2.5_printed_reference_true_settled: readings:bowtie_classical_pose__m2.5_printed_reference_true_settled
    m2.5_printed_reference_true_second_cycle: readings:bowtie_classical_pose__m2.5_printed_reference_true_second_cycle
    m2.5_printed_reference_true_last_cycle: readings:bowtie_classical_pose__m2.5_printed_reference_true_last_cycle
    m2.5_printed_reference_measured_settled: readings:bowtie_classical_pose__m2.5_printed_reference_measured_settled
    m2.5_printed_reference_measured_second_cycle: readings:bowtie_classical_pose__m2.5_printed_reference_measured_second_cycle
    m2.5_printed_reference_measured_last_cycle: readings:bowtie_classical_pose__m2.5_printed_reference_measured_last_cycle
    m2.5_mass_origin_true_settled: readings:bowtie_classical_pose__m2.5_mass_origin_true_settled
    m2.5_mass_origin_true_second_cycle: readings:bowtie_classical_pose__m2.5_mass_origin_true_second_cycle
    m2.5_mass_origin_true_last_cycle: readings:bowtie_classical_pose__m2.5_mass_origin_true_last_cycle
    m2.5_mass_origin_measured_settled: readings:bowtie_classical_pose__m2.5_mass_origin_measured_settled
    m2.5_mass_origin_measured_second_cycle: readings:bowtie_classical_pose__m2.5_mass_origin_measured_second_cycle
    m2.5_mass_origin_measured_last_cycle: readings:bowtie_classical_pose__m2.5_mass_origin_measured_last_cycle
    m2.5_mass_reference_true_settled: readings:bowtie_classical_pose__m2.5_mass_reference_true_settled
    m2.5_mass_reference_true_second_cycle: readings:bowtie_classical_pose__m2.5_mass_reference_true_second_cycle
    m2.5_mass_reference_true_last_cycle: readings:bowtie_classical_pose__m2.5_mass_reference_true_last_cycle
    m2.5_mass_reference_measured_settled: readings:bowtie_classical_pose__m2.5_mass_reference_measured_settled
    m2.5_mass_reference_measured_second_cycle: readings:bowtie_classical_pose__m2.5_mass_reference_measured_second_cycle
    m2.5_mass_reference_measured_last_cycle: readings:bowtie_classical_pose__m2.5_mass_reference_measured_last_cycle
    m1_printed_origin_true_on_trajectory: readings:bowtie_classical_pose__m1_printed_origin_true_on_trajectory
    m1_printed_reference_true_on_trajectory: readings:bowtie_classical_pose__m1_printed_reference_true_on_trajectory
    m1_printed_reference_measured_on_trajectory: readings:bowtie_classical_pose__m1_printed_reference_measured_on_trajectory
    m1_mass_origin_true_on_trajectory: readings:bowtie_classical_pose__m1_mass_origin_true_on_trajectory
    m1_mass_origin_measured_on_trajectory: readings:bowtie_classical_pose__m1_mass_origin_measured_on_trajectory
    m1_mass_reference_true_on_trajectory: readings:bowtie_classical_pose__m1_mass_reference_true_on_trajectory
    m1_mass_reference_measured_on_trajectory: readings:bowtie_classical_pose__m1_mass_reference_measured_on_trajectory
    m2.5_printed_origin_true_on_trajectory: readings:bowtie_classical_pose__m2.5_printed_origin_true_on_trajectory
    m2.5_printed_origin_measured_on_trajectory: readings:bowtie_classical_pose__m2.5_printed_origin_measured_on_trajectory
    m2.5_printed_reference_true_on_trajectory: readings:bowtie_classical_pose__m2.5_printed_reference_true_on_trajectory
    m2.5_printed_reference_measured_on_trajectory: readings:bowtie_classical_pose__m2.5_printed_reference_measured_on_trajectory
    m2.5_mass_origin_true_on_trajectory: readings:bowtie_classical_pose__m2.5_mass_origin_true_on_trajectory
    m2.5_mass_origin_measured_on_trajectory: readings:bowtie_classical_pose__m2.5_mass_origin_measured_on_trajectory
    m2.5_mass_reference_true_on_trajectory: readings:bowtie_classical_pose__m2.5_mass_reference_true_on_trajectory
    m2.5_mass_reference_measured_on_trajectory: readings:bowtie_classical_pose__m2.5_mass_reference_measured_on_trajectory
  readings:
    measured:
      metric: "bowtie:classical_pose_max_measured_on_trajectory"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."
      known_failure:
        cause: undecided
        settle: "Which error signal and which cycle the author plotted (the data of Figs 3.4 and 3.6 or the author's script): at m = 1 kg the measured errors of Eq. 3.10-3.11 give none of the eight maxima within its band, the true errors two (the bowtie classical pair)."
        reason: "Closed form (steady state of the sinusoids of Eq. 3.19 plus the noise n of the measured signal, plus the decaying transient; no simulation, no window code of mamp): on the trajectory from cycle 2 (12.57 s), maximum 0.467 m (0.34-0.61 m): the pose noise of Eq. 3.19 (up to 0.18 m) adds to the classical loop's true error (0.376 m in this cycle), above the paper's 0.3 m that the true errors reproduce in the settled window (0.348 m)."
        evidence: tests/test_omni_registry.py::test_the_on_trajectory_maxima_are_the_closed_form_with_or_without_the_noise
        expected: {min: 0.33, max: 0.62}

- id: omni.bowtie_classical_twist
  study: omni
  where: Sec. 3.1.3, Fig. 3.6a
  statement: "Simulation, bowtie reference, classical: the maximum twist error norm over one complete cycle after the initial transient is 0.18 m/s."
  paper: 0.18
  unit: m/s
  kind: quantitative
  metric: bowtie:classical_twist_max
  band: {abs: 0.005}
  band_reason: "The paper prints two decimals and states no uncertainty: half a unit of the last digit (0.005). The simulation is exact for inputs linear between 5-ms samples, so the band is the rounding only."
  note: "Primary reading (errata, fixed before any run): m = 1 kg, printed feedforward, start at rest at the origin, true-state errors, the maximum over the first whole reference cycle after the per-cycle maxima of both error norms stop decreasing by more than 5 % (settled window, mamp.omni.windows). The alternatives are the other readings of the grid (readings table; 64 readings since issue 26 added the on-trajectory window, those without a window left out); they are shown, never used to pass. The measured-error reading of Eq. 3.10-3.11 is judged in the reading row measured."
  alternatives:
    m1_printed_origin_true_second_cycle: readings:bowtie_classical_twist__m1_printed_origin_true_second_cycle
    m1_printed_origin_true_last_cycle: readings:bowtie_classical_twist__m1_printed_origin_true_last_cycle
    m1_printed_origin_measured_settled: readings:bowtie_classical_twist__m1_printed_origin_measured_settled
    m1_printed_origin_measured_second_cycle: readings:bowtie_classical_twist__m1_printed_origin_measured_second_cycle
    m1_printed_origin_measured_last_cycle: readings:bowtie_classical_twist__m1_printed_origin_measured_last_cycle
    m1_printed_reference_true_settled: readings:bowtie_classical_twist__m1_printed_reference_true_settled
    m1_printed_reference_true_second_cycle: readings:bowtie_classical_twist__m1_printed_reference_true_second_cycle
    m1_printed_reference_true_last_cycle: readings:bowtie_classical_twist__m1_printed_reference_true_last_cycle
    m1_printed_reference_measured_settled: readings:bowtie_classical_twist__m1_printed_reference_measured_settled
    m1_printed_reference_measured_second_cycle: readings:bowtie_classical_twist__m1_printed_reference_measured_second_cycle
    m1_printed_reference_measured_last_cycle: readings:bowtie_classical_twist__m1_printed_reference_measured_last_cycle
    m1_mass_origin_true_settled: readings:bowtie_classical_twist__m1_mass_origin_true_settled
    m1_mass_origin_true_second_cycle: readings:bowtie_classical_twist__m1_mass_origin_true_second_cycle
    m1_mass_origin_true_last_cycle: readings:bowtie_classical_twist__m1_mass_origin_true_last_cycle
    m1_mass_origin_measured_settled: readings:bowtie_classical_twist__m1_mass_origin_measured_settled
    m1_mass_origin_measured_second_cycle: readings:bowtie_classical_twist__m1_mass_origin_measured_second_cycle
    m1_mass_origin_measured_last_cycle: readings:bowtie_classical_twist__m1_mass_origin_measured_last_cycle
    m1_mass_reference_true_settled: readings:bowtie_classical_twist__m1_mass_reference_true_settled
    m1_mass_reference_true_second_cycle: readings:bowtie_classical_twist__m1_mass_reference_true_second_cycle
    m1_mass_reference_true_last_cycle: readings:bowtie_classical_twist__m1_mass_reference_true_last_cycle
    m1_mass_reference_measured_settled: readings:bowtie_classical_twist__m1_mass_reference_measured_settled
    m1_mass_reference_measured_second_cycle: readings:bowtie_classical_twist__m1_mass_reference_measured_second_cycle
    m1_mass_reference_measured_last_cycle: readings:bowtie_classical_twist__m1_mass_reference_measured_last_cycle
    m2.5_printed_origin_true_settled: readings:bowtie_classical_twist__m2.5_printed_origin_true_settled
    m2.5_printed_origin_true_second_cycle: readings:bowtie_classical_twist__m2.5_printed_origin_true_second_cycle
    m2.5_printed_origin_true_last_cycle: readings:bowtie_classical_twist__m2.5_printed_origin_true_last_cycle
    m2.5_printed_origin_measured_settled: readings:bowtie_classical_twist__m2.5_printed_origin_measured_settled
    m2.5_printed_origin_measured_second_cycle: readings:bowtie_classical_twist__m2.5_printed_origin_measured_second_cycle
    m2.5_printed_origin_measured_last_cycle: readings:bowtie_classical_twist__m2.5_printed_origin_measured_last_cycle
    m2.5_printed_reference_true_settled: readings:bowtie_classical_twist__m2.5_printed_reference_true_settled
    m2.5_printed_reference_true_second_cycle: readings:bowtie_classical_twist__m2.5_printed_reference_true_second_cycle
    m2.5_printed_reference_true_last_cycle: readings:bowtie_classical_twist__m2.5_printed_reference_true_last_cycle
    m2.5_printed_reference_measured_settled: readings:bowtie_classical_twist__m2.5_printed_reference_measured_settled
    m2.5_printed_reference_measured_second_cycle: readings:bowtie_classical_twist__m2.5_printed_reference_measured_second_cycle
    m2.5_printed_reference_measured_last_cycle: readings:bowtie_classical_twist__m2.5_printed_reference_measured_last_cycle
    m2.5_mass_origin_true_settled: readings:bowtie_classical_twist__m2.5_mass_origin_true_settled
    m2.5_mass_origin_true_second_cycle: readings:bowtie_classical_twist__m2.5_mass_origin_true_second_cycle
    m2.5_mass_origin_true_last_cycle: readings:bowtie_classical_twist__m2.5_mass_origin_true_last_cycle
    m2.5_mass_origin_measured_settled: readings:bowtie_classical_twist__m2.5_mass_origin_measured_settled
    m2.5_mass_origin_measured_second_cycle: readings:bowtie_classical_twist__m2.5_mass_origin_measured_second_cycle
    m2.5_mass_origin_measured_last_cycle: readings:bowtie_classical_twist__m2.5_mass_origin_measured_last_cycle
    m2.5_mass_reference_true_settled: readings:bowtie_classical_twist__m2.5_mass_reference_true_settled
    m2.5_mass_reference_true_second_cycle: readings:bowtie_classical_twist__m2.5_mass_reference_true_second_cycle
    m2.5_mass_reference_true_last_cycle: readings:bowtie_classical_twist__m2.5_mass_reference_true_last_cycle
    m2.5_mass_reference_measured_settled: readings:bowtie_classical_twist__m2.5_mass_reference_measured_settled
    m2.5_mass_reference_measured_second_cycle: readings:bowtie_classical_twist__m2.5_mass_reference_measured_second_cycle
    m2.5_mass_reference_measured_last_cycle: readings:bowtie_classical_twist__m2.5_mass_reference_measured_last_cycle
    m1_printed_origin_true_on_trajectory: readings:bowtie_classical_twist__m1_printed_origin_true_on_trajectory
    m1_printed_reference_true_on_trajectory: readings:bowtie_classical_twist__m1_printed_reference_true_on_trajectory
    m1_printed_reference_measured_on_trajectory: readings:bowtie_classical_twist__m1_printed_reference_measured_on_trajectory
    m1_mass_origin_true_on_trajectory: readings:bowtie_classical_twist__m1_mass_origin_true_on_trajectory
    m1_mass_origin_measured_on_trajectory: readings:bowtie_classical_twist__m1_mass_origin_measured_on_trajectory
    m1_mass_reference_true_on_trajectory: readings:bowtie_classical_twist__m1_mass_reference_true_on_trajectory
    m1_mass_reference_measured_on_trajectory: readings:bowtie_classical_twist__m1_mass_reference_measured_on_trajectory
    m2.5_printed_origin_true_on_trajectory: readings:bowtie_classical_twist__m2.5_printed_origin_true_on_trajectory
    m2.5_printed_origin_measured_on_trajectory: readings:bowtie_classical_twist__m2.5_printed_origin_measured_on_trajectory
    m2.5_printed_reference_true_on_trajectory: readings:bowtie_classical_twist__m2.5_printed_reference_true_on_trajectory
    m2.5_printed_reference_measured_on_trajectory: readings:bowtie_classical_twist__m2.5_printed_reference_measured_on_trajectory
    m2.5_mass_origin_true_on_trajectory: readings:bowtie_classical_twist__m2.5_mass_origin_true_on_trajectory
    m2.5_mass_origin_measured_on_trajectory: readings:bowtie_classical_twist__m2.5_mass_origin_measured_on_trajectory
    m2.5_mass_reference_true_on_trajectory: readings:bowtie_classical_twist__m2.5_mass_reference_true_on_trajectory
    m2.5_mass_reference_measured_on_trajectory: readings:bowtie_classical_twist__m2.5_mass_reference_measured_on_trajectory
  readings:
    measured:
      metric: "bowtie:classical_twist_max_measured_on_trajectory"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."
      known_failure:
        cause: undecided
        settle: "Which error signal and which cycle the author plotted (the data of Figs 3.4 and 3.6 or the author's script): at m = 1 kg the measured errors of Eq. 3.10-3.11 give none of the eight maxima within its band, the true errors two (the bowtie classical pair)."
        reason: "Closed form (steady state of the sinusoids of Eq. 3.19 plus the noise n of the measured signal, plus the decaying transient; no simulation, no window code of mamp): on the trajectory from cycle 2 (12.57 s), maximum 0.477 m/s (0.27-0.54 m/s): the twist noise of Eq. 3.19 passes straight into the measured twist error of the slow classical loop, far above the paper's 0.18 m/s that the true errors reproduce in the settled window (0.177 m/s)."
        evidence: tests/test_omni_registry.py::test_the_on_trajectory_maxima_are_the_closed_form_with_or_without_the_noise
        expected: {min: 0.26, max: 0.54}

- id: omni.bowtie_hinf_eq_3_20_pose
  study: omni
  where: Sec. 3.1.3, Fig. 3.6b
  statement: "Simulation, bowtie reference, H-infinity (Eq. 3.20): the maximum pose error norm over one complete cycle after the initial transient is 0.1 m."
  paper: 0.1
  unit: m
  kind: quantitative
  metric: bowtie:hinf_eq_3_20_pose_max
  band: {abs: 0.05}
  band_reason: "The paper prints one decimal and states no uncertainty: half a unit of the last digit (0.05). The simulation is exact for inputs linear between 5-ms samples, so the band is the rounding only."
  note: "Primary reading (errata, fixed before any run): m = 1 kg, printed feedforward, start at rest at the origin, true-state errors, the maximum over the first whole reference cycle after the per-cycle maxima of both error norms stop decreasing by more than 5 % (settled window, mamp.omni.windows). The alternatives are the other readings of the grid (readings table; 64 readings since issue 26 added the on-trajectory window, those without a window left out); they are shown, never used to pass. The measured-error reading of Eq. 3.10-3.11 is judged in the reading row measured."
  known_failure:
    cause: undecided
    settle: "The robot's mass and start (not given) or the author's data: at m = 1 kg the true errors give 0.17 m and the measured errors of Eq. 3.10-3.11 (reading row measured) 0.264 m; the nearest reading of the grid, 0.123 m (m = 2.5 kg, printed feedforward, start on the reference, true errors, last cycle), is inside the band, chosen by no rule."
    reason: "With M = I and the printed feedforward the error obeys E' = (A - B_p G) E + B_p (-G n + d): the reference drops out, and past the transient the true error is the steady state of the sinusoids of Eq. 3.19. The Eq. 3.20 loop is fast (|T(jw)| about 1 at the noise's 2-4 rad/s), so the true state follows the measurement noise and the true errors are the noise's size on either reference: closed form (phasors plus the decaying transient, no simulation) 0.171-0.177 m in the settled window (from 12.57 s). The paper's value is below that floor; the measured-error readings come nearer (alternatives), so the paper probably plotted measured errors, while the primary reading, fixed beforehand, uses the true state (Eq. 3.6)."
    evidence: tests/test_omni_registry.py::test_the_runs_maxima_are_the_closed_form_steady_state_plus_a_bounded_transient
    expected: {min: 0.17, max: 0.178}
  alternatives:
    m1_printed_origin_true_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_printed_origin_true_second_cycle
    m1_printed_origin_true_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_printed_origin_true_last_cycle
    m1_printed_origin_measured_settled: readings:bowtie_hinf_eq_3_20_pose__m1_printed_origin_measured_settled
    m1_printed_origin_measured_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_printed_origin_measured_second_cycle
    m1_printed_origin_measured_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_printed_origin_measured_last_cycle
    m1_printed_reference_true_settled: readings:bowtie_hinf_eq_3_20_pose__m1_printed_reference_true_settled
    m1_printed_reference_true_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_printed_reference_true_second_cycle
    m1_printed_reference_true_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_printed_reference_true_last_cycle
    m1_printed_reference_measured_settled: readings:bowtie_hinf_eq_3_20_pose__m1_printed_reference_measured_settled
    m1_printed_reference_measured_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_printed_reference_measured_second_cycle
    m1_printed_reference_measured_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_printed_reference_measured_last_cycle
    m1_mass_origin_true_settled: readings:bowtie_hinf_eq_3_20_pose__m1_mass_origin_true_settled
    m1_mass_origin_true_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_mass_origin_true_second_cycle
    m1_mass_origin_true_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_mass_origin_true_last_cycle
    m1_mass_origin_measured_settled: readings:bowtie_hinf_eq_3_20_pose__m1_mass_origin_measured_settled
    m1_mass_origin_measured_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_mass_origin_measured_second_cycle
    m1_mass_origin_measured_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_mass_origin_measured_last_cycle
    m1_mass_reference_true_settled: readings:bowtie_hinf_eq_3_20_pose__m1_mass_reference_true_settled
    m1_mass_reference_true_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_mass_reference_true_second_cycle
    m1_mass_reference_true_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_mass_reference_true_last_cycle
    m1_mass_reference_measured_settled: readings:bowtie_hinf_eq_3_20_pose__m1_mass_reference_measured_settled
    m1_mass_reference_measured_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_mass_reference_measured_second_cycle
    m1_mass_reference_measured_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m1_mass_reference_measured_last_cycle
    m2.5_printed_origin_true_settled: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_origin_true_settled
    m2.5_printed_origin_true_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_origin_true_second_cycle
    m2.5_printed_origin_true_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_origin_true_last_cycle
    m2.5_printed_origin_measured_settled: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_origin_measured_settled
    m2.5_printed_origin_measured_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_origin_measured_second_cycle
    m2.5_printed_origin_measured_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_origin_measured_last_cycle
    m2.5_printed_reference_true_settled: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_reference_true_settled
    m2.5_printed_reference_true_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_reference_true_second_cycle
    m2.5_printed_reference_true_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_reference_true_last_cycle
    m2.5_printed_reference_measured_settled: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_reference_measured_settled
    m2.5_printed_reference_measured_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_reference_measured_second_cycle
    m2.5_printed_reference_measured_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_reference_measured_last_cycle
    m2.5_mass_origin_true_settled: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_origin_true_settled
    m2.5_mass_origin_true_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_origin_true_second_cycle
    m2.5_mass_origin_true_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_origin_true_last_cycle
    m2.5_mass_origin_measured_settled: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_origin_measured_settled
    m2.5_mass_origin_measured_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_origin_measured_second_cycle
    m2.5_mass_origin_measured_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_origin_measured_last_cycle
    m2.5_mass_reference_true_settled: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_reference_true_settled
    m2.5_mass_reference_true_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_reference_true_second_cycle
    m2.5_mass_reference_true_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_reference_true_last_cycle
    m2.5_mass_reference_measured_settled: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_reference_measured_settled
    m2.5_mass_reference_measured_second_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_reference_measured_second_cycle
    m2.5_mass_reference_measured_last_cycle: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_reference_measured_last_cycle
    m1_printed_origin_true_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m1_printed_origin_true_on_trajectory
    m1_printed_reference_true_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m1_printed_reference_true_on_trajectory
    m1_printed_reference_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m1_printed_reference_measured_on_trajectory
    m1_mass_origin_true_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m1_mass_origin_true_on_trajectory
    m1_mass_origin_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m1_mass_origin_measured_on_trajectory
    m1_mass_reference_true_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m1_mass_reference_true_on_trajectory
    m1_mass_reference_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m1_mass_reference_measured_on_trajectory
    m2.5_printed_origin_true_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_origin_true_on_trajectory
    m2.5_printed_origin_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_origin_measured_on_trajectory
    m2.5_printed_reference_true_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_reference_true_on_trajectory
    m2.5_printed_reference_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m2.5_printed_reference_measured_on_trajectory
    m2.5_mass_origin_true_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_origin_true_on_trajectory
    m2.5_mass_origin_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_origin_measured_on_trajectory
    m2.5_mass_reference_true_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_reference_true_on_trajectory
    m2.5_mass_reference_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_pose__m2.5_mass_reference_measured_on_trajectory
  readings:
    measured:
      metric: "bowtie:hinf_eq_3_20_pose_max_measured_on_trajectory"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."
      known_failure:
        cause: undecided
        settle: "The robot's mass and start (not given) or the author's data: at m = 1 kg the true errors give 0.17 m and the measured 0.26 m; the nearest reading of the grid, 0.123 m (m = 2.5 kg, printed feedforward, start on the reference, true errors, last cycle), is inside the band."
        reason: "Closed form (steady state of the sinusoids of Eq. 3.19 plus the noise n of the measured signal, plus the decaying transient; no simulation, no window code of mamp): on the trajectory from cycle 1 (6.28 s), maximum 0.264 m (0.21-0.31 m): as on the circle, the true pose follows the noise and the measured error adds it again."
        evidence: tests/test_omni_registry.py::test_the_on_trajectory_maxima_are_the_closed_form_with_or_without_the_noise
        expected: {min: 0.2, max: 0.31}

- id: omni.bowtie_hinf_eq_3_20_twist
  study: omni
  where: Sec. 3.1.3, Fig. 3.6b
  statement: "Simulation, bowtie reference, H-infinity (Eq. 3.20): the maximum twist error norm over one complete cycle after the initial transient is 0.22 m/s."
  paper: 0.22
  unit: m/s
  kind: quantitative
  metric: bowtie:hinf_eq_3_20_twist_max
  band: {abs: 0.005}
  band_reason: "The paper prints two decimals and states no uncertainty: half a unit of the last digit (0.005). The simulation is exact for inputs linear between 5-ms samples, so the band is the rounding only."
  note: "Primary reading (errata, fixed before any run): m = 1 kg, printed feedforward, start at rest at the origin, true-state errors, the maximum over the first whole reference cycle after the per-cycle maxima of both error norms stop decreasing by more than 5 % (settled window, mamp.omni.windows). The alternatives are the other readings of the grid (readings table; 64 readings since issue 26 added the on-trajectory window, those without a window left out); they are shown, never used to pass. The measured-error reading of Eq. 3.10-3.11 is judged in the reading row measured."
  known_failure:
    cause: undecided
    settle: "The robot's mass and the feedforward (not given for this purpose) or the author's script: with the measured errors of Eq. 3.10-3.11 (reading row measured) 0.116 m/s at m = 1 kg, 0.204 m/s at m = 2.5 kg with the mass feedforward; the true errors give 0.32-0.39 m/s in every reading; no reading of the 64 of the grid is inside the band (nearest 0.210 m/s, m = 2.5 kg, mass feedforward, start on the reference, measured errors, last cycle)."
    reason: "With M = I and the printed feedforward the error obeys E' = (A - B_p G) E + B_p (-G n + d): the reference drops out, and past the transient the true error is the steady state of the sinusoids of Eq. 3.19. The Eq. 3.20 loop is fast (|T(jw)| about 1 at the noise's 2-4 rad/s), so the true state follows the measurement noise and the true errors are the noise's size on either reference: closed form (phasors plus the decaying transient, no simulation) 0.389-0.392 m/s in the settled window (from 12.57 s). The paper's value is below that floor; the measured-error readings come nearer (alternatives), so the paper probably plotted measured errors, while the primary reading, fixed beforehand, uses the true state (Eq. 3.6)."
    evidence: tests/test_omni_registry.py::test_the_runs_maxima_are_the_closed_form_steady_state_plus_a_bounded_transient
    expected: {min: 0.388, max: 0.392}
  alternatives:
    m1_printed_origin_true_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_printed_origin_true_second_cycle
    m1_printed_origin_true_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_printed_origin_true_last_cycle
    m1_printed_origin_measured_settled: readings:bowtie_hinf_eq_3_20_twist__m1_printed_origin_measured_settled
    m1_printed_origin_measured_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_printed_origin_measured_second_cycle
    m1_printed_origin_measured_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_printed_origin_measured_last_cycle
    m1_printed_reference_true_settled: readings:bowtie_hinf_eq_3_20_twist__m1_printed_reference_true_settled
    m1_printed_reference_true_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_printed_reference_true_second_cycle
    m1_printed_reference_true_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_printed_reference_true_last_cycle
    m1_printed_reference_measured_settled: readings:bowtie_hinf_eq_3_20_twist__m1_printed_reference_measured_settled
    m1_printed_reference_measured_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_printed_reference_measured_second_cycle
    m1_printed_reference_measured_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_printed_reference_measured_last_cycle
    m1_mass_origin_true_settled: readings:bowtie_hinf_eq_3_20_twist__m1_mass_origin_true_settled
    m1_mass_origin_true_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_mass_origin_true_second_cycle
    m1_mass_origin_true_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_mass_origin_true_last_cycle
    m1_mass_origin_measured_settled: readings:bowtie_hinf_eq_3_20_twist__m1_mass_origin_measured_settled
    m1_mass_origin_measured_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_mass_origin_measured_second_cycle
    m1_mass_origin_measured_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_mass_origin_measured_last_cycle
    m1_mass_reference_true_settled: readings:bowtie_hinf_eq_3_20_twist__m1_mass_reference_true_settled
    m1_mass_reference_true_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_mass_reference_true_second_cycle
    m1_mass_reference_true_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_mass_reference_true_last_cycle
    m1_mass_reference_measured_settled: readings:bowtie_hinf_eq_3_20_twist__m1_mass_reference_measured_settled
    m1_mass_reference_measured_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_mass_reference_measured_second_cycle
    m1_mass_reference_measured_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m1_mass_reference_measured_last_cycle
    m2.5_printed_origin_true_settled: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_origin_true_settled
    m2.5_printed_origin_true_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_origin_true_second_cycle
    m2.5_printed_origin_true_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_origin_true_last_cycle
    m2.5_printed_origin_measured_settled: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_origin_measured_settled
    m2.5_printed_origin_measured_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_origin_measured_second_cycle
    m2.5_printed_origin_measured_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_origin_measured_last_cycle
    m2.5_printed_reference_true_settled: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_reference_true_settled
    m2.5_printed_reference_true_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_reference_true_second_cycle
    m2.5_printed_reference_true_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_reference_true_last_cycle
    m2.5_printed_reference_measured_settled: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_reference_measured_settled
    m2.5_printed_reference_measured_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_reference_measured_second_cycle
    m2.5_printed_reference_measured_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_reference_measured_last_cycle
    m2.5_mass_origin_true_settled: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_origin_true_settled
    m2.5_mass_origin_true_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_origin_true_second_cycle
    m2.5_mass_origin_true_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_origin_true_last_cycle
    m2.5_mass_origin_measured_settled: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_origin_measured_settled
    m2.5_mass_origin_measured_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_origin_measured_second_cycle
    m2.5_mass_origin_measured_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_origin_measured_last_cycle
    m2.5_mass_reference_true_settled: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_reference_true_settled
    m2.5_mass_reference_true_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_reference_true_second_cycle
    m2.5_mass_reference_true_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_reference_true_last_cycle
    m2.5_mass_reference_measured_settled: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_reference_measured_settled
    m2.5_mass_reference_measured_second_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_reference_measured_second_cycle
    m2.5_mass_reference_measured_last_cycle: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_reference_measured_last_cycle
    m1_printed_origin_true_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m1_printed_origin_true_on_trajectory
    m1_printed_reference_true_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m1_printed_reference_true_on_trajectory
    m1_printed_reference_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m1_printed_reference_measured_on_trajectory
    m1_mass_origin_true_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m1_mass_origin_true_on_trajectory
    m1_mass_origin_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m1_mass_origin_measured_on_trajectory
    m1_mass_reference_true_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m1_mass_reference_true_on_trajectory
    m1_mass_reference_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m1_mass_reference_measured_on_trajectory
    m2.5_printed_origin_true_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_origin_true_on_trajectory
    m2.5_printed_origin_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_origin_measured_on_trajectory
    m2.5_printed_reference_true_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_reference_true_on_trajectory
    m2.5_printed_reference_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m2.5_printed_reference_measured_on_trajectory
    m2.5_mass_origin_true_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_origin_true_on_trajectory
    m2.5_mass_origin_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_origin_measured_on_trajectory
    m2.5_mass_reference_true_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_reference_true_on_trajectory
    m2.5_mass_reference_measured_on_trajectory: readings:bowtie_hinf_eq_3_20_twist__m2.5_mass_reference_measured_on_trajectory
  readings:
    measured:
      metric: "bowtie:hinf_eq_3_20_twist_max_measured_on_trajectory"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."
      known_failure:
        cause: undecided
        settle: "The robot's mass and the feedforward (not given for this purpose): the measured on-trajectory maximum is 0.116 m/s at m = 1 kg and 0.204 m/s at m = 2.5 kg with the mass feedforward (alternatives); no reading of the grid is inside the band (nearest 0.210 m/s)."
        reason: "Closed form (steady state of the sinusoids of Eq. 3.19 plus the noise n of the measured signal, plus the decaying transient; no simulation, no window code of mamp): on the trajectory from cycle 1 (6.28 s), maximum 0.116 m/s (0.10-0.14 m/s): at m = 1 kg the true twist follows the twist noise, so the measured twist error is small, below the paper's 0.22 m/s."
        evidence: tests/test_omni_registry.py::test_the_on_trajectory_maxima_are_the_closed_form_with_or_without_the_noise
        expected: {min: 0.1, max: 0.14}

- id: omni.hinf_lowers_max_pose_error
  study: omni
  where: Sec. 3.1.3, Figs 3.4 and 3.6
  statement: With the gain of Eq. 3.20 the H-infinity controller lowers the maximum pose error below the classical controller's on both references.
  paper: lower on both
  unit: m (worst of classical - H-infinity over the two references)
  kind: qualitative
  metric: readings:hinf_pose_advantage_primary
  band: {min: 1.0e-9}
  band_reason: The paper's central simulation claim; any positive advantage on both references holds it.
  note: "Primary reading, min over the two references of (classical - H-infinity) maximum pose error. Until issue 16 this claim required every reading of the grid; with the settled window two readings (m = 2.5 kg, mass feedforward, start at the origin, true or measured errors) have no window for the classical circle run (its transient still drops by more than 5 % per cycle at 50 s), so the every-reading form is undefined; the other readings with a window are the alternatives (shown, never used to pass)."
  alternatives:
    m1_printed_origin_true_second_cycle: readings:hinf_pose_advantage__m1_printed_origin_true_second_cycle
    m1_printed_origin_true_last_cycle: readings:hinf_pose_advantage__m1_printed_origin_true_last_cycle
    m1_printed_origin_measured_settled: readings:hinf_pose_advantage__m1_printed_origin_measured_settled
    m1_printed_origin_measured_second_cycle: readings:hinf_pose_advantage__m1_printed_origin_measured_second_cycle
    m1_printed_origin_measured_last_cycle: readings:hinf_pose_advantage__m1_printed_origin_measured_last_cycle
    m1_printed_reference_true_settled: readings:hinf_pose_advantage__m1_printed_reference_true_settled
    m1_printed_reference_true_second_cycle: readings:hinf_pose_advantage__m1_printed_reference_true_second_cycle
    m1_printed_reference_true_last_cycle: readings:hinf_pose_advantage__m1_printed_reference_true_last_cycle
    m1_printed_reference_measured_settled: readings:hinf_pose_advantage__m1_printed_reference_measured_settled
    m1_printed_reference_measured_second_cycle: readings:hinf_pose_advantage__m1_printed_reference_measured_second_cycle
    m1_printed_reference_measured_last_cycle: readings:hinf_pose_advantage__m1_printed_reference_measured_last_cycle
    m1_mass_origin_true_settled: readings:hinf_pose_advantage__m1_mass_origin_true_settled
    m1_mass_origin_true_second_cycle: readings:hinf_pose_advantage__m1_mass_origin_true_second_cycle
    m1_mass_origin_true_last_cycle: readings:hinf_pose_advantage__m1_mass_origin_true_last_cycle
    m1_mass_origin_measured_settled: readings:hinf_pose_advantage__m1_mass_origin_measured_settled
    m1_mass_origin_measured_second_cycle: readings:hinf_pose_advantage__m1_mass_origin_measured_second_cycle
    m1_mass_origin_measured_last_cycle: readings:hinf_pose_advantage__m1_mass_origin_measured_last_cycle
    m1_mass_reference_true_settled: readings:hinf_pose_advantage__m1_mass_reference_true_settled
    m1_mass_reference_true_second_cycle: readings:hinf_pose_advantage__m1_mass_reference_true_second_cycle
    m1_mass_reference_true_last_cycle: readings:hinf_pose_advantage__m1_mass_reference_true_last_cycle
    m1_mass_reference_measured_settled: readings:hinf_pose_advantage__m1_mass_reference_measured_settled
    m1_mass_reference_measured_second_cycle: readings:hinf_pose_advantage__m1_mass_reference_measured_second_cycle
    m1_mass_reference_measured_last_cycle: readings:hinf_pose_advantage__m1_mass_reference_measured_last_cycle
    m2.5_printed_origin_true_settled: readings:hinf_pose_advantage__m2.5_printed_origin_true_settled
    m2.5_printed_origin_true_second_cycle: readings:hinf_pose_advantage__m2.5_printed_origin_true_second_cycle
    m2.5_printed_origin_true_last_cycle: readings:hinf_pose_advantage__m2.5_printed_origin_true_last_cycle
    m2.5_printed_origin_measured_settled: readings:hinf_pose_advantage__m2.5_printed_origin_measured_settled
    m2.5_printed_origin_measured_second_cycle: readings:hinf_pose_advantage__m2.5_printed_origin_measured_second_cycle
    m2.5_printed_origin_measured_last_cycle: readings:hinf_pose_advantage__m2.5_printed_origin_measured_last_cycle
    m2.5_printed_reference_true_settled: readings:hinf_pose_advantage__m2.5_printed_reference_true_settled
    m2.5_printed_reference_true_second_cycle: readings:hinf_pose_advantage__m2.5_printed_reference_true_second_cycle
    m2.5_printed_reference_true_last_cycle: readings:hinf_pose_advantage__m2.5_printed_reference_true_last_cycle
    m2.5_printed_reference_measured_settled: readings:hinf_pose_advantage__m2.5_printed_reference_measured_settled
    m2.5_printed_reference_measured_second_cycle: readings:hinf_pose_advantage__m2.5_printed_reference_measured_second_cycle
    m2.5_printed_reference_measured_last_cycle: readings:hinf_pose_advantage__m2.5_printed_reference_measured_last_cycle
    m2.5_mass_origin_true_second_cycle: readings:hinf_pose_advantage__m2.5_mass_origin_true_second_cycle
    m2.5_mass_origin_true_last_cycle: readings:hinf_pose_advantage__m2.5_mass_origin_true_last_cycle
    m2.5_mass_origin_measured_second_cycle: readings:hinf_pose_advantage__m2.5_mass_origin_measured_second_cycle
    m2.5_mass_origin_measured_last_cycle: readings:hinf_pose_advantage__m2.5_mass_origin_measured_last_cycle
    m2.5_mass_reference_true_settled: readings:hinf_pose_advantage__m2.5_mass_reference_true_settled
    m2.5_mass_reference_true_second_cycle: readings:hinf_pose_advantage__m2.5_mass_reference_true_second_cycle
    m2.5_mass_reference_true_last_cycle: readings:hinf_pose_advantage__m2.5_mass_reference_true_last_cycle
    m2.5_mass_reference_measured_settled: readings:hinf_pose_advantage__m2.5_mass_reference_measured_settled
    m2.5_mass_reference_measured_second_cycle: readings:hinf_pose_advantage__m2.5_mass_reference_measured_second_cycle
    m2.5_mass_reference_measured_last_cycle: readings:hinf_pose_advantage__m2.5_mass_reference_measured_last_cycle
    m1_printed_origin_true_on_trajectory: readings:hinf_pose_advantage__m1_printed_origin_true_on_trajectory
    m1_printed_reference_true_on_trajectory: readings:hinf_pose_advantage__m1_printed_reference_true_on_trajectory
    m1_printed_reference_measured_on_trajectory: readings:hinf_pose_advantage__m1_printed_reference_measured_on_trajectory
    m1_mass_origin_true_on_trajectory: readings:hinf_pose_advantage__m1_mass_origin_true_on_trajectory
    m1_mass_origin_measured_on_trajectory: readings:hinf_pose_advantage__m1_mass_origin_measured_on_trajectory
    m1_mass_reference_true_on_trajectory: readings:hinf_pose_advantage__m1_mass_reference_true_on_trajectory
    m1_mass_reference_measured_on_trajectory: readings:hinf_pose_advantage__m1_mass_reference_measured_on_trajectory
    m2.5_printed_reference_true_on_trajectory: readings:hinf_pose_advantage__m2.5_printed_reference_true_on_trajectory
    m2.5_printed_reference_measured_on_trajectory: readings:hinf_pose_advantage__m2.5_printed_reference_measured_on_trajectory
    m2.5_mass_reference_true_on_trajectory: readings:hinf_pose_advantage__m2.5_mass_reference_true_on_trajectory
    m2.5_mass_reference_measured_on_trajectory: readings:hinf_pose_advantage__m2.5_mass_reference_measured_on_trajectory
  readings:
    measured:
      metric: "readings:hinf_pose_advantage__m1_printed_origin_measured_on_trajectory"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."

- id: omni.circle_hinf_lowers_twist
  study: omni
  where: Sec. 3.1.3, Fig. 3.4
  statement: "On the circle the H-infinity controller (Eq. 3.20) reduces the maximum twist error of the classical controller."
  paper: "reduces (0.27 -> 0.2 m/s)"
  unit: m/s (classical - H-infinity)
  kind: qualitative
  metric: "{circle:classical_twist_max} - {circle:hinf_eq_3_20_twist_max}"
  band: {min: 1.0e-9}
  band_reason: "The direction the text states (\"reduces\"); checked in the primary reading; any positive difference holds it."
  note: "The numbers themselves are the claims omni.circle_classical_twist and omni.circle_hinf_eq_3_20_twist."
  known_failure:
    cause: reproduction
    choice: reading
    reason: "The Eq. 3.20 loop passes the twist and pose noise of Eq. 3.19 to the true twist (|T(jw)| about 1 at 2-4 rad/s), the slow classical loop filters it: closed form (phasors plus the decaying transient, no simulation) 0.12-0.16 m/s classical against 0.391-0.392 m/s H-infinity in their settled windows, a difference of -0.27 to -0.23 m/s. The paper's reduction would need measured-state errors (alternatives of the two maxima claims). With the measured errors of Eq. 3.10-3.11, the reading the rule picks, the reduction holds (reading row measured: 0.450 -> 0.115 m/s on the circle's on-trajectory cycle; 0.415 -> 0.121 m/s in the settled windows)."
    evidence: tests/test_omni_registry.py::test_the_runs_maxima_are_the_closed_form_steady_state_plus_a_bounded_transient
    expected: {min: -0.28, max: -0.22}
  readings:
    measured:
      metric: "{circle:classical_twist_max_measured_on_trajectory} - {circle:hinf_eq_3_20_twist_max_measured_on_trajectory}"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."

- id: omni.bowtie_hinf_raises_twist
  study: omni
  where: Sec. 3.1.3, Fig. 3.6
  statement: "On the bowtie the H-infinity controller (Eq. 3.20) slightly raises the maximum twist error of the classical controller."
  paper: "slightly raises (0.18 -> 0.22 m/s)"
  unit: m/s (H-infinity - classical)
  kind: qualitative
  metric: "{bowtie:hinf_eq_3_20_twist_max} - {bowtie:classical_twist_max}"
  band: {min: 1.0e-9}
  band_reason: "The direction the text states (\"slightly raises\"); checked in the primary reading; any positive difference holds it."
  note: "The numbers themselves are the claims omni.bowtie_classical_twist and omni.bowtie_hinf_eq_3_20_twist."
  readings:
    measured:
      metric: "{bowtie:hinf_eq_3_20_twist_max_measured_on_trajectory} - {bowtie:classical_twist_max_measured_on_trajectory}"
      note: "Eq. 3.10-3.11 read by the rule (a definition and its equation outweigh a descriptive remark): e and e' from the MEASURED pose and twist X + n (Eq. 3.6 y_2, noise of Eq. 3.19); m = 1 kg, printed feedforward, start at rest at the origin as in the primary reading; on-trajectory window: the first whole cycle after the noise-free approach exp(A_cl t) E(0) stays under the 0.180-m pose-noise bound of Eq. 3.19 (mamp.omni.windows, config windows, errata), stated before its runs."
      known_failure:
        cause: undecided
        settle: "Which error signal and which cycle the author plotted (the data of Figs 3.4 and 3.6 or the author's script): at m = 1 kg the measured errors of Eq. 3.10-3.11 give none of the eight maxima within its band, the true errors two (the bowtie classical pair)."
        reason: "Closed form (steady state of the sinusoids of Eq. 3.19 plus the noise n of the measured signal, plus the decaying transient; no simulation, no window code of mamp): 0.116 m/s for Eq. 3.20 (0.10-0.14) against 0.477 m/s classical (0.27-0.54) on the bowtie's on-trajectory cycles, a difference of -0.36 m/s (-0.44 to -0.13): the measured twist error of the slow classical loop carries the twist noise, that of the fast Eq. 3.20 loop does not."
        evidence: tests/test_omni_registry.py::test_the_on_trajectory_maxima_are_the_closed_form_with_or_without_the_noise
        expected: {min: -0.44, max: -0.13}

- id: omni.eq_3_20_k_xx
  study: omni
  where: Sec. 3.1.3, Eq. 3.20
  statement: "Solving the LMI of Eq. 3.16 gives the H-infinity-optimal gain of Eq. 3.20; its entry row 1, column 1 (x pose gain) is 5.01."
  paper: 5.01
  unit: N/m
  kind: quantitative
  metric: lmi:literal_min_k_xx
  band: {abs: 0.005}
  band_reason: "Eq. 3.20 prints two decimals: half a unit of the last digit (0.005); no uncertainty is stated."
  note: "Primary LMI reading: Eq. 3.16 as the text states it, min gamma subject to the bounded real lemma with the realization of Eq. 3.7-3.8 (m = 1 kg, d = 0.1 m chosen; errata). K_Hinf = -K with u = K X. The alternatives are the other formulations of the LMI table; shown, never used to pass."
  known_failure:
    cause: dissertation
    route: closed_form
    reason: "Eq. 3.16 taken as stated (min gamma, channels of Eq. 3.7-3.8) has no minimizer: ||T|| >= 1 for every gain (D11 passes r to e) and gamma -> 1 needs unbounded gains. At s = 0, ||T|| >= a/2 + sqrt(1 + a^2/4) with a = 1/sigma_min(K_p), so sigma_min(K_p) >= gamma/(gamma^2 - 1); at w0 = sqrt(k_p/m_i) the entry u_i <- d_i of T has modulus sqrt(1 + k_p m_i/k_d^2), so k_d >= sqrt(k_p m_i/(gamma^2 - 1)). With gamma <= 1.001 (omni.literal_lmi_gamma_is_one) the x pose gain is at least 500; the solver stops where its margins (1e-7) let it. No other formulation of the LMI table gives Eq. 3.20 either (alternatives); Eq. 3.20 itself has ||T|| = 1.105 in these channels."
    evidence: tests/test_omni_registry.py::test_the_literal_min_gamma_problem_has_no_minimizer
    expected: {min: 500}
  alternatives:
    literal_backed_off: lmi:literal_backed_k_xx
    weighted_min_gamma: lmi:weighted_min_k_xx
    weighted_backed_off: lmi:weighted_backed_k_xx
  readings:
    author_eta:
      metric: lmi:author_eta_k_xx
      note: "The author's own code (issue 27): Hinf_holonomic_robot_trajTrack.m solves min gamma of the same bounded real lemma with Y >= eta I, eta = 0.1, a floor the text does not state, which gives the problem a minimizer; the script's plant is the planar part of Eq. 3.7-3.8 with m0 = 1 kg (our primary mass). Its x pose gain is its closed-loop value, not Eq. 3.20's."
      known_failure:
        cause: dissertation
        route: author_code
        reason: "With the script's floor Y >= 0.1 I the min-gamma problem has a minimizer at gamma = 1.146, whose x pose gain is about 4.19 (the pose/twist ratio is sqrt(1 + 2 m) = sqrt(3) at m = 1 kg, where Eq. 3.20's 12.33 / 5.01 = 2.46 would need m = 2.53 kg); a smaller floor raises both gains (about 1/eta), so no stated number of the script or the text gives Eq. 3.20."
        evidence: tests/test_omni_registry.py::test_the_authors_lmi_script_gives_a_finite_gain_that_is_not_eq_3_20
        expected: {min: 4.0, max: 4.4}

- id: omni.eq_3_20_k_yy
  study: omni
  where: Sec. 3.1.3, Eq. 3.20
  statement: "Solving the LMI of Eq. 3.16 gives the H-infinity-optimal gain of Eq. 3.20; its entry row 2, column 2 (y pose gain) is 5.01."
  paper: 5.01
  unit: N/m
  kind: quantitative
  metric: lmi:literal_min_k_yy
  band: {abs: 0.005}
  band_reason: "Eq. 3.20 prints two decimals: half a unit of the last digit (0.005); no uncertainty is stated."
  note: "Primary LMI reading: Eq. 3.16 as the text states it, min gamma subject to the bounded real lemma with the realization of Eq. 3.7-3.8 (m = 1 kg, d = 0.1 m chosen; errata). K_Hinf = -K with u = K X. The alternatives are the other formulations of the LMI table; shown, never used to pass."
  known_failure:
    cause: dissertation
    route: closed_form
    reason: "Eq. 3.16 taken as stated (min gamma, channels of Eq. 3.7-3.8) has no minimizer: ||T|| >= 1 for every gain (D11 passes r to e) and gamma -> 1 needs unbounded gains. At s = 0, ||T|| >= a/2 + sqrt(1 + a^2/4) with a = 1/sigma_min(K_p), so sigma_min(K_p) >= gamma/(gamma^2 - 1); at w0 = sqrt(k_p/m_i) the entry u_i <- d_i of T has modulus sqrt(1 + k_p m_i/k_d^2), so k_d >= sqrt(k_p m_i/(gamma^2 - 1)). With gamma <= 1.001 (omni.literal_lmi_gamma_is_one) the y pose gain is at least 500; the solver stops where its margins (1e-7) let it. No other formulation of the LMI table gives Eq. 3.20 either (alternatives); Eq. 3.20 itself has ||T|| = 1.105 in these channels."
    evidence: tests/test_omni_registry.py::test_the_literal_min_gamma_problem_has_no_minimizer
    expected: {min: 500}
  alternatives:
    literal_backed_off: lmi:literal_backed_k_yy
    weighted_min_gamma: lmi:weighted_min_k_yy
    weighted_backed_off: lmi:weighted_backed_k_yy
  readings:
    author_eta:
      metric: lmi:author_eta_k_yy
      note: "The author's own code (issue 27): Hinf_holonomic_robot_trajTrack.m solves min gamma of the same bounded real lemma with Y >= eta I, eta = 0.1, a floor the text does not state, which gives the problem a minimizer; the script's plant is the planar part of Eq. 3.7-3.8 with m0 = 1 kg (our primary mass). Its y pose gain is its closed-loop value, not Eq. 3.20's."
      known_failure:
        cause: dissertation
        route: author_code
        reason: "With the script's floor Y >= 0.1 I the min-gamma problem has a minimizer at gamma = 1.146, whose y pose gain is about 4.19 (the pose/twist ratio is sqrt(1 + 2 m) = sqrt(3) at m = 1 kg, where Eq. 3.20's 12.33 / 5.01 = 2.46 would need m = 2.53 kg); a smaller floor raises both gains (about 1/eta), so no stated number of the script or the text gives Eq. 3.20."
        evidence: tests/test_omni_registry.py::test_the_authors_lmi_script_gives_a_finite_gain_that_is_not_eq_3_20
        expected: {min: 4.0, max: 4.4}

- id: omni.eq_3_20_k_xxd
  study: omni
  where: Sec. 3.1.3, Eq. 3.20
  statement: "Solving the LMI of Eq. 3.16 gives the H-infinity-optimal gain of Eq. 3.20; its entry row 1, column 4 (x twist gain) is 12.33."
  paper: 12.33
  unit: N s/m
  kind: quantitative
  metric: lmi:literal_min_k_xxd
  band: {abs: 0.005}
  band_reason: "Eq. 3.20 prints two decimals: half a unit of the last digit (0.005); no uncertainty is stated."
  note: "Primary LMI reading: Eq. 3.16 as the text states it, min gamma subject to the bounded real lemma with the realization of Eq. 3.7-3.8 (m = 1 kg, d = 0.1 m chosen; errata). K_Hinf = -K with u = K X. The alternatives are the other formulations of the LMI table; shown, never used to pass."
  known_failure:
    cause: dissertation
    route: closed_form
    reason: "Eq. 3.16 taken as stated (min gamma, channels of Eq. 3.7-3.8) has no minimizer: ||T|| >= 1 for every gain (D11 passes r to e) and gamma -> 1 needs unbounded gains. At s = 0, ||T|| >= a/2 + sqrt(1 + a^2/4) with a = 1/sigma_min(K_p), so sigma_min(K_p) >= gamma/(gamma^2 - 1); at w0 = sqrt(k_p/m_i) the entry u_i <- d_i of T has modulus sqrt(1 + k_p m_i/k_d^2), so k_d >= sqrt(k_p m_i/(gamma^2 - 1)). With gamma <= 1.001 (omni.literal_lmi_gamma_is_one) the x twist gain is at least sqrt(500 x 1 kg / 0.002) = 500; the solver stops where its margins (1e-7) let it. No other formulation of the LMI table gives Eq. 3.20 either (alternatives); Eq. 3.20 itself has ||T|| = 1.105 in these channels."
    evidence: tests/test_omni_registry.py::test_the_literal_min_gamma_problem_has_no_minimizer
    expected: {min: 500}
  alternatives:
    literal_backed_off: lmi:literal_backed_k_xxd
    weighted_min_gamma: lmi:weighted_min_k_xxd
    weighted_backed_off: lmi:weighted_backed_k_xxd
  readings:
    author_eta:
      metric: lmi:author_eta_k_xxd
      note: "The author's own code (issue 27): Hinf_holonomic_robot_trajTrack.m solves min gamma of the same bounded real lemma with Y >= eta I, eta = 0.1, a floor the text does not state, which gives the problem a minimizer; the script's plant is the planar part of Eq. 3.7-3.8 with m0 = 1 kg (our primary mass). Its x twist gain is its closed-loop value, not Eq. 3.20's."
      known_failure:
        cause: dissertation
        route: author_code
        reason: "With the script's floor Y >= 0.1 I the min-gamma problem has a minimizer at gamma = 1.146, whose x twist gain is about 7.26 (the pose/twist ratio is sqrt(1 + 2 m) = sqrt(3) at m = 1 kg, where Eq. 3.20's 12.33 / 5.01 = 2.46 would need m = 2.53 kg); a smaller floor raises both gains (about 1/eta), so no stated number of the script or the text gives Eq. 3.20."
        evidence: tests/test_omni_registry.py::test_the_authors_lmi_script_gives_a_finite_gain_that_is_not_eq_3_20
        expected: {min: 7.0, max: 7.5}

- id: omni.eq_3_20_k_yyd
  study: omni
  where: Sec. 3.1.3, Eq. 3.20
  statement: "Solving the LMI of Eq. 3.16 gives the H-infinity-optimal gain of Eq. 3.20; its entry row 2, column 5 (y twist gain) is 12.33."
  paper: 12.33
  unit: N s/m
  kind: quantitative
  metric: lmi:literal_min_k_yyd
  band: {abs: 0.005}
  band_reason: "Eq. 3.20 prints two decimals: half a unit of the last digit (0.005); no uncertainty is stated."
  note: "Primary LMI reading: Eq. 3.16 as the text states it, min gamma subject to the bounded real lemma with the realization of Eq. 3.7-3.8 (m = 1 kg, d = 0.1 m chosen; errata). K_Hinf = -K with u = K X. The alternatives are the other formulations of the LMI table; shown, never used to pass."
  known_failure:
    cause: dissertation
    route: closed_form
    reason: "Eq. 3.16 taken as stated (min gamma, channels of Eq. 3.7-3.8) has no minimizer: ||T|| >= 1 for every gain (D11 passes r to e) and gamma -> 1 needs unbounded gains. At s = 0, ||T|| >= a/2 + sqrt(1 + a^2/4) with a = 1/sigma_min(K_p), so sigma_min(K_p) >= gamma/(gamma^2 - 1); at w0 = sqrt(k_p/m_i) the entry u_i <- d_i of T has modulus sqrt(1 + k_p m_i/k_d^2), so k_d >= sqrt(k_p m_i/(gamma^2 - 1)). With gamma <= 1.001 (omni.literal_lmi_gamma_is_one) the y twist gain is at least 500; the solver stops where its margins (1e-7) let it. No other formulation of the LMI table gives Eq. 3.20 either (alternatives); Eq. 3.20 itself has ||T|| = 1.105 in these channels."
    evidence: tests/test_omni_registry.py::test_the_literal_min_gamma_problem_has_no_minimizer
    expected: {min: 500}
  alternatives:
    literal_backed_off: lmi:literal_backed_k_yyd
    weighted_min_gamma: lmi:weighted_min_k_yyd
    weighted_backed_off: lmi:weighted_backed_k_yyd
  readings:
    author_eta:
      metric: lmi:author_eta_k_yyd
      note: "The author's own code (issue 27): Hinf_holonomic_robot_trajTrack.m solves min gamma of the same bounded real lemma with Y >= eta I, eta = 0.1, a floor the text does not state, which gives the problem a minimizer; the script's plant is the planar part of Eq. 3.7-3.8 with m0 = 1 kg (our primary mass). Its y twist gain is its closed-loop value, not Eq. 3.20's."
      known_failure:
        cause: dissertation
        route: author_code
        reason: "With the script's floor Y >= 0.1 I the min-gamma problem has a minimizer at gamma = 1.146, whose y twist gain is about 7.26 (the pose/twist ratio is sqrt(1 + 2 m) = sqrt(3) at m = 1 kg, where Eq. 3.20's 12.33 / 5.01 = 2.46 would need m = 2.53 kg); a smaller floor raises both gains (about 1/eta), so no stated number of the script or the text gives Eq. 3.20."
        evidence: tests/test_omni_registry.py::test_the_authors_lmi_script_gives_a_finite_gain_that_is_not_eq_3_20
        expected: {min: 7.0, max: 7.5}

- id: omni.eq_3_20_k_pp
  study: omni
  where: Sec. 3.1.3, Eq. 3.20
  statement: "Solving the LMI of Eq. 3.16 gives the H-infinity-optimal gain of Eq. 3.20; its entry row 3, column 3 (heading pose gain) is 35.31."
  paper: 35.31
  unit: N m/rad
  kind: quantitative
  metric: lmi:literal_min_k_pp
  band: {abs: 0.005}
  band_reason: "Eq. 3.20 prints two decimals: half a unit of the last digit (0.005); no uncertainty is stated."
  note: "Primary LMI reading: Eq. 3.16 as the text states it, min gamma subject to the bounded real lemma with the realization of Eq. 3.7-3.8 (m = 1 kg, d = 0.1 m chosen; errata). K_Hinf = -K with u = K X. The alternatives are the other formulations of the LMI table; shown, never used to pass."
  known_failure:
    cause: dissertation
    route: closed_form
    reason: "Eq. 3.16 taken as stated (min gamma, channels of Eq. 3.7-3.8) has no minimizer: ||T|| >= 1 for every gain (D11 passes r to e) and gamma -> 1 needs unbounded gains. At s = 0, ||T|| >= a/2 + sqrt(1 + a^2/4) with a = 1/sigma_min(K_p), so sigma_min(K_p) >= gamma/(gamma^2 - 1); at w0 = sqrt(k_p/m_i) the entry u_i <- d_i of T has modulus sqrt(1 + k_p m_i/k_d^2), so k_d >= sqrt(k_p m_i/(gamma^2 - 1)). With gamma <= 1.001 (omni.literal_lmi_gamma_is_one) the heading pose gain is at least 500; the solver stops where its margins (1e-7) let it. No other formulation of the LMI table gives Eq. 3.20 either (alternatives); Eq. 3.20 itself has ||T|| = 1.105 in these channels."
    evidence: tests/test_omni_registry.py::test_the_literal_min_gamma_problem_has_no_minimizer
    expected: {min: 500}
  alternatives:
    literal_backed_off: lmi:literal_backed_k_pp
    weighted_min_gamma: lmi:weighted_min_k_pp
    weighted_backed_off: lmi:weighted_backed_k_pp

- id: omni.eq_3_20_k_ppd
  study: omni
  where: Sec. 3.1.3, Eq. 3.20
  statement: "Solving the LMI of Eq. 3.16 gives the H-infinity-optimal gain of Eq. 3.20; its entry row 3, column 6 (heading twist gain) is 39.54."
  paper: 39.54
  unit: N m s/rad
  kind: quantitative
  metric: lmi:literal_min_k_ppd
  band: {abs: 0.005}
  band_reason: "Eq. 3.20 prints two decimals: half a unit of the last digit (0.005); no uncertainty is stated."
  note: "Primary LMI reading: Eq. 3.16 as the text states it, min gamma subject to the bounded real lemma with the realization of Eq. 3.7-3.8 (m = 1 kg, d = 0.1 m chosen; errata). K_Hinf = -K with u = K X. The alternatives are the other formulations of the LMI table; shown, never used to pass."
  known_failure:
    cause: dissertation
    route: closed_form
    reason: "Eq. 3.16 taken as stated (min gamma, channels of Eq. 3.7-3.8) has no minimizer: ||T|| >= 1 for every gain (D11 passes r to e) and gamma -> 1 needs unbounded gains. At s = 0, ||T|| >= a/2 + sqrt(1 + a^2/4) with a = 1/sigma_min(K_p), so sigma_min(K_p) >= gamma/(gamma^2 - 1); at w0 = sqrt(k_p/m_i) the entry u_i <- d_i of T has modulus sqrt(1 + k_p m_i/k_d^2), so k_d >= sqrt(k_p m_i/(gamma^2 - 1)). With gamma <= 1.001 (omni.literal_lmi_gamma_is_one) the heading twist gain is at least sqrt(500 x 0.005 kg m^2 / 0.002) = 35 (a weak bound at gamma = 1.001; at the solver's gamma - 1 of order 1e-7 it is of order 1e5); the solver stops where its margins (1e-7) let it. No other formulation of the LMI table gives Eq. 3.20 either (alternatives); Eq. 3.20 itself has ||T|| = 1.105 in these channels."
    evidence: tests/test_omni_registry.py::test_the_literal_min_gamma_problem_has_no_minimizer
    expected: {min: 35}
  alternatives:
    literal_backed_off: lmi:literal_backed_k_ppd
    weighted_min_gamma: lmi:weighted_min_k_ppd
    weighted_backed_off: lmi:weighted_backed_k_ppd

- id: omni.eq_3_20_zero_entries
  study: omni
  where: Sec. 3.1.3, Eq. 3.20
  statement: "The H-infinity-optimal gain of Eq. 3.20 is decoupled: its 12 other entries (x-y, x-heading and y-heading couplings) are 0."
  paper: 0
  unit: largest |entry| of the 12 printed as 0, over the largest printed-nonzero entry
  kind: quantitative
  metric: lmi:literal_min_k_zero_entries_max_rel
  band: {min: 0.0, max: 4.0e-4}
  band_reason: "Eq. 3.16 taken literally has no minimizer (omni.eq_3_20_k_xx): the solver's gain is wherever its margins stop it on the way to infinity, so its absolute entries are not a number a solver can reproduce (||K|| 1.7e7 to 2.9e8 and the largest coupling 0.0014 to 0.025 across the BLAS and SIMD kernels of one machine, issue 25). What the design fixes is the ratio: an entry is 0 at the printed gain's own resolution, half a unit of its last digit relative to its largest entry, 0.005 / 12.33 = 4e-4."
  note: "Primary LMI reading as for omni.eq_3_20_k_xx. Until issue 25 this claim read the absolute entry against 0.005 and failed or passed with the BLAS kernel (0.0089 on Haswell kernels, 0.0014 on Sandybridge). The alternatives are the other formulations of the LMI table; shown, never used to pass."
  alternatives:
    literal_backed_off: lmi:literal_backed_k_zero_entries_max_rel
    weighted_min_gamma: lmi:weighted_min_k_zero_entries_max_rel
    weighted_backed_off: lmi:weighted_backed_k_zero_entries_max_rel

- id: omni.eq_3_20_stabilizes
  study: omni
  where: Eq. 3.20, Eq. 3.15
  statement: "The printed gain of Eq. 3.20 gives a Hurwitz closed loop A + B2 K."
  paper: "stabilizing"
  unit: max Re(eig) [1/s]
  kind: identity
  metric: lmi:eq_3_20_max_real_eigenvalue
  band: {max: -1.0e-6}
  band_reason: "Any positive pose and twist gains stabilize a double integrator (per channel s^2 + (k_d/m) s + k_p/m), so this holds by construction for any m and d; a sanity check of the model and the gain as configured."
  note: "Whether Eq. 3.20 is consistent with any LMI formulation: the claims omni.eq_3_20_k_* and the LMI table."

- id: omni.literal_lmi_gamma_is_one
  study: omni
  where: Eq. 3.16 with Eq. 3.7-3.8
  statement: "Taken literally (the reference passes straight to the error through D11 = [I 0 0; 0 0 0]), the bounded real lemma has the optimal gamma = 1."
  paper: "not reported"
  unit: gamma
  kind: target
  metric: lmi:literal_gamma
  band: {min: 1.0, max: 1.001}
  band_reason: "||T|| >= sigma_max(D11) = 1 for every gain, and the infimum 1 is approached as the gains grow; the LMI margin (1e-7) and floor on P (1e-7) keep the solver's gamma a hair above 1."
  note: "Not in the dissertation: a property of its LMI taken literally. The printed LMI is garbled (its right side reads D11^T); we solve the standard bounded-real-lemma LMI."

- id: omni.literal_lmi_gains_unbounded
  study: omni
  where: Eq. 3.16 with Eq. 3.7-3.8
  statement: "The literal min-gamma problem has no minimizer: a gain certified at level gamma needs sigma_min(K_p) >= gamma / (gamma^2 - 1), which grows without bound as gamma -> 1, and the solver's design obeys that bound."
  paper: "not reported"
  unit: sigma_min(K_p) (gamma^2 - 1) / gamma
  kind: target
  metric: lmi:literal_dc_bound_ratio
  band: {min: 0.99}
  band_reason: "At s = 0 the loop must cancel the disturbance (u = -d) with pose error e = -K_p^-1 d, so T(0) = [[I, [-K_p^-1; 0], 0], [0, -I, 0]] and ||T|| >= a/2 + sqrt(1 + a^2/4) with a = 1/sigma_min(K_p); a valid certificate ||T|| < gamma therefore gives a ratio >= 1 exactly. The 1 % allows for the solver's accuracy on gamma - 1 (the LMI margin 1e-7 makes the certificate strict)."
  note: "Replaces the earlier predicate ||K|| > 1e3, whose threshold was set after measuring. Eq. 3.20's own pose gain 5.01 gives ||T|| >= 1.105 in these channels by the same bound."

- id: omni.lmi_certificates_hold
  study: omni
  where: Eq. 3.15-3.16
  statement: "For every formulation solved, the closed-loop H-infinity norm computed independently (frequency sweep) does not exceed the LMI's gamma, and every design is Hurwitz."
  paper: "not reported"
  unit: predicate
  kind: target
  metric: lmi:lmi_bound_holds
  band: {equals: true}
  band_reason: "The bounded real lemma certifies ||T|| < gamma; a violation would mean a wrong LMI or an inaccurate solver answer."
  note: "Solver hygiene (Clarabel, margins, status and P > 0 checked)."

- id: omni.norm_by_two_methods
  study: omni
  where: Eq. 3.15
  statement: "The closed-loop H-infinity norms of the finite designs agree between a frequency sweep and Hamiltonian bisection."
  paper: "not reported"
  unit: max relative difference
  kind: target
  metric: lmi:sweep_vs_hamiltonian_max_rel
  band: {max: 1.0e-6}
  band_reason: "Both methods are exact up to the sweep's refinement (xatol 1e-10 in log-frequency) and the bisection tolerance (1e-9)."
  note: "The literal min-gamma design is too ill-conditioned for the Hamiltonian test and is excluded."

- id: omni.wheel_pipeline_matches
  study: omni
  where: Eq. 3.21-3.22, Sec. 3.1.4
  statement: "Passing the controller's wrench through wheel torques (Eq. 3.22) and measuring the pose by wheel odometry (Eq. 3.21) reproduces the direct simulation."
  paper: "not reported"
  unit: max abs difference of the error norms [m, m/s]
  kind: target
  metric: wheels:max_abs_difference
  band: {max: 1.0e-3}
  band_reason: "With consistent maps the round trip is exact; what remains is the implicit integrator's tolerance (Radau, rtol 1e-8) and the direct run's linear input interpolation over 5 ms, about dt^2/8 max|w''| ||G|| = 3e-6 x 4 x 13 = 2e-4."
  note: "Eq. 3.21 is read with -r/3 as its third first-row entry so that Eq. 3.22 is its transpose (errata)."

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
# ---------------------------------------------------------------- Sec. 3.6 uav

- id: uav.matlab_1.velocity_converges
  study: uav
  where: Eq. 3.124, Fig. 3.56
  statement: 'MATLAB scenario 1 (3 UAVs, 60 s): the velocity errors e_i'' of the flying UAVs converge to zero.'
  paper: -> 0
  unit: m/s (max over the last 5 s)
  kind: qualitative
  metric: matlab_1:velocity_error_final_mps
  band:
    max: 0.001
  band_reason: 'The paper gives no rate or gains; predicate chosen before the run: below 1 mm/s over the last 5 s (the chosen gains give error modes decaying at about 0.5/s or faster, so a non-converging run stays far above).'
  note: Gains, start positions and target plan are chosen (errata).

- id: uav.matlab_1.distances_constant
  study: uav
  where: Eq. 3.125, Fig. 3.56
  statement: 'MATLAB scenario 1 (3 UAVs, 60 s): the pairwise distances of the flying UAVs converge to constants (a fixed formation).'
  paper: -> constant
  unit: m (max drift over the last 5 s)
  kind: qualitative
  metric: matlab_1:distance_drift_final_m
  band:
    max: 0.001
  band_reason: 'No numbers in the paper; predicate: no pairwise distance moves by more than 1 mm over the last 5 s.'
  note: Formation of the flying UAVs only; the failed UAV is on the ground.

- id: uav.matlab_1.centroid_tracks
  study: uav
  where: Eq. 3.129, Fig. 3.56
  statement: 'MATLAB scenario 1 (3 UAVs, 60 s): the centroid of the flying UAVs tracks the target (at the flight altitude above it).'
  paper: sum e_i = 0
  unit: m (max over the last 5 s)
  kind: qualitative
  metric: matlab_1:centroid_error_final_m
  band:
    max: 0.001
  band_reason: 'Eq. 3.129 is exact at equilibrium; predicate: the centroid is within 1 mm of the raised target over the last 5 s.'
  note: e_i is measured from the target raised to the flight altitude (errata). Vertex centroid, as in Eq. 3.129.

- id: uav.matlab_1.min_distance
  study: uav
  where: Sec. 3.6.2 (collision avoidance), Fig. 3.56
  statement: 'MATLAB scenario 1 (3 UAVs, 60 s): the UAVs never collide; the minimum pairwise distance over the run exceeds the safety distance 0.1 m.'
  paper: '> 0'
  unit: m
  kind: qualitative
  metric: matlab_1:min_distance_m
  band:
    min: 0.1
  band_reason: The paper only claims r_ij > 0; the safety distance 0.1 m (about a Crazyflie 2.1's 92 mm motor-to-motor size) is chosen. Recomputed from the sampled trajectories of all UAVs (flying and failed) in 3D.
  note: Also checked from trajectory.csv in the tests.

- id: uav.matlab_1.encloses_target
  study: uav
  where: Sec. 3.6.3, Fig. 3.56
  statement: 'MATLAB scenario 1: the UAVs converge to a fixed formation that tracks the WMR, enclosing its position in the x-y plane.'
  paper: encloses the target
  unit: m (smallest signed distance of the target inside the formation's convex hull)
  kind: qualitative
  metric: matlab_1:target_enclosure_margin_m
  band:
    min: 0.0
  band_reason: 'Written before the run. The text gives no number; the predicate is that the target''s x-y position lies inside the convex hull of the flying UAVs'' x-y positions (signed distance to the hull boundary, positive inside) at every sample from the initial convergence (the centroid stays within the 2-cm tolerance) to the end of the run.'
  note: A degenerate (collinear) formation has no interior and counts as not enclosing (the margin is then minus the target's distance to the hull).

- id: uav.matlab_1.lyapunov_nonincreasing
  study: uav
  where: Eq. 3.122-3.123, Fig. 3.56
  statement: 'MATLAB scenario 1 (3 UAVs, 60 s): H of Eq. 3.122 is non-increasing along each failure-free tracking interval.'
  paper: 0
  unit: max increase of H between samples / H(t0)
  kind: identity
  metric: matlab_1:H_max_increase_rel
  band:
    max: 1.0e-08
  band_reason: Exact by Eq. 3.123 for the continuous-time closed loop. H is evaluated on the DOP853 solution (rtol 1e-11, atol 1e-12) every 0.02 s and at breakpoints; the allowed discretization error is 1e-8 H(t0), about 1000 times the solver tolerance, while a real increase would be of the order of H itself.
  note: 'Tracking phase only (after take-off); H restarts on the remaining UAVs after a failure. Mass-weighted kinetic term (equal to Eq. 3.122 at m = 1). Eq. 3.123''s statement checked as a predicate; the 0 is not a number stated by the text (kind qualitative since issue 16). Kind identity (issue 26): along a failure-free interval H'' of Eq. 3.123 is -sum e_i'' Lambda K1 e_i'' <= 0 for the implemented closed loop by construction, so the check verifies our integration of our law, not a statement that could fail for the dissertation''s method.'

- id: uav.matlab_2.velocity_converges
  study: uav
  where: Eq. 3.124, Fig. 3.57
  statement: 'MATLAB scenario 2 (5 UAVs, one fails at 20 s, 60 s): the velocity errors e_i'' of the flying UAVs converge to zero.'
  paper: -> 0
  unit: m/s (max over the last 5 s)
  kind: qualitative
  metric: matlab_2:velocity_error_final_mps
  band:
    max: 0.001
  band_reason: 'The paper gives no rate or gains; predicate chosen before the run: below 1 mm/s over the last 5 s (the chosen gains give error modes decaying at about 0.5/s or faster, so a non-converging run stays far above).'
  note: 'Gains, start positions and target plan are chosen (errata). Altitudes integrated on the level plane (altitude_mode: level, errata): in R^3 the level square of the four UAVs left after the failure is a saddle of Eq. 3.119 (+0.925/s), and integrating each z on its own tipped it into a tetrahedron on the Haswell BLAS kernel (2.3e-4 m/s here) but not on Sandybridge (9.8e-9 m/s); the level run gives 9.8e-9 on every kernel tried (issue 25).'

- id: uav.matlab_2.distances_constant
  study: uav
  where: Eq. 3.125, Fig. 3.57
  statement: 'MATLAB scenario 2 (5 UAVs, one fails at 20 s, 60 s): the pairwise distances of the flying UAVs converge to constants (a fixed formation).'
  paper: -> constant
  unit: m (max drift over the last 5 s)
  kind: qualitative
  metric: matlab_2:distance_drift_final_m
  band:
    max: 0.001
  band_reason: 'No numbers in the paper; predicate: no pairwise distance moves by more than 1 mm over the last 5 s.'
  note: 'Formation of the flying UAVs only; the failed UAV is on the ground. Altitudes integrated on the level plane (altitude_mode: level; see uav.matlab_2.velocity_converges): each z integrated on its own gave 2.0e-4 m or 4.8e-9 m with the BLAS kernel (issue 25).'

- id: uav.matlab_2.centroid_tracks
  study: uav
  where: Eq. 3.129, Fig. 3.57
  statement: 'MATLAB scenario 2 (5 UAVs, one fails at 20 s, 60 s): the centroid of the flying UAVs tracks the target (at the flight altitude above it).'
  paper: sum e_i = 0
  unit: m (max over the last 5 s)
  kind: qualitative
  metric: matlab_2:centroid_error_final_m
  band:
    max: 0.001
  band_reason: 'Eq. 3.129 is exact at equilibrium; predicate: the centroid is within 1 mm of the raised target over the last 5 s.'
  note: e_i is measured from the target raised to the flight altitude (errata). Vertex centroid, as in Eq. 3.129.

- id: uav.matlab_2.min_distance
  study: uav
  where: Sec. 3.6.2 (collision avoidance), Fig. 3.57
  statement: 'MATLAB scenario 2 (5 UAVs, one fails at 20 s, 60 s): the UAVs never collide; the minimum pairwise distance over the run exceeds the safety distance 0.1 m.'
  paper: '> 0'
  unit: m
  kind: qualitative
  metric: matlab_2:min_distance_m
  band:
    min: 0.1
  band_reason: The paper only claims r_ij > 0; the safety distance 0.1 m (about a Crazyflie 2.1's 92 mm motor-to-motor size) is chosen. Recomputed from the sampled trajectories of all UAVs (flying and failed) in 3D.
  note: Also checked from trajectory.csv in the tests.

- id: uav.matlab_2.lyapunov_nonincreasing
  study: uav
  where: Eq. 3.122-3.123, Fig. 3.57
  statement: 'MATLAB scenario 2 (5 UAVs, one fails at 20 s, 60 s): H of Eq. 3.122 is non-increasing along each failure-free tracking interval.'
  paper: 0
  unit: max increase of H between samples / H(t0)
  kind: identity
  metric: matlab_2:H_max_increase_rel
  band:
    max: 1.0e-08
  band_reason: Exact by Eq. 3.123 for the continuous-time closed loop. H is evaluated on the DOP853 solution (rtol 1e-11, atol 1e-12) every 0.02 s and at breakpoints; the allowed discretization error is 1e-8 H(t0), about 1000 times the solver tolerance, while a real increase would be of the order of H itself.
  note: 'Tracking phase only (after take-off); H restarts on the remaining UAVs after a failure. Mass-weighted kinetic term (equal to Eq. 3.122 at m = 1). Eq. 3.123''s statement checked as a predicate; the 0 is not a number stated by the text (kind qualitative since issue 16). Kind identity (issue 26): along a failure-free interval H'' of Eq. 3.123 is -sum e_i'' Lambda K1 e_i'' <= 0 for the implemented closed loop by construction, so the check verifies our integration of our law, not a statement that could fail for the dissertation''s method.'

- id: uav.gazebo_1.velocity_converges
  study: uav
  where: Eq. 3.124, Fig. 3.59
  statement: 'Gazebo-like scenario 1 (3 UAVs, 100 s): the velocity errors e_i'' of the flying UAVs converge to zero.'
  paper: -> 0
  unit: m/s (max over the last 5 s)
  kind: qualitative
  metric: gazebo_1:velocity_error_final_mps
  band:
    max: 0.001
  band_reason: 'The paper gives no rate or gains; predicate chosen before the run: below 1 mm/s over the last 5 s (the chosen gains give error modes decaying at about 0.5/s or faster, so a non-converging run stays far above).'
  note: Gains, start positions and target plan are chosen (errata). The Gazebo run is not reproducible here; this is the same double-integrator simulation with the Gazebo scenario's UAV count and times.

- id: uav.gazebo_1.distances_constant
  study: uav
  where: Eq. 3.125, Fig. 3.59
  statement: 'Gazebo-like scenario 1 (3 UAVs, 100 s): the pairwise distances of the flying UAVs converge to constants (a fixed formation).'
  paper: -> constant
  unit: m (max drift over the last 5 s)
  kind: qualitative
  metric: gazebo_1:distance_drift_final_m
  band:
    max: 0.001
  band_reason: 'No numbers in the paper; predicate: no pairwise distance moves by more than 1 mm over the last 5 s.'
  note: Formation of the flying UAVs only; the failed UAV is on the ground. The Gazebo run is not reproducible here; this is the same double-integrator simulation with the Gazebo scenario's UAV count and times.

- id: uav.gazebo_1.centroid_tracks
  study: uav
  where: Eq. 3.129, Fig. 3.59
  statement: 'Gazebo-like scenario 1 (3 UAVs, 100 s): the centroid of the flying UAVs tracks the target (at the flight altitude above it).'
  paper: sum e_i = 0
  unit: m (max over the last 5 s)
  kind: qualitative
  metric: gazebo_1:centroid_error_final_m
  band:
    max: 0.001
  band_reason: 'Eq. 3.129 is exact at equilibrium; predicate: the centroid is within 1 mm of the raised target over the last 5 s.'
  note: e_i is measured from the target raised to the flight altitude (errata). Vertex centroid, as in Eq. 3.129. The Gazebo run is not reproducible here; this is the same double-integrator simulation with the Gazebo scenario's UAV count and times.

- id: uav.gazebo_1.min_distance
  study: uav
  where: Sec. 3.6.2 (collision avoidance), Fig. 3.59
  statement: 'Gazebo-like scenario 1 (3 UAVs, 100 s): the UAVs never collide; the minimum pairwise distance over the run exceeds the safety distance 0.1 m.'
  paper: '> 0'
  unit: m
  kind: qualitative
  metric: gazebo_1:min_distance_m
  band:
    min: 0.1
  band_reason: The paper only claims r_ij > 0; the safety distance 0.1 m (about a Crazyflie 2.1's 92 mm motor-to-motor size) is chosen. Recomputed from the sampled trajectories of all UAVs (flying and failed) in 3D.
  note: Also checked from trajectory.csv in the tests. The Gazebo run is not reproducible here; this is the same double-integrator simulation with the Gazebo scenario's UAV count and times.

- id: uav.gazebo_1.lyapunov_nonincreasing
  study: uav
  where: Eq. 3.122-3.123, Fig. 3.59
  statement: 'Gazebo-like scenario 1 (3 UAVs, 100 s): H of Eq. 3.122 is non-increasing along each failure-free tracking interval.'
  paper: 0
  unit: max increase of H between samples / H(t0)
  kind: identity
  metric: gazebo_1:H_max_increase_rel
  band:
    max: 1.0e-08
  band_reason: Exact by Eq. 3.123 for the continuous-time closed loop. H is evaluated on the DOP853 solution (rtol 1e-11, atol 1e-12) every 0.02 s and at breakpoints; the allowed discretization error is 1e-8 H(t0), about 1000 times the solver tolerance, while a real increase would be of the order of H itself.
  note: 'Tracking phase only (after take-off); H restarts on the remaining UAVs after a failure. Mass-weighted kinetic term (equal to Eq. 3.122 at m = 1). Eq. 3.123''s statement checked as a predicate; the 0 is not a number stated by the text (kind qualitative since issue 16). The Gazebo run is not reproducible here; this is the same double-integrator simulation with the Gazebo scenario''s UAV count and times. Kind identity (issue 26): along a failure-free interval H'' of Eq. 3.123 is -sum e_i'' Lambda K1 e_i'' <= 0 for the implemented closed loop by construction, so the check verifies our integration of our law, not a statement that could fail for the dissertation''s method.'

- id: uav.gazebo_2.velocity_converges
  study: uav
  where: Eq. 3.124, Fig. 3.60
  statement: 'Gazebo-like scenario 2 (4 UAVs, one fails at 30 s, 100 s): the velocity errors e_i'' of the flying UAVs converge to zero.'
  paper: -> 0
  unit: m/s (max over the last 5 s)
  kind: qualitative
  metric: gazebo_2:velocity_error_final_mps
  band:
    max: 0.001
  band_reason: 'The paper gives no rate or gains; predicate chosen before the run: below 1 mm/s over the last 5 s (the chosen gains give error modes decaying at about 0.5/s or faster, so a non-converging run stays far above).'
  note: 'Gains, start positions and target plan are chosen (errata). The Gazebo run is not reproducible here; this is the same double-integrator simulation with the Gazebo scenario''s UAV count and times. Altitudes integrated on the level plane (altitude_mode: level, errata): from 8 to 30 s the four UAVs fly the level square, a saddle in R^3 (+0.925/s); the level run makes their common altitude hold by construction, not by the luck of rounding (issue 25).'

- id: uav.gazebo_2.distances_constant
  study: uav
  where: Eq. 3.125, Fig. 3.60
  statement: 'Gazebo-like scenario 2 (4 UAVs, one fails at 30 s, 100 s): the pairwise distances of the flying UAVs converge to constants (a fixed formation).'
  paper: -> constant
  unit: m (max drift over the last 5 s)
  kind: qualitative
  metric: gazebo_2:distance_drift_final_m
  band:
    max: 0.001
  band_reason: 'No numbers in the paper; predicate: no pairwise distance moves by more than 1 mm over the last 5 s.'
  note: Formation of the flying UAVs only; the failed UAV is on the ground. The Gazebo run is not reproducible here; this is the same double-integrator simulation with the Gazebo scenario's UAV count and times.

- id: uav.gazebo_2.centroid_tracks
  study: uav
  where: Eq. 3.129, Fig. 3.60
  statement: 'Gazebo-like scenario 2 (4 UAVs, one fails at 30 s, 100 s): the centroid of the flying UAVs tracks the target (at the flight altitude above it).'
  paper: sum e_i = 0
  unit: m (max over the last 5 s)
  kind: qualitative
  metric: gazebo_2:centroid_error_final_m
  band:
    max: 0.001
  band_reason: 'Eq. 3.129 is exact at equilibrium; predicate: the centroid is within 1 mm of the raised target over the last 5 s.'
  note: e_i is measured from the target raised to the flight altitude (errata). Vertex centroid, as in Eq. 3.129. The Gazebo run is not reproducible here; this is the same double-integrator simulation with the Gazebo scenario's UAV count and times.

- id: uav.gazebo_2.min_distance
  study: uav
  where: Sec. 3.6.2 (collision avoidance), Fig. 3.60
  statement: 'Gazebo-like scenario 2 (4 UAVs, one fails at 30 s, 100 s): the UAVs never collide; the minimum pairwise distance over the run exceeds the safety distance 0.1 m.'
  paper: '> 0'
  unit: m
  kind: qualitative
  metric: gazebo_2:min_distance_m
  band:
    min: 0.1
  band_reason: The paper only claims r_ij > 0; the safety distance 0.1 m (about a Crazyflie 2.1's 92 mm motor-to-motor size) is chosen. Recomputed from the sampled trajectories of all UAVs (flying and failed) in 3D.
  note: Also checked from trajectory.csv in the tests. The Gazebo run is not reproducible here; this is the same double-integrator simulation with the Gazebo scenario's UAV count and times.

- id: uav.gazebo_2.lyapunov_nonincreasing
  study: uav
  where: Eq. 3.122-3.123, Fig. 3.60
  statement: 'Gazebo-like scenario 2 (4 UAVs, one fails at 30 s, 100 s): H of Eq. 3.122 is non-increasing along each failure-free tracking interval.'
  paper: 0
  unit: max increase of H between samples / H(t0)
  kind: identity
  metric: gazebo_2:H_max_increase_rel
  band:
    max: 1.0e-08
  band_reason: Exact by Eq. 3.123 for the continuous-time closed loop. H is evaluated on the DOP853 solution (rtol 1e-11, atol 1e-12) every 0.02 s and at breakpoints; the allowed discretization error is 1e-8 H(t0), about 1000 times the solver tolerance, while a real increase would be of the order of H itself.
  note: 'Tracking phase only (after take-off); H restarts on the remaining UAVs after a failure. Mass-weighted kinetic term (equal to Eq. 3.122 at m = 1). Eq. 3.123''s statement checked as a predicate; the 0 is not a number stated by the text (kind qualitative since issue 16). The Gazebo run is not reproducible here; this is the same double-integrator simulation with the Gazebo scenario''s UAV count and times. Kind identity (issue 26): along a failure-free interval H'' of Eq. 3.123 is -sum e_i'' Lambda K1 e_i'' <= 0 for the implemented closed loop by construction, so the check verifies our integration of our law, not a statement that could fail for the dissertation''s method.'

- id: uav.lyapunov_balance
  study: uav
  where: Eq. 3.123, Appendix
  statement: H(t) + int_t0^t sum_i e_i' Lambda K1 e_i' dt = H(t0) on every failure-free interval (H' equals Eq. 3.123, not just <= 0), in each of the four scenarios (the worst one is checked).
  paper: 0
  unit: max relative deviation (worst scenario)
  kind: identity
  metric: 'max({matlab_1:H_balance_max_rel}, {matlab_2:H_balance_max_rel}, {gazebo_1:H_balance_max_rel}, {gazebo_2:H_balance_max_rel})'
  band:
    max: 1.0e-08
  band_reason: 'The dissipation integral is integrated with the state (rtol 1e-11); the identity is exact, so only integration error remains: 1e-8 per scenario, about 1000 times the tolerance.'
  note: 'A tight check that the simulated dynamics are those of Eq. 3.121 with H of Eq. 3.122. Until issue 16 the four deviations were summed against 4e-8; the worst one is now held to the per-scenario 1e-8 the band_reason always gave. Kind identity (issue 26): along a failure-free interval H'' of Eq. 3.123 is -sum e_i'' Lambda K1 e_i'' <= 0 for the implemented closed loop by construction, so the check verifies our integration of our law, not a statement that could fail for the dissertation''s method.'

- id: uav.centroid_closed_form
  study: uav
  where: Eq. 3.128
  statement: The forces of the potential cancel in the sum (sum_i h_i = 0), so the centroid error obeys m c'' + k1 lam c' + k1 c = 0 exactly; in each of the four scenarios (the worst one is checked).
  paper: 0
  unit: m (max deviation, worst scenario)
  kind: identity
  metric: 'max({matlab_1:centroid_closed_form_max_dev_m}, {matlab_2:centroid_closed_form_max_dev_m}, {gazebo_1:centroid_closed_form_max_dev_m}, {gazebo_2:centroid_closed_form_max_dev_m})'
  band:
    max: 1.0e-07
  band_reason: Exact by Eq. 3.128 (pairwise forces are antisymmetric); the simulated centroid is compared with the matrix-exponential solution from the start of each interval; 1e-7 m per scenario allows integration error only.
  note: The reason the centroid reconverges after a failure at a rate set by k1, lam and m alone. An identity of our implementation (since issue 16), not a reproduction - our h_i is a sum of antisymmetric pair terms, so sum_i h_i = 0 for every configuration by construction, and every UAV gets the same linear PD and feedforward terms, so the centroid ODE is exact whatever the run does. Until issue 16 the four deviations were summed against 4e-7; the worst one is now held to the per-scenario 1e-7 the band_reason gave.

- id: uav.matlab_2.reconverges
  study: uav
  where: Sec. 3.6.3, Fig. 3.57
  statement: After the failure at t = 20 s the centroid of the remaining UAVs soon converges back to the target.
  paper: soon
  unit: s (time to stay within 2 cm)
  kind: qualitative
  metric: matlab_2:reconvergence_time_s
  band:
    max: 10.0
  band_reason: 'The paper gives no time (''soon''); predicate: the centroid error falls below 2 cm within 10 s and stays there. The centroid''s linear dynamics (Eq. 3.128) with the chosen gains decay at 0.5/s, so a jump of a few tens of cm takes about 4-8 s.'
  note: Reconvergence time reported in the figures and the report.

- id: uav.gazebo_2.reconverges
  study: uav
  where: Sec. 3.6.3, Fig. 3.60b
  statement: After the failure at t = 30 s the centroid of the remaining UAVs soon converges back to the target.
  paper: soon
  unit: s (time to stay within 2 cm)
  kind: qualitative
  metric: gazebo_2:reconvergence_time_s
  band:
    max: 10.0
  band_reason: 'The paper gives no time (''soon''); predicate: the centroid error falls below 2 cm within 10 s and stays there. The centroid''s linear dynamics (Eq. 3.128) with the chosen gains decay at 0.5/s, so a jump of a few tens of cm takes about 4-8 s.'
  note: Reconvergence time reported in the figures and the report.

- id: uav.matlab_2.reconvergence_predicted
  study: uav
  where: Eq. 3.128
  statement: The reconvergence time after the failure equals the one predicted by the centroid's closed-form linear dynamics.
  paper: 0
  unit: s (simulated - predicted)
  kind: identity
  metric: '{matlab_2:reconvergence_time_s} - {matlab_2:reconvergence_time_predicted_s}'
  band:
    abs: 0.04
  band_reason: Both are read on the same 0.02-s sample grid; the band is two samples.
  note: 'Beyond the dissertation: reconvergence is set by the centroid ODE, not by the formation. An identity (since issue 16) - it follows from uav.centroid_closed_form, which holds by construction.'

- id: uav.script_gains_circle.converges
  study: uav
  where: The author's script's law and gains on the text's model (documented alternative; the script itself is author_five_*)
  statement: With the published script's law and values (k1 = 1, k2 = 1, k3 = 0.02, a = 1, m = 0.05) and its circle (v = 0.1 m/s, r = 0.25 m), the velocity errors converge to zero.
  paper: -> 0
  unit: m/s (max over the last 5 s)
  kind: target
  metric: script_gains_circle:velocity_error_final_mps
  band:
    max: 0.001
  band_reason: 'Predicate as for the dissertation''s law: below 1 mm/s over the last 5 s.'
  note: The script's law is Eq. 3.116 with lam = k2/k1 and K2 = k3 (same family); 3 UAVs and their start are chosen. A project target (since issue 16), the author's script, not the dissertation's text.

- id: uav.script_gains_circle.min_distance
  study: uav
  where: The author's script's law and gains on the text's model (documented alternative; the script itself is author_five_*)
  statement: With the script's values the UAVs stay above the safety distance 0.1 m.
  paper: '> 0'
  unit: m
  kind: target
  metric: script_gains_circle:min_distance_m
  band:
    min: 0.1
  band_reason: Chosen safety distance 0.1 m, as for the other runs; the weak potential (k3 = 0.02) gives a tighter formation.
  note: Recomputed from the sampled trajectories. A project target (since issue 16), the author's script, not the dissertation's text.

- id: uav.script_gains_circle.lyapunov_nonincreasing
  study: uav
  where: Eq. 3.123 (script's law)
  statement: With the script's values the mass-weighted H is non-increasing.
  paper: 0
  unit: max increase of H between samples / H(t0)
  kind: identity
  metric: script_gains_circle:H_max_increase_rel
  band:
    max: 1.0e-08
  band_reason: Exact for the continuous-time loop; allowed discretization error 1e-8 H(t0) with rtol 1e-11 (samples every 0.05 s).
  note: 'Eq. 3.122 as printed (no mass) is also evaluated and reported in the observations. A project target (since issue 16), the author''s script, not the dissertation''s text. Kind identity (issue 26): along a failure-free interval H'' of Eq. 3.123 is -sum e_i'' Lambda K1 e_i'' <= 0 for the implemented closed loop by construction, so the check verifies our integration of our law, not a statement that could fail for the dissertation''s method.'

- id: uav.sweep.all_reconverge
  study: uav
  where: Beyond the dissertation
  statement: In every run of the sweep (N = 4, 5, 6; 1 to N-2 failures at random times, 3 seeds) the centroid reconverges to within 2 cm after every failure before the next one.
  paper: 'true'
  unit: ''
  kind: target
  metric: failure_sweep:all_reconverged
  band:
    equals: true
  band_reason: Predicate chosen before the runs; failures are at least 8 s apart and the last at most 20 s before the end.
  note: The dissertation claims robustness to 'one or more' failures (Sec. 3.6.4) without numbers. A project target (since issue 16), beyond the dissertation.

- id: uav.sweep.min_distance
  study: uav
  where: Beyond the dissertation
  statement: In every run of the sweep the minimum pairwise distance stays above the safety distance 0.1 m.
  paper: '> 0'
  unit: m
  kind: target
  metric: failure_sweep:min_distance_m
  band:
    min: 0.1
  band_reason: Chosen safety distance; random ground starts at least 0.8 m apart.
  note: All UAV pairs, flying and failed, in 3D. A project target (since issue 16), beyond the dissertation.

- id: uav.sweep.lyapunov_nonincreasing
  study: uav
  where: Eq. 3.123, beyond the dissertation
  statement: In every run of the sweep H is non-increasing on every failure-free interval.
  paper: 0
  unit: max increase of H between samples / H(t0)
  kind: identity
  metric: failure_sweep:H_max_increase_rel
  band:
    max: 1.0e-06
  band_reason: The sweep integrates at rtol 1e-9 (to keep the pipeline short); allowed discretization error 1e-6 H(t0), 1000 times the tolerance.
  note: '27 runs. A project target (since issue 16), beyond the dissertation. Kind identity (issue 26): along a failure-free interval H'' of Eq. 3.123 is -sum e_i'' Lambda K1 e_i'' <= 0 for the implemented closed loop by construction, so the check verifies our integration of our law, not a statement that could fail for the dissertation''s method.'

- id: uav.author_five.law_equals_eq_3_116
  study: uav
  where: Sec. 3.6, Eqs 3.116-3.118; the author's published script replayed (issue 27)
  statement: "The script's law u = m x_t'' - k1 e - k2 e' - k3 grad V is Eq. 3.116-3.118 with K1 = k1, Lambda = k2 / k1, K2 = k3 (every pair kept, p = a)."
  paper: 0
  unit: N (largest |u_script - u_Eq.3.116| over 1000 random states of 5 UAVs)
  kind: identity
  metric: author_five_fail_one:law_max_abs_difference
  band:
    max: 1.0e-12
  band_reason: Two arrangements of the same arithmetic on O(1) states; rounding leaves at most a few 1e-16, so 1e-12 tolerates any summation order and still fails on any real difference of a term.
  note: Replay of myMovingTarget_tracking_tb3_fiveCF_failOne.py (mamp.uav.author). The script's own departures (p = sqrt(a), the first far pair dropped) are switched off for this comparison only; they are the script's defaults in the replay. The fact measured before the issue was filed was 9e-16.

- id: uav.author_five_real_time.lag_closed_form
  study: uav
  where: Sec. 3.6, Eq. 3.114; the author's published script replayed (issue 27)
  statement: The replay's centroid lag on the 0.25-m circle equals the exact steady state of the script's discrete loop (unit-mass Euler model, feedforward with m = 0.05, target read in real time).
  paper: 1
  unit: ratio replay / closed form
  kind: identity
  metric: "{author_five_real_time:centroid_lag_last_period_max_m} / {author_five_real_time:centroid_lag_closed_form_m}"
  band:
    min: 0.99999
    max: 1.00001
  band_reason: "The pair terms cancel in the centroid, so its error follows a linear recursion whose steady state on the circle is a phasor (mamp.uav.author.centroid_lag_closed_form); after 34 s the transient of the unit-mass loop (poles of s^2 + s + 1, decay 0.5 /s) is below 1e-7 of its start, so 1e-5 is generous. Written from that bound; the session's first replay printed both values before this claim was written (honesty note)."
  note: The continuous loop's lag is (1 - m) w^2 R / |k1 - w^2 + i k2 w| = 0.0408 m (R = 0.25 m, w = 0.4 rad/s); the discrete one is 0.0396 m.

- id: uav.author_five_real_time.four_cm_lag
  study: uav
  where: the author's published script replayed (issue 27), a measurement made before the issue was filed
  statement: The script integrates x' += u dt (unit mass) while its feedforward uses m = 0.05, which leaves the formation about 4 cm behind the target.
  paper: 0.04
  unit: m (largest centroid-target distance over the last target period)
  kind: target
  metric: author_five_real_time:centroid_lag_last_period_max_m
  band:
    rel: 0.25
  band_reason: The issue states one significant digit (4 cm), so +-25 % (3-5 cm). The band was written after the session's first replay had printed 0.0396 m (honesty note); the closed form of uav.author_five_real_time.lag_closed_form, independent of the replay, gives 0.0396 m too.
  note: With the script's pacing (five 0.1-s sleeps per 0.05-s step, author_five_fail_one) the model covers 5 s while the ground robot drives 50 s; that run is reported in the observations, not judged (the text states nothing about it).

- id: uav.experiment_one_uav
  study: uav
  where: Fig. 3.61
  statement: One Crazyflie tracks the Turtlebot3's circular trajectory while keeping a specific distance (20 s).
  paper: reported (20 s)
  unit: ''
  kind: not-computational
  note: Physical experiment; no data. Listed, not reproduced.

- id: uav.experiment_three_uavs
  study: uav
  where: Fig. 3.62
  statement: Three Crazyflies track the moving Turtlebot3 without colliding; their centre tracks the target (30 s).
  paper: reported (30 s)
  unit: ''
  kind: not-computational
  note: Physical experiment; no data. Listed, not reproduced.

- id: uav.experiment_failure
  study: uav
  where: Fig. 3.63
  statement: Four Crazyflies; one lands at t = 15 s; the distance between the centre of the remaining three and the target jumps and then returns to about its earlier value (40 s).
  paper: reported (40 s; failure at t = 15 s, after 30 s in the set-up text)
  unit: ''
  kind: not-computational
  note: Physical experiment; no data. Listed, not reproduced.

- id: uav.gazebo_runs
  study: uav
  where: Figs 3.59, 3.60
  statement: The Gazebo simulations (robot simulator with quadrotor dynamics) show collision-free tracking and reconvergence after the failure.
  paper: reported
  unit: ''
  kind: not-computational
  note: Gazebo is not run here; the gazebo_1 and gazebo_2 scenarios are the double-integrator simulation with the Gazebo scenarios' UAV counts and times.
# ---------------------------------------------------------------- Sec. 3.2 quaternion

- id: quaternion.portrait_negative_monotone
  study: quaternion
  where: Theorem 3.2.4, Fig. 3.13a
  statement: With k_w < k_v < 0, beta evolves monotonically along every trajectory of (3.32)-(3.33) (m = -1, 0, 1).
  paper: monotone
  unit: fraction of trajectories
  kind: identity
  metric: portrait_negative:beta_monotone_fraction
  band: {min: 1.0}
  band_reason: "True by construction: the portrait integrates the scalar autonomous Eq. 3.33, and every solution of a scalar autonomous ODE with a Lipschitz right side is monotone whatever the gains, so this checks the integrator, not the theorem. The theorem's statement is checked on the unicycle runs (quaternion.unicycle_beta_monotone_negative)."
  note: 72 trajectories, rho0 in 0.5-2 m, beta0 / pi in (-3, 3) away from the equilibria; gains -0.1, -0.5 (those of Fig. 3.14, Fig. 3.13 gives none).

- id: quaternion.portrait_negative_converges
  study: quaternion
  where: Theorem 3.2.4, Fig. 3.13a
  statement: With k_w < k_v < 0, every trajectory starting in ((2m-1) pi, (2m+1) pi) converges to (rho, beta) = (0, 2 m pi).
  paper: converges
  unit: fraction of trajectories
  kind: quantitative
  metric: portrait_negative:converged_fraction
  band: {min: 1.0}
  band_reason: "The basin is the whole open interval (Theorem 3.2.4); after 150 s Eq. 3.36/3.42 give |beta - 2 m pi| < 1e-20 and rho < 1e-3 m for these starts."
  note: Converged means |beta(T) - 2 m pi| < 1e-3 rad and rho(T) < 1 mm.

- id: quaternion.portrait_positive_monotone
  study: quaternion
  where: Corollary 3.2.5, Fig. 3.13b
  statement: With 0 < k_v < k_w, beta evolves monotonically along every trajectory (m = -1, 0, 1).
  paper: monotone
  unit: fraction of trajectories
  kind: identity
  metric: portrait_positive:beta_monotone_fraction
  band: {min: 1.0}
  band_reason: "True by construction: a solution of the scalar autonomous Eq. 3.33 is monotone whatever the gains (a sanity check of the integrator). The corollary's statement is checked on the unicycle runs (quaternion.unicycle_beta_monotone_positive)."
  note: Gains 0.1, 0.5 (those of Fig. 3.14's cases 7-12).

- id: quaternion.portrait_positive_converges
  study: quaternion
  where: Corollary 3.2.5, Fig. 3.13b
  statement: With 0 < k_v < k_w, every trajectory converges to (0, (2m+1) pi).
  paper: converges
  unit: fraction of trajectories
  kind: quantitative
  metric: portrait_positive:converged_fraction
  band: {min: 1.0}
  band_reason: Corollary 3.2.5 with the basin (2 m pi, 2 (m+1) pi); the run is long enough by the closed form.
  note: Converged means |beta(T) - (2m+1) pi| < 1e-3 rad and rho(T) < 1 mm.

- id: quaternion.linearization
  study: quaternion
  where: Sec. 3.2.1, below Eq. 3.33
  statement: Linearized, the equilibria (0, n pi) with even n are stable and those with odd n unstable for k_w < k_v < 0.
  paper: even stable, odd unstable
  unit: boolean
  kind: quantitative
  metric: portrait_negative:linearization_as_stated
  band: {equals: true}
  band_reason: A sign pattern of exactly computed eigenvalues (central differences of a linear-in-rho system).
  note: n = -3..3; the converse for positive gains is quaternion.linearization_positive.

- id: quaternion.linearization_positive
  study: quaternion
  where: Sec. 3.2.1, below Eq. 3.33
  statement: A converse statement about even and odd n holds true if 0 < k_v < k_w (linearized, the odd equilibria are stable and the even ones unstable).
  paper: odd stable, even unstable
  unit: boolean
  kind: quantitative
  metric: portrait_positive:linearization_as_stated
  band: {equals: true}
  band_reason: A sign pattern of exactly computed eigenvalues (central differences of a linear-in-rho system); written before the run that first checks it as a claim.
  note: n = -3..3, k_v = 0.1, k_w = 0.5 (the gains of portrait_positive).

- id: quaternion.unicycle_beta_monotone_negative
  study: quaternion
  where: Theorem 3.2.4, Fig. 3.14 cases 1-6
  statement: With k_w < k_v < 0, beta = theta - alpha evolves monotonically along the unicycle's closed loop (Eq. 3.23 under Eq. 3.29-3.30).
  paper: monotone
  unit: fraction of runs (cases 1-6)
  kind: quantitative
  metric: fig_3_14:beta_monotone_fraction_negative
  band: {min: 1.0}
  band_reason: "Eq. 3.33 follows from the closed loop (3.31), so beta of the full plant must be monotone in every run (written before the run). beta is recomputed from x, y, theta while rho >= 1 um, where the state's noise (atol 1e-13 m / rho, rtol 1e-11) is below 1e-7 rad, so a step against the direction of more than 1e-6 rad (beta_monotone_tolerance_rad) is a real violation."
  note: The reduced system is an outcome here, not the model (the portrait's monotone claims are identities). Cases 4 and 6 start on equilibria, where beta must stay within 1e-6 rad at every step.

- id: quaternion.unicycle_beta_monotone_positive
  study: quaternion
  where: Corollary 3.2.5, Fig. 3.14 cases 7-12
  statement: With 0 < k_v < k_w, beta = theta - alpha evolves monotonically along the unicycle's closed loop.
  paper: monotone
  unit: fraction of runs (cases 7-12)
  kind: quantitative
  metric: fig_3_14:beta_monotone_fraction_positive
  band: {min: 1.0}
  band_reason: "As for negative gains (written before the run): every run monotone, backward steps above 1e-6 rad while rho >= 1 um count as violations."
  note: Cases 7 and 10 start on equilibria (beta0 = pi, -pi).

- id: quaternion.beta_closed_form
  study: quaternion
  where: Eq. 3.34-3.36
  statement: beta(t) = 2 atan(tan(beta0/2) exp(k_beta t)) on the branch of beta0.
  paper: exact
  unit: rad (max abs error)
  kind: quantitative
  metric: portrait_negative:beta_closed_form_max_abs_error_rad
  band: {max: 1.0e-7}
  band_reason: Exact; DOP853 at rtol 1e-11 leaves errors near 1e-10 rad.
  note: Integrated reduced system against the closed form, 72 trajectories.

- id: quaternion.fig_3_14_converge
  study: quaternion
  where: Sec. 3.2.2, Fig. 3.14
  statement: From each of the 12 initial configurations the robot is stabilized to the origin.
  paper: 12 of 12
  unit: fraction of runs with rho(T) < 1 mm
  kind: qualitative
  metric: fig_3_14:converged_fraction
  band: {min: 1.0}
  band_reason: "The initial configurations are not given (chosen); the predicate is that every run ends within 1 mm of the origin after 200 s. Basis of the 1 mm: it is over three orders below rho0 (2.5-4.3 m) and, by Eq. 3.42 with its constant, orders above rho(200 s) of any case (rho0 exp(-|k_v| 200 s) = 2e-9 rho0 times a factor bounded by the start's beta0), so it separates convergence from stalling without deciding the outcome."
  note: Full unicycle (Eq. 3.23) under Eq. 3.29-3.30 computed from x, y, q_z, q_w. Cases 4, 6 have beta0 = 0, 2 pi; cases 7, 10 have beta0 = pi, -pi.

- id: quaternion.remark_special_converge
  study: quaternion
  where: Remark 3.2.6, Fig. 3.14 cases 4, 6, 7, 10
  statement: With the gain sign the remark prescribes, the special initial angles beta0 = 2 m pi (negative gains) and (2m+1) pi (positive gains) converge.
  paper: "cases 4, 6, 7, 10: 4 of 4"
  unit: runs
  kind: quantitative
  metric: fig_3_14:special_converged_count
  band: {equals: 4}
  band_reason: The four special cases start at stable equilibria of beta; rho then decays as rho0 exp(-|k_v| t), 3 m to 6e-9 m in 200 s.
  note: Special means |sin(beta0)| < 1e-9, detected from the initial state.

- id: quaternion.remark_other_sign_diverges
  study: quaternion
  where: Remark 3.2.6
  statement: The same four special initial angles make rho diverge when the other gain sign is used.
  paper: 4 of 4
  unit: runs with rho(T) > 10 rho(0) and rho non-decreasing
  kind: quantitative
  metric: remark_other_sign:special_diverged_count
  band: {equals: 4}
  band_reason: On the invariant line sin(beta) = 0 with cos(beta) k_v > 0, rho = rho0 exp(|k_v| t) exactly, a factor 403 in 60 s.
  note: The unstable beta-equilibrium amplifies round-off by exp(0.4 t) = 3e10 in 60 s, far too little to leave the line from ~1e-16.

- id: quaternion.rho_closed_form
  study: quaternion
  where: Eq. 3.39-3.42
  statement: rho(t) follows the closed form of Eq. 3.42 along the unicycle simulations.
  paper: exact
  unit: max relative error
  kind: quantitative
  metric: fig_3_14:rho_closed_form_max_rel_error
  alternatives:
    printed_eq_3_42: fig_3_14:rho_printed_form_max_rel_error
  band: {max: 1.0e-6}
  band_reason: Exact for the closed loop (3.31); integration at rtol 1e-11 leaves ~1e-9. Compared while the closed form is >= 1e-6 m.
  note: "Primary reading: Eq. 3.42 with its integration constant, rho0 [zeta/(1+zeta)^2 / (zeta0/(1+zeta0)^2)]^(k_v/2k_beta), because the text defines rho0 as the value of rho at t = 0 (below Eq. 3.39), which the printed form violates (errata). Alternative printed_eq_3_42: the form as printed, largest relative error over the non-special runs (reported, never used to pass)."

- id: quaternion.rho_closed_form_divergent
  study: quaternion
  where: Eq. 3.42, Remark 3.2.6
  statement: The closed form also describes the divergent runs (eta0 = 0 or infinity).
  paper: exact
  unit: max relative error
  kind: quantitative
  metric: remark_other_sign:rho_closed_form_max_rel_error
  band: {max: 1.0e-6}
  band_reason: Exact (rho0 exp(|k_v| t) on the line); integration error only.
  note: The normalized form is finite at eta0 = 0 and eta0 = infinity, where Eq. 3.42 as printed is 0 or undefined.

- id: quaternion.fig_3_15_nav_no_collision
  study: quaternion
  where: Theorem 3.2.7, Fig. 3.15a
  statement: With the navigation function, the robot avoids every obstacle and the boundary from all 7 initial configurations.
  paper: 0 collisions
  unit: runs whose clearance reached 0
  kind: qualitative
  metric: fig_3_15_nav:collisions
  alternatives:
    gradient: fig_3_15_nav_gradient:collisions
  band: {equals: 0}
  band_reason: Layout and initial configurations are not given (chosen before any run by a rule independent of the obstacles); the predicate is the theorem's claim of no collision.
  note: Literal ("polar") reading of Eq. 3.44, k_v = -0.5, k_w = 2 k_v. Clearance recomputed from the trajectory in the tests.
  known_failure:
    cause: dissertation
    route: closed_form
    reason: "In the primary (polar) reading Eq. 3.44 scales v and omega by the same mu = ||grad phi||, so d rho / d beta is free of mu and the path is the obstacle-free path of Eq. 3.28, for k_w = 2 k_v the circle through the origin tangent to the initial heading; the field only sets the speed along it. A start collides exactly when that circle, followed from the start to the origin, crosses an obstacle (or the navigation function's boundary). From the start poses alone this is 4 of the 7 starts, with either field (the circles of the 4 enter an obstacle by 0.04-0.41 m, those of the other 3 keep 0.19-0.50 m of clearance, so the 1 mm contact threshold does not decide it). Reading alpha as the direction of grad phi (the alternative) bends the path only where grad phi is not radial and leaves collisions with both fields. So 4 of the 7 runs collide. The author's published MATLAB code (ObstacleAvoidance_multiplestartpoints.m, reading row @author_script) runs another law: alpha the gradient's direction, omega = kq sin(theta - alpha) without mu / rho, kr = 2 and kq = 5 positive; from its four starts in its own arena it avoids every obstacle and converges. So the behaviour of Fig. 3.15a comes from that law, not from Eq. 3.44 as printed and proved (errata)."
    evidence: tests/test_quaternion_theory.py::test_eq_3_44_collides_where_the_obstacle_free_circle_crosses_an_obstacle
    expected: {min: 4, max: 4}
  readings:
    author_script:
      metric: author_nav:collisions
      note: "The author's own code (issue 27): MatlabCodes/ObstacleAvoidance/ObstacleAvoidance_multiplestartpoints.m replayed (mamp.quaternion.author, scenario author_nav) with its arena (a 3-m disk, two circles and an ellipse), its navigation function (k = 4), its law and gains and its four starts; not Eq. 3.44 (module docstring). The text's 7 configurations are ours; the script's 4 are its own."

- id: quaternion.fig_3_15_nav_converge
  study: quaternion
  where: Theorem 3.2.7, Fig. 3.15a
  statement: With the navigation function, the robot reaches the origin from all 7 initial configurations.
  paper: 7 of 7
  unit: fraction of runs with rho < 1 mm
  kind: qualitative
  metric: fig_3_15_nav:converged_fraction
  alternatives:
    gradient: fig_3_15_nav_gradient:converged_fraction
  band: {min: 1.0}
  band_reason: Initial configurations chosen; predicate from the theorem ("almost any initial position").
  note: A run ends at a collision, at rho = 1 mm, or after 2000 s.
  known_failure:
    cause: dissertation
    route: closed_form
    reason: "In the primary (polar) reading Eq. 3.44 scales v and omega by the same mu = ||grad phi||, so d rho / d beta is free of mu and the path is the obstacle-free path of Eq. 3.28, for k_w = 2 k_v the circle through the origin tangent to the initial heading; the field only sets the speed along it. A start collides exactly when that circle, followed from the start to the origin, crosses an obstacle (or the navigation function's boundary). From the start poses alone this is 4 of the 7 starts, with either field (the circles of the 4 enter an obstacle by 0.04-0.41 m, those of the other 3 keep 0.19-0.50 m of clearance, so the 1 mm contact threshold does not decide it). Reading alpha as the direction of grad phi (the alternative) bends the path only where grad phi is not radial and leaves collisions with both fields. A colliding run ends at contact and the other 3 reach the origin, so 3 of the 7 runs (0.43) converge. The author's published MATLAB code (ObstacleAvoidance_multiplestartpoints.m, reading row @author_script) runs another law: alpha the gradient's direction, omega = kq sin(theta - alpha) without mu / rho, kr = 2 and kq = 5 positive; from its four starts in its own arena it avoids every obstacle and converges. So the behaviour of Fig. 3.15a comes from that law, not from Eq. 3.44 as printed and proved (errata)."
    evidence: tests/test_quaternion_theory.py::test_eq_3_44_collides_where_the_obstacle_free_circle_crosses_an_obstacle
    expected: {min: 0.428, max: 0.429}
  readings:
    author_script:
      metric: author_nav:converged_fraction
      note: "The author's own code (issue 27): MatlabCodes/ObstacleAvoidance/ObstacleAvoidance_multiplestartpoints.m replayed (mamp.quaternion.author, scenario author_nav) with its arena (a 3-m disk, two circles and an ellipse), its navigation function (k = 4), its law and gains and its four starts; not Eq. 3.44 (module docstring). The text's 7 configurations are ours; the script's 4 are its own."

- id: quaternion.fig_3_15_art_no_collision
  study: quaternion
  where: Theorem 3.2.7, Fig. 3.15b
  statement: With the attractive-repulsive field, the robot avoids every obstacle from all 7 initial configurations.
  paper: 0 collisions
  unit: runs whose clearance reached 0
  kind: qualitative
  metric: fig_3_15_art:collisions
  alternatives:
    gradient: fig_3_15_art_gradient:collisions
  band: {equals: 0}
  band_reason: Layout and starts chosen before any run; predicate from the theorem.
  note: Literal ("polar") reading of Eq. 3.44, k_w = 2 k_v.
  known_failure:
    cause: dissertation
    route: closed_form
    reason: "In the primary (polar) reading Eq. 3.44 scales v and omega by the same mu = ||grad phi||, so d rho / d beta is free of mu and the path is the obstacle-free path of Eq. 3.28, for k_w = 2 k_v the circle through the origin tangent to the initial heading; the field only sets the speed along it. A start collides exactly when that circle, followed from the start to the origin, crosses an obstacle (or the navigation function's boundary). From the start poses alone this is 4 of the 7 starts, with either field (the circles of the 4 enter an obstacle by 0.04-0.41 m, those of the other 3 keep 0.19-0.50 m of clearance, so the 1 mm contact threshold does not decide it). Reading alpha as the direction of grad phi (the alternative) bends the path only where grad phi is not radial and leaves collisions with both fields. So 4 of the 7 runs collide."
    evidence: tests/test_quaternion_theory.py::test_eq_3_44_collides_where_the_obstacle_free_circle_crosses_an_obstacle
    expected: {min: 4, max: 4}

- id: quaternion.fig_3_15_art_converge
  study: quaternion
  where: Theorem 3.2.7, Fig. 3.15b
  statement: With the attractive-repulsive field, the robot reaches the origin from all 7 initial configurations.
  paper: 7 of 7
  unit: fraction of runs with rho < 1 mm
  kind: qualitative
  metric: fig_3_15_art:converged_fraction
  alternatives:
    gradient: fig_3_15_art_gradient:converged_fraction
  band: {min: 1.0}
  band_reason: Starts chosen; predicate from the theorem.
  note: A run ends at a collision, at rho = 1 mm, or after 200 s.
  known_failure:
    cause: dissertation
    route: closed_form
    reason: "In the primary (polar) reading Eq. 3.44 scales v and omega by the same mu = ||grad phi||, so d rho / d beta is free of mu and the path is the obstacle-free path of Eq. 3.28, for k_w = 2 k_v the circle through the origin tangent to the initial heading; the field only sets the speed along it. A start collides exactly when that circle, followed from the start to the origin, crosses an obstacle (or the navigation function's boundary). From the start poses alone this is 4 of the 7 starts, with either field (the circles of the 4 enter an obstacle by 0.04-0.41 m, those of the other 3 keep 0.19-0.50 m of clearance, so the 1 mm contact threshold does not decide it). Reading alpha as the direction of grad phi (the alternative) bends the path only where grad phi is not radial and leaves collisions with both fields. A colliding run ends at contact and the other 3 reach the origin, so 3 of the 7 runs (0.43) converge."
    evidence: tests/test_quaternion_theory.py::test_eq_3_44_collides_where_the_obstacle_free_circle_crosses_an_obstacle
    expected: {min: 0.428, max: 0.429}

- id: quaternion.lemma_3_2_8_invariant_nav
  study: quaternion
  where: Lemma 3.2.8, Eq. 3.51-3.52
  statement: rho / sin(beta) is constant along the trajectories of Eq. 3.45 (navigation function).
  paper: constant
  unit: max relative deviation
  kind: quantitative
  metric: fig_3_15_nav:invariant_max_rel_deviation
  band: {max: 1.0e-6}
  band_reason: Exact by Eq. 3.51 for k_w = 2 k_v; integration at rtol 1e-10 leaves far less than 1e-6.
  note: Computed from the unicycle state (x, y, theta), over each run until it ends.

- id: quaternion.lemma_3_2_8_invariant_art
  study: quaternion
  where: Lemma 3.2.8, Eq. 3.51-3.52
  statement: rho / sin(beta) is constant along the trajectories of Eq. 3.45 (attractive-repulsive field).
  paper: constant
  unit: max relative deviation
  kind: quantitative
  metric: fig_3_15_art:invariant_max_rel_deviation
  band: {max: 1.0e-6}
  band_reason: Exact by Eq. 3.51; integration error only.
  note: Near an obstacle the field's gradient grows without bound, which only speeds the motion along the same path.

- id: quaternion.lyapunov_nonincreasing_nav
  study: quaternion
  where: Eq. 3.48-3.49
  statement: V = rho tan^2(beta/2) is non-increasing along the closed loop (navigation function).
  paper: non-increasing
  unit: largest increase between samples / V(0)
  kind: quantitative
  metric: fig_3_15_nav:v_max_rel_increase
  band: {max: 1.0e-7}
  band_reason: Eq. 3.49 is <= 0 for k_v < 0; a sample-to-sample increase can only be integration error (~1e-10 V).
  note: V computed as rho (1 - cos beta) / (1 + cos beta) from the state.

- id: quaternion.lyapunov_nonincreasing_art
  study: quaternion
  where: Eq. 3.48-3.49
  statement: V = rho tan^2(beta/2) is non-increasing along the closed loop (attractive-repulsive field).
  paper: non-increasing
  unit: largest increase between samples / V(0)
  kind: quantitative
  metric: fig_3_15_art:v_max_rel_increase
  band: {max: 1.0e-7}
  band_reason: Eq. 3.49 <= 0 for k_v < 0; integration error only.
  note: As above.

- id: quaternion.sin_beta_sign_nav
  study: quaternion
  where: Lemma 3.2.8
  statement: sin(beta) never changes sign (navigation function runs).
  paper: never
  unit: sign changes over all runs
  kind: quantitative
  metric: fig_3_15_nav:sin_beta_sign_changes
  band: {equals: 0}
  band_reason: Follows from the invariant rho / sin(beta) with rho > 0; exact.
  note: Counted on the saved samples of every run.

- id: quaternion.sin_beta_sign_art
  study: quaternion
  where: Lemma 3.2.8
  statement: sin(beta) never changes sign (attractive-repulsive runs).
  paper: never
  unit: sign changes over all runs
  kind: quantitative
  metric: fig_3_15_art:sin_beta_sign_changes
  band: {equals: 0}
  band_reason: Exact consequence of the invariant.
  note: Counted on the saved samples of every run.

- id: quaternion.fig_3_16_sim_converge
  study: quaternion
  where: Sec. 3.2.2, Figs 3.16-3.17 (simulated counterpart)
  statement: With k_v = -0.5, k_w = -1.5 (backward) and k_v = 0.5, k_w = 1.5 (forward) the robot is stabilized to the target in both scenarios.
  paper: 4 of 4
  unit: fraction of runs with rho(T) < 1 mm
  kind: target
  metric: fig_3_16_sim:converged_fraction
  band: {min: 1.0}
  band_reason: "A project target, not a dissertation result: the dissertation reports these runs as experiments (quaternion.experiments_position); the simulation and its initial configurations are the project's. Predicate from the text; 1 mm is over three orders below rho0 (1.8 m) and far above rho0 exp(-0.5 x 40 s) = 2e-9 rho0."
  note: A simulation standing in for the experiments; the experiments themselves are claim quaternion.experiments_position.

- id: quaternion.fig_3_16_sim_no_cusps
  study: quaternion
  where: Sec. 3.2.2, Fig. 3.16 ("without oscillations or cusps")
  statement: The trajectories have no cusps (the speed v never changes sign).
  paper: no cusps
  unit: sign changes of v over all runs
  kind: identity
  metric: fig_3_16_sim:v_sign_changes
  band: {equals: 0}
  band_reason: "True by construction: v = k_v rho (Eq. 3.29) with rho = ||x|| >= 0, and rho(t) > 0 at every finite time (Eq. 3.42 is a product of positive factors), so v keeps the sign of k_v in every run whatever the start; the count cannot be nonzero unless the law is mis-implemented. A sanity check, not a reproduction of the experiments' 'no cusps' (quaternion.experiments_position)."
  note: A cusp of a unicycle path needs v to change sign; the metric counts sign changes of k_v rho recomputed from the state.

- id: quaternion.fig_3_18_sim_nav_no_collision
  study: quaternion
  where: Sec. 3.2.2, Fig. 3.18a (simulated counterpart)
  statement: With the navigation function and 6 obstacles inside the 2.5 m boundary, the robot reaches the target without collision.
  paper: 0 collisions
  unit: runs whose clearance reached 1 mm
  kind: target
  metric: fig_3_18_sim_nav:collisions
  band: {equals: 0}
  band_reason: "A project target, not a dissertation result: the dissertation reports Fig. 3.18 as an experiment (quaternion.experiments_avoidance); layout and starts are the project's. Predicate from the text (no run touches an obstacle or the boundary)."
  note: "Two starts, k_v = -0.5, k_w = 2 k_v. Both starts' obstacle-free circles (the path of Eq. 3.44, see the Fig. 3.15 claims) keep 0.18-0.21 m from every obstacle, so the field plays no part in this avoidance."

- id: quaternion.fig_3_18_sim_nav_converge
  study: quaternion
  where: Sec. 3.2.2, Fig. 3.18a (simulated counterpart)
  statement: With the navigation function, the robot converges to the target from every start.
  paper: all
  unit: fraction of runs with rho < 1 mm before the end
  kind: target
  metric: fig_3_18_sim_nav:converged_fraction
  band: {min: 1.0}
  band_reason: "A project target, not a dissertation result: the dissertation reports Fig. 3.18 as an experiment (quaternion.experiments_avoidance); layout and starts are the project's. Predicate from the text; one claim per field so that a failing field cannot hide behind the other."
  note: Converged means rho < 1 mm before the end of the run.

- id: quaternion.fig_3_19_sim_nav_phi_to_zero
  study: quaternion
  where: Sec. 3.2.2, Fig. 3.19 (simulated counterpart, navigation function)
  statement: phi converges to zero as the robot approaches the target (navigation function).
  paper: to zero
  unit: largest phi(T) / phi(0) over the runs
  kind: target
  metric: fig_3_18_sim_nav:phi_final_rel_max
  band: {max: 1.0e-4}
  band_reason: "A project target, not a dissertation result: the dissertation reports Fig. 3.18 as an experiment (quaternion.experiments_avoidance); layout and starts are the project's. Near the goal phi ~ c rho^2, and rho falls from ~2 m to 1 mm, so phi / phi(0) ~ 1e-6 or less; 1e-4 allows for the shape of phi."
  note: "||grad phi|| is in the metrics (mu_final_rel_max) and in Fig. 3.19 (sim); it has no claim (no predicate was written for it before its values were seen)."

- id: quaternion.fig_3_18_sim_art_no_collision
  study: quaternion
  where: Sec. 3.2.2, Fig. 3.18b (simulated counterpart)
  statement: With the attractive-repulsive field and 6 obstacles, the robot reaches the target without collision.
  paper: 0 collisions
  unit: runs whose clearance reached 1 mm
  kind: target
  metric: fig_3_18_sim_art:collisions
  band: {equals: 0}
  band_reason: "A project target, not a dissertation result: the dissertation reports Fig. 3.18 as an experiment (quaternion.experiments_avoidance); layout and starts are the project's. Predicate from the text (no run touches an obstacle)."
  note: "Two starts, k_v = -0.5, k_w = 2 k_v. Both starts' obstacle-free circles (the path of Eq. 3.44, see the Fig. 3.15 claims) keep 0.18-0.21 m from every obstacle, so the field plays no part in this avoidance."

- id: quaternion.fig_3_18_sim_art_converge
  study: quaternion
  where: Sec. 3.2.2, Fig. 3.18b (simulated counterpart)
  statement: With the attractive-repulsive field, the robot converges to the target from every start.
  paper: all
  unit: fraction of runs with rho < 1 mm before the end
  kind: target
  metric: fig_3_18_sim_art:converged_fraction
  band: {min: 1.0}
  band_reason: "A project target, not a dissertation result: the dissertation reports Fig. 3.18 as an experiment (quaternion.experiments_avoidance); layout and starts are the project's. Predicate from the text; one claim per field so that a failing field cannot hide behind the other."
  note: Converged means rho < 1 mm before the end of the run.

- id: quaternion.fig_3_19_sim_art_phi_to_zero
  study: quaternion
  where: Sec. 3.2.2, Fig. 3.19 (simulated counterpart, attractive-repulsive field)
  statement: phi converges to zero as the robot approaches the target (attractive-repulsive field).
  paper: to zero
  unit: largest phi(T) / phi(0) over the runs
  kind: target
  metric: fig_3_18_sim_art:phi_final_rel_max
  band: {max: 1.0e-4}
  band_reason: "A project target, not a dissertation result: the dissertation reports Fig. 3.18 as an experiment (quaternion.experiments_avoidance); layout and starts are the project's. Near the goal phi ~ c rho^2, and rho falls from ~2 m to 1 mm, so phi / phi(0) ~ 1e-6 or less; 1e-4 allows for the shape of phi."
  note: "||grad phi|| is in the metrics (mu_final_rel_max) and in Fig. 3.19 (sim); it has no claim (no predicate was written for it before its values were seen)."

- id: quaternion.experiments_position
  study: quaternion
  where: Sec. 3.2.2, Figs 3.16-3.17
  statement: On a TurtleBot3 Burger the position controller stabilizes the robot smoothly, without oscillations or cusps, in four experiments (two per gain sign).
  paper: 4 experiments
  unit: ""
  kind: not-computational
  note: Physical experiment; the simulated counterpart is fig_3_16_sim / fig_3_17_sim.

- id: quaternion.experiments_avoidance
  study: quaternion
  where: Sec. 3.2.2, Figs 3.18-3.19
  statement: On a TurtleBot3 Burger the obstacle-avoidance controller reaches the target among 6 obstacles with both fields, phi and ||grad phi|| going to zero.
  paper: "2 experiments (6 obstacles, 2.5 m boundary)"
  unit: ""
  kind: not-computational
  note: Physical experiment; the simulated counterpart is fig_3_18_sim / fig_3_19_sim.
# ---------------------------------------------------------------- Sec. 2.2 octopus
# Bands written before the runs (helper commit 5ab52b9); moved here unchanged from paper/pending.

- id: octopus.rmse_line_cm
  study: octopus
  where: Fig. 2.12 caption
  statement: The average tracking RMSE of the line of Eq. 2.63 is 0.032 cm.
  paper: 0.032
  unit: cm
  kind: quantitative
  metric: line:rmse_cm
  band:
    rel: 0.25
  band_reason: The caption's number, in the caption's unit (cm). The RMSE's definition is not given (sampling in time or in arc length, where the window starts, distance to the curve or to the 21 points), so 25 % is allowed for the definition; written before the run under the primary reading (issue 16), the same for all five captions.
  note: 'RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: line:rmse_curve_cm
    caption_unit_0.25_m: line:rmse_per_mean_segment_length
    alpha_0.95_per_segment: alpha_readings:rmse_cm_arm_taper_0.358_n20_line
  readings:
    taper:
      metric: line_taper:rmse_cm
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: dissertation
        route: closed_form
        reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 0.683 cm from the line''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 0.60 cm, over 15 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0273 units against the caption''s 0.032 (alternative caption_unit_0.25_m).'
        evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
        expected:
          min: 0.66
          max: 0.7
    taper_wln:
      metric: line_taper_wln:rmse_cm
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: dissertation
        route: closed_form
        reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 0.683 cm from the line''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 0.60 cm, over 15 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0273 units against the caption''s 0.032 (alternative caption_unit_0.25_m).'
        evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
        expected:
          min: 0.66
          max: 0.7
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 0.683 cm from the line''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 0.60 cm, over 15 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0273 units against the caption''s 0.032 (alternative caption_unit_0.25_m).'
    evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
    expected:
      min: 0.66
      max: 0.7

- id: octopus.rmse_ellipse_cm
  study: octopus
  where: Fig. 2.13 caption
  statement: The average tracking RMSE of the ellipse of Eq. 2.64 is 0.044 cm.
  paper: 0.044
  unit: cm
  kind: quantitative
  metric: ellipse:rmse_cm
  band:
    rel: 0.25
  band_reason: The caption's number, in the caption's unit (cm). The RMSE's definition is not given (sampling in time or in arc length, where the window starts, distance to the curve or to the 21 points), so 25 % is allowed for the definition; written before the run under the primary reading (issue 16), the same for all five captions.
  note: 'RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: ellipse:rmse_curve_cm
    caption_unit_0.25_m: ellipse:rmse_per_mean_segment_length
    alpha_0.95_per_segment: alpha_readings:rmse_cm_arm_taper_0.358_n20_ellipse
  readings:
    taper:
      metric: ellipse_taper:rmse_cm
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists. The RMSE is the start''s distance from the ellipse''s polyline (0.987 m).'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 97.0
          max: 100.5
    taper_wln:
      metric: ellipse_taper_wln:rmse_cm
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: dissertation
        route: closed_form
        reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 1.101 cm from the ellipse''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 1.10 cm, over 20 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0440 units against the caption''s 0.044 (alternative caption_unit_0.25_m).'
        evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
        expected:
          min: 1.07
          max: 1.13
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 1.101 cm from the ellipse''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 1.10 cm, over 20 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0440 units against the caption''s 0.044 (alternative caption_unit_0.25_m).'
    evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
    expected:
      min: 1.07
      max: 1.13

- id: octopus.rmse_sinusoid_cm
  study: octopus
  where: Fig. 2.14 caption
  statement: The average tracking RMSE of the sinusoid of Eq. 2.65 is 0.049 cm.
  paper: 0.049
  unit: cm
  kind: quantitative
  metric: sinusoid:rmse_cm
  band:
    rel: 0.25
  band_reason: The caption's number, in the caption's unit (cm). The RMSE's definition is not given (sampling in time or in arc length, where the window starts, distance to the curve or to the 21 points), so 25 % is allowed for the definition; written before the run under the primary reading (issue 16), the same for all five captions.
  note: 'RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: sinusoid:rmse_curve_cm
    caption_unit_0.25_m: sinusoid:rmse_per_mean_segment_length
    alpha_0.95_per_segment: alpha_readings:rmse_cm_arm_taper_0.358_n20_sinusoid
  readings:
    taper:
      metric: sinusoid_taper:rmse_cm
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: dissertation
        route: closed_form
        reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 1.026 cm from the sinusoid''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 1.03 cm, over 16 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0410 units against the caption''s 0.049 (alternative caption_unit_0.25_m).'
        evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
        expected:
          min: 1.0
          max: 1.06
    taper_wln:
      metric: sinusoid_taper_wln:rmse_cm
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: dissertation
        route: closed_form
        reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 1.026 cm from the sinusoid''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 1.03 cm, over 16 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0410 units against the caption''s 0.049 (alternative caption_unit_0.25_m).'
        evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
        expected:
          min: 1.0
          max: 1.06
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 1.026 cm from the sinusoid''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 1.03 cm, over 16 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0410 units against the caption''s 0.049 (alternative caption_unit_0.25_m).'
    evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
    expected:
      min: 1.0
      max: 1.06

- id: octopus.rmse_reach_cm
  study: octopus
  where: Fig. 2.15 caption
  statement: The average tracking RMSE of the reach of Eq. 2.66 is 0.051 cm.
  paper: 0.051
  unit: cm
  kind: quantitative
  metric: reach:rmse_cm
  band:
    rel: 0.25
  band_reason: The caption's number, in the caption's unit (cm). The RMSE's definition is not given (sampling in time or in arc length, where the window starts, distance to the curve or to the 21 points), so 25 % is allowed for the definition; written before the run under the primary reading (issue 16), the same for all five captions.
  note: 'RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: reach:rmse_curve_cm
    caption_unit_0.25_m: reach:rmse_per_mean_segment_length
    alpha_0.95_per_segment: alpha_readings:rmse_cm_arm_taper_0.358_n20_reach
  readings:
    taper:
      metric: reach_taper:rmse_cm
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists. The RMSE is the start''s distance from the reach''s polyline (0.731 m).'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 71.5
          max: 74.5
    taper_wln:
      metric: reach_taper_wln:rmse_cm
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: dissertation
        route: closed_form
        reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 0.254 cm from the reach''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 0.25 cm, over 3 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0102 units against the caption''s 0.051 (alternative caption_unit_0.25_m).'
        evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
        expected:
          min: 0.24
          max: 0.27
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 0.254 cm from the reach''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 0.25 cm, over 3 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0102 units against the caption''s 0.051 (alternative caption_unit_0.25_m).'
    evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
    expected:
      min: 0.24
      max: 0.27

- id: octopus.rmse_fetch_cm
  study: octopus
  where: Fig. 2.15 caption
  statement: The average tracking RMSE of the fetch of Eq. 2.67 is 0.057 cm.
  paper: 0.057
  unit: cm
  kind: quantitative
  metric: fetch:rmse_cm
  band:
    rel: 0.25
  band_reason: The caption's number, in the caption's unit (cm). The RMSE's definition is not given (sampling in time or in arc length, where the window starts, distance to the curve or to the 21 points), so 25 % is allowed for the definition; written before the run under the primary reading (issue 16), the same for all five captions.
  note: 'RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: fetch:rmse_curve_cm
    caption_unit_0.25_m: fetch:rmse_per_mean_segment_length
    alpha_0.95_per_segment: alpha_readings:rmse_cm_arm_taper_0.358_n20_fetch
  readings:
    taper:
      metric: fetch_taper:rmse_cm
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: dissertation
        route: closed_form
        reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 0.616 cm from the fetch''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 0.62 cm, over 8 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0246 units against the caption''s 0.057 (alternative caption_unit_0.25_m).'
        evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
        expected:
          min: 0.6
          max: 0.64
    taper_wln:
      metric: fetch_taper_wln:rmse_cm
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: dissertation
        route: closed_form
        reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 0.616 cm from the fetch''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 0.62 cm, over 8 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0246 units against the caption''s 0.057 (alternative caption_unit_0.25_m).'
        evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
        expected:
          min: 0.6
          max: 0.64
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'Eq. 2.58 switches when the tip enters the gamma = 5 cm ball of each point and Eq. 2.60 drives it along the straight chord, so the tip path is set by the reference, m and gamma alone (any arm that reaches the points runs it). In closed form the chord path is 0.616 cm from the fetch''s polyline of P (polyline = curve on the line: 0.672 cm integrated, 0.601 cm sampled in time, 0.683 cm sampled every 5 mm as here), and the tracking error over time never falls below gamma = 5 cm: every definition gives at least 0.62 cm, over 8 times the top of the band. Read in units of 0.25 m (5 m = 20 units, as the text''s 0.285 % = 0.057 / 20 suggests) the chord path is 0.0246 units against the caption''s 0.057 (alternative caption_unit_0.25_m).'
    evidence: tests/test_octopus_theory.py::test_caption_cm_values_lie_below_the_chord_geometry_floor_under_every_rmse_definition
    expected:
      min: 0.6
      max: 0.64

- id: octopus.rmse_line
  study: octopus
  where: Sec. 2.2 (opening), Sec. 2.2.3
  statement: The tip tracks the line of Eq. 2.63 with an average RMSE below 0.3 % of the initial length (the text's bound).
  paper: 0.3
  unit: '% of the 5 m initial length'
  kind: qualitative
  metric: line:rmse_percent_of_length
  band:
    max: 0.3
  band_reason: 'The text''s own bound: "average root-mean-square errors that are less than 0.3 % of the robot''s initial length" (Sec. 2.2). The captions'' numbers are separate claims (octopus.rmse_*_cm).'
  note: 'RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: line:rmse_curve_percent_of_length
    alpha_0.95_per_segment: alpha_readings:rmse_percent_of_length_arm_taper_0.358_n20_line
  readings:
    taper:
      metric: line_taper:rmse_percent_of_length
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: line_taper_wln:rmse_percent_of_length
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.rmse_ellipse
  study: octopus
  where: Sec. 2.2 (opening), Sec. 2.2.3
  statement: The tip tracks the ellipse of Eq. 2.64 with an average RMSE below 0.3 % of the initial length (the text's bound).
  paper: 0.3
  unit: '% of the 5 m initial length'
  kind: qualitative
  metric: ellipse:rmse_percent_of_length
  band:
    max: 0.3
  band_reason: 'The text''s own bound: "average root-mean-square errors that are less than 0.3 % of the robot''s initial length" (Sec. 2.2). The captions'' numbers are separate claims (octopus.rmse_*_cm).'
  note: 'RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: ellipse:rmse_curve_percent_of_length
    alpha_0.95_per_segment: alpha_readings:rmse_percent_of_length_arm_taper_0.358_n20_ellipse
  readings:
    taper:
      metric: ellipse_taper:rmse_percent_of_length
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 19.4
          max: 20.1
    taper_wln:
      metric: ellipse_taper_wln:rmse_percent_of_length
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.rmse_sinusoid
  study: octopus
  where: Sec. 2.2 (opening), Sec. 2.2.3
  statement: The tip tracks the sinusoid of Eq. 2.65 with an average RMSE below 0.3 % of the initial length (the text's bound).
  paper: 0.3
  unit: '% of the 5 m initial length'
  kind: qualitative
  metric: sinusoid:rmse_percent_of_length
  band:
    max: 0.3
  band_reason: 'The text''s own bound: "average root-mean-square errors that are less than 0.3 % of the robot''s initial length" (Sec. 2.2). The captions'' numbers are separate claims (octopus.rmse_*_cm).'
  note: 'RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: sinusoid:rmse_curve_percent_of_length
    alpha_0.95_per_segment: alpha_readings:rmse_percent_of_length_arm_taper_0.358_n20_sinusoid
  readings:
    taper:
      metric: sinusoid_taper:rmse_percent_of_length
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: sinusoid_taper_wln:rmse_percent_of_length
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.rmse_reach
  study: octopus
  where: Sec. 2.2 (opening), Sec. 2.2.3
  statement: The tip tracks the reach of Eq. 2.66 with an average RMSE below 0.3 % of the initial length (the text's bound).
  paper: 0.3
  unit: '% of the 5 m initial length'
  kind: qualitative
  metric: reach:rmse_percent_of_length
  band:
    max: 0.3
  band_reason: 'The text''s own bound: "average root-mean-square errors that are less than 0.3 % of the robot''s initial length" (Sec. 2.2). The captions'' numbers are separate claims (octopus.rmse_*_cm).'
  note: 'RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: reach:rmse_curve_percent_of_length
    alpha_0.95_per_segment: alpha_readings:rmse_percent_of_length_arm_taper_0.358_n20_reach
  readings:
    taper:
      metric: reach_taper:rmse_percent_of_length
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 14.3
          max: 14.9
    taper_wln:
      metric: reach_taper_wln:rmse_percent_of_length
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.rmse_fetch
  study: octopus
  where: Sec. 2.2 (opening), Sec. 2.2.3
  statement: The tip tracks the fetch of Eq. 2.67 with an average RMSE below 0.3 % of the initial length (the text's bound).
  paper: 0.3
  unit: '% of the 5 m initial length'
  kind: qualitative
  metric: fetch:rmse_percent_of_length
  band:
    max: 0.3
  band_reason: 'The text''s own bound: "average root-mean-square errors that are less than 0.3 % of the robot''s initial length" (Sec. 2.2). The captions'' numbers are separate claims (octopus.rmse_*_cm).'
  note: 'RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: fetch:rmse_curve_percent_of_length
    alpha_0.95_per_segment: alpha_readings:rmse_percent_of_length_arm_taper_0.358_n20_fetch
  readings:
    taper:
      metric: fetch_taper:rmse_percent_of_length
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: fetch_taper_wln:rmse_percent_of_length
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.rmse_max_percent
  study: octopus
  where: Sec. 2.2.3
  statement: The average RMSEs of the five references are at most about 0.285 % of the initial length.
  paper: 0.285
  unit: '% of the 5 m initial length'
  kind: quantitative
  metric: max({line:rmse_percent_of_length}, {ellipse:rmse_percent_of_length}, {sinusoid:rmse_percent_of_length}, {reach:rmse_percent_of_length}, {fetch:rmse_percent_of_length})
  band:
    rel: 0.25
  band_reason: The text's number for the largest of the five RMSEs, as a number; 25 % for the unstated RMSE definition, as for the captions; written before the run (issue 16).
  note: 'Largest of the five RMSEs in % of 5 m; RMSE of the tip path from its entry into the ball of the start point to the end, sampled every 5 mm of arc length, distance to the polyline of the 21 points of P (primary reading of the reference, issue 26: Figs 2.12b-2.15c plot the 21 points; the curve is the alternative distance_to_curve); gamma = 0.05 m; primary reading of alpha: per segment, 0.095 in each of 20 identical segments (errata, issue 26). A run that stops early (a segment collapses) is measured over the path it ran.'
  alternatives:
    distance_to_curve: max({line:rmse_curve_percent_of_length}, {ellipse:rmse_curve_percent_of_length}, {sinusoid:rmse_curve_percent_of_length}, {reach:rmse_curve_percent_of_length}, {fetch:rmse_curve_percent_of_length})
    alpha_0.95_per_segment: max({alpha_readings:rmse_percent_of_length_arm_taper_0.358_n20_line}, {alpha_readings:rmse_percent_of_length_arm_taper_0.358_n20_ellipse}, {alpha_readings:rmse_percent_of_length_arm_taper_0.358_n20_sinusoid}, {alpha_readings:rmse_percent_of_length_arm_taper_0.358_n20_reach}, {alpha_readings:rmse_percent_of_length_arm_taper_0.358_n20_fetch})
  readings:
    taper:
      metric: max({line_taper:rmse_percent_of_length}, {ellipse_taper:rmse_percent_of_length}, {sinusoid_taper:rmse_percent_of_length}, {reach_taper:rmse_percent_of_length}, {fetch_taper:rmse_percent_of_length})
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'The largest of the five is the ellipse run''s, which stops at the start: Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 19.4
          max: 20.1
    taper_wln:
      metric: max({line_taper_wln:rmse_percent_of_length}, {ellipse_taper_wln:rmse_percent_of_length}, {sinusoid_taper_wln:rmse_percent_of_length}, {reach_taper_wln:rmse_percent_of_length}, {fetch_taper_wln:rmse_percent_of_length})
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.segment_lengths_increase
  study: octopus
  where: Sec. 2.2.3, Eq. 2.43
  statement: Since the volume is shared equally and the radii decrease from base to tip, the lengths of the segments (Eq. 2.43) increase from the base (1st segment) to the tip (N-th segment).
  paper: increase from base to tip
  unit: smallest ratio ||p_(i+1)|| / ||p_i|| of the initial arm
  kind: qualitative
  metric: min({line:length_ratio_min_initial}, {ellipse:length_ratio_min_initial}, {sinusoid:length_ratio_min_initial}, {reach:length_ratio_min_initial}, {fetch:length_ratio_min_initial})
  band:
    min: 1.001
  band_reason: Lengths increase when every consecutive ratio exceeds 1; 1.001 separates a real increase from equal segments (ratio 1 to rounding). Decided by the reading of alpha (a qualitative claim since issue 26, an identity of the taper reading before), equal segments under the per-segment primary and 1.265 under the taper by construction; band unchanged.
  note: Initial arm of the five runs (N = 20), per-segment primary (errata, issue 26). The same ratio along the runs is octopus.segment_lengths_increase_along_runs.
  alternatives:
    alpha_0.95_per_segment: min({alpha_readings:length_ratio_min_initial_arm_taper_0.358_n20_line}, {alpha_readings:length_ratio_min_initial_arm_taper_0.358_n20_ellipse}, {alpha_readings:length_ratio_min_initial_arm_taper_0.358_n20_sinusoid}, {alpha_readings:length_ratio_min_initial_arm_taper_0.358_n20_reach}, {alpha_readings:length_ratio_min_initial_arm_taper_0.358_n20_fetch})
  readings:
    taper:
      metric: min({line_taper:length_ratio_min_initial}, {ellipse_taper:length_ratio_min_initial}, {sinusoid_taper:length_ratio_min_initial}, {reach_taper:length_ratio_min_initial}, {fetch_taper:length_ratio_min_initial})
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: min({line_taper_wln:length_ratio_min_initial}, {ellipse_taper_wln:length_ratio_min_initial}, {sinusoid_taper_wln:length_ratio_min_initial}, {reach_taper_wln:length_ratio_min_initial}, {fetch_taper_wln:length_ratio_min_initial})
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
  known_failure:
    cause: reproduction
    choice: reading
    reason: 'The per-segment primary (issue 26, by the rule) has 20 identical segments, so the initial lengths are equal (every ratio 1): the text''s remark that the lengths increase from base to tip holds only under the whole-arm taper (reading row taper, 1.265 by construction). The text contradicts itself here (errata); both readings are shown.'
    evidence: tests/test_octopus_simulation.py::test_primary_reading_is_per_segment_alpha_with_identical_segments
    expected:
      min: 0.999
      max: 1.001

- id: octopus.segment_lengths_increase_along_runs
  study: octopus
  where: Sec. 2.2.3, Eq. 2.43-2.44
  statement: The segments keep lengths that increase from base to tip while they keep their equal volumes throughout each simulation.
  paper: increase from base to tip
  unit: smallest ratio ||p_(i+1)|| / ||p_i|| over segments, samples and runs
  kind: target
  metric: min({line:length_ratio_min}, {ellipse:length_ratio_min}, {sinusoid:length_ratio_min}, {reach:length_ratio_min}, {fetch:length_ratio_min})
  band:
    min: 1.001
  band_reason: The text's reason for the increase (radii decreasing from base to tip to keep equal volumes) holds at every time, so the ordering is checked at every stored sample of the five runs; 1.001 as for the initial arm; written before the run (issue 16).
  note: Worst (smallest) over the five runs; each run's value is its metric length_ratio_min.
  alternatives:
    alpha_0.95_per_segment: min({alpha_readings:length_ratio_min_arm_taper_0.358_n20_line}, {alpha_readings:length_ratio_min_arm_taper_0.358_n20_ellipse}, {alpha_readings:length_ratio_min_arm_taper_0.358_n20_sinusoid}, {alpha_readings:length_ratio_min_arm_taper_0.358_n20_reach}, {alpha_readings:length_ratio_min_arm_taper_0.358_n20_fetch})
  repaired_by: [octopus.segment_lengths_increase@taper]
  readings:
    taper:
      metric: min({line_taper:length_ratio_min}, {ellipse_taper:length_ratio_min}, {sinusoid_taper:length_ratio_min}, {reach_taper:length_ratio_min}, {fetch_taper:length_ratio_min})
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'Nothing in the text: the order along the runs is our generalisation (a target); the text''s literal statement is on the initial arm.'
        reason: 'The least-norm rates of Eq. 2.54 lengthen the flat base segments of the taper fastest, so the lengths equalize and the smallest ratio of consecutive lengths comes within 1 % of 1.'
        evidence: tests/test_octopus_theory.py::test_the_flat_base_segments_elongate_most_and_the_length_order_is_lost
        expected:
          min: 0.99
          max: 1.001
    taper_wln:
      metric: min({line_taper_wln:length_ratio_min}, {ellipse_taper_wln:length_ratio_min}, {sinusoid_taper_wln:length_ratio_min}, {reach_taper_wln:length_ratio_min}, {fetch_taper_wln:length_ratio_min})
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: undecided
        settle: 'Nothing in the text: the order along the runs is our generalisation (a target); the text''s literal statement is on the initial arm.'
        reason: 'The weighted least norm spares the flat base segments by lowering them less than Eq. 2.54 would, yet the reach and ellipse runs bring segment 1 to a few per cent of its neighbour''s length (ratio 0.03-0.05).'
        evidence: tests/test_octopus_theory.py::test_the_flat_base_segments_elongate_most_and_the_length_order_is_lost
        expected:
          min: 0.02
          max: 0.06
  known_failure:
    cause: reproduction
    choice: reading
    reason: 'Our generalisation (a target since issue 26): the text states the order of the initial lengths, not along the runs. The per-segment primary starts with equal lengths (ratio 1) and Eq. 2.54 moves them by under 0.4 %; the text''s literal sentence is octopus.segment_lengths_increase, which the taper satisfies.'
    evidence: tests/test_octopus_theory.py::test_the_flat_base_segments_elongate_most_and_the_length_order_is_lost
    expected:
      min: 0.99
      max: 1.0

- id: octopus.volume_constant
  study: octopus
  where: Eq. 2.43-2.44
  statement: Every segment keeps its volume while it elongates or shortens, on all five trajectories.
  paper: exact
  unit: largest over the five runs of the max relative volume deviation
  kind: identity
  metric: max({line:volume_max_rel_deviation}, {ellipse:volume_max_rel_deviation}, {sinusoid:volume_max_rel_deviation}, {reach:volume_max_rel_deviation}, {fetch:volume_max_rel_deviation})
  band:
    max: 1.0e-12
  band_reason: The base radius follows Eq. 2.44 from the current length, so Eq. 2.43 returns s_i up to rounding (1e-16 per segment); true by construction of the model, a sanity check.
  note: max over time and segments of |s_i(t)/s_i - 1|, worst of the five references.
  readings:
    taper:
      metric: max({line_taper:volume_max_rel_deviation}, {ellipse_taper:volume_max_rel_deviation}, {sinusoid_taper:volume_max_rel_deviation}, {reach_taper:volume_max_rel_deviation}, {fetch_taper:volume_max_rel_deviation})
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: max({line_taper_wln:volume_max_rel_deviation}, {ellipse_taper_wln:volume_max_rel_deviation}, {sinusoid_taper_wln:volume_max_rel_deviation}, {reach_taper_wln:volume_max_rel_deviation}, {fetch_taper_wln:volume_max_rel_deviation})
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.closed_loop_exponential
  study: octopus
  where: Eq. 2.56, 2.60
  statement: Between switches the tip error follows E(t) = E(t_i) exp(-K (t - t_i)) (J_v has full row rank).
  paper: exact
  unit: largest over the five runs of max ||E - E_ti e^(-K tau)|| / ||E_ti||
  kind: quantitative
  metric: max({line:closed_loop_max_rel_deviation}, {ellipse:closed_loop_max_rel_deviation}, {sinusoid:closed_loop_max_rel_deviation}, {reach:closed_loop_max_rel_deviation}, {fetch:closed_loop_max_rel_deviation})
  band:
    max: 1.0e-06
  band_reason: Exact by Eq. 2.54-2.56 whenever J_v J_v^T is invertible; the pose integration (DOP853, rtol 1e-10) adds only integration error, far below 1e-6.
  note: The tip is recomputed from the integrated segment poses by Eq. 2.45; the vector error, not only its norm, is compared. The poses move by the twists of the commanded leg rates; those rates are not the time derivative of the Eq. 2.40 leg lengths (Eq. 2.44 vs 2.48, errata), which leaves the tip unaffected.
  readings:
    taper:
      metric: max({line_taper:closed_loop_max_rel_deviation}, {ellipse_taper:closed_loop_max_rel_deviation}, {sinusoid_taper:closed_loop_max_rel_deviation}, {reach_taper:closed_loop_max_rel_deviation}, {fetch_taper:closed_loop_max_rel_deviation})
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: max({line_taper_wln:closed_loop_max_rel_deviation}, {ellipse_taper_wln:closed_loop_max_rel_deviation}, {sinusoid_taper_wln:closed_loop_max_rel_deviation}, {reach_taper_wln:closed_loop_max_rel_deviation}, {fetch_taper_wln:closed_loop_max_rel_deviation})
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.dwell_time
  study: octopus
  where: Eq. 2.62
  statement: The tip enters each gamma-ball after the dwell time T_i = -(1/K) log(gamma / ||E_ti||).
  paper: exact
  unit: largest over the line, sinusoid and fetch runs of the max relative error
  kind: quantitative
  metric: max({line:dwell_max_rel_error}, {sinusoid:dwell_max_rel_error}, {fetch:dwell_max_rel_error})
  band:
    max: 1.0e-06
  band_reason: Exact by Eq. 2.61; the switching event is located by the solver to far better than 1e-6.
  note: 'Switching by event detection on ||E|| = gamma. Over the runs that complete a switching interval: the ellipse and reach runs stop in their first interval (collapse, see their points claims), where no dwell time exists (their metric is null).'
  readings:
    taper:
      metric: max({line_taper:dwell_max_rel_error}, {sinusoid_taper:dwell_max_rel_error}, {fetch_taper:dwell_max_rel_error})
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: max({line_taper_wln:dwell_max_rel_error}, {sinusoid_taper_wln:dwell_max_rel_error}, {fetch_taper_wln:dwell_max_rel_error})
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.line_all_points_reached
  study: octopus
  where: Eq. 2.58, Sec. 2.2.3, Fig. 2.12
  statement: Tracking the line, the tip enters the gamma-ball of all 21 points (no singular Jacobian, no collapsed segment, no late switch).
  paper: all 21
  unit: points reached
  kind: qualitative
  metric: line:points_reached
  band:
    equals: 21
  band_reason: Eq. 2.56 guarantees each switch while J_v has full row rank; a singular Jacobian or a collapsed segment stops a run and is reported. One claim per reference (issue 16).
  note: m = 21 points (Sec. 2.2.3).
  alternatives:
    alpha_0.95_per_segment: alpha_readings:points_reached_arm_taper_0.358_n20_line
  readings:
    taper:
      metric: line_taper:points_reached
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: line_taper_wln:points_reached
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.ellipse_all_points_reached
  study: octopus
  where: Eq. 2.58, Sec. 2.2.3, Fig. 2.13
  statement: Tracking the ellipse, the tip enters the gamma-ball of all 21 points (no singular Jacobian, no collapsed segment, no late switch).
  paper: all 21
  unit: points reached
  kind: qualitative
  metric: ellipse:points_reached
  band:
    equals: 21
  band_reason: Eq. 2.56 guarantees each switch while J_v has full row rank; a singular Jacobian or a collapsed segment stops a run and is reported. One claim per reference (issue 16).
  note: m = 21 points (Sec. 2.2.3).
  alternatives:
    alpha_0.95_per_segment: alpha_readings:points_reached_arm_taper_0.358_n20_ellipse
  readings:
    taper:
      metric: ellipse_taper:points_reached
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0
          max: 0
    taper_wln:
      metric: ellipse_taper_wln:points_reached
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.sinusoid_all_points_reached
  study: octopus
  where: Eq. 2.58, Sec. 2.2.3, Fig. 2.14
  statement: Tracking the sinusoid, the tip enters the gamma-ball of all 21 points (no singular Jacobian, no collapsed segment, no late switch).
  paper: all 21
  unit: points reached
  kind: qualitative
  metric: sinusoid:points_reached
  band:
    equals: 21
  band_reason: Eq. 2.56 guarantees each switch while J_v has full row rank; a singular Jacobian or a collapsed segment stops a run and is reported. One claim per reference (issue 16).
  note: m = 21 points (Sec. 2.2.3).
  alternatives:
    alpha_0.95_per_segment: alpha_readings:points_reached_arm_taper_0.358_n20_sinusoid
  readings:
    taper:
      metric: sinusoid_taper:points_reached
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: sinusoid_taper_wln:points_reached
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.reach_all_points_reached
  study: octopus
  where: Eq. 2.58, Sec. 2.2.3, Fig. 2.15
  statement: Tracking the reach, the tip enters the gamma-ball of all 21 points (no singular Jacobian, no collapsed segment, no late switch).
  paper: all 21
  unit: points reached
  kind: qualitative
  metric: reach:points_reached
  band:
    equals: 21
  band_reason: Eq. 2.56 guarantees each switch while J_v has full row rank; a singular Jacobian or a collapsed segment stops a run and is reported. One claim per reference (issue 16).
  note: m = 21 points (Sec. 2.2.3).
  alternatives:
    alpha_0.95_per_segment: alpha_readings:points_reached_arm_taper_0.358_n20_reach
  readings:
    taper:
      metric: reach_taper:points_reached
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0
          max: 0
    taper_wln:
      metric: reach_taper_wln:points_reached
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.fetch_all_points_reached
  study: octopus
  where: Eq. 2.58, Sec. 2.2.3, Fig. 2.15
  statement: Tracking the fetch, the tip enters the gamma-ball of all 21 points (no singular Jacobian, no collapsed segment, no late switch).
  paper: all 21
  unit: points reached
  kind: qualitative
  metric: fetch:points_reached
  band:
    equals: 21
  band_reason: Eq. 2.56 guarantees each switch while J_v has full row rank; a singular Jacobian or a collapsed segment stops a run and is reported. One claim per reference (issue 16).
  note: m = 21 points (Sec. 2.2.3).
  alternatives:
    alpha_0.95_per_segment: alpha_readings:points_reached_arm_taper_0.358_n20_fetch
  readings:
    taper:
      metric: fetch_taper:points_reached
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: fetch_taper_wln:points_reached
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.line_bending
  study: octopus
  where: Sec. 2.2.3, Fig. 2.12a
  statement: Tracking the line requires bending.
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: line:bending_max_deg
  band:
    min: 10.0
  band_reason: The text names the motion but gives no magnitude. The angle between the base normal and the tip normal exceeds 10 deg at some time; decided before the first runs.
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:bending_max_deg_arm_taper_0.358_n20_line
  readings:
    taper:
      metric: line_taper:bending_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: line_taper_wln:bending_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.line_elongation
  study: octopus
  where: Sec. 2.2.3, Fig. 2.12a
  statement: Tracking the line requires elongation.
  paper: 'yes'
  unit: fraction of the initial length
  kind: qualitative
  metric: line:elongation_fraction
  band:
    min: 0.01
  band_reason: The text names the motion but gives no magnitude. The total length (sum of the segment lengths ||p_i||) exceeds the initial 5 m by at least 1 % (5 cm) at some time; decided before the first runs.
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:elongation_fraction_arm_taper_0.358_n20_line
  readings:
    taper:
      metric: line_taper:elongation_fraction
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: line_taper_wln:elongation_fraction
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.line_twisting
  study: octopus
  where: Sec. 2.2.3, Fig. 2.12a
  statement: Tracking the line requires twisting.
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: line:twist_max_deg
  band:
    min: 0.001
  band_reason: 'The text names twisting (torsion about a segment''s Z_a axis, Sec. 2.2.1) but gives no magnitude, and no figure shows torsion (the snapshots draw the backbone), so no physical threshold can be read from it; the reading the text supports is that the segments twist at all. The floor is numerical: DOP853 at rtol 1e-10 keeps the unit quaternions to about 1e-10, about 1e-8 deg of spurious torsion per step and 1e-5 deg over some 1e3 steps; 0.001 deg is 100 times above that, while a planar or symmetric motion (no torsion by symmetry) still fails. Replaces the earlier 1 deg, which had no basis (issue 16); written before the runs under the primary reading.'
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:twist_max_deg_arm_taper_0.358_n20_line
  readings:
    taper:
      metric: line_taper:twist_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: line_taper_wln:twist_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.line_twisting_whole_arm
  study: octopus
  where: Sec. 2.2.3, Fig. 2.12a
  statement: Tracking the line requires twisting, judged like bending, on the arm as a whole (issue 26).
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: line:total_twist_max_deg
  band:
    min: 10.0
  band_reason: 'Written in issue 26 from the text, before any run under the per-segment primary and before looking at any run''s whole-arm torsion (metric total_twist_max_deg); the per-segment torsion maxima of the earlier taper runs (0.33 deg on the line, 1.07 deg on an earlier reach) were known. The text gives no magnitude; it says the robot "exhibits" twisting in the snapshots of Figs 2.12a-2.15a, as it exhibits bending there. So twisting is judged as bending is (octopus.line_bending, 10 deg pre-registered before the first runs): on the arm as a whole, the tip frame turned by at least 10 deg about the arm''s axis, i.e. the sum of the segments'' relative torsions (swing-twist decomposition about each segment''s Z_a) reaches 10 deg at some time. A torsion of tenths of a degree could not be seen in any snapshot. The older octopus.line_twisting (0.001 deg, set after results were seen, errata) is kept beside it unchanged.'
  note: Measured along the whole run (approach included) from the integrated poses; the sum over the segments of their relative torsion, largest in magnitude over time.
  readings:
    taper:
      metric: line_taper:total_twist_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The magnitude of twisting the text means for the line (its snapshots draw the backbone only); by the text''s words alone any torsion is twisting, and octopus.line_twisting (0.001 deg) holds under every reading.'
        reason: 'The segments twist (above the 0.001-deg floor) but the arm as a whole turns by under 2 deg about its axis tracking the line (taper: 0.37 deg); the stated criterion is 10 deg.'
        evidence: tests/test_octopus_theory.py::test_the_line_run_twists_little_under_every_reading
        expected:
          min: 0.3
          max: 0.45
    taper_wln:
      metric: line_taper_wln:total_twist_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: undecided
        settle: 'The magnitude of twisting the text means for the line (its snapshots draw the backbone only); by the text''s words alone any torsion is twisting, and octopus.line_twisting (0.001 deg) holds under every reading.'
        reason: 'The segments twist (above the 0.001-deg floor) but the arm as a whole turns by under 2 deg about its axis tracking the line (taper, weighted least norm: 0.37 deg); the stated criterion is 10 deg.'
        evidence: tests/test_octopus_theory.py::test_the_line_run_twists_little_under_every_reading
        expected:
          min: 0.3
          max: 0.45
  known_failure:
    cause: undecided
    settle: 'The magnitude of twisting the text means for the line (its snapshots draw the backbone only); by the text''s words alone any torsion is twisting, and octopus.line_twisting (0.001 deg) holds under every reading.'
    reason: 'The segments twist (above the 0.001-deg floor) but the arm as a whole turns by under 2 deg about its axis tracking the line (per-segment: 1.56 deg); the stated criterion is 10 deg.'
    evidence: tests/test_octopus_theory.py::test_the_line_run_twists_little_under_every_reading
    expected:
      min: 1.0
      max: 2.0

- id: octopus.ellipse_shortening
  study: octopus
  where: Sec. 2.2.3, Fig. 2.13a
  statement: Tracking the ellipse requires shortening.
  paper: 'yes'
  unit: fraction of the initial length
  kind: qualitative
  metric: ellipse:shortening_fraction
  band:
    min: 0.01
  band_reason: The text names the motion but gives no magnitude. The total length falls at least 1 % (5 cm) below the initial 5 m at some time; decided before the first runs.
  note: 'Measured along the whole run (approach included) from the integrated poses. Primary reading: the total length (pre-registered); the largest shortening of a single segment below its initial length is the alternative reading.'
  alternatives:
    largest_shortening_of_one_segment: ellipse:segment_shortening_max
    alpha_0.95_per_segment: alpha_readings:shortening_fraction_arm_taper_0.358_n20_ellipse
  readings:
    taper:
      metric: ellipse_taper:shortening_fraction
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists. The total length falls by segment 1''s 1.2 cm and part of segment 2''s: 0.24-0.54 % of 5 m.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0.0024
          max: 0.0054
    taper_wln:
      metric: ellipse_taper_wln:shortening_fraction
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
  known_failure:
    cause: undecided
    settle: 'The size of shortening the text means, or the author''s runs: with the text''s Eq. 2.54 neither reading of alpha shortens the arm by 1 % of 5 m (it reaches nearer points by bending); only the weighted least norm under the taper does, on the ellipse and the reach, whose first points lie below the start.'
    reason: 'With Eq. 2.54 the total length never falls 1 % below 5 m on this run: the least-norm rates lengthen the arm and bring the tip toward the base by bending (per-segment arm).'
    evidence: tests/test_octopus_theory.py::test_no_segment_ever_shortens_on_the_runs_that_reach_every_point
    expected:
      min: 0.001
      max: 0.004

- id: octopus.ellipse_twisting
  study: octopus
  where: Sec. 2.2.3, Fig. 2.13a
  statement: Tracking the ellipse requires twisting.
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: ellipse:twist_max_deg
  band:
    min: 0.001
  band_reason: 'The text names twisting (torsion about a segment''s Z_a axis, Sec. 2.2.1) but gives no magnitude, and no figure shows torsion (the snapshots draw the backbone), so no physical threshold can be read from it; the reading the text supports is that the segments twist at all. The floor is numerical: DOP853 at rtol 1e-10 keeps the unit quaternions to about 1e-10, about 1e-8 deg of spurious torsion per step and 1e-5 deg over some 1e3 steps; 0.001 deg is 100 times above that, while a planar or symmetric motion (no torsion by symmetry) still fails. Replaces the earlier 1 deg, which had no basis (issue 16); written before the runs under the primary reading.'
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:twist_max_deg_arm_taper_0.358_n20_ellipse
  readings:
    taper:
      metric: ellipse_taper:twist_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0
          max: 0.001
    taper_wln:
      metric: ellipse_taper_wln:twist_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.ellipse_twisting_whole_arm
  study: octopus
  where: Sec. 2.2.3, Fig. 2.13a
  statement: Tracking the ellipse requires twisting, judged like bending, on the arm as a whole (issue 26).
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: ellipse:total_twist_max_deg
  band:
    min: 10.0
  band_reason: 'Written in issue 26 from the text, before any run under the per-segment primary and before looking at any run''s whole-arm torsion (metric total_twist_max_deg); the per-segment torsion maxima of the earlier taper runs (0.33 deg on the line, 1.07 deg on an earlier reach) were known. The text gives no magnitude; it says the robot "exhibits" twisting in the snapshots of Figs 2.12a-2.15a, as it exhibits bending there. So twisting is judged as bending is (octopus.ellipse_bending, 10 deg pre-registered before the first runs): on the arm as a whole, the tip frame turned by at least 10 deg about the arm''s axis, i.e. the sum of the segments'' relative torsions (swing-twist decomposition about each segment''s Z_a) reaches 10 deg at some time. A torsion of tenths of a degree could not be seen in any snapshot. The older octopus.ellipse_twisting (0.001 deg, set after results were seen, errata) is kept beside it unchanged.'
  note: Measured along the whole run (approach included) from the integrated poses; the sum over the segments of their relative torsion, largest in magnitude over time.
  readings:
    taper:
      metric: ellipse_taper:total_twist_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0
          max: 0.001
    taper_wln:
      metric: ellipse_taper_wln:total_twist_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.ellipse_bending
  study: octopus
  where: Sec. 2.2.3, Fig. 2.13a
  statement: Tracking the ellipse requires bending.
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: ellipse:bending_max_deg
  band:
    min: 10.0
  band_reason: The text names the motion but gives no magnitude. The angle between the base normal and the tip normal exceeds 10 deg at some time; decided before the first runs.
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:bending_max_deg_arm_taper_0.358_n20_ellipse
  readings:
    taper:
      metric: ellipse_taper:bending_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0
          max: 1
    taper_wln:
      metric: ellipse_taper_wln:bending_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.sinusoid_bending
  study: octopus
  where: Sec. 2.2.3, Fig. 2.14a
  statement: Tracking the sinusoid requires bending.
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: sinusoid:bending_max_deg
  band:
    min: 10.0
  band_reason: The text names the motion but gives no magnitude. The angle between the base normal and the tip normal exceeds 10 deg at some time; decided before the first runs.
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:bending_max_deg_arm_taper_0.358_n20_sinusoid
  readings:
    taper:
      metric: sinusoid_taper:bending_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: sinusoid_taper_wln:bending_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.sinusoid_elongation
  study: octopus
  where: Sec. 2.2.3, Fig. 2.14a
  statement: Tracking the sinusoid requires elongation.
  paper: 'yes'
  unit: fraction of the initial length
  kind: qualitative
  metric: sinusoid:elongation_fraction
  band:
    min: 0.01
  band_reason: The text names the motion but gives no magnitude. The total length (sum of the segment lengths ||p_i||) exceeds the initial 5 m by at least 1 % (5 cm) at some time; decided before the first runs.
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:elongation_fraction_arm_taper_0.358_n20_sinusoid
  readings:
    taper:
      metric: sinusoid_taper:elongation_fraction
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: sinusoid_taper_wln:elongation_fraction
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.sinusoid_shortening
  study: octopus
  where: Sec. 2.2.3, Fig. 2.14a
  statement: Tracking the sinusoid requires shortening.
  paper: 'yes'
  unit: fraction of the initial length
  kind: qualitative
  metric: sinusoid:shortening_fraction
  band:
    min: 0.01
  band_reason: The text names the motion but gives no magnitude. The total length falls at least 1 % (5 cm) below the initial 5 m at some time; decided before the first runs.
  note: 'Measured along the whole run (approach included) from the integrated poses. Primary reading: the total length (pre-registered); the largest shortening of a single segment below its initial length is the alternative reading.'
  alternatives:
    largest_shortening_of_one_segment: sinusoid:segment_shortening_max
    alpha_0.95_per_segment: alpha_readings:shortening_fraction_arm_taper_0.358_n20_sinusoid
  readings:
    taper:
      metric: sinusoid_taper:shortening_fraction
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The size of shortening the text means, or the author''s runs: with the text''s Eq. 2.54 neither reading of alpha shortens the arm by 1 % of 5 m (it reaches nearer points by bending); only the weighted least norm under the taper does, on the ellipse and the reach, whose first points lie below the start.'
        reason: 'With Eq. 2.54 the total length never falls 1 % below 5 m on this run: the least-norm rates lengthen the arm and bring the tip toward the base by bending (taper).'
        evidence: tests/test_octopus_theory.py::test_no_segment_ever_shortens_on_the_runs_that_reach_every_point
        expected:
          min: 0
          max: 0.001
    taper_wln:
      metric: sinusoid_taper_wln:shortening_fraction
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: undecided
        settle: 'The size of shortening the text means, or the author''s runs: with the text''s Eq. 2.54 neither reading of alpha shortens the arm by 1 % of 5 m (it reaches nearer points by bending); only the weighted least norm under the taper does, on the ellipse and the reach, whose first points lie below the start.'
        reason: 'With Eq. 2.54 the total length never falls 1 % below 5 m on this run: the least-norm rates lengthen the arm and bring the tip toward the base by bending (taper, weighted least norm: on the sinusoid and the fetch it spends the redundancy the same way).'
        evidence: tests/test_octopus_theory.py::test_no_segment_ever_shortens_on_the_runs_that_reach_every_point
        expected:
          min: 0
          max: 0.001
  known_failure:
    cause: undecided
    settle: 'The size of shortening the text means, or the author''s runs: with the text''s Eq. 2.54 neither reading of alpha shortens the arm by 1 % of 5 m (it reaches nearer points by bending); only the weighted least norm under the taper does, on the ellipse and the reach, whose first points lie below the start.'
    reason: 'With Eq. 2.54 the total length never falls 1 % below 5 m on this run: the least-norm rates lengthen the arm and bring the tip toward the base by bending (per-segment arm).'
    evidence: tests/test_octopus_theory.py::test_no_segment_ever_shortens_on_the_runs_that_reach_every_point
    expected:
      min: 0
      max: 0.001

- id: octopus.sinusoid_twisting
  study: octopus
  where: Sec. 2.2.3, Fig. 2.14a
  statement: Tracking the sinusoid requires twisting.
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: sinusoid:twist_max_deg
  band:
    min: 0.001
  band_reason: 'The text names twisting (torsion about a segment''s Z_a axis, Sec. 2.2.1) but gives no magnitude, and no figure shows torsion (the snapshots draw the backbone), so no physical threshold can be read from it; the reading the text supports is that the segments twist at all. The floor is numerical: DOP853 at rtol 1e-10 keeps the unit quaternions to about 1e-10, about 1e-8 deg of spurious torsion per step and 1e-5 deg over some 1e3 steps; 0.001 deg is 100 times above that, while a planar or symmetric motion (no torsion by symmetry) still fails. Replaces the earlier 1 deg, which had no basis (issue 16); written before the runs under the primary reading.'
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:twist_max_deg_arm_taper_0.358_n20_sinusoid
  readings:
    taper:
      metric: sinusoid_taper:twist_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: sinusoid_taper_wln:twist_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.sinusoid_twisting_whole_arm
  study: octopus
  where: Sec. 2.2.3, Fig. 2.14a
  statement: Tracking the sinusoid requires twisting, judged like bending, on the arm as a whole (issue 26).
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: sinusoid:total_twist_max_deg
  band:
    min: 10.0
  band_reason: 'Written in issue 26 from the text, before any run under the per-segment primary and before looking at any run''s whole-arm torsion (metric total_twist_max_deg); the per-segment torsion maxima of the earlier taper runs (0.33 deg on the line, 1.07 deg on an earlier reach) were known. The text gives no magnitude; it says the robot "exhibits" twisting in the snapshots of Figs 2.12a-2.15a, as it exhibits bending there. So twisting is judged as bending is (octopus.sinusoid_bending, 10 deg pre-registered before the first runs): on the arm as a whole, the tip frame turned by at least 10 deg about the arm''s axis, i.e. the sum of the segments'' relative torsions (swing-twist decomposition about each segment''s Z_a) reaches 10 deg at some time. A torsion of tenths of a degree could not be seen in any snapshot. The older octopus.sinusoid_twisting (0.001 deg, set after results were seen, errata) is kept beside it unchanged.'
  note: Measured along the whole run (approach included) from the integrated poses; the sum over the segments of their relative torsion, largest in magnitude over time.
  readings:
    taper:
      metric: sinusoid_taper:total_twist_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: sinusoid_taper_wln:total_twist_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.reach_bending
  study: octopus
  where: Sec. 2.2.3, Fig. 2.15a
  statement: Tracking the reach requires bending.
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: reach:bending_max_deg
  band:
    min: 10.0
  band_reason: The text names the motion but gives no magnitude. The angle between the base normal and the tip normal exceeds 10 deg at some time; decided before the first runs.
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:bending_max_deg_arm_taper_0.358_n20_reach
  readings:
    taper:
      metric: reach_taper:bending_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0
          max: 1
    taper_wln:
      metric: reach_taper_wln:bending_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.reach_elongation
  study: octopus
  where: Sec. 2.2.3, Fig. 2.15a
  statement: Tracking the reach requires elongation.
  paper: 'yes'
  unit: fraction of the initial length
  kind: qualitative
  metric: reach:elongation_fraction
  band:
    min: 0.01
  band_reason: The text names the motion but gives no magnitude. The total length (sum of the segment lengths ||p_i||) exceeds the initial 5 m by at least 1 % (5 cm) at some time; decided before the first runs.
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:elongation_fraction_arm_taper_0.358_n20_reach
  readings:
    taper:
      metric: reach_taper:elongation_fraction
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0
          max: 0.001
    taper_wln:
      metric: reach_taper_wln:elongation_fraction
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.reach_shortening
  study: octopus
  where: Sec. 2.2.3, Fig. 2.15a
  statement: Tracking the reach requires shortening.
  paper: 'yes'
  unit: fraction of the initial length
  kind: qualitative
  metric: reach:shortening_fraction
  band:
    min: 0.01
  band_reason: The text names the motion but gives no magnitude. The total length falls at least 1 % (5 cm) below the initial 5 m at some time; decided before the first runs.
  note: 'Measured along the whole run (approach included) from the integrated poses. Primary reading: the total length (pre-registered); the largest shortening of a single segment below its initial length is the alternative reading.'
  alternatives:
    largest_shortening_of_one_segment: reach:segment_shortening_max
    alpha_0.95_per_segment: alpha_readings:shortening_fraction_arm_taper_0.358_n20_reach
  readings:
    taper:
      metric: reach_taper:shortening_fraction
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists. The total length falls by segment 1''s 1.2 cm and part of segment 2''s: 0.24-0.54 % of 5 m.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0.0024
          max: 0.0054
    taper_wln:
      metric: reach_taper_wln:shortening_fraction
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
  known_failure:
    cause: undecided
    settle: 'The size of shortening the text means, or the author''s runs: with the text''s Eq. 2.54 neither reading of alpha shortens the arm by 1 % of 5 m (it reaches nearer points by bending); only the weighted least norm under the taper does, on the ellipse and the reach, whose first points lie below the start.'
    reason: 'With Eq. 2.54 the total length never falls 1 % below 5 m on this run: the least-norm rates lengthen the arm and bring the tip toward the base by bending (per-segment arm).'
    evidence: tests/test_octopus_theory.py::test_no_segment_ever_shortens_on_the_runs_that_reach_every_point
    expected:
      min: 0.001
      max: 0.004

- id: octopus.reach_twisting
  study: octopus
  where: Sec. 2.2.3, Fig. 2.15a
  statement: Tracking the reach requires twisting.
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: reach:twist_max_deg
  band:
    min: 0.001
  band_reason: 'The text names twisting (torsion about a segment''s Z_a axis, Sec. 2.2.1) but gives no magnitude, and no figure shows torsion (the snapshots draw the backbone), so no physical threshold can be read from it; the reading the text supports is that the segments twist at all. The floor is numerical: DOP853 at rtol 1e-10 keeps the unit quaternions to about 1e-10, about 1e-8 deg of spurious torsion per step and 1e-5 deg over some 1e3 steps; 0.001 deg is 100 times above that, while a planar or symmetric motion (no torsion by symmetry) still fails. Replaces the earlier 1 deg, which had no basis (issue 16); written before the runs under the primary reading.'
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:twist_max_deg_arm_taper_0.358_n20_reach
  readings:
    taper:
      metric: reach_taper:twist_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0
          max: 0.001
    taper_wln:
      metric: reach_taper_wln:twist_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.reach_twisting_whole_arm
  study: octopus
  where: Sec. 2.2.3, Fig. 2.15a
  statement: Tracking the reach requires twisting, judged like bending, on the arm as a whole (issue 26).
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: reach:total_twist_max_deg
  band:
    min: 10.0
  band_reason: 'Written in issue 26 from the text, before any run under the per-segment primary and before looking at any run''s whole-arm torsion (metric total_twist_max_deg); the per-segment torsion maxima of the earlier taper runs (0.33 deg on the line, 1.07 deg on an earlier reach) were known. The text gives no magnitude; it says the robot "exhibits" twisting in the snapshots of Figs 2.12a-2.15a, as it exhibits bending there. So twisting is judged as bending is (octopus.reach_bending, 10 deg pre-registered before the first runs): on the arm as a whole, the tip frame turned by at least 10 deg about the arm''s axis, i.e. the sum of the segments'' relative torsions (swing-twist decomposition about each segment''s Z_a) reaches 10 deg at some time. A torsion of tenths of a degree could not be seen in any snapshot. The older octopus.reach_twisting (0.001 deg, set after results were seen, errata) is kept beside it unchanged.'
  note: Measured along the whole run (approach included) from the integrated poses; the sum over the segments of their relative torsion, largest in magnitude over time.
  readings:
    taper:
      metric: reach_taper:total_twist_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_ellipse_and_reach_runs_stop_at_the_start_with_a_collapsed_base_segment
        expected:
          min: 0
          max: 0.001
    taper_wln:
      metric: reach_taper_wln:total_twist_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.fetch_bending
  study: octopus
  where: Sec. 2.2.3, Fig. 2.15a
  statement: Tracking the fetch requires bending.
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: fetch:bending_max_deg
  band:
    min: 10.0
  band_reason: The text names the motion but gives no magnitude. The angle between the base normal and the tip normal exceeds 10 deg at some time; decided before the first runs.
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:bending_max_deg_arm_taper_0.358_n20_fetch
  readings:
    taper:
      metric: fetch_taper:bending_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: fetch_taper_wln:bending_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.fetch_elongation
  study: octopus
  where: Sec. 2.2.3, Fig. 2.15a
  statement: Tracking the fetch requires elongation.
  paper: 'yes'
  unit: fraction of the initial length
  kind: qualitative
  metric: fetch:elongation_fraction
  band:
    min: 0.01
  band_reason: The text names the motion but gives no magnitude. The total length (sum of the segment lengths ||p_i||) exceeds the initial 5 m by at least 1 % (5 cm) at some time; decided before the first runs.
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:elongation_fraction_arm_taper_0.358_n20_fetch
  readings:
    taper:
      metric: fetch_taper:elongation_fraction
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: fetch_taper_wln:elongation_fraction
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.fetch_shortening
  study: octopus
  where: Sec. 2.2.3, Fig. 2.15a
  statement: Tracking the fetch requires shortening.
  paper: 'yes'
  unit: fraction of the initial length
  kind: qualitative
  metric: fetch:shortening_fraction
  band:
    min: 0.01
  band_reason: The text names the motion but gives no magnitude. The total length falls at least 1 % (5 cm) below the initial 5 m at some time; decided before the first runs.
  note: 'Measured along the whole run (approach included) from the integrated poses. Primary reading: the total length (pre-registered); the largest shortening of a single segment below its initial length is the alternative reading.'
  alternatives:
    largest_shortening_of_one_segment: fetch:segment_shortening_max
    alpha_0.95_per_segment: alpha_readings:shortening_fraction_arm_taper_0.358_n20_fetch
  readings:
    taper:
      metric: fetch_taper:shortening_fraction
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The size of shortening the text means, or the author''s runs: with the text''s Eq. 2.54 neither reading of alpha shortens the arm by 1 % of 5 m (it reaches nearer points by bending); only the weighted least norm under the taper does, on the ellipse and the reach, whose first points lie below the start.'
        reason: 'With Eq. 2.54 the total length never falls 1 % below 5 m on this run: the least-norm rates lengthen the arm and bring the tip toward the base by bending (taper).'
        evidence: tests/test_octopus_theory.py::test_no_segment_ever_shortens_on_the_runs_that_reach_every_point
        expected:
          min: 0
          max: 0.001
    taper_wln:
      metric: fetch_taper_wln:shortening_fraction
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: undecided
        settle: 'The size of shortening the text means, or the author''s runs: with the text''s Eq. 2.54 neither reading of alpha shortens the arm by 1 % of 5 m (it reaches nearer points by bending); only the weighted least norm under the taper does, on the ellipse and the reach, whose first points lie below the start.'
        reason: 'With Eq. 2.54 the total length never falls 1 % below 5 m on this run: the least-norm rates lengthen the arm and bring the tip toward the base by bending (taper, weighted least norm: on the sinusoid and the fetch it spends the redundancy the same way).'
        evidence: tests/test_octopus_theory.py::test_no_segment_ever_shortens_on_the_runs_that_reach_every_point
        expected:
          min: 0
          max: 0.001
  known_failure:
    cause: undecided
    settle: 'The size of shortening the text means, or the author''s runs: with the text''s Eq. 2.54 neither reading of alpha shortens the arm by 1 % of 5 m (it reaches nearer points by bending); only the weighted least norm under the taper does, on the ellipse and the reach, whose first points lie below the start.'
    reason: 'With Eq. 2.54 the total length never falls 1 % below 5 m on this run: the least-norm rates lengthen the arm and bring the tip toward the base by bending (per-segment arm).'
    evidence: tests/test_octopus_theory.py::test_no_segment_ever_shortens_on_the_runs_that_reach_every_point
    expected:
      min: 0
      max: 0.001

- id: octopus.fetch_twisting
  study: octopus
  where: Sec. 2.2.3, Fig. 2.15a
  statement: Tracking the fetch requires twisting.
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: fetch:twist_max_deg
  band:
    min: 0.001
  band_reason: 'The text names twisting (torsion about a segment''s Z_a axis, Sec. 2.2.1) but gives no magnitude, and no figure shows torsion (the snapshots draw the backbone), so no physical threshold can be read from it; the reading the text supports is that the segments twist at all. The floor is numerical: DOP853 at rtol 1e-10 keeps the unit quaternions to about 1e-10, about 1e-8 deg of spurious torsion per step and 1e-5 deg over some 1e3 steps; 0.001 deg is 100 times above that, while a planar or symmetric motion (no torsion by symmetry) still fails. Replaces the earlier 1 deg, which had no basis (issue 16); written before the runs under the primary reading.'
  note: Measured along the whole run (approach included) from the integrated poses.
  alternatives:
    alpha_0.95_per_segment: alpha_readings:twist_max_deg_arm_taper_0.358_n20_fetch
  readings:
    taper:
      metric: fetch_taper:twist_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: fetch_taper_wln:twist_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.fetch_twisting_whole_arm
  study: octopus
  where: Sec. 2.2.3, Fig. 2.15a
  statement: Tracking the fetch requires twisting, judged like bending, on the arm as a whole (issue 26).
  paper: 'yes'
  unit: deg
  kind: qualitative
  metric: fetch:total_twist_max_deg
  band:
    min: 10.0
  band_reason: 'Written in issue 26 from the text, before any run under the per-segment primary and before looking at any run''s whole-arm torsion (metric total_twist_max_deg); the per-segment torsion maxima of the earlier taper runs (0.33 deg on the line, 1.07 deg on an earlier reach) were known. The text gives no magnitude; it says the robot "exhibits" twisting in the snapshots of Figs 2.12a-2.15a, as it exhibits bending there. So twisting is judged as bending is (octopus.fetch_bending, 10 deg pre-registered before the first runs): on the arm as a whole, the tip frame turned by at least 10 deg about the arm''s axis, i.e. the sum of the segments'' relative torsions (swing-twist decomposition about each segment''s Z_a) reaches 10 deg at some time. A torsion of tenths of a degree could not be seen in any snapshot. The older octopus.fetch_twisting (0.001 deg, set after results were seen, errata) is kept beside it unchanged.'
  note: Measured along the whole run (approach included) from the integrated poses; the sum over the segments of their relative torsion, largest in magnitude over time.
  readings:
    taper:
      metric: fetch_taper:total_twist_max_deg
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: fetch_taper_wln:total_twist_max_deg
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.segments_below_15_ineffective
  study: octopus
  where: Sec. 2.2.3
  statement: Position and tracking control are not effective with fewer than 15 segments.
  paper: 15
  unit: 'largest N of the grid (5, 10, 15, 20, 30) at which tracking is not effective on all five references (0: none)'
  kind: qualitative
  metric: segment_sweep:largest_ineffective_n
  band:
    min: 10
    max: 14
  band_reason: The text does not define effective. A run is effective when all 21 points are reached in time, J_v keeps full rank, no segment folds over its base (local p_z > 0) and the RMSE is within 0.3 % of the length (the text's bound); on the grid N = 5, 10, 15, 20, 30 the statement holds when N = 10 fails and N = 15 and above succeed, i.e. the largest ineffective N is 10. The same predicate as before issue 16 (smallest effective N in [11, 15]), now a number in every case.
  note: 'Primary reading of alpha: per segment, 0.095 in each of N identical segments (errata, issue 26); the RMSE against the polyline of P.'
  readings:
    taper:
      metric: segment_sweep_taper:largest_ineffective_n
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'The author''s arm dimensions or code: nothing in the text says the arm was tapered. Under the taper the text''s own method (Eq. 2.54) fails at once where the dissertation shows it working, which the rule of issue 26 counts against this reading, not against the text.'
        reason: 'At every N of the grid the taper''s flat base segment collapses within milliseconds on the ellipse and the reach (first points below the start), so no N tracks all five references: Under the taper with plain Eq. 2.54 the base segment is flat (1.2 cm tall, 25 cm wide) and the least-norm rates take about half of the tip''s initial velocity from shortening it toward a first point below the start: it flattens onto its base within the first millisecond (collapse event, Eq. 2.48 singular) and the run stops at the start, no point reached, nothing bends or twists.'
        evidence: tests/test_octopus_theory.py::test_flat_base_segment_collapses_long_before_the_first_ball_when_the_first_point_lies_below
        expected:
          min: 30
          max: 30
    taper_wln:
      metric: segment_sweep_taper_wln:largest_ineffective_n
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: undecided
        settle: 'Rerunning the taper_wln sweep at the tracking runs'' tolerance (rtol 1e-10): if every N then reaches all points, the misses are integration error of the stiff flat-segment arm, not the method.'
        reason: 'With the weighted least norm no segment collapses, but under the sweep''s looser integration (rtol 1e-8, 4 samples per interval) the taper''s line at N = 5-20 and its reach at N = 10-20 miss a switch (13-20 of 21 points, no singular Jacobian), while the tracking runs at rtol 1e-10 reach all 21 at N = 20; the largest ineffective N is 20. The mechanism of the missed switches is not established.'
        evidence: tests/test_octopus_simulation.py::test_weighted_least_norm_keeps_the_flat_base_segment_up_where_eq_2_54_collapses_it
        expected:
          min: 15
          max: 30
  known_failure:
    cause: undecided
    settle: 'What the text calls effective (a joint range or leg-length limit, which it does not state) or the author''s runs below 15 segments.'
    reason: 'Eq. 2.56 makes the tip path, the points reached and the RMSE independent of the arm while J_v keeps full row rank, and the per-segment arm keeps it at every N of the grid: every N from 5 to 30 reaches all 21 points of all five references with the same RMSE (0.051-0.220 % of 5 m against the polyline, below 0.3 %), so every N is effective and the largest ineffective N is 0. Nothing in Eq. 2.54-2.58 makes fewer than 15 segments ineffective.'
    evidence: tests/test_octopus_simulation.py::test_tip_path_and_rmse_do_not_depend_on_the_arm
    expected:
      min: 0
      max: 0

- id: octopus.table_2_1_n10
  study: octopus
  where: Table 2.1
  statement: The controller's calculation time for N = 10 is 32.14 ms (MATLAB, i7-8750H); compared as the growth shape with N, not as an absolute time.
  paper: 32.14
  unit: ms (ours scaled by one factor to the paper's geometric mean over Table 2.1)
  kind: quantitative
  machine_dependent: true
  metric: timing:dense_shape_ms_at_10
  band:
    rel: 0.25
  band_reason: 'Absolute times depend on the machine and the language; only the shape is compared: our medians times the one factor that matches the geometric mean of Table 2.1''s five times. 25 % for the timing noise of medians on a shared machine; written before the run (issue 16).'
  note: 'Primary: the text''s method, the dense J_robot of Eq. 2.50 and the Moore-Penrose inverse of its upper half (numpy pinv), per controller step; alternative: our O(N) least-norm solve. Machine-dependent: reported, never gating.'
  alternatives:
    o_n_least_norm_solve: timing:fast_shape_ms_at_10
    dense_absolute_ms: timing:dense_ms_at_10
  readings:
    taper:
      metric: timing_taper:dense_shape_ms_at_10
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
        reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (taper timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
        evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
        expected:
          min: 40.175
          max: 400
    taper_wln:
      metric: timing_taper_wln:dense_shape_ms_at_10
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: undecided
        settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
        reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (taper, weighted least norm); the growth shape of Table 2.1 cannot be told apart from that noise here.'
        evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
        expected:
          min: 40.175
          max: 400
  known_failure:
    cause: undecided
    settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
    reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (per-segment timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
    evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
    expected:
      min: 40.175
      max: 400

- id: octopus.table_2_1_n15
  study: octopus
  where: Table 2.1
  statement: The controller's calculation time for N = 15 is 77.48 ms (MATLAB, i7-8750H); compared as the growth shape with N, not as an absolute time.
  paper: 77.48
  unit: ms (ours scaled by one factor to the paper's geometric mean over Table 2.1)
  kind: quantitative
  machine_dependent: true
  metric: timing:dense_shape_ms_at_15
  band:
    rel: 0.25
  band_reason: 'Absolute times depend on the machine and the language; only the shape is compared: our medians times the one factor that matches the geometric mean of Table 2.1''s five times. 25 % for the timing noise of medians on a shared machine; written before the run (issue 16).'
  note: 'Primary: the text''s method, the dense J_robot of Eq. 2.50 and the Moore-Penrose inverse of its upper half (numpy pinv), per controller step; alternative: our O(N) least-norm solve. Machine-dependent: reported, never gating.'
  alternatives:
    o_n_least_norm_solve: timing:fast_shape_ms_at_15
    dense_absolute_ms: timing:dense_ms_at_15
  readings:
    taper:
      metric: timing_taper:dense_shape_ms_at_15
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: timing_taper_wln:dense_shape_ms_at_15
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
  known_failure:
    cause: undecided
    settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
    reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (per-segment timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
    evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
    expected:
      min: 96.85
      max: 1000

- id: octopus.table_2_1_n20
  study: octopus
  where: Table 2.1
  statement: The controller's calculation time for N = 20 is 91.17 ms (MATLAB, i7-8750H); compared as the growth shape with N, not as an absolute time.
  paper: 91.17
  unit: ms (ours scaled by one factor to the paper's geometric mean over Table 2.1)
  kind: quantitative
  machine_dependent: true
  metric: timing:dense_shape_ms_at_20
  band:
    rel: 0.25
  band_reason: 'Absolute times depend on the machine and the language; only the shape is compared: our medians times the one factor that matches the geometric mean of Table 2.1''s five times. 25 % for the timing noise of medians on a shared machine; written before the run (issue 16).'
  note: 'Primary: the text''s method, the dense J_robot of Eq. 2.50 and the Moore-Penrose inverse of its upper half (numpy pinv), per controller step; alternative: our O(N) least-norm solve. Machine-dependent: reported, never gating.'
  alternatives:
    o_n_least_norm_solve: timing:fast_shape_ms_at_20
    dense_absolute_ms: timing:dense_ms_at_20
  readings:
    taper:
      metric: timing_taper:dense_shape_ms_at_20
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: timing_taper_wln:dense_shape_ms_at_20
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
  known_failure:
    cause: undecided
    settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
    reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (per-segment timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
    evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
    expected:
      min: 113.963
      max: 1000

- id: octopus.table_2_1_n25
  study: octopus
  where: Table 2.1
  statement: The controller's calculation time for N = 25 is 135.84 ms (MATLAB, i7-8750H); compared as the growth shape with N, not as an absolute time.
  paper: 135.84
  unit: ms (ours scaled by one factor to the paper's geometric mean over Table 2.1)
  kind: quantitative
  machine_dependent: true
  metric: timing:dense_shape_ms_at_25
  band:
    rel: 0.25
  band_reason: 'Absolute times depend on the machine and the language; only the shape is compared: our medians times the one factor that matches the geometric mean of Table 2.1''s five times. 25 % for the timing noise of medians on a shared machine; written before the run (issue 16).'
  note: 'Primary: the text''s method, the dense J_robot of Eq. 2.50 and the Moore-Penrose inverse of its upper half (numpy pinv), per controller step; alternative: our O(N) least-norm solve. Machine-dependent: reported, never gating.'
  alternatives:
    o_n_least_norm_solve: timing:fast_shape_ms_at_25
    dense_absolute_ms: timing:dense_ms_at_25
  readings:
    taper:
      metric: timing_taper:dense_shape_ms_at_25
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: timing_taper_wln:dense_shape_ms_at_25
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
  known_failure:
    cause: undecided
    settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
    reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (per-segment timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
    evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
    expected:
      min: 0
      max: 101.88

- id: octopus.table_2_1_n30
  study: octopus
  where: Table 2.1
  statement: The controller's calculation time for N = 30 is 192.66 ms (MATLAB, i7-8750H); compared as the growth shape with N, not as an absolute time.
  paper: 192.66
  unit: ms (ours scaled by one factor to the paper's geometric mean over Table 2.1)
  kind: quantitative
  machine_dependent: true
  metric: timing:dense_shape_ms_at_30
  band:
    rel: 0.25
  band_reason: 'Absolute times depend on the machine and the language; only the shape is compared: our medians times the one factor that matches the geometric mean of Table 2.1''s five times. 25 % for the timing noise of medians on a shared machine; written before the run (issue 16).'
  note: 'Primary: the text''s method, the dense J_robot of Eq. 2.50 and the Moore-Penrose inverse of its upper half (numpy pinv), per controller step; alternative: our O(N) least-norm solve. Machine-dependent: reported, never gating.'
  alternatives:
    o_n_least_norm_solve: timing:fast_shape_ms_at_30
    dense_absolute_ms: timing:dense_ms_at_30
  readings:
    taper:
      metric: timing_taper:dense_shape_ms_at_30
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
        reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (taper timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
        evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
        expected:
          min: 0
          max: 144.495
    taper_wln:
      metric: timing_taper_wln:dense_shape_ms_at_30
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: undecided
        settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
        reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (taper, weighted least norm); the growth shape of Table 2.1 cannot be told apart from that noise here.'
        evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
        expected:
          min: 0
          max: 144.495
  known_failure:
    cause: undecided
    settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
    reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (per-segment timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
    evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
    expected:
      min: 0
      max: 144.495

- id: octopus.table_2_1_superlinear
  study: octopus
  where: Table 2.1
  statement: The calculation time grows faster than linearly in N over Table 2.1 (32.14 to 192.66 ms for N = 10 to 30, a log-log slope of 1.54).
  paper: superlinear (log-log slope 1.54)
  unit: log-log slope of the median time against N, N = 10-30
  kind: qualitative
  machine_dependent: true
  metric: timing:loglog_slope_dense_table_2_1
  band:
    min: 1.1
  band_reason: Superlinear means a slope above 1; timing noise of medians on a shared machine moves a slope fitted over a 3x range of N by about 0.1, so 1.1 is superlinear beyond noise; written before the run (issue 16).
  note: 'Primary: the dense Eq. 2.50 + pinv step (the text''s method); alternative: the O(N) solve.'
  alternatives:
    o_n_least_norm_solve: timing:loglog_slope_fast_table_2_1
  readings:
    taper:
      metric: timing_taper:loglog_slope_dense_table_2_1
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
        reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (taper timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
        evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
        expected:
          min: -1
          max: 1.1
    taper_wln:
      metric: timing_taper_wln:loglog_slope_dense_table_2_1
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
      known_failure:
        cause: undecided
        settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
        reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (taper, weighted least norm); the growth shape of Table 2.1 cannot be told apart from that noise here.'
        evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
        expected:
          min: -1
          max: 1.1
  known_failure:
    cause: undecided
    settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
    reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (per-segment timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
    evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
    expected:
      min: -1
      max: 1.1

- id: octopus.step_under_1ms_at_30
  study: octopus
  where: Table 2.1 (project target)
  statement: One controller step for N = 30 takes under 1 ms (the paper's MATLAB took 192.66 ms on an i7-8750H).
  paper: n/a
  unit: ms, median
  kind: target
  machine_dependent: true
  metric: timing:fast_ms_at_30
  band:
    max: 1.0
  band_reason: A project speed target, not a number of the dissertation (Table 2.1's times are checked as shapes, octopus.table_2_1_n*); written before measuring.
  note: Frames from the tip (Eq. 2.52), segment Jacobians (Eq. 2.48) and the least-norm solve (Eq. 2.54); median of many steps on a shared machine.
  readings:
    taper:
      metric: timing_taper:fast_ms_at_30
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: timing_taper_wln:fast_ms_at_30
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.step_linear_in_n
  study: octopus
  where: Table 2.1, extended to N = 1000 (project target)
  statement: The O(N) controller step's cost grows linearly in N (N = 100 to 1000).
  paper: n/a
  unit: log-log slope of median time against N
  kind: target
  machine_dependent: true
  metric: timing:loglog_slope_fast_n_ge_100
  band:
    min: 0.8
    max: 1.2
  band_reason: 'The structured solve does O(N) work (plus a log N scan): exponent 1. The fixed per-call overhead (numpy dispatch, tens of microseconds) lowers it and cache effects raise it; 0.2 either side. A flat curve (exponent near 0, e.g. overhead only) and a quadratic one both fail; written before the run (issue 16).'
  note: Least-squares slope of log median time over N >= 100.
  readings:
    taper:
      metric: timing_taper:loglog_slope_fast_n_ge_100
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
      known_failure:
        cause: undecided
        settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
        reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (taper timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
        evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
        expected:
          min: 1.2
          max: 3
    taper_wln:
      metric: timing_taper_wln:loglog_slope_fast_n_ge_100
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'
  known_failure:
    cause: undecided
    settle: 'A timing run with the machine to itself (the benchmark, not a shared run), repeated to show the spread of the medians; machine-dependent, so never gating.'
    reason: 'Timing noise: the runs were timed on a shared 2-core machine while three other agents ran their own jobs, so the medians of one N move by tens of per cent between runs (per-segment timed states); the growth shape of Table 2.1 cannot be told apart from that noise here.'
    evidence: tests/test_octopus_simulation.py::test_timing_run_compares_fast_and_dense_on_the_same_states
    expected:
      min: 1.2
      max: 3

- id: octopus.fast_equals_dense
  study: octopus
  where: Eq. 2.50, 2.54
  statement: The O(N) solve gives the same joint rates as the dense pinv baseline.
  paper: exact
  unit: max relative difference
  kind: identity
  metric: timing:agreement_max_rel
  band:
    max: 1.0e-09
  band_reason: Both compute J_v^+ E exactly; they differ by rounding only (a 3 x 3 solve against an SVD). An identity of our two implementations.
  note: Over every N of the timing run, up to 1000.
  readings:
    taper:
      metric: timing_taper:agreement_max_rel
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: timing_taper_wln:agreement_max_rel
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

- id: octopus.faster_than_dense_at_1000
  study: octopus
  where: Table 2.1 (project target)
  statement: At N = 1000 the O(N) solve is faster than the dense 6 x 6N Jacobian with numpy.linalg.pinv.
  paper: n/a
  unit: dense time / our time
  kind: target
  machine_dependent: true
  metric: timing:speedup_vs_dense_at_1000
  band:
    min: 1.0
  band_reason: Not in the dissertation; the predicate is that the structured solve beats the baseline in the same process.
  note: Same configuration and target for both.
  readings:
    taper:
      metric: timing_taper:speedup_vs_dense_at_1000
      note: 'The whole-arm taper (alpha = 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment, lengths 1.2 cm to 1.06 m; the primary of issue 16, errata) with plain Eq. 2.54; scenarios *_taper.'
    taper_wln:
      metric: timing_taper_wln:speedup_vs_dense_at_1000
      note: 'The whole-arm taper with the weighted least-norm resolution, weights max(1, (h0 / h)^4) on a segment''s rates (h its height p_z, h0 the initial one): a documented alternative to Eq. 2.54, not in the text (errata; config redundancy: weighted_least_norm, controller.limit_weights); scenarios *_taper_wln.'

# ---------------------------------------------------------------- Sec. 3.3 nmpc_pose

# Claims of the nmpc_pose study (Sec. 3.3). Bands were written before the runs; the claims added for
# issue 16 (Sec. 3.3.5 tuning: Ts and N_P cost, the ends of the recommended N_P range) were committed with
# their bands before their first run. kinds: identity = true by construction (sanity check), target =
# a project or issue target (not the dissertation's scorecard).

- id: nmpc_pose.m1.reached
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 1)
  statement: 'one robot changes its pose: every robot reaches its goal position within the stated tolerance (no deadlock).'
  paper: all reach
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: m1:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position within the run''s time
    cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing radius (about 0.105 m;
    Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal point. The NMPC without
    terminal cost keeps an offset of a few cm.'
  note: chosen
  repaired_by: [nmpc_pose.m1_terminal.reached]
  known_failure:
    cause: reproduction
    choice: layout
    reason: 'Ours, the m = 1 layout (a sideways goal at +-pi/2) and N_P = 30 are ours (the videos give neither); the author''s one-robot script is not replayed. With Q = diag(1, 5, 0.1), R = diag(0.5, 0.05) and no terminal cost (Eq. 3.67, 3.79, as the issue mandates) a
      robot at its goal heading (+-pi/2) displaced sideways (along x, weight 1) is at an equilibrium of the NMPC: correcting
      needs a turn (heading and y errors, weights 0.1 and 5, R on w) that costs more over the horizon than the offset does,
      so the optimal first input is ~0. The run ends with robot 1 0.229 m off along x, where IPOPT finds no manoeuvre cheaper
      than staying; offsets up to at least 0.35 m (Np = 30) are such equilibria, a 0.6-m offset is corrected.'
    evidence: tests/test_nmpc_pose_theory.py::test_lateral_offset_at_the_goal_heading_is_an_equilibrium
    expected: {min: 0.1, max: 0.35}

- id: nmpc_pose.m1.input_bounds
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 1), Eq. 3.69
  statement: 'one robot changes its pose: the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: m1:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: v and w are bounded variables of the NLP (Eq. 3.69), and the applied input is the solution''s
    first input, a previous plan''s input or zero (fallback), all inside the bounds; IPOPT may exceed them only by its bound
    relaxation (1e-8 relative), far below 1e-6. A sanity check of the implementation.'
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.

- id: nmpc_pose.m2.reached
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 2)
  statement: 'two robots swap along nearly the same line: every robot reaches its goal position within the stated tolerance
    (no deadlock).'
  paper: all reach
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: m2:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position within the run''s time
    cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing radius (about 0.105 m;
    Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal point. The NMPC without
    terminal cost keeps an offset of a few cm.'
  note: chosen

- id: nmpc_pose.m2.min_distance
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 2), Eq. 3.68
  statement: 'two robots swap along nearly the same line: the minimum pairwise distance of the plant trajectory is at least
    d_min minus an integration tolerance.'
  paper: collision-free
  unit: m (margin over d_min)
  kind: qualitative
  metric: '{m2:min_pairwise_distance_m} - {m2:d_min_m}'
  band:
    min: -0.01
  band_reason: Eq. 3.68 holds on the Euler predictions at the samples; the exact plant differs from Euler by about v w Ts^2
    / 2 = 3 mm per robot and step at the bounds, 6 mm for a pair, so 1 cm below d_min is the stated tolerance. Recomputed
    from the plant states at the samples (the between-sample minimum is reported too).
  note: 'Plant: exact unicycle integration; prediction: Euler (Eq. 3.57).'

- id: nmpc_pose.m2.input_bounds
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 2), Eq. 3.69
  statement: 'two robots swap along nearly the same line: the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: m2:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: v and w are bounded variables of the NLP (Eq. 3.69), and the applied input is the solution''s
    first input, a previous plan''s input or zero (fallback), all inside the bounds; IPOPT may exceed them only by its bound
    relaxation (1e-8 relative), far below 1e-6. A sanity check of the implementation.'
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.

- id: nmpc_pose.m3.reached
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 3)
  statement: 'three robots cross paths: every robot reaches its goal position within the stated tolerance (no deadlock).'
  paper: all reach
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: m3:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position within the run''s time
    cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing radius (about 0.105 m;
    Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal point. The NMPC without
    terminal cost keeps an offset of a few cm.'
  note: chosen
  repaired_by: [nmpc_pose.m3_terminal.reached]
  known_failure:
    cause: reproduction
    choice: layout
    reason: 'Ours, the m = 3 crossing and N_P = 30 are ours (the videos give neither); the author''s three-robot script is not replayed. With Q = diag(1, 5, 0.1), R = diag(0.5, 0.05) and no terminal cost (Eq. 3.67, 3.79, as the issue mandates) a
      robot at its goal heading (+-pi/2) displaced sideways (along x, weight 1) is at an equilibrium of the NMPC: correcting
      needs a turn (heading and y errors, weights 0.1 and 5, R on w) that costs more over the horizon than the offset does,
      so the optimal first input is ~0. The run ends with robot 2 0.253 m off along x, where IPOPT finds no manoeuvre cheaper
      than staying; offsets up to at least 0.35 m (Np = 30) are such equilibria, a 0.6-m offset is corrected.'
    evidence: tests/test_nmpc_pose_theory.py::test_lateral_offset_at_the_goal_heading_is_an_equilibrium
    expected: {min: 0.1, max: 0.35}

- id: nmpc_pose.m3.min_distance
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 3), Eq. 3.68
  statement: 'three robots cross paths: the minimum pairwise distance of the plant trajectory is at least d_min minus an integration
    tolerance.'
  paper: collision-free
  unit: m (margin over d_min)
  kind: qualitative
  metric: '{m3:min_pairwise_distance_m} - {m3:d_min_m}'
  band:
    min: -0.01
  band_reason: Eq. 3.68 holds on the Euler predictions at the samples; the exact plant differs from Euler by about v w Ts^2
    / 2 = 3 mm per robot and step at the bounds, 6 mm for a pair, so 1 cm below d_min is the stated tolerance. Recomputed
    from the plant states at the samples (the between-sample minimum is reported too).
  note: 'Plant: exact unicycle integration; prediction: Euler (Eq. 3.57).'

- id: nmpc_pose.m3.input_bounds
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 3), Eq. 3.69
  statement: 'three robots cross paths: the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: m3:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: v and w are bounded variables of the NLP (Eq. 3.69), and the applied input is the solution''s
    first input, a previous plan''s input or zero (fallback), all inside the bounds; IPOPT may exceed them only by its bound
    relaxation (1e-8 relative), far below 1e-6. A sanity check of the implementation.'
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.

- id: nmpc_pose.sc1_sim.reached
  study: nmpc_pose
  where: Fig. 3.24, Table 3.1
  statement: 'Scenario 1 (4-robot square swap), simulation parameters: every robot reaches its goal position within the stated
    tolerance (no deadlock).'
  paper: all reach
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: sc1_sim:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position within the run''s time
    cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing radius (about 0.105 m;
    Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal point. The NMPC without
    terminal cost keeps an offset of a few cm.'
  note: goals of Fig. 3.24; d_min = 0.3, square at +-1 m, Ts = 0.1, Np = 50 (the author's 4-robot script and Table 3.1)

- id: nmpc_pose.sc1_sim.min_distance
  study: nmpc_pose
  where: Fig. 3.24, Table 3.1, Eq. 3.68
  statement: 'Scenario 1 (4-robot square swap), simulation parameters: the minimum pairwise distance of the plant trajectory
    is at least d_min minus an integration tolerance.'
  paper: collision-free
  unit: m (margin over d_min)
  kind: qualitative
  metric: '{sc1_sim:min_pairwise_distance_m} - {sc1_sim:d_min_m}'
  band:
    min: -0.01
  band_reason: Eq. 3.68 holds on the Euler predictions at the samples; the exact plant differs from Euler by about v w Ts^2
    / 2 = 3 mm per robot and step at the bounds, 6 mm for a pair, so 1 cm below d_min is the stated tolerance. Recomputed
    from the plant states at the samples (the between-sample minimum is reported too).
  note: 'Plant: exact unicycle integration; prediction: Euler (Eq. 3.57).'

- id: nmpc_pose.sc1_sim.input_bounds
  study: nmpc_pose
  where: Fig. 3.24, Table 3.1, Eq. 3.69
  statement: 'Scenario 1 (4-robot square swap), simulation parameters: the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: sc1_sim:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: v and w are bounded variables of the NLP (Eq. 3.69), and the applied input is the solution''s
    first input, a previous plan''s input or zero (fallback), all inside the bounds; IPOPT may exceed them only by its bound
    relaxation (1e-8 relative), far below 1e-6. A sanity check of the implementation.'
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.

- id: nmpc_pose.sc2_sim.reached
  study: nmpc_pose
  where: Fig. 3.26, Table 3.1
  statement: 'Scenario 2 (5 robots, V to the goal formation), simulation parameters: every robot reaches its goal position
    within the stated tolerance (no deadlock).'
  paper: all reach
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: sc2_sim:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position within the run''s time
    cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing radius (about 0.105 m;
    Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal point. The NMPC without
    terminal cost keeps an offset of a few cm.'
  note: 'goals of Fig. 3.26; the V start is chosen; d_min = 0.2 (chosen: goals 3 and 4 are only 0.25 m apart)'
  repaired_by: [nmpc_pose.sc2_sim_terminal.reached]
  readings:
    author_code:
      metric: author_fifth_sc2:max_final_position_error_m
      note: 'The author''s fifth_scenario.py logic on sc2_sim''s problem (Fig. 3.26 goals, our chosen V start, d_min 0.2; scenario
        author_fifth_sc2). Band written before its run.'
      known_failure:
        cause: undecided
        settle: 'As the parent: not our code''s (the author''s logic ends 0.127 m off, ours 0.131 m); the V start and the 0.1-m
          tolerance are ours; settled by the start of the author''s Gazebo run of Scenario 2.'
        reason: 'The author''s logic leaves robot 2 at rest at its goal heading (-1.57) 0.127 m to the side of its goal: the
          lateral-offset equilibrium of Eq. 3.67 without terminal cost (the mechanism of our run). Its heading defect also
          spins robot 3 (goal heading 3.14, next to +-pi) four full turns on the way.'
        evidence: tests/test_nmpc_pose_theory.py::test_lateral_offset_at_the_goal_heading_is_an_equilibrium
        expected: {min: 0.1, max: 0.35}
  known_failure:
    cause: undecided
    settle: 'The author''s fifth_scenario.py logic on the same problem (author_fifth_sc2) ends the same way (robot 2 at rest
      0.127 m to the side of its goal, ours 0.131 m), so the failure is not our code''s; it is not shown to be the
      dissertation''s while the start (the V, Fig. 3.26 gives none) and the 0.1-m tolerance are ours (a start or threshold
      we chose cannot support dissertation): settled by the start of the author''s Gazebo run of Scenario 2 (not published;
      the published 5-robot script has other goals).'
    reason: 'With Q = diag(1, 5, 0.1), R = diag(0.5, 0.05) and no terminal cost (Eq. 3.67, 3.79, as the issue mandates) a
      robot at its goal heading (+-pi/2) displaced sideways (along x, weight 1) is at an equilibrium of the NMPC: correcting
      needs a turn (heading and y errors, weights 0.1 and 5, R on w) that costs more over the horizon than the offset does,
      so the optimal first input is ~0. The run ends with robot 2 0.131 m off along x, where IPOPT finds no manoeuvre cheaper
      than staying; offsets up to at least 0.35 m (Np = 30) are such equilibria, a 0.6-m offset is corrected.'
    evidence: tests/test_nmpc_pose_theory.py::test_lateral_offset_at_the_goal_heading_is_an_equilibrium
    expected: {min: 0.1, max: 0.35}

- id: nmpc_pose.sc2_sim.min_distance
  study: nmpc_pose
  where: Fig. 3.26, Table 3.1, Eq. 3.68
  statement: 'Scenario 2 (5 robots, V to the goal formation), simulation parameters: the minimum pairwise distance of the
    plant trajectory is at least d_min minus an integration tolerance.'
  paper: collision-free
  unit: m (margin over d_min)
  kind: qualitative
  metric: '{sc2_sim:min_pairwise_distance_m} - {sc2_sim:d_min_m}'
  band:
    min: -0.01
  band_reason: Eq. 3.68 holds on the Euler predictions at the samples; the exact plant differs from Euler by about v w Ts^2
    / 2 = 3 mm per robot and step at the bounds, 6 mm for a pair, so 1 cm below d_min is the stated tolerance. Recomputed
    from the plant states at the samples (the between-sample minimum is reported too).
  note: 'Plant: exact unicycle integration; prediction: Euler (Eq. 3.57).'

- id: nmpc_pose.sc2_sim.input_bounds
  study: nmpc_pose
  where: Fig. 3.26, Table 3.1, Eq. 3.69
  statement: 'Scenario 2 (5 robots, V to the goal formation), simulation parameters: the applied velocities respect their
    bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: sc2_sim:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: v and w are bounded variables of the NLP (Eq. 3.69), and the applied input is the solution''s
    first input, a previous plan''s input or zero (fallback), all inside the bounds; IPOPT may exceed them only by its bound
    relaxation (1e-8 relative), far below 1e-6. A sanity check of the implementation.'
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.

- id: nmpc_pose.sc3_sim.reached
  study: nmpc_pose
  where: Fig. 3.28, Table 3.1
  statement: 'Scenario 3 (6-robot hexagon swap), simulation parameters: every robot reaches its goal position within the stated
    tolerance (no deadlock).'
  paper: all reach
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: sc3_sim:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position within the run''s time
    cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing radius (about 0.105 m;
    Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal point. The NMPC without
    terminal cost keeps an offset of a few cm.'
  note: 'goals of Fig. 3.28; Ts = 0.35 from Table 3.1 (the script: 0.3), Np = 35, d_min = 0.3'

- id: nmpc_pose.sc3_sim.min_distance
  study: nmpc_pose
  where: Fig. 3.28, Table 3.1, Eq. 3.68
  statement: 'Scenario 3 (6-robot hexagon swap), simulation parameters: the minimum pairwise distance of the plant trajectory
    is at least d_min minus an integration tolerance.'
  paper: collision-free
  unit: m (margin over d_min)
  kind: qualitative
  metric: '{sc3_sim:min_pairwise_distance_m} - {sc3_sim:d_min_m}'
  band:
    min: -0.01
  band_reason: Eq. 3.68 holds on the Euler predictions at the samples; the exact plant differs from Euler by about v w Ts^2
    / 2 = 3 mm per robot and step at the bounds, 6 mm for a pair, so 1 cm below d_min is the stated tolerance. Recomputed
    from the plant states at the samples (the between-sample minimum is reported too).
  note: 'Plant: exact unicycle integration; prediction: Euler (Eq. 3.57).'
  repaired_by: [nmpc_pose.sc3_sim_exact_prediction.min_distance]
  known_failure:
    cause: reproduction
    choice: threshold
    reason: Ours, the 1-cm tolerance of the band is ours (written for Ts = 0.1 s); the exact plant stands in for Gazebo. Eq. 3.68 constrains Euler predictions (Eq. 3.57); the band's 3 mm per robot is v w Ts^2 / 2 at Ts = 0.1 s, but
      sc3_sim runs at Ts = 0.35 s (Table 3.1), where one exact step at the input bounds lands 3.7 cm from the Euler point
      per robot, up to 7 cm for a pair the plan places exactly at d_min. The run's first violation (-1.2 cm) follows a successful
      step; the largest (-4.5 cm) follows a fallback step (see nmpc_pose.sc3_sim.no_solver_failures). The same run with the
      plant's exact step as the prediction model (scenario sc3_sim_exact_prediction) keeps every pair d_min apart to 2e-8
      m.
    evidence: tests/test_nmpc_pose_theory.py::test_euler_prediction_misses_the_exact_plant_by_more_than_the_band_at_ts_0_35
    expected: {min: -0.08, max: -0.01}

- id: nmpc_pose.sc3_sim.input_bounds
  study: nmpc_pose
  where: Fig. 3.28, Table 3.1, Eq. 3.69
  statement: 'Scenario 3 (6-robot hexagon swap), simulation parameters: the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: sc3_sim:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: v and w are bounded variables of the NLP (Eq. 3.69), and the applied input is the solution''s
    first input, a previous plan''s input or zero (fallback), all inside the bounds; IPOPT may exceed them only by its bound
    relaxation (1e-8 relative), far below 1e-6. A sanity check of the implementation.'
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.

- id: nmpc_pose.sc3_sim_exact_prediction.min_distance
  study: nmpc_pose
  where: Eq. 3.57 and 3.68 (alternative reading, beyond the dissertation)
  statement: 'With the plant''s exact step as the prediction model instead of Euler (Eq. 3.57), Scenario 3 at Ts = 0.35 s keeps
    every pair at least d_min minus 1 cm apart: the violation of the Euler run comes from the model mismatch.'
  paper: n/a (tests the explanation of nmpc_pose.sc3_sim.min_distance)
  unit: m (min pairwise distance - d_min)
  kind: target
  metric: '{sc3_sim_exact_prediction:min_pairwise_distance_m} - {sc3_sim_exact_prediction:d_min_m}'
  band:
    min: -0.01
  band_reason: 'Written before the run. With prediction = plant at the samples, a solved step puts the sampled plant positions
    where the plan put them, so only solver tolerance and fallback steps can break d_min; the 1-cm tolerance is the one of the
    Euler claim, so the two runs are judged alike. Fails if fallback steps or local infeasibility reports remain.'
  note: Same settings as sc3_sim (Table 3.1, Ts = 0.35 s, Np = 35, d_min = 0.3 m, reference solver); only the prediction model
    differs (exact_unicycle_step, zero-order hold).

- id: nmpc_pose.sc1_exp.reached
  study: nmpc_pose
  where: Fig. 3.25, Table 3.1
  statement: 'Scenario 1 with the experiment''s parameters (simulated): every robot reaches its goal position within the stated
    tolerance (no deadlock).'
  paper: all reach
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: sc1_exp:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position within the run''s time
    cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing radius (about 0.105 m;
    Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal point. The NMPC without
    terminal cost keeps an offset of a few cm.'
  note: square at +-0.71 m (Fig. 3.25, garbled goals read as the simulation's layout), Ts = 0.1, Np = 45, d_min = 0.4 (hardware
    script), odometry noise
  repaired_by: [nmpc_pose.sc1_exp_stall.reached]
  known_failure:
    cause: reproduction
    choice: solver
    reason: Ours, a local minimum of our warm-started IPOPT (Algorithm 3) in the experiment conditions we simulate; the hardware scripts are not replayed. With d_min = 0.4 m the swap ends in head-on pairs 0.4 m apart (robots 1 and 2 on the bottom edge, each 0.9 m short
      of its goal). From rest (the shifted warm start of Algorithm 3 once they have stopped) IPOPT returns the stalled plan;
      from straight lines to the goals it finds a feasible plan that passes at a far lower cost. The arena is large enough
      (that plan keeps every pair at d_min); the stall is a local minimum of the non-convex NLP, not a defect. The noise-free
      run stalls the same way.
    evidence: tests/test_nmpc_pose_theory.py::test_experiment_deadlock_is_a_local_minimum_with_a_cheaper_way_out
    expected: {min: 0.7, max: 1.1}

- id: nmpc_pose.sc1_exp.min_distance
  study: nmpc_pose
  where: Fig. 3.25, Table 3.1, Eq. 3.68
  statement: 'Scenario 1 with the experiment''s parameters (simulated): the minimum pairwise distance of the plant trajectory
    is at least d_min minus an integration tolerance.'
  paper: collision-free
  unit: m (margin over d_min)
  kind: qualitative
  metric: '{sc1_exp:min_pairwise_distance_m} - {sc1_exp:d_min_m}'
  band:
    min: -0.01
  band_reason: Eq. 3.68 holds on the Euler predictions at the samples; the exact plant differs from Euler by about v w Ts^2
    / 2 = 3 mm per robot and step at the bounds, 6 mm for a pair, so 1 cm below d_min is the stated tolerance. Recomputed
    from the plant states at the samples (the between-sample minimum is reported too).
  note: 'Plant: exact unicycle integration; prediction: Euler (Eq. 3.57).'
  repaired_by: [nmpc_pose.sc1_exp_margin.min_distance]
  known_failure:
    cause: reproduction
    choice: parameter
    reason: Ours, the odometry noise (5 mm per coordinate) is our model of the hardware runs, and the 1-cm tolerance of the band is ours. The NMPC keeps the measured positions d_min apart (Algorithm 2, Eq. 3.68); with the odometry noise of the experiment
      runs (5 mm per coordinate) the plant is 1-2 cm inside d_min on steps whose plan holds the pair at exactly d_min (no
      fallback involved). The band's reason covers the Euler mismatch only (6 mm per pair at Ts = 0.1 s); the noise-free run
      stays within it (-1.7 mm).
    evidence: tests/test_nmpc_pose_theory.py::test_odometry_noise_moves_the_plant_inside_d_min
    expected: {min: -0.03, max: -0.01}

- id: nmpc_pose.sc1_exp.input_bounds
  study: nmpc_pose
  where: Fig. 3.25, Table 3.1, Eq. 3.69
  statement: 'Scenario 1 with the experiment''s parameters (simulated): the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: sc1_exp:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: v and w are bounded variables of the NLP (Eq. 3.69), and the applied input is the solution''s
    first input, a previous plan''s input or zero (fallback), all inside the bounds; IPOPT may exceed them only by its bound
    relaxation (1e-8 relative), far below 1e-6. A sanity check of the implementation.'
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.

- id: nmpc_pose.sc2_exp.reached
  study: nmpc_pose
  where: Fig. 3.27, Table 3.1
  statement: 'Scenario 2 with the experiment''s parameters (simulated): every robot reaches its goal position within the stated
    tolerance (no deadlock).'
  paper: all reach
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: sc2_exp:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position within the run''s time
    cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing radius (about 0.105 m;
    Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal point. The NMPC without
    terminal cost keeps an offset of a few cm.'
  note: goals of Fig. 3.27; chosen V start; Ts = 0.1, Np = 40, d_min = 0.4, odometry noise

- id: nmpc_pose.sc2_exp.min_distance
  study: nmpc_pose
  where: Fig. 3.27, Table 3.1, Eq. 3.68
  statement: 'Scenario 2 with the experiment''s parameters (simulated): the minimum pairwise distance of the plant trajectory
    is at least d_min minus an integration tolerance.'
  paper: collision-free
  unit: m (margin over d_min)
  kind: qualitative
  metric: '{sc2_exp:min_pairwise_distance_m} - {sc2_exp:d_min_m}'
  band:
    min: -0.01
  band_reason: Eq. 3.68 holds on the Euler predictions at the samples; the exact plant differs from Euler by about v w Ts^2
    / 2 = 3 mm per robot and step at the bounds, 6 mm for a pair, so 1 cm below d_min is the stated tolerance. Recomputed
    from the plant states at the samples (the between-sample minimum is reported too).
  note: 'Plant: exact unicycle integration; prediction: Euler (Eq. 3.57).'
  repaired_by: [nmpc_pose.sc2_exp_margin.min_distance]
  known_failure:
    cause: reproduction
    choice: parameter
    reason: Ours, the odometry noise (5 mm per coordinate) is our model of the hardware runs, and the 1-cm tolerance of the band is ours. The NMPC keeps the measured positions d_min apart (Algorithm 2, Eq. 3.68); with the odometry noise (5 mm per coordinate)
      the plant is 1.7 cm inside the plan's distance on a regular step, beyond the band's 6 mm of Euler mismatch per pair.
      The noise-free run breaks the band too (-1.8 cm), on fallback steps after false infeasibility reports (the mechanism
      of nmpc_pose.sc3_sim.no_solver_failures).
    evidence: tests/test_nmpc_pose_theory.py::test_odometry_noise_moves_the_plant_inside_d_min
    expected: {min: -0.04, max: -0.01}

- id: nmpc_pose.sc2_exp.input_bounds
  study: nmpc_pose
  where: Fig. 3.27, Table 3.1, Eq. 3.69
  statement: 'Scenario 2 with the experiment''s parameters (simulated): the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: sc2_exp:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: v and w are bounded variables of the NLP (Eq. 3.69), and the applied input is the solution''s
    first input, a previous plan''s input or zero (fallback), all inside the bounds; IPOPT may exceed them only by its bound
    relaxation (1e-8 relative), far below 1e-6. A sanity check of the implementation.'
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.

- id: nmpc_pose.sc3_exp.reached
  study: nmpc_pose
  where: Fig. 3.29, Table 3.1
  statement: 'Scenario 3 with the experiment''s parameters (simulated): every robot reaches its goal position within the stated
    tolerance (no deadlock).'
  paper: all reach
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: sc3_exp:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position within the run''s time
    cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing radius (about 0.105 m;
    Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal point. The NMPC without
    terminal cost keeps an offset of a few cm.'
  note: goals of Fig. 3.29; Ts = 0.3, Np = 35, v in +-0.15, w in +-1.5, d_min = 0.4, odometry noise
  repaired_by: [nmpc_pose.sc3_exp_stall.reached]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a local minimum of our warm-started IPOPT (Algorithm 3) in the experiment conditions we simulate; the hardware scripts are not replayed. With d_min = 0.4 m the swap ends in head-on pairs 0.4 m apart (robots 1, 3 on y = -0.4 and 4, 6 on y = +0.4,
      each 0.9 m short of its goal). From rest (the shifted warm start of Algorithm 3 once they have stopped) IPOPT returns
      the stalled plan; from straight lines to the goals it finds a feasible plan that passes at a far lower cost. The arena
      is large enough (that plan keeps every pair at d_min); the stall is a local minimum of the non-convex NLP, not a defect.
      Which run stalls depends on the noise realisation: the noise-free run reaches.'
    evidence: tests/test_nmpc_pose_theory.py::test_experiment_deadlock_is_a_local_minimum_with_a_cheaper_way_out
    expected: {min: 0.7, max: 1.1}

- id: nmpc_pose.sc3_exp.min_distance
  study: nmpc_pose
  where: Fig. 3.29, Table 3.1, Eq. 3.68
  statement: 'Scenario 3 with the experiment''s parameters (simulated): the minimum pairwise distance of the plant trajectory
    is at least d_min minus an integration tolerance.'
  paper: collision-free
  unit: m (margin over d_min)
  kind: qualitative
  metric: '{sc3_exp:min_pairwise_distance_m} - {sc3_exp:d_min_m}'
  band:
    min: -0.01
  band_reason: Eq. 3.68 holds on the Euler predictions at the samples; the exact plant differs from Euler by about v w Ts^2
    / 2 = 3 mm per robot and step at the bounds, 6 mm for a pair, so 1 cm below d_min is the stated tolerance. Recomputed
    from the plant states at the samples (the between-sample minimum is reported too).
  note: 'Plant: exact unicycle integration; prediction: Euler (Eq. 3.57).'
  repaired_by: [nmpc_pose.sc3_exp_margin.min_distance]
  known_failure:
    cause: reproduction
    choice: threshold
    reason: 'Ours, the 1-cm tolerance of the band is ours (written for Ts = 0.1 s); the 5-mm odometry noise is our model of the hardware. At Ts = 0.3 s with |v| <= 0.15 m/s, |w| <= 1.5 rad/s the exact plant can end 2 cm closer than the Euler prediction
      for a converging pair, twice the band, before any noise; the odometry noise (5 mm per coordinate) and fallback steps
      after false infeasibility reports add to it (noise-free: -4.3 cm).'
    evidence: tests/test_nmpc_pose_theory.py::test_euler_prediction_alone_can_break_the_band_in_experiment_scenario_3
    expected: {min: -0.07, max: -0.01}

- id: nmpc_pose.sc3_exp.input_bounds
  study: nmpc_pose
  where: Fig. 3.29, Table 3.1, Eq. 3.69
  statement: 'Scenario 3 with the experiment''s parameters (simulated): the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: sc3_exp:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: v and w are bounded variables of the NLP (Eq. 3.69), and the applied input is the solution''s
    first input, a previous plan''s input or zero (fallback), all inside the bounds; IPOPT may exceed them only by its bound
    relaxation (1e-8 relative), far below 1e-6. A sanity check of the implementation.'
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.

- id: nmpc_pose.sc1_sim.no_solver_failures
  study: nmpc_pose
  where: Sec. 3.3.4, Algorithm 1, Table 3.1 (Scenario 1, simulation)
  statement: IPOPT solves every step of the Scenario 1 simulation run (no failure, no fallback).
  paper: implied
  unit: failed steps
  kind: qualitative
  metric: sc1_sim:failures
  band: {max: 0}
  band_reason: The dissertation reports no failure; any failed step (counted, with the fallback applied) fails the predicate.
    One claim per scenario (was one sum over the three).
  note: Reference configuration (Algorithm 1 options, primal warm start of Algorithm 3).

- id: nmpc_pose.sc2_sim.no_solver_failures
  study: nmpc_pose
  where: Sec. 3.3.4, Algorithm 1, Table 3.1 (Scenario 2, simulation)
  statement: IPOPT solves every step of the Scenario 2 simulation run (no failure, no fallback).
  paper: implied
  unit: failed steps
  kind: qualitative
  metric: sc2_sim:failures
  band: {max: 0}
  band_reason: The dissertation reports no failure; any failed step (counted, with the fallback applied) fails the predicate.
    One claim per scenario (was one sum over the three).
  note: Reference configuration (Algorithm 1 options, primal warm start of Algorithm 3).

- id: nmpc_pose.sc3_sim.no_solver_failures
  study: nmpc_pose
  where: Sec. 3.3.4, Algorithm 1, Table 3.1 (Scenario 3, simulation)
  statement: IPOPT solves every step of the Scenario 3 simulation run (no failure, no fallback).
  paper: implied
  unit: failed steps
  kind: qualitative
  metric: sc3_sim:failures
  band: {max: 0}
  band_reason: The dissertation reports no failure; any failed step (counted, with the fallback applied) fails the predicate.
    One claim per scenario (was one sum over the three).
  note: Reference configuration (Algorithm 1 options, primal warm start of Algorithm 3).
  repaired_by: [nmpc_pose.sc3_sim_soft.no_solver_failures]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, false infeasibility reports of IPOPT from our shifted warm start (each such step solves from rest); at the hexagon script''s own Ts = 0.3 s our reference shows the same reports (5 in author_sixth, tests/test_nmpc_pose_author.py), while the script''s 14 failed solves all come from its own rows on X(0). The 4 failures (steps 8, 11, 12, 22), all Infeasible_Problem_Detected after the exact plant (Ts = 0.35 s) has
      put a pair 0.5-4 cm inside d_min. The problem is feasible at each of them (one step along the measured headings can
      open every pair beyond d_min, by 6.5 cm at step 8, and staying still then keeps all later rows); at step 8 IPOPT started
      from rest solves it. The report is a local infeasibility of IPOPT from the shifted warm start (Algorithm 3): the k =
      1 distance rows move only along the measured headings and are non-convex in v. With the exact step as the prediction
      model (sc3_sim_exact_prediction) the run has no failed step.'
    evidence: tests/test_nmpc_pose_theory.py::test_infeasible_report_in_sc3_sim_is_a_false_alarm_of_the_warm_start
    expected: {min: 1, max: 8}

- id: nmpc_pose.sc1_plateau
  study: nmpc_pose
  where: Sec. 3.3.2 (stop test), Algorithm 1, Theorem 3.3.7
  statement: 'Noise free, Scenario 1''s closed loop ends Algorithm 1''s while loop: the full-state error ||X - X_ref|| falls
    below the stop test''s delta (asymptotic stability without terminal cost or constraint, Theorem 3.3.7).'
  paper: '||X - X_ref|| < delta: the loop ends'
  unit: full-state error norm, smallest over the run
  kind: qualitative
  metric: sc1_sim:min_state_error_norm
  band: {max: 0.05}
  band_reason: 'Written from the text before this run (the old band [0.05, 0.2] was set after measuring): Algorithm 1 repeats
    while ||X - X_ref|| > delta, and Theorem 3.3.7''s asymptotic stability makes the error tend to 0, so it falls below any
    delta > 0; delta is not in the text, the author''s 4-robot script''s 0.05 is used (errata). The run stops at the first
    sample below delta, so the loop ends exactly when the smallest error over the run is at most 0.05.'
  note: The run stops at the stop test or at its time cap (30 s); the position tolerance decides 'reached'.
  repaired_by: [nmpc_pose.sc1_sim_terminal.plateau]
  readings:
    author_code:
      metric: author_fourth:script_stop_norm_min
      note: 'The author''s fourth_scenario.py replayed on the same problem (scenario author_fourth, src/mamp/nmpc_pose/author.py):
        the norm its own while loop tests (measured heading 2 arcsin(qz)), smallest over the run. Band written before its run.'
      known_failure:
        cause: dissertation
        route: author_code
        reason: 'The author''s own script on the same problem, with its own delta = 0.05, never ends its while loop: its four
          robots come to rest at their goal headings, each about 3 cm short and 4 cm to the side (the lateral-offset fixed
          point of Eq. 3.67 without terminal cost), and the norm it tests stays at 0.10 (0.1003 smallest over 30 s).'
        evidence: tests/test_nmpc_pose_author.py::test_the_scripts_loop_rests_off_the_goals_and_never_meets_its_stop_test
        expected: {min: 0.05, max: 0.2}
  known_failure:
    cause: dissertation
    route: author_code
    reason: 'A second witness, the author''s fourth_scenario.py replayed on the same problem with its own delta (author_fourth),
      never meets its stop test either (0.1003, reading author_code), and its logic rests off the goals (evidence test, no
      saved run): delta is the author''s, not ours, so the failure is the method''s (Eq. 3.67 has no terminal cost; Theorem
      3.3.7 claims asymptotic stability). Our own run (tests/test_nmpc_pose_theory.py::test_scenario_1_ends_at_a_fixed_point_of_the_nmpc_above_delta):
      without a terminal cost the closed loop settles at a fixed point of the NMPC short of the goal poses: at the
      pose where the run ends the optimal first input is ~0 for every robot (the mechanism of the lateral-offset equilibria,
      here with offsets inside the 0.1-m tolerance, as nmpc_pose.sc1_sim.reached holds), so the state no longer changes and
      the error stays above delta; with four robots each within 0.1 m and their headings near the goals, the norm lies between
      delta and sqrt(4) x 0.1 = 0.2. The fixed point depends on the horizon: with N_P = 110 (sc1_np110) the same scenario
      meets the stop test at t = 16 s.'
    evidence: tests/test_nmpc_pose_author.py::test_the_scripts_loop_rests_off_the_goals_and_never_meets_its_stop_test
    expected: {min: 0.05, max: 0.2}

- id: nmpc_pose.ts_smaller_raises_cost_0p05
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning T_s)
  statement: 'Reducing Ts raises the computational cost: Scenario 1 (simulation parameters, N_P = 50) at Ts = 0.05 s costs
    more CPU time per simulated second than at Ts = 0.1 s.'
  paper: reducing T_s increases the computational cost
  unit: CPU-time ratio Ts = 0.05 s / Ts = 0.1 s
  kind: qualitative
  machine_dependent: true
  metric: '{sc1_ts005:cpu_time_per_simulated_s} / {sc1_sim:cpu_time_per_simulated_s}'
  alternatives:
    CPU per solve (median), fixed N_P: '{sc1_ts005:cpu_time_median_s} / {sc1_sim:cpu_time_median_s}'
    CPU per simulated second, fixed look-ahead N_P Ts: '{sc1_ts005_np100:cpu_time_per_simulated_s} / {sc1_sim:cpu_time_per_simulated_s}'
    CPU per solve (median), fixed look-ahead N_P Ts: '{sc1_ts005_np100:cpu_time_median_s} / {sc1_sim:cpu_time_median_s}'
    IPOPT iterations per simulated second, fixed N_P: '{sc1_ts005:iterations_per_simulated_s} / {sc1_sim:iterations_per_simulated_s}'
  band: {min: 1.0}
  band_reason: 'Sec. 3.3.5 states an increase, so the predicate is a ratio above 1 (no other threshold). Computational cost:
    the CPU time of the solves after the first, summed, per simulated second of the run (the load of a controller that solves
    Eq. 3.69 once per Ts, the rate Ts sets), process CPU time, not wall time, on a shared machine; a measured time, so machine-dependent.'
  note: 'Primary reading (errata): same N_P, cost per simulated second (Ts sets the rate of the solves). Alternatives beside
    it: per solve; at the same look-ahead N_P Ts = 5 s (N_P = 100); IPOPT iterations.'

- id: nmpc_pose.ts_smaller_raises_cost_0p1
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning T_s)
  statement: 'Reducing Ts raises the computational cost: Scenario 1 (simulation parameters, N_P = 50) at Ts = 0.1 s costs
    more CPU time per simulated second than at Ts = 0.2 s.'
  paper: reducing T_s increases the computational cost
  unit: CPU-time ratio Ts = 0.1 s / Ts = 0.2 s
  kind: qualitative
  machine_dependent: true
  metric: '{sc1_sim:cpu_time_per_simulated_s} / {sc1_ts02:cpu_time_per_simulated_s}'
  alternatives:
    CPU per solve (median), fixed N_P: '{sc1_sim:cpu_time_median_s} / {sc1_ts02:cpu_time_median_s}'
    CPU per simulated second, fixed look-ahead N_P Ts: '{sc1_sim:cpu_time_per_simulated_s} / {sc1_ts02_np25:cpu_time_per_simulated_s}'
    CPU per solve (median), fixed look-ahead N_P Ts: '{sc1_sim:cpu_time_median_s} / {sc1_ts02_np25:cpu_time_median_s}'
    IPOPT iterations per simulated second, fixed N_P: '{sc1_sim:iterations_per_simulated_s} / {sc1_ts02:iterations_per_simulated_s}'
  band: {min: 1.0}
  band_reason: 'Sec. 3.3.5 states an increase, so the predicate is a ratio above 1 (no other threshold). Computational cost:
    the CPU time of the solves after the first, summed, per simulated second of the run (the load of a controller that solves
    Eq. 3.69 once per Ts, the rate Ts sets), process CPU time, not wall time, on a shared machine; a measured time, so machine-dependent.'
  note: 'Primary reading (errata): same N_P, cost per simulated second. Alternatives: per solve; at the same look-ahead N_P
    Ts = 5 s (N_P = 25 at Ts = 0.2 s); IPOPT iterations.'

- id: nmpc_pose.np_larger_raises_cost_50
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P)
  statement: 'Increasing N_P raises the computational cost: Scenario 1 (simulation parameters, Ts = 0.1 s) with N_P = 50 costs
    more CPU time per simulated second than with N_P = 25.'
  paper: increasing N_P raises the computational cost
  unit: CPU-time ratio N_P = 50 / N_P = 25
  kind: qualitative
  machine_dependent: true
  metric: '{sc1_sim:cpu_time_per_simulated_s} / {sc1_np25:cpu_time_per_simulated_s}'
  alternatives:
    CPU per solve (median): '{sc1_sim:cpu_time_median_s} / {sc1_np25:cpu_time_median_s}'
  band: {min: 1.0}
  band_reason: 'Sec. 3.3.5 states an increase, so the predicate is a ratio above 1 (no other threshold). Computational cost:
    the CPU time of the solves after the first, summed, per simulated second of the run (the load of a controller that solves
    Eq. 3.69 once per Ts, the rate Ts sets), process CPU time, not wall time, on a shared machine; a measured time, so machine-dependent.'
  note: Same Ts, so the same number of solves per simulated second; only the NLP's size differs.

- id: nmpc_pose.np_larger_raises_cost_110
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P)
  statement: 'Increasing N_P raises the computational cost: Scenario 1 (simulation parameters, Ts = 0.1 s) with N_P = 110
    costs more CPU time per simulated second than with N_P = 50.'
  paper: increasing N_P raises the computational cost
  unit: CPU-time ratio N_P = 110 / N_P = 50
  kind: qualitative
  machine_dependent: true
  metric: '{sc1_np110:cpu_time_per_simulated_s} / {sc1_sim:cpu_time_per_simulated_s}'
  alternatives:
    CPU per solve (median): '{sc1_np110:cpu_time_median_s} / {sc1_sim:cpu_time_median_s}'
  band: {min: 1.0}
  band_reason: 'Sec. 3.3.5 states an increase, so the predicate is a ratio above 1 (no other threshold). Computational cost:
    the CPU time of the solves after the first, summed, per simulated second of the run (the load of a controller that solves
    Eq. 3.69 once per Ts, the rate Ts sets), process CPU time, not wall time, on a shared machine; a measured time, so machine-dependent.'
  note: Same Ts, so the same number of solves per simulated second; only the NLP's size differs.

- id: nmpc_pose.sc1_np25.reached
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P), Fig. 3.24
  statement: 'With N_P = 25 (an end of the recommended 25-110) Scenario 1 (simulation parameters): every robot reaches its
    goal position within the stated tolerance (no deadlock).'
  paper: recommended N_P between 25 and 110
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: sc1_np25:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'Sec. 3.3.5 recommends N_P between 25 and 110 ''based on our empirical observations'': the method works at
    both ends of the range. Checked at each end on Scenario 1 (simulation parameters, Ts = 0.1 s) with the scenario runs''
    predicates, written before these runs. The dissertation shows the runs only as snapshots/videos; start poses or constants
    are partly chosen, so the predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position
    within the run''s time cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing
    radius (about 0.105 m; Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal
    point. The NMPC without terminal cost keeps an offset of a few cm.'
  note: 'sc1_sim with horizon 25 (Table 3.1: 50); everything else as sc1_sim.'
  repaired_by: [nmpc_pose.sc1_np25_terminal.reached]
  readings:
    author_code:
      metric: author_fourth_np25:max_final_position_error_m
      note: 'The author''s fourth_scenario.py logic with N = 25, the only change (scenario author_fourth_np25): the same problem
        as sc1_np25. Band written before its run.'
      known_failure:
        cause: undecided
        settle: 'As the parent: the failure is not our code''s (the author''s logic rests 0.117 m off, ours 0.116 m), and the
          0.1-m tolerance is ours; settled by a reach criterion from the text or the author''s logs of an N_P = 25 run.'
        reason: 'The author''s logic with N = 25 leaves its four robots at rest at their goal headings, about 6.4 cm short and
          9.6 cm to the side (0.117 m): the lateral-offset fixed point of Eq. 3.67 without terminal cost, as in our run.'
        evidence: tests/test_nmpc_pose_author.py::test_the_scripts_loop_rests_off_the_goals_and_never_meets_its_stop_test
        expected: {min: 0.1, max: 0.15}
  known_failure:
    cause: undecided
    settle: 'The author''s code shows the same failure on the same problem (author_fourth_np25, the fourth script with N = 25:
      0.117 m, ours 0.116 m, both at rest at their goal headings), so it is not our code''s. It is not shown to be the
      dissertation''s only because the 0.1-m tolerance is ours (a threshold we chose cannot support dissertation): settled
      by a reach criterion the text gives (none is given for the simulations) or by the author''s Gazebo logs of an N_P = 25 run.'
    reason: 'Without a terminal cost a 25-step horizon leaves each robot at a fixed point of the NMPC off its goal: at its goal
      heading, where the Q-weighted position error (Q = diag(1, 5, 0.1), Eq. 3.79) has no component along the heading, so
      driving cannot lower the cost and the rest of the error needs a turn that costs more over 25 steps than the offset.
      The run ends with all four robots at rest 0.116 m from their goals (0.095 m sideways, 0.063 m short), just beyond the
      0.1-m tolerance; over N_P = 110 the same pose is left (a cheaper manoeuvre exists), and sc1_sim (N_P = 50) ends
      0.052 m off.'
    evidence: tests/test_nmpc_pose_theory.py::test_scenario_1_with_np_25_ends_at_a_fixed_point_off_the_goals_that_a_longer_horizon_leaves
    expected: {min: 0.1, max: 0.15}

- id: nmpc_pose.sc1_np25.min_distance
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P), Eq. 3.68
  statement: 'With N_P = 25 (an end of the recommended 25-110) Scenario 1 (simulation parameters): the minimum pairwise distance
    of the plant trajectory is at least d_min minus an integration tolerance.'
  paper: recommended N_P between 25 and 110
  unit: m (margin over d_min)
  kind: qualitative
  metric: '{sc1_np25:min_pairwise_distance_m} - {sc1_np25:d_min_m}'
  band: {min: -0.01}
  band_reason: 'Sec. 3.3.5 recommends N_P between 25 and 110 ''based on our empirical observations'': the method works at
    both ends of the range. Checked at each end on Scenario 1 (simulation parameters, Ts = 0.1 s) with the scenario runs''
    predicates, written before these runs. Eq. 3.68 holds on the Euler predictions at the samples; the exact plant differs
    from Euler by about v w Ts^2 / 2 = 3 mm per robot and step at the bounds, 6 mm for a pair, so 1 cm below d_min is the
    stated tolerance. Recomputed from the plant states at the samples (the between-sample minimum is reported too).'
  note: 'sc1_sim with horizon 25; plant: exact unicycle, prediction: Euler (Eq. 3.57).'

- id: nmpc_pose.sc1_np110.reached
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P), Fig. 3.24
  statement: 'With N_P = 110 (an end of the recommended 25-110) Scenario 1 (simulation parameters): every robot reaches its
    goal position within the stated tolerance (no deadlock).'
  paper: recommended N_P between 25 and 110
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: sc1_np110:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'Sec. 3.3.5 recommends N_P between 25 and 110 ''based on our empirical observations'': the method works at
    both ends of the range. Checked at each end on Scenario 1 (simulation parameters, Ts = 0.1 s) with the scenario runs''
    predicates, written before these runs. The dissertation shows the runs only as snapshots/videos; start poses or constants
    are partly chosen, so the predicate is that every robot ends within goal_position_tolerance_m = 0.1 m of its goal position
    within the run''s time cap (the largest final distance is at most 0.1 m). Basis of the 0.1 m: the Burger''s enclosing
    radius (about 0.105 m; Sec. 3.3.3 defines d_min as twice that circle''s diameter): within it the robot covers its goal
    point. The NMPC without terminal cost keeps an offset of a few cm.'
  note: 'sc1_sim with horizon 110 (Table 3.1: 50); everything else as sc1_sim.'

- id: nmpc_pose.sc1_np110.min_distance
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P), Eq. 3.68
  statement: 'With N_P = 110 (an end of the recommended 25-110) Scenario 1 (simulation parameters): the minimum pairwise distance
    of the plant trajectory is at least d_min minus an integration tolerance.'
  paper: recommended N_P between 25 and 110
  unit: m (margin over d_min)
  kind: qualitative
  metric: '{sc1_np110:min_pairwise_distance_m} - {sc1_np110:d_min_m}'
  band: {min: -0.01}
  band_reason: 'Sec. 3.3.5 recommends N_P between 25 and 110 ''based on our empirical observations'': the method works at
    both ends of the range. Checked at each end on Scenario 1 (simulation parameters, Ts = 0.1 s) with the scenario runs''
    predicates, written before these runs. Eq. 3.68 holds on the Euler predictions at the samples; the exact plant differs
    from Euler by about v w Ts^2 / 2 = 3 mm per robot and step at the bounds, 6 mm for a pair, so 1 cm below d_min is the
    stated tolerance. Recomputed from the plant states at the samples (the between-sample minimum is reported too).'
  note: 'sc1_sim with horizon 110; plant: exact unicycle, prediction: Euler (Eq. 3.57).'

- id: nmpc_pose.deadlock1_resolved
  study: nmpc_pose
  where: Sec. 3.3.5, Fig. 3.42 (type 1)
  statement: 'Deadlock type 1 (two robots head-on): the centralized NMPC with an adequate horizon brings every robot to its
    goal.'
  paper: resolved
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: deadlock1:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The deadlock layouts are our design of Fig. 3.42 (not given numerically); predicate: every robot within 0.1
    m of its goal within the time cap (the largest final distance is at most 0.1 m; 0.1 m: the Burger''s enclosing radius,
    as for the scenario runs).'
  note: Np = 30, Ts = 0.1 (chosen, inside the recommended 25-110); a 2-cm lateral offset breaks the exact mirror symmetry
    (chosen).

- id: nmpc_pose.deadlock1_short_horizon_fails
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P), Fig. 3.42 (type 1)
  statement: 'Deadlock type 1: with a horizon that is too short the robots stall before their goals.'
  paper: too small N_P -> deadlock
  unit: m (largest final distance of a robot from its goal position)
  kind: target
  metric: deadlock1_short:max_final_position_error_m
  band: {min: 0.1}
  band_reason: 'Sec. 3.3.5: if N_P is too small robots ''can become stuck in immobile deadlock configurations''. Predicate:
    with Np = 3 (far below the recommended 25) not every robot is within 0.1 m of its goal at the time cap (the largest final
    distance is at least 0.1 m).'
  note: 'A target since issue 27 (a demonstration of ours, not a test of the text): the text says robots ''can become'' stuck with a too-small N_P and gives no horizon; Np = 3 is our choice, picked to show it, so this passes by construction. Same layout and time cap as the resolved run; only Np differs.'

- id: nmpc_pose.deadlock2_resolved
  study: nmpc_pose
  where: Sec. 3.3.5, Fig. 3.42 (type 2)
  statement: 'Deadlock type 2 (three robots converging symmetrically on the centre): the centralized NMPC with an adequate
    horizon brings every robot to its goal.'
  paper: resolved
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: deadlock2:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The deadlock layouts are our design of Fig. 3.42 (not given numerically); predicate: every robot within 0.1
    m of its goal within the time cap (the largest final distance is at most 0.1 m; 0.1 m: the Burger''s enclosing radius,
    as for the scenario runs).'
  note: Np = 30, Ts = 0.1 (chosen, inside the recommended 25-110); a 2-cm lateral offset breaks the exact mirror symmetry
    (chosen).

- id: nmpc_pose.deadlock2_short_horizon_fails
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P), Fig. 3.42 (type 2)
  statement: 'Deadlock type 2: with a horizon that is too short the robots stall before their goals.'
  paper: too small N_P -> deadlock
  unit: m (largest final distance of a robot from its goal position)
  kind: target
  metric: deadlock2_short:max_final_position_error_m
  band: {min: 0.1}
  band_reason: 'Sec. 3.3.5: if N_P is too small robots ''can become stuck in immobile deadlock configurations''. Predicate:
    with Np = 3 (far below the recommended 25) not every robot is within 0.1 m of its goal at the time cap (the largest final
    distance is at least 0.1 m).'
  note: 'A target since issue 27 (a demonstration of ours, not a test of the text): the text says robots ''can become'' stuck with a too-small N_P and gives no horizon; Np = 3 is our choice, picked to show it, so this passes by construction. Same layout and time cap as the resolved run; only Np differs.'

- id: nmpc_pose.deadlock3_resolved
  study: nmpc_pose
  where: Sec. 3.3.5, Fig. 3.42 (type 3)
  statement: 'Deadlock type 3 (a robot whose goal lies behind a robot parked at its own goal): the centralized NMPC with an
    adequate horizon brings every robot to its goal.'
  paper: resolved
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: deadlock3:max_final_position_error_m
  band: {max: 0.1}
  band_reason: 'The deadlock layouts are our design of Fig. 3.42 (not given numerically); predicate: every robot within 0.1
    m of its goal within the time cap (the largest final distance is at most 0.1 m; 0.1 m: the Burger''s enclosing radius,
    as for the scenario runs).'
  note: Np = 30, Ts = 0.1 (chosen, inside the recommended 25-110); a 2-cm lateral offset breaks the exact mirror symmetry
    (chosen).

- id: nmpc_pose.deadlock3_short_horizon_fails
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P), Fig. 3.42 (type 3)
  statement: 'Deadlock type 3: with a horizon that is too short the robots stall before their goals.'
  paper: too small N_P -> deadlock
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: deadlock3_short:max_final_position_error_m
  band: {min: 0.1}
  band_reason: 'Sec. 3.3.5: if N_P is too small robots ''can become stuck in immobile deadlock configurations''. Predicate:
    with Np = 3 (far below the recommended 25) not every robot is within 0.1 m of its goal at the time cap (the largest final
    distance is at least 0.1 m).'
  note: Same layout and time cap as the resolved run; only Np differs.
  readings:
    no_offset:
      metric: deadlock3_short_no_offset:max_final_position_error_m
      note: 'The type-3 layout without our 2-cm offset (scenario deadlock3_short_no_offset, issue 27): robot 1''s path runs
        straight through the parked robot 2; everything else as deadlock3_short. Band (inherited) written before its run.'
  known_failure:
    cause: reproduction
    choice: layout
    reason: 'Ours, our 2-cm offset of the type-3 layout (Fig. 3.42 gives no numbers) lets the parked robot give way; without it the Np = 3 run stalls (reading no_offset). Sec. 3.3.5 says robots ''can become'' stuck. In this layout the 2-cm offset gives the contact normal a y component,
      so robot 2 (parked facing +y) opens the gap by backing along its own heading while robot 1 advances: a descent direction
      needing no turn, which a 3-step horizon sees, so robot 2 gives way and both reach. Without the offset the same contact
      is a stall of the Np = 3 plan (the mechanism the claim expected).'
    evidence: tests/test_nmpc_pose_theory.py::test_parked_robot_gives_way_along_its_heading_only_with_the_offset
    expected: {min: 0.0, max: 0.1}

- id: nmpc_pose.shooting_m2
  study: nmpc_pose
  where: Sec. 3.3.3 (multiple shooting), Sec. 3.3.6
  statement: Multiple shooting solves the NMPC faster than single shooting (m2, same steps, same solver options).
  paper: multiple shooting is faster
  unit: median solve-time ratio single / multiple
  kind: qualitative
  machine_dependent: true
  metric: shooting:m2_median_ratio
  band:
    min: 1.0
  band_reason: 'The dissertation gives no numbers; predicate: single shooting''s median per-step solve time exceeds multiple
    shooting''s on the same closed-loop steps.'
  note: Both transcriptions from the same pieces, reference IPOPT options, SX expressions; the first steps of the run.

- id: nmpc_pose.shooting_sc1_sim
  study: nmpc_pose
  where: Sec. 3.3.3 (multiple shooting), Sec. 3.3.6
  statement: Multiple shooting solves the NMPC faster than single shooting (sc1_sim, same steps, same solver options).
  paper: multiple shooting is faster
  unit: median solve-time ratio single / multiple
  kind: qualitative
  machine_dependent: true
  metric: shooting:sc1_sim_median_ratio
  band:
    min: 1.0
  band_reason: 'The dissertation gives no numbers; predicate: single shooting''s median per-step solve time exceeds multiple
    shooting''s on the same closed-loop steps.'
  note: Both transcriptions from the same pieces, reference IPOPT options, SX expressions; the first steps of the run.

- id: nmpc_pose.realtime_sc1_sim
  study: nmpc_pose
  where: Sec. 3.3 (real time), issue target
  statement: 'Tuned configuration, sc1_sim: every step after the first solves in under Ts / 2.'
  paper: real time
  unit: max solve time after the first / Ts
  kind: target
  machine_dependent: true
  metric: timing:sc1_sim_tuned_max_over_ts
  band:
    max: 0.5
  band_reason: 'The issue''s target, written before measuring: below Ts / 2 on every step after the (offline) first one. The
    CPU cap (Ts / 2) makes a timed-out step count as a failure (next claim), so both must hold.'
  note: Shared 2-core machine; timings measured in the same process for both configurations.
  repaired_by: [nmpc_pose.rti_median_sc1_sim]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our tuned configuration (CPU cap Ts/2); the author''s scripts run the reference options only (their CPU per step 0.98 times ours on author_fourth). Where the four robots negotiate the centre (k = 41-62) the problem changes its topology from one step to the
      next; even warm-started with shifted primal and dual values, IPOPT (tuned options, the reference''s tolerances) needs
      25-33 iterations there, and at the measured CPU cost of about 2 ms per iteration (tables/nmpc_timing.csv, CPU per iteration)
      that is 50-65 ms, above the cap Ts / 2 = 50 ms: those steps time out (counted as failures, the solve time sits at the
      cap, so the max also exceeds Ts / 2). Every other step is far below (median 2 iterations, 6 ms).'
    evidence: tests/test_nmpc_engine.py::test_scenario_1_crossing_needs_more_iterations_than_half_a_sample_holds
    expected: {min: 0.5, max: 1.0}

- id: nmpc_pose.tuned_no_failures_sc1_sim
  study: nmpc_pose
  where: Sec. 3.3 (real time), issue target
  statement: 'Tuned configuration, sc1_sim: no step fails or times out.'
  paper: implied
  unit: failed steps
  kind: target
  machine_dependent: true
  metric: timing:sc1_sim_tuned_failures
  band:
    max: 0
  band_reason: 'A step that hits the CPU cap is a failure; predicate: none.'
  note: Fallback (shifted previous plan) would be applied and counted.
  repaired_by: [nmpc_pose.rti_no_failures_sc1_sim, nmpc_pose.sqp2_no_failures_sc1_sim]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our tuned configuration under its CPU cap; not in the author''s scripts. Where the four robots negotiate the centre (k = 41-62) the problem changes its topology from one step to the
      next; even warm-started with shifted primal and dual values, IPOPT (tuned options, the reference''s tolerances) needs
      25-33 iterations there, and at the measured CPU cost of about 2 ms per iteration (tables/nmpc_timing.csv, CPU per iteration)
      that is 50-65 ms, above the cap Ts / 2 = 50 ms: those steps time out (counted as failures, the solve time sits at the
      cap, so the max also exceeds Ts / 2). Every other step is far below (median 2 iterations, 6 ms).'
    evidence: tests/test_nmpc_engine.py::test_scenario_1_crossing_needs_more_iterations_than_half_a_sample_holds
    expected: {min: 1, max: 66}

- id: nmpc_pose.speedup_sc1_sim
  study: nmpc_pose
  where: 'issue target (anchors: about 10 ms reference, 5 ms warm duals)'
  statement: 'Tuned configuration, sc1_sim: median solve time at least 2x faster than the reference configuration.'
  paper: '>= 2x'
  unit: median ratio reference / tuned
  kind: target
  machine_dependent: true
  metric: timing:sc1_sim_median_speedup
  band:
    min: 2.0
  band_reason: 'The issue''s target, written before measuring (anchor: 10 ms reference versus about 5 ms with warm duals on
    Scenario 1).'
  note: Same closed loop (same scenario, same steps cap) for both configurations.

- id: nmpc_pose.realtime_sc2_sim
  study: nmpc_pose
  where: Sec. 3.3 (real time), issue target
  statement: 'Tuned configuration, sc2_sim: every step after the first solves in under Ts / 2.'
  paper: real time
  unit: max solve time after the first / Ts
  kind: target
  machine_dependent: true
  metric: timing:sc2_sim_tuned_max_over_ts
  band:
    max: 0.5
  band_reason: 'The issue''s target, written before measuring: below Ts / 2 on every step after the (offline) first one. The
    CPU cap (Ts / 2) makes a timed-out step count as a failure (next claim), so both must hold.'
  note: Shared 2-core machine; timings measured in the same process for both configurations.

- id: nmpc_pose.tuned_no_failures_sc2_sim
  study: nmpc_pose
  where: Sec. 3.3 (real time), issue target
  statement: 'Tuned configuration, sc2_sim: no step fails or times out.'
  paper: implied
  unit: failed steps
  kind: target
  machine_dependent: true
  metric: timing:sc2_sim_tuned_failures
  band:
    max: 0
  band_reason: 'A step that hits the CPU cap is a failure; predicate: none.'
  note: Fallback (shifted previous plan) would be applied and counted.

- id: nmpc_pose.speedup_sc2_sim
  study: nmpc_pose
  where: 'issue target (anchors: about 10 ms reference, 5 ms warm duals)'
  statement: 'Tuned configuration, sc2_sim: median solve time at least 2x faster than the reference configuration.'
  paper: '>= 2x'
  unit: median ratio reference / tuned
  kind: target
  machine_dependent: true
  metric: timing:sc2_sim_median_speedup
  band:
    min: 2.0
  band_reason: 'The issue''s target, written before measuring (anchor: 10 ms reference versus about 5 ms with warm duals on
    Scenario 1).'
  note: Same closed loop (same scenario, same steps cap) for both configurations.

- id: nmpc_pose.realtime_sc3_sim
  study: nmpc_pose
  where: Sec. 3.3 (real time), issue target
  statement: 'Tuned configuration, sc3_sim: every step after the first solves in under Ts / 2.'
  paper: real time
  unit: max solve time after the first / Ts
  kind: target
  machine_dependent: true
  metric: timing:sc3_sim_tuned_max_over_ts
  band:
    max: 0.5
  band_reason: 'The issue''s target, written before measuring: below Ts / 2 on every step after the (offline) first one. The
    CPU cap (Ts / 2) makes a timed-out step count as a failure (next claim), so both must hold.'
  note: Shared 2-core machine; timings measured in the same process for both configurations.

- id: nmpc_pose.tuned_no_failures_sc3_sim
  study: nmpc_pose
  where: Sec. 3.3 (real time), issue target
  statement: 'Tuned configuration, sc3_sim: no step fails or times out.'
  paper: implied
  unit: failed steps
  kind: target
  machine_dependent: true
  metric: timing:sc3_sim_tuned_failures
  band:
    max: 0
  band_reason: 'A step that hits the CPU cap is a failure; predicate: none.'
  note: Fallback (shifted previous plan) would be applied and counted.
  repaired_by: [nmpc_pose.rti_no_failures_sc3_sim, nmpc_pose.sqp2_no_failures_sc3_sim]
  known_failure:
    cause: reproduction
    choice: solver
    reason: Ours, a target of our tuned configuration under its CPU cap, on top of the warm-start false alarms; not in the author's scripts. At Ts = 0.35 s the warm-started IPOPT reports Infeasible_Problem_Detected on steps whose problem is feasible (one
      step can open every pair beyond d_min and IPOPT from rest solves it), as in the reference run; under the Ts/2 CPU cap
      the hard steps that follow also time out. The reference run has the same reports (12 failed steps summed over 3 repeats,
      4 steps in most repeats); the tuned run 15 (5). A retry from rest (SolverConfig.retry_from_rest) solves such a step,
      but tried in the tuned configuration its second solve hit the cap and raised the tuned failures to 19, so it is off.
    evidence: tests/test_nmpc_pose_theory.py::test_infeasible_report_in_sc3_sim_is_a_false_alarm_of_the_warm_start
    expected: {min: 6, max: 30}

- id: nmpc_pose.speedup_sc3_sim
  study: nmpc_pose
  where: 'issue target (anchors: about 10 ms reference, 5 ms warm duals)'
  statement: 'Tuned configuration, sc3_sim: median solve time at least 2x faster than the reference configuration.'
  paper: '>= 2x'
  unit: median ratio reference / tuned
  kind: target
  machine_dependent: true
  metric: timing:sc3_sim_median_speedup
  band:
    min: 2.0
  band_reason: 'The issue''s target, written before measuring (anchor: 10 ms reference versus about 5 ms with warm duals on
    Scenario 1).'
  note: Same closed loop (same scenario, same steps cap) for both configurations.
  repaired_by: [nmpc_pose.rti_speedup_sc3_sim, nmpc_pose.sqp2_speedup_sc3_sim]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our tuned configuration against our reference; not in the author''s scripts. At Ts = 0.35 s the robots move up to 7.7 cm per step, so consecutive problems differ much: the warm-started tuned
      solver still needs a median 9 IPOPT iterations against the reference''s 15 (more than half), and each of its iterations
      solves the same KKT system plus the adaptive-mu oracle (3.3 against 2.5 ms CPU per iteration, tables/nmpc_timing.csv),
      so the median time drops by about 1.2x, not 2x.'
    evidence: tests/test_nmpc_engine.py::test_scenario_3_warm_start_saves_less_than_half_the_iterations
    expected: {min: 0.8, max: 2.0}

- id: nmpc_pose.scale_success
  study: nmpc_pose
  where: 'Sec. 3.3.5 (limitations: scalability)'
  statement: 'The same engine solves swap problems (random swaps and swaps on a circle) for m = 2 to 12 robots: every robot
    reaches its goal without a failed step and without a collision.'
  paper: limited by computation
  unit: fraction of successful cases (m <= 12, both layouts, every seed run)
  kind: target
  machine_dependent: true
  metric: scale:success_fraction
  band:
    min: 1.0
  band_reason: 'Not in the dissertation; predicate fixed before running: every case (each layout, m <= 12, each seed run)
    ends with all robots within 0.1 m of their goals, no failed solve and no pair closer than d_min - 1 cm, recomputed from
    the plant between samples (10 pieces per Ts).'
  note: 'Tuned configuration (CPU cap Ts). Swaps: starts on a 1.5-m circle (random: jittered, seeded rotation; circle: evenly
    spaced), goals antipodal. The default sweep runs tuned on 3 seeds up to m = 6 and on seed 1 at m = 8, 12 (budget).'
  repaired_by: [nmpc_pose.scale_rti_exact_p50_success, nmpc_pose.scale_sqp2_exact_p50_success]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our engine (tuned configuration, CPU cap Ts, Euler prediction against the exact plant) on swaps we designed; not in the author''s scripts. Three mechanisms shown elsewhere: steps that need 13-18 IPOPT iterations at about 10 ms each for m >= 8 exceed
      the CPU cap of Ts = 0.2 s (timeouts: every tuned case at m = 8 and 12 fails, 4 of the 22 judged cases of the default,
      12 of 30 in the full sweep); the Euler prediction of Eq. 3.57 against the exact plant (1.25 cm per robot at Ts = 0.2 s,
      up to 2.5 cm per pair, beyond the 1-cm tolerance wherever a pair meets at d_min while turning); warm-start infeasibility
      reports on feasible steps (as in sc3_sim). Expected: at least the m >= 8 cases fail, so at most 18 of 22 succeed.'
    evidence: tests/test_nmpc_pose_theory.py::test_euler_prediction_breaks_the_band_at_the_scale_sweeps_ts_0_2_and_exact_prediction_closes_it
    expected: {min: 0.0, max: 0.82}

- id: nmpc_pose.scale_cost_grows
  study: nmpc_pose
  where: 'Sec. 3.3.5 (limitations: scalability)'
  statement: The per-step solve time grows with the number of robots.
  paper: grows with m
  unit: median solve time ratio m = 12 / m = 2 (median over the cases run at each m)
  kind: qualitative
  machine_dependent: true
  metric: scale:median_ratio_largest_smallest
  band:
    min: 2.0
  band_reason: 'Pairwise constraints grow as m^2 and the KKT system at least as m; predicate: the median at m = 12 is at least
    twice that at m = 2.'
  note: Tuned configuration.

# ---- distributed NMPC (beyond the dissertation; targets of the real-time issue) ----

- id: nmpc_pose.distributed_random_latency_median
  study: nmpc_pose
  where: 'Beyond the dissertation (issue: distributed NMPC at the scale Sec. 3.3 cannot reach)'
  statement: 'Distributed NMPC on random swaps (the scale study''s jittered circle, antipodal goals): at every m <= 12 the median step latency is at most Ts / 10.'
  paper: not in the dissertation
  unit: worst case's median latency / Ts
  kind: target
  machine_dependent: true
  metric: distributed_random:latency_median_over_ts_max
  alternatives:
    cpu_time_of_this_process: distributed_random:cpu_latency_median_over_ts_max
  band:
    max: 0.1
  band_reason: 'The issue''s target (median <= Ts/10 at every m <= 12), written before the run; the worst case over m and seeds (never a sum).'
  note: 'Distributed NMPC (mamp.nmpc.distributed, docs/distributed-nmpc.md), random swaps (the scale study''s jittered circle, antipodal goals), m = 2, 6, 12 with 3 seeds each and m = 16, 24 with seed 1 by default (the full sweep: m = 2 ... 24, 3 seeds each; the targets judge m <= 12); one Jacobi round, latency = the slowest robot''s solve (every robot on its own computer), steps after the first.'

- id: nmpc_pose.distributed_random_latency_p99
  study: nmpc_pose
  where: 'Beyond the dissertation (issue: distributed NMPC at the scale Sec. 3.3 cannot reach)'
  statement: 'Distributed NMPC on random swaps (the scale study''s jittered circle, antipodal goals): at every m <= 12 the 99th percentile of the step latency is at most Ts / 2.'
  paper: not in the dissertation
  unit: worst case's p99 latency / Ts
  kind: target
  machine_dependent: true
  metric: distributed_random:latency_p99_over_ts_max
  alternatives:
    cpu_time_of_this_process: distributed_random:cpu_latency_p99_over_ts_max
  band:
    max: 0.5
  band_reason: 'The issue''s target (p99 <= Ts/2 at every m <= 12), written before the run; the worst case over m and seeds.'
  note: 'Distributed NMPC (mamp.nmpc.distributed, docs/distributed-nmpc.md), random swaps (the scale study''s jittered circle, antipodal goals), m = 2, 6, 12 with 3 seeds each and m = 16, 24 with seed 1 by default (the full sweep: m = 2 ... 24, 3 seeds each; the targets judge m <= 12); one Jacobi round, latency = the slowest robot''s solve (every robot on its own computer), steps after the first.'

- id: nmpc_pose.distributed_random_latency_max
  study: nmpc_pose
  where: 'Beyond the dissertation (issue: distributed NMPC at the scale Sec. 3.3 cannot reach)'
  statement: 'Distributed NMPC on random swaps (the scale study''s jittered circle, antipodal goals): at every m <= 12 no step takes Ts or longer.'
  paper: not in the dissertation
  unit: worst case's max latency / Ts
  kind: target
  machine_dependent: true
  metric: distributed_random:latency_max_over_ts_max
  alternatives:
    cpu_time_of_this_process: distributed_random:cpu_latency_max_over_ts_max
  band:
    max: 0.999
  band_reason: 'The issue''s target (max < Ts, strictly: 0.999), written before the run; the worst step of every case with m <= 12.'
  note: 'Distributed NMPC (mamp.nmpc.distributed, docs/distributed-nmpc.md), random swaps (the scale study''s jittered circle, antipodal goals), m = 2, 6, 12 with 3 seeds each and m = 16, 24 with seed 1 by default (the full sweep: m = 2 ... 24, 3 seeds each; the targets judge m <= 12); one Jacobi round, latency = the slowest robot''s solve (every robot on its own computer), steps after the first.'

- id: nmpc_pose.distributed_random_reached
  study: nmpc_pose
  where: 'Beyond the dissertation (issue: distributed NMPC at the scale Sec. 3.3 cannot reach)'
  statement: 'Distributed NMPC on random swaps (the scale study''s jittered circle, antipodal goals): at every m <= 12 every robot ends within the goal tolerance (0.1 m) of its goal.'
  paper: not in the dissertation
  unit: fraction of cases (m <= 12) with every robot within 0.1 m at the end
  kind: target
  machine_dependent: true
  metric: distributed_random:all_reached_fraction
  band:
    min: 1.0
  band_reason: 'The issue''s target (every robot within the stop tolerance), written before the run; the tolerance is the study''s goal_position_tolerance_m. Machine-dependent: each robot''s solve is capped in CPU time, so which steps fall back depends on the machine.'
  note: 'Distributed NMPC (mamp.nmpc.distributed, docs/distributed-nmpc.md), random swaps (the scale study''s jittered circle, antipodal goals), m = 2, 6, 12 with 3 seeds each and m = 16, 24 with seed 1 by default (the full sweep: m = 2 ... 24, 3 seeds each; the targets judge m <= 12); one Jacobi round, latency = the slowest robot''s solve (every robot on its own computer), steps after the first. The loop ends when every robot''s own ||x_i - x_ref,i|| < delta = 0.05 (Algorithm 1 per robot) or at 30 s.'

- id: nmpc_pose.distributed_random_no_collision
  study: nmpc_pose
  where: 'Beyond the dissertation (issue: distributed NMPC at the scale Sec. 3.3 cannot reach)'
  statement: 'Distributed NMPC on random swaps (the scale study''s jittered circle, antipodal goals): no two robots come closer than d_min = 0.3 m at any instant, recomputed from the exact plant between samples (10 pieces per Ts), in any case of the sweep.'
  paper: not in the dissertation
  unit: cases with a collision (distance < d_min between samples)
  kind: target
  metric: distributed_random:all_collisions
  band:
    equals: 0
  band_reason: 'The safety argument of mamp.nmpc.distributed (prediction = plant, shifted plans as fallback, commit test, between-samples separation D) guarantees it whatever the timing, so it is not machine-dependent; written before the run.'
  note: 'Distributed NMPC (mamp.nmpc.distributed, docs/distributed-nmpc.md), random swaps (the scale study''s jittered circle, antipodal goals), m = 2, 6, 12 with 3 seeds each and m = 16, 24 with seed 1 by default (the full sweep: m = 2 ... 24, 3 seeds each; the targets judge m <= 12); one Jacobi round, latency = the slowest robot''s solve (every robot on its own computer), steps after the first.'

- id: nmpc_pose.distributed_circle_latency_median
  study: nmpc_pose
  where: 'Beyond the dissertation (issue: distributed NMPC at the scale Sec. 3.3 cannot reach)'
  statement: 'Distributed NMPC on circle swaps (evenly spaced starts, antipodal goals): at every m <= 12 the median step latency is at most Ts / 10.'
  paper: not in the dissertation
  unit: worst case's median latency / Ts
  kind: target
  machine_dependent: true
  metric: distributed_circle:latency_median_over_ts_max
  alternatives:
    cpu_time_of_this_process: distributed_circle:cpu_latency_median_over_ts_max
  band:
    max: 0.1
  band_reason: 'The issue''s target (median <= Ts/10 at every m <= 12), written before the run; the worst case over m and seeds (never a sum).'
  note: 'Distributed NMPC (mamp.nmpc.distributed, docs/distributed-nmpc.md), circle swaps (evenly spaced starts, antipodal goals), m = 2, 6, 12 with 3 seeds each and m = 16, 24 with seed 1 by default (the full sweep: m = 2 ... 24, 3 seeds each; the targets judge m <= 12); one Jacobi round, latency = the slowest robot''s solve (every robot on its own computer), steps after the first.'

- id: nmpc_pose.distributed_circle_latency_p99
  study: nmpc_pose
  where: 'Beyond the dissertation (issue: distributed NMPC at the scale Sec. 3.3 cannot reach)'
  statement: 'Distributed NMPC on circle swaps (evenly spaced starts, antipodal goals): at every m <= 12 the 99th percentile of the step latency is at most Ts / 2.'
  paper: not in the dissertation
  unit: worst case's p99 latency / Ts
  kind: target
  machine_dependent: true
  metric: distributed_circle:latency_p99_over_ts_max
  alternatives:
    cpu_time_of_this_process: distributed_circle:cpu_latency_p99_over_ts_max
  band:
    max: 0.5
  band_reason: 'The issue''s target (p99 <= Ts/2 at every m <= 12), written before the run; the worst case over m and seeds.'
  note: 'Distributed NMPC (mamp.nmpc.distributed, docs/distributed-nmpc.md), circle swaps (evenly spaced starts, antipodal goals), m = 2, 6, 12 with 3 seeds each and m = 16, 24 with seed 1 by default (the full sweep: m = 2 ... 24, 3 seeds each; the targets judge m <= 12); one Jacobi round, latency = the slowest robot''s solve (every robot on its own computer), steps after the first.'

- id: nmpc_pose.distributed_circle_latency_max
  study: nmpc_pose
  where: 'Beyond the dissertation (issue: distributed NMPC at the scale Sec. 3.3 cannot reach)'
  statement: 'Distributed NMPC on circle swaps (evenly spaced starts, antipodal goals): at every m <= 12 no step takes Ts or longer.'
  paper: not in the dissertation
  unit: worst case's max latency / Ts
  kind: target
  machine_dependent: true
  metric: distributed_circle:latency_max_over_ts_max
  alternatives:
    cpu_time_of_this_process: distributed_circle:cpu_latency_max_over_ts_max
  band:
    max: 0.999
  band_reason: 'The issue''s target (max < Ts, strictly: 0.999), written before the run; the worst step of every case with m <= 12.'
  note: 'Distributed NMPC (mamp.nmpc.distributed, docs/distributed-nmpc.md), circle swaps (evenly spaced starts, antipodal goals), m = 2, 6, 12 with 3 seeds each and m = 16, 24 with seed 1 by default (the full sweep: m = 2 ... 24, 3 seeds each; the targets judge m <= 12); one Jacobi round, latency = the slowest robot''s solve (every robot on its own computer), steps after the first.'

- id: nmpc_pose.distributed_circle_reached
  study: nmpc_pose
  where: 'Beyond the dissertation (issue: distributed NMPC at the scale Sec. 3.3 cannot reach)'
  statement: 'Distributed NMPC on circle swaps (evenly spaced starts, antipodal goals): at every m <= 12 every robot ends within the goal tolerance (0.1 m) of its goal.'
  paper: not in the dissertation
  unit: fraction of cases (m <= 12) with every robot within 0.1 m at the end
  kind: target
  machine_dependent: true
  metric: distributed_circle:all_reached_fraction
  band:
    min: 1.0
  band_reason: 'The issue''s target (every robot within the stop tolerance), written before the run; the tolerance is the study''s goal_position_tolerance_m. Machine-dependent: each robot''s solve is capped in CPU time, so which steps fall back depends on the machine.'
  note: 'Distributed NMPC (mamp.nmpc.distributed, docs/distributed-nmpc.md), circle swaps (evenly spaced starts, antipodal goals), m = 2, 6, 12 with 3 seeds each and m = 16, 24 with seed 1 by default (the full sweep: m = 2 ... 24, 3 seeds each; the targets judge m <= 12); one Jacobi round, latency = the slowest robot''s solve (every robot on its own computer), steps after the first. The loop ends when every robot''s own ||x_i - x_ref,i|| < delta = 0.05 (Algorithm 1 per robot) or at 30 s.'

- id: nmpc_pose.distributed_circle_no_collision
  study: nmpc_pose
  where: 'Beyond the dissertation (issue: distributed NMPC at the scale Sec. 3.3 cannot reach)'
  statement: 'Distributed NMPC on circle swaps (evenly spaced starts, antipodal goals): no two robots come closer than d_min = 0.3 m at any instant, recomputed from the exact plant between samples (10 pieces per Ts), in any case of the sweep.'
  paper: not in the dissertation
  unit: cases with a collision (distance < d_min between samples)
  kind: target
  metric: distributed_circle:all_collisions
  band:
    equals: 0
  band_reason: 'The safety argument of mamp.nmpc.distributed (prediction = plant, shifted plans as fallback, commit test, between-samples separation D) guarantees it whatever the timing, so it is not machine-dependent; written before the run.'
  note: 'Distributed NMPC (mamp.nmpc.distributed, docs/distributed-nmpc.md), circle swaps (evenly spaced starts, antipodal goals), m = 2, 6, 12 with 3 seeds each and m = 16, 24 with seed 1 by default (the full sweep: m = 2 ... 24, 3 seeds each; the targets judge m <= 12); one Jacobi round, latency = the slowest robot''s solve (every robot on its own computer), steps after the first.'

- id: nmpc_pose.experiments
  study: nmpc_pose
  where: Sec. 3.3 (introduction), Sec. 3.3.4, Figs 3.25, 3.27, 3.29, 3.31, 3.33, 3.35, 3.37, 3.39, 3.41
  statement: 'The physical experiments with Turtlebot3 Burger robots (Scenarios 1-3 and m = 1-3): all robots reach their goals
    without collisions or deadlock.'
  paper: 'reported: all robots reach their goals in the 6 scenarios (m = 1-6)'
  unit: ''
  kind: not-computational
  note: Not run here; the experiment-condition and simulation scenarios are kinematic simulations with the dissertation's
    parameters (exact unicycle plant).

- id: nmpc_pose.gazebo
  study: nmpc_pose
  where: Sec. 3.3 (introduction), Sec. 3.3.4, Figs 3.24, 3.26, 3.28
  statement: 'The Gazebo simulations of the six scenarios (Scenarios 1-3 in Figs 3.24, 3.26, 3.28; m = 1-3 in the videos),
    robot simulator with dynamics and ROS in the loop: all robots reach their goals without collisions or deadlock.'
  paper: 'reported: all robots reach their goals in the 6 scenarios (m = 1-6)'
  unit: ''
  kind: not-computational
  note: Not run here; the experiment-condition and simulation scenarios are kinematic simulations with the dissertation's
    parameters (exact unicycle plant).

- id: nmpc_pose.stability_theorem
  study: nmpc_pose
  where: Theorem 3.3.7, Eq. 3.74-3.75
  statement: Asymptotic stability without terminal cost or constraint for a positive performance index gamma_Np.
  paper: proved
  unit: ''
  kind: not-computational
  note: A proof, not a computation; the plateau claim shows the practical offset of the closed loop without terminal ingredients.

# The author's Sec. 3.3 scripts replayed (issue 27; src/mamp/nmpc_pose/author.py, scenarios author_*). Targets: they
# are about the author's scripts, not the dissertation's text. Bands written before the first run of any author_*
# scenario; the hand replay behind issue 27 had measured 0.031 m, cost 3851.9 / 3846.7, stop test 0.1024 and
# 8 / 15 / 13 failed solves (ours 0 / 5 / 0).

- id: nmpc_pose.author_fourth.agrees_with_reference
  study: nmpc_pose
  where: the author's fourth_scenario.py (Scenario 1, Fig. 3.24), Table 3.1
  statement: 'Replayed on Scenario 1, the author''s 4-robot script drives the robots along the paths of our reference configuration
    (sc1_sim''s problem): the largest distance between the same robot in the two runs stays within the goal tolerance.'
  paper: n/a (the author's script)
  unit: m (largest position difference over the run)
  kind: target
  metric: author_fourth:max_position_difference_m
  band: {max: 0.1}
  band_reason: 'The NLPs differ only where the script''s distance rows sit on the fixed X(0) (inactive while every measured pair
    is beyond d_min), by its shifted guess (a different start for IPOPT towards the same local optimum) and by applying failed
    iterates; 0.1 m is the goal tolerance of every reach claim: within it the two runs cannot be told apart by any claim. The
    hand replay measured 0.031 m; the band is not centred on it.'
  note: Both runs in one process (compare_reference), same exact plant and Ts; a shorter run is held at its last pose.
  known_failure:
    cause: undecided
    settle: 'Measured once after this run (diagnostic, not registered): with robot 1 started 5 cm off the square, the script
      with every defect on stays within 0.011 m of ours over the whole run, reaches at the same time (15.0 s), costs 1.0006
      times ours and spins no robot; so the gap on the exact square comes from the branch that rounding picks there (in the
      script''s branch robot 4 passes +pi and spins). Settled by the numeric personalities on the exact square: if the
      script''s runs spin a robot in every personality and ours never, the gap is the script''s heading defect (dissertation,
      author_code); if the branches mix, the largest position difference is our ill-posed measure (reproduction, reading).'
    reason: 'Two mechanisms, not yet separated. (1) Scenario 1 is a symmetric square: which of its mirror-image or competing
      plans a solve picks is decided by rounding (measured: the replay''s first 2 s differ from ours by 6.7 cm with every
      defect on, by 0 with the continuous heading, whose only difference is the last bit of the odometry heading; our own
      reference with the starts perturbed by 1e-12 is 0.31 m from itself at t = 4.9 s). (2) The script''s heading defect:
      robot 4 (goal heading 2.356) passes +pi at t = 11.4 s, is read 2 pi from its goal and turns a full turn (full_turns
      = 1), reaching 1 s later; with the heading read continuously the whole replay stayed within 0.014 m of ours (one
      diagnostic run, not registered). This run: 0.358 m (robot 4 at t = 14.2 s).'
    evidence: tests/test_nmpc_pose_author.py::test_unwrapped_comparison_plans_a_full_turn_past_pi
    expected: {min: 0.1, max: 0.6}

- id: nmpc_pose.author_fourth.cost_ratio
  study: nmpc_pose
  where: the author's fourth_scenario.py, Eq. 3.67
  statement: 'The replayed script''s closed-loop cost (Eq. 3.67 along the plant) equals our reference''s on Scenario 1 to within
    1 %.'
  paper: n/a (the author's script)
  unit: closed-loop cost, script / ours
  kind: target
  metric: author_fourth:cost_ratio
  band: {min: 0.99, max: 1.01}
  band_reason: 'The same 1 % as the engine''s cost targets (rti_cost_*): a smaller gap is the solvers'' path, a larger one a different
    closed loop. Heading errors are wrapped in both costs, so a spin is paid for its turning, not for a 2 pi label.'
  note: Sum over the run of the stage cost of Eq. 3.67 with Q, R of Eq. 3.79.

- id: nmpc_pose.author_fourth.same_time_to_goal
  study: nmpc_pose
  where: the author's fourth_scenario.py
  statement: The replayed script and our reference bring every robot within the goal tolerance at the same time (Scenario 1).
  paper: n/a (the author's script)
  unit: s (absolute difference of the times to goal)
  kind: target
  metric: author_fourth:time_to_goal_difference_s
  band: {max: 0.5}
  band_reason: Five samples of Ts = 0.1 s; the robots cross the 0.1-m tolerance at about 0.2 m/s, so a few-cm difference in
    the paths moves the crossing by at most a few samples.
  note: Time to goal = first time after which every robot stays within 0.1 m of its goal position.
  known_failure:
    cause: undecided
    settle: 'As nmpc_pose.author_fourth.agrees_with_reference: with robot 1 started 5 cm off the square (diagnostic, once)
      both reach at 15.0 s; settled by the numeric personalities on the exact square (does the script''s branch always spin).'
    reason: 'Two mechanisms, not yet separated. (1) Scenario 1 is a symmetric square: which of its mirror-image or competing
      plans a solve picks is decided by rounding (measured: the replay''s first 2 s differ from ours by 6.7 cm with every
      defect on, by 0 with the continuous heading, whose only difference is the last bit of the odometry heading; our own
      reference with the starts perturbed by 1e-12 is 0.31 m from itself at t = 4.9 s). (2) The script''s heading defect:
      robot 4 (goal heading 2.356) passes +pi at t = 11.4 s, is read 2 pi from its goal and turns a full turn (full_turns
      = 1), reaching 1 s later; with the heading read continuously the whole replay stayed within 0.014 m of ours (one
      diagnostic run, not registered). This run: 15.8 s against 14.8 s, robot 4 the last to arrive after its spin.'
    evidence: tests/test_nmpc_pose_author.py::test_unwrapped_comparison_plans_a_full_turn_past_pi
    expected: {min: 0.5, max: 3.0}

- id: nmpc_pose.author_fourth.failed_solves
  study: nmpc_pose
  where: the author's fourth_scenario.py (distance rows on X[:, k], k = 0..N-1)
  statement: 'The script''s rows on the fixed, measured X(0) make some of its solves infeasible on Scenario 1, where our reference
    fails none.'
  paper: n/a (the author's script)
  unit: failed solves
  kind: target
  metric: author_fourth:failures
  band: {min: 1, max: 30}
  band_reason: 'Whenever the exact plant ends a pair inside d_min (mm-level Euler mismatch, Ts = 0.1 s), the next NLP has an
    infeasible row at k = 0; how often that happens depends on the crossing, so only its existence is pinned (at least one), and
    30 (10 % of the 300 steps) bounds a count that would mean a different closed loop.'
  note: A failed solve is any IPOPT return without success; the script applies the iterate anyway (on_failure iterate).

- id: nmpc_pose.author_fourth.failures_from_stage0_rows
  study: nmpc_pose
  where: the author's fourth_scenario.py
  statement: Most of the script's failed solves on Scenario 1 start from a measured pair inside d_min (the infeasible k = 0 row).
  paper: n/a (the author's script)
  unit: fraction of failed solves with a measured pair inside d_min
  kind: target
  metric: '{author_fourth:failures_measured_inside_dmin} / max({author_fourth:failures}, 1)'
  band: {min: 0.75}
  band_reason: 'The mechanism explains a failure at once only when the measured pair is inside d_min; a failed step next to one
    (started from an applied infeasible iterate) may fail for a neighbouring reason, so three quarters, not all, are pinned.'
  note: A count of steps, both from the replay.

- id: nmpc_pose.author_fourth.stop_test_not_met
  study: nmpc_pose
  where: the author's fourth_scenario.py (while LA.norm(x0 - xs) > 5e-2), Algorithm 1
  statement: Replayed on Scenario 1, the author's script never meets its own stop test delta = 0.05.
  paper: n/a (the author's script)
  unit: the script's ||x0 - xs|| (measured heading), smallest over the run
  kind: target
  metric: author_fourth:script_stop_norm_min
  band: {min: 0.05, max: 0.2}
  band_reason: 'The fixed-point mechanism of nmpc_pose.sc1_plateau, written from it: without a terminal cost the loop settles
    with each of the four robots within the 0.1-m tolerance but off its goal, so the norm lies between delta and sqrt(4) x 0.1.'
  note: The norm the script's while loop tests, on the measured state (odometry heading 2 arcsin(qz)).

- id: nmpc_pose.author_fifth.failed_solves
  study: nmpc_pose
  where: the author's fifth_scenario.py (5 robots)
  statement: The 5-robot script's rows on the fixed X(0) make some of its solves infeasible.
  paper: n/a (the author's script)
  unit: failed solves
  kind: target
  metric: author_fifth:failures
  band: {min: 1, max: 40}
  band_reason: 'As for the 4-robot script: the existence is pinned, and 40 (over 10 % of the 300 steps) bounds a count that
    would mean a different closed loop; five robots crossing one corridor meet d_min more often than four.'
  note: A failed solve is any IPOPT return without success.

- id: nmpc_pose.author_fifth.failures_from_stage0_rows
  study: nmpc_pose
  where: the author's fifth_scenario.py
  statement: Most of the 5-robot script's failed solves start from a measured pair inside d_min.
  paper: n/a (the author's script)
  unit: fraction of failed solves with a measured pair inside d_min
  kind: target
  metric: '{author_fifth:failures_measured_inside_dmin} / max({author_fifth:failures}, 1)'
  band: {min: 0.5}
  band_reason: 'The same mechanism; our own reference fails some steps of this problem without the k = 0 rows (warm-start
    infeasibility reports), so the script may share those too: half, not three quarters, are pinned.'
  note: A count of steps, both from the replay.

- id: nmpc_pose.author_sixth.failed_solves
  study: nmpc_pose
  where: the author's sixth_scenario.py (6 robots, Ts = 0.3 s)
  statement: The hexagon script's rows on the fixed X(0) make some of its solves infeasible.
  paper: n/a (the author's script)
  unit: failed solves
  kind: target
  metric: author_sixth:failures
  band: {min: 1, max: 40}
  band_reason: 'At Ts = 0.3 s the exact plant ends converging pairs cm inside the Euler prediction, so infeasible k = 0 rows are
    expected; 40 (a third of the 117 steps) bounds a count that would mean a different closed loop.'
  note: A failed solve is any IPOPT return without success.

- id: nmpc_pose.author_sixth.failures_from_stage0_rows
  study: nmpc_pose
  where: the author's sixth_scenario.py
  statement: Most of the hexagon script's failed solves start from a measured pair inside d_min.
  paper: n/a (the author's script)
  unit: fraction of failed solves with a measured pair inside d_min
  kind: target
  metric: '{author_sixth:failures_measured_inside_dmin} / max({author_sixth:failures}, 1)'
  band: {min: 0.75}
  band_reason: As for the 4-robot script (a failed step next to an infeasible one may fail for a neighbouring reason).
  note: A count of steps, both from the replay.

- id: nmpc_pose.author_sixth.reference_no_failures
  study: nmpc_pose
  where: the author's sixth_scenario.py (Ts = 0.3 s; Table 3.1 has 0.35 s)
  statement: 'At the hexagon script''s Ts = 0.3 s our reference configuration solves every step of the same problem (the false
    infeasibility reports of sc3_sim belong to Ts = 0.35 s).'
  paper: n/a (the author's script)
  unit: failed solves of our reference on the script's problem
  kind: target
  metric: author_sixth:reference_failures
  band: {max: 0}
  band_reason: A predicate (any failed step fails it); written before the run from the hand replay's count.
  note: compare_reference runs our configuration (kind pose) on the script's numbers.
  repaired_by: [nmpc_pose.sc3_sim_soft.no_solver_failures]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, the mechanism of sc3_sim at Ts = 0.35 s: 5 steps (k = 13-15, 26-27) end Infeasible_Problem_Detected after the
      exact plant put a pair 0.5-2.6 cm inside d_min, yet each of them, solved afresh from rest, succeeds: a local
      infeasibility of IPOPT from our shifted warm start, not an infeasible NLP (Eq. 3.69''s rows start at X(1)). The robust
      step with soft rows is the engine''s repair of that report (sc3_sim_soft, the same hexagon at Ts = 0.35 s); the hand
      replay behind issue 27 had counted 0 here.'
    evidence: tests/test_nmpc_pose_author.py::test_our_reference_reports_on_the_hexagon_at_ts_0_3_are_false_alarms_of_the_warm_start
    expected: {min: 1, max: 10}

# ---------------------------------------------------------------- Sec. 3.4 nmpc_cbf

# Claims of the nmpc_cbf study (Sec. 3.4, issue 12). Bands written and committed before the runs that measure them;
# the known_failure entries were added after the run (the bands unchanged).

- id: nmpc_cbf.cross_free_cbc01.no_collision
  study: nmpc_cbf
  where: Fig. 3.45, Sec. 3.4.3
  statement: 'Intersection Cross without obstacles, continuous CBCs, beta = 0.1: no robot-robot or robot-obstacle collision
    (recomputed from the plant between samples).'
  paper: collision-free
  unit: 'm (smallest clearance: distance minus the sum of radii)'
  kind: qualitative
  metric: cross_free_cbc01:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1 mm for a pair), and between
    samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1 mm; 2 mm covers both
    (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed from the plant re-integrated
    at Ts / 10, robot-robot and robot-obstacle.'
  note: 'Primary: robot-robot and robot-obstacle together; alternatives: each alone, and at the samples only.'
  alternatives:
    robot_robot: cross_free_cbc01:min_robot_clearance_m
    robot_robot_at_samples: cross_free_cbc01:min_robot_clearance_samples_m
  readings:
    discrete:
      metric: cross_free_dcbc01:min_clearance_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario cross_free_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'

- id: nmpc_cbf.cross_free_cbc01.cbc_holds
  study: nmpc_cbf
  where: Sec. 3.4.2 (recursive feasibility, statement (b)), Eq. 3.84, 3.86, 3.88
  statement: 'Intersection Cross without obstacles, continuous CBCs, beta = 0.1: the CBCs hold along the plant''s
    trajectory, between samples too (each input held over its interval), in the form imposed.'
  paper: CBCs satisfied
  unit: 'm^2/s (continuous form) or m^2 (discrete form): smallest residual over steps and barriers'
  kind: qualitative
  metric: cross_free_cbc01:cbc_residual_between_samples_min
  band:
    min: -0.0001
  band_reason: 'Since issue 27 the predicate judges the plant, not the solver: grad h . f(x(t), u(k)) + beta h(x(t)) >= 0
    at every t = t_k + j Ts / S (S = substeps) with the input held, the condition whose hold along the
    continuous-time plant makes the safe set forward invariant (Eq. 3.84, 3.86, 3.88). At t_k it is the NLP''s own
    k = 0 row, so the former predicate (alternative at_samples) held up to IPOPT''s tolerance by construction;
    between samples the held input is not re-checked, and the text says the CBCs are satisfied: the band allows
    only that tolerance (constr_viol_tol = 1e-4), written before any between-samples value was computed.'
  note: 'Primary: every applied step (fallbacks included); alternatives: the steps solved that step only, and the other form''s
    residual (not imposed).'
  alternatives:
    at_samples: cross_free_cbc01:cbc_residual_imposed_min
    between_samples_solved_steps_only: cross_free_cbc01:cbc_residual_between_samples_min_solved
    solved_steps_only: cross_free_cbc01:cbc_residual_imposed_min_solved
    discrete_form: cross_free_cbc01:cbc_residual_discrete_min
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'The NMPC imposes Eq. 3.84 at the samples (on the Euler prediction); between samples the input is held while the offset point''s velocity turns at omega, so the residual r = 2 (p - z) . p'' + beta h changes at r'' = 2 |p''|^2 + 2 omega (p - z) . J p'' + 2 beta (p - z) . p'', negative whenever a robot passes a barrier turning towards it with |omega| d > |p''|: a row active at the sample (r = 0) is violated right after it. The bound over one Ts, Ts (2 s^2 + 2 omega_max d s) = 0.05 m^2/s for two robots at the bounds, covers the run''s smallest residual. The text''s sampled condition (Sec. 3.4.2, statement (b)) cannot make the continuous-time condition hold between samples; the clearances stay within the 2-mm band (no collision).'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_cbc_active_at_a_sample_fails_between_samples_when_the_robot_turns_towards_the_obstacle
    expected:
      min: -0.05
      max: 0.0

- id: nmpc_cbf.cross_free_cbc01.returns
  study: nmpc_cbf
  where: Fig. 3.45, Sec. 3.4.3
  statement: 'Intersection Cross without obstacles, continuous CBCs, beta = 0.1: after avoiding, every robot is stabilized
    again to its desired trajectory.'
  paper: returns to the trajectory
  unit: m (largest position error over the last second of the run)
  kind: qualitative
  metric: cross_free_cbc01:max_tracking_error_window_m
  band:
    max: 0.05
  band_reason: 'Our predicate for ''the robot is steered away ... and thereafter is stabilized again to the trajectory'' (Sec.
    3.4.3): every robot''s position error from its desired trajectory is at most tracking_tolerance_m = 5 cm (chosen: a third
    of the safety radius) over the last settle_window_s = 1 s of the run. The desired trajectories keep moving straight at
    0.1 m/s to the end of the run; their last conflict (a crossing, lane change or obstacle passage) is over by t = 15 s,
    which leaves 25 s of the 40-s run (issue 27; the 18-s runs before it left 3 s), so this is the return after the last
    avoidance. Band unchanged since it was written.'
  note: 'Alternatives: the largest error over the whole run, and the mean error (how far the run strays), reported only.'
  alternatives:
    max_over_run: cross_free_cbc01:max_tracking_error_m
    mean_over_run: cross_free_cbc01:mean_tracking_error_m
  readings:
    discrete:
      metric: cross_free_dcbc01:max_tracking_error_window_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario cross_free_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'
    settled:
      metric: cross_free_cbc01_settled:max_tracking_error_window_m
      note: 'The same run continued until a displaced robot has settled by the loop''s own time constant (scenario cross_free_cbc01_settled: 100 s, the last designed conflict over by 15 s, then 5 tau with tau = 15-17 s from the linearized loop, tests/test_nmpc_cbf_theory.py); rule written before the run.'
  known_failure:
    cause: reproduction
    choice: run_length
    reason: 'The loop closes a sideways offset with a time constant tau = 15-17 s (the text''s Q, R, Np = 30, Ts at v_d = 0.1 m/s, a = 0.05 m: the receding-horizon LQR of the linearized model, a separate code path). The last robot to leave its conflict is 0.27 m off at t = 20 s and decays as exp(-t / 16 s) to 0.081 m at 40 s: 40 s is too short by about 8 s for 5 cm, a run length of ours. The repair reading settled runs the same scenario for 100 s (the last conflict''s end plus 5 tau, rule written before the run).'
    evidence: tests/test_nmpc_cbf_theory.py::test_the_text_s_tracking_loop_closes_a_sideways_offset_with_a_16_s_time_constant
    expected:
      min: 0.05
      max: 0.3

- id: nmpc_cbf.cross_free_cbc01.no_deadlock
  study: nmpc_cbf
  where: Sec. 3.4.2 (deadlock-free), Fig. 3.45, Sec. 3.4.3
  statement: 'Intersection Cross without obstacles, continuous CBCs, beta = 0.1: no deadlock: every robot reaches the end
    of its path.'
  paper: deadlock-free
  unit: m (largest final distance from the path's end)
  kind: qualitative
  metric: cross_free_cbc01:max_end_distance_m
  band:
    max: 0.1
  band_reason: 'No deadlock (Sec. 3.4.2: ''deadlock-free navigation by the robots is guaranteed if we set a large enough prediction
    horizon''): every robot ends within end_tolerance_m = 0.1 m of the end of its path, its desired position at the end of
    the run (chosen: Sec. 3.3''s goal tolerance, the Burger''s enclosing radius): a robot held back for good ends farther
    behind.'
  note: chosen tolerance
  readings:
    discrete:
      metric: cross_free_dcbc01:max_end_distance_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario cross_free_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'
    settled:
      metric: cross_free_cbc01_settled:max_end_distance_m
      note: 'The same run continued until a displaced robot has settled by the loop''s own time constant (scenario cross_free_cbc01_settled: 100 s, the last designed conflict over by 15 s, then 5 tau with tau = 15-17 s from the linearized loop, tests/test_nmpc_cbf_theory.py); rule written before the run.'

- id: nmpc_cbf.cross_obs_cbc01.no_collision
  study: nmpc_cbf
  where: Fig. 3.45, Sec. 3.4.3
  statement: 'Intersection Cross with three obstacles, continuous CBCs, beta = 0.1: no robot-robot or robot-obstacle collision
    (recomputed from the plant between samples).'
  paper: collision-free
  unit: 'm (smallest clearance: distance minus the sum of radii)'
  kind: qualitative
  metric: cross_obs_cbc01:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1 mm for a pair), and between
    samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1 mm; 2 mm covers both
    (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed from the plant re-integrated
    at Ts / 10, robot-robot and robot-obstacle.'
  note: 'Primary: robot-robot and robot-obstacle together; alternatives: each alone, and at the samples only.'
  alternatives:
    robot_robot: cross_obs_cbc01:min_robot_clearance_m
    robot_robot_at_samples: cross_obs_cbc01:min_robot_clearance_samples_m
    robot_obstacle: cross_obs_cbc01:min_obstacle_clearance_m
    robot_obstacle_at_samples: cross_obs_cbc01:min_obstacle_clearance_samples_m
  readings:
    discrete:
      metric: cross_obs_dcbc01:min_clearance_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario cross_obs_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'

- id: nmpc_cbf.cross_obs_cbc01.cbc_holds
  study: nmpc_cbf
  where: Sec. 3.4.2 (recursive feasibility, statement (b)), Eq. 3.84, 3.86, 3.88
  statement: 'Intersection Cross with three obstacles, continuous CBCs, beta = 0.1: the CBCs hold along the plant''s
    trajectory, between samples too (each input held over its interval), in the form imposed.'
  paper: CBCs satisfied
  unit: 'm^2/s (continuous form) or m^2 (discrete form): smallest residual over steps and barriers'
  kind: qualitative
  metric: cross_obs_cbc01:cbc_residual_between_samples_min
  band:
    min: -0.0001
  band_reason: 'Since issue 27 the predicate judges the plant, not the solver: grad h . f(x(t), u(k)) + beta h(x(t)) >= 0
    at every t = t_k + j Ts / S (S = substeps) with the input held, the condition whose hold along the
    continuous-time plant makes the safe set forward invariant (Eq. 3.84, 3.86, 3.88). At t_k it is the NLP''s own
    k = 0 row, so the former predicate (alternative at_samples) held up to IPOPT''s tolerance by construction;
    between samples the held input is not re-checked, and the text says the CBCs are satisfied: the band allows
    only that tolerance (constr_viol_tol = 1e-4), written before any between-samples value was computed.'
  note: 'Primary: every applied step (fallbacks included); alternatives: the steps solved that step only, and the other form''s
    residual (not imposed).'
  alternatives:
    at_samples: cross_obs_cbc01:cbc_residual_imposed_min
    between_samples_solved_steps_only: cross_obs_cbc01:cbc_residual_between_samples_min_solved
    solved_steps_only: cross_obs_cbc01:cbc_residual_imposed_min_solved
    discrete_form: cross_obs_cbc01:cbc_residual_discrete_min
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'The NMPC imposes Eq. 3.84 at the samples (on the Euler prediction); between samples the input is held while the offset point''s velocity turns at omega, so the residual r = 2 (p - z) . p'' + beta h changes at r'' = 2 |p''|^2 + 2 omega (p - z) . J p'' + 2 beta (p - z) . p'', negative whenever a robot passes a barrier turning towards it with |omega| d > |p''|: a row active at the sample (r = 0) is violated right after it. The bound over one Ts, Ts (2 s^2 + 2 omega_max d s) = 0.05 m^2/s for two robots at the bounds, covers the run''s smallest residual. The text''s sampled condition (Sec. 3.4.2, statement (b)) cannot make the continuous-time condition hold between samples; the clearances stay within the 2-mm band (no collision).'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_cbc_active_at_a_sample_fails_between_samples_when_the_robot_turns_towards_the_obstacle
    expected:
      min: -0.05
      max: 0.0

- id: nmpc_cbf.cross_obs_cbc01.returns
  study: nmpc_cbf
  where: Fig. 3.45, Sec. 3.4.3
  statement: 'Intersection Cross with three obstacles, continuous CBCs, beta = 0.1: after avoiding, every robot is stabilized
    again to its desired trajectory.'
  paper: returns to the trajectory
  unit: m (largest position error over the last second of the run)
  kind: qualitative
  metric: cross_obs_cbc01:max_tracking_error_window_m
  band:
    max: 0.05
  band_reason: 'Our predicate for ''the robot is steered away ... and thereafter is stabilized again to the trajectory'' (Sec.
    3.4.3): every robot''s position error from its desired trajectory is at most tracking_tolerance_m = 5 cm (chosen: a third
    of the safety radius) over the last settle_window_s = 1 s of the run. The desired trajectories keep moving straight at
    0.1 m/s to the end of the run; their last conflict (a crossing, lane change or obstacle passage) is over by t = 15 s,
    which leaves 25 s of the 40-s run (issue 27; the 18-s runs before it left 3 s), so this is the return after the last
    avoidance. Band unchanged since it was written.'
  note: 'Alternatives: the largest error over the whole run, and the mean error (how far the run strays), reported only.'
  alternatives:
    max_over_run: cross_obs_cbc01:max_tracking_error_m
    mean_over_run: cross_obs_cbc01:mean_tracking_error_m
  readings:
    discrete:
      metric: cross_obs_dcbc01:max_tracking_error_window_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario cross_obs_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'
      known_failure:
        cause: undecided
        settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
        reason: 'The discrete form (beta per sample) stalls in front of the obstacles too: At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of cross_obs_cbc01 are still 3.6 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
        evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
        expected: {min: 0.1, max: 5.65}
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of cross_obs_cbc01 are still 3.6 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.cross_obs_cbc01.no_deadlock
  study: nmpc_cbf
  where: Sec. 3.4.2 (deadlock-free), Fig. 3.45, Sec. 3.4.3
  statement: 'Intersection Cross with three obstacles, continuous CBCs, beta = 0.1: no deadlock: every robot reaches the end
    of its path.'
  paper: deadlock-free
  unit: m (largest final distance from the path's end)
  kind: qualitative
  metric: cross_obs_cbc01:max_end_distance_m
  band:
    max: 0.1
  band_reason: 'No deadlock (Sec. 3.4.2: ''deadlock-free navigation by the robots is guaranteed if we set a large enough prediction
    horizon''): every robot ends within end_tolerance_m = 0.1 m of the end of its path, its desired position at the end of
    the run (chosen: Sec. 3.3''s goal tolerance, the Burger''s enclosing radius): a robot held back for good ends farther
    behind.'
  note: chosen tolerance
  readings:
    discrete:
      metric: cross_obs_dcbc01:max_end_distance_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario cross_obs_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'
      known_failure:
        cause: undecided
        settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
        reason: 'The discrete form (beta per sample) stalls in front of the obstacles too: At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of cross_obs_cbc01 are still 3.6 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
        evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
        expected: {min: 0.1, max: 5.65}
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of cross_obs_cbc01 are still 3.6 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.cross_obs_cbc02.no_collision
  study: nmpc_cbf
  where: Fig. 3.45, Sec. 3.4.3
  statement: 'Intersection Cross with three obstacles, continuous CBCs, beta = 0.2: no robot-robot or robot-obstacle collision
    (recomputed from the plant between samples).'
  paper: collision-free
  unit: 'm (smallest clearance: distance minus the sum of radii)'
  kind: qualitative
  metric: cross_obs_cbc02:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1 mm for a pair), and between
    samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1 mm; 2 mm covers both
    (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed from the plant re-integrated
    at Ts / 10, robot-robot and robot-obstacle.'
  note: 'Primary: robot-robot and robot-obstacle together; alternatives: each alone, and at the samples only.'
  alternatives:
    robot_robot: cross_obs_cbc02:min_robot_clearance_m
    robot_robot_at_samples: cross_obs_cbc02:min_robot_clearance_samples_m
    robot_obstacle: cross_obs_cbc02:min_obstacle_clearance_m
    robot_obstacle_at_samples: cross_obs_cbc02:min_obstacle_clearance_samples_m

- id: nmpc_cbf.cross_obs_cbc02.cbc_holds
  study: nmpc_cbf
  where: Sec. 3.4.2 (recursive feasibility, statement (b)), Eq. 3.84, 3.86, 3.88
  statement: 'Intersection Cross with three obstacles, continuous CBCs, beta = 0.2: the CBCs hold along the plant''s
    trajectory, between samples too (each input held over its interval), in the form imposed.'
  paper: CBCs satisfied
  unit: 'm^2/s (continuous form) or m^2 (discrete form): smallest residual over steps and barriers'
  kind: qualitative
  metric: cross_obs_cbc02:cbc_residual_between_samples_min
  band:
    min: -0.0001
  band_reason: 'Since issue 27 the predicate judges the plant, not the solver: grad h . f(x(t), u(k)) + beta h(x(t)) >= 0
    at every t = t_k + j Ts / S (S = substeps) with the input held, the condition whose hold along the
    continuous-time plant makes the safe set forward invariant (Eq. 3.84, 3.86, 3.88). At t_k it is the NLP''s own
    k = 0 row, so the former predicate (alternative at_samples) held up to IPOPT''s tolerance by construction;
    between samples the held input is not re-checked, and the text says the CBCs are satisfied: the band allows
    only that tolerance (constr_viol_tol = 1e-4), written before any between-samples value was computed.'
  note: 'Primary: every applied step (fallbacks included); alternatives: the steps solved that step only, and the other form''s
    residual (not imposed).'
  alternatives:
    at_samples: cross_obs_cbc02:cbc_residual_imposed_min
    between_samples_solved_steps_only: cross_obs_cbc02:cbc_residual_between_samples_min_solved
    solved_steps_only: cross_obs_cbc02:cbc_residual_imposed_min_solved
    discrete_form: cross_obs_cbc02:cbc_residual_discrete_min
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'The NMPC imposes Eq. 3.84 at the samples (on the Euler prediction); between samples the input is held while the offset point''s velocity turns at omega, so the residual r = 2 (p - z) . p'' + beta h changes at r'' = 2 |p''|^2 + 2 omega (p - z) . J p'' + 2 beta (p - z) . p'', negative whenever a robot passes a barrier turning towards it with |omega| d > |p''|: a row active at the sample (r = 0) is violated right after it. The bound over one Ts, Ts (2 s^2 + 2 omega_max d s) = 0.05 m^2/s for two robots at the bounds, covers the run''s smallest residual. The text''s sampled condition (Sec. 3.4.2, statement (b)) cannot make the continuous-time condition hold between samples; the clearances stay within the 2-mm band (no collision).'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_cbc_active_at_a_sample_fails_between_samples_when_the_robot_turns_towards_the_obstacle
    expected:
      min: -0.05
      max: 0.0

- id: nmpc_cbf.cross_obs_cbc02.returns
  study: nmpc_cbf
  where: Fig. 3.45, Sec. 3.4.3
  statement: 'Intersection Cross with three obstacles, continuous CBCs, beta = 0.2: after avoiding, every robot is stabilized
    again to its desired trajectory.'
  paper: returns to the trajectory
  unit: m (largest position error over the last second of the run)
  kind: qualitative
  metric: cross_obs_cbc02:max_tracking_error_window_m
  band:
    max: 0.05
  band_reason: 'Our predicate for ''the robot is steered away ... and thereafter is stabilized again to the trajectory'' (Sec.
    3.4.3): every robot''s position error from its desired trajectory is at most tracking_tolerance_m = 5 cm (chosen: a third
    of the safety radius) over the last settle_window_s = 1 s of the run. The desired trajectories keep moving straight at
    0.1 m/s to the end of the run; their last conflict (a crossing, lane change or obstacle passage) is over by t = 15 s,
    which leaves 25 s of the 40-s run (issue 27; the 18-s runs before it left 3 s), so this is the return after the last
    avoidance. Band unchanged since it was written.'
  note: 'Alternatives: the largest error over the whole run, and the mean error (how far the run strays), reported only.'
  alternatives:
    max_over_run: cross_obs_cbc02:max_tracking_error_m
    mean_over_run: cross_obs_cbc02:mean_tracking_error_m
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of cross_obs_cbc02 are still 3.6 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.cross_obs_cbc02.no_deadlock
  study: nmpc_cbf
  where: Sec. 3.4.2 (deadlock-free), Fig. 3.45, Sec. 3.4.3
  statement: 'Intersection Cross with three obstacles, continuous CBCs, beta = 0.2: no deadlock: every robot reaches the end
    of its path.'
  paper: deadlock-free
  unit: m (largest final distance from the path's end)
  kind: qualitative
  metric: cross_obs_cbc02:max_end_distance_m
  band:
    max: 0.1
  band_reason: 'No deadlock (Sec. 3.4.2: ''deadlock-free navigation by the robots is guaranteed if we set a large enough prediction
    horizon''): every robot ends within end_tolerance_m = 0.1 m of the end of its path, its desired position at the end of
    the run (chosen: Sec. 3.3''s goal tolerance, the Burger''s enclosing radius): a robot held back for good ends farther
    behind.'
  note: chosen tolerance
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of cross_obs_cbc02 are still 3.6 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.cross_obs_dist.no_collision
  study: nmpc_cbf
  where: Sec. 3.3 (Eq. 3.68) in Sec. 3.4's scenarios (issue target)
  statement: 'Intersection Cross with three obstacles, the plain distance constraints of Sec. 3.3 instead of CBCs: no robot-robot
    or robot-obstacle collision (recomputed from the plant between samples).'
  paper: collision-free
  unit: m (smallest clearance)
  kind: target
  metric: cross_obs_dist:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The distance constraints (k = 1..Np) hold on the Euler predictions at the samples;
    the exact plant differs from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1
    mm for a pair), and between samples the clearance dips below its sampled values by about |relative acceleration| Ts^2
    / 8 < 0.1 mm; 2 mm covers both (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed
    from the plant re-integrated at Ts / 10, robot-robot and robot-obstacle.'
  note: 'The comparison the issue asks for: the distance constraint lets a robot reach the boundary of the safe set.'
  alternatives:
    robot_robot: cross_obs_dist:min_robot_clearance_m
    robot_obstacle: cross_obs_dist:min_obstacle_clearance_m

- id: nmpc_cbf.cross.beta_margin
  study: nmpc_cbf
  where: Sec. 3.4.2 (choice of beta)
  statement: 'Intersection Cross with obstacles: ''small values for beta ... avoid the boundary of the safe set by a wide
    margin'': the smallest clearance is larger at beta = 0.1 than at beta = 0.2.'
  paper: wider margin at smaller beta
  unit: m (clearance at beta = 0.1 minus clearance at beta = 0.2)
  kind: qualitative
  metric: '{cross_obs_cbc01:min_clearance_m} - {cross_obs_cbc02:min_clearance_m}'
  band:
    min: 0.001
  band_reason: 'Larger by at least 1 mm: above the plant-model mismatch of a step (0.5 mm per robot), which both runs share,
    so a difference of sampling noise does not count as ''larger''. Primary: robot-robot and robot-obstacle together.'
  note: 'Continuous form, the text''s. Alternatives: robot-robot and robot-obstacle apart.'
  alternatives:
    robot_robot: '{cross_obs_cbc01:min_robot_clearance_m} - {cross_obs_cbc02:min_robot_clearance_m}'
    robot_obstacle: '{cross_obs_cbc01:min_obstacle_clearance_m} - {cross_obs_cbc02:min_obstacle_clearance_m}'
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'In the 40-s runs both betas end in the same jam near the obstacles, on the boundary of the safe set (smallest clearance 1.0 mm at beta = 0.1, 0.7 mm at 0.2): the margin compares two stalls, not two passages. (Lane Merging, where the robots pass before they stall, shows the wider margin at the smaller beta.)'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: -0.005
      max: 0.001

- id: nmpc_cbf.cross.cbc_wider_than_distance
  study: nmpc_cbf
  where: Sec. 3.4.2 against Sec. 3.3 (issue target)
  statement: 'Intersection Cross with obstacles: the CBCs (beta = 0.1) keep a larger smallest clearance than the plain distance
    constraints of Sec. 3.3.'
  paper: wider margin with CBCs
  unit: m (clearance with CBCs minus clearance with distance constraints)
  kind: target
  metric: '{cross_obs_cbc01:min_clearance_m} - {cross_obs_dist:min_clearance_m}'
  band:
    min: 0.001
  band_reason: Larger by at least 1 mm (above a step's plant-model mismatch, shared by both runs). The distance constraint
    is active at the boundary (clearance ~ 0) whenever a conflict arises; a CBC with beta h slows the approach long before.
  note: 'Alternatives: robot-robot and robot-obstacle apart.'
  alternatives:
    robot_robot: '{cross_obs_cbc01:min_robot_clearance_m} - {cross_obs_dist:min_robot_clearance_m}'
    robot_obstacle: '{cross_obs_cbc01:min_obstacle_clearance_m} - {cross_obs_dist:min_obstacle_clearance_m}'

- id: nmpc_cbf.cross_obs_cbc01.input_bounds
  study: nmpc_cbf
  where: Sec. 3.4.3 (v in [0, 0.2] m/s, omega in [-1.5, 1.5] rad/s)
  statement: 'Intersection Cross with obstacles, beta = 0.1: the applied velocities respect their bounds (no reversing).'
  paper: v in [0, 0.2], |omega| <= 1.5
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: cross_obs_cbc01:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: the inputs are bounded NLP variables and the applied input is a solution''s (or a previous
    plan''s) first input or zero; IPOPT''s bound relaxation is 1e-8 relative. A sanity check.'
  note: Excess = max(v - v_max, v_min - v, |omega| - omega_max, 0).

- id: nmpc_cbf.cross_obs_cbc01.timing_median
  study: nmpc_cbf
  where: Sec. 3.4.3 (Ts = 0.05 s), issue target
  statement: 'Intersection Cross with three obstacles, continuous CBCs, beta = 0.1: the median per-step solve time (wall,
    after the first solve) is at most Ts / 4.'
  paper: real time
  unit: solve time / Ts
  kind: target
  machine_dependent: true
  metric: cross_obs_cbc01:solve_time_median_over_ts
  band:
    max: 0.25
  band_reason: 'The issue''s real-time target at Ts = 0.05 s (median <= Ts / 4); measured on the pipeline''s own runs (tuned
    configuration, CPU cap = Ts), not a timed test: machine-dependent, never gating.'
  note: 'Per-step times of every run: tables/nmpc_cbf_timing (beside Sec. 3.3''s tables/nmpc_timing).'

- id: nmpc_cbf.cross_obs_cbc01.timing_largest
  study: nmpc_cbf
  where: Sec. 3.4.3 (Ts = 0.05 s), issue target
  statement: 'Intersection Cross with three obstacles, continuous CBCs, beta = 0.1: the largest per-step solve time (wall,
    after the first solve) is below Ts.'
  paper: real time
  unit: solve time / Ts
  kind: target
  machine_dependent: true
  metric: cross_obs_cbc01:solve_time_max_over_ts
  band:
    max: 1.0
  band_reason: 'The issue''s real-time target at Ts = 0.05 s (max < Ts); measured on the pipeline''s own runs (tuned configuration,
    CPU cap = Ts), not a timed test: machine-dependent, never gating.'
  note: 'Per-step times of every run: tables/nmpc_cbf_timing (beside Sec. 3.3''s tables/nmpc_timing).'

- id: nmpc_cbf.merge_free_cbc01.no_collision
  study: nmpc_cbf
  where: Fig. 3.46, Sec. 3.4.3
  statement: 'Lane Merging without obstacles, continuous CBCs, beta = 0.1: no robot-robot or robot-obstacle collision (recomputed
    from the plant between samples).'
  paper: collision-free
  unit: 'm (smallest clearance: distance minus the sum of radii)'
  kind: qualitative
  metric: merge_free_cbc01:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1 mm for a pair), and between
    samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1 mm; 2 mm covers both
    (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed from the plant re-integrated
    at Ts / 10, robot-robot and robot-obstacle.'
  note: 'Primary: robot-robot and robot-obstacle together; alternatives: each alone, and at the samples only.'
  alternatives:
    robot_robot: merge_free_cbc01:min_robot_clearance_m
    robot_robot_at_samples: merge_free_cbc01:min_robot_clearance_samples_m
  readings:
    discrete:
      metric: merge_free_dcbc01:min_clearance_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario merge_free_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'

- id: nmpc_cbf.merge_free_cbc01.cbc_holds
  study: nmpc_cbf
  where: Sec. 3.4.2 (recursive feasibility, statement (b)), Eq. 3.84, 3.86, 3.88
  statement: 'Lane Merging without obstacles, continuous CBCs, beta = 0.1: the CBCs hold along the plant''s
    trajectory, between samples too (each input held over its interval), in the form imposed.'
  paper: CBCs satisfied
  unit: 'm^2/s (continuous form) or m^2 (discrete form): smallest residual over steps and barriers'
  kind: qualitative
  metric: merge_free_cbc01:cbc_residual_between_samples_min
  band:
    min: -0.0001
  band_reason: 'Since issue 27 the predicate judges the plant, not the solver: grad h . f(x(t), u(k)) + beta h(x(t)) >= 0
    at every t = t_k + j Ts / S (S = substeps) with the input held, the condition whose hold along the
    continuous-time plant makes the safe set forward invariant (Eq. 3.84, 3.86, 3.88). At t_k it is the NLP''s own
    k = 0 row, so the former predicate (alternative at_samples) held up to IPOPT''s tolerance by construction;
    between samples the held input is not re-checked, and the text says the CBCs are satisfied: the band allows
    only that tolerance (constr_viol_tol = 1e-4), written before any between-samples value was computed.'
  note: 'Primary: every applied step (fallbacks included); alternatives: the steps solved that step only, and the other form''s
    residual (not imposed).'
  alternatives:
    at_samples: merge_free_cbc01:cbc_residual_imposed_min
    between_samples_solved_steps_only: merge_free_cbc01:cbc_residual_between_samples_min_solved
    solved_steps_only: merge_free_cbc01:cbc_residual_imposed_min_solved
    discrete_form: merge_free_cbc01:cbc_residual_discrete_min
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'The NMPC imposes Eq. 3.84 at the samples (on the Euler prediction); between samples the input is held while the offset point''s velocity turns at omega, so the residual r = 2 (p - z) . p'' + beta h changes at r'' = 2 |p''|^2 + 2 omega (p - z) . J p'' + 2 beta (p - z) . p'', negative whenever a robot passes a barrier turning towards it with |omega| d > |p''|: a row active at the sample (r = 0) is violated right after it. The bound over one Ts, Ts (2 s^2 + 2 omega_max d s) = 0.05 m^2/s for two robots at the bounds, covers the run''s smallest residual. The text''s sampled condition (Sec. 3.4.2, statement (b)) cannot make the continuous-time condition hold between samples; the clearances stay within the 2-mm band (no collision).'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_cbc_active_at_a_sample_fails_between_samples_when_the_robot_turns_towards_the_obstacle
    expected:
      min: -0.05
      max: 0.0

- id: nmpc_cbf.merge_free_cbc01.returns
  study: nmpc_cbf
  where: Fig. 3.46, Sec. 3.4.3
  statement: 'Lane Merging without obstacles, continuous CBCs, beta = 0.1: after avoiding, every robot is stabilized again
    to its desired trajectory.'
  paper: returns to the trajectory
  unit: m (largest position error over the last second of the run)
  kind: qualitative
  metric: merge_free_cbc01:max_tracking_error_window_m
  band:
    max: 0.05
  band_reason: 'Our predicate for ''the robot is steered away ... and thereafter is stabilized again to the trajectory'' (Sec.
    3.4.3): every robot''s position error from its desired trajectory is at most tracking_tolerance_m = 5 cm (chosen: a third
    of the safety radius) over the last settle_window_s = 1 s of the run. The desired trajectories keep moving straight at
    0.1 m/s to the end of the run; their last conflict (a crossing, lane change or obstacle passage) is over by t = 15 s,
    which leaves 25 s of the 40-s run (issue 27; the 18-s runs before it left 3 s), so this is the return after the last
    avoidance. Band unchanged since it was written.'
  note: 'Alternatives: the largest error over the whole run, and the mean error (how far the run strays), reported only.'
  alternatives:
    max_over_run: merge_free_cbc01:max_tracking_error_m
    mean_over_run: merge_free_cbc01:mean_tracking_error_m
  readings:
    discrete:
      metric: merge_free_dcbc01:max_tracking_error_window_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario merge_free_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'
    settled:
      metric: merge_free_cbc01_settled:max_tracking_error_window_m
      note: 'The same run continued until a displaced robot has settled by the loop''s own time constant (scenario merge_free_cbc01_settled: 100 s, the last designed conflict over by 15 s, then 5 tau with tau = 15-17 s from the linearized loop, tests/test_nmpc_cbf_theory.py); rule written before the run.'

- id: nmpc_cbf.merge_free_cbc01.no_deadlock
  study: nmpc_cbf
  where: Sec. 3.4.2 (deadlock-free), Fig. 3.46, Sec. 3.4.3
  statement: 'Lane Merging without obstacles, continuous CBCs, beta = 0.1: no deadlock: every robot reaches the end of its
    path.'
  paper: deadlock-free
  unit: m (largest final distance from the path's end)
  kind: qualitative
  metric: merge_free_cbc01:max_end_distance_m
  band:
    max: 0.1
  band_reason: 'No deadlock (Sec. 3.4.2: ''deadlock-free navigation by the robots is guaranteed if we set a large enough prediction
    horizon''): every robot ends within end_tolerance_m = 0.1 m of the end of its path, its desired position at the end of
    the run (chosen: Sec. 3.3''s goal tolerance, the Burger''s enclosing radius): a robot held back for good ends farther
    behind.'
  note: chosen tolerance
  readings:
    discrete:
      metric: merge_free_dcbc01:max_end_distance_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario merge_free_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'
    settled:
      metric: merge_free_cbc01_settled:max_end_distance_m
      note: 'The same run continued until a displaced robot has settled by the loop''s own time constant (scenario merge_free_cbc01_settled: 100 s, the last designed conflict over by 15 s, then 5 tau with tau = 15-17 s from the linearized loop, tests/test_nmpc_cbf_theory.py); rule written before the run.'

- id: nmpc_cbf.merge_obs_cbc01.no_collision
  study: nmpc_cbf
  where: Fig. 3.46, Sec. 3.4.3
  statement: 'Lane Merging with three obstacles, continuous CBCs, beta = 0.1: no robot-robot or robot-obstacle collision (recomputed
    from the plant between samples).'
  paper: collision-free
  unit: 'm (smallest clearance: distance minus the sum of radii)'
  kind: qualitative
  metric: merge_obs_cbc01:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1 mm for a pair), and between
    samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1 mm; 2 mm covers both
    (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed from the plant re-integrated
    at Ts / 10, robot-robot and robot-obstacle.'
  note: 'Primary: robot-robot and robot-obstacle together; alternatives: each alone, and at the samples only.'
  alternatives:
    robot_robot: merge_obs_cbc01:min_robot_clearance_m
    robot_robot_at_samples: merge_obs_cbc01:min_robot_clearance_samples_m
    robot_obstacle: merge_obs_cbc01:min_obstacle_clearance_m
    robot_obstacle_at_samples: merge_obs_cbc01:min_obstacle_clearance_samples_m
  readings:
    discrete:
      metric: merge_obs_dcbc01:min_clearance_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario merge_obs_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'

- id: nmpc_cbf.merge_obs_cbc01.cbc_holds
  study: nmpc_cbf
  where: Sec. 3.4.2 (recursive feasibility, statement (b)), Eq. 3.84, 3.86, 3.88
  statement: 'Lane Merging with three obstacles, continuous CBCs, beta = 0.1: the CBCs hold along the plant''s
    trajectory, between samples too (each input held over its interval), in the form imposed.'
  paper: CBCs satisfied
  unit: 'm^2/s (continuous form) or m^2 (discrete form): smallest residual over steps and barriers'
  kind: qualitative
  metric: merge_obs_cbc01:cbc_residual_between_samples_min
  band:
    min: -0.0001
  band_reason: 'Since issue 27 the predicate judges the plant, not the solver: grad h . f(x(t), u(k)) + beta h(x(t)) >= 0
    at every t = t_k + j Ts / S (S = substeps) with the input held, the condition whose hold along the
    continuous-time plant makes the safe set forward invariant (Eq. 3.84, 3.86, 3.88). At t_k it is the NLP''s own
    k = 0 row, so the former predicate (alternative at_samples) held up to IPOPT''s tolerance by construction;
    between samples the held input is not re-checked, and the text says the CBCs are satisfied: the band allows
    only that tolerance (constr_viol_tol = 1e-4), written before any between-samples value was computed.'
  note: 'Primary: every applied step (fallbacks included); alternatives: the steps solved that step only, and the other form''s
    residual (not imposed).'
  alternatives:
    at_samples: merge_obs_cbc01:cbc_residual_imposed_min
    between_samples_solved_steps_only: merge_obs_cbc01:cbc_residual_between_samples_min_solved
    solved_steps_only: merge_obs_cbc01:cbc_residual_imposed_min_solved
    discrete_form: merge_obs_cbc01:cbc_residual_discrete_min
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'The NMPC imposes Eq. 3.84 at the samples (on the Euler prediction); between samples the input is held while the offset point''s velocity turns at omega, so the residual r = 2 (p - z) . p'' + beta h changes at r'' = 2 |p''|^2 + 2 omega (p - z) . J p'' + 2 beta (p - z) . p'', negative whenever a robot passes a barrier turning towards it with |omega| d > |p''|: a row active at the sample (r = 0) is violated right after it. The bound over one Ts, Ts (2 s^2 + 2 omega_max d s) = 0.05 m^2/s for two robots at the bounds, covers the run''s smallest residual. The text''s sampled condition (Sec. 3.4.2, statement (b)) cannot make the continuous-time condition hold between samples; the clearances stay within the 2-mm band (no collision).'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_cbc_active_at_a_sample_fails_between_samples_when_the_robot_turns_towards_the_obstacle
    expected:
      min: -0.05
      max: 0.0

- id: nmpc_cbf.merge_obs_cbc01.returns
  study: nmpc_cbf
  where: Fig. 3.46, Sec. 3.4.3
  statement: 'Lane Merging with three obstacles, continuous CBCs, beta = 0.1: after avoiding, every robot is stabilized again
    to its desired trajectory.'
  paper: returns to the trajectory
  unit: m (largest position error over the last second of the run)
  kind: qualitative
  metric: merge_obs_cbc01:max_tracking_error_window_m
  band:
    max: 0.05
  band_reason: 'Our predicate for ''the robot is steered away ... and thereafter is stabilized again to the trajectory'' (Sec.
    3.4.3): every robot''s position error from its desired trajectory is at most tracking_tolerance_m = 5 cm (chosen: a third
    of the safety radius) over the last settle_window_s = 1 s of the run. The desired trajectories keep moving straight at
    0.1 m/s to the end of the run; their last conflict (a crossing, lane change or obstacle passage) is over by t = 15 s,
    which leaves 25 s of the 40-s run (issue 27; the 18-s runs before it left 3 s), so this is the return after the last
    avoidance. Band unchanged since it was written.'
  note: 'Alternatives: the largest error over the whole run, and the mean error (how far the run strays), reported only.'
  alternatives:
    max_over_run: merge_obs_cbc01:max_tracking_error_m
    mean_over_run: merge_obs_cbc01:mean_tracking_error_m
  readings:
    discrete:
      metric: merge_obs_dcbc01:max_tracking_error_window_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario merge_obs_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'
      known_failure:
        cause: undecided
        settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
        reason: 'The discrete form (beta per sample) stalls in front of the obstacles too: At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of merge_obs_cbc01 are still 2.9 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
        evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
        expected: {min: 0.1, max: 5.65}
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of merge_obs_cbc01 are still 2.9 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.merge_obs_cbc01.no_deadlock
  study: nmpc_cbf
  where: Sec. 3.4.2 (deadlock-free), Fig. 3.46, Sec. 3.4.3
  statement: 'Lane Merging with three obstacles, continuous CBCs, beta = 0.1: no deadlock: every robot reaches the end of
    its path.'
  paper: deadlock-free
  unit: m (largest final distance from the path's end)
  kind: qualitative
  metric: merge_obs_cbc01:max_end_distance_m
  band:
    max: 0.1
  band_reason: 'No deadlock (Sec. 3.4.2: ''deadlock-free navigation by the robots is guaranteed if we set a large enough prediction
    horizon''): every robot ends within end_tolerance_m = 0.1 m of the end of its path, its desired position at the end of
    the run (chosen: Sec. 3.3''s goal tolerance, the Burger''s enclosing radius): a robot held back for good ends farther
    behind.'
  note: chosen tolerance
  readings:
    discrete:
      metric: merge_obs_dcbc01:max_end_distance_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario merge_obs_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'
      known_failure:
        cause: undecided
        settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
        reason: 'The discrete form (beta per sample) stalls in front of the obstacles too: At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of merge_obs_cbc01 are still 2.9 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
        evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
        expected: {min: 0.1, max: 5.65}
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of merge_obs_cbc01 are still 2.9 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.merge_obs_cbc02.no_collision
  study: nmpc_cbf
  where: Fig. 3.46, Sec. 3.4.3
  statement: 'Lane Merging with three obstacles, continuous CBCs, beta = 0.2: no robot-robot or robot-obstacle collision (recomputed
    from the plant between samples).'
  paper: collision-free
  unit: 'm (smallest clearance: distance minus the sum of radii)'
  kind: qualitative
  metric: merge_obs_cbc02:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1 mm for a pair), and between
    samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1 mm; 2 mm covers both
    (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed from the plant re-integrated
    at Ts / 10, robot-robot and robot-obstacle.'
  note: 'Primary: robot-robot and robot-obstacle together; alternatives: each alone, and at the samples only.'
  alternatives:
    robot_robot: merge_obs_cbc02:min_robot_clearance_m
    robot_robot_at_samples: merge_obs_cbc02:min_robot_clearance_samples_m
    robot_obstacle: merge_obs_cbc02:min_obstacle_clearance_m
    robot_obstacle_at_samples: merge_obs_cbc02:min_obstacle_clearance_samples_m

- id: nmpc_cbf.merge_obs_cbc02.cbc_holds
  study: nmpc_cbf
  where: Sec. 3.4.2 (recursive feasibility, statement (b)), Eq. 3.84, 3.86, 3.88
  statement: 'Lane Merging with three obstacles, continuous CBCs, beta = 0.2: the CBCs hold along the plant''s
    trajectory, between samples too (each input held over its interval), in the form imposed.'
  paper: CBCs satisfied
  unit: 'm^2/s (continuous form) or m^2 (discrete form): smallest residual over steps and barriers'
  kind: qualitative
  metric: merge_obs_cbc02:cbc_residual_between_samples_min
  band:
    min: -0.0001
  band_reason: 'Since issue 27 the predicate judges the plant, not the solver: grad h . f(x(t), u(k)) + beta h(x(t)) >= 0
    at every t = t_k + j Ts / S (S = substeps) with the input held, the condition whose hold along the
    continuous-time plant makes the safe set forward invariant (Eq. 3.84, 3.86, 3.88). At t_k it is the NLP''s own
    k = 0 row, so the former predicate (alternative at_samples) held up to IPOPT''s tolerance by construction;
    between samples the held input is not re-checked, and the text says the CBCs are satisfied: the band allows
    only that tolerance (constr_viol_tol = 1e-4), written before any between-samples value was computed.'
  note: 'Primary: every applied step (fallbacks included); alternatives: the steps solved that step only, and the other form''s
    residual (not imposed).'
  alternatives:
    at_samples: merge_obs_cbc02:cbc_residual_imposed_min
    between_samples_solved_steps_only: merge_obs_cbc02:cbc_residual_between_samples_min_solved
    solved_steps_only: merge_obs_cbc02:cbc_residual_imposed_min_solved
    discrete_form: merge_obs_cbc02:cbc_residual_discrete_min
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'The NMPC imposes Eq. 3.84 at the samples (on the Euler prediction); between samples the input is held while the offset point''s velocity turns at omega, so the residual r = 2 (p - z) . p'' + beta h changes at r'' = 2 |p''|^2 + 2 omega (p - z) . J p'' + 2 beta (p - z) . p'', negative whenever a robot passes a barrier turning towards it with |omega| d > |p''|: a row active at the sample (r = 0) is violated right after it. The bound over one Ts, Ts (2 s^2 + 2 omega_max d s) = 0.05 m^2/s for two robots at the bounds, covers the run''s smallest residual. The text''s sampled condition (Sec. 3.4.2, statement (b)) cannot make the continuous-time condition hold between samples; the clearances stay within the 2-mm band (no collision).'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_cbc_active_at_a_sample_fails_between_samples_when_the_robot_turns_towards_the_obstacle
    expected:
      min: -0.05
      max: 0.0

- id: nmpc_cbf.merge_obs_cbc02.returns
  study: nmpc_cbf
  where: Fig. 3.46, Sec. 3.4.3
  statement: 'Lane Merging with three obstacles, continuous CBCs, beta = 0.2: after avoiding, every robot is stabilized again
    to its desired trajectory.'
  paper: returns to the trajectory
  unit: m (largest position error over the last second of the run)
  kind: qualitative
  metric: merge_obs_cbc02:max_tracking_error_window_m
  band:
    max: 0.05
  band_reason: 'Our predicate for ''the robot is steered away ... and thereafter is stabilized again to the trajectory'' (Sec.
    3.4.3): every robot''s position error from its desired trajectory is at most tracking_tolerance_m = 5 cm (chosen: a third
    of the safety radius) over the last settle_window_s = 1 s of the run. The desired trajectories keep moving straight at
    0.1 m/s to the end of the run; their last conflict (a crossing, lane change or obstacle passage) is over by t = 15 s,
    which leaves 25 s of the 40-s run (issue 27; the 18-s runs before it left 3 s), so this is the return after the last
    avoidance. Band unchanged since it was written.'
  note: 'Alternatives: the largest error over the whole run, and the mean error (how far the run strays), reported only.'
  alternatives:
    max_over_run: merge_obs_cbc02:max_tracking_error_m
    mean_over_run: merge_obs_cbc02:mean_tracking_error_m
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of merge_obs_cbc02 are still 2.8 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.merge_obs_cbc02.no_deadlock
  study: nmpc_cbf
  where: Sec. 3.4.2 (deadlock-free), Fig. 3.46, Sec. 3.4.3
  statement: 'Lane Merging with three obstacles, continuous CBCs, beta = 0.2: no deadlock: every robot reaches the end of
    its path.'
  paper: deadlock-free
  unit: m (largest final distance from the path's end)
  kind: qualitative
  metric: merge_obs_cbc02:max_end_distance_m
  band:
    max: 0.1
  band_reason: 'No deadlock (Sec. 3.4.2: ''deadlock-free navigation by the robots is guaranteed if we set a large enough prediction
    horizon''): every robot ends within end_tolerance_m = 0.1 m of the end of its path, its desired position at the end of
    the run (chosen: Sec. 3.3''s goal tolerance, the Burger''s enclosing radius): a robot held back for good ends farther
    behind.'
  note: chosen tolerance
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of merge_obs_cbc02 are still 2.8 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.merge_obs_dist.no_collision
  study: nmpc_cbf
  where: Sec. 3.3 (Eq. 3.68) in Sec. 3.4's scenarios (issue target)
  statement: 'Lane Merging with three obstacles, the plain distance constraints of Sec. 3.3 instead of CBCs: no robot-robot
    or robot-obstacle collision (recomputed from the plant between samples).'
  paper: collision-free
  unit: m (smallest clearance)
  kind: target
  metric: merge_obs_dist:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The distance constraints (k = 1..Np) hold on the Euler predictions at the samples;
    the exact plant differs from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1
    mm for a pair), and between samples the clearance dips below its sampled values by about |relative acceleration| Ts^2
    / 8 < 0.1 mm; 2 mm covers both (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed
    from the plant re-integrated at Ts / 10, robot-robot and robot-obstacle.'
  note: 'The comparison the issue asks for: the distance constraint lets a robot reach the boundary of the safe set.'
  alternatives:
    robot_robot: merge_obs_dist:min_robot_clearance_m
    robot_obstacle: merge_obs_dist:min_obstacle_clearance_m

- id: nmpc_cbf.merge.beta_margin
  study: nmpc_cbf
  where: Sec. 3.4.2 (choice of beta)
  statement: 'Lane Merging with obstacles: ''small values for beta ... avoid the boundary of the safe set by a wide margin'':
    the smallest clearance is larger at beta = 0.1 than at beta = 0.2.'
  paper: wider margin at smaller beta
  unit: m (clearance at beta = 0.1 minus clearance at beta = 0.2)
  kind: qualitative
  metric: '{merge_obs_cbc01:min_clearance_m} - {merge_obs_cbc02:min_clearance_m}'
  band:
    min: 0.001
  band_reason: 'Larger by at least 1 mm: above the plant-model mismatch of a step (0.5 mm per robot), which both runs share,
    so a difference of sampling noise does not count as ''larger''. Primary: robot-robot and robot-obstacle together.'
  note: 'Continuous form, the text''s. Alternatives: robot-robot and robot-obstacle apart.'
  alternatives:
    robot_robot: '{merge_obs_cbc01:min_robot_clearance_m} - {merge_obs_cbc02:min_robot_clearance_m}'
    robot_obstacle: '{merge_obs_cbc01:min_obstacle_clearance_m} - {merge_obs_cbc02:min_obstacle_clearance_m}'

- id: nmpc_cbf.merge.cbc_wider_than_distance
  study: nmpc_cbf
  where: Sec. 3.4.2 against Sec. 3.3 (issue target)
  statement: 'Lane Merging with obstacles: the CBCs (beta = 0.1) keep a larger smallest clearance than the plain distance
    constraints of Sec. 3.3.'
  paper: wider margin with CBCs
  unit: m (clearance with CBCs minus clearance with distance constraints)
  kind: target
  metric: '{merge_obs_cbc01:min_clearance_m} - {merge_obs_dist:min_clearance_m}'
  band:
    min: 0.001
  band_reason: Larger by at least 1 mm (above a step's plant-model mismatch, shared by both runs). The distance constraint
    is active at the boundary (clearance ~ 0) whenever a conflict arises; a CBC with beta h slows the approach long before.
  note: 'Alternatives: robot-robot and robot-obstacle apart.'
  alternatives:
    robot_robot: '{merge_obs_cbc01:min_robot_clearance_m} - {merge_obs_dist:min_robot_clearance_m}'
    robot_obstacle: '{merge_obs_cbc01:min_obstacle_clearance_m} - {merge_obs_dist:min_obstacle_clearance_m}'

- id: nmpc_cbf.merge_obs_cbc01.input_bounds
  study: nmpc_cbf
  where: Sec. 3.4.3 (v in [0, 0.2] m/s, omega in [-1.5, 1.5] rad/s)
  statement: 'Lane Merging with obstacles, beta = 0.1: the applied velocities respect their bounds (no reversing).'
  paper: v in [0, 0.2], |omega| <= 1.5
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: merge_obs_cbc01:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: the inputs are bounded NLP variables and the applied input is a solution''s (or a previous
    plan''s) first input or zero; IPOPT''s bound relaxation is 1e-8 relative. A sanity check.'
  note: Excess = max(v - v_max, v_min - v, |omega| - omega_max, 0).

- id: nmpc_cbf.merge_obs_cbc01.timing_median
  study: nmpc_cbf
  where: Sec. 3.4.3 (Ts = 0.05 s), issue target
  statement: 'Lane Merging with three obstacles, continuous CBCs, beta = 0.1: the median per-step solve time (wall, after
    the first solve) is at most Ts / 4.'
  paper: real time
  unit: solve time / Ts
  kind: target
  machine_dependent: true
  metric: merge_obs_cbc01:solve_time_median_over_ts
  band:
    max: 0.25
  band_reason: 'The issue''s real-time target at Ts = 0.05 s (median <= Ts / 4); measured on the pipeline''s own runs (tuned
    configuration, CPU cap = Ts), not a timed test: machine-dependent, never gating.'
  note: 'Per-step times of every run: tables/nmpc_cbf_timing (beside Sec. 3.3''s tables/nmpc_timing).'

- id: nmpc_cbf.merge_obs_cbc01.timing_largest
  study: nmpc_cbf
  where: Sec. 3.4.3 (Ts = 0.05 s), issue target
  statement: 'Lane Merging with three obstacles, continuous CBCs, beta = 0.1: the largest per-step solve time (wall, after
    the first solve) is below Ts.'
  paper: real time
  unit: solve time / Ts
  kind: target
  machine_dependent: true
  metric: merge_obs_cbc01:solve_time_max_over_ts
  band:
    max: 1.0
  band_reason: 'The issue''s real-time target at Ts = 0.05 s (max < Ts); measured on the pipeline''s own runs (tuned configuration,
    CPU cap = Ts), not a timed test: machine-dependent, never gating.'
  note: 'Per-step times of every run: tables/nmpc_cbf_timing (beside Sec. 3.3''s tables/nmpc_timing).'

- id: nmpc_cbf.change_free_cbc01.no_collision
  study: nmpc_cbf
  where: Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing without obstacles, continuous CBCs, beta = 0.1: no robot-robot or robot-obstacle collision (recomputed
    from the plant between samples).'
  paper: collision-free
  unit: 'm (smallest clearance: distance minus the sum of radii)'
  kind: qualitative
  metric: change_free_cbc01:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1 mm for a pair), and between
    samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1 mm; 2 mm covers both
    (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed from the plant re-integrated
    at Ts / 10, robot-robot and robot-obstacle.'
  note: 'Primary: robot-robot and robot-obstacle together; alternatives: each alone, and at the samples only.'
  alternatives:
    robot_robot: change_free_cbc01:min_robot_clearance_m
    robot_robot_at_samples: change_free_cbc01:min_robot_clearance_samples_m
  readings:
    discrete:
      metric: change_free_dcbc01:min_clearance_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario change_free_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'

- id: nmpc_cbf.change_free_cbc01.cbc_holds
  study: nmpc_cbf
  where: Sec. 3.4.2 (recursive feasibility, statement (b)), Eq. 3.84, 3.86, 3.88
  statement: 'Lane Changing without obstacles, continuous CBCs, beta = 0.1: the CBCs hold along the plant''s
    trajectory, between samples too (each input held over its interval), in the form imposed.'
  paper: CBCs satisfied
  unit: 'm^2/s (continuous form) or m^2 (discrete form): smallest residual over steps and barriers'
  kind: qualitative
  metric: change_free_cbc01:cbc_residual_between_samples_min
  band:
    min: -0.0001
  band_reason: 'Since issue 27 the predicate judges the plant, not the solver: grad h . f(x(t), u(k)) + beta h(x(t)) >= 0
    at every t = t_k + j Ts / S (S = substeps) with the input held, the condition whose hold along the
    continuous-time plant makes the safe set forward invariant (Eq. 3.84, 3.86, 3.88). At t_k it is the NLP''s own
    k = 0 row, so the former predicate (alternative at_samples) held up to IPOPT''s tolerance by construction;
    between samples the held input is not re-checked, and the text says the CBCs are satisfied: the band allows
    only that tolerance (constr_viol_tol = 1e-4), written before any between-samples value was computed.'
  note: 'Primary: every applied step (fallbacks included); alternatives: the steps solved that step only, and the other form''s
    residual (not imposed).'
  alternatives:
    at_samples: change_free_cbc01:cbc_residual_imposed_min
    between_samples_solved_steps_only: change_free_cbc01:cbc_residual_between_samples_min_solved
    solved_steps_only: change_free_cbc01:cbc_residual_imposed_min_solved
    discrete_form: change_free_cbc01:cbc_residual_discrete_min
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'The NMPC imposes Eq. 3.84 at the samples (on the Euler prediction); between samples the input is held while the offset point''s velocity turns at omega, so the residual r = 2 (p - z) . p'' + beta h changes at r'' = 2 |p''|^2 + 2 omega (p - z) . J p'' + 2 beta (p - z) . p'', negative whenever a robot passes a barrier turning towards it with |omega| d > |p''|: a row active at the sample (r = 0) is violated right after it. The bound over one Ts, Ts (2 s^2 + 2 omega_max d s) = 0.05 m^2/s for two robots at the bounds, covers the run''s smallest residual. The text''s sampled condition (Sec. 3.4.2, statement (b)) cannot make the continuous-time condition hold between samples; the clearances stay within the 2-mm band (no collision).'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_cbc_active_at_a_sample_fails_between_samples_when_the_robot_turns_towards_the_obstacle
    expected:
      min: -0.05
      max: 0.0

- id: nmpc_cbf.change_free_cbc01.returns
  study: nmpc_cbf
  where: Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing without obstacles, continuous CBCs, beta = 0.1: after avoiding, every robot is stabilized again
    to its desired trajectory.'
  paper: returns to the trajectory
  unit: m (largest position error over the last second of the run)
  kind: qualitative
  metric: change_free_cbc01:max_tracking_error_window_m
  band:
    max: 0.05
  band_reason: 'Our predicate for ''the robot is steered away ... and thereafter is stabilized again to the trajectory'' (Sec.
    3.4.3): every robot''s position error from its desired trajectory is at most tracking_tolerance_m = 5 cm (chosen: a third
    of the safety radius) over the last settle_window_s = 1 s of the run. The desired trajectories keep moving straight at
    0.1 m/s to the end of the run; their last conflict (a crossing, lane change or obstacle passage) is over by t = 15 s,
    which leaves 25 s of the 40-s run (issue 27; the 18-s runs before it left 3 s), so this is the return after the last
    avoidance. Band unchanged since it was written.'
  note: 'Alternatives: the largest error over the whole run, and the mean error (how far the run strays), reported only.'
  alternatives:
    max_over_run: change_free_cbc01:max_tracking_error_m
    mean_over_run: change_free_cbc01:mean_tracking_error_m
  readings:
    discrete:
      metric: change_free_dcbc01:max_tracking_error_window_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario change_free_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'

- id: nmpc_cbf.change_free_cbc01.no_deadlock
  study: nmpc_cbf
  where: Sec. 3.4.2 (deadlock-free), Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing without obstacles, continuous CBCs, beta = 0.1: no deadlock: every robot reaches the end of its
    path.'
  paper: deadlock-free
  unit: m (largest final distance from the path's end)
  kind: qualitative
  metric: change_free_cbc01:max_end_distance_m
  band:
    max: 0.1
  band_reason: 'No deadlock (Sec. 3.4.2: ''deadlock-free navigation by the robots is guaranteed if we set a large enough prediction
    horizon''): every robot ends within end_tolerance_m = 0.1 m of the end of its path, its desired position at the end of
    the run (chosen: Sec. 3.3''s goal tolerance, the Burger''s enclosing radius): a robot held back for good ends farther
    behind.'
  note: chosen tolerance
  readings:
    discrete:
      metric: change_free_dcbc01:max_end_distance_m
      note: 'The same layout under the discrete form h(k+1) - h(k) + beta h(k) >= 0 (beta per sample; scenario change_free_dcbc01), the alternative reading of Eq. 3.84''s beta (issue 27: both forms on every scenario); written before its run.'

- id: nmpc_cbf.change_obs_cbc01.no_collision
  study: nmpc_cbf
  where: Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing with three obstacles, continuous CBCs, beta = 0.1: no robot-robot or robot-obstacle collision
    (recomputed from the plant between samples).'
  paper: collision-free
  unit: 'm (smallest clearance: distance minus the sum of radii)'
  kind: qualitative
  metric: change_obs_cbc01:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1 mm for a pair), and between
    samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1 mm; 2 mm covers both
    (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed from the plant re-integrated
    at Ts / 10, robot-robot and robot-obstacle.'
  note: 'Primary: robot-robot and robot-obstacle together; alternatives: each alone, and at the samples only.'
  alternatives:
    robot_robot: change_obs_cbc01:min_robot_clearance_m
    robot_robot_at_samples: change_obs_cbc01:min_robot_clearance_samples_m
    robot_obstacle: change_obs_cbc01:min_obstacle_clearance_m
    robot_obstacle_at_samples: change_obs_cbc01:min_obstacle_clearance_samples_m

- id: nmpc_cbf.change_obs_cbc01.cbc_holds
  study: nmpc_cbf
  where: Sec. 3.4.2 (recursive feasibility, statement (b)), Eq. 3.84, 3.86, 3.88
  statement: 'Lane Changing with three obstacles, continuous CBCs, beta = 0.1: the CBCs hold along the plant''s
    trajectory, between samples too (each input held over its interval), in the form imposed.'
  paper: CBCs satisfied
  unit: 'm^2/s (continuous form) or m^2 (discrete form): smallest residual over steps and barriers'
  kind: qualitative
  metric: change_obs_cbc01:cbc_residual_between_samples_min
  band:
    min: -0.0001
  band_reason: 'Since issue 27 the predicate judges the plant, not the solver: grad h . f(x(t), u(k)) + beta h(x(t)) >= 0
    at every t = t_k + j Ts / S (S = substeps) with the input held, the condition whose hold along the
    continuous-time plant makes the safe set forward invariant (Eq. 3.84, 3.86, 3.88). At t_k it is the NLP''s own
    k = 0 row, so the former predicate (alternative at_samples) held up to IPOPT''s tolerance by construction;
    between samples the held input is not re-checked, and the text says the CBCs are satisfied: the band allows
    only that tolerance (constr_viol_tol = 1e-4), written before any between-samples value was computed.'
  note: 'Primary: every applied step (fallbacks included); alternatives: the steps solved that step only, and the other form''s
    residual (not imposed).'
  alternatives:
    at_samples: change_obs_cbc01:cbc_residual_imposed_min
    between_samples_solved_steps_only: change_obs_cbc01:cbc_residual_between_samples_min_solved
    solved_steps_only: change_obs_cbc01:cbc_residual_imposed_min_solved
    discrete_form: change_obs_cbc01:cbc_residual_discrete_min
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'The NMPC imposes Eq. 3.84 at the samples (on the Euler prediction); between samples the input is held while the offset point''s velocity turns at omega, so the residual r = 2 (p - z) . p'' + beta h changes at r'' = 2 |p''|^2 + 2 omega (p - z) . J p'' + 2 beta (p - z) . p'', negative whenever a robot passes a barrier turning towards it with |omega| d > |p''|: a row active at the sample (r = 0) is violated right after it. The bound over one Ts, Ts (2 s^2 + 2 omega_max d s) = 0.05 m^2/s for two robots at the bounds, covers the run''s smallest residual. The text''s sampled condition (Sec. 3.4.2, statement (b)) cannot make the continuous-time condition hold between samples; the clearances stay within the 2-mm band (no collision).'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_cbc_active_at_a_sample_fails_between_samples_when_the_robot_turns_towards_the_obstacle
    expected:
      min: -0.05
      max: 0.0

- id: nmpc_cbf.change_obs_cbc01.returns
  study: nmpc_cbf
  where: Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing with three obstacles, continuous CBCs, beta = 0.1: after avoiding, every robot is stabilized again
    to its desired trajectory.'
  paper: returns to the trajectory
  unit: m (largest position error over the last second of the run)
  kind: qualitative
  metric: change_obs_cbc01:max_tracking_error_window_m
  band:
    max: 0.05
  band_reason: 'Our predicate for ''the robot is steered away ... and thereafter is stabilized again to the trajectory'' (Sec.
    3.4.3): every robot''s position error from its desired trajectory is at most tracking_tolerance_m = 5 cm (chosen: a third
    of the safety radius) over the last settle_window_s = 1 s of the run. The desired trajectories keep moving straight at
    0.1 m/s to the end of the run; their last conflict (a crossing, lane change or obstacle passage) is over by t = 15 s,
    which leaves 25 s of the 40-s run (issue 27; the 18-s runs before it left 3 s), so this is the return after the last
    avoidance. Band unchanged since it was written.'
  note: 'Alternatives: the largest error over the whole run, and the mean error (how far the run strays), reported only.'
  alternatives:
    max_over_run: change_obs_cbc01:max_tracking_error_m
    mean_over_run: change_obs_cbc01:mean_tracking_error_m
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of change_obs_cbc01 are still 3.3 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.change_obs_cbc01.no_deadlock
  study: nmpc_cbf
  where: Sec. 3.4.2 (deadlock-free), Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing with three obstacles, continuous CBCs, beta = 0.1: no deadlock: every robot reaches the end of
    its path.'
  paper: deadlock-free
  unit: m (largest final distance from the path's end)
  kind: qualitative
  metric: change_obs_cbc01:max_end_distance_m
  band:
    max: 0.1
  band_reason: 'No deadlock (Sec. 3.4.2: ''deadlock-free navigation by the robots is guaranteed if we set a large enough prediction
    horizon''): every robot ends within end_tolerance_m = 0.1 m of the end of its path, its desired position at the end of
    the run (chosen: Sec. 3.3''s goal tolerance, the Burger''s enclosing radius): a robot held back for good ends farther
    behind.'
  note: chosen tolerance
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of change_obs_cbc01 are still 3.3 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.change_obs_cbc02.no_collision
  study: nmpc_cbf
  where: Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing with three obstacles, continuous CBCs, beta = 0.2: no robot-robot or robot-obstacle collision
    (recomputed from the plant between samples).'
  paper: collision-free
  unit: 'm (smallest clearance: distance minus the sum of radii)'
  kind: qualitative
  metric: change_obs_cbc02:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1 mm for a pair), and between
    samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1 mm; 2 mm covers both
    (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed from the plant re-integrated
    at Ts / 10, robot-robot and robot-obstacle.'
  note: 'Primary: robot-robot and robot-obstacle together; alternatives: each alone, and at the samples only.'
  alternatives:
    robot_robot: change_obs_cbc02:min_robot_clearance_m
    robot_robot_at_samples: change_obs_cbc02:min_robot_clearance_samples_m
    robot_obstacle: change_obs_cbc02:min_obstacle_clearance_m
    robot_obstacle_at_samples: change_obs_cbc02:min_obstacle_clearance_samples_m

- id: nmpc_cbf.change_obs_cbc02.cbc_holds
  study: nmpc_cbf
  where: Sec. 3.4.2 (recursive feasibility, statement (b)), Eq. 3.84, 3.86, 3.88
  statement: 'Lane Changing with three obstacles, continuous CBCs, beta = 0.2: the CBCs hold along the plant''s
    trajectory, between samples too (each input held over its interval), in the form imposed.'
  paper: CBCs satisfied
  unit: 'm^2/s (continuous form) or m^2 (discrete form): smallest residual over steps and barriers'
  kind: qualitative
  metric: change_obs_cbc02:cbc_residual_between_samples_min
  band:
    min: -0.0001
  band_reason: 'Since issue 27 the predicate judges the plant, not the solver: grad h . f(x(t), u(k)) + beta h(x(t)) >= 0
    at every t = t_k + j Ts / S (S = substeps) with the input held, the condition whose hold along the
    continuous-time plant makes the safe set forward invariant (Eq. 3.84, 3.86, 3.88). At t_k it is the NLP''s own
    k = 0 row, so the former predicate (alternative at_samples) held up to IPOPT''s tolerance by construction;
    between samples the held input is not re-checked, and the text says the CBCs are satisfied: the band allows
    only that tolerance (constr_viol_tol = 1e-4), written before any between-samples value was computed.'
  note: 'Primary: every applied step (fallbacks included); alternatives: the steps solved that step only, and the other form''s
    residual (not imposed).'
  alternatives:
    at_samples: change_obs_cbc02:cbc_residual_imposed_min
    between_samples_solved_steps_only: change_obs_cbc02:cbc_residual_between_samples_min_solved
    solved_steps_only: change_obs_cbc02:cbc_residual_imposed_min_solved
    discrete_form: change_obs_cbc02:cbc_residual_discrete_min
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'The NMPC imposes Eq. 3.84 at the samples (on the Euler prediction); between samples the input is held while the offset point''s velocity turns at omega, so the residual r = 2 (p - z) . p'' + beta h changes at r'' = 2 |p''|^2 + 2 omega (p - z) . J p'' + 2 beta (p - z) . p'', negative whenever a robot passes a barrier turning towards it with |omega| d > |p''|: a row active at the sample (r = 0) is violated right after it. The bound over one Ts, Ts (2 s^2 + 2 omega_max d s) = 0.05 m^2/s for two robots at the bounds, covers the run''s smallest residual. The text''s sampled condition (Sec. 3.4.2, statement (b)) cannot make the continuous-time condition hold between samples; the clearances stay within the 2-mm band (no collision).'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_cbc_active_at_a_sample_fails_between_samples_when_the_robot_turns_towards_the_obstacle
    expected:
      min: -0.05
      max: 0.0

- id: nmpc_cbf.change_obs_cbc02.returns
  study: nmpc_cbf
  where: Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing with three obstacles, continuous CBCs, beta = 0.2: after avoiding, every robot is stabilized again
    to its desired trajectory.'
  paper: returns to the trajectory
  unit: m (largest position error over the last second of the run)
  kind: qualitative
  metric: change_obs_cbc02:max_tracking_error_window_m
  band:
    max: 0.05
  band_reason: 'Our predicate for ''the robot is steered away ... and thereafter is stabilized again to the trajectory'' (Sec.
    3.4.3): every robot''s position error from its desired trajectory is at most tracking_tolerance_m = 5 cm (chosen: a third
    of the safety radius) over the last settle_window_s = 1 s of the run. The desired trajectories keep moving straight at
    0.1 m/s to the end of the run; their last conflict (a crossing, lane change or obstacle passage) is over by t = 15 s,
    which leaves 25 s of the 40-s run (issue 27; the 18-s runs before it left 3 s), so this is the return after the last
    avoidance. Band unchanged since it was written.'
  note: 'Alternatives: the largest error over the whole run, and the mean error (how far the run strays), reported only.'
  alternatives:
    max_over_run: change_obs_cbc02:max_tracking_error_m
    mean_over_run: change_obs_cbc02:mean_tracking_error_m
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of change_obs_cbc02 are still 3.2 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.change_obs_cbc02.no_deadlock
  study: nmpc_cbf
  where: Sec. 3.4.2 (deadlock-free), Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing with three obstacles, continuous CBCs, beta = 0.2: no deadlock: every robot reaches the end of
    its path.'
  paper: deadlock-free
  unit: m (largest final distance from the path's end)
  kind: qualitative
  metric: change_obs_cbc02:max_end_distance_m
  band:
    max: 0.1
  band_reason: 'No deadlock (Sec. 3.4.2: ''deadlock-free navigation by the robots is guaranteed if we set a large enough prediction
    horizon''): every robot ends within end_tolerance_m = 0.1 m of the end of its path, its desired position at the end of
    the run (chosen: Sec. 3.3''s goal tolerance, the Burger''s enclosing radius): a robot held back for good ends farther
    behind.'
  note: chosen tolerance
  known_failure:
    cause: undecided
    settle: 'The dissertation''s layouts (Figs 3.45-3.47 give no coordinates, speeds or obstacle offsets). With ours the robots stall in front of the obstacles under both CBC forms (the discrete form keeps Lane Changing only), under the plain distance rows of Sec. 3.3 with no CBC at all (cross_obs_dist, merge_obs_dist, change_obs_dist end 1.6-3.7 m off) and with Np = 100, the text''s own remedy (''deadlock-free ... if we set a large enough prediction horizon''; measured on demand, issue 27: Intersection Cross 3.49 m, Lane Merging 2.87 m off at 40 s). The stall is the local NMPC''s in front of an obstacle that our paths cut 0.07-0.1 m off its centre; whether the text''s layouts avoid it is what their coordinates would settle.'
    reason: 'At 40 s (issue 27: the 18-s runs were a CPU-budget choice) robots of change_obs_cbc02 are still 3.2 m off. The mechanism, shown on a lone robot with one obstacle (no other robot): heading along its lane into the obstacle it may approach only as fast as dh/dt >= -beta h allows (Gronwall), so with the 1.5-s look-ahead it creeps at a fraction of its 0.1 m/s and no detour is planned until it is close; it passes after about 33 s (Np = 30, a = 0.05 m), 18 s at Np = 100, 14 s at a = 0.15 m, and then needs tau ln(lag / 5 cm) with tau = 16 s to return. With four robots and three obstacles the robots jam near the obstacles and none of the variants frees them within the run.'
    evidence: tests/test_nmpc_cbf_theory.py::test_a_lone_robot_crawls_towards_an_obstacle_on_its_path_and_falls_behind
    expected:
      min: 0.1
      max: 5.65

- id: nmpc_cbf.change_obs_dcbc01.no_collision
  study: nmpc_cbf
  where: Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing with three obstacles, discrete-form CBCs, beta = 0.1 (alternative reading): no robot-robot or
    robot-obstacle collision (recomputed from the plant between samples).'
  paper: collision-free
  unit: 'm (smallest clearance: distance minus the sum of radii)'
  kind: qualitative
  metric: change_obs_dcbc01:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1 mm for a pair), and between
    samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1 mm; 2 mm covers both
    (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed from the plant re-integrated
    at Ts / 10, robot-robot and robot-obstacle.'
  note: 'Primary: robot-robot and robot-obstacle together; alternatives: each alone, and at the samples only. Alternative
    reading: the discrete-form CBC (beta per step), beside the text''s continuous form.'
  alternatives:
    robot_robot: change_obs_dcbc01:min_robot_clearance_m
    robot_robot_at_samples: change_obs_dcbc01:min_robot_clearance_samples_m
    robot_obstacle: change_obs_dcbc01:min_obstacle_clearance_m
    robot_obstacle_at_samples: change_obs_dcbc01:min_obstacle_clearance_samples_m

- id: nmpc_cbf.change_obs_dcbc01.cbc_holds
  study: nmpc_cbf
  where: Sec. 3.4.2 (recursive feasibility, statement (b)), Eq. 3.84, 3.86, 3.88
  statement: 'Lane Changing with three obstacles, discrete-form CBCs, beta = 0.1 (alternative reading): the CBCs hold along the plant''s
    trajectory, between samples too (each input held over its interval), in the form imposed.'
  paper: CBCs satisfied
  unit: 'm^2/s (continuous form) or m^2 (discrete form): smallest residual over steps and barriers'
  kind: qualitative
  metric: change_obs_dcbc01:cbc_residual_between_samples_min
  band:
    min: -0.005
  band_reason: 'Since issue 27 the predicate judges the plant, not the solver: the discrete CBC read between samples as
    a geometric decay, h(x(t)) - (1 - beta)^(j/S) h(x(k)) at t = t_k + j Ts / S (S = substeps), which at j = S is
    the row h(k+1) - (1 - beta) h(k) on the plant''s x(k+1). The NLP imposes that row on the Euler prediction of X(1),
    so the plant misses it by the prediction error; -0.005 m^2 is the allowance for it written before the runs
    (the former predicate''s band, unchanged). The former predicate (the row at the samples) is alternative at_samples.'
  note: 'Primary: every applied step (fallbacks included); alternatives: the steps solved that step only, and the other form''s
    residual (not imposed). Alternative reading: the discrete-form CBC (beta per step), beside the text''s continuous form.'
  alternatives:
    at_samples: change_obs_dcbc01:cbc_residual_imposed_min
    between_samples_solved_steps_only: change_obs_dcbc01:cbc_residual_between_samples_min_solved
    solved_steps_only: change_obs_dcbc01:cbc_residual_imposed_min_solved
    continuous_form: change_obs_dcbc01:cbc_residual_continuous_min

- id: nmpc_cbf.change_obs_dcbc01.returns
  study: nmpc_cbf
  where: Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing with three obstacles, discrete-form CBCs, beta = 0.1 (alternative reading): after avoiding, every
    robot is stabilized again to its desired trajectory.'
  paper: returns to the trajectory
  unit: m (largest position error over the last second of the run)
  kind: qualitative
  metric: change_obs_dcbc01:max_tracking_error_window_m
  band:
    max: 0.05
  band_reason: 'Our predicate for ''the robot is steered away ... and thereafter is stabilized again to the trajectory'' (Sec.
    3.4.3): every robot''s position error from its desired trajectory is at most tracking_tolerance_m = 5 cm (chosen: a third
    of the safety radius) over the last settle_window_s = 1 s of the run. The desired trajectories keep moving straight at
    0.1 m/s to the end of the run; their last conflict (a crossing, lane change or obstacle passage) is over by t = 15 s,
    which leaves 25 s of the 40-s run (issue 27; the 18-s runs before it left 3 s), so this is the return after the last
    avoidance. Band unchanged since it was written.'
  note: 'Alternatives: the largest error over the whole run, and the mean error (how far the run strays), reported only. Alternative
    reading: the discrete-form CBC (beta per step), beside the text''s continuous form.'
  alternatives:
    max_over_run: change_obs_dcbc01:max_tracking_error_m
    mean_over_run: change_obs_dcbc01:mean_tracking_error_m

- id: nmpc_cbf.change_obs_dcbc01.no_deadlock
  study: nmpc_cbf
  where: Sec. 3.4.2 (deadlock-free), Fig. 3.47, Sec. 3.4.3
  statement: 'Lane Changing with three obstacles, discrete-form CBCs, beta = 0.1 (alternative reading): no deadlock: every
    robot reaches the end of its path.'
  paper: deadlock-free
  unit: m (largest final distance from the path's end)
  kind: qualitative
  metric: change_obs_dcbc01:max_end_distance_m
  band:
    max: 0.1
  band_reason: 'No deadlock (Sec. 3.4.2: ''deadlock-free navigation by the robots is guaranteed if we set a large enough prediction
    horizon''): every robot ends within end_tolerance_m = 0.1 m of the end of its path, its desired position at the end of
    the run (chosen: Sec. 3.3''s goal tolerance, the Burger''s enclosing radius): a robot held back for good ends farther
    behind.'
  note: 'Alternative reading: the discrete-form CBC (beta per step), beside the text''s continuous form.'

- id: nmpc_cbf.change_obs_dist.no_collision
  study: nmpc_cbf
  where: Sec. 3.3 (Eq. 3.68) in Sec. 3.4's scenarios (issue target)
  statement: 'Lane Changing with three obstacles, the plain distance constraints of Sec. 3.3 instead of CBCs: no robot-robot
    or robot-obstacle collision (recomputed from the plant between samples).'
  paper: collision-free
  unit: m (smallest clearance)
  kind: target
  metric: change_obs_dist:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The distance constraints (k = 1..Np) hold on the Euler predictions at the samples;
    the exact plant differs from one Euler step by at most (v w + a w^2) Ts^2 / 2 = 0.5 mm per robot at the input bounds (1
    mm for a pair), and between samples the clearance dips below its sampled values by about |relative acceleration| Ts^2
    / 8 < 0.1 mm; 2 mm covers both (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed
    from the plant re-integrated at Ts / 10, robot-robot and robot-obstacle.'
  note: 'The comparison the issue asks for: the distance constraint lets a robot reach the boundary of the safe set.'
  alternatives:
    robot_robot: change_obs_dist:min_robot_clearance_m
    robot_obstacle: change_obs_dist:min_obstacle_clearance_m

- id: nmpc_cbf.change.beta_margin
  study: nmpc_cbf
  where: Sec. 3.4.2 (choice of beta)
  statement: 'Lane Changing with obstacles: ''small values for beta ... avoid the boundary of the safe set by a wide margin'':
    the smallest clearance is larger at beta = 0.1 than at beta = 0.2.'
  paper: wider margin at smaller beta
  unit: m (clearance at beta = 0.1 minus clearance at beta = 0.2)
  kind: qualitative
  metric: '{change_obs_cbc01:min_clearance_m} - {change_obs_cbc02:min_clearance_m}'
  band:
    min: 0.001
  band_reason: 'Larger by at least 1 mm: above the plant-model mismatch of a step (0.5 mm per robot), which both runs share,
    so a difference of sampling noise does not count as ''larger''. Primary: robot-robot and robot-obstacle together.'
  note: 'Continuous form, the text''s. Alternatives: robot-robot and robot-obstacle apart.'
  alternatives:
    robot_robot: '{change_obs_cbc01:min_robot_clearance_m} - {change_obs_cbc02:min_robot_clearance_m}'
    robot_obstacle: '{change_obs_cbc01:min_obstacle_clearance_m} - {change_obs_cbc02:min_obstacle_clearance_m}'

- id: nmpc_cbf.change.cbc_wider_than_distance
  study: nmpc_cbf
  where: Sec. 3.4.2 against Sec. 3.3 (issue target)
  statement: 'Lane Changing with obstacles: the CBCs (beta = 0.1) keep a larger smallest clearance than the plain distance
    constraints of Sec. 3.3.'
  paper: wider margin with CBCs
  unit: m (clearance with CBCs minus clearance with distance constraints)
  kind: target
  metric: '{change_obs_cbc01:min_clearance_m} - {change_obs_dist:min_clearance_m}'
  band:
    min: 0.001
  band_reason: Larger by at least 1 mm (above a step's plant-model mismatch, shared by both runs). The distance constraint
    is active at the boundary (clearance ~ 0) whenever a conflict arises; a CBC with beta h slows the approach long before.
  note: 'Alternatives: robot-robot and robot-obstacle apart.'
  alternatives:
    robot_robot: '{change_obs_cbc01:min_robot_clearance_m} - {change_obs_dist:min_robot_clearance_m}'
    robot_obstacle: '{change_obs_cbc01:min_obstacle_clearance_m} - {change_obs_dist:min_obstacle_clearance_m}'

- id: nmpc_cbf.change_obs_cbc01.input_bounds
  study: nmpc_cbf
  where: Sec. 3.4.3 (v in [0, 0.2] m/s, omega in [-1.5, 1.5] rad/s)
  statement: 'Lane Changing with obstacles, beta = 0.1: the applied velocities respect their bounds (no reversing).'
  paper: v in [0, 0.2], |omega| <= 1.5
  unit: m/s or rad/s (largest excess)
  kind: identity
  metric: change_obs_cbc01:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: 'True by construction: the inputs are bounded NLP variables and the applied input is a solution''s (or a previous
    plan''s) first input or zero; IPOPT''s bound relaxation is 1e-8 relative. A sanity check.'
  note: Excess = max(v - v_max, v_min - v, |omega| - omega_max, 0).

- id: nmpc_cbf.change_obs_cbc01.timing_median
  study: nmpc_cbf
  where: Sec. 3.4.3 (Ts = 0.05 s), issue target
  statement: 'Lane Changing with three obstacles, continuous CBCs, beta = 0.1: the median per-step solve time (wall, after
    the first solve) is at most Ts / 4.'
  paper: real time
  unit: solve time / Ts
  kind: target
  machine_dependent: true
  metric: change_obs_cbc01:solve_time_median_over_ts
  band:
    max: 0.25
  band_reason: 'The issue''s real-time target at Ts = 0.05 s (median <= Ts / 4); measured on the pipeline''s own runs (tuned
    configuration, CPU cap = Ts), not a timed test: machine-dependent, never gating.'
  note: 'Per-step times of every run: tables/nmpc_cbf_timing (beside Sec. 3.3''s tables/nmpc_timing).'

- id: nmpc_cbf.change_obs_dcbc01.timing_median
  study: nmpc_cbf
  where: Sec. 3.4.3 (Ts = 0.05 s), issue target
  statement: 'Lane Changing with three obstacles, discrete-form CBCs, beta = 0.1 (alternative reading): the median per-step
    solve time (wall, after the first solve) is at most Ts / 4.'
  paper: real time
  unit: solve time / Ts
  kind: target
  machine_dependent: true
  metric: change_obs_dcbc01:solve_time_median_over_ts
  band:
    max: 0.25
  band_reason: 'The issue''s real-time target at Ts = 0.05 s (median <= Ts / 4); measured on the pipeline''s own runs (tuned
    configuration, CPU cap = Ts), not a timed test: machine-dependent, never gating.'
  note: 'Per-step times of every run: tables/nmpc_cbf_timing (beside Sec. 3.3''s tables/nmpc_timing).'

- id: nmpc_cbf.change_obs_cbc01.timing_largest
  study: nmpc_cbf
  where: Sec. 3.4.3 (Ts = 0.05 s), issue target
  statement: 'Lane Changing with three obstacles, continuous CBCs, beta = 0.1: the largest per-step solve time (wall, after
    the first solve) is below Ts.'
  paper: real time
  unit: solve time / Ts
  kind: target
  machine_dependent: true
  metric: change_obs_cbc01:solve_time_max_over_ts
  band:
    max: 1.0
  band_reason: 'The issue''s real-time target at Ts = 0.05 s (max < Ts); measured on the pipeline''s own runs (tuned configuration,
    CPU cap = Ts), not a timed test: machine-dependent, never gating.'
  note: 'Per-step times of every run: tables/nmpc_cbf_timing (beside Sec. 3.3''s tables/nmpc_timing).'

- id: nmpc_cbf.change_obs_dcbc01.timing_largest
  study: nmpc_cbf
  where: Sec. 3.4.3 (Ts = 0.05 s), issue target
  statement: 'Lane Changing with three obstacles, discrete-form CBCs, beta = 0.1 (alternative reading): the largest per-step
    solve time (wall, after the first solve) is below Ts.'
  paper: real time
  unit: solve time / Ts
  kind: target
  machine_dependent: true
  metric: change_obs_dcbc01:solve_time_max_over_ts
  band:
    max: 1.0
  band_reason: 'The issue''s real-time target at Ts = 0.05 s (max < Ts); measured on the pipeline''s own runs (tuned configuration,
    CPU cap = Ts), not a timed test: machine-dependent, never gating.'
  note: 'Per-step times of every run: tables/nmpc_cbf_timing (beside Sec. 3.3''s tables/nmpc_timing).'

- id: nmpc_cbf.layout.model_consistent
  study: nmpc_cbf
  where: Eq. 3.94, Sec. 3.4.1 (heading along the tangent), Figs 3.45-3.47
  statement: The desired trajectories of the three scenarios satisfy the modified unicycle (Eq. 3.94) with their desired inputs.
  paper: consistent
  unit: m/s or rad/s (largest |dx_d/dt - f(x_d, u_d)|, central difference)
  kind: identity
  metric: max({cross_layout:model_residual_max}, {merge_layout:model_residual_max}, {change_layout:model_residual_max})
  band:
    max: 0.0001
  band_reason: True by construction (the controlled point a ahead of an axle that follows a unicycle path has exactly the
    velocity of Eq. 3.94); the check is a central difference with step 1e-5 s, whose error is ~ h |x'''| ~ 1e-5 at the kinks
    of the quintic lane changes' jerk; 1e-4 leaves a margin.
  note: 'The axle''s path: a lane with quintic lane changes; heading: its tangent; v_d, omega_d: its speed and turn rate.'

- id: nmpc_cbf.cross_layout.paths_cut_obstacles
  study: nmpc_cbf
  where: Sec. 3.4.3, Fig. 3.45
  statement: 'Intersection Cross with obstacles: each of three robots'' desired trajectories intersects a circular obstacle.'
  paper: 3
  unit: robots whose desired path enters an obstacle
  kind: identity
  metric: cross_layout:paths_cutting_an_obstacle
  band:
    equals: 3
  band_reason: Our design (config) places the obstacles so; the check recomputes it from the sampled desired trajectories
    (closest approach below r_obs).
  note: Design check, not a result.

- id: nmpc_cbf.cross_layout.conflict
  study: nmpc_cbf
  where: Sec. 3.4.2, Fig. 3.44, Fig. 3.45
  statement: 'Intersection Cross: robots following their desired trajectories would collide (the crossing robot meets each
    lane''s robot).'
  paper: collisions if followed
  unit: m (smallest clearance along the desired trajectories)
  kind: identity
  metric: cross_layout:desired_min_robot_clearance_m
  band:
    max: -0.1
  band_reason: Our design makes robot 1 reach each lane when that lane's robot does (within a = 0.05 m), so the desired clearance
    is about a sqrt(2) - 2 r = -0.25 m; any value below -0.1 m is a real conflict.
  note: Design check, not a result.

- id: nmpc_cbf.merge_layout.one_line
  study: nmpc_cbf
  where: Sec. 3.4.3, Fig. 3.46
  statement: 'Lane Merging: the robots'' desired trajectories all lie along the same line.'
  paper: one line
  unit: m (largest distance of a desired position from the line's mean)
  kind: identity
  metric: merge_layout:desired_collinear_max_offset_m
  band:
    max: 1.0e-09
  band_reason: Our design puts every path on y = 0; exact up to rounding.
  note: Design check, not a result.

- id: nmpc_cbf.merge_layout.tangent_obstacles
  study: nmpc_cbf
  where: Sec. 3.4.3, Fig. 3.46
  statement: 'Lane Merging: the line is tangent to the three circular obstacles.'
  paper: tangent
  unit: m (largest |closest approach - r_obs| over the obstacles)
  kind: identity
  metric: merge_layout:obstacles_tangent_max_gap_m
  band:
    max: 1.0e-09
  band_reason: Our design puts each centre r_obs off the line; exact up to rounding.
  note: Design check, not a result.

- id: nmpc_cbf.change_layout.two_changes
  study: nmpc_cbf
  where: Sec. 3.4.3, Fig. 3.47
  statement: 'Lane Changing: the robots exchange their desired trajectories at two times.'
  paper: 2
  unit: lane changes per robot (fewest)
  kind: identity
  metric: change_layout:lane_changes_per_robot_min
  band:
    equals: 2
  band_reason: 'Our design (config): two lane changes per robot.'
  note: Design check, not a result.

- id: nmpc_cbf.change_layout.conflict
  study: nmpc_cbf
  where: Sec. 3.4.3, Fig. 3.47
  statement: 'Lane Changing: side-by-side robots that swap lanes would collide if they followed their desired trajectories.'
  paper: collisions if followed
  unit: m (smallest clearance along the desired trajectories)
  kind: identity
  metric: change_layout:desired_min_robot_clearance_m
  band:
    max: -0.1
  band_reason: Our design swaps side-by-side robots simultaneously, so they meet mid-way (clearance -2 r = -0.32 m); any value
    below -0.1 m is a real conflict.
  note: Design check, not a result.

- id: nmpc_cbf.change_obs_cbc01_a002.no_collision
  study: nmpc_cbf
  where: Eq. 3.94 (a not given), issue target
  statement: 'Lane Changing with obstacles, continuous CBCs, beta = 0.1, offset a = 0.02 m: no collision (the a sweep).'
  paper: collision-free
  unit: m (smallest clearance)
  kind: target
  metric: change_obs_cbc01_a002:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 <= 0.7 mm (a <= 0.15 m) per robot at the input bounds (1 mm for
    a pair), and between samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1
    mm; 2 mm covers both (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed
    from the plant re-integrated at Ts / 10, robot-robot and robot-obstacle.'
  note: 'How the results move with a: table_3_cbf_a_sweep, fig_3_cbf_a_sweep.'

- id: nmpc_cbf.change_obs_cbc01_a015.no_collision
  study: nmpc_cbf
  where: Eq. 3.94 (a not given), issue target
  statement: 'Lane Changing with obstacles, continuous CBCs, beta = 0.1, offset a = 0.15 m: no collision (the a sweep).'
  paper: collision-free
  unit: m (smallest clearance)
  kind: target
  metric: change_obs_cbc01_a015:min_clearance_m
  band:
    min: -0.002
  band_reason: 'Collision: the safety circles (r = 0.16 m about the controlled point; r + r_obs with an obstacle) overlap,
    i.e. clearance = distance - radii < 0. The constraints hold on the Euler predictions at the samples; the exact plant differs
    from one Euler step by at most (v w + a w^2) Ts^2 / 2 <= 0.7 mm (a <= 0.15 m) per robot at the input bounds (1 mm for
    a pair), and between samples the clearance dips below its sampled values by about |relative acceleration| Ts^2 / 8 < 0.1
    mm; 2 mm covers both (the 0.16-m circle covers the 0.155-m body circle with 5 mm to spare, so no contact). Recomputed
    from the plant re-integrated at Ts / 10, robot-robot and robot-obstacle.'
  note: 'How the results move with a: table_3_cbf_a_sweep, fig_3_cbf_a_sweep.'

- id: nmpc_cbf.gazebo
  study: nmpc_cbf
  where: Sec. 3.4 (introduction), Sec. 3.4.3
  statement: 'The 3D Gazebo/ROS simulations of the three scenarios with four TB3 Burger robots (videos): collision-free navigation
    in all scenarios.'
  paper: 'reported (videos): collision-free navigation in the 3 scenarios'
  unit: ''
  kind: not-computational
  note: 'Not run here: our runs are kinematic simulations with the section''s parameters (exact modified-unicycle plant).'

# Issue 11: readings that repair (bands written before the runs)

- id: nmpc_pose.m1_terminal.reached
  study: nmpc_pose
  where: repair reading (terminal cost P = 50 Q on X(N), beyond Eq. 3.67); literal row nmpc_pose.m1.reached
  statement: 'With a terminal cost P = 50 Q per robot on X(N) (the literal Eq. 3.67 has none), m1 ends with every robot within the goal
    tolerance (0.1 m): the lateral-offset equilibrium is the missing terminal cost''s, not the method''s.'
  paper: all reach
  unit: m (largest final position error)
  kind: target
  metric: m1_terminal:max_final_position_error_m
  band:
    max: 0.1
  band_reason: 'The literal claim''s tolerance (goal_position_tolerance_m = 0.1 m), fixed before the run. NOT blind: w = 50 was chosen
    on this scenario (w = 10 ended 0.16 m short, w = 50 0.074 m), so this row is the calibration, and the other terminal-cost rows test
    it.'
  note: Same settings as the literal scenario; only terminal_weight = 50 differs (TerminalCost, P = 50 Q per robot).

- id: nmpc_pose.m3_terminal.reached
  study: nmpc_pose
  where: repair reading (terminal cost P = 50 Q on X(N), beyond Eq. 3.67); literal row nmpc_pose.m3.reached
  statement: 'With a terminal cost P = 50 Q per robot on X(N) (the literal Eq. 3.67 has none), m3 ends with every robot within the goal
    tolerance (0.1 m): the lateral-offset equilibrium is the missing terminal cost''s, not the method''s.'
  paper: all reach
  unit: m (largest final position error)
  kind: target
  metric: m3_terminal:max_final_position_error_m
  band:
    max: 0.1
  band_reason: 'The literal claim''s tolerance (goal_position_tolerance_m = 0.1 m), fixed before the run. Blind: w = 50 was chosen on
    m1 alone; this scenario had not been run with a terminal cost when the band was written.'
  note: Same settings as the literal scenario; only terminal_weight = 50 differs (TerminalCost, P = 50 Q per robot).

- id: nmpc_pose.sc2_sim_terminal.reached
  study: nmpc_pose
  where: repair reading (terminal cost P = 50 Q on X(N), beyond Eq. 3.67); literal row nmpc_pose.sc2_sim.reached
  statement: 'With a terminal cost P = 50 Q per robot on X(N) (the literal Eq. 3.67 has none), sc2_sim ends with every robot within
    the goal tolerance (0.1 m): the lateral-offset equilibrium is the missing terminal cost''s, not the method''s.'
  paper: all reach
  unit: m (largest final position error)
  kind: target
  metric: sc2_sim_terminal:max_final_position_error_m
  band:
    max: 0.1
  band_reason: 'The literal claim''s tolerance (goal_position_tolerance_m = 0.1 m), fixed before the run. Blind: w = 50 was chosen on
    m1 alone; this scenario had not been run with a terminal cost when the band was written.'
  note: Same settings as the literal scenario; only terminal_weight = 50 differs (TerminalCost, P = 50 Q per robot).

- id: nmpc_pose.sc1_np25_terminal.reached
  study: nmpc_pose
  where: repair reading (terminal cost P = 50 Q on X(N), beyond Eq. 3.67); literal row nmpc_pose.sc1_np25.reached
  statement: 'With a terminal cost P = 50 Q per robot on X(N) (the literal Eq. 3.67 has none), sc1_np25 ends with every robot within
    the goal tolerance (0.1 m): the lateral-offset equilibrium is the missing terminal cost''s, not the method''s.'
  paper: all reach
  unit: m (largest final position error)
  kind: target
  metric: sc1_np25_terminal:max_final_position_error_m
  band:
    max: 0.1
  band_reason: 'The literal claim''s tolerance (goal_position_tolerance_m = 0.1 m), fixed before the run. Blind: w = 50 was chosen on
    m1 alone; this scenario had not been run with a terminal cost when the band was written.'
  note: Same settings as the literal scenario; only terminal_weight = 50 differs (TerminalCost, P = 50 Q per robot).

- id: nmpc_pose.sc1_sim_terminal.reached
  study: nmpc_pose
  where: repair reading (terminal cost P = 50 Q on X(N), beyond Eq. 3.67); literal row nmpc_pose.sc1_sim.all_reached
  statement: 'With a terminal cost P = 50 Q per robot on X(N) (the literal Eq. 3.67 has none), sc1_sim ends with every robot within
    the goal tolerance (0.1 m): the lateral-offset equilibrium is the missing terminal cost''s, not the method''s.'
  paper: all reach
  unit: m (largest final position error)
  kind: target
  metric: sc1_sim_terminal:max_final_position_error_m
  band:
    max: 0.1
  band_reason: 'The literal claim''s tolerance (goal_position_tolerance_m = 0.1 m), fixed before the run. Blind: w = 50 was chosen on
    m1 alone; this scenario had not been run with a terminal cost when the band was written.'
  note: Same settings as the literal scenario; only terminal_weight = 50 differs (TerminalCost, P = 50 Q per robot).

- id: nmpc_pose.sc1_sim_terminal.plateau
  study: nmpc_pose
  where: repair reading (terminal cost P = 50 Q on X(N), beyond Eq. 3.67); literal row nmpc_pose.sc1_plateau
  statement: With the terminal cost, Scenario 1's full-state error falls below Algorithm 1's stop test delta = 0.05 (the loop ends).
  paper: '||X - X_ref|| < delta'
  unit: full-state error norm, smallest over the run
  kind: target
  metric: sc1_sim_terminal:min_state_error_norm
  band:
    max: 0.05
  band_reason: The literal claim's band (delta of the author's script), fixed before the run.
  note: Same settings as the literal scenario; only terminal_weight = 50 differs (TerminalCost, P = 50 Q per robot).

- id: nmpc_pose.sc3_sim_soft.no_solver_failures
  study: nmpc_pose
  where: robust step (exact L1 penalty on Eq. 3.68, weight 1e5); literal row nmpc_pose.sc3_sim.no_solver_failures
  statement: 'With the distance rows softened by an exact L1 penalty (weight 1e5, 70 x the largest multiplier measured on sc1_sim),
    Scenario 3 at Ts = 0.35 s has no failed step: the false infeasibility reports of the warm-started IPOPT are gone.'
  paper: no failed step
  unit: failed steps
  kind: target
  metric: sc3_sim_soft:failures
  band:
    max: 0
  band_reason: 'Predicate fixed before the run: a soft problem is always feasible, so any remaining failure is a solver failure.'
  note: Same settings as sc3_sim (Table 3.1, Ts = 0.35 s); PairwiseDistance(soft_weight = 1e5), reference IPOPT.

- id: nmpc_pose.sc3_sim_soft.slack_small
  study: nmpc_pose
  where: robust step; literal row nmpc_pose.sc3_sim.min_distance
  statement: 'The soft rows hold as hard rows up to the model-plant gap: the largest slack (in squared distance) stays below the Euler
    mismatch''s share, (d_min)^2 - (d_min - 5 cm)^2 = 0.0275 m^2.'
  paper: n/a
  unit: m^2 (largest slack)
  kind: target
  metric: sc3_sim_soft:max_slack
  band:
    max: 0.0275
  band_reason: 'Written before the run from the mechanism of nmpc_pose.sc3_sim.min_distance (a pair up to ~5 cm inside d_min after an
    exact plant step at Ts = 0.35 s): the slack only absorbs what the measured start already violates.'
  note: Same settings as sc3_sim (Table 3.1, Ts = 0.35 s); PairwiseDistance(soft_weight = 1e5), reference IPOPT.

- id: nmpc_pose.sc1_exp_stall.reached
  study: nmpc_pose
  where: stall detector (beyond the dissertation); literal row nmpc_pose.sc1_exp.reached
  statement: With the stall detector (re-plan after 2 s without motion from straight-line and detour guesses, keeping the cheapest plan),
    sc1_exp's swap at d_min = 0.4 m ends with every robot within 0.1 m of its goal.
  paper: all reach
  unit: m (largest final position error)
  kind: target
  metric: sc1_exp_stall:max_final_position_error_m
  band:
    max: 0.1
  band_reason: The literal claim's tolerance, fixed before the run (the detector has not been run on this layout).
  note: Same settings as the literal experiment-condition scenario, with StallPolicy (window from config, 5 cm motion, 0.5 m detours).

- id: nmpc_pose.sc3_exp_stall.reached
  study: nmpc_pose
  where: stall detector (beyond the dissertation); literal row nmpc_pose.sc3_exp.reached
  statement: With the stall detector (re-plan after 3 s without motion from straight-line and detour guesses, keeping the cheapest plan),
    sc3_exp's swap at d_min = 0.4 m ends with every robot within 0.1 m of its goal.
  paper: all reach
  unit: m (largest final position error)
  kind: target
  metric: sc3_exp_stall:max_final_position_error_m
  band:
    max: 0.1
  band_reason: The literal claim's tolerance, fixed before the run (the detector has not been run on this layout).
  note: Same settings as the literal experiment-condition scenario, with StallPolicy (window from config, 5 cm motion, 0.5 m detours).

- id: nmpc_pose.rti_no_failures_sc1_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc1_sim: no failed step in any repeat.'
  paper: no failure
  unit: failed steps (sum over repeats)
  kind: target
  metric: timing:sc1_sim_rti_failures
  band:
    max: 0
  band_reason: 'The issue''s target, fixed before the run (the configuration has no CPU cap: a failure is a QP failure).'
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_median_sc1_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc1_sim: median step at most Ts / 20.'
  paper: <= Ts/20
  unit: median / Ts
  kind: target
  machine_dependent: true
  metric: timing:sc1_sim_rti_median_over_ts
  band:
    max: 0.05
  band_reason: The issue's target (Ts / 20), fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_speedup_sc1_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc1_sim: median step at least 3x faster than the reference configuration,
    in the same process.'
  paper: '>= 3x'
  unit: median reference / configuration
  kind: target
  machine_dependent: true
  metric: timing:sc1_sim_rti_median_speedup
  band:
    min: 3.0
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_cost_sc1_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc1_sim: the same closed-loop cost (Eq. 3.67 along the plant) as the reference
    to within 1 %.'
  paper: within 1 %
  unit: closed-loop cost / reference
  kind: target
  metric: timing:sc1_sim_rti_cost_ratio
  band:
    min: 0.99
    max: 1.01
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'
  repaired_by: [nmpc_pose.sqp2_cost_sc1_sim]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our real-time iteration (one QP per sample); not in the author''s scripts. One Gauss-Newton QP per sample is an approximate step: where the four (or six) robots negotiate the centre the real-time iteration lags the converged plan and the closed loop pays for it; a second QP per sample (sqp2) brings the same run within 1 % (nmpc_pose.sqp2_cost_sc1_sim), so the gap is the iteration budget of the RTI. Expected from the mechanism: above the band, at most 10 % above the reference.'
    evidence: tests/test_nmpc_structured.py::test_the_real_time_iterations_cost_gap_is_its_iteration_budget
    expected: {min: 1.01, max: 1.1}

- id: nmpc_pose.sqp2_no_failures_sc1_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc1_sim: no failed step in any repeat.'
  paper: no failure
  unit: failed steps (sum over repeats)
  kind: target
  metric: timing:sc1_sim_sqp2_failures
  band:
    max: 0
  band_reason: 'The issue''s target, fixed before the run (the configuration has no CPU cap: a failure is a QP failure).'
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.sqp2_median_sc1_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc1_sim: median step at most Ts / 20.'
  paper: <= Ts/20
  unit: median / Ts
  kind: target
  machine_dependent: true
  metric: timing:sc1_sim_sqp2_median_over_ts
  band:
    max: 0.05
  band_reason: The issue's target (Ts / 20), fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.sqp2_speedup_sc1_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc1_sim: median step at least 3x faster than the reference configuration,
    in the same process.'
  paper: '>= 3x'
  unit: median reference / configuration
  kind: target
  machine_dependent: true
  metric: timing:sc1_sim_sqp2_median_speedup
  band:
    min: 3.0
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.sqp2_cost_sc1_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc1_sim: the same closed-loop cost (Eq. 3.67 along the plant) as the reference
    to within 1 %.'
  paper: within 1 %
  unit: closed-loop cost / reference
  kind: target
  metric: timing:sc1_sim_sqp2_cost_ratio
  band:
    min: 0.99
    max: 1.01
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_no_failures_sc2_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc2_sim: no failed step in any repeat.'
  paper: no failure
  unit: failed steps (sum over repeats)
  kind: target
  metric: timing:sc2_sim_rti_failures
  band:
    max: 0
  band_reason: 'The issue''s target, fixed before the run (the configuration has no CPU cap: a failure is a QP failure).'
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_median_sc2_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc2_sim: median step at most Ts / 20.'
  paper: <= Ts/20
  unit: median / Ts
  kind: target
  machine_dependent: true
  metric: timing:sc2_sim_rti_median_over_ts
  band:
    max: 0.05
  band_reason: The issue's target (Ts / 20), fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_speedup_sc2_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc2_sim: median step at least 3x faster than the reference configuration,
    in the same process.'
  paper: '>= 3x'
  unit: median reference / configuration
  kind: target
  machine_dependent: true
  metric: timing:sc2_sim_rti_median_speedup
  band:
    min: 3.0
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_cost_sc2_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc2_sim: the same closed-loop cost (Eq. 3.67 along the plant) as the reference
    to within 1 %.'
  paper: within 1 %
  unit: closed-loop cost / reference
  kind: target
  metric: timing:sc2_sim_rti_cost_ratio
  band:
    min: 0.99
    max: 1.01
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.sqp2_no_failures_sc2_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc2_sim: no failed step in any repeat.'
  paper: no failure
  unit: failed steps (sum over repeats)
  kind: target
  metric: timing:sc2_sim_sqp2_failures
  band:
    max: 0
  band_reason: 'The issue''s target, fixed before the run (the configuration has no CPU cap: a failure is a QP failure).'
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.sqp2_median_sc2_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc2_sim: median step at most Ts / 20.'
  paper: <= Ts/20
  unit: median / Ts
  kind: target
  machine_dependent: true
  metric: timing:sc2_sim_sqp2_median_over_ts
  band:
    max: 0.05
  band_reason: The issue's target (Ts / 20), fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.sqp2_speedup_sc2_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc2_sim: median step at least 3x faster than the reference configuration,
    in the same process.'
  paper: '>= 3x'
  unit: median reference / configuration
  kind: target
  machine_dependent: true
  metric: timing:sc2_sim_sqp2_median_speedup
  band:
    min: 3.0
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.sqp2_cost_sc2_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc2_sim: the same closed-loop cost (Eq. 3.67 along the plant) as the reference
    to within 1 %.'
  paper: within 1 %
  unit: closed-loop cost / reference
  kind: target
  metric: timing:sc2_sim_sqp2_cost_ratio
  band:
    min: 0.99
    max: 1.01
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_no_failures_sc3_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc3_sim: no failed step in any repeat.'
  paper: no failure
  unit: failed steps (sum over repeats)
  kind: target
  metric: timing:sc3_sim_rti_failures
  band:
    max: 0
  band_reason: 'The issue''s target, fixed before the run (the configuration has no CPU cap: a failure is a QP failure).'
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_median_sc3_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc3_sim: median step at most Ts / 20.'
  paper: <= Ts/20
  unit: median / Ts
  kind: target
  machine_dependent: true
  metric: timing:sc3_sim_rti_median_over_ts
  band:
    max: 0.05
  band_reason: The issue's target (Ts / 20), fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_speedup_sc3_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc3_sim: median step at least 3x faster than the reference configuration,
    in the same process.'
  paper: '>= 3x'
  unit: median reference / configuration
  kind: target
  machine_dependent: true
  metric: timing:sc3_sim_rti_median_speedup
  band:
    min: 3.0
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.rti_cost_sc3_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'real-time iteration (one HPIPM QP per sample), sc3_sim: the same closed-loop cost (Eq. 3.67 along the plant) as the reference
    to within 1 %.'
  paper: within 1 %
  unit: closed-loop cost / reference
  kind: target
  metric: timing:sc3_sim_rti_cost_ratio
  band:
    min: 0.99
    max: 1.01
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'
  repaired_by: [nmpc_pose.sqp2_cost_sc3_sim]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our real-time iteration (one QP per sample); not in the author''s scripts. One Gauss-Newton QP per sample is an approximate step: where the four (or six) robots negotiate the centre the real-time iteration lags the converged plan and the closed loop pays for it; a second QP per sample (sqp2) brings the same run within 1 % (nmpc_pose.sqp2_cost_sc3_sim), so the gap is the iteration budget of the RTI. Expected from the mechanism: above the band, at most 10 % above the reference.'
    evidence: tests/test_nmpc_structured.py::test_the_real_time_iterations_cost_gap_is_its_iteration_budget
    expected: {min: 1.01, max: 1.1}

- id: nmpc_pose.sqp2_no_failures_sc3_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc3_sim: no failed step in any repeat.'
  paper: no failure
  unit: failed steps (sum over repeats)
  kind: target
  metric: timing:sc3_sim_sqp2_failures
  band:
    max: 0
  band_reason: 'The issue''s target, fixed before the run (the configuration has no CPU cap: a failure is a QP failure).'
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.sqp2_median_sc3_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc3_sim: median step at most Ts / 20.'
  paper: <= Ts/20
  unit: median / Ts
  kind: target
  machine_dependent: true
  metric: timing:sc3_sim_sqp2_median_over_ts
  band:
    max: 0.05
  band_reason: The issue's target (Ts / 20), fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.sqp2_speedup_sc3_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc3_sim: median step at least 3x faster than the reference configuration,
    in the same process.'
  paper: '>= 3x'
  unit: median reference / configuration
  kind: target
  machine_dependent: true
  metric: timing:sc3_sim_sqp2_median_speedup
  band:
    min: 3.0
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.sqp2_cost_sc3_sim
  study: nmpc_pose
  where: issue target (engine real time)
  statement: 'two Gauss-Newton SQP steps per sample (HPIPM), sc3_sim: the same closed-loop cost (Eq. 3.67 along the plant) as the reference
    to within 1 %.'
  paper: within 1 %
  unit: closed-loop cost / reference
  kind: target
  metric: timing:sc3_sim_sqp2_cost_ratio
  band:
    min: 0.99
    max: 1.01
  band_reason: The issue's target, fixed before the run.
  note: 'Timing benchmark: reference, tuned, rti and sqp2 alternate in one process, 3 repeats, per-step median.'

- id: nmpc_pose.scale_rti_success
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Real-time iteration on the swaps (random and on a circle, m = 2 to 12): every case ends with all robots at their
    goals, no failed step, no collision between samples.'
  paper: all succeed
  unit: fraction of successful cases
  kind: target
  metric: scale:rti_success_fraction
  band:
    min: 1.0
  band_reason: The same predicate as nmpc_pose.scale_success, fixed before the run.
  note: Scale sweep (Ts = 0.2 s, Np = 25, swaps on a 1.5-m circle), configuration rti beside tuned in the same run.
  repaired_by: [nmpc_pose.scale_rti_exact_p50_success, nmpc_pose.scale_sqp2_exact_p50_success]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our real-time iteration on swaps we designed; not in the author''s scripts. The real-time iteration has no failed step (the robust step rescues the QPs a measured pair makes infeasible), but
      two mechanisms of Eq. 3.69 itself remain, as in nmpc_pose.scale_success: at Ts = 0.2 s the exact plant ends up to about
      2.5 cm per pair closer than the Euler prediction (measured before this sweep: pairs at 0.279-0.289 m for d_min = 0.3 m,
      beyond the 1-cm tolerance, at every m >= 4), and without terminal cost robots stop at lateral-offset equilibria (m = 8
      and 12: 0.11-0.15 m from a goal). Expected: the cases with m >= 4 fail, at most half succeed.'
    evidence: tests/test_nmpc_pose_theory.py::test_euler_prediction_breaks_the_band_at_the_scale_sweeps_ts_0_2_and_exact_prediction_closes_it
    expected: {min: 0.0, max: 0.5}

- id: nmpc_pose.scale_rti_median
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Real-time iteration, random swaps m <= 12: the median step is at most Ts / 10 for every m.'
  paper: <= Ts/10
  unit: largest median / Ts over m <= 12
  kind: target
  machine_dependent: true
  metric: scale:rti_median_over_ts_max
  band:
    max: 0.1
  band_reason: The issue's target, fixed before the run.
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps on a 1.5-m circle), configuration rti beside tuned in the same run.

- id: nmpc_pose.scale_rti_p99
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Real-time iteration, swaps m <= 12: the 99th-percentile step is at most Ts / 2 for every m and layout.'
  paper: <= Ts/2
  unit: largest p99 / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:rti_p99_over_ts_max
  alternatives:
    p95: scale:rti_p95_over_ts_max
  band:
    max: 0.5
  band_reason: The issue's target (p99 <= Ts / 2), fixed before the run (the earlier p95 reading is kept as an alternative).
  note: Scale sweep (Ts = 0.2 s, Np = 25, swaps on a 1.5-m circle), configuration rti beside tuned in the same run.

- id: nmpc_pose.scale_rti_max
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Real-time iteration, random swaps m <= 12: every step ends within its sample (max < Ts).'
  paper: < Ts
  unit: largest max / Ts over m <= 12
  kind: target
  machine_dependent: true
  metric: scale:rti_max_over_ts_max
  band:
    max: 1.0
  band_reason: The issue's target, fixed before the run.
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps on a 1.5-m circle), configuration rti beside tuned in the same run.
# ---- scale sweep (issue targets: both layouts, 3 seeds, m <= 12 judged; bands from the issue, before the run) ----

- id: nmpc_pose.scale_tuned_median
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Tuned IPOPT (CPU cap Ts), swaps m <= 12: the median step is at most Ts / 10 for every m and layout.'
  paper: <= Ts/10
  unit: largest median / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:tuned_median_over_ts_max
  band:
    max: 0.1
  band_reason: 'The issue''s target, fixed before the run.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_tuned_p99
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Tuned IPOPT (CPU cap Ts), swaps m <= 12: the 99th-percentile step is at most Ts / 2 for every m and layout.'
  paper: <= Ts/2
  unit: largest p99 / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:tuned_p99_over_ts_max
  band:
    max: 0.5
  band_reason: 'The issue''s target, fixed before the run.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_tuned_max
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Tuned IPOPT (CPU cap Ts), swaps m <= 12: every step ends within its sample (max < Ts).'
  paper: < Ts
  unit: largest max / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:tuned_max_over_ts_max
  band:
    max: 1.0
  band_reason: 'The issue''s target, fixed before the run (the band''s edge, max = Ts, is a step at the CPU cap).'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_tuned_collisions
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Tuned IPOPT (CPU cap Ts), swaps m <= 12: no case has a pair closer than d_min - 1 cm, recomputed from the plant between samples (10 pieces per Ts).'
  paper: no collision
  unit: cases with a collision (m <= 12)
  kind: target
  machine_dependent: true
  metric: scale:tuned_collisions
  band:
    max: 0
  band_reason: 'The issue''s target (zero collisions between samples), fixed before the run; 1 cm is the study''s min-distance tolerance. Machine-dependent: timed-out steps change the trajectory.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_rti_collisions
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Real-time iteration (rti), swaps m <= 12: no case has a pair closer than d_min - 1 cm, recomputed from the plant between samples (10 pieces per Ts).'
  paper: no collision
  unit: cases with a collision (m <= 12)
  kind: target
  metric: scale:rti_collisions
  band:
    max: 0
  band_reason: 'The issue''s target (zero collisions between samples), fixed before the run; 1 cm is the study''s min-distance tolerance.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.
  repaired_by: [nmpc_pose.scale_rti_exact_p50_collisions, nmpc_pose.scale_sqp2_exact_p50_collisions]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our real-time iteration (first-order feasibility only) on swaps we designed; not in the author''s scripts. The Euler prediction of Eq. 3.57 against the exact plant: at Ts = 0.2 s one step of the plant lands 1.25 cm
      from the Euler point per robot (v w Ts^2 / 2), up to 2.5 cm per pair, beyond the 1-cm tolerance wherever a pair meets
      at d_min while turning, which every swap with m >= 4 does in the centre (measured before this sweep: 0.279-0.289 m
      for d_min = 0.3 m). The exact prediction removes it (rti_exact_p50).'
    evidence: tests/test_nmpc_pose_theory.py::test_euler_prediction_breaks_the_band_at_the_scale_sweeps_ts_0_2_and_exact_prediction_closes_it
    expected: {min: 1, max: 30}

- id: nmpc_pose.scale_sqp2_median
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Two SQP steps per sample (sqp2), swaps m <= 12: the median step is at most Ts / 10 for every m and layout.'
  paper: <= Ts/10
  unit: largest median / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:sqp2_median_over_ts_max
  band:
    max: 0.1
  band_reason: 'The issue''s target, fixed before the run.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_sqp2_p99
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Two SQP steps per sample (sqp2), swaps m <= 12: the 99th-percentile step is at most Ts / 2 for every m and layout.'
  paper: <= Ts/2
  unit: largest p99 / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:sqp2_p99_over_ts_max
  band:
    max: 0.5
  band_reason: 'The issue''s target, fixed before the run.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_sqp2_max
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Two SQP steps per sample (sqp2), swaps m <= 12: every step ends within its sample (max < Ts).'
  paper: < Ts
  unit: largest max / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:sqp2_max_over_ts_max
  band:
    max: 1.0
  band_reason: 'The issue''s target, fixed before the run (the band''s edge, max = Ts, is a step at the CPU cap).'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_sqp2_success
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Two SQP steps per sample (sqp2) on the swaps (random and on a circle, m = 2 to 12): every case ends with all robots within 0.1 m of their goals, no failed step, no collision between samples.'
  paper: all succeed
  unit: fraction of successful cases
  kind: target
  metric: scale:sqp2_success_fraction
  band:
    min: 1.0
  band_reason: 'The predicate of nmpc_pose.scale_success, fixed before the run.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.
  repaired_by: [nmpc_pose.scale_sqp2_exact_p50_success]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our two-QP SQP on swaps we designed; not in the author''s scripts. The Euler prediction of Eq. 3.57 against the exact plant: at Ts = 0.2 s one step of the plant lands 1.25 cm
      from the Euler point per robot (v w Ts^2 / 2), up to 2.5 cm per pair, beyond the 1-cm tolerance wherever a pair meets
      at d_min while turning, which every swap with m >= 4 does in the centre (measured before this sweep: 0.279-0.289 m
      for d_min = 0.3 m). Without terminal cost robots also stop at lateral-offset equilibria. Expected: the cases with m >= 4 fail, at most half succeed.'
    evidence: tests/test_nmpc_pose_theory.py::test_euler_prediction_breaks_the_band_at_the_scale_sweeps_ts_0_2_and_exact_prediction_closes_it
    expected: {min: 0.0, max: 0.5}

- id: nmpc_pose.scale_sqp2_collisions
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Two SQP steps per sample (sqp2), swaps m <= 12: no case has a pair closer than d_min - 1 cm, recomputed from the plant between samples (10 pieces per Ts).'
  paper: no collision
  unit: cases with a collision (m <= 12)
  kind: target
  metric: scale:sqp2_collisions
  band:
    max: 0
  band_reason: 'The issue''s target (zero collisions between samples), fixed before the run; 1 cm is the study''s min-distance tolerance.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.
  repaired_by: [nmpc_pose.scale_sqp2_exact_p50_collisions]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our two-QP SQP on swaps we designed; not in the author''s scripts. The Euler prediction of Eq. 3.57 against the exact plant: at Ts = 0.2 s one step of the plant lands 1.25 cm
      from the Euler point per robot (v w Ts^2 / 2), up to 2.5 cm per pair, beyond the 1-cm tolerance wherever a pair meets
      at d_min while turning, which every swap with m >= 4 does in the centre (measured before this sweep: 0.279-0.289 m
      for d_min = 0.3 m). The exact prediction removes it (rti_exact_p50).'
    evidence: tests/test_nmpc_pose_theory.py::test_euler_prediction_breaks_the_band_at_the_scale_sweeps_ts_0_2_and_exact_prediction_closes_it
    expected: {min: 1, max: 30}

- id: nmpc_pose.scale_rti_exact_p50_median
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Real-time iteration with the exact prediction model and the terminal cost P = 50 Q (rti_exact_p50, repair reading), swaps m <= 12: the median step is at most Ts / 10 for every m and layout.'
  paper: <= Ts/10
  unit: largest median / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:rti_exact_p50_median_over_ts_max
  band:
    max: 0.1
  band_reason: 'The issue''s target, fixed before the run.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_rti_exact_p50_p99
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Real-time iteration with the exact prediction model and the terminal cost P = 50 Q (rti_exact_p50, repair reading), swaps m <= 12: the 99th-percentile step is at most Ts / 2 for every m and layout.'
  paper: <= Ts/2
  unit: largest p99 / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:rti_exact_p50_p99_over_ts_max
  band:
    max: 0.5
  band_reason: 'The issue''s target, fixed before the run.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_rti_exact_p50_max
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Real-time iteration with the exact prediction model and the terminal cost P = 50 Q (rti_exact_p50, repair reading), swaps m <= 12: every step ends within its sample (max < Ts).'
  paper: < Ts
  unit: largest max / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:rti_exact_p50_max_over_ts_max
  band:
    max: 1.0
  band_reason: 'The issue''s target, fixed before the run (the band''s edge, max = Ts, is a step at the CPU cap).'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_rti_exact_p50_success
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Real-time iteration with the exact prediction model and the terminal cost P = 50 Q (rti_exact_p50, repair reading) on the swaps (random and on a circle, m = 2 to 12): every case ends with all robots within 0.1 m of their goals, no failed step, no collision between samples.'
  paper: all succeed
  unit: fraction of successful cases
  kind: target
  metric: scale:rti_exact_p50_success_fraction
  band:
    min: 1.0
  band_reason: 'The predicate of nmpc_pose.scale_success, fixed before the run. The reading is chosen before the run: exact prediction (no Euler-plant gap) and the terminal cost of the repair scenarios (P = 50 Q, chosen on m1).'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.
  repaired_by: [nmpc_pose.scale_sqp2_exact_p50_success]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our real-time iteration''s repair reading on swaps we designed; not in the author''s scripts. Found in the first run of this reading (circle m = 4, seeds 1-2: pairs 1.4 cm inside d_min; circle m = 6,
      seed 3: robots 0.47 m from their goals at 24 s): the exact prediction closes the Euler-plant gap, but one real-time
      iteration (one Gauss-Newton QP step per sample, shortened by the line search) satisfies the model rows only to first
      order, so the applied input takes the plant up to 2-4 cm away from the plan''s own X(1), which keeps d_min; and one
      step per sample converges slowly in the symmetric circle swaps, so some robots are still moving at the time cap.
      IPOPT on the same reading (same model, same terminal cost) keeps d_min and reaches every goal on both cases. Expected: a few cases fail, at most half.'
    evidence: tests/test_nmpc_pose_theory.py::test_one_real_time_iteration_is_feasible_to_first_order_only_where_ipopt_keeps_d_min
    expected: {min: 0.5, max: 0.99}

- id: nmpc_pose.scale_rti_exact_p50_collisions
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Real-time iteration with the exact prediction model and the terminal cost P = 50 Q (rti_exact_p50, repair reading), swaps m <= 12: no case has a pair closer than d_min - 1 cm, recomputed from the plant between samples (10 pieces per Ts).'
  paper: no collision
  unit: cases with a collision (m <= 12)
  kind: target
  metric: scale:rti_exact_p50_collisions
  band:
    max: 0
  band_reason: 'The issue''s target (zero collisions between samples), fixed before the run; 1 cm is the study''s min-distance tolerance.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.
  repaired_by: [nmpc_pose.scale_sqp2_exact_p50_collisions]
  known_failure:
    cause: reproduction
    choice: solver
    reason: 'Ours, a target of our real-time iteration''s repair reading on swaps we designed; not in the author''s scripts. Found in the first run of this reading (circle m = 4, seeds 1-2: pairs 1.4 cm inside d_min; circle m = 6,
      seed 3: robots 0.47 m from their goals at 24 s): the exact prediction closes the Euler-plant gap, but one real-time
      iteration (one Gauss-Newton QP step per sample, shortened by the line search) satisfies the model rows only to first
      order, so the applied input takes the plant up to 2-4 cm away from the plan''s own X(1), which keeps d_min; and one
      step per sample converges slowly in the symmetric circle swaps, so some robots are still moving at the time cap.
      IPOPT on the same reading (same model, same terminal cost) keeps d_min and reaches every goal on both cases. Expected: a few cases, at most half of the 26 judged ones.'
    evidence: tests/test_nmpc_pose_theory.py::test_one_real_time_iteration_is_feasible_to_first_order_only_where_ipopt_keeps_d_min
    expected: {min: 1, max: 13}

- id: nmpc_pose.scale_sqp2_exact_p50_median
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Two SQP steps per sample with the exact prediction model and the terminal cost P = 50 Q (sqp2_exact_p50, repair reading), swaps m <= 12: the median step is at most Ts / 10 for every m and layout.'
  paper: <= Ts/10
  unit: largest median / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:sqp2_exact_p50_median_over_ts_max
  band:
    max: 0.1
  band_reason: 'The issue''s target, fixed before the run.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_sqp2_exact_p50_p99
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Two SQP steps per sample with the exact prediction model and the terminal cost P = 50 Q (sqp2_exact_p50, repair reading), swaps m <= 12: the 99th-percentile step is at most Ts / 2 for every m and layout.'
  paper: <= Ts/2
  unit: largest p99 / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:sqp2_exact_p50_p99_over_ts_max
  band:
    max: 0.5
  band_reason: 'The issue''s target, fixed before the run.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_sqp2_exact_p50_max
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Two SQP steps per sample with the exact prediction model and the terminal cost P = 50 Q (sqp2_exact_p50, repair reading), swaps m <= 12: every step ends within its sample (max < Ts).'
  paper: < Ts
  unit: largest max / Ts over the cases with m <= 12
  kind: target
  machine_dependent: true
  metric: scale:sqp2_exact_p50_max_over_ts_max
  band:
    max: 1.0
  band_reason: 'The issue''s target, fixed before the run.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_sqp2_exact_p50_success
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Two SQP steps per sample with the exact prediction model and the terminal cost P = 50 Q (sqp2_exact_p50, repair reading) on the swaps (random and on a circle, m = 2 to 12): every case ends with all robots within 0.1 m of their goals, no failed step, no collision between samples.'
  paper: all succeed
  unit: fraction of successful cases
  kind: target
  metric: scale:sqp2_exact_p50_success_fraction
  band:
    min: 1.0
  band_reason: 'The predicate of nmpc_pose.scale_success, fixed before the run (written after the first run of rti_exact_p50, before any run of this reading).'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.scale_sqp2_exact_p50_collisions
  study: nmpc_pose
  where: issue target (engine real time at scale)
  statement: 'Two SQP steps per sample with the exact prediction model and the terminal cost P = 50 Q (sqp2_exact_p50, repair reading), swaps m <= 12: no case has a pair closer than d_min - 1 cm, recomputed from the plant between samples (10 pieces per Ts).'
  paper: no collision
  unit: cases with a collision (m <= 12)
  kind: target
  metric: scale:sqp2_exact_p50_collisions
  band:
    max: 0
  band_reason: 'The issue''s target (zero collisions between samples), fixed before the run; 1 cm is the study''s min-distance tolerance.'
  note: Scale sweep (Ts = 0.2 s, Np = 25, random swaps and swaps on a circle, radius 1.5 m), every configuration in the same run.

- id: nmpc_pose.sc1_exp_margin.min_distance
  study: nmpc_pose
  where: repair reading (constraint tightened by the odometry noise margin); literal row nmpc_pose.sc1_exp.min_distance
  statement: With the NLP keeping the measured positions d_min + 2.1 cm apart (3 sqrt(2) sigma of the 5-mm odometry noise), sc1_exp's
    plant keeps every pair at least d_min - 1 cm apart.
  paper: n/a (repairs the literal row)
  unit: m (min pairwise distance - d_min)
  kind: target
  metric: '{sc1_exp_margin:min_pairwise_distance_m} - {sc1_exp_margin:d_min_m}'
  band:
    min: -0.01
  band_reason: 'The literal claim''s band, fixed before the run: the margin covers the measurement noise of a pair at three standard
    deviations, so the plant should stay within the literal 1-cm tolerance.'
  note: Same settings as sc1_exp; only d_min_margin_m = 0.021 differs.

- id: nmpc_pose.sc2_exp_margin.min_distance
  study: nmpc_pose
  where: repair reading (constraint tightened by the odometry noise margin); literal row nmpc_pose.sc2_exp.min_distance
  statement: With the NLP keeping the measured positions d_min + 2.1 cm apart (3 sqrt(2) sigma of the 5-mm odometry noise), sc2_exp's
    plant keeps every pair at least d_min - 1 cm apart.
  paper: n/a (repairs the literal row)
  unit: m (min pairwise distance - d_min)
  kind: target
  metric: '{sc2_exp_margin:min_pairwise_distance_m} - {sc2_exp_margin:d_min_m}'
  band:
    min: -0.01
  band_reason: 'The literal claim''s band, fixed before the run: the margin covers the measurement noise of a pair at three standard
    deviations, so the plant should stay within the literal 1-cm tolerance.'
  note: Same settings as sc2_exp; only d_min_margin_m = 0.021 differs.

- id: nmpc_pose.sc3_exp_margin.min_distance
  study: nmpc_pose
  where: repair reading (constraint tightened by the odometry noise margin); literal row nmpc_pose.sc3_exp.min_distance
  statement: With the NLP keeping the measured positions d_min + 2.1 cm apart (3 sqrt(2) sigma of the 5-mm odometry noise) and the exact
    prediction model (the Euler gap at Ts = 0.3 s), sc3_exp's plant keeps every pair at least d_min - 1 cm apart.
  paper: n/a (repairs the literal row)
  unit: m (min pairwise distance - d_min)
  kind: target
  metric: '{sc3_exp_margin:min_pairwise_distance_m} - {sc3_exp_margin:d_min_m}'
  band:
    min: -0.01
  band_reason: 'The literal claim''s band, fixed before the run: the margin covers the measurement noise of a pair at three standard
    deviations, so the plant should stay within the literal 1-cm tolerance.'
  note: 'Same settings as sc3_exp; only d_min_margin_m = 0.021 differs (and prediction: exact).'
# --------------------------------------------------------------------------- Sec. 3.5, NMPC-LBF (study nmpc_lbf)
# Bands written before the registered runs (issue 13). Every safety number is recomputed from the plant
# trajectories between samples against the true circles; the robots' controllers saw only their own scans.

- id: nmpc_lbf.sc1.reached
  study: nmpc_lbf
  where: Sec. 3.5.3, Figs 3.51 and 3.53 (scenario 1)
  statement: 'In scenario 1 a single robot stabilizes to its goal pose at the origin among six unknown static obstacles: it
    comes within e_ref of the goal (the loop of Algorithm 6 ends).'
  paper: reaches the goal
  unit: m (final distance of the robot from its goal position)
  kind: qualitative
  metric: sc1:max_final_distance_m
  band: {max: 0.1}
  band_reason: 'Algorithm 6 runs until the distance to the goal is below e_ref = 0.1 (Sec. 3.5.2), so reaching the goal is
    a final distance of at most 0.1 m within the run''s time cap (40 s, about three times the straight-line time at
    0.2 m/s).'
  note: 'Layout of Sec. 3.2 (six obstacles, radius 0.2 m on a 1.2 m ring, as the quaternion study sets it); start chosen.'
  alternatives:
    sc1_script_label: sc1_script_label:max_final_distance_m
    true_barrier_baseline: sc1:true_max_final_distance_m

- id: nmpc_lbf.sc1.no_collision
  study: nmpc_lbf
  where: Sec. 3.5 (introduction), Sec. 3.5.3 (scenario 1)
  statement: 'NMPC-LBF navigates the robot without collision with the unknown obstacles.'
  paper: collision-free
  unit: m (smallest surface-to-surface clearance, robot disc of 0.105 m, between samples)
  note: 'Plant: exact integration of Eq. 3.94; prediction: Euler.'
  kind: qualitative
  metric: sc1:min_clearance_m
  band: {min: 0.0}
  band_reason: 'A collision is a negative clearance between the robot''s disc and a true obstacle circle; recomputed from the
    exact plant at 10 points per Ts, so a contact between samples counts.'
  alternatives:
    sc1_script_label: sc1_script_label:min_clearance_m
    true_barrier_baseline: sc1:true_min_clearance_m

- id: nmpc_lbf.sc1.cbc_learned
  study: nmpc_lbf
  where: Sec. 3.5.2, Eq. 3.105 (scenario 1)
  statement: 'Each applied input satisfies the CBC of Eq. 3.105 with the barrier learned at that step: grad h_hat . f + beta
    h_hat >= 0 at the measured pose and along the plant until the next sample.'
  paper: CBC holds
  unit: smallest CBC value along the applied inputs (m/s)
  note: 'Evaluated with the network the NLP used at that step (NumPy forward and gradient of the same weights).'
  kind: qualitative
  metric: sc1:cbc_learned_between_samples_min
  band: {min: -1.0e-06}
  band_reason: 'Since issue 27 judged along the plant between samples, not at the NLP''s own k = 0 row: grad h_hat . f
    + beta h_hat with the step''s network at t_k + j Ts / S (j = 0..S-1, S = substeps), the input held. At j = 0 it is
    the NLP row (alternative at_samples), which a solved step keeps to IPOPT''s tolerance (1e-8 scale), so -1e-6 is the
    tolerance; between samples the held input is not re-checked, and the text says the CBC holds. Band unchanged,
    written before any between-samples value of this run.'
  alternatives:
    at_samples: sc1:cbc_learned_min
    sc1_script_label: sc1_script_label:cbc_learned_min

- id: nmpc_lbf.sc2.reached
  study: nmpc_lbf
  where: Sec. 3.5.3, Figs 3.52 and 3.54 (scenario 2)
  statement: 'In scenario 2 four robots stabilize to their goal poses among two unknown static obstacles, each seeing the
    others only through its LiDAR.'
  paper: all reach
  unit: m (largest final distance of a robot from its goal position)
  kind: qualitative
  metric: sc2:max_final_distance_m
  band: {max: 0.1}
  band_reason: 'e_ref = 0.1 (Sec. 3.5.2) per robot: every robot ends within 0.1 m of its goal within the time cap (25 s, about three
    times the straight-line time).'
  note: 'Layout chosen (the text gives none): a pinwheel of four 1.6-m paths, one obstacle on each horizontal path.'
  alternatives:
    true_barrier_baseline: sc2:true_max_final_distance_m

- id: nmpc_lbf.sc2.no_collision
  study: nmpc_lbf
  where: Sec. 3.5 (introduction), Sec. 3.5.3 (scenario 2)
  statement: 'No robot collides with another robot or an obstacle (decentralized, no communication).'
  paper: collision-free
  unit: m (smallest surface-to-surface clearance over robot pairs and robot-obstacle pairs, between samples)
  note: 'Robot discs of 0.105 m; each robot''s LiDAR sees the other robots'' discs.'
  kind: qualitative
  metric: sc2:min_clearance_m
  band: {min: 0.0}
  band_reason: 'A collision is a negative clearance between two robot discs (0.105 m) or a disc and an obstacle, recomputed
    from the exact plant at 10 points per Ts.'
  alternatives:
    true_barrier_baseline: sc2:true_min_clearance_m
  readings:
    nearest_return:
      metric: sc2_nearest:min_clearance_m
      note: 'Beyond the dissertation (issue 27): each sample labelled by its distance to the nearest LiDAR return minus delta
        (label nearest_return, scenario sc2_nearest), negative within delta of a return in every direction; everything else
        as sc2. Chosen from the audit''s mechanism before this run; the band is the claim''s.'
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'Eq. 3.101 makes a sample unsafe only on a ray that returns: it has no sideways margin. A disc robot whose sensor ray straight ahead misses an obstacle (the line passes it closer than the robot radius but beyond its own radius) moves along samples labelled safe all the way to contact: from a safe start 1 m away, the exact, noise-free Eq. 3.101 field of each step''s scan is above 0.2 at every predicted point and the CBC of Eq. 3.98 with it holds at beta (evidence: no network involved, so neither the training nor sigma_h is the cause; the audit measured the field at +0.2 to +1.2 at every predicted point before the contact in this run). The labelling that measures the distance to the nearest return instead (reading nearest_return, beyond the dissertation) keeps the robots clear in the same scenario. Scenario 2: robot 1 passes over the obstacle at (0, 0.4) between the other robots.'
    evidence: tests/test_nmpc_lbf.py::test_the_exact_eq_3_101_field_lets_a_disc_robot_pass_obliquely_into_an_obstacle_from_a_safe_start
    expected: {min: -0.225, max: 0.0}

- id: nmpc_lbf.sc2.cbc_learned
  study: nmpc_lbf
  where: Sec. 3.5.2, Eq. 3.105 (scenario 2)
  statement: 'Each applied input of every robot satisfies its CBC with its own learned barrier at that step, at its pose
    and along the plant until the next sample.'
  paper: CBC holds
  unit: smallest CBC value over the robots' applied inputs (m/s)
  note: 'Each robot''s own network and NLP.'
  kind: qualitative
  metric: sc2:cbc_learned_between_samples_min
  band: {min: -1.0e-06}
  band_reason: 'Since issue 27 judged along the plant between samples, not at the NLP''s own k = 0 row: grad h_hat . f
    + beta h_hat with the step''s network at t_k + j Ts / S (j = 0..S-1, S = substeps), the input held. At j = 0 it is
    the NLP row (alternative at_samples), which a solved step keeps to IPOPT''s tolerance (1e-8 scale), so -1e-6 is the
    tolerance; between samples the held input is not re-checked, and the text says the CBC holds. Band unchanged,
    written before any between-samples value of this run.'
  alternatives:
    at_samples: sc2:cbc_learned_min
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'Judged between samples (issue 27) the learned CBC fails on solved steps, where the NLP row at k = 0 holds (-77 on robot 3 at step 157, whose k = 0 value is +6.8; the failed-solve fallback this reason named before, -18.8 at the samples, is no longer the worst). Closed form: at the sensor, where the robot is, Eq. 3.101''s labels of a ray that returns at D and of its empty neighbour differ by about d_max - D, across rho 2 pi / R (1.7 mm at one step from the sensor), so any barrier within 0.1 of them has a gradient above 400 there and grad h . f at 0.2 m/s beyond 80 m/s, while beta h is at most 0.26: a CBC imposed at the sample says nothing about the rest of the interval. The expected range was rewritten when the between-samples value was first seen (this session), from that bound: up to (d_max - delta) R v / (2 pi rho) = 150 m/s for rho = 1 cm.'
    evidence: tests/test_nmpc_lbf.py::test_eq_3_101_jumps_between_neighbouring_rays_at_the_sensor_so_a_fitted_barrier_is_steep_where_the_robot_is
    expected:
      min: -150.0
      max: -1e-06
- id: nmpc_lbf.sc3.reached
  study: nmpc_lbf
  where: Sec. 3.5.3 ("the case where the environment changes over time", videos only)
  statement: 'With an obstacle crossing its path more slowly than it moves, the robot still reaches its goal.'
  paper: reaches the goal
  unit: m (final distance from the goal position)
  kind: qualitative
  metric: sc3:max_final_distance_m
  band: {max: 0.1}
  band_reason: 'e_ref = 0.1 (Sec. 3.5.2), within the 30-s cap. The scenario is ours (the text shows it only in videos).'
  note: chosen

- id: nmpc_lbf.sc3.no_collision
  study: nmpc_lbf
  where: Sec. 3.5.3-3.5.4 (dynamic obstacles; the limitation names only faster obstacles along the robot's velocity)
  statement: 'A non-aggressive dynamic obstacle crossing the path (slower than the robot) is avoided.'
  paper: collision-free
  unit: m (smallest surface-to-surface clearance, between samples)
  note: 'chosen'
  kind: qualitative
  metric: sc3:min_clearance_m
  band: {min: 0.0}
  band_reason: 'Negative clearance is a collision, recomputed from the exact plant and the obstacle''s true motion at 10
    points per Ts.'
  alternatives:
    true_barrier_baseline: sc3:true_min_clearance_m
  readings:
    nearest_return:
      metric: sc3_nearest:min_clearance_m
      note: 'Beyond the dissertation (issue 27): each sample labelled by its distance to the nearest LiDAR return minus delta
        (label nearest_return, scenario sc3_nearest), negative within delta of a return in every direction; everything else
        as sc3. Chosen from the audit''s mechanism before this run; the band is the claim''s.'
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'Eq. 3.101 makes a sample unsafe only on a ray that returns: it has no sideways margin. A disc robot whose sensor ray straight ahead misses an obstacle (the line passes it closer than the robot radius but beyond its own radius) moves along samples labelled safe all the way to contact: from a safe start 1 m away, the exact, noise-free Eq. 3.101 field of each step''s scan is above 0.2 at every predicted point and the CBC of Eq. 3.98 with it holds at beta (evidence: no network involved, so neither the training nor sigma_h is the cause; the audit measured the field at +0.2 to +1.2 at every predicted point before the contact in this run). The labelling that measures the distance to the nearest return instead (reading nearest_return, beyond the dissertation) keeps the robots clear in the same scenario. Scenario 3: the crossing obstacle (0.1 m/s) meets the robot obliquely; a snapshot barrier has no term for its motion either.'
    evidence: tests/test_nmpc_lbf.py::test_the_exact_eq_3_101_field_lets_a_disc_robot_pass_obliquely_into_an_obstacle_from_a_safe_start
    expected: {min: -0.255, max: 0.0}

- id: nmpc_lbf.sc4.limitation_collides
  study: nmpc_lbf
  where: Sec. 3.5.4 (Limitations)
  statement: 'If the velocity vector of a dynamic obstacle aligns with that of the robot and has a greater magnitude, they
    might collide, since the robot''s inputs are bounded and nothing constrains the obstacle.'
  paper: might collide
  unit: m (smallest surface-to-surface clearance, between samples)
  kind: target
  metric: sc4:min_clearance_m
  band: {max: 0.0}
  band_reason: 'The limitation shows when the run collides (clearance <= 0): an obstacle at 0.3 m/s from behind, faster than
    v_max = 0.2 m/s. A run that escapes (positive clearance) would not refute "might", but it would not show the limitation
    either, and is reported as failed.'
  note: 'A target since issue 27 (a demonstration of ours): the scenario is built to show the limitation (an obstacle from behind faster than v_max, baseline off), so it collides by construction; it tests our scenario, not the text. Chosen; the true-barrier baseline of this scenario runs in the campaign overlay only (its infeasible steps cost 80 CPU-s).'

- id: nmpc_lbf.sc1.prop1_guarantee
  study: nmpc_lbf
  where: Sec. 3.5.4, Proposition 1, Eq. 3.107
  statement: 'If beta satisfies Eq. 3.107, the CBC of the learned barrier guarantees safety: wherever (3.107) and the learned
    CBC hold, the CBC of the true barrier (3.98) holds.'
  paper: no counterexample
  unit: predicted points (k = 1..N_s-1 of every applied plan) where (3.107) and the learned CBC hold and the true CBC fails
  note: 'True CBC at predicted points k >= 1 (the label field is not defined at the sensor itself).'
  kind: qualitative
  metric: sc1:prop1_counterexamples
  band: {max: 0}
  band_reason: 'A sufficient condition has no counterexample: any point where its premises hold and its conclusion fails
    refutes it. The true barrier is Eq. 3.101''s label as a field of the plane (noise-free ray casting from the same
    sensor pose), sigma_h its largest error on 200 held-out points of the step, gradients by central differences.'
  alternatives:
    sc1_script_label: sc1_script_label:prop1_counterexamples
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'Proposition 1 is not a valid sufficient condition (paper/errata.yaml): (3.107) bounds beta by the gradient
      error''s norm, which says nothing about the sign of e_grad^T f, so wherever the true barrier falls faster along f
      than the learned one (e_grad^T f < 0) the learned CBC can hold and the true one fail; a three-number counterexample
      is in the evidence test. Expected: at least one such point, at most every point checked.'
    evidence: tests/test_nmpc_lbf.py::test_proposition_1_has_a_counterexample
    expected: {min: 1, max: 1000000}

- id: nmpc_lbf.sc1.proof_step_3_112
  study: nmpc_lbf
  where: Sec. 3.5.4, proof of Proposition 1, Eqs. 3.110-3.112
  statement: 'The proof''s step: (3.107) with |e_h| <= sigma_h gives e_grad^T f + beta e_h >= 0 (Eq. 3.112).'
  paper: no counterexample
  unit: predicted points where (3.107) holds and (3.112) does not
  note: 'Primary reading of sigma_h: the largest |e_h| on the step''s held-out points.'
  kind: qualitative
  metric: sc1:cond_107_not_112
  band: {max: 0}
  band_reason: 'A valid implication has no counterexample among the points where its premise holds; evaluated with the same
    errors as the Proposition''s check.'
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'From beta |e_h| <= |e_grad^T f| it does not follow that e_grad^T f + beta e_h >= 0 (Eq. 3.112): it fails
      wherever e_grad^T f < -beta e_h, e.g. e_grad^T f < 0 and e_h > 0; the second inequality of Eq. 3.110 also reverses
      Cauchy-Schwarz (paper/errata.yaml). Expected: at least one point, at most every point where (3.107) holds.'
    evidence: tests/test_nmpc_lbf.py::test_condition_3_107_does_not_give_3_112
    expected: {min: 1, max: 1000000}

- id: nmpc_lbf.sc2.prop1_guarantee
  study: nmpc_lbf
  where: Sec. 3.5.4, Proposition 1, Eq. 3.107 (scenario 2)
  statement: 'As for scenario 1, on every robot of scenario 2.'
  paper: no counterexample
  unit: predicted points where (3.107) and the learned CBC hold and the true CBC fails
  note: 'As scenario 1.'
  kind: qualitative
  metric: sc2:prop1_counterexamples
  band: {max: 0}
  band_reason: 'A sufficient condition has no counterexample (as nmpc_lbf.sc1.prop1_guarantee).'
  known_failure:
    cause: dissertation
    route: closed_form
    reason: 'As nmpc_lbf.sc1.prop1_guarantee: (3.107) does not control the sign of e_grad^T f, so the learned CBC can hold
      where the true one fails.'
    evidence: tests/test_nmpc_lbf.py::test_proposition_1_has_a_counterexample
    expected: {min: 1, max: 1000000}

- id: nmpc_lbf.sc1.sigma_h
  study: nmpc_lbf
  where: 'Sec. 3.5.4, Eq. 3.106 (issue target: the approximation error per step, beyond the text)'
  statement: 'The learned barrier is sigma_h-close to the true one with sigma_h below delta on the median step (held-out
    points over the sensing disc).'
  paper: not reported
  unit: m (median over steps of sigma_h = max |e_h| on 200 held-out points)
  note: 'Ground truth: Eq. 3.101''s label as a field (noise-free), from the step''s sensor pose.'
  kind: target
  metric: sc1:sigma_h_median_m
  band: {max: 0.2}
  band_reason: 'sigma_h < delta = 0.2 m keeps the learned zero level inside the unsafe band of half width delta on every
    held-out point; the text gives no value (issue 13: report sigma_h per step).'
  alternatives:
    rmse_median: sc1:rmse_h_median_m
    sc1_script_label: sc1_script_label:sigma_h_median_m
  readings:
    author_code:
      metric: author_sc1:eq101_sigma_h_median_m
      note: 'The author''s nmpc_lbf.py replayed on the same scenario (author_sc1, src/mamp/nmpc_lbf/author.py), its network
        against the same field (Eq. 3.101, delta = 0.2 m) on 200 held-out points per step; against its own label as a field
        (d_lidar - 0.15 - rho) it is author_sc1:sigma_h_median_m.'
      known_failure:
        cause: dissertation
        route: author_code
        reason: 'The author''s code fails it too, on the same problem: its labels lie in (-0.3, 0] only (its safe test is
          never true), while the field rises to about d_max - delta off the returns and jumps across every shadow edge, so
          its largest held-out error is of the order of a metre. Expected between delta and d_max.'
        evidence: tests/test_nmpc_lbf_author.py::test_the_author_s_learned_barrier_is_far_from_the_true_one
        expected: {min: 0.2, max: 1.5}
  known_failure:
    cause: dissertation
    route: author_code
    reason: 'Eq. 3.101''s field jumps across the edge of every obstacle''s shadow (from |d - d_obs| - delta to
      |d - d_max| - delta, 0.7 m at 0.3 m from the sensor for a 0.2-m obstacle 0.8 m away), so a continuous network''s
      largest error near the edge is at least half the jump, above delta; the held-out points land near the edges at
      every step that sees an obstacle. The author''s code, replayed on the same scenario (author_sc1), fails it too (reading
      row author_code): its own label d_lidar - margin - rho jumps across the same edges, and its network is trained on
      the band only. Expected between delta and d_max.'
    evidence: tests/test_nmpc_lbf_author.py::test_the_author_s_learned_barrier_is_far_from_the_true_one
    expected: {min: 0.2, max: 1.5}

- id: nmpc_lbf.sc1.rmse_h
  study: nmpc_lbf
  where: 'Sec. 3.5.4, Eq. 3.106 (issue target)'
  statement: 'The learned barrier''s RMS error on held-out points is below delta / 2 on the median step.'
  paper: not reported
  unit: m (median over steps of the RMS of e_h on 200 held-out points)
  note: 'Same held-out points as sigma_h.'
  kind: target
  metric: sc1:rmse_h_median_m
  band: {max: 0.1}
  band_reason: 'Half the unsafe band''s half width (delta / 2 = 0.1 m): a typical error that leaves the zero level well
    inside the band (chosen).'
  readings:
    author_code:
      metric: author_sc1:eq101_rmse_h_median_m
      note: 'The author''s nmpc_lbf.py replayed on the same scenario (author_sc1), its network against Eq. 3.101''s field
        (delta = 0.2 m) on the same kind of held-out points; against its own label field it is author_sc1:rmse_h_median_m.'
      known_failure:
        cause: dissertation
        route: author_code
        reason: 'The author''s code fails it too, on the same problem: trained on labels in (-0.3, 0] only, its network
          cannot follow a field that rises to about d_max - delta and jumps at every shadow edge. Expected between delta / 2
          and d_max.'
        evidence: tests/test_nmpc_lbf_author.py::test_the_author_s_learned_barrier_is_far_from_the_true_one
        expected: {min: 0.1, max: 1.5}
  known_failure:
    cause: dissertation
    route: author_code
    reason: 'Eq. 3.101''s field has a jump at every shadow edge and a kink at every return, finer than 36 rays resolve
      and sharper than the tanh network follows, so the held-out RMS error stays above delta / 2 even after the network
      fits its own samples well (a network trained as configured on the start''s scan:
      tests/test_nmpc_lbf.py::test_the_configured_network_cannot_fit_eq_3_101_to_delta_over_2_rms). The author''s code,
      replayed on the same scenario (author_sc1, reading row author_code), fails it too. Expected between delta / 2 and
      1.5 delta.'
    evidence: tests/test_nmpc_lbf_author.py::test_the_author_s_learned_barrier_is_far_from_the_true_one
    expected: {min: 0.1, max: 0.3}

- id: nmpc_lbf.sc1.baseline_reached
  study: nmpc_lbf
  where: 'issue 13: the baseline with the true barrier of the known obstacles (Sec. 3.4''s CBC, Eq. 3.89)'
  statement: 'The same NMPC with the true barrier of the known obstacles reaches the goal of scenario 1 without collision.'
  paper: beyond the dissertation
  unit: m (final distance from the goal position)
  note: 'Sec. 3.4''s barrier ||p - z||^2 - (delta + r_obs)^2 (ObstacleCbc), told the obstacles.'
  kind: target
  metric: sc1:true_max_final_distance_m
  band: {max: 0.1}
  band_reason: 'e_ref = 0.1 as for NMPC-LBF, so the two runs compare.'

- id: nmpc_lbf.sc1.baseline_no_collision
  study: nmpc_lbf
  where: 'issue 13: the true-barrier baseline'
  statement: 'The true-barrier baseline keeps a positive clearance in scenario 1.'
  paper: beyond the dissertation
  unit: m (smallest clearance between samples)
  note: 'Same clearance computation as NMPC-LBF.'
  kind: target
  metric: sc1:true_min_clearance_m
  band: {min: 0.0}
  band_reason: 'Eq. 3.89 with the safety radius delta keeps delta = 0.2 m from every surface on the Euler model; the exact
    plant and the between-sample motion take far less than the 0.095 m left beyond the robot''s radius.'

- id: nmpc_lbf.sc2.baseline_no_collision
  study: nmpc_lbf
  where: 'issue 13: the true-barrier baseline (the other robots told, with their velocities)'
  statement: 'The true-barrier baseline keeps a positive clearance in scenario 2.'
  paper: beyond the dissertation
  unit: m (smallest clearance between samples)
  note: 'Same clearance computation as NMPC-LBF.'
  kind: target
  metric: sc2:true_min_clearance_m
  band: {min: 0.0}
  band_reason: 'As for scenario 1; each robot takes the others as obstacles moving at their last velocity.'

- id: nmpc_lbf.sc1.step_median
  study: nmpc_lbf
  where: 'Sec. 3.5.4 ("a powerful computational resource on the robot is required"); issue 13 speed target'
  statement: 'Per-step time (LiDAR and sampling, training, NLP solve) below Ts on the median step, one robot, Ts = 0.05 s.'
  paper: issue target
  unit: median step time / Ts
  note: 'Machine-dependent: reported, never gating; split in tables/lbf_timing.'
  kind: target
  machine_dependent: true
  metric: sc1:step_median_over_ts
  band: {max: 1.0}
  band_reason: 'Real time: a step must finish within its sample (issue 13: median below Ts). Wall time on the 2-core shared
    machine, steps after the first (the first includes the initial training).'

- id: nmpc_lbf.sc1.step_p95
  study: nmpc_lbf
  where: 'issue 13 speed target'
  statement: 'The 95th percentile of the per-step time is below 2 Ts, one robot.'
  paper: issue target
  unit: p95 step time / Ts
  note: 'Machine-dependent.'
  kind: target
  machine_dependent: true
  metric: sc1:step_p95_over_ts
  band: {max: 2.0}
  band_reason: 'issue 13: p95 below 2 Ts.'

- id: nmpc_lbf.sc2.step_median
  study: nmpc_lbf
  where: 'issue 13 speed target (per robot, scenario 2)'
  statement: 'Per robot in scenario 2, the median step time is below Ts (the slowest robot).'
  paper: issue target
  unit: median step time / Ts (largest over the robots)
  note: 'Machine-dependent.'
  kind: target
  machine_dependent: true
  metric: sc2:step_median_over_ts
  band: {max: 1.0}
  band_reason: 'issue 13: median below Ts per robot (each robot would run on its own computer; here they share one core in
    turn, and each robot''s own steps are timed).'

- id: nmpc_lbf.sc2.step_p95
  study: nmpc_lbf
  where: 'issue 13 speed target (per robot, scenario 2)'
  statement: 'Per robot in scenario 2, the 95th percentile of the step time is below 2 Ts.'
  paper: issue target
  unit: p95 step time / Ts (largest over the robots)
  note: 'Machine-dependent.'
  kind: target
  machine_dependent: true
  metric: sc2:step_p95_over_ts
  band: {max: 2.0}
  band_reason: 'issue 13: p95 below 2 Ts.'

- id: nmpc_lbf.experiments
  study: nmpc_lbf
  where: Sec. 3.5.3 (experimental tests)
  statement: 'The method was implemented on an actual TB3 Burger in three scenarios with one or two unknown static obstacles
    (and with a changing environment).'
  paper: 3 experimental scenarios
  unit: physical experiments
  note: 'Physical experiments: listed, not reproduced.'
  kind: not-computational

# The author's Sec. 3.5 script replayed (issue 27; src/mamp/nmpc_lbf/author.py, scenario author_sc1: src/nmpc_lbf.py of
# GitHub asalimil/NMPC-LBF on our sc1, every switch at the script's behaviour). Targets: they are about the author's
# script, not the dissertation's text. Bands written before the first run of author_sc1, from the facts measured when
# the script was replayed by hand (issue 27) and the precision they are stated to.

- id: nmpc_lbf.author_sc1.no_safe_sample
  study: nmpc_lbf
  where: the author's nmpc_lbf.py, safe_boundary_unsafe_sample_creator (Algorithm 7, Eq. 3.101)
  statement: 'The script''s safe-sample test "Ds < d - b and Ds > d + b" is never true: no sample of any scan is labelled
    safe.'
  paper: n/a (the author's script)
  unit: samples that passed the safe test, over every scan of the run (the first training's included)
  kind: target
  metric: author_sc1:safe_samples
  band: {min: 0, max: 0}
  band_reason: 'With b = 0.15 > 0 no distance is below d - b and above d + b at once, so the count is 0 on every scan; exact.'
  note: 'Switch safe_test (either_side: "or", the samples off the band; tests/test_nmpc_lbf_author.py).'

- id: nmpc_lbf.author_sc1.labels_in_band
  study: nmpc_lbf
  where: the author's nmpc_lbf.py, safe_boundary_unsafe_sample_creator
  statement: 'Every label the script trains on lies in (-0.3, 0]: only the unsafe branch d - b < Ds < d + b keeps samples,
    labelled d - b - Ds.'
  paper: n/a (the author's script)
  unit: m (largest of the highest label and -0.3 minus the lowest label, over every scan of the run)
  kind: target
  metric: 'max({author_sc1:label_max}, -0.3 - {author_sc1:label_min})'
  band: {max: 0.0}
  band_reason: 'The fact as stated: labels in (-2b, 0] with b = 0.15 m, so the highest label is at most 0 and the lowest at
    least -0.3; the metric is at most 0 exactly when both hold.'
  note: 'A network with a tanh output trained on labels of one sign only: its zero level is not a learned boundary.'

- id: nmpc_lbf.author_sc1.empty_rays
  study: nmpc_lbf
  where: the author's nmpc_lbf.py, callback_lidar (inf read as d_max = 1.5 m), on sc1's start
  statement: '59 of the 72 rays of the first scan return nothing within d_max = 1.5 m.'
  paper: n/a (the author's script)
  unit: rays without a return in the first scan (of 72)
  kind: target
  metric: author_sc1:first_scan_empty_rays
  band: {min: 59, max: 59}
  band_reason: 'A count from noise-free ray casting at a fixed start, stated exactly (59 of 72): exact.'
  note: 'Our simulated LiDAR (72 rays at 2 pi r / 72, range 1.5 m) at sc1''s start, where the script reads Gazebo''s scan.'
  known_failure:
    cause: undecided
    settle: 'The hand replay''s start pose and sensor point. The same sensor reads 59 empty rays from (1.6, 0.45), 0.15 m
      (sc1''s offset a) ahead of sc1''s start along its heading, where sc1''s offset point would put the LiDAR of a robot
      whose axle is at sc1''s start: rerun author_sc1 from the hand replay''s pose, once it is known, to settle it.'
    reason: 'From sc1''s start (1.75, 0.45), where the replay puts the script''s robot (its axle, its LiDAR), 9 of the 72
      rays hit an obstacle within 1.5 m and 63 return nothing; the hand replay''s 59 is not reproduced from this start.
      Expected: 63, a deterministic count.'
    evidence: tests/test_nmpc_lbf_author.py::test_sc1_s_start_scan_has_63_empty_rays_and_59_from_0p15_m_ahead
    expected: {min: 63, max: 63}

- id: nmpc_lbf.author_sc1.unsafe_ring
  study: nmpc_lbf
  where: the author's nmpc_lbf.py, callback_lidar and the unsafe test
  statement: 'The empty rays, read as returns at d_max, put a ring of unsafe labels at 1.35-1.5 m from the robot.'
  paper: n/a (the author's script)
  unit: m (smallest margin of the empty rays' samples inside [1.35, 1.5] m from the sensor, first scan)
  kind: target
  metric: 'min({author_sc1:ring_inner_m} - 1.35, 1.5 - {author_sc1:ring_outer_m})'
  band: {min: 0.0}
  band_reason: 'The fact as stated: the band of an empty ray is (d_max - b, d_max + b) cut at d_max, i.e. 1.35-1.5 m; every
    such sample must lie within it.'
  note: 'Switch empty_rays (dropped: no samples from an empty ray).'

- id: nmpc_lbf.author_sc1.ray_directions
  study: nmpc_lbf
  where: the author's nmpc_lbf.py, Angles = np.linspace(0, 2*np.pi, num=numRays)
  statement: 'The 72 ray angles of linspace(0, 2 pi, 72) count 0 and 2 pi twice: 71 directions.'
  paper: n/a (the author's script)
  unit: distinct ray directions the samples are placed along
  kind: target
  metric: author_sc1:ray_directions
  band: {min: 71, max: 71}
  band_reason: 'linspace includes both ends, and 0 and 2 pi are one direction: exactly 71.'
  note: 'The sensor casts ray r at 2 pi r / 72 and the script places its samples at 2 pi r / 71 (up to 5 degrees off at r
    = 71). Switch ray_angles (scan: the sensor''s own angles).'

- id: nmpc_lbf.author_sc1.terminal_weight_zero
  study: nmpc_lbf
  where: the author's nmpc_lbf.py, "QF = np.zeros((3,3)); Q[0,0] = 5; Q[1,1] = 5; Q[2,2] = 0.05"
  statement: 'The lines meant for the terminal weight overwrite Q, and the terminal weight stays 0.'
  paper: n/a (the author's script)
  unit: largest entry of the terminal weight QF the NLP uses
  kind: target
  metric: author_sc1:terminal_q_max
  band: {min: 0.0, max: 0.0}
  band_reason: 'QF is created as zeros and never written: exactly 0.'
  note: 'Switch terminal_weight (fixed: Q = diag(2.5, 2.5, 0.05), QF = diag(5, 5, 0.05)).'

- id: nmpc_lbf.author_sc1.stage_weight_overwritten
  study: nmpc_lbf
  where: the author's nmpc_lbf.py, the Q and QF lines
  statement: 'The stage weight the NLP uses is the terminal line''s diag(5, 5, 0.05), not the Q line''s diag(2.5, 2.5, 0.05).'
  paper: n/a (the author's script)
  unit: position entry of the stage weight Q
  kind: target
  metric: author_sc1:stage_q_xy
  band: {min: 5.0, max: 5.0}
  band_reason: 'The second line writes Q[0,0] = 5 after the first wrote 2.5: exactly 5.'
  note: 'Twice the Q line''s weight on the position, no terminal term: with R = diag(0.05, 0.05) the script drives harder
    than the text''s R = diag(2, 0.5).'

- id: nmpc_lbf.author_sc1.time_to_goal
  study: nmpc_lbf
  where: the author's nmpc_lbf.py on sc1 (issue 27's hand replay)
  statement: 'Replayed on sc1, the script brings the robot within e_ref = 0.1 m of the goal in 9.1 s (ours, sc1: 9.6 s).'
  paper: n/a (the author's script)
  unit: s (first time the axle point is within 0.1 m of the goal position)
  kind: target
  metric: author_sc1:time_to_goal_s
  band: {min: 9.05, max: 9.15}
  band_reason: 'The fact is stated to 0.1 s, so half a unit either side; with T = 0.05 s that is the sample at 9.1 s and one
    on each side. The replay is deterministic for its seed: a value outside is a difference from the hand replay (its
    network start, a detail of the order of operations), not noise.'
  note: 'Same metric as sc1''s time_to_goal_s (Algorithm 6''s e_ref on the position), on the point the script controls (the
    axle); the script''s own stop test (3-vector, heading included) is script_stop_time_s. A goal never reached is reported
    as the run''s duration (15 s, the cap), all_reached false.'
  known_failure:
    cause: undecided
    settle: 'The hand replay''s start pose and heading convention (see nmpc_lbf.author_sc1.empty_rays: its scan matches a
      sensor 0.15 m ahead of sc1''s start): a rerun of author_sc1 from that pose, and one with heading continuous, would
      say whether the 9.1 s comes from the start or from the heading read as 2 arcsin(qz).'
    reason: 'Replayed from sc1''s start with every switch at the script, the robot does not reach the goal within the 15-s
      cap: sc1''s goal heading is pi, the edge of 2 arcsin(qz), so once the plant''s heading passes pi the script reads
      -pi + e and its cost asks for a full turn (the robot turns 5.2 rad in all); after 5.1 s it crawls (|v| below 0.05
      m/s) 1.2 m from the goal, its CBC capping the speed at beta h_hat / |grad h_hat| with a barrier re-learned about
      the robot at every step (h_hat at the robot about 0.23, though every label is at most 0). Expected: the cap.'
    evidence: tests/test_nmpc_lbf_author.py::test_the_script_s_heading_wraps_at_sc1_s_goal_heading
    expected: {min: 15.0, max: 15.0}

- id: nmpc_lbf.author_sc1.min_clearance
  study: nmpc_lbf
  where: the author's nmpc_lbf.py on sc1 (issue 27's hand replay)
  statement: 'Replayed on sc1, the script''s robot comes within 0.064 m of an obstacle (ours, sc1: 0.134 m).'
  paper: n/a (the author's script)
  unit: m (smallest surface-to-surface clearance, disc of 0.105 m about the axle, between samples)
  kind: target
  metric: author_sc1:min_clearance_m
  band: {min: 0.0635, max: 0.0645}
  band_reason: 'The fact is stated to 1 mm (0.064 m), so half a unit either side; recomputed from the exact plant at 10
    points per T as sc1''s.'
  note: 'The script computes no clearance; the disc is sc1''s 0.105 m, about the point the script controls.'
  known_failure:
    cause: undecided
    settle: 'As nmpc_lbf.author_sc1.time_to_goal: the replay from the hand replay''s start pose, which would pass the ring
      where the hand replay''s robot passed it.'
    reason: 'The replayed robot never passes the ring of obstacles (nmpc_lbf.author_sc1.time_to_goal): it stalls 1.2 m
      from the goal, 0.16 m from the obstacle at (1.04, -0.6), so its smallest clearance is that of the stall, not of a
      passage between two obstacles. Expected: above the hand replay''s 0.064 m and below the start''s 0.42 m.'
    evidence: tests/test_nmpc_lbf_author.py::test_the_script_s_heading_wraps_at_sc1_s_goal_heading
    expected: {min: 0.0645, max: 0.42}

# ---------------------------------------------------------------- robustness campaigns (issue 14; beyond the dissertation)
# metric campaign.<name>:<variant>.<column>: the campaign's aggregate (tables/campaigns/<name>.csv), written to
# results/campaigns/<name>/metrics.json; the bands hold at either campaign size (small in `snakemake all`).

- id: nmpc_pose.campaign_swaps.no_collision
  study: nmpc_pose
  where: 'issue 14, campaign (a) (Sec. 3.3, Eq. 3.68)'
  statement: 'On random swaps and crossings, with the reference, rti and sqp2 solver configurations, no run collides between
    samples: the distance of the plant''s exact arcs never falls below d_min - 1 cm.'
  paper: issue target
  unit: colliding runs (largest count over the six variants)
  kind: target
  metric: 'max({campaign.nmpc_swaps:reference_swap.collided_count}, {campaign.nmpc_swaps:rti_swap.collided_count},
    {campaign.nmpc_swaps:sqp2_swap.collided_count}, {campaign.nmpc_swaps:reference_crossing.collided_count},
    {campaign.nmpc_swaps:rti_crossing.collided_count}, {campaign.nmpc_swaps:sqp2_crossing.collided_count})'
  band: {max: 0}
  band_reason: 'Written before the campaign ran. The campaign predicts with the exact unicycle (prediction: exact), so Eq. 3.68
    on the plan holds on the plant at the samples whenever a step solves (the reference NLP exactly; rti and sqp2 up to the
    linearization of one or two Gauss-Newton QPs, whose violation is of order (v Ts)^2 w / d_min, about 1-2 mm here; a failed
    QP falls to the robust IPOPT step). Between samples the relative motion of two robots covers at most 2 v_max Ts = 8.8 cm,
    and a chord of that length dips at most d - sqrt(d^2 - (v_max Ts)^2) = 3.2 mm inside a circle of radius d = 0.3 m (plus
    the arcs'' bending, under 1 mm at w_max Ts = 0.57 rad). Both stay under the 1-cm tolerance, so every variant must record
    zero collisions.'
  note: 'With Eq. 3.57''s Euler prediction (the scale study''s setting) the plant dips about 2 cm below d_min on crossings
    (probed on seed 400000 before choosing the exact prediction); the tuned variants have their own claim (CPU cap).'

- id: nmpc_pose.campaign_swaps.no_collision_tuned
  study: nmpc_pose
  where: 'issue 14, campaign (a) (Sec. 3.3, Eq. 3.68)'
  statement: 'On random swaps and crossings, with the tuned solver configuration (IPOPT, CPU cap Ts), no run collides
    between samples.'
  paper: issue target
  unit: colliding runs (largest count over the two tuned variants)
  kind: target
  machine_dependent: true
  metric: 'max({campaign.nmpc_swaps:tuned_swap.collided_count}, {campaign.nmpc_swaps:tuned_crossing.collided_count})'
  band: {max: 0}
  band_reason: 'Written before the campaign ran. As nmpc_pose.campaign_swaps.no_collision, for every step that solves within
    its CPU cap; a step cut by the cap applies the engine''s fallback, which the sampled constraint does not cover, and how
    often the cap cuts depends on the machine (machine-dependent).'
  note: 'Machine-dependent: the CPU cap of the tuned configuration is Ts.'

- id: nmpc_pose.campaign_swaps.rti_within_ts
  study: nmpc_pose
  where: 'issue 14, campaign (a): solve-time distribution against Ts'
  statement: 'The real-time iteration (rti) solves every step of every run within Ts.'
  paper: issue target
  unit: largest solve time / Ts over the rti runs
  kind: target
  machine_dependent: true
  metric: 'max({campaign.nmpc_swaps:rti_swap.solve_max_over_ts_max}, {campaign.nmpc_swaps:rti_crossing.solve_max_over_ts_max})'
  band: {max: 1.0}
  band_reason: 'Written before the campaign ran. The point of the real-time iteration is one QP per sample; a step slower than
    Ts could not run in real time. Measured wall time (machine-dependent); the scale study measures the same for m up to 12.'
  note: 'Machine-dependent. The per-run maximum of solve time / Ts, then the largest over the runs.'

- id: nmpc_cbf.campaign_fields.no_collision
  study: nmpc_cbf
  where: 'issue 14, campaign (d) (Sec. 3.4, Eq. 3.88, 3.93)'
  statement: 'Through random obstacle fields, the NMPC with the continuous CBC, the discrete CBC and the distance constraint
    never collides: the smallest clearance, recomputed from the plant between samples, stays above -2 mm.'
  paper: issue target
  unit: m (smallest clearance over every run of the three variants)
  kind: target
  metric: 'min({campaign.cbf_fields:cbc.min_clearance_m_min}, {campaign.cbf_fields:dcbc.min_clearance_m_min},
    {campaign.cbf_fields:distance.min_clearance_m_min})'
  band: {min: -0.002}
  band_reason: 'Written before the campaign ran, from the method''s guarantee: every variant imposes a hard constraint that
    keeps h >= 0 on the Euler prediction at the samples (the CBCs by forward invariance of h >= 0 under h(k+1) >= (1 - beta
    Ts) h(k), the distance constraint directly), and the exact plant differs from one Euler step by at most (v w + a w^2)
    Ts^2 / 2 = 0.5 mm, the between-sample dip under 0.1 mm: the 2-mm band of the study''s no_collision claims. A step whose
    solve fails applies the fallback, which this does not cover: such runs show in the any_failed_step rate.'
  note: 'Completed runs only (a run that errs or times out counts in the failed-runs column of tables/campaigns/cbf_fields.md).'

- id: nmpc_cbf.campaign_fields.no_collision_beta02
  study: nmpc_cbf
  where: 'issue 14, campaign (d) (Sec. 3.4, Eq. 3.88, 3.93)'
  statement: 'Through random obstacle fields, the NMPC with the continuous CBC at beta = 0.2 never collides: the smallest
    clearance, recomputed from the plant between samples, stays above -2 mm.'
  paper: issue target
  unit: m (smallest clearance over the cbc02 runs)
  kind: target
  metric: campaign.cbf_fields:cbc02.min_clearance_m_min
  band: {min: -0.002}
  band_reason: 'Written before the cbc02 variant ran (added after the three variants of nmpc_cbf.campaign_fields.no_collision
    had run): the same guarantee and the same 2-mm band; a larger beta lets the robot approach faster, (1 - beta Ts) stays
    in (0, 1), and the Euler-to-plant mismatch bound does not depend on beta.'
  note: 'Completed runs only.'

- id: nmpc_lbf.campaign_fields.true_barrier_no_collision
  study: nmpc_lbf
  where: 'issue 14, campaign (d) (Sec. 3.5, Eq. 3.89)'
  statement: 'Through random obstacle fields, the NMPC with the true barrier of the obstacles never collides: the smallest
    clearance, recomputed on the truth between samples, stays above -2 mm.'
  paper: issue target
  unit: m (smallest clearance over the true-barrier runs)
  kind: target
  metric: campaign.lbf_fields:true_barrier.min_clearance_m_min
  band: {min: -0.002}
  band_reason: 'Written before the campaign ran. The true-barrier CBC (Eq. 3.89 in 3.98) is a hard constraint on the Euler
    prediction of the static circles it is told: forward invariance of h >= 0 at the samples up to the Euler-to-plant
    mismatch (v w + a w^2) Ts^2 / 2 < 0.4 mm at the input bounds (a = 0.15 m, w_max = 0.75 rad/s, Ts = 0.05 s), and a
    between-sample dip far below 1 mm: 2 mm as the cbf campaign. No band is set for the learned barrier: its guarantee
    (Proposition 1) holds only where the learned barrier is within sigma_h of the true one, which the campaign measures
    rather than assumes.'
  note: 'Completed runs only. The learned variant''s collisions and clearances are in tables/campaigns/lbf_fields.md.'
