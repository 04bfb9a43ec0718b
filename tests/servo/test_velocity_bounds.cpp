// Tests of vsing/servo/velocity_bounds: rows ±e_i against central differences of the twist, the rows
// counted by dim(), and the bounds as right-hand sides.
#include "vsing/servo/velocity_bounds.h"

#include <gtest/gtest.h>

#include "support/controller_with.h"
#include "support/check_servo_rows.h"
#include "support/servo_scene.h"
#include "vsing/core/fisher.h"

using namespace vsing;
using namespace vsing::servo;

TEST(VelocityBounds, RowsAreDerivativesAndDimCountsThem) {
  std::mt19937 rng(12);
  const ServoScene scene = test::random_servo_scene(rng);
  const Pose w_T_c = test::random_view(rng, scene.points);
  for (int mask = 1; mask < 4; ++mask) {
    VelocityBoundsOptions o;
    if (mask & 1) o.linear = 0.5;
    if (mask & 2) o.angular = 1.5;
    const VelocityBounds c(o);
    EXPECT_EQ(c.dim(scene), 6 * ((mask & 1) + (mask >> 1)));
    EXPECT_TRUE(test::check_constraint(c, scene, w_T_c)) << "mask " << mask;
  }
}

TEST(VelocityBounds, RightHandSidesAreTheBounds) {
  VelocityBoundsOptions o;
  o.angular = 1.5;
  std::mt19937 rng(13);
  const ServoScene scene = test::random_servo_scene(rng);
  const Pose w_T_c = test::random_view(rng, scene.points);
  const Features f = observe(w_T_c, scene.points);
  const MatX6 L = interaction_matrix(f);
  TaskStack st;
  VelocityBounds(o).update({scene, w_T_c, f, L}, st);
  ASSERT_EQ(st.constraints(), 6);
  // Rows +wx, −wx, +wy, ... (angular only): columns 3..5, each bound 1.5.
  EXPECT_EQ(st.A(0, 3), 1.0);
  EXPECT_EQ(st.A(1, 3), -1.0);
  EXPECT_EQ(st.A(5, 5), -1.0);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(st.b[i], 1.5);
  o.linear = -1;
  EXPECT_THROW(test::controller_with(o).check(), Error);
}
