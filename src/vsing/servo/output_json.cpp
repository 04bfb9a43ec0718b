// Writers of a servo run's JSON (summary.json and the pieces campaigns nest).
#include "vsing/servo/output_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "vsing/config/schema_json.h"

namespace vsing::servo {

namespace {
nlohmann::json pose_json(const Pose& p) {
  const auto q = p.quaternion();
  return {{"centre", {p.w_c.x(), p.w_c.y(), p.w_c.z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}
}  // namespace

nlohmann::json summary_json(const Summary& s) {
  nlohmann::json j = config::to_json(s);  // Summary::schema's fields; the custom ones below
  // Without a cylinder (n != 3) the cylinder's numbers do not apply: null, not "0 crossings at distance 0,
  // avoids the cylinder". The singular set's verdict is defined for every kind (distance null for none).
  const bool cylinder = s.singular_kind == SingularLocus::Kind::Cylinder;
  const nlohmann::json na = nullptr;
  if (!cylinder) j["crossings"] = j["min_abs_distance"] = na;
  j["crossing_times"] = cylinder ? nlohmann::json(s.crossing_times) : na;
  j["avoids_cylinder"] = cylinder ? nlohmann::json(s.avoids_cylinder()) : na;
  j["singular_kind"] = to_string(s.singular_kind);
  if (!std::isfinite(s.min_singular_distance)) j["min_singular_distance"] = na;
  j["avoids_singular_set"] = s.avoids_singular_set();
  j["success"] = s.success();
  j["final_pose"] = pose_json(s.final_pose);
  return j;
}

nlohmann::json controller_json(const ControllerConfig& c) {
  nlohmann::json j = config::to_json(c);  // every key of the schema; the custom ones below
  j["name"] = c.name;
  if (c.position.enabled) j["position"]["goal"] = {c.position.goal.x(), c.position.goal.y(), c.position.goal.z()};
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
  js["sim"] = config::to_json(r.sim);
  js["summary"] = summary_json(r.summary);
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.events) ev.push_back({{"t", e.t}, {"kind", to_string(e.kind)}, {"detail", e.detail}});
  js["events"] = ev;
  if (r.variants) {
    nlohmann::json table = nlohmann::json::array();
    for (const VariantRow& v : *r.variants) {
      const Summary& s = v.summary;
      const bool cyl = s.singular_kind == SingularLocus::Kind::Cylinder;
      table.push_back({{"variant", v.variant},
                       {"metric", to_string(v.spec.metric.kind)},
                       {"derivative", to_string(v.spec.derivative)},
                       {"normalization", to_string(v.spec.normalization)},
                       {"crossings", cyl ? nlohmann::json(s.crossings) : nlohmann::json(nullptr)},
                       {"converged", s.converged},
                       {"at_desired_pose", s.at_desired_pose},
                       {"behind_camera", s.behind_camera},
                       {"avoids_cylinder", cyl ? nlohmann::json(s.avoids_cylinder()) : nlohmann::json(nullptr)},
                       {"avoids_singular_set", s.avoids_singular_set()},
                       {"success", s.success()},
                       {"min_abs_distance", cyl ? nlohmann::json(s.min_abs_distance) : nlohmann::json(nullptr)},
                       {"min_singular_distance", std::isfinite(s.min_singular_distance) ? nlohmann::json(s.min_singular_distance) : nlohmann::json(nullptr)},
                       {"min_sigma_min", s.min_sigma_min},
                       {"min_sigma_ratio", s.min_sigma_ratio},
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
