// Tests of vsing/validate/outputs: the files of a small two-controller campaign, their list for the manifest,
// their contents against the functions that make them, and the key numbers of the typed summary.
#include "vsing/validate/outputs.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <numeric>

#include "support/run_command.h"
#include "vsing/config/scenario.h"
#include "vsing/validate/campaign.h"
#include "vsing/validate/engine.h"
#include "vsing/validate/outputs_json.h"

using namespace vsing;
using namespace vsing::validate;

namespace {
const char* kSmall =
    "name: t\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
    "validate:\n  seed: 5\n  count: 4\n"
    "  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
    "  desired: {centre: [-0.28, -0.04, 0.5]}\n  duration: 0.5\n  convergence_threshold: 1.0e-3\n"
    "  cloud_stride: 10\n  pose_check: {enabled: false}\n"
    "  controllers:\n"
    "    - {name: classical, controller: {kind: classical}}\n"
    "    - {name: eq7, controller: {visual: {weight: 1.0, gain: 1.0}, regularization: 1.0e-4}}\n";
}  // namespace

TEST(ValidateOutputs, FilesOfASmallCampaignAndItsSummary) {
  const Campaign c = parse_campaign(parse_scenario(kSmall, "small.yaml"));
  EngineOptions eo;
  eo.threads = 1;
  eo.progress = false;
  const EngineResult r = run_campaign(c, eo);
  ASSERT_TRUE(r.complete);
  test::TempDir dir;
  const CampaignOutputs out = write_campaign_outputs(c, r, {}, dir.path, 1);

  // No grid, the pose check off: the six files of outputs.h, in this order, each on disk and nothing else there
  // (the atomic writes leave no temporary behind).
  const std::vector<std::string> expected = {"campaign.json", "runs.csv", "aggregate.json", "aggregate.md",
                                             "trajectories.pcd", "trajectories.ply"};
  ASSERT_EQ(out.files.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(out.files[i].path, expected[i]);
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / expected[i])) << expected[i];
    EXPECT_FALSE(out.files[i].description.empty());
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path), std::filesystem::directory_iterator()),
            static_cast<long>(expected.size()));

  // Contents: what the functions they are made of give for the same campaign and records.
  EXPECT_EQ(test::slurp(dir / "runs.csv"), records_csv(c, r.records));
  EXPECT_EQ(nlohmann::json::parse(test::slurp(dir / "campaign.json")), campaign_json(c));
  EXPECT_EQ(nlohmann::json::parse(test::slurp(dir / "aggregate.json")), aggregate_json(c, aggregate(c, r.records, 1)));
  EXPECT_EQ(test::slurp(dir / "aggregate.md").rfind("# Validation campaign: 4 starts x 2 controllers\n", 0), 0u);

  // Key numbers: 4 starts × 2 controllers = 8 runs; steps and cloud points are the engine's.
  const CampaignSummary& s = out.summary;
  EXPECT_EQ(s.runs, 8);
  EXPECT_EQ(s.starts, 4);
  EXPECT_EQ(s.controllers, 2u);
  const long steps = std::accumulate(r.records.begin(), r.records.end(), 0L,
                                     [](long a, const RunRecord& rec) { return a + rec.steps; });
  EXPECT_EQ(s.steps, steps);
  EXPECT_GT(s.steps, 0);
  EXPECT_EQ(s.cloud_points, r.cloud.size());
  ASSERT_EQ(s.per_controller.size(), 2u);
  EXPECT_EQ(s.per_controller[0].name, "classical");
  EXPECT_EQ(s.per_controller[1].name, "eq7");
  EXPECT_EQ(s.per_controller[0].runs + s.per_controller[1].runs, 8);
  EXPECT_FALSE(s.grid_cells.has_value());
  EXPECT_FALSE(s.pose_check.has_value());

  // The bytes do not depend on the aggregate's thread count (outputs.h).
  test::TempDir dir2;
  write_campaign_outputs(c, r, {}, dir2.path, 2);
  for (const auto& f : expected) EXPECT_EQ(test::slurp(dir2 / f), test::slurp(dir / f)) << f;
}

TEST(ValidateOutputs, PoseCheckFilesFollowWhenItIsOn) {
  // The same campaign with the pose check on (its default): pose_check.{csv,json} follow the six files, and
  // the summary carries the check's numbers (here of no sampled point: the caller ran none).
  std::string y = kSmall;
  y.replace(y.find("  pose_check: {enabled: false}\n"), 31, "");
  const Campaign c = parse_campaign(parse_scenario(y, "small.yaml"));
  ASSERT_TRUE(c.pose_check.enabled);
  EngineOptions eo;
  eo.threads = 1;
  eo.progress = false;
  const EngineResult r = run_campaign(c, eo);
  test::TempDir dir;
  const CampaignOutputs out = write_campaign_outputs(c, r, {}, dir.path, 1);
  ASSERT_EQ(out.files.size(), 8u);
  EXPECT_EQ(out.files[6].path, "pose_check.csv");
  EXPECT_EQ(out.files[7].path, "pose_check.json");
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "pose_check.csv"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "pose_check.json"));
  EXPECT_TRUE(out.summary.pose_check.has_value());
  EXPECT_EQ(test::slurp(dir / "pose_check.csv"), pose_check_csv(c, {}));
}
