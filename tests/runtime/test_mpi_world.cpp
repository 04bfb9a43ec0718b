// Tests of vsing/runtime/mpi_world: whether this build has MPI, how a launcher is detected (environment only,
// so a plain run never initialises MPI), the one-process world. Sweeps under mpirun: tests/map/test_mpi_sweep.cpp;
// campaigns: tests/validate/test_mpi_campaign.cpp.
#include "vsing/runtime/mpi_world.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "vsing/core/types.h"

using vsing::MpiWorld;

namespace {

const char* const kLauncherVars[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"};

TEST(MpiWorld, AvailableFollowsTheBuild) {
#ifdef VSING_TEST_WITH_MPI
  EXPECT_TRUE(MpiWorld::available());
#else
  EXPECT_FALSE(MpiWorld::available());
#endif
}

// Each variable an MPI launcher sets (OpenMPI, MPICH/Hydra, PMIx) alone makes launched() true, with MPI built.
TEST(MpiWorld, LaunchedOnlyUnderALauncherVariable) {
  for (const char* v : kLauncherVars) unsetenv(v);
  EXPECT_FALSE(MpiWorld::launched());
  for (const char* v : kLauncherVars) {
    setenv(v, "2", 1);
    EXPECT_EQ(MpiWorld::launched(), MpiWorld::available()) << v;
    unsetenv(v);
  }
  EXPECT_FALSE(MpiWorld::launched());
}

// Without a launcher, MPI starts as a singleton: rank 0 of 1, barrier returns, all() is the rank's own answer.
// Only this case initialises MPI (it can be finalised once per process; ctest runs each case in its own).
TEST(MpiWorld, OneProcessIsRankZeroOfOne) {
  if (!MpiWorld::available()) {
    EXPECT_THROW(MpiWorld{}, vsing::Error);
    return;
  }
  MpiWorld w;
  EXPECT_EQ(w.rank(), 0);
  EXPECT_EQ(w.size(), 1);
  w.barrier();
  w.barrier();  // a second barrier returns too
  EXPECT_TRUE(w.all(true));
  EXPECT_FALSE(w.all(false));
}

}  // namespace
