// End to end: `vsing temporal-trajectory` and `vsing temporal` on a small crossing trajectory, and bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "vsing/io/csv.h"

using namespace vsing;
using namespace vsing::test;

TEST(TemporalCommand, CrossingLineEndToEnd) {
  TempDir dir;
  const auto traj = dir / "line.tum";
  auto r = run_vsing("temporal-trajectory --kind line --n 81 --duration 0.8 -o '" + traj.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_vsing("temporal --trajectory '" + traj.string() + "' --sigma 1e-3 --process-noise 1e-4 --window 5 --monte-carlo 40 "
                "--no-figures -o '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable t = CsvTable::read(dir / "out" / "temporal.csv");
  ASSERT_EQ(t.rows(), 81u);
  const int single = t.require("single_trace"), batch = t.require("batch_trace"), win = t.require("window_trace"),
            filt = t.require("filter_trace"), d = t.require("cyl_distance");
  t.require("mc_ratio");
  for (std::size_t k = 0; k < t.rows(); ++k) {
    // The smoother uses a superset of the filter's data, which uses a superset of the window's, which uses a
    // superset of the single image's: each covariance trace is no larger than the next (Loewner order).
    EXPECT_LE(t.number(k, batch), t.number(k, filt) * (1 + 1e-9));
    EXPECT_LE(t.number(k, filt), t.number(k, win) * (1 + 1e-9));
    if (std::isfinite(t.number(k, single))) {
      EXPECT_LE(t.number(k, win), t.number(k, single) * (1 + 1e-9));
    }
  }
  (void)d;
  std::ifstream js(dir / "out" / "temporal_summary.json");
  const auto j = nlohmann::json::parse(js);
  EXPECT_EQ(j["steps"], 81);
  EXPECT_EQ(j["crossings"].size(), 2u);  // the line crosses the cylinder twice (offset 0.5 r)
  EXPECT_EQ(j["monte_carlo"]["runs"], 40);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "manifest.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "trajectory.tum"));
}

TEST(TemporalCommand, BadTrajectoryFailsCleanlyWithoutOutput) {
  TempDir dir;
  write_text(dir / "bad.tum", "0 0 0 0.5 0 0 0 1\n0.1 0 0 0.5 0 0 0 1.5\n");
  const auto r = run_vsing("temporal --trajectory '" + (dir / "bad.tum").string() + "' --no-figures -o '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.tum:2: 'qw'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  const auto r2 = run_vsing("temporal --trajectory '" + (dir / "bad.tum").string() + "' --prior brownian -o '" + (dir / "o2").string() + "'");
  EXPECT_EQ(r2.exit_code, 1);
  EXPECT_NE(r2.err.find("--prior: found 'brownian', expected one of random_walk, constant_velocity"), std::string::npos) << r2.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o2"));
}

namespace {
const char* kScenarioHead = R"(name: tiny
points:
  - [0.10, 0.00, 0.0]
  - [-0.05, 0.08, 0.0]
  - [-0.07, -0.06, 0.0]
)";
}  // namespace

TEST(TemporalCommand, RunStageWritesBothTrajectoriesAndRegistersThem) {
  TempDir dir;
  write_text(dir / "s.yaml", std::string(kScenarioHead) + R"(temporal:
  prior: constant_velocity
  process_noise: 1.0e-3
  sigma: 1.25e-3
  window: 4
  monte_carlo: 5
  trajectories:
    - {name: crossing, kind: line, n: 30, duration: 1.0}
    - {name: around, kind: circle, n: 30, duration: 1.0, radius: 1.5}
)");
  const auto r = run_vsing("run '" + (dir / "s.yaml").string() + "' --only temporal -o '" + (dir / "run").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream ms(dir / "run" / "manifest.json");
  const auto m = nlohmann::json::parse(ms);
  int registered = 0;
  for (const auto& o : m["outputs"]) {
    const std::string p = o["path"];
    if (p.rfind("temporal/", 0) == 0) {
      ++registered;
      EXPECT_TRUE(std::filesystem::exists(dir / "run" / p)) << p;
    }
  }
  EXPECT_GE(registered, 6);  // csv, tum, json (+ png when matplotlib is there) for each trajectory
  std::ifstream ss(dir / "run" / "summary.json");
  const auto s = nlohmann::json::parse(ss);
  EXPECT_EQ(s["temporal"]["crossing"]["crossings"].size(), 2u);
  EXPECT_EQ(s["temporal"]["around"]["crossings"].size(), 0u);
  EXPECT_EQ(s["temporal"]["crossing"]["prior"], "constant_velocity");
}

TEST(TemporalCommand, RunStageRejectsUnknownKeysWithTheirLine) {
  TempDir dir;
  write_text(dir / "s.yaml", std::string(kScenarioHead) + "temporal:\n  prior: random_walk\n  windw: 3\n");
  const auto r = run_vsing("run '" + (dir / "s.yaml").string() + "' --only temporal -o '" + (dir / "run").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("windw"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("s.yaml:"), std::string::npos) << r.err;
  write_text(dir / "t.yaml", std::string(kScenarioHead) + "temporal:\n  prior: brownian\n");
  const auto r2 = run_vsing("run '" + (dir / "t.yaml").string() + "' --only temporal -o '" + (dir / "run2").string() + "'");
  EXPECT_EQ(r2.exit_code, 1);
  EXPECT_NE(r2.err.find("temporal.prior"), std::string::npos) << r2.err;
}
