// Tests of vsing/validate/aggregate: quantiles by hand, rates and bootstrap intervals against the normal
// approximation, determinism of the seeded bootstrap.
#include "vsing/validate/aggregate.h"
#include "vsing/validate/campaign.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vsing;
using namespace vsing::validate;

namespace {
Campaign one_controller(int bootstrap) {
  Campaign c;
  c.count = 400;
  c.seed = 11;
  c.bootstrap = bootstrap;
  NamedController nc;
  nc.name = "a";
  c.controllers.push_back(nc);
  return c;
}
}  // namespace

TEST(ValidateAggregate, QuantilesByHand) {
  // Type-7 quantiles of {1, 2, 3, 4, 10}: median 3, p95 at position 3.8 -> 4 + 0.8*6 = 8.8, p05 at 0.2 -> 1.2.
  const std::vector<double> v = {10, 2, 4, 1, 3};
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.95), 8.8);
  EXPECT_DOUBLE_EQ(quantile(v, 0.05), 1.2);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 10.0);
}

TEST(ValidateAggregate, WilsonIntervalsByHand) {
  // 95 of 100 (z = 1.959964): centre (0.95 + z²/200)/(1 + z²/100) = 0.933353, half-width
  // z·sqrt(0.95·0.05/100 + z²/40000)/(1 + z²/100) = 0.045103: [0.888250, 0.978456] (Wilson 1927, by hand with a
  // calculator; R's prop.test(95, 100, correct = FALSE) prints 0.8882 0.9785).
  const Estimate a = wilson_interval(95, 100);
  EXPECT_DOUBLE_EQ(a.value, 0.95);
  EXPECT_NEAR(a.lo, 0.888250, 2e-6);
  EXPECT_NEAR(a.hi, 0.978456, 2e-6);
  // 100 of 100: lo = 1/(1 + z²/100) = 0.962296, hi = 1; 0 of 100 mirrors it; n = 0 is all zero.
  const Estimate b = wilson_interval(100, 100);
  EXPECT_NEAR(b.lo, 1.0 / (1.0 + 1.959963984540054 * 1.959963984540054 / 100), 1e-12);
  EXPECT_DOUBLE_EQ(b.hi, 1.0);
  const Estimate c = wilson_interval(0, 100);
  EXPECT_DOUBLE_EQ(c.lo, 0.0);
  EXPECT_NEAR(c.hi, 1.0 - b.lo, 1e-12);
  const Estimate d = wilson_interval(0, 0);
  EXPECT_EQ(d.value, 0.0);
  EXPECT_EQ(d.hi, 0.0);
}

TEST(ValidateAggregate, RatesAndBootstrapIntervals) {
  const Campaign c = one_controller(2000);
  std::vector<RunRecord> recs;
  for (long i = 0; i < 400; ++i) {
    RunRecord r;
    r.run = i;
    r.outcome = i % 10 < 3 ? Outcome::Desired : (i % 10 < 8 ? Outcome::OtherSolution : Outcome::NotConverged);
    r.converged = r.outcome != Outcome::NotConverged;
    r.crossings = i % 4 == 0 ? 2 : 0;
    r.peak_v_classical = static_cast<double>(i + 1);  // 1..400: median 200.5, p95 = 1 + 0.95*399 = 380.05
    r.peak_v = 1.0;
    r.min_abs_distance = 0.001 * static_cast<double>(i);
    r.min_sigma_min = 0.5;
    recs.push_back(r);
  }
  const auto st = aggregate(c, recs);
  ASSERT_EQ(st.size(), 1u);
  const auto& s = st[0];
  EXPECT_EQ(s.runs, 400);
  EXPECT_DOUBLE_EQ(s.success.value, 0.3);
  EXPECT_DOUBLE_EQ(s.avoidance.value, 0.75);
  EXPECT_DOUBLE_EQ(s.other_solution, 0.5);
  EXPECT_DOUBLE_EQ(s.not_converged, 0.2);
  EXPECT_DOUBLE_EQ(s.median_peak_v_classical.value, 200.5);
  EXPECT_DOUBLE_EQ(s.p95_peak_v_classical.value, 380.05);
  EXPECT_DOUBLE_EQ(s.p95_min_distance.value, 0.001 * 0.05 * 399);
  // Normal approximation of a proportion: half-width 1.96 sqrt(p(1-p)/n) = 0.0449 for p = 0.3, n = 400;
  // the percentile bootstrap with 2000 resamples agrees to ~15 %.
  const double hw = 1.96 * std::sqrt(0.3 * 0.7 / 400);
  EXPECT_NEAR(s.success.hi - s.success.lo, 2 * hw, 0.15 * 2 * hw);
  EXPECT_LT(s.success.lo, 0.3);
  EXPECT_GT(s.success.hi, 0.3);
  // A constant sample has a zero-width interval.
  EXPECT_DOUBLE_EQ(s.median_peak_v.lo, 1.0);
  EXPECT_DOUBLE_EQ(s.median_peak_v.hi, 1.0);
  // Seeded: the same intervals again.
  const auto again = aggregate(c, recs);
  EXPECT_EQ(again[0].success.lo, s.success.lo);
  EXPECT_EQ(again[0].p95_peak_v_classical.hi, s.p95_peak_v_classical.hi);
  // The Markdown table has one row per controller with the rates in percent.
  const std::string md = aggregate_markdown(st);
  EXPECT_NE(md.find("| a | 400 | 30%"), std::string::npos) << md;
}

TEST(Aggregate, RateTextsOfTheTables) {
  // By hand: 0.125 -> "12.5%"; 1 -> "100%"; 3 significant digits; 2/3 -> 66.666... -> "66.7%".
  EXPECT_EQ(percent_text(0.125), "12.5%");
  EXPECT_EQ(percent_text(1.0), "100%");
  EXPECT_EQ(percent_text(2.0 / 3.0), "66.7%");
  EXPECT_EQ(rate_ci_text(Estimate{0.96, 0.902, 0.984}), "96% [90.2%, 98.4%]");
  EXPECT_EQ(number_text4(1.15478e-6), "1.155e-06");
  EXPECT_EQ(number_text4(0.0316228), "0.03162");
}
