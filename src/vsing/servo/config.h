// The scenario's `servo` section: simulation settings, start and desired poses, and named experiments, each
// with a controller (ControllerConfig) — read with field-level errors. docs/scenario.md documents the schema.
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
