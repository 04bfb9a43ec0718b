// Tests of vsing/core/pose: quaternions, the SE(3) exponential map and look-at orientations.
#include "vsing/core/pose.h"

#include <gtest/gtest.h>

#include <random>

#include "support/check_jacobian.h"

using namespace vsing;

namespace {
Pose random_pose(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return Pose(q.toRotationMatrix(), Vec3(g(rng), g(rng), g(rng)));
}
}  // namespace

TEST(Pose, QuaternionRoundTrip) {
  std::mt19937 rng(1);
  for (int k = 0; k < 100; ++k) {
    const Pose p = random_pose(rng);
    const auto q = p.quaternion();
    const Pose r = Pose::from_quaternion(p.w_c, q.w(), q.x(), q.y(), q.z());
    EXPECT_LT((r.w_R_c - p.w_R_c).norm(), 1e-14);
    EXPECT_GE(q.w(), 0.0);
  }
}

TEST(Pose, RejectsNonUnitQuaternion) {
  EXPECT_THROW(Pose::from_quaternion(Vec3::Zero(), 1.0 + 2e-6, 0, 0, 0), Error);
  EXPECT_NO_THROW(Pose::from_quaternion(Vec3::Zero(), 1.0 + 5e-7, 0, 0, 0));
}

TEST(Pose, FrameConventionCameraFromWorld) {
  // A camera at (0,0,1) looking straight down (z_c = −z_w): the origin is 1 in front of it, on the axis.
  const Pose p = look_at(Vec3(0, 0, 1), Vec3::Zero());
  const Vec3 c_p = p.to_camera(Vec3::Zero());
  EXPECT_NEAR(c_p.x(), 0, 1e-15);
  EXPECT_NEAR(c_p.y(), 0, 1e-15);
  EXPECT_NEAR(c_p.z(), 1, 1e-15);
  EXPECT_LT((p.to_world(c_p) - Vec3::Zero()).norm(), 1e-15);
}

TEST(Pose, LookAtIsRightHandedWithYDown) {
  // Looking along +x from the origin with z up: camera x points to −y_w (right), y to −z_w (down).
  const Pose p = look_at(Vec3::Zero(), Vec3(2, 0, 0));
  EXPECT_LT((p.w_R_c.col(2) - Vec3(1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((p.w_R_c.col(0) - Vec3(0, -1, 0)).norm(), 1e-15);
  EXPECT_LT((p.w_R_c.col(1) - Vec3(0, 0, -1)).norm(), 1e-15);
  EXPECT_NEAR(p.w_R_c.determinant(), 1.0, 1e-15);
  EXPECT_THROW(look_at(Vec3(1, 2, 3), Vec3(1, 2, 3)), GeometryError);
}

TEST(Pose, LookAtRollRotatesAboutTheOpticalAxis) {
  const Pose a = look_at(Vec3(0.3, 0.1, 0.5), Vec3::Zero());
  const Pose b = look_at(Vec3(0.3, 0.1, 0.5), Vec3::Zero(), M_PI / 2);
  EXPECT_LT((a.w_R_c.col(2) - b.w_R_c.col(2)).norm(), 1e-15);
  EXPECT_NEAR(a.w_R_c.col(0).dot(b.w_R_c.col(0)), 0.0, 1e-15);
  EXPECT_LT((b.w_R_c.col(0) - a.w_R_c.col(1)).norm(), 1e-15);  // x rotated by +90° about z is y
}

TEST(Pose, ExpLogRoundTrip) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    Vec6 xi;
    for (int i = 0; i < 6; ++i) xi[i] = u(rng);
    if (k % 4 == 0) xi.tail<3>() *= 1e-7;  // the small-angle branch
    const Vec6 back = se3_log(se3_exp(xi));
    EXPECT_LT((back - xi).norm(), 1e-9 * (1 + xi.norm())) << xi.transpose();
  }
}

TEST(Pose, ExpMatchesKnownScrewMotion) {
  // A quarter turn about z with unit velocity along x: the translation follows a quarter circle,
  // V(ω)ν = (sinθ/θ, (1−cosθ)/θ, 0) for θ = π/2.
  Vec6 xi;
  xi << 1, 0, 0, 0, 0, M_PI / 2;
  const Pose T = se3_exp(xi);
  EXPECT_NEAR(T.w_c.x(), 2 / M_PI, 1e-15);
  EXPECT_NEAR(T.w_c.y(), 2 / M_PI, 1e-15);
  EXPECT_NEAR(T.w_R_c(0, 1), -1.0, 1e-15);
}

TEST(Pose, VelocityScrewMovesPointsAsMinusVMinusOmegaCrossP) {
  // d/dt c_p under w_T_c · exp(t[v]) is −ν − ω × c_p: the convention behind eq. (4).
  std::mt19937 rng(3);
  const Pose p = random_pose(rng);
  const Vec3 w_p(0.2, -0.1, 0.3);
  const Vec3 c_p = p.to_camera(w_p);
  Eigen::Matrix<double, 3, 6> J;
  J.leftCols<3>() = -Mat3::Identity();
  J.rightCols<3>() = skew(c_p);  // −ω × p = p × ω
  auto f = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return p.moved(Vec6(v), 1.0).to_camera(w_p); };
  EXPECT_TRUE(test::check_jacobian("d c_p / d v", J, f, Eigen::VectorXd::Zero(6)));
}
