# Claims of the nmpc_pose study (Sec. 3.3), parked while the study is in progress (issue 6 stays open).
# Bands were written before the runs (helper branch nmpc_pose). 22 of these 50 fail in the current runs
# (see paper/pending/README.md); they move back into paper/claims.yaml, unchanged, when the study is
# registered in src/mamp/studies.py.

- id: nmpc_pose.m1.reached
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 1)
  statement: 'one robot changes its pose: every robot reaches its goal position within the stated tolerance (no deadlock).'
  paper: all reach
  unit: bool
  kind: qualitative
  metric: m1:all_reached
  band:
    equals: true
  band_reason: The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that the final position error of every robot is at most goal_position_tolerance_m = 0.1 m (chosen; the NMPC
    without terminal cost keeps a few-cm offset) within the run's time cap.
  note: chosen
- id: nmpc_pose.m1.input_bounds
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 1), Eq. 3.69
  statement: 'one robot changes its pose: the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: quantitative
  metric: m1:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: Bounds are variable bounds of the NLP; IPOPT may exceed them only by its bound relaxation (1e-8 relative),
    far below 1e-6.
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.
- id: nmpc_pose.m2.reached
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 2)
  statement: 'two robots swap along nearly the same line: every robot reaches its goal position within the stated tolerance
    (no deadlock).'
  paper: all reach
  unit: bool
  kind: qualitative
  metric: m2:all_reached
  band:
    equals: true
  band_reason: The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that the final position error of every robot is at most goal_position_tolerance_m = 0.1 m (chosen; the NMPC
    without terminal cost keeps a few-cm offset) within the run's time cap.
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
  kind: quantitative
  metric: m2:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: Bounds are variable bounds of the NLP; IPOPT may exceed them only by its bound relaxation (1e-8 relative),
    far below 1e-6.
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.
- id: nmpc_pose.m3.reached
  study: nmpc_pose
  where: Sec. 3.3.4 (videos, m = 3)
  statement: 'three robots cross paths: every robot reaches its goal position within the stated tolerance (no deadlock).'
  paper: all reach
  unit: bool
  kind: qualitative
  metric: m3:all_reached
  band:
    equals: true
  band_reason: The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that the final position error of every robot is at most goal_position_tolerance_m = 0.1 m (chosen; the NMPC
    without terminal cost keeps a few-cm offset) within the run's time cap.
  note: chosen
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
  kind: quantitative
  metric: m3:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: Bounds are variable bounds of the NLP; IPOPT may exceed them only by its bound relaxation (1e-8 relative),
    far below 1e-6.
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.
- id: nmpc_pose.sc1_sim.reached
  study: nmpc_pose
  where: Fig. 3.24, Table 3.1
  statement: 'Scenario 1 (4-robot square swap), simulation parameters: every robot reaches its goal position within the stated
    tolerance (no deadlock).'
  paper: all reach
  unit: bool
  kind: qualitative
  metric: sc1_sim:all_reached
  band:
    equals: true
  band_reason: The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that the final position error of every robot is at most goal_position_tolerance_m = 0.1 m (chosen; the NMPC
    without terminal cost keeps a few-cm offset) within the run's time cap.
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
  kind: quantitative
  metric: sc1_sim:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: Bounds are variable bounds of the NLP; IPOPT may exceed them only by its bound relaxation (1e-8 relative),
    far below 1e-6.
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.
- id: nmpc_pose.sc2_sim.reached
  study: nmpc_pose
  where: Fig. 3.26, Table 3.1
  statement: 'Scenario 2 (5 robots, V to the goal formation), simulation parameters: every robot reaches its goal position
    within the stated tolerance (no deadlock).'
  paper: all reach
  unit: bool
  kind: qualitative
  metric: sc2_sim:all_reached
  band:
    equals: true
  band_reason: The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that the final position error of every robot is at most goal_position_tolerance_m = 0.1 m (chosen; the NMPC
    without terminal cost keeps a few-cm offset) within the run's time cap.
  note: 'goals of Fig. 3.26; the V start is chosen; d_min = 0.2 (chosen: goals 3 and 4 are only 0.25 m apart)'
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
  kind: quantitative
  metric: sc2_sim:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: Bounds are variable bounds of the NLP; IPOPT may exceed them only by its bound relaxation (1e-8 relative),
    far below 1e-6.
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.
- id: nmpc_pose.sc3_sim.reached
  study: nmpc_pose
  where: Fig. 3.28, Table 3.1
  statement: 'Scenario 3 (6-robot hexagon swap), simulation parameters: every robot reaches its goal position within the stated
    tolerance (no deadlock).'
  paper: all reach
  unit: bool
  kind: qualitative
  metric: sc3_sim:all_reached
  band:
    equals: true
  band_reason: The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that the final position error of every robot is at most goal_position_tolerance_m = 0.1 m (chosen; the NMPC
    without terminal cost keeps a few-cm offset) within the run's time cap.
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
- id: nmpc_pose.sc3_sim.input_bounds
  study: nmpc_pose
  where: Fig. 3.28, Table 3.1, Eq. 3.69
  statement: 'Scenario 3 (6-robot hexagon swap), simulation parameters: the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: quantitative
  metric: sc3_sim:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: Bounds are variable bounds of the NLP; IPOPT may exceed them only by its bound relaxation (1e-8 relative),
    far below 1e-6.
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.
- id: nmpc_pose.sc1_exp.reached
  study: nmpc_pose
  where: Fig. 3.25, Table 3.1
  statement: 'Scenario 1 with the experiment''s parameters (simulated): every robot reaches its goal position within the stated
    tolerance (no deadlock).'
  paper: all reach
  unit: bool
  kind: qualitative
  metric: sc1_exp:all_reached
  band:
    equals: true
  band_reason: The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that the final position error of every robot is at most goal_position_tolerance_m = 0.1 m (chosen; the NMPC
    without terminal cost keeps a few-cm offset) within the run's time cap.
  note: square at +-0.71 m (Fig. 3.25, garbled goals read as the simulation's layout), Ts = 0.1, Np = 45, d_min = 0.4 (hardware
    script), odometry noise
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
- id: nmpc_pose.sc1_exp.input_bounds
  study: nmpc_pose
  where: Fig. 3.25, Table 3.1, Eq. 3.69
  statement: 'Scenario 1 with the experiment''s parameters (simulated): the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: quantitative
  metric: sc1_exp:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: Bounds are variable bounds of the NLP; IPOPT may exceed them only by its bound relaxation (1e-8 relative),
    far below 1e-6.
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.
- id: nmpc_pose.sc2_exp.reached
  study: nmpc_pose
  where: Fig. 3.27, Table 3.1
  statement: 'Scenario 2 with the experiment''s parameters (simulated): every robot reaches its goal position within the stated
    tolerance (no deadlock).'
  paper: all reach
  unit: bool
  kind: qualitative
  metric: sc2_exp:all_reached
  band:
    equals: true
  band_reason: The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that the final position error of every robot is at most goal_position_tolerance_m = 0.1 m (chosen; the NMPC
    without terminal cost keeps a few-cm offset) within the run's time cap.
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
- id: nmpc_pose.sc2_exp.input_bounds
  study: nmpc_pose
  where: Fig. 3.27, Table 3.1, Eq. 3.69
  statement: 'Scenario 2 with the experiment''s parameters (simulated): the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: quantitative
  metric: sc2_exp:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: Bounds are variable bounds of the NLP; IPOPT may exceed them only by its bound relaxation (1e-8 relative),
    far below 1e-6.
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.
- id: nmpc_pose.sc3_exp.reached
  study: nmpc_pose
  where: Fig. 3.29, Table 3.1
  statement: 'Scenario 3 with the experiment''s parameters (simulated): every robot reaches its goal position within the stated
    tolerance (no deadlock).'
  paper: all reach
  unit: bool
  kind: qualitative
  metric: sc3_exp:all_reached
  band:
    equals: true
  band_reason: The dissertation shows the runs only as snapshots/videos; start poses or constants are partly chosen, so the
    predicate is that the final position error of every robot is at most goal_position_tolerance_m = 0.1 m (chosen; the NMPC
    without terminal cost keeps a few-cm offset) within the run's time cap.
  note: goals of Fig. 3.29; Ts = 0.3, Np = 35, v in +-0.15, w in +-1.5, d_min = 0.4, odometry noise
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
- id: nmpc_pose.sc3_exp.input_bounds
  study: nmpc_pose
  where: Fig. 3.29, Table 3.1, Eq. 3.69
  statement: 'Scenario 3 with the experiment''s parameters (simulated): the applied velocities respect their bounds.'
  paper: '|v| <= v_max, |w| <= w_max'
  unit: m/s or rad/s (largest excess)
  kind: quantitative
  metric: sc3_exp:input_bound_excess
  band:
    max: 1.0e-06
  band_reason: Bounds are variable bounds of the NLP; IPOPT may exceed them only by its bound relaxation (1e-8 relative),
    far below 1e-6.
  note: Excess = max(|v| - v_max, |w| - w_max, 0) over the run.
