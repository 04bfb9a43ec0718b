// The scenario's `servo` section: simulation settings, start and desired poses, and named experiments, each
// with a controller (ControllerConfig) — read by the options' schemas (SimConfig, Experiment, ControllerConfig,
// config/schema.h) with field-level errors. docs/scenario.md's key tables are generated from those schemas.
#pragma once

#include <string>
#include <vector>

#include "vsing/servo/simulate.h"

namespace vsing {
class YamlSection;
struct Scenario;
}  // namespace vsing

namespace vsing::servo {

struct Experiment {
  std::string name, description;
  SimConfig sim;
  Pose w_T_start;
  bool variants = false;  ///< also run every metric × derivative × normalization of the active-vision task

  /// An entry of `experiments`: its own keys, then the simulation keys (SimConfig's: they override the section's).
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.text("name", o.name, "letters, digits, '_' or '-' (required; names the output directory)");
    v.text("description", o.description, "free text for the report");
    v.custom("controller", "mapping", "the controller (servo.controller's keys; required)");
    v.flag("variants", o.variants, "also run the 20 active-vision variants (metric × derivative × normalization)");
    SimConfig::schema(o.sim, v);
  }
};

/// The keys of the `servo` section itself: the simulation keys every experiment inherits, and the experiments.
struct ServoSection {
  SimConfig sim;
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    SimConfig::schema(o.sim, v);
    v.custom("experiments", "list of mappings", "the experiments (servo.experiment's keys)");
  }
};

struct ServoPlan {
  std::vector<Experiment> experiments;
};

/// Reads sc.section("servo"). Throws InputError (file, line, field) on bad input: unknown fields, task or
/// metric names, negative weights or gains, dt ≤ 0, a start or desired pose with a point behind the camera.
ServoPlan parse_servo_plan(const Scenario& sc);

/// One controller mapping (kind, visual, active_vision, position, regularization, velocity_bounds, fov,
/// lambda_min, priorities); `w_desired_centre` resolves `goal: desired`.
ControllerConfig parse_controller(const YamlSection& s, const Scenario& sc, const Vec3& w_desired_centre);

/// The 20 active-vision variants (5 metrics × 2 derivatives × 2 normalizations) of a controller with the
/// same weights and gains, named "<metric>/<derivative>/<normalization>".
std::vector<ControllerConfig> active_vision_variants(const ControllerConfig& base);

}  // namespace vsing::servo
