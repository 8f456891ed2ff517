# Every parameter of the pipeline, by study and scenario. Validated against schema.yaml
# before any rule runs. Each value names where it comes from: an equation, figure, table
# or section of the dissertation, or "chosen" where the dissertation is silent (the
# reading is recorded in paper/errata.yaml). Lengths in metres, angles in degrees
# where the key says _deg, times in seconds.

consensus:                       # Sec. 2.1, planar soft robot, consensus control
  scenarios:
    regulation_slow: &regulation # Figs 2.4, 2.6, 2.7
      kind: regulation
      n_segments: 5              # Sec. 2.1.4: 5-segment robot
      gain: 0.0382               # Sec. 2.1.4 / Fig. 2.4: K = 0.0382 (= lambda2 / 10)
      gamma_m: 1.0e-4            # Sec. 2.1.4: gamma = 0.01 cm in all simulations
      duration_s: 400.0          # chosen: long enough for Eq. 2.33's limit at rate K
      initial_lengths_m: [0.01, 0.01, 0.01, 0.01, 0.01]       # chosen: 1 cm links at rest
      initial_directions_deg: [10.0, 30.0, 50.0, 70.0, 90.0]  # chosen: constant-curvature arc, 90 deg bend
      target_m: [0.04, 0.01]     # chosen: reachable point to the lower right of the tip
      link_length_limits_m: [0.002, 0.03]  # chosen: prismatic limits 0.2-3 cm (not given)
      samples: 4001              # output samples, uniform in time
      snapshot_times_s: [0.0, 5.0, 10.0, 20.0, 40.0, 80.0, 160.0, 400.0]  # grey configurations (Fig. 2.7)
      overshoot_tolerance: 1.0e-6  # chosen (numerical tolerance): a length passing its final value by more than 1e-6 of it overshoots (Sec. 2.1.4 "overshoot", control meaning)
      excursion_threshold: 0.05  # the former reading (excursion outside [initial, final] > 5 %, no stated basis): reported as an alternative only
      large_overshoot_threshold: 0.05  # issue 26 (errata): Sec. 2.1.4 "large overshoots": an overshoot beyond the 5 % settling band of the final length is large
      rate_fit_window: [1.0e-8, 1.0e-4]  # fit the disagreement's log-slope where signal / initial value is in here (as rate_sweep)
      integrator: &tight {rtol: 1.0e-11, atol: 1.0e-14}
    regulation_fast: &regulation_fast  # Figs 2.5, 2.6, 2.8
      <<: *regulation
      gain: 0.764                # Sec. 2.1.4 / Fig. 2.5: K = 0.764 (= 2 lambda2)
      duration_s: 60.0           # chosen: lambda2 = 0.382 sets the slowest rate
      snapshot_times_s: [0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 60.0]  # Fig. 2.8
    regulation_slow_ahead:       # issue 26 (errata): the Fig. 2.4 run with the target ahead of the last link
      <<: *regulation
      target_m: [0.02835640909808855, 0.04379385241571817]  # chosen: tip_0 + 1 cm along link 5 (the start's tip (2.836, 3.379) cm, link 5 at 90 deg)
    regulation_fast_ahead:       # issue 26 (errata): the Fig. 2.5 / 2.8 run with the target ahead of the last link
      <<: *regulation_fast
      target_m: [0.02835640909808855, 0.04379385241571817]  # as regulation_slow_ahead
    asu: &asu                    # Fig. 2.9
      kind: tracking
      n_segments: 15             # Sec. 2.1.4: 15-segment robot
      gain: 0.25                 # Fig. 2.9: K = 0.25
      gamma_m: 1.0e-4            # Sec. 2.1.4: gamma = 0.01 cm
      total_length_m: 0.15       # Sec. 2.1.4: initial length 15 cm
      initial_bend_deg: 90.0     # chosen: initial constant-curvature arc
      spacing_m: 0.002           # chosen: points of P at most 2 mm apart
      letters:                   # chosen: the letter shapes are not given
        origin_m: [0.03, 0.04]   # bottom-left corner of the "A"
        height_m: 0.04
        width_a_m: 0.025
        width_u_m: 0.02
        gap_m: 0.01
        crossbar_fraction: 0.4
      link_length_limits_m: [0.002, 0.03]  # chosen, as for regulation
      samples_per_interval: 24   # tip samples per switching interval (roughly uniform in arc length)
      rmse_time_step_s: 0.2      # sampling of the time-uniform RMSE variant
      snapshot_count: 8          # grey configurations of Fig. 2.9
      max_dwell_factor: 3.0      # a switch later than 3 x Eq. 2.37's dwell time counts as a failure
      integrator: {rtol: 1.0e-10, atol: 1.0e-13}
    asu_gamma_sag:               # issue 26 (errata): Fig. 2.9 with the spacing read from gamma's definition (Eq. 2.7)
      <<: *asu
      spacing_m: 0.0028284271247461905  # sqrt(8 R gamma): chord sag = gamma (the "acceptable tracking error", Eq. 2.7) on the tightest arc, R = height / 4 = 1 cm
    asu_spacing:                 # beyond the dissertation: RMSE versus point spacing
      <<: *asu
      kind: spacing_study
      spacings_m: [0.001, 0.002, 0.005, 0.01]
    overshoot_sweep:             # Sec. 2.1.4: overshoot for K < lambda2 versus K > lambda2, over K / lambda2 and starts
      kind: overshoot_sweep
      n_segments: 5              # Sec. 2.1.4: 5-segment robot
      gain_ratios: [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.05, 1.2, 1.5, 2.0, 3.0, 5.0]  # K / lambda2 (chosen grid; 0.1 and 2.0 are the gains of Figs 2.4 and 2.5)
      initial_lengths_m: [0.01, 0.01, 0.01, 0.01, 0.01]       # start 0: the Fig. 2.4 start (as regulation_slow)
      initial_directions_deg: [10.0, 30.0, 50.0, 70.0, 90.0]
      target_m: [0.04, 0.01]     # start 0's target (as regulation_slow)
      random_starts: 5           # chosen: five seeded starts besides start 0
      seed: 11
      segment_length_m: 0.01     # seeded starts: links of 1 cm ...
      length_variation: 0.3      # ... +- 30 %
      bend_max_deg: 30.0         # bends between links uniform in +- 30 deg
      target_fraction: [0.4, 0.9]  # target distance / initial total length, uniform; direction uniform
      link_length_limits_m: [0.002, 0.03]  # as for regulation (reachability of the seeded targets)
      horizon_decades: 8.0       # each run lasts until min(K, lambda2) has decayed by 8 decades (any later passing is below the 1e-6 tolerance)
      samples: 2000
      overshoot_tolerance: 1.0e-6  # as for regulation
      integrator: {rtol: 1.0e-10, atol: 1.0e-14}  # integration error far below the 1e-6 overshoot tolerance
    rate_sweep:                  # the K-versus-lambda2 runs (Eq. 2.24-2.33)
      kind: rate_sweep
      n_segments: [3, 5, 10, 20]
      gain_ratio_min: 0.05       # K / lambda2 from 0.05 ...
      gain_ratio_max: 20.0       # ... to 20
      gain_ratio_count: 12       # log-spaced; an even count keeps K = lambda2 out of the grid
      segment_length_m: 0.01
      length_variation: 0.3
      bend_per_segment_deg: 12.0
      seed: 7
      target_fraction: 0.6
      target_direction_deg: 20.0
      fit_window: [1.0e-8, 1.0e-4]   # fit the log-slope where signal / initial value is in here
      horizon_decades: 9.5
      samples: 1500
      integrator: {rtol: 1.0e-12, atol: 1.0e-16}

omni:                            # Sec. 3.1, H-infinity vs classical tracking, omnidirectional robot
  common: &omni_common
    robot:
      mass_kg: 1.0               # m: not given (chosen: M = I in the plane, where Eq. 3.12 holds as printed)
      wheel_distance_m: 0.1      # d: not given (chosen, a small three-wheeled robot; sets I = m d^2 / 2)
      wheel_radius_m: 0.03       # r: not given (chosen; only the wheel-level variant uses it)
    gains:
      classical_pose_gain: 0.5   # Lambda = 0.5 I, Sec. 3.1.3
      classical_twist_gain: 0.25 # K = 0.25 I, Sec. 3.1.3
      hinf_eq_3_20:              # K_Hinf as printed, Eq. 3.20
        - [5.01, 0.0, 0.0, 12.33, 0.0, 0.0]
        - [0.0, 5.01, 0.0, 0.0, 12.33, 0.0]
        - [0.0, 0.0, 35.31, 0.0, 0.0, 39.54]
    design:
      backoff_factor: 1.05       # chosen: gamma = 1.05 gamma* (the issue's suggestion), smallest gain
      error_weight: 1.0          # W_e of the weighted formulation (chosen)
      control_weight: 0.1        # W_u of the weighted formulation (chosen)
      margin: 1.0e-7             # strictness margin of the LMIs
      p_floor: 1.0e-7            # P >= p_floor I in the min-gamma problems
      author_p_floor: 0.1        # the author's MATLAB script (Hinf_holonomic_robot_trajTrack.m): Y >= eta I, eta = 0.1,
                                 # a floor the text does not state; min gamma with it has a minimizer (issue 27)
  scenarios:
    circle: &omni_tracking       # Figs 3.3, 3.4
      kind: tracking
      <<: *omni_common
      reference: circle          # Eq. 3.17
      reading:                   # the primary reading (errata): chosen before any run
        mass_kg: 1.0
        feedforward: printed     # u_ff = x_r'' as printed in Eq. 3.9 / 3.14
        initial_state: origin    # at rest at the origin, so the robot "approaches" the trajectory
      error_signal: "true"       # plotted errors of the true state
      window: settled            # "one complete cycle ... after the robot's initial transient behavior" (Sec. 3.1.3):
                                 # whole reference cycles [k T, (k+1) T] (T = 2 pi s, from t = 0); each error norm's
                                 # transient ends at its first cycle whose maximum drops by no more than settle_fraction;
                                 # the window is the first cycle past both (mamp.omni.windows; errata), for every run
      settle_fraction: 0.05      # chosen (the issue's example): a per-cycle drop of 5 % or less is no longer transient;
                                 # fixed before any run was looked at under this criterion
      duration_s: 50.0           # Sec. 3.1.3: 50 s
      dt_s: 0.005
    bowtie:                      # Figs 3.5, 3.6
      <<: *omni_tracking
      reference: bowtie          # Eq. 3.18
    lmi:                         # Eq. 3.16 and its known degeneracy
      kind: lmi
      <<: *omni_common
    readings:                    # known problems 2 and 3: the plausible readings and their spread
      kind: readings
      <<: *omni_common
      masses_kg: [1.0, 2.5]      # chosen: M = I, and a plausible 2.5-kg robot
      feedforwards: [printed, mass]
      initial_states: [origin, reference]
      error_signals: ["true", measured]
      windows: [settled, second_cycle, last_cycle, on_trajectory]
                                 # on_trajectory (issue 26, stated before its runs): the first whole cycle [k T, (k+1) T]
                                 # with k T >= t_on, t_on the time after which the noise- and disturbance-free approach
                                 # exp(A_cl t) E(0) (the run's own gain and mass, E(0) = X(0) - X_r(0)) keeps its pose part
                                 # at or below sqrt(0.15^2 + 0.1^2) = 0.180 m, the pose noise bound of Eq. 3.19
                                 # (mamp.omni.windows; errata); the tracking scenarios report it too (*_on_trajectory keys)
      primary: {mass_kg: 1.0, feedforward: printed, initial_state: origin, error_signal: "true", window: settled}
      settle_fraction: 0.05      # as in the tracking scenarios
      paper_maxima:              # Sec. 3.1.3, the maxima over one cycle (m, m/s)
        circle_classical_pose: 0.62
        circle_classical_twist: 0.27
        circle_hinf_eq_3_20_pose: 0.1
        circle_hinf_eq_3_20_twist: 0.2
        bowtie_classical_pose: 0.3
        bowtie_classical_twist: 0.18
        bowtie_hinf_eq_3_20_pose: 0.1
        bowtie_hinf_eq_3_20_twist: 0.22
      duration_s: 50.0
      dt_s: 0.005
    wheels:                      # Sec. 3.1.4 pipeline (odometry Eq. 3.21, torques Eq. 3.22) in simulation
      <<: *omni_tracking
      kind: wheel_level
      rtol: 1.0e-8
      atol: 1.0e-10
