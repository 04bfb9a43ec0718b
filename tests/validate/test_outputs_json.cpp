// The JSON files of a campaign written from hand-made typed results: aggregate.json's estimates, the
// pose check's bands (counts a reader can verify), frontier.json's rows and validate_summary.json's
// optional parts; and campaign.json of the bundled scenario's campaign against its typed fields.
#include "vsing/validate/outputs_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "vsing/config/scenario.h"
#include "vsing/validate/campaign.h"
#include "vsing/validate/outputs.h"
#include "support/test_paths.h"

using namespace vsing;
using namespace vsing::validate;

namespace {
ControllerStats stats_named(const std::string& name, double success) {
  ControllerStats s;
  s.name = name;
  s.runs = 20;
  s.success = {success, success - 0.1, success + 0.05};
  s.avoidance = {1.0, 0.9, 1.0};
  s.other_solution = 0.05;
  s.median_peak_v_classical = {3.5, 3, 4};
  s.p95_peak_v_classical = {7, 6, 8};
  s.median_time_to_converge = 2.5;
  return s;
}

// A point with a verdict (without the non-converged runs) and, with them, the verdict `all` and ratio 2·ratio.
PoseCheckPoint at(double d, CrbVerdict v, double ratio, CrbVerdict all = CrbVerdict::Consistent) {
  PoseCheckPoint p;
  p.distance = d;
  p.verdict = v;
  p.verdict_all = all;
  p.trace_ratio = ratio;
  p.trace_ratio_all = 2 * ratio;
  p.samples = 10;
  p.converged = v == CrbVerdict::Consistent ? 10 : 5;
  p.other_solution = v == CrbVerdict::Consistent ? 0 : 2;
  return p;
}
}  // namespace

TEST(ValidateJson, AggregateEstimates) {
  Campaign c;
  c.count = 20, c.seed = 5, c.bootstrap = 100;
  const nlohmann::json j = aggregate_json(c, {stats_named("a", 0.8)});
  EXPECT_EQ(j["count"], 20);
  EXPECT_EQ(j["bootstrap_resamples"], 100);
  ASSERT_EQ(j["controllers"].size(), 1u);
  const auto& a = j["controllers"][0];
  EXPECT_EQ(a["name"], "a");
  EXPECT_EQ(a["runs"], 20);
  EXPECT_DOUBLE_EQ(a["success_rate"]["value"].get<double>(), 0.8);
  EXPECT_EQ(a["success_rate"]["ci95"], nlohmann::json({0.8 - 0.1, 0.8 + 0.05}));
  EXPECT_DOUBLE_EQ(a["peak_v_classical"]["p95"]["value"].get<double>(), 7.0);
  EXPECT_DOUBLE_EQ(a["median_time_to_converge"].get<double>(), 2.5);
}

TEST(ValidateJson, PoseCheckBands) {
  // Bands |d| < 0.01: three points (consistent, below, undefined), [0.01, 0.05): none, >= 0.05: one (above).
  using V = CrbVerdict;
  const PoseCheckSummary s = pose_check_summary({at(0.001, V::Consistent, 1.0), at(-0.005, V::Below, 3.0, V::Above),
                                                 at(0.002, V::Undefined, 0.0, V::Undefined), at(0.2, V::Above, 0.9)});
  EXPECT_EQ(s.points, 4u);
  EXPECT_EQ(s.verdicts.consistent, 1);
  EXPECT_EQ(s.verdicts.above, 1);
  EXPECT_EQ(s.verdicts.below, 1);
  EXPECT_EQ(s.verdicts.undefined, 1);
  EXPECT_EQ(s.verdicts_all.consistent, 2);
  EXPECT_EQ(s.verdicts_all.above, 1);
  EXPECT_EQ(s.verdicts_all.below, 0);
  ASSERT_EQ(s.bands.size(), 3u);
  EXPECT_EQ(s.bands[0].points, 3u);
  EXPECT_EQ(s.bands[0].verdicts.below, 1);
  EXPECT_DOUBLE_EQ(*s.bands[0].median_trace_ratio, 2.0);       // median of {1, 3}: the undefined point is left out
  EXPECT_DOUBLE_EQ(*s.bands[0].median_trace_ratio_all, 4.0);   // median of {2, 6}
  EXPECT_DOUBLE_EQ(*s.bands[0].median_converged_fraction, 0.5);  // median of {1, 0.5, 0.5}
  EXPECT_DOUBLE_EQ(*s.bands[0].max_other_solution_fraction, 0.2);
  EXPECT_FALSE(s.bands[1].median_trace_ratio.has_value());
  const nlohmann::json j = to_json(s);
  EXPECT_EQ(j["points"], 4u);
  EXPECT_DOUBLE_EQ(j["level"].get<double>(), 0.95);
  EXPECT_EQ(j["verdicts"], nlohmann::json({{"consistent", 1}, {"above", 1}, {"below", 1}, {"undefined", 1}}));
  EXPECT_EQ(j["verdicts_all"], nlohmann::json({{"consistent", 2}, {"above", 1}, {"below", 0}, {"undefined", 1}}));
  EXPECT_EQ(j["sentence"],
            "MSE / tr F⁻¹ of the converged estimates is consistent with the bound at 1 of 4 trajectory points, above "
            "the bound (the estimator is not efficient here) at 1, below the bound at 1, undefined at 1 (95 % "
            "Satterthwaite χ² interval for the number of estimates; about 0 of 4 points fall outside it by chance "
            "alone); with the non-converged runs: consistent at 2, above at 1, below at 0, undefined at 1.");
  EXPECT_EQ(j["verdict_words"]["above"], "above the bound (the estimator is not efficient here)");
  EXPECT_TRUE(j["criterion"].is_string());
  EXPECT_EQ(j["bands"][0]["band"], "|d| < 0.01");
  EXPECT_DOUBLE_EQ(j["bands"][0]["max_trace_ratio"].get<double>(), 3.0);
  const nlohmann::json none = {{"consistent", 0}, {"above", 0}, {"below", 0}, {"undefined", 0}};
  EXPECT_EQ(j["bands"][1], nlohmann::json({{"band", "0.01 <= |d| < 0.05"}, {"points", 0}, {"verdicts", none}, {"verdicts_all", none}}));
  EXPECT_DOUBLE_EQ(j["bands"][2]["min_trace_ratio"].get<double>(), 0.9);
  EXPECT_EQ(j["bands"][2]["verdicts"]["above"], 1);
}

