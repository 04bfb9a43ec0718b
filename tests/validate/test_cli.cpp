// End-to-end tests of `vsing validate` and the validate stage of `vsing run`: outputs and manifest, shards +
// merge equal to one run, resume, bad input with its field and no output.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "small_campaign.h"
#include "vsing/export/point_cloud.h"
#include "vsing/io/csv.h"

using namespace vsing::test;

namespace {
const char* const kScenario = kSmallCampaignYaml;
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
