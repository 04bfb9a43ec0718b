// Cylinder comparison and sample distances.
#include "vsing/reconstruct/compare.h"

#include <Eigen/Geometry>
#include <cmath>

namespace vsing::reconstruct {

CylinderComparison compare_cylinders(const Cylinder& c, const Cylinder& ref, const Vec3& at) {
  CylinderComparison r;
  const Vec3 a = c.axis.normalized(), b = ref.axis.normalized();
  // atan2(|a × b|, |a · b|) stays accurate for tiny angles (acos does not).
  r.axis_angle_deg = std::atan2(a.cross(b).norm(), std::abs(a.dot(b))) * 180.0 / M_PI;
  const Vec3 p = ref.axis_point(at);
  r.axis_offset = c.axis_distance(p);
  r.radius_abs = std::abs(c.radius - ref.radius);
  r.radius_rel = ref.radius > 0 ? r.radius_abs / ref.radius : 0;
  return r;
}

double rms_distance(const Points3& pts, const Cylinder& c) {
  if (pts.empty()) return 0;
  double ss = 0;
  for (const Vec3& p : pts) ss += std::pow(c.signed_distance(p), 2);
  return std::sqrt(ss / static_cast<double>(pts.size()));
}

std::size_t count_inliers(const Points3& pts, const Cylinder& c, double eps) {
  std::size_t n = 0;
  for (const Vec3& p : pts) n += std::abs(c.signed_distance(p)) <= eps;
  return n;
}

}  // namespace vsing::reconstruct
