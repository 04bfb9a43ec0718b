// Tests of vsing/validate/bisect_frontier: the bisection on synthetic rate functions with a known transition
// (found within the resolution, with the probe count of a hand count), the lower end and the empty range, a
// non-monotone rate detected and listed, a real campaign end to end (probes cached and reused, the same bytes
// with 1 and 2 threads), and bad frontier keys with their file, line and field.
#include "vsing/validate/bisect_frontier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "vsing/validate/outputs.h"
#include "vsing/validate/outputs_json.h"
#include "vsing/config/scenario.h"
#include "vsing/validate/campaign.h"

using namespace vsing;
using namespace vsing::validate;
using vsing::test::TempDir;

namespace {
ProbeRates rates(double success, double avoidance) {
  ProbeRates r;
  r.runs = 100;
  r.success = wilson_interval(std::lround(100 * success), 100);
  r.avoidance = wilson_interval(std::lround(100 * avoidance), 100);
  return r;
}
FrontierSpec spec() {
  FrontierSpec s;
  s.bisect = true;
  s.lo = 1e-9;
  s.hi = 1.0;
  s.resolution_decades = 0.1;
  return s;
}
}  // namespace

TEST(ValidateBisectFrontier, ScanIsOneProbePerDecadeWithExactEnds) {
  const auto v = scan_values(spec());
  ASSERT_EQ(v.size(), 10u);  // 9 decades: 10 values 1e-9, 1e-8, ..., 1
  EXPECT_EQ(v.front(), 1e-9);
  EXPECT_EQ(v.back(), 1.0);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(std::log10(v[i]), -9.0 + static_cast<double>(i), 1e-12);
}

TEST(ValidateBisectFrontier, MonotoneRateFindsTheKnownTransitionWithinResolution) {
  // Passes from t = 3.7e-5 on (avoidance 80 % -> 100 %). The scan brackets it in (1e-5, 1e-4] (one decade);
  // 4 halvings (1, 0.5, 0.25, 0.125, 0.0625 decade) reach <= 0.1 decade: 10 + 4 = 14 probes (hand count).
  const double t = 3.7e-5;
  int calls = 0;
  const auto r = bisect_axis([&](double x) { ++calls; return rates(1.0, x >= t ? 1.0 : 0.8); }, spec());
  ASSERT_EQ(r.status, BisectStatus::Bracketed);
  const double lo = r.probes[static_cast<std::size_t>(r.below)].value, hi = r.probes[static_cast<std::size_t>(r.above)].value;
  EXPECT_LT(lo, t);
  EXPECT_GE(hi, t);
  EXPECT_LE(std::log10(hi / lo), 0.1 + 1e-12);
  EXPECT_NEAR(std::log10(hi / lo), 0.0625, 1e-9);
  EXPECT_EQ(r.evaluations, 14);
  EXPECT_EQ(calls, 14);
  EXPECT_TRUE(r.monotone());
  EXPECT_EQ(r.upper_fail, -1);  // passes up to the range's end
  // By hand: the scan fails at 1e-9..1e-5 and passes at 1e-4..1; the midpoints 10^-4.5 (3.2e-5) fail,
  // 10^-4.25 and 10^-4.375 pass, 10^-4.4375 (3.65e-5) fails: 7 F then 7 P.
  EXPECT_EQ(r.pattern, std::string(7, 'F') + std::string(7, 'P'));
  EXPECT_NEAR(std::log10(lo), -4.4375, 1e-9);
}

TEST(ValidateBisectFrontier, LowerEndAndEmptyRange) {
  auto r = bisect_axis([](double) { return rates(1.0, 1.0); }, spec());
  EXPECT_EQ(r.status, BisectStatus::AtLowerEnd);
  EXPECT_EQ(r.probes[static_cast<std::size_t>(r.above)].value, 1e-9);
  EXPECT_EQ(r.evaluations, 10);  // the scan only
  // Never passes: the best probe is the one with the highest min(avoidance, success) (0.9 at x = 1e-3).
  r = bisect_axis([](double x) { return rates(1.0, std::abs(std::log10(x) + 3) < 0.5 ? 0.9 : 0.8); }, spec());
  EXPECT_EQ(r.status, BisectStatus::NoneInRange);
  EXPECT_NEAR(r.probes[static_cast<std::size_t>(r.above)].value, 1e-3, 1e-15);
  EXPECT_EQ(r.below, -1);
}

