// The assembled batch information J against (a) the block formula and (b) AᵀWA with A the finite-difference
// Jacobian of the stacked residuals (images + motion prior) with respect to all 6N pose perturbations.
#include "vsing/temporal/batch_information.h"

#include <gtest/gtest.h>

#include "support/check_jacobian.h"
#include "temporal_fixture.h"
#include "vsing/temporal/smoother.h"

using namespace vsing;
using namespace vsing::temporal;

namespace {
Eigen::MatrixXd dense_symmetric(const SparseMat& lower) {
  const Eigen::MatrixXd L = Eigen::MatrixXd(lower);
  Eigen::MatrixXd D = L + L.transpose();
  D.diagonal() = L.diagonal();
  return D;
}
}  // namespace

class BatchInformationTest : public ::testing::TestWithParam<MotionPrior> {};

TEST_P(BatchInformationTest, AssemblyEqualsBlockFormula) {
  const auto traj = vsing::test::line_trajectory(6);
  PriorOptions opt;
  opt.kind = GetParam();
  const auto bi = build_batch_information(traj.w_T_c, traj.t, vsing::test::default_points(),
                                          vsing::test::information_diag(1e-3), opt);
  const SparseMat J = assemble_lower(bi);
  ASSERT_EQ(J.rows(), 36);
  // Stored entries: the lower block band, 21 per diagonal block and 36 per sub-diagonal block.
  const int b = opt.bandwidth();
  long expect_nnz = 21L * 6;
  for (int j = 0; j < 6; ++j) expect_nnz += 36L * (std::min(5, j + b) - j);
  EXPECT_EQ(J.nonZeros(), expect_nnz);
  const Eigen::MatrixXd D = dense_symmetric(J);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const Mat6 B = information_block(bi, i, j);
      EXPECT_LE((D.block<6, 6>(6 * i, 6 * j) - B).cwiseAbs().maxCoeff(), 1e-12 * D.cwiseAbs().maxCoeff())
          << "block " << i << "," << j;
      if (std::abs(i - j) > b) {
        EXPECT_EQ(B.cwiseAbs().maxCoeff(), 0.0);
      }
    }
}

TEST_P(BatchInformationTest, EqualsGaussNewtonNormalMatrixOfTheResiduals) {
  // J = Aᵀ W A, A = ∂(stacked residuals)/∂(ξ_0 … ξ_{N−1}) by central differences, W = diag(S, Q⁻¹, …).
  const auto traj = vsing::test::line_trajectory(5);
  const Points3 pts = vsing::test::default_points();
  const VecX s = vsing::test::information_diag(0.01);
  PriorOptions opt;
  opt.kind = GetParam();
  opt.q_trans = 0.02;
  opt.q_rot = 0.05;
  const auto bi = build_batch_information(traj.w_T_c, traj.t, pts, s, opt);
  std::mt19937_64 rng(7);
  const Observations obs = simulate_observations(traj.w_T_c, traj.t, pts, s, opt, rng);
  const int N = traj.size();
  auto res = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
    auto T = traj.w_T_c;
    for (int k = 0; k < N; ++k) T[k] = T[k] * se3_exp(Vec6(d.segment<6>(6 * k)));
    return smoother_residuals(T, traj.t, pts, opt, obs);
  };
  const Eigen::MatrixXd A = vsing::test::numerical_jacobian(res, Eigen::VectorXd::Zero(6 * N), vsing::test::default_fd_step());
  VecX w(A.rows());
  int row = 0;
  for (int k = 0; k < N; ++k) w.segment(row, 6) = s, row += 6;
  for (const auto& pf : bi.priors) w.segment<6>(row) = pf.info, row += 6;
  ASSERT_EQ(row, A.rows());
  const Eigen::MatrixXd AtWA = A.transpose() * w.asDiagonal() * A;
  const Eigen::MatrixXd D = dense_symmetric(assemble_lower(bi));
  // Finite-difference error of A is ~1e-10 relative; the product keeps it well below 1e-6 of max |J|.
  EXPECT_LE((D - AtWA).cwiseAbs().maxCoeff(), 1e-6 * D.cwiseAbs().maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(Priors, BatchInformationTest,
                         ::testing::Values(MotionPrior::RandomWalk, MotionPrior::ConstantVelocity),
                         [](const auto& p) { return to_string(p.param); });

TEST(BatchInformation, RejectsBadProcessNoiseAndPriorNames) {
  const auto traj = vsing::test::line_trajectory(4);
  PriorOptions opt;
  opt.q_rot = 0;
  EXPECT_THROW(build_batch_information(traj.w_T_c, traj.t, vsing::test::default_points(),
                                       vsing::test::information_diag(1), opt),
               Error);
  EXPECT_THROW(parse_motion_prior("brownian"), Error);
  EXPECT_EQ(parse_motion_prior("constant_velocity"), MotionPrior::ConstantVelocity);
}

TEST(BatchInformation, StepWithAPointBehindTheCameraHasNoImageInformation) {
  auto traj = vsing::test::line_trajectory(4);
  traj.w_T_c[2].w_c.z() = -0.1;  // below the points' plane, still looking down: every point behind
  const auto bi = build_batch_information(traj.w_T_c, traj.t, vsing::test::default_points(),
                                          vsing::test::information_diag(1), PriorOptions{});
  EXPECT_EQ(bi.observed[2], 0);
  EXPECT_EQ(bi.F[2].cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(bi.observed[1], 1);
}
