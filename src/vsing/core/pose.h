// Camera pose w_T_c (rotation whose columns are the camera axes in the world, and the camera centre),
// the SE(3) exponential map that integrates a camera-frame velocity screw, and look-at orientations.
#pragma once

#include <Eigen/Geometry>

#include "vsing/core/types.h"

namespace vsing {

/// Rigid transform w_T_c: a point in the camera frame is c_p = w_R_cᵀ (w_p − w_c).
struct Pose {
  Mat3 w_R_c = Mat3::Identity();
  Vec3 w_c = Vec3::Zero();  ///< camera centre in the world frame

  Pose() = default;
  Pose(const Mat3& w_R_c_, const Vec3& w_c_) : w_R_c(w_R_c_), w_c(w_c_) {}

  /// From the camera centre and a unit quaternion (qw, qx, qy, qz) of w_R_c.
  /// Throws vsing::Error when | ‖q‖ − 1 | > norm_tol (a non-unit quaternion is a data error, not rescaled).
  static Pose from_quaternion(const Vec3& w_c, double qw, double qx, double qy, double qz,
                              double norm_tol = 1e-6);

  /// Unit quaternion of w_R_c with qw >= 0.
  Eigen::Quaterniond quaternion() const;

  /// c_p = w_R_cᵀ (w_p − w_c).
  Vec3 to_camera(const Vec3& w_p) const { return w_R_c.transpose() * (w_p - w_c); }
  /// w_p = w_R_c c_p + w_c.
  Vec3 to_world(const Vec3& c_p) const { return w_R_c * c_p + w_c; }

  Pose operator*(const Pose& b) const { return Pose(w_R_c * b.w_R_c, w_R_c * b.w_c + w_c); }
  Pose inverse() const { return Pose(w_R_c.transpose(), -(w_R_c.transpose() * w_c)); }

  /// Right-multiplied motion w_T_c · exp(dt [v]) with v = (vx, vy, vz, ωx, ωy, ωz) in the camera frame
  /// (ViSP's vpExponentialMap::direct).
  Pose moved(const Vec6& v, double dt) const;
};

/// SE(3) exponential of the twist ξ = (ν, ω): rotation exp([ω]×), translation V(ω) ν.
Pose se3_exp(const Vec6& xi);

/// SE(3) logarithm: the twist ξ with se3_exp(ξ) = T (rotation angle < π).
Vec6 se3_log(const Pose& T);

/// Skew-symmetric matrix [w]× with [w]× u = w × u.
Mat3 skew(const Vec3& w);

/// Orientation whose optical axis (camera z) points from w_c to w_target, camera x as horizontal as
/// `w_up` allows (camera y points "down", away from w_up), then rolled by `roll` radians about the optical axis.
/// Throws vsing::GeometryError when the target coincides with the centre. When the optical axis is parallel
/// to w_up, the world x axis replaces w_up.
Pose look_at(const Vec3& w_c, const Vec3& w_target, double roll = 0.0, const Vec3& w_up = Vec3::UnitZ());

}  // namespace vsing
