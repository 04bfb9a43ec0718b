// Events of a servo run: cylinder crossings, points leaving or entering the image, convergence, a point
// behind the camera, a non-finite number; the detector that finds them step by step.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vsing/core/camera.h"
#include "vsing/core/types.h"

namespace vsing::servo {

enum class EventKind { CylinderCrossing, LeftFov, EnteredFov, Converged, LeftConvergence, BehindCamera, Nonfinite };
/// "cylinder_crossing", "left_fov", "entered_fov", "converged", "left_convergence", "behind_camera", "nonfinite".
std::string to_string(EventKind k);
/// The inverse of to_string; throws vsing::Error naming the valid kinds.
EventKind parse_event_kind(const std::string& name);

struct Event {
  double t = 0;
  EventKind kind = EventKind::Converged;
  std::string detail;
};

/// Finds the events of one run from the quantities of each step, in the order the simulator calls it
/// (field of view, convergence, non-finite, crossing), and keeps the counts the summary reports.
class EventDetector {
 public:
  EventDetector(int points, std::optional<Intrinsics> camera, double convergence_threshold);
  void behind_camera(double t);
  /// Image points leaving / re-entering the image (needs the camera; nothing otherwise).
  void field_of_view(double t, const VecX& xy);
  /// max |e| crossing the threshold; returns whether it is below now.
  bool convergence(double t, double e_max);
  /// The first non-finite step.
  void nonfinite(double t);
  /// A sign change of the signed cylinder distance between the previous step (t − dt) and this one, placed
  /// by linear interpolation.
  void cylinder_distance(double t, double dt, double d);

  const std::vector<Event>& events() const { return events_; }
  std::vector<Event>& events() { return events_; }
  bool converged() const { return converged_; }
  double convergence_time() const { return convergence_time_; }
  int crossings() const { return static_cast<int>(crossing_times_.size()); }
  const std::vector<double>& crossing_times() const { return crossing_times_; }
  int fov_exits() const { return fov_exits_; }
  bool saw_behind_camera() const { return behind_camera_; }
  bool saw_nonfinite() const { return nonfinite_; }

 private:
  std::optional<Intrinsics> camera_;
  double threshold_;
  std::vector<char> inside_;
  std::vector<Event> events_;
  bool converged_ = false, behind_camera_ = false, nonfinite_ = false, have_prev_ = false;
  double convergence_time_ = -1, prev_t_ = 0, prev_d_ = 0;
  std::vector<double> crossing_times_;
  int fov_exits_ = 0;
};

}  // namespace vsing::servo
