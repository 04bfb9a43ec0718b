// Parsing the servo section of a scenario.
#include "vsing/servo/config.h"

#include <cmath>

#include "vsing/core/format_number.h"
#include "vsing/config/scenario.h"

namespace vsing::servo {

namespace {
// The largest noise a simulation accepts, checked here at its key (with its line) and again by
// SimConfig::check (simulate.cpp, the same numbers): image σ in normalized units (1 is a 45° angular error
// already; 1e300 made the measured L infinite and v = 0 at every step) and the relative depth σ (above 1 most
// depth estimates would be negative).
constexpr double kMaxImageSigma = 1.0, kMaxDepthSigma = 1.0;

template <class F>
auto with_field(const YamlSection& s, const std::string& key, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    s.fail(key, e.what());
  }
}

void parse_noise(const YamlSection& s, SimNoise& n) {
  s.allow_only({"image_sigma", "depth_bias", "depth_sigma", "seed"});
  n.image_sigma = s.positive("image_sigma", n.image_sigma, true);
  // Normalized image units: σ = 1 is already a 45° angular error on every point; beyond it the noise is no
  // measurement (1e300 made the measured L infinite and the controller's v = 0 at every step).
  if (n.image_sigma > kMaxImageSigma)
    s.fail("image_sigma", "expected a number in [0, " + format_number(kMaxImageSigma) + "] (normalized image units), found " +
                              format_number(n.image_sigma));
  n.depth_bias = s.number("depth_bias", n.depth_bias);
  if (!(n.depth_bias > -1)) s.fail("depth_bias", "expected a relative depth error > -1");
  n.depth_sigma = s.positive("depth_sigma", n.depth_sigma, true);
  if (n.depth_sigma > kMaxDepthSigma)  // a relative error: above 1 most depth estimates would be negative
    s.fail("depth_sigma", "expected a relative depth error in [0, " + format_number(kMaxDepthSigma) + "], found " +
                              format_number(n.depth_sigma));
  const long seed = s.integer("seed", static_cast<long>(n.seed));
  if (seed < 0) s.fail("seed", "expected an integer >= 0");
  n.seed = static_cast<std::uint64_t>(seed);
}

// The simulation keys shared by the section and each experiment (an experiment overrides the section).
void parse_sim_keys(const YamlSection& s, const Scenario& sc, SimConfig& sim, Pose& start, bool& has_start,
                    bool& has_desired) {
  if (s.has("dt")) sim.dt = s.positive("dt", sim.dt);
  if (s.has("duration")) sim.duration = s.positive("duration", sim.duration);
  if (s.has("convergence_threshold")) sim.convergence_threshold = s.positive("convergence_threshold", 1e-4);
  sim.stop_at_convergence = s.boolean("stop_at_convergence", sim.stop_at_convergence);
  if (s.has("classical_gain")) sim.classical_gain = s.positive("classical_gain", 1.0);
  if (auto nz = s.optional_child("noise")) parse_noise(*nz, sim.noise);
  if (auto st = s.optional_child("start")) {
    start = parse_pose_section(*st, sc, "start");
    has_start = true;
  }
  if (auto de = s.optional_child("desired")) {
    sim.w_T_desired = parse_pose_section(*de, sc, "desired");
    has_desired = true;
  }
}

const std::vector<std::string> kSimKeys = {"dt", "duration", "convergence_threshold", "stop_at_convergence",
                                           "classical_gain", "noise", "start", "desired"};
}  // namespace

