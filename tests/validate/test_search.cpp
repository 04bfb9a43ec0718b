// Tests of vsing/validate/search: on a synthetic rate with a known optimum inside the paper's ordering the
// search gets there, no evaluated point ever violates a constraint, the budget is kept, the trace is the same
// bytes for a seed (and with 1 and 2 threads on a real campaign), and bad search keys name file, line, field.
#include "vsing/validate/search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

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
    "  desired: {centre: [-0.28, -0.04, 0.5]}\n  dt: 0.02\n  duration: 2.0\n  convergence_threshold: 1.0e-3\n"
    "  block_size: 4\n  cloud_stride: 0\n  bootstrap: 50\n  pose_check: {enabled: false}\n  controllers:\n"
    "    - name: ref\n      controller: {visual: {weight: 1.0, gain: 1.0}, regularization: 1.0e-4}\n"
    "    - name: s\n      controller:\n        visual: {weight: 1.0, gain: 1.0}\n"
    "        active_vision: {weight: 0.01, gain: 0.1, metric: trace, derivative: depth_held, normalization: proportional}\n"
    "        position: {weight: 1.0, gain: 1.0, goal: desired}\n        regularization: 1.0e-4\n      search:\n";
// The issue's search: the paper's ordering w_vs > w_F > w_pos > w.
const char* kSearch =
    "        space:\n          active_vision.weight: {log: [1.0e-6, 1]}\n          position.weight: {log: [1.0e-6, 1]}\n"
    "          active_vision.gain: {log: [1.0e-2, 10]}\n"
    "        constraints: [\"visual.weight > active_vision.weight\", \"active_vision.weight > position.weight\", "
    "\"position.weight > regularization\"]\n"
    "        objective: avoidance\n        subject_to: {success: 0.95}\n        budget: BUDGET\n        seed: 1\n";

std::string scenario(int budget, const std::string& search = kSearch) {
  std::string s = search;
  const auto at = s.find("BUDGET");
  if (at != std::string::npos) s.replace(at, 6, std::to_string(budget));
  return std::string(kHead) + s;
}
Campaign parse(const std::string& y) { return parse_campaign(parse_scenario(y, "s.yaml")); }
std::string error_of(const std::string& search) {
  try {
    parse(std::string(kHead) + search);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
::testing::AssertionResult has(const std::string& msg, const std::string& part) {
  return ::testing::AssertionResult(msg.find(part) != std::string::npos) << msg << "\n  lacks: " << part;
}
ProbeRates synthetic(const std::vector<double>& v) {
  // Avoidance peaks (1) at w_F = 1e-2, w_pos = 1e-3, gain 0.1, inside the ordering 1 > w_F > w_pos > 1e-4.
  const double d2 = std::pow(std::log10(v[0]) + 2, 2) + std::pow(std::log10(v[1]) + 3, 2) + std::pow(std::log10(v[2]) + 1, 2);
  const double a = std::max(0.0, 1.0 - 0.05 * d2);
  ProbeRates r;
  r.runs = 100;
  r.avoidance = {a, a, a};
  r.success = {1.0, 1.0, 1.0};
  return r;
}
}  // namespace

TEST(ValidateSearch, ParsesTheIssuesSearchAndItsConstraints) {
  const Campaign c = parse(scenario(200));
  ASSERT_EQ(c.searches.size(), 1u);
  ASSERT_EQ(c.controllers.size(), 1u);  // a search entry is not a campaign controller
  const SearchSpec& s = c.searches[0];
  ASSERT_EQ(s.space.size(), 3u);
  EXPECT_EQ(s.space[0].path, "active_vision.weight");
  ASSERT_EQ(s.constraints.size(), 3u);
  EXPECT_EQ(s.constraints[0].lhs, "visual.weight");
  EXPECT_EQ(s.constraints[0].lhs_value, 1.0);  // not in the space: the controller's value
  EXPECT_EQ(s.constraints[2].rhs, "regularization");
  EXPECT_EQ(s.constraints[2].rhs_value, 1e-4);
  EXPECT_EQ(s.budget, 200);
  EXPECT_DOUBLE_EQ(s.min_success, 0.95);
  // By hand: (w_F, w_pos, gain) = (1e-2, 1e-3, 1) holds; w_pos = w_F or w_pos = w = 1e-4 does not (strict).
  EXPECT_TRUE(search_feasible(s, {1e-2, 1e-3, 1.0}));
  EXPECT_FALSE(search_feasible(s, {1e-2, 1e-2, 1.0}));
  EXPECT_FALSE(search_feasible(s, {1e-2, 1e-4, 1.0}));
  EXPECT_FALSE(search_feasible(s, {1.0, 1e-3, 1.0}));
}

TEST(ValidateSearch, FindsAKnownOptimumAndNeverEvaluatesAViolatingPoint) {
  const Campaign c = parse(scenario(200));
  const SearchSpec& s = c.searches[0];
  const SearchResult r = run_search(s, synthetic);
  ASSERT_GT(r.trace.size(), 50u);
  EXPECT_LE(r.trace.size(), 200u);
  for (const auto& e : r.trace) {
    // The ordering, checked on the values themselves (not through search_feasible).
    EXPECT_LT(e.values[0], 1.0) << e.index;
    EXPECT_LT(e.values[1], e.values[0]) << e.index;
    EXPECT_GT(e.values[1], 1e-4) << e.index;
    EXPECT_GE(e.values[2], 1e-2);
    EXPECT_LE(e.values[2], 10.0);
  }
  EXPECT_GT(r.infeasible, 0);  // DIRECT's first centre (w_F = w_pos = 1e-3) is infeasible
  ASSERT_GE(r.best, 0);
  const auto& b = r.trace[static_cast<std::size_t>(r.best)];
  EXPECT_TRUE(r.best_meets);
  // The optimum by construction: log10 values (-2, -3, -1); within 0.3 decade each.
  EXPECT_NEAR(std::log10(b.values[0]), -2.0, 0.3);
  EXPECT_NEAR(std::log10(b.values[1]), -3.0, 0.3);
  EXPECT_NEAR(std::log10(b.values[2]), -1.0, 0.3);
  EXPECT_GT(b.rates.avoidance.value, 0.98);
  bool local = false;
  for (const auto& e : r.trace) local = local || e.phase == "local";
  EXPECT_TRUE(local);
}

TEST(ValidateSearch, SameSeedSameTraceAndStochasticGlobalsFollowTheSeed) {
  Campaign c = parse(scenario(60));
  SearchSpec s = c.searches[0];
  s.global = "GN_ISRES";
  const std::string a = search_csv({s}, {run_search(s, synthetic)});
  const std::string b = search_csv({s}, {run_search(s, synthetic)});
  EXPECT_EQ(a, b);
  s.seed = 2;
  const std::string d = search_csv({s}, {run_search(s, synthetic)});
  EXPECT_NE(a, d);  // ISRES draws its population from the seed
}

TEST(ValidateSearch, CampaignSearchIsTheSameBytesWithOneAndTwoThreads) {
  const Campaign c = parse(scenario(6));
  ProbeOptions o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  const auto r1 = run_search(c, c.searches[0], o1);
  const auto r2 = run_search(c, c.searches[0], o2);
  ASSERT_EQ(r1.trace.size(), 6u);
  EXPECT_EQ(search_csv(c.searches, {r1}), search_csv(c.searches, {r2}));
  EXPECT_EQ(search_json(c.searches, {r1}).dump(), search_json(c.searches, {r2}).dump());
  for (const auto& e : r1.trace) {
    EXPECT_EQ(e.rates.runs, 6);
    EXPECT_TRUE(search_feasible(c.searches[0], e.values));
  }
  const std::string csv = search_csv(c.searches, {r1});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "search,index,phase,active_vision.weight,position.weight,active_vision.gain,runs,success,success_lo,"
            "success_hi,avoidance,avoidance_lo,avoidance_hi,median_min_distance,worst_min_distance,"
            "median_peak_v_classical,max_peak_v_classical,clearance,surrogate,meets,best");
}

