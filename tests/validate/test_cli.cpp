// End-to-end tests of `vsing validate` and the validate stage of `vsing run`: outputs and manifest, shards +
// merge equal to one run, resume, bad input with its field and no output.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_paths.h"
#include "small_campaign.h"
#include "vsing/export/point_cloud.h"
#include "vsing/io/csv.h"

using namespace vsing::test;

namespace {
const char* const kScenario = kSmallCampaignYaml;
// Every regular file under `dir` (relative path -> bytes).
std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && !e.is_symlink()) m[std::filesystem::relative(e.path(), dir).string()] = slurp(e.path());
  return m;
}

// Issue 33: a rerun that is refused destroyed the first run's outputs (runs.csv, aggregate.*, campaign.json,
// manifest.json, pose_check.*, trajectories.*), and a rerun after changing the camera or noise.sigma reused the
// old blocks ("0 computed"). Now every check runs before the first output is touched: the directory is
// byte-for-byte what the first run left, and the other camera / sigma is another campaign.
TEST(ValidateCli, ARefusedRerunDestroysNothingAndAnotherCameraOrSigmaIsAnotherCampaign) {
  TempDir dir;
  write_text(dir / "s.yaml", kScenario);
  const std::string d = (dir / "D").string();
  auto r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + d + "' --no-figures --count 8");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto before = snapshot(dir / "D");
  ASSERT_TRUE(before.count("runs.csv") && before.count("manifest.json") && before.count("campaign.json"));
  r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + d + "' --no-figures --count 9");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("holds blocks of another campaign"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(dir / "D"), before);
  // The camera and noise.sigma make the runs: refused the same way, nothing touched.
  for (const char* head : {"camera: {fx: 400, fy: 400, u0: 320, v0: 240, width: 640, height: 480}\n",
                           "noise: {sigma: 0.5}\n"}) {
    write_text(dir / "t.yaml", std::string(head) + kScenario);
    r = run_vsing("validate '" + (dir / "t.yaml").string() + "' -o '" + d + "' --no-figures --count 8");
    EXPECT_EQ(r.exit_code, 1) << head << r.out;
    EXPECT_NE(r.err.find("holds blocks of another campaign"), std::string::npos) << r.err;
    EXPECT_EQ(snapshot(dir / "D"), before) << head;
  }
  // A FIFO among the blocks, and a damaged block when merging: refused before any output is touched.
  const auto blocks = dir / "D" / "blocks";
  ASSERT_EQ(mkfifo((blocks / "block_000009.csv").c_str(), 0600), 0);
  r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + d + "' --no-figures --count 8");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("block_000009.csv: is a FIFO (named pipe)"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(dir / "D"), before);
  std::filesystem::remove(blocks / "block_000009.csv");
  {
    std::ofstream f(blocks / "block_000001.csv", std::ios::app);
    f << "x";
  }
  const auto damaged = snapshot(dir / "D");
  r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + d + "' --no-figures --count 8 --merge");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("block_000001.csv: its bytes do not match their checksum"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(dir / "D"), damaged);
  // Without --merge the damaged block is computed again (never reused): the same runs.csv as the first run.
  r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + d + "' --no-figures --count 8");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 blocks computed"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir / "D" / "runs.csv"), before.at("runs.csv"));
}

}  // namespace

