// Perspective projection with a cheirality check.
#include "vsing/core/projection.h"

namespace vsing {

Vec2 project(const Vec3& c_p, Eigen::Matrix<double, 2, 3>* J_xy_cp, double z_min, int point_index) {
  const double Z = c_p.z();
  if (!(Z > z_min)) throw BehindCameraError(point_index, Z);
  const Vec2 xy(c_p.x() / Z, c_p.y() / Z);
  if (J_xy_cp) {
    *J_xy_cp << 1.0 / Z, 0.0, -xy.x() / Z, 0.0, 1.0 / Z, -xy.y() / Z;
  }
  return xy;
}

bool try_observe(const Pose& w_T_c, const Points3& w_points, Features& out, double z_min) {
  const int n = static_cast<int>(w_points.size());
  out.xy.resize(2 * n);
  out.Z.resize(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 c_p = w_T_c.to_camera(w_points[i]);
    if (!(c_p.z() > z_min)) return false;
    out.Z[i] = c_p.z();
    out.xy[2 * i] = c_p.x() / c_p.z();
    out.xy[2 * i + 1] = c_p.y() / c_p.z();
  }
  return true;
}

Features observe(const Pose& w_T_c, const Points3& w_points, double z_min) {
  Features f;
  const int n = static_cast<int>(w_points.size());
  f.xy.resize(2 * n);
  f.Z.resize(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 c_p = w_T_c.to_camera(w_points[i]);
    const Vec2 xy = project(c_p, nullptr, z_min, i);
    f.xy.segment<2>(2 * i) = xy;
    f.Z[i] = c_p.z();
  }
  return f;
}

}  // namespace vsing
