// Tests of vsing/servo/task: every task Jacobian against central differences of its quantity under
// Pose::moved (one generic loop over all tasks and all active-vision variants), the L-at-desired/mean
// models, the sign conventions of eq. (16) and (18), and P3P.
#include "vsing/servo/task.h"

#include <gtest/gtest.h>

#include <random>

#include "support/check_jacobian.h"
#include "support/random_scene.h"
#include "vsing/core/fisher.h"
#include "vsing/core/interaction.h"
#include "vsing/servo/p3p.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
std::vector<std::unique_ptr<Task>> all_tasks() {
  std::vector<std::unique_ptr<Task>> t;
  for (auto at : {InteractionAt::Current, InteractionAt::Desired, InteractionAt::Mean})
    t.push_back(std::make_unique<VisualTask>(1.0, 0.7, at));
  for (MetricKind m : {MetricKind::Trace, MetricKind::Det, MetricKind::LogDet, MetricKind::LambdaMin, MetricKind::SoftMin})
    for (auto d : {MetricDerivative::Paper, MetricDerivative::Full})
      for (auto n : {MetricNormalization::Paper, MetricNormalization::LogRate}) {
        ActiveVisionSpec s;
        s.metric.kind = m;
        s.metric.softmin_tau = 0.5;
        s.derivative = d;
        s.normalization = n;
        t.push_back(std::make_unique<ActiveVisionTask>(1.0, 0.5, s));
      }
  t.push_back(std::make_unique<PositionTask>(1.0, 2.0, Vec3(0.3, -0.1, 0.6)));
  t.push_back(std::make_unique<RegularizationTask>(1e-3));
  return t;
}
}  // namespace

// The generic tester: J of every task = d q(w_T_lin · exp([δ])) / dδ at δ = 0, by central differences.
TEST(ServoTask, EveryJacobianMatchesFiniteDifferencesUnderPoseMoved) {
  std::mt19937 rng(5);
  const auto tasks = all_tasks();
  int checked = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const Points3 pts = test::random_triangle(rng);
    ServoScene scene;
    scene.points = pts;
    scene.s = NoiseModel::uniform(3, 1.0).information_diagonal();
    scene.w_T_desired = test::random_view(rng, pts);
    scene.desired = observe(scene.w_T_desired, pts);
    const Pose w_T_c = test::random_view(rng, pts);
    const Features f = observe(w_T_c, pts);
    const MatX6 L = interaction_matrix(f);
    const TaskInput in{scene, w_T_c, f, L};
    for (const auto& t : tasks) {
      TaskRows rows;
      t->update(in, rows);
      ASSERT_EQ(rows.J.rows(), t->dim(scene)) << t->name();
      ASSERT_FALSE(rows.degenerate) << t->name();
      if (!t->quantity(scene, w_T_c, w_T_c)) continue;
      auto q = [&](const Eigen::VectorXd& d) { return *t->quantity(scene, w_T_c.moved(Vec6(d), 1.0), w_T_c); };
      Eigen::MatrixXd J = rows.J;
      // Relative tolerance: det F spans many orders of magnitude; scale by the Jacobian's own size.
      const double scale = std::max(1e-300, Eigen::MatrixXd(J).cwiseAbs().maxCoeff());
      auto qs = [&](const Eigen::VectorXd& d) { return Eigen::VectorXd(q(d) / scale); };
      EXPECT_TRUE(test::check_jacobian(t->name() + " trial " + std::to_string(trial), J / scale, qs,
                                       Eigen::VectorXd::Zero(6), 1e-6, 1e-5));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4 * (1 + 20 + 2));  // visual(current) + 20 active-vision variants + position + reg
}

TEST(ServoTask, VisualTaskModelsAndRate) {
  std::mt19937 rng(6);
  const Points3 pts = test::random_triangle(rng);
  ServoScene scene;
  scene.points = pts;
  scene.s = VecX::Ones(6);
  scene.w_T_desired = test::random_view(rng, pts);
  scene.desired = observe(scene.w_T_desired, pts);
  const Pose w_T_c = test::random_view(rng, pts);
  const Features f = observe(w_T_c, pts);
  const MatX6 L = interaction_matrix(f), Ls = interaction_matrix(scene.desired);
  const TaskInput in{scene, w_T_c, f, L};
  TaskRows r;
  VisualTask(1, 0.7, InteractionAt::Desired).update(in, r);
  EXPECT_LT((Eigen::MatrixXd(r.J) - Ls).norm(), 1e-15 * Ls.norm());
  VisualTask(1, 0.7, InteractionAt::Mean).update(in, r);
  EXPECT_LT((Eigen::MatrixXd(r.J) - 0.5 * (L + Ls)).norm(), 1e-14 * L.norm());
  // e = p − p*, r = −λ e (eq. 6).
  EXPECT_LT((Eigen::VectorXd(r.r) + 0.7 * (f.xy - scene.desired.xy)).norm(), 1e-15);
}

