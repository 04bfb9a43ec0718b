// Tests of vsing/validate/grid: a one-cell grid is the plain campaign byte for byte, cells do not depend on
// the grid's order or the thread count, the frontier on a synthetic grid with a known answer, grid.csv, and
// bad grids rejected with their file, line and field.
#include "vsing/validate/grid.h"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "vsing/validate/aggregate.h"
#include "vsing/validate/engine.h"
#include "vsing/validate/outputs.h"
#include "vsing/validate/outputs_json.h"
#include "vsing/config/scenario.h"
#include "vsing/validate/campaign.h"

using namespace vsing;
using namespace vsing::validate;

namespace {
const char* kHead =
    "name: t\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
    "validate:\n  seed: 5\n  count: 6\n  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
    "  desired: {centre: [-0.28, -0.04, 0.5]}\n  dt: 0.02\n  duration: 1.0\n  convergence_threshold: 1.0e-3\n"
    "  block_size: 4\n  cloud_stride: 0\n  bootstrap: 50\n  pose_check: {enabled: false}\n  controllers:\n";
// The same controller written with the grid's values (w_F = 0.01, g_F = 0.1, lambda_min/full/log_rate).
const char* kPlain =
    "    - name: av\n      controller:\n        visual: {weight: 1.0, gain: 1.0}\n"
    "        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}\n"
    "        position: {weight: 1.0, gain: 1.0, goal: desired}\n        regularization: 1.0e-4\n";
const char* kBase =
    "    - name: av\n      controller:\n        visual: {weight: 1.0, gain: 1.0}\n"
    "        active_vision: {weight: 0.5, gain: 0.1, metric: trace}\n"
    "        position: {weight: 1.0, gain: 1.0, goal: desired}\n        regularization: 1.0e-4\n";

Campaign parse(const std::string& controllers) {
  return parse_campaign(parse_scenario(std::string(kHead) + controllers, "grid.yaml"));
}
EngineResult run(const Campaign& c, int threads) {
  EngineOptions o;
  o.threads = threads;
  o.progress = false;
  return run_campaign(c, o);
}
std::string error_of(const std::string& controllers) {
  try {
    parse(controllers);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(ValidateGrid, OneCellGridIsThePlainCampaignByteForByte) {
  const Campaign plain = parse(kPlain);
  const Campaign grid = parse(std::string(kBase) +
                              "      grid:\n        active_vision.weight: [0.01]\n        active_vision.metric: lambda_min\n"
                              "        active_vision.derivative: [full]\n        active_vision.normalization: [log_rate]\n");
  ASSERT_EQ(grid.grids.size(), 1u);
  ASSERT_EQ(grid.controllers.size(), 1u);
  EXPECT_EQ(grid.controllers[0].name, "av");  // no axis varies: the base name
  EXPECT_EQ(campaign_fingerprint(grid), campaign_fingerprint(plain));
  const EngineResult a = run(plain, 1), b = run(grid, 2);
  EXPECT_EQ(records_csv(grid, b.records), records_csv(plain, a.records));
  const auto sa = aggregate(plain, a.records), sb = aggregate(grid, b.records);
  EXPECT_EQ(aggregate_json(grid, sb).dump(), aggregate_json(plain, sa).dump());
  EXPECT_EQ(aggregate_markdown(sb), aggregate_markdown(sa));
  // grid.csv: the header names every axis; the row holds the exact values and the same rates.
  const std::string csv = grid_csv(grid.grids, sb);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "grid,cell,active_vision.metric,active_vision.derivative,active_vision.normalization,active_vision.weight,"
            "runs,success,success_lo,success_hi,avoidance,avoidance_lo,avoidance_hi,other_solution,other_solution_lo,"
            "other_solution_hi,not_converged,not_converged_lo,not_converged_hi,median_peak_v_classical,"
            "p95_peak_v_classical,median_convergence_time");
  const std::string row = csv.substr(csv.find('\n') + 1);
  ASSERT_EQ(row.rfind("av,av,lambda_min,full,log_rate,", 0), 0u) << row;
  EXPECT_EQ(std::stod(row.substr(31)), 0.01);  // written with 17 digits: reads back exactly
}

TEST(ValidateGrid, CellsDoNotDependOnGridOrderOrThreads) {
  const Campaign g1 = parse(std::string(kBase) +
                            "      grid:\n        active_vision.weight: [0.001, 0.1]\n"
                            "        active_vision.metric: [trace, lambda_min]\n");
  const Campaign g2 = parse(std::string(kBase) +
                            "      grid:\n        active_vision.metric: [lambda_min, trace]\n"
                            "        active_vision.weight: [0.1, 0.001]\n");
  ASSERT_EQ(g1.controllers.size(), 4u);
  ASSERT_EQ(g2.controllers.size(), 4u);
  // Canonical names: categorical values first, then path=value; the grid's own order is kept in rows.
  EXPECT_EQ(g1.controllers[0].name, "av:trace/active_vision.weight=0.001");
  EXPECT_EQ(g2.controllers[0].name, "av:lambda_min/active_vision.weight=0.1");
  const EngineResult r1 = run(g1, 1), r2 = run(g2, 2);
  const auto s1 = aggregate(g1, r1.records, 1), s2 = aggregate(g2, r2.records, 2);
  std::map<std::string, std::string> by_name;
  for (std::size_t k = 0; k < g1.controllers.size(); ++k) {
    std::string rows;
    for (const auto& r : r1.records)
      if (r.controller == static_cast<int>(k)) {
        RunRecord x = r;
        x.controller = 0;  // the index is the position in the grid; compare the run itself
        rows += records_csv(g1, {x}).substr(records_csv(g1, {}).size());
      }
    by_name[g1.controllers[k].name] = rows + aggregate_markdown({s1[k]});
  }
  for (std::size_t k = 0; k < g2.controllers.size(); ++k) {
    std::string rows;
    for (const auto& r : r2.records)
      if (r.controller == static_cast<int>(k)) {
        RunRecord x = r;
        x.controller = 0;
        rows += records_csv(g1, {x}).substr(records_csv(g1, {}).size());
      }
    ASSERT_TRUE(by_name.count(g2.controllers[k].name)) << g2.controllers[k].name;
    EXPECT_EQ(rows + aggregate_markdown({s2[k]}), by_name[g2.controllers[k].name]) << g2.controllers[k].name;
  }
}

TEST(ValidateGrid, FrontierOnASyntheticGridWithAKnownAnswer) {
  // Two combinations x w_F in {1e-4, 1e-3, 1e-2, 1e-1} x two gains. Combination "a" first reaches both
  // rates at w_F = 1e-2 with gain 2 (gain 1 only at 1e-1); "b" never keeps success >= 95 %: none in the
  // grid, its best cell is the one with the highest min(avoidance, success) = 0.9 at w_F = 1e-3, gain 1.
  ControllerGrid g;
  g.name = "av";
  g.axes = {{"active_vision.metric", AxisKind::Categorical, {}, {"a", "b"}},
            {"active_vision.weight", AxisKind::Numeric, {1e-4, 1e-3, 1e-2, 1e-1}, {"1e-4", "1e-3", "1e-2", "1e-1"}},
            {"active_vision.gain", AxisKind::Numeric, {1, 2}, {"1", "2"}}};
  g.first = 0;
  g.cells = 16;
  std::vector<ControllerStats> st(16);
  for (long k = 0; k < 16; ++k) {
    const auto idx = g.cell_index(k);
    auto& s = st[static_cast<std::size_t>(k)];
    s.name = "cell" + std::to_string(k);
    const bool a = idx[0] == 0;
    const int w = idx[1], gain = idx[2];
    s.avoidance.value = a ? (w >= 2 + (gain == 0 ? 1 : 0) ? 0.97 : 0.5) : 0.99;
    s.success.value = a ? 0.96 : (w == 1 && gain == 0 ? 0.9 : 0.2);
  }
  const FrontierSpec spec;
  const auto rows = frontier({g}, st, spec);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].combination, "a");
  EXPECT_TRUE(rows[0].found);
  EXPECT_DOUBLE_EQ(rows[0].value, 1e-2);
  EXPECT_EQ(rows[0].cell, "cell5");  // a, w index 2, gain index 1 -> k = 0*8 + 2*2 + 1
  ASSERT_EQ(rows[0].other.size(), 1u);
  EXPECT_EQ(rows[0].other[0].second, "2");
  EXPECT_EQ(rows[1].combination, "b");
  EXPECT_FALSE(rows[1].found);
  EXPECT_DOUBLE_EQ(rows[1].value, 1e-3);
  EXPECT_EQ(rows[1].cell, "cell10");  // b, w index 1, gain index 0 -> 8 + 2
  const std::string csv = frontier_csv(rows, spec);
  EXPECT_NE(csv.find("av,a,found,0.01"), std::string::npos) << csv;
  EXPECT_NE(csv.find("av,b,none in the grid,,cell10"), std::string::npos) << csv;
  EXPECT_NE(frontier_markdown(rows, spec).find("none in the grid"), std::string::npos);
}