uav:                             # Sec. 3.6, UAVs tracking a ground robot, robust to UAV failure
  scenarios:
    matlab_1: &matlab            # Fig. 3.56: MATLAB scenario 1
      kind: tracking
      law: dissertation          # Eq. 3.116-3.118 (s_i = e_i + Lambda e_i')
      gains:                     # chosen: the dissertation gives no gains, mass or a
        m: 1.0                   # Eq. 3.121-3.122: "without loss of generality, m = 1"
        k1: 1.0                  # K1 = k1 I (Eq. 3.116), chosen (the script's k1 = 1)
        lam: 1.0                 # Lambda = lam I (Eq. 3.117), chosen
        k2: 1.0                  # K2 = k2 I (Eq. 3.116), chosen
        a: 1.0                   # Eq. 3.115, chosen (the script's a = 1)
      duration_s: 60.0           # Sec. 3.6.3: 60 s
      takeoff_s: 8.0             # chosen: "take off simultaneously ... before starting the tracking task"
      altitude_m: 1.0            # chosen: constant flight altitude above the target
      altitude_mode: level       # Sec. 3.6.3: the UAVs "take off simultaneously to fly at a constant altitude above
                                 # the WMR": the exact solution of Eq. 3.119 on its invariant plane (one common altitude;
                                 # every scenario below inherits it). "free" integrates each z in R^3, where the level
                                 # formation of 4+ UAVs is a saddle and rounding tips it over (CPU-dependent; demonstration)
      gravity_mps2: 9.81         # chosen: a failed UAV "drops to the ground"
      initial_positions_m:       # chosen: "arbitrary initial configurations on the ground"
        - [-1.5, -2.0]
        - [2.0, -1.0]
        - [-0.5, 2.5]
      target:                    # chosen: "a trajectory that includes a small circle"
        start: [0.0, 0.0, 0.0]   # x [m], y [m], heading [deg]
        speed_mps: 0.2
        segments:                # [duration_s, omega_deg_s]; the last turn rate holds to the end
          - [12.0, 0.0]          # straight
          - [15.707963267948966, 22.918311805232928]  # one full circle of radius 0.5 m (omega = 0.4 rad/s)
          - [15.0, -6.0]         # a gentle right turn
          - [1.0, 0.0]           # straight to the end
      failures: []
      sample_dt_s: 0.02          # output sampling (H is checked on these samples)
      reconvergence_tolerance_m: 0.02   # chosen: centroid within 2 cm of the target counts as converged
      settle_window_s: 5.0       # the last 5 s are "at convergence"
      integrator: {rtol: 1.0e-11, atol: 1.0e-12}
    matlab_2:                    # Fig. 3.57: MATLAB scenario 2
      <<: *matlab
      initial_positions_m:       # chosen
        - [-1.5, -2.0]
        - [2.0, -1.0]
        - [-0.5, 2.5]
        - [1.5, 1.5]
        - [-2.5, 0.5]
      failures:
        - {uav: 2, time_s: 20.0} # Sec. 3.6.3: one UAV fails at t = 20 s (which one: chosen)
    gazebo_1: &gazebo            # Fig. 3.59: the Gazebo scenario 1, simulated with the same double integrator
      <<: *matlab
      duration_s: 100.0          # Sec. 3.6.3: 100 s
      target:                    # chosen: a longer drive with a small circle
        start: [0.0, 0.0, 90.0]
        speed_mps: 0.1
        segments:
          - [20.0, 0.0]
          - [31.41592653589793, 11.459155902616464]   # one full circle of radius 0.5 m (omega = 0.2 rad/s)
          - [20.0, -4.0]
          - [1.0, 0.0]
      initial_positions_m:       # chosen
        - [1.5, -1.0]
        - [-1.5, -1.5]
        - [0.5, 2.0]
    gazebo_2:                    # Fig. 3.60: the Gazebo scenario 2 (4 UAVs, one fails at 30 s)
      <<: *gazebo
      initial_positions_m:       # chosen
        - [1.5, -1.0]
        - [-1.5, -1.5]
        - [0.5, 2.0]
        - [-2.0, 1.0]
      failures:
        - {uav: 3, time_s: 30.0} # Sec. 3.6.3: one UAV fails at t = 30 s (which one: chosen)
    script_gains_circle:         # the author's script's LAW AND GAINS on the text's model m x'' = u (not the script: author_five_*
                                 # replays it with its unit-mass integration and its 4 cm lag); a documented alternative
      <<: *matlab
      law: script                # u = m a_t - k1 e - k2 e' - k3 grad V
      gains: {m: 0.05, k1: 1.0, k2: 1.0, k3: 0.02, a: 1.0}   # the script's values
      sample_dt_s: 0.05          # the script's dt (here the recording step; the integrator is adaptive)
      target:                    # the script: a circle at v = 0.1 m/s of radius 0.25 m
        start: [0.0, 0.0, 0.0]
        speed_mps: 0.1
        segments:
          - [1.0, 22.918311805232928]  # omega = v / r = 0.4 rad/s, held to the end
      initial_positions_m:       # chosen (the script's UAV count and start are not part of the facts given)
        - [-1.5, -2.0]
        - [2.0, -1.0]
        - [-0.5, 2.5]
    author_five_fail_one: &author_five  # issue 27: the author's myMovingTarget_tracking_tb3_fiveCF_failOne.py, replayed
      kind: author_replay        # without ROS (mamp.uav.author); every value below is the script's
      gains: {m: 0.05, k1: 1.0, k2: 1.0, k3: 0.02, a: 1.0}   # k1, k2, k3; a = 1.0; m = 0.050
      dt_s: 0.05                 # dt = 0.05: the model's Euler step
      t_final_s: 50.0            # t_final = 50.0: model-time and wall-time limit of the tracking loop
      wall_s_per_step: 0.5       # five publications, each followed by rospy.sleep(0.1)
      altitude_m: 1.0            # z_des = H / D = 50 / 50.0
      initial_positions_m:       # x1_0 .. y5_0
        - [0.5, -0.5]
        - [0.0, -0.5]
        - [-0.5, -0.5]
        - [0.5, 0.0]
        - [0.5, 0.5]
      target_start: [0.0, -0.25, 0.0]   # X0 = (x0, y0, th0) added to the Turtlebot3's odometry
      target_speed_mps: 0.1      # v_tb3 = 0.1
      target_turn_radps: 0.4     # w_tb3 = v_tb3 / radius, radius = 0.25
      integration: unit_mass     # x_dot += u dt; x += x_dot dt (the feedforward's m = 0.05 is not the model's mass)
      potential_weight: sqrt_a   # p = numpy.sqrt(a) in (1 - p / d^2)
      pair_drop: first_far_pair  # the if/elif chain: only the first pair farther than sqrt(p) loses its term
      update_params: skipped     # called before it is defined in the script (NameError as published)
    author_five_real_time:       # the same script with one switch: the loop paced at dt, so the target is read in real time
      <<: *author_five
      wall_s_per_step: 0.05
    failure_sweep:               # beyond the dissertation: 1 to N-2 UAVs fail at random times
      <<: *matlab
      kind: failure_sweep
      duration_s: 70.0
      sample_dt_s: 0.05
      integrator: {rtol: 1.0e-9, atol: 1.0e-10}
      n_uavs: [4, 5, 6]          # chosen formation sizes
      seeds: [0, 1, 2]           # one run per seed and failure count
      failure_window_s: [15.0, 50.0]   # chosen: after take-off and initial convergence
      min_failure_gap_s: 8.0     # chosen: failures at least 8 s apart
      start_box_m: 3.0           # ground positions uniform in [-3, 3]^2 m (chosen)
      min_start_distance_m: 0.8  # chosen
    # Simulated counterparts of the Crazyflie experiments (Figs 3.58, 3.61-3.63): the same double integrator
    # and gains as matlab_1, with the experiments' UAV counts, durations and failure time; the experiments
    # themselves are not reproduced (uav.experiment_* are not-computational). A few seconds of CPU each.
    exp_one_uav: &exp            # Figs 3.58 and 3.61: one UAV tracks the target on a circle, 20 s
      <<: *matlab
      duration_s: 20.0           # Fig. 3.61 caption: "Total Duration: 20 Seconds"
      takeoff_s: 4.0             # chosen: a short take-off in a 20-s trial (the UAV is still settling when tracking starts)
      altitude_m: 0.5            # chosen: the text's "near-ground altitude" of the Crazyflies
      sample_dt_s: 0.05          # Sec. 3.6.3: positions "collected at 20 Hz"
      initial_positions_m:       # chosen: a lab-sized start on the ground
        - [-0.6, -0.5]
      target:                    # chosen: "the circular trajectory of the target robot" (Fig. 3.61 text)
        start: [0.0, 0.0, 90.0]
        speed_mps: 0.1           # chosen: a Turtlebot3 Burger's speed (at most 0.22 m/s)
        segments:
          - [1.0, 19.098593171027442]  # a circle of radius 0.3 m (omega = v / r = 1/3 rad/s), held to the end
    exp_1:                       # Fig. 3.62: three UAVs, 30 s
      <<: *exp
      duration_s: 30.0           # Fig. 3.62 caption: "Duration: 30 s"
      initial_positions_m:       # chosen
        - [-0.8, -0.6]
        - [0.8, -0.5]
        - [0.0, 0.9]
      target:                    # chosen: "curved trajectories ... by setting arbitrary linear and angular velocities"
        start: [0.0, 0.0, 90.0]
        speed_mps: 0.1
        segments:
          - [8.0, 0.0]           # straight
          - [12.0, 15.0]         # a left turn of 180 deg
          - [1.0, -5.0]          # a gentle right turn to the end
    exp_2:                       # Fig. 3.63: four UAVs, 40 s, one lands at 15 s
      <<: *exp
      duration_s: 40.0           # Fig. 3.63 caption: "duration: 40 s"
      initial_positions_m:       # chosen
        - [-0.8, -0.6]
        - [0.8, -0.5]
        - [0.0, 0.9]
        - [-0.9, 0.6]
      target:                    # chosen: a straight, one circle of radius 0.4 m, a straight
        start: [0.0, 0.0, 90.0]
        speed_mps: 0.1
        segments:
          - [8.0, 0.0]
          - [25.132741228718345, 14.32394487827058]  # omega = 0.25 rad/s for one full turn
          - [1.0, 0.0]
      failures:
        - {uav: 2, time_s: 15.0} # Sec. 3.6.3 results: "At t = 15 s, one UAV stops tracking and lands" (the set-up
                                 # text says "after 30 s": errata); which UAV: chosen
