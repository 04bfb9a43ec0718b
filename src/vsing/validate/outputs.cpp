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
  // Grid cells are listed under their grid (the per-controller figures draw the other controllers).
  for (const auto& nc : c.controllers)
    if (nc.grid < 0) j["controllers"].push_back({{"name", nc.name}, {"config", servo::controller_json(nc.config)}});
  if (!j.contains("controllers")) j["controllers"] = nlohmann::json::array();
  for (const auto& g : c.grids) {
    nlohmann::json jg = {{"name", g.name}, {"cells", g.cells}};
    for (const auto& a : g.axes) {
      nlohmann::json ja = {{"path", a.path}, {"kind", a.kind == AxisKind::Numeric ? "numeric" : "categorical"}};
      if (a.kind == AxisKind::Numeric) ja["values"] = a.numbers;
      else ja["values"] = a.labels;
      jg["axes"].push_back(ja);
    }
    for (long k = 0; k < g.cells; ++k) {
      const auto& nc = c.controllers[static_cast<std::size_t>(g.first + k)];
      jg["cell_controllers"].push_back({{"name", nc.name}, {"config", servo::controller_json(nc.config)}});
    }
    j["grids"].push_back(jg);
  }
  j["frontier"] = {{"axis", c.frontier.axis}, {"min_avoidance", c.frontier.min_avoidance}, {"min_success", c.frontier.min_success}};
  return j;
}

CampaignOutputs write_campaign_outputs(const Campaign& c, const EngineResult& r, const std::vector<PoseCheckPoint>& pc,
                                       const std::filesystem::path& dir, int threads) {
  CampaignOutputs o;
  ensure_writable_dir(dir);
  write_json_atomic(dir / "campaign.json", campaign_json(c));
  o.files.push_back({"campaign.json", "json", "validate: the resolved campaign (region, controllers, settings)"});
  write_file_atomic(dir / "runs.csv", records_csv(c, r.records));
  o.files.push_back({"runs.csv", "csv", "validate: one record per run (controller, start, outcome, crossings, peaks)"});
  const auto stats = aggregate(c, r.records, threads);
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
  std::vector<FrontierRow> front;
  if (!c.grids.empty()) {
    write_file_atomic(dir / "grid.csv", grid_csv(c.grids, stats));
    o.files.push_back({"grid.csv", "csv", "validate: one row per grid cell (parameters, rates with 95% intervals, peaks, convergence time)"});
    front = frontier(c.grids, stats, c.frontier);
    write_file_atomic(dir / "frontier.csv", frontier_csv(front, c.frontier));
    write_json_atomic(dir / "frontier.json", frontier_json(front, c.frontier));
    write_file_atomic(dir / "frontier.md", "# Frontier: the smallest " + c.frontier.axis + " that avoids the cylinder and succeeds\n\n" +
                                               frontier_markdown(front, c.frontier) +
                                               "\nRates are point estimates over the campaign's starts (grid.csv has the 95 % intervals).\n");
    o.files.push_back({"frontier.csv", "csv", "validate: per categorical combination, the smallest " + c.frontier.axis + " reaching the avoidance and success rates"});
    o.files.push_back({"frontier.json", "json", "validate: the frontier table"});
    o.files.push_back({"frontier.md", "md", "validate: the frontier table (Markdown)"});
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
  for (std::size_t k = 0; k < stats.size(); ++k) {
    if (c.controllers[k].grid >= 0) continue;  // grid cells: grid.csv and the frontier below
    const auto& st = stats[k];
    s["per_controller"][st.name] = {{"success_rate", st.success.value},
                                    {"success_ci95", {st.success.lo, st.success.hi}},
                                    {"avoidance_rate", st.avoidance.value},
                                    {"avoidance_ci95", {st.avoidance.lo, st.avoidance.hi}},
                                    {"other_solution_rate", st.other_solution},
                                    {"median_peak_v_classical", st.median_peak_v_classical.value},
                                    {"p95_peak_v_classical", st.p95_peak_v_classical.value}};
  }
  if (!c.grids.empty()) {
    long cells = 0;
    for (const auto& g : c.grids) cells += g.cells;
    s["grid_cells"] = cells;
    s["frontier"] = frontier_json(front, c.frontier);
  }
  if (!pcs.is_null()) s["pose_check"] = pcs;
  o.summary = s;
  return o;
}

}  // namespace vsing::validate
