// The campaign engine: every (controller, start) run simulated in parallel (oneTBB, results stored by index,
// so the bytes do not depend on the thread count), persisted block by block (resume, shards, merge), one
// record per run and all trajectories as one point cloud.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "vsing/core/schema.h"
#include "vsing/core/types.h"
#include "vsing/export/point_cloud.h"

namespace vsing::validate {

struct Campaign;  // campaign.h

/// Where a run ended.
enum class Outcome { Desired, OtherSolution, NotConverged, BehindCamera };
std::string to_string(Outcome o);
/// The inverse of to_string (vsing::Error naming the outcomes otherwise).
Outcome parse_outcome(const std::string& s);
/// The outcomes by name, for RunRecord's schema.
const config::Choices<Outcome>& outcome_choices();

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

  /// The columns of the records CSV (runs.csv; docs/conventions.md) in their order, declared once: records_csv,
  /// its header check and the Python binding's numpy columns (python/src/schema_py.h) are visitors of this list.
  /// "controller" and "left_fov" are derived from the record (record_column).
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    using config::any_number;
    v.custom("controller", "text", "the controller's name");
    v.integer("controller_id", o.controller, config::at_least(0), "", "the controller's index in the campaign");
    v.integer("run", o.run, config::at_least(0), "", "the start's index (the same starts for every controller)");
    v.number("cx", o.start_centre.x(), any_number(), "m", "start camera centre, world frame");
    v.number("cy", o.start_centre.y(), any_number(), "m", "");
    v.number("cz", o.start_centre.z(), any_number(), "m", "");
    v.number("qw", o.start_q[0], any_number(), "", "start orientation w_R_c, unit quaternion");
    v.number("qx", o.start_q[1], any_number(), "", "");
    v.number("qy", o.start_q[2], any_number(), "", "");
    v.number("qz", o.start_q[3], any_number(), "", "");
    v.number("start_distance", o.start_distance, any_number(), "m", "distance of the start centre to the singular set (signed for the cylinder)");
    v.flag("converged", o.converged, "max |e| fell below the convergence threshold");
    v.number("convergence_time", o.convergence_time, any_number(), "s", "when it converged (-1: never)");
    v.number("final_error", o.final_error, any_number(), "", "max |e| at the end (normalized units)");
    v.choice("outcome", o.outcome, outcome_choices(), "desired, other_solution, not_converged or behind_camera");
    v.integer("final_solution", o.final_solution, any_number(), "", "the P3P solution the run ended at (-1: none)");
    v.integer("desired_solution", o.desired_solution, any_number(), "", "the desired pose's P3P solution");
    v.integer("crossings", o.crossings, config::at_least(0), "", "cylinder: sign changes of its distance; isolated centres: entries into a near-miss ball");
    v.number("min_abs_distance", o.min_abs_distance, any_number(), "m", "closest approach to the singular set (cylinder: min |ρ − r|; centres: to the nearest)");
    v.number("min_sigma_min", o.min_sigma_min, any_number(), "", "smallest sigma_min(L) along the run");
    v.number("peak_v_classical", o.peak_v_classical, any_number(), "", "largest |v| of the classical law");
    v.number("peak_v", o.peak_v, any_number(), "", "largest |v| applied");
    v.integer("fov_exits", o.fov_exits, config::at_least(0), "", "steps with a point outside the image");
    v.custom("left_fov", "0/1", "1 when fov_exits > 0");
    v.integer("steps", o.steps, config::at_least(0), "", "simulated steps");
    v.flag("nonfinite", o.nonfinite, "the run met a non-finite number");
  }
};

/// A derived column of the records (declared custom in RunRecord::schema): "controller", the controller's name,
/// and "left_fov", 1 when fov_exits > 0, else 0. vsing::Error for another key.
std::variant<std::string, long long> record_column(const Campaign& c, const RunRecord& r, const std::string& key);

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

/// The checks run_campaign makes on state_dir/blocks before it writes anything, for a command to run before it
/// touches any output: the campaign's fingerprint (another campaign's blocks: an Error, nothing changed), every
/// entry a regular file (a FIFO, link or directory: an Error naming it), and without compute every present
/// block sealed, of this campaign and index, with its checksums (a damaged one: an Error naming it).
void check_campaign_state(const Campaign& c, const std::filesystem::path& state_dir, bool compute);

/// Per-run CSV (header documented in docs/conventions.md), 17 significant digits.
std::string records_csv(const Campaign& c, const std::vector<RunRecord>& records);
/// Parses a records CSV written by records_csv (controller names resolved against the campaign).
std::vector<RunRecord> parse_records_csv(const Campaign& c, const std::string& text, const std::string& source);

}  // namespace vsing::validate
