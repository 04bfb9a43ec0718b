// Tests of vsing/servo/output: the per-step CSV, the TUM trajectory and the trajectory point cloud of a
// two-step trajectory built by hand (every expected cell is that step's number, written with %.17g).
#include "vsing/servo/output.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"
#include "vsing/servo/simulate.h"

namespace vsing::servo {
namespace {

using test::slurp;
using test::TempDir;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> cells_of(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string c; std::getline(in, c, sep);) out.push_back(c);
  return out;
}

// Two steps of a one-point "trajectory": step 0 at the identity, step 1 rotated 90° about the world z axis
// (w_R_c's quaternion (cos 45°, 0, 0, sin 45°)) and moved to (0.1, -0.2, 0.5).
Trajectory two_steps() {
  Trajectory tr;
  for (int k = 0; k < 2; ++k) {
    StepRecord s;
    s.t = 0.01 * k;
    Mat3 R = Mat3::Identity();
    if (k == 1) R << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    s.w_T_c = Pose(R, k == 1 ? Vec3(0.1, -0.2, 0.5) : Vec3(0, 0, 1));
    s.xy = VecX(2);
    s.xy << 0.25 + k, -0.5;
    s.e = VecX(2);
    s.e << 3.0, 4.0;
    s.e_norm = 5.0;
    s.v << 1, 2, 2, 0, 0, 0;                 // ‖v‖ = 3
    s.v_classical << 0, 0, 0, 0, 3, 4;       // ‖v_classical‖ = 5
    s.sigma_min = 0.125, s.det_L = -2.5, s.trace_F = 7, s.det_F = 1e-9, s.lambda_min_F = 0.0625;
    s.cyl_distance = -0.03 * (k + 1);
    s.singular_distance = k == 0 ? 0.25 : std::numeric_limits<double>::infinity();  // +inf: no set, written nan
    s.av_metric = 0.5, s.av_weight = 2;
    s.solve_status = k == 0 ? SolveStatus::Ok : SolveStatus::Infeasible;  // written as 0 and 1
    tr.steps.push_back(s);
  }
  return tr;
}

TEST(ServoOutput, StepsCsvHeaderAndCells) {
  TempDir t;
  const Trajectory tr = two_steps();
  write_steps_csv(t / "steps.csv", tr);
  const auto lines = lines_of(slurp(t / "steps.csv"));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "t,cx,cy,cz,qw,qx,qy,qz,x1,y1,e_x1,e_y1,e_norm,vx,vy,vz,wx,wy,wz,vc_x,vc_y,vc_z,vc_wx,vc_wy,vc_wz,"
            "vc_norm,v_norm,sigma_min,det_L,trace_F,det_F,lambda_min_F,cyl_distance,av_metric,av_weight,solve_status,"
            "singular_distance");
  const auto head = cells_of(lines[0], ',');
  for (int k = 0; k < 2; ++k) {
    const auto c = cells_of(lines[1 + k], ',');
    ASSERT_EQ(c.size(), head.size());
    const auto at = [&](const std::string& name) {
      for (std::size_t i = 0; i < head.size(); ++i)
        if (head[i] == name) return std::stod(c[i]);
      ADD_FAILURE() << name;
      return std::numeric_limits<double>::quiet_NaN();
    };
    EXPECT_DOUBLE_EQ(at("t"), 0.01 * k);
    EXPECT_DOUBLE_EQ(at("cz"), k == 1 ? 0.5 : 1.0);
    EXPECT_DOUBLE_EQ(at("x1"), 0.25 + k);
    EXPECT_DOUBLE_EQ(at("e_y1"), 4.0);
    EXPECT_DOUBLE_EQ(at("v_norm"), 3.0);
    EXPECT_DOUBLE_EQ(at("vc_norm"), 5.0);
    EXPECT_DOUBLE_EQ(at("det_F"), 1e-9);
    EXPECT_DOUBLE_EQ(at("cyl_distance"), -0.03 * (k + 1));
    EXPECT_DOUBLE_EQ(at("solve_status"), k);
    if (k == 0) EXPECT_DOUBLE_EQ(at("singular_distance"), 0.25);
    else EXPECT_TRUE(std::isnan(at("singular_distance")));
    // The quaternion of a rotation of 90° about z: (cos 45°, 0, 0, sin 45°).
    EXPECT_NEAR(at("qw"), k == 1 ? std::sqrt(0.5) : 1.0, 1e-15);
    EXPECT_NEAR(at("qz"), k == 1 ? std::sqrt(0.5) : 0.0, 1e-15);
  }
}

TEST(ServoOutput, TumLinesAreTimeCentreAndQuaternionXyzw) {
  TempDir t;
  write_tum(t / "traj.tum", two_steps());
  const auto lines = lines_of(slurp(t / "traj.tum"));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("# t tx ty tz qx qy qz qw", 0), 0u) << lines[0];
  const auto c = cells_of(lines[2], ' ');
  ASSERT_EQ(c.size(), 8u);
  const double expected[8] = {0.01, 0.1, -0.2, 0.5, 0, 0, std::sqrt(0.5), std::sqrt(0.5)};
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(std::stod(c[i]), expected[i], 1e-15) << i;
}

TEST(ServoOutput, TrajectoryCloudHasTheCentresAndTheNineFields) {
  const PointCloud c = trajectory_cloud(two_steps());
  ASSERT_EQ(c.size(), 2u);
  ASSERT_EQ(c.field_count(), 9u);
  EXPECT_FLOAT_EQ(c.xyz[3], 0.1f);
  EXPECT_FLOAT_EQ(c.xyz[4], -0.2f);
  EXPECT_FLOAT_EQ(c.xyz[5], 0.5f);
  const auto f = [&](std::size_t point, const std::string& name) {
    const int i = c.field_index(name);
    EXPECT_GE(i, 0) << name;
    return c.fields[point * c.field_count() + static_cast<std::size_t>(i)];
  };
  EXPECT_FLOAT_EQ(f(1, "t"), 0.01f);
  EXPECT_FLOAT_EQ(f(0, "v_norm"), 3.0f);
  EXPECT_FLOAT_EQ(f(0, "vc_norm"), 5.0f);
  EXPECT_FLOAT_EQ(f(1, "lambda_min_F"), 0.0625f);
  EXPECT_FLOAT_EQ(f(1, "cyl_distance"), -0.06f);
}

}  // namespace
}  // namespace vsing::servo