quaternion:                      # Sec. 3.2, quaternion-based stabilization of a nonholonomic robot
  scenarios:
    portrait_negative: &portrait # Fig. 3.13a: reduced system (3.32)-(3.33), k_w < k_v < 0
      kind: portrait
      k_v: -0.1                  # chosen: Fig. 3.13 gives no gains; those of Fig. 3.14 (cases 1-6)
      k_w: -0.5
      rho0_m: [0.5, 1.0, 1.5, 2.0]   # chosen grid of initial radii
      beta0_over_pi: [-2.9, -2.5, -2.1, -1.9, -1.5, -1.1, -0.9, -0.5, -0.1, 0.1, 0.5, 0.9, 1.1, 1.5, 1.9, 2.1, 2.5, 2.9]  # m = -1, 0, 1 (Fig. 3.13a)
      duration_s: 150.0          # chosen: 60 / |k_beta| and 15 / |k_v|
      samples: 1501
      beta_tolerance_rad: 1.0e-3 # |beta(T) - 2 m pi| that counts as converged
      rho_tolerance_m: 1.0e-3
      integrator: &tight_q {rtol: 1.0e-11, atol: 1.0e-13}
    portrait_positive:           # Fig. 3.13b: 0 < k_v < k_w
      <<: *portrait
      k_v: 0.1                   # chosen: the gains of Fig. 3.14 (cases 7-12)
      k_w: 0.5
      beta0_over_pi: [-1.9, -1.5, -1.1, -0.9, -0.5, -0.1, 0.1, 0.5, 0.9, 1.1, 1.5, 1.9, 2.1, 2.5, 2.9, 3.1, 3.5, 3.9]  # (2m+1) pi for m = -1, 0, 1
    fig_3_14: &position          # Fig. 3.14: 12 initial configurations (chosen: not given)
      kind: position
      cases:                     # 1-6: k_v = -0.1, k_w = -0.5; 7-12: k_v = 0.1, k_w = 0.5 (Fig. 3.14 caption)
        - {label: "1", x_m: 3.0, y_m: 2.0, theta_deg: 120.0, k_v: -0.1, k_w: -0.5}
        - {label: "2", x_m: -3.0, y_m: 3.0, theta_deg: -30.0, k_v: -0.1, k_w: -0.5}
        - {label: "3", x_m: -2.0, y_m: -3.0, theta_deg: 160.0, k_v: -0.1, k_w: -0.5}
        - {label: "4", x_m: 3.0, y_m: 0.0, theta_deg: 0.0, k_v: -0.1, k_w: -0.5}      # beta0 = 0 (Remark 3.2.6)
        - {label: "5", x_m: 1.0, y_m: -3.5, theta_deg: 45.0, k_v: -0.1, k_w: -0.5}
        - {label: "6", x_m: 0.0, y_m: -2.5, theta_deg: 270.0, k_v: -0.1, k_w: -0.5}   # beta0 = 2 pi (Remark 3.2.6)
        - {label: "7", x_m: 2.0, y_m: 2.0, theta_deg: 225.0, k_v: 0.1, k_w: 0.5}      # beta0 = pi (Remark 3.2.6)
        - {label: "8", x_m: -2.5, y_m: 1.5, theta_deg: 90.0, k_v: 0.1, k_w: 0.5}
        - {label: "9", x_m: -3.0, y_m: -1.0, theta_deg: -60.0, k_v: 0.1, k_w: 0.5}
        - {label: "10", x_m: -3.0, y_m: 0.0, theta_deg: 0.0, k_v: 0.1, k_w: 0.5}     # beta0 = -pi (Remark 3.2.6)
        - {label: "11", x_m: 2.5, y_m: -2.5, theta_deg: 30.0, k_v: 0.1, k_w: 0.5}
        - {label: "12", x_m: 0.5, y_m: 3.5, theta_deg: 200.0, k_v: 0.1, k_w: 0.5}
      duration_s: 200.0          # chosen: 19 / |k_v| after beta has settled
      samples: 2001
      rho_tolerance_m: 1.0e-3    # chosen: converged when rho(T) < 1 mm
      divergence_factor: 10.0    # chosen: diverged when rho(T) > 10 rho(0) and rho never decreased
      beta_monotone_tolerance_rad: 1.0e-6  # chosen: beta (from x, y, theta, while rho >= 1 um) may step back at most this (state noise ~1e-7 rad there)
      integrator: *tight_q
    remark_other_sign:           # Remark 3.2.6: cases 4, 6, 7, 10 with the other gain sign
      <<: *position
      cases:
        - {label: "4", x_m: 3.0, y_m: 0.0, theta_deg: 0.0, k_v: 0.1, k_w: 0.5}
        - {label: "6", x_m: 0.0, y_m: -2.5, theta_deg: 270.0, k_v: 0.1, k_w: 0.5}
        - {label: "7", x_m: 2.0, y_m: 2.0, theta_deg: 225.0, k_v: -0.1, k_w: -0.5}
        - {label: "10", x_m: -3.0, y_m: 0.0, theta_deg: 0.0, k_v: -0.1, k_w: -0.5}
      duration_s: 60.0           # chosen: rho grows by exp(|k_v| 60) = 403 on the unstable line
    fig_3_16_sim:                # simulated counterpart of the experiments of Figs 3.16-3.17
      <<: *position
      cases:                     # gains: Fig. 3.16 caption; initial configurations chosen (lab-sized)
        - {label: "a1", x_m: 1.5, y_m: 1.0, theta_deg: 90.0, k_v: -0.5, k_w: -1.5}
        - {label: "a2", x_m: -1.0, y_m: 1.5, theta_deg: -45.0, k_v: -0.5, k_w: -1.5}
        - {label: "b1", x_m: 1.5, y_m: 1.0, theta_deg: 90.0, k_v: 0.5, k_w: 1.5}
        - {label: "b2", x_m: -1.0, y_m: 1.5, theta_deg: -45.0, k_v: 0.5, k_w: 1.5}
      duration_s: 40.0           # chosen: 20 / |k_v|
    fig_3_15_nav: &avoid         # Fig. 3.15a: navigation function on a disk of 4.5 m, 9 obstacles
      kind: avoidance
      field: &field_315
        type: navigation
        obstacles:               # chosen layout (not given): 3 inner (r 0.4 m at 1.5 m), 6 outer (r 0.5 m at 3 m)
          - [1.299, 0.75, 0.4]
          - [-1.299, 0.75, 0.4]
          - [0.0, -1.5, 0.4]
          - [3.0, 0.0, 0.5]
          - [1.5, 2.5981, 0.5]
          - [-1.5, 2.5981, 0.5]
          - [-3.0, 0.0, 0.5]
          - [-1.5, -2.5981, 0.5]
          - [1.5, -2.5981, 0.5]
        boundary_radius_m: 4.5   # Sec. 3.2.2: circular environment of radius 4.5 m
        kappa: 6.0               # chosen: Rimon-Koditschek exponent
        attraction: 1.0          # unused by a navigation function
        repulsion: 0.02          # unused by a navigation function
        influence_m: 0.5         # unused by a navigation function
      reading: polar             # alpha = atan(y / x), as Eq. (3.27) and the proof of Theorem 3.2.7 (errata)
      k_v: -0.5                  # chosen: Fig. 3.15 gives no gains; k_v of Fig. 3.16a
      k_w: -1.0                  # Theorem 3.2.7: k_w = 2 k_v
      require_theorem_gains: true
      starts:                    # chosen: 7 starts at 4 m, polar angles 15 + 360 k / 7 deg, beta0 = 45 deg
        - [3.8637, 1.0353, 60.0]
        - [1.5996, 3.6662, 111.4286]
        - [-1.8691, 3.5365, 162.8571]
        - [-3.9303, 0.7436, 214.2857]
        - [-3.0319, -2.6091, 265.7143]
        - [0.1496, -3.9972, 317.1429]
        - [3.2184, -2.3753, 368.5714]
      random_starts: 0
      random_radius_m: 4.3
      random_margin_m: 0.1
      seed: 3
      duration_s: 2000.0         # chosen: the navigation function's gradient is small (mu ~ 0.1 rho near the goal)
      samples: 4001
      rho_tolerance_m: 1.0e-3    # chosen: converged at 1 mm
      contact_m: 1.0e-3          # chosen: clearance <= 1 mm is a collision (no solver follows the diverging gradient of the attractive-repulsive field to contact)
      integrator: &avoid_int {rtol: 1.0e-10, atol: 1.0e-12}
    fig_3_15_art: &avoid_art     # Fig. 3.15b: attractive-repulsive field, unbounded plane, same obstacles
      <<: *avoid
      field: &field_315_art
        <<: *field_315
        type: attractive_repulsive
        boundary_radius_m: null  # Sec. 3.2.2: unbounded environment
        attraction: 1.0          # chosen: k_a [1/s]
        repulsion: 0.02          # chosen: eta
        influence_m: 0.5         # chosen: d_0 [m]
      duration_s: 200.0
    fig_3_15_nav_gradient:       # the "gradient" reading of Eq. (3.44) (errata): alpha = direction of grad phi
      <<: *avoid
      reading: gradient
    fig_3_15_art_gradient:
      <<: *avoid_art
      reading: gradient
    fig_3_15_nav_ratio3:         # Theorem 3.2.7 violated: k_w = 3 k_v (the ratio of the experiments' gains)
      <<: *avoid
      k_w: -1.5
      require_theorem_gains: false
    fig_3_15_nav_ratio1p2:       # Theorem 3.2.7 violated: k_w = 1.2 k_v
      <<: *avoid
      k_w: -0.6
      require_theorem_gains: false
    sweep_nav_polar: &sweep      # beyond the dissertation: 30 seeded random starts in the free space
      <<: *avoid
      random_starts: 30
    sweep_nav_gradient:
      <<: *sweep
      reading: gradient
    sweep_art_polar: &sweep_art
      <<: *avoid_art
      random_starts: 30
    sweep_art_gradient:
      <<: *sweep_art
      reading: gradient
    fig_3_18_sim_nav: &avoid_318 # simulated counterpart of Figs 3.18a and 3.19: 6 obstacles, 2.5 m boundary
      <<: *avoid
      field: &field_318
        type: navigation
        obstacles:               # chosen layout (not given): 6 obstacles of radius 0.2 m on a 1.2 m ring
          - [1.0392, 0.6, 0.2]
          - [0.0, 1.2, 0.2]
          - [-1.0392, 0.6, 0.2]
          - [-1.0392, -0.6, 0.2]
          - [0.0, -1.2, 0.2]
          - [1.0392, -0.6, 0.2]
        boundary_radius_m: 2.5   # Sec. 3.2.2: virtual circular boundary of radius 2.5 m
        kappa: 4.0               # chosen
        attraction: 1.0          # unused by a navigation function
        repulsion: 0.02          # unused by a navigation function
        influence_m: 0.3         # unused by a navigation function
      starts:                    # chosen: two starts with beta0 = 45 deg
        - [2.0, 0.5, 59.0362]
        - [-1.5, 1.6, 178.1524]
      duration_s: 600.0
    fig_3_18_sim_art:            # simulated counterpart of Figs 3.18b and 3.19
      <<: *avoid_318
      field:
        <<: *field_318
        type: attractive_repulsive
        boundary_radius_m: null  # the attractive-repulsive field needs no boundary
        attraction: 1.0          # chosen
        repulsion: 0.02          # chosen
        influence_m: 0.3         # chosen
      duration_s: 100.0
    author_nav:                  # issue 27: the author's MATLAB ObstacleAvoidance_multiplestartpoints.m, replayed
      kind: author_avoidance     # (mamp.quaternion.author); every value is the script's
      arena_centre_m: [-1.5, 1.5]   # origin_arena
      arena_radius_m: 3.0        # r_arena
      circles:                   # origin1, r1; origin2, r2 (origin2 is in beta but not drawn)
        - [-2.25, 3.0, 0.75]
        - [0.0, 2.0, 0.5]
      ellipses:                  # origin_ellipsoid, r_small, r_big
        - [-2.5, 0.25, 1.25, 0.75]
      k: 4                       # k = 4
      kr: 2.0                    # kr = 2 (positive gains)
      kq: 5.0                    # kq = 5
      dt_s: 0.05                 # dt = 0.05
      duration_s: 300.0          # while t < 300
      starts:                    # X0, Y0, Th0 * pi / 4
        - [-0.5, 3.5, 0.0]
        - [-3.5, 2.5, -0.7853981633974483]
        - [-2.0, -1.0, -0.7853981633974483]
        - [-1.0, 2.0, -1.5707963267948966]
      contact_m: 1.0e-3          # as fig_3_15_nav: clearance <= 1 mm is a collision
      rho_tolerance_m: 1.0e-3    # as fig_3_15_nav: converged within 1 mm
octopus:                         # Sec. 2.2, octopus-inspired arm of Gough-Stewart segments
  scenarios:
    line: &octopus_line          # Fig. 2.12
      kind: tracking
      trajectory: line           # Eq. 2.63
      n_segments: 20             # Sec. 2.2.3: 20 segments
      base_radius_m: 0.25        # Sec. 2.2.3: radius of the base of the robot 0.25 m
      initial_length_m: 5.0      # Sec. 2.2.3: initial length 5 m, vertical initial configuration
      alpha: 0.095               # Sec. 2.2.3: "alpha in Eq. (2.42) ... initially set to 0.095"
      alpha_reading: per_segment # errata (primary by the rule of issue 26): Eq. 2.42 defines alpha per segment,
                                 # Fig. 2.11 shows "identical interconnected segments": r_b,i / r_a,i = 0.095 in
                                 # each of N equal segments; the whole-arm taper is the *_taper scenarios
      gain: 20.0                 # Sec. 2.2.3: K = 20
      n_points: 21               # Sec. 2.2.3: m = 21 target points including start and end
      gamma_m: 0.05              # Sec. 2.2.3: gamma = 0.05 (read in m, errata)
      max_dwell_factor: 3.0      # chosen: a switch later than 3 x Eq. 2.62's T_i is a failure
      samples_per_interval: 16   # chosen: stored samples per switching interval
      snapshot_count: 7          # chosen: configurations drawn in Figs 2.12a-2.15a
      rmse_step_m: 0.005         # chosen: arc-length step of the RMSE samples (gamma / 10)
      rmse_reference: polyline   # errata (issue 26): the RMSE against the polyline of the 21 points of P, which
                                 # Figs 2.12b-2.15c plot ("colored dots"); "curve" (Eq. 2.63-2.67) is the alternative
      redundancy: least_norm     # Eq. 2.54 (weighted_least_norm: the limit-aware alternative, *_taper_wln, errata)
      weight_exponent: 4.0       # p of max(1, (h0 / h)^p), used only by weighted_least_norm (audit of issue 26)
      integrator: {rtol: 1.0e-10, atol: 1.0e-12}
    ellipse:                     # Fig. 2.13
      <<: *octopus_line
      trajectory: ellipse        # Eq. 2.64
    sinusoid:                    # Fig. 2.14
      <<: *octopus_line
      trajectory: sinusoid       # Eq. 2.65
    reach:                       # Fig. 2.15
      <<: *octopus_line
      trajectory: reach          # Eq. 2.66
    fetch:                       # Fig. 2.15
      <<: *octopus_line
      trajectory: fetch          # Eq. 2.67
    line_taper: &octopus_taper   # reading row "taper" (issue 26): the whole-arm taper with Eq. 2.54 (errata)
      <<: *octopus_line
      alpha_reading: arm_taper   # 0.095 = tip / base radius of the arm, alpha = 0.095^(1/N) per segment
    ellipse_taper: {<<: *octopus_taper, trajectory: ellipse}
    sinusoid_taper: {<<: *octopus_taper, trajectory: sinusoid}
    reach_taper: {<<: *octopus_taper, trajectory: reach}
    fetch_taper: {<<: *octopus_taper, trajectory: fetch}
    line_taper_wln: &octopus_taper_wln  # reading row "taper_wln": the taper with the weighted least norm (errata)
      <<: *octopus_taper
      redundancy: weighted_least_norm  # not in the dissertation: weights max(1, (h0 / h)^4) on a segment's rates
    ellipse_taper_wln: {<<: *octopus_taper_wln, trajectory: ellipse}
    sinusoid_taper_wln: {<<: *octopus_taper_wln, trajectory: sinusoid}
    reach_taper_wln: {<<: *octopus_taper_wln, trajectory: reach}
    fetch_taper_wln: {<<: *octopus_taper_wln, trajectory: fetch}
    segment_sweep: &octopus_sweep  # Sec. 2.2.3: "not effective ... lower than 15" segments
      <<: *octopus_line
      kind: sweep
      n_segments_list: [5, 10, 15, 20, 30]  # chosen grid around the paper's 15
      readings:                  # Sec. 2.2.3, the primary reading (errata)
        - {alpha_reading: per_segment, alpha: 0.095}
      trajectories: [line, ellipse, sinusoid, reach, fetch]
      effective_rmse_percent: 0.3  # Sec. 2.2.3: RMSE "less than 0.3 %" of the initial length
      samples_per_interval: 4    # chosen: only the metrics are kept
      integrator: {rtol: 1.0e-8, atol: 1.0e-10}
    segment_sweep_taper:         # reading row "taper": the sweep under the whole-arm taper, Eq. 2.54
      <<: *octopus_sweep
      readings:
        - {alpha_reading: arm_taper, alpha: 0.095}
    segment_sweep_taper_wln:     # reading row "taper_wln": the taper with the weighted least norm (errata)
      <<: *octopus_sweep
      redundancy: weighted_least_norm
      readings:
        - {alpha_reading: arm_taper, alpha: 0.095}
    alpha_readings:              # beyond the dissertation: the spread over readings of alpha = 0.095 (errata)
      <<: *octopus_line
      kind: sweep
      n_segments_list: [20]      # Sec. 2.2.3
      readings:                  # (the first one's largest_ineffective_n is not used by any claim here)
        - {alpha_reading: arm_taper, alpha: 0.095}    # reading row taper: tip / base radius of the whole arm
        - {alpha_reading: per_segment, alpha: 0.095}  # the primary: Eq. 2.42 per segment, identical segments
        - {alpha_reading: arm_taper, alpha: 0.358}    # 0.95^20 (alpha = 0.95 per segment, a one-digit typo)
        - {alpha_reading: arm_taper, alpha: 0.7}      # chosen: a milder taper
        - {alpha_reading: arm_taper, alpha: 1.0}      # no taper
      trajectories: [line, ellipse, sinusoid, reach, fetch]
      effective_rmse_percent: 0.3  # Sec. 2.2.3
      samples_per_interval: 4    # chosen: only the metrics are kept
      integrator: {rtol: 1.0e-8, atol: 1.0e-10}
    timing: &octopus_timing      # Table 2.1
      kind: timing
      n_segments_list: [10, 15, 20, 25, 30, 100, 300, 1000]  # Table 2.1's N, extended to 1000
      repeats: 30                # chosen: timing samples per N
      calls_per_sample: 10       # chosen
      large_n: 300               # chosen: from this N on ...
      large_repeats: 5           # ... 5 samples of one call
      bend_deg: 10.0             # chosen: random bend per segment of the timed configuration
      seed: 3
      gain: 20.0                 # Sec. 2.2.3: K = 20
      base_radius_m: 0.25        # Sec. 2.2.3
      initial_length_m: 5.0      # Sec. 2.2.3
      alpha: 0.095               # Sec. 2.2.3
      alpha_reading: per_segment # errata (primary reading, issue 26)
      redundancy: least_norm     # Eq. 2.54
      weight_exponent: 4.0       # used only by weighted_least_norm
    timing_taper: &octopus_timing_taper  # reading row "taper": the timed states under the whole-arm taper
      <<: *octopus_timing
      alpha_reading: arm_taper
    timing_taper_wln:            # reading row "taper_wln": fast and dense steps with the weighted least norm
      <<: *octopus_timing_taper
      redundancy: weighted_least_norm