TEST(ValidateCli, WritesEveryOutputAndShardsMergeToTheSameBytes) {
  TempDir dir;
  write_text(dir / "s.yaml", kScenario);
  const auto full = dir / "full";
  auto r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + full.string() + "' --no-figures");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"runs.csv", "aggregate.md", "aggregate.json", "trajectories.pcd", "trajectories.ply",
                        "pose_check.csv", "pose_check.json", "campaign.json", "manifest.json", "validate_summary.json"})
    EXPECT_TRUE(std::filesystem::exists(full / f)) << f;
  const auto runs = vsing::CsvTable::read(full / "runs.csv");
  EXPECT_EQ(runs.rows(), 20u);  // 10 starts x 2 controllers
  const auto pcd = vsing::read_pcd(full / "trajectories.pcd");
  EXPECT_GT(pcd.size(), 20u);
  EXPECT_GE(pcd.field_index("controller"), 0);
  const auto m = nlohmann::json::parse(slurp(full / "manifest.json"));
  EXPECT_GE(m["outputs"].size(), 9u);
  // Rerun: every block reused, same bytes.
  const std::string before = slurp(full / "runs.csv");
  r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + full.string() + "' --no-figures --no-pose-check");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("0 blocks computed, 5 reused"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(full / "runs.csv"), before);
  // Two shards (one thread each) into one directory, then --merge.
  const auto sh = dir / "sharded";
  for (const char* s : {"0/2", "1/2"}) {
    r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + sh.string() + "' --shard " + s + " --threads 1");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + sh.string() + "' --merge --no-figures");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(sh / "runs.csv"), before);
  EXPECT_EQ(slurp(sh / "aggregate.json"), slurp(full / "aggregate.json"));
}

TEST(ValidateCli, BadInputFailsClearlyWithoutOutput) {
  TempDir dir;
  std::string bad = kScenario;
  bad.replace(bad.find("count: 10"), 9, "count: -3");
  write_text(dir / "bad.yaml", bad);
  auto r = run_vsing("validate '" + (dir / "bad.yaml").string() + "' -o '" + (dir / "o").string() + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("validate.count"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o" / "runs.csv"));
  write_text(dir / "s.yaml", kScenario);
  r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + (dir / "o3").string() + "' --merge");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("blocks missing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o3" / "runs.csv"));
}

TEST(ValidateCli, RunStageWritesTheReport) {
  TempDir dir;
  write_text(dir / "s.yaml", kScenario);
  const auto out = dir / "run";
  const auto r = run_vsing("run '" + (dir / "s.yaml").string() + "' -o '" + out.string() + "' --only validate");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("validate/runs.csv"), std::string::npos);
  EXPECT_NE(report.find("validate/trajectories.ply"), std::string::npos);
  // report.md is curated (issue: raw key/value listings stay in summary.json): a controller row of the table.
  EXPECT_NE(report.find("| classical | "), std::string::npos) << report;
  const auto m = nlohmann::json::parse(slurp(out / "manifest.json"));
  bool listed = false;
  for (const auto& o : m["outputs"]) listed = listed || o["path"] == "report.md";
  EXPECT_TRUE(listed);
}

