// Perspective projection of world points into normalized image coordinates, with a cheirality check.
#pragma once

#include "vsing/core/pose.h"

namespace vsing {

/// Smallest depth accepted in front of the camera (metres, in the points' unit).
inline constexpr double kDefaultZMin = 1e-9;

/// Normalized image coordinates x = X/Z, y = Y/Z of a camera-frame point (eq. 2).
/// J_xy_cp, when given, receives ∂(x, y)/∂c_p = [1/Z 0 −x/Z; 0 1/Z −y/Z].
/// Throws BehindCameraError (index `point_index`) when Z <= z_min.
Vec2 project(const Vec3& c_p, Eigen::Matrix<double, 2, 3>* J_xy_cp = nullptr, double z_min = kDefaultZMin,
             int point_index = 0);

/// The features that n world points give in one camera pose: image coordinates and depths.
struct Features {
  VecX xy;  ///< (x1, y1, x2, y2, ...), size 2n
  VecX Z;   ///< depths (Z1, ..., Zn), size n
  int size() const { return static_cast<int>(Z.size()); }
};

/// Projects every world point; throws BehindCameraError for the first point with Z <= z_min.
Features observe(const Pose& w_T_c, const Points3& w_points, double z_min = kDefaultZMin);

/// As observe(), but returns false (and leaves `out` partially filled) instead of throwing.
bool try_observe(const Pose& w_T_c, const Points3& w_points, Features& out, double z_min = kDefaultZMin);

}  // namespace vsing
