// Tests of vsing/validate/pose_check: the Gauss–Newton Jacobian (check_jacobian), convergence from a
// perturbed pose, and the Monte Carlo comparison with the Cramér–Rao bound far from and near the cylinder.
#include "vsing/validate/pose_check.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "support/check_jacobian.h"
#include "support/random_scene.h"
#include "vsing/core/interaction.h"
#include "vsing/core/projection.h"
#include "vsing/config/scenario.h"
#include "vsing/validate/campaign.h"
#include "support/test_paths.h"

using namespace vsing;
using namespace vsing::validate;

namespace {
const Points3 kPts = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};

// A camera at signed distance d from the cylinder of kPts, height 0.5, looking at the centroid.
Pose at_distance(double d, double azimuth = 0.7) {
  const Cylinder c = singularity_cylinder(kPts);
  const Vec3 centre = c.center + (c.radius + d) * Vec3(std::cos(azimuth), std::sin(azimuth), 0) + Vec3(0, 0, 0.5);
  return look_at(centre, (kPts[0] + kPts[1] + kPts[2]) / 3.0);
}
}  // namespace

TEST(ValidatePoseCheck, ResidualJacobianMatchesFiniteDifferencesAndL) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 20; ++trial) {
    const Points3 pts = vsing::test::random_triangle(rng);
    const Pose T = vsing::test::random_view(rng, pts);
    const MatX6 J = pose_residual_jacobian(T, pts);
    // f(ξ) = xy(T · exp(ξ)): the GN linearization is at ξ = 0.
    auto f = [&](const Eigen::VectorXd& xi) -> Eigen::VectorXd { return observe(T * se3_exp(Vec6(xi)), pts).xy; };
    EXPECT_TRUE(vsing::test::check_jacobian("d xy(T exp(xi)) / d xi", J, f, Eigen::VectorXd::Zero(6)));
    // Eq. (4): the same matrix as the interaction matrix (independent code in core).
    EXPECT_LT((J - interaction_matrix(observe(T, pts))).cwiseAbs().maxCoeff(), 1e-12 * (1 + J.cwiseAbs().maxCoeff()));
  }
}

TEST(ValidatePoseCheck, GaussNewtonRecoversTheTruePose) {
  const Pose T = at_distance(0.2);
  const VecX xy = observe(T, kPts).xy;
  Vec6 d;
  d << 0.01, -0.01, 0.02, 0.02, -0.01, 0.015;
  const GaussNewtonResult g = estimate_pose_gn(kPts, xy, T * se3_exp(d), 30);
  ASSERT_TRUE(g.converged);
  // Noise-free image, square system: converges to the true pose (to ~1e-10, well above rounding).
  EXPECT_LT(se3_log(T.inverse() * g.w_T_c).norm(), 1e-9);
  EXPECT_LT(g.iterations, 10);  // quadratic convergence from ~2 cm / 1°
}

TEST(ValidatePoseCheck, CramerRaoBoundHoldsFarAndFailsNearTheCylinder) {
  // Far (d = 0.2 m): GN is efficient at σ = 1e-3, tr(MSE)/tr(F⁻¹) ≈ 1 (domain.md: 0.99). With 2000 samples the
  // 95 % interval is R (1 ± 1.96 √(2/ν)), ν = 2000 · crb_dims ≥ 2000: within ±7 %.
  {
    const Pose T = at_distance(0.2);
    std::vector<Pose> est(2000, T);
    const PoseCheckPoint p = pose_check_at(kPts, T, est, 1e-3, 20, 3, 1);
    EXPECT_EQ(p.converged, 2000);
    EXPECT_EQ(p.other_solution, 0);
    EXPECT_NEAR(p.trace_ratio, 1.0, 0.07);
    EXPECT_GE(p.crb_dims, 1.0);
    EXPECT_LE(p.crb_dims, 6.0);
    EXPECT_DOUBLE_EQ(p.ci.dof, 2000 * p.crb_dims);
    EXPECT_EQ(p.verdict, CrbVerdict::Consistent);
    // Every sample converged: the ratio with the non-converged runs is the same number.
    EXPECT_DOUBLE_EQ(p.trace_ratio_all, p.trace_ratio);
    EXPECT_EQ(p.verdict_all, CrbVerdict::Consistent);
  }
  // Near (d = 1e-4 m): the linearized bound fails (domain.md): many noisy images have no nearby solution,
  // and the estimates that converge are far tighter than F⁻¹ says: below the bound. Not only the selection of
  // the converged estimates: with the non-converged samples (their best iterate) the ratio stays far below 1,
  // since tr F⁻¹ grows like 1/d² while the errors stay at the scale of the fold. The estimator is biased there,
  // and the bound of unbiased estimators does not apply.
  {
    const Pose T = at_distance(1e-4);
    std::vector<Pose> est(500, T);
    const PoseCheckPoint p = pose_check_at(kPts, T, est, 1e-3, 20, 3, 2);
    EXPECT_LT(p.trace_ratio, 0.5);
    EXPECT_LT(p.converged, 500);
    EXPECT_EQ(p.verdict, CrbVerdict::Below);
    EXPECT_NE(p.trace_ratio_all, p.trace_ratio);  // the non-converged samples are counted
    EXPECT_DOUBLE_EQ(p.ci_all.dof, (500 - p.other_solution) * p.crb_dims);
    EXPECT_LT(p.trace_ratio_all, 0.5);
    EXPECT_EQ(p.verdict_all, CrbVerdict::Below);
  }
}

