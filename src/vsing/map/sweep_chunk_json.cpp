// Chunk statistics and the checks of a stored chunk.
#include "vsing/map/sweep_chunk_json.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <cstring>
#include <limits>

#include "vsing/io/checksum.h"

namespace vsing::map {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double jnum(const nlohmann::json& j) {
  if (j.is_null()) return kNaN;
  if (!j.is_number()) throw Error("expected a number or null, found " + std::string(j.type_name()));
  return j.get<double>();
}
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
std::uint64_t count_of(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
    throw Error("'" + std::string(key) + "' is " + v.dump().substr(0, 40) + ", expected a count (an integer >= 0)");
  return v.get<std::uint64_t>();
}
}  // namespace

ChunkStats::ChunkStats(std::size_t nf) : min_sigma(kNaN), fmin(nf, kNaN), fmax(nf, kNaN) {}

void ChunkStats::add_field(std::size_t f, double v) {
  if (!std::isfinite(v)) return;
  if (!(v >= fmin[f])) fmin[f] = v;
  if (!(v <= fmax[f])) fmax[f] = v;
}

void ChunkStats::add_sample(std::uint64_t index, const Vec3& p, const double* row, const double* key) {
  ++count;
  if (key[0] == 0) return;
  ++valid;
  singular += key[1] != 0;
  if (std::isfinite(key[2]) && !(key[2] >= min_sigma)) min_sigma = key[2], min_index = index, min_pos = p;
  for (std::size_t f = 0; f < fmin.size(); ++f) add_field(f, row[f]);
}

void ChunkStats::merge(const ChunkStats& o) {
  count += o.count, valid += o.valid, singular += o.singular;
  if (std::isfinite(o.min_sigma) && !(o.min_sigma >= min_sigma)) {
    min_sigma = o.min_sigma, min_index = o.min_index, min_pos = o.min_pos;
  }
  for (std::size_t f = 0; f < fmin.size(); ++f) {
    add_field(f, o.fmin[f]);
    add_field(f, o.fmax[f]);
  }
}

nlohmann::json ChunkStats::to_json() const {
  nlohmann::json a = nlohmann::json::array(), b = nlohmann::json::array();
  for (std::size_t f = 0; f < fmin.size(); ++f) a.push_back(num(fmin[f])), b.push_back(num(fmax[f]));
  return {{"count", count}, {"valid", valid}, {"singular", singular}, {"min_sigma_min", num(min_sigma)},
          {"min_index", min_index}, {"min_position", {min_pos.x(), min_pos.y(), min_pos.z()}},
          {"field_min", a}, {"field_max", b}, {"fnv1a64", checksum}, {"spec", spec}};
}

