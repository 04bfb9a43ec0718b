// MPI for `mpirun -np K vsing sweep ...`: each rank computes one shard of the chunks into the shared output
// directory, rank 0 assembles after a barrier. MPI is initialised only when the process was launched by an
// MPI launcher (so plain runs pay nothing), and only when vsing was built with VSING_WITH_MPI.
#pragma once

#include <memory>

namespace vsing::map {

class MpiWorld {
 public:
  /// True when built with MPI and launched by mpirun/mpiexec (OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK).
  static bool launched();
  /// Whether this build has MPI support.
  static bool available();
  /// Initialises MPI (precondition: launched()); finalises in the destructor.
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier() const;
  /// Logical AND of `ok` over all ranks (so that one failing rank stops every rank without a deadlock).
  bool all(bool ok) const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace vsing::map