TEST(ValidateGrid, LogAxesAndVariantsExpand) {
  const Campaign c = parse(std::string(kBase) + "      variants: true\n      grid:\n"
                                                "        active_vision.weight: {log: [1.0e-4, 1.0e-2], n: 3}\n");
  ASSERT_EQ(c.controllers.size(), 60u);  // 5 metrics x 2 derivatives x 2 normalizations x 3 weights
  ASSERT_EQ(c.grids[0].axes.size(), 4u);
  const auto& w = c.grids[0].axes[3].numbers;
  EXPECT_DOUBLE_EQ(w[0], 1e-4);
  EXPECT_NEAR(w[1], 1e-3, 1e-18);  // 1e-4 * 100^(1/2)
  EXPECT_EQ(w[2], 1e-2);           // the endpoint exactly
  EXPECT_EQ(c.controllers[0].name, "av:trace/depth_held/proportional/active_vision.weight=0.0001");
  EXPECT_DOUBLE_EQ(c.controllers[1].config.active_vision.weight, 1e-3);
  EXPECT_EQ(c.controllers[59].config.active_vision.spec.metric.kind, MetricKind::SoftMin);
  // Old spellings are accepted and written canonically.
  const Campaign o = parse(std::string(kBase) + "      grid:\n        active_vision.derivative: [paper, full]\n");
  EXPECT_EQ(o.controllers[0].name, "av:depth_held");
}

