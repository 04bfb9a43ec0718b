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
      << format_double(s.av_metric) << ',' << format_double(s.av_weight) << ',' << s.solve_status << '\n';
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
  j["visual"] = {{"weight", c.vs_weight}, {"gain", c.vs_gain}, {"interaction", to_string(c.vs_interaction)}};
  if (c.active_vision) {
    j["active_vision"] = {{"weight", c.av_weight},
                          {"gain", c.av_gain},
                          {"metric", to_string(c.av.metric.kind)},
                          {"softmin_tau", c.av.metric.softmin_tau},
                          {"derivative", to_string(c.av.derivative)},
                          {"normalization", to_string(c.av.normalization)}};
    if (c.av_adaptive.enabled)
      j["active_vision"]["adaptive"] = {{"on", c.av_adaptive.on},
                                        {"threshold", c.av_adaptive.threshold},
                                        {"power", c.av_adaptive.power},
                                        {"max_factor", c.av_adaptive.max_factor}};
  }
  if (c.position)
    j["position"] = {{"weight", c.pos_weight}, {"gain", c.pos_gain}, {"goal", {c.pos_goal.x(), c.pos_goal.y(), c.pos_goal.z()}}};
  j["regularization"] = c.regularization;
  if (c.v_max_linear) j["velocity_bounds"]["linear"] = *c.v_max_linear;
  if (c.v_max_angular) j["velocity_bounds"]["angular"] = *c.v_max_angular;
  if (c.fov) j["fov"] = {{"margin_px", c.fov_margin_px}, {"gain", c.fov_gain}};
  if (c.lambda_min_constraint) j["lambda_min"] = {{"epsilon", c.lambda_min_eps}, {"gain", c.lambda_min_gain}};
  if (c.kind == ControllerKind::Hierarchical) j["priorities"] = c.priorities;
  return j;
}

nlohmann::json events_json(const Trajectory& tr) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : tr.events) a.push_back({{"t", e.t}, {"kind", e.kind}, {"detail", e.detail}});
  return a;
}

}  // namespace vsing::servo