TEST(ServoTask, SignsOfEq16And18) {
  // Eq. (16) with r = λ m asks for ṁ = λ m > 0; eq. (18) with e_pos = c_R_w (c_goal − c) and J = [I 0]:
  // the least-squares velocity of the position task alone moves the centre toward the goal.
  std::mt19937 rng(7);
  const Points3 pts = test::random_triangle(rng);
  ServoScene scene;
  scene.points = pts;
  scene.s = VecX::Ones(6);
  scene.w_T_desired = test::random_view(rng, pts);
  scene.desired = observe(scene.w_T_desired, pts);
  const Pose w_T_c = test::random_view(rng, pts);
  const Features f = observe(w_T_c, pts);
  const MatX6 L = interaction_matrix(f);
  const TaskInput in{scene, w_T_c, f, L};
  TaskRows r;
  ActiveVisionTask(1, 0.5, {}).update(in, r);
  EXPECT_NEAR(r.r[0], 0.5 * r.metric, 1e-12 * r.metric);
  EXPECT_GT(r.metric, 0);
  const Vec3 goal = w_T_c.w_c + Vec3(0.1, -0.2, 0.05);
  PositionTask(1, 1.0, goal).update(in, r);
  const Vec6 v = Eigen::MatrixXd(r.J).completeOrthogonalDecomposition().solve(Eigen::VectorXd(r.r));
  const Pose moved = w_T_c.moved(v, 1e-3);
  EXPECT_LT((moved.w_c - goal).norm(), (w_T_c.w_c - goal).norm());
  EXPECT_NEAR((moved.w_c - w_T_c.w_c).norm() / 1e-3, (goal - w_T_c.w_c).norm(), 1e-6);
}

TEST(ServoTask, LogDetOnTheCylinderIsDegenerateNotNaN) {
  // Exactly on the cylinder log det F = −inf: the row must be switched off, not NaN.
  Points3 pts = {Vec3(0.1, 0, 0), Vec3(-0.05, 0.08, 0), Vec3(-0.07, -0.06, 0)};
  ServoScene scene;
  scene.points = pts;
  scene.s = VecX::Ones(6);
  scene.w_T_desired = look_at(Vec3(0, 0, 0.5), Vec3::Zero());
  scene.desired = observe(scene.w_T_desired, pts);
  const Vec3 c = test::centre_at_distance(pts, 0.0, 0.5, 0.7);
  const Pose w_T_c = look_at(c, (pts[0] + pts[1] + pts[2]) / 3);
  const Features f = observe(w_T_c, pts);
  const MatX6 L = interaction_matrix(f);
  const TaskInput in{scene, w_T_c, f, L};
  for (auto n : {MetricNormalization::Paper, MetricNormalization::LogRate}) {
    ActiveVisionSpec s;
    s.metric.kind = MetricKind::LogDet;
    s.normalization = n;
    TaskRows r;
    ActiveVisionTask(1, 1, s).update(in, r);
    EXPECT_TRUE(Eigen::MatrixXd(r.J).allFinite());
    EXPECT_TRUE(Eigen::VectorXd(r.r).allFinite());
  }
}

TEST(ServoP3P, FindsThePoseOfItsOwnImageAmongAtMostFour) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 200; ++trial) {
    const Points3 pts = test::random_triangle(rng);
    const Pose p = test::random_view(rng, pts);
    const Features f = observe(p, pts);
    const auto sols = p3p_solutions(pts, f.xy);
    ASSERT_GE(sols.size(), 1u);
    ASSERT_LE(sols.size(), 4u);
    double best = 1e9;
    for (const auto& s : sols) {
      // Every solution reproduces the image (the definition of a P3P solution).
      EXPECT_LT((observe(s, pts).xy - f.xy).norm(), 1e-8);
      best = std::min(best, (s.w_c - p.w_c).norm() + (s.w_R_c - p.w_R_c).norm());
    }
    EXPECT_LT(best, 1e-7) << "trial " << trial;
  }
}
