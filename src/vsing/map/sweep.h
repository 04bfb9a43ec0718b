// The sweep engine: a map's samples in fixed-size chunks, evaluated in parallel (oneTBB), each chunk
// persisted as its own file so that an interrupted sweep resumes and shards (--shard i/N) merge; the final
// PCD / PLY / CSV are assembled by streaming the chunks in order (export/cloud_stream.h), so memory stays
// bounded and the bytes do not depend on the thread count. The summary's and the scene's JSON: sweep_json.h.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "vsing/core/camera.h"
#include "vsing/core/evaluate.h"
#include "vsing/core/schema.h"
#include "vsing/map/map_spec.h"

namespace vsing::map {

struct SweepOptions {
  int threads = 0;              ///< 0: all cores
  int shard_index = 0;          ///< this process computes the chunks of shard shard_index of shard_count
  int shard_count = 1;
  long max_chunks = -1;         ///< compute at most this many new chunks, then stop (resumable); < 0: all
  bool keep_parts = false;      ///< keep <name>.parts/ after the outputs are assembled
  bool pcd = true, ply = true, csv = true;
  bool progress = true;
  std::ostream* log = nullptr;  ///< when set, one line states a map's size (samples, chunks, bytes) before it starts
};

/// The most chunks one map may have (each is two files in <name>.parts/): beyond it, raise chunk_size.
inline constexpr std::uint64_t kMaxChunks = 1000000;

/// What a map will write: its samples, chunks, and bytes of chunk files and of final outputs (CSV
/// estimated at 12 bytes a value).
struct MapSize {
  std::uint64_t samples = 0, chunks = 0, part_bytes = 0, output_bytes = 0;
};
MapSize map_size(const MapSpec& spec, const SweepOptions& opts);

/// The sample of smallest σ_min among the valid ones (ties: the first).
struct SigmaMinimum {
  double value = 0;            ///< σ_min(L)
  std::uint64_t index = 0;     ///< sample index (first grid axis fastest)
  Vec3 position = Vec3::Zero();  ///< its camera centre, world frame
};

/// The key numbers of a complete map (<name>.summary.json, which also records the spec's grid and
/// orientation and the scene).
struct MapSummary {
  std::string map;                      ///< the map's name
  std::uint64_t samples = 0, valid = 0, singular = 0;
  double singular_threshold = 0;        ///< σ_min/σ_max below it counts as singular
  bool planar = false;                  ///< a planar grid (heat maps can be drawn)
  std::optional<SigmaMinimum> min_sigma_min;  ///< none when no sample is valid
  std::vector<std::string> fields;      ///< in output order
  /// Per field (same order): the smallest and largest finite value; NaN when the field has none.
  std::vector<std::pair<double, double>> ranges;
  std::vector<std::string> outputs;     ///< data files written (pcd, ply, csv), not the summary itself

  /// Its scalar keys (the JSON writer's, sweep_json.h); the threshold is the spec's declaration.
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.text("map", o.map, "the map's name");
    v.integer("samples", o.samples, config::at_least(0), "", "samples of the map");
    v.integer("valid", o.valid, config::at_least(0), "", "samples whose every point is seen (in front, in the image with fov)");
    v.integer("singular", o.singular, config::at_least(0), "", "valid samples whose σ_min/σ_max is below the threshold");
    MapSampling::threshold_schema(o, v);
    v.custom("min_sigma_min", "mapping or null", "{value, index, position} of the valid sample of smallest σ_min");
    v.custom("ranges", "mapping", "{field: [min, max]} of the finite values (null for none)");
    v.custom("fields", "list of names", "the fields, in output order");
    v.custom("outputs", "list of names", "the data files written");
  }
};

struct MapRun {
  std::string name;
  bool complete = false;              ///< final outputs and summary written
  std::uint64_t samples = 0, chunks_total = 0, chunks_present = 0, chunks_computed = 0;
  MapSummary summary;                 ///< when complete
  std::vector<std::pair<std::string, std::string>> outputs;  ///< (file name in out_dir, kind) when complete
};

/// Runs (or resumes) one map into out_dir: <name>.parts/ while in progress; then <name>.pcd/.ply/.csv and
/// <name>.summary.json. Stale final outputs of the map are removed first, so a failed run never leaves
/// files that look complete. A shard run (shard_count > 1) only computes its chunks.
MapRun run_map(const MapSpec& spec, const EvalContext& ctx, const std::optional<Intrinsics>& camera,
               const std::filesystem::path& out_dir, const SweepOptions& opts);

/// A map evaluated in memory (vsing.sweep): every sample's camera centre and fields in doubles (the files of
/// run_map hold the same values as float32) and the summary run_map writes for it (no outputs).
struct MapSamples {
  std::vector<double> centres;              ///< x, y, z per sample, first grid axis fastest
  std::vector<std::vector<double>> fields;  ///< one column per field of spec.fields, one value per sample
  MapSummary summary;
};

/// The most samples sample_map holds (the columns' indices and their consumers' are 32-bit safe below it).
inline constexpr std::uint64_t kMaxInMemorySamples = 1ull << 31;

/// Evaluates every sample of `spec` in memory with `threads` workers (0: all cores; the values and the
/// summary do not depend on it), polling the calling thread's cancel token (vsing/core/cancel.h). Throws
/// InputError("", 0, "resolution", ...) beyond kMaxInMemorySamples or when the columns would exceed the
/// memory budget of the commands (vsing/io/memory_budget.h); the spec's own check first, as run_map.
MapSamples sample_map(const MapSpec& spec, const EvalContext& ctx, const std::optional<Intrinsics>& camera, int threads);

/// Throws vsing::Error when out_dir/<name>.parts holds chunks of a different sweep of this map (another
/// grid, fields, scene or chunk size): the check run_map makes before it removes or writes anything, for
/// callers that check every map before running the first.
void check_resumable(const MapSpec& spec, const EvalContext& ctx, const std::optional<Intrinsics>& camera,
                     const std::filesystem::path& out_dir);

/// Throws vsing::Error unless every output of map `name` present in out_dir (<name>.pcd/.ply/.csv/
/// .summary.json, heat maps) is a regular file vsing may replace, and <name>.parts is absent or a directory
/// that is not a symbolic link: the check before anything of the map is removed or written.
void check_map_outputs(const std::string& name, const std::filesystem::path& out_dir);

/// Names of the maps with parts in `dir` (sub-directories <name>.parts).
std::vector<std::string> maps_with_parts(const std::filesystem::path& dir);

/// Joins the chunks of map `name` found in the shard directories into out_dir's final outputs. Throws
/// vsing::Error when the shards disagree on the sweep or a chunk is missing (naming it).
MapRun merge_map(const std::string& name, const std::vector<std::filesystem::path>& shard_dirs,
                 const std::filesystem::path& out_dir, const SweepOptions& opts);

}  // namespace vsing::map
