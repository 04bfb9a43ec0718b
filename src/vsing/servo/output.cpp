// Writers of servo runs.
#include "vsing/servo/output.h"

#include "vsing/io/atomic_file.h"
#include "vsing/io/csv.h"

namespace vsing::servo {

void write_steps_csv(const std::filesystem::path& file, const Trajectory& tr) {
  AtomicFile f(file);
  auto& o = f.stream();
  const int n = tr.steps.empty() ? 0 : static_cast<int>(tr.steps[0].xy.size() / 2);
  o << "t,cx,cy,cz,qw,qx,qy,qz";
  for (int i = 1; i <= n; ++i) o << ",x" << i << ",y" << i;
  for (int i = 1; i <= n; ++i) o << ",e_x" << i << ",e_y" << i;
  o << ",e_norm,vx,vy,vz,wx,wy,wz,vc_x,vc_y,vc_z,vc_wx,vc_wy,vc_wz,vc_norm,v_norm,sigma_min,det_L,trace_F,det_F,"
       "lambda_min_F,cyl_distance,av_metric,av_weight,solve_status\n";
  for (const auto& s : tr.steps) {
    const auto q = s.w_T_c.quaternion();
    o << format_double(s.t);
    for (int i = 0; i < 3; ++i) o << ',' << format_double(s.w_T_c.w_c[i]);
    o << ',' << format_double(q.w()) << ',' << format_double(q.x()) << ',' << format_double(q.y()) << ','
      << format_double(q.z());
    for (int i = 0; i < s.xy.size(); ++i) o << ',' << format_double(s.xy[i]);
    for (int i = 0; i < s.e.size(); ++i) o << ',' << format_double(s.e[i]);
    o << ',' << format_double(s.e_norm);
    for (int i = 0; i < 6; ++i) o << ',' << format_double(s.v[i]);
    for (int i = 0; i < 6; ++i) o << ',' << format_double(s.v_classical[i]);
    o << ',' << format_double(s.v_classical.norm()) << ',' << format_double(s.v.norm()) << ','
      << format_double(s.sigma_min) << ',' << format_double(s.det_L) << ',' << format_double(s.trace_F) << ','
      << format_double(s.det_F) << ',' << format_double(s.lambda_min_F) << ',' << format_double(s.cyl_distance) << ','
      << format_double(s.av_metric) << ',' << format_double(s.av_weight) << ',' << static_cast<int>(s.solve_status) << '\n';
  }
  f.commit();
}

void write_tum(const std::filesystem::path& file, const Trajectory& tr) {
  AtomicFile f(file);
  auto& o = f.stream();
  o << "# t tx ty tz qx qy qz qw (camera centre and w_R_c, world frame = object points)\n";
  for (const auto& s : tr.steps) {
    const auto q = s.w_T_c.quaternion();
    o << format_double(s.t) << ' ' << format_double(s.w_T_c.w_c.x()) << ' ' << format_double(s.w_T_c.w_c.y()) << ' '
      << format_double(s.w_T_c.w_c.z()) << ' ' << format_double(q.x()) << ' ' << format_double(q.y()) << ' '
      << format_double(q.z()) << ' ' << format_double(q.w()) << '\n';
  }
  f.commit();
}

PointCloud trajectory_cloud(const Trajectory& tr) {
  PointCloud c;
  c.field_names = {"t", "e_norm", "v_norm", "vc_norm", "sigma_min", "trace_F", "det_F", "lambda_min_F", "cyl_distance"};
  c.reserve(tr.steps.size());
  for (const auto& s : tr.steps) {
    const double vals[] = {s.t,       s.e_norm,  s.v.norm(),     s.v_classical.norm(), s.sigma_min,
                           s.trace_F, s.det_F,   s.lambda_min_F, s.cyl_distance};
    c.add(s.w_T_c.w_c, vals);
  }
  return c;
}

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
  j["crossings"] = s.crossings;
  j["crossing_times"] = s.crossing_times;
  j["min_abs_distance"] = s.min_abs_distance;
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
  j["avoids_cylinder"] = s.avoids_cylinder();
  j["success"] = s.success();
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

int ExperimentReport::variants_avoiding() const {
  int n = 0;
  if (variants)
    for (const auto& v : *variants) n += v.summary.avoids_cylinder();
  return n;
}

int ExperimentReport::variants_succeeding() const {
  int n = 0;
  if (variants)
    for (const auto& v : *variants) n += v.summary.success();
  return n;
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
                       {"crossings", s.crossings},
                       {"converged", s.converged},
                       {"at_desired_pose", s.at_desired_pose},
                       {"behind_camera", s.behind_camera},
                       {"avoids_cylinder", s.avoids_cylinder()},
                       {"success", s.success()},
                       {"min_abs_distance", s.min_abs_distance},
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