nmpc_pose:                       # Sec. 3.3, centralized NMPC pose stabilization of m unicycles
  scenarios:
    m1: &pose                    # m = 1 (videos only): a single-robot pose change (chosen layout)
      kind: pose
      starts: [[0.0, 0.0, 0.0]]  # chosen
      goals: [[1.0, 0.5, 1.5708]]  # chosen: sideways goal, heading turned by 90 deg
      ts_s: 0.1                  # chosen (Table 3.1 gives 0.1 for Scenarios 1-2)
      horizon: 30                # chosen, inside the recommended 25-110 (Sec. 3.3.5)
      q_diag: [1.0, 5.0, 0.1]    # Eq. 3.79
      r_diag: [0.5, 0.05]        # Eq. 3.79
      v_max_mps: 0.22            # Sec. 3.3.3 (Burger specification)
      w_max_radps: 2.84          # Sec. 3.3.3
      xy_bound_m: 10.0           # the author's scripts: x, y in +-10
      d_min_m: 0.3               # the author's simulation script (4 robots)
      max_duration_s: 20.0       # chosen time cap
      stop_state_norm: 0.05      # delta of Algorithm 1 (scripts: 0.05 for 4 robots)
      goal_position_tolerance_m: 0.1   # chosen: "reached" = within 10 cm of the goal position
      plant: exact               # exact unicycle integration (the NMPC predicts with Euler, Eq. 3.57)
      odometry_noise_std: [0.0, 0.0, 0.0]
      seed: 0
      solver: reference          # Algorithm 1 options, primal warm start (Algorithm 3)
      shooting: multiple         # Sec. 3.3.3: multiple shooting (Eq. 3.69)
      prediction: euler          # Eq. 3.57: the Euler model predicts (the plant is exact)
      terminal_weight: 0.0       # Eq. 3.67 has no terminal cost (> 0: P = w Q on X(N), a reading beyond the text)
      soft_distance_weight: 0.0  # hard Eq. 3.68 rows (> 0: exact L1 penalty, the engine's robust step)
      stall_window_s: 0.0        # no stall detector (> 0: re-plan after this long without motion, beyond the text)
      stall_motion_m: 0.05       # chosen: "no motion" = within 5 cm over the window (10 x the experiments' 5-mm odometry noise)
      d_min_margin_m: 0.0        # Eq. 3.68 as written (> 0: the NLP keeps measured positions d_min + margin apart)
    m2:                          # m = 2: two robots swap along lines 0.2 m apart (< d_min) (chosen)
      <<: *pose
      starts: [[-1.0, -0.1, 0.0], [1.0, 0.1, 3.14159]]
      goals: [[1.0, -0.1, 0.0], [-1.0, 0.1, 3.14159]]
      max_duration_s: 25.0
    m3:                          # m = 3: three robots crossing (chosen)
      <<: *pose
      starts: [[-1.0, 0.0, 0.0], [0.2, -1.0, 1.5708], [1.0, -0.8, 2.4669]]
      goals: [[1.0, 0.0, 0.0], [0.2, 1.0, 1.5708], [-1.0, 0.8, 2.4669]]
      max_duration_s: 25.0
    sc1_sim: &sc1                # Scenario 1, simulation (Fig. 3.24, Table 3.1)
      <<: *pose
      starts: [[-1.0, 1.0, -0.785], [1.0, 1.0, -2.356], [-1.0, -1.0, 0.785], [1.0, -1.0, 2.356]]  # opposite vertices, facing the centre
      goals: [[1.0, -1.0, -0.785], [-1.0, -1.0, -2.356], [1.0, 1.0, 0.785], [-1.0, 1.0, 2.356]]  # Fig. 3.24
      ts_s: 0.1                  # Table 3.1 (and the script)
      horizon: 50                # Table 3.1 (and the script)
      d_min_m: 0.3               # the author's simulation script
      max_duration_s: 30.0       # chosen time cap (the stop test is never met, see claims)
      stop_state_norm: 0.05      # the script
    sc2_sim: &sc2                # Scenario 2, simulation (Fig. 3.26, Table 3.1)
      <<: *pose
      starts: [[-1.0, 0.5, 0.0], [0.0, -0.5, -1.5708], [0.5, 0.0, 3.14159], [1.0, 0.5, 0.785], [-0.5, 0.0, -0.785]]  # chosen V (apex at (0, -0.5)); headings = goal headings
      goals: [[1.0, 0.5, 0.0], [0.0, 0.75, -1.57], [-0.5, -0.5, 3.14], [-0.5, -0.75, 0.785], [0.75, -0.75, -0.785]]  # Fig. 3.26
      ts_s: 0.1                  # Table 3.1
      horizon: 35                # Table 3.1
      d_min_m: 0.2               # chosen: goals 3 and 4 are 0.25 m apart, so the script's 0.3 is infeasible
      max_duration_s: 30.0
      stop_state_norm: 0.1       # the scripts (5 and 6 robots)
    sc3_sim: &sc3                # Scenario 3, simulation (Fig. 3.28, Table 3.1)
      <<: *pose
      starts: [[0.866, 0.5, -2.618], [0.0, 1.0, -1.57], [-0.866, 0.5, -0.523], [-0.866, -0.5, 0.523], [0.0, -1.0, 1.57], [0.866, -0.5, 2.618]]  # opposite vertices, facing the centre
      goals: [[-0.866, -0.5, -2.618], [0.0, -1.0, -1.57], [0.866, -0.5, -0.523], [0.866, 0.5, 0.523], [0.0, 1.0, 1.57], [-0.866, 0.5, 2.618]]  # Fig. 3.28
      ts_s: 0.35                 # Table 3.1 (the hexagon script: 0.3)
      horizon: 35                # Table 3.1
      d_min_m: 0.3               # the simulation script's value (chosen for 6 robots)
      max_duration_s: 35.0
      stop_state_norm: 0.1       # the scripts
    sc3_sim_exact_prediction:    # beyond the dissertation: sc3_sim with the plant's exact step as the prediction model
      <<: *sc3
      prediction: exact          # alternative to Eq. 3.57 (errata), to test the Euler-mismatch explanation
    sc1_ts005:                   # Sec. 3.3.5 (tuning Ts): Scenario 1 (simulation) with Ts halved, N_P = 50 as Table 3.1
      <<: *sc1
      ts_s: 0.05                 # chosen: half of Table 3.1's 0.1 s
    sc1_ts02:                    # Sec. 3.3.5 (tuning Ts): Ts doubled, N_P = 50
      <<: *sc1
      ts_s: 0.2                  # chosen: twice Table 3.1's 0.1 s
    sc1_ts005_np100:             # the Ts sweep at sc1_sim's look-ahead N_P Ts = 5 s (an alternative reading, errata)
      <<: *sc1
      ts_s: 0.05                 # chosen
      horizon: 100               # chosen: N_P Ts = 5 s
    sc1_ts02_np25:
      <<: *sc1
      ts_s: 0.2                  # chosen
      horizon: 25                # chosen: N_P Ts = 5 s
    sc1_np25:                    # Sec. 3.3.5 (tuning N_P): the lower end of the recommended 25-110, Ts = 0.1 s
      <<: *sc1
      horizon: 25                # Sec. 3.3.5: "set N_P between 25 and 110 time steps"
    sc1_np110:                   # Sec. 3.3.5 (tuning N_P): the upper end of the recommended 25-110
      <<: *sc1
      horizon: 110               # Sec. 3.3.5
    sc1_exp:                     # Scenario 1, experiment conditions (Fig. 3.25, Table 3.1), simulated
      <<: *sc1
      starts: [[-0.71, 0.71, -0.785], [0.71, 0.71, -2.356], [-0.71, -0.71, 0.785], [0.71, -0.71, 2.356]]
      goals: [[0.71, -0.71, -0.785], [-0.71, -0.71, -2.356], [0.71, 0.71, 0.785], [-0.71, 0.71, 2.356]]  # Fig. 3.25 read as the simulation's layout (errata)
      horizon: 45                # Table 3.1 (and the hardware script)
      d_min_m: 0.4               # the hardware script
      odometry_noise_std: [0.005, 0.005, 0.01]  # chosen: odometry noise of the hardware runs
    sc2_exp:                     # Scenario 2, experiment conditions (Fig. 3.27, Table 3.1), simulated
      <<: *sc2
      starts: [[-0.2, 0.8, 0.0], [-0.5, 0.4, 0.0], [-0.8, 0.0, 0.0], [-0.5, -0.4, 0.0], [-0.2, -0.8, 0.0]]  # chosen V, mirrored: paths cross
      goals: [[0.56, -0.71, 0.0], [0.84, -0.36, 0.0], [1.18, 0.0, 0.0], [0.84, 0.36, 0.0], [0.56, 0.71, 0.0]]  # Fig. 3.27
      horizon: 40                # Table 3.1
      d_min_m: 0.4               # the hardware script
      odometry_noise_std: [0.005, 0.005, 0.01]
    sc3_exp:                     # Scenario 3, experiment conditions (Fig. 3.29, Table 3.1), simulated
      <<: *sc3
      starts: [[0.7, 0.4, -2.618], [0.0, 0.8, -1.57], [-0.7, 0.4, -0.523], [-0.7, -0.4, 0.523], [0.0, -0.8, 1.57], [0.7, -0.4, 2.618]]
      goals: [[-0.7, -0.4, -2.618], [0.0, -0.8, -1.57], [0.7, -0.4, -0.523], [0.7, 0.4, 0.523], [0.0, 0.8, 1.57], [-0.7, 0.4, 2.618]]  # Fig. 3.29
      ts_s: 0.3                  # Table 3.1
      horizon: 35                # Table 3.1
      v_max_mps: 0.15            # Sec. 3.3.4 (experiment, Scenario 3)
      w_max_radps: 1.5           # Sec. 3.3.4
      d_min_m: 0.4               # the hardware script
      max_duration_s: 40.0
      odometry_noise_std: [0.005, 0.005, 0.01]
    # Readings that repair what the engine caused (issue: the literal rows above stay as they are).
    # Terminal cost P = w Q on X(N) (Eq. 3.67 has none): w = 50 chosen on m1 alone (w = 10 left m1 0.16 m
    # short, w = 50 0.074 m), then used unchanged on the others.
    m1_terminal:
      <<: *pose
      terminal_weight: 50.0
    m3_terminal:
      <<: *pose
      starts: [[-1.0, 0.0, 0.0], [0.2, -1.0, 1.5708], [1.0, -0.8, 2.4669]]
      goals: [[1.0, 0.0, 0.0], [0.2, 1.0, 1.5708], [-1.0, 0.8, 2.4669]]
      max_duration_s: 25.0
      terminal_weight: 50.0
    sc1_sim_terminal:
      <<: *sc1
      terminal_weight: 50.0
    sc1_np25_terminal:
      <<: *sc1
      horizon: 25
      terminal_weight: 50.0
    sc2_sim_terminal:
      <<: *sc2
      terminal_weight: 50.0
    # Robust step: the distance rows softened by an exact L1 penalty of weight 1e5, 70 x the largest
    # distance-row multiplier measured along sc1_sim's reference run (1.4e3; sc2_sim: 147).
    sc3_sim_soft:
      <<: *sc3
      soft_distance_weight: 100000.0
    # Stall detector (2 s without motion -> re-plan from straight and detour guesses) in the experiment
    # conditions whose swaps stall in head-on pairs at d_min = 0.4 m.
    sc1_exp_stall:
      <<: *sc1
      starts: [[-0.71, 0.71, -0.785], [0.71, 0.71, -2.356], [-0.71, -0.71, 0.785], [0.71, -0.71, 2.356]]
      goals: [[0.71, -0.71, -0.785], [-0.71, -0.71, -2.356], [0.71, 0.71, 0.785], [-0.71, 0.71, 2.356]]
      horizon: 45
      d_min_m: 0.4
      odometry_noise_std: [0.005, 0.005, 0.01]
      stall_window_s: 2.0        # chosen: 20 samples at Ts = 0.1 s
    sc3_exp_stall:
      <<: *sc3
      starts: [[0.7, 0.4, -2.618], [0.0, 0.8, -1.57], [-0.7, 0.4, -0.523], [-0.7, -0.4, 0.523], [0.0, -0.8, 1.57], [0.7, -0.4, 2.618]]
      goals: [[-0.7, -0.4, -2.618], [0.0, -0.8, -1.57], [0.7, -0.4, -0.523], [0.7, 0.4, 0.523], [0.0, 0.8, 1.57], [-0.7, 0.4, 2.618]]
      ts_s: 0.3
      horizon: 35
      v_max_mps: 0.15
      w_max_radps: 1.5
      d_min_m: 0.4
      max_duration_s: 40.0
      odometry_noise_std: [0.005, 0.005, 0.01]
      stall_window_s: 3.0        # chosen: 10 samples at Ts = 0.3 s
    # Constraint tightening against the odometry noise of the experiment conditions: the NLP keeps the measured
    # positions d_min + 3 sqrt(2) sigma apart (sigma = 5 mm per coordinate: 2.1 cm for a pair); Scenario 3's
    # Ts = 0.3 s adds the Euler-plant gap, so its repair also predicts with the exact step.
    sc1_exp_margin:
      <<: *sc1
      starts: [[-0.71, 0.71, -0.785], [0.71, 0.71, -2.356], [-0.71, -0.71, 0.785], [0.71, -0.71, 2.356]]
      goals: [[0.71, -0.71, -0.785], [-0.71, -0.71, -2.356], [0.71, 0.71, 0.785], [-0.71, 0.71, 2.356]]
      horizon: 45
      d_min_m: 0.4
      odometry_noise_std: [0.005, 0.005, 0.01]
      d_min_margin_m: 0.021
    sc2_exp_margin:
      <<: *sc2
      starts: [[-0.2, 0.8, 0.0], [-0.5, 0.4, 0.0], [-0.8, 0.0, 0.0], [-0.5, -0.4, 0.0], [-0.2, -0.8, 0.0]]
      goals: [[0.56, -0.71, 0.0], [0.84, -0.36, 0.0], [1.18, 0.0, 0.0], [0.84, 0.36, 0.0], [0.56, 0.71, 0.0]]
      horizon: 40
      d_min_m: 0.4
      odometry_noise_std: [0.005, 0.005, 0.01]
      d_min_margin_m: 0.021
    sc3_exp_margin:
      <<: *sc3
      starts: [[0.7, 0.4, -2.618], [0.0, 0.8, -1.57], [-0.7, 0.4, -0.523], [-0.7, -0.4, 0.523], [0.0, -0.8, 1.57], [0.7, -0.4, 2.618]]
      goals: [[-0.7, -0.4, -2.618], [0.0, -0.8, -1.57], [0.7, -0.4, -0.523], [0.7, 0.4, 0.523], [0.0, 0.8, 1.57], [-0.7, 0.4, 2.618]]
      ts_s: 0.3
      horizon: 35
      v_max_mps: 0.15
      w_max_radps: 1.5
      d_min_m: 0.4
      max_duration_s: 40.0
      odometry_noise_std: [0.005, 0.005, 0.01]
      d_min_margin_m: 0.021
      prediction: exact
    deadlock1: &dl1              # Fig. 3.42 type 1: two robots head-on (chosen layout, 2-cm offset)
      <<: *pose
      starts: [[-1.0, 0.02, 0.0], [1.0, -0.02, 3.14159]]
      goals: [[1.0, 0.02, 0.0], [-1.0, -0.02, 3.14159]]
      max_duration_s: 25.0
    deadlock1_short:             # the same with a too short horizon
      <<: *dl1
      horizon: 3                 # chosen: far below the recommended 25
    deadlock2: &dl2              # Fig. 3.42 type 2: three robots converge symmetrically on the centre
      <<: *pose
      starts: [[0.0, 1.0, -1.5708], [-0.866, -0.5, 0.5236], [0.886, -0.5, 2.618]]   # 2-cm offset on robot 3
      goals: [[0.0, -1.0, -1.5708], [0.866, 0.5, 0.5236], [-0.886, 0.5, 2.618]]
      max_duration_s: 25.0
    deadlock2_short:
      <<: *dl2
      horizon: 3
    deadlock3: &dl3              # Fig. 3.42 type 3: robot 1's goal lies behind robot 2, parked at its goal
      <<: *pose
      starts: [[-1.0, 0.02, 0.0], [0.0, 0.0, 1.5708]]
      goals: [[1.0, 0.02, 0.0], [0.0, 0.0, 1.5708]]
      max_duration_s: 25.0
    deadlock3_short:
      <<: *dl3
      horizon: 3
    deadlock3_short_no_offset:   # the repair reading of deadlock3_short_horizon_fails (issue 27): the type-3 layout
      <<: *dl3                   # without our 2-cm offset, robot 1's path straight through the parked robot 2
      starts: [[-1.0, 0.0, 0.0], [0.0, 0.0, 1.5708]]
      goals: [[1.0, 0.0, 0.0], [0.0, 0.0, 1.5708]]
      horizon: 3                 # as deadlock3_short
    shooting:                    # multiple versus single shooting on the first closed-loop steps
      kind: shooting
      steps: 8                   # chosen: single shooting is slow; 8 steps keep the pipeline short
      cases:
        m2:
          <<: *pose
          starts: [[-1.0, -0.1, 0.0], [1.0, 0.1, 3.14159]]
          goals: [[1.0, -0.1, 0.0], [-1.0, 0.1, 3.14159]]
        sc1_sim:
          <<: *sc1
    timing:                      # reference versus tuned configuration (tables/nmpc_timing.csv)
      kind: timing
      repeats: 3                 # chosen: reference and tuned alternate 3 times; per-step median (shared machine)
      cpu_fraction: 0.5          # tuned: max_cpu_time = Ts / 2 (the real-time target)
      mu_init: 1.0e-4            # tuned: IPOPT mu_init (chosen; IPOPT default 0.1), then mu_strategy adaptive
      configurations: [reference, tuned, rti, sqp2]   # reference first (the baseline); rti/sqp2: Gauss-Newton SQP with HPIPM, 1 or 2 QPs per sample
      cases:
        sc1_sim:
          <<: *sc1
        sc2_sim:
          <<: *sc2
        sc3_sim:
          <<: *sc3
    scale:                       # beyond the dissertation (issue targets): swaps on a circle and random swaps, m = 2 ... 16
      kind: scale
      base:
        <<: *pose
        ts_s: 0.2                # chosen: coarser steps keep the large cases affordable
        horizon: 25              # chosen: a 5-s horizon
        solver: tuned
        max_duration_s: 30.0     # replaced by the sweep's cap below
      layouts: [random, circle]  # the issue: random swaps (jittered circle) and swaps on a circle (evenly spaced)
      robot_counts: [2, 4, 6, 8, 12, 16]   # the issue's counts; m = 16 is reported only (targets at m <= 12)
      seeds: [1, 2, 3]           # the issue: at least 3 seeds per m (the budget below reduces the default)
      radius_m: 1.5              # chosen: starts on a circle of radius 1.5 m
      max_duration_s: 24.0       # chosen: 3 m at 0.22 m/s takes 14 s
      cpu_fraction: 1.0          # chosen: tuned CPU cap = Ts (a step must at least finish within its sample)
      configurations: [tuned, rti, sqp2, rti_exact_p50, sqp2_exact_p50]   # tuned first (the literal scale_success rows)
      readings:                  # configurations beyond the solver names: a solver with the base run's model changed
        rti_exact_p50:           # repair reading of scale_rti_success: exact prediction (no Euler-plant gap) and the
          solver: rti            # terminal cost P = 50 Q of the repair scenarios (chosen 50 on m1: no goal offsets)
          prediction: exact
          terminal_weight: 50.0
        sqp2_exact_p50:          # the same with two SQP steps per sample: added after the first run showed the one-step
          solver: sqp2           # RTI's first-order feasibility (plant 1.4 cm inside d_min on circle m = 4) and slow
          prediction: exact      # convergence (circle m = 6, seed 3); bands written before its first run
          terminal_weight: 50.0
      # The pipeline's default (CPU budget): every layout and seed up to all_seeds_up_to_m, the first seed only
      # above, nothing above up_to_m. Measured per case (one core, machine load 3-5, so inflated): rti, sqp2 and
      # rti_exact_p50 take 1-6 s at m <= 8 and 15-80 s at m = 12 (IPOPT rescue steps of 4-8 s each for rti); tuned
      # 2-10 s at m <= 8 and about 30 s at m = 12 (every step at the CPU cap Ts); m = 16: a 27-s cold first solve,
      # then 0.2-0.5 s per step, about 65 s a case. The default runs 126 cases: 435-476 s wall measured at a load
      # average of 1-4 on 2 cores (docs/nmpc-engine.md), twice the 4-min aim, most of it in the m = 12 cases;
      # full_sweep: true runs the issue's whole grid (2 x 6 x 3 x 5 = 180 cases, over an hour of CPU).
      budget:
        tuned: {all_seeds_up_to_m: 6, up_to_m: 12}
        rti: {all_seeds_up_to_m: 8, up_to_m: 12}
        sqp2: {all_seeds_up_to_m: 8, up_to_m: 12}
        rti_exact_p50: {all_seeds_up_to_m: 8, up_to_m: 12}
        sqp2_exact_p50: {all_seeds_up_to_m: 8, up_to_m: 12}
      full_sweep: false          # true: every (layout, m, seed, configuration) of the lists above
      target_max_robots: 12      # the issue: the targets hold at every m <= 12; larger m are reported only
    # ---- distributed NMPC (beyond the dissertation; mamp.nmpc.distributed, docs/distributed-nmpc.md) ----
    distributed_random: &distributed   # the scale study's random swaps, each robot solving its own NLP
      kind: distributed
      base:
        <<: *pose
        ts_s: 0.2                # as the scale study (the centralized reference of the comparison)
        horizon: 25              # as the scale study: a 5-s horizon
        solver: tuned            # unused (robot_solver below)
        prediction: exact        # chosen: the safety argument needs the prediction model to be the plant
        max_duration_s: 30.0     # replaced by the sweep's cap below
      layout: random             # the scale study's generator: jittered circle, antipodal goals
      robot_counts: [2, 6, 12]   # chosen: the default sweep (CPU budget: about 0.5 CPU-min per layout, measured)
      full_sweep: false          # true: the longer campaign below (about 15 CPU-min per layout)
      full_robot_counts: [2, 4, 6, 8, 12, 16, 24]   # the issue's sweep
      reported_robot_counts: [16, 24]   # the default also runs these with seed 1 only (reported, not judged); measured: the whole default 56-61 s wall per layout at a load of 1-2
      seeds: [1, 2, 3]           # the issue: at least 3 seeds per m
      radius_m: 1.5              # as the scale study
      max_duration_s: 30.0       # chosen: 3 m at 0.22 m/s takes 14 s; room for detours
      coordination: jacobi       # chosen by measurement (docs/distributed-nmpc.md): one parallel round, latency = slowest robot
      rounds: 1                  # chosen: more rounds oscillate in head-on pairs (tests) and multiply the latency
      max_neighbours: 8          # chosen: slots per robot NLP (the commit test checks every robot anyway)
      robot_solver: fatrop       # chosen by measurement (docs/distributed-nmpc.md): the engine's FATROP, 3x faster than tuned IPOPT per robot
      robot_max_iter: 50         # chosen: FATROP has no CPU cap; 50 iterations bound a solve (a capped solve falls back, safely)
      cpu_fraction: 0.25         # robot_solver tuned only: each solve capped at Ts/4 CPU
      stall_window_s: 2.0        # chosen: a robot that gained < 1 cm towards its goal over 2 s ...
      stall_hold_s: 2.0          # ... aims to its right for 2 s ...
      detour_m: 0.5              # ... at a waypoint 0.5 m to its right (StallDetour)
      target_max_robots: 12      # the issue: the targets hold at every m <= 12
    distributed_circle:          # circle swaps: evenly spaced starts (a seeded rotation), antipodal goals
      <<: *distributed
      layout: circle
    # ---- the author's Sec. 3.3 scripts replayed (issue 27; mamp.nmpc_pose.author, errata nmpc_pose-author-*) ----
    # GitHub asalimil/Nonlinear-MPC-for-collision-free-and-deadlock-free-navigation-of-multiple-nonholonomic-
    # mobile-robots, AllScripts/. Every number is the script's; the ROS I/O is the exact plant over the script's T.
    # The four switches are the scripts' defects, default = what the script does (the line quoted):
    author_fourth: &author4      # fourth_scenario.py: 4 robots, the square swap (= sc1_sim's problem)
      <<: *sc1                   # x0, xs, T = 0.1, N = 50, dmin = 0.3, Q, R, bounds +-10, 0.22, 2.84: all the script's
      kind: author
      script: AllScripts/fourth_scenario.py
      stop_state_norm: 0.05      # the script: while LA.norm(x0 - xs) > 5e-2
      max_duration_s: 30.0       # chosen cap (the script loops until rospy shuts down), as sc1_sim
      distance_stages: current   # script: d_ij from st = X[:, k], k = 0..N-1 (X(0) fixed, X(N) free); next: Eq. 3.69
      heading: arcsin            # script: th = 2*np.arcsin(qz), compared unwrapped (x0 - xs); continuous: the plant's
      on_failure: iterate        # script: u = sol['x'] applied whatever IPOPT's status; fallback: the engine's
      guess: script              # script: X0 = [X0[1:], X0[N-1:N]] (X(0) guess = X(1)); measured: Algorithm 3 (ours)
      compare_reference: true    # also run our reference configuration (kind pose) on the same problem
    author_fifth:                # fifth_scenario.py: 5 robots from x = -1.5..-0.5 to the mirrored places
      <<: *author4
      script: AllScripts/fifth_scenario.py
      starts: [[-0.5, 1.0, 0.0], [-1.0, 0.5, 0.0], [-1.5, 0.0, 0.0], [-1.0, -0.5, 0.0], [-0.5, -1.0, 0.0]]   # the script's x0
      goals: [[0.5, -1.0, 0.0], [1.0, -0.5, 0.0], [1.5, 0.0, 0.0], [1.0, 0.5, 0.0], [0.5, 1.0, 0.0]]        # the script's xs (not Fig. 3.26's)
      ts_s: 0.1                  # the script's T
      horizon: 35                # the script's N
      d_min_m: 0.3               # the script's dmin
      stop_state_norm: 0.1       # the script: while LA.norm(x0 - xs) > 1e-1
      max_duration_s: 30.0       # chosen cap
    author_sixth:                # sixth_scenario.py: the hexagon swap (sc3_sim's layout), T = 0.3 (Table 3.1: 0.35)
      <<: *author4
      script: AllScripts/sixth_scenario.py
      starts: [[0.866, 0.5, -2.618], [0.0, 1.0, -1.57], [-0.866, 0.5, -0.523], [-0.866, -0.5, 0.523], [0.0, -1.0, 1.57], [0.866, -0.5, 2.618]]   # the script's x0
      goals: [[-0.866, -0.5, -2.618], [0.0, -1.0, -1.57], [0.866, -0.5, -0.523], [0.866, 0.5, 0.523], [0.0, 1.0, 1.57], [-0.866, 0.5, 2.618]]   # the script's xs
      ts_s: 0.3                  # the script's T (Table 3.1: 0.35 s)
      horizon: 35                # the script's N
      d_min_m: 0.3               # the script's dmin
      stop_state_norm: 0.1       # the script: while LA.norm(x0 - xs) > 1e-1
      max_duration_s: 35.0       # chosen cap, as sc3_sim
    # the author's logic on the problems of two undecided claims (the claims' own settings, the script's switches)
    author_fourth_np25:          # fourth_scenario.py with N = 25: sc1_np25's problem (Sec. 3.3.5's lower end)
      <<: *author4
      horizon: 25                # sc1_np25 (the script: 50)
      compare_reference: false   # our run of this problem is sc1_np25
    author_fifth_sc2:            # fifth_scenario.py's logic on sc2_sim's problem (Fig. 3.26 goals, our V start)
      <<: *author4
      script: AllScripts/fifth_scenario.py
      starts: [[-1.0, 0.5, 0.0], [0.0, -0.5, -1.5708], [0.5, 0.0, 3.14159], [1.0, 0.5, 0.785], [-0.5, 0.0, -0.785]]   # sc2_sim (chosen V)
      goals: [[1.0, 0.5, 0.0], [0.0, 0.75, -1.57], [-0.5, -0.5, 3.14], [-0.5, -0.75, 0.785], [0.75, -0.75, -0.785]]   # Fig. 3.26, as sc2_sim
      ts_s: 0.1                  # as sc2_sim (the script's T)
      horizon: 35                # as sc2_sim (the script's N)
      d_min_m: 0.2               # as sc2_sim (chosen: goals 3 and 4 are 0.25 m apart)
      stop_state_norm: 0.1       # the script
      max_duration_s: 30.0       # as sc2_sim
      compare_reference: false   # our run of this problem is sc2_sim

