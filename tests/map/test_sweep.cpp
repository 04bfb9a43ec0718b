// The sweep engine: the same bytes for any thread count, resume after an interruption, merged shards equal
// the whole sweep, the streamed PCD/PLY/CSV equal the export library's writers and reload with their fields; the
// in-memory sweep (sample_map) gives the files' values and summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "map_test_util.h"
#include "support/run_command.h"
#include "vsing/export/point_cloud.h"
#include "vsing/map/sweep.h"

namespace vsing::map {
namespace {

namespace fs = std::filesystem;
using test::slurp;
using test::TempDir;

const char* kMaps =
    "  maps:\n"
    "    - {name: h, type: horizontal, height: 0.5, extent: [-0.3, 0.3, -0.3, 0.3], resolution: [41, 37], chunk_size: 100}\n"
    "    - {name: k, type: box, extent: [-0.2, 0.2, -0.2, 0.2, 0.3, 0.5], resolution: [5, 4, 3], chunk_size: 7,"
    " orientation: {policy: cone, count: 4, half_angle_deg: 10}}\n";

struct Fixture {
  Scenario sc = test::map_scenario(kMaps);
  std::vector<MapSpec> maps = test::maps_of(sc);
  EvalContext ctx = make_eval_context(sc);
  MapRun run(std::size_t m, const fs::path& dir, SweepOptions o = {}) {
    o.progress = false;
    return run_map(maps[m], ctx, sc.camera, dir, o);
  }
};

void expect_same_outputs(const fs::path& a, const fs::path& b, const std::string& name) {
  for (const char* ext : {".pcd", ".ply", ".csv", ".summary.json"}) {
    ASSERT_TRUE(fs::exists(a / (name + ext))) << a / (name + ext);
    ASSERT_TRUE(fs::exists(b / (name + ext))) << b / (name + ext);
    EXPECT_TRUE(slurp(a / (name + ext)) == slurp(b / (name + ext))) << name << ext;  // no binary dump
  }
}

TEST(MapSweep, SameBytesForOneAndTwoThreads) {
  Fixture f;
  TempDir one, two;
  for (std::size_t m = 0; m < f.maps.size(); ++m) {
    SweepOptions o1, o2;
    o1.threads = 1, o2.threads = 2;
    const MapRun r1 = f.run(m, one.path, o1), r2 = f.run(m, two.path, o2);
    EXPECT_TRUE(r1.complete && r2.complete);
    expect_same_outputs(one.path, two.path, f.maps[m].name);
    EXPECT_FALSE(fs::exists(one / (f.maps[m].name + ".parts")));  // removed once assembled
  }
}

TEST(MapSweep, ResumeAfterInterruptionGivesTheSameFiles) {
  Fixture f;
  TempDir whole, resumed;
  f.run(0, whole.path);
  SweepOptions o;
  o.max_chunks = 5;  // 1517 samples in 16 chunks: stop after 5, then 5 more, then the rest
  MapRun r = f.run(0, resumed.path, o);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.chunks_present, 5u);
  EXPECT_FALSE(fs::exists(resumed / "h.summary.json"));  // nothing that looks complete
  EXPECT_FALSE(fs::exists(resumed / "h.pcd"));
  r = f.run(0, resumed.path, o);
  EXPECT_EQ(r.chunks_computed, 5u);
  EXPECT_EQ(r.chunks_present, 10u);
  // An interrupted writer leaves at most a temporary chunk, never a finished-looking one: simulate one.
  test::write_text(resumed / "h.parts" / "chunk-00000012.bin", "garbage");
  r = f.run(0, resumed.path);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.chunks_computed, 6u);
  expect_same_outputs(whole.path, resumed.path, "h");
}

TEST(MapSweep, ResumeRefusesADifferentSweep) {
  Fixture f;
  TempDir d;
  SweepOptions o;
  o.max_chunks = 1;
  f.run(0, d.path, o);
  f.maps[0].singular_threshold = 0.5;
  try {
    f.run(0, d.path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("different sweep"), std::string::npos) << e.what();
  }
}

