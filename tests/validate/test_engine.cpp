// Tests of vsing/validate/engine: outcomes of a small fixed campaign, byte-identical records for any thread
// count, resume from persisted blocks, shards + merge, and refusal to mix campaigns.
#include "vsing/validate/engine.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <thread>

#include "support/run_command.h"
#include "vsing/core/cancel.h"
#include "vsing/io/csv.h"
#include "vsing/config/scenario.h"
#include "vsing/validate/campaign.h"
#include "support/test_paths.h"

using namespace vsing;
using namespace vsing::validate;

namespace {
const char* kPoints = "name: t\npoints:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n";

Campaign small(long count = 12, int block = 5, const std::string& extra = "") {
  const std::string y = std::string(kPoints) +
                        "validate:\n  seed: 5\n  count: " + std::to_string(count) +
                        "\n  region: {kind: shell, distance: [0.03, 0.25], height: [0.35, 0.6]}\n"
                        "  orientation: {jitter_deg: 2}\n"
                        "  desired: {centre: [-0.28, -0.04, 0.5]}\n  duration: 1.0\n  convergence_threshold: 1.0e-3\n"
                        "  block_size: " + std::to_string(block) + "\n  cloud_stride: 20\n" + extra +
                        "  controllers:\n"
                        "    - {name: classical, controller: {kind: classical}}\n"
                        "    - {name: eq7, controller: {visual: {weight: 1.0, gain: 1.0}, regularization: 1.0e-4}}\n";
  return parse_campaign(parse_scenario(y, "small.yaml"));
}

std::string cloud_bytes(const PointCloud& pc) {
  return std::string(reinterpret_cast<const char*>(pc.xyz.data()), pc.xyz.size() * sizeof(float)) +
         std::string(reinterpret_cast<const char*>(pc.fields.data()), pc.fields.size() * sizeof(float));
}
}  // namespace

TEST(ValidateEngine, RecordsMatchASingleRunAndStayInOrder) {
  const Campaign c = small();
  EngineOptions o;
  o.threads = 2;
  o.progress = false;
  const EngineResult r = run_campaign(c, o);
  ASSERT_EQ(r.records.size(), 24u);
  ASSERT_TRUE(r.complete);
  for (std::size_t t = 0; t < r.records.size(); ++t) {
    EXPECT_EQ(r.records[t].controller, static_cast<int>(t / 12));
    EXPECT_EQ(r.records[t].run, static_cast<long>(t % 12));
  }
  // Task 17 recomputed alone equals its record (counter-based starts: no shared RNG state).
  const RunRecord alone = run_one(c, 17);
  EXPECT_EQ(records_csv(c, {alone}), records_csv(c, {r.records[17]}));
  // Every record parses back to the same bytes.
  const std::string csv = records_csv(c, r.records);
  EXPECT_EQ(records_csv(c, parse_records_csv(c, csv, "x.csv")), csv);
  // The cloud holds every 20th step (+ the last) of each run: sum over runs of ceil(steps/20) (+1 if the
  // last step is not a multiple of 20).
  std::size_t expected = 0;
  for (const auto& rec : r.records) expected += (rec.steps + 19) / 20 + ((rec.steps - 1) % 20 != 0);
  EXPECT_EQ(r.cloud.size(), expected);
}

TEST(ValidateEngine, SameBytesForAnyThreadCount) {
  const Campaign c = small();
  EngineOptions o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  o1.progress = o2.progress = false;
  const EngineResult a = run_campaign(c, o1), b = run_campaign(c, o2);
  EXPECT_EQ(records_csv(c, a.records), records_csv(c, b.records));
  EXPECT_EQ(cloud_bytes(a.cloud), cloud_bytes(b.cloud));
}

