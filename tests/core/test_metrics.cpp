// Tests of vsing/core/metrics: the Gram + determinant singular values against a Jacobi SVD, the stable
// forms of det F and λ_min next to the cylinder, rank 5 on it, the det-L identity and its sign flip.
#include "vsing/core/metrics.h"

#include <gtest/gtest.h>

#include <cstring>

#include <Eigen/SVD>
#include <Eigen/Eigenvalues>
#include <random>

#include "support/random_scene.h"
#include "vsing/core/fisher.h"
#include "vsing/core/interaction.h"

using namespace vsing;

namespace {
Mat6 L_at(const Points3& pts, const Pose& p) { return interaction_matrix3(observe(p, pts)); }
}  // namespace

TEST(Metrics, SingularValuesMatchJacobiSvdAwayFromTheCylinder) {
  std::mt19937 rng(11);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Points3 pts = test::random_triangle(rng);
    const Pose p = test::random_view(rng, pts);
    if (std::abs(singularity_cylinder(pts).signed_distance(p.w_c)) < 0.05 * singularity_cylinder(pts).radius) continue;
    const Mat6 L = L_at(pts, p);
    const Metrics m = compute_metrics3(L, Vec6::Ones());
    const Vec6 ref = Eigen::JacobiSVD<Mat6>(L).singularValues();
    // Issue #2: σ's within 1e-9 relative of a reference SVD away from the cylinder.
    for (int i = 0; i < 6; ++i) ASSERT_NEAR(m.sigma[i], ref[i], 1e-9 * ref[i]) << "k=" << k << " i=" << i;
    EXPECT_NEAR(m.det_L, L.determinant(), 1e-9 * std::abs(L.determinant()));
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(Metrics, FisherMetricsMatchTheirDefinitions) {
  std::mt19937 rng(12);
  const Points3 pts = test::random_triangle(rng);
  const Pose p = test::random_view(rng, pts);
  const Mat6 L = L_at(pts, p);
  Vec6 s;
  s << 4, 1, 2, 3, 0.5, 6;  // anisotropic, per-point noise
  const Metrics m = compute_metrics3(L, s);
  const Mat6 F = L.transpose() * s.asDiagonal() * L;
  Eigen::SelfAdjointEigenSolver<Mat6> es(F);
  EXPECT_NEAR(m.trace_F, F.trace(), 1e-12 * F.trace());
  EXPECT_NEAR(m.det_F, F.determinant(), 1e-8 * std::abs(F.determinant()));
  EXPECT_NEAR(m.logdet_F, std::log(F.determinant()), 1e-9);
  EXPECT_NEAR(m.lambda_min_F, es.eigenvalues()[0], 1e-8 * es.eigenvalues()[0]);
  EXPECT_NEAR(m.lambda_max_F, es.eigenvalues()[5], 1e-10 * es.eigenvalues()[5]);
  // General (dynamic) path on the same L agrees with the square path.
  const Metrics g = compute_metrics(MatX6(L), VecX(s));
  EXPECT_NEAR(g.lambda_min_F, m.lambda_min_F, 1e-9 * m.lambda_min_F);
  EXPECT_NEAR(g.trace_F, m.trace_F, 1e-12 * m.trace_F);
}

// The batched compute_metrics3 (what sweeps use) equals the one-matrix one bit for bit, for isotropic and
// anisotropic noise, and writes only the lanes it is asked for.
TEST(Metrics, BatchedMetricsEqualTheOneMatrixMetricsBitForBit) {
  std::mt19937 rng(31);
  Vec6 aniso;
  aniso << 4, 1, 2, 3, 0.5, 6;
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (const Vec6& s : {Vec6(Vec6::Constant(2.5)), aniso})
    for (int b = 0; b < 8; ++b) {
      Batch6 batch;
      Mat6 L[kLanes6];
      for (int k = 0; k < kLanes6; ++k) {
        const Points3 pts = test::random_triangle(rng);
        L[k] = L_at(pts, test::random_view(rng, pts));
        if (k == 5) L[k] = L_at(pts, look_at(test::centre_at_distance(pts, 0.0, 0.5, 1.0), pts[0]));  // on the cylinder
        batch.set(k, L[k]);
      }
      const int lanes = b == 7 ? 5 : kLanes6;
      Metrics out[kLanes6];
      out[kLanes6 - 1].trace_F = -1.0;  // must stay untouched when lanes < kLanes6
      compute_metrics3(batch, s, kDefaultRankRtol, out, lanes);
      for (int k = 0; k < lanes; ++k) {
        const Metrics m = compute_metrics3(L[k], s);
        for (int i = 0; i < 6; ++i) EXPECT_TRUE(same(out[k].sigma[i], m.sigma[i])) << k;
        EXPECT_EQ(out[k].rank, m.rank);
        for (auto [x, y] : {std::pair{out[k].cond, m.cond}, {out[k].det_L, m.det_L}, {out[k].trace_F, m.trace_F},
                            {out[k].det_F, m.det_F}, {out[k].logdet_F, m.logdet_F},
                            {out[k].lambda_min_F, m.lambda_min_F}, {out[k].lambda_max_F, m.lambda_max_F}})
          EXPECT_TRUE(same(x, y)) << "lane " << k << ": " << x << " vs " << y;
      }
      if (lanes < kLanes6) {
        EXPECT_EQ(out[kLanes6 - 1].trace_F, -1.0);
      }
    }
}

TEST(Metrics, DetIdentityHoldsOnRandomTrianglesAndPoses) {
  // det(L)·(Z1 Z2 Z3)³ = (2A)² (r² − ρ²)  (a closed form found numerically, not a published one), checked here over 3000 random cases.
  std::mt19937 rng(13);
  double worst = 0;
  for (int k = 0; k < 3000; ++k) {
    const Points3 pts = test::random_triangle(rng, k % 3 == 0 ? 1.0 : 0.1);
    const Pose p = test::random_view(rng, pts);
    const Features f = observe(p, pts);
    const double lhs = interaction_matrix3(f).determinant() * std::pow(f.Z.prod(), 3);
    const double rhs = det_identity_rhs(pts, p.w_c);
    const TriangleGeometry t = triangle_geometry(pts[0], pts[1], pts[2]);
    const double scale = 4 * t.area * t.area * t.circumradius * t.circumradius;  // |rhs| on the axis
    worst = std::max(worst, std::abs(lhs - rhs) / scale);
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(Metrics, RankFiveAndTinySigmaMinOnTheCylinder) {
  std::mt19937 rng(14);
  for (int k = 0; k < 200; ++k) {
    const Points3 pts = test::random_triangle(rng);
    const Cylinder cyl = singularity_cylinder(pts);
    const Vec3 c = test::centre_at_distance(pts, 0.0, cyl.radius * (1 + k % 3), 0.7 + k);
    const Pose p = look_at(c, (pts[0] + pts[1] + pts[2]) / 3.0, 0.1 * k);
    Features f;
    if (!try_observe(p, pts, f)) continue;
    const Metrics m = compute_metrics3(interaction_matrix3(f), Vec6::Ones());
    // Issue #2: σ_min/σ_max below 1e-10 for a camera exactly on the cylinder.
    EXPECT_LT(m.sigma_min() / m.sigma_max(), 1e-10) << k;
    EXPECT_EQ(m.rank, 5) << k;
    EXPECT_GT(m.sigma[4] / m.sigma[0], 1e-6) << k;  // exactly one direction is lost
  }
}

TEST(Metrics, SignOfDetLFlipsAcrossTheCylinderWhateverTheOrientation) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 200; ++k) {
    const Points3 pts = test::random_triangle(rng);
    const Cylinder cyl = singularity_cylinder(pts);
    const double h = cyl.radius * (1 + 2 * u(rng)), phi = 2 * M_PI * u(rng), d = 1e-3 * cyl.radius;
    const Vec3 target = (pts[0] + pts[1] + pts[2]) / 3.0;
    const Pose in = look_at(test::centre_at_distance(pts, -d, h, phi), target, 6 * u(rng));
    const Pose out = look_at(test::centre_at_distance(pts, +d, h, phi), target, 6 * u(rng));
    Features fi, fo;
    if (!try_observe(in, pts, fi) || !try_observe(out, pts, fo)) continue;
    EXPECT_GT(interaction_matrix3(fi).determinant(), 0.0) << k;  // positive inside (rhs > 0)
    EXPECT_LT(interaction_matrix3(fo).determinant(), 0.0) << k;
  }
}

TEST(Metrics, SigmaMinIsLinearAndLambdaMinQuadraticNearTheCylinder) {
  // Shared notes: log-log slope of σ_min vs distance is 1, of det F and λ_min 2. Fit over d = 1e-7..1e-3 r.
  const Points3 pts = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  const Cylinder cyl = singularity_cylinder(pts);
  std::vector<double> ld, ls, ll, lf;
  for (double e = -7; e <= -3; e += 0.5) {
    const double d = std::pow(10.0, e) * cyl.radius;
    const Pose p = look_at(test::centre_at_distance(pts, d, 0.5, 1.0), Vec3::Zero());
    const Metrics m = compute_metrics3(interaction_matrix3(observe(p, pts)), Vec6::Ones());
    ld.push_back(std::log(d));
    ls.push_back(std::log(m.sigma_min()));
    ll.push_back(std::log(m.lambda_min_F));
    lf.push_back(std::log(m.det_F));
  }
  auto slope = [&](const std::vector<double>& y) {
    const int n = static_cast<int>(ld.size());
    double mx = 0, my = 0;
    for (int i = 0; i < n; ++i) mx += ld[i] / n, my += y[i] / n;
    double sxy = 0, sxx = 0;
    for (int i = 0; i < n; ++i) sxy += (ld[i] - mx) * (y[i] - my), sxx += (ld[i] - mx) * (ld[i] - mx);
    return sxy / sxx;
  };
  EXPECT_NEAR(slope(ls), 1.0, 1e-3);
  EXPECT_NEAR(slope(ll), 2.0, 2e-3);
  EXPECT_NEAR(slope(lf), 2.0, 2e-3);
}

TEST(Metrics, NonSquareLUsesTheGeneralPath) {
  const Points3 four = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0), Vec3(0.02, 0.03, 0.05)};
  const Pose p = look_at(Vec3(0.05, 0.02, 0.6), Vec3::Zero());
  const MatX6 L = interaction_matrix(observe(p, four));
  const Metrics m = compute_metrics(L, VecX::Ones(8));
  const auto ref = Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(L)).singularValues();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(m.sigma[i], ref[i], 1e-12 * ref[0]);
  EXPECT_TRUE(std::isnan(m.det_L));
  EXPECT_EQ(m.rank, 6);
  // Two points: rank 4, σ_5 = σ_6 = 0, F singular.
  const Points3 two = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0)};
  const Metrics m2 = compute_metrics(interaction_matrix(observe(p, two)), VecX::Ones(4));
  EXPECT_EQ(m2.rank, 4);
  EXPECT_EQ(m2.sigma_min(), 0.0);
  EXPECT_EQ(m2.lambda_min_F, 0.0);
  EXPECT_TRUE(std::isinf(m2.cond));
}

