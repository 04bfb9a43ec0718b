// The JSON of the typed temporal summary (temporal_summary.json), from the hand-made four-step result of
// four_step_result.h (the typed fields themselves: test_report.cpp).
#include "vsing/temporal/report_json.h"

#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "four_step_result.h"

using namespace vsing;
using namespace vsing::temporal;
using namespace vsing::temporal::test;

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
