// Selected inversion on the CHOLMOD factor against a dense inverse of J (small N), with both priors and
// through a pose exactly on the singularity cylinder.
#include "vsing/temporal/selected_inverse.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "temporal_fixture.h"

using namespace vsing;
using namespace vsing::temporal;

namespace {
Eigen::MatrixXd dense_inverse(const SparseMat& lower) {
  const Eigen::MatrixXd L = Eigen::MatrixXd(lower);
  Eigen::MatrixXd D = L + L.transpose();
  D.diagonal() = L.diagonal();
  // The oracle in long double: its own rounding (~cond·1e-19) stays far below the 1e-9 tolerance.
  using MatL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const MatL DL = D.cast<long double>();
  return DL.llt().solve(MatL::Identity(D.rows(), D.cols())).cast<double>();
}

void expect_blocks_match_dense(const BatchInformation& bi, double rtol) {
  const SparseMat J = assemble_lower(bi);
  const InformationFactor fac(J);
  const auto blocks = fac.marginal_blocks();
  const Eigen::MatrixXd inv = dense_inverse(J);
  ASSERT_EQ(static_cast<int>(blocks.size()), bi.N);
  double worst = 0;
  for (int k = 0; k < bi.N; ++k) {
    const Mat6 D = inv.block<6, 6>(6 * k, 6 * k);
    worst = std::max(worst, (blocks[k] - D).norm() / D.norm());
  }
  EXPECT_LE(worst, rtol);
}
}  // namespace

class SelectedInverseTest : public ::testing::TestWithParam<MotionPrior> {};

TEST_P(SelectedInverseTest, MarginalBlocksEqualDenseInverse) {
  // Both trajectories, moderate conditioning (σ = 1e-2, q = 1e-3): a dense LLᵀ inverse is accurate to
  // ~cond(J)·ε ≈ 1e-11 here, so 1e-9 relative per block separates a wrong recursion (O(1)) from rounding.
  for (const auto& traj : {vsing::test::line_trajectory(40), vsing::test::circle_trajectory(40)}) {
    PriorOptions opt;
    opt.kind = GetParam();
    opt.q_trans = opt.q_rot = 1e-3;
    expect_blocks_match_dense(build_batch_information(traj.w_T_c, traj.t, vsing::test::default_points(),
                                                      vsing::test::information_diag(1e-2), opt),
                              1e-9);
  }
}

TEST_P(SelectedInverseTest, PoseOnTheCylinderHasAFiniteMarginal) {
  // Step 9 of 13 is moved onto the cylinder where the line crosses it (its F is singular: rank 5); J stays
  // positive definite thanks to the prior, and its marginal still matches the dense inverse.
  auto traj = vsing::test::line_trajectory(13);
  const Points3 pts = vsing::test::default_points();
  traj.w_T_c[9] = vsing::test::on_cylinder_pose();
  PriorOptions opt;
  opt.kind = GetParam();
  opt.q_trans = opt.q_rot = 1e-2;
  const auto bi = build_batch_information(traj.w_T_c, traj.t, pts, vsing::test::information_diag(1e-2), opt);
  Eigen::SelfAdjointEigenSolver<Mat6> es(bi.F[9]);
  EXPECT_LT(es.eigenvalues()[0], 1e-9 * es.eigenvalues()[5]);  // det L = 0 on the cylinder (tests/core/test_metrics.cpp: the closed form of det L)
  expect_blocks_match_dense(bi, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Priors, SelectedInverseTest,
                         ::testing::Values(MotionPrior::RandomWalk, MotionPrior::ConstantVelocity),
                         [](const auto& p) { return to_string(p.param); });

TEST(SelectedInverse, SolveMatchesDense) {
  const auto traj = vsing::test::circle_trajectory(20);
  const auto bi = build_batch_information(traj.w_T_c, traj.t, vsing::test::default_points(),
                                          vsing::test::information_diag(1e-2), PriorOptions{});
  const SparseMat J = assemble_lower(bi);
  const InformationFactor fac(J);
  VecX b = VecX::LinSpaced(J.rows(), -1.0, 2.0);
  const VecX x = fac.solve(b);
  const VecX x_dense = dense_inverse(J) * b;
  EXPECT_LE((x - x_dense).norm(), 1e-9 * x_dense.norm());
  EXPECT_GE(fac.factor_nonzeros(), J.nonZeros());  // L holds at least the pattern of J's lower triangle
}

TEST(SelectedInverse, SingularInformationThrowsGeometryError) {
  // Two steps with no image and no prior factor: J = 0, nothing is observable.
  BatchInformation bi;
  bi.N = 2;
  bi.F.assign(2, Mat6::Zero());
  bi.observed.assign(2, 0);
  EXPECT_THROW(InformationFactor{assemble_lower(bi)}, GeometryError);
}