TEST(MapSweep, MergedShardsEqualTheWholeSweep) {
  Fixture f;
  TempDir whole, s0, s1, s2, merged;
  for (std::size_t m = 0; m < f.maps.size(); ++m) {
    f.run(m, whole.path);
    int i = 0;
    for (const TempDir* s : {&s0, &s1, &s2}) {
      SweepOptions o;
      o.shard_index = i++, o.shard_count = 3;
      const MapRun r = f.run(m, s->path, o);
      EXPECT_FALSE(r.complete);
      EXPECT_FALSE(fs::exists(s->path / (f.maps[m].name + ".pcd")));
    }
    // A missing shard is named.
    EXPECT_THROW(merge_map(f.maps[m].name, {s0.path, s2.path}, merged.path, {}), Error);
    const MapRun r = merge_map(f.maps[m].name, {s0.path, s1.path, s2.path}, merged.path, {});
    EXPECT_TRUE(r.complete);
    expect_same_outputs(whole.path, merged.path, f.maps[m].name);
  }
}

TEST(MapSweep, StreamedFilesEqualTheExportWritersAndReloadWithTheirFields) {
  Fixture f;
  TempDir d;
  const MapRun r = f.run(0, d.path);
  ASSERT_TRUE(r.complete);
  // PCL's reader (read_pcd) sees every field; rewriting the cloud with PCL (write_pcd), write_ply and
  // write_cloud_csv gives back the very bytes the engine streamed.
  const PointCloud c = read_pcd(d / "h.pcd");
  EXPECT_EQ(c.size(), 41u * 37u);
  EXPECT_EQ(c.field_names, f.maps[0].fields);
  const PointCloud p = read_ply(d / "h.ply");
  EXPECT_EQ(p.field_names, f.maps[0].fields);
  EXPECT_EQ(p.xyz, c.xyz);
  EXPECT_EQ(slurp(d / "h.ply").find("property float scalar_sigma_min\n") != std::string::npos, true);
  write_pcd(d / "re.pcd", c);
  write_ply(d / "re.ply", c);
  write_cloud_csv(d / "re.csv", c);
  // PCL 1.13's binary writer leaves zero padding after the points (readers stop at POINTS): apart from it,
  // the same bytes.
  const std::string pcl_bytes = slurp(d / "re.pcd"), ours = slurp(d / "h.pcd");
  ASSERT_GE(pcl_bytes.size(), ours.size());
  EXPECT_TRUE(pcl_bytes.compare(0, ours.size(), ours) == 0);
  EXPECT_EQ(pcl_bytes.find_first_not_of('\0', ours.size()), std::string::npos);
  EXPECT_TRUE(slurp(d / "re.ply") == slurp(d / "h.ply")) << "ply";
  EXPECT_TRUE(slurp(d / "re.csv") == slurp(d / "h.csv")) << "csv";
  // Sample 41·18 + 20 is the slice's centre (0, 0, 0.5): its σ's as stored (float) vs evaluate_pose.
  const std::size_t i = 41 * 18 + 20;
  const PoseEvaluation ev = evaluate_pose(look_at(Vec3(0, 0, 0.5), f.sc.centroid()), f.ctx);
  EXPECT_NEAR(c.field(i, static_cast<std::size_t>(c.field_index("sigma_min"))), ev.metrics.sigma_min(), 1e-7 * ev.metrics.sigma_min());
  EXPECT_FLOAT_EQ(c.xyz[3 * i + 2], 0.5f);
  // The summary's minimum of σ_min is the minimum over the stored samples.
  const int s6 = c.field_index("sigma_min");
  float mn = 1e30f;
  for (std::size_t k = 0; k < c.size(); ++k) mn = std::min(mn, c.field(k, static_cast<std::size_t>(s6)));
  ASSERT_TRUE(r.summary.min_sigma_min.has_value());
  EXPECT_NEAR(r.summary.min_sigma_min->value, mn, 1e-7 * mn);
  EXPECT_EQ(r.summary.samples, 41u * 37u);
}

}  // namespace
}  // namespace vsing::map

