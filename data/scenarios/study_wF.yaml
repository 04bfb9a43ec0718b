# A parameter study: which active-vision settings avoid the singularity cylinder of three points, and from
# which weight w_F on. Every metric x derivative x normalization of the eq. (19) task, 9 weights w_F from
# 1e-5 to 1e-1 (half decades) and 4 gains lambda_F: 720 cells, each on the same 100 starts around the
# cylinder (7.2e4 runs of up to 1,000 steps). Run: vsing validate data/scenarios/study_wF.yaml -o study
# (docs/results.md holds its table). Lengths in metres, normalized image units, angles in degrees.
name: study_wF
description: w_F x gain x metric/derivative/normalization grid of the eq. (19) active-vision task, 100 starts
points:
  - [0.10, 0.00, 0.0]
  - [-0.05, 0.08, 0.0]
  - [-0.07, -0.06, 0.0]
noise:
  sigma: 1.0
validate:
  seed: 7
  count: 100                      # starts per cell (the same for every cell: paired comparisons)
  region:                         # camera centres around the singularity cylinder, outside it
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
  duration: 19.99                 # at most 1,000 steps (t = 0 .. 19.98)
  convergence_threshold: 1.0e-3
  block_size: 200
  cloud_stride: 0                 # no trajectory cloud: 7e4 runs
  bootstrap: 500
  pose_check: {enabled: false}
  frontier: {axis: active_vision.weight, min_avoidance: 0.95, min_success: 0.95}
  controllers:
    - name: eq19_wF0              # the reference: eq. 19 without active vision
      controller:
        visual: {weight: 1.0, gain: 1.0}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: av                    # eq. 19 with active vision: the grid
      variants: true              # every metric x derivative x normalization (20)
      grid:
        active_vision.weight: {log: [1.0e-5, 1.0e-1], n: 9}
        active_vision.gain: [0.03, 0.1, 0.3, 1.0]
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
