// Tests of vsing/servo/regularization_task: J = I₆ against central differences of the twist, r = 0, and
// its cost weight (the scenario's w is the paper's: w‖v‖² = 2w·½‖v‖², eq. 7 of Agravante & Chaumette 2017).
#include "vsing/servo/regularization_task.h"

#include <gtest/gtest.h>

#include "support/check_servo_rows.h"
#include "support/servo_scene.h"
#include "vsing/core/fisher.h"

using namespace vsing;
using namespace vsing::servo;

TEST(RegularizationTask, JacobianIsTheDerivativeOfTheTwist) {
  std::mt19937 rng(10);
  for (int trial = 0; trial < 4; ++trial) {
    const ServoScene scene = test::random_servo_scene(rng);
    const Pose w_T_c = test::random_view(rng, scene.points);
    test::Checked c = test::Checked::Model;
    EXPECT_TRUE(test::check_task(RegularizationTask(), scene, w_T_c, &c));
    EXPECT_EQ(c, test::Checked::Derivative);
  }
}

TEST(RegularizationTask, RateIsZeroAndCostWeightIsTwiceW) {
  std::mt19937 rng(11);
  const ServoScene scene = test::random_servo_scene(rng);
  const Pose w_T_c = test::random_view(rng, scene.points);
  const Features f = observe(w_T_c, scene.points);
  const MatX6 L = interaction_matrix(f);
  TaskRows r;
  RegularizationTask().update({scene, w_T_c, f, L}, 0.0, r);
  EXPECT_EQ(Eigen::VectorXd(r.r).norm(), 0.0);
  // Eq. (7): f_vs + w‖v‖², and w‖v‖² = (2w)·½‖v‖², so the stack entry that weighs ½‖Jv − r‖² carries 2w
  // (normal equations (LᵀL + 2w I) v = −λ Lᵀe). A refactor once made this w and no test noticed.
  EXPECT_DOUBLE_EQ(RegularizationTask::cost_weight(1e-3), 2e-3);
  EXPECT_DOUBLE_EQ(RegularizationTask::cost_weight(0.25), 0.5);
}