TEST(ValidatePoseCheck, CoverageOfTheVerdictFarFromTheCylinder) {
  // 400 independent checks (streams) of 200 samples at d = 0.2 m, σ = 1e-3, where Gauss–Newton is efficient to
  // O(σ²): the 95 % interval contains 1 in 95 % of them, within 3.5 binomial standard errors
  // (√(0.95·0.05/400) = 0.011). The fixed band [0.8, 1.25] it replaces would say nothing of the sample size.
  const Pose T = at_distance(0.2, 1.9);
  int consistent = 0;
  const int checks = 400;
  for (int k = 0; k < checks; ++k) {
    std::vector<Pose> est(200, T);
    const PoseCheckPoint p = pose_check_at(kPts, T, est, 1e-3, 20, 17, 1000 + k);
    ASSERT_EQ(p.converged, 200);
    consistent += p.verdict == CrbVerdict::Consistent;
  }
  std::printf("Gauss-Newton at d = 0.2: consistent in %d of %d checks\n", consistent, checks);
  EXPECT_NEAR(static_cast<double>(consistent) / checks, 0.95, 3.5 * 0.011);
}

// Along the trajectory of data/scenarios/validate_small.yaml, eq19_wF0, run 1 (a run that crosses the cylinder
// twice; test_engine.cpp): measured once with this code (vsing validate, pose_check.csv): the estimates are
// consistent with the bound at the start (|d| = 0.12), below it within 1 cm of the cylinder (60-93 % of the
// samples converge, the converged ones tighter than F⁻¹), and after the two crossings ~70 % of the tracked
// samples stay on another P3P solution while the rest are consistent with F⁻¹.
TEST(ValidatePoseCheck, AlongACrossingTrajectory) {
  const Scenario sc = load_scenario(std::string(VSING_TEST_DATA_DIR) + "/scenarios/validate_small.yaml");
  const Campaign c = parse_campaign(sc);
  int k = -1;
  for (std::size_t i = 0; i < c.controllers.size(); ++i)
    if (c.controllers[i].name == "eq19_wF0") k = static_cast<int>(i);
  ASSERT_GE(k, 0);
  const auto pts = pose_check_run(c, k, 1);
  ASSERT_GT(pts.size(), 20u);
  EXPECT_EQ(pts.front().verdict, CrbVerdict::Consistent);
  EXPECT_NEAR(pts.front().trace_ratio, 1.0, 0.25);
  bool near_below = false;
  for (const auto& p : pts)
    if (std::abs(p.distance) < 0.01) near_below = near_below || (p.verdict == CrbVerdict::Below && p.converged < 0.95 * p.samples);
  EXPECT_TRUE(near_below);
  const auto& last = pts.back();
  EXPECT_GT(last.distance, 0.1);
  EXPECT_GT(last.other_solution, 0.5 * last.samples);
  EXPECT_LT(last.other_solution, 0.9 * last.samples);
  EXPECT_EQ(last.verdict, CrbVerdict::Consistent);  // the estimates left near the truth still match the bound
}