TEST(ValidateJson, FrontierRows) {
  FrontierSpec spec;
  FrontierRow found{"g", "trace", true, 0.5, "g[trace, w=0.5]", 0.97, 1.0, {{"gain", "2"}}};
  FrontierRow none{"g", "det", false, 4.0, "g[det, w=4]", 0.5, 0.7, {}};
  const nlohmann::json j = frontier_json({found, none}, spec);
  EXPECT_EQ(j["axis"], "active_vision.weight");
  EXPECT_DOUBLE_EQ(j["min_success"].get<double>(), 0.95);
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["rows"][0]["smallest"].get<double>(), 0.5);
  EXPECT_EQ(j["rows"][0]["status"], "found");
  EXPECT_EQ(j["rows"][0]["other_axes"]["gain"], "2");
  EXPECT_FALSE(j["rows"][1].contains("smallest"));
  EXPECT_DOUBLE_EQ(j["rows"][1]["best_cell_value"].get<double>(), 4.0);
  EXPECT_EQ(j["rows"][1]["status"], "none in the grid");
}

TEST(ValidateJson, SummaryOptionalParts) {
  CampaignSummary s;
  s.runs = 40, s.starts = 20, s.controllers = 2, s.steps = 1234, s.cloud_points = 99;
  s.per_controller = {stats_named("b", 0.6), stats_named("a", 0.9)};
  nlohmann::json j = to_json(s);
  EXPECT_EQ(j.size(), 6u);  // no grid, no pose check, no time
  EXPECT_EQ(j["steps"], 1234);
  EXPECT_DOUBLE_EQ(j["per_controller"]["a"]["success_rate"].get<double>(), 0.9);
  EXPECT_EQ(j["per_controller"]["b"]["avoidance_ci95"], nlohmann::json({0.9, 1.0}));
  EXPECT_DOUBLE_EQ(j["per_controller"]["b"]["p95_peak_v_classical"].get<double>(), 7.0);
  s.grid_cells = 6;
  s.pose_check = pose_check_summary({at(0.2, CrbVerdict::Consistent, 1.0)});
  s.seconds = 1.5;
  j = to_json(s);
  EXPECT_EQ(j["grid_cells"], 6);
  EXPECT_EQ(j["frontier"]["rows"], nlohmann::json::array());
  EXPECT_EQ(j["pose_check"]["verdicts"]["consistent"], 1);
  EXPECT_DOUBLE_EQ(j["seconds"].get<double>(), 1.5);
}

TEST(ValidateJson, CampaignOfTheBundledScenario) {
  const Campaign c = parse_campaign(load_scenario(std::string(VSING_TEST_DATA_DIR) + "/scenarios/default.yaml"));
  ASSERT_GT(c.count, 0);
  const nlohmann::json j = campaign_json(c);
  EXPECT_EQ(j["count"], c.count);
  EXPECT_EQ(j["runs"], c.runs());
  EXPECT_EQ(j["seed"], c.seed);
  EXPECT_DOUBLE_EQ(j["dt"].get<double>(), c.sim.dt);
  EXPECT_DOUBLE_EQ(j["cylinder"]["radius"].get<double>(), c.singular.cylinder.radius);
  EXPECT_EQ(j["points"].size(), c.sim.points.size());
  std::size_t plain = 0;
  for (const auto& nc : c.controllers) plain += nc.grid < 0;
  EXPECT_EQ(j["controllers"].size(), plain);
  EXPECT_EQ(j["frontier"]["axis"], c.frontier.axis);
}
