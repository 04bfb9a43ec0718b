// SE(3) adjoints and the inverse right Jacobian (Bernoulli series).
#include "vsing/temporal/se3_jacobians.h"
#include "vsing/core/format_number.h"

#include <cmath>

namespace vsing::temporal {

Mat6 adjoint(const Pose& T) {
  Mat6 A = Mat6::Zero();
  A.topLeftCorner<3, 3>() = T.w_R_c;
  A.topRightCorner<3, 3>() = skew(T.w_c) * T.w_R_c;
  A.bottomRightCorner<3, 3>() = T.w_R_c;
  return A;
}

Mat6 small_adjoint(const Vec6& xi) {
  Mat6 a = Mat6::Zero();
  const Mat3 W = skew(xi.tail<3>());
  a.topLeftCorner<3, 3>() = W;
  a.topRightCorner<3, 3>() = skew(xi.head<3>());
  a.bottomRightCorner<3, 3>() = W;
  return a;
}

Mat6 right_jacobian_inverse(const Vec6& xi) {
  const double theta = xi.tail<3>().norm();
  if (!(theta <= 1.0))
    throw GeometryError("relative rotation of " + format_number(theta) +
                        " rad between consecutive poses: a motion prior needs steps below 1 rad");
  // Bₙ/n! for even n = 2..20 (Bernoulli numbers B2 = 1/6, B4 = −1/30, …, B20 = −174611/330).
  static const double c[] = {1.0 / 12.0,
                             -1.0 / 720.0,
                             1.0 / 30240.0,
                             -1.0 / 1209600.0,
                             1.0 / 47900160.0,
                             -691.0 / 1307674368000.0,
                             1.0 / 74724249600.0,
                             -3617.0 / 10670622842880000.0,
                             43867.0 / 5109094217170944000.0,
                             -174611.0 / 802857662698291200000.0};
  const Mat6 a = small_adjoint(xi);
  const Mat6 a2 = a * a;
  Mat6 J = Mat6::Identity() + 0.5 * a;
  Mat6 p = a2;
  for (double ck : c) {
    J += ck * p;
    p = p * a2;
  }
  return J;
}

Vec6 relative_twist(const Pose& T_a, const Pose& T_b, Mat6* J_r_a, Mat6* J_r_b) {
  const Vec6 r = se3_log(T_a.inverse() * T_b);
  if (J_r_a || J_r_b) {
    const Mat6 Jri = right_jacobian_inverse(r);
    if (J_r_b) *J_r_b = Jri;
    if (J_r_a) *J_r_a = -Jri * adjoint(se3_exp(-r));
  }
  return r;
}

}  // namespace vsing::temporal
