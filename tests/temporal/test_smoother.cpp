// The Gauss–Newton smoother: exact data gives the truth back; Monte Carlo covariance against the marginal
// blocks of J⁻¹ (Cramér–Rao) away from the cylinder; the same numbers for any thread count; its memory check.
#include "vsing/temporal/smoother.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstdlib>

#include "temporal_fixture.h"
#include "vsing/core/projection.h"
#include "vsing/io/input_error.h"
#include "vsing/temporal/selected_inverse.h"

using namespace vsing;
using namespace vsing::temporal;

TEST(TemporalSmoother, ExactDataRecoversTheTruthFromAPerturbedStart) {
  const auto traj = vsing::test::line_trajectory(30);
  const Points3 pts = vsing::test::default_points();
  const VecX s = vsing::test::information_diag(1e-3);
  for (MotionPrior kind : {MotionPrior::RandomWalk, MotionPrior::ConstantVelocity}) {
    PriorOptions opt;
    opt.kind = kind;
    Observations obs;
    for (const Pose& T : traj.w_T_c) obs.xy.push_back(observe(T, pts).xy);
    for (int f = 0; f + opt.factor_size() <= traj.size(); ++f)
      obs.prior.push_back(motion_factor(traj.w_T_c, traj.t, f, opt, false).r);
    std::vector<Pose> init = traj.w_T_c;
    std::mt19937 rng(5);
    std::normal_distribution<double> g;
    for (Pose& T : init) {
      Vec6 d;
      for (int i = 0; i < 6; ++i) d[i] = 2e-3 * g(rng);
      T = T * se3_exp(d);
    }
    const SmootherResult r = gauss_newton_smoother(init, traj.t, pts, s, opt, obs);
    EXPECT_TRUE(r.converged);
    EXPECT_LE(r.iterations, 10);  // quadratic convergence from 2e-3
    double worst = 0;
    for (int k = 0; k < traj.size(); ++k) worst = std::max(worst, se3_log(traj.w_T_c[k].inverse() * r.estimate[k]).norm());
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(r.cost, 1e-12);
  }
}

TEST(TemporalSmoother, MonteCarloCovarianceMatchesMarginalsAwayFromAndAtTheCylinder) {
  // Far from the cylinder the estimator is efficient (Gauss–Newton pose ≈ CRB at σ = 1e-3: tests/validate/test_pose_check.cpp measures the ratio), so
  // tr(E[e eᵀ]) / tr(Σ_k) = 1 within the Monte Carlo error: for e ~ N(0, Σ), sd(eᵀe) = √(2 tr Σ²), hence
  // sd(ratio) = √(2 tr Σ² / M) / tr Σ. We allow 5 sd per step.
  const auto traj = vsing::test::line_trajectory(40);
  const Points3 pts = vsing::test::default_points();
  const VecX s = vsing::test::information_diag(1e-3);
  PriorOptions opt;
  opt.q_trans = opt.q_rot = 1e-4;
  const int M = 300;
  const MonteCarloResult mc = monte_carlo_smoother(traj.w_T_c, traj.t, pts, s, opt, M, 42);
  EXPECT_EQ(mc.failed, 0);
  const auto bi = build_batch_information(traj.w_T_c, traj.t, pts, s, opt);
  const auto marg = InformationFactor(assemble_lower(bi)).marginal_blocks();
  const Cylinder cyl = singularity_cylinder(pts);
  int away = 0, near = 0;
  for (int k = 0; k < traj.size(); ++k) {
    const double tr = marg[k].trace();
    const double ratio = mc.error_moment[k].trace() / tr;
    const double sd = std::sqrt(2 * (marg[k] * marg[k]).trace() / (M - mc.failed)) / tr;
    EXPECT_NEAR(ratio, 1.0, 5 * sd) << "step " << k << ", signed distance " << cyl.signed_distance(traj.w_T_c[k].w_c);
    (std::abs(cyl.signed_distance(traj.w_T_c[k].w_c)) < 0.1 * cyl.radius ? near : away) += 1;
  }
  // The finding at the crossings: with this prior (q = 1e-4) the smoother stays efficient there too, even
  // though the single-image F_k is (nearly) singular: the steps within 0.1 r of the cylinder pass the same
  // 5-sd test. (With weak priors, q ≳ 1e-2, GN becomes slow and some runs fail: see docs/performance.md.)
  EXPECT_GE(away, 30);
  EXPECT_GE(near, 2);
}

TEST(TemporalSmoother, MonteCarloIsIndependentOfTheThreadCount) {
  const auto traj = vsing::test::circle_trajectory(15);
  const Points3 pts = vsing::test::default_points();
  const VecX s = vsing::test::information_diag(1e-3);
  MonteCarloResult a, b;
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
    a = monte_carlo_smoother(traj.w_T_c, traj.t, pts, s, PriorOptions{}, 16, 9);
  }
  {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
    b = monte_carlo_smoother(traj.w_T_c, traj.t, pts, s, PriorOptions{}, 16, 9);
  }
  for (int k = 0; k < traj.size(); ++k) EXPECT_EQ(a.error_moment[k], b.error_moment[k]);  // bitwise
}

// The Monte Carlo keeps every run's error (a Vec6 of 48 bytes per step, 64 bytes per run): a count that
// cannot fit is refused before the first run, with the largest that fits (1e6 / 544 = 1838.2).
TEST(TemporalSmoother, AMonteCarloThatCannotFitIsRefusedUpFront) {
  EXPECT_DOUBLE_EQ(monte_carlo_bytes(10000, 10), 10000 * (48.0 * 10 + 64));
  ::setenv("VSING_MEMORY_LIMIT", "1M", 1);
  EXPECT_NO_THROW(check_monte_carlo_memory(1838, 10, "s.yaml", "temporal.monte_carlo"));
  try {
    check_monte_carlo_memory(10000, 10, "s.yaml", "temporal.monte_carlo");
    ADD_FAILURE() << "10000 runs fitted in 1 MB";
  } catch (const vsing::InputError& e) {
    EXPECT_EQ(e.field(), "temporal.monte_carlo");
    EXPECT_EQ(e.message(), "needs about 5.4 MB of memory (10000 runs x 10 steps) but 1.0 MB are available, "
                           "expected temporal.monte_carlo <= 1838");
  }
  ::unsetenv("VSING_MEMORY_LIMIT");
}