ControllerConfig parse_controller(const YamlSection& s, const Scenario& sc, const Vec3& w_desired_centre) {
  s.allow_only({"kind", "visual", "active_vision", "position", "regularization", "velocity_bounds", "fov",
                "lambda_min", "priorities"});
  ControllerConfig c;
  c.kind = with_field(s, "kind", [&] { return parse_controller_kind(s.string("kind", "weighted")); });
  if (auto v = s.optional_child("visual")) {
    v->allow_only({"weight", "gain", "interaction"});
    c.visual.weight = v->positive("weight", c.visual.weight, true);
    c.visual.gain = v->positive("gain", c.visual.gain, true);
    c.visual.interaction = with_field(*v, "interaction", [&] { return parse_interaction_at(v->string("interaction", "current")); });
  }
  if (auto a = s.optional_child("active_vision")) {
    a->allow_only({"enabled", "weight", "gain", "metric", "derivative", "normalization", "softmin_tau", "adaptive"});
    c.active_vision.enabled = a->boolean("enabled", true);
    c.active_vision.weight = a->positive("weight", c.active_vision.weight, true);
    c.active_vision.gain = a->positive("gain", c.active_vision.gain, true);
    c.active_vision.spec.metric.kind = with_field(*a, "metric", [&] { return parse_metric(a->string("metric", "trace")); });
    c.active_vision.spec.metric.softmin_tau = a->positive("softmin_tau", c.active_vision.spec.metric.softmin_tau);
    c.active_vision.spec.derivative = with_field(*a, "derivative", [&] { return parse_metric_derivative(a->string("derivative", "depth_held")); });
    c.active_vision.spec.normalization =
        with_field(*a, "normalization", [&] { return parse_metric_normalization(a->string("normalization", "proportional")); });
    if (auto ad = a->optional_child("adaptive")) {
      ad->allow_only({"on", "threshold", "power", "max_factor"});
      c.active_vision.adaptive.enabled = true;
      c.active_vision.adaptive.on = with_field(*ad, "on", [&] {
        return parse_adaptive_quantity(ad->string("on", to_string(c.active_vision.adaptive.on)));
      });
      c.active_vision.adaptive.threshold = ad->positive("threshold", c.active_vision.adaptive.threshold);
      c.active_vision.adaptive.power = ad->positive("power", c.active_vision.adaptive.power);
      c.active_vision.adaptive.max_factor = ad->positive("max_factor", c.active_vision.adaptive.max_factor);
      if (c.active_vision.adaptive.max_factor < 1) ad->fail("max_factor", "expected a number >= 1");
    }
  }
  if (auto p = s.optional_child("position")) {
    p->allow_only({"enabled", "weight", "gain", "goal"});
    c.position.enabled = p->boolean("enabled", true);
    c.position.weight = p->positive("weight", c.position.weight, true);
    c.position.gain = p->positive("gain", c.position.gain, true);
    if (!p->has("goal")) p->fail("goal", "missing field (a point [x, y, z] or 'desired')");
    const YamlSection g = p->child("goal");
    if (g.is_scalar()) {
      if (g.as_string() != "desired") g.fail("expected a point [x, y, z] or 'desired', found '" + g.as_string() + "'");
      c.position.goal = w_desired_centre;
    } else {
      c.position.goal = g.as_vec3();
    }
  }
  c.regularization = s.positive("regularization", c.regularization, true);
  if (auto b = s.optional_child("velocity_bounds")) {
    b->allow_only({"linear", "angular"});
    if (b->has("linear")) c.velocity_bounds.linear = b->positive("linear", 1.0);
    if (b->has("angular")) c.velocity_bounds.angular = b->positive("angular", 1.0);
  }
  if (auto f = s.optional_child("fov")) {
    f->allow_only({"margin_px", "gain"});
    if (!sc.camera) f->fail("the fov constraint needs the scenario's camera intrinsics (camera:)");
    c.fov.enabled = true;
    c.fov.margin_px = f->positive("margin_px", c.fov.margin_px, true);
    c.fov.gain = f->positive("gain", c.fov.gain);
  }
  if (auto l = s.optional_child("lambda_min")) {
    l->allow_only({"epsilon", "gain"});
    c.lambda_min.enabled = true;
    c.lambda_min.epsilon = l->positive("epsilon", c.lambda_min.epsilon, true);
    c.lambda_min.gain = l->positive("gain", c.lambda_min.gain);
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
  with_field(s, "kind", [&] {
    c.check();
    return 0;
  });
  return c;
}

ServoPlan parse_servo_plan(const Scenario& sc) {
  ServoPlan plan;
  const auto sec = sc.section("servo");
  if (!sec) return plan;
  std::vector<std::string> keys = kSimKeys;
  keys.push_back("experiments");
  sec->allow_only(keys);
  SimConfig base;
  base.points = sc.points;
  base.s = sc.noise.information_diagonal();
  base.camera = sc.camera;
  Pose base_start;
  bool has_start = false, has_desired = false;
  parse_sim_keys(*sec, sc, base, base_start, has_start, has_desired);
  for (const auto& e : sec->child("experiments").items()) {
    std::vector<std::string> ekeys = kSimKeys;
    for (const char* k : {"name", "description", "controller", "variants"}) ekeys.push_back(k);
    e.allow_only(ekeys);
    Experiment ex;
    ex.name = e.string("name");
    for (char ch : ex.name)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'))
        e.fail("name", "expected letters, digits, '_' or '-', found '" + ex.name + "'");
    for (const auto& other : plan.experiments)
      if (other.name == ex.name) e.fail("name", "duplicate experiment name '" + ex.name + "'");
    ex.description = e.string("description", "");
    ex.sim = base;
    ex.w_T_start = base_start;
    bool hs = has_start, hd = has_desired;
    parse_sim_keys(e, sc, ex.sim, ex.w_T_start, hs, hd);
    if (!hs) e.fail("start", "missing field (in the experiment or the servo section)");
    if (!hd) e.fail("desired", "missing field (in the experiment or the servo section)");
    ex.sim.controller = parse_controller(e.child("controller"), sc, ex.sim.w_T_desired.w_c);
    ex.sim.controller.name = ex.name;
    ex.variants = e.boolean("variants", false);
    if (ex.variants && !ex.sim.controller.active_vision.enabled)
      e.fail("variants", "variants vary the active-vision task: the controller has none");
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
