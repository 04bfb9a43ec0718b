// MPI shards of a campaign (compiled with or without MPI).
#include "vsing/validate/mpi_shard.h"

#ifdef VSING_VALIDATE_MPI
#include <mpi.h>
#endif

namespace vsing::validate {

#ifdef VSING_VALIDATE_MPI
bool mpi_available() { return true; }
MpiShard mpi_begin() {
  int init = 0;
  MPI_Initialized(&init);
  if (!init) MPI_Init(nullptr, nullptr);
  MpiShard s;
  MPI_Comm_rank(MPI_COMM_WORLD, &s.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &s.size);
  return s;
}
void mpi_barrier() { MPI_Barrier(MPI_COMM_WORLD); }
void mpi_abort(int code) { MPI_Abort(MPI_COMM_WORLD, code); }
void mpi_end() {
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  if (init && !fin) MPI_Finalize();
}
#else
bool mpi_available() { return false; }
MpiShard mpi_begin() { return {}; }
void mpi_barrier() {}
void mpi_abort(int) {}
void mpi_end() {}
#endif

}  // namespace vsing::validate
