// Tests of vsing/io/pose_csv: the pose and point formats of docs/conventions.md, and their errors.
#include "vsing/io/pose_csv.h"

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "vsing/io/input_error.h"

using namespace vsing;

TEST(PoseCsv, ReadsPosesWithAndWithoutId) {
  test::TempDir d;
  test::write_text(d / "a.csv", "id,cx,cy,cz,qw,qx,qy,qz\np1,0,0,1,0,1,0,0\n");
  bool has_id = false;
  auto p = read_poses_csv(d / "a.csv", &has_id);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(has_id);
  EXPECT_EQ(p[0].id, "p1");
  // q = (0, 1, 0, 0): rotation by π about x — the camera looks down −z_w, y_c = −y_w.
  EXPECT_NEAR(p[0].w_T_c.w_R_c(2, 2), -1.0, 1e-15);
  EXPECT_NEAR(p[0].w_T_c.to_camera(Vec3::Zero()).z(), 1.0, 1e-15);
  test::write_text(d / "b.csv", "cx,cy,cz,qw,qx,qy,qz\n0,0,1,1,0,0,0\n");
  p = read_poses_csv(d / "b.csv", &has_id);
  EXPECT_FALSE(has_id);
  EXPECT_TRUE(p[0].id.empty());
}

TEST(PoseCsv, WriteReadRoundTrip) {
  test::TempDir d;
  std::vector<PoseRecord> poses = {{"a", look_at(Vec3(0.3, 0.2, 0.5), Vec3::Zero(), 0.4)}};
  write_poses_csv(d / "p.csv", poses, true);
  const auto back = read_poses_csv(d / "p.csv");
  EXPECT_LT((back[0].w_T_c.w_R_c - poses[0].w_T_c.w_R_c).norm(), 1e-15);
  EXPECT_LT((back[0].w_T_c.w_c - poses[0].w_T_c.w_c).norm(), 1e-16);
}

TEST(PoseCsv, QuaternionNormErrorNamesTheLine) {
  test::TempDir d;
  test::write_text(d / "q.csv", "cx,cy,cz,qw,qx,qy,qz\n0,0,1,1,0,0,0\n0,0,1,1.00001,0,0,0\n");
  try {
    read_poses_csv(d / "q.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "qw");
    EXPECT_NE(e.message().find("unit quaternion"), std::string::npos);
  }
  test::write_text(d / "ok.csv", "cx,cy,cz,qw,qx,qy,qz\n0,0,1,1.0000005,0,0,0\n");
  EXPECT_NO_THROW(read_poses_csv(d / "ok.csv"));  // within 1e-6
}

TEST(PoseCsv, PointsNeedXYZ) {
  test::TempDir d;
  test::write_text(d / "p.csv", "X,Y\n1,2\n");
  EXPECT_THROW(read_points_csv(d / "p.csv"), InputError);
  test::write_text(d / "e.csv", "X,Y,Z\n");
  EXPECT_THROW(read_points_csv(d / "e.csv"), InputError);
}
