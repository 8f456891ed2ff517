$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the mamp pipeline. Every key is required; unknown keys are errors.
type: object
additionalProperties: false
required: [consensus, octopus]
properties:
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
            kind: {enum: [regulation, tracking, spacing_study, rate_sweep]}
          allOf:
            - if: {properties: {kind: {const: regulation}}}
              then: {$ref: "#/$defs/regulation"}
            - if: {properties: {kind: {const: tracking}}}
              then: {$ref: "#/$defs/tracking"}
            - if: {properties: {kind: {const: spacing_study}}}
              then: {$ref: "#/$defs/spacing_study"}
            - if: {properties: {kind: {const: rate_sweep}}}
              then: {$ref: "#/$defs/rate_sweep"}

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

$defs:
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
               target_m, link_length_limits_m, samples, snapshot_times_s, overshoot_threshold, integrator]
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
      overshoot_threshold: {$ref: "#/$defs/positive"}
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
  octopus_tracking_fields: &octopus_tracking_fields
    kind: {enum: [tracking, sweep]}
    trajectory: {enum: [line, ellipse, sinusoid, reach, fetch], description: reference of Eq. 2.63-2.67}
    n_segments: {type: integer, minimum: 1, description: number of segments N}
    base_radius_m: {$ref: "#/$defs/positive", description: base radius of the arm in m}
    initial_length_m: {$ref: "#/$defs/positive", description: initial length of the arm in m}
    taper_ratio: {type: number, exclusiveMinimum: 0, maximum: 1, description: tip / base radius (alpha reading)}
    gain: {$ref: "#/$defs/positive", description: controller gain K in 1/s (Eq. 2.54)}
    n_points: {type: integer, minimum: 2, description: m points of P (Eq. 2.57)}
    gamma_m: {$ref: "#/$defs/positive", description: gamma-ball radius in m}
    max_dwell_factor: {$ref: "#/$defs/positive"}
    samples_per_interval: {type: integer, minimum: 2}
    snapshot_count: {type: integer, minimum: 2}
    rmse_step_m: {$ref: "#/$defs/positive"}
    integrator: {$ref: "#/$defs/integrator"}
  octopus_tracking:
    type: object
    additionalProperties: false
    required: [kind, trajectory, n_segments, base_radius_m, initial_length_m, taper_ratio, gain, n_points, gamma_m,
               max_dwell_factor, samples_per_interval, snapshot_count, rmse_step_m, integrator]
    properties: *octopus_tracking_fields
  octopus_sweep:
    type: object
    additionalProperties: false
    required: [kind, trajectory, n_segments, base_radius_m, initial_length_m, taper_ratio, gain, n_points, gamma_m,
               max_dwell_factor, samples_per_interval, snapshot_count, rmse_step_m, integrator, n_segments_list,
               taper_ratios, trajectories, effective_rmse_percent]
    properties:
      <<: *octopus_tracking_fields
      n_segments_list: {type: array, items: {type: integer, minimum: 1}, minItems: 1}
      taper_ratios: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1}, minItems: 1}
      trajectories: {type: array, items: {enum: [line, ellipse, sinusoid, reach, fetch]}, minItems: 1}
      effective_rmse_percent: {$ref: "#/$defs/positive"}
  octopus_timing:
    type: object
    additionalProperties: false
    required: [kind, n_segments_list, repeats, calls_per_sample, large_n, large_repeats, bend_deg, seed, gain,
               base_radius_m, initial_length_m, taper_ratio]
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
      taper_ratio: {type: number, exclusiveMinimum: 0, maximum: 1}
