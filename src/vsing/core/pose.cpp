// Camera poses, the SE(3) exponential map and look-at orientations.
#include "vsing/core/pose.h"

#include <cmath>
#include <sstream>

namespace vsing {

Pose Pose::from_quaternion(const Vec3& w_c, double qw, double qx, double qy, double qz, double norm_tol) {
  const double norm = std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
  if (!(std::abs(norm - 1.0) <= norm_tol)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "quaternion norm is " << norm << ", expected 1 within " << norm_tol;
    throw Error(msg.str());
  }
  const Eigen::Quaterniond q(qw / norm, qx / norm, qy / norm, qz / norm);
  return Pose(q.toRotationMatrix(), w_c);
}

Eigen::Quaterniond Pose::quaternion() const {
  Eigen::Quaterniond q(w_R_c);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

Mat3 skew(const Vec3& w) {
  Mat3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

Pose se3_exp(const Vec6& xi) {
  const Vec3 nu = xi.head<3>();
  const Vec3 w = xi.tail<3>();
  const double theta2 = w.squaredNorm();
  const double theta = std::sqrt(theta2);
  const Mat3 W = skew(w);
  const Mat3 W2 = W * W;
  double a, b, c;  // R = I + a W + b W², V = I + b W + c W²
  if (theta < 1e-5) {
    // Taylor series: truncation error below 1e-20 at this threshold.
    a = 1.0 - theta2 / 6.0;
    b = 0.5 - theta2 / 24.0;
    c = 1.0 / 6.0 - theta2 / 120.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta2;
    c = (theta - std::sin(theta)) / (theta2 * theta);
  }
  const Mat3 R = Mat3::Identity() + a * W + b * W2;
  const Mat3 V = Mat3::Identity() + b * W + c * W2;
  return Pose(R, V * nu);
}

Vec6 se3_log(const Pose& T) {
  const Eigen::AngleAxisd aa(T.w_R_c);
  const Vec3 w = aa.axis() * aa.angle();
  const double theta = aa.angle();
  const Mat3 W = skew(w);
  Mat3 V_inv;
  if (theta < 1e-5) {
    V_inv = Mat3::Identity() - 0.5 * W + (1.0 / 12.0) * W * W;
  } else {
    const double half = 0.5 * theta;
    const double k = (1.0 - half * std::cos(half) / std::sin(half)) / (theta * theta);
    V_inv = Mat3::Identity() - 0.5 * W + k * W * W;
  }
  Vec6 xi;
  xi << V_inv * T.w_c, w;
  return xi;
}

Pose Pose::moved(const Vec6& v, double dt) const { return (*this) * se3_exp(v * dt); }

Pose look_at(const Vec3& w_c, const Vec3& w_target, double roll, const Vec3& w_up) {
  const Vec3 d = w_target - w_c;
  const double dn = d.norm();
  if (!(dn > 1e-12)) throw GeometryError("look-at target coincides with the camera centre");
  const Vec3 z = d / dn;
  // (Sweeps call this per sample: a unit `up` is not renormalised, and z × up is formed once; the same
  // numbers as normalising and forming it twice, since u / 1 = u.)
  Vec3 up = w_up.squaredNorm() == 1.0 ? w_up : w_up.normalized();
  Vec3 z_up = z.cross(up);
  double z_up_norm = z_up.norm();
  if (z_up_norm < 1e-9) {
    up = Vec3::UnitX();
    z_up = z.cross(up);
    z_up_norm = z_up.norm();
  }
  // Camera y points down (away from up), x = y × z completes a right-handed frame.
  Vec3 x = z_up / z_up_norm;
  // For a camera looking horizontally with up = +z: x = z × up points to the right of the view.
  // (x right, y down, z forward is right-handed: x × y = z.)
  Vec3 y = z.cross(x);
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  if (roll != 0.0) R = R * Eigen::AngleAxisd(roll, Vec3::UnitZ()).toRotationMatrix();
  return Pose(R, w_c);
}

}  // namespace vsing