TEST(ValidateGrid, BadGridsNameTheFileLineAndField) {
  auto has = [](const std::string& msg, const std::string& part) {
    return ::testing::AssertionResult(msg.find(part) != std::string::npos) << msg << "\n  lacks: " << part;
  };
  const std::string g = std::string(kBase) + "      grid:\n";
  // Line numbers: kHead has 18 lines, kBase 6, "grid:" 1: the first axis is on line 26.
  std::string m = error_of(g + "        active_vision.wieght: [0.1]\n");
  EXPECT_TRUE(has(m, "grid.yaml:26"));
  EXPECT_TRUE(has(m, "validate.controllers[0].grid.active_vision.wieght"));
  EXPECT_TRUE(has(m, "unknown grid key"));
  m = error_of(g + "        active_vision.metric: [trace, fisher]\n");
  EXPECT_TRUE(has(m, "grid.yaml:26"));
  EXPECT_TRUE(has(m, "unknown value 'fisher'"));
  EXPECT_TRUE(has(m, "lambda_min"));
  m = error_of(g + "        active_vision.gain: []\n");
  EXPECT_TRUE(has(m, "grid.active_vision.gain"));
  EXPECT_TRUE(has(m, "empty axis"));
  m = error_of(g + "        active_vision.weight: {log: [0, 0.1], n: 4}\n");
  EXPECT_TRUE(has(m, "grid.yaml:26"));
  EXPECT_TRUE(has(m, "grid.active_vision.weight.log"));
  EXPECT_TRUE(has(m, "bounds > 0"));
  m = error_of(g + "        active_vision.weight: [0.1, -1]\n");
  EXPECT_TRUE(has(m, "cell av:active_vision.weight=-1"));
  EXPECT_TRUE(has(m, ">= 0"));
  m = error_of(g + "        lambda_min.epsilon: [0.1]\n");
  EXPECT_TRUE(has(m, "no 'lambda_min' section"));
  m = error_of(std::string(kBase) + "      variants: true\n      grid:\n        active_vision.metric: [trace]\n");
  EXPECT_TRUE(has(m, "varied twice"));
}
