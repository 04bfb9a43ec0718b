// The signed field g = det(L)(Z1Z2Z3)³ computed from the core model, checked against the closed form
// (2A)²(r² − ρ²) (core det_identity_rhs, an independent derivation), its orientation independence, its
// gradient, the automatic box and thread-independent sampling.
#include "vsing/reconstruct/signed_field.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/LU>
#include <random>

#include "support/random_scene.h"
#include "vsing/core/interaction.h"

namespace vsing::reconstruct {
namespace {

double scale_of(const Points3& p) {
  const TriangleGeometry t = triangle_geometry(p[0], p[1], p[2]);
  return std::pow(2 * t.area * t.circumradius, 2);  // |g| ~ (2A)² r² near the cylinder
}

TEST(SignedField, MatchesClosedForm) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const double scale = std::pow(10.0, 3 * u(rng));
    const Points3 p = test::random_triangle(rng, scale);
    const Cylinder cyl = singularity_cylinder(p);
    const Vec3 c = cyl.center + cyl.radius * Vec3(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const double g = signed_field(p, c);
    // Relative 1e-9 of the field's scale: LU of L (cond up to ~1e4 here) times ε, with margin.
    EXPECT_NEAR(g, det_identity_rhs(p, c), 1e-9 * scale_of(p)) << trial;
  }
}

TEST(SignedField, IndependentOfOrientation) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const Points3 p = test::random_triangle(rng, 0.1);
    const Pose w_T_c = test::random_view(rng, p);  // random orientation, all points in front
    const Features f = observe(w_T_c, p);
    const double z3 = f.Z[0] * f.Z[1] * f.Z[2];
    const double direct = interaction_matrix3(f).partialPivLu().determinant() * z3 * z3 * z3;
    EXPECT_NEAR(signed_field(p, w_T_c.w_c), direct, 1e-9 * scale_of(p)) << trial;
  }
}

TEST(SignedField, GradientMatchesClosedForm) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Points3 p = test::random_triangle(rng, 0.2);
    const Cylinder cyl = singularity_cylinder(p);
    const TriangleGeometry t = triangle_geometry(p[0], p[1], p[2]);
    const Vec3 c = test::centre_at_distance(p, 0.1 * cyl.radius, cyl.radius, 0.3 * trial);
    // ∇[(2A)²(r² − ρ²)] = −2 (2A)² (c − axis_point(c)).
    const Vec3 expected = -2 * std::pow(2 * t.area, 2) * (c - cyl.axis_point(c));
    const Vec3 got = signed_field_gradient(p, c, 1e-4 * cyl.radius);
    // g is quadratic: central differences are exact up to rounding ε·|g|/h ≈ 1e-12·|∇g|·r/h.
    EXPECT_LE((got - expected).norm(), 1e-6 * expected.norm()) << trial;
  }
}

TEST(SignedField, NaNWhenUndefined) {
  const Points3 p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  EXPECT_TRUE(std::isnan(signed_field(p, (p[0] + p[1] + p[2]) / 3.0)));  // at the look-at target
  EXPECT_TRUE(std::isnan(signed_field(p, Vec3(1, 0, 0))));               // a point at the centre: Z = 0
}

TEST(AutoBox, PlaneFrameAroundTheCylinder) {
  const Points3 p = {Vec3(1.1, 0.2, 3.0), Vec3(0.7, 0.5, 3.1), Vec3(0.8, -0.1, 2.7)};
  const Cylinder cyl = singularity_cylinder(p);
  AutoBoxOptions o;
  o.cells = 40;
  const SweepBox b = auto_box(p, o);
  // In-plane sides are the longest (4 r vs 1.8 r): 40 cells → 41 nodes; height 1.8 r / (4 r / 40) = 18 cells.
  EXPECT_EQ(b.n[0], 41);
  EXPECT_EQ(b.n[1], 41);
  EXPECT_EQ(b.n[2], 19);
  EXPECT_NEAR(b.extent()[0], 4 * cyl.radius, 1e-12);
  EXPECT_NEAR(std::abs(b.w_R_b.col(2).dot(cyl.axis)), 1.0, 1e-12);
  EXPECT_TRUE(b.contains(cyl.center + cyl.radius * cyl.axis));
  EXPECT_FALSE(b.contains(cyl.center));  // h = 0 is below h_min = 0.2 r
  EXPECT_TRUE(b.contains(cyl.center + 0.2 * cyl.radius * cyl.axis + 1.9 * cyl.radius * b.w_R_b.col(0)));
  o.frame = BoxFrame::World;
  const SweepBox w = auto_box(p, o);
  EXPECT_TRUE(w.w_R_b.isIdentity(0));
  for (int k = 0; k < 8; ++k) {
    const Vec3 e = b.extent();
    EXPECT_TRUE(w.contains(b.origin + b.w_R_b * Vec3(k & 1 ? e[0] : 0, k & 2 ? e[1] : 0, k & 4 ? e[2] : 0), 1e-9)) << k;
  }
}

TEST(AutoBox, DegeneratePointsThrow) {
  EXPECT_THROW(auto_box({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)}), GeometryError);
  EXPECT_THROW(sample_signed_field({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0)}, SweepBox{}), GeometryError);
  EXPECT_THROW(sample_signed_field({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)}, SweepBox{}), GeometryError);
}

TEST(SampleSignedField, SameValuesForAnyThreadCount) {
  const Points3 p = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  AutoBoxOptions o;
  o.cells = 20;
  o.frame = BoxFrame::World;
  const SweepBox b = auto_box(p, o);
  const GridField many = sample_signed_field(p, b);
  GridField one;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    one = sample_signed_field(p, b);
  }
  ASSERT_EQ(many.value.size(), b.size());
  EXPECT_EQ(0, std::memcmp(many.value.data(), one.value.data(), many.value.size() * sizeof(double)));
  // Node values are the field at the nodes.
  EXPECT_EQ(many.value[b.index(3, 5, 7)], signed_field(p, b.node(3, 5, 7)));
}

}  // namespace
}  // namespace vsing::reconstruct
