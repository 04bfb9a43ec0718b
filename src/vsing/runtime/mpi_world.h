// The one MPI wrapper: `mpirun -np K vsing sweep ...` (each rank computes one shard of the chunks into the
// shared output directory, rank 0 assembles after a barrier) and `mpirun -np N vsing validate --mpi ...`
// (rank i computes campaign shard i/N, rank 0 merges). MPI is initialised only when a command asks for it
// (sweep: when the process was launched by an MPI launcher, so plain runs pay nothing), and only when vsing
// was built with VSING_WITH_MPI; mpi_world.cpp is the only file that sees <mpi.h>.
#pragma once

namespace vsing {

class MpiWorld {
 public:
  /// True when built with MPI and launched by mpirun/mpiexec (OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK).
  static bool launched();
  /// Whether this build has MPI support.
  static bool available();
  /// Initialises MPI (once per process) and reads this rank and the world size; finalises in the
  /// destructor. Throws vsing::Error in a build without MPI.
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier() const;
  /// Logical AND of `ok` over all ranks (so that one failing rank stops every rank without a deadlock).
  bool all(bool ok) const;
  /// MPI_Abort on the world: one rank failed and cannot tell the others, stop them all with `code`.
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace vsing
