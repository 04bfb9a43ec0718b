# The bundled default scenario: three points on a table (z = 0), a camera looking down at them.
# Lengths in metres, normalized image noise, angles in degrees. README documents every field.
name: default
description: three points, a paper-like setup; maps, reconstruction and servo experiments around their cylinder
points:
  - [0.10, 0.00, 0.0]
  - [-0.05, 0.08, 0.0]
  - [-0.07, -0.06, 0.0]
noise:
  sigma: 1.0            # σx = σy in normalized image units (S = I)
camera:                 # pinhole intrinsics, used for fields of view
  fx: 800
  fy: 800
  u0: 320
  v0: 240
  width: 640
  height: 480
eval:
  rank_rtol: 1.0e-10
  poses:
    - name: above_circumcentre      # on the cylinder's axis: the best-conditioned height-0.5 view
      centre: [0.0, 0.0, 0.5]
      look_at: circumcentre
    - name: oblique
      centre: [0.3, 0.2, 0.4]
      look_at: centroid
    - name: far_above
      centre: [0.0, 0.0, 5.0]
      look_at: centroid
    - name: looking_away            # every point behind the camera: valid = 0
      centre: [0.0, 0.0, 0.5]
      look_at: [0.0, 0.0, 1.0]
  cylinder_probe:                   # poses at signed distances from the analytic cylinder
    height: 0.5
    distances: [-0.01, -0.001, -1.0e-6, 0.0, 1.0e-6, 0.001, 0.01]
    azimuths: 3
    look_at: centroid
# Servo experiments of the paper (Sec. V), the same as data/scenarios/paper_servo.yaml (README-servo.md).
servo:
  dt: 0.01
  duration: 15.0
  convergence_threshold: 1.0e-4
  start:
    centre: [0.30, 0.04, 0.50]
    look_at: centroid
  desired:
    centre: [-0.28, -0.04, 0.50]
    look_at: centroid
  experiments:
    - name: eq7
      description: visual servoing alone (eq. 7), Figs. 1-2
      controller:
        visual: {weight: 1.0, gain: 1.0}
        regularization: 1.0e-4
    - name: eq19_no_av
      description: eq. 19 without active vision, heavy position task across the cylinder, Figs. 3-4
      controller:
        visual: {weight: 1.0, gain: 1.0}
        position: {weight: 100.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: eq19
      description: full eq. 19 with active vision, Figs. 5-8
      variants: true
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    # Beyond the paper (its Sec. V discussion and future work), same start and goal:
    - name: eq19_adaptive
      description: eq. 19 with the adaptive weight w_F (q0 / sigma_min)^2 (base 10x lower than eq19)
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision:
          weight: 0.001
          gain: 0.1
          metric: lambda_min
          derivative: full
          normalization: log_rate
          adaptive: {on: sigma_min, threshold: 0.03, power: 2, max_factor: 10000}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: eq19_adaptive_trace
      description: the paper's trace task with an adaptive weight (it still crosses)
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision:
          weight: 0.01
          gain: 0.1
          metric: trace
          derivative: full
          normalization: log_rate
          adaptive: {on: sigma_min, threshold: 0.05, power: 2, max_factor: 10000}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: eq19_lambda_min_inequality
      description: the heavy position task of eq19_no_av plus the inequality lambda_min(F) >= 1e-4 (QP)
      controller:
        visual: {weight: 1.0, gain: 1.0}
        position: {weight: 100.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
        lambda_min: {epsilon: 1.0e-4, gain: 2.0}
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
