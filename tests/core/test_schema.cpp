// The declaration side of the options' schemas (vsing/core/schema.h) on core's own options struct, MetricSpec:
// its fields, defaults, bounds, choices and the canonical spelling of a choice. Expected values: MetricSpec's
// member initializers and parse_metric's names (core/metric_gradient.h), written out by hand.
#include "vsing/core/schema.h"

#include <gtest/gtest.h>

#include "vsing/core/metric_gradient.h"

namespace vsing::config {
namespace {

TEST(CoreSchema, MetricSpecDeclaresItsTwoKeys) {
  const auto f = fields_of<MetricSpec>();
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].path, "metric");
  EXPECT_EQ(f[0].kind, FieldKind::Choice);
  EXPECT_EQ(f[0].default_text, "trace");
  EXPECT_EQ(f[0].choices, (std::vector<std::string>{"trace", "det", "logdet", "lambda_min", "softmin"}));
  EXPECT_EQ(f[0].allowed, "trace, det, logdet, lambda_min, softmin");
  EXPECT_EQ(f[1].path, "softmin_tau");
  EXPECT_EQ(f[1].default_text, "0.05");
  EXPECT_EQ(f[1].allowed, "> 0");
  EXPECT_TRUE(f[1].bounds.contains(1e-9));
  EXPECT_FALSE(f[1].bounds.contains(0.0));
  EXPECT_EQ(keys_of<MetricSpec>(), (std::vector<std::string>{"metric", "softmin_tau"}));
}

TEST(CoreSchema, CanonicalChoiceOfTheMetric) {
  EXPECT_EQ(canonical_choice<MetricSpec>("metric", "lambda_min"), std::optional<std::string>("lambda_min"));
  EXPECT_FALSE(canonical_choice<MetricSpec>("metric", "entropy"));
  EXPECT_FALSE(canonical_choice<MetricSpec>("softmin_tau", "trace"));  // not a choice field
}

TEST(CoreSchema, BoundsTexts) {
  EXPECT_EQ(at_least(0).text(), ">= 0");
  EXPECT_EQ(greater_than(-1).text(), "> -1");
  EXPECT_EQ(in_range(0.001, 10).text(), "in [0.001, 10]");
  EXPECT_EQ(in_range(1, 2147483647).text(), "in [1, 2147483647]");
  EXPECT_EQ(bounds_message(greater_than(0), 0, false), "expected a number > 0, found 0");
  EXPECT_EQ(bounds_message(any_number(), HUGE_VAL, false), "expected a finite number, found inf");
}

}  // namespace
}  // namespace vsing::config