nmpc_cbf:                        # Sec. 3.4, centralized NMPC with control barrier conditions, trajectory tracking
  scenarios:
    # Naming: <layout>_<obs|free>_<constraint>: cbc01 / cbc02 = continuous CBCs (Eq. 3.84, 3.86, 3.88) at
    # beta = 0.1 / 0.2, dcbc01 = the discrete form h(k+1) - h(k) + beta h(k) >= 0 at beta = 0.1 (alternative),
    # dist = the plain distance constraints of Sec. 3.3 (Eq. 3.68, and the same for obstacles) instead of CBCs.
    # Desired trajectories: the wheel axle's path (a lane along heading_rad at speed_mps, lane changes
    # [t_start_s, duration_s, shift_m] as quintic smoothsteps), heading along its tangent, v_d and w_d its speed
    # and turn rate; the controlled point is a ahead (Eq. 3.94 then holds exactly, mamp.nmpc_cbf.trajectories).
    # Run length (issue 27): 40 s of simulated time per run, the desired trajectories 4 m long and moving to the
    # end of the run (no hold, see hold_s), so every robot has 25 s after the last conflict to settle back (the
    # 18-s runs of sessions 5-11 left 3 s, a CPU-budget choice). Without obstacles only beta = 0.1 is run (the
    # other variants with obstacles); both CBC forms on every layout, with and without obstacles (<layout>_dcbc01);
    # the a sweep at a = 0.02, 0.05, 0.15 m (0.1 m on demand).
    cross_obs_cbc01: &cross
      kind: track
      layout: intersection_cross # Fig. 3.45: robot 1's path crosses the three parallel paths of robots 2-4
      paths:                     # chosen: lanes 0.4 m apart (> 2 r = 0.32 m); robot 1 reaches lane y = -0.4, 0, 0.4 at t = 3, 7, 11 s, when that lane's robot does (a collision if followed)
        - {origin: [0.0, -0.7], heading_rad: 1.5707963267948966, speed_mps: 0.1, changes: []}
        - {origin: [-0.3, -0.4], heading_rad: 0.0, speed_mps: 0.1, changes: []}
        - {origin: [-0.7, 0.0], heading_rad: 0.0, speed_mps: 0.1, changes: []}
        - {origin: [-1.1, 0.4], heading_rad: 0.0, speed_mps: 0.1, changes: []}
      start_lateral_m: [0.0, 0.0, 0.0, 0.0]   # Fig. 3.45: the robots start on their desired trajectories
      path_duration_s: 40.0      # chosen: 4 m of motion, to the end of the run; the last designed conflict ends by t = 15 s (issue 27: 18 s, a CPU-budget choice, left 3 s to settle)
      hold_s: 0.0                # chosen: no hold at the end (a robot past a held end pose cannot reverse, v >= 0)
      obstacles: [[0.6, -0.3, 0.15], [0.3, 0.07, 0.15], [-0.35, 0.3, 0.15]]  # Fig. 3.45: the paths of robots 2-4 cut an obstacle, 0.07-0.1 m off its centre (chosen)
      robot_radius_m: 0.16       # chosen: the Burger's enclosing circle (0.105 m, Sec. 3.3.3) about the point a = 0.05 m ahead of the axle, rounded up
      offset_a_m: 0.05           # chosen (Eq. 3.94: "a small positive constant"); swept in change_obs_cbc01_a*
      ts_s: 0.05                 # Sec. 3.4.3
      horizon: 30                # Sec. 3.4.3
      q_diag: [2.0, 2.0, 0.5]    # Sec. 3.4.3
      r_diag: [0.5, 0.05]        # Sec. 3.4.3
      v_min_mps: 0.0             # Sec. 3.4.3 (no reversing)
      v_max_mps: 0.2             # Sec. 3.4.3
      w_max_radps: 1.5           # Sec. 3.4.3
      xy_bound_m: 4.5            # chosen: a 9 m x 9 m arena (x_min, x_max of Eq. 3.93) that holds the 4-m paths
      constraint: cbc            # Eq. 3.93: inter-robot (3.86) and robot-obstacle (3.88) CBCs
      form: continuous           # Eq. 3.84 as written (the Lie derivative at each predicted step)
      beta: 0.1                  # Sec. 3.4.3: beta in [0.1, 0.2], lower end
      plant: exact               # exact modified unicycle (zero-order hold); the NMPC predicts with Euler
      prediction: euler          # Eq. 3.93 (x(k+1) = x(k) + g u Ts)
      solver: tuned              # warm primal and dual start, CPU cap (mamp.nmpc.tuned_config)
      cpu_fraction: 20.0         # chosen: IPOPT's CPU cap = 20 Ts = 1 s, a safety net only: with a cap near Ts a timed-out step falls back and the trajectory depends on the machine; the solve times are measured and compared with Ts in the timing table
      substeps: 10               # chosen: the plant re-integrated at Ts / 10 for the between-sample metrics
      tracking_tolerance_m: 0.05 # chosen: "back on the trajectory" = within 5 cm (a third of the robot radius)
      settle_window_s: 1.0       # chosen: ... over the last second of the run
      end_tolerance_m: 0.1       # chosen: "reached the end of its path" = within 0.1 m (Sec. 3.3's goal tolerance)
    cross_obs_cbc02:
      <<: *cross
      beta: 0.2                  # Sec. 3.4.3: upper end of [0.1, 0.2]
    cross_obs_dist:
      <<: *cross
      constraint: distance       # Sec. 3.3's distance constraints instead of CBCs
    cross_obs_dcbc01:
      <<: *cross
      form: discrete             # the discrete form (beta per sample), the alternative reading, on every layout (issue 27)
    # on demand (CPU budget): a = 0.1 m:
    #   mamp run nmpc_cbf change_obs_cbc01 --set offset_a_m=0.1 --outdir /tmp/cbf
    cross_free_cbc01:
      <<: *cross
      obstacles: []              # Sec. 3.4.3: the same scenario without obstacles
    cross_free_dcbc01:
      <<: *cross
      obstacles: []
      form: discrete
    cross_free_cbc01_settled:    # a repair of the run length (issue 27): run until a displaced robot has settled by the loop's own time constant
      <<: *cross
      obstacles: []
      path_duration_s: 100.0     # chosen before the run: the last designed conflict ends by 15 s, then 5 tau of the linearized loop (tau = 15-17 s, tests/test_nmpc_cbf_theory.py), so any offset below 7 m decays under 5 cm
      xy_bound_m: 11.0           # chosen: holds the 10-m paths
    merge_obs_cbc01: &merge
      <<: *cross
      layout: lane_merging       # Fig. 3.46: every desired trajectory on one line (y = 0), tangent to three obstacles
      paths:                     # chosen: on y = 0 at 0.1 m/s, 0.6 m apart (room for an obstacle between two path ends)
        - {origin: [-1.7, 0.0], heading_rad: 0.0, speed_mps: 0.1, changes: []}
        - {origin: [-1.1, 0.0], heading_rad: 0.0, speed_mps: 0.1, changes: []}
        - {origin: [-0.5, 0.0], heading_rad: 0.0, speed_mps: 0.1, changes: []}
        - {origin: [0.1, 0.0], heading_rad: 0.0, speed_mps: 0.1, changes: []}
      start_lateral_m: [0.35, -0.35, 0.35, -0.35]   # chosen: the robots come from two lanes 0.35 m either side and merge
      obstacles: [[-0.15, 0.15, 0.15], [0.45, -0.15, 0.15], [1.05, 0.15, 0.15]]   # Fig. 3.46: tangent to the line, alternately above and below, between path ends (chosen)
    merge_obs_cbc02:
      <<: *merge
      beta: 0.2
    merge_obs_dist:
      <<: *merge
      constraint: distance
    merge_obs_dcbc01:
      <<: *merge
      form: discrete
    merge_free_cbc01:
      <<: *merge
      obstacles: []
    merge_free_cbc01_settled:    # the run-length repair on Lane Merging (same rule as cross_free_cbc01_settled)
      <<: *merge
      obstacles: []
      path_duration_s: 100.0
      xy_bound_m: 11.0
    merge_free_dcbc01:
      <<: *merge
      obstacles: []
      form: discrete
    change_obs_cbc01: &change
      <<: *cross
      layout: lane_changing      # Fig. 3.47: the robots exchange their parallel paths twice
      paths:                     # chosen: lanes y = +-0.18 (0.36 m apart > 2 r); robots 1 and 2 (and 3 and 4) side by side (3 cm staggered: in exact mirror symmetry a local solver's iterates stay symmetric and the pair cannot pass) swap lanes over 5.5 s from t = 1 s and back from t = 7.5 s (they meet mid-way if followed; peak desired speed 0.16 m/s)
        - {origin: [-1.27, 0.18], heading_rad: 0.0, speed_mps: 0.1, changes: [[1.0, 5.5, -0.36], [7.5, 5.5, 0.36]]}
        - {origin: [-1.3, -0.18], heading_rad: 0.0, speed_mps: 0.1, changes: [[1.0, 5.5, 0.36], [7.5, 5.5, -0.36]]}
        - {origin: [-0.6, 0.18], heading_rad: 0.0, speed_mps: 0.1, changes: [[1.0, 5.5, -0.36], [7.5, 5.5, 0.36]]}
        - {origin: [-0.57, -0.18], heading_rad: 0.0, speed_mps: 0.1, changes: [[1.0, 5.5, 0.36], [7.5, 5.5, -0.36]]}
      start_lateral_m: [0.0, 0.0, 0.0, 0.0]
      obstacles: [[-0.165, 0.33, 0.15], [0.95, -0.33, 0.15], [-0.86, -0.33, 0.15]]   # Fig. 3.47: tangent to a lane from outside (chosen)
    change_obs_cbc02:
      <<: *change
      beta: 0.2
    change_obs_dist:
      <<: *change
      constraint: distance
    change_obs_dcbc01:
      <<: *change
      form: discrete
    change_free_cbc01:
      <<: *change
      obstacles: []
    change_free_dcbc01:
      <<: *change
      obstacles: []
      form: discrete
    change_obs_cbc01_a002:       # the offset a (not given): swept on Lane Changing with obstacles, beta = 0.1
      <<: *change
      offset_a_m: 0.02           # chosen
    change_obs_cbc01_a015:
      <<: *change
      offset_a_m: 0.15           # chosen (the largest a whose starts keep clear of obstacle 3)
    cross_layout:                # Fig. 3.45: the design only (desired trajectories, starts, obstacles; no solver)
      <<: *cross
      kind: layout
    merge_layout:                # Fig. 3.46
      <<: *merge
      kind: layout
    change_layout:               # Fig. 3.47
      <<: *change
      kind: layout
