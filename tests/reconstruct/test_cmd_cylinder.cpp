// End to end: `vsing cylinder` with points alone, with a map file, with four points, with bad input; and the
// `cylinder` stage of `vsing run`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace vsing::test {
namespace {

nlohmann::json read_json(const std::filesystem::path& p) { return nlohmann::json::parse(slurp(p)); }

TEST(CmdCylinder, PointsAloneIsEnough) {
  TempDir tmp;
  write_text(tmp / "p.csv", "X,Y,Z\n1.1,0.2,3.0\n0.7,0.5,3.1\n0.8,-0.1,2.7\n");
  const auto r = run_vsing("cylinder --points '" + (tmp / "p.csv").string() + "' -o '" + (tmp / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"report.json", "samples.pcd", "samples.ply", "samples.csv", "cylinder_mesh.ply",
                        "cylinder_mesh.off", "manifest.json"})
    EXPECT_TRUE(std::filesystem::exists(tmp / "out" / f)) << f;
  if (std::string(VSING_TEST_PYTHON).size()) {
    EXPECT_TRUE(std::filesystem::exists(tmp / "out" / "cylinder_top.png"));
    EXPECT_TRUE(std::filesystem::exists(tmp / "out" / "cylinder_3d.png"));
  }
  const auto j = read_json(tmp / "out" / "report.json");
  EXPECT_EQ(j["result"]["fit"], "nlopt_polish");
  // The targets (polished fit against core's singularity_cylinder).
  EXPECT_LE(j["result"]["vs_analytic"]["radius_error_rel"].get<double>(), 1e-4);
  EXPECT_LE(j["result"]["vs_analytic"]["axis_angle_deg"].get<double>(), 0.01);
  EXPECT_TRUE(j["fits"]["cgal"]["found"].get<bool>());
  EXPECT_TRUE(j["fits"]["pcl"]["found"].get<bool>());
  EXPECT_NE(r.out.find("radius error"), std::string::npos) << r.out;
  const auto m = read_json(tmp / "out" / "manifest.json");
  EXPECT_GE(m["outputs"].size(), 7u);
}

TEST(CmdCylinder, FromAMapFile) {
  TempDir tmp;
  // A map written by hand: g = (2A)²(r² − ρ²) for the unit right triangle (circumcentre (0.5, 0.5),
  // r = √0.5, (2A)² = 1), on a 21³ grid over [−1, 2]² × [0.2, 1.2]: the cubic polish is exact for it.
  std::string csv = "x,y,z,g\n";
  for (int k = 0; k <= 20; ++k)
    for (int j = 0; j <= 20; ++j)
      for (int i = 0; i <= 20; ++i) {
        const double x = -1 + 3.0 * i / 20, y = -1 + 3.0 * j / 20, z = 0.2 + 1.0 * k / 20;
        const double rho2 = (x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5);
        char line[128];
        std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", x, y, z, 0.5 - rho2);
        csv += line;
      }
  // Given as a map directory: the sample file is found in it.
  std::filesystem::create_directories(tmp / "map");
  write_text(tmp / "map" / "samples.csv", csv);
  write_text(tmp / "map" / "notes.txt", "not a sample file\n");
  const auto r = run_vsing("cylinder --samples '" + (tmp / "map").string() + "' -o '" + (tmp / "out").string() + "' --no-figures");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(tmp / "out" / "report.json");
  EXPECT_EQ(j["samples"]["method"], "zero_crossing_cubic");
  EXPECT_NEAR(j["result"]["cylinder"]["radius"].get<double>(), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(std::abs(j["result"]["cylinder"]["axis_direction"][2].get<double>()), 1.0, 1e-9);
}

TEST(CmdCylinder, FourPointsReportInsteadOfAFit) {
  TempDir tmp;
  write_text(tmp / "p.csv", "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n0.02,-0.09,0.01\n");
  const auto r = run_vsing("cylinder --points '" + (tmp / "p.csv").string() + "' -o '" + (tmp / "out").string() + "' --cells 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(tmp / "out" / "report.json");
  EXPECT_FALSE(j["cylinder_expected"].get<bool>());
  EXPECT_TRUE(j.contains("local_minima"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "out" / "cylinder_mesh.ply"));
}

TEST(CmdCylinder, FourPointsExactCentresAreProved) {
  // Issue 33: the exact set `vsing cylinder` reports for four points shares singular-set's certificate; with a
  // triple 2.5e-8 from collinear both centres were ~120 m off and "certified". Reference: sympy Gröbner basis,
  // data/singular_set/near_collinear_reference.csv.
  TempDir tmp;
  write_text(tmp / "c.csv", "X,Y,Z\n0,0,0\n1,0,0\n2,0,1e-7\n0.3,0.9,0.3\n");
  const auto r = run_vsing("cylinder --points '" + (tmp / "c.csv").string() + "' -o '" + (tmp / "out").string() + "' --cells 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(tmp / "out" / "report.json")["exact"];
  ASSERT_TRUE(j["certified"].get<bool>()) << j.dump();
  ASSERT_EQ(j["count"].get<int>(), 2);
  double best = 1e300;
  for (const auto& c : j["centres"]) {
    EXPECT_TRUE(c["certified"].get<bool>());
    const double dx = c["position"][0].get<double>() - 0.3000000314500007,
                 dy = c["position"][1].get<double>() - 1.0000000148333328,
                 dz = c["position"][2].get<double>() + 1.0500000628999905e-08;
    best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  EXPECT_LE(best, 1e-12);
}

TEST(CmdCylinder, CollinearPointsFailClearly) {
  TempDir tmp;
  write_text(tmp / "p.csv", "X,Y,Z\n0,0,0\n1,1,0\n2,2,0\n");
  const auto r = run_vsing("cylinder --points '" + (tmp / "p.csv").string() + "' -o '" + (tmp / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("p.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("collinear"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "out" / "report.json"));
}

TEST(CmdCylinder, BadSamplesFailClearly) {
  TempDir tmp;
  write_text(tmp / "m.csv", "x,y,z,trace_F\n0,0,0,1\n1,0,0,2\n");
  const auto r = run_vsing("cylinder --samples '" + (tmp / "m.csv").string() + "' -o '" + (tmp / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("m.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sigma_min"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "out"));
  const auto r2 = run_vsing("cylinder -o '" + (tmp / "out").string() + "'");
  EXPECT_EQ(r2.exit_code, 1);
  EXPECT_NE(r2.err.find("--points"), std::string::npos) << r2.err;
}

TEST(CmdRun, CylinderStage) {
  TempDir tmp;
  const auto r = run_vsing("run --only cylinder -o '" + (tmp / "run").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = read_json(tmp / "run" / "summary.json");
  EXPECT_EQ(s["cylinder"]["fit"], "nlopt_polish");
  EXPECT_LE(s["cylinder"]["vs_analytic"]["radius_error_rel"].get<double>(), 1e-4);
  const auto m = read_json(tmp / "run" / "manifest.json");
  bool listed = false;
  for (const auto& o : m["outputs"]) listed = listed || o["path"] == "cylinder/report.json";
  EXPECT_TRUE(listed);
}

}  // namespace
}  // namespace vsing::test
