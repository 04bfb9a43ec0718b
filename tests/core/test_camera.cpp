// Tests of vsing/core/camera: the image test and the normalized image bounds, by hand.
#include "vsing/core/camera.h"

#include <gtest/gtest.h>

using namespace vsing;

TEST(Camera, ContainsAndNormalizedBounds) {
  const Intrinsics k;  // fx = fy = 800, u0 = 320, v0 = 240, 640 × 480
  EXPECT_TRUE(k.contains(0, 0));
  EXPECT_TRUE(k.contains(0.4, 0.3));    // u = 640, v = 480: on the border
  EXPECT_FALSE(k.contains(0.401, 0));
  EXPECT_FALSE(k.contains(0, -0.301));
  const NormalizedBounds b = k.normalized_bounds(0);
  EXPECT_DOUBLE_EQ(b.x_lo, -0.4);
  EXPECT_DOUBLE_EQ(b.x_hi, 0.4);
  EXPECT_DOUBLE_EQ(b.y_lo, -0.3);
  EXPECT_DOUBLE_EQ(b.y_hi, 0.3);
  EXPECT_DOUBLE_EQ(k.normalized_bounds(40).x_hi, 0.35);  // (640 − 40 − 320) / 800
}