TEST(ValidateBisectFrontier, NonMonotoneRatesAreDetectedAndListed) {
  // Success falls above 1e-2 (P then F), and avoidance dips at 1e-7 (85 % after 90 % at 1e-8).
  auto f = [](double x) {
    const double av = x >= 1e-4 ? 1.0 : (std::abs(std::log10(x) + 7) < 0.01 ? 0.85 : 0.9);
    return rates(x > 1e-2 ? 0.5 : 1.0, av);
  };
  const auto r = bisect_axis(f, spec());
  ASSERT_EQ(r.status, BisectStatus::Bracketed);
  EXPECT_FALSE(r.pass_monotone);
  EXPECT_FALSE(r.avoidance_monotone);
  EXPECT_FALSE(r.monotone());
  EXPECT_EQ(r.pattern.back(), 'F');  // at 1e-1 and 1
  EXPECT_NEAR(r.probes[static_cast<std::size_t>(r.above)].value, 1e-4, 1e-4 * 1e-12);  // the scan point itself passes
  // The upper transition (success lost above 1e-2) is bisected too: last pass <= 1e-2 < first fail, <= 0.1 decade.
  ASSERT_GE(r.upper_fail, 0);
  const double up = r.probes[static_cast<std::size_t>(r.upper_pass)].value, uf = r.probes[static_cast<std::size_t>(r.upper_fail)].value;
  EXPECT_LE(up, 1e-2);
  EXPECT_GT(uf, 1e-2);
  EXPECT_LE(std::log10(uf / up), 0.1 + 1e-12);
  EXPECT_TRUE(r.probes[static_cast<std::size_t>(r.upper_pass)].pass);
  EXPECT_FALSE(r.probes[static_cast<std::size_t>(r.upper_fail)].pass);
  BisectRow row;
  row.grid = "g";
  row.combination = "trace/depth_held/proportional";
  row.result = r;
  const std::string md = bisect_markdown({row}, spec());
  EXPECT_NE(md.find("Not monotone"), std::string::npos) << md;
  EXPECT_NE(md.find("1e-07 (100%, 85%, F)"), std::string::npos) << md;  // every probe listed
  const std::string csv = bisect_csv({row}, spec());
  EXPECT_NE(csv.find(",bracketed,"), std::string::npos);
  EXPECT_NE(csv.find(",0," + r.pattern + ","), std::string::npos) << csv;  // monotone = 0, the pattern
}

namespace {
const char* kScenario =
    "name: t\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
    "validate:\n  seed: 5\n  count: 6\n  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
    "  desired: {centre: [-0.28, -0.04, 0.5]}\n  dt: 0.02\n  duration: 2.0\n  convergence_threshold: 1.0e-3\n"
    "  block_size: 4\n  cloud_stride: 0\n  bootstrap: 50\n  pose_check: {enabled: false}\n"
    "  frontier: {axis: active_vision.weight, search: bisect, range: [1.0e-4, 1.0], resolution_decades: 0.5, "
    "min_avoidance: 0.9, min_success: 0.5}\n"
    "  controllers:\n"
    "    - name: ref\n      controller: {visual: {weight: 1.0, gain: 1.0}, regularization: 1.0e-4}\n"
    "    - name: av\n      grid:\n        active_vision.metric: [lambda_min, trace]\n      controller:\n"
    "        visual: {weight: 1.0, gain: 1.0}\n"
    "        active_vision: {weight: 0.01, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}\n"
    "        position: {weight: 1.0, gain: 1.0, goal: desired}\n        regularization: 1.0e-4\n";
}  // namespace

