# A small campaign with a parameter grid for the reference comparison (tests/reference/make_campaign_golden.py,
# tests/validate/test_reference_campaign.cpp): six listed starts around the paper's cylinder (one inside it),
# the classical law, eq. 7 and eq. 19 with a 2 x 2 grid over the active-vision metric and weight.
name: reference_campaign
points:
  - [0.10, 0.00, 0.0]
  - [-0.05, 0.08, 0.0]
  - [-0.07, -0.06, 0.0]
noise:
  sigma: 1.0
validate:
  count: 6
  region:
    kind: list
    poses:
      - {centre: [0.30, 0.04, 0.50], look_at: centroid}
      - {centre: [0.20, 0.20, 0.45], look_at: centroid}
      - {centre: [-0.10, 0.25, 0.55], look_at: centroid}
      - {centre: [0.25, -0.15, 0.40], look_at: centroid}
      - {centre: [0.02, 0.01, 0.50], look_at: centroid, roll_deg: 10}
      - {centre: [0.15, -0.22, 0.60], look_at: centroid}
  desired:
    centre: [-0.28, -0.04, 0.50]
    look_at: centroid
  dt: 0.02
  duration: 10.0
  convergence_threshold: 1.0e-3
  bootstrap: 0
  pose_check: {enabled: false}
  controllers:
    - name: classical
      controller: {kind: classical, visual: {gain: 1.0}}
    - name: eq7
      controller: {visual: {weight: 1.0, gain: 1.0}, regularization: 1.0e-4}
    - name: av
      grid:
        active_vision.metric: [trace, lambda_min]
        active_vision.weight: [0.001, 0.01]
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
