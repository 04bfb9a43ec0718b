// Tests of vsing/servo/active_vision_task: every metric × derivative × normalization row against central
// differences of its quantity, the sign of eq. (16), log det on the cylinder, and the adaptive weight.
#include "vsing/servo/active_vision_task.h"

#include <gtest/gtest.h>

#include "support/controller_with.h"
#include "support/check_servo_rows.h"
#include "support/servo_scene.h"
#include "vsing/core/fisher.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
std::vector<ActiveVisionSpec> all_variants() {
  std::vector<ActiveVisionSpec> out;
  for (MetricKind m : {MetricKind::Trace, MetricKind::Det, MetricKind::LogDet, MetricKind::LambdaMin, MetricKind::SoftMin})
    for (auto d : {MetricDerivative::DepthHeld, MetricDerivative::Full})
      for (auto n : {MetricNormalization::Proportional, MetricNormalization::LogRate}) {
        ActiveVisionSpec s;
        s.metric.kind = m;
        s.metric.softmin_tau = 0.5;
        s.derivative = d;
        s.normalization = n;
        out.push_back(s);
      }
  return out;
}
}  // namespace

TEST(ActiveVisionTask, EveryVariantMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  int checked = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const ServoScene scene = test::random_servo_scene(rng);
    const Pose w_T_c = test::random_view(rng, scene.points);
    for (const auto& spec : all_variants()) {
      test::Checked c = test::Checked::Model;
      EXPECT_TRUE(test::check_task(ActiveVisionTask(spec), scene, w_T_c, &c, 0.5))
          << to_string(spec.metric.kind) << "/" << to_string(spec.derivative) << "/" << to_string(spec.normalization);
      checked += c == test::Checked::Derivative;
    }
  }
  EXPECT_EQ(checked, 4 * 20);
}

TEST(ActiveVisionTask, ProportionalRateAsksForGrowth) {
  // Eq. (16) with r = λ m asks for ṁ = λ m > 0.
  std::mt19937 rng(7);
  const ServoScene scene = test::random_servo_scene(rng);
  const Pose w_T_c = test::random_view(rng, scene.points);
  const Features f = observe(w_T_c, scene.points);
  const MatX6 L = interaction_matrix(f);
  const TaskInput in{scene, w_T_c, f, L};
  TaskRows r;
  ActiveVisionTask({}).update(in, 0.5, r);
  EXPECT_GT(r.metric, 0);
  EXPECT_NEAR(r.r[0], 0.5 * r.metric, 1e-12 * r.metric);
  EXPECT_NEAR(r.e[0], 1.0 / r.metric, 1e-12 / r.metric);
}

TEST(ActiveVisionTask, LogDetOnTheCylinderIsDegenerateNotNaN) {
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
  for (auto n : {MetricNormalization::Proportional, MetricNormalization::LogRate}) {
    ActiveVisionSpec s;
    s.metric.kind = MetricKind::LogDet;
    s.normalization = n;
    TaskRows r;
    ActiveVisionTask(s).update(in, 1, r);
    EXPECT_TRUE(Eigen::MatrixXd(r.J).allFinite());
    EXPECT_TRUE(Eigen::VectorXd(r.r).allFinite());
  }
}

TEST(AdaptiveWeight, FactorIsClampedPowerOfTheThresholdRatio) {
  AdaptiveWeight a;
  a.enabled = true;
  a.threshold = 0.05;
  a.power = 2;
  a.max_factor = 1e3;
  EXPECT_DOUBLE_EQ(a.factor(0.1), 1.0);       // above q0: the base weight
  EXPECT_DOUBLE_EQ(a.factor(0.025), 4.0);     // (0.05 / 0.025)² by hand
  EXPECT_DOUBLE_EQ(a.factor(1e-9), 1e3);      // clamped
  EXPECT_DOUBLE_EQ(a.factor(0.0), 1e3);       // q = 0: the maximum, not inf
  EXPECT_EQ(parse_adaptive_quantity("lambda_min"), AdaptiveQuantity::LambdaMin);
  EXPECT_EQ(to_string(AdaptiveQuantity::SigmaMin), "sigma_min");
  EXPECT_THROW(parse_adaptive_quantity("kappa"), Error);
}

TEST(ActiveVisionOptions, CheckNamesTheField) {
  ActiveVisionOptions o;
  o.enabled = true;
  o.adaptive.enabled = true;
  o.adaptive.max_factor = 0.5;
  try {
    test::controller_with(o).check();
    FAIL() << "max_factor < 1 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("active_vision.adaptive.max_factor"), std::string::npos) << e.what();
  }
  o.adaptive.max_factor = 10;
  o.gain = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(test::controller_with(o).check(), Error);
}
