// One chunk of a sweep as stored in <map>.parts/, its JSON side: chunk-<c>.bin (float32 records x, y, z, fields...) and
// chunk-<c>.stats.json (counts, the σ_min minimum, field ranges, and the FNV-1a 64 of the .bin). The
// reader used by resume and merge checks a chunk against the spec before trusting it: sizes, finite
// positions, counts within the chunk, the checksum.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "vsing/core/types.h"

namespace vsing::map {

/// What a chunk's stats file holds, and their ordered combination.
struct ChunkStats {
  std::uint64_t count = 0, valid = 0, singular = 0;
  double min_sigma;  ///< NaN when no sample of the chunk is valid
  std::uint64_t min_index = 0;
  Vec3 min_pos = Vec3::Zero();
  std::vector<double> fmin, fmax;
  std::string checksum;  ///< FNV-1a 64 of the chunk's bytes, 16 hex digits
  std::string spec;      ///< FNV-1a 64 of the sweep's parts spec (map, scene with S and camera, chunking)

  explicit ChunkStats(std::size_t nf = 0);
  void add_field(std::size_t f, double v);
  /// Sample `index` at camera centre `p`: its field values `row` (as many as fmin) and its key (valid,
  /// singular, σ_min) as SampleEvaluator gives them; only valid samples count in the minimum and the ranges.
  void add_sample(std::uint64_t index, const Vec3& p, const double* row, const double* key);
  /// `o` covers later samples: ties keep the earlier one.
  void merge(const ChunkStats& o);
  nlohmann::json to_json() const;
};

/// Where a chunk sits in its map.
struct ChunkLayout {
  std::uint64_t first = 0, count = 0;  ///< its samples: [first, first + count)
  std::vector<std::string> fields;     ///< the map's fields (each record: x, y, z, then these)
  std::string spec;                    ///< the sweep's spec hash the stats must carry ("": not checked)
};

/// Checks a chunk's bytes and stats against its layout and returns the stats: the stats must have the
/// spec's shape and a checksum equal to the bytes'; the bytes must be count records; positions finite;
/// count, valid <= count, singular <= valid, the minimum's index inside the chunk, agree with the spec and
/// with the records' own `valid` / `singular` fields when the map records them; the stats' spec hash equal
/// to the layout's (a chunk of another sweep of the same grid, e.g. another σ, is refused). Throws vsing::Error
/// naming `bin_name` or `stats_name` and what is wrong, ending "remove it to recompute that chunk".
ChunkStats check_chunk(std::string_view bytes, const nlohmann::json& stats, const ChunkLayout& layout,
                       const std::string& bin_name, const std::string& stats_name);

}  // namespace vsing::map
