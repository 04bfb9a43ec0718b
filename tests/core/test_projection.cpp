// Tests of vsing/core/projection: x = X/Z, its Jacobian, and the cheirality check.
#include "vsing/core/projection.h"

#include <gtest/gtest.h>

#include "support/check_jacobian.h"

using namespace vsing;

TEST(Projection, HandValues) {
  const Vec2 xy = project(Vec3(0.2, -0.4, 2.0));
  EXPECT_DOUBLE_EQ(xy.x(), 0.1);
  EXPECT_DOUBLE_EQ(xy.y(), -0.2);
}

TEST(Projection, JacobianMatchesFiniteDifferences) {
  const Vec3 c_p(0.3, -0.2, 1.7);
  Eigen::Matrix<double, 2, 3> J;
  project(c_p, &J);
  auto f = [](const Eigen::VectorXd& p) -> Eigen::VectorXd { return project(Vec3(p)); };
  EXPECT_TRUE(test::check_jacobian("d xy / d c_p", J, f, c_p));
}

TEST(Projection, BehindCameraIsATypedError) {
  try {
    project(Vec3(0, 0, -1), nullptr, kDefaultZMin, 2);
    FAIL() << "expected BehindCameraError";
  } catch (const BehindCameraError& e) {
    EXPECT_EQ(e.point_index(), 2);
    EXPECT_DOUBLE_EQ(e.depth(), -1.0);
    EXPECT_NE(std::string(e.what()).find("point 3"), std::string::npos);
  }
  EXPECT_THROW(project(Vec3(0, 0, 0)), BehindCameraError);
  EXPECT_THROW(project(Vec3(0, 0, 1e-3), nullptr, 1e-2), BehindCameraError);
}

TEST(Projection, ObserveAndTryObserveAgree) {
  const Points3 pts = {Vec3(0.1, 0, 0), Vec3(0, 0.1, 0), Vec3(-0.1, 0, 0)};
  const Pose p = look_at(Vec3(0, 0, 1), Vec3::Zero());
  const Features f = observe(p, pts);
  Features g;
  ASSERT_TRUE(try_observe(p, pts, g));
  EXPECT_EQ((f.xy - g.xy).norm(), 0.0);
  EXPECT_EQ((f.Z - g.Z).norm(), 0.0);
  EXPECT_NEAR(f.Z[0], 1.0, 1e-15);
  const Pose away = look_at(Vec3(0, 0, 1), Vec3(0, 0, 2));
  EXPECT_FALSE(try_observe(away, pts, g));
  EXPECT_THROW(observe(away, pts), BehindCameraError);
}