ChunkStats check_chunk(std::string_view bytes, const nlohmann::json& j, const ChunkLayout& l, const std::string& bin_name,
                       const std::string& stats_name) {
  const std::size_t nf = l.fields.size(), rec = 3 + nf;
  const std::uint64_t want = l.count * rec * sizeof(float);
  if (bytes.size() != want)
    throw Error("chunk file '" + bin_name + "' has " + std::to_string(bytes.size()) + " bytes, expected " + std::to_string(want) +
                " (" + std::to_string(l.count) + " records of " + std::to_string(rec) + " floats): remove it to recompute that chunk");
  ChunkStats s(nf);
  try {
    if (!j.is_object()) throw Error("expected a JSON object");
    const auto& fmin = j.at("field_min");
    const auto& fmax = j.at("field_max");
    const auto& pos = j.at("min_position");
    if (!fmin.is_array() || !fmax.is_array() || fmin.size() != nf || fmax.size() != nf)
      throw Error("expected " + std::to_string(nf) + " field minima and maxima");
    if (!pos.is_array() || pos.size() != 3) throw Error("expected 'min_position' as 3 numbers");
    s.count = count_of(j, "count"), s.valid = count_of(j, "valid"), s.singular = count_of(j, "singular");
    s.min_index = count_of(j, "min_index");
    s.min_sigma = jnum(j.at("min_sigma_min"));
    for (int k = 0; k < 3; ++k) s.min_pos[k] = jnum(pos[k]);
    for (std::size_t f = 0; f < nf; ++f) {
      s.fmin[f] = jnum(fmin[f]), s.fmax[f] = jnum(fmax[f]);
      if (std::isfinite(s.fmin[f]) != std::isfinite(s.fmax[f]) || s.fmin[f] > s.fmax[f])
        throw Error("field '" + l.fields[f] + "': its minimum and maximum do not form a range");
    }
    const auto& sum = j.at("fnv1a64");
    if (!sum.is_string()) throw Error("expected 'fnv1a64' as 16 hex digits");
    s.checksum = sum.get<std::string>();
    if (!l.spec.empty()) {
      const auto it = j.find("spec");
      if (it == j.end() || !it->is_string()) throw Error("expected 'spec' as 16 hex digits (the sweep's spec hash)");
      s.spec = it->get<std::string>();
      if (s.spec != l.spec)
        throw Error("made by another sweep (spec " + s.spec.substr(0, 16) + ", this sweep " + l.spec +
                    ": other grid, fields, scene, noise or camera)");
    }
    if (s.count != l.count) throw Error("'count' is " + std::to_string(s.count) + ", expected the chunk's " + std::to_string(l.count) + " samples");
    if (s.valid > s.count) throw Error("'valid' is " + std::to_string(s.valid) + ", expected at most the chunk's " + std::to_string(s.count) + " samples");
    if (s.singular > s.valid) throw Error("'singular' is " + std::to_string(s.singular) + ", expected at most 'valid' (" + std::to_string(s.valid) + ")");
    if (std::isfinite(s.min_sigma)) {
      if (s.valid == 0 || s.min_sigma < 0 || s.min_index < l.first || s.min_index >= l.first + l.count || !s.min_pos.allFinite())
        throw Error("the σ_min minimum (index " + std::to_string(s.min_index) + ") is not a valid sample of the chunk, expected an index in [" +
                    std::to_string(l.first) + ", " + std::to_string(l.first + l.count) + ")");
    }
  } catch (const Error& e) {
    throw Error("chunk stats '" + stats_name + "' are damaged (" + e.what() + "): remove it to recompute that chunk");
  } catch (const std::exception& e) {  // nlohmann's out_of_range / type_error of a missing or odd member
    throw Error("chunk stats '" + stats_name + "' are damaged (" + e.what() + "): remove it to recompute that chunk");
  }
  const std::string actual = hex64(fnv1a64(bytes));
  if (actual != s.checksum)
    throw Error("chunk file '" + bin_name + "' does not match its checksum (FNV-1a 64 " + actual + ", its stats record " +
                s.checksum.substr(0, 16) + "): the chunk is damaged, remove it and its stats to recompute that chunk");
  // The records themselves: positions are grid points (finite); the map's own valid / singular fields, when
  // recorded, must count what the stats say.
  std::ptrdiff_t fv = -1, fs = -1;
  for (std::size_t f = 0; f < nf; ++f) {
    if (l.fields[f] == "valid") fv = static_cast<std::ptrdiff_t>(f);
    if (l.fields[f] == "singular") fs = static_cast<std::ptrdiff_t>(f);
  }
  std::uint64_t nvalid = 0, nsing = 0;
  for (std::uint64_t i = 0; i < l.count; ++i) {
    float r[3];
    const char* p = bytes.data() + i * rec * sizeof(float);
    std::memcpy(r, p, sizeof r);
    if (!std::isfinite(r[0]) || !std::isfinite(r[1]) || !std::isfinite(r[2]))
      throw Error("chunk file '" + bin_name + "': sample " + std::to_string(l.first + i) +
                  " has a non-finite position, expected a grid point: remove it to recompute that chunk");
    float v = 0;
    if (fv >= 0) std::memcpy(&v, p + (3 + fv) * sizeof(float), sizeof v), nvalid += v > 0;
    if (fs >= 0 && fv >= 0 && v > 0) std::memcpy(&v, p + (3 + fs) * sizeof(float), sizeof v), nsing += v > 0;
  }
  if (fv >= 0 && nvalid != s.valid)
    throw Error("chunk stats '" + stats_name + "' say " + std::to_string(s.valid) + " valid samples, the records of '" + bin_name +
                "' hold " + std::to_string(nvalid) + ": remove both to recompute that chunk");
  if (fv >= 0 && fs >= 0 && nsing != s.singular)
    throw Error("chunk stats '" + stats_name + "' say " + std::to_string(s.singular) + " singular samples, the records of '" + bin_name +
                "' hold " + std::to_string(nsing) + ": remove both to recompute that chunk");
  return s;
}

}  // namespace vsing::map
