// Tests of vsing/servo/config: the servo section's bad inputs named by field, and the 20 active-vision variants.
#include "vsing/servo/config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "vsing/config/scenario.h"

using namespace vsing;
using namespace vsing::servo;

namespace {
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

TEST(ServoConfig, BadInputGetsAClearMessage) {
  const std::string base = kBase;
  EXPECT_NE(bad_input_message(base + "        visual: {weight: -1}\n").find("servo.experiments[0].controller.visual.weight"), std::string::npos);
  EXPECT_NE(bad_input_message(base + "        visual: {gain: -2}\n").find(">= 0"), std::string::npos);
  EXPECT_NE(bad_input_message(base + "        active_vision: {metric: entropy}\n").find("unknown metric 'entropy'"), std::string::npos);
  // The choices are named after what they do; the old spelling "paper" is still accepted (and said so).
  EXPECT_NE(bad_input_message(base + "        active_vision: {derivative: half}\n").find("expected one of depth_held, full (old spelling: paper)"), std::string::npos);
  EXPECT_NE(bad_input_message(base + "        active_vision: {normalization: unit}\n").find("expected one of proportional, log_rate"), std::string::npos);
  EXPECT_EQ(bad_input_message(base + "        active_vision: {derivative: paper, normalization: paper}\n"), "(no error)");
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

TEST(ServoConfig, ActiveVisionVariantsAreTheTwentyCombinationsWithTheBaseWeights) {
  ControllerConfig base;
  base.active_vision.weight = 0.25;
  const std::vector<ControllerConfig> v = active_vision_variants(base);
  // 5 metrics × 2 derivatives × 2 normalizations (config.h), each named once.
  ASSERT_EQ(v.size(), 20u);
  std::set<std::string> names;
  for (const ControllerConfig& c : v) {
    names.insert(c.name);
    EXPECT_EQ(c.active_vision.weight, 0.25) << c.name;
    EXPECT_TRUE(c.active_vision.enabled) << c.name;
    EXPECT_EQ(std::count(c.name.begin(), c.name.end(), '/'), 2) << c.name;
  }
  EXPECT_EQ(names.size(), 20u);
}