TEST(ValidateCli, FrontierBisectionAndSearchEndToEnd) {
  // The small campaign with a two-metric grid bisected over w_F and a 5-evaluation search in the paper's ordering;
  // then shards 0/2 and 1/2 (each one combination) and a merge: the same frontier and search bytes.
  std::string y = kScenario;
  y = y.substr(0, y.find("  controllers:")) +
      "  frontier: {axis: active_vision.weight, search: bisect, range: [1.0e-4, 1.0e-1], resolution_decades: 0.5, "
      "min_avoidance: 0.9, min_success: 0.5}\n"
      "  controllers:\n    - {name: eq7, controller: {visual: {weight: 1.0, gain: 1.0}}}\n"
      "    - name: av\n      grid: {active_vision.metric: [lambda_min, trace]}\n      controller:\n"
      "        visual: {weight: 1.0, gain: 1.0}\n"
      "        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}\n"
      "        position: {weight: 1.0, gain: 1.0, goal: desired}\n        regularization: 1.0e-4\n"
      "    - name: paper_order\n      controller:\n        visual: {weight: 1.0, gain: 1.0}\n"
      "        active_vision: {weight: 0.01, gain: 0.1, metric: trace, derivative: depth_held, normalization: proportional}\n"
      "        position: {weight: 0.001, gain: 1.0, goal: desired}\n        regularization: 1.0e-4\n"
      "      search:\n        space: {active_vision.weight: {log: [1.0e-4, 1]}, position.weight: {log: [1.0e-4, 1]}}\n"
      "        constraints: [\"visual.weight > active_vision.weight\", \"active_vision.weight > position.weight\", "
      "\"position.weight > regularization\"]\n        subject_to: {success: 0.5}\n        budget: 5\n";
  TempDir dir;
  write_text(dir / "s.yaml", y);
  const auto out = dir / "out";
  auto r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + out.string() + "' --no-figures --no-pose-check --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frontier bisection of active_vision.weight"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("search paper_order: 5 evaluations"), std::string::npos) << r.out;
  const auto m = nlohmann::json::parse(slurp(out / "manifest.json"));
  std::set<std::string> listed;
  for (const auto& o : m["outputs"]) listed.insert(o["path"].get<std::string>());
  for (const char* f : {"frontier.csv", "frontier.json", "frontier.md", "search.csv", "search.json", "search.md"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
    EXPECT_TRUE(listed.count(f)) << f << " not in the manifest";
  }
  const auto fr = vsing::CsvTable::read(out / "frontier.csv");
  ASSERT_EQ(fr.rows(), 2u);  // lambda_min, trace
  EXPECT_EQ(fr.cell(0, 1), "lambda_min");
  const auto se = vsing::CsvTable::read(out / "search.csv");
  EXPECT_EQ(se.rows(), 5u);
  const auto fj = nlohmann::json::parse(slurp(out / "frontier.json"));
  EXPECT_EQ(fj["search"], "bisect");
  EXPECT_GE(fj["rows"][0]["probes"].size(), 4u);  // the scan of 3 decades: 4 values
  // Rerun: every probe from the cache, the same bytes.
  const std::string front = slurp(out / "frontier.csv"), search = slurp(out / "search.csv");
  std::size_t probes = 0;
  for (const auto& e : std::filesystem::directory_iterator(out / "probes")) probes += e.is_directory();
  r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + out.string() + "' --no-figures --no-pose-check --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(out / "frontier.csv"), front);
  EXPECT_EQ(slurp(out / "search.csv"), search);
  std::size_t again = 0;
  for (const auto& e : std::filesystem::directory_iterator(out / "probes")) again += e.is_directory();
  EXPECT_EQ(again, probes);
  const auto sh = dir / "sharded";
  for (const char* s : {"0/2", "1/2"}) {
    r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + sh.string() + "' --shard " + s + " --threads 1");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("1 frontier bisections"), std::string::npos) << r.out;
  }
  r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + sh.string() + "' --merge --no-figures --no-pose-check");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(sh / "frontier.csv"), front);
  EXPECT_EQ(slurp(sh / "search.csv"), search);
}

