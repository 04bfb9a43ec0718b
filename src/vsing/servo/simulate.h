// The closed-loop simulator: a free-floating camera driven by a controller, w_T_c ← w_T_c·exp(dt[v]),
// with a per-step log, events (cylinder crossings, points leaving the image, convergence) and a summary.
// A pure function: no I/O, deterministic for a given configuration (seeded noise).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vsing/servo/controller.h"

namespace vsing::servo {

struct SimNoise {
  double image_sigma = 0.0;      ///< std. dev. of Gaussian noise on each measured x, y (normalized units)
  double depth_bias = 0.0;       ///< Z_est = Z (1 + bias + N(0, depth_sigma)): relative depth-estimate error
  double depth_sigma = 0.0;
  std::uint64_t seed = 1;
};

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
  /// Throws vsing::Error (dt ≤ 0, duration ≤ 0, too few points, a desired pose with a point behind the camera).
  void validate() const;
};

/// The scene of a configuration (p*, Z* at the desired pose). Throws BehindCameraError.
ServoScene make_scene(const SimConfig& cfg);

struct StepRecord {
  double t = 0;
  Pose w_T_c;
  VecX xy, e;        ///< true image points and their error to p*
  double e_norm = 0, e_max = 0;
  Vec6 v = Vec6::Zero();            ///< applied
  Vec6 v_classical = Vec6::Zero();  ///< −λ L⁺ e at the true features (reference, Figs. 4 and 7)
  double sigma_min = 0, det_L = 0, trace_F = 0, det_F = 0, lambda_min_F = 0, cyl_distance = 0;
  double av_metric = 0, av_weight = 0;
  int solve_status = 0;  ///< SolveStatus as int
};

struct Event {
  double t = 0;
  std::string kind;   ///< cylinder_crossing, left_fov, entered_fov, converged, left_convergence, behind_camera, nonfinite
  std::string detail;
};

struct Summary {
  bool converged = false;         ///< max |e| < threshold at the last step
  double convergence_time = -1;   ///< when max |e| last went below the threshold (-1: not converged)
  double final_error = 0;       ///< ‖e‖ at the last step
  double final_error_max = 0;
  int steps = 0;
  int crossings = 0;
  std::vector<double> crossing_times;
  double min_abs_distance = 0;  ///< min |signed distance to the cylinder| over the run
  double min_sigma_min = 0;
  double peak_v_classical = 0;  ///< max ‖v_classical‖
  double peak_v = 0;            ///< max ‖v‖
  int fov_exits = 0;
  bool behind_camera = false;   ///< a point went behind the camera: the run stopped
  bool nonfinite = false;       ///< a non-finite number appeared anywhere (should never happen)
  int infeasible_steps = 0, failed_steps = 0, av_degenerate_steps = 0;
  // Which of the P3P poses with the desired image the final pose is closest to.
  int p3p_solutions = 0;
  int final_solution = -1;      ///< index in p3p order (sorted by distance to the centroid), -1 if none
  int desired_solution = -1;    ///< index of the desired pose among them
  bool at_desired_pose = false; ///< converged and the nearest solution is the desired pose
  double final_position_error = 0;  ///< ‖c_final − c_desired‖
  Pose final_pose;
  /// No cylinder crossing during the run.
  bool avoids_cylinder() const { return crossings == 0; }
  /// Avoided the cylinder and reached the desired pose (not another P3P solution).
  bool success() const { return avoids_cylinder() && at_desired_pose; }
};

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
