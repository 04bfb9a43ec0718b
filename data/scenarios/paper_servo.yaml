# The paper's Sec. V experiments (Agravante & Chaumette, Figs. 1-8), reproduced with vsing's servo.
# Three points on a table (z = 0; the default scenario's points), a free-floating camera 0.5 m above
# them. The start lies outside the singularity cylinder on one side, the desired pose on the other side, so
# that the straight line between them crosses the cylinder twice. Lengths in metres, normalized image units.
# Measured (vsing servo, this file): eq7 converges to the other P3P solution on the start side without
# crossing; eq19_no_av crosses twice, peak |v_classical| ~ 89; eq19 (lambda_min, full derivative, log rate)
# goes around (min |d| ~ 0.05 m) to the desired pose, peak |v_classical| ~ 4. The trace task of the paper
# does not avoid the cylinder here: see eq19's variants table in its summary.json. Three more experiments
# try the paper's open directions: an adaptive active-vision weight (lambda_min: avoids; trace: still
# crosses) and lambda_min(F) >= eps as a QP inequality (avoids even with the heavy position task).
name: paper_servo
description: eq. 7 alone, eq. 19 without active vision (heavy position task), full eq. 19
points:
  - [0.10, 0.00, 0.0]
  - [-0.05, 0.08, 0.0]
  - [-0.07, -0.06, 0.0]
noise:
  sigma: 1.0
camera:
  fx: 800
  fy: 800
  u0: 320
  v0: 240
  width: 640
  height: 480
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
