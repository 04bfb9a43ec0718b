// Tests of vsing/core/cylinder: circumcircle by hand, on random triangles, degenerate inputs.
#include "vsing/core/cylinder.h"

#include <gtest/gtest.h>

#include <random>

#include "support/random_scene.h"

using namespace vsing;

TEST(Cylinder, EquilateralTriangleByHand) {
  // Side s: circumradius s/√3, area √3 s²/4, centre at the centroid.
  const double s = 0.2;
  const Points3 pts = {Vec3(0, 0, 1), Vec3(s, 0, 1), Vec3(s / 2, s * std::sqrt(3.0) / 2, 1)};
  const Cylinder c = singularity_cylinder(pts);
  EXPECT_NEAR(c.radius, s / std::sqrt(3.0), 1e-15);
  EXPECT_LT((c.center - Vec3(s / 2, s / (2 * std::sqrt(3.0)), 1)).norm(), 1e-15);
  EXPECT_LT((c.axis - Vec3::UnitZ()).norm(), 1e-15);  // counter-clockwise seen from +z
  EXPECT_NEAR(triangle_geometry(pts[0], pts[1], pts[2]).area, std::sqrt(3.0) * s * s / 4, 1e-16);
}

TEST(Cylinder, RightTriangleHasItsCentreOnTheHypotenuse) {
  const Points3 pts = {Vec3(0, 0, 0), Vec3(0.3, 0, 0), Vec3(0, 0.4, 0)};
  const Cylinder c = singularity_cylinder(pts);
  EXPECT_NEAR(c.radius, 0.25, 1e-15);
  EXPECT_LT((c.center - Vec3(0.15, 0.2, 0)).norm(), 1e-15);
}

TEST(Cylinder, PassesThroughThePointsOnRandomTriangles) {
  std::mt19937 rng(31);
  for (int k = 0; k < 500; ++k) {
    const Points3 pts = test::random_triangle(rng, k % 2 ? 0.01 : 3.0);
    const Cylinder c = singularity_cylinder(pts);
    for (const auto& p : pts) EXPECT_NEAR(c.signed_distance(p), 0.0, 1e-12 * c.radius);
    for (const auto& p : pts) EXPECT_NEAR(c.axis.dot(p - c.center), 0.0, 1e-12 * c.radius);
    EXPECT_NEAR(c.axis.norm(), 1.0, 1e-15);
  }
}

TEST(Cylinder, SignedDistanceIsNegativeInside) {
  const Points3 pts = {Vec3(0, 0, 0), Vec3(0.3, 0, 0), Vec3(0, 0.4, 0)};
  const Cylinder c = singularity_cylinder(pts);
  EXPECT_NEAR(c.signed_distance(Vec3(0.15, 0.2, 7.0)), -0.25, 1e-15);
  EXPECT_NEAR(c.signed_distance(Vec3(0.15, 0.7, -2.0)), 0.25, 1e-15);
  EXPECT_GT(det_identity_rhs(pts, Vec3(0.15, 0.2, 1)), 0.0);
  EXPECT_LT(det_identity_rhs(pts, Vec3(0.15, 0.7, 1)), 0.0);
}

TEST(Cylinder, DegenerateTrianglesAreClearErrors) {
  const Vec3 a(0, 0, 0), b(1, 1, 1);
  try {
    triangle_geometry(a, b, Vec3(2, 2, 2));
    FAIL();
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos);
  }
  try {
    triangle_geometry(a, b, b);
    FAIL();
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("coincide"), std::string::npos);
  }
  EXPECT_THROW(singularity_cylinder(Points3{a, b}), GeometryError);
  EXPECT_NO_THROW(triangle_geometry(a, b, Vec3(2, 2, 2.01)));
}
