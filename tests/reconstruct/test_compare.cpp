// Tests of vsing/reconstruct/compare: axis angle, axis offset and radius errors of two cylinders built with
// known differences, and the samples' RMS distance and inlier count computed by hand.
#include "vsing/reconstruct/compare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vsing::reconstruct {
namespace {

Cylinder cylinder(const Vec3& centre, const Vec3& axis, double radius) {
  Cylinder c;
  c.center = centre;
  c.axis = axis;
  c.radius = radius;
  return c;
}

TEST(CompareCylinders, KnownAngleOffsetAndRadius) {
  const Cylinder ref = cylinder(Vec3::Zero(), Vec3::UnitZ(), 0.2);
  // Same axis direction reversed, moved 0.01 along x, radius 0.21: angle 0 (unsigned), offset 0.01,
  // |ΔR| = 0.01, relative 0.05.
  const CylinderComparison a = compare_cylinders(cylinder(Vec3(0.01, 0, 5), -Vec3::UnitZ(), 0.21), ref, Vec3(0, 0, 1));
  EXPECT_NEAR(a.axis_angle_deg, 0.0, 1e-12);
  EXPECT_NEAR(a.axis_offset, 0.01, 1e-15);
  EXPECT_NEAR(a.radius_abs, 0.01, 1e-15);
  EXPECT_NEAR(a.radius_rel, 0.05, 1e-14);
  // An axis through the origin tilted by 1e-6 rad about y: the angle is 1e-6·180/π degrees (atan2 keeps a
  // tiny angle accurate, acos would lose it), and at z = 1 the reference axis point (0, 0, 1) is sin(1e-6)
  // from the tilted axis.
  const double t = 1e-6;
  const CylinderComparison b =
      compare_cylinders(cylinder(Vec3::Zero(), Vec3(std::sin(t), 0, std::cos(t)), 0.2), ref, Vec3(0.3, 0.4, 1));
  EXPECT_NEAR(b.axis_angle_deg, t * 180.0 / M_PI, 1e-9 * t * 180.0 / M_PI);
  EXPECT_NEAR(b.axis_offset, std::sin(t), 1e-18);
  EXPECT_EQ(b.radius_abs, 0.0);
  // Perpendicular axes: 90 degrees.
  EXPECT_NEAR(compare_cylinders(cylinder(Vec3::Zero(), Vec3::UnitX(), 0.2), ref, Vec3::Zero()).axis_angle_deg, 90.0,
              1e-12);
}

TEST(CompareCylinders, RmsDistanceAndInliersByHand) {
  const Cylinder c = cylinder(Vec3::Zero(), Vec3::UnitZ(), 1.0);
  // Signed distances ρ − R: 0 (on), +0.5 (outside), −0.5 (inside), +2 (far): RMS = √((0 + .25 + .25 + 4)/4) = √1.125.
  const Points3 pts = {Vec3(1, 0, 3), Vec3(0, 1.5, -2), Vec3(-0.5, 0, 0), Vec3(0, -3, 1)};
  EXPECT_NEAR(rms_distance(pts, c), std::sqrt(1.125), 1e-15);
  EXPECT_EQ(count_inliers(pts, c, 0.0), 1u);
  EXPECT_EQ(count_inliers(pts, c, 0.5), 3u);  // |d| <= eps: the ±0.5 points are in
  EXPECT_EQ(count_inliers(pts, c, 2.0), 4u);
  EXPECT_EQ(rms_distance({}, c), 0.0);
}

}  // namespace
}  // namespace vsing::reconstruct
