// Tests of vsing/servo/measurement: noise-free measurement is the projection of the points, the image noise
// has the configured spread, the depth bias scales Z exactly, and a seed gives the same draws.
#include "vsing/servo/measurement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vsing/core/pose.h"
#include "vsing/core/projection.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
Features truth() {
  const Points3 pts = {Vec3(0.10, 0.00, 0.0), Vec3(-0.05, 0.08, 0.0), Vec3(-0.07, -0.06, 0.0)};
  return observe(look_at(Vec3(0.25, 0.05, 0.5), Vec3::Zero()), pts);
}
}  // namespace

TEST(ServoMeasurement, NoiseFreeMeasurementIsTheProjection) {
  const Features f = truth();
  FeatureMeasurement m(SimNoise{});
  Features out;
  m.measure(f, out);
  // No noise configured: no draw at all, the bytes of observe() come back.
  EXPECT_EQ(out.xy, f.xy);
  EXPECT_EQ(out.Z, f.Z);
}

TEST(ServoMeasurement, DepthBiasScalesEveryDepthExactly) {
  const Features f = truth();
  SimNoise n;
  n.depth_bias = 0.1;  // Z_est = Z (1 + 0.1), the image untouched
  FeatureMeasurement m(n);
  Features out;
  m.measure(f, out);
  EXPECT_EQ(out.xy, f.xy);
  for (int i = 0; i < f.size(); ++i) EXPECT_NEAR(out.Z[i], 1.1 * f.Z[i], 1e-15 * f.Z[i]);
  n.depth_bias = -5.0;  // 1 + bias < 0 is floored at 1e-3: the depth stays positive
  FeatureMeasurement floor(n);
  floor.measure(f, out);
  for (int i = 0; i < f.size(); ++i) EXPECT_NEAR(out.Z[i], 1e-3 * f.Z[i], 1e-18);
}

TEST(ServoMeasurement, ImageNoiseHasTheConfiguredSpreadAndIsSeeded) {
  const Features f = truth();
  SimNoise n;
  n.image_sigma = 0.01;
  n.seed = 42;
  FeatureMeasurement m(n), same(n);
  Features out, out2;
  double sum = 0, sum2 = 0;
  const int draws = 2000;  // 2000 × 6 = 12000 samples
  for (int k = 0; k < draws; ++k) {
    m.measure(f, out);
    same.measure(f, out2);
    ASSERT_EQ(out.xy, out2.xy);  // same seed, same draws
    EXPECT_EQ(out.Z, f.Z);       // no depth noise configured
    const VecX d = out.xy - f.xy;
    sum += d.sum();
    sum2 += d.squaredNorm();
  }
  const double N = 6.0 * draws, mean = sum / N, sd = std::sqrt(sum2 / N - mean * mean);
  // Standard errors: mean σ/√N ≈ 9e-5, standard deviation σ/√(2N) ≈ 6.5e-5; bounds at about 5 of them.
  EXPECT_LT(std::abs(mean), 5e-4);
  EXPECT_NEAR(sd, 0.01, 3.5e-4);
}
