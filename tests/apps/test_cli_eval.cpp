// End-to-end tests of `vsing eval`: the golden data through the CLI, and every bad input of issue #2
// (message naming file, line and column; non-zero exit; no output file left behind).
#include <gtest/gtest.h>

#include "support/run_command.h"
#include "vsing/io/csv.h"
#include "support/test_paths.h"

using namespace vsing;
using test::run_vsing;

namespace {
const std::string kData = VSING_TEST_DATA_DIR;
const std::string kPts = "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n";
const std::string kPoses = "id,cx,cy,cz,qw,qx,qy,qz\na,0,0,0.5,0,1,0,0\n";

struct Case {
  std::string name, points, poses, expect;
};
}  // namespace

TEST(CliEval, GoldenDataThroughTheCommandLine) {
  test::TempDir d;
  const auto r = run_vsing("eval --points '" + kData + "/golden/core_golden_points.csv' --poses '" + kData +
                           "/golden/core_golden_poses.csv' -o '" + (d / "m.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable got = CsvTable::read(d / "m.csv");
  const CsvTable ref = CsvTable::read(kData + "/golden/core_golden.csv");
  ASSERT_EQ(got.rows(), ref.rows());
  EXPECT_EQ(got.header()[0], "id");
  for (std::size_t i = 0; i < got.rows(); ++i) {
    EXPECT_EQ(got.cell(i, 0), ref.cell(i, 0));
    EXPECT_EQ(got.cell(i, got.require("valid")), ref.cell(i, ref.require("valid")));
    if (ref.cell(i, ref.require("valid")) == "0") continue;
    const double t = ref.number(i, ref.require("trace_F"));
    EXPECT_NEAR(got.number(i, got.require("trace_F")), t, 1e-12 * t);  // numpy reference, see data/golden
    const double s1 = ref.number(i, ref.require("sigma_1"));
    EXPECT_NEAR(got.number(i, got.require("sigma_1")), s1, 1e-12 * s1);
  }
  // 17 significant digits.
  EXPECT_EQ(got.cell(0, got.require("x1")).find('.') != std::string::npos, true);
  EXPECT_GE(got.cell(0, got.require("trace_F")).size(), 17u);
}

TEST(CliEval, SigmaScalesTheFisherInformation) {
  test::TempDir d;
  test::write_text(d / "p.csv", kPts);
  test::write_text(d / "q.csv", kPoses);
  ASSERT_EQ(run_vsing("eval --points " + (d / "p.csv").string() + " --poses " + (d / "q.csv").string() + " -o " + (d / "a.csv").string()).exit_code, 0);
  ASSERT_EQ(run_vsing("eval --points " + (d / "p.csv").string() + " --poses " + (d / "q.csv").string() + " -o " + (d / "b.csv").string() + " --sigma 0.5").exit_code, 0);
  const CsvTable a = CsvTable::read(d / "a.csv"), b = CsvTable::read(d / "b.csv");
  // F ∝ 1/σ²: trace ×4, det F ×4⁶, λ_min ×4; σ's of L unchanged.
  EXPECT_NEAR(b.number(0, b.require("trace_F")), 4 * a.number(0, a.require("trace_F")), 1e-12 * b.number(0, b.require("trace_F")));
  EXPECT_NEAR(b.number(0, b.require("det_F")), 4096 * a.number(0, a.require("det_F")), 1e-12 * b.number(0, b.require("det_F")));
  EXPECT_EQ(a.cell(0, a.require("sigma_6")), b.cell(0, b.require("sigma_6")));
}

TEST(CliEval, BadInputsGiveAClearMessageAndNoOutput) {
  const std::vector<Case> cases = {
      {"missing points file", "", kPoses, "p.csv: no such file"},
      {"missing column", "X,Y\n1,2\n", kPoses, "p.csv:1: 'Z': missing column"},
      {"non-numeric", kPts, "id,cx,cy,cz,qw,qx,qy,qz\na,0,zero,0.5,0,1,0,0\n", "q.csv:2: 'cy': expected a number, found 'zero'"},
      {"non-finite", kPts, "id,cx,cy,cz,qw,qx,qy,qz\na,0,0,nan,0,1,0,0\n", "q.csv:2: 'cz': expected a finite number"},
      {"quaternion norm", kPts, "id,cx,cy,cz,qw,qx,qy,qz\na,0,0,0.5,0,1,0,0\nb,0,0,0.5,0,1.001,0,0\n",
       "q.csv:3: 'qw': quaternion (qw,qx,qy,qz) has norm 1.0009999"},
      {"collinear points", "X,Y,Z\n0,0,0\n1,1,1\n2,2,2\n", kPoses, "'points': the three object points are collinear"},
      {"coincident points", "X,Y,Z\n0,0,0\n1,1,1\n1,1,1\n", kPoses, "'points': two object points coincide"},
      {"missing pose column", kPts, "id,cx,cy,cz,qw,qx,qy\na,0,0,0.5,0,1,0\n", "q.csv:1: 'qz': missing column"},
      {"ragged row", kPts, "id,cx,cy,cz,qw,qx,qy,qz\na,0,0,0.5,0,1,0\n", "q.csv:2: expected 8 cells"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    test::TempDir d;
    if (!c.points.empty()) test::write_text(d / "p.csv", c.points);
    test::write_text(d / "q.csv", c.poses);
    const auto r = run_vsing("eval --points " + (d / "p.csv").string() + " --poses " + (d / "q.csv").string() + " -o " +
                             (d / "out.csv").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(d / "out.csv"));
    for (const auto& e : std::filesystem::directory_iterator(d.path))
      EXPECT_EQ(e.path().filename().string().find("tmp-"), std::string::npos) << "temporary left behind";  // .vsing-tmp-*
  }
}

TEST(CliEval, UsageErrorsExitNonZero) {
  EXPECT_NE(run_vsing("eval --points x.csv").exit_code, 0);
  EXPECT_NE(run_vsing("eval --points a --poses b -o c --sigma -1").exit_code, 0);
  EXPECT_NE(run_vsing("no-such-command").exit_code, 0);
}
