# Singularity maps: pose sets and orientation policies, per-sample fields, the chunked parallel sweep
# engine (resumable, sharded, deterministic) streaming its PCD/PLY/CSV (export/cloud_stream.h), map
# comparison (MPI ranks as shards: runtime/mpi_world.h).
vsing_add_library(map
  SOURCES map_spec.cpp map_spec_json.cpp quick_map.cpp sample.cpp sweep.cpp sweep_chunk_json.cpp sweep_json.cpp compare.cpp
  DEPS vsing::config vsing::export TBB::tbb)
install(TARGETS vsing_map EXPORT vsingTargets)
