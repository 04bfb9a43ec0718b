// Tests of vsing/io/eval_csv: the column set of `vsing eval` and the nan rows of invalid poses.
#include "vsing/io/eval_csv.h"

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "vsing/io/csv.h"

using namespace vsing;

TEST(EvalCsv, ColumnsForThreePoints) {
  const auto c = eval_columns(3, true, true);
  const std::vector<std::string> want = {"id", "x1", "y1", "x2", "y2", "x3", "y3", "Z1", "Z2", "Z3", "sigma_1",
                                         "sigma_2", "sigma_3", "sigma_4", "sigma_5", "sigma_6", "rank", "cond",
                                         "det_L", "trace_F", "det_F", "logdet_F", "lambda_min_F", "lambda_max_F",
                                         "cyl_distance", "valid", "reason"};
  EXPECT_EQ(c, want);
}

TEST(EvalCsv, InvalidPosesAreNanRowsAndTheRunGoesOn) {
  test::TempDir d;
  EvalContext ctx;
  ctx.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  ctx.s = VecX::Ones(6);
  ctx.singular = SingularLocus::of_cylinder(singularity_cylinder(ctx.points));
  const std::vector<Pose> poses = {look_at(Vec3(0, 0, 0.5), Vec3(0, 0, 1)), look_at(Vec3(0, 0, 0.5), Vec3::Zero())};
  write_eval_csv(d / "e.csv", ctx, poses, nullptr);
  const CsvTable t = CsvTable::read(d / "e.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.cell(0, t.require("valid")), "0");
  EXPECT_EQ(t.cell(0, t.require("reason")), "behind_camera");
  EXPECT_EQ(t.cell(1, t.require("reason")), "");
  EXPECT_EQ(t.cell(0, t.require("sigma_1")), "nan");
  EXPECT_EQ(t.cell(0, t.require("rank")), "nan");
  EXPECT_NE(t.cell(0, t.require("cyl_distance")), "nan");  // the centre's distance is still defined
  EXPECT_EQ(t.cell(1, t.require("valid")), "1");
  EXPECT_EQ(t.cell(1, t.require("rank")), "6");
  EXPECT_NEAR(t.number(1, t.require("Z1")), 0.5, 1e-15);
}

// A finite pose far beyond the scene's scale: 1/Z² underflows in F, the SVD returns NaN. Such a pose is
// invalid with its reason, not valid with NaN metrics.
TEST(EvalCsv, APoseWhoseNumbersOverflowIsInvalidWithItsReason) {
  test::TempDir d;
  EvalContext ctx;
  ctx.points = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  ctx.s = VecX::Ones(6);
  ctx.singular = SingularLocus::of_cylinder(singularity_cylinder(ctx.points));
  const std::vector<Pose> poses = {look_at(Vec3(0, 0, 1e150), Vec3::Zero()), look_at(Vec3(0, 0, 0.5), Vec3::Zero())};
  const auto evs = write_eval_csv(d / "e.csv", ctx, poses, nullptr);
  const CsvTable t = CsvTable::read(d / "e.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.cell(0, t.require("valid")), "0");
  EXPECT_EQ(t.cell(0, t.require("reason")), "non_finite");
  EXPECT_EQ(t.cell(0, t.require("sigma_6")), "nan");
  EXPECT_EQ(evs[0].reason, InvalidReason::NonFinite);
  EXPECT_EQ(t.cell(1, t.require("valid")), "1");
}
