// The typed temporal summary and its JSON (temporal_summary.json), from a hand-made four-step result whose
// extremes, crossings and Monte Carlo means a reader can check: step 1 is on the cylinder (single image
// infinite), steps 2–3 are near it.
#include "vsing/temporal/report_json.h"

#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

using namespace vsing;
using namespace vsing::temporal;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

TemporalResult four_steps(bool with_mc) {
  TemporalResult r;
  r.N = 4;
  r.t = {0, 1, 2, 3};
  r.cyl_distance = {0.5, 0.0, -0.05, -0.3};
  r.centre.assign(4, Vec3::Zero());
  r.observed.assign(4, 1);
  r.single = {{2, 1, 1.5}, {kInf, kInf, kInf}, {8, 1, 6}, {3, 1, 2}};
  r.batch = {{1, 1, 0.5}, {2, 1, 1}, {2, 1, 1.5}, {1, 1, 0.75}};
  r.filter = r.batch;
  r.window = r.batch;
  r.crossings = {1};
  r.factor_nonzeros = 123;
  if (with_mc) {
    r.mc = {{1.1, 0, 0}, {2.0, 0, 0}, {2.4, 0, 0}, {0.9, 0, 0}};
    r.mc_failed = 2;
  }
  r.seconds_factor = 0.5;
  return r;
}

TemporalOptions options() {
  TemporalOptions o;
  o.prior.kind = MotionPrior::ConstantVelocity;
  o.prior.q_trans = 1e-4, o.prior.q_rot = 2e-4;
  o.window = 3;
  o.monte_carlo = 50;
  o.seed = 7;
  return o;
}
}  // namespace

TEST(TemporalSummary, TypedFieldsFromTheResult) {
  const TemporalSummary s = temporal_summary(four_steps(true), options(), 1e-3, 0.1);
  EXPECT_EQ(s.steps, 4);
  EXPECT_EQ(s.prior, MotionPrior::ConstantVelocity);
  ASSERT_EQ(s.crossings.size(), 1u);
  EXPECT_EQ(s.crossings[0].step, 1);
  EXPECT_EQ(s.crossings[0].single_trace, kInf);
  EXPECT_DOUBLE_EQ(s.crossings[0].batch_trace, 2.0);
  // Single image: one infinite step; the largest finite trace is 8 at t = 2, the largest finite λ_max 6.
  EXPECT_EQ(s.single.infinite_steps, 1u);
  ASSERT_TRUE(s.single.max_trace.has_value());
  EXPECT_DOUBLE_EQ(*s.single.max_trace, 8.0);
  EXPECT_DOUBLE_EQ(*s.single.max_trace_t, 2.0);
  EXPECT_DOUBLE_EQ(s.single.max_lambda_max_finite, 6.0);
  // max over finite steps of single / batch: 2/1, 8/2, 3/1 → 4.
  EXPECT_DOUBLE_EQ(s.max_single_over_batch_trace_finite, 4.0);
  // Monte Carlo, exclusion 0.1: away = steps 0 and 3 (ratios 1.1, 0.9 → mean 1), near = 1 and 2 (1.0, 1.2 → 1.1).
  ASSERT_TRUE(s.monte_carlo.has_value());
  EXPECT_EQ(s.monte_carlo->steps_away, 2);
  EXPECT_EQ(s.monte_carlo->steps_near, 2);
  EXPECT_NEAR(*s.monte_carlo->mean_trace_ratio_away, 1.0, 1e-14);
  EXPECT_NEAR(*s.monte_carlo->mean_trace_ratio_near, 1.1, 1e-14);
  EXPECT_EQ(s.monte_carlo->failed, 2);
}

TEST(TemporalSummary, JsonKeysAndValues) {
  const TemporalSummary s = temporal_summary(four_steps(true), options(), 1e-3, 0.1);
  const nlohmann::json j = to_json(s);
  EXPECT_EQ(j["steps"], 4);
  EXPECT_EQ(j["prior"], to_string(MotionPrior::ConstantVelocity));
  EXPECT_DOUBLE_EQ(j["process_noise"]["translation"].get<double>(), 1e-4);
  EXPECT_DOUBLE_EQ(j["process_noise"]["rotation"].get<double>(), 2e-4);
  EXPECT_DOUBLE_EQ(j["sigma"].get<double>(), 1e-3);
  EXPECT_EQ(j["window_steps"], 3);
  EXPECT_EQ(j["factor_nonzeros"], 123);
  ASSERT_EQ(j["crossings"].size(), 1u);
  EXPECT_EQ(j["crossings"][0]["step"], 1);
  EXPECT_DOUBLE_EQ(j["crossings"][0]["t"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["single"]["max_trace"].get<double>(), 8.0);
  EXPECT_EQ(j["single"]["infinite_steps"], 1u);
  EXPECT_DOUBLE_EQ(j["batch"]["max_trace"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["batch"]["max_trace_t"].get<double>(), 1.0);  // ties keep the first
  EXPECT_DOUBLE_EQ(j["max_single_over_batch_trace_finite"].get<double>(), 4.0);
  EXPECT_EQ(j["monte_carlo"]["runs"], 50);
  EXPECT_EQ(j["monte_carlo"]["seed"], 7u);
  EXPECT_NEAR(j["monte_carlo"]["mean_trace_ratio_near"].get<double>(), 1.1, 1e-14);
  EXPECT_DOUBLE_EQ(j["seconds"]["factorize"].get<double>(), 0.5);
  EXPECT_EQ(j.size(), 14u);  // the keys above plus filter, window
}

TEST(TemporalSummary, AbsentOptionalsAreAbsentKeys) {
  TemporalResult r = four_steps(false);
  r.single.assign(4, {kInf, kInf, kInf});
  const nlohmann::json j = to_json(temporal_summary(r, options(), 1e-3, 0.1));
  EXPECT_FALSE(j.contains("monte_carlo"));
  EXPECT_EQ(j["single"]["infinite_steps"], 4u);
  EXPECT_FALSE(j["single"].contains("max_trace"));
  EXPECT_FALSE(j["single"].contains("max_trace_t"));
  EXPECT_DOUBLE_EQ(j["single"]["max_lambda_max_finite"].get<double>(), 0.0);
}
