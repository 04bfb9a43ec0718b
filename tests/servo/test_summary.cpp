// Tests of vsing/servo/summary: extrema and counts over the steps, the final pose and the P3P solution
// of a run that ends at the desired pose.
#include "vsing/servo/summary.h"

#include <gtest/gtest.h>

#include "vsing/core/p3p.h"

using namespace vsing;
using namespace vsing::servo;

TEST(SummaryBuilder, ExtremaCountsAndTheDesiredSolution) {
  ServoScene scene;
  scene.points = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};
  scene.s = VecX::Ones(6);
  scene.w_T_desired = look_at(Vec3(-0.28, -0.04, 0.5), Vec3::Zero());
  scene.desired = observe(scene.w_T_desired, scene.points);
  EventDetector ev(3, std::nullopt, 1e-4);
  SummaryBuilder b;
  StepRecord r;
  r.w_T_c = scene.w_T_desired;
  r.cyl_distance = -0.2;
  r.sigma_min = 0.3;
  r.v_classical = Vec6::Constant(1.0);  // ‖·‖ = √6
  r.v = Vec6::Constant(0.5);
  r.e_norm = 1e-5;
  r.e_max = 1e-5;
  b.add(r, SolveStatus::Ok, false);
  r.cyl_distance = 0.1;
  r.sigma_min = 0.2;
  r.v_classical.setZero();
  b.add(r, SolveStatus::Infeasible, true);
  ev.convergence(0.01, 1e-5);
  const Summary s = b.finish(ev, &r, Pose(), scene);
  EXPECT_EQ(s.steps, 2);
  EXPECT_EQ(s.min_abs_distance, 0.1);
  EXPECT_EQ(s.min_sigma_min, 0.2);
  EXPECT_NEAR(s.peak_v_classical, std::sqrt(6.0), 1e-15);
  EXPECT_NEAR(s.peak_v, 0.5 * std::sqrt(6.0), 1e-15);
  EXPECT_EQ(s.infeasible_steps, 1);
  EXPECT_EQ(s.av_degenerate_steps, 1);
  EXPECT_TRUE(s.converged);
  EXPECT_GE(s.p3p_solutions, 1);
  EXPECT_EQ(s.final_solution, s.desired_solution);
  EXPECT_TRUE(s.at_desired_pose);
  EXPECT_TRUE(s.success());
  EXPECT_EQ(s.final_position_error, 0.0);
}
