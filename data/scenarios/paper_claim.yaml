# Does the paper's T-optimality task avoid the cylinder under the paper's own priorities? Four NLopt searches
# (GN_DIRECT_L then LN_COBYLA, 200 evaluations each) on the 100 starts of the study (study_wF.yaml): the
# paper's trace task (eq. 15 derivative = depth_held, eq. 16 rate = proportional) and lambda_min/full/log_rate,
# each in the paper's ordering w_vs > w_F > w_pos > w (w_vs = 1, w = 1e-4) and outside it (the whole box, up
# to w_F, w_pos = 10 > w_vs). Objective: avoidance subject to success >= 95 %.
# Run: vsing validate data/scenarios/paper_claim.yaml -o paper_claim --threads 2 (docs/results.md holds the
# answer). Lengths in metres, normalized image units, angles in degrees.
name: paper_claim
description: searches over w_F, w_pos, lambda_F for the trace and lambda_min tasks, in and outside the paper's ordering
points:
  - [0.10, 0.00, 0.0]
  - [-0.05, 0.08, 0.0]
  - [-0.07, -0.06, 0.0]
noise:
  sigma: 1.0
validate:
  seed: 7
  count: 100
  region:
    kind: shell
    distance: [0.03, 0.25]
    height: [0.35, 0.6]
    azimuth_deg: [0, 360]
  orientation:
    look_at: centroid
    jitter_deg: 2.0
  desired:
    centre: [-0.28, -0.04, 0.50]
    look_at: centroid
  dt: 0.02
  duration: 19.99
  convergence_threshold: 1.0e-3
  block_size: 200
  cloud_stride: 0
  bootstrap: 500
  pose_check: {enabled: false}
  controllers:
    - name: eq19_wF0                # the reference: eq. 19 without active vision
      controller:
        visual: {weight: 1.0, gain: 1.0}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: trace_best_paper_order  # the trace search's best setting in the paper's ordering (from search.json)
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 8.175003771201611e-04, gain: 1.0213368887663282e-02, metric: trace, derivative: depth_held, normalization: proportional}
        position: {weight: 2.0894009640396623e-04, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: no_av_at_trace_best_paper_order  # the same weights without the active-vision task: what the task adds
      controller:
        visual: {weight: 1.0, gain: 1.0}
        position: {weight: 2.0894009640396623e-04, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: trace_best_any_order
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 2.4952803210644477e-05, gain: 6.791435668556648e-01, metric: trace, derivative: depth_held, normalization: proportional}
        position: {weight: 1.4677992676220705e-05, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: no_av_at_trace_best_any_order
      controller:
        visual: {weight: 1.0, gain: 1.0}
        position: {weight: 1.4677992676220705e-05, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: lambda_min_best_any_order
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 1.47586270474589e-02, gain: 4.572451365312623e-02, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 6.009846870666349e-01, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: no_av_at_lambda_min_best_any_order
      controller:
        visual: {weight: 1.0, gain: 1.0}
        position: {weight: 6.009846870666349e-01, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: trace_paper_order       # the paper's T-optimality task (eq. 15, 16), w_vs > w_F > w_pos > w
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: trace, derivative: depth_held, normalization: proportional}
        position: {weight: 0.001, gain: 1.0, goal: desired}
        regularization: 1.0e-4
      search:
        space:
          active_vision.weight: {log: [1.0e-6, 1]}
          position.weight: {log: [1.0e-6, 1]}
          active_vision.gain: {log: [1.0e-2, 10]}
        constraints:
          - "visual.weight > active_vision.weight"
          - "active_vision.weight > position.weight"
          - "position.weight > regularization"
        objective: avoidance
        subject_to: {success: 0.95}
        budget: 200
        seed: 1
    - name: trace_any_order         # the same task, no ordering (w_F and w_pos up to 10 > w_vs)
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: trace, derivative: depth_held, normalization: proportional}
        position: {weight: 0.001, gain: 1.0, goal: desired}
        regularization: 1.0e-4
      search:
        space:
          active_vision.weight: {log: [1.0e-6, 10]}
          position.weight: {log: [1.0e-6, 10]}
          active_vision.gain: {log: [1.0e-2, 10]}
        objective: avoidance
        subject_to: {success: 0.95}
        budget: 200
        seed: 1
    - name: lambda_min_paper_order  # E-optimality, full derivative, log rate, in the paper's ordering
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 0.001, gain: 1.0, goal: desired}
        regularization: 1.0e-4
      search:
        space:
          active_vision.weight: {log: [1.0e-6, 1]}
          position.weight: {log: [1.0e-6, 1]}
          active_vision.gain: {log: [1.0e-2, 10]}
        constraints:
          - "visual.weight > active_vision.weight"
          - "active_vision.weight > position.weight"
          - "position.weight > regularization"
        objective: avoidance
        subject_to: {success: 0.95}
        budget: 200
        seed: 1
    - name: lambda_min_any_order
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 0.001, gain: 1.0, goal: desired}
        regularization: 1.0e-4
      search:
        space:
          active_vision.weight: {log: [1.0e-6, 10]}
          position.weight: {log: [1.0e-6, 10]}
          active_vision.gain: {log: [1.0e-2, 10]}
        objective: avoidance
        subject_to: {success: 0.95}
        budget: 200
        seed: 1
