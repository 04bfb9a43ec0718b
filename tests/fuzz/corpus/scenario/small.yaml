name: s
points:
  - [0.10, 0.00, 0.0]
  - [-0.05, 0.08, 0.0]
  - [-0.07, -0.06, 0.0]
noise: {sigma: 1.0}
camera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 640, height: 480}
eval:
  poses:
    - {name: above, centre: [0, 0, 0.5], look_at: centroid}
    - {centre: [0.1, 0, 0.4], quaternion: [0, 1, 0, 0]}
  cylinder_probe: {height: 0.4, distances: [0.0, 0.01], azimuths: 2}
sweep:
  chunk_size: 1024
  maps:
    - {name: h, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], resolution: 11}
    - {name: v, type: vertical, azimuth_deg: 30, extent: [0, 0.3, 0.1, 0.6], resolution: [5, 7], fields: [sigma_min, trace_F]}
    - {name: b, type: box, extent: [-1, 1, -1, 1, 0.1, 1], resolution: [2, 3, 4], orientation: {policy: cone, count: 4, half_angle_deg: 5}}
    - {name: c, type: cylindrical, r: [0, 0.2], theta_deg: [0, 180], z: [0.1, 0.5], resolution: 3}
    - {name: p, type: plane, origin: [0, 0, 0.5], u_axis: [1, 0, 0], v_axis: [0, 1, 0.1], extent: [-1, 1, -1, 1], resolution: 3, orientation: {policy: fixed, quaternion: [0, 1, 0, 0]}}