- id: nmpc_pose.sim_no_solver_failures
  study: nmpc_pose
  where: Sec. 3.3.4, Algorithm 1
  statement: IPOPT solves every step of the three simulation scenarios (no failure, no fallback).
  paper: implied
  unit: failed steps
  kind: qualitative
  metric: '{sc1_sim:failures} + {sc2_sim:failures} + {sc3_sim:failures}'
  band:
    max: 0
  band_reason: The dissertation reports no failure; any failed step (counted, with the fallback applied) fails the predicate.
  note: Reference configuration (Algorithm 1 options, primal warm start of Algorithm 3).
- id: nmpc_pose.sc1_plateau
  study: nmpc_pose
  where: Sec. 3.3.2 (stop test), Algorithm 1
  statement: Noise free, Scenario 1's full-state error plateaus above the script's stop test of 0.05 (NMPC without terminal
    cost keeps an offset), so the while loop of Algorithm 1 would not end.
  paper: stop test ||X - X_ref|| < delta = 0.05
  unit: full-state error norm at the end
  kind: qualitative
  metric: sc1_sim:final_state_error_norm
  band:
    min: 0.05
    max: 0.2
  band_reason: 'Measured before filing (issue): a plateau near 0.098. Predicate: the final error lies above delta = 0.05 (the
    stop test is not met) and below 0.2 (the robots are at their goals up to the known offset).'
  note: The run stops at its time cap instead; the position tolerance decides 'reached'.
