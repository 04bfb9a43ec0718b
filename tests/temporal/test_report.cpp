// Tests of vsing/temporal/report: covariance metrics of a known spectrum, and the typed summary of the
// hand-made four-step result of four_step_result.h.
#include "vsing/temporal/report.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <limits>
#include <thread>

#include "four_step_result.h"
#include "temporal_fixture.h"
#include "vsing/core/cancel.h"
#include "vsing/config/scenario.h"

using namespace vsing;
using namespace vsing::temporal;
using namespace vsing::temporal::test;

TEST(TemporalReport, CovarianceMetricsOfAKnownSpectrum) {
  // C = Q diag(1..6) Qᵀ with Q a rotation on the first three axes: trace 21, det 6! = 720, λ_max 6, whatever Q.
  Vec6 d;
  d << 1, 2, 3, 4, 5, 6;
  Mat6 Q = Mat6::Identity();
  Q.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Mat6 C = Q * d.asDiagonal() * Q.transpose();
  const CovMetrics m = covariance_metrics(C);
  EXPECT_NEAR(m.trace, 21.0, 1e-13);
  EXPECT_NEAR(m.det, 720.0, 1e-11);
  EXPECT_NEAR(m.lambda_max, 6.0, 1e-13);
  // An infinite covariance (no image information at the step: every entry +inf, as the causal variants
  // store it) is +inf in every metric.
  const CovMetrics mi = covariance_metrics(Mat6::Constant(kInf));
  EXPECT_EQ(mi.trace, kInf);
  EXPECT_EQ(mi.det, kInf);
  EXPECT_EQ(mi.lambda_max, kInf);
}

TEST(TemporalSummary, TypedFieldsFromTheResult) {
  const TemporalSummary s = temporal_summary(four_steps(true), options(), 1e-3, 0.1);
  EXPECT_EQ(s.steps, 4);
  EXPECT_EQ(s.prior, MotionPrior::ConstantVelocity);
  ASSERT_EQ(s.crossings.size(), 1u);
  EXPECT_EQ(s.crossings[0].step, 1);
  EXPECT_EQ(s.crossings[0].single_trace, kInf);
  EXPECT_DOUBLE_EQ(s.crossings[0].batch_trace, 2.0);
  // Single image: one infinite step; the largest finite trace is 8 at t = 2, the largest finite λ_max 6.
  EXPECT_EQ(s.single.infinite_steps, 1u);
  ASSERT_TRUE(s.single.max_trace.has_value());
  EXPECT_DOUBLE_EQ(*s.single.max_trace, 8.0);
  EXPECT_DOUBLE_EQ(*s.single.max_trace_t, 2.0);
  EXPECT_DOUBLE_EQ(s.single.max_lambda_max_finite, 6.0);
  // max over finite steps of single / batch: 2/1, 8/2, 3/1 → 4.
  EXPECT_DOUBLE_EQ(s.max_single_over_batch_trace_finite, 4.0);
  // Monte Carlo, exclusion 0.1: away = steps 0 and 3 (ratios 1.1, 0.9 → mean 1), near = 1 and 2 (1.0, 1.2 → 1.1).
  ASSERT_TRUE(s.monte_carlo.has_value());
  EXPECT_EQ(s.monte_carlo->steps_away, 2);
  EXPECT_EQ(s.monte_carlo->steps_near, 2);
  EXPECT_NEAR(*s.monte_carlo->mean_trace_ratio_away, 1.0, 1e-14);
  EXPECT_NEAR(*s.monte_carlo->mean_trace_ratio_near, 1.1, 1e-14);
  EXPECT_EQ(s.monte_carlo->failed, 2);
}


// The caller's cancel token (vsing/core/cancel.h) reaches the Monte Carlo smoother runs (TBB tasks) and the
// phases of analyze_trajectory: set from another thread 200 ms into an analysis with 20000 smoother runs
// (tens of seconds), it stops with Cancelled instead of returning.
TEST(TemporalReport, ACancelTokenStopsTheAnalysis) {
  const Trajectory traj = vsing::test::line_trajectory(50);
  EvalContext ctx = make_eval_context(scenario_from_points(vsing::test::default_points(), "t", 1e-3));
  TemporalOptions opt;
  opt.monte_carlo = 20000;
  CancelToken token;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    token.request();
  });
  {
    const CancelScope scope(&token);
    EXPECT_THROW(analyze_trajectory(traj, ctx, opt), Cancelled);
  }
  stopper.join();
  opt.monte_carlo = 0;  // without a token: the same analysis runs to its end, one row per step
  EXPECT_EQ(analyze_trajectory(traj, ctx, opt).N, 50);
}
