// End to end: `vsing sweep` quick form exactly as documented, bad input (message, non-zero exit, nothing
// that looks complete), shards + `vsing merge`, interrupted runs, and the golden map checked by `vsing compare`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

namespace fs = std::filesystem;
using vsing::test::run_vsing;
using vsing::test::slurp;
using vsing::test::TempDir;
using vsing::test::write_text;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

fs::path points_file(const TempDir& t) {
  const fs::path p = t / "P.csv";
  write_text(p, "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n");
  return p;
}

bool nothing_complete(const fs::path& dir) {
  if (!fs::exists(dir)) return true;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string fn = e.path().filename().string();
    if (fn.find(".summary.json") != std::string::npos || e.path().extension() == ".pcd" || e.path().extension() == ".ply" ||
        (e.path().extension() == ".csv" && e.path().parent_path() == dir))
      return false;
  }
  return true;
}

TEST(MapCli, QuickFormExactlyAsDocumented) {
  TempDir t;
  const fs::path P = points_file(t), dir = t / "DIR";
  const auto r = run_vsing("sweep --points " + q(P) + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 301 -o " + q(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = nlohmann::json::parse(slurp(dir / "slice.summary.json"));
  EXPECT_EQ(s["samples"], 301 * 301);
  EXPECT_EQ(s["valid"], 301 * 301);  // 0.5 above the table looking at the centroid: every point in front
  // The minimum of σ_min: at a node on the cylinder. Point 2 (−0.05, 0.08) is on it, and the 0.002 grid
  // holds the node above it, where L is singular to rounding.
  EXPECT_LT(s["min_sigma_min"]["value"].get<double>(), 1e-12);
  EXPECT_NEAR(s["min_sigma_min"]["position"][0].get<double>(), -0.05, 1e-12);
  EXPECT_NEAR(s["min_sigma_min"]["position"][1].get<double>(), 0.08, 1e-12);
  for (const char* f : {"slice.pcd", "slice.ply", "slice.csv", "manifest.json"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  if (std::string(VSING_TEST_PYTHON).size() || fs::exists("/usr/bin/python3")) {
    for (const char* f : {"log10_sigma_min", "log10_lambda_min", "log10_det_F", "trace_F", "log10_cond"})
      EXPECT_TRUE(fs::exists(dir / (std::string("slice.heat_") + f + ".png"))) << f << "\n" << r.err;
  }
}

TEST(MapCli, BadInputGetsAMessageANonZeroExitAndNoCompleteLookingOutput) {
  TempDir t;
  const fs::path P = points_file(t);
  write_text(t / "a_file", "x");
  const std::string base = "sweep --points " + q(P) + " --slice z=0.5 ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--extent=0.3,-0.3,-0.3,0.3 --resolution 5", "inverted range"},
      {"--extent=0.3,0.3,-0.3,0.3 --resolution 5", "empty range"},
      {"--extent=-0.3,0.3,-0.3,0.3 --resolution 0", "--resolution: found '0', expected an integer >= 1"},
      {"--extent=-0.3,0.3,-0.3,0.3 --resolution 3 --look-at 0,0,0.5", "coincides with the look-at target"},
      {"--extent=-0.3,0.3,-0.3,0.3 --resolution 3 --fields sigma_min,bogus", "unknown metric 'bogus'"},
      {"--extent=-0.3,0.3 --resolution 3", "expected 4 numbers"},
  };
  int k = 0;
  for (const auto& [args, msg] : cases) {
    const fs::path dir = t / ("out" + std::to_string(k++));
    const auto r = run_vsing(base + args + " -o " + q(dir));
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.err.find(msg), std::string::npos) << args << "\n" << r.err;
    EXPECT_TRUE(nothing_complete(dir)) << args;
    EXPECT_FALSE(fs::exists(dir / "slice.parts")) << args;  // no leftovers that would block the corrected run
  }
  const auto r = run_vsing(base + "--extent=-0.3,0.3,-0.3,0.3 --resolution 3 -o " + q(t / "a_file" / "sub"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("a_file"), std::string::npos) << r.err;
  // Neither a scenario nor --points: the bundled scenario's points (docs/commands.md, SCENARIO), not an error.
  const auto r2 = run_vsing("sweep --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 3 --no-figures --formats csv -o " + q(t / "x"));
  EXPECT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_NE(vsing::test::slurp(t / "x" / "manifest.json").find("default.yaml"), std::string::npos);
}

// The batched kernels run on the best instruction set the CPU has (VSING_ISA sets a ceiling): every one
// gives the same bytes, and a bad VSING_ISA is a clear error before anything is written.
TEST(MapCli, SameBytesOnEveryInstructionSet) {
  TempDir t;
  const fs::path P = points_file(t);
  const std::string base = "sweep --points " + q(P) + " --slice z=0.3 --extent=-0.2,0.2,-0.2,0.2 --resolution 41 --no-figures ";
  ASSERT_EQ(run_vsing(base + "-o " + q(t / "best")).exit_code, 0);
  const std::string isa = nlohmann::json::parse(slurp(t / "best" / "manifest.json"))["versions"]["kernels"];
  EXPECT_TRUE(isa == "avx512" || isa == "avx2" || isa == "generic") << isa;
  for (const char* lower : {"avx2", "generic"}) {
    const auto r = vsing::test::run_shell(std::string("VSING_ISA=") + lower + " '" + VSING_BINARY + "' " + base + "-o " +
                                          q(t / lower));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* f : {"slice.pcd", "slice.csv", "slice.ply", "slice.summary.json"})
      EXPECT_TRUE(slurp(t / "best" / f) == slurp(t / lower / f)) << lower << " " << f;
  }
  const auto bad = vsing::test::run_shell(std::string("VSING_ISA=sse9 '") + VSING_BINARY + "' " + base + "-o " + q(t / "bad"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("VSING_ISA='sse9': expected avx512, avx2 or generic"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(t / "bad"));
}

TEST(MapCli, ShardsMergeAndInterruptedRunsContinue) {
  TempDir t;
  const fs::path P = points_file(t);
  const std::string base = "sweep --points " + q(P) + " --box --extent=-0.2,0.2,-0.2,0.2,0.3,0.6 --resolution 9,8,5 "
                           "--chunk-size 50 --no-figures --fields sigma_min,det_F,sign_det_L,valid ";
  ASSERT_EQ(run_vsing(base + "-o " + q(t / "whole")).exit_code, 0);
  ASSERT_EQ(run_vsing(base + "--shard 0/2 -o " + q(t / "s0")).exit_code, 0);
  ASSERT_EQ(run_vsing(base + "--shard 1/2 -o " + q(t / "s1")).exit_code, 0);
  const auto m = run_vsing("merge " + q(t / "s0") + " " + q(t / "s1") + " --no-figures -o " + q(t / "merged"));
  ASSERT_EQ(m.exit_code, 0) << m.err;
  for (const char* f : {"slice.pcd", "slice.csv", "slice.ply", "slice.summary.json"})
    EXPECT_TRUE(slurp(t / "whole" / f) == slurp(t / "merged" / f)) << f;
  // Directory form of compare: every .pcd and .csv of the reference directory, exact here.
  const auto c = run_vsing("compare " + q(t / "whole") + " " + q(t / "merged") + " --rtol 0 --atol 0");
  EXPECT_EQ(c.exit_code, 0) << c.out;
  EXPECT_NE(c.out.find("slice.pcd"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("slice.csv"), std::string::npos) << c.out;
  // Interrupted (time-boxed) run: exit 2, nothing complete-looking, the rerun finishes with the same bytes.
  const auto i1 = run_vsing(base + "--max-chunks 3 -o " + q(t / "res"));
  EXPECT_EQ(i1.exit_code, 2) << i1.err;
  EXPECT_NE(i1.err.find("rerun"), std::string::npos);
  EXPECT_TRUE(nothing_complete(t / "res"));
  ASSERT_EQ(run_vsing(base + "--threads 2 -o " + q(t / "res")).exit_code, 0);
  EXPECT_TRUE(slurp(t / "whole" / "slice.pcd") == slurp(t / "res" / "slice.pcd"));
  EXPECT_TRUE(slurp(t / "whole" / "slice.csv") == slurp(t / "res" / "slice.csv"));
}

// The golden map (data/golden/map_slice_golden.csv, provenance in data/golden/README.md).
TEST(MapCli, GoldenMapMatchesAndCompareCatchesADifference) {
  TempDir t;
  const fs::path P = points_file(t), golden = fs::path(VSING_TEST_DATA_DIR) / "golden" / "map_slice_golden.csv";
  const auto r = run_vsing("sweep --points " + q(P) + " --slice z=0.4 --extent=-0.15,0.15,-0.15,0.15 --resolution 11 "
                           "--roll 20 --formats csv --no-figures -o " + q(t / "new"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Float32 storage: 9 significant digits, hence rtol 1e-6 (well above one float ulp, 6e-8).
  const auto c = run_vsing("compare " + q(golden) + " " + q(t / "new" / "slice.csv") + " --rtol 1e-6 --atol 1e-12");
  EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
  // Change one σ_min by 1e-4 relative: beyond tolerance, exit 1, and the worst sample is that one.
  std::string text = slurp(t / "new" / "slice.csv");
  std::istringstream in(text);
  std::string line, header, out;
  std::getline(in, header);
  out = header + "\n";
  int row = 0;
  std::size_t col = 0;
  {
    std::istringstream h(header);
    std::string name;
    for (std::size_t k = 0; std::getline(h, name, ','); ++k)
      if (name == "sigma_min") col = k;
  }
  while (std::getline(in, line)) {
    if (++row == 60) {
      std::vector<std::string> cells;
      std::istringstream l(line);
      std::string cell;
      while (std::getline(l, cell, ',')) cells.push_back(cell);
      cells[col] = std::to_string(std::stod(cells[col]) * (1 + 1e-4));
      line.clear();
      for (std::size_t k = 0; k < cells.size(); ++k) line += (k ? "," : "") + cells[k];
    }
    out += line + "\n";
  }
  write_text(t / "bad.csv", out);
  const auto d = run_vsing("compare " + q(golden) + " " + q(t / "bad.csv") + " --rtol 1e-6 --atol 1e-12");
  EXPECT_EQ(d.exit_code, 1) << d.out << d.err;
  EXPECT_NE(d.out.find("row 60  sigma_min"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("1 beyond"), std::string::npos) << d.out;
}

}  // namespace

namespace {
// The sweep stage of `vsing run` on the bundled default scenario: its three maps, registered in the manifest.
TEST(MapCli, RunStageWritesTheDefaultScenarioMaps) {
  TempDir t;
  const auto r = run_vsing("run --only sweep -o " + q(t / "run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto manifest = nlohmann::json::parse(slurp(t / "run" / "manifest.json"));
  std::vector<std::string> listed;
  for (const auto& o : manifest["outputs"]) listed.push_back(o["path"]);
  for (const char* m : {"horizontal", "vertical", "volume"}) {
    const fs::path s = t / "run" / "maps" / (std::string(m) + ".summary.json");
    ASSERT_TRUE(fs::exists(s)) << s;
    EXPECT_NE(std::find(listed.begin(), listed.end(), "maps/" + std::string(m) + ".pcd"), listed.end()) << m;
    // Every default map crosses the cylinder: some samples are singular.
    EXPECT_GT(nlohmann::json::parse(slurp(s))["singular"].get<int>(), 0) << m;
  }
  EXPECT_NE(std::find(listed.begin(), listed.end(), "maps/horizontal.heat_log10_sigma_min.png"), listed.end());
  const auto summary = nlohmann::json::parse(slurp(t / "run" / "summary.json"));
  EXPECT_EQ(summary["sweep"]["horizontal"]["samples"], 101 * 101);
}
}  // namespace