nmpc_lbf:                        # Sec. 3.5, decentralized NMPC with a barrier learned online from LiDAR (NMPC-LBF)
  # Default runs are short (one repeat each, about 3 CPU-minutes in all); the longer campaign is the overlay
  # workflow/config/nmpc_lbf_campaign.yaml (snakemake nmpc_lbf --configfile workflow/config/nmpc_lbf_campaign.yaml).
  scenarios:
    sc1: &lbf                    # Scenario 1 (Fig. 3.51): one robot, six unknown static obstacles, goal at the origin
      kind: lbf
      starts: [[1.75, 0.45, 3.14159]]   # chosen: outside the ring, facing the goal side; the straight line to the goal passes 0.03 m from an obstacle
      goals: [[0.0, 0.0, 3.14159]]   # Fig. 3.51 caption: the goal at the origin; heading chosen along the approach (a reversed goal heading leaves the NMPC without terminal cost 0.2-0.4 m off the goal, as in Sec. 3.3)
      obstacles: &lbf_sc1_obstacles   # [x, y, r, vx, vy]: the six-obstacle layout of Sec. 3.2 (Figs 3.18-3.19) as the quaternion study sets it (the text gives no coordinates): radius 0.2 m on a 1.2 m ring
        - [1.0392, 0.6, 0.2, 0.0, 0.0]
        - [0.0, 1.2, 0.2, 0.0, 0.0]
        - [-1.0392, 0.6, 0.2, 0.0, 0.0]
        - [-1.0392, -0.6, 0.2, 0.0, 0.0]
        - [0.0, -1.2, 0.2, 0.0, 0.0]
        - [1.0392, -0.6, 0.2, 0.0, 0.0]
      ts_s: 0.05                 # Sec. 3.5.2: Ts = 0.01-0.05 s (the script: 0.05)
      horizon: 10                # Sec. 3.5.2: Np = 10-20 (the lower end, chosen for the CPU budget; the script: 20)
      cbc_steps: null            # Sec. 3.5.2: N_s = N_p, the CBC at every predicted step
      cbc_form: continuous       # Eq. 3.98 / 3.105 (the Lie derivative form)
      q_diag: [5.0, 5.0, 0.05]   # Sec. 3.5.2: Q = diag(5, 5, 0.05)
      r_diag: [2.0, 0.5]         # Sec. 3.5.2: R = diag(2, 0.5)
      v_min_mps: -0.2            # the author's script: |v| <= 0.2 m/s
      v_max_mps: 0.2             # the author's script
      w_max_radps: 0.75          # the author's script: |w| <= 0.75 rad/s
      xy_bound_m: 3.0            # chosen: x_min, x_max of Eq. 3.95 well outside the scene
      offset_m: 0.15             # a of Eq. 3.94, "a small positive constant" (chosen): the offset point's sideways speed is a w; with a = 0.05 the NMPC (Np = 10, no terminal cost) stalls 0.1-0.26 m from the goals of scenarios 2-3 (baseline runs), with a = 0.15 it reaches them. The robot's disc and LiDAR are centred on the controlled point
      robot_radius_m: 0.105      # chosen: the circle around a TB3 Burger's footprint (138 x 178 mm)
      beta: 0.2                  # Sec. 3.5.2: beta = 0.1-0.2 (the upper end, chosen: Eq. 3.101 caps the speed at beta (d_max - delta))
      lidar_rays: 36             # chosen: the text gives no R; the author's script's 72 (sc1_script_label, the campaign) doubles the training time
      lidar_range_m: 1.5         # d_max: the author's script
      lidar_noise_std_m: 0.0     # chosen: noise-free ranges (configurable)
      n_samples: 50              # Sec. 3.5.2: S = 50 samples per ray
      delta_m: 0.2               # Sec. 3.5.2: delta = 0.2 m
      label: eq_3_101            # Eq. 3.101: |d_rs - d_r,lidar| - delta
      sampling: full             # Eq. 3.100: every sample of every ray
      band_half_width_m: 0.3     # unused with full sampling
      hidden: [32, 32, 16, 16, 8]   # Sec. 3.5.2: 5 hidden layers
      learning_rate: 0.01        # Sec. 3.5.2: l_r = 0.01 (Adam: the author's script)
      epochs_per_step: 20        # Sec. 3.5.2: n_epochs = 20
      initial_epochs: 500        # chosen: the text does not say how the network starts (the script: 5000 epochs)
      batch_size: null           # chosen: full batch (Keras' default 32 would be 2250 Adam steps per control step)
      dtype: float32             # Keras' default precision (chosen; float64 is the alternative)
      goal_tolerance_m: 0.1      # Algorithm 6: e_ref = 0.1 (distance to the goal)
      max_duration_s: 40.0       # chosen time cap
      plant: exact               # the plant integrates Eq. 3.94 exactly; the NMPC predicts with Euler
      seed: 0
      heldout_points: 200        # chosen: held-out points per step for sigma_h (Proposition 1)
      substeps: 10               # chosen: clearance recomputed 10 times per Ts
      snapshot_every: 5          # chosen: the network's weights kept every 5 steps (figures, animation)
      baseline: true             # the same NMPC with the true barrier (Eq. 3.89) of the known obstacles
    sc2: &lbf_sc2                # Scenario 2 (Fig. 3.52): four robots, two unknown static obstacles (layout chosen: not given)
      <<: *lbf
      starts: [[-0.8, 0.4, 0.0], [0.8, -0.4, 3.14159], [-0.4, -0.8, 1.5708], [0.4, 0.8, -1.5708]]   # chosen: a pinwheel, each path crossing two others at different times
      goals: [[0.8, 0.4, 0.0], [-0.8, -0.4, 3.14159], [-0.4, 0.8, 1.5708], [0.4, -0.8, -1.5708]]     # chosen: goal headings along the paths
      obstacles:                 # chosen: one obstacle on each horizontal path
        - [0.0, 0.4, 0.12, 0.0, 0.0]
        - [0.0, -0.4, 0.12, 0.0, 0.0]
      max_duration_s: 25.0
    sc3: &lbf_sc3                # dynamic obstacle crossing the robot's path, slower than the robot (videos only; chosen)
      <<: *lbf
      starts: [[-1.0, 0.0, 0.0]]
      goals: [[1.0, 0.0, 0.0]]
      obstacles:
        - [-0.2, -0.6, 0.15, 0.0, 0.1]   # chosen: crosses the robot's line y = 0 at x = -0.2 after 6 s at 0.1 m/s, when the robot is about there
      max_duration_s: 30.0
    sc4:                         # Sec. 3.5.4's limitation: an obstacle moving along the robot's velocity, faster than the robot
      <<: *lbf
      starts: [[-0.5, 0.0, 0.0]]
      goals: [[1.5, 0.0, 0.0]]
      obstacles:
        - [-1.3, 0.0, 0.15, 0.3, 0.0]    # chosen: from behind at 0.3 m/s > v_max = 0.2 m/s
      max_duration_s: 6.0        # chosen: the obstacle reaches the robot within about 5 s
      baseline: false            # chosen (CPU budget): the baseline's CBC, told the obstacle's velocity, is infeasible from the start and every step runs to the iteration cap (80 CPU-s); it is run by the campaign overlay
    sc2_nearest:                 # beyond the dissertation (issue 27's repair): scenario 2 with every sample labelled by its distance to the nearest LiDAR return minus delta, which is negative within delta of a return in every direction (the sideways margin Eq. 3.101 lacks); everything else as sc2
      <<: *lbf_sc2
      label: nearest_return
      baseline: false            # the baseline (the true barrier) is sc2's
    sc3_nearest:                 # beyond the dissertation: scenario 3 with the nearest-return label
      <<: *lbf_sc3
      label: nearest_return
      baseline: false            # the baseline is sc3's
    sc1_script_label:            # Scenario 1 with SOME of the author's script's choices (documented alternative). It is NOT the script (the script is author_sc1): its band is +-0.3 m where the script's is +-0.15 m; it keeps only rays with a return (the script also labels the last 0.15 m of every empty ray); and its affine output layer, R = diag(2, 0.5) (script 0.05, 0.05), beta = 0.2 (script 0.1), offset point a = 0.15 m (script: the axle, lc = 0) and quasi-Newton Hessian (script: exact) are ours
      <<: *lbf
      lidar_rays: 72             # the author's script
      horizon: 20                # the script: Np = 20
      cbc_steps: 10              # the script: the CBC on the first Np / 2 steps only
      hidden: [32, 32, 16, 8]    # the script: 2-32-32-16-8-1 (one hidden layer fewer than the text)
      epochs_per_step: 30        # the script: 30 epochs per step
      initial_epochs: 5000       # the script: 5000 epochs at the start
      label: script              # the script: d_lidar - margin - d
      delta_m: 0.15              # the script's margin (in place of delta)
      sampling: band             # the script's safe-sample test is never true, so it learns from the band around returns only
      band_half_width_m: 0.3     # chosen: the band's half width around each return (the script's is 0.15 m: author_sc1)
      baseline: false            # the baseline is Scenario 1's
    author_sc1:                  # the author's src/nmpc_lbf.py (GitHub asalimil/NMPC-LBF) replayed on Scenario 1 (mamp.nmpc_lbf.author); every switch at the script's behaviour
      kind: author
      script: src/nmpc_lbf.py
      starts: [[1.75, 0.45, 3.14159]]   # sc1's start (the script's x0 and first odometry pose; its own world is Gazebo's)
      goals: [[0.0, 0.0, 3.14159]]      # sc1's goal (replaces the script's list of five goals)
      obstacles: *lbf_sc1_obstacles     # sc1's six obstacles
      robot_radius_m: 0.105      # sc1's disc, here about the axle point the script controls (the script computes no clearance)
      ts_s: 0.05                 # script: T = 0.05
      horizon: 20                # script: N = 20
      cbc_steps: 10              # script: M = int(N/2), the CBC on k = 0..M-1
      beta: 0.1                  # script: cbc = ... + 0.1*h
      q_diag: [2.5, 2.5, 0.05]   # script: Q[0,0] = 2.5; Q[1,1] = 2.5; Q[2,2] = 0.05
      qf_diag: [5.0, 5.0, 0.05]  # script: the line meant for QF (it writes Q[0,0] = 5; Q[1,1] = 5; Q[2,2] = 0.05)
      r_diag: [0.05, 0.05]       # script: R[0,0] = 0.05; R[1,1] = 0.05
      terminal_weight: as_published   # script: the QF line overwrites Q, so Q = diag(5, 5, 0.05) and QF = 0 (fixed: Q = q_diag, QF = qf_diag)
      v_max_mps: 0.2             # script: v_max = 0.2
      w_max_radps: 0.75          # script: omega_max = 0.75
      xy_bound_m: 10.0           # script: |x|, |y| <= 10
      theta_bound_rad: 6.283185307179586   # script: |theta| <= 2 pi
      lidar_rays: 72             # script: numRays = 72
      lidar_range_m: 1.5         # script: d_max = 1.5 (inf read as d_max)
      margin_m: 0.15             # script: bound = 0.15
      initial_samples: 200       # script: ns = 200 for the first training
      n_samples: 50              # script: ns = 50 in the loop
      safe_test: as_published    # script: Ds < d-b and Ds > d+b, never true (either_side: "or")
      empty_rays: at_range       # script: an empty ray reads d_max, its band a ring of unsafe labels at 1.35-1.5 m (dropped: no samples)
      ray_angles: linspace       # script: linspace(0, 2 pi, 72), 0 and 2 pi both (scan: the sensor's 2 pi r / 72)
      hidden: [32, 32, 16, 8]    # script: Dense 32, 32, 16, 8 (tanh)
      output: tanh               # script: Dense(units = 1, activation = 'tanh')
      learning_rate: 0.01        # script: Adam(lr=0.01), loss mse
      adam_epsilon: 1.0e-7       # Keras' default epsilon
      initial_epochs: 5000       # script: fit(epochs=5000) before the loop
      epochs_per_step: 30        # script: fit(epochs=30) each loop
      dtype: float32             # Keras' default precision
      ipopt_max_iter: 100        # script: max_iter 100 (acceptable_tol 1e-8, acceptable_obj_change_tol 1e-6)
      hessian: exact             # script: no hessian_approximation option, IPOPT's exact Hessian
      on_failure: iterate        # script: sol['x'] applied whatever IPOPT's status
      guess: script              # script: X0 = [X(1..N), X(N-1)], u0 = [U(1..N-1), U(N-1)]
      state_delay: previous      # script: x0 = Xr after the solve, so a solve starts from the previous loop's pose
      heading: arcsin            # script: thr = 2*arcsin(qz) (wrapped to [-pi, pi] for q_w >= 0)
      stop_tolerance: 0.1        # script: LA.norm(Xr - xs) < 0.1 (3-vector), then zero published
      goal_tolerance_m: 0.1      # Algorithm 6's e_ref on the position: the time-to-goal metric, as sc1's
      max_duration_s: 15.0       # chosen: the hand replay reached the goal in 9.1 s
      seed: 0
      substeps: 10               # as sc1: clearance recomputed 10 times per T
      heldout_points: 200        # as sc1: held-out points per step (the learned barrier's error, Eq. 3.106)
      delta_m: 0.2               # Sec. 3.5.2's delta, for the error against Eq. 3.101's field

