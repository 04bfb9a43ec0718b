// Tests of vsing/servo/controller and eq19_controller: the stack's weights and gains come from the entries,
// eq. (19) equals its normal equations by hand, rows are counted up front, and any number of points with
// the field of view and velocity bounds either runs or is refused with a message naming `points`.
#include "vsing/servo/controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vsing/config/scenario.h"
#include "vsing/servo/simulate.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
// n points on a circle of radius 0.1 in the plane z = 0, seen from 0.5 m.
SimConfig ring_config(int n) {
  SimConfig sim;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n + 0.1;
    sim.points.push_back(Vec3(0.1 * std::cos(a), 0.08 * std::sin(a), 0.0));
  }
  sim.s = VecX::Ones(2 * n);
  sim.w_T_desired = look_at(Vec3(0.05, 0.02, 0.5), Vec3::Zero());
  sim.camera = Intrinsics{};
  sim.controller.fov.enabled = true;
  sim.controller.fov.margin_px = 5;
  sim.controller.velocity_bounds.linear = 0.2;
  sim.controller.velocity_bounds.angular = 0.5;
  sim.dt = 0.02;
  sim.duration = 2;
  return sim;
}
}  // namespace

// The servo's bound is the task rows' (32 rows of L, two per point: 16 points), below the scene's bound.
static_assert(kMaxServoPoints == kMaxTaskRows / 2 && kMaxServoPoints == 16);
static_assert(static_cast<std::size_t>(kMaxServoPoints) < vsing::kMaxScenePoints);

TEST(Controller, AnyNumberOfPointsWithFovAndBoundsRunsOrIsRefused) {
  const Pose start = look_at(Vec3(-0.05, 0.03, 0.55), Vec3::Zero());
  for (int n : {3, 14, 16}) {
    const SimConfig sim = ring_config(n);
    const SimResult r = simulate(sim, start);
    EXPECT_FALSE(r.summary.nonfinite) << n << " points";
    EXPECT_EQ(r.summary.failed_steps, 0) << n << " points";
    // The error falls (the start is near the desired view): the constrained QP works at this size.
    EXPECT_LT(r.summary.final_error, r.trajectory.steps.front().e_norm) << n << " points";
    Controller ctl(sim.controller, sim.camera);
    const ServoScene scene = make_scene(sim);
    EXPECT_EQ(ctl.constraint_rows(scene), 12 + 4 * n);  // 12 bounds + 4 image borders per point
    EXPECT_EQ(ctl.task_rows(scene), 2 * n + 6);        // visual 2n + regularization 6
  }
  // One point beyond the bound (17) is refused as 40 are.
  EXPECT_THROW(simulate(ring_config(kMaxServoPoints + 1), start), Error);
  const SimConfig sim = ring_config(40);
  try {
    simulate(sim, start);
    FAIL() << "40 points were accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("points: the servo takes at most 16 object points"), std::string::npos) << m;
    EXPECT_NE(m.find("found 40"), std::string::npos) << m;
  }
  // The controller alone refuses the scene too (before any fixed-size storage is touched).
  Controller ctl(sim.controller, sim.camera);
  ServoScene scene;
  scene.points = sim.points;
  scene.s = sim.s;
  scene.w_T_desired = sim.w_T_desired;
  scene.desired = observe(sim.w_T_desired, sim.points);
  MatX6 L;
  EXPECT_THROW(ctl.step(scene, start, observe(start, sim.points), L), Error);
}

TEST(Controller, StackEntriesCarryTheWeightsAndGains) {
  ControllerConfig c;
  c.visual.weight = 2;
  c.visual.gain = 0.3;
  c.position.enabled = true;
  c.position.weight = 5;
  c.position.gain = 0.7;
  c.regularization = 1e-3;
  const Controller ctl(c, std::nullopt);
  ASSERT_EQ(ctl.tasks().size(), 3u);
  EXPECT_EQ(ctl.tasks()[0].task->name(), "visual");
  EXPECT_EQ(ctl.tasks()[0].weight, 2);
  EXPECT_EQ(ctl.tasks()[0].gain, 0.3);
  EXPECT_EQ(ctl.tasks()[1].task->name(), "position");
  EXPECT_EQ(ctl.tasks()[1].weight, 5);
  EXPECT_EQ(ctl.tasks()[2].task->name(), "regularization");
  // Eq. (7)/(19): the cost's regularization term is w‖v‖² = (2w)·½‖v‖², and a stack entry weighs ½‖Jv − r‖².
  EXPECT_EQ(ctl.tasks()[2].weight, 2e-3);
}

TEST(Eq19Controller, StepEqualsTheNormalEquationsByHand) {
  // Three points, eq. (19) with the position task and regularization w = 1e-3 (the default): the paper's cost
  // w_vs·½‖J_vs v − r_vs‖² + w_pos·½‖J_pos v − r_pos‖² + w‖v‖² has the normal equations
  // (w_vs J_vsᵀJ_vs + w_pos J_posᵀJ_pos + 2w I) v = w_vs J_vsᵀ r_vs + w_pos J_posᵀ r_pos. The task rows come
  // from the controller, the weights from the paper's cost (1, 4 and 2·1e-3 on I), not from its stack.
  SimConfig sim = ring_config(3);
  sim.controller = ControllerConfig{};
  sim.controller.position.enabled = true;
  sim.controller.position.weight = 4;
  sim.controller.position.goal = Vec3(0.05, 0.02, 0.5);
  const ServoScene scene = make_scene(sim);
  Controller ctl(sim.controller, std::nullopt);
  const Pose w_T_c = look_at(Vec3(-0.05, 0.03, 0.55), Vec3::Zero());
  MatX6 L;
  const ControlStep st = ctl.step(scene, w_T_c, observe(w_T_c, sim.points), L);
  Mat6 H = Mat6::Zero();
  Vec6 rhs = Vec6::Zero();
  ASSERT_EQ(ctl.tasks().size(), 3u);
  for (const TaskEntry& t : ctl.tasks()) {
    const Eigen::MatrixXd J = t.rows.J;
    const Eigen::VectorXd r = t.rows.r;
    if (t.task->name() == "regularization") {
      ASSERT_LT((J - Eigen::MatrixXd::Identity(6, 6)).norm(), 0.0 + 1e-300);
      ASSERT_EQ(r.norm(), 0.0);
      H += 2.0 * sim.controller.regularization * Mat6::Identity();
      continue;
    }
    const double w = t.task->name() == "visual" ? sim.controller.visual.weight : sim.controller.position.weight;
    H += w * J.transpose() * J;
    rhs += w * J.transpose() * r;
  }
  ASSERT_EQ(sim.controller.regularization, 1e-3);
  const Vec6 v = H.fullPivLu().solve(rhs);
  EXPECT_LT((st.v - v).norm(), 1e-10 * v.norm());
  EXPECT_FALSE(Eq19Controller(false).constrained());
}
