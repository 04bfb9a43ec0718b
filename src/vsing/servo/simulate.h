// The closed-loop simulator: a free-floating camera driven by a controller, w_T_c ← w_T_c·exp(dt[v]),
// with a per-step log (measurement.h), events (events.h) and a summary (summary.h).
// A pure function: no I/O, deterministic for a given configuration (seeded noise).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vsing/core/schema.h"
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
  std::optional<double> classical_gain;  ///< gain of the logged v = −λ L⁺ e; none: the visual task's gain
  /// Per-step log: every log_stride-th step (k % log_stride == 0) and the last one; 0: only the last.
  /// Events and the summary see every step whatever the stride (campaigns keep only what they store).
  int log_stride = 1;
  /// The singular set of `points`, when the caller already has it (a campaign computes it once); absent:
  /// make_scene computes it (singular::singular_locus: closed form for three points, exact for more).
  std::optional<SingularLocus> singular;
  /// Isolated singular centres (n >= 4): a run avoids them when its path stays farther than this (m).
  double near_miss_radius = 0.01;
  /// Throws vsing::Error (too few or too many points, S of the wrong size) or InputError (no file) naming the
  /// key: a value outside its schema's bounds, more than 1e7 steps, a bad controller option ("controller.KEY").
  void check() const;

  /// The keys of the loop itself (a campaign takes these, its starts and noise-free runs being its own).
  template <class Self, class V>
  static void loop_schema(Self& o, V& v) {
    v.number("dt", o.dt, config::greater_than(0), "s", "time step of the closed loop");
    v.number("duration", o.duration, config::greater_than(0), "s", "simulated time at most (duration / dt <= 1e7 steps)");
    v.number("convergence_threshold", o.convergence_threshold, config::greater_than(0), "normalized image units",
             "converged once max_i |e_i| is below it");
    v.number("near_miss_radius", o.near_miss_radius, config::greater_than(0), "m",
             "n >= 4: a run avoids the isolated singular centres when its path stays farther than this from each");
  }
  /// The simulation keys of a scenario's `servo` section and of each experiment (which overrides them).
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    loop_schema(o, v);
    v.flag("stop_at_convergence", o.stop_at_convergence, "end the run at convergence");
    v.number("classical_gain", o.classical_gain, config::greater_than(0), "1/s",
             "λ of the logged classical law v = −λ L⁺ e (absent: the visual task's gain)");
    v.section("noise", o.noise, "the measured features' noise (the controller sees them; the logs keep the true ones)");
    v.custom("start", "pose", "the start pose: {centre, look_at, roll_deg} or {centre, quaternion}");
    v.custom("desired", "pose", "the pose whose image is p*");
  }
};

/// A number of steps as a message says it: three significant digits ("1.5e+10", "5e+08", "inf").
std::string steps_text(double steps);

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
