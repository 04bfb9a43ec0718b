// Tests of vsing/core/eigen6 and the singular values built on it: Eigen's JacobiSVD for the σ's (1e-9
// relative away from the cylinder, issue #3's accuracy bar), Eigen's SelfAdjointEigenSolver and LU for the
// eigenvalues and the determinant, σ_min linear in the distance to the cylinder.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <random>

#include "support/random_scene.h"
#include "vsing/core/interaction.h"
#include "vsing/core/eigen6.h"
#include "vsing/core/metrics.h"

namespace vsing {
namespace {

TEST(Eigen6, SymmetricEigenvaluesAndDeterminantMatchEigen) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int t = 0; t < 500; ++t) {
    Mat6 B;
    for (int i = 0; i < 36; ++i) B.data()[i] = g(rng);
    const Mat6 S = B + B.transpose();
    const Vec6 ref = Eigen::SelfAdjointEigenSolver<Mat6>(S, Eigen::EigenvaluesOnly).eigenvalues();
    const Vec6 got = symmetric_eigenvalues6(S);
    // Backward-stable solvers: absolute agreement to a few ε‖S‖.
    const double scale = ref.cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[i], ref[i], 64 * 2.2e-16 * scale) << t;
    const double dref = B.partialPivLu().determinant();
    EXPECT_NEAR(determinant6(B), dref, 1e-12 * std::abs(dref) + 1e-14) << t;
  }
  // Repeated and zero eigenvalues (identity, rank one).
  const Vec6 id = symmetric_eigenvalues6(Mat6::Identity() * 3.0);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(id[i], 3.0);
  Vec6 u = Vec6::LinSpaced(1.0, 6.0);
  const Vec6 r1 = symmetric_eigenvalues6(u * u.transpose());
  EXPECT_NEAR(r1[5], u.squaredNorm(), 1e-13 * u.squaredNorm());
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(r1[i], 0.0, 1e-13 * u.squaredNorm());
}

TEST(Eigen6, SingularValuesWithin1e9OfJacobiSvdAwayFromTheCylinder) {
  std::mt19937 rng(5);
  int checked = 0;
  double worst = 0;
  for (int t = 0; t < 3000; ++t) {
    const Points3 pts = test::random_triangle(rng);
    const Pose p = test::random_view(rng, pts);
    const Cylinder cyl = singularity_cylinder(pts);
    if (std::abs(cyl.signed_distance(p.w_c)) < 0.05 * cyl.radius) continue;  // "away from the cylinder"
    const Mat6 L = interaction_matrix3(observe(p, pts));
    const Vec6 ref = Eigen::JacobiSVD<Mat6>(L).singularValues();
    double det = 0;
    const Vec6 got = singular_values6(L, &det);
    for (int i = 0; i < 6; ++i) {
      const double rel = std::abs(got[i] - ref[i]) / ref[i];
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 1e-9) << "trial " << t << " sigma_" << i + 1 << " cond " << ref[0] / ref[5];
    }
    EXPECT_NEAR(det, L.partialPivLu().determinant(), 1e-11 * std::abs(det));
    ++checked;
  }
  EXPECT_GT(checked, 2000);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(Eigen6, OnTheCylinderSigmaMinFollowsTheDistance) {
  // σ_min is linear in the distance d to the cylinder (domain notes: log-log slope 1): from d = 1e-4 to
  // 1e-6 (two decades) σ_min must drop two decades, which the det-based σ_6 resolves and a Gram eigenvalue
  // alone (relative accuracy ε cond²) would not.
  const Points3 pts = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  const Vec3 centroid = (pts[0] + pts[1] + pts[2]) / 3.0;
  auto smin = [&](double d) {
    const Pose p = look_at(test::centre_at_distance(pts, d, 0.5, 0.7), centroid);
    return singular_values6(interaction_matrix3(observe(p, pts)))[5];
  };
  const double slope = std::log10(smin(1e-4) / smin(1e-6)) / 2.0;
  EXPECT_NEAR(slope, 1.0, 1e-3);
}

}  // namespace
}  // namespace vsing
