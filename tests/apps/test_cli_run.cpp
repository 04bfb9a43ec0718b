// End-to-end test of `vsing run` on the bundled default scenario, and its bad-input handling.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "vsing/io/csv.h"

using namespace vsing;
using test::run_vsing;

TEST(CliRun, DefaultScenarioWritesEveryListedOutput) {
  test::TempDir d;
  const auto r = run_vsing("run -o '" + (d / "out").string() + "' --only eval");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("results in"), std::string::npos);
  const auto manifest = nlohmann::json::parse(test::slurp(d / "out" / "manifest.json"));
  ASSERT_GE(manifest["outputs"].size(), 3u);
  // The resolved options of the command line: given (--only) and defaulted (--threads 0).
  EXPECT_EQ(manifest["options"]["only"], nlohmann::json::array({"eval"}));
  EXPECT_EQ(manifest["options"]["threads"], "0");
  EXPECT_EQ(manifest["options"]["no-figures"], "false");
  for (const auto& o : manifest["outputs"])
    EXPECT_TRUE(std::filesystem::exists(d / "out" / o["path"].get<std::string>())) << o["path"];
  const CsvTable t = CsvTable::read(d / "out" / "eval.csv");
  EXPECT_EQ(t.rows(), 25u);
  // The probe poses at d = 0 are rank 5; the other valid poses rank 6 (default rank_rtol 1e-10).
  int rank5 = 0, invalid = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (t.cell(i, t.require("valid")) == "0") {
      ++invalid;
      continue;
    }
    const bool on = t.cell(i, 0).find("_d0") != std::string::npos && t.cell(i, 0).size() == std::string("probe_az0_d0").size();
    rank5 += t.cell(i, t.require("rank")) == "5";
    if (on) {
      EXPECT_EQ(t.cell(i, t.require("rank")), "5") << t.cell(i, 0);
    }
  }
  EXPECT_EQ(rank5, 3);
  EXPECT_EQ(invalid, 1);  // looking_away
  const auto summary = nlohmann::json::parse(test::slurp(d / "out" / "summary.json"));
  EXPECT_EQ(summary["eval"]["rank_deficient"], 3);
  EXPECT_TRUE(std::filesystem::exists(d / "out" / "scenario.resolved.yaml"));
}

TEST(CliRun, BadScenarioIsAFieldLevelErrorAndWritesNothing) {
  test::TempDir d;
  test::write_text(d / "s.yaml", "name: bad\npoints: [[0,0,0],[1,0,0],[0,1,0]]\nnoise: {sigma: 0}\n");
  const auto r = run_vsing("run '" + (d / "s.yaml").string() + "' -o '" + (d / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("s.yaml:3: 'noise.sigma': expected a number > 0"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d / "out"));
  const auto r2 = run_vsing("run '" + (d / "none.yaml").string() + "'");
  EXPECT_EQ(r2.exit_code, 1);
  EXPECT_NE(r2.err.find("none.yaml: no such file"), std::string::npos);
}
