// Writing a campaign's outputs.
#include "vsing/validate/outputs.h"

#include "vsing/io/atomic_file.h"
#include "vsing/io/manifest.h"
#include "vsing/validate/outputs_json.h"
#include "vsing/validate/campaign.h"

namespace vsing::validate {

Explorations explore(const Campaign& c, const ProbeOptions& o, int shard, int shards) {
  Explorations ex;
  ex.frontier = bisect_frontiers(c, o, shard, shards);
  ProbeOptions so = o;
  so.compute = true;  // shards do not run searches, so a merge does (reusing any probe in the cache)
  if (shards == 1)
    for (const auto& s : c.searches) ex.searches.push_back(run_search(c, s, so));
  return ex;
}

CampaignOutputs write_campaign_outputs(const Campaign& c, const EngineResult& r, const std::vector<PoseCheckPoint>& pc,
                                       const std::filesystem::path& dir, int threads, const Explorations* ex) {
  CampaignOutputs o;
  ensure_writable_dir(dir);
  write_json_atomic(dir / "campaign.json", campaign_json(c));
  o.files.push_back({"campaign.json", "json", "validate: the resolved campaign (region, controllers, settings)"});
  write_file_atomic(dir / "runs.csv", records_csv(c, r.records));
  o.files.push_back({"runs.csv", "csv", "validate: one record per run (controller, start, outcome, crossings, peaks)"});
  const auto stats = aggregate(c, r.records, threads);
  write_json_atomic(dir / "aggregate.json", aggregate_json(c, stats));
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
  }
  if (c.frontier.bisect && ex) {
    write_file_atomic(dir / "frontier.csv", bisect_csv(ex->frontier, c.frontier));
    write_json_atomic(dir / "frontier.json", bisect_json(ex->frontier, c.frontier));
    write_file_atomic(dir / "frontier.md", "# Frontier: where " + c.frontier.axis + " starts to avoid the cylinder and succeed\n\n" +
                                               bisect_markdown(ex->frontier, c.frontier));
    o.files.push_back({"frontier.csv", "csv", "validate: per combination, the bracket of " + c.frontier.axis + " (bisection) with the rates at both ends"});
    o.files.push_back({"frontier.json", "json", "validate: the frontier bisections with every probe"});
    o.files.push_back({"frontier.md", "md", "validate: the frontier bisections (Markdown)"});
  } else if (!c.grids.empty()) {
    write_file_atomic(dir / "frontier.csv", frontier_csv(front, c.frontier));
    write_json_atomic(dir / "frontier.json", frontier_json(front, c.frontier));
    write_file_atomic(dir / "frontier.md", "# Frontier: the smallest " + c.frontier.axis + " that avoids the cylinder and succeeds\n\n" +
                                               frontier_markdown(front, c.frontier) +
                                               "\nRates are point estimates over the campaign's starts (grid.csv has the 95 % intervals).\n");
    o.files.push_back({"frontier.csv", "csv", "validate: per categorical combination, the smallest " + c.frontier.axis + " reaching the avoidance and success rates"});
    o.files.push_back({"frontier.json", "json", "validate: the frontier table"});
    o.files.push_back({"frontier.md", "md", "validate: the frontier table (Markdown)"});
  }
  if (ex && !c.searches.empty()) {
    write_file_atomic(dir / "search.csv", search_csv(c.searches, ex->searches));
    write_json_atomic(dir / "search.json", search_json(c.searches, ex->searches));
    write_file_atomic(dir / "search.md", "# Searches over controller parameters\n\n" + search_markdown(c.searches, ex->searches));
    o.files.push_back({"search.csv", "csv", "validate: every evaluation of every search (parameters, rates with intervals, surrogate)"});
    o.files.push_back({"search.json", "json", "validate: the searches: spec, best setting with its rates, NLopt status"});
    o.files.push_back({"search.md", "md", "validate: the searches' best settings (Markdown)"});
  }
  CampaignSummary& s = o.summary;
  if (ex) {
    s.bisect = ex->frontier;
    s.search_specs = c.searches;
    s.searches = ex->searches;
  }
  if (c.pose_check.enabled) {
    write_file_atomic(dir / "pose_check.csv", pose_check_csv(c, pc));
    s.pose_check = pose_check_summary(pc);
    write_json_atomic(dir / "pose_check.json", to_json(*s.pose_check));
    o.files.push_back({"pose_check.csv", "csv", "validate: Monte Carlo pose estimation vs the Cramer-Rao bound along trajectories"});
    o.files.push_back({"pose_check.json", "json", "validate: where the Cramer-Rao bound holds, by distance band"});
  }
  s.runs = c.runs();
  s.starts = c.count;
  s.controllers = c.controllers.size();
  s.steps = r.total_steps;
  s.cloud_points = r.cloud.size();
  for (std::size_t k = 0; k < stats.size(); ++k)
    if (c.controllers[k].grid < 0) s.per_controller.push_back(stats[k]);
  if (!c.grids.empty()) {
    long cells = 0;
    for (const auto& g : c.grids) cells += g.cells;
    s.grid_cells = cells;
    s.frontier_spec = c.frontier;
    s.frontier = front;
  }
  return o;
}

}  // namespace vsing::validate
