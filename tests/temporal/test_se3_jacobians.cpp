// SE(3) adjoint, inverse right Jacobian, relative-twist and motion-factor Jacobians, and the image Jacobian
// under right perturbations, all against central differences (check_jacobian).
#include "vsing/temporal/se3_jacobians.h"

#include <gtest/gtest.h>

#include <random>

#include "support/check_jacobian.h"
#include "temporal_fixture.h"
#include "vsing/core/interaction.h"
#include "vsing/temporal/batch_information.h"

using namespace vsing;
using namespace vsing::temporal;
using vsing::test::check_jacobian;

namespace {
Vec6 random_twist(std::mt19937& rng, double scale) {
  std::normal_distribution<double> g;
  Vec6 x;
  for (int i = 0; i < 6; ++i) x[i] = scale * g(rng);
  return x;
}
Pose random_pose(std::mt19937& rng) { return se3_exp(random_twist(rng, 0.7)); }
// The 6-vector of an SE(3) element near the identity.
Vec6 log_of(const Pose& T) { return se3_log(T); }
}  // namespace

TEST(TemporalSe3, AdjointConjugatesTheExponential) {
  // Definition: T exp(ξ) T⁻¹ = exp(Ad_T ξ) exactly (not only to first order).
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Pose T = random_pose(rng);
    const Vec6 xi = random_twist(rng, 0.3);
    const Pose lhs = T * se3_exp(xi) * T.inverse();
    const Vec6 d = log_of(lhs.inverse() * se3_exp(adjoint(T) * xi));
    EXPECT_LT(d.norm(), 1e-12);
  }
}

TEST(TemporalSe3, RightJacobianInverseMatchesFiniteDifferences) {
  // log(exp(ξ) exp(δ)) = ξ + Jr⁻¹(ξ) δ + O(δ²): the derivative at δ = 0, for steps up to θ ≈ 0.9 rad.
  std::mt19937 rng(2);
  for (double scale : {1e-6, 1e-2, 0.1, 0.5}) {
    for (int trial = 0; trial < 10; ++trial) {
      Vec6 xi = random_twist(rng, scale);
      if (xi.tail<3>().norm() > 0.9) xi.tail<3>() *= 0.9 / xi.tail<3>().norm();
      auto f = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd { return se3_log(se3_exp(xi) * se3_exp(Vec6(d))); };
      EXPECT_TRUE(check_jacobian("Jr^-1", right_jacobian_inverse(xi), f, Eigen::VectorXd::Zero(6)));
    }
  }
  // θ = 0: Jr⁻¹ = I (the series starts with I + ad/2 and ad = 0).
  EXPECT_TRUE(right_jacobian_inverse(Vec6::Zero()).isIdentity(0.0));
  Vec6 big = Vec6::Zero();
  big[3] = 1.5;
  EXPECT_THROW(right_jacobian_inverse(big), GeometryError);
}

TEST(TemporalSe3, RelativeTwistJacobians) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Pose A = random_pose(rng);
    const Pose B = A * se3_exp(random_twist(rng, 0.2));
    Mat6 Ja, Jb;
    relative_twist(A, B, &Ja, &Jb);
    auto fa = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd { return relative_twist(A * se3_exp(Vec6(d)), B); };
    auto fb = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd { return relative_twist(A, B * se3_exp(Vec6(d))); };
    EXPECT_TRUE(check_jacobian("dr/dxi_a", Ja, fa, Eigen::VectorXd::Zero(6)));
    EXPECT_TRUE(check_jacobian("dr/dxi_b", Jb, fb, Eigen::VectorXd::Zero(6)));
  }
}

TEST(TemporalSe3, MotionFactorJacobians) {
  // Both priors on non-uniform times: ∂r/∂ξ_i of every pose the factor couples.
  std::mt19937 rng(4);
  for (MotionPrior kind : {MotionPrior::RandomWalk, MotionPrior::ConstantVelocity}) {
    PriorOptions opt;
    opt.kind = kind;
    std::vector<Pose> T = {random_pose(rng)};
    for (int k = 1; k < 3; ++k) T.push_back(T.back() * se3_exp(random_twist(rng, 0.1)));
    const std::vector<double> t = {0.0, 0.1, 0.35};
    const PriorFactor pf = motion_factor(T, t, 0, opt);
    ASSERT_EQ(pf.count, opt.factor_size());
    for (int a = 0; a < pf.count; ++a) {
      auto f = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
        auto Tp = T;
        Tp[a] = Tp[a] * se3_exp(Vec6(d));
        return motion_factor(Tp, t, 0, opt, false).r;
      };
      EXPECT_TRUE(check_jacobian(to_string(kind) + " factor, pose " + std::to_string(a), pf.J[a], f,
                                 Eigen::VectorXd::Zero(6)));
    }
  }
}

TEST(TemporalSe3, ImageJacobianUnderRightPerturbationIsL) {
  // The measurement block of J is F = Lᵀ S L because ∂xy(T·exp(ξ))/∂ξ at 0 is the interaction matrix L.
  const Points3 pts = vsing::test::default_points();
  const auto traj = vsing::test::line_trajectory(7);
  for (const Pose& T : traj.w_T_c) {
    const Features f0 = observe(T, pts);
    auto f = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd { return observe(T * se3_exp(Vec6(d)), pts).xy; };
    EXPECT_TRUE(check_jacobian("dxy/dxi", interaction_matrix(f0), f, Eigen::VectorXd::Zero(6)));
  }
}
