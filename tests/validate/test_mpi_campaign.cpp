// Campaign shards as MPI ranks (runtime/mpi_world.h, whose own tests are tests/runtime/test_mpi_world.cpp): the
// shard partition (shard i of N computes blocks b with b % N == i: every block exactly once), bad --shard and
// --mpi combinations of `vsing validate`, and two ranks under mpirun giving the bytes of one process.
#include <gtest/gtest.h>

#include "support/run_command.h"
#include "small_campaign.h"
#include "vsing/config/scenario.h"
#include "vsing/validate/campaign.h"
#include "vsing/validate/engine.h"
#include "support/test_paths.h"

using namespace vsing::test;
using namespace vsing::validate;

namespace {

const char* const kScenario = kSmallCampaignYaml;

// 10 runs × 2 controllers in blocks of 4 tasks: 5 blocks. For N = 1..6 shards (6 > 5: one shard gets none),
// shard i computes ceil((5 − i) / N) blocks, the shards together compute each block once (nothing is
// reused, nothing computed twice), and a merge then finds the campaign complete.
TEST(MpiShard, ShardsPartitionTheBlocks) {
  const Campaign c = parse_campaign(vsing::parse_scenario(kScenario, "s.yaml"));
  const long blocks = block_count(c);
  ASSERT_EQ(blocks, 5);
  for (int n : {1, 2, 3, 6}) {
    TempDir dir;
    long computed = 0;
    std::size_t runs = 0;
    for (int i = 0; i < n; ++i) {
      EngineOptions o;
      o.threads = 1, o.shard = i, o.shards = n, o.state_dir = dir.path, o.progress = false;
      const EngineResult r = run_campaign(c, o);
      long mine = 0;
      for (long b = 0; b < blocks; ++b) mine += b % n == i;
      EXPECT_EQ(r.computed_blocks, mine) << i << "/" << n;
      EXPECT_EQ(r.reused_blocks, 0) << i << "/" << n;
      EXPECT_EQ(r.missing_blocks, blocks - computed - mine) << i << "/" << n;
      computed += r.computed_blocks;
      runs += r.records.size();
    }
    EXPECT_EQ(computed, blocks) << n;
    EXPECT_EQ(runs, std::size_t(c.runs())) << n;
    EngineOptions m;
    m.threads = 1, m.state_dir = dir.path, m.compute = false, m.progress = false;
    const EngineResult all = run_campaign(c, m);
    EXPECT_TRUE(all.complete) << n;
    EXPECT_EQ(all.computed_blocks, 0) << n;
    EXPECT_EQ(all.reused_blocks, blocks) << n;
    EXPECT_EQ(all.records.size(), std::size_t(c.runs())) << n;
  }
}

// A --shard spec is i/N with 0 <= i < N; --shard and --merge exclude each other and MPI; each is one line
// naming the option, exit 1, and no runs.csv.
TEST(MpiShard, BadShardSpecsAndCombinationsAreErrors) {
  TempDir dir;
  write_text(dir / "s.yaml", kScenario);
  const std::string base = "validate '" + (dir / "s.yaml").string() + "' -o '" + (dir / "o").string() + "' ";
  for (const std::string s : {"3/2", "-1/2", "1", "a/b", "0/2x"}) {
    const auto r = run_vsing(base + "--shard=" + s);
    EXPECT_EQ(r.exit_code, 1) << s << "\n" << r.err;
    EXPECT_NE(r.err.find("'--shard': found '" + s + "', expected i/N with 0 <= i < N"), std::string::npos) << r.err;
  }
  auto r = run_vsing(base + "--shard 0/2 --merge");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("'--merge': given with --shard, expected the shards first"), std::string::npos) << r.err;
  r = run_vsing(base + "--mpi --shard 0/2");
  EXPECT_EQ(r.exit_code, 1);
#ifdef VSING_TEST_WITH_MPI
  EXPECT_NE(r.err.find("'--shard': under MPI the ranks are the shards"), std::string::npos) << r.err;
#else  // e.g. the sanitizer build: --mpi itself is the error
  EXPECT_NE(r.err.find("'--mpi': this vsing was built without MPI, expected a build configured with -DVSING_WITH_MPI=ON"),
            std::string::npos) << r.err;
#endif
  EXPECT_FALSE(std::filesystem::exists(dir / "o" / "runs.csv"));
}

// Two MPI ranks (shards 0/2 and 1/2, rank 0 merges) give the bytes of one process. Skipped when mpirun is
// absent; OpenMPI refuses root without --allow-run-as-root, and 2 ranks need --oversubscribe on a small box.
TEST(MpiShard, MpiRanksMergeToTheSameBytes) {
  if (run_shell("command -v mpirun").exit_code != 0) GTEST_SKIP() << "no mpirun";
  TempDir dir;
  write_text(dir / "s.yaml", kScenario);
  auto r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + (dir / "one").string() +
                     "' --no-figures --no-pose-check");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  if (r = run_vsing("validate '" + (dir / "s.yaml").string() + "' -o '" + (dir / "x").string() + "' --mpi --count 1");
      r.exit_code != 0 && r.err.find("built without MPI") != std::string::npos)
    GTEST_SKIP() << "vsing built without MPI";
  r = run_shell("mpirun --allow-run-as-root --oversubscribe -np 2 '" + std::string(VSING_BINARY) + "' validate '" +
                (dir / "s.yaml").string() + "' -o '" + (dir / "mpi").string() + "' --mpi --threads 1 --no-figures --no-pose-check");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "mpi" / "runs.csv"), slurp(dir / "one" / "runs.csv"));
}

}  // namespace
