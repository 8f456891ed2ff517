$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the mamp pipeline. Every key is required; unknown keys are errors.
type: object
additionalProperties: false
required: [consensus, omni, uav, quaternion, octopus, nmpc_pose, nmpc_cbf, nmpc_lbf, tier, tiers, campaign, campaigns, sensitivity_set, sensitivity]
properties:
  tier:
    description: Which studies `snakemake all` builds, `all` or a name of `tiers` (make test passes --config tier=quick).
    type: string
  tiers:
    description: Tier name -> the studies it builds (campaigns, claims and report are in every tier).
    type: object
    additionalProperties:
      type: array
      minItems: 1
      uniqueItems: true
      items: {type: string}   # study ids: mamp.studies.tier_studies checks them
  sensitivity_set:
    description: The set of numeric personalities and runs `snakemake sensitivity` (and `all`) builds (sensitivity.sets).
    type: string
  sensitivity:
    description: Numeric personalities (mamp.repro.sensitivity) and the sets of runs compared under them.
    type: object
    additionalProperties: false
    required: [relative_perturbation, personalities, sets]
    properties:
      relative_perturbation: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
      personalities:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [about]
          properties:
            env:
              type: object
              additionalProperties: false
              properties:
                OPENBLAS_CORETYPE: {type: string}
                NPY_DISABLE_CPU_FEATURES: {type: string}
                ATEN_CPU_CAPABILITY: {type: string}
                OPENBLAS_NUM_THREADS: {type: integer, minimum: 1}
                OMP_NUM_THREADS: {type: integer, minimum: 1}
                MKL_NUM_THREADS: {type: integer, minimum: 1}
            perturb: {type: boolean}
            about: {type: string}
      sets:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [personalities, runs]
          properties:
            personalities: {type: array, minItems: 1, uniqueItems: true, items: {type: string}}
            runs:
              oneOf:
                - {const: tier}
                - {type: array, minItems: 1, uniqueItems: true, items: {type: string, pattern: "^[a-z0-9_]+/[A-Za-z0-9_]+$"}}
  campaign:
    description: Size of every robustness campaign (small in `snakemake all`; full with --config campaign=full).
    enum: [small, full]
  campaigns:
    description: Robustness campaigns by name; a campaign's params are validated by its study's runner before any job.
    type: object
    additionalProperties: {$ref: "#/$defs/campaign"}
  consensus:
    description: Sec. 2.1, consensus control of a planar soft robot.
    type: object
    additionalProperties: false
    required: [scenarios]
    properties:
      scenarios:
        type: object
        description: Scenario name -> parameters; the kind selects the simulation.
        additionalProperties:
          type: object
          required: [kind]
          properties:
            kind: {enum: [regulation, tracking, spacing_study, rate_sweep, overshoot_sweep]}
          allOf:
            - if: {properties: {kind: {const: regulation}}}
              then: {$ref: "#/$defs/regulation"}
            - if: {properties: {kind: {const: tracking}}}
              then: {$ref: "#/$defs/tracking"}
            - if: {properties: {kind: {const: spacing_study}}}
              then: {$ref: "#/$defs/spacing_study"}
            - if: {properties: {kind: {const: rate_sweep}}}
              then: {$ref: "#/$defs/rate_sweep"}
            - if: {properties: {kind: {const: overshoot_sweep}}}
              then: {$ref: "#/$defs/overshoot_sweep"}
  omni:
    description: Sec. 3.1, H-infinity versus classical tracking of an omnidirectional robot.
    type: object
    additionalProperties: false
    required: [scenarios]
    properties:
      common: {$ref: "#/$defs/omni_common"}
      scenarios:
        type: object
        additionalProperties:
          type: object
          required: [kind]
          properties:
            kind: {enum: [tracking, lmi, readings, wheel_level]}
          allOf:
            - if: {properties: {kind: {const: tracking}}}
              then: {$ref: "#/$defs/omni_tracking"}
            - if: {properties: {kind: {const: lmi}}}
              then: {$ref: "#/$defs/omni_lmi"}
            - if: {properties: {kind: {const: readings}}}
              then: {$ref: "#/$defs/omni_readings"}
            - if: {properties: {kind: {const: wheel_level}}}
              then: {$ref: "#/$defs/omni_wheels"}

  uav:
    description: Sec. 3.6, UAVs tracking a ground robot with collision avoidance.
    type: object
    additionalProperties: false
    required: [scenarios]
    properties:
      scenarios:
        type: object
        description: Scenario name -> parameters; the kind selects the simulation.
        additionalProperties:
          type: object
          required: [kind]
          properties:
            kind: {enum: [tracking, failure_sweep, author_replay]}
          allOf:
            - if: {properties: {kind: {const: tracking}}}
              then: {$ref: "#/$defs/uav_tracking"}
            - if: {properties: {kind: {const: failure_sweep}}}
              then: {$ref: "#/$defs/uav_failure_sweep"}
            - if: {properties: {kind: {const: author_replay}}}
              then: {$ref: "#/$defs/uav_author_replay"}

  quaternion:
    description: Sec. 3.2, quaternion-based position stabilization of a nonholonomic robot.
    type: object
    additionalProperties: false
    required: [scenarios]
    properties:
      scenarios:
        type: object
        description: Scenario name -> parameters; the kind selects the simulation.
        additionalProperties:
          type: object
          required: [kind]
          properties:
            kind: {enum: [portrait, position, avoidance, author_avoidance]}
          allOf:
            - if: {properties: {kind: {const: author_avoidance}}}
              then: {$ref: "#/$defs/q_author_avoidance"}
            - if: {properties: {kind: {const: portrait}}}
              then: {$ref: "#/$defs/q_portrait"}
            - if: {properties: {kind: {const: position}}}
              then: {$ref: "#/$defs/q_position"}
            - if: {properties: {kind: {const: avoidance}}}
              then: {$ref: "#/$defs/q_avoidance"}

  octopus:
    description: Sec. 2.2, octopus-inspired arm of Gough-Stewart segments.
    type: object
    additionalProperties: false
    required: [scenarios]
    properties:
      scenarios:
        type: object
        description: Scenario name -> parameters; the kind selects the simulation.
        additionalProperties:
          type: object
          required: [kind]
          properties:
            kind: {enum: [tracking, sweep, timing]}
          allOf:
            - if: {properties: {kind: {const: tracking}}}
              then: {$ref: "#/$defs/octopus_tracking"}
            - if: {properties: {kind: {const: sweep}}}
              then: {$ref: "#/$defs/octopus_sweep"}
            - if: {properties: {kind: {const: timing}}}
              then: {$ref: "#/$defs/octopus_timing"}

  nmpc_pose:
    description: Sec. 3.3, centralized NMPC pose stabilization of m unicycles.
    type: object
    additionalProperties: false
    required: [scenarios]
    properties:
      scenarios:
        type: object
        description: Scenario name -> parameters; the kind selects the simulation.
        additionalProperties:
          type: object
          required: [kind]
          properties:
            kind: {enum: [pose, shooting, timing, scale, distributed, author]}
          allOf:
            - if: {properties: {kind: {const: pose}}}
              then: {$ref: "#/$defs/nmpc_pose_pose"}
            - if: {properties: {kind: {const: author}}}
              then: {$ref: "#/$defs/nmpc_pose_author"}
            - if: {properties: {kind: {const: shooting}}}
              then: {$ref: "#/$defs/nmpc_pose_shooting"}
            - if: {properties: {kind: {const: timing}}}
              then: {$ref: "#/$defs/nmpc_pose_timing"}
            - if: {properties: {kind: {const: scale}}}
              then: {$ref: "#/$defs/nmpc_pose_scale"}
            - if: {properties: {kind: {const: distributed}}}
              then: {$ref: "#/$defs/nmpc_pose_distributed"}
  nmpc_lbf:
    description: Sec. 3.5, decentralized NMPC with a barrier function learned online from LiDAR (NMPC-LBF).
    type: object
    additionalProperties: false
    required: [scenarios]
    properties:
      scenarios:
        type: object
        description: Scenario name -> parameters; the kind selects the simulation.
        additionalProperties:
          type: object
          required: [kind]
          properties:
            kind: {enum: [lbf, author]}
          allOf:
            - if: {properties: {kind: {const: lbf}}}
              then: {$ref: "#/$defs/nmpc_lbf_run"}
            - if: {properties: {kind: {const: author}}}
              then: {$ref: "#/$defs/nmpc_lbf_author"}

  nmpc_cbf:
    description: Sec. 3.4, centralized NMPC with control barrier conditions for trajectory tracking among obstacles.
    type: object
    additionalProperties: false
    required: [scenarios]
    properties:
      scenarios:
        type: object
        description: Scenario name -> parameters; the kind selects the simulation.
        additionalProperties:
          type: object
          required: [kind]
          properties:
            kind: {enum: [track, layout]}
          allOf:
            - if: {properties: {kind: {enum: [track, layout]}}}
              then: {$ref: "#/$defs/nmpc_cbf_track"}

