// Accumulating and finishing the summary of a servo run.
#include "vsing/servo/summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vsing/core/p3p.h"

namespace vsing::servo {

namespace {
// The P3P solutions depend only on the points and the desired image: a campaign's runs share them, and the
// certified solve (exact arithmetic, about a millisecond) costs more than hundreds of control steps. Cached per thread, keyed on the exact inputs
// (so the results are those of a fresh solve).
const std::vector<Pose>& p3p_cached(const Points3& points, const VecX& xy) {
  thread_local bool have = false;
  thread_local Points3 key_points;
  thread_local VecX key_xy;
  thread_local std::vector<Pose> sols;
  const bool same = have && key_points.size() == points.size() && key_xy.size() == xy.size() && key_xy == xy &&
                    std::equal(points.begin(), points.end(), key_points.begin(),
                               [](const Vec3& a, const Vec3& b) { return a == b; });
  if (!same) {
    sols = p3p_solutions(points, xy);
    key_points = points;
    key_xy = xy;
    have = true;
  }
  return sols;
}
}  // namespace

bool Summary::avoids_singular_set() const {
  switch (singular_kind) {
    case SingularLocus::Kind::Cylinder: return crossings == 0;
    case SingularLocus::Kind::Points: return near_misses == 0;
    case SingularLocus::Kind::None: break;
  }
  return true;
}

SummaryBuilder::SummaryBuilder(const SingularLocus& singular, double near_miss_radius)
    : singular_(singular), near_miss_radius_(near_miss_radius) {
  s_.singular_kind = singular.kind;
  s_.min_abs_distance = std::numeric_limits<double>::infinity();
  s_.min_singular_distance = std::numeric_limits<double>::infinity();
  s_.min_sigma_min = std::numeric_limits<double>::infinity();
  s_.min_sigma_ratio = std::numeric_limits<double>::infinity();
}

void SummaryBuilder::add(const StepRecord& rec, SolveStatus status, bool av_degenerate) {
  s_.infeasible_steps += status == SolveStatus::Infeasible;
  s_.failed_steps += status == SolveStatus::Failed;
  s_.av_degenerate_steps += av_degenerate;
  s_.min_abs_distance = std::min(s_.min_abs_distance, std::abs(rec.cyl_distance));
  // The path between the previous step's centre and this one (a single point for the first step).
  const Vec3& c = rec.w_T_c.w_c;
  const SegmentApproach ap = singular_.closest_approach(have_prev_ ? prev_c_ : c, c);
  s_.min_singular_distance = std::min(s_.min_singular_distance, ap.distance);
  if (singular_.kind == SingularLocus::Kind::Points) {
    const bool inside = !(ap.distance > near_miss_radius_);
    s_.near_misses += inside && !inside_;
    inside_ = inside;
  }
  prev_c_ = c;
  have_prev_ = true;
  s_.min_sigma_min = std::min(s_.min_sigma_min, rec.sigma_min);
  s_.min_sigma_ratio = std::min(s_.min_sigma_ratio, rec.sigma_ratio);
  s_.peak_v_classical = std::max(s_.peak_v_classical, rec.v_classical.norm());
  s_.peak_v = std::max(s_.peak_v, rec.v.norm());
  ++s_.steps;
}

Summary SummaryBuilder::finish(const EventDetector& ev, const StepRecord* last, const Pose& w_T_now,
                               const ServoScene& scene) {
  Summary sm = s_;
  sm.converged = ev.converged();
  sm.convergence_time = ev.convergence_time();
  sm.crossings = ev.crossings();
  sm.crossing_times = ev.crossing_times();
  sm.fov_exits = ev.fov_exits();
  sm.behind_camera = ev.saw_behind_camera();
  sm.nonfinite = ev.saw_nonfinite();
  if (last) {
    sm.final_error = last->e_norm;
    sm.final_error_max = last->e_max;
    sm.final_pose = last->w_T_c;
  } else {
    sm.final_pose = w_T_now;
  }
  // Without a cylinder the cylinder's distance is NaN, and summary_json writes its numbers (crossings,
  // min_abs_distance, avoids_cylinder) as null, not "0 crossings at distance 0"; the singular set's own
  // verdict (min_singular_distance, avoids_singular_set) holds for every kind.
  sm.near_miss_radius = near_miss_radius_;
  if (singular_.kind != SingularLocus::Kind::Cylinder) sm.min_abs_distance = std::numeric_limits<double>::quiet_NaN();
  else if (!std::isfinite(sm.min_abs_distance)) sm.min_abs_distance = 0;
  if (singular_.kind != SingularLocus::Kind::None && !std::isfinite(sm.min_singular_distance))
    sm.min_singular_distance = 0;  // no step ran
  if (!std::isfinite(sm.min_sigma_min)) sm.min_sigma_min = 0;
  if (!std::isfinite(sm.min_sigma_ratio)) sm.min_sigma_ratio = 0;
  sm.final_position_error = (sm.final_pose.w_c - scene.w_T_desired.w_c).norm();
  if (scene.points.size() == 3) {
    const std::vector<Pose>& sols = p3p_cached(scene.points, scene.desired.xy);
    sm.p3p_solutions = static_cast<int>(sols.size());
    auto nearest = [&](const Vec3& c) {
      int best = -1;
      double bd = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < sols.size(); ++i) {
        const double d = (sols[i].w_c - c).norm();
        if (d < bd) {
          bd = d;
          best = static_cast<int>(i);
        }
      }
      return best;
    };
    sm.desired_solution = nearest(scene.w_T_desired.w_c);
    sm.final_solution = nearest(sm.final_pose.w_c);
    sm.at_desired_pose = sm.converged && sm.final_solution >= 0 && sm.final_solution == sm.desired_solution;
  } else {
    // n >= 4: no P3P list; another pose with the desired image (a PnP ambiguity, e.g. four coplanar points)
    // lies far from the desired one, so "at the desired pose" is a converged run ending within 5 % of the
    // desired camera's distance to the points' centroid.
    Vec3 g = Vec3::Zero();
    for (const Vec3& p : scene.points) g += p;
    g /= static_cast<double>(scene.points.size());
    const double reach = (scene.w_T_desired.w_c - g).norm();
    sm.at_desired_pose = sm.converged && sm.final_position_error <= kDesiredPoseTolerance * reach;
  }
  return sm;
}

}  // namespace vsing::servo