TEST(ValidateEngine, ResumeRecomputesOnlyMissingBlocks) {
  const Campaign c = small();
  vsing::test::TempDir dir;
  EngineOptions o;
  o.state_dir = dir.path;
  o.progress = false;
  const EngineResult first = run_campaign(c, o);
  EXPECT_EQ(first.computed_blocks, 5);  // ceil(24 / 5)
  EXPECT_EQ(first.reused_blocks, 0);
  std::filesystem::remove(dir.path / "blocks" / "block_000002.csv");
  const EngineResult second = run_campaign(c, o);
  EXPECT_EQ(second.computed_blocks, 1);
  EXPECT_EQ(second.reused_blocks, 4);
  EXPECT_EQ(records_csv(c, second.records), records_csv(c, first.records));
  EXPECT_EQ(cloud_bytes(second.cloud), cloud_bytes(first.cloud));
  // Another campaign in the same directory is refused, not mixed.
  const Campaign other = small(13);
  try {
    run_campaign(other, o);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("another campaign"), std::string::npos) << e.what();
  }
  // A truncated block no longer matches its seal: computed again, never reused (and when merging, refused).
  {
    std::ofstream f(dir.path / "blocks" / "block_000001.csv", std::ios::trunc);
    f << "controller,controller_id\n";
  }
  EngineOptions merge = o;
  merge.compute = false;
  try {
    run_campaign(c, merge);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("block_000001.csv: its bytes do not match their checksum"), std::string::npos)
        << e.what();
  }
  const EngineResult third = run_campaign(c, o);
  EXPECT_EQ(third.computed_blocks, 1);
  EXPECT_EQ(records_csv(c, third.records), records_csv(c, first.records));
}

// Issue 33: a block file edited by one byte, or another block's files copied over it (seal included), was
// trusted. Each is recomputed now (same bytes as the first run), a FIFO among the blocks is refused naming it.
TEST(ValidateEngine, EditedCopiedOrSpecialBlocksAreNeverReused) {
  namespace fs = std::filesystem;
  const Campaign c = small();
  vsing::test::TempDir dir;
  EngineOptions o;
  o.state_dir = dir.path;
  o.progress = false;
  const EngineResult first = run_campaign(c, o);
  const fs::path b = dir.path / "blocks";
  auto flip = [](const fs::path& f) {
    std::string t = vsing::test::slurp(f);
    const auto i = t.find_last_of("0123456789");
    t[i] = t[i] == '1' ? '2' : '1';
    vsing::test::write_text(f, t);
  };
  flip(b / "block_000003.csv");
  flip(b / "block_000004.cloud.csv");
  for (const char* ext : {".csv", ".cloud.csv", ".sum"})
    fs::copy_file(b / (std::string("block_000000") + ext), b / (std::string("block_000002") + ext),
                  fs::copy_options::overwrite_existing);
  const EngineResult second = run_campaign(c, o);
  EXPECT_EQ(second.computed_blocks, 3);
  EXPECT_EQ(second.reused_blocks, 2);
  EXPECT_EQ(records_csv(c, second.records), records_csv(c, first.records));
  EXPECT_EQ(cloud_bytes(second.cloud), cloud_bytes(first.cloud));
  // A FIFO at a block's name: refused, naming it, before anything is read or written.
  fs::remove(b / "block_000001.csv");
  ASSERT_EQ(mkfifo((b / "block_000001.csv").c_str(), 0600), 0);
  try {
    check_campaign_state(c, dir.path, true);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("block_000001.csv: is a FIFO (named pipe)"), std::string::npos) << e.what();
  }
}

TEST(ValidateEngine, ShardsThenMergeEqualOneRun) {
  const Campaign c = small();
  vsing::test::TempDir dir;
  EngineOptions o;
  o.state_dir = dir.path;
  o.progress = false;
  o.compute = false;
  try {
    run_campaign(c, o);
    ADD_FAILURE() << "merge without blocks must fail";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("5 of 5 blocks missing"), std::string::npos) << e.what();
  }
  o.compute = true;
  o.shards = 2;
  o.shard = 1;
  const EngineResult s1 = run_campaign(c, o);
  EXPECT_EQ(s1.computed_blocks, 2);  // blocks 1 and 3
  EXPECT_FALSE(s1.complete);
  EXPECT_EQ(s1.missing_blocks, 3);
  o.shard = 0;
  const EngineResult s0 = run_campaign(c, o);
  EXPECT_EQ(s0.computed_blocks, 3);  // blocks 0, 2, 4
  EXPECT_TRUE(s0.complete);
  o.shards = 1;
  o.shard = 0;
  o.compute = false;
  const EngineResult merged = run_campaign(c, o);
  EXPECT_EQ(merged.reused_blocks, 5);
  EngineOptions fresh;
  fresh.progress = false;
  EXPECT_EQ(records_csv(c, merged.records), records_csv(c, run_campaign(c, fresh).records));
}

