// Tests of vsing/servo/plan_check: the checks `vsing servo` and vsing.servo make before an experiment runs,
// each refusal an InputError naming the scenario file and the experiment (tests/python/test_servo.py checks
// that the command and Python give the same text).
#include "vsing/servo/plan_check.h"

#include <gtest/gtest.h>

#include "vsing/config/scenario.h"

using namespace vsing;
using namespace vsing::servo;

namespace {

// Three points on the table, the section's start and desired poses and two experiments, `a` and `b`.
Scenario scenario_with(const std::string& extra, const std::string& start) {
  return parse_scenario("name: t\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n" + extra +
                            "servo:\n  dt: 0.01\n  duration: 0.5\n  start: " + start +
                            "\n  desired: {centre: [-0.28, -0.04, 0.5]}\n"
                            "  experiments:\n    - name: a\n      controller: {visual: {weight: 1, gain: 1}}\n"
                            "    - name: b\n      controller: {visual: {weight: 1, gain: 1}}\n",
                        "plan.yaml");
}

// The error check_plan raises for `sc` ("" when it accepts the plan), as what() reads.
std::string plan_error(const Scenario& sc) {
  try {
    check_plan(parse_servo_plan(sc), sc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ServoPlanCheck, AGoodPlanPasses) {
  EXPECT_EQ(plan_error(scenario_with("", "{centre: [0.3, 0.04, 0.5]}")), "");
}

// The scenario's eval.z_min (1e-12 here) lets the parser accept a start whose points are 1e-10 m in front of the
// camera (w_R_c = I at z = -1e-10 above points at z = 0: every Z = 1e-10); the simulator's projection needs Z >
// 1e-9 (core/projection.h kDefaultZMin), so the experiment cannot start: refused, naming it, before it runs.
TEST(ServoPlanCheck, AStartTheSimulatorCannotProjectIsRefusedNamingTheExperiment) {
  const Scenario sc = scenario_with("eval: {z_min: 1.0e-12}\n", "{centre: [0, 0, -1.0e-10], quaternion: [1, 0, 0, 0]}");
  const ServoPlan plan = parse_servo_plan(sc);  // the parser itself accepts it
  ASSERT_EQ(plan.experiments.size(), 2u);
  try {
    check_experiment(plan.experiments[0], sc);
    ADD_FAILURE() << "the start was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "plan.yaml");
    EXPECT_EQ(e.field(), "servo.experiments.a");
    EXPECT_NE(e.message().find("behind the camera"), std::string::npos) << e.what();
  }
}

TEST(ServoPlanCheck, ThePlanReportsItsFirstBadExperiment) {
  // Experiment b alone has dt = 1e-9: 0.5 s is 5e8 steps, beyond the simulator's 1e7 (SimConfig::check, run
  // when the experiment is read: the error has b's line and the key).
  const std::string text = "name: t\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
                           "servo:\n  dt: 0.01\n  duration: 0.5\n  start: {centre: [0.3, 0.04, 0.5]}\n"
                           "  desired: {centre: [-0.28, -0.04, 0.5]}\n  experiments:\n"
                           "    - name: a\n      controller: {visual: {weight: 1, gain: 1}}\n"
                           "    - name: b\n      dt: 1.0e-9\n      controller: {visual: {weight: 1, gain: 1}}\n";
  EXPECT_EQ(plan_error(parse_scenario(text, "plan.yaml")), "plan.yaml:14: 'servo.experiments[1].duration': duration / dt = 5e+08 steps, expected at most 1e7");
}
