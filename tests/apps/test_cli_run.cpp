// End-to-end test of `vsing run` on the bundled default scenario, and its bad-input handling.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "vsing/io/csv.h"
#include "support/test_paths.h"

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
  EXPECT_NE(r.err.find("s.yaml:3: 'noise.sigma': expected a number in [1e-20, 1e20]"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d / "out"));
  const auto r2 = run_vsing("run '" + (d / "none.yaml").string() + "'");
  EXPECT_EQ(r2.exit_code, 1);
  EXPECT_NE(r2.err.find("none.yaml: no such file"), std::string::npos);
}

namespace {
std::size_t count_png(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}
std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = 0; (p = text.find(what, p)) != std::string::npos; p += what.size()) ++n;
  return n;
}
}  // namespace

// --no-figures: no picture, no report.html, and still the curated report.md with the cylinder fit table.
TEST(CliRun, NoFiguresWritesTheCuratedReportWithoutPictures) {
  test::TempDir d;
  const auto r = run_vsing("run -o '" + (d / "out").string() + "' --only eval cylinder --no-figures");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_png(d / "out"), 0u);
  EXPECT_FALSE(std::filesystem::exists(d / "out" / "report.html"));
  const std::string md = test::slurp(d / "out" / "report.md");
  EXPECT_NE(md.find("## Cylinder reconstruction"), std::string::npos) << md;
  EXPECT_NE(md.find("| cgal_efficient_ransac | yes |"), std::string::npos) << md;
  // The default scenario's 25 evaluation poses (data/scenarios/default.yaml: 4 named + 7 distances x 3 azimuths).
  EXPECT_NE(md.find("25 poses, 24 valid"), std::string::npos) << md;
  EXPECT_EQ(md.find("eq19.crossing_times"), std::string::npos);  // no raw key/value dump
  const auto manifest = nlohmann::json::parse(test::slurp(d / "out" / "manifest.json"));
  bool listed = false;
  for (const auto& o : manifest["outputs"]) listed = listed || o["path"] == "report.md";
  EXPECT_TRUE(listed);
}

// A figure script that raises: the run fails with an error naming the script, not a silent gap.
TEST(CliRun, AFailingFigureScriptIsAnErrorNamingIt) {
  test::TempDir d;
  std::filesystem::create_directories(d / "analysis");
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(VSING_TESTS_DIR) / ".." / "analysis"))
    std::filesystem::copy_file(e.path(), d / "analysis" / e.path().filename());
  test::write_text(d / "analysis" / "reconstruct_plots.py", "def main(argv):\n    raise RuntimeError('deliberately broken')\n");
  const auto r = test::run_shell("VSING_ANALYSIS_DIR='" + (d / "analysis").string() + "' '" + VSING_BINARY + "' run -o '" +
                                 (d / "out").string() + "' --only cylinder");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("analysis script reconstruct_plots.py failed (RuntimeError: deliberately broken"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d / "out" / "report.md"));  // the run did not finish
}

// No interpreter that can draw: pictures are skipped with one note, and the run still succeeds.
TEST(CliRun, WithoutAPythonThatDrawsPicturesAreSkippedWithOneNote) {
  test::TempDir d;
  const auto r = test::run_shell(std::string("VSING_PYTHON=/bin/false '") + VSING_BINARY + "' run -o '" + (d / "out").string() +
                                 "' --only sweep cylinder");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_of(r.err, "pictures are skipped"), 1u) << r.err;
  EXPECT_EQ(count_png(d / "out"), 0u);
  EXPECT_TRUE(std::filesystem::exists(d / "out" / "report.md"));
}

// `vsing report DIR` rewrites report.md and report.html of a run; a missing directory is a user error.
TEST(CliRun, ReportCommandRewritesTheReportsOfARun) {
  test::TempDir d;
  const auto r = run_vsing("run -o '" + (d / "out").string() + "' --only eval cylinder --no-figures");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::filesystem::remove(d / "out" / "report.md");
  const auto rep = run_vsing("report '" + (d / "out").string() + "'");
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  EXPECT_NE(test::slurp(d / "out" / "report.md").find("## Cylinder reconstruction"), std::string::npos);
  const std::string html = test::slurp(d / "out" / "report.html");
  ASSERT_FALSE(html.empty()) << rep.err;
  EXPECT_NE(html.find("Scene in 3-D"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);  // plotly.js inlined
  const auto manifest = nlohmann::json::parse(test::slurp(d / "out" / "manifest.json"));
  int listed = 0;
  for (const auto& o : manifest["outputs"]) listed += o["path"] == "report.html" || o["path"] == "report.md";
  EXPECT_EQ(listed, 2);
  const auto bad = run_vsing("report '" + (d / "nowhere").string() + "'");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("nowhere"), std::string::npos) << bad.err;
}
