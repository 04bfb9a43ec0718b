// Tests of vsing/servo/visual_task: J = L against central differences, the L-at-desired/mean models and
// the rate r = −λ e of eq. (6).
#include "vsing/servo/visual_task.h"

#include <gtest/gtest.h>

#include "support/controller_with.h"
#include "support/check_servo_rows.h"
#include "support/servo_scene.h"
#include "vsing/core/fisher.h"

using namespace vsing;
using namespace vsing::servo;

TEST(VisualTask, JacobianIsTheDerivativeOfTheImagePoints) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    const ServoScene scene = test::random_servo_scene(rng);
    const Pose w_T_c = test::random_view(rng, scene.points);
    test::Checked checked = test::Checked::Model;
    EXPECT_TRUE(test::check_task(VisualTask(InteractionAt::Current), scene, w_T_c, &checked)) << "trial " << trial;
    EXPECT_EQ(checked, test::Checked::Derivative);
    // L at the desired or mean features is a model of the derivative, not the derivative: not compared.
    EXPECT_TRUE(test::check_task(VisualTask(InteractionAt::Desired), scene, w_T_c, &checked));
    EXPECT_EQ(checked, test::Checked::Model);
  }
}

TEST(VisualTask, ModelsAndRate) {
  std::mt19937 rng(6);
  const ServoScene scene = test::random_servo_scene(rng);
  const Pose w_T_c = test::random_view(rng, scene.points);
  const Features f = observe(w_T_c, scene.points);
  const MatX6 L = interaction_matrix(f), Ls = interaction_matrix(scene.desired);
  const TaskInput in{scene, w_T_c, f, L};
  TaskRows r;
  VisualTask(InteractionAt::Desired).update(in, 0.7, r);
  EXPECT_LT((Eigen::MatrixXd(r.J) - Ls).norm(), 1e-15 * Ls.norm());
  VisualTask(InteractionAt::Mean).update(in, 0.7, r);
  EXPECT_LT((Eigen::MatrixXd(r.J) - 0.5 * (L + Ls)).norm(), 1e-14 * L.norm());
  // e = p − p*, r = −λ e (eq. 6).
  EXPECT_LT((Eigen::VectorXd(r.r) + 0.7 * (f.xy - scene.desired.xy)).norm(), 1e-15);
  EXPECT_EQ(VisualTask().dim(scene), 6);
}

TEST(VisualOptions, CheckNamesTheField) {
  VisualOptions o;
  EXPECT_NO_THROW(test::controller_with(o).check());
  o.gain = -1;
  try {
    test::controller_with(o).check();
    FAIL() << "a negative gain was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("visual.gain"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parse_interaction_at(to_string(InteractionAt::Mean)), InteractionAt::Mean);
  EXPECT_THROW(parse_interaction_at("middle"), Error);
}
