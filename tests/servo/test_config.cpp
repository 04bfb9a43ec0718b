// Tests of vsing/servo/config: the servo section's bad inputs named by field, and the 20 active-vision variants.
#include "vsing/servo/config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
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

// The controller's schema is the one list of its keys: each numeric key is read, and refused below its lower
// bound at its own line with the schema's message. The keys and their order are those of the hand-kept grid
// table and docs/scenario.md before the schema existed (the expected list below, written out from them).
TEST(ServoConfig, ControllerSchemaListsTheDocumentedKeysWithTheirDefaults) {
  std::vector<std::string> numeric;
  for (const auto& f : config::fields_of<ControllerConfig>())
    if (f.kind == config::FieldKind::Number) numeric.push_back(f.path);
  EXPECT_EQ(numeric, (std::vector<std::string>{"active_vision.weight", "active_vision.gain", "active_vision.softmin_tau",
                                               "active_vision.adaptive.threshold", "active_vision.adaptive.power",
                                               "active_vision.adaptive.max_factor", "visual.weight", "visual.gain",
                                               "position.weight", "position.gain", "regularization", "velocity_bounds.linear",
                                               "velocity_bounds.angular", "fov.margin_px", "fov.gain", "lambda_min.epsilon",
                                               "lambda_min.gain"}));
  // Defaults as docs/scenario.md's hand-written table gave them (visual 1, 1, current; active vision 1, 1,
  // trace, softmin_tau 0.05; adaptive sigma_min, 0.1, 2, 1000; position 1, 1; regularization 1e-3; fov 0, 5;
  // lambda_min 1e-3, 5).
  std::map<std::string, std::string> want = {
      {"kind", "weighted"}, {"visual.weight", "1"}, {"visual.gain", "1"}, {"visual.interaction", "current"},
      {"active_vision.weight", "1"}, {"active_vision.gain", "1"}, {"active_vision.metric", "trace"},
      {"active_vision.softmin_tau", "0.05"}, {"active_vision.adaptive.on", "sigma_min"},
      {"active_vision.adaptive.threshold", "0.1"}, {"active_vision.adaptive.power", "2"},
      {"active_vision.adaptive.max_factor", "1000"}, {"position.weight", "1"}, {"position.gain", "1"},
      {"regularization", "0.001"}, {"fov.margin_px", "0"}, {"fov.gain", "5"}, {"lambda_min.epsilon", "0.001"},
      {"lambda_min.gain", "5"}, {"velocity_bounds.linear", "none"}};
  for (const auto& f : config::fields_of<ControllerConfig>())
    if (want.count(f.path)) EXPECT_EQ(f.default_text, want[f.path]) << f.path;
}

TEST(ServoConfig, EveryNumericControllerKeyIsRefusedBelowItsBoundAtItsLine) {
  int checked = 0;
  for (const auto& f : config::fields_of<ControllerConfig>()) {
    if (f.kind != config::FieldKind::Number || !f.bounds.bounded_below()) continue;
    const auto dot = f.path.rfind('.');
    const std::string key = dot == std::string::npos ? f.path : f.path.substr(dot + 1);
    const double bad = f.bounds.lo - 1;
    // The key's sections as nested block mappings (line 13 is the controller's first line: 5 lines of
    // points, then kBase's 7).
    std::string yaml = kBase, indent = "        ";
    std::string rest = f.path;
    for (auto p = rest.find('.'); p != std::string::npos; p = rest.find('.')) {
      yaml += indent + rest.substr(0, p) + ":\n";
      indent += "  ";
      rest = rest.substr(p + 1);
    }
    yaml += indent + key + ": " + std::to_string(bad) + "\n";
    const int line = 13 + static_cast<int>(std::count(f.path.begin(), f.path.end(), '.'));
    const std::string m = bad_input_message(yaml + (f.path.rfind("fov", 0) == 0 ? "camera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 640, height: 480}\n" : ""));
    const std::string want = "bad.yaml:" + std::to_string(line) + ": 'servo.experiments[0].controller." + f.path + "': " +
                             config::bounds_message(f.bounds, bad, false);
    EXPECT_NE(m.find(want), std::string::npos) << f.path << "\n" << m << "\nwanted: " << want;
    ++checked;
  }
  EXPECT_EQ(checked, 17);
}
