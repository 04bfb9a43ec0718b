// Tests of vsing/servo/position_task: J = [I₃ 0] against central differences of the centre's
// displacement, and the sign of eq. (18).
#include "vsing/servo/position_task.h"

#include <gtest/gtest.h>

#include "support/controller_with.h"
#include "support/check_servo_rows.h"
#include "support/servo_scene.h"
#include "vsing/core/fisher.h"

using namespace vsing;
using namespace vsing::servo;

TEST(PositionTask, JacobianIsTheDerivativeOfTheCentre) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 4; ++trial) {
    const ServoScene scene = test::random_servo_scene(rng);
    const Pose w_T_c = test::random_view(rng, scene.points);
    test::Checked c = test::Checked::Model;
    EXPECT_TRUE(test::check_task(PositionTask(Vec3(0.3, -0.1, 0.6)), scene, w_T_c, &c, 2.0));
    EXPECT_EQ(c, test::Checked::Derivative);
  }
}

TEST(PositionTask, LeastSquaresVelocityMovesTheCentreTowardTheGoal) {
  // e_pos = c_R_w (c_goal − c) and J = [I 0]: the position task alone moves the centre toward the goal at
  // the rate λ‖c_goal − c‖ (λ = 1).
  std::mt19937 rng(7);
  const ServoScene scene = test::random_servo_scene(rng);
  const Pose w_T_c = test::random_view(rng, scene.points);
  const Features f = observe(w_T_c, scene.points);
  const MatX6 L = interaction_matrix(f);
  const TaskInput in{scene, w_T_c, f, L};
  const Vec3 goal = w_T_c.w_c + Vec3(0.1, -0.2, 0.05);
  TaskRows r;
  PositionTask(goal).update(in, 1.0, r);
  const Vec6 v = Eigen::MatrixXd(r.J).completeOrthogonalDecomposition().solve(Eigen::VectorXd(r.r));
  const Pose moved = w_T_c.moved(v, 1e-3);
  EXPECT_LT((moved.w_c - goal).norm(), (w_T_c.w_c - goal).norm());
  EXPECT_NEAR((moved.w_c - w_T_c.w_c).norm() / 1e-3, (goal - w_T_c.w_c).norm(), 1e-6);
}

TEST(PositionOptions, CheckNamesTheField) {
  PositionOptions o;
  o.enabled = true;  // the controller checks the tasks it has
  o.weight = -3;
  try {
    test::controller_with(o).check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("position.weight"), std::string::npos) << e.what();
  }
}
