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

octopus:                         # Sec. 2.2, octopus-inspired arm of Gough-Stewart segments
  scenarios:
    line: &octopus_line          # Fig. 2.12
      kind: tracking
      trajectory: line           # Eq. 2.63
      n_segments: 20             # Sec. 2.2.3: 20 segments
      base_radius_m: 0.25        # Sec. 2.2.3: radius of the base of the robot 0.25 m
      initial_length_m: 5.0      # Sec. 2.2.3: initial length 5 m, vertical initial configuration
      taper_ratio: 0.095         # Sec. 2.2.3: "alpha initially 0.095", read as tip / base radius of the arm (errata)
      gain: 20.0                 # Sec. 2.2.3: K = 20
      n_points: 21               # Sec. 2.2.3: m = 21 target points including start and end
      gamma_m: 0.05              # Sec. 2.2.3: gamma = 0.05 (read in m, errata)
      max_dwell_factor: 3.0      # chosen: a switch later than 3 x Eq. 2.62's T_i is a failure
      samples_per_interval: 16   # chosen: stored samples per switching interval
      snapshot_count: 7          # chosen: configurations drawn in Figs 2.12a-2.15a
      rmse_step_m: 0.005         # chosen: arc-length step of the RMSE samples (gamma / 10)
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
    segment_sweep:               # Sec. 2.2.3: "not effective ... lower than 15" segments
      <<: *octopus_line
      kind: sweep
      n_segments_list: [5, 10, 15, 20, 30]  # chosen grid around the paper's 15
      taper_ratios: [0.095]      # Sec. 2.2.3 (errata)
      trajectories: [line, ellipse, sinusoid, reach, fetch]
      effective_rmse_percent: 0.3  # Sec. 2.2.3: RMSE "less than 0.3 %" of the initial length
      samples_per_interval: 4    # chosen: only the metrics are kept
      integrator: {rtol: 1.0e-8, atol: 1.0e-10}
    taper_sweep:                 # beyond the dissertation: the spread over readings of alpha = 0.095 (errata)
      <<: *octopus_line
      kind: sweep
      n_segments_list: [20]      # Sec. 2.2.3
      taper_ratios: [0.095, 0.358, 0.7, 1.0]  # 0.095 (our reading), 0.95^20 (alpha = 0.95 per segment), 0.7, no taper
      trajectories: [line, ellipse, sinusoid, reach, fetch]
      effective_rmse_percent: 0.3  # Sec. 2.2.3
      samples_per_interval: 4    # chosen: only the metrics are kept
      integrator: {rtol: 1.0e-8, atol: 1.0e-10}
    timing:                      # Table 2.1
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
      taper_ratio: 0.095         # Sec. 2.2.3 (errata)
