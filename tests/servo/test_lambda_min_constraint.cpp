// Tests of vsing/servo/lambda_min_constraint: the row −dλ_min/dv (full derivative) against central
// differences of −λ_min(F), and the right-hand side γ (λ_min − ε).
#include "vsing/servo/lambda_min_constraint.h"

#include <gtest/gtest.h>

#include "support/controller_with.h"
#include "support/check_servo_rows.h"
#include "support/servo_scene.h"
#include "vsing/core/fisher.h"

using namespace vsing;
using namespace vsing::servo;

TEST(LambdaMinConstraint, RowIsMinusTheFullDerivativeOfLambdaMin) {
  std::mt19937 rng(16);
  LambdaMinOptions o;
  o.enabled = true;
  for (int trial = 0; trial < 4; ++trial) {
    const ServoScene scene = test::random_servo_scene(rng);
    const Pose w_T_c = test::random_view(rng, scene.points);
    const LambdaMinConstraint c(o);
    EXPECT_EQ(c.dim(scene), 1);
    EXPECT_TRUE(test::check_constraint(c, scene, w_T_c)) << "trial " << trial;
  }
}

TEST(LambdaMinConstraint, RightHandSideIsGainTimesTheMargin) {
  std::mt19937 rng(17);
  const ServoScene scene = test::random_servo_scene(rng);
  const Pose w_T_c = test::random_view(rng, scene.points);
  const Features f = observe(w_T_c, scene.points);
  const MatX6 L = interaction_matrix(f);
  LambdaMinOptions o;
  o.enabled = true;
  o.epsilon = 1e-4;
  o.gain = 2;
  TaskStack st;
  LambdaMinConstraint(o).update({scene, w_T_c, f, L}, st);
  ASSERT_EQ(st.constraints(), 1);
  const double lmin = metric_value(f, scene.s, {MetricKind::LambdaMin, 0.05});
  EXPECT_NEAR(st.b[0], 2 * (lmin - 1e-4), 1e-10 * lmin);
  o.gain = 0;
  EXPECT_THROW(test::controller_with(o).check(), Error);
}
