// The campaign engine: every (controller, start) run simulated in parallel (oneTBB, results stored by index,
// so the bytes do not depend on the thread count), persisted block by block (resume, shards, merge), one
// record per run and all trajectories as one point cloud.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vsing/core/types.h"
#include "vsing/export/point_cloud.h"

namespace vsing::validate {

struct Campaign;  // campaign.h

/// Where a run ended.
enum class Outcome { Desired, OtherSolution, NotConverged, BehindCamera };
std::string to_string(Outcome o);

/// One run: controller `controller`, start `run`; task index = controller · count + run.
struct RunRecord {
  int controller = 0;
  long run = 0;
  Vec3 start_centre = Vec3::Zero();
  Eigen::Vector4d start_q = Eigen::Vector4d(1, 0, 0, 0);  ///< w_R_c quaternion (qw, qx, qy, qz)
  double start_distance = 0;  ///< signed distance of the start centre to the cylinder
  bool converged = false;
  double convergence_time = -1;
  double final_error = 0;
  Outcome outcome = Outcome::NotConverged;
  int final_solution = -1, desired_solution = -1;
  int crossings = 0;
  double min_abs_distance = 0, min_sigma_min = 0, peak_v_classical = 0, peak_v = 0;
  int fov_exits = 0;
  int steps = 0;
  bool nonfinite = false;
};

/// Runs one task alone (pure: the same record for the same campaign and index); appends every
/// cloud_stride-th step (and the last one) to `cloud` when non-null (fields of campaign_cloud_fields()).
RunRecord run_one(const Campaign& c, long task, PointCloud* cloud = nullptr);

/// Fields of the trajectory cloud: run, controller, t, sigma_min, distance.
std::vector<std::string> campaign_cloud_fields();

struct EngineOptions {
  int threads = 0;                  ///< 0: all cores
  int shard = 0, shards = 1;        ///< this process computes blocks b with b % shards == shard
  std::filesystem::path state_dir;  ///< blocks/ lives here; empty: nothing persisted, no resume
  bool compute = true;              ///< false (merge): every block must already exist
  bool progress = true;
};

struct EngineResult {
  std::vector<RunRecord> records;   ///< by task index (only this shard's blocks when shards > 1)
  PointCloud cloud;                 ///< in task order
  long computed_blocks = 0, reused_blocks = 0, missing_blocks = 0;
  long total_steps = 0;             ///< simulated steps (reused blocks included)
  bool complete = false;            ///< every block of the campaign is present
};

/// Number of blocks of the campaign.
long block_count(const Campaign& c);

/// Runs (or reloads) the blocks of this shard. With a state_dir, blocks/ holds a fingerprint of the campaign:
/// a directory of another campaign is an error, not silently mixed. Without compute (merge), a missing block
/// is an error naming it.
EngineResult run_campaign(const Campaign& c, const EngineOptions& o);

/// Per-run CSV (header documented in docs/conventions.md), 17 significant digits.
std::string records_csv(const Campaign& c, const std::vector<RunRecord>& records);
/// Parses a records CSV written by records_csv (controller names resolved against the campaign).
std::vector<RunRecord> parse_records_csv(const Campaign& c, const std::string& text, const std::string& source);

}  // namespace vsing::validate
