// The closed-loop simulator: a free-floating camera driven by a controller, w_T_c ← w_T_c·exp(dt[v]),
// with a per-step log (measurement.h), events (events.h) and a summary (summary.h).
// A pure function: no I/O, deterministic for a given configuration (seeded noise).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vsing/servo/controller.h"
#include "vsing/servo/events.h"
#include "vsing/servo/measurement.h"
#include "vsing/servo/summary.h"

namespace vsing::servo {

struct SimConfig {
  Points3 points;
  VecX s;                          ///< diagonal of S (size 2n)
  Pose w_T_desired;                ///< the pose whose image is p*
  std::optional<Intrinsics> camera;  ///< for field-of-view events and the fov constraint
  ControllerConfig controller;
  double dt = 0.01;
  double duration = 5.0;
  double convergence_threshold = 1e-4;  ///< on max_i |e_i| (normalized image units)
  bool stop_at_convergence = true;
  SimNoise noise;
  double classical_gain = -1;     ///< gain of the logged v = −λ L⁺ e; < 0: the visual task's gain
  /// Per-step log: every log_stride-th step (k % log_stride == 0) and the last one; 0: only the last.
  /// Events and the summary see every step whatever the stride (campaigns keep only what they store).
  int log_stride = 1;
  /// Throws vsing::Error (dt ≤ 0, duration ≤ 0, too few or too many points, a bad controller option).
  void check() const;
};

/// The scene of a configuration (p*, Z* at the desired pose). Throws BehindCameraError.
ServoScene make_scene(const SimConfig& cfg);

struct Trajectory {
  std::vector<StepRecord> steps;
  std::vector<Event> events;
};

struct SimResult {
  Trajectory trajectory;
  Summary summary;
};

/// Runs the closed loop from w_T_start. Throws vsing::Error on an invalid configuration and
/// BehindCameraError when a point of the start pose is behind the camera.
SimResult simulate(const SimConfig& cfg, const Pose& w_T_start);

}  // namespace vsing::servo
