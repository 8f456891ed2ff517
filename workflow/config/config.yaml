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
      overshoot_threshold: 0.05  # chosen: an excursion of 5 % of the final length is an overshoot
      integrator: &tight {rtol: 1.0e-11, atol: 1.0e-14}
    regulation_fast:             # Figs 2.5, 2.6, 2.8
      <<: *regulation
      gain: 0.764                # Sec. 2.1.4 / Fig. 2.5: K = 0.764 (= 2 lambda2)
      duration_s: 60.0           # chosen: lambda2 = 0.382 sets the slowest rate
      snapshot_times_s: [0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 60.0]  # Fig. 2.8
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
    asu_spacing:                 # beyond the dissertation: RMSE versus point spacing
      <<: *asu
      kind: spacing_study
      spacings_m: [0.001, 0.002, 0.005, 0.01]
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
      window: second_cycle       # "one complete cycle after the initial transient": [2 pi, 4 pi] s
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
      windows: [second_cycle, last_cycle]
      primary: {mass_kg: 1.0, feedforward: printed, initial_state: origin, error_signal: "true", window: second_cycle}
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
