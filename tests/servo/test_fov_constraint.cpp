// Tests of vsing/servo/fov_constraint: rows ±L_x, ±L_y against central differences of the image points,
// four rows per point, and the right-hand sides γ (bound − x) from the normalized image bounds.
#include "vsing/servo/fov_constraint.h"

#include <gtest/gtest.h>

#include "support/check_servo_rows.h"
#include "support/servo_scene.h"
#include "vsing/core/fisher.h"

using namespace vsing;
using namespace vsing::servo;

TEST(FovConstraint, RowsAreDerivativesOfTheImagePoints) {
  std::mt19937 rng(14);
  FovOptions o;
  o.enabled = true;
  o.margin_px = 10;
  for (int trial = 0; trial < 3; ++trial) {
    const ServoScene scene = test::random_servo_scene(rng);
    const Pose w_T_c = test::random_view(rng, scene.points);
    const FovConstraint c(o, Intrinsics{});
    EXPECT_EQ(c.dim(scene), 12);
    EXPECT_TRUE(test::check_constraint(c, scene, w_T_c)) << "trial " << trial;
  }
}

TEST(FovConstraint, RightHandSidesUseTheNormalizedBounds) {
  // Default intrinsics (fx = 800, u0 = 320, width 640), margin 20 px: x_hi = (640 − 20 − 320) / 800 = 0.375.
  const Intrinsics k;
  const NormalizedBounds b = k.normalized_bounds(20);
  EXPECT_DOUBLE_EQ(b.x_hi, 0.375);
  EXPECT_DOUBLE_EQ(b.x_lo, -0.375);
  EXPECT_DOUBLE_EQ(b.y_hi, (480.0 - 20 - 240) / 800);
  std::mt19937 rng(15);
  const ServoScene scene = test::random_servo_scene(rng);
  const Pose w_T_c = test::random_view(rng, scene.points);
  const Features f = observe(w_T_c, scene.points);
  const MatX6 L = interaction_matrix(f);
  FovOptions o;
  o.enabled = true;
  o.margin_px = 20;
  o.gain = 5;
  TaskStack st;
  FovConstraint(o, k).update({scene, w_T_c, f, L}, st);
  ASSERT_EQ(st.constraints(), 12);
  EXPECT_DOUBLE_EQ(st.b[0], 5 * (0.375 - f.xy[0]));
  EXPECT_DOUBLE_EQ(st.b[1], 5 * (f.xy[0] + 0.375));
}
