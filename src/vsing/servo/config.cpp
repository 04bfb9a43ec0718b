// Parsing the servo section of a scenario.
#include "vsing/servo/config.h"

#include <cmath>

#include "vsing/config/schema_yaml.h"
#include "vsing/core/format_number.h"
#include "vsing/config/scenario.h"
#include "vsing/singular/singular_set.h"

namespace vsing::servo {

namespace {

// The keys of a simulation mapping that the schema declares custom: the start and desired poses.
void parse_poses(const YamlSection& s, const Scenario& sc, SimConfig& sim, Pose& start, bool& has_start, bool& has_desired) {
  if (auto st = s.optional_child("start")) {
    start = parse_pose_section(*st, sc, "start");
    has_start = true;
  }
  if (auto de = s.optional_child("desired")) {
    sim.w_T_desired = parse_pose_section(*de, sc, "desired");
    has_desired = true;
  }
}

}  // namespace

ControllerConfig parse_controller(const YamlSection& s, const Scenario& sc, const Vec3& w_desired_centre) {
  ControllerConfig c;
  config::read_yaml(s, c);
  // The custom keys: the position goal and the priorities.
  if (auto p = s.optional_child("position")) {
    if (!p->has("goal")) p->fail("goal", "missing field (a point [x, y, z] or 'desired')");
    const YamlSection g = p->child("goal");
    if (g.is_scalar()) {
      if (g.as_string() != "desired") g.fail("expected a point [x, y, z] or 'desired', found '" + g.as_string() + "'");
      c.position.goal = w_desired_centre;
    } else {
      c.position.goal = g.as_vec3();
    }
  }
  if (auto pr = s.optional_child("priorities")) {
    c.priorities.clear();
    for (const auto& it : pr->items()) {
      const std::string t = it.as_string();
      if (t != "visual" && t != "active_vision" && t != "position" && t != "regularization")
        it.fail("unknown task '" + t + "': expected visual, active_vision, position or regularization");
      c.priorities.push_back(t);
    }
  }
  if (c.fov.enabled && !sc.camera) s.fail("fov", "the fov constraint needs the scenario's camera intrinsics (camera:)");
  s.check([&] { c.check(); });
  return c;
}

ServoPlan parse_servo_plan(const Scenario& sc) {
  ServoPlan plan;
  const auto sec = sc.section("servo");
  if (!sec) return plan;
  ServoSection base;
  base.sim.points = sc.points;
  base.sim.s = sc.noise.information_diagonal();
  base.sim.camera = sc.camera;
  config::read_yaml(*sec, base);
  // The singular set, once for every experiment and variant (exact for n >= 4: milliseconds).
  try {
    base.sim.singular = singular::singular_locus(sc.points);
  } catch (const GeometryError& e) {
    sec->fail(std::string("the object points have no singular set to measure runs against: ") + e.what());
  }
  Pose base_start;
  bool has_start = false, has_desired = false;
  parse_poses(*sec, sc, base.sim, base_start, has_start, has_desired);
  for (const auto& e : sec->child("experiments").items()) {
    Experiment ex;
    ex.sim = base.sim;
    ex.w_T_start = base_start;
    config::read_yaml(e, ex);
    if (!e.has("name")) e.fail("name", "missing field");
    for (char ch : ex.name)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'))
        e.fail("name", "expected letters, digits, '_' or '-', found '" + ex.name + "'");
    if (ex.name.empty()) e.fail("name", "expected letters, digits, '_' or '-', found ''");
    for (const auto& other : plan.experiments)
      if (other.name == ex.name) e.fail("name", "duplicate experiment name '" + ex.name + "'");
    bool hs = has_start, hd = has_desired;
    parse_poses(e, sc, ex.sim, ex.w_T_start, hs, hd);
    if (!hs) e.fail("start", "missing field (in the experiment or the servo section)");
    if (!hd) e.fail("desired", "missing field (in the experiment or the servo section)");
    ex.sim.controller = parse_controller(e.child("controller"), sc, ex.sim.w_T_desired.w_c);
    ex.sim.controller.name = ex.name;
    if (ex.variants && !ex.sim.controller.active_vision.enabled)
      e.fail("variants", "variants vary the active-vision task: the controller has none");
    e.check([&] { ex.sim.check(); });  // what the keys do not say alone (duration / dt <= 1e7), at the experiment
    plan.experiments.push_back(std::move(ex));
  }
  return plan;
}

std::vector<ControllerConfig> active_vision_variants(const ControllerConfig& base) {
  std::vector<ControllerConfig> out;
  for (MetricKind m : {MetricKind::Trace, MetricKind::Det, MetricKind::LogDet, MetricKind::LambdaMin, MetricKind::SoftMin})
    for (MetricDerivative d : {MetricDerivative::DepthHeld, MetricDerivative::Full})
      for (MetricNormalization nz : {MetricNormalization::Proportional, MetricNormalization::LogRate}) {
        ControllerConfig c = base;
        c.active_vision.enabled = true;
        c.active_vision.spec.metric.kind = m;
        c.active_vision.spec.derivative = d;
        c.active_vision.spec.normalization = nz;
        c.name = to_string(m) + "/" + to_string(d) + "/" + to_string(nz);
        out.push_back(c);
      }
  return out;
}

}  // namespace vsing::servo
