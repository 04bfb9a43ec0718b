# The bundled default scenario: three points on a table (z = 0), a camera looking down at them.
# Lengths in metres, normalized image noise, angles in degrees. docs/scenario.md documents every field.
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
temporal:                           # vsing temporal / the temporal stage of vsing run (docs/scenario.md)
  prior: random_walk                # or constant_velocity
  process_noise: 1.0e-3             # q: translation density (random walk m²/s; constant velocity m²/s³)
  process_noise_rot: 1.0e-3         # rotation density (rad²/s, rad²/s³)
  sigma: 1.25e-3                    # image noise for this stage (1 px at f = 800), overrides noise.sigma
  window: 10                        # steps of the finite-memory causal tracker
  monte_carlo: 40                   # Gauss–Newton smoother runs per trajectory (0: none)
  seed: 1
  trajectories:                     # generated: look-at the centroid, up = e2 (in the points' plane)
    - name: crossing                # a line that crosses the cylinder twice
      kind: line
      n: 200
      duration: 4.0
      height: 0.5
      offset: 0.5                   # distance of the line from the axis, in radii
      half_length: 2.0              # in radii
    - name: around                  # a circle outside the cylinder
      kind: circle
      n: 200
      duration: 4.0
      height: 0.5
      radius: 1.5                   # in radii
      turns: 1.0
reconstruct:                      # the `cylinder` stage of vsing run (docs/scenario.md)
  cells: 32                       # grid cells along the longest side of the automatic box
  half_width: 2.0                 # in-plane half-width, circumradii around the circumcentre
  h_min: 0.2                      # heights above the plane, circumradii
  h_max: 2.0
  box_frame: plane                # plane (triangle frame) or world (axis-aligned)
  cgal: true
  pcl: true
  seed: 1
  plots: true
sweep:                              # singularity maps (docs/scenario.md documents every field)
  singular_threshold: 1.0e-3        # singular = sigma_min / sigma_max below this
  maps:
    - name: horizontal              # z = 0.5 above the table, looking at the centroid
      type: horizontal
      height: 0.5
      extent: [-0.25, 0.25, -0.25, 0.25]
      resolution: 101
    - name: vertical                # through the cylinder's axis, towards the first point
      type: vertical
      extent: [-0.25, 0.25, 0.05, 0.8]
      resolution: [101, 76]
    - name: volume                  # a coarse 3D box, only the key fields
      type: box
      extent: [-0.25, 0.25, -0.25, 0.25, 0.1, 0.7]
      resolution: [21, 21, 13]
      fields: [sigma_min, sigma_max, rank, cond, det_L, sign_det_L, det_identity, trace_F, det_F, lambda_min_F, cyl_distance, singular, valid]
# Servo experiments of the paper (Sec. V), the same as data/scenarios/paper_servo.yaml (docs/scenario.md).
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
  frontier: {axis: active_vision.weight, min_avoidance: 0.95, min_success: 0.95}  # frontier.csv, the report's table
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
    - name: av                    # the grid: every metric x derivative x normalization x w_F on the same starts;
      variants: true              # frontier.csv answers: from which w_F on does each task avoid and still succeed?
      grid:
        active_vision.weight: [0.001, 0.01]
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
