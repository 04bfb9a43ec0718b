// The files of a campaign: runs.csv, aggregate.{md,json}, trajectories.{pcd,ply}, pose_check.{csv,json},
// campaign.json (the resolved spec), and for grids grid.csv and frontier.{csv,json,md}. All atomic; the list comes back for the manifest.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vsing/validate/aggregate.h"
#include "vsing/validate/pose_check.h"

namespace vsing::validate {

struct OutputFile {
  std::string relative_path, kind, description;
};

struct CampaignOutputs {
  std::vector<OutputFile> files;
  nlohmann::json summary;  ///< key numbers (per controller success/avoidance, pose check bands, sizes)
};

/// Writes every output of a complete campaign under `dir`; with grids also grid.csv and frontier.{csv,json,md}.
/// `threads` parallelizes the aggregate (0: all cores; the bytes do not depend on it).
CampaignOutputs write_campaign_outputs(const Campaign& c, const EngineResult& r, const std::vector<PoseCheckPoint>& pc,
                                       const std::filesystem::path& dir, int threads = 0);

/// The resolved campaign as JSON (region, orientation, count, seed, desired pose, controllers, settings).
nlohmann::json campaign_json(const Campaign& c);

}  // namespace vsing::validate
