// Writing a campaign's outputs.
#include "vsing/validate/outputs.h"

#include "vsing/io/atomic_file.h"
#include "vsing/io/manifest.h"
#include "vsing/servo/output.h"

namespace vsing::validate {

nlohmann::json campaign_json(const Campaign& c) {
  nlohmann::json j;
  j["count"] = c.count;
  j["seed"] = c.seed;
  j["runs"] = c.runs();
  const auto& r = c.region;
  if (r.kind == RegionKind::Box) {
    j["region"] = {{"kind", "box"}, {"min", {r.lo.x(), r.lo.y(), r.lo.z()}}, {"max", {r.hi.x(), r.hi.y(), r.hi.z()}}};
  } else if (r.kind == RegionKind::Shell) {
    j["region"] = {{"kind", "shell"},
                   {"distance", {r.d_lo, r.d_hi}},
                   {"height", {r.h_lo, r.h_hi}},
                   {"azimuth_deg", {r.az_lo * 180 / M_PI, r.az_hi * 180 / M_PI}}};
  } else {
    j["region"] = {{"kind", "list"}, {"poses", r.poses.size()}};
  }
  j["orientation"] = {{"look_at", {c.orientation.target.x(), c.orientation.target.y(), c.orientation.target.z()}},
                      {"jitter_deg", c.orientation.jitter_rad * 180 / M_PI}};
  const Pose& D = c.sim.w_T_desired;
  j["desired_centre"] = {D.w_c.x(), D.w_c.y(), D.w_c.z()};
  j["cylinder"] = {{"center", {c.cylinder.center.x(), c.cylinder.center.y(), c.cylinder.center.z()}},
                   {"axis", {c.cylinder.axis.x(), c.cylinder.axis.y(), c.cylinder.axis.z()}},
                   {"radius", c.cylinder.radius}};
  for (const auto& p : c.sim.points) j["points"].push_back({p.x(), p.y(), p.z()});
  j["dt"] = c.sim.dt;
  j["duration"] = c.sim.duration;
  j["convergence_threshold"] = c.sim.convergence_threshold;
  j["block_size"] = c.block_size;
  j["cloud_stride"] = c.cloud_stride;
  j["bootstrap"] = c.bootstrap;
  j["pose_check"] = {{"enabled", c.pose_check.enabled}, {"runs", c.pose_check.runs},
                     {"controllers", c.pose_check.controllers}, {"samples", c.pose_check.samples},
                     {"stride", c.pose_check.stride}, {"sigma", c.pose_check.sigma},
                     {"iterations", c.pose_check.iterations}};
  for (const auto& nc : c.controllers) j["controllers"].push_back({{"name", nc.name}, {"config", servo::controller_json(nc.config)}});
  return j;
}

CampaignOutputs write_campaign_outputs(const Campaign& c, const EngineResult& r, const std::vector<PoseCheckPoint>& pc,
                                       const std::filesystem::path& dir) {
  CampaignOutputs o;
  ensure_writable_dir(dir);
  write_json_atomic(dir / "campaign.json", campaign_json(c));
  o.files.push_back({"campaign.json", "json", "validate: the resolved campaign (region, controllers, settings)"});
  write_file_atomic(dir / "runs.csv", records_csv(c, r.records));
  o.files.push_back({"runs.csv", "csv", "validate: one record per run (controller, start, outcome, crossings, peaks)"});
  const auto stats = aggregate(c, r.records);
  const nlohmann::json agg = aggregate_json(c, stats);
  write_json_atomic(dir / "aggregate.json", agg);
  write_file_atomic(dir / "aggregate.md", "# Validation campaign: " + std::to_string(c.count) + " starts x " +
                                              std::to_string(c.controllers.size()) + " controllers\n\n" +
                                              aggregate_markdown(stats));
  o.files.push_back({"aggregate.json", "json", "validate: per-controller rates and quantiles with bootstrap CIs"});
  o.files.push_back({"aggregate.md", "md", "validate: the aggregate table"});
  if (c.cloud_stride > 0) {
    write_pcd(dir / "trajectories.pcd", r.cloud);
    write_ply(dir / "trajectories.ply", r.cloud);
    o.files.push_back({"trajectories.pcd", "pcd", "validate: every trajectory's camera centres (run, controller, t, sigma_min, distance)"});
    o.files.push_back({"trajectories.ply", "ply", "validate: every trajectory's camera centres (run, controller, t, sigma_min, distance)"});
  }
  nlohmann::json pcs;
  if (c.pose_check.enabled) {
    write_file_atomic(dir / "pose_check.csv", pose_check_csv(c, pc));
    pcs = pose_check_summary(pc);
    write_json_atomic(dir / "pose_check.json", pcs);
    o.files.push_back({"pose_check.csv", "csv", "validate: Monte Carlo pose estimation vs the Cramer-Rao bound along trajectories"});
    o.files.push_back({"pose_check.json", "json", "validate: where the Cramer-Rao bound holds, by distance band"});
  }
  nlohmann::json s;
  s["runs"] = c.runs();
  s["starts"] = c.count;
  s["controllers"] = c.controllers.size();
  s["steps"] = r.total_steps;
  s["cloud_points"] = r.cloud.size();
  for (const auto& st : stats)
    s["per_controller"][st.name] = {{"success_rate", st.success.value},
                                    {"success_ci95", {st.success.lo, st.success.hi}},
                                    {"avoidance_rate", st.avoidance.value},
                                    {"avoidance_ci95", {st.avoidance.lo, st.avoidance.hi}},
                                    {"other_solution_rate", st.other_solution},
                                    {"median_peak_v_classical", st.median_peak_v_classical.value},
                                    {"p95_peak_v_classical", st.p95_peak_v_classical.value}};
  if (!pcs.is_null()) s["pose_check"] = pcs;
  o.summary = s;
  return o;
}

}  // namespace vsing::validate