// Issue 30: a four-point campaign end to end (the bundled data/scenarios/four_points.yaml, IJCV 2021 scene 1):
// starts around its two admissible singular centres, every run measured against them, one and two threads
// giving the same bytes, the figures drawn.
TEST(ValidateCli, FourPointCampaignRunsEndToEnd) {
  TempDir dir;
  const std::string scen = std::string(VSING_TEST_DATA_DIR) + "/scenarios/four_points.yaml";
  const auto a = dir / "a", b = dir / "b";
  auto r = run_vsing("validate '" + scen + "' -o '" + a.string() + "' --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_vsing("validate '" + scen + "' -o '" + b.string() + "' --threads 2 --no-figures");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(a / "runs.csv"), slurp(b / "runs.csv"));
  EXPECT_TRUE(std::filesystem::exists(a / "outcomes_by_start.png"));
  const auto camp = nlohmann::json::parse(slurp(a / "campaign.json"));
  EXPECT_EQ(camp["singular_kind"], "points");
  EXPECT_EQ(camp["singular_centres"].size(), 2u);
  EXPECT_FALSE(camp.contains("cylinder"));
  const auto runs = vsing::CsvTable::read(a / "runs.csv");
  ASSERT_EQ(runs.rows(), 32u);  // 16 starts x 2 controllers
  const int d0 = runs.require("start_distance"), dmin = runs.require("min_abs_distance"), cr = runs.require("crossings");
  int avoided = 0;
  for (std::size_t i = 0; i < runs.rows(); ++i) {
    // The path begins at the start: its closest approach is at most the start's distance (to the nearest
    // centre, <= the drawn 0.05 .. 0.3 from its own), and avoidance (0 entries) is "never within ε = 0.01".
    EXPECT_LE(runs.number(i, dmin), runs.number(i, d0) + 1e-12) << i;
    EXPECT_LE(runs.number(i, d0), 0.3 + 1e-12) << i;
    EXPECT_EQ(runs.number(i, cr) == 0, runs.number(i, dmin) > 0.01) << i;
    avoided += runs.number(i, cr) == 0;
  }
  EXPECT_GT(avoided, 0);
  const auto summary = nlohmann::json::parse(slurp(a / "validate_summary.json"));
  EXPECT_TRUE(summary.is_object());
}

// Issue 30: the bundled IJCV 2021 protocol scenarios (scenes 1 and 2; docs/results.md). Their singular centre
// is the published one (config.yaml of oKermorgant/singularity_4points, 10 digits); all six starts avoid it;
// and the claim docs/results.md makes: from m2, 0.028 m from S, the λ_min task's peak |v| is below the
// classical law's (5.58 / 3.80 against 0.32 / 0.30 measured), the classical law's peak there being the runs'
// largest (the velocity grows as 1/σ_min near S).
TEST(ValidateCli, IjcvProtocolScenariosRunAroundThePublishedCentre) {
  TempDir dir;
  const double S[2][3] = {{1.009595331, -0.08231952894, 2.504038525}, {1.019461993, -0.3419832309, 2.546854000}};
  for (int k = 1; k <= 2; ++k) {
    const std::string scen = std::string(VSING_TEST_DATA_DIR) + "/scenarios/ijcv2021_scene" + std::to_string(k) + ".yaml";
    const auto out = dir / ("s" + std::to_string(k));
    const auto r = run_vsing("validate '" + scen + "' -o '" + out.string() + "' --no-figures --no-pose-check");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto camp = nlohmann::json::parse(slurp(out / "campaign.json"));
    double best = 1e9;
    for (const auto& c : camp["singular_centres"]) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) d2 += std::pow(c[a].get<double>() - S[k - 1][a], 2);
      best = std::min(best, std::sqrt(d2));
    }
    EXPECT_LT(best, 1e-8) << k;  // the published centre, to its 10 digits
    const auto runs = vsing::CsvTable::read(out / "runs.csv");
    ASSERT_EQ(runs.rows(), 12u);
    const int ctl = runs.require("controller_id"), run = runs.require("run"), pv = runs.require("peak_v"),
              cr = runs.require("crossings"), d0 = runs.require("start_distance");
    double classical_m2 = 0, task_m2 = 0, classical_max = 0;
    for (std::size_t i = 0; i < runs.rows(); ++i) {
      EXPECT_EQ(runs.number(i, cr), 0) << k << " " << i;  // every path avoids the centres (never within 0.01 m)
      const bool m2 = runs.number(i, run) == 1;
      if (m2) EXPECT_NEAR(runs.number(i, d0), 0.02 * std::sqrt(2.0), 1e-9);
      if (runs.number(i, ctl) == 0) {
        classical_max = std::max(classical_max, runs.number(i, pv));
        if (m2) classical_m2 = runs.number(i, pv);
      } else if (m2) {
        task_m2 = runs.number(i, pv);
      }
    }
    EXPECT_EQ(classical_m2, classical_max) << k;
    EXPECT_LT(task_m2, 0.2 * classical_m2) << k;
  }
}
