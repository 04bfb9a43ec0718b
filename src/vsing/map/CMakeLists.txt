# Singularity maps: pose sets and orientation policies, per-sample fields, the chunked parallel sweep engine
# (resumable, sharded, deterministic) with streaming PCD/PLY/CSV writers, and map comparison.
vsing_add_library(map
  SOURCES map_spec.cpp sample.cpp sweep.cpp compare.cpp
  DEPS vsing::io vsing::export TBB::tbb)
install(TARGETS vsing_map EXPORT vsingTargets)
