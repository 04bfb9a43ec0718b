// The MPI world (or its absence): the only file that sees <mpi.h>.
#include "vsing/runtime/mpi_world.h"

#include <cstdlib>

#include "vsing/core/types.h"

#ifdef VSING_RUNTIME_WITH_MPI
#include <mpi.h>
#endif

namespace vsing {

bool MpiWorld::available() {
#ifdef VSING_RUNTIME_WITH_MPI
  return true;
#else
  return false;
#endif
}

bool MpiWorld::launched() {
  if (!available()) return false;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

MpiWorld::MpiWorld() {
#ifdef VSING_RUNTIME_WITH_MPI
  int init = 0;
  MPI_Initialized(&init);
  if (!init) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  throw Error("vsing was built without MPI (VSING_WITH_MPI=OFF)");
#endif
}

MpiWorld::~MpiWorld() {
#ifdef VSING_RUNTIME_WITH_MPI
  int fin = 0;
  MPI_Finalized(&fin);
  if (!fin) MPI_Finalize();
#endif
}

void MpiWorld::barrier() const {
#ifdef VSING_RUNTIME_WITH_MPI
  MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void MpiWorld::abort(int code) const {
#ifdef VSING_RUNTIME_WITH_MPI
  MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);  // MPI_Abort does not return; without MPI no MpiWorld exists
}

bool MpiWorld::all(bool ok) const {
#ifdef VSING_RUNTIME_WITH_MPI
  int in = ok ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return out == 1;
#else
  return ok;
#endif
}

}  // namespace vsing
