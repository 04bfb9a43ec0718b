// End-to-end tests of `vsing servo`: outputs of one experiment of the bundled paper scenario, and clear
// messages with a non-zero exit (and no output) on bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "vsing/export/point_cloud.h"
#include "support/test_paths.h"

using namespace vsing;

namespace {
const std::string kScenario = std::string(VSING_TEST_DATA_DIR) + "/scenarios/paper_servo.yaml";
}

TEST(ServoCommand, WritesCsvCloudsTumAndSummaryOfAnExperiment) {
  test::TempDir tmp;
  const auto r = test::run_vsing("servo '" + kScenario + "' --only eq19_no_av --no-figures -o '" + (tmp / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto dir = tmp / "out" / "eq19_no_av";
  const auto j = nlohmann::json::parse(test::slurp(dir / "summary.json"));
  // The same numbers as the library test (ServoPaper.HeavyPositionTaskCrosses...): two crossings.
  EXPECT_EQ(j["summary"]["crossings"].get<int>(), 2);
  EXPECT_TRUE(j["summary"]["converged"].get<bool>());
  const int steps = j["summary"]["steps"].get<int>();
  // CSV: header + one line per step; TUM: comment + one line per step with 8 columns.
  const std::string csv = test::slurp(dir / "steps.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), steps + 1);
  EXPECT_EQ(csv.rfind("t,cx,cy,cz,qw,qx,qy,qz,x1,y1", 0), 0u);
  const std::string tum = test::slurp(dir / "trajectory.tum");
  EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), steps + 1);
  const PointCloud ply = read_ply(dir / "trajectory.ply");
  EXPECT_EQ(static_cast<int>(ply.size()), steps);
  EXPECT_GE(ply.field_index("cyl_distance"), 0);
  const PointCloud pcd = read_pcd(dir / "trajectory.pcd");
  EXPECT_EQ(static_cast<int>(pcd.size()), steps);
  EXPECT_TRUE(std::filesystem::exists(tmp / "out" / "manifest.json"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "out" / "eq7"));  // --only
  // Determinism: a second run writes the same bytes.
  const auto r2 = test::run_vsing("servo '" + kScenario + "' --only eq19_no_av --no-figures --no-clouds -o '" +
                                  (tmp / "out2").string() + "'");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(test::slurp(tmp / "out2" / "eq19_no_av" / "steps.csv"), csv);
  EXPECT_EQ(test::slurp(tmp / "out2" / "eq19_no_av" / "trajectory.tum"), tum);
}

TEST(ServoCommand, BadInputFailsWithAClearMessageAndNoOutput) {
  test::TempDir tmp;
  const std::string yaml =
      "name: bad\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
      "servo:\n  start: {centre: [0.3, 0.04, 0.5]}\n  desired: {centre: [-0.28, -0.04, 0.5]}\n"
      "  experiments:\n    - name: a\n      controller:\n        active_vision: {metric: entropy}\n";
  test::write_text(tmp / "bad.yaml", yaml);
  const auto r = test::run_vsing("servo '" + (tmp / "bad.yaml").string() + "' -o '" + (tmp / "out").string() + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("bad.yaml:12"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown metric 'entropy'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "out"));
}
