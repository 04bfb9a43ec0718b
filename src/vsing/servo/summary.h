// The summary of one servo run: convergence, crossings, extrema over the steps and which P3P solution the
// run ended at; accumulated step by step and finished once.
#pragma once

#include <vector>

#include "vsing/core/schema.h"
#include "vsing/servo/events.h"
#include "vsing/servo/measurement.h"

namespace vsing::servo {

/// n >= 4: a converged run is at the desired pose when it ends within this fraction of the desired camera's
/// distance to the points' centroid (three points compare the P3P solutions instead).
inline constexpr double kDesiredPoseTolerance = 0.05;

struct Summary {
  bool converged = false;         ///< max |e| < threshold at the last step
  double convergence_time = -1;   ///< when max |e| last went below the threshold (-1: not converged)
  double final_error = 0;       ///< ‖e‖ at the last step
  double final_error_max = 0;
  int steps = 0;
  int crossings = 0;
  std::vector<double> crossing_times;
  double min_abs_distance = 0;  ///< min |signed distance to the cylinder| over the steps (NaN: no cylinder)
  /// The singular set the run was measured against: Cylinder (three points), Points (isolated centres), None.
  SingularLocus::Kind singular_kind = SingularLocus::Kind::None;
  /// The path's closest approach to the singular set: min over the segments between consecutive steps of
  /// SingularLocus::closest_approach (the cylinder: min |ρ − r|, 0 when a step crosses it; centres: the
  /// distance to the nearest); +inf without a singular set.
  double min_singular_distance = 0;
  double near_miss_radius = 0;  ///< ε of the scene: isolated centres are avoided beyond it
  /// Isolated centres: entries of the path into the ε-ball of a centre (a segment within ε after one beyond
  /// it, or the first segment); 0 exactly when min_singular_distance > ε. 0 for the other kinds.
  int near_misses = 0;
  double min_sigma_min = 0;
  double min_sigma_ratio = 0;   ///< min σ_min / σ_max of L over the steps (scale-free)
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
  /// No cylinder crossing during the run (meaningful for three points only).
  bool avoids_cylinder() const { return crossings == 0; }
  /// The cylinder: no crossing; isolated centres: the path stays farther than near_miss_radius from every
  /// one; no singular set: true.
  bool avoids_singular_set() const;
  /// Avoided the singular set and reached the desired pose (not another P3P / PnP solution).
  bool success() const { return avoids_singular_set() && at_desired_pose; }

  /// The fields of summary.json (its writer and Python's Trajectory.summary); the custom ones are written by
  /// hand: crossing_times, final_pose, singular_kind, avoids_singular_set, success, and avoids_cylinder (null,
  /// as crossings and min_abs_distance, without a cylinder).
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    const config::Bounds any = config::any_number();
    v.flag("converged", o.converged, "max |e| below the threshold at the last step");
    v.number("convergence_time", o.convergence_time, any, "s", "when max |e| last went below the threshold (-1: not converged)");
    v.number("final_error", o.final_error, any, "normalized image units", "‖e‖ at the last step");
    v.number("final_error_max", o.final_error_max, any, "normalized image units", "max |e_i| at the last step");
    v.integer("steps", o.steps, any, "", "steps simulated");
    v.integer("crossings", o.crossings, any, "", "cylinder crossings (sign changes of the signed distance)");
    v.custom("crossing_times", "list of numbers", "when they happened (s)");
    v.number("min_abs_distance", o.min_abs_distance, any, "m", "min |signed distance to the cylinder| over the run");
    v.custom("singular_kind", "cylinder / points / none", "the singular set the run is measured against");
    v.number("min_singular_distance", o.min_singular_distance, any, "m",
             "closest approach of the path (segments between steps) to the singular set (null: none)");
    v.number("near_miss_radius", o.near_miss_radius, any, "m", "isolated centres are avoided beyond it");
    v.integer("near_misses", o.near_misses, any, "", "entries of the path into a centre's near-miss ball");
    v.number("min_sigma_min", o.min_sigma_min, any, "", "min σ_min(L) over the run");
    v.number("min_sigma_ratio", o.min_sigma_ratio, any, "", "min σ_min/σ_max of L over the run");
    v.number("peak_v_classical", o.peak_v_classical, any, "", "max ‖v_classical‖ (the logged v = −λ L⁺ e)");
    v.number("peak_v", o.peak_v, any, "", "max ‖v‖");
    v.integer("fov_exits", o.fov_exits, any, "", "times a point left the image");
    v.flag("behind_camera", o.behind_camera, "a point went behind the camera (the run stopped)");
    v.flag("nonfinite", o.nonfinite, "a non-finite number appeared (should never happen)");
    v.integer("infeasible_steps", o.infeasible_steps, any, "", "steps whose QP was infeasible");
    v.integer("failed_steps", o.failed_steps, any, "", "steps whose solve failed");
    v.integer("av_degenerate_steps", o.av_degenerate_steps, any, "", "steps with a degenerate active-vision row");
    v.integer("p3p_solutions", o.p3p_solutions, any, "", "poses with the desired image (three points)");
    v.integer("final_solution", o.final_solution, any, "", "the one nearest the final pose (p3p order; -1: none)");
    v.integer("desired_solution", o.desired_solution, any, "", "the desired pose among them");
    v.flag("at_desired_pose", o.at_desired_pose, "converged and the nearest solution is the desired pose");
    v.number("final_position_error", o.final_position_error, any, "m", "‖c_final − c_desired‖");
    v.custom("avoids_cylinder", "true/false", "no crossing (null without a cylinder)");
    v.custom("avoids_singular_set", "true/false",
             "cylinder: no crossing; isolated centres: min_singular_distance > near_miss_radius; none: true");
    v.custom("success", "true/false", "avoids the singular set and reaches the desired pose");
    v.custom("final_pose", "pose", "centre and quaternion_wxyz of the last pose");
  }
};

/// Builds a Summary: add() every step, then finish() once.
class SummaryBuilder {
 public:
  /// `singular`: what the path's closest approach is measured against (kept by reference).
  explicit SummaryBuilder(const SingularLocus& singular, double near_miss_radius = 0.01);
  /// One simulated step: its log record (after the control step filled v), the solver's status and whether
  /// the active-vision row was degenerate.
  void add(const StepRecord& rec, SolveStatus status, bool av_degenerate);
  /// The smallest σ_min added so far (+inf before the first step).
  double min_sigma_min() const { return s_.min_sigma_min; }
  /// The smallest σ_min / σ_max added so far (+inf before the first step).
  double min_sigma_ratio() const { return s_.min_sigma_ratio; }
  /// The summary: the events' counts, the last step's errors (`last`, null when no step ran: then the final
  /// pose is `w_T_now`), and for three points the P3P solution nearest to the final and desired centres.
  Summary finish(const EventDetector& events, const StepRecord* last, const Pose& w_T_now, const ServoScene& scene);

 private:
  const SingularLocus& singular_;
  double near_miss_radius_;
  Summary s_;
  bool inside_ = false;  ///< the last segment was within the near-miss radius of a centre
  Vec3 prev_c_ = Vec3::Zero();
  bool have_prev_ = false;
};

}  // namespace vsing::servo
