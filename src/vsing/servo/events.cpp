// The event detector of servo runs.
#include "vsing/servo/events.h"
#include "vsing/core/format_number.h"

namespace vsing::servo {

namespace {
constexpr EventKind kAll[] = {EventKind::CylinderCrossing, EventKind::LeftFov,         EventKind::EnteredFov,
                              EventKind::Converged,        EventKind::LeftConvergence, EventKind::BehindCamera,
                              EventKind::Nonfinite};
}

std::string to_string(EventKind k) {
  switch (k) {
    case EventKind::CylinderCrossing: return "cylinder_crossing";
    case EventKind::LeftFov: return "left_fov";
    case EventKind::EnteredFov: return "entered_fov";
    case EventKind::Converged: return "converged";
    case EventKind::LeftConvergence: return "left_convergence";
    case EventKind::BehindCamera: return "behind_camera";
    case EventKind::Nonfinite: return "nonfinite";
  }
  return "?";
}

EventKind parse_event_kind(const std::string& name) {
  std::string known;
  for (EventKind k : kAll) {
    if (to_string(k) == name) return k;
    known += (known.empty() ? "" : ", ") + to_string(k);
  }
  throw Error("unknown event kind '" + name + "': expected one of " + known);
}

EventDetector::EventDetector(int points, std::optional<Intrinsics> camera, double convergence_threshold)
    : camera_(camera), threshold_(convergence_threshold), inside_(static_cast<std::size_t>(points), 1) {}

void EventDetector::behind_camera(double t) {
  behind_camera_ = true;
  events_.push_back({t, EventKind::BehindCamera, "a point went behind the camera: run stopped"});
}

void EventDetector::field_of_view(double t, const VecX& xy) {
  if (!camera_) return;
  for (std::size_t i = 0; i < inside_.size(); ++i) {
    const bool in = camera_->contains(xy[2 * static_cast<int>(i)], xy[2 * static_cast<int>(i) + 1]);
    if (in != static_cast<bool>(inside_[i])) {
      events_.push_back({t, in ? EventKind::EnteredFov : EventKind::LeftFov, "point " + std::to_string(i + 1)});
      if (!in) ++fov_exits_;
      inside_[i] = in;
    }
  }
}

bool EventDetector::convergence(double t, double e_max) {
  // Converged = below the threshold at the end; convergence_time = when it last went below.
  const bool now = e_max < threshold_;
  if (now && !converged_) {
    converged_ = true;
    convergence_time_ = t;
    events_.push_back({t, EventKind::Converged, "max |e| < " + format_number(threshold_)});
  } else if (!now && converged_) {
    converged_ = false;
    convergence_time_ = -1;
    events_.push_back({t, EventKind::LeftConvergence, "max |e| >= " + format_number(threshold_)});
  }
  return now;
}

void EventDetector::nonfinite(double t) {
  if (nonfinite_) return;
  nonfinite_ = true;
  events_.push_back({t, EventKind::Nonfinite, "a logged quantity is not finite"});
}

void EventDetector::cylinder_distance(double t, double dt, double d1) {
  if (have_prev_) {
    const double d0 = prev_d_;
    if ((d0 < 0 && d1 >= 0) || (d0 >= 0 && d1 < 0)) {
      const double tc = prev_t_ + dt * d0 / (d0 - d1);
      crossing_times_.push_back(tc);
      events_.push_back({tc, EventKind::CylinderCrossing, d0 < 0 ? "inside -> outside" : "outside -> inside"});
    }
  }
  have_prev_ = true;
  prev_t_ = t;
  prev_d_ = d1;
}

}  // namespace vsing::servo