TEST(Metrics, TallLThroughQrMatchesJacobiSvdAndKeepsSigmaMinNearASingularCentre) {
  // n >= 4: σ(L) from the 6 × 6 R of L = QR. Against Eigen's Jacobi SVD of L itself on random scenes (4 to
  // 16 points, uniform and non-uniform S), and next to IJCV 2021 scene 1's published singular centre
  // C = (1.009595331, -0.08231952894, 2.504038525), where σ_min → 0 linearly with the distance: σ_min keeps
  // its relative accuracy there (the determinant route of singular_values6), as the SVD's.
  std::mt19937 rng(4);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 4 + trial % 13;
    Points3 pts;
    for (int i = 0; i < n; ++i) pts.emplace_back(0.1 * g(rng), 0.1 * g(rng), 0.05 * g(rng));
    const Pose p = look_at(Vec3(0.3 * g(rng), 0.3 * g(rng), 0.8), Vec3::Zero());
    const MatX6 L = interaction_matrix(observe(p, pts));
    VecX s = VecX::Constant(2 * n, 4.0);
    if (trial % 2) s = VecX::Random(2 * n).cwiseAbs() + VecX::Constant(2 * n, 0.5);
    const Metrics m = compute_metrics(L, s);
    const auto ref = Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(L)).singularValues();
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(m.sigma[i], ref[i], 1e-12 * ref[0]) << trial << " " << i;
    EXPECT_NEAR(m.sigma_min(), ref[5], 1e-9 * ref[5]) << trial;
    // F = Lᵀ S L: λ_min and λ_max against a symmetric eigen-solver of the matrix itself.
    const Mat6 F = L.transpose() * s.asDiagonal() * L;
    const Eigen::SelfAdjointEigenSolver<Mat6> es(F);
    EXPECT_NEAR(m.lambda_max_F, es.eigenvalues()[5], 1e-12 * es.eigenvalues()[5]) << trial;
    EXPECT_NEAR(m.lambda_min_F, es.eigenvalues()[0], 1e-8 * es.eigenvalues()[0]) << trial;
  }
  const Points3 scene1 = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.6, 0.4, 0), Vec3(0.3, 0.9, 0.3)};
  const Vec3 C(1.009595331, -0.08231952894, 2.504038525);
  for (const double d : {1e-2, 1e-4, 1e-6}) {
    const Pose p = look_at(C + Vec3(d, 0, 0), Vec3(0.475, 0.325, 0.075));
    const MatX6 L = interaction_matrix(observe(p, scene1));
    const Metrics m = compute_metrics(L, VecX::Ones(8));
    const auto ref = Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(L)).singularValues();
    EXPECT_NEAR(m.sigma_min(), ref[5], 1e-6 * ref[5]) << d;  // both carry ~ε σ_max / σ_min relative error
  }
}