TEST(ValidateBisectFrontier, CampaignProbesAreCachedAndTheBytesDoNotDependOnThreads) {
  const Campaign c = parse_campaign(parse_scenario(kScenario, "f.yaml"));
  ASSERT_TRUE(c.frontier.bisect);
  TempDir dir;
  ProbeOptions o;
  o.threads = 1;
  o.dir = dir.path;
  const auto a = bisect_frontiers(c, o);
  ASSERT_EQ(a.size(), 2u);  // lambda_min, trace
  EXPECT_EQ(a[0].combination, "lambda_min");
  EXPECT_EQ(a[1].combination, "trace");
  for (const auto& row : a) {
    EXPECT_GE(row.result.evaluations, 5);  // the scan: 4 decades, 5 values
    for (const auto& p : row.result.probes) {
      EXPECT_EQ(p.rates.runs, 6);
      EXPECT_EQ(p.pass, p.rates.avoidance.value >= 0.9 && p.rates.success.value >= 0.5);
    }
  }
  // The same probes run again from the cache (nothing computed), and in memory with 2 threads: the same bytes.
  o.threads = 2;
  o.compute = false;  // a merge: every probe must be cached
  const auto b = bisect_frontiers(c, o);
  for (const auto& row : b)
    for (const auto& p : row.result.probes) EXPECT_TRUE(p.rates.reused);
  ProbeOptions mem;
  mem.threads = 2;
  const auto m = bisect_frontiers(c, mem);
  EXPECT_EQ(bisect_csv(a, c.frontier), bisect_csv(b, c.frontier));
  EXPECT_EQ(bisect_csv(a, c.frontier), bisect_csv(m, c.frontier));
  EXPECT_EQ(bisect_json(a, c.frontier).dump(), bisect_json(m, c.frontier).dump());
  // A probe is the campaign cell with that weight: its rates are the engine's on the controller written out.
  const auto& p0 = a[0].result.probes[0];
  std::string one = kScenario;
  one = one.substr(0, one.find("  frontier:")) + "  controllers:\n    - name: x\n      controller:\n"
        "        visual: {weight: 1.0, gain: 1.0}\n"
        "        active_vision: {weight: 1.0e-4, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}\n"
        "        position: {weight: 1.0, gain: 1.0, goal: desired}\n        regularization: 1.0e-4\n";
  const Campaign single = parse_campaign(parse_scenario(one, "one.yaml"));
  EngineOptions eo;
  eo.progress = false;
  const auto rec = run_campaign(single, eo).records;
  long succ = 0, avoid = 0;
  for (const auto& r : rec) {
    succ += r.outcome == Outcome::Desired;
    avoid += r.crossings == 0;
  }
  EXPECT_EQ(p0.value, 1e-4);
  EXPECT_DOUBLE_EQ(p0.rates.success.value, static_cast<double>(succ) / 6.0);
  EXPECT_DOUBLE_EQ(p0.rates.avoidance.value, static_cast<double>(avoid) / 6.0);
  // Shards split the combinations: 0/2 has lambda_min, 1/2 has trace.
  const auto s0 = bisect_frontiers(c, mem, 0, 2), s1 = bisect_frontiers(c, mem, 1, 2);
  ASSERT_EQ(s0.size(), 1u);
  ASSERT_EQ(s1.size(), 1u);
  EXPECT_EQ(s0[0].combination, "lambda_min");
  EXPECT_EQ(s1[0].combination, "trace");
}

TEST(ValidateBisectFrontier, BadFrontierKeysNameTheFileLineAndField) {
  auto error_of = [](const std::string& frontier) {
    std::string y = kScenario;
    const auto at = y.find("  frontier:");
    y = y.substr(0, at) + frontier + y.substr(y.find("\n", at) + 1);
    try {
      parse_campaign(parse_scenario(y, "f.yaml"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  auto has = [](const std::string& msg, const std::string& part) {
    return ::testing::AssertionResult(msg.find(part) != std::string::npos) << msg << "\n  lacks: " << part;
  };
  // The frontier line is line 18 of the scenario.
  std::string m = error_of("  frontier: {search: bisect, range: [0, 1]}\n");
  EXPECT_TRUE(has(m, "f.yaml:18"));
  EXPECT_TRUE(has(m, "validate.frontier.range"));
  EXPECT_TRUE(has(m, "0 < lo < hi"));
  m = error_of("  frontier: {search: bisection}\n");
  EXPECT_TRUE(has(m, "validate.frontier.search"));
  EXPECT_TRUE(has(m, "grid or bisect"));
  m = error_of("  frontier: {resolution_decades: 0.1}\n");
  EXPECT_TRUE(has(m, "validate.frontier.resolution_decades"));
  EXPECT_TRUE(has(m, "only with search: bisect"));
  m = error_of("  frontier: {search: bisect, scan: 1}\n");
  EXPECT_TRUE(has(m, "validate.frontier.scan"));
  m = error_of("  frontier: {search: bisect, resolution: 0.1}\n");
  EXPECT_TRUE(has(m, "validate.frontier"));
  EXPECT_TRUE(has(m, "resolution"));
  m = error_of("  frontier: {search: bisect, axis: lambda_min.epsilon}\n");
  EXPECT_TRUE(has(m, "validate.frontier.axis"));
  EXPECT_TRUE(has(m, "no 'lambda_min' section"));
}
