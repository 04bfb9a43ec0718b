// Tests of vsing/validate/probe: a probe's rates are those of the engine on the controller alone (counted
// here from the records), with Wilson intervals; a cached probe is reused with the same numbers; the
// rates of hand-made records.
#include "vsing/validate/probe.h"
#include "vsing/config/scenario.h"
#include "vsing/validate/campaign.h"

#include <gtest/gtest.h>

#include <fstream>

#include <filesystem>

#include "support/run_command.h"

using namespace vsing;
using namespace vsing::validate;

namespace {
const char* kScenario =
    "name: t\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n"
    "validate:\n  seed: 3\n  count: 5\n  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
    "  desired: {centre: [-0.28, -0.04, 0.5]}\n  dt: 0.02\n  duration: 2.0\n  convergence_threshold: 1.0e-3\n"
    "  block_size: 2\n  cloud_stride: 0\n  bootstrap: 20\n  pose_check: {enabled: false}\n  controllers:\n"
    "    - name: av\n      controller:\n        visual: {weight: 1.0, gain: 1.0}\n"
    "        active_vision: {weight: 0.001, gain: 0.1, metric: lambda_min, derivative: full, normalization: log_rate}\n"
    "        position: {weight: 1.0, gain: 1.0, goal: desired}\n        regularization: 1.0e-4\n";
}  // namespace

TEST(ValidateProbe, RatesOfHandMadeRecords) {
  std::vector<RunRecord> recs(4);
  recs[0].outcome = Outcome::Desired, recs[0].crossings = 0, recs[0].min_abs_distance = 0.01, recs[0].peak_v_classical = 3;
  recs[1].outcome = Outcome::Desired, recs[1].crossings = 2, recs[1].min_abs_distance = 0.0, recs[1].peak_v_classical = 50;
  recs[2].outcome = Outcome::OtherSolution, recs[2].crossings = 0, recs[2].min_abs_distance = 0.2, recs[2].peak_v_classical = 1;
  recs[3].outcome = Outcome::NotConverged, recs[3].crossings = 0, recs[3].min_abs_distance = 0.03, recs[3].peak_v_classical = 2;
  const ProbeRates r = probe_rates(recs, 0.1, "x");
  EXPECT_EQ(r.runs, 4);
  EXPECT_DOUBLE_EQ(r.success.value, 0.5);
  EXPECT_DOUBLE_EQ(r.avoidance.value, 0.75);
  EXPECT_DOUBLE_EQ(r.median_min_distance, 0.02);  // of {0, 0.01, 0.03, 0.2}
  EXPECT_DOUBLE_EQ(r.worst_min_distance, 0.0);
  EXPECT_DOUBLE_EQ(r.median_peak_v_classical, 2.5);
  EXPECT_DOUBLE_EQ(r.max_peak_v_classical, 50);
  // Clearance: (min(0.01/0.1, 1) + 0 (crossed) + min(0.2/0.1, 1) + 0.03/0.1) / 4 = (0.1 + 1 + 0.3) / 4.
  EXPECT_DOUBLE_EQ(r.clearance, 1.4 / 4);
  // Wilson 95 % of 2/4 by hand: centre (0.5 + z²/8)/(1 + z²/4) = 0.5, half 1.96·sqrt(1/16 + z²/64)/(1 + z²/4).
  const double z = 1.959963984540054, half = z * std::sqrt(0.0625 + z * z / 64) / (1 + z * z / 4);
  EXPECT_NEAR(r.success.lo, 0.5 - half, 1e-12);
  EXPECT_NEAR(r.success.hi, 0.5 + half, 1e-12);
}

