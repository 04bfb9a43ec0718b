// Writers of a servo run's JSON (summary.json and the pieces campaigns nest).
#include "vsing/servo/output_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace vsing::servo {

namespace {
nlohmann::json pose_json(const Pose& p) {
  const auto q = p.quaternion();
  return {{"centre", {p.w_c.x(), p.w_c.y(), p.w_c.z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}
}  // namespace

nlohmann::json summary_json(const Summary& s) {
  nlohmann::json j;
  j["converged"] = s.converged;
  j["convergence_time"] = s.convergence_time;
  j["final_error"] = s.final_error;
  j["final_error_max"] = s.final_error_max;
  j["steps"] = s.steps;
  // Without a cylinder (n != 3; SummaryBuilder leaves the distance NaN) the cylinder's numbers do not apply:
  // null, not "0 crossings at distance 0, avoids the cylinder".
  const nlohmann::json na = nullptr;
  j["crossings"] = !std::isnan(s.min_abs_distance) ? nlohmann::json(s.crossings) : na;
  j["crossing_times"] = !std::isnan(s.min_abs_distance) ? nlohmann::json(s.crossing_times) : na;
  j["min_abs_distance"] = !std::isnan(s.min_abs_distance) ? nlohmann::json(s.min_abs_distance) : na;
  j["min_sigma_min"] = s.min_sigma_min;
  j["peak_v_classical"] = s.peak_v_classical;
  j["peak_v"] = s.peak_v;
  j["fov_exits"] = s.fov_exits;
  j["behind_camera"] = s.behind_camera;
  j["nonfinite"] = s.nonfinite;
  j["infeasible_steps"] = s.infeasible_steps;
  j["failed_steps"] = s.failed_steps;
  j["av_degenerate_steps"] = s.av_degenerate_steps;
  j["p3p_solutions"] = s.p3p_solutions;
  j["final_solution"] = s.final_solution;
  j["desired_solution"] = s.desired_solution;
  j["at_desired_pose"] = s.at_desired_pose;
  j["final_position_error"] = s.final_position_error;
  j["avoids_cylinder"] = !std::isnan(s.min_abs_distance) ? nlohmann::json(s.avoids_cylinder()) : na;
  j["success"] = !std::isnan(s.min_abs_distance) ? nlohmann::json(s.success()) : na;
  j["final_pose"] = pose_json(s.final_pose);
  return j;
}

nlohmann::json controller_json(const ControllerConfig& c) {
  nlohmann::json j;
  j["name"] = c.name;
  j["kind"] = to_string(c.kind);
  j["visual"] = {{"weight", c.visual.weight}, {"gain", c.visual.gain}, {"interaction", to_string(c.visual.interaction)}};
  if (c.active_vision.enabled) {
    const ActiveVisionOptions& a = c.active_vision;
    j["active_vision"] = {{"weight", a.weight},
                          {"gain", a.gain},
                          {"metric", to_string(a.spec.metric.kind)},
                          {"softmin_tau", a.spec.metric.softmin_tau},
                          {"derivative", to_string(a.spec.derivative)},
                          {"normalization", to_string(a.spec.normalization)}};
    if (a.adaptive.enabled)
      j["active_vision"]["adaptive"] = {{"on", to_string(a.adaptive.on)},
                                        {"threshold", a.adaptive.threshold},
                                        {"power", a.adaptive.power},
                                        {"max_factor", a.adaptive.max_factor}};
  }
  if (c.position.enabled)
    j["position"] = {{"weight", c.position.weight},
                     {"gain", c.position.gain},
                     {"goal", {c.position.goal.x(), c.position.goal.y(), c.position.goal.z()}}};
  j["regularization"] = c.regularization;
  if (c.velocity_bounds.linear) j["velocity_bounds"]["linear"] = *c.velocity_bounds.linear;
  if (c.velocity_bounds.angular) j["velocity_bounds"]["angular"] = *c.velocity_bounds.angular;
  if (c.fov.enabled) j["fov"] = {{"margin_px", c.fov.margin_px}, {"gain", c.fov.gain}};
  if (c.lambda_min.enabled) j["lambda_min"] = {{"epsilon", c.lambda_min.epsilon}, {"gain", c.lambda_min.gain}};
  if (c.kind == ControllerKind::Hierarchical) j["priorities"] = c.priorities;
  return j;
}

nlohmann::json events_json(const Trajectory& tr) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : tr.events) a.push_back({{"t", e.t}, {"kind", to_string(e.kind)}, {"detail", e.detail}});
  return a;
}

nlohmann::json experiment_json(const ExperimentReport& r) {
  nlohmann::json js;
  js["experiment"] = r.experiment;
  js["description"] = r.description;
  js["controller"] = controller_json(r.controller);
  js["sim"] = {{"dt", r.sim.dt},
               {"duration", r.sim.duration},
               {"convergence_threshold", r.sim.convergence_threshold},
               {"image_sigma", r.sim.noise.image_sigma},
               {"depth_bias", r.sim.noise.depth_bias},
               {"depth_sigma", r.sim.noise.depth_sigma},
               {"seed", r.sim.noise.seed}};
  js["summary"] = summary_json(r.summary);
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.events) ev.push_back({{"t", e.t}, {"kind", to_string(e.kind)}, {"detail", e.detail}});
  js["events"] = ev;
  if (r.variants) {
    nlohmann::json table = nlohmann::json::array();
    for (const VariantRow& v : *r.variants) {
      const Summary& s = v.summary;
      table.push_back({{"variant", v.variant},
                       {"metric", to_string(v.spec.metric.kind)},
                       {"derivative", to_string(v.spec.derivative)},
                       {"normalization", to_string(v.spec.normalization)},
                       {"crossings", !std::isnan(s.min_abs_distance) ? nlohmann::json(s.crossings) : nlohmann::json(nullptr)},
                       {"converged", s.converged},
                       {"at_desired_pose", s.at_desired_pose},
                       {"behind_camera", s.behind_camera},
                       {"avoids_cylinder", !std::isnan(s.min_abs_distance) ? nlohmann::json(s.avoids_cylinder()) : nlohmann::json(nullptr)},
                       {"success", !std::isnan(s.min_abs_distance) ? nlohmann::json(s.success()) : nlohmann::json(nullptr)},
                       {"min_abs_distance", !std::isnan(s.min_abs_distance) ? nlohmann::json(s.min_abs_distance) : nlohmann::json(nullptr)},
                       {"min_sigma_min", s.min_sigma_min},
                       {"peak_v_classical", s.peak_v_classical},
                       {"peak_v", s.peak_v},
                       {"final_error", s.final_error},
                       {"nonfinite", s.nonfinite}});
    }
    js["variants"] = table;
    js["variants_avoiding"] = r.variants_avoiding();
    js["variants_succeeding"] = r.variants_succeeding();
  }
  return js;
}

}  // namespace vsing::servo
