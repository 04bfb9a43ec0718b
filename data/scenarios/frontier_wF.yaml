# The study's frontier of w_F (study_wF.yaml) found by bisection, not read off its grid: for each of the 20
# metric x derivative x normalization variants of the eq. (19) active-vision task and each of the study's 4
# gains lambda_F, w_F is probed on a log scale over [1e-9, 1] (one probe per decade, then bisection) until the
# transition to avoidance >= 95 % and success >= 95 % is bracketed within 0.1 decade (and, where success is
# lost again at large w_F, that upper transition too). The study's 100 starts, controllers and settings.
# Run: vsing validate data/scenarios/frontier_wF.yaml -o frontier_wF --threads 2 (docs/results.md holds its
# table). Lengths in metres, normalized image units, angles in degrees.
name: frontier_wF
description: bisection frontier of w_F per active-vision variant and gain (the study's 80 combinations), 100 starts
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
  frontier: {axis: active_vision.weight, search: bisect, range: [1.0e-9, 1.0], resolution_decades: 0.1,
             min_avoidance: 0.95, min_success: 0.95}
  controllers:
    - name: eq19_wF0
      controller:
        visual: {weight: 1.0, gain: 1.0}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: av
      variants: true
      grid:
        active_vision.gain: [0.03, 0.1, 0.3, 1.0]
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 1.0e-5, gain: 0.03, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