TEST(ValidateProbe, IsTheEngineOnTheControllerAloneAndIsReusedFromTheCache) {
  const Campaign c = parse_campaign(parse_scenario(kScenario, "p.yaml"));
  EngineOptions eo;
  eo.progress = false;
  const auto recs = run_campaign(c, eo).records;
  const ProbeRates want = probe_rates(recs, c.singular.cylinder.radius, "av");
  vsing::test::TempDir dir;
  ProbeOptions o;
  o.dir = dir.path;
  o.threads = 2;
  const ProbeRates a = run_probe(c, c.controllers[0].config, o);
  EXPECT_FALSE(a.reused);
  EXPECT_EQ(a.runs, 5);
  EXPECT_DOUBLE_EQ(a.success.value, want.success.value);
  EXPECT_DOUBLE_EQ(a.avoidance.value, want.avoidance.value);
  EXPECT_DOUBLE_EQ(a.median_min_distance, want.median_min_distance);
  EXPECT_DOUBLE_EQ(a.max_peak_v_classical, want.max_peak_v_classical);
  // One directory under probes/ with the 3 blocks of 2, 2 and 1 runs.
  int dirs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path / "probes")) {
    ++dirs;
    EXPECT_TRUE(std::filesystem::exists(e.path() / "blocks" / "block_000002.csv"));
  }
  EXPECT_EQ(dirs, 1);
  o.compute = false;  // every block must come from the cache now
  o.threads = 1;
  const ProbeRates b = run_probe(c, c.controllers[0].config, o);
  EXPECT_TRUE(b.reused);
  EXPECT_DOUBLE_EQ(b.success.value, a.success.value);
  EXPECT_DOUBLE_EQ(b.clearance, a.clearance);
  // A different setting is another probe: not in the cache.
  servo::ControllerConfig other = c.controllers[0].config;
  other.active_vision.weight = 0.002;
  EXPECT_THROW(run_probe(c, other, o), Error);
}

// Issue 33: probes/ or probes/<hash>/ as a link put the probe blocks (and left them) outside -o; a probe
// block edited in place was trusted. Links are refused, naming the path; an edited block is computed again.
TEST(ValidateProbe, LinkedProbeDirectoriesAreRefusedAndEditedBlocksRecomputed) {
  namespace fs = std::filesystem;
  const Campaign c = parse_campaign(parse_scenario(kScenario, "p.yaml"));
  vsing::test::TempDir dir, elsewhere;
  ProbeOptions o;
  o.dir = dir.path;
  o.threads = 1;
  const ProbeRates a = run_probe(c, c.controllers[0].config, o);
  fs::path probe;
  for (const auto& e : fs::directory_iterator(dir.path / "probes")) probe = e.path();
  {  // one byte of a reused probe block changed: not reused
    std::ofstream f(probe / "blocks" / "block_000000.csv", std::ios::app);
    f << "\n";
  }
  const ProbeRates b = run_probe(c, c.controllers[0].config, o);
  EXPECT_FALSE(b.reused);
  EXPECT_DOUBLE_EQ(b.success.value, a.success.value);
  // probes/<hash> as a link to a directory elsewhere
  fs::rename(probe, elsewhere.path / "moved");
  fs::remove(elsewhere.path / "moved" / "blocks" / "block_000001.sum");  // so a followed link would rewrite it
  auto entries = [&] {
    std::size_t n = 0;
    for (const auto& e : fs::recursive_directory_iterator(elsewhere.path)) n += e.is_regular_file();
    return n;
  };
  const std::size_t outside = entries();
  fs::create_directory_symlink(elsewhere.path / "moved", probe);
  EXPECT_THROW(run_probe(c, c.controllers[0].config, o), Error);
  EXPECT_THROW(check_probe_dirs(dir.path), Error);
  fs::remove(probe);
  // probes/ itself as a link
  fs::remove_all(dir.path / "probes");
  fs::create_directory_symlink(elsewhere.path, dir.path / "probes");
  try {
    run_probe(c, c.controllers[0].config, o);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("probes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_probe_dirs(dir.path), Error);
  EXPECT_EQ(entries(), outside);  // nothing written outside -o
  EXPECT_FALSE(fs::exists(elsewhere.path / "moved" / "blocks" / "block_000001.sum"));
}