$defs:
  campaign:
    type: object
    additionalProperties: false
    required: [study, runner, title, seed, runs, batch, runtime_min, timeout_s, params, variants]
    properties:
      study: {type: string}
      runner: {type: string}
      title: {type: string}
      seed: {type: integer, minimum: 0}
      runs: {$ref: "#/$defs/campaign_sizes"}
      batch: {$ref: "#/$defs/campaign_sizes"}
      runtime_min: {$ref: "#/$defs/campaign_sizes"}
      timeout_s: {type: number, exclusiveMinimum: 0}
      params: {type: object}
      variants:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
        additionalProperties: {type: object}
  campaign_sizes:
    type: object
    additionalProperties: false
    required: [small, full]
    properties:
      small: {type: integer, minimum: 1}
      full: {type: integer, minimum: 1}
  positive: {type: number, exclusiveMinimum: 0}
  point: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
  integrator:
    type: object
    additionalProperties: false
    required: [rtol, atol]
    properties:
      rtol: {$ref: "#/$defs/positive", description: relative tolerance of DOP853}
      atol: {$ref: "#/$defs/positive", description: absolute tolerance of DOP853}
  limits:
    type: array
    items: {$ref: "#/$defs/positive"}
    minItems: 2
    maxItems: 2
    description: prismatic link length limits [min, max] in m
  regulation:
    type: object
    additionalProperties: false
    required: [kind, n_segments, gain, gamma_m, duration_s, initial_lengths_m, initial_directions_deg,
               target_m, link_length_limits_m, samples, snapshot_times_s, overshoot_tolerance,
               excursion_threshold, large_overshoot_threshold, rate_fit_window, integrator]
    properties:
      kind: {const: regulation}
      n_segments: {type: integer, minimum: 1, description: number of segments N}
      gain: {$ref: "#/$defs/positive", description: controller gain K in 1/s (Eq. 2.5)}
      gamma_m: {$ref: "#/$defs/positive", description: gamma-ball radius in m}
      duration_s: {$ref: "#/$defs/positive", description: simulated time in s}
      initial_lengths_m: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
      initial_directions_deg: {type: array, items: {type: number}, minItems: 1}
      target_m: {$ref: "#/$defs/point", description: target tip position Gp_d in m}
      link_length_limits_m: {$ref: "#/$defs/limits"}
      samples: {type: integer, minimum: 2}
      snapshot_times_s: {type: array, items: {type: number, minimum: 0}}
      overshoot_tolerance: {$ref: "#/$defs/positive", description: passage beyond the final length / final length that counts as overshoot}
      excursion_threshold: {$ref: "#/$defs/positive", description: former excursion reading, reported only}
      large_overshoot_threshold: {$ref: "#/$defs/positive", description: an overshoot beyond this fraction of the final length is large (Sec. 2.1.4, issue 26)}
      rate_fit_window: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, maxItems: 2}
      integrator: {$ref: "#/$defs/integrator"}
  letters:
    type: object
    additionalProperties: false
    required: [origin_m, height_m, width_a_m, width_u_m, gap_m, crossbar_fraction]
    properties:
      origin_m: {$ref: "#/$defs/point"}
      height_m: {$ref: "#/$defs/positive"}
      width_a_m: {$ref: "#/$defs/positive"}
      width_u_m: {$ref: "#/$defs/positive"}
      gap_m: {$ref: "#/$defs/positive"}
      crossbar_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  tracking_fields: &tracking_fields
    kind: {enum: [tracking, spacing_study]}
    n_segments: {type: integer, minimum: 1}
    gain: {$ref: "#/$defs/positive", description: controller gain K in 1/s}
    gamma_m: {$ref: "#/$defs/positive"}
    total_length_m: {$ref: "#/$defs/positive"}
    initial_bend_deg: {type: number}
    spacing_m: {$ref: "#/$defs/positive", description: largest spacing of the points of P in m}
    letters: {$ref: "#/$defs/letters"}
    link_length_limits_m: {$ref: "#/$defs/limits"}
    samples_per_interval: {type: integer, minimum: 4}
    rmse_time_step_s: {$ref: "#/$defs/positive"}
    snapshot_count: {type: integer, minimum: 2}
    max_dwell_factor: {$ref: "#/$defs/positive"}
    integrator: {$ref: "#/$defs/integrator"}
  tracking:
    type: object
    additionalProperties: false
    required: &tracking_required [kind, n_segments, gain, gamma_m, total_length_m, initial_bend_deg, spacing_m,
               letters, link_length_limits_m, samples_per_interval, rmse_time_step_s, snapshot_count,
               max_dwell_factor, integrator]
    properties: *tracking_fields
  spacing_study:
    type: object
    additionalProperties: false
    required: [kind, n_segments, gain, gamma_m, total_length_m, initial_bend_deg, spacing_m,
               letters, link_length_limits_m, samples_per_interval, rmse_time_step_s, snapshot_count,
               max_dwell_factor, integrator, spacings_m]
    properties:
      <<: *tracking_fields
      spacings_m: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
  overshoot_sweep:
    type: object
    additionalProperties: false
    required: [kind, n_segments, gain_ratios, initial_lengths_m, initial_directions_deg, target_m, random_starts,
               seed, segment_length_m, length_variation, bend_max_deg, target_fraction, link_length_limits_m,
               horizon_decades, samples, overshoot_tolerance, integrator]
    properties:
      kind: {const: overshoot_sweep}
      n_segments: {type: integer, minimum: 2}
      gain_ratios: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1, description: K / lambda2 of the runs}
      initial_lengths_m: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
      initial_directions_deg: {type: array, items: {type: number}, minItems: 1}
      target_m: {$ref: "#/$defs/point"}
      random_starts: {type: integer, minimum: 0}
      seed: {type: integer}
      segment_length_m: {$ref: "#/$defs/positive"}
      length_variation: {type: number, minimum: 0, exclusiveMaximum: 1}
      bend_max_deg: {type: number, minimum: 0}
      target_fraction: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, maxItems: 2}
      link_length_limits_m: {$ref: "#/$defs/limits"}
      horizon_decades: {$ref: "#/$defs/positive"}
      samples: {type: integer, minimum: 20}
      overshoot_tolerance: {$ref: "#/$defs/positive"}
      integrator: {$ref: "#/$defs/integrator"}
  rate_sweep:
    type: object
    additionalProperties: false
    required: [kind, n_segments, gain_ratio_min, gain_ratio_max, gain_ratio_count, segment_length_m,
               length_variation, bend_per_segment_deg, seed, target_fraction, target_direction_deg,
               fit_window, horizon_decades, samples, integrator]
    properties:
      kind: {const: rate_sweep}
      n_segments: {type: array, items: {type: integer, minimum: 2}, minItems: 1}
      gain_ratio_min: {$ref: "#/$defs/positive"}
      gain_ratio_max: {$ref: "#/$defs/positive"}
      gain_ratio_count: {type: integer, minimum: 2}
      segment_length_m: {$ref: "#/$defs/positive"}
      length_variation: {type: number, minimum: 0, exclusiveMaximum: 1}
      bend_per_segment_deg: {type: number}
      seed: {type: integer}
      target_fraction: {$ref: "#/$defs/positive"}
      target_direction_deg: {type: number}
      fit_window: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, maxItems: 2}
      horizon_decades: {$ref: "#/$defs/positive"}
      samples: {type: integer, minimum: 20}
      integrator: {$ref: "#/$defs/integrator"}
  omni_common:
    type: object
    additionalProperties: false
    required: [robot, gains, design]
    properties:
      robot:
        type: object
        additionalProperties: false
        required: [mass_kg, wheel_distance_m, wheel_radius_m]
        properties:
          mass_kg: {$ref: "#/$defs/positive", description: robot mass m in kg}
          wheel_distance_m: {$ref: "#/$defs/positive", description: wheel distance d in m}
          wheel_radius_m: {$ref: "#/$defs/positive", description: wheel radius r in m}
      gains:
        type: object
        additionalProperties: false
        required: [classical_pose_gain, classical_twist_gain, hinf_eq_3_20]
        properties:
          classical_pose_gain: {$ref: "#/$defs/positive"}
          classical_twist_gain: {$ref: "#/$defs/positive"}
          hinf_eq_3_20:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: array, minItems: 6, maxItems: 6, items: {type: number}}
      design:
        type: object
        additionalProperties: false
        required: [backoff_factor, error_weight, control_weight, margin, p_floor, author_p_floor]
        properties:
          backoff_factor: {type: number, exclusiveMinimum: 1}
          error_weight: {$ref: "#/$defs/positive"}
          control_weight: {$ref: "#/$defs/positive"}
          margin: {$ref: "#/$defs/positive"}
          p_floor: {$ref: "#/$defs/positive"}
          author_p_floor: {$ref: "#/$defs/positive", description: "the author's script's Y >= eta I (eta = 0.1)"}
  omni_reading:
    type: object
    additionalProperties: false
    required: [mass_kg, feedforward, initial_state]
    properties:
      mass_kg: {$ref: "#/$defs/positive"}
      feedforward: {enum: [printed, mass]}
      initial_state: {enum: [origin, reference]}
  omni_tracking_fields: &omni_tracking_fields
    kind: {enum: [tracking, wheel_level]}
    robot: {}
    gains: {}
    design: {}
    reference: {enum: [circle, bowtie]}
    reading: {$ref: "#/$defs/omni_reading"}
    error_signal: {enum: ["true", measured]}
    window: {enum: [settled, second_cycle, last_cycle, on_trajectory]}
    settle_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
    duration_s: {$ref: "#/$defs/positive"}
    dt_s: {$ref: "#/$defs/positive"}
  omni_tracking:
    allOf: [{$ref: "#/$defs/omni_common_fields"}]
    type: object
    additionalProperties: false
    required: [kind, robot, gains, design, reference, reading, error_signal, window, settle_fraction, duration_s, dt_s]
    properties: *omni_tracking_fields
  omni_wheels:
    allOf: [{$ref: "#/$defs/omni_common_fields"}]
    type: object
    additionalProperties: false
    required: [kind, robot, gains, design, reference, reading, error_signal, window, settle_fraction, duration_s, dt_s,
               rtol, atol]
    properties:
      <<: *omni_tracking_fields
      rtol: {$ref: "#/$defs/positive"}
      atol: {$ref: "#/$defs/positive"}
  omni_lmi:
    allOf: [{$ref: "#/$defs/omni_common_fields"}]
    type: object
    additionalProperties: false
    required: [kind, robot, gains, design]
    properties:
      kind: {const: lmi}
      robot: {}
      gains: {}
      design: {}
  omni_readings:
    allOf: [{$ref: "#/$defs/omni_common_fields"}]
    type: object
    additionalProperties: false
    required: [kind, robot, gains, design, masses_kg, feedforwards, initial_states, error_signals, windows, primary,
               paper_maxima, settle_fraction, duration_s, dt_s]
    properties:
      kind: {const: readings}
      robot: {}
      gains: {}
      design: {}
      masses_kg: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
      feedforwards: {type: array, items: {enum: [printed, mass]}, minItems: 1}
      initial_states: {type: array, items: {enum: [origin, reference]}, minItems: 1}
      error_signals: {type: array, items: {enum: ["true", measured]}, minItems: 1}
      windows: {type: array, items: {enum: [settled, second_cycle, last_cycle, on_trajectory]}, minItems: 1}
      settle_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      primary:
        type: object
        additionalProperties: false
        required: [mass_kg, feedforward, initial_state, error_signal, window]
        properties:
          mass_kg: {$ref: "#/$defs/positive"}
          feedforward: {enum: [printed, mass]}
          initial_state: {enum: [origin, reference]}
          error_signal: {enum: ["true", measured]}
          window: {enum: [settled, second_cycle, last_cycle, on_trajectory]}
      paper_maxima: {type: object, additionalProperties: {$ref: "#/$defs/positive"}}
      duration_s: {$ref: "#/$defs/positive"}
      dt_s: {$ref: "#/$defs/positive"}
  omni_common_fields:
    description: robot, gains and design of the omni study, validated once here
    properties:
      robot: {$ref: "#/$defs/omni_common/properties/robot"}
      gains: {$ref: "#/$defs/omni_common/properties/gains"}
      design: {$ref: "#/$defs/omni_common/properties/design"}
  uav_gains:
    type: object
    description: dissertation law {m, k1, lam, k2, a} (Eq. 3.114-3.118) or the script's {m, k1, k2, k3, a}
    additionalProperties: false
    properties:
      m: {$ref: "#/$defs/positive", description: UAV mass in kg (Eq. 3.114)}
      k1: {$ref: "#/$defs/positive", description: K1 = k1 I (Eq. 3.116)}
      lam: {$ref: "#/$defs/positive", description: Lambda = lam I in s (Eq. 3.117)}
      k2: {$ref: "#/$defs/positive", description: K2 = k2 I (Eq. 3.116), or the script's derivative gain}
      k3: {$ref: "#/$defs/positive", description: the script's potential gain}
      a: {$ref: "#/$defs/positive", description: potential constant in m^2 (Eq. 3.115)}
    oneOf:
      - required: [m, k1, lam, k2, a]
        not: {required: [k3]}
      - required: [m, k1, k2, k3, a]
        not: {required: [lam]}
  uav_target:
    type: object
    additionalProperties: false
    required: [start, speed_mps, segments]
    properties:
      start: {type: array, items: {type: number}, minItems: 3, maxItems: 3, description: "[x m, y m, heading deg]"}
      speed_mps: {$ref: "#/$defs/positive"}
      segments:
        type: array
        minItems: 1
        items: {type: array, items: {type: number}, minItems: 2, maxItems: 2, description: "[duration s, omega deg/s]"}
  uav_tracking_fields: &uav_tracking_fields
    kind: {enum: [tracking, failure_sweep]}
    law: {enum: [dissertation, script]}
    gains: {$ref: "#/$defs/uav_gains"}
    duration_s: {$ref: "#/$defs/positive"}
    takeoff_s: {$ref: "#/$defs/positive"}
    altitude_m: {$ref: "#/$defs/positive"}
    altitude_mode:
      enum: [level, free]
      description: "level: the exact solution of Eq. 3.119 on its invariant plane (one common altitude and vertical
        velocity); free: each UAV's z integrated by Eq. 3.116 in R^3 (the level formation of 4+ UAVs is a saddle there)"
    gravity_mps2: {$ref: "#/$defs/positive"}
    initial_positions_m: {type: array, minItems: 1, items: {$ref: "#/$defs/point"}}
    target: {$ref: "#/$defs/uav_target"}
    failures:
      type: array
      items:
        type: object
        additionalProperties: false
        required: [uav, time_s]
        properties:
          uav: {type: integer, minimum: 1}
          time_s: {type: number}
    sample_dt_s: {$ref: "#/$defs/positive"}
    reconvergence_tolerance_m: {$ref: "#/$defs/positive"}
    settle_window_s: {$ref: "#/$defs/positive"}
    integrator: {$ref: "#/$defs/integrator"}
  uav_tracking:
    type: object
    additionalProperties: false
    required: [kind, law, gains, duration_s, takeoff_s, altitude_m, altitude_mode, gravity_mps2, initial_positions_m,
               target, failures, sample_dt_s, reconvergence_tolerance_m, settle_window_s, integrator]
    properties: *uav_tracking_fields
  uav_failure_sweep:
    type: object
    additionalProperties: false
    required: [kind, law, gains, duration_s, takeoff_s, altitude_m, altitude_mode, gravity_mps2, initial_positions_m,
               target, failures, sample_dt_s, reconvergence_tolerance_m, settle_window_s, integrator, n_uavs, seeds,
               failure_window_s, min_failure_gap_s, start_box_m, min_start_distance_m]
    properties:
      <<: *uav_tracking_fields
      n_uavs: {type: array, minItems: 1, items: {type: integer, minimum: 3}}
      seeds: {type: array, minItems: 1, items: {type: integer}}
      failure_window_s: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
      min_failure_gap_s: {$ref: "#/$defs/positive"}
      start_box_m: {$ref: "#/$defs/positive"}
      min_start_distance_m: {$ref: "#/$defs/positive"}
  uav_author_replay:
    description: The author's tracking script replayed without ROS (mamp.uav.author); switches default to the script.
    type: object
    additionalProperties: false
    required: [kind, gains, dt_s, t_final_s, wall_s_per_step, altitude_m, initial_positions_m, target_start,
               target_speed_mps, target_turn_radps, integration, potential_weight, pair_drop, update_params]
    properties:
      kind: {const: author_replay}
      gains:
        type: object
        additionalProperties: false
        required: [m, k1, k2, k3, a]
        properties:
          m: {$ref: "#/$defs/positive"}
          k1: {$ref: "#/$defs/positive"}
          k2: {$ref: "#/$defs/positive"}
          k3: {$ref: "#/$defs/positive"}
          a: {$ref: "#/$defs/positive"}
      dt_s: {$ref: "#/$defs/positive"}
      t_final_s: {$ref: "#/$defs/positive"}
      wall_s_per_step: {$ref: "#/$defs/positive"}
      altitude_m: {$ref: "#/$defs/positive"}
      initial_positions_m:
        type: array
        minItems: 2
        items: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
      target_start: {type: array, items: {type: number}, minItems: 3, maxItems: 3}
      target_speed_mps: {$ref: "#/$defs/positive"}
      target_turn_radps: {type: number}
      integration: {enum: [unit_mass, mass]}
      potential_weight: {enum: [sqrt_a, a]}
      pair_drop: {enum: [first_far_pair, none]}
      update_params: {enum: [skipped]}
  q_author_avoidance:
    description: The author's ObstacleAvoidance_multiplestartpoints.m replayed (mamp.quaternion.author); the script's values.
    type: object
    additionalProperties: false
    required: [kind, arena_centre_m, arena_radius_m, circles, ellipses, k, kr, kq, dt_s, duration_s, starts, contact_m,
               rho_tolerance_m]
    properties:
      kind: {const: author_avoidance}
      arena_centre_m: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
      arena_radius_m: {$ref: "#/$defs/positive"}
      circles: {type: array, items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}}
      ellipses: {type: array, items: {type: array, items: {type: number}, minItems: 4, maxItems: 4}}
      k: {type: integer, minimum: 1}
      kr: {$ref: "#/$defs/positive"}
      kq: {$ref: "#/$defs/positive"}
      dt_s: {$ref: "#/$defs/positive"}
      duration_s: {$ref: "#/$defs/positive"}
      starts: {type: array, minItems: 1, items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}}
      contact_m: {$ref: "#/$defs/positive"}
      rho_tolerance_m: {$ref: "#/$defs/positive"}
  q_portrait:
    type: object
    additionalProperties: false
    required: [kind, k_v, k_w, rho0_m, beta0_over_pi, duration_s, samples, beta_tolerance_rad, rho_tolerance_m,
               integrator]
    properties:
      kind: {const: portrait}
      k_v: {type: number, description: gain k_v in 1/s (Eq. 3.28)}
      k_w: {type: number, description: gain k_omega in 1/s (Eq. 3.28)}
      rho0_m: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
      beta0_over_pi: {type: array, items: {type: number}, minItems: 1}
      duration_s: {$ref: "#/$defs/positive"}
      samples: {type: integer, minimum: 2}
      beta_tolerance_rad: {$ref: "#/$defs/positive"}
      rho_tolerance_m: {$ref: "#/$defs/positive"}
      integrator: {$ref: "#/$defs/integrator"}
  q_case:
    type: object
    additionalProperties: false
    required: [label, x_m, y_m, theta_deg, k_v, k_w]
    properties:
      label: {type: string}
      x_m: {type: number}
      y_m: {type: number}
      theta_deg: {type: number}
      k_v: {type: number}
      k_w: {type: number}
  q_position:
    type: object
    additionalProperties: false
    required: [kind, cases, duration_s, samples, rho_tolerance_m, divergence_factor, beta_monotone_tolerance_rad,
               integrator]
    properties:
      kind: {const: position}
      cases: {type: array, items: {$ref: "#/$defs/q_case"}, minItems: 1}
      duration_s: {$ref: "#/$defs/positive"}
      samples: {type: integer, minimum: 2}
      rho_tolerance_m: {$ref: "#/$defs/positive"}
      divergence_factor: {$ref: "#/$defs/positive"}
      beta_monotone_tolerance_rad: {$ref: "#/$defs/positive"}
      integrator: {$ref: "#/$defs/integrator"}
  q_field:
    type: object
    additionalProperties: false
    required: [type, obstacles, boundary_radius_m, kappa, attraction, repulsion, influence_m]
    properties:
      type: {enum: [navigation, attractive_repulsive]}
      obstacles:
        type: array
        items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}
        description: circular obstacles [cx, cy, r] in m
      boundary_radius_m: {oneOf: [{$ref: "#/$defs/positive"}, {type: "null"}]}
      kappa: {$ref: "#/$defs/positive"}
      attraction: {$ref: "#/$defs/positive"}
      repulsion: {$ref: "#/$defs/positive"}
      influence_m: {$ref: "#/$defs/positive"}
  q_avoidance:
    type: object
    additionalProperties: false
    required: [kind, field, reading, k_v, k_w, require_theorem_gains, starts, random_starts, random_radius_m,
               random_margin_m, seed, duration_s, samples, rho_tolerance_m, contact_m, integrator]
    properties:
      kind: {const: avoidance}
      field: {$ref: "#/$defs/q_field"}
      reading: {enum: [polar, gradient]}
      k_v: {type: number}
      k_w: {type: number}
      require_theorem_gains: {type: boolean}
      starts: {type: array, items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}}
      random_starts: {type: integer, minimum: 0}
      random_radius_m: {$ref: "#/$defs/positive"}
      random_margin_m: {type: number, minimum: 0}
      seed: {type: integer}
      duration_s: {$ref: "#/$defs/positive"}
      samples: {type: integer, minimum: 2}
      rho_tolerance_m: {$ref: "#/$defs/positive"}
      contact_m: {$ref: "#/$defs/positive", description: clearance in m that counts as a collision}
      integrator: {$ref: "#/$defs/integrator"}
  octopus_tracking_fields: &octopus_tracking_fields
    kind: {enum: [tracking, sweep]}
    trajectory: {enum: [line, ellipse, sinusoid, reach, fetch], description: reference of Eq. 2.63-2.67}
    n_segments: {type: integer, minimum: 1, description: number of segments N}
    base_radius_m: {$ref: "#/$defs/positive", description: base radius of the arm in m}
    initial_length_m: {$ref: "#/$defs/positive", description: initial length of the arm in m}
    alpha: {type: number, exclusiveMinimum: 0, maximum: 1, description: alpha of Eq. 2.42 (interpreted by alpha_reading)}
    alpha_reading: {$ref: "#/$defs/octopus_alpha_reading"}
    gain: {$ref: "#/$defs/positive", description: controller gain K in 1/s (Eq. 2.54)}
    n_points: {type: integer, minimum: 2, description: m points of P (Eq. 2.57)}
    gamma_m: {$ref: "#/$defs/positive", description: gamma-ball radius in m}
    max_dwell_factor: {$ref: "#/$defs/positive"}
    samples_per_interval: {type: integer, minimum: 2}
    snapshot_count: {type: integer, minimum: 2}
    rmse_step_m: {$ref: "#/$defs/positive"}
    rmse_reference: {enum: [polyline, curve], description: "RMSE against the polyline of the m points of P (primary, errata) or the curve of Eq. 2.63-2.67"}
    redundancy: {$ref: "#/$defs/octopus_redundancy"}
    weight_exponent: {$ref: "#/$defs/positive", description: "p of the weights max(1, (h0 / h)^p) of weighted_least_norm"}
    integrator: {$ref: "#/$defs/integrator"}
  octopus_tracking:
    type: object
    additionalProperties: false
    required: [kind, trajectory, n_segments, base_radius_m, initial_length_m, alpha, alpha_reading, gain, n_points, gamma_m,
               max_dwell_factor, samples_per_interval, snapshot_count, rmse_step_m, integrator]
    properties: *octopus_tracking_fields
  octopus_sweep:
    type: object
    additionalProperties: false
    required: [kind, trajectory, n_segments, base_radius_m, initial_length_m, alpha, alpha_reading, gain, n_points, gamma_m,
               max_dwell_factor, samples_per_interval, snapshot_count, rmse_step_m, integrator, n_segments_list,
               readings, trajectories, effective_rmse_percent]
    properties:
      <<: *octopus_tracking_fields
      n_segments_list: {type: array, items: {type: integer, minimum: 1}, minItems: 1}
      readings:
        type: array
        minItems: 1
        description: (alpha_reading, alpha) pairs; the first is the reading of the claims
        items:
          type: object
          additionalProperties: false
          required: [alpha_reading, alpha]
          properties:
            alpha_reading: {$ref: "#/$defs/octopus_alpha_reading"}
            alpha: {type: number, exclusiveMinimum: 0, maximum: 1}
      trajectories: {type: array, items: {enum: [line, ellipse, sinusoid, reach, fetch]}, minItems: 1}
      effective_rmse_percent: {$ref: "#/$defs/positive"}
  octopus_timing:
    type: object
    additionalProperties: false
    required: [kind, n_segments_list, repeats, calls_per_sample, large_n, large_repeats, bend_deg, seed, gain,
               base_radius_m, initial_length_m, alpha, alpha_reading]
    properties:
      kind: {const: timing}
      n_segments_list: {type: array, items: {type: integer, minimum: 1}, minItems: 1}
      repeats: {type: integer, minimum: 3}
      calls_per_sample: {type: integer, minimum: 1}
      large_n: {type: integer, minimum: 1}
      large_repeats: {type: integer, minimum: 3}
      bend_deg: {type: number}
      seed: {type: integer}
      gain: {$ref: "#/$defs/positive"}
      base_radius_m: {$ref: "#/$defs/positive"}
      initial_length_m: {$ref: "#/$defs/positive"}
      alpha: {type: number, exclusiveMinimum: 0, maximum: 1}
      alpha_reading: {$ref: "#/$defs/octopus_alpha_reading"}
      redundancy: {$ref: "#/$defs/octopus_redundancy"}
      weight_exponent: {$ref: "#/$defs/positive"}
  octopus_redundancy:
    enum: [least_norm, weighted_least_norm]
    description: "redundancy resolution: least_norm is Eq. 2.54; weighted_least_norm the limit-aware alternative (errata, not in the dissertation)"
  octopus_alpha_reading:
    enum: [per_segment, arm_taper]
    description: "reading of alpha = 0.095 (errata): per_segment, r_b,i / r_a,i of every segment (primary); arm_taper, tip / base radius of the arm"
  nmpc_pose_poses:
    type: array
    minItems: 1
    items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}
    description: one [x (m), y (m), theta (rad)] per robot
  nmpc_pose_pose:
    type: object
    additionalProperties: false
    required: [kind, starts, goals, ts_s, horizon, q_diag, r_diag, v_max_mps, w_max_radps, xy_bound_m, d_min_m,
               max_duration_s, stop_state_norm, goal_position_tolerance_m, plant, odometry_noise_std, seed, solver,
               shooting, prediction, terminal_weight, soft_distance_weight, stall_window_s,
               stall_motion_m, d_min_margin_m]
    properties:
      kind: {const: pose}
      starts: {$ref: "#/$defs/nmpc_pose_poses"}
      goals: {$ref: "#/$defs/nmpc_pose_poses"}
      ts_s: {$ref: "#/$defs/positive", description: sampling time Ts (Table 3.1)}
      horizon: {type: integer, minimum: 1, description: prediction horizon Np (Table 3.1)}
      q_diag: {type: array, items: {type: number, minimum: 0}, minItems: 3, maxItems: 3, description: Q of Eq. 3.79}
      r_diag: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, maxItems: 2, description: R of Eq. 3.79}
      v_max_mps: {$ref: "#/$defs/positive"}
      w_max_radps: {$ref: "#/$defs/positive"}
      xy_bound_m: {$ref: "#/$defs/positive"}
      d_min_m: {$ref: "#/$defs/positive", description: d_min of Eq. 3.68}
      max_duration_s: {$ref: "#/$defs/positive"}
      stop_state_norm: {$ref: "#/$defs/positive", description: delta of Algorithm 1}
      goal_position_tolerance_m: {$ref: "#/$defs/positive"}
      plant: {enum: [exact, rk4]}
      odometry_noise_std: {type: array, items: {type: number, minimum: 0}, minItems: 3, maxItems: 3}
      seed: {type: integer}
      solver: {$ref: "#/$defs/nmpc_pose_solver"}
      shooting: {enum: [multiple, single]}
      prediction: {enum: [euler, exact], description: "prediction model: Euler (Eq. 3.57) or the exact step (alternative)"}
      terminal_weight: {type: number, minimum: 0, description: "0: no terminal cost (Eq. 3.67); > 0: P = w Q on X(N)"}
      soft_distance_weight: {type: number, minimum: 0, description: "0: hard Eq. 3.68 rows; > 0: exact L1 penalty weight"}
      stall_window_s: {type: number, minimum: 0, description: "0: off; > 0: stall detector window [s]"}
      stall_motion_m: {$ref: "#/$defs/positive", description: "stall detector: no motion = within this distance [m]"}
      d_min_margin_m: {type: number, minimum: 0, description: "the NLP keeps measured positions d_min + margin apart [m]"}
  nmpc_pose_author:
    type: object
    additionalProperties: false
    required: [kind, script, distance_stages, heading, on_failure, guess, compare_reference, starts, goals, ts_s,
               horizon, q_diag, r_diag, v_max_mps, w_max_radps, xy_bound_m, d_min_m, max_duration_s, stop_state_norm,
               goal_position_tolerance_m, plant, odometry_noise_std, seed, solver, shooting, prediction,
               terminal_weight, soft_distance_weight, stall_window_s, stall_motion_m, d_min_margin_m]
    properties:
      kind: {const: author}
      script: {type: string, description: "the replayed file of the author's repository"}
      distance_stages: {enum: [current, next], description: "current: the script's rows on X(0)..X(N-1); next: Eq. 3.69's X(1)..X(N)"}
      heading: {enum: [arcsin, continuous], description: "arcsin: the script's 2 arcsin(qz) compared unwrapped; continuous: the plant's heading"}
      on_failure: {enum: [iterate, fallback], description: "iterate: the script applies a failed solve's iterate; fallback: the engine's"}
      guess: {enum: [script, measured], description: "script: shifted guess X(1..N), X(N-1); measured: Algorithm 3 as the engine"}
      compare_reference: {type: boolean, description: "also run our reference configuration on the same problem"}
      starts: {$ref: "#/$defs/nmpc_pose_pose/properties/starts"}
      goals: {$ref: "#/$defs/nmpc_pose_pose/properties/goals"}
      ts_s: {$ref: "#/$defs/nmpc_pose_pose/properties/ts_s"}
      horizon: {$ref: "#/$defs/nmpc_pose_pose/properties/horizon"}
      q_diag: {$ref: "#/$defs/nmpc_pose_pose/properties/q_diag"}
      r_diag: {$ref: "#/$defs/nmpc_pose_pose/properties/r_diag"}
      v_max_mps: {$ref: "#/$defs/positive"}
      w_max_radps: {$ref: "#/$defs/positive"}
      xy_bound_m: {$ref: "#/$defs/positive"}
      d_min_m: {$ref: "#/$defs/positive"}
      max_duration_s: {$ref: "#/$defs/positive"}
      stop_state_norm: {$ref: "#/$defs/positive"}
      goal_position_tolerance_m: {$ref: "#/$defs/positive"}
      plant: {enum: [exact, rk4]}
      odometry_noise_std: {$ref: "#/$defs/nmpc_pose_pose/properties/odometry_noise_std"}
      seed: {type: integer}
      solver: {const: reference, description: "the scripts' IPOPT options are Algorithm 1's"}
      shooting: {const: multiple}
      prediction: {const: euler}
      terminal_weight: {const: 0.0}
      soft_distance_weight: {const: 0.0}
      stall_window_s: {const: 0.0}
      stall_motion_m: {$ref: "#/$defs/positive"}
      d_min_margin_m: {const: 0.0}
  nmpc_pose_solver:
    enum: [reference, tuned, rti, sqp2]
    description: "IPOPT with Algorithm 1's options, tuned IPOPT, Gauss-Newton SQP with HPIPM (1 or 2 QPs per sample)"
  nmpc_pose_configurations:
    type: array
    minItems: 1
    uniqueItems: true
    items: {$ref: "#/$defs/nmpc_pose_solver"}
  nmpc_pose_cases:
    type: object
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/nmpc_pose_pose"}
  nmpc_pose_shooting:
    type: object
    additionalProperties: false
    required: [kind, steps, cases]
    properties:
      kind: {const: shooting}
      steps: {type: integer, minimum: 3}
      cases: {$ref: "#/$defs/nmpc_pose_cases"}
  nmpc_pose_timing:
    type: object
    additionalProperties: false
    required: [kind, repeats, cpu_fraction, mu_init, configurations, cases]
    properties:
      kind: {const: timing}
      configurations: {$ref: "#/$defs/nmpc_pose_configurations"}
      repeats: {type: integer, minimum: 1}
      cpu_fraction: {$ref: "#/$defs/positive"}
      mu_init: {$ref: "#/$defs/positive"}
      cases: {$ref: "#/$defs/nmpc_pose_cases"}
  nmpc_pose_scale:
    type: object
    additionalProperties: false
    required: [kind, base, layouts, robot_counts, seeds, radius_m, max_duration_s, cpu_fraction, configurations,
               readings, budget, full_sweep, target_max_robots]
    properties:
      kind: {const: scale}
      configurations: {type: array, minItems: 1, uniqueItems: true, items: {type: string}}
      cpu_fraction: {$ref: "#/$defs/positive"}
      base: {$ref: "#/$defs/nmpc_pose_pose"}
      layouts: {type: array, minItems: 1, uniqueItems: true, items: {enum: [random, circle]}}
      robot_counts: {type: array, minItems: 1, items: {type: integer, minimum: 2}}
      seeds: {type: array, minItems: 1, items: {type: integer}}
      radius_m: {$ref: "#/$defs/positive"}
      max_duration_s: {$ref: "#/$defs/positive"}
      readings:
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          required: [solver]
          properties:
            solver: {enum: [reference, tuned, rti, sqp2]}
            prediction: {enum: [euler, exact]}
            terminal_weight: {type: number, minimum: 0}
      budget:
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          required: [all_seeds_up_to_m, up_to_m]
          properties:
            all_seeds_up_to_m: {type: integer, minimum: 1}
            up_to_m: {type: integer, minimum: 1}
      full_sweep: {type: boolean}
      target_max_robots: {type: integer, minimum: 1}
  nmpc_pose_distributed:
    type: object
    additionalProperties: false
    required: [kind, base, layout, robot_counts, full_sweep, full_robot_counts, reported_robot_counts, seeds, radius_m,
               max_duration_s,
               coordination, rounds, max_neighbours, robot_solver, robot_max_iter, cpu_fraction, stall_window_s,
               stall_hold_s, detour_m, target_max_robots]
    properties:
      kind: {const: distributed}
      base: {$ref: "#/$defs/nmpc_pose_pose"}
      layout: {enum: [random, circle]}
      robot_counts: {type: array, minItems: 1, items: {type: integer, minimum: 1}}
      full_sweep: {type: boolean}
      full_robot_counts: {type: array, minItems: 1, items: {type: integer, minimum: 1}}
      reported_robot_counts: {type: array, items: {type: integer, minimum: 1}}
      seeds: {type: array, minItems: 1, items: {type: integer}}
      radius_m: {$ref: "#/$defs/positive"}
      max_duration_s: {$ref: "#/$defs/positive"}
      coordination: {enum: [sequential, jacobi]}
      rounds: {type: integer, minimum: 1}
      max_neighbours: {type: integer, minimum: 1}
      robot_solver: {enum: [reference, tuned, fatrop]}
      robot_max_iter: {type: integer, minimum: 1}
      cpu_fraction: {$ref: "#/$defs/positive"}
      stall_window_s: {$ref: "#/$defs/positive"}
      stall_hold_s: {$ref: "#/$defs/positive"}
      detour_m: {$ref: "#/$defs/positive"}
      target_max_robots: {type: integer, minimum: 1}
  nmpc_cbf_path:
    type: object
    additionalProperties: false
    required: [origin, heading_rad, speed_mps, changes]
    properties:
      origin: {$ref: "#/$defs/point", description: the axle's desired position at t = 0 in m}
      heading_rad: {type: number, description: direction of travel of the lane in rad}
      speed_mps: {type: number, description: forward speed along the lane in m/s}
      changes:
        type: array
        description: lane changes [t_start_s, duration_s, shift_m] (quintic smoothstep, shift to the left)
        items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}
  nmpc_cbf_track:
    type: object
    additionalProperties: false
    required: [kind, layout, paths, start_lateral_m, path_duration_s, hold_s, obstacles, robot_radius_m, offset_a_m,
               ts_s, horizon, q_diag, r_diag, v_min_mps, v_max_mps, w_max_radps, xy_bound_m, constraint, form, beta,
               plant, prediction, solver, cpu_fraction, substeps, tracking_tolerance_m, settle_window_s,
               end_tolerance_m]
    properties:
      kind: {enum: [track, layout]}
      layout: {enum: [intersection_cross, lane_merging, lane_changing]}
      paths: {type: array, minItems: 1, items: {$ref: "#/$defs/nmpc_cbf_path"}}
      start_lateral_m: {type: array, items: {type: number}, description: per robot, start offset left of its desired start in m}
      path_duration_s: {type: number, description: time the desired trajectories move in s}
      hold_s: {type: number, description: time they then hold the end pose in s}
      obstacles:
        type: array
        description: static circular obstacles [x, y, radius] in m
        items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}
      robot_radius_m: {type: number, description: r_i of Eq. 3.87 in m}
      offset_a_m: {type: number, description: a of Eq. 3.94 in m (checked > 0 by the settings)}
      ts_s: {type: number}
      horizon: {type: integer}
      q_diag: {type: array, items: {type: number}, minItems: 3, maxItems: 3}
      r_diag: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
      v_min_mps: {type: number}
      v_max_mps: {type: number}
      w_max_radps: {type: number}
      xy_bound_m: {type: number}
      constraint: {enum: [cbc, distance]}
      form: {enum: [continuous, discrete]}
      beta: {type: number, description: gamma(h) = beta h (checked by the settings, beta > 0; < 1 for the discrete form)}
      plant: {enum: [exact, rk4]}
      prediction: {enum: [euler, exact]}
      solver: {enum: [reference, tuned]}
      cpu_fraction: {type: number}
      substeps: {type: integer}
      tracking_tolerance_m: {type: number}
      settle_window_s: {type: number}
      end_tolerance_m: {type: number}
  nmpc_lbf_author:
    description: The author's nmpc_lbf.py replayed without ROS and Keras (mamp.nmpc_lbf.author); switches default to the script.
    type: object
    additionalProperties: false
    required: [kind, script, starts, goals, obstacles, robot_radius_m, ts_s, horizon, cbc_steps, beta, q_diag, qf_diag,
               r_diag, terminal_weight, v_max_mps, w_max_radps, xy_bound_m, theta_bound_rad, lidar_rays, lidar_range_m,
               margin_m, initial_samples, n_samples, safe_test, empty_rays, ray_angles, hidden, output, learning_rate,
               adam_epsilon, initial_epochs, epochs_per_step, dtype, ipopt_max_iter, hessian, on_failure, guess,
               state_delay, heading, stop_tolerance, goal_tolerance_m, max_duration_s, seed, substeps, heldout_points,
               delta_m]
    properties:
      kind: {const: author}
      script: {type: string}
      starts: {type: array, minItems: 1, items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}}
      goals: {type: array, minItems: 1, items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}}
      obstacles: {type: array, items: {type: array, items: {type: number}, minItems: 5, maxItems: 5}}
      robot_radius_m: {$ref: "#/$defs/positive"}
      ts_s: {$ref: "#/$defs/positive"}
      horizon: {type: integer, minimum: 1}
      cbc_steps: {type: integer, minimum: 1}
      beta: {$ref: "#/$defs/positive"}
      q_diag: {type: array, items: {type: number, minimum: 0}, minItems: 3, maxItems: 3}
      qf_diag: {type: array, items: {type: number, minimum: 0}, minItems: 3, maxItems: 3}
      r_diag: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, maxItems: 2}
      terminal_weight: {enum: [as_published, fixed]}
      v_max_mps: {$ref: "#/$defs/positive"}
      w_max_radps: {$ref: "#/$defs/positive"}
      xy_bound_m: {$ref: "#/$defs/positive"}
      theta_bound_rad: {$ref: "#/$defs/positive"}
      lidar_rays: {type: integer, minimum: 2}
      lidar_range_m: {$ref: "#/$defs/positive"}
      margin_m: {$ref: "#/$defs/positive"}
      initial_samples: {type: integer, minimum: 2}
      n_samples: {type: integer, minimum: 2}
      safe_test: {enum: [as_published, either_side]}
      empty_rays: {enum: [at_range, dropped]}
      ray_angles: {enum: [linspace, scan]}
      hidden: {type: array, minItems: 1, items: {type: integer, minimum: 1}}
      output: {enum: [tanh, affine]}
      learning_rate: {$ref: "#/$defs/positive"}
      adam_epsilon: {$ref: "#/$defs/positive"}
      initial_epochs: {type: integer, minimum: 0}
      epochs_per_step: {type: integer, minimum: 1}
      dtype: {enum: [float32, float64]}
      ipopt_max_iter: {type: integer, minimum: 1}
      hessian: {enum: [exact, limited-memory]}
      on_failure: {enum: [iterate, fallback]}
      guess: {enum: [script, measured]}
      state_delay: {enum: [previous, current]}
      heading: {enum: [arcsin, continuous]}
      stop_tolerance: {$ref: "#/$defs/positive"}
      goal_tolerance_m: {$ref: "#/$defs/positive"}
      max_duration_s: {$ref: "#/$defs/positive"}
      seed: {type: integer, minimum: 0}
      substeps: {type: integer, minimum: 1}
      heldout_points: {type: integer, minimum: 1}
      delta_m: {$ref: "#/$defs/positive"}
  nmpc_lbf_run:
    type: object
    additionalProperties: false
    required: [kind, starts, goals, obstacles, ts_s, horizon, cbc_steps, cbc_form, q_diag, r_diag, v_min_mps, v_max_mps,
               w_max_radps, xy_bound_m, offset_m, robot_radius_m, beta, lidar_rays, lidar_range_m, lidar_noise_std_m,
               n_samples, delta_m, label, sampling, band_half_width_m, hidden, learning_rate, epochs_per_step,
               initial_epochs, batch_size, dtype, goal_tolerance_m, max_duration_s, plant, seed, heldout_points,
               substeps, snapshot_every, baseline]
    properties:
      kind: {const: lbf}
      starts: {type: array, minItems: 1, items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}}
      goals: {type: array, minItems: 1, items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}}
      obstacles: {type: array, items: {type: array, items: {type: number}, minItems: 5, maxItems: 5},
                  description: "[x, y, r, vx, vy] per obstacle"}
      ts_s: {$ref: "#/$defs/positive", description: sampling time Ts (Sec. 3.5.2)}
      horizon: {type: integer, minimum: 1, description: prediction horizon Np (Sec. 3.5.2)}
      cbc_steps: {type: [integer, "null"], minimum: 1, description: CBC on the first steps only (null = all)}
      cbc_form: {enum: [continuous, discrete]}
      q_diag: {type: array, items: {type: number, minimum: 0}, minItems: 3, maxItems: 3}
      r_diag: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 2, maxItems: 2}
      v_min_mps: {type: number}
      v_max_mps: {$ref: "#/$defs/positive"}
      w_max_radps: {$ref: "#/$defs/positive"}
      xy_bound_m: {$ref: "#/$defs/positive"}
      offset_m: {$ref: "#/$defs/positive", description: a of Eq. 3.94}
      robot_radius_m: {$ref: "#/$defs/positive"}
      beta: {type: number, description: gamma(h) = beta h (must be > 0)}
      lidar_rays: {type: integer, description: number of rays R (must be >= 1)}
      lidar_range_m: {$ref: "#/$defs/positive", description: d_max}
      lidar_noise_std_m: {type: number, minimum: 0}
      n_samples: {type: integer, minimum: 1, description: S samples per ray}
      delta_m: {$ref: "#/$defs/positive", description: delta of Eq. 3.101 (the script's margin for its label)}
      label: {enum: [eq_3_101, script, nearest_return]}
      sampling: {enum: [full, band]}
      band_half_width_m: {$ref: "#/$defs/positive"}
      hidden: {type: array, minItems: 1, items: {type: integer, minimum: 1}}
      learning_rate: {$ref: "#/$defs/positive"}
      epochs_per_step: {type: integer, minimum: 1}
      initial_epochs: {type: integer, minimum: 0}
      batch_size: {type: [integer, "null"], minimum: 1}
      dtype: {enum: [float32, float64]}
      goal_tolerance_m: {$ref: "#/$defs/positive", description: e_ref of Algorithm 6}
      max_duration_s: {$ref: "#/$defs/positive"}
      plant: {enum: [exact, rk4]}
      seed: {type: integer, minimum: 0}
      heldout_points: {type: integer, minimum: 1}
      substeps: {type: integer, minimum: 1}
      snapshot_every: {type: integer, minimum: 1}
      baseline: {type: boolean}