- id: nmpc_pose.deadlock1_resolved
  study: nmpc_pose
  where: Sec. 3.3.5, Fig. 3.42 (type 1)
  statement: 'Deadlock type 1 (two robots head-on): the centralized NMPC with an adequate horizon brings every robot to its
    goal.'
  paper: resolved
  unit: bool
  kind: qualitative
  metric: deadlock1:all_reached
  band:
    equals: true
  band_reason: 'The deadlock layouts are our design of Fig. 3.42 (not given numerically); predicate: every robot within 0.1
    m of its goal within the time cap.'
  note: Np = 30, Ts = 0.1 (chosen, inside the recommended 25-110); a 2-cm lateral offset breaks the exact mirror symmetry
    (chosen).
- id: nmpc_pose.deadlock1_short_horizon_fails
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P), Fig. 3.42 (type 1)
  statement: 'Deadlock type 1: with a horizon that is too short the robots stall before their goals.'
  paper: too small N_P -> deadlock
  unit: bool
  kind: qualitative
  metric: deadlock1_short:all_reached
  band:
    equals: false
  band_reason: 'Sec. 3.3.5: if N_P is too small robots ''can become stuck in immobile deadlock configurations''. Predicate:
    with Np = 3 not every robot is within 0.1 m of its goal at the time cap.'
  note: Same layout and time cap as the resolved run; only Np differs.
