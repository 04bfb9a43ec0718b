# Servo runs with anisotropic, per-point image noise (S of eq. 12 not a multiple of I) for the reference
# comparison (tests/reference/make_servo_golden.py --scenario ..., tests/servo/test_reference_servo.cpp):
# the paper's start and goal, eq. 19 with five active-vision tasks, one with the adaptive weight on lambda_min(F).
name: reference_servo_noise
points:
  - [0.10, 0.00, 0.0]
  - [-0.05, 0.08, 0.0]
  - [-0.07, -0.06, 0.0]
noise:
  sigma_x: [0.8, 1.0, 1.5]
  sigma_y: [1.2, 0.7, 0.9]
servo:
  dt: 0.01
  duration: 10.0
  convergence_threshold: 1.0e-4
  start: {centre: [0.30, 0.04, 0.50], look_at: centroid}
  desired: {centre: [-0.28, -0.04, 0.50], look_at: centroid}
  experiments:
    - name: trace_paper
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: trace, derivative: paper, normalization: paper}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: det_full
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: det, derivative: full, normalization: paper}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: logdet_log_rate
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: logdet, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: softmin_full
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: softmin, softmin_tau: 0.02, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: lambda_min_adaptive
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision:
          weight: 0.001
          gain: 0.1
          metric: lambda_min
          derivative: full
          normalization: log_rate
          adaptive: {on: lambda_min, threshold: 1.0e-3, power: 1, max_factor: 100}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
