# The fixed campaign of tests/validate/test_engine.cpp (a copy of the default scenario's validate section,
# frozen here so that editing default.yaml cannot change what the tests assert).
name: validate_small
description: the frozen 40-start campaign of the validate tests (a copy of the default scenario's validate section)
points:
  - [0.10, 0.00, 0.0]
  - [-0.05, 0.08, 0.0]
  - [-0.07, -0.06, 0.0]
noise:
  sigma: 1.0
camera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 640, height: 480}
validate:                         # a small validation campaign (vsing validate; the validate stage of vsing run)
  seed: 7
  count: 40                       # starts per controller (the same starts for every controller)
  region:                         # camera centres around the singularity cylinder
    kind: shell
    distance: [0.03, 0.25]        # signed distance to the cylinder (m): outside it
    height: [0.35, 0.6]           # along the axis, above the points' plane (m)
    azimuth_deg: [0, 360]
  orientation:
    look_at: centroid
    jitter_deg: 2.0
  desired:
    centre: [-0.28, -0.04, 0.50]
    look_at: centroid
  dt: 0.02
  duration: 10.0
  convergence_threshold: 1.0e-3
  block_size: 32
  cloud_stride: 10
  bootstrap: 500
  pose_check: {controllers: [eq19_wF0], runs: 2, samples: 200, stride: 5, sigma: 1.0e-3}  # run 1 crosses the cylinder
  controllers:
    - name: classical             # v = -lambda L+ e
      controller: {kind: classical, visual: {gain: 1.0}}
    - name: eq7                   # visual servoing alone, weighted least squares
      controller: {visual: {weight: 1.0, gain: 1.0}, regularization: 1.0e-4}
    - name: eq19_wF0              # eq. 19 with w_F = 0 (no active vision), position task towards the desired pose
      controller:
        visual: {weight: 1.0, gain: 1.0}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: eq19_lmin             # the same with active vision on lambda_min(F)
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
