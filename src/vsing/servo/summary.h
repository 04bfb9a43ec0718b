// The summary of one servo run: convergence, crossings, extrema over the steps and which P3P solution the
// run ended at; accumulated step by step and finished once.
#pragma once

#include <vector>

#include "vsing/servo/events.h"
#include "vsing/servo/measurement.h"

namespace vsing::servo {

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

/// Builds a Summary: add() every step, then finish() once.
class SummaryBuilder {
 public:
  SummaryBuilder();
  /// One simulated step: its log record (after the control step filled v), the solver's status and whether
  /// the active-vision row was degenerate.
  void add(const StepRecord& rec, SolveStatus status, bool av_degenerate);
  /// The smallest σ_min added so far (+inf before the first step).
  double min_sigma_min() const { return s_.min_sigma_min; }
  /// The summary: the events' counts, the last step's errors (`last`, null when no step ran: then the final
  /// pose is `w_T_now`), and for three points the P3P solution nearest to the final and desired centres.
  Summary finish(const EventDetector& events, const StepRecord* last, const Pose& w_T_now, const ServoScene& scene);

 private:
  Summary s_;
};

}  // namespace vsing::servo
