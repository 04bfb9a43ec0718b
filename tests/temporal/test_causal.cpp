// Filter and finite-window covariances against dense inverses of the information restricted to the steps
// each one may use.
#include "vsing/temporal/causal.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "temporal_fixture.h"

using namespace vsing;
using namespace vsing::temporal;

namespace {
// Dense information from the images and the factors lying inside [lo, hi]; returns the last block of its inverse.
Mat6 dense_last_marginal(const BatchInformation& bi, int lo, int hi, double* cond_out = nullptr) {
  const int m = hi - lo + 1;
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(6 * m, 6 * m);
  for (int k = lo; k <= hi; ++k) D.block<6, 6>(6 * (k - lo), 6 * (k - lo)) += bi.F[k];
  for (const auto& pf : bi.priors) {
    if (pf.first < lo || pf.first + pf.count - 1 > hi) continue;
    for (int a = 0; a < pf.count; ++a)
      for (int c = 0; c < pf.count; ++c)
        D.block<6, 6>(6 * (pf.first + a - lo), 6 * (pf.first + c - lo)) +=
            pf.J[a].transpose() * pf.info.asDiagonal() * pf.J[c];
  }
  // The oracle in long double: its own rounding (~cond·1e-19) stays far below the 1e-9 tolerance.
  using MatL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const MatL DL = D.cast<long double>();
  const MatL inv = DL.llt().solve(MatL::Identity(6 * m, 6 * m));
  if (cond_out) {
    Eigen::SelfAdjointEigenSolver<MatL> es(DL, Eigen::EigenvaluesOnly);
    *cond_out = static_cast<double>(es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff());
  }
  return inv.bottomRightCorner<6, 6>().cast<double>();
}
double rel(const Mat6& a, const Mat6& b) { return (a - b).norm() / b.norm(); }
// A backward-stable elimination in double has a relative error of order ε·cond(J); the Schur complements
// of the forward recursion cancel large prior terms, so we allow 10 ε cond, and 1e-9 for well-conditioned
// windows (random walk: cond ≈ 2e4–7e4, errors ≈ 1e-12; constant velocity: cond up to 4e7, errors 1e-9).
double tolerance(double cond) { return std::max(1e-9, 10 * std::numeric_limits<double>::epsilon() * cond); }
}  // namespace

class CausalTest : public ::testing::TestWithParam<MotionPrior> {};

TEST_P(CausalTest, FilterEqualsDenseInverseOfThePast) {
  const auto traj = vsing::test::line_trajectory(25);
  PriorOptions opt;
  opt.kind = GetParam();
  opt.q_trans = opt.q_rot = 1e-3;
  const auto bi = build_batch_information(traj.w_T_c, traj.t, vsing::test::default_points(),
                                          vsing::test::information_diag(1e-2), opt);
  const auto filt = filter_marginals(bi);
  for (int k = 0; k < bi.N; ++k) {
    double cond = 0;
    const Mat6 D = dense_last_marginal(bi, 0, k, &cond);
    EXPECT_LE(rel(filt[k], D), tolerance(cond)) << "step " << k << ", cond(J) " << cond;
  }
}

TEST_P(CausalTest, WindowEqualsDenseInverseOfTheWindow) {
  const auto traj = vsing::test::circle_trajectory(25);
  PriorOptions opt;
  opt.kind = GetParam();
  opt.q_trans = opt.q_rot = 1e-3;
  const auto bi = build_batch_information(traj.w_T_c, traj.t, vsing::test::default_points(),
                                          vsing::test::information_diag(1e-2), opt);
  const int W = 6;
  const auto win = window_marginals(bi, W);
  for (int k = 0; k < bi.N; ++k) {
    double cond = 0;
    const Mat6 D = dense_last_marginal(bi, std::max(0, k - W + 1), k, &cond);
    EXPECT_LE(rel(win[k], D), tolerance(cond)) << "step " << k << ", cond(J) " << cond;
  }
  // A window of one step is the single image: F_k⁻¹.
  const auto one = window_marginals(bi, 1);
  for (int k = 0; k < bi.N; ++k) EXPECT_LE(rel(one[k], Mat6(bi.F[k].inverse())), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Priors, CausalTest, ::testing::Values(MotionPrior::RandomWalk, MotionPrior::ConstantVelocity),
                         [](const auto& p) { return to_string(p.param); });

TEST(Causal, SingleImageOnTheCylinderIsInfiniteButTheFilterIsNot) {
  auto traj = vsing::test::line_trajectory(9);
  const Points3 pts = vsing::test::default_points();
  // Step 6 of 9 moved exactly onto the cylinder (signed distance 0): F_6 has rank 5.
  traj.w_T_c[6] = vsing::test::on_cylinder_pose();
  const auto bi = build_batch_information(traj.w_T_c, traj.t, pts, vsing::test::information_diag(1e-2), PriorOptions{});
  EXPECT_TRUE(is_infinite(window_marginals(bi, 1)[6]));
  EXPECT_FALSE(is_infinite(filter_marginals(bi)[6]));
  EXPECT_FALSE(is_infinite(window_marginals(bi, 2)[6]));
  EXPECT_THROW(window_marginals(bi, 0), Error);
}
