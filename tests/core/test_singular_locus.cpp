// Tests of vsing/core/singular_locus: distances by hand, and every segment's closest approach against a
// dense sampling of the same segment (1e5 points: the sampled minimum bounds the exact one from above, within
// the sampling step times the distance's Lipschitz constant 1 of |b − a|).
#include "vsing/core/singular_locus.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace vsing;

namespace {
Cylinder unit_z_cylinder(double r) {
  Cylinder c;
  c.center = Vec3(1, 2, 3);
  c.axis = Vec3::UnitZ();
  c.radius = r;
  return c;
}
// min over 1e5 + 1 samples of |distance| on [a, b], and the number of sign changes of the signed distance.
std::pair<double, int> sampled(const SingularLocus& s, const Vec3& a, const Vec3& b) {
  const int N = 100000;
  double best = std::numeric_limits<double>::infinity();
  int changes = 0;
  double prev = s.distance(a);
  for (int i = 0; i <= N; ++i) {
    const double d = s.distance(a + (b - a) * (static_cast<double>(i) / N));
    best = std::min(best, std::abs(d));
    if (i > 0 && (d < 0) != (prev < 0)) ++changes;
    prev = d;
  }
  return {best, changes};
}
}  // namespace

TEST(SingularLocus, DistancesByHand) {
  const SingularLocus cyl = SingularLocus::of_cylinder(unit_z_cylinder(0.5));
  EXPECT_EQ(cyl.kind, SingularLocus::Kind::Cylinder);
  EXPECT_DOUBLE_EQ(cyl.distance(Vec3(1 + 2, 2, -7)), 1.5);   // ρ = 2, r = 0.5; the axis coordinate is free
  EXPECT_DOUBLE_EQ(cyl.distance(Vec3(1, 2, 40)), -0.5);      // on the axis
  const SingularLocus pts = SingularLocus::of_points({Vec3(0, 0, 0), Vec3(3, 0, 0)});
  EXPECT_EQ(pts.kind, SingularLocus::Kind::Points);
  EXPECT_DOUBLE_EQ(pts.distance(Vec3(2, 0, 0)), 1.0);
  EXPECT_DOUBLE_EQ(pts.distance(Vec3(0, 3, 4)), 5.0);
  EXPECT_EQ(SingularLocus::of_points({}).kind, SingularLocus::Kind::None);
  EXPECT_TRUE(std::isinf(SingularLocus::none().distance(Vec3(0, 0, 0))));
  EXPECT_TRUE(std::isinf(SingularLocus::none().closest_approach(Vec3(0, 0, 0), Vec3(1, 0, 0)).distance));
  EXPECT_STREQ(to_string(SingularLocus::Kind::Points), "points");
  EXPECT_STREQ(to_string(SingularLocus::Kind::Cylinder), "cylinder");
  EXPECT_STREQ(to_string(SingularLocus::Kind::None), "none");
}

TEST(SingularLocus, SegmentByHand) {
  const SingularLocus cyl = SingularLocus::of_cylinder(unit_z_cylinder(1.0));
  // A chord passing the axis at ρ = 0.5 with both ends outside: it enters and leaves (distance 0, crosses).
  SegmentApproach s = cyl.closest_approach(Vec3(1 - 3, 2.5, 0), Vec3(1 + 3, 2.5, 9));
  EXPECT_EQ(s.distance, 0.0);
  EXPECT_TRUE(s.crosses);
  EXPECT_NEAR(s.t, (3 - std::sqrt(0.75)) / 6, 1e-15);  // the first point where ρ = 1
  // The same line 2 from the axis: min ρ − r = 1 at the middle, no crossing.
  s = cyl.closest_approach(Vec3(1 - 3, 4, 0), Vec3(1 + 3, 4, 0));
  EXPECT_NEAR(s.distance, 1.0, 1e-15);
  EXPECT_NEAR(s.t, 0.5, 1e-15);
  EXPECT_FALSE(s.crosses);
  // Inside, along a radius: r − ρ_max at the outer end.
  s = cyl.closest_approach(Vec3(1, 2, 0), Vec3(1.25, 2, 0));
  EXPECT_NEAR(s.distance, 0.75, 1e-15);
  EXPECT_EQ(s.t, 1.0);
  const SingularLocus pts = SingularLocus::of_points({Vec3(0, 1, 0), Vec3(10, 10, 10)});
  s = pts.closest_approach(Vec3(-1, 0, 0), Vec3(3, 0, 0));
  EXPECT_NEAR(s.distance, 1.0, 1e-15);
  EXPECT_NEAR(s.t, 0.25, 1e-15);
  s = pts.closest_approach(Vec3(2, 0, 0), Vec3(2, 0, 0));  // a point: its own distance
  EXPECT_NEAR(s.distance, std::sqrt(5.0), 1e-15);
}

TEST(SingularLocus, SegmentsMatchDenseSampling) {
  std::mt19937 rng(30);
  std::normal_distribution<double> g;
  auto rv = [&] { return Vec3(g(rng), g(rng), g(rng)); };
  for (int k = 0; k < 300; ++k) {
    SingularLocus s;
    if (k % 2 == 0) {
      Cylinder c;
      c.center = rv();
      c.axis = rv().normalized();
      c.radius = 0.2 + std::abs(g(rng));
      s = SingularLocus::of_cylinder(c);
    } else {
      s = SingularLocus::of_points({rv(), rv(), rv()});
    }
    const Vec3 a = rv(), b = (k % 5 == 0) ? a + 1e-3 * rv() : rv();
    const SegmentApproach exact = s.closest_approach(a, b);
    const auto [ref, changes] = sampled(s, a, b);
    // The sampled minimum is an upper bound, at most one step (|b − a| / 1e5) above the exact one.
    EXPECT_LE(exact.distance, ref + 1e-12) << k;
    EXPECT_GE(exact.distance, ref - (b - a).norm() / 1e5 - 1e-12) << k;
    EXPECT_NEAR(std::abs(s.distance(a + exact.t * (b - a))), exact.distance, 1e-9) << k;
    if (s.kind == SingularLocus::Kind::Cylinder && changes > 0) EXPECT_TRUE(exact.crosses) << k;
    if (s.kind == SingularLocus::Kind::Cylinder && exact.crosses) EXPECT_EQ(exact.distance, 0.0) << k;
  }
}
