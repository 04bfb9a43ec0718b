// The smallest enclosing cone of the directions to the points (visibility.h).
#include "vsing/singular/visibility.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace vsing::singular {

double enclosing_cone_half_angle(const Points3& points, const Vec3& w_c) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Vec3> u;
  for (const Vec3& p : points) {
    const Vec3 d = p - w_c;
    const double r = d.norm();
    if (!(r > 0) || !std::isfinite(r)) return nan;
    u.push_back(d / r);
  }
  const std::size_t n = u.size();
  if (n == 0) return nan;
  if (n == 1) return 0;
  double best_cos = -2;  // the cap's cos θ: larger is a smaller cone
  auto consider = [&](const Vec3& axis) {
    const double an = axis.norm();
    if (!(an > 1e-14)) return;
    const Vec3 a = axis / an;
    double c = 2;
    for (const Vec3& v : u) c = std::min(c, a.dot(v));
    if (c > 0 && c > best_cos) best_cos = c;  // a cap of the open hemisphere around a holding every direction
  };
  // The minimal cap is determined by two diametral or three boundary directions (as a minimal enclosing
  // circle): every such candidate that holds all directions, the smallest kept.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      consider(u[i] + u[j]);
      for (std::size_t k = j + 1; k < n; ++k) {
        Vec3 a = (u[j] - u[i]).cross(u[k] - u[i]);
        if (a.dot(u[i]) < 0) a = -a;
        consider(a);
      }
    }
  if (best_cos <= 0) return nan;
  return std::acos(std::min(1.0, best_cos));
}

double inscribed_half_angle(const Intrinsics& k) {
  const double du = std::min(k.u0, k.width - k.u0), dv = std::min(k.v0, k.height - k.v0);
  return std::min(std::atan2(std::max(0.0, du), k.fx), std::atan2(std::max(0.0, dv), k.fy));
}

bool camera_sees_all(const Intrinsics& camera, double cone_half_angle) {
  return std::isfinite(cone_half_angle) && cone_half_angle <= inscribed_half_angle(camera);
}

}  // namespace vsing::singular
