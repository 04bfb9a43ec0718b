# Singularity maps: pose sets and orientation policies, per-sample fields, the chunked
# parallel sweep engine (resumable, sharded, deterministic) with streaming PCD/PLY/CSV writers, map
# comparison, and MPI ranks as shards (mpi_world.cpp alone sees MPI).
vsing_add_library(map
  SOURCES map_spec.cpp map_spec_json.cpp quick_map.cpp sample.cpp sweep.cpp sweep_chunk_json.cpp sweep_json.cpp compare.cpp mpi_world.cpp
  DEPS vsing::config vsing::export TBB::tbb)
if(VSING_WITH_MPI)
  target_link_libraries(vsing_map PRIVATE MPI::MPI_CXX)
  set_source_files_properties(mpi_world.cpp PROPERTIES COMPILE_DEFINITIONS VSING_MAP_WITH_MPI=1)
endif()
install(TARGETS vsing_map EXPORT vsingTargets)
