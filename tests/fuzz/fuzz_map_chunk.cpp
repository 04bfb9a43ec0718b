// Fuzz target: a shard's chunk as `vsing merge` and a resumed sweep read it (map::check_chunk): the stats
// JSON and the chunk's bytes against the layout of a small map. The input is "<stats JSON>\0<chunk bytes>";
// the first byte picks the layout (samples 1..4, fields of a plain map, with or without valid/singular).
// A vsing::Error is a correct answer (the chunk is refused, naming the file); anything else is a bug.
#include <nlohmann/json.hpp>

#include "fuzz_util.h"
#include "vsing/map/sweep_chunk_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string all = vsing::fuzz::text(data + 1, size - 1);
  const auto nul = all.find('\0');
  const std::string stats = all.substr(0, nul), bytes = nul == std::string::npos ? std::string() : all.substr(nul + 1);
  vsing::map::ChunkLayout l;
  l.count = 1 + (data[0] & 3);
  l.first = (data[0] >> 2) & 7;
  l.fields = (data[0] & 0x20) ? std::vector<std::string>{"sigma_min", "singular", "valid"} : std::vector<std::string>{"cond"};
  const nlohmann::json j = nlohmann::json::parse(stats, nullptr, false);
  try {
    const vsing::map::ChunkStats s = vsing::map::check_chunk(bytes, j, l, "chunk.bin", "chunk.stats.json");
    vsing::map::ChunkStats total(l.fields.size());
    total.merge(s);
    (void)total.to_json().dump();
    if (s.valid > s.count || s.singular > s.valid || s.count != l.count) __builtin_trap();  // accepted nonsense
  } catch (const vsing::Error&) {
  }
  return 0;
}
