// Campaign shards as MPI ranks (`mpirun -np N vsing validate --mpi ...`): rank i computes shard i/N into the
// shared output directory, all ranks meet at a barrier, rank 0 merges. Without MPI support compiled in,
// mpi_available() is false and nothing here touches MPI.
#pragma once

namespace vsing::validate {

struct MpiShard {
  int rank = 0, size = 1;
};

/// True when vsing was built with MPI (VSING_WITH_MPI and MPI found).
bool mpi_available();
/// Initializes MPI (once) and returns this process's rank and the world size.
MpiShard mpi_begin();
/// MPI_Barrier on the world communicator (no-op without MPI).
void mpi_barrier();
/// MPI_Abort: one rank failed, stop them all (no-op without MPI).
void mpi_abort(int code);
/// MPI_Finalize (no-op without MPI or when not initialized).
void mpi_end();

}  // namespace vsing::validate
