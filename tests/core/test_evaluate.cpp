// Tests of vsing/core/evaluate: a pose with a point behind the camera is invalid, others match the metrics.
#include "vsing/core/evaluate.h"

#include <gtest/gtest.h>

#include "vsing/core/interaction.h"

using namespace vsing;

TEST(Evaluate, ValidPoseMatchesTheMetrics) {
  EvalContext ctx;
  ctx.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  ctx.s = VecX::Ones(6);
  ctx.cylinder = singularity_cylinder(ctx.points);
  const Pose p = look_at(Vec3(0.2, 0.1, 0.5), Vec3::Zero());
  const PoseEvaluation ev = evaluate_pose(p, ctx);
  ASSERT_TRUE(ev.valid);
  const Metrics m = compute_metrics3(interaction_matrix3(observe(p, ctx.points)), Vec6::Ones());
  EXPECT_EQ(ev.metrics.sigma, m.sigma);
  EXPECT_NEAR(ev.cyl_distance, Vec2(0.2, 0.1).norm() - 0, 1.0);  // sanity: a finite distance
  EXPECT_NEAR(ev.cyl_distance, ctx.cylinder->signed_distance(p.w_c), 0.0);
}

TEST(Evaluate, PointBehindTheCameraIsInvalidNotAnException) {
  EvalContext ctx;
  ctx.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  ctx.s = VecX::Ones(6);
  const PoseEvaluation ev = evaluate_pose(look_at(Vec3(0, 0, 0.5), Vec3(0, 0, 1)), ctx);
  EXPECT_FALSE(ev.valid);
  EXPECT_EQ(ev.behind_point, 0);
}
