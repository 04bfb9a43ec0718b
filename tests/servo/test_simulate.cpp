// Tests of vsing/servo/simulate and config: the paper's three experiments (data/scenarios/paper_servo.yaml)
// asserted on their summaries, runs on and near the cylinder free of NaN/inf, and bad input messages.
#include "vsing/servo/simulate.h"

#include <gtest/gtest.h>

#include "support/random_scene.h"
#include "vsing/servo/config.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
const ServoPlan& paper_plan() {
  static const Scenario sc = load_scenario(std::string(VSING_TEST_DATA_DIR) + "/scenarios/paper_servo.yaml");
  static const ServoPlan plan = parse_servo_plan(sc);
  return plan;
}
Summary run(const std::string& name) {
  for (const auto& ex : paper_plan().experiments)
    if (ex.name == name) return simulate(ex.sim, ex.w_T_start).summary;
  ADD_FAILURE() << "no experiment " << name;
  return {};
}
std::string paper_yaml_with(const std::string& servo_section) {
  return "name: t\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n" + servo_section;
}
std::string bad_input_message(const std::string& servo_section) {
  try {
    parse_servo_plan(parse_scenario(paper_yaml_with(servo_section), "bad.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
const char* kBase =
    "servo:\n  dt: 0.01\n  start: {centre: [0.3, 0.04, 0.5]}\n  desired: {centre: [-0.28, -0.04, 0.5]}\n"
    "  experiments:\n    - name: a\n      controller:\n";
}  // namespace

// Expected numbers: measured with this scenario when it was designed (README-servo.md); the tolerances
// allow small numerical changes, not a change of behaviour.
TEST(ServoPaper, Eq7AloneConvergesWithoutCrossingToAnotherSolution) {
  const Summary s = run("eq7");
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.crossings, 0);
  EXPECT_FALSE(s.nonfinite);
  EXPECT_EQ(s.p3p_solutions, 2);
  EXPECT_NE(s.final_solution, s.desired_solution);  // the paper's "first issue": another P3P solution
  EXPECT_GT(s.final_position_error, 0.3);
}

TEST(ServoPaper, HeavyPositionTaskCrossesTwiceWithClassicalPeaksNear100) {
  const Summary s = run("eq19_no_av");
  EXPECT_EQ(s.crossings, 2);
  EXPECT_LT(s.min_abs_distance, 5e-3);
  EXPECT_GT(s.peak_v_classical, 40.0);   // measured 88.5
  EXPECT_LT(s.peak_v_classical, 250.0);
  EXPECT_TRUE(s.at_desired_pose);
  EXPECT_FALSE(s.nonfinite);
}

TEST(ServoPaper, FullEq19GoesAroundWithPeaksAnOrderOfMagnitudeLower) {
  const Summary no_av = run("eq19_no_av");
  const Summary s = run("eq19");
  EXPECT_EQ(s.crossings, 0);
  EXPECT_GT(s.min_abs_distance, 0.02);  // measured 0.052
  EXPECT_TRUE(s.at_desired_pose);
  EXPECT_LT(s.final_position_error, 1e-3);
  EXPECT_GT(no_av.peak_v_classical / s.peak_v_classical, 8.0);  // measured 88.5 / 4.23 ≈ 21
  EXPECT_FALSE(s.nonfinite);
}

TEST(ServoPaper, TraceTaskOfThePaperDoesNotAvoidTheCylinderHere) {
  // The variants table: every trace variant crosses; the full-derivative lambda_min / log-rate one avoids.
  const Experiment* ex = nullptr;
  for (const auto& e : paper_plan().experiments)
    if (e.name == "eq19") ex = &e;
  ASSERT_NE(ex, nullptr);
  int trace_crossing = 0, avoiding = 0;
  for (const auto& c : active_vision_variants(ex->sim.controller)) {
    if (c.av.metric.kind != MetricKind::Trace && c.av.metric.kind != MetricKind::LambdaMin) continue;
    SimConfig sim = ex->sim;
    sim.controller = c;
    const Summary s = simulate(sim, ex->w_T_start).summary;
    EXPECT_FALSE(s.nonfinite) << c.name;
    if (c.av.metric.kind == MetricKind::Trace) trace_crossing += s.crossings > 0;
    if (c.name == "lambda_min/full/log_rate") avoiding += s.crossings == 0;
  }
  EXPECT_EQ(trace_crossing, 4);
  EXPECT_EQ(avoiding, 1);
}

TEST(ServoSimulate, StartingOnTheCylinderStaysFinite) {
  // Every controller from a start exactly on the cylinder (L singular): no NaN or inf anywhere.
  const auto& base = paper_plan().experiments.back();
  const Points3& pts = base.sim.points;
  const Pose start = look_at(test::centre_at_distance(pts, 0.0, 0.5, 0.3), (pts[0] + pts[1] + pts[2]) / 3);
  for (const auto& c : active_vision_variants(base.sim.controller)) {
    SimConfig sim = base.sim;
    sim.controller = c;
    sim.duration = 0.3;
    const SimResult r = simulate(sim, start);
    EXPECT_FALSE(r.summary.nonfinite) << c.name;
    EXPECT_LT(r.trajectory.steps.front().sigma_min, 1e-6);
  }
  for (auto kind : {ControllerKind::Classical, ControllerKind::Hierarchical}) {
    SimConfig sim = base.sim;
    sim.controller.kind = kind;
    sim.duration = 0.3;
    EXPECT_FALSE(simulate(sim, start).summary.nonfinite) << to_string(kind);
  }
}

// Velocity bounds + the lambda_min inequality + the log-rate lambda_min task from a start on the cylinder:
// cond(H) ~ 1e14 there (the task row scales as 1/λ_min); the QP must keep the bounds (this caught an
// explicit-H⁻¹ version of the solver that lost the active constraints).
TEST(ServoSimulate, BoundedQpOnTheCylinderStaysFiniteAndBounded) {
  const auto& base = paper_plan().experiments.back();
  const Points3& pts = base.sim.points;
  const Pose start = look_at(test::centre_at_distance(pts, 0.0, 0.5, 0.3), (pts[0] + pts[1] + pts[2]) / 3);
  SimConfig sim = base.sim;
  sim.controller.v_max_linear = 0.5;
  sim.controller.v_max_angular = 1.0;
  sim.controller.lambda_min_constraint = true;
  sim.duration = 0.3;
  const SimResult r = simulate(sim, start);
  EXPECT_FALSE(r.summary.nonfinite);
  for (const auto& st : r.trajectory.steps) {
    EXPECT_LE(st.v.head<3>().cwiseAbs().maxCoeff(), 0.5 + 1e-9);
    EXPECT_LE(st.v.tail<3>().cwiseAbs().maxCoeff(), 1.0 + 1e-9);
  }
}

TEST(ServoSimulate, SeededNoiseIsDeterministic) {
  SimConfig sim = paper_plan().experiments.back().sim;
  sim.noise.image_sigma = 1e-3;
  sim.noise.depth_sigma = 0.05;
  sim.noise.seed = 9;
  sim.duration = 0.5;
  const Pose start = paper_plan().experiments.back().w_T_start;
  const auto a = simulate(sim, start), b = simulate(sim, start);
  ASSERT_EQ(a.trajectory.steps.size(), b.trajectory.steps.size());
  EXPECT_EQ(a.trajectory.steps.back().w_T_c.w_c, b.trajectory.steps.back().w_T_c.w_c);
}

TEST(ServoConfig, BadInputGetsAClearMessage) {
  const std::string base = kBase;
  EXPECT_NE(bad_input_message(base + "        visual: {weight: -1}\n").find("servo.experiments[0].controller.visual.weight"), std::string::npos);
  EXPECT_NE(bad_input_message(base + "        visual: {gain: -2}\n").find(">= 0"), std::string::npos);
  EXPECT_NE(bad_input_message(base + "        active_vision: {metric: entropy}\n").find("unknown metric 'entropy'"), std::string::npos);
  EXPECT_NE(bad_input_message(base + "        active_vision: {derivative: half}\n").find("expected one of paper, full"), std::string::npos);
  EXPECT_NE(bad_input_message(base + "        kind: magic\n").find("unknown controller kind"), std::string::npos);
  EXPECT_NE(bad_input_message(base + "        visul: {}\n").find("unknown field"), std::string::npos);
  EXPECT_NE(bad_input_message(base + "        priorities: [visual, dance]\n").find("unknown task 'dance'"), std::string::npos);
  const std::string dt0 = "servo:\n  dt: 0\n  start: {centre: [0.3, 0.04, 0.5]}\n  desired: {centre: [-0.28, -0.04, 0.5]}\n"
                          "  experiments:\n    - name: a\n      controller: {}\n";
  EXPECT_NE(bad_input_message(dt0).find("servo.dt"), std::string::npos);
  const std::string behind = "servo:\n  start: {centre: [0.3, 0.04, 0.5]}\n  desired: {centre: [0.0, 0.0, 0.5], look_at: [0, 0, 1]}\n"
                             "  experiments:\n    - name: a\n      controller: {}\n";
  const std::string m = bad_input_message(behind);
  EXPECT_NE(m.find("behind the camera"), std::string::npos) << m;
  EXPECT_NE(m.find("servo.desired"), std::string::npos) << m;
}