# Tiers: which studies `snakemake all` builds. `all` (the default) builds every study; `--config tier=quick`
# (what `make test` runs) builds only the studies listed there. Every tier builds the campaigns, the claims
# table and the report; claims of a study outside the tier are `not-in-tier` (not judged, listed by the check
# and the report), never reproduced or failed. `make test-all` and `make reproduce` build tier all.
tier: all
tiers:
  quick:                         # make test: the aim is 20 min on a fresh 2-core clone (about 30 min alone since session 10: issue 28). Leaves out Secs.
                                 # 3.3-3.5 (nmpc_pose, nmpc_cbf, nmpc_lbf): about 2,000 job-seconds of NMPC runs,
                                 # most of them timed and so run with the machine to themselves (measured on the
                                 # clean clone of 2d91cce: 1,700 s with one job running); their campaigns stay
    [consensus, octopus, omni, quaternion, uav]

# Numeric personalities (mamp.repro.sensitivity): one machine emulating other CPUs' arithmetic. `snakemake
# sensitivity` reruns the runs of a set under each of its personalities into results/sensitivity/<name>/ and
# writes tables/sensitivity_{claims,trajectories}.{csv,md}: per claim its value and outcome under each, the
# spread and whether the outcome changed; per run the largest deviation of its trajectory. `all` builds the set
# `sensitivity_set` names (quick: the CI check of make test); make sensitivity builds `full`. Each run checks
# that its settings took effect (numpy 2.4 ignores NPY_DISABLE_CPU_FEATURES=AVX2,FMA3: its group is X86_V3).
sensitivity_set: quick
sensitivity:
  relative_perturbation: 1.0e-12   # issue 25: every float of the initial state times 1 + 1e-12 u, u in [-1, 1]
  personalities:
    sandybridge:
      env: {OPENBLAS_CORETYPE: Sandybridge}
      about: OpenBLAS's AVX kernels without FMA (the default here is Haswell, AVX2 + FMA)
    prescott:
      env: {OPENBLAS_CORETYPE: Prescott}
      about: OpenBLAS's SSE kernels (the lock's build runs this core type with its Katmai kernels)
    numpy_baseline:
      env: {NPY_DISABLE_CPU_FEATURES: X86_V3}
      about: numpy's SIMD paths down to its x86-64-v2 baseline (no AVX2, no FMA3)
    torch_default:
      env: {ATEN_CPU_CAPABILITY: default}
      about: torch's kernels without vectorization
    threads_2:
      env: {OPENBLAS_NUM_THREADS: 2, OMP_NUM_THREADS: 2, MKL_NUM_THREADS: 2}
      about: two BLAS and OpenMP threads (the pipeline's untimed jobs run one)
    perturbed:
      perturb: true
      about: the initial state of every scenario (Study.initial_state) perturbed by 1e-12 relative
    generic:
      env: {OPENBLAS_CORETYPE: Prescott, NPY_DISABLE_CPU_FEATURES: X86_V3, ATEN_CPU_CAPABILITY: default}
      about: an x86-64 without AVX in every library at once
  sets:
    quick:                         # make test: two personalities on the runs whose claims moved most in the sweep of
      personalities: [sandybridge, generic]   # issue 25 (the literal LMI's gains, the UAV formations after a failure,
      runs: [omni/lmi, uav/matlab_2, uav/gazebo_2, consensus/regulation_fast, consensus/regulation_slow]  # closed forms)
    full:                          # make sensitivity: every run of the tier under every personality
      personalities: [sandybridge, prescott, numpy_baseline, torch_default, threads_2, perturbed, generic]
      runs: tier

# Robustness campaigns (beyond the dissertation): many seeded runs of one study's campaign run
# function (mamp.<study>.campaign.RUNNERS), one Snakemake job per batch of runs, aggregated into
# tables/campaigns/<name>.{csv,md} (success rates with Wilson 95 % intervals, value quantiles) and
# figures/campaigns/<name>.{pdf,png,csv} (rates and ECDFs). Run i of every variant uses seed + i.
# A run that raises or exceeds timeout_s is recorded as a failed run, never a pipeline error.
campaign: small                  # small: the default, in `snakemake all` (CPU budget: about 3 CPU-minutes for all
                                 # campaigns together; measured here: quaternion_free 7 s, quaternion_obstacles 20 s,
                                 # uav_failures 11 s, nmpc_swaps 22 s, cbf_fields 45 s, lbf_fields 59 s: 2.7 CPU-minutes);
                                 # full: `--config campaign=full`, meant for a cluster
campaigns:
  quaternion_free:               # Sec. 3.2, Eq. 3.29-3.30 (Fig. 3.14) from random poses without obstacles
    study: quaternion
    runner: random_pose
    title: "Eq. (3.29)-(3.30) from random initial poses without obstacles: convergence and time to 1 mm"
    seed: 100000                 # chosen
    runs: {small: 200, full: 20000}  # per variant
    batch: {small: 200, full: 1000}  # runs per job (a run takes ~0.02 s here)
    runtime_min: {small: 5, full: 30}  # SLURM time limit of one batch job [min]
    timeout_s: 60.0              # chosen: a run is ~1000x faster
    params:
      k_v: -0.1                  # overridden by each variant
      k_w: -0.5
      rho_min_m: 0.5             # chosen: rho0 uniform in [0.5, 4] m (the span of Fig. 3.14's starts)
      rho_max_m: 4.0
      duration_s: 200.0          # as fig_3_14: 19 / |k_v| after beta has settled
      samples: 2001
      rho_tolerance_m: 1.0e-3    # as fig_3_14: converged when rho(T) < 1 mm
      integrator: {rtol: 1.0e-10, atol: 1.0e-12}
    variants:
      negative: {k_v: -0.1, k_w: -0.5}   # Fig. 3.14 caption, cases 1-6
      positive: {k_v: 0.1, k_w: 0.5}     # Fig. 3.14 caption, cases 7-12
  quaternion_obstacles:          # Sec. 3.2, Eq. 3.44 (Fig. 3.15) among random obstacle fields
    study: quaternion
    runner: obstacle_field
    title: "Eq. (3.44) among random obstacle fields, both fields and both readings of alpha: reached the goal without collision"
    seed: 200000                 # chosen; a seed draws the same obstacles and start for every variant
    runs: {small: 100, full: 10000}  # per variant
    batch: {small: 100, full: 500}   # a run takes ~0.05 s here (most end early, at the goal or in contact)
    runtime_min: {small: 5, full: 30}
    timeout_s: 120.0             # chosen: a navigation-function run to 2000 s takes under 1 s here
    params:
      field_type: navigation     # overridden by each variant
      reading: polar
      k_v: -0.5                  # as fig_3_15_nav (chosen there: k_v of Fig. 3.16a)
      k_w: -1.0                  # Theorem 3.2.7: k_w = 2 k_v
      count_min: 3               # chosen: 3 to 9 obstacles (Fig. 3.15 shows 9)
      count_max: 9
      radius_min_m: 0.2          # chosen: radii of the Fig. 3.15 and 3.18 layouts (0.2 to 0.5 m)
      radius_max_m: 0.5
      gap_m: 0.1                 # chosen: obstacles, boundary and goal at least 0.1 m apart
      goal_clearance_m: 0.5      # chosen: no obstacle within 0.5 m of the goal
      domain_radius_m: 4.5       # Sec. 3.2.2: circular environment of radius 4.5 m (the navigation function's boundary)
      start_radius_m: 4.3        # as the sweeps (random_radius_m)
      start_margin_m: 0.1        # as the sweeps (random_margin_m)
      kappa: 6.0                 # as fig_3_15_nav (chosen)
      attraction: 1.0            # as fig_3_15_art (chosen)
      repulsion: 0.02            # as fig_3_15_art (chosen)
      influence_m: 0.5           # as fig_3_15_art (chosen)
      duration_s: 2000.0         # as fig_3_15_nav; the attractive-repulsive variants use 200 s (fig_3_15_art)
      samples: 4001
      rho_tolerance_m: 1.0e-3    # as fig_3_15_nav
      contact_m: 1.0e-3          # as fig_3_15_nav: clearance <= 1 mm is a collision
      path_tolerance: 1.0e-6     # chosen: rho |sin beta|^p within 1e-6 (relative) of its start value = the obstacle-free path
      integrator: {rtol: 1.0e-10, atol: 1.0e-12}
    variants:
      nav_polar: {field_type: navigation, reading: polar}
      nav_gradient: {field_type: navigation, reading: gradient}
      art_polar: {field_type: attractive_repulsive, reading: polar, duration_s: 200.0}
      art_gradient: {field_type: attractive_repulsive, reading: gradient, duration_s: 200.0}
  uav_failures:                  # Sec. 3.6, Eq. 3.116 through random UAV failures (Figs 3.57, 3.60)
    study: uav
    runner: random_failures
    title: "UAVs tracking the target through 1 to N-2 random failures: every reconvergence and no collision"
    seed: 300000                 # chosen
    runs: {small: 8, full: 2000}     # per variant
    batch: {small: 8, full: 50}      # a run takes ~1-2 s here
    runtime_min: {small: 5, full: 30}
    timeout_s: 300.0             # chosen: a run takes ~1-2 s here
    params:                      # the failure_sweep scenario's base run (matlab_1 with its looser integrator)
      law: dissertation
      gains: {m: 1.0, k1: 1.0, lam: 1.0, k2: 1.0, a: 1.0}   # as matlab_1 (chosen there)
      duration_s: 70.0           # as failure_sweep
      takeoff_s: 8.0
      altitude_m: 1.0
      altitude_mode: level       # as matlab_1: the exact solution on the invariant plane
      gravity_mps2: 9.81
      initial_positions_m: [[0.0, 0.0], [1.0, 0.0]]   # unused: drawn per seed in start_box_m
      target:                    # as matlab_1
        start: [0.0, 0.0, 0.0]
        speed_mps: 0.2
        segments:
          - [12.0, 0.0]
          - [15.707963267948966, 22.918311805232928]
          - [15.0, -6.0]
          - [1.0, 0.0]
      failures: []               # unused: drawn per seed
      sample_dt_s: 0.05          # as failure_sweep
      reconvergence_tolerance_m: 0.02
      settle_window_s: 5.0
      integrator: {rtol: 1.0e-9, atol: 1.0e-10}   # as failure_sweep
      failure_window_s: [15.0, 50.0]   # as failure_sweep
      min_failure_gap_s: 8.0
      start_box_m: 3.0
      min_start_distance_m: 0.8
      n_uavs: 5                  # overridden by each variant
      collision_distance_m: 0.1  # chosen: flying UAVs closer than 0.1 m (a Crazyflie's span) collide
    variants:
      n4: {n_uavs: 4}
      n5: {n_uavs: 5}
      n6: {n_uavs: 6}
  nmpc_swaps:                    # Sec. 3.3, campaign (a): the NMPC engine on random swap and crossing problems, per solver configuration
    study: nmpc_pose
    runner: random_swap
    title: "NMPC pose stabilization on random swaps and crossings, every solver configuration: all goals, no failed step, no collision between samples"
    seed: 400000                 # chosen; a seed draws the same m and layout for every solver configuration
    runs: {small: 3, full: 500}  # per variant (small: CPU budget, about 30 CPU-s in all, measured; a run takes 0.3-3 s here for m <= 4)
    batch: {small: 3, full: 5}   # full: m up to 12, a run takes up to a few minutes with reference IPOPT
    runtime_min: {small: 10, full: 120}
    timeout_s: 1800.0            # chosen: a run is 0.3-3 s here for m <= 4; m = 12 with reference IPOPT takes minutes
    params:
      base:                      # the scale study's base (nmpc_pose.scenarios.scale.base)
        <<: *pose
        ts_s: 0.2
        horizon: 25
        solver: tuned            # overridden by each variant
        prediction: exact        # chosen (as distributed_random): the sampled Eq. 3.68 then holds on the plant; with
                                 # Eq. 3.57's Euler model the plant dips 2 cm below d_min on crossings (probed, seed 400000)
        max_duration_s: 30.0     # replaced by max_duration_s below
      layout: swap               # overridden by each variant: swap (the scale study's) or crossing (one-way lines)
      robot_counts: {small: [2, 3, 4], full: [2, 4, 6, 8, 10, 12]}   # m drawn per seed (the issue: m = 2 to 12)
      radius_m: 1.5              # swap: as the scale study; crossing: replaced per variant
      spacing_m: 0.5             # crossing: robots queued 0.5 m apart on a line (chosen: > d_min + jitter)
      jitter_m: 0.1              # crossing: start distances jittered by U(0, 0.1) m (chosen)
      max_duration_s: 24.0       # as the scale study (3 m at 0.22 m/s takes 14 s)
      cpu_fraction: 1.0          # as the scale study: tuned CPU cap = Ts
      collision_tolerance_m: 0.01   # as the scale study's success test: distance >= d_min - 1 cm
      stall_window_s: 3.0        # chosen: deadlock/stall = every robot within 5 cm over 3 s while one is away from its goal
      stall_motion_m: 0.05       # as nmpc_pose's stall_motion_m
    variants:                    # every solver configuration of the engine (nmpc_pose.simulation.solver_config) x layout
      reference_swap: {base: {solver: reference}, layout: swap}   # IPOPT with Algorithm 1's options
      tuned_swap: {base: {solver: tuned}, layout: swap}           # tuned IPOPT, CPU cap Ts
      rti_swap: {base: {solver: rti}, layout: swap}               # the real-time iteration with HPIPM
      sqp2_swap: {base: {solver: sqp2}, layout: swap}             # two Gauss-Newton SQP steps per sample
      reference_crossing: {base: {solver: reference}, layout: crossing, radius_m: 1.0}   # crossing: queues start 1 m from the intersection
      tuned_crossing: {base: {solver: tuned}, layout: crossing, radius_m: 1.0}
      rti_crossing: {base: {solver: rti}, layout: crossing, radius_m: 1.0}
      sqp2_crossing: {base: {solver: sqp2}, layout: crossing, radius_m: 1.0}
  cbf_fields:                    # Sec. 3.4, campaign (d): the NMPC of Eq. 3.93 through random obstacle fields, per safety constraint
    study: nmpc_cbf
    runner: obstacle_field
    title: "NMPC with barrier conditions (Eq. 3.93) through random obstacle fields: end of path reached, no collision between samples"
    seed: 500000                 # chosen; a seed draws the same field for every variant
    runs: {small: 5, full: 5000}  # per variant (small: CPU budget, a run takes about 2-2.5 s here, about 45 CPU-s in all)
    batch: {small: 5, full: 50}
    runtime_min: {small: 10, full: 60}
    timeout_s: 600.0             # chosen: a run takes about 2.5 s here
    params:
      base:                      # the study's Intersection Cross settings (Sec. 3.4.3: Ts, N_P, Q, R, bounds, beta; radius, a chosen there)
        <<: *cross
        path_duration_s: 16.0    # chosen: 1.6 m of desired motion at 0.1 m/s
        hold_s: 4.0              # chosen: the desired end pose held 4 s (room to catch up after a detour)
        constraint: cbc          # overridden by each variant
      origin_m: [-0.9, 0.0]      # chosen: the axle's lane starts here, along heading_rad, at speed_mps
      heading_rad: 0.0
      speed_mps: 0.1             # as the study's lanes
      field:                     # chosen: 2 to 5 circles within 0.3 m of the path, radii 0.08-0.2 m (the study's are 0.15 m);
                                 # on a 1.6-m path the gaps leave room for 2-3 (the count is recorded per run)
        count_min: 2
        count_max: 5
        radius_min_m: 0.08
        radius_max_m: 0.2
        half_width_m: 0.3
        end_clearance_m: 0.3     # > robot_radius_m = 0.16: the start and the path's end stay free
        gap_m: 0.33              # > 2 robot_radius_m: the robot fits between two circles
        attempts: 200
      collision_tolerance_m: 0.002   # as the study's no_collision claims (Euler-to-plant mismatch at the samples, < 2 mm)
    variants:
      cbc: {base: {constraint: cbc, form: continuous, beta: 0.1}}    # Eq. 3.84, 3.88 (Sec. 3.4.3: beta = 0.1)
      cbc02: {base: {constraint: cbc, form: continuous, beta: 0.2}}  # Sec. 3.4.3: the upper end of beta in [0.1, 0.2]
      dcbc: {base: {constraint: cbc, form: discrete, beta: 0.1}}     # the discrete form h(k+1) - h(k) + beta h(k) >= 0 (alternative)
      distance: {base: {constraint: distance}}                       # Sec. 3.3's distance constraint instead of a CBC
  lbf_fields:                    # Sec. 3.5, campaign (d): NMPC-LBF through random obstacle fields, learned against true barrier
    study: nmpc_lbf
    runner: obstacle_field
    title: "NMPC-LBF (learned barrier) and the true-barrier NMPC through random obstacle fields: goal reached, no collision between samples"
    seed: 600000                 # chosen; a seed draws the same field for every variant
    runs: {small: 2, full: 2000}  # per variant (small: CPU budget, about 70 CPU-s; a learned run trains the network
                                  # every step, 70-120 ms a step: 25-35 s a run here, a true-barrier run 3-5 s; 3 runs took 110 CPU-s)
    batch: {small: 2, full: 10}
    runtime_min: {small: 15, full: 120}
    timeout_s: 900.0             # chosen: a learned run takes 15-30 s here
    params:
      base:                      # the study's Scenario 1 settings (Sec. 3.5.2: Ts, N_p, Q, R, beta, LiDAR, network, training)
        <<: *lbf
        max_duration_s: 16.0     # chosen: the true-barrier NMPC needs 13-15 s (its last 20 cm are slow, probed), NMPC-LBF about 6 s
      barrier: learned           # overridden by each variant
      start: [-0.6, 0.0, 0.0]    # chosen: facing the goal
      goal: [0.6, 0.0, 0.0]      # chosen: heading along the approach (as the study's goals)
      field:                     # chosen: 1 to 4 circles within 0.3 m of the line, radii 0.1-0.2 m (the study's: 0.12-0.2 m);
                                 # on a 1.2-m line the gaps leave room for 1-3 (the count is recorded per run)
        count_min: 1
        count_max: 4
        radius_min_m: 0.1
        radius_max_m: 0.2
        half_width_m: 0.3
        end_clearance_m: 0.25    # > robot_radius_m = 0.105: the start and the goal stay free
        gap_m: 0.22              # > 2 robot_radius_m: the robot fits between two circles
        attempts: 200
      collision_tolerance_m: 0.002   # chosen, as the nmpc_cbf campaign: a collision is an overlap of more than 2 mm
    variants:
      learned: {barrier: learned}    # NMPC-LBF: the barrier learned online from the LiDAR (Eq. 3.98-3.101)
      true_barrier: {barrier: true_barrier}   # the same NMPC with the true barrier of Eq. 3.89 (the study's baseline)