// The fixed campaign data/scenarios/validate_small.yaml (40 starts around the cylinder, desired pose outside
// it on the -x side): measured once with this code (vsing validate) and asserted with margins:
// classical IBVS converged to another P3P solution from 1 start (run 1); eq. 19 with w_F = 0 crossed the
// cylinder from 8 starts, the same controller with the lambda_min active-vision task from none.
TEST(ValidateEngine, FixedCampaignOutcomes) {
  const Scenario sc = load_scenario(std::string(VSING_TEST_DATA_DIR) + "/scenarios/validate_small.yaml");
  const Campaign c = parse_campaign(sc);
  ASSERT_EQ(c.runs(), 160);
  EngineOptions o;
  o.progress = false;
  const EngineResult r = run_campaign(c, o);
  auto id = [&](const std::string& name) {
    for (std::size_t k = 0; k < c.controllers.size(); ++k)
      if (c.controllers[k].name == name) return static_cast<int>(k);
    ADD_FAILURE() << name;
    return -1;
  };
  const int classical = id("classical"), wf0 = id("eq19_wF0"), av = id("eq19_lmin");
  int classical_other = 0, wf0_cross = 0, av_cross = 0, av_only = 0, av_desired = 0;
  for (long i = 0; i < c.count; ++i) {
    const RunRecord& rc = r.records[static_cast<std::size_t>(classical * c.count + i)];
    const RunRecord& rw = r.records[static_cast<std::size_t>(wf0 * c.count + i)];
    const RunRecord& ra = r.records[static_cast<std::size_t>(av * c.count + i)];
    ASSERT_EQ(rw.run, i);
    classical_other += rc.outcome == Outcome::OtherSolution;
    wf0_cross += rw.crossings > 0;
    av_cross += ra.crossings > 0;
    av_only += ra.crossings > 0 && rw.crossings == 0;
    av_desired += ra.outcome == Outcome::Desired;
    EXPECT_FALSE(ra.nonfinite || rw.nonfinite || rc.nonfinite);
    // A crossing run crosses an even number of times here: start and desired pose are both outside.
    EXPECT_EQ(rw.crossings % 2, 0);
  }
  EXPECT_GE(classical_other, 1);     // measured 1
  EXPECT_GE(wf0_cross, 5);           // measured 8
  EXPECT_LE(av_cross, 1);            // measured 0
  EXPECT_EQ(av_only, 0);             // paired: active vision never adds a crossing
  EXPECT_GE(av_desired, 38);         // measured 40 of 40
  // The other solution is a genuine P3P solution of the desired image, not a failure to converge.
  const RunRecord& other = r.records[static_cast<std::size_t>(classical * c.count + 1)];
  EXPECT_EQ(other.outcome, Outcome::OtherSolution);
  EXPECT_TRUE(other.converged);
  EXPECT_NE(other.final_solution, other.desired_solution);
}

// A run that produced non-finite numbers must still resume: nan / inf cells round-trip through a block.
TEST(ValidateEngine, NonFiniteRecordsRoundTrip) {
  const Campaign c = small();
  RunRecord r;
  r.final_error = std::numeric_limits<double>::quiet_NaN();
  r.peak_v = std::numeric_limits<double>::infinity();
  r.nonfinite = true;
  const std::string csv = records_csv(c, {r});
  EXPECT_NE(csv.find(",nan,"), std::string::npos);
  const auto back = parse_records_csv(c, csv, "nf.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(std::isnan(back[0].final_error));
  EXPECT_EQ(records_csv(c, back), csv);
}

// The cancel token of the caller (vsing/core/cancel.h) reaches the campaign's TBB tasks and the simulations
// they run: set from another thread while a campaign of 10⁶ runs per controller (hours of work) is under way,
// run_campaign stops with Cancelled instead of returning. The token is installed only in this thread: the
// workers see it because the engine hands it to each task.
TEST(ValidateEngine, ACancelTokenSetDuringTheCampaignStopsIt) {
  const Campaign c = small(1000000, 1000);
  CancelToken token;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    token.request();
  });
  EngineOptions o;
  o.threads = 2;
  o.progress = false;
  bool cancelled = false;
  {
    const CancelScope scope(&token);
    try {
      (void)run_campaign(c, o);
    } catch (const Cancelled&) {
      cancelled = true;
    }
  }
  stopper.join();
  EXPECT_TRUE(cancelled);
  // Without a token the same engine runs a campaign to its end (12 runs per controller, 2 controllers).
  EXPECT_EQ(run_campaign(small(), o).records.size(), 24u);
}
