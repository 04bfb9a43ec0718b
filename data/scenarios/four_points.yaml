# Four object points with isolated singular camera centres: scene 1 of Pascual-Escudero et al., IJCV 2021
# (github.com/oKermorgant/singularity_4points, config.yaml). `vsing singular-set four_points.yaml` gives its
# two real singular centres, C = (1.009595331, -0.082319529, 2.504038525) (the published one) and its mirror
# 2O - C = (-0.009595331, -0.117680471, 0.395961475), both certified. The servo starts 0.09 m from C
# and servoes to a pose away from both (`vsing servo four_points.yaml`): the classical law's velocity
# peaks near C (|v| 14.8 measured), the lambda_min task keeps |v| <= 1.5. `vsing validate four_points.yaml`
# runs a small campaign from a shell around the admissible centres (avoidance: the path never within
# near_miss_radius of a centre). docs/scenario.md documents every field.
name: four_points
description: IJCV 2021 scene 1; servo starts around its published singular centre
points:
  - [0.0, 0.0, 0.0]
  - [1.0, 0.0, 0.0]
  - [0.6, 0.4, 0.0]
  - [0.3, 0.9, 0.3]
noise:
  sigma: 1.0
camera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 640, height: 480}
servo:
  dt: 0.01
  duration: 10.0
  convergence_threshold: 1.0e-4
  start:
    centre: [1.06, -0.03, 2.45]     # 0.09 m from C
    look_at: centroid
  desired:
    centre: [0.2, 0.9, 2.0]
    look_at: centroid
  experiments:
    - name: classical
      description: v = -lambda L+ e from next to the singular centre
      controller: {kind: classical, visual: {gain: 1.0}}
    - name: eq19_lmin
      description: eq. 19 with active vision on lambda_min(F)
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
validate:                         # a small four-point campaign (vsing validate four_points.yaml)
  seed: 3
  count: 16                       # starts per controller, alternating between the admissible centres
  region:
    kind: shell                   # around isolated centres: a distance only (no height, no azimuth)
    distance: [0.05, 0.3]         # from the centre (m)
  orientation:
    look_at: centroid
  desired:
    centre: [0.2, 0.9, 2.0]
    look_at: centroid
  dt: 0.01
  duration: 20.0
  convergence_threshold: 1.0e-3        # max |e_i|: eq. 19 with the position task converges more slowly
  near_miss_radius: 0.01          # m: a run avoids the centres when its path stays farther than this
  block_size: 8
  bootstrap: 200
  controllers:
    - name: classical
      controller: {kind: classical, visual: {gain: 1.0}}
    - name: eq19_lmin
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
