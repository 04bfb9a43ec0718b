// Tests of vsing/servo/summary: extrema and counts over the steps, the final pose and the P3P solution
// of a run that ends at the desired pose.
#include "vsing/servo/summary.h"

#include <gtest/gtest.h>

#include "vsing/core/cylinder.h"
#include "vsing/core/p3p.h"

#include <cmath>
#include <limits>

using namespace vsing;
using namespace vsing::servo;

TEST(SummaryBuilder, ExtremaCountsAndTheDesiredSolution) {
  ServoScene scene;
  scene.points = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};
  scene.s = VecX::Ones(6);
  scene.w_T_desired = look_at(Vec3(-0.28, -0.04, 0.5), Vec3::Zero());
  scene.desired = observe(scene.w_T_desired, scene.points);
  scene.singular = SingularLocus::of_cylinder(singularity_cylinder(scene.points));
  EventDetector ev(3, std::nullopt, 1e-4);
  SummaryBuilder b(scene.singular);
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

TEST(SummaryBuilder, IsolatedCentresAreAvoidedBeyondTheNearMissRadius) {
  // Four points (n >= 4: no P3P list) and a hand-made singular set of one centre at (0, 0.005, 1): the two
  // steps' centres (−0.1, 0, 1) and (0.1, 0, 1) are 0.1 away from it, but the segment between them passes at
  // 0.005 (by hand): the summary must see the segment, not only the steps.
  ServoScene scene;
  scene.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0), Vec3(0, 0, 0.1)};
  scene.s = VecX::Ones(8);
  scene.w_T_desired = look_at(Vec3(0.1, 0, 1), Vec3::Zero());
  scene.desired = observe(scene.w_T_desired, scene.points);
  scene.singular = SingularLocus::of_points({Vec3(0, 0.005, 1)});
  for (const double eps : {0.01, 0.001}) {
    scene.near_miss_radius = eps;
    EventDetector ev(4, std::nullopt, 1e-4);
    SummaryBuilder b(scene.singular, eps);
    StepRecord r;
    r.cyl_distance = std::numeric_limits<double>::quiet_NaN();
    r.w_T_c = look_at(Vec3(-0.1, 0, 1), Vec3::Zero());
    r.sigma_min = 0.3, r.sigma_ratio = 0.02;
    b.add(r, SolveStatus::Ok, false);
    r.w_T_c = scene.w_T_desired;  // ends at the desired pose, converged
    r.sigma_min = 0.4, r.sigma_ratio = 0.01;
    r.e_norm = r.e_max = 1e-6;
    b.add(r, SolveStatus::Ok, false);
    ev.convergence(0.01, 1e-6);
    const Summary s = b.finish(ev, &r, Pose(), scene);
    EXPECT_EQ(s.singular_kind, SingularLocus::Kind::Points);
    EXPECT_NEAR(s.min_singular_distance, 0.005, 1e-15);
    EXPECT_EQ(s.min_sigma_ratio, 0.01);
    EXPECT_TRUE(std::isnan(s.min_abs_distance));  // no cylinder
    EXPECT_EQ(s.near_misses, eps < 0.005 ? 0 : 1) << eps;
    EXPECT_EQ(s.avoids_singular_set(), eps < 0.005) << eps;
    EXPECT_TRUE(s.at_desired_pose);  // n >= 4: within 5 % of the desired camera's distance to the centroid
    EXPECT_EQ(s.success(), eps < 0.005) << eps;
  }
}

TEST(SummaryBuilder, NoSingularSetAlwaysAvoidsAndAFarEndIsNotTheDesiredPose) {
  ServoScene scene;
  scene.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0), Vec3(0, 0, 0.1), Vec3(0.02, 0.03, 0.05)};
  scene.s = VecX::Ones(10);
  scene.w_T_desired = look_at(Vec3(0, 0, 1), Vec3::Zero());
  scene.desired = observe(scene.w_T_desired, scene.points);
  EventDetector ev(5, std::nullopt, 1e-4);
  SummaryBuilder b(scene.singular);  // none
  StepRecord r;
  r.w_T_c = look_at(Vec3(0.2, 0, 1), Vec3::Zero());  // 0.2 from the desired centre: > 5 % of its distance 1
  r.e_norm = r.e_max = 1e-6;
  b.add(r, SolveStatus::Ok, false);
  ev.convergence(0.0, 1e-6);
  const Summary s = b.finish(ev, &r, Pose(), scene);
  EXPECT_EQ(s.singular_kind, SingularLocus::Kind::None);
  EXPECT_TRUE(std::isinf(s.min_singular_distance));
  EXPECT_TRUE(s.avoids_singular_set());
  EXPECT_TRUE(s.converged);
  EXPECT_FALSE(s.at_desired_pose);
  EXPECT_FALSE(s.success());
}
