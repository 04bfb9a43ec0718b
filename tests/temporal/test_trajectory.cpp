// Trajectory files (TUM, pose CSV with and without t) and the generated crossing / around trajectories.
#include "vsing/temporal/trajectory.h"

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "temporal_fixture.h"
#include "vsing/io/input_error.h"

using namespace vsing;
using namespace vsing::temporal;
using vsing::test::TempDir;
using vsing::test::write_text;

TEST(TemporalTrajectory, TumRoundTrip) {
  TempDir dir;
  const auto tr = vsing::test::line_trajectory(11);
  write_tum(dir / "a.tum", tr);
  const auto back = read_trajectory(dir / "a.tum");
  ASSERT_EQ(back.size(), 11);
  for (int k = 0; k < 11; ++k) {
    EXPECT_DOUBLE_EQ(back.t[k], tr.t[k]);
    EXPECT_LE((back.w_T_c[k].w_c - tr.w_T_c[k].w_c).norm(), 1e-15);
    EXPECT_LE((back.w_T_c[k].w_R_c - tr.w_T_c[k].w_R_c).norm(), 1e-14);
  }
}

TEST(TemporalTrajectory, TumQuaternionOrderIsXyzw) {
  // TUM stores qx qy qz qw: a 90° rotation about z is (0, 0, s, s) with s = √½.
  TempDir dir;
  write_text(dir / "b.txt", "# t tx ty tz qx qy qz qw\n0 1 2 3 0 0 0.70710678118654752 0.70710678118654752\n"
                            "0.5 1 2 3 0 0 0 1\n");
  const auto tr = read_trajectory(dir / "b.txt");
  ASSERT_EQ(tr.size(), 2);
  EXPECT_NEAR(tr.w_T_c[0].w_R_c(1, 0), 1.0, 1e-15);  // camera x axis → world y
  EXPECT_EQ(tr.w_T_c[0].w_c, Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(tr.t[1], 0.5);
}

TEST(TemporalTrajectory, CsvWithAndWithoutTime) {
  TempDir dir;
  write_text(dir / "p.csv", "id,cx,cy,cz,qw,qx,qy,qz\na,0,0,1,1,0,0,0\nb,0,0,2,1,0,0,0\nc,0,0,3,1,0,0,0\n");
  const auto tr = read_trajectory(dir / "p.csv", 0.25);
  ASSERT_EQ(tr.size(), 3);
  EXPECT_DOUBLE_EQ(tr.t[2], 0.5);  // k · default_dt
  write_text(dir / "q.csv", "t,cx,cy,cz,qw,qx,qy,qz\n0.0,0,0,1,1,0,0,0\n0.3,0,0,2,1,0,0,0\n");
  EXPECT_DOUBLE_EQ(read_trajectory(dir / "q.csv").t[1], 0.3);
}

TEST(TemporalTrajectory, BadFilesNameTheLineAndField) {
  TempDir dir;
  auto message = [&](const std::string& name, const std::string& text) {
    write_text(dir / name, text);
    try {
      read_trajectory(dir / name);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("a.tum", "0 0 0 1 0 0 0 1\n1 0 0 x 0 0 0 1\n").find(":2: 'tz'"), std::string::npos);
  EXPECT_NE(message("b.tum", "0 0 0 1 0 0 0 2\n1 0 0 1 0 0 0 1\n").find(":1: 'qw'"), std::string::npos);
  EXPECT_NE(message("c.tum", "0 0 0 1 0 0 0 1\n0 0 0 1 0 0 0 1\n").find("increase strictly"), std::string::npos);
  EXPECT_NE(message("d.tum", "0 0 0 1 0 0 1\n").find("expected 8 numbers"), std::string::npos);
  EXPECT_NE(message("e.tum", "0 0 0 1 0 0 0 1\n").find("at least 2 poses"), std::string::npos);
  EXPECT_NE(message("f.csv", "cx,cy,cz,qw,qx,qy\n0,0,1,1,0,0\n").find("'qz': missing column"), std::string::npos);
  EXPECT_THROW(read_trajectory(dir / "missing.tum"), InputError);
}

TEST(TemporalTrajectory, TimeOrderErrorsNameTheLaterPosesLine) {
  TempDir dir;
  auto message = [&](const std::string& name, const std::string& text) {
    write_text(dir / name, text);
    try {
      read_trajectory(dir / name);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Line 4 (after a comment and a blank line) repeats the time of line 2.
  EXPECT_EQ(message("g.tum", "# t tx ty tz qx qy qz qw\n0 0 0 1 0 0 0 1\n\n0 0 0 2 0 0 0 1\n"),
            (dir / "g.tum").string() + ":4: 't': times must increase strictly: 0 after 0");
  EXPECT_EQ(message("h.csv", "t,cx,cy,cz,qw,qx,qy,qz\n1,0,0,1,1,0,0,0\n0.5,0,0,2,1,0,0,0\n"),
            (dir / "h.csv").string() + ":3: 't': times must increase strictly: 0.5 after 1");
}

TEST(TemporalTrajectory, FormatsWithoutTimesGetTheDefaultStep) {
  // KITTI rows (3×4 [R | c], identity rotation) carry no time: t_k = k·default_dt.
  TempDir dir;
  write_text(dir / "k.kitti", "1 0 0 0 0 1 0 0 0 0 1 1\n1 0 0 0 0 1 0 0 0 0 1 2\n1 0 0 0 0 1 0 0 0 0 1 3\n");
  const auto tr = read_trajectory(dir / "k.kitti", 0.5);
  ASSERT_EQ(tr.size(), 3);
  EXPECT_DOUBLE_EQ(tr.t[2], 1.0);
  EXPECT_EQ(tr.w_T_c[2].w_c, Vec3(0, 0, 3));
  // An explicit format reads a file whatever its name.
  write_text(dir / "k.txt", "1 0 0 0 0 1 0 0 0 0 1 1\n1 0 0 0 0 1 0 0 0 0 1 2\n");
  EXPECT_EQ(read_trajectory(dir / "k.txt", 1.0, PoseFormat::Kitti).size(), 2);
}

TEST(TemporalTrajectory, LineCrossesTheCylinderTwiceCircleNever) {
  const Points3 pts = vsing::test::default_points();
  const Cylinder cyl = singularity_cylinder(pts);
  const auto count_crossings = [&](const Trajectory& tr, double* dmin, double* dmax) {
    int n = 0;
    *dmin = 1e9, *dmax = -1e9;
    for (int k = 0; k < tr.size(); ++k) {
      const double d = cyl.signed_distance(tr.w_T_c[k].w_c);
      *dmin = std::min(*dmin, d), *dmax = std::max(*dmax, d);
      if (k > 0 && (d > 0) != (cyl.signed_distance(tr.w_T_c[k - 1].w_c) > 0)) ++n;
    }
    return n;
  };
  double lo, hi;
  EXPECT_EQ(count_crossings(vsing::test::line_trajectory(101), &lo, &hi), 2);
  // Offset 0.5 r: the closest centre to the axis is at ρ = 0.5 r (signed distance −0.5 r), the ends at
  // ρ = r·√(2² + 0.5²).
  EXPECT_NEAR(lo, -0.5 * cyl.radius, 1e-12);
  EXPECT_NEAR(hi, cyl.radius * (std::sqrt(4.25) - 1), 1e-12);
  EXPECT_EQ(count_crossings(vsing::test::circle_trajectory(101), &lo, &hi), 0);
  EXPECT_NEAR(lo, 0.5 * cyl.radius, 1e-12);  // radius 1.5 r: signed distance 0.5 r all the way
  EXPECT_NEAR(hi, 0.5 * cyl.radius, 1e-12);
  TrajectorySpec bad;
  bad.n = 1;
  EXPECT_THROW(generate_trajectory(bad, cyl, pts[0], Vec3::Zero()), Error);
}