- id: nmpc_pose.deadlock2_resolved
  study: nmpc_pose
  where: Sec. 3.3.5, Fig. 3.42 (type 2)
  statement: 'Deadlock type 2 (three robots converging symmetrically on the centre): the centralized NMPC with an adequate
    horizon brings every robot to its goal.'
  paper: resolved
  unit: bool
  kind: qualitative
  metric: deadlock2:all_reached
  band:
    equals: true
  band_reason: 'The deadlock layouts are our design of Fig. 3.42 (not given numerically); predicate: every robot within 0.1
    m of its goal within the time cap.'
  note: Np = 30, Ts = 0.1 (chosen, inside the recommended 25-110); a 2-cm lateral offset breaks the exact mirror symmetry
    (chosen).
- id: nmpc_pose.deadlock2_short_horizon_fails
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P), Fig. 3.42 (type 2)
  statement: 'Deadlock type 2: with a horizon that is too short the robots stall before their goals.'
  paper: too small N_P -> deadlock
  unit: bool
  kind: qualitative
  metric: deadlock2_short:all_reached
  band:
    equals: false
  band_reason: 'Sec. 3.3.5: if N_P is too small robots ''can become stuck in immobile deadlock configurations''. Predicate:
    with Np = 3 not every robot is within 0.1 m of its goal at the time cap.'
  note: Same layout and time cap as the resolved run; only Np differs.
- id: nmpc_pose.deadlock3_resolved
  study: nmpc_pose
  where: Sec. 3.3.5, Fig. 3.42 (type 3)
  statement: 'Deadlock type 3 (a robot whose goal lies behind a robot parked at its own goal): the centralized NMPC with an
    adequate horizon brings every robot to its goal.'
  paper: resolved
  unit: bool
  kind: qualitative
  metric: deadlock3:all_reached
  band:
    equals: true
  band_reason: 'The deadlock layouts are our design of Fig. 3.42 (not given numerically); predicate: every robot within 0.1
    m of its goal within the time cap.'
  note: Np = 30, Ts = 0.1 (chosen, inside the recommended 25-110); a 2-cm lateral offset breaks the exact mirror symmetry
    (chosen).
- id: nmpc_pose.deadlock3_short_horizon_fails
  study: nmpc_pose
  where: Sec. 3.3.5 (tuning N_P), Fig. 3.42 (type 3)
  statement: 'Deadlock type 3: with a horizon that is too short the robots stall before their goals.'
  paper: too small N_P -> deadlock
  unit: bool
  kind: qualitative
  metric: deadlock3_short:all_reached
  band:
    equals: false
  band_reason: 'Sec. 3.3.5: if N_P is too small robots ''can become stuck in immobile deadlock configurations''. Predicate:
    with Np = 3 not every robot is within 0.1 m of its goal at the time cap.'
  note: Same layout and time cap as the resolved run; only Np differs.
- id: nmpc_pose.shooting_m2
  study: nmpc_pose
  where: Sec. 3.3.3 (multiple shooting), Sec. 3.3.6
  statement: Multiple shooting solves the NMPC faster than single shooting (m2, same steps, same solver options).
  paper: multiple shooting is faster
  unit: median solve-time ratio single / multiple
  kind: qualitative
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
  kind: qualitative
  metric: timing:sc1_sim_tuned_max_over_ts
  band:
    max: 0.5
  band_reason: 'The issue''s target, written before measuring: below Ts / 2 on every step after the (offline) first one. The
    CPU cap (Ts / 2) makes a timed-out step count as a failure (next claim), so both must hold.'
  note: Shared 2-core machine; timings measured in the same process for both configurations.
