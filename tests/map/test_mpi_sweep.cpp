// Sweeps as MPI ranks (runtime/mpi_world.h): bad --shard specs of `vsing sweep`, and two ranks under mpirun
// giving the bytes of one process.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

namespace fs = std::filesystem;
using vsing::test::run_vsing;
using vsing::test::slurp;
using vsing::test::TempDir;
using vsing::test::write_text;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A --shard spec is i/N with 0 <= i < N in decimal digits (sweep and validate share the parser); anything else is one line naming the option and the spec, exit 1,
// and no output directory.
TEST(MapMpi, BadShardSpecsAreErrorsWithTheirText) {
  TempDir t;
  write_text(t / "P.csv", "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n");
  const std::string base = "sweep --points " + q(t / "P.csv") + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 5 --no-figures ";
  for (const std::string s : {"2/2", "-1/2", "1/0", "1", "0/2x", "+1/2", "1/+2", "0/9999999999"}) {
    const auto r = run_vsing(base + "--shard=" + s + " -o " + q(t / "bad"));
    EXPECT_EQ(r.exit_code, 1) << s << "\n" << r.err;
    EXPECT_NE(r.err.find("'--shard': found '" + s + "', expected i/N with 0 <= i < N"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(t / "bad")) << s;
  }
  EXPECT_EQ(run_vsing(base + "--shard 1/2 -o " + q(t / "good")).exit_code, 0);
}

#ifdef VSING_TEST_MPIEXEC
// mpirun -np 2 on localhost: each rank computes half of the chunks, rank 0 assembles; same bytes as one process.
TEST(MapMpi, TwoRanksEqualOneProcess) {
  TempDir t;
  write_text(t / "P.csv", "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n");
  const std::string args = "sweep --points " + q(t / "P.csv") + " --box --extent=-0.2,0.2,-0.2,0.2,0.3,0.6 --resolution 12,10,6 "
                           "--chunk-size 64 --no-figures ";
  ASSERT_EQ(run_vsing(args + "-o " + q(t / "one")).exit_code, 0);
  const auto r = vsing::test::run_shell(std::string(VSING_TEST_MPIEXEC) + " --allow-run-as-root --oversubscribe -np 2 '" +
                                        VSING_BINARY + "' " + args + "-o " + q(t / "mpi"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(t / "mpi" / "manifest.json"))["mpi_ranks"], 2);
  for (const char* f : {"slice.pcd", "slice.ply", "slice.csv", "slice.summary.json"})
    EXPECT_TRUE(slurp(t / "one" / f) == slurp(t / "mpi" / f)) << f;
  EXPECT_FALSE(fs::exists(t / "mpi" / "slice.parts"));
}
#endif

}  // namespace
