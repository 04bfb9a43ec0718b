# The paper's servo set-up (paper_servo.yaml: eq. 7, eq. 19 without active vision, eq. 19) with the points'
# plane tilted by 35 degrees about the world x axis: the whole scene (points, start and desired centres) is
# paper_servo's turned by R_x(35 deg), so the singularity cylinder's axis leans 35 degrees from the vertical.
# Its section at the camera's height is no longer the points' circumcircle seen from above; the servo
# figures' top view looks down the cylinder's axis (where it is a circle), and tests/python/test_plots.py
# checks on this scenario that the drawn circle and a path the summary says never crossed do not meet.
# Measured (vsing servo tilted_servo): eq7 ends at another P3P solution without crossing; eq19_no_av crosses
# twice (peak |v_classical| ~ 52); eq19 goes around (min |d| ~ 0.036 m, no crossing) but stops short of the
# desired pose (|e| ~ 1e-3 at 15 s). Lengths in metres, normalized image units.
name: tilted_servo
description: paper_servo's experiments with the points' plane tilted 35 degrees (cylinder axis off the vertical)
points:
  - [0.10, 0.0, 0.0]
  - [-0.05, 0.065532, 0.045886]
  - [-0.07, -0.049149, -0.034415]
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
    centre: [0.30, -0.254022, 0.432519]
    look_at: centroid
  desired:
    centre: [-0.28, -0.319554, 0.386633]
    look_at: centroid
  experiments:
    - name: eq7
      description: visual servoing alone (eq. 7)
      controller:
        visual: {weight: 1.0, gain: 1.0}
        regularization: 1.0e-4
    - name: eq19_no_av
      description: eq. 19 without active vision, heavy position task across the cylinder
      controller:
        visual: {weight: 1.0, gain: 1.0}
        position: {weight: 100.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
    - name: eq19
      description: full eq. 19 with active vision (lambda_min, full derivative, log rate)
      controller:
        visual: {weight: 1.0, gain: 1.0}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 1.0, goal: desired}
        regularization: 1.0e-4