- id: nmpc_pose.tuned_no_failures_sc1_sim
  study: nmpc_pose
  where: Sec. 3.3 (real time), issue target
  statement: 'Tuned configuration, sc1_sim: no step fails or times out.'
  paper: implied
  unit: failed steps
  kind: qualitative
  metric: timing:sc1_sim_tuned_failures
  band:
    max: 0
  band_reason: 'A step that hits the CPU cap is a failure; predicate: none.'
  note: Fallback (shifted previous plan) would be applied and counted.
- id: nmpc_pose.speedup_sc1_sim
  study: nmpc_pose
  where: 'issue target (anchors: about 10 ms reference, 5 ms warm duals)'
  statement: 'Tuned configuration, sc1_sim: median solve time at least 2x faster than the reference configuration.'
  paper: '>= 2x'
  unit: median ratio reference / tuned
  kind: qualitative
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
  kind: qualitative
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
  kind: qualitative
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
  kind: qualitative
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
  kind: qualitative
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
  kind: qualitative
  metric: timing:sc3_sim_tuned_failures
  band:
    max: 0
  band_reason: 'A step that hits the CPU cap is a failure; predicate: none.'
  note: Fallback (shifted previous plan) would be applied and counted.
- id: nmpc_pose.speedup_sc3_sim
  study: nmpc_pose
  where: 'issue target (anchors: about 10 ms reference, 5 ms warm duals)'
  statement: 'Tuned configuration, sc3_sim: median solve time at least 2x faster than the reference configuration.'
  paper: '>= 2x'
  unit: median ratio reference / tuned
  kind: qualitative
  metric: timing:sc3_sim_median_speedup
  band:
    min: 2.0
  band_reason: 'The issue''s target, written before measuring (anchor: 10 ms reference versus about 5 ms with warm duals on
    Scenario 1).'
  note: Same closed loop (same scenario, same steps cap) for both configurations.
- id: nmpc_pose.scale_success
  study: nmpc_pose
  where: 'Sec. 3.3.5 (limitations: scalability)'
  statement: 'The same engine solves random swap problems for m = 2 to 12 robots: every robot reaches its goal without a failed
    step.'
  paper: limited by computation
  unit: fraction of successful cases
  kind: qualitative
  metric: scale:success_fraction
  band:
    min: 1.0
  band_reason: 'Not in the dissertation; predicate fixed before running: every case (each m, each seed) ends with all robots
    within 0.1 m of their goals, no failed solve and no distance violation beyond 1 cm.'
  note: 'Random swaps: starts on a circle, goals antipodal with a random rotation (seeded).'
- id: nmpc_pose.scale_cost_grows
  study: nmpc_pose
  where: 'Sec. 3.3.5 (limitations: scalability)'
  statement: The per-step solve time grows with the number of robots.
  paper: grows with m
  unit: median solve time ratio m = 12 / m = 2
  kind: qualitative
  metric: scale:median_ratio_largest_smallest
  band:
    min: 2.0
  band_reason: 'Pairwise constraints grow as m^2 and the KKT system at least as m; predicate: the median at m = 12 is at least
    twice that at m = 2.'
  note: Tuned configuration.
- id: nmpc_pose.experiments
  study: nmpc_pose
  where: Figs 3.25, 3.27, 3.29, 3.31, 3.33, 3.35, 3.37, 3.39, 3.41
  statement: 'The physical experiments with Turtlebot3 Burger robots (Scenarios 1-3 and m = 1-3): all robots reach their goals
    without collisions or deadlock.'
  paper: reported
  unit: ''
  kind: not-computational
  note: Not run here; the experiment-condition and simulation scenarios are kinematic simulations with the dissertation's
    parameters (exact unicycle plant).
- id: nmpc_pose.gazebo
  study: nmpc_pose
  where: Figs 3.24, 3.26, 3.28
  statement: The Gazebo simulations of Scenarios 1-3 (robot simulator with dynamics and ROS in the loop).
  paper: reported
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
