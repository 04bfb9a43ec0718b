// The files of a campaign: runs.csv, aggregate.{md,json}, trajectories.{pcd,ply}, pose_check.{csv,json},
// campaign.json (the resolved spec), and for grids grid.csv and frontier.{csv,json,md}. All atomic; the list comes back for the manifest,
// with the typed key numbers (their JSON and every other JSON file's: outputs_json.h).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsing/io/output_file.h"
#include "vsing/validate/aggregate.h"
#include "vsing/validate/bisect_frontier.h"
#include "vsing/validate/grid.h"
#include "vsing/validate/search.h"
#include "vsing/validate/pose_check.h"

namespace vsing::validate {

/// The key numbers of a campaign (validate_summary.json; the `validate` entry of a run's summary.json).
struct CampaignSummary {
  long runs = 0, starts = 0;
  std::size_t controllers = 0;   ///< grid cells included
  long steps = 0;                ///< simulated steps over every run
  std::size_t cloud_points = 0;  ///< trajectory cloud points written
  /// The controllers that are not grid cells, in campaign order (cells: grid.csv and the frontier).
  std::vector<ControllerStats> per_controller;
  std::optional<long> grid_cells;    ///< with grids: their cells
  FrontierSpec frontier_spec;        ///< with grids: the frontier question and its rows
  std::vector<FrontierRow> frontier;
  std::vector<BisectRow> bisect;     ///< with frontier search: bisect (then frontier.* are the bisection's)
  std::vector<SearchSpec> search_specs;
  std::vector<SearchResult> searches;
  std::optional<PoseCheckSummary> pose_check;  ///< when the pose check ran
  std::optional<double> seconds;     ///< wall time of the campaign, when the caller measured it
};

/// What the campaign explored beyond its controllers: the frontier bisections (frontier: {search: bisect}) and
/// the searches (controller entries with search:), one result per SearchSpec of the campaign, in its order.
struct Explorations {
  std::vector<BisectRow> frontier;
  std::vector<SearchResult> searches;
};

/// Runs them (probes cached under o.dir/probes when o.dir is set). With shards > 1 only this shard's frontier
/// combinations are computed and no search (a search is sequential: it runs in the merge).
Explorations explore(const Campaign& c, const ProbeOptions& o, int shard = 0, int shards = 1);

struct CampaignOutputs {
  std::vector<OutputFile> files;
  CampaignSummary summary;
};

/// Writes every output of a complete campaign under `dir`; with grids also grid.csv and frontier.{csv,json,md}.
/// `threads` parallelizes the aggregate (0: all cores; the bytes do not depend on it).
CampaignOutputs write_campaign_outputs(const Campaign& c, const EngineResult& r, const std::vector<PoseCheckPoint>& pc,
                                       const std::filesystem::path& dir, int threads = 0, const Explorations* ex = nullptr);

}  // namespace vsing::validate