namespace vsing::map {
namespace {

// The in-memory sweep (vsing.sweep's) is the engine's: its summary is run_map's to the bit, its columns are
// the doubles the files hold as float32, and it does not depend on the thread count. Its statistics are also
// recounted here from its own columns (valid, singular, σ_min of the valid samples, the ranges).
TEST(MapSweep, InMemorySamplesAreTheFilesValuesAndTheirSummary) {
  Fixture f;
  for (std::size_t m = 0; m < f.maps.size(); ++m) {
    const MapSpec& spec = f.maps[m];
    TempDir dir;
    const MapRun r = f.run(m, dir.path);
    ASSERT_TRUE(r.complete);
    const MapSamples one = sample_map(spec, f.ctx, f.sc.camera, 1), two = sample_map(spec, f.ctx, f.sc.camera, 2);
    const MapSummary& s = one.summary;
    EXPECT_EQ(s.map, r.summary.map);
    EXPECT_EQ(s.samples, r.summary.samples);
    EXPECT_EQ(s.valid, r.summary.valid);
    EXPECT_EQ(s.singular, r.summary.singular);
    EXPECT_EQ(s.singular_threshold, r.summary.singular_threshold);
    EXPECT_EQ(s.planar, r.summary.planar);
    EXPECT_EQ(s.fields, r.summary.fields);
    ASSERT_TRUE(s.min_sigma_min && r.summary.min_sigma_min);
    EXPECT_EQ(s.min_sigma_min->value, r.summary.min_sigma_min->value);
    EXPECT_EQ(s.min_sigma_min->index, r.summary.min_sigma_min->index);
    EXPECT_EQ(s.min_sigma_min->position, r.summary.min_sigma_min->position);
    ASSERT_EQ(s.ranges.size(), r.summary.ranges.size());
    for (std::size_t k = 0; k < s.ranges.size(); ++k) {
      EXPECT_TRUE(s.ranges[k] == r.summary.ranges[k] || (std::isnan(s.ranges[k].first) && std::isnan(r.summary.ranges[k].first)))
          << s.fields[k];
    }
    EXPECT_TRUE(one.centres == two.centres);
    ASSERT_EQ(one.fields.size(), spec.fields.size());
    for (std::size_t k = 0; k < one.fields.size(); ++k)
      EXPECT_EQ(std::memcmp(one.fields[k].data(), two.fields[k].data(), one.fields[k].size() * sizeof(double)), 0) << spec.fields[k];
    // The PCD's float32 records: x, y, z, then the fields, sample after sample.
    const std::string pcd = slurp(dir / (spec.name + ".pcd"));
    const std::size_t body = pcd.find("DATA binary\n") + 12, rec = 3 + spec.fields.size();
    ASSERT_EQ(pcd.size() - body, s.samples * rec * sizeof(float));
    std::vector<float> file(s.samples * rec);
    std::memcpy(file.data(), pcd.data() + body, file.size() * sizeof(float));
    for (std::uint64_t i = 0; i < s.samples; ++i) {
      for (int c = 0; c < 3; ++c) ASSERT_EQ(static_cast<float>(one.centres[3 * i + c]), file[i * rec + c]) << i;
      for (std::size_t k = 0; k < one.fields.size(); ++k) {
        const float v = static_cast<float>(one.fields[k][i]), w = file[i * rec + 3 + k];
        ASSERT_TRUE(v == w || (std::isnan(v) && std::isnan(w))) << spec.fields[k] << " at " << i;
      }
    }
    // Recounted from the columns: `valid`, `singular` and the σ_min minimum (sigma_min, or the cone's
    // sigma_min_min) over the valid samples, the first one at ties.
    auto column = [&](const std::string& name) -> const std::vector<double>& {
      const auto it = std::find(spec.fields.begin(), spec.fields.end(), name);
      EXPECT_NE(it, spec.fields.end()) << name;
      return one.fields[static_cast<std::size_t>(it - spec.fields.begin())];
    };
    const auto& valid = column("valid");
    const auto& singular = column("singular");
    const auto& smin = column(spec.orientation.kind == OrientationKind::Cone ? "sigma_min_min" : "sigma_min");
    std::uint64_t nv = 0, ns = 0, at = 0;
    double lo = std::numeric_limits<double>::infinity();
    for (std::uint64_t i = 0; i < s.samples; ++i) {
      if (valid[i] == 0) continue;
      ++nv, ns += singular[i] != 0;
      if (smin[i] < lo) lo = smin[i], at = i;
    }
    EXPECT_EQ(s.valid, nv);
    EXPECT_EQ(s.singular, ns);
    EXPECT_EQ(s.min_sigma_min->value, lo);
    EXPECT_EQ(s.min_sigma_min->index, at);
    EXPECT_GT(nv, 0u);
  }
}

}  // namespace
}  // namespace vsing::map
