// Tests of vsing/core/evaluate: a pose with a point behind the camera is invalid, others match the metrics;
// a camera at an object point or in the object plane.
#include "vsing/core/evaluate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "vsing/core/interaction.h"

using namespace vsing;

TEST(Evaluate, ValidPoseMatchesTheMetrics) {
  EvalContext ctx;
  ctx.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  ctx.s = VecX::Ones(6);
  ctx.singular = SingularLocus::of_cylinder(singularity_cylinder(ctx.points));
  const Pose p = look_at(Vec3(0.2, 0.1, 0.5), Vec3::Zero());
  const PoseEvaluation ev = evaluate_pose(p, ctx);
  ASSERT_TRUE(ev.valid);
  const Metrics m = compute_metrics3(interaction_matrix3(observe(p, ctx.points)), Vec6::Ones());
  EXPECT_EQ(ev.metrics.sigma, m.sigma);
  EXPECT_NEAR(ev.cyl_distance, Vec2(0.2, 0.1).norm() - 0, 1.0);  // sanity: a finite distance
  EXPECT_NEAR(ev.cyl_distance, ctx.cylinder()->signed_distance(p.w_c), 0.0);
}

TEST(Evaluate, PointBehindTheCameraIsInvalidNotAnException) {
  EvalContext ctx;
  ctx.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  ctx.s = VecX::Ones(6);
  const PoseEvaluation ev = evaluate_pose(look_at(Vec3(0, 0, 0.5), Vec3(0, 0, 1)), ctx);
  EXPECT_FALSE(ev.valid);
  EXPECT_EQ(ev.behind_point, 0);
}

// evaluate_poses (the batched path the Python package uses) against evaluate_pose one pose at a time: the
// same bits for every pose, whatever its place in a batch, with poses behind the camera in between.
TEST(Evaluate, ManyPosesGiveTheBitsOfOnePoseAtATime) {
  EvalContext ctx;
  ctx.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  ctx.s = VecX::Constant(6, 4.0);
  ctx.singular = SingularLocus::of_cylinder(singularity_cylinder(ctx.points));
  std::vector<Pose> poses;
  for (int k = 0; k < 37; ++k) {
    const Vec3 c(0.3 * std::cos(0.7 * k), 0.25 * std::sin(1.3 * k), k % 5 == 2 ? -0.4 : 0.2 + 0.02 * k);
    poses.push_back(k % 5 == 2 ? look_at(c, Vec3(0, 0, -1)) : look_at(c, Vec3::Zero()));  // k % 5 == 2: behind
  }
  const std::size_t N = poses.size();
  std::vector<double> xy(6 * N), Z(3 * N), sigma(6 * N), cond(N), det_L(N), trace_F(N), det_F(N), logdet_F(N),
      lmin(N), lmax(N), cyl(N);
  std::vector<int> rank(N);
  std::unique_ptr<bool[]> valid(new bool[N]);
  EvalColumns out{xy.data(), Z.data(), sigma.data(), rank.data(), cond.data(), det_L.data(), trace_F.data(),
                  det_F.data(), logdet_F.data(), lmin.data(), lmax.data(), cyl.data(), valid.get()};
  evaluate_poses(poses.data(), N, ctx, out);
  int invalid = 0;
  for (std::size_t k = 0; k < N; ++k) {
    const PoseEvaluation ev = evaluate_pose(poses[k], ctx);
    ASSERT_EQ(valid[k], ev.valid) << k;
    EXPECT_EQ(cyl[k], ev.cyl_distance) << k;
    if (!ev.valid) {
      ++invalid;
      EXPECT_EQ(rank[k], -1);
      EXPECT_TRUE(std::isnan(sigma[6 * k]) && std::isnan(lmin[k]));
      continue;
    }
    for (int i = 0; i < 6; ++i) EXPECT_EQ(sigma[6 * k + i], ev.metrics.sigma[i]) << k;
    for (int i = 0; i < 6; ++i) EXPECT_EQ(xy[6 * k + i], ev.features.xy[i]) << k;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(Z[3 * k + i], ev.features.Z[i]) << k;
    EXPECT_EQ(rank[k], ev.metrics.rank);
    EXPECT_EQ(cond[k], ev.metrics.cond);
    EXPECT_EQ(det_L[k], ev.metrics.det_L);
    EXPECT_EQ(trace_F[k], ev.metrics.trace_F);
    EXPECT_EQ(det_F[k], ev.metrics.det_F);
    EXPECT_EQ(logdet_F[k], ev.metrics.logdet_F);
    EXPECT_EQ(lmin[k], ev.metrics.lambda_min_F);
    EXPECT_EQ(lmax[k], ev.metrics.lambda_max_F);
  }
  EXPECT_EQ(invalid, 7);  // k = 2, 7, ..., 32 look away from the points
}

// Poses a user may try at the edges: a camera centre exactly at an object point sees it at depth 0 (invalid,
// reason behind_camera, never a division by zero); a camera centre in the object plane (outside the
// cylinder) sees three collinear image points, yet L keeps rank 6 there, as the singular set is the cylinder
// alone: σ_min matches a camera 1e-6 above the plane to 1e-9, with no special case at the plane.
TEST(Evaluate, ACameraAtAnObjectPointOrInTheObjectPlane) {
  EvalContext ctx;
  ctx.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  ctx.s = VecX::Ones(6);
  ctx.singular = SingularLocus::of_cylinder(singularity_cylinder(ctx.points));
  const Vec3 centroid = (ctx.points[0] + ctx.points[1] + ctx.points[2]) / 3;
  for (const Vec3& c : {ctx.points[0], ctx.points[2]}) {
    const PoseEvaluation at = evaluate_pose(look_at(c, centroid), ctx);
    EXPECT_FALSE(at.valid);
    EXPECT_EQ(at.reason, InvalidReason::BehindCamera);
    EXPECT_STREQ(to_string(at.reason), "behind_camera");
  }
  const PoseEvaluation in = evaluate_pose(look_at(Vec3(0.5, 0, 0), centroid), ctx);
  const PoseEvaluation above = evaluate_pose(look_at(Vec3(0.5, 0, 1e-6), centroid), ctx);
  ASSERT_TRUE(in.valid);
  ASSERT_TRUE(above.valid);
  const VecX& xy = in.features.xy;  // collinear: the 2-D cross product of (p1 - p0) and (p2 - p0) vanishes
  EXPECT_NEAR((xy[2] - xy[0]) * (xy[5] - xy[1]) - (xy[3] - xy[1]) * (xy[4] - xy[0]), 0.0, 1e-15);
  EXPECT_GT(in.metrics.sigma[5], 0.1);  // 0.1779 (numpy SVD of the same L), far from rank-deficient
  EXPECT_NEAR(in.metrics.sigma[5], above.metrics.sigma[5], 1e-9);
  EXPECT_NEAR(in.cyl_distance, 0.4, 1e-5);  // 0.5 from the origin, 0.0041 off the axis, radius 0.0959
}
