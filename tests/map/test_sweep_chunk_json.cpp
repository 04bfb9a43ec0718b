// Tests of vsing/map/sweep_chunk_json: a stored chunk is checked against its layout before it is trusted (what
// merge and a resumed sweep read), and chunk statistics combine in sample order.
#include "vsing/map/sweep_chunk_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <cstring>
#include <limits>

#include "vsing/io/checksum.h"

using namespace vsing;
using namespace vsing::map;

namespace {

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

// Two samples (indices 10 and 11) of a map with fields sigma_min, singular, valid: the first valid and
// singular, the second invalid (NaN metric, as the sampler writes).
struct Chunk {
  ChunkLayout layout;
  std::string bytes;
  nlohmann::json stats;
  Chunk() {
    layout.first = 10, layout.count = 2, layout.fields = {"sigma_min", "singular", "valid"};
    const float recs[2][6] = {{0.1f, 0.2f, 0.5f, 1e-4f, 1.f, 1.f}, {0.3f, 0.2f, 0.5f, kNaNf, 0.f, 0.f}};
    bytes.assign(reinterpret_cast<const char*>(recs), sizeof recs);
    stats = {{"count", 2}, {"valid", 1}, {"singular", 1}, {"min_sigma_min", 1e-4}, {"min_index", 10},
             {"min_position", {0.1, 0.2, 0.5}}, {"field_min", {1e-4, 1, 1}}, {"field_max", {1e-4, 1, 1}}};
    seal();
  }
  void seal() { stats["fnv1a64"] = hex64(fnv1a64(bytes)); }
  std::string error() const {
    try {
      (void)check_chunk(bytes, stats, layout, "c.bin", "c.stats.json");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
};

void expect_error(const Chunk& c, const std::string& part) {
  const std::string e = c.error();
  EXPECT_NE(e.find(part), std::string::npos) << "message: '" << e << "'";
  EXPECT_NE(e.find("remove "), std::string::npos) << e;  // says how to recover
}

}  // namespace

TEST(SweepChunk, AnIntactChunkIsAcceptedWithItsStats) {
  const Chunk c;
  ASSERT_EQ(c.error(), "");
  const ChunkStats s = check_chunk(c.bytes, c.stats, c.layout, "c.bin", "c.stats.json");
  EXPECT_EQ(s.count, 2u);
  EXPECT_EQ(s.valid, 1u);
  EXPECT_EQ(s.singular, 1u);
  EXPECT_DOUBLE_EQ(s.min_sigma, 1e-4);
  EXPECT_EQ(s.min_index, 10u);
  // to_json reads back as the same stats (the file compute_chunk writes).
  const ChunkStats t = check_chunk(c.bytes, s.to_json(), c.layout, "c.bin", "c.stats.json");
  EXPECT_EQ(t.to_json(), s.to_json());
}

// A flipped bit anywhere in the records changes FNV-1a 64: the chunk is refused, naming the file.
TEST(SweepChunk, AFlippedBitIsFoundByTheChecksum) {
  for (std::size_t at : {std::size_t(0), std::size_t(13), std::size_t(47)}) {
    Chunk c;
    c.bytes[at] ^= 0x01;
    expect_error(c, "c.bin' does not match its checksum");
  }
}

// Counts must fit the chunk: the "valid": 99999 of issue 22 and its siblings.
TEST(SweepChunk, CountsOutsideTheChunkAreRefused) {
  Chunk c;
  c.stats["valid"] = 99999;
  expect_error(c, "'valid' is 99999, expected at most the chunk's 2 samples");
  c = Chunk();
  c.stats["count"] = 3;
  expect_error(c, "'count' is 3, expected the chunk's 2 samples");
  c = Chunk();
  c.stats["singular"] = 2;
  expect_error(c, "'singular' is 2, expected at most 'valid' (1)");
  c = Chunk();
  c.stats["min_index"] = 12;  // one past the chunk's samples [10, 12)
  expect_error(c, "expected an index in [10, 12)");
  c = Chunk();
  c.stats["valid"] = -1;
  expect_error(c, "expected a count (an integer >= 0)");
  c = Chunk();
  c.stats["field_min"][0] = 1.0;  // above its maximum 1e-4
  expect_error(c, "field 'sigma_min': its minimum and maximum do not form a range");
  c = Chunk();
  c.stats.erase("fnv1a64");  // a chunk of the earlier format without a checksum
  expect_error(c, "fnv1a64");
  c = Chunk();
  c.stats["field_max"] = "x";
  expect_error(c, "expected 3 field minima and maxima");
}

// With a matching checksum (a chunk damaged before it was sealed, or sealed by hand), the records must
// still be grid points and agree with the stats' counts.
TEST(SweepChunk, RecordsMustAgreeWithTheStats) {
  Chunk c;
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(&c.bytes[4], &inf, 4);  // sample 10's y
  c.seal();
  expect_error(c, "sample 10 has a non-finite position");
  c = Chunk();
  c.stats["valid"] = 2, c.stats["singular"] = 1;
  expect_error(c, "say 2 valid samples, the records of 'c.bin' hold 1");
  c = Chunk();
  c.stats["singular"] = 0;
  c.stats["min_sigma_min"] = 1e-4;
  expect_error(c, "say 0 singular samples, the records of 'c.bin' hold 1");
  c = Chunk();
  c.bytes.resize(c.bytes.size() - 4);
  c.seal();
  expect_error(c, "c.bin' has 44 bytes, expected 48 (2 records of 6 floats)");
}

// merge() is the ordered combination: the smallest σ_min wins, a tie keeps the earlier chunk's sample;
// field ranges ignore NaN.
TEST(SweepChunk, StatsCombineInSampleOrder) {
  ChunkStats a(1), b(1);
  a.count = 2, a.valid = 1, a.min_sigma = 0.5, a.min_index = 1, a.fmin = {1.0}, a.fmax = {2.0};
  b.count = 3, b.valid = 2, b.singular = 1, b.min_sigma = 0.5, b.min_index = 4, b.fmin = {std::nan("")}, b.fmax = {7.0};
  ChunkStats t(1);
  t.merge(a);
  t.merge(b);
  EXPECT_EQ(t.count, 5u);
  EXPECT_EQ(t.valid, 3u);
  EXPECT_EQ(t.singular, 1u);
  EXPECT_EQ(t.min_index, 1u);  // the tie at 0.5 keeps the earlier sample
  EXPECT_DOUBLE_EQ(t.fmin[0], 1.0);
  EXPECT_DOUBLE_EQ(t.fmax[0], 7.0);
}

// Issue 33: the stats carry the hash of the sweep's spec; a chunk whose hash is another sweep's (or absent)
// is refused when the layout names one.
TEST(SweepChunk, AChunkOfAnotherSweepIsRefused) {
  Chunk c;
  c.layout.spec = "00000000000000aa";
  c.stats["spec"] = "00000000000000aa";
  EXPECT_EQ(c.error(), "");
  c.stats["spec"] = "00000000000000bb";
  expect_error(c, "made by another sweep (spec 00000000000000bb, this sweep 00000000000000aa");
  c.stats.erase("spec");
  expect_error(c, "'spec'");
  c.layout.spec.clear();  // no spec to check against (a reader of bytes alone, the fuzz target)
  EXPECT_EQ(c.error(), "");
}