TEST(ValidateSearch, BadSearchKeysNameTheFileLineAndField) {
  // kHead has 27 lines: "search:" is line 27, the first key of the search on line 28.
  std::string m = error_of("        spaec: {}\n");
  EXPECT_TRUE(has(m, "s.yaml:28"));
  EXPECT_TRUE(has(m, "validate.controllers[1].search"));
  EXPECT_TRUE(has(m, "spaec"));
  m = error_of("        space:\n          active_vision.metric: {log: [1, 2]}\n");
  EXPECT_TRUE(has(m, "s.yaml:29"));
  EXPECT_TRUE(has(m, "search.space.active_vision.metric"));
  EXPECT_TRUE(has(m, "non-numeric"));
  m = error_of("        space:\n          active_vision.weight: {log: [0, 1]}\n");
  EXPECT_TRUE(has(m, "search.space.active_vision.weight.log"));
  EXPECT_TRUE(has(m, "lo > 0"));
  m = error_of("        space:\n          lambda_min.gain: {linear: [0, 1]}\n");
  EXPECT_TRUE(has(m, "no 'lambda_min' section"));
  m = error_of("        space:\n          active_vision.weight: {log: [1.0e-3, 1]}\n        constraints: [\"active_vision.weight >> 1\"]\n");
  EXPECT_TRUE(has(m, "s.yaml:30"));
  EXPECT_TRUE(has(m, "search.constraints[0]"));
  m = error_of("        space:\n          active_vision.weight: {log: [1.0e-3, 1]}\n        constraints: [\"active_vision.weight > fov.gain\"]\n");
  EXPECT_TRUE(has(m, "does not set it"));
  m = error_of("        space:\n          active_vision.weight: {log: [1.0e-3, 1]}\n        budget: 0\n");
  EXPECT_TRUE(has(m, "s.yaml:30"));
  EXPECT_TRUE(has(m, "search.budget"));
  m = error_of("        space:\n          active_vision.weight: {log: [1.0e-3, 1]}\n        global: GN_MLSL\n");
  EXPECT_TRUE(has(m, "search.global"));
  EXPECT_TRUE(has(m, "GN_DIRECT_L"));
  m = error_of("        space:\n          active_vision.weight: {log: [1.0e-3, 1]}\n        subject_to: {succes: 0.9}\n");
  EXPECT_TRUE(has(m, "search.subject_to"));
  m = error_of("        space:\n          active_vision.weight: {log: [1.0e-3, 1]}\n        objective: speed\n");
  EXPECT_TRUE(has(m, "search.objective"));
}
