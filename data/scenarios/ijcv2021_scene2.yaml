# IJCV 2021 scene 2 (Pascual-Escudero, Nayak, Briot, Kermorgant, Martinet, Safey El Din, Chaumette: "Complete
# singularity analysis for the perspective-four-point problem", IJCV 2021; code github.com/oKermorgant/
# singularity_4points, config.yaml scene 2 and src/scene.cpp): points (0,0,0), (1,0,0), (d1,d2,0), (d3,d4,d5)
# with d = (0.7, 0.3, 0.3, 0.8, 0.3); the published singular centre S = [1.019461993, -0.3419832309, 2.546854]. The protocol as
# published (src/visual_servo.cpp): the classical law v = -lambda L+ e with lambda = 0.5, dt = 0.01, T = 20 s,
# until |e| < 1e-5, from start 1 = S + 0.35 (1, 1, 0) and the listed offsets m2 .. m6 from S, to the desired
# pose at S - 0.35 (1, 1, 0); each camera looks at the points (the published code turns it until the image
# points are centred: a look-at of their centroid here). At lambda = 0.5 the error falls as exp(-t/2): after
# 20 s it is 1e-5 .. 2e-4 (never the published 1e-5 on every start), and the published verdict is the final
# pose within 0.1 m of the desired one; here a run succeeds when max |e_i| < 1e-3 at the end and it ends
# within 5 % of the desired camera's distance to the centroid (0.12 m): a named deviation (docs/results.md). `vsing validate` runs it beside the paper's
# active-vision task (eq. 19, lambda_min) and reports success and avoidance (never within near_miss_radius of
# a singular centre) with Wilson intervals; docs/results.md records the answer.
name: ijcv2021_scene2
description: IJCV 2021 scene 2, the published multi-start servo around its singular centre
points:
  - [0.0, 0.0, 0.0]
  - [1.0, 0.0, 0.0]
  - [0.7, 0.3, 0.0]
  - [0.3, 0.8, 0.3]
noise:
  sigma: 1.0
camera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 640, height: 480}
validate:
  seed: 1
  region:
    kind: list
    poses:
      - {centre: [1.369461993, 0.0080167691, 2.546854], look_at: centroid}   # start 1: S + 0.7 vs_dist (1, 1, 0)
      - {centre: [1.039461993, -0.3219832309, 2.546854], look_at: centroid}   # m2 = S + (0.02, 0.02, 0)
      - {centre: [0.819461993, 0.2580167691, 2.546854], look_at: centroid}   # m3 = S + (-0.2, 0.6, 0)
      - {centre: [0.319461993, -0.0419832309, 2.546854], look_at: centroid}   # m4 = S + (-0.7, 0.3, 0)
      - {centre: [1.519461993, -0.3919832309, 2.546854], look_at: centroid}   # m5 = S + (0.5, -0.05, 0)
      - {centre: [1.319461993, 0.0580167691, 2.546854], look_at: centroid}   # m6 = S + (0.3, 0.4, 0)
  desired:
    centre: [0.669461993, -0.6919832309, 2.546854]
    look_at: centroid
  dt: 0.01
  duration: 20.0
  convergence_threshold: 1.0e-3        # on max |e_i| at T = 20 s (see the header)
  near_miss_radius: 0.01
  block_size: 6
  bootstrap: 200
  controllers:
    - name: classical             # the published law, lambda = 0.5
      controller: {kind: classical, visual: {gain: 0.5}}
    - name: eq19_lmin             # the paper's eq. 19 with active vision on lambda_min(F)
      controller:
        visual: {weight: 1.0, gain: 0.5}
        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}
        position: {weight: 1.0, gain: 0.5, goal: desired}
        regularization: 1.0e-4
