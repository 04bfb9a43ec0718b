// Tests of vsing/singular/visibility: the smallest enclosing cone by hand, against a dense search over axes,
// inside the hull, and the camera's inscribed cone.
#include "vsing/singular/visibility.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace vsing::singular {
namespace {

TEST(Visibility, ConesByHand) {
  // Two points at ±45° from the z axis seen from the origin: the cone is the pair's half angle, 45°.
  EXPECT_NEAR(enclosing_cone_half_angle({Vec3(1, 0, 1), Vec3(-1, 0, 1)}, Vec3::Zero()), M_PI / 4, 1e-15);
  // An equilateral triangle at height h around the z axis, circumradius a: atan(a / h) (three boundary points).
  const double a = 0.3, h = 1.2;
  Points3 tri;
  for (int k = 0; k < 3; ++k) tri.emplace_back(a * std::cos(2 * M_PI * k / 3), a * std::sin(2 * M_PI * k / 3), h);
  EXPECT_NEAR(enclosing_cone_half_angle(tri, Vec3::Zero()), std::atan(a / h), 1e-14);
  // Adding the triangle's centre changes nothing (inside the cone).
  tri.emplace_back(0, 0, h);
  EXPECT_NEAR(enclosing_cone_half_angle(tri, Vec3::Zero()), std::atan(a / h), 1e-14);
  // Inside the points' hull (the centroid of a tetrahedron): no half-space holds them.
  const Points3 tet = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
  EXPECT_TRUE(std::isnan(enclosing_cone_half_angle(tet, Vec3::Zero())));
  EXPECT_TRUE(std::isnan(enclosing_cone_half_angle(tet, tet[0])));  // at a point
  // The regular tetrahedron's singular centre (2, 0, 0) (test_singular_set.cpp): by symmetry the cone's axis
  // is −x, and the four directions (−1, ±1, ±1)/√3 all make acos(1/√3) with it.
  EXPECT_NEAR(enclosing_cone_half_angle(tet, Vec3(2, 0, 0)), std::acos(1 / std::sqrt(3.0)), 1e-14);
}

TEST(Visibility, ConeIsTheSmallestOverADenseSearchOfAxes) {
  std::mt19937 rng(33);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 40; ++trial) {
    Points3 p;
    const int n = 4 + trial % 5;
    for (int i = 0; i < n; ++i) p.emplace_back(0.4 * g(rng), 0.4 * g(rng), 2 + 0.4 * g(rng));
    const double th = enclosing_cone_half_angle(p, Vec3::Zero());
    ASSERT_TRUE(std::isfinite(th));
    // Random axes near +z: each gives a cone at least as wide (within the rounding of acos).
    double best = 10;
    for (int k = 0; k < 20000; ++k) {
      const Vec3 a = Vec3(0.5 * g(rng), 0.5 * g(rng), 1).normalized();
      double c = 2;
      for (const Vec3& q : p) c = std::min(c, a.dot(q.normalized()));
      best = std::min(best, std::acos(c));
    }
    EXPECT_LE(th, best + 1e-12) << trial;
    EXPECT_GE(th, best - 0.02) << trial;  // the dense search comes within ~1° of it
  }
}

TEST(Visibility, CameraInscribedCone) {
  const Intrinsics k;  // 640 × 480, f = 800, centred
  EXPECT_NEAR(inscribed_half_angle(k), std::atan(240.0 / 800.0), 1e-15);
  EXPECT_TRUE(camera_sees_all(k, 0.25));
  EXPECT_FALSE(camera_sees_all(k, 0.35));
  EXPECT_FALSE(camera_sees_all(k, std::nan("")));
}

}  // namespace
}  // namespace vsing::singular
